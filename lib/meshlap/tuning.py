"""The oracle: each denoising method's principal parameters searched jointly against the truth.

A method's parameters are set in units that mean the same on every mesh (:data:`SPACES`):
diffusion times over ``l̄²`` (the clean mesh's mean edge length squared), Taubin's pass band
on his normalised Laplacian, ``k`` eigenvectors, the filters' range width or threshold and
their iterations. :func:`search` evaluates a grid of them on one noisy copy and measures
each result against the clean mesh (:class:`meshlap.groundtruth.GroundTruth`); wherever the
best value of a target metric sits at an edge of an axis, that axis is widened by one more
grid step (up to the axis's hard bounds) and the new points evaluated, until every optimum is
interior or at a hard bound (:class:`Search` records which). The best point of each target
is the oracle for that metric; it is meant to be evaluated on other noisy copies (held-out
seeds) with :func:`parameters` turning it back into :func:`meshlap.denoise.denoise` keywords.

Each method's last axis is its "line" and costs one run for all its values: the iterations
of the filters and of Taubin's pairs (the run is stopped at each value), the diffusion time of
explicit smoothing (steps of a fixed size) and of the heat kernel (one Chebyshev recurrence,
:func:`meshlap.diffusion.heat_kernel`), ``k`` of the spectral cut-off (one basis, a projection
per ``k``). Implicit smoothing needs one solve per time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from meshlap.blind import FIXED, blind_parameters
from meshlap.denoise import TAUBIN_LAMBDA, denoise, explicit_steps, taubin_mu
from meshlap.diffusion import heat_kernel
from meshlap.geometry import bounding_box_diagonal, mean_edge_length
from meshlap.noise import add_gaussian_noise
from meshlap.normal_filters import (
    face_neighbours,
    filter_normals_bilateral,
    filter_normals_guided,
    filter_normals_sun,
)
from meshlap.operators import mass_matrix
from meshlap.smoothing import explicit, stable_step, taubin
from meshlap.spectral import eigenbasis
from meshlap.validation import validate
from meshlap.vertex_update import fit_vertices

__all__ = ["Axis", "SPACES", "ITERATIONS_MAX", "Search", "search", "parameters", "line",
           "spectral_basis", "noisy_copy", "run", "tune", "evaluate", "timed"]


#: A best point at the edge of its range is on a plateau (not widened further) when its metric
#: is less than this share better than at the next grid value inward.
PLATEAU = 0.005


@dataclass(frozen=True)
class Axis:
    """One searched parameter: its initial grid (log-spaced), its hard bounds, the factor one
    widening step moves past the grid's end, and the sides (−1 low, +1 high) whose hard bound
    is the end of the parameter's own domain (``domain``): no value lies past it, so a best
    point there is an optimum of the method, not a limit of the search (Sun et al.'s
    threshold at −1, every neighbour counted; one iteration; the cut-off's ``k`` at one or at
    every eigenvector)."""

    name: str
    grid: tuple
    lo: float
    hi: float
    integer: bool = False
    ratio: float = 2.0
    domain: tuple = ()

    def widen(self, values, side):
        """The next value past ``values``' low (``side`` −1) or high (+1) end, or None at a
        hard bound."""
        end = min(values) if side < 0 else max(values)
        nxt = end / self.ratio if side < 0 else end * self.ratio
        nxt = min(max(nxt, self.lo), self.hi)
        if self.integer:
            nxt = int(math.floor(nxt)) if side < 0 else int(math.ceil(nxt))
            nxt = min(max(nxt, int(math.ceil(self.lo))), int(math.floor(self.hi)))
        return None if nxt in values or (side < 0 and nxt >= end) or (
            side > 0 and nxt <= end) else nxt


def _geom(lo, hi, n, integer=False):
    g = np.geomspace(lo, hi, n)
    return tuple(sorted({int(round(v)) for v in g})) if integer else tuple(float(v) for v in g)


#: The most normal iterations the filters' search may reach. On flat faces each further
#: iteration still brings the normals closer to the faces' own (the filters' fixed point
#: there is the clean face), so the box's optima lie far out: a bound of 128 held most of
#: them.
ITERATIONS_MAX = 1024

#: The searched parameters of every method, the line (cheap) axis last. ``t`` and ``lam``
#: are over ``l̄²``; ``1-T`` is one minus Sun et al.'s threshold; ``k`` is the number of
#: eigenvectors (its upper bound, the vertex count, is applied per mesh).
SPACES = {
    "implicit": (Axis("lam", _geom(0.1, 10.0, 6), 1e-4, 1e4, ratio=2.5),),
    "explicit": (Axis("t", _geom(0.1, 10.0, 6), 1e-4, 1e4, ratio=2.5),),
    "heat": (Axis("t", _geom(0.1, 10.0, 6), 1e-4, 1e4, ratio=2.5),),
    "taubin": (Axis("k_pb", _geom(0.01, 0.1, 3), 1e-3, 1.5, ratio=3.0),
               Axis("iterations", _geom(4, 128, 6, True), 1, 4096, True, domain=(-1,))),
    "spectral": (Axis("k", (), 1, math.inf, True, ratio=1.6),),
    "sun2007": (Axis("1-T", _geom(0.1, 0.6, 3), 1e-3, 2.0, ratio=1.8, domain=(1,)),
                Axis("normal_iterations", _geom(2, 64, 6, True), 1, ITERATIONS_MAX, True,
                     domain=(-1,))),
    "bilateral": (Axis("sigma_s", _geom(0.2, 0.5, 3), 0.01, 4.0, ratio=1.4),
                  Axis("normal_iterations", _geom(2, 64, 6, True), 1, ITERATIONS_MAX, True,
                       domain=(-1,))),
    "guided": (Axis("sigma_s", _geom(0.2, 0.5, 3), 0.01, 4.0, ratio=1.4),
               Axis("normal_iterations", _geom(2, 64, 6, True), 1, ITERATIONS_MAX, True,
                    domain=(-1,))),
}


def parameters(method, point, lbar):
    """:func:`meshlap.denoise.denoise` keywords for a point of ``SPACES[method]`` (a dict of
    axis name to value), ``lbar`` the clean mesh's mean edge length."""
    p = dict(point)
    if method == "implicit":
        return {"lam": p["lam"] * lbar**2, "iterations": 1}
    if method in ("explicit", "heat"):
        return {"t": p["t"] * lbar**2}
    if method == "taubin":
        return {"k_pb": p["k_pb"], "iterations": int(p["iterations"])}
    if method == "spectral":
        return {"k": int(p["k"])}
    out = {"normal_iterations": int(p["normal_iterations"]), **FIXED[method]}
    if method == "sun2007":
        out["threshold"] = 1.0 - p["1-T"]
    else:
        out["sigma_s"] = p["sigma_s"]
    return out


#: Vertex counts up to which :func:`spectral_basis` solves the whole spectrum densely (on
#: meshes of ~800 vertices a dense solve costs what spectrum slicing takes for k = 100).
DENSE = 2000


#: The most eigenvectors the spectral cut-off's search asks of a mesh of more than
#: :data:`DENSE` vertices (spectrum slicing of thousands of pairs costs minutes there).
SPECTRAL_CAP = 1500


def spectral_basis(V, F, k):
    """The first ``k`` eigenpairs of ``(V, F)`` and its mass matrix, as ``denoise(basis=)``
    takes them; the whole spectrum by a dense solve on small meshes or when ``k`` is a third
    of it or more."""
    n = len(V)
    k = int(min(k, n))
    M = mass_matrix(V, F)
    if n <= DENSE or k > n // 3:  # a dense eigensolve: all of it, as fast as a part there
        import scipy.linalg

        from meshlap.operators import cotan_matrix

        r = 1.0 / np.sqrt(M.diagonal())
        S = -(cotan_matrix(V, F).multiply(r[:, None]).multiply(r[None, :])).toarray()
        lam, U = scipy.linalg.eigh(S, driver="evd")  # all of it: faster than a subset
        return lam, U * r[:, None], M
    # to 1e-8: a projection needs no more, and the pairs past a thousand of a large noisy mesh
    # can miss the default 1e-10 by a hair
    lam, Phi = eigenbasis(V, F, k, tol=1e-8)
    return lam, Phi, M


def line(method, V, F, outer, values, lbar, *, context=None, need=None):
    """Yield ``(value, P)``: the method's results at the values of its line axis (sorted
    ascending), the other axes at ``outer`` (a dict), on the noisy mesh ``(V, F)``.

    ``context`` (a dict kept across calls on the same mesh) holds what can be reused: the face
    adjacency, the stable step, the spectral basis (``context["basis"]``), each filter's
    normals at the largest count run so far (a longer line goes on from there). ``need``: the
    values to yield (default all); the others are only stepped through. The mesh is checked
    when ``line`` is called, not when the first value is drawn.
    """
    V, F = validate(V, F)
    return _line(method, V, F, outer, values, lbar, {} if context is None else context, need)


def _line(method, V, F, outer, values, lbar, context, need):
    values = sorted(values)
    if need is not None and method in ("implicit", "heat", "spectral", "explicit", "taubin"):
        values = sorted(v for v in values if v in need)
    if method == "implicit":
        for v in values:
            yield v, denoise(V, F, "implicit", lam=v * lbar**2, iterations=1)
    elif method == "heat":
        for v, P in zip(values, heat_kernel(V, F, [v * lbar**2 for v in values]), strict=True):
            yield v, P
    elif method == "explicit":
        if "step" not in context:
            context["step"] = 0.5 * stable_step(V, F)
        step = context["step"]
        counts = {v: explicit_steps(v * lbar**2, step)[0] for v in values}
        last = max(counts.values())
        # t below one half-step is reached by one smaller step: run those on their own
        small = [v for v in values if counts[v] == 1]
        for v in small:
            yield v, denoise(V, F, "explicit", t=v * lbar**2, step=step)
        wanted = {c: [v for v in values if counts[v] == c and v not in small]
                  for c in set(counts.values())}
        out = []

        def keep(i, P):
            for v in wanted.get(i, ()):
                out.append((v, P.copy()))

        if last > 1:
            explicit(V, F, step, last, update=False, callback=keep)
        # a t between multiples of the step: the nearest count's result stands for it
        yield from sorted(out, key=lambda vp: vp[0])
    elif method == "taubin":
        mu = taubin_mu(TAUBIN_LAMBDA, outer["k_pb"])
        want = {int(v): v for v in values}
        out = []

        def keep(i, P):
            if i in want:
                out.append((want[i], P.copy()))

        taubin(V, F, TAUBIN_LAMBDA, mu, max(want), laplacian="uniform", update=False,
               callback=keep)
        yield from out
    elif method == "spectral":
        if context.get("basis") is None or context["basis"][1].shape[1] < max(values):
            context["basis"] = spectral_basis(V, F, max(values))
        lam, Phi, M = context["basis"]
        c = Phi.T @ (M @ V)
        for v in values:
            k = int(v)
            yield v, Phi[:, :k] @ c[:k]
    else:
        if "neighbours" not in context:
            context["neighbours"] = face_neighbours(F, len(V))
        nb = context["neighbours"]
        fixed = FIXED[method]
        if method == "sun2007":
            fn, opt = filter_normals_sun, {"threshold": 1.0 - outer["1-T"]}
        else:
            fn = filter_normals_bilateral if method == "bilateral" else filter_normals_guided
            opt = {"sigma_s": outer["sigma_s"]}
        # go on from the last state of this line (the filter at its largest count so far)
        states = context.setdefault("filter_states", {})
        key = (method, tuple(sorted(outer.items())))
        N, done = states.get(key, (None, 0))
        wanted = values if need is None else [v for v in values if v in need]
        if wanted and min(wanted) < done:
            N, done = None, 0  # an earlier count is wanted: start again
        for v in [v for v in values if v > done]:
            N = fn(V, F, iterations=int(v) - done, neighbours=nb, normals=N, **opt)
            done = int(v)
            states[key] = (N, done)
            if need is None or v in need:
                yield v, fit_vertices(V, F, N, iterations=fixed["vertex_iterations"],
                                      neighbours=nb, tangential=fixed["tangential"])


#: The search's classes of a best point, from the best kept to the least.
_SEVERITY = ("interior", "plateau", "domain", "bound")


@dataclass
class Search:
    """The outcome of :func:`search` on one noisy copy.

    Attributes
    ----------
    method : str
    axes : list of str
        The searched parameters, the line last.
    points : list of dict
        Every evaluated point (axis name -> value) with its errors (``"errors"``).
    best : dict
        Target metric -> the best point (axis values only).
    interior : dict
        Target metric -> "interior" (its best point is inside the evaluated range on every
        axis), "plateau" (it sits at an edge where the last grid step changed the metric by
        less than :data:`PLATEAU`: widening further would not change the result), "domain"
        (at the end of a parameter's domain, :attr:`Axis.domain`: an optimum, there is no
        value beyond) or "bound" (at a hard bound of an axis while still improving, or out of
        widening rounds). With several axes at an edge, the last of these that applies.
    rounds : int
        Widening rounds run.
    """

    method: str
    axes: list
    points: list = field(default_factory=list)
    best: dict = field(default_factory=dict)
    interior: dict = field(default_factory=dict)
    rounds: int = 0

    def as_dict(self):
        return {"method": self.method, "axes": self.axes, "points": self.points,
                "best": self.best, "interior": self.interior, "rounds": self.rounds}


def search(method, V, F, measure, lbar, *, targets=("surface_rms", "normal"), max_rounds=8,
           context=None, spectral_grid=None):
    """Search ``method``'s parameters on the noisy mesh ``(V, F)`` for each target metric.

    Parameters
    ----------
    method : str
        A key of :data:`SPACES`.
    V, F
        The noisy mesh.
    measure : callable
        ``measure(P) -> dict`` of errors against the truth (``GroundTruth.errors``); each
        target must be one of its keys (smaller is better).
    lbar : float
        The clean mesh's mean edge length (the unit of the times).
    targets : sequence of str
    max_rounds : int
        Widening rounds at most.
    context : dict, optional
        As in :func:`line`.
    spectral_grid : sequence of int, optional
        The initial ``k`` of the spectral cut-off (default 10 values from 8 to ``n/4``, at
        most :data:`SPECTRAL_CAP` on meshes of more than :data:`DENSE` vertices, which is then
        also the bound).

    Returns
    -------
    Search
    """
    axes = list(SPACES[method])
    n = len(V)
    if method == "spectral":
        top = n if n <= DENSE else SPECTRAL_CAP
        grid = spectral_grid or _geom(8, max(min(n // 4, top), 9), 10, True)
        axes = [Axis("k", tuple(grid), 1, top, True, ratio=1.6,
                     domain=(-1, 1) if top == n else (-1,))]
    context = {} if context is None else context
    values = [list(a.grid) for a in axes]
    done = {}

    def evaluate(outer_value):
        outer = {axes[0].name: outer_value} if len(axes) == 2 else {}
        key0 = (outer_value,) if len(axes) == 2 else ()
        todo = [v for v in values[-1] if key0 + (v,) not in done]
        if not todo:
            return
        # a line runs up to the largest value missing (the filters go on from where they
        # stopped); only the missing values are measured
        top = max(todo)
        run = [v for v in values[-1] if v <= top]
        for v, P in line(method, V, F, outer, run, lbar, context=context, need=set(todo)):
            done[key0 + (v,)] = measure(P)

    rounds = 0
    status = {}
    while True:
        for o in values[0] if len(axes) == 2 else [None]:
            evaluate(o)
        best = {t: min(done, key=lambda k, t=t: (done[k][t], k)) for t in targets}
        grown = False
        for t, point in best.items():
            status[t] = "interior"
            for i, a in enumerate(axes):
                for side in (-1, 1):
                    end = min(values[i]) if side < 0 else max(values[i])
                    if point[i] != end:
                        continue
                    inner = sorted(values[i])[1 if side < 0 else -2] if len(values[i]) > 1 \
                        else None
                    near = point[:i] + (inner,) + point[i + 1:]
                    gain = (done[near][t] - done[point][t]) / max(abs(done[point][t]), 1e-300) \
                        if near in done else np.inf
                    nxt = a.widen(values[i], side) if gain > PLATEAU else None
                    if nxt is not None and rounds < max_rounds:
                        values[i] = sorted(set(values[i]) | {nxt})
                        grown = True
                    else:
                        # on a plateau (the last grid step gained less than PLATEAU), at the
                        # end of the parameter's domain, or at a hard bound (or out of rounds)
                        at_domain = side in a.domain and end == (a.lo if side < 0 else a.hi)
                        mark = ("plateau" if gain <= PLATEAU else
                                "domain" if at_domain and nxt is None else "bound")
                        status[t] = max(status[t], mark, key=_SEVERITY.index)
        if not grown:
            break
        rounds += 1
    names = [a.name for a in axes]
    out = Search(method=method, axes=names, rounds=rounds)
    out.points = [{**dict(zip(names, k, strict=True)), "errors": e} for k, e in done.items()]
    for t, k in best.items():
        out.best[t] = dict(zip(names, k, strict=True))
        out.interior[t] = status[t]
    return out


def noisy_copy(V, F, level, seed, direction, *, lbar=None):
    """The clean mesh with seeded Gaussian noise of ``σ = level · l̄`` (``l̄`` the mean edge
    length), along the normals or isotropic (:func:`meshlap.noise.add_gaussian_noise`)."""
    lbar = mean_edge_length(V, F) if lbar is None else lbar
    alpha = level * lbar / bounding_box_diagonal(V)
    return add_gaussian_noise(V, F, alpha, seed=seed, direction=direction)


def run(method, V, F, params, *, context=None):
    """``denoise(V, F, method, **params)``, the spectral cut-off in ``context``'s basis (computed
    once, as much of it as ``k`` needs)."""
    context = {} if context is None else context
    if method != "spectral":
        return denoise(V, F, method, **params)
    k = int(params["k"])
    if context.get("basis") is None or context["basis"][1].shape[1] < k:
        context["basis"] = spectral_basis(V, F, k)
    return denoise(V, F, "spectral", basis=context["basis"], k=k)


def tune(method, V, F, truth, *, targets=("surface_rms", "normal"), context=None):
    """The oracle of ``method`` on the noisy mesh ``(V, F)``: :func:`search` against ``truth``
    (a :class:`~meshlap.groundtruth.GroundTruth`), as plain data.

    Returns
    -------
    dict
        ``best`` (target -> point), ``status`` (target -> "interior", "plateau", "domain" or
        "bound"), ``errors`` (target -> the errors at its best point), ``evaluations``, ``rounds``,
        ``axes`` and ``grid`` (every evaluated point with its targets' values).
    """
    r = search(method, V, F, truth.errors, truth.lbar, targets=targets, context=context)
    errors = {}
    for t, b in r.best.items():
        errors[t] = next(p["errors"] for p in r.points if all(p[a] == b[a] for a in r.axes))
    grid = [{**{a: p[a] for a in r.axes}, **{t: p["errors"][t] for t in targets}}
            for p in r.points]
    return {"best": r.best, "status": r.interior, "errors": errors, "axes": r.axes,
            "evaluations": len(r.points), "rounds": r.rounds, "grid": grid}


def evaluate(method, V, F, truth, points, *, context=None):
    """The errors of ``method`` at each named point (``{name: point}`` of ``SPACES`` values, or
    ``"blind"`` for :func:`meshlap.blind.blind_parameters`).

    Points that differ only on the line axis share one run of :func:`line` (the filters' two
    oracles often differ only in their iterations), and equal points one measurement.

    Returns
    -------
    dict
        name -> ``{"errors": ..., "params": denoise keywords}``.
    """
    context = {} if context is None else context
    out = {}
    line_axis = SPACES[method][-1].name
    groups = {}
    for name, point in points.items():
        if point == "blind":
            params = blind_parameters(V, F, method)
            out[name] = {"errors": truth.errors(run(method, V, F, params, context=context)),
                         "params": params}
            continue
        outer = tuple(sorted((k, v) for k, v in point.items() if k != line_axis))
        groups.setdefault(outer, []).append((name, point))
    for outer, named in groups.items():
        values = sorted({p[line_axis] for _, p in named})
        if method == "spectral" and (context.get("basis") is None
                                     or context["basis"][1].shape[1] < max(values)):
            context["basis"] = spectral_basis(V, F, max(values))
        results = dict(line(method, V, F, dict(outer), values, truth.lbar, context=context))
        measured = {}  # the two oracles are often one point: measured once
        for name, p in named:
            v = p[line_axis]
            if v not in measured:
                measured[v] = truth.errors(results[v])
            out[name] = {"errors": dict(measured[v]), "params": parameters(method, p, truth.lbar)}
    return out


def timed(method, V, F, params, *, repeat=3):
    """The smallest CPU time (s) of ``repeat`` runs of ``method`` at ``params`` (spectral: the
    eigenbasis included, computed afresh each time)."""
    import time

    best = math.inf
    for _ in range(int(repeat)):
        start = time.process_time()
        run(method, V, F, params)
        best = min(best, time.process_time() - start)
    return best
