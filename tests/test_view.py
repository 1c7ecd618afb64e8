"""meshlap.report.view: the interactive mesh shows the PNGs' colours, ranges and ticks, keeps y
up, switches fields in its drop-down, decimates only what it draws, and refuses bad input."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("plotly")

from meshlap import curvature, geometry, shapes, topology  # noqa: E402
from meshlap.errors import MeshError  # noqa: E402
from meshlap.report.colors import NAN_GREY, clip_range, colorize, scaled  # noqa: E402
from meshlap.report.view import (  # noqa: E402
    PLOTLY_MIME,
    decimate_for_display,
    smoothing_views,
    view,
)


@pytest.fixture(scope="module")
def torus():
    V, F = shapes.torus(nu=48, nv=24)
    return V, F, curvature.mean_curvature(V, F), curvature.gaussian_curvature(V, F)


def _hex(rgb):
    return "#" + "".join(f"{int(round(c * 255)):02x}" for c in rgb)


def _meshes(v):
    return [t for t in v.figure.data if t.type == "mesh3d"]


def _bars(v):
    return [t for t in v.figure.data if t.type == "scatter3d"]


def _paint(v, k, key="vertexcolor"):
    """The colours field ``k`` paints the mesh with (its drop-down entry's, or the mesh's)."""
    menus = [m for m in v.figure.layout.updatemenus if m.type == "dropdown"]
    if not menus:
        return list(getattr(_meshes(v)[0], key))
    return list(menus[0].buttons[k].args[0][key][0])


def test_colours_are_the_pngs_colours_at_the_pngs_range(torus):
    V, F, H, K = torus
    v = view(V, F, {"H": dict(values=H, scale="log"),
                    "K": dict(values=K, cmap="coolwarm", scale="asinh", symmetric=True,
                              percentile=75.0)})
    assert len(_meshes(v)) == 1  # one mesh, repainted by the drop-down
    assert list(_meshes(v)[0].vertexcolor) == _paint(v, 0)
    for k, name, field, kw in ((0, "H", H, dict(scale="log")),
                               (1, "K", K, dict(scale="asinh", symmetric=True, percentile=75.0))):
        t, inverse = scaled(field, kw.pop("scale"))
        lo, hi = clip_range(t, **kw)
        assert v.clips[name] == pytest.approx((inverse(lo), inverse(hi)))
        cmap = "viridis" if name == "H" else "coolwarm"
        expected = [_hex(c) for c in colorize(t, cmap=cmap, clip=(lo, hi))[:, :3]]
        assert _paint(v, k) == expected


def test_clipped_ends_get_the_colour_maps_ends_and_nan_is_grey():
    V, F = shapes.plane_grid(nx=6, ny=6)
    f = V[:, 0] - V[:, 0].min()
    f = 3 * f / f.max() - 1  # from -1 to 2, clipped to [0, 1]
    f[0] = np.nan
    v = view(V, F, {"f": dict(values=f, clip=(0.0, 1.0))})
    colours = np.asarray(_meshes(v)[0].vertexcolor)
    ends = [_hex(c) for c in colorize([0.0, 1.0], clip=(0.0, 1.0))[:, :3]]
    assert colours[0] == _hex(NAN_GREY)
    assert set(colours[f <= 0]) == {ends[0]} and set(colours[f >= 1]) == {ends[1]}
    bar = _bars(v)[0].marker
    assert (bar.cmin, bar.cmax) == (0.0, 1.0)
    assert bar.colorscale[0][1] == ends[0] and bar.colorscale[-1][1] == ends[1]


def test_colour_bar_ticks_are_numbers_in_the_fields_units(torus):
    V, F, H, _ = torus
    bar = _bars(view(V, F, {"H": dict(values=H, scale="log")}))[0].marker.colorbar
    assert len(bar.tickvals) >= 2
    for pos, text in zip(bar.tickvals, bar.ticktext, strict=True):
        assert 10.0**pos == pytest.approx(float(text.replace("\u2212", "-")), rel=1e-6)


def test_the_drop_down_shows_one_field_and_its_bar_at_a_time(torus):
    V, F, H, K = torus
    v = view(V, F, {"H": H, "K": K, "x": V[:, 0]})
    assert v.fields == ["H", "K", "x"]
    assert [t.visible for t in v.figure.data] == [None, True, False, False]  # mesh, 3 bars
    (menu,) = [m for m in v.figure.layout.updatemenus if m.type == "dropdown"]
    assert [b.label for b in menu.buttons] == ["H", "K", "x"]
    for k, button in enumerate(menu.buttons):
        visible = button.args[0]["visible"]
        assert [i for i, on in enumerate(visible) if on] == [0, 1 + k]
    assert len({tuple(_paint(v, k)) for k in range(3)}) == 3
    # one field: no drop-down; no field: a grey mesh without a colour bar
    assert not [m for m in view(V, F, H).figure.layout.updatemenus if m.type == "dropdown"]
    grey = view(V, F, None)
    assert not _bars(grey) and _meshes(grey)[0].color == "#c7c7c7"


def test_per_face_fields_colour_faces(torus):
    V, F, _, _ = torus
    v = view(V, F, {"face index": np.arange(len(F), dtype=float)})
    mesh = _meshes(v)[0]
    assert mesh.vertexcolor is None and len(mesh.facecolor) == len(F)


def test_y_stays_up_and_named_views_match_render():
    V, F = shapes.sphere(subdivisions=2)
    v = view(V, F, None, views=("front", "right", "top"))
    cam = v.figure.layout.scene.camera
    assert (cam.up.x, cam.up.y, cam.up.z) == (0.0, 1.0, 0.0)
    assert v.figure.layout.scene.dragmode == "turntable"
    assert cam.eye.z > 0 and abs(cam.eye.x) < 1e-12 and abs(cam.eye.y) < 1e-12  # front: +z
    (buttons,) = [m for m in v.figure.layout.updatemenus if m.type == "buttons"]
    right = buttons.buttons[1].args[0]["scene.camera"]["eye"]
    assert right["x"] > 0 and abs(right["z"]) < 1e-12  # right: +x, as render.VIEWS says
    top = buttons.buttons[2].args[0]["scene.camera"]["eye"]
    assert top["y"] > 0.99 * np.linalg.norm(list(top.values()))


def test_large_meshes_are_decimated_for_display_only():
    V, F = shapes.torus(nu=160, nv=80)  # 25,600 faces
    V0, F0 = V.copy(), F.copy()
    H = curvature.mean_curvature(V, F)
    v = view(V, F, {"H": H}, max_faces=5000, title="torus")
    assert v.faces_shown <= 5000 and v.faces_shown > 1000
    assert "decimated" in v.figure.layout.title.text and "25,600" in v.figure.layout.title.text
    assert np.array_equal(V, V0) and np.array_equal(F, F0)
    # the colour range is the full mesh's, not the decimated one's
    assert v.clips["H"] == pytest.approx(clip_range(H))
    Vd, Fd, vertex_of, face_of = decimate_for_display(V, F, max_faces=5000)
    assert Fd.max() < len(Vd) and len(vertex_of) == len(V) and len(face_of) == len(Fd)
    assert np.all(Fd[:, 0] != Fd[:, 1]) and np.all(Fd[:, 1] != Fd[:, 2])
    # merged vertices stay inside the mesh's bounding box
    assert np.all(Vd.min(axis=0) >= V.min(axis=0) - 1e-12)
    assert np.all(Vd.max(axis=0) <= V.max(axis=0) + 1e-12)
    small = view(*shapes.sphere(subdivisions=1), None)
    assert "decimated" not in (small.figure.layout.title.text or "")


def test_notebook_output_has_plotlys_mime_type_and_html_for_the_edition(torus):
    V, F, H, _ = torus
    v = view(V, F, {"H": H})
    bundle = v._repr_mimebundle_()
    assert set(bundle) == {PLOTLY_MIME, "text/html", "text/plain"}
    assert bundle[PLOTLY_MIME]["data"][0]["type"] == "mesh3d"
    html = bundle["text/html"]
    assert "Plotly.newPlot" in html and v.div_id in html
    assert "<script src" not in html and "plotly.js v" not in html  # no library per view
    assert view(V, F, {"H": H}).to_html() == html  # a rebuilt page is byte-identical


def test_bad_input_is_refused_in_one_line(torus):
    V, F, H, _ = torus
    with pytest.raises(ValueError, match="fields: 'H' has 3 values"):
        view(V, F, {"H": H[:3]})
    with pytest.raises(ValueError, match="views: unknown view 'side'"):
        view(V, F, H, views=("side",))
    with pytest.raises(ValueError, match="explicit clip goes with scale='linear'"):
        view(V, F, {"H": dict(values=H, clip=(0, 1), scale="log")})
    with pytest.raises(ValueError, match="scale: 'cubic' is not one of"):
        view(V, F, {"H": dict(values=H, scale="cubic")})
    with pytest.raises(ValueError, match="fields: 'H' must be an array or a dict"):
        view(V, F, {"H": dict(value=H)})
    with pytest.raises(MeshError):
        view(V, F + len(V), H)


def test_smoothing_views_show_the_input_and_the_displacement_in_units_of_h():
    V, F = shapes.plane_grid(nx=8, ny=8)  # open: its boundary H is an artefact, shown grey
    rng = np.random.default_rng(0)
    P = V + rng.normal(scale=0.01, size=V.shape)
    before, after = smoothing_views(V, P, F, h=0.5, title="plane", after="3 steps")
    assert before.fields == ["H (log scale)"]
    assert after.fields == ["displacement / h̄", "H (log scale)"]
    assert before.figure.layout.title.text == "plane: input"
    assert after.figure.layout.title.text == "plane: 3 steps"
    # the displacement's colours are view()'s for ‖P − V‖ / h, and the mesh drawn is P
    moved = np.linalg.norm(P - V, axis=1) / 0.5
    assert after.clips["displacement / h̄"] == pytest.approx(clip_range(moved))
    assert np.allclose(_meshes(after)[0].x, P[:, 0].astype(np.float32))
    bnd = topology.boundary_vertices(F, len(V))
    for v, k in ((before, 0), (after, 1)):
        colours = np.asarray(_paint(v, k))
        assert set(colours[bnd]) == {_hex(NAN_GREY)} and _hex(NAN_GREY) not in set(colours[~bnd])
    # h defaults to the input's RMS edge length: a uniform move of one h̄ shows as 1 everywhere
    h = np.sqrt(geometry.vertex_mean_squared_edge_length(V, F).mean())
    _, shifted = smoothing_views(V, V + [0.0, 0.0, h], F)
    (text,) = _bars(shifted)[0].marker.colorbar.ticktext
    assert text == "constant 1", text
    with pytest.raises(MeshError, match=r"^P: shape \(3, 3\)"):
        smoothing_views(V, P[:3], F)
    with pytest.raises(ValueError, match="^h: "):
        smoothing_views(V, P, F, h=0.0)
