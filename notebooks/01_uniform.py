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
# # 1 · The uniform (umbrella) Laplacian
#
# The uniform Laplacian $L_u = D^{-1}A - I$ averages the one-ring: $(L_u x)_i$ is the vector from
# vertex $i$ to the centroid of its neighbours. Its half-norm $\tfrac12\|L_u x\|$ is the
# coursework's "uniform mean curvature". The Gaussian curvature is the angle defect over the
# vertex area (the library's default, the mixed Voronoi cell), $K_i = (2\pi - \sum_j \theta_j)/A_i$,
# shown at interior vertices only: at a boundary vertex $(\pi - \sum_j \theta_j)/A_i$ is a
# geodesic curvature over an area, not a Gaussian curvature.

# %% tags=["parameters"]
quick = False
out_dir = "../figures/01_uniform"
meshes = ["bumpy-cube-small", "bumpy-cube", "bunny", "camel", "cow_manifold2",
          "cow_small_manifold2", "cube", "dragon_substitute", "lilium_s"]
quick_meshes = ["procedural:bumpy-cube", "procedural:torus", "procedural:ellipsoid", "procedural:sphere"]
views = ["iso"]
percentile = 98.0
percentile_K = 95.0
min_statistics_vertices = 100
uv_sphere = {"radius": 1.0, "count": [48, 24]}
# L_u x on section 2's golden-spiral ellipsoids (10·4^l + 2 vertices), jittered and not
tangential_levels = [3, 4, 5, 6]
tangential_jitter = 0.3
strict_claims = False  # True on the report's build: a claim of the text that fails stops it

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import numpy as np
from meshlap import curvature, geometry, mesh, operators, rings, shapes, surfaces, topology
from meshlap.report import colors, figures, results, schematics
from meshlap.report.claims import Claims

claims = Claims(strict=strict_claims)
if quick:
    meshes, tangential_levels = quick_meshes, tangential_levels[:3]
data = experiments.load_meshes(meshes)
[(m.name, len(m.V), len(m.F)) for m in data]

# %% [markdown]
# ## Uniform mean curvature and Gaussian curvature on every mesh

# %%
H_u = [curvature.mean_curvature(m.V, m.F, laplacian="uniform") for m in data]
# K at interior vertices only: on the boundary the defect π − Σθ is a geodesic curvature.
K = [np.where(topology.boundary_vertices(m.F, len(m.V)), np.nan, curvature.gaussian_curvature(m.V, m.F))
     for m in data]
# A mesh with too few vertices for a field (the cube's 8 corners, alike by symmetry) is left out
# of both figures, as of the tables below; its numbers are in the Gauss–Bonnet table.
shown = [k for k, m in enumerate(data) if len(m.V) >= min_statistics_vertices]
left_out = [data[k].short_name for k in range(len(data)) if k not in shown]
fig_data = [data[k] for k in shown]
ranges_H = figures.field_figure(fig_data, [H_u[k] for k in shown],
                                f"{out_dir}/uniform_mean_curvature.png",
                                views=views,
                                label=r"uniform value $H_u = \frac{1}{2}\Vert L_u x\Vert$",
                                percentile=percentile, scale="log")
# The asinh scale is linear within ± its width s (the median |K| of each mesh), logarithmic
# beyond; each bar marks ±s with black lines.
K_width = {data[k].short_name: colors.asinh_width(K[k]) for k in shown}
ranges_K = figures.field_figure(fig_data, [K[k] for k in shown],
                                f"{out_dir}/gaussian_curvature.png",
                                views=views, label=r"Gaussian curvature $K$, Voronoi area",
                                cmap="coolwarm", percentile=percentile_K, symmetric=True,
                                scale="asinh", marks=[[-w, w] for w in K_width.values()],
                                nan_color=colors.NAN_BOUNDARY)
# the share of each mesh's (interior) vertices whose K lies beyond its colour range
K_saturated = {data[k].short_name: float(np.mean(np.abs(K[k][np.isfinite(K[k])])
                                                 > ranges_K[data[k].short_name][1]))
               for k in shown}

# %% [markdown]
# What the coursework's colouring did instead: clip to ±3 (`cut_value = [-3, 3]` in its
# Section 1 code, `[-5, 5]` in Section 3's), then stretch the clipped field's minimum to maximum
# over the colour map. Per mesh: the share of vertices the clip changes, and how far the maximum
# that sets the top colour lies above the 99th percentile.

# %%
def clipped_share(x, cut):
    x = x[np.isfinite(x)]
    return float(np.mean(np.abs(x) > cut))


coursework_clip = {m.short_name: {
    "H_u_clipped": clipped_share(H_u[k], 3.0), "K_clipped": clipped_share(K[k], 3.0),
    "H_u_max_over_p99": float(H_u[k].max() / np.percentile(H_u[k], 99)),
    "K_median_abs": float(np.nanmedian(np.abs(K[k])))} for k, m in enumerate(data)}
coursework_clip

# %% [markdown]
# The first meshes to turn and zoom (drag, scroll); the menu at the top left switches the field.
# Colours and ranges are those of the two figures above.

# %%
from IPython.display import display
from meshlap.report.view import view

for m, h, k in [(data[j], H_u[j], K[j]) for j in shown[:2]]:
    mesh_view = view(m.V, m.F, {
        "H_u (log scale)": dict(values=h, scale="log", percentile=percentile),
        "K (asinh scale)": dict(values=k, cmap="coolwarm", scale="asinh", symmetric=True,
                                percentile=percentile_K)}, views=["iso", "front", "top"],
        title=m.short_name)
    assert np.allclose(mesh_view.clips["H_u (log scale)"], ranges_H[m.short_name])
    assert np.allclose(mesh_view.clips["K (asinh scale)"], ranges_K[m.short_name])
    display(mesh_view)

# %% [markdown]
# The vertex area of the coursework (a third of each adjacent face) and the boundary rule, drawn.

# %%
schematics.schematic_figure(["barycentric", "boundary"], f"{out_dir}/cells.png", width_in=4.5)

# %% [markdown]
# ## Gauss–Bonnet: the angle defects add up to $2\pi\chi$
# The defect is $2\pi-\sum\theta$ at interior vertices and $\pi-\sum\theta$ on the boundary;
# a pinched vertex, whose faces form $k > 1$ fans, is $k$ points of the surface and gets the sum
# of their defects, $2\pi k - \tfrac{b}{2}\pi - \sum\theta$ ($b$ boundary edges). The total is
# then $2\pi\chi'$, with $\chi'$ the Euler characteristic of the surface the mesh describes
# (its pinched vertices split, one vertex per fan), not of the mesh.

# %%
table, pinched = [], []
for m in data:
    defect = curvature.angle_defect(m.V, m.F)
    chi = topology.euler_characteristic(m.F)
    fans = topology.vertex_fan_counts(m.F, len(m.V))
    chi_surface = chi + int(np.maximum(fans - 1, 0).sum())
    report = mesh.check_mesh(m.V, m.F)
    table.append({
        "name": m.name, "vertices": len(m.V), "faces": len(m.F), "chi": chi,
        "chi_surface": chi_surface, "boundary_edges": report.boundary_edges,
        "pinched_vertices": report.nonmanifold_vertices,
        "bbox_diagonal": geometry.bounding_box_diagonal(m.V),
        "total_defect_over_2pi": float(defect.sum() / (2 * np.pi)),
        "defect_min": float(defect.min()), "defect_max": float(defect.max()),
        "is_substitute": "substitute" in m.name,
        "gauss_bonnet_error": float(abs(defect.sum() - 2 * np.pi * chi_surface)),
        "nonmanifold_edges": report.nonmanifold_edges,
    })
    if report.nonmanifold_edges:
        print(f"{m.name}: {report.nonmanifold_edges} edges with more than two faces: "
              "Gauss–Bonnet does not apply, left out of its check")
    for v in np.flatnonzero(fans > 1):  # what a rule with one 2π a vertex would have given
        ring = np.unique(m.F[(m.F == v).any(axis=1)])
        ring = ring[ring != v]
        pinched.append({"name": m.name, "vertex": int(v), "fans": int(fans[v]),
                        "defect": float(defect[v]),
                        "one_fan_rule": float(defect[v] - 2 * np.pi * (fans[v] - 1)),
                        "ring_max_abs_defect": float(np.abs(defect[ring]).max(initial=0.0))})
table, pinched

# %% [markdown]
# That identity holds whatever value a pinched vertex gets, as long as $\chi$ is counted the same
# way, so it cannot test the rule. Two cases can: surfaces glued at one vertex whose total
# curvature is known without counting the mesh, $4\pi$ per sphere and $2\pi$ per disc (its
# boundary's turning included), and whose shared vertex must carry what its pieces carry apart.

# %%
def glued_at(V, F, v):
    """The mesh and its point reflection through vertex v, sharing v: a pinched vertex."""
    V2 = 2 * V[v] - V  # orientation-reversing: flip the copy's faces back
    F2 = np.where(F[:, ::-1] == v, v, F[:, ::-1] + len(V))
    return np.vstack([V, V2]), np.vstack([F, F2])


Vs1, Fs1 = shapes.sphere(radius=1.0, subdivisions=2)
Vq1, Fq1 = shapes.plane_grid(nx=5, ny=5)
corner = int(np.argmin(Vq1[:, 0] + Vq1[:, 1]))
cases = []
for name, (V1, F1), v, pieces, per_piece in (
        ("two spheres touching at a vertex", (Vs1, Fs1), 0, 2, 2.0),
        ("two squares touching at a corner", (Vq1, Fq1), corner, 2, 1.0)):
    Vg, Fg = glued_at(V1, F1, v)
    defect = curvature.angle_defect(Vg, Fg)
    alone = curvature.angle_defect(V1, F1)[v]
    fans = topology.vertex_fan_counts(Fg, len(Vg))[v]
    cases.append({
        "name": name, "truth_over_2pi": pieces * per_piece,
        "total_over_2pi": float(defect.sum() / (2 * np.pi)),
        "mesh_chi": topology.euler_characteristic(Fg),
        "boundary_edges_at_vertex": int(np.bincount(topology.boundary_edges(Fg).ravel(),
                                                    minlength=len(Vg))[v]),
        "vertex_defect": float(defect[v]), "vertex_truth": float(pieces * alone),
        "one_fan_rule": float(defect[v] - 2 * np.pi * (fans - 1)),
    })
cases

# %% [markdown]
# ## Why the uniform operator is not a curvature
# On a regular valence-6 patch, $L_u x \approx \tfrac{h^2}{4}\,\Delta x = -\tfrac{h^2}{2} H n$ with
# $h$ the edge length, so $\tfrac12\|L_u x\|$ measures curvature *times edge length squared*: it
# follows the sampling density. A UV sphere (dense at the poles) shows this: its true mean
# curvature is constant.

# %%
Vs, Fs = shapes.uv_sphere(radius=uv_sphere["radius"], count=tuple(uv_sphere["count"]))
Hs_u = curvature.mean_curvature(Vs, Fs, laplacian="uniform")
Hs_c = curvature.mean_curvature(Vs, Fs, laplacian="cotan")
cv = lambda x: float(np.std(x) / np.mean(x))  # noqa: E731
sphere_result = {
    "vertices": len(Vs), "radius": uv_sphere["radius"], "true_H": 1.0 / uv_sphere["radius"],
    "cv_uniform": cv(Hs_u), "cv_cotan": cv(Hs_c),
    "max_rel_err_cotan": float(np.max(np.abs(Hs_c * uv_sphere["radius"] - 1.0))),
}
# The ring next to each pole has a lopsided one-ring (the pole, of valence nu, on one side): its
# umbrella vector is mostly drift. How much of the CV do the poles and those two rings make?
n_rings = uv_sphere["count"][1] - 1
ring_of = np.append(np.arange(len(Vs) - 2) % n_rings, [-1, -1])  # the poles last
polar = (ring_of == -1) | (ring_of == 0) | (ring_of == n_rings - 1)
sphere_result.update({
    "cv_uniform_without_polar_rings": cv(Hs_u[~polar]),
    "polar_ring_over_mean": float(Hs_u[(ring_of == 0) | (ring_of == n_rings - 1)].mean()
                                  / Hs_u.mean()),
    "pole_over_mean": float(Hs_u[ring_of == -1].mean() / Hs_u.mean())})
# the other rings: the mean of H_u per ring, from the equator towards each pole
ring_means = np.array([Hs_u[ring_of == j].mean() for j in range(n_rings)]) / Hs_u.mean()
inner = ring_means[1:-1]
sphere_result.update({"inner_ring_min_over_mean": float(inner.min()),
                      "inner_ring_max_over_mean": float(inner.max())})
uv_record = results.mesh_record("uv-sphere", Vs, Fs, source="procedural")
# Both fields relative to their own mean, on one scale: the spread is what matters.
rel = [Hs_u / Hs_u.mean(), Hs_c / Hs_c.mean()]
uv_clip = colors.clip_range(np.concatenate(rel), percentile=100.0)
figures.field_figure([(Vs, Fs), (Vs, Fs)], rel, f"{out_dir}/uv_sphere.png",
                     titles=[r"uniform $H_u$ / its mean", r"cotangent $H$ / its mean"],
                     views=["iso"], label="value over its mean", clips=[uv_clip, uv_clip],
                     ncols=2)
sphere_result

# %% [markdown]
# On every mesh: the ratio $H_u / (H\,\bar h^2)$, with $H$ the cotangent mean curvature of
# section 3 and $\bar h^2$ the mean squared length of the edges at the vertex, against the ¼ that
# the expansion predicts for a regular patch; the share of $L_u x$ that is tangential (a drift
# along the surface, which the expansion neglects and irregular one-rings produce); and the
# correlation $r$ of $\log(H_u/H)$ with $\log \bar h^2$.

# %%
# The vertex normal that splits L_u x into normal and tangential parts changes the share: both
# the area-weighted normal (geometry.vertex_normals) and the angle-weighted one are reported.
def angle_weighted_normals(V, F):
    N = geometry.face_normals(V, F)
    out = np.zeros_like(V)
    for k, theta in enumerate(geometry.face_angles(V, F).T):  # three corners, not the faces
        np.add.at(out, F[:, k], theta[:, None] * N)
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def tangential_share(Lx, normals):
    normal = np.einsum("ij,ij->i", Lx, normals)
    return np.sqrt(np.maximum(np.sum(Lx**2, axis=1) - normal**2, 0.0)) / np.linalg.norm(Lx, axis=1)


sampling, skipped = [], []
for m in data:
    interior = ~topology.boundary_vertices(m.F, len(m.V))
    Hc = curvature.mean_curvature(m.V, m.F, laplacian="cotan")
    Lx = operators.uniform_laplacian(m.F, len(m.V)) @ m.V
    Hu = 0.5 * np.linalg.norm(Lx, axis=1)
    h2 = geometry.vertex_mean_squared_edge_length(m.V, m.F)
    ok = interior & (Hc > 1e-9 * Hc.max()) & (Hu > 0) & (h2 > 0)
    if ok.sum() < min_statistics_vertices:  # too few for statistics (the cube has 8)
        print(f"{m.name}: {int(ok.sum())} interior vertices with both values positive, fewer "
              f"than min_statistics_vertices = {min_statistics_vertices}: not in the table")
        skipped.append(m.short_name)
        continue
    ratio = Hu[ok] / (Hc[ok] * h2[ok])
    # the normal part alone, ½|n·L_u x| / (H h̄²): what the expansion says is ¼
    normal_ratio = 0.5 * np.abs(np.einsum("ij,ij->i", Lx[ok], geometry.vertex_normals(m.V, m.F)[ok])) \
        / (Hc[ok] * h2[ok])
    q1, med, q3 = np.percentile(ratio, [25, 50, 75])
    sampling.append({
        "name": m.name, "ratio_median": med, "ratio_q1": q1, "ratio_q3": q3,
        "normal_ratio_median": float(np.median(normal_ratio)),
        "tangential_share_median": float(np.median(
            tangential_share(Lx[ok], geometry.vertex_normals(m.V, m.F)[ok]))),
        "tangential_share_angle_median": float(np.median(
            tangential_share(Lx[ok], angle_weighted_normals(m.V, m.F)[ok]))),
        "h2_cv": float(np.std(h2[ok]) / np.mean(h2[ok])),
        "corr_log_ratio_log_h2": float(np.corrcoef(np.log(Hu[ok] / Hc[ok]),
                                                   np.log(h2[ok]))[0, 1]),
    })
sampling

# %% [markdown]
# ## The tangential part of $L_u x$ falls like $h$, the normal part like $h^2$
# On section 2's golden-spiral ellipsoids, with the vertices moved along the surface by up to
# `tangential_jitter` spacings (an irregularity that stays a fixed fraction of $h$, as on a
# scan) and without: the medians of the normal and tangential parts of $L_u x$ (exact normals).

# %%
axes_ = np.array([1.0, 0.8, 0.6])
tangential, tangential_records = {}, []
for label_, jitter in (("jittered", tangential_jitter), ("plain", 0.0)):
    t_rows = []
    for level in tangential_levels:
        Vt, Ft = surfaces.ellipsoid_spiral(10 * 4**level + 2, a=axes_[0], b=axes_[1],
                                           c=axes_[2], jitter=jitter)
        tangential_records.append(results.mesh_record(
            f"ellipsoid-spiral-{label_}-{len(Vt)}", Vt, Ft, source="meshlap surfaces.ellipsoid_spiral"))
        nt = rings.ellipsoid_frames(Vt, axes_)[0]
        Lx = operators.uniform_laplacian(Ft, len(Vt)) @ Vt
        normal_part = np.einsum("ij,ij->i", Lx, nt)
        tangent_part = np.linalg.norm(Lx - normal_part[:, None] * nt, axis=1)
        t_rows.append({"vertices": len(Vt),
                       "mean_edge": float(np.mean(geometry.edge_lengths(Vt, Ft))),
                       "normal_median": float(np.median(np.abs(normal_part))),
                       "tangential_median": float(np.median(tangent_part)),
                       "share_median": float(np.median(tangent_part / np.linalg.norm(Lx, axis=1)))})
    logh = np.log([r["mean_edge"] for r in t_rows])
    tangential[label_] = {
        "rows": t_rows, "jitter": jitter,
        "normal_slope": float(np.polyfit(logh, np.log([r["normal_median"] for r in t_rows]), 1)[0]),
        "tangential_slope": float(np.polyfit(
            logh, np.log([r["tangential_median"] for r in t_rows]), 1)[0]),
    }
tangential

# %% [markdown]
# The claims the report's text makes about these numbers. On the report's build a claim that
# fails stops it; on other meshes it is printed and recorded.

# %%
gb_errors = [r["gauss_bonnet_error"] for r in table if not r["nonmanifold_edges"]]
claims.check(max(gb_errors, default=0.0) < 1e-8,
             "the total angle defect equals 2πχ' to rounding error (no edge with three faces)",
             error=max(gb_errors, default=0.0))
for case in cases:
    claims.check(abs(case["total_over_2pi"] - case["truth_over_2pi"]) < 1e-9
                 and abs(case["vertex_defect"] - case["vertex_truth"]) < 1e-9,
                 f"{case['name']}: the total is the pieces' curvature, the shared vertex "
                 "carries its pieces' defects", total=case["total_over_2pi"],
                 vertex=case["vertex_defect"], truth=case["vertex_truth"])
claims.check(any(c["boundary_edges_at_vertex"] > 2 for c in cases),
             "a vertex with more than two boundary edges is exercised")
for p in pinched:
    claims.check(abs(p["defect"]) < p["ring_max_abs_defect"]
                 and abs(p["one_fan_rule"] + 2 * np.pi * (p["fans"] - 1)) < 1.0,
                 f"{p['name']}: the pinched vertex's defect is of its neighbours' size, the "
                 "one-fan rule's is about −2π", defect=p["defect"], one_fan=p["one_fan_rule"])
claims.check(max(K_saturated.values()) < 1.1 * (100 - percentile_K) / 100,
             "about 100 − percentile_K % of a mesh's vertices saturate the K figure",
             saturated=K_saturated)
claims.check(max(c["H_u_clipped"] for c in coursework_clip.values()) < 0.01,
             "the coursework's ±3 clip changes (almost) no value of H_u",
             shares={k: c["H_u_clipped"] for k, c in coursework_clip.items()})
big_K = [k for k, c in coursework_clip.items() if c["K_median_abs"] > 3.0]
claims.check(all(coursework_clip[k]["K_clipped"] > 0.5 for k in big_K),
             "where the median |K| exceeds 3 the clip saturates most of K",
             shares={k: coursework_clip[k]["K_clipped"] for k in big_K})
normal_ratios = [r["normal_ratio_median"] for r in sampling]
claims.check(all(x < 0.25 for x in normal_ratios),
             "the median normal part ½|n·L_u x|/(H h̄²) is below the ¼ of a regular patch on "
             "every mesh", ratios=normal_ratios)
claims.check(sphere_result["cv_uniform_without_polar_rings"] < 0.5 * sphere_result["cv_uniform"]
             and sphere_result["polar_ring_over_mean"] > 1.5,
             "on the UV sphere most of H_u's CV comes from the two rings next to the poles, "
             "whose lopsided one-rings give values well above the mean",
             **{k: sphere_result[k] for k in ("cv_uniform", "cv_uniform_without_polar_rings",
                                              "polar_ring_over_mean")})
half = len(inner) // 2
claims.check(bool(np.all(np.diff(inner[:half + 1]) > 0) and np.all(np.diff(inner[half:]) < 0)),
             "on the other rings of the UV sphere H_u falls from the equator towards the poles, "
             "where the edges are shorter", ring_means=inner)
claims.check(sphere_result["cv_uniform"] > 10 * sphere_result["cv_cotan"],
             "on the UV sphere H_u follows the sampling, the cotangent H does not",
             cv_uniform=sphere_result["cv_uniform"], cv_cotan=sphere_result["cv_cotan"])
claims.check(all(r["tangential_share_median"] != r["tangential_share_angle_median"]
                 for r in sampling), "the tangential share depends on the vertex normal")
jit, plain = tangential["jittered"], tangential["plain"]
shares = [r["share_median"] for r in jit["rows"]]
claims.check(0.8 < jit["tangential_slope"] < 1.2 and 1.8 < jit["normal_slope"] < 2.2,
             "on a jittered sampling the tangential part of L_u x falls like h, the normal "
             "part like h^2", tangential=jit["tangential_slope"], normal=jit["normal_slope"])
claims.check(all(x < y for x, y in zip(shares, shares[1:], strict=False)) and shares[-1] > 0.95,
             "so the tangential share tends to 1", shares=shares)
claims.check(plain["tangential_slope"] > 1.7 and max(r["share_median"] for r in plain["rows"]) < 0.9,
             "without the jitter both parts fall like h^2 and the share stays below 0.9",
             slope=plain["tangential_slope"])

# %%
medians = [s["ratio_median"] for s in sampling]
summary = None
if sampling:
    summary = {"median_min": min(medians), "median_max": max(medians),
               "tangential_min": min(r["tangential_share_median"] for r in sampling),
               "tangential_max": max(r["tangential_share_median"] for r in sampling)}
results.save(out_dir, {
    "meshes": table, "pinched": pinched, "gauss_bonnet_cases": cases,
    "max_gauss_bonnet_error": max(gb_errors, default=None),
    "sampling_summary": summary,
    "has_substitute": any(r["is_substitute"] for r in table),
    "bbox_ratio": max(r["bbox_diagonal"] for r in table) / min(r["bbox_diagonal"] for r in table),
    "clip_ranges": {"uniform_H": ranges_H, "K": ranges_K}, "K_asinh_width": K_width,
    "figure_left_out": left_out, "coursework_clip": coursework_clip,
    "coursework_clip_summary": {
        "H_u_clipped_max": max(c["H_u_clipped"] for c in coursework_clip.values()),
        # over the meshes of the figure (the cube's 8 values have no outliers to speak of)
        "H_u_max_over_p99_min": min(coursework_clip[data[k].short_name]["H_u_max_over_p99"]
                                    for k in shown),
        "H_u_max_over_p99_max": max(coursework_clip[data[k].short_name]["H_u_max_over_p99"]
                                    for k in shown),
        "K_clipped_big": {k: coursework_clip[k]["K_clipped"] for k in big_K}},
    "normal_ratio_range": {"min": min(normal_ratios, default=None),
                           "max": max(normal_ratios, default=None)},
    "K_saturated": K_saturated, "K_saturated_max": max(K_saturated.values()),
    "uv_sphere": sphere_result,
    "sampling": sampling, "sampling_skipped": skipped,
    "min_statistics_vertices": min_statistics_vertices,
    "percentile": percentile, "percentile_K": percentile_K,
    "tangential": tangential, "claims": claims.summary(),
}, meshes=[m.record for m in data] + [uv_record] + tangential_records, parameters=params)
