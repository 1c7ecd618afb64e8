"""The original coursework's way of building the cotangent Laplacian, kept only to be timed.

A Python loop over faces writing cotangents (from ``arccos`` of normalised dot products) into a
``scipy.sparse.lil_matrix``, with barycentric vertex areas. ``bench/operators.py`` and section 3
of the report time it against :func:`meshlap.operators.laplace_beltrami`; the tests check that it
computes the same matrices, so the comparison is like for like. Nothing else should call it.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def cotan_loop(V, F):
    """Cotangent matrix and barycentric mass matrix by a per-face Python loop.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    C : (n, n) csr_matrix
        Same convention as :func:`meshlap.operators.cotan_matrix` (NSD, ½(cot α + cot β)).
    M : (n, n) sparse diagonal
        Barycentric areas, as ``mass_matrix(V, F, kind="barycentric")``.
    """
    n = len(V)
    C = sp.lil_matrix((n, n))
    area = np.zeros(n)
    for f in F:  # deliberately the slow way: this is what is being measured
        p = V[f]
        for k in range(3):
            i, j = f[(k + 1) % 3], f[(k + 2) % 3]
            u = p[(k + 1) % 3] - p[k]
            w = p[(k + 2) % 3] - p[k]
            cos = np.dot(u, w) / (np.linalg.norm(u) * np.linalg.norm(w))
            cot = 0.5 / np.tan(np.arccos(cos))
            C[i, j] += cot
            C[j, i] += cot
            C[i, i] -= cot
            C[j, j] -= cot
        a = 0.5 * np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]))
        for v in f:
            area[v] += a / 3
    return C.tocsr(), sp.diags(area)
