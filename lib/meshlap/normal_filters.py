"""Face-normal filters for feature-preserving denoising, on a face adjacency built once.

Step 1 of the two-step denoisers of :mod:`meshlap.vertex_update`: the face normals are filtered
while the positions stay put. The filters differ in how the normals are averaged:

* :func:`filter_normals_sun` — Sun, Rosin, Martin & Langbein, *Fast and effective
  feature-preserving mesh denoising*, IEEE TVCG 13(5), 2007: a neighbour's normal counts with
  weight ``(n_i · n_j − T)²`` when ``n_i · n_j > T`` and not at all otherwise, so normals across
  an edge sharper than ``arccos T`` are never mixed.
* :func:`filter_normals_bilateral` — Zheng, Fu, Au & Tai, *Bilateral normal filtering for mesh
  denoising*, IEEE TVCG 17(10), 2011 (its local, iterative scheme): a neighbour counts with its
  area times two Gaussians, one of the distance between the face centroids (width ``σ_c``) and
  one of the difference of the normals ``‖n_i − n_j‖`` (width ``σ_s``).

Everything runs on the face adjacency as a sparse matrix (:func:`face_neighbours`, built once
and reusable through ``neighbours=``): one iteration of normal filtering computes one weight
per unordered neighbour pair (in cache-sized blocks) and sums with the symmetric weight matrix
(``W @ N + Wᵀ @ N``). The loops are over iterations (and blocks of pairs), never over faces.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from meshlap.geometry import face_areas, face_normals
from meshlap.validation import (
    check_choice,
    check_count,
    check_faces,
    check_integer,
    check_number,
    validate,
)

__all__ = [
    "RINGS",
    "FaceNeighbours",
    "face_neighbours",
    "filter_normals_sun",
    "filter_normals_bilateral",
    "filter_normals_guided",
]

RINGS = ("vertex", "edge")


# --------------------------------------------------------------------------------------------
# face adjacency


@dataclass(frozen=True, eq=False)
class FaceNeighbours:
    """Which faces neighbour which, each pair once; built by :func:`face_neighbours`.

    Attributes
    ----------
    ring : {"vertex", "edge"}
        Faces sharing at least a vertex, or at least an edge, with the face.
    first, second : (p,) intp arrays
        The neighbour pairs ``first < second``, sorted (each unordered pair once; a face is not
        its own neighbour here, the filters add the face itself).
    upper : (m, m) scipy.sparse.csr_matrix
        The pairs as a strictly upper-triangular pattern (``upper.data`` in the order of the
        pairs): the filters fill its data with the pair weights ``w`` and sum
        ``(W + Wᵀ) @ N``, so every weight is computed once for both faces.
    adjacent : (p,) bool array
        True where the two faces share an edge (the pairs that define ``σ_c``).
    vertex_faces : (n, m) scipy.sparse.csr_matrix
        1 where face ``f`` has vertex ``v``: sums a per-face quantity at each vertex.
    faces : (m, 3) int64 array
        The faces it was built for (compared when it is passed in again).
    """

    ring: str
    first: np.ndarray
    second: np.ndarray
    upper: sp.csr_matrix
    adjacent: np.ndarray
    vertex_faces: sp.csr_matrix
    faces: np.ndarray
    #: What the filters and the vertex update derive from the connectivity alone (patches,
    #: transposes, the umbrella operator), built on first use and kept for the next call.
    memo: dict = field(default_factory=dict, repr=False)

    @property
    def m(self):
        return len(self.faces)

    @property
    def n(self):
        return self.vertex_faces.shape[0]

    def symmetric_sum(self, weights, X):
        """``Σ_j w_ij X_j`` over the neighbours ``j`` of every face ``i`` (not ``i`` itself),
        for symmetric pair weights ``w`` in the order of the pairs; ``X`` (m, k)."""
        # One matrix W and its transpose (sharing W's data) per thread, kept: a pass only
        # writes the weights into them (building them each call cost as much as the products).
        key = ("pair_sum", threading.get_ident())
        if key not in self.memo:
            W = sp.csr_matrix((np.zeros(self.first.size), self.upper.indices, self.upper.indptr),
                              shape=self.upper.shape)
            self.memo[key] = (W, W.T)
        W, Wt = self.memo[key]
        W.data[:] = weights
        return W @ X + Wt @ X


def _incidence(F, n):
    """(m, n) CSR face-vertex incidence: 1 where face ``f`` has vertex ``v``."""
    m = len(F)
    return sp.csr_matrix((np.ones(3 * m), F.ravel(), np.arange(0, 3 * m + 1, 3)), shape=(m, n))


def face_neighbours(F, n, *, ring="vertex"):
    """The face adjacency both filters average over, built once for a connectivity.

    Parameters
    ----------
    F : (m, 3) int array
    n : int
        Number of vertices.
    ring : {"vertex", "edge"}
        "vertex" (the neighbourhood both papers use by default): the faces sharing a vertex with
        the face, 12 on a regular mesh; "edge": the three (or fewer) sharing an edge.

    Returns
    -------
    FaceNeighbours

    Notes
    -----
    One sparse product ``B Bᵀ`` of the face-vertex incidence matrix ``B`` (m, n): entry ``(i, j)``
    counts the vertices faces ``i`` and ``j`` share (3 on the diagonal, 2 across an edge, 1 at a
    vertex); its strict upper triangle is kept.
    """
    check_choice("ring", ring, RINGS)
    n = check_count(n)
    F = check_faces(F, n)
    m = len(F)
    B = _incidence(F, n)
    A = (B @ B.T).tocsr()
    A.sort_indices()
    rows = np.repeat(np.arange(m, dtype=np.intp), np.diff(A.indptr))
    # the strict upper triangle, read off the CSR arrays (sp.triu goes through COO: 3x slower)
    keep = A.indices > rows
    if ring == "edge":
        keep &= A.data >= 2
    first, second = rows[keep], A.indices[keep].astype(np.intp)
    adjacent = A.data[keep] == 2
    indptr = np.zeros(m + 1, dtype=A.indptr.dtype)
    np.cumsum(np.bincount(first, minlength=m), out=indptr[1:])
    U = sp.csr_matrix((np.zeros(first.size), A.indices[keep], indptr), shape=(m, m))
    for a in (first, second, adjacent):
        a.setflags(write=False)
    return FaceNeighbours(
        ring=ring,
        first=first,
        second=second,
        upper=U,
        adjacent=adjacent,
        vertex_faces=B.T.tocsr(),
        faces=F,
    )


def _neighbours(F, n, neighbours, ring):
    if neighbours is None:
        return face_neighbours(F, n, ring=ring)
    if not isinstance(neighbours, FaceNeighbours):
        raise ValueError(f"neighbours: expected a FaceNeighbours, got {type(neighbours).__name__}")
    if neighbours.n != n or not np.array_equal(neighbours.faces, F):
        raise ValueError("neighbours: built for other faces; call face_neighbours(F, n) again")
    return neighbours


#: Neighbour pairs per block when their dot products are computed: a block's gathers and
#: temporaries stay in cache, where whole-mesh pair arrays (6M pairs at 1M faces) would cost a
#: trip to memory for every NumPy pass.
PAIR_BLOCK = 16384


def _pair_weights(Nt, nb, weight, spatial=None):
    """``weight(n_i · n_j, spatial_ij)`` for every neighbour pair, computed block by block.

    ``Nt`` is the normals transposed, (3, m) C-contiguous, so each gather is one contiguous
    row; ``weight`` may overwrite its first argument.
    """
    out = np.empty(nb.first.size)
    for s in range(0, out.size, PAIR_BLOCK):
        t = min(s + PAIR_BLOCK, out.size)
        a = np.take(Nt, nb.first[s:t], axis=1)
        a *= np.take(Nt, nb.second[s:t], axis=1)
        d = a[0]
        d += a[1]
        d += a[2]
        out[s:t] = weight(d, None if spatial is None else spatial[s:t])
    return out


def _filter_pass(N, nb, pair_weight, self_weight, area=None):
    """One pass ``n_i ← normalise(w_ii a_i n_i + Σ_j w_ij a_j n_j)`` over each face's neighbours.

    ``pair_weight`` (p,) are the symmetric weights of the pairs, ``self_weight`` a scalar (the
    face's own), ``area`` (m,) optional factors ``a_j`` of the neighbour (1 if None). Faces whose
    weighted sum is the zero vector keep their normal.
    """
    X = N if area is None else area[:, None] * N
    out = nb.symmetric_sum(pair_weight, X)
    out += self_weight * X
    length = np.sqrt(np.einsum("ij,ij->i", out, out))
    zero = length == 0
    length[zero] = 1.0
    out /= length[:, None]
    if zero.any():
        out[zero] = N[zero]
    return out


# --------------------------------------------------------------------------------------------
# the normal filters


#: The smallest range width of the bilateral filter: ‖n_i − n_j‖ of distinct unit normals in
#: float32 is at least ~1e-4, whose weight exp(−‖·‖²/2σ_s²) underflows below it.
SIGMA_S_MIN = 1e-8
#: Most filtering iterations: a guard against a float such as 1e30 taken literally.
MAX_ITERATIONS = 10**6


def _check_iterations(**values):
    for name, value in values.items():
        check_integer(name, value, low=0, high=MAX_ITERATIONS)


def _start(V, F, normals):
    """The normals a filter starts from: the faces' own, or ``normals`` (checked)."""
    if normals is None:
        return face_normals(V, F)
    N = np.asarray(normals, dtype=np.float64)
    if N.shape != F.shape or not np.isfinite(N).all():
        raise ValueError(f"normals: shape {N.shape} or non-finite values, expected "
                         f"({len(F)}, 3) finite")
    return N.copy()


def filter_normals_sun(V, F, *, threshold=0.4, iterations=20, neighbours=None, ring="vertex",
                       normals=None):
    """Sun et al. (2007)'s thresholded averaging of the face normals (step 1 of :func:`sun2007`).

    ``n_i ← normalise(Σ_{j ∈ N(i)} w_ij n_j)`` with ``w_ij = (n_i · n_j − T)²`` if
    ``n_i · n_j > T`` and 0 otherwise, ``N(i)`` including ``i``; iterated with the new normals.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    threshold : float
        ``T`` in [−1, 1): neighbours whose normal is more than ``arccos T`` away (66° for 0.4)
        are ignored. Larger keeps more features and removes less noise. The paper's range is
        [0, 1); below 0 (up to 180°) only reversed normals are left out, which strong noise
        with a tangential part (folded faces) can call for.
    iterations : int
        Normal-filtering iterations ``n1``, >= 0.
    neighbours : FaceNeighbours, optional
        From :func:`face_neighbours` (reuse it across calls on the same faces).
    ring : {"vertex", "edge"}
        The neighbourhood when ``neighbours`` is not given.
    normals : (m, 3) float array, optional
        The normals to start from (default the faces' own): the result of an earlier call, to
        go on filtering (``iterations=a`` then ``b`` more equals ``a + b`` at once).

    Returns
    -------
    N : (m, 3) float64 array
        Unit filtered normals (zero for faces of zero area).
    """
    V, F = validate(V, F)
    threshold = check_number("threshold", threshold, low=-1.0, high=1.0, high_open=True)
    _check_iterations(iterations=iterations)
    nb = _neighbours(F, len(V), neighbours, ring)
    N = _start(V, F, normals)

    def weight(d, _):
        w = np.subtract(d, threshold, out=d)
        np.maximum(w, 0.0, out=w)
        return np.square(w, out=w)

    own = (1.0 - threshold) ** 2  # n_i · n_i = 1
    for _ in range(int(iterations)):
        N = _filter_pass(N, nb, _pair_weights(np.ascontiguousarray(N.T), nb, weight), own)
    return N


def _centroid_sq_distances(V, F, nb):
    """``‖c_i − c_j‖²`` of every neighbour pair (p,), in cache-sized blocks as the weights."""
    Ct = np.ascontiguousarray(V[F].mean(axis=1).T)
    out = np.empty(nb.first.size)
    for s in range(0, out.size, PAIR_BLOCK):
        a = np.take(Ct, nb.first[s : s + PAIR_BLOCK], axis=1)
        a -= np.take(Ct, nb.second[s : s + PAIR_BLOCK], axis=1)
        np.einsum("ij,ij->j", a, a, out=out[s : s + PAIR_BLOCK])
    return out


def filter_normals_bilateral(
    V, F, *, sigma_s=0.35, sigma_c=None, iterations=20, neighbours=None, ring="vertex",
    normals=None,
):
    """Zheng et al. (2011)'s bilateral filter of the face normals (step 1 of
    :func:`bilateral_normal`).

    ``n_i ← normalise(Σ_{j ∈ N(i)} A_j W_c(‖c_i − c_j‖) W_s(‖n_i − n_j‖) n_j)`` with Gaussians
    ``W(x) = exp(−x² / 2σ²)``, ``A_j`` the face area and ``c_j`` the centroid, ``N(i)``
    including ``i``; iterated with the new normals (centroids and areas stay those of the input,
    as in the paper's local scheme).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    sigma_s : float
        Width of the range (normal) Gaussian, > 0, on ``‖n_i − n_j‖`` in [0, 2]: the paper uses
        0.2–0.6 (0.35 the usual default). Smaller keeps more features.
    sigma_c : float, optional
        Width of the spatial Gaussian, a length > 0 in ``V``'s units. Default: the paper's, the
        mean distance between the centroids of edge-adjacent faces.
    iterations : int
        Normal-filtering iterations, >= 0.
    neighbours, ring, normals
        As in :func:`filter_normals_sun`.

    Returns
    -------
    N : (m, 3) float64 array
        Unit filtered normals.
    """
    V, F = validate(V, F)
    sigma_s = check_number("sigma_s", sigma_s, low=SIGMA_S_MIN, high=1e6,
                           why="narrower, no two normals are averaged: the weights underflow")
    if sigma_c is not None:
        sigma_c = check_number("sigma_c", sigma_c, low=1e-150, high=1e150,
                               why="a length; beyond these 1/σ_c² overflows")
    _check_iterations(iterations=iterations)
    nb = _neighbours(F, len(V), neighbours, ring)
    d2 = _centroid_sq_distances(V, F, nb)
    if sigma_c is None:  # the paper's: the mean distance between adjacent faces' centroids
        sigma_c = float(np.sqrt(d2[nb.adjacent]).mean()) if nb.adjacent.any() else 1.0
    # log W_c, symmetric; the areas A_j are applied to the normals instead: K (A N)
    log_spatial = np.multiply(d2, -0.5 / sigma_c**2, out=d2).astype(np.float32)
    area = face_areas(V, F)
    N = _start(V, F, normals)
    inv_s2 = np.float32(1.0 / sigma_s**2)

    def weight(d, log_spatial_block):
        # ‖n_i − n_j‖² = 2 − 2 n_i · n_j for unit normals: W_c W_s = exp(log W_c + (d − 1)/σ_s²)
        # (d clipped at 1, which rounding can overshoot)
        w = np.minimum(d, 1.0, out=d)
        w -= 1.0
        w *= inv_s2
        w += log_spatial_block
        return np.exp(w, out=w)

    for _ in range(int(iterations)):
        # Pair weights in float32: NumPy's gathers and exp (SIMD on AVX2 for float32 only) are
        # 3-4x faster there, ~20 % of a pass; a weight's error (~1e-6) is far below what the
        # filter resolves. Sums and normals stay float64.
        w = _pair_weights(np.ascontiguousarray(N.T, dtype=np.float32), nb, weight, log_spatial)
        N = _filter_pass(N, nb, w, 1.0, area)  # the face itself: W_c = W_s = 1
    return N


# --------------------------------------------------------------------------------------------
# guided normal filtering (Zhang et al. 2015)


#: Patches per block when the largest normal difference within each patch is computed.
PATCH_BLOCK = 2048


@dataclass(frozen=True, eq=False)
class _Patches:
    """The patches of :func:`filter_normals_guided`, built once for a face adjacency.

    ``members`` (m, K): the faces of patch ``j`` (face ``j`` and every face sharing a vertex
    with it), padded with ``j`` itself; ``pairs`` (q, 2): the edge-adjacent face pairs and
    ``spokes`` (q, 2) the two vertices each pair shares.
    """

    members: np.ndarray
    pairs: np.ndarray
    spokes: np.ndarray


def _patches(F, nb):
    m = len(F)
    rows = np.concatenate([nb.first, nb.second, np.arange(m)])
    cols = np.concatenate([nb.second, nb.first, np.arange(m)])
    order = np.lexsort((cols, rows))
    rows, cols = rows[order], cols[order]
    count = np.bincount(rows, minlength=m)
    start = np.concatenate(([0], np.cumsum(count)[:-1]))
    members = np.repeat(np.arange(m)[:, None], count.max(), axis=1)
    slot = np.arange(rows.size) - start[rows]
    members[rows, slot] = cols
    a, b = nb.first[nb.adjacent], nb.second[nb.adjacent]
    shared = (F[a][:, :, None] == F[b][:, None, :]).any(axis=2)  # (q, 3): a's corners on b
    spokes = F[a][shared].reshape(-1, 2) if a.size else np.zeros((0, 2), dtype=np.int64)
    return _Patches(members=members, pairs=np.stack([a, b], axis=1), spokes=spokes)


def _consistency(N, F, patches, n):
    """``H(P_j) = D(P_j) · R(P_j)`` of every patch (Zhang et al. 2015, eq. 3).

    ``D``: the largest ``‖n_a − n_b‖`` over two faces of the patch; ``R = max_e φ(e) / (ε +
    Σ_e φ(e))`` over the patch's interior edges ``e`` (those at a vertex of face ``j``: both
    their faces lie in the patch), ``φ(e) = ‖n_a − n_b‖`` of the two faces on ``e``.
    """
    m = len(F)
    D = np.empty(m)
    # float32: twice as fast, and D only ranks patches (its rounding, ~1e-7, cannot matter)
    N32 = N.astype(np.float32)
    for s in range(0, m, PATCH_BLOCK):
        G = N32[patches.members[s : s + PATCH_BLOCK]]  # (B, K, 3)
        lowest = np.matmul(G, G.transpose(0, 2, 1)).min(axis=(1, 2))  # 4x einsum's speed
        D[s : s + PATCH_BLOCK] = np.sqrt(np.maximum(2.0 - 2.0 * lowest, 0.0))
    a, b = patches.pairs[:, 0], patches.pairs[:, 1]
    phi = np.linalg.norm(N[a] - N[b], axis=1)
    # each interior edge at a vertex of face j is counted at that vertex; j's own three edges
    # (its pairs with its edge neighbours) are counted at both ends, so once more is taken off
    at_vertex = np.bincount(patches.spokes.ravel(), np.repeat(phi, 2), minlength=n)
    own = np.bincount(a, phi, minlength=m) + np.bincount(b, phi, minlength=m)
    total = at_vertex[F].sum(axis=1) - own
    top = np.zeros(n)
    np.maximum.at(top, patches.spokes.ravel(), np.repeat(phi, 2))
    R = top[F].max(axis=1) / (1e-9 + np.maximum(total, 0.0))
    return D * R


def filter_normals_guided(
    V, F, *, sigma_s=0.35, sigma_c=None, iterations=20, neighbours=None, normals=None
):
    """Zhang, Deng, Zhang, Bouaziz & Liu (2015)'s guided filter of the face normals (step 1 of
    :func:`meshlap.vertex_update.guided_normal`).

    Each iteration first computes a *guidance* normal per face: among the patches that contain
    face ``i`` (patch ``P_j`` = face ``j`` and the faces sharing a vertex with it, for every
    such ``j`` around ``i``), the most consistent one, the smallest ``H(P) = D(P) R(P)`` (``D``
    the largest normal difference in the patch, ``R`` how much of the patch's normal variation
    sits on one edge: small for a flat patch or one with a single clean crease through it,
    large for a noisy one), and ``g_i`` its area-weighted mean normal. Then a joint bilateral
    filter whose range kernel compares the guidance normals instead of the noisy ones:
    ``n_i ← normalise(Σ_{j ∈ N(i)} A_j W_c(‖c_i − c_j‖) W_s(‖g_i − g_j‖) n_j)``, ``N(i)`` the
    faces sharing a vertex with ``i`` and ``i`` itself. Near a crease the chosen patch lies on
    one side of it, so the guidance does not mix the two sides even where the noise is of the
    size of the crease's angle, which is where :func:`filter_normals_bilateral` (guided by the
    noisy normals) starts to fail.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    sigma_s : float
        Width of the range Gaussian on ``‖g_i − g_j‖`` (the paper's ``σ_r``), > 0.
    sigma_c : float, optional
        Width of the spatial Gaussian, a length > 0. Default: the mean distance between the
        centroids of edge-adjacent faces (as :func:`filter_normals_bilateral`).
    iterations : int
        Normal-filtering iterations (the guidance is recomputed each time), >= 0.
    neighbours : FaceNeighbours, optional
        From :func:`face_neighbours` with ``ring="vertex"`` (the patches need it).
    normals : (m, 3) float array, optional
        As in :func:`filter_normals_sun`.

    Returns
    -------
    N : (m, 3) float64 array
        Unit filtered normals.

    Notes
    -----
    The paper's neighbourhood ``N(i)`` is a geometric one (faces within a radius); here it is
    the vertex ring, the same as the other two filters', so the three differ only in their
    weights. All of it is vectorised: the patches' largest normal differences from one Gram
    matrix per block of padded patches, ``R`` from sums and maxima over the vertices of each
    face, the choice of patch by one ``argmin`` over the padded members.

    Examples
    --------
    >>> from meshlap import shapes, noise, metrics
    >>> V, F = shapes.box(n=8)
    >>> Vn = noise.add_gaussian_noise(V, F, 0.005, seed=0, direction="normal")
    >>> N = filter_normals_guided(Vn, F, iterations=10)
    >>> from meshlap.geometry import face_normals
    >>> err = np.degrees(np.arccos(np.clip((N * face_normals(V, F)).sum(1), -1, 1)))
    >>> bool(err.mean() < metrics.normal_angle_error(Vn, V, F).mean() / 3)
    True
    """
    V, F = validate(V, F)
    sigma_s = check_number("sigma_s", sigma_s, low=SIGMA_S_MIN, high=1e6,
                           why="narrower, no two normals are averaged: the weights underflow")
    if sigma_c is not None:
        sigma_c = check_number("sigma_c", sigma_c, low=1e-150, high=1e150,
                               why="a length; beyond these 1/σ_c² overflows")
    _check_iterations(iterations=iterations)
    nb = _neighbours(F, len(V), neighbours, "vertex")
    if nb.ring != "vertex":
        raise ValueError("neighbours: guided filtering needs the vertex ring "
                         "(face_neighbours(F, n, ring='vertex'))")
    d2 = _centroid_sq_distances(V, F, nb)
    if sigma_c is None:
        sigma_c = float(np.sqrt(d2[nb.adjacent]).mean()) if nb.adjacent.any() else 1.0
    log_spatial = np.multiply(d2, -0.5 / sigma_c**2, out=d2).astype(np.float32)
    area = face_areas(V, F)
    N = _start(V, F, normals)
    if not int(iterations):
        return N
    if "patches" not in nb.memo:
        nb.memo["patches"] = _patches(F, nb)
    patches = nb.memo["patches"]
    inv_s2 = np.float32(1.0 / sigma_s**2)
    own = np.arange(len(F))

    def weight(d, log_spatial_block):  # as the bilateral filter's, on the guidance normals
        w = np.minimum(d, 1.0, out=d)
        w -= 1.0
        w *= inv_s2
        w += log_spatial_block
        return np.exp(w, out=w)

    for _ in range(int(iterations)):
        H = _consistency(N, F, patches, len(V))
        best = patches.members[own, np.argmin(H[patches.members], axis=1)]
        mean = nb.symmetric_sum(np.ones(nb.first.size), area[:, None] * N) + area[:, None] * N
        length = np.linalg.norm(mean, axis=1)
        mean /= np.where(length > 0, length, 1.0)[:, None]
        G = mean[best]
        w = _pair_weights(np.ascontiguousarray(G.T, dtype=np.float32), nb, weight, log_spatial)
        N = _filter_pass(N, nb, w, 1.0, area)
    return N
