"""Tests for meshlap.sure: Stein's unbiased risk estimate is unbiased (its mean over seeds equals
the true risk of a linear smoother under both noise models), Hutchinson's trace estimate
against the exact trace, the Monte-Carlo divergence of a linear map equals its probes' quadratic
form, pilot normals, one-line errors."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap import operators, shapes, sure, topology


@pytest.fixture(scope="module")
def sphere():
    V, F = shapes.sphere(subdivisions=2)  # 162 vertices on the unit sphere: normals = V
    return V, F


def _smoother(F, n, t):
    """A linear smoother ``S = (I + t L)⁻¹`` (``L`` the graph Laplacian), dense."""
    A = topology.adjacency_matrix(F, n).toarray()
    return np.linalg.inv(np.eye(n) + t * (np.diag(A.sum(1)) - A))


@pytest.mark.parametrize("direction", ["normal", "isotropic"])
def test_sure_is_unbiased_for_a_linear_smoother(sphere, direction):
    V, F = sphere
    n, sigma = len(V), 0.05
    N = V / np.linalg.norm(V, axis=1, keepdims=True)
    S = _smoother(F, n, 0.8)
    gap, risks = [], []
    for seed in range(300):
        rng = np.random.default_rng(seed)
        e = (sigma * rng.standard_normal((n, 1)) * N if direction == "normal"
             else sigma * rng.standard_normal((n, 3)))
        Y = V + e
        P = S @ Y
        B = sure.rademacher(n, 1, seed=1000 + seed)
        eps = 1e-3 * sigma
        div = sure.mc_divergence(P, [S @ (Y + eps * B * N)], N, B, eps)
        est = sure.risk(sure.normal_residual(Y, P, N), div, sigma, n)
        true = float(np.sum(np.einsum("ij,ij->i", P - V, N) ** 2))
        gap.append(est - true)
        risks.append(true)
    gap = np.array(gap)
    # the mean gap is zero within four standard errors (the estimate is unbiased), and the
    # estimate is informative: its spread is a fraction of the risk itself
    assert abs(gap.mean()) < 4 * gap.std(ddof=1) / np.sqrt(gap.size)
    assert gap.std() < 0.5 * np.mean(risks)


def test_sure_is_biased_when_the_noise_level_is_wrong(sphere):
    """The test above can fail: at twice the true σ the same estimate is off by many standard
    errors (its mean gap is ``σ² (4 − 1)(2 tr S − n)``)."""
    V, F = sphere
    n, sigma = len(V), 0.05
    N = V / np.linalg.norm(V, axis=1, keepdims=True)
    S = _smoother(F, n, 0.8)
    gap = []
    for seed in range(100):
        Y = V + sigma * np.random.default_rng(seed).standard_normal((n, 1)) * N
        P = S @ Y
        est = sure.risk(sure.normal_residual(Y, P, N), np.trace(S), 2 * sigma, n)
        gap.append(est - float(np.sum(np.einsum("ij,ij->i", P - V, N) ** 2)))
    gap = np.array(gap)
    assert gap.mean() == pytest.approx(3 * sigma**2 * (2 * np.trace(S) - n), rel=0.2)
    assert abs(gap.mean()) > 10 * gap.std(ddof=1) / np.sqrt(gap.size)


def test_hutchinson_trace_against_the_exact_trace(sphere):
    V, F = sphere
    C, M = operators.laplace_beltrami(V, F)
    lam = 0.05
    r = np.sqrt(M.diagonal())
    # the symmetric form M^½ (M − λC)⁻¹ M^½ has the trace of (M − λC)⁻¹ M
    A = (M - lam * C).toarray()
    Bsym = r[:, None] * np.linalg.solve(A, np.diag(r))
    exact = float(np.trace(np.linalg.solve(A, M.toarray())))
    assert np.trace(Bsym) == pytest.approx(exact, rel=1e-12)
    probes = 400
    est = sure.hutchinson_trace(lambda X: Bsym @ X, len(V), probes=probes, seed=3)
    off = Bsym - np.diag(np.diag(Bsym))
    sd = np.sqrt(2 * np.sum(off**2) / probes)  # Rademacher: the variance per probe
    assert abs(est - exact) < 4 * sd
    assert sd < 0.05 * exact  # and the bound is tight enough to mean something
    # a diagonal map: every probe gives the trace exactly
    d = np.arange(1.0, len(V) + 1)
    assert sure.hutchinson_trace(lambda X: d[:, None] * X, len(V), probes=1) == \
        pytest.approx(d.sum(), rel=1e-14)


def test_mc_divergence_of_a_linear_map_is_its_probes_quadratic_form(sphere):
    V, F = sphere
    n = len(V)
    N = sure.pilot_normals(V, F)
    S = _smoother(F, n, 0.3)
    B = sure.rademacher(n, 3, seed=2)
    eps = 1e-2
    P = S @ V
    div = sure.mc_divergence(P, [S @ (V + eps * B[:, [k]] * N) for k in range(3)], N, B, eps)
    T = S * (N @ N.T)  # the normal-to-normal block: T_ij = S_ij n_i · n_j
    assert div == pytest.approx(float(np.mean(np.einsum("ik,ij,jk->k", B, T, B))), rel=1e-9)
    # the central difference of a linear map is the same number
    minus = [S @ (V - eps * B[:, [k]] * N) for k in range(3)]
    plus = [S @ (V + eps * B[:, [k]] * N) for k in range(3)]
    assert sure.mc_divergence(minus, plus, N, B, 2 * eps) == pytest.approx(div, rel=1e-9)
    # and of a quadratic map it is exact, where the one-sided difference is off by O(ε)
    def quad(Y):
        return Y + 0.5 * (Y * Y)

    exact = float(np.mean(np.einsum("ik,ij,ij,ik->k", B, N * (1.0 + V), N, B)))
    one_sided = sure.mc_divergence(quad(V), [quad(V + eps * B[:, [k]] * N) for k in range(3)],
                                   N, B, eps)
    central = sure.mc_divergence([quad(V - eps * B[:, [k]] * N) for k in range(3)],
                                 [quad(V + eps * B[:, [k]] * N) for k in range(3)], N, B, 2 * eps)
    assert abs(central - exact) < 1e-9
    assert abs(one_sided - exact) > 1e-3  # ε/2 Σ b_i Σ_c n_ic³: of order ε
    # over many probes its mean is tr T = tr S (n_i · n_i = 1)
    B = sure.rademacher(n, 2000, seed=4)
    many = np.mean(np.einsum("ik,ij,jk->k", B, T, B))
    assert many == pytest.approx(np.trace(S), rel=0.02)


def test_pilot_normals_are_unit_and_follow_the_surface(sphere):
    V, F = sphere
    N = sure.pilot_normals(V, F)
    assert np.allclose(np.linalg.norm(N, axis=1), 1.0)
    assert np.min(np.einsum("ij,ij->i", N, V)) > 0.999  # outward, radial on the clean sphere
    Vn = V + 0.02 * np.random.default_rng(0).standard_normal(V.shape)
    noisy = sure.pilot_normals(Vn, F, rounds=0)
    smooth = sure.pilot_normals(Vn, F)
    # averaging over the rings brings the noisy normals back towards the clean ones
    assert np.mean(np.einsum("ij,ij->i", smooth, V)) > np.mean(np.einsum("ij,ij->i", noisy, V))
    # a vertex no face uses gets a zero normal
    Vx = np.vstack([V, [[5.0, 5.0, 5.0]]])
    assert not sure.pilot_normals(Vx, F)[-1].any()


def test_risk_broadcasts_over_settings():
    r = sure.risk(np.array([10.0, 8.0]), np.array([5.0, 1.0]), 1.0, 10)
    assert r.tolist() == [10.0, 0.0]


def test_bad_input_gives_one_line(sphere):
    V, F = sphere
    N = sure.pilot_normals(V, F)
    B = sure.rademacher(len(V), 2)
    with pytest.raises(ValueError, match=r"^perturbed: 1 runs for 2 probes$"):
        sure.mc_divergence(V, [V], N, B, 0.1)
    with pytest.raises(ValueError, match=r"^P: 1 runs for 2 probes$"):
        sure.mc_divergence([V], [V, V], N, B, 0.1)
    with pytest.raises(ValueError, match=r"^eps: "):
        sure.mc_divergence(V, [V, V], N, B, 0.0)
    with pytest.raises(ValueError, match=r"^apply: returned shape"):
        sure.hutchinson_trace(lambda X: X[:, :1], len(V), probes=2)
    with pytest.raises(ValueError, match=r"^seed: "):
        sure.rademacher(5, 1, seed=None)
