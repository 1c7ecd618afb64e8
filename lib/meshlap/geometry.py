"""Per-face and per-vertex geometric quantities of a triangle mesh.

All functions take ``V`` (n, 3) float64 and ``F`` (m, 3) int64 and are vectorised over faces.
Corner ``k`` of face ``f`` is vertex ``F[f, k]``; its opposite edge joins ``F[f, (k+1)%3]`` and
``F[f, (k+2)%3]``.
"""

from __future__ import annotations

import numpy as np


def _corner_vectors(V, F):
    """Edge vectors leaving each corner: ``(e1, e2)``, each (m, 3, 3) indexed [face, corner, xyz].

    ``e1[:, k] = V[F[:, k+1]] - V[F[:, k]]`` and ``e2[:, k] = V[F[:, k+2]] - V[F[:, k]]``.
    """
    P = V[F]  # (m, 3, 3)
    e1 = np.roll(P, -1, axis=1) - P
    e2 = np.roll(P, -2, axis=1) - P
    return e1, e2


def face_normals(V, F, normalize=True):
    """Face normals ``(p1 - p0) x (p2 - p0)``.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    normalize : bool
        If False, return the raw cross products, whose length is twice the face area.
        Zero-area faces get a zero normal either way (never NaN).

    Returns
    -------
    N : (m, 3) float64 array
    """
    P = V[F]
    N = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    if normalize:
        length = np.linalg.norm(N, axis=1, keepdims=True)
        N = np.divide(N, length, out=np.zeros_like(N), where=length > 0)
    return N


def face_areas(V, F):
    """Triangle areas, (m,) float64."""
    return 0.5 * np.linalg.norm(face_normals(V, F, normalize=False), axis=1)


#: Faces per block in :func:`face_angles`: a block's temporaries (~1 MB) stay in the L2 cache,
#: where whole-mesh (m, 3, 3) temporaries cost a trip to memory per pass (measured 3-6x slower).
_BLOCK = 8192


def face_angles(V, F):
    """Interior angle at each corner, (m, 3) float64 in [0, π].

    Uses ``atan2(|e1 x e2|, e1 . e2)``, which stays accurate for angles near 0 and π where
    ``arccos`` of a normalised dot product loses precision (and returns NaN when rounding pushes
    its argument past ±1, as the original coursework's loop did). A corner with a zero-length
    edge gets angle 0.

    Notes
    -----
    ``|e1 x e2|`` is the face's double area, the same at its three corners, so it is computed
    once a face (from two of its edges). Faces are processed in blocks of ``_BLOCK``, each
    block fully vectorised (a loop over ~m/8192 blocks, not over faces).
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    m = len(F)
    out = np.empty((m, 3))
    Vt = np.ascontiguousarray(V.T)
    Ft = np.ascontiguousarray(F.T)  # a contiguous index gathers ~7x faster than a strided one
    B = max(1, min(_BLOCK, m))
    E = np.empty((3, 3, B))
    T = np.empty((3, 3, B))
    for s in range(0, m, B):
        t = min(s + B, m)
        b = t - s
        P = np.take(Vt, Ft[:, s:t], axis=1)  # (xyz, corner, face): contiguous rows
        e, w = E[:, :, :b], T[:, :, :b]
        # e[:, k] is the edge opposite corner k, P[k+2] - P[k+1]; the two edges leaving
        # corner k are e[:, k+2] and -e[:, k+1].
        np.subtract(P[:, 2], P[:, 1], out=e[:, 0])
        np.subtract(P[:, 0], P[:, 2], out=e[:, 1])
        np.subtract(P[:, 1], P[:, 0], out=e[:, 2])
        for k in range(3):  # three corners, not faces
            np.multiply(e[:, (k + 2) % 3], e[:, (k + 1) % 3], out=w[:, k])
        cos = np.add(w[0], w[1], out=w[0])
        cos += w[2]
        np.negative(cos, out=cos)
        e1, e2 = e[:, 1], e[:, 2]
        c = w[1]
        for d in range(3):  # the three components of e1 x e2
            d1, d2 = (d + 1) % 3, (d + 2) % 3
            np.multiply(e1[d1], e2[d2], out=c[d])
            c[d] -= e1[d2] * e2[d1]
        c *= c
        sin = np.add(c[0], c[1], out=w[2, 0])
        sin += c[2]
        np.sqrt(sin, out=sin)
        for k in range(3):
            np.arctan2(sin, cos[k], out=out[s:t, k])
    return out


def edge_lengths(V, F):
    """Length of the edge opposite each corner, (m, 3) float64 (libigl's ``edge_lengths`` order)."""
    P = V[F]
    return np.linalg.norm(np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1), axis=2)


def vertex_normals(V, F):
    """Area-weighted vertex normals, (n, 3) float64, unit length (zero for isolated vertices)."""
    V = np.asarray(V, dtype=np.float64)
    N = face_normals(V, F, normalize=False)  # length = 2 * area: area weighting for free
    out = np.zeros_like(V)
    for k in range(3):  # three corners, not a loop over faces
        np.add.at(out, F[:, k], N)
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return np.divide(out, length, out=np.zeros_like(out), where=length > 0)


def vertex_mean_squared_edge_length(V, F):
    """Mean squared length of the edges at each vertex, (n,) float64 (0 for isolated vertices).

    The local sampling scale ``h̄²`` that the uniform Laplacian's value depends on
    (``½‖L_u x‖ ≈ H h²/4`` on a regular patch).
    """
    from .mesh import edges  # topology lives in mesh; imported here to keep geometry light

    V = np.asarray(V, dtype=np.float64)
    n = len(V)
    E = edges(F)
    w = np.sum((V[E[:, 0]] - V[E[:, 1]]) ** 2, axis=1)
    total = np.bincount(E[:, 0], w, n) + np.bincount(E[:, 1], w, n)
    degree = np.bincount(E.ravel(), minlength=n)
    return np.divide(total, degree, out=np.zeros(n), where=degree > 0)


def bounding_box_diagonal(V):
    """Length of the axis-aligned bounding box's diagonal, ‖max(V) − min(V)‖."""
    V = np.asarray(V, dtype=np.float64)
    if len(V) == 0:
        return 0.0
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
