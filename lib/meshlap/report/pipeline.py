"""Run the report's notebooks headless and build the PDF (what ``make report`` calls).

``meshlap notebook notebooks/01_uniform.py --figures figures --build build``
    converts the jupytext percent-format notebook to ``build/notebooks/01_uniform.ipynb``,
    executes it with papermill (parameters ``out_dir`` and ``quick`` injected after its
    ``parameters`` cell) into ``build/notebooks/01_uniform.out.ipynb``. The
    notebook writes into a fresh temporary folder that replaces ``figures/01_uniform`` only
    when every cell succeeded, so a failed run never leaves half-written outputs looking fresh.
    A failing cell ends the run with exit status 1 and one line naming the notebook, the cell
    and the error.

``python -m meshlap.report.pipeline static|page|index ...`` (what ``make html`` calls)
    builds the offline HTML edition in ``build/html/``: one page per executed notebook
    (:func:`export_page`), the script libraries once for all of them in ``_static/``
    (:func:`copy_static`), and an index (:func:`build_index`); nothing is fetched from the
    network, when it is built or read.

``python -m meshlap.report.pipeline eigenbasis notebooks/04_spectral.py`` (what ``make report``
    runs first, alone) computes notebook 04's eigenbasis into its cache with the time it took
    (:func:`prime_eigenbasis`), so that the time is a quiet machine's although the notebooks
    then run side by side.

``meshlap pdf --figures figures --out report/report.pdf``
    compiles ``report/report.typ`` with the Typst wheel (offline, bundled fonts), the figure folder
    handed to the document as ``sys.inputs.figures``.
"""

from __future__ import annotations

import ast
import os
import re
import shutil
import tempfile
from pathlib import Path

from meshlap._files import atomic_write, write_text

ROOT = Path(__file__).resolve().parents[3]
LIB = ROOT / "lib"


class PipelineError(RuntimeError):
    """A step of the pipeline failed; the message is one line."""


#: How papermill's kernel manager starts the notebook kernel. "auto": CurveZMQ transport
#: encryption when the kernelspec declares it (ipykernel's does, and pyzmq ships libsodium), so
#: the kernel no longer warns that it runs over TCP without encryption.
_KERNEL_CONFIG = {"KernelManager": {"transport_encryption": "auto"}}


def _kernel_manager_logging_to(log):
    """A kernel manager class whose kernel writes its own stdout/stderr to the open file ``log``.

    Cell output reaches the notebook through the kernel's messages either way; what the kernel
    process prints to its terminal is its log (e.g. "KeyboardInterrupt caught in kernel" when
    the manager interrupts it on shutdown, as jupyter_client always does). A clean ``make
    report`` then prints one line per notebook, and the log stays in ``build/notebooks/``.
    """
    from jupyter_client.manager import AsyncKernelManager

    class LoggedKernelManager(AsyncKernelManager):
        async def _async_launch_kernel(self, kernel_cmd, **kw):
            kw["stdout"] = kw["stderr"] = log
            return await super()._async_launch_kernel(kernel_cmd, **kw)

    return LoggedKernelManager


def _convert(src: Path, ipynb: Path):
    import jupytext
    import nbformat

    nb = jupytext.read(src)
    # papermill refuses a notebook without a kernelspec; the kernel is this interpreter's.
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    if not any("parameters" in c.metadata.get("tags", []) for c in nb.cells):
        raise PipelineError(f"{src}: no cell tagged 'parameters'")
    ipynb.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, ipynb)


def _failing_cell(executed: Path):
    """(index, first source line, error line) of the first cell that raised, from the output."""
    import nbformat

    nb = nbformat.read(executed, as_version=4)
    code_index = 0
    for cell in nb.cells:
        # papermill's injected-parameters cell is not in the source file: don't count it
        if cell.cell_type != "code" or "injected-parameters" in cell.metadata.get("tags", []):
            continue
        code_index += 1
        for out in cell.get("outputs", []):
            if out.get("output_type") == "error":
                first = next((ln for ln in cell.source.splitlines() if ln.strip()), "")
                return code_index, first.strip(), f"{out.get('ename')}: {out.get('evalue')}"
    return None


def run_notebook(src, figures, build, *, quick=False, parameters=None):
    """Execute one notebook; on success its outputs are in ``figures/<stem>/``.

    Parameters
    ----------
    src : path-like
        ``notebooks/NN_name.py`` in jupytext percent format, with a cell tagged ``parameters``.
    figures : path-like
        Parent folder of the per-notebook output folders.
    build : path-like
        Where the converted and executed notebooks go (``build/notebooks/``).
    quick : bool
        Passed to the notebook: swap in small meshes so the whole pipeline runs in minutes.
    parameters : dict, optional
        Further papermill parameters (a user's own meshes, say). Without any, the run is the
        report's own build and ``strict_claims=True`` is injected (into a notebook whose
        parameters cell declares it): a claim of the report that
        fails on its data stops the notebook (:mod:`meshlap.report.claims`). With some, claims
        that fail are printed and recorded, unless ``strict_claims`` is among them.

    Raises
    ------
    PipelineError
        If a cell raised (the message names the notebook, the cell and the error) or the notebook
        wrote no ``results.json``.
    """
    import papermill
    from traitlets.config import Config

    src = Path(src).resolve()
    stem = src.stem
    figures = Path(figures).resolve()
    build = Path(build).resolve()
    final = figures / stem
    ipynb = build / f"{stem}.ipynb"
    executed = build / f"{stem}.out.ipynb"
    _convert(src, ipynb)

    figures.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{stem}.", dir=figures))
    work.chmod(0o755)  # mkdtemp makes it private; the figures are for everyone
    params = {"out_dir": str(work), "quick": bool(quick)}
    # Only a notebook that declares ``strict_claims`` gets it: papermill warns on the console
    # about a parameter the notebook does not have.
    if "strict_claims" in papermill.inspect_notebook(str(ipynb)):
        params["strict_claims"] = not parameters
    params.update(parameters or {})
    try:
        try:
            with open(build / f"{stem}.kernel.log", "w") as log:
                papermill.execute_notebook(
                    str(ipynb), str(executed), parameters=params, cwd=str(src.parent),
                    kernel_name="python3", progress_bar=False, log_output=False,
                    config=Config(_KERNEL_CONFIG),
                    kernel_manager_class=_kernel_manager_logging_to(log),
                )
        except papermill.PapermillExecutionError as exc:
            where = _failing_cell(executed) if executed.exists() else None
            if where:
                idx, first, err = where
                msg = f"{src.name}: code cell {idx} ({first!r}) raised {err}"
            else:
                msg = f"{src.name}: cell {exc.exec_count} raised {exc.ename}: {exc.evalue}"
            raise PipelineError(msg.splitlines()[0]) from None
        # A wrong working directory can make papermill "succeed" while writing nothing.
        if not (work / "results.json").is_file():
            raise PipelineError(f"{src.name}: ran, but wrote no results.json into its out_dir")
        for f in work.rglob("*"):  # atomic writers use mkstemp (0600); outputs are for everyone
            f.chmod(0o755 if f.is_dir() else 0o644)
        old = None
        if final.exists():
            old = figures / f".{stem}.old"
            shutil.rmtree(old, ignore_errors=True)
            os.replace(final, old)
        os.replace(work, final)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return final


def notebook_defaults(src):
    """The values a notebook's ``parameters`` cell assigns (its defaults), by running that cell
    alone (it only assigns literals)."""
    import jupytext

    nb = jupytext.read(Path(src))
    cell = next((c for c in nb.cells if "parameters" in c.metadata.get("tags", [])), None)
    if cell is None:
        raise PipelineError(f"{src}: no cell tagged 'parameters'")
    values = {}
    exec(compile(cell.source, f"{src} (parameters)", "exec"), {}, values)  # noqa: S102
    return values


def prime_eigenbasis(src, *, quick=False):
    """Compute notebook 04's eigenbasis into its cache, timed, as the notebook itself would.

    ``make report`` runs this first and alone, then the notebooks side by side: the notebook
    reads the basis and the time of computing it (on a quiet machine) from the cache
    (:func:`meshlap.report.experiments.timed_eigenbasis`). The mesh, ``k`` and the cache come
    from the notebook's ``parameters`` cell, ``k`` capped at half the vertices as the notebook
    caps it; had they differed, the notebook would find no basis and compute (and time) it.

    Returns
    -------
    dict
        The timing (see ``timed_eigenbasis``).
    """
    from meshlap.report import experiments

    src = Path(src).resolve()
    p = notebook_defaults(src)
    mesh = p["quick_mesh"] if quick else p["report_mesh"]
    k = p["quick_k_max"] if quick else p["k_max"]
    (data,) = experiments.load_meshes([mesh])
    k = min(int(k), len(data.V) // 2)
    cache = (src.parent / p["cache_dir"]).resolve()
    _, _, timing = experiments.timed_eigenbasis(data.V, data.F, k, cache=cache,
                                                sha256=data.record["sha256"],
                                                workers=p.get("workers"))
    return {"mesh": data.short_name, "k": k, **timing}


def build_report(figures, out, *, source=None):
    """Compile the Typst report to ``out`` (atomically), reading results from ``figures``.

    ``figures`` must lie under the repository root: Typst reads nothing outside its root.
    """
    import typst

    source = Path(source or ROOT / "report" / "report.typ").resolve()
    figures = Path(figures).resolve()
    try:
        rel = figures.relative_to(ROOT)
    except ValueError:
        raise PipelineError(f"{figures}: the figures folder must lie inside {ROOT}") from None
    out = Path(out).resolve()

    def compile_to(tmp):
        typst.compile(
            str(source), output=tmp, root=str(ROOT), ignore_system_fonts=True,
            sys_inputs={"figures": "/" + rel.as_posix()},
        )

    try:
        atomic_write(out, compile_to)
    except Exception as exc:  # typst raises its own error type with a multi-line diagnostic
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise PipelineError(f"{source.name}: typst: {first}") from None
    return out


def _module_file(name):
    """The source file of a ``meshlap`` module (or package ``__init__``), or None."""
    base = LIB.joinpath(*name.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


def _imports(path):
    """``meshlap`` modules a file imports (``import a.b``, ``from a import b``, relative forms)."""
    path = Path(path).resolve()
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    package = []
    if LIB in path.parents:
        package = list(path.relative_to(LIB).parts[:-1])
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = ".".join([*base, node.module] if node.module else base)
            else:
                mod = node.module or ""
            found.add(mod)
            # "from meshlap import curvature" imports the module meshlap.curvature
            found.update(f"{mod}.{a.name}" for a in node.names)
    return {m for m in found if m == "meshlap" or m.startswith("meshlap.")}


def dependencies(src):
    """Every ``lib/meshlap`` source file that ``src`` needs, directly or through other modules.

    What ``make`` uses so that a notebook reruns when a module it imports changes, and not when
    an unrelated one (the command line, another section's algorithm) does.

    Parameters
    ----------
    src : path-like
        A notebook (``.py``) or a module.

    Returns
    -------
    list of pathlib.Path, sorted.
    """
    todo = [Path(src).resolve()]
    seen = set()
    while todo:
        path = todo.pop()
        for name in _imports(path):
            parts = name.split(".")
            for k in range(1, len(parts) + 1):  # a module's packages run their __init__ first
                f = _module_file(".".join(parts[:k]))
                if f is not None and f not in seen:
                    seen.add(f)
                    todo.append(f)
    return sorted(seen)


# ---- the HTML edition ---------------------------------------------------------------------
#: Where the edition's pages find their script libraries, relative to the pages.
STATIC = "_static"
#: MathJax 2 from the ``jupyter-server-mathjax`` wheel; its only fonts are STIX-Web, so the
#: HTML-CSS output is told to use them (the default would look for TeX fonts it does not have).
_MATHJAX = f"{STATIC}/mathjax/MathJax.js?config=TeX-AMS-MML_HTMLorMML-full,Safe"
_MATHJAX_FONTS = ('<script>window.MathJax = {"HTML-CSS": {availableFonts: [], preferredFont: null,'
                  ' webFont: "STIX-Web", imageFont: null}, showMathMenu: false};</script>')
#: Parts of MathJax a page never loads with that configuration (two thirds of its size).
_MATHJAX_UNUSED = ("localization", "extensions/a11y", "jax/output/SVG", "unpacked")
EDITION_TITLE = "meshlap: discrete Laplacians on triangle meshes"


def _static_sources():
    import jupyter_server_mathjax
    import plotly

    return (Path(plotly.__file__).parent / "package_data" / "plotly.min.js",
            Path(jupyter_server_mathjax.__file__).parent / "static")


def copy_static(html_dir):
    """Put the edition's script libraries in ``html_dir/_static`` once: plotly.js, MathJax.

    Built in a temporary folder and swapped in whole, so a page never sees half a library.
    Returns the folder.
    """
    plotly_js, mathjax = _static_sources()
    html_dir = Path(html_dir).resolve()
    html_dir.mkdir(parents=True, exist_ok=True)
    final = html_dir / STATIC
    work = Path(tempfile.mkdtemp(prefix=".static.", dir=html_dir))
    try:
        shutil.copytree(mathjax, work / "mathjax", ignore=lambda d, names: [
            n for n in names
            if (Path(d) / n).relative_to(mathjax).as_posix() in _MATHJAX_UNUSED])
        # copied last and stamped now: make's target for the whole folder (not the wheel's date)
        shutil.copyfile(plotly_js, work / "plotly.min.js")
        for f in work.rglob("*"):
            f.chmod(0o755 if f.is_dir() else 0o644)
        work.chmod(0o755)
        old = html_dir / ".static.old"
        shutil.rmtree(old, ignore_errors=True)
        if final.exists():
            os.replace(final, old)
        os.replace(work, final)
        shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return final


def _section_title(nb):
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("# "):
                    return line[2:].strip()
    return None


def export_page(executed, html, *, index="index.html"):
    """One section of the edition: the executed notebook as HTML that works offline.

    nbconvert's lab template, with MathJax and plotly.js loaded from ``_static/`` beside the
    page (:func:`copy_static`) instead of a CDN, require.js and mermaid (CDN-only, unused) left
    out, figures inlined, and a link back to the index. The interactive meshes are the
    notebook's own outputs (:class:`meshlap.report.view.MeshView`); their scripts use the one
    plotly.js of the page.
    """
    import nbformat
    from nbconvert import HTMLExporter

    executed, html = Path(executed), Path(html)
    nb = nbformat.read(executed, as_version=4)
    exporter = HTMLExporter(template_name="lab")
    exporter.mathjax_url = _MATHJAX
    exporter.require_js_url = ""
    exporter.embed_images = True
    title = _section_title(nb) or executed.stem
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": title}})
    body = re.sub(r'<script[^>]+src=""[^>]*>\s*</script>', "", body)
    body = re.sub(r'<script[^>]+src="https?://[^"]*"[^>]*>\s*</script>', "", body)
    body = re.sub(r"<script[^>]*>(?:(?!</script>).)*(?:cdnjs|cdn\.jsdelivr)(?:(?!</script>).)*"
                  r"</script>", "", body, flags=re.S)
    head = (f'{_MATHJAX_FONTS}\n<script src="{STATIC}/plotly.min.js"></script>\n'
            '<style>.meshlap-nav{font:14px sans-serif;padding:8px 16px;'
            'border-bottom:1px solid #ddd}</style>\n')
    mathjax_tag = f'<script src="{_MATHJAX}">'
    if mathjax_tag not in body:
        raise PipelineError(f"{html.name}: nbconvert's template no longer loads MathJax")
    body = body.replace(mathjax_tag, head + mathjax_tag, 1)
    nav = (f'<nav class="meshlap-nav"><a href="{index}">{EDITION_TITLE}</a> · '
           f'{_escape(title)}</nav>')
    body = re.sub(r"(<body[^>]*>)", lambda m: m.group(1) + nav, body, count=1)
    write_text(html, body)
    return html


def _escape(text):
    import html

    return html.escape(text, quote=True)


def build_index(html_dir, pages, *, pdf=None):
    """The edition's first page: its title, one link per section, and the PDF (copied beside).

    Parameters
    ----------
    html_dir : path-like
        The edition's folder.
    pages : list of path-like
        The section pages (:func:`export_page`), in order; each link is titled with the
        section's heading, read from the page.
    pdf : path-like, optional
        The report's PDF, copied into the edition as ``report.pdf`` when it exists.
    """
    html_dir = Path(html_dir)
    items = []
    for page in map(Path, pages):
        text = page.read_text(encoding="utf-8")
        m = re.search(r"<title>(.*?)</title>", text, flags=re.S)
        items.append(f'<li><a href="{page.name}">{m.group(1).strip() if m else page.stem}</a></li>')
    pdf_line = ""
    if pdf is not None and Path(pdf).is_file():
        atomic_write(html_dir / "report.pdf", lambda tmp: shutil.copyfile(pdf, tmp))
        pdf_line = '<p>The report as a PDF: <a href="report.pdf">report.pdf</a>.</p>'
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{EDITION_TITLE}</title>
<style>body{{font:16px/1.5 sans-serif;max-width:46em;margin:2em auto;padding:0 1em}}</style>
</head><body>
<h1>{EDITION_TITLE}</h1>
<p>Each section is its notebook, executed: the figures of the report, its tables, and the
meshes it is about, which you can rotate and zoom and colour by each field in turn (drag to
rotate, scroll to zoom, the menu at a mesh's top left switches the field). Everything here
works offline.</p>
<ol>
{chr(10).join(items)}
</ol>
{pdf_line}
</body></html>
"""
    out = html_dir / "index.html"
    write_text(out, page)
    return out


def _main(argv=None):
    """``python -m meshlap.report.pipeline eigenbasis NOTEBOOK | static DIR | page EXECUTED HTML |
    index DIR PAGES``"""
    import argparse
    import sys

    parser = argparse.ArgumentParser(prog="python -m meshlap.report.pipeline",
                                     description="Prime notebook 04's eigenbasis cache; "
                                                 "build the offline HTML edition.")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("eigenbasis", help="compute notebook 04's eigenbasis into its cache, "
                                          "timed (make report does it first, alone)")
    p.add_argument("notebook")
    p.add_argument("--quick", action="store_true")
    p = sub.add_parser("static", help="copy plotly.js and MathJax into DIR/_static")
    p.add_argument("dir")
    p = sub.add_parser("page", help="export one executed notebook as a page")
    p.add_argument("executed")
    p.add_argument("html")
    p = sub.add_parser("index", help="write DIR/index.html linking PAGES (and the PDF)")
    p.add_argument("dir")
    p.add_argument("pages", nargs="+")
    p.add_argument("--pdf")
    args = parser.parse_args(argv)
    try:
        if args.command == "eigenbasis":
            t = prime_eigenbasis(args.notebook, quick=args.quick)
            print(f"eigenbasis of {t['mesh']}, k = {t['k']}: {t['eigenbasis_cpu_s']:.1f} CPU s "
                  f"({t['eigenbasis_s']:.1f} s wall, load {t['cpu_load_1min']:.2f})")
        elif args.command == "static":
            copy_static(args.dir)
            print(f"wrote {Path(args.dir) / STATIC}")
        elif args.command == "page":
            if not Path(args.executed).is_file():
                raise PipelineError(f"{args.executed}: no executed notebook (run make notebooks)")
            export_page(args.executed, args.html)
            print(f"wrote {args.html}")
        else:
            print(f"wrote {build_index(args.dir, args.pages, pdf=args.pdf)}")
    except PipelineError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
