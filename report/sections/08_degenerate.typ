#import "../lib.typ": *
#let R = results("08_degenerate")
#let D = R.display
#let S = D.settings
#let X = D.sections
#let rows = R.results.meshes
#let drows = D.meshes
#let dby(name) = drows.find(r => r.name == name)
#let rby(name) = rows.find(r => r.name == name)
#let G = dby("collapsed grid")
#let N = dby("needle sphere")
#let B = dby("book")
#let run(name, op, at) = D.explicit.find(r => r.name == name and r.operator == op and r.step_of == at)
#let course = rows.filter(r => r.cotan.at("H_error_max", default: none) == none)
#let fails = rows.filter(r => not r.cotan.eigen_check and r.intrinsic.eigen_check)
#let worst-mp = rows.sorted(key: r => r.cotan.max_principle).last()
#let implicit-text(d) = if d.implicit_failed != none [none (it stops at step #d.implicit_failed)] else [#d.implicit_inverted]

= When the cotangent Laplacian fails: degenerate meshes <sec-degenerate>

CAD meshes and meshes made by other programs carry bad triangles, and so do the course's
fandisk and cow (@tab-degenerate): "caps", with an angle near 180°, whose cotangent is large and negative;
needles, with an angle near 0; and edges shared by three or more faces. The cotangent weight of an edge, $C_(i j) = 1/2 (cot
alpha_(i j) + cot beta_(i j))$, is then negative or huge, and what sections 4–6 rely on fails:
the discrete maximum principle (harmonic interpolation can leave the range of its data
@wardetzky2007), the accuracy to which an eigenbasis can be checked, and a usable explicit
step, since the worst
triangle sets $lambda_s$. This section measures that failure and the field's answer, the
intrinsic Delaunay Laplacian.

== The intrinsic Delaunay operator

Bobenko and Springborn @bobenko2007 keep the surface and change only its triangulation: an edge
whose opposite angles sum to more than $pi$ is flipped _intrinsically_ — the new edge is the
geodesic across the two triangles, its length computed from the five others, the vertices do not
move — until every edge is Delaunay. The cotangent Laplacian of that triangulation has no
negative weight, and it depends only on the polyhedral surface and its vertices, not on which
edges triangulate it;
@fisher2007 give the flip algorithm. Sharp and Crane @sharp2020 make it work on any triangle
soup: every edge length is increased by the same $delta$, the smallest that leaves every
triangle a margin of $#S.mollify macron(h)$ in its triangle inequality ($delta = 0$ where no
triangle comes that close to violating it: a needle need not), and the flips run on the _tufted cover_, every face taken
twice (one copy per orientation) and glued around each edge in the order the faces lie about it
— a surface without boundary on the same vertices whose edges are all manifold (its vertices
need not be), whatever the input's edges, vertices or orientation.

`operators.laplace_beltrami(V, F, operator="intrinsic")` returns that operator in the
conventions of the cotangent path: $C$ negative semi-definite with rows summing to zero (the
cover's Laplacian halved, each face being there twice; robust-laplacian returns $-C$), and $M$
the mixed Voronoi areas @meyer2003 of the _intrinsic_ triangles, computed from their edge
lengths (`mass="barycentric"`: a third of each, robust-laplacian's mass). On a mesh that is
already Delaunay — including the boundary, where the cover glues a triangle to its mirror image,
so the angle opposite a boundary edge must not exceed 90° — nothing flips and both matrices
equal the cotangent path's to rounding (`tests/test_intrinsic.py`). Our flips run in rounds of
independent flips on flat arrays (`meshlap.intrinsic`); with Sharp and Crane's mollification and
flip tolerance ($#S.flip_tolerance$) the operator differs from their `robust_laplacian` by at
most #D.robust_laplacian_diff_max of its largest entry on the meshes below, and
`bench/operators.py` times both up to a million faces. The option reaches every place an
operator is built: `curvature`, `spectral.eigenbasis`, `smoothing.*` and `stable_step`,
`denoise.*` and the command line's `--operator`; a refreshed flow flips again from the current
positions at every step, a fixed one once.

== Degenerate meshes, made on purpose

Three procedural meshes have a known truth (`meshlap.degenerate`). The _collapsed grid_ is a
jittered flat unit square of #G.vertices vertices in which #S.share of the triangles are
collapsed onto an edge, so thin that their height is #S.cap_height of their base: $H = 0$, and
the Neumann eigenvalues are $pi^2 (i^2 + j^2)$. The _needle sphere_ is a unit icosphere of
#N.vertices vertices with #S.share of its triangles made needles (a short edge at #S.needle_ratio
of its length): $H = 1$, eigenvalues $l(l + 1)$. The _book_ glues #S.book_pages collapsed grids
along one edge, so that every spine edge has #S.book_pages faces.#if course.len() > 0 [ Beside
them, the course meshes with the worst triangles (largest angle
#course.map(r => [#dby(r.name).max_angle° on #r.short]).join(", ")).] @tab-degenerate gives, for
both operators, the negative weights, the maximum-principle violation of harmonic interpolation
(half the vertices fixed at a random 0 or 1, `quality.maximum_principle_violation`: the largest
excursion of the interpolant outside $[0, 1]$), the stable step and the eigenbasis.

#figure(
  tbl((auto, auto, auto, auto, auto, auto, auto, auto),
    ([mesh], [flips], [negative\ weights], [max. principle\ violation], [$lambda_s slash macron(h)^2$\ cotan],
     [$lambda_s slash macron(h)^2$\ intrinsic], [eigenbasis\ cotan], [eigenbasis\ intrinsic]),
    ..rows.map(r => {
      let d = dby(r.name)
      let eig(op) = if not r.at(op).eigen_check [fails] else if r.at(op).eigen_agree == none [—] else [#d.at(op).eigen_agree / #S.k]
      (r.short, d.flips, [#d.cotan.negative (#d.cotan.negative_percent %)], d.cotan.max_principle,
       d.cotan.stable_over_h2, d.intrinsic.stable_over_h2, eig("cotan"), eig("intrinsic"))
    }).flatten()),
  caption: [The two operators on the degenerate meshes. Negative weights and the violation are
  the cotangent operator's: the intrinsic one has #rows.map(r => r.intrinsic.negative).sum() negative weights
  in all and a violation of at most #D.meshes.map(r => r.intrinsic.max_principle).sorted().last(). Eigenbasis: how many of the first
  #S.k eigenvalues agree within #S.agree_percent % with the reference (exact for the grid and the
  sphere; for the book, a clean book twice as fine, on which the two operators coincide), "—"
  where there is no reference independent of the operator (the course meshes)#if rows.any(r => not r.cotan.eigen_check or not r.intrinsic.eigen_check) [, or "fails" when
  the result failed its own check] else [; every result passed its own check]. The violation is the largest over #S.dirichlet_draws random
  draws of the data.],
) <tab-degenerate>

*Weights and the maximum principle.* The cotangent operator has negative weights on every mesh,
#G.cotan.negative_percent % of all edges on the collapsed grid, down to #G.cotan.most_negative\; harmonic
interpolation then overshoots its data by up to #dby(worst-mp.name).cotan.max_principle of their range
(on the #(worst-mp.short)\; #G.cotan.max_principle on the collapsed grid). The intrinsic operator
has none on any mesh, non-manifold book included, and keeps the maximum principle exactly.

*The stable step.* On every mesh with caps and obtuse fans the intrinsic $lambda_s$ is larger:
#rows.filter(r => r.name != "needle sphere").map(r => [#dby(r.name).stable_ratio times on the #r.short]).join(", ").
On the collapsed grid the caps' weights, of order $1 slash$height, leave the cotangent
$lambda_s$ at #G.cotan.stable_over_h2 $macron(h)^2$. The flips do most of this: the flipped cover
without mollification gives #G.flipped_only.stable_ratio times the cotangent step on the grid
(of the full operator's #G.stable_ratio) and #B.flipped_only.stable_ratio on the book; the
mollified cover without flips alone gives #G.mollified_only.stable_ratio and
#B.mollified_only.stable_ratio, with #G.mollified_only.negative and #B.mollified_only.negative
negative weights left. Needles are what flips cannot cure: the two vertices of a
short edge stay #S.needle_ratio of an edge apart, Delaunay or not: on the clean needle sphere the
ratio is #N.stable_ratio, and with noise (as below for the grid) the intrinsic step is the
smaller, #N.noisy_stable_over_h2.intrinsic $macron(h)^2$ against the cotangent
#N.noisy_stable_over_h2.cotan $macron(h)^2$. @fig-degenerate-summary shows the weights and steps per mesh, and
@fig-degenerate-explicit what the steps mean on the collapsed grid with normal noise of
#S.noise_sigma $macron(h)$. The noise lifts each cap's apex out of the plane, so the noisy grid's
cotangent $lambda_s$ is #G.noisy_stable_over_h2.cotan $macron(h)^2$, far above the clean grid's,
and the intrinsic one #G.noisy_stable_over_h2.intrinsic $macron(h)^2$. #S.explicit_iterations
explicit steps at #S.explicit_fraction of each operator's $lambda_s$ of the noisy grid leave its
RMS height above the plane (the area-weighted norm of $z$, its truth being $z = 0$; unlike the
mean dihedral angle, blind to the caps standing on edge) at #run("collapsed grid", "cotan", "cotan").height_ratio
of the noisy input's with the cotangent operator and at #run("collapsed grid", "intrinsic", "intrinsic").height_ratio
with the intrinsic one, while the cotangent operator at the intrinsic step #let cross = run("collapsed grid", "cotan", "intrinsic")
#if cross.diverged_at != none [diverges: the divergence check stops it at iteration
#cross.diverged_at, a vertex then #cross.largest_move $macron(h)$ away, far beyond the figure's
colour scale] else [moves a vertex by
#cross.largest_move $macron(h)$].

#nbfig("08_degenerate", "summary.png",
  [Per mesh, for the cotangent (orange) and intrinsic (green) operators: the share of negative
  weights ("0": none) and the stable explicit step over $macron(h)^2$ (logarithmic axis); the
  eigenvalue counts are in @tab-degenerate.], label: <fig-degenerate-summary>)

#nbfig("08_degenerate", "explicit.png",
  [The collapsed grid with normal noise of #S.noise_sigma $macron(h)$ after #S.explicit_iterations explicit steps
  of #S.explicit_fraction $lambda_s$ of the noisy grid (fixed operator), coloured by the height over $macron(h)$ on its flat
  positions, seen from above, one #scale-note.linear for all three: the cotangent operator at its
  own step, the cotangent operator at the intrinsic step#if run("collapsed grid", "cotan", "intrinsic").diverged_at != none [ (stopped by the divergence check of
  `smoothing.explicit` at step #run("collapsed grid", "cotan", "intrinsic").diverged_at: its last state)], the intrinsic operator at its step.],
  label: <fig-degenerate-explicit>)

*The eigenbasis.* #if fails.len() > 0 [On #names(fails.map(r => "the " + r.short)) the cotangent
eigenbasis fails its own check (a relative residual above #S.eigen_tol, with caps of height
#S.cap_height), while the intrinsic one passes.] else [Both eigenbases pass their checks here.]
On the collapsed grid the cotangent one passes only because the check allows for rounding:
its caps (of height #S.cap_height) give weights so large against the vertex areas that
evaluating a residual in floating point leaves up to #G.cotan.eigen_floor, and its pairs reach
#G.cotan.eigen_residual, above the tolerance #S.eigen_tol (the intrinsic operator's floor is
#G.intrinsic.eigen_floor, its residual #G.intrinsic.eigen_residual). The cotangent basis finds
#G.cotan.eigen_agree of the first #S.k Neumann eigenvalues of the square within
#S.agree_percent %, the intrinsic one #G.intrinsic.eigen_agree. On the needle sphere the cotangent and
intrinsic bases find #pair(N.cotan.eigen_agree, N.intrinsic.eigen_agree) of its #S.k, on the book
#B.cotan.eigen_agree and #B.intrinsic.eigen_agree. The course meshes get no count: a refined copy
keeps their bad triangles, and no reference there is independent of the operator.

*Mean curvature* where the truth is known: on the needle sphere the largest error of $H$ falls
from #N.cotan.H_error_max to #N.intrinsic.H_error_max and the median from #N.cotan.H_error_median
to #N.intrinsic.H_error_median. On the flat grid and book the cotangent value is already exact
(#G.cotan.H_error_max at most: a flat mesh is reproduced by linear precision, negative weights
or not), and the intrinsic one is not (median #G.intrinsic.H_error_median and largest
#G.intrinsic.H_error_max on the grid, #B.intrinsic.H_error_median and #B.intrinsic.H_error_max on
the book): mollification lengthens every edge by $delta$ = #G.mollify_delta_over_h $macron(h)$,
which changes a cap's angles by far more than its height, and a flip across a boundary edge
connects a vertex to its mirror image in the cover; the intrinsic metric then no longer matches
the embedding that $L x$ measures. The two parts apart, on the grid: the flipped cover without
mollification has a median error of #G.flipped_only.H_error_median and a largest of
#G.flipped_only.H_error_max, the mollified cover without flips #G.mollified_only.H_error_median
and #G.mollified_only.H_error_max: the two effects do not add up (the full operator has
neither's median), and of the two the mollification is the source of the median error.
So the intrinsic operator wins here on its weights, the maximum principle, the stable step where
caps set it and the residual its eigenbasis can be checked to; it loses on the mean curvature of
flat degenerate meshes, on the noisy needle sphere's stable step, and on the book's eigenvalues
(#B.intrinsic.eigen_agree of #S.k against #B.cotan.eigen_agree).

*A refreshed implicit run* (#S.implicit_iterations steps of $lambda = #S.implicit_lam_h2 thin macron(h)^2$,
volume kept), cotangent against intrinsic: #rows.map(r => {
  let c = dby(r.name).cotan
  let i = dby(r.name).intrinsic
  if c.implicit_failed != none and i.implicit_failed != none {
    if c.implicit_failed == i.implicit_failed [on the #r.short both stop at step #c.implicit_failed]
    else [on the #r.short they stop at steps #c.implicit_failed and #i.implicit_failed]
  } else if c.implicit_inverted == "0" and i.implicit_inverted == "0" [on the #r.short no face
    ends inverted with either]
  else [on the #r.short #implicit-text(c) against #implicit-text(i) of the faces end inverted]
}).join(", "). A run stops where the flow pinches faces (`smoothing.implicit` then refuses to go
on). Negative weights are not what decides this flow's fate here: the two operators' runs end
alike or nearly so, and on a flat open mesh every motion of the flow is tangential and starts
at the boundary.

== What changes in sections 4–7

The intrinsic operator changes the first #X.spectral.k eigenvalues of #X.spectral.mesh by at most
#X.spectral.max_rel_diff (relative; #X.spectral.negative negative weights, #X.spectral.flips
flips), the stable step of the smoothing meshes by a factor
#span(X.explicit.ratio_min, X.explicit.ratio_max), the mean displacement of section 6’s refreshed
implicit run on #X.implicit.mesh (#X.implicit.move_cotan $macron(h)$ with the cotangent
operator, #X.implicit.move_intrinsic $macron(h)$ with the intrinsic one, the two results #X.implicit.apart
$macron(h)$ apart on average), and the vertex RMS of blind denoising on #X.denoising.mesh (at $alpha = #X.denoising.alpha$,
#X.denoising.seeds seeds, #names(X.denoising.ratios.keys())) by a factor
#span(X.denoising.ratio_min, X.denoising.ratio_max). That is what was measured: every $lambda$
of section 5 stays on the same side of its stable step, so section 5's findings stand; section
7's ranking, made at the oracles by the surface RMS and the normal error on other meshes, was
not rerun with the intrinsic operator.
