"""The options of every many-point command: where its tasks run (--workers N, --dask ADDRESS|local).

:func:`add_parallel_args` adds them; :func:`executor_from_args` turns them into the
:func:`phugoid.envelope.executor.open_executor` context manager, whose executor goes to
:func:`phugoid.envelope.executor.run_tasks`.  The results do not depend on these options
(fixed-size chunks, seeded per chunk: docs/scale.md).
"""
from __future__ import annotations

import argparse


def _workers(text: str) -> int:
    """argparse type of --workers: 0 (every core) or a positive whole number."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of worker processes, got '{text}'") from None
    if n < 0:
        raise argparse.ArgumentTypeError(f"expected 0 (every core) or a positive number of workers, got '{text}'")
    return n


def add_parallel_args(parser) -> None:
    """Add --workers N (default 1: in this process; 0: one per core) and --dask ADDRESS|local."""
    g = parser.add_argument_group("parallel", "where the work runs; the results are the same either way "
                                  "(docs/scale.md)")
    g.add_argument("--workers", type=_workers, default=1, metavar="N",
                   help="worker processes on this machine (default 1: in this process; 0: one per core); "
                        "with --dask local, the workers of the local cluster")
    g.add_argument("--dask", metavar="ADDRESS|local",
                   help="run on a Dask cluster: its scheduler address (tcp://host:8786) or 'local' for a "
                        "LocalCluster on this machine (needs dask[distributed]: pip install 'phugoid[scale]')")


def executor_from_args(args):
    """The :func:`~phugoid.envelope.executor.open_executor` context manager of --workers and --dask."""
    from phugoid.envelope.executor import open_executor

    dask = getattr(args, "dask", None)
    workers = getattr(args, "workers", 1)
    if dask is not None and workers == 1:
        workers = None          # --dask local: the cluster's default size
    return open_executor(workers=workers, dask=dask)
