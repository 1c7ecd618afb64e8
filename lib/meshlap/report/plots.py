"""Line plots of measures along a run: one row per mesh, one panel per measure.

``measure_curves`` draws what :func:`meshlap.metrics.measures` returns for every iteration of
several runs (sections 5 and 6: one curve per step size).
"""

from __future__ import annotations

import numpy as np

from meshlap.report.figures import save_figure

__all__ = ["MEASURE_LABELS", "measure_curves"]

#: The measures plotted, in order, with their panel titles: short enough that four panels a
#: row, printed 16.6 cm wide, keep their 8 pt titles apart (the captions say "mean").
MEASURE_LABELS = {
    "volume": "volume / input",
    "area": "area / input",
    "displacement": "displacement / h̄",
    "dihedral": "dihedral angle (rad)",
    "plane_rms": "plane RMS / h̄",
}
_LOG = ("displacement", "plane_rms")
#: Lower ends of the log axes (in h̄): a collapsing run's plane RMS reaches 1e-176, which would
#: flatten every other curve; below these the curves leave the axis (the caption says so).
FLOORS = {"displacement": 1e-5, "plane_rms": 1e-3}


def _until_off_axis(ys, xs, limits):
    """The part of a curve up to the first point outside ``limits`` (that point included).

    A run beyond the stability limit swings far above and below a linear axis scaled to the
    calm runs; drawn whole, its segments cross the panel as vertical streaks. Cut at its first
    exit, it leaves the axis once and is not drawn again (the legend says "some off scale").

    Parameters
    ----------
    ys, xs : ndarray (n,)
        Values (NaN or infinite where the run could not be measured) and their iterations.
    limits : tuple of float
        ``(lo, hi)`` of the axis.

    Returns
    -------
    ys, xs : ndarray (m,)
        ``m`` is ``n`` when the curve stays inside; otherwise the first outside point is kept
        (the axis clips the segment to it) if finite, and dropped if not.
    """
    inside = np.isfinite(ys) & (ys >= limits[0]) & (ys <= limits[1])
    out = np.flatnonzero(~inside)
    if out.size == 0:
        return ys, xs
    stop = out[0] + 1 if np.isfinite(ys[out[0]]) else out[0]
    return ys[:stop], xs[:stop]


def measure_curves(rows, path, *, xlabel="iteration", logx=True, legend_title="λ"):
    """Save a grid of curves: a row per mesh, a panel per measure, a curve per run.

    The legend of each row sits in a column of its own on the right, where it hides no curve.
    The displacement and plane-RMS axes are logarithmic, down to :data:`FLOORS`; volume, area
    and dihedral angle are linear.

    Parameters
    ----------
    rows : list of dict
        ``{"title": str, "runs": [{"label": str, "history": [dict, ...], "calm": bool}]}``;
        ``history[i]`` holds the measures after iteration ``i + 1``. Runs with ``calm`` False
        (e.g. beyond the stability limit) may leave the volume/area axis, which is scaled to the
        calm runs (the legend says so); there they are drawn up to where they first leave it.
    path : path-like
        PNG written atomically (:func:`meshlap.report.figures.save_figure`).
    xlabel : str
    logx : bool
        A logarithmic iteration axis.
    legend_title : str

    Returns
    -------
    pathlib.Path
    """
    from matplotlib.figure import Figure  # not pyplot: figures made in a loop are freed

    ncols = max(sum(k in r["runs"][0]["history"][0] for k in MEASURE_LABELS) for r in rows)
    fig = Figure(figsize=(6.5, 1.65 * len(rows)))
    axes = fig.subplots(len(rows), ncols + 1, squeeze=False,
                        gridspec_kw={"width_ratios": [1.0] * ncols + [0.8]})
    for r, row in enumerate(rows):
        present = [k for k in MEASURE_LABELS if k in row["runs"][0]["history"][0]]
        for c, key in enumerate(present):
            ax = axes[r, c]
            limits = None
            if key in ("volume", "area"):
                calm = [h[key] for run in row["runs"] if run.get("calm", True)
                        for h in run["history"]] + [1.0]
                lo, hi = min(calm), max(calm)
                pad = 0.1 * (hi - lo) + 0.01
                limits = (lo - pad, hi + pad)
            for run in row["runs"]:
                ys = np.array([h[key] for h in run["history"]], dtype=np.float64)
                xs = np.arange(1, len(ys) + 1)
                if limits is not None and not run.get("calm", True):
                    ys, xs = _until_off_axis(ys, xs, limits)
                ax.plot(xs, ys, lw=1.2, label=run["label"],
                        marker="o" if len(run["history"]) <= 12 else None, ms=2.5)
            ax.set_xscale("log" if logx else "linear")
            if key in _LOG:
                ax.set_yscale("log")
                values = [h[key] for run in row["runs"] for h in run["history"]
                          if np.isfinite(h[key]) and h[key] > 0]
                if values and min(values) < FLOORS[key]:
                    ax.set_ylim(bottom=FLOORS[key])
            elif limits is not None:
                ax.set_ylim(*limits)
            # the mesh on a line of its own: "mesh: measure" on one line overran its neighbour
            ax.set_title(f"{row['title']}\n{MEASURE_LABELS[key]}", fontsize=8)
            ax.tick_params(labelsize=8)
            ax.set_xlabel(xlabel, fontsize=8)
        for c in range(len(present), ncols + 1):
            axes[r, c].axis("off")
        off = any(not run.get("calm", True) for run in row["runs"])
        handles, labels = axes[r, 0].get_legend_handles_labels()
        axes[r, ncols].legend(handles, labels, loc="center", fontsize=7.5, frameon=False,
                              title=legend_title + ("\n(some off scale)" if off else ""),
                              title_fontsize=7.5)
    fig.tight_layout()
    return save_figure(fig, path)
