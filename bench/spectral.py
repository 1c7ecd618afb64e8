"""Benchmark: meshlap.spectral.eigenbasis against libigl and SciPy (a script, not a test).

    python bench/spectral.py [--cases torus50k:100,dragon_substitute:100,armadillo:300,...]
                             [--cap 900] [--workers 2] [--only meshlap,eigsh,igl]

For each case (mesh:k) it computes the k smallest pairs of S φ = λ M φ (S = −C, Voronoi M) with
* meshlap: ``spectral.eigenbasis`` (spectrum slicing, inertia-counted bands, ``--workers``);
* eigsh: SciPy ``eigsh`` shift-invert at σ = −10⁻³·4π/area with one SuperLU factor
  (``MMD_AT_PLUS_A``, symmetric mode), all k at once (``eigenbasis(method="arpack")``);
* igl: ``igl.spectra.eigs(S, M, k, EIGS_TYPE_SM)`` (Spectra, shift-invert; its eigenvalues come
  back offset by 2σ, so λ is recomputed here as the Rayleigh quotient of its eigenvectors). It
  stops at a residual near 1e-5, so meshlap is also run asked for that residual
  (``tol=`` libigl's), which is the like-for-like ratio.
Each run happens in a forked child process, one after the other, with a time cap; the child
reports its wall time, its peak resident memory (``ru_maxrss`` of itself and its own workers),
and the answer's quality, measured the same way for all: the largest relative residual
‖Sφ − λMφ‖ / (‖Mφ‖ max(λ, 4π/area)) and ‖ΦᵀMΦ − I‖_max (``spectral.eigen_errors``). The table
gives times and the ratios eigsh/meshlap and igl/meshlap from the same run. The machine is shared:
compare ratios, not absolute seconds. JSON goes to bench/results/spectral.json (atomically).
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import resource
import sys
import time
from pathlib import Path

import numpy as np
import scipy
from meshlap import datasets, operators, shapes, spectral
from meshlap._files import write_text
from meshlap.errors import MeshError

try:
    import igl
    import igl.spectra
except ImportError:
    igl = None

HERE = Path(__file__).resolve().parent


def load_case(name):
    if name.startswith("torus"):
        target = int(float(name.removeprefix("torus").rstrip("k")) * 1000)
        nv = int(round(np.sqrt(target / 2)))
        return shapes.torus(R=1.0, r=0.4, nu=2 * nv, nv=nv)
    return datasets.load(name)


def _rss_mb():
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    kids = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, kids) / 1024.0  # Linux: kB


def _rayleigh(V, F, Phi):
    C, M = operators.laplace_beltrami(V, F)
    return np.einsum("ij,ij->j", Phi, -(C @ Phi)) / np.einsum("ij,ij->j", Phi, M @ Phi)


def solve(method, V, F, k, workers, tol=1e-10):
    if method == "meshlap":
        return spectral.eigenbasis(V, F, k, method="slicing", workers=workers, progress=False,
                                   tol=tol)
    if method == "eigsh":
        return spectral.eigenbasis(V, F, k, method="arpack", tol=1.0)  # checked below instead
    if method == "igl":
        C, M = operators.laplace_beltrami(V, F)
        U, _ = igl.spectra.eigs((-C).tocsc(), M.tocsc(), k, igl.spectra.EIGS_TYPE_SM)
        Phi = np.asarray(U)
        # M-normalise (Spectra's are B-normalised up to round-off) and sort by the Rayleigh quotient
        Phi = Phi / np.sqrt(np.einsum("ij,ij->j", Phi, M @ Phi))
        lam = _rayleigh(V, F, Phi)
        order = np.argsort(lam)
        return lam[order], Phi[:, order]
    raise ValueError(method)


def _child(method, V, F, k, workers, tol, conn):
    try:
        base = _rss_mb()
        t0 = time.perf_counter()
        lam, Phi = solve(method, V, F, k, workers, tol)
        wall = time.perf_counter() - t0
        res, orth = spectral.eigen_errors(V, F, lam, Phi)
        conn.send({"seconds": wall, "residual": res, "orthogonality": orth,
                   "peak_mb": _rss_mb(), "base_mb": base, "lam": lam.tolist()})
    except Exception as exc:  # reported in the table, not a traceback
        conn.send({"error": f"{type(exc).__name__}: {exc}"})


def run(method, V, F, k, workers, cap, tol=1e-10):
    ctx = mp.get_context("fork")
    a, b = ctx.Pipe(duplex=False)
    p = ctx.Process(target=_child, args=(method, V, F, k, workers, tol, b))
    t0 = time.perf_counter()
    p.start()
    out = a.recv() if a.poll(cap) else None
    if out is None:
        p.terminate()
        p.join()
        return {"seconds": None, "capped_at": cap}
    p.join()
    out["elapsed"] = time.perf_counter() - t0
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases",
                    default="torus50k:100,dragon_substitute:100,armadillo:300,armadillo:1000")
    ap.add_argument("--cap", type=float, default=900.0, help="seconds per run")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", default="meshlap,eigsh,igl")
    args = ap.parse_args(argv)
    methods = [m for m in args.only.split(",") if m != "igl" or igl is not None]
    meta = {"cpu": platform.processor() or platform.machine(), "nproc": os.cpu_count(),
            "loadavg_start": [round(x, 2) for x in os.getloadavg()],
            "python": platform.python_version(), "numpy": np.__version__,
            "scipy": scipy.__version__, "libigl": getattr(igl, "__version__", None),
            "workers": args.workers, "cap_s": args.cap}
    print(f"machine: nproc {meta['nproc']}, load {meta['loadavg_start']}, python "
          f"{meta['python']}, numpy {meta['numpy']}, scipy {meta['scipy']}, libigl "
          f"{meta['libigl']}; meshlap workers {args.workers}, cap {args.cap:g} s")
    rows = []
    for case in args.cases.split(","):
        name, k = case.split(":")
        try:
            V, F = load_case(name)
        except MeshError as exc:  # e.g. a course mesh offline without MESHLAP_MESH_DIR
            print(f"bench/spectral.py: {exc}", file=sys.stderr)
            return 2
        k = int(k)
        row = {"mesh": name, "vertices": len(V), "k": k}
        for m in methods:
            row[m] = run(m, V, F, k, args.workers, args.cap)
            print(f"  {name} k={k} {m}: {fmt_run(row[m])}", flush=True)
        # libigl stops at a far larger residual than 1e-10: meshlap again, asked for libigl's.
        igl_res = row.get("igl", {}).get("residual")
        if "meshlap" in methods and igl_res and igl_res > 1e-10:
            row["meshlap@igl"] = run("meshlap", V, F, k, args.workers, args.cap, tol=igl_res)
            row["meshlap@igl"]["tol"] = igl_res
            print(f"  {name} k={k} meshlap at tol {igl_res:.1e}: {fmt_run(row['meshlap@igl'])}",
                  flush=True)
        ref = row.get("meshlap", {})
        for m in methods:
            if m != "meshlap" and ref.get("seconds") and row[m].get("lam") and ref.get("lam"):
                row[m]["max_eigenvalue_diff_rel"] = float(np.max(
                    np.abs(np.subtract(row[m]["lam"], ref["lam"]))
                    / np.maximum(np.abs(ref["lam"]), 4 * np.pi / 1e9)))
        rows.append(row)
    meta["loadavg_end"] = [round(x, 2) for x in os.getloadavg()]
    print()
    print(table(rows, methods))
    at = [r for r in rows if r.get("meshlap@igl", {}).get("seconds") and r["igl"].get("seconds")]
    for r in at:
        print(f"  {r['mesh']} k={r['k']}: at libigl's residual ({r['meshlap@igl']['tol']:.1e}) "
              f"meshlap {r['meshlap@igl']['seconds']:.1f} s, igl/meshlap "
              f"{r['igl']['seconds'] / r['meshlap@igl']['seconds']:.1f}")
    print(f"load average at the end: {meta['loadavg_end']}")
    for r in rows:
        for m in [*methods, "meshlap@igl"]:
            r.get(m, {}).pop("lam", None)
    write_text(HERE / "results" / "spectral.json",
               json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")


def fmt_run(r):
    if r.get("error"):
        return r["error"]
    if r.get("seconds") is None:
        return f"> {r['capped_at']:g} s (stopped)"
    return (f"{r['seconds']:.1f} s, residual {r['residual']:.1e}, orth {r['orthogonality']:.1e}, "
            f"peak {r['peak_mb']:.0f} MB")


def _secs(r):
    if r.get("seconds"):
        return f"{r['seconds']:.1f}"
    return f">{r['capped_at']:g}" if r.get("capped_at") else "—"


def _ratio(r, ml):
    if not ml:
        return "—"
    if r.get("seconds"):
        return f"{r['seconds'] / ml:.1f}"
    return f">{r['capped_at'] / ml:.1f}" if r.get("capped_at") else "—"


def table(rows, methods):
    others = [m for m in methods if m != "meshlap"]
    cols = ([f"{m} s" for m in methods] + [f"{m}/ml" for m in others]
            + [f"{m} res" for m in methods] + [f"{m} MB" for m in methods])
    lines = [f"{'mesh':>10} {'n':>6} {'k':>5} " + " ".join(f"{c:>11}" for c in cols)]
    for r in rows:
        ml = r.get("meshlap", {}).get("seconds")
        cells = [_secs(r[m]) for m in methods] + [_ratio(r[m], ml) for m in others]
        cells += [f"{r[m]['residual']:.1e}" if "residual" in r[m] else "—" for m in methods]
        cells += [f"{r[m]['peak_mb']:.0f}" if "peak_mb" in r[m] else "—" for m in methods]
        lines.append(f"{r['mesh']:>10} {r['vertices']:>6} {r['k']:>5} "
                     + " ".join(f"{c:>11}" for c in cells))
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
