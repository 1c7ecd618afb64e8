"""Offscreen figures of triangle meshes: pyrender on EGL or OSMesa, composed with matplotlib.

``render`` turns ``(V, F)`` and an optional colour field into an ``(h, w, 4)`` uint8 RGBA image;
``panel`` lays several such images out as one print-resolution figure with titles and a colour
bar; ``colorize`` is the scalar-to-colour map both use, public so that colour bars and images
agree; ``save_png`` writes an image atomically.

OpenGL platform
---------------
EGL (Mesa llvmpipe works without a GPU) by default; OSMesa when the environment variable
``MESHLAP_GL=osmesa`` is set. PyOpenGL fixes its platform the first time anything imports
``OpenGL``, so importing this module sets ``PYOPENGL_PLATFORM`` (unless the user already set it)
and pyrender itself is imported lazily, on the first frame. When no context can be created a
:class:`RenderError` with a one-line message names the platform and the Debian packages to install.

How a frame is made
-------------------
The camera is a perspective camera (30 degree field of view across the shorter image side) aimed at
the centre of the mesh's bounding box, at the least distance where the mesh fits inside ``fill``
(85 %) of the image in every named view. The distance does not depend on the view, so panels of one
mesh from several views share a scale, and no view clips the mesh (a custom (azimuth, elevation)
that would not fit moves the camera back). Lights are fixed to the camera, so every view is lit
alike. Both sides of the surface are drawn with normals facing the viewer
(two-sided lighting), so open meshes, e.g. a plane seen from below, do not turn black.

pyrender's shader writes ``(s * c_lin) ** (1/2.2)`` for linear colour ``c_lin`` and total light
``s``; colours are passed as ``c ** 2.2``, so a pixel is exactly ``s ** (1/2.2) * c``: under the
``"soft"`` light (used for colour fields) every pixel lies between 0.66 c and c, the hue of the
colormap unchanged, so the figure reads as the colormap.

Frames are drawn at twice the size and box-filtered down (premultiplied alpha), the same on both
platforms; the alpha channel comes from the depth buffer, because OSMesa ignores the RGBA request.
"""

from __future__ import annotations

import atexit
import ctypes.util
import math
import os
import tempfile
from collections import OrderedDict
from pathlib import Path

import numpy as np

from .geometry import face_normals, vertex_normals
from .mesh import MeshError, edges, halfedges

__all__ = [
    "RenderError",
    "PLATFORM",
    "VIEWS",
    "render",
    "colorize",
    "panel",
    "save_png",
    "close",
]


class RenderError(RuntimeError):
    """Rendering failed: no OpenGL platform, or a frame with nothing in it. One-line message."""


_PACKAGES = {
    "egl": "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri libgl1",
    "osmesa": "apt-get install libosmesa6",
}
_LIBRARIES = {"egl": "EGL", "osmesa": "OSMesa"}


def _requested_platform():
    name = os.environ.get("MESHLAP_GL", "").strip().lower()
    return name or "egl"


# PyOpenGL reads PYOPENGL_PLATFORM once, when OpenGL is first imported: set it before that.
if "PYOPENGL_PLATFORM" not in os.environ and _requested_platform() in _PACKAGES:
    os.environ["PYOPENGL_PLATFORM"] = _requested_platform()

#: The OpenGL platform frames are rendered with in this process ("egl" or "osmesa").
PLATFORM = os.environ.get("PYOPENGL_PLATFORM", _requested_platform()).lower()

#: Named views as (azimuth, elevation) in degrees. Azimuth turns about +y from +z towards +x;
#: elevation lifts the camera towards +y. "front" is the camera on +z looking down -z, y up.
VIEWS = {
    "front": (0.0, 0.0),
    "back": (180.0, 0.0),
    "right": (90.0, 0.0),
    "left": (-90.0, 0.0),
    "top": (0.0, 90.0),
    "bottom": (0.0, -90.0),
    "iso": (-35.0, 25.0),
}

_YFOV_SHORT = math.radians(30.0)  # field of view across the shorter image side
_SUPERSAMPLE = 2
_GREY = (0.78, 0.78, 0.78)  # neutral material of an uncoloured mesh (sRGB)
_NAN_GREY = (0.55, 0.55, 0.55)  # where a scalar field is NaN: no colormap here has this grey
_EDGE_COLOR = (0.08, 0.08, 0.08)
_GAMMA = 2.2  # the power pyrender's mesh.frag undoes at output
_BRDF = 0.96 / math.pi  # diffuse factor of pyrender's metallic-roughness BRDF (dielectric, f0 0.04)

# Light rigs in camera coordinates (x right, y up, z towards the viewer): direction towards the
# light and the share of full brightness it adds at normal incidence; then the ambient share.
_RIGS = {
    # three-point rig for plain grey meshes: key upper left, weak fill right, rim from behind
    "rig": (0.0, [((-0.4, 0.6, 0.7), 1.1), ((0.8, 0.0, 0.6), 0.1), ((0.0, 0.5, -0.85), 0.3)]),
    # colour fields: mostly ambient, one light near the eye to show the shape
    "soft": (0.4, [((-0.3, 0.45, 1.0), 0.6)]),
    # the colour as given, no shading
    "none": (1.0, []),
}

# ---------------------------------------------------------------------------------------------
# Renderer cache: pyrender leaks GL contexts unless each OffscreenRenderer is deleted explicitly.

_CACHE_SIZE = 2
_OSMESA_FRAMES = 12
_renderers: OrderedDict = OrderedDict()
_frames: dict = {}


def _missing_platform(reason):
    egl, osmesa = _PACKAGES["egl"], _PACKAGES["osmesa"]
    if PLATFORM == "osmesa":
        advice = f"install it with `{osmesa}`, or unset MESHLAP_GL to use EGL (`{egl}`)"
    else:
        advice = f"install it with `{egl}`, or use OSMesa: `{osmesa}` and MESHLAP_GL=osmesa"
    return RenderError(f"cannot open an OpenGL context on {PLATFORM!r} ({reason}); {advice}")


_module = None


def _pyrender():
    """Import pyrender on first use (after PYOPENGL_PLATFORM is set)."""
    global _module
    if _module is not None:
        return _module
    if PLATFORM not in _PACKAGES:
        raise RenderError(
            f"unsupported OpenGL platform {PLATFORM!r} (from PYOPENGL_PLATFORM or MESHLAP_GL); "
            "use egl (default) or MESHLAP_GL=osmesa"
        )
    lib = _LIBRARIES[PLATFORM]
    if ctypes.util.find_library(lib) is None:
        raise _missing_platform(f"lib{lib} not found") from None
    try:
        import pyglet

        # pyglet would otherwise want an X server (libxrender) when pyrender imports it
        pyglet.options["headless"] = True
        import pyrender
    except Exception as err:  # any loader failure: ImportError, OSError, ctypes errors
        raise _missing_platform(f"import failed: {_first_line(err)}") from None
    _module = pyrender
    return pyrender


def _first_line(err):
    text = str(err).strip().splitlines()
    return f"{type(err).__name__}: {text[0] if text else ''}"[:160]


def _renderer(width, height):
    key = (PLATFORM, int(width), int(height))
    r = _renderers.get(key)
    if r is not None:
        _renderers.move_to_end(key)
        return r
    pyrender = _pyrender()
    while len(_renderers) >= _CACHE_SIZE:
        _, old = _renderers.popitem(last=False)
        _delete(old)
    try:
        r = pyrender.OffscreenRenderer(int(width), int(height))
    except Exception as err:  # EGL/OSMesa context creation: any failure means "no platform"
        raise _missing_platform(f"context creation failed: {_first_line(err)}") from None
    _renderers[key] = r
    _frames[key] = 0
    return r


def _delete(r):
    try:
        r.delete()
    except Exception:  # a context that is already gone at interpreter exit
        pass


def _recycle(width, height):
    """Count a frame; on OSMesa, retire the context after _OSMESA_FRAMES frames.

    Mesa's OSMesa keeps about 3.4 MB per frame drawn (measured with Mesa 22.3, at 320 and 1600
    pixels alike) until its context is destroyed; the freed memory is then reused, so RSS stays
    within about 40 MB of the first frame. A new context costs about 0.2 s.
    """
    key = (PLATFORM, int(width), int(height))
    _frames[key] = _frames.get(key, 0) + 1
    if PLATFORM == "osmesa" and _frames[key] >= _OSMESA_FRAMES and key in _renderers:
        _delete(_renderers.pop(key))
        _frames[key] = 0


def close():
    """Delete every cached renderer and its OpenGL context (also done at interpreter exit)."""
    while _renderers:
        _, r = _renderers.popitem()
        _delete(r)


atexit.register(close)

# ---------------------------------------------------------------------------------------------
# Colours


def _cmap(cmap):
    import matplotlib

    return matplotlib.colormaps[cmap] if isinstance(cmap, str) else cmap


def colorize(values, cmap="viridis", clip=None, nan_color=_NAN_GREY):
    """Map a scalar field to RGBA colours through a matplotlib colormap.

    Parameters
    ----------
    values : (n,) array_like of float
        The field. NaN entries get ``nan_color``; +-inf are clipped to the range's ends.
    cmap : str or matplotlib Colormap
    clip : (lo, hi) or None
        Values are clipped to ``[lo, hi]`` and then normalised, so ``lo`` maps to the colormap's
        first colour and ``hi`` to its last (the original coursework's figures clip curvature to
        +-3 or +-5 this way). ``None``: the finite minimum and maximum of ``values``. A constant
        field (``lo == hi``) maps to the colormap's middle.
    nan_color : (3,) float in [0, 1]

    Returns
    -------
    rgba : (n, 4) float64 array in [0, 1]
    """
    v = np.asarray(values, dtype=np.float64).reshape(-1)
    lo, hi = _clip_range(v, clip)
    nan = np.isnan(v)
    t = np.full(v.shape, 0.5)
    if hi > lo:
        t = (np.clip(np.where(nan, lo, v), lo, hi) - lo) / (hi - lo)
    rgba = np.asarray(_cmap(cmap)(t), dtype=np.float64).reshape(-1, 4)
    rgba[nan, :3] = nan_color
    rgba[nan, 3] = 1.0
    return rgba


def _clip_range(v, clip):
    if clip is not None:
        lo, hi = (float(c) for c in clip)
        if not (np.isfinite(lo) and np.isfinite(hi)) or hi < lo:
            raise ValueError(f"clip must be a finite (lo, hi) with lo <= hi, got {clip!r}")
        return lo, hi
    finite = v[np.isfinite(v)]
    if finite.size == 0:
        return 0.0, 0.0
    return float(finite.min()), float(finite.max())


def _rgb_array(c, what):
    c = np.asarray(c)
    if c.dtype == np.uint8:
        return c[:, :3].astype(np.float64) / 255.0
    c = c[:, :3].astype(np.float64)
    if not np.all(np.isfinite(c)):
        raise ValueError(f"{what} colours contain NaN or inf")
    return np.clip(c, 0.0, 1.0)


def _colors(colors, n, m, cmap, clip):
    """Return (rgb, per) with rgb (n|m, 3) sRGB floats and per in {"vertex", "face"}, or None."""
    if colors is None:
        return None, "vertex"
    c = np.asarray(colors)
    if c.ndim == 1 and c.shape[0] in (n, m):
        return colorize(c, cmap, clip)[:, :3], "vertex" if c.shape[0] == n else "face"
    if c.ndim == 2 and c.shape[0] in (n, m) and c.shape[1] in (3, 4):
        per = "vertex" if c.shape[0] == n else "face"
        return _rgb_array(c, per), per
    raise ValueError(
        f"colors must be (n,) or (m,) scalars or (n|m, 3|4) RGB(A) with n={n} vertices and "
        f"m={m} faces, got shape {c.shape}"
    )


# ---------------------------------------------------------------------------------------------
# Geometry of a frame


def _check_mesh(V, F):
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3:
        raise MeshError(f"mesh: V must be (n, 3), got shape {V.shape}")
    if F.ndim != 2 or F.shape[1] != 3 or not np.issubdtype(F.dtype, np.integer):
        if F.size == 0:
            F = F.reshape(0, 3).astype(np.int64)
        else:
            raise MeshError(f"mesh: F must be an (m, 3) integer array, got {F.dtype} {F.shape}")
    F = F.astype(np.int64, copy=False)
    if F.size and (F.min() < 0 or F.max() >= len(V)):
        raise MeshError(f"mesh: face indices outside 0..{len(V) - 1}")
    if F.size and not np.all(np.isfinite(V[F])):
        raise MeshError("mesh: vertex positions contain NaN or inf")
    return V, F


def _view_angles(view):
    if isinstance(view, str):
        try:
            return VIEWS[view]
        except KeyError:
            raise ValueError(
                f"unknown view {view!r}; use one of {sorted(VIEWS)} or (azimuth, elevation)"
            ) from None
    az, el = (float(a) for a in view)
    return az, el


def _camera_rotation(az_deg, el_deg):
    """Camera-to-world rotation (columns: right, up, towards the viewer)."""
    az, el = math.radians(az_deg), math.radians(el_deg)
    back = np.array([math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])
    # the right vector stays horizontal, which keeps "top" and "bottom" well defined
    right = np.array([math.cos(az), 0.0, -math.sin(az)])
    up = np.cross(back, right)
    return np.column_stack([right, up, back])


def _frame(V, F, size, view, fill):
    """Camera pose, vertical fov, aspect, distance and bounding radius for one frame.

    The camera aims at the bounding-box centre of the used vertices. Its distance is the least
    at which every vertex projects inside ``fill`` of the image in each named view (and in
    ``view`` itself), so all named views of a mesh share one distance and scale, and the mesh is
    never clipped.
    """
    used = V[np.unique(F)]
    center = 0.5 * (used.min(axis=0) + used.max(axis=0))
    P = used - center
    radius = float(np.linalg.norm(P, axis=1).max())
    if not radius > 0 or not np.isfinite(radius):
        raise RenderError("mesh rendered nothing (empty or degenerate mesh?): zero extent")
    w, h = size
    aspect = w / h
    tan_short = math.tan(_YFOV_SHORT / 2)
    tan_y = tan_short if w >= h else tan_short / aspect
    tan_x = tan_y * aspect
    az_el = _view_angles(view)
    dist = 0.0
    for angles in {*VIEWS.values(), az_el}:
        Q = P @ _camera_rotation(*angles)  # camera coordinates: x right, y up, z to the eye
        # |x| / (d - z) <= fill * tan_x  <=>  d >= z + |x| / (fill * tan_x); same for y
        need = Q[:, 2] + np.maximum(np.abs(Q[:, 0]) / tan_x, np.abs(Q[:, 1]) / tan_y) / fill
        dist = max(dist, float(need.max()))
    dist = max(dist, 1.05 * radius)  # the eye stays outside the mesh whatever fill says
    R = _camera_rotation(*az_el)
    pose = np.eye(4)
    pose[:3, :3] = R
    pose[:3, 3] = center + dist * R[:, 2]
    return pose, 2 * math.atan(tan_y), aspect, dist, radius


def _two_sided(V, F):
    """Faces to draw culled, as (F_front, F_back or None).

    A consistently oriented closed mesh needs one side; an inward-facing one is flipped. Open,
    non-manifold or inconsistently oriented meshes get a reversed copy too, so whichever side
    faces the camera is lit with a normal towards it.
    """
    n = int(F.max()) + 1
    H = halfedges(F)
    directed = H[:, 0] * n + H[:, 1]  # one integer per directed edge: faster than rows
    undirected = np.minimum(H[:, 0], H[:, 1]) * n + np.maximum(H[:, 0], H[:, 1])
    _, counts = np.unique(undirected, return_counts=True)
    consistent = np.unique(directed).size == directed.size
    if consistent and bool(np.all(counts == 2)):
        P = V[F]
        volume = np.einsum("ij,ij->i", P[:, 0], np.cross(P[:, 1], P[:, 2])).sum()
        return (F[:, ::-1] if volume < 0 else F), None
    return F, F[:, ::-1]


def _light_nodes(pyrender, rig, R):
    ambient, lights = _RIGS[rig]
    nodes = []
    for direction, share in lights:
        z = R @ (np.asarray(direction) / np.linalg.norm(direction))
        # any frame whose +z points at the light: pyrender lights shine along -z
        helper = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
        x = np.cross(helper, z)
        x /= np.linalg.norm(x)
        pose = np.eye(4)
        pose[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        light = pyrender.DirectionalLight(color=np.ones(3), intensity=share / _BRDF)
        nodes.append((light, pose))
    return ambient, nodes


def _primitives(pyrender, V, F, rgb, per, shading):
    """pyrender primitives of the surface (both sides when needed) with linearised colours."""
    material = pyrender.MetallicRoughnessMaterial(
        baseColorFactor=(1.0, 1.0, 1.0, 1.0) if rgb is not None else (*np.power(_GREY, _GAMMA), 1),
        metallicFactor=0.0,
        roughnessFactor=1.0,
        doubleSided=False,
    )
    lin = None if rgb is None else np.power(rgb, _GAMMA)
    front, back = _two_sided(V, F)
    prims = []
    for faces in (front, back):  # the reversed copy's normals come out reversed too
        if faces is None:
            continue
        if shading == "smooth" and per == "vertex":
            N = vertex_normals(V, faces)
            N[~np.any(N, axis=1)] = (0.0, 0.0, 1.0)  # unused or degenerate: any unit vector
            P, idx, C = V, faces, lin
        else:
            # corners duplicated: a normal (flat) or a colour (per face) per corner
            P = V[faces].reshape(-1, 3)
            idx = np.arange(3 * len(faces), dtype=np.int64).reshape(-1, 3)
            if shading == "flat":
                N = np.repeat(face_normals(V, faces), 3, axis=0)
            else:
                N = vertex_normals(V, faces)[faces].reshape(-1, 3)
            N[~np.any(N, axis=1)] = (0.0, 0.0, 1.0)
            if lin is None:
                C = None
            elif per == "face":
                C = np.repeat(lin, 3, axis=0)
            else:
                C = lin[faces].reshape(-1, 3)
        if C is not None:
            C = np.column_stack([C, np.ones(len(C))]).astype(np.float32)
        prims.append(
            pyrender.Primitive(
                positions=P.astype(np.float32),
                normals=N.astype(np.float32),
                color_0=C,
                indices=idx.astype(np.uint32),
                material=material,
            )
        )
    return prims


def _wire_primitive(pyrender, V, F, cam_pos, radius):
    E = edges(F)
    P = V[E].reshape(-1, 3)
    # pulled slightly towards the eye so the surface does not z-fight the lines
    toward = cam_pos - P
    P = P + (2e-3 * radius) * toward / np.linalg.norm(toward, axis=1, keepdims=True)
    material = pyrender.MetallicRoughnessMaterial(
        baseColorFactor=(*np.power(_EDGE_COLOR, _GAMMA), 1.0),
        metallicFactor=0.0,
        roughnessFactor=1.0,
    )
    return pyrender.Primitive(positions=P.astype(np.float32), mode=1, material=material)


def render(
    V,
    F,
    colors=None,
    *,
    view="front",
    size=(800, 800),
    background="white",
    shading="smooth",
    wireframe=False,
    cmap="viridis",
    clip=None,
    light="auto",
    fill=0.85,
):
    """Render a triangle mesh offscreen to an RGBA image.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        Counter-clockwise seen from outside; either orientation renders correctly (both sides
        are lit), only the lighting of a closed mesh assumes one consistent orientation.
    colors : None, (n,) or (m,) float, or (n, 3|4) / (m, 3|4) RGB(A)
        None: a neutral light grey. A scalar field per vertex (n,) or per face (m,) is mapped
        by :func:`colorize` with ``cmap`` and ``clip``; NaN values show as mid grey. RGB(A) per
        vertex or per face: floats in [0, 1] or uint8 (alpha is ignored: surfaces are opaque).
        If n == m the array is taken per vertex.
    view : str or (azimuth, elevation)
        One of :data:`VIEWS` ("front": camera on +z looking down -z with y up; "back", "left",
        "right", "top", "bottom", "iso"), or angles in degrees. Every view is at the same
        distance, so images of one mesh share a scale.
    size : (width, height) in pixels
    background : "white" or "transparent"
        Transparent gives alpha 0 off the mesh and antialiased alpha on its silhouette.
    shading : "smooth" or "flat"
        Smooth interpolates area-weighted vertex normals; flat uses one normal per face.
    wireframe : bool
        Overlay the edges as thin dark lines.
    cmap : str or matplotlib Colormap
    clip : (lo, hi) or None
        Colour range of a scalar field, see :func:`colorize`.
    light : "auto", "soft", "rig" or "none"
        "soft": mostly ambient with one mild light near the eye, so a colour field keeps its
        colormap colours (each pixel between 0.66 and 1.0 times its colour). "rig": a key, fill
        and rim light for plain shapes. "none": unshaded colours. "auto": "rig" without
        ``colors``, "soft" with.
    fill : float
        Share of the shorter image side spanned by the mesh's bounding sphere.

    Returns
    -------
    rgba : (height, width, 4) uint8 array

    Raises
    ------
    RenderError
        No OpenGL platform could be opened (one line naming the packages), or the frame
        shows nothing (empty or degenerate mesh).
    meshlap.mesh.MeshError
        V or F malformed (shapes, indices, non-finite positions).
    """
    V, F = _check_mesh(V, F)
    if F.shape[0] == 0:
        raise RenderError("mesh rendered nothing (empty or degenerate mesh?): no faces")
    if background not in ("white", "transparent"):
        raise ValueError(f"background must be 'white' or 'transparent', got {background!r}")
    if shading not in ("smooth", "flat"):
        raise ValueError(f"shading must be 'smooth' or 'flat', got {shading!r}")
    if light == "auto":
        light = "rig" if colors is None else "soft"
    if light not in _RIGS:
        raise ValueError(f"light must be one of {['auto', *_RIGS]}, got {light!r}")
    w, h = (int(s) for s in size)
    if w < 1 or h < 1:
        raise ValueError(f"size must be positive (width, height), got {size!r}")
    rgb, per = _colors(colors, len(V), len(F), cmap, clip)
    pose, yfov, aspect, dist, radius = _frame(V, F, (w, h), view, fill)

    pyrender = _pyrender()
    scene = pyrender.Scene(bg_color=(0.0, 0.0, 0.0, 0.0), ambient_light=(1.0, 1.0, 1.0))
    prims = _primitives(pyrender, V, F, rgb, per, shading)
    scene.add(pyrender.Mesh(prims))
    if wireframe:
        scene.add(pyrender.Mesh([_wire_primitive(pyrender, V, F, pose[:3, 3], radius)]))
    ambient, lights = _light_nodes(pyrender, light, pose[:3, :3])
    scene.ambient_light = np.full(3, ambient)
    for node_light, light_pose in lights:
        scene.add(node_light, pose=light_pose)
    camera = pyrender.PerspectiveCamera(
        yfov=yfov,
        aspectRatio=aspect,
        znear=max(dist - 1.5 * radius, 1e-3 * dist),
        zfar=dist + 1.5 * radius,
    )
    scene.add(camera, pose=pose)

    s = _SUPERSAMPLE
    r = _renderer(w * s, h * s)
    try:
        color, depth = r.render(scene, flags=pyrender.RenderFlags.RGBA)
    except Exception as err:
        raise RenderError(f"rendering on {PLATFORM} failed: {_first_line(err)}") from None
    finally:
        _recycle(w * s, h * s)
    return _finish(color, depth, (w, h), s, background)


def _finish(color, depth, size, s, background):
    """Premultiplied box downsample, then composite; alpha from the depth buffer."""
    w, h = size
    mask = depth > 0
    if not mask.any():
        raise RenderError("mesh rendered nothing (empty or degenerate mesh?)")
    prem = color[..., :3].astype(np.float32) / 255.0
    if color.shape[2] == 4 and PLATFORM != "osmesa":
        # multisampled coverage; the clear colour is black with alpha 0, so the colour is
        # already premultiplied by it
        alpha = color[..., 3].astype(np.float32) / 255.0
    else:
        alpha = mask.astype(np.float32)
        prem *= alpha[..., None]
    prem, a = _box(prem, s), _box(alpha, s)
    out = np.empty((h, w, 4))
    if background == "white":
        out[..., :3] = prem + (1.0 - a)[..., None]
        out[..., 3] = 1.0
    else:
        out[..., :3] = np.divide(prem, a[..., None], out=np.ones_like(prem), where=a[..., None] > 0)
        out[..., 3] = a
    return np.clip(np.rint(out * 255.0), 0, 255).astype(np.uint8)


def _box(img, s):
    """Mean over s x s pixel blocks (the same box filter as PIL's reduce, without a copy)."""
    out = np.zeros_like(img[::s, ::s])
    for i in range(s):  # s * s strided slices, not a loop over pixels
        for j in range(s):
            out += img[i::s, j::s]
    return out / (s * s)


# ---------------------------------------------------------------------------------------------
# Files and figures


def _atomic_write(path, write):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def save_png(path, rgba):
    """Write an (h, w, 3|4) uint8 image as PNG atomically (temporary file, then rename)."""
    from PIL import Image

    img = np.asarray(rgba)
    if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
        raise ValueError(f"save_png needs an (h, w, 3|4) uint8 image, got {img.dtype} {img.shape}")
    return _atomic_write(path, lambda tmp: Image.fromarray(img).save(tmp, format="PNG"))


def _as_image(item, size):
    if isinstance(item, np.ndarray) and item.ndim == 3:
        img = item
    elif isinstance(item, dict):
        kw = dict(item)
        V, F = kw.pop("V"), kw.pop("F")
        kw.setdefault("size", size)
        img = render(V, F, kw.pop("colors", None), **kw)
    elif isinstance(item, (tuple, list)) and 2 <= len(item) <= 4:
        V, F, *rest = item
        colors = rest[0] if rest else None
        kw = dict(rest[1]) if len(rest) > 1 else {}
        kw.setdefault("size", size)
        img = render(V, F, colors, **kw)
    else:
        raise ValueError(
            "panel items must be images (h, w, 3|4) or specs (V, F[, colors[, kwargs]]) or dicts "
            f"with V and F, got {type(item).__name__}"
        )
    img = np.asarray(img)
    if img.dtype != np.uint8:
        img = np.clip(np.rint(np.asarray(img, dtype=np.float64) * 255), 0, 255).astype(np.uint8)
    if img.shape[2] == 4:  # onto the white page
        a = img[..., 3:].astype(np.float64) / 255.0
        img = np.rint(img[..., :3] * a + 255.0 * (1.0 - a)).astype(np.uint8)
    return img


def panel(
    items,
    *,
    ncols=None,
    titles=None,
    suptitle=None,
    colorbar=None,
    size=(600, 600),
    path=None,
    dpi=200,
    fontsize=11,
):
    """Compose rendered meshes into one figure: a grid of images, titles and a colour bar.

    Each cell is ``size`` pixels and images are shown pixel for pixel when saved at ``dpi``,
    so the PNG is sharp: its width is ``ncols * size[0]`` plus the colour bar strip, its height
    ``nrows * size[1]`` plus title strips.

    Parameters
    ----------
    items : sequence
        Each an image ((h, w, 3|4) uint8, e.g. from :func:`render`; transparent pixels show the
        white page), a spec ``(V, F)``, ``(V, F, colors)`` or ``(V, F, colors, render_kwargs)``,
        or a dict ``dict(V=..., F=..., colors=..., **render_kwargs)``; specs are rendered at
        ``size`` unless their kwargs say otherwise.
    ncols : int, optional
        Default: all in one row up to 4, then rows of 4.
    titles : sequence of str, optional
        One per item, above it.
    suptitle : str, optional
    colorbar : dict, optional
        ``dict(cmap="viridis", clip=(lo, hi), label="H", extend="neither", ticks=None,
        ticklabels=None)`` (``ticklabels`` replaces the numbers, e.g. ``["low", "high"]``): a
        vertical colour bar on the right whose ends are ``lo`` and ``hi`` (the clipped range the
        images were coloured with). ``extend="both"`` draws pointed ends to say values beyond
        were clipped. ``ticks`` default to five evenly spaced values from lo to hi.
    size : (width, height)
        Pixels per cell.
    path : str or Path, optional
        Save as PNG at ``dpi`` (atomically).
    dpi : int
    fontsize : float
        Title size in points; the suptitle is 1.2 times larger.

    Returns
    -------
    fig : matplotlib.figure.Figure
        Not registered with pyplot (so figures made in a loop are freed); in a notebook it shows
        as a cell's last expression or with ``display(fig)``.
    """
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    items = list(items)
    if not items:
        raise ValueError("panel needs at least one item")
    n = len(items)
    if titles is not None and len(titles) != n:
        raise ValueError(f"panel got {n} items but {len(titles)} titles")
    ncols = int(ncols) if ncols else min(n, 4)
    nrows = math.ceil(n / ncols)
    images = [_as_image(item, size) for item in items]
    cw, ch = (int(s) for s in size)

    pt = dpi / 72.0  # pixels per point
    # Room for the tallest title: 1.25 line heights a line, plus some air.
    lines = max((str(t).count("\n") + 1 for t in titles if t), default=1) if titles else 1
    title_px = math.ceil((1.25 * lines + 0.75) * fontsize * pt) if titles is not None else 0
    sup_px = math.ceil(2.4 * fontsize * pt) if suptitle else 0
    margin = math.ceil(6 * pt)
    grid_w, grid_h = ncols * cw, nrows * (ch + title_px)
    H = grid_h + sup_px + 2 * margin
    fig = Figure(figsize=(1, 1), dpi=dpi, facecolor="white")

    # every element is placed in pixels; place(W) converts to figure fractions once the width
    # (which depends on the colour bar's measured labels) is known
    rects = []
    for k, img in enumerate(images):
        row, col = divmod(k, ncols)
        x0 = margin + col * cw
        y_top = margin + sup_px + row * (ch + title_px) + title_px
        ax = fig.add_axes([0, 0, 1, 1])
        ax.imshow(img, interpolation="antialiased")
        ax.set_axis_off()
        rects.append((ax, (x0, y_top, cw, ch)))
        if titles is not None and titles[k]:
            t = fig.text(0, 0, titles[k], ha="center", va="bottom", fontsize=fontsize)
            rects.append((t, (x0 + cw / 2, y_top - 0.2 * title_px)))
    if suptitle:
        t = fig.text(
            0, 0, suptitle, ha="center", va="top", fontsize=1.2 * fontsize, fontweight="bold"
        )
        rects.append((t, None))
    bar = None
    if colorbar:
        cb = dict(colorbar)
        lo, hi = _clip_range(np.zeros(0), cb["clip"])
        bar_h = 0.8 * (grid_h - title_px)
        bar_rect = (
            margin + grid_w + 2 * pt * fontsize / 3,
            margin + sup_px + title_px + 0.1 * (grid_h - title_px),
            1.2 * fontsize * pt,
            bar_h,
        )
        cax = fig.add_axes([0, 0, 1, 1])
        rects.append((cax, bar_rect))
        ticks = cb.get("ticks")
        ticks = np.linspace(lo, hi, 5) if ticks is None else np.asarray(ticks, dtype=float)
        mappable = ScalarMappable(Normalize(lo, hi), _cmap(cb.get("cmap", "viridis")))
        bar = fig.colorbar(mappable, cax=cax, extend=cb.get("extend", "neither"), ticks=ticks)
        bar.ax.tick_params(labelsize=0.9 * fontsize)
        if cb.get("ticklabels") is not None:  # e.g. ["low", "high"] for per-panel ranges
            bar.ax.set_yticklabels(list(cb["ticklabels"]))
        else:
            bar.ax.yaxis.set_major_formatter(_tick_formatter(ticks))
        if cb.get("label"):
            bar.set_label(cb["label"], fontsize=fontsize)

    def place(W):
        fig.set_size_inches(W / dpi, H / dpi)
        for obj, r in rects:
            if r is None:  # the suptitle
                obj.set_position((0.5, 1 - (margin + 0.15 * sup_px) / H))
            elif len(r) == 2:
                obj.set_position((r[0] / W, 1 - r[1] / H))
            else:
                x, y, w, h = r
                obj.set_position([x / W, 1 - (y + h) / H, w / W, h / H])

    W = grid_w + 2 * margin
    place(W)
    if bar is not None:
        # widen the figure until the colour bar's ticks and label fit inside it
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = FigureCanvasAgg(fig)
        for _ in range(3):
            extent = bar.ax.get_tightbbox(canvas.get_renderer())
            overflow = math.ceil(extent.x1 - (W - margin))
            if overflow <= 0:
                break
            W += overflow
            place(W)
    if path is not None:
        _atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format="png", facecolor="white"))
    return fig


def _tick_formatter(ticks):
    """One number of decimals for all ticks: the fewest that show each tick exactly, at most
    one more than the tick spacing needs (so 0.033, 0.071, 0.110 and -3.0, -1.5, 0.0)."""
    from matplotlib.ticker import FuncFormatter

    ticks = np.asarray(ticks, dtype=float)
    span = float(np.ptp(ticks)) if ticks.size > 1 else abs(float(ticks[0])) if ticks.size else 1.0
    step = span / max(ticks.size - 1, 1) or 1.0
    cap = int(np.clip(1 - math.floor(math.log10(step)), 0, 8))
    scale = max(float(np.abs(ticks).max()), 1e-300) if ticks.size else 1.0
    decimals = next(
        (d for d in range(cap + 1) if np.all(np.abs(np.round(ticks, d) - ticks) <= 1e-9 * scale)),
        cap,
    )

    def fmt(x, _pos):
        text = f"{x:.{decimals}f}"
        if float(text) == 0:
            text = text.lstrip("-")  # no "-0.0"
        return text.replace("-", "\u2212")

    return FuncFormatter(fmt)
