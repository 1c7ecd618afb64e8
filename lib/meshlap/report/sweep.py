"""Parameter sweeps: one function over many settings, in processes, cached on disk.

:func:`run` calls ``fn(**setting)`` for every setting of a list and returns the results in the
list's order. Three properties the report relies on:

* **All cores, or any executor.** Settings not in the cache are computed in a pool of
  ``workers`` processes (``concurrent.futures``, fork start method, so a notebook's own
  functions can be swept), or by any ``concurrent.futures.Executor`` passed as ``executor=``
  (a dask cluster's, to go beyond one machine); every call runs with BLAS/OpenMP limited to one
  thread (``threadpoolctl``), so two workers do not oversubscribe two cores.
* **Same bytes whatever the number of workers.** Each result is a JSON document (its keys
  sorted, floats written by ``repr``, so they round-trip exactly); the call is the same in a
  worker as in this process (one thread either way, no shared state), and results are put
  back in the order of the settings. ``tests/test_sweep.py`` checks 1 against 2 workers.
* **Both cores busy to the end.** With ``cost=`` (an estimate per setting) the largest
  settings start first, so the pool does not end on one long setting while a worker idles.
* **Recompute only what changed.** A result is stored as ``<key>.json`` in the cache folder
  (written atomically), the key the sha256 of the function's name, the setting, the sha256 of
  the mesh the setting names (``meshes``) and the code version (by default a hash of the
  library's math modules and of the file defining ``fn``). A rerun reads every stored result;
  editing one setting, one mesh or the code recomputes exactly the settings it touches.

A progress bar (tqdm) counts the computed settings; it is shown when stderr is a terminal or
in a notebook, and stays quiet in ``make`` logs otherwise.
"""

from __future__ import annotations

import concurrent.futures
import hashlib
import inspect
import json
import multiprocessing
import os
import time
from pathlib import Path

from meshlap import _progress
from meshlap._files import write_text

__all__ = ["code_version", "run", "SweepStats"]

_LIB = Path(__file__).resolve().parents[1]


def code_version(fn, *, exclude=()):
    """sha256 of the library's math modules (``meshlap/*.py``, not the report or the CLI) and of
    the source file defining ``fn`` (if it has one): what a cached result depends on.

    ``exclude``: names of math modules (``"blind.py"``) the cells provably do not depend on, so
    that editing one does not recompute them (put what they do use of it in the version)."""
    h = hashlib.sha256()
    files = sorted(f for f in _LIB.glob("*.py") if f.name not in set(exclude))
    try:
        where = inspect.getsourcefile(fn) if fn is not None else None
    except TypeError:  # a builtin or C function: its name stands for it
        where = None
    if where is not None and Path(where).is_file():
        files.append(Path(where))
    for f in files:
        h.update(f.name.encode())
        h.update(f.read_bytes())
    if fn is not None:
        h.update(f"{getattr(fn, '__module__', '')}.{getattr(fn, '__qualname__', '')}".encode())
        if where is None or not Path(where).is_file():  # typed in a notebook: its own source
            try:
                h.update(inspect.getsource(fn).encode())
            except (OSError, TypeError):
                pass
    return h.hexdigest()


class SweepStats(list):
    """The results (a list, in the order of the settings), with ``computed`` and ``cached``
    counts of the last :func:`run` and ``seconds``: the CPU time the distinct results took to
    compute (of the process that ran each call: in a local worker, that call's alone; wall
    time would count the other jobs on the machine too), cached ones included (kept beside
    each result, in ``<key>.seconds``), so that a run from the cache still reports what a cold
    run costs."""

    computed = 0
    cached = 0
    seconds = 0.0


def _dump(obj, what):
    try:
        return json.dumps(obj, sort_keys=True, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{what}: not plain JSON data ({exc})") from None


def _key(name, setting, meshes, version):
    mesh = setting.get("mesh") if isinstance(setting, dict) else None
    doc = {"fn": name, "setting": setting, "version": version,
           "mesh_sha256": meshes.get(mesh) if mesh is not None else None}
    return hashlib.sha256(_dump(doc, "settings").encode()).hexdigest()


def _call(fn, setting):
    """``fn(**setting)`` on one thread, as the JSON text of its result and its CPU seconds."""
    from threadpoolctl import threadpool_limits

    start = time.process_time()
    with threadpool_limits(limits=1):
        result = fn(**setting)
    return _dump(result, f"fn: the result for {setting!r}"), time.process_time() - start


def _cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def run(fn, settings, *, cache=None, meshes=None, version=None, workers=None, progress=None,
        desc="sweep", executor=None, cost=None):
    """``[fn(**s) for s in settings]``, in processes, reusing cached results.

    Parameters
    ----------
    fn : callable
        ``fn(**setting) -> result``, deterministic, the result plain JSON data (dicts, lists,
        numbers, strings; finite floats). A module-level function or one defined in the notebook.
    settings : list of dict
        Keyword arguments of each call, plain JSON data. A key ``"mesh"`` names the mesh the
        call reads; its sha256 (``meshes``) enters the cache key.
    cache : path-like, optional
        Folder of the stored results (created; under ``build/``). None: nothing is stored.
    meshes : dict, optional
        Mesh name -> sha256 of its arrays or file.
    version : str, optional
        The code version in the key; default :func:`code_version` of ``fn``.
    workers : int, optional
        Processes, >= 1; default the cores this process may use. 1 computes in this process.
    progress : bool, optional
        A tqdm bar; None: when stderr is a terminal or in a notebook.
    desc : str
        The bar's label.
    executor : concurrent.futures.Executor, optional
        Where to compute the settings instead of the local pool (``workers`` is then ignored):
        any executor whose ``submit`` returns futures that ``concurrent.futures.as_completed``
        accepts, e.g. ``dask.distributed.Client(cluster).get_executor()`` to spread a sweep over
        a cluster (``fn`` must then be picklable by it: dask's cloudpickle takes a notebook's
        own functions). It is not shut down. The results, the cache and their bytes are the
        same as with local processes (``tests/test_sweep.py`` runs a dask ``LocalCluster``).
    cost : callable, optional
        ``cost(setting) -> number``, a rough estimate of a setting's compute time: the settings
        to compute are started largest first (ties in the order given), so that the workers
        finish together instead of one running the last long setting alone. It orders the
        work only: the results, their order and the cache are the same with any ``cost``.

    Returns
    -------
    SweepStats
        The results in the order of ``settings`` (each decoded from its JSON text, so a
        computed and a cached result are equal to the bit), with ``computed`` and ``cached``.

    Raises
    ------
    ValueError
        Bad ``settings`` or ``workers``, or a result that is not plain JSON (one line).
    """
    if not callable(fn):
        raise ValueError(f"fn: expected a function, got {type(fn).__name__}")
    settings = list(settings)
    for s in settings:
        if not isinstance(s, dict):
            raise ValueError(f"settings: each setting must be a dict, got {type(s).__name__}")
    workers = _cores() if workers is None else workers
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers: must be an integer >= 1, got {workers!r}")
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise ValueError(f"executor: expected a concurrent.futures.Executor (with submit), got "
                         f"{type(executor).__name__}")
    meshes = dict(meshes or {})
    version = code_version(fn) if version is None else str(version)
    name = f"{getattr(fn, '__module__', '?')}.{getattr(fn, '__qualname__', repr(fn))}"
    keys = [_key(name, s, meshes, version) for s in settings]
    folder = Path(cache) if cache is not None else None
    texts, seconds = {}, {}
    if folder is not None:
        for k in set(keys):
            f = folder / f"{k}.json"
            if f.is_file():
                texts[k] = f.read_text(encoding="utf-8")
                t = folder / f"{k}.seconds"
                seconds[k] = float(t.read_text()) if t.is_file() else 0.0
    todo = {}
    for k, s in zip(keys, settings, strict=True):
        if k not in texts:
            todo.setdefault(k, s)
    if cost is not None:
        if not callable(cost):
            raise ValueError(f"cost: expected a function of a setting, got {type(cost).__name__}")
        estimates = {k: float(cost(s)) for k, s in todo.items()}
        todo = dict(sorted(todo.items(), key=lambda ks: -estimates[ks[0]]))  # stable: ties kept
    bar = _progress.bar(len(todo), enabled=progress, desc=desc, unit="run")

    def store(k, done):
        texts[k], seconds[k] = done
        if folder is not None:
            write_text(folder / f"{k}.seconds", f"{done[1]!r}\n")
            write_text(folder / f"{k}.json", done[0])  # last: its presence means complete
        bar.update(1)

    try:
        if executor is not None and todo:
            futures = {executor.submit(_call, fn, s): k for k, s in todo.items()}
            for fut in concurrent.futures.as_completed(futures):
                store(futures[fut], tuple(fut.result()))
        elif workers == 1 or len(todo) <= 1:
            for k, s in todo.items():
                store(k, _call(fn, s))
        else:
            ctx = multiprocessing.get_context("fork")
            with concurrent.futures.ProcessPoolExecutor(min(workers, len(todo)),
                                                        mp_context=ctx) as pool:
                futures = {pool.submit(_call, fn, s): k for k, s in todo.items()}
                for fut in concurrent.futures.as_completed(futures):
                    store(futures[fut], fut.result())
    finally:
        bar.close()
    out = SweepStats(json.loads(texts[k]) for k in keys)
    out.computed, out.cached = len(todo), len(set(keys)) - len(todo)
    out.seconds = float(sum(seconds[k] for k in set(keys)))
    return out
