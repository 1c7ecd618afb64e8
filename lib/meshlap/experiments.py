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


def field_figure(meshes, fields, path, *, views=("front",), label, cmap="viridis",
                 percentile=98.0, symmetric=False, ncols=4, size=(520, 520), suptitle=None,
                 clips=None, fontsize=13):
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
        Colour-bar label; each panel's title gives the mesh and its clip range.
    clips : list of (lo, hi), optional
        Explicit ranges, one per mesh, instead of the percentile ranges (to show two fields
        on one scale).

    Returns
    -------
    dict name -> [lo, hi], the clip range used for each mesh (for the results file).
    """
    from . import render

    images, titles, ranges = [], [], {}
    if clips is None:
        clips = [clip_range(f, percentile, symmetric) for f in fields]
    for m, field, (lo, hi) in zip(meshes, fields, clips, strict=True):
        ranges[m.name] = [lo, hi]
        for view in views:
            images.append(render.render(m.V, m.F, field, view=view, size=size, clip=(lo, hi),
                                        cmap=cmap))
            # Two short lines: the mesh, then the view and the clip range.
            rng = f"[{results.format_number(lo)}, {results.format_number(hi)}]"
            name = m.name.split("/")[-1].removeprefix("procedural:")  # short enough for a cell
            titles.append(f"{name}\n{view} · {rng}" if len(views) > 1 else f"{name}\n{rng}")
    if len({tuple(c) for c in clips}) == 1:  # one range for every panel: print its numbers
        colorbar = dict(cmap=cmap, clip=tuple(clips[0]), label=label)
    else:
        colorbar = dict(cmap=cmap, clip=(0.0, 1.0), label=label, ticks=[0.0, 1.0],
                        ticklabels=["low", "high"])
    render.panel(images, ncols=min(ncols, len(images)), titles=titles, suptitle=suptitle,
                 colorbar=colorbar, path=path, fontsize=fontsize)
    _show_in_notebook(path)
    return ranges
