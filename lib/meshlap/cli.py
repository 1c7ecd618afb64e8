"""Command line: ``meshlap check|list|fetch`` (also ``python -m meshlap``).

Exit status: 0 on success, 2 on a mesh error (bad file, unknown name, failed download) or a
usage error, 130 on Ctrl-C. Errors are one line on stderr, ``meshlap: <message>``, never a
traceback; warnings (e.g. polygons triangulated on load) are one line each,
``meshlap: warning: <message>``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import warnings

from meshlap.mesh import SUPPORTED_EXTENSIONS, MeshError


def _load_target(target):
    """A file path if it exists or looks like one no dataset name matches, else a dataset name."""
    from meshlap import datasets
    from meshlap.mesh import load_mesh

    if os.path.isfile(target):
        return load_mesh(target)
    if os.path.splitext(target)[1].lower() in SUPPORTED_EXTENSIONS:
        try:
            hit = datasets.path(target)
        except MeshError:
            hit = None
        return load_mesh(hit if hit is not None else target)  # "no such file" when missing
    return datasets.load(target)


def _cmd_check(args):
    from meshlap.mesh import check_mesh

    V, F = _load_target(args.target)
    report = check_mesh(V, F, source=args.target)
    print(json.dumps(report.as_dict(), indent=2) if args.json else report)
    return 0


def _cmd_list(args):
    from meshlap import datasets

    rows = datasets.available(include_remote=not args.local)
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    width = max([len("name")] + [len(r["name"]) for r in rows])
    swidth = max([len("source")] + [len(r["source"]) for r in rows])
    print(f"{'name':<{width}}  {'source':<{swidth}}  path")
    for r in rows:
        remote = r["source"] == "manifest"
        where = r["path"] or ("(not downloaded: meshlap fetch NAME)" if remote else "")
        print(f"{r['name']:<{width}}  {r['source']:<{swidth}}  {where}")
    return 0


def _cmd_fetch(args):
    from meshlap import datasets

    for name in args.names:
        target = datasets.fetch(name, force=args.force, timeout=args.timeout)
        print(f"{name}: {target}")
    return 0


def build_parser():
    """The argparse parser (exposed for documentation and tests)."""
    parser = argparse.ArgumentParser(
        prog="meshlap", description="Load, check and fetch triangle meshes."
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("check", help="print a mesh's topology and quality report")
    p.add_argument("target", metavar="FILE_OR_NAME", help="a mesh file or a dataset name")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.set_defaults(func=_cmd_check)

    p = sub.add_parser("list", help="list the meshes that can be loaded by name")
    p.add_argument("--local", action="store_true", help="omit manifest meshes not downloaded")
    p.add_argument("--json", action="store_true", help="print the list as JSON")
    p.set_defaults(func=_cmd_list)

    p = sub.add_parser("fetch", help="download manifest meshes into the cache, verified")
    p.add_argument("names", metavar="NAME", nargs="+")
    p.add_argument("--force", action="store_true", help="download even if already cached")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds (default 60)")
    p.set_defaults(func=_cmd_fetch)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    text = " ".join(str(message).split())
    print(f"meshlap: warning: {text}", file=sys.stderr)


def main(argv=None):
    """Run the CLI; returns the exit status (the console script passes it to ``sys.exit``)."""
    args = build_parser().parse_args(argv)
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        try:
            return args.func(args)
        except MeshError as exc:
            print(f"meshlap: {' '.join(str(exc).split())}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("meshlap: interrupted", file=sys.stderr)
            return 130
        except BrokenPipeError:  # `meshlap list | head`
            return 0
