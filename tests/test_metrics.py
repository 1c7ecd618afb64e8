"""Tests for meshlap.metrics: zero on identical meshes, hand-computed values on small cases
(a translation, a known rotation, a known offset, a unit cube), exactness of the point-to-surface
distance against brute force, and one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import geometry, metrics, noise, shapes
from meshlap.errors import MeshError, MeshWarning
from meshlap.geometry import bounding_box_diagonal
from meshlap.metrics import (
    enclosed_volume,
    mean_dihedral_angle,
    measures,
    plane_rms,
    tangential_share,
)
from meshlap.smoothing import implicit
from trimesh.triangles import closest_point

# The unit cube [0, 1]³ as 12 outward triangles.
CUBE_V = np.array(
    [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]],
    dtype=np.float64,
)
CUBE_F = np.array(
    [[0, 2, 1], [0, 3, 2], [4, 5, 6], [4, 6, 7], [0, 1, 5], [0, 5, 4],
     [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]],
    dtype=np.int64,
)  # fmt: skip


def _rotation(axis, angle):
    axis = np.asarray(axis, dtype=np.float64)
    axis /= np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


@pytest.fixture(scope="module")
def sphere():
    return shapes.sphere(subdivisions=3)


def test_every_metric_is_zero_on_identical_meshes(sphere):
    V, F = sphere
    assert metrics.vertex_rms(V, V) == 0.0
    assert not metrics.normal_angle_error(V, V.copy(), F).any()
    d = metrics.surface_distance(V, V.copy(), F, samples=2000)
    # the samples are interpolated, so they lie on the surface up to rounding (~1e-17 here)
    assert d.hausdorff < 1e-15 and d.chamfer < 1e-16
    assert metrics.volume_ratio(V, V.copy(), F) == 1.0


def test_vertex_rms_of_a_translation(sphere):
    V, F = sphere
    t = np.array([0.3, -0.4, 1.2])  # |t| = 1.3
    assert metrics.vertex_rms(V + t, V) == pytest.approx(1.3 / bounding_box_diagonal(V), rel=1e-12)


def test_vertex_rms_of_isotropic_noise_is_sqrt3_alpha(sphere):
    V, F = sphere
    Vn = noise.add_gaussian_noise(V, F, 0.01, seed=0)
    assert metrics.vertex_rms(Vn, V) == pytest.approx(np.sqrt(3) * 0.01, rel=0.05)


def test_normal_angle_of_one_face_turned_about_its_edge():
    V = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1, 0], [2, 1, 0]])
    F = np.array([[0, 1, 2], [1, 3, 2]])
    W = V.copy()
    theta = np.radians(17.0)
    W[3] = [2.0, np.cos(theta), np.sin(theta)]  # face 1 turns about the axis through (2,0,0), x
    # face 1's normal turns by the angle between (0,1,0)->(2,0,0)->(2,c,s): computed by hand
    e1, e2 = W[3] - W[1], W[2] - W[1]
    n = np.cross(e1, e2)
    expected = np.degrees(np.arccos(n[2] / np.linalg.norm(n)))
    got = metrics.normal_angle_error(W, V, F)
    assert got[0] == 0.0 and got[1] == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("degrees", [1e-6, 0.5, 30.0, 90.0, 179.0])
def test_normal_angle_of_a_rotation_is_the_rotation_angle(degrees):
    # a face whose normal is perpendicular to the rotation axis turns by the full angle
    R = _rotation([1.0, 0.0, 0.0], np.radians(degrees))
    tri = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])  # normal +z, ⊥ to the x axis
    got = metrics.normal_angle_error(tri @ R.T, tri, [[0, 1, 2]])
    assert got[0] == pytest.approx(degrees, rel=1e-9)


def test_normal_angle_of_a_degenerate_face_is_90_with_a_warning():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    W = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0]])  # collinear
    with pytest.warns(metrics.DegenerateFaceWarning, match="1 face with zero area"):
        assert metrics.normal_angle_error(W, V, [[0, 1, 2]])[0] == 90.0


# --------------------------------------------------------------------------------------------
# surface distances


def test_hausdorff_and_chamfer_of_a_known_offset():
    V, F = shapes.plane_grid(nx=9, ny=9, size=2.0)
    D = bounding_box_diagonal(V)
    d = 0.037
    res = metrics.surface_distance(V + [0, 0, d], V, F, samples=3000, seed=4)
    assert res.hausdorff == pytest.approx(d / D, rel=1e-12)
    assert res.chamfer == pytest.approx(d / D, rel=1e-12)


def test_the_offset_is_exact_against_another_triangulation():
    V, F = shapes.plane_grid(nx=9, ny=9, size=2.0)
    W, G = shapes.plane_grid(nx=13, ny=7, size=2.0, jitter=0.3, seed=1)
    D = bounding_box_diagonal(V)
    res = metrics.surface_distance(W + [0, 0, 0.05], V, G, F_ref=F, samples=3000)
    assert res.hausdorff == pytest.approx(0.05 / D, rel=1e-12)
    assert res.chamfer == pytest.approx(0.05 / D, rel=1e-12)


def test_hausdorff_finds_a_raised_vertex_and_is_symmetric():
    V, F = shapes.plane_grid(nx=9, ny=9, size=2.0)
    W = V.copy()
    centre = 4 * 9 + 4
    W[centre, 2] = 0.2
    D = bounding_box_diagonal(V)
    ab = metrics.surface_distance(W, V, F, samples=2000)
    ba = metrics.surface_distance(V, W, F, samples=2000)
    assert ab.forward_max == pytest.approx(0.2 / D, rel=1e-12)  # the tip, 0.2 above the plane
    # the other way the farthest point of the flat plane from the tent is below its tip, nearer
    assert ab.backward_max < ab.forward_max
    assert ab.hausdorff * D == pytest.approx(ba.hausdorff * bounding_box_diagonal(W), rel=1e-12)


def test_point_surface_distance_is_exact_against_brute_force():
    V, F = shapes.sphere(subdivisions=2)
    V = noise.add_gaussian_noise(V, F, 0.03, seed=3)  # uneven faces: the bound has work to do
    P = np.random.default_rng(0).normal(size=(2000, 3)) * 1.3
    got, face = metrics.point_surface_distance(P, V, F)
    T = V[F]
    brute = np.full(len(P), np.inf)
    for f in range(len(F)):  # a loop over faces, in the test only: the reference answer
        q = closest_point(np.repeat(T[f : f + 1], len(P), axis=0), P)
        brute = np.minimum(brute, np.linalg.norm(P - q, axis=1))
    assert np.allclose(got, brute, rtol=0, atol=1e-14)
    q = closest_point(T[face], P)
    assert np.allclose(np.linalg.norm(P - q, axis=1), got, rtol=0, atol=1e-14)


def test_closest_point_regions_agree_with_trimesh():
    rng = np.random.default_rng(1)
    T = rng.normal(size=(5000, 3, 3))
    P = rng.normal(size=(5000, 3)) * 2
    Q = metrics._closest_on_triangles(P, T[:, 0], T[:, 1], T[:, 2])
    assert np.abs(Q - closest_point(T, P)).max() < 1e-12


def test_samples_are_seeded_on_the_surface_and_area_uniform():
    V, F = shapes.plane_grid(nx=3, ny=2, size=1.0)  # 4 triangles on x in [-0.5, 0.5]
    V = V * [1.0, 1.0, 0.0]
    V[V[:, 0] > 0, 0] = 3.0  # right column of cells 6x wider than the left: unequal areas
    P, face = metrics.sample_surface(V, F, 20000, seed=2)
    P2, _ = metrics.sample_surface(V, F, 20000, seed=2)
    assert np.array_equal(P, P2)
    assert np.abs(P[:, 2]).max() == 0.0
    left = np.mean(P[:, 0] < 0)
    p = 0.5 / 3.5  # the left column's share of the area
    assert left == pytest.approx(p, abs=4 * np.sqrt(p * (1 - p) / 20000))
    assert (P[:, 0] >= -0.5).all() and (P[:, 0] <= 3.0).all()


def test_distance_metrics_shrink_as_noise_shrinks(sphere):
    V, F = sphere
    prev = np.inf
    for alpha in (0.02, 0.005, 0.001):
        d = metrics.chamfer(noise.add_gaussian_noise(V, F, alpha, seed=0), V, F, samples=5000)
        assert d < prev
        prev = d


# --------------------------------------------------------------------------------------------
# volume and features


def test_volume_of_the_unit_cube_anywhere():
    assert metrics.enclosed_volume(CUBE_V, CUBE_F) == pytest.approx(1.0, rel=1e-14)
    assert metrics.enclosed_volume(CUBE_V + 1e6, CUBE_F) == pytest.approx(1.0, rel=1e-9)
    assert metrics.enclosed_volume(CUBE_V, CUBE_F[:, ::-1]) == pytest.approx(-1.0, rel=1e-14)
    assert metrics.volume_ratio(2.0 * CUBE_V, CUBE_V, CUBE_F) == pytest.approx(8.0, rel=1e-14)


def test_volume_of_an_open_mesh_is_refused():
    with pytest.raises(MeshError, match=r"^F: the mesh has 3 boundary edges: no enclosed volume"):
        metrics.enclosed_volume(CUBE_V, CUBE_F[1:])


def test_dihedral_angles_and_sharp_faces_of_the_cube():
    angle, pairs = metrics.dihedral_angles(CUBE_V, CUBE_F)
    assert len(angle) == 18  # 12 cube edges + 6 square diagonals
    assert np.allclose(np.sort(angle), [0.0] * 6 + [90.0] * 12, atol=1e-12)
    assert metrics.sharp_faces(CUBE_V, CUBE_F, 30.0).all()
    assert not metrics.sharp_faces(CUBE_V, CUBE_F, 90.0).any()  # strictly greater


def test_sharp_faces_of_a_smooth_sphere_and_the_vertex_ring(sphere):
    V, F = sphere
    assert not metrics.sharp_faces(V, F, 30.0).any()
    assert metrics.sharp_faces(V, F, 0.0).all()
    ring = metrics.sharp_faces(CUBE_V, CUBE_F, 30.0, ring="vertex")
    assert ring.all()


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda V, F: metrics.vertex_rms(V, V[:-1]), r"^V_ref: shape \(641, 3\), expected"),
        (lambda V, F: metrics.normal_angle_error(V, V[:-1], F), r"^V_ref: shape"),
        (lambda V, F: metrics.hausdorff(V, V, F, samples=0), r"^samples: 0 is not an integer"),
        (lambda V, F: metrics.sharp_faces(V, F, 200.0), r"^angle: 200.0 is not a finite"),
        (lambda V, F: metrics.sharp_faces(V, F, 30.0, ring="face"), r"^ring: 'face' is not"),
        (lambda V, F: metrics.sample_surface(V, F, -1), r"^count: -1 is not an integer >= 0$"),
        (lambda V, F: metrics.vertex_rms(V, 0 * V), r"^V_ref: all vertices coincide"),
    ],
)
def test_bad_arguments_give_one_line(sphere, call, message):
    V, F = sphere
    with pytest.raises(ValueError, match=message) as info:
        call(V, F)
    assert "\n" not in str(info.value)


# ------------------------------------------------------------------------------------------------
# measures along a smoothing run (sections 5-6)

def test_measures_on_known_shapes():
    V, F = shapes.sphere(subdivisions=4)
    assert enclosed_volume(V, F) == pytest.approx(4 / 3 * np.pi, rel=0.01)
    assert enclosed_volume(V + 5.0, F) == pytest.approx(enclosed_volume(V, F), rel=1e-12)
    h = np.sqrt(geometry.vertex_mean_squared_edge_length(V, F).mean())
    # neighbouring face centroids are ≈ h/√3 apart on the unit sphere
    assert mean_dihedral_angle(V, F) == pytest.approx(h / np.sqrt(3), rel=0.05)
    Vp, Fp = shapes.plane_grid(nx=5, ny=5)
    assert mean_dihedral_angle(Vp, Fp) == 0.0
    assert tangential_share(V, 1.1 * V, F) < 1e-3  # radial motion is normal


def test_measures_of_the_input_are_neutral():
    V, F = shapes.sphere(subdivisions=2)
    V = noise.add_gaussian_noise(V, F, 0.2, seed=0, direction="normal", relative_to="edge")
    m = measures(V, V, F)
    assert m["displacement"] == 0.0 and m["volume"] == 1.0
    assert m["dihedral"] == mean_dihedral_angle(V, F)
    Vp, Fp = shapes.plane_grid(nx=16, ny=16)
    Vp = noise.add_gaussian_noise(Vp, Fp, 0.2, seed=0, direction="normal", relative_to="edge")
    mp = measures(Vp, implicit(Vp, Fp, 1e-3, 2, preserve_volume=False), Fp)
    assert mp["area"] < 1.0 and mp["plane_rms"] < measures(Vp, Vp, Fp)["plane_rms"]


def test_plane_rms_is_the_rms_distance_to_a_tilted_plane():
    rng = np.random.default_rng(0)
    xy = rng.uniform(size=(500, 2))
    d = rng.normal(scale=0.01, size=500)
    n = np.array([1.0, 2.0, 2.0]) / 3.0
    P = np.c_[np.zeros(500), xy] @ np.linalg.qr(np.c_[n, [0, 1, -1], [4, -1, -1]])[0].T
    assert plane_rms(P) == pytest.approx(0.0, abs=1e-14)
    assert plane_rms(P + d[:, None] * n) == pytest.approx(np.std(d), rel=0.02)



def test_memo_is_keyed_by_content_not_identity():
    """The connectivity kept between calls follows the faces' contents: the same array edited
    in place (a face rewound) is measured afresh, and the kept arrays cannot be written."""
    from meshlap.shapes import sphere

    V, F = sphere(subdivisions=2)
    F = F.copy()
    before = metrics.enclosed_volume(V, F)
    pairs, _ = metrics._edge_face_pairs(F)
    with pytest.raises(ValueError):
        pairs[0, 0] = 1
    F[0] = F[0, ::-1]  # in place: same object, other contents
    with pytest.warns(MeshWarning, match="wound against"):
        after = metrics.enclosed_volume(V, F)
    assert after == pytest.approx(before)
    assert metrics.measures(V, 1.1 * V, F)["volume"] == pytest.approx(1.1**3)
