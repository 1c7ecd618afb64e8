"""Discrete Laplace operators on triangle meshes: uniform, cotangent, mass matrices.

This is the only module that assembles operator matrices; ``curvature``, ``spectral`` and
``smoothing`` call it.

Conventions (the project's, shared with libigl)
-----------------------------------------------
* ``C`` is the cotangent matrix (Pinkall & Polthier 1993): ``C_ij = ½(cot α_ij + cot β_ij)`` for
  an edge ``ij``, ``C_ii = −Σ_j C_ij``. It is symmetric, negative semi-definite, and its rows sum
  to 0. It is the *weak* (integrated) Laplacian: the pointwise one is ``L = M⁻¹ C``, with
  ``L x = −2 H n`` for the vertex positions ``x`` and the outward unit normal ``n``.
* ``M`` is the diagonal (lumped) mass matrix: ``M_ii`` is the area of vertex ``i``, either the
  mixed Voronoi area of Meyer et al. 2003 or a third of the adjacent faces' area (barycentric).
* The uniform ("umbrella") Laplacian is ``L_u = D⁻¹A − I`` (Desbrun et al. 1999; the original
  report's eq. 2).

Against other libraries: ``igl.cotmatrix`` is the same ``C`` (same sign, NSD);
``gpytoolbox.cotangent_laplacian`` returns ``−C`` (positive semi-definite); ``robust_laplacian``
returns a positive semi-definite weak Laplacian built on an intrinsic Delaunay (tufted) cover, so
its weights differ from ``−C`` wherever the mesh is not intrinsically Delaunay, plus a lumped mass.

Speed
-----
The sparsity pattern depends only on the faces. :func:`cotan_pattern` computes it once (one sort
of the ``3m`` corner edges) together with where every edge weight lands in the CSR ``data``
array; each later assembly for new vertex positions is then a few vectorised passes over the
faces and two ``np.bincount`` calls, with no COO → CSR conversion. Cotangents come from dot and
cross products (no trigonometry), and :func:`laplace_beltrami` shares them with the Voronoi mass.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from meshlap.mesh import MeshError

__all__ = [
    "DegenerateFaceWarning",
    "CotanPattern",
    "cotan_pattern",
    "face_cotangents",
    "cotan_matrix",
    "mass_matrix",
    "laplace_beltrami",
    "inverse_mass",
    "uniform_laplacian",
]

#: A face whose double area is at most this times its longest edge squared is treated as having
#: zero area (scale invariant; the sine of its smallest angle is then below ~1e-14).
ZERO_AREA_RTOL = 1e-14

MASS_KINDS = ("voronoi", "barycentric")


class DegenerateFaceWarning(UserWarning):
    """Faces were dropped (zero or non-finite area) or cotangents clamped while assembling."""


# --------------------------------------------------------------------------------------------
# input checks


def _check_faces(F, n, source="mesh"):
    F = np.asarray(F)
    if F.ndim != 2 or F.shape[1] != 3:
        raise MeshError(f"{source}: F has shape {F.shape}, expected (m, 3)")
    if F.size and not np.issubdtype(F.dtype, np.integer):
        raise MeshError(f"{source}: F has dtype {F.dtype}, expected integers")
    F = F.astype(np.int64, copy=False)
    n = int(n)
    if n < 0:
        raise MeshError(f"{source}: n = {n} vertices is negative")
    if F.size and (F.min() < 0 or F.max() >= n):
        raise MeshError(
            f"{source}: face indices span [{F.min()}, {F.max()}], outside [0, {n}) for {n} vertices"
        )
    return F


def _check_vertices(V, source="mesh"):
    V = np.asarray(V, dtype=np.float64)
    if V.ndim != 2 or V.shape[1] != 3:
        raise MeshError(f"{source}: V has shape {V.shape}, expected (n, 3)")
    return V


# --------------------------------------------------------------------------------------------
# sparsity pattern


@dataclass(frozen=True, eq=False)
class CotanPattern:
    """CSR sparsity pattern of ``C`` for fixed faces, and where each edge weight goes in it.

    Built by :func:`cotan_pattern`; pass it as ``pattern=`` to :func:`cotan_matrix`,
    :func:`laplace_beltrami` or :func:`uniform_laplacian` to skip the sort on every rebuild (e.g.
    once per smoothing iteration). All arrays are read-only.

    Attributes
    ----------
    n : int
        Number of vertices (matrix size).
    faces_t : (3, m) int64 array
        The faces, corner-major (``faces_t[k, f] == F[f, k]``); rebuilds gather through it.
    indptr, indices : CSR structure of the (n, n) matrix: every vertex's diagonal entry and both
        ``(i, j)`` and ``(j, i)`` for every edge, columns sorted within each row.
    corner_edge : (3m,) intp array
        ``corner_edge[k*m + f]`` is the edge opposite corner ``k`` of face ``f``, an index into
        ``edge_i``/``edge_j``; ``n_edges`` (one past the last edge) for the degenerate "edge" of a
        face that repeats a vertex index, whose weight is discarded.
    edge_i, edge_j : (e,) int64 arrays
        The unique undirected edges, ``edge_i < edge_j``, sorted.
    upper, lower : (e,) intp arrays
        Position in ``data`` of entry ``(edge_i, edge_j)`` and of ``(edge_j, edge_i)``.
    diag : (n,) intp array
        Position in ``data`` of entry ``(i, i)``.
    """

    n: int
    faces_t: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    corner_edge: np.ndarray
    edge_i: np.ndarray
    edge_j: np.ndarray
    upper: np.ndarray
    lower: np.ndarray
    diag: np.ndarray

    @property
    def n_edges(self):
        return self.edge_i.size

    @property
    def nnz(self):
        return self.indices.size

    def matrix(self, data):
        """A CSR matrix with this pattern and the given ``(nnz,)`` values.

        The index arrays are copied (a few ms at 1M faces) so that in-place scipy operations on
        one matrix, such as ``eliminate_zeros``, cannot corrupt the shared pattern.
        """
        return sp.csr_matrix(
            (data, self.indices.copy(), self.indptr.copy()), shape=(self.n, self.n)
        )


def _readonly(*arrays):
    for a in arrays:
        a.setflags(write=False)


def cotan_pattern(F, n):
    """Sparsity pattern of the cotangent matrix of faces ``F`` on ``n`` vertices.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices; vertices no face uses get a diagonal entry only.

    Returns
    -------
    pattern : CotanPattern
        Frozen; reusable for any vertex positions on the same faces, where
        ``cotan_matrix(V, F, pattern=pattern)`` equals ``cotan_matrix(V, F)`` bit for bit.

    Notes
    -----
    One ``argsort`` of the ``3m`` keys ``min(i,j)·n + max(i,j)`` of the corner edges finds the
    unique edges; the CSR rows are then laid out directly as [entries left of the diagonal,
    diagonal, entries right of it], which keeps the columns sorted without a COO → CSR pass. The
    pattern handles boundaries, non-manifold edges and inconsistent orientation (edges are
    undirected). libigl and gpytoolbox rebuild the pattern on every call.
    """
    F = _check_faces(F, n)
    n = int(n)
    m = F.shape[0]
    Ft = np.ascontiguousarray(F.T)
    # The edge opposite corner k joins corners k+1 and k+2.
    a = Ft[[1, 2, 0]].ravel()
    b = Ft[[2, 0, 1]].ravel()
    lo = np.minimum(a, b)
    hi = np.maximum(a, b)
    key = lo * n + hi
    order = np.argsort(key)
    skey = np.take(key, order)
    first = np.empty(skey.size, dtype=bool)
    first[:1] = True
    np.not_equal(skey[1:], skey[:-1], out=first[1:])
    edge_id = np.cumsum(first) - 1
    at = np.take(order, np.flatnonzero(first))
    edge_i = np.take(lo, at)
    edge_j = np.take(hi, at)
    # A face repeating a vertex index has an "edge" (i, i): it belongs to no edge and would
    # collide with the diagonal, so it goes to a trash bin past the last edge.
    loop = edge_i == edge_j
    if loop.any():
        keep = ~loop
        remap = np.cumsum(keep) - 1
        remap[loop] = keep.sum()
        edge_id = remap[edge_id]
        edge_i = edge_i[keep]
        edge_j = edge_j[keep]
    e = edge_i.size
    corner_edge = np.empty(3 * m, dtype=np.intp)
    corner_edge[order] = edge_id

    n_up = np.bincount(edge_i, minlength=n)  # entries right of the diagonal, per row
    n_lo = np.bincount(edge_j, minlength=n)  # entries left of it
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(n_lo + n_up + 1, out=indptr[1:])
    diag = indptr[:-1] + n_lo
    # Edges are sorted by (i, j): those of row i are contiguous and already in column order.
    up_start = np.zeros(n, dtype=np.int64)
    np.cumsum(n_up[:-1], out=up_start[1:])
    ar = np.arange(e, dtype=np.int64)
    upper = diag[edge_i] + 1 + (ar - up_start[edge_i])
    # Row j's left entries are the edges (i, j) sorted by i: a stable sort of the (i-sorted)
    # edges by j. Transposing a CSR matrix is that counting sort, in O(e + n).
    by_j = sp.csr_matrix((ar + 1, edge_j, np.r_[0, np.cumsum(n_up)]), shape=(n, n)).tocsc()
    lo_order = by_j.data - 1  # edges in (j, i) order
    lo_start = np.zeros(n, dtype=np.int64)
    np.cumsum(n_lo[:-1], out=lo_start[1:])
    lower = np.empty(e, dtype=np.int64)
    jj = edge_j[lo_order]
    lower[lo_order] = indptr[jj] + (ar - lo_start[jj])

    nnz = int(indptr[-1])
    idx_dtype = np.int32 if max(nnz, n) < np.iinfo(np.int32).max else np.int64
    indices = np.empty(nnz, dtype=idx_dtype)
    indices[upper] = edge_j
    indices[lower] = edge_i
    indices[diag] = np.arange(n)
    indptr = indptr.astype(idx_dtype)
    upper = upper.astype(np.intp)
    lower = lower.astype(np.intp)
    diag = diag.astype(np.intp)
    _readonly(Ft, indptr, indices, corner_edge, edge_i, edge_j, upper, lower, diag)
    return CotanPattern(n, Ft, indptr, indices, corner_edge, edge_i, edge_j, upper, lower, diag)


def _use_pattern(pattern, F, n, source="mesh"):
    """The given pattern after checking it fits ``F`` and ``n``, or a new one."""
    if pattern is None:
        return cotan_pattern(F, n)
    if not isinstance(pattern, CotanPattern):
        raise MeshError(f"{source}: pattern is a {type(pattern).__name__}, expected CotanPattern")
    F = np.asarray(F)
    if (
        pattern.n != n
        or F.shape != pattern.faces_t.shape[::-1]
        or not np.array_equal(F.T, pattern.faces_t)
    ):
        raise MeshError(f"{source}: pattern was built for different faces or vertex count")
    return pattern


# --------------------------------------------------------------------------------------------
# per-face geometry


def _face_terms(V, Ft):
    """Cotangents, double areas and squared edge lengths of every face, corner-major.

    Returns ``cot (3, m)``, ``dbl_area (m,)``, ``sq (3, m)`` (squared length of the edge opposite
    each corner) and ``bad (m,) bool`` (faces dropped: zero or non-finite area). Dropped faces get
    cot = 0, dbl_area = 0 and sq = 0, so they contribute to neither C nor M.
    """
    m = Ft.shape[1]
    # Structure of arrays, (xyz, corner, face): every pass below is over contiguous rows. Buffers
    # are reused because at 1M faces each fresh temporary costs as much as the arithmetic.
    P = np.take(np.ascontiguousarray(V.T), Ft, axis=1)
    e = np.empty_like(P)  # e[:, k] is the edge opposite corner k, from corner k+1 to corner k+2
    np.subtract(P[:, 2], P[:, 1], out=e[:, 0])
    np.subtract(P[:, 0], P[:, 2], out=e[:, 1])
    np.subtract(P[:, 1], P[:, 0], out=e[:, 2])
    ee = np.multiply(e, e, out=P)
    sq = np.add(ee[0], ee[1])
    sq += ee[2]
    # The edges leaving corner k are e[k+2] and -e[k+1], so cos(angle k) ∝ -e[k+1]·e[k+2], and
    # since e[0] + e[1] + e[2] = 0 that dot product is (sq[k] - sq[k+1] - sq[k+2]) / 2 (the law
    # of cosines, as libigl). The norm of e[1] x e[2] is the double area, the same at every
    # corner; cot = cos/sin then needs no trigonometry and no square root but the area's.
    dot = sq - 0.5 * sq.sum(axis=0)
    e1, e2 = e[:, 1], e[:, 2]
    c = np.empty((3, m))
    buf = np.empty(m)
    for d in range(3):  # the three components of the cross product
        d1, d2 = (d + 1) % 3, (d + 2) % 3
        np.multiply(e1[d1], e2[d2], out=c[d])
        np.multiply(e1[d2], e2[d1], out=buf)
        c[d] -= buf
    np.multiply(c, c, out=c)
    np.add(c[0], c[1], out=buf)
    buf += c[2]
    dbl_area = np.sqrt(buf)
    tol = np.maximum(sq[0], sq[1], out=c[0])
    np.maximum(tol, sq[2], out=tol)
    tol *= ZERO_AREA_RTOL
    # Written so NaN lands in "bad": a comparison with NaN is False.
    good = dbl_area > tol
    good &= np.isfinite(tol)
    bad = ~good
    inv = np.divide(-1.0, dbl_area, out=c[1], where=good)
    cot = np.multiply(dot, inv, out=dot)
    if bad.any():
        cot[:, bad] = 0.0  # not inv = 0: NaN * 0 is NaN
        dbl_area[bad] = 0.0
        sq[:, bad] = 0.0
    return cot, dbl_area, sq, bad


def _clamped(cot, clamp):
    """``(cot clipped to [-clamp, clamp], how many were clipped)``; ``cot`` itself is untouched."""
    if clamp is None:
        return cot, 0
    clamp = float(clamp)
    if not clamp > 0:
        raise ValueError(f"clamp must be a positive number or None, got {clamp}")
    n_clamped = int(np.count_nonzero(np.abs(cot) > clamp))
    return (np.clip(cot, -clamp, clamp) if n_clamped else cot), n_clamped


def _warn_degenerate(bad, n_clamped, clamp, source="mesh", stacklevel=3):
    n_bad = int(np.count_nonzero(bad))
    parts = []
    if n_bad:
        s = "" if n_bad == 1 else "s"
        parts.append(
            f"{n_bad} zero-area face{s} contribute{'s' if n_bad == 1 else ''} no cotangent weight"
        )
    if n_clamped:
        s = "" if n_clamped == 1 else "s"
        parts.append(f"{n_clamped} cotangent{s} clamped to |cot| <= {clamp:g}")
    if parts:
        warnings.warn(
            DegenerateFaceWarning(f"{source}: " + "; ".join(parts)), stacklevel=stacklevel
        )


def face_cotangents(V, F, clamp=None):
    """Cotangent of the interior angle at every corner of every face.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    clamp : float or None
        If given, cotangents are clipped to ``[-clamp, clamp]`` (pmp-library clamps to 19.1,
        i.e. angles kept in [3°, 177°]).

    Returns
    -------
    cot : (m, 3) float64 array
        ``cot[f, k]`` is the cotangent of the angle at corner ``k`` of face ``f``, computed as
        ``(u·w)/‖u×w‖`` for the two edges leaving that corner (no trigonometry). Zero-area faces
        (double area ≤ 1e-14 × longest edge², or non-finite) get 0 in all three corners, with one
        :class:`DegenerateFaceWarning` giving the count (as does any clamping).

    Notes
    -----
    These are the weights of Pinkall & Polthier 1993 (``C_ij = ½ Σ cot``). libigl's
    ``cotmatrix_entries`` returns ``½ cot`` in the order of the opposite edges; gpytoolbox's
    ``cotangent_weights`` likewise; both give ±inf/NaN for zero-area faces.
    """
    V = _check_vertices(V)
    F = _check_faces(F, len(V))
    cot, _, _, bad = _face_terms(V, np.ascontiguousarray(F.T))
    cot, n_clamped = _clamped(cot, clamp)
    _warn_degenerate(bad, n_clamped, clamp)
    return np.ascontiguousarray(cot.T)


# --------------------------------------------------------------------------------------------
# assembly


def _fill_cotan(pattern, cot):
    """CSR values of C from corner-major cotangents (3, m)."""
    e = pattern.n_edges
    w = 0.5 * np.bincount(pattern.corner_edge, weights=cot.ravel(), minlength=e + 1)[:e]
    data = np.empty(pattern.nnz, dtype=np.float64)
    data[pattern.upper] = w
    data[pattern.lower] = w
    n = pattern.n
    data[pattern.diag] = -(
        np.bincount(pattern.edge_i, weights=w, minlength=n)
        + np.bincount(pattern.edge_j, weights=w, minlength=n)
    )
    return pattern.matrix(data)


def _fill_mass(Ft, n, kind, cot, dbl_area, sq):
    """Diagonal CSR mass matrix from the per-face terms."""
    if kind == "barycentric":
        corner = np.broadcast_to(dbl_area / 6.0, Ft.shape)
    else:
        # Meyer et al. 2003, Fig. 4: inside a non-obtuse triangle the Voronoi area of corner k is
        # (|e_{k+1}|² cot_{k+1} + |e_{k+2}|² cot_{k+2}) / 8; an obtuse triangle gives half its
        # area to the obtuse corner and a quarter to each other one. A right angle is
        # non-obtuse; both rules agree there.
        t = sq * cot
        corner = np.empty_like(cot)
        np.add(t[1], t[2], out=corner[0])
        np.add(t[2], t[0], out=corner[1])
        np.add(t[0], t[1], out=corner[2])
        corner *= 0.125
        obtuse = cot < 0
        any_obtuse = obtuse.any(axis=0)
        if any_obtuse.any():
            quarter = 0.125 * dbl_area
            mixed = np.where(obtuse, 2.0 * quarter, quarter)
            corner = np.where(any_obtuse, mixed, corner)
    area = np.bincount(Ft.ravel(), weights=np.ravel(corner), minlength=n)
    return sp.csr_matrix(
        (area, np.arange(n, dtype=np.int32), np.arange(n + 1, dtype=np.int32)), shape=(n, n)
    )


def _check_kind(kind):
    if kind not in MASS_KINDS:
        raise ValueError(f"mass kind {kind!r} is not one of {', '.join(map(repr, MASS_KINDS))}")


def cotan_matrix(V, F, clamp=None, pattern=None):
    """Cotangent matrix ``C`` (Pinkall & Polthier 1993), the weak Laplace-Beltrami operator.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    clamp : float or None
        Clip every cotangent to ``[-clamp, clamp]`` before summing (pmp-library uses 19.1, i.e.
        angles in [3°, 177°]); None keeps them exact.
    pattern : CotanPattern or None
        From ``cotan_pattern(F, len(V))``: reuse the sparsity pattern (much faster for repeated
        assembly on the same faces); the result is identical.

    Returns
    -------
    C : (n, n) scipy.sparse.csr_matrix, float64
        ``C_ij = ½(cot α_ij + cot β_ij)`` for each edge ``ij`` (one term on a boundary edge),
        ``C_ii = −Σ_j C_ij``. Symmetric, negative semi-definite, rows sum to 0, constants in the
        null space; columns sorted. Every vertex has a (possibly zero) stored diagonal entry.

    Warns
    -----
    DegenerateFaceWarning
        Once, with the counts, if zero-area faces (double area ≤ 1e-14 × longest edge², or
        non-finite) were dropped or cotangents clamped.

    Notes
    -----
    Same matrix and sign as ``igl.cotmatrix`` (NSD); ``gpytoolbox.cotangent_laplacian`` returns
    ``−C`` (PSD); ``robust_laplacian.mesh_laplacian`` returns a PSD intrinsic-Delaunay variant.
    Those three give non-finite entries (libigl, gpytoolbox) or mollify (robust_laplacian) where
    this one drops zero-area faces.
    """
    V = _check_vertices(V)
    pattern = _use_pattern(pattern, F, len(V))
    cot, _, _, bad = _face_terms(V, pattern.faces_t)
    cot, n_clamped = _clamped(cot, clamp)
    _warn_degenerate(bad, n_clamped, clamp)
    return _fill_cotan(pattern, cot)


def mass_matrix(V, F, kind="voronoi"):
    """Diagonal (lumped) mass matrix ``M``: the area of each vertex.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    kind : {"voronoi", "barycentric"}
        "voronoi": the mixed Voronoi area of Meyer, Desbrun, Schröder & Barr 2003 (Voronoi
        region inside non-obtuse triangles; half the area to the obtuse corner and a quarter to
        each other corner of an obtuse triangle). "barycentric": a third of each adjacent face.

    Returns
    -------
    M : (n, n) scipy.sparse.csr_matrix, float64, diagonal
        ``M_ii ≥ 0``; 0 for a vertex no face uses. Both kinds sum to the total surface area.
        Zero-area and non-finite faces contribute nothing.

    Raises
    ------
    ValueError
        If ``kind`` is not one of the two above.

    Notes
    -----
    Matches ``igl.massmatrix`` with ``MASSMATRIX_TYPE_VORONOI`` / ``MASSMATRIX_TYPE_BARYCENTRIC``
    and ``gpytoolbox.massmatrix`` (type "voronoi" / "barycentric"); ``robust_laplacian``'s mass is
    a lumped area of its intrinsic cover.
    """
    _check_kind(kind)
    V = _check_vertices(V)
    F = _check_faces(F, len(V))
    Ft = np.ascontiguousarray(F.T)
    cot, dbl_area, sq, _ = _face_terms(V, Ft)
    return _fill_mass(Ft, len(V), kind, cot, dbl_area, sq)


def laplace_beltrami(V, F, mass="voronoi", clamp=None, pattern=None):
    """Cotangent matrix and mass matrix together, sharing the per-face work.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    mass : {"voronoi", "barycentric"}
        Kind of :func:`mass_matrix`.
    clamp : float or None
        As in :func:`cotan_matrix`; applies to ``C`` only (the mass always uses the exact
        cotangents).
    pattern : CotanPattern or None
        As in :func:`cotan_matrix`.

    Returns
    -------
    C : (n, n) scipy.sparse.csr_matrix
        As :func:`cotan_matrix` (NSD, rows sum to 0).
    M : (n, n) scipy.sparse.csr_matrix
        As :func:`mass_matrix` (diagonal, positive at used vertices).

    Notes
    -----
    The pointwise Laplace-Beltrami operator is ``L = M⁻¹ C`` (use :func:`inverse_mass`), with
    ``L x = −2 H n`` (Meyer et al. 2003; Desbrun et al. 1999 for the implicit flow). Same pair as
    ``igl.cotmatrix`` + ``igl.massmatrix``; gpytoolbox's pair has ``−C``; ``robust_laplacian``
    returns a PSD ``L`` and its own ``M``.
    """
    _check_kind(mass)
    V = _check_vertices(V)
    pattern = _use_pattern(pattern, F, len(V))
    cot, dbl_area, sq, bad = _face_terms(V, pattern.faces_t)
    cot_c, n_clamped = _clamped(cot, clamp)
    _warn_degenerate(bad, n_clamped, clamp)
    C = _fill_cotan(pattern, cot_c)
    M = _fill_mass(pattern.faces_t, len(V), mass, cot, dbl_area, sq)
    return C, M


def inverse_mass(M):
    """Inverse of a diagonal mass matrix, with 0 where the mass is 0.

    Parameters
    ----------
    M : (n, n) scipy sparse matrix, diagonal, ``M_ii ≥ 0``

    Returns
    -------
    Minv : (n, n) scipy.sparse.csr_matrix
        ``1 / M_ii`` on the diagonal, 0 where ``M_ii == 0`` (isolated vertices) — never inf, so
        ``inverse_mass(M) @ C`` stays finite and maps isolated vertices to 0.
    """
    d = np.asarray(M.diagonal(), dtype=np.float64)
    inv = np.divide(1.0, d, out=np.zeros_like(d), where=d != 0)
    n = d.size
    return sp.csr_matrix(
        (inv, np.arange(n, dtype=np.int32), np.arange(n + 1, dtype=np.int32)), shape=(n, n)
    )


def uniform_laplacian(F, n, pattern=None):
    """Uniform ("umbrella") Laplacian ``L_u = D⁻¹A − I``.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.
    pattern : CotanPattern or None
        From ``cotan_pattern(F, n)``, to reuse its sparsity pattern.

    Returns
    -------
    L : (n, n) scipy.sparse.csr_matrix, float64
        ``L_ij = 1/deg(i)`` for each neighbour ``j`` of ``i``, ``L_ii = −1``; rows sum to 0, so
        ``(L x)_i`` is the mean of the neighbours minus ``x_i``. Not symmetric (rows are
        normalised). A vertex no face uses gets an all-zero row.

    Notes
    -----
    Desbrun et al. 1999 ("umbrella" operator); the original report's eq. 2. libigl has no
    direct equivalent (``igl.adjacency_matrix`` gives ``A``); gpytoolbox neither. It has the same
    sign convention as ``C`` (negative diagonal).
    """
    pattern = _use_pattern(pattern, _check_faces(F, n), int(n))
    n = pattern.n
    deg = np.diff(pattern.indptr).astype(np.int64) - 1
    inv_deg = np.divide(1.0, deg, out=np.zeros(n), where=deg > 0)
    rows = np.repeat(np.arange(n), deg + 1)
    data = inv_deg[rows]
    data[pattern.diag] = np.where(deg > 0, -1.0, 0.0)
    return pattern.matrix(data)
