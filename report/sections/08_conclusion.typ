#import "../lib.typ": *
#let R = results("07_denoising")
#let D = R.display
#let N = R.results
#let H = D.headline
#let T7 = json(figdir + "/07_denoising/timings.json").display
#let meshes = N.table.map(r => r.mesh).dedup()
#let hl(mesh) = H.meshes.find(h => h.mesh == mesh)
#let sharp-mesh = if meshes.contains("box") { "box" } else { meshes.first() }
#let smooth-mesh = if meshes.contains("bunny") { "bunny" } else { meshes.last() }
#let hs = hl(sharp-mesh)
#let hb = hl(smooth-mesh)

= Conclusion <sec-conclusion>

The original asked, in effect, four questions of its denoising experiment. The numbers of
@sec-denoise answer them.

*When is Laplacian smoothing enough?* On smooth shapes. On the #smooth-mesh at
$alpha = #hb.low.alpha$ the best Laplacian method (#hb.low.laplacian, at its best parameter)
comes within a factor #hb.low.laplacian_over_best of the best of all seven methods in vertex RMS,
and at $alpha = #hb.grid.alpha$ within #hb.grid.laplacian_over_best, ahead of both
feature-preserving filters (#hb.grid.filter_rms against #hb.grid.laplacian_rms). Smoothing is a
low-pass filter and such a shape is mostly low frequencies; the choice that matters is the
strength, whose units (a length², an eigenvalue count) must follow the mesh and the noise
(@sec-explicit, @sec-implicit).

*Where does it fail?* At sharp features, and at large noise. Next to the #sharp-mesh's creases
the best filter leaves #hs.low.filter_sharp° of normal error at $alpha = #hs.low.alpha$ where
implicit smoothing at its best $lambda$ leaves #hs.low.implicit_sharp°, #hs.low.sharp_ratio times
more: the flow removes curvature, and a crease is all curvature. At $alpha = #hb.high.alpha$ the
noise is as large as the shape's own features; the best method on the #smooth-mesh
(#hb.high.best) still leaves #hb.high.best_over_noisy of the noisy vertex RMS, and the mean
normal error falls only from #hb.high.noisy_normal° to #hb.high.best_normal°.

*What do the feature-preserving filters buy?* The creases, at small and moderate noise: on the
#sharp-mesh their normals next to the creases are #hs.low.sharp_ratio times closer to the truth
than implicit smoothing's at $alpha = #hs.low.alpha$ (#hs.grid.sharp_ratio times at
$alpha = #hs.grid.alpha$). They buy nothing on smooth shapes, and at large noise they lose the
creases too, keeping the noise as if it were a feature.

*Where do the original's conclusions stand?*
- "For small noise, implicit smoothing achieves good results": the effect was real for a well
  chosen $lambda$, but not for the one used. #if N.original != none [Its $lambda = 5 dot 10^(-6)$
  is #H.original.lam_over_h2 $macron(h)^2$ on the bunny; ten refreshed steps at
  $alpha = #H.original.alpha$ leave the vertex RMS #H.original.rms_ratio.at("10") times the noisy
  one and the volume at #H.original.volume: too much smoothing, not too little, and the shrinkage
  the original noted in section 6.] #if N.original == none [This
  quick build has no bunny; the full report measures the original's $lambda$ on it.]
- "As the noise increases the result is not very good": it stands, with numbers, for every method,
  feature-preserving or not. The best at large noise is a spectral low-pass computed in the noisy
  mesh's own eigenbasis (on the #smooth-mesh at $alpha = #hb.high.alpha$ the best method,
  #hb.high.best, leaves #hb.high.best_over_noisy of the noisy vertex RMS,
  #hb.high.laplacian_over_best times less than #hb.high.laplacian smoothing), and it still restores
  no normals.
- "The method based on spectrum analysis is not good at reconstructing the details": it stands at
  small noise, where a cut-off at #D.basis_k eigenvectors leaves up to #H.spectral_low_over_noisy
  times the noisy vertex RMS. It is not a verdict on the method: once the noise is larger than
  the detail, discarding the high frequencies is what works, and from
  $alpha = #R.parameters.large_noise$ on the low-pass is the best of the seven methods on every
  mesh tried there.
- The binary search "by eye" for $lambda$ is replaced by an oracle against the truth and by a
  blind rule from the noisy mesh alone; the blind rule's vertex RMS is #H.gap_median times
  the oracle's in the median and #H.gap_max times at worst.
- The feature-preserving filter of @sun2007, cited and not tried, does what was claimed for it at
  creases, and so does the bilateral filter of @zheng2011.
- A limit the original could not see by eye: the vertex RMS of isotropic noise cannot fall below
  about #H.rms_floor of its noisy value, because two thirds of the noise slide vertices along the
  surface; the normal error and the surface distances measure the shape instead.

*Cost.* Section 7's notebook took #T7.wall s of wall time on the 2-core machine, its
#T7.computed settings #T7.cells s of compute in all; `make report` runs it beside the lighter
notebooks of sections 1–3, 5 and 6, two at a time (`bench/walltimes.py` times the whole build).
