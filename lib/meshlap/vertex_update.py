"""The vertex update of the two-step denoisers, and the denoisers it completes.

Step 2 (Sun et al. 2007's update, which Zheng et al. 2011 also use): with ``F(i)`` the faces at
vertex ``i``, ``c_f`` their centroids and ``n_f`` the filtered normals (:mod:`meshlap.
normal_filters`), ``x_i ← x_i + (1/|F(i)|) Σ_{f ∈ F(i)} n_f (n_f · (c_f − x_i))``, iterated.
Each iteration moves every vertex towards the planes of its faces, along their filtered normals
only, so the surface neither shrinks nor slides much tangentially. One iteration is one sparse
product each way between faces and vertices.

A limitation the two-step denoisers share (as does MeshLab's two-step filter): where noise turns a
face next to a sharp edge closer to the plane across the edge, its filtered normal converges to
that plane's, and the vertex update can then fold a small face beside it. On the noisy boxes of
``bench/denoise.py`` (σ ≈ 0.1-0.3 edge lengths) that is a handful of faces in 10⁵-10⁶, which
show as a maximum normal error near 180° while the mean stays at 0.4-2°.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from meshlap._arrays import safe_divide
from meshlap.normal_filters import (
    _check_iterations,
    _incidence,
    _neighbours,
    filter_normals_bilateral,
    filter_normals_guided,
    filter_normals_sun,
)
from meshlap.topology import adjacency_matrix, boundary_vertices
from meshlap.validation import validate

__all__ = ["fit_vertices", "sun2007", "bilateral_normal", "guided_normal"]


def fit_vertices(V, F, N, *, iterations=10, neighbours=None, tangential=0.0):
    """Move the vertices so that the faces fit the normals ``N`` (Sun et al. 2007's update).

    ``x_i ← x_i + (1/|F(i)|) Σ_{f ∈ F(i)} n_f (n_f · (c_f − x_i))``, ``c_f`` the centroid of face
    ``f`` at the current positions, iterated. Since ``N`` is fixed, the per-vertex sum
    ``Σ n_f n_fᵀ`` is built once and each iteration is one sparse product from faces to vertices.

    With ``tangential = τ > 0`` each iteration also moves every vertex by ``τ`` times the
    umbrella vector ``ū_i − x_i`` (``ū_i`` the mean of its neighbours) projected onto the
    directions its faces' normals leave free: the eigenvectors of ``G_i = (1/|F(i)|) Σ n_f
    n_fᵀ`` whose eigenvalue is below :data:`FREE` (of a total of 1) — the tangent plane on a
    smooth or flat part, the crease's direction on a crease, nothing at a corner; boundary
    vertices do not move tangentially. This is a tangential relaxation in the manner of Ohtake,
    Belyaev & Bogaevski (2001), *Mesh regularization and adaptive smoothing* (Computer-Aided
    Design 33(11)): it does not move the surface (to first order), but it untangles the
    triangles that noise with a tangential part (isotropic noise of a fair share of the edge
    length) folded over, which Sun et al.'s update, moving vertices along normals only, keeps.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    N : (m, 3) float array
        Target unit normals, one per face (zero rows are ignored).
    iterations : int
        Vertex-update iterations ``n2``, >= 0.
    neighbours : FaceNeighbours, optional
        Reused for its vertex-face incidence.
    tangential : float
        The relaxation's step ``τ`` in [0, 1]; 0 is Sun et al.'s update exactly.

    Returns
    -------
    V_new : (n, 3) float64 array
        A new array; vertices no face uses stay put.
    """
    V, F = validate(V, F)
    try:
        N = np.asarray(N, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("N: not an array of numbers (one unit normal per face)") from None
    if N.shape != F.shape or not np.isfinite(N).all():
        raise ValueError(f"N: shape {N.shape} or non-finite values, expected ({len(F)}, 3) finite")
    _check_iterations(iterations=iterations)
    if not (np.isfinite(tangential) and 0.0 <= tangential <= 1.0):
        raise ValueError(f"tangential: must be in [0, 1], got {tangential!r}")
    if neighbours is not None:
        nb = _neighbours(F, len(V), neighbours, neighbours.ring)
        S, memo = nb.vertex_faces, nb.memo
    else:
        S, memo = _incidence(F, len(V)).T.tocsr(), {}
    count = np.diff(S.indptr)
    scale = safe_divide(1.0, count)
    # (1/|F(i)|) Σ_f n_f n_fᵀ at each vertex: the normals are fixed, so it is built once
    G = (S @ (N[:, :, None] * N[:, None, :]).reshape(-1, 9)).reshape(-1, 3, 3)
    G *= scale[:, None, None]
    if "corners" not in memo:  # faces × vertices: B @ X sums X over each face's three corners
        memo["corners"] = S.T.tocsr()
    B = memo["corners"]
    N3 = N / 3.0
    X = V.copy()
    if tangential:
        T, umbrella = _tangential(F, len(V), G, S @ N, tangential, count, memo)
    for _ in range(int(iterations)):
        q = np.einsum("ij,ij->i", N3, B @ X)  # n_f · c_f, c_f the face's centroid
        pull = S @ (N * q[:, None])  # Σ_f n_f (n_f · c_f) at each vertex
        pull *= scale[:, None]
        pull -= _apply(G, X)
        if tangential:
            u = umbrella @ X
            u -= X
            pull += _apply(T, u)
        X += pull
    return X


def _apply(G, X):
    """``G_i x_i`` for every vertex: (n, 3, 3) times (n, 3), by columns (far faster than an
    einsum or a batched matmul of 3 × 3 blocks)."""
    out = G[:, :, 0] * X[:, 0:1]
    out += G[:, :, 1] * X[:, 1:2]
    out += G[:, :, 2] * X[:, 2:3]
    return out


#: An eigenvalue of the normal tensor ``G_i`` (trace 1) below this leaves its direction free
#: for the tangential relaxation of :func:`fit_vertices`: a face normal spread of up to ~25°
#: around a vertex still counts as one plane.
FREE = 0.1


def _tangential(F, n, G, normal_sum, tau, count, memo):
    """``(τ T, W)``: per vertex ``τ`` times the projector ``T_i`` (3, 3) on the directions its
    normal tensor ``G_i`` leaves free, zero on the boundary and where no face is (``count``
    0); ``W`` the umbrella averaging matrix (with the boundary, kept in ``memo``: they depend
    on the faces only).

    Where the faces' normals spread little (``1 − ñᵀGñ < FREE``, ``ñ`` their normalised sum:
    then the two smaller eigenvalues are both below ``FREE``) ``T_i = I − ññᵀ``, the tangent
    plane; elsewhere (creases, corners, noise) the eigenvectors of ``G_i`` decide.
    """
    nt = safe_divide(normal_sum, np.linalg.norm(normal_sum, axis=1, keepdims=True))
    spread = 1.0 - np.einsum("vi,vij,vj->v", nt, G, nt)
    T = np.eye(3)[None] - nt[:, :, None] * nt[:, None, :]
    other = np.flatnonzero(spread >= FREE)
    if other.size:
        w, U = np.linalg.eigh(G[other])  # ascending eigenvalues
        T[other] = np.einsum("vik,vk,vjk->vij", U, (w < FREE).astype(np.float64), U)
    if "umbrella" not in memo:
        A = adjacency_matrix(F, n).astype(np.float64)
        W = sp.diags(safe_divide(1.0, np.asarray(A.sum(axis=1)).ravel())) @ A
        memo["umbrella"] = (W.tocsr(), boundary_vertices(F, n))
    W, boundary = memo["umbrella"]
    T[boundary | (count == 0)] = 0.0
    T *= tau
    return T, W


# --------------------------------------------------------------------------------------------
# the two denoisers


def _two_steps(V, F, filter_normals, options, normal_iterations, vertex_iterations, nb, ring,
               tangential):
    """Filter the normals with ``filter_normals(**options)``, then fit the vertices to them."""
    V, F = validate(V, F)
    _check_iterations(normal_iterations=normal_iterations, vertex_iterations=vertex_iterations)
    nb = _neighbours(F, len(V), nb, ring)
    N = filter_normals(V, F, iterations=normal_iterations, neighbours=nb, **options)
    return fit_vertices(V, F, N, iterations=vertex_iterations, neighbours=nb,
                        tangential=tangential)


def sun2007(
    V,
    F,
    *,
    threshold=0.4,
    normal_iterations=20,
    vertex_iterations=50,
    neighbours=None,
    ring="vertex",
    tangential=0.0,
):
    """Sun, Rosin, Martin & Langbein (2007): thresholded normal filtering, then vertex updating.

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices (not modified).
    F : (m, 3) int array
    threshold : float
        ``T`` in [−1, 1) of :func:`filter_normals_sun` (the paper's range is [0, 1)).
    normal_iterations : int
        ``n1`` of the paper, >= 0.
    vertex_iterations : int
        ``n2`` of the paper, >= 0.
    neighbours : FaceNeighbours, optional
        From :func:`face_neighbours`, to reuse across calls.
    ring : {"vertex", "edge"}
        Neighbourhood when ``neighbours`` is not given; the paper's choice is "vertex".
    tangential : float
        The tangential relaxation of :func:`fit_vertices` in the vertex update (0, the
        default, is the paper's update).

    Returns
    -------
    V_denoised : (n, 3) float64 array

    Notes
    -----
    Defaults ``T = 0.4``, ``n1 = 20``, ``n2 = 50`` on the vertex neighbourhood: to our knowledge
    the defaults of the authors' program (MDenoise), not checked against its source; the paper
    tunes T per model (lower for strong noise on smooth shapes, higher for shallow features).
    ``tests/test_denoise.py`` checks that these defaults denoise a noisy sphere and keep a
    noisy box's edges; ``bench/denoise.py --tune`` shows how far they are from the best T.

    Examples
    --------
    >>> from meshlap import shapes, noise, metrics
    >>> V, F = shapes.sphere(subdivisions=4)
    >>> Vn = noise.add_gaussian_noise(V, F, 0.003, seed=1)
    >>> bool(metrics.vertex_rms(sun2007(Vn, F), V) < metrics.vertex_rms(Vn, V))
    True
    """
    return _two_steps(
        V, F, filter_normals_sun, {"threshold": threshold},
        normal_iterations, vertex_iterations, neighbours, ring, tangential,
    )  # fmt: skip


def bilateral_normal(
    V,
    F,
    *,
    sigma_s=0.35,
    sigma_c=None,
    normal_iterations=40,
    vertex_iterations=30,
    neighbours=None,
    ring="vertex",
    tangential=0.0,
):
    """Zheng, Fu, Au & Tai (2011): bilateral filtering of the face normals, then vertex updating.

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices (not modified).
    F : (m, 3) int array
    sigma_s : float
        Range width of :func:`filter_normals_bilateral` (on ``‖n_i − n_j‖``), > 0.
    sigma_c : float, optional
        Spatial width, a length; default the mean distance between adjacent face centroids.
    normal_iterations : int
        Normal-filtering iterations, >= 0.
    vertex_iterations : int
        Vertex-update iterations, >= 0.
    neighbours, ring, tangential
        As in :func:`sun2007`.

    Returns
    -------
    V_denoised : (n, 3) float64 array

    Notes
    -----
    Defaults: ``σ_s = 0.35`` (the paper recommends about 0.2-0.6), ``σ_c`` as the paper, the
    vertex ring, 40 normal + 30 vertex iterations (the paper sets them per model; these were
    measured on the noisy boxes of ``bench/denoise.py``). With noisy normals as the range guide,
    ``‖n_i − n_j‖`` on a flat side is of the order of σ_s, so each pass removes only part of the
    noise: on a 60k-face box at σ = 0.13 edge the mean normal error is 0.82° at 20 + 10
    iterations, 0.51° at 20 + 30, 0.34° at 40 + 30, 0.30° at 60 + 30 (Sun et al. 0.38°, MeshLab's
    best 0.59°), and 0.34-0.37° for σ_s from 0.25 to 0.4. Only the local scheme is implemented.
    """
    return _two_steps(
        V, F, filter_normals_bilateral, {"sigma_s": sigma_s, "sigma_c": sigma_c},
        normal_iterations, vertex_iterations, neighbours, ring, tangential,
    )  # fmt: skip


def guided_normal(
    V,
    F,
    *,
    sigma_s=0.35,
    sigma_c=None,
    normal_iterations=20,
    vertex_iterations=30,
    neighbours=None,
    tangential=0.0,
):
    """Zhang, Deng, Zhang, Bouaziz & Liu (2015), *Guided mesh normal filtering* (Computer
    Graphics Forum 34(7)): guided filtering of the face normals, then vertex updating.

    Parameters
    ----------
    V : (n, 3) float array
        The noisy vertices (not modified).
    F : (m, 3) int array
    sigma_s : float
        Range width of :func:`~meshlap.normal_filters.filter_normals_guided` (on the guidance
        normals' difference ``‖g_i − g_j‖``; the paper's ``σ_r``), > 0.
    sigma_c : float, optional
        Spatial width, a length; default the mean distance between adjacent face centroids.
    normal_iterations : int
        Normal-filtering iterations (the guidance recomputed each time), >= 0.
    vertex_iterations : int
        Vertex-update iterations, >= 0.
    neighbours : FaceNeighbours, optional
        From :func:`~meshlap.normal_filters.face_neighbours` (the vertex ring), to reuse.
    tangential : float
        As in :func:`sun2007`.

    Returns
    -------
    V_denoised : (n, 3) float64 array

    Examples
    --------
    >>> from meshlap import shapes, noise, metrics
    >>> V, F = shapes.box(n=8)
    >>> Vn = noise.add_gaussian_noise(V, F, 0.005, seed=1, direction="normal")
    >>> P = guided_normal(Vn, F)
    >>> before = metrics.normal_angle_error(Vn, V, F).mean()
    >>> bool(metrics.normal_angle_error(P, V, F).mean() < before)
    True
    """
    return _two_steps(
        V, F, filter_normals_guided, {"sigma_s": sigma_s, "sigma_c": sigma_c},
        normal_iterations, vertex_iterations, neighbours, "vertex", tangential,
    )  # fmt: skip
