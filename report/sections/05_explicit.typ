#import "../lib.typ": *
#let R = results("05_explicit")
#let D = R.display
#let N = R.results
#let quick = R.parameters.quick
// In the full report every figure and table sits in the flow, after the paragraph that first
// cites it: a float moved to the top or bottom of a page cuts the sentence that runs across that
// page's edge, and the placement of these sections was tuned so that no page is left more than a
// fifth blank. The quick build's text and figures differ, so there they float (auto).
#let flow = if quick { auto } else { none }
#let nbfig = nbfig.with(placement: flow)
// The closed mesh first, the open one second (fandisk_ns and plane_ns in the full build).
#let C0 = D.meshes_info.at(0)
#let O0 = D.meshes_info.at(1)
#let c0 = N.meshes_info.at(0)
#let o0 = N.meshes_info.at(1)
#let its = D.iterations
#let last = its.last()
#let mid = its.at(1)
#let drift(i) = D.drift.at(i)
#let opC = D.operator.at(0)
#let opO = D.operator.at(1)
#let B(name, f) = D.bracket.find(b => b.name == name and b.over_stable == f)
#let EQ = D.equilateral
#let TC = C0.top_mode
#let TO = O0.top_mode
// The stable λ of the grid whose refreshed runs the text follows: the middle one on the closed
// mesh (the original's "good choice"), the smallest on the open one.
#let WC = C0.lams.at(1).refreshed.watch
#let WO = O0.lams.at(2).refreshed.watch
#let BD = D.boundary.at(0)

= Explicit Laplacian smoothing <sec-explicit>

== Method

Explicit smoothing moves every vertex along the Laplacian of the positions,
$ P^((t+1)) = P^((t)) + lambda L P^((t)), quad L = M^(-1) C, $ <eq-explicit>
which is forward Euler on the diffusion flow $partial_t P = L P$; since $L P = -2 H bold(n)$
(@eq-lb) it is a step of mean-curvature flow @desbrun1999. Two facts decide how it behaves, and the
original report used neither.

*λ has units.* $C$ is dimensionless and $M$ an area, so $L$ is an inverse length² and $lambda$ a
length²: the same $lambda$ is a timid step on a large mesh and a violent one on a small or finely
sampled one. This is why, as the original found (§5.2), "for different meshes, we need to choose
different lambda values". We give every $lambda$ also as a multiple of $macron(h)^2$, the mean
squared edge length.

*The step has a limit.* With the operator held fixed, write $P$ in the eigenbasis of
$-C phi_k = mu_k M phi_k$ ($0 = mu_0 <= mu_1 <= dots.h.c <= mu_max$, $M$-orthonormal). One step
multiplies the $k$-th coefficient by $1 - lambda mu_k$. The constant mode ($mu_0 = 0$, a
translation) keeps its factor 1 at every $lambda$; every other mode shrinks, $|1 - lambda mu_k| <
1$, if and only if
$ 0 < lambda < lambda_s = 2 / mu_max. $ <eq-stable>
At $lambda = lambda_s$ the top mode's factor is $-1$: it flips sign each step and never decays.
Beyond, it grows by $|1 - 2 lambda slash lambda_s|$ per step. `smoothing.stable_step` with
`exact=True` computes $mu_max$ with one Lanczos call (ARPACK on the symmetric
$M^(-1 slash 2)(-C)M^(-1 slash 2)$). By default `stable_step` returns instead a step that is
provably safe and costs one pass over the faces: $2 slash overline(mu)$ with $overline(mu) >=
mu_max$ the element-by-element bound of Fried @fried1972: $-C$ and the lumped $M$ are sums of
per-triangle matrices, and the largest eigenvalue of the pencil is at most the largest of the
triangles' own pencils as long as every triangle's share of the mass is non-negative, which
holds for the mixed Voronoi areas used here (pure circumcentric Voronoi areas go negative on
obtuse triangles, and the bound with them would not hold). Here $lambda_s$ is #C0.stable_over_bound times that step on
#c0.short and #O0.stable_over_bound times on #o0.short. The experiments below use the true
$lambda_s$; @tab-stable lists it.

#figure(
  tbl((auto, auto, auto, auto, auto, auto),
    ([mesh], [vertices], [$macron(h)^2$], [$lambda_s$], [$lambda_s slash macron(h)^2$],
     [$lambda_s$ uniform]),
    ..D.meshes_info.map(r => (r.short, r.vertices, r.h2, r.stable_step, r.stable_over_h2,
      r.stable_step_uniform)).flatten()),
  caption: [Stability limit $lambda_s = 2 slash mu_max$ of the explicit step (cotangent operator,
  mixed Voronoi areas), in the mesh's units (a length²), and relative to the mean squared edge
  length; for the uniform operator (last column) $lambda$ is dimensionless.],
) <tab-stable>

*What sets $mu_max$.* On a regular mesh of equilateral triangles of edge $h$ every cotangent
weight is $1 slash sqrt(3)$ and the highest mode is constant on each of the three
sublattices, with values proportional to $(2, -1, -1)$ (or $(0, 1, -1)$; the two span it), so
that every vertex's six neighbours average $-1 slash 2$ of its own value and
$mu_max = 6 slash h^2$ and $lambda_s = h^2 slash 3$; `stable_step` on a flat equilateral patch
of #EQ.vertices vertices gives $lambda_s slash h^2 =$ #EQ.stable_over_h2. On #c0.short it is
#C0.stable_over_h2, #TC.below_equilateral times smaller.
#if not quick [The cause is a single sliver: the top eigenvector puts 90 % of its $M$-energy on
#TC.vertices_90 vertices and all but #TC.energy_beyond_5 of it on five, around a vertex one of
whose triangles has angles of #TC.min_angle_at_top° and #TC.max_angle_at_top° (1 % of the mesh's
triangles have a smallest angle under #TC.mesh_min_angle_p1°, the median is
#TC.mesh_min_angle_median°); the largest cotangent weight of an edge at that vertex is
#TC.max_weight_at_top, against a median edge weight of #TC.median_weight. That vertex alone
bounds $mu_max$ from below: the Rayleigh quotient of its indicator, $-C_(i i) slash M_(i i)$, is
#box[#TC.vertex_bound_h2$slash macron(h)^2$] against $mu_max =$
#box[#TC.mu_max_h2$slash macron(h)^2$]. On #o0.short there is no sliver: the top mode spreads over
#TO.vertices_90 vertices whose triangles have angles between #TO.min_angle_at_top° and
#TO.max_angle_at_top°, and $lambda_s slash macron(h)^2$ is #TO.below_equilateral times below the
equilateral value.] For the uniform operator $lambda$ is dimensionless and $lambda_s >= 1$ (its
eigenvalues lie in $[0, 2]$): #C0.stable_step_uniform and #O0.stable_step_uniform here.

`smoothing.explicit` refreshes $C$ and $M$ from the current positions every iteration, as the
original did, but by refilling a cached sparsity pattern (@sec-cotan-impl) instead of
re-assembling; `update=False` keeps the input's operator (linear diffusion), `fixed=` pins
vertices, `laplacian="uniform"` swaps in the umbrella operator. A step that produces NaN or
infinite coordinates raises `SmoothingError`, naming the iteration and $lambda$.

== The original's experiment, predicted <sec-explicit-grid>

The original ran $lambda in {0.1, 10^(-4), 10^(-6)}$ for 10, 50 and 300 iterations on both meshes
(`LAMBDA_list = [0.1, 0.0001, 0.000001]`, `max_iter_list = [10, 50, 300]` in its appendix).
#if quick [This quick build uses procedural meshes with noise instead, and
$lambda$ at the multiples of $lambda_s$ that the original's values have on fandisk_ns.]
@tab-explicit-predict puts each $lambda$ against @eq-stable before running anything, then checks the
prediction with the operator held at the input's (where @eq-stable is exact): the roughness
$norm(L P)_M$ grew in exactly the runs predicted unstable, at the predicted rate per step to
within #D.growth_tolerance_percent % (measured over the last finite steps; the top of the
spectrum is clustered, so the measured rate approaches $|1 - lambda mu_max|$ from below), until
the coordinates overflowed; it fell in all the others.



With the operator refreshed, as in the original, the unstable runs of the grid do not overflow:
the first step throws vertices far across the shape and the mesh crumples into the spiky tangle of
@fig-explicit-grid. At the largest $lambda$ it then stays about that size (largest vertex
displacement after #its.at(0) and #last iterations:
#pair(C0.lams.at(0).refreshed.max_displacement_over_diag.at(str(its.at(0))),
C0.lams.at(0).refreshed.max_displacement_over_diag.at(str(last))) times the bounding-box diagonal
on #c0.short, #pair(O0.lams.at(0).refreshed.max_displacement_over_diag.at(str(its.at(0))),
O0.lams.at(0).refreshed.max_displacement_over_diag.at(str(last))) on #o0.short).
#for (i, info) in N.meshes_info.enumerate() {
  for (j, row) in info.lams.enumerate() {
    if j > 0 and row.predicted_unstable {
      let d = row.refreshed.max_displacement_over_diag
      let dd = D.meshes_info.at(i).lams.at(j)
      let grows = d.at(str(last)) > 2 * d.at(str(its.at(0)))
      [At #dd.over_stable $lambda_s$ on #info.short it #if grows [keeps growing] else [stays about
      that size], from #dd.refreshed.max_displacement_over_diag.at(str(its.at(0))) to
      #its.slice(1).map(k => dd.refreshed.max_displacement_over_diag.at(str(k))).join(" to ")
      diagonals after #its.map(str).join(", ", last: " and ") iterations, and does not overflow
      either. ]
    }
  }
}
#if D.unstable_grown.min != none and D.unstable_grown.all_below == "false" [That is not because the
crumpled mesh has outgrown the limit: after #its.at(0) iterations $lambda$ is still
#D.unstable_grown.min to #D.unstable_grown.max times the crumpled meshes' own $lambda_s$
(computed exactly). Why the refreshed flow stays bounded beyond its limit is a property of the
nonlinear flow that @eq-stable, a statement about a fixed operator, does not cover; we measure
it and do not explain it. ]These are the original's "huge changes" (§5.2), which it explains as "Because the update of each
point in explicit method is local, the problem of "huge changes" when lambda is set to a large
value comes from the example shown in Figure o": a property not of large steps in general but of
steps beyond $lambda_s$. At $lambda = #C0.lams.at(1).lam$ ($#C0.lams.at(1).over_stable lambda_s$)
on #c0.short the flow smooths visibly — the original's "good choice of lambda" — and at
$#C0.lams.at(2).over_stable lambda_s$ it moves the vertices by
#C0.lams.at(2).refreshed.after.at(str(last)).displacement $macron(h)$ on average in #last
iterations: "changes are not very noticeable within 300 rounds".

#figure(
  placement: flow,
  tbl((auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [$lambda$], [$lambda slash lambda_s$], [$lambda slash macron(h)^2$],
     [growth\ predicted], [growth\ measured], [overflow]),
    ..range(D.confirm.len()).map(k => {
      let r = D.confirm.at(k)
      let info = D.meshes_info.find(i => i.name == r.name)
      let row = info.lams.find(l => l.lam == r.lam)
      (info.short, r.lam, r.over_stable, row.over_h2,
       if r.predicted_unstable == "true" [#r.predicted_growth per step] else [none],
       if r.grew == "true" [#r.measured_growth per step] else [none (#r.roughness_ratio overall)],
       if r.overflow_iteration == none [—] else [it. #r.overflow_iteration])
    }).flatten()),
  caption: [Each $lambda$ of the grid against the stability limit, and the prediction checked
  with the input's operator held fixed: growth of the roughness $norm(L P)_M$ per step for
  $lambda > lambda_s$ (predicted $|1 - 2 lambda slash lambda_s|$), its overall change otherwise,
  and the iteration at which the coordinates grew too large to measure (their extent
  overflowed).],
) <tab-explicit-predict>

#nbfig("05_explicit", "grid.png",
  [Explicit smoothing with the operator refreshed every iteration, #c0.short (left three
  columns) and #o0.short (right three, boundary free): rows $lambda$ (with its multiple of
  the mesh's $lambda_s$), columns the iteration count. Above $lambda_s$ the mesh crumples. Each
  panel is framed to its mesh, which hides the shrinkage (the curves below measure it).],
  label: <fig-explicit-grid>)


*The plane.* The original discusses its figure 14 in one paragraph of §5.2: "for non-closed meshes, this method also presents many problems at the boundaries of the
mesh", for which it proposes that "we can calculate the laplacian value of boundary points by
adding some non-existent points based on symmetry", without trying it, and it names no $lambda$
for the problems. Its two largest $lambda$ are #O0.lams.at(0).over_stable and
#O0.lams.at(1).over_stable $lambda_s$ here: unstable from the first step, a trouble of the whole
mesh, not of its boundary. The smallest, #O0.lams.at(2).over_stable $lambda_s$, is stable for the
input, yet with the operator refreshed and the boundary free it grows spikes at the boundary
(@fig-explicit-grid, right): after #its.at(0) iterations the boundary vertices have moved
#WO.at(str(its.at(0))).boundary_displacement $macron(h)$ on average and the interior ones
#WO.at(str(its.at(0))).interior_displacement, after #last #WO.at(str(last)).boundary_displacement
against #WO.at(str(last)).interior_displacement. The free boundary contracts along its own
curvature, the triangles at it shrink and sharpen, and $lambda_s$ of the current mesh falls below
$lambda$: after #its.at(0) iterations $lambda$ is #WO.at(str(its.at(0))).lam_over_current_stable
times the current limit.
#if not quick [That ratio alone does not tell failure from success. The good $lambda$ on
#c0.short also passes its current limit (#WC.at(str(mid)).lam_over_current_stable times it after
#mid iterations, #WC.at(str(last)).lam_over_current_stable after #last), and that run stays
smooth on the whole (mean dihedral angle #C0.lams.at(1).refreshed.after.at(str(mid)).dihedral rad
after #mid iterations). What differs is how many modes of the current mesh the step amplifies, the
eigenvalues above $2 slash lambda$, counted by inertia (@sec-spectral-impl): after #mid iterations
#WC.at(str(mid)).unstable_modes of #c0.vertices (#WC.at(str(mid)).unstable_percent %) on
#c0.short against #WO.at(str(mid)).unstable_modes of #o0.vertices
(#WO.at(str(mid)).unstable_percent %) on #o0.short\; after #last, #WC.at(str(last)).unstable_percent %
against #WO.at(str(last)).unstable_percent %. The folds follow the count. We count a face as
folded when its normal has turned by more than 90° from that of a smoothed reference surface
(one implicit step of #R.parameters.feature_smoothing $macron(h)^2$ with the input's operator,
which rounds the creases, so not the clean surface). The noisy input's own normals are partly
folded against it already (#C0.input.folded_faces of #c0.short's #C0.input.faces faces,
#O0.input.folded_faces of #o0.short's #O0.input.faces), so we count the faces the run folds
that were not folded in the input: after #mid iterations #WC.at(str(mid)).created on #c0.short
and #WO.at(str(mid)).created on #o0.short, after #last #WC.at(str(last)).created and
#WO.at(str(last)).created (#WC.at(str(last)).created_percent % and
#WO.at(str(last)).created_percent % of the faces). The run at #C0.lams.at(2).over_stable
$lambda_s$ on #c0.short, which amplifies #C0.lams.at(2).refreshed.watch.at(str(last)).unstable_modes
modes, folds #C0.lams.at(2).refreshed.watch.at(str(last)).created faces in #last iterations and
unfolds #C0.lams.at(2).refreshed.watch.at(str(last)).undone of the input's. So @eq-stable holds
for the mesh it is computed on, and on these two meshes the run that amplifies more modes folds
more faces, and one that amplifies none folds none. The relation is not a proportion: the faces
folded per amplified mode are #D.fold_per_mode.map(r => [#r.closed on #c0.short against #r.open
on #o0.short after #r.iteration iterations (#r.factor times as many)]).join(", "). Two meshes do
not make a law, and the counts on the crumpled meshes come from the
same unpivoted factor, whose backward error we measured only on the input (@sec-spectral-impl).]

*The limit itself.* The grid's $lambda$ lie far from $lambda_s$ (its nearest ratios are
#C0.lams.at(1).over_stable and #O0.lams.at(1).over_stable), so we bracket it
with 0.9 and 1.1 $lambda_s$ for #last iterations on both meshes. With the operator held, 0.9
$lambda_s$ damps: the roughness falls to #B(c0.name, "0.9").held.roughness_ratio of the input's on
#c0.short and #B(o0.name, "0.9").held.roughness_ratio on #o0.short. 1.1 $lambda_s$ diverges at the
predicted $|1 - 2.2| = 1.2$ per step (measured to within a relative
#B(c0.name, "1.1").held.growth_error on #c0.short and #B(o0.name, "1.1").held.growth_error on
#o0.short), to #B(c0.name, "1.1").held.roughness_ratio and
#B(o0.name, "1.1").held.roughness_ratio times the input's roughness. With the operator refreshed
neither run is safe: on both sides of $lambda_s$ the roughness first falls, then rises again, and
by the end $lambda$ lies beyond the current mesh's limit (after #last iterations
#B(c0.name, "0.9").refreshed.lam_over_current_stable times it at 0.9 $lambda_s$ on #c0.short,
#B(o0.name, "0.9").refreshed.lam_over_current_stable on #o0.short). That ratio does not say when
the rise begins: the good $lambda$ above passes its current limit too and keeps smoothing.
@fig-explicit-bracket shows the eight runs, four per mesh.



== Along the iterations

Every run is followed by four measures: the enclosed volume (closed mesh) or area (open mesh)
relative to the input, the mean vertex displacement in units of $macron(h)$, the mean dihedral
angle between neighbouring faces (0 on a plane) and, on the plane, the RMS distance to its
least-squares plane, whose truth is 0 (@fig-explicit-curves). At the stable $#C0.lams.at(1).over_stable
lambda_s$ on #c0.short the dihedral angle falls from #C0.input.dihedral
to #C0.lams.at(1).refreshed.after.at(str(last)).dihedral rad while the volume drops to
#C0.lams.at(1).refreshed.after.at(str(last)).volume of the input's: Laplacian smoothing shrinks, as
the original saw (§5.2: "the scale of the model will become smaller").



The mean dihedral angle rewards rounding off #c0.short's real edges as much as removing its noise.
The clean mesh is unknown, so we tell the two apart on the smoothed reference above: an edge is
*sharp* where that estimate bends by more than #R.parameters.sharp_angle° (#c0.short's creases,
as bands of bent edges), *flat* where it bends by less than #R.parameters.flat_angle°. Along the
same run the flat edges' mean dihedral angle falls from #C0.input.features.flat to
#C0.lams.at(1).refreshed.features.flat rad — the noise goes#if C0.input.features.sharp != none [ —
while the sharp edges' falls from #C0.input.features.sharp to
#C0.lams.at(1).refreshed.features.sharp rad: the creases are rounded off] else [\; #c0.short has
no sharp edge, so there is no crease to round off]. On the plane, whose truth is flat, the RMS distance to the best-fit plane does this job,
read together with the area: a plane that collapses also brings it to 0.

#nbfig("05_explicit", "bracket.png",
  [Roughness $norm(L_0 P)_M$ (with the input's operator $L_0$) over the input's, along #last
  iterations at 0.9 and 1.1 $lambda_s$: operator held (solid) and refreshed (dashed). Top:
  logarithmic axis, every run. Bottom: linear axis, the runs that do not diverge.],
  label: <fig-explicit-bracket>)

#nbfig("05_explicit", "curves.png",
  [Measures against the iteration for every $lambda$ of the grid, operator refreshed (legend: $lambda slash
  lambda_s$), iteration axes logarithmic: volume or area relative to the input (linear, scaled
  to the stable runs; an unstable run is drawn until it first leaves the axis), mean vertex displacement and RMS distance to the best-fit plane over
  $macron(h)$ (logarithmic), mean dihedral angle (linear).], label: <fig-explicit-curves>)

== Uniform against cotangent, fixed against refreshed, free against fixed boundary

*Tangential drift.* The original chose the cotangent operator for its accuracy (§5.1: "the
laplacian values obtained using the Discrete Laplace-Beltrami method are more accurate"), and
adds that with the uniform one "there may be vertex drift issues, which can lead to distortion
problems", citing a figure of @desbrun1999 but measuring nothing. We compare the two at equal smoothing: each at a
tenth of its own $lambda_s$ with the boundary held, run until the mean dihedral angle has fallen
to #R.parameters.drift_target of the input's (#drift(0).uniform.iterations uniform and
#drift(0).cotan.iterations cotangent iterations on #c0.short, reaching
#pair(drift(0).uniform.dihedral, drift(0).cotan.dihedral) rad against a target of
#drift(0).target_dihedral: each run stops at the first iteration past it). The tangential share
$sum_i norm(d_(t,i))^2 slash sum_i norm(d_i)^2$ of the displacement $d$, with $d_t = d - (d dot
bold(n)) bold(n)$ its part in the tangent planes of the smoothed reference above (the noisy
input's normals are ill-defined at the creases), is then
#drift(0).uniform.tangential_share for the uniform operator against
#drift(0).cotan.tangential_share for the cotangent one on #c0.short (mean tangential displacement
#drift(0).uniform.tangential_mean against #drift(0).cotan.tangential_mean $macron(h)$\;
@fig-explicit-drift). The uniform operator slides vertices towards the mean of their neighbours,
regularising the sampling; $L = M^(-1) C$ moves them along $bold(n)$ up to the discretisation.
#let iu = N.drift.at(0).uniform.tangential_share_input_normals
#let ic = N.drift.at(0).cotan.tangential_share_input_normals
Measured against the noisy input's own normals instead, the shares are
#drift(0).uniform.tangential_share_input_normals against
#drift(0).cotan.tangential_share_input_normals on #c0.short#if (iu > ic) == (N.drift.at(0).uniform.tangential_share > N.drift.at(0).cotan.tangential_share) [: the same order] else [: the order flips].
#let pu = N.drift.at(1).uniform.tangential_share_plane_normal
#let pc = N.drift.at(1).cotan.tangential_share_plane_normal
On #o0.short the normal is known, that of its best-fit plane, and against it the shares are
#drift(1).uniform.tangential_share_plane_normal for the uniform operator and
#drift(1).cotan.tangential_share_plane_normal for the cotangent one#if (pu != none and pu < 0.5 * pc) [: the
order is reversed#if drift(1).interior_valence6_share == "1" [. The plane is a regular grid,
every interior vertex with six neighbours, so the mean of the neighbours already sits near the
vertex's place in the plane and the uniform operator moves it across the plane only, while the
cotangent weights, set by the noisy triangles, slide it along]]. The smoothed reference's
normals give #drift(1).uniform.tangential_share against #drift(1).cotan.tangential_share there,
the noisy input's #drift(1).uniform.tangential_share_input_normals against
#drift(1).cotan.tangential_share_input_normals: on a plane those normals carry the noise. Which
operator drifts more thus depends on the mesh's sampling; these two meshes show one case each.

#nbfig("05_explicit", "drift.png",
  [Tangential part of the displacement at equal smoothing (mean dihedral angle down to
  #R.parameters.drift_target of the input's), in units of $macron(h)$, uniform against cotangent
  operator, one linear colour scale for all panels.], label: <fig-explicit-drift>)

*Refreshing the operator.* At half the stable step for #last iterations, refreshing the operator
(curvature flow) against holding the input's (linear diffusion) gives a mean dihedral angle of
#opC.refreshed.dihedral against #opC.fixed.dihedral and a volume of #opC.refreshed.volume against
#opC.fixed.volume on #c0.short. On #o0.short the free boundary contracts with either operator
(area #opO.refreshed.area refreshed, #opO.fixed.area held); refreshing adds the tangle: dihedral
angles of #opO.refreshed.dihedral against #opO.fixed.dihedral, #opO.refreshed.folded_percent % of
the faces folded against #opO.fixed.folded_percent. The fixed operator costs one assembly instead
of #last and, on these two meshes, is the safer default for denoising.

// the drift figure first, so that the paragraph below is not cut by it
#place.flush()

*The boundary.* With the operator refreshed, as in the grid, but at half the stable step
($lambda = #D.compare_step lambda_s$, not a $lambda$ of the grid), holding the
#BD.boundary_vertices boundary vertices of #o0.short fixed keeps the
area at #BD.fixed.area of the input's (free: #BD.free.area) and the dihedral angle at
#BD.fixed.dihedral (free: #BD.free.dihedral), with no ghost vertices. A fixed boundary also keeps
its own noise: the RMS distance to the best-fit plane falls from #O0.input.plane_rms to
#BD.fixed.plane_rms $macron(h)$, the interior vertices' from #BD.input_interior_rms to
#BD.fixed.interior_rms while the boundary vertices', which do not move, stays at #BD.fixed.boundary_rms
(#BD.input_boundary_rms in the input, against the best-fit plane of each; the whole input's is
#O0.input.plane_rms): the interior flattens to a membrane spanned by the noisy boundary
(@fig-explicit-boundary).

#nbfig("05_explicit", "boundary.png",
  [#o0.short: the input, and #last iterations at half the stable step, operator refreshed, with
  the boundary free and fixed.], width: 70%, label: <fig-explicit-boundary>)

// the section's floats before its summary, so that none cuts the list
#place.flush()

== Where this differs from the original

- The blow-ups were judged by eye; they are predicted by @eq-stable, before running, and
  confirmed at the predicted rate (@tab-explicit-predict), on both sides of the limit
  (@fig-explicit-bracket).
- The original's "for different meshes, we need to choose different lambda values" (§5.2)
  follows from $lambda$ being a length²; $lambda_s$ (and $lambda slash macron(h)^2$) make the
  choice transferable.
- The plane's "problems at the boundaries" (the original's figure 14) are instability at its two
  larger $lambda$; at the smallest the real boundary effect appears: a free boundary contracts,
  with the operator held as well as refreshed, and with the refreshed one the mesh also grows
  spikes at the boundary and tangles. Holding the boundary fixed removes both in the run we made
  (at half the stable step, refreshed).
- The uniform operator's drift, asserted in the original, is measured here at equal smoothing:
  on #c0.short it is #drift(0).uniform.tangential_share of the displacement against the cotangent
  operator's #drift(0).cotan.tangential_share#if (N.drift.at(1).uniform.tangential_share_plane_normal != none and N.drift.at(1).uniform.tangential_share_plane_normal < 0.5 * N.drift.at(1).cotan.tangential_share_plane_normal) [, while on the regular grid of #o0.short the
  cotangent operator is the one that drifts along the plane]; it is the sampling's as much as
  the operator's.
