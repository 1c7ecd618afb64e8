"""Tests for meshlap.denoise and the modules it gathers (normal_filters, vertex_update, blind):
the face adjacency, invariants of the three filters (fixed points, equivariance, inputs kept,
going on from given normals), the tangential relaxation of the vertex update, denoising a noisy
sphere improves every metric, on a noisy box the feature-preserving filters beat implicit
Laplacian smoothing at the sharp edges and guided filtering beats bilateral filtering at strong
noise, the dispatch's units (diffusion times, Taubin's pass band), and one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import (
    blind,
    denoise,
    metrics,
    noise,
    operators,
    shapes,
    smoothing,
    solvers,
    sure,
    topology,
)
from meshlap.geometry import bounding_box_diagonal, face_normals, mean_edge_length

FILTERS = {"sun2007": denoise.sun2007, "bilateral_normal": denoise.bilateral_normal,
           "guided_normal": denoise.guided_normal}


def box(n=16, *, jitter=0.3, seed=0):
    """The test box: ``shapes.box`` (kept under this name for ``bench/denoise.py``)."""
    return shapes.box(n=n, jitter=jitter, seed=seed)


def implicit_smoothing(V, F, lam):
    """One implicit step (M − λC) P' = M P (Desbrun et al. 1999), λ a length²."""
    C, M = operators.laplace_beltrami(V, F)
    return solvers.factor((M - lam * C).tocsc()).solve(M @ V)


@pytest.fixture(scope="module")
def cube():
    V, F = box(16)
    assert topology.euler_characteristic(F) == 2 and len(topology.boundary_edges(F)) == 0
    assert metrics.enclosed_volume(V, F) == pytest.approx(8.0, rel=1e-12)
    return V, F


@pytest.fixture(scope="module")
def sphere():
    return shapes.sphere(subdivisions=4)


# --------------------------------------------------------------------------------------------
# face adjacency


def test_vertex_ring_counts(sphere):
    V, F = sphere
    nb = denoise.face_neighbours(F, len(V))
    count = np.bincount(nb.first, minlength=len(F)) + np.bincount(nb.second, minlength=len(F))
    # faces at the three corners, less the face itself (3 times) and its 3 edge neighbours
    # (each counted at two corners): on a closed manifold
    faces_at = np.bincount(F.ravel(), minlength=len(V))
    assert np.array_equal(count, faces_at[F].sum(axis=1) - 6)
    assert (nb.first < nb.second).all()
    assert np.bincount(nb.first[nb.adjacent], minlength=len(F)).sum() == 3 * len(F) // 2


def test_edge_ring_is_the_three_edge_neighbours(sphere):
    V, F = sphere
    nb = denoise.face_neighbours(F, len(V), ring="edge")
    count = np.bincount(nb.first, minlength=len(F)) + np.bincount(nb.second, minlength=len(F))
    assert (count == 3).all() and nb.adjacent.all()
    pairs, _ = metrics._edge_face_pairs(F)
    assert np.array_equal(np.stack([nb.first, nb.second], 1), pairs[np.lexsort(pairs.T[::-1])])


# --------------------------------------------------------------------------------------------
# invariants


@pytest.mark.parametrize("name", FILTERS)
def test_a_flat_irregular_plane_is_a_fixed_point(name):
    V, F = shapes.plane_grid(nx=12, ny=12, jitter=0.3, seed=2)
    out = FILTERS[name](V, F)
    assert np.abs(out[:, 2]).max() < 1e-15
    # the update moves vertices only along the (unchanged) normals: nothing moves in-plane
    assert np.abs(out - V).max() < 1e-15


@pytest.mark.parametrize("name", FILTERS)
def test_inputs_are_not_modified_and_scale_and_translation_commute(name, sphere):
    V, F = sphere
    Vn = noise.add_gaussian_noise(V, F, 0.003, seed=4)
    keep_V, keep_F = Vn.copy(), F.copy()
    out = FILTERS[name](Vn, F)
    assert np.array_equal(Vn, keep_V) and np.array_equal(F, keep_F)
    moved = FILTERS[name](2.5 * Vn + [1.0, -3.0, 0.5], F)
    assert np.allclose(moved, 2.5 * out + [1.0, -3.0, 0.5], rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", FILTERS)
def test_zero_iterations_change_nothing(name, sphere):
    V, F = sphere
    Vn = noise.add_gaussian_noise(V, F, 0.003, seed=4)
    assert np.array_equal(FILTERS[name](Vn, F, normal_iterations=0, vertex_iterations=0), Vn)


def test_fit_vertices_to_the_true_normals_recovers_the_flat_sides(cube):
    V, F = cube
    Vn = noise.add_gaussian_noise(V, F, 0.005, seed=1, direction="normal")
    out = denoise.fit_vertices(Vn, F, face_normals(V, F), iterations=200)
    # with the clean normals, only the (unknown) offset of each plane is left to fit
    assert (
        metrics.normal_angle_error(out, V, F).mean()
        < 0.2 * metrics.normal_angle_error(Vn, V, F).mean()
    )


def test_a_neighbourhood_can_be_reused(sphere):
    V, F = sphere
    Vn = noise.add_gaussian_noise(V, F, 0.003, seed=4)
    nb = denoise.face_neighbours(F, len(V))
    for name, f in FILTERS.items():
        assert np.array_equal(f(Vn, F, neighbours=nb), f(Vn, F)), name
    # what it keeps from one call to the next (patches, the umbrella operator, the pair-sum
    # matrices) changes nothing: a second call on other positions and options is a fresh one's
    W = noise.add_gaussian_noise(V, F, 0.006, seed=5)
    for name, f in FILTERS.items():
        kept = f(W, F, neighbours=nb, tangential=0.5, normal_iterations=3)
        assert np.array_equal(kept, f(W, F, tangential=0.5, normal_iterations=3)), name


def test_the_pair_sum_is_the_symmetric_weight_matrix_times_x(sphere):
    import scipy.sparse as sp

    V, F = sphere
    nb = denoise.face_neighbours(F, len(V))
    rng = np.random.default_rng(0)
    for _ in range(3):  # the kept matrices take each call's weights
        w, X = rng.random(nb.first.size), rng.random((len(F), 3))
        W = sp.csr_matrix((w, (nb.first, nb.second)), shape=(len(F), len(F)))
        np.testing.assert_allclose(nb.symmetric_sum(w, X), (W + W.T) @ X, rtol=1e-13)


# --------------------------------------------------------------------------------------------
# what denoising must achieve


@pytest.mark.parametrize("direction", noise.DIRECTIONS)
@pytest.mark.parametrize("name", FILTERS)
def test_denoising_a_noisy_sphere_improves_every_metric(name, direction, sphere):
    V, F = sphere
    Vn = noise.add_gaussian_noise(V, F, 0.002, seed=0, direction=direction)
    out = FILTERS[name](Vn, F)  # the paper's defaults
    assert metrics.vertex_rms(out, V) < metrics.vertex_rms(Vn, V)
    before, after = metrics.normal_angle_error(Vn, V, F), metrics.normal_angle_error(out, V, F)
    assert after.mean() < 0.3 * before.mean() and after.max() < before.max()
    d0 = metrics.surface_distance(Vn, V, F, samples=5000)
    d1 = metrics.surface_distance(out, V, F, samples=5000)
    assert d1.hausdorff < d0.hausdorff and d1.chamfer < 0.6 * d0.chamfer
    # The noise leaves the volume unchanged in expectation, so there is nothing to improve:
    # the filters must not shrink the sphere (Laplacian smoothing would).
    assert abs(metrics.volume_ratio(out, V, F) - 1.0) < 1e-3


@pytest.mark.parametrize("name", FILTERS)
def test_sharp_edges_stay_closer_to_the_truth_than_with_implicit_smoothing(name, cube):
    V, F = cube
    sharp = metrics.sharp_faces(V, F, 30.0)
    assert sharp.sum() > 0.05 * len(F)
    Vn = noise.add_gaussian_noise(V, F, 0.003, seed=2)
    out = FILTERS[name](Vn, F)
    rms = metrics.vertex_rms(out, V)
    sharp_error = metrics.normal_angle_error(out, V, F)[sharp].mean()
    # Implicit smoothing at its oracle λ (smallest vertex RMS), and at every λ of a grid: it
    # never gets as close in vertex RMS as the filter, and at every λ its normals next to the
    # sharp edges are worse; so at equal (or better) vertex RMS, the filter wins at the edges.
    best = denoise.oracle_search(
        lambda lam: metrics.vertex_rms(implicit_smoothing(Vn, F, lam), V), 1e-6, 1e-1
    )
    assert rms <= best.value
    # (guided filtering by a factor 2 only: at the cube's corners every patch around a face
    # spans a crease, so the guidance there is a blend, and the corner faces keep ~60° errors)
    factor = 2.0 if name == "guided_normal" else 3.0
    for lam in (*np.geomspace(1e-6, 1e-1, 11), best.best):
        smoothed = implicit_smoothing(Vn, F, lam)
        assert metrics.normal_angle_error(smoothed, V, F)[sharp].mean() > factor * sharp_error


# --------------------------------------------------------------------------------------------
# bad parameters


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda V, F: denoise.sun2007(V, F, threshold=1.5),
         r"^threshold: 1.5 is not a finite number in \[-1, 1\)$"),
        (lambda V, F: denoise.sun2007(V, F, threshold=-1.1), r"^threshold: -1.1 is not a "),
        (lambda V, F: denoise.sun2007(V, F, normal_iterations=-1),
         r"^normal_iterations: -1 is not an integer in \[0, "),
        (lambda V, F: denoise.sun2007(V, F, vertex_iterations=2.5),
         r"^vertex_iterations: 2.5 is not an integer"),
        (lambda V, F: denoise.sun2007(V, F, ring="face"), r"^ring: 'face' is not one of"),
        (lambda V, F: denoise.bilateral_normal(V, F, sigma_s=0.0),
         r"^sigma_s: 0.0 is not a .*underflow"),
        (lambda V, F: denoise.bilateral_normal(V, F, sigma_c=-1.0),
         r"^sigma_c: -1.0 is not a finite number in"),
        (lambda V, F: denoise.bilateral_normal(V, F, neighbours=3), r"^neighbours: expected a"),
        (
            lambda V, F: denoise.sun2007(V, F, neighbours=denoise.face_neighbours(F[1:], len(V))),
            r"^neighbours: built for other faces",
        ),
        (lambda V, F: denoise.fit_vertices(V, F, np.zeros((2, 3))), r"^N: shape \(2, 3\)"),
        (lambda V, F: denoise.fit_vertices(V, F, face_normals(V, F), tangential=2.0),
         r"^tangential: must be in \[0, 1\]"),
        (lambda V, F: denoise.guided_normal(V, F, sigma_s=-1.0), r"^sigma_s: -1.0 is not a"),
        (lambda V, F: denoise.filter_normals_guided(
            V, F, neighbours=denoise.face_neighbours(F, len(V), ring="edge")),
         r"^neighbours: guided filtering needs the vertex ring"),
        (lambda V, F: denoise.filter_normals_sun(V, F, normals=np.zeros((3, 3))),
         r"^normals: shape \(3, 3\)"),
    ],
)
def test_bad_parameters_give_one_line(sphere, call, message):
    V, F = sphere
    with pytest.raises(ValueError, match=message) as info:
        call(V, F)
    assert "\n" not in str(info.value)


# --------------------------------------------------------------------------------------------
# the blind rule and denoise()


@pytest.fixture(scope="module")
def small_noisy_sphere():
    V, F = shapes.sphere(subdivisions=3)
    return V, F, noise.add_gaussian_noise(V, F, 0.004, seed=5)


@pytest.mark.parametrize("direction", noise.DIRECTIONS)
def test_noise_scale_reads_the_noise_and_the_clean_edge_length(direction):
    V, F = shapes.sphere(subdivisions=4)
    E = topology.edges(F)
    l_rms = float(np.sqrt(np.mean(np.sum((V[E[:, 0]] - V[E[:, 1]]) ** 2, axis=1))))
    lbar = mean_edge_length(V, F)
    Vn = noise.add_gaussian_noise(V, F, 0.3 * lbar / bounding_box_diagonal(V), seed=1,
                                  direction=direction)
    sigma, lhat = denoise.noise_scale(Vn, F)
    assert sigma == pytest.approx(0.3 * lbar, rel=0.05)
    # the noise's 2σ² (normal) and 4σ_t² (tangential) taken out of the noisy mean squared edge:
    # without it the isotropic copy's edges read 0.3·√6 ≈ 0.73 of l̄ too long in quadrature
    assert lhat == pytest.approx(l_rms, rel=0.05)


@pytest.mark.parametrize("method", denoise.METHODS)
def test_blind_denoising_of_a_noisy_sphere_improves_rms_and_normals(method, small_noisy_sphere):
    V, F, Vn = small_noisy_sphere
    params = denoise.blind_parameters(Vn, F, method)
    assert all(type(v) in (int, float) for v in params.values()), params
    out = denoise.denoise(Vn, F, method)
    assert np.array_equal(out, denoise.denoise(Vn, F, method, **params))  # the same rule
    assert metrics.vertex_rms(out, V) < metrics.vertex_rms(Vn, V)
    before, after = metrics.normal_angle_error(Vn, V, F), metrics.normal_angle_error(out, V, F)
    assert after.mean() < 0.8 * before.mean()


@pytest.mark.parametrize("method", denoise.METHODS)
def test_blind_keys_are_the_keys_the_rule_sets(method, small_noisy_sphere):
    # denoise() skips the blind rule when every parameter it sets is given: it must know them
    _, F, Vn = small_noisy_sphere
    assert blind.blind_keys(method) == set(denoise.blind_parameters(Vn, F, method))


def test_blind_strength_grows_with_the_noise():
    V, F = shapes.ellipsoid(subdivisions=4)
    low, high = (noise.add_gaussian_noise(V, F, x, seed=0, relative_to="edge")
                 for x in (0.1, 0.5))
    # (the filters' SURE picks are two parameters at once, and need not grow one by one)
    for method, key in (("implicit", "lam"), ("heat", "t"), ("explicit", "t")):
        assert (denoise.blind_parameters(low, F, method)[key]
                <= denoise.blind_parameters(high, F, method)[key]), method


def test_sure_pick_is_the_vertex_of_the_parabola_in_log_lambda():
    lam0 = 2.0**0.3
    grid = [2.0**k for k in range(-3, 4)]
    curve = {"points": [{"lam": g} for g in grid], "sigma": 0.0, "n": 10, "lines": 1,
             "line": [0] * len(grid),
             "residual": np.array([(np.log(g) - np.log(lam0)) ** 2 + 5.0 for g in grid]),
             "div": np.zeros(len(grid))}
    assert blind.sure_pick(curve, 1.0)["lam"] == pytest.approx(lam0, rel=1e-12)
    # at an end of the grid, that end
    curve["residual"] = np.arange(len(grid), dtype=float)
    assert blind.sure_pick(curve, 1.0) == {"lam": grid[0]}
    # κ weighs the divergence: a larger κ moves the pick to the smoother setting
    curve = {"points": [{"lam": 1.0}, {"lam": 2.0}], "sigma": 1.0, "n": 10, "lines": 1,
             "line": [0, 0], "residual": np.array([1.0, 3.0]), "div": np.array([5.0, 4.0])}
    assert blind.sure_pick(curve, 1.0) == {"lam": 1.0}
    assert blind.sure_pick(curve, 1.5) == {"lam": 2.0}


def test_the_filters_pick_runs_only_the_lines_it_needs_and_picks_the_same(small_noisy_sphere):
    _, F, Vn = small_noisy_sphere
    kappa = blind.SURE_KAPPA["bilateral"]
    full = blind.sure_curve(Vn, F, "bilateral")
    lazy = blind.sure_curve(Vn, F, "bilateral", kappa=kappa)
    assert set(full["line"]) == set(range(full["lines"]))
    assert set(lazy["line"]) < set(full["line"])
    assert blind.sure_pick(lazy, kappa) == blind.sure_pick(full, kappa)
    # the lazy curve's lines are the full one's numbers (the same runs, the same probes)
    rows = np.isin(full["line"], lazy["line"])
    np.testing.assert_array_equal(full["residual"][rows], lazy["residual"])
    np.testing.assert_array_equal(full["div"][rows], lazy["div"])
    with pytest.raises(ValueError, match="^curve: no line"):
        blind.sure_pick({**lazy, "residual": -lazy["residual"]}, kappa)


@pytest.mark.parametrize("start", range(6))
def test_the_walk_finds_the_least_of_a_valley(start):
    risk = [abs(i - start) + 1.0 for i in range(6)]
    seen = blind._walk(6, lambda i: risk[i])
    assert min(seen, key=seen.get) == start
    assert all(j in seen for j in (start - 1, start + 1) if 0 <= j < 6)


@pytest.mark.parametrize("direction", noise.DIRECTIONS)
def test_sure_tracks_the_true_normal_risk_of_implicit_smoothing(direction):
    V, F = shapes.sphere(subdivisions=3)
    lbar = mean_edge_length(V, F)
    Vn = noise.add_gaussian_noise(V, F, 0.4 * lbar / bounding_box_diagonal(V), seed=3,
                                  direction=direction)
    curve = blind.sure_curve(Vn, F, "implicit")
    N = sure.pilot_normals(Vn, F)
    true = np.array([np.sum(np.einsum("ij,ij->i", denoise.denoise(Vn, F, "implicit", **p) - V,
                                      N) ** 2) for p in curve["points"]])
    est = sure.risk(curve["residual"], curve["div"], curve["sigma"], curve["n"])
    # the estimate's least risk is within one grid step (a factor 2 in λ) of the true one's
    # and its risk there within 15 % of the true least risk (the risk spans 10× and more)
    assert abs(int(np.argmin(est)) - int(np.argmin(true))) <= 1
    assert true[int(np.argmin(est))] <= 1.15 * true.min()
    assert true.max() > 10 * true.min()


def test_implicit_step_keeps_a_closed_volume_and_does_not_rescale_an_open_mesh():
    V, F = shapes.sphere(subdivisions=3)
    Vn = noise.add_gaussian_noise(V, F, 0.01, seed=1)
    P = blind.implicit_step(Vn, F, 1e-2)
    assert metrics.enclosed_volume(P, F) == pytest.approx(metrics.enclosed_volume(Vn, F),
                                                         rel=1e-10)
    V, F = shapes.cylinder_open(nu=24, nv=8)
    Vn = noise.add_gaussian_noise(V, F, 0.01, seed=1)
    # noise adds area: keeping the noisy area would inflate the result
    assert topology.boundary_edges(F).size
    P = blind.implicit_step(Vn, F, 1e-2)
    assert np.array_equal(P, smoothing.implicit(Vn, F, 1e-2, 1, update=False,
                                                preserve_volume=False))
    assert np.array_equal(denoise.denoise(Vn, F, "implicit", lam=1e-2), P)


def test_given_parameters_override_the_blind_ones(small_noisy_sphere):
    _, F, Vn = small_noisy_sphere
    out = denoise.denoise(Vn, F, "implicit", lam=1e-3, iterations=2)
    assert np.array_equal(out, smoothing.implicit(Vn, F, 1e-3, 2, update=False))
    out = denoise.denoise(Vn, F, "sun2007", normal_iterations=3, threshold=0.5)
    fixed = denoise.blind_parameters(Vn, F, "sun2007")  # the rest by the blind rule
    assert np.array_equal(out, denoise.sun2007(
        Vn, F, normal_iterations=3, threshold=0.5, vertex_iterations=fixed["vertex_iterations"],
        tangential=fixed["tangential"]))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"method": "median"}, r"^method: 'median' is not one of"),
        ({"method": "implicit", "threshold": 0.3},
         r"^threshold: not a parameter of implicit; known: iterations, lam$"),
        ({"method": "spectral", "k": 0},
         r"^k: 0 is not an integer in \[1, 642\] \(the vertex count\)$"),
        ({"method": "spectral", "k": 2.5}, r"^k: 2.5 is not an integer"),
        ({"method": "heat", "t": -1.0}, r"^t: "),
        ({"method": "heat", "t": 1e-3, "k": 5}, r"^k: not a parameter of heat"),
        ({"method": "explicit", "t": -1.0}, r"^t: -1.0 is not a finite number >= 0"),
        ({"method": "taubin", "k_pb": 2.5, "iterations": 3}, r"^k_pb: 2.5 is not a finite"),
        ({"method": "implicit", "lam": -1.0, "iterations": 1}, r"^lam: "),
        ({"method": "sun2007", "threshold": 2.0},
         r"^threshold: 2.0 is not a finite number in \[-1, 1\)$"),
        ({"method": "spectral", "k": 5, "basis": (np.zeros(2), np.zeros((3, 2)), None)},
         r"^basis: 2 eigenvectors of 3 vertices"),
    ],
)
def test_denoise_bad_arguments_give_one_line(kwargs, message, small_noisy_sphere):
    _, F, Vn = small_noisy_sphere
    args = dict(kwargs)
    method = args.pop("method")
    with pytest.raises(ValueError, match=message) as info:
        denoise.denoise(Vn, F, method, **args)
    assert "\n" not in str(info.value)
    with pytest.raises(ValueError, match="^method: "):
        denoise.blind_parameters(Vn, F, "median")


# --------------------------------------------------------------------------------------------
# going on from given normals; the tangential relaxation; guided filtering


@pytest.mark.parametrize("name", ["sun", "bilateral", "guided"])
def test_filtering_on_from_given_normals_equals_one_run(name, cube):
    V, F = cube
    Vn = noise.add_gaussian_noise(V, F, 0.004, seed=3, direction="normal")
    fn = getattr(denoise, f"filter_normals_{name}")
    nb = denoise.face_neighbours(F, len(V))
    once = fn(Vn, F, iterations=7, neighbours=nb)
    twice = fn(Vn, F, iterations=4, neighbours=nb, normals=fn(Vn, F, iterations=3,
                                                              neighbours=nb))
    np.testing.assert_allclose(twice, once, rtol=0, atol=1e-12)


def test_tangential_relaxation_moves_vertices_in_their_plane_only():
    V, F = shapes.plane_grid(nx=12, ny=12, jitter=0.0)
    rng = np.random.default_rng(0)
    W = V.copy()
    inner = ~np.isin(np.arange(len(V)), topology.boundary_vertices(F, len(V)).nonzero()[0])
    W[inner, :2] += 0.3 / 11 * rng.standard_normal((inner.sum(), 2))  # in the plane
    N = face_normals(V, F)
    plain = denoise.fit_vertices(W, F, N, iterations=20)
    relaxed = denoise.fit_vertices(W, F, N, iterations=20, tangential=0.5)
    np.testing.assert_allclose(plain, W, atol=1e-15)  # Sun et al.'s update: nothing to do
    assert np.abs(relaxed[:, 2]).max() == 0.0  # still the plane
    np.testing.assert_array_equal(relaxed[~inner], W[~inner])  # the boundary stays
    # and the triangles are better shaped: the smallest angle grows
    from meshlap.geometry import face_angles

    assert face_angles(relaxed, F).min() > 1.5 * face_angles(W, F).min()


def test_tangential_relaxation_untangles_isotropic_noise(cube):
    V, F = cube
    lbar = mean_edge_length(V, F)
    Vn = noise.add_gaussian_noise(V, F, 0.4 * lbar / bounding_box_diagonal(V), seed=0)
    nb = denoise.face_neighbours(F, len(V))
    N = denoise.filter_normals_bilateral(Vn, F, iterations=20, neighbours=nb)
    errors = [metrics.normal_angle_error(denoise.fit_vertices(
        Vn, F, N, iterations=20, neighbours=nb, tangential=t), V, F).mean() for t in (0.0, 0.5)]
    assert errors[1] < 0.75 * errors[0]  # Sun et al.'s update keeps the folded faces


def test_guided_filtering_keeps_a_clean_box_and_beats_bilateral_at_strong_noise(cube):
    V, F = cube
    N = denoise.filter_normals_guided(V, F, iterations=10)
    error = np.degrees(np.arccos(np.clip((N * face_normals(V, F)).sum(1), -1, 1)))
    # at the 8 corners every patch around a face spans a crease, and the guidance is a blend:
    # a few faces there turn by tens of degrees, and their error leaks to their neighbours
    # iteration by iteration; elsewhere a patch on one side exists and the normals barely move
    assert np.median(error) < 0.05 and np.percentile(error, 99) < 5.0 and error.mean() < 1.0
    lbar = mean_edge_length(V, F)
    Vn = noise.add_gaussian_noise(V, F, 0.5 * lbar / bounding_box_diagonal(V), seed=0,
                                  direction="normal")
    sharp = metrics.sharp_faces(V, F, 30.0)
    err = {}
    for name in ("bilateral_normal", "guided_normal"):
        P = FILTERS[name](Vn, F, sigma_s=0.35, normal_iterations=30, vertex_iterations=20,
                          tangential=0.5)
        err[name] = metrics.normal_angle_error(P, V, F)[sharp].mean()
    # the guidance comes from the most consistent patch: one side of a crease, not both
    assert err["guided_normal"] < 0.7 * err["bilateral_normal"], err


def test_guided_filtering_is_rotation_equivariant(cube):
    V, F = cube
    Vn = noise.add_gaussian_noise(V, F, 0.004, seed=1)
    Q, _ = np.linalg.qr(np.random.default_rng(2).standard_normal((3, 3)))
    # (to 1e-6: the patches are ranked in float32, so a near tie may fall either way)
    np.testing.assert_allclose(denoise.guided_normal(Vn @ Q.T, F), denoise.guided_normal(
        Vn, F) @ Q.T, atol=1e-6)


# --------------------------------------------------------------------------------------------
# the dispatch's units


def test_explicit_runs_for_the_diffusion_time_it_is_given(small_noisy_sphere):
    _, F, Vn = small_noisy_sphere
    step = 0.5 * smoothing.stable_step(Vn, F)
    t = 7.3 * step
    assert denoise.explicit_steps(t, step) == (8, pytest.approx(t / 8))
    out = denoise.denoise(Vn, F, "explicit", t=t)
    np.testing.assert_allclose(out, smoothing.explicit(Vn, F, t / 8, 8, update=False),
                               atol=1e-15)
    assert np.array_equal(denoise.denoise(Vn, F, "explicit", t=0.0), Vn)


def test_taubin_is_taubin_on_the_normalised_laplacian(small_noisy_sphere):
    _, F, Vn = small_noisy_sphere
    mu = denoise.taubin_mu(0.5, 0.1)
    assert 1 / 0.5 + 1 / mu == pytest.approx(0.1)
    out = denoise.denoise(Vn, F, "taubin", k_pb=0.1, iterations=5)
    np.testing.assert_allclose(out, smoothing.taubin(Vn, F, 0.5, mu, 5, laplacian="uniform",
                                                     update=False), atol=1e-15)
    # the pair's gain: 1 at 0 and at the pass band, below 1 beyond it, 0 at k = 2 for λ = ½
    k = np.array([0.0, 0.1, 1.0, 2.0])
    assert ((1 - 0.5 * k) * (1 - mu * k)).round(12).tolist()[0:2] == [1.0, 1.0]
    assert (1 - 0.5 * 2.0) * (1 - mu * 2.0) == 0.0


def test_heat_is_the_exact_kernel(small_noisy_sphere):
    from meshlap import diffusion

    _, F, Vn = small_noisy_sphere
    np.testing.assert_allclose(denoise.denoise(Vn, F, "heat", t=1e-3),
                               diffusion.heat_kernel(Vn, F, 1e-3), atol=1e-15)
