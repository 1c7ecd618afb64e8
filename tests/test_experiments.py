"""Tests for meshlap.report.experiments: named meshes with provenance, parameters, timing."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import datasets, shapes
from meshlap.errors import MeshError
from meshlap.report import experiments, results
from meshlap.report.experiments import NamedMesh, best_of, load_meshes, parameters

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




def test_parameters_keeps_plain_values_and_drops_modules_functions_and_ipython_names():
    import math

    ns = {"quick": True, "meshes": ["a", "b"], "out_dir": "x", "_hidden": 1, "math": math,
          "f": lambda: 0, "In": [], "Out": {}, "get_ipython": print, "k": {"a": 1.5}}
    assert parameters(ns) == {"k": {"a": 1.5}, "meshes": ["a", "b"], "quick": True}


def test_best_of_returns_the_minimum_per_call():
    calls = []
    t = best_of(lambda: calls.append(1), repeat=3, number=4)
    assert len(calls) == 12 and 0 <= t < 0.01


def test_short_name_drops_folder_and_prefix():
    V, F = shapes.sphere(subdivisions=0)
    rec = results.mesh_record("x", V, F)
    assert NamedMesh("curvatures/plane", V, F, rec).short_name == "plane"
    assert NamedMesh("procedural:torus", V, F, rec).short_name == "torus"


def test_with_noise_is_seeded_and_recorded():
    from meshlap.report.experiments import load_meshes, with_noise

    clean = load_meshes(["procedural:sphere"])
    a, b = with_noise(clean, 0.2), with_noise(clean, 0.2)
    assert np.array_equal(a[0].V, b[0].V) and not np.array_equal(a[0].V, clean[0].V)
    assert a[0].record["noise_sigma_over_h"] == 0.2
    assert a[0].record["sha256"] != clean[0].record["sha256"]


def test_capped_run_stops_a_run_at_its_cpu_cap_and_times_one_that_finishes():
    import os

    def spin():
        while True:
            pass

    run = experiments.CappedRun(spin, cap=0.3)
    out = run.result()
    assert out == {"seconds": None, "capped_at": 0.3}
    assert not os.path.exists(f"/proc/{run.pid}")  # killed and reaped
    done = experiments.CappedRun(sum, range(1000), cap=30.0).result()
    assert done["capped_at"] is None and 0.0 <= done["seconds"] < 30.0


# ------------------------------------------------------------------------------------------------
# where a run on one's own meshes writes, and the sharp/flat edges of a noisy mesh


def test_an_own_run_never_writes_the_reports_figures(tmp_path, capsys):
    figs = tmp_path / "figures"
    figs.mkdir()
    (figs / "README.md").write_text("the report's figures")
    default = str(figs / "05_explicit")
    redirected = experiments.output_dir(default, own=True)
    assert redirected == str(tmp_path / "build" / "own" / "05_explicit")
    assert "build/own/05_explicit" in capsys.readouterr().out
    assert experiments.output_dir(default, own=False) == default  # the report's own run
    elsewhere = str(tmp_path / "mine" / "05_explicit")
    assert experiments.output_dir(elsewhere, own=True) == elsewhere  # a folder of one's choice
    # the pipeline's temporary folder inside a figures folder is left alone
    work = str(figs / ".05_explicit.abc123")
    assert experiments.output_dir(work, own=False) == work


def test_feature_edges_find_a_cubes_edges_under_noise():
    from meshlap import metrics, noise

    V, F = shapes.box(n=12, jitter=0.0)
    W = noise.add_gaussian_noise(V, F, 0.15, seed=1, direction="normal", relative_to="edge")
    ref = experiments.smoothed_reference(W, F, smoothing_h2=3.0)
    edges = experiments.feature_edges(ref, F, sharp=20.0, flat=5.0)
    truth, _ = metrics.dihedral_angles(V, F)
    on_edge = truth > 45
    # the sharp set lies along the cube's edges, the flat set on its faces
    assert edges["sharp"].any() and edges["flat"].any()
    assert not (edges["sharp"] & edges["flat"]).any()
    near = experiments.feature_dihedrals(V, F, {"sharp": edges["sharp"], "flat": edges["flat"]})
    assert near["flat"] < 1e-9  # the clean cube is flat wherever the noisy one was called flat
    assert near["sharp"] > 0.3  # and bends where it was called sharp
    assert on_edge[edges["sharp"]].mean() > 0.3
    got = experiments.feature_dihedrals(W, F, edges)
    assert got["sharp"] > got["flat"] > 0
    assert experiments.feature_dihedrals(W, F, {"none": np.zeros_like(on_edge)}) == {"none": None}


def test_timed_eigenbasis_keeps_the_time_of_the_run_that_filled_the_cache(tmp_path):
    """A second call reads the basis from the cache and reports the first call's time (what
    make report relies on when it fills notebook 04's cache first, alone); a cache without its
    time is timed by solving again."""
    V, F = shapes.sphere(subdivisions=2)
    sha = results.mesh_record("sphere", V, F)["sha256"]
    lam, Phi, first = experiments.timed_eigenbasis(V, F, 12, cache=tmp_path, sha256=sha,
                                                   workers=1)
    assert first["eigenbasis_cpu_s"] > 0 and first["workers"] == 1
    lam2, Phi2, again = experiments.timed_eigenbasis(V, F, 12, cache=tmp_path, sha256=sha,
                                                     workers=1)
    assert again == first and np.array_equal(lam, lam2) and np.array_equal(Phi, Phi2)
    (stamp,) = tmp_path.glob("timing-*.json")
    stamp.unlink()
    _, _, retimed = experiments.timed_eigenbasis(V, F, 12, cache=tmp_path, sha256=sha, workers=1)
    assert retimed != first and stamp.is_file()
