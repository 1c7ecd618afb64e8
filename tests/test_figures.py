"""Tests for meshlap.report.figures: atomic figure files, field figures, panels.

Rendering is slow, so the field-figure tests draw two tiny meshes at 160x160 a few times in all.
They skip when no OpenGL context can be opened (a one-line RenderError); EGL on Mesa llvmpipe
works on the project's machine, so there they run.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from meshlap import shapes
from meshlap.report import results
from meshlap.report.colors import clip_range
from meshlap.report.experiments import NamedMesh
from meshlap.report.figures import field_figure, join_grids, save_figure, side_by_side
from PIL import Image


def _files(folder):
    """Every entry in ``folder``, hidden temp files included."""
    return sorted(p.name for p in Path(folder).iterdir())


# ------------------------------------------------------------------------------------------------
# save_figure


def test_save_figure_writes_png_atomically(tmp_path):
    fig, ax = plt.subplots(figsize=(2, 1.5))
    ax.plot([0, 1], [1, 0])
    try:
        out = save_figure(fig, tmp_path / "figs" / "line.png", dpi=50)
        assert out == tmp_path / "figs" / "line.png"
        assert _files(out.parent) == ["line.png"]
        with Image.open(out) as img:
            assert img.format == "PNG" and img.width > 10 and img.height > 10
        save_figure(fig, out, dpi=50)  # overwrite in place
        assert _files(out.parent) == ["line.png"]
    finally:
        plt.close(fig)


def test_save_figure_failure_keeps_old_file(tmp_path):
    fig, ax = plt.subplots(figsize=(2, 1.5))
    try:
        out = save_figure(fig, tmp_path / "x.png", dpi=50)
        before = out.read_bytes()

        def fail(path, **kwargs):
            Path(path).write_bytes(b"half a png")
            raise RuntimeError("savefig failed")

        fig.savefig = fail
        with pytest.raises(RuntimeError, match="savefig failed"):
            save_figure(fig, out)
        assert out.read_bytes() == before
        assert _files(tmp_path) == ["x.png"]
    finally:
        plt.close(fig)


# ------------------------------------------------------------------------------------------------
# field_figure


@pytest.fixture(scope="module")
def tiny_meshes():
    """Two tiny meshes, or a skip when this machine cannot open an OpenGL context."""
    from meshlap.report import gl, render

    sphere = shapes.sphere(radius=1.0, subdivisions=1)
    plane = shapes.plane_grid(nx=4, ny=4, size=1.0)
    try:
        render.render(*sphere, size=(16, 16))
    except render.RenderError as exc:
        pytest.skip(f"no OpenGL context: {exc}")
    yield [
        NamedMesh(name, V, F, results.mesh_record(name, V, F))
        for name, (V, F) in [("sphere", sphere), ("plane", plane)]
    ]
    gl.close()


def _fields(meshes):
    # x on the sphere, a constant on the plane: two different clip ranges
    return [meshes[0].V[:, 0] * 3.0, np.full(len(meshes[1].V), 0.25)]


def test_field_figure_percentile_ranges(tiny_meshes, tmp_path):
    fields = _fields(tiny_meshes)
    path = tmp_path / "fig" / "h.png"
    ranges = field_figure(tiny_meshes, fields, path, label="H", size=(160, 160))
    assert ranges == {m.name: list(clip_range(f)) for m, f in zip(tiny_meshes, fields, strict=True)}
    assert _files(path.parent) == ["h.png"]
    with Image.open(path) as img:
        assert img.format == "PNG" and img.width >= 2 * 160 and img.height >= 160


def test_field_figure_explicit_clips_symmetric(tiny_meshes, tmp_path):
    fields = _fields(tiny_meshes)
    clips = [(-1.0, 2.0), (-1.0, 2.0)]
    path = tmp_path / "k.png"
    ranges = field_figure(
        tiny_meshes,
        fields,
        path,
        label="K",
        size=(160, 160),
        clips=clips,
        symmetric=True,
        percentile=50,
    )
    assert ranges == {"sphere": [-1.0, 2.0], "plane": [-1.0, 2.0]}
    with Image.open(path) as img:
        img.verify()


def test_field_figure_mismatched_fields_raise(tiny_meshes, tmp_path):
    with pytest.raises(ValueError):
        field_figure(
            tiny_meshes, _fields(tiny_meshes)[:1], tmp_path / "bad.png", label="H", size=(160, 160)
        )
    assert not (tmp_path / "bad.png").exists()


def test_field_figure_log_and_asinh_ranges_are_in_field_units(tiny_meshes, tmp_path):
    rng = np.random.default_rng(0)
    positive = [np.exp(rng.normal(size=len(m.V))) for m in tiny_meshes]
    ranges = field_figure(tiny_meshes, positive, tmp_path / "log.png", label="H", scale="log",
                          size=(160, 160))
    for m, f in zip(tiny_meshes, positive, strict=True):
        lo, hi = clip_range(np.log10(f))
        np.testing.assert_allclose(ranges[m.name], [10**lo, 10**hi], rtol=1e-12)
    signed = [rng.standard_cauchy(size=len(m.V)) for m in tiny_meshes]
    ranges = field_figure(tiny_meshes, signed, tmp_path / "asinh.png", label="K", scale="asinh",
                          symmetric=True, size=(160, 160))
    for lo, hi in ranges.values():
        assert lo == pytest.approx(-hi) and hi > 0


def test_field_figure_explicit_clips_need_a_linear_scale(tiny_meshes, tmp_path):
    with pytest.raises(ValueError):
        field_figure(tiny_meshes, _fields(tiny_meshes), tmp_path / "x.png", label="H",
                     scale="log", clips=[(0, 1), (0, 1)], size=(160, 160))


# ------------------------------------------------------------------------------------------------
# colour-bar ticks, print metadata, views, schematics

@pytest.mark.parametrize("scale", ["linear", "log", "asinh"])
def test_colorbar_ticks_are_round_numbers_inside_the_bar(scale):
    from meshlap.report.colors import scaled
    from meshlap.report.figures import colorbar_ticks

    rng = np.random.default_rng(1)
    field = np.exp(rng.normal(size=500)) * (1 if scale == "log" else rng.choice([-1, 1], 500))
    t, inverse = scaled(field, scale)
    lo, hi = clip_range(t, symmetric=scale == "asinh")
    positions, labels = colorbar_ticks(lo, hi, inverse)
    assert len(positions) >= 2 and len(positions) == len(labels)  # more than one tick
    assert all(lo - 1e-12 <= p <= hi + 1e-12 for p in positions)
    assert positions == sorted(positions)
    for p, text in zip(positions, labels, strict=True):
        assert not any(c.isalpha() for c in text.replace("×", "")), text  # numbers, not words
        value = float(inverse(p))
        assert results.format_number(value, sig=2) == text  # the label is where it is drawn


def test_saved_figures_record_dpi_and_smallest_font(tmp_path):
    from matplotlib.figure import Figure
    from meshlap.report.figures import PNG_DPI_KEY, PNG_FONT_KEY, min_font_points

    fig = Figure(figsize=(3, 2))
    ax = fig.subplots()
    ax.set_title("t", fontsize=12)
    ax.set_xlabel("x", fontsize=7.5)
    ax.tick_params(labelsize=9)
    ax.plot([0, 1], [0, 1])
    assert min_font_points(fig) == 7.5
    out = save_figure(fig, tmp_path / "f.png", dpi=80)
    with Image.open(out) as img:
        assert img.text[PNG_DPI_KEY] == "80" and float(img.text[PNG_FONT_KEY]) == 7.5


def test_view_towards_looks_at_the_hole():
    from meshlap.report.figures import view_towards

    V, F = shapes.sphere(radius=1.0, subdivisions=2)
    assert view_towards(V, F, V[V[:, 0] > 0.9]) == pytest.approx((90.0, 0.0), abs=1.0)
    assert view_towards(V, F, V[V[:, 2] > 0.9])[0] == pytest.approx(0.0, abs=1.0)
    assert view_towards(V, F, V[V[:, 1] > 0.99])[1] == 80.0  # never straight down the up axis
    # points all round the centre (a disc's rim): look along the mean normal instead
    P, G = shapes.plane_grid(nx=5, ny=5)
    az, el = view_towards(P, G, P[[0, 4, 20, 24]])
    camera = np.array([np.sin(np.radians(az)) * np.cos(np.radians(el)),
                       np.sin(np.radians(el)),
                       np.cos(np.radians(az)) * np.cos(np.radians(el))])
    flat = np.argmin(np.ptp(P, axis=0))  # the axis the grid does not extend along
    assert abs(camera[flat]) > 0.9 or el == pytest.approx(80.0)


def test_field_figure_floor_per_mesh_and_numeric_bars(tiny_meshes, tmp_path):
    positive = [np.abs(m.V[:, 0]) + 1e-15 for m in tiny_meshes]
    ranges = field_figure(tiny_meshes, positive, tmp_path / "f.png", label="H", scale="log",
                          floor=[1e-3, 1e-6], size=(160, 160))
    assert ranges["sphere"][0] >= 1e-3 * (1 - 1e-9)
    with pytest.raises(ValueError, match="floor"):
        field_figure(tiny_meshes, positive, tmp_path / "g.png", label="H", scale="log",
                     floor=[1e-3], size=(160, 160))


def test_schematics_draw_every_diagram(tmp_path):
    from meshlap.report import schematics

    out = schematics.schematic_figure(sorted(schematics.DIAGRAMS), tmp_path / "s.png",
                                      width_in=8.0, dpi=60)
    with Image.open(out) as img:
        assert img.width > 300
        assert float(img.text["meshlap:min_font_pt"]) >= 9.0
        ink = np.mean(np.asarray(img.convert("L")) < 200)
    assert ink > 0.02
    with pytest.raises(ValueError, match="names"):
        schematics.schematic_figure(["hexagon"], tmp_path / "t.png")


def test_crop_around_keeps_the_neighbourhood_and_indexes_fields():
    from meshlap.report.figures import crop_around

    V, F = shapes.sphere(radius=1.0, subdivisions=3)
    cap = V[:, 2] > 0.95
    Vc, Fc, kept = crop_around(V, F, V[cap], factor=2.0)
    assert 0 < len(Vc) < len(V) and np.array_equal(Vc, V[kept])
    assert Fc.min() == 0 and Fc.max() == len(Vc) - 1
    assert set(np.flatnonzero(cap)) <= set(kept.tolist())
    # points all round the mesh keep all of it
    Vall, Fall, _ = crop_around(V, F, V)
    assert len(Vall) == len(V) and len(Fall) == len(F)


# ------------------------------------------------------------------------------------------------
# join_grids


def test_join_grids_sets_grids_side_by_side_row_by_row():
    a = ([f"a{k}" for k in range(6)], [f"ta{k}" for k in range(6)])  # 2 rows of 3
    b = ([f"b{k}" for k in range(6)], [f"tb{k}" for k in range(6)])
    items, titles = join_grids([a, b], ncols=3)
    assert items == ["a0", "a1", "a2", "b0", "b1", "b2", "a3", "a4", "a5", "b3", "b4", "b5"]
    assert titles == ["t" + x for x in items]  # each title stays with its item
    assert join_grids([a], ncols=3) == a
    with pytest.raises(ValueError, match="^grids: "):
        join_grids([a, (a[0][:3], a[1][:3])], ncols=3)  # a row short
    with pytest.raises(ValueError, match="^grids: "):
        join_grids([a], ncols=4)  # not full rows
    with pytest.raises(ValueError, match="^ncols: "):
        join_grids([], ncols=3)


def test_side_by_side_draws_the_grids_in_one_figure(tmp_path):
    cell = np.full((20, 30, 3), 200, np.uint8)
    grid = ([cell] * 4, ["a", "b", "c", "d"])  # two rows of two
    side_by_side([grid, grid], tmp_path / "g.png", ncols=2, names=["m1", "m2"], size=(30, 20))
    with Image.open(tmp_path / "g.png") as img:
        width, height = img.size
    assert width > 4 * 30 and width < 5 * 30 + 200  # four columns and the margins
    assert height > 2 * 20


def test_a_colour_bar_draws_its_marks_as_lines():
    from matplotlib.figure import Figure
    from meshlap.report.figures import _panel_colorbar

    fig = Figure()
    cax, _ = _panel_colorbar(fig, {"clip": (0.0, 1.0), "marks": [0.25, 0.6]}, 10, (0, 0, 1, 1))
    assert sorted(line.get_xdata()[0] for line in cax.lines) == [0.25, 0.6]


def test_field_figure_marks_one_list_per_mesh(tiny_meshes, tmp_path):
    fields = [np.exp(m.V[:, 0]) for m in tiny_meshes]
    field_figure(tiny_meshes, fields, tmp_path / "m.png", label="r", scale="log",
                 size=(160, 160), marks=[0.25])  # one list for all; outside a range: left out
    with pytest.raises(ValueError, match="marks"):
        field_figure(tiny_meshes, fields, tmp_path / "n.png", label="r", size=(160, 160),
                     marks=[[0.2], [0.3], [0.4]])


def test_log_minor_ticks_mark_1_2_5_inside_the_bar():
    from meshlap.report.figures import log_minor_ticks

    ticks = log_minor_ticks(np.log10(1.3e-4), np.log10(1.6e-3), lambda x: 10.0**x)
    values = np.round(10.0 ** np.array(ticks), 12)
    assert list(values) == [2e-4, 5e-4, 1e-3]  # 1e-4 and 2e-3 lie outside the bar
    assert log_minor_ticks(-1.0, 1.0, lambda x: x) == []  # no log bar: a non-positive end
