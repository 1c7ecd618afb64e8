#import "../lib.typ": *
// Every section's answer, from its own results: the numbers are those the sections print.
#let D1 = results("01_uniform").display
#let D2 = results("02_fundamental_forms").display
#let D3 = results("03_cotan").display
#let D4 = results("04_spectral").display
#let R5 = results("05_explicit")
#let D5 = R5.display
#let R6 = results("06_implicit")
#let D6 = R6.display
#let R7 = results("07_denoising")
#let D7 = R7.display
#let N7 = R7.results
#let D8 = results("08_degenerate").display
#let S3 = D3.sphere.last()
#let K4 = D4.at_k_max
#let C5 = D5.meshes_info.at(0)
#let y6 = str(R6.parameters.gain_points.at(0))
#let G6 = D6.gains_at
#let L7 = N7.labels
#let meshes7 = N7.table.map(r => r.mesh).dedup()
#let creased7 = meshes7.filter(m => N7.meshes.at(m).sharp_faces > 0)
#let smooth7 = meshes7.filter(m => N7.meshes.at(m).sharp_faces == 0)
#let grid8 = D8.meshes.find(r => r.name == "collapsed grid")
#let book8 = D8.meshes.find(r => r.name == "book")

= Conclusion <sec-conclusion>

Each section asked one question of the two operators. The answers, each as wide as the meshes
and seeds it was measured on:

*What does the uniform Laplacian measure?* (@sec-uniform) The sampling as much as the shape. On
a UV sphere, whose mean curvature is constant, $1/2 norm(L_u x)$ varies with a coefficient of
variation of #D1.uv_sphere.cv_uniform (the cotangent estimate: #D1.uv_sphere.cv_cotan), and on
the course meshes the median share of $L_u x$ that lies in the tangent plane is
#span(D1.sampling_summary.tangential_min, D1.sampling_summary.tangential_max): a smoothing
direction, not a curvature. The angle defect satisfies Gauss–Bonnet on every mesh, which checks
its bookkeeping, not its accuracy.

*What is the normal curvature of the ellipsoid at $(a, 0, 0)$?* (@sec-forms) Euler's
$kappa_n = k_1 cos^2 phi + k_2 sin^2 phi$ with $k_1 = a slash b^2$, $k_2 = a slash c^2$, from
the two fundamental forms (the two agree to #D2.normal_curvature.max_abs_euler_residual); the
original's appendix, whose $e$ is "$a/(b c)$", is off by the factor $1 slash (b c)$ = #D2.normal_curvature.original_factor.

*Does the cotangent operator give the mean curvature?* (@sec-cotan) With Voronoi areas, yes: on
the icosphere of #S3.vertices vertices its largest relative error in $H$ is
#S3.voronoi.H_max_rel, against #S3.barycentric.H_max_rel with the barycentric areas the
original used ("I used the Barycentric cells method", its §1.2).

*What do the eigenvectors give?* (@sec-spectral) A basis in which the $M$-orthogonal projection
of a shape improves with every $k$ (RMS error #K4.rms_M at $k = #K4.k$); the original's
reconstruction (its §4) leaves $M$ out, which is not a projection, and its error grows to #K4.rms_plain.

*When does explicit smoothing blow up?* (@sec-explicit) Exactly when $lambda$ exceeds the limit
$lambda_s = 2 slash mu_max$, predicted before running and confirmed at the predicted rate.
$lambda_s$ is a length² set by the worst triangle: #C5.stable_over_h2 $macron(h)^2$ on
#C5.short, against #D5.equilateral.stable_over_h2 $h^2$ on an equilateral grid.

*What does implicit smoothing buy?* (@sec-implicit) Stability at any $lambda$, not freedom from
choosing it; at equal diffusion time it damps every mode _less_ than explicit steps (at
$lambda_s mu = #y6$: gain #G6.at("implicit, 1 step").at(y6) for one implicit step,
#G6.explicit.at(y6) for the explicit steps), and its volume rescaling neither causes nor
removes the rounding of features.

#let H7 = D7.headline
#let HN7 = N7.headline
*Does Laplacian smoothing denoise?* (@sec-denoise) On #meshes7.len() procedural meshes of
#upto(calc.min(..meshes7.map(m => N7.meshes.at(m).vertices)), calc.max(..meshes7.map(m => N7.meshes.at(m).vertices))) vertices and #N7.held_out.len() held-out
seeds. #if smooth7.len() > 0 [On the one smooth mesh, a coarse, regularly sampled
#names(smooth7), best as Taubin's filter, which has the lowest mean error of the
#N7.methods.len() methods #let T7 = HN7.meshes.at(smooth7.first())
#if T7.taubin_not_best.len() == 0 [in both metrics at every level] else [in
#(T7.taubin_best_surface + T7.taubin_best_normal) of the #(2 * T7.rows) row–metric pairs, no
other clearly better in the rest], its range clear of every other's in
normal error in #H7.meshes.at(smooth7.first()).taubin_clear_normal of the
#H7.meshes.at(smooth7.first()).rows rows and in surface RMS in
#H7.meshes.at(smooth7.first()).taubin_clear_surface. ]#if creased7.contains("box") [On the box
a normal filter has the lowest mean normal error over all faces at every level (clearly in
#H7.meshes.box.normal_filter_clear of the #H7.meshes.box.rows rows)#if HN7.meshes.box.sharp_smoother_best.len() > 0 [, but over the crease faces a smoother is ahead in
#HN7.meshes.box.sharp_smoother_best.len() rows (#names(H7.meshes.box.sharp_smoother_best.map(x => [#x.method, #x.direction #x.level$macron(l)$])))] else [, and over the crease faces too]. ]At $sigma >= 0.5 macron(l)$ on the #names(creased7.map(m => m.replace("-", " "))),
guided filtering's mean normal error is #H7.guided_over_bilateral.min to
#H7.guided_over_bilateral.max times bilateral filtering's, the ranges apart in
#H7.guided_bilateral_clear of #H7.guided_bilateral.len() rows; on the box
#H7.meshes.box.guided_at_iteration_bound and #H7.meshes.box.bilateral_at_iteration_bound of the
two filters' #H7.meshes.box.oracles optima each are at the bound of their normal iterations. #if N7.original != none [The
original's $lambda$ on the bunny comes within a few per cent of the oracle's surface RMS at
$alpha = #D7.original.rows.at(1).alpha$ and #D7.original.rows.at(2).alpha, and over-smooths at
$alpha = #D7.original.rows.first().alpha$.] #if N7.targets_met.len() > 0 [The blind defaults are within 1.25 times of the oracle in both metrics at every level from $0.3$ to $0.7 macron(l)$ for #names(N7.targets_met)#if N7.targets_missed.len() > 0 [, not for #names(N7.targets_missed)] (@tab-denoise-blind)] else [No method's blind defaults are within 1.25 times of its oracle in both metrics at every level from $0.3$ to $0.7 macron(l)$ (@tab-denoise-blind counts the rows each meets)]\; the rule covers the noise levels it was fitted at,
#N7.calibration.levels.first() to #N7.calibration.levels.last() $macron(l)$#if N7.blind_worst_lowest.len() > 0 [, and its worst misses
(for #names(N7.blind_worst_lowest)) sit at the lowest of them].

*When does the cotangent Laplacian fail?* (@sec-degenerate) On caps and needles.
#if grid8 != none [On the collapsed grid #grid8.cotan.negative_percent % of the cotangent
weights are negative; the intrinsic Delaunay operator has no negative weight and allows a
stable step #grid8.stable_ratio times larger. It has costs too: on the flat degenerate meshes
its mean curvature is off (largest error #grid8.intrinsic.H_error_max on the collapsed grid,
against the cotangent operator's #grid8.cotan.H_error_max)#if book8 != none [, and on the book
its eigenbasis finds #book8.intrinsic.eigen_agree of the first #D8.settings.k reference
eigenvalues against #book8.cotan.eigen_agree for the cotangent one].] What we measured of the
course meshes changes little: the first #D8.sections.spectral.k eigenvalues of
#D8.sections.spectral.mesh by at most #D8.sections.spectral.max_rel_diff, the stable steps of
section 5 by a factor #span(D8.sections.explicit.ratio_min, D8.sections.explicit.ratio_max), and
the blind vertex RMS of three smoothers on #D8.sections.denoising.mesh by a factor
#span(D8.sections.denoising.ratio_min, D8.sections.denoising.ratio_max)\; section 7's study
itself was not rerun with the intrinsic operator.
