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
# # 2 · Fundamental forms and normal curvature of the ellipsoid
#
# $p(u,v) = (a\cos u\sin v,\; b\sin u\sin v,\; c\cos v)$. We derive the first and second
# fundamental forms symbolically, evaluate the normal curvature at $(a,0,0)$, and compare the
# discrete estimators of sections 1 and 3 with the exact curvatures on ellipsoid meshes of growing
# resolution.

# %% tags=["parameters"]
quick = False
out_dir = "../figures/02_fundamental_forms"
a = 1.0  # semi-axes of the ellipsoid
b = 0.8
c = 0.6
levels = [1, 2, 3, 4, 5, 6]
quick_levels = [3, 4, 5, 6]
n_directions = 181
error_level = 4
error_threshold = 0.01
spiral_jitter = 0.3  # the jittered family: vertices moved up to 0.3 spacings along the surface
spiral_seed = 0
spiral_seeds = [1, 2, 3, 4]  # further draws of the jitter, for the spread (about 3 s in all)
strict_claims = False  # True on the report's build: a claim of the text that fails stops it

# %%
from meshlap.report import experiments

params = experiments.parameters(globals())

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from meshlap import curvature, geometry, operators, rings, shapes, surfaces
from meshlap.report import figures, results
from meshlap.report.claims import Claims

claims = Claims(strict=strict_claims)
if quick:
    levels = quick_levels
levels = sorted({int(lv) for lv in levels})
if len(levels) < 2 or levels[0] < 0:
    raise ValueError(f"levels: at least two subdivision levels >= 0 are needed, got {levels}")
radii = np.array([a, b, c], dtype=float)

# %% [markdown]
# ## The forms, derived by sympy

# %%
forms = surfaces.ellipsoid_fundamental_forms().as_dict()
for key in ("E", "F", "G", "e", "f", "g"):
    display(sp.Eq(sp.Symbol(key), forms[key]))  # noqa: F821 (IPython's display)

# %% [markdown]
# ## Normal curvature at $(a, 0, 0)$
# $\kappa_n(A,B) = \dfrac{eA^2+2fAB+gB^2}{EA^2+2FAB+GB^2}$ for the tangent $t = A\,x_u + B\,x_v$.

# %%
kn_expr = surfaces.normal_curvature_symbolic()
A_, B_, a_, b_, c_ = (surfaces.SYMBOLS[k] for k in "ABabc")
expected = a_ * (A_**2 + B_**2) / (b_**2 * A_**2 + c_**2 * B_**2)
symbolic_ok = sp.simplify(kn_expr - expected) == 0
k1, k2 = surfaces.principal_curvatures_at_a00(a, b, c)
display(sp.Eq(sp.Symbol("kappa_n"), sp.simplify(kn_expr)))  # noqa: F821
symbolic_ok, (k1, k2)

# %% [markdown]
# The direction is an angle $\phi$ in the tangent plane measured with the metric:
# $t = \cos\phi\,x_u/\|x_u\| + \sin\phi\,x_v/\|x_v\|$, i.e. $A = \cos\phi/b$, $B = \sin\phi/c$.
# Euler's theorem then reads $\kappa_n = k_1\cos^2\phi + k_2\sin^2\phi$, with $\phi$ measured from the
# principal direction of $k_1$ ($x_u$ here). The formula printed in the original coursework's
# appendix differs from it by the factor $1/(bc)$.

# %%
phi = np.linspace(0.0, np.pi, n_directions)
A, B = np.cos(phi) / b, np.sin(phi) / c
kn = surfaces.normal_curvature(a, b, c, A, B)
kn_euler = k1 * np.cos(phi) ** 2 + k2 * np.sin(phi) ** 2
kn_orig = surfaces.original_appendix_normal_curvature(a, b, c, A, B)

fig, ax = plt.subplots(figsize=(6.0, 3.4), dpi=200)
ax.plot(np.degrees(phi), kn, lw=2, label=r"$\kappa_n$ from the forms")
ax.plot(np.degrees(phi[::10]), kn_euler[::10], "o", ms=4, mfc="none", color="k",
        label=r"Euler's formula $k_1\cos^2\varphi + k_2\sin^2\varphi$")
ax.plot(np.degrees(phi), kn_orig, "--", lw=1.5, label="original appendix formula")
ax.axhline(k1, color="0.5", lw=0.8, ls=":")
ax.axhline(k2, color="0.5", lw=0.8, ls=":")
ax.text(181, k1, r"$a/b^2$", va="center")
ax.text(181, k2, r"$a/c^2$", va="center")
ax.set_xlabel(r"direction $\varphi$ in the tangent plane (degrees)")
ax.set_ylabel("normal curvature")
ax.set_xlim(0, 180)
ax.legend(frameon=False)
fig.tight_layout()
figures.save_figure(fig, f"{out_dir}/normal_curvature.png")

normal = {
    "a": a, "b": b, "c": c, "k1": k1, "k2": k2, "symbolic_ok": bool(symbolic_ok),
    "max_abs_euler_residual": float(np.max(np.abs(kn - kn_euler))),
    "original_max_rel_error": float(np.max(np.abs(kn_orig - kn) / np.abs(kn))),
    "original_factor": 1.0 / (b * c),
}
normal

# %% [markdown]
# ## Discrete estimators against the exact curvature, on three families of meshes
# The icosphere subdivided `level` times and scaled by $(a, b, c)$ (nested: every level keeps
# the vertices, and the ring layouts, of the coarser ones), and two families that no
# subdivision made, with the same vertex counts: vertices on a golden spiral joined by their
# convex hull (`surfaces.ellipsoid_spiral`), and the same spiral with every vertex moved along
# the surface by up to `spiral_jitter` spacings, so its rings stay irregular at every size.

# %%
FAMILIES = ("icosphere", "spiral", "jittered spiral")


def family_mesh(family, level):
    """The ellipsoid mesh of a family with the icosphere's vertex count at ``level``."""
    if family == "icosphere":
        return shapes.ellipsoid(a=a, b=b, c=c, subdivisions=level)
    jitter = spiral_jitter if family == "jittered spiral" else 0.0
    return surfaces.ellipsoid_spiral(10 * 4**level + 2, a=a, b=b, c=c, jitter=jitter,
                                     seed=spiral_seed)


estimators = {
    "H cotan, Voronoi mass": lambda V, F: curvature.mean_curvature(V, F, mass="voronoi"),
    "H cotan, barycentric mass": lambda V, F: curvature.mean_curvature(V, F, mass="barycentric"),
    "K angle defect / Voronoi area": lambda V, F: curvature.gaussian_curvature(V, F, mass="voronoi"),
    "K angle defect / barycentric area":
        lambda V, F: curvature.gaussian_curvature(V, F, mass="barycentric"),
}
family_rows = {f: [] for f in FAMILIES}
family_records = []  # every mesh of the three families, with its sha256
for family in FAMILIES:
    for level in levels:
        V, F = family_mesh(family, level)
        family_records.append(results.mesh_record(
            f"ellipsoid-{family.replace(' ', '-')}-{len(V)}", V, F,
            source=f"meshlap {'shapes.ellipsoid' if family == 'icosphere' else 'surfaces.ellipsoid_spiral'}"))
        H_true, K_true = shapes.ellipsoid_curvature(V, a, b, c)
        h = float(np.mean(geometry.edge_lengths(V, F)))  # every edge, as in section 1
        row = {"level": level, "vertices": len(V), "mean_edge": h}
        for name, est in estimators.items():
            truth = H_true if name.startswith("H") else K_true
            err = np.abs(est(V, F) - truth) / np.abs(truth)
            row[name] = {"max_rel": float(err.max()), "mean_rel": float(err.mean()),
                         "median_rel": float(np.median(err))}
        err_H = np.abs(curvature.mean_curvature(V, F) - H_true) / H_true
        row["H_vertices_above_threshold"] = int(np.sum(err_H > error_threshold))
        # the share of the summed error that the worst 1 % of the vertices carry
        top = np.sort(err_H)[::-1][: max(1, len(err_H) // 100)]
        row["H_top1_share"] = float(top.sum() / err_H.sum())
        if family == "icosphere":
            Hu = curvature.mean_curvature(V, F, laplacian="uniform")
            row["uniform H / true H (median)"] = float(np.median(Hu / H_true))
        family_rows[family].append(row)
rows = family_rows["icosphere"]


def fitted_slope(rows, key, stat):
    """Slope of log(error) against log(mean edge) over the three finest levels (or fewer)."""
    last = rows[-3:]
    x = np.log([r["mean_edge"] for r in last])
    y = np.log([r[key][stat] for r in last])
    return float(np.polyfit(x, y, 1)[0])


slopes = {f: {f"{name} ({stat})": fitted_slope(family_rows[f], name, stat)
              for name in estimators for stat in ("mean_rel", "max_rel", "median_rel")}
          for f in FAMILIES}
# how fast the set of badly estimated vertices grows a level (a fixed set: 1; along curves: 2)
bad_growth = {f: float((family_rows[f][-1]["H_vertices_above_threshold"]
                        / max(family_rows[f][-3]["H_vertices_above_threshold"], 1))
                       ** (1 / (family_rows[f][-1]["level"] - family_rows[f][-3]["level"])))
              for f in FAMILIES if len(family_rows[f]) >= 3}


def full_slope(rows, key, stat):
    """Slope of log(error) against log(mean edge) over every level."""
    x = np.log([r["mean_edge"] for r in rows])
    return float(np.polyfit(x, np.log([r[key][stat] for r in rows]), 1)[0])


# On the golden spiral the level-to-level rates alternate (the spiral's meshes of two sizes share
# no vertex): fits over every level, beside the three finest.
spiral_rows = family_rows["spiral"]
spiral_full = {
    "mean_slope_H": full_slope(spiral_rows, "H cotan, Voronoi mass", "mean_rel"),
    "median_slope_H": full_slope(spiral_rows, "H cotan, Voronoi mass", "median_rel"),
    # the bad count's growth a level: exp of the slope of log(count) against the level
    "bad_growth": float(np.exp(np.polyfit([r["level"] for r in spiral_rows],
                                          np.log([max(r["H_vertices_above_threshold"], 1)
                                                  for r in spiral_rows]), 1)[0])),
    "bad_counts": [r["H_vertices_above_threshold"] for r in spiral_rows],
    "first": spiral_rows[0], "levels": [r["level"] for r in spiral_rows],
}
# Further draws of the jitter: the spread over seeds of the finest errors and of the orders.
jitter_draws = []
for seed in [spiral_seed, *spiral_seeds]:
    draw_rows = family_rows["jittered spiral"] if seed == spiral_seed else []
    if seed != spiral_seed:
        for level in levels:
            Vj, Fj = surfaces.ellipsoid_spiral(10 * 4**level + 2, a=a, b=b, c=c,
                                               jitter=spiral_jitter, seed=seed)
            Hj, Kj = shapes.ellipsoid_curvature(Vj, a, b, c)
            row = {"mean_edge": float(np.mean(np.linalg.norm(Vj[Fj[:, 0]] - Vj[Fj[:, 1]], axis=1)))}
            for name in ("H cotan, Voronoi mass", "K angle defect / Voronoi area"):
                truth = Hj if name.startswith("H") else Kj
                err = np.abs(estimators[name](Vj, Fj) - truth) / np.abs(truth)
                row[name] = {"mean_rel": float(err.mean()), "max_rel": float(err.max()),
                             "median_rel": float(np.median(err))}
            draw_rows.append(row)
    draw = {"seed": seed}
    for name, short in (("H cotan, Voronoi mass", "H"), ("K angle defect / Voronoi area", "K")):
        for stat in ("mean_rel", "max_rel", "median_rel"):
            draw[f"{short}_{stat}"] = draw_rows[-1][name][stat]
            draw[f"{short}_{stat}_slope"] = fitted_slope(draw_rows, name, stat)
    jitter_draws.append(draw)
jitter_spread = {k: {"min": min(d[k] for d in jitter_draws), "max": max(d[k] for d in jitter_draws)}
                 for k in jitter_draws[0] if k != "seed"}
jitter_spread["draws"] = len(jitter_draws)

# fold per halving of the edge length, as the text states it: 2 ** slope
folds = {f"{name} (mean_rel)": 2.0 ** slopes["icosphere"][f"{name} (mean_rel)"]
         for name in estimators}

colours = {"Voronoi": "C0", "barycentric": "C3"}
titles = {"icosphere": "subdivided icosphere", "spiral": "golden spiral",
          "jittered spiral": f"spiral, jittered {spiral_jitter:g}"}
fig, axes = plt.subplots(2, 3, figsize=(6.6, 4.5), dpi=200, sharex=True, sharey="row")
for col, family in enumerate(FAMILIES):
    hs = np.array([r["mean_edge"] for r in family_rows[family]])
    for name in estimators:
        ax = axes[0 if name.startswith("H") else 1, col]
        area = "Voronoi" if "Voronoi" in name else "barycentric"
        for stat, style in (("mean_rel", "-o"), ("median_rel", "--^"), ("max_rel", ":s")):
            err = np.array([r[name][stat] for r in family_rows[family]])
            ax.loglog(hs, err, style, ms=2.5, lw=1.2, color=colours[area],
                      label=f"{area} areas, {stat.split('_')[0]}")
    axes[0, col].set_title(titles[family], fontsize=8.5)
    axes[1, col].set_xlabel("mean edge length $h$", fontsize=8)
for ax in axes.ravel():
    ax.set_xticks([0.02, 0.05, 0.1, 0.2, 0.5], ["0.02", "0.05", "0.1", "0.2", "0.5"])
    ax.xaxis.set_minor_formatter(plt.NullFormatter())
    ax.tick_params(labelsize=7.5)
    ax.grid(True, which="major", lw=0.3, color="0.85")
axes[0, 0].invert_xaxis()
axes[0, 0].set_ylabel("relative error of $H$", fontsize=8)
axes[1, 0].set_ylabel("relative error of $K$", fontsize=8)
handles, labels = axes[0, 0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=3, frameon=False, fontsize=7.5)
fig.tight_layout(rect=(0, 0.09, 1, 1))
figures.save_figure(fig, f"{out_dir}/convergence.png")
slopes

# %% [markdown]
# Where is the largest error? On the mesh of level `error_level`:

# %%
Ve, Fe = shapes.ellipsoid(a=a, b=b, c=c, subdivisions=error_level)
He_true, _ = shapes.ellipsoid_curvature(Ve, a, b, c)
err_field = np.abs(curvature.mean_curvature(Ve, Fe) - He_true) / He_true
figures.field_figure([(Ve, Fe)], [err_field], f"{out_dir}/ellipsoid_error.png",
                     titles=[f"ellipsoid level {error_level}"], views=["front", "top", "right"],
                     label="relative error of the cotangent $H$", clips=[(0.0, error_threshold)],
                     ncols=3)

# %% [markdown]
# The same ellipsoid to turn and zoom: its error (as in the figure), the true $H$ and the
# cotangent $H$ (one range for both, so they can be compared by switching).

# %%
from IPython.display import display
from meshlap.report import colors
from meshlap.report.view import view

H_range = colors.clip_range(np.concatenate([He_true, curvature.mean_curvature(Ve, Fe)]), percentile=100.0)
display(view(Ve, Fe, {
    "relative error of H": dict(values=err_field, clip=(0.0, error_threshold)),
    "true H": dict(values=He_true, clip=H_range),
    "cotangent H": dict(values=curvature.mean_curvature(Ve, Fe), clip=H_range)},
    views=["front", "top", "right"], title=f"ellipsoid level {error_level}"))

# %% [markdown]
# ## Why the largest error stalls: the shape of the one-ring
# Put a vertex at the origin of its tangent plane, with the surface a height $z \approx \tfrac12
# \kappa_n(\theta)\,\ell^2$ over it. The normal part of $Cx$ is then
# $\tfrac14\sum_j w_j \ell_j^2 \kappa_n(\theta_j)$ with $w_j = \cot\alpha_{ij}+\cot\beta_{ij}$,
# and since $\kappa_n(\theta) = H + \tfrac{k_1-k_2}{2}\cos 2(\theta-\theta_1)$ (Euler, with
# $\theta_1$ the direction of the principal curvature $k_1$),
# $$H_i - H \approx \tfrac{k_1-k_2}{2}\,\mathrm{Re}\big(e^{-2i\theta_1} Z_i\big),\qquad
#   Z_i = \frac{\sum_j w_j \ell_j^2 e^{2i\theta_j}}{\sum_j w_j \ell_j^2}$$
# when $M_{ii} = \tfrac18\sum_j w_j\ell_j^2$ (the Voronoi area of a non-obtuse ring). $|Z_i|$ —
# the *ring anisotropy* (`meshlap.rings.ring_anisotropy`) — is 0 on any ring of a
# translation-invariant lattice (the cotan stencil is exact on the harmonic quadratics
# $x^2-y^2$, $2xy$ there) and on a regular $n$-gon. The angle defect has a prediction of the
# same kind (`meshlap.rings.predicted_angle_defect`): each face's normal is the gradient of the
# linear interpolant of $z = \tfrac12 t^\top S t$, that is $S^{1/2}$ times the circumcentre of
# the face mapped by $S^{1/2}$, so $\Theta_i \approx \sqrt{\det S}\,A^\circ(S^{1/2}\,\text{ring})$,
# the circumcentric area of the ring after the map. We compute $|Z_i|$ and both predictions
# from the exact shape operator at every vertex, on the sphere and on the ellipsoid.

# %%
def prediction_row(V, F, radii):
    """Measured and predicted relative errors of H and K (Voronoi areas) at every vertex."""
    H_true, K_true = shapes.ellipsoid_curvature(V, *radii)
    normals = rings.ellipsoid_frames(V, radii)[0]
    Z = rings.ring_anisotropy(V, F, normals)
    area = operators.mass_matrix(V, F, mass="voronoi").diagonal()
    err = np.abs(curvature.mean_curvature(V, F) - H_true) / H_true
    pred = np.abs(rings.predicted_mean_curvature(V, F, radii) - H_true) / H_true
    err_K = np.abs(curvature.gaussian_curvature(V, F) - K_true) / K_true
    pred_K = np.abs(rings.predicted_angle_defect(V, F, radii) / area - K_true) / K_true
    corr = lambda x, y: float(np.corrcoef(x, y)[0, 1]) if np.ptp(x) > 0 and np.ptp(y) > 0 else None  # noqa: E731
    # the error tables use the unsigned H = ½‖Lx‖ (Eq. 12); Eq. 9 predicts only the normal part
    # −½ n·Lx, so measure the tangential part of Lx the prediction leaves out
    Lx = (operators.cotan_matrix(V, F) @ V) / area[:, None]
    norm_Lx = np.linalg.norm(Lx, axis=1)
    normal_Lx = np.einsum("ij,ij->i", Lx, normals)
    tangential_share = np.sqrt(np.maximum(norm_Lx**2 - normal_Lx**2, 0.0)) / norm_Lx
    return Z, err, {
        "tangential_share_median": float(np.median(tangential_share)),
        "tangential_share_max": float(tangential_share.max()),
        "max_rel_unsigned_minus_normal": float(np.max(0.5 * (norm_Lx - np.abs(normal_Lx)) / H_true)),
        "vertices": len(V), "max_error": float(err.max()), "max_error_K": float(err_K.max()),
        "corr_error_predicted": corr(err, pred),
        "max_abs_error_minus_predicted": float(np.max(np.abs(err - pred))),
        "corr_error_predicted_K": corr(err_K, pred_K),
        "max_abs_error_minus_predicted_K": float(np.max(np.abs(err_K - pred_K))),
    }


ring_rows = []
for surface, axes_ in (("sphere", np.ones(3)), ("ellipsoid", radii)):
    for level in levels[-3:]:
        V, F = shapes.ellipsoid(a=axes_[0], b=axes_[1], c=axes_[2], subdivisions=level)
        Z, err, row = prediction_row(V, F, axes_)
        valence = np.bincount(F.ravel(), minlength=len(V))
        bad = err > error_threshold
        # midpoint subdivision numbers the vertices of level l first (10·4^l + 2 of them)
        birth = np.searchsorted([10 * 4**lv + 2 for lv in range(level + 1)],
                                np.arange(len(V)), side="right")
        born = birth[bad]
        row.update({
            "surface": surface, "level": level,
            "Z_valence5_max": float(Z[valence == 5].max()),
            "Z_argmax_born_at_level": int(birth[np.argmax(Z)]),
            "Z_argmax_valence": int(valence[np.argmax(Z)]),
            "Z_max_born_at_level_1": float(Z[birth == 1].max()) if level >= 1 else None,
            "bad_born_at_level": {str(lv): int(np.sum(born == lv)) for lv in np.unique(born)},
            "bad_vertices": int(bad.sum()), "bad_valence5": int(np.sum(bad & (valence == 5))),
            "Z_max": float(Z.max()), "Z_median": float(np.median(Z)),
            "Z_min_at_bad": float(Z[bad].min()) if bad.any() else None,
        })
        ring_rows.append(row)
ring = {(r["surface"], r["level"]): r for r in ring_rows}
sph, ell = ring[("sphere", levels[-1])], ring[("ellipsoid", levels[-1])]
# the same predictions on the finest golden-spiral mesh, which no subdivision made
Vsp, Fsp = family_mesh("spiral", levels[-1])
spiral_prediction = prediction_row(Vsp, Fsp, radii)[2]
# ... and on the finest jittered spiral, whose triangles are often obtuse (where the Voronoi
# area is no longer ⅛ Σ w ℓ², which Eq. 9 assumes)
Vjt, Fjt = family_mesh("jittered spiral", levels[-1])
jitter_prediction = prediction_row(Vjt, Fjt, radii)[2]


def obtuse_share(V, F):
    return float(np.mean(geometry.face_angles(V, F).max(axis=1) > np.pi / 2))


jitter_prediction["obtuse_share"] = obtuse_share(Vjt, Fjt)
spiral_prediction["obtuse_share"] = obtuse_share(Vsp, Fsp)

# The mean error of H on the icospheres, split by vertex class: the 12 valence-5 vertices, the
# seams (vertices on the icosahedron's 30 edges; midpoint subdivision keeps them on the great
# circles through the edges' ends) and the faces' interiors.
V0 = shapes.sphere(radius=1.0, subdivisions=0)[0]
V0 = V0 / np.linalg.norm(V0, axis=1, keepdims=True)
F0 = shapes.sphere(radius=1.0, subdivisions=0)[1]
E0 = np.unique(np.sort(np.vstack([F0[:, [0, 1]], F0[:, [1, 2]], F0[:, [2, 0]]]), axis=1), axis=0)
P0, Q0 = V0[E0[:, 0]], V0[E0[:, 1]]
plane_normals = np.cross(P0, Q0)
plane_normals /= np.linalg.norm(plane_normals, axis=1, keepdims=True)
cos_edge = np.einsum("ij,ij->i", P0, Q0)
class_rows = []
for level in levels[-3:]:
    V, F = shapes.ellipsoid(a=a, b=b, c=c, subdivisions=level)
    S = V / radii
    S /= np.linalg.norm(S, axis=1, keepdims=True)
    valence5 = np.bincount(F.ravel(), minlength=len(V)) == 5
    seam = ((np.abs(S @ plane_normals.T) < 1e-9) & (S @ P0.T >= cos_edge - 1e-9)
            & (S @ Q0.T >= cos_edge - 1e-9)).any(axis=1) & ~valence5
    H_true, _ = shapes.ellipsoid_curvature(V, a, b, c)
    err = np.abs(curvature.mean_curvature(V, F) - H_true) / H_true
    row = {"level": level, "vertices": len(V),
           "mean_edge": float(np.mean(geometry.edge_lengths(V, F)))}
    for cls, mask in (("valence5", valence5), ("seam", seam), ("interior", ~seam & ~valence5)):
        if not mask.any():  # level 1 has no vertex inside a face
            row[cls] = None
            continue
        row[cls] = {"count": int(mask.sum()), "mean_error": float(err[mask].mean()),
                    "median_error": float(np.median(err[mask])),
                    "contribution": float(err[mask].sum() / len(V)),
                    "share_of_sum": float(err[mask].sum() / err.sum()),
                    "above_threshold": int(np.sum(err[mask] > error_threshold))}
    class_rows.append(row)


def class_slope(cls, what):
    """Order of a class's statistic over the levels where the class has vertices."""
    have = [r for r in class_rows if r[cls] is not None and r[cls][what] > 0]
    if len(have) < 2:
        return None
    return float(np.polyfit(np.log([r["mean_edge"] for r in have]),
                            np.log([r[cls][what] for r in have]), 1)[0])


vertex_classes = {"rows": class_rows, "slopes": {
    f"{cls} {what}": class_slope(cls, what) for cls in ("valence5", "seam", "interior")
    for what in ("count", "mean_error", "median_error", "contribution")}}
vertex_classes

# %%
z_at_bad = [r["Z_min_at_bad"] for r in ring_rows
            if r["surface"] == "ellipsoid" and r["Z_min_at_bad"] is not None]
ring_rows, spiral_prediction

# %% [markdown]
# The point $(a, 0, 0)$ at every level: its errors and its ring's anisotropy.

# %%
a00_rows = []
for level in levels:
    V, F = shapes.ellipsoid(a=a, b=b, c=c, subdivisions=level)
    i = int(np.argmin(np.linalg.norm(V - [a, 0.0, 0.0], axis=1)))
    H_true, K_true = shapes.ellipsoid_curvature(V, a, b, c)
    normals = rings.ellipsoid_frames(V, radii)[0]
    a00_rows.append({
        "level": level, "distance": float(np.linalg.norm(V[i] - [a, 0, 0])),
        "H_rel_error": float(abs(curvature.mean_curvature(V, F)[i] - H_true[i]) / H_true[i]),
        "K_rel_error": float(abs(curvature.gaussian_curvature(V, F)[i] - K_true[i]) / K_true[i]),
        "Z": float(rings.ring_anisotropy(V, F, normals)[i]),
    })
H = curvature.mean_curvature(V, F, mass="voronoi")
K = curvature.gaussian_curvature(V, F, mass="voronoi")
d1, d2 = curvature.principal_curvatures(H, K)
at_a00 = {
    "vertex": V[i].tolist(), "distance": float(np.linalg.norm(V[i] - [a, 0, 0])),
    "kmax_discrete": float(d1[i]), "kmin_discrete": float(d2[i]),
    "kmax_exact": float(max(k1, k2)), "kmin_exact": float(min(k1, k2)),
    "H_exact": float((k1 + k2) / 2), "K_exact": float(k1 * k2),
    "H_discrete": float(H[i]), "K_discrete": float(K[i]),
    "kmin_rel_error": float(abs(d2[i] - min(k1, k2)) / min(k1, k2)),
    "kmax_rel_error": float(abs(d1[i] - max(k1, k2)) / max(k1, k2)),
}
H_true, _ = shapes.ellipsoid_curvature(V, a, b, c)
err = np.abs(H - H_true) / H_true
worst = {"vertex": V[int(np.argmax(err))], "error": float(err.max())}
# Subdivision keeps the coarser levels' vertices first: the level at which every badly
# estimated vertex of the finest mesh already exists.
bad = np.flatnonzero(err > error_threshold)
sizes = {lvl: 10 * 4**lvl + 2 for lvl in range(levels[-1] + 1)}
if bad.size:
    born = min(lvl for lvl in sizes if bad.max() < sizes[lvl])
    assert np.all(V[: sizes[born]] == shapes.ellipsoid(a=a, b=b, c=c, subdivisions=born)[0])
    worst.update({"bad_vertices": len(bad), "all_from_level": born})
at_a00["born_level"] = min(lvl for lvl in sizes if i < sizes[lvl])
at_a00["at_levels"] = a00_rows
at_a00

# %% [markdown]
# The claims the report's text makes about these numbers. On the report's build a claim that
# fails stops it; on other parameters it is printed and recorded.

# %%
ico = slopes["icosphere"]
mean_slopes = [v for k, v in ico.items() if k.endswith("(mean_rel)")]
max_slopes = [v for k, v in ico.items() if k.endswith("(max_rel)")]
median_slopes = [v for k, v in ico.items() if k.endswith("(median_rel)")]
last = rows[-1]
claims.check(normal["symbolic_ok"] and normal["max_abs_euler_residual"] < 1e-12,
             "the forms give Euler's formula; sympy confirms Eq. kn symbolically",
             residual=normal["max_abs_euler_residual"])
claims.check(1.5 < min(mean_slopes) and max(mean_slopes) < 1.95,
             "the mean error falls at an order between 1.5 and 2 on the icospheres",
             slopes=mean_slopes)
claims.check(min(median_slopes) > 1.9, "the median error falls like h^2", slopes=median_slopes)
vc = {k: (np.nan if v is None else v) for k, v in vertex_classes["slopes"].items()}
last_interior = class_rows[-1]["interior"] or {"share_of_sum": 0.0}
claims.check(abs(vc["valence5 mean_error"]) < 0.3 and 1.7 < vc["valence5 contribution"] < 2.3,
             "the valence-5 vertices' error does not fall, yet their share of the mean falls "
             "like h^2", slopes=vertex_classes["slopes"])
claims.check(-1.2 < vc["seam count"] < -0.8 and 0.8 < vc["seam mean_error"] < 1.2
             and 1.7 < vc["seam contribution"] < 2.3,
             "the seams double a level and their error falls like h, so their share of the mean "
             "falls like h^2", slopes=vertex_classes["slopes"])
claims.check(vc["interior mean_error"] < 1.9 < vc["interior median_error"]
             and last_interior["share_of_sum"] > 0.5,
             "the face interiors carry most of the summed error, and their mean falls below "
             "order 2 while their median falls like h^2", slopes=vertex_classes["slopes"],
             share=last_interior["share_of_sum"])
claims.check(max(abs(s) for s in max_slopes) < 0.3, "the largest error does not fall",
             slopes=max_slopes)
above = [r["H_vertices_above_threshold"] for r in rows[-3:]]  # the three finest levels
claims.check(max(above) <= 1.2 * min(above),
             "a fixed handful of vertices is off by more than the threshold", counts=above)
for family in FAMILIES:
    fin = family_rows[family][-1]
    for q in ("H cotan", "K angle defect"):
        vor = next(v for k, v in fin.items() if k.startswith(q) and "Voronoi" in k)
        bary = next(v for k, v in fin.items() if k.startswith(q) and "barycentric" in k)
        claims.check(vor["max_rel"] < bary["max_rel"],
                     f"Voronoi areas give the lower largest error ({q}, {family})",
                     voronoi=vor["max_rel"], barycentric=bary["max_rel"])
        if family != "icosphere" or q == "H cotan":
            claims.check(vor["mean_rel"] < bary["mean_rel"],
                         f"Voronoi areas give the lower mean error ({q}, {family})",
                         voronoi=vor["mean_rel"], barycentric=bary["mean_rel"])
K_bary_lower = [r["level"] for r in rows if r["level"] >= 3 and
                r["K angle defect / barycentric area"]["mean_rel"]
                < r["K angle defect / Voronoi area"]["mean_rel"]]
claims.check(K_bary_lower == [r["level"] for r in rows if r["level"] >= 3],
             "on the icospheres K's mean error is lower with barycentric areas from level 3 up",
             levels=K_bary_lower)
sp_slopes = slopes["spiral"]
claims.check(all(abs(sp_slopes[f"{q} (max_rel)"]) < 0.3 for q in estimators),
             "on the golden spiral the largest error does not fall either",
             slopes=[sp_slopes[f"{q} (max_rel)"] for q in estimators])
claims.check(0.7 < spiral_full["mean_slope_H"] < 1.3 and spiral_full["median_slope_H"] > 1.7,
             "on the golden spiral, over every level, the mean error of H falls like h, the "
             "median like h^2", mean=spiral_full["mean_slope_H"],
             median=spiral_full["median_slope_H"])
claims.check(1.5 < spiral_full["bad_growth"] < 2.8 and bad_growth.get("icosphere", 0) < 1.2,
             "over every level the badly estimated vertices about double a level on the spiral, "
             "a fixed set on the icospheres", spiral=spiral_full["bad_growth"],
             icosphere=bad_growth.get("icosphere"))
claims.check(all(abs(d[f"{q}_mean_rel_slope"]) < 0.5 for d in jitter_draws for q in "HK"),
             "on the jittered spiral not even the mean error falls, on every draw",
             spread=jitter_spread)
claims.check(jitter_prediction["corr_error_predicted"] > 0.95
             and jitter_prediction["corr_error_predicted_K"] > 0.95
             and jitter_prediction["obtuse_share"] > 0.1,
             "the one-ring predicts the errors of H and K on the jittered spiral too, obtuse "
             "triangles and all", **jitter_prediction)
for name, row in (("icosphere", ell), ("golden spiral", spiral_prediction)):
    for what, suffix in (("H", ""), ("K", "_K")):
        corr = row[f"corr_error_predicted{suffix}"]
        claims.check(corr is not None and corr > 0.95
                     and row[f"max_abs_error_minus_predicted{suffix}"]
                     < 0.1 * row[f"max_error{suffix}"],
                     f"the one-ring predicts the error of {what} at every vertex ({name})",
                     corr=corr, diff=row[f"max_abs_error_minus_predicted{suffix}"])
tangential = {"icosphere": ell, "golden spiral": spiral_prediction,
              "jittered spiral": jitter_prediction}
claims.check(all(r["max_rel_unsigned_minus_normal"] < 0.01 * r["max_error"]
                 and r["tangential_share_max"] < 0.05 for r in tangential.values()),
             "the unsigned H = ½‖Lx‖ of the tables and the normal part −½ n·Lx that Eq. 9 "
             "predicts differ by under 1 % of the largest error: the tangential part of Lx is "
             "a few per cent of it at most",
             **{k: [r["tangential_share_max"], r["max_rel_unsigned_minus_normal"]]
                for k, r in tangential.items()})
claims.check(sph["Z_max"] > 0.3 * ell["Z_max"] and sph["max_error"] < 1e-3,
             "the sphere's rings are not regular either; its error vanishes because k1 = k2",
             Z_sphere=sph["Z_max"], Z_ellipsoid=ell["Z_max"], error=sph["max_error"])
claims.check(sph["Z_valence5_max"] < 1e-9 < ell["Z_valence5_max"],
             "regular pentagons on the sphere, stretched on the ellipsoid",
             sphere=sph["Z_valence5_max"], ellipsoid=ell["Z_valence5_max"])
claims.check(sph["Z_argmax_born_at_level"] == 1,
             "the sphere's largest anisotropy is at an edge midpoint of the icosahedron",
             born=sph["Z_argmax_born_at_level"])
claims.check(len(z_at_bad) == len(levels[-3:]) and min(z_at_bad) > 0.02,
             "the anisotropy at the badly estimated vertices does not fall", Z=z_at_bad)
z_medians = [r["Z_median"] for r in ring_rows if r["surface"] == "ellipsoid"]
claims.check(len(z_medians) > 1 and all(y < x / 3.5 for x, y in zip(z_medians, z_medians[1:],
                                                                     strict=False)),
             "typical rings regularise: the median anisotropy falls about 4-fold a level",
             medians=z_medians)
uniform_slope = float(np.polyfit(np.log([r["mean_edge"] for r in rows[-3:]]),
                                 np.log([r["uniform H / true H (median)"] for r in rows[-3:]]),
                                 1)[0])
claims.check(1.8 < uniform_slope < 2.2, "the uniform value's ratio to H falls like h^2",
             slope=uniform_slope)
a00_H = [r["H_rel_error"] for r in a00_rows if r["level"] >= 3]
claims.check(bool(a00_H) and max(a00_H) < error_threshold and a00_H[-1] > a00_H[0],
             "(a,0,0) is under the threshold and its H error does not fall", errors=a00_H)

# %%
finest = results.mesh_record(f"ellipsoid-level{levels[-1]}", V, F, source="procedural")
spiral_record = results.mesh_record(f"ellipsoid-spiral-{len(Vsp)}", Vsp, Fsp, source="procedural")
fams = {f: {"rows": family_rows[f], "slopes": slopes[f], "finest": family_rows[f][-1]}
        for f in FAMILIES}
results.save(out_dir, {"normal_curvature": normal, "convergence": rows, "slopes": ico,
                       "families": fams, "folds": folds, "bad_growth": bad_growth,
                       "at_a00": at_a00,
                       "max_slope_range": {"min": min(max_slopes), "max": max(max_slopes)},
                       "mean_slope_range": {"min": min(mean_slopes), "max": max(mean_slopes)},
                       "median_slope_range": {"min": min(median_slopes),
                                              "max": max(median_slopes)},
                       "above_threshold_range": {"min": min(above), "max": max(above)},
                       "Z_min_at_bad_range": {"min": min(z_at_bad, default=None),
                                              "max": max(z_at_bad, default=None)},
                       "threshold_percent": 100 * error_threshold, "worst": worst,
                       "ring": ring_rows, "ring_finest": {"sphere": sph, "ellipsoid": ell},
                       "spiral_prediction": spiral_prediction,
                       "jitter_prediction": jitter_prediction, "jitter_draws": jitter_draws,
                       "jitter_spread": jitter_spread, "spiral_full": spiral_full,
                       "vertex_classes": vertex_classes,
                       "Z_min_at_bad_levels": [{"level": r["level"], "Z": r["Z_min_at_bad"]}
                                               for r in ring_rows if r["surface"] == "ellipsoid"],
                       "claims": claims.summary()},
             meshes=[finest, spiral_record] + family_records, parameters=params)
