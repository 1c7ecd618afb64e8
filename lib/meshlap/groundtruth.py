"""How far denoised meshes are from their clean original: the field's errors, fast, many at a time.

A denoising study measures thousands of results against one clean mesh; :class:`GroundTruth`
is built once for it (its quadrature points, their weights, an AABB tree of its triangles) and
:meth:`GroundTruth.errors` measures one result ``P`` (same faces) in a few milliseconds:

* ``surface_rms`` — the root mean square of the point-to-surface distance, both ways: from the
  result's surface to the clean one (``forward_rms``: noise left) and from the clean surface to
  the result's (``backward_rms``: shape lost), ``sqrt((forward² + backward²)/2)``. This is what
  a surface denoiser is for; it does not count a vertex sliding along the surface.
* ``hausdorff`` — the largest such distance either way (``forward_max``, ``backward_max``).
* ``normal`` — the mean, over faces, of the angle between the result's and the clean face
  normals in degrees (unsquared; ``normal_sharp`` over the faces at a crease when ``sharp`` is
  given).
* ``vertex_rms`` — ``sqrt(mean_i ‖p_i − v_i‖²)``: counts the tangential part of isotropic noise,
  which no surface denoiser should chase; reported, not for ranking.
* ``volume`` — the enclosed volume over the clean one's (closed meshes).

Every length is in units of ``l̄``, the clean mesh's mean edge length (:attr:`GroundTruth.lbar`),
the unit the field states noise in, so the numbers compare across meshes and with ``σ/l̄``.

The integrals use, on each triangle, the rule ``A (¾ f(c) + (1/12) Σ_corners f(v))``, exact for
quadratic ``f`` (the squared distance to a plane from a planar triangle on one side of it is
one), so the points are the vertices and the face centroids of each surface, weighted by area.
The distances are exact point-to-triangle distances (libigl's AABB tree,
``igl.point_mesh_squared_distance``; :func:`meshlap.metrics.point_surface_distance` gives the
same numbers, ``tests/test_groundtruth.py``, at about 15 times the cost). The maxima are over the
same points, so a peak inside a face can be missed (the distance to a plane is largest at a
corner of a planar triangle, so this matters only on curved parts).
"""

from __future__ import annotations

import warnings

import igl
import numpy as np

from meshlap._arrays import cross_rows, safe_divide
from meshlap.errors import DegenerateFaceWarning, plural
from meshlap.geometry import face_areas, face_normals, mean_edge_length
from meshlap.metrics import _angle_between, _signed_volumes, enclosed_volume
from meshlap.topology import boundary_edges, winding_conflicts
from meshlap.validation import check_vertices, validate

__all__ = ["GroundTruth"]


def _points(V, F, A=None):
    """The quadrature points (vertices, then centroids) of a surface and their area weights
    (``A`` the face areas, when already computed)."""
    A = face_areas(V, F) if A is None else A
    vertex_weight = np.bincount(F.ravel(), np.repeat(A / 12.0, 3), minlength=len(V))
    return np.concatenate([V, V[F].mean(axis=1)]), np.concatenate([vertex_weight, 0.75 * A])


class GroundTruth:
    """The clean mesh of a denoising experiment, ready to measure many results against.

    Parameters
    ----------
    V : (n, 3) float array
        The clean vertices.
    F : (m, 3) int array
        The faces, shared by every result measured.
    sharp : (m,) bool array, optional
        Faces at a crease (e.g. :func:`meshlap.metrics.sharp_faces`): their normal error is
        also reported alone.

    Attributes
    ----------
    lbar : float
        The clean mesh's mean edge length, the unit of every length reported.
    closed : bool
        Whether the mesh has no boundary (the volume ratio is reported then).

    Examples
    --------
    >>> from meshlap import shapes
    >>> V, F = shapes.sphere(subdivisions=3)
    >>> truth = GroundTruth(V, F)
    >>> e = truth.errors(1.01 * V)  # 1 % larger: every point 0.01 off the unit sphere
    >>> round(e["surface_rms"] * truth.lbar, 3), round(e["normal"], 6)
    (0.01, 0.0)
    """

    def __init__(self, V, F, *, sharp=None):
        V, F = validate(V, F)
        self.V, self.F = V, F
        self.lbar = mean_edge_length(V, F)
        if not self.lbar > 0:
            raise ValueError("V: the clean mesh has no edge of positive length")
        self.closed = not len(boundary_edges(F))
        self._tree = igl.AABB()
        self._tree.init(V, F)
        self._points, self._weights = _points(V, F)
        self._normals = face_normals(V, F)
        self._volume = enclosed_volume(V, F) if self.closed else None
        # a closed mesh wound consistently: its enclosed volume is the plain signed sum for
        # every P on its faces (metrics.enclosed_volume checks the winding, a sort, each call)
        self._wound = self.closed and winding_conflicts(F) == 0
        if sharp is not None:
            sharp = np.asarray(sharp, dtype=bool)
            if sharp.shape != (len(F),):
                raise ValueError(f"sharp: shape {sharp.shape}, expected ({len(F)},)")
            sharp = sharp if sharp.any() else None
        self.sharp = sharp

    def errors(self, P):
        """The errors of the result ``P`` (n, 3) (the same faces) against the clean mesh.

        Returns
        -------
        dict of float
            ``surface_rms``, ``forward_rms``, ``backward_rms``, ``hausdorff``,
            ``forward_max``, ``backward_max``, ``vertex_rms`` (over ``lbar``), ``normal``
            (degrees; ``normal_sharp`` and ``normal_flat`` with ``sharp``), ``volume``
            (closed meshes).
        """
        P = check_vertices(P, source="P")
        if P.shape != self.V.shape:
            raise ValueError(f"P: shape {P.shape}, expected {self.V.shape} (the clean mesh's)")
        F = self.F
        # the faces' cross products once, for the areas and the unit normals (the arithmetic of
        # geometry.face_areas and face_normals, so the numbers are theirs to the bit)
        T = P[F]
        cross = cross_rows(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0])
        length = np.linalg.norm(cross, axis=1)
        Q, w = _points(P, F, 0.5 * length)
        forward = self._tree.squared_distance(self.V, F, Q)[0]
        backward = igl.point_mesh_squared_distance(self._points, P, F)[0]
        l2 = self.lbar**2
        fwd = float(np.sqrt(max(w @ forward, 0.0) / max(w.sum(), 1e-300) / l2))
        bwd = float(np.sqrt(max(self._weights @ backward, 0.0) / self._weights.sum() / l2))
        angle = self._angles(safe_divide(cross, length[:, None]))
        out = {
            "surface_rms": float(np.sqrt(0.5 * (fwd**2 + bwd**2))),
            "forward_rms": fwd,
            "backward_rms": bwd,
            "forward_max": float(np.sqrt(forward.max() / l2)),
            "backward_max": float(np.sqrt(backward.max() / l2)),
            "vertex_rms": float(np.sqrt(np.mean(np.sum((P - self.V) ** 2, axis=1)) / l2)),
            "normal": float(angle.mean()),
        }
        out["hausdorff"] = max(out["forward_max"], out["backward_max"])
        if self.sharp is not None:
            out["normal_sharp"] = float(angle[self.sharp].mean())
            out["normal_flat"] = float(angle[~self.sharp].mean()) if (~self.sharp).any() else 0.0
        if self._volume:
            volume = _signed_volumes(P, F) if self._wound else enclosed_volume(P, F)
            out["volume"] = float(volume / self._volume)
        return out

    def _angles(self, N):
        """:func:`meshlap.metrics.normal_angle_error` of a result whose unit face normals are
        ``N``, against the clean normals computed once."""
        angle = _angle_between(N, self._normals)
        bad = ~(N.any(axis=1) & self._normals.any(axis=1))
        if bad.any():
            warnings.warn(f"normal_angle_error: {plural(int(bad.sum()), 'face')} with zero area "
                          "set to 90°", DegenerateFaceWarning, stacklevel=3)
            angle[bad] = 90.0
        return angle
