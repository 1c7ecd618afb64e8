"""meshlap.slicing: spectrum slicing, complete by inertia counts, on small meshes whose full
spectrum a dense solver gives independently."""

import numpy as np
import scipy.linalg as sla
from meshlap import operators, shapes, slicing


def _pencil(V, F):
    C, M = operators.laplace_beltrami(V, F)
    return (-C).tocsc(), M.tocsc()


def _pairs(V, F, k):
    S, M = _pencil(V, F)
    return slicing.eigenpairs(S, M, k, band_size=12)


def _agrees_with_dense(V, F, lam, X, k):
    S, M = _pencil(V, F)
    w = sla.eigh(S.toarray(), M.toarray(), eigvals_only=True)
    np.testing.assert_allclose(lam, w[:k], rtol=1e-9, atol=1e-9)
    m = M.diagonal()
    R = S @ X - (X * m[:, None]) * lam
    assert np.linalg.norm(R, axis=0).max() < 1e-8 * max(1.0, w[k])


def test_count_below_equals_the_dense_count():
    V, F = shapes.bumpy_cube(subdivisions=3)
    S, M = _pencil(V, F)
    w = sla.eigh(S.toarray(), M.toarray(), eigvals_only=True)
    gaps = np.flatnonzero(np.diff(w) > 1e-3 * w[-1])  # between distinct eigenvalues (the cube's
    # symmetry makes multiplets)
    for x in (-1e-3, *(0.5 * (w[j] + w[j + 1]) for j in gaps[[2, 10, 30]])):
        assert slicing.count_below(S, M, x) == np.count_nonzero(w < x)


def test_slices_agree_with_dense():
    V, F = shapes.bumpy_cube(subdivisions=3)
    lam, X = _pairs(V, F, 60)
    _agrees_with_dense(V, F, lam, X, 60)


def test_windows_too_small_to_meet_are_filled_by_added_bands(monkeypatch):
    """Windows that leave gaps between the shifts: the coverage check adds bands until every
    interval holds as many values as the counts say."""
    V, F = shapes.bumpy_cube(subdivisions=3)
    k = 60
    monkeypatch.setattr(slicing, "_want", lambda density, below, above: 4)
    lam, Phi = _pairs(V, F, k)
    _agrees_with_dense(V, F, lam, Phi, k)


def test_an_eigenpair_a_band_dropped_is_noticed_and_recovered(monkeypatch):
    """A band that silently loses a pair (as a misconverged Krylov run could): the counts
    disagree with what was found, a band is added there, and the pair is found again."""
    V, F = shapes.bumpy_cube(subdivisions=3)
    k = 60
    real = slicing._band
    calls = []

    def counted(S, M, sigma, *args):
        calls.append(sigma)
        return real(S, M, sigma, *args)

    monkeypatch.setattr(slicing, "_band", counted)
    _pairs(V, F, k)
    plain = len(calls)
    calls.clear()

    def lossy(S, M, sigma, *args):
        band = counted(S, M, sigma, *args)
        if len(calls) == 3:  # the third band loses the pair nearest its shift
            j = int(np.argmin(np.abs(band.lam - band.sigma)))
            keep = np.arange(band.lam.size) != j
            band.lam, band.X = band.lam[keep], band.X[:, keep]
        return band

    monkeypatch.setattr(slicing, "_band", lossy)
    lam, Phi = _pairs(V, F, k)
    assert len(calls) > plain  # the loss was noticed and a band added
    _agrees_with_dense(V, F, lam, Phi, k)


def test_refactored_shifts_count_like_fresh_factors_and_a_zero_diagonal_is_allowed():
    """The LDLᵀ of S − yM keeps its symbolic analysis from shift to shift; each count must
    equal a fresh factor's and the dense count, also where S has a zero on its diagonal (QDLDL
    needs the diagonal in the pattern, which the pencil adds)."""
    import scipy.sparse as sp
    import scipy.sparse.linalg  # noqa: F401  (sp.linalg.norm)

    V, F = shapes.bumpy_cube(subdivisions=2)
    S, M = _pencil(V, F)
    w = sla.eigh(S.toarray(), M.toarray(), eigvals_only=True)
    shifts = [0.5 * (w[j] + w[j + 1]) for j in np.flatnonzero(np.diff(w) > 1e-6 * w[-1])[::7]]
    for y in shifts:
        lu, count = slicing._ldl(S, M, y)
        assert count == slicing.count_below(S, M, y) == np.count_nonzero(w < y)
        b = np.linspace(1.0, 2.0, S.shape[0])
        x = lu.solve(b)
        A = S - y * M
        assert np.linalg.norm(A @ x - b) < 1e-10 * sp.linalg.norm(A) * np.linalg.norm(x)
    slicing._SHIFTED.clear()
    Z = sp.csc_matrix(np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 2.0]]))
    I3 = sp.identity(3, format="csc")
    assert [slicing.count_below(Z, I3, y) for y in (-1.5, -0.5, 1.5, 2.5)] == [0, 1, 2, 3]


def test_the_count_is_proved_by_its_backward_error():
    """The factor's backward error is far below the margin that would let a count go wrong."""
    V, F = shapes.bumpy_cube(subdivisions=3)
    S, M = _pencil(V, F)
    w = sla.eigh(S.toarray(), M.toarray(), eigvals_only=True)
    m = M.diagonal()
    gaps = np.flatnonzero(np.diff(w) > 1e-3 * w[-1])  # between distinct eigenvalues (multiplets)
    for j in gaps[[1, 20, 60]]:
        x = 0.5 * (w[j] + w[j + 1])
        count, error = slicing.count_backward_error(S, M, x)
        assert count == slicing.count_below(S, M, x) == np.count_nonzero(w < x)
        margin = m.min() * np.abs(w - x).min()  # Ostrowski: S − xM has no eigenvalue closer to 0
        assert 0 < error < 1e-6 * margin
        assert error < 1e-12 * np.linalg.norm((S - x * M).toarray())  # round-off, not a bound


def _components_mesh(c):
    """``c`` icospheres of distinct radii side by side: ``c`` zero eigenvalues (one constant
    function each), the other values distinct across spheres."""
    V0, F0 = shapes.sphere(subdivisions=1)
    V = np.concatenate([V0 * (0.2 + 0.01 * i) + [3.0 * i, 0.0, 0.0] for i in range(c)])
    F = np.concatenate([F0 + i * len(V0) for i in range(c)])
    return V, F


def test_more_components_than_a_band_holds():
    """A band of 12 pairs, 30 components: the first window is widened to hold every zero
    eigenvalue (the ogre scan has 44 components against bands of 40; before, slicing raised
    "no shift near … away from an eigenvalue")."""
    V, F = _components_mesh(30)
    S, M = _pencil(V, F)
    assert slicing._components(S) == 30
    for k in (20, 45):  # fewer pairs than zeros (one band) and more (slicing)
        lam, X = _pairs(V, F, k)
        _agrees_with_dense(V, F, lam, X, k)
    assert np.count_nonzero(np.abs(lam) < 1e-8) == 30


def test_the_count_certificate_needs_no_eigenvalues():
    # δ̃ must be the smallest |eigenvalue| of S − xM itself (standard, not the pencil's), up to
    # ‖E‖; a shift close to an eigenvalue makes it small, and the certificate must still hold.
    V, F = shapes.bumpy_cube(subdivisions=3)
    S, M = _pencil(V, F)
    w = sla.eigh(S.toarray(), M.toarray(), eigvals_only=True)
    gaps = np.flatnonzero(np.diff(w) > 1e-3 * w[-1])  # between distinct eigenvalues (multiplets)
    j = gaps[12]
    for x in (0.5 * (w[j] + w[j + 1]), w[j] + 1e-4 * (w[j + 1] - w[j])):
        r = slicing.count_certificate(S, M, x)
        direct = np.abs(np.linalg.eigvalsh((S - x * M).toarray())).min()
        assert r["count"] == np.count_nonzero(w < x)
        assert abs(r["gap"] - direct) <= 1e-5 * direct + r["error"]
        assert 0 < r["error"] < r["error_rounding"] < r["gap"]
        assert r["safety"] == r["gap"] / (r["error"] + r["error_rounding"]) > 1


def test_planned_shifts_are_the_shifts_eigenpairs_factors(monkeypatch):
    V, F = shapes.bumpy_cube(subdivisions=3)
    S, M = _pencil(V, F)
    seen = []
    real = slicing._band

    def spy(S_, M_, sigma, *args):
        seen.append(sigma)
        return real(S_, M_, sigma, *args)

    monkeypatch.setattr(slicing, "_band", spy)
    slicing.eigenpairs(S, M, 60, band_size=12)
    planned = slicing.planned_shifts(S, M, 60, band_size=12)
    assert np.all(np.diff(planned) > 0) and planned[0] < 0
    np.testing.assert_allclose(sorted(seen)[: len(planned) - 1], planned[:-1], rtol=1e-8)
    assert slicing.count_below(S, M, planned[-1]) >= 60
