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
