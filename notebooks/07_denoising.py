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
# # 7 · Denoising, measured
#
# The original's experiment (isotropic Gaussian noise of $\sigma = \alpha \cdot d$, $d$ the
# bounding-box diagonal, on the bunny, implicit smoothing with $\lambda = 5 \cdot 10^{-6}$,
# spectral reconstruction at $k = 5, 15, 30$), with every
# judgement made a number against the clean mesh: seven methods, four meshes with a known truth,
# five noise levels and five seeds; each method's parameter chosen twice, by an oracle that sees
# the truth and by the blind rule of `meshlap.denoise.blind_parameters`,
# $p = C \cdot \mathrm{scale} \cdot (\hat\sigma / \bar h)^b$.

# %% tags=["parameters"]
quick = False
out_dir = "../figures/07_denoising"
meshes = ["bunny", "procedural:box", "procedural:capped-cylinder", "armadillo"]
quick_meshes = ["procedural:box", "procedural:capped-cylinder"]
alphas = [0.001, 0.005, 0.01, 0.05, 0.1]
quick_alphas = [0.002, 0.01]
mesh_alphas = {"armadillo": [0.01]}  # one level and one seed on the 25k-vertex mesh (cost)
mesh_seeds = {"armadillo": [0]}
seeds = [0, 1, 2, 3, 4]
quick_seeds = [0, 1]
methods = ["implicit", "explicit", "taubin", "spectral", "heat", "sun2007", "bilateral"]
original_lam = 5e-6  # the original's λ on the bunny, for 1, 3 and 10 iterations
original_iterations = [1, 3, 10]
original_ks = [5, 15, 30]  # its spectral reconstruction, at original_alpha
original_alpha = 0.05
grid_alpha = 0.01  # the render grids' noise level
large_noise = 0.05  # from this α on, the text speaks of large noise
quick_grid_alpha = 0.01
sharp_angle = 30.0  # a clean edge sharper than this is a feature (box and cylinder edges: 90°)
creased = ["box", "capped-cylinder"]  # the meshes whose sharp edges are features, not sampling
fandisk = "smoothing/fandisk_ns"  # already noisy, no truth: by eye and by smoothness
quick_fandisk = None
basis_k = 120  # eigenpairs of each noisy mesh the spectral methods use (the blind k is clipped)
quick_basis_k = 40
workers = 2
cache_dir = "../build/eigenbasis-cache"
sweep_dir = "../build/sweep-cache/07_denoising"

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import time

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import NullFormatter
from meshlap import denoise, geometry, metrics, noise, operators, smoothing, spectral
from meshlap.report import figures, results, sweep

t_start = time.perf_counter()
if quick:
    meshes, alphas, seeds, fandisk = quick_meshes, quick_alphas, quick_seeds, quick_fandisk
    grid_alpha, basis_k = quick_grid_alpha, quick_basis_k
data = {m.name: m for m in experiments.load_meshes(meshes)}
labels = {"implicit": "implicit", "explicit": "explicit", "taubin": "Taubin",
          "spectral": "spectral cut-off", "heat": "heat kernel", "sun2007": "Sun et al.",
          "bilateral": "bilateral"}
short = {name: m.short_name for name, m in data.items()}

# %% [markdown]
# ## The sharp faces, and each noisy mesh's own eigenbasis
# The spectral methods filter in the eigenbasis of the mesh they are given, the noisy one, as a
# user without the truth must (and as the original did): one eigen-solve per noisy copy
# (mesh, α, seed), computed once in a sweep of its own and kept in the eigenbasis cache, where
# the spectral and heat-kernel cells of that copy read it. The clean mesh's basis, which a
# user does not have, is used only once below, to measure what it would be worth.

# %%
sharp = {name: metrics.sharp_faces(m.V, m.F, sharp_angle) for name, m in data.items()}


def noisy_copy(mesh, alpha, seed):
    return noise.add_gaussian_noise(data[mesh].V, data[mesh].F, alpha, seed=seed)


def own_basis(mesh, alpha, seed, Vn=None):
    """The noisy copy's first ``basis_k`` eigenpairs and its mass matrix (from the cache)."""
    Vn = noisy_copy(mesh, alpha, seed) if Vn is None else Vn
    F = data[mesh].F
    lam, Phi = spectral.eigenbasis(Vn, F, min(basis_k, len(Vn)), cache=cache_dir)
    return lam, Phi, operators.mass_matrix(Vn, F)


def basis_cell(*, mesh, alpha, seed):
    lam, Phi, _ = own_basis(mesh, alpha, seed)
    return {"k": int(len(lam)), "lam_max": float(lam[-1])}


{short[n]: (len(data[n].V), int(s.sum())) for n, s in sharp.items()}

# %% [markdown]
# ## The sweep
# One cell of the sweep: noise a mesh (α, seed), denoise it with the blind parameters, and on
# seed 0 also search the oracle's parameter (vertex RMS against the truth, log scale); the other
# seeds reuse seed 0's oracle parameters (the blind rule is measured on seed 0).
# `meshlap.report.sweep` runs the cells in processes and caches them under `build/`, so a rerun
# recomputes only what changed.

# %%
STRENGTH = {  # the one parameter the oracle searches, and its range around the blind value
    "implicit": ("lam", 1e-2, 1e2, False), "explicit": ("iterations", 1, 500, True),
    "taubin": ("iterations", 1, 200, True), "spectral": ("k", 3, denoise.K_MAX, True),
    "heat": ("t", 1e-2, 1e2, False), "sun2007": ("normal_iterations", 1, 100, True),
    "bilateral": ("normal_iterations", 1, 100, True),
}


def measure(P, m, Vn=None, *, distances=False):
    """The errors of ``P`` against the clean mesh ``m``."""
    angle = metrics.normal_angle_error(P, m.V, m.F)
    out = {"rms": metrics.vertex_rms(P, m.V), "normal": float(angle.mean()),
           "volume": metrics.volume_ratio(P, m.V, m.F)}
    if sharp[m.name].any():
        out["normal_sharp"] = float(angle[sharp[m.name]].mean())
        out["normal_flat"] = float(angle[~sharp[m.name]].mean())
    if distances:
        d = metrics.surface_distance(P, m.V, m.F, samples=20_000)
        out["hausdorff"], out["chamfer"] = d.hausdorff, d.chamfer
    return out


def cell(*, mesh, alpha, seed, method, given=None, search=False, distances=False):
    m = data[mesh]
    Vn = noisy_copy(mesh, alpha, seed)
    basis = own_basis(mesh, alpha, seed, Vn) if method in ("spectral", "heat") else None

    def run(p):
        return denoise.denoise(Vn, m.F, method, basis=basis, **p)

    blind = denoise.blind_parameters(Vn, m.F, method)
    if basis is not None:  # the blind k within the basis; the heat kernel uses all of it
        blind["k"] = len(basis[0]) if method == "heat" else min(blind["k"], len(basis[0]))
    sigma, h = denoise.noise_scale(Vn, m.F)
    out = {"blind_params": blind, "sigma_hat": sigma / geometry.bounding_box_diagonal(m.V) / alpha,
           "x_hat": sigma / h, "noisy": measure(Vn, m), "blind": measure(run(blind), m)}
    if search:
        key, lo, hi, integer = STRENGTH[method]
        if not integer:
            lo, hi = blind[key] * lo, blind[key] * hi
        else:
            hi = min(hi, len(basis[0])) if key == "k" else hi
        r = denoise.oracle_search(lambda p: metrics.vertex_rms(run({**blind, key: p}), m.V),
                                  lo, hi, points=4, rtol=0.25, integer=integer,
                                  max_evaluations=6)
        # the blind value is a candidate too: the oracle is the best of everything evaluated
        given = {**blind, key: r.best} if r.value < out["blind"]["rms"] else dict(blind)
        out["oracle_evaluations"] = r.evaluations
    if given is not None:
        out["oracle_params"] = given
        out["oracle"] = measure(run(given), m, distances=distances)
    return out


hashes = {name: m.record["sha256"] for name, m in data.items()}
# what a cell depends on besides its setting and mesh: the library, these functions, the ranges
version = "|".join([sweep.code_version(cell), sweep.code_version(measure),
                    sweep.code_version(own_basis), sweep.code_version(noisy_copy), repr(STRENGTH),
                    repr(sharp_angle), repr(seeds[0]), repr(basis_k)])
# Hausdorff and Chamfer (about a second each) only at the render grids' α, of the oracle's
# result (the grids' titles; the noisy mesh's are computed once there)
levels = {n: [a for a in alphas if a in mesh_alphas.get(short[n], alphas)] for n in data}
seeds_of = {n: [s for s in seeds if s in mesh_seeds.get(short[n], seeds)] for n in data}
t0 = time.perf_counter()
if {"spectral", "heat"} & set(methods):
    copies = [{"mesh": n, "alpha": a, "seed": s} for n in data for a in levels[n]
              for s in seeds_of[n]]
    stage0 = sweep.run(basis_cell, copies, cache=sweep_dir, meshes=hashes,
                       version="|".join([sweep.code_version(basis_cell),
                                         sweep.code_version(own_basis), repr(basis_k)]),
                       workers=workers, desc="noisy eigenbases")
first = [{"mesh": n, "alpha": a, "seed": seeds[0], "method": k, "search": True,
          "distances": a == grid_alpha} for n in data for a in levels[n] for k in methods]
stage1 = sweep.run(cell, first, cache=sweep_dir, meshes=hashes, version=version,
                   workers=workers, desc="oracle, seed 0")
oracle_params = {(s["mesh"], s["alpha"], s["method"]): r["oracle_params"]
                 for s, r in zip(first, stage1, strict=True)}


def replicate(*, mesh, alpha, seed, method, given):
    """Another seed at seed 0's oracle parameters (the blind rule is measured on seed 0)."""
    m = data[mesh]
    Vn = noisy_copy(mesh, alpha, seed)
    basis = own_basis(mesh, alpha, seed, Vn) if method in ("spectral", "heat") else None
    if method in ("explicit", "taubin"):  # the step is this mesh's own: λ_s is per mesh
        given = {**given, **{k: v for k, v in denoise.blind_parameters(Vn, m.F, method).items()
                             if k != "iterations"}}
    P = denoise.denoise(Vn, m.F, method, basis=basis, **given)
    return {"noisy": measure(Vn, m), "oracle": measure(P, m), "oracle_params": given}


rest = [{"mesh": n, "alpha": a, "seed": s, "method": k, "given": oracle_params[(n, a, k)]}
        for n in data for a in levels[n] for k in methods for s in seeds_of[n][1:]]
version2 = "|".join([version, sweep.code_version(replicate)])
stage2 = sweep.run(replicate, rest, cache=sweep_dir, meshes=hashes, version=version2,
                   workers=workers, desc="other seeds")
sweep_seconds = time.perf_counter() - t0
cells = {(s["mesh"], s["alpha"], s["method"], s["seed"]): r
         for s, r in zip(first + rest, list(stage1) + list(stage2), strict=True)}
len(cells), stage1.computed + stage2.computed, round(sweep_seconds, 1)

# %% [markdown]
# ## Tables: each method at its oracle and blind setting, at every noise level

# %%
def summary(name, alpha, method, which, key="rms"):
    got = [cells[(name, alpha, method, s)].get(which, {}) for s in seeds_of[name]]
    vals = [g[key] for g in got if key in g]
    return {"mean": float(np.mean(vals)), "lo": float(np.min(vals)), "hi": float(np.max(vals))}


table = []
for name in data:
    for a in levels[name]:
        row = {"mesh": short[name], "alpha": a,
               "noisy": summary(name, a, methods[0], "noisy"),
               "noisy_normal": summary(name, a, methods[0], "noisy", "normal")}
        for k in methods:
            row[k] = {w: summary(name, a, k, w) for w in ("oracle", "blind")}
            row[k]["normal"] = {w: summary(name, a, k, w, "normal") for w in ("oracle", "blind")}
            if short[name] in creased:
                row[k]["sharp"] = {w: summary(name, a, k, w, "normal_sharp")
                                   for w in ("oracle", "blind")}
            c0 = cells[(name, a, k, seeds[0])]
            row[k]["oracle_params"] = c0["oracle_params"]
            row[k]["blind_params"] = c0["blind_params"]
        # the best method at this level (oracle settings, mean over seeds)
        row["best"] = min(methods, key=lambda k, row=row: row[k]["oracle"]["mean"])
        row["best_blind"] = min(methods, key=lambda k, row=row: row[k]["blind"]["mean"])
        table.append(row)
# blind against oracle: the ratio of their vertex RMS on seed 0, per method
def gap(r, k):
    c = cells[(next(n for n in data if short[n] == r["mesh"]), r["alpha"], k, seeds[0])]
    return c["blind"]["rms"] / c["oracle"]["rms"]


gaps = {}
for k in methods:
    ratio = [gap(r, k) for r in table]
    gaps[k] = {"median": float(np.median(ratio)), "max": float(np.max(ratio)),
               "worst": table[int(np.argmax(ratio))]["mesh"],
               "worst_alpha": table[int(np.argmax(ratio))]["alpha"]}
gaps

# %% [markdown]
# ## Each metric against α: oracle (solid, band = the seeds' range) and blind (dashed, seed 0)

# %%
colors = dict(zip(methods, ["#1f77b4", "#7f7f7f", "#17becf", "#9467bd", "#e377c2",
                            "#d62728", "#2ca02c"], strict=True))
rows_plot = [("rms", "vertex RMS / diagonal"), ("normal", "mean normal error (°)")]
if any(short[n] in creased for n in data):
    rows_plot.append(("normal_sharp", "normal error at\nsharp edges (°)"))
creased_first = next((short[n] for n in data if short[n] in creased), None)
fig = Figure(figsize=(6.5, 1.3 * len(rows_plot) + 0.45))
axes = fig.subplots(len(rows_plot), len(data), squeeze=False)
for c, name in enumerate(data):
    for r, (key, ylabel) in enumerate(rows_plot):
        ax = axes[r, c]
        if key == "normal_sharp" and short[name] not in creased:
            ax.axis("off")
            continue
        xs = levels[name]
        noisy = [summary(name, a, methods[0], "noisy", key)["mean"] for a in xs]
        ax.plot(xs, noisy, color="k", lw=1.0, ls=":", label="noisy")
        for k in methods:
            o = [summary(name, a, k, "oracle", key) for a in xs]
            b = [summary(name, a, k, "blind", key)["mean"] for a in xs]
            ax.plot(xs, [v["mean"] for v in o], color=colors[k], lw=1.1, label=labels[k],
                    marker="o" if len(xs) == 1 else None, ms=2.5)
            ax.fill_between(xs, [v["lo"] for v in o], [v["hi"] for v in o],
                            color=colors[k], alpha=0.25, lw=0)
            ax.plot(xs, b, color=colors[k], lw=0.9, ls="--")
        ax.set_xscale("log")
        ax.set_yscale("log" if key == "rms" else "linear")
        ax.set_xticks(xs if len(xs) <= 3 else [a for a in xs if np.log10(a) % 1 == 0] or xs)
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.tick_params(labelsize=7)
        if r == 0:
            ax.set_title(short[name], fontsize=8)
        if c == 0 or (key == "normal_sharp" and short[name] == creased_first):
            ax.set_ylabel(ylabel, fontsize=7)
        if r == len(rows_plot) - 1 or (key == "normal" and short[name] not in creased):
            ax.set_xlabel("α", fontsize=7)
handles, names_ = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, names_, loc="lower center", ncol=8, fontsize=7, frameon=False,
           handlelength=1.5, columnspacing=0.9)
fig.subplots_adjust(left=0.1, right=0.99, top=0.94, bottom=0.14, wspace=0.45, hspace=0.35)
figures.save_figure(fig, f"{out_dir}/metrics_vs_alpha.png")
figures.show_in_notebook(f"{out_dir}/metrics_vs_alpha.png")

# %% [markdown]
# ## Render grids: the noisy mesh, then each method at its oracle setting (seed 0)

# %%
def denoised(name, alpha, method, which="oracle_params"):
    m = data[name]
    Vn = noisy_copy(name, alpha, seeds[0])
    p = cells[(name, alpha, method, seeds[0])][which]
    basis = own_basis(name, alpha, seeds[0], Vn) if method in ("spectral", "heat") else None
    extra = {"k": len(basis[0])} if method == "heat" else {}
    return Vn, denoise.denoise(Vn, m.F, method, basis=basis, **{**p, **extra})


views = {"bunny": "front", "box": (35, 25), "capped-cylinder": (30, 25), "armadillo": "back"}
grid_rows = {}
for name in data:
    m, items, titles = data[name], [], []
    Vn = None
    out_rows = {}
    for k in methods:
        Vn, P = denoised(name, grid_alpha, k)
        e = cells[(name, grid_alpha, k, seeds[0])]["oracle"]
        out_rows[k] = e
        items.append(dict(V=P, F=m.F, view=views.get(short[name], "iso")))
        titles.append(f"{labels[k]}\nRMS {results.format_number(e['rms'])}, "
                      f"{results.format_number(e['normal'])}°\n"
                      f"Hd {results.format_number(e['hausdorff'])}")
    e = dict(cells[(name, grid_alpha, methods[0], seeds[0])]["noisy"])
    d = metrics.surface_distance(Vn, m.V, m.F, samples=20_000)
    e["hausdorff"], e["chamfer"] = d.hausdorff, d.chamfer
    items.insert(0, dict(V=Vn, F=m.F, view=views.get(short[name], "iso")))
    titles.insert(0, f"noisy, α = {results.format_number(grid_alpha)}\n"
                     f"RMS {results.format_number(e['rms'])}, "
                     f"{results.format_number(e['normal'])}°\n"
                     f"Hd {results.format_number(e['hausdorff'])}")
    grid_rows[short[name]] = {"noisy": e, **out_rows}
    path = f"{out_dir}/grid_{short[name]}.png"
    figures.panel(items, ncols=4, titles=titles, size=(360, 360), fontsize=10, path=path)
    figures.show_in_notebook(path)

# %% [markdown]
# ## The original's settings on the bunny
# λ = 5e-6 for 1, 3 and 10 iterations at every α (the operator refreshed each step, as the
# original ran it, without volume preservation), and spectral reconstruction at k = 5, 15, 30
# at α = original_alpha in the noisy mesh's own basis (as the original computed it) and in the clean one.

# %%
original = None
bunny = next((n for n in data if short[n] == "bunny"), None)
if bunny is not None:
    m = data[bunny]
    original = {"implicit": [], "spectral": []}
    for a in alphas:
        Vn = noise.add_gaussian_noise(m.V, m.F, a, seed=seeds[0])
        row = {"alpha": a, "noisy": measure(Vn, m)}
        for i in original_iterations:
            P = smoothing.implicit(Vn, m.F, original_lam, i, preserve_volume=False)
            row[str(i)] = measure(P, m)
        original["implicit"].append(row)
    original["lam_over_h2"] = original_lam / float(
        geometry.vertex_mean_squared_edge_length(m.V, m.F).mean())
    Vn = noise.add_gaussian_noise(m.V, m.F, original_alpha, seed=seeds[0])
    own = own_basis(bunny, original_alpha, seeds[0], Vn)
    c_lam, c_Phi = spectral.eigenbasis(m.V, m.F, max(original_ks), cache=cache_dir)
    clean = (c_lam, c_Phi, operators.mass_matrix(m.V, m.F))
    for k in original_ks:
        original["spectral"].append({
            "k": k, "own": measure(denoise.denoise(Vn, m.F, "spectral", k=k, basis=own), m),
            "clean": measure(denoise.denoise(Vn, m.F, "spectral", k=k, basis=clean), m)})
original

# %% [markdown]
# ## fandisk_ns: already noisy, no truth
# Each method with its blind parameters; judged by eye and by the smoothness measures of
# section 5 (mean dihedral angle, volume) against the input.

# %%
fandisk_rows = None
if fandisk is not None:
    (fm,) = experiments.load_meshes([fandisk])
    f_lam, f_Phi = spectral.eigenbasis(fm.V, fm.F, basis_k, cache=cache_dir)
    f_basis = (f_lam, f_Phi, operators.mass_matrix(fm.V, fm.F))
    items = [dict(V=fm.V, F=fm.F, view="iso")]
    d0 = float(np.degrees(metrics.mean_dihedral_angle(fm.V, fm.F)))
    titles = [f"fandisk_ns (input)\ndihedral {d0:.2f}°"]
    fandisk_rows = {"input": {"dihedral_deg": d0, "sigma_hat": denoise.noise_scale(fm.V, fm.F)[0]
                              / geometry.bounding_box_diagonal(fm.V)}}
    for k in methods:
        fp = denoise.blind_parameters(fm.V, fm.F, k)
        if k in ("spectral", "heat"):
            fp["k"] = basis_k if k == "heat" else min(fp["k"], basis_k)
        P = denoise.denoise(fm.V, fm.F, k, basis=f_basis if k in ("spectral", "heat") else None,
                            **fp)
        meas = metrics.measures(fm.V, P, fm.F)
        fandisk_rows[k] = {"dihedral_deg": float(np.degrees(meas["dihedral"])),
                           "volume": meas["volume"], "displacement": meas["displacement"],
                           "params": fp}
        items.append(dict(V=P, F=fm.F, view="iso"))
        titles.append(f"{labels[k]}\ndihedral {fandisk_rows[k]['dihedral_deg']:.2f}°")
    figures.panel(items, ncols=4, titles=titles, size=(360, 360), fontsize=10,
                  path=f"{out_dir}/grid_fandisk.png")
    figures.show_in_notebook(f"{out_dir}/grid_fandisk.png")
fandisk_rows

# %% [markdown]
# ## Interactive: a noisy and a denoised mesh with the error field

# %%
from IPython.display import display
from meshlap.report.view import view

name = next(iter(data))
Vn, P = denoised(name, grid_alpha, "bilateral")
diagonal = geometry.bounding_box_diagonal(data[name].V)
err_noisy = np.linalg.norm(Vn - data[name].V, axis=1) / diagonal
err = np.linalg.norm(P - data[name].V, axis=1) / diagonal
top = float(err_noisy.max())
for X, e, what in ((Vn, err_noisy, f"noisy (α = {grid_alpha})"),
                   (P, err, "bilateral filter, oracle setting")):
    display(view(X, data[name].F, {"distance to the truth / diagonal": e}, cmap="magma",
                 clip=(0.0, top), title=f"{short[name]}, {what}"))

# %% [markdown]
# ## The numbers the conclusion quotes

# %%
def row_of(name, a):
    return next(r for r in table if r["mesh"] == short[name] and r["alpha"] == a)


headline = {"meshes": []}
for name in data:
    lv = levels[name]
    h = {"mesh": short[name], "smooth": short[name] not in creased}
    for tag, a in (("low", lv[0]), ("grid", grid_alpha), ("high", lv[-1])):
        r = row_of(name, a)
        lap = min(("implicit", "explicit", "taubin"), key=lambda k, r=r: r[k]["oracle"]["mean"])
        h[tag] = {"alpha": a, "best": labels[r["best"]], "best_rms": r[r["best"]]["oracle"]["mean"],
                  "noisy_rms": r["noisy"]["mean"], "laplacian": labels[lap],
                  "laplacian_rms": r[lap]["oracle"]["mean"],
                  "laplacian_over_best": r[lap]["oracle"]["mean"] / r[r["best"]]["oracle"]["mean"],
                  "best_over_noisy": r[r["best"]]["oracle"]["mean"] / r["noisy"]["mean"],
                  "noisy_normal": r["noisy_normal"]["mean"],
                  "best_normal": min(r[k]["normal"]["oracle"]["mean"] for k in methods),
                  "implicit_normal": r["implicit"]["normal"]["oracle"]["mean"],
                  "filter_rms": min(r[k]["oracle"]["mean"] for k in ("sun2007", "bilateral")),
                  "spectral_rms": min(r[k]["oracle"]["mean"] for k in ("spectral", "heat")),
                  "taubin_over_noisy": r["taubin"]["oracle"]["mean"] / r["noisy"]["mean"]}
        if short[name] in creased:
            f = min(("sun2007", "bilateral"), key=lambda k, r=r: r[k]["sharp"]["oracle"]["mean"])
            h[tag].update({"filter": labels[f], "filter_sharp": r[f]["sharp"]["oracle"]["mean"],
                           "implicit_sharp": r["implicit"]["sharp"]["oracle"]["mean"],
                           "sharp_ratio": r["implicit"]["sharp"]["oracle"]["mean"]
                           / r[f]["sharp"]["oracle"]["mean"]})
    headline["meshes"].append(h)
allgaps = [gap(r, k) for r in table for k in methods]
headline["gap_median"], headline["gap_max"] = float(np.median(allgaps)), float(np.max(allgaps))
headline["within_5_percent"] = 100.0 * float(np.mean(np.array(allgaps) <= 1.05))
headline["rms_floor"] = float(np.sqrt(2.0 / 3.0))  # the tangential share of isotropic noise
headline["taubin_min_over_noisy"] = min(r["taubin"]["oracle"]["mean"] / r["noisy"]["mean"]
                                        for r in table)
headline["spectral_low_over_noisy"] = max(
    r["spectral"]["oracle"]["mean"] / r["noisy"]["mean"] for r in table if r["alpha"] == alphas[0])
big = [r for r in table if r["alpha"] >= large_noise]
headline["large_noise_meshes"] = list(dict.fromkeys(r["mesh"] for r in big))
headline["large_noise_spectral_best"] = all(r["best"] in ("spectral", "heat") for r in big)
hi_rows = [r for r in table if r["alpha"] >= large_noise and r["mesh"] in creased]
if hi_rows:
    headline["filters_high_sharp"] = min(r[k]["sharp"]["oracle"]["mean"] for r in hi_rows
                                         for k in ("sun2007", "bilateral"))
    headline["implicit_high_sharp"] = max(r["implicit"]["sharp"]["oracle"]["mean"]
                                          for r in hi_rows)
if original is not None:
    r0, last = original["implicit"][0], str(original_iterations[-1])
    headline["original"] = {
        "lam_over_h2": original["lam_over_h2"], "alpha": r0["alpha"],
        "rms_ratio": {str(i): r0[str(i)]["rms"] / r0["noisy"]["rms"] for i in original_iterations},
        "normal": r0[last]["normal"], "noisy_normal": r0["noisy"]["normal"],
        "volume": r0[last]["volume"]}
headline

# %% [markdown]
# The claims the report's text makes, checked so the build fails if a rerun contradicts them.

# %%
wall = time.perf_counter() - t_start
for name in data:
    rows = [r for r in table if r["mesh"] == short[name]]
    for r in rows:
        # at every noise level some method at its oracle setting beats the noisy input
        assert r[r["best"]]["oracle"]["mean"] < r["noisy"]["mean"], (name, r["alpha"])
    if short[name] in creased:
        # at the smallest α both filters keep the sharp edges closer than implicit smoothing
        r = rows[0]
        for k in ("sun2007", "bilateral"):
            assert r[k]["sharp"]["oracle"]["mean"] < r["implicit"]["sharp"]["oracle"]["mean"], k
for r in table:  # Taubin at the stable step barely changes the noisy mesh at its best
    assert r["taubin"]["oracle"]["mean"] > 0.9 * r["noisy"]["mean"], r["mesh"]
# at every α >= large_noise a spectral low-pass in the noisy mesh's own eigenbasis is the best
assert not big or headline["large_noise_spectral_best"], [(r["mesh"], r["alpha"], r["best"]) for r in big]
# at the smallest α a cut-off within the basis loses more shape than it removes noise
assert headline["spectral_low_over_noisy"] > 1.0
for h in headline["meshes"]:  # on smooth shapes smoothing beats both filters at the grids' α
    if h["smooth"]:
        assert h["grid"]["laplacian_rms"] < h["grid"]["filter_rms"], h["mesh"]
if "filters_high_sharp" in headline:  # at large noise the filters lose the creases too
    assert headline["filters_high_sharp"] > headline["implicit_high_sharp"]
for k in methods:  # the oracle is never beaten by the blind rule on the seed it was searched on
    for name in data:
        for a in levels[name]:
            c = cells[(name, a, k, seeds[0])]
            assert c["oracle"]["rms"] <= c["blind"]["rms"] * (1 + 1e-9), (name, a, k)
if original is not None:
    # the original's λ for 10 steps over-smooths the bunny at the smallest noise: worse than the
    # noisy input in vertex RMS and in normals, and shrunk
    o = headline["original"]
    assert o["rms_ratio"][str(original_iterations[-1])] > 1 and o["normal"] > o["noisy_normal"]
    assert o["volume"] < 1

# %%
results.save(out_dir, {
    "table": table, "gaps": gaps, "headline": headline, "levels": {short[n]: v for n, v in levels.items()}, "grid": grid_rows, "original": original,
    "fandisk": fandisk_rows, "alphas": alphas, "seeds": seeds, "methods": methods,
    "labels": labels, "rules": {k: list(v) for k, v in denoise.BLIND_RULES.items()},
    "k_max": denoise.K_MAX,
    "sharp_faces": {short[n]: int(s.sum()) for n, s in sharp.items() if short[n] in creased},
    "cells": len(cells), "grid_alpha": grid_alpha, "basis_k": basis_k,
    "noisy_bases": len(copies) if {"spectral", "heat"} & set(methods) else 0,
}, meshes=[m.record for m in data.values()], parameters=params)
# the sweep's cells as computed (read from beside the cached results when they were cached)
stages = [stage1, stage2] + ([stage0] if {"spectral", "heat"} & set(methods) else [])
cells_seconds = sum(st.seconds for st in stages)
timings = {"wall": wall, "sweep": sweep_seconds, "cells": cells_seconds,
           "computed": sum(st.computed for st in stages)}
results.write_json(f"{out_dir}/timings.json", {"timings": timings,
                                               "display": results.display(timings)})
