"""How far a mesh is from a reference: errors of a denoised mesh against its clean original.

Every metric compares a mesh ``V`` with a reference ``V_ref`` (the clean mesh, the exact
vertex-by-vertex ground truth when ``V`` was made from it by noise and denoising) and is 0 (or,
for the volume, 1) when the two are identical. Lengths are relative to the reference's
bounding-box diagonal ``D = ‖max(V_ref) − min(V_ref)‖``, so the numbers are those of the noise
level α of :func:`meshlap.noise.add_gaussian_noise` and compare across meshes; angles are in
degrees.

* :func:`vertex_rms` — ``sqrt(mean_i ‖v_i − v_ref,i‖²) / D`` (units of D);
* :func:`normal_angle_error` — the angle between corresponding unit face normals, per face
  (degrees);
* :func:`hausdorff` — the symmetric Hausdorff distance between the two surfaces (units of D);
* :func:`chamfer` — the mean of the two mean surface-to-surface distances (units of D);
  :func:`surface_distance` returns both, with the two directed parts;
* :func:`volume_ratio` — the enclosed volume over the reference's (1 when nothing shrank);
* :func:`sharp_faces` — the faces on edges whose dihedral angle exceeds a threshold, to
  restrict the normal error to the features.

And the measures of one surface, or of a deformation against its input, that sections 5-6 plot
along a smoothing run (no reference needed): :func:`enclosed_volume`, :func:`mean_dihedral_angle`
(roughness), :func:`plane_rms` (flatness), :func:`tangential_share` (drift) and :func:`measures`,
which gathers them (fold-overs: :func:`meshlap.geometry.flipped_faces`).

The surface distances are exact point-to-triangle distances from area-uniform seeded samples of
one surface to the other (the nearest triangles found with ``scipy.spatial.cKDTree`` and a
bound that makes the answer exact, :func:`point_surface_distance`), so they do not carry the
sampling spacing as a bias the way point-cloud (sample-to-sample) distances do.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from meshlap._arrays import cross_rows, memo_by_content, safe_divide
from meshlap.errors import DegenerateFaceWarning, MeshError, MeshWarning, plural
from meshlap.geometry import (
    bounding_box_diagonal,
    face_areas,
    face_normals,
    vertex_mean_squared_edge_length,
    vertex_normals,
)
from meshlap.topology import closed_and_wound as _closure
from meshlap.topology import manifold_edge_faces as _edge_face_pairs
from meshlap.topology import orient_faces, winding_conflicts
from meshlap.validation import (
    check_choice,
    check_extent,
    check_faces,
    check_integer,
    check_number,
    check_seed,
    check_vertices,
    validate,
)

__all__ = [
    "vertex_rms",
    "normal_angle_error",
    "sample_surface",
    "point_surface_distance",
    "SurfaceDistance",
    "surface_distance",
    "hausdorff",
    "chamfer",
    "enclosed_volume",
    "outward_faces",
    "volume_ratio",
    "dihedral_angles",
    "sharp_faces",
    "mean_dihedral_angle",
    "plane_rms",
    "tangential_share",
    "measures",
]

#: Area-uniform samples drawn on each surface by the distance metrics (plus its vertices for
#: the Hausdorff maximum). At 50k samples on a unit-area surface they are ~0.005 apart; the
#: distances themselves are exact, only the maximum and the mean are estimated from them.
SAMPLES = 50_000


def _pair(V, V_ref, F, *, other="V_ref"):
    """Validate a mesh and a second set of positions (named ``other`` in messages) on the same
    faces, with the same number of vertices."""
    V, F = validate(V, F)
    V_ref = check_vertices(V_ref, name=other)
    if V_ref.shape != V.shape:
        raise MeshError(f"{other}: shape {V_ref.shape}, expected {V.shape} like the mesh")
    return V, V_ref, F


def _diagonal(V_ref):
    D = bounding_box_diagonal(V_ref)
    if D == 0.0:
        raise MeshError("V_ref: all vertices coincide (bounding-box diagonal 0)")
    return D


def vertex_rms(V, V_ref):
    """Root-mean-square vertex displacement, relative to the reference's bounding-box diagonal.

    ``sqrt((1/n) Σ_i ‖v_i − v_ref,i‖²) / D`` with ``D`` the bounding-box diagonal of ``V_ref``.
    For isotropic noise of level α (σ = α D per coordinate) its expected square is ``3 α²``.
    It counts tangential drift as error although the surface does not change: two thirds of
    isotropic noise is tangential, and the normal-filtering denoisers move vertices along the
    normals only, so on such noise their vertex RMS falls little (level-5 sphere, α = 0.002:
    3.5e-3 → 2.8e-3) while the normal error falls 25-fold; read it beside
    :func:`surface_distance` and :func:`normal_angle_error`.

    Parameters
    ----------
    V, V_ref : (n, 3) float arrays
        Corresponding vertices (same order).

    Returns
    -------
    rms : float
        Dimensionless (units of D), ``>= 0``; 0 iff the vertices are identical.

    Examples
    --------
    >>> vertex_rms([[0, 0, 0], [1, 0, 0.5]], [[0, 0, 0], [1, 0, 0]])  # D = 1; one of two moves 0.5
    0.3535533905932738
    """
    V = check_vertices(V)
    V_ref = check_vertices(V_ref, name="V_ref")
    if V_ref.shape != V.shape:
        raise MeshError(f"V_ref: shape {V_ref.shape}, expected {V.shape} like V")
    if not len(V):
        raise MeshError("V: no vertices")
    return float(np.sqrt(np.mean(np.sum((V - V_ref) ** 2, axis=1))) / _diagonal(V_ref))


def _angle_between(N1, N2):
    """Angle in degrees between rows of two arrays of vectors, by atan2 (accurate near 0)."""
    cross = np.linalg.norm(cross_rows(N1, N2), axis=1)
    return np.degrees(np.arctan2(cross, np.einsum("ij,ij->i", N1, N2)))


def normal_angle_error(V, V_ref, F):
    """Angle between each face's unit normal and the same face's normal on the reference.

    Parameters
    ----------
    V, V_ref : (n, 3) float arrays
        Corresponding vertices.
    F : (m, 3) int array
        The faces, shared by both meshes.

    Returns
    -------
    angle : (m,) float64 array
        Degrees in [0, 180], ``atan2(‖n × n_ref‖, n · n_ref)`` (accurate for small angles, where
        ``arccos`` of the dot product loses half the digits). Callers take the mean (the field's
        usual "mean normal error") or the maximum, possibly over :func:`sharp_faces` only.
        A face with zero area in either mesh has no normal: it gets 90° (no information) and a
        :class:`~meshlap.errors.DegenerateFaceWarning` with the count.

    Examples
    --------
    >>> V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> W = V.copy(); W[2] = [0, np.cos(0.5), np.sin(0.5)]  # the face turned by 0.5 rad about x
    >>> float(np.radians(normal_angle_error(W, V, [[0, 1, 2]]))[0])
    0.5
    """
    V, V_ref, F = _pair(V, V_ref, F)
    N = face_normals(V, F)
    N_ref = face_normals(V_ref, F)
    angle = _angle_between(N, N_ref)
    bad = ~(N.any(axis=1) & N_ref.any(axis=1))
    if bad.any():
        warnings.warn(
            f"normal_angle_error: {plural(int(bad.sum()), 'face')} with zero area set to 90°",
            DegenerateFaceWarning,
            stacklevel=2,
        )
        angle[bad] = 90.0
    return angle


# --------------------------------------------------------------------------------------------
# surface distances


def sample_surface(V, F, count, *, seed=0):
    """Points drawn uniformly by area on the surface (seeded).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    count : int
        Number of points, ``>= 0``.
    seed : int
        Seed of ``numpy.random.default_rng``: the same seed gives the same points.

    Returns
    -------
    P : (count, 3) float64 array
    face : (count,) int64 array
        The face each point lies on (chosen with probability ∝ its area; the barycentric
        coordinates are uniform on the triangle by the reflection ``(u, v) → (1 − u, 1 − v)``
        of the points with ``u + v > 1``).
    """
    V, F = validate(V, F)
    count = check_integer("count", count, low=0)
    seed = check_seed(seed)
    area = face_areas(V, F)
    total = np.cumsum(area)
    if total[-1] <= 0.0:
        raise MeshError("F: every face has zero area, nothing to sample")
    rng = np.random.default_rng(seed)
    face = np.searchsorted(total, rng.random(count) * total[-1], side="right")
    face = np.minimum(face, len(F) - 1)  # rounding at the very top of the cumulative sum
    uv = rng.random((count, 2))
    flip = uv.sum(axis=1) > 1.0
    uv[flip] = 1.0 - uv[flip]
    A, B, C = (V[F[face, k]] for k in range(3))
    return A + uv[:, :1] * (B - A) + uv[:, 1:] * (C - A), face.astype(np.int64)


def _closest_on_triangles(P, A, B, C):
    """Closest point to each ``P[i]`` on the triangle ``(A[i], B[i], C[i])``, all (k, 3).

    The Voronoi-region test of Ericson, *Real-Time Collision Detection* (2005), §5.1.5,
    evaluated for every region at once; a region that comes earlier in his sequence of tests
    wins, so the overrides below run in the reverse order.
    """
    ab, ac, ap = B - A, C - A, P - A
    bp, cp = P - B, P - C

    def dot(x, y):
        return np.einsum("ij,ij->i", x, y)

    d1, d2 = dot(ab, ap), dot(ac, ap)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    denom = va + vb + vc
    Q = A + ab * safe_divide(vb, denom)[:, None] + ac * safe_divide(vc, denom)[:, None]
    e43, e56 = d4 - d3, d5 - d6
    on_bc = (va <= 0) & (e43 >= 0) & (e56 >= 0)
    Q[on_bc] = (B + (C - B) * safe_divide(e43, e43 + e56)[:, None])[on_bc]
    on_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    Q[on_ac] = (A + ac * safe_divide(d2, d2 - d6)[:, None])[on_ac]
    at_c = (d6 >= 0) & (d5 <= d6)
    Q[at_c] = C[at_c]
    on_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    Q[on_ab] = (A + ab * safe_divide(d1, d1 - d3)[:, None])[on_ab]
    at_b = (d3 >= 0) & (d4 <= d3)
    Q[at_b] = B[at_b]
    at_a = (d1 <= 0) & (d2 <= 0)
    Q[at_a] = A[at_a]
    return Q


#: Point-triangle pairs evaluated at once by :func:`point_surface_distance` (~100 MB of
#: temporaries at most).
PAIR_BLOCK = 1 << 18


def _pair_distances(P, T, owner, face):
    """Exact distance from ``P[owner[i]]`` to triangle ``T[face[i]]``, in blocks of pairs."""
    d = np.empty(owner.size)
    for s in range(0, owner.size, PAIR_BLOCK):
        o, f = owner[s : s + PAIR_BLOCK], face[s : s + PAIR_BLOCK]
        Q = _closest_on_triangles(P[o], T[f, 0], T[f, 1], T[f, 2])
        d[s : s + PAIR_BLOCK] = np.linalg.norm(P[o] - Q, axis=1)
    return d


def _keep_nearest(best, where, owner, face, d):
    """Lower ``best``/``where`` (in place) to each owner's nearest candidate; owners sorted."""
    start = np.flatnonzero(np.concatenate(([True], owner[1:] != owner[:-1])))
    low = np.minimum.reduceat(d, start)
    hit = np.flatnonzero(d == np.repeat(low, np.diff(np.append(start, d.size))))
    first = hit[np.concatenate(([True], owner[hit][1:] != owner[hit][:-1]))]
    o = owner[first]
    closer = d[first] < best[o]
    best[o[closer]] = d[first][closer]
    where[o[closer]] = face[first][closer]


#: Quantiles of the faces' reach that split them into the groups of the exact pass.
REACH_QUANTILES = (0.5, 0.8, 0.95, 0.99, 1.0)


def point_surface_distance(P, V, F, *, k=8):
    """Exact Euclidean distance from each point to a triangle mesh (the nearest point on it).

    First the faces whose centroids are the ``k`` nearest to the point
    (``scipy.spatial.cKDTree``) are candidates: the exact point-to-triangle distance to each is
    computed and the smallest, ``d``, kept. A face whose centroid lies farther than ``d + r``
    (``r`` its reach, the largest distance from its centroid to a corner) lies entirely beyond
    ``d``. So a point whose k-th centroid is beyond ``d`` plus the largest reach is done; for the
    others, the faces are split by reach into a few groups (at quantiles 50, 80, 95, 99 and
    100 %), each with its own tree, and every face of a group whose centroid is within
    ``d + (the group's largest reach)`` (a ball query) is tried as well. The answer is
    therefore exact, whatever the triangulation; only the work depends on it.

    Parameters
    ----------
    P : (p, 3) float array
    V : (n, 3) float array
    F : (m, 3) int array
    k : int
        Candidate faces per point in the first pass (the result does not depend on it).

    Returns
    -------
    distance : (p,) float64 array
        In ``V``'s units.
    face : (p,) int64 array
        A face that realises it.
    """
    V, F = validate(V, F)
    P = check_vertices(P, name="P")
    k = check_integer("k", k, low=1)
    T = V[F]  # (m, corner, xyz)
    centroid = T.mean(axis=1)
    reach = np.sqrt(np.max(np.sum((T - centroid[:, None]) ** 2, axis=2), axis=1))
    m, p = len(F), len(P)
    k = min(k, m)
    best = np.full(p, np.inf)
    where = np.zeros(p, dtype=np.int64)
    if not p:
        return best, where
    dist_c, cand = cKDTree(centroid).query(P, k=k)
    dist_c, cand = dist_c.reshape(p, k), cand.reshape(p, k)
    owner = np.repeat(np.arange(p), k)
    face = cand.ravel().astype(np.int64)
    _keep_nearest(best, where, owner, face, _pair_distances(P, T, owner, face))
    if k == m:
        return best, where
    margin = 1.0 + 1e-9  # so that rounding in the bound never skips a face
    todo = np.flatnonzero(dist_c[:, -1] <= (best + reach.max()) * margin)
    if not todo.size:
        return best, where
    bounds = np.unique(np.quantile(reach, REACH_QUANTILES))
    group = np.searchsorted(bounds, reach)  # faces with reach in (bounds[g-1], bounds[g]]
    for g, bound in enumerate(bounds):
        faces = np.flatnonzero(group == g)
        if not faces.size:
            continue
        tree = cKDTree(centroid[faces])
        for s in range(0, todo.size, 4096):  # ball lists are Python objects: keep them short
            rows = todo[s : s + 4096]
            balls = tree.query_ball_point(P[rows], (best[rows] + bound) * margin)
            sizes = np.fromiter(map(len, balls), dtype=np.int64, count=len(balls))
            if not sizes.sum():
                continue
            owner = np.repeat(rows, sizes)
            local = np.fromiter((f for b in balls for f in b), np.int64, count=int(sizes.sum()))
            face = faces[local]
            _keep_nearest(best, where, owner, face, _pair_distances(P, T, owner, face))
    return best, where


@dataclass(frozen=True)
class SurfaceDistance:
    """Distances between two surfaces, from samples of each to the other (units of ``D``).

    Attributes
    ----------
    hausdorff : float
        ``max(forward_max, backward_max)``: symmetric.
    chamfer : float
        ``(forward_mean + backward_mean) / 2``: symmetric.
    forward_max, forward_mean : float
        Over the samples of the mesh ``V``, distance to the reference surface.
    backward_max, backward_mean : float
        Over the samples of the reference, distance to ``V``'s surface.
    samples : int
        Area-uniform samples on each surface (the maxima also include the vertices).
    """

    hausdorff: float
    chamfer: float
    forward_max: float
    forward_mean: float
    backward_max: float
    backward_mean: float
    samples: int

    def __str__(self):
        return (
            f"Hausdorff {self.hausdorff:.4g} D, Chamfer {self.chamfer:.4g} D "
            f"(V→ref max {self.forward_max:.4g}, mean {self.forward_mean:.4g}; "
            f"ref→V max {self.backward_max:.4g}, mean {self.backward_mean:.4g}; "
            f"{self.samples} samples a side)"
        )


def surface_distance(V, V_ref, F, *, F_ref=None, samples=SAMPLES, seed=0):
    """Hausdorff and Chamfer distances between the surfaces ``(V, F)`` and ``(V_ref, F_ref)``.

    Each surface gets ``samples`` area-uniform points (:func:`sample_surface`, seeds ``seed``
    and ``seed + 1``); for every point the exact distance to the other surface is computed
    (:func:`point_surface_distance`). The two directed maxima also run over each mesh's
    vertices, where distances to a nearby smooth surface often peak. Everything is divided by
    the reference's bounding-box diagonal ``D``.

    Parameters
    ----------
    V : (n, 3) float array
    V_ref : (n_ref, 3) float array
        The reference vertices (any number: the surfaces need not share a triangulation).
    F : (m, 3) int array
        Faces of ``V``.
    F_ref : (m_ref, 3) int array, optional
        Faces of ``V_ref``; default ``F`` (the denoising case: one connectivity).
    samples : int
        Points per surface, ``>= 1``.
    seed : int

    Returns
    -------
    SurfaceDistance
        ``hausdorff`` (symmetric maximum) and ``chamfer`` (symmetric mean, not squared), in
        units of ``D``. Both are 0 for identical surfaces. They are estimates of the integrals
        and suprema over the surfaces from the samples: the mean's sampling error is about
        ``std(d) / √samples``, and the maximum can miss a peak narrower than the sample spacing.
    """
    V, F = validate(V, F)
    F_ref = F if F_ref is None else F_ref
    V_ref = check_vertices(V_ref, name="V_ref")
    F_ref = check_faces(F_ref, len(V_ref), name="F_ref")
    samples = check_integer("samples", samples, low=1, high=10**9)
    seed = check_seed(seed)
    D = _diagonal(V_ref)
    P, _ = sample_surface(V, F, samples, seed=seed)
    Q, _ = sample_surface(V_ref, F_ref, samples, seed=seed + 1)
    forward, _ = point_surface_distance(np.concatenate([P, V]), V_ref, F_ref)
    backward, _ = point_surface_distance(np.concatenate([Q, V_ref]), V, F)
    s = int(samples)
    fmax, bmax = forward.max() / D, backward.max() / D
    fmean, bmean = forward[:s].mean() / D, backward[:s].mean() / D
    return SurfaceDistance(
        hausdorff=float(max(fmax, bmax)),
        chamfer=float(0.5 * (fmean + bmean)),
        forward_max=float(fmax),
        forward_mean=float(fmean),
        backward_max=float(bmax),
        backward_mean=float(bmean),
        samples=s,
    )


def hausdorff(V, V_ref, F, *, F_ref=None, samples=SAMPLES, seed=0):
    """Symmetric Hausdorff distance between two surfaces, in units of ``V_ref``'s diagonal.

    ``max(sup_{p ∈ S} d(p, S_ref), sup_{q ∈ S_ref} d(q, S)) / D``, the suprema estimated over
    ``samples`` area-uniform points and the vertices of each surface, the distances exact.
    See :func:`surface_distance` (which returns it together with the Chamfer distance).

    Examples
    --------
    >>> from meshlap.shapes import plane_grid
    >>> V, F = plane_grid(nx=5, ny=5)  # the unit square, D = √2
    >>> W = V + [0.0, 0.0, 0.1]  # lifted by 0.1
    >>> round(hausdorff(W, V, F, samples=100) * 2**0.5, 12)
    0.1
    """
    return surface_distance(V, V_ref, F, F_ref=F_ref, samples=samples, seed=seed).hausdorff


def chamfer(V, V_ref, F, *, F_ref=None, samples=SAMPLES, seed=0):
    """Symmetric Chamfer distance: the mean of the two mean surface-to-surface distances.

    ``½ (mean_{p ∈ S} d(p, S_ref) + mean_{q ∈ S_ref} d(q, S)) / D`` over ``samples``
    area-uniform points of each surface (not squared distances; exact point-to-surface
    distances). See :func:`surface_distance`.
    """
    return surface_distance(V, V_ref, F, F_ref=F_ref, samples=samples, seed=seed).chamfer


# --------------------------------------------------------------------------------------------
# volume


def _signed_volumes(V, F, component=None):
    """``(1/6) Σ_f p0 · (p1 × p2)`` about the centroid, in total or per component."""
    P = V[F] - V.mean(axis=0)  # about the centroid: less cancellation far from the origin
    t = np.einsum("ij,ij->i", P[:, 0], cross_rows(P[:, 1], P[:, 2])) / 6.0
    return float(t.sum()) if component is None else np.bincount(component, t)


def outward_faces(V, F):
    """``F`` wound consistently, each closed component with its normals outward.

    Faces wound against their neighbours (:func:`meshlap.topology.winding_conflicts`) are
    rewound (:func:`meshlap.topology.orient_faces`) and each component whose enclosed volume is
    then negative is turned over. A consistently wound mesh is returned as it is (inward
    normals included: that is a choice, not an error).

    Returns
    -------
    F : (m, 3) int64 array
    rewound : int
        How many faces were flipped (0: ``F`` itself is returned).

    Raises
    ------
    MeshError
        A non-orientable component.
    """
    V, F = validate(V, F)
    if winding_conflicts(F) == 0:
        return F, 0
    Fo, flipped, component = orient_faces(F)
    inward = _signed_volumes(V, Fo, component) < 0
    turn = inward[component]
    Fo[turn] = Fo[turn][:, [0, 2, 1]]
    return Fo, int(np.count_nonzero(flipped != turn))


def enclosed_volume(V, F):
    """Signed volume enclosed by a closed triangle mesh.

    ``(1/6) Σ_f p0 · (p1 × p2)`` (the divergence theorem); positive for outward-facing normals,
    in ``V``'s units cubed, independent of the origin for a closed mesh. Faces wound against
    their neighbours would cancel each other's share: they are rewound first, each component
    outward (:func:`outward_faces`), with a :class:`~meshlap.errors.MeshWarning` saying how
    many.

    Raises
    ------
    MeshError
        The mesh has boundary edges (no enclosed volume), or is not orientable.

    Examples
    --------
    >>> from meshlap.shapes import sphere
    >>> V, F = sphere(subdivisions=5)
    >>> round(enclosed_volume(V, F) / (4 / 3 * np.pi), 3)
    0.999
    """
    V, F = validate(V, F)
    open_edges, wound = _closure(F)
    if open_edges:
        raise MeshError(
            f"F: the mesh has {plural(open_edges, 'boundary edge')}: no enclosed volume"
        )
    if wound:  # what outward_faces returns for consistently wound faces
        return _signed_volumes(V, F)
    Fo, rewound = outward_faces(V, F)
    if rewound:
        warnings.warn(MeshWarning(
            f"F: {plural(rewound, 'face')} of {len(F)} wound against their neighbours; "
            "enclosed_volume rewound them (each component outward)"), stacklevel=2)
    return _signed_volumes(V, Fo)


def volume_ratio(V, V_ref, F):
    """Enclosed volume of ``(V, F)`` over that of ``(V_ref, F)``: 1 when nothing shrank.

    Laplacian smoothing shrinks a closed surface (ratio < 1); the noise of
    :func:`meshlap.noise.add_gaussian_noise` leaves it unchanged in expectation (the volume is
    linear in each vertex separately and the draws are independent and centred).

    Raises
    ------
    MeshError
        An open mesh, or a reference with zero volume.
    """
    V, V_ref, F = _pair(V, V_ref, F)
    ref = enclosed_volume(V_ref, F)
    if not abs(ref) > 1e-12 * bounding_box_diagonal(V_ref) ** 3:
        raise MeshError("V_ref: the reference encloses zero volume (a flat, closed sheet?)")
    return enclosed_volume(V, F) / ref


# --------------------------------------------------------------------------------------------
# sharp features


def dihedral_angles(V, F):
    """Angle between the normals of the two faces of each interior edge, in degrees.

    Returns
    -------
    angle : (p,) float64 array
        0 where the surface is flat across the edge, 90 at a cube's edge; for the faces and edges
        of ``_edge_face_pairs`` (boundary and non-manifold edges have none).
    pairs : (p, 2) int64 array
        The two faces of each edge.
    """
    V, F = validate(V, F)
    N = face_normals(V, F)
    pairs, _ = _edge_face_pairs(F)
    return _angle_between(N[pairs[:, 0]], N[pairs[:, 1]]), pairs


RINGS = ("edge", "vertex")


def sharp_faces(V, F, angle, *, ring="edge"):
    """Faces next to a sharp edge: an edge whose dihedral angle exceeds ``angle`` degrees.

    Compute it on the clean mesh and use it to restrict :func:`normal_angle_error` to the
    features, where Laplacian smoothing fails and feature-preserving filters are meant to help.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    angle : float
        Threshold on the angle between the two faces' normals, degrees in [0, 180): 30 picks the
        edges of a box (90°) and not the creases of a finely triangulated smooth surface.
    ring : {"edge", "vertex"}
        "edge": the two faces of each sharp edge. "vertex": every face with a vertex on a sharp
        edge (a band one face wider, where noise filters also blur).

    Returns
    -------
    mask : (m,) bool array
    """
    V, F = validate(V, F)
    check_choice("ring", ring, RINGS)
    angle = check_number("angle", angle, low=0.0, high=180.0, high_open=True)
    dihedral, pairs = dihedral_angles(V, F)
    mask = np.zeros(len(F), dtype=bool)
    sharp = dihedral > angle
    if ring == "edge":
        mask[pairs[sharp].ravel()] = True
        return mask
    _, E = _edge_face_pairs(F)
    on_edge = np.zeros(len(V), dtype=bool)
    on_edge[E[sharp].ravel()] = True
    return on_edge[F].any(axis=1)


# --------------------------------------------------------------------------------------------
# measures along a smoothing run


def mean_dihedral_angle(V, F):
    """Mean angle between the normals of the two faces at every interior manifold edge.

    Returns
    -------
    float
        In radians: 0 for a plane, ≈ ``h/(√3 R)`` on a sphere of radius R with equilateral
        faces of edge h (the distance between neighbouring face centres over R); noise raises it.
        Edges next to a zero-area face, and edges with other than two faces, are left out.
    """
    V, F = validate(V, F)
    N = face_normals(V, F)
    pairs, _ = _edge_face_pairs(F)
    ok = np.any(N[pairs[:, 0]] != 0, axis=1) & np.any(N[pairs[:, 1]] != 0, axis=1)
    pairs = pairs[ok]
    if not len(pairs):
        return 0.0
    return float(np.radians(_angle_between(N[pairs[:, 0]], N[pairs[:, 1]])).mean())


def plane_rms(V):
    """RMS distance of the points to their least-squares plane (through the centroid, normal the
    singular vector of the smallest singular value)."""
    V = check_vertices(V)
    if not len(V):
        raise MeshError("V: no points, no plane")
    X = V - V.mean(axis=0)
    return float(np.linalg.svd(X, compute_uv=False)[-1] / np.sqrt(len(V)))


def tangential_share(V0, V1, F):
    """Share of the displacement ``V1 − V0`` that lies in the tangent planes of ``V0``.

    Returns
    -------
    float
        ``Σ‖d_t‖² / Σ‖d‖²`` with ``d_t = d − (d·n)n`` and ``n`` the area-weighted vertex normals
        of ``V0``; 0 for motion along the normals only (the cotangent flow, ``LP = −2Hn``), larger
        for the uniform operator, which also slides vertices towards their neighbours' mean.
    """
    V0, V1, F = _pair(V0, V1, F, other="V1")
    d = V1 - V0
    nrm = vertex_normals(V0, F)
    dn = np.einsum("ij,ij->i", d, nrm)
    total = float(np.sum(d * d))
    tangential = total - float(np.sum(dn * dn))
    return max(tangential, 0.0) / total if total > 0 else 0.0


def measures(V0, P, F):
    """What the report plots along a smoothing run: ``P`` against its input ``V0``.

    Returns
    -------
    dict
        ``dihedral``: :func:`mean_dihedral_angle` of ``P`` (radians); ``displacement``: mean
        ‖P − V0‖ over ``h̄`` (the input's root mean squared edge length); on a closed mesh
        ``volume``, on an open one ``area``: the enclosed volume or the surface area over the
        input's; on an open mesh also ``plane_rms``: :func:`plane_rms` of ``P`` over ``h̄`` (0
        for any flat result).
    """
    V0, P, F = _pair(V0, P, F, other="P")
    h, closed, v0, a0 = memo_by_content("measures_input", (V0, F), lambda: _input_scales(V0, F))
    out = {"dihedral": mean_dihedral_angle(P, F),
           "displacement": float(np.linalg.norm(P - V0, axis=1).mean()) / h}
    if closed:
        out["volume"] = enclosed_volume(P, F) / v0
    else:
        out["area"] = float(face_areas(P, F).sum() / a0)
        out["plane_rms"] = plane_rms(P) / h
    return out


def _input_scales(V0, F):
    """``(h̄, closed, volume or None, area or None)`` of :func:`measures`' input, kept per
    content (along a run it is the same input every step), with the refusals of measures."""
    check_extent(V0, F, what="V0")
    h2 = vertex_mean_squared_edge_length(V0, F)
    h = float(np.sqrt(h2[h2 > 0].mean()))
    if _closure(F)[0] == 0:
        v0 = enclosed_volume(V0, F)
        if not abs(v0) > 1e-12 * bounding_box_diagonal(V0) ** 3:
            raise MeshError("V0: the closed mesh encloses zero volume (a flat, closed sheet?): "
                            "no volume ratio")
        return h, True, v0, None
    return h, False, None, face_areas(V0, F).sum()
