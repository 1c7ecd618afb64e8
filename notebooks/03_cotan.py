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
# # 3 · The cotangent Laplace–Beltrami operator
#
# $L = M^{-1}C$ with $C_{ij} = \tfrac12(\cot\alpha_{ij} + \cot\beta_{ij})$ and $M$ the lumped
# (diagonal) mass matrix; $Lx = -2Hn$, so $H = \tfrac12\|Lx\|$. We compare it with the uniform
# operator, measure how the choice of vertex area matters, and treat the boundary.

# %% tags=["parameters"]
quick = False
out_dir = "../figures/03_cotan"
meshes = ["bumpy-cube-small", "bumpy-cube", "bunny", "camel", "cow_manifold2",
          "cow_small_manifold2", "cube", "dragon_substitute", "lilium_s", "curvatures/plane"]
quick_meshes = ["procedural:bumpy-cube", "procedural:torus", "procedural:ellipsoid",
                "procedural:sphere", "procedural:plane"]
# Per-mesh settings; None derives them from `meshes`, for the report and for anyone's meshes:
compare = None  # the ratio figure: the agreement table's two lowest and two highest ρ(H_u, H)
open_meshes = None  # the boundary cells: every mesh of `meshes` with a boundary
quick_open_meshes = ["procedural:plane", "procedural:cylinder"]
views = ["iso"]
percentile = 98.0
min_statistics_vertices = 100
log_floor = 1e-8  # relative to each mesh's largest H: below it a log scale would colour round-off
sphere_levels = [2, 3, 4, 5]
timing_torus = [100, 50]  # nu × nv grid: 10,000 faces
quick_timing_torus = [40, 25]
timing_repeats = [3, 7]  # calls of each loop and of each vectorised function (min and median)
lattice_sizes = [8, 16, 32, 64]  # equilateral patches of k × k cells: the half-hexagon boundary
open_ellipsoid = {"levels": [3, 4, 5], "cut_z": 0.3}  # the ellipsoid cut below the height cut_z
strict_claims = False  # True on the report's build: a claim of the text that fails stops it

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import itertools
import time

import matplotlib.pyplot as plt
import numpy as np
from meshlap import curvature, geometry, operators, shapes, topology
from meshlap._coursework import cotan_loop, gaussian_loop, uniform_loop
from meshlap.report import colors, figures, results, schematics
from meshlap.report.claims import Claims

claims = Claims(strict=strict_claims)
if quick:
    meshes, timing_torus = quick_meshes, quick_timing_torus
    open_meshes = quick_open_meshes if open_meshes is None else open_meshes
    lattice_sizes = lattice_sizes[:3]
data = experiments.load_meshes(meshes)
by_name = {m.name: m for m in data}


def named(names):
    """The meshes of `names`, those of `meshes` without loading them twice."""
    return [by_name.get(n) or experiments.load_meshes([n])[0] for n in names]

# %% [markdown]
# The angles of the cotangent weight, and the two vertex areas on an obtuse triangle.

# %%
schematics.schematic_figure(["cotan", "obtuse"], f"{out_dir}/weights.png", width_in=6.0)

# %% [markdown]
# ## Cotangent mean curvature on every mesh

# %%
H_c = [curvature.mean_curvature(m.V, m.F, laplacian="cotan", mass="voronoi") for m in data]
# What round-off leaves on a flat mesh (all vertices in one plane): its interior H.
flat_interior = {}
for m, h in zip(data, H_c, strict=True):
    spread = np.linalg.svd(m.V - m.V.mean(axis=0), compute_uv=False)
    inner = ~topology.boundary_vertices(m.F, len(m.V))
    if spread[-1] <= 1e-12 * spread[0] and inner.any():
        flat_interior[m.name] = float(h[inner].max())
# The coursework's Section 3 clip, cut_value = [-5, 5]: the share of vertices it saturates, on
# the meshes where it saturates more than half
clip5 = {m.short_name: float(np.mean(np.abs(h) > 5.0)) for m, h in zip(data, H_c, strict=True)}
coursework_clip5 = {k: v for k, v in clip5.items() if v > 0.5}
# A panel that would show nothing is left out: a constant H (the cube's eight equal vertices),
# or a flat mesh, whose only nonzero values are the boundary artefact of the boundary figure.
shown = [k for k, (m, h) in enumerate(zip(data, H_c, strict=True))
         if not colors.is_constant(h) and m.name not in flat_interior]
H_left_out = [m.name for k, m in enumerate(data) if k not in shown]
if H_left_out:
    print(f"{', '.join(H_left_out)}: constant or flat, left out of the H figure")
ranges_H = figures.field_figure([data[k] for k in shown], [H_c[k] for k in shown],
                                f"{out_dir}/cotan_mean_curvature.png", views=views,
                                label=r"cotangent mean curvature $H = \frac{1}{2}\Vert Lx\Vert$",
                                percentile=percentile, scale="log",
                                floor=[log_floor * float(H_c[k].max()) for k in shown])

# %% [markdown]
# ## Uniform against cotangent
# The rank correlation measures how much the two agree on *where* the surface is curved,
# independently of units. The figure shows what neither field alone does: their ratio
# $H_u/(H\bar h^2)$ at every vertex, $\tfrac14$ on a regular patch.

# %%
rank = lambda x: np.argsort(np.argsort(x))  # noqa: E731
spearman = lambda x, y: float(np.corrcoef(rank(x), rank(y))[0, 1])  # noqa: E731
agreement, skipped = [], []
for m in data:
    interior = ~topology.boundary_vertices(m.F, len(m.V))
    if interior.sum() < min_statistics_vertices:  # too few for a rank correlation (cube, plane)
        skipped.append(m.short_name)
        continue
    Hu = curvature.mean_curvature(m.V, m.F, laplacian="uniform")[interior]
    Hc = curvature.mean_curvature(m.V, m.F, laplacian="cotan")[interior]
    h2 = geometry.vertex_mean_squared_edge_length(m.V, m.F)[interior]
    agreement.append({"name": m.name, "spearman": spearman(Hu, Hc),
                      "spearman_Hu_h2": spearman(Hu, h2), "spearman_H_h2": spearman(Hc, h2)})

# Across the meshes: which column tracks the agreement ρ(H_u, H)? (Spearman over the meshes)
columns_vs_agreement = None
if len(agreement) >= 4:
    rho_col = lambda key: spearman([a["spearman"] for a in agreement],  # noqa: E731
                                   [a[key] for a in agreement])
    columns_vs_agreement = {"Hu_h2": rho_col("spearman_Hu_h2"), "H_h2": rho_col("spearman_H_h2")}


def permutation_p(x, y, *, exact_up_to=8, draws=40320, seed=0):
    """Two-sided p-value of Spearman's ρ(x, y) under random pairing of the values.

    Exact (all n! pairings) for n <= ``exact_up_to``, else ``draws`` random pairings.
    """
    rx, ry = rank(np.asarray(x)), rank(np.asarray(y))
    n = len(rx)
    if n <= exact_up_to:
        perms = np.array(list(itertools.permutations(range(n))))
    else:
        perms = np.random.default_rng(seed).permuted(np.tile(np.arange(n), (draws, 1)), axis=1)
    cx, cy = rx - rx.mean(), ry[perms] - ry.mean()
    rho = cy @ cx / np.sqrt((cx @ cx) * np.einsum("ij,ij->i", cy, cy))
    observed = abs(spearman(x, y))
    return float(np.mean(np.abs(rho) >= observed - 1e-12))


if columns_vs_agreement is not None:
    agree = [a["spearman"] for a in agreement]
    columns_vs_agreement.update({
        "Hu_h2_p": permutation_p(agree, [a["spearman_Hu_h2"] for a in agreement]),
        "H_h2_p": permutation_p(agree, [a["spearman_H_h2"] for a in agreement]),
        "meshes": len(agreement), "exact": len(agreement) <= 8})

if compare is None:  # the two meshes of the table where the operators agree least, two most
    by_rho = [a["name"] for a in sorted(agreement, key=lambda a: a["spearman"])]
    compare = by_rho if len(by_rho) <= 4 else by_rho[:2] + by_rho[-2:]
if skipped:
    print(f"{', '.join(skipped)}: fewer than {min_statistics_vertices} interior vertices, "
          "left out of the rank correlations")
ratio_meshes, ratio_fields = [], []
for m in named(compare):
    Hu = curvature.mean_curvature(m.V, m.F, laplacian="uniform")
    Hc = curvature.mean_curvature(m.V, m.F, laplacian="cotan")
    h2 = geometry.vertex_mean_squared_edge_length(m.V, m.F)
    ratio_meshes.append(m)
    ratio_fields.append(Hu / np.maximum(Hc * h2, 1e-300))
if ratio_meshes:  # the black line on each bar: the 1/4 of a regular patch
    figures.field_figure(ratio_meshes, ratio_fields, f"{out_dir}/uniform_vs_cotan.png",
                         views=["iso"], label=r"ratio $H_u\,/\,(H\,\bar{h}^2)$",
                         percentile=percentile, scale="log", ncols=min(4, len(ratio_meshes)),
                         marks=[0.25])
agreement

# %% [markdown]
# The first three compared meshes to turn and zoom: the cotangent $H$ and the ratio
# $H_u/(H\bar h^2)$, with the colours and ranges of the figures above (the menu at the top left
# switches the field).

# %%
from IPython.display import display
from meshlap.report.view import view

for m, ratio in list(zip(ratio_meshes, ratio_fields, strict=True))[:3]:
    Hm = curvature.mean_curvature(m.V, m.F, laplacian="cotan", mass="voronoi")  # as H_c
    display(view(m.V, m.F, {
        "H (log scale)": dict(values=Hm, scale="log", percentile=percentile,
                              floor=log_floor * float(Hm.max())),
        "H_u / (H h̄²) (log scale)": dict(values=ratio, scale="log", percentile=percentile)},
        views=["iso", "front", "top"], title=m.short_name))

# %% [markdown]
# ## Which vertex area? Sphere of radius 1
# Barycentric cells (one third of each adjacent face) against the mixed Voronoi cells of Meyer et
# al. (2003), on icospheres of growing resolution.

# %%
sphere_rows = []
for level in sphere_levels:
    V, F = shapes.sphere(radius=1.0, subdivisions=level)
    row = {"level": level, "vertices": len(V)}
    for mass in ("voronoi", "barycentric"):
        H = curvature.mean_curvature(V, F, mass=mass)
        K = curvature.gaussian_curvature(V, F, mass=mass)
        row[mass] = {"H_max_rel": float(np.max(np.abs(H - 1.0))),
                     "K_max_rel": float(np.max(np.abs(K - 1.0)))}
    sphere_rows.append(row)
# Where the barycentric error sits: the 12 valence-5 vertices, where a third of the adjacent
# area is not the Voronoi cell the cotangent sum measures.
valence = np.bincount(F.ravel(), minlength=len(V))
err_b = np.abs(curvature.mean_curvature(V, F, mass="barycentric") - 1.0)
area_b = operators.mass_matrix(V, F, mass="barycentric").diagonal()
area_v = operators.mass_matrix(V, F, mass="voronoi").diagonal()
five = valence == 5
errK_b = np.abs(curvature.gaussian_curvature(V, F, mass="barycentric") - 1.0)
valence5 = {"count": int(five.sum()), "H_err_at_valence5": float(err_b[five].max()),
            "H_err_elsewhere": float(err_b[~five].max()),
            "area_ratio_at_valence5": float(np.median(area_b[five] / area_v[five])),
            "K_err_at_valence5": float(errK_b[five].max()),
            # section 2's K_i/K = A°/A_i with Ŝ = I on the sphere: A° the Voronoi cell here
            "K_err_predicted": float(np.max(np.abs(area_v[five] / area_b[five] - 1.0)))}
sphere_rows, valence5

# %% [markdown]
# ## The boundary
# At a boundary vertex the one-ring is cut: the cotangent sum misses the weights of the faces that
# are not there, so $Lx$ points into the mesh even on a flat plane, where $H$ should be $0$.
# The treatment we use replaces boundary values by the harmonic extension of the interior values
# (`curvature.fill_boundary`).

# %%
if open_meshes is None:  # every mesh of `meshes` with a boundary
    open_meshes = [m.name for m in data if topology.boundary_edges(m.F).size]
boundary_rows, before_after = [], []
for m in named(open_meshes):
    bnd = topology.boundary_vertices(m.F, len(m.V))
    if not bnd.any() or bnd.all():
        print(f"{m.name}: {'no boundary' if not bnd.any() else 'no interior vertex'}: "
              "left out of the boundary cells")
        continue
    H = curvature.mean_curvature(m.V, m.F)
    H_fill = curvature.fill_boundary(H, m.F)
    boundary_rows.append({
        "name": m.name, "boundary_vertices": int(bnd.sum()), "vertices": len(m.V),
        "H_boundary_median": float(np.median(H[bnd])),
        "H_boundary_max": float(np.max(H[bnd])),
        "H_interior_median": float(np.median(H[~bnd])),
        "H_interior_max": float(np.max(H[~bnd])),
        # Where a boundary value ranks among the interior values (100: above all of them); the
        # median over the boundary vertices means something with 3 of them, as with 300.
        "boundary_rank_median": 100.0 * float(np.median(
            np.searchsorted(np.sort(H[~bnd]), H[bnd]) / (~bnd).sum())),
        "H_filled_boundary_max": float(np.max(np.abs(H_fill[bnd]))),
        "boundary_rank_median_filled": 100.0 * float(np.median(
            np.searchsorted(np.sort(H[~bnd]), H_fill[bnd]) / (~bnd).sum())),
    })
    # The boundary vertices cover almost no area of a rendered mesh (16 of 2759 on a cow), so
    # the figure plots their values themselves: raw and filled, against the interior's.
    order = np.argsort(H[bnd])
    before_after.append({"name": m.short_name, "raw": H[bnd][order], "filled": H_fill[bnd][order],
                         "interior": np.percentile(H[~bnd], [50.0, percentile])})
if before_after:
    fig, axes = plt.subplots(1, len(before_after), figsize=(6.6, 2.4), dpi=200, squeeze=False)
    for ax, panel in zip(axes[0], before_after):
        x = np.arange(1, len(panel["raw"]) + 1)
        ax.axhline(panel["interior"][0], color="0.3", lw=0.8, ls="--", label="interior median")
        ax.axhline(panel["interior"][1], color="0.3", lw=0.8, ls=":",
                   label=f"interior {percentile:g}th percentile")
        ax.plot(x, panel["raw"], "o", ms=3, color="tab:orange", label="raw")
        ax.plot(x, panel["filled"], "x", ms=3, color="tab:blue", label="filled")
        ax.set_title(panel["name"], fontsize=8)
        ax.set_xlabel("boundary vertex\n(by raw value)", fontsize=7)
        ax.tick_params(labelsize=7)
        ax.set_ylim(bottom=0.0)
    axes[0][0].set_ylabel("cotangent $H$", fontsize=7)
    fig.legend(*axes[0][0].get_legend_handles_labels(), loc="lower center", ncol=4,
               frameon=False, fontsize=7)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    figures.save_figure(fig, f"{out_dir}/boundary.png")
boundary_rows

# %% [markdown]
# How the artefact grows with refinement. On a flat patch of equilateral triangles of side $h$
# a straight-boundary vertex has half a hexagon of three faces: $Cx = (0, h)$ points into the
# patch, the Voronoi area is $\tfrac{\sqrt3}{4}h^2$, so $H = \tfrac{2}{\sqrt3\,h}$: it grows
# like $1/h$. On a curved open surface with a known, non-constant $H$ — the ellipsoid below
# $z = $ `cut_z` — the same growth, and how far the filled values are from the truth.

# %%
def triangle_lattice(k):
    """A flat k × k patch of equilateral triangles (a sheared plane_grid), side 1/k."""
    V, F = shapes.plane_grid(nx=k + 1, ny=k + 1, size=1.0)
    for sign in (1.0, -1.0):  # the shear that makes every edge the same length
        W = V.copy()
        W[:, 0] += sign * 0.5 * V[:, 1]
        W[:, 1] *= np.sqrt(3.0) / 2.0
        lengths = geometry.edge_lengths(W, F)
        if np.ptp(lengths) <= 1e-12 * lengths.max():
            return W, F, float(lengths.mean())
    raise AssertionError("no shear of plane_grid gives equilateral triangles")


lattice_rows = []
for k in lattice_sizes:
    Vl, Fl, h = triangle_lattice(k)
    bnd = topology.boundary_vertices(Fl, len(Vl))
    half = bnd & (np.bincount(Fl.ravel(), minlength=len(Vl)) == 3)  # half-hexagon rings
    Hl = curvature.mean_curvature(Vl, Fl)
    lattice_rows.append({"cells": k, "edge": h, "half_hexagon_vertices": int(half.sum()),
                         "H_min": float(Hl[half].min()), "H_max": float(Hl[half].max()),
                         "H_times_h_min": float(Hl[half].min() * h),
                         "H_times_h_max": float(Hl[half].max() * h),
                         "interior_H_max": float(Hl[~bnd].max())})
lattice = {"rows": lattice_rows, "predicted_H_times_h": 2.0 / np.sqrt(3.0)}

ax_ = (1.0, 0.8, 0.6)
open_rows = []
for level in open_ellipsoid["levels"]:
    Ve, Fe = shapes.ellipsoid(a=ax_[0], b=ax_[1], c=ax_[2], subdivisions=level)
    Fe = Fe[(Ve[Fe][:, :, 2] < open_ellipsoid["cut_z"]).all(axis=1)]
    used = np.unique(Fe)
    Ve, Fe = Ve[used], np.searchsorted(used, Fe)
    H_true, _ = shapes.ellipsoid_curvature(Ve, *ax_)
    bnd = topology.boundary_vertices(Fe, len(Ve))
    He = curvature.mean_curvature(Ve, Fe)
    raw = np.abs(He[bnd] - H_true[bnd]) / H_true[bnd]
    filled = np.abs(curvature.fill_boundary(He, Fe)[bnd] - H_true[bnd]) / H_true[bnd]
    open_rows.append({
        "level": level, "vertices": len(Ve), "boundary_vertices": int(bnd.sum()),
        "mean_edge": float(np.mean(geometry.edge_lengths(Ve, Fe))),
        "H_true_boundary_min": float(H_true[bnd].min()),
        "H_true_boundary_max": float(H_true[bnd].max()),
        "raw_rel_error_median": float(np.median(raw)), "raw_rel_error_max": float(raw.max()),
        "filled_rel_error_median": float(np.median(filled)),
        "filled_rel_error_max": float(filled.max()),
        "interior_rel_error_max": float(np.max(np.abs(He[~bnd] - H_true[~bnd]) / H_true[~bnd])),
    })
# The exact H along the cut itself, the curve z = cut_z of the ellipsoid (the mesh's boundary is
# a jagged line of vertices below it).
u_ = np.linspace(0.0, 2.0 * np.pi, 3601)
sin_v = np.sqrt(1.0 - (open_ellipsoid["cut_z"] / ax_[2]) ** 2)
cut_curve = np.column_stack([ax_[0] * np.cos(u_) * sin_v, ax_[1] * np.sin(u_) * sin_v,
                             np.full_like(u_, open_ellipsoid["cut_z"])])
H_cut = shapes.ellipsoid_curvature(cut_curve, *ax_)[0]
logh = np.log([r["mean_edge"] for r in open_rows])
open_surface = {
    "H_true_cut_min": float(H_cut.min()), "H_true_cut_max": float(H_cut.max()),
    "rows": open_rows, "cut_z": open_ellipsoid["cut_z"], "axes": list(ax_),
    "raw_slope": float(np.polyfit(logh, np.log([r["raw_rel_error_median"] for r in open_rows]),
                                  1)[0]),
    "filled_slope": float(np.polyfit(
        logh, np.log([r["filled_rel_error_median"] for r in open_rows]), 1)[0]),
}
lattice, open_surface

# %% [markdown]
# Invariants of $C$ over the whole collection: rows sum to zero, symmetric.

# %%
Cs = [operators.cotan_matrix(m.V, m.F) for m in data]
checks = {"row_sum_max": max(float(np.abs(C.sum(axis=1)).max()) for C in Cs),
          "asymmetry_max": max(float(abs(C - C.T).max()) for C in Cs)}
checks

# %% [markdown]
# ## What the coursework's loops cost
# The coursework built $L_u$ with a Python loop over vertices and $K$ and $C$ with loops over
# faces, writing into a `lil_matrix` (`meshlap._coursework` reproduces the three loops, and a test
# checks they give the same values). Timings depend on the machine, so they go to
# `timings.json`, not to the deterministic `results.json`; `bench/operators.py` is the full
# benchmark.

# %%
Vt, Ft = shapes.torus(nu=timing_torus[0], nv=timing_torus[1])
pairs = {
    "uniform": (lambda: uniform_loop(Vt, Ft), lambda: operators.uniform_laplacian(Ft, len(Vt))),
    "gaussian": (lambda: gaussian_loop(Vt, Ft),
                 lambda: curvature.gaussian_curvature(Vt, Ft, mass="barycentric")),
    "cotan": (lambda: cotan_loop(Vt, Ft),
              lambda: operators.laplace_beltrami(Vt, Ft, mass="barycentric")),
}
def cpu_times(fn, repeat):
    """CPU seconds of this process over each of ``repeat`` calls of ``fn``, after one untimed
    warm-up call. CPU, not wall, time: ``make report`` runs this notebook beside others, and
    the loops and the vectorised calls here run on one thread (no BLAS), so their CPU time
    does not count the other jobs on the machine."""
    fn()  # first-call costs (imports, caches) are not the operator's
    out = []
    for _ in range(repeat):
        start = time.process_time()
        fn()
        out.append(time.process_time() - start)
    return np.array(out)


timings = {"faces": len(Ft), "vertices": len(Vt), "repeat_loop": timing_repeats[0],
           "repeat_vectorised": timing_repeats[1]}
for key, (loop, vectorised) in pairs.items():
    t_loop, t_vec = cpu_times(loop, timing_repeats[0]), cpu_times(vectorised, timing_repeats[1])
    timings[key] = {"loop_runs_s": t_loop.tolist(), "vectorised_runs_s": t_vec.tolist(),
                    "loop_s": float(t_loop.min()), "vectorised_s": float(t_vec.min()),
                    "ratio": float(t_loop.min() / t_vec.min()),
                    "loop_median_s": float(np.median(t_loop)),
                    "vectorised_median_s": float(np.median(t_vec)),
                    "ratio_median": float(np.median(t_loop) / np.median(t_vec)),
                    # the widest the ratio can be over the runs: slowest loop against fastest
                    # vectorised call and the other way round
                    "ratio_low": float(t_loop.min() / t_vec.max()),
                    "ratio_high": float(t_loop.max() / t_vec.min())}
timing_mesh = results.mesh_record(f"torus-{timing_torus[0]}x{timing_torus[1]}", Vt, Ft,
                                  source="meshlap.shapes.torus")
results.write_json(f"{out_dir}/timings.json", {"timings": timings,
                                               "display": results.display(timings)})
timings

# %% [markdown]
# The claims the report's text makes about these numbers. On the report's build a claim that
# fails stops it; on other meshes it is printed and recorded.

# %%
first, last = sphere_rows[0], sphere_rows[-1]
claims.check(last["voronoi"]["H_max_rel"] < first["voronoi"]["H_max_rel"] / 10,
             "on the sphere H converges uniformly with Voronoi areas",
             first=first["voronoi"]["H_max_rel"], last=last["voronoi"]["H_max_rel"])
claims.check(last["barycentric"]["H_max_rel"] > 0.5 * first["barycentric"]["H_max_rel"],
             "with barycentric areas refining does not remove the error",
             first=first["barycentric"]["H_max_rel"], last=last["barycentric"]["H_max_rel"])
claims.check(valence5["H_err_at_valence5"] > 10 * valence5["H_err_elsewhere"],
             "the barycentric error sits at the 12 valence-5 vertices", **valence5)
claims.check(abs(valence5["K_err_at_valence5"] - valence5["K_err_predicted"]) < 0.01,
             "there K's barycentric error is what the area ratio predicts", **valence5)
for row in boundary_rows:
    claims.check(row["H_boundary_median"] > row["H_interior_median"]
                 and row["boundary_rank_median"] > 50,
                 f"{row['name']}: the median boundary value exceeds the interior median",
                 boundary=row["H_boundary_median"], interior=row["H_interior_median"])
    claims.check(row["H_filled_boundary_max"] <= row["H_interior_max"],
                 f"{row['name']}: the filled values stay within the interior values",
                 filled=row["H_filled_boundary_max"], interior=row["H_interior_max"])
claims.check(all(abs(r["H_times_h_min"] - lattice["predicted_H_times_h"]) < 1e-9 and
                 abs(r["H_times_h_max"] - lattice["predicted_H_times_h"]) < 1e-9
                 for r in lattice_rows),
             "on the flat half-hexagon H = 2/(√3 h) at every size",
             products=[r["H_times_h_max"] for r in lattice_rows])
claims.check(max(r["interior_H_max"] for r in lattice_rows) < 1e-10,
             "on the flat patches the interior H is round-off",
             values=[r["interior_H_max"] for r in lattice_rows])
claims.check(-1.2 < open_surface["raw_slope"] < -0.8 and 0.8 < open_surface["filled_slope"] < 1.2,
             "on the open ellipsoid the raw boundary error grows like 1/h, the filled one falls "
             "like h", raw=open_surface["raw_slope"], filled=open_surface["filled_slope"])
claims.check(open_rows[-1]["filled_rel_error_max"] < 0.1 < open_rows[-1]["raw_rel_error_median"],
             "at the finest level the filled values are within 10 % of the true H, the raw ones far "
             "off",
             filled=open_rows[-1]["filled_rel_error_max"], raw=open_rows[-1]["raw_rel_error_median"])
if columns_vs_agreement is not None and not quick:  # the text says it of the course meshes
    claims.check(columns_vs_agreement["Hu_h2"] < -0.5 < columns_vs_agreement["H_h2"]
                 and columns_vs_agreement["Hu_h2_p"] < columns_vs_agreement["H_h2_p"],
                 "on these meshes the agreement tends to fall as ρ(H_u, h̄²) rises (a "
                 "tendency, with the permutation p-value stated), and does not follow ρ(H, h̄²)",
                 **columns_vs_agreement)
    claims.check(all(a["spearman_H_h2"] < 0 for a in agreement),
                 "ρ(H, h̄²) < 0 on every mesh of the agreement table",
                 values=[a["spearman_H_h2"] for a in agreement])
claims.check(open_surface["H_true_cut_min"] < min(r["H_true_boundary_min"] for r in open_rows)
             or open_surface["H_true_cut_max"] < max(r["H_true_boundary_max"] for r in open_rows),
             "the boundary vertices lie below the cut, where the true H differs from the cut's",
             cut=[open_surface["H_true_cut_min"], open_surface["H_true_cut_max"]])
for row in boundary_rows:
    claims.check(row["boundary_rank_median_filled"] < row["boundary_rank_median"],
                 f"{row['name']}: filling lowers the boundary values' rank among the interior's",
                 raw=row["boundary_rank_median"], filled=row["boundary_rank_median_filled"])
# no evidence recorded: timings are machine-dependent and stay out of results.json
claims.check(all(timings[k]["ratio_median"] > 10 for k in pairs),
             "each of the coursework's loops is many times slower than its vectorised code")
claims.check(checks["row_sum_max"] < 1e-10 and checks["asymmetry_max"] < 1e-12,
             "the rows of C sum to zero and C is symmetric", **checks)
claims.check(all(v < 1e-10 for v in flat_interior.values()),
             "on a flat mesh the interior H is round-off", values=flat_interior)

# %%
rhos = [a["spearman"] for a in agreement]
results.save(out_dir, {
    "agreement_range": {"min": min(rhos), "max": max(rhos)} if rhos else None,
    "clip_ranges": ranges_H, "agreement": agreement, "sphere": sphere_rows,
    "boundary": boundary_rows, "operator_checks": checks, "agreement_skipped": skipped,
    "compare": compare, "open_meshes": open_meshes,
    "min_statistics_vertices": min_statistics_vertices, "log_floor_relative": log_floor,
    "percentile": percentile, "flat_interior_H_max": flat_interior, "H_left_out": H_left_out,
    "sphere_valence5": valence5, "lattice": lattice, "open_surface": open_surface,
    "columns_vs_agreement": columns_vs_agreement, "coursework_clip5": coursework_clip5,
    "clip5_all": clip5,
    "claims": claims.summary(),
}, meshes=[m.record for m in data] + [timing_mesh], parameters=params)
