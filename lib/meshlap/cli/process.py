"""``meshlap smooth``, ``meshlap denoise`` and ``meshlap eigen``: meshes in, meshes or bases out.

How ``--lam auto`` chooses the step of ``meshlap smooth`` (λ is a length² for the cotangent
Laplacian, so no fixed number fits every mesh; see :mod:`meshlap.smoothing`):

* explicit: ``0.9 × smoothing.stable_step`` (``2/μ``, ``μ`` Fried's element bound on
  ``μ_max``: at most the true limit ``2/μ_max``, within 1.07× of it on the course meshes): every
  mode damped, with a 10 % margin since the operator is refreshed from the moving positions.
* taubin: ``μ = −1.06 λ`` (Taubin 1995's own 0.5 / −0.53) and λ at 0.9 × the largest step for
  which the λ|μ *pair* damps the top mode, ``|(1 − λμ_max)(1 − μ_k μ_max)| ≤ 1``: that limit is
  ``x*/2 × stable_step`` with ``x*`` the root of ``1.06x² − 0.06x − 2 = 0`` (``x* ≈ 1.402``), so
  λ ≈ 0.63 × stable_step. (0.9 × stable_step itself with that μ multiplies the top mode by −2.3
  a pair: it explodes.)
* implicit: ``λ = h̄²`` (:data:`IMPLICIT_H2`, the mean squared edge length). A mode of ``−M⁻¹C``
  eigenvalue μ is multiplied by ``1/(1 + λμ)`` a step: the finest modes (μ_max = 7–19/h̄² on a
  clean icosphere, grid and torus) by about a tenth, a wave of length 2πh̄ (μ ≈ 1/h̄²) by a
  half, the shape (μ ≪ 1/h̄²) hardly. That is 4–10 × the explicit limit on clean meshes (the
  stable step is 0.1–0.28 h̄² there) and more on noisy ones, whose worst triangles set μ_max
  (0.029 h̄² on the tests' noisy sphere).

With ``--laplacian uniform`` λ is dimensionless and ``stable_step`` ≥ 1; only the multiple of the
stable step is printed then.

Smoothing an open mesh holds its boundary by default (:func:`_fix_boundary`, ``--no-fix-boundary``
frees it): a free boundary contracts under the flow, its corners fastest, so that with the
defaults implicit smoothing of a flat 5 × 5 grid pinches its corner faces at iteration 6 of 10
and explicit smoothing diverges (the library refuses both, rightly); held, the boundary keeps
the scale and a flat mesh stays flat.

``meshlap denoise`` takes its defaults from the blind rule ``meshlap.denoise.blind_parameters(V,
F, method)`` (section 7: every parameter from the noisy mesh alone) and applies
``meshlap.denoise.denoise(V, F, method, **params)``; ``--set NAME=VALUE`` overrides one.

``meshlap eigen`` writes ``spectral.eigenbasis``'s pairs (``−Cφ = λMφ``, ``ΦᵀMΦ = I``) to an npz
and renders the requested modes, each on a diverging map symmetric about 0 with a colour bar.
"""

from __future__ import annotations

import argparse
import ast
import math
import os
import sys
import warnings

from meshlap.cli._common import (
    REPORT_MODULES,
    Progress,
    StepFailed,
    UsageError,
    check_output,
    load_sized,
    need_report_extra,
    print_summary,
)
from meshlap.cli.fields import _check_cmap, _op_text, _views
from meshlap.errors import MeshError

__all__ = ["add_commands"]

#: ``--lam auto`` of explicit smoothing and of Taubin's pair: this fraction of the stable step.
STABLE_FRACTION = 0.9
#: Taubin 1995's own ratio μ/λ (λ = 0.5, μ = −0.53).
TAUBIN_RATIO = -0.53 / 0.5
#: ``--lam auto`` of implicit smoothing: this multiple of h̄² (see the module docstring).
IMPLICIT_H2 = 1.0
#: Methods of ``meshlap denoise`` (those of ``meshlap.denoise.denoise`` a user picks by name).
DENOISE_METHODS = ("implicit", "bilateral", "sun2007", "guided", "spectral")
MESH_SUFFIXES = (".obj", ".ply")


def taubin_pair_limit(ratio=TAUBIN_RATIO):
    """``x*`` with the λ|μ pair (``μ = ratio·λ``) stable iff ``λμ_max ≤ x*``.

    The pair multiplies a mode of eigenvalue μ_k by ``f(x) = (1 − x)(1 − ratio·x)``, ``x = λμ_k``;
    for ``ratio < −1`` it is ≤ 1 + (1 + ratio)²/(4|ratio|) (the pass band's slight gain) and
    reaches −1 at ``|ratio|x² + (1 + ratio)x − 2 = 0``.
    """
    a, b = -ratio, 1.0 + ratio
    return (-b + math.sqrt(b * b + 8.0 * a)) / (2.0 * a)


def _mean_h2(V, F):
    from meshlap.geometry import vertex_mean_squared_edge_length

    h2 = vertex_mean_squared_edge_length(V, F)
    return float(h2[h2 > 0].mean()) if (h2 > 0).any() else 0.0


def _lam_arg(text):
    if text == "auto":
        return text
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected 'auto' or a positive number, got {text!r}")
    return value


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _modes_arg(text):
    try:
        modes = [int(t) for t in text.split(",") if t.strip()]
    except ValueError:
        modes = []
    if not modes or min(modes) < 0:
        raise argparse.ArgumentTypeError(f"expected mode indices >= 0 like 1,2,10, got {text!r}")
    return sorted(set(modes))


def _with_progress(total, desc):
    """``(steps, callback)``: a bar over ``total`` iterations fed by the library's callback."""
    steps = Progress(total, desc)
    return steps, (lambda i, P: steps.advance(f"iteration {i}")) if steps.shown else None


# --------------------------------------------------------------------------------------------
# smooth


def _check_smooth_args(args):
    if args.method == "implicit" and args.laplacian == "uniform":
        raise UsageError("--laplacian uniform: only with --method explicit or taubin "
                         "(implicit smoothing solves with the cotangent operator)")
    if args.laplacian == "uniform" and args.operator != "cotan":
        raise UsageError("--operator intrinsic: only with --laplacian cotan")
    if args.preserve_volume is not None and args.method != "implicit":
        raise UsageError(f"--preserve-volume: only with --method implicit ({args.method} "
                         "smoothing has no volume constraint; Taubin's μ step is what keeps "
                         "the volume there)")
    if args.preserve_volume and args.fix_boundary:
        raise UsageError("--preserve-volume: not with --fix-boundary (the fixed vertices hold "
                         "the scale; rescaling would move them)")


def _fix_boundary(args, rim, F):
    """``(fix, by_default)``: whether the boundary vertices are held, and whether by default.

    Smoothing an open mesh holds its boundary unless told otherwise. A free boundary contracts
    under every cotangent flow, fastest at its corners, whose Voronoi areas are small: on a flat
    5 × 5 grid the default implicit run (the operator refreshed, the area kept by rescaling)
    pinches the corner faces at iteration 6 of 10, the default explicit one diverges as the
    shrinking corners lower the moving mesh's stable step below λ, and even with the operator
    fixed explicit smoothing moves the corners by half the grid's side. Held, the boundary keeps
    the scale: the flow tends to the minimal surface it spans, and a flat mesh comes back as it
    was.
    ``--no-fix-boundary`` frees it, and so does ``--preserve-volume`` given on an open mesh (the
    area kept by rescaling needs the boundary free). A mesh whose every vertex lies on the
    boundary is left free: holding it would leave nothing to move.
    """
    from meshlap.topology import used_vertices

    inner = bool((used_vertices(F, len(rim)) & ~rim).any())
    if args.fix_boundary and not inner:
        raise UsageError(f"--fix-boundary: every vertex of {args.input} lies on its boundary; "
                         "holding them leaves nothing to smooth")
    if args.fix_boundary is not None:
        return bool(args.fix_boundary), False
    if args.preserve_volume or not rim.any() or not inner:
        return False, False
    return True, True


def _choose_lam(V, F, args):
    """``(lam, mu, info)``: the step(s) and how they compare with the stable step and h̄²."""
    from meshlap import smoothing

    stable = smoothing.stable_step(V, F, laplacian=args.laplacian, operator=args.operator)
    h2 = _mean_h2(V, F) if args.laplacian == "cotan" else None
    if args.lam != "auto":
        lam, rule = float(args.lam), "given"
    elif args.method == "explicit":
        lam, rule = STABLE_FRACTION * stable, "auto"
    elif args.method == "taubin":
        limit = taubin_pair_limit() / 2.0
        lam = STABLE_FRACTION * limit * stable
        rule = (f"auto: {STABLE_FRACTION:g} × the λ|μ pair's limit, {limit:.3f} × the stable "
                "step")
    else:
        lam, rule = IMPLICIT_H2 * h2, "auto"
    if args.method == "taubin":
        rule += f"; μ = {TAUBIN_RATIO:g} λ"
    mu = TAUBIN_RATIO * lam if args.method == "taubin" else None
    limit = {"explicit": 1.0, "taubin": taubin_pair_limit() / 2.0}.get(args.method)
    # stable_step is a safe bound, at most the true limit: past it, the true limit decides.
    if limit is not None and lam > limit * stable:
        true = smoothing.stable_step(V, F, laplacian=args.laplacian, operator=args.operator,
                                     exact=True)
        if lam > limit * true:
            warnings.warn(f"--lam: {lam:g} is {lam / true:.3g} × the stable limit {true:.4g}, "
                          f"beyond {args.method} smoothing's limit of {limit:.3g} ×: the finest "
                          "modes grow every step", stacklevel=1)
    info = {"lam": lam, "mu": mu, "rule": rule, "stable_step": stable,
            "lam_over_stable": lam / stable, "h2": h2,
            "lam_over_h2": lam / h2 if h2 else None}
    return lam, mu, info


def _lam_text(info):
    mu = f", μ = {info['mu']:.4g}" if info["mu"] is not None else ""
    h2 = (f", {info['lam_over_h2']:.3g} h̄² (h̄² = {info['h2']:.4g})"
          if info["lam_over_h2"] is not None else "")
    return (f"λ = {info['lam']:.4g}{mu} ({info['rule']}): {info['lam_over_stable']:.3g} × the "
            f"stable step {info['stable_step']:.4g}{h2}")


def _cmd_smooth(args):
    _check_smooth_args(args)
    check_output(args.output, force=args.force, suffixes=MESH_SUFFIXES)
    import numpy as np

    from meshlap import smoothing
    from meshlap.mesh import save_mesh
    from meshlap.metrics import enclosed_volume
    from meshlap.topology import boundary_edges, boundary_vertices

    V, F = load_sized(args.input)
    lam, mu, info = _choose_lam(V, F, args)
    rim = boundary_vertices(F, len(V))
    fix, by_default = _fix_boundary(args, rim, F)
    fixed = rim if fix else None
    n_fixed = int(rim.sum()) if fix else 0
    preserve = args.preserve_volume if args.preserve_volume is not None else True
    update = not args.fixed_operator
    steps, callback = _with_progress(args.iterations, f"{args.method} smoothing")
    try:
        if args.method == "explicit":
            P = smoothing.explicit(V, F, lam, args.iterations, laplacian=args.laplacian,
                                   update=update, fixed=fixed, callback=callback,
                                   operator=args.operator)
        elif args.method == "taubin":
            P = smoothing.taubin(V, F, lam, mu, args.iterations, laplacian=args.laplacian,
                                 update=update, fixed=fixed, callback=callback,
                                 operator=args.operator)
        else:
            P = smoothing.implicit(V, F, lam, args.iterations, preserve_volume=preserve,
                                   update=update, fixed=fixed, callback=callback,
                                   operator=args.operator)
    except smoothing.SmoothingError as exc:  # name the options, not the library's arguments
        text = str(exc).replace("update=False", "--fixed-operator")
        text = "--lam: " + text.removeprefix("lam: ")  # the step: --lam's, given or auto
        raise UsageError(text.replace("fixed vertices", "--fix-boundary")) from None
    finally:
        steps.close()
    save_mesh(args.output, P, F)
    closed = boundary_edges(F).size == 0
    v0 = enclosed_volume(V, F) if closed else None
    moved = float(np.linalg.norm(P - V, axis=1).max()) if len(V) else 0.0
    summary = {
        "input": args.input, "output": args.output, "method": args.method,
        "laplacian": args.laplacian, "operator": args.operator, "iterations": args.iterations,
        "update": update, **info,
        # the library does not rescale when vertices are fixed (they hold the scale)
        "preserve_volume": bool(preserve and not n_fixed) if args.method == "implicit" else None,
        "fix_boundary": fix, "fix_boundary_by_default": by_default,
        "fixed_vertices": n_fixed, "vertices": len(V), "max_displacement": moved,
        "volume_ratio": (enclosed_volume(P, F) / v0) if closed and v0 else None,
    }
    extra = f", {n_fixed} boundary vertices fixed" if fix else ""
    if by_default:
        extra += " (the default on an open mesh; --no-fix-boundary frees them)"
    if summary["volume_ratio"] is not None:
        extra += f", volume × {summary['volume_ratio']:.4g}"
    print_summary(args, summary,
                  f"wrote {args.output}: {args.method} smoothing ({_op_text(args)}), "
                  f"{args.iterations} iterations, {_lam_text(info)}; largest move "
                  f"{moved:.4g}{extra}")
    return 0


# --------------------------------------------------------------------------------------------
# denoise


def _set_arg(text):
    name, sep, value = text.partition("=")
    if not sep or not name.strip().isidentifier():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text!r}")
    try:
        parsed = ast.literal_eval(value.strip())
    except (ValueError, SyntaxError):
        parsed = value.strip()  # a word, e.g. ring=vertex
    return name.strip(), parsed


def _denoise_api():
    """``(blind_parameters, denoise)`` of :mod:`meshlap.denoise`, or a one-line UsageError."""
    from meshlap import denoise

    missing = [f for f in ("blind_parameters", "denoise") if not hasattr(denoise, f)]
    if missing:
        raise UsageError(f"denoise: this meshlap has no meshlap.denoise.{missing[0]} (the blind "
                         "parameter rule of section 7); update meshlap")
    return denoise.blind_parameters, denoise.denoise


def _plain(value):
    """A parameter value as JSON can hold it (numpy scalars, tuples)."""
    if hasattr(value, "item") and getattr(value, "ndim", 1) == 0:
        return value.item()
    if isinstance(value, tuple):
        return list(value)
    return value


def _paper_defaults(module, method, chosen):
    """The filter's own defaults that neither the blind rule nor --set chose (to print them)."""
    import inspect

    fns = {"sun2007": "sun2007", "bilateral": "bilateral_normal", "guided": "guided_normal"}
    if method not in fns:
        return {}
    fn = getattr(module, fns[method])
    return {name: p.default for name, p in inspect.signature(fn).parameters.items()
            if p.kind is p.KEYWORD_ONLY and name not in chosen and name != "neighbours"}


def _set_error(exc, given):
    """A ValueError of the library about a --set value, as a --set error (else unchanged)."""
    text = str(exc)
    name = text.partition(":")[0]
    if name in given:  # a word as typed (threshold=abc), a number as parsed
        value = given[name] if isinstance(given[name], str) else repr(given[name])
        return UsageError(f"--set {name}={value}: {text.partition(':')[2].strip()}")
    return exc


def _cmd_denoise(args):
    check_output(args.output, force=args.force, suffixes=MESH_SUFFIXES)
    _, denoise = _denoise_api()
    import numpy as np

    from meshlap import denoise as module
    from meshlap.mesh import save_mesh

    given = dict(args.set or [])
    V, F = load_sized(args.input)
    blind = module.blind_missing(V, F, args.method, given, operator=args.operator)
    params = {**blind, **given}
    steps = Progress(1, f"denoise ({args.method})")
    try:
        with steps.step(args.method):
            P = denoise(V, F, args.method, operator=args.operator, **params)
    except ValueError as exc:
        raise _set_error(exc, given) from None
    finally:
        steps.close()
    save_mesh(args.output, P, F)
    moved = float(np.linalg.norm(P - V, axis=1).max()) if len(V) else 0.0
    chosen = {k: _plain(v) for k, v in params.items()}
    defaults = {k: _plain(v) for k, v in _paper_defaults(module, args.method, params).items()}
    summary = {"input": args.input, "output": args.output, "method": args.method,
               "parameters": chosen, "blind": sorted(blind), "given": sorted(given),
               "defaults": defaults, "vertices": len(V), "max_displacement": moved}

    def listing(d):
        return ", ".join(f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}"
                         for k, v in d.items())

    parts = [f"blind rule: {listing(blind)}" if blind else "",
             f"given: {listing(given)}" if given else "",
             f"the method's defaults: {listing(defaults)}" if defaults else ""]
    print_summary(args, summary, f"wrote {args.output}: {args.method} denoising; "
                                 f"{'; '.join(x for x in parts if x)}; largest move {moved:.4g}")
    return 0


# --------------------------------------------------------------------------------------------
# eigen


def _mode_paths(output, modes):
    stem = os.path.splitext(output)[0]
    return [f"{stem}_mode{j}.png" for j in modes]


def _save_npz(path, **arrays):
    import numpy as np

    from meshlap._files import atomic_write

    def write(tmp):
        with open(tmp, "wb") as fh:  # a file object: np.savez would append .npz to a name
            np.savez(fh, **arrays)
            fh.flush()
            os.fsync(fh.fileno())

    atomic_write(path, write, make_parents=False)


def _cmd_eigen(args):
    check_output(args.output, force=args.force, suffixes=(".npz",))
    modes = args.png_modes or []
    if modes and max(modes) >= args.k:
        raise UsageError(f"--png-modes: mode {max(modes)} needs -k {max(modes) + 1} or more "
                         f"(modes are numbered from 0, the constant; -k is {args.k})")
    pngs = _mode_paths(args.output, modes)
    for png in pngs:
        check_output(png, force=args.force, suffixes=(".png",), what="mode PNG")
    views = _views(args.views)
    if modes:
        need_report_extra("--png-modes", REPORT_MODULES["render"])
        _check_cmap(args.cmap)
    if not 0 < args.percentile <= 100:
        raise UsageError(f"--percentile: must be in (0, 100], got {args.percentile:g}")
    import numpy as np

    from meshlap import spectral
    from meshlap._arrays import array_sha256

    V, F = load_sized(args.mesh)
    if args.k > len(V):
        raise UsageError(f"-k: {args.k} is more than the mesh's {len(V)} vertices")
    try:
        lam, Phi = spectral.eigenbasis(V, F, args.k, mass=args.mass,
                                       progress=sys.stderr.isatty(), operator=args.operator)
    except RuntimeError as exc:  # the basis failed its own check: not the user's input
        raise StepFailed(str(exc)) from None
    except MeshError as exc:  # e.g. unused vertices: name the file, not the library's array
        raise MeshError(f"{args.mesh}: {str(exc).removeprefix('V: ')}") from None
    residual, orthogonality = spectral.eigen_errors(V, F, lam, Phi, mass=args.mass,
                                                    operator=args.operator)
    steps = Progress(len(pngs), "eigen PNGs")
    shown = []
    try:
        if modes:
            from meshlap.report import figures

            for j, png in zip(modes, pngs, strict=True):
                with steps.step(f"mode {j}"):
                    title = f"φ{j}, λ = {lam[j]:.4g}"
                    clip = figures.field_figure(
                        [(V, F)], [Phi[:, j]], png, titles=[title], label="φ, 1/length",
                        views=views, cmap=args.cmap or "coolwarm", percentile=args.percentile,
                        symmetric=True, ncols=len(views))[title]
                    shown.append({"mode": j, "lam": float(lam[j]), "png": png, "clip": clip})
    finally:
        steps.close()
    sha = array_sha256(V, F)
    _save_npz(args.output, lam=lam, Phi=Phi, mesh_sha256=np.array(sha), mass=np.array(args.mass),
              operator=np.array(args.operator))
    summary = {"mesh": args.mesh, "output": args.output, "k": args.k, "mass": args.mass,
               "operator": args.operator,
               "vertices": len(V), "mesh_sha256": sha, "lam_min": float(lam[0]),
               "lam_max": float(lam[-1]), "residual": residual, "orthogonality": orthogonality,
               "pngs": pngs, "modes": shown}
    png_text = f"; {', '.join(pngs)}" if pngs else ""
    print_summary(args, summary,
                  f"wrote {args.output}: {args.k} eigenpairs of {len(V)} vertices ({args.mass} "
                  f"mass{', intrinsic operator' if args.operator != 'cotan' else ''}), λ from "
                  f"{lam[0]:.4g} to {lam[-1]:.4g}; max relative residual "
                  f"{residual:.2e}, ‖ΦᵀMΦ − I‖ {orthogonality:.2e}{png_text}")
    return 0


# --------------------------------------------------------------------------------------------
# the parsers


def _common_options(p):
    p.add_argument("--force", action="store_true", help="overwrite existing outputs")
    p.add_argument("--json", action="store_true", help="print what was chosen and written as "
                                                       "JSON")


def add_commands(add):
    """Add ``smooth``, ``denoise`` and ``eigen`` through ``add(name, help, *examples)``."""
    p = add("smooth", "smooth a mesh: explicit, implicit (Desbrun et al. 1999) or Taubin",
            "meshlap smooth scan.obj smooth.obj --method implicit --iterations 10",
            "meshlap smooth scan.ply out.ply --method explicit --lam auto --fix-boundary --json",
            "meshlap smooth bunny out.obj --method taubin --iterations 50")
    p.add_argument("input", metavar="IN", help="a mesh file or a dataset name")
    p.add_argument("output", metavar="OUT", help="the smoothed mesh, .obj or .ply")
    p.add_argument("--method", required=True, choices=("explicit", "implicit", "taubin"))
    p.add_argument("--lam", type=_lam_arg, default="auto", metavar="X|auto",
                   help="the step λ, a length² for cotan (dimensionless for uniform). auto "
                        "(default): explicit 0.9 × smoothing.stable_step; taubin μ = −1.06 λ "
                        "with λ at 0.9 × the pair's stable limit (≈ 0.63 × stable_step); "
                        "implicit h̄², the mean squared edge length. Printed with the "
                        "multiples of the stable step and of h̄²")
    p.add_argument("--iterations", type=_positive_int, default=10, metavar="N",
                   help="steps (Taubin: λ|μ pairs); default 10")
    p.add_argument("--preserve-volume", action=argparse.BooleanOptionalAction, default=None,
                   help="implicit only: rescale to the input's enclosed volume after each step "
                        "(default on a closed mesh); on an open mesh, to its surface area with "
                        "the boundary free (by default an open mesh's boundary is fixed "
                        "instead)")
    p.add_argument("--fix-boundary", action=argparse.BooleanOptionalAction, default=None,
                   help="boundary vertices do not move; default: on for an open mesh (a free "
                        "boundary contracts under the flow, its corners fastest), unless "
                        "--preserve-volume is given")
    p.add_argument("--laplacian", choices=("cotan", "uniform"), default="cotan",
                   help="cotan (default) or the uniform umbrella operator (explicit, taubin)")
    p.add_argument("--fixed-operator", action="store_true",
                   help="keep the input's operator every step (linear diffusion; the library's "
                        "update=False) instead of refreshing it from the moving mesh (the "
                        "curvature flow, the default)")
    p.add_argument("--operator", choices=("cotan", "intrinsic"), default="cotan",
                   help="cotan (default): the mesh's own triangles; intrinsic: the intrinsic "
                        "Delaunay Laplacian (no negative weights: for slivers, caps, "
                        "non-manifold edges); refreshed every step unless --fixed-operator")
    _common_options(p)
    p.set_defaults(func=_cmd_smooth)

    p = add("denoise", "denoise a mesh with parameters from the noisy mesh alone (the blind "
            "rule of section 7)",
            "meshlap denoise scan.obj clean.obj --method sun2007",
            "meshlap denoise scan.ply clean.ply --method bilateral --set normal_iterations=30",
            "meshlap denoise scan.obj clean.obj --method implicit --json")
    p.add_argument("input", metavar="IN", help="a mesh file or a dataset name")
    p.add_argument("output", metavar="OUT", help="the denoised mesh, .obj or .ply")
    p.add_argument("--method", required=True, choices=DENOISE_METHODS,
                   help="implicit: implicit smoothing; bilateral: bilateral normal filtering "
                        "(Zheng et al. 2011); sun2007: Sun et al. 2007; guided: guided normal "
                        "filtering (Zhang et al. 2015); spectral: projection on the first k "
                        "Laplace–Beltrami eigenvectors")
    p.add_argument("--set", action="append", type=_set_arg, metavar="NAME=VALUE",
                   help="set one parameter instead of its blind or default value (repeatable): "
                        "implicit lam, iterations; spectral k; sun2007 threshold, "
                        "normal_iterations, vertex_iterations, tangential, ring; bilateral and "
                        "guided sigma_s, normal_iterations, vertex_iterations, tangential, "
                        "sigma_c (bilateral also ring). Every run prints them all")
    p.add_argument("--operator", choices=("cotan", "intrinsic"), default="cotan",
                   help="cotan (default): the mesh's own triangles; intrinsic: the intrinsic "
                        "Delaunay Laplacian (no negative weights: for slivers, caps, "
                        "non-manifold edges); for implicit and spectral and their blind steps")
    _common_options(p)
    p.set_defaults(func=_cmd_denoise)

    p = add("eigen", "the k smallest Laplace–Beltrami eigenpairs (−Cφ = λMφ) to an npz",
            "meshlap eigen bunny.obj -k 100 -o bunny_eig.npz --png-modes 1,2,10",
            "meshlap eigen scan.ply -k 20 -o eig.npz --mass barycentric --json")
    p.add_argument("mesh", metavar="MESH", help="a mesh file or a dataset name")
    p.add_argument("-k", type=_positive_int, required=True, metavar="K",
                   help="number of eigenpairs, smallest first")
    p.add_argument("-o", "--output", required=True, metavar="OUT.npz",
                   help="npz with lam (k,), Phi (n, k) (ΦᵀMΦ = I), mesh_sha256 (of the float64 "
                        "V and int64 F bytes) and mass")
    p.add_argument("--png-modes", type=_modes_arg, metavar="J[,J...]",
                   help="render these modes (0 is the constant) to OUT_mode<J>.png, each on a "
                        "diverging map symmetric about 0 with a colour bar")
    p.add_argument("--mass", choices=("voronoi", "barycentric"), default="voronoi",
                   help="vertex areas of M (default voronoi)")
    p.add_argument("--operator", choices=("cotan", "intrinsic"), default="cotan",
                   help="cotan (default): the mesh's own triangles; intrinsic: the intrinsic "
                        "Delaunay Laplacian (no negative weights: for slivers, caps, "
                        "non-manifold edges)")
    p.add_argument("--views", default="iso", metavar="VIEW[,VIEW...]",
                   help="views of the PNGs: front, back, left, right, top, bottom, iso or "
                        "AZIMUTH/ELEVATION (default iso)")
    p.add_argument("--cmap", default=None, metavar="NAME",
                   help="matplotlib colormap of the PNGs (default coolwarm)")
    p.add_argument("--percentile", type=float, default=98.0, metavar="P",
                   help="colour range ±(the P-th percentile of |φ|), per mode (default 98)")
    _common_options(p)
    p.set_defaults(func=_cmd_eigen)
