"""Benchmark: sparse solvers for implicit smoothing with the operator refreshed (a script).

    python bench/implicit_solvers.py [--nu 1000 --nv 500] [--ratios 2.5,1e4] [--no-fandisk]

``smoothing.implicit(update=True)`` solves ``(M − λC) X = M P`` with a new matrix every step, on
the same sparsity pattern. This measures what each candidate costs for the first system and for
the second one (the next step's matrix, same pattern), so whether reusing the symbolic analysis
pays: SuperLU (``meshlap.solvers.factor``, symmetric mode: no reuse possible), warm-started
Jacobi-CG (``solvers.pcg``, nothing to reuse), ``cholespy`` (its API builds the whole factor in
the constructor: no reuse) and ``pypardiso`` (MKL PARDISO, SPD mode on the upper triangle:
phase 11 analysis once, then phase 22 numeric factorisation + phase 33 solve per step). CHOLMOD
(scikit-sparse) does not build here (``../shared/FINDINGS.md``). Meshes: the 1M-face torus of
``bench/smoothing.py`` at λ/h̄² = 2.5 and 1e4, and ``smoothing/fandisk_ns`` when the course meshes
are found ($MESHLAP_MESH_DIR). Errors are max-norm, relative to the SuperLU solution. Writes
bench/results/implicit_solvers.json.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from meshlap import geometry, operators, shapes, smoothing, solvers
from meshlap._files import write_text

HERE = Path(__file__).resolve().parent


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def _system(P, F, lam, pattern):
    """``M − λC`` on the cotan pattern itself (SciPy's ``M - lam * C`` drops entries that happen
    to be 0, so two steps' matrices could differ in pattern), and ``M P``."""
    C, M = operators.laplace_beltrami(P, F, pattern=pattern)
    A = C.copy()
    A.data *= -lam
    A.data[pattern.diag] += M.diagonal()
    return A, M @ P, P


def systems(V, F, lam):
    """The first two systems of an updated implicit run, on one sparsity pattern."""
    pattern = operators.cotan_pattern(F, len(V))
    P = smoothing.implicit(V, F, lam, 1, update=False, preserve_volume=False)
    return _system(V, F, lam, pattern), _system(P, F, lam, pattern)


def run_splu(cases):
    out = {}
    for k, (A, B, _) in enumerate(cases, 1):
        t, f = timed(lambda A=A: solvers.factor(A, method="splu"))
        ts, X = timed(lambda f=f, B=B: f.solve(B))
        out[f"step{k}_s"] = t + ts
        out[f"step{k}_factor_s"] = t
        out[f"X{k}"] = X
    return out


def run_cg(cases):
    out = {}
    for k, (A, B, X0) in enumerate(cases, 1):
        t, (X, its) = timed(lambda A=A, B=B, X0=X0: solvers.pcg(A, B, x0=X0, rtol=1e-10))
        out[f"step{k}_s"], out[f"X{k}"], out[f"step{k}_iterations"] = t, X, its
    return out


def run_cholespy(cases):
    from cholespy import CholeskySolverD, MatrixType

    out = {}
    for k, (A, B, _) in enumerate(cases, 1):
        A = A.tocsr()

        def build(A=A):
            return CholeskySolverD(A.shape[0], A.indptr.astype(np.int32),
                                   A.indices.astype(np.int32), A.data, MatrixType.CSR)

        t, s = timed(build)
        X = np.zeros_like(B)
        ts, _ = timed(lambda s=s, B=B, X=X: s.solve(np.ascontiguousarray(B), X))
        out[f"step{k}_s"], out[f"step{k}_factor_s"], out[f"X{k}"] = t + ts, t, X
    return out


def run_pardiso(cases):
    from pypardiso import PyPardisoSolver

    out = {}
    ps = PyPardisoSolver(mtype=2)  # real SPD: the upper triangle, CSR
    for k, (A, B, _) in enumerate(cases, 1):
        U = sp.triu(A, format="csr")
        ps._check_A(U)  # sorted indices, no empty row; sets the CSR (not transposed) flag
        B2, none = np.asfortranarray(B), np.zeros((A.shape[0], 1))
        if k == 1:
            ps.set_phase(11)
            ta, _ = timed(lambda U=U, none=none: ps._call_pardiso(U, none))
            out["analysis_s"] = ta
        else:
            ta = 0.0
        ps.set_phase(22)
        tf, _ = timed(lambda U=U, none=none: ps._call_pardiso(U, none))
        ps.set_phase(33)
        ts, X = timed(lambda U=U, B2=B2: ps._call_pardiso(U, B2))
        out[f"step{k}_s"], out[f"step{k}_factor_s"], out[f"X{k}"] = ta + tf + ts, tf, X
    ps.free_memory(everything=True)
    return out


RUNNERS = {"splu": run_splu, "pardiso": run_pardiso, "cg": run_cg, "cholespy": run_cholespy}


def bench(name, V, F, ratio, rows):
    h2 = float(geometry.vertex_mean_squared_edge_length(V, F).mean())
    lam = ratio * h2
    cases = systems(V, F, lam)
    kappa = smoothing.implicit_solver(V, F, lam)["kappa"]
    results = {}
    for solver, run in RUNNERS.items():
        if solver == "cg" and kappa > smoothing.CG_KAPPA_MAX:
            continue  # hundreds of iterations: the case smoothing.implicit gives to a factor
        try:
            results[solver] = run(cases)
        except ImportError as exc:
            print(f"  {solver}: missing ({exc})")
    ref = results["splu"]
    for solver, r in results.items():
        row = {"mesh": name, "vertices": len(V), "lam_over_h2": ratio, "kappa": kappa,
               "solver": solver}
        row.update({k: v for k, v in r.items() if not k.startswith("X")})
        row["rel_err"] = max(float(np.abs(r[f"X{k}"] - ref[f"X{k}"]).max()
                                   / np.abs(ref[f"X{k}"]).max()) for k in (1, 2))
        rows.append(row)
        print(f"{name:>9s} {ratio:>7g} {kappa:>9.3g} {solver:>9s} {row['step1_s']:>8.3f} "
              f"{row['step2_s']:>8.3f} {row['rel_err']:>9.1e}", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nu", type=int, default=1000)
    ap.add_argument("--nv", type=int, default=500)
    ap.add_argument("--ratios", default="2.5,1e4")
    ap.add_argument("--no-fandisk", action="store_true")
    ap.add_argument("--out", default=str(HERE / "results" / "implicit_solvers.json"))
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore", operators.DegenerateFaceWarning)
    ratios = [float(r) for r in args.ratios.split(",")]
    meshes = [("torus", *shapes.torus(R=1.0, r=0.3, nu=args.nu, nv=args.nv))]
    mesh_dir = os.environ.get("MESHLAP_MESH_DIR")
    fandisk = Path(mesh_dir or ".") / "smoothing" / "fandisk_ns.obj"
    if not args.no_fandisk and fandisk.is_file():
        from meshlap import mesh

        meshes.insert(0, ("fandisk", *mesh.load_mesh(str(fandisk))))
    load = [round(x, 2) for x in os.getloadavg()]
    print(f"load {load}; MKL threads {os.environ.get('MKL_NUM_THREADS', 'default')}\n"
          f"{'mesh':>9s} {'λ/h̄²':>7s} {'κ':>9s} {'solver':>9s} {'step1 s':>8s} {'step2 s':>8s} "
          f"{'rel err':>9s}")
    rows = []
    for name, V, F in meshes:
        for ratio in ratios:
            bench(name, np.ascontiguousarray(V, float), np.ascontiguousarray(F, np.int64),
                  ratio, rows)
    out = {"load_start": load, "load_end": [round(x, 2) for x in os.getloadavg()], "rows": rows}
    write_text(args.out, json.dumps(out, indent=2) + "\n")
    print(f"wrote {args.out}; load at the end {out['load_end']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
