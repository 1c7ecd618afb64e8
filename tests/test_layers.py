"""The house rules of lib/meshlap, checked by reading its source: layers, boundaries, sizes, names.

* Imports run one way, down the layers of ``LAYERS`` (a module imports only lower ranks), so
  there is no cycle; a new module must be given a rank here.
* The math never imports the report machinery (``meshlap.report``), the renderer's or the
  notebooks' libraries: the math installs and runs without the ``report`` extra.
* No module over 750 lines; every public function's options keyword-only; one name (``mass``)
  for the vertex-area option.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import subprocess
import sys
import textwrap
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "lib" / "meshlap"

#: Rank of every module: a module may import only modules of a lower rank (and the stdlib and
#: third-party libraries). Layers, from the bottom: helpers; the one input check; combinatorics;
#: geometry; meshes in (files, shapes) and the operators; curvature and the meshes by name;
#: algorithms on the operators; the report machinery; the command line.
LAYERS = {
    "meshlap": 0,
    "meshlap.errors": 0,
    "meshlap._arrays": 0,
    "meshlap._files": 0,
    "meshlap._ply": 1,
    "meshlap.validation": 1,
    "meshlap._eigencache": 1,
    "meshlap.solvers": 2,
    "meshlap.topology": 2,
    "meshlap.geometry": 3,
    "meshlap.mesh": 4,
    "meshlap.shapes": 4,
    "meshlap.operators": 4,
    "meshlap.surfaces": 4,
    "meshlap.curvature": 5,
    "meshlap.rings": 5,
    "meshlap.metrics": 5,
    "meshlap.datasets": 5,
    "meshlap.degenerate": 5,
    "meshlap._coursework": 5,
    "meshlap.noise": 6,
    "meshlap._progress": 0,
    "meshlap.slicing": 3,
    "meshlap.sure": 4,
    "meshlap.intrinsic": 3,
    "meshlap.quality": 4,
    "meshlap.spectral": 6,
    "meshlap.element_bound": 5,
    "meshlap.smoothing": 6,
    "meshlap._flow_checks": 4,
    "meshlap.oracle": 5,
    "meshlap.normal_filters": 6,
    "meshlap.diffusion": 6,
    "meshlap.groundtruth": 6,
    "meshlap.vertex_update": 7,
    "meshlap.blind": 7.5,
    "meshlap.denoise": 8,
    "meshlap.tuning": 9,
    "meshlap.report": 10,
    "meshlap.report.results": 10,
    "meshlap.report.claims": 10,
    "meshlap.report.colors": 10,
    "meshlap.report.gl": 10,
    "meshlap.report.experiments": 11,
    "meshlap.report.sweep": 11,
    "meshlap.report.render": 11,
    "meshlap.report.figures": 12,
    "meshlap.report.pipeline": 12,
    "meshlap.report.schematics": 13,
    "meshlap.report.view": 13,
    "meshlap.report.layout": 13,
    "meshlap.report.plots": 13,
    "meshlap.cli._common": 20,
    "meshlap.cli.fields": 21,
    "meshlap.cli.process": 22,
    "meshlap.cli": 23,
    "meshlap.__main__": 24,
}

#: Libraries only the report machinery may import (the ``report`` extra).
REPORT_ONLY = {"matplotlib", "pyrender", "OpenGL", "pyglet", "PIL", "IPython", "jupytext",
               "nbconvert", "nbformat", "papermill", "typst", "plotly"}


def _modules():
    out = {}
    for path in sorted(LIB.rglob("*.py")):
        rel = path.relative_to(LIB.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _imports(name, path):
    """(module names imported, top-level third-party names imported), at any depth of the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    ours, theirs = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = ".".join([*base, node.module] if node.module else base)
            else:
                mod = node.module
            names = [mod] + [f"{mod}.{a.name}" for a in node.names]
        else:
            continue
        for n in names:
            if n.split(".")[0] == "meshlap":
                # "from meshlap import curvature" names a module; "from x import func" not
                while n not in MODULES and "." in n:
                    n = n.rsplit(".", 1)[0]
                if n != name:
                    ours.add(n)
            else:
                theirs.add(n.split(".")[0])
    return ours, theirs


def test_every_module_has_a_layer():
    missing = sorted(set(MODULES) - set(LAYERS))
    assert not missing, f"give these modules a rank in LAYERS: {missing}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_run_down_the_layers(name):
    ours, _ = _imports(name, MODULES[name])
    upward = sorted(m for m in ours if m != "meshlap" and LAYERS[m] >= LAYERS[name])
    assert not upward, f"{name} (rank {LAYERS[name]}) imports {upward} of the same or higher rank"


def test_no_import_cycle():
    graph = {name: _imports(name, path)[0] for name, path in MODULES.items()}
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in graph.get(node, ()):
            if state.get(nxt) == "open":
                cycle = stack[stack.index(nxt):] + [nxt]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = "done"

    for node in graph:
        if node not in state:
            visit(node, [node])


@pytest.mark.parametrize("name", sorted(n for n in MODULES if not n.startswith("meshlap.report")
                                        and not n.startswith("meshlap.cli")
                                        and n != "meshlap.__main__"))
def test_the_math_never_imports_the_report_machinery(name):
    ours, theirs = _imports(name, MODULES[name])
    assert not [m for m in ours if m.startswith("meshlap.report")], name
    assert not (theirs & REPORT_ONLY), (name, sorted(theirs & REPORT_ONLY))


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_over_750_lines(name):
    lines = MODULES[name].read_text(encoding="utf-8").count("\n")
    assert lines <= 750, f"{name}: {lines} lines; split it by topic"


def _public_functions():
    for name in sorted(MODULES):
        if name in ("meshlap.__main__",) or name == "meshlap.report.gl" and False:
            continue
        module = importlib.import_module(name)
        exported = getattr(module, "__all__", None)
        for attr, obj in vars(module).items():
            if attr.startswith("_") or not inspect.isfunction(obj):
                continue
            if obj.__module__ != name or (exported is not None and attr not in exported):
                continue
            yield f"{name}.{attr}", obj


PUBLIC = dict(_public_functions())


@pytest.mark.parametrize("qualname", sorted(PUBLIC))
def test_options_are_keyword_only(qualname):
    if qualname.startswith("meshlap.cli."):
        pytest.skip("argparse handlers take the parsed namespace")
    params = inspect.signature(PUBLIC[qualname]).parameters.values()
    positional_options = [p.name for p in params if p.default is not p.empty
                          and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    assert not positional_options, f"{qualname}: make {positional_options} keyword-only"


@pytest.mark.parametrize("qualname", sorted(PUBLIC))
def test_the_vertex_area_option_has_one_name(qualname):
    params = inspect.signature(PUBLIC[qualname]).parameters
    assert "area" not in params and "kind" not in params, qualname
    if "mass" in params and params["mass"].default is not params["mass"].empty:
        assert params["mass"].default == "voronoi", qualname


def test_base_dependencies_leave_the_report_machinery_to_its_extra():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    base = {d.split("=")[0].split(">")[0].split("<")[0].strip().lower()
            for d in project["dependencies"]}
    heavy = {"matplotlib", "arcade-pyrender", "pyopengl", "pyglet", "pillow", "jupytext",
             "nbconvert", "papermill", "ipykernel", "typst"}
    assert not base & heavy, sorted(base & heavy)
    extra = {d.split("=")[0].split(">")[0].strip().lower()
             for d in project["optional-dependencies"]["report"]}
    assert heavy <= extra, sorted(heavy - extra)


# Runs the math with every report-only library made unimportable: what `pip install .` without
# the report extra gives a user.
WITHOUT_REPORT = textwrap.dedent(
    """
    import importlib.abc, sys
    BLOCKED = set(sys.argv[1].split(","))

    class Block(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in BLOCKED:
                raise ImportError(f"{name} is not installed (blocked by the test)")
            return None

    sys.meta_path.insert(0, Block())
    import numpy as np
    from meshlap import curvature, datasets, geometry, mesh, operators, shapes, surfaces, topology
    V, F = shapes.sphere(radius=2.0, subdivisions=3)
    H = curvature.mean_curvature(V, F, signed=True)
    K = curvature.gaussian_curvature(V, F)
    assert abs(H - 0.5).max() < 1e-3 and abs(K - 0.25).max() < 1e-2
    print(mesh.check_mesh(V, F).euler_characteristic, topology.euler_characteristic(F))
    from meshlap import cli
    sys.exit(cli.main(["check", "procedural:torus"]))
    """
)


def test_the_math_runs_without_the_report_extra():
    proc = subprocess.run(
        [sys.executable, "-c", WITHOUT_REPORT, ",".join(sorted(REPORT_ONLY))],
        capture_output=True, text=True, timeout=120, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.splitlines()[0] == "2 2"
    assert "Euler characteristic 0" in proc.stdout
