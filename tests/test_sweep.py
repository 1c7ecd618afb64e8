"""Tests for meshlap.report.sweep: results in order and byte-identical with 1 and 2 workers,
cached so that a rerun computes nothing and a changed setting, mesh or code version recomputes
exactly what it touches, atomic files, and one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
from meshlap import metrics, noise, shapes, smoothing
from meshlap.report import sweep

CALLS = []


def smooth(*, mesh, alpha, seed, lam):
    """A real sweep cell: noise a sphere, smooth it, measure it (deterministic)."""
    CALLS.append((mesh, alpha, seed, lam))
    V, F = shapes.procedural(mesh)
    Vn = noise.add_gaussian_noise(V, F, alpha, seed=seed)
    P = smoothing.implicit(Vn, F, lam, 1, update=False)
    return {"rms": metrics.vertex_rms(P, V), "angle": float(
        metrics.normal_angle_error(P, V, F).mean()), "mesh": mesh}


SETTINGS = [{"mesh": "sphere", "alpha": a, "seed": s, "lam": lam}
            for a in (0.002, 0.01) for s in (0, 1) for lam in (1e-4, 1e-3)]


def test_one_and_two_workers_give_identical_json(tmp_path):
    one = sweep.run(smooth, SETTINGS, workers=1, cache=tmp_path / "a", progress=False)
    two = sweep.run(smooth, SETTINGS, workers=2, cache=tmp_path / "b", progress=False)
    assert json.dumps(one) == json.dumps(two)
    assert one.computed == two.computed == len(SETTINGS)
    files_a = {p.name: p.read_bytes() for p in (tmp_path / "a").glob("*.json")}
    files_b = {p.name: p.read_bytes() for p in (tmp_path / "b").glob("*.json")}
    assert files_a == files_b and len(files_a) == len(SETTINGS)
    # in the order of the settings: the metric grows with the noise at equal λ and seed
    assert all(a["rms"] < b["rms"] for a, b in zip(one[:4], one[4:], strict=True))


def test_rerun_reads_the_cache_and_recomputes_only_what_changed(tmp_path):
    CALLS.clear()
    first = sweep.run(smooth, SETTINGS, workers=1, cache=tmp_path, progress=False)
    assert len(CALLS) == len(SETTINGS)
    CALLS.clear()
    again = sweep.run(smooth, SETTINGS, workers=1, cache=tmp_path, progress=False)
    assert CALLS == [] and again == first and again.cached == len(SETTINGS)
    assert again.seconds == first.seconds > 0  # the compute time is kept beside the results
    changed = [dict(s) for s in SETTINGS]
    changed[3]["lam"] = 3e-3
    third = sweep.run(smooth, changed, workers=1, cache=tmp_path, progress=False)
    assert CALLS == [("sphere", 0.002, 1, 3e-3)] and third.computed == 1
    assert third[:3] == first[:3] and third[4:] == first[4:] and third[3] != first[3]
    CALLS.clear()  # a new mesh checksum or code version invalidates what it covers
    sweep.run(smooth, SETTINGS[:2], workers=1, cache=tmp_path, progress=False,
              meshes={"sphere": "0" * 64})
    sweep.run(smooth, SETTINGS[:2], workers=1, cache=tmp_path, progress=False, version="v2")
    assert len(CALLS) == 4
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporary file


def test_a_cost_estimate_orders_the_work_not_the_results(tmp_path):
    CALLS.clear()
    plain = sweep.run(smooth, SETTINGS, workers=1, progress=False)
    CALLS.clear()
    ordered = sweep.run(smooth, SETTINGS, workers=1, progress=False,
                        cost=lambda s: s["alpha"] * s["lam"])
    assert json.dumps(ordered) == json.dumps(plain)  # results in the order of the settings
    # computed largest first, equal estimates in the order given
    expect = sorted(SETTINGS, key=lambda s: -s["alpha"] * s["lam"])
    assert CALLS == [(s["mesh"], s["alpha"], s["seed"], s["lam"]) for s in expect]
    two = sweep.run(smooth, SETTINGS, workers=2, cache=tmp_path, progress=False,
                    cost=lambda s: s["seed"])
    assert json.dumps(two) == json.dumps(plain)
    with pytest.raises(ValueError, match=r"^cost: expected a function of a setting, got int"):
        sweep.run(smooth, SETTINGS[:1], cost=3, progress=False)


def test_code_version_follows_the_library_and_the_function():
    v = sweep.code_version(smooth)
    assert v == sweep.code_version(smooth) and len(v) == 64
    assert v != sweep.code_version(None) != sweep.code_version(np.mean)


def test_duplicate_settings_are_computed_once(tmp_path):
    CALLS.clear()
    out = sweep.run(smooth, [SETTINGS[0]] * 3, workers=2, cache=None, progress=False)
    assert len(out) == 3 and out[0] == out[1] == out[2] and out.computed == 1


def _not_json(**_):
    return {"x": np.float64(1.0) + 1j}


def _nan(**_):
    return {"x": float("nan")}


@pytest.mark.parametrize("kwargs, message", [
    ({"fn": smooth, "settings": [1]}, "^settings: each setting must be a dict"),
    ({"fn": smooth, "settings": [], "workers": 0}, "^workers: must be an integer >= 1"),
    ({"fn": smooth, "settings": [], "workers": 1.5}, "^workers: must be an integer >= 1"),
    ({"fn": 3, "settings": []}, "^fn: expected a function"),
    ({"fn": _not_json, "settings": [{}], "workers": 1}, r"^fn: the result for \{\}: not plain"),
    ({"fn": _nan, "settings": [{}], "workers": 1}, r"^fn: the result for \{\}: not plain"),
    ({"fn": smooth, "settings": [{"mesh": object()}]}, "^settings: not plain JSON"),
])
def test_bad_arguments_give_one_line(kwargs, message, tmp_path):
    with pytest.raises(ValueError, match=message) as info:
        sweep.run(cache=tmp_path, progress=False, **kwargs)
    assert "\n" not in str(info.value)


def test_metrics_are_finite_and_plain():
    r = smooth(mesh="sphere", alpha=0.002, seed=0, lam=1e-4)
    assert set(r) == {"rms", "angle", "mesh"} and np.isfinite(r["rms"]) and r["rms"] > 0


def test_any_executor_gives_the_same_results_and_cache(tmp_path):
    import concurrent.futures

    local = sweep.run(smooth, SETTINGS, workers=1, cache=tmp_path / "a", progress=False)
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        threads = sweep.run(smooth, SETTINGS, cache=tmp_path / "b", progress=False,
                            executor=pool)
    assert json.dumps(threads) == json.dumps(local) and threads.computed == len(SETTINGS)
    assert ({p.name: p.read_bytes() for p in (tmp_path / "a").glob("*.json")}
            == {p.name: p.read_bytes() for p in (tmp_path / "b").glob("*.json")})
    with pytest.raises(ValueError, match=r"^executor: expected a concurrent.futures.Executor"):
        sweep.run(smooth, SETTINGS, executor="dask")


def test_a_dask_local_cluster_runs_a_sweep(tmp_path):
    distributed = pytest.importorskip("distributed", reason="dask.distributed is an optional extra")
    local = sweep.run(smooth, SETTINGS, workers=1, cache=tmp_path / "a", progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = sweep.run(smooth, SETTINGS, cache=tmp_path / "b", progress=False,
                           executor=client.get_executor())
    assert json.dumps(remote) == json.dumps(local) and remote.computed == len(SETTINGS)
    assert ({p.name: p.read_bytes() for p in (tmp_path / "a").glob("*.json")}
            == {p.name: p.read_bytes() for p in (tmp_path / "b").glob("*.json")})
    # what the cluster stored is the local cache: a local rerun computes nothing
    assert sweep.run(smooth, SETTINGS, cache=tmp_path / "b", progress=False).cached == len(
        SETTINGS)
