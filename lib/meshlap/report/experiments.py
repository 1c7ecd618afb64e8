"""Glue the report's notebooks share: named meshes with provenance, parameters, timings.

This sits on top of the library (it imports ``datasets``); the math modules never import it.
A notebook calls a few of these and reads like its section of the report.
"""

from __future__ import annotations

import time
import types
from dataclasses import dataclass

import numpy as np

from meshlap import datasets
from meshlap.report.results import mesh_record

__all__ = ["NamedMesh", "load_meshes", "parameters", "output_dir", "best_of", "with_noise",
           "smoothed_reference", "feature_edges", "feature_dihedrals", "cpu_seconds",
           "timed_eigenbasis"]


@dataclass(frozen=True)
class NamedMesh:
    """A mesh with the name it was loaded by and its provenance record for ``results.json``."""

    name: str
    V: np.ndarray
    F: np.ndarray
    record: dict

    @property
    def short_name(self):
        """The name without folder or ``procedural:`` prefix, short enough for a panel title."""
        return self.name.split("/")[-1].removeprefix("procedural:")


def load_meshes(names):
    """Load meshes by name (see :func:`meshlap.datasets.load`), each with its provenance record.

    Parameters
    ----------
    names : iterable of str

    Returns
    -------
    list of NamedMesh, in the order given.
    """
    out = []
    for name in names:
        # A course mesh missing locally is fetched from the manifest (sha256-checked, cached).
        V, F = datasets.load(name, download=True)
        src = datasets.path(name)
        rec = mesh_record(
            name, V, F, source=str(src.name) if src is not None else "procedural",
            sha256=datasets.sha256(name),
        )
        out.append(NamedMesh(name, V, F, rec))
    return out


#: Names IPython puts in a notebook's namespace, ``out_dir`` (where the outputs go: the
#: pipeline points it at a fresh temporary folder each run) and ``strict_claims`` (whether a
#: failed claim stops the run or is printed, :mod:`meshlap.report.claims`); none of them shapes
#: a result, so a hand run and the pipeline's write the same bytes.
_NOT_PARAMETERS = {"In", "Out", "exit", "quit", "get_ipython", "open", "out_dir", "strict_claims"}


def parameters(namespace):
    """The notebook's parameters, as papermill left them, for ``results.save(parameters=...)``.

    Call it in the first cell after the ``parameters`` cell, with ``globals()``: at that point the
    namespace holds the parameters cell's values (with papermill's injected overrides) and
    nothing else of the notebook's own, so nothing has to be typed twice.

    Parameters
    ----------
    namespace : dict
        ``globals()`` of the notebook.

    Returns
    -------
    dict
        Every public name bound to plain data (numbers, strings, lists, dicts, None), sorted;
        ``out_dir`` and ``strict_claims`` left out, so that results files do not depend on where
        they were written or on whether a failed claim would have stopped the run.
    """
    out = {}
    for name, value in namespace.items():
        if name.startswith("_") or name in _NOT_PARAMETERS:
            continue
        if isinstance(value, (types.ModuleType, types.FunctionType, type)) or callable(value):
            continue
        out[name] = value
    return dict(sorted(out.items()))


def output_dir(out_dir, *, own):
    """Where a notebook writes: ``out_dir``, except the report's own folder for a run on meshes
    of one's own.

    The report's ``figures/NN_name`` (the notebook's default ``out_dir``, which a plain papermill
    or Jupyter run uses) holds the report's results; a run on other meshes (``own``) that would
    write there goes to ``build/own/NN_name`` beside it instead (where ``meshlap notebook NB -p
    ...`` writes too), said in one line. Any other folder is used as given.

    Parameters
    ----------
    out_dir : str
        The notebook's ``out_dir`` parameter.
    own : bool
        True when the notebook runs on meshes other than the report's.

    Returns
    -------
    str
    """
    from pathlib import Path

    out = Path(out_dir)
    if own and out.parent.name == "figures" and (out.parent / "README.md").is_file():
        new = out.parent.parent / "build" / "own" / out.name
        print(f"{out.name}: your meshes' results go to {new} (figures/ holds the report's own)")
        return str(new)
    return out_dir


def best_of(fn, *, repeat=5, number=1):
    """Best wall time of ``fn()`` over ``repeat`` rounds of ``number`` calls, in seconds a call.

    The minimum, not the mean: on a shared machine the noise only ever adds time (as
    ``timeit.Timer.repeat`` recommends). The benchmarks in ``bench/`` use the same function.
    """
    best = float("inf")
    for _ in range(int(repeat)):
        start = time.perf_counter()
        for _ in range(int(number)):
            fn()
        best = min(best, (time.perf_counter() - start) / int(number))
    return best


def with_noise(meshes, sigma, *, seed=0):
    """The meshes with seeded Gaussian noise along their normals, ``sigma`` edge lengths
    (:func:`meshlap.noise.add_gaussian_noise` with ``relative_to="edge"``),
    each record naming the noise: the quick stand-ins for the course's noisy meshes.

    Parameters
    ----------
    meshes : list of NamedMesh
    sigma : float
        Standard deviation over the mesh's root mean squared edge length.
    seed : int

    Returns
    -------
    list of NamedMesh, same names, new positions and records (sha256 of the noisy arrays).
    """
    from meshlap import noise

    out = []
    for m in meshes:
        V = noise.add_gaussian_noise(m.V, m.F, sigma, seed=seed, direction="normal",
                                     relative_to="edge")
        rec = {**mesh_record(m.name, V, m.F, source=m.record.get("source")),
               "noise_sigma_over_h": float(sigma), "noise_seed": int(seed)}
        out.append(NamedMesh(m.name, V, m.F, rec))
    return out


def smoothed_reference(V, F, *, smoothing_h2=3.0):
    """A noisy mesh's own estimate of its surface: one implicit step of ``smoothing_h2`` h̄²
    with the input's operator (linear diffusion, no rescaling).

    The clean shape is unknown; this step removes the noise at the edge scale and leaves each
    crease as a band of bent edges. :func:`feature_edges` reads the creases from it, and the
    fold-overs of a flow are counted against its normals
    (:func:`meshlap.geometry.flipped_faces`), since the noisy input's own normals are partly
    folded already.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    smoothing_h2 : float
        The step, in units of the mean squared edge length h̄².

    Returns
    -------
    (n, 3) float64 array
    """
    from meshlap import geometry
    from meshlap import smoothing as smoothing_module

    h2 = float(geometry.vertex_mean_squared_edge_length(V, F).mean())
    return smoothing_module.implicit(V, F, smoothing_h2 * h2, 1, update=False,
                                     preserve_volume=False)


def feature_edges(reference, F, *, sharp=20.0, flat=5.0):
    """The sharp and the flat edges of a noisy mesh, read from its :func:`smoothed_reference`.

    On the noisy mesh noise and features both make large dihedral angles; on the reference an
    edge is *sharp* where it bends by more than ``sharp`` degrees, *flat* where it bends by
    less than ``flat`` (the edges between are neither). Judging a smoothing by its mean
    dihedral angle rewards rounding the creases off; the two means of
    :func:`feature_dihedrals` do not.

    Parameters
    ----------
    reference : (n, 3) float array
    F : (m, 3) int array
    sharp, flat : float
        Thresholds in degrees.

    Returns
    -------
    dict
        ``{"sharp": mask, "flat": mask}``, boolean over the interior edges in the order of
        :func:`meshlap.metrics.dihedral_angles`.
    """
    from meshlap import metrics

    angle, _ = metrics.dihedral_angles(reference, F)
    return {"sharp": angle > sharp, "flat": angle < flat}


def feature_dihedrals(P, F, edges):
    """Mean dihedral angle (radians) of ``P`` over the sharp and over the flat edges.

    Parameters
    ----------
    P : (n, 3) float array
    F : (m, 3) int array
    edges : dict
        From :func:`feature_edges` on the input.

    Returns
    -------
    dict
        ``{"sharp": float or None, "flat": float or None}`` (None where there is no such edge).
    """
    from meshlap import metrics

    angle, _ = metrics.dihedral_angles(P, F)
    rad = np.radians(angle)
    return {k: (float(rad[mask].mean()) if mask.any() else None) for k, mask in edges.items()}


def cpu_seconds():
    """CPU seconds of this process and of its finished (waited-for) children: a process pool's
    workers are included once the pool has shut down."""
    import resource

    me = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + kids.ru_utime + kids.ru_stime


def timed_eigenbasis(V, F, k, *, cache, sha256, workers=None):
    """:func:`meshlap.spectral.eigenbasis` with its cache, and what computing it cost.

    Timed on a cache miss; the time is kept beside the cache, in
    ``timing-<sha256[:16]>-<k>.json``, so that a later call which reads the basis from the
    cache reports the work, not the read. That is how ``make report`` times notebook 04's
    eigenbasis on a quiet machine: it fills the cache first, alone (``python -m
    meshlap.report.pipeline eigenbasis``), then runs the notebooks side by side. A cache filled
    without its time (copied from elsewhere) is timed by solving once more.

    Parameters
    ----------
    V, F : the mesh
    k : int
    cache : path-like
        The eigenbasis cache folder.
    sha256 : str
        The mesh's sha256 (its record's), naming the timing file.
    workers : int, optional
        As for ``eigenbasis`` (default: one process per core).

    Returns
    -------
    lam : (k,) array
    Phi : (n, k) array
    timing : dict
        ``eigenbasis_s`` (wall), ``eigenbasis_cpu_s`` (this process and its workers),
        ``workers``, ``cpu_load_1min`` (the 1-minute load when it was measured).
    """
    import os
    from pathlib import Path

    from meshlap import spectral
    from meshlap.report import results

    cache = Path(cache)
    n_workers = spectral.default_workers() if workers is None else workers
    before = set(cache.glob("*.npz")) if cache.is_dir() else set()
    t0, c0 = time.perf_counter(), cpu_seconds()
    lam, Phi = spectral.eigenbasis(V, F, k, cache=cache, workers=workers)
    wall, cpu = time.perf_counter() - t0, cpu_seconds() - c0
    stamp = cache / f"timing-{sha256[:16]}-{k}.json"
    new = set(cache.glob("*.npz")) - before
    known = results.load(stamp) if stamp.is_file() and not new else {}
    if new or "eigenbasis_cpu_s" not in known:
        if not new:  # a cache from elsewhere: time the work itself
            t0, c0 = time.perf_counter(), cpu_seconds()
            spectral.eigenbasis(V, F, k, workers=workers, progress=False)
            wall, cpu = time.perf_counter() - t0, cpu_seconds() - c0
        known = {"eigenbasis_s": wall, "eigenbasis_cpu_s": cpu, "workers": n_workers,
                 "cpu_load_1min": os.getloadavg()[0]}
        results.write_json(stamp, known)
    return lam, Phi, known


class CappedRun:
    """``fn(*args)`` in a forked child on one BLAS thread, stopped after ``cap`` seconds of its
    own CPU time; for timing a slow method honestly while the notebook goes on.

    The cap counts the child's CPU time (``/proc/<pid>/stat``; wall time where there is no
    ``/proc``), so "did not finish within ``cap`` s" holds however busy the machine is, and a
    finished run reports its CPU time (``os.wait4``). Start it, do other work, then call
    :meth:`result`.

    Examples
    --------
    >>> run = CappedRun(sum, range(10), cap=5.0)
    >>> r = run.result()
    >>> r["capped_at"] is None and r["seconds"] >= 0.0
    True
    """

    def __init__(self, fn, *args, cap):
        import os

        self.cap = float(cap)
        self._start = time.perf_counter()
        self.pid = os.fork()
        if self.pid == 0:  # the child: run, then leave without the parent's exit handlers
            code = 1
            try:
                from threadpoolctl import threadpool_limits

                with threadpool_limits(limits=1):
                    fn(*args)
                code = 0
            finally:
                os._exit(code)

    def _cpu(self):
        import os

        try:
            with open(f"/proc/{self.pid}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            return time.perf_counter() - self._start
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def result(self, poll=0.05):
        """``{"seconds": CPU seconds or None, "capped_at": None or cap}`` (waits for it)."""
        import os
        import signal

        while True:
            pid, status, usage = os.wait4(self.pid, os.WNOHANG)
            if pid:
                if os.waitstatus_to_exitcode(status) != 0:
                    raise RuntimeError(f"CappedRun: the child failed (status {status})")
                return {"seconds": usage.ru_utime + usage.ru_stime, "capped_at": None}
            if self._cpu() >= self.cap:
                os.kill(self.pid, signal.SIGKILL)
                os.wait4(self.pid, 0)
                return {"seconds": None, "capped_at": self.cap}
            time.sleep(poll)
