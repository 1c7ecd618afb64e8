#import "../lib.typ": *
#let R = results("06_implicit")
#let D = R.display
#let N = R.results
#let quick = R.parameters.quick
// In the full report every figure and table sits in the flow, after the paragraph that first
// cites it: a float moved to the top or bottom of a page cuts the sentence that runs across that
// page's edge, and the placement of these sections was tuned so that no page is left more than a
// fifth blank. The quick build's text and figures differ, so there they float (auto).
#let flow = if quick { auto } else { none }
#let nbfig = nbfig.with(placement: flow)
#let T6 = json(figdir + "/06_implicit/timings.json").display
#let C0 = D.meshes_info.at(0)
#let O0 = D.meshes_info.at(1)
#let c0 = N.meshes_info.at(0)
#let o0 = N.meshes_info.at(1)
#let its = D.iterations
#let last = its.last()
#let V(name, k) = D.variants.filter(v => v.name == name).at(k)
#let VN(name, k) = N.variants.filter(v => v.name == name).at(k)
#let E0 = D.equal.at(0)
#let E1 = D.equal.at(1)
#let TL = D.taubin_labels
// A pair a|b as prose, unbreakable ("0.5|−0.53"; the label without its "Taubin " prefix).
#let tl(i) = box(TL.at(i).replace("Taubin ", ""))
#let PB = D.pass_band
#let S0 = D.spectrum.at(0).share_below
#let S1 = D.spectrum.at(1).share_below
#let G = D.gains_at
#let GC = D.gain_constants
#let y0 = str(R.parameters.gain_points.at(0))
// The original's middle λ on each mesh, operator refreshed and no rescaling (as it ran it).
#let C0M = C0.lams.at(1).original
#let O0M = O0.lams.at(1).original
#let o0_collapsed = N.meshes_info.at(1).lams.at(1).original.after.at(str(N.iterations.last())).area < 0.01
#let BM = D.boundary.at(1)
// Section 5's stability limits, for the scale of λ
#let X5 = results("05_explicit").display
#let E1T = D.equal.at(1)
// Words for a comparison of two measured numbers a against b: within 5 % "same", else more/less.
#let cmp(a, b, more, less, same) = if calc.abs(a / b - 1) < 0.05 { same } else if a > b { more } else { less }
// One implicit step against the explicit run at equal time, raw numbers, on mesh i.
#let one(i) = N.equal.at(i).at("implicit, 1 step")
#let ex(i) = N.equal.at(i).explicit
#let one_d(i) = D.equal.at(i).at("implicit, 1 step")
#let ex_d(i) = D.equal.at(i).explicit
// "leaves the flat edges as smooth as / smoother than / rougher than the explicit run"
#let flat_words(i) = cmp(one(i).features.flat, ex(i).features.flat, [rougher than], [smoother than], [as smooth as])
// The verdict on "better smoothing" for mesh i, with its numbers (closed: flat, creases, volume;
// open: flat and the distance to the best-fit plane).
#let verdict(i) = {
  let info = N.meshes_info.at(i)
  if info.closed {
    [on #info.short one implicit step leaves the flat edges #flat_words(i) the explicit run's
    (#one_d(i).features.flat against #ex_d(i).features.flat rad)#if one(i).features.sharp != none [,
    the creases #cmp(one(i).features.sharp, ex(i).features.sharp, [sharper], [rounder], [as sharp])
    (sharp edges #one_d(i).features.sharp against #ex_d(i).features.sharp)] and the volume
    #cmp(one(i).volume, ex(i).volume, [larger], [smaller], [about equal])
    (#one_d(i).volume against #ex_d(i).volume)]
  } else {
    [on #info.short it leaves the flat edges #flat_words(i) the explicit run's
    (#one_d(i).features.flat against #ex_d(i).features.flat rad) and the mesh
    #cmp(one(i).plane_rms, ex(i).plane_rms, [farther from], [nearer to], [as near to]) its
    best-fit plane (#one_d(i).plane_rms against #ex_d(i).plane_rms $macron(h)$)]
  }
}

= Implicit Laplacian smoothing <sec-implicit>

== Method

The implicit (backward Euler) step evaluates the Laplacian at the new positions,
$ P' = P + lambda L P' quad <==> quad (M - lambda C) P' = M P. $ <eq-implicit>
Desbrun et al. @desbrun1999 write the step as $(I - lambda K) P' = P$ with $K$ their curvature
operator and solve that non-symmetric system by a preconditioned bi-conjugate gradient;
multiplying by $M$ gives the symmetric form on the right, which the original's code solves too
(`A = Cotangent_M - LAMBDA * Cotangent_C`). $M - lambda C$ is
symmetric positive definite for every $lambda > 0$, and with the operator held a mode of
$-M^(-1) C$ with eigenvalue $mu$ is multiplied by $1 slash (1 + lambda mu) in (0, 1]$: no
$lambda$ makes a mode grow. That is all the unconditional stability says: every non-constant mode
still decays, so a large $lambda$ pulls the mesh towards its centroid unless something rescales it
(measured below). $lambda$ is a length², as in @sec-explicit, and sets how far one step smooths.
`smoothing.implicit` keeps the operator fixed (`update=False`, one factorisation for all steps)
or refreshes it each step through the cached pattern; with `preserve_volume` it rescales the
result about its area-weighted centroid to the input's enclosed volume after each step
@desbrun1999, or to the input's area on an open mesh, where no volume is enclosed. Fixed vertices
leave the system and enter its right-hand side; a scaling would move them, so on a closed mesh
`preserve_volume` then offsets the free vertices along their normals by the one distance that
restores the volume exactly (the volume is a cubic in that distance; of its real roots the one
nearest the linear estimate is taken), and on an open mesh with fixed vertices it
rescales nothing: the fixed boundary holds the scale.

*Which solver.* The system is solved per step by Jacobi-preconditioned conjugate gradients,
warm-started from $P$ and run on the three coordinates at once, when the estimated condition number
$kappa approx 2(1 + lambda max_i |C_(i i)| slash M_(i i))$ of the Jacobi-scaled matrix is at most
#D.cg_kappa_max\; otherwise by a sparse factorisation (CHOLMOD when installed, else SuperLU with a
symmetric ordering). CG needs about $sqrt(kappa)$ iterations of one sparse product each, a
factorisation costs the same at every $lambda$, so CG is the cheaper one for moderate $lambda$
only; the threshold was set on one machine at a million faces with `bench/smoothing.py`, and no
timing of this build measures it. @tab-implicit-grid gives the choice for every $lambda$ of the grid.

== The original's experiment

The original ran @eq-implicit with the operator re-assembled every step and no rescaling, for
$lambda in {1, 10^(-3), 10^(-6)}$ on #c0.short and ${1, 10^(-4), 10^(-8)}$ on #o0.short, 1, 3 and
10 steps (its appendix: `LAMBDA_list = [1, 0.001, 0.000001]` and `[1, 0.0001, 0.00000001]`,
`max_iter_list = [1, 3, 10]`). #if quick [This quick build uses procedural meshes and the same multiples of
$lambda_s$.] We ran it the same way (@tab-implicit-grid, @fig-implicit-grid).

#figure(
  tbl((auto, auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [$lambda$], [$lambda slash lambda_s$], [$lambda slash macron(h)^2$], [$kappa$],
     [solver], [size after #last], [dihedral after #last]),
    ..D.meshes_info.map(i => i.lams.map(r => {
      let key = if i.closed == "true" { "volume" } else { "area" }
      let end = r.original.after.at(last, default: none)
      (i.short, r.lam, r.over_stable, r.over_h2, r.kappa, r.solver,
       if end == none [singular at it. #r.original.failed_at] else [#end.at(key)],
       if end == none [—] else [#end.dihedral])
    })).flatten().flatten()),
  caption: [The original's implicit grid, operator refreshed and no rescaling as it ran it: each
  $lambda$ against the explicit limit and $macron(h)^2$, the solver chosen from $kappa$, and the
  enclosed volume (closed) or area (open) relative to the input and the mean dihedral angle (rad;
  input #C0.input.dihedral and #O0.input.dihedral) after #last steps.],
) <tab-implicit-grid>

The implicit step is indeed stable where the explicit one was not: no $lambda$ overflows. But the
original's $lambda = 1$ is $#C0.lams.at(0).over_h2 macron(h)^2$ on #c0.short and
$#O0.lams.at(0).over_h2 macron(h)^2$ on #o0.short, and with the operator refreshed each step
shrinks the mesh by a large factor; since $lambda$ is a length², the next step is then larger still
relative to the mesh. The flow collapses the mesh to a point, its areas underflow, and the system
becomes singular: at step #C0.lams.at(0).original.failed_at on #c0.short and
#O0.lams.at(0).original.failed_at on #o0.short. This is the original's "invalid values at high
iteration times like Figure 15 d" (§6.2, its first disadvantage), which its per-face loop met as
divisions by $tan 0$ (its appendix prints "divide by zero encountered" at the line that takes
`1.0/np.tan(angle_tmp)`). Our solver stops there with `SmoothingError`, naming the step. The smallest
$lambda$ does almost nothing in 10 steps (mean displacement
#C0.lams.at(2).original.after.at(last).displacement $macron(h)$ on #c0.short). The middle one
smooths #c0.short in a few steps and fails on #o0.short (below).



Step by step, at the middle $lambda$
($#C0.lams.at(1).over_h2 macron(h)^2$) the mean dihedral angle of #c0.short falls from
#C0.input.dihedral to #C0M.after.at("1").dihedral in the first step and to
#C0M.after.at(last).dihedral after #last, while the volume falls to #C0M.after.at(last).volume of
the input's: the refreshed flow shrinks at every step, since nothing rescales it. On #o0.short
the middle $lambda$ ($#O0.lams.at(1).over_h2 macron(h)^2$) leaves #O0M.after.at("1").area of the
area after one step and #O0M.after.at(last).area after #(last)#if o0_collapsed [: the free boundary
pulls the plane together until it tangles (mean dihedral angle #O0M.after.at(last).dihedral), a
collapse without a singular system] else [: the free boundary contracts]. @fig-implicit-curves
follows every run of the grid step by step.

#nbfig("06_implicit", "grid.png",
  [Implicit smoothing with the operator refreshed and no rescaling, #c0.short (left three
  columns) and #o0.short (right three, boundary free): rows the original's $lambda$ for each
  mesh (with its multiple of $macron(h)^2$), columns the number of steps. A run that became
  singular shows its last finite step, a collapsed mesh its area; each panel is framed to its
  mesh (the sizes: @tab-implicit-grid).],
  label: <fig-implicit-grid>)

#nbfig("06_implicit", "curves.png",
  [Measures against the step for every $lambda$ of the grid (legend: $lambda slash macron(h)^2$),
  as in @fig-explicit-curves but on a linear step axis; curves end where a run became singular,
  and a collapsing run leaves the bottom of the logarithmic axes.], label: <fig-implicit-curves>)



== Fixed or refreshed operator, volume kept or not

@tab-implicit-variants runs the four combinations for 10 steps of the original's largest and middle
$lambda$. With the input's operator no system is ever singular, at any $lambda$. That avoids the
singular solve and nothing more: without rescaling the fixed operator collapses the meshes too,
to #V(c0.name, 0).fixed_free.volume of #c0.short's volume and #V(o0.name, 0).fixed_free.area of
#o0.short's area at the largest $lambda$, where every non-constant mode is divided by
$1 + lambda mu$ each step. With rescaling the size is kept to round-off: $|V slash V_0 - 1|$ is
at most #D.kept_size_error_max over every rescaled run of @tab-implicit-variants that completes,
so the table prints it beside the 1. Refreshing the operator at that $lambda$ collapses #c0.short
without rescaling (singular at step #V(c0.name, 0).refreshed_free.failed_at),
#if VN(c0.name, 0).refreshed_kept.failed_at != none [and with rescaling the flow pinches faces
to zero area even sooner, at step #V(c0.name, 0).refreshed_kept.failed_at, where rescaling the
rest would blow the mesh up and `smoothing.implicit` stops: preserving the volume does not save a
curvature flow whose step is far too large.] else [and with rescaling it survives but tangles
(dihedral #V(c0.name, 0).refreshed_kept.dihedral): preserving the volume does not save a
curvature flow whose step is far too large, it only hides the shrinkage.]



At the middle $lambda$ the two meshes part. On #c0.short the four lie close together (dihedral
#pair(V(c0.name, 1).refreshed_free.dihedral, V(c0.name, 1).refreshed_kept.dihedral) refreshed,
#pair(V(c0.name, 1).fixed_free.dihedral, V(c0.name, 1).fixed_kept.dihedral) with the fixed
operator), and the rescaling
removes the shrinkage (volume #V(c0.name, 1).refreshed_free.volume without, $1 plus.minus$
#V(c0.name, 1).refreshed_kept.size_error with).
#if not quick [On #o0.short they do not: refreshed, the free boundary collapses the plane to
#V(o0.name, 1).refreshed_free.area of its area (dihedral #V(o0.name, 1).refreshed_free.dihedral),
and with the area kept the contracting boundary pinches faces to zero area by step
#V(o0.name, 1).refreshed_kept.failed_at, while the fixed operator flattens the plane (dihedral
#V(o0.name, 1).fixed_free.dihedral with and without rescaling; area
#V(o0.name, 1).fixed_free.area without).]

#figure(
  placement: flow,
  tbl((auto, auto, auto, auto, auto, auto),
    ([mesh], [$lambda slash macron(h)^2$], [refreshed], [refreshed, kept], [fixed],
     [fixed, kept]),
    ..D.variants.filter(v => v.lam != D.meshes_info.find(i => i.name == v.name).lams.at(2).lam)
      .map(v => {
        let key = if v.at("refreshed_free").keys().contains("volume") { "volume" } else { "area" }
        let free(r) = if r.failed_at != none [#r.failed_why at it. #r.failed_at] else if r.at("collapsed", default: "false") == "true" [collapsed to round-off\ (#r.at(key))] else [#r.dihedral (#r.at(key))]
        let kept(r) = if r.failed_at == none [#r.dihedral #box[(1 ± #r.size_error)]] else [#r.failed_why at it. #r.failed_at]
        (D.meshes_info.find(i => i.name == v.name).short, v.over_h2, free(v.refreshed_free),
         kept(v.refreshed_kept), free(v.fixed_free), kept(v.fixed_kept))
      }).flatten()),
  caption: [Mean dihedral angle (rad) after #last steps and, in brackets, the volume (closed mesh)
  or area (open mesh) relative to the input, where it is kept as $1 plus.minus |V slash V_0 -
  1|$: operator refreshed or fixed, volume (area) kept or not. "Singular": the system became
  singular at that step; "pinched": faces collapsed to zero area there, which a rescaling would
  blow up, so `smoothing.implicit` stops; "collapsed to round-off": the mesh shrank to the size
  of rounding errors, where its dihedral angle is noise.],
) <tab-implicit-variants>

*What rescaling does to the shape.* The original lists three disadvantages of the implicit
method (§6.2). Its second is shrinkage: "The implicit method still changes the scale of the
mesh", with Sun et al. @sun2007 quoted as finding "even we can overcome this problem of shrinkage
by rescaling the mesh to preserve its volume. Again, however, distortion of prominent mesh features
occurs"; its third, parameter choice ("it still requires parameter selection and is not an
end-to-end method"). Sun et al. say that the distortion persists *despite* the rescaling. With the
fixed operator that is so by construction: $(M - lambda C) bold(1) = M bold(1)$ and the step is
linear, so in exact arithmetic it commutes with translation and scaling, and the rescaled result
is a scaled copy of the unrescaled one: the mean distance from it to the best similarity
transform of the other is #V(c0.name, 1).fixed_rescaling_shape_change $macron(h)$ at the middle
$lambda$, round-off (not so in floating point once the unrescaled mesh has shrunk to round-off,
as the plane has at the largest $lambda$ of @tab-implicit-variants). With the
refreshed operator it need not be, since $lambda$ is a length² and a rescaled mesh takes a
relatively different next step; measured, the rescaling moves #c0.short's shape by
#V(c0.name, 1).refreshed_rescaling_shape_change $macron(h)$ at the middle $lambda$ after the best
similarity fit. #if C0.input.features.sharp != none [The distortion of the prominent features is
the smoothing's, with or without the rescaling: on the sharp edges (told apart from the flat ones
as in @sec-explicit) the refreshed runs' mean dihedral angle falls from #C0.input.features.sharp to
#V(c0.name, 1).refreshed_free.features.sharp rad without rescaling and to
#V(c0.name, 1).refreshed_kept.features.sharp with it, while on the flat edges it falls from
#C0.input.features.flat to #V(c0.name, 1).refreshed_kept.features.flat. So the original and Sun et
al. are right that rescaling does not prevent it, and it does not cause it either.] else [On
#c0.short no edge is sharp (told apart from the flat ones as in @sec-explicit), so there is
no prominent feature to distort; the flat edges' mean dihedral angle falls from
#C0.input.features.flat to #V(c0.name, 1).refreshed_kept.features.flat.]

*Free against fixed boundary.* On #o0.short with the boundary held fixed no run fails, at any
$lambda$ of the grid: after #last steps of $lambda = #BM.over_h2 macron(h)^2$ the dihedral angle is
#BM.fixed.dihedral and the area #BM.fixed.area of the input's, with no face folded over. With the
boundary free and no rescaling, as the original ran it, the plane contracts (area
#BM.free_unrescaled.at(str(its.at(1))).area after #its.at(1) steps) and then collapses, to
#BM.free_unrescaled.at(str(last)).area of its area after #last, its faces folded over one another:
#BM.free_unrescaled.at(str(its.at(1))).folded_percent % of them after #its.at(1) steps,
#BM.free_unrescaled.at(str(last)).folded_percent % after #last (@fig-implicit-boundary; under
shading the fold-overs of a flat sheet cannot be seen, so they are drawn on the input).
#if BM.free.failed_at != none [With the area kept the run stops at step #BM.free.failed_at, where
the contracting boundary has pinched faces to zero area.] else [With the area kept the dihedral
angle ends at #BM.free.dihedral.] The original found that here "the boundary of a plane does not
produce strange results like the explicit method" (§6.2, its figure 17). Measured, it does
#if o0_collapsed [at the middle $lambda$, refreshed as the original ran it: the free boundary
pulls the plane down to #BM.free_unrescaled.at(str(last)).area of its area in #last steps, with
#BM.free_unrescaled.at(str(last)).folded_percent % of its faces folded over. There is no
instability, but the result is as strange as the explicit method's] else [not collapse here,
but the free boundary contracts under the implicit flow too].

#nbfig("06_implicit", "boundary.png",
  [#o0.short at the middle $lambda$ of the grid, seen along its normal: boundary free and not
  rescaled after #its.at(1) and #last implicit steps (a collapsed mesh is replaced by its area),
  and fixed after #last. Top: the results with their edges. Bottom: the faces folded over (normal
  turned by more than 90° from the smoothed input's) in red, drawn on the input, since on the
  result they lie flat under their neighbours. Each panel is framed to its mesh, which hides the
  contraction (the areas are in the text).], width: 80%, label: <fig-implicit-boundary>)

== Explicit against implicit at equal smoothing, and Taubin

For the linear flow (fixed operator) we compare at equal diffusion time $t = lambda dot "steps" =
#E0.T_over_stable lambda_s$ ($#E0.T_over_h2 macron(h)^2$ on #c0.short, $#E1T.T_over_h2
macron(h)^2$ on #o0.short): #E0.explicit_iterations explicit steps at half the limit, one implicit
step of $t$, ten of $t slash 10$, ten refreshed, and, at the same count but not at equal
strength, #E0.explicit_iterations pairs of Taubin's two-step filter @taubin1995
(#E0.taubin_steps Laplacian steps, twice the explicit run's) for three
pairs $a | b$ (in units of $lambda_s$:
#range(TL.len()).map(tl).join(", ")), which cancel the shrinking of the smooth modes (@tab-equal). A pair's net
signed step $a + b$ is negative for these, so its first-order time is not $t$; Taubin defined
the pairs for the umbrella operator, whose eigenvalues lie in $[0, 2]$, while here they are in
units of $lambda_s$, which one sliver sets (@sec-explicit). The Taubin rows therefore say what
these pairs do in #E0.explicit_iterations pairs, not how much noise the method can remove.

#figure(
  placement: if quick { top } else { none },
  tbl((auto, auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [method], [dihedral], [flat], [sharp], [size], [from explicit ($macron(h)$)],
     [CPU (s)]),
    ..D.equal.map(row => {
      let info = D.meshes_info.find(i => i.name == row.name)
      let key = if info.closed == "true" { "volume" } else { "area" }
      ("explicit", "implicit, 1 step", "implicit, 10 steps", "implicit, 10 refreshed", ..TL)
        .map(k => (info.short, box(k), row.at(k).dihedral, row.at(k).features.flat,
                   if row.at(k).features.sharp == none [—] else [#row.at(k).features.sharp],
                   row.at(k).at(key), row.at(k).from_explicit, T6.at(info.short + ": " + k)))
    }).flatten().flatten()),
  caption: [Explicit and implicit smoothing at equal diffusion time, and Taubin's pairs at the
  same count, #E0.explicit_iterations pairs (#E0.taubin_steps steps; not
  at equal strength): mean dihedral angle
  (rad) over all, the flat and the sharp edges, volume (closed) or area (open) relative to the
  input, mean distance from the explicit result, and the CPU time on the machine that built
  this PDF (from `timings.json`: machine-dependent, apart from the deterministic results).],
) <tab-equal>

#nbfig("06_implicit", "gains.png",
  [Left: the gain of a mode against $y = lambda_s mu$ after equal time $#E0.T_over_stable lambda_s$,
  for the fixed-operator runs of @tab-equal and the heat flow $e^(-#GC.t y)$ they approximate
  (logarithmic axes, the gain cut at $10^(-20)$). Right: the share of each mesh's modes below $y$,
  counted by inertia (solid), and the share of the noise's $M$-energy below $y$, from a full
  eigendecomposition: the input minus its smoothed reference (dashed) and, on #o0.short, its
  offsets from the best-fit plane (dotted).], label: <fig-gains>)




Held, each method multiplies the mode of eigenvalue $mu$ by a gain that
depends on $y = lambda_s mu in (0, 2]$ only: $(1 - #GC.a y)^(#GC.n)$ explicit,
$(1 + #GC.b y)^(-10)$ for ten implicit steps, $1 slash (1 + #GC.t y)$ for one. Every explicit factor
$1 - #GC.a y$ lies in $[0, 1)$, so $(1 - #GC.a y)^(#GC.n) <= e^(-#GC.t y) <= (1 + #GC.b y)^(-10) <= 1
slash (1 + #GC.t y)$: at equal $t$ backward Euler damps every mode *less* than forward Euler, and
one big step less than ten (at $y =$ #y0: #G.explicit.at(y0) explicit, #G.at("implicit, 10 steps").at(y0)
in ten steps, #G.at("implicit, 1 step").at(y0) in one). @tab-equal agrees: the mean dihedral angle
is #E0.explicit.dihedral explicit, #E0.at("implicit, 10 steps").dihedral after ten implicit steps and
#E0.at("implicit, 1 step").dihedral after one, and ten steps land within
#E0.at("implicit, 10 steps").from_explicit $macron(h)$ of the explicit result on average, one within
#E0.at("implicit, 1 step").from_explicit $macron(h)$. The flat edges tell the three apart#if E0.explicit.features.sharp != none [ less
than the sharp ones, and] not in the gains' order: the flat edges end at #E0.explicit.features.flat rad
explicit, #E0.at("implicit, 10 steps").features.flat in ten steps and
#E0.at("implicit, 1 step").features.flat in one. A mean of angles is not a linear function of
the coordinates, so it need not follow the per-mode order; the coordinates do (the distances from
the explicit result above grow as the gains depart from it). @fig-gains draws the gains. Damping every mode less is not the same as smoothing worse: #verdict(0)\;
#verdict(1). Which of the two is the better smoothing depends on the mesh and on the measure.





#nbfig("06_implicit", "equal_smoothing.png",
  [#c0.short at equal diffusion time: explicit, implicit in one and in ten steps (fixed
  operator), ten refreshed steps, and Taubin's filter (pair #tl(0)), #E0.explicit_iterations
  pairs.],
  width: 78%, label: <fig-equal>)

*Taubin.* One pair multiplies the mode by $(1 - a y)(1 - b y)$ for the pair $a | b$ ($b < 0$, Taubin's
$mu$, renamed here since $mu$ is the eigenvalue); for the pair #tl(0) that is $1 + #PB.at(0).linear y - #PB.at(0).quadratic y^2$, at least 1 below $y_"PB" = lambda_s k_"PB"
=$ #PB.at(0).y_pass_band, where $k_"PB" = 1 slash a + 1 slash b$ (in units of $1 slash lambda_s$) is the pass-band
frequency of @taubin1995 (the modes below it are kept or slightly amplified), and only
#PB.at(0).at("gain_per_pair_" + y0) at $y =$ #y0, so that #E0.explicit_iterations pairs still leave
#PB.at(0).at("gain_" + y0) of such a mode, against #G.explicit.at(y0) for the explicit run. Many of
#c0.short's modes lie there: #D.spectrum.at(0).in_pass_band.at(0) of them below $y_"PB"$, and most,
#S0.at(y0), below $y =$ #y0, because $lambda_s$ is set by one sliver (@sec-explicit) and half of it
is a small step for the rest of the mesh; on #o0.short, with no sliver, #D.spectrum.at(1).in_pass_band.at(0)
and #S1.at(y0).
#let NS = D.noise_spectrum
#let t0 = TL.at(0)
#if NS.at(1) != none and NS.at(1).keys().contains("plane") [But a share of the modes is not a share
of the noise. A full eigendecomposition of each mesh puts the noise's $M$-energy on the same axis
(@fig-gains, right, dashed and dotted). On #o0.short, whose truth is flat, the offsets from the
best-fit plane are the noise: #NS.at(1).plane.in_pass_band.at(0) of their energy lies below
$y_"PB"$, where #D.spectrum.at(1).in_pass_band.at(0) of the modes lie, so the plane's noise is
smooth, and the pair keeps what lies in its pass band: after #E0.explicit_iterations pairs #tl(0)
leaves #NS.at(1).plane.kept.at(t0) of that energy, the explicit run
#NS.at(1).plane.kept.explicit. #if NS.at(0) != none [On #c0.short the truth is unknown; the input
minus its smoothed reference puts #NS.at(0).reference.in_pass_band.at(0) of its energy below
$y_"PB"$, of which #tl(0) leaves #NS.at(0).reference.kept.at(t0) and the explicit run
#NS.at(0).reference.kept.explicit, but that difference also holds what the reference rounds off
at the creases, so it is not the noise alone.]]
The pairs keep the volume (@fig-equal; #E0.at(t0).volume of the input's
against #E0.explicit.volume for plain smoothing)#if (N.equal.at(0).at(N.taubin_labels.at(0)).dihedral
> 1.5 * N.equal.at(0).explicit.dihedral) [ but, at this count, leave much more of the
noise (dihedral #E0.at(t0).dihedral against #E0.explicit.dihedral). Matched on strength
instead, run on until its flat edges are as smooth as the explicit run's
(#E0.taubin_matched.target_flat rad), the pair #tl(0) #if E0.taubin_matched.matched == none [does
not get there within #E0.taubin_matched.max_pairs pairs: more pairs make it worse, its flat edges
going from #E0.at(t0).features.flat rad after #E0.explicit_iterations pairs to
#E0.taubin_matched.flat_at_max after #E0.taubin_matched.max_pairs, because each pair amplifies
the modes of its pass band a little and that compounds; these pairs do not match plain smoothing
at any count we tried (doubling from #E0.explicit_iterations)] else [gets there within
#E0.taubin_matched.matched.pairs pairs, and then#if E0.taubin_matched.matched.features.sharp != none [ leaves the
creases #if (N.equal.at(0).taubin_matched.matched.features.sharp > N.equal.at(0).explicit.features.sharp) [sharper] else [no sharper]
(#E0.taubin_matched.matched.features.sharp rad against the explicit run's
#E0.explicit.features.sharp) and] keeps the volume at #E0.taubin_matched.matched.volume of the
input's (explicit: #E0.explicit.volume)]. The other two pairs move the pass band
down (#PB.at(1).y_pass_band and #PB.at(2).y_pass_band) and damp more at $y =$ #y0
(#PB.at(1).at("gain_" + y0) and #PB.at(2).at("gain_" + y0) after #E0.explicit_iterations pairs): dihedral
#E0.at(TL.at(1)).dihedral and #E0.at(TL.at(2)).dihedral, still well above the explicit run's, with
the creases kept (sharp edges #E0.at(TL.at(1)).features.sharp and #E0.at(TL.at(2)).features.sharp
rad)] else [ and leaves a similar mean dihedral angle (#E0.at(t0).dihedral against
#E0.explicit.dihedral)].


#if not quick [On #o0.short the pairs do worse, relative to plain smoothing, than on #c0.short:
the mean dihedral angle after #tl(0) is #E1T.at(t0).dihedral_over_explicit times the explicit
run's (#E1T.at(t0).dihedral against #E1T.explicit.dihedral), against
#E0.at(t0).dihedral_over_explicit times on #c0.short, and the other pairs
#E1T.at(TL.at(1)).dihedral_over_explicit and #E1T.at(TL.at(2)).dihedral_over_explicit times. The
distance to the best-fit plane stays at #E1T.at(t0).plane_rms $macron(h)$ (input
#O0.input.plane_rms, explicit #E1T.explicit.plane_rms, with the explicit run's area shrunk to
#E1T.explicit.area and the pair's kept at #E1T.at(t0).area), and run on, the pair gets worse
here too: its flat edges go from #E1T.at(t0).features.flat rad after #E0.explicit_iterations pairs
to #E1T.taubin_matched.flat_at_max after #E1T.taubin_matched.max_pairs, against a target of
#E1T.taubin_matched.target_flat. Its noise lies in the pass band, and a pass band keeps it.]
#if not quick [Ten refreshed implicit steps, a curvature flow rather than the linear one, round
#c0.short's creases most (sharp edges #E0.at("implicit, 10 refreshed").features.sharp rad) and
shrink it most (volume #E0.at("implicit, 10 refreshed").volume), landing
#E0.at("implicit, 10 refreshed").from_explicit $macron(h)$ from the explicit result; on #o0.short
they collapse the plane (area #E1T.at("implicit, 10 refreshed").area, dihedral
#E1T.at("implicit, 10 refreshed").dihedral), as the grid's refreshed runs did.]




// the section's floats (Figs. 25-26, Table 13) before its summary, so that none cuts the list
#place.flush()

== Where this differs from the original

- "Invalid values at high iteration times" are a collapse of the mesh to a point under a refreshed
  flow with $lambda$ far above $macron(h)^2$; the step at which it happens is reported. The fixed
  operator avoids the singular solve, a fixed boundary the collapse of the plane; without
  rescaling the fixed operator still collapses a closed mesh at such a $lambda$.
- The implicit method is not free of parameter choice, as the original's third disadvantage says,
  but its parameter has a scale: $lambda slash macron(h)^2$ fixes the diffusion length in edge
  units on any mesh. What a step does to a given mode depends on the spectrum, on
  $lambda slash lambda_s$, and that is not fixed by $macron(h)^2$: $lambda_s slash macron(h)^2$ is
  #X5.meshes_info.at(0).stable_over_h2 on #c0.short, #X5.meshes_info.at(1).stable_over_h2 on
  #o0.short and #X5.equilateral.stable_over_h2 on equilateral triangles (@tab-stable).
- Rescaling to the input's volume neither causes nor removes the rounding of the features that Sun
  et al. describe: with the fixed operator it is exactly a similarity, with the refreshed one it
  moves the shape by #V(c0.name, 1).refreshed_rescaling_shape_change $macron(h)$ at the middle
  $lambda$.
- The original credits the implicit method with "better-smoothing results" because it "takes into
  account global solving", and says it "can choose a larger lambda to achieve better results in
  fewer iterations" (§6.2). At equal time the implicit step damps every mode less than the
  explicit one; that is a fact about the gains, for any mesh. Whether it smooths better is
  measured, and depends on the mesh and the measure: #verdict(0)\; #verdict(1). Fewer
  iterations: with the fixed operator ten implicit steps land within
  #E0.at("implicit, 10 steps").from_explicit $macron(h)$ of #E0.explicit_iterations explicit ones
  on #c0.short (#E1T.at("implicit, 10 steps").from_explicit on #o0.short), so a larger $lambda$
  does reach the same result in fewer steps; with the operator refreshed, as the original ran it,
  its own largest $lambda$ (#C0.lams.at(0).lam on #c0.short, #O0.lams.at(0).lam on #o0.short) collapses both (@tab-implicit-grid).
- These findings rest on the two course meshes, each with the one noise realisation the course
  provides; the stability limit, the gains and the commutation are exact for any mesh, the
  comparisons of methods are measured on these two.

// Section 7 on a page of its own: its floats are laid out for that start, not for where 6 ends.
#if not quick { pagebreak(weak: true) }
