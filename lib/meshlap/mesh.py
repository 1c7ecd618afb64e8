"""Triangle meshes as plain arrays: topology queries, loading and checking.

A mesh is a pair ``(V, F)``: ``V`` is an ``(n, 3)`` float64 array of vertex positions and ``F`` an
``(m, 3)`` int64 array of vertex indices, one row a triangle, counter-clockwise seen from outside.
Everything here is vectorised; nothing loops over vertices or faces in Python.
"""

from __future__ import annotations

import numpy as np


class MeshError(ValueError):
    """A mesh that cannot be processed. The message is one line naming the source and the fault."""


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
    F = np.asarray(F, dtype=np.int64)
    return np.concatenate([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]], axis=0)


def edges(F, return_counts=False):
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
    """
    H = np.sort(halfedges(F), axis=1)
    E, counts = np.unique(H, axis=0, return_counts=True)
    E = E.reshape(-1, 2).astype(np.int64)
    return (E, counts.astype(np.int64)) if return_counts else E


def boundary_edges(F):
    """Edges used by exactly one face, as an ``(b, 2)`` int64 array (``i < j``)."""
    E, counts = edges(F, return_counts=True)
    return E[counts == 1]


def boundary_vertices(F, n):
    """Boolean mask of the vertices on a boundary edge.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.

    Returns
    -------
    mask : (n,) bool array
    """
    mask = np.zeros(n, dtype=bool)
    mask[boundary_edges(F).ravel()] = True
    return mask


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
    import scipy.sparse as sp

    E = edges(F)
    i = np.concatenate([E[:, 0], E[:, 1]])
    j = np.concatenate([E[:, 1], E[:, 0]])
    A = sp.csr_matrix((np.ones(i.size), (i, j)), shape=(n, n))
    A.sort_indices()
    return A


def euler_characteristic(V, F):
    """V - E + F, counting only the vertices that some face uses."""
    F = np.asarray(F, dtype=np.int64)
    used = np.unique(F).size
    return int(used - len(edges(F)) + len(F))
