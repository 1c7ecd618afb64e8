#import "../lib.typ": *
#let R = results("01_uniform")
#let D = R.display

= The uniform Laplacian <sec-uniform>

== Method

The uniform Laplacian treats the mesh as a graph. With $A$ the vertex adjacency matrix and
$D = "diag"(d_i)$ the vertex degrees,
$ L_u = D^(-1) A - "Id", quad (L_u x)_i = 1/d_i sum_(j in cal(N)(i)) (x_j - x_i), $ <eq-uniform>
the vector from a vertex to the centroid of its one-ring — the "umbrella" operator of Taubin's
signal-processing view of fairing @taubin1995. Its rows sum to zero, so constants are
in its kernel. By analogy with $Delta x = -2 H bold(n)$ the coursework takes
$H_u = 1/2 norm(L_u x)$ as a mean curvature. That analogy is loose: on a regular valence-6 patch
with edge length $h$, a Taylor expansion gives $L_u x approx h^2/4 Delta x$, so
$H_u approx H h^2 slash 4$ — it has units of length and follows the sampling density. On
irregular one-rings $L_u x$ also gains a tangential part, a drift of the vertex towards the
centroid of its neighbours along the surface, that the expansion does not have: where the
irregularity is a fixed fraction of $h$ it is $O(h)$, against the $O(h^2)$ of the normal part
(measured below on a jittered ellipsoid), so on a fine mesh whose rings stay that irregular
it is most of $L_u x$. We keep
the name $H_u$ for comparison with the original but never read it as a curvature.

The Gaussian curvature is the angle defect divided by a vertex area,
$ K_i = Theta_i / A_i, quad Theta_i = cases(2 pi - sum_j theta_j & "interior vertex", pi - sum_j theta_j & "boundary vertex") $ <eq-gauss>
where the $theta_j$ are the corner angles at vertex $i$ and $A_i$ is its vertex area. The
coursework used the barycentric cell ("The final result divided by 3 is the area corresponding
to each vertex", its Section 1.2; @fig-cells); `meshlap` uses the
mixed Voronoi cell of @meyer2003 by default, everywhere (`mass="voronoi"`): on the sphere it is
the area with which $H$ and $K$ converge (@sec-cotan), and on the ellipsoid it gives the lower
largest error, though not always the lower mean error (@sec-forms). At a boundary vertex
(@fig-cells, right) $Theta_i = pi - sum_j theta_j$ is the integrated _geodesic_ curvature of the
boundary curve there (its turning angle), so $Theta_i slash A_i$ is a turning angle divided by an
area — not a Gaussian curvature, and not comparable with the interior values; our
figures show $K$ at interior vertices only. A _pinched_ vertex, whose faces form $k > 1$ fans
(two cones or two sheets touching at a point), is $k$ points of the surface, and gets the sum of
their defects: with $b$ boundary edges at the vertex,
$Theta_i = 2 pi k - b pi slash 2 - sum_j theta_j$ (for $k = 1$ and $b in {0, 2}$ the two cases
above). This rule is our own short derivation, not taken from
the literature: split the vertex into one vertex per fan; a fan that is closed round the vertex
gets $2 pi$ minus its angles, a fan that is open (bounded by two boundary edges) $pi$ minus its
angles, and there are $b slash 2$ open fans. On the split surface the discrete Gauss–Bonnet
theorem of a manifold mesh @meyer2003 then gives $sum_i Theta_i = 2 pi chi'$ for every mesh in
which no edge has more than two faces, where $chi'$ is the Euler characteristic of the surface
the mesh describes: the mesh's $chi$ with every pinched vertex split into one vertex per fan,
$chi' = chi + sum_i (k_i - 1)$.

#nbfig("01_uniform", "cells.png",
  [Left: the barycentric cell of a vertex $i$, joining the midpoints of its edges and the
  centroids of its faces (a third of each face). Right: a boundary vertex on a bent boundary, whose
  faces fill less than half a turn; its defect $pi - sum_j theta_j$ is the boundary's turning
  angle there (zero only where the boundary is straight).], width: 70%,
  label: <fig-cells>)

== Implementation

$L_u$ is assembled once from the unique edges (`meshlap.operators.uniform_laplacian`): one sparse
matrix from the edge list, scaled by $1 slash d_i$; an isolated vertex gets a zero row instead of a
division by zero. Corner angles come from $"atan2"(norm(e_1 times e_2), e_1 dot e_2)$ for all faces
at once (`meshlap.geometry.face_angles`), which stays accurate near $0$ and $pi$ where the
coursework's `np.arccos(np.sum(a * b) / np.linalg.norm(a) / np.linalg.norm(b))` (its appendix,
Section 1 code) loses digits and can return NaN — its own output prints "RuntimeWarning:
invalid value encountered in arccos" (appendix, Section 6); they are summed
per vertex with one `bincount`. No Python loop runs over vertices or faces. The original did
loop: its Section 1.2 says "I use `numpy` vectorisation to build the matrix", but its code fills
the `lil_matrix` of $L_u$ row by row, `for idx in range(N)`; for $K$ it says "I iterate through
each face to calculate the angles and areas" (Section 1.2), and for $C$ "I traverse the angles
of each face" (Section 3.2). @sec-cotan-differs times all three loops.

== Experiments

@fig-uniform-H shows $H_u$ on every mesh
#if R.parameters.quick [of the quick build] else [of the original coursework]#if D.has_substitute == "true" [ (the coursework's `dragon.obj` could
not be obtained; `dragon_substitute` is a different, genus-1 dragon of 50k vertices from a public
repository, so its panel is not comparable with the original)]. #let CC = D.coursework_clip_summary
#if R.results.figure_left_out.len() > 0 [(#names(R.results.figure_left_out.map(n => raw(n))), with
fewer than #D.min_statistics_vertices vertices, all of them corners alike by symmetry, is left
out of both figures and of the sampling statistics at the end of this section; it is in the
Gauss–Bonnet table.) ]Each panel has its own
colour range, the central #D.percentile % of its values, with its own colour bar (the
coursework's colouring, and what it does to these fields, is discussed in
@sec-uniform-differs). Read as a curvature, @fig-uniform-H
misleads: how much of $H_u$ follows the sampling rather than the shape is measured at the end of
this section.

#nbfig("01_uniform", "uniform_mean_curvature.png",
  [The uniform value $H_u = 1/2 norm(L_u x)$ (a length, not a curvature) on a #scale-note.log,
  each mesh in its own range (the central #D.percentile % of its values) with its own colour
  bar.], label: <fig-uniform-H>)

#let open-meshes = R.results.meshes.filter(r => r.boundary_edges > 0).map(r => r.name)
#let pinched-rows = R.results.pinched
#let GC = D.gauss_bonnet_cases
@tab-gauss-bonnet checks Gauss–Bonnet on every mesh: the total angle defect equals $2 pi chi'$
to rounding error#if open-meshes.len() > 0 [, including on the meshes with a boundary
(#names(open-meshes.map(n => raw(n)))), where the boundary rule of @eq-gauss is needed]. On a mesh alone this
checks bookkeeping, not accuracy: the identity holds on _any_ triangulation in which each
triangle's angles sum to $pi$ (a sum over faces regrouped by vertices), however badly the
$Theta_i$ approximate the curvature — and whatever value a pinched vertex gets, as long as $chi$
is counted to match. A rule that gives every vertex a single $2 pi$ passes as well, with the
mesh's own $chi$#if pinched-rows.len() > 0 [, although on #names(pinched-rows.map(r => raw(r.name)))
it gives the pinched vertex $Theta =$ #D.pinched.first().one_fan_rule, about $-2 pi$: a spurious
defect, where the sum of its #D.pinched.first().fans fans' defects is
#D.pinched.first().defect, below the largest defect among its neighbours
(#D.pinched.first().ring_max_abs_defect)].
Two glued surfaces whose total curvature is known without counting the mesh can fail the test,
and do not: two icospheres touching at a vertex total $2 pi dot$ #GC.first().total_over_2pi
(two spheres, $8 pi$, where the mesh's $chi$ is #GC.first().mesh_chi), and their shared vertex
carries #GC.first().vertex_defect, twice the defect of that vertex on one sphere (the one-fan
rule gives #GC.first().one_fan_rule); two flat squares touching at a corner, a vertex on
#GC.last().boundary_edges_at_vertex boundary edges, total $2 pi dot$
#GC.last().total_over_2pi (two discs; the mesh's $chi$ is #GC.last().mesh_chi), and their
shared corner carries #GC.last().vertex_defect $= pi$, two right-angled corners turning by
$pi slash 2$ each (the one-fan rule, $2 pi - b pi slash 2 - sum theta$, gives
#GC.last().one_fan_rule). The tests add the bowtie of two triangles and the camel's pinched
vertex split by hand. Accuracy is measured against exact curvature in @sec-forms.

#figure(placement: auto,
  tbl((auto, auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [vertices], [faces], [boundary\ edges], [pinched\ vertices], [$chi$], [$chi'$],
     [$|sum Theta - 2 pi chi'|$]),
    ..D.meshes.map(r => (raw(r.name), r.vertices, r.faces, r.boundary_edges, r.pinched_vertices,
      r.chi, r.chi_surface, r.gauss_bonnet_error)).flatten(),
  ),
  caption: [Discrete Gauss–Bonnet: the total angle defect against $2 pi chi'$, with $chi'$ the
  Euler characteristic of the surface (the mesh's $chi$ with its pinched vertices split). On a
  mesh alone it checks the bookkeeping; the glued cases of the text check the rules. #made-by("01_uniform")],
) <tab-gauss-bonnet>

#let cube-row = D.meshes.find(r => r.name == "cube")
@fig-gauss-K shows the Gaussian curvature, with Voronoi areas, at the interior vertices (boundary
vertices green). Its sign is what the uniform value cannot give#if R.parameters.quick [: it
separates the elliptic parts (red) from the saddles (blue)] else [: on the two bumpy cubes it
separates the elliptic tips of the bumps (red) from the saddle-shaped rims round them (blue),
with $K approx 0$ on the flat parts between#if cube-row != none [ (in `cube.obj`, left out of the figure, each of the 8 vertices
carries $Theta =$ #cube-row.defect_max, $pi slash 2$, and the total is $4 pi$)]. On the
bunny and the cows the pointwise $K$ changes sign from vertex to vertex on top of the shape
(all over the bunny's body), and its largest values sit on the extremities: the bunny's ears and
feet, and the cows' heads and legs]. The colour scale is
$"asinh"(K slash s)$: linear for $|K| < s$ and logarithmic beyond, with $s$ the median $|K|$ of
each mesh (#names(D.K_asinh_width.pairs().map(p => [#p.last() for #raw(p.first())]))), marked on
each bar by two black lines at $plus.minus s$. The range is symmetric, up to the
#D.percentile_K\th percentile of $|K|$, so about #(100 - R.results.percentile_K) % of a mesh's vertices
saturate (measured: a fraction #(R.display.K_saturated_max) at most); half of each mesh's vertices, those
with $|K| < s$, take the colours between the black lines.

#nbfig("01_uniform", "gaussian_curvature.png",
  [Gaussian curvature $K$ (angle defect over the Voronoi area) at the interior vertices
  (boundary vertices green), blue negative, red positive, on an #scale-note.asinh: linear
  between the black lines at $plus.minus s$ on each bar, $s$ the mesh's median $|K|$ (given in
  the text). Each range is symmetric about zero, up to the #D.percentile_K\th percentile of
  the mesh's $|K|$.], label: <fig-gauss-K>)





*The uniform operator follows the sampling and the ring layout, not the shape.* A UV sphere of radius
#D.uv_sphere.radius with #D.uv_sphere.vertices vertices has constant mean curvature
but crowded vertices near its poles. Its $H_u$ varies with a coefficient of variation (standard
deviation over mean) of #D.uv_sphere.cv_uniform, while the cotangent estimate of @sec-cotan varies
by #D.uv_sphere.cv_cotan (@fig-uv-sphere). Most of that spread is drift, not density: the two
rings next to the poles, the bright rings of the figure, carry #D.uv_sphere.polar_ring_over_mean
times the mean, because their one-rings are lopsided (the pole, of valence
#R.parameters.uv_sphere.count.first(), on one side, the next ring on the other). Without the
poles and those two rings the coefficient of variation is
#D.uv_sphere.cv_uniform_without_polar_rings, and what is left follows the density: the mean of
$H_u$ per ring falls from #D.uv_sphere.inner_ring_max_over_mean times the mean at the equator
to #D.uv_sphere.inner_ring_min_over_mean next to the polar rings, as the edges shorten.

#nbfig("01_uniform", "uv_sphere.png",
  [A UV sphere, whose true mean curvature is constant. Left: $H_u$, right: the cotangent $H$ of
  @sec-cotan, each divided by its mean and shown on one common #scale-note.linear.], width: 60%,
  label: <fig-uv-sphere>)

#let skipped = R.results.at("sampling_skipped", default: ())
@tab-sampling looks at every mesh with at least #D.min_statistics_vertices interior vertices at
which both values are positive#if skipped.len() > 0 [ (all but #names(skipped), too small for
statistics)]: the ratio $H_u slash (H macron(h)^2)$, with $H$ the cotangent mean curvature of
@sec-cotan and $macron(h)^2$ the mean squared length of the edges at the vertex, has a median
#span(D.sampling_summary.median_min, D.sampling_summary.median_max), against the $1 slash 4$ of
a regular patch. The median share of $L_u x$ that lies in the tangent plane — the drift — is
#span(D.sampling_summary.tangential_min, D.sampling_summary.tangential_max) when the tangent
plane is that of the area-weighted vertex normal (`meshlap.geometry.vertex_normals`)#if R.results.sampling_summary.tangential_min > 0.5 [: on these meshes most
of the umbrella vector does not point along the normal at all]. The share depends on that choice,
since the vertex normal of a mesh is itself an estimate: the angle-weighted normal gives the
second value of that column. The normal part alone does not follow the expansion either: its median ratio
$1/2 |bold(n) dot L_u x| / (H macron(h)^2)$ is
#span(D.normal_ratio_range.min, D.normal_ratio_range.max), below the $1 slash 4$ of a regular
patch on every mesh (why it is lower is not measured here). $H_u$ is thus neither $H h^2 slash 4$ nor any fixed multiple of it; most
of it is drift, and how much depends on how each one-ring is laid out. The CV column shows how
unevenly each mesh is sampled (the coefficient of variation of $macron(h)^2$ over its vertices);
the last column gives the Pearson correlation $r$ of $log(H_u slash H)$ with $log macron(h)^2$:
$r^2$ is the share of the variance of that log-ratio which the local edge length explains.

#figure(placement: auto,
  tbl((auto, auto, auto, auto, auto, auto),
    ([mesh], [median $H_u slash (H macron(h)^2)$\ (IQR)], [normal part\ alone],
     [tangential share,\ area / angle $bold(n)$], [CV of $macron(h)^2$], [$r$]),
    ..D.sampling.map(r => (raw(r.name), [#r.ratio_median\ (#r.ratio_q1–#r.ratio_q3)],
      r.normal_ratio_median,
      [#r.tangential_share_median / #r.tangential_share_angle_median], r.h2_cv,
      r.corr_log_ratio_log_h2)).flatten(),
  ),
  caption: [The uniform value against the cotangent mean curvature and the local edge length,
  at interior vertices. A regular valence-6 ring of equilateral triangles gives a ratio of
  $1 slash 4$ and no tangential part; no mesh here is made of such rings, so $1 slash 4$ is a
  reference, not a prediction. Normal part alone: median of $1/2 |bold(n) dot L_u x| slash (H macron(h)^2)$ (area-weighted
  $bold(n)$). Tangential share: median of $norm((L_u x)_"tangent") slash norm(L_u x)$, with the
  area-weighted and the angle-weighted vertex normal. CV:
  coefficient of variation of $macron(h)^2$. $r$: Pearson correlation of $log(H_u slash H)$
  with $log macron(h)^2$. #made-by("01_uniform")],
) <tab-sampling>

#let TJ = D.tangential.jittered
#let TP = D.tangential.plain
*Why the drift dominates.* Where the rings' irregularity is a fixed fraction of the edge length
(assumed here, not measured on the scans), the tangential part of $L_u x$ is $O(h)$ — the centroid of the neighbours is off
the vertex by a fraction of $h$ — while the normal part is the $O(h^2)$ of the expansion above;
so refining makes the share tend to 1. Measured on the golden-spiral ellipsoids of @sec-forms
with every vertex moved along the surface by up to #TJ.jitter spacings
(#TJ.rows.first().vertices to #TJ.rows.last().vertices vertices, exact normals), the median
normal part falls at order #TJ.normal_slope and the median tangential part at order
#TJ.tangential_slope, and the median share rises from #TJ.rows.first().share_median to
#TJ.rows.last().share_median. Without the jitter the rings tend to lattice rings, both parts fall
like $h^2$ (orders #TP.normal_slope and #TP.tangential_slope), and the share stays
#span(R.display.tangential.plain.rows.map(r => r.share_median).sorted().first(), R.display.tangential.plain.rows.map(r => r.share_median).sorted().last()): rings that tend to lattice rings on a curved surface keep a tangential part of the
same order as the normal one, so "no tangential part" belongs to the equilateral ring alone.


== Where this differs from the original <sec-uniform-differs>

The coursework wrote $Delta_"uni" f(v_i) = -2 H bold(n)$ (its Eq. 3) with "$bold(n)$ [...] the
normal of vertex $v_i$", without fixing its orientation, and wrote in its Section 1.3: "As can be
seen in Figure 2, the uniform mean curvature has negative values at the convex points of the
surface, positive values at the concave points, and near zero values at the saddle points". The
sign is a convention, not a finding: with the normal of its own Section 2,
$bold(n) = X_u times X_v slash norm(X_u times X_v)$ (its Eq. 14), which points inwards on the
ellipsoid (@sec-forms), a convex point has $H < 0$, as it says; with the outward normal,
$H = -1/2 (L x) dot bold(n) > 0$ there — the signed value that
`meshlap.curvature.mean_curvature(..., signed=True)` returns (positive on a sphere, tested). Nor is
the mean curvature near zero at a saddle in general: $H = (k_1 + k_2) slash 2$ vanishes only
where $k_1 = -k_2$; what marks a saddle is $K = k_1 k_2 < 0$ (@fig-gauss-K).
None of the coursework's computed mean-curvature fields is signed: it had already chosen "the
*absolute* value of mean curvature" (its Section 1.1, Eq. 4), and its code returns
`Mean_curvature = 0.5 * np.linalg.norm(Lap_value, axis = 1)` $>= 0$ (appendix, Section 1),
drawn in its Figure 3; its Figure 2, which the sentence cites, is captioned "Gaussian curvature
results". The coursework already attributed "some strange
high values of mean curvature" to the sampling, "because the vertices are not uniform" (Section
1.3, on its Figure 3); what is new here is the measurement of how: the ratio to
$H macron(h)^2$ and its spread (@tab-sampling), the share of the umbrella vector that is
tangential drift, and the UV sphere, on which $H_u$ varies #D.uv_sphere.cv_uniform (CV) where
the curvature is constant. On every irregular sampling tested here this is a property of the
operator, not of a few bad vertices. The coursework also divided the angle defect
$2 pi - sum_j theta_j$ — its Eq. 5, at every vertex, boundary or not — by barycentric areas ("I
used the Barycentric cells method", Section 1.2), and coloured the boundary values with the
interior ones (`visualize(MODEL, gaussian_curvature, ...)` over all vertices, appendix,
Section 1); we use Voronoi areas (@sec-forms and @sec-cotan measure both) and leave the
boundary out (@eq-gauss).

*Colour scales.* The coursework
coloured its fields in two steps: clip, then stretch the clipped field from its minimum to its
maximum over the colour map (its `visualize()`: `vmin, vmax = np.min(data_color),
np.max(data_color)`). Its captions give the clip as $plus.minus 3$ ("visualised by setting all
mean curvature above 3 […] and normalisation", Figures 2–4 and 7–8);
its code uses `cut_value = [-3, 3]` in Section 1 and `cut_value = [-5, 5]` in Section 3. For
$H_u$ the clip does nothing on these meshes — it changes #if R.results.coursework_clip_summary.H_u_clipped_max == 0 [none of the values] else [a fraction #CC.H_u_clipped_max of the values at most], since $H_u$ is a length of the order of the
edges and stays below 3 here — and the picture is set by the stretch: the top colour goes to the
largest value, which is #span(CC.H_u_max_over_p99_min, CC.H_u_max_over_p99_max) times the 99th
percentile, so a
few outlying vertices push the rest of the mesh into the lower colours. The clip bites for the
fields that carry inverse powers of length ($K$ is in $1 slash "length"^2$, $H$ in
$1 slash "length"$): on the meshes whose median $|K|$ exceeds 3
(#names(CC.K_clipped_big.keys().map(n => raw(n)))) it would move a fraction
#names(CC.K_clipped_big.values().map(v => [#v])) of the interior $K$ values to $plus.minus 3$
(measured on `meshlap`'s $K$ with Voronoi areas at interior vertices, not on the coursework's
barycentric $K$ at every vertex)
(the same happens to the cotangent $H$, @sec-cotan).
