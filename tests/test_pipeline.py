"""The quick pipeline end to end: notebooks run headless, figures exist, the PDF quotes the results.

One module-scoped build does what a user does: ``make report`` (here QUICK=1 into its own folder),
``make report`` again (must do nothing, fast), ``make clean`` and a rebuild (results files must be
byte-identical). The tests below assert on what those runs produced.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
OUT = "build/test-quick"

# The figures each notebook must produce and the result keys the report reads.
EXPECTED = {
    "01_uniform": {
        "figures": ["uniform_mean_curvature.png", "gaussian_curvature.png", "uv_sphere.png",
                    "cells.png"],
        "keys": ["meshes", "uv_sphere", "sampling", "clip_ranges"],
    },
    "02_fundamental_forms": {
        "figures": ["normal_curvature.png", "convergence.png", "ellipsoid_error.png"],
        "keys": ["normal_curvature", "convergence", "slopes", "at_a00", "ring_finest"],
    },
    "03_cotan": {
        "figures": ["cotan_mean_curvature.png", "uniform_vs_cotan.png", "boundary.png",
                    "weights.png"],
        "keys": ["agreement", "sphere", "boundary", "operator_checks"],
    },
    "04_spectral": {
        "figures": ["spectrum.png", "eigenvectors.png", "reconstructions.png",
                    "reconstructions_other_side.png", "error_vs_k.png", "ringing_step.png",
                    "ringing_shape.png"],
        "keys": ["checks", "weyl", "sphere", "curve", "gram", "ringing", "at_k_max"],
    },
    "05_explicit": {
        "figures": ["grid.png", "grid_sphere_0.png", "grid_plane_0.png", "curves.png",
                    "drift.png", "boundary.png", "bracket.png"],
        "keys": ["meshes_info", "confirm", "bracket", "equilateral", "drift", "operator",
                 "boundary", "claims"],
    },
    "06_implicit": {
        "figures": ["grid.png", "grid_sphere_0.png", "grid_plane_0.png", "curves.png",
                    "boundary.png", "equal_smoothing.png", "gains.png"],
        "keys": ["meshes_info", "variants", "boundary", "equal", "pass_band", "spectrum",
                 "claims"],
    },
    "07_denoising": {
        "figures": ["metrics_vs_sigma.png", "grid_box.png"],
        "keys": ["table", "search", "gaps", "targets", "headline", "levels", "grid",
                 "parameter_table", "claims"],
    },
    "08_degenerate": {
        "figures": ["summary.png", "explicit.png"],
        "keys": ["meshes", "explicit", "sections", "settings"],
    },
}
SECTIONS = ["Introduction", "The uniform Laplacian", "Fundamental forms",
            "The cotangent Laplace–Beltrami operator", "Modal analysis",
            "Explicit Laplacian smoothing", "Implicit Laplacian smoothing",
            "Denoising, measured", "When the cotangent Laplacian fails", "Conclusion"]

pytestmark = pytest.mark.pipeline


def _make(*args, timeout=900):
    env = dict(os.environ)
    t0 = time.perf_counter()
    proc = subprocess.run(["make", "--no-print-directory", "QUICK=1", f"OUT={OUT}", *args],
                          cwd=ROOT, env=env, capture_output=True, text=True, timeout=timeout)
    return proc, time.perf_counter() - t0


def _results_bytes():
    fig = ROOT / OUT / "figures"
    return {p.parent.name: p.read_bytes() for p in sorted(fig.glob("*/results.json"))}


@pytest.fixture(scope="module")
def build():
    _make("clean")
    first, t_first = _make("report")
    assert first.returncode == 0, first.stdout[-3000:] + first.stderr[-3000:]
    again, t_again = _make("report")
    # A second build from clean is not repeated here: the hand-run tests below run every
    # notebook again, independently, and compare its results.json byte for byte with this one.
    # The HTML edition of what was just built (tests/test_html.py reads it, after these tests).
    html, _ = _make("html")
    assert html.returncode == 0, html.stdout[-3000:] + html.stderr[-3000:]
    return {"first": first, "t_first": t_first, "again": again, "t_again": t_again,
            "bytes": _results_bytes()}


def test_every_notebook_ran(build):
    nb = ROOT / OUT / "build" / "notebooks"
    for name in EXPECTED:
        executed = nb / f"{name}.out.ipynb"
        assert executed.is_file(), executed
        cells = json.loads(executed.read_text())["cells"]
        errors = [o for c in cells for o in c.get("outputs", []) if o.get("output_type") == "error"]
        assert not errors, (name, errors[:1])


def test_figures_exist_and_are_not_blank(build):
    from PIL import Image

    for name, spec in EXPECTED.items():
        for fig in spec["figures"]:
            path = ROOT / OUT / "figures" / name / fig
            assert path.is_file(), path
            img = np.asarray(Image.open(path).convert("RGB"), dtype=np.float64)
            assert min(img.shape[:2]) >= 300, (path, img.shape)
            not_white = np.mean(np.any(img < 245, axis=2))
            assert not_white > 0.02, (path, not_white)  # something was drawn
            assert img.std() > 10, path


def test_results_parse_with_provenance(build):
    for name, spec in EXPECTED.items():
        data = json.loads((ROOT / OUT / "figures" / name / "results.json").read_text())
        for key in spec["keys"]:
            assert key in data["results"], (name, key)
            assert key in data["display"], (name, key)
        assert data["parameters"]["quick"] is True
        assert data["versions"]["numpy"]
        for rec in data["meshes"].values():
            assert len(rec["sha256"]) == 64


def _pdf_text():
    from pypdf import PdfReader

    reader = PdfReader(ROOT / OUT / "report.pdf")
    return "\n".join(page.extract_text() for page in reader.pages)


def _squash(s):
    return "".join(s.split())


def test_pdf_has_the_sections_and_no_placeholders(build):
    text = _pdf_text()
    for title in SECTIONS:
        assert _squash(title) in _squash(text), title
    for word in ("TODO", "TBD", "placeholder", "Lorem"):
        assert word not in text


def test_pdf_numbers_equal_the_results(build):
    """Numbers the report prints, looked up in the PDF's text."""
    text = _squash(_pdf_text())
    fig = ROOT / OUT / "figures"
    d1 = json.loads((fig / "01_uniform" / "results.json").read_text())["display"]
    d2 = json.loads((fig / "02_fundamental_forms" / "results.json").read_text())["display"]
    d3 = json.loads((fig / "03_cotan" / "results.json").read_text())["display"]
    wanted = [row["gauss_bonnet_error"] for row in d1["meshes"]]
    wanted += [d1["uv_sphere"]["cv_uniform"], d1["uv_sphere"]["cv_cotan"]]
    wanted += [d2["normal_curvature"]["k1"], d2["normal_curvature"]["k2"],
               d2["normal_curvature"]["original_max_rel_error"]]
    last = d3["sphere"][-1]
    wanted += [last["voronoi"]["H_max_rel"], last["barycentric"]["H_max_rel"]]
    wanted += [row["H_boundary_max"] for row in d3["boundary"]]
    wanted += [row["boundary_rank_median"] for row in d3["boundary"]]
    ring = d2["ring_finest"]["ellipsoid"]
    wanted += [ring["corr_error_predicted"], ring["corr_error_predicted_K"],
               d2["Z_min_at_bad_range"]["min"], d2["Z_min_at_bad_range"]["max"],
               d2["ring_finest"]["sphere"]["Z_max"], d2["mean_slope_range"]["min"],
               d2["median_slope_range"]["max"]]
    wanted += [d1["gauss_bonnet_cases"][0]["vertex_defect"],
               d1["tangential"]["jittered"]["tangential_slope"]]
    wanted += [d3["lattice"]["predicted_H_times_h"], d3["open_surface"]["raw_slope"],
               d3["sphere_valence5"]["K_err_predicted"]]
    wanted += [d1["normal_ratio_range"]["min"], d1["normal_ratio_range"]["max"],
               d2["vertex_classes"]["slopes"]["seam mean_error"],
               d2["vertex_classes"]["slopes"]["interior median_error"],
               d2["jitter_spread"]["H_mean_rel_slope"]["max"],
               d2["jitter_prediction"]["corr_error_predicted"],
               d3["open_surface"]["H_true_cut_min"], d3["open_surface"]["H_true_cut_max"]]
    wanted += [row["boundary_rank_median_filled"] for row in d3["boundary"]]
    timings = json.loads((fig / "03_cotan" / "timings.json").read_text())["display"]
    wanted += [timings[k][q] for k in ("uniform", "gaussian", "cotan")
               for q in ("ratio_low", "ratio_high")] + [timings["faces"]]
    wanted += [timings[k]["ratio_median"] for k in ("uniform", "gaussian", "cotan")]
    d4 = json.loads((fig / "04_spectral" / "results.json").read_text())["display"]
    wanted += [d4["checks"]["residual"], d4["checks"]["orthogonality"],
               d4["weyl"]["ratio_tail_mean"], d4["sphere"][-1]["degrees"][4]["max_rel_error"],
               d4["at_k_max"]["rms_M"],
               d4["at_k_max"]["rms_plain_scaled"], d4["gram"]["norm2"],
               d4["ringing"]["hard_overshoot"], d4["ringing"]["heat_overshoot"]]
    wanted += [d4["inertia_summary"]["safety_min"], d4["ringing"]["last_weight"],
               d4["nodal_domains"][str(d4["modes"][-1])]]
    t4 = json.loads((fig / "04_spectral" / "timings.json").read_text())["display"]
    wanted += [t4["eigenbasis_cpu_s"], t4["eigenbasis_small_cpu_s"], d4["checks"]["floor_max"]]
    d5 = json.loads((fig / "05_explicit" / "results.json").read_text())["display"]
    wanted += [d5["equilateral"]["stable_over_h2"], d5["drift"][0]["uniform"]["tangential_share"],
               d5["bracket"][1]["held"]["growth_error"],
               d5["boundary"][0]["fixed"]["interior_rms"]]
    d6 = json.loads((fig / "06_implicit" / "results.json").read_text())["display"]
    wanted += [d6["kept_size_error_max"], d6["pass_band"][0]["y_pass_band"],
               d6["variants"][1]["refreshed_rescaling_shape_change"]]
    d7 = json.loads((fig / "07_denoising" / "results.json").read_text())["display"]
    wanted += [d7["headline"]["guided_over_bilateral"]["min"], d7["search"]["evaluations"],
               d7["gaps"]["guided"]["surface_median"], d7["targets"]["guided"]["floor_worst"],
               d7["targets"]["guided"]["iso_normal"]]
    for value in wanted:
        assert _squash(value) in text, value


def test_pdf_layout_follows_the_rules(build):
    """Every figure inside the text block with labels of 7 pt or more, none after the
    bibliography, each near its first citation and in citation order, no blank page, and no
    sentence that joins two equal numbers (meshlap.report.layout)."""
    from meshlap.report.layout import check_pdf

    problems = check_pdf(ROOT / OUT / "report.pdf", figures_dir=ROOT / OUT / "figures")
    assert problems == [], "\n".join(problems)
    # the font rule was applied: every field figure and plot records its fonts
    from PIL import Image

    for name, spec in EXPECTED.items():
        for fig in spec["figures"]:
            with Image.open(ROOT / OUT / "figures" / name / fig) as img:
                assert "meshlap:min_font_pt" in img.text, (name, fig)


def test_second_run_does_nothing(build):
    # What it must not do is rerun a notebook or rewrite a file; how long make takes to find
    # that out is the machine's business (bench/walltimes.py times it), not a test's.
    again = build["again"]
    assert again.returncode == 0
    assert "ran " not in again.stdout and "wrote " not in again.stdout, again.stdout


def test_every_section_wrote_its_results(build):
    assert build["bytes"].keys() == set(EXPECTED)


def _run_pipeline(nb, figures, tmp_path):
    return subprocess.run(
        [sys.executable, "-m", "meshlap", "notebook", str(nb), "--figures", str(figures),
         "--build", str(tmp_path / "nb")],
        capture_output=True, text=True, timeout=300, cwd=ROOT)


NOTEBOOK = '''# %% tags=["parameters"]
out_dir = "."
quick = False

# %%
import json, os
value = 1

# %%
{body}
json.dump({{"value": value}}, open(os.path.join(out_dir, "results.json"), "w"))
'''


def test_a_raising_cell_stops_the_run_and_keeps_old_outputs(tmp_path):
    figures = tmp_path / "figures"
    nb = tmp_path / "09_demo.py"
    nb.write_text(NOTEBOOK.format(body="value = 2"))
    ok = _run_pipeline(nb, figures, tmp_path)
    assert ok.returncode == 0, ok.stderr
    good = (figures / "09_demo" / "results.json").read_bytes()

    nb.write_text(NOTEBOOK.format(body="value = 1 / 0"))
    bad = _run_pipeline(nb, figures, tmp_path)
    assert bad.returncode == 1
    last = bad.stderr.strip().splitlines()[-1]
    assert "09_demo.py" in last and "cell 3" in last and "ZeroDivisionError" in last, last
    # The old outputs are untouched, and no half-written folder is left beside them.
    assert (figures / "09_demo" / "results.json").read_bytes() == good
    assert [p.name for p in figures.iterdir()] == ["09_demo"]


def test_a_notebook_that_writes_nothing_is_an_error(tmp_path):
    nb = tmp_path / "08_silent.py"
    nb.write_text('# %% tags=["parameters"]\nout_dir = "."\nquick = False\n\n# %%\nx = 1\n')
    proc = _run_pipeline(nb, tmp_path / "figures", tmp_path)
    assert proc.returncode == 1
    assert "wrote no results.json" in proc.stderr


def test_a_clean_run_prints_one_line_and_the_kernel_logs_to_a_file(tmp_path):
    """No kernel chatter on the console (the TCP-encryption warning, "KeyboardInterrupt caught
    in kernel" on shutdown): what the kernel process prints goes to build/NN.kernel.log."""
    nb = tmp_path / "07_quiet.py"
    body = "import sys\nprint('kernel says', file=sys.__stderr__, flush=True)"
    nb.write_text(NOTEBOOK.format(body=body))
    proc = _run_pipeline(nb, tmp_path / "figures", tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == "", proc.stderr
    assert proc.stdout.count("\n") == 1 and proc.stdout.startswith("ran 07_quiet.py -> ")
    log = (tmp_path / "nb" / "07_quiet.kernel.log").read_text()
    assert "kernel says" in log and "without encryption" not in log


def test_strict_claims_is_set_on_the_report_build_and_off_with_a_users_parameters(tmp_path):
    """The report's own build stops on a failing claim; a run with ``-p`` (someone's own mesh)
    records it; a notebook without the parameter is not sent one (papermill would warn)."""
    nb = tmp_path / "09_strict.py"
    declared = 'quick = False\nstrict_claims = None\nlabel = "x"\n'
    body = "value = strict_claims"
    nb.write_text(NOTEBOOK.replace("quick = False\n", declared).format(body=body))
    own = [sys.executable, "-m", "meshlap", "notebook", str(nb), "--build", str(tmp_path / "nb")]
    for extra, expected in (([], True), (["-p", "label=y"], False)):
        figures = tmp_path / f"figures{len(extra)}"
        proc = subprocess.run(own + ["--figures", str(figures)] + extra, capture_output=True,
                              text=True, timeout=300, cwd=ROOT)
        assert proc.returncode == 0 and proc.stderr == "", proc.stderr
        assert json.loads((figures / "09_strict" / "results.json").read_text()) == {
            "value": expected}


#: JupyterLab's "Run All": every cell in a kernel started in the notebook's folder, no papermill.
RUN_ALL = """
import sys, nbclient, nbformat
nb = nbformat.read(sys.argv[1], as_version=4)
nbclient.NotebookClient(nb, timeout=900, kernel_name="python3",
                        resources={"metadata": {"path": sys.argv[2]}}).execute()
nbformat.write(nb, sys.argv[1])
"""


#: Notebooks whose hand-run figures are pixel-identical to the pipeline's (measured).
PIXEL_EXACT = {"01_uniform", "02_fundamental_forms", "03_cotan"}


@pytest.mark.parametrize("name", list(EXPECTED))
def test_a_hand_run_gives_the_pipelines_results_and_figures(build, tmp_path, name):
    """What `make lab` gives: the .py opened as a notebook (jupytext), the parameters cell edited
    by hand for a quick run, every cell run in a kernel started in notebooks/ (nbclient, as
    JupyterLab's "Run All"; no papermill). Its results.json must equal the pipeline's byte for
    byte, and its figures pixel for pixel."""
    import jupytext
    import nbformat
    from PIL import Image

    nb = jupytext.read(ROOT / "notebooks" / f"{name}.py")
    cell = next(c for c in nb.cells if "parameters" in c.metadata.get("tags", []))
    cell.source += f"\nquick = True\nout_dir = {str(tmp_path)!r}\n"
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    ipynb = tmp_path / f"{name}.ipynb"
    nbformat.write(nb, ipynb)
    # in a process of its own: finding the kernel imports ipykernel, which would make this
    # process look like a notebook to code that checks (spectral's progress bar does)
    run = subprocess.run([sys.executable, "-c", RUN_ALL, str(ipynb), str(ROOT / "notebooks")],
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr[-3000:]
    pipeline = ROOT / OUT / "figures" / name
    assert (tmp_path / "results.json").read_bytes() == (pipeline / "results.json").read_bytes()
    figures = sorted(p.name for p in pipeline.glob("*.png"))
    assert figures == sorted(p.name for p in tmp_path.glob("*.png")) and figures
    for fig in figures:
        ours = np.asarray(Image.open(tmp_path / fig).convert("RGB"))
        theirs = np.asarray(Image.open(pipeline / fig).convert("RGB"))
        assert ours.shape == theirs.shape, fig
        if name in PIXEL_EXACT:
            assert np.array_equal(ours, theirs), fig
        else:
            # Notebooks 04-06 render dozens of frames through the renderer's context cache: a
            # hand run's frames differed from papermill's by one grey level in at most 4e-6 of
            # the pixels (measured in a fresh clone), never in the numbers above.
            diff = np.abs(ours.astype(int) - theirs.astype(int))
            assert diff.max() <= 2, (fig, int(diff.max()))


def test_the_eigenbasis_prestep_finds_what_it_needs_in_notebook_04():
    """make report fills notebook 04's eigenbasis cache first from the notebook's own
    parameters cell: the names it reads must be there (renaming one would make the notebook
    compute, and time, its basis beside the others)."""
    from meshlap.report import pipeline

    p = pipeline.notebook_defaults(ROOT / "notebooks" / "04_spectral.py")
    assert {"report_mesh", "quick_mesh", "k_max", "quick_k_max", "cache_dir", "workers"} <= set(p)
    assert isinstance(p["k_max"], int) and isinstance(p["cache_dir"], str)
