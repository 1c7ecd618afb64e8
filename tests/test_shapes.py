"""Procedural meshes: topology, orientation, exact placement, analytic curvature formulas."""

import numpy as np
import pytest
from meshlap import shapes
from meshlap.errors import MeshError
from meshlap.geometry import face_normals
from meshlap.topology import boundary_edges, euler_characteristic


def signed_volume(V, F):
    """Divergence theorem: Σ p0 · (p1 × p2) / 6, positive for a closed outward surface."""
    P = V[F]
    return float(np.einsum("ij,ij->", P[:, 0], np.cross(P[:, 1], P[:, 2])) / 6.0)


ALL = sorted(shapes.PROCEDURAL)
CLOSED = {"sphere": 2, "ellipsoid": 2, "torus": 0, "bumpy-cube": 2}


# ---------------------------------------------------------------------------------------------
# Contract shared by every builder


@pytest.mark.parametrize("name", ALL)
def test_registry_builds_with_output_contract(name):
    V, F = shapes.PROCEDURAL[name]()
    assert V.dtype == np.float64 and V.flags.c_contiguous and V.ndim == 2 and V.shape[1] == 3
    assert F.dtype == np.int64 and F.ndim == 2 and F.shape[1] == 3
    assert 1000 <= len(F) <= 10000, "quick-mode defaults should be a few thousand faces"
    assert np.all(np.isfinite(V))
    assert F.min() == 0 and F.max() == len(V) - 1
    assert np.unique(F).size == len(V), "no unreferenced vertices"
    assert np.all(face_normals(V, F, normalize=False).any(axis=1)), "no degenerate face"


@pytest.mark.parametrize("name", ALL)
def test_deterministic_bytes(name):
    V1, F1 = shapes.PROCEDURAL[name]()
    V1[0, 0] += 1.0  # mutating a result must not leak into the next call (icosphere cache)
    V2, F2 = shapes.procedural(name)
    V3, F3 = shapes.procedural(name)
    assert V2.tobytes() == V3.tobytes() and F2.tobytes() == F3.tobytes()
    assert not np.shares_memory(V2, V3)


def test_procedural_overrides_defaults():
    V, F = shapes.procedural("sphere", subdivisions=2, radius=3.0)
    assert F.shape == (320, 3)
    assert np.allclose(np.linalg.norm(V, axis=1), 3.0)
    V, F = shapes.procedural("torus", nu=10, nv=5)
    assert F.shape == (100, 3)


def test_unknown_name_lists_known_names():
    with pytest.raises(KeyError) as info:
        shapes.procedural("teapot")
    msg = str(info.value)
    assert isinstance(info.value, ValueError) and not isinstance(info.value, MeshError)
    assert "teapot" in msg and "\n" not in msg
    for name in ALL:
        assert name in msg


# ---------------------------------------------------------------------------------------------
# Topology and orientation


@pytest.mark.parametrize("name", sorted(CLOSED))
def test_closed_shapes_watertight_with_expected_euler_characteristic(name):
    V, F = shapes.PROCEDURAL[name]()
    assert len(boundary_edges(F)) == 0
    assert euler_characteristic(F) == CLOSED[name]


@pytest.mark.parametrize("name", sorted(CLOSED))
def test_closed_shapes_outward_signed_volume(name):
    V, F = shapes.PROCEDURAL[name]()
    assert signed_volume(V, F) > 0
    assert signed_volume(V, F[:, ::-1]) < 0


@pytest.mark.parametrize("s", [0, 1, 2, 3, 5])
def test_sphere_counts_and_every_face_points_outward(s):
    V, F = shapes.sphere(radius=2.0, subdivisions=s)
    assert V.shape == (10 * 4**s + 2, 3) and F.shape == (20 * 4**s, 3)
    assert euler_characteristic(F) == 2 and len(boundary_edges(F)) == 0
    # Star-shaped about 0: outward means the normal agrees with the face centroid.
    N = face_normals(V, F)
    assert np.all(np.einsum("ij,ij->i", N, V[F].mean(axis=1)) > 0)


def test_sphere_volume_converges_from_below():
    vols = [signed_volume(*shapes.sphere(radius=1.5, subdivisions=s)) for s in range(1, 6)]
    exact = 4.0 / 3.0 * np.pi * 1.5**3
    assert all(v < exact for v in vols)  # inscribed polyhedra
    assert np.all(np.diff(vols) > 0)
    assert abs(vols[-1] / exact - 1) < 1e-3


def test_ellipsoid_faces_outward_and_volume():
    a, b, c = 1.0, 0.8, 0.6
    V, F = shapes.ellipsoid(a=a, b=b, c=c, subdivisions=5)
    N = face_normals(V, F)
    assert np.all(np.einsum("ij,ij->i", N, V[F].mean(axis=1)) > 0)
    assert abs(signed_volume(V, F) / (4 / 3 * np.pi * a * b * c) - 1) < 2e-3


@pytest.mark.parametrize("nu,nv", [(3, 3), (7, 4), (64, 32), (100, 13)])
def test_torus_topology_and_outward_faces(nu, nv):
    R, r = 1.0, 0.4
    V, F = shapes.torus(R=R, r=r, nu=nu, nv=nv)
    assert V.shape == (nu * nv, 3) and F.shape == (2 * nu * nv, 3)
    assert euler_characteristic(F) == 0 and len(boundary_edges(F)) == 0
    assert signed_volume(V, F) > 0
    if min(nu, nv) < 6:
        return  # too coarse for the face-wise test below: centroids are far from the tube
    # Outward from the tube: the normal agrees with centroid minus its nearest tube-centre point.
    P = V[F].mean(axis=1)
    rho = np.hypot(P[:, 0], P[:, 1])
    centre = np.stack([R * P[:, 0] / rho, R * P[:, 1] / rho, np.zeros(len(P))], axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(V, F), P - centre) > 0)


def test_torus_volume():
    R, r = 1.0, 0.4
    vol = signed_volume(*shapes.torus(R=R, r=r, nu=400, nv=200))
    assert abs(vol / (2 * np.pi**2 * R * r**2) - 1) < 1e-3


def test_torus_large_counts():
    V, F = shapes.torus(nu=1000, nv=500)
    assert F.shape == (10**6, 3) and V.shape == (500_000, 3)
    assert F.min() == 0 and F.max() == len(V) - 1


def test_bumpy_cube_closed_and_bumpy():
    V, F = shapes.bumpy_cube(subdivisions=4, amplitude=0.1, frequency=3)
    assert euler_characteristic(F) == 2 and len(boundary_edges(F)) == 0
    N = face_normals(V, F)
    assert np.all(np.einsum("ij,ij->i", N, V[F].mean(axis=1)) > 0), "radial map keeps outward"
    assert np.abs(V).max() <= 1.1 + 1e-12
    flat, _ = shapes.bumpy_cube(subdivisions=4, amplitude=0.0)
    # Cube-like, not a sphere: corners (diagonal directions) reach much farther than face
    # centres (axis directions); a unit cube's ratio is √3, a sphere's 1.
    r = np.linalg.norm(flat, axis=1)
    D = flat / r[:, None]
    assert np.all(np.abs(flat).max(axis=1) <= 1 + 1e-12)
    assert r[np.abs(D).min(axis=1) > 0.53].min() > 1.4
    assert np.allclose(r[np.abs(D).max(axis=1) > 0.999], 1.0, atol=1e-6)
    dev = np.linalg.norm(V, axis=1) / np.linalg.norm(flat, axis=1) - 1
    assert 0.05 < np.abs(dev).max() <= 0.1 + 1e-12


@pytest.mark.parametrize("nu,nv", [(3, 2), (64, 16)])
def test_cylinder_open_topology(nu, nv):
    V, F = shapes.cylinder_open(radius=0.5, height=2.0, nu=nu, nv=nv)
    assert euler_characteristic(F) == 0
    B = boundary_edges(F)
    assert len(B) == 2 * nu
    assert np.allclose(np.abs(V[B.ravel(), 2]), 1.0)
    assert np.allclose(np.hypot(V[:, 0], V[:, 1]), 0.5, atol=1e-15)
    P = V[F].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(V, F)[:, :2], P[:, :2]) > 0)
    H, K = shapes.cylinder_curvature(V, 0.5)
    assert np.allclose(H, 1.0) and np.all(K == 0)


# ---------------------------------------------------------------------------------------------
# Plane


def test_plane_default_matches_course_plane_counts():
    V, F = shapes.plane_grid()
    assert V.shape == (100, 3) and F.shape == (162, 3)
    assert euler_characteristic(F) == 1
    assert len(boundary_edges(F)) == 36
    assert np.all(face_normals(V, F)[:, 2] == 1.0)


@pytest.mark.parametrize("nx,ny", [(2, 2), (2, 5), (7, 3), (40, 40)])
def test_plane_topology(nx, ny):
    V, F = shapes.plane_grid(nx=nx, ny=ny, size=2.0)
    assert F.shape == (2 * (nx - 1) * (ny - 1), 3)
    assert euler_characteristic(F) == 1
    assert len(boundary_edges(F)) == 2 * (nx - 1) + 2 * (ny - 1)
    assert np.all(V[:, 2] == 0) and np.isclose(np.abs(V[:, :2]).max(), 1.0)
    assert np.isclose(face_normals(V, F, normalize=False)[:, 2].sum() / 2, 4.0)


@pytest.mark.parametrize("seed", range(6))
def test_jittered_plane_valid_near_the_guaranteed_bound(seed):
    jitter = 0.999 * shapes.MAX_PLANE_JITTER
    V, F = shapes.plane_grid(nx=30, ny=30, size=1.0, jitter=jitter, seed=seed)
    Nz = face_normals(V, F, normalize=False)[:, 2]
    assert np.all(Nz > 0), "a face flipped"
    assert np.all(V[:, 2] == 0)
    assert np.isclose(Nz.sum() / 2, 1.0), "area preserved: boundary fixed, no fold"
    flat, _ = shapes.plane_grid(nx=30, ny=30, size=1.0)
    d = np.linalg.norm(V - flat, axis=1)
    h = 1.0 / 29
    assert d.max() <= jitter * h * (1 + 1e-12)
    assert d.max() > 0.8 * jitter * h, "the jitter actually uses its range"


def test_jittered_plane_moves_only_interior_and_is_seeded():
    V0, F0 = shapes.plane_grid(nx=12, ny=9, jitter=0.0)
    V1, F1 = shapes.plane_grid(nx=12, ny=9, jitter=0.25, seed=3)
    V2, F2 = shapes.plane_grid(nx=12, ny=9, jitter=0.25, seed=3)
    V3, _ = shapes.plane_grid(nx=12, ny=9, jitter=0.25, seed=4)
    assert V1.tobytes() == V2.tobytes() and np.array_equal(F0, F1)
    assert not np.array_equal(V1, V3)
    boundary = np.zeros(len(V0), bool)
    boundary[boundary_edges(F0).ravel()] = True
    assert np.array_equal(V1[boundary], V0[boundary])
    assert np.all(np.linalg.norm(V1 - V0, axis=1)[~boundary] > 0)


@pytest.mark.parametrize("jitter", [-0.1, 0.36, 1.0])
def test_plane_rejects_unsafe_jitter(jitter):
    with pytest.raises(ValueError, match="^plane_grid: jitter"):
        shapes.plane_grid(jitter=jitter)


@pytest.mark.parametrize(
    "call",
    [
        lambda: shapes.sphere(radius=0.0),
        lambda: shapes.sphere(subdivisions=-1),
        lambda: shapes.ellipsoid(a=-1.0),
        lambda: shapes.torus(R=1.0, r=1.0),
        lambda: shapes.torus(nu=2),
        lambda: shapes.plane_grid(nx=1),
        lambda: shapes.bumpy_cube(amplitude=1.0),
        lambda: shapes.cylinder_open(nv=1),
    ],
)
def test_bad_parameters_are_one_line_value_errors_naming_the_builder(call):
    # a bad argument, not bad mesh data: ValueError, not MeshError (the README's error rule)
    with pytest.raises(ValueError) as info:
        call()
    assert not isinstance(info.value, MeshError)
    name = call.__code__.co_names[-1]  # the builder the lambda calls
    assert str(info.value).startswith(f"{name}: ") and "\n" not in str(info.value)


# ---------------------------------------------------------------------------------------------
# Exact placement


def test_sphere_vertices_on_sphere():
    for radius in (1.0, 0.01, 250.0):
        V, _ = shapes.sphere(radius=radius, subdivisions=4)
        assert np.abs(np.linalg.norm(V, axis=1) / radius - 1).max() < 1e-12


def test_ellipsoid_vertices_on_ellipsoid():
    a, b, c = 1.0, 0.8, 0.6
    V, _ = shapes.ellipsoid(a=a, b=b, c=c, subdivisions=4)
    q = (V[:, 0] / a) ** 2 + (V[:, 1] / b) ** 2 + (V[:, 2] / c) ** 2
    assert np.abs(q - 1).max() < 1e-12


def test_torus_vertices_on_torus():
    R, r = 2.0, 0.7
    V, _ = shapes.torus(R=R, r=r, nu=50, nv=20)
    d = (np.hypot(V[:, 0], V[:, 1]) - R) ** 2 + V[:, 2] ** 2 - r**2
    assert np.abs(d).max() < 1e-12


def test_ellipsoid_point_matches_implicit_equation():
    rng = np.random.default_rng(1)
    u, v = rng.uniform(0, 2 * np.pi, 50), rng.uniform(0, np.pi, 50)
    P = shapes.ellipsoid_point(1.3, 0.7, 0.4, u, v)
    assert P.shape == (50, 3)
    q = (P[:, 0] / 1.3) ** 2 + (P[:, 1] / 0.7) ** 2 + (P[:, 2] / 0.4) ** 2
    assert np.abs(q - 1).max() < 1e-14


# ---------------------------------------------------------------------------------------------
# Curvature formulas against an independent evaluation: the fundamental forms of a
# parametrisation computed by central finite differences (no formula from shapes.py).


def fd_curvature(X, u, v, h=1e-4):
    """(H, K) of the parametrised surface X(u, v) with the normal oriented along `outward`."""
    Xu = (X(u + h, v) - X(u - h, v)) / (2 * h)
    Xv = (X(u, v + h) - X(u, v - h)) / (2 * h)
    Xuu = (X(u + h, v) - 2 * X(u, v) + X(u - h, v)) / h**2
    Xvv = (X(u, v + h) - 2 * X(u, v) + X(u, v - h)) / h**2
    Xuv = (X(u + h, v + h) - X(u + h, v - h) - X(u - h, v + h) + X(u - h, v - h)) / (4 * h * h)
    N = np.cross(Xu, Xv)
    n = N / np.linalg.norm(N, axis=-1, keepdims=True)
    E, F, G = (np.sum(p * q, axis=-1) for p, q in ((Xu, Xu), (Xu, Xv), (Xv, Xv)))
    e, f, g = (np.sum(p * n, axis=-1) for p in (Xuu, Xuv, Xvv))
    det = E * G - F**2
    K = (e * g - f**2) / det
    Hn = (e * G - 2 * f * F + g * E) / (2 * det)  # w.r.t. n = Xu x Xv / |.|
    return n, Hn, K


@pytest.mark.parametrize("abc", [(1.0, 0.8, 0.6), (2.0, 0.5, 1.1), (0.3, 0.3, 0.9)])
def test_ellipsoid_curvature_against_finite_differences(abc):
    a, b, c = abc
    rng = np.random.default_rng(7)
    u = rng.uniform(0, 2 * np.pi, 400)
    v = rng.uniform(0.2, np.pi - 0.2, 400)  # away from the parametrisation's poles
    X = lambda uu, vv: shapes.ellipsoid_point(a, b, c, uu, vv)  # noqa: E731
    n, Hn, K_fd = fd_curvature(X, u, v)
    P = X(u, v)
    # Orient outward (star-shaped about 0); the project's H is positive for outward normals,
    # i.e. H = -(II/I mean) w.r.t. the outward normal.
    s = np.sign(np.sum(n * P, axis=-1))
    H_fd = -s * Hn
    H, K = shapes.ellipsoid_curvature(P, a, b, c)
    assert np.all(H > 0) and np.all(K > 0)
    np.testing.assert_allclose(K, K_fd, rtol=1e-6)
    np.testing.assert_allclose(H, H_fd, rtol=1e-6)


def test_ellipsoid_curvature_special_points():
    a, b, c = 1.0, 0.8, 0.6
    P = np.array([[a, 0, 0], [0, b, 0], [0, 0, c], [-a, 0, 0]])
    H, K = shapes.ellipsoid_curvature(P, a, b, c)
    np.testing.assert_allclose(H[0], (a / b**2 + a / c**2) / 2, rtol=1e-14)
    np.testing.assert_allclose(K[0], a**2 / (b**2 * c**2), rtol=1e-14)
    np.testing.assert_allclose(K[1], b**2 / (a**2 * c**2), rtol=1e-14)
    np.testing.assert_allclose(H[2], (c / a**2 + c / b**2) / 2, rtol=1e-14)
    assert H[3] == H[0] and K[3] == K[0]
    V, _ = shapes.sphere(radius=2.5, subdivisions=3)
    Hs, Ks = shapes.ellipsoid_curvature(V, 2.5, 2.5, 2.5)
    Hx, Kx = shapes.sphere_curvature(V, 2.5)
    np.testing.assert_allclose(Hs, Hx, rtol=1e-12)
    np.testing.assert_allclose(Ks, Kx, rtol=1e-12)
    assert Hx.shape == (len(V),) and np.all(Hx == 0.4) and np.all(Kx == 0.16)


@pytest.mark.parametrize("Rr", [(1.0, 0.4), (3.0, 1.0), (1.0, 0.9)])
def test_torus_curvature_against_finite_differences(Rr):
    R, r = Rr
    V, _ = shapes.torus(R=R, r=r, nu=37, nv=23)  # odd counts: vertices at many distinct tube angles

    def X(t, p):
        rho = R + r * np.cos(p)
        return np.stack([rho * np.cos(t), rho * np.sin(t), r * np.sin(p)], axis=-1)

    theta = np.arctan2(V[:, 1], V[:, 0])
    phi = np.arctan2(V[:, 2], np.hypot(V[:, 0], V[:, 1]) - R)
    assert np.abs(X(theta, phi) - V).max() < 1e-12
    n, Hn, K_fd = fd_curvature(X, theta, phi)
    # X_θ × X_φ is outward for this parametrisation (the same one torus() meshes).
    centre = np.stack([R * np.cos(theta), R * np.sin(theta), 0 * theta], axis=-1)
    assert np.all(np.sum(n * (V - centre), axis=-1) > 0)
    H, K = shapes.torus_curvature(V, R, r)
    np.testing.assert_allclose(K, K_fd, rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(H, -Hn, rtol=1e-6)
    assert np.all(H > 0) == (r < R / 2)  # H < 0 near the inner equator once 2r > R
    assert K.max() > 0 > K.min()


def test_torus_total_gaussian_curvature_is_zero():
    # Gauss-Bonnet with the exact K and the exact area element r (R + r cos φ) dθ dφ.
    R, r, nu, nv = 1.0, 0.4, 64, 32
    V, _ = shapes.torus(R=R, r=r, nu=nu, nv=nv)
    _, K = shapes.torus_curvature(V, R, r)
    cphi = (np.hypot(V[:, 0], V[:, 1]) - R) / r
    dA = r * (R + r * cphi) * (2 * np.pi / nu) * (2 * np.pi / nv)
    assert abs(np.sum(K * dA)) < 1e-12


@pytest.mark.parametrize("count", [(3, 2), (8, 5), (48, 24)])
def test_uv_sphere_closed_outward_on_sphere(count):
    V, F = shapes.uv_sphere(radius=1.5, count=count)
    nu, nv = count
    assert len(V) == nu * (nv - 1) + 2 and len(F) == 2 * nu * (nv - 1)
    assert euler_characteristic(F) == 2 and len(boundary_edges(F)) == 0
    np.testing.assert_allclose(np.linalg.norm(V, axis=1), 1.5, rtol=1e-14)
    centroids = V[F].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", face_normals(V, F), centroids) > 0)


def test_uv_sphere_is_crowded_at_the_poles():
    # The point of this mesh: edge lengths vary strongly, although the curvature does not.
    V, F = shapes.uv_sphere(count=(48, 24))
    P = V[F]
    lengths = np.linalg.norm(P[:, 1] - P[:, 0], axis=1)
    assert lengths.max() / lengths.min() > 10


# ---------------------------------------------------------------------------------------------
# Shapes with sharp creases: the box and the capped cylinder


def _facet_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


@pytest.mark.parametrize("builder", [shapes.box, shapes.capped_cylinder])
def test_creased_shapes_are_closed_manifold_spheres(builder):
    from meshlap.mesh import check_mesh

    V, F = builder(seed=3)
    report = check_mesh(V, F)
    assert report.watertight and report.manifold and report.oriented
    assert euler_characteristic(F) == 2 and len(boundary_edges(F)) == 0
    assert signed_volume(V, F) > 0  # outward
    assert np.unique(F).size == len(V)


def test_box_creases_are_right_angles_and_sides_flat():
    from meshlap.metrics import dihedral_angles

    n = 12
    V, F = shapes.box(n=n, jitter=0.3, seed=1)
    assert len(F) == 12 * (n - 1) ** 2
    assert np.abs(V).max() == 1.0 and signed_volume(V, F) == pytest.approx(8.0, rel=1e-12)
    # every face lies in a side of the cube: one coordinate is ±1 at its three corners
    on_side = (np.abs(V[F]) == 1.0).all(axis=1).any(axis=1)
    assert on_side.all()
    angle, _ = dihedral_angles(V, F)
    crease = angle > 45
    assert crease.sum() == 12 * (n - 1)  # the 12 edges, n − 1 mesh edges each
    assert np.allclose(angle[crease], 90.0, atol=1e-9)
    assert np.allclose(angle[~crease], 0.0, atol=1e-9)


def test_box_is_irregular():
    from meshlap.geometry import edge_lengths

    V, F = shapes.box(n=12, jitter=0.3)
    lengths = edge_lengths(V, F).ravel()
    assert lengths.std() / lengths.mean() > 0.1  # a jittered grid, not a regular one
    V2, _ = shapes.box(n=12, jitter=0.3, seed=1)
    assert not np.array_equal(V, V2)


def test_capped_cylinder_on_its_surface_with_right_angle_rims():
    from meshlap.metrics import dihedral_angles

    r, h, nu = 0.5, 1.5, 32
    V, F = shapes.capped_cylinder(radius=r, height=h, nu=nu, jitter=0.3, seed=2)
    rho = np.hypot(V[:, 0], V[:, 1])
    on_cap = np.isclose(np.abs(V[:, 2]), h / 2, rtol=0, atol=1e-15)
    assert np.allclose(rho[~on_cap], r, rtol=1e-14)  # tube vertices on the cylinder
    assert (rho[on_cap] <= r * (1 + 1e-14)).all()
    N = _facet_normals(V, F)
    cap_face = np.abs(N[:, 2]) > 1 - 1e-12
    assert np.allclose(np.abs(N[cap_face, 2]), 1.0) and cap_face.sum() > 0
    angle, pairs = dihedral_angles(V, F)
    rim = cap_face[pairs[:, 0]] != cap_face[pairs[:, 1]]
    assert rim.sum() == 2 * nu
    assert np.allclose(angle[rim], 90.0, atol=1e-9)
    caps = cap_face[pairs[:, 0]] & cap_face[pairs[:, 1]]
    assert np.allclose(angle[caps], 0.0, atol=1e-9)  # flat caps
    assert angle[~rim & ~caps].max() < 30.0  # the tube bends smoothly, no other crease
    # the volume converges to π r² h from below (inscribed polygon)
    assert 0.98 * np.pi * r**2 * h < signed_volume(V, F) < np.pi * r**2 * h


def test_creased_shapes_registered():
    for name in ("box", "capped-cylinder"):
        V, F = shapes.procedural(name)
        assert euler_characteristic(F) == 2
    with pytest.raises(ValueError, match="^box: n must be an integer >= 3"):
        shapes.box(n=2)
    with pytest.raises(ValueError, match="^capped_cylinder: jitter"):
        shapes.capped_cylinder(jitter=0.5)
