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

*When is Laplacian smoothing enough?* On smooth shapes at small noise. On the #smooth-mesh at
$alpha = #hb.low.alpha$ the best Laplacian method (#hb.low.laplacian, at its best parameter) comes
within a factor #hb.low.laplacian_over_best of the best of all seven methods in vertex RMS, and
at $alpha = #hb.grid.alpha$ within #hb.grid.laplacian_over_best. There, smoothing is a low-pass
filter and the shape is mostly low frequencies; which of the implicit, explicit or spectral
forms is used matters less than choosing its strength, and that choice has units (a length², or
an eigenvalue count) that must follow the mesh and the noise (@sec-explicit, @sec-implicit).

*Where does it fail?* At sharp features, and at large noise. Next to the #sharp-mesh's creases
the best filter leaves #hs.low.filter_sharp° of normal error at $alpha = #hs.low.alpha$ where
implicit smoothing at its best $lambda$ leaves #hs.low.implicit_sharp°, #hs.low.sharp_ratio times
more: the flow removes curvature, and a crease is all curvature. At $alpha = #hb.high.alpha$ the
noise is comparable to the shape's own features; the best method on the #smooth-mesh still leaves
#hb.high.best_over_noisy of the noisy vertex RMS, and the mean normal error falls only from
#hb.high.noisy_normal° to #hb.high.best_normal°. No method recovers what the noise destroyed.

*What do the feature-preserving filters buy?* The creases: on the #sharp-mesh their normals stay
#hs.low.sharp_ratio times closer to the truth at the creases than with implicit smoothing (at
$alpha = #hs.low.alpha$; #hs.grid.sharp_ratio times at $alpha = #hs.grid.alpha$), at a vertex RMS
no worse; on smooth shapes they are at least as good as smoothing. Their cost is an iteration count
that, like $lambda$, must be chosen, and a rare folded face where a noisy face near a crease flips
to the wrong side (@sec-denoise).

*Where do the original's conclusions stand?*
- "For small noise, implicit smoothing achieves good results": the effect was real for a well
  chosen $lambda$, but not for the one used. #if N.original != none [Its $lambda = 5 dot 10^(-6)$
  is at most #H.original.lam_over_h2_max $macron(h)^2$ on the bunny, and ten steps changed the
  vertex RMS by at most #H.original.change_max of the noisy value.] #if N.original == none [This
  quick build has no bunny; the full report measures the original's $lambda$ on it.]
- "As the noise increases the result is not very good": it stands, with numbers, for every method,
  feature-preserving or not.
- The binary search "by eye" for $lambda$ is replaced by an oracle against the truth and by a
  blind rule from the noisy mesh alone; the blind rule's vertex RMS is within
  #H.gap_median (median) and #H.gap_max (worst) of the oracle's.
- The feature-preserving filter of @sun2007, cited and not tried, does what was claimed for it at
  creases, and so does the bilateral filter of @zheng2011.
- A limit the original could not see by eye: the vertex RMS of isotropic noise cannot fall below
  about #H.rms_floor of its noisy value, because two thirds of the noise slide vertices along the
  surface; the normal error and the surface distances measure the shape instead.

*Cost.* Section 7's notebook took #T7.wall s on the 2-core machine while other jobs shared
it; `make report` from clean for all seven sections was not timed in this session
(`bench/walltimes.py` measures it).
