"""Glue the report's notebooks share: named meshes with provenance, clip ranges, field figures.

This sits on top of the library (it imports ``datasets`` and ``render``); the math modules never
import it. A notebook calls a few of these and reads like its section of the report.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import datasets, results


@dataclass(frozen=True)
class NamedMesh:
    """A mesh with the name it was loaded by and its provenance record for ``results.json``."""

    name: str
    V: np.ndarray
    F: np.ndarray
    record: dict


def load_meshes(names):
    """Load meshes by name (see :func:`meshlap.datasets.load`), each with its provenance record.

    Parameters
    ----------
    names : iterable of str

    Returns
    -------
    list of NamedMesh, in the order given.
    """
    out = []
    for name in names:
        # A course mesh missing locally is fetched from the manifest (sha256-checked, cached).
        V, F = datasets.load(name, download=True)
        src = datasets.path(name)
        rec = results.mesh_record(
            name, V, F, source=str(src.name) if src is not None else "procedural",
            sha256=datasets.sha256(name),
        )
        out.append(NamedMesh(name, V, F, rec))
    return out


def _show_in_notebook(path):
    """Display a written PNG inline when running in a Jupyter kernel (headless runs too, so the
    exported HTML shows every figure); outside IPython do nothing."""
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
    except ImportError:
        return
    if get_ipython() is not None:
        display(Image(filename=str(path), width=900))


def save_figure(fig, path, dpi=200):
    """Save a matplotlib figure as PNG atomically (temp file in the same folder, then rename)."""
    import os
    import tempfile
    from pathlib import Path

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".png")
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight", facecolor="white")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def clip_range(values, percentile=98.0, symmetric=False):
    """Robust colour range of a field: the central ``percentile`` % of its finite values.

    The original coursework clipped every field to a fixed ±3 (or ±5); fields whose units depend
    on the mesh's scale (the uniform "curvature" has units of length) then show either as a flat
    colour or as a few saturated vertices. A per-mesh percentile range shows the structure of
    every field; the range is printed with each figure.

    Parameters
    ----------
    values : (n,) float array
    percentile : float
        Share of the values inside the range, in percent.
    symmetric : bool
        Return ``(-r, r)`` with ``r`` the ``percentile``-th percentile of ``|values|``, for signed
        fields such as Gaussian curvature, so that zero sits in the colormap's middle.

    Returns
    -------
    (lo, hi) : tuple of float, lo < hi
    """
    v = np.asarray(values, dtype=np.float64)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (0.0, 1.0)
    if symmetric:
        r = float(np.percentile(np.abs(v), percentile))
        r = r if r > 0 else 1.0
        return (-r, r)
    tail = (100.0 - percentile) / 2
    lo, hi = (float(x) for x in np.percentile(v, [tail, 100.0 - tail]))
    if not hi > lo:  # a constant field: widen it, staying finite even next to the float limit
        hi = float(np.nextafter(lo, np.inf)) if abs(lo) > 1e300 else lo + (abs(lo) or 1.0)
    return (lo, hi)


def _scaled(field, scale):
    """``(transformed field, inverse)``: the colour scale of a field, and the map back to units.

    "log" maps log10 of the positive values (zeros and negatives clamp to the smallest positive
    value); "asinh" maps asinh(field / s) with s the median of the nonzero |field| — linear near
    zero, logarithmic in both tails, for signed heavy-tailed fields such as Gaussian curvature.
    """
    f = np.asarray(field, dtype=np.float64)
    if scale == "linear":
        return f, lambda x: x
    if scale == "log":
        positive = f[np.isfinite(f) & (f > 0)]
        floor = positive.min() if positive.size else 1.0
        return np.log10(np.maximum(f, floor)), lambda x: 10.0**x
    if scale == "asinh":
        nonzero = np.abs(f[np.isfinite(f) & (f != 0)])
        s = float(np.median(nonzero)) if nonzero.size else 1.0
        return np.arcsinh(f / s), lambda x: s * np.sinh(x)
    raise ValueError(f"scale must be 'linear', 'log' or 'asinh', not {scale!r}")


def _is_constant(field):
    f = np.asarray(field, dtype=np.float64)
    f = f[np.isfinite(f)]
    return f.size > 0 and np.ptp(f) <= 1e-9 * max(float(np.abs(f).max()), 1e-300)


def field_figure(meshes, fields, path, *, views=("front",), label, cmap="viridis",
                 percentile=98.0, symmetric=False, scale="linear", ncols=4, size=(520, 520),
                 suptitle=None, clips=None, fontsize=13):
    """A grid of meshes coloured by a scalar field, each clipped to its own percentile range.

    Parameters
    ----------
    meshes : list of NamedMesh
    fields : list of (n_i,) arrays, one per mesh
    path : path-like
        PNG to write (atomically).
    views : tuple of str
        Named camera views (see :func:`meshlap.render.render`); each mesh is shown in each view.
    label : str
        Colour-bar label; each panel's title gives the mesh and its clip range (in the field's
        units, whatever the scale).
    percentile, symmetric
        The clip range of each mesh (see :func:`clip_range`), taken on the scaled field.
    scale : {"linear", "log", "asinh"}
        Colour scale. Curvature fields are heavy-tailed: on a linear scale a few large values
        leave most of a mesh in one colour. "log" suits positive fields (mean curvature),
        "asinh" signed ones (Gaussian curvature, with ``symmetric=True``).
    clips : list of (lo, hi), optional
        Explicit ranges in the field's units, one per mesh, instead of the percentile ranges (to
        show several fields on one scale); only with ``scale="linear"``.

    Returns
    -------
    dict name -> [lo, hi], the clip range used for each mesh, in the field's units.
    """
    from . import render

    if clips is not None and scale != "linear":
        raise ValueError("explicit clips go with scale='linear'")
    scaled = [_scaled(f, scale) for f in fields]
    if clips is None:
        clips = [clip_range(t, percentile, symmetric) for t, _ in scaled]
    images, titles, ranges = [], [], {}
    for m, field, (t, inverse), (lo, hi) in zip(meshes, fields, scaled, clips, strict=True):
        ranges[m.name] = [float(inverse(lo)), float(inverse(hi))]
        name = m.name.split("/")[-1].removeprefix("procedural:")  # short enough for a cell
        if _is_constant(field):  # a widened range would colour rounding noise
            rng = f"constant {results.format_number(float(np.nanmax(field)))}"
        else:
            rng = "[{}, {}]".format(*(results.format_number(x) for x in ranges[m.name]))
        for view in views:
            images.append(render.render(m.V, m.F, t, view=view, size=size, clip=(lo, hi),
                                        cmap=cmap))
            # Two short lines: the mesh, then the view and the clip range.
            titles.append(f"{name}\n{view} · {rng}" if len(views) > 1 else f"{name}\n{rng}")
    suffix = {"linear": "", "log": ", log scale", "asinh": ", asinh scale"}[scale]
    if len({tuple(c) for c in clips}) == 1 and scale == "linear":  # one range: print numbers
        colorbar = dict(cmap=cmap, clip=tuple(clips[0]), label=label)
    elif symmetric:
        colorbar = dict(cmap=cmap, clip=(-1.0, 1.0), label=label + suffix, ticks=[-1.0, 0.0, 1.0],
                        ticklabels=["negative", "0", "positive"])
    else:
        colorbar = dict(cmap=cmap, clip=(0.0, 1.0), label=label + suffix, ticks=[0.0, 1.0],
                        ticklabels=["low", "high"])
    render.panel(images, ncols=min(ncols, len(images)), titles=titles, suptitle=suptitle,
                 colorbar=colorbar, path=path, fontsize=fontsize)
    _show_in_notebook(path)
    return ranges
