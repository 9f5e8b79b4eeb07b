"""One executor for all many-point work: :func:`run_tasks` over any ``concurrent.futures.Executor``.

Sweeps, studies, Monte Carlo samples and JSBSim envelopes split their work
into tasks (a chunk of grid points or of samples each, of a fixed size that
does not depend on the number of workers) and hand them to :func:`run_tasks`
with one executor:

* ``None``: the tasks run one after another in this process;
* a process pool (:func:`open_executor` with ``workers=N``);
* a Dask distributed ``Client.get_executor()`` (``dask="local"`` for a
  ``LocalCluster`` on this machine, ``dask="tcp://host:8786"`` for a cluster);
* any other object with the ``concurrent.futures.Executor`` protocol.

Each chunk draws its random numbers from its own stream,
``chunk_seeds(seed, n_chunks)[k]`` (:class:`numpy.random.SeedSequence`
``spawn``), so the results are bit-identical whatever runs the chunks.

Failures are per task, never fatal: a :class:`~phugoid.errors.PhugoidError`
inside a task becomes a :class:`TaskFailure` in its place; a task lost with its
worker process is submitted again (on a fresh pool if the pool broke).  Any
other exception is a defect and propagates.  Nothing here prints; ``progress``
is called as ``progress(done, total)`` [tasks].
"""
from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from phugoid.errors import DataError, PhugoidError, one_line

__all__ = ["TaskFailure", "chunk_seeds", "run_tasks", "open_executor", "ProcessPool", "MP_START_METHOD"]


@dataclass(frozen=True)
class TaskFailure:
    """A task that raised a :class:`~phugoid.errors.PhugoidError`, or was lost with its worker
    more often than ``retries`` allows: its position in the task list and a one-line message."""

    index: int
    message: str


@dataclass(frozen=True)
class _Failed:
    """What :func:`_guarded` returns from a worker for a PhugoidError (an exception object of a
    subclass with keyword-only arguments need not survive pickling; a string does)."""

    message: str


def _guarded(fn, task):
    """``fn(task)``, with a PhugoidError turned into :class:`_Failed` (runs in the worker)."""
    try:
        return fn(task)
    except PhugoidError as exc:
        return _Failed(one_line(str(exc)))


def chunk_seeds(seed: int | None, n_chunks: int) -> list:
    """The random-number streams of ``n_chunks`` chunks: ``SeedSequence(seed).spawn(n_chunks)``.

    Parameters
    ----------
    seed : int or None
        The seed of the whole computation (None: fresh entropy from the OS, not reproducible).
    n_chunks : int
        Number of chunks.

    Returns
    -------
    list of numpy.random.SeedSequence
        Chunk ``k`` always gets the same stream for the same ``seed``, whatever the number of
        workers or the order the chunks run in (numpy's ``SeedSequence.spawn``: independent,
        non-overlapping child streams).  Use ``numpy.random.default_rng(seeds[k])`` in chunk ``k``.
    """
    n = int(n_chunks)
    if n < 0:
        raise DataError(f"n_chunks must be zero or positive, got {n_chunks!r}")
    return np.random.SeedSequence(seed).spawn(n)


def _lost(exc: BaseException) -> bool:
    """True when a task failed because its worker (or the connection to it) was lost.

    Dask's exceptions are recognised by name, so that ``distributed`` is never imported here.
    """
    if isinstance(exc, BrokenProcessPool):
        return True
    return any(t.__name__ in ("KilledWorker", "CommClosedError") for t in type(exc).__mro__)


def _renewed(executor):
    """An executor to resubmit to after ``executor`` broke: (executor, pool we must shut down or None)."""
    if hasattr(executor, "restart"):
        executor.restart()
        return executor, None
    if isinstance(executor, cf.ProcessPoolExecutor):
        fresh = cf.ProcessPoolExecutor(max_workers=executor._max_workers, mp_context=executor._mp_context)
        return fresh, fresh
    return executor, None


def run_tasks(fn, tasks, *, executor=None, progress=None, retries: int = 2) -> list:
    """``[fn(task) for task in tasks]`` on an executor, with failures recorded per task.

    Parameters
    ----------
    fn : callable
        A module-level (picklable) function of one task.
    tasks : sequence
        Picklable task objects (e.g. a chunk of grid points and its seed).
    executor : concurrent.futures.Executor, optional
        Where the tasks run (:func:`open_executor`); None: one after another in this process.
    progress : callable, optional
        ``progress(done, total)`` [tasks], called with ``done = 0`` first and after every task
        (:class:`phugoid.envelope.progress.StderrProgress`).
    retries : int
        How many times a task lost with its worker is submitted again.

    Returns
    -------
    list
        ``fn(task)`` or a :class:`TaskFailure`, in task order.

    Notes
    -----
    A :class:`~phugoid.errors.PhugoidError` inside ``fn`` is a :class:`TaskFailure` (not
    retried: the same task would fail again).  A task lost with its worker
    (``concurrent.futures.process.BrokenProcessPool``; Dask's ``KilledWorker`` or
    ``CommClosedError``) is submitted again up to ``retries`` times, on a fresh pool when the
    process pool broke (a :class:`ProcessPool` restarts itself; a plain
    ``ProcessPoolExecutor`` is replaced by a new one of the same size for the rest of this
    call), then it is a :class:`TaskFailure`.  A dying worker breaks every task then
    running in the pool, so each of those uses one of its retries.  Any other exception
    propagates after the remaining tasks are cancelled.
    """
    tasks = list(tasks)
    total = len(tasks)
    retries = int(retries)
    if retries < 0:
        raise DataError(f"retries must be zero or positive, got {retries}")
    results: list = [None] * total
    done = 0
    if progress is not None:
        progress(0, total)
    if executor is None:
        for i, task in enumerate(tasks):
            r = _guarded(fn, task)
            results[i] = TaskFailure(i, r.message) if isinstance(r, _Failed) else r
            done += 1
            if progress is not None:
                progress(done, total)
        return results
    attempts = [0] * total
    pending = list(range(total))
    owned = None
    try:
        while pending:
            futures, broke, unsent = {}, False, []
            for k, i in enumerate(pending):
                try:
                    futures[executor.submit(_guarded, fn, tasks[i])] = i
                except BrokenProcessPool:
                    broke, unsent = True, pending[k:]
                    break
            pending = list(unsent)
            for fut in cf.as_completed(futures):
                i = futures[fut]
                try:
                    r = fut.result()
                except Exception as exc:  # noqa: BLE001 - sorted below: lost worker or defect
                    if not _lost(exc):
                        for f in futures:
                            f.cancel()
                        raise
                    broke = broke or isinstance(exc, BrokenProcessPool)
                    attempts[i] += 1
                    if attempts[i] <= retries:
                        pending.append(i)
                        continue
                    r = _Failed(f"task {i} lost with its worker {attempts[i]} times "
                                f"({type(exc).__name__}: {one_line(str(exc))})")
                results[i] = TaskFailure(i, r.message) if isinstance(r, _Failed) else r
                done += 1
                if progress is not None:
                    progress(done, total)
            pending.sort()
            if broke and pending:
                executor, new = _renewed(executor)
                if new is not None:
                    if owned is not None:
                        owned.shutdown(wait=False, cancel_futures=True)
                    owned = new
    finally:
        if owned is not None:
            owned.shutdown(wait=True, cancel_futures=True)
    return results


MP_START_METHOD = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
"""How the process pool starts its workers: ``forkserver`` where the platform has it (Linux),
else ``spawn`` (Windows, where it is the only method).  Not ``fork``: forking a process that
runs threads (a Dask client, a plotting back end, OpenBLAS) can deadlock the child, and
Python 3.14 no longer forks by default for that reason.  ``forkserver`` forks each worker
from a small single-threaded server process started once, so it is safe like ``spawn`` and
starts workers faster once the server runs."""


class ProcessPool(cf.Executor):
    """A process pool that :func:`run_tasks` can restart when a worker dies.

    Parameters
    ----------
    workers : int
        Worker processes.
    start_method : str
        ``multiprocessing`` start method (default :data:`MP_START_METHOD`).

    Notes
    -----
    A ``concurrent.futures.ProcessPoolExecutor`` is unusable once one of its workers dies
    (``BrokenProcessPool``); :meth:`restart` replaces it by a new pool of the same size, so
    one ``with open_executor(workers=N)`` block survives a killed worker.
    """

    def __init__(self, workers: int, *, start_method: str = MP_START_METHOD):
        self.workers = int(workers)
        self._context = multiprocessing.get_context(start_method)
        self._pool = cf.ProcessPoolExecutor(max_workers=self.workers, mp_context=self._context)

    def submit(self, fn, /, *args, **kwargs):
        return self._pool.submit(fn, *args, **kwargs)

    def restart(self) -> None:
        """Drop the current pool (broken or not) and start a new one of the same size."""
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = cf.ProcessPoolExecutor(max_workers=self.workers, mp_context=self._context)

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        self._pool.shutdown(wait=wait, cancel_futures=cancel_futures)

    def __repr__(self) -> str:
        return f"ProcessPool(workers={self.workers}, start_method={self._context.get_start_method()!r})"


_DASK_MISSING = "--dask needs dask[distributed]: pip install 'phugoid[scale]'"


@contextmanager
def open_executor(workers: int | None = None, dask: str | None = None):
    """The executor of a many-point computation, shut down when the block ends.

    Parameters
    ----------
    workers : int, optional
        Worker processes: None or 1 (and no ``dask``): serial, yields None; 0: ``os.cpu_count()``;
        N > 1: a :class:`ProcessPool` of N processes (start method :data:`MP_START_METHOD`).
        With ``dask="local"``: the number of workers of the local cluster (default 2).
    dask : str, optional
        ``"local"``: a ``distributed.LocalCluster(n_workers=workers or 2, threads_per_worker=1,
        processes=True)`` started here and closed at the end; an address
        (``"tcp://host:8786"``): a client of that running scheduler.

    Yields
    ------
    concurrent.futures.Executor or None
        For Dask, ``Client.get_executor(pure=False)`` (a task submitted again after
        ``KilledWorker`` is a new task, not the remembered failure).

    Raises
    ------
    DataError
        ``dask`` given without the ``distributed`` package, or a negative ``workers``.
    """
    n = None if workers is None else int(workers)
    if n is not None and n < 0:
        raise DataError(f"--workers must be 0 (every core) or a positive number, got {workers}")
    if n == 0:
        n = os.cpu_count() or 1
    if dask is None:
        if n is None or n == 1:
            yield None
            return
        pool = ProcessPool(n)
        try:
            yield pool
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
        return
    try:
        import distributed
    except ImportError:
        raise DataError(_DASK_MISSING) from None
    cluster = None
    try:
        if dask == "local":
            cluster = distributed.LocalCluster(n_workers=n or 2, threads_per_worker=1, processes=True,
                                               dashboard_address=None)
            client = distributed.Client(cluster)
        else:
            client = distributed.Client(dask)
    except (OSError, ValueError) as exc:
        if cluster is not None:
            cluster.close()
        raise DataError(f"--dask {dask}: cannot connect to the Dask scheduler ({one_line(str(exc))})") from None
    try:
        yield client.get_executor(pure=False)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
