"""Small array helpers the math modules share: safe division, row cross products, sparse diagonals,
array digests, results kept by the content of the arrays they came from."""

from __future__ import annotations

import hashlib
from collections import OrderedDict

import numpy as np
import scipy.sparse as sp

__all__ = ["safe_divide", "cross_rows", "diagonal_matrix", "array_sha256", "memo_by_content"]


def safe_divide(a, b, *, fill=0.0):
    """``a / b`` where ``b != 0``, ``fill`` elsewhere, with no division warning; float64.

    ``b`` broadcasts against ``a`` (e.g. lengths ``(n, 1)`` against vectors ``(n, 3)``).

    Examples
    --------
    >>> safe_divide(np.array([1.0, 2.0]), np.array([2.0, 0.0])).tolist()
    [0.5, 0.0]
    """
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    out = np.full(np.broadcast_shapes(a.shape, b.shape), fill, dtype=np.float64)
    return np.divide(a, b, out=out, where=b != 0)


def cross_rows(a, b):
    """``a × b`` row by row for two (k, 3) float arrays: ``np.cross(a, b)``'s numbers to the bit
    (the same products and differences, in the same order), without its axis juggling and
    temporaries (2-6x faster on the (m, 3) arrays of a mesh's faces, where it is called per
    face normal, area and volume).

    Examples
    --------
    >>> cross_rows(np.array([[1.0, 0, 0]]), np.array([[0.0, 1, 0]])).tolist()
    [[0.0, 0.0, 1.0]]
    """
    out = np.empty(np.broadcast_shapes(np.shape(a), np.shape(b)), dtype=np.float64)
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    np.multiply(a1, b2, out=out[:, 0])
    out[:, 0] -= a2 * b1
    np.multiply(a2, b0, out=out[:, 1])
    out[:, 1] -= a0 * b2
    np.multiply(a0, b1, out=out[:, 2])
    out[:, 2] -= a1 * b0
    return out


def diagonal_matrix(d):
    """``(n, n)`` CSR matrix with ``d`` on its diagonal (one stored entry per row, even zeros)."""
    d = np.asarray(d, dtype=np.float64)
    n = d.size
    idx = np.int32 if n < np.iinfo(np.int32).max else np.int64
    return sp.csr_matrix((d, np.arange(n, dtype=idx), np.arange(n + 1, dtype=idx)), shape=(n, n))


def array_sha256(V, F):
    """sha256 of a mesh given as arrays (float64 ``V`` bytes, then int64 ``F`` bytes)."""
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(V, dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(F, dtype=np.int64).tobytes())
    return h.hexdigest()


_MEMO: OrderedDict = OrderedDict()
MEMO_SIZE = 16


def _digest(arrays):
    h = hashlib.blake2b(digest_size=16)
    for a in arrays:
        a = np.ascontiguousarray(a)
        h.update(f"{a.dtype.str}{a.shape};".encode())
        h.update(a.view(np.uint8).reshape(-1) if a.size else b"")
    return h.digest()


def memo_by_content(label, arrays, compute):
    """``compute()``, kept under ``label`` and the contents (dtype, shape, bytes) of ``arrays``.

    For what a run asks of the same arrays at every step (a mesh's edge-face pairs at each
    smoothing iteration): the same contents give the kept value, an array edited in place is
    computed afresh. The last :data:`MEMO_SIZE` values are kept; arrays in the value (alone or
    in a tuple) are made read-only, so no caller can change what the next one gets.

    Examples
    --------
    >>> F = np.array([[0, 1, 2]])
    >>> memo_by_content("max", (F,), lambda: int(F.max()))
    2
    """
    key = (label, _digest(arrays))
    if key in _MEMO:
        _MEMO.move_to_end(key)
        return _MEMO[key]
    value = compute()
    for v in value if isinstance(value, tuple) else (value,):
        if isinstance(v, np.ndarray):
            v.flags.writeable = False
    _MEMO[key] = value
    while len(_MEMO) > MEMO_SIZE:
        _MEMO.popitem(last=False)
    return value
