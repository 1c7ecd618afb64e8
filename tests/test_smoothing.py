"""Tests for meshlap.smoothing: invariants of the flows, the stability limit, the guards."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.linalg
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from meshlap import geometry, operators, shapes, topology
from meshlap.errors import DegenerateFaceWarning, MeshError
from meshlap.mesh import load_mesh
from meshlap.metrics import enclosed_volume, mean_dihedral_angle, plane_rms, tangential_share
from meshlap.smoothing import SmoothingError, explicit, implicit, stable_step, taubin


def _noisy_sphere(level=3, sigma=0.2, seed=0):
    V, F = shapes.sphere(subdivisions=level)
    h = np.sqrt(geometry.vertex_mean_squared_edge_length(V, F).mean())
    rng = np.random.default_rng(seed)
    return V + rng.normal(scale=sigma * h, size=V.shape), F


def _noisy_plane(seed=0):
    V, F = shapes.plane_grid(nx=16, ny=16, size=1.0)
    rng = np.random.default_rng(seed)
    V = V.copy()
    V[:, 2] += rng.normal(scale=0.01, size=len(V))
    return V, F


def _roughness(P, C, M):
    """M-norm of L P for a fixed operator: the noise the explicit step damps or amplifies."""
    m = M.diagonal()
    LP = (C @ P) / m[:, None]
    return float(np.sqrt(np.sum(m[:, None] * LP * LP)))


@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
def test_a_flat_mesh_stays_flat(laplacian):
    V, F = shapes.plane_grid(nx=9, ny=7, size=2.0, jitter=0.2, seed=1)
    lam = 0.5 * stable_step(V, F, laplacian=laplacian, exact=True)
    # The refreshed cotangent flow of this jittered grid flings a corner vertex out at step 5
    # (its extent 1.1 → 2.6×, 5.4× by step 25): that is divergence, caught as it happens.
    update = laplacian == "uniform"
    for P in (explicit(V, F, lam, 20, laplacian=laplacian, update=update),
              taubin(V, F, lam, -1.05 * lam, 10, laplacian=laplacian, update=update),
              implicit(V, F, 1e-2, 5, preserve_volume=False)):
        assert np.abs(P[:, 2]).max() <= 1e-15
        assert plane_rms(P) <= 1e-15
    if laplacian == "cotan":
        with pytest.raises(SmoothingError, match="diverged: the mesh's extent grew .* at "
                                                  "iteration 5 of 20.* of the moving mesh"):
            explicit(V, F, lam, 20)


def test_fixed_vertices_do_not_move_at_all():
    V, F = _noisy_plane()
    bnd = topology.boundary_vertices(F, len(V))
    lam = 0.5 * stable_step(V, F)
    runs = [explicit(V, F, lam, 30, fixed=bnd), taubin(V, F, lam, -1.1 * lam, 10, fixed=bnd),
            implicit(V, F, 1e-3, 3, fixed=bnd), implicit(V, F, 1e-3, 3, fixed=bnd, update=False),
            implicit(V, F, 1e-3, 3, fixed=np.flatnonzero(bnd), solver="direct")]
    for P in runs:
        assert np.array_equal(P[bnd], V[bnd])
        assert np.abs(P[~bnd] - V[~bnd]).max() > 0  # the rest did move


def test_boundary_left_free_moves_inwards():
    V, F = _noisy_plane()
    bnd = topology.boundary_vertices(F, len(V))
    P = explicit(V, F, 0.5 * stable_step(V, F), 30)
    assert np.abs(P[bnd] - V[bnd]).max() > 1e-3  # the free boundary shrinks


@pytest.mark.parametrize("update", [False, True])
def test_below_the_stable_step_the_noise_never_grows(update):
    V, F = _noisy_sphere()
    C, M = operators.laplace_beltrami(V, F)
    lam = 0.9 * stable_step(V, F)
    history = [_roughness(V, C, M)]
    explicit(V, F, lam, 60, update=update,
             callback=lambda i, P: history.append(_roughness(P, C, M)))
    if update:  # the refreshed operator is not the one measured against: decays overall
        assert history[-1] < 0.5 * history[0]
        assert max(history) <= history[0] * (1 + 1e-12)
    else:  # exactly non-increasing in the M-norm
        assert np.all(np.diff(history) <= 1e-12 * history[0])


def test_above_the_stable_step_it_explodes():
    # With a fixed operator the top mode grows by |1 - 1.5 * 2| = 2 a step. (With the operator
    # refreshed the limit moves with the mesh: smoothing the worst triangles raises it, so the
    # input's bound is exact only for the first step.)
    V, F = _noisy_sphere()
    C, M = operators.laplace_beltrami(V, F)
    history = []
    explicit(V, F, 1.5 * stable_step(V, F, exact=True), 60, update=False, detect_divergence=False,
             callback=lambda i, P: history.append(_roughness(P, C, M)))
    assert history[-1] > 1e6 * _roughness(V, C, M)
    assert history[-1] / history[-2] == pytest.approx(2.0, rel=1e-3)
    # detected as it happens: the extent doubles long before the coordinates overflow
    with pytest.raises(SmoothingError, match="diverged: the mesh's extent grew") as info:
        explicit(V, F, 1.5 * stable_step(V, F, exact=True), 60, update=False)
    assert info.value.iteration < 20 and np.isfinite(info.value.last).all()
    # and at 0.9 of the limit nothing is flagged in 200 steps, nor for Taubin's own pair
    explicit(V, F, 0.9 * stable_step(V, F), 200, update=False)
    lam = 0.9 * 0.70 * stable_step(V, F)
    taubin(V, F, lam, -1.06 * lam, 200, update=False)


def test_divergence_allows_taubins_pass_band_gain():
    # μ = −3λ: the pass band gains up to 1 + (1 − 3)²/12 = 4/3 a pair; a coarse sphere's low
    # modes inflate by nearly that, which is the flow, not a blow-up.
    V, F = shapes.sphere(subdivisions=1)
    lam = 0.05 * stable_step(V, F)
    P = taubin(V, F, lam, -3 * lam, 40, update=False)
    assert np.isfinite(P).all()


def _top_eigenvalue(V, F, laplacian, mass="voronoi"):
    """``μ_max`` of ``Sφ = μMφ`` by a dense solve (the reference the bound must not undercut)."""
    if laplacian == "cotan":
        C, M = operators.laplace_beltrami(V, F, mass=mass)
        S, m = -C.toarray(), M.diagonal()
    else:
        A = topology.adjacency_matrix(F, len(V)).toarray().astype(float)
        m = A.sum(axis=1)
        S = np.diag(m) - A
    keep = m > 0
    S, m = S[np.ix_(keep, keep)], m[keep]
    r = 1.0 / np.sqrt(m)
    return scipy.linalg.eigvalsh(S * r[:, None] * r[None, :]).max()


@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
def test_stable_step_exact_is_two_over_the_largest_eigenvalue(laplacian):
    V, F = _noisy_sphere(level=2)
    mu = _top_eigenvalue(V, F, laplacian)
    assert stable_step(V, F, laplacian=laplacian, exact=True) == pytest.approx(2.0 / mu,
                                                                                rel=1e-9)


@pytest.mark.parametrize("mass", ["voronoi", "barycentric"])
@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
def test_stable_step_bound_is_safe_and_close(laplacian, mass):
    V, F = _noisy_sphere(level=2)
    exact = 2.0 / _top_eigenvalue(V, F, laplacian, mass)
    bound = stable_step(V, F, laplacian=laplacian, mass=mass)
    assert bound <= exact
    assert bound >= exact / 1.1


def test_stable_step_bound_is_exact_for_the_uniform_operator_on_a_regular_mesh():
    # A periodic valence-6 grid: μ_max of the normalised graph Laplacian is 3/2, and the bound
    # (each edge shared by its two faces, each degree by its six) attains it.
    V, F = shapes.torus(R=1.0, r=0.4, nu=24, nv=12)
    assert 2.0 / _top_eigenvalue(V, F, "uniform") == pytest.approx(4.0 / 3.0, rel=1e-12)
    assert stable_step(V, F, laplacian="uniform") == pytest.approx(4.0 / 3.0, rel=1e-11)
    assert stable_step(V, F, laplacian="uniform") <= 2.0 / _top_eigenvalue(V, F, "uniform")


def _adversarial_meshes():
    """Meshes built to break an element bound: slivers, needles, obtuse fans, a spike, flipped
    and random triangles, a non-manifold edge, unused vertices, zero-area faces."""
    rng = np.random.default_rng(7)
    out = {}
    V, F = shapes.plane_grid(nx=12, ny=12, size=1.0, jitter=0.35, seed=3)
    out["jittered grid"] = (V, F)
    W = V.copy()
    W[:, 0] *= 1e-3  # every triangle a needle
    out["needles"] = (W, F)
    W = V.copy()
    W[:, 2] = rng.normal(scale=0.3, size=len(W))  # rough, with folds
    out["crumpled"] = (W, F)
    # An obtuse fan: a vertex at the centre of a flat regular 40-gon raised a hair.
    t = np.linspace(0, 2 * np.pi, 41)[:-1]
    Vf = np.column_stack([np.cos(t), np.sin(t), np.zeros_like(t)])
    Vf = np.vstack([Vf, [0.0, 0.0, 1e-3]])
    Ff = np.column_stack([np.full(40, 40), np.arange(40), (np.arange(40) + 1) % 40])
    out["flat fan"] = (Vf, Ff)
    # Slivers: a strip whose middle row is pulled almost onto the bottom row.
    V, F = shapes.plane_grid(nx=20, ny=3, size=1.0)
    V = V.copy()
    mid = np.isclose(V[:, 1], V[:, 1].min() + (V[:, 1].max() - V[:, 1].min()) / 2)
    V[mid, 1] = V[:, 1].min() + 1e-4
    out["slivers"] = (V, F)
    # Random triangles among random points (overlapping, any shape), some vertices unused.
    P = rng.normal(size=(60, 3))
    out["random soup"] = (P, rng.integers(0, 50, size=(80, 3)))
    V, F = _noisy_sphere(level=2, sigma=0.6, seed=4)
    out["very noisy sphere"] = (V, F)
    # Three faces on one edge (non-manifold), and a zero-area face (dropped by the operator).
    Vn = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0.2], [0.5, 0.1, 1],
                   [2, 0, 0]], dtype=float)
    Fn = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4], [1, 5, 0]])
    out["non-manifold + zero area"] = (Vn, Fn)
    return out


@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
@pytest.mark.parametrize("name", list(_adversarial_meshes()))
def test_stable_step_bound_never_exceeds_the_true_limit_on_adversarial_meshes(name, laplacian):
    V, F = _adversarial_meshes()[name]
    F = F[np.all(np.diff(np.sort(F, axis=1), axis=1) > 0, axis=1)]  # no repeated corner
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegenerateFaceWarning)
        for mass in ("voronoi", "barycentric"):
            exact = 2.0 / _top_eigenvalue(V, F, laplacian, mass)
            bound = stable_step(V, F, laplacian=laplacian, mass=mass)
            assert 0 < bound <= exact, (name, mass, bound, exact)


def test_stable_step_bound_on_every_course_mesh(course_mesh_file):
    # Never above the true limit, and within 1.1x of it (measured: at most 1.066x).
    V, F = load_mesh(course_mesh_file)
    for laplacian, mass in [("cotan", "voronoi"), ("cotan", "barycentric"), ("uniform", "voronoi")]:
        exact = stable_step(V, F, laplacian=laplacian, mass=mass, exact=True)
        bound = stable_step(V, F, laplacian=laplacian, mass=mass)
        assert exact / 1.1 <= bound <= exact * (1 + 1e-8), (laplacian, mass, exact / bound)


def test_stable_step_scales_like_length_squared():
    V, F = _noisy_sphere(level=2)
    assert stable_step(3.0 * V, F) == pytest.approx(9.0 * stable_step(V, F), rel=1e-9)
    assert stable_step(3.0 * V, F, laplacian="uniform") == pytest.approx(
        stable_step(V, F, laplacian="uniform"), rel=1e-12)


@pytest.mark.parametrize("update", [True, False])
@pytest.mark.parametrize("solver", ["cg", "direct"])
def test_implicit_keeps_the_volume(update, solver):
    V, F = _noisy_sphere()
    vol = enclosed_volume(V, F)
    P = implicit(V, F, 1e-2, 5, update=update, solver=solver)
    assert abs(enclosed_volume(P, F) / vol - 1) < 1e-9
    Q = implicit(V, F, 1e-2, 5, update=update, solver=solver, preserve_volume=False)
    assert enclosed_volume(Q, F) / vol < 0.99  # without the rescale it shrinks
    assert mean_dihedral_angle(P, F) < 0.5 * mean_dihedral_angle(V, F)


def test_implicit_keeps_the_area_of_an_open_mesh():
    V, F = _noisy_plane()
    area = geometry.face_areas(V, F).sum()
    P = implicit(V, F, 1e-3, 3)
    assert geometry.face_areas(P, F).sum() == pytest.approx(area, rel=1e-12)


def test_implicit_solvers_agree_and_match_a_dense_solve():
    V, F = _noisy_sphere(level=2)
    lam = 5e-3
    C, M = operators.laplace_beltrami(V, F)
    dense = np.linalg.solve((M - lam * C).toarray(), M @ V)
    for solver in ("cg", "direct", "auto"):
        P = implicit(V, F, lam, 1, solver=solver, preserve_volume=False)
        np.testing.assert_allclose(P, dense, rtol=0, atol=1e-10 * np.abs(dense).max())


def test_implicit_step_is_unconditionally_stable():
    V, F = _noisy_sphere()
    h2 = geometry.vertex_mean_squared_edge_length(V, F).mean()
    P = implicit(V, F, 1e4 * h2, 2, preserve_volume=False)  # the original's λ = 1 regime
    assert np.isfinite(P).all()
    assert np.linalg.norm(P - P.mean(axis=0), axis=1).max() < 1.0  # shrinks, never grows


def test_a_collapsing_implicit_flow_raises_with_its_iteration():
    V, F = _noisy_sphere(level=2)
    h2 = geometry.vertex_mean_squared_edge_length(V, F).mean()
    with pytest.raises(SmoothingError, match=r"^lam: implicit step .* failed at iteration"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DegenerateFaceWarning)
            implicit(V, F, 100 * h2, 30, preserve_volume=False)
    # with the input's operator the same steps stay well posed (a linear, stable flow)
    P = implicit(V, F, 100 * h2, 30, update=False)
    assert abs(enclosed_volume(P, F) / enclosed_volume(V, F) - 1) < 1e-9


def test_taubin_shrinks_far_less_than_laplacian_smoothing():
    V, F = _noisy_sphere()
    vol = enclosed_volume(V, F)
    lam = 0.5 * stable_step(V, F)
    lap = explicit(V, F, lam, 30)
    tau = taubin(V, F, lam, -1.05 * lam, 30)
    loss_lap, loss_tau = 1 - enclosed_volume(lap, F) / vol, abs(1 - enclosed_volume(tau, F) / vol)
    assert loss_lap > 0.01
    assert loss_tau < 0.2 * loss_lap
    assert mean_dihedral_angle(tau, F) < 0.7 * mean_dihedral_angle(V, F)


def test_uniform_drifts_tangentially_cotan_does_not():
    V, F = shapes.plane_grid(nx=12, ny=12, jitter=0.3, seed=2)
    V = V.copy()
    V[:, 2] = 0.05 * np.sin(3 * V[:, 0]) * np.cos(2 * V[:, 1])
    interior = ~topology.boundary_vertices(F, len(V))
    Vc = explicit(V, F, 0.3 * stable_step(V, F), 1, fixed=~interior)
    Vu = explicit(V, F, 0.3, 1, laplacian="uniform", fixed=~interior)
    assert tangential_share(V, Vu, F) > 0.9
    assert tangential_share(V, Vc, F) < tangential_share(V, Vu, F) / 2


def test_results_are_deterministic_and_inputs_untouched():
    V, F = _noisy_sphere(level=2)
    V0, F0 = V.copy(), F.copy()
    lam = 0.5 * stable_step(V, F)
    for run in (lambda: explicit(V, F, lam, 10), lambda: taubin(V, F, lam, -1.1 * lam, 5),
                lambda: implicit(V, F, 1e-2, 3), lambda: stable_step(V, F)):
        assert np.array_equal(run(), run())
    assert np.array_equal(V, V0) and np.array_equal(F, F0)


def test_zero_iterations_return_a_copy():
    V, F = _noisy_sphere(level=1)
    P = explicit(V, F, 1e-3, 0)
    assert np.array_equal(P, V) and P is not V


def test_a_nan_mid_run_raises_with_its_iteration_and_lambda():
    V, F = _noisy_sphere(level=2)
    lam = 50.0 * stable_step(V, F)
    with pytest.raises(SmoothingError, match=r"^lam: explicit step λ = .* gave NaN/inf "
                       r"coordinates at iteration \d+ of 500") as info:
        explicit(V, F, lam, 500, update=False, detect_divergence=False)
    err = info.value
    assert 1 < err.iteration < 500 and err.lam == lam
    assert np.isfinite(err.last).all()
    assert isinstance(err, ValueError)
    with pytest.raises(SmoothingError, match="diverged.* at iteration 1 of 500") as info:
        explicit(V, F, lam, 500, update=False)
    assert np.array_equal(info.value.last, V)


def test_collapsed_faces_do_not_poison_later_iterations():
    V, F = shapes.plane_grid(nx=6, ny=6, jitter=0.1, seed=3)
    V = V.copy()
    V[:, 2] = 0.1 * np.sin(4 * V[:, 0])
    # collapse one face to a point: its three corners coincide
    f = F[10]
    V[f] = V[f].mean(axis=0)
    with pytest.warns(DegenerateFaceWarning, match="explicit: zero-area faces dropped"):
        P = explicit(V, F, 0.05 * stable_step(V, F[np.arange(len(F)) != 10]), 20)
    assert np.isfinite(P).all()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegenerateFaceWarning)
        Q = implicit(V, F, 1e-3, 3)
    assert np.isfinite(Q).all()


def test_bad_arguments_are_one_line_value_errors():
    V, F = shapes.sphere(subdivisions=1)
    with pytest.raises(ValueError, match="^lam: -1.0 is not a finite number > 0$"):
        explicit(V, F, -1.0, 3)
    with pytest.raises(ValueError, match="^iterations: "):
        explicit(V, F, 1e-3, 2.5)
    with pytest.raises(ValueError, match="^laplacian: 'foo'"):
        explicit(V, F, 1e-3, 1, laplacian="foo")
    with pytest.raises(ValueError, match="^mu: must be below"):
        taubin(V, F, 0.5, -0.4, 3)
    with pytest.raises(ValueError, match="^solver: 'lu'"):
        implicit(V, F, 1e-3, 1, solver="lu")
    with pytest.raises(ValueError, match="^fixed: "):
        implicit(V, F, 1e-3, 1, fixed=np.ones(len(V), dtype=bool))
    with pytest.raises(ValueError, match="^fixed: boolean mask"):
        explicit(V, F, 1e-3, 1, fixed=np.ones(3, dtype=bool))
    with pytest.raises(MeshError):
        explicit(V[:, :2], F, 1e-3, 1)


def test_uniform_step_is_the_umbrella_operator():
    V, F = _noisy_sphere(level=2)
    L = operators.uniform_laplacian(F, len(V))
    np.testing.assert_allclose(explicit(V, F, 0.3, 1, laplacian="uniform"), V + 0.3 * (L @ V),
                               rtol=0, atol=1e-15)


@pytest.mark.parametrize("laplacian", ["cotan", "uniform"])
def test_held_operator_step_matrix_equals_the_plain_loop(laplacian):
    # update=False steps with one product S = I + λL; the plain loop P + λ L P, with fixed
    # vertices and an isolated vertex (no area, no neighbours), must give the same positions
    V, F = _noisy_plane(seed=3)
    V = np.vstack([V, [[5.0, 5.0, 5.0]]])
    n = len(V)
    fixed = topology.boundary_vertices(F, n)
    if laplacian == "uniform":
        L = operators.uniform_laplacian(F, n)
        lam, mu = 0.5, -0.53
    else:
        C, M = operators.laplace_beltrami(V, F)
        L = operators.inverse_mass(M) @ C
        lam = 0.5 * stable_step(V, F)
        mu = -1.05 * lam
    L = L.tolil()
    L[np.flatnonzero(fixed)] = 0.0
    L = L.tocsr()
    P, Q = V.copy(), V.copy()
    for _ in range(7):
        P = P + lam * (L @ P)
        Q = Q + lam * (L @ Q)
        Q = Q + mu * (L @ Q)
    kw = {"laplacian": laplacian, "update": False, "fixed": fixed}
    got_p, got_q = explicit(V, F, lam, 7, **kw), taubin(V, F, lam, mu, 7, **kw)
    np.testing.assert_allclose(got_p, P, rtol=0, atol=1e-14)
    np.testing.assert_allclose(got_q, Q, rtol=0, atol=1e-14)
    for X in (got_p, got_q):
        assert np.array_equal(X[fixed], V[fixed])  # exactly, not to rounding
        assert np.array_equal(X[-1], V[-1])


@pytest.mark.parametrize("update", [True, False])
def test_fixed_vertices_and_volume_preservation_work_together_on_a_closed_mesh(update):
    V, F = _noisy_sphere(level=3, sigma=0.3)
    fixed = np.zeros(len(V), dtype=bool)
    fixed[::7] = True  # handles spread over the sphere
    v0 = enclosed_volume(V, F)
    kept = implicit(V, F, 1e-2, 4, fixed=fixed, update=update)
    free = implicit(V, F, 1e-2, 4, fixed=fixed, update=update, preserve_volume=False)
    assert np.array_equal(kept[fixed], V[fixed])  # the handles stay exactly where they were
    assert abs(enclosed_volume(kept, F) / v0 - 1) < 1e-12
    assert enclosed_volume(free, F) / v0 < 0.99  # without it the flow shrinks: it did something
    # the correction is an offset of the free vertices along their normals, not a scaling
    d = kept[~fixed] - free[~fixed]
    assert np.linalg.norm(d, axis=1).max() < 0.1 * np.linalg.norm(free[~fixed], axis=1).min()


def test_fixed_vertices_on_an_open_mesh_hold_the_scale():
    # No enclosed volume, and rescaling the area would move the fixed boundary: nothing is
    # rescaled, as the docstring says.
    V, F = _noisy_plane()
    bnd = topology.boundary_vertices(F, len(V))
    a = implicit(V, F, 1e-3, 3, fixed=bnd)
    b = implicit(V, F, 1e-3, 3, fixed=bnd, preserve_volume=False)
    assert np.array_equal(a, b)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(4, 30), m=st.integers(1, 40),
       flat=st.booleans())
def test_stable_step_bound_never_exceeds_the_true_limit_on_random_meshes(seed, n, m, flat):
    # Any triangles among any points (overlapping, folded, nearly degenerate): the bound holds
    # whatever the mesh, as Fried's argument needs nothing but the element sums.
    rng = np.random.default_rng(seed)
    V = rng.normal(size=(n, 3)) * rng.uniform(1e-3, 1e3)
    if flat:
        V[:, 2] *= 1e-6
    F = rng.integers(0, n, size=(m, 3))
    F = F[np.all(np.diff(np.sort(F, axis=1), axis=1) > 0, axis=1)]
    assume(len(F) > 0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegenerateFaceWarning)
        for laplacian in ("cotan", "uniform"):
            for mass in ("voronoi", "barycentric"):
                try:
                    exact = 2.0 / _top_eigenvalue(V, F, laplacian, mass)
                    bound = stable_step(V, F, laplacian=laplacian, mass=mass)
                except ValueError:  # every face degenerate: refused, nothing to bound
                    continue
                assert 0 < bound <= exact * (1 + 1e-9), (laplacian, mass, bound, exact)


def test_the_flows_extent_is_the_bounding_box_diagonal():
    # computed column by column for speed: the same number as the diagonal of min/max over
    # axis 0, NaN as soon as a coordinate is
    from meshlap._flow_checks import extent

    rng = np.random.default_rng(1)
    for _ in range(200):
        P = rng.normal(size=(rng.integers(1, 30), 3)) * rng.uniform(1e-3, 1e3, size=3)
        assert extent(P) == float(np.sqrt(np.sum((P.max(axis=0) - P.min(axis=0)) ** 2)))
    P[0, 1] = np.nan
    assert np.isnan(extent(P))
    P[0, 1] = np.inf
    assert extent(P) == np.inf
