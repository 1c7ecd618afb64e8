"""Schematic diagrams of the discrete operators, drawn by code (matplotlib) for the report.

Each ``draw_*`` function draws one diagram into a given axes from a few hard-wired points (the
geometry is made up to be readable, not measured); :func:`schematic_figure` puts several side by
side and saves the PNG through :func:`meshlap.report.figures.save_figure` (so it records its
fonts for the layout check). The diagrams:

- ``"barycentric"``: a vertex's one-ring and its barycentric cell (centroids and edge midpoints);
- ``"cotan"``: an edge (i, j) and the angles α, β opposite it, which weight it in the cotangent
  Laplacian;
- ``"boundary"``: a boundary vertex, whose one-ring is cut: its defect is π − Σθ;
- ``"obtuse"``: barycentric against mixed Voronoi cells on an obtuse triangle (Meyer et al.
  2003: the circumcentre leaves the triangle, so the obtuse corner takes half the area and the
  others a quarter each).
"""

from __future__ import annotations

import numpy as np

__all__ = ["DIAGRAMS", "schematic_figure"]

_EDGE = dict(color="0.25", lw=1.0)
_FACE = "#dfe7f2"
_CELL = "#f4a259"
_FONT = 9.0


def _ring(n=6, radius=1.0, jitter=None):
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False) + 0.25
    r = radius * (1.0 + (np.zeros(n) if jitter is None else np.asarray(jitter)))
    return np.c_[r * np.cos(t), r * np.sin(t)]


def _finish(ax, title):
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(title, fontsize=_FONT)


def _label(ax, p, text, offset=(0.0, 0.0), **kw):
    ax.text(p[0] + offset[0], p[1] + offset[1], text, fontsize=_FONT, ha="center", va="center",
            **kw)


def _angle_arc(ax, at, towards_a, towards_b, text, radius=0.22):
    from matplotlib.patches import Arc

    a = np.degrees(np.arctan2(*(towards_a - at)[::-1]))
    b = np.degrees(np.arctan2(*(towards_b - at)[::-1]))
    lo, hi = sorted((a, b))
    if hi - lo > 180:
        lo, hi = hi, lo + 360
    ax.add_patch(Arc(at, 2 * radius, 2 * radius, theta1=lo, theta2=hi, color="C3", lw=1.2))
    mid = np.radians((lo + hi) / 2)
    _label(ax, at + 1.9 * radius * np.array([np.cos(mid), np.sin(mid)]), text, color="C3")


def draw_barycentric(ax):
    """One-ring of a vertex with its barycentric cell shaded."""
    ring = _ring(6, jitter=[0.0, 0.15, -0.1, 0.05, 0.1, -0.12])
    centre = np.zeros(2)
    cell = []
    for k in range(6):
        a, b = ring[k], ring[(k + 1) % 6]
        ax.fill(*np.c_[centre, a, b], color=_FACE, lw=0)
        cell += [(centre + a) / 2, (centre + a + b) / 3]
    ax.fill(*np.array(cell).T, color=_CELL, alpha=0.8, lw=0)
    for k in range(6):
        ax.plot(*np.c_[centre, ring[k]], **_EDGE)
        ax.plot(*np.c_[ring[k], ring[(k + 1) % 6]], **_EDGE)
    ax.plot(*np.array(cell[1::2]).T, "o", color="0.2", ms=2.5)
    ax.plot(0, 0, "o", color="k", ms=4)
    _label(ax, centre, "$i$", (-0.07, 0.16))  # between two edges, not on one
    _finish(ax, "barycentric cell $A_i$")


def draw_cotan(ax):
    """The edge (i, j) and the angles α_ij, β_ij opposite it."""
    i, j = np.array([-0.9, 0.0]), np.array([0.9, 0.0])
    p, q = np.array([-0.15, 0.95]), np.array([0.3, -0.8])
    for tri in ((i, j, p), (i, j, q)):
        ax.fill(*np.array(tri).T, color=_FACE, lw=0)
        ax.plot(*np.array(tri + (tri[0],)).T, **_EDGE)
    ax.plot(*np.c_[i, j], color="C0", lw=2.2)
    _angle_arc(ax, p, i, j, "α")
    _angle_arc(ax, q, i, j, "β")
    for pt, name, off in ((i, "$i$", (-0.12, 0.0)), (j, "$j$", (0.12, 0.0))):
        ax.plot(*pt, "o", color="k", ms=4)
        _label(ax, pt, name, off)
    _label(ax, (i + j) / 2, "$C_{ij} = \\frac{1}{2}(\\cot α + \\cot β)$", (0.0, -1.12))
    ax.set_ylim(-1.35, 1.15)
    _finish(ax, "cotangent weight of edge $ij$")


def draw_boundary(ax):
    """A boundary vertex on a bent boundary: its corner angles θ_1..θ_4 sum to less than π."""
    t = np.linspace(0.0, 0.8 * np.pi, 5)
    ring = np.c_[np.cos(t), np.sin(t)]
    centre = np.zeros(2)
    for k in range(4):
        ax.fill(*np.c_[centre, ring[k], ring[k + 1]], color=_FACE, lw=0)
        ax.plot(*np.c_[ring[k], ring[k + 1]], **_EDGE)
        _angle_arc(ax, centre, ring[k], ring[k + 1], f"$θ_{k + 1}$", radius=0.2 + 0.001 * k)
    for k in range(5):
        ax.plot(*np.c_[centre, ring[k]], **_EDGE)
    for k in (0, 4):  # the two boundary edges
        ax.plot(*np.c_[centre, ring[k]], color="C0", lw=2.2)
    gap = np.linspace(0.8 * np.pi, 2.0 * np.pi, 25)
    ax.plot(np.cos(gap), np.sin(gap), ls=(0, (3, 3)), color="0.6", lw=1.0)
    ax.plot(0, 0, "o", color="k", ms=4)
    _label(ax, centre, "$i$", (0.1, -0.16))
    _label(ax, (0.05, -0.55), "no faces here:\n$\\Theta_i = \\pi - \\sum_j \\theta_j$", color="0.3")
    _finish(ax, "boundary vertex")


def draw_obtuse(ax):
    """Barycentric (left) against mixed Voronoi (right) cells on one obtuse triangle."""
    tri = np.array([[0.0, 0.0], [2.0, 0.0], [0.75, 0.45]])  # obtuse at the third corner
    colours = ("#f4a259", "#8cb369", "#5b8e7d")
    for shift, mixed in ((np.array([0.0, 0.0]), False), (np.array([2.4, 0.0]), True)):
        t = tri + shift
        mids = [(t[k] + t[(k + 1) % 3]) / 2 for k in range(3)]  # mids[k]: edge k -> k+1
        if not mixed:
            c = t.mean(axis=0)
            cells = [(t[k], mids[k], c, mids[k - 1]) for k in range(3)]
        else:  # Meyer's rule for an obtuse triangle: half to the obtuse corner, quarters else
            cells = [(t[0], mids[0], mids[2]), (t[1], mids[1], mids[0]),
                     (t[2], mids[1], mids[0], mids[2])]
        for cell, col in zip(cells, colours, strict=True):
            ax.fill(*np.array(cell).T, color=col, alpha=0.85, lw=0)
        ax.plot(*np.r_[t, t[:1]].T, **_EDGE)
        _label(ax, t.mean(axis=0), "", (0, 0))
        _label(ax, (t[0] + t[1]) / 2, "mixed Voronoi" if mixed else "barycentric", (0.0, -0.2))
    _label(ax, tri[2], "obtuse", (0.0, 0.14))
    ax.set_ylim(-0.45, 0.75)
    _finish(ax, "cells on an obtuse triangle")


#: The diagrams by name, for :func:`schematic_figure`.
DIAGRAMS = {"barycentric": draw_barycentric, "cotan": draw_cotan, "boundary": draw_boundary,
            "obtuse": draw_obtuse}


def schematic_figure(names, path, *, width_in=6.5, dpi=200):
    """Draw the named diagrams side by side and save them as a PNG; returns the path.

    ``width_in`` is the figure's width in inches: set it near the width the report prints it at
    (the text block is 6.5 in) so that the 9 pt labels print at about 9 pt.
    """
    from matplotlib.figure import Figure

    from meshlap.report.figures import save_figure

    names = list(names)
    unknown = [n for n in names if n not in DIAGRAMS]
    if not names or unknown:
        raise ValueError(f"names: {unknown or names!r}; use some of {sorted(DIAGRAMS)}")
    fig = Figure(figsize=(width_in, width_in / len(names) * 0.85), dpi=dpi)
    axes = fig.subplots(1, len(names), gridspec_kw={"width_ratios": [
        2.0 if n == "obtuse" else 1.0 for n in names]})
    for ax, name in zip(np.atleast_1d(axes), names, strict=True):
        DIAGRAMS[name](ax)
    fig.tight_layout()
    return save_figure(fig, path, dpi=dpi)
