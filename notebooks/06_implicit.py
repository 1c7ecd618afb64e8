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
# # 6 · Implicit Laplacian smoothing
#
# $(M - \lambda C)P' = MP$ (Desbrun et al. 1999) on the original's grid of λ and iteration
# counts, each λ also given as a multiple of the explicit stability limit $\lambda_s$ and of
# $\bar h^2$; then the operator refreshed against fixed, with and without volume preservation,
# free against fixed boundary, explicit against implicit at equal smoothing with the gains of
# every mode, and Taubin beside both.
#
# On your own mesh: `meshlap notebook notebooks/06_implicit.py -p 'meshes=[scan.ply]'` (results
# in `build/own/06_implicit/`). A closed mesh skips the boundary cells; the report's claims that
# do not hold on it are printed, not enforced.

# %% tags=["parameters"]
quick = False
strict_claims = False  # the report's own build sets True: a claim that fails stops it
out_dir = "../figures/06_implicit"
meshes = None  # None: the report's (report_meshes; quick_meshes when quick), or your files/names
report_meshes = ["smoothing/fandisk_ns", "smoothing/plane_ns"]
quick_meshes = ["procedural:sphere", "procedural:plane"]
quick_noise = 0.25  # σ / h̄ of the normal noise put on the quick meshes
lams = {"smoothing/fandisk_ns": [1.0, 1e-3, 1e-6], "smoothing/plane_ns": [1.0, 1e-4, 1e-8]}
lam_multiples = {"procedural:sphere": [3000.0, 3.0, 0.003],  # the original's λ / λ_s
                 "procedural:plane": [2e5, 20.0, 0.002]}
other_lam_multiples = [2866.0, 2.866, 0.002866]  # λ / λ_s on any other mesh (as on fandisk_ns)
iterations = [1, 3, 10]
views = {"fandisk_ns": ["iso", [150, 30]], "plane_ns": ["iso"],
         "sphere": ["front", [150, 30]], "plane": ["iso"]}
default_views = ["iso"]  # any other mesh
equal_time = 150.0  # diffusion time λ·iterations of the explicit/implicit/Taubin runs, in λ_s
explicit_step = 0.5  # λ / λ_s of the explicit run in that comparison
# Taubin's λ|μ pairs, in λ_s: his own ratio 0.5/−0.53, the pair `meshlap smooth` picks, and one
# with a pass band ten times lower (k_PB = 1/λ + 1/μ = 0.113, 0.0904 and 0.0198 / λ_s)
taubin_pairs = [[0.5, -0.53], [0.63, -0.6678], [0.5, -0.505]]
taubin_match_pairs = [300, 600, 1200, 2400, 4800, 9600]  # the first pair run on to these counts
gain_points = [0.2]  # where the gains are quoted, in y (λ_s times the eigenvalue)
noise_spectrum_max_vertices = 8000  # the noise's spectrum by a dense eigendecomposition up to here
feature_smoothing = 3.0  # h̄² of the implicit step that tells sharp edges from flat ones
sharp_angle = 20.0  # degrees on that smoothed copy: above, a sharp edge
flat_angle = 5.0  # below, a flat one

# %%
from meshlap.report import experiments
from meshlap.report.claims import Claims

params = experiments.parameters(globals())
own = meshes is not None
if not own:
    meshes = quick_meshes if quick else report_meshes
out_dir = experiments.output_dir(out_dir, own=own)
claims = Claims(strict=strict_claims)

# %%
import time
import warnings

import numpy as np
from meshlap import geometry, metrics, smoothing, spectral, topology
from meshlap.errors import DegenerateFaceWarning
from meshlap.report import figures, plots, results

data = experiments.load_meshes(meshes)
if quick and not own:  # the procedural shapes are clean: add seeded noise along the normals
    data = experiments.with_noise(data, quick_noise)


def views_of(m):
    return [tuple(v) if isinstance(v, list) else v for v in views.get(m.short_name, default_views)]


def lam_grid(m, lam_s):
    """The original's λ on the report's meshes; the same multiples of λ_s on any other."""
    if m.name in lams and not quick:
        return list(lams[m.name])
    return [lam_s * k for k in lam_multiples.get(m.name, other_lam_multiples)]


# %%
info, reference, features = {}, {}, {}
for m in data:
    lam_s = smoothing.stable_step(m.V, m.F, exact=True)
    h2 = float(geometry.vertex_mean_squared_edge_length(m.V, m.F).mean())
    reference[m.name] = experiments.smoothed_reference(m.V, m.F, smoothing_h2=feature_smoothing)
    features[m.name] = experiments.feature_edges(reference[m.name], m.F, sharp=sharp_angle,
                                                 flat=flat_angle)
    info[m.name] = {
        "name": m.name, "short": m.short_name, "vertices": len(m.V), "stable_step": lam_s,
        "h2": h2, "closed": bool(topology.boundary_edges(m.F).size == 0),
        "input": {**metrics.measures(m.V, m.V, m.F),
                  "features": experiments.feature_dihedrals(m.V, m.F, features[m.name])},
        "lams": [{"lam": lam, "over_stable": lam / lam_s, "over_h2": lam / h2,
                  **smoothing.implicit_solver(m.V, m.F, lam)} for lam in lam_grid(m, lam_s)],
    }
[(i["short"], [(r["over_h2"], r["solver"]) for r in i["lams"]]) for i in info.values()]

# %% [markdown]
# ## The original's grid: operator refreshed, no rescaling (as the original ran it)
# One run per λ up to the largest iteration count, every step measured. A run the flow
# collapses stops with `SmoothingError` at the step whose system became singular.

# %%
def size_key(m):
    return "volume" if info[m.name]["closed"] else "area"


def run(m, lam, n, **kw):
    """History of measures, snapshots at the grid's counts, the failing step (or None) and why:
    "singular" (the system) or "pinched" (faces collapsed to zero area, which a rescaling
    would blow up: `smoothing.implicit` stops there)."""
    hist, snaps = [], {}

    def record(i, P):
        hist.append(metrics.measures(m.V, P, m.F))
        if i in iterations or i == n:
            snaps[i] = P.copy()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegenerateFaceWarning)  # counted by the collapse
        try:
            smoothing.implicit(m.V, m.F, lam, n, callback=record, **kw)
            failed, why = None, None
        except smoothing.SmoothingError as err:
            failed = err.iteration
            why = "pinched" if "collapsed to zero area" in str(err) else "singular"
            for i in iterations:
                snaps.setdefault(i, err.last)
            snaps.setdefault(n, err.last)
    return {"hist": hist, "snaps": snaps, "failed": failed, "why": why}


def shown(P, m, view, **kw):
    """A panel item for a result: the mesh, or (a panel that would show nothing) a line of text
    when the flow has shrunk its area below 1e-4 of the input's."""
    ratio = geometry.face_areas(P, m.F).sum() / geometry.face_areas(m.V, m.F).sum()
    if ratio >= 1e-4:
        return dict(V=P, F=m.F, view=view, **kw)
    from matplotlib import font_manager
    from PIL import Image, ImageDraw, ImageFont

    img = Image.new("RGB", (420, 420), "white")
    # matplotlib's DejaVu Sans has × and superscripts: the number is printed as in the text
    text = f"collapsed:\narea {results.format_number(ratio)}\nof the input's"
    font = ImageFont.truetype(font_manager.findfont("DejaVu Sans"), 40)
    # 44 px: 8 pt when the six-column grid of the report prints this 420-px panel 2.8 cm wide
    ImageDraw.Draw(img).multiline_text((210, 210), text, fill=(40, 40, 40), anchor="mm",
                                       align="center", font=font)
    return np.asarray(img)


def lam_label(row):
    return (f"λ = {results.format_number(row['lam'])}\n"
            f"{results.format_number(row['over_stable'])} $\\lambda_s$ = "
            f"{results.format_number(row['over_h2'])} h̄²")


def state_label(r, i, *, short):
    """"3 it.", or for a run that became singular at step s, the step shown and s."""
    if r["failed"] is None or i < r["failed"]:
        return f"{i} it."
    # the panel shows the last finite step (the caption says so)
    return (f"singular at it. {r['failed']}" if short else
            f"singular at it. {r['failed']}: it. {r['failed'] - 1} shown")


runs = {}
for m in data:
    for row in info[m.name]["lams"]:
        r = runs[(m.name, row["lam"])] = run(m, row["lam"], iterations[-1], preserve_volume=False)
        row["original"] = {"failed_at": r["failed"],
                           "after": {str(i): r["hist"][i - 1] for i in iterations
                                     if i <= len(r["hist"])}}

side_by_side = []
for m in data:
    for k, view in enumerate(views_of(m)):
        items, titles, short = [], [], []
        for row in info[m.name]["lams"]:
            r = runs[(m.name, row["lam"])]
            for i in iterations:
                items.append(shown(r["snaps"][i], m, view))
                titles.append(f"{lam_label(row)}\n{state_label(r, i, short=False)}")
                # three short lines, to fit a panel of the six-column grid at 7 pt
                short.append(f"λ = {results.format_number(row['lam'])}\n"
                             f"{results.format_number(row['over_h2'])} h̄²\n"
                             + state_label(r, i, short=True))
        path = f"{out_dir}/grid_{m.short_name}_{k}.png"
        figures.panel(items, ncols=len(iterations), titles=titles, size=(420, 420), fontsize=10,
                      path=path)
        figures.show_in_notebook(path)
        if k == 0:
            side_by_side.append((items, short))
# The report's figure: both meshes in one grid at one print scale (the per-mesh grids above,
# with their longer titles and second views, stay in the notebook and the HTML edition).
figures.side_by_side(side_by_side, f"{out_dir}/grid.png", ncols=len(iterations),
                     names=[m.short_name for m in data])

plots.measure_curves([{"title": m.short_name, "runs": [
    {"label": f"{results.format_number(row['over_h2'])} h̄²",
     "history": runs[(m.name, row["lam"])]["hist"]} for row in info[m.name]["lams"]]}
    for m in data], f"{out_dir}/curves.png", logx=False, legend_title="λ")

# %% [markdown]
# ## The input and the smoothed meshes, to turn and zoom
# Each mesh before and after 10 steps of the grid's middle λ: the closed one with the operator
# refreshed and no rescaling, as above; the open one with its boundary fixed, since a free
# boundary contracts (measured below). The menu at the top left switches the field: the
# displacement from the input in units of $\bar h$, and the mean curvature
# $H = \tfrac12\|Lx\|$ on a log scale (boundary vertices grey: there it is an artefact of the
# cut one-ring). Each view's colour range is its own central 98 %: read the values on the
# colour bar.

# %%
from IPython.display import display  # noqa: E402
from meshlap.report.view import smoothing_views  # noqa: E402

for m in data:
    row = info[m.name]["lams"][1]
    if info[m.name]["closed"]:
        r, how = runs[(m.name, row["lam"])], "operator refreshed, no rescaling"
    else:  # a free boundary contracts (below): the open mesh is shown with its boundary fixed
        r, how = run(m, row["lam"], iterations[-1],
                     fixed=topology.boundary_vertices(m.F, len(m.V))), "boundary fixed"
    if r["failed"] is not None:
        print(f"{m.short_name}: the middle λ's run became singular at step {r['failed']}; "
              "its last finite step is shown")
    P = r["snaps"][iterations[-1]]
    cameras = list(dict.fromkeys([views_of(m)[0], "front", "top"]))
    for v in smoothing_views(m.V, P, m.F, h=np.sqrt(info[m.name]["h2"]), views=cameras,
                             title=m.short_name,
                             after=f"{iterations[-1]} implicit steps, "
                                   f"λ = {results.format_number(row['over_h2'])} h̄², {how}"):
        display(v)

# %% [markdown]
# ## Refreshed against fixed operator, with and without volume preservation
# The four combinations for every λ, after the largest iteration count. Beside the measures:
# how far the size is from the input's, $|V/V_0 - 1|$ (the digits the preservation keeps); the
# mean dihedral angle of the sharp and of the flat edges (told apart on a smoothed copy of the
# input); and what the rescaling changed in the *shape*: the mean distance, in $\bar h$, from the
# kept result to the best similarity transform (scale, rotation, translation) of the free one.
# For the fixed operator that distance is 0 by construction: $(M - \lambda C)\mathbf 1 = M\mathbf
# 1$ and the step is linear, so it commutes with translation and scaling. For the refreshed
# operator it need not be: λ is a length², so rescaling changes the next steps.

# %%
def similarity_distance(A, B, h):
    """Mean distance from B to the best s R A + t (Umeyama 1991), over h."""
    a, b = A - A.mean(axis=0), B - B.mean(axis=0)
    U, S, Wt = np.linalg.svd(b.T @ a)
    d = np.sign(np.linalg.det(U @ Wt))
    D = np.diag([1.0, 1.0, d])
    R = U @ D @ Wt
    s = float(np.trace(np.diag(S) @ D) / np.sum(a * a)) if np.sum(a * a) > 0 else 0.0
    return float(np.linalg.norm(s * a @ R.T - b, axis=1).mean() / h)


variants = []
for m in data:
    h = np.sqrt(info[m.name]["h2"])
    for row in info[m.name]["lams"]:
        out = {"name": m.name, "lam": row["lam"], "over_h2": row["over_h2"]}
        ends = {}
        for upd in (True, False):
            for keep in (False, True):
                key = f"{'refreshed' if upd else 'fixed'}_{'kept' if keep else 'free'}"
                r = run(m, row["lam"], iterations[-1], update=upd, preserve_volume=keep)
                end = r["snaps"][iterations[-1]]
                ends[key] = end if r["failed"] is None else None
                last = r["hist"][-1] if r["hist"] else {}
                out[key] = {"failed_at": r["failed"], "failed_why": r["why"], **last}
                if last:
                    out[key]["size_error"] = abs(last[size_key(m)] - 1.0)
                    # shrunk to round-off: its dihedral angle is noise, not shape
                    out[key]["collapsed"] = bool(last[size_key(m)] < 1e-6)
                    out[key]["features"] = experiments.feature_dihedrals(end, m.F,
                                                                         features[m.name])
        for op in ("refreshed", "fixed"):
            kept, free = ends[f"{op}_kept"], ends[f"{op}_free"]
            # a collapsed result (size 1e-28 of the input's) has no shape left to compare
            ok = (kept is not None and free is not None
                  and out[f"{op}_free"].get(size_key(m), 0.0) > 1e-6)
            out[f"{op}_rescaling_shape_change"] = similarity_distance(free, kept, h) if ok else None
        variants.append(out)
variants

# %% [markdown]
# ## Free against fixed boundary (open meshes)
# With fixed vertices on an open mesh nothing is rescaled (the fixed boundary holds the
# scale; `smoothing.implicit`'s docstring). The figure shows the middle λ's two runs from
# above, with the faces folded over (normal turned by more than 90° from the smoothed copy's)
# in red: on a plane the fold-overs lie flat and shading cannot show them.

# %%
boundary_rows, folds, bnd_titles, fold_titles = [], [], [], []


def fold_panels(m, P, title, view):
    """The result from above with its edges (a fold-over shows as crossing edges), and its
    folded faces in red drawn on the input (on the result they lie flat under their
    neighbours); the per cent folded."""
    flipped = geometry.flipped_faces(reference[m.name], P, m.F)
    colors = np.where(flipped[:, None], [0.85, 0.1, 0.1], [0.82, 0.82, 0.82])
    folds.append((shown(P, m, view, wireframe=True),
                  dict(V=m.V, F=m.F, view=view, colors=colors, light="none")))
    percent = 100.0 * float(flipped.mean())
    bnd_titles.append(title)
    fold_titles.append(f"folded (red), on the input\n{results.format_number(percent)} %")
    return percent


for m in data:
    if info[m.name]["closed"]:
        print(f"{m.short_name}: closed, no boundary to free or fix (that comparison is skipped)")
        continue
    bnd = topology.boundary_vertices(m.F, len(m.V))
    top_view = figures.view_towards(m.V, m.F, m.V[bnd])
    for row in info[m.name]["lams"]:
        out = {"name": m.name, "lam": row["lam"], "over_h2": row["over_h2"]}
        for label, fix in (("free", None), ("fixed", bnd)):
            r = run(m, row["lam"], iterations[-1], fixed=fix)
            P = r["snaps"][iterations[-1]]
            out[label] = {"failed_at": r["failed"], "failed_why": r["why"],
                          **(r["hist"][-1] if r["hist"] else {}),
                          "folded_percent": 100.0 * float(
                              geometry.flipped_faces(reference[m.name], P, m.F).mean())}
            if row is info[m.name]["lams"][1] and label == "fixed":
                out[label]["folded_percent"] = fold_panels(
                    m, P, f"fixed boundary\n{iterations[-1]} it.", top_view)
        if row is info[m.name]["lams"][1]:
            # the free boundary as the original ran it (no rescaling): contracting, then
            # collapsed; the rescaled run stops where it pinches faces (above)
            plain = runs[(m.name, row["lam"])]
            out["free_unrescaled"] = {}
            for i in iterations[1:]:
                if plain["failed"] is None or i < plain["failed"]:
                    P = plain["snaps"][i]
                    out["free_unrescaled"][str(i)] = {
                        **plain["hist"][i - 1],
                        "folded_percent": fold_panels(
                            m, P, f"free boundary, not rescaled\n{i} it.", top_view)}
            # the fixed boundary last, on the right
            folds.append(folds.pop(0))
            bnd_titles.append(bnd_titles.pop(0))
            fold_titles.append(fold_titles.pop(0))
        boundary_rows.append(out)
if folds:
    bnd_items = [f[0] for f in folds] + [f[1] for f in folds]
    figures.panel(bnd_items, titles=bnd_titles + fold_titles, size=(420, 420), fontsize=10,
                  path=f"{out_dir}/boundary.png", ncols=len(folds))
    figures.show_in_notebook(f"{out_dir}/boundary.png")
boundary_rows

# %% [markdown]
# ## Explicit against implicit at equal smoothing, Taubin beside both
# Equal diffusion time $T = \lambda \cdot$ iterations: explicit at half its stable step, implicit
# in one step of $T$ and in ten of $T/10$, with the input's operator (the linear flow, where
# every step multiplies the mode $-C\varphi = \mu M\varphi$ by a number) and refreshed;
# Taubin's λ|μ pairs at the same count. CPU times (of this process, its threads included) go to `timings.json`.

# %%
def taubin_label(pair):
    """"Taubin 0.63|−0.6678": four digits, so that 1/a + 1/b of the label is the pass band."""
    return (f"Taubin {results.format_number(pair[0], sig=4)}|"
            f"{results.format_number(pair[1], sig=4)}")


class _Matched(Exception):
    pass


equal_rows, eq_items, eq_titles, timings = [], [], [], {}
for m in data:
    lam_s = info[m.name]["stable_step"]
    n_exp = int(round(equal_time / explicit_step))
    T = equal_time * lam_s
    settings = {
        "explicit": lambda m=m, lam_s=lam_s, n=n_exp: smoothing.explicit(
            m.V, m.F, explicit_step * lam_s, n, update=False),
        "implicit, 1 step": lambda m=m, T=T: smoothing.implicit(
            m.V, m.F, T, 1, update=False, preserve_volume=False),
        "implicit, 10 steps": lambda m=m, T=T: smoothing.implicit(
            m.V, m.F, T / 10, 10, update=False, preserve_volume=False),
        "implicit, 10 refreshed": lambda m=m, T=T: smoothing.implicit(
            m.V, m.F, T / 10, 10, preserve_volume=False),
        **{taubin_label(p): lambda m=m, lam_s=lam_s, n=n_exp, p=p: smoothing.taubin(
            m.V, m.F, p[0] * lam_s, p[1] * lam_s, n, update=False) for p in taubin_pairs},
    }
    row = {"name": m.name, "T_over_stable": equal_time, "T_over_h2": T / info[m.name]["h2"],
           "explicit_iterations": n_exp, "taubin_steps": 2 * n_exp}  # a pair is two steps
    results_P = {}
    for label, fn in settings.items():
        t0 = time.process_time()
        P = fn()
        timings[f"{m.short_name}: {label}"] = time.process_time() - t0
        results_P[label] = P
        row[label] = {**metrics.measures(m.V, P, m.F),
                      "features": experiments.feature_dihedrals(P, m.F, features[m.name])}
    h = np.sqrt(info[m.name]["h2"])
    for label, P in results_P.items():  # how far each lands from the explicit result
        row[label]["from_explicit"] = float(
            np.linalg.norm(P - results_P["explicit"], axis=1).mean() / h)
        row[label]["dihedral_over_explicit"] = row[label]["dihedral"] / row["explicit"]["dihedral"]
    # Taubin at equal strength, not equal count: the first pair (operator held, as above) run on
    # until its flat edges' mean dihedral angle is down to the explicit run's, checked at
    # doubling pair counts.
    target = row["explicit"]["features"]["flat"]
    a, b = taubin_pairs[0]
    seen = {}

    def check(i, P, m=m, target=target, seen=seen):
        if i in taubin_match_pairs:
            f = experiments.feature_dihedrals(P, m.F, features[m.name])
            seen.update(pairs=i, flat=f["flat"], P=P.copy(), features=f)
            if f["flat"] <= target:
                raise _Matched
    try:
        smoothing.taubin(m.V, m.F, a * lam_s, b * lam_s, taubin_match_pairs[-1], update=False,
                         callback=check)
        matched = None
    except _Matched:
        matched = {"pairs": seen["pairs"], **metrics.measures(m.V, seen["P"], m.F),
                   "features": seen["features"]}
    row["taubin_matched"] = {"label": taubin_label(taubin_pairs[0]), "target_flat": target,
                             "max_pairs": taubin_match_pairs[-1], "matched": matched,
                             "flat_at_max": None if matched else seen["flat"]}
    equal_rows.append(row)
    if m is data[0]:
        v = views_of(m)[0]
        shown_labels = [k for k in results_P if not k.startswith("Taubin")] + [
            taubin_label(taubin_pairs[0])]
        eq_items = [dict(V=m.V, F=m.F, view=v)] + [dict(V=results_P[k], F=m.F, view=v)
                                                   for k in shown_labels]
        eq_titles = [f"{m.short_name}\ninput"] + [f"{m.short_name}\n{k}" for k in shown_labels]
figures.panel(eq_items, titles=eq_titles, size=(420, 420), fontsize=10, ncols=3,
              path=f"{out_dir}/equal_smoothing.png")
figures.show_in_notebook(f"{out_dir}/equal_smoothing.png")
results.write_json(f"{out_dir}/timings.json", {"timings": timings,
                                               "display": results.display(timings)})
equal_rows

# %% [markdown]
# ## The gain of every mode
# With the operator held, each method multiplies the mode of eigenvalue μ by a number, a
# function of $y = \lambda_s\mu \in [0, 2]$ alone: explicit $(1 - y/2)^{300}$, implicit
# $1/(1 + 150y)$ in one step and $(1 + 15y)^{-10}$ in ten, the heat flow they all approximate
# $e^{-150y}$, Taubin $((1 - a y)(1 - b y))^{300}$ for the pair $a|b$ (in units of $\lambda_s$).
# Where the mesh's modes lie on that axis is counted by inertia: the share of the spectrum
# below $y$ is `eigenvalue_count(V, F, y/λs) / n`.

# %%
y = np.geomspace(1e-4, 2.0, 2000)  # log-spaced: the pass bands lie at y ~ 0.01-0.1
n_exp = int(round(equal_time / explicit_step))
gains = {"explicit": (1 - explicit_step * y) ** n_exp,
         "implicit, 1 step": 1.0 / (1 + equal_time * y),
         "implicit, 10 steps": (1 + equal_time * y / 10) ** -10.0,
         "heat flow": np.exp(-equal_time * y)}
for p in taubin_pairs:
    gains[taubin_label(p)] = ((1 - p[0] * y) * (1 - p[1] * y)) ** n_exp
# every explicit factor lies in [0, 1] here, and (1 − x/2)^n ≤ e^(−nx/2) ≤ (1 + T y / 10)^−10
# ≤ 1 / (1 + T y): backward Euler damps every mode less than forward Euler at equal T
order = ["explicit", "heat flow", "implicit, 10 steps", "implicit, 1 step"]
ordered = all(np.all(gains[a] <= gains[b] * (1 + 1e-12))
              for a, b in zip(order, order[1:], strict=False))
# the constants of the gains as the text writes them: (1 − a y)^n, (1 + b y)^−10, 1/(1 + t y)
gain_constants = {"a": explicit_step, "n": n_exp, "b": equal_time / 10, "t": equal_time}
pass_band = [{"pair": p, "y_pass_band": 1 / p[0] + 1 / p[1],
              # one pair's gain 1 + linear·y − quadratic·y²
              "linear": -(p[0] + p[1]), "quadratic": -p[0] * p[1],
              "gain_per_pair_max": float(((1 - p[0] * y) * (1 - p[1] * y)).max()),
              **{f"gain_{g}": float(((1 - p[0] * g) * (1 - p[1] * g)) ** n_exp)
                 for g in gain_points},
              **{f"gain_per_pair_{g}": float((1 - p[0] * g) * (1 - p[1] * g))
                 for g in gain_points}}
             for p in taubin_pairs]
at_points = {k: {str(g): float(np.interp(g, y, v)) for g in gain_points} for k, v in gains.items()}
spectrum = []
marks = sorted({0.02, 0.05, 0.1, 0.2, 0.5, 1.0, *gain_points,
                *(round(b["y_pass_band"], 4) for b in pass_band)})
for m in data:
    lam_s = info[m.name]["stable_step"]
    below = {}
    for g in marks:
        try:
            below[str(g)] = spectral.eigenvalue_count(m.V, m.F, g / lam_s) / len(m.V)
        except ValueError:  # g/λs on an eigenvalue (or a vertex without area)
            below[str(g)] = None
    spectrum.append({"name": m.name, "share_below": below,
                     "in_pass_band": [below[str(round(b["y_pass_band"], 4))] for b in pass_band]})

# Where the noise's M-energy lies on the same axis: a share of the modes is not a share of the
# noise. The full eigendecomposition (dense, M^-½(−C)M^-½) of each mesh up to
# `noise_spectrum_max_vertices`; the noise is the input minus its smoothed reference (a high-pass
# by construction: the reference keeps the modes below y ≈ λs/(3 h̄²) half), and on an open mesh
# also the signed distance to its best-fit plane (the noise itself when the truth is a plane).
import scipy.linalg  # noqa: E402
from meshlap import operators  # noqa: E402


def plane_offsets(P):
    X = P - P.mean(axis=0)
    return (X @ np.linalg.svd(X, full_matrices=False)[2][-1])[:, None]


noise = []
for m in data:
    if len(m.V) > noise_spectrum_max_vertices:
        print(f"{m.short_name}: {len(m.V)} vertices, over noise_spectrum_max_vertices: skipped")
        noise.append(None)
        continue
    lam_s = info[m.name]["stable_step"]
    C, M = operators.laplace_beltrami(m.V, m.F)
    root = np.sqrt(M.diagonal())
    mu, U = scipy.linalg.eigh((-C).toarray() / root[:, None] / root[None, :])
    yk = lam_s * np.clip(mu, 0.0, None)
    fields = {"reference": m.V - reference[m.name]}
    if not info[m.name]["closed"]:
        fields["plane"] = plane_offsets(m.V)
    row = {"name": m.name, "modes": len(mu), "y_max": float(yk.max())}
    for key, f in fields.items():
        energy = np.sum((U.T @ (root[:, None] * f)) ** 2, axis=1)  # (φ_k^T M f)², all columns
        total = float(energy.sum())
        kept = {}
        for label, fn in (("explicit", lambda y: (1 - explicit_step * y) ** n_exp),
                          ("implicit, 1 step", lambda y: 1.0 / (1 + equal_time * y)),
                          ("implicit, 10 steps", lambda y: (1 + equal_time * y / 10) ** -10.0),
                          *((taubin_label(p), lambda y, p=p: ((1 - p[0] * y) * (1 - p[1] * y))
                             ** n_exp) for p in taubin_pairs)):
            kept[label] = float(np.sum(fn(yk) ** 2 * energy) / total)  # M-energy left
        row[key] = {"share_below": {str(g): float(energy[yk < g].sum() / total) for g in marks},
                    "in_pass_band": [float(energy[yk < b["y_pass_band"]].sum() / total)
                                     for b in pass_band],
                    "kept": kept,
                    "curve": [[float(g), float(energy[yk < g].sum() / total)]
                              for g in np.geomspace(1e-3, 2.0, 60)]}
    noise.append(row)

from matplotlib.figure import Figure  # noqa: E402

fig = Figure(figsize=(6.3, 3.0))
ax, ax2 = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.6, 1.0]})
styles = {"explicit": ("C0", "-"), "heat flow": ("0.3", ":"), "implicit, 1 step": ("C1", "-"),
          "implicit, 10 steps": ("C2", "-")}
for k, (label, g) in enumerate(gains.items()):
    color, ls = styles.get(label, (f"C{3 + k - len(styles)}", "--"))
    ax.semilogy(y, np.maximum(g, 1e-30), color=color, ls=ls, lw=1.2, label=label)
ax.set_ylim(1e-20, 5.0)
ax.set_xscale("log")
ax.set_xlabel(r"$y = \lambda_s \mu$", fontsize=8)
ax.set_ylabel(f"gain after equal time {results.format_number(equal_time)} $\\lambda_s$", fontsize=8)
ax.legend(fontsize=7, frameon=False, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.28))
for k, (m, s) in enumerate(zip(data, spectrum, strict=True)):
    known = [(float(g), share) for g, share in s["share_below"].items() if share is not None]
    ax2.plot(*zip(*known, strict=True), marker="o", ms=3, lw=1.2, color=f"C{k}",
             label=f"{m.short_name}: modes")
    if noise[k] is not None:  # the noise's M-energy, dashed (the plane's own offsets dotted)
        for key, ls in (("reference", "--"), ("plane", ":")):
            if key in noise[k]:
                ax2.plot(*zip(*noise[k][key]["curve"], strict=True), color=f"C{k}", ls=ls, lw=1.2,
                         label=f"{m.short_name}: noise" + (", plane offsets" if key == "plane"
                                                           else ""))
ax2.set_xscale("log")
ax2.set_xlabel(r"$y = \lambda_s \mu$", fontsize=8)
ax2.set_ylabel("share below y", fontsize=8)
ax2.legend(fontsize=7, frameon=False, loc="upper center", bbox_to_anchor=(0.5, -0.28), ncol=1)
for a in (ax, ax2):
    a.tick_params(labelsize=8)
fig.tight_layout()
figures.save_figure(fig, f"{out_dir}/gains.png")
pass_band, spectrum, [None if r is None else {k: v for k, v in r.items() if k != "curve"}
                      for r in noise]

# %% [markdown]
# The report's sentences that rest on these numbers, checked: on the report's own build a claim
# that fails stops it; on other meshes it is printed and recorded under "claims".

# %%
for m in data:
    rows = info[m.name]["lams"]
    big, small = rows[0], rows[-1]
    claims.check(big["original"]["failed_at"] is not None,
                 "the original's largest λ collapses the refreshed, unrescaled flow until the "
                 "system is singular", mesh=m.name, failed_at=big["original"]["failed_at"])
    claims.check(small["original"]["after"][str(iterations[-1])]["displacement"] < 0.1,
                 "the smallest λ does almost nothing in 10 steps", mesh=m.name)
    assert all(r["solver"] == ("cg" if r["kappa"] <= smoothing.CG_KAPPA_MAX else "direct")
               for r in rows)  # the rule the text states is the rule the code applies
for m in data:  # the middle λ, refreshed and not rescaled: smoother, and smaller at every step
    after = info[m.name]["lams"][1]["original"]["after"]
    if info[m.name]["closed"]:
        first, end = after[str(iterations[0])], after[str(iterations[-1])]
        volumes = [1.0] + [h["volume"] for h in
                           runs[(m.name, info[m.name]["lams"][1]["lam"])]["hist"]]
        claims.check(end["dihedral"] < first["dihedral"] < info[m.name]["input"]["dihedral"]
                     and all(b < a for a, b in zip(volumes, volumes[1:], strict=False)),
                     "at the middle λ the refreshed flow smooths the closed mesh and shrinks it "
                     "at every step", mesh=m.name)
for v in variants:
    for key in ("fixed_free", "fixed_kept"):
        claims.check(v[key]["failed_at"] is None, "the fixed operator never meets a singular "
                     "system", mesh=v["name"], lam=v["lam"])
    claims.check(v["fixed_kept"]["size_error"] < 1e-12,
                 "with the fixed operator the rescaling keeps the size to round-off",
                 mesh=v["name"], error=v["fixed_kept"]["size_error"])
    if v["fixed_rescaling_shape_change"] is not None:  # the commutation, in floating point
        assert v["fixed_rescaling_shape_change"] < 1e-6, v
closed = [v for v in variants if info[v["name"]]["closed"]]
opened = [v for v in variants if not info[v["name"]]["closed"]]
kept_errors = [v[k]["size_error"] for v in variants for k in ("refreshed_kept", "fixed_kept")
               if v[k]["failed_at"] is None]
claims.check(max(kept_errors) < 1e-12, "every rescaled run that completes keeps the size to "
             "round-off", largest=max(kept_errors))
if closed:
    big, mid = closed[0], closed[1]  # the original's largest and middle λ on the closed mesh
    claims.check(quick or big["refreshed_free"]["failed_why"] == "singular"
                 and big["refreshed_kept"]["failed_why"] == "pinched"
                 and big["refreshed_kept"]["failed_at"] < big["refreshed_free"]["failed_at"],
                 "at the largest λ the refreshed flow collapses to a singular system without "
                 "rescaling, and with it pinches faces to zero area sooner", mesh=big["name"],
                 free=big["refreshed_free"]["failed_at"], kept=big["refreshed_kept"]["failed_at"])
    claims.check(big["fixed_free"]["volume"] < 1e-2,
                 "the fixed operator without rescaling still collapses the closed mesh at the "
                 "largest λ", volume=big["fixed_free"]["volume"])
    claims.check(mid["refreshed_free"]["volume"] < 1 and mid["refreshed_kept"]["size_error"] < 1e-9
                 and max(mid[k]["dihedral"] for k in ("refreshed_free", "refreshed_kept",
                                                      "fixed_free", "fixed_kept"))
                 < 1.2 * min(mid[k]["dihedral"] for k in ("refreshed_free", "refreshed_kept",
                                                          "fixed_free", "fixed_kept")),
                 "at the middle λ the four variants agree closely on the closed mesh and the "
                 "rescaling removes the shrinkage", mesh=mid["name"])
    if mid["refreshed_rescaling_shape_change"] is not None and not quick:
        f_in = info[mid["name"]]["input"]["features"]
        kept, free = mid["refreshed_kept"]["features"], mid["refreshed_free"]["features"]
        claims.check(mid["refreshed_rescaling_shape_change"] < 0.1
                     and f_in["sharp"] is not None and max(kept["sharp"], free["sharp"])
                     < 0.5 * f_in["sharp"] and abs(kept["sharp"] / free["sharp"] - 1) < 0.1,
                     "rescaling changes the refreshed flow's shape by a small fraction of an "
                     "edge; the creases are rounded off with and without it",
                     mesh=mid["name"], shape_change=mid["refreshed_rescaling_shape_change"],
                     sharp=[f_in["sharp"], free["sharp"], kept["sharp"]])
if opened and not quick:
    mid = opened[1]
    claims.check(mid["refreshed_free"]["area"] < 1e-3
                 and mid["refreshed_kept"]["failed_why"] == "pinched"
                 and max(mid["fixed_free"]["dihedral"], mid["fixed_kept"]["dihedral"]) < 0.01,
                 "on the plane the middle λ collapses the refreshed flow (pinched with the area "
                 "kept), while the fixed operator smooths it flat", mesh=mid["name"])
for b in boundary_rows:
    claims.check(b["fixed"]["failed_at"] is None, "a fixed boundary never lets the open mesh "
                 "collapse", mesh=b["name"], lam=b["lam"])
mid_boundary = [b for b in boundary_rows if b["lam"] == info[b["name"]]["lams"][1]["lam"]]
for b in mid_boundary:
    plain = b["free_unrescaled"].get(str(iterations[-1]))
    claims.check(plain is not None and plain["folded_percent"] > 1
                 and b["fixed"]["folded_percent"] == 0,
                 "at the middle λ a free boundary (not rescaled) folds the plane over, a fixed "
                 "one folds nothing", mesh=b["name"],
                 folded=[None if plain is None else plain["folded_percent"],
                         b["fixed"]["folded_percent"]])
    if not quick:
        claims.check(b["free"]["failed_why"] == "pinched",
                     "at the middle λ the free boundary's rescaled run stops, faces pinched",
                     mesh=b["name"], failed_at=b["free"]["failed_at"])
claims.check(ordered, "at equal time every mode is damped most by explicit, then the heat flow, "
             "ten implicit steps and one")
for row in equal_rows:
    exp, one, ten = row["explicit"], row["implicit, 1 step"], row["implicit, 10 steps"]
    size = "volume" if "volume" in exp else "area"
    claims.check(ten["from_explicit"] < one["from_explicit"],
                 "ten implicit steps land closer to the explicit result than one",
                 mesh=row["name"], ten=ten["from_explicit"], one=one["from_explicit"])
    if not quick:  # on the quick sphere all three end within 1e-4 of its own curvature
        claims.check(exp["dihedral"] < ten["dihedral"] < one["dihedral"],
                     "at equal time the implicit runs leave more roughness than the explicit one",
                     mesh=row["name"], dihedral=[exp["dihedral"], ten["dihedral"],
                                                 one["dihedral"]])
    claims.check(quick or ten["from_explicit"] < 0.05, "ten fixed-operator implicit steps land within a "
                 "twentieth of an edge of the explicit run", mesh=row["name"],
                 ten=ten["from_explicit"])
    if not quick:  # "better smoothing" judged mesh by mesh: flat edges, creases, size, plane
        if info[row["name"]]["closed"]:
            claims.check(abs(one["features"]["flat"] / exp["features"]["flat"] - 1) < 0.05
                         and one["features"]["sharp"] > 1.2 * exp["features"]["sharp"]
                         and one[size] > exp[size],
                         "on the closed mesh one implicit step leaves the flat edges as smooth as "
                         "the explicit run, the creases sharper and the volume larger",
                         mesh=row["name"], flat=[one["features"]["flat"], exp["features"]["flat"]],
                         sharp=[one["features"]["sharp"], exp["features"]["sharp"]],
                         size=[one[size], exp[size]])
        else:
            claims.check(one["features"]["flat"] > 2 * exp["features"]["flat"]
                         and one["plane_rms"] > exp["plane_rms"],
                         "on the plane one implicit step leaves more noise than the explicit run "
                         "(flat edges and distance to the best-fit plane)", mesh=row["name"],
                         flat=[one["features"]["flat"], exp["features"]["flat"]],
                         plane_rms=[one["plane_rms"], exp["plane_rms"]])
    first = row[taubin_label(taubin_pairs[0])]
    claims.check(abs(1 - first[size]) < 0.5 * abs(1 - exp[size]),
                 "Taubin keeps the size far better than plain Laplacian smoothing",
                 mesh=row["name"], taubin=first[size], explicit=exp[size])
    if not quick:  # (the quick sphere's noise is all removed)
        claims.check(all(row[taubin_label(p)]["dihedral"] > 1.5 * exp["dihedral"]
                         for p in taubin_pairs),
                     "every Taubin pair removes less of the noise than explicit smoothing at "
                     "equal count", mesh=row["name"],
                     dihedral=[row[taubin_label(p)]["dihedral"] for p in taubin_pairs])
claims.check(all(b[f"gain_{gain_points[0]}"] > 1e-3 for b in pass_band)
             and at_points["explicit"][str(gain_points[0])] < 1e-10,
             "at y = 0.2 every Taubin pair keeps a sizeable share of the mode after 300 pairs, "
             "explicit smoothing almost none", taubin=[b[f"gain_{gain_points[0]}"]
                                                       for b in pass_band])
if not quick and len(equal_rows) == 2 and noise[1] is not None and "plane" in noise[1]:
    # the plane's noise is smooth: its offsets put most of their energy in the pass band
    pl, t0 = noise[1]["plane"], taubin_label(taubin_pairs[0])
    claims.check(pl["in_pass_band"][0] > 5 * spectrum[1]["in_pass_band"][0]
                 and pl["kept"][t0] > 0.5 and pl["kept"]["explicit"] < 0.2,
                 "the plane's offsets from its best-fit plane lie mostly below the pass band, "
                 "where few of its modes lie; the first pair keeps most of their energy, the "
                 "explicit run little", energy=pl["in_pass_band"][0],
                 modes=spectrum[1]["in_pass_band"][0], kept=[pl["kept"][t0], pl["kept"]["explicit"]])
    e0, e1 = equal_rows
    claims.check(e1[t0]["dihedral_over_explicit"] > e0[t0]["dihedral_over_explicit"]
                 and e1["taubin_matched"]["matched"] is None
                 and e1["taubin_matched"]["flat_at_max"] > e1[t0]["features"]["flat"],
                 "relative to explicit smoothing the first pair does worse on the plane than on "
                 "fandisk, and run on it gets worse there too",
                 ratio=[e0[t0]["dihedral_over_explicit"], e1[t0]["dihedral_over_explicit"]])
for row in equal_rows if not quick else []:  # ten refreshed steps: a curvature flow
    ref, size = row["implicit, 10 refreshed"], "volume" if info[row["name"]]["closed"] else "area"
    linear = [row[k] for k in ("explicit", "implicit, 1 step", "implicit, 10 steps")]
    if info[row["name"]]["closed"]:
        claims.check(ref["features"]["sharp"] < min(r["features"]["sharp"] for r in linear)
                     and ref[size] < min(r[size] for r in linear),
                     "ten refreshed steps round the creases most and shrink most",
                     mesh=row["name"], sharp=ref["features"]["sharp"], size=ref[size])
    else:
        claims.check(ref[size] < 0.05, "ten refreshed steps collapse the plane",
                     mesh=row["name"], area=ref[size])
if not quick:
    s0 = spectrum[0]["share_below"]
    claims.check(s0[str(gain_points[0])] > 0.5,
                 "most of fandisk's modes lie below y = 0.2", share=s0[str(gain_points[0])])
claims.summary()["failed"]

# %%
results.save(out_dir, {
    "meshes_info": list(info.values()), "variants": variants, "boundary": boundary_rows,
    "equal": equal_rows, "iterations": iterations, "cg_kappa_max": smoothing.CG_KAPPA_MAX,
    "taubin_pairs": taubin_pairs, "taubin_labels": [taubin_label(p) for p in taubin_pairs],
    "explicit_step": explicit_step, "pass_band": pass_band, "gains_at": at_points,
    "spectrum": spectrum, "gains_ordered": ordered, "kept_size_error_max": max(kept_errors),
    "gain_constants": gain_constants, "noise_spectrum": noise,
    "claims": claims.summary(),
}, meshes=[m.record for m in data], parameters=params)
