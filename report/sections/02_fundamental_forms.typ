#import "../lib.typ": *
#let R = results("02_fundamental_forms")
#let D = R.display
#let N = D.normal_curvature

= Fundamental forms of the ellipsoid <sec-forms>

== Derivation

The ellipsoid with semi-axes $a, b, c$ is parametrised by
$ p(u, v) = (a cos u sin v, space b sin u sin v, space c cos v), quad u in [0, 2 pi), space v in [0, pi]. $ <eq-ellipsoid>
(The coursework's main text has "$u in [0, 2 pi), v in [0, pi)$" (its Section 2), which leaves
out the pole $v = pi$; its appendix has $v in [0, pi]$, as here.) We follow the notation of do Carmo @docarmo1976.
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
indices follow the directions $x_u$, $x_v$, not the size, whereas the coursework calls $k_1$,
$k_2$ "the maximum and minimum values of this curvature", its Section 1.3; where the order
matters below we write $k_min$, $k_max$). Writing the direction as an
angle $phi$ measured in the tangent plane from the principal direction $x_u$ of $k_1$,
$A = cos phi slash b$, $B = sin phi slash c$, @eq-kn
becomes Euler's formula $kappa_n = k_1 cos^2 phi + k_2 sin^2 phi$ — an identity after the
substitution, so the notebook's comparison of both on #R.parameters.n_directions directions
(equal to within #N.max_abs_euler_residual, @fig-kn) checks the code, not the mathematics. sympy confirms @eq-kn symbolically
(#if R.results.normal_curvature.symbolic_ok [the difference simplifies to 0] else [*it does not*]).

#nbfig("02_fundamental_forms", "normal_curvature.png",
  [Normal curvature at $(a, 0, 0)$ as a function of the tangent direction $phi$, from the
  fundamental forms (solid), from Euler's formula $k_1 cos^2 phi + k_2 sin^2 phi$ (circles, every
  tenth direction) and from the formula in the original coursework's appendix (dashed).
  Dotted lines: the principal curvatures $a slash b^2$ and $a slash c^2$.], width: 80%,
  label: <fig-kn>)

*The original's appendix.* The coursework's main text (its Section 2, Eq. 20) reaches @eq-kn,
although its first line writes the quotient with the two forms swapped,
$kappa_n (macron(bold(t))) = (macron(bold(t))^T I macron(bold(t))) slash (macron(bold(t))^T I I macron(bold(t)))$.
The appendix that repeats the derivation (its Eq. 12) evaluates
$norm(X_u times X_v)$ at $(a, 0, 0)$ as "$b^2 c^2$" instead of $b c$, obtains
"$e = a slash (b c)$" and "$g = a slash (b c)$", and prints (its Eq. 13)
$kappa_n = (a slash (b c)) (A^2 + B^2) slash (b^2 A^2 + c^2 B^2)$. That is wrong by the factor
$1 slash (b c)$ = #N.original_factor for our axes, a relative error of #N.original_max_rel_error
in every direction; it is right only when $b c = 1$.

== Discrete estimators against the exact curvature

#let FR = R.results.families
#let FD = D.families
#let P = R.parameters
#let ico = FD.icosphere
#let VC = R.results.vertex_classes
#let VD = D.vertex_classes
#let est = (
  ("H cotan, Voronoi mass", [$H$, Voronoi]),
  ("H cotan, barycentric mass", [$H$, barycentric]),
  ("K angle defect / Voronoi area", [$K$, Voronoi]),
  ("K angle defect / barycentric area", [$K$, barycentric]),
)
#let fam-names = (icosphere: [icosphere], spiral: [spiral],
  "jittered spiral": [jittered])
We compare, at every vertex, the discrete mean and Gaussian curvature — the cotangent
$H = 1/2 norm(M^(-1) C x)$ that @sec-cotan derives (@eq-lb) and the angle defect over the
vertex area of @sec-uniform — with their exact values there (`meshlap.shapes.ellipsoid_curvature`), on three families of ellipsoid meshes with the
same vertex counts, #R.results.convergence.first().vertices to
#R.results.convergence.last().vertices (@fig-convergence). The first is the icosphere,
subdivided once per level and scaled by $(a, b, c)$; it is _nested_: each level keeps the vertices
of the coarser ones and reproduces their ring layouts. The other two are not made by subdivision
(`meshlap.surfaces.ellipsoid_spiral`): vertices on a golden spiral joined by their convex hull,
whose meshes of two sizes share no vertex, and the same spiral with every vertex moved along the
surface by up to #P.spiral_jitter spacings (seed #(P.spiral_seed)\; #D.jitter_spread.draws
draws in all, below), so that its rings stay irregular at every size, as on a scan. @tab-families gives the errors on the finest mesh of each family, with the orders
(slopes of $log$ error against $log h$, $h$ the mean edge length) fitted over the three finest
levels.

#nbfig("02_fundamental_forms", "convergence.png",
  [Relative error of the discrete mean (top) and Gaussian (bottom) curvature on ellipsoid meshes
  of growing resolution, for the three families: mean over the vertices (solid), median
  (dashed) and maximum (dotted), with Voronoi (blue) and barycentric (red) vertex areas; log–log axes, $h$ falling to
  the right. @tab-families gives the fitted orders.], label: <fig-convergence>)

#figure(placement: auto,
  tbl((auto, auto, auto, auto, auto, auto, auto, auto),
    ([family], [estimator], [mean error], [order], [median error], [order], [largest error], [order]),
    ..("icosphere", "spiral", "jittered spiral").map(f => est.enumerate().map(((i, e)) => (
      if i == 0 { fam-names.at(f) } else { [] }, e.last(),
      FD.at(f).finest.at(e.first()).mean_rel, FD.at(f).slopes.at(e.first() + " (mean_rel)"),
      FD.at(f).finest.at(e.first()).median_rel, FD.at(f).slopes.at(e.first() + " (median_rel)"),
      FD.at(f).finest.at(e.first()).max_rel, FD.at(f).slopes.at(e.first() + " (max_rel)"),
    ))).flatten(),
  ),
  caption: [Relative error of the discrete curvatures on the finest mesh of each family
  (#R.results.convergence.last().vertices vertices; subdivided icosphere, golden spiral, and
  golden spiral jittered by #P.spiral_jitter spacings, seed #P.spiral_seed), and its order: the slope of $log$ error
  against $log h$ over the three finest levels (2 would be $h^2$, 0 no convergence). On the
  golden spiral, whose level-to-level rates alternate, these three-level orders are unreliable;
  the text gives the orders fitted over every level. #made-by("02_fundamental_forms")],
) <tab-families>

#nbfig("02_fundamental_forms", "ellipsoid_error.png",
  [Relative error of the cotangent mean curvature (Voronoi areas) on the ellipsoid mesh of level
  #R.parameters.error_level (#R.results.convergence.find(r => r.level == R.parameters.error_level).vertices
  vertices; its vertices off by more than #D.threshold_percent % are the same
  #R.results.convergence.find(r => r.level == R.parameters.error_level).H_vertices_above_threshold
  as at every finer level), seen from $+z$ ("front", $y$ up), $+y$ ("top") and $+x$ ("right",
  where $(a, 0, 0)$ faces the camera), on a #scale-note.linear that saturates at
  #D.threshold_percent % (the three bars are one scale). The largest errors sit on a few
  isolated vertices; the faint lines are the seams.],
  width: 90%, label: <fig-ellipsoid-error>)

*Icospheres.* The _mean_ error over the vertices falls at orders
#span(D.mean_slope_range.min, D.mean_slope_range.max): a halving of $h$ divides the mean error
of $H$ by #D.folds.at("H cotan, Voronoi mass (mean_rel)") with Voronoi areas and by
#D.folds.at("H cotan, barycentric mass (mean_rel)") with barycentric ones, not by the 4 of
$h^2$. The _median_
error does fall like $h^2$ (orders #span(D.median_slope_range.min, D.median_slope_range.max)).
Splitting the mean by vertex class shows which vertices hold it back (for $H$ with Voronoi
areas, over levels #VC.rows.first().level to #VC.rows.last().level). The
#VC.rows.last().valence5.count valence-5 vertices of the icosahedron keep their error (mean
#VD.rows.last().valence5.mean_error at level #VC.rows.last().level, order
#VD.slopes.at("valence5 mean_error")), but a fixed number of them adds to the mean at order
#VD.slopes.at("valence5 contribution"). The seams — the vertices on the icosahedron's 30
edges, #VC.rows.first().seam.count to #VC.rows.last().seam.count of them, doubling a level —
have an error that falls like $h$ (order #VD.slopes.at("seam mean_error")), but their share of
the vertices falls like $h$ too, so they add to the mean at order
#VD.slopes.at("seam contribution"). Neither lowers the order. The faces' interiors do: they
carry a fraction #VD.rows.last().interior.share_of_sum of the summed error at level
#VC.rows.last().level, and their mean error falls at order
#VD.slopes.at("interior mean_error") while their median falls at
#VD.slopes.at("interior median_error"): inside the faces the error has a tail that falls more
slowly than its bulk. The
_largest_ error does not fall (orders #span(D.max_slope_range.min, D.max_slope_range.max)): it
settles at #ico.finest.at("H cotan, Voronoi mass").max_rel for $H$ with Voronoi areas and at
#ico.finest.at("H cotan, barycentric mass").max_rel with barycentric ones. It sits on a fixed
handful of vertices: over those levels the number of vertices whose $H$ is off by more than
#D.threshold_percent % stays #span(D.above_threshold_range.min, D.above_threshold_range.max)
while the vertex count grows 4-fold a level. On the finest mesh all
#D.worst.bad_vertices of them are vertices that already exist at level #D.worst.all_from_level
(midpoint subdivision keeps the coarser vertices): #VC.rows.last().valence5.above_threshold
valence-5 vertices, #VC.rows.last().seam.above_threshold on the seams and
#VC.rows.last().interior.above_threshold inside the faces. The worst, off by #D.worst.error,
sits at $(#D.worst.vertex.join(", "))$; @fig-ellipsoid-error shows where they lie.



#let SF = R.results.spiral_full
#let JS = D.jitter_spread
*Meshes not made by subdivision.* On the golden spiral the largest error stalls as well, at
#FD.spiral.finest.at("H cotan, Voronoi mass").max_rel for $H$ and
#FD.spiral.finest.at("K angle defect / Voronoi area").max_rel for $K$ with Voronoi areas. Its
level-to-level rates alternate (the counts of vertices off by more than
#D.threshold_percent % are #SF.bad_counts.map(str).join(", ") over levels
#SF.levels.first() to #SF.levels.last()), so we fit over every level: the mean error of $H$
falls at order #D.spiral_full.mean_slope_H, its median at #D.spiral_full.median_slope_H, and
the number of vertices off by more than #D.threshold_percent % grows by a factor of
#D.spiral_full.bad_growth a level (#D.bad_growth.icosphere on the icospheres): not a fixed
set, but about twice as many per level while the vertex count grows 4-fold, so their share of
the vertices — and with it the mean error — falls like $h$. On the jittered spiral not even the
mean error falls: over #JS.draws draws of the jitter its order is
#span(JS.H_mean_rel_slope.min, JS.H_mean_rel_slope.max) for $H$ and
#span(JS.K_mean_rel_slope.min, JS.K_mean_rel_slope.max) for $K$ (Voronoi areas, three finest
levels), and the mean error of $H$ at the finest level is
#span(JS.H_mean_rel.min, JS.H_mean_rel.max). The stall is therefore not an artefact of one
nested family; the paragraph "Why the largest error stalls" below shows what it follows from.

*Which vertex area.* Voronoi areas give the lower largest error, for $H$ and for $K$, on all
three families, and the lower mean error on both spiral families (on the golden spiral
#FD.spiral.finest.at("K angle defect / Voronoi area").mean_rel against
#FD.spiral.finest.at("K angle defect / barycentric area").mean_rel for $K$). On the icospheres
they give the lower mean error for $H$, but for $K$ the mean error is lower with barycentric
areas at every level from 3 up: #ico.finest.at("K angle defect / barycentric area").mean_rel
against #ico.finest.at("K angle defect / Voronoi area").mean_rel at the finest level. The
advantage of the Voronoi areas is thus a lower largest error on every family tested (the three
ellipsoid families here), and on the sphere (measured in @sec-cotan) convergence of the largest error where barycentric areas have none — not a lower mean on every mesh, and not
convergence of the largest error on the ellipsoid, where it stalls with either area.



*Why the largest error stalls.* The estimate in @tab-families and the figures is the unsigned
cotangent mean curvature of @sec-cotan, $H_i = 1/2 norm((M^(-1) C x)_i)$ (@eq-lb). The
prediction below is of its normal part, $-1/2 bold(n) dot (M^(-1) C x)_i$ with $bold(n)$ the
exact normal; the tangential part of $M^(-1) C x$ it leaves out is at most
#D.ring_finest.ellipsoid.tangential_share_max of $norm(M^(-1) C x)$ on the finest icosphere
ellipsoid (median #D.ring_finest.ellipsoid.tangential_share_median),
#D.spiral_prediction.tangential_share_max on the finest golden spiral and
#D.jitter_prediction.tangential_share_max on the finest jittered one, so the two estimates
differ by at most #D.ring_finest.ellipsoid.max_rel_unsigned_minus_normal,
#D.spiral_prediction.max_rel_unsigned_minus_normal and
#D.jitter_prediction.max_rel_unsigned_minus_normal of $H$ — far below the errors being
explained, so which of the two is meant makes no difference to the comparison below. $C$ weights the edge $i j$ by
$1/2 (cot alpha_(i j) + cot beta_(i j))$, the angles opposite it, and $M_(i i) = A_i$ is the vertex
area. Place a vertex at the origin of its tangent plane; a neighbour at distance $ell_j$ in the
direction $psi_j$ lies at the height $z_j approx 1/2 kappa_n (psi_j) ell_j^2$, and Euler's formula
gives $kappa_n (psi) = H + (k_1 - k_2)/2 cos 2(psi - psi_1)$, with $psi_1$ the direction of the
principal curvature $k_1$. With $omega_j = cot alpha_(i j) + cot beta_(i j) = 2 C_(i j)$ (the weight of @eq-cot, doubled) and a vertex area
$A_i = 1/8 sum_j omega_j ell_j^2$ (the Voronoi area of a ring of non-obtuse triangles,
@meyer2003), the normal part of @eq-lb is then
$ H_i - H approx (k_1 - k_2)/2 thin "Re"(e^(-2 upright(i) psi_1) Z_i), quad
  Z_i = (sum_j omega_j ell_j^2 e^(2 upright(i) psi_j)) / (sum_j omega_j ell_j^2), $ <eq-ring>
with $upright(i)$ the imaginary unit.
$|Z_i|$, the _anisotropy_ of the one-ring (`meshlap.rings.ring_anisotropy`), depends only on how
the ring is laid out. It is zero on a regular $n$-gon and on every ring of a
translation-invariant lattice, however sheared (there the cotangent stencil is exact on the
harmonic quadratics $x^2 - y^2$ and $2 x y$). Two things make the error of @eq-ring vanish, and
the measurement separates them. On the icosphere of level #R.parameters.levels.last(), $|Z_i|$ is _not_ small
everywhere: at the 12 valence-5 vertices it is zero to rounding (regular pentagons), but it
reaches #D.ring_finest.sphere.Z_max at a vertex born at level
#D.ring_finest.sphere.Z_argmax_born_at_level — a midpoint of an edge of the icosahedron, whose
ring joins the lattices of two of its faces — and subdivision reproduces such rings at every
level. But a sphere is umbilic, $k_1 = k_2$, so the factor $k_1 - k_2$ of @eq-ring is zero, and
the largest error is #D.ring_finest.sphere.max_error. The ellipsoid mesh is the image of that
icosphere under the linear map $"diag"(a, b, c)$: a linear map maps lattices to lattices, so the
typical ring stays nearly isotropic (median $|Z_i|$ #D.ring_finest.ellipsoid.Z_median, falling
about 4-fold a level like $h^2$), but it stretches the rings that are not rings of a lattice into
anisotropic ones. Subdivision reproduces such a ring, scaled, at every level, so its $|Z_i|$
does not fall: at each of the three finest levels every vertex off by more than
#D.threshold_percent % has $|Z_i| >= $ #D.Z_min_at_bad_range.min (the smallest such value per
level lies #span(D.Z_min_at_bad_range.min, D.Z_min_at_bad_range.max)\; the largest $|Z_i|$ is
#D.ring_finest.ellipsoid.Z_max). Of the #D.ring_finest.ellipsoid.bad_vertices badly estimated
vertices of the finest mesh, #D.ring_finest.ellipsoid.bad_valence5 are valence-5 vertices of
the icosahedron (their pentagons, regular on the sphere, are stretched to $|Z_i|$ up to
#D.ring_finest.ellipsoid.Z_valence5_max) and the others are valence-6 vertices that already
exist at
#let born = R.results.ring_finest.ellipsoid.bad_born_at_level
#names(born.keys().filter(k => k != "0").map(k => "level " + k)) (#names(born.pairs().filter(p => p.first() != "0").map(p => str(p.last())))
of them), among them the edge midpoints whose rings were anisotropic on the sphere already.
Evaluated with the exact shape operator at every vertex, @eq-ring predicts the error at every
vertex of the finest mesh: the correlation between predicted and measured relative errors is
#D.ring_finest.ellipsoid.corr_error_predicted, and they differ by at most
#D.ring_finest.ellipsoid.max_abs_error_minus_predicted (against a largest error of
#D.ring_finest.ellipsoid.max_error); on the finest golden spiral the correlation is
#D.spiral_prediction.corr_error_predicted, and on the finest jittered spiral
#D.jitter_prediction.corr_error_predicted (largest difference
#D.jitter_prediction.max_abs_error_minus_predicted against a largest error of
#D.jitter_prediction.max_error), although a fraction #D.jitter_prediction.obtuse_share of its
triangles are obtuse (#D.spiral_prediction.obtuse_share on the plain spiral), where the area is
no longer $1/8 sum_j omega_j ell_j^2$: the prediction uses each vertex's actual area, and the
leading-order argument does not need the triangles to be acute.

*The same for $K$.* @eq-ring covers $H$ only; the angle defect has a prediction of the same
kind, for a surface with $K > 0$ where it is tested (on a convex surface $S$ is definite and
$S^(1 slash 2)$, $sqrt(det S)$ are real; take $S$ positive definite, flipping the normal if
needed; at a saddle, $K < 0$, the star's Gauss image reverses its orientation and the formula
needs $|S|$ and the sign of $K$ — untested here, since every mesh of this section is convex).
With the surface the height $z = 1/2 t^T S t$ over the tangent plane ($S$ the shape
operator, $det S = K$), each face's plane has the gradient $g_f$ of the linear interpolant of
$z$, and the defect $Theta_i$ is the area of the star's Gauss image, to leading order the
polygon of the $g_f$. For a quadratic $z$, $g_f = S^(1/2) c_f$ with $c_f$ the circumcentre of
the face after the map $S^(1/2)$, so
$ Theta_i approx sqrt(det S) thin A^circle.small (S^(1/2) cal(R)_i), quad
  K_i / K approx (A^circle.small (hat(S) cal(R)_i)) / A_i, quad hat(S) = S^(1/2) / (det S)^(1/4), $ <eq-ring-K>
where $cal(R)_i$ is the ring in the tangent plane and
$A^circle.small = 1/8 sum_j (cot alpha_(i j) + cot beta_(i j)) ell_j^2$ its circumcentric area,
taken after the map (`meshlap.rings.predicted_angle_defect`). $hat(S)$ preserves areas and
stretches by $(k_1 slash k_2)^(plus.minus 1 slash 4)$ along the principal directions. On an
umbilic point $hat(S)$ is the identity, and $K_i slash K = A^circle.small slash A_i$ is 1 with
Voronoi areas (and not with barycentric ones: @sec-cotan measures it on the sphere). On a ring
of a translation-invariant lattice $A^circle.small$ is the lattice's cell area, which an
area-preserving map keeps. Elsewhere $hat(S)$ changes the ring's circumcentric area, and the
ratio does not tend to 1: evaluated with the exact $S$, @eq-ring-K predicts $K$'s error at
every vertex of the finest icosphere mesh with correlation
#D.ring_finest.ellipsoid.corr_error_predicted_K, differing by at most
#D.ring_finest.ellipsoid.max_abs_error_minus_predicted_K against $K$'s largest error of
#D.ring_finest.ellipsoid.max_error_K, and of the finest golden spiral with correlation
#D.spiral_prediction.corr_error_predicted_K (#D.jitter_prediction.corr_error_predicted_K on the
jittered spiral). On every mesh tested, both plateaus thus have one cause: rings that are
not lattice rings, on a surface that is not umbilic — not vertices lying off the surface: on
every mesh here they lie on it. Xu @xu2004 proves convergence of the
cotangent formula under conditions on the ring (valence 6 and a symmetric, parallelogram-like
layout) that are sufficient, not necessary, and Hildebrandt et al. @hildebrandt2006 prove
convergence in a weak (integrated) sense and show that pointwise convergence cannot be expected
in general; @eq-ring and @eq-ring-K are consistent with both, and say which rings fail and by
how much. On the icospheres and the golden spiral the discrete curvatures converge in the
median, not uniformly; on the jittered spiral they do not converge. The
uniform value $H_u$ is no estimator at all: on the icospheres its median ratio to the true $H$
falls
#fromto(D.convergence.first().at("uniform H / true H (median)"), D.convergence.last().at("uniform H / true H (median)"))
between levels #R.parameters.levels.first() and #R.parameters.levels.last(), as $h^2$ does.

#let A0 = R.results.at_a00.at_levels.filter(r => r.level >= 3)
#let A0D = D.at_a00.at_levels.slice(D.at_a00.at_levels.len() - A0.len())
At the finest level the vertex nearest to $(a, 0, 0)$
#if R.results.at_a00.distance == 0 [is that point itself;] else [lies #D.at_a00.distance from it;] there the
discrete principal curvatures, from $k_(min, max) = H minus.plus sqrt(H^2 - K)$, are
#D.at_a00.kmin_discrete and #D.at_a00.kmax_discrete, against the exact #D.at_a00.kmin_exact and
#D.at_a00.kmax_exact — relative errors of #D.at_a00.kmin_rel_error and
#D.at_a00.kmax_rel_error. The point is a vertex of level #D.at_a00.born_level, a midpoint of an
edge of the icosahedron, and its ring keeps its anisotropy under subdivision ($|Z_i|$
#fromto(A0D.first().Z, A0D.last().Z) from level #A0.first().level to
#A0.last().level), so its error does not fall either: that of $H$ grows
#fromto(A0D.first().H_rel_error, A0D.last().H_rel_error) — staying under the
#D.threshold_percent % threshold, so the point is not among the vertices counted above — and
that of $K$ stays #span(A0D.first().K_rel_error, A0D.last().K_rel_error).
