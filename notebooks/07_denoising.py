# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 7 · Denoising, measured as the field measures it
#
# Gaussian noise of $\sigma = s\,\bar l$ ($\bar l$ the clean mesh's mean edge length) along the
# normals and in random directions, on meshes with a known truth; eight methods, each with its
# principal parameters searched jointly against the truth on one seed (the oracle) and
# evaluated on three others; every method ranked by the distance of its result to the clean
# *surface* and by its mean face-normal error. Then the original's own experiment (noise of
# $\alpha$ times the bounding-box diagonal on the bunny, implicit smoothing at
# $\lambda = 5\cdot10^{-6}$, spectral reconstruction at $k = 5, 15, 30$) as a part of its own,
# and the blind rule (`meshlap.blind.blind_parameters`) against the oracle.

# %% tags=["parameters"]
quick = False
strict_claims = False
out_dir = "../figures/07_denoising"
meshes = None  # None: the report's (below); or a list of names or files, e.g. ["my_scan.obj"]
report_meshes = ["procedural:box", "procedural:capped-cylinder", "procedural:torus"]
quick_meshes = ["procedural:box"]
shape_params = {"procedural:box": {"n": 13}, "procedural:capped-cylinder": {"nu": 36},
                "procedural:torus": {"nu": 40, "nv": 20}}  # 800-870 vertices each
levels = [0.1, 0.2, 0.3, 0.5, 0.7]  # σ / l̄
quick_levels = [0.3, 0.5]
directions = ["normal", "isotropic"]
seeds = [0, 1, 2, 3]  # seed 0 chooses every parameter; the others are held out
quick_seeds = [0, 1]
methods = ["implicit", "explicit", "taubin", "heat", "spectral", "sun2007", "bilateral",
           "guided"]
sharp_angle = 30.0  # a clean edge sharper than this is a crease (box, cylinder rims: 90°)
grid_level = 0.5  # σ / l̄ of the render grids
original_mesh = "bunny"  # the experiment of the original (noise relative to the diagonal)
quick_original_mesh = None
original_alphas = [0.001, 0.005, 0.01, 0.05, 0.1]
original_lam = 5e-6  # its λ, for 1, 3 and 10 steps, operator refreshed, barycentric mass
original_iterations = [1, 3, 10]
original_ks = [5, 15, 30]  # its spectral reconstruction, at original_alpha
original_alpha = 0.05
fandisk = "smoothing/fandisk_ns"  # already noisy, no truth: the blind rule by eye
quick_fandisk = None
workers = 2
sweep_dir = "../build/sweep-cache/07_denoising"

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import inspect
import math
import time

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
from meshlap import blind, datasets, denoise, groundtruth, metrics, noise, smoothing, tuning
from meshlap.report import claims as claims_module
from meshlap.report import figures, results, sweep

t_start = time.perf_counter()
claims = claims_module.Claims(strict=strict_claims)
if meshes is None:
    meshes = quick_meshes if quick else report_meshes
if quick:
    levels, seeds = quick_levels, quick_seeds
    original_mesh, fandisk = quick_original_mesh, quick_fandisk
held_out = seeds[1:]
labels = {"implicit": "implicit", "explicit": "explicit", "taubin": "Taubin",
          "heat": "heat kernel", "spectral": "spectral cut-off", "sun2007": "Sun et al.",
          "bilateral": "bilateral", "guided": "guided"}
short_labels = {**labels, "heat": "heat", "spectral": "cut-off", "sun2007": "Sun"}


def load(name):
    """A mesh by name; the procedural ones at the sizes of ``shape_params``."""
    if name not in shape_params:
        return experiments.load_meshes([name])[0]
    V, F = datasets.load(name, **shape_params[name])
    record = results.mesh_record(name, V, F, source=f"procedural {shape_params[name]}")
    return experiments.NamedMesh(name, V, F, record)


data = {name: load(name) for name in meshes}
short = {name: m.short_name for name, m in data.items()}
sharp = {name: metrics.sharp_faces(m.V, m.F, sharp_angle) for name, m in data.items()}
truth = {name: groundtruth.GroundTruth(m.V, m.F, sharp=sharp[name]) for name, m in data.items()}
{short[n]: (len(m.V), int(sharp[n].sum()), round(truth[n].lbar, 5)) for n, m in data.items()}

# %% [markdown]
# ## The search on seed 0
# One cell per (mesh, σ, direction, method): the noisy copy of seed 0 and the joint search of
# the method's parameters (`tuning.search`: a grid in the units of `tuning.SPACES`, each axis
# widened while a best value sits on its edge), for the surface RMS and for the normal error.
# `meshlap.report.sweep` runs the cells in processes and caches them under `build/`.

# %%
def copy_of(mesh, level, direction, seed):
    m = data[mesh]
    return tuning.noisy_copy(m.V, m.F, level, seed, direction, lbar=truth[mesh].lbar)


def tune_cell(*, mesh, level, direction, method):
    Vn = copy_of(mesh, level, direction, seeds[0])
    start = time.process_time()
    out = tuning.tune(method, Vn, data[mesh].F, truth[mesh])
    out["seconds"] = time.process_time() - start
    return out


# Rough CPU times of a cell (centiseconds, measured once on the 2-core machine): of a joint
# search, and of a held-out seed (the method at two points; the spectral cut-off's eigenbasis
# dominates there). The sweep starts the largest cells first, so that its two workers finish
# together; it orders the work only, never a result.
search_cost = {"guided": 146, "bilateral": 67, "taubin": 60, "sun2007": 48, "spectral": 21,
               "implicit": 17, "explicit": 17, "heat": 8}
seed_cost = {"guided": 16, "spectral": 15}
# and of the blind rule on a held-out seed (its SURE picks run the method on a grid)
blind_cost = {"guided": 200, "bilateral": 75, "sun2007": 75, "implicit": 30, "spectral": 15}


def cost(setting):
    k = setting["method"]
    return (seed_cost.get(k, 5) if "seed" in setting else search_cost[k]) * (1 + setting["level"])


def cost_blind(setting):
    return blind_cost.get(setting["method"], 5) * (1 + setting["level"])


hashes = {name: m.record["sha256"] for name, m in data.items()}
# the oracle's cells use of the blind rule only its fixed vertex update and its implicit step:
# editing the rule (blind.py) recomputes the blind cells alone
version = "|".join([sweep.code_version(tune_cell, exclude=["blind.py"]), repr(blind.FIXED),
                    inspect.getsource(blind.implicit_step), repr(sharp_angle), repr(seeds[0]),
                    repr(shape_params)])
t0 = time.perf_counter()
settings = [{"mesh": n, "level": s, "direction": d, "method": k}
            for n in data for d in directions for s in levels for k in methods]
tuned = sweep.run(tune_cell, settings, cache=sweep_dir, meshes=hashes, version=version,
                  workers=workers, desc="oracle search, seed 0", cost=cost)
oracle = {(c["mesh"], c["level"], c["direction"], c["method"]): r
          for c, r in zip(settings, tuned, strict=True)}

# %% [markdown]
# ## The held-out seeds
# Each method at the two oracle settings of seed 0 (best surface RMS, best normal error) and at
# its blind setting, on every held-out seed; the noisy copy's own errors beside them.

# %%
def held_out_cell(*, mesh, level, direction, method, seed, points):
    Vn = copy_of(mesh, level, direction, seed)
    out = tuning.evaluate(method, Vn, data[mesh].F, truth[mesh], points)
    if method == methods[0]:  # the noisy copy's own errors, once per copy
        out["noisy"] = truth[mesh].errors(Vn)
    return out


def blind_cell(*, mesh, level, direction, method, seed):
    Vn = copy_of(mesh, level, direction, seed)
    return tuning.evaluate(method, Vn, data[mesh].F, truth[mesh], {"blind": "blind"})["blind"]


settings2 = [{**c, "seed": s, "points": oracle[(c["mesh"], c["level"], c["direction"],
                                                c["method"])]["best"]}
             for c in settings for s in held_out]
evaluated = sweep.run(held_out_cell, settings2, cache=sweep_dir, meshes=hashes,
                      version=version + sweep.code_version(held_out_cell, exclude=["blind.py"]),
                      workers=workers, desc="held-out seeds", cost=cost)
settings3 = [{**c, "seed": s} for c in settings for s in held_out]
blinded = sweep.run(blind_cell, settings3, cache=sweep_dir, meshes=hashes,
                    version=version + sweep.code_version(blind_cell), workers=workers,
                    desc="blind rule, held-out seeds", cost=cost_blind)
cells = {(c["mesh"], c["level"], c["direction"], c["method"], c["seed"]): {**r, "blind": b}
         for c, r, b in zip(settings2, evaluated, blinded, strict=True)}
sweep_seconds = time.perf_counter() - t0
len(settings), len(settings2), round(sweep_seconds, 1)

# %% [markdown]
# ## Tables: mean and spread over the held-out seeds
# A method is marked best in a row only where its range over the seeds lies entirely below
# every other method's.

# %%
def spread(xs):
    xs = np.asarray(xs, dtype=float)
    return {"mean": float(xs.mean()), "sd": float(xs.std(ddof=1)) if xs.size > 1 else 0.0,
            "lo": float(xs.min()), "hi": float(xs.max())}


def over_seeds(mesh, level, direction, method, which, key):
    return spread([cells[(mesh, level, direction, method, s)][which]["errors"][key]
                   if which != "noisy" else cells[(mesh, level, direction, method, s)][
                       "noisy"][key] for s in held_out])


def concise(x):
    """``mean(sd)`` with the standard deviation in units of the mean's last digit, one
    significant digit (two when it starts with 1): 0.0571 ± 0.0035 is "0.057(4)"."""
    mean, sd = x["mean"], x["sd"]
    if not sd > 0:
        return results.format_number(mean)
    e = math.floor(math.log10(sd))
    lead = sd / 10**e
    if lead < 1.95:  # 1.2 ± 0.14 reads 1.20(14)
        e -= 1
    units = round(sd / 10**e)
    if units >= 100:  # rounding crossed a decade
        e += 1
        units = round(sd / 10**e)
    places = max(-e, 0)
    if e > 0:
        return f"{round(mean / 10**e) * 10**e:.0f}({units * 10**e:.0f})"
    return f"{mean:.{places}f}({units})"


def best_of(row, key):
    """The method with the lowest mean, and whether its range clears every other's."""
    means = {k: row[k][key]["mean"] for k in methods}
    first = min(means, key=means.get)
    clear = all(row[first][key]["hi"] < row[k][key]["lo"] for k in methods if k != first)
    return first, clear


table = []
for n in data:
    for d in directions:
        for s in levels:
            row = {"mesh": short[n], "direction": d, "level": s,
                   "noisy": {key: over_seeds(n, s, d, methods[0], "noisy", key)
                             for key in ("surface_rms", "normal", "hausdorff", "vertex_rms")}}
            for k in methods:
                o = oracle[(n, s, d, k)]
                row[k] = {"surface": over_seeds(n, s, d, k, "surface_rms", "surface_rms"),
                          "normal": over_seeds(n, s, d, k, "normal", "normal"),
                          "hausdorff": over_seeds(n, s, d, k, "surface_rms", "hausdorff"),
                          "vertex_rms": over_seeds(n, s, d, k, "surface_rms", "vertex_rms"),
                          "blind_surface": over_seeds(n, s, d, k, "blind", "surface_rms"),
                          "blind_normal": over_seeds(n, s, d, k, "blind", "normal"),
                          "status": o["status"], "best": o["best"],
                          "evaluations": o["evaluations"]}
                # the volume over the clean mesh's, at either oracle
                row[k]["volume_surface"] = over_seeds(n, s, d, k, "surface_rms", "volume")
                row[k]["volume_normal"] = over_seeds(n, s, d, k, "normal", "volume")
                if sharp[n].any():
                    row[k]["sharp"] = over_seeds(n, s, d, k, "normal", "normal_sharp")
                    row[k]["sharp_oracle_surface"] = over_seeds(n, s, d, k, "surface_rms",
                                                                "normal_sharp")
            keys = ("surface", "normal", "sharp") if sharp[n].any() else ("surface", "normal")
            for key in keys:
                row[f"best_{key}"], row[f"clear_{key}"] = best_of(row, key)
            row["pm"] = {k: {key: concise(row[k][key]) for key in ("surface", "normal",
                                                                    "hausdorff", "volume_surface")
                             + keys[2:]}
                         for k in methods}
            if sharp[n].any():
                row["noisy"]["normal_sharp"] = over_seeds(n, s, d, methods[0], "noisy",
                                                          "normal_sharp")
            row["pm"]["noisy"] = {key: concise(row["noisy"][src]) for key, src in (
                ("surface", "surface_rms"), ("normal", "normal"), ("hausdorff", "hausdorff"))
                + ((("sharp", "normal_sharp"),) if sharp[n].any() else ())}
            table.append(row)
statuses = [o["status"][t] for o in oracle.values() for t in ("surface_rms", "normal")]
search = {"optima": len(statuses), "interior": statuses.count("interior"),
          "plateau": statuses.count("plateau"), "domain": statuses.count("domain"),
          "bound": statuses.count("bound"),
          "evaluations": int(sum(o["evaluations"] for o in oracle.values())),
          "bounds": sorted({(k, s, short[n], d) for (n, s, d, k), o in oracle.items()
                            for t in ("surface_rms", "normal") if o["status"][t] == "bound"})}
search

# %% [markdown]
# ## Every parameter: searched (its first grid, how far it may be widened, the values the
# oracle chose) or fixed

# %%
fmt = results.format_number
units = {"lam": "λ / l̄² (one step)", "t": "t / l̄²", "k_pb": "pass band", "iterations": "pairs",
         "k": "k", "1-T": "1 − T", "sigma_s": "range width", "normal_iterations": "normal iterations"}
fixed_words = {
    "implicit": "one step, the input's cotangent operator, volume kept",
    "explicit": "steps of at most half the stable step, the input's operator",
    "taubin": f"λ = {fmt(denoise.TAUBIN_LAMBDA)}, μ = 1/(k_PB − 1/λ), umbrella Laplacian",
    "heat": "the exact kernel (Chebyshev expansion of e^(tL))",
    "spectral": "each noisy copy's own eigenbasis, M-orthogonal projection",
}
for k in ("sun2007", "bilateral", "guided"):
    f = blind.FIXED[k]
    fixed_words[k] = (f"{f['vertex_iterations']} vertex iterations, tangential relaxation "
                      f"{fmt(f['tangential'])}; vertex ring" + (
                          "; σ_c = mean adjacent-centroid distance" if k != "sun2007" else ""))
def fmt_range(xs):
    """"lo–hi", or the one value when both print the same."""
    lo, hi = fmt(min(xs)), fmt(max(xs))
    return lo if lo == hi else f"{lo}–{hi}"


parameter_table = []
for k in methods:
    rows = []
    for a in tuning.SPACES[k]:
        chosen = [o["best"][t][a.name] for (n, s, d, kk), o in oracle.items() if kk == k
                  for t in ("surface_rms", "normal")]
        grid = list(a.grid) if a.grid else sorted({p[a.name] for (n, s, d, kk), o in
                                                   oracle.items() if kk == k
                                                   for p in o["grid"]})
        hi = "n" if k == "spectral" else fmt(a.hi)
        # the factor between neighbouring points of the first grid (log-spaced), and the one a
        # widening step moves past its end: the resolution of the optimum
        step = fmt(a.grid[1] / a.grid[0]) if len(a.grid) > 1 else None
        rows.append({"axis": a.name, "name": units[a.name], "first": fmt_range(grid),
                     "bounds": f"{fmt(a.lo)}–{hi}", "chosen": fmt_range(chosen),
                     "step": step, "widen": fmt(a.ratio)})
    parameter_table.append({"key": k, "method": labels[k], "searched": rows,
                            "fixed": fixed_words[k]})
parameter_table

# %% [markdown]
# ## Each metric against σ / l̄: the oracle on the held-out seeds (band: their range)

# %%
colors = dict(zip(methods, ["#1f77b4", "#7f7f7f", "#17becf", "#e377c2", "#9467bd",
                            "#d62728", "#2ca02c", "#ff7f0e"], strict=True))
panels = [(key, d) for key in ("surface", "normal") for d in directions]
ylabels = {"surface": "surface RMS / $\\bar{l}$", "normal": "mean normal error (°)"}
fig = Figure(figsize=(6.5, 1.45 * len(data) + 0.8))
axes = fig.subplots(len(data), len(panels), squeeze=False)
for r, n in enumerate(data):
    for c, (key, d) in enumerate(panels):
        ax = axes[r, c]
        rows = [row for row in table if row["mesh"] == short[n] and row["direction"] == d]
        xs = [row["level"] for row in rows]
        noisy_key = "surface_rms" if key == "surface" else "normal"
        ax.plot(xs, [row["noisy"][noisy_key]["mean"] for row in rows], color="k", lw=1.0,
                ls=":", label="noisy")
        for k in methods:
            ys = [row[k][key] for row in rows]
            ax.plot(xs, [y["mean"] for y in ys], color=colors[k], lw=1.0, marker="o", ms=2,
                    label=labels[k] + (" (under heat kernel)" if k == "explicit" else ""))
            ax.fill_between(xs, [y["lo"] for y in ys], [y["hi"] for y in ys],
                            color=colors[k], alpha=0.25, lw=0)
        ax.set_yscale("log")
        # labels at 1, 2 and 5 of every decade, so that a panel spanning one decade reads
        ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ticks = [x for x in xs if x != 0.2] if len(xs) > 4 else xs  # 0.1 and 0.2 would touch
        ax.set_xticks(ticks)
        ax.set_xticklabels([f"{x:g}" for x in ticks])
        ax.tick_params(labelsize=7.5)
        if r == 0:
            ax.set_title(f"{'surface RMS' if key == 'surface' else 'normal error'}, {d}",
                         fontsize=8.5)
        if c == 0:
            ax.set_ylabel(f"{short[n]}\n{ylabels[key]}", fontsize=7.5)
        elif c == 2:
            ax.set_ylabel(ylabels[key], fontsize=7.5)
        if r == len(data) - 1:
            ax.set_xlabel("σ / $\\bar{l}$", fontsize=7.5)
handles, names_ = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, names_, loc="lower center", ncol=5, fontsize=7.5, frameon=False,
           handlelength=1.4, columnspacing=0.8)
fig.subplots_adjust(left=0.1, right=0.99, top=0.95, bottom=0.25 / len(data) + 0.07,
                    wspace=0.42, hspace=0.3)
figures.save_figure(fig, f"{out_dir}/metrics_vs_sigma.png")
figures.show_in_notebook(f"{out_dir}/metrics_vs_sigma.png")

# %% [markdown]
# ## Render grids: the noisy mesh (first held-out seed), then each method at its normal oracle

# %%
views = {"box": (35, 25), "capped-cylinder": (30, 25), "torus": (20, 40)}
grid_rows, grid_meshes = {}, {}
for n in data:
    d = "normal" if sharp[n].any() else "isotropic"
    if grid_level not in levels:
        break
    Vn = copy_of(n, grid_level, d, held_out[0])
    e0 = truth[n].errors(Vn)
    items = [dict(V=Vn, F=data[n].F, view=views.get(short[n], "iso"))]
    titles = [f"noisy, σ = {results.format_number(grid_level)} $\\bar{{l}}$ ({d})\n"
              f"RMS {results.format_number(e0['surface_rms'])} $\\bar{{l}}$, "
              f"{results.format_number(e0['normal'])}°"]
    grid_rows[short[n]] = {"direction": d, "noisy": e0}
    grid_meshes[n] = {"noisy": Vn}
    for k in methods:
        p = tuning.parameters(k, oracle[(n, grid_level, d, k)]["best"]["normal"], truth[n].lbar)
        P = tuning.run(k, Vn, data[n].F, p)
        e = truth[n].errors(P)
        grid_rows[short[n]][k] = e
        grid_meshes[n][k] = P
        items.append(dict(V=P, F=data[n].F, view=views.get(short[n], "iso")))
        titles.append(f"{labels[k]}\nRMS {results.format_number(e['surface_rms'])} $\\bar{{l}}$, "
                      f"{results.format_number(e['normal'])}°")
    figures.panel(items, ncols=3, titles=titles, size=(360, 300), fontsize=11,
                  path=f"{out_dir}/grid_{short[n]}.png")
    figures.show_in_notebook(f"{out_dir}/grid_{short[n]}.png")

# %% [markdown]
# ### The grid's first mesh, to turn by hand
# Each face's normal error against the clean mesh (degrees) and each vertex's distance to the
# clean surface (in l̄), for the noisy copy and each method at its normal oracle; the drop-down
# switches the field.

# %%
from IPython.display import display  # noqa: E402
from meshlap.report.view import view  # noqa: E402

for n in list(grid_meshes)[:1]:
    clean = data[n]
    for what, P in grid_meshes[n].items():
        fields = {"normal error (°)": metrics.normal_angle_error(P, clean.V, clean.F),
                  "distance to the clean surface / l̄":
                      metrics.point_surface_distance(P, clean.V, clean.F)[0] / truth[n].lbar}
        display(view(P, clean.F, fields, views=[views.get(short[n], "iso")],
                     title=f"{short[n]}: {'noisy' if what == 'noisy' else labels[what]}"))

# %% [markdown]
# ## The original's experiment on the bunny
# Isotropic noise of σ = α × diagonal, the α of the original; what σ / l̄ each α is; its
# implicit smoothing (λ = 5e-6, operator refreshed every step, barycentric mass, no volume
# kept, as it ran it) against implicit smoothing and the heat kernel at their oracle (searched
# on seed 0), on the held-out seeds; its spectral reconstruction at α = 0.05 in the noisy
# mesh's own basis.

# %%
original = None
if original_mesh is not None:
    om = experiments.load_meshes([original_mesh])[0]
    otruth = groundtruth.GroundTruth(om.V, om.F)
    odiag = float(np.linalg.norm(om.V.max(axis=0) - om.V.min(axis=0)))

    def original_cell(*, alpha, seed, what, points=None):
        Vn = noise.add_gaussian_noise(om.V, om.F, alpha, seed=seed)
        if what == "tune":
            return {k: tuning.tune(k, Vn, om.F, otruth) for k in ("implicit", "heat")}
        out = {"noisy": otruth.errors(Vn)}
        # one run of the most steps; the fewer are its first steps
        steps = {}
        smoothing.implicit(Vn, om.F, original_lam, max(original_iterations),
                           preserve_volume=False, mass="barycentric",
                           callback=lambda i, P: steps.update({i: P.copy()}))
        for i in original_iterations:
            out[f"original_{i}"] = otruth.errors(steps[i])
        for k in ("implicit", "heat"):
            out[k] = {t: r["errors"] for t, r in tuning.evaluate(k, Vn, om.F, otruth,
                                                                 points[k]).items()}
        if alpha == original_alpha:
            basis = tuning.spectral_basis(Vn, om.F, max(original_ks))
            out["spectral"] = {str(k): otruth.errors(tuning.run(
                "spectral", Vn, om.F, {"k": k}, context={"basis": basis})) for k in original_ks}
        return out

    ohash = {original_mesh: om.record["sha256"]}
    oversion = version + sweep.code_version(original_cell, exclude=["blind.py"])
    otuned = sweep.run(original_cell, [{"alpha": a, "seed": seeds[0], "what": "tune"}
                                       for a in original_alphas], cache=sweep_dir,
                       meshes=ohash, version=oversion, workers=workers, desc="bunny, seed 0",
                       cost=lambda c: c["alpha"])  # the stronger the noise, the longer
    opoints = {a: {k: r[k]["best"] for k in r} for a, r in zip(original_alphas, otuned,
                                                                strict=True)}
    oset = [{"alpha": a, "seed": s, "what": "held-out", "points": opoints[a]}
            for a in original_alphas for s in held_out]
    oheld = sweep.run(original_cell, oset, cache=sweep_dir, meshes=ohash, version=oversion,
                      workers=workers, desc="bunny, held-out seeds", cost=lambda c: c["alpha"])
    ocells = {(c["alpha"], c["seed"]): r for c, r in zip(oset, oheld, strict=True)}
    original = {"lbar_over_diagonal": otruth.lbar / odiag, "rows": []}
    for a, tuned_a in zip(original_alphas, otuned, strict=True):
        def seeds_of(get, a=a):
            return {key: spread([get(ocells[(a, s)])[key] for s in held_out])
                    for key in ("surface_rms", "normal", "vertex_rms", "volume")}
        row = {"alpha": a, "level": a * odiag / otruth.lbar,
               "noisy": seeds_of(lambda c: c["noisy"])}
        for i in original_iterations:
            row[f"original_{i}"] = seeds_of(lambda c, i=i: c[f"original_{i}"])
        for k in ("implicit", "heat"):
            for t in ("surface_rms", "normal"):
                row[f"{k}_{t}"] = seeds_of(lambda c, k=k, t=t: c[k][t])
                row[f"{k}_{t}_params"] = tuned_a[k]["best"][t]
                row[f"{k}_{t}_status"] = tuned_a[k]["status"][t]
        if a == original_alpha:
            row["spectral"] = {str(k): seeds_of(lambda c, k=k: c["spectral"][str(k)])
                               for k in original_ks}
        original["rows"].append(row)
    original["diagonal_over_lbar"] = odiag / otruth.lbar
    original["lam_over_lbar2"] = original_lam / otruth.lbar**2
    spec = next((r["spectral"] for r in original["rows"] if "spectral" in r), None)
    if spec is not None:
        original["spectral_rows"] = {k: v["surface_rms"]["mean"] for k, v in spec.items()}
    small = [r for r in original["rows"] if r["level"] < 1.0]  # below one edge length
    vol10 = [r[f"original_{original_iterations[-1]}"]["volume"]["mean"] for r in small]
    original["shrink_last"] = {"min": min(vol10), "max": max(vol10)}
    # the table gives means: the largest standard deviation over the seeds, as a share of its mean
    entries = [r[k][t] for r in original["rows"] for k in
               ["noisy"] + [f"original_{i}" for i in original_iterations]
               + [f"{m}_{t}" for m in ("implicit", "heat") for t in ("surface_rms", "normal")]
               for t in ("surface_rms", "normal")]
    original["sd_percent_max"] = 100 * max(e["sd"] / e["mean"] for e in entries)
original

# %% [markdown]
# ## fandisk_ns: already noisy, no truth — every method at its blind setting

# %%
fandisk_rows = None
if fandisk is not None:
    (fm,) = experiments.load_meshes([fandisk])
    sigma_hat, lhat = blind.noise_scale(fm.V, fm.F)
    d0 = float(np.degrees(metrics.mean_dihedral_angle(fm.V, fm.F)))
    fandisk_rows = {"input": {"dihedral_deg": d0, "x_hat": sigma_hat / lhat}}
    items = [dict(V=fm.V, F=fm.F, view="iso")]
    titles = [f"fandisk_ns (input)\ndihedral {results.format_number(d0)}°"]
    for k in methods:
        p = blind.blind_parameters(fm.V, fm.F, k)
        P = tuning.run(k, fm.V, fm.F, p)
        meas = metrics.measures(fm.V, P, fm.F)
        fandisk_rows[k] = {"dihedral_deg": float(np.degrees(meas["dihedral"])),
                           "volume": meas["volume"], "params": p}
        items.append(dict(V=P, F=fm.F, view="iso"))
        titles.append(f"{labels[k]}\ndihedral "
                      f"{results.format_number(fandisk_rows[k]['dihedral_deg'])}°")
    figures.panel(items, ncols=3, titles=titles, size=(360, 300), fontsize=11,
                  path=f"{out_dir}/grid_fandisk.png")
    figures.show_in_notebook(f"{out_dir}/grid_fandisk.png")
fandisk_rows

# %% [markdown]
# ## Blind against oracle, and the cost of each method

# %%
def ratio_rows(lo, hi):
    out = {}
    for k in methods:
        rs = [(row[k]["blind_surface"]["mean"] / row[k]["surface"]["mean"],
               row[k]["blind_normal"]["mean"] / row[k]["normal"]["mean"])
              for row in table if lo <= row["level"] <= hi]
        if rs:
            rs = np.array(rs)
            out[k] = {"surface_median": float(np.median(rs[:, 0])),
                      "surface_max": float(rs[:, 0].max()),
                      "normal_median": float(np.median(rs[:, 1])),
                      "normal_max": float(rs[:, 1].max())}
    return out


gaps = ratio_rows(0.3, 0.7)
# the same over every level the rule was fitted at, and at the one below them (extrapolated)
gaps_fitted = ratio_rows(min(blind.CALIBRATION["levels"]), max(blind.CALIBRATION["levels"]))
gaps_below = ratio_rows(min(levels), min(levels)) if min(levels) < min(
    blind.CALIBRATION["levels"]) else {}
# the methods whose worst row over the fitted levels sits at the lowest of them
fitted = [s_ for s_ in levels if min(blind.CALIBRATION["levels"]) <= s_
          <= max(blind.CALIBRATION["levels"])]
blind_worst_lowest = []
for k in methods:
    worst = max((max(r[k]["blind_surface"]["mean"] / r[k]["surface"]["mean"],
                     r[k]["blind_normal"]["mean"] / r[k]["normal"]["mean"]), r["level"])
                for r in table if r["level"] in fitted)
    if len(fitted) > 1 and min(fitted) < 0.3 and worst[1] == min(fitted):  # below the target's
        blind_worst_lowest.append(labels[k])
blind_within = [labels[k] for k, g in gaps.items()
                if g["surface_median"] <= 1.25 and g["normal_median"] <= 1.25]


def floor_of(o):
    """The best one setting of the tuning copy's search grid: its larger ratio to the two
    oracles (how close any single setting, blind or not, comes to both at once)."""
    s0 = min(p["surface_rms"] for p in o["grid"])
    n0 = min(p["normal"] for p in o["grid"])
    return min(max(p["surface_rms"] / s0, p["normal"] / n0) for p in o["grid"])


# The targets a default must meet: within 1.25x of the oracle in both metrics on every row from
# 0.3 to 0.7 l̄ (means over the held-out seeds), and at 0.5 l̄ isotropic a normal error at least a
# third and a surface RMS at least a quarter below the noisy mesh's
targets = {}
for k in methods:
    rs = [r for r in table if 0.3 <= r["level"] <= 0.7]
    larger = [max(r[k]["blind_surface"]["mean"] / r[k]["surface"]["mean"],
                  r[k]["blind_normal"]["mean"] / r[k]["normal"]["mean"]) for r in rs]
    floors = [floor_of(oracle[(n, r["level"], r["direction"], k)]) for r in rs
              for n in data if short[n] == r["mesh"]]
    iso = [r for r in table if r["level"] == 0.5 and r["direction"] == "isotropic"]
    targets[k] = {
        "rows": len(rs), "within": sum(x <= 1.25 for x in larger), "worst": max(larger),
        "floor_worst": max(floors), "floor_within": sum(f <= 1.25 for f in floors),
        "iso_normal": max(r[k]["blind_normal"]["mean"] / r["noisy"]["normal"]["mean"]
                          for r in iso),
        "iso_surface": max(r[k]["blind_surface"]["mean"] / r["noisy"]["surface_rms"]["mean"]
                           for r in iso)}
    targets[k]["met"] = targets[k]["within"] == targets[k]["rows"]
    targets[k]["iso_met"] = targets[k]["iso_normal"] <= 2 / 3 and targets[k]["iso_surface"] <= 0.75
targets_met = [labels[k] for k in methods if targets[k]["met"]]
targets_missed = [labels[k] for k in methods if not targets[k]["met"]]
iso_met = [labels[k] for k in methods if targets[k]["iso_met"]]
iso_missed = [labels[k] for k in methods if not targets[k]["iso_met"]]
# the CPU time of one run of each method at its surface oracle (the best of three), at the
# render grids' σ on the first held-out seed, on the first mesh (the one the report quotes)
timing, blind_timing = {}, {}
if grid_level in levels:
    for n in list(data)[:1]:
        d = "normal" if sharp[n].any() else "isotropic"
        Vn = copy_of(n, grid_level, d, held_out[0])
        timing[short[n]] = {k: tuning.timed(k, Vn, data[n].F, tuning.parameters(
            k, oracle[(n, grid_level, d, k)]["best"]["surface_rms"], truth[n].lbar))
            for k in methods}
        # and the blind rule's reading of its parameters off the same copy (one run each)
        blind_timing[short[n]] = {}
        for k in methods:
            start = time.process_time()
            blind.blind_parameters(Vn, data[n].F, k)
            blind_timing[short[n]][k] = time.process_time() - start
gaps, targets, timing, blind_timing

# %% [markdown]
# ## What the text says, computed, and the claims it rests on

# %%
def row_of(mesh, direction, level):
    return next(r for r in table if r["mesh"] == mesh and r["direction"] == direction
                and r["level"] == level)


smoothers = ["implicit", "explicit", "taubin", "heat", "spectral"]
filters = ["sun2007", "bilateral", "guided"]
creased = [short[n] for n in data if sharp[n].any()]
smooth_meshes = [short[n] for n in data if not sharp[n].any()]
headline = {"wins": {}, "meshes": {}}
for k in methods:
    headline["wins"][k] = {key: sum(r[f"best_{key}"] == k for r in table) for key in
                           ("surface", "normal")}
    headline["wins"][k].update({f"{key}_clear": sum(r[f"best_{key}"] == k and r[f"clear_{key}"]
                                                    for r in table)
                                for key in ("surface", "normal")})
for mesh in dict.fromkeys(r["mesh"] for r in table):
    rows = [r for r in table if r["mesh"] == mesh]
    best = {key: sorted({r[f"best_{key}"] for r in rows}) for key in ("surface", "normal")}
    headline["meshes"][mesh] = {
        "best_surface": [labels[k] for k in best["surface"]],
        "best_normal": [labels[k] for k in best["normal"]],
        "filter_best_everywhere": all(r[f"best_{key}"] in filters for r in rows
                                      for key in ("surface", "normal")),
        "smoother_best_everywhere": all(r[f"best_{key}"] in smoothers for r in rows
                                        for key in ("surface", "normal")),
        "clear_rows": sum(r["clear_surface"] and r["clear_normal"] for r in rows),
        "rows": len(rows),
        "not_filter_best": [{"direction": r["direction"], "level": r["level"], "metric": key,
                             "method": labels[r[f"best_{key}"]], "clear": r[f"clear_{key}"]}
                            for r in rows for key in ("surface", "normal")
                            if r[f"best_{key}"] not in filters]}
# guided against bilateral where the noise is strong, on the creased meshes
gb = [{"mesh": r["mesh"], "direction": r["direction"], "level": r["level"],
       "guided": r["guided"]["normal"]["mean"], "bilateral": r["bilateral"]["normal"]["mean"]}
      for r in table if r["mesh"] in creased and r["level"] >= 0.5]
headline["guided_bilateral"] = gb
if gb:
    ratio = [g["guided"] / g["bilateral"] for g in gb]
    headline["guided_over_bilateral"] = {"min": min(ratio), "max": max(ratio)}
# Taubin on the smooth meshes: the runner-up's error over Taubin's
for mesh in smooth_meshes:
    rows = [r for r in table if r["mesh"] == mesh]
    runner = {key: min(min(r[k][key]["mean"] for k in methods if k != "taubin")
                       / r["taubin"][key]["mean"] for r in rows) for key in ("surface", "normal")}
    headline["meshes"][mesh]["taubin_margin"] = runner
# explicit smoothing run for t and the exact heat kernel at t: the same filter
diff = [abs(r["explicit"][key]["mean"] / r["heat"][key]["mean"] - 1) for r in table
        for key in ("surface", "normal")]
headline["explicit_heat_diff_percent"] = 100 * max(diff)
# where a method at its oracle does not lower the noisy surface RMS
headline["no_gain"] = [{"mesh": r["mesh"], "direction": r["direction"], "level": r["level"],
                        "method": labels[k]}
                       for r in table for k in methods
                       if r[k]["surface"]["mean"] >= r["noisy"]["surface_rms"]["mean"]]
headline["no_gain_levels"] = sorted({g["level"] for g in headline["no_gain"]})
# ranked by the vertex RMS instead (at the surface oracle), the best method changes this often
vbest = [min(methods, key=lambda k, r=r: r[k]["vertex_rms"]["mean"]) for r in table]
headline["vertex_rms_changes_best"] = sum(v != r["best_surface"] for v, r in zip(vbest, table,
                                                                               strict=True))
# isotropic noise against noise along the normals, at the grids' σ: guided's normal error
if grid_level in levels:
    headline["isotropic_over_normal"] = {
        mesh: row_of(mesh, "isotropic", grid_level)["guided"]["normal"]["mean"]
        / row_of(mesh, "normal", grid_level)["guided"]["normal"]["mean"] for mesh in creased}
# the optima of one search class at the ends of their axes: which method, which axis, which end
def optima_at_ends(status, at_end):
    found = {}
    for (n, _s, _d, k), o in oracle.items():
        for t in ("surface_rms", "normal"):
            if o["status"][t] != status or k == "spectral":
                continue
            for a in tuning.SPACES[k]:
                v = o["best"][t][a.name]
                if at_end(a, v):
                    key = f"{labels[k]}: {units[a.name]} = {fmt(v)}"
                    found.setdefault(key, {"count": 0, "meshes": set()})
                    found[key]["count"] += 1
                    found[key]["meshes"].add(short[n])
    return [{"where": k, "count": v["count"], "meshes": sorted(v["meshes"])}
            for k, v in sorted(found.items(), key=lambda kv: -kv[1]["count"])]


# at a hard bound; at the end of a parameter's domain (an optimum, nothing lies past it)
headline["bounds"] = optima_at_ends("bound", lambda a, v: v in (a.lo, a.hi))
headline["domains"] = optima_at_ends("domain", lambda a, v: (v == a.lo and -1 in a.domain)
                                     or (v == a.hi and 1 in a.domain))
headline["cutoff_beats_heat"] = sum(r["spectral"]["surface"]["mean"] < r["heat"]["surface"][
    "mean"] for r in table)
headline["implicit_worse_normals"] = sum(r["implicit"]["normal"]["mean"] > r["heat"]["normal"][
    "mean"] for r in table)
headline["rows"] = len(table)
hs = [r[k]["hausdorff"]["mean"] / r[k]["surface"]["mean"] for r in table for k in methods]
headline["hausdorff_over_surface"] = {"min": min(hs), "max": max(hs)}
# the levels where one method is the clear best in both metrics and both directions
for mesh in headline["meshes"]:
    clear = {}
    for s_ in levels:
        rows = [row_of(mesh, d, s_) for d in directions]
        names_ = {r["best_surface"] for r in rows} | {r["best_normal"] for r in rows}
        if len(names_) == 1 and all(r["clear_surface"] and r["clear_normal"] for r in rows):
            clear[str(s_)] = labels[names_.pop()]
    headline["meshes"][mesh]["clear_levels"] = clear
# from which level on guided filtering is the best in normal error (both directions, every level
# above), and which methods are best below it
for mesh in headline["meshes"]:
    by_level = {s_: {r["best_normal"] for r in table if r["mesh"] == mesh and r["level"] == s_}
                for s_ in levels}
    later = [s_ for s_ in levels if all(by_level[t] == {"guided"} for t in levels if t >= s_)]
    start = min(later) if later else None
    headline["meshes"][mesh]["guided_from"] = start
    headline["meshes"][mesh]["best_normal_below"] = sorted(
        {labels[k] for s_ in levels if start is None or s_ < start for k in by_level[s_]})
headline["no_gain_methods"] = sorted({g["method"] for g in headline["no_gain"]})
headline["no_gain_meshes"] = sorted({g["mesh"] for g in headline["no_gain"]})
# a compact Hausdorff table at the grids' σ
headline["hausdorff"] = [{"mesh": r["mesh"], "direction": r["direction"],
                          "noisy": r["noisy"]["hausdorff"]["mean"],
                          **{k: r[k]["hausdorff"]["mean"] for k in methods}}
                         for r in table if r["level"] == grid_level]

# the normal error over the crease faces (at the normal oracle): which method keeps the creases
def where(r, **extra):
    return {"mesh": r["mesh"], "direction": r["direction"], "level": r["level"], **extra}


for mesh in creased:
    rows = [r for r in table if r["mesh"] == mesh]
    h = headline["meshes"][mesh]
    h["sharp_best"] = [where(r, method=labels[r["best_sharp"]], clear=r["clear_sharp"],
                             filter=r["best_sharp"] in filters) for r in rows]
    h["sharp_filter_clear"] = [x for x in h["sharp_best"] if x["filter"] and x["clear"]]
    h["sharp_smoother_best"] = [x for x in h["sharp_best"] if not x["filter"]]
    h["sharp_filter_rows"] = sum(x["filter"] for x in h["sharp_best"])
    # the whole-mesh normal error: where the lowest mean is a filter's, and where it is clear
    h["normal_filter_rows"] = sum(r["best_normal"] in filters for r in rows)
    h["normal_filter_clear"] = sum(r["best_normal"] in filters and r["clear_normal"]
                                   for r in rows)
    h["normal_not_clear"] = [where(r, method=labels[r["best_normal"]]) for r in rows
                             if not r["clear_normal"]]
    # guided: its crease-face error against its whole-mesh error, at sigma >= 0.5
    strong = [r for r in rows if r["level"] >= 0.5]
    gs = [r["guided"]["sharp"]["mean"] for r in strong]
    gr = [r["guided"]["sharp"]["mean"] / r["guided"]["normal"]["mean"] for r in strong]
    h["guided_sharp"] = {"min": min(gs), "max": max(gs), "over_normal_min": min(gr),
                         "over_normal_max": max(gr)} if strong else None
    # the guided filter's oracles at the hard bound of its normal iterations
    hi_it = next(a.hi for a in tuning.SPACES["guided"] if a.name == "normal_iterations")
    h["guided_at_iteration_bound"] = sum(
        r["guided"]["best"][t]["normal_iterations"] >= hi_it for r in rows
        for t in ("surface_rms", "normal"))
    h["bilateral_at_iteration_bound"] = sum(
        r["bilateral"]["best"][t]["normal_iterations"] >= hi_it for r in rows
        for t in ("surface_rms", "normal"))
    h["oracles"] = 2 * len(rows)
# guided against bilateral at sigma >= 0.5: where the ranges separate
for g, r in zip(gb, [r for r in table if r["mesh"] in creased and r["level"] >= 0.5],
                strict=True):
    g["clear"] = r["guided"]["normal"]["hi"] < r["bilateral"]["normal"]["lo"]
headline["guided_bilateral_clear"] = sum(g["clear"] for g in gb)
headline["guided_bilateral_overlap"] = [g for g in gb if not g["clear"]]
# how well seed 0's parameters transfer: the held-out spread over the mean, at sigma >= 0.5 on
# the creased meshes, per method (normal error at the normal oracle)
cv = {k: [r[k]["normal"]["sd"] / r[k]["normal"]["mean"] for r in table
          if r["mesh"] in creased and r["level"] >= 0.5] for k in methods}
headline["transfer_cv"] = {k: {"min": min(v), "max": max(v)} for k, v in cv.items() if v}
# Taubin on the smooth meshes: where its range clears every other's, per metric
for mesh in smooth_meshes:
    rows = [r for r in table if r["mesh"] == mesh]
    h = headline["meshes"][mesh]
    for key in ("surface", "normal"):
        h[f"taubin_best_{key}"] = sum(r[f"best_{key}"] == "taubin" for r in rows)
        h[f"taubin_clear_{key}"] = sum(r[f"best_{key}"] == "taubin" and r[f"clear_{key}"]
                                       for r in rows)
        h[f"taubin_overlap_{key}"] = [where(r) for r in rows
                                      if not (r[f"best_{key}"] == "taubin"
                                              and r[f"clear_{key}"])]
    # where another method has the lower mean: which, and whether its range clears Taubin's
    h["taubin_not_best"] = [{"direction": r["direction"], "level": r["level"], "metric": key,
                             "method": labels[r[f"best_{key}"]], "clear": r[f"clear_{key}"]}
                            for r in rows for key in ("surface", "normal")
                            if r[f"best_{key}"] != "taubin"]
    h["overlap_levels_surface"] = sorted({x["level"] for x in h["taubin_overlap_surface"]})
    h["clear_levels_surface"] = sorted({r["level"] for r in rows} - set(
        h["overlap_levels_surface"]))
# the volume over the clean mesh's, at the surface oracle: each method's range over the rows
headline["volume"] = {
    mesh: {k: {"min": min(r[k]["volume_surface"]["mean"] for r in table if r["mesh"] == mesh),
               "max": max(r[k]["volume_surface"]["mean"] for r in table if r["mesh"] == mesh),
               "normal_min": min(r[k]["volume_normal"]["mean"] for r in table
                                 if r["mesh"] == mesh),
               "normal_max": max(r[k]["volume_normal"]["mean"] for r in table
                                 if r["mesh"] == mesh)}
           for k in methods} for mesh in dict.fromkeys(r["mesh"] for r in table)}
# the optima at a hard bound: optima against bound hits (an optimum may sit at two bounds), and
# the optima at a bound value that the search classed as a plateau
hits = sum(b["count"] for b in headline["bounds"])
headline["bound_hits"] = hits
headline["bound_double"] = hits - search["bound"]
headline["domain_double"] = sum(b["count"] for b in headline["domains"]) - search["domain"]
at_value = {}
for (_n, _s, _d, k), o in oracle.items():
    for t in ("surface_rms", "normal"):
        if o["status"][t] in ("bound", "domain") or k == "spectral":
            continue
        for a in tuning.SPACES[k]:
            if o["best"][t][a.name] in (a.lo, a.hi):
                key = f"{labels[k]}: {units[a.name]} = {fmt(o['best'][t][a.name])}"
                at_value[key] = at_value.get(key, 0) + 1
headline["bound_value_not_bound"] = [{"where": k, "count": v} for k, v in
                                     sorted(at_value.items(), key=lambda kv: -kv[1])]
# the Hausdorff distance over the surface RMS at the level of the Hausdorff table
hg = [r[k]["hausdorff"]["mean"] / r[k]["surface"]["mean"] for r in table
      if r["level"] == grid_level for k in methods]
headline["hausdorff_over_surface_grid"] = {"min": min(hg), "max": max(hg)} if hg else None
headline["no_gain_directions"] = sorted({g["direction"] for g in headline["no_gain"]})
# the cut-off against the heat kernel, by the ranges
headline["cutoff_beats_heat_clear"] = sum(
    r["spectral"]["surface"]["hi"] < r["heat"]["surface"]["lo"] for r in table)
# explicit against heat, relative to either
headline["explicit_heat_diff_percent_of_explicit"] = 100 * max(
    abs(r["heat"][key]["mean"] / r["explicit"][key]["mean"] - 1) for r in table
    for key in ("surface", "normal"))
headline["explicit_better_normals"] = sum(
    r["explicit"]["normal"]["mean"] < r["implicit"]["normal"]["mean"] for r in table)
headline

# %%
for g in gb:
    claims.check(g["guided"] < g["bilateral"],
                 "guided filtering at its oracle has a lower mean normal error than bilateral "
                 "filtering at sigma >= 0.5 mean edge lengths on the creased meshes", **g)
if "box" in creased:
    claims.check(all(not x["clear"] and x["metric"] == "surface"
                     for x in headline["meshes"]["box"]["not_filter_best"]),
                 "on the box a normal filter is the best method in normal error at every level, "
                 "and in surface RMS wherever one method is clearly best",
                 exceptions=headline["meshes"]["box"]["not_filter_best"])
for mesh in smooth_meshes:
    rows = [r for r in table if r["mesh"] == mesh]
    claims.check(not any(x["clear"] for x in headline["meshes"][mesh]["taubin_not_best"]),
                 "on the smooth mesh no method is clearly better than Taubin's filter at any "
                 "level: where another has the lower mean, the ranges overlap", mesh=mesh,
                 exceptions=headline["meshes"][mesh]["taubin_not_best"])
claims.check(headline["explicit_heat_diff_percent"] < 10,
             "explicit smoothing run for a time t and the exact heat kernel at t agree within "
             "10 %", percent=headline["explicit_heat_diff_percent"])
claims.check(all(g["method"] in (labels[k] for k in filters) and g["level"] == min(levels)
                 for g in headline["no_gain"]),
             "every method at its oracle lowers the noisy surface RMS, but for normal filters at "
             "the smallest noise", no_gain=headline["no_gain"])
if original is not None:
    rows_o = original["rows"]
    for r in rows_o[1:3]:
        best = min(r[f"original_{i}"]["surface_rms"]["mean"] for i in original_iterations)
        claims.check(best <= 1.05 * r["implicit_surface_rms"]["surface_rms"]["mean"],
                     "at the middle two alphas the original's best step count is within 5 % of "
                     "the oracle's surface RMS", alpha=r["alpha"], original=best,
                     oracle=r["implicit_surface_rms"]["surface_rms"]["mean"])
    r0 = rows_o[0]
    claims.check(r0["original_1"]["surface_rms"]["mean"] > 2 * r0["noisy"]["surface_rms"]["mean"],
                 "at the smallest alpha one step of the original's setting more than doubles "
                 "the noisy surface RMS", original=r0["original_1"]["surface_rms"]["mean"],
                 noisy=r0["noisy"]["surface_rms"]["mean"])
    for r in rows_o:
        if r["level"] > 1.0:
            claims.check(min(r[f"original_{i}"]["normal"]["mean"] for i in original_iterations)
                         > 0.95 * r["noisy"]["normal"]["mean"],
                         "where the noise exceeds an edge length the original's setting leaves "
                         "the normal error where it was", alpha=r["alpha"])
    if "spectral_rows" in original:
        sr = original["spectral_rows"]
        noisy_o = next(r for r in rows_o if "spectral" in r)["noisy"]["surface_rms"]["mean"]
        claims.check(sr[str(max(original_ks))] < noisy_o < sr[str(min(original_ks))],
                     "the original's reconstruction at its largest k beats the noise and at its "
                     "smallest loses the shape", **sr, noisy=noisy_o)
# the restated claims of the text: each number or word it prints, computed and checked here
claims.check(headline["explicit_better_normals"] > headline["rows"] / 2,
             "explicit smoothing at its oracle has a lower mean normal error than one implicit "
             "step at its oracle on most rows (against the original's 'usually performs worse')",
             rows=headline["explicit_better_normals"])
for mesh in creased:
    h = headline["meshes"][mesh]
    if h["guided_sharp"] is not None:
        claims.check(h["guided_sharp"]["over_normal_min"] > 1,
                     "at sigma >= 0.5 guided filtering's normal error over the crease faces is "
                     "larger than over all faces: the creases carry its largest errors",
                     mesh=mesh, **h["guided_sharp"])
for mesh in smooth_meshes:
    for r in (r for r in table if r["mesh"] == mesh):
        claims.check(all(r["taubin"]["volume_surface"]["mean"] > r[k]["volume_surface"]["mean"]
                         for k in ("explicit", "heat")),
                     "on the smooth mesh Taubin's filter at its surface oracle shrinks less than "
                     "explicit smoothing and the heat kernel at theirs", mesh=mesh,
                     direction=r["direction"], level=r["level"])
if headline["no_gain"]:
    claims.check(headline["no_gain_directions"] == ["normal"],
                 "the rows where a method's oracle does not lower the noisy surface RMS are "
                 "all under noise along the normals", no_gain=headline["no_gain"])
if original is not None:
    for r in original["rows"]:
        # a normal oracle that stopped on a plateau of random normals is a failed search
        r["implicit_normal_random"] = (r["implicit_normal_status"] == "plateau"
                                       and r["implicit_normal"]["normal"]["mean"]
                                       > 0.95 * r["noisy"]["normal"]["mean"])
    original["random_normal_rows"] = [r["alpha"] for r in original["rows"]
                                      if r["implicit_normal_random"]]
wall = time.perf_counter() - t_start

# %%
results.save(out_dir, {
    "table": table, "search": search, "gaps": gaps, "gaps_fitted": gaps_fitted,
    "gaps_below": gaps_below, "blind_worst_lowest": blind_worst_lowest,
    "blind_fitted_levels": fitted,
    "parameter_table": parameter_table, "headline": headline, "blind_within": blind_within,
    "targets": targets, "targets_met": targets_met, "targets_missed": targets_missed,
    "iso_met": iso_met, "iso_missed": iso_missed,
    "grid": grid_rows, "original": original,
    "fandisk": fandisk_rows, "levels": levels, "directions": directions, "seeds": seeds,
    "held_out": held_out, "methods": methods, "labels": labels, "short_labels": short_labels,
    "spaces": {k: [{"name": a.name, "grid": list(a.grid), "lo": a.lo,
                    "hi": a.hi if np.isfinite(a.hi) else None}
                   for a in tuning.SPACES[k]] for k in methods},
    "fixed": blind.FIXED, "rules": blind.BLIND_RULES, "plateau": tuning.PLATEAU,
    "sure_methods": [k for k in methods if k in blind.SURE_METHODS],
    "formula_methods": [k for k in methods if k not in blind.SURE_METHODS],
    "sure_kappa": {k: blind.SURE_KAPPA[k] for k in methods if k in blind.SURE_METHODS},
    "calibration": blind.CALIBRATION, "taubin_lambda": denoise.TAUBIN_LAMBDA,
    "plateau_percent": 100 * tuning.PLATEAU,
    "meshes": {short[n]: {"vertices": len(m.V), "faces": len(m.F), "lbar": truth[n].lbar,
                          "sharp_faces": int(sharp[n].sum())} for n, m in data.items()},
    "grid_level": grid_level, "claims": claims.summary(),
}, meshes=[m.record for m in data.values()], parameters=params)
stages = [tuned, evaluated, blinded] + ([otuned, oheld] if original is not None else [])
# machine-dependent: beside results.json, which stays byte-identical from run to run
timings = {"wall": wall, "sweep": sweep_seconds, "methods": timing,
           "cells": sum(st.seconds for st in stages),
           "computed": sum(st.computed for st in stages),
           "cached": sum(st.cached for st in stages), "repeat": 3}
# what the text gives of them: each method's order of magnitude (the power of ten nearest its
# median over the meshes) and the spread over the meshes
if timing:
    timings["orders"] = {k: int(round(math.log10(float(np.median(
        [timing[m][k] for m in timing]))))) for k in methods}
    timings["spread"] = {k: {"min": min(timing[m][k] for m in timing),
                             "max": max(timing[m][k] for m in timing)} for k in methods}
    timings["blind"] = blind_timing
    timings["blind_orders"] = {k: int(round(math.log10(float(np.median(
        [blind_timing[m][k] for m in blind_timing]))))) for k in methods}
# the CPU of each stage of the sweep's cells (the blind rule's on every held-out copy included)
timings["stages"] = {"search": tuned.seconds, "held_out": evaluated.seconds,
                     "blind": blinded.seconds}
results.write_json(f"{out_dir}/timings.json", {"timings": timings,
                                               "display": results.display(timings)})
