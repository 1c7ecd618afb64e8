"""One rule for progress bars: shown on a terminal or in a Jupyter kernel, quiet when piped."""

from __future__ import annotations

import sys


def _in_notebook():
    """True in a Jupyter kernel (where tqdm draws a bar though stderr is not a terminal)."""
    shell = sys.modules.get("IPython")
    ip = shell.get_ipython() if shell is not None and hasattr(shell, "get_ipython") else None
    return ip is not None and getattr(ip, "kernel", None) is not None


def bar(total, *, enabled=None, desc, unit):
    """A tqdm bar on stderr over ``total`` steps, disabled unless ``enabled`` (None: when stderr
    is a terminal or in a notebook) and there is more than one step."""
    if enabled is None:
        enabled = sys.stderr.isatty() or _in_notebook()
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                disable=not enabled or total <= 1)
