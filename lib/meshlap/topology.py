"""Combinatorics of a triangle mesh: edges, edge–face maps, boundaries, adjacency, fans, χ.

Faces only, never positions: every function takes ``F`` (m, 3) int64 (and the vertex count ``n``
where the answer is per vertex). Corner ``k`` of face ``f`` is vertex ``F[f, k]``; the edge
opposite it joins ``F[f, (k+1)%3]`` and ``F[f, (k+2)%3]``. Everything is vectorised: one integer
key per undirected edge, ``min(i, j)·n + max(i, j)`` (:func:`edge_keys`), and sorts over those
keys instead of row sorts.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from meshlap._arrays import memo_by_content
from meshlap.errors import MeshError, plural
from meshlap.validation import check_count, check_faces

__all__ = [
    "closed_and_wound",
    "manifold_edge_faces",
    "halfedges",
    "edge_keys",
    "edges",
    "face_edges",
    "edge_faces",
    "face_adjacency",
    "boundary_edges",
    "boundary_vertices",
    "interior_mask",
    "used_vertices",
    "adjacency_matrix",
    "sort_edge_pairs",
    "euler_characteristic",
    "vertex_fan_counts",
    "boundary_loop_count",
    "unique_row_count",
    "winding_conflicts",
    "orient_faces",
]


def _faces(F):
    """Checked faces, for the queries that take no vertex count."""
    return check_faces(F, None)


def _faces_on(F, n):
    """Checked faces on ``n`` vertices (``n`` a vertex count, never None)."""
    return check_faces(F, check_count(n))


def halfedges(F):
    """Directed edges of every face, in face order.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    H : (3m, 2) int64 array
        Row ``k*m + f`` is the edge opposite corner ``k`` of face ``f``:
        ``(F[f, (k+1)%3], F[f, (k+2)%3])``.
    """
    F = _faces(F)
    return np.concatenate([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]], axis=0)


def edge_keys(a, b, n):
    """One int64 key per undirected edge ``(a, b)``: ``min(a, b)·n + max(a, b)``.

    Sorting keys instead of rows is several times faster than ``np.unique(axis=0)`` and gives the
    same lexicographic order. ``n`` must exceed every index (``n² < 2⁶³``: n up to 3·10⁹).

    Parameters
    ----------
    a, b : int arrays of the same shape
    n : int

    Returns
    -------
    keys : int64 array, the shape of ``a``
    """
    a = np.asarray(a, dtype=np.int64)
    b = np.asarray(b, dtype=np.int64)
    key = np.minimum(a, b)
    key *= n
    key += np.maximum(a, b)
    return key


def edges(F, *, return_counts=False):
    """Unique undirected edges.

    Parameters
    ----------
    F : (m, 3) int array
    return_counts : bool
        Also return how many faces use each edge (1 on a boundary, 2 inside a manifold,
        more at a non-manifold edge).

    Returns
    -------
    E : (e, 2) int64 array
        Each edge once, as ``(i, j)`` with ``i < j``, sorted lexicographically.
    counts : (e,) int64 array, only if ``return_counts``

    Examples
    --------
    >>> edges([[0, 1, 2], [0, 2, 3]]).tolist()
    [[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]]
    """
    F = _faces(F)
    n = _key_base(F)
    key = edge_keys(F, np.roll(F, -1, axis=1), n).ravel()
    key.sort()
    start = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    unique = key[start]
    E = np.stack([unique // n, unique % n], axis=1)
    if not return_counts:
        return E
    counts = np.diff(np.append(start, key.size))
    return E, counts.astype(np.int64)


#: Largest vertex count whose edge keys n² fit in int64.
_MAX_KEY_BASE = 3_037_000_499


def _key_base(F):
    """``max(F) + 1``, the base of the edge keys, refused when its square overflows int64."""
    n = int(F.max()) + 1
    if n > _MAX_KEY_BASE:
        raise MeshError(f"F: face index {n - 1} too large (edge keys need indices below "
                        f"{_MAX_KEY_BASE})")
    return n


def face_edges(F):
    """The unique edges, and for each face side the edge it lies on.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    E : (e, 2) int64 array
        The unique edges, exactly as :func:`edges` returns them (``i < j``, sorted).
    FE : (m, 3) int64 array
        ``FE[f, k]`` is the row of ``E`` holding the edge opposite corner ``k`` of face ``f``
        (joining ``F[f, (k+1)%3]`` and ``F[f, (k+2)%3]``).

    Examples
    --------
    >>> E, FE = face_edges([[0, 1, 2], [0, 2, 3]])
    >>> E[FE[1]].tolist()  # face 1's sides, opposite its corners 0, 2, 3
    [[2, 3], [0, 3], [0, 2]]
    """
    F = _faces(F)
    m, n = len(F), _key_base(F)
    H = halfedges(F)
    unique, inverse = np.unique(edge_keys(H[:, 0], H[:, 1], n), return_inverse=True)
    E = np.stack([unique // n, unique % n], axis=1)
    return E, inverse.reshape(3, m).T.copy()


def edge_faces(F):
    """The one or two faces on each unique edge: the edge–face map of a manifold mesh.

    Parameters
    ----------
    F : (m, 3) int array
        No edge may be used by more than two faces (use :func:`face_adjacency`, which has no
        such limit, on a non-manifold mesh).

    Returns
    -------
    E : (e, 2) int64 array
        The unique edges, as :func:`edges` returns them.
    EF : (e, 2) int64 array
        The faces on edge ``E[i]``, the smaller index first; ``EF[i, 1] == -1`` when the edge
        is on the boundary (one face).

    Raises
    ------
    MeshError
        An edge with more than two faces.

    Examples
    --------
    >>> E, EF = edge_faces([[0, 1, 2], [0, 2, 3]])
    >>> E.tolist(), EF.tolist()
    ([[0, 1], [0, 2], [0, 3], [1, 2], [2, 3]], [[0, -1], [0, 1], [1, -1], [0, -1], [1, -1]])
    """
    E, FE = face_edges(F)
    side_edge = FE.ravel()  # side s = 3f + k lies on edge side_edge[s], in face s // 3
    order = np.argsort(side_edge, kind="stable")  # by edge, then by face
    counts = np.bincount(side_edge, minlength=len(E))
    if counts.max() > 2:
        bad = int((counts > 2).sum())
        first = E[int(np.argmax(counts > 2))].tolist()
        raise MeshError(
            f"F: {plural(bad, 'edge')} used by more than two faces (first: {first}); "
            "edge_faces needs a manifold mesh, face_adjacency takes any"
        )
    start = np.concatenate(([0], np.cumsum(counts)[:-1]))
    face = order // 3
    EF = np.full((len(E), 2), -1, dtype=np.int64)
    EF[:, 0] = face[start]
    two = counts == 2
    EF[two, 1] = face[start[two] + 1]
    return E, EF


def face_adjacency(F):
    """Faces that share an edge, as a symmetric CSR matrix (the dual graph of the mesh).

    ``A[f, g] = 1`` when faces ``f != g`` share at least one edge, else 0 (faces that touch at a
    vertex only are not adjacent). Any mesh is accepted: on an edge with ``k > 2`` faces all
    ``k`` are mutually adjacent. Built as ``Bᵀ B`` of the edge–face incidence ``B`` (e × m),
    with the diagonal removed.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    A : (m, m) scipy.sparse.csr_matrix, float64, sorted indices

    Examples
    --------
    >>> A = face_adjacency([[0, 1, 2], [0, 2, 3], [4, 5, 6]])
    >>> A.toarray().astype(int).tolist()
    [[0, 1, 0], [1, 0, 0], [0, 0, 0]]
    """
    E, FE = face_edges(F)
    m = len(FE)
    B = sp.csr_matrix(
        (np.ones(3 * m), (FE.ravel(), np.repeat(np.arange(m), 3))), shape=(len(E), m)
    )
    B.data[:] = 1.0  # a face with a repeated vertex lies twice on one edge: count it once
    A = (B.T @ B).tocsr()
    A.setdiag(0.0)
    A.eliminate_zeros()
    A.data[:] = 1.0
    A.sort_indices()
    return A


def unique_row_count(A):
    """Number of distinct rows of a non-negative int array with 2 or 3 columns."""
    A = np.asarray(A, dtype=np.int64)
    n = int(A.max()) + 1 if A.size else 1
    if n ** A.shape[1] >= 2**63:  # keys would overflow int64: fall back to the slow row sort
        return np.unique(A, axis=0).shape[0]
    keys = np.zeros(len(A), dtype=np.int64)
    for col in A.T:  # 2 or 3 columns
        keys = keys * n + col
    return np.unique(keys).size


def boundary_edges(F):
    """Edges used by exactly one face, as an ``(b, 2)`` int64 array (``i < j``)."""
    E, counts = edges(F, return_counts=True)
    return E[counts == 1]


def boundary_vertices(F, n):
    """Boolean ``(n,)`` mask of the vertices on a boundary edge (``n``: number of vertices)."""
    F = _faces_on(F, n)
    mask = np.zeros(n, dtype=bool)
    mask[boundary_edges(F).ravel()] = True
    return mask


def used_vertices(F, n):
    """Boolean mask of the vertices that some face uses (the others are isolated)."""
    F = _faces_on(F, n)
    return np.bincount(F.ravel(), minlength=n) > 0


def interior_mask(F, n):
    """Vertices that some face uses and that lie on no boundary edge.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.

    Returns
    -------
    mask : (n,) bool array
        False on boundary vertices and on isolated vertices (those no face uses).
    """
    mask = used_vertices(F, n)
    mask[boundary_edges(F).ravel()] = False
    return mask


def _index_dtype(maxval):
    """The smallest scipy index dtype that holds ``maxval``."""
    return np.int32 if maxval < np.iinfo(np.int32).max else np.int64


def sort_edge_pairs(lo, hi, n):
    """Sort the pairs ``(lo[c], hi[c])`` lexicographically in O(c + n), without comparing keys.

    Parameters
    ----------
    lo, hi : (c,) int arrays
        Vertex indices in ``[0, n)`` (usually ``lo <= hi``: undirected corner edges).
    n : int
        Number of vertices.

    Returns
    -------
    order : (c,) int array
        The pairs in sorted order (ties in arbitrary order).
    col : (c,) int array
        ``hi[order]``.
    row_start : (r,) int array
        Where each group of equal ``lo`` starts in ``order``, ascending (one per distinct ``lo``).

    Notes
    -----
    A counting sort by ``lo`` (scipy's CSR → CSC transpose of the one-entry-per-row matrix), then
    each short group (about six pairs on a mesh) sorted by ``hi`` in place (``sort_indices``),
    as Eigen's ``setFromTriplets`` does for libigl. At 1M faces (3M pairs) this is 2× faster than
    one ``argsort`` of the int64 keys :func:`edge_keys` on a regular torus, and on a mesh whose
    faces come in random order, where ``argsort`` takes twice as long again (0.4 s).
    """
    c = lo.size
    dt = _index_dtype(max(c, n) + 1)
    by_lo = sp.csr_matrix(
        (np.arange(c, dtype=dt), np.asarray(lo).astype(dt, copy=False),
         np.arange(c + 1, dtype=dt)),
        shape=(c, n),
    ).tocsc()
    order = by_lo.data
    rows = sp.csr_matrix(
        (order, np.asarray(hi).take(order).astype(dt, copy=False), by_lo.indptr), shape=(n, n)
    )
    rows.sort_indices()
    starts = rows.indptr[:-1]
    return rows.data, rows.indices, starts[np.diff(rows.indptr) > 0]


def adjacency_matrix(F, n):
    """Symmetric vertex adjacency as a CSR matrix with ones where two vertices share an edge.

    Parameters
    ----------
    F : (m, 3) int array
    n : int

    Returns
    -------
    A : (n, n) scipy.sparse.csr_matrix, float64
    """
    F = _faces_on(F, n)
    # corner-major and in the index dtype scipy will use: every later pass moves half the bytes
    Ft = F.T.astype(_index_dtype(max(3 * len(F), n) + 1))
    a, b = Ft[[1, 2, 0]].ravel(), Ft[[2, 0, 1]].ravel()
    lo = np.minimum(a, b)
    hi = np.maximum(a, b, out=a)
    order, col, row_start = sort_edge_pairs(lo, hi, n)
    first = np.empty(col.size, dtype=bool)
    first[:1] = True
    np.not_equal(col[1:], col[:-1], out=first[1:])
    first[row_start] = True
    at = np.flatnonzero(first)
    i = lo.take(order.take(at)).astype(np.intp)
    j = col.take(at)
    keep = i != j  # a face repeating an index has no edge there
    i, j = i[keep], j[keep]
    # the strict upper triangle, rows sorted and columns sorted within them: CSR as it stands;
    # its transpose (a counting sort) is the lower one, and the sum of the two stays sorted
    dt = _index_dtype(max(i.size, n) + 1)
    indptr = np.zeros(n + 1, dtype=dt)
    np.cumsum(np.bincount(i, minlength=n), out=indptr[1:])
    U = sp.csr_matrix((np.ones(i.size), j.astype(dt), indptr), shape=(n, n))
    A = (U + U.T.tocsr()).tocsr()
    A.sort_indices()
    return A


def euler_characteristic(F):
    """``V − E + F``, counting only the vertices that some face uses.

    Examples
    --------
    >>> from meshlap.shapes import sphere
    >>> euler_characteristic(sphere(subdivisions=1)[1])
    2
    """
    F = _faces(F)
    used = np.unique(F).size
    return int(used - len(edges(F)) + len(F))


def boundary_loop_count(F):
    """Connected components of the boundary-edge graph (one per hole of a manifold boundary)."""
    B = boundary_edges(F)
    if not len(B):
        return 0
    bverts, bidx = np.unique(B, return_inverse=True)
    bidx = bidx.reshape(B.shape)
    k = len(bverts)
    graph = sp.coo_matrix((np.ones(len(B)), (bidx[:, 0], bidx[:, 1])), shape=(k, k))
    return int(connected_components(graph, directed=False)[0])


def vertex_fan_counts(F, n):
    """Number of face fans (edge-connected groups of incident faces) around each vertex.

    A manifold vertex has exactly one fan (a disk, or a half disk on the boundary); a pinched
    (non-manifold) vertex, where two cones or sheets touch at a point, has more; an unreferenced
    vertex has none. Corners ``(face, k)`` are the graph's nodes; two corners at the same vertex
    ``v`` are linked when their faces share an edge ``(v, w)`` (through a bipartite graph of corners
    and "edge at ``v``" keys, so edges with more than two faces link all of them); the fans are
    the connected components, found with ``scipy.sparse.csgraph``.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.

    Returns
    -------
    fans : (n,) int64 array
    """
    F = _faces_on(F, n)
    m = len(F)
    corner_v = F.T.ravel()  # corner c = k*m + f sits at vertex F[f, k]
    corners = np.arange(3 * m)
    # Each corner touches two edges at its vertex: to the next and to the previous corner's vertex.
    w_next = np.roll(F, -1, axis=1).T.ravel()
    w_prev = np.roll(F, -2, axis=1).T.ravel()
    keys = np.concatenate([corner_v * n + w_next, corner_v * n + w_prev])
    _, key_id = np.unique(keys, return_inverse=True)
    n_keys = int(key_id.max()) + 1 if key_id.size else 0
    graph = sp.coo_matrix(
        (np.ones(keys.size), (np.tile(corners, 2), 3 * m + key_id.ravel())),
        shape=(3 * m + n_keys, 3 * m + n_keys),
    ).tocsr()
    _, labels = connected_components(graph, directed=False)
    fan_vertex = np.zeros(labels.max() + 1 if labels.size else 0, dtype=np.int64)
    fan_vertex[labels[: 3 * m]] = corner_v  # every fan's corners share one vertex
    return np.bincount(fan_vertex, minlength=n).astype(np.int64)


def winding_conflicts(F):
    """How many edges two faces traverse in the same direction (0 for consistently wound faces).

    On a consistently oriented manifold mesh every interior edge is walked once each way; an
    edge walked twice the same way has a face wound against its neighbour. One sort of the
    ``3m`` directed half-edges, about the cost of :func:`boundary_edges`.

    Examples
    --------
    >>> winding_conflicts([[0, 1, 2], [0, 2, 3]]), winding_conflicts([[0, 1, 2], [0, 3, 2]])
    (0, 1)
    """
    F = _faces(F)
    H = halfedges(F)
    n = int(F.max()) + 1
    keys = np.sort(edge_keys(H[:, 0], H[:, 1], n) * 2 + (H[:, 0] > H[:, 1]))
    return int(np.count_nonzero(keys[1:] == keys[:-1]))


def orient_faces(F):
    """Faces rewound so that neighbours agree: a consistent orientation of each component.

    Two faces sharing a manifold edge agree when they walk it in opposite directions. The
    choice is a 2-colouring of the faces (keep or flip), found without a loop over faces as the
    connected components of the *orientation double cover*: nodes ``f`` (face kept) and
    ``f + m`` (face flipped), an agreeing pair linked kept-kept and flipped-flipped, a
    disagreeing pair kept-flipped. A component of the mesh is orientable iff no face's two
    nodes fall in one component; of its two consistent windings the one that flips fewer faces
    is taken. Edges with more than two faces link nothing.

    Returns
    -------
    F_oriented : (m, 3) int64 array
        ``F`` with the flipped faces' last two corners swapped.
    flipped : (m,) bool array
    component : (m,) int64 array
        A label per connected component (through manifold edges), for per-component choices
        (the outward side of each, which needs the geometry).

    Raises
    ------
    MeshError
        A non-orientable component (a Möbius band): no winding is consistent.

    Examples
    --------
    >>> Fo, flipped, _ = orient_faces([[0, 1, 2], [0, 2, 3], [0, 4, 3]])
    >>> Fo.tolist(), flipped.tolist()
    ([[0, 1, 2], [0, 2, 3], [0, 3, 4]], [False, False, True])
    """
    F = _faces(F)
    m = len(F)
    H = halfedges(F).reshape(3, m, 2)  # side k of face f: H[k, f]
    n = int(F.max()) + 1
    a, b = H[..., 0].ravel(), H[..., 1].ravel()
    key = edge_keys(a, b, n)
    forward = a < b
    face = np.tile(np.arange(m), 3)
    order = np.argsort(key, kind="stable")
    key, forward, face = key[order], forward[order], face[order]
    start = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    count = np.diff(np.append(start, key.size))
    two = start[count == 2]
    f, g = face[two], face[two + 1]
    agree = forward[two] != forward[two + 1]
    rows = np.concatenate([f, f + m])
    cols = np.concatenate([np.where(agree, g, g + m), np.where(agree, g + m, g)])
    G = sp.coo_matrix((np.ones(rows.size, dtype=np.int8), (rows, cols)), shape=(2 * m, 2 * m))
    _, label = connected_components(G, directed=False)
    keep, flip = label[:m], label[m:]
    bad = np.flatnonzero(keep == flip)
    if bad.size:
        raise MeshError(f"F: not orientable: a component of {plural(bad.size, 'face')} (first: "
                        f"face {int(bad[0])}) has no consistent winding (a Möbius band)")
    size = np.bincount(keep, minlength=2 * m)  # faces kept by each double-cover component
    flipped = (size[keep] < size[flip]) | ((size[keep] == size[flip]) & (keep > flip))
    Fo = F.copy()
    Fo[flipped] = Fo[flipped][:, [0, 2, 1]]
    return Fo, flipped, np.minimum(keep, flip).astype(np.int64)


def closed_and_wound(F):
    """``(number of boundary edges, whether no edge has two faces wound the same way)``: what a
    volume needs to know of the faces, kept per content (:func:`meshlap._arrays.memo_by_content`:
    a smoothing run asks it of the same faces at every step; two sorts of the half-edges)."""
    F = _faces(F)
    return memo_by_content("closed_and_wound", (F,),
                           lambda: (len(boundary_edges(F)), winding_conflicts(F) == 0))


def manifold_edge_faces(F):
    """The two faces of every manifold interior edge, and the edge.

    Returns ``(pairs, E)``: ``pairs`` (p, 2) int64, faces ``pairs[e, 0] < pairs[e, 1]`` sharing
    edge ``E[e]`` (``(i, j)``, ``i < j``, sorted by edge key). Boundary edges (one face) and
    non-manifold edges (three or more) are left out, so a metric works on any mesh, where
    :func:`edge_faces` refuses non-manifold edges. Vectorised: one sort of the
    ``3m`` half-edge keys, done once per face array (kept, read-only, by content).
    """
    F = _faces(F)
    return memo_by_content("manifold_edge_faces", (F,), lambda: _manifold_edge_faces(F))


def _manifold_edge_faces(F):
    m = len(F)
    n = int(F.max()) + 1
    key = edge_keys(F, np.roll(F, -1, axis=1), n).T.ravel()  # half-edge k*m + f
    order = np.argsort(key, kind="stable")
    key = key[order]
    start = np.flatnonzero(np.concatenate(([True], key[1:] != key[:-1])))
    count = np.diff(np.append(start, key.size))
    two = start[count == 2]
    pairs = np.stack([order[two] % m, order[two + 1] % m], axis=1)
    pairs.sort(axis=1)
    E = np.stack([key[two] // n, key[two] % n], axis=1)
    return pairs.astype(np.int64), E
