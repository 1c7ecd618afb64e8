"""Tests for meshlap.groundtruth: zero for the clean mesh, the quadrature exact on a planar
case, the same distances as the exact numpy routine of meshlap.metrics, a vertex sliding in the
surface costs vertex RMS but no surface distance, and one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import geometry, groundtruth, metrics, noise, shapes
from meshlap.geometry import mean_edge_length


def test_the_clean_mesh_has_no_error():
    V, F = shapes.box(n=6)
    e = groundtruth.GroundTruth(V, F, sharp=metrics.sharp_faces(V, F, 30.0)).errors(V)
    assert e["surface_rms"] < 1e-12 and e["hausdorff"] < 1e-12 and e["vertex_rms"] == 0.0
    assert e["normal"] == e["normal_sharp"] == 0.0 and e["volume"] == pytest.approx(1.0)


def test_the_quadrature_is_exact_for_a_plane_lifted_linearly():
    V, F = shapes.plane_grid(nx=9, ny=9, size=1.0)
    truth = groundtruth.GroundTruth(V, F)
    a = 0.02
    P = V.copy()
    P[:, 2] = a * V[:, 0]  # z = a·x over [−½, ½]²
    e = truth.errors(P)
    # forward: every point of the lifted square lies |a·x| above the plane, its nearest point
    # straight below: RMS = a·sqrt(∫x² dx) = a/√12, largest a/2 (at the rims)
    assert e["forward_rms"] * truth.lbar == pytest.approx(a / np.sqrt(12), rel=1e-12)
    assert e["forward_max"] * truth.lbar == pytest.approx(a / 2, rel=1e-12)


def test_distances_agree_with_the_exact_numpy_routine():
    V, F = shapes.sphere(subdivisions=3)
    Vn = noise.add_gaussian_noise(V, F, 0.01, seed=3)
    truth = groundtruth.GroundTruth(V, F)
    Q, w = groundtruth._points(Vn, F)
    d, _ = metrics.point_surface_distance(Q, V, F)
    fwd = np.sqrt(w @ d**2 / w.sum()) / truth.lbar
    e = truth.errors(Vn)
    assert e["forward_rms"] == pytest.approx(fwd, rel=1e-9)
    assert e["forward_max"] == pytest.approx(d.max() / truth.lbar, rel=1e-9)


def test_sliding_along_the_surface_costs_vertex_rms_not_surface_distance():
    V, F = shapes.plane_grid(nx=12, ny=12, jitter=0.0)
    inner = (np.abs(V[:, 0]) < 0.45) & (np.abs(V[:, 1]) < 0.45)
    W = V.copy()
    W[inner, :2] += 0.2 / 11 * np.random.default_rng(0).standard_normal((inner.sum(), 2))
    e = groundtruth.GroundTruth(V, F).errors(W)
    assert e["surface_rms"] == pytest.approx(0.0, abs=1e-12)
    assert e["vertex_rms"] > 0.1


def test_lengths_are_in_mean_edge_lengths():
    V, F = shapes.sphere(subdivisions=3)
    truth = groundtruth.GroundTruth(V, F)
    assert truth.lbar == mean_edge_length(V, F)
    e = truth.errors(1.01 * V)
    assert e["surface_rms"] * truth.lbar == pytest.approx(0.01, rel=0.01)


def test_bad_input_gives_one_line():
    V, F = shapes.sphere(subdivisions=1)
    truth = groundtruth.GroundTruth(V, F)
    with pytest.raises(ValueError, match=r"^P: shape \(3, 3\), expected \(42, 3\)"):
        truth.errors(V[:3])
    with pytest.raises(ValueError, match=r"^sharp: shape \(2,\)"):
        groundtruth.GroundTruth(V, F, sharp=[True, False])


def test_errors_equal_the_metrics_module_to_the_bit():
    # errors() computes the normals, areas and volume itself (the faces' cross products once,
    # the clean normals and the winding check once): the numbers must be metrics' own
    V, F = shapes.box(n=5)
    truth = groundtruth.GroundTruth(V, F)
    for seed in range(3):
        P = noise.add_gaussian_noise(V, F, 0.05, seed=seed)
        e = truth.errors(P)
        assert e["normal"] == float(metrics.normal_angle_error(P, V, F).mean())
        assert e["volume"] == metrics.enclosed_volume(P, F) / metrics.enclosed_volume(V, F)
        Q, w = groundtruth._points(P, F)
        assert np.array_equal(w[len(V):], 0.75 * geometry.face_areas(P, F))


def test_a_mesh_wound_against_itself_still_gets_its_volume():
    # a face wound against its neighbours: the plain signed sum would be wrong, so errors()
    # goes through metrics.enclosed_volume (which rewinds), as before
    V, F = shapes.box(n=4)
    G = F.copy()
    G[0] = G[0, [0, 2, 1]]
    with pytest.warns(Warning, match="wound against"):
        truth = groundtruth.GroundTruth(V, G)
    with pytest.warns(Warning, match="wound against"):
        e = truth.errors(1.1 * V)
    assert e["volume"] == pytest.approx(1.1**3, rel=1e-12)
