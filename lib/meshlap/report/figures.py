"""Figures for the report: panels of rendered meshes with titles and colour bars, PNG files.

``panel`` lays frames from :func:`meshlap.report.render.render` out as one print-resolution
figure; ``field_figure`` is the report's standard "meshes coloured by a field" figure built on
it (a numeric colour bar under every panel, the field and its colour scale in a line beneath);
``save_png`` and ``save_figure`` write images atomically. Everything is placed in pixels at
the figure's dpi, so a panel's size on the page is known before it is drawn.

The rules a figure must meet on the page (inside the text block, labels of 7 pt or more once
scaled to its printed width, numeric ticks, the scale named) are checked on the built PDF by
:mod:`meshlap.report.layout`; to make that possible every PNG written here records its dpi and
smallest font (:data:`PNG_DPI_KEY`, :data:`PNG_FONT_KEY`). ``view_towards`` and ``crop_around``
help a figure show what it is about (a hole that a fixed view would hide).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from meshlap._files import atomic_write
from meshlap.report.colors import (
    NAN_GREY,
    SCALES,
    check_clip,
    clip_range,
    cmap_of,
    is_constant,
    scaled,
)
from meshlap.report.experiments import NamedMesh
from meshlap.report.render import render
from meshlap.report.results import format_number
from meshlap.validation import validate

__all__ = ["panel", "field_figure", "colorbar_ticks", "crop_around", "view_towards",
           "min_font_points", "save_png", "save_figure", "show_in_notebook", "join_grids",
           "side_by_side"]


def save_png(path, rgba):
    """Write an (h, w, 3|4) uint8 image as PNG atomically (temporary file, then rename)."""
    from PIL import Image

    img = np.asarray(rgba)
    if img.dtype != np.uint8 or img.ndim != 3 or img.shape[2] not in (3, 4):
        raise ValueError(f"save_png needs an (h, w, 3|4) uint8 image, got {img.dtype} {img.shape}")
    return atomic_write(path, lambda tmp: Image.fromarray(img).save(tmp, format="PNG"))


def _as_image(item, size):
    if isinstance(item, np.ndarray) and item.ndim == 3:
        img = item
    elif isinstance(item, dict):
        kw = dict(item)
        V, F = kw.pop("V"), kw.pop("F")
        kw.setdefault("size", size)
        img = render(V, F, colors=kw.pop("colors", None), **kw)
    elif isinstance(item, (tuple, list)) and 2 <= len(item) <= 4:
        V, F, *rest = item
        colors = rest[0] if rest else None
        kw = dict(rest[1]) if len(rest) > 1 else {}
        kw.setdefault("size", size)
        img = render(V, F, colors=colors, **kw)
    else:
        raise ValueError(
            "panel items must be images (h, w, 3|4) or specs (V, F[, colors[, kwargs]]) or dicts "
            f"with V and F, got {type(item).__name__}"
        )
    img = np.asarray(img)
    if img.dtype != np.uint8:
        img = np.clip(np.rint(np.asarray(img, dtype=np.float64) * 255), 0, 255).astype(np.uint8)
    if img.shape[2] == 4:  # onto the white page
        a = img[..., 3:].astype(np.float64) / 255.0
        img = np.rint(img[..., :3] * a + 255.0 * (1.0 - a)).astype(np.uint8)
    return img


def panel(
    items,
    *,
    ncols=None,
    titles=None,
    suptitle=None,
    colorbar=None,
    size=(600, 600),
    path=None,
    dpi=200,
    fontsize=11,
    colorbars=None,
    footer=None,
):
    """Compose rendered meshes into one figure: a grid of images, titles and a colour bar.

    Each cell is ``size`` pixels and images are shown pixel for pixel when saved at ``dpi``,
    so the PNG is sharp: its width is ``ncols * size[0]`` plus the colour bar strip, its height
    ``nrows * size[1]`` plus title strips.

    Parameters
    ----------
    items : sequence
        Each an image ((h, w, 3|4) uint8, e.g. from :func:`render`; transparent pixels show the
        white page), a spec ``(V, F)``, ``(V, F, colors)`` or ``(V, F, colors, render_kwargs)``,
        or a dict ``dict(V=..., F=..., colors=..., **render_kwargs)``; specs are rendered at
        ``size`` unless their kwargs say otherwise.
    ncols : int, optional
        Default: all in one row up to 4, then rows of 4.
    titles : sequence of str, optional
        One per item, above it.
    suptitle : str, optional
    colorbar : dict, optional
        ``dict(cmap="viridis", clip=(lo, hi), label="H", extend="neither", ticks=None,
        ticklabels=None)`` (``ticklabels`` replaces the numbers, e.g. ``["low", "high"]``): a
        vertical colour bar on the right whose ends are ``lo`` and ``hi`` (the clipped range the
        images were coloured with). ``extend="both"`` draws pointed ends to say values beyond
        were clipped. ``ticks`` default to five evenly spaced values from lo to hi.
    colorbars : sequence of dict or None, optional
        One per item: a horizontal colour bar under that image,
        ``dict(cmap=..., clip=(lo, hi), ticks=[...], ticklabels=[...])`` with the ticks at
        positions in ``clip`` (e.g. from :func:`colorbar_ticks`, numbers in the field's units).
        For panels with ranges of their own, where one shared bar could only say "low, high".
    footer : str, optional
        One centred line under the grid (the field and its colour scale).
    size : (width, height)
        Pixels per cell.
    path : str or Path, optional
        Save as PNG at ``dpi`` (atomically).
    dpi : int
    fontsize : float
        Title size in points; the suptitle is 1.2 times larger.

    Returns
    -------
    fig : matplotlib.figure.Figure
        Not registered with pyplot (so figures made in a loop are freed); in a notebook it shows
        as a cell's last expression or with ``display(fig)``.
    """
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    items = list(items)
    if not items:
        raise ValueError("panel needs at least one item")
    n = len(items)
    if titles is not None and len(titles) != n:
        raise ValueError(f"panel got {n} items but {len(titles)} titles")
    if colorbars is not None and len(colorbars) != n:
        raise ValueError(f"panel got {n} items but {len(colorbars)} colorbars")
    ncols = int(ncols) if ncols else min(n, 4)
    nrows = math.ceil(n / ncols)
    images = [_as_image(item, size) for item in items]
    cw, ch = (int(s) for s in size)

    pt = dpi / 72.0  # pixels per point
    # Room for the tallest title: 1.25 line heights a line, plus some air.
    lines = max((str(t).count("\n") + 1 for t in titles if t), default=1) if titles else 1
    title_px = math.ceil((1.25 * lines + 0.75) * fontsize * pt) if titles is not None else 0
    sup_px = math.ceil(2.4 * fontsize * pt) if suptitle else 0
    # a horizontal bar 0.7 em thick, then its tick labels (0.9 em) and some air
    cbar_px = math.ceil(3.0 * fontsize * pt) if colorbars is not None else 0
    foot_px = math.ceil(1.8 * fontsize * pt) if footer else 0
    margin = math.ceil(6 * pt)
    row_h = ch + title_px + cbar_px
    grid_w, grid_h = ncols * cw, nrows * row_h
    H = grid_h + sup_px + foot_px + 2 * margin
    fig = Figure(figsize=(1, 1), dpi=dpi, facecolor="white")

    # every element is placed in pixels; place(W) converts to figure fractions once the width
    # (which depends on the colour bar's measured labels) is known
    rects = []
    for k, img in enumerate(images):
        row, col = divmod(k, ncols)
        x0 = margin + col * cw
        y_top = margin + sup_px + row * row_h + title_px
        ax = fig.add_axes([0, 0, 1, 1])
        ax.imshow(img, interpolation="antialiased")
        ax.set_axis_off()
        rects.append((ax, (x0, y_top, cw, ch)))
        if titles is not None and titles[k]:
            t = fig.text(0, 0, titles[k], ha="center", va="bottom", fontsize=fontsize)
            rects.append((t, (x0 + cw / 2, y_top - 0.2 * title_px)))
        if colorbars is not None and colorbars[k]:
            bar_rect = (x0 + 0.12 * cw, y_top + ch, 0.76 * cw, 0.7 * fontsize * pt)
            rects.append(_panel_colorbar(fig, colorbars[k], fontsize, bar_rect))
    if footer:
        t = fig.text(0, 0, footer, ha="center", va="bottom", fontsize=fontsize)
        rects.append((t, "footer"))
    if suptitle:
        t = fig.text(
            0, 0, suptitle, ha="center", va="top", fontsize=1.2 * fontsize, fontweight="bold"
        )
        rects.append((t, None))
    bar = None
    if colorbar:
        cb = dict(colorbar)
        lo, hi = check_clip(cb["clip"])
        bar_h = 0.8 * (grid_h - title_px)
        bar_rect = (
            margin + grid_w + 2 * pt * fontsize / 3,
            margin + sup_px + title_px + 0.1 * (grid_h - title_px),
            1.2 * fontsize * pt,
            bar_h,
        )
        cax = fig.add_axes([0, 0, 1, 1])
        rects.append((cax, bar_rect))
        ticks = cb.get("ticks")
        ticks = np.linspace(lo, hi, 5) if ticks is None else np.asarray(ticks, dtype=float)
        mappable = ScalarMappable(Normalize(lo, hi), cmap_of(cb.get("cmap", "viridis")))
        bar = fig.colorbar(mappable, cax=cax, extend=cb.get("extend", "neither"), ticks=ticks)
        bar.ax.tick_params(labelsize=0.9 * fontsize)
        if cb.get("ticklabels") is not None:  # e.g. ["low", "high"] for per-panel ranges
            bar.ax.set_yticklabels(list(cb["ticklabels"]))
        else:
            bar.ax.yaxis.set_major_formatter(_tick_formatter(ticks))
        if cb.get("label"):
            bar.set_label(cb["label"], fontsize=fontsize)

    def place(W):
        fig.set_size_inches(W / dpi, H / dpi)
        for obj, r in rects:
            if r is None:  # the suptitle
                obj.set_position((0.5, 1 - (margin + 0.15 * sup_px) / H))
            elif r == "footer":
                obj.set_position((0.5, (margin + 0.2 * foot_px) / H))
            elif len(r) == 2:
                obj.set_position((r[0] / W, 1 - r[1] / H))
            else:
                x, y, w, h = r
                obj.set_position([x / W, 1 - (y + h) / H, w / W, h / H])

    W = grid_w + 2 * margin
    place(W)
    if bar is not None:
        # widen the figure until the colour bar's ticks and label fit inside it
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = FigureCanvasAgg(fig)
        for _ in range(3):
            extent = bar.ax.get_tightbbox(canvas.get_renderer())
            overflow = math.ceil(extent.x1 - (W - margin))
            if overflow <= 0:
                break
            W += overflow
            place(W)
    if path is not None:
        _write(fig, path, dpi=dpi, tight=False)
    return fig


def _panel_colorbar(fig, spec, fontsize, rect):
    """A horizontal colour bar under one panel, numeric ticks below it; returns (axes, rect)."""
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    lo, hi = check_clip(spec["clip"])
    cax = fig.add_axes([0, 0, 1, 1])
    mappable = ScalarMappable(Normalize(lo, hi), cmap_of(spec.get("cmap", "viridis")))
    ticks = spec.get("ticks")
    ticks = [lo, hi] if ticks is None else list(ticks)
    bar = fig.colorbar(mappable, cax=cax, orientation="horizontal", ticks=ticks)
    bar.ax.tick_params(labelsize=0.9 * fontsize, length=0.3 * fontsize, pad=0.15 * fontsize)
    labels = spec.get("ticklabels")
    if labels is None:
        bar.ax.xaxis.set_major_formatter(_tick_formatter(ticks))
    else:
        bar.ax.set_xticklabels(list(labels))
    # End labels stay over the bar, so neighbouring panels' numbers never touch.
    tick_labels = bar.ax.get_xticklabels()
    if len(tick_labels) > 1:
        tick_labels[0].set_horizontalalignment("left")
        tick_labels[-1].set_horizontalalignment("right")
    minor = spec.get("minor", ())
    if len(minor):  # unlabelled ticks (1, 2, 5 × 10^k on a log bar): the scale between labels
        bar.ax.set_xticks(list(minor), minor=True)
        bar.ax.tick_params(which="minor", length=0.2 * fontsize, width=0.5)
    for m in spec.get("marks", ()):  # reference values: a line across the bar
        bar.ax.axvline(m, color="black", lw=1.6)
    bar.outline.set_linewidth(0.5)
    return cax, rect


def colorbar_ticks(lo, hi, inverse, *, count=3):
    """Ticks for a colour bar on a transformed scale: ``(positions, labels)``.

    ``count`` positions spread evenly over ``[lo, hi]`` (the transformed range) are mapped back to
    the field's units by ``inverse``, rounded to two significant digits (inwards at the two ends,
    so no tick leaves the bar), and placed where those round numbers fall on the bar. The labels
    are numbers in the field's units (:func:`format_number`), never words.
    """
    grid = np.linspace(lo, hi, 4001)
    values = inverse(grid)
    targets = inverse(np.linspace(lo, hi, count))
    rounded = []
    for k, v in enumerate(targets):
        r = float(f"{v:.2g}") if v != 0 else 0.0
        if k == 0 and r < values[0]:
            r = _nudge(v, up=True)
        elif k == count - 1 and r > values[-1]:
            r = _nudge(v, up=False)
        rounded.append(r)
    rounded = sorted(set(rounded))
    positions = np.interp(rounded, values, grid)
    labels = [format_number(r, sig=2) for r in rounded]
    return [float(p) for p in positions], labels


def log_minor_ticks(lo, hi, inverse):
    """Positions on a log bar ``[lo, hi]`` of the values 1, 2 and 5 × 10^k inside it."""
    vlo, vhi = sorted((float(inverse(lo)), float(inverse(hi))))
    if not vlo > 0:
        return []
    k0, k1 = math.floor(math.log10(vlo)), math.ceil(math.log10(vhi))
    values = [m * 10.0**k for k in range(k0, k1 + 1) for m in (1, 2, 5)]
    values = [v for v in values if vlo < v < vhi]
    return [float(np.log10(v)) for v in values]


def _nudge(v, *, up):
    """``v`` rounded to two significant digits towards +inf (up) or -inf."""
    if v == 0:
        return 0.0
    e = math.floor(math.log10(abs(v))) - 1
    q = v / 10.0**e
    return (math.ceil(q) if up else math.floor(q)) * 10.0**e


def view_towards(V, F, points):
    """A camera (azimuth, elevation) in degrees, for :func:`meshlap.report.render.render`'s
    ``view=``, that shows ``points`` (e.g. a mesh's boundary vertices): from the side they lie
    on, seen from the centre of ``V`` (a hole in a closed-looking mesh); when they surround the
    centre (a disc's rim), along the mesh's mean normal instead. Elevation stays within ±80°."""
    V, F = validate(V, F)
    d = np.mean(np.asarray(points, dtype=np.float64), axis=0) - V.mean(axis=0)
    if np.linalg.norm(d) < 0.1 * np.linalg.norm(np.ptp(V, axis=0)):
        from meshlap.geometry import face_normals

        d = face_normals(V, F, normalize=False).sum(axis=0)
    if not np.linalg.norm(d) > 0:
        return (0.0, 0.0)
    d = d / np.linalg.norm(d)
    az = math.degrees(math.atan2(d[0], d[2]))
    el = math.degrees(math.asin(float(np.clip(d[1], -1.0, 1.0))))
    return (round(az, 1), round(float(np.clip(el, -80.0, 80.0)), 1))


def crop_around(V, F, points, *, factor=2.5):
    """The part of a mesh near ``points`` (e.g. a small hole's boundary), to show it large.

    Keeps the faces whose three vertices lie within ``factor`` times the points' radius (their
    largest distance from their centroid) of that centroid; returns ``(V_sub, F_sub, kept)`` with
    ``kept`` the indices into ``V`` of the sub-mesh's vertices, so a field ``f`` becomes
    ``f[kept]``. Points that surround the mesh (a disc's rim) keep all of it.
    """
    V, F = validate(V, F)
    P = np.asarray(points, dtype=np.float64)
    centre = P.mean(axis=0)
    radius = factor * max(float(np.max(np.linalg.norm(P - centre, axis=1))), 1e-12)
    near = np.linalg.norm(V - centre, axis=1) <= radius
    faces = F[np.all(near[F], axis=1)]
    kept = np.unique(faces)
    remap = np.full(len(V), -1, dtype=np.int64)
    remap[kept] = np.arange(len(kept))
    return V[kept], remap[faces], kept


def min_font_points(fig):
    """The smallest font size (points, at the figure's own scale) of any visible text."""
    from matplotlib.text import Text

    sizes = [t.get_fontsize() for t in fig.findobj(Text) if t.get_visible() and t.get_text()]
    return float(min(sizes)) if sizes else None


#: PNG text keys that say, for the layout check, at what scale a figure's text was drawn.
PNG_DPI_KEY, PNG_FONT_KEY = "meshlap:dpi", "meshlap:min_font_pt"


def _write(fig, path, *, dpi, tight):
    """Save ``fig`` as PNG atomically, recording its dpi and smallest font in the PNG's text
    chunks, so a test can compute each label's size on the printed page."""
    font = min_font_points(fig)
    meta = {PNG_DPI_KEY: str(dpi)}
    if font is not None:
        meta[PNG_FONT_KEY] = f"{font:.3f}"
    atomic_write(path, lambda tmp: fig.savefig(
        tmp, dpi=dpi, format="png", facecolor="white", metadata=meta,
        **({"bbox_inches": "tight"} if tight else {})))
    return Path(path)


def _tick_formatter(ticks):
    """One number of decimals for all ticks: the fewest that show each tick exactly, at most
    one more than the tick spacing needs (so 0.033, 0.071, 0.110 and -3.0, -1.5, 0.0)."""
    from matplotlib.ticker import FuncFormatter

    ticks = np.asarray(ticks, dtype=float)
    span = float(np.ptp(ticks)) if ticks.size > 1 else abs(float(ticks[0])) if ticks.size else 1.0
    step = span / max(ticks.size - 1, 1) or 1.0
    cap = int(np.clip(1 - math.floor(math.log10(step)), 0, 8))
    scale = max(float(np.abs(ticks).max()), 1e-300) if ticks.size else 1.0
    decimals = next(
        (d for d in range(cap + 1) if np.all(np.abs(np.round(ticks, d) - ticks) <= 1e-9 * scale)),
        cap,
    )

    def fmt(x, _pos):
        text = f"{x:.{decimals}f}"
        if float(text) == 0:
            text = text.lstrip("-")  # no "-0.0"
        return text.replace("-", "\u2212")

    return FuncFormatter(fmt)


def show_in_notebook(path):
    """Display a written PNG inline when running in a Jupyter kernel (headless runs too, so the
    exported HTML shows every figure); outside IPython do nothing."""
    try:
        from IPython import get_ipython
        from IPython.display import Image, display
    except ImportError:
        return
    if get_ipython() is not None:
        display(Image(filename=str(path), width=900))


def join_grids(grids, *, ncols):
    """Several row-major grids of ``ncols`` columns set side by side: ``(items, titles)``.

    Each grid is ``(items, titles)`` with the same number of rows; row ``r`` of the result is
    row ``r`` of the first grid, then of the second, and so on, so :func:`panel` with
    ``ncols=len(grids) * ncols`` draws them next to each other in one figure (one print scale,
    one set of rows: what two meshes under the same settings need to be compared).
    """
    ncols = int(ncols)
    if ncols < 1 or not grids:
        raise ValueError(f"ncols: need at least one grid and one column, got {len(grids)} "
                         f"grids of {ncols}")
    rows = {len(items) for items, _ in grids}
    if len(rows) != 1 or rows.pop() % ncols or any(len(t) != len(i) for i, t in grids):
        raise ValueError("grids: every grid needs the same number of full rows, and one title "
                         "per item")
    nrows = len(grids[0][0]) // ncols
    items, titles = [], []
    for r in range(nrows):
        for grid_items, grid_titles in grids:
            items += grid_items[r * ncols:(r + 1) * ncols]
            titles += grid_titles[r * ncols:(r + 1) * ncols]
    return items, titles


def side_by_side(grids, path, *, ncols, names, size=(420, 420), fontsize=14):
    """One figure of several grids (:func:`join_grids`) under the line "a and b (left to right)".

    At the defaults two grids of three 420-pixel columns print their 14 pt titles at 7.25 pt
    across a 16.6 cm text block: a title line fits about 17 characters of its panel.
    """
    items, titles = join_grids(grids, ncols=ncols)
    return panel(items, ncols=len(grids) * int(ncols), titles=titles, size=size,
                 fontsize=fontsize, path=path, suptitle=" and ".join(names) + " (left to right)")


def save_figure(fig, path, *, dpi=200):
    """Save a matplotlib figure (a plot or a schematic) as PNG atomically; returns the path."""
    path = _write(fig, path, dpi=dpi, tight=True)
    show_in_notebook(path)
    return path


def field_figure(meshes, fields, path, *, label, titles=None, views=("front",), cmap="viridis",
                 percentile=98.0, symmetric=False, scale="linear", floor=None, ncols=4,
                 size=(520, 520), suptitle=None, clips=None, fontsize=15, view_titles=None,
                 marks=None, nan_color=None):
    """A grid of meshes coloured by a scalar field, each clipped to its own percentile range.

    Every panel has a colour bar of its own under it, with numeric ticks in the field's units
    (on a log or asinh scale the ticks sit where those numbers fall), and the panel's title is
    the mesh's name (and the view, when there are several). One line under the grid names the
    field and the colour scale; the report's caption should name the scale too.

    Print size: at the defaults (four 520-pixel cells at 200 dpi, 15 pt titles, 13.5 pt ticks)
    a figure set 100 % of a 16.6 cm text block prints its smallest label at about 7.3 pt; the
    PNG records its dpi and smallest font (see :func:`min_font_points`), so the report's layout
    test computes that size for every figure. Fewer columns print larger; more than four need a
    larger ``fontsize``. A bar gets three numeric ticks, or its two ends when three would not fit.

    Parameters
    ----------
    meshes : list of NamedMesh or of (V, F) pairs
    fields : list of (n_i,) arrays, one per mesh
    path : path-like
        PNG to write (atomically).
    label : str
        What the field is, printed under the grid with the scale's name (matplotlib mathtext
        between ``$`` signs is rendered, e.g. ``"$H_u = \\frac{1}{2}\\Vert L_u x\\Vert$"``).
    titles : list of str, optional
        One panel title per mesh; default the meshes' short names (NamedMesh.short_name).
    views : tuple of str or (azimuth, elevation)
        Camera views (see :func:`meshlap.report.render.render`); each mesh is shown in each view.
    view_titles : list, optional
        One view per mesh instead of ``views`` (a view that shows what the figure is about,
        e.g. the side a boundary faces).
    percentile, symmetric
        The clip range of each mesh (see :func:`clip_range`), taken on the scaled field.
    scale : {"linear", "log", "asinh"}
        Colour scale. Curvature fields are heavy-tailed: on a linear scale a few large values
        leave most of a mesh in one colour. "log" suits positive fields (mean curvature),
        "asinh" signed ones (Gaussian curvature, with ``symmetric=True``).
    floor : float or list of float, optional
        Smallest value a log scale shows (see :func:`meshlap.report.colors.scaled`), one for all
        meshes or one each: set it above round-off (e.g. 1e-8 of each mesh's maximum) so that
        1e-14 noise on a flat mesh is not coloured as structure; the caption should say so.
    clips : list of (lo, hi), optional
        Explicit ranges in the field's units, one per mesh, instead of the percentile ranges (to
        show several fields on one scale); only with ``scale="linear"``.
    marks : list of float, or list of lists (one per mesh), optional
        Reference values in the field's units, drawn as a black line across each colour bar
        whose range holds them (e.g. the ¼ of a regular patch, or the ± linear width of an
        asinh scale); the caption should say what they mark.
    nan_color : (3,) float in [0, 1], optional
        Colour of NaN values (default mid grey, :data:`meshlap.report.colors.NAN_GREY`); the
        caption should name it.

    Returns
    -------
    dict title -> [lo, hi], the clip range used for each mesh, in the field's units.
    """
    if clips is not None and scale != "linear":
        raise ValueError("explicit clips go with scale='linear'")
    if titles is None:
        titles = [m.short_name for m in meshes]
    if len(titles) != len(meshes):
        raise ValueError(f"titles: {len(titles)} for {len(meshes)} meshes")
    if view_titles is not None and len(view_titles) != len(meshes):
        raise ValueError(f"view_titles: {len(view_titles)} for {len(meshes)} meshes")
    floors = list(floor) if np.ndim(floor) == 1 else [floor] * len(fields)
    if len(floors) != len(fields):
        raise ValueError(f"floor: {len(floors)} values for {len(fields)} fields")
    transformed = [scaled(f, scale, floor=lo) for f, lo in zip(fields, floors, strict=True)]
    if clips is None:
        clips = [clip_range(t, percentile=percentile, symmetric=symmetric) for t, _ in transformed]
    if marks is None or all(np.ndim(x) == 0 for x in marks):
        marks = [list(marks or ())] * len(fields)
    if len(marks) != len(fields):
        raise ValueError(f"marks: {len(marks)} lists for {len(fields)} fields")
    images, panel_titles, bars, ranges = [], [], [], {}
    for k, (m, name, field, (t, inverse), (lo, hi)) in enumerate(
            zip(meshes, titles, fields, transformed, clips, strict=True)):
        V, F = (m.V, m.F) if isinstance(m, NamedMesh) else m
        ranges[name] = [float(inverse(lo)), float(inverse(hi))]
        if is_constant(field):  # a widened range would colour rounding noise
            value = format_number(float(np.nanmax(field)))
            bar = dict(cmap=cmap, clip=(lo, hi), ticks=[(lo + hi) / 2],
                       ticklabels=[f"constant {value}"])
        else:
            ticks, labels = colorbar_ticks(lo, hi, inverse)
            # about 0.6 em a character at 0.9 of the title size, against 76 % of the cell
            fits = lambda labels: (sum(len(x) + 2 for x in labels)  # noqa: E731
                                   * 0.54 * fontsize * 200 / 72 <= 0.76 * size[0])
            if not fits(labels):
                ticks, labels = colorbar_ticks(lo, hi, inverse, count=2)
                if symmetric and lo < 0 < hi and fits(labels + ["0"]):  # keep the zero
                    ticks, labels = [ticks[0], float(np.interp(0.0, inverse(np.linspace(
                        lo, hi, 4001)), np.linspace(lo, hi, 4001))), ticks[1]], \
                        [labels[0], "0", labels[1]]
            bar = dict(cmap=cmap, clip=(lo, hi), ticks=ticks, ticklabels=labels)
            if scale == "log":
                bar["minor"] = log_minor_ticks(lo, hi, inverse)
            grid = np.linspace(lo, hi, 4001)  # where each mark's value falls on the bar
            values = inverse(grid)
            bar["marks"] = [float(np.interp(v, values, grid)) for v in marks[k]
                            if min(values[0], values[-1]) <= v <= max(values[0], values[-1])]
        mesh_views = [view_titles[k]] if view_titles is not None else list(views)
        for view in mesh_views:
            images.append(render(V, F, colors=t, view=view, size=size, clip=(lo, hi), cmap=cmap,
                                 nan_color=NAN_GREY if nan_color is None else nan_color))
            panel_titles.append(f"{name}, {view}" if len(mesh_views) > 1 and isinstance(view, str)
                                else name)
            bars.append(bar)
    footer = f"{label} ({SCALES[scale]})"
    panel(images, ncols=min(ncols, len(images)), titles=panel_titles, suptitle=suptitle,
          colorbars=bars, footer=footer, path=path, fontsize=fontsize)
    show_in_notebook(path)
    return ranges
