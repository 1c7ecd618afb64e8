"""Choosing one parameter by the truth: a log-scale search for the best a rule could do.

:func:`oracle_search` minimises an objective that measures a result against the known truth
(e.g. the vertex RMS of a denoised mesh against the clean one) over one parameter. It has no
mesh in it; :mod:`meshlap.denoise` re-exports it next to the blind rule it is set against.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["OracleResult", "oracle_search"]



@dataclass(frozen=True)
class OracleResult:
    """The outcome of :func:`oracle_search`.

    Attributes
    ----------
    best : float
        The parameter with the smallest objective among those evaluated (an int for integer
        searches).
    value : float
        The objective there.
    parameters, values : tuple of float
        Every evaluation, in order.
    """

    best: float
    value: float
    parameters: tuple
    values: tuple

    @property
    def evaluations(self):
        return len(self.parameters)

    def __str__(self):
        return (
            f"oracle: best {self.best:.4g} (objective {self.value:.4g}) after "
            f"{self.evaluations} evaluations in [{min(self.parameters):.4g}, "
            f"{max(self.parameters):.4g}]"
        )


_GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0  # 0.618...


def oracle_search(objective, lo, hi, *, points=9, rtol=0.02, integer=False, max_evaluations=60):
    """Minimise ``objective(p)`` over ``p`` in ``[lo, hi]`` on a log scale.

    "Oracle" because the objective is meant to measure the result against the truth (e.g.
    ``lambda lam: metrics.vertex_rms(smooth(Vn, F, lam), V)``): the best any rule for choosing
    ``p`` could do, to set a blind rule against.

    The search first evaluates a geometric grid of ``points`` values from ``lo`` to ``hi``, then
    refines around the best grid point by golden-section search on ``log p`` over the bracket
    formed by its two grid neighbours, until the bracket's ratio is below ``1 + rtol``. The grid
    makes it robust to a bumpy objective (the golden section alone assumes one minimum); the
    best evaluated point is returned, so an edge of the range means the range should grow.

    Parameters
    ----------
    objective : callable
        ``objective(p) -> float``, finite. Called once per distinct parameter (cached), so it
        may be expensive.
    lo, hi : float
        The range, ``0 < lo < hi``.
    points : int
        Grid points, >= 3.
    rtol : float
        Relative width of the final bracket, > 0.
    integer : bool
        Search integers (iterations, number of eigenvectors): every value is rounded, the grid's
        duplicates are dropped, and once the bracket holds at most 8 integers they are all
        evaluated (with one more on each side).
    max_evaluations : int
        Upper bound on the calls.

    Returns
    -------
    OracleResult

    Raises
    ------
    ValueError
        A bad range or option, or an objective value that is not a finite number (the message
        names the parameter).

    Examples
    --------
    >>> r = oracle_search(lambda p: (np.log10(p) - 1.5) ** 2, 1.0, 1000.0)
    >>> round(r.best, 1)
    31.6
    >>> oracle_search(lambda k: abs(k - 7), 1, 100, integer=True).best
    7
    """
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"lo, hi: need 0 < lo < hi, both finite, got {lo!r}, {hi!r}")
    if int(points) != points or points < 3:
        raise ValueError(f"points: must be an integer >= 3, got {points!r}")
    if not (np.isfinite(rtol) and rtol > 0):
        raise ValueError(f"rtol: must be a positive number, got {rtol!r}")
    if int(max_evaluations) != max_evaluations or max_evaluations < points:
        raise ValueError(f"max_evaluations: must be an integer >= points, got {max_evaluations!r}")
    cache = {}

    def f(p):
        p = int(round(p)) if integer else float(p)
        if p not in cache:
            if len(cache) >= max_evaluations:
                return np.inf
            value = objective(p)
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"objective: returned {value!r} at {p!r}, not a number") from None
            if not np.isfinite(value):
                raise ValueError(f"objective: returned {value} at {p!r}, not a finite number")
            cache[p] = value
        return cache[p]

    grid = np.geomspace(lo, hi, int(points))
    values = [f(p) for p in grid]
    i = int(np.argmin(values))
    a, b = np.log(grid[max(i - 1, 0)]), np.log(grid[min(i + 1, len(grid) - 1)])
    # Golden section on t = log p: keep two interior points, drop the worse end each step.
    x1, x2 = b - _GOLDEN * (b - a), a + _GOLDEN * (b - a)
    f1, f2 = f(math.exp(x1)), f(math.exp(x2))
    while b - a > math.log1p(rtol) and len(cache) < max_evaluations:
        if integer and math.exp(b) - math.exp(a) <= 8:
            break  # few integers left: try them all (rounding makes the section unreliable)
        if f1 <= f2:
            b, x2, f2 = x2, x1, f1
            x1 = b - _GOLDEN * (b - a)
            f1 = f(math.exp(x1))
        else:
            a, x1, f1 = x1, x2, f2
            x2 = a + _GOLDEN * (b - a)
            f2 = f(math.exp(x2))
    if integer:
        for q in range(
            max(math.floor(math.exp(a)) - 1, math.ceil(lo)),
            min(math.ceil(math.exp(b)) + 1, math.floor(hi)) + 1,
        ):
            f(q)
    best = min(cache, key=lambda p: (cache[p], p))
    return OracleResult(
        best=best, value=cache[best], parameters=tuple(cache), values=tuple(cache.values())
    )
