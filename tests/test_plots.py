"""Tests for meshlap.report.plots: the legend hides no curve, a collapsed run flattens no axis."""

from __future__ import annotations

import numpy as np
import pytest
from meshlap.report import plots

pytest.importorskip("matplotlib")


def _history(n, *, plane_rms, area):
    return [{"area": a, "displacement": 0.1 * (i + 1), "dihedral": 0.5 / (i + 1),
             "plane_rms": p} for i, (p, a) in enumerate(zip(plane_rms, area, strict=True))]


def test_legends_get_a_column_of_their_own_and_collapse_stays_off_the_axis(tmp_path, monkeypatch):
    made = {}
    monkeypatch.setattr(plots, "save_figure", lambda fig, path: made.setdefault("fig", fig))
    calm = _history(5, plane_rms=[0.7, 0.5, 0.4, 0.3, 0.2], area=[1, 0.9, 0.8, 0.7, 0.6])
    collapsed = _history(5, plane_rms=[0.7, 1e-3, 1e-40, 1e-120, 1e-176],
                         area=[1, 1e-3, 1e-20, 1e-40, 0.0])
    plots.measure_curves([{"title": "plane", "runs": [
        {"label": "a", "history": calm}, {"label": "b", "history": collapsed, "calm": False}]}],
        tmp_path / "c.png")
    fig = made["fig"]
    panels = [ax for ax in fig.axes if ax.axison]
    legend_axes = [ax for ax in fig.axes if ax.get_legend() is not None]
    assert len(panels) == 4 and len(legend_axes) == 1
    assert not legend_axes[0].axison and not legend_axes[0].lines  # a panel of its own
    rms = next(ax for ax in panels if "plane RMS" in ax.get_title())
    assert rms.get_yscale() == "log"
    assert rms.get_ylim()[0] == pytest.approx(plots.FLOORS["plane_rms"])
    dihedral = next(ax for ax in panels if "dihedral" in ax.get_title())
    assert dihedral.get_yscale() == "linear"
    area = next(ax for ax in panels if "area" in ax.get_title())
    lo, hi = area.get_ylim()
    assert lo < 0.6 and hi > 1.0 and lo > -0.2  # scaled to the calm run
    assert np.isfinite([lo, hi]).all()
    # off the scaled axis the collapsing run is cut at its first exit: one segment leaves
    b = next(line for line in area.lines if line.get_label() == "b")
    assert list(b.get_ydata()) == [1.0, 1e-3]


def test_a_swinging_run_leaves_the_size_axis_once_instead_of_streaking_across_it(tmp_path,
                                                                              monkeypatch):
    made = {}
    monkeypatch.setattr(plots, "save_figure", lambda fig, path: made.setdefault("fig", fig))
    calm = _history(6, plane_rms=[0.5] * 6, area=[1, 0.95, 0.9, 0.85, 0.8, 0.75])
    swinging = _history(6, plane_rms=[0.5] * 6, area=[1, 0.98, 40.0, -30.0, 0.9, np.nan])
    plots.measure_curves([{"title": "plane", "runs": [
        {"label": "calm", "history": calm}, {"label": "unstable", "history": swinging,
                                             "calm": False}]}], tmp_path / "c.png")
    panels = [ax for ax in made["fig"].axes if ax.axison]
    area = next(ax for ax in panels if "area" in ax.get_title())
    lines = {line.get_label(): line for line in area.lines}
    assert list(lines["unstable"].get_ydata()) == [1.0, 0.98, 40.0]  # back inside at 0.9: not drawn
    assert list(lines["calm"].get_ydata()) == [1, 0.95, 0.9, 0.85, 0.8, 0.75]
    # the other panels draw the unstable run whole
    dihedral = next(ax for ax in panels if "dihedral" in ax.get_title())
    assert len(next(li for li in dihedral.lines if li.get_label() == "unstable").get_ydata()) == 6
    # a run that cannot be measured at its exit is cut before it
    ys, xs = plots._until_off_axis(np.array([1.0, np.inf, 1.0]), np.arange(1, 4), (0.5, 1.5))
    assert list(ys) == [1.0] and list(xs) == [1]
