"""Interactive meshes for the notebooks and the HTML edition: rotate, zoom, switch the field.

``view(V, F, {"H": H, "K": K})`` returns a :class:`MeshView` that a notebook shows as a
rotatable WebGL mesh (plotly's ``Mesh3d``) with a drop-down to switch between the named fields
and a colour bar with numeric ticks. JupyterLab and VS Code draw it through plotly's mime
renderer; the exported HTML (``make html``) draws it from the same output's HTML part, with one
copy of plotly.js for the whole edition.

The colours are those of the PNG figures: each field goes through
:func:`meshlap.report.colors.scaled` (the same log or asinh scale), the same robust
:func:`~meshlap.report.colors.clip_range` and the same :func:`~meshlap.report.colors.colorize`
(NaN grey included), and the colours are handed to WebGL per vertex (or per face), so a vertex
has the same colour in the PNG and in the view, up to shading. The colour bar is ticked like the
figures' (:func:`meshlap.report.figures.colorbar_ticks`: numbers in the field's units, placed on
its colour scale).

Why plotly (measured on this machine, one run each; a torus of 50,000 and 499,280 faces):

* a self-contained plotly page (one field) is 6.6 MB and 26.5 MB, 4.8 MB of it plotly.js, which
  the edition ships once; this module's view with two fields, float32 positions and one mesh
  repainted by the drop-down is 2.1 MB at 50,000 faces, and 3.5 MB at 499,280 faces decimated
  to 85,310 for display (20.6 MB undecimated);
* k3d's snapshot is 1.6 MB and 6.2 MB: its zlib-compressed arrays are smaller (0.47 MB of
  data at 50,000 faces), but each snapshot is a page of its own carrying k3d's script (1.1 MB),
  it has no field drop-down, and in JupyterLab and VS Code k3d needs ipywidgets and a live
  kernel, where plotly's mime type renders in both without one;
* PyVista's ``export_html`` needs VTK and trame: 622 MB installed (VTK alone 589 MB) against
  plotly's 70 MB (with narwhals) and k3d's 16 MB (plus ipywidgets).

Large meshes are decimated for display only (vertex clustering, said in the title, above
``max_faces``); every number is computed on the full mesh and the colour range is the full
field's.
"""

from __future__ import annotations

import math

import numpy as np

from meshlap.errors import MeshError
from meshlap.geometry import face_areas
from meshlap.report.colors import (
    NAN_GREY,
    check_clip,
    clip_range,
    colorize,
    is_constant,
    scaled,
)
from meshlap.report.figures import colorbar_ticks
from meshlap.report.render import VIEWS
from meshlap.report.results import format_number
from meshlap.validation import check_choice, check_vertices, validate

__all__ = ["MeshView", "view", "decimate_for_display", "smoothing_views"]

#: plotly.js's mime type: JupyterLab (plotly's extension) and VS Code render it natively.
PLOTLY_MIME = "application/vnd.plotly.v1+json"

# Shading close to render()'s "soft" rig (mostly ambient, one light near the eye), so the
# colormap reads as in the PNGs.
_LIGHTING = dict(ambient=0.55, diffuse=0.5, specular=0.05, roughness=0.9, fresnel=0.0)

_OPTIONS = ("values", "cmap", "clip", "scale", "percentile", "symmetric", "floor", "label")


class MeshView:
    """An interactive mesh: shown by a notebook as its cell's value or with ``display()``.

    Attributes
    ----------
    figure : plotly.graph_objects.Figure
        The plotly figure, to save or adjust: the mesh (trace 0, painted with the first field;
        the drop-down repaints it) and one colour bar trace per field.
    fields : list of str
        The names in the drop-down, in order; the first is shown first.
    clips : dict name -> (lo, hi)
        The colour range of each field, in the field's units (the PNGs' ``ranges``).
    faces_shown : int
        Faces drawn (fewer than the mesh's when it was decimated for display).
    """

    def __init__(self, figure, fields, clips, faces_shown, div_id):
        self.figure = figure
        self.fields = fields
        self.clips = clips
        self.faces_shown = faces_shown
        self.div_id = div_id

    def to_html(self):
        """A ``<div>`` and a script that draws it with a ``Plotly`` already on the page."""
        import plotly.io as pio

        return pio.to_html(self.figure, full_html=False, include_plotlyjs=False,
                           div_id=self.div_id, config=_CONFIG, default_width="100%",
                           default_height=f"{self.figure.layout.height}px")

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {PLOTLY_MIME: {"data": self.figure.to_plotly_json()["data"],
                              "layout": self.figure.to_plotly_json()["layout"],
                              "config": _CONFIG},
                "text/html": self.to_html(),
                "text/plain": f"<MeshView {', '.join(self.fields) or 'grey'}: "
                              f"{self.faces_shown} faces>"}


_CONFIG = {"displaylogo": False, "responsive": True}


def _camera(view):
    """plotly's camera for a named view or (azimuth, elevation): y up, as in render()."""
    if isinstance(view, str):
        if view not in VIEWS:
            raise ValueError(f"views: unknown view {view!r}; use one of {sorted(VIEWS)} "
                             "or (azimuth, elevation)")
        az, el = VIEWS[view]
    else:
        az, el = (float(a) for a in view)
    az, el = math.radians(az), math.radians(el)
    back = np.array([math.sin(az) * math.cos(el), math.sin(el), math.cos(az) * math.cos(el)])
    eye = 1.9 * back
    # straight down the up axis plotly's turntable has no horizon: tilt by a hair
    if abs(back[1]) > 0.999:
        eye = eye + np.array([0.0, 0.0, 0.02])
    return dict(eye=dict(zip("xyz", (float(e) for e in eye), strict=True)),
                up=dict(x=0.0, y=1.0, z=0.0), center=dict(x=0.0, y=0.0, z=0.0))


def decimate_for_display(V, F, *, max_faces=100_000):
    """A coarser copy of a mesh for drawing only: ``(V_d, F_d, vertex_of, face_of)``.

    Vertex clustering on a uniform grid (cells grown until at most ``max_faces`` faces remain):
    each cell's vertices merge at their mean, faces that collapse are dropped. ``vertex_of``
    (n,) gives each original vertex's new index, ``face_of`` (m_d,) each kept face's original
    index, so per-vertex fields are averaged per cell and per-face fields are taken from the
    kept faces. The shape changes at the scale of a cell: never compute on the result.
    """
    V, F = validate(V, F)
    if len(F) <= max_faces:
        return V, F, np.arange(len(V)), np.arange(len(F))
    target_vertices = max(max_faces / 2.2, 4.0)
    cell = math.sqrt(float(face_areas(V, F).sum()) / target_vertices)
    lo = V.min(axis=0)
    for _ in range(30):
        keys = np.floor((V - lo) / cell).astype(np.int64)
        _, vertex_of = np.unique(keys, axis=0, return_inverse=True)
        vertex_of = vertex_of.reshape(-1)
        G = vertex_of[F]
        ok = (G[:, 0] != G[:, 1]) & (G[:, 1] != G[:, 2]) & (G[:, 0] != G[:, 2])
        # a face and its copies from other faces of the same three cells, drawn once
        _, first = np.unique(np.sort(G[ok], axis=1), axis=0, return_index=True)
        face_of = np.flatnonzero(ok)[np.sort(first)]
        if len(face_of) <= max_faces:
            break
        cell *= 1.15
    counts = np.bincount(vertex_of)
    Vd = np.stack([np.bincount(vertex_of, weights=V[:, k]) / counts for k in range(3)], axis=1)
    return Vd, vertex_of[F[face_of]], vertex_of, face_of


def _mean_per_cell(values, vertex_of, size):
    finite = np.isfinite(values)
    total = np.bincount(vertex_of, weights=np.where(finite, values, 0.0), minlength=size)
    count = np.bincount(vertex_of, weights=finite.astype(np.float64), minlength=size)
    out = np.full(size, np.nan)
    np.divide(total, count, out=out, where=count > 0)
    return out


def _hex(rgb):
    c = np.clip(np.rint(np.asarray(rgb) * 255), 0, 255).astype(np.int64)
    return [f"#{r:02x}{g:02x}{b:02x}" for r, g, b in c]


def _colorscale(cmap, stops=33):
    t = np.linspace(0.0, 1.0, stops)
    return [[float(x), c] for x, c in zip(t, _hex(colorize(t, cmap=cmap, clip=(0, 1))[:, :3]),
                                          strict=True)]


def _field_specs(fields, defaults):
    if fields is None:
        return []
    if not isinstance(fields, dict):
        fields = {defaults.get("label") or "field": fields}
    specs = []
    for name, spec in fields.items():
        spec = dict(spec) if isinstance(spec, dict) else {"values": spec}
        unknown = sorted(set(spec) - set(_OPTIONS))
        if unknown or "values" not in spec:
            raise ValueError(f"fields: {name!r} must be an array or a dict with 'values' and "
                             f"any of {list(_OPTIONS[1:])}, got keys {sorted(spec)}")
        specs.append((str(name), {**defaults, **spec}))
    return specs


def view(V, F, fields, *, views=("iso",), cmap="viridis", clip=None, scale="linear",
         percentile=98.0, symmetric=False, floor=None, title=None, max_faces=100_000,
         height=520):
    """A rotatable, zoomable mesh coloured by one of several named fields (a drop-down).

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions; y is up (as in :func:`meshlap.report.render.render`): the turntable
        rotation keeps it up.
    F : (m, 3) int array
    fields : (n,) or (m,) array, dict name -> array or name -> dict, or None
        Per-vertex or per-face scalars. A dict gives the drop-down's entries in order; a value
        may be a dict ``dict(values=..., cmap=..., clip=..., scale=..., percentile=...,
        symmetric=..., floor=...)`` overriding the keyword defaults below for that field (e.g.
        H on a log scale in viridis, K on an asinh scale in coolwarm). None: a grey mesh.
        Required, so that ``view(V, F, H)`` reads as it does in a figure call.
    views : sequence of str or (azimuth, elevation)
        Camera buttons (names of :data:`meshlap.report.render.VIEWS`); the first is the start.
    cmap, clip, scale, percentile, symmetric, floor
        As in :func:`meshlap.report.figures.field_figure`: the colour range is ``clip`` (in the
        field's units, linear scale only) or the central ``percentile`` % of the scaled field.
    title : str, optional
        Shown above the mesh; a decimated display says so after it.
    max_faces : int
        Meshes with more faces are decimated for display (:func:`decimate_for_display`).
    height : int
        Pixels.

    Returns
    -------
    MeshView
    """
    import plotly.graph_objects as go

    V, F = validate(V, F)
    n, m = len(V), len(F)
    views = [views] if isinstance(views, str) else list(views)
    if not views:
        raise ValueError("views: give at least one view")
    cameras = [_camera(v) for v in views]
    specs = _field_specs(fields, dict(cmap=cmap, clip=clip, scale=scale, percentile=percentile,
                                      symmetric=symmetric, floor=floor))
    Vd, Fd, vertex_of, face_of = decimate_for_display(V, F, max_faces=int(max_faces))
    # float32 positions and int32 indices: half the page, and what WebGL draws with anyway
    P, T = Vd.astype(np.float32), Fd.astype(np.int32)
    mesh = dict(x=P[:, 0], y=P[:, 1], z=P[:, 2], i=T[:, 0], j=T[:, 1], k=T[:, 2],
                flatshading=False, lighting=_LIGHTING, hoverinfo="skip", showscale=False)
    bars, paints, clips, names = [], [], {}, []
    for name, s in specs:
        values = np.asarray(s["values"], dtype=np.float64).reshape(-1)
        if values.shape[0] not in (n, m):
            raise ValueError(f"fields: {name!r} has {values.shape[0]} values; the mesh has "
                             f"{n} vertices and {m} faces")
        check_choice("scale", s["scale"], ("linear", "log", "asinh"))
        if s["clip"] is not None and s["scale"] != "linear":
            raise ValueError(f"fields: {name!r}: an explicit clip goes with scale='linear'")
        t, inverse = scaled(values, s["scale"], floor=s["floor"])
        if s["clip"] is not None:
            lo, hi = check_clip(s["clip"])
        else:
            lo, hi = clip_range(t, percentile=s["percentile"], symmetric=s["symmetric"])
        clips[name] = (float(inverse(lo)), float(inverse(hi)))
        per_vertex = values.shape[0] == n
        shown = _mean_per_cell(t, vertex_of, len(Vd)) if per_vertex else t[face_of]
        rgb = _hex(colorize(shown, cmap=s["cmap"], clip=(lo, hi), nan_color=NAN_GREY)[:, :3])
        paints.append({"vertexcolor": rgb if per_vertex else None,
                       "facecolor": None if per_vertex else rgb})
        if is_constant(values):
            ticks, labels = [(lo + hi) / 2], [f"constant {format_number(float(np.nanmax(values)))}"]
        else:
            ticks, labels = colorbar_ticks(lo, hi, inverse, count=5)
        # The bar is a trace of its own (one invisible point), so each field has its own ticks.
        bars.append(go.Scatter3d(
            name=name, x=[None], y=[None], z=[None], mode="markers", hoverinfo="skip",
            showlegend=False, visible=not bars,
            marker=dict(color=[lo], cmin=lo, cmax=hi, colorscale=_colorscale(s["cmap"]),
                        showscale=True, colorbar=dict(
                            title=dict(text=name, side="right"), tickvals=ticks, ticktext=labels,
                            len=0.8, thickness=16, ticks="outside", tickfont=dict(size=12)))))
        names.append(name)
    # One mesh for all fields: the drop-down repaints it (the geometry is on the page once).
    first = {k: v for k, v in paints[0].items() if v is not None} if paints else {
        "color": "#c7c7c7"}
    traces = [go.Mesh3d(**mesh, **first), *bars]
    head = title or ""
    if len(Fd) < m:
        head += (" · " if head else "") + (
            f"display decimated to {len(Fd):,} of {m:,} faces (vertex clustering); "
            "every number is computed on the full mesh")
    axis = dict(visible=False, showspikes=False)
    layout = dict(
        height=int(height), margin=dict(l=0, r=0, t=40 if head else 10, b=0),
        template="none", paper_bgcolor="white", showlegend=False,
        title=dict(text=head, font=dict(size=13), x=0.02, y=0.98) if head else None,
        scene=dict(xaxis=axis, yaxis=axis, zaxis=axis, aspectmode="data", dragmode="turntable",
                   camera=cameras[0], domain=dict(x=[0.0, 0.86] if specs else [0.0, 1.0])),
    )
    menus = []
    if len(names) > 1:
        buttons = []
        for k, name in enumerate(names):
            nulls = [None] * len(bars)
            buttons.append(dict(label=name, method="restyle", args=[{
                "vertexcolor": [paints[k]["vertexcolor"], *nulls],
                "facecolor": [paints[k]["facecolor"], *nulls],
                "visible": [True] + [j == k for j in range(len(bars))]}]))
        menus.append(dict(type="dropdown", buttons=buttons, x=0.0, y=1.0, xanchor="left",
                          yanchor="top", showactive=True, direction="down",
                          bgcolor="white", font=dict(size=12)))
    if len(views) > 1:
        buttons = [dict(label=v if isinstance(v, str) else f"{v[0]:g}°, {v[1]:g}°",
                        method="relayout", args=[{"scene.camera": c}])
                   for v, c in zip(views, cameras, strict=True)]
        menus.append(dict(type="buttons", buttons=buttons, direction="right", x=0.0, y=0.0,
                          xanchor="left", yanchor="bottom", showactive=False,
                          font=dict(size=11)))
    layout["updatemenus"] = menus
    fig = go.Figure(data=traces, layout=layout)
    return MeshView(fig, names, clips, len(Fd), _div_id(V, F, names))


def smoothing_views(V, P, F, *, h=None, views=("iso",), title="mesh", after="smoothed",
                    max_faces=100_000):
    """Two views of a smoothing run, the input and the result: ``(before, after)``.

    The input is coloured by its mean curvature H = ½‖M⁻¹Cx‖ (log scale); the result by its
    displacement from the input in units of ``h`` and by its own H (a drop-down). H at boundary
    vertices is grey (NaN): there it measures the cut one-ring, not the surface. Each view's
    colour range is its own central 98 % (the colour bars give the values).

    Parameters
    ----------
    V : (n, 3) float array
        The input positions.
    P : (n, 3) float array
        The smoothed positions, same faces.
    F : (m, 3) int array
    h : float, optional
        The length unit of the displacement; default the RMS edge length of the input
        (√ of the mean of :func:`meshlap.geometry.vertex_mean_squared_edge_length`), h̄.
    views, max_faces
        As in :func:`view`.
    title : str
        The mesh's name, which starts both titles.
    after : str
        What was done, for the second title ("10 implicit steps, λ = 2 h̄²").

    Returns
    -------
    (MeshView, MeshView)
    """
    from meshlap.curvature import mean_curvature
    from meshlap.geometry import vertex_mean_squared_edge_length
    from meshlap.topology import boundary_vertices

    V, F = validate(V, F)
    P = check_vertices(P, source="P")
    if P.shape != V.shape:
        raise MeshError(f"P: shape {P.shape}, expected {V.shape} like the mesh")
    if h is None:
        h = math.sqrt(float(vertex_mean_squared_edge_length(V, F).mean()))
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"h: the length unit must be positive and finite, got {h!r}")
    boundary = boundary_vertices(F, len(V))

    def H(X):
        return dict(values=np.where(boundary, np.nan, mean_curvature(X, F)), scale="log")

    kw = dict(views=views, max_faces=max_faces)
    before = view(V, F, {"H (log scale)": H(V)}, title=f"{title}: input", **kw)
    moved = np.linalg.norm(P - V, axis=1) / h
    smoothed = view(P, F, {"displacement / h̄": moved, "H (log scale)": H(P)},
                    title=f"{title}: {after}", **kw)
    return before, smoothed


def _div_id(V, F, names):
    """A stable element id (a rebuilt page is byte-identical), distinct per mesh and fields."""
    import hashlib

    h = hashlib.sha256(np.ascontiguousarray(V).tobytes())
    h.update(np.ascontiguousarray(F).tobytes())
    h.update("\0".join(names).encode())
    return "meshview-" + h.hexdigest()[:12]
