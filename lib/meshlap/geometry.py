"""Per-face and per-vertex geometric quantities of a triangle mesh.

All functions take ``V`` (n, 3) float64 and ``F`` (m, 3) int64, validate them
(:func:`meshlap.validation.validate`) and are vectorised over faces. Corner ``k`` of face ``f``
is vertex ``F[f, k]``; its opposite edge joins ``F[f, (k+1)%3]`` and ``F[f, (k+2)%3]``.
"""

from __future__ import annotations

import numpy as np

from meshlap._arrays import cross_rows, safe_divide
from meshlap.errors import MeshError
from meshlap.topology import edges
from meshlap.validation import check_vertices, validate

__all__ = [
    "face_normals",
    "face_areas",
    "face_angles",
    "edge_lengths",
    "vertex_normals",
    "vertex_mean_squared_edge_length",
    "mean_edge_length",
    "bounding_box_diagonal",
    "flipped_faces",
    "face_blocks",
]

#: Faces per block in :func:`face_blocks`: a block's temporaries (a few MB at most) stay in the
#: L2 cache, where whole-mesh (m, 3, 3) temporaries cost a trip to memory and a fresh allocation
#: per pass (measured 2-6x slower at 1M faces; 8192 measured best among 2k-64k).
BLOCK = 8192


def face_blocks(V, Ft, *, block=BLOCK):
    """Edge vectors of the faces, a cache-sized block at a time.

    Parameters
    ----------
    V : (n, 3) float64 array
    Ft : (3, m) int array
        The faces, corner-major (``Ft[k, f] == F[f, k]``), indices already checked.
    block : int
        Faces per block.

    Yields
    ------
    s, t : int
        The block holds faces ``s:t``.
    e : (3, 3, t - s) float64 array
        ``e[:, k]`` is the edge opposite corner ``k``, from corner ``k+1`` to corner ``k+2``,
        indexed (xyz, corner, face) so that every pass runs over contiguous rows.
    w : (3, 3, t - s) float64 array
        Scratch of the same shape for the caller's temporaries.

    Both arrays are reused from block to block: copy what must outlive one iteration. This is
    a loop over ~m/8192 blocks, each fully vectorised, not a loop over faces.
    """
    m = Ft.shape[1]
    Vt = np.ascontiguousarray(V.T)
    B = max(1, min(int(block), m))
    E = np.empty((3, 3, B))
    T = np.empty((3, 3, B))
    for s in range(0, m, B):
        t = min(s + B, m)
        b = t - s
        P = np.take(Vt, Ft[:, s:t], axis=1)  # a contiguous index gathers ~7x faster
        e, w = E[:, :, :b], T[:, :, :b]
        np.subtract(P[:, 2], P[:, 1], out=e[:, 0])
        np.subtract(P[:, 0], P[:, 2], out=e[:, 1])
        np.subtract(P[:, 1], P[:, 0], out=e[:, 2])
        yield s, t, e, w


def face_normals(V, F, *, normalize=True):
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
    V, F = validate(V, F)
    P = V[F]
    N = cross_rows(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    if normalize:
        N = safe_divide(N, np.linalg.norm(N, axis=1, keepdims=True))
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

    Notes
    -----
    ``|e1 x e2|`` is the face's double area, the same at its three corners, so it is computed
    once a face (from two of its edges), block by block (:func:`face_blocks`).
    """
    V, F = validate(V, F)
    out = np.empty((len(F), 3))
    for s, t, e, w in face_blocks(V, np.ascontiguousarray(F.T)):
        # The two edges leaving corner k are e[:, k+2] and -e[:, k+1].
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
    V, F = validate(V, F)
    P = V[F]
    return np.linalg.norm(np.roll(P, -2, axis=1) - np.roll(P, -1, axis=1), axis=2)


def vertex_normals(V, F):
    """Area-weighted vertex normals, (n, 3) float64, unit length (zero for isolated vertices)."""
    V, F = validate(V, F)
    N = face_normals(V, F, normalize=False)  # length = 2 * area: area weighting for free
    out = np.zeros_like(V)
    for k in range(3):  # three corners, not a loop over faces
        np.add.at(out, F[:, k], N)
    return safe_divide(out, np.linalg.norm(out, axis=1, keepdims=True))


def vertex_mean_squared_edge_length(V, F):
    """Mean squared length of the edges at each vertex, (n,) float64 (0 for isolated vertices).

    The local sampling scale ``h̄²`` that the uniform Laplacian's value depends on
    (``½‖L_u x‖ ≈ H h²/4`` on a regular patch).
    """
    V, F = validate(V, F)
    n = len(V)
    E = edges(F)
    w = np.sum((V[E[:, 0]] - V[E[:, 1]]) ** 2, axis=1)
    total = np.bincount(E[:, 0], w, n) + np.bincount(E[:, 1], w, n)
    degree = np.bincount(E.ravel(), minlength=n)
    return safe_divide(total, degree)


def mean_edge_length(V, F):
    """``l̄``: the mean length of the mesh's edges, each counted once (0 when there is none).

    The length the denoising literature states noise in (σ = 0.1-0.7 l̄).

    Examples
    --------
    >>> mean_edge_length([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])  # 1, 1, √2
    1.1380711874576983
    """
    V, F = validate(V, F)
    E = edges(F)
    if not len(E):
        return 0.0
    return float(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean())


def bounding_box_diagonal(V):
    """Length of the axis-aligned bounding box's diagonal, ‖max(V) − min(V)‖ (0 for no vertices)."""
    if isinstance(V, (list, tuple, np.ndarray)) and len(V) == 0:
        return 0.0
    V = check_vertices(V)
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


def flipped_faces(V_ref, P, F):
    """Faces folded over: their normal turned by more than 90° from the reference's.

    Parameters
    ----------
    V_ref : (n, 3) float array
        The reference surface: the clean mesh, or a noisy mesh's own smoothed estimate of it
        (a noisy input's normals are partly folded already, so they make a poor reference).
    P : (n, 3) float array
        The same vertices moved (a smoothing's result), on the same faces.
    F : (m, 3) int array

    Returns
    -------
    mask : (m,) bool array
        ``n(P) · n(V_ref) < 0``. A smoothing that tangles a mesh folds faces onto their
        neighbours (on a plane the fold-overs lie flat, invisible under shading); a face of zero
        area in either mesh has no normal and is not counted.
    """
    V_ref, F = validate(check_vertices(V_ref, name="V_ref"), F)
    P = check_vertices(P, name="P")
    if P.shape != V_ref.shape:
        raise MeshError(f"P: shape {P.shape}, expected {V_ref.shape} like V_ref")
    return np.einsum("ij,ij->i", face_normals(P, F), face_normals(V_ref, F)) < 0
