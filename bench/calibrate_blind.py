"""Fit the blind rule of ``meshlap.blind`` on calibration shapes (a script, not a test).

    .venv/bin/python bench/calibrate_blind.py [--workers 2] [--out FILE.json]

The calibration shapes are never evaluated by the report or by ``bench/denoise.py --blind``: the
procedural ellipsoid (642 vertices) and bumpy cube (2562; both smooth), and a creased shape
made here only, a jittered octahedron at two resolutions (578 and 2306 vertices; creases of
109.5°, corners of four faces; the report's box and capped cylinder have
90° creases, and they and its torus are held out). On each shape, seeded Gaussian noise of ``σ =
s·l̄`` for every ``s`` of ``LEVELS``, along the normals and isotropic (seed 0), and for every
method ``meshlap.tuning.tune`` searches its parameters against the truth. The rule's target on
each copy is the grid point of that search that is closest to *both* oracles at once: the
smallest ``max(surface RMS / its oracle's, normal error / its oracle's)``, since a blind default
is one setting that must do well in both metrics. Each parameter ``p`` of the rule is then the
least-squares fit ``log p = log C + b log x + c z`` over all copies, ``x = σ̂/l̂`` and ``z =
σ̂_t/σ̂`` read off each noisy copy by ``meshlap.blind.features`` (so biases of the noise
estimate are fitted with it). The script prints the fits and their spread (the RMS residual, as
a factor), the blind results against the oracle on the calibration copies themselves, and writes
everything to the JSON file; paste the printed ``BLIND_RULES`` into ``meshlap/blind.py``.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "lib"))

from meshlap import blind, denoise, groundtruth, shapes, tuning  # noqa: E402
from meshlap._files import write_text  # noqa: E402

LEVELS = [0.2, 0.35, 0.5, 0.7]
DIRECTIONS = ["normal", "isotropic"]
METHODS = list(blind.METHODS)
#: The noise-level factors κ tried for the SURE rules (``blind.SURE_KAPPA``).
KAPPAS = tuple(round(0.9 + 0.05 * i, 2) for i in range(15))


def octahedron(*, n=16, jitter=0.3, seed=0):
    """The octahedron |x| + |y| + |z| = 1, each face a triangular grid of ``n`` segments a side
    with its interior vertices jittered in the face's plane (by ``jitter`` × the spacing): eight
    planar faces, 12 creases of dihedral angle 109.5°, 6 corners; closed, χ = 2."""
    rng = np.random.default_rng(seed)
    corners = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1.0]])
    faces = [(a, b, c) for a in (0, 3) for b in (1, 4) for c in (2, 5)]
    ij = [(i, j) for i in range(n + 1) for j in range(n + 1 - i)]
    index = {p: k for k, p in enumerate(ij)}
    tris = []
    for i in range(n):
        for j in range(n - i):
            tris.append((index[(i, j)], index[(i + 1, j)], index[(i, j + 1)]))
            if i + j < n - 1:
                tris.append((index[(i + 1, j)], index[(i + 1, j + 1)], index[(i, j + 1)]))
    tris = np.array(tris)
    Vs, Fs = [], []
    for a, b, c in faces:
        A, B, C = corners[a], corners[b], corners[c]
        uv = np.array(ij, dtype=np.float64)
        inner = (uv[:, 0] > 0) & (uv[:, 1] > 0) & (uv.sum(1) < n)
        uv[inner] += jitter * rng.uniform(-0.5, 0.5, (inner.sum(), 2))
        P = A + np.outer(uv[:, 0] / n, B - A) + np.outer(uv[:, 1] / n, C - A)
        # the border points exactly as every face computes them (so that they merge)
        border = ~inner
        P[border] = np.round(P[border], 12)
        Fs.append(tris + sum(len(v) for v in Vs))
        Vs.append(P)
    V, F = np.concatenate(Vs), np.concatenate(Fs)
    V, F = shapes._merge_coincident(V, F)
    return V, shapes._orient(V, F, V[F].mean(axis=1))


def calibration_shapes():
    return {
        "ellipsoid": shapes.ellipsoid(subdivisions=3),
        "bumpy-cube": shapes.bumpy_cube(subdivisions=4),
        "octahedron": octahedron(n=12),
        "octahedron-fine": octahedron(n=24, seed=1),
    }


def _target(result):
    """The grid point closest to both oracles (the smallest larger ratio) and its ratios."""
    s0 = min(p["surface_rms"] for p in result["grid"])
    n0 = min(p["normal"] for p in result["grid"])
    best = min(result["grid"], key=lambda p: max(p["surface_rms"] / s0, p["normal"] / n0))
    point = {a: best[a] for a in result["axes"]}
    return point, max(best["surface_rms"] / s0, best["normal"] / n0)


def _sure_case(method, Vn, F, truth):
    """The SURE rule on one copy: its curve (``blind.sure_curve``) and, for every κ of
    ``KAPPAS``, the pick and its errors against the truth (each distinct pick run once)."""
    start = time.process_time()
    curve = blind.sure_curve(Vn, F, method)
    runs, out = {}, {}
    for kappa in KAPPAS:
        point = blind.sure_pick(curve, kappa)
        key = tuple(sorted(point.items()))
        if key not in runs:
            params = {**point, **({"iterations": 1} if method == "implicit" else {}),
                      **blind.FIXED.get(method, {})}
            e = truth.errors(denoise.denoise(Vn, F, method, **params))
            runs[key] = {"surface_rms": e["surface_rms"], "normal": e["normal"]}
        out[str(kappa)] = {"point": point, **runs[key]}
    return {"kappa": out, "seconds": time.process_time() - start}


def _case(args):
    """Every method's search on one noisy copy: the rule's features and targets; for the SURE
    methods the rule's results at every κ."""
    name, level, direction, methods = args
    V, F = calibration_shapes()[name]
    truth = groundtruth.GroundTruth(V, F)
    Vn = tuning.noisy_copy(V, F, level, 0, direction, lbar=truth.lbar)
    x, z = blind.features(Vn, F)
    lhat = blind.noise_scale(Vn, F)[1]
    out = {"shape": name, "level": level, "direction": direction, "x": x, "z": z,
           "lhat_over_lbar": lhat / truth.lbar, "n": len(V), "methods": {}}
    for method in methods:
        start = time.process_time()
        r = tuning.tune(method, Vn, F, truth)
        point, ratio = _target(r)
        out["methods"][method] = {
            "target": point, "target_ratio": ratio, "oracle": {t: r["errors"][t][t] for t in
                                                               ("surface_rms", "normal")},
            "status": r["status"], "axes": r["axes"], "grid": r["grid"],
            "seconds": time.process_time() - start}
        if method in blind.SURE_METHODS:
            out["methods"][method]["sure"] = _sure_case(method, Vn, F, truth)
    print(name, level, direction, f"x = {x:.3f}, z = {z:.2f}", flush=True)
    return out


def _loss(ratios):
    """What a rule's fit minimises over the copies: the mean squared logarithm of the larger
    ratio to the two oracles, plus a quarter of the worst one's."""
    r = np.log(np.asarray(ratios, dtype=np.float64))
    return float(np.mean(r**2) + 0.25 * r.max() ** 2)


def _sure_ratio(entry, kappa):
    e, o = entry["sure"]["kappa"][str(kappa)], entry["oracle"]
    return max(e["surface_rms"] / o["surface_rms"], e["normal"] / o["normal"])


def fit_kappa(cases, methods):
    """κ of each SURE method: the one of ``KAPPAS`` of least :func:`_loss` over the copies."""
    out = {}
    for method in methods:
        losses = {k: _loss([_sure_ratio(c["methods"][method], k) for c in cases])
                  for k in KAPPAS}
        out[method] = min(losses, key=losses.get)
        r = [_sure_ratio(c["methods"][method], out[method]) for c in cases]
        print(f"{method:10s} SURE at κ = {out[method]}: larger ratio median {np.median(r):.3f}, "
              f"max {max(r):.3f}, within 1.25× on {sum(x <= 1.25 for x in r)}/{len(r)} "
              f"(κ = 1: {sum(_sure_ratio(c['methods'][method], 1.0) <= 1.25 for c in cases)})")
    return out


def _rule_value(method, name, point, case):
    """The target of parameter ``name`` in the rule's own unit (over l̂², a share of n, ...)."""
    v = point["1-T" if name == "threshold" else name]
    lhat2 = (case["lhat_over_lbar"]) ** 2  # the search's times are over l̄², the rule's over l̂²
    if name in ("lam", "t"):
        return v / lhat2
    if name == "k":
        return v / case["n"]
    return v


def fit(cases, methods):
    rules, report = {}, {}
    for method in methods:
        rules[method], report[method] = {}, {}
        for name in blind.BLIND_RULES[method]:
            ys = np.log([_rule_value(method, name, c["methods"][method]["target"], c)
                         for c in cases])
            X = np.column_stack([np.ones(len(cases)), np.log([c["x"] for c in cases]),
                                 [c["z"] for c in cases]])
            coef, *_ = np.linalg.lstsq(X, ys, rcond=None)
            spread = math.exp(float(np.sqrt(np.mean((ys - X @ coef) ** 2))))
            rules[method][name] = (float(math.exp(coef[0])), float(coef[1]), float(coef[2]))
            report[method][name] = {"C": rules[method][name][0], "b": rules[method][name][1],
                                    "c": rules[method][name][2], "spread": spread}
    return rules, report


def _axis_name(name):
    return "1-T" if name == "threshold" else name


def _to_search(name, value, case):
    """A rule's value (in its own unit) as the search's axis value of that case."""
    if name in ("lam", "t"):
        return value * case["lhat_over_lbar"] ** 2
    if name == "k":
        return value * case["n"]
    return value


def _interpolate(entry, point, metric):
    """The metric at ``point`` (axis -> value) from the case's grid: linear in the logarithm of
    every axis between grid values, clamped to the grid at its ends."""
    axes = entry["axes"]
    values = [sorted({g[a] for g in entry["grid"]}) for a in axes]
    table = {tuple(g[a] for a in axes): g[metric] for g in entry["grid"]}
    corners = []
    for a, vs in zip(axes, values, strict=True):
        x = min(max(point[a], vs[0]), vs[-1])
        j = int(np.searchsorted(vs, x, side="right")) - 1
        j = min(max(j, 0), len(vs) - 2) if len(vs) > 1 else 0
        if len(vs) == 1:
            corners.append([(vs[0], 1.0)])
            continue
        lo, hi = vs[j], vs[j + 1]
        w = (math.log(x) - math.log(lo)) / (math.log(hi) - math.log(lo))
        corners.append([(lo, 1.0 - w), (hi, w)])
    total = 0.0
    for combo in np.ndindex(*[len(c) for c in corners]):
        key = tuple(corners[i][k][0] for i, k in enumerate(combo))
        weight = math.prod(corners[i][k][1] for i, k in enumerate(combo))
        if weight:
            total += weight * math.log(table[key])
    return math.exp(total)


def _ratio(method, coef, case):
    """max(surface / oracle, normal / oracle) of the rule ``coef`` on one case (from its grid)."""
    entry = case["methods"][method]
    point = {}
    for i, name in enumerate(blind.BLIND_RULES[method]):
        c, b, w = coef[3 * i: 3 * i + 3]
        v = math.exp(c) * case["x"] ** b * math.exp(w * case["z"])
        lo, hi = blind.LIMITS[name]
        v = min(max(1.0 - v, lo), hi) if name == "threshold" else min(max(v, lo), hi)
        point[_axis_name(name)] = _to_search(name, 1.0 - v if name == "threshold" else v, case)
    s0 = min(g["surface_rms"] for g in entry["grid"])
    n0 = min(g["normal"] for g in entry["grid"])
    return max(_interpolate(entry, point, "surface_rms") / s0,
               _interpolate(entry, point, "normal") / n0)


def fit_ratios(cases, rules, methods):
    """Refine each method's rule by minimising, over the calibration copies, the mean squared
    logarithm of its larger ratio to the two oracles (read off each copy's search grid), from
    the least-squares fit ``rules``: what a blind default is for, rather than closeness in
    parameter space."""
    from scipy.optimize import minimize

    out = {}
    for method in methods:
        names = list(blind.BLIND_RULES[method])
        start = np.concatenate([[math.log(rules[method][n][0]), rules[method][n][1],
                                 rules[method][n][2]] for n in names])

        def loss(coef, method=method):
            return _loss([_ratio(method, coef, c) for c in cases])

        best = minimize(loss, start, method="Nelder-Mead",
                        options={"maxiter": 3000, "xatol": 1e-3, "fatol": 1e-6})
        coef = best.x
        out[method] = {n: (float(math.exp(coef[3 * i])), float(coef[3 * i + 1]),
                           float(coef[3 * i + 2])) for i, n in enumerate(names)}
        r = [_ratio(method, coef, c) for c in cases]
        print(f"{method:10s} grid-read ratio: median {np.median(r):.3f}, max {max(r):.3f} "
              f"(least squares: max {max(_ratio(method, start, c) for c in cases):.3f})")
    return out


def check(cases, rules, kappas, methods):
    """The fitted rules' results against the oracle on the calibration copies themselves (the
    SURE rules' read off each copy's runs at the fitted κ)."""
    old = {k: dict(v) for k, v in blind.BLIND_RULES.items()}
    blind.BLIND_RULES.update(rules)
    try:
        shapes_ = calibration_shapes()
        rows = []
        for c in cases:
            V, F = shapes_[c["shape"]]
            truth = groundtruth.GroundTruth(V, F)
            Vn = tuning.noisy_copy(V, F, c["level"], 0, c["direction"], lbar=truth.lbar)
            for method in methods:
                o = c["methods"][method]["oracle"]
                if method in kappas:
                    e = c["methods"][method]["sure"]["kappa"][str(kappas[method])]
                else:
                    e = tuning.evaluate(method, Vn, F, truth,
                                        {"blind": "blind"})["blind"]["errors"]
                rows.append({"shape": c["shape"], "level": c["level"], "direction": c["direction"],
                             "method": method, "surface": e["surface_rms"] / o["surface_rms"],
                             "normal": e["normal"] / o["normal"]})
        return rows
    finally:
        blind.BLIND_RULES.clear()
        blind.BLIND_RULES.update(old)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--methods", nargs="+", default=METHODS, choices=METHODS,
                    help="fit these methods only (default all)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "blind_calibration.json"))
    ap.add_argument("--refit", metavar="FILE.json", help="fit again the cases of an earlier run")
    args = ap.parse_args(argv)
    if args.refit:
        cases = json.loads(Path(args.refit).read_text())["cases"]
        methods = [m for m in args.methods if m in cases[0]["methods"]]
    else:
        methods = list(args.methods)
        work = [(s, lv, d, methods) for s in calibration_shapes() for lv in LEVELS
                for d in DIRECTIONS]
        with concurrent.futures.ProcessPoolExecutor(args.workers) as pool:
            cases = list(pool.map(_case, work))
    formula = [m for m in methods if m not in blind.SURE_METHODS]
    rules, report = fit(cases, formula)
    rules = fit_ratios(cases, rules, formula)
    kappas = fit_kappa(cases, [m for m in methods if m in blind.SURE_METHODS])
    rows = check(cases, rules, kappas, methods)
    if rules:
        print("BLIND_RULES = {")
        for method, r in rules.items():
            inner = ", ".join(f'"{k}": ({v[0]:.4g}, {v[1]:.3g}, {v[2]:.3g})'
                              for k, v in r.items())
            print(f'    "{method}": {{{inner}}},')
        print("}")
    if kappas:
        print("SURE_KAPPA = {" + ", ".join(f'"{m}": {k}' for m, k in kappas.items()) + "}")
    for method in methods:
        sel = [r for r in rows if r["method"] == method and 0.3 <= r["level"] <= 0.7]
        spreads = ("SURE" if method in kappas else "fit spread " + ", ".join(
            f"{k} ×{v['spread']:.2f}" for k, v in report[method].items()))
        print(f"{method:10s} {spreads}; blind/oracle at σ 0.3-0.7 l̄: surface median "
              f"{np.median([r['surface'] for r in sel]):.3f} max "
              f"{max(r['surface'] for r in sel):.3f}, normal median "
              f"{np.median([r['normal'] for r in sel]):.3f} max "
              f"{max(r['normal'] for r in sel):.3f}")
    write_text(Path(args.out), json.dumps({"shapes": list(calibration_shapes()),
                                           "levels": LEVELS, "directions": DIRECTIONS,
                                           "methods": methods, "rules": rules, "fits": report,
                                           "kappas": kappas, "cases": cases, "check": rows},
                                          indent=1))


if __name__ == "__main__":
    main()
