#import "../lib.typ": *
#let R = results("01_uniform")
#let D = R.display

= The uniform Laplacian <sec-uniform>

== Method

The uniform Laplacian treats the mesh as a graph. With $A$ the vertex adjacency matrix and
$D = "diag"(d_i)$ the vertex degrees,
$ L_u = D^(-1) A - I, quad (L_u x)_i = 1/d_i sum_(j in cal(N)(i)) (x_j - x_i), $ <eq-uniform>
the vector from a vertex to the centroid of its one-ring — the "umbrella" operator of Taubin's
signal-processing view of fairing @taubin1995. Its rows sum to zero, so constants are
in its kernel. By analogy with $Delta x = -2 H bold(n)$ the coursework takes
$H_u = 1/2 norm(L_u x)$ as a mean curvature. That analogy is loose: on a regular valence-6 patch
with edge length $h$, a Taylor expansion gives $L_u x approx h^2/4 Delta x$, so $H_u$ is the mean
curvature _times_ $h^2 slash 2$ — it has units of length and follows the sampling density. We keep
the name $H_u$ for comparison with the original but never read it as a curvature.

The Gaussian curvature is the angle defect divided by a vertex area,
$ K_i = Theta_i / A_i, quad Theta_i = cases(2 pi - sum_j theta_j & "interior vertex", pi - sum_j theta_j & "boundary vertex"), $ <eq-gauss>
where the $theta_j$ are the corner angles at vertex $i$ and $A_i$ is a third of the area of the
faces around it (the barycentric cell). The boundary rule makes $Theta_i$ the discrete geodesic
curvature there, and the discrete Gauss–Bonnet theorem $sum_i Theta_i = 2 pi chi$ then holds for
every mesh, closed or not @meyer2003.

== Implementation

$L_u$ is assembled once from the unique edges (`meshlap.operators.uniform_laplacian`): one sparse
matrix from the edge list, scaled by $1 slash d_i$; an isolated vertex gets a zero row instead of a
division by zero. Corner angles come from $"atan2"(norm(e_1 times e_2), e_1 dot e_2)$ for all faces
at once (`meshlap.geometry.face_angles`), which stays accurate near $0$ and $pi$ where the
coursework's $arccos$ of a normalised dot product loses digits and can return NaN; they are summed
per vertex with one `bincount`. No Python loop runs over vertices or faces (the original looped
over faces into a `lil_matrix`; @sec-cotan-impl gives the cost).

== Experiments

@fig-uniform-H shows $H_u$ and @fig-gauss-K the Gaussian curvature on every mesh
#if R.parameters.quick [of the quick build] else [of the original coursework],
from two viewpoints. Each panel has its own colour range: the central
#D.percentile % of its values, printed under its name. The coursework instead clipped every field
to $plus.minus 3$ before normalising; because $H_u$ scales with the mesh (the bounding-box diagonals of these meshes span a factor of
#D.bbox_ratio), a fixed clip either saturates a field or flattens it.

#nbfig("01_uniform", "uniform_mean_curvature.png",
  [Uniform "mean curvature" $H_u = 1/2 norm(L_u x)$. Colour: low to high within each mesh's
  range (under each name).], label: <fig-uniform-H>)

#nbfig("01_uniform", "gaussian_curvature.png",
  [Gaussian curvature $K$ (angle defect over barycentric area), blue negative, red positive, in a
  range symmetric about zero for each mesh that holds the central #D.percentile_K % of $|K|$.],
  label: <fig-gauss-K>)

#let open-meshes = R.results.meshes.filter(r => r.boundary_edges > 0).map(r => r.name)
#let pinched = R.results.meshes.filter(r => r.pinched_vertices > 0).map(r => r.name)
@tab-gauss-bonnet checks Gauss–Bonnet on every mesh: the total angle defect divided by $2 pi$
equals the Euler characteristic to rounding error#if open-meshes.len() > 0 [, including on the
meshes with a boundary (#open-meshes.join(", ")), where the boundary rule of @eq-gauss is
needed]#if pinched.len() > 0 [, and on #pinched.join(", "), whose pinched (non-manifold)
vertices change $chi$ although the surface is closed].

#figure(
  tbl((auto, auto, auto, auto, auto, auto),
    ([mesh], [vertices], [faces], [boundary edges], [$chi$], [$sum Theta slash 2 pi$]),
    ..D.meshes.map(r => (r.name, r.vertices, r.faces, r.boundary_edges, r.chi,
      r.total_defect_over_2pi)).flatten(),
  ),
  caption: [Discrete Gauss–Bonnet. The largest deviation $|sum Theta - 2 pi chi|$ over these
  meshes is #D.max_gauss_bonnet_error.],
) <tab-gauss-bonnet>

*The uniform operator follows the sampling, not the shape.* A UV sphere of radius
#D.uv_sphere.radius with #D.uv_sphere.vertices vertices has constant mean curvature
but crowded vertices near its poles. Its $H_u$ varies with a coefficient of variation (standard
deviation over mean) of #D.uv_sphere.cv_uniform, while the cotangent estimate of @sec-cotan varies
by #D.uv_sphere.cv_cotan (@fig-uv-sphere). @tab-sampling makes the same point on every mesh: the
ratio $H_u slash (H macron(h)^2)$, with $H$ the cotangent mean curvature of @sec-cotan and
$macron(h)^2$ the mean squared length of the edges at the vertex, has a median between
#D.sampling_summary.median_min and #D.sampling_summary.median_max, close to the $1 slash 4$ of
the expansion above once irregular one-rings are allowed for: $H_u$ measures $H h^2$, not $H$.
The last column shows how much of the variation of $H_u slash H$ the edge length explains on
each mesh.

#figure(
  tbl((auto, auto, auto, auto),
    ([mesh], [median $H_u slash (H macron(h)^2)$ (IQR)], [CV of $macron(h)^2$],
     [corr. $log(H_u slash H)$, $log macron(h)^2$]),
    ..D.sampling.map(r => (r.name, [#r.ratio_median (#r.ratio_q1–#r.ratio_q3)], r.h2_cv,
      r.corr_log_ratio_log_h2)).flatten(),
  ),
  caption: [The uniform value against the cotangent mean curvature and the local edge length,
  at interior vertices. A regular valence-6 patch gives a ratio of $1 slash 4$.],
) <tab-sampling>

#nbfig("01_uniform", "uv_sphere.png",
  [A UV sphere, whose true mean curvature is constant. Left: $H_u$, right: the cotangent $H$ of
  @sec-cotan, each divided by its mean and shown on one common scale.], width: 70%,
  label: <fig-uv-sphere>)

== Where this differs from the original

The coursework described $H_u$ as negative at convex points and positive at concave ones. A norm
cannot be negative: what it plotted was $1/2 norm(L_u x) >= 0$, so any sign it read off the
figures came from the colour map, not from the data. A signed value needs the normal,
$H = -1/2 (L x) dot bold(n)$, which `meshlap.curvature.mean_curvature(..., signed=True)` provides.
The high values it attributed to "strange" non-uniform vertices are the sampling dependence
measured above, a property of the operator rather than of those meshes.
