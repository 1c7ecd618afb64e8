"""One checker for the arrays every public function takes.

Every public function that takes a mesh calls :func:`validate` (``V, F``) or :func:`check_faces`
(``F, n``) first, so bad input fails the same way everywhere: a :class:`~meshlap.errors.MeshError`
with one line that names the argument (or the file, when ``source`` is given) and the fault. Bad
options go through :func:`check_choice` and raise ``ValueError`` (the rule in
:mod:`meshlap.errors`).

The checks cost one pass over ``V`` (finiteness) and one min/max over ``F``: about 1 % of
assembling the cotangent matrix.
"""

from __future__ import annotations

import numpy as np

from meshlap._arrays import cross_rows
from meshlap.errors import MeshError, one_line, plural

__all__ = [
    "validate",
    "check_faces",
    "check_vertices",
    "check_count",
    "check_field",
    "check_choice",
    "check_number",
    "check_integer",
    "check_seed",
    "check_extent",
]


def _prefix(source, what):
    return f"{source}: {what}" if source else what


def check_vertices(V, *, source=None, name="V"):
    """``V`` as an ``(n, 3)`` float64 C-contiguous array of finite coordinates.

    Parameters
    ----------
    V : (n, 3) array_like of real numbers
    source : str, optional
        A file name to put in front of the message (default: the message names ``V``).
    name : str
        The argument's name in messages, for positions passed under another name
        (``"V_ref: ..."``, never ``"V_ref: V: ..."``).

    Returns
    -------
    V : (n, 3) float64 array
        ``V`` itself when it already is one, else a copy.

    Raises
    ------
    MeshError
        Not numeric, not ``(n, 3)``, or a NaN/inf coordinate.
    """
    where = _prefix(source, name)
    try:
        V = np.asarray(V)
    except (ValueError, TypeError) as exc:  # ragged nested lists
        raise MeshError(f"{where}: not a rectangular array ({one_line(exc)})") from None
    if V.dtype.kind not in "iuf":
        raise MeshError(f"{where}: dtype {V.dtype}, expected real numbers")
    if V.ndim != 2 or V.shape[1] != 3:
        raise MeshError(f"{where}: shape {V.shape}, expected (n, 3)")
    V = np.ascontiguousarray(V, dtype=np.float64)
    bad = ~np.isfinite(V).all(axis=1)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise MeshError(
            f"{where}: {plural(int(bad.sum()), 'vertex', 'vertices')} with NaN/inf coordinates "
            f"(first: vertex {row} = {V[row].tolist()})"
        )
    return V


def check_faces(F, n, *, source=None, name="F"):
    """``F`` as an ``(m, 3)`` int64 C-contiguous array of indices in ``[0, n)``.

    Parameters
    ----------
    F : (m, 3) array_like of integers
        Floats holding exact integers are accepted (and converted); other floats are refused,
        never truncated.
    n : int or None
        Number of vertices; None checks only that indices are non-negative (for topology
        queries that take no vertex count).
    source : str, optional
        A file name to put in front of the message (default: the message names ``F``).
    name : str
        The argument's name in messages (``"F_ref"``).

    Returns
    -------
    F : (m, 3) int64 array

    Raises
    ------
    MeshError
        Not integers, not ``(m, 3)``, no faces, an index outside ``[0, n)``, or ``n`` not a
        vertex count.
    """
    if n is not None:
        n = check_count(n, source=source)
    where = _prefix(source, name)
    try:
        F = np.asarray(F)
    except (ValueError, TypeError) as exc:
        raise MeshError(f"{where}: not a rectangular array ({one_line(exc)})") from None
    if F.size == 0 and F.dtype.kind not in "iu":
        F = F.astype(np.int64)  # an empty list is float64 in NumPy
    if F.dtype.kind not in "iuf":
        raise MeshError(f"{where}: dtype {F.dtype}, expected integers")
    if F.size == 0:
        raise MeshError(f"{where}: no faces")
    if F.ndim != 2 or F.shape[1] != 3:
        raise MeshError(f"{where}: shape {F.shape}, expected (m, 3) triangles")
    if F.dtype.kind == "f":
        if not np.isfinite(F).all() or (F != np.round(F)).any():
            raise MeshError(f"{where}: face indices are not integers")
        if np.abs(F).max() >= 2.0**62:  # would not survive the cast to int64
            raise MeshError(f"{where}: face index {F.flat[np.abs(F).argmax()]:g} out of range")
    elif F.dtype.kind == "u" and F.max() > np.iinfo(np.int64).max:
        raise MeshError(f"{where}: face index {F.max()} out of range")
    F = np.ascontiguousarray(F, dtype=np.int64)
    lo, hi = int(F.min()), int(F.max())
    if lo < 0:
        raise MeshError(f"{where}: negative face index {lo}")
    if n is not None and hi >= n:
        valid = f"valid 0..{n - 1}" if n else "no vertices"
        count = plural(n, "vertex", "vertices")
        raise MeshError(f"{where}: face index {hi} out of range ({count}, {valid})")
    return F


def check_count(n, *, source=None):
    """A vertex count ``n`` as a Python int: a non-negative integer (NumPy integers included).

    Functions that take ``(F, n)`` call ``check_faces(F, check_count(n))``: a float, a string or
    None is refused rather than truncated or left to fail later.

    Raises
    ------
    MeshError
        ``"n: 2.5 is not a vertex count (an integer >= 0)"``.
    """
    if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 0:
        raise MeshError(f"{_prefix(source, 'n')}: {n!r} is not a vertex count (an integer >= 0)")
    return int(n)


def validate(V, F, *, source=None):
    """Check and convert a mesh ``(V, F)``: the checks every public function applies.

    Parameters
    ----------
    V : (n, 3) array_like of real numbers
        Vertex positions; every coordinate finite.
    F : (m, 3) array_like of integers
        Triangles as vertex indices in ``[0, n)``, ``m >= 1``.
    source : str, optional
        A file name for the messages; by default they name the argument (``V`` or ``F``).

    Returns
    -------
    V : (n, 3) float64 C-contiguous array
    F : (m, 3) int64 C-contiguous array
        The inputs themselves when they already have that dtype and layout, else copies.

    Raises
    ------
    MeshError
        One line naming the argument (or file) and the fault; also for no vertices.

    Examples
    --------
    >>> validate([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 3]])
    Traceback (most recent call last):
    ...
    meshlap.errors.MeshError: F: face index 3 out of range (3 vertices, valid 0..2)
    """
    V = check_vertices(V, source=source)
    if not len(V):
        raise MeshError(f"{_prefix(source, 'V')}: no vertices")
    return V, check_faces(F, len(V), source=source)


def check_field(values, n, *, name="values"):
    """A per-vertex field as a float64 array with ``n`` rows of finite numbers.

    Raises
    ------
    MeshError
        Wrong number of rows, not numeric, or a NaN/inf entry.
    """
    try:
        values = np.asarray(values, dtype=np.float64)
    except (ValueError, TypeError) as exc:
        raise MeshError(f"{name}: not an array of numbers ({one_line(exc)})") from None
    if values.ndim not in (1, 2) or len(values) != n:
        raise MeshError(f"{name}: shape {values.shape}, expected ({n},) or ({n}, k)")
    bad = ~np.isfinite(values)
    if bad.any():
        count = int(bad.sum())
        verb = "is" if count == 1 else "are"
        raise MeshError(f"{name}: {plural(count, 'entry', 'entries')} {verb} NaN or inf")
    return values


def check_choice(name, value, choices):
    """``value`` if it is one of ``choices``, else ``ValueError`` naming the option.

    Examples
    --------
    >>> check_choice("mass", "cotan", ("voronoi", "barycentric"))
    Traceback (most recent call last):
    ...
    ValueError: mass: 'cotan' is not one of 'voronoi', 'barycentric'
    """
    if not any(type(value) is type(c) and value == c for c in choices):
        raise ValueError(f"{name}: {value!r} is not one of {', '.join(map(repr, choices))}")
    return value


def _shown(value):
    """``value`` as a message shows it: short, one line."""
    return one_line(repr(value), limit=60)


def check_number(name, value, *, low=None, high=None, low_open=False, high_open=False,
                 finite=True, why=None):
    """``value`` as a float within bounds, else ``ValueError`` naming ``name``.

    Accepts Python and NumPy real numbers (and 0-d arrays of them); refuses strings, None,
    booleans, arrays, NaN, and inf unless ``finite=False``.

    Parameters
    ----------
    name : str
        The argument's name, as the user wrote it (the message starts with it).
    low, high : float, optional
        Bounds; closed unless ``low_open``/``high_open``.
    finite : bool
        Refuse ±inf (NaN is always refused).
    why : str, optional
        Said after the bounds, when they need a reason.

    Examples
    --------
    >>> check_number("alpha", float("nan"), low=0)
    Traceback (most recent call last):
    ...
    ValueError: alpha: nan is not a finite number >= 0
    """
    if (low is None) or (high is None):
        bound = (f" {'>' if low_open else '>='} {low:g}" if low is not None else "") + (
            f" {'<' if high_open else '<='} {high:g}" if high is not None else "")
    else:
        bound = f" in {'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    kind = "a finite number" if finite else "a number"
    bound += f" ({why})" if why else ""
    if isinstance(value, (bool, np.bool_)) or not isinstance(
            value, (int, float, np.integer, np.floating, np.ndarray)):
        raise ValueError(f"{name}: {_shown(value)} is not {kind}{bound}")
    if isinstance(value, np.ndarray):
        if value.ndim or value.dtype.kind not in "iuf":
            raise ValueError(f"{name}: an array of shape {value.shape} is not {kind}{bound}")
        value = value.item()
    x = float(value) if not isinstance(value, int) or abs(value) < 2**1000 else float("inf")
    bad = np.isnan(x) or (finite and not np.isfinite(x))
    if not bad and low is not None:
        bad = x <= low if low_open else x < low
    if not bad and high is not None:
        bad = x >= high if high_open else x > high
    if bad:
        raise ValueError(f"{name}: {_shown(value)} is not {kind}{bound}")
    return x


def check_integer(name, value, *, low=0, high=None, why=None):
    """``value`` as a Python int in ``[low, high]``, else ``ValueError`` naming ``name``.

    Python and NumPy integers are accepted, and floats holding an exact integer (``3.0``);
    ``2.5``, NaN, inf, ``"5"``, None and booleans are refused, never truncated. ``why`` is
    said after the bounds (``"the mesh has 42 vertices"``).

    Examples
    --------
    >>> check_integer("iterations", 2.5)
    Traceback (most recent call last):
    ...
    ValueError: iterations: 2.5 is not an integer >= 0
    """
    bound = f" in [{low}, {high}]" if (low is not None and high is not None) else (
        f" >= {low}" if low is not None else (f" <= {high}" if high is not None else ""))
    what = f"{name}: {_shown(value)} is not an integer{bound}" + (f" ({why})" if why else "")
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(what)
    if isinstance(value, (float, np.floating)):
        if not np.isfinite(value) or value != np.round(value):
            raise ValueError(what)
        value = int(value)
    if not isinstance(value, (int, np.integer)):
        raise ValueError(what)
    value = int(value)
    if (low is not None and value < low) or (high is not None and value > high):
        raise ValueError(what)
    return value


def check_seed(value, *, name="seed"):
    """A seed for ``numpy.random.default_rng``: an integer >= 0 or a ``SeedSequence``.

    Required (None is refused: the draw could not be repeated); floats, strings and negative
    numbers are refused with one line naming ``name``, not NumPy's message.
    """
    if isinstance(value, np.random.SeedSequence):
        return value
    if value is None:
        raise ValueError(f"{name}: None; a seed is required (an integer >= 0), so that the "
                         "same call gives the same numbers")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) \
            or value < 0:
        raise ValueError(f"{name}: {_shown(value)} is not a seed (an integer >= 0 or a "
                         "numpy.random.SeedSequence)")
    return int(value)


def check_extent(V, F, *, source=None, what="V"):
    """Refuse a mesh with no length scale: every face of zero area (all vertices coincident,
    or every face degenerate), or every edge of length zero.

    The functions that need a scale (a step relative to the edge length, noise relative to the
    diagonal, a ratio of areas or volumes) call it after :func:`validate`, so such a mesh gets
    one :class:`~meshlap.errors.MeshError` line instead of a division by zero inside.

    Returns
    -------
    area : float
        The total surface area (> 0).
    """
    V, F = validate(V, F, source=source)
    T = V[F]
    cross = cross_rows(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0])
    area = 0.5 * float(np.sqrt(np.einsum("ij,ij->i", cross, cross)).sum())
    if not area > 0:
        where = source or what  # "scan.obj: all 4 vertices ...": the file's name says which mesh
        if np.ptp(V[np.unique(F)], axis=0).max() == 0:
            raise MeshError(f"{where}: all {plural(len(np.unique(F)), 'vertex', 'vertices')} "
                            "of the faces coincide (no edge has a length): the mesh has no "
                            "size to scale by")
        raise MeshError(f"{where}: every face has zero area (the mesh is degenerate: "
                        f"{plural(len(F), 'face')} on lines or points)")
    return area
