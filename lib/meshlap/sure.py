"""Stein's unbiased risk estimate (SURE) of a denoiser, along the surface normals.

For noisy vertices ``y = x + e`` with Gaussian noise of covariance ``Σ`` and any weakly
differentiable denoiser ``f``, Stein's lemma gives ``E[eᵀ W f(y)] = tr(W J Σ)`` (``J`` the
Jacobian of ``f``, ``W`` a fixed weight), so

    ``E ‖f(y) − x‖²_W = E ‖y − f(y)‖²_W − tr(W Σ) + 2 tr(W J Σ)``

(Stein 1981, *Estimation of the mean of a multivariate normal distribution*, Ann. Stat. 9(6)):
the risk of ``f`` against the truth, estimated from the noisy data alone. A mesh denoiser is
for the distance to the surface, not for the vertices' sliding along it, so the weight here is
the projection on a unit normal ``n_i`` per vertex (``W = diag(n_i n_iᵀ)``) and the risk is
``Σ_i ((f(y)_i − x_i) · n_i)²``. Under both noise models of
:func:`meshlap.noise.add_gaussian_noise` (``Σ_i = σ² I`` isotropic, ``σ² m_i m_iᵀ`` along the
clean normals ``m_i ≈ n_i``) the per-vertex normal variance is ``σ²``, and with
``div = Σ_i n_iᵀ J_ii n_i`` (the divergence of the normal component along the normals):

    ``SURE = Σ_i ((y_i − f(y)_i) · n_i)² − n σ² + 2 σ² div``.

``div`` is estimated by Monte-Carlo SURE (Ramani, Blu & Unser 2008, *Monte-Carlo SURE: a
black-box optimization of regularization parameters for general denoising algorithms*, IEEE
Trans. Image Process. 17(9)): for Rademacher signs ``b_i = ±1`` and a small ``ε``,
``div ≈ Σ_i b_i n_i · (f(y + ε b n) − f(y))_i / ε`` (:func:`mc_divergence`), one probe being a
second run of the denoiser (or the central difference of two runs, at ``y ± ε b n``); for a
linear smoother ``f(y) = S y`` the same probes through its factorisation give Hutchinson's
trace estimate (:func:`hutchinson_trace`). The normals should
not follow the noise vertex by vertex: :func:`pilot_normals` smooths the noisy ones over two
rings first.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from meshlap._arrays import safe_divide
from meshlap.geometry import vertex_normals
from meshlap.topology import adjacency_matrix
from meshlap.validation import check_integer, check_number, check_seed, validate

__all__ = ["pilot_normals", "rademacher", "normal_residual", "mc_divergence",
           "hutchinson_trace", "risk"]


def pilot_normals(V, F, *, rounds=2):
    """Unit vertex normals of the noisy mesh, averaged ``rounds`` times over each vertex and its
    neighbours (then normalised): normals for :func:`risk` that do not follow each vertex's
    own noise.

    Returns
    -------
    N : (n, 3) float64 array
        Zero rows where a vertex has no face.
    """
    V, F = validate(V, F)
    rounds = check_integer("rounds", rounds, low=0)
    n = len(V)
    A = (adjacency_matrix(F, n) + sp.eye(n, format="csr")).tocsr()
    N = vertex_normals(V, F)
    for _ in range(rounds):
        N = A @ N
        N = safe_divide(N, np.linalg.norm(N, axis=1, keepdims=True))
    return N


def rademacher(n, probes, *, seed=0):
    """``(n, probes)`` random signs ±1 (float64), seeded."""
    n = check_integer("n", n, low=1)
    probes = check_integer("probes", probes, low=1)
    rng = np.random.default_rng(check_seed(seed))
    return rng.choice(np.array([-1.0, 1.0]), size=(n, probes))


def normal_residual(Y, P, N):
    """``Σ_i ((y_i − p_i) · n_i)²``: the residual of :func:`risk`."""
    r = np.einsum("ij,ij->i", np.asarray(Y, dtype=np.float64) - P, N)
    return float(r @ r)


def mc_divergence(P, perturbed, N, B, eps):
    """Monte-Carlo estimate of ``div = Σ_i n_iᵀ J_ii n_i`` from the denoiser's runs on the
    perturbed copies ``y + ε b_k n`` (Ramani, Blu & Unser 2008).

    Parameters
    ----------
    P : (n, 3) float array, or a sequence of them
        ``f(y)``; or, one a probe, ``f(y − ε b_k n)`` for the central difference (then
        ``eps`` is the whole step between the two copies, ``2ε``), which cancels the
        difference's even-order terms: for a denoiser that is not smooth at the scale of ``ε``
        (thresholds, switches) its error is of order ``ε²`` instead of ``ε``.
    perturbed : sequence of (n, 3) float arrays
        ``f(y + ε B[:, k, None] N)`` for each probe ``k``.
    N : (n, 3) float array
        The unit normals the probes moved along.
    B : (n, K) float array
        The probes' signs (:func:`rademacher`).
    eps : float
        The step between the runs compared, a length > 0.

    Returns
    -------
    float
        The mean over the ``K`` probes.
    """
    eps = check_number("eps", eps, low=0.0, low_open=True, why="the probe's step, a length")
    B = np.asarray(B, dtype=np.float64)
    if len(perturbed) != B.shape[1]:
        raise ValueError(f"perturbed: {len(perturbed)} runs for {B.shape[1]} probes")
    base = [P] * len(perturbed) if isinstance(P, np.ndarray) else list(P)
    if len(base) != len(perturbed):
        raise ValueError(f"P: {len(base)} runs for {len(perturbed)} probes")
    D = np.stack([np.einsum("ij,ij->i", Q - R, N) for Q, R in zip(perturbed, base,
                                                                   strict=True)], axis=1)
    return float(np.mean(np.sum(B * D, axis=0)) / eps)


def hutchinson_trace(apply, n, *, probes=8, seed=0):
    """Hutchinson's estimate ``mean_k b_kᵀ A b_k`` of ``tr A`` for a linear map ``apply`` (``X
    (n, K) -> A X``), Rademacher probes: unbiased, of variance ``2 Σ_{i≠j} A_ij²`` per probe
    for a symmetric ``A`` (Hutchinson 1990, *A stochastic estimator of the trace of the
    influence matrix for Laplacian smoothing splines*, Commun. Stat. Simul. Comput. 19(2))."""
    B = rademacher(n, probes, seed=seed)
    AB = np.asarray(apply(B), dtype=np.float64)
    if AB.shape != B.shape:
        raise ValueError(f"apply: returned shape {AB.shape}, expected {B.shape}")
    return float(np.mean(np.einsum("ik,ik->k", B, AB)))


def risk(residual, div, sigma, n):
    """SURE of the normal components, ``residual − n σ² + 2 σ² div`` (see the module's
    docstring): an unbiased estimate of ``Σ_i ((f(y)_i − x_i) · n_i)²``; arrays broadcast."""
    s2 = np.asarray(sigma, dtype=np.float64) ** 2
    return np.asarray(residual, dtype=np.float64) - n * s2 + 2.0 * s2 * np.asarray(div)
