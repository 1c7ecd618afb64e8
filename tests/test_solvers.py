"""Tests for meshlap.solvers: one factor, many solves, against a dense solve."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from meshlap import operators, shapes
from meshlap.solvers import cholmod_available, factor


def _system(lam=1e-2):
    V, F = shapes.torus(nu=24, nv=12)
    C, M = operators.laplace_beltrami(V, F)
    return (M - lam * C).tocsc(), M @ V


@pytest.mark.parametrize("symmetric", [True, False])
def test_solve_matches_dense(symmetric):
    A, B = _system()
    f = factor(A, symmetric=symmetric, method="splu")
    X = f.solve(B)
    np.testing.assert_allclose(X, np.linalg.solve(A.toarray(), B), rtol=1e-10, atol=1e-12)
    # one column alone as in the block (atol: the torus has coordinates that are 0 up to 1e-16)
    np.testing.assert_allclose(f.solve(B[:, 0]), X[:, 0], rtol=1e-12, atol=1e-14)
    assert f.method == "splu" and f.n == A.shape[0]


def test_auto_uses_cholmod_only_when_installed():
    A, B = _system()
    f = factor(A)
    assert f.method == ("cholmod" if cholmod_available() else "splu")
    np.testing.assert_allclose(A @ f.solve(B), B, rtol=1e-9, atol=1e-12)


def test_bad_input_is_a_one_line_value_error():
    with pytest.raises(ValueError, match="^A: shape"):
        factor(sp.eye(3, 4))
    with pytest.raises(ValueError, match="^A: cannot be factored"):
        factor(sp.csc_matrix((3, 3)), method="splu")
    with pytest.raises(ValueError, match="^method: 'lu'"):
        factor(sp.eye(3), method="lu")
    f = factor(sp.eye(3).tocsc(), method="splu")
    with pytest.raises(ValueError, match=r"^b: shape \(4,\)"):
        f.solve(np.ones(4))


def test_pcg_matches_the_factor_on_every_column():
    from meshlap.solvers import pcg

    A, B = _system(lam=5e-2)
    exact = factor(A, method="splu").solve(B)
    X, its = pcg(A, B, x0=B / A.diagonal()[:, None], rtol=1e-12)
    np.testing.assert_allclose(X, exact, rtol=0, atol=1e-10 * np.abs(exact).max())
    assert 1 <= its < A.shape[0]
    x1, _ = pcg(A, B[:, 1], rtol=1e-12)  # one column, from zero
    np.testing.assert_allclose(x1, exact[:, 1], rtol=0, atol=1e-10 * np.abs(exact).max())


def test_pcg_warm_start_at_the_solution_takes_no_step():
    from meshlap.solvers import pcg

    A, B = _system()
    exact = factor(A, method="splu").solve(B)
    X, its = pcg(A, B, x0=exact, rtol=1e-8)
    assert its == 0 and np.array_equal(X, exact)


def test_pcg_errors_are_one_line():
    from meshlap.solvers import pcg

    A, B = _system(lam=10.0)
    with pytest.raises(ValueError, match="^A: CG did not converge in 2 iterations"):
        pcg(A, B, maxiter=2, rtol=1e-14)
    with pytest.raises(ValueError, match="^A: the Jacobi preconditioner"):
        pcg(-A, B)
    with pytest.raises(ValueError, match="^B: shape"):
        pcg(A, B[:3])
