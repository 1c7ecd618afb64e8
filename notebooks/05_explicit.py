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
# # 5 · Explicit Laplacian smoothing
#
# $P \leftarrow P + \lambda L P$ with $L = M^{-1}C$ refreshed every iteration, on the original's
# grid of λ and iteration counts. λ is a length²; each λ is also given as a multiple of the
# mesh's stability limit $\lambda_s = 2/\mu_{max}$ (`smoothing.stable_step(..., exact=True)`)
# and of $\bar h^2$, so the blow-ups are predicted before they are run.
#
# On your own mesh: `meshlap notebook notebooks/05_explicit.py -p 'meshes=[scan.ply]'` (results
# in `build/own/05_explicit/`). A closed mesh skips the boundary cells; the report's claims that
# do not hold on it are printed, not enforced.

# %% tags=["parameters"]
quick = False
strict_claims = False  # the report's own build sets True: a claim that fails stops it
out_dir = "../figures/05_explicit"
meshes = None  # None: the report's (report_meshes; quick_meshes when quick), or your files/names
report_meshes = ["smoothing/fandisk_ns", "smoothing/plane_ns"]
quick_meshes = ["procedural:sphere", "procedural:plane"]
quick_noise = 0.25  # σ / h̄ of the normal noise put on the quick meshes
lams = [0.1, 1e-4, 1e-6]  # the original's λ (length²), on the report's meshes
lam_multiples = {"procedural:sphere": [287.0, 0.287, 0.00287],  # the original's λ / λ_s
                 "procedural:plane": [2.1e4, 21.0, 0.21]}
other_lam_multiples = [287.0, 0.287, 0.00287]  # λ / λ_s on any other mesh (as on fandisk_ns)
iterations = [10, 50, 300]
quick_iterations = [5, 20, 60]
views = {"fandisk_ns": ["iso", [150, 30]], "plane_ns": ["iso"],
         "sphere": ["front", [150, 30]], "plane": ["iso"]}
default_views = ["iso"]  # any other mesh
compare_step = 0.5  # λ / λ_s of the comparisons (fixed/refreshed, boundary)
bracket = [0.9, 1.1]  # λ / λ_s either side of the limit, run with both operators
drift_step = 0.1  # λ / (each operator's own λ_s) of the equal-smoothing drift comparison
drift_target = 0.25  # ... run until the mean dihedral angle is this share of the input's
drift_max_iterations = 3000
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
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from meshlap import geometry, metrics, operators, shapes, slicing, smoothing, topology
from meshlap.report import figures, plots, results

if quick:
    iterations = quick_iterations
data = experiments.load_meshes(meshes)
if quick and not own:  # the procedural shapes are clean: add seeded noise along the normals
    data = experiments.with_noise(data, quick_noise)


def views_of(m):
    return [tuple(v) if isinstance(v, list) else v for v in views.get(m.short_name, default_views)]


def lam_grid(m, lam_s):
    """The original's λ on the report's meshes; the same multiples of λ_s on any other."""
    if m.name in report_meshes and not quick:
        return list(lams)
    return [lam_s * k for k in lam_multiples.get(m.name, other_lam_multiples)]


# %% [markdown]
# ## The stability limit of each mesh
# With a fixed operator the explicit step multiplies the eigenmode $-C\varphi = \mu M\varphi$ by
# $1 - \lambda\mu$. The constant mode ($\mu_0 = 0$) keeps factor 1; every other mode shrinks iff
# $|1 - \lambda\mu| < 1$, i.e. for all of them iff $\lambda < \lambda_s = 2/\mu_{max}$. At
# $\lambda = \lambda_s$ the top mode's factor is $-1$ (it flips, never decays); beyond, it
# grows by $|1 - 2\lambda/\lambda_s|$ a step. Which triangles set $\mu_{max}$: the top
# eigenvector, and where its $M$-energy sits.

# %%
def top_mode(V, F):
    """μ_max of −Cφ = μMφ and where its eigenvector's M-energy sits (vertices with area)."""
    C, M = operators.laplace_beltrami(V, F)
    m = M.diagonal()
    keep = np.flatnonzero(m > 0)
    S = (-C).tocsr()[keep][:, keep]
    r = 1.0 / np.sqrt(m[keep])
    D = sp.diags(r) @ S @ sp.diags(r)
    v0 = np.cos(np.arange(D.shape[0]) * 0.7) + 1.5  # fixed: deterministic
    mu, u = spla.eigsh(D, k=1, which="LA", v0=v0, tol=1e-10)
    energy = u[:, 0] ** 2  # the M-energy of φ = M^-½ u, per vertex
    order = np.argsort(-energy)
    top = keep[order[0]]
    faces = np.flatnonzero((F == top).any(axis=1))
    angles = np.degrees(geometry.face_angles(V, F))
    w = C.tocsr()[top].toarray().ravel()
    w[top] = 0.0
    weights = C.tocsr().copy()
    weights.setdiag(0.0)
    weights.eliminate_zeros()
    return {"mu_max": float(mu[0]), "vertex": int(top),
            "vertices_90": int(np.searchsorted(np.cumsum(energy[order]), 0.9) + 1),
            "energy_beyond_5": float(energy[order[5:]].sum()),
            "min_angle_at_top": float(angles[faces].min()),
            "max_angle_at_top": float(angles[faces].max()),
            "mesh_min_angle_p1": float(np.percentile(angles.min(axis=1), 1)),
            "mesh_min_angle_median": float(np.median(angles.min(axis=1))),
            "max_weight_at_top": float(np.abs(w).max()),
            "median_weight": float(np.median(np.abs(weights.data))),
            # e_i's Rayleigh quotient: a lower bound on μ_max from one vertex alone
            "vertex_bound": float((S.diagonal() / m[keep]).max())}


def equilateral_patch(n=41):
    """A flat patch of equilateral triangles of edge 1/(n − 1) (a sheared grid)."""
    V, F = shapes.plane_grid(nx=n, ny=n, size=1.0)
    W = V.copy()
    W[:, 0] = V[:, 0] - 0.5 * V[:, 1]
    W[:, 1] = V[:, 1] * np.sqrt(3.0) / 2.0
    return W, F, 1.0 / (n - 1)


Ve, Fe, he = equilateral_patch()
edges_e = geometry.edge_lengths(Ve, Fe)
assert np.allclose(edges_e, he, rtol=1e-12)  # the construction really is equilateral
equilateral = {"vertices": len(Ve), "stable_over_h2": smoothing.stable_step(Ve, Fe, exact=True)
               / he**2}

def folded(m, P):
    """Per cent of faces whose normal turned by more than 90° from the smoothed reference's."""
    return 100.0 * float(geometry.flipped_faces(reference[m.name], P, m.F).mean())


def folds(m, P):
    """The folds a run made, as face counts: folded against the smoothed reference now, those
    of them that were not folded in the input (created by the run), and the input's folds the
    run undid. The input's own noise folds 0.4 % of fandisk_ns's faces against that reference:
    a count of folded faces alone mixes them with the run's."""
    now = geometry.flipped_faces(reference[m.name], P, m.F)
    before = geometry.flipped_faces(reference[m.name], m.V, m.F)
    return {"folded_faces": int(now.sum()), "faces": len(m.F),
            "created": int((now & ~before).sum()), "undone": int((before & ~now).sum()),
            "created_percent": 100.0 * float((now & ~before).mean())}


info, features, reference = {}, {}, {}
for m in data:
    lam_s = smoothing.stable_step(m.V, m.F, exact=True)  # the true limit (Lanczos)
    bound = smoothing.stable_step(m.V, m.F)  # the default: Fried's element bound, ≤ lam_s
    h2 = float(geometry.vertex_mean_squared_edge_length(m.V, m.F).mean())
    mode = top_mode(m.V, m.F)
    reference[m.name] = experiments.smoothed_reference(m.V, m.F, smoothing_h2=feature_smoothing)
    features[m.name] = experiments.feature_edges(reference[m.name], m.F, sharp=sharp_angle,
                                                 flat=flat_angle)
    info[m.name] = {
        "name": m.name, "short": m.short_name, "vertices": len(m.V),
        "closed": bool(topology.boundary_edges(m.F).size == 0),
        "stable_step": lam_s, "h2": h2, "stable_over_h2": lam_s / h2,
        "stable_step_uniform": smoothing.stable_step(m.V, m.F, laplacian="uniform", exact=True),
        "stable_bound": bound, "stable_over_bound": lam_s / bound,
        "top_mode": {**mode, "mu_max_h2": mode["mu_max"] * h2,
                     "vertex_bound_h2": mode["vertex_bound"] * h2,
                     "below_equilateral": equilateral["stable_over_h2"] / (lam_s / h2)},
        "input": {**metrics.measures(m.V, m.V, m.F),
                  "features": experiments.feature_dihedrals(m.V, m.F, features[m.name]),
                  "folded_percent": folded(m, m.V),
                  "folded_faces": int(geometry.flipped_faces(reference[m.name], m.V, m.F).sum()),
                  "faces": len(m.F)},
        "lams": [{"lam": lam, "over_stable": lam / lam_s, "over_h2": lam / h2,
                  "predicted_unstable": bool(lam > lam_s),
                  "predicted_growth": abs(1 - 2 * lam / lam_s)} for lam in lam_grid(m, lam_s)],
    }



for i in info.values():
    assert abs(2.0 / i["top_mode"]["mu_max"] / i["stable_step"] - 1) < 1e-8  # one μ_max
[(i["short"], i["stable_step"], i["stable_over_h2"], i["top_mode"]["vertices_90"])
 for i in info.values()], equilateral

# %% [markdown]
# ## The blow-ups, predicted and confirmed with the input's operator
# With the operator held at the input's, the roughness $\|LP\|_M$ (the $M$-norm of the
# Laplacian of the positions) must fall for $\lambda < \lambda_s$ and grow by the predicted
# factor per step beyond it, until the coordinates overflow. The grid's λ, then a bracket of
# the limit itself: 0.9 and 1.1 λs, with the operator held and refreshed.

# %%
def roughness(P, C, m):
    LP = (C @ P) / m[:, None]
    return float(np.sqrt(np.sum(m[:, None] * LP * LP)))


def held_run(m, lam, n, C, mm):
    """Roughness after every step with the input's operator, and the overflow step (or None)."""
    hist = []
    try:
        smoothing.explicit(m.V, m.F, lam, n, update=False,
                           detect_divergence=False,  # run a blow-up on to its overflow
                           callback=lambda i, P: hist.append(roughness(P, C, mm)))
        return hist, None
    except smoothing.SmoothingError as err:
        return hist, err.iteration


confirm, brackets = [], []
for m in data:
    C, M = operators.laplace_beltrami(m.V, m.F)
    mm = M.diagonal()
    r0 = roughness(m.V, C, mm)
    for row in info[m.name]["lams"]:
        hist, overflow = held_run(m, row["lam"], iterations[-1], C, mm)
        finite = [h for h in hist if np.isfinite(h)]
        confirm.append({
            "name": m.name, "lam": row["lam"], "over_stable": row["over_stable"],
            "predicted_unstable": row["predicted_unstable"],
            "grew": bool(finite[-1] > r0), "roughness_ratio": finite[-1] / r0,
            "predicted_growth": row["predicted_growth"],
            "measured_growth": finite[-1] / finite[-2] if len(finite) > 1 else None,
            "growth_error": abs(finite[-1] / finite[-2] / row["predicted_growth"] - 1)
            if len(finite) > 1 and row["predicted_unstable"] else None,
            "overflow_iteration": overflow,
        })
    lam_s = info[m.name]["stable_step"]
    for f in bracket:
        held, overflow = held_run(m, f * lam_s, iterations[-1], C, mm)
        refreshed = []
        P = smoothing.explicit(
            m.V, m.F, f * lam_s, iterations[-1], detect_divergence=False,
            callback=lambda i, P, h=refreshed, C=C, mm=mm: h.append(roughness(P, C, mm)))
        brackets.append({
            "name": m.name, "over_stable": f, "predicted_growth": abs(1 - 2 * f),
            "held": {"roughness_ratio": held[-1] / r0, "overflow_iteration": overflow,
                     "measured_growth": held[-1] / held[-2],
                     # relative to the predicted rate (one prints "1.2", the other "1.20")
                     "growth_error": abs(held[-1] / held[-2] / abs(1 - 2 * f) - 1),
                     "history": [h / r0 for h in held]},
            "refreshed": {"roughness_ratio": refreshed[-1] / r0,
                          "roughness_min": min(refreshed) / r0,
                          "history": [h / r0 for h in refreshed],
                          "lam_over_current_stable":
                              f * lam_s / smoothing.stable_step(P, m.F, exact=True),
                          "folded_percent": folded(m, P),
                          **metrics.measures(m.V, P, m.F)}})

from matplotlib.figure import Figure  # noqa: E402

fig = Figure(figsize=(6.3, 4.2))
grid = fig.subplots(2, len(data), squeeze=False)
for col, m in enumerate(data):
    ax, lin = grid[0][col], grid[1][col]
    its = np.arange(1, iterations[-1] + 1)
    linear_top = 0.0
    for b, color in zip([b for b in brackets if b["name"] == m.name], ("C0", "C3"), strict=True):
        ax.semilogy(its, b["held"]["history"], color=color, lw=1.3,
                    label=f"{results.format_number(b['over_stable'])} $\\lambda_s$, held")
        ax.semilogy(its, b["refreshed"]["history"], color=color, lw=1.1, ls="--",
                    label=f"{results.format_number(b['over_stable'])} $\\lambda_s$, refreshed")
        # the linear panel: every run that does not diverge (all but the held 1.1 λs)
        for key, ls in (("held", "-"), ("refreshed", "--")):
            hist = np.asarray(b[key]["history"], dtype=float)
            if key == "held" and b["over_stable"] > 1:
                continue
            lin.plot(its, hist, color=color, lw=1.2 if ls == "-" else 1.1, ls=ls)
            linear_top = max(linear_top, float(np.nanmax(hist[np.isfinite(hist)])))
    ax.set_title(m.short_name, fontsize=8)
    lin.set_ylim(0.0, 1.05 * max(linear_top, 1.0))
    lin.set_xlabel("iteration", fontsize=8)
    for a in (ax, lin):
        a.set_ylabel(r"roughness $\|L_0 P\|_M$ / input's", fontsize=8)
        a.tick_params(labelsize=8)
    lin.set_title(f"{m.short_name}, linear axis (held 1.1 $\\lambda_s$ left out)", fontsize=8)
fig.legend(*grid[0][0].get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=7,
           frameon=False)
fig.tight_layout(rect=(0, 0.06, 1, 1))
figures.save_figure(fig, f"{out_dir}/bracket.png")
[(b["name"], b["over_stable"], b["held"]["roughness_ratio"], b["held"]["measured_growth"])
 for b in brackets]

# %% [markdown]
# ## The original's grid, with the operator refreshed every iteration
# One run per λ up to the largest iteration count; the states at the smaller counts are taken
# from the same run (the flow is deterministic), and every iteration is measured. For the λ
# that are stable on the input, at each count: λ over the limit of the *current* mesh, how
# many of its modes that λ amplifies ($\mu > 2/\lambda$, counted by inertia), and the share of
# faces folded over (normal turned by more than 90°).

# %%
def lam_label(row):
    return (f"λ = {results.format_number(row['lam'])}\n"
            f"{results.format_number(row['over_stable'])} $\\lambda_s$ = "
            f"{results.format_number(row['over_h2'])} $\\bar h^2$")


def unstable_modes(P, F, lam):
    """How many eigenvalues of the current pencil exceed 2/λ, and how safely that count is
    certified on the crumpled mesh (``slicing.count_certificate``'s ratio of the smallest
    |eigenvalue| of the factored matrix to the factor's backward error); (None, None) if it
    cannot be counted."""
    C_now, M_now = operators.laplace_beltrami(P, F)
    if not np.all(M_now.diagonal() > 0):  # a vertex without area
        return None, None
    try:
        cert = slicing.count_certificate((-C_now).tocsc(), M_now.tocsc(), 2.0 / lam)
    except RuntimeError:  # 2/λ on an eigenvalue
        return None, None
    return len(P) - cert["count"], cert["safety"]


runs = {}
for m in data:
    bnd = topology.boundary_vertices(m.F, len(m.V))
    h = np.sqrt(info[m.name]["h2"])
    for row in info[m.name]["lams"]:
        hist, snaps, watch = [], {}, {}

        def record(i, P, m=m, hist=hist, snaps=snaps, watch=watch, row=row, bnd=bnd, h=h):
            hist.append(metrics.measures(m.V, P, m.F))
            if i in iterations:
                snaps[i] = P.copy()
                if row["predicted_unstable"]:  # has the crumpled mesh grown out of the limit?
                    try:
                        now = row["lam"] / smoothing.stable_step(P, m.F, exact=True)
                    except (ValueError, RuntimeError):  # collapsed faces, or no convergence
                        now = None
                    watch[i] = {"lam_over_current_stable": now,
                                "area_or_volume": hist[-1].get(
                                    "volume" if info[m.name]["closed"] else "area")}
                else:
                    try:  # how far beyond the *current* mesh's limit λ now is
                        now = row["lam"] / smoothing.stable_step(P, m.F, exact=True)
                    except ValueError:  # every face collapsed
                        now = None
                    count, safety = unstable_modes(P, m.F, row["lam"])
                    watch[i] = {"lam_over_current_stable": now, "unstable_modes": count,
                                "count_safety": safety,
                                "unstable_percent": None if count is None
                                else 100.0 * count / len(P),
                                "folded_percent": folded(m, P), **folds(m, P)}
                    if bnd.any():
                        watch[i]["boundary_displacement"] = float(
                            np.linalg.norm(P[bnd] - m.V[bnd], axis=1).mean() / h)
                        watch[i]["interior_displacement"] = float(
                            np.linalg.norm(P[~bnd] - m.V[~bnd], axis=1).mean() / h)
        try:
            smoothing.explicit(m.V, m.F, row["lam"], iterations[-1], callback=record,
                               detect_divergence=False)  # to the overflow, as measured
            failed = None
        except smoothing.SmoothingError as err:
            failed = err.iteration
            for i in iterations:
                snaps.setdefault(i, err.last)
        diag = geometry.bounding_box_diagonal(m.V)
        runs[(m.name, row["lam"])] = {"hist": hist, "snaps": snaps, "failed": failed}
        row["refreshed"] = {
            "overflow_iteration": failed,
            "max_displacement_over_diag": {
                str(i): float(np.linalg.norm(snaps[i] - m.V, axis=1).max() / diag)
                for i in iterations},
            "watch": {str(i): w for i, w in watch.items()},
            "after": {str(i): hist[i - 1] for i in iterations if i <= len(hist)},
        }
        if not row["predicted_unstable"]:  # sharp and flat edges apart, at the largest count
            row["refreshed"]["features"] = experiments.feature_dihedrals(
                snaps[iterations[-1]], m.F, features[m.name])

# %%
def short_label(row, state):
    """Three short lines: a title that fits a panel of a six-column grid at 7 pt."""
    return (f"λ = {results.format_number(row['lam'])}\n"
            f"{results.format_number(row['over_stable'])} $\\lambda_s$\n{state}")


grid_figures, side_by_side = [], []
for m in data:
    for k, view in enumerate(views_of(m)):
        items, titles, short = [], [], []
        for row in info[m.name]["lams"]:
            run = runs[(m.name, row["lam"])]
            for i in iterations:
                items.append(dict(V=run["snaps"][i], F=m.F, view=view))
                state = f"{i} it." if run["failed"] is None or i < run["failed"] else \
                    f"overflow at it. {run['failed']}"
                titles.append(f"{lam_label(row)}\n{state}")
                short.append(short_label(row, state))
        path = f"{out_dir}/grid_{m.short_name}_{k}.png"
        figures.panel(items, ncols=len(iterations), titles=titles, size=(420, 420),
                      fontsize=10, path=path)
        figures.show_in_notebook(path)
        grid_figures.append(path)
        if k == 0:
            side_by_side.append((items, short))
# The report's figure: both meshes in one grid, one print scale (the per-mesh grids above,
# with their longer titles and second views, stay in the notebook and the HTML edition).
figures.side_by_side(side_by_side, f"{out_dir}/grid.png", ncols=len(iterations),
                     names=[m.short_name for m in data])

# %% [markdown]
# ## Against the iterations
# Enclosed volume (closed mesh) or area (open mesh) relative to the input, mean vertex
# displacement in units of $\bar h$, mean dihedral angle between neighbouring faces, and for the
# plane the RMS distance to its best-fit plane (truth: 0), for every λ.

# %%
plots.measure_curves([{"title": m.short_name, "runs": [
    {"label": f"{results.format_number(row['over_stable'])} $\\lambda_s$",
     "history": runs[(m.name, row["lam"])]["hist"], "calm": not row["predicted_unstable"]}
    for row in info[m.name]["lams"]]} for m in data], f"{out_dir}/curves.png")

# %% [markdown]
# ## Uniform against cotangent: tangential drift at equal smoothing
# Each operator at a tenth of its own stable step, boundary held, run until the mean dihedral
# angle has fallen to `drift_target` of the input's: equal smoothing. Then the share
# $\sum_i\|d_{t,i}\|^2/\sum_i\|d_i\|^2$ of the displacement $d$ that lies in the tangent planes
# of the smoothed reference ($d_t = d - (d\cdot n)n$; the noisy input's normals are ill-defined
# at the creases), and the mean tangential displacement. The uniform
# operator also pulls every vertex towards the mean of its neighbours, which slides it along
# the surface; $LP = -2Hn$ moves it along the normal.

# %%
class _Reached(Exception):
    pass


def plane_normal(P):
    """The unit normal of the points' least-squares plane."""
    X = P - P.mean(axis=0)
    return np.linalg.svd(X, full_matrices=False)[2][-1]


drift, drift_meshes, drift_fields, drift_titles = [], [], [], []
for m in data:
    bnd = topology.boundary_vertices(m.F, len(m.V))
    h = np.sqrt(info[m.name]["h2"])
    target = drift_target * info[m.name]["input"]["dihedral"]
    # the smoothed reference's normals: the noisy input's are ill-defined at the creases
    nrm = geometry.vertex_normals(reference[m.name], m.F)
    valence = np.asarray(topology.adjacency_matrix(m.F, len(m.V)).sum(axis=1)).ravel()
    row = {"name": m.name, "target_dihedral": target,
           # a regular grid (all interior valences 6) gives the umbrella nothing to regularise
           "interior_valence6_share": float(np.mean(valence[~bnd] == 6)) if (~bnd).any() else None}
    for lap in ("uniform", "cotan"):
        lam = drift_step * smoothing.stable_step(m.V, m.F, laplacian=lap, exact=True)
        state = {"i": None, "P": None}

        def stop(i, P, state=state, m=m, target=target):
            if metrics.mean_dihedral_angle(P, m.F) <= target:
                state["i"], state["P"] = i, P.copy()
                raise _Reached
        try:
            last = smoothing.explicit(m.V, m.F, lam, drift_max_iterations, laplacian=lap,
                                      fixed=bnd, callback=stop)
        except _Reached:
            last = state["P"]
        d = last - m.V
        dt = d - np.sum(d * nrm, axis=1)[:, None] * nrm
        row[lap] = {"lam": lam, "iterations": state["i"], "reached": state["i"] is not None,
                    "tangential_share": float(np.sum(dt**2) / max(np.sum(d**2), 1e-300)),
                    "tangential_share_input_normals": metrics.tangential_share(m.V, last, m.F),
                    # an open mesh that is a noisy plane has a known normal: its best-fit plane's
                    "tangential_share_plane_normal": None if info[m.name]["closed"] else float(
                        1.0 - np.sum((d @ plane_normal(m.V)) ** 2) / max(np.sum(d**2), 1e-300)),
                    "tangential_mean": float(np.linalg.norm(dt, axis=1).mean() / h),
                    **metrics.measures(m.V, last, m.F)}
        drift_meshes.append((m.V, m.F))
        drift_fields.append(np.linalg.norm(dt, axis=1) / h)
        drift_titles.append(f"{m.short_name}: {lap}")
    drift.append(row)
top = max(float(np.percentile(f, 98)) for f in drift_fields)
figures.field_figure(drift_meshes, drift_fields, f"{out_dir}/drift.png", titles=drift_titles,
                     views=["iso"], label="tangential displacement / h̄",
                     clips=[(0.0, top)] * len(drift_fields), ncols=len(drift_fields))
drift

# %% [markdown]
# ## Refreshed against fixed operator, and free against fixed boundary
# At half the stable step, for the largest iteration count. For the fixed boundary, the RMS
# distance to the result's best-fit plane over the boundary and over the interior vertices.

# %%
def plane_distances(P):
    """Signed distances of the points to their least-squares plane."""
    X = P - P.mean(axis=0)
    return X @ np.linalg.svd(X, full_matrices=False)[2][-1]


n_long = iterations[-1]
operator_rows, boundary_rows, bnd_items, bnd_titles = [], [], [], []
smoothed = {}  # the refreshed runs, for the interactive views below
for m in data:
    lam = compare_step * info[m.name]["stable_step"]
    row = {"name": m.name, "lam": lam, "iterations": n_long}
    for upd in (True, False):
        P = smoothing.explicit(m.V, m.F, lam, n_long, update=upd)
        row["refreshed" if upd else "fixed"] = {
            **metrics.measures(m.V, P, m.F),
            "folded_percent": folded(m, P),
            "features": experiments.feature_dihedrals(P, m.F, features[m.name])}
        if upd:
            smoothed[m.name] = P
    operator_rows.append(row)
    if info[m.name]["closed"]:
        print(f"{m.short_name}: closed, no boundary to free or fix (that comparison is skipped)")
        continue
    bnd = topology.boundary_vertices(m.F, len(m.V))
    h = np.sqrt(info[m.name]["h2"])
    d0 = plane_distances(m.V)
    brow = {"name": m.name, "lam": lam, "iterations": n_long, "boundary_vertices": int(bnd.sum()),
            "input_boundary_rms": float(np.sqrt(np.mean(d0[bnd] ** 2)) / h),
            "input_interior_rms": float(np.sqrt(np.mean(d0[~bnd] ** 2)) / h)}
    for label, fix in (("free", None), ("fixed", bnd)):
        P = smoothing.explicit(m.V, m.F, lam, n_long, fixed=fix)
        d = plane_distances(P)
        brow[label] = {**metrics.measures(m.V, P, m.F),
                       "boundary_displacement": float(
                           np.linalg.norm(P[bnd] - m.V[bnd], axis=1).mean() / h),
                       "boundary_rms": float(np.sqrt(np.mean(d[bnd] ** 2)) / h),
                       "interior_rms": float(np.sqrt(np.mean(d[~bnd] ** 2)) / h)}
        bnd_items.append(dict(V=P, F=m.F, view="iso"))
        if fix is not None:  # the interactive view shows the open mesh with this boundary
            smoothed[m.name] = P
        bnd_titles.append(f"{m.short_name}\n{label} boundary, {n_long} it.")
    boundary_rows.append(brow)
if bnd_items:
    figures.panel([dict(V=m.V, F=m.F, view="iso") for m in data if not info[m.name]["closed"]]
                  + bnd_items, titles=[f"{m.short_name}\ninput" for m in data
                                       if not info[m.name]["closed"]] + bnd_titles,
                  size=(420, 420), fontsize=10, path=f"{out_dir}/boundary.png", ncols=3)
    figures.show_in_notebook(f"{out_dir}/boundary.png")
operator_rows, boundary_rows

# %% [markdown]
# ## The input and the smoothed meshes, to turn and zoom
# Each mesh before and after the refreshed run above (half its stable step, the largest
# iteration count; the open mesh with its boundary fixed, since a free one contracts). The menu
# at the top left switches the field: the displacement from the input in units of $\bar h$,
# and the mean curvature $H = \tfrac12\|Lx\|$ on a log scale (boundary vertices grey: there
# it is an artefact of the cut one-ring). Each view's colour range is its own central 98 %:
# read the values on the colour bar.

# %%
from IPython.display import display  # noqa: E402
from meshlap.report.view import smoothing_views  # noqa: E402

for m in data:
    P = smoothed[m.name]
    cameras = list(dict.fromkeys([views_of(m)[0], "front", "top"]))
    for v in smoothing_views(m.V, P, m.F, h=np.sqrt(info[m.name]["h2"]), views=cameras,
                             title=m.short_name,
                             after=f"{n_long} explicit iterations, "
                                   f"{results.format_number(compare_step)} λs, operator refreshed"
                                   + ("" if info[m.name]["closed"] else ", boundary fixed")):
        display(v)

# %% [markdown]
# The report's sentences that rest on these numbers, checked: on the report's own build a claim
# that fails stops it; on other meshes it is printed and recorded under "claims".

# %%
closed = [m for m in data if info[m.name]["closed"]]
open_ = [m for m in data if not info[m.name]["closed"]]
for c in confirm:
    claims.check(c["grew"] == c["predicted_unstable"],
                 "the roughness grew in exactly the runs predicted unstable (operator held)",
                 mesh=c["name"], lam=c["lam"], over_stable=c["over_stable"])
    if c["predicted_unstable"]:
        claims.check(abs(c["measured_growth"] / c["predicted_growth"] - 1) < 0.05,
                     "an unstable run grows at the predicted rate |1 - 2 λ/λs| per step",
                     mesh=c["name"], measured=c["measured_growth"], predicted=c["predicted_growth"])
unstable_rates = [c["measured_growth"] / c["predicted_growth"] for c in confirm
                  if c["predicted_unstable"]]
growth_tolerance_percent = 100 * max((abs(r - 1) for r in unstable_rates), default=0.0)
# The growth of an M-symmetric step's norm ratio is at most its largest factor: from below.
claims.check(all(r <= 1 + 1e-9 for r in unstable_rates),
             "the measured growth approaches the predicted rate from below", rates=unstable_rates)
grown = [row["refreshed"]["watch"][str(iterations[0])]["lam_over_current_stable"]
         for i in info.values() for row in i["lams"] if row["predicted_unstable"]]
grown = [g for g in grown if g is not None]
for i in info.values():
    row = i["lams"][0]
    if row["predicted_unstable"]:
        d = row["refreshed"]["max_displacement_over_diag"]
        claims.check(row["refreshed"]["overflow_iteration"] is None
                     and d[str(iterations[-1])] < 2 * d[str(iterations[0])],
                     "refreshed, the largest λ does not overflow: the crumpled mesh stays of "
                     "about its size after the first count", mesh=i["name"], displacement=d)
unstable_grown = {"all_below": bool(grown) and max(grown) < 1,
                  "min": min(grown, default=None), "max": max(grown, default=None)}
for b in brackets:
    held = b["held"]
    if b["over_stable"] < 1:
        claims.check(held["roughness_ratio"] < 1 and held["overflow_iteration"] is None,
                     "just below λs (0.9) the held operator damps every mode", mesh=b["name"],
                     roughness_ratio=held["roughness_ratio"])
    else:
        claims.check(held["roughness_ratio"] > 1
                     and abs(held["measured_growth"] / b["predicted_growth"] - 1) < 0.05,
                     "just above λs (1.1) the held operator diverges at |1 - 2.2| = 1.2 a step",
                     mesh=b["name"], roughness_ratio=held["roughness_ratio"],
                     measured=held["measured_growth"])
    claims.check(b["refreshed"]["roughness_ratio"] > 1.5 * b["refreshed"]["roughness_min"]
                 and b["refreshed"]["lam_over_current_stable"] > 1,
                 "refreshed, either side of λs, the roughness turns up again, and λ ends beyond the "
                 "current limit", mesh=b["name"], over_stable=b["over_stable"],
                 ratio=b["refreshed"]["roughness_ratio"], low=b["refreshed"]["roughness_min"],
                 now=b["refreshed"]["lam_over_current_stable"])
claims.check(abs(equilateral["stable_over_h2"] - 1 / 3) < 1e-9,
             "an equilateral mesh has λs = h²/3", stable_over_h2=equilateral["stable_over_h2"])
for m in closed if not quick else []:  # the course mesh's slivers (not the quick sphere's)
    t = info[m.name]["top_mode"]
    claims.check(t["vertices_90"] <= 5 and t["min_angle_at_top"] < t["mesh_min_angle_p1"],
                 "μmax is set by one badly shaped triangle: the top mode's energy on a few "
                 "vertices, at a triangle among the 1 % of smallest angles",
                 mesh=m.name, vertices_90=t["vertices_90"], angle=t["min_angle_at_top"],
                 p1=t["mesh_min_angle_p1"])
    claims.check(t["below_equilateral"] > 5, "λs/h̄² is far below the equilateral 1/3",
                 mesh=m.name, factor=t["below_equilateral"])
for m in data:
    rows = info[m.name]["lams"]
    claims.check(any(r["predicted_unstable"] for r in rows)
                 and not all(r["predicted_unstable"] for r in rows),
                 "the grid has λ on both sides of the limit", mesh=m.name)
    stable = [r for r in rows if not r["predicted_unstable"]]
    for r in rows:
        if r["predicted_unstable"]:
            claims.check(r["refreshed"]["overflow_iteration"] is None,
                         "refreshed, the unstable runs crumple instead of overflowing",
                         mesh=m.name, lam=r["lam"])
    if stable and info[m.name]["closed"]:
        big = max(stable, key=lambda r: r["lam"])
        claims.check(big["refreshed"]["after"][str(iterations[-1])]["volume"] < 0.99,
                     "the good λ shrinks the closed mesh", mesh=m.name)
        f_in, f_out = info[m.name]["input"]["features"], big["refreshed"]["features"]
        if f_in["sharp"] is not None:
            claims.check(f_out["sharp"] < 0.5 * f_in["sharp"]
                         and f_out["flat"] < 0.2 * f_in["flat"],
                         "the good λ removes the noise of the flat regions and rounds the sharp "
                         "edges off", mesh=m.name, sharp=[f_in["sharp"], f_out["sharp"]],
                         flat=[f_in["flat"], f_out["flat"]])
fold_per_mode = []  # faces folded by the run per amplified mode, closed and open mesh
if open_ and closed and not quick:  # the refreshed flow: what separates the plane's failure
    # from fandisk's run (on the quick sphere the stable λ never passes the current limit)
    o = min((r for r in info[open_[0].name]["lams"] if not r["predicted_unstable"]),
            key=lambda r: r["lam"])
    c = max((r for r in info[closed[0].name]["lams"] if not r["predicted_unstable"]),
            key=lambda r: r["lam"])
    claims.check(o["refreshed"]["watch"][str(iterations[0])]["lam_over_current_stable"] > 1,
                 "the plane's smallest λ exceeds the current limit after the first count",
                 lam=o["lam"])
    for i in iterations[1:]:
        wo, wc = o["refreshed"]["watch"][str(i)], c["refreshed"]["watch"][str(i)]
        share = [wo["unstable_percent"], wc["unstable_percent"]]
        claims.check(share[0] > 5 * share[1]
                     and wo["created_percent"] > 5 * wc["created_percent"] > 0,
                     "refreshed beyond the current limit both meshes fold faces of their own; "
                     "the plane has many times the share of amplified modes and of faces folded "
                     "by the run", iteration=i, unstable_percent=share,
                     created_percent=[wo["created_percent"], wc["created_percent"]])
        per_mode = [wc["created"] / wc["unstable_modes"], wo["created"] / wo["unstable_modes"]]
        fold_per_mode.append({"iteration": i, "closed": per_mode[0], "open": per_mode[1],
                              "factor": per_mode[1] / per_mode[0]})
for i in info.values():  # a run that amplifies no mode of its current mesh folds no face
    for row in i["lams"]:
        for it, w in row["refreshed"]["watch"].items():
            if w.get("unstable_modes") == 0:
                claims.check(w["created"] == 0, "a run that amplifies no mode folds no face",
                             mesh=i["name"], lam=row["lam"], iteration=it, created=w["created"])
for row in operator_rows:
    if "area" in row["fixed"]:
        claims.check(row["refreshed"]["dihedral"] > 10 * row["fixed"]["dihedral"]
                     and row["fixed"]["area"] < 0.9,
                     "a free boundary contracts with either operator; refreshing adds the "
                     "tangle", mesh=row["name"], dihedral=[row["refreshed"]["dihedral"],
                                                         row["fixed"]["dihedral"]],
                     area=[row["refreshed"]["area"], row["fixed"]["area"]])
for row in drift:
    claims.check(row["uniform"]["reached"] and row["cotan"]["reached"],
                 "both drift runs reach the target smoothing", mesh=row["name"])
    # the report's sentence is about the first (closed) mesh; the plane's shares are quoted as
    # they come (with the reference's normals they are alike there)
    if info[row["name"]]["closed"]:
        claims.check(row["uniform"]["tangential_share"] > 2 * row["cotan"]["tangential_share"],
                     "at equal smoothing the uniform operator drifts tangentially far more on "
                     "the closed mesh", mesh=row["name"],
                     uniform=row["uniform"]["tangential_share"],
                     cotan=row["cotan"]["tangential_share"])
    if row["uniform"]["tangential_share_plane_normal"] is not None and not quick:
        u, c_ = (row["uniform"]["tangential_share_plane_normal"],
                 row["cotan"]["tangential_share_plane_normal"])
        claims.check(row["interior_valence6_share"] == 1 and u < 0.1 * c_,
                     "on the regular grid of the plane, against its best-fit plane's normal, the "
                     "uniform operator drifts far less than the cotangent one",
                     mesh=row["name"], uniform=u, cotan=c_)
for row in boundary_rows:
    claims.check(row["fixed"]["area"] > row["free"]["area"]
                 and row["fixed"]["interior_rms"] < 0.7 * row["input_interior_rms"]
                 and abs(row["fixed"]["boundary_rms"] / row["input_boundary_rms"] - 1) < 0.2,
                 "a fixed boundary keeps the area and its own noise, the interior flattens",
                 mesh=row["name"], area=[row["fixed"]["area"], row["free"]["area"]],
                 boundary_rms=[row["input_boundary_rms"], row["fixed"]["boundary_rms"]],
                 interior_rms=[row["input_interior_rms"], row["fixed"]["interior_rms"]])
claims.summary()["failed"]

# %%
for b in brackets:  # the curves are for the figure only
    b["held"].pop("history")
    b["refreshed"].pop("history")
results.save(out_dir, {
    "meshes_info": list(info.values()), "confirm": confirm, "bracket": brackets,
    "equilateral": equilateral, "drift": drift, "operator": operator_rows,
    "boundary": boundary_rows, "iterations": iterations, "compare_step": compare_step,
    "growth_tolerance_percent": growth_tolerance_percent, "unstable_grown": unstable_grown,
    "fold_per_mode": fold_per_mode,
    "claims": claims.summary(),
}, meshes=[m.record for m in data], parameters=params)
