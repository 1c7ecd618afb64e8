"""Where notebook 07's sweep spends its CPU: per stage (search on seed 0, held-out seeds, blind
rule, the bunny's part) and per method, in this one process, optionally under cProfile.

The design (meshes, levels, directions, seeds, methods) is read from the notebook's parameters
cell, so the bench measures what the report runs; the cells call what the notebook's call
(``tuning.tune``, ``tuning.evaluate``, ``GroundTruth.errors``), with BLAS on one thread as in the
sweep's workers. ``--stride k`` runs every k-th (mesh, direction, level, method) cell of each
stage (k coprime with the eight methods keeps them all) and, for k > 1, two of the bunny's five
α; multiply by k for an estimate of the whole.

    MESHLAP_MESH_DIR=../shared/meshes .venv/bin/python bench/denoise_sweep.py [--quick]
        [--stride 5] [--profile out.prof] [--json out.json]

Prints CPU seconds per stage and method, and the total. Run it on a quiet machine: other jobs
on the 2 cores raise CPU times too (cache and memory contention), by 10-30 % at load 10.
"""

from __future__ import annotations

import argparse
import ast
import cProfile
import json
import pstats
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def notebook_parameters(path=ROOT / "notebooks" / "07_denoising.py"):
    """The notebook's parameters cell (the ``# %% tags=["parameters"]`` cell), evaluated."""
    text = path.read_text(encoding="utf-8")
    start = text.index('# %% tags=["parameters"]')
    end = text.index("\n# %%", start + 1)
    out = {}
    for node in ast.parse(text[start:end]).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            out[node.targets[0].id] = ast.literal_eval(node.value)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the quick build's meshes, levels, seeds")
    ap.add_argument("--stride", type=int, default=1, help="every k-th cell of each stage")
    ap.add_argument("--stages", default="tune,held,blind,bunny")
    ap.add_argument("--profile", help="write cProfile stats here and print the top functions")
    ap.add_argument("--json", help="write the CPU seconds here")
    args = ap.parse_args(argv)

    from meshlap import datasets, groundtruth, metrics, noise, smoothing, tuning
    from meshlap.report import experiments
    from threadpoolctl import threadpool_limits

    p = notebook_parameters()
    if args.quick:
        meshes, levels, seeds = p["quick_meshes"], p["quick_levels"], p["quick_seeds"]
        bunny = p["quick_original_mesh"]
    else:
        meshes, levels, seeds, bunny = p["report_meshes"], p["levels"], p["seeds"], \
            p["original_mesh"]
    methods, directions, held_out = p["methods"], p["directions"], seeds[1:]
    data = {n: datasets.load(n, **p["shape_params"][n]) for n in meshes}
    truth = {n: groundtruth.GroundTruth(V, F, sharp=metrics.sharp_faces(V, F, p["sharp_angle"]))
             for n, (V, F) in data.items()}
    stages = args.stages.split(",")
    settings = [{"mesh": n, "level": s, "direction": d, "method": k}
                for n in data for d in directions for s in levels for k in methods][::args.stride]
    cpu = {}
    prof = cProfile.Profile(time.process_time) if args.profile else None

    def timed(stage, key, fn):
        t = time.process_time()
        if prof:
            prof.enable()
        r = fn()
        if prof:
            prof.disable()
        cpu.setdefault(stage, {}).setdefault(key, 0.0)
        cpu[stage][key] += time.process_time() - t
        return r

    def copy(c, seed):
        return tuning.noisy_copy(*data[c["mesh"]], c["level"], seed, c["direction"],
                                 lbar=truth[c["mesh"]].lbar)

    with threadpool_limits(limits=1):
        oracle = {}
        for c in settings if {"tune", "held"} & set(stages) else []:
            F, t = data[c["mesh"]][1], truth[c["mesh"]]
            oracle[tuple(c.values())] = timed("tune", c["method"], lambda c=c, F=F, t=t: (
                tuning.tune(c["method"], copy(c, seeds[0]), F, t)))
        for stage, points in (("held", None), ("blind", {"blind": "blind"})):
            if stage not in stages:
                continue
            for c in settings:
                F, t = data[c["mesh"]][1], truth[c["mesh"]]
                for s in held_out:
                    def cell(c=c, s=s, F=F, t=t, points=points):
                        Vn = copy(c, s)
                        pts = points or oracle[tuple(c.values())]["best"]
                        out = tuning.evaluate(c["method"], Vn, F, t, pts)
                        if points is None and c["method"] == methods[0]:
                            out["noisy"] = t.errors(Vn)
                        return out
                    timed(stage, c["method"], cell)
        if "bunny" in stages and bunny is not None:
            om = experiments.load_meshes([bunny])[0]
            ot = groundtruth.GroundTruth(om.V, om.F)
            alphas = p["original_alphas"] if args.stride == 1 else p["original_alphas"][1::3]
            for a in alphas:
                def tune(a=a):
                    Vn = noise.add_gaussian_noise(om.V, om.F, a, seed=seeds[0])
                    return {k: tuning.tune(k, Vn, om.F, ot)["best"] for k in ("implicit", "heat")}
                best = timed("bunny, seed 0", str(a), tune)
                for s in held_out:
                    def held(a=a, s=s, best=best):
                        Vn = noise.add_gaussian_noise(om.V, om.F, a, seed=s)
                        steps = {}
                        smoothing.implicit(Vn, om.F, p["original_lam"],
                                           max(p["original_iterations"]), preserve_volume=False,
                                           mass="barycentric",
                                           callback=lambda i, P: steps.update({i: P.copy()}))
                        out = [ot.errors(Vn)] + [ot.errors(steps[i])
                                                 for i in p["original_iterations"]]
                        for k in ("implicit", "heat"):
                            out.append(tuning.evaluate(k, Vn, om.F, ot, best[k]))
                        if a == p["original_alpha"]:
                            ks = p["original_ks"]
                            basis = tuning.spectral_basis(Vn, om.F, max(ks))
                            out += [ot.errors(tuning.run("spectral", Vn, om.F, {"k": k},
                                                         context={"basis": basis})) for k in ks]
                        return out
                    timed("bunny, held-out", str(a), held)

    width = max(len(k) for k in methods)
    for stage, per in cpu.items():
        print(f"{stage:18s} {sum(per.values()):8.1f} s   " + "  ".join(
            f"{k[:width]} {v:.1f}" for k, v in sorted(per.items(), key=lambda kv: -kv[1])))
    total = sum(sum(per.values()) for per in cpu.values())
    print(f"{'total':18s} {total:8.1f} s CPU" + (f" (every {args.stride}th cell)"
                                                 if args.stride > 1 else ""))
    if args.json:
        Path(args.json).write_text(json.dumps({"stride": args.stride, "quick": args.quick,
                                               "cpu": cpu, "total": total}, indent=1))
    if prof:
        prof.dump_stats(args.profile)
        pstats.Stats(prof, stream=sys.stdout).sort_stats("tottime").print_stats(25)
    return 0


if __name__ == "__main__":
    sys.exit(main())
