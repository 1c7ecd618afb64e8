"""The blind rule: each denoising method's parameters from the noisy mesh alone (no truth).

:func:`noise_estimate` reads three numbers off the noisy mesh: the noise level ``σ̂`` (the
normal component of the umbrella residual, :func:`meshlap.noise.estimate_noise_sigma`), its
tangential counterpart ``σ̂_t`` (about σ for isotropic noise, small for noise along the normals)
and the clean mesh's edge length ``l̂``. Two kinds of rule, per method (:data:`SURE_METHODS`):

* Read off the mesh by Stein's unbiased risk estimate (:mod:`meshlap.sure`): the method is run
  at every setting of a grid (:func:`sure_curve`) and the setting of least estimated risk of
  the normal components, at the noise level ``κ σ̂``, is taken (:func:`blind_parameters`). The
  risk sees the shape — a setting that thins a leg or rounds a crease costs it — which a rule of
  ``σ̂`` alone cannot.
* A formula: every principal parameter is ``p = C · x^b · e^(cz)`` with ``x = σ̂ / l̂`` and
  ``z = σ̂_t / σ̂``, in the parameter's own unit (``l̂²`` for a diffusion time, the vertex count
  for ``k``, 1 for the rest), with ``(C, b, c)`` from :data:`BLIND_RULES`.

The constants (``κ`` of :data:`SURE_KAPPA`, the formulas') are fitted by
``bench/calibrate_blind.py`` on calibration shapes only (never on the meshes the report or the
benchmarks evaluate), and ``bench/blind_defaults.py`` measures the rule on held-out meshes
against each method's oracle. :func:`meshlap.denoise.denoise` applies the rule to the
parameters a caller leaves out.
"""

from __future__ import annotations

import math

import numpy as np

from meshlap import sure
from meshlap.errors import MeshError
from meshlap.geometry import vertex_normals
from meshlap.noise import estimate_noise_sigma
from meshlap.normal_filters import (
    face_neighbours,
    filter_normals_bilateral,
    filter_normals_guided,
    filter_normals_sun,
)
from meshlap.operators import OPERATORS, uniform_laplacian
from meshlap.smoothing import implicit
from meshlap.topology import boundary_edges, edges
from meshlap.validation import check_choice, check_extent, check_integer, validate
from meshlap.vertex_update import fit_vertices

__all__ = ["METHODS", "BLIND_RULES", "SURE_METHODS", "SURE_KAPPA", "SURE_GRIDS", "SURE_PROBES",
           "SURE_EPS", "SURE_CENTRAL", "CALIBRATION",
           "FIXED", "noise_estimate", "noise_scale", "features", "implicit_step", "sure_curve",
           "sure_pick", "blind_keys", "blind_parameters"]

#: The methods :func:`meshlap.denoise.denoise` applies.
METHODS = ("implicit", "explicit", "taubin", "heat", "spectral", "sun2007", "bilateral",
           "guided")

#: ``{method: {parameter: (C, b, c)}}`` for the methods outside :data:`SURE_METHODS`:
#: ``parameter = C · x^b · e^(c z)`` (in its unit, see :func:`blind_parameters`) with ``x = σ̂ /
#: l̂`` and ``z = σ̂_t / σ̂`` (:func:`features`). Fitted by ``bench/calibrate_blind.py`` on the
#: shapes and levels of :data:`CALIBRATION` only: on each noisy copy every method's oracle is
#: searched (``meshlap.tuning``), and the coefficients minimise, over the copies, the mean
#: squared logarithm of the larger of the two ratios blind/oracle (surface RMS, normal error;
#: read off each copy's search grid). On those copies the rule's median larger ratio is
#: 1.1-1.7 and its worst 1.9-3.0 (the spread of the oracles across shapes at equal x and z: a
#: smooth coarse ellipsoid and a flat-sided octahedron want different strengths);
#: ``bench/results/blind_calibration.json`` has the fits and ``bench/blind_defaults.py``
#: measures the rule on held-out meshes.
BLIND_RULES = {
    "explicit": {"t": (3.342, 1.39, 0.1)},
    "taubin": {"k_pb": (0.005287, -0.245, 0.0646), "iterations": (147.4, 1.29, 0.124)},
    "heat": {"t": (3.023, 1.14, 0.0198)},
    "spectral": {"k": (0.0449, -0.571, 0.297)},
}

#: What the rule was fitted on: shapes (never the report's or the held-out benchmark's), noise
#: levels σ/l̄ and directions. Its range of validity is these levels.
CALIBRATION = {
    "shapes": ["ellipsoid (642 vertices)", "bumpy cube (2562)", "octahedron (578)",
               "octahedron (2306)"],
    "levels": [0.2, 0.35, 0.5, 0.7],
    "directions": ["normal", "isotropic"],
}

#: Parameters the rule does not vary: the filters' vertex update (iterations, and the
#: tangential relaxation of :func:`meshlap.vertex_update.fit_vertices`).
FIXED = {
    "sun2007": {"vertex_iterations": 20, "tangential": 0.5},
    "bilateral": {"vertex_iterations": 20, "tangential": 0.5},
    "guided": {"vertex_iterations": 20, "tangential": 0.5},
}

#: Where each rule's value is clipped: ``(low, high)`` in the parameter's own unit.
LIMITS = {"t": (1e-3, 1e3), "k_pb": (1e-3, 1.5), "iterations": (1, 1000), "k": (1e-3, 1.0)}

#: The methods whose blind parameters are read off the mesh by SURE (:func:`sure_curve`); the
#: others take the formulas of :data:`BLIND_RULES`.
SURE_METHODS = ("implicit", "sun2007", "bilateral", "guided")

#: The filters' normal-iteration counts :func:`sure_curve` runs (one filter run each value of
#: the outer parameter, stopped at each count).
_COUNTS = (1, 2, 3, 5, 8, 13, 21, 34, 64)

#: The settings :func:`sure_curve` runs, per method and parameter: "implicit": the step ``λ``
#: over ``l̂²``, factors of 2 (the pick is refined between them, :func:`sure_pick`); the
#: filters: the range width σ_s (bilateral, guided) or one minus the threshold (Sun et al.'s,
#: "1-T"), then the normal iterations.
SURE_GRIDS = {
    "implicit": {"lam": tuple(2.0**k for k in range(-8, 7))},
    "sun2007": {"1-T": tuple(float(v) for v in np.geomspace(0.03, 1.2, 6)),
                "normal_iterations": _COUNTS},
    "bilateral": {"sigma_s": tuple(float(v) for v in np.geomspace(0.08, 1.2, 6)),
                  "normal_iterations": _COUNTS},
    "guided": {"sigma_s": tuple(float(v) for v in np.geomspace(0.08, 1.2, 6)),
               "normal_iterations": _COUNTS},
}

#: ``κ``: the noise level at which :func:`sure_pick` weighs the risk, over ``σ̂``. SURE's
#: minimiser is the setting closest to the truth in the vertices' normal components, which is
#: the surface distance's optimum; the mean normal error wants more smoothing, and a blind
#: default must serve both: a ``κ`` above 1 charges the noise left more and moves the pick
#: towards it. Fitted by ``bench/calibrate_blind.py`` on :data:`CALIBRATION` (the larger of
#: the two ratios to the oracles, as for the formulas).
SURE_KAPPA = {"implicit": 1.2, "sun2007": 1.25, "bilateral": 1.2, "guided": 1.45}

#: Monte-Carlo SURE's probes (runs of the method on perturbed copies: one for a filter, whose
#: runs are the dear part of the rule) and their step ``ε`` over ``σ̂``, per method. The
#: filters' vertex update is not smooth in the vertices (its tangential relaxation switches a
#: vertex's free directions where the spread of its faces' normals crosses a threshold), so
#: their step is a fair share of the noise: a step of ``0.01 σ̂`` divides those switches' jumps
#: by it and swamps the divergence.
SURE_PROBES = {"implicit": 2, "sun2007": 1, "bilateral": 1, "guided": 1}
SURE_EPS = {"implicit": 0.01, "sun2007": 0.3, "bilateral": 0.3, "guided": 0.3}

#: The methods whose divergence is the central difference of runs at ``y ± ε b n`` (two runs a
#: probe; :func:`meshlap.sure.mc_divergence`): at a step this large the one-sided difference
#: of a filter has an error of order ``ε``, the central one of order ``ε²``.
SURE_CENTRAL = ("sun2007", "bilateral", "guided")

#: ln 2: the median of a χ² variable with two degrees of freedom is 2 ln 2.
_LN2 = math.log(2.0)


def noise_estimate(V, F):
    """``(σ̂, σ̂_t, l̂)``: the blind noise level along the normal and in the tangent plane, and
    an estimate of the clean mesh's edge length.

    ``σ̂`` is :func:`meshlap.noise.estimate_noise_sigma` (the noise's standard deviation along
    the normal, under either noise model of :func:`meshlap.noise.add_gaussian_noise`). ``σ̂_t``
    is read the same way from the tangential part ``r_t`` of the umbrella residual: ``‖r_t‖² /
    (1 + 1/d)`` is ``σ_t²`` times a χ² with 2 degrees of freedom, whose median is ``2 ln 2``;
    it is about σ for isotropic noise and the clean triangulation's own irregularity for noise
    along the normals. The noisy mesh's mean squared edge length is the clean one's plus
    ``2σ²`` (noise along the normals) and ``4σ_t²`` (in the tangent plane), each end of an edge
    moving independently, so ``l̂² = max(mean ‖e‖² − 2σ̂² − 4σ̂_t², mean ‖e‖² / 20)`` over the
    edges counted once (the floor keeps a scale once the noise swamps the sampling; ``l̂`` errs
    low by the irregularity under noise along the normals): a root mean square edge length.
    """
    V, F = validate(V, F)
    check_extent(V, F)
    sigma = estimate_noise_sigma(V, F)
    E = edges(F)
    e2 = float(np.mean(np.sum((V[E[:, 0]] - V[E[:, 1]]) ** 2, axis=1))) if len(E) else 0.0
    degree = np.bincount(E.ravel(), minlength=len(V)).astype(np.float64)
    used = degree > 0
    r = -(uniform_laplacian(F, len(V)) @ V)[used]  # x_i − mean of its neighbours
    n = vertex_normals(V, F)[used]
    rt = r - np.einsum("ij,ij->i", r, n)[:, None] * n
    z = np.einsum("ij,ij->i", rt, rt) / (1.0 + 1.0 / degree[used])
    sigma_t2 = float(np.median(z)) / (2.0 * _LN2) if z.size else 0.0
    lhat = math.sqrt(max(e2 - 2.0 * sigma**2 - 4.0 * sigma_t2, e2 / 20.0))
    return sigma, math.sqrt(sigma_t2), lhat


def noise_scale(V, F):
    """``(σ̂, l̂)`` of :func:`noise_estimate`: the blind noise level and the clean edge length."""
    sigma, _, lhat = noise_estimate(V, F)
    return sigma, lhat


def features(V, F):
    """``(x, z)`` the rule reads: ``x = σ̂/l̂`` (at least 10⁻³) and ``z = σ̂_t/σ̂`` clipped to
    [0, 2] (about 1 for isotropic noise, small for noise along the normals), from
    :func:`noise_estimate`."""
    sigma, sigma_t, lhat = noise_estimate(V, F)
    x = max(sigma / lhat, 1e-3)
    z = min(max(sigma_t / sigma, 0.0), 2.0) if sigma > 0 else 0.0
    return x, z


def implicit_step(V, F, lam, *, iterations=1, operator="cotan"):
    """``iterations`` steps of implicit smoothing of time ``lam`` (the input's operator), as
    :func:`meshlap.denoise.denoise` runs it: on a closed mesh the volume is kept (the enclosed
    volume of a mesh with independent zero-mean noise on its vertices is an unbiased estimate
    of the clean one's: it is linear in each vertex of a face), unless noise has folded the mesh
    so far that it encloses none; on an open mesh nothing is rescaled (what
    :func:`meshlap.smoothing.implicit` keeps there, the area, is not the clean one's: noise
    adds area, about 40 % at σ = 0.5 l̄, and keeping it inflates the result)."""
    closed = boundary_edges(F).size == 0
    try:
        return implicit(V, F, lam, iterations, update=False, operator=operator,
                        preserve_volume=closed)
    except MeshError as exc:  # noise of several edge lengths can fold a closed mesh
        if "encloses no volume" not in str(exc):  # into one that encloses none
            raise
        return implicit(V, F, lam, iterations, update=False, operator=operator,
                        preserve_volume=False)


_FILTERS = {"sun2007": (filter_normals_sun, "threshold"),
            "bilateral": (filter_normals_bilateral, "sigma_s"),
            "guided": (filter_normals_guided, "sigma_s")}


def _filter_line(method, V, F, value, counts, nb):
    """Yield the method's results at each normal-iteration count of ``counts``: its filter at
    ``value`` (σ_s, or 1 − T for Sun et al.'s) run once, going on from the last count, and the
    vertex update of :data:`FIXED` at each count."""
    fn, key = _FILTERS[method]
    option = {key: 1.0 - value if method == "sun2007" else value}
    fixed = FIXED[method]
    N, done = None, 0
    for c in counts:
        N = fn(V, F, iterations=c - done, neighbours=nb, normals=N, **option)
        done = c
        yield fit_vertices(V, F, N, iterations=fixed["vertex_iterations"], neighbours=nb,
                           tangential=fixed["tangential"])


def _implicit_runs(V, F, operator, lhat):
    """Yield ``(point, result)`` of implicit smoothing at every ``λ`` of :data:`SURE_GRIDS`."""
    for g in SURE_GRIDS["implicit"]["lam"]:
        lam = g * lhat * lhat
        yield {"lam": lam}, implicit_step(V, F, lam, operator=operator)


def _filter_runs(method, V, F, nb, value):
    """Yield ``(point, result)`` of a filter at the outer value ``value`` (σ_s, or 1 − T) and
    every normal-iteration count of :data:`SURE_GRIDS`."""
    (outer, _), (_, counts) = SURE_GRIDS[method].items()
    option = {"threshold": 1.0 - value} if method == "sun2007" else {outer: value}
    for c, P in zip(counts, _filter_line(method, V, F, value, counts, nb), strict=True):
        yield {**option, "normal_iterations": int(c)}, P


def _walk(count, line_risk):
    """The outer values a pick visits: from the middle of ``count`` values, each step looks at
    both neighbours of the best line so far and moves there until the best has both looked at
    (or sits at an end); ``line_risk(i)`` is line ``i``'s least risk. Returns ``{i: risk}``."""
    seen = {}
    i = count // 2
    while True:
        for j in (i - 1, i, i + 1):
            if 0 <= j < count and j not in seen:
                seen[j] = line_risk(j)
        best = min(seen, key=lambda j: (seen[j], j))
        if best == i:
            return seen
        i = best


def sure_curve(V, F, method, *, operator="cotan", probes=None, seed=0, kappa=None):
    """SURE's two parts at the settings of :data:`SURE_GRIDS` for ``method``, on the noisy mesh.

    With ``n_i`` the :func:`meshlap.sure.pilot_normals`, the method is run on the mesh and on
    ``probes`` copies moved by ``ε b_k n`` (``ε =`` :data:`SURE_EPS` ``· σ̂``, ``b_k`` random
    signs; for :data:`SURE_CENTRAL` also by ``−ε b_k n``): at each setting the residual
    ``Σ_i ((y_i − f(y)_i) · n_i)²`` and the Monte-Carlo divergence
    (:func:`meshlap.sure.mc_divergence`) through the whole method — the operator rebuilt on
    each copy, the volume's rescaling included. ``sure.risk(residual, div, σ, n)`` is then the
    estimated risk at any noise level ``σ`` (:func:`sure_pick`).

    The filters' settings are lines, one a value of the outer parameter (every normal-iteration
    count of one run). With ``kappa`` given, only the lines that :func:`sure_pick` at that
    ``κ`` looks at are run: from the middle value, downhill to the best line's both neighbours
    (about two thirds of them); without, all of them.

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices.
    F : (m, 3) int array
    method : str
        One of :data:`SURE_METHODS`.
    operator : {"cotan", "intrinsic"}
        The Laplacian of "implicit" (:func:`meshlap.operators.laplace_beltrami`).
    probes : int, optional
        Monte-Carlo probes (each one or two more runs of the method per setting); default
        :data:`SURE_PROBES`.
    seed : int
        Seed of the probes' signs.
    kappa : float, optional
        The pick's ``κ``, to run the filters' lines it needs only.

    Returns
    -------
    dict
        ``points`` (list of :func:`meshlap.denoise.denoise` keyword dicts), ``line`` (each
        point's index of the outer value, 0 for implicit smoothing), ``lines`` (how many outer
        values the grid has), ``residual`` and ``div`` (arrays, one entry a point), ``sigma``
        (``σ̂``), ``n`` (the vertices with a normal), ``lhat``.
    """
    check_choice("method", method, SURE_METHODS)
    check_choice("operator", operator, OPERATORS)
    probes = check_integer("probes", SURE_PROBES[method] if probes is None else probes, low=1)
    V, F = validate(V, F)
    check_extent(V, F)
    sigma, _, lhat = noise_estimate(V, F)
    N = sure.pilot_normals(V, F)
    used = int(np.count_nonzero(np.any(N != 0.0, axis=1)))
    B = sure.rademacher(len(V), probes, seed=seed)
    eps = SURE_EPS[method] * max(sigma, 1e-3 * lhat)  # a clean mesh (σ̂ = 0) still has a step
    central = method in SURE_CENTRAL
    copies = [V] + [V + eps * B[:, [k]] * N for k in range(probes)]
    if central:
        copies += [V - eps * B[:, [k]] * N for k in range(probes)]

    def measure(runs):
        out = []
        for (point, P), *moved in zip(*runs, strict=True):  # the copies step together
            plus = [Q for _, Q in moved[:probes]]
            div = (sure.mc_divergence([Q for _, Q in moved[probes:]], plus, N, B, 2 * eps)
                   if central else sure.mc_divergence(P, plus, N, B, eps))
            out.append((point, sure.normal_residual(V, P, N), div))
        return out

    if method == "implicit":
        lines = {0: measure([_implicit_runs(Y, F, operator, lhat) for Y in copies])}
        count = 1
    else:
        nb = face_neighbours(F, len(V))
        values = next(iter(SURE_GRIDS[method].values()))
        count = len(values)
        lines = {}

        def line(i):
            if i not in lines:
                lines[i] = measure([_filter_runs(method, Y, F, nb, values[i]) for Y in copies])
            return lines[i]

        if kappa is None:
            for i in range(count):
                line(i)
        else:
            _walk(count, lambda i: float(np.min(sure.risk(
                [r for _, r, _ in line(i)], [d for _, _, d in line(i)], kappa * sigma, used))))
    rows = [(i, row) for i in sorted(lines) for row in lines[i]]
    return {"method": method, "points": [p for _, (p, _, _) in rows],
            "line": [i for i, _ in rows], "lines": count,
            "residual": np.array([r for _, (_, r, _) in rows]),
            "div": np.array([d for _, (_, _, d) in rows]), "sigma": sigma, "n": used,
            "lhat": lhat}


def sure_pick(curve, kappa):
    """The setting of least ``sure.risk`` at the noise level ``κ σ̂`` on a :func:`sure_curve`.

    The filters' pick is the least risk of the lines the walk of :func:`sure_curve` visits at
    this ``κ`` (the same pick whether the curve ran every line or only those). On implicit
    smoothing's one-parameter grid the pick is refined between the grid's values: the vertex of
    the parabola through the least risk and its two neighbours, in the logarithm of ``λ`` (kept
    within half a grid step); at an end of the grid, that end.

    Returns
    -------
    dict
        :func:`meshlap.denoise.denoise` keywords.

    Raises
    ------
    ValueError
        The curve lacks a line the walk needs (it ran for another ``κ``).
    """
    R = sure.risk(curve["residual"], curve["div"], kappa * curve["sigma"], curve["n"])
    line = np.asarray(curve["line"])
    if curve["lines"] > 1:
        have = set(line.tolist())

        def line_risk(i):
            if i not in have:
                raise ValueError(f"curve: no line {i}; it ran for another kappa")
            return float(R[line == i].min())

        seen = _walk(curve["lines"], line_risk)
        R = np.where(np.isin(line, list(seen)), R, np.inf)
    i = int(np.argmin(R))
    point = dict(curve["points"][i])
    if len(point) == 1 and 0 < i < len(R) - 1:
        (name, value), = point.items()
        a, b, c = R[i - 1], R[i], R[i + 1]
        h = math.log(curve["points"][i + 1][name] / value)
        curvature = a - 2.0 * b + c
        if curvature > 0:
            shift = min(max(0.5 * h * (a - c) / curvature, -0.5 * h), 0.5 * h)
            point[name] = value * math.exp(shift)
    return point


def _clip(name, value):
    lo, hi = LIMITS[name]
    return float(min(max(value, lo), hi))


def blind_keys(method):
    """The keywords :func:`blind_parameters` sets for ``method`` (without computing them)."""
    check_choice("method", method, METHODS)
    if method == "implicit":
        keys = ["lam", "iterations"]
    elif method in SURE_METHODS:
        keys = [k for k in SURE_GRIDS[method] if k != "1-T"] + (
            ["threshold"] if method == "sun2007" else [])
    else:
        keys = list(BLIND_RULES[method])
    return frozenset(keys) | frozenset(FIXED.get(method, {}))


def blind_parameters(V, F, method, *, operator="cotan"):
    """Keyword arguments of :func:`meshlap.denoise.denoise` for ``method``, from the noisy mesh
    alone (no truth).

    For :data:`SURE_METHODS` the setting of least estimated risk at the noise level ``κ σ̂``
    (:func:`sure_pick` of :func:`sure_curve`, ``κ`` from :data:`SURE_KAPPA`):

    * "implicit": ``lam`` (one step of implicit smoothing, a length²), refined between the
      grid's factors of 2, and ``iterations = 1``.
    * "sun2007": ``threshold`` and ``normal_iterations``; "bilateral", "guided": ``sigma_s``
      and ``normal_iterations``; for the three the vertex update of :data:`FIXED`.

    For the others, with ``x = σ̂ / l̂`` and ``z = σ̂_t / σ̂`` (:func:`features`) and ``(C, b,
    c)`` from :data:`BLIND_RULES`, each parameter is ``C x^b e^(cz)`` times its unit, clipped to
    :data:`LIMITS`:

    * "explicit", "heat": the diffusion time ``t = C x^b l̂²``.
    * "taubin": the pass band ``k_pb = C x^b`` and ``iterations = C x^b`` (rounded).
    * "spectral": ``k = C x^b n`` eigenvectors (rounded, at least 3, at most ``n``).

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices.
    F : (m, 3) int array
    method : str
        One of :data:`METHODS`.
    operator : {"cotan", "intrinsic"}
        The Laplacian the method will use (:func:`meshlap.operators.laplace_beltrami`): the
        SURE rule of "implicit" runs it; no formula depends on it (times are in ``l̂²``; the
        explicit step is the operator's own, taken by :func:`meshlap.denoise.denoise`).

    Returns
    -------
    dict
        Plain floats and ints.
    """
    check_choice("method", method, METHODS)
    check_choice("operator", operator, OPERATORS)
    V, F = validate(V, F)
    if method in SURE_METHODS:
        kappa = SURE_KAPPA[method]
        out = sure_pick(sure_curve(V, F, method, operator=operator, kappa=kappa), kappa)
        if method == "implicit":
            out["iterations"] = 1
        return {**out, **FIXED.get(method, {})}
    x, z = features(V, F)
    lhat = noise_scale(V, F)[1]
    out = {}
    for name, (c, b, w) in BLIND_RULES[method].items():
        value = c * x**b * math.exp(w * z)
        if name == "t":
            value = _clip(name, value) * lhat * lhat
        elif name == "k":
            value = int(min(max(round(_clip(name, value) * len(V)), 3), len(V)))
        elif name == "iterations":
            value = int(round(_clip(name, value)))
        else:
            value = _clip(name, value)
        out[name] = value
    return out
