"""Benchmark: meshlap.operators against libigl and gpytoolbox (a script, not a test).

    python bench/operators.py [--sizes 10k,100k,1M] [--repeat 3] [--no-armadillo]

Prints one table (operation × mesh, median wall time of --repeat runs) and writes it as JSON to
bench/results/operators.json. Meshes: tori of the requested face counts, and the course's
armadillo when $MESHLAP_MESH_DIR/armadillo.obj exists.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
import warnings
from pathlib import Path

import meshlap.operators as op
import numpy as np
import scipy.sparse as sp

try:
    import igl
except ImportError:  # the table then shows "—" for libigl
    igl = None
try:
    import gpytoolbox as gpy
except ImportError:
    gpy = None

HERE = Path(__file__).resolve().parent


def torus_mesh(faces):
    """A torus with about ``faces`` faces (nu = 2 nv), via meshlap.shapes when present."""
    nv = max(3, int(round(np.sqrt(faces / 4))))
    nu = max(3, int(round(faces / (2 * nv))))
    try:
        from meshlap.shapes import torus

        return torus(R=1.0, r=0.4, nu=nu, nv=nv)
    except ImportError:
        u = np.linspace(0, 2 * np.pi, nu, endpoint=False)
        v = np.linspace(0, 2 * np.pi, nv, endpoint=False)
        U, W = np.meshgrid(u, v, indexing="ij")
        ring = 1.0 + 0.4 * np.cos(W)
        V = np.stack([ring * np.cos(U), ring * np.sin(U), 0.4 * np.sin(W)], -1).reshape(-1, 3)
        i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
        a, b = i * nv + j, (i + 1) % nu * nv + j
        c, d = (i + 1) % nu * nv + (j + 1) % nv, i * nv + (j + 1) % nv
        F = np.concatenate([np.stack([a, b, c], -1), np.stack([a, c, d], -1)]).reshape(-1, 3)
        return V, F.astype(np.int64)


def parse_size(s):
    s = s.strip().lower()
    mult = {"k": 1_000, "m": 1_000_000}.get(s[-1], 1)
    return int(float(s[:-1] if s[-1] in "km" else s) * mult)


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def coursework_loop(V, F):
    """The original coursework's approach: a Python loop over faces into a ``lil_matrix``.

    Angles by arccos of normalised dot products, barycentric mass; reimplemented here only to
    measure how much slower it is (the library never does this).
    """
    n = len(V)
    C = sp.lil_matrix((n, n))
    area = np.zeros(n)
    for f in F:
        p = V[f]
        for k in range(3):
            i, j, o = f[(k + 1) % 3], f[(k + 2) % 3], k
            u = p[(o + 1) % 3] - p[o]
            w = p[(o + 2) % 3] - p[o]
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


def gaussian_meshlap():
    try:
        from meshlap.curvature import gaussian_curvature

        return "meshlap.curvature.gaussian_curvature", gaussian_curvature
    except ImportError:
        from meshlap.geometry import face_angles

        def defect(V, F):
            s = np.bincount(F.ravel(), weights=face_angles(V, F).ravel(), minlength=len(V))
            return 2 * np.pi - s

        return "angle defect (geometry.face_angles + bincount)", defect


def bench_mesh(name, V, F, repeat, rows):
    n = len(V)
    VORONOI = igl.MASSMATRIX_TYPE_VORONOI if igl else None
    gauss_name, gauss = gaussian_meshlap()
    pattern = op.cotan_pattern(F, n)
    Vn = V + 1e-3 * np.random.default_rng(0).normal(size=V.shape)  # "new positions"

    cases = {
        "C + M first assembly": (
            lambda: op.laplace_beltrami(V, F),
            igl and (lambda: (igl.cotmatrix(V, F), igl.massmatrix(V, F, VORONOI))),
            gpy and (lambda: (gpy.cotangent_laplacian(V, F), gpy.massmatrix(V, F))),
        ),
        "C + M rebuild (pattern cached)": (
            lambda: op.laplace_beltrami(Vn, F, pattern=pattern),
            igl and (lambda: (igl.cotmatrix(Vn, F), igl.massmatrix(Vn, F, VORONOI))),
            gpy and (lambda: (gpy.cotangent_laplacian(Vn, F), gpy.massmatrix(Vn, F))),
        ),
        "cotan pattern only": (lambda: op.cotan_pattern(F, n), None, None),
        "uniform L": (
            lambda: op.uniform_laplacian(F, n),
            # libigl has no umbrella operator: adjacency + row normalisation is the equivalent.
            igl and (lambda: _igl_uniform(F, n)),
            None,
        ),
        "Gaussian curvature": (
            lambda: gauss(V, F),
            igl and (lambda: igl.gaussian_curvature(V, F)),
            gpy and (lambda: gpy.angle_defect(V, F)),
        ),
    }
    for op_name, (ours, theirs_igl, theirs_gpy) in cases.items():
        t_ours = median_time(ours, repeat)
        t_igl = median_time(theirs_igl, repeat) if theirs_igl else None
        t_gpy = median_time(theirs_gpy, repeat) if theirs_gpy else None
        rows.append(
            {
                "operation": op_name,
                "mesh": name,
                "faces": int(len(F)),
                "vertices": int(n),
                "meshlap_s": t_ours,
                "libigl_s": t_igl,
                "gpytoolbox_s": t_gpy,
                "meshlap_over_libigl": (t_ours / t_igl) if t_igl else None,
            }
        )
        print(_fmt_row(rows[-1]), flush=True)
    return gauss_name


def _igl_uniform(F, n):
    A = igl.adjacency_matrix(F)
    deg = np.asarray(A.sum(axis=1)).ravel()
    return sp.diags(1.0 / np.maximum(deg, 1)) @ A - sp.eye(n)


def _t(x):
    return "—" if x is None else f"{x:8.4f}"


HEADER = (
    f"{'operation':34s} {'mesh':>14s} {'faces':>9s} {'meshlap s':>9s} {'libigl s':>9s} "
    f"{'gpy s':>9s} {'ml/igl':>7s}"
)


def _fmt_row(r):
    ratio = "—" if r["meshlap_over_libigl"] is None else f"{r['meshlap_over_libigl']:.2f}"
    return (
        f"{r['operation']:34s} {r['mesh']:>14s} {r['faces']:>9d} {_t(r['meshlap_s']):>9s} "
        f"{_t(r['libigl_s']):>9s} {_t(r['gpytoolbox_s']):>9s} {ratio:>7s}"
    )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10k,100k,1M", help="torus face counts, e.g. 10k,100k,1M")
    ap.add_argument("--repeat", type=int, default=3, help="runs per timing; the median is kept")
    ap.add_argument("--no-armadillo", action="store_true")
    ap.add_argument("--out", default=str(HERE / "results" / "operators.json"))
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore", op.DegenerateFaceWarning)

    meshes = [(f"torus {s}", *torus_mesh(parse_size(s))) for s in args.sizes.split(",")]
    mesh_dir = os.environ.get("MESHLAP_MESH_DIR")
    arma = Path(mesh_dir) / "armadillo.obj" if mesh_dir else None
    if not args.no_armadillo and arma and arma.is_file():
        import trimesh

        m = trimesh.load(arma, process=False)
        meshes.append(("armadillo", np.asarray(m.vertices, float), np.asarray(m.faces, np.int64)))

    print(HEADER)
    rows = []
    gauss_name = None
    for name, V, F in meshes:
        V = np.ascontiguousarray(V, dtype=np.float64)
        F = np.ascontiguousarray(F, dtype=np.int64)
        gauss_name = bench_mesh(name, V, F, args.repeat, rows)

    # The coursework's per-face loop, at 10k faces only (it is ~400x slower).
    V, F = torus_mesh(10_000)
    t_loop = median_time(lambda: coursework_loop(V, F), 1)
    t_vec = median_time(lambda: op.laplace_beltrami(V, F), max(args.repeat, 5))
    loop = {"faces": int(len(F)), "loop_s": t_loop, "meshlap_s": t_vec, "ratio": t_loop / t_vec}
    print(
        f"\ncoursework per-face loop into lil_matrix, torus {len(F)} faces: {t_loop:.2f} s; "
        f"meshlap.laplace_beltrami {t_vec * 1e3:.2f} ms; loop / vectorised = {loop['ratio']:.0f}x"
    )
    print(f"Gaussian curvature timed as: {gauss_name} (libigl: integrated angle defect only)")

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    meta = {
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "scipy": __import__("scipy").__version__,
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
        "repeat": args.repeat,
        "gaussian_curvature": gauss_name,
    }
    out.write_text(json.dumps({"meta": meta, "rows": rows, "coursework_loop": loop}, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
