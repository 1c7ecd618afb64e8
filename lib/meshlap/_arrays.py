"""Small array helpers the math modules share: safe division, row cross products, sparse diagonals,
array digests."""

from __future__ import annotations

import hashlib

import numpy as np
import scipy.sparse as sp

__all__ = ["safe_divide", "cross_rows", "diagonal_matrix", "array_sha256"]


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
