#import "../lib.typ": *
#let R = results("03_cotan")
#let R1 = results("01_uniform")
#let D = R.display
#let S = D.sphere.last()
// Machine-dependent timings live apart from the deterministic results.json.
#let T = json(figdir + "/03_cotan/timings.json").display

= The cotangent Laplace–Beltrami operator <sec-cotan>

== Method

For a piecewise-linear function on the mesh, the Dirichlet energy leads to the cotangent matrix
@pinkall1993
$ C_(i j) = 1/2 (cot alpha_(i j) + cot beta_(i j)) quad (j in cal(N)(i)), quad
  C_(i i) = -sum_(j != i) C_(i j), $ <eq-cot>
where $alpha_(i j)$ and $beta_(i j)$ are the angles opposite the edge $(i, j)$ in its two
triangles (@fig-weights; only one on a boundary edge). $C$ is symmetric and negative semi-definite, and $C x = 0$
for every linear function $x$ at the interior vertices of a flat mesh (linear precision). $C$ is an
_integrated_ operator; dividing by a vertex area gives the pointwise Laplace–Beltrami operator
$ L = M^(-1) C, quad L x = -2 H bold(n), quad H = 1/2 norm(L x). $ <eq-lb>
That $C x$ is the integrated mean-curvature normal is the observation behind curvature flow
@desbrun1999; which properties of a continuous Laplacian a discrete one can keep is the subject of
@wardetzky2007. For the lumped mass matrix $M = "diag"(A_i)$ we compare the barycentric cell (a third of each
adjacent triangle, as in the coursework) with the mixed Voronoi cell of @meyer2003, which uses
the true Voronoi region inside non-obtuse triangles and falls back to half / a quarter of an
obtuse triangle's area (@fig-weights, right).

#nbfig("03_cotan", "weights.png",
  [Left: the angles $alpha$ and $beta$ opposite the edge $i j$ that weight it in @eq-cot.
  Right: one obtuse triangle split among its three corners by barycentric cells (a third each)
  and by the mixed Voronoi cells of @meyer2003 (the circumcentre lies outside, so the obtuse
  corner takes half and the others a quarter each).], width: 90%, label: <fig-weights>)

== Implementation <sec-cotan-impl>

`meshlap.operators.cotan_matrix` computes the three cotangents of every face at once from dot and
cross products, $cot theta = (e_1 dot e_2) slash norm(e_1 times e_2)$, without trigonometric
functions, and assembles $C$ in one sparse construction; a cached sparsity pattern lets later
calls with new vertex positions (every smoothing step) refill only the values. A triangle of zero
area has no defined cotangent; the coursework's per-face loop computed
`angle_tmp = 1.0 / np.tan(angle_tmp)` whatever the angle, and when its smoothing experiments
collapsed triangles its notebook printed "RuntimeWarning: divide by zero encountered in
double_scalars" and "invalid value encountered in arccos" (its appendix, Section 6) and carried
the infinities and NaNs into its linear solves. We drop such triangles from $C$ (they have no area
to contribute to $M$ either), warn with their count, and optionally clamp $|cot theta|$ as
pmp-library does. This keeps the numbers finite but is not a cure: nearly flat "cap" triangles,
with an angle close to $pi$, have a legitimately huge negative cotangent, and the principled fix
for such meshes is an intrinsic Delaunay Laplacian (robust-laplacian, @sharp2020). A vertex
all of whose triangles have zero area has no area either; `mean_curvature` gives it $H = 0$ — a
stand-in value, not an estimate, which the warning about the dropped triangles flags. As a unit
check of the assembly (both hold by construction, $C_(i i) = -sum_(j != i) C_(i j)$ from the same
weights), the assembled $C$ has rows summing to at most #D.operator_checks.row_sum_max on this
mesh collection and is #if R.results.operator_checks.asymmetry_max == 0 [exactly symmetric] else [symmetric to
#D.operator_checks.asymmetry_max].

== Experiments

#let left = R.results.at("H_left_out", default: ())
#let why(n) = if n in R.results.flat_interior_H_max [#raw(n) is flat inside (its interior $H$
is round-off, at most #D.flat_interior_H_max.at(n)), and @sec-boundary shows its boundary] else [#raw(n) has the same $H$ at every vertex]
@fig-cotan-H shows the cotangent mean curvature on every mesh#if left.len() > 0 [ except
#names(left.map(n => raw(n))), whose panels would show nothing: #left.map(why).join("; ")]. Unlike
$H_u$ it is a curvature, in units of inverse length, and it is large where the surface bends
sharply and small on flat and gently curved parts. Each panel's colour range runs from the 1st
to the 99th percentile of that mesh's $H$.#if R.results.coursework_clip5.len() > 0 [ In these
units the coursework's clip at $plus.minus 5$ (its Section 3 code, `cut_value = [-5, 5]`),
applied to this $H$ (Voronoi areas; the coursework clipped its own barycentric values),
saturates most vertices of
#names(R.results.coursework_clip5.keys().map(n => raw(n))) (fractions
#names(D.coursework_clip5.values().map(v => [#v])) of their vertices).]

#nbfig("03_cotan", "cotan_mean_curvature.png",
  [Cotangent mean curvature $H = 1/2 norm(M^(-1) C x)$ with Voronoi areas, on a
  #scale-note.log, each mesh in its own range (the central #D.percentile % of its
  values).#if "lilium_s" in R.results.open_meshes [ The bright rim of `lilium_s` is the boundary
  artefact of @sec-boundary (the cows' holes are out of view).]], label: <fig-cotan-H>)

#let skipped = R.results.at("agreement_skipped", default: ())
@tab-agreement compares the two operators on every mesh with at least
#D.min_statistics_vertices interior vertices#if skipped.len() > 0 [ (all but
#names(skipped))]. Their Spearman rank correlation, which measures whether they agree on
_where_ the surface is curved whatever their units, lies
#span(D.agreement_range.min, D.agreement_range.max). The other two columns correlate each value
with the local squared edge length $macron(h)^2$#if R.results.columns_vs_agreement != none and not R.parameters.quick [. On these #R.results.agreement.len() meshes the agreement tends to be lower where
$H_u$ follows $macron(h)^2$ more: the rank correlation of $rho(H_u, H)$ with $rho(H_u, macron(h)^2)$ is
#D.columns_vs_agreement.Hu_h2 (two-sided #if R.results.columns_vs_agreement.exact [exact] else [Monte Carlo] permutation p-value
#D.columns_vs_agreement.Hu_h2_p#if R.results.columns_vs_agreement.Hu_h2_p >= 0.05 [, not significant at the 5 % level]), with
$rho(H, macron(h)^2)$ #D.columns_vs_agreement.H_h2 (p = #D.columns_vs_agreement.H_h2_p).
So few meshes support a tendency, not a general law: the operators agree less where $H_u$
follows the edge length more — where it measures the
sampling rather than the shape, as the tangential drift of
@sec-uniform (a median share #span(R1.display.sampling_summary.tangential_min, R1.display.sampling_summary.tangential_max)
of $L_u x$) would lead one to expect; whether the mesh is sampled densely where it is curved
($rho(H, macron(h)^2) < 0$, on every mesh here) does not decide it]. @fig-uniform-vs-cotan maps the
disagreement#if R.results.compare.len() < R.results.agreement.len() [ on four meshes of
@tab-agreement, the two where the operators agree least and the two where they agree most (by
$rho(H_u, H)$): #names(R.results.compare.map(n => raw(n))),] else [ on every mesh of
@tab-agreement:] the ratio
$H_u slash (H macron(h)^2)$ of @tab-sampling at every vertex, which would be $1 slash 4$
everywhere on a regular mesh (the black line on each bar).

#nbfig("03_cotan", "uniform_vs_cotan.png",
  [The ratio $H_u slash (H macron(h)^2)$ of the uniform value to the cotangent mean curvature
  times the local squared edge length, on the meshes of @tab-agreement with the lowest and the
  highest rank correlation $rho(H_u, H)$, on a #scale-note.log,
  each mesh in its own range (the central #D.percentile % of its values). The black line on
  each bar marks $1 slash 4$, the value of a regular valence-6 patch.],
  label: <fig-uniform-vs-cotan>)

#figure(placement: auto,
  tbl((auto, auto, auto, auto),
    ([mesh], [$rho(H_u, H)$], [$rho(H_u, macron(h)^2)$], [$rho(H, macron(h)^2)$]),
    ..D.agreement.map(r => (raw(r.name), r.spearman, r.spearman_Hu_h2, r.spearman_H_h2)).flatten()),
  caption: [Spearman rank correlations at interior vertices: of the uniform and cotangent values,
  and of each with the local squared edge length $macron(h)^2$. #made-by("03_cotan")],
) <tab-agreement>

*Vertex areas.* On the unit sphere the choice of $M$ decides whether $H$ converges uniformly
(@tab-sphere). With #S.vertices vertices the mixed Voronoi areas give a largest relative error
of #S.voronoi.H_max_rel in $H$ and #S.voronoi.K_max_rel in $K$; the barycentric cells of the
coursework give #pair(S.barycentric.H_max_rel, S.barycentric.K_max_rel), and refining does not
remove it. That error sits at the #D.sphere_valence5.count valence-5 vertices
(#D.sphere_valence5.H_err_at_valence5 there, at most #D.sphere_valence5.H_err_elsewhere
elsewhere), where a third of the adjacent area is #D.sphere_valence5.area_ratio_at_valence5
times the Voronoi cell that the cotangent sum of @eq-cot measures: on a sphere every direction
has the same normal curvature, so the shape of the ring does not matter (@sec-forms), but the
area it is divided by does. For $K$, @eq-ring-K with $hat(S) = "Id"$ predicts the error as the
ratio of the two areas: $(1 slash #D.sphere_valence5.area_ratio_at_valence5) - 1 =$
#D.sphere_valence5.K_err_predicted, against the measured #D.sphere_valence5.K_err_at_valence5.
This, and the lower largest error on every family of ellipsoid meshes (@tab-families), is why
`meshlap` uses Voronoi areas by default in every function that takes `mass=`; on the
icosphere ellipsoids they do not give the lower _mean_ error of $K$ (@sec-forms).

#figure(placement: auto,
  tbl((auto, auto, auto, auto, auto, auto),
    ([level], [vertices], [$H$ Voronoi], [$H$ barycentric], [$K$ Voronoi], [$K$ barycentric]),
    ..D.sphere.map(r => (r.level, r.vertices, r.voronoi.H_max_rel, r.barycentric.H_max_rel,
      r.voronoi.K_max_rel, r.barycentric.K_max_rel)).flatten()),
  caption: [Largest relative error of $H$ and $K$ over the vertices of an icosphere of radius 1. #made-by("03_cotan")],
) <tab-sphere>

== The boundary <sec-boundary>

At a boundary vertex part of the one-ring is missing. @eq-cot then sums the weights of the
triangles that exist only, so $C x$ no longer cancels and points into the mesh even on a flat
plane, where $H$ is $0$ everywhere. @tab-boundary measures it on the open meshes: the median and
largest $H$ on the boundary against the interior, and where the median boundary value ranks
among the interior values (100 % would be above all of them) — a statistic that means the same
with #R.results.boundary.map(r => r.boundary_vertices).sorted().first() boundary vertices as with
#R.results.boundary.map(r => r.boundary_vertices).sorted().last(). On every
one of them the median boundary value exceeds the interior median#if R.parameters.quick [.] else [; on
`curvatures/plane`, which is flat, the boundary values are the only nonzero ones, while on the
cows a small hole competes with genuinely curved parts.] The last column gives the same rank
after the treatment below.

#figure(placement: auto,
  tbl((auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [boundary\ vertices], [median $H$\ boundary], [max $H$\ boundary],
     [median $H$\ interior], [median rank\ raw (%)], [median rank\ filled (%)]),
    ..D.boundary.map(r => (raw(r.name), r.boundary_vertices, r.H_boundary_median, r.H_boundary_max,
      r.H_interior_median, r.boundary_rank_median, r.boundary_rank_median_filled)).flatten()),
  caption: [The boundary artefact of the cotangent mean curvature. Median rank: the median,
  over the boundary vertices, of the percentage of interior vertices with a smaller $H$ (100 %:
  above all of them), for the raw values and after `fill_boundary`. #made-by("03_cotan")],
) <tab-boundary>

*Treatment.* The boundary values are not curvature estimates at all, so rather than patching the
operator we replace them: `meshlap.curvature.fill_boundary` solves, for the boundary vertices
only, the discrete Laplace equation $(L_u g)_i = 0$ at every boundary vertex $i$, for a field $g$
equal to $H$ at the interior vertices — each boundary value becomes the average of its
neighbours, i.e. the harmonic extension of the interior field. It is one small sparse solve, needs no ghost geometry, and leaves every interior value
untouched. After it the largest boundary value is
#D.boundary.map(r => [#r.H_filled_boundary_max (#raw(r.name))]).join(", ") (@fig-boundary). It uses
uniform (graph) weights, and boundary vertices with no path to an interior vertex keep their
values, with a warning. The coursework suggested that "we can calculate the mean curvature of
boundary points by adding some non-existent points based on symmetry" (its Section 3.3, Figure
8 c); such ghost vertices repair flat boundaries exactly but need a choice of reflection on
curved ones and change the operator itself, which the coursework's smoothing sections reuse.

#let LT = D.lattice
#let OS = D.open_surface
#let OSR = R.results.open_surface.rows
*How the artefact grows, and what the filled values are worth.* On a flat patch of equilateral
triangles of side $h$, a vertex on a straight boundary has half a hexagon of three faces: its
two interior edges have weight $1 slash sqrt(3)$ and its two boundary edges $1 slash (2 sqrt(3))$,
so $C x = (0, h)$ points into the patch, while its Voronoi area is $sqrt(3) h^2 slash 4$; hence
$H = 2 slash (sqrt(3) h)$, which grows like $1 slash h$ under refinement. Measured on patches of
#names(LT.rows.map(r => r.cells)) cells a side, $H h$ at every such vertex lies
#span(R.display.lattice.rows.map(r => r.H_times_h_min).sorted().first(), R.display.lattice.rows.map(r => r.H_times_h_max).sorted().last())
($2 slash sqrt(3) =$ #LT.predicted_H_times_h), while the interior values are round-off (at most
#R.display.lattice.rows.last().interior_H_max). A curved open surface whose $H$ is known and not
constant shows the same growth: the subdivided icosphere ellipsoid of @sec-forms, keeping only
the faces whose three vertices lie below the plane $z =$ #OS.cut_z. Its boundary is therefore a
jagged line of vertices a little below the cut. The exact $H$ on the cut itself runs from
#OS.H_true_cut_min to #OS.H_true_cut_max\; at the boundary vertices it runs from
#R.display.open_surface.rows.last().H_true_boundary_min to
#R.display.open_surface.rows.last().H_true_boundary_max at level #OSR.last().level
(#R.display.open_surface.rows.first().H_true_boundary_min to
#R.display.open_surface.rows.first().H_true_boundary_max at level #OSR.first().level), and the
errors below are against that value at each vertex. Over levels
#names(OSR.map(r => str(r.level))) the median relative error of the raw boundary values grows
#fromto(R.display.open_surface.rows.first().raw_rel_error_median, R.display.open_surface.rows.last().raw_rel_error_median)
(order #OS.raw_slope in $h$), while that of the filled values falls
#fromto(R.display.open_surface.rows.first().filled_rel_error_median, R.display.open_surface.rows.last().filled_rel_error_median)
(order #OS.filled_slope\; largest #R.display.open_surface.rows.last().filled_rel_error_max at
level #OSR.last().level, #R.display.open_surface.rows.first().filled_rel_error_max at level
#OSR.first().level): the average of the neighbours is off by about the change of $H$ across
one ring, a first-order extrapolation. On this cut ellipsoid, the only open surface here with a
known $H$, a filled value is thus a stand-in for the boundary curvature whose error falls like
$h$, not a measurement of it; where a feature reaches the boundary it is smoothed away.

#nbfig("03_cotan", "boundary.png",
  [Cotangent $H$ at the boundary vertices of each open mesh, before ("raw", circles) and after
  ("filled", crosses) replacing the boundary values by the harmonic extension of the interior
  values, the vertices in order of their raw value; the lines give the median and the
  #D.percentile\th percentile of the mesh's interior values#if R.results.flat_interior_H_max.len() > 0 [
  (round-off, so on the axis, on the flat #names(R.results.flat_interior_H_max.keys().map(n => raw(n))))].
  The boundary vertices cover too little of a rendered mesh for a colour map to show them.],
  label: <fig-boundary>)

== Where this differs from the original <sec-cotan-differs>

The coursework used barycentric areas ("I used the same method to obtain the area", its Section
3.2) and found that "this method's mean curvature Figure 7 is very consistent with expectations"
(its Section 3.3). Measured, the barycentric choice leaves the errors of @tab-sphere and the
higher largest errors of @tab-families; switching to Voronoi areas is a one-word change in
`mass_matrix` and is the default here, though on the icosphere ellipsoids the mean error of $K$
is slightly lower with barycentric areas (@sec-forms). The coursework's three loops (@sec-uniform)
are replaced by vectorised code. On a torus of #T.faces faces and #T.vertices vertices, on the
machine that built this PDF, with each loop run #T.repeat_loop times and each vectorised
function #T.repeat_vectorised times after one untimed warm-up call (CPU time; the ratios use the
unrounded times), the median loop over vertices for $L_u$ took #T.uniform.loop_median_s s against
#T.uniform.vectorised_median_s s for `uniform_laplacian`, #T.uniform.ratio_median times slower
(#span(T.uniform.ratio_low, T.uniform.ratio_high) over all pairs of runs, slowest against
fastest), the loop over faces for $K$ #T.gaussian.loop_median_s s against
#T.gaussian.vectorised_median_s s for `gaussian_curvature` (#T.gaussian.ratio_median times;
#span(T.gaussian.ratio_low, T.gaussian.ratio_high)), and the loop over faces for $C$
#T.cotan.loop_median_s s against #T.cotan.vectorised_median_s s for `laplace_beltrami`
(#T.cotan.ratio_median times; #span(T.cotan.ratio_low, T.cotan.ratio_high)). The vectorised
calls take milliseconds, so these ratios carry the machine's noise; only their size, a factor
of more than ten, is the claim. These timings depend on the machine, so the notebook writes
them, every run of them, to `figures/03_cotan/timings.json`, apart from its deterministic
`results.json`. `notebooks/03_cotan.py` times them (`meshlap._coursework` reproduces the loops, and a test checks
they give the same values); `bench/operators.py` compares our assembly with libigl's and
gpytoolbox's up to a million faces.
