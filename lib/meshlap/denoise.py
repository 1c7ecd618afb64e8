"""Denoising by any of the project's methods, the parameters not given taking blind values.

:func:`denoise` dispatches to the smoothers of :mod:`meshlap.smoothing` (implicit, explicit,
Taubin), the spectral filters of :mod:`meshlap.spectral` (projection, heat kernel) and the
two-step normal-filtering denoisers of :mod:`meshlap.vertex_update` (Sun et al. 2007, Zheng et
al. 2011, Zhang et al. 2015), filling what the caller leaves out from
:func:`meshlap.blind.blind_parameters`.

This module also gathers the denoising API in one namespace: the face adjacency and normal
filters (:mod:`meshlap.normal_filters`), the vertex update and the two-step denoisers
(:mod:`meshlap.vertex_update`), the blind rule (:mod:`meshlap.blind`) and the oracle search
(:mod:`meshlap.oracle`), e.g. ``denoise.sun2007`` or ``denoise.blind_parameters``.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.sparse as sp

from meshlap.blind import (
    BLIND_RULES,
    FIXED,
    METHODS,
    SURE_KAPPA,
    SURE_METHODS,
    blind_keys,
    blind_parameters,
    implicit_step,
    noise_scale,
    sure_curve,
    sure_pick,
)
from meshlap.diffusion import heat_kernel
from meshlap.normal_filters import (
    RINGS,
    FaceNeighbours,
    face_neighbours,
    filter_normals_bilateral,
    filter_normals_guided,
    filter_normals_sun,
)
from meshlap.operators import OPERATORS, laplace_beltrami, mass_matrix
from meshlap.oracle import OracleResult, oracle_search
from meshlap.smoothing import explicit, stable_step, taubin
from meshlap.spectral import eigenbasis, project
from meshlap.validation import check_choice, check_extent, check_integer, check_number, validate
from meshlap.vertex_update import bilateral_normal, fit_vertices, guided_normal, sun2007

__all__ = [
    "RINGS",
    "FaceNeighbours",
    "face_neighbours",
    "filter_normals_sun",
    "filter_normals_bilateral",
    "filter_normals_guided",
    "fit_vertices",
    "sun2007",
    "bilateral_normal",
    "guided_normal",
    "OracleResult",
    "oracle_search",
    "METHODS",
    "PARAMETERS",
    "TAUBIN_LAMBDA",
    "BLIND_RULES",
    "SURE_METHODS",
    "SURE_KAPPA",
    "noise_scale",
    "sure_curve",
    "sure_pick",
    "implicit_step",
    "blind_keys",
    "blind_parameters",
    "blind_missing",
    "taubin_mu",
    "explicit_steps",
    "denoise",
]


#: Taubin's λ in :func:`denoise` (on his normalised Laplacian, eigenvalues in [0, 2]): with
#: ``μ = 1/(k_pb − 1/λ)`` the pair's gain ``(1 − λk)(1 − μk)`` is 1 at ``k = 0`` and at the pass
#: band ``k_pb``, below 1 between ``k_pb`` and 2, and ``1 − 2λ = 0`` at ``k = 2`` for λ = ½.
TAUBIN_LAMBDA = 0.5

#: The parameters :func:`denoise` takes for each method (the first ones those the blind rule
#: sets; see :func:`meshlap.blind.blind_parameters`).
PARAMETERS = {
    "implicit": ("lam", "iterations"),
    "explicit": ("t", "step"),
    "taubin": ("k_pb", "iterations", "lam"),
    "heat": ("t",),
    "spectral": ("k",),
    "sun2007": ("threshold", "normal_iterations", "vertex_iterations", "tangential", "ring"),
    "bilateral": ("sigma_s", "normal_iterations", "vertex_iterations", "tangential", "sigma_c",
                  "ring"),
    "guided": ("sigma_s", "normal_iterations", "vertex_iterations", "tangential", "sigma_c"),
}


def taubin_mu(lam, k_pb):
    """Taubin's ``μ`` for the step ``λ`` and the pass band ``k_pb``: ``1/λ + 1/μ = k_pb``.

    Examples
    --------
    >>> round(taubin_mu(0.5, 0.1), 4)  # Taubin 1995's λ = 0.5 pairs with μ ≈ −0.53 at k_pb 0.1
    -0.5263
    """
    lam = check_number("lam", lam, low=0.0, high=1.0, low_open=True, why="Taubin's step")
    k_pb = check_number("k_pb", k_pb, low=0.0, high=1.0 / lam, low_open=True, high_open=True,
                        why="the pass band, below 1/λ")
    return 1.0 / (k_pb - 1.0 / lam)


def explicit_steps(t, step):
    """``(iterations, λ)``: the fewest explicit steps of at most ``step`` that reach the
    diffusion time ``t`` exactly (``iterations · λ = t``; ``(0, step)`` for ``t = 0``)."""
    t = check_number("t", t, low=0.0, why="the diffusion time, a length²")
    if t == 0:
        return 0, float(step)
    iterations = max(1, math.ceil(t / step - 1e-9))
    return iterations, t / iterations


def _basis(basis, n, k):
    """``basis = (lam, Phi, M)`` checked, every message naming ``basis``."""
    if not isinstance(basis, (tuple, list)) or len(basis) != 3:
        got = f"a {type(basis).__name__} of {len(basis)}" if isinstance(basis, (tuple, list)) \
            else type(basis).__name__
        raise ValueError(f"basis: {got}, expected (lam, Phi, M) as eigenbasis and mass_matrix "
                         "give them")
    lam, Phi, M = basis
    try:
        lam = np.asarray(lam, dtype=np.float64)
        Phi = np.asarray(Phi, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("basis: lam and Phi must be arrays of numbers") from None
    if Phi.ndim != 2 or lam.shape != (Phi.shape[1],):
        raise ValueError(f"basis: lam of shape {lam.shape} and Phi of shape {Phi.shape}, "
                         "expected (K,) and (n, K)")
    if Phi.shape[0] != n or Phi.shape[1] < k:
        raise ValueError(f"basis: {Phi.shape[1]} eigenvectors of {Phi.shape[0]} vertices, "
                         f"need {k} of {n}")
    if not (np.isfinite(lam[:k]).all() and np.isfinite(Phi[:, :k]).all()):
        raise ValueError("basis: NaN or inf in lam or Phi")
    if not sp.issparse(M) or M.shape != (n, n) or not np.isfinite(M.data).all():
        raise ValueError(f"basis: M must be the sparse ({n}, {n}) mass matrix, finite")
    return lam[:k], Phi[:, :k], M


def _spectral(V, F, k, basis, cache, operator="cotan"):
    k = check_integer("k", k, low=1, high=len(V), why="the vertex count")
    if basis is None:
        lam, Phi = eigenbasis(V, F, k, cache=cache, operator=operator)
        M = mass_matrix(V, F) if operator == "cotan" else laplace_beltrami(
            V, F, operator=operator)[1]
    else:
        lam, Phi, M = _basis(basis, len(V), k)
    return project(V, Phi, M)


def blind_missing(V, F, method, given, *, operator="cotan"):
    """The blind values of the keys of :func:`meshlap.blind.blind_parameters` that ``given``
    (a dict of parameters) leaves out: none when it has them all, the rule's constants
    (:data:`meshlap.blind.FIXED`) when only they are missing, else the rule's (computed only
    then: its SURE picks run the method many times)."""
    missing = blind_keys(method) - set(given)
    if not missing:
        return {}
    if missing <= set(FIXED.get(method, {})):
        return {k: v for k, v in FIXED[method].items() if k in missing}
    return {k: v for k, v in blind_parameters(V, F, method, operator=operator).items()
            if k in missing}


def denoise(V, F, method, *, basis=None, cache=None, operator="cotan", **params):
    """Denoise with ``method``, the parameters not given taking their blind values.

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices (not modified).
    F : (m, 3) int array
    method : str
        One of :data:`METHODS`, each on the noisy mesh's own operator:

        * "implicit": ``iterations`` steps of :func:`meshlap.smoothing.implicit` (cotangent
          operator of the input) of time ``lam`` (a length²) each, by
          :func:`meshlap.blind.implicit_step`: a closed mesh's volume kept (unless noise has
          folded it so far that it encloses none), an open mesh not rescaled.
        * "explicit": :func:`meshlap.smoothing.explicit` (the input's operator) run for the
          diffusion time ``t`` (a length²) in the fewest steps of at most ``step`` (default half
          the mesh's :func:`~meshlap.smoothing.stable_step`), so ``t`` means the same on every
          mesh (:func:`explicit_steps`).
        * "taubin": Taubin 1995 on his normalised (umbrella) Laplacian: ``iterations`` pairs of
          ``λ = lam`` (default :data:`TAUBIN_LAMBDA`) and ``μ = taubin_mu(λ, k_pb)``.
        * "heat": the heat kernel ``exp(t M⁻¹C)`` of the input applied to its vertices, exactly
          (:func:`meshlap.diffusion.heat_kernel`, no truncated basis), ``t`` a length².
        * "spectral": projection on the first ``k`` eigenvectors of the input.
        * "sun2007", "bilateral", "guided": :func:`sun2007`, :func:`bilateral_normal`,
          :func:`guided_normal` (normal filtering, then the vertex update).
    basis : (lam, Phi, M), optional
        For "spectral": eigenpairs (at least ``k``) and the mass matrix they are orthonormal
        for, of the mesh being denoised (e.g. computed once and reused). Default:
        ``spectral.eigenbasis(V, F, k)``.
    cache : path-like, optional
        Folder for that eigenbasis (:func:`meshlap.spectral.eigenbasis`).
    operator : {"cotan", "intrinsic"}
        The Laplacian of implicit, explicit, heat and spectral
        (:func:`meshlap.operators.laplace_beltrami`); Taubin's is the umbrella operator and
        the three normal filters use none.
    **params
        The method's parameters (:data:`PARAMETERS`); the ones :func:`blind_parameters` sets
        take their blind values when missing (the rule is applied as a whole, not to one
        missing key given the others), the others their functions' defaults.

    Returns
    -------
    V_denoised : (n, 3) float64 array

    Raises
    ------
    ValueError
        An unknown method or parameter (one line naming it), or a bad value.

    Examples
    --------
    >>> from meshlap import noise, shapes
    >>> V, F = shapes.sphere(subdivisions=3)
    >>> Vn = noise.add_gaussian_noise(V, F, 0.005, seed=0)
    >>> P = denoise(Vn, F, "implicit")
    >>> bool(np.sqrt(((P - V) ** 2).mean()) < np.sqrt(((Vn - V) ** 2).mean()))
    True
    """
    check_choice("method", method, METHODS)
    check_choice("operator", operator, OPERATORS)
    V, F = validate(V, F)
    check_extent(V, F)
    known = PARAMETERS[method]
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ValueError(f"{unknown[0]}: not a parameter of {method}; known: "
                         f"{', '.join(sorted(known))}")
    p = {**blind_missing(V, F, method, params, operator=operator), **params}
    if method == "implicit":
        return implicit_step(V, F, p["lam"], iterations=p.get("iterations", 1),
                             operator=operator)
    if method == "explicit":
        step = p["step"] if "step" in p else 0.5 * stable_step(V, F, operator=operator)
        step = check_number("step", step, low=0.0, low_open=True, why="a length²")
        iterations, lam = explicit_steps(p["t"], step)
        return explicit(V, F, lam, iterations, update=False, operator=operator)
    if method == "taubin":
        lam = p.get("lam", TAUBIN_LAMBDA)
        return taubin(V, F, lam, taubin_mu(lam, p["k_pb"]), p["iterations"],
                      laplacian="uniform", update=False)
    if method == "heat":
        t = check_number("t", p["t"], low=0.0, finite=False, why="the diffusion time, a length²")
        return heat_kernel(V, F, t, operator=operator)
    if method == "spectral":
        return _spectral(V, F, p["k"], basis, cache, operator)
    fn = {"sun2007": sun2007, "bilateral": bilateral_normal, "guided": guided_normal}[method]
    return fn(V, F, **p)
