"""Offscreen frames of triangle meshes: camera, lights and pyrender primitives.

``render`` turns ``(V, F)`` and an optional colour field into an ``(h, w, 4)`` uint8 RGBA image.
The OpenGL platform and the renderer cache are in :mod:`meshlap.report.gl`; colours in
:mod:`meshlap.report.colors`; laying frames out as a figure in :mod:`meshlap.report.figures`.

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
A frame already drawn in this process (the same arrays and options, by content) is not drawn
again: a figure that repeats panels of another reuses them (a copy of the kept frame).
"""

from __future__ import annotations

import hashlib
import io
import math
import os
import subprocess
import sys
import tempfile
import warnings
from collections import OrderedDict

import numpy as np

from meshlap.geometry import face_normals, vertex_normals
from meshlap.report import gl
from meshlap.report.colors import NAN_GREY, mesh_colors
from meshlap.report.gl import RenderError
from meshlap.topology import edge_keys, edges, halfedges
from meshlap.validation import validate

__all__ = ["VIEWS", "RenderError", "render", "show"]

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
    undirected = edge_keys(H[:, 0], H[:, 1], n)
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
    *,
    colors=None,
    view="front",
    size=(800, 800),
    background="white",
    shading="smooth",
    wireframe=False,
    cmap="viridis",
    clip=None,
    light="auto",
    fill=0.85,
    nan_color=NAN_GREY,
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
        by :func:`colorize` with ``cmap`` and ``clip``; NaN values show as ``nan_color`` (mid
        grey by default). RGB(A) per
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
    nan_color : (3,) float in [0, 1]
        Colour of NaN values (e.g. :data:`meshlap.report.colors.NAN_BOUNDARY` for the vertices
        a field leaves out, on a diverging map whose middle is grey).

    Returns
    -------
    rgba : (height, width, 4) uint8 array

    Raises
    ------
    RenderError
        No OpenGL platform could be opened (one line naming the packages), or the frame
        shows nothing (empty or degenerate mesh).
    meshlap.errors.MeshError
        V or F malformed (shapes, indices, non-finite positions, no faces).
    """
    V, F = validate(V, F)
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
    key = _frame_key(V, F, colors, (view, (w, h), background, shading, bool(wireframe), cmap,
                                    clip, light, fill, nan_color))
    if key is not None and key in _FRAMES:
        _FRAMES.move_to_end(key)
        return _FRAMES[key].copy()
    rgb, per = mesh_colors(colors, len(V), len(F), cmap, clip, nan_color=nan_color)
    pose, yfov, aspect, dist, radius = _frame(V, F, (w, h), view, fill)

    pyrender = gl.pyrender_module()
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
    r = gl.renderer(w * s, h * s)
    try:
        color, depth = r.render(scene, flags=pyrender.RenderFlags.RGBA)
    except Exception as err:
        raise RenderError(f"rendering on {gl.PLATFORM} failed: {gl.first_line(err)}") from None
    finally:
        gl.count_frame(w * s, h * s)
    out = _finish(color, depth, (w, h), s, background)
    if key is not None:
        _keep_frame(key, out)
    return out


# Frames already drawn, by the content of everything that decides their pixels: a figure that
# shows the same panels again (a report grid joined from per-mesh grids) reuses them instead of
# drawing them twice. The last _FRAMES_BYTES of frames are kept; a hit returns a copy.
_FRAMES: OrderedDict = OrderedDict()
_FRAMES_BYTES = 96 * 2**20


def _frame_key(V, F, colors, options):
    """A digest of the frame's inputs, or None when one has no plain value to key on (a
    Colormap object, colours of object dtype)."""
    if not isinstance(options[5], str):  # cmap given as a matplotlib object
        return None
    h = hashlib.blake2b(digest_size=20)
    arrays = [V, F] if colors is None else [V, F, np.asarray(colors)]
    for a in arrays:
        if a.dtype == object:
            return None
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape};".encode())
        h.update(a.view(np.uint8).reshape(-1) if a.size else b"")
    h.update(repr((gl.PLATFORM, colors is None, options)).encode())
    return h.digest()


def _keep_frame(key, image):
    _FRAMES[key] = image.copy()
    while len(_FRAMES) > 1 and sum(f.nbytes for f in _FRAMES.values()) > _FRAMES_BYTES:
        _FRAMES.popitem(last=False)


def _finish(color, depth, size, s, background):
    """Premultiplied box downsample, then composite; alpha from the depth buffer."""
    w, h = size
    mask = depth > 0
    if not mask.any():
        raise RenderError("mesh rendered nothing (empty or degenerate mesh?)")
    prem = color[..., :3].astype(np.float32) / 255.0
    if color.shape[2] == 4 and gl.PLATFORM != "osmesa":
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
# Interactive use


def show(V, F, *, colors=None, views=("front", "iso"), size=(400, 400), viewer="auto",
         cmap="viridis", clip=None, **render_kwargs):
    """Show a mesh from several views: inline in a notebook, and in pyrender's viewer.

    The views are rendered offscreen (:func:`render`, so this works on a headless server) and
    displayed side by side as one PNG in the notebook's output. When a display is present
    (``DISPLAY`` or ``WAYLAND_DISPLAY`` set, or macOS/Windows) pyrender's interactive viewer
    opens too, in a process of its own: the notebook's kernel keeps its offscreen OpenGL
    platform and is never blocked by the window. Close the window to end that process.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    colors, cmap, clip
        As for :func:`render`: None, a scalar field per vertex or face, or RGB(A) colours.
    views : sequence of str or (azimuth, elevation)
        One frame each, left to right (see :data:`VIEWS`); they share one camera distance.
    size : (width, height)
        Pixels of each frame.
    viewer : "auto", True or False
        "auto": open the viewer when a display is present. True: open it or raise.
    **render_kwargs
        Further options of :func:`render` (``wireframe``, ``shading``, ``light``, ...).

    Returns
    -------
    None. Outside IPython nothing is displayed inline (a warning says so unless the viewer
    opened); use :func:`render` and :func:`meshlap.report.figures.save_png` in scripts.

    Raises
    ------
    RenderError
        ``viewer=True`` without a display, or no OpenGL platform for the offscreen frames.
    """
    V, F = validate(V, F)
    if viewer not in ("auto", True, False):
        raise ValueError(f"viewer: {viewer!r} is not one of 'auto', True, False")
    views = [views] if isinstance(views, str) else list(views)
    if not views:
        raise ValueError("views: give at least one view")
    display = _display_present()
    if viewer is True and not display:
        raise RenderError("show: no display for pyrender's viewer (DISPLAY is not set); "
                          "use viewer='auto' or False on a headless machine")
    strip = _strip(V, F, colors=colors, views=views, size=size, cmap=cmap, clip=clip,
                   **render_kwargs)
    inline = _display_inline(strip)
    opened = False
    if viewer is True or (viewer == "auto" and display):
        rgb, per = mesh_colors(colors, len(V), len(F), cmap, clip)
        _open_viewer(V, F, rgb, per, size)
        opened = True
    if not inline and not opened:
        warnings.warn("show: not in a notebook and no display, so nothing was shown; use "
                      "render() and figures.save_png() in a script", UserWarning, stacklevel=2)


def _strip(V, F, *, views, size, **kwargs):
    """The frames of ``views`` side by side, one (h, w * len(views), 4) uint8 image."""
    return np.concatenate([render(V, F, view=v, size=size, **kwargs) for v in views], axis=1)


def _display_present():
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def _display_inline(rgba):
    """Display an image as a notebook output; False when not running under IPython."""
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
    except ImportError:
        return False
    if get_ipython() is None:
        return False
    from PIL import Image as PILImage

    buffer = io.BytesIO()
    PILImage.fromarray(rgba).save(buffer, format="PNG")
    display(Image(data=buffer.getvalue(), format="png"))
    return True


# pyrender is imported before meshlap so that PyOpenGL takes the window system's platform (GLX,
# WGL, CGL), not the offscreen one meshlap.report.gl asks for.
_VIEWER = """
import os, sys
import numpy as np
import pyrender
data = dict(np.load(sys.argv[1]))
os.unlink(sys.argv[1])
from meshlap.report.render import _primitives
rgb = data.get("rgb")
scene = pyrender.Scene(bg_color=(1.0, 1.0, 1.0, 1.0), ambient_light=(0.3, 0.3, 0.3))
scene.add(pyrender.Mesh(_primitives(pyrender, data["V"], data["F"], rgb, str(data["per"]),
                                    "smooth")))
pyrender.Viewer(scene, viewport_size=tuple(int(s) for s in data["size"]),
                use_raymond_lighting=True, window_title="meshlap")
"""


def _open_viewer(V, F, rgb, per, size):
    """Start pyrender's viewer on the mesh in a new process; returns the Popen."""
    fd, path = tempfile.mkstemp(prefix="meshlap-view-", suffix=".npz")
    os.close(fd)
    arrays = {"V": V, "F": F, "per": np.array(per), "size": np.asarray(size, dtype=np.int64)}
    if rgb is not None:
        arrays["rgb"] = rgb
    np.savez(path, **arrays)
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    return subprocess.Popen([sys.executable, "-c", _VIEWER, path], env=env,
                            stdin=subprocess.DEVNULL, start_new_session=True)
