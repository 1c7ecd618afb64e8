"""Tests for meshlap.tuning: each method's line of results equals separate runs of
meshlap.denoise (the filters going on from where they stopped, explicit smoothing for the time
asked), the search widens a range whose best value sits on its edge and says when it stops at a
plateau or a bound, the oracle is at least as good as every grid point, and held-out
evaluation returns the blind setting beside the oracle's."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import blind, denoise, groundtruth, noise, shapes, smoothing, tuning
from meshlap.geometry import bounding_box_diagonal, mean_edge_length


@pytest.fixture(scope="module")
def case():
    V, F = shapes.box(n=6)
    lbar = mean_edge_length(V, F)
    Vn = noise.add_gaussian_noise(V, F, 0.4 * lbar / bounding_box_diagonal(V), seed=0,
                                  direction="normal")
    return V, F, Vn, groundtruth.GroundTruth(V, F)


@pytest.mark.parametrize("method", blind.METHODS)
def test_a_line_equals_separate_runs(method, case):
    V, F, Vn, truth = case
    axes = tuning.SPACES[method]
    outer = {a.name: a.grid[len(a.grid) // 2] for a in axes[:-1]}
    values = [8, 20] if method == "spectral" else list(axes[-1].grid[:3])
    if method == "explicit":  # multiples of the half stable step are reached exactly
        step = 0.5 * smoothing.stable_step(Vn, F)
        values = [k * step / truth.lbar**2 for k in (1, 3, 7)]
    for v, P in tuning.line(method, Vn, F, outer, values, truth.lbar):
        params = tuning.parameters(method, {**outer, axes[-1].name: v}, truth.lbar)
        np.testing.assert_allclose(P, denoise.denoise(Vn, F, method, **params), atol=1e-10,
                                   err_msg=f"{method} at {v}")


def test_the_search_widens_until_the_best_is_inside(case):
    V, F, Vn, truth = case
    calls = []

    def measure(P):  # a made-up target that prefers far more smoothing than the grid offers
        calls.append(1)
        e = truth.errors(P)
        return {"surface_rms": -e["vertex_rms"], "normal": e["normal"]}

    r = tuning.search("heat", Vn, F, measure, truth.lbar, max_rounds=3)
    assert r.interior["surface_rms"] in ("bound", "interior", "plateau")
    ts = sorted(p["t"] for p in r.points)
    assert ts[-1] > max(tuning.SPACES["heat"][0].grid)  # widened upwards
    assert len(calls) == len(r.points)  # every point measured once
    assert r.interior["normal"] == "interior"


def test_the_oracle_is_the_best_point_of_its_grid(case):
    V, F, Vn, truth = case
    r = tuning.tune("bilateral", Vn, F, truth)
    for t in ("surface_rms", "normal"):
        assert r["errors"][t][t] == min(p[t] for p in r["grid"])
        assert r["status"][t] in ("interior", "plateau", "bound")
    assert set(r["best"]["normal"]) == {"sigma_s", "normal_iterations"}


def test_evaluate_gives_the_oracle_points_and_the_blind_rule(case):
    V, F, Vn, truth = case
    r = tuning.tune("guided", Vn, F, truth)
    W = noise.add_gaussian_noise(V, F, 0.4 * truth.lbar / bounding_box_diagonal(V), seed=1,
                                 direction="normal")
    out = tuning.evaluate("guided", W, F, truth, {**r["best"], "blind": "blind"})
    assert out["blind"]["params"] == blind.blind_parameters(W, F, "guided")
    for t in ("surface_rms", "normal"):
        P = tuning.run("guided", W, F, tuning.parameters("guided", r["best"][t], truth.lbar))
        assert out[t]["errors"] == truth.errors(P)


def test_axis_widening_stops_at_its_bounds():
    a = tuning.Axis("n", (1, 2, 4), 1, 6, integer=True)
    assert a.widen([1, 2, 4], -1) is None and a.widen([1, 2, 4], 1) == 6
    assert a.widen([1, 2, 4, 6], 1) is None
    b = tuning.Axis("t", (0.1, 1.0), 1e-3, 10.0, ratio=4.0)
    assert b.widen([0.1, 1.0], -1) == pytest.approx(0.025) and b.widen([1.0, 4.0], 1) == 10.0


def test_a_best_point_at_the_end_of_its_domain_is_classed_so_not_as_a_bound():
    # a metric that falls towards the axis's high end: with that end the parameter's domain, the
    # search stops there and calls it "domain"; without, "bound" (still improving, cut off)
    def measure(P):
        x = float(P[0, 0])
        return {"surface_rms": 10.0 - x, "normal": 10.0 - x}

    V = np.zeros((3, 3))
    F = np.array([[0, 1, 2]])

    def line(method, V, F, outer, values, lbar, *, context=None, need=None):
        for v in values:
            P = V.copy()
            P[0, 0] = v
            yield v, P

    for domain, expected in (((1,), "domain"), ((), "bound")):
        axis = tuning.Axis("k", (1, 2, 4), 1, 8, integer=True, domain=domain)
        with pytest.MonkeyPatch.context() as mp:
            mp.setitem(tuning.SPACES, "explicit", (axis,))
            mp.setattr(tuning, "line", line)
            r = tuning.search("explicit", V, F, measure, 1.0)
        assert r.best["surface_rms"] == {"k": 8}
        assert r.interior["surface_rms"] == expected


def test_sun_threshold_reaches_minus_one_and_the_filters_iterations_their_bounds():
    sun = dict((a.name, a) for a in tuning.SPACES["sun2007"])
    assert 1.0 - sun["1-T"].hi == -1.0 and 1 in sun["1-T"].domain
    for k in ("sun2007", "bilateral", "guided"):
        it = [a for a in tuning.SPACES[k] if a.name == "normal_iterations"][0]
        assert it.hi == tuning.ITERATIONS_MAX and it.domain == (-1,)  # one iteration, no fewer
