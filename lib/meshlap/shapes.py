"""Procedural meshes whose exact geometry and curvature are known in closed form.

Each builder returns ``(V, F)`` with ``V`` an ``(n, 3)`` C-contiguous float64 array and ``F`` an
``(m, 3)`` int64 array, faces counter-clockwise seen from outside (outward normals on closed
surfaces). The builders are deterministic: the same arguments give the same bytes on every call.
Nothing here loops over vertices or faces in Python.

Curvature sign convention (the project's): with outward unit normal ``n``, the mean curvature
``H = (k1 + k2) / 2`` is positive on convex surfaces, so ``L x = -2 H n``; the Gaussian curvature
``K = k1 k2`` is sign-independent. The sphere has ``H = 1/r``, ``K = 1/r**2``.

Builders
--------
sphere, ellipsoid, torus, plane_grid, cylinder_open : analytic truth available
bumpy_cube : closed genus-0 test surface, no analytic curvature
box, capped_cylinder : closed, with sharp 90° creases, irregularly triangulated (denoising truth)

``PROCEDURAL`` maps a name to a zero-argument builder with defaults sized for the report's quick
mode (a few thousand faces); ``procedural(name, **params)`` overrides those defaults.
"""

from __future__ import annotations

import functools

import numpy as np

from meshlap.topology import edge_keys, halfedges
from meshlap.validation import check_vertices

__all__ = [
    "PROCEDURAL",
    "UnknownShapeError",
    "box",
    "bumpy_cube",
    "capped_cylinder",
    "cylinder_curvature",
    "cylinder_open",
    "ellipsoid",
    "ellipsoid_curvature",
    "ellipsoid_point",
    "plane_grid",
    "procedural",
    "sphere",
    "sphere_curvature",
    "uv_sphere",
    "torus",
    "torus_curvature",
]


def _out(V, F):
    """The output contract: C-contiguous float64 vertices, int64 faces."""
    return np.ascontiguousarray(V, dtype=np.float64), np.ascontiguousarray(F, dtype=np.int64)


def _check_positive(source, **values):
    for name, value in values.items():
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{source}: {name} must be a positive finite number, got {value!r}")


def _check_int(source, minimum, **values):
    for name, value in values.items():
        if int(value) != value or value < minimum:
            raise ValueError(f"{source}: {name} must be an integer >= {minimum}, got {value!r}")


# --------------------------------------------------------------------------------------------
# Sphere and ellipsoid
# --------------------------------------------------------------------------------------------

_PHI = (1.0 + np.sqrt(5.0)) / 2.0

# Vertices (0, ±1, ±φ) and their cyclic permutations; faces listed counter-clockwise from
# outside (tests/test_shapes.py checks every face normal points away from the origin).
_ICO_V = np.array(
    [
        [-1, _PHI, 0], [1, _PHI, 0], [-1, -_PHI, 0], [1, -_PHI, 0],
        [0, -1, _PHI], [0, 1, _PHI], [0, -1, -_PHI], [0, 1, -_PHI],
        [_PHI, 0, -1], [_PHI, 0, 1], [-_PHI, 0, -1], [-_PHI, 0, 1],
    ],
    dtype=np.float64,
)  # fmt: skip
_ICO_F = np.array(
    [
        [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
        [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
        [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
        [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
    ],
    dtype=np.int64,
)  # fmt: skip


@functools.lru_cache(maxsize=4)
def _unit_icosphere(subdivisions):
    """Unit icosphere as read-only arrays (cached: the report builds the same levels repeatedly)."""
    V = _ICO_V / np.linalg.norm(_ICO_V, axis=1, keepdims=True)
    F = _ICO_F
    for _ in range(subdivisions):
        m = len(F)
        # One new vertex per undirected edge; halfedge k*m+f is opposite corner k of face f.
        H = halfedges(F)
        key, inv = np.unique(edge_keys(H[:, 0], H[:, 1], len(V)), return_inverse=True)
        E = np.stack([key // len(V), key % len(V)], axis=1)
        mid = len(V) + inv.reshape(3, m)  # mid[k, f]: midpoint of the edge opposite corner k
        P = V[E[:, 0]] + V[E[:, 1]]
        # Projecting every level (not only the last) keeps the triangles close to equilateral.
        V = np.concatenate([V, P / np.linalg.norm(P, axis=1, keepdims=True)], axis=0)
        m0, m1, m2 = mid
        F = np.concatenate(
            [
                np.stack([F[:, 0], m2, m1], axis=1),
                np.stack([F[:, 1], m0, m2], axis=1),
                np.stack([F[:, 2], m1, m0], axis=1),
                np.stack([m0, m1, m2], axis=1),
            ],
            axis=0,
        )
    # A final renormalisation puts every vertex on the sphere to the last bit.
    V = V / np.linalg.norm(V, axis=1, keepdims=True)
    V.setflags(write=False)
    F.setflags(write=False)
    return V, F


def sphere(*, radius=1.0, subdivisions=3):
    """Icosphere: the icosahedron, midpoint-subdivided and projected onto the sphere.

    Parameters
    ----------
    radius : float
        Sphere radius r > 0.
    subdivisions : int
        Levels of 1-to-4 subdivision, >= 0. Level s has ``10*4**s + 2`` vertices and
        ``20*4**s`` faces (s = 3: 642 / 1280, s = 4: 2562 / 5120).

    Returns
    -------
    V : (10*4**s + 2, 3) float64 array
        Every vertex has norm ``radius`` to rounding (|‖v‖ − r| ≲ 1e-16 r).
    F : (20*4**s, 3) int64 array
        Counter-clockwise seen from outside; χ = 2.

    Examples
    --------
    >>> V, F = sphere(radius=2.0, subdivisions=2)
    >>> V.shape, F.shape
    ((162, 3), (320, 3))
    """
    _check_positive("sphere", radius=radius)
    _check_int("sphere", 0, subdivisions=subdivisions)
    V, F = _unit_icosphere(int(subdivisions))
    return _out(V * radius, F.copy())


def sphere_curvature(V, radius):
    """Exact curvature of the sphere of radius r at the vertices V.

    Returns
    -------
    H : (n,) float64 array, all ``1/r`` (positive: outward normals, see module docstring)
    K : (n,) float64 array, all ``1/r**2``
    """
    n = len(check_vertices(V))
    return np.full(n, 1.0 / radius), np.full(n, 1.0 / radius**2)


def ellipsoid(*, a=1.0, b=0.8, c=0.6, subdivisions=3):
    """Ellipsoid x²/a² + y²/b² + z²/c² = 1: the unit icosphere mapped by diag(a, b, c).

    A positive diagonal map keeps the orientation, so faces stay outward; vertices satisfy the
    implicit equation to rounding. Same counts as ``sphere(subdivisions=...)``, χ = 2.

    Parameters
    ----------
    a, b, c : float
        Semi-axes along x, y, z, each > 0.
    subdivisions : int

    Returns
    -------
    V : (n, 3) float64 array
    F : (m, 3) int64 array
    """
    _check_positive("ellipsoid", a=a, b=b, c=c)
    _check_int("ellipsoid", 0, subdivisions=subdivisions)
    V, F = _unit_icosphere(int(subdivisions))
    return _out(V * np.array([a, b, c], dtype=np.float64), F.copy())


def ellipsoid_point(a, b, c, u, v):
    """Point of the standard parametrisation p(u, v) = (a cos u sin v, b sin u sin v, c cos v).

    Parameters
    ----------
    a, b, c : float
    u, v : array_like, broadcastable
        Longitude u ∈ [0, 2π), colatitude v ∈ [0, π].

    Returns
    -------
    P : (..., 3) float64 array
    """
    u, v = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
    sv = np.sin(v)
    return np.stack([a * np.cos(u) * sv, b * np.sin(u) * sv, c * np.cos(v)], axis=-1)


def ellipsoid_curvature(V, a, b, c):
    """Exact mean and Gaussian curvature of the ellipsoid x²/a² + y²/b² + z²/c² = 1 at V.

    With ``S = x²/a⁴ + y²/b⁴ + z²/c⁴`` (``sqrt(S)`` is the length of half the gradient of the
    implicit function):

        K = 1 / (a² b² c² S²)
        H = (a² + b² + c² − x² − y² − z²) / (2 a² b² c² S^{3/2})

    H is positive (outward normals, the module's convention). Checks: a = b = c = r gives
    H = 1/r, K = 1/r²; at (a, 0, 0) the principal curvatures are a/b² and a/c², so
    H = a(b² + c²)/(2 b² c²) and K = a²/(b² c²). tests/test_shapes.py verifies both formulas
    against the second fundamental form of the parametrisation by finite differences.

    Parameters
    ----------
    V : (n, 3) float array
        Points on the ellipsoid (the formulas are not meaningful off it).
    a, b, c : float

    Returns
    -------
    H : (n,) float64 array
    K : (n,) float64 array
    """
    V = check_vertices(V)
    x2, y2, z2 = V[:, 0] ** 2, V[:, 1] ** 2, V[:, 2] ** 2
    S = x2 / a**4 + y2 / b**4 + z2 / c**4
    abc2 = (a * b * c) ** 2
    K = 1.0 / (abc2 * S**2)
    H = (a**2 + b**2 + c**2 - x2 - y2 - z2) / (2.0 * abc2 * S**1.5)
    return H, K


# --------------------------------------------------------------------------------------------
# Periodic grids: torus and open cylinder
# --------------------------------------------------------------------------------------------


def _grid_faces(nu, nv, wrap_u, wrap_v):
    """Faces of an nu × nv vertex grid (index i*nv + j), periodic in i / j if wrap_u / wrap_v.

    Each quad (i, j), (i+1, j), (i+1, j+1), (i, j+1) is split into two triangles that are
    counter-clockwise when the parameter plane (i, j) is seen with i to the right, j up.
    """
    nuq = nu if wrap_u else nu - 1
    nvq = nv if wrap_v else nv - 1
    i = np.arange(nuq, dtype=np.int64)[:, None]
    j = np.arange(nvq, dtype=np.int64)[None, :]
    i1 = (i + 1) % nu
    j1 = (j + 1) % nv
    v00 = (i * nv + j).ravel()
    v10 = (i1 * nv + j).ravel()
    v11 = (i1 * nv + j1).ravel()
    v01 = (i * nv + j1).ravel()
    return np.concatenate(
        [np.stack([v00, v10, v11], axis=1), np.stack([v00, v11, v01], axis=1)], axis=0
    )


def torus(*, R=1.0, r=0.4, nu=64, nv=32):
    """Ring torus ((R + r cos φ) cos θ, (R + r cos φ) sin θ, r sin φ) on a regular θ × φ grid.

    Parameters
    ----------
    R : float
        Distance from the axis (z) to the tube centre.
    r : float
        Tube radius, 0 < r < R (r >= R would self-intersect).
    nu : int
        Samples around the axis (θ), >= 3.
    nv : int
        Samples around the tube (φ), >= 3.

    Returns
    -------
    V : (nu*nv, 3) float64 array
        Vertex ``i*nv + j`` is at θ = 2πi/nu, φ = 2πj/nv.
    F : (2*nu*nv, 3) int64 array
        Outward (X_θ × X_φ points away from the tube centre); χ = 0, no boundary.
        nu = 1000, nv = 500 gives 10⁶ faces.
    """
    _check_positive("torus", R=R, r=r)
    _check_int("torus", 3, nu=nu, nv=nv)
    if r >= R:
        raise ValueError(f"torus: tube radius r={r!r} must be smaller than R={R!r}")
    nu, nv = int(nu), int(nv)
    theta = 2.0 * np.pi * np.arange(nu) / nu
    phi = 2.0 * np.pi * np.arange(nv) / nv
    rho = R + r * np.cos(phi)  # (nv,)
    V = np.empty((nu, nv, 3), dtype=np.float64)
    V[..., 0] = np.cos(theta)[:, None] * rho[None, :]
    V[..., 1] = np.sin(theta)[:, None] * rho[None, :]
    V[..., 2] = (r * np.sin(phi))[None, :]
    return _out(V.reshape(-1, 3), _grid_faces(nu, nv, wrap_u=True, wrap_v=True))


def torus_curvature(V, R, r):
    """Exact curvature of the torus at points V on it.

    With φ the tube angle, ``cos φ = (sqrt(x² + y²) − R) / r``:

        K = cos φ / (r (R + r cos φ))
        H = (R + 2 r cos φ) / (2 r (R + r cos φ))

    (principal curvatures 1/r around the tube and cos φ/(R + r cos φ) around the axis). H > 0
    everywhere only when r < R/2 (otherwise H < 0 near the inner equator, where
    cos φ < −R/(2r)); K > 0 on the outer half, < 0 on the inner half.

    Returns
    -------
    H : (n,) float64 array
    K : (n,) float64 array
    """
    V = check_vertices(V)
    cphi = np.clip((np.hypot(V[:, 0], V[:, 1]) - R) / r, -1.0, 1.0)
    rho = R + r * cphi
    return (R + 2.0 * r * cphi) / (2.0 * r * rho), cphi / (r * rho)


def uv_sphere(*, radius=1.0, count=(48, 24)):
    """Latitude-longitude sphere: strongly non-uniform sampling, crowded at the poles.

    The true mean curvature is 1/r everywhere, so any variation of an estimator over this mesh is
    the estimator's dependence on the sampling (section 1 of the report uses it for that).

    Parameters
    ----------
    radius : float
    count : (nu, nv) ints
        nu samples around the z axis (>= 3), nv latitude bands (>= 2): nv − 1 rings of nu
        vertices between the two poles.

    Returns
    -------
    V : (nu*(nv−1) + 2, 3) float64 array
        Ring vertices first (vertex ``i*(nv−1) + j``: longitude 2πi/nu, ring j from south to
        north), then the south and the north pole. All exactly on the sphere.
    F : (2*nu*(nv−1), 3) int64 array
        Outward, closed, χ = 2.
    """
    _check_positive("uv_sphere", radius=radius)
    nu, nv = count
    _check_int("uv_sphere", 3, nu=nu)
    _check_int("uv_sphere", 2, nv=nv)
    nu, nv = int(nu), int(nv)
    rings = nv - 1
    theta = 2.0 * np.pi * np.arange(nu) / nu
    polar = np.pi * (1.0 - np.arange(1, nv) / nv)  # south (near π) to north (near 0)
    V = np.empty((nu, rings, 3), dtype=np.float64)
    V[..., 0] = radius * np.cos(theta)[:, None] * np.sin(polar)[None, :]
    V[..., 1] = radius * np.sin(theta)[:, None] * np.sin(polar)[None, :]
    V[..., 2] = radius * np.cos(polar)[None, :]
    V = np.concatenate([V.reshape(-1, 3), [[0.0, 0.0, -radius], [0.0, 0.0, radius]]])
    south, north = nu * rings, nu * rings + 1
    i = np.arange(nu, dtype=np.int64)
    i1 = (i + 1) % nu
    # Bands as for the cylinder (z grows with j, so X_θ × X_z is outward), then the two fans.
    bands = _grid_faces(nu, rings, wrap_u=True, wrap_v=False)
    top = rings - 1
    south_fan = np.stack([np.full(nu, south), i1 * rings, i * rings], axis=1)
    north_fan = np.stack([np.full(nu, north), i * rings + top, i1 * rings + top], axis=1)
    return _out(V, np.concatenate([bands, south_fan, north_fan]).astype(np.int64))


def cylinder_open(*, radius=1.0, height=2.0, nu=64, nv=16):
    """Open cylinder x² + y² = radius², |z| <= height/2, without caps.

    Parameters
    ----------
    radius, height : float
    nu : int
        Samples around the axis, >= 3.
    nv : int
        Rings along z, >= 2.

    Returns
    -------
    V : (nu*nv, 3) float64 array
        Vertex ``i*nv + j`` at angle 2πi/nu and z = −height/2 + height·j/(nv − 1).
    F : (2*nu*(nv−1), 3) int64 array
        Outward; χ = 0, two boundary loops of nu edges each.
    """
    _check_positive("cylinder_open", radius=radius, height=height)
    _check_int("cylinder_open", 3, nu=nu)
    _check_int("cylinder_open", 2, nv=nv)
    nu, nv = int(nu), int(nv)
    theta = 2.0 * np.pi * np.arange(nu) / nu
    z = np.linspace(-0.5 * height, 0.5 * height, nv)
    V = np.empty((nu, nv, 3), dtype=np.float64)
    V[..., 0] = radius * np.cos(theta)[:, None]
    V[..., 1] = radius * np.sin(theta)[:, None]
    V[..., 2] = z[None, :]
    # X_θ × X_z points outward, as for the torus.
    return _out(V.reshape(-1, 3), _grid_faces(nu, nv, wrap_u=True, wrap_v=False))


def cylinder_curvature(V, radius):
    """Exact curvature of the cylinder: H = 1/(2 radius), K = 0, as (n,) arrays."""
    n = len(check_vertices(V))
    return np.full(n, 0.5 / radius), np.zeros(n)


# --------------------------------------------------------------------------------------------
# Plane
# --------------------------------------------------------------------------------------------

#: Largest jitter for which ``plane_grid`` is guaranteed to have no flipped face. Each vertex
#: moves at most ``jitter * spacing``; a right isosceles triangle of leg h survives any such
#: move of its three corners iff the bound is below h / (2√2) (half its smallest altitude).
MAX_PLANE_JITTER = 1.0 / (2.0 * np.sqrt(2.0))


def plane_grid(*, nx=10, ny=10, size=1.0, jitter=0.0, seed=0):
    """Flat square grid in z = 0 with a boundary, optionally with jittered interior vertices.

    Parameters
    ----------
    nx, ny : int
        Vertices along x and y, each >= 2 (the course's plane.obj has 10 × 10 = 100 vertices
        and 162 faces; so does ``plane_grid()``).
    size : float
        Side of the square [−size/2, size/2]²; spacings hx = size/(nx−1), hy = size/(ny−1).
    jitter : float
        Moves every interior vertex in-plane by a vector drawn uniformly from the ellipse of
        semi-axes ``jitter*hx``, ``jitter*hy`` (a disk of radius jitter·h for square cells).
        Boundary vertices stay put, so the outline remains the square. Must satisfy
        ``0 <= jitter < MAX_PLANE_JITTER`` (≈ 0.354), which guarantees no flipped face.
    seed : int
        Seed of ``numpy.random.default_rng``; the same seed gives the same bytes.

    Returns
    -------
    V : (nx*ny, 3) float64 array
        Vertex ``i*ny + j`` at x = −size/2 + i·hx, y = −size/2 + j·hy (before jitter); z = 0.
    F : (2*(nx−1)*(ny−1), 3) int64 array
        Counter-clockwise seen from +z (face normals +z); χ = 1. K = H = 0 everywhere.
    """
    _check_int("plane_grid", 2, nx=nx, ny=ny)
    _check_positive("plane_grid", size=size)
    if not (0.0 <= jitter < MAX_PLANE_JITTER):
        raise ValueError(
            f"plane_grid: jitter must be in [0, {MAX_PLANE_JITTER:.4f}), got {jitter!r}"
        )
    nx, ny = int(nx), int(ny)
    x = np.linspace(-0.5 * size, 0.5 * size, nx)
    y = np.linspace(-0.5 * size, 0.5 * size, ny)
    V = np.zeros((nx, ny, 3), dtype=np.float64)
    V[..., 0] = x[:, None]
    V[..., 1] = y[None, :]
    if jitter > 0 and nx > 2 and ny > 2:
        rng = np.random.default_rng(seed)
        shape = (nx - 2, ny - 2)
        # sqrt of a uniform radius makes the draw uniform in area, not clustered at the centre.
        rad = jitter * np.sqrt(rng.random(shape))
        ang = 2.0 * np.pi * rng.random(shape)
        V[1:-1, 1:-1, 0] += rad * np.cos(ang) * (size / (nx - 1))
        V[1:-1, 1:-1, 1] += rad * np.sin(ang) * (size / (ny - 1))
    return _out(V.reshape(-1, 3), _grid_faces(nx, ny, wrap_u=False, wrap_v=False))


# --------------------------------------------------------------------------------------------
# Bumpy cube
# --------------------------------------------------------------------------------------------


def bumpy_cube(*, subdivisions=4, amplitude=0.1, frequency=3, roundness=8.0):
    """A closed, smooth, bumpy cube-like surface (χ = 2), star-shaped about the origin.

    Built from the unit icosphere: each direction d is pushed to the rounded cube
    ``‖x‖_p = 1`` (p = ``roundness``) and then scaled radially by
    ``1 + amplitude · cos(π f x) cos(π f y) cos(π f z)`` evaluated on the rounded cube, with
    f = ``frequency``. On a cube face (x ≈ ±1) the factor is ±cos(π f y) cos(π f z): a checker of
    bumps and dents, as on the course's bumpy-cube.obj (which is a different, finer mesh). The map
    is radial and positive (amplitude < 1), so the surface is embedded, keeps the icosphere's
    connectivity and orientation (outward), and is smooth (C∞) for even ``roundness``.

    There is no closed-form curvature for this surface: use it for topology, smoothing and
    visual checks, not for curvature errors.

    Parameters
    ----------
    subdivisions : int
        Icosphere level (4: 2562 vertices, 5120 faces).
    amplitude : float
        Relative bump height, 0 <= amplitude < 1.
    frequency : int or float
        Bumps per unit length along each cube edge direction (half-periods over [−1, 1]).
    roundness : float
        Exponent p >= 2 of the rounded cube (2 is a sphere; larger is closer to a cube).

    Returns
    -------
    V : (10*4**s + 2, 3) float64 array, inside the box [−1−amplitude, 1+amplitude]³
    F : (20*4**s, 3) int64 array
    """
    _check_int("bumpy_cube", 0, subdivisions=subdivisions)
    if not (0.0 <= amplitude < 1.0):
        raise ValueError(f"bumpy_cube: amplitude must be in [0, 1), got {amplitude!r}")
    if not (np.isfinite(roundness) and roundness >= 2.0):
        raise ValueError(f"bumpy_cube: roundness must be >= 2, got {roundness!r}")
    _check_positive("bumpy_cube", frequency=frequency)
    D, F = _unit_icosphere(int(subdivisions))
    Q = D / (np.sum(np.abs(D) ** roundness, axis=1, keepdims=True) ** (1.0 / roundness))
    bump = np.prod(np.cos(np.pi * frequency * Q), axis=1, keepdims=True)
    return _out(Q * (1.0 + amplitude * bump), F.copy())


# --------------------------------------------------------------------------------------------
# Shapes with sharp creases (section 7's denoising truth)
# --------------------------------------------------------------------------------------------


def _merge_coincident(V, F):
    """Merge vertices with bitwise-equal coordinates (the shared borders of glued patches)."""
    _, first, inverse = np.unique(V, axis=0, return_index=True, return_inverse=True)
    return _out(V[first], inverse.ravel()[F])


def _orient(V, F, outward):
    """Flip faces whose normal points against ``outward`` (m, 3) reference directions."""
    P = V[F]
    n = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    flip = np.einsum("ij,ij->i", n, outward) < 0
    F = F.copy()
    F[flip] = F[flip][:, ::-1]
    return F


def box(*, n=16, jitter=0.3, seed=0):
    """The cube [−1, 1]³, each side an n × n grid with jittered interior vertices (closed, χ = 2).

    Each side is :func:`plane_grid` (``jitter`` × the spacing, its own seed ``seed + side``)
    placed on the cube and oriented outward; the sides' border vertices sit at the same exact
    coordinates and are merged. So the 12 edges are sharp 90° creases, every face lies exactly
    in a side (the clean form is known: the distance to the cube), and away from the creases the
    triangulation is irregular, so a filter cannot exploit a grid.

    Parameters
    ----------
    n : int
        Vertices along each edge, >= 3 (``6(n−1)² · 2`` faces).
    jitter : float
        As in :func:`plane_grid`, in ``[0, MAX_PLANE_JITTER)``.
    seed : int

    Returns
    -------
    V : (6(n−2)² + 12(n−2) + 8, 3) float64 array
    F : (12 (n−1)², 3) int64 array
        Outward; dihedral angle 90° across the 12 edges, 0 elsewhere.
    """
    _check_int("box", 3, n=n)
    Vs, Fs, offset = [], [], 0
    for i, (axis, sign) in enumerate((a, s) for a in range(3) for s in (1.0, -1.0)):
        P, T = plane_grid(nx=n, ny=n, size=2.0, jitter=jitter, seed=seed + i)
        Q = np.empty_like(P)
        Q[:, axis] = sign
        Q[:, [d for d in range(3) if d != axis]] = P[:, :2]
        out = np.zeros((len(T), 3))
        out[:, axis] = sign
        Vs.append(Q)
        Fs.append(_orient(Q, T, out) + offset)
        offset += len(Q)
    return _merge_coincident(np.concatenate(Vs), np.concatenate(Fs))


def _disk_faces(ring, spacing, jitter, rng):
    """Delaunay triangulation of a convex ``ring`` (k, 2) filled with jittered interior points."""
    from scipy.spatial import Delaunay  # only the cylinder's caps need it

    r = float(np.linalg.norm(ring, axis=1).max())
    g = np.arange(-r, r + spacing, spacing)
    X, Y = np.meshgrid(g, g, indexing="ij")
    P = np.stack([X.ravel(), Y.ravel()], axis=1)
    P = P + jitter * spacing * rng.uniform(-1.0, 1.0, P.shape)
    # keep interior points half a spacing inside the rim: no sliver against the ring
    P = P[np.linalg.norm(P, axis=1) < r - 0.5 * spacing]
    pts = np.concatenate([ring, P])
    return pts, Delaunay(pts).simplices.astype(np.int64)


def capped_cylinder(*, radius=0.5, height=1.5, nu=64, nv=None, jitter=0.3, seed=0):
    """A closed cylinder x² + y² <= radius², |z| <= height/2: a tube with two flat caps (χ = 2).

    The tube has ``nu`` vertices on each ring and rings jittered along z (every interior ring)
    and around the axis (all but the two rings next to the rims); each cap is the Delaunay
    triangulation of its rim and a jittered square grid of interior points (spacing the rim's
    edge length), so no triangulation follows a grid. Every vertex lies on the exact surface.
    The faces between a rim and the next ring share the rim's angles, so they are vertical
    rectangles' halves and the two rims are exact 90° creases; the tube's other edges bend by
    about ``2π/nu``, the caps are flat.

    Parameters
    ----------
    radius, height : float
    nu : int
        Vertices around each ring, >= 8.
    nv : int, optional
        Rings along the tube, >= 4; default such that the tube's cells are about square.
    jitter : float
        In [0, 0.3]: the jitter of the interior points as a fraction of the spacing.
    seed : int

    Returns
    -------
    V : (n, 3) float64 array
    F : (m, 3) int64 array
        Outward, closed, manifold.
    """
    _check_positive("capped_cylinder", radius=radius, height=height)
    _check_int("capped_cylinder", 8, nu=nu)
    nu = int(nu)
    h = 2.0 * np.pi * radius / nu
    nv = max(4, round(height / h) + 1) if nv is None else nv
    _check_int("capped_cylinder", 4, nv=nv)
    if not (0.0 <= jitter <= 0.3):
        raise ValueError(f"capped_cylinder: jitter must be in [0, 0.3], got {jitter!r}")
    nv = int(nv)
    rng = np.random.default_rng(seed)
    theta = np.broadcast_to(2.0 * np.pi * np.arange(nu) / nu, (nv, nu)).copy()
    z = np.broadcast_to(np.linspace(-0.5 * height, 0.5 * height, nv)[:, None], (nv, nu)).copy()
    dz = height / (nv - 1)
    z[1:-1] += jitter * dz * rng.uniform(-1.0, 1.0, (nv - 2, nu))
    theta[2:-2] += jitter * (2.0 * np.pi / nu) * rng.uniform(-1.0, 1.0, (nv - 4, nu))
    tube = np.stack([radius * np.cos(theta), radius * np.sin(theta), z], axis=-1)
    tube = tube.transpose(1, 0, 2).reshape(-1, 3)  # vertex i*nv + j: angle i, ring j
    Vs, Fs = [tube], [_grid_faces(nu, nv, wrap_u=True, wrap_v=False)]
    offset = len(tube)
    for sign in (-1.0, 1.0):
        rim = tube[(0 if sign < 0 else nv - 1)::nv, :2]
        pts, T = _disk_faces(rim, h, jitter, rng)
        Q = np.column_stack([pts, np.full(len(pts), sign * 0.5 * height)])
        Q[: len(rim)] = tube[(0 if sign < 0 else nv - 1)::nv]  # bitwise the tube's rim
        Vs.append(Q)
        Fs.append(_orient(Q, T, np.broadcast_to([0.0, 0.0, sign], (len(T), 3))) + offset)
        offset += len(Q)
    return _merge_coincident(np.concatenate(Vs), np.concatenate(Fs))


# --------------------------------------------------------------------------------------------
# Registry
# --------------------------------------------------------------------------------------------


class UnknownShapeError(ValueError, KeyError):
    """An unknown procedural shape name (a ``ValueError`` and a ``KeyError``)."""

    def __str__(self):
        # KeyError quotes its message; this one is meant to be read as a sentence.
        return str(self.args[0]) if self.args else ""


# Defaults for the report's quick mode: a few thousand faces each.
_DEFAULTS = {
    "sphere": (sphere, {"radius": 1.0, "subdivisions": 4}),  # 5120 faces
    "ellipsoid": (ellipsoid, {"a": 1.0, "b": 0.8, "c": 0.6, "subdivisions": 4}),  # 5120 faces
    "torus": (torus, {"R": 1.0, "r": 0.4, "nu": 64, "nv": 32}),  # 4096 faces
    "plane": (plane_grid, {"nx": 40, "ny": 40, "size": 1.0, "jitter": 0.2, "seed": 0}),  # 3042
    "bumpy-cube": (bumpy_cube, {"subdivisions": 4, "amplitude": 0.1, "frequency": 3}),  # 5120
    "cylinder": (cylinder_open, {"radius": 0.5, "height": 2.0, "nu": 64, "nv": 24}),  # 2944
    "box": (box, {"n": 20, "jitter": 0.3, "seed": 0}),  # 4332
    "capped-cylinder": (capped_cylinder, {"radius": 0.5, "height": 1.5, "nu": 48}),  # ~3700
}

#: name -> zero-argument callable returning (V, F) with the quick-mode defaults.
PROCEDURAL = {name: functools.partial(fn, **kw) for name, (fn, kw) in _DEFAULTS.items()}


def procedural(name, **params):
    """Build a registered procedural mesh, overriding its quick-mode defaults with ``params``.

    Parameters
    ----------
    name : str
        One of ``PROCEDURAL``: "sphere", "ellipsoid", "torus", "plane", "bumpy-cube", "cylinder",
        "box", "capped-cylinder".
    **params
        Keyword arguments of the underlying builder (e.g. ``subdivisions=5``).

    Returns
    -------
    V : (n, 3) float64 array
    F : (m, 3) int64 array

    Raises
    ------
    UnknownShapeError
        If ``name`` is not registered (a ``KeyError`` and a ``ValueError``); the message lists
        the known names.
    """
    if name not in _DEFAULTS:
        known = ", ".join(sorted(_DEFAULTS))
        raise UnknownShapeError(f"name: unknown procedural shape {name!r}; known: {known}")
    fn, defaults = _DEFAULTS[name]
    return fn(**{**defaults, **params})
