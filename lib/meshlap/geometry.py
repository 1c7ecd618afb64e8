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


def face_angles(V, F):
    """Interior angle at each corner, (m, 3) float64 in [0, π].

    Uses ``atan2(|e1 x e2|, e1 . e2)``, which stays accurate for angles near 0 and π where
    ``arccos`` of a normalised dot product loses precision (and returns NaN when rounding pushes
    its argument past ±1, as the original coursework's loop did). A corner with a zero-length
    edge gets angle 0.
    """
    e1, e2 = _corner_vectors(V, F)
    sin = np.linalg.norm(np.cross(e1, e2), axis=2)
    cos = np.einsum("fkd,fkd->fk", e1, e2)
    return np.arctan2(sin, cos)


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


def bounding_box_diagonal(V):
    """Length of the axis-aligned bounding box's diagonal, ‖max(V) − min(V)‖."""
    V = np.asarray(V, dtype=np.float64)
    if len(V) == 0:
        return 0.0
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
