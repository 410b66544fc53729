"""subtask.sweep(): the points of `subtask sweep` on this machine's threads or as the tasks of a
Dask cluster (docs/sweeps.md). The grid, the folder, the resume rule and the tables are the C++
of `subtask sweep`; only where a point runs differs, and never its numbers."""
import csv
import os
import sys
import tempfile
import time
from concurrent import futures as local_futures

from . import _core

# A point's files as they are stored, summary.json last: a complete one marks the point finished.
_POINT_FILES = ("timeseries.csv", "summary.json")


def _run_point(config, overrides):
    """A Dask task: runs one point in a scratch folder on the worker, returns its files' bytes
    and the worker's address, so that the client needs no file system shared with the worker."""
    import distributed
    with tempfile.TemporaryDirectory(prefix="subtask-point-") as scratch:
        _core._run_sweep_point(config, list(overrides), scratch)
        files = {}
        for name in _POINT_FILES:
            with open(os.path.join(scratch, name), "rb") as f:
                files[name] = f.read()
    return files, distributed.get_worker().address


def _store(folder, files):
    os.makedirs(folder, exist_ok=True)
    for name in _POINT_FILES:
        aside = os.path.join(folder, f".{name}.part")
        with open(aside, "wb") as f:
            f.write(files[name])
        os.replace(aside, os.path.join(folder, name))


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _await_workers(client, worker_timeout):
    import distributed
    try:
        client.wait_for_workers(1, timeout=worker_timeout)
    except distributed.TimeoutError:
        raise RuntimeError(f"no Dask worker joined the scheduler at {client.scheduler.address} within "
                           f"{worker_timeout:g} s") from None
    threads = sum(client.nthreads().values())
    return f"{threads} Dask worker thread{'s' if threads != 1 else ''} at {client.scheduler.address}"


def _run_on_dask(client, config, plan, todo, worker_timeout, finished):
    import distributed
    pending = {client.submit(_run_point, config, plan.overrides(i), pure=False): i for i in todo}
    count, alone_since = 0, None
    while pending:
        try:
            done, _ = distributed.wait(list(pending), timeout=1.0, return_when="FIRST_COMPLETED")
        except distributed.TimeoutError:  # a second without a result: are there workers left?
            alone_since = None if client.nthreads() else (alone_since or time.monotonic())
            if alone_since is None or time.monotonic() - alone_since < worker_timeout:
                continue
            for future, i in pending.items():
                count += 1
                finished(count, i, f"no Dask worker left for {worker_timeout:g} s")
                future.cancel()
            return
        for future in done:
            i = pending.pop(future)
            count += 1
            try:
                files, worker = future.result()
                _store(plan.folder(i), files)
                finished(count, i, None, f" on {worker}")
            except Exception as e:  # the point's RuntimeError, a lost worker (KilledWorker), a full disk
                finished(count, i, e)
            future.release()


def sweep(config, sets, out="sweep", client=None, jobs=0, quiet=False, worker_timeout=60.0):
    """Runs a sweep as `subtask sweep CONFIG --set ... --out OUT` does; returns sweep.csv's rows.

    sets: the --set arguments, "KEY=V1,V2,..." (a single value applies to every point), e.g.
    ["controller.k=0,50,500", "duration=4"]. out: the folder of the points and tables, the same
    layout as the CLI's, so that either resumes the other: points whose summary.json is
    complete are not run again. client: a dask.distributed Client to run each point as a task
    on its workers (each needs this package and the config, and the files it names, at the same
    path; the points' files come back to this process and are written here); None runs them on
    `jobs` threads here (0: one per core). worker_timeout [s]: how long the client may have no
    worker (at the start, or all lost) before the points left fail. Progress goes to stderr
    unless quiet.

    Each row is a dict of strings, the swept keys and the metrics as sweep.csv has them.
    Raises ValueError for a bad config or value (before any point runs) or a folder that holds
    another sweep, RuntimeError naming each point that could not run (run again to retry).
    """
    plan = _core._Sweep(os.fspath(config), list(sets), os.fspath(out))
    plan.claim()
    todo = [i for i in range(len(plan)) if not plan.finished(i)]
    if client is None:
        workers = max(1, min(jobs or os.cpu_count() or 1, len(todo)))
        where = f"{workers} thread{'s' if workers != 1 else ''}"
    else:
        where = _await_workers(client, worker_timeout) if todo else "Dask"
    if not quiet:
        print(f"[sweep] {len(plan)} points: {len(plan) - len(todo)} done before, {len(todo)} to run on {where}",
              file=sys.stderr, flush=True)

    failures = []
    started = time.monotonic()

    def finished(count, i, error, on=""):
        if error is not None:
            failures.append(f"{plan.name(i)}: {error}")
        if not quiet or error is not None:
            print(f"[sweep {count}/{len(todo)}] {plan.name(i)}: {'done' if error is None else error}{on}"
                  f" (at {time.monotonic() - started:.1f} s)", file=sys.stderr, flush=True)

    if client is None:
        with local_futures.ThreadPoolExecutor(workers) as pool:
            pending = {pool.submit(plan.run, i): i for i in todo}
            for count, future in enumerate(local_futures.as_completed(pending), 1):
                finished(count, pending[future], future.exception())
    elif todo:
        _run_on_dask(client, os.path.abspath(config), plan, todo, worker_timeout, finished)
    if failures:
        raise RuntimeError(f"{len(failures)} of {len(plan)} points did not finish (run the sweep again to retry "
                           "them):\n  " + "\n  ".join(failures))
    plan.tabulate()
    return _rows(os.path.join(out, "sweep.csv"))
