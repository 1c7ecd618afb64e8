"""Benchmark: the blind defaults of ``meshlap denoise`` against each method's oracle, on meshes
the rule was never fitted on (a script, not a test).

    .venv/bin/python bench/blind_defaults.py [--meshes NAME ...] [--levels 0.3 0.5 0.7]
                                             [--methods M ...] [--workers 2]
                                             [--out bench/results/blind.json]
    .venv/bin/python bench/blind_defaults.py --report bench/results/blind.json
    .venv/bin/python bench/blind_defaults.py --reuse bench/results/blind_old.json ...
    .venv/bin/python bench/blind_defaults.py --combine A.json B.json --out blind.json

For every mesh, noise level ``σ = s·l̄`` (``l̄`` the clean mesh's mean edge length) along the
normals and isotropic (seed 0), and every method the command line offers
(``meshlap.cli.process.DENOISE_METHODS``): the blind result (``denoise.denoise(V, F, method)``
with no parameters, which is what ``meshlap denoise`` runs) against the oracle of that method on
the same noisy copy (``meshlap.tuning.tune``: the joint search of its parameters against the
truth, one oracle for the surface RMS and one for the mean normal error). Two targets:

* within 1.25× of the oracle in the surface RMS (point-to-surface, both ways) and in the mean
  face-normal error at σ = 0.3-0.7 l̄, along the normals and isotropic;
* at σ = 0.5 l̄ isotropic, a mean normal error at least a third lower and a surface RMS at least
  a quarter lower than the noisy mesh's.

The held-out meshes (none of them is a calibration shape of ``bench/calibrate_blind.py``): the
project's procedural CAD-like box and capped cylinder (90° creases), the course meshes bunny,
camel and cow (``../shared/meshes``, used neither for fitting nor by the report's σ study), and
the public test models of the manifest with ``kind = "scan"`` in the download cache: fandisk and
rocker-arm (CAD with creases) and the Stanford bunny and Nefertiti scans. A mesh that cannot be
had (no course meshes, no cache) is skipped with one line. Prints a table and the worst ratios,
writes the JSON file (atomically; it grows as the copies finish).

``--reuse FILE.json`` takes each copy's oracle search (its ``ORACLE_KEYS``) from an earlier run
that has it — the same mesh, level, direction and method, the noise being seeded — and reruns
only the blind rule there (every row says ``reused_oracle``): to finish an interrupted run, or
to measure a changed blind rule without searching again. The oracle does not depend on the
blind rule's picks, but it does on the methods' code (``denoise``, ``tuning``, and of
``blind`` the filters' fixed vertex update and ``implicit_step``): reuse only a run of the
same code there. ``--combine`` writes one file from the rows of several runs of one blind
rule (a later file's copy replacing an earlier one's, their blind results checked equal).
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "lib"))

from meshlap import datasets, groundtruth, tuning  # noqa: E402
from meshlap._files import write_text  # noqa: E402
from meshlap.cli.process import DENOISE_METHODS  # noqa: E402

# the cheapest first (the file grows as copies finish); the spectral oracle's eigensolves make
# the meshes past 2000 vertices the dear ones
MESHES = ["procedural:capped-cylinder", "camel", "procedural:box", "cow_manifold2", "spot",
          "bunny", "fandisk", "rocker-arm", "stanford-bunny", "nefertiti"]
LEVELS = [0.3, 0.5, 0.7]
DIRECTIONS = ["normal", "isotropic"]
RATIO = 1.25


def floor(result):
    """The smallest larger ratio ``max(surface / its oracle, normal / its oracle)`` of any one
    point of the oracle's search grid: how close a single setting (blind or not) can come to
    both oracles at once on that copy. A blind ratio above 1.25 where this is too is a miss no
    rule of that method's parameters can fix."""
    s0 = min(p["surface_rms"] for p in result["grid"])
    n0 = min(p["normal"] for p in result["grid"])
    return min(max(p["surface_rms"] / s0, p["normal"] / n0) for p in result["grid"])


#: What a row keeps of an earlier run's oracle search under ``--reuse`` (the rest is redone).
ORACLE_KEYS = ("oracle", "status", "best", "floor", "search_seconds")


def _one(args):
    name, level, direction, methods, earlier = args
    V, F = datasets.load(name, download=False)
    truth = groundtruth.GroundTruth(V, F)
    Vn = tuning.noisy_copy(V, F, level, 0, direction, lbar=truth.lbar)
    out = {"mesh": name, "vertices": len(V), "level": level, "direction": direction,
           "noisy": truth.errors(Vn), "methods": {}}
    for method in methods:
        old = (earlier or {}).get(method)
        if old is not None:  # the oracle of an earlier run on the same copy (--reuse)
            searched = {k: old[k] for k in ORACLE_KEYS}
        else:
            start = time.process_time()
            r = tuning.tune(method, Vn, F, truth)
            searched = {"oracle": {t: r["errors"][t][t] for t in ("surface_rms", "normal")},
                        "status": r["status"], "best": r["best"], "floor": floor(r),
                        "search_seconds": time.process_time() - start}
        start = time.process_time()
        blind = tuning.evaluate(method, Vn, F, truth, {"blind": "blind"})["blind"]
        out["methods"][method] = {
            **searched, "blind": blind["errors"], "blind_params": blind["params"],
            "blind_seconds": time.process_time() - start, "reused_oracle": old is not None}
    print(f"{name} σ = {level} l̄ {direction}: " + ", ".join(
        f"{m} {v['blind']['surface_rms'] / v['oracle']['surface_rms']:.2f}/"
        f"{v['blind']['normal'] / v['oracle']['normal']:.2f}" for m, v in out["methods"].items()),
        flush=True)
    return out


def _available(names):
    out = []
    for name in names:
        try:
            datasets.load(name, download=False)
        except Exception as exc:  # noqa: BLE001 (one line, whatever kept the mesh away)
            print(f"skip {name}: {str(exc).splitlines()[0]}")
            continue
        out.append(name)
    return out


def summary(rows, methods=DENOISE_METHODS):
    """The targets, method by method: the worst blind/oracle ratios at σ 0.3-0.7 and the σ = 0.5
    isotropic gains over the noisy mesh; ``floor_max``: the largest :func:`floor` (the best one
    setting's larger ratio) over the copies, ``feasible``: the copies where it is ≤ 1.25."""
    out = {}
    for m in methods:
        r = [(row, row["methods"][m]) for row in rows if m in row["methods"]]
        if not r:
            continue
        surf = [v["blind"]["surface_rms"] / v["oracle"]["surface_rms"] for _, v in r]
        norm = [v["blind"]["normal"] / v["oracle"]["normal"] for _, v in r]
        iso = [(v["blind"]["normal"] / row["noisy"]["normal"],
                v["blind"]["surface_rms"] / row["noisy"]["surface_rms"])
               for row, v in r if row["level"] == 0.5 and row["direction"] == "isotropic"]
        out[m] = {"surface_max": max(surf), "normal_max": max(norm),
                  "surface_median": sorted(surf)[len(surf) // 2],
                  "normal_median": sorted(norm)[len(norm) // 2],
                  "within": sum(s <= RATIO and n <= RATIO for s, n in zip(surf, norm,
                                                                          strict=True)),
                  "cases": len(r),
                  "floor_max": max(v["floor"] for _, v in r),
                  "feasible": sum(v["floor"] <= RATIO for _, v in r),
                  "within_feasible": sum(s <= RATIO and n <= RATIO and v["floor"] <= RATIO
                                         for s, n, (_, v) in zip(surf, norm, r, strict=True)),
                  "iso_normal_max": max((a for a, _ in iso), default=None),
                  "iso_surface_max": max((b for _, b in iso), default=None),
                  "blind_seconds": sum(v.get("blind_seconds", 0.0) for _, v in r)}
    return out


def print_summary(table):
    """The summary as a table: worst and median ratios, copies within 1.25×, the floor."""
    print(f"\n{'method':10s} {'surface med/max':>16s} {'normal med/max':>15s}  within  "
          f"{'floor max':>9s} feasible w/feas  {'σ=0.5 iso normal':>16s} {'surface':>8s} "
          f"{'blind CPU s':>11s}")
    nan = float("nan")
    for m, t in table.items():
        print(f"{m:10s} {t['surface_median']:7.3f}/{t['surface_max']:<8.3f} "
              f"{t['normal_median']:7.3f}/{t['normal_max']:<7.3f} {t['within']:3d}/{t['cases']:<3d}"
              f" {t['floor_max']:9.3f} {t['feasible']:4d}   {t['within_feasible']:4d}   "
              f"{t['iso_normal_max'] or nan:16.3f} {t['iso_surface_max'] or nan:8.3f} "
              f"{t.get('blind_seconds', nan):11.1f}")


def combine(files, out):
    """Write ``out`` from the rows of earlier runs' files (a later file's copy — same mesh,
    level and direction — replacing an earlier one's; where both have a method's blind result
    it must be the same, else it is a run of another blind rule: refused) and print its
    table."""
    rows, sources = {}, []
    for f in files:
        saved = json.loads(Path(f).read_text())
        for row in saved["rows"]:
            key = (row["mesh"], row["level"], row["direction"])
            for m, v in row["methods"].items():
                old = rows.get(key, {"methods": {}})["methods"].get(m)
                if old is not None and (old["blind_params"], old["blind"]) != (
                        v["blind_params"], v["blind"]):
                    raise SystemExit(f"{f}: {key} {m}: another blind result than an earlier "
                                     "file's; not one blind rule")
                if "search_seconds" not in v:  # a run before search and blind were apart
                    v["search_seconds"] = v.pop("seconds") - v["blind_seconds"]
                    v.setdefault("reused_oracle", False)
            rows[key] = row
        sources.append({"file": str(f), "copies": len(saved["rows"])})
    meshes = list(dict.fromkeys(r["mesh"] for r in rows.values()))
    order = {m: i for i, m in enumerate(MESHES)}
    table = sorted(rows.values(), key=lambda r: (order.get(r["mesh"], len(order)), r["mesh"],
                                                 r["level"], DIRECTIONS.index(r["direction"])))
    methods = [m for m in DENOISE_METHODS if any(m in r["methods"] for r in table)]
    write_text(Path(out), json.dumps({
        "meshes": sorted(meshes, key=lambda m: order.get(m, len(order))),
        "levels": sorted({r["level"] for r in table}), "directions": DIRECTIONS,
        "ratio": RATIO, "combined_from": sources, "summary": summary(table, methods),
        "rows": table}, indent=1))
    print_summary(summary(table, methods))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--meshes", nargs="+", default=MESHES)
    ap.add_argument("--levels", nargs="+", type=float, default=LEVELS)
    ap.add_argument("--methods", nargs="+", default=list(DENOISE_METHODS),
                    choices=DENOISE_METHODS)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "blind.json"))
    ap.add_argument("--report", metavar="FILE.json", help="print the table of an earlier run")
    ap.add_argument("--combine", nargs="+", metavar="FILE.json",
                    help="write --out from earlier runs' rows (a later file's copy replaces an "
                         "earlier one's) and print its table")
    ap.add_argument("--reuse", metavar="FILE.json",
                    help="take each copy's oracle search from an earlier run where it has one "
                         "(same mesh, level, direction, method; the blind rule is always rerun)")
    args = ap.parse_args(argv)
    if args.report:
        saved = json.loads(Path(args.report).read_text())
        print_summary(summary(saved["rows"], [m for m in DENOISE_METHODS
                                              if m in saved["summary"]]))
        return
    if args.combine:
        combine(args.combine, args.out)
        return
    names = _available(args.meshes)
    earlier = {}
    if args.reuse:
        for row in json.loads(Path(args.reuse).read_text())["rows"]:
            earlier[(row["mesh"], row["level"], row["direction"])] = {
                m: {**v, "search_seconds": v.get(
                    "search_seconds", v.get("seconds", 0.0) - v.get("blind_seconds", 0.0))}
                for m, v in row["methods"].items()}
    work = [(n, s, d, args.methods, earlier.get((n, s, d))) for n in names for s in args.levels
            for d in DIRECTIONS]
    rows = []

    def save():
        write_text(Path(args.out), json.dumps({"meshes": names, "levels": args.levels,
                                               "directions": DIRECTIONS, "ratio": RATIO,
                                               "reused_oracles_from": args.reuse,
                                               "summary": summary(rows, args.methods),
                                               "rows": rows},
                                              indent=1))

    with concurrent.futures.ProcessPoolExecutor(args.workers) as pool:
        for row in pool.map(_one, work):  # in order: the file grows as the copies finish
            rows.append(row)
            save()
    print_summary(summary(rows, args.methods))
    save()


if __name__ == "__main__":
    main()
