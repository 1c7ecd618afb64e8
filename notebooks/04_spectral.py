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
# # 4 · Modal analysis: the Laplace–Beltrami eigenbasis
#
# The eigenpairs of $S\varphi = \lambda M\varphi$ ($S = -C$, $M$ the Voronoi mass) are the
# mesh's "manifold harmonics". They are $M$-orthonormal, $\Phi^\top M \Phi = I$, so the best
# approximation of the coordinates $X$ by the first $k$ of them is the $M$-orthogonal
# projection $X_k = \Phi_k \Phi_k^\top M X$. We compute up to 1000 pairs with
# `meshlap.spectral.eigenbasis` (spectrum slicing, every band's count proved by an inertia
# count), check them, and compare with the original's reconstruction without $M$.
#
# On your own mesh: `meshlap notebook notebooks/04_spectral.py -p 'meshes=[scan.ply]'` (results
# in `build/own/04_spectral/`; the first mesh given is analysed, `k_max` at most its size); the
# report's claims that do not hold on it are printed, not enforced.

# %% tags=["parameters"]
quick = False
strict_claims = False  # the report's own build sets True: a claim that fails stops it
out_dir = "../figures/04_spectral"
meshes = None  # None: the report's (report_mesh; quick_mesh when quick), or your files/names
report_mesh = "armadillo"
quick_mesh = "procedural:bumpy-cube"
k_max = 1000
quick_k_max = 120
recon_ks = [5, 15, 50, 100, 200, 300, 500, 1000]
quick_recon_ks = [5, 15, 30, 60, 120]
modes = [1, 2, 3, 4, 5, 10, 100]
both_sides = [10, 100]  # the modes drawn from both views (large, to count their nodal domains)
views = {"armadillo": ["back", "front"]}  # the armadillo faces -z: its face first
default_views = ["front", "back"]  # any other mesh
panel_fill = {"armadillo": 1.2}  # zoom of the eigenvector panels (render's fill; default 0.85)
sphere_levels = [2, 3, 4]
sphere_k = 26  # degrees 0 to 4 and the first of degree 5
cutoff_k = 100  # the hard cut-off compared with the heat kernel
quick_cutoff_k = 30
truncation_shares = [0.8, 0.6]  # the heat kernel again from these shares of the computed modes
inertia_shifts = [0.25, 0.5, 0.75, 1.0]  # where the counts' backward error is measured (of λ_k)
workers = None  # eigenbasis's default: one process per core
# The original's eigs(which='SM'): a time cap at its k and at a small k (both unfinished on
# armadillo, run side by side), and, on a smaller mesh where it does finish, at finish_ks.
sm_cap_s = 40.0  # CPU seconds of the run at the original's k
quick_sm_cap_s = 5.0
sm_small_cap_s = 20.0  # and at the small k
quick_sm_small_cap_s = 3.0
sm_finish_k = 10
quick_sm_finish_k = 5
finish_mesh = "bunny"
quick_finish_mesh = "procedural:bumpy-cube"
finish_ks = [10, 100]
quick_finish_ks = [5, 20]
cache_dir = "../build/eigenbasis-cache"
view_max_faces = 30_000  # the interactive views are decimated above this (display only)

# %%
from meshlap.report import experiments
from meshlap.report.claims import Claims

params = experiments.parameters(globals())
own = meshes is not None
out_dir = experiments.output_dir(out_dir, own=own)
claims = Claims(strict=strict_claims)

# %%
import os
import resource
import time

import numpy as np
from matplotlib.figure import Figure
from meshlap import geometry, operators, shapes, slicing, spectral, topology
from meshlap.report import figures, render, results
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree
from scipy.spatial.distance import directed_hausdorff

mesh = quick_mesh if quick else report_mesh
if quick:
    k_max, recon_ks, cutoff_k = quick_k_max, quick_recon_ks, quick_cutoff_k
    sm_cap_s, sm_finish_k, sm_small_cap_s = quick_sm_cap_s, quick_sm_finish_k, quick_sm_small_cap_s
    finish_mesh, finish_ks = quick_finish_mesh, quick_finish_ks
if own:
    mesh = meshes[0]
    if len(meshes) > 1:
        print(f"04_spectral analyses one mesh: {mesh}, the first of meshes")
    finish_mesh = mesh  # the original's eigs where it finishes: on the same mesh, at small k
(data,) = experiments.load_meshes([mesh])
V, F = data.V, data.F
if k_max > len(V) // 2:  # a small mesh: at most half its spectrum
    print(f"{data.short_name}: {len(V)} vertices, so k_max = {len(V) // 2} (not {k_max})")
    k_max = len(V) // 2
    recon_ks = sorted({k for k in recon_ks if k < k_max} | {k_max})
    cutoff_k = min(cutoff_k, k_max // 2)
    sm_finish_k = min(sm_finish_k, k_max)
    finish_ks = [k for k in finish_ks if k < k_max] or [k_max]
views = views.get(data.short_name, default_views)
fill = panel_fill.get(data.short_name, 0.85)


def cpu_seconds():
    """CPU time of this process and of its finished (waited-for) children: the eigenbasis
    workers' included once their pool has shut down."""
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime
C, M = operators.laplace_beltrami(V, F)
area = float(M.diagonal().sum())
diag = geometry.bounding_box_diagonal(V)

# %% [markdown]
# ## The eigenbasis
# Timed on a cache miss (the cache under `build/` is shared with section 7's notebook); the time
# is kept beside the cache, so a rerun that hits it still reports the work, not the read.
# `make report` fills this cache first, alone, so the time is that of a quiet machine; the
# notebooks then run side by side.

# %%
lam, Phi, timed = experiments.timed_eigenbasis(V, F, k_max, cache=cache_dir,
                                               sha256=data.record["sha256"], workers=workers)
t_ours, cpu_ours, n_workers = timed["eigenbasis_s"], timed["eigenbasis_cpu_s"], timed["workers"]
residual, orthogonality = spectral.eigen_errors(V, F, lam, Phi)
checks = {"k": k_max, "vertices": len(V), "residual": residual, "orthogonality": orthogonality,
          "lambda_0": float(lam[0]), "phi0_spread": float(np.ptp(Phi[:, 0]) * np.sqrt(area))}
checks

# %% [markdown]
# ## Why the inertia counts are exact
# The counts come from QDLDL's $LDL^\top$ factor of $S - yM$ without pivoting. Where it exists
# it is a congruence, so Sylvester's law gives the inertia exactly in exact arithmetic; in
# floating point the computed factor is exact for $S - yM + E$, and the count is that of $S - yM$
# while $\|E\|_2 \le \|E\|_F$ stays below $\tilde\delta$, the smallest $|$eigenvalue$|$ of the
# factored matrix $S - yM + E$ (Weyl: along $S - yM + tE$ no eigenvalue then reaches 0).
# Nothing bounds $E$ beforehand without pivoting, so this is an a-posteriori check, made at
# the shifts the solver itself factors (`slicing.planned_shifts`): $\|E\|_F$ evaluated, with a
# bound on that evaluation's own rounding, and $\tilde\delta$ by Lanczos on the inverse with the
# same factor (`slicing.count_certificate`), not read off the computed spectrum, which a
# skipped eigenvalue would inflate.

# %%
S_pencil, M_pencil = (-C).tocsc(), M.tocsc()
inertia = []
for y in slicing.planned_shifts(S_pencil, M_pencil, k_max, workers=n_workers):
    cert = slicing.count_certificate(S_pencil, M_pencil, y)
    found = int(np.count_nonzero(lam < y))
    inertia.append({"shift_over_lambda_k": float(y / lam[-1]), "count": cert["count"],
                    "found_below": found, "top": bool(y > lam[-1]),
                    "backward_error": cert["error"], "rounding": cert["error_rounding"],
                    "gap": cert["gap"], "safety": cert["safety"]})
worst = min(inertia, key=lambda r: r["safety"])
inertia_summary = {"shifts": len(inertia),
                   "error_max": max(r["backward_error"] for r in inertia),
                   "rounding_max": max(r["rounding"] for r in inertia),
                   "gap_min": min(r["gap"] for r in inertia),
                   "gap_min_shift_over_lambda_k": min(inertia, key=lambda r: r["gap"])[
                       "shift_over_lambda_k"],
                   "gap_min_is_first": min(inertia, key=lambda r: r["gap"]) is inertia[0],
                   "safety_min": worst["safety"], "safety_median": float(np.median(
                       [r["safety"] for r in inertia])),
                   "worst_shift_over_lambda_k": worst["shift_over_lambda_k"],
                   "worst_gap": worst["gap"],
                   "worst_error_bound": worst["backward_error"] + worst["rounding"]}
inertia_summary

# %% [markdown]
# ## The residual check and its rounding floor
# `eigenbasis` accepts a residual above `tol` only where it is under the rounding floor of
# evaluating it (`spectral.residual_floor`). The residual is normalised in Euclidean norms; the
# eigenvalue error of a pair is bounded instead by $\|r\|_{M^{-1}} / \|\phi\|_M$ (Krylov–Weinstein
# for the symmetric $M^{-1/2} S M^{-1/2}$), so that bound is reported too, relative to the same
# scale $\max(\lambda, 4\pi/A)$.

# %%
floor = spectral.residual_floor(V, F, lam, Phi)
m_diag = M.diagonal()
R_res = S_pencil.T @ Phi - (Phi * m_diag[:, None]) * lam
scale = np.maximum(np.abs(lam), 4 * np.pi / area)
m_inv_res = np.sqrt(np.einsum("ij,ij->j", R_res, R_res / m_diag[:, None])) / scale
del R_res
eigen_tol = 1e-10  # eigenbasis's default tol
checks.update({"floor_max": float(floor.max()), "floor_median": float(np.median(floor)),
               "tol_over_floor": float(eigen_tol / floor.max()),
               "residual_over_floor": float(residual / floor.max()),
               "m_inverse_residual": float(m_inv_res.max())})
checks

# %% [markdown]
# The original's `eigs(D, k, which='SM', ncv=2k+1)` on $D = M^{-1/2} C M^{-1/2}$ starts here,
# at its $k$ and at a small $k$, each in a child process on one BLAS thread, stopped after a cap
# on its own CPU time, so the cells below run beside it; the cost section reads the outcome.

# %%
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402


def original_eigs(D, k):
    spla.eigs(D, k=k, which="SM", ncv=2 * k + 1)


def scaled(V, F):
    C, M = operators.laplace_beltrami(V, F)
    r = sp.diags(1.0 / np.sqrt(M.diagonal()))
    return (r @ C @ r).tocsr()


# The cap at the original's k is at least our own CPU time, so "> cap" bounds the ratio of CPU
# times from below.
D_original = scaled(V, F)
original_runs = [experiments.CappedRun(original_eigs, D_original, k_max,
                                       cap=max(sm_cap_s, cpu_ours)),
                 experiments.CappedRun(original_eigs, D_original, sm_finish_k, cap=sm_small_cap_s)]

# %% [markdown]
# ## The spectrum against Weyl's law
# For a closed surface of area $A$, $\lambda_k \approx 4\pi k / A$.

# %%
weyl = spectral.weyl_eigenvalues(area, k_max)
idx = np.arange(k_max)
fig = Figure(figsize=(6.3, 2.35))
ax = fig.subplots(1, 2)
ax[0].plot(idx, lam, lw=1.2, label=r"$\lambda_i$ (this mesh)")
ax[0].plot(idx, weyl, "--", lw=1, color="0.3", label=r"Weyl: $4\pi i/A$")
ax[0].set_xlabel("index $i$")
ax[0].set_ylabel(r"$\lambda_i$ (1/length²)")
ax[0].legend(fontsize=8, frameon=False)
ratio = lam[1:] / weyl[1:]
ax[1].plot(idx[1:], ratio, lw=1.2)
ax[1].axhline(1.0, ls="--", lw=1, color="0.3")
ax[1].set_xscale("log")
ax[1].set_xlabel("index $i$")
ax[1].set_ylabel(r"$\lambda_i \,/\, (4\pi i/A)$")
for a in ax:
    a.tick_params(labelsize=8)
    a.xaxis.label.set_size(8)
    a.yaxis.label.set_size(8)
fig.tight_layout()
figures.save_figure(fig, f"{out_dir}/spectrum.png")
figures.show_in_notebook(f"{out_dir}/spectrum.png")
tail = slice(max(1, k_max // 2), k_max)
settled = slice(min(19, k_max - 2), None)  # ratio[j] is index j + 1: from index 20 on
weyl_summary = {"area": area, "ratio_last": float(ratio[-1]),
                "ratio_tail_mean": float(np.mean(lam[tail] / weyl[tail])),
                "lambda_last": float(lam[-1]),
                "ratio_min": float(ratio.min()), "ratio_min_index": int(np.argmin(ratio) + 1),
                "settled_from": int(settled.start + 1),
                "settled_min": float(ratio[settled].min()),
                "settled_max": float(ratio[settled].max())}
weyl_summary

# %% [markdown]
# ## The sphere: multiplets $l(l+1)/r^2$ of multiplicity $2l+1$
# On the unit icosphere; the count of eigenvalues below the midpoint between two degrees comes
# from the inertia of $S - xM$, independently of the eigensolver.

# %%
sphere_rows = []
for level in sphere_levels:
    Vs, Fs = shapes.sphere(radius=1.0, subdivisions=level)
    ls, _ = spectral.eigenbasis(Vs, Fs, sphere_k)
    row = {"level": level, "vertices": len(Vs), "degrees": []}
    for l in range(5):  # noqa: E741 (the degree)
        group = ls[l * l : (l + 1) ** 2]
        exact = l * (l + 1)
        # counted below the middle of the gap to the next degree
        below = spectral.eigenvalue_count(Vs, Fs, 0.5 * (group.max() + ls[(l + 1) ** 2]))
        row["degrees"].append({
            "l": l, "exact": exact, "multiplicity": int(group.size), "count_below_next": below,
            "max_rel_error": float(np.max(np.abs(group - exact)) / max(exact, 1)),
            "spread": float(np.ptp(group) / max(exact, 1))})
    sphere_rows.append(row)
[(r["level"], [d["max_rel_error"] for d in r["degrees"]]) for r in sphere_rows]

# %% [markdown]
# ## Eigenvectors 1, 2, 3, 4, 5, 10 and 100
# Index 0 is the constant vector; all are $M$-normalised ($\varphi^\top M \varphi = 1$, units
# 1/length). One symmetric range for all panels, on a diverging map centred on 0.

# %%
shown = [j for j in modes if j < k_max]
twice = [j for j in both_sides if j in shown]
c = float(np.percentile(np.abs(Phi[:, shown]), 99.0))
# The low modes from the first view; the two of `both_sides` from both, so their nodal domains
# can be counted on the page (the interactive view below turns every one).
# Those two are drawn as their sign (two colours), so that each nodal domain is one patch of
# one colour: on the diverging map, domains meet in near-white bands and cannot be told apart.
panels = [(j, views[0]) for j in shown if j not in twice] + [(j, v) for j in twice for v in views]
images = [render.render(V, F, colors=np.sign(Phi[:, j]) if j in twice else Phi[:, j],
                        clip=(-1.0, 1.0) if j in twice else (-c, c), cmap="RdBu_r", view=v,
                        size=(360, 540), fill=fill) for j, v in panels]
titles = [(f"φ{j} sign" if j in twice else f"φ{j}") + ("" if v == views[0] else ", behind")
          for j, v in panels]
figures.panel(images, ncols=min(5, len(images)), titles=titles,
              path=f"{out_dir}/eigenvectors.png", fontsize=26,
              colorbar=dict(cmap="RdBu_r", clip=(-c, c), label="φ (1/length)", extend="both"))
figures.show_in_notebook(f"{out_dir}/eigenvectors.png")

# The nodal domains: the connected regions where φ keeps one sign (Courant: at most i + 1 for
# φ_i), as components of the mesh's edge graph restricted to edges whose ends agree in sign.
A_edges = topology.adjacency_matrix(F, len(V)).tocoo()
nodal = {}
for j in shown:
    sign = np.sign(Phi[:, j])
    same = sign[A_edges.row] == sign[A_edges.col]
    graph = sp.coo_matrix((np.ones(int(same.sum())), (A_edges.row[same], A_edges.col[same])),
                          shape=A_edges.shape)
    nodal[str(j)] = int(connected_components(graph, directed=False)[0])
nodal

# %% [markdown]
# ## Reconstructions
# $X_k = \Phi_k\Phi_k^\top M X$ (top) against the original's
# $\sum_{i<k}(x^\top\varphi_i)\varphi_i$ (bottom), which leaves out $M$; then $X_k$ from
# the other side.

# %%
MX = M @ V
coef_M = Phi.T @ MX  # the M-orthogonal coefficients, all k at once
coef_plain = Phi.T @ V  # the original's xᵀφᵢ


def recon(k, plain=False):
    return Phi[:, :k] @ (coef_plain if plain else coef_M)[:k]


ks = [k for k in recon_ks if k <= k_max]
# The report's figure: both reconstructions from the first view; the other side of X_k is a
# figure of its own, for the notebook and the HTML edition.
images = [render.render(recon(k), F, view=views[0], size=(360, 540)) for k in ks]
images += [render.render(recon(k, plain=True), F, view=views[0], size=(360, 540)) for k in ks]
titles = [f"k = {k}" for k in ks] + ["no M"] * len(ks)  # a column's k is the one above
figures.panel(images, ncols=len(ks), titles=titles, path=f"{out_dir}/reconstructions.png",
              fontsize=27)
figures.show_in_notebook(f"{out_dir}/reconstructions.png")
figures.panel([render.render(recon(k), F, view=v, size=(360, 540)) for v in views[1:] for k in ks],
              ncols=len(ks), titles=[f"k = {k}" for k in ks] * (len(views) - 1),
              path=f"{out_dir}/reconstructions_other_side.png", fontsize=27)
figures.show_in_notebook(f"{out_dir}/reconstructions_other_side.png")

# %% [markdown]
# ## The eigenvectors and a reconstruction, to turn and zoom
# Drag to rotate, scroll to zoom; the menu at the top left switches the eigenvector. The colour
# map and its symmetric range are those of the eigenvector figure above; the second mesh is
# $X_k$ at the cut-off $k$ of the ringing comparison below, coloured by its distance to the
# input. Both are decimated for display only (said in their titles): every number is computed
# on the full mesh.

# %%
from IPython.display import display  # noqa: E402
from meshlap.report.view import view  # noqa: E402

view_modes = [j for j in (1, 2, 3, 10, 100) if j < k_max]
mode_view = view(V, F, {f"φ{j}": Phi[:, j] for j in view_modes}, cmap="RdBu_r", clip=(-c, c),
                 views=[*views, "iso"], title=f"{data.short_name}: eigenvectors (1/length)",
                 max_faces=view_max_faces)
assert all(np.allclose(mode_view.clips[f"φ{j}"], (-c, c)) for j in view_modes)
display(mode_view)
X_view = recon(cutoff_k)
display(view(X_view, F, {"distance to the input / diagonal":
                         np.linalg.norm(X_view - V, axis=1) / diag},
             views=[*views, "iso"], title=f"{data.short_name}: X_k, k = {cutoff_k}",
             max_faces=view_max_faces))

# %% [markdown]
# ## Error against k
# RMS vertex distance and one-sided Hausdorff distance (from every original vertex to the
# nearest reconstructed one), both over the bounding-box diagonal. For the sum without $M$ we
# also give its error after the best uniform scale about the centroid, since a renderer that
# frames the mesh hides a global scale: what is left is shape error.

# %%
k_grid = sorted({int(round(x)) for x in np.geomspace(1, k_max, 28)} | set(ks))


def errors_of(X, near=True):
    """RMS and one-sided Hausdorff over the diagonal. Both ways of the Hausdorff are exact:
    early-break search (``directed_hausdorff``) is fast when X lies near V (0.01-0.2 s), a KD-tree
    of X when X is far from V, as the sum without M is (0.06 s; 2 s the other way)."""
    d = np.linalg.norm(X - V, axis=1)
    if near:
        haus = directed_hausdorff(V, X, seed=0)[0]
    else:  # distinct points only: a KD-tree of n equal points (k = 1) cannot split
        haus = float(cKDTree(np.unique(X, axis=0)).query(V)[0].max())
    return float(np.sqrt(np.mean(d**2)) / diag), haus / diag


def best_scaled(X):
    c0, c1 = V.mean(axis=0), X.mean(axis=0)
    A, B = X - c1, V - c0
    s = float(np.sum(A * B) / np.sum(A * A)) if np.sum(A * A) > 0 else 0.0
    return c0 + s * A


curve = []
for k in k_grid:
    XM, Xp = recon(k), recon(k, plain=True)
    D = V - XM
    rms_M, haus_M = errors_of(XM)
    rms_p, haus_p = errors_of(Xp, near=False)
    rms_s, haus_s = errors_of(best_scaled(Xp))
    curve.append({"k": k, "m_norm": float(np.sqrt(np.sum(D * (M @ D)) / area) / diag),
                  "rms_M": rms_M, "hausdorff_M": haus_M, "rms_plain": rms_p,
                  "hausdorff_plain": haus_p, "rms_plain_scaled": rms_s,
                  "hausdorff_plain_scaled": haus_s})
G = Phi.T @ Phi
dG = np.sqrt(np.diag(G))
gram = {"norm2": float(np.linalg.norm(G - np.eye(k_max), 2)),
        "diag_min": float(dG.min() ** 2), "diag_max": float(dG.max() ** 2),
        "coherence": float(np.abs(G / np.outer(dG, dG) - np.eye(k_max)).max()),
        "mean_inverse_mass": float(np.mean(1.0 / M.diagonal()))}

fig = Figure(figsize=(6.3, 2.35))
ax = fig.subplots(1, 2)
kk = [r["k"] for r in curve]
ax[0].loglog(kk, [r["rms_M"] for r in curve], lw=1.4, label=r"$\Phi_k\Phi_k^\top M X$")
ax[0].loglog(kk, [r["rms_plain_scaled"] for r in curve], lw=1.4,
             label="no $M$, best scale")
ax[0].loglog(kk, [r["rms_plain"] for r in curve], ":", lw=1.2, color="0.4", label="no $M$")
ax[0].set_ylabel("RMS distance / diagonal")
ax[1].loglog(kk, [r["hausdorff_M"] for r in curve], lw=1.4)
ax[1].loglog(kk, [r["hausdorff_plain_scaled"] for r in curve], lw=1.4)
ax[1].loglog(kk, [r["hausdorff_plain"] for r in curve], ":", lw=1.2, color="0.4")
ax[1].set_ylabel("one-sided Hausdorff / diagonal")
for a in ax:
    a.set_xlabel("k")
    a.tick_params(labelsize=8)
    a.xaxis.label.set_size(8)
    a.yaxis.label.set_size(8)
ax[0].legend(fontsize=8, frameon=False)
fig.tight_layout()
figures.save_figure(fig, f"{out_dir}/error_vs_k.png")
figures.show_in_notebook(f"{out_dir}/error_vs_k.png")
gram

# %% [markdown]
# ## Hard cut-off against the heat kernel
# At equal smoothing: the heat time $t$ is chosen so that the low-pass removes as much of the
# signal ($M$-norm) as the cut-off at `cutoff_k`. Signal: the indicator of the upper half of the
# mesh (a step), where Gibbs ringing shows as values outside $[0, 1]$.

# %%
step = (V[:, 1] > np.median(V[:, 1])).astype(float)
lam_c = lam[cutoff_k - 1]
hard = spectral.spectral_filter(step, lam, Phi, M, lambda x: np.arange(x.size) < cutoff_k)


def m_norm(x):
    return float(np.sqrt(x @ (M @ x)))


target = m_norm(step - hard)
lo_t, hi_t = 0.0, 10.0 / max(lam_c, 1e-12)
for _ in range(60):  # bisection on t: the removed energy grows with t
    t = 0.5 * (lo_t + hi_t)
    heat = spectral.spectral_filter(step, lam, Phi, M, spectral.heat_response(t))
    lo_t, hi_t = (t, hi_t) if m_norm(step - heat) < target else (lo_t, t)
heat = spectral.spectral_filter(step, lam, Phi, M, spectral.heat_response(t))
ringing = {"k": cutoff_k, "t": t, "t_lambda_k": t * lam_c, "removed": target / m_norm(step),
           "hard_overshoot": float(hard.max() - 1), "hard_undershoot": float(-hard.min()),
           "heat_overshoot": float(max(heat.max() - 1, 0.0)),
           "heat_undershoot": float(max(-heat.min(), 0.0)),
           # the heat kernel is truncated at the computed modes: the weight of the last one
           "t_lambda_max": t * float(lam[-1]), "last_weight": float(np.exp(-t * lam[-1]))}
# How much the heat kernel's ringing owes to that truncation: the same t from fewer modes.
ringing["truncated"] = []
for share in truncation_shares:
    K = max(int(round(share * k_max)), cutoff_k + 1)
    h = spectral.spectral_filter(step, lam[:K], Phi[:, :K], M, spectral.heat_response(t))
    ringing["truncated"].append({"modes": K, "last_weight": float(np.exp(-t * lam[K - 1])),
                                 "overshoot": float(max(h.max() - 1, 0.0)),
                                 "undershoot": float(max(-h.min(), 0.0)),
                                 "max_change": float(np.abs(h - heat).max())})
# The same two filters on the coordinates, at the same t and k: their offset along the input's
# normals, where the cut-off's ringing shows as bands of alternating sign.
X_hard = recon(cutoff_k)
X_heat = spectral.spectral_filter(V, lam, Phi, M, spectral.heat_response(t))
normals = geometry.vertex_normals(V, F)
h_bar = float(np.sqrt(geometry.vertex_mean_squared_edge_length(V, F).mean()))
offsets = [np.sum((X - V) * normals, axis=1) / h_bar for X in (X_hard, X_heat)]
m_diag = M.diagonal()
for key, off in zip(("hard", "heat"), offsets, strict=True):
    ringing[f"{key}_outward_share"] = float(m_diag[off > 0].sum() / m_diag.sum())
    ringing[f"{key}_offset_rms"] = float(np.sqrt(np.sum(m_diag * off**2) / m_diag.sum()))
# Ringing measured without rewarding shrinkage: the share of the area where the filtered step
# leaves [0, 1], and where the largest overshoot sits (its distance from the step's edge).
from scipy.special import sici

excursion = {key: np.maximum(np.maximum(f - 1.0, -f), 0.0) for key, f in (("hard", hard),
                                                                          ("heat", heat))}
for key, ex in excursion.items():
    ringing[f"{key}_beyond_share"] = float(m_diag[ex > 0].sum() / m_diag.sum())
top_vertex = int(np.argmax(hard))
other = cKDTree(V[step != step[top_vertex]])
ringing["hard_overshoot_from_edge"] = float(other.query(V[top_vertex])[0] / h_bar)
ringing["hard_overshoot_p99"] = float(np.percentile(np.maximum(hard - 1.0, 0.0)[step > 0], 99))
ringing["gibbs_1d"] = float(sici(np.pi)[0] / np.pi - 0.5)  # Gibbs' overshoot of a unit jump
reach_ex = max(float(excursion["hard"].max()), 1e-12)
figures.field_figure([data, data], [excursion["hard"], excursion["heat"]],
                     f"{out_dir}/ringing_step.png",
                     titles=[f"cut-off, k = {cutoff_k}", "heat kernel"],
                     views=views[:1], cmap="magma_r", label="excursion max(f − 1, −f, 0)",
                     clips=[(0.0, reach_ex)] * 2, ncols=2, size=(420, 560), fontsize=17)
reach = float(np.percentile(np.abs(np.concatenate(offsets)), 98))
figures.field_figure([data, data], offsets, f"{out_dir}/ringing_shape.png",
                     titles=[f"cut-off, k = {cutoff_k}", "heat kernel"], views=views[:1],
                     cmap="RdBu_r", label="offset along the normal / h̄",
                     clips=[(-reach, reach)] * 2, ncols=2, size=(420, 560), fontsize=17)
ringing

# %% [markdown]
# ## The cost against the original's `eigs(which='SM')`
# The two runs started above, then, on a smaller mesh where it does finish, the same call at
# `finish_ks`. Every time compared is CPU seconds: `eigs` on one thread, `eigenbasis` summed
# over this process and its `workers` processes (its wall time is kept too). A capped run gives
# a lower bound on the ratio, cap over our CPU time, and no more. Timings go to `timings.json`
# (machine-dependent), not `results.json`.

# %%
def timed_eigenbasis(mesh_V, mesh_F, k, **kw):
    """Wall and CPU seconds of one eigenbasis, on one BLAS thread per process (as eigs runs):
    notebook 04 runs beside others in `make report`, and two spinning BLAS threads of this
    process took 3-5 times the CPU time of one at a load of 8 (armadillo, k = 10), one thread
    the same as on a quiet machine."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        t0, c0 = time.perf_counter(), cpu_seconds()
        spectral.eigenbasis(mesh_V, mesh_F, k, progress=False, **kw)
        return time.perf_counter() - t0, cpu_seconds() - c0


# The smaller mesh first, while the two capped runs still go on (CPU times are unaffected).
(fdata,) = experiments.load_meshes([finish_mesh])
finish = {"mesh": fdata.short_name, "vertices": len(fdata.V), "runs": []}
D_finish = scaled(fdata.V, fdata.F)
for k in finish_ks:
    run = experiments.CappedRun(original_eigs, D_finish, k, cap=4 * sm_cap_s).result()
    wall, cpu = timed_eigenbasis(fdata.V, fdata.F, k, workers=workers)
    finish["runs"].append({"k": k, "sm": {**run, "k": k}, "eigenbasis_s": wall,
                           "eigenbasis_cpu_s": cpu,
                           "ratio": None if run["seconds"] is None else run["seconds"] / cpu,
                           "ratio_lower_bound": None if run["seconds"] is not None
                           else run["capped_at"] / cpu})
sm_big, sm_small = (run.result() for run in original_runs)
for run, k in ((sm_big, k_max), (sm_small, sm_finish_k)):
    run["k"] = k
t_ours_small, cpu_ours_small = timed_eigenbasis(V, F, sm_finish_k)


def ratio(sm, cpu):
    """eigs' CPU time over ours, or, for a capped run, the lower bound cap / ours."""
    return {"ratio": None if sm["seconds"] is None else sm["seconds"] / cpu,
            "ratio_lower_bound": sm["capped_at"] / cpu if sm["seconds"] is None else None}


timings = {"vertices": len(V), "k": k_max, "eigenbasis_s": t_ours, "eigenbasis_cpu_s": cpu_ours,
           "workers": n_workers, "sm_at_k": {**sm_big, **ratio(sm_big, cpu_ours)},
           "sm_small": {**sm_small, **ratio(sm_small, cpu_ours_small)}, "small_k": sm_finish_k,
           "eigenbasis_small_s": t_ours_small, "eigenbasis_small_cpu_s": cpu_ours_small,
           "finish": finish, "cpu_load_1min": float(os.getloadavg()[0]),
           "eigenbasis_load_1min": float(timed["cpu_load_1min"])}
results.write_json(f"{out_dir}/timings.json", {"timings": timings,
                                               "display": results.display(timings)})
timings

# %% [markdown]
# The report's sentences that rest on these numbers, checked: on the report's own build a claim
# that fails stops it; on other meshes it is printed and recorded under "claims".

# %%
assert residual < 1e-10 and orthogonality < 1e-10  # eigenbasis checks its own answer
assert abs(lam[0]) < 1e-9 and checks["phi0_spread"] < 1e-8  # the constant first
errs = [r["m_norm"] for r in curve]
assert all(b <= a * (1 + 1e-9) for a, b in zip(errs, errs[1:], strict=False)), \
    "a projection's M-norm error cannot grow"
claims.check(all(r["safety"] > 10 and (r["top"] or r["count"] == r["found_below"])
                 and (not r["top"] or r["count"] >= k_max) for r in inertia),
             "at every shift the solver factors, the factor's backward error (with its rounding) "
             "is at least ten times below the smallest eigenvalue of the factored matrix, so the "
             "count is exact; below λ_k it equals the eigenvalues found",
             safety=[r["safety"] for r in inertia],
             counts=[[r["count"], r["found_below"]] for r in inertia])
claims.check(checks["floor_max"] < 0.5 * eigen_tol and residual < eigen_tol,
             "on this mesh the rounding floor is under tol at every pair, so tol alone decides",
             floor=checks["floor_max"], residual=residual)
rms = [r["rms_M"] for r in curve]
# the RMS weighs vertices equally, the M-norm by area: it need not fall at every k (the text says
# which it does here)
rms_monotone = all(b <= a * (1 + 1e-6) for a, b in zip(rms, rms[1:], strict=False))
claims.check(curve[-1]["rms_M"] < curve[0]["rms_M"] / 5,
             "with M the reconstruction error falls with k", first=curve[0]["rms_M"],
             last=curve[-1]["rms_M"])
best_plain = min(r["rms_plain_scaled"] for r in curve)
claims.check(curve[-1]["rms_plain_scaled"] > 1.3 * best_plain
             and curve[-1]["rms_plain_scaled"] > 5 * curve[-1]["rms_M"],
             "the original's sum gets worse at large k, even after the best uniform scale",
             best=best_plain, last=curve[-1]["rms_plain_scaled"], with_M=curve[-1]["rms_M"])
claims.check(gram["norm2"] > 10, "ΦᵀΦ is nowhere near I", norm2=gram["norm2"])
ring_hard = ringing["hard_overshoot"] + ringing["hard_undershoot"]
ring_heat = ringing["heat_overshoot"] + ringing["heat_undershoot"]
claims.check(ring_hard > 0.05 and ring_heat < 0.2 * ring_hard,
             "the cut-off rings, the heat kernel at equal smoothing hardly", hard=ring_hard,
             heat=ring_heat)
truncated = ringing["truncated"]
claims.check(all(r["overshoot"] + r["undershoot"] > ring_heat for r in truncated)
             and ring_heat < 10 * ringing["last_weight"] and ring_hard > 100 * ring_heat,
             "the heat kernel's small ringing is of the truncation's order and grows with fewer "
             "modes; the cut-off's is orders above it", heat=ring_heat,
             last_weight=ringing["last_weight"],
             fewer=[r["overshoot"] + r["undershoot"] for r in truncated])
claims.check(ringing["hard_outward_share"] > ringing["heat_outward_share"],
             "on the coordinates the cut-off overshoots outward over more of the surface",
             hard=ringing["hard_outward_share"], heat=ringing["heat_outward_share"])
for row in sphere_rows:
    for d in row["degrees"]:
        claims.check(d["multiplicity"] == 2 * d["l"] + 1 and d["count_below_next"] == (d["l"] + 1) ** 2,
                     "on icospheres the eigenvalues come in groups of 2l + 1, counted (l + 1)² "
                     "below each gap", level=row["level"], l=d["l"])
first, last = sphere_rows[0]["degrees"], sphere_rows[-1]["degrees"]
claims.check(all(b["max_rel_error"] < a["max_rel_error"] for a, b in zip(first[1:], last[1:],
                                                                         strict=True)),
             "each degree's error falls under refinement")
claims.check(0.5 < weyl_summary["ratio_tail_mean"] < 1.5, "the spectrum follows Weyl's law",
             ratio=weyl_summary["ratio_tail_mean"])
shown_counts = [nodal[str(j)] for j in shown]
nodal_at_bound = [j for j in shown if nodal[str(j)] == j + 1]
claims.check(all(n <= j + 1 for n, j in zip(shown_counts, shown, strict=True))
             and shown_counts[-1] < (shown[-1] + 1) / 4,
             "the nodal domains stay within Courant's bound i + 1 (some reach it), and only the "
             "last shown mode is far below it", counts=shown_counts, at_bound=nodal_at_bound)
claims.summary()["failed"]

# %%
results.save(out_dir, {
    "checks": checks, "inertia": inertia, "inertia_summary": inertia_summary,
    "weyl": weyl_summary, "sphere": sphere_rows,
    "curve": curve, "gram": gram, "ringing": ringing, "recon_ks": ks, "modes": shown,
    "nodal_domains": nodal, "nodal_at_bound": nodal_at_bound, "eigenvector_range": c,
    "best_plain_k": min(curve, key=lambda r: r["rms_plain_scaled"])["k"],
    "at_k_max": curve[-1], "claims": claims.summary(),
    # the M-norm error is not plotted: it lies on the RMS curve, within this relative distance
    "m_norm_vs_rms_max": max(abs(r["m_norm"] / r["rms_M"] - 1) for r in curve),
    "rms_monotone": rms_monotone,
}, meshes=[data.record], parameters=params)
