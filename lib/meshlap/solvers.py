"""Sparse linear solves: factor a matrix once, solve many right-hand sides.

The shape of gpytoolbox's ``fixed_dof_solve_precompute``: :func:`factor` does the expensive work
(ordering and numeric factorisation) once and returns a :class:`Factor` whose ``solve`` is then
cheap; implicit smoothing (one factor per step size), shift-invert eigensolvers (one factor per
shift) and the harmonic boundary fill all go through it.

Which solver, measured on this project's 2-core machine (``../shared/FINDINGS.md``): one solve of
``(M − λC) X = M X0`` at 1M faces took 34–77 s with ``scipy.sparse.linalg.spsolve`` (default
COLAMD ordering), 6.7 s to factor plus 0.3 s a solve with ``splu`` using the
``MMD_AT_PLUS_A`` ordering and ``SymmetricMode`` (the choice here for symmetric matrices), and
4.6 s with CHOLMOD (scikit-sparse, the ``fast`` extra) on OpenBLAS, used when installed.

For a well-conditioned SPD system an iteration beats any factor: :func:`pcg`, Jacobi-preconditioned
conjugate gradients on all right-hand sides at once, warm-started, took 0.13 s a column at 1M faces
for ``M − λC`` with λ/h̄² ≈ 2.5 (about 15 iterations), but ~300 iterations at λ/h̄² = 1e4, where
the factor wins. The caller knows the condition number (``smoothing.implicit`` estimates it from
``λ |C_ii| / M_ii``) and picks.

Reusing the symbolic analysis when only the values change (``smoothing.implicit`` with the
operator refreshed: every step's ``M − λC`` has the cotan pattern): SuperLU cannot (scipy's
``splu`` has no refactorisation), and neither can ``cholespy`` (its constructor does the whole
factorisation). MKL PARDISO (``pypardiso``, SPD mode) can: its analysis (phase 11) once, then
numeric factorisation + solve per step. Measured by ``bench/implicit_solvers.py`` on the 1M-face
torus at λ/h̄² = 1e4 under heavy load (load average 10-13, one run): SuperLU 20 s and 36 s for
the first two steps, PARDISO 19 s and 13 s (two MKL threads), ``cholespy`` 83 s and 141 s; at
λ/h̄² = 2.5 CG took 2.3 s and 1.8 s, PARDISO 12 s and 6.5 s. So PARDISO's reuse saves a factor
of ~2-3 from the second direct step on, only where CG does not apply (large λ) and only on
large meshes (on fandisk, 7k vertices, every solver takes 0.02-0.05 s). It is not adopted: the
``mkl`` wheel it needs is ~720 MB installed (the whole report environment is smaller), it runs
on its own thread pool beside OpenBLAS, and its gain was measured once on a loaded machine.
CHOLMOD (scikit-sparse, which does support ``cholesky_inplace`` refactorisation) does not build
against Debian 12's SuiteSparse here.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from meshlap.validation import check_choice

__all__ = ["Factor", "factor", "cholmod_available", "pcg"]

METHODS = ("auto", "splu", "cholmod")


def cholmod_available():
    """True when scikit-sparse's CHOLMOD can be imported (the optional ``fast`` extra)."""
    try:
        import sksparse.cholmod  # noqa: F401
    except ImportError:
        return False
    return True


class Factor:
    """A factorised square sparse matrix ``A``; ``solve(b)`` returns ``A⁻¹ b``.

    Build it with :func:`factor`. ``solve`` takes ``(n,)`` or ``(n, k)`` right-hand sides and
    returns a new float64 array of the same shape.

    Attributes
    ----------
    n : int
        Size of ``A``.
    method : {"splu", "cholmod"}
        The factorisation used.
    """

    def __init__(self, n, method, solve):
        self.n = int(n)
        self.method = method
        self._solve = solve

    def solve(self, b):
        b = np.asarray(b, dtype=np.float64)
        if b.shape[0] != self.n or b.ndim not in (1, 2):
            raise ValueError(f"b: shape {b.shape}, expected ({self.n},) or ({self.n}, k)")
        return np.asarray(self._solve(b), dtype=np.float64).reshape(b.shape)

    def __repr__(self):
        return f"Factor(n={self.n}, method={self.method!r})"


def factor(A, *, symmetric=True, method="auto"):
    """Factor a square sparse matrix once, for many solves.

    Parameters
    ----------
    A : (n, n) scipy sparse matrix
        Non-singular. For ``symmetric=True`` it must be symmetric (e.g. ``M − λC`` or
        ``−C − σM``); CHOLMOD further needs it positive definite.
    symmetric : bool
        Use the symmetric orderings (``MMD_AT_PLUS_A`` with ``SymmetricMode`` in SuperLU), which
        keep the fill-in of a mesh Laplacian several times smaller than the default ordering.
    method : {"auto", "splu", "cholmod"}
        "auto": CHOLMOD when it is installed and ``symmetric``, else SuperLU.

    Returns
    -------
    Factor

    Raises
    ------
    ValueError
        ``A`` not square, a bad ``method``, or ``A`` singular (the message says so).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> f = factor(sp.diags([2.0, 4.0]).tocsc())
    >>> f.solve(np.array([1.0, 1.0])).tolist()
    [0.5, 0.25]
    """
    check_choice("method", method, METHODS)
    A = sp.csc_matrix(A, dtype=np.float64)
    n, m = A.shape
    if n != m:
        raise ValueError(f"A: shape {A.shape}, expected a square matrix")
    use_cholmod = method == "cholmod" or (method == "auto" and symmetric and cholmod_available())
    if use_cholmod:
        from sksparse.cholmod import CholmodNotPositiveDefiniteError, cholesky

        try:
            F = cholesky(A)
        except CholmodNotPositiveDefiniteError:
            raise ValueError("A: not positive definite (CHOLMOD); use method='splu'") from None
        return Factor(n, "cholmod", F)
    options = {"SymmetricMode": True} if symmetric else {}
    try:
        lu = spla.splu(A, permc_spec="MMD_AT_PLUS_A" if symmetric else "COLAMD", options=options)
    except RuntimeError as exc:  # "Factor is exactly singular"
        raise ValueError(f"A: cannot be factored ({exc})") from None
    return Factor(n, "splu", lu.solve)


def pcg(A, B, *, x0=None, rtol=1e-10, maxiter=None):
    """Jacobi-preconditioned conjugate gradients for an SPD ``A``, every column of ``B`` at once.

    Parameters
    ----------
    A : (n, n) scipy sparse matrix
        Symmetric positive definite, positive diagonal.
    B : (n,) or (n, k) array
    x0 : array like B, optional
        Start (e.g. the previous positions, for a smoothing step): zero if not given.
    rtol : float
        Stop when every column's residual ``‖b − Ax‖ ≤ rtol ‖b‖``; the error is then at most
        ``κ(A) · rtol`` relative.
    maxiter : int, optional
        Default ``max(100, 10 √n)``.

    Returns
    -------
    X : float64 array shaped like ``B``
    iterations : int
        CG iterations taken (the slowest column's).

    Raises
    ------
    ValueError
        A non-positive diagonal, or no convergence within ``maxiter`` (one line, with the
        residual reached).

    Notes
    -----
    One ``A @ X`` product a step for all ``k`` columns (CSR streams its indices once for the
    block), each column with its own step lengths; converged columns stop updating. Same
    recurrence as ``scipy.sparse.linalg.cg`` with ``M = diag(A)⁻¹``, which takes one column a call.

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> A = sp.diags([[-1.0] * 3, [4.0] * 4, [-1.0] * 3], [-1, 0, 1]).tocsr()
    >>> X, its = pcg(A, np.ones(4))
    >>> bool(np.allclose(A @ X, 1.0))
    True
    """
    A = sp.csr_matrix(A, dtype=np.float64)
    B = np.asarray(B, dtype=np.float64)
    n = A.shape[0]
    if A.shape != (n, n) or B.shape[0] != n or B.ndim not in (1, 2):
        raise ValueError(f"B: shape {B.shape} does not fit A of shape {A.shape}")
    one = B.ndim == 1
    B2 = B.reshape(n, -1)
    d = A.diagonal()
    if not np.all(d > 0):
        raise ValueError("A: the Jacobi preconditioner needs a positive diagonal")
    dinv = (1.0 / d)[:, None]
    X = np.zeros_like(B2) if x0 is None else np.array(x0, dtype=np.float64).reshape(B2.shape)
    maxiter = int(maxiter) if maxiter is not None else max(100, int(10 * np.sqrt(n)))
    def colnorm(Y):
        return np.sqrt(np.einsum("ij,ij->j", Y, Y))

    bnorm = colnorm(B2)
    scale = np.where(bnorm > 0, bnorm, 1.0)
    goal = rtol * scale
    R = B2 - A @ X
    Z = dinv * R
    Pd = Z.copy()
    rz = np.einsum("ij,ij->j", R, Z)
    active = colnorm(R) > goal
    it = 0
    # Whole-block updates with the step lengths of converged columns set to 0 (no fancy
    # indexing of the (n, k) arrays, which would copy them every iteration).
    while active.any():
        if it >= maxiter:
            worst = float(np.max(colnorm(R) / scale))
            raise ValueError(
                f"A: CG did not converge in {maxiter} iterations (relative residual {worst:.1e})"
            )
        it += 1
        AP = A @ Pd
        pap = np.einsum("ij,ij->j", Pd, AP)
        alpha = np.divide(rz, pap, out=np.zeros_like(rz), where=active & (pap != 0))
        X += alpha * Pd
        R -= alpha * AP
        np.multiply(dinv, R, out=Z)
        rz_new = np.einsum("ij,ij->j", R, Z)
        beta = np.divide(rz_new, rz, out=np.zeros_like(rz), where=active & (rz != 0))
        Pd *= beta
        Pd += Z
        rz = np.where(active, rz_new, rz)
        active &= colnorm(R) > goal
    return (X[:, 0] if one else X), it
