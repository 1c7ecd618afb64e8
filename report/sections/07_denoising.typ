#import "../lib.typ": *
#let R = results("07_denoising")
#let D = R.display
#let N = R.results
#let P = R.parameters
#let T7 = json(figdir + "/07_denoising/timings.json").display
#let T7r = json(figdir + "/07_denoising/timings.json").timings
#let L = N.labels
#let methods = N.methods
#let meshes = N.table.map(r => r.mesh).dedup()
#let creased = meshes.filter(m => N.meshes.at(m).sharp_faces > 0)
#let pretty(m) = m.replace("-", " ")
#let rows(mesh, direction) = D.table.filter(r => r.mesh == mesh and r.direction == direction)
#let nrow(mesh, direction, level) = N.table.find(r => r.mesh == mesh and r.direction == direction and r.level == level)
#let drow(mesh, direction, level) = D.table.find(r => r.mesh == mesh and r.direction == direction and r.level == level)
#let S = D.search
// The searched parameters, as the text writes them.
#let axis-name = (
  lam: [$lambda slash macron(l)^2$ (one step)], t: [$t slash macron(l)^2$], k_pb: [$k_"PB"$],
  iterations: [pairs], k: [$k$], "1-T": [$1 - T$], sigma_s: [$sigma_s$],
  normal_iterations: [normal iterations],
)
#let FX = D.fixed
#let fixed-of = (
  implicit: [one step, the input's cotangent operator, a closed mesh's volume kept],
  explicit: [steps of at most half the stable step, the input's operator],
  taubin: [$lambda = #D.taubin_lambda$, $mu$ from $1 slash lambda + 1 slash mu = k_"PB"$, the
    umbrella Laplacian],
  heat: [the exact kernel (a Chebyshev expansion)],
  spectral: [each noisy copy's own eigenbasis],
  sun2007: [#FX.sun2007.vertex_iterations vertex iterations, tangential relaxation
    #FX.sun2007.tangential\; vertex ring],
  bilateral: [#FX.bilateral.vertex_iterations vertex iterations, tangential relaxation
    #FX.bilateral.tangential\; vertex ring; $sigma_c$ the mean distance of adjacent centroids],
  guided: [as bilateral; patches: a face and the faces sharing a vertex with it],
)

= Denoising, measured <sec-denoise>

The original's last section added Gaussian noise to the bunny — "$n tilde cal(N)(0, I dot alpha
D)$" (§7.1), $D$ the bounding-box diagonal, whose code draws a standard deviation of $alpha D$ — for
$alpha in {0.001, 0.005, 0.01, 0.05, 0.1}$, smoothed it implicitly with "lambda = 0.000005" for
1, 3 and 10 steps, and concluded by eye that "for small noise, implicit mesh smooth methods
achieve good results, but require appropriate iteration selection" (§7.2). This section asks the
same question — how well does Laplacian smoothing denoise, against what else — as the mesh
denoising literature asks it: noise in units of the mean edge length, errors measured against
the clean *surface*, every method at the best of its parameters, chosen on one noisy copy and
judged on others. The original's own experiment follows as a part of its own
(@sec-denoise-original).

== Design <sec-denoise-design>

*Noise.* Every vertex of a clean mesh moves by a Gaussian of standard deviation $sigma = s
macron(l)$, $macron(l)$ the mean edge length, for $s in {#D.levels.join(", ")}$: either along its
(area-weighted) normal ("normal", the scanner-like model of the papers cited below) or by an
independent draw for each coordinate ("isotropic", the original's model: its tangential part
moves vertices within the surface and folds triangles). Of the seeds #N.seeds.map(str).join(", "),
seed #N.seeds.first() chooses every parameter and the others are held out.

*Meshes.* #meshes.len() of them: #names(meshes.map(m => [the #pretty(m) (#D.meshes.at(m).vertices vertices)])), procedural and
closed (#names(meshes.map(m => raw("shapes." + m.replace("-", "_"))))\; #names(creased.map(m => [the #pretty(m)])) with exact 90°
creases and jittered, irregular triangulations, #names(creased.map(m => [#D.meshes.at(m).sharp_faces faces of the #pretty(m)])) touching a crease),
small enough for a joint search of every method's parameters on every noisy copy.

*Metrics* (`meshlap.groundtruth`), all lengths over $macron(l)$: the *surface RMS*, the root mean
square of the point-to-surface distance from the result to the clean surface and back, $sqrt(
(d_(->)^2 + d_(<-)^2) slash 2)$ (the first measures the noise left, the second the shape lost);
the *Hausdorff* distance, the largest such distance either way (taken at the vertices and
face centroids, so a lower bound of the exact one); the mean, over faces, of the
angle between the result's and the clean face normals, in degrees and unsquared (the *normal
error*; also over the faces at a crease). The integrals use the vertices and face centroids of
each surface with the quadrature weights $A(3/4, 1/12, 1/12, 1/12)$ of a triangle, exact for the
squared distance between planes; the distances are exact (libigl's AABB tree). Methods are ranked
and tuned by the surface RMS and the normal error. The vertex RMS $sqrt(1/n sum_i norm(p_i -
v_i)^2)$ ($p_i$ the result's position of vertex $i$, $v_i$ its clean one) is reported but not ranked: it counts the tangential part of isotropic noise, which
moves a vertex along the surface without changing it, and which no surface denoiser should
chase.

#figure(
  placement: auto,
  {
    set text(size: 8pt)
    tbl((auto, auto, auto, auto, auto, 1fr), align: (left, left, right, right, right, left),
      ([method], [searched], [first grid], [bounds], [oracle chose], [fixed]),
      ..D.parameter_table.map(p => p.searched.enumerate().map(((i, a)) =>
        (if i == 0 [#p.method] else [], axis-name.at(a.axis),
         [#a.first#if a.step != none [ (×#a.step)]], [#a.bounds (×#a.widen)], a.chosen,
         if i == 0 { fixed-of.at(p.key) } else []))).flatten().flatten())
  },
  caption: [Every method's parameters: the searched ones with the first grid of the search
  (its log-spaced step, ×), the hard bounds it may be widened to (the step of a widening, ×),
  and the range of the values the oracle chose over all
  #S.optima optima; the fixed ones with their value.],
) <tab-denoise-parameters>

*Methods* (`denoise.denoise`, @tab-denoise-parameters): implicit smoothing @desbrun1999, explicit
smoothing and the exact heat kernel, each run for a diffusion time $t$ (a length², given over
$macron(l)^2$ so that it means the same on every copy); Taubin's $lambda|mu$ filter @taubin1995 as
he defined it, on his normalised (umbrella) Laplacian with $lambda = 1/2$ and $mu = 1 slash
(k_"PB" - 1 slash lambda)$ computed from the pass band $k_"PB"$, so that each pair's gain $(1 -
lambda k)(1 - mu k)$ is 1 at $k = 0$ and $k = k_"PB"$ and below 1 beyond; the spectral cut-off,
the projection on the first $k$ eigenvectors of each noisy copy's own operator (a dense
eigensolve of every copy, so $k$ can reach the vertex count); and three two-step normal filters,
Sun et al.’s thresholded averaging @sun2007, bilateral normal filtering @zheng2011 and guided
normal filtering @zhang2015, which weighs neighbours by the difference of *guidance* normals,
the mean normals of each face's most consistent neighbouring patch, so that near a crease the
weights see one side only. The heat kernel $e^(t M^(-1) C)$ is applied exactly, without a
truncated basis (a Chebyshev expansion, `meshlap.diffusion`; equal to the sum over all $n$
eigenpairs to $10^(-10)$ in `tests/test_diffusion.py`), so it is not the cut-off in disguise at
short times. The filters share one vertex update, Sun et al.’s (each vertex moved along the
filtered normals of its faces towards their planes), with a tangential relaxation added (a
step towards the neighbours' mean within the plane the filtered normals leave free, as in
@ohtake2001): without it, isotropic noise of $0.5 macron(l)$ leaves folded triangles that the
update, which moves vertices along normals only, cannot unfold. The relaxation is our
modification of the published methods, so the three filters compared here are those filters
with a tangential relaxation; its weight and the vertex iterations are fixed, not searched
(@tab-denoise-parameters), and they move vertices however little the normals are filtered.


*The oracle* (`meshlap.tuning`). On the tuning copy, each method's searched parameters are
evaluated on a grid (log-spaced; the iteration counts are one run stopped at each value) and
each result measured; for each of the two metrics, wherever its best value sits on the edge of a
range, that range is widened by one grid step and the new points evaluated, until the best is
inside, or the last step gained less than #D.plateau_percent % (a plateau: more would not
change the result), or the end of the parameter's own domain is reached (a single iteration, or Sun et al.’s
threshold at $T = -1$, where every neighbour counts: no value lies beyond, so the best point
there is an optimum of the method), or a hard bound is reached. Of the
#S.optima optima (#N.table.len() copies × #methods.len() methods × 2 metrics), #S.interior are
interior, #S.plateau on a plateau, #S.domain at the end of a domain and #S.bound at a hard bound
(#S.evaluations evaluations in all). Each of the two optima is then run on every held-out copy; the tables give the mean and
standard deviation over those #N.held_out.len() copies, and a method is marked best only where
its range over them lies below every other method's.

== Results on the $sigma slash macron(l)$ axis <sec-denoise-results>

@fig-denoise-sigma shows both metrics of every method at its oracle against the noise level,
and @tab-denoise-surface and @tab-denoise-normal give the numbers.

#nbfig("07_denoising", "metrics_vs_sigma.png",
  [Surface RMS (over $macron(l)$) and mean normal error of each method at its oracle for that
  metric, against the noise level, along the normals and isotropic: the mean over the
  #N.held_out.len() held-out seeds (lines) and their range (bands); dotted, the noisy mesh.
  Both axes of the errors logarithmic.], label: <fig-denoise-sigma>)

#let SL = N.short_labels
#let dirname = (normal: [noise along the normals], isotropic: [isotropic noise])
#let errtable(key, best, clear, only: none) = {
  set table(inset: (x: 3.5pt, y: 2.2pt))
  tbl((auto, auto) + methods.map(_ => auto),
    ([$sigma slash macron(l)$], [noisy]) + methods.map(k => [#SL.at(k)]),
    ..N.table.enumerate().filter(((i, n)) => only == none or only.contains(n.mesh)).map(((i, n)) => {
      let r = D.table.at(i)
      let first = i == 0 or N.table.at(i - 1).mesh != n.mesh or N.table.at(i - 1).direction != n.direction
      let group = if first { (table.cell(colspan: 2 + methods.len(), align: left,
        inset: (top: 4pt, bottom: 1.5pt))[_The #pretty(n.mesh), #dirname.at(n.direction)_],) } else { () }
      group + (r.level, r.pm.noisy.at(key)) + methods.map(k =>
        if n.at(best) == k and n.at(clear) { strong(r.pm.at(k).at(key)) }
        else if n.at(best) == k { underline(r.pm.at(k).at(key)) } else { r.pm.at(k).at(key) })
    }).flatten())
}


#let HD = D.headline
#let HN = N.headline
#let M(mesh) = HD.meshes.at(mesh)
#let lv(x) = [$sigma = #x macron(l)$]
#let exc(mesh) = HN.meshes.at(mesh).not_filter_best

#let GF = HN.meshes.at("box").guided_from
#let below = HN.meshes.at("box").best_normal_below
#let clear-box = M("box").clear_levels.keys()
*Creases.* On the box a normal filter has the lowest mean normal error at every level (its
range below every other method's in #M("box").normal_filter_clear of the #M("box").rows
rows#if M("box").normal_not_clear.len() > 0 [; overlapping at #names(M("box").normal_not_clear.map(x => [#x.direction #x.level$macron(l)$]))]) and the
lowest mean surface RMS at every level#if exc("box").len() > 0 [ but where #names(exc("box").map(x => [#x.method
is ahead under #x.direction noise of #x.level$macron(l)$])), within the seeds' spread]. Those are
whole-mesh means, and most faces are flat (#names(creased.map(m => [#D.meshes.at(m).sharp_faces of the
#pretty(m)'s #D.meshes.at(m).faces])) touch a crease). Over the crease faces alone
(@tab-denoise-sharp) a normal filter has the lowest mean on the box in
#M("box").sharp_filter_rows of the #M("box").rows rows, clearly in
#M("box").sharp_filter_clear.len()#if M("box").sharp_smoother_best.len() > 0 [, and a smoother
in the others: #names(HN.meshes.at("box").sharp_smoother_best.map(x => [#x.method under #x.direction noise of
#x.level$macron(l)$#if not x.clear [ (within the spreads)]]))]. Even guided filtering's
crease-face error at $sigma >= 0.5 macron(l)$ is #upto([#M("box").guided_sharp.min°], [#M("box").guided_sharp.max°]) on the box,
#upto(M("box").guided_sharp.over_normal_min, M("box").guided_sharp.over_normal_max) times its error over all faces: the creases are where
every method, filters included, loses most.
#let either(xs) = if xs.len() <= 1 { xs.join("") } else { xs.slice(0, -1).join(", ") + " or " + xs.last() }
#if GF == none [Guided filtering is not the best in normal error at the largest noise.] else if below.len() == 0 [Guided filtering has the lowest mean normal error at every level.] else [Below $sigma = #GF macron(l)$ the lowest mean normal error is #either(below)'s, from there on guided filtering's in every row.]
#if clear-box.len() > 0 [At #names(clear-box.map(x => [#lv(x)])) its range over the held-out seeds
lies below every other method's in both metrics and both directions.] Wherever
$sigma >= 0.5 macron(l)$ on the #names(creased.map(pretty)), along the normals or isotropic, its
mean normal error is #HD.guided_over_bilateral.min to #HD.guided_over_bilateral.max times
bilateral filtering's (@tab-denoise-normal), its range below bilateral's in
#HD.guided_bilateral_clear of the #HD.guided_bilateral.len() rows#if HD.guided_bilateral_overlap.len() > 0 [ (overlapping at
#names(HD.guided_bilateral_overlap.map(g => [#pretty(g.mesh) #g.direction #g.level$macron(l)$])))].
Two things limit this comparison. On the box #M("box").guided_at_iteration_bound of guided
filtering's #M("box").oracles optima and #M("box").bilateral_at_iteration_bound of bilateral
filtering's sit at the hard bound of #N.spaces.guided.find(a => a.name == "normal_iterations").hi
normal iterations, so there both are bound-limited, not at their optimum.#if N.held_out.len() > 1 [ And guided filtering's
parameters transfer worst from the tuning seed: its held-out standard deviation is
#upto(HD.transfer_cv.guided.min, HD.transfer_cv.guided.max) of its mean in these rows, against at
most #HD.transfer_cv.bilateral.max for bilateral filtering and #HD.transfer_cv.taubin.max for
Taubin's.]
#let groups(xs) = {
  let out = (:)
  for x in xs {
    let key = x.method + "|" + x.metric
    out.insert(key, out.at(key, default: ()) + (x,))
  }
  out.values()
}
#let where-(g) = names(g.map(x => [#x.direction noise of #x.level$macron(l)$#if not x.clear [ (within the spreads)]]))
#if meshes.contains("capped-cylinder") and exc("capped-cylinder").len() > 0 [On the capped
cylinder, whose curved tube suits the smoothers better, #names(groups(exc("capped-cylinder")).map(g =>
[#g.first().method comes first in #if g.first().metric == "surface" [surface RMS] else [normal
error] under #where-(g)])).]

#nbfig("07_denoising", "grid_box.png",
  [The box at $sigma = #D.grid_level macron(l)$ along the normals (the first held-out seed):
  noisy, then each method at its normal oracle; titles: surface RMS over $macron(l)$ and mean
  normal error.], width: 55%, label: <fig-denoise-grid-box>, placement: auto)

#figure(
  placement: auto,
  {
    set text(size: 7.5pt)
    errtable("surface", "best_surface", "clear_surface")
  },
  caption: [Surface RMS over $macron(l)$ at each method's surface oracle (chosen on seed
  #N.seeds.first()), over the #N.held_out.len() held-out seeds: 0.057(4) is a mean of 0.057 with
  a standard deviation of 0.004. Bold: the best method of the row, its range (smallest to
  largest value over the #N.held_out.len() seeds, not printed) below every other method's;
  underlined: the lowest mean without that margin.],
) <tab-denoise-surface>

#figure(
  placement: auto,
  {
    set text(size: 7.5pt)
    errtable("normal", "best_normal", "clear_normal")
  },
  caption: [Mean normal error (degrees) over all faces at each method's normal oracle, as
  @tab-denoise-surface.],
) <tab-denoise-normal>

#if creased.len() > 0 [
#figure(
  placement: auto,
  {
    set text(size: 7.5pt)
    errtable("sharp", "best_sharp", "clear_sharp", only: creased)
  },
  caption: [Mean normal error (degrees) over the faces that touch a crease only, at each
  method's normal oracle, as @tab-denoise-surface.],
) <tab-denoise-sharp>
]

#if meshes.contains("torus") [
#let TP = P.shape_params.at("procedural:torus")
#let VT = HD.volume.torus
#let vr(k) = span(VT.at(k).min, VT.at(k).max, same: "")
*A smooth shape* — one: the torus, a coarse and regularly sampled #TP.nu × #TP.nv grid of
#D.meshes.torus.vertices vertices whose normal turns by about $2 pi slash #TP.nv$ from one edge
to the next. On it Taubin's filter has the lowest mean in surface RMS in
#M("torus").taubin_best_surface and in normal error in #M("torus").taubin_best_normal of the
#M("torus").rows rows#if M("torus").taubin_not_best.len() > 0 [ (elsewhere
#names(M("torus").taubin_not_best.map(x => [#x.method in #(if x.metric == "normal" [normal
error] else [surface RMS]) at #x.level $macron(l)$, #x.direction])), with ranges that overlap
Taubin's)]\; its range lies below every other method's in normal error in #M("torus").taubin_clear_normal of the
#M("torus").rows rows and in surface RMS in #M("torus").taubin_clear_surface#if M("torus").overlap_levels_surface.len() > 0 [ (another method's
range overlaps it at #names(M("torus").overlap_levels_surface.map(x => [#x])) $macron(l)$ in
one direction or both)]#if HN.meshes.torus.taubin_margin.normal > 1 [, and its normal error is at
least #M("torus").taubin_margin.normal times smaller than the runner-up's]. It shrinks the tube less than the diffusion flows: at its surface
oracle its volume is #vr("taubin") of the clean torus's over the #M("torus").rows rows, against
#vr("explicit") for explicit smoothing and #vr("heat") for the heat kernel, each of whose steps
damps every mode while a pair $lambda|mu$ keeps the lowest ones (gain 1 at $k = 0$ and
$k_"PB"$); the cut-off keeps #vr("spectral"), the normal filters #names(("sun2007", "bilateral",
"guided").map(k => [#vr(k) (#SL.at(k))])), and implicit smoothing's #vr("implicit") is its
volume rescaling (@tab-denoise-volume). This is a finding on this torus: Taubin's filter runs on
the umbrella operator and the others on the cotangent one, which on a regular grid differ
little, and no finer or irregular smooth mesh was measured. The normal filters, which take the
normal to be piecewise constant, do worse on this sampling#if HN.no_gain.len() > 0 [; at #lv(N.levels.first())
#if HN.no_gain_directions == ("normal",) [along the normals] else [(#names(HN.no_gain_directions) noise)],
#names(HN.no_gain_methods.map(m => [#m])) do not lower the noisy surface RMS of the #names(HN.no_gain_meshes.map(pretty)) at all, the noise
being smaller than the normal variation they are built to keep — the only rows of the tables
where a method's oracle fails to].
]

*Smoothers among themselves.* Explicit smoothing run for a time $t$ and the exact heat kernel at
$t$ are nearly one filter: their errors agree within #HD.explicit_heat_diff_percent % of the heat
kernel's (#HD.explicit_heat_diff_percent_of_explicit % of explicit smoothing's) on every row,
since forward Euler at half the stable step converges to $e^(t L)$ (explicit smoothing's curve
is hidden under the heat kernel's in @fig-denoise-sigma). Implicit smoothing here is one step
with the input's fixed operator, and the only smoother whose volume is rescaled
(@tab-denoise-volume gives every method's volume); it is close to
them in surface RMS and worse in normals (than the heat kernel on #HD.implicit_worse_normals of
the #HD.rows rows, than explicit smoothing on #HD.explicit_better_normals). Several steps or a
refreshed operator were not searched#if N.original != none [, and @tab-denoise-original suggests
the refresh helps the normals]. The spectral cut-off, in the noisy mesh's own basis with $k$ up to the vertex count,
has a lower mean surface RMS than the exact heat kernel on #HD.cutoff_beats_heat of the #HD.rows
rows, #HD.cutoff_beats_heat_clear with the ranges apart: its best $k$ leaves a band of the
spectrum untouched, where $e^(-t lambda)$ damps every mode a little. Differences of a few per
cent lie within the search's resolution (its grid steps, @tab-denoise-parameters), which is
not refined around an optimum.

#figure(
  placement: auto,
  {
    set text(size: 7pt)
    tbl((auto, auto) + methods.map(_ => auto),
      ([mesh], [noise]) + methods.map(k => [#SL.at(k)]),
      ..D.table.filter(r => r.level == D.grid_level).map(r => (pretty(r.mesh), r.direction)
        + methods.map(k => r.pm.at(k).volume_surface)).flatten())
  },
  caption: [Volume over the clean mesh's at #lv(D.grid_level), each method at its surface
  oracle, over the held-out seeds (mean(sd)). Implicit smoothing alone rescales to the input's
  volume.],
) <tab-denoise-volume>

@fig-denoise-grid-box shows the creased box of the first paragraph at $sigma = #D.grid_level macron(l)$ along the
normals (the first held-out seed), each method at its normal oracle.

*Isotropic noise* is harder for the filters than noise along the normals: its tangential part
folds triangles, which a normal filter cannot see and the vertex update can only partly unfold
(with the tangential relaxation). At #lv(D.grid_level), guided filtering's normal error on the
#names(creased.map(pretty)) is #names(creased.map(m => HD.isotropic_over_normal.at(m))) times larger under
isotropic noise than under noise along the normals.

*Vertex RMS and Hausdorff.* Ranked by the vertex RMS instead of the surface RMS, the best method
would change in #HD.vertex_rms_changes_best of the #HD.rows rows: a method that moves vertices
within the surface (the filters' tangential relaxation, Taubin's umbrella operator) is charged
for it, though the surface it produces is closer to the clean one. The Hausdorff distance is
#upto(HD.hausdorff_over_surface.min, HD.hausdorff_over_surface.max) times the surface RMS over all
rows (#upto(HD.hausdorff_over_surface_grid.min, HD.hausdorff_over_surface_grid.max) at
#lv(D.grid_level), @tab-denoise-hausdorff): the largest error sits at a few faces (creases, corners, a fold the
update did not undo), and ranks the methods much as the RMS does where the noise is strong.

#figure(
  placement: auto,
  {
    set text(size: 7pt)
    tbl((auto, auto, auto) + methods.map(_ => auto),
      ([mesh], [noise], [noisy]) + methods.map(k => [#SL.at(k)]),
      ..D.table.filter(r => r.level == D.grid_level).map(r => (pretty(r.mesh), r.direction,
        r.pm.noisy.hausdorff) + methods.map(k => r.pm.at(k).hausdorff)).flatten())
  },
  caption: [Hausdorff distance (over $macron(l)$, both ways, over the vertices and face
  centroids of each surface) at #lv(D.grid_level), each method at its surface oracle, over the
  held-out seeds: mean(sd), as in @tab-denoise-surface, not ranked.],
) <tab-denoise-hausdorff>


#let NI = N.spaces.bilateral.find(a => a.name == "normal_iterations").hi
#let TLO = calc.round(1 - N.spaces.sun2007.find(a => a.name == "1-T").hi, digits: 3)
#if N.search.bound > 0 [
*The search.* The #S.bound optima at a hard bound#if HN.bound_double > 0 [ (#HD.bound_hits bound
values: #HD.bound_double optima sit at two bounds)] are #names(HD.bounds.map(b => [#b.count with
#b.where (#names(b.meshes.map(pretty)))])). They are not optima: where a filter's iterations
reach the #NI allowed, more filtering would still help (a planar side of the box), and its
numbers in the tables are what the bound lets it reach.
]#if N.search.domain > 0 [
The #S.domain optima at the end of a parameter's domain#if HN.domain_double > 0 [
(#HD.domain_double of them at two ends)] are #names(HD.domains.map(b => [#b.count with #b.where
(#names(b.meshes.map(pretty)))]))#if HD.domains.any(b => b.where.contains("T")) [: at
$T = #TLO$ every neighbour counts, with a weight $(n_i dot n_j - T)^2$ that still favours
similar normals — on these copies Sun et al.’s hard threshold costs more than it keeps].
]#if HD.bound_value_not_bound.len() > 0 [
Besides, #names(HD.bound_value_not_bound.map(b => [#b.count optima with #b.where])) sit at a
bound value but on a plateau: the last step towards it gained less than #D.plateau_percent %.
]

== The original's experiment <sec-denoise-original>

#if N.original == none [
  This build does not run the original's experiment (it needs the course's bunny).
] else [
  #let O = D.original
  #let ON = N.original
  #let orow(a) = O.rows.find(r => r.alpha == a)
  The original's noise is relative to the bounding-box diagonal, which on the bunny is
  #O.diagonal_over_lbar mean edge lengths, so its $alpha$ are the noise levels
  $sigma slash macron(l) =$ #O.rows.map(r => [#r.level]).join(", ") (@tab-denoise-original): the
  first is barely noise, and the two largest — in our reading the ones where, in its words, "the
  noise increases to the point where it affects the main features of the mesh" (§7.2; it names
  no $alpha$) — are several edge lengths, at which the noisy
  normals are random (mean normal error #O.rows.at(3).noisy.normal.mean° and
  #O.rows.at(4).noisy.normal.mean°; unrelated normals give 90°). We ran its setting as it did —
  "lambda = 0.000005" (#O.lam_over_lbar2 $macron(l)^2$; its code doubles both $C$, full
  cotangents, and $M$, two thirds of the face areas, so its $lambda$ is ours with a barycentric
  mass of a third), the operator re-assembled every step, no volume kept — on the held-out seeds, beside implicit smoothing and the
  heat kernel at their oracles (chosen on seed #N.seeds.first() at each $alpha$).

  #figure(
    {
      set text(size: 7pt)
      tbl((auto, auto, auto, auto, auto, auto, auto, auto),
        ([$alpha$], [$sigma slash macron(l)$], [noisy], [1 step], [3 steps], [10 steps],
         [implicit#super[\*]], [heat#super[\*]]),
        ..O.rows.enumerate().map(((i, r)) => (r.alpha, r.level,
          [#r.noisy.surface_rms.mean / #r.noisy.normal.mean°],
          ..("1", "3", "10").map(i => [#r.at("original_" + i).surface_rms.mean / #r.at("original_" + i).normal.mean°]),
          [#r.implicit_surface_rms.surface_rms.mean / #r.implicit_normal.normal.mean°#if ON.rows.at(i).implicit_normal_random [#super[†]]],
          [#r.heat_surface_rms.surface_rms.mean / #r.heat_normal.normal.mean°])).flatten())
    },
    caption: [The original's experiment on the bunny (isotropic noise of $alpha$ times the
    diagonal): surface RMS over $macron(l)$ / mean normal error, the mean over the held-out
    seeds, of the noisy mesh, of its setting after 1, 3 and 10 steps, and of implicit smoothing
    and the heat kernel at their oracles (\*: the surface RMS at the surface oracle, the normal
    error at the normal oracle). #if ON.random_normal_rows.len() > 0 [†: a failed search — the
    normal oracle stopped on a plateau of random normals (the widening gained less than
    #D.plateau_percent %), not at an optimum. ]Over the seeds, no entry's standard deviation
    exceeds #O.sd_percent_max % of its mean.],
  ) <tab-denoise-original>

  #let a2 = O.rows.at(1)
  #let a3 = O.rows.at(2)
  Its setting is not the failure the original's own reading suggests, nor the success: at
  $alpha = #a2.alpha$ and #a3.alpha its best step count comes within a few per cent of the
  oracle's surface RMS (#a2.original_1.surface_rms.mean after one step against
  #a2.implicit_surface_rms.surface_rms.mean\; #a3.original_3.surface_rms.mean after three against
  #a3.implicit_surface_rms.surface_rms.mean), and its refreshed operator, a curvature flow, gives
  normals as good as the fixed-operator oracle's at the smaller of the two
  (#a2.original_3.normal.mean° after three steps against #a2.implicit_normal.normal.mean°). What
  its single $lambda$ cannot do is follow the noise: at $alpha = #O.rows.first().alpha$ one step
  more than doubles the noisy surface RMS (#O.rows.first().original_1.surface_rms.mean against
  #O.rows.first().noisy.surface_rms.mean), ten steps shrink the bunny to
  #span(O.shrink_last.min, O.shrink_last.max, same: "") of its volume wherever the noise is below
  an edge length, and the oracle's time grows from #O.rows.first().implicit_surface_rms_params.lam to
  #a3.implicit_surface_rms_params.lam $macron(l)^2$ with the noise. From $alpha = 0.05$ on, the
  heat kernel at its oracle still recovers a shape (normal error
  #O.rows.at(3).heat_normal.normal.mean°), while its setting leaves the noise where it
  was#if ON.random_normal_rows.len() > 0 [; at $alpha = #names(ON.random_normal_rows.map(str))$ our
  search for implicit smoothing's normal oracle failed (†), so that cell says nothing of the
  method]. Its
  spectral reconstruction at $alpha = #P.original_alpha$, at its $k$ in the noisy mesh's own
  eigenbasis but with the $M$-orthogonal projection (not its sum without $M$, @sec-spectral), gives a surface RMS of #names(("5", "15", "30").map(k => [#O.spectral_rows.at(k)
  at $k = #k$])) (noisy #O.rows.at(3).noisy.surface_rms.mean): the cut-off at 30 is better than the
  noise, at 5 it has lost the bunny.
]

== Blind parameters <sec-denoise-blind>

A user has no truth to search against. `denoise.denoise(V, F, method)`, and `meshlap denoise`,
take every parameter left out from the noisy mesh alone (`blind.blind_parameters`). Two numbers
are read off it first: the noise level $hat(sigma)$, from the normal component of the umbrella
residual, and the clean edge length $hat(l)$, from the noisy edges less the noise's share.
#if N.sure_methods.len() > 0 [For #names(N.sure_methods.map(k => L.at(k))) the mesh then
decides: the method is run at the settings of a grid (`blind.SURE_GRIDS`: for implicit
smoothing the step by factors of 2, every one, the pick refined between them by a parabola; for
the filters the range width or the threshold by the normal iterations, every count of a
value in one run, the values walked from the middle one downhill to the best one's two
neighbours), and the setting of least estimated risk is taken. The risk is Stein's unbiased
estimate @stein1981 of the vertices' squared distance to the truth along the normals, $sum_i ((y_i - f(y)_i) dot n_i)^2 - n hat(sigma)^2 + 2 hat(sigma)^2
"div"$ ($y$ the noisy vertices, $f(y)$ the result, $n_i$ the noisy normals averaged over two
rings), its divergence from runs on copies moved along the normals by a small step of random
signs (Monte-Carlo SURE @ramani2008; the filters' by the difference of two copies moved either
way). The risk sees the shape: a setting that thins a thin part or rounds a crease raises it.
Its least value is at the setting closest to the surface; the normal error wants more
smoothing, and one default serves both, so the risk is weighed at the noise level $kappa
hat(sigma)$, which charges the noise left more: #names(N.sure_methods.map(k => [$kappa =
#D.sure_kappa.at(k)$ for #L.at(k)])).] #if N.formula_methods.len() > 0 [For
#names(N.formula_methods.map(k => L.at(k))) each parameter is $C x^b e^(c z)$ in its unit, $x =
hat(sigma) slash hat(l)$, $z = hat(sigma)_t slash hat(sigma)$, $hat(sigma)_t$ the tangential
counterpart of $hat(sigma)$ (about $hat(sigma)$ for isotropic noise, the triangulation's own
irregularity for noise along the normals).] The filters' vertex update is fixed
(@tab-denoise-parameters). The constants#if N.sure_methods.len() > 0 [ ($kappa$ and the
formulas')] were fitted once (`bench/calibrate_blind.py`) on calibration shapes that appear
nowhere else — #names(N.calibration.shapes) — at $sigma slash macron(l) in
{#N.calibration.levels.map(str).join(", ")}$ in both directions, by minimising the larger of
the two ratios of the blind result to the oracles; this is the range of noise the rule covers,
and beyond it the rule extrapolates. @tab-denoise-blind gives those ratios on this section's
meshes, on the held-out seeds, from $0.3$ to $0.7 macron(l)$, where we
set the rule its target, and in its last columns the worst rows from
#N.calibration.levels.first()$macron(l)$ on#if N.gaps_below.len() > 0 [ and at
$#N.levels.first() macron(l)$]#if N.blind_worst_lowest.len() > 0 [: for #names(N.blind_worst_lowest)
the worst row of the fitted range is its lowest level, #N.blind_fitted_levels.first()$macron(l)$,
left out of the target].

#let TG = D.targets
#let TN = N.targets
#let GW = D.gaps_fitted
#let GB = D.gaps_below
#figure(
  placement: auto,
  {
    set text(size: 7.5pt)
    tbl((auto,) + range(10).map(_ => auto),
      ([method], [surface,\ median], [worst], [normal,\ median], [worst], [rows\ $<= 1.25 times$],
       [one setting,\ worst], [$sigma = 0.5$ iso,\ normal], [$sigma = 0.5$ iso,\ surface],
       [worst #N.calibration.levels.first()–#N.calibration.levels.last(),\ surface / normal],
       [#if N.gaps_below.len() > 0 [$sigma = #N.levels.first()$,\ surface / normal] else [—]]),
      ..methods.map(k => (L.at(k), D.gaps.at(k).surface_median, D.gaps.at(k).surface_max,
        D.gaps.at(k).normal_median, D.gaps.at(k).normal_max, [#TG.at(k).within / #TG.at(k).rows],
        TG.at(k).floor_worst, TG.at(k).iso_normal, TG.at(k).iso_surface,
        if GW.keys().contains(k) [#GW.at(k).surface_max / #GW.at(k).normal_max] else [—],
        if GB.keys().contains(k) [#GB.at(k).surface_max / #GB.at(k).normal_max] else [—])).flatten())
  },
  caption: [The blind result over the oracle's (each metric at its own oracle; mean of the
  held-out seeds) on the rows from $sigma = 0.3$ to $0.7 macron(l)$: the median and the worst
  row, and the rows where both ratios are at most 1.25. _One setting_: on the tuning copy, the
  best single point of the search grid, its larger ratio to the two oracles, worst row — what
  any one setting can reach. Then at $sigma = 0.5 macron(l)$ isotropic, the blind normal error
  and surface RMS over the noisy mesh's (worst mesh; the targets: a third and a quarter lower,
  ratios of at most 0.67 and 0.75). The last two: the worst rows over all the levels the rule
  was fitted at that this study has (from #N.calibration.levels.first()$macron(l)$)#if N.gaps_below.len() > 0 [, and at
  $sigma = #N.levels.first() macron(l)$, below them, where the rule extrapolates].],
) <tab-denoise-blind>

These meshes are not among the rule's calibration shapes, so @tab-denoise-blind is a held-out
test of the defaults a user gets. The target we set for them — within 1.25 times of the
oracle in both metrics at every level from $0.3$ to $0.7 macron(l)$ —
#if N.targets_missed.len() == 0 [is met by every method.] else [is
#if N.targets_met.len() > 0 [met by #names(N.targets_met) and] missed by #names(N.targets_missed)
(worst rows #names(N.methods.filter(k => not TN.at(k).met).map(k => [#TG.at(k).worst for #L.at(k)])))].
Part of a miss is not the rule's: one setting serves both metrics, and where the surface RMS
wants a weak filter and the normal error a strong one (a smoother on a creased mesh: the faces
flatten before the creases round) no setting is within 1.25 times of both; the _one setting_
column gives how close the best one comes. The rest is the rule's.#if N.formula_methods.len() > 0 [ The formulas see the
noise, not the shape: at equal $x$ and $z$ the best strength still depends on the shape (its
curvature against its creases, its sampling).]#if N.sure_methods.len() > 0 [ SURE sees the shape but estimates the
distance to the surface alone: where the normal error's best setting lies farther from the
distance's than one $kappa$ moves the pick, the default misses it, and its divergence, from
one or two probes, has a random part.] At $sigma = 0.5 macron(l)$
isotropic, the defaults lower the noisy normal error by at least a third and the surface RMS by
at least a quarter
#if N.iso_missed.len() == 0 [for every method.] else [for #if N.iso_met.len() > 0 [#names(N.iso_met), not for] else [no method:] #names(N.iso_missed).]
`bench/blind_defaults.py` runs the same test, on one seed, for the five methods `meshlap denoise`
offers on course meshes and public scans besides; its numbers, the misses included, are in
`bench/README.md`.

#if N.fandisk != none [
  #let Fd = D.fandisk
  *fandisk\_ns* (the course's noisy CAD part, no truth; its blind $hat(sigma) slash hat(l)$ is
  #Fd.input.x_hat) shows the blind settings by eye (@fig-denoise-fandisk). The diffusion-type
  smoothers (implicit, explicit, the heat kernel and the cut-off) leave bumps on the faces and
  round the creases, Taubin's filter smooths the faces and rounds the creases too, Sun et al.’s
  rounds them, and bilateral and guided filtering keep them. The mean dihedral angle, the
  smoothness measure of @sec-explicit, falls from #Fd.input.dihedral_deg° to
  #names(methods.map(k => [#Fd.at(k).dihedral_deg° (#L.at(k))])): it ranks the bilateral filter
  first, but puts Sun et al.’s result, whose creases are gone, next to it. It rewards removing
  folds, a crease's included, and cannot tell noise from a feature; only a truth can.

  #nbfig("07_denoising", "grid_fandisk.png",
    [fandisk_ns, the input and each method at its blind setting (no truth; titles: mean
    dihedral angle).], width: 62%, label: <fig-denoise-fandisk>)
]

== Cost <sec-denoise-cost>

The times depend on the machine, so they are kept out of the results (in the notebook's
`timings.json`) and given here only as orders of magnitude. One run of each method at its
surface oracle, at #lv(D.grid_level) on the first held-out seed (the best CPU time of
#T7.repeat runs, on each of the #meshes.len() meshes), takes about
#let O7 = T7r.at("orders", default: (:))
#let byorder = O7.keys().map(k => O7.at(k)).dedup().sorted()
#names(byorder.map(e => [$10^(#e)$ s for #names(methods.filter(k => O7.at(k) == e).map(k => L.at(k)))]))
— guided filtering's patch consistency (the largest normal difference in every patch, every
iteration) makes it the dearest filter, and the cut-off pays for a dense eigensolve of each
noisy copy.
#let B7 = T7r.at("blind_orders", default: (:))
#if B7.len() > 0 [
  #let bo = B7.keys().map(k => B7.at(k)).dedup().sorted()
  Reading the blind parameters off the same copy (`blind.blind_parameters`, one run) takes about
  #names(bo.map(e => [$10^(#e)$ s for #names(methods.filter(k => B7.at(k) == e).map(k => L.at(k)))]))#if N.sure_methods.len() > 0 [: SURE's picks run the method at the settings of its grid on the copy and on its probes].
]
The study's cells (#S.evaluations evaluations in the searches, then every oracle
and the blind rule on every held-out copy, and the original's experiment) take of the order of
#let e(x) = int(calc.round(calc.log(float(x))))
$10^(#e(T7r.cells))$ s of CPU when each is computed, one after the other#if T7r.at("stages", default: none) != none [ (the blind rule's
#int(calc.round(100 * T7r.stages.blind / T7r.cells)) % of it)]\; the build that made
this PDF computed #T7.computed cells and read #T7.cached from the sweep's cache (stored by an
earlier build of the same code), on the project's 2-core machine, shared with other jobs.

== Where this differs from the original <sec-denoise-differs>

The original judged by eye, on one mesh, one $lambda$ and noise relative to the diagonal; we
measure the distance to the clean surface and the normals, on #meshes.len() procedural meshes of
#span(calc.min(..meshes.map(m => N.meshes.at(m).vertices)), calc.max(..meshes.map(m => N.meshes.at(m).vertices)), same: "")
vertices with a known truth and #N.held_out.len() held-out seeds, with every method at its best
parameters chosen on one seed, in the noise units of the field. Four of its conclusions change.
#if N.original != none [It found that "for small noise, implicit mesh smooth methods achieve
good results" (§7.2); on the bunny its setting does so only at $alpha =
#D.original.rows.at(1).alpha$ and #D.original.rows.at(2).alpha, where its $lambda$ happens to be
near the best time, and at the smallest $alpha$ it over-smooths.] else [It found that "for
small noise, implicit mesh smooth methods achieve good results" (§7.2); the full build measures
this on the bunny.] It chose implicit smoothing because "the explicit smooth method usually
performs worse than the implicit method" (§7.1); at their oracles explicit smoothing has the
lower mean normal error on #HD.explicit_better_normals of the #HD.rows rows here, against one
implicit step. Its reason for setting the spectral reconstruction aside, "not good at
reconstructing the texture details of the model" (§7.1, its Figure 20), is borne out at the
original's $k <= #P.original_ks.last()$, but a cut-off with $k$ chosen for the noise has a lower
mean surface RMS than the exact heat kernel on #HD.cutoff_beats_heat of the #HD.rows rows here.
And the question it asked of Laplacian smoothing has an answer it did not consider:
#if meshes.contains("torus") [on the one smooth shape measured, a coarse regular torus, the
best Laplacian filter is Taubin's, which it did not try; ]on the box a normal filter has the
lowest mean normal error over all faces at every level, though over the crease faces alone
#if M("box").sharp_smoother_best.len() > 0 [a smoother is ahead in #M("box").sharp_smoother_best.len() of the
#M("box").rows rows] else [a normal filter is ahead in every row]\; and guided filtering has a
lower mean normal error than bilateral filtering once the noise is half an edge length, with
the ranges apart in #HD.guided_bilateral_clear of #HD.guided_bilateral.len() rows, and on the
box with #M("box").guided_at_iteration_bound and #M("box").bilateral_at_iteration_bound of their
#M("box").oracles optima at the bound of their normal iterations.
