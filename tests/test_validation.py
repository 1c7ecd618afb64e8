"""validation: one checker, and every public function that takes a mesh refuses corrupted arrays.

The functions under test are *found*, not listed: every public function of every public
``meshlap`` module with a parameter named ``V`` or ``F`` (so ``(V, F)``, ``(F, n)``,
``(values, F)``, ``(V, radius)``, ...). A new public function is tested the day it is written;
one that needs an argument this file cannot make fails :func:`test_every_target_can_be_called`
until :data:`ARGUMENTS` says how to make it. Each corruption must give a one-line
:class:`~meshlap.errors.MeshError` that names the argument at fault (``"V: ..."``, or
``"<file>: V: ..."`` where a function names its file first).
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import re
import warnings

import meshlap
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from meshlap.errors import MeshError
from meshlap.validation import check_choice, check_faces, check_field, check_vertices, validate

#: Public functions that take a ``V`` but are kernels over arrays their callers have already
#: validated, with the reason. Adding to this needs a reason a reviewer accepts.
EXEMPT = {
    "meshlap.geometry.face_blocks": "a blocked kernel over checked arrays (takes Ft, not F); "
    "every caller validates first",
}


def _public_modules():
    for info in pkgutil.walk_packages(meshlap.__path__, "meshlap."):
        parts = info.name.split(".")
        if any(p.startswith("_") for p in parts) or info.name == "meshlap.cli":
            continue
        try:
            yield importlib.import_module(info.name)
        except ImportError:  # the report extra is not installed: its modules are not public then
            continue


def _targets():
    out = {}
    for module in _public_modules():
        exported = getattr(module, "__all__", None)
        for attr, fn in vars(module).items():
            if attr.startswith("_") or not inspect.isfunction(fn):
                continue
            if fn.__module__ != module.__name__:
                continue
            if exported is not None and attr not in exported:
                continue
            params = inspect.signature(fn).parameters
            qualname = f"{module.__name__}.{attr}"
            if ({"V", "F"} & set(params)) and qualname not in EXEMPT:
                out[qualname] = fn
    return out


TARGETS = _targets()


def test_discovery_finds_the_known_entry_points():
    """If discovery broke, every test below would pass vacuously."""
    expected = {
        "meshlap.curvature.mean_curvature", "meshlap.curvature.gaussian_curvature",
        "meshlap.curvature.angle_defect", "meshlap.curvature.fill_boundary",
        "meshlap.operators.cotan_matrix", "meshlap.operators.uniform_laplacian",
        "meshlap.geometry.face_normals", "meshlap.mesh.check_mesh", "meshlap.mesh.save_mesh",
        "meshlap.topology.edges", "meshlap.topology.vertex_fan_counts",
        "meshlap.shapes.sphere_curvature",
    }
    assert expected <= set(TARGETS), sorted(expected - set(TARGETS))
    assert len(TARGETS) >= 35


# ---------------------------------------------------------------------------------------------
# How to call a target: one value per parameter name, made from a valid mesh.


def _mesh_path(V, F, tmp):
    return tmp / "m.obj"


#: parameter name -> f(V, F, tmp_path) giving a valid value for it.
ARGUMENTS = {
    "V": lambda V, F, tmp: V,
    "F": lambda V, F, tmp: F,
    "n": lambda V, F, tmp: len(V),
    "values": lambda V, F, tmp: np.zeros(len(V)),
    "path": _mesh_path,
    "name": lambda V, F, tmp: "mesh",
    "radius": lambda V, F, tmp: 1.0,
    "R": lambda V, F, tmp: 1.0,
    "r": lambda V, F, tmp: 0.4,
    "a": lambda V, F, tmp: 1.0,
    "b": lambda V, F, tmp: 0.8,
    "c": lambda V, F, tmp: 0.6,
    "points": lambda V, F, tmp: V[:1],
    "V_ref": lambda V, F, tmp: V.copy(),
    "N": lambda V, F, tmp: np.tile([0.0, 0.0, 1.0], (len(F), 1)),
    "P": lambda V, F, tmp: V[:2],
    "count": lambda V, F, tmp: 10,
    "angle": lambda V, F, tmp: 30.0,
    "alpha": lambda V, F, tmp: 0.01,
    "seed": lambda V, F, tmp: 0,
    "k": lambda V, F, tmp: 1,
    "x": lambda V, F, tmp: 1.0,
    "lam": lambda V, F, tmp: 1e-4,
    "t": lambda V, F, tmp: 1e-3,
    "mu": lambda V, F, tmp: -0.53,
    "iterations": lambda V, F, tmp: 1,
    "method": lambda V, F, tmp: "implicit",
    "V0": lambda V, F, tmp: V,
    "V1": lambda V, F, tmp: V.copy(),
    "Phi": lambda V, F, tmp: np.ones((len(V), 1)),
    "fields": lambda V, F, tmp: {"x": V[:, 0]},
    "reference": lambda V, F, tmp: V.copy(),
    "edges": lambda V, F, tmp: {"sharp": np.ones(len(_dihedral(V, F)), dtype=bool)},
    "radii": lambda V, F, tmp: np.array([1.0, 0.8, 0.6]),
    "normals": lambda V, F, tmp: np.tile([0.0, 0.0, 1.0], (len(V), 1)),
    # the oracle (meshlap.tuning), called with method="implicit": one axis, the time over l̄²
    "truth": lambda V, F, tmp: _truth(V, F),
    "measure": lambda V, F, tmp: _truth(V, F).errors,
    "lbar": lambda V, F, tmp: 1.0,
    "level": lambda V, F, tmp: 0.5,
    "direction": lambda V, F, tmp: "normal",
    "outer": lambda V, F, tmp: {},
    "params": lambda V, F, tmp: {"lam": 1e-4, "iterations": 1},
    # denoise.blind_missing: nothing given, so the blind rule runs on the mesh
    "given": lambda V, F, tmp: {},
    # report.experiments.timed_eigenbasis: a cache folder and the mesh's sha256
    "cache": lambda V, F, tmp: tmp / "eigen-cache",
    "sha256": lambda V, F, tmp: "0" * 64,
}


def _truth(V, F):
    from meshlap.groundtruth import GroundTruth

    return GroundTruth(TET_V, TET_F)


def _dihedral(V, F):
    from meshlap.metrics import dihedral_angles

    return dihedral_angles(V, F)[0]


def _required(fn):
    return [p.name for p in inspect.signature(fn).parameters.values()
            if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]


def _required_keywords(fn):
    return [p.name for p in inspect.signature(fn).parameters.values()
            if p.default is p.empty and p.kind == p.KEYWORD_ONLY]


#: Where one parameter name means different things: (function name, parameter) -> value.
SPECIFIC = {
    ("eigen_errors", "lam"): lambda V, F, tmp: np.zeros(1),
    ("line", "values"): lambda V, F, tmp: [1.0],
    ("evaluate", "points"): lambda V, F, tmp: {"one": {"lam": 1.0}},
    ("measures", "P"): lambda V, F, tmp: V.copy(),
    ("smoothing_views", "P"): lambda V, F, tmp: V.copy(),
    ("flipped_faces", "P"): lambda V, F, tmp: V.copy(),
    ("feature_dihedrals", "P"): lambda V, F, tmp: V.copy(),
    # points on (or off) an ellipsoid need a normal: none may sit at its centre
    ("ellipsoid_frames", "V"): lambda V, F, tmp: V + 2.0,
    ("predicted_mean_curvature", "V"): lambda V, F, tmp: V + 2.0,
    ("predicted_angle_defect", "V"): lambda V, F, tmp: V + 2.0,
}


def _argument(fn, name, V, F, tmp):
    return SPECIFIC.get((fn.__name__, name), ARGUMENTS[name])(V, F, tmp)


def _call(fn, V, F, tmp, override=None):
    """``fn`` called with a valid value for each required parameter, or ``override``'s."""
    args = {name: _argument(fn, name, V, F, tmp) for name in _required(fn)}
    args.update({k: v for k, v in (override or {}).items() if k in args})
    keywords = {name: _argument(fn, name, V, F, tmp) for name in _required_keywords(fn)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # degenerate random faces warn; not what is tested here
        return fn(*args.values(), **keywords)


TET_V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
TET_F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


@pytest.mark.parametrize("qualname", sorted(TARGETS))
def test_every_target_can_be_called(qualname, tmp_path):
    """Each target runs on a valid mesh, so the corruption tests exercise its checks."""
    fn = TARGETS[qualname]
    missing = [p for p in _required(fn) + _required_keywords(fn) if p not in ARGUMENTS]
    assert not missing, f"{qualname}: add a valid value for {missing} to ARGUMENTS"
    try:
        _call(fn, TET_V, TET_F, tmp_path)
    except RuntimeError as exc:  # the renderer without an OpenGL platform: its checks come first
        if "OpenGL" not in str(exc) and "platform" not in str(exc).lower():
            raise


# ---------------------------------------------------------------------------------------------
# Corruptions: (which argument, what it does to the valid arrays)


def _v_corruptions(V, F, draw):
    i = draw(st.integers(0, len(V) - 1))
    k = draw(st.integers(0, 2))
    nan = V.copy()
    nan[i, k] = draw(st.sampled_from([np.nan, np.inf, -np.inf]))
    return {
        "nan/inf coordinate": nan,
        "two columns": V[:, :2],
        "four columns": np.concatenate([V, V[:, :1]], axis=1),
        "flat": V.ravel(),
        "ragged list": [list(row) for row in V[:-1]] + [[0.0, 1.0]],
        "strings": V.astype(str),
        "complex": V.astype(complex),
        "no vertices": V[:0],
    }


def _f_corruptions(V, F, draw):
    n, j = len(V), draw(st.integers(0, len(F) - 1))
    big, neg, frac, nanf = F.copy(), F.copy(), F.astype(float), F.astype(float)
    big[j, draw(st.integers(0, 2))] = n + draw(st.integers(0, 10**12))
    neg[j, draw(st.integers(0, 2))] = -draw(st.integers(1, 10**12))
    frac[j, 0] += draw(st.sampled_from([0.4, 0.5, -0.25, 1e-9]))
    nanf[j, 1] = np.nan
    return {
        "index out of range": big,
        "negative index": neg,
        "fractional index": frac,
        "float faces + 0.4": F + 0.4,
        "NaN index": nanf,
        "two columns": F[:, :2],
        "quads": np.concatenate([F, F[:, :1]], axis=1),
        "flat": F.ravel(),
        "empty array": F[:0],
        "empty list": [],
        "ragged list": [list(row) for row in F[:-1]] + [[0, 1]],
        "bool": F.astype(bool),
        "strings": F.astype(str),
    }


finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


@st.composite
def meshes(draw):
    n = draw(st.integers(3, 12))
    V = draw(hnp.arrays(np.float64, (n, 3), elements=finite))
    F = draw(hnp.arrays(np.int64, (draw(st.integers(1, 12)), 3), elements=st.integers(0, n - 1)))
    return V, F


def _names_argument(message, arg):
    return re.search(rf"(^|: ){re.escape(arg)}: ", message) is not None


def _assert_refused(fn, qualname, arg, how, mesh, tmp, override):
    with pytest.raises(MeshError) as info:
        _call(fn, *mesh, tmp, override)
    msg = str(info.value)
    assert "\n" not in msg, f"{qualname} ({how}): message is not one line: {msg!r}"
    assert _names_argument(msg, arg), f"{qualname} ({how}): {msg!r} does not name {arg}"


SETTINGS = settings(max_examples=10, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow,
                                           HealthCheck.function_scoped_fixture])
N_TARGETS = sorted(q for q, fn in TARGETS.items() if "n" in inspect.signature(fn).parameters)
#: (function, argument) for every argument named V or F of every target.
ARRAY_CASES = sorted((q, arg) for q, fn in TARGETS.items() for arg in ("V", "F")
                     if arg in inspect.signature(fn).parameters)


def _corruptions(fn, arg, V, F, draw):
    params = inspect.signature(fn).parameters
    if arg == "V":
        bad = _v_corruptions(V, F, draw)
        if "F" not in params:  # positions alone may be no points: an empty set is not corrupt
            del bad["no vertices"]
    else:
        bad = _f_corruptions(V, F, draw)
        if "V" not in params and "n" not in params:
            del bad["index out of range"]  # no vertex count, no range (huge: test_topology)
    return bad


@pytest.mark.parametrize("qualname, arg", ARRAY_CASES)
@SETTINGS
@given(mesh=meshes(), data=st.data())
def test_corrupted_arrays_are_refused_naming_the_argument(qualname, arg, mesh, data, tmp_path):
    """Every corruption, on each drawn mesh (hypothesis draws the mesh and where to corrupt)."""
    fn = TARGETS[qualname]
    for how, value in _corruptions(fn, arg, *mesh, data.draw).items():
        _assert_refused(fn, qualname, arg, how, mesh, tmp_path, {arg: value})


@pytest.mark.parametrize("qualname", N_TARGETS)
@SETTINGS
@given(mesh=meshes())
def test_a_vertex_count_too_small_or_not_a_count_is_refused(qualname, mesh, tmp_path):
    fn = TARGETS[qualname]
    V, F = mesh
    # fewer vertices than the faces use: the faces are at fault
    _assert_refused(fn, qualname, "F", "n too small", mesh, tmp_path, {"n": int(F.max())})
    counts = [-1, 2.5, "4", np.nan, True]
    if fn is not check_faces:  # check_faces(F, None) means "no count": a documented use
        counts.append(None)
    for n in counts:
        _assert_refused(fn, qualname, "n", f"n = {n!r}", mesh, tmp_path, {"n": n})


# ---------------------------------------------------------------------------------------------
# The checker itself


def test_validate_converts_and_keeps_good_arrays():
    V, F = validate(TET_V.astype(np.float32), TET_F.astype(np.int32))
    assert V.dtype == np.float64 and V.flags.c_contiguous
    assert F.dtype == np.int64 and F.flags.c_contiguous
    V2, F2 = validate(V, F)
    assert V2 is V and F2 is F, "no copy when already float64/int64 C-contiguous"
    assert validate(np.asfortranarray(TET_V), TET_F)[0].flags.c_contiguous
    _, Ff = validate(TET_V, TET_F.astype(float))  # integral floats are accepted
    np.testing.assert_array_equal(Ff, TET_F)


@pytest.mark.parametrize(
    "V, F, fault",
    [
        (TET_V[:, :2], TET_F, "V: shape"),
        (TET_V.ravel(), TET_F, "V: shape"),
        (TET_V[:0], TET_F, "V: no vertices"),
        (TET_V, TET_F[:, :2], "F: shape"),
        (TET_V, np.zeros((0, 3), int), "F: no faces"),
        (TET_V, [], "F: no faces"),
        (np.where(np.eye(4, 3) == 1, np.nan, TET_V), TET_F, "NaN/inf"),
        (np.where(np.eye(4, 3) == 1, np.inf, TET_V), TET_F, "NaN/inf"),
        (TET_V, TET_F - 1, "negative face index -1"),
        (TET_V, TET_F + 1, "face index 4 out of range"),
        (TET_V, TET_F + 0.5, "not integers"),
        (TET_V.astype(str), TET_F, "expected real numbers"),
        (TET_V, TET_F.astype(bool), "expected integers"),
        (TET_V, TET_F * 1e30, "out of range"),
        (TET_V, np.array([[0, 1, 2**64 - 1]], dtype=np.uint64), "out of range"),
        ([[0, 0, 0], [1, 0]], TET_F, "not a rectangular"),
    ],
)
def test_validate_refuses_with_the_source_first(V, F, fault):
    with pytest.raises(MeshError, match=re.escape(fault)) as info:
        validate(V, F, source="thing")
    msg = str(info.value)
    assert msg.startswith("thing: ") and "\n" not in msg


def test_check_vertices_and_faces_alone():
    assert check_vertices(TET_V) is TET_V
    np.testing.assert_array_equal(check_faces(TET_F, None), TET_F)  # n unknown: only >= 0
    with pytest.raises(MeshError, match="^F: negative face index -2$"):
        check_faces([[0, 1, -2]], None)
    with pytest.raises(MeshError, match="^n: "):
        check_faces(TET_F, -1)
    with pytest.raises(MeshError, match="^n: "):
        check_faces(TET_F, 4.0)


def test_check_field_and_choice():
    np.testing.assert_array_equal(check_field([1, 2], 2), [1.0, 2.0])
    with pytest.raises(MeshError, match=r"^H: shape \(3,\), expected \(2,\) or \(2, k\)$"):
        check_field([1, 2, 3], 2, name="H")
    with pytest.raises(MeshError, match="^values: 1 entry are NaN or inf$|^values: 1 entry is"):
        check_field([1, np.nan], 2)
    with pytest.raises(ValueError, match="^mass: 'x' is not one of 'a', 'b'$") as info:
        check_choice("mass", "x", ("a", "b"))
    assert not isinstance(info.value, MeshError), "a bad option is not bad mesh data"
