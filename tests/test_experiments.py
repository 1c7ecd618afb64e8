"""Tests for meshlap.experiments, the notebooks' glue: clip ranges, named meshes with provenance,
atomic figure files, field figures.

Rendering is slow, so the field-figure tests draw two tiny meshes at 160x160 a few times in all.
They skip when no OpenGL context can be opened (a one-line RenderError); EGL on Mesa llvmpipe
works on the project's machine, so there they run.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from meshlap import datasets, results, shapes
from meshlap.experiments import (
    NamedMesh,
    clip_range,
    field_figure,
    load_meshes,
    save_figure,
)
from meshlap.mesh import MeshError
from PIL import Image


def _files(folder):
    """Every entry in ``folder``, hidden temp files included."""
    return sorted(p.name for p in Path(folder).iterdir())


# ------------------------------------------------------------------------------------------------
# clip_range


def test_clip_range_percentile_semantics():
    x = np.arange(101.0)
    assert clip_range(x, 98) == (1.0, 99.0)
    assert clip_range(x, 100) == (0.0, 100.0)
    assert clip_range(x, 50) == (25.0, 75.0)
    assert clip_range(x) == (1.0, 99.0)  # the default is 98 %
    rng = np.random.default_rng(0)
    y = rng.standard_normal(1000)
    lo, hi = clip_range(y, 90)
    assert np.mean((y >= lo) & (y <= hi)) == pytest.approx(0.90, abs=0.002)
    assert all(type(v) is float for v in (lo, hi))


def test_clip_range_symmetric_uses_the_percentile_of_abs():
    x = np.concatenate([np.arange(101.0), -np.arange(1.0, 11.0)])  # skewed signed field
    r = float(np.percentile(np.abs(x), 98))
    assert clip_range(x, 98, symmetric=True) == (-r, r)
    assert clip_range(-np.arange(101.0), 100, symmetric=True) == (-100.0, 100.0)


@pytest.mark.parametrize("value", [0.0, 2.5, -3.0, 1e-12, -1e9])
@pytest.mark.parametrize("symmetric", [False, True])
def test_clip_range_constant_field_still_has_lo_below_hi(value, symmetric):
    lo, hi = clip_range(np.full(50, value), symmetric=symmetric)
    assert lo < hi and np.isfinite([lo, hi]).all()
    if not symmetric:
        assert lo <= value <= hi
    else:
        assert lo == -hi


def test_clip_range_constant_huge_field_stays_finite():
    lo, hi = clip_range(np.full(5, 1e308))
    assert lo < hi and np.isfinite(hi)


def test_clip_range_ignores_nan_and_inf():
    x = np.arange(101.0)
    dirty = np.concatenate([x, [np.nan, np.inf, -np.inf, np.nan]])
    assert clip_range(dirty, 98) == clip_range(x, 98)
    assert clip_range(dirty, 98, symmetric=True) == clip_range(x, 98, symmetric=True)


def test_clip_range_empty_or_all_nonfinite_is_unit_range():
    assert clip_range([]) == (0.0, 1.0)
    assert clip_range(np.array([np.nan, np.inf])) == (0.0, 1.0)
    assert clip_range([], symmetric=True)[0] < clip_range([], symmetric=True)[1]


# ------------------------------------------------------------------------------------------------
# load_meshes


def test_load_meshes_procedural_with_records():
    names = ["procedural:sphere", "procedural:plane"]
    meshes = load_meshes(names)
    assert [m.name for m in meshes] == names
    for m in meshes:
        assert isinstance(m, NamedMesh)
        assert m.V.dtype == np.float64 and m.V.ndim == 2 and m.V.shape[1] == 3
        assert m.F.dtype == np.int64 and m.F.ndim == 2 and m.F.shape[1] == 3
        assert m.F.min() >= 0 and m.F.max() < len(m.V)
        rec = m.record
        assert rec["name"] == m.name
        assert rec["source"] == "procedural"
        assert len(rec["sha256"]) == 64 and set(rec["sha256"]) <= set("0123456789abcdef")
        assert rec["sha256"] == datasets.sha256(m.name) == results.array_sha256(m.V, m.F)
        assert (rec["vertices"], rec["faces"]) == (len(m.V), len(m.F))
        V, F = datasets.load(m.name)
        np.testing.assert_array_equal(m.V, V)
        np.testing.assert_array_equal(m.F, F)
    assert meshes[0].record["sha256"] != meshes[1].record["sha256"]
    # the records are what save() expects
    assert (
        results.mesh_record(
            **{k: meshes[0].record[k] for k in ("name", "source", "sha256")},
            V=meshes[0].V,
            F=meshes[0].F,
        )
        == meshes[0].record
    )


@pytest.mark.parametrize("name", ["procedural:no-such-shape", "no-such-mesh-anywhere"])
def test_load_meshes_unknown_name_is_one_line_mesh_error(name):
    with pytest.raises(MeshError) as info:
        load_meshes(["procedural:sphere", name])
    msg = str(info.value)
    assert name in msg and "\n" not in msg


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
    from meshlap import render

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
    render.close()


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
