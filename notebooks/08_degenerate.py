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
# # 8 · When the cotangent Laplacian fails: degenerate meshes
#
# Slivers ("caps", an angle near 180°), needles (an angle near 0) and non-manifold edges give
# the cotangent Laplacian negative or huge weights. The intrinsic Delaunay operator
# (`operator="intrinsic"`, `meshlap.intrinsic`: Bobenko & Springborn 2007, made robust by
# Sharp & Crane 2020) flips edges on the edge lengths until every edge is Delaunay. Here both
# run on meshes made bad on purpose, with a known truth, and on the course meshes with the worst
# triangles; then one measurement for each of sections 4–7 says whether its findings change.

# %% tags=["parameters"]
quick = False
strict_claims = False
out_dir = "../figures/08_degenerate"
grid_n = 45  # vertices a side of the collapsed grid (above the dense eigen-solver's 1500)
quick_grid_n = 42
share = 0.1  # of the triangles collapsed, or made needles
cap_height = 1e-6  # what is left of a collapsed triangle's height, relative to its base
needle_ratio = 1e-3  # a needle's short edge over its old length
sphere_subdivisions = 4
quick_sphere_subdivisions = 3
book_pages = 3
book_n = 24
quick_book_n = 16
course = ["smoothing/fandisk_ns", "cow_manifold2"]
quick_course = []
noise_sigma = 0.1  # σ / h̄ of the normal noise the clean meshes get before smoothing
k = 20  # eigenpairs compared
dirichlet_draws = 5  # random 0/1 data sets for the maximum principle (the largest violation)
agree_rtol = 0.01  # an eigenvalue agrees with the reference within this relative error
explicit_iterations = 20
explicit_fraction = 0.9  # of each operator's stable step
implicit_lam_h2 = 1.0  # λ / h̄² of the refreshed implicit run
implicit_iterations = 10
# Sections 4–7: the mesh and setting of each section's central finding.
spectral_mesh = "armadillo"
quick_spectral_mesh = "procedural:bumpy-cube"
spectral_k = 20
smoothing_meshes = ["smoothing/fandisk_ns", "smoothing/plane_ns"]
quick_smoothing_meshes = ["procedural:sphere", "procedural:plane"]
original_lams = {"smoothing/fandisk_ns": [0.1, 1e-4, 1e-6], "smoothing/plane_ns": [0.1, 1e-4, 1e-6]}
quick_lam_multiples = [287.0, 0.287, 0.00287]  # quick: the λ of section 5 in its meshes' λs
implicit_lam = 1e-3  # section 6's middle λ on fandisk_ns, 10 refreshed steps
denoise_mesh = "bunny"
quick_denoise_mesh = "procedural:sphere"
denoise_alpha = 0.01
denoise_seeds = [0, 1]
denoise_methods = ["implicit", "explicit", "spectral"]

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import inspect
import math

import numpy as np
from meshlap import (
    curvature,
    degenerate,
    denoise,
    geometry,
    intrinsic,
    metrics,
    noise,
    operators,
    quality,
    smoothing,
    spectral,
    topology,
)
from meshlap.report import figures, results
from meshlap.report.claims import Claims
from meshlap.report.experiments import NamedMesh

try:  # Sharp's implementation, a development pin: compared with where it is installed
    import robust_laplacian
except ImportError:
    robust_laplacian = None
claims = Claims(strict=strict_claims)
OPS = ("cotan", "intrinsic")
if quick:
    grid_n, sphere_subdivisions, book_n = quick_grid_n, quick_sphere_subdivisions, quick_book_n
    course, spectral_mesh, denoise_mesh = quick_course, quick_spectral_mesh, quick_denoise_mesh
    smoothing_meshes = quick_smoothing_meshes


def procedural(name, V, F, **record):
    return NamedMesh(name, V, F, results.mesh_record(name, V, F, source="procedural", **record))


def pencil_step(C, M):
    """2/μ_max of −Cφ = μMφ by Lanczos (as `smoothing.stable_step(exact=True)`), for an operator
    built by hand; None where its weights are not finite (no mollification on a zero-area face)."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    if not np.all(np.isfinite(C.data)):
        return None
    r = 1.0 / np.sqrt(M.diagonal())
    D = sp.diags(r) @ (-C) @ sp.diags(r)
    v0 = np.cos(np.arange(D.shape[0]) * 0.7) + 1.5
    return 2.0 / float(spla.eigsh(D, k=1, which="LA", v0=v0, tol=1e-10,
                                  return_eigenvectors=False)[0])


# %% [markdown]
# ## The meshes
# A flat unit square (a jittered grid) with a tenth of its triangles collapsed onto an edge, so
# thin that what is left of their height is 10⁻⁶ of their base: $H = 0$, and the Laplacian's
# Neumann eigenvalues are $\pi^2(i^2 + j^2)$. A unit sphere with a tenth of its triangles made
# needles: $H = 1$, eigenvalues $l(l+1)$. Three such collapsed squares glued along one edge (a
# non-manifold "book": every spine edge has three faces). And the course meshes with the worst
# triangles.

# %%
Vg, Fg, caps = degenerate.collapsed_grid(nx=grid_n, ny=grid_n, share=share, height=cap_height)
Vs, Fs, needles = degenerate.needle_sphere(subdivisions=sphere_subdivisions, share=share,
                                           ratio=needle_ratio)
Vb, Fb = degenerate.book(pages=book_pages, n=book_n, share=share, height=cap_height)
data = [procedural("collapsed grid", Vg, Fg), procedural("needle sphere", Vs, Fs),
        procedural("book", Vb, Fb)] + experiments.load_meshes(course)
spine = np.arange(book_n)  # the book's spine vertices (its first page's x = −½ column)


def truth_H(m):
    """(vertices where H is known, its value) or None."""
    inner = topology.interior_mask(m.F, len(m.V))
    if m.name == "collapsed grid":
        return inner, 0.0
    if m.name == "needle sphere":
        return np.ones(len(m.V), dtype=bool), 1.0
    if m.name == "book":
        inner[spine] = False
        return inner, 0.0
    return None


def exact_spectrum(m):
    """The reference eigenvalues: exact, a refined clean mesh's, or the 1-to-4 refined mesh's."""
    if m.name == "collapsed grid":
        i, j = np.meshgrid(np.arange(k), np.arange(k))
        return np.sort((np.pi ** 2 * (i ** 2 + j ** 2)).ravel())[:k], "exact: π²(i² + j²)"
    if m.name == "needle sphere":
        return np.sort(np.concatenate([[l * (l + 1)] * (2 * l + 1) for l in range(8)]))[:k], \
            "exact: l(l + 1)"
    if m.name == "book":
        V, F = degenerate.book(pages=book_pages, n=2 * book_n - 1, share=0.0, jitter=0.0)
        return spectral.eigenbasis(V, F, k)[0], "a clean book, twice as fine"
    # A course mesh has no reference independent of the operator (a refined copy keeps the
    # bad triangles' shapes, and either operator on it favours itself): no count.
    return None, "none independent of the operator"


def agreeing(lam, ref):
    """How many of the first k eigenvalues are within agree_rtol of the reference's (None
    without a reference)."""
    if ref is None:
        return None
    scale = max(float(ref[1]) if len(ref) > 1 else 1.0, 1e-300)
    return int(np.sum(np.abs(lam - ref) <= agree_rtol * np.maximum(np.abs(ref), scale * 1e-3)))


# %% [markdown]
# ## Each mesh under both operators
# Negative weights and the maximum principle (harmonic interpolation of random 0/1 values at
# half the vertices, `quality.maximum_principle_violation`), the stable explicit step
# $\lambda_s = 2/\mu_{max}$, the mean curvature where it is known, the eigenbasis, an explicit
# run at each operator's $0.9\lambda_s$ (and the cotangent operator at the intrinsic step), and
# a refreshed implicit run.

# %%
rows = []
for m in data:
    h2 = float(geometry.vertex_mean_squared_edge_length(m.V, m.F).mean())
    T = intrinsic.intrinsic_delaunay(m.V, m.F)
    draws = [quality.dirichlet_sample(len(m.V), seed=seed) for seed in range(dirichlet_draws)]
    ref, ref_kind = exact_spectrum(m)
    known = truth_H(m)
    row = {"name": m.name, "short": m.short_name, "vertices": len(m.V), "faces": len(m.F),
           "h2": h2, "flips": T.flips, "mollify_delta_over_h": T.delta / np.sqrt(h2),
           "max_angle": float(np.degrees(geometry.face_angles(m.V, m.F).max())),
           "min_angle": float(np.degrees(geometry.face_angles(m.V, m.F).min())),
           "reference": ref_kind}
    for op in OPS:
        C, M = operators.laplace_beltrami(m.V, m.F, operator=op)
        nw = quality.negative_weights(C)
        r = {"negative": nw.count, "negative_share": nw.share, "negative_percent": 100 * nw.share,
             "most_negative": nw.most_negative,
             "max_principle": max(quality.maximum_principle_violation(C, fixed, values)
                                  for fixed, values in draws),
             "stable_step": smoothing.stable_step(m.V, m.F, operator=op, exact=True)}
        r["stable_over_h2"] = r["stable_step"] / h2
        if known is not None:
            where, value = known
            err = np.abs(curvature.mean_curvature(m.V, m.F, operator=op)[where] - value)
            r["H_error_median"], r["H_error_max"] = float(np.median(err)), float(err.max())
        try:
            lam, Phi = spectral.eigenbasis(m.V, m.F, k, operator=op)
            r["eigen_check"], r["eigen_agree"] = True, agreeing(lam, ref)
            # The check accepts a residual above its tol only under the rounding floor of
            # evaluating it, which the caps' huge weights raise.
            r["eigen_residual"] = spectral.eigen_errors(m.V, m.F, lam, Phi, operator=op)[0]
            r["eigen_floor"] = float(spectral.residual_floor(m.V, m.F, lam, Phi,
                                                             operator=op).max())
        except RuntimeError as exc:
            r["eigen_check"], r["eigen_agree"], r["eigen_error"] = False, None, str(exc)
        row[op] = r
    row["stable_ratio"] = row["intrinsic"]["stable_step"] / row["cotan"]["stable_step"]
    # What the flips do and what the mollification does, apart: the stable step of the
    # mollified cover without flips, and of the flipped cover without mollification.
    for part, kw in (("mollified_only", dict(flip=False)), ("flipped_only", dict(mollify=0.0))):
        Cp, Mp = intrinsic.intrinsic_delaunay(m.V, m.F, **kw).matrices()
        step = pencil_step(Cp, Mp)
        row[part] = {"stable_ratio": None if step is None else step / row["cotan"]["stable_step"],
                     "negative": quality.negative_weights(Cp).count}
        if known is not None and step is not None:  # H = ½‖M⁻¹Cx‖, as curvature.mean_curvature
            where, value = known
            Hp = 0.5 * np.linalg.norm((Cp @ m.V) / Mp.diagonal()[:, None], axis=1)
            err = np.abs(Hp[where] - value)
            row[part]["H_error_median"], row[part]["H_error_max"] = (float(np.median(err)),
                                                                     float(err.max()))
    if robust_laplacian is not None:  # the reference implementation, same mollification
        L, _ = robust_laplacian.mesh_laplacian(m.V, m.F, intrinsic.MOLLIFY)
        C, _ = operators.laplace_beltrami(m.V, m.F, operator="intrinsic")
        row["robust_laplacian_diff"] = float(abs(C + L).max() / abs(L).max())
    rows.append(row)
[(r["short"], r["cotan"]["negative"], r["cotan"]["stable_over_h2"],
  r["intrinsic"]["stable_over_h2"], r["cotan"]["eigen_check"]) for r in rows]

# %% [markdown]
# ### Explicit smoothing at each step, and a refreshed implicit run
# The clean meshes get normal noise of σ = 0.1 h̄ first (fandisk_ns is noisy already); the
# explicit runs hold the operator (section 5's linear diffusion), 20 steps; the implicit run
# refreshes it every step (the curvature flow of section 6, volume kept).

# %%
explicit_runs, shown = [], {}
for m, row in zip(data, rows, strict=True):
    Vn = m.V if m.name == "smoothing/fandisk_ns" else noise.add_gaussian_noise(
        m.V, m.F, noise_sigma, relative_to="edge", direction="normal", seed=0)
    d0, h = metrics.mean_dihedral_angle(Vn, m.F), np.sqrt(row["h2"])
    area = operators.mass_matrix(m.V, m.F).diagonal()  # of the clean (flat) mesh
    # The steps of the mesh being smoothed, the noisy one: noise lifts a cap's apex out of the
    # plane, so its cotangent step is far larger than the clean mesh's (which the table gives).
    noisy_step = {op: smoothing.stable_step(Vn, m.F, operator=op, exact=True) for op in OPS}
    row["noisy_stable_over_h2"] = {op: noisy_step[op] / row["h2"] for op in OPS}
    for op, at in (("cotan", "cotan"), ("intrinsic", "intrinsic"), ("cotan", "intrinsic")):
        lam = explicit_fraction * noisy_step[at]
        try:
            P = smoothing.explicit(Vn, m.F, lam, explicit_iterations, update=False, operator=op)
            run = {"dihedral_ratio": metrics.mean_dihedral_angle(P, m.F) / d0,
                   # the grid's truth is the plane z = 0: the RMS height over the surface
                   # (area-weighted, the L² norm of z), which the caps' near-vertical dihedral
                   # angles do not enter and a spike on a vertex of tiny area barely does
                   "height_ratio": float(np.sqrt(area @ P[:, 2] ** 2 / (area @ Vn[:, 2] ** 2)))
                   if m.name == "collapsed grid" else None,
                   "largest_move": float(np.linalg.norm(P - Vn, axis=1).max()) / h,
                   "diverged_at": None}
        except smoothing.SmoothingError as err:  # caught by the divergence check (or overflow)
            P = err.last
            run = {"dihedral_ratio": None, "height_ratio": None,
                   "largest_move": float(np.linalg.norm(P - Vn, axis=1).max()) / h,
                   "diverged_at": err.iteration}
        explicit_runs.append({"name": m.name, "operator": op, "step_of": at, "lam": lam, **run})
        if m.name == "collapsed grid":
            shown[(op, at)] = (Vn, P)
    N0 = geometry.face_normals(m.V, m.F)
    for op in OPS:
        try:
            P = smoothing.implicit(m.V, m.F, implicit_lam_h2 * row["h2"], implicit_iterations,
                                   operator=op)
            N1 = geometry.face_normals(P, m.F)
            row[op]["implicit_inverted"] = float(np.mean(np.einsum("ij,ij->i", N0, N1) < 0))
            row[op]["implicit_failed"] = None
        except smoothing.SmoothingError as err:
            row[op]["implicit_inverted"], row[op]["implicit_failed"] = None, err.iteration
explicit_runs

# %% [markdown]
# The noisy collapsed grid after the explicit runs, coloured by height over h̄ on its flat
# positions (each operator at its step of the noisy grid): the cotangent operator smooths a
# little, the cotangent operator at the intrinsic step grows spikes at the caps (until the
# divergence check stops it), the intrinsic operator at its own step smooths most.

# %%
grid_row = rows[0]
h = np.sqrt(grid_row["h2"])
panels = [("cotan", "cotan"), ("cotan", "intrinsic"), ("intrinsic", "intrinsic")]
cross = next(r for r in explicit_runs if r["name"] == "collapsed grid"
             and r["operator"] == "cotan" and r["step_of"] == "intrinsic")
titles = ["cotangent, its $\\lambda_s$", "cotangent, intrinsic $\\lambda_s$" + (
    f" (step {cross['diverged_at']})" if cross["diverged_at"] else ""),
    "intrinsic, its $\\lambda_s$"]
fields = [shown[p][1][:, 2] / h for p in panels]
clip = float(np.percentile(np.abs(shown[("intrinsic", "intrinsic")][0][:, 2]), 99)) / h
figures.field_figure([(Vg, Fg)] * 3, fields, f"{out_dir}/explicit.png", titles=titles,
                     label=f"height z / h̄ (noise σ = {noise_sigma} h̄)",
                     views=["front"], cmap="coolwarm", clips=[(-clip, clip)] * 3, ncols=3)

# %% [markdown]
# The same runs to turn and zoom (the menu at the top left switches the run).

# %%
from meshlap.report.view import view

view(Vg, Fg, {t: dict(values=f, cmap="coolwarm", clip=(-clip, clip))
              for t, f in zip(titles, fields, strict=True)},
     views=["front", "iso"], title="collapsed grid, height / h̄ after 20 explicit steps")

# %% [markdown]
# ## The summary figure
# Per mesh: the share of negative weights (the intrinsic operator has none), the stable step in
# units of h̄², and how many of the first k eigenvalues agree with the reference.

# %%
import matplotlib.pyplot as plt

names = [r["short"] for r in rows]
x = np.arange(len(rows))
# two panels: the eigenvalue counts are in the table (a bar of "k of k" says nothing)
fig, axes = plt.subplots(1, 2, figsize=(6.5, 2.3))
colours = {"cotan": "#d95f02", "intrinsic": "#1b9e77"}
for j, op in enumerate(OPS):
    off = (j - 0.5) * 0.38
    shares = [100 * r[op]["negative_share"] for r in rows]
    axes[0].bar(x + off, shares, 0.38, color=colours[op], label=op)
    for xi, v in zip(x, shares, strict=True):
        if v == 0:  # a bar of height 0 is invisible: say so
            axes[0].text(xi + off, 0, "0", ha="center", va="bottom", fontsize=7,
                         color=colours[op])
    axes[1].bar(x + off, [r[op]["stable_over_h2"] for r in rows], 0.38, color=colours[op])
axes[0].set_ylabel("negative weights (%)", fontsize=8)
axes[1].set_yscale("log")
axes[1].set_ylabel("stable step $\\lambda_s / \\bar h^2$", fontsize=8)
for ax in axes:
    ax.set_xticks(x, names, rotation=35, ha="right", fontsize=7)
    ax.tick_params(axis="y", labelsize=7)
handles, labels = axes[0].get_legend_handles_labels()
fig.legend(handles, labels, loc="upper center", ncol=2, fontsize=8, frameon=False)
fig.tight_layout(rect=(0, 0, 1, 0.92))
figures.save_figure(fig, f"{out_dir}/summary.png")
plt.close(fig)

# %% [markdown]
# ## Do sections 4–7 change?
# One measurement each, on the section's own mesh and setting.

# %%
sections = {}
# 4: the spectrum of the section's mesh.
(sm,) = experiments.load_meshes([spectral_mesh])
lam_c = spectral.eigenbasis(sm.V, sm.F, spectral_k)[0]
lam_i = spectral.eigenbasis(sm.V, sm.F, spectral_k, operator="intrinsic")[0]
sections["spectral"] = {
    "mesh": sm.short_name, "k": spectral_k, "flips": intrinsic.intrinsic_delaunay(sm.V, sm.F).flips,
    "negative": quality.negative_weights(operators.cotan_matrix(sm.V, sm.F)).count,
    "max_rel_diff": float(np.max(np.abs(lam_i[1:] - lam_c[1:]) / lam_c[1:]))}
# 5: the original's λ against each operator's stable step.
smooth_data = experiments.load_meshes(smoothing_meshes)
if quick:
    smooth_data = experiments.with_noise(smooth_data, 0.25)
rows5 = []
for m in smooth_data:
    ls = {op: smoothing.stable_step(m.V, m.F, operator=op, exact=True) for op in OPS}
    # section 5's λ on its meshes; elsewhere the same multiples of the cotan λs as in quick
    lams = (original_lams[m.name] if m.name in original_lams and not quick
            else [ls["cotan"] * x for x in quick_lam_multiples])
    rows5.append({"mesh": m.short_name, "ratio": ls["intrinsic"] / ls["cotan"],
                  "lams": lams, "over_cotan": [lam / ls["cotan"] for lam in lams],
                  "over_intrinsic": [lam / ls["intrinsic"] for lam in lams],
                  "same_side": all((lam > ls["cotan"]) == (lam > ls["intrinsic"])
                                   for lam in lams)})
sections["explicit"] = {"meshes": rows5, "ratio_min": min(r["ratio"] for r in rows5),
                        "ratio_max": max(r["ratio"] for r in rows5),
                        "same_side": all(r["same_side"] for r in rows5)}
# 6: section 6's refreshed implicit run on its first mesh, with either operator.
m6 = smooth_data[0]
lam6 = (implicit_lam if m6.name in original_lams and not quick
        else 3.0 * smoothing.stable_step(m6.V, m6.F, exact=True))
P6 = {op: smoothing.implicit(m6.V, m6.F, lam6, implicit_iterations, operator=op) for op in OPS}
h6 = float(np.sqrt(geometry.vertex_mean_squared_edge_length(m6.V, m6.F).mean()))
move = {op: float(np.linalg.norm(P6[op] - m6.V, axis=1).mean()) / h6 for op in OPS}
sections["implicit"] = {"mesh": m6.short_name, "lam": lam6, "iterations": implicit_iterations,
                        "move_cotan": move["cotan"], "move_intrinsic": move["intrinsic"],
                        "apart": float(np.linalg.norm(P6["cotan"] - P6["intrinsic"],
                                                      axis=1).mean()) / h6}
# 7: blind denoising of the section's mesh, vertex RMS with either operator.
(m7,) = experiments.load_meshes([denoise_mesh])
rms = {method: {op: [] for op in OPS} for method in denoise_methods}
for seed in denoise_seeds:
    Vn = noise.add_gaussian_noise(m7.V, m7.F, denoise_alpha, seed=seed)
    for method in denoise_methods:
        for op in OPS:
            P = denoise.denoise(Vn, m7.F, method, operator=op)
            rms[method][op].append(metrics.vertex_rms(P, m7.V))
ratios = {method: float(np.mean(rms[method]["intrinsic"]) / np.mean(rms[method]["cotan"]))
          for method in denoise_methods}
sections["denoising"] = {"mesh": m7.short_name, "alpha": denoise_alpha,
                         "seeds": len(denoise_seeds), "ratios": ratios,
                         "ratio_min": min(ratios.values()), "ratio_max": max(ratios.values())}
sections

# %% [markdown]
# The claims the section's text makes, checked on these numbers.

# %%
by = {r["name"]: r for r in rows}
for r in rows:
    claims.check(r["intrinsic"]["negative"] == 0, "the intrinsic operator has no negative weight",
                 mesh=r["name"], count=r["intrinsic"]["negative"])
    claims.check(r["cotan"]["negative"] > 0, "the cotangent operator has negative weights",
                 mesh=r["name"], count=r["cotan"]["negative"])
    claims.check(r["intrinsic"]["max_principle"] < 1e-12,
                 "harmonic interpolation keeps the maximum principle with the intrinsic operator",
                 mesh=r["name"], violation=r["intrinsic"]["max_principle"])
caps_meshes = [r for r in rows if r["name"] != "needle sphere"]
for r in caps_meshes:
    claims.check(r["intrinsic"]["stable_step"] > r["cotan"]["stable_step"],
                 "the intrinsic stable step is larger on every mesh with caps and obtuse fans",
                 mesh=r["name"], cotan=r["cotan"]["stable_step"],
                 intrinsic=r["intrinsic"]["stable_step"])
for name in ("collapsed grid", "book"):
    r = by[name]
    claims.check(r["flipped_only"]["stable_ratio"] > 0.95 * r["stable_ratio"]
                 and r["mollified_only"]["stable_ratio"] < 0.2 * r["stable_ratio"]
                 and r["mollified_only"]["negative"] > 0,
                 "the flips make most of the intrinsic stable step, the mollification alone "
                 "far less of it",
                 mesh=name, full=r["stable_ratio"], flips=r["flipped_only"]["stable_ratio"],
                 mollified=r["mollified_only"]["stable_ratio"])
for name in ("collapsed grid", "book"):
    r = by[name]
    claims.check(r["mollified_only"]["H_error_median"] > 10 * r["flipped_only"]["H_error_median"]
                 and r["flipped_only"]["H_error_max"] > 0.5 * r["intrinsic"]["H_error_max"],
                 "the median error of H comes from the mollification",
                 mesh=name, mollified=r["mollified_only"], flipped=r["flipped_only"])
run = {(e["name"], e["operator"], e["step_of"]): e for e in explicit_runs}
claims.check(run[("collapsed grid", "cotan", "cotan")]["height_ratio"]
             > 2 * run[("collapsed grid", "intrinsic", "intrinsic")]["height_ratio"],
             "each at its own step, the intrinsic operator removes far more of the grid's noise",
             cotan=run[("collapsed grid", "cotan", "cotan")]["height_ratio"],
             intrinsic=run[("collapsed grid", "intrinsic", "intrinsic")]["height_ratio"])
claims.check(by["collapsed grid"]["noisy_stable_over_h2"]["cotan"]
             > 100 * by["collapsed grid"]["cotan"]["stable_over_h2"],
             "noise lifts the caps: the noisy grid's cotangent step is far larger than the clean's")
eigen_tol = inspect.signature(spectral.eigenbasis).parameters["tol"].default
grid = by["collapsed grid"]
# A check that failed leaves no residual (``eigen_error`` instead): NaN fails the claims below.
eig = {op: {key: grid[op].get(key, math.nan) for key in ("eigen_residual", "eigen_floor")}
       for op in OPS}
claims.check(grid["cotan"]["eigen_check"] and grid["intrinsic"]["eigen_check"],
             "on the collapsed grid both eigenbases pass their checks")
claims.check(eigen_tol < eig["cotan"]["eigen_residual"] <= eig["cotan"]["eigen_floor"],
             "the cotangent one only by the allowance for rounding: its residual is above tol "
             "and under its floor", residual=eig["cotan"]["eigen_residual"],
             floor=eig["cotan"]["eigen_floor"])
claims.check(eig["intrinsic"]["eigen_residual"] <= eigen_tol
             and eig["intrinsic"]["eigen_floor"] < 1e-3 * eig["cotan"]["eigen_floor"],
             "the intrinsic one within tol, its floor a thousand times lower",
             residual=eig["intrinsic"]["eigen_residual"], floor=eig["intrinsic"]["eigen_floor"])
claims.check(by["needle sphere"]["intrinsic"]["H_error_max"]
             < by["needle sphere"]["cotan"]["H_error_max"],
             "the needle sphere's mean curvature is nearer 1 with the intrinsic operator")
for name in ("collapsed grid", "book"):
    claims.check(by[name]["cotan"]["H_error_max"] < 1e-6,
                 "on the flat grid and book the cotangent mean curvature is exact",
                 mesh=name, error=by[name]["cotan"]["H_error_max"])
    claims.check(by[name]["intrinsic"]["H_error_max"] > 1e-3,
                 "and the intrinsic one is not", mesh=name,
                 error=by[name]["intrinsic"]["H_error_max"])
claims.check(sections["implicit"]["apart"] < 0.05,
             "section 6's refreshed implicit run barely changes", apart=sections["implicit"]["apart"])
claims.check(sections["spectral"]["max_rel_diff"] < 0.01,
             "section 4's eigenvalues change by less than 1 %",
             diff=sections["spectral"]["max_rel_diff"])
claims.check(sections["explicit"]["same_side"],
             "every λ of section 5 stays on the same side of the stable step")
claims.check(0.9 < sections["denoising"]["ratio_min"] and sections["denoising"]["ratio_max"] < 1.1,
             "the blind vertex RMS of the denoising test changes by less than 10 %", **ratios)
claims.check(by["needle sphere"]["noisy_stable_over_h2"]["intrinsic"]
             < by["needle sphere"]["noisy_stable_over_h2"]["cotan"],
             "on the noisy needle sphere the intrinsic stable step is the smaller",
             **by["needle sphere"]["noisy_stable_over_h2"])

if robust_laplacian is not None:
    worst = max(r["robust_laplacian_diff"] for r in rows)
    claims.check(worst < 1e-9, "the intrinsic operator agrees with robust_laplacian", diff=worst)

# %%
results.save(out_dir, {
    "meshes": rows, "explicit": explicit_runs, "sections": sections,
    "settings": {"share": share, "cap_height": cap_height, "needle_ratio": needle_ratio,
                 "k": k, "agree_rtol": agree_rtol, "agree_percent": 100 * agree_rtol,
                 "eigen_tol": inspect.signature(spectral.eigenbasis).parameters["tol"].default,
                 "noise_sigma": noise_sigma,
                 "explicit_iterations": explicit_iterations,
                 "explicit_fraction": explicit_fraction, "implicit_lam_h2": implicit_lam_h2,
                 "implicit_iterations": implicit_iterations, "mollify": intrinsic.MOLLIFY,
                 "flip_tolerance": intrinsic.DELAUNAY_EPS, "grid_n": grid_n,
                 "book_pages": book_pages, "book_n": book_n,
                 "sphere_subdivisions": sphere_subdivisions, "dirichlet_draws": dirichlet_draws},
    "robust_laplacian_diff_max": (max(r["robust_laplacian_diff"] for r in rows)
                                  if robust_laplacian is not None else None),
    "claims": claims.summary(),
}, meshes=[m.record for m in data], parameters=params, seed=0)
