"""How a smoothing run is checked as it goes (for :mod:`meshlap.smoothing`).

* Explicit and Taubin steps: divergence is caught as it happens. After every iteration the
  mesh's extent (its bounding-box diagonal: two reductions, no copy) is compared with the
  input's. A stable step never enlarges a mesh by diffusion, and Taubin's λ|μ pair inflates its
  pass band by at most ``1 + (1 + r)²/(4|r|)`` a pair (``r = μ/λ``, Taubin 1995): growth beyond
  :data:`DIVERGENCE_FACTOR` × that gain raised to the iterations so far is an unstable mode
  growing by ``|1 − λμ_max|`` a step, caught within a few steps of its start, long before the
  coordinates overflow.
* Implicit steps: a face pinched to (near) zero area by the curvature flow (:func:`collapsed`),
  and a failure message that blames the surface area only when it has really fallen.
"""

from __future__ import annotations

import numpy as np

from meshlap._arrays import cross_rows
from meshlap.errors import plural
from meshlap.geometry import face_areas

#: A run diverges when the mesh's extent (its bounding-box diagonal) exceeds this many times the
#: input's times the gain a stable step can give over the iterations so far (1 a step for
#: diffusion, the pass band's slight gain for Taubin's pair): no stable flow doubles a mesh.
DIVERGENCE_FACTOR = 2.0

#: A face whose area falls below this fraction of its input's has collapsed (its cotangents
#: are ~1/COLLAPSE): rescaling the rest of the mesh around it gives garbage.
COLLAPSE = 1e-12


class SmoothingError(ValueError):
    """A step failed: an explicit or Taubin step gave NaN or inf (λ beyond the stability limit),
    or an implicit step met a singular system (the flow collapsed the mesh to a point).

    Attributes
    ----------
    iteration : int
        The 1-based iteration whose result was not finite.
    lam : float
        The step.
    last : (n, 3) float64 array
        The positions after the last finite iteration (the input if the first one failed).
    """

    def __init__(self, message, *, iteration, lam, last):
        super().__init__(message)
        self.iteration = int(iteration)
        self.lam = float(lam)
        self.last = last


def diverged(name, lams, i, iterations, last, *, growth=None, allowed=None, refreshed=False):
    """The SmoothingError of a diverging explicit or Taubin run. With the operator refreshed
    (``refreshed``) the limit is the moving mesh's, not the input's: it falls where the flow
    shrinks the smallest features (a free boundary's corners first), so a step below the input's
    limit can still diverge; the message then says so and how to hold it."""
    pair = f" (μ = {lams[1]:g})" if len(lams) > 1 else ""
    what = ("gave NaN/inf coordinates" if growth is None else
            f"diverged: the mesh's extent grew {growth:.3g}× where a stable step allows "
            f"{allowed:.3g}×")
    limit = ("the explicit step is stable only for λ ≤ stable_step(V, F)" if len(lams) == 1
             else "Taubin's pair is stable only for λ up to about 0.7 × stable_step(V, F) "
                  "at μ = −1.06 λ")
    if refreshed:
        limit += (" of the moving mesh, which falls as the flow shrinks its smallest features "
                  "(a free boundary's corners first): a smaller λ, update=False or fixed "
                  "vertices avoid it")
    return SmoothingError(
        f"lam: {name} step λ = {lams[0]:g}{pair} {what} at iteration {i} of {iterations}; "
        f"{limit}", iteration=i, lam=lams[0], last=last)


def stable_fraction(lams):
    """The largest λ a stable run allows, as a fraction of ``stable_step``: 1 for one step; for
    Taubin's pair ``(1 − x)(1 − r x)`` (``x = λμ_max``, ``r = μ/λ``) half the root of
    ``r x² − (1 + r) x + 2 = 0``, where the pair multiplies the top mode by −1 (0.701 at
    ``r = −1.06``)."""
    if len(lams) == 1:
        return 1.0
    r = lams[1] / lams[0]
    return ((1 + r) - np.sqrt((1 + r) ** 2 - 8 * r)) / (4 * r)


def step_gain(lams):
    """The largest factor a *stable* step (λ, or Taubin's λ|μ pair) multiplies any mode by: 1
    for diffusion; for the pair ``f(x) = (1 − x)(1 − r x)``, ``r = μ/λ < −1``, its pass band's
    maximum ``1 + (1 + r)² / (4|r|)`` (Taubin 1995)."""
    if len(lams) == 1:
        return 1.0
    r = lams[1] / lams[0]
    return 1.0 + (1.0 + r) ** 2 / (4.0 * abs(r))


def extent(P):
    """The bounding-box diagonal, NaN or inf when a coordinate is (no copy).

    Column by column: NumPy's ``P.max(axis=0)`` on an (n, 3) array walks it with a stride of
    three, ~5x slower than a max over each column; the flows call this every step."""
    total = 0.0
    for j in range(P.shape[1]):
        column = P[:, j]
        d = float(column.max() - column.min())
        total += d * d
    return float(np.sqrt(total))


def volume(P, F):
    """Enclosed volume of faces already wound outward (no check: once per step)."""
    X = P[F] - P.mean(axis=0)
    return float(np.einsum("ij,ij->", X[:, 0], cross_rows(X[:, 1], X[:, 2])) / 6.0)


def collapsed(P, F, area0):
    """Indices of the faces of ``P`` collapsed to (near) zero area that had area in the input."""
    return np.flatnonzero((face_areas(P, F) <= COLLAPSE * area0) & (area0 > 0))


def implicit_failed(lam, i, iterations, last, F, area0, now, m0, what):
    """The SmoothingError of a failed implicit step, saying what the measurements show: the
    surface area is blamed only when it has really fallen (below half the input's)."""
    ratio = now / m0 if m0 > 0 else 0.0
    if ratio < 0.5:
        why = (f"the surface area having fallen to {ratio:.2g} of the input's (λ is a length², "
               "so a shrinking mesh makes the same λ ever larger)")
    else:
        dead = int(np.count_nonzero(face_areas(last, F) <= COLLAPSE * area0))
        why = (f"the surface area is {ratio:.3g} of the input's, but the flow has pinched "
               f"the mesh ({plural(dead, 'face')} of zero area; an open mesh's free boundary "
               "contracts it)")
    return SmoothingError(
        f"lam: implicit step λ = {lam:g} failed at iteration {i} of {iterations}: {what}; "
        f"{why}; a smaller λ, update=False or fixed vertices avoid it",
        iteration=i, lam=lam, last=last)
