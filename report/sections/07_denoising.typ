#import "../lib.typ": *
#let R = results("07_denoising")
#let D = R.display
#let N = R.results
#let P = R.parameters
#let T7 = json(figdir + "/07_denoising/timings.json").display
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
D)$", $D$ the bounding-box diagonal, whose code draws a standard deviation of $alpha D$ — for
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

*Meshes.* #names(meshes.map(m => [the #pretty(m) (#D.meshes.at(m).vertices vertices)])), procedural and
closed (#names(meshes.map(m => raw("shapes." + m.replace("-", "_"))))\; #names(creased.map(m => [the #pretty(m)])) with exact 90°
creases and jittered, irregular triangulations, #names(creased.map(m => [#D.meshes.at(m).sharp_faces faces of the #pretty(m)])) touching a crease),
small enough for a joint search of every method's parameters on every noisy copy.

*Metrics* (`meshlap.groundtruth`), all lengths over $macron(l)$: the *surface RMS*, the root mean
square of the point-to-surface distance from the result to the clean surface and back, $sqrt(
(d_(->)^2 + d_(<-)^2) slash 2)$ (the first measures the noise left, the second the shape lost);
the *Hausdorff* distance, the largest such distance either way; the mean, over faces, of the
angle between the result's and the clean face normals, in degrees and unsquared (the *normal
error*; also over the faces at a crease). The integrals use the vertices and face centroids of
each surface with the quadrature weights $A(3/4, 1/12, 1/12, 1/12)$ of a triangle, exact for the
squared distance between planes; the distances are exact (libigl's AABB tree). Methods are ranked
and tuned by the surface RMS and the normal error. The vertex RMS $sqrt(1/n sum_i norm(p_i -
v_i)^2)$ is reported but not ranked: it counts the tangential part of isotropic noise, which
moves a vertex along the surface without changing it, and which no surface denoiser should
chase.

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
update, which moves vertices along normals only, cannot unfold.

#figure(
  placement: auto,
  {
    set text(size: 8pt)
    tbl((auto, auto, auto, auto, auto, 1fr), align: (left, left, right, right, right, left),
      ([method], [searched], [first grid], [bounds], [oracle chose], [fixed]),
      ..D.parameter_table.map(p => p.searched.enumerate().map(((i, a)) =>
        (if i == 0 [#p.method] else [], axis-name.at(a.axis), a.first, a.bounds, a.chosen,
         if i == 0 { fixed-of.at(p.key) } else []))).flatten().flatten())
  },
  caption: [Every method's parameters: the searched ones with the first grid of the search,
  the hard bounds it may be widened to, and the range of the values the oracle chose over all
  #S.optima optima; the fixed ones with their value.],
) <tab-denoise-parameters>

*The oracle* (`meshlap.tuning`). On the tuning copy, each method's searched parameters are
evaluated on a grid (log-spaced; the iteration counts are one run stopped at each value) and
each result measured; for each of the two metrics, wherever its best value sits on the edge of a
range, that range is widened by one grid step and the new points evaluated, until the best is
inside, or the last step gained less than #D.plateau_percent % (a plateau: more would not
change the result), or a hard bound is reached. Of the
#S.optima optima (#N.table.len() copies × #methods.len() methods × 2 metrics), #S.interior are
interior, #S.plateau on a plateau and #S.bound at a hard bound (#S.evaluations evaluations in
all). Each of the two optima is then run on every held-out copy; the tables give the mean and
standard deviation over those #N.held_out.len() copies, and a method is marked best only where
its range over them lies below every other method's.

== Results on the σ / l̄ axis <sec-denoise-results>

@fig-denoise-sigma shows both metrics of every method at its oracle against the noise level,
and @tab-denoise-surface and @tab-denoise-normal give the numbers.

#nbfig("07_denoising", "metrics_vs_sigma.png",
  [Surface RMS (over $macron(l)$) and mean normal error of each method at its oracle for that
  metric, against the noise level, along the normals and isotropic: the mean over the
  #N.held_out.len() held-out seeds (lines) and their range (bands); dotted, the noisy mesh.
  Both axes of the errors logarithmic.], label: <fig-denoise-sigma>)

#let SL = N.short_labels
#let dirname = (normal: [noise along the normals], isotropic: [isotropic noise])
#let errtable(key, best, clear) = {
  set table(inset: (x: 3.5pt, y: 2.2pt))
  tbl((auto, auto) + methods.map(_ => auto),
    ([$sigma slash macron(l)$], [noisy]) + methods.map(k => [#SL.at(k)]),
    ..N.table.enumerate().map(((i, n)) => {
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
*Creases.* On the box a normal filter is the best method in normal error at every level, and in
surface RMS at every level#if exc("box").len() > 0 [ but where #names(exc("box").map(x => [#x.method
is ahead under #x.direction noise of #x.level$macron(l)$])), within the seeds' spread]: the box's
sides are planes, the filters average normals only within a side, and every smoother rounds the
twelve creases, the more the stronger it is.
#let either(xs) = if xs.len() <= 1 { xs.join("") } else { xs.slice(0, -1).join(", ") + " or " + xs.last() }
#if GF == none [Guided filtering is not the best in normal error at the largest noise.] else if below.len() == 0 [Guided filtering is the best in normal error at every level.] else [Below $sigma = #GF macron(l)$ the best in normal error is #either(below), from there on guided filtering in every row.]
#if clear-box.len() > 0 [At #names(clear-box.map(x => [#lv(x)])) its range over the held-out seeds
lies below every other method's in both metrics and both directions.] Wherever
$sigma >= 0.5 macron(l)$ on the #names(creased.map(pretty)), along the normals or isotropic, its
mean normal error is #HD.guided_over_bilateral.min to #HD.guided_over_bilateral.max times
bilateral filtering's (@tab-denoise-normal): the guidance, the mean normal of each face's most
consistent patch, does not mix the two sides of a crease even where the noise tilts faces by a
good part of the crease's angle, which is where bilateral filtering, whose range kernel compares
the noisy normals themselves, begins to average across it.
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
  a standard deviation of 0.004. Bold: the best method of the row, its range over the seeds
  below every other method's; underlined: the lowest mean without that margin.],
) <tab-denoise-surface>

#figure(
  placement: auto,
  {
    set text(size: 7.5pt)
    errtable("normal", "best_normal", "clear_normal")
  },
  caption: [Mean normal error (degrees) at each method's normal oracle, as
  @tab-denoise-surface.],
) <tab-denoise-normal>

#if meshes.contains("torus") [
*A smooth shape.* On the torus Taubin's filter is the best method at every level in both metrics;
its range over the seeds lies below every other method's in both metrics in #M("torus").clear_rows
of the #M("torus").rows rows#if M("torus").clear_rows != M("torus").rows [ (in the others another method's range overlaps it)], and its
normal error is at least #M("torus").taubin_margin.normal times smaller than the runner-up's. It
is the only method here that smooths without shrinking: a pair $lambda|mu$ keeps the lowest
frequencies (gain 1 at $k = 0$ and $k_"PB"$) where the diffusion flows and the cut-off pull the
whole tube inwards, and implicit smoothing's volume correction, a uniform rescaling, cannot undo
a shrinkage that is not uniform (the tube thins, the ring does not). The normal filters, which
take the normal to be piecewise constant, do worse on a surface whose normal turns by about
$2 pi slash #P.shape_params.at("procedural:torus").nv$ from one edge to the next#if HN.no_gain.len() > 0 [; at #lv(N.levels.first()),
#names(HN.no_gain_methods.map(m => [#m])) do not lower the noisy surface RMS of the #names(HN.no_gain_meshes.map(pretty)) at all, the noise
being smaller than the normal variation they are built to keep — the only rows of the tables
where a method's oracle fails to].
]

*Smoothers among themselves.* Explicit smoothing run for a time $t$ and the exact heat kernel at
$t$ are nearly one filter: their errors agree within #HD.explicit_heat_diff_percent % on every
row, since forward Euler at half the stable step converges to $e^(t L)$ (the two curves lie on
top of each other in @fig-denoise-sigma). One implicit step is close to them in surface RMS and
worse in normals (on #HD.implicit_worse_normals of the #HD.rows rows). The spectral cut-off, in the noisy mesh's own basis with
$k$ up to the vertex count, beats the exact heat kernel in surface RMS on #HD.cutoff_beats_heat of
the #HD.rows rows: its best $k$ leaves a band of the spectrum untouched, where $e^(-t lambda)$
damps every mode a little.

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
for it, though the surface it produces is closer to the clean one. The Hausdorff distance
(@tab-denoise-hausdorff) is #HD.hausdorff_over_surface.min to #HD.hausdorff_over_surface.max
times the surface RMS: the largest error sits at a few faces (creases, corners, a fold the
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
  held-out seeds (notation of @tab-denoise-surface).],
) <tab-denoise-hausdorff>

#let NI = N.spaces.bilateral.find(a => a.name == "normal_iterations").hi
#let TLO = calc.round(1 - N.spaces.sun2007.find(a => a.name == "1-T").hi, digits: 3)
#if N.search.bound > 0 [
*The search.* The #S.bound optima at a hard bound are #names(HD.bounds.map(b => [#b.count with
#b.where (#names(b.meshes.map(pretty)))])). Where a filter's iterations reach the #NI allowed,
more filtering can only help (a planar side of the box); where Sun et al.’s threshold reaches the
lowest searched, $T = #TLO$, every neighbour counts with a weight $(n_i dot n_j - T)^2$ that
still favours similar normals — at these noise levels its hard threshold costs more than it
keeps.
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
  first is barely noise, and the two largest, where in its words "the noise increases to the point
  where it affects the main features of the mesh", are several edge lengths, at which the noisy
  normals are random (mean normal error #O.rows.at(3).noisy.normal.mean° and
  #O.rows.at(4).noisy.normal.mean°; unrelated normals give 90°). We ran its setting as it did —
  $lambda = 5 dot 10^(-6)$ (#O.lam_over_lbar2 $macron(l)^2$), the operator re-assembled every step,
  its barycentric mass, no volume kept — on the held-out seeds, beside implicit smoothing and the
  heat kernel at their oracles (chosen on seed #N.seeds.first() at each $alpha$).

  #figure(
    {
      set text(size: 7pt)
      tbl((auto, auto, auto, auto, auto, auto, auto, auto),
        ([$alpha$], [$sigma slash macron(l)$], [noisy], [1 step], [3 steps], [10 steps],
         [implicit#super[\*]], [heat#super[\*]]),
        ..O.rows.map(r => (r.alpha, r.level,
          [#r.noisy.surface_rms.mean / #r.noisy.normal.mean°],
          ..("1", "3", "10").map(i => [#r.at("original_" + i).surface_rms.mean / #r.at("original_" + i).normal.mean°]),
          [#r.implicit_surface_rms.surface_rms.mean / #r.implicit_normal.normal.mean°],
          [#r.heat_surface_rms.surface_rms.mean / #r.heat_normal.normal.mean°])).flatten())
    },
    caption: [The original's experiment on the bunny (isotropic noise of $alpha$ times the
    diagonal): surface RMS over $macron(l)$ / mean normal error, the mean over the held-out
    seeds, of the noisy mesh, of its setting after 1, 3 and 10 steps, and of implicit smoothing
    and the heat kernel at their oracles (\*: the surface RMS at the surface oracle, the normal
    error at the normal oracle). Over the seeds, no entry's standard deviation exceeds
    #O.sd_percent_max % of its mean.],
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
  #O.rows.at(3).heat_normal.normal.mean°), while its setting leaves the noise where it was. Its
  spectral reconstruction at $alpha = #P.original_alpha$, in the noisy mesh's own eigenbasis as it
  computed it, gives a surface RMS of #names(("5", "15", "30").map(k => [#O.spectral_rows.at(k)
  at $k = #k$])) (noisy #O.rows.at(3).noisy.surface_rms.mean): the cut-off at 30 is better than the
  noise, at 5 it has lost the bunny.
]

== Blind parameters <sec-denoise-blind>

A user has no truth to search against. `denoise.denoise(V, F, method)`, and `meshlap denoise`,
take every parameter left out from the noisy mesh alone (`blind.blind_parameters`). Two numbers
are read off it first: the noise level $hat(sigma)$, from the normal component of the umbrella
residual, and the clean edge length $hat(l)$, from the noisy edges less the noise's share.
#if N.sure_methods.len() > 0 [For #names(N.sure_methods.map(k => L.at(k))) the mesh then
decides: the method is run at every setting of a grid (`blind.SURE_GRIDS`: the step by factors
of 2, refined between them by a parabola, for implicit smoothing; the range width or the
threshold by the normal iterations for the filters), and the setting of least estimated risk is
taken. The risk is Stein's unbiased estimate @stein1981 of the vertices' squared distance to the
truth along the normals, $sum_i ((y_i - f(y)_i) dot n_i)^2 - n hat(sigma)^2 + 2 hat(sigma)^2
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
meshes, on the held-out seeds, from $0.3$ to $0.7 macron(l)$.

#let TG = D.targets
#let TN = N.targets
#figure(
  placement: auto,
  tbl((auto, auto, auto, auto, auto, auto, auto, auto, auto),
    ([method], [surface,\ median], [worst], [normal,\ median], [worst], [rows\ ≤ 1.25×],
     [one setting,\ worst], [$sigma = 0.5$ iso:\ normal], [surface]),
    ..methods.map(k => (L.at(k), D.gaps.at(k).surface_median, D.gaps.at(k).surface_max,
      D.gaps.at(k).normal_median, D.gaps.at(k).normal_max, [#TG.at(k).within / #TG.at(k).rows],
      TG.at(k).floor_worst, TG.at(k).iso_normal, TG.at(k).iso_surface)).flatten()),
  caption: [The blind result over the oracle's (each metric at its own oracle; mean of the
  held-out seeds) on the rows from $sigma = 0.3$ to $0.7 macron(l)$: the median and the worst
  row, and the rows where both ratios are at most 1.25. _One setting_: on the tuning copy, the
  best single point of the search grid, its larger ratio to the two oracles, worst row — what
  any one setting can reach. The last two: at $sigma = 0.5 macron(l)$ isotropic, the blind
  normal error and surface RMS over the noisy mesh's (worst mesh; the targets: a third and a quarter lower, ratios of at most 0.67 and 0.75).],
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

One run of each method at its surface oracle, at #lv(D.grid_level) on meshes of
#names(meshes.map(m => [#D.meshes.at(m).vertices])) vertices, takes (CPU seconds, the best of
three): #names(methods.map(k => [#L.at(k) #T7.methods.at(meshes.first()).at(k)])) on the
#meshes.first() — guided filtering's patch consistency (the largest normal difference in every
patch, every iteration) makes it the dearest filter, and the cut-off pays for a dense eigensolve
of each noisy copy. The study (#S.evaluations evaluations in the searches, then every oracle and the blind rule on
every held-out copy) takes #T7.cells s of CPU when every cell is computed, one after the other
(two processes share them); this build computed #T7.computed of them, read the rest from the
sweep's cache, and ran in #T7.wall s of wall time on the project's 2-core machine, shared with
other jobs.

== Where this differs from the original <sec-denoise-differs>

The original judged by eye, on one mesh, one $lambda$ and noise relative to the diagonal; we
measure the distance to the clean surface and the normals, on meshes with a known truth, with
every method at its best parameters chosen on one seed and judged on others, in the noise units
of the field. Three of its conclusions change. #if N.original != none [Its "good results for small noise" hold only at
$alpha = #D.original.rows.at(1).alpha$ and #D.original.rows.at(2).alpha, where its $lambda$
happens to be near the best time; at the smallest $alpha$ it over-smooths.] else [Its "good
results for small noise" are measured on the bunny in the full build.] Its reason for choosing implicit smoothing over the spectral
reconstruction ("not good at reconstructing the texture details") is borne out at the
original's $k <= #P.original_ks.last()$, but a cut-off with $k$ chosen for the noise beats the exact heat kernel in
surface RMS on #HD.cutoff_beats_heat of the #HD.rows rows here. And the question it asked of Laplacian
smoothing has an answer it did not consider: #if meshes.contains("torus") [on a smooth shape the best Laplacian
filter is Taubin's, which it did not try; ]where there are creases the best method is not a
Laplacian filter but a normal filter (on the box, in normal error, at every level), and guided
filtering keeps the normals better than bilateral filtering once the noise is half an edge
length.
