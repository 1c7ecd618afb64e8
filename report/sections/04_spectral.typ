#import "../lib.typ": *
#let R = results("04_spectral")
#let D = R.display
#let P = R.parameters
#let quick = P.quick
// In the full report every figure and table sits in the flow, after the paragraph that first
// cites it: a float moved to the top or bottom of a page cuts the sentence that runs across that
// page's edge, and the placement of these sections was tuned so that no page is left more than a
// fifth blank. The quick build's text and figures differ, so there they float (auto).
#let flow = if quick { auto } else { none }
#let nbfig = nbfig.with(placement: flow)
// Machine-dependent timings live apart from the deterministic results.json.
#let T = json(figdir + "/04_spectral/timings.json").display
#let L = D.sphere.last()
#let F0 = D.sphere.first()
#let K = D.at_k_max
// A time that may have hit its cap: "> cap s" when the run was stopped.
#let capped(run) = if run.seconds == none [> #run.capped_at s] else [#run.seconds s]
// eigs' CPU time over ours: "10.5 times", or "at least 2.03 times" for a capped run.
#let times(run) = if run.ratio == none [at least #run.ratio_lower_bound times] else [#run.ratio times]
#let RG = D.ringing
// The first k at which the one-sided Hausdorff distance of the projection rises (it need not fall).
#let HI = range(R.results.curve.len() - 1).find(i =>
  R.results.curve.at(i + 1).hausdorff_M > R.results.curve.at(i).hausdorff_M)

= Modal analysis <sec-spectral>

== Method

The eigenpairs of the generalized problem
$ S phi = lambda M phi, quad S = -C, $ <eq-gep>
with $C$ the cotangent matrix of @eq-cot and $M$ the lumped mass of mixed Voronoi areas
@meyer2003, are the "manifold harmonics" of
the mesh @vallet2008: $S$ is symmetric positive semi-definite, so the $lambda_i$ are real and
$>= 0$ (one zero per connected component, with a constant eigenvector), and the eigenvectors can
be chosen $M$-orthonormal, $Phi^top M Phi = I$. They are the discrete counterparts of the
eigenfunctions of $-Delta$, orthonormal in $L^2$ of the surface, and $M$ is that inner product.
The best approximation of the coordinates $X$ in the span of the first $k$ of them, in the norm
$norm(x)_M^2 = x^top M x$, is therefore the $M$-orthogonal projection
$ X_k = Phi_k Phi_k^top M X, $ <eq-proj>
whose error can only decrease as $k$ grows and vanishes at $k = n$. A filter with gain
$g(lambda)$ is $sum_i g(lambda_i) phi_i phi_i^top M X$; the projection is the hard cut-off,
$g = 1$ on the first $k$ modes by index and 0 on the rest (where $lambda_(k-1) = lambda_k$, a
multiplet split by the cut, which partners are kept depends on the basis the solver returned
within it; $[lambda < lambda_k]$ would keep them all or none), and the heat kernel $g = e^(-t lambda)$ ($t$ a time in length²) is its smooth
counterpart. For a closed surface of area $A$, Weyl's law @weyl1911 predicts $lambda_k approx
4 pi k slash A$.

== Implementation <sec-spectral-impl>

`meshlap.spectral.eigenbasis` computes the $k$ smallest pairs of @eq-gep by spectrum slicing
@grimes1994. The interval $[0, lambda_k]$ is cut into bands of at most 40 eigenvalues (fewer for
small $k$, so that each worker gets at least three bands), placed with Weyl's law. Each shift $sigma$ is factored once,
$P(S - sigma M)P^top = L D L^top$, by QDLDL (the factor of the OSQP solver): $P$ is a fill-reducing
ordering computed once for the pattern of $S$, and there is no pivoting, so $L$ is unit lower
triangular and $D$ diagonal. That one factor both counts and solves. It counts: where it exists it
is a congruence, so by Sylvester's law of inertia the number of negative entries of $D$ equals the
number of eigenvalues below $sigma$, independently of any eigensolver. And it drives a shift-invert ARPACK call
@lehoucq1998 on the symmetric $M^(1 slash 2)(S - sigma M)^(-1) M^(1 slash 2)$ (for the first band
$sigma$ slightly below $0$, never $0$, where $S$ is singular), asking for the band's count plus a
margin; between two shifts the eigenvalues found must equal the difference of the two counts. A
residual check cannot see an eigenvalue that was skipped; the count can.

*Why an unpivoted count is exact, and how that is checked.* For an indefinite $S - sigma M$ an
$L D L^top$ factor without pivoting need not exist (a zero pivot), and nothing bounds its
round-off beforehand (a tiny pivot makes $L$ large). The computed $L, D$ are the exact factors
of $S - sigma M + E$. Along $S - sigma M + t E$, $t$ from 1 to 0, Weyl's inequality keeps every
eigenvalue within $norm(E)_2 <= norm(E)_F$ of its value at $t = 1$, so the count is that of
$S - sigma M$ whenever $norm(E)_F < tilde(delta)$, the smallest $|$eigenvalue$|$ of the
factored matrix $S - sigma M + E$ (a standard eigenvalue of that matrix, not a distance
$|lambda_i - sigma|$ of the pencil). This is an a-posteriori check, and the notebook makes it at
the #D.inertia_summary.shifts shifts that `eigenbasis` itself factors for $k =$ #D.checks.k
(`slicing.planned_shifts`, which places them exactly as the solver does; a band added later,
where a count disagrees, is not covered). $norm(E)_F$ is evaluated from the factor (at most
#D.inertia_summary.error_max), plus a bound on the rounding of that evaluation
($c u norm(|L||D||L^top| + |S - sigma M|)_F$, with $u$ the unit round-off and $c$ the longest
inner product of the product $L D L^top$ plus 2; at most #D.inertia_summary.rounding_max, so it
dominates), and $tilde(delta)$ comes from a Lanczos run on the inverse with the same factor
(`slicing.count_certificate`), not from the computed spectrum, which a skipped eigenvalue would
inflate. That makes $tilde(delta)$ an estimate, not a bound: a Ritz value of the inverse lies
inside its spectrum, so $1 slash theta$ can only overestimate the smallest $|$eigenvalue$|$, the
unsafe side, and the run stops at a relative accuracy of $10^(-6)$; the margin below is what
makes the check convincing, not a proof. Per shift, $tilde(delta)$ exceeds the bound on
$norm(E)_F$ by a factor of at least #D.inertia_summary.safety_min (median
#D.inertia_summary.safety_median); the smallest factor is at the shift
$#D.inertia_summary.worst_shift_over_lambda_k lambda_k$, where the rounding bound is largest
($tilde(delta) =$ #D.inertia_summary.worst_gap against #D.inertia_summary.worst_error_bound), and
the smallest $tilde(delta)$, #D.inertia_summary.gap_min, is that of the shift
$sigma = #D.inertia_summary.gap_min_shift_over_lambda_k lambda_k$#if D.inertia_summary.gap_min_is_first == "true" [,
the first, placed by design just below $lambda_0 = 0$]. Below
$lambda_k$ every count equals the number of eigenvalues found. Where the
factor breaks down the code does not trust it: a zero or non-finite pivot moves the shift by a
relative $10^(-9)$ (up to eight times, then raises), and a count that disagrees with the
eigenvalues the bands find between two shifts adds a band there and checks again, raising after
a bounded number of rounds. An edge that lands on an eigenvalue — inside a
multiplet, where a merge by value would lose partners — is moved to the widest gap covered by
both neighbouring bands and counted again; a test forces edges through the multiplets of a
sphere and recovers all of them. Bands are independent and run in one process per core (two here). Every call then
checks its own answer. $norm(Phi^top M Phi - I)_max$ must be below the tolerance $10^(-10)$. So
must the relative residual $rho = norm(S phi - lambda M phi) slash (norm(M phi) max(lambda, 4 pi
slash A))$, except that a pair whose $rho$ is above it passes when $rho$ is under the rounding
floor of evaluating it, $sqrt(r) u norm(|S||phi| + |lambda| M |phi|) slash (norm(M phi)
max(|lambda|, 4 pi slash A))$ ($r$ the most entries in a row of $S$;
`spectral.residual_floor`): on meshes with needle-shaped triangles, whose large cotangent
weights make $|S|$ large, that floor can itself exceed the tolerance (@sec-degenerate). Otherwise
it raises with both numbers. On this section's mesh the floor is #D.checks.floor_median at the median pair
and at most #D.checks.floor_max, #D.checks.tol_over_floor times under the tolerance, so the
tolerance alone decides. $rho$ is measured in Euclidean norms; the
bound it gives on an eigenvalue's error is $norm(r)_(M^(-1)) slash norm(phi)_M$ (Krylov–Weinstein
for $M^(-1 slash 2) S M^(-1 slash 2)$), up to $sqrt(kappa(M))$ times larger; relative to the same
scale it is at most #D.checks.m_inverse_residual here. A dense generalized solver is used instead where a measured cost model says one dense solve is
cheaper: on small meshes, and on medium ones when $k$ is a large share of $n$. An opt-in cache
lets section 7 reuse the basis; its key is the mesh's sha256, $k$, the mass, the tolerance and
the format's version, with the operator added for the intrinsic one (whose mollification is the
library's fixed default, not a parameter of `eigenbasis`), and a hit is spot-checked by residuals
before it is used. Timings here are of uncached runs. The hierarchical subspace iteration of
@nasikun2022 is a faster alternative for very large $k$ that we did not implement.

== Experiments

*The basis and its check.* On #R.meshes.keys().first() (#D.checks.vertices vertices) the
#D.checks.k smallest pairs have a largest relative residual of #D.checks.residual and
$norm(Phi^top M Phi - I)_max =$ #(D.checks.orthogonality)\; $lambda_0 =$ #D.checks.lambda_0 with a
constant $phi_0$. @fig-spectrum compares the spectrum with Weyl's law: over the upper half of the
computed range $lambda_i slash (4 pi i slash A)$ averages #D.weyl.ratio_tail_mean. The law is
asymptotic: it fixes the growth rate from the area alone, while the lowest modes depend on the
shape. Here the ratio is smallest, #D.weyl.ratio_min, at $i =$ #D.weyl.ratio_min_index, and from
$i =$ #D.weyl.settled_from on it stays #span(D.weyl.settled_min, D.weyl.settled_max).

#nbfig("04_spectral", "spectrum.png",
  [Left: the #D.checks.k smallest eigenvalues against Weyl's law $4 pi i slash A$. Right: their
  ratio, on a logarithmic index axis.], width: 90%, label: <fig-spectrum>)

*The sphere.* On the unit sphere the eigenvalues of $-Delta$ are $l(l+1)$ with multiplicity
$2l + 1$. On icospheres the computed values fall into these groups (@tab-sphere-spectrum), as counts:
the number of eigenvalues below the middle of each gap, counted by inertia, is $(l+1)^2$ at every
level, while within a group the values split (by up to #F0.degrees.at(3).spread relative for $l =
3$ at #F0.vertices vertices); and the largest relative error of a degree falls under refinement; for $l = 4$ from
#F0.degrees.at(4).max_rel_error at #F0.vertices vertices to #L.degrees.at(4).max_rel_error at
#L.vertices.

#figure(
  tbl((auto, auto, auto, ..D.sphere.map(_ => auto)),
    ([$l$], [$l(l+1)$], [in group], ..D.sphere.map(r => [error, #r.vertices v.])),
    ..range(5).map(l => (D.sphere.first().degrees.at(l).l, D.sphere.first().degrees.at(l).exact,
      D.sphere.first().degrees.at(l).multiplicity,
      ..D.sphere.map(r => r.degrees.at(l).max_rel_error))).flatten()),
  caption: [Icospheres of radius 1: for each degree $l$ the number of computed eigenvalues in
  its group (the exact multiplicity is $2l + 1$) and their largest relative error $max |lambda - l(l+1)| slash l(l+1)$ (absolute
  for $l = 0$), at each resolution.],
) <tab-sphere-spectrum>

*Reconstruction.* @fig-recon shows $X_k$ of @eq-proj for $k in {#D.recon_ks.join(", ")}$, and
below it the original's sum $sum_(i < k) (x^top phi_i) phi_i$, which leaves out $M$.
@fig-error measures both (@sec-spectral-differs explains the difference): with $M$ the RMS vertex
distance falls from #D.curve.first().rms_M (at $k = 1$) to #K.rms_M of the bounding-box diagonal
at $k =$ #K.k (@fig-error, left), and the one-sided Hausdorff distance to #(K.hausdorff_M). The
$M$-norm error $norm(X - X_k)_M$, which a projection must decrease, decreases at every $k$ (the
notebook asserts it; it is not plotted: it differs from the RMS distance by at most
#D.m_norm_vs_rms_max relative here)#if D.rms_monotone == "true" [, and the RMS distance grows at no $k$ either] else [\;
the RMS distance, which weighs every vertex alike, need not fall at every $k$ and does not
here]; the one-sided
Hausdorff distance, which the projection does not minimise, need not#if HI != none [: it rises
from #D.curve.at(HI).hausdorff_M at $k =$ #D.curve.at(HI).k to #D.curve.at(HI + 1).hausdorff_M
at $k =$ #D.curve.at(HI + 1).k].

#nbfig("04_spectral", "reconstructions.png",
  [Top row: $X_k = Phi_k Phi_k^top M X$. Bottom row: the original's $sum_(i<k) (x^top phi_i)
  phi_i$ without $M$ (the renderer frames each mesh, hiding its global scale). The notebook
  also shows $X_k$ from behind.], width: calc.min(100%, D.recon_ks.len() * 12.5%),
  label: <fig-recon>)

#nbfig("04_spectral", "error_vs_k.png",
  [Reconstruction error against $k$, over the bounding-box diagonal: RMS vertex distance (left)
  and one-sided Hausdorff distance from the original vertices (right), for the $M$-orthogonal
  projection and for the sum without $M$, raw and after the best uniform scale about the
  centroid.], width: 90%, label: <fig-error>)

*Cut-off against heat kernel.* Applied to the indicator of the upper half of the mesh (a step),
the hard cut-off at $k =$ #RG.k rings: the filtered step overshoots 1 by #RG.hard_overshoot and
undershoots 0 by #RG.hard_undershoot (Gibbs). The largest overshoot sits
#RG.hard_overshoot_from_edge $macron(h)$ from the step's edge, and 1 % of the upper half
overshoots by more than #RG.hard_overshoot_p99\; it is larger than the 1-D Gibbs overshoot of a unit jump,
#RG.gibbs_1d, since the modes of a surface are not a Fourier series. The heat kernel, with its time $t$ chosen so that it
removes the same share of the step's $M$-norm as the cut-off (a share of #RG.removed, at $t
lambda_k =$ #RG.t_lambda_k), overshoots by #RG.heat_overshoot and undershoots by
#RG.heat_undershoot. The values outside $[0, 1]$ cover
#RG.hard_beyond_share of the area for the cut-off; for the heat kernel they cover
#RG.heat_beyond_share, by at most #RG.heat_overshoot. That small remainder comes from the
truncation: the heat kernel is
summed over the #D.checks.k computed modes only, where the last has weight $e^(-t lambda_1000) =$
#RG.last_weight ($t lambda_1000 =$ #RG.t_lambda_max), and with fewer modes it rings more
(it overshoots by #RG.truncated.map(r => [#r.overshoot from #r.modes modes]).join(" and ")).
The cut-off's ringing is of another order, so the comparison does not depend on the truncation.
The two filters are matched on the step, not on the coordinates: applied to the coordinates the
heat kernel moves the surface further (RMS offset along the normals #RG.heat_offset_rms
$macron(h)$, the cut-off's #RG.hard_offset_rms). There the cut-off's ringing shows as bands of
alternating offset along the limbs: the reconstruction lies outside the input over
#RG.hard_outward_share of the area, the heat kernel's, which mostly shrinks the mesh, over
#RG.heat_outward_share (a share that a filter which only shrinks would bring to 0, so it shows
where the cut-off's offset changes sign, not which filter is closer; @fig-ringing shows both
filters on the step and on the coordinates).

*Eigenvectors.* @fig-modes shows eigenvectors #D.modes.join(", ") (index 0 is the constant).
The low ones are smooth, global modes along the mesh's long axes and protrusions. The number of
nodal domains (connected regions where $phi_i$ keeps one sign, counted on the mesh's edges) is
#D.modes.map(j => D.nodal_domains.at(str(j))).join(", ") for these. Courant's theorem bounds the
count of the $i$-th eigenfunction of $-Delta$ by $i + 1$; it does not carry over as a theorem to
a discrete operator with negative weights, but it holds here#if D.nodal_at_bound.len() > 0 [
(#D.nodal_at_bound.map(j => [$phi_#j$]).join(" and ") reach it)]: only $phi_#D.modes.last()$ is
far below it. By then the oscillation is on the scale of the mesh's limbs, which it rings along.

#figure(
  placement: flow,
  grid(columns: 2, gutter: 6pt,
    image(figdir + "/04_spectral/ringing_step.png"),
    image(figdir + "/04_spectral/ringing_shape.png")),
  caption: [Hard cut-off against heat kernel at equal removal of the step's $M$-norm.
  Left: the filtered step's excursion out of $[0, 1]$, $max(f - 1, -f, 0)$, on one sequential
  scale (palest: no ringing). Right: the coordinates filtered the same way, coloured by their
  offset from the input along its normals, in units of $macron(h)$, on a diverging scale
  symmetric about 0 (red: outward).
  #text(fill: luma(90))[(Made by `notebooks/04_spectral.py`.)]],
) <fig-ringing>

#nbfig("04_spectral", "eigenvectors.png",
  [Eigenvectors $phi_i$ ($M$-normalised, units 1/length): the low ones from the front on one
  diverging colour map (red–blue, "RdBu", linear), symmetric about 0; $phi_10$ and $phi_100$
  from the front and from behind as their sign only (red: positive, blue: negative), so that each
  nodal domain is one patch of one colour (the notebook turns every one).],
  label: <fig-modes>)

== Where this differs from the original <sec-spectral-differs>

*Cost.* The coursework called `eigs(D, k = k, which = 'SM', ncv = k*2+1)` with $k = 1000$ on
$D = M^(-1/2) C M^(-1/2)$ (its appendix, section 4): a non-symmetric Arnoldi solver on a symmetric
matrix, converging to the smallest eigenvalues without shift-invert. We ran it here in child
processes on one BLAS thread each, beside the notebook's other cells, stopped after a cap on their
own CPU time, on the same #T.vertices vertices, and compare CPU seconds with CPU seconds:
`eigenbasis`'s summed over its #T.workers processes (1-minute load #T.cpu_load_1min at the end of
the run, so wall times say little; every time in this section is CPU time, read from the
notebook's `timings.json` beside its results, machine-dependent, so kept apart from the
deterministic `results.json` and different on every run; `make report` times this basis first,
alone, at load #T.eigenbasis_load_1min, and the smaller runs below on one BLAS thread per
process, as `eigs`). At $k =$ #T.k `eigs`
#if T.sm_at_k.seconds == none [ran for #capped(T.sm_at_k) without finishing] else [took #T.sm_at_k.seconds s]
against #T.eigenbasis_cpu_s s for `eigenbasis`, checked and
complete: #times(T.sm_at_k), which is all the cap can show. At $k =$ #T.small_k it
#if T.sm_small.seconds == none [ran for #capped(T.sm_small) without finishing] else [took #T.sm_small.seconds s]
against #T.eigenbasis_small_cpu_s s: #times(T.sm_small). On the smaller
#T.finish.vertices\-vertex #T.finish.mesh it finishes:
#T.finish.runs.map(r => [at $k = #r.k$ in #capped(r.sm) against #r.eigenbasis_cpu_s s (#times(r))]).join(" and ").
`bench/spectral.py` compares `eigenbasis` with libigl's and SciPy's shift-invert solvers.

*Reconstruction without $M$.* The coursework's eigenvectors were $M$-orthonormal ($phi =
M^(-1/2) alpha$, its Eq. 26), but its reconstruction $sum_i (x^top phi_i) phi_i = Phi_k Phi_k^top X$ leaves
out $M$. That is not a projection: here $Phi^top Phi$ has diagonal entries from #D.gram.diag_min
to #D.gram.diag_max (about the mean inverse vertex area, #D.gram.mean_inverse_mass) and
normalised off-diagonal entries up to #(D.gram.coherence)\; $norm(Phi^top Phi - I)_2 =$
#D.gram.norm2. As $k -> n$ the sum tends to $M^(-1) X$, every vertex scaled by its inverse
area. Even after the best uniform scale its RMS error is smallest at $k =$ #D.best_plain_k and
grows to #K.rms_plain_scaled at $k =$ #(K.k)\; without the scale it is #(K.rms_plain). The
coursework saw its reconstructions get worse as $k$ grew ("as k increases, the accuracy of the
reconstructed model improves at first, but then the model becomes more and more distorted", §4.3)
and gave two reasons: "the noise is mainly present in the high-frequency information" and "the
area estimation in constructing the matrix M is not accurate enough". Neither explains it. Our
construction differs from the original's in its areas (its mass is $2 A_i$ with barycentric
$A_i$, `vetrices_ares / 3 * 2` in its appendix, against its $C$ without the ½; ours are mixed
Voronoi areas), but used as the projection @eq-proj it gives an $M$-norm error that decreases
at every $k$ (asserted by the notebook#if D.rms_monotone == "true" [; the RMS distance of
@fig-error, left, does not grow either]),
and so would the original's areas: for any positive diagonal $M$ the
$M$-orthogonal projection's $M$-norm error cannot grow with $k$. The missing $M$ does.
