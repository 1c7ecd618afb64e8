"""Spectrum slicing: the smallest eigenpairs of a symmetric pencil ``S φ = λ M φ``, complete.

``S`` symmetric positive semi-definite and sparse (here ``−C``), ``M`` diagonal positive (the
lumped mass). Shifts ``σ_0 < 0 < σ_1 < … < σ_{B−1}`` are spread below a top ``T`` that holds at
least ``k`` eigenvalues, placed with Weyl's law ``N(λ) ≈ λ area / 4π`` so that each band holds
about ``band_size`` pairs. Each shift is factored once, as ``LDLᵀ`` (:func:`_ldl`); that factor
both *counts* the eigenvalues below the shift (Sylvester's law of inertia) and drives a
shift-invert ARPACK call for the pairs nearest it (Ericsson & Ruhe 1980, "The spectral
transformation Lanczos method"; the slicing with inertia checks is Grimes, Lewis & Simon 1994,
"A shifted block Lanczos algorithm for solving sparse symmetric generalized eigenproblems").
Between two shifts the pairs come from the upper part of the lower window and the lower part of
the upper one, cut in the widest gap both windows certify, so no multiplet is cut and each pair
is taken once; their number must equal the difference of the two counts (and up to ``T``,
counted too). Where it does not, or two windows do not meet, a band is added between them and
the check runs again: no eigenpair can go missing unnoticed. :mod:`meshlap.spectral` builds the
pencil from a mesh and checks the result.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from meshlap import _progress

__all__ = ["eigenpairs", "count_below", "count_backward_error", "count_certificate",
           "planned_shifts", "weyl_scale", "BAND_SIZE"]

#: Eigenpairs per band (k = 200 on a 5k-vertex torus, one run: 40 took 6.9 s, 30 7.4 s, 50 8.2 s).
BAND_SIZE = 40
#: ARPACK's convergence tolerance (relative, on the shift-inverted eigenvalues), as a multiple
#: of the residual asked for: the residual of the pencil is up to ~λ_max/λ times ARPACK's.
_ARPACK_TOL = 1e-3
#: Pairs whose relative residual (as :func:`meshlap.spectral.eigen_errors` defines it) exceeds
#: this multiple of the residual asked for after ARPACK are refined once (:func:`_polish`).
_POLISH = 0.1
#: Krylov space size per wanted pair in each band's ARPACK call. With QDLDL solves 2 beat 1.25
#: on armadillo (three bands of 52 pairs: 2.4–2.9 CPU s against 3.25–3.4), where a solve costs
#: as much as an ARPACK iteration's own work; 1.25 had won on a 5k-vertex torus with SuperLU.
_NCV = 2.0


def weyl_scale(m):
    """``4π / area``: Weyl's estimate of the first non-zero eigenvalue, the problem's unit."""
    return 4.0 * np.pi / float(m.sum())


class _Band:
    """The pairs found around one shift ``σ``, and the count of eigenvalues below ``σ``.

    ``lam`` ascending with ``X`` its columns; ``count`` is exact (inertia). ``radius`` is the
    distance below which every eigenvalue near ``σ`` is certified to be in ``lam`` (if ARPACK
    found them all, which the counts check): ARPACK returns the ``want`` eigenvalues nearest
    ``σ``, so all closer than the farthest one returned, minus a tie tolerance (a multiplet at
    the window's rim may come back in part).
    """

    def __init__(self, sigma, count, lam, X, tie):
        self.sigma, self.count, self.lam, self.X = sigma, count, lam, X
        far = np.abs(lam - sigma).max() if lam.size else 0.0
        self.radius = max(far - tie, 0.0)

    @property
    def up(self):
        return self.sigma + self.radius

    @property
    def low(self):
        return self.sigma - self.radius


class _Factor:
    """``LDLᵀ`` of one ``S − yM``, for one right-hand side or several (columns)."""

    def __init__(self, solver):
        self._s = solver

    def solve(self, b):
        if b.ndim == 1:
            return self._s.solve(b)
        return np.column_stack([self._s.solve(np.ascontiguousarray(c)) for c in b.T])


class _Shifted:
    """``LDLᵀ`` factors of ``S − yM`` for many shifts ``y``, by QDLDL (Stellato et al. 2020,
    the factor of the OSQP solver): no pivoting, so ``L`` unit lower triangular and ``D``
    diagonal with ``P (S − yM) Pᵀ = L D Lᵀ``, and by Sylvester's law of inertia ``D`` has as
    many negative entries as ``S − yM`` has negative eigenvalues: the eigenvalues below ``y``.

    Every shift has the pattern of ``S`` (``M`` is diagonal), so the ordering and elimination
    tree are computed once and each new shift is only a numeric refactorisation (0.034 s
    against 0.093 s for a fresh factor on armadillo). A new factor replaces the previous one:
    the callers use one factor at a time. QDLDL solved 1.5–1.8 times faster than SuperLU with
    diagonal pivoting (the same factorisation, used before: 2.2 against 3.4 ms a solve on
    armadillo, similar fill, 0.68M entries in ``L``) at a similar accuracy (relative residual
    ~1e-10 near the middle of the spectrum; :func:`_polish` refines what that leaves).
    """

    def __init__(self, S, M):
        self.S, self.M = S, M
        n = S.shape[0]
        T = sp.triu(S, format="coo")
        # QDLDL needs every diagonal entry in the pattern, even where S − yM has a zero there.
        i = np.concatenate([T.row, np.arange(n)])
        j = np.concatenate([T.col, np.arange(n)])
        x = np.concatenate([T.data, np.zeros(n)])
        self.T = sp.csc_matrix((x, (i, j)), shape=(n, n))
        self.T.sort_indices()
        cols = np.repeat(np.arange(n), np.diff(self.T.indptr))
        self.diag = np.flatnonzero(self.T.indices == cols)
        self.m = M.diagonal()[self.T.indices[self.diag]]
        self.solver = None

    def factor(self, y):
        """``(factor, count)`` for ``S − yM``, or ``(None, None)`` on a zero pivot."""
        import qdldl

        A = self.T.copy()
        A.data[self.diag] -= y * self.m
        try:
            if self.solver is None:
                self.solver = qdldl.Solver(A, upper=True)
            else:
                self.solver.update(A, upper=True)
        except RuntimeError:  # "not quasi-definite": a zero pivot
            self.solver = None
            return None, None
        d = self.solver.factors()[1]
        if not np.all(np.isfinite(d)) or np.any(d == 0):
            self.solver = None
            return None, None
        return _Factor(self.solver), int(np.count_nonzero(d < 0))


_SHIFTED = {}


def _ldl(S, M, y):
    """A factor of ``S − yM`` for solving, and the number of eigenvalues below ``y``; the
    symbolic analysis is kept for the last pencil seen in this process (:class:`_Shifted`)."""
    sh = _SHIFTED.get("pencil")
    if sh is None or sh.S is not S or sh.M is not M:
        sh = _SHIFTED["pencil"] = _Shifted(S, M)
    return sh.factor(float(y))


def _count_moving(S, M, x):
    """``(x', factor, count)`` at ``x`` nudged upward by a hair if ``x`` is an eigenvalue."""
    for i in range(8):
        y = x + abs(x) * 1e-9 * 10**i if i else x
        lu, count = _ldl(S, M, y)
        if lu is not None:
            return y, lu, count
    raise RuntimeError(f"no countable shift near {x}")


def _tie(sigma, scale):
    return 1e-7 * max(abs(sigma), scale)


def _band(S, M, sigma, want, seed, scale, tol):
    """Shift-invert ARPACK around ``σ`` with the counting factor (see :func:`_ldl`).

    A shift on (or within round-off of) an eigenvalue cannot be counted: it is moved to the
    middle of the widest gap among the values found around it, and the band is solved again.
    """
    n = S.shape[0]
    want = int(min(n - 2, max(want, 4)))
    v0 = np.random.default_rng(seed).standard_normal(n)
    r = np.sqrt(M.diagonal())
    for _ in range(8):
        sigma, lu, count = _count_moving(S, M, sigma)
        # Shift-invert in standard form: with M diagonal, M^½ (S − σM)⁻¹ M^½ is symmetric and
        # its eigenvalues θ give λ = σ + 1/θ, its orthonormal eigenvectors u give the
        # M-orthonormal φ = M^-½ u. ARPACK then needs no products with M nor M-inner products
        # (its generalized mode 3 asked for 2.5 M-products a solve).
        op = spla.LinearOperator(S.shape, matvec=lambda u, lu=lu: r * lu.solve(r * u),
                                 dtype=np.float64)
        theta, U = spla.eigsh(op, want, which="LM", v0=v0, tol=_ARPACK_TOL * tol,
                              ncv=min(n - 1, max(int(_NCV * want) + 1, 20)))
        lam, X = sigma + 1.0 / theta, U / r[:, None]
        lam, X = _polish(S, M, sigma, lu, lam, X, scale, _POLISH * tol)
        tie = _tie(sigma, scale)
        if not np.any(np.abs(lam - sigma) <= tie):
            return _Band(sigma, count, lam, X, tie)
        # Into the wider of the two gaps next to the values on σ.
        on = np.abs(lam - sigma) <= tie
        below, above = lam[lam < sigma - tie], lam[lam > sigma + tie]
        if not above.size:
            # Every value found sits on σ: a multiplet larger than the band (a mesh of many
            # components has one zero eigenvalue each; the ogre scan has 44) hides the gap
            # above it. Ask for more values around the same σ until one lies beyond it.
            want = int(min(n - 2, 2 * want))
            continue
        lo, hi = lam[on].min(), lam[on].max()
        gap_below = lo - below.max() if below.size else 0.0
        gap_above = above.min() - hi if above.size else 0.0
        sigma = lo - 0.5 * gap_below if gap_below > gap_above else hi + 0.5 * gap_above
    raise RuntimeError(f"no shift near {sigma:.6g} away from an eigenvalue")


def _polish(S, M, sigma, lu, lam, X, scale, limit):
    """Refine the pairs whose residual exceeds ``limit``: one block shift-invert step with
    iterative refinement, then Rayleigh–Ritz. Returns all pairs ascending.

    The factor without pivoting that counts the shift (:func:`_ldl`) solves less accurately
    than a pivoted one (relative residual 7e-11 against 1e-14 on armadillo at σ = 886, measured
    with SuperLU's unpivoted factor, the same factorisation as QDLDL's), which
    leaves a few of ARPACK's pairs at residuals up to 1e-10 (the 99th percentile was 7e-11 at
    k = 1000 on armadillo). One step ``Y = (S − σM)⁻¹ M X``, each solve refined once, then
    Rayleigh–Ritz on ``Y``, brings them to ~3e-13 (measured on a band of 55 there), for two
    multi-column solves of just those pairs: cheaper than a second, pivoted factor.
    """
    m = M.diagonal()
    MX = X * m[:, None]
    R = S @ X - MX * lam
    res = np.linalg.norm(R, axis=0) / (
        np.linalg.norm(MX, axis=0) * np.maximum(np.abs(lam), scale))
    bad = res > limit
    if bad.any():
        A = S - sigma * M
        B = MX[:, bad]
        Y = lu.solve(B)
        Y += lu.solve(B - A @ Y)
        Ah = Y.T @ (S @ Y)
        Bh = Y.T @ (Y * m[:, None])
        w, Z = sla.eigh(0.5 * (Ah + Ah.T), 0.5 * (Bh + Bh.T))
        lam, X = lam.copy(), X.copy()
        lam[bad], X[:, bad] = w, Y @ Z
    order = np.argsort(lam, kind="stable")
    return lam[order], X[:, order]


_SHARED = {}


def _init_worker(S, M, single_thread=False):
    _SHARED["S"], _SHARED["M"] = S, M
    if single_thread:
        # Each worker runs one band: two workers with two BLAS threads each oversubscribe the
        # cores, and OpenBLAS's spinning threads then cost 1.8x (k = 200, 5k-vertex torus).
        from threadpoolctl import threadpool_limits

        _SHARED["limits"] = threadpool_limits(limits=1, user_api="blas")


def _band_job(args):
    return _band(_SHARED["S"], _SHARED["M"], *args)


class _Pool:
    """``map`` over bands: in this process, or in worker processes sharing S and M."""

    def __init__(self, S, M, workers):
        self.ex = self.limits = None
        if workers > 1:
            import multiprocessing as mp
            from concurrent.futures import ProcessPoolExecutor

            # fork (Linux) shares S and M with the workers without pickling them and needs no
            # `if __name__ == "__main__"` guard in the caller's script; spawn elsewhere.
            method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
            _init_worker(S, M)
            self.ex = ProcessPoolExecutor(workers, mp_context=mp.get_context(method),
                                          initializer=_init_worker, initargs=(S, M, True))
        else:
            from threadpoolctl import threadpool_limits

            # In this process too the bands run on one BLAS thread (restored on close): ARPACK's
            # BLAS-2 work on two threads took 4-5x the CPU time under load (armadillo, k = 1000).
            _init_worker(S, M)
            self.limits = threadpool_limits(limits=1, user_api="blas")

    def map(self, fn, items):
        return self.ex.map(fn, items) if self.ex is not None else map(fn, items)

    def close(self):
        if self.ex is not None:
            self.ex.shutdown()
        if self.limits is not None:
            self.limits.restore_original_limits()
        _SHARED.clear()


def _top(S, M, k, scale, at_least):
    """A point ``T`` with ``count(T) >= k``, from Weyl's law ``N(x) ≈ x area / 4π``, counted."""
    top = max(at_least * 1.01, scale * (k + 0.5 * math.sqrt(k) + 2))
    for _ in range(60):
        top, _, c_top = _count_moving(S, M, top)
        if c_top >= k:
            return top, c_top
        top *= max(1.1, (k + 2) / c_top) if c_top else 2.0
    raise RuntimeError("could not find an edge with k eigenvalues below it")


def _components(S):
    """Connected components of the pattern of ``S``: the dimension of its null space when each
    component is a connected mesh (``S = −C``)."""
    from scipy.sparse.csgraph import connected_components

    return int(connected_components(S, directed=False)[0])


def _want(density, below, above):
    """Window size for a band reaching ``below`` under and ``above`` over its shift."""
    return int(math.ceil(1.1 * density * (below + above))) + 5


def _split(a, b):
    """Where to cut between neighbouring bands ``a`` (lower shift) and ``b``, or None.

    The cut lies where both windows are certified (``[b.low, a.up]``), in the widest gap
    between the values there, so no multiplet is cut and each value is taken once.
    """
    lo, hi = max(b.low, a.sigma), min(a.up, b.sigma)
    if not lo < hi:
        return None
    v = np.concatenate([a.lam, b.lam])
    v = np.sort(v[(v > lo) & (v < hi)])
    pts = np.concatenate([[lo], v, [hi]])
    j = int(np.argmax(np.diff(pts)))
    return 0.5 * (pts[j] + pts[j + 1])


def _plan(top, c_top, band_size, workers, e0):
    """The shifts and windows of the bands below ``top`` (which holds ``c_top`` eigenvalues)."""
    # A multiple of the workers, so that the last round of bands keeps every worker busy.
    # Equal bands: the first window is one-sided, [0, h] above σ_0 ≈ 0, the others
    # [σ_j − h/2, σ_j + h/2] with σ_j = (j + ½)h, so each holds about h·density pairs
    # (with σ_j = jh the first held half as many and the last 1.5 times: on two workers
    # the wall time was the last band's, 8.0 s against 3.4 s, k = 100 on a 50k torus).
    # Small k: at least three rounds of bands per worker, since a band's cost grows faster
    # than its size (k = 100 on the 50k-vertex dragon: 2 bands of 68 pairs 4.4 s, 6 of 18
    # 3.0 s); large k keeps band_size (k = 1000 on armadillo: 40 a band 15.0 s, 25 17.5 s).
    size = min(band_size, max(12.0, c_top / (3 * workers)))
    B = workers * max(1, round(c_top / (size * workers)))
    h = top / B
    sigmas = [e0, *((j + 0.5) * h for j in range(1, B))]
    windows = [(0.0, h), *((0.5 * h, 0.5 * h) for _ in range(1, B))]
    return sigmas, windows


def _slicing(S, M, m, k, band_size, edges, progress, workers, tol):
    """The ``k`` smallest pairs by spectrum slicing, complete by inertia counts.

    Shifts ``σ_0 < 0 < σ_1 < … < σ_{B−1} < T``. Each shift is factored once; the factor counts
    the eigenvalues below it (inertia) and drives a shift-invert ARPACK call for the values
    nearest it. Between two shifts the values come from the upper part of the lower band's
    window and the lower part of the upper band's, cut in a gap both cover; their number must
    equal the difference of the two counts (and up to ``T``, counted too, for the last band).
    Where it does not, or the windows do not meet, a band is added in between and the check is
    run again: an eigenpair cannot go missing unnoticed.
    """
    scale = weyl_scale(m)
    e0 = -1e-3 * scale  # slightly below 0, never 0 (S is singular)
    forced = sorted(float(x) for x in edges if x > e0) if edges is not None else []
    if edges is None and k + 2 * math.sqrt(k) + 2 <= band_size:
        out = _one_band(S, M, k, e0, scale, tol)
        if out is not None:
            return out
    top, c_top = _top(S, M, k, scale, forced[-1] if forced else 0.0)
    forced = [x for x in forced if x < top]
    density = c_top / top
    if edges is None:
        sigmas, windows = _plan(top, c_top, band_size, workers, e0)
    else:
        sigmas = [e0, *forced]
        half = 0.5 * np.diff(sigmas)
        windows = list(zip([0.0, *half], [*half, top - sigmas[-1]], strict=True))
    jobs = [(s, _want(density, *windows[i]), i, scale, tol) for i, s in enumerate(sigmas)]
    # Weyl's law counts one zero eigenvalue; a pencil of c components has c (the locally constant
    # functions), which the first window must hold beside its share, or it finds only zeros
    # (the ogre scan: 44 components, 40 pairs a band).
    jobs[0] = (e0, jobs[0][1] + _components(S) - 1, *jobs[0][2:])
    pool = _Pool(S, M, workers)
    try:
        with _progress.bar(len(jobs), enabled=progress, desc="eigenbasis bands",
                           unit="band") as bar:
            bands = []
            for band in pool.map(_band_job, jobs):
                bands.append(band)
                bar.update()
    finally:
        pool.close()
    if bands[0].count != 0:
        raise RuntimeError(f"S − σM has {bands[0].count} negative pivots at σ < 0: S is not PSD")
    return _assemble(S, M, k, bands, top, c_top, density, scale, tol, len(jobs))


def _assemble(S, M, k, bands, top, c_top, density, scale, tol, seed):
    """Check the bands' coverage against the counts, add bands where it fails, merge."""
    for _ in range(4 * len(bands) + 8):
        bands.sort(key=lambda b: b.sigma)
        cuts, bad = [], None
        for a, b in zip(bands[:-1], bands[1:], strict=True):
            cut = _split(a, b)
            if cut is None or (
                np.count_nonzero((a.lam >= a.sigma) & (a.lam < cut))
                + np.count_nonzero((b.lam >= cut) & (b.lam < b.sigma))
                != b.count - a.count
            ):
                lo, hi = (a.up, b.low) if cut is None else (a.sigma, b.sigma)
                bad = (0.5 * (lo + hi), max(hi - lo, 0.0), a.sigma, b.sigma)
                break
            cuts.append(cut)
        if bad is None:
            last = bands[-1]
            found = np.count_nonzero((last.lam >= last.sigma) & (last.lam < top))
            if last.up >= top and found == c_top - last.count:
                break
            lo = min(last.up, top)
            bad = (0.5 * (lo + top), top - lo, last.sigma, top)
        x, width, lo, hi = bad
        x = min(max(x, lo + 0.01 * (hi - lo)), hi - 0.01 * (hi - lo))
        seed += 1
        bands.append(_band(S, M, x, _want(density, 0.5 * (hi - lo), 0.5 * (hi - lo)) + 8,
                           seed, scale, tol))
    else:
        raise RuntimeError("spectrum slicing: the bands' values never matched their counts")
    bounds = [bands[0].sigma, *cuts, top]
    inside = [(b.lam >= lo) & (b.lam < hi)
              for b, lo, hi in zip(bands, bounds[:-1], bounds[1:], strict=True)]
    lam = np.concatenate([b.lam[i] for b, i in zip(bands, inside, strict=True)])
    if lam.size != c_top:
        raise RuntimeError(f"spectrum slicing: {lam.size} eigenvalues found, {c_top} counted")
    order = np.argsort(lam, kind="stable")
    slot = np.empty_like(order)
    slot[order] = np.arange(order.size)
    # One copy, straight into the sorted result.
    X = np.empty((bands[0].X.shape[0], k))
    start = 0
    for b, i in zip(bands, inside, strict=True):
        cols = slot[start : start + np.count_nonzero(i)]
        keep = cols < k
        X[:, cols[keep]] = b.X[:, np.flatnonzero(i)[keep]]
        start += cols.size
    return lam[order[:k]], X


def _one_band(S, M, k, e0, scale, tol):
    """Few pairs (``k <= band_size``): one shift below 0, then the count proves completeness.

    ARPACK returns ``k`` plus a margin of pairs nearest ``σ < 0``; the edge goes in the widest
    gap among those from index ``k − 1`` on, and the inertia count below it must equal the
    number found below it. None when it does not (the caller then slices).
    """
    n = S.shape[0]
    band = _band(S, M, e0, max(k, _components(S)) + max(4, k // 10), 0, scale, tol)
    if band.count != 0:
        raise RuntimeError("S − σM has negative pivots at σ < 0: S is not PSD")
    tail = band.lam[k - 1 :]
    if tail.size < 2 or n < 3:
        return None
    j = int(np.argmax(np.diff(tail)))
    top = 0.5 * (tail[j] + tail[j + 1])
    lu, counted = _ldl(S, M, top)
    if lu is None or counted != k + j or top > band.up:
        return None
    return band.lam[:k], band.X[:, :k]


def count_below(S, M, x):
    """Number of eigenvalues of ``S φ = λ M φ`` below ``x`` (raises RuntimeError on one)."""
    lu, count = _Shifted(S, M).factor(float(x))
    if lu is None:
        raise RuntimeError("inertia: a zero pivot (the shift is an eigenvalue)")
    return count


def count_backward_error(S, M, x):
    """The inertia count at ``x`` and how exact its factor is: ``(count, error)``.

    ``error`` is ``‖P L D Lᵀ Pᵀ − (S − xM)‖_F`` for the computed QDLDL factor (the one
    :func:`count_below` counts with): the factor is exact for ``S − xM + E`` with ``‖E‖_F =
    error``, so the count is that of ``S − xM`` whenever ``error`` is below the distance of its
    spectrum from 0, at least ``min_i M_ii · min_j |λ_j − x|`` (Ostrowski). Without pivoting
    nothing bounds ``error`` beforehand; this measures it. Raises RuntimeError on a zero pivot.
    """
    sh = _Shifted(S, M)
    lu, count = sh.factor(float(x))
    if lu is None:
        raise RuntimeError("inertia: a zero pivot (the shift is an eigenvalue)")
    L, d, perm = sh.solver.factors()
    n = S.shape[0]
    unit = (sp.identity(n, format="csc") + L).tocsc()
    P = sp.csc_matrix((np.ones(n), (perm, np.arange(n))), shape=(n, n))
    E = P @ unit @ sp.diags(d) @ unit.T @ P.T - (S - float(x) * M)
    return count, float(spla.norm(E))


def count_certificate(S, M, x):
    """The inertia count at ``x`` with an a-posteriori certificate that needs no eigenvalues.

    The computed QDLDL factor is exact for ``S − xM + E``. Returns a dict: ``count``; ``error``
    = ``‖E‖_F`` as evaluated (:func:`count_backward_error`) and ``error_rounding``, a bound on
    the rounding of that evaluation (``c u ‖|P||L||D||L|ᵀ|P|ᵀ + |S − xM|‖_F``, ``c`` the
    longest inner product plus 2); ``gap`` = ``δ̃``, the smallest ``|eigenvalue|`` of the
    factored matrix ``S − xM + E`` itself, from Lanczos on its inverse with the same factor
    (standard eigenvalues, not the pencil's; relative accuracy 1e-6). Along ``S − xM + tE``,
    ``t`` from 1 to 0, Weyl's inequality keeps every eigenvalue within ``‖E‖_2 <= ‖E‖_F`` of
    its value at ``t = 1``, so none crosses 0 and the count is that of ``S − xM`` whenever
    ``error + error_rounding < δ̃``; ``safety`` is ``δ̃ / (error + error_rounding)``.
    Unlike a margin read off computed eigenvalues, ``δ̃`` cannot be inflated by an eigenvalue
    the solver skipped. Raises RuntimeError on a zero pivot.
    """
    sh = _Shifted(S, M)
    lu, count = sh.factor(float(x))
    if lu is None:
        raise RuntimeError("inertia: a zero pivot (the shift is an eigenvalue)")
    L, d, perm = sh.solver.factors()
    n = S.shape[0]
    unit = (sp.identity(n, format="csc") + L).tocsc()
    # In the factor's ordering: the Frobenius norm does not see the permutation.
    A = (S - float(x) * M).tocsr()[perm][:, perm]
    E = unit @ sp.diags(d) @ unit.T - A
    absu = abs(unit)
    size = absu @ sp.diags(np.abs(d)) @ absu.T + abs(A)
    c = int(np.diff(unit.tocsr().indptr).max()) + 2
    rounding = c * np.finfo(float).eps / 2 * float(spla.norm(size))
    inv = spla.LinearOperator((n, n), matvec=lu.solve, dtype=float)
    top = spla.eigsh(inv, k=1, which="LM", return_eigenvectors=False, tol=1e-6,
                     v0=np.ones(n))
    gap = 1.0 / float(np.max(np.abs(top)))
    error = float(spla.norm(E))
    return {"count": count, "error": error, "error_rounding": rounding, "gap": gap,
            "safety": gap / (error + rounding)}


def planned_shifts(S, M, k, *, band_size=BAND_SIZE, workers=1):
    """The shifts :func:`eigenpairs` factors first for ``k`` pairs: ``σ_0 < 0``, the band
    shifts placed by Weyl's law, and the top ``T`` (ascending). A band added later where a
    count disagrees, and the single band of small ``k``, are not planned and not listed."""
    m = M.diagonal()
    scale = weyl_scale(m)
    e0 = -1e-3 * scale
    try:
        top, c_top = _top(S, M, k, scale, 0.0)
        sigmas, _ = _plan(top, c_top, int(band_size), max(1, int(workers)), e0)
    finally:
        _SHIFTED.clear()
    return np.array([*sigmas, top])


def eigenpairs(S, M, k, *, tol=1e-10, band_size=BAND_SIZE, shifts=None, progress=None,
               workers=1):
    """The ``k`` smallest pairs of ``S φ = λ M φ`` by spectrum slicing (see the module text).

    Parameters
    ----------
    S : (n, n) sparse matrix
        Symmetric positive semi-definite (CSC).
    M : (n, n) sparse matrix
        Diagonal with positive entries.
    k : int
        ``1 <= k < n − 1``.
    tol : float
        The relative residual aimed at (ARPACK converges to ``1e-3 tol``; pairs left above
        ``tol / 10`` are refined once). The caller checks it.
    band_size : int
        Target pairs per band, at most (small ``k`` gets smaller bands, three per worker).
    shifts : sequence of float, optional
        Force the shifts above the first (a shift on an eigenvalue is moved beside it).
    progress : bool or None
        A tqdm bar over the bands; None: when stderr is a terminal or in a notebook.
    workers : int
        Bands solved in this many processes.

    Returns
    -------
    lam : (k,) array, ascending
    X : (n, k) array
        Pairs from different bands are ``M``-orthogonal only up to the residuals over the gap;
        the caller checks (and repairs) ``XᵀMX = I``.
    """
    try:
        return _slicing(S, M, M.diagonal(), k, int(band_size), shifts, progress,
                        max(1, int(workers)), float(tol))
    finally:
        _SHIFTED.clear()
