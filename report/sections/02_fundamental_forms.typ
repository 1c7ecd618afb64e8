#import "../lib.typ": *
#let R = results("02_fundamental_forms")
#let D = R.display
#let N = D.normal_curvature

= Fundamental forms of the ellipsoid <sec-forms>

== Derivation

The ellipsoid with semi-axes $a, b, c$ is parametrised by
$ p(u, v) = (a cos u sin v, space b sin u sin v, space c cos v), quad u in [0, 2 pi), space v in [0, pi]. $ <eq-ellipsoid>
We follow the notation of do Carmo @docarmo1976.
Its tangent vectors are
$ x_u = (-a sin u sin v, space b cos u sin v, space 0), quad
  x_v = (a cos u cos v, space b sin u cos v, space -c sin v), $
and the first fundamental form $I = mat(E, F; F, G)$ has
$ E = x_u dot x_u = (a^2 sin^2 u + b^2 cos^2 u) sin^2 v, quad
  F = x_u dot x_v = (b^2 - a^2) sin u cos u sin v cos v, $
$ G = x_v dot x_v = (a^2 cos^2 u + b^2 sin^2 u) cos^2 v + c^2 sin^2 v. $
With $x_u times x_v = -sin v thin (b c cos u sin v, space a c sin u sin v, space a b cos v)$,
a vector pointing _into_ the ellipsoid for $v in (0, pi)$, we take
$bold(n) = (x_u times x_v) slash norm(x_u times x_v)$ as the coursework did: the normal points
towards the centres of curvature, so a surface bending towards it has positive normal curvature
(the outward normal would flip the sign of the second form, not its magnitude). The second fundamental form $I I = mat(e, f; f, g)$,
$e = x_(u u) dot bold(n)$, $f = x_(u v) dot bold(n)$, $g = x_(v v) dot bold(n)$, is then
$ e = (a b c sin^3 v) / norm(x_u times x_v), quad f = 0, quad g = (a b c sin v) / norm(x_u times x_v). $
`meshlap.surfaces.ellipsoid_fundamental_forms` derives all six coefficients with sympy
(differentiation, cross product, simplification) rather than copying them; the notebook prints
them, and the tests compare them with the closed forms above.

*At the point $(a, 0, 0)$*, i.e. $u = 0$, $v = pi slash 2$: $x_u = (0, b, 0)$,
$x_v = (0, 0, -c)$, $norm(x_u times x_v) = b c$, so $E = b^2$, $F = 0$, $G = c^2$ and
$e = g = a$, $f = 0$. For a tangent $t = A x_u + B x_v$ the normal curvature is
$ kappa_n (A, B) = (e A^2 + 2 f A B + g B^2) / (E A^2 + 2 F A B + G B^2)
  = (a (A^2 + B^2)) / (b^2 A^2 + c^2 B^2). $ <eq-kn>
Both forms are diagonal there, so $x_u$ and $x_v$ are the principal directions, with principal
curvatures $k_1 = e slash E = a slash b^2$ and $k_2 = g slash G = a slash c^2$ — for
$(a, b, c) = (#N.a, #N.b, #N.c)$, $k_1 = #N.k1$ and $k_2 = #N.k2$ (here $k_1 < k_2$: the
indices follow the directions $x_u$, $x_v$, not the size). Writing the direction as an
angle $phi$ measured in the tangent plane, $A = cos phi slash b$, $B = sin phi slash c$, @eq-kn
becomes Euler's formula $kappa_n = k_1 cos^2 phi + k_2 sin^2 phi$; the notebook evaluates both
on #R.parameters.n_directions directions and finds them equal to within #N.max_abs_euler_residual
(@fig-kn). sympy confirms @eq-kn symbolically
(#if R.results.normal_curvature.symbolic_ok [the difference simplifies to 0] else [*it does not*]).

#nbfig("02_fundamental_forms", "normal_curvature.png",
  [Normal curvature at $(a, 0, 0)$ as a function of the tangent direction $phi$, from the
  fundamental forms (solid) and from the formula in the original coursework's appendix (dashed).
  Dotted lines: the principal curvatures $a slash b^2$ and $a slash c^2$.], width: 80%,
  label: <fig-kn>)

*The original's appendix.* The coursework's main text reaches @eq-kn (although its first line
writes the quotient with the two forms swapped, $t^T I t slash t^T I I t$), but the appendix evaluates
$norm(x_u times x_v)$ at $(a, 0, 0)$ as $b^2 c^2$ instead of $b c$, obtains $e = g = a slash (b c)$,
and prints $kappa_n = a (A^2 + B^2) slash (b c (b^2 A^2 + c^2 B^2))$. That is wrong by the factor
$1 slash (b c)$ = #N.original_factor for our axes, a relative error of #N.original_max_rel_error
in every direction; it is right only when $b c = 1$.

== Discrete estimators against the exact curvature

We mesh the ellipsoid by scaling an icosphere (subdivided $ell$ times) by $(a, b, c)$ and
compare, at every vertex, the discrete mean and Gaussian curvature with their exact values there
(`meshlap.shapes.ellipsoid_curvature`). @fig-convergence plots the relative errors against the
mean edge length $h$. The _mean_ error over the vertices falls like $h^2$ for both estimators and
both vertex areas: over the three finest levels the fitted slopes are
#D.slopes.at("H cotan, Voronoi mass (mean_rel)") ($H$, Voronoi),
#D.slopes.at("H cotan, barycentric mass (mean_rel)") ($H$, barycentric),
#D.slopes.at("K angle defect / Voronoi area (mean_rel)") ($K$, Voronoi) and
#D.slopes.at("K angle defect / barycentric area (mean_rel)") ($K$, barycentric). The _largest_
error, over the same three levels, does not fall (slopes between #D.max_slope_range.min and
#D.max_slope_range.max): it settles at #D.convergence.last().at("H cotan, Voronoi mass").max_rel
for $H$ with Voronoi areas and at #D.convergence.last().at("H cotan, barycentric mass").max_rel
with barycentric ones. It sits on a fixed handful of vertices: over those levels the number of
vertices whose $H$ is off by more than #D.threshold_percent % stays between
#D.above_threshold_range.min and #D.above_threshold_range.max while the vertex count grows
4-fold a level (@fig-ellipsoid-error). On the finest mesh all #D.worst.bad_vertices of them are
vertices that already exist at level #D.worst.all_from_level (midpoint subdivision keeps the
coarser vertices); the worst, off by #D.worst.error, sits at $(#D.worst.vertex.join(", "))$.
Subdivision keeps the stretched, asymmetric shape of those vertices' one-rings at every level,
and pointwise convergence of the cotangent formula is guaranteed only where the one-ring becomes
locally symmetric @xu2004 @hildebrandt2006. On this family of meshes the discrete curvature
therefore converges in the mean, not uniformly; the Voronoi areas lower the plateau, one reason
they are our default. (On the sphere of @sec-cotan the refined vertices are projected onto the
surface, which regularises every one-ring, and there the Voronoi estimate does converge
uniformly.) The uniform value $H_u$ is no estimator at all: its median ratio to the true $H$
falls from #D.convergence.first().at("uniform H / true H (median)") at level
#R.parameters.levels.first() to #D.convergence.last().at("uniform H / true H (median)") at level
#R.parameters.levels.last(), as $h^2$ does.

#nbfig("02_fundamental_forms", "ellipsoid_error.png",
  [Relative error of the cotangent mean curvature (Voronoi areas) on the ellipsoid mesh of level
  #R.parameters.error_level, seen from the front, the top and the right; the colour saturates at
  #D.threshold_percent %. The largest errors sit on a few isolated vertices.],
  width: 90%, label: <fig-ellipsoid-error>)

#nbfig("02_fundamental_forms", "convergence.png",
  [Relative error of the discrete mean (left) and Gaussian (right) curvature on ellipsoid meshes
  of growing resolution: mean over vertices (solid) and maximum (dotted), with the fitted slopes
  over the three finest levels.], label: <fig-convergence>)

At the finest level the vertex nearest to $(a, 0, 0)$
#if R.results.at_a00.distance == 0 [is that point itself;] else [lies #D.at_a00.distance from it;] there the
discrete principal curvatures, from $k_(1,2) = H plus.minus sqrt(H^2 - K)$, are
#D.at_a00.kmin_discrete and #D.at_a00.kmax_discrete, against the exact #D.at_a00.kmin_exact and
#D.at_a00.kmax_exact — relative errors of #D.at_a00.kmin_rel_error and
#D.at_a00.kmax_rel_error: this point is a vertex of level #D.at_a00.born_level already, one of
the coarse vertices whose error subdivision does not remove.
