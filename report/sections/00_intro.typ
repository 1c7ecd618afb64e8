#import "../lib.typ": *

#heading(numbering: none)[Introduction]

This report studies two discrete Laplacians on triangle meshes — the uniform ("umbrella") graph
Laplacian and the cotangent Laplace–Beltrami operator — and what they are used for: the curvature
of a surface (sections 1–3), its vibration modes and their use as a basis (section 4), smoothing
by explicit and implicit diffusion (sections 5–6), and denoising, where Laplacian smoothing is set
against the feature-preserving normal filters of the mesh-denoising literature (section 7);
section 8 measures where the cotangent operator fails on degenerate meshes and what the intrinsic
Delaunay operator changes. It follows the plan of a classic coursework report (its title page:
"Acquisition and Processing of 3D Geometry / Coursework 2"), reruns its experiments on the same course meshes,
and corrects it where it was wrong. Each section names the notebook that produced its figures and
numbers; the notebooks call the small library `meshlap` (the operators are those of the standard references
@botsch2010 @meyer2003), whose functions are tested against
analytic truths (a sphere, an ellipsoid, a torus, flat grids) and against libigl.

*Reproducing this document.* `make report` creates the Python environment from the pinned
versions, runs every notebook headless, renders every figure offscreen and compiles this PDF;
`make test` runs the unit tests and the same pipeline on small meshes. No number in the text is
typed by hand: each one is read from the `results.json` file the corresponding notebook wrote
(machine-dependent timings from the `timings.json` it writes beside it), and each such file
records the meshes it reads (with their sha256), the parameters from which it generates its
synthetic meshes (levels, semi-axes, jitter, seeds) and the library versions.

*Conventions.* A mesh is a pair $(V, F)$ of $n$ vertex positions and $m$ triangles. The cotangent
matrix $C$ is symmetric and negative semi-definite, with rows summing to zero; $M$ is the diagonal
(lumped) mass matrix of vertex areas, and $L = M^(-1) C$ is the pointwise Laplace–Beltrami
operator, so that $L x = -2 H bold(n)$ for the vertex positions $x$ and the outward unit normal
$bold(n)$. @tab-conventions compares this with three common libraries.

#figure(
  tbl((auto, auto, auto, auto), align: left,
    ([library], [matrix], [sign], [curvature]),
    [meshlap], [$C$, $M$ (Voronoi by default, or barycentric)], [$C$ NSD, $C_(i i) < 0$], [pointwise ($M^(-1)$ applied)],
    [libigl `cotmatrix`, `massmatrix`], [$C$, $M$], [same as meshlap], [`gaussian_curvature` integrated],
    [gpytoolbox `cotangent_laplacian`], [$-C$], [PSD, $(-C)_(i i) > 0$], [integrated (`angle_defect`)],
    [robust-laplacian], [intrinsic-Delaunay $-C$, $M$], [PSD], [—],
  ),
  caption: [Sign and scaling conventions. "Integrated" curvature is the angle defect itself; the
  pointwise value divides it by the vertex area. At boundary vertices meshlap uses the defect
  $pi - sum theta$ per open fan (the general rule, for pinched vertices too, is in @sec-uniform); libigl uses $2 pi - sum theta$ everywhere, and
  gpytoolbox returns 0 there.],
) <tab-conventions>
