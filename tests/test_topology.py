"""topology: edges, the edge–face maps, face adjacency and vertex fans, on analytic cases."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from meshlap import shapes
from meshlap.errors import MeshError
from meshlap.topology import (
    adjacency_matrix,
    boundary_edges,
    edge_faces,
    edges,
    euler_characteristic,
    face_adjacency,
    face_edges,
    halfedges,
    sort_edge_pairs,
    vertex_fan_counts,
)

FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

TET_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def face_arrays(max_vertices, max_faces, min_vertices=1):
    """(m, 3) int64 arrays of indices below a drawn vertex count (repeats allowed)."""
    shape = st.tuples(st.integers(1, max_faces), st.just(3))
    return st.integers(min_vertices, max_vertices).flatmap(
        lambda n: hnp.arrays(np.int64, shape, elements=st.integers(0, n - 1))
    )


# ---------------------------------------------------------------------------------------------
# edges (integer keys) against a row-unique reference


@FAST
@given(face_arrays(30, 40))
def test_edges_matches_row_unique_reference(F):
    H = np.sort(halfedges(F), axis=1)
    E_ref, c_ref = np.unique(H, axis=0, return_counts=True)
    E, c = edges(F, return_counts=True)
    assert E.dtype == np.int64 and c.dtype == np.int64
    np.testing.assert_array_equal(E, E_ref)
    np.testing.assert_array_equal(c, c_ref)
    np.testing.assert_array_equal(edges(F), E_ref)


@FAST
@given(face_arrays(30, 40), st.integers(0, 3))
def test_adjacency_matrix_matches_edge_list_reference(F, extra):
    # any faces (repeated indices, non-manifold edges), and isolated vertices past the last
    n = int(F.max()) + 1 + extra
    E = edges(F)
    E = E[E[:, 0] != E[:, 1]]
    ref = np.zeros((n, n))
    ref[E[:, 0], E[:, 1]] = ref[E[:, 1], E[:, 0]] = 1.0
    A = adjacency_matrix(F, n)
    assert A.has_sorted_indices and A.dtype == np.float64
    np.testing.assert_array_equal(A.toarray(), ref)
    assert A.nnz == 2 * len(E)  # no stored zeros


@FAST
@given(face_arrays(30, 60))
def test_sort_edge_pairs_sorts_lexicographically(F):
    lo, hi = np.sort(F[:, :2], axis=1).T
    n = int(F.max()) + 1
    order, col, row_start = sort_edge_pairs(lo, hi, n)
    key = lo * n + hi
    np.testing.assert_array_equal(key[order], np.sort(key))
    np.testing.assert_array_equal(np.sort(order), np.arange(lo.size))
    np.testing.assert_array_equal(col, hi[order])
    np.testing.assert_array_equal(row_start, np.flatnonzero(np.r_[True, np.diff(lo[order]) != 0]))


def test_indices_too_large_for_edge_keys_are_refused():
    with pytest.raises(MeshError, match="^F: face index 4000000000 too large"):
        edges([[0, 1, 4_000_000_000]])


# ---------------------------------------------------------------------------------------------
# face_edges, edge_faces


@FAST
@given(face_arrays(20, 30))
def test_face_edges_name_each_side(F):
    E, FE = face_edges(F)
    np.testing.assert_array_equal(E, edges(F))
    for k in range(3):  # the side opposite corner k joins corners k+1 and k+2
        side = np.sort(F[:, [(k + 1) % 3, (k + 2) % 3]], axis=1)
        np.testing.assert_array_equal(E[FE[:, k]], side)


def test_tetrahedron_every_edge_has_two_faces_every_face_three_neighbours():
    E, EF = edge_faces(TET_F)
    assert len(E) == 6 and (EF >= 0).all() and (EF[:, 0] < EF[:, 1]).all()
    for (i, j), (f, g) in zip(E, EF, strict=True):
        assert {i, j} <= set(TET_F[f]) and {i, j} <= set(TET_F[g])
    A = face_adjacency(TET_F)
    np.testing.assert_array_equal(A.toarray(), np.ones((4, 4)) - np.eye(4))


def test_single_triangle_is_all_boundary():
    E, EF = edge_faces([[0, 1, 2]])
    assert E.tolist() == [[0, 1], [0, 2], [1, 2]] and EF.tolist() == [[0, -1]] * 3
    assert face_adjacency([[0, 1, 2]]).nnz == 0


@pytest.mark.parametrize("name", ["sphere", "torus", "bumpy-cube"])
def test_closed_meshes_dual_graph_is_three_regular(name):
    _, F = shapes.procedural(name)
    E, EF = edge_faces(F)
    assert (EF >= 0).all()
    A = face_adjacency(F)
    assert (A - A.T).nnz == 0 and A.diagonal().sum() == 0
    np.testing.assert_array_equal(np.asarray(A.sum(axis=1)).ravel(), 3)
    assert A.nnz == 2 * len(E)  # each interior edge: one pair of neighbours, both ways
    assert len(F) - len(E) + np.unique(F).size == euler_characteristic(F)


def test_open_grid_boundary_edges_have_one_face():
    _, F = shapes.plane_grid(nx=5, ny=4)
    E, EF = edge_faces(F)
    one = EF[:, 1] == -1
    np.testing.assert_array_equal(E[one], boundary_edges(F))
    assert one.sum() == 2 * (4 + 3)  # perimeter of a 4 x 3 grid of quads
    # interior faces of the split-quad grid have 3 neighbours, those on the rim fewer
    deg = np.asarray(face_adjacency(F).sum(axis=1)).ravel()
    boundary_sides = np.bincount(EF[one, 0], minlength=len(F))
    np.testing.assert_array_equal(deg, 3 - boundary_sides)


def test_non_manifold_edge_faces_refused_adjacency_links_all():
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4], [2, 1, 5]])
    with pytest.raises(MeshError, match=r"^F: 1 edge used by more than two faces \(first: "
                                        r"\[0, 1\]\)"):
        edge_faces(F)
    A = face_adjacency(F).toarray()
    expected = np.array([[0, 1, 1, 1], [1, 0, 1, 0], [1, 1, 0, 0], [1, 0, 0, 0]])
    np.testing.assert_array_equal(A, expected)


def test_faces_touching_at_a_vertex_are_not_adjacent():
    F = np.array([[0, 1, 2], [0, 3, 4]])  # a bow tie
    assert face_adjacency(F).nnz == 0
    assert vertex_fan_counts(F, 5).tolist() == [2, 1, 1, 1, 1]


@FAST
@given(face_arrays(12, 20, min_vertices=3))
def test_adjacency_matches_shared_edge_reference(F):
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])]
    if len(F) == 0:
        return
    sides = [{frozenset(e) for e in ((a, b), (b, c), (c, a))} for a, b, c in F.tolist()]
    ref = np.array([[float(f != g and bool(sides[f] & sides[g])) for g in range(len(F))]
                    for f in range(len(F))])
    np.testing.assert_array_equal(face_adjacency(F).toarray(), ref)


# ---------------------------------------------------------------------------------------------
# vertex fans
def fan_counts_reference(F, n):
    """Per-vertex union-find over incident faces that share an edge at that vertex."""
    out = np.zeros(n, dtype=np.int64)
    for v in range(n):
        faces = [f for f in range(len(F)) if v in F[f]]
        parent = {f: f for f in faces}

        def find(x, parent=parent):
            while parent[x] != x:
                x = parent[x]
            return x

        for a in faces:
            for b in faces:
                shared = set(F[a]) & set(F[b]) - {v}
                if a != b and shared:
                    parent[find(a)] = find(b)
        out[v] = len({find(f) for f in faces})
    return out


@FAST
@given(face_arrays(9, 14, min_vertices=3))
def test_vertex_fans_match_reference(F):
    F = F[(F[:, 0] != F[:, 1]) & (F[:, 1] != F[:, 2]) & (F[:, 0] != F[:, 2])]
    if len(F) == 0:
        return
    n = int(F.max()) + 1
    np.testing.assert_array_equal(vertex_fan_counts(F, n), fan_counts_reference(F, n))


