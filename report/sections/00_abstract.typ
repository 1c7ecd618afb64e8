#import "../lib.typ": *
#let D1 = results("01_uniform").display
#let D3 = results("03_cotan").display
#let D4 = results("04_spectral").display
#let R7 = results("07_denoising")
#let D7 = R7.display
#let N7 = R7.results
#let H7 = D7.headline
#let S3 = D3.sphere.last()
#let K4 = D4.at_k_max
#let meshes7 = N7.table.map(r => r.mesh).dedup()
#let smooth7 = meshes7.filter(m => N7.meshes.at(m).sharp_faces == 0)

#block(inset: (x: 1.2cm))[
  #set text(size: 9.5pt)
  #set par(justify: true)
  *Abstract.* We rerun, measure and correct a coursework report on the discrete Laplacians of
  triangle meshes — the uniform and the cotangent operator — and on what they are used for:
  curvature, modal analysis, smoothing and denoising. Every number in the text is computed by a
  notebook and read from its results. The uniform operator follows the sampling rather than the
  shape (on a UV sphere, of constant curvature, its "mean curvature" has a coefficient of variation
  of #D1.uv_sphere.cv_uniform, the cotangent one's #D1.uv_sphere.cv_cotan); the original's
  reconstruction from eigenvectors leaves out the mass matrix, so that its error grows with $k$
  (to #K4.rms_plain, against #K4.rms_M for the projection); the blow-ups of explicit smoothing
  are predicted by its stability limit before running; and at equal diffusion time an implicit
  step damps every mode less than explicit steps, not more. Denoising is studied as the field
  does: noise in units of the mean edge length, along the normals and isotropic, errors
  measured against the clean surface and its normals, every method's parameters searched on
  one seed and judged on others, on #meshes7.len() procedural meshes of
  #upto(calc.min(..meshes7.map(m => N7.meshes.at(m).vertices)), calc.max(..meshes7.map(m => N7.meshes.at(m).vertices))) vertices and
  #N7.held_out.len() held-out seeds. #if smooth7.len() > 0 [On the one smooth mesh, a coarse
  regular #names(smooth7), Taubin's filter has the lowest mean error of #N7.methods.len() methods
  #let T7 = N7.headline.meshes.at(smooth7.first())
  #if T7.taubin_not_best.len() == 0 [in both metrics at every level] else [in
  #(T7.taubin_best_surface + T7.taubin_best_normal) of the #(2 * T7.rows) row–metric pairs
  (where not, no other is clearly better)], its range clear of the others' in normal error in
  #H7.meshes.at(smooth7.first()).taubin_clear_normal and in surface RMS in
  #H7.meshes.at(smooth7.first()).taubin_clear_surface of the #H7.meshes.at(smooth7.first()).rows
  rows. ]#if meshes7.contains("box") [On the creased box a normal filter has the lowest mean
  normal error over all faces at every level, #if N7.headline.meshes.box.sharp_filter_rows < N7.headline.meshes.box.rows [but over the crease faces only in
  #H7.meshes.box.sharp_filter_rows of the #H7.meshes.box.rows rows] else [and over the crease faces too]\; ]guided normal filtering
  @zhang2015 has a lower mean normal error than bilateral filtering once the noise reaches half
  an edge length, with the ranges apart in #H7.guided_bilateral_clear of
  #H7.guided_bilateral.len() rows. Blind defaults, fitted on shapes used nowhere else, are
  measured against each method's oracle, misses included. A last section measures where the
  cotangent operator fails on degenerate meshes and what the intrinsic Delaunay operator
  changes.
]
