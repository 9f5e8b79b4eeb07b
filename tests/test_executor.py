"""phugoid.envelope.executor: one executor interface for many-point work (issue 18, item 2).

The same seed gives bit-identical results in this process, on process pools of 1, 2 and 4 workers
and on a Dask LocalCluster; a PhugoidError in one task is a TaskFailure and the rest completes; a
task whose worker dies is retried.  No published numbers: the checks are equalities between runs.
"""
from __future__ import annotations

import concurrent.futures as cf
import os
from pathlib import Path

import numpy as np
import pytest

from phugoid.envelope.executor import (MP_START_METHOD, ProcessPool, TaskFailure, chunk_seeds, open_executor,
                                       run_tasks)
from phugoid.errors import DataError, ModelError

CHUNK = 50          # samples per task: fixed, whatever the number of workers


def _sample_chunk(task):
    """A seeded Monte-Carlo-like chunk: the task index, its stream and a reduction."""
    k, seed, n = task
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    return k, x, float(np.sum(x * x))


def _tasks(seed, n_samples):
    n_chunks = -(-n_samples // CHUNK)
    seeds = chunk_seeds(seed, n_chunks)
    return [(k, seeds[k], min(CHUNK, n_samples - k * CHUNK)) for k in range(n_chunks)]


def _fails_on_three(task):
    if task == 3:
        raise ModelError("point 3 does not trim\nsecond line")
    return task * task


def _dies_once(task):
    """Task ``index`` kills its worker process on its first attempt (a marker file remembers)."""
    index, marker, value = task
    if index == 2 and not Path(marker).exists():
        Path(marker).write_text("died")
        os._exit(17)
    return value + 1


def _not_phugoid(task):
    if task == 1:
        raise ZeroDivisionError("a defect")
    return task


def _flat(results):
    return np.concatenate([r[1] for r in results])


@pytest.fixture(scope="module")
def reference():
    return run_tasks(_sample_chunk, _tasks(1234, 420))


def test_chunk_seeds_are_spawned_children():
    a, b = chunk_seeds(7, 3), chunk_seeds(7, 3)
    assert [s.spawn_key for s in a] == [(0,), (1,), (2,)]
    assert all(np.array_equal(x.generate_state(4), y.generate_state(4)) for x, y in zip(a, b))
    assert not np.array_equal(a[0].generate_state(4), a[1].generate_state(4))
    assert chunk_seeds(7, 0) == []
    with pytest.raises(DataError):
        chunk_seeds(7, -1)


def test_serial_results_in_task_order(reference):
    assert [r[0] for r in reference] == list(range(9))
    assert _flat(reference).shape == (420,)
    # the streams are the chunks' own: a different seed changes the numbers
    other = run_tasks(_sample_chunk, _tasks(1235, 420))
    assert not np.array_equal(_flat(other), _flat(reference))


@pytest.mark.parametrize("workers", [1, 2, 4])
def test_same_results_for_any_number_of_workers(reference, workers):
    with open_executor(workers=workers) as ex:
        assert (ex is None) == (workers == 1)
        got = run_tasks(_sample_chunk, _tasks(1234, 420), executor=ex)
    assert [r[0] for r in got] == list(range(9))
    assert np.array_equal(_flat(got), _flat(reference))
    assert [r[2] for r in got] == [r[2] for r in reference]


def test_plain_process_pool_executor_works_too(reference):
    with cf.ProcessPoolExecutor(2) as ex:
        got = run_tasks(_sample_chunk, _tasks(1234, 420), executor=ex)
    assert np.array_equal(_flat(got), _flat(reference))


def test_phugoid_error_is_a_task_failure_and_the_rest_completes():
    calls = []
    got = run_tasks(_fails_on_three, range(6), progress=lambda d, t: calls.append((d, t)))
    assert got[:3] == [0, 1, 4] and got[4:] == [16, 25]
    assert got[3] == TaskFailure(3, "point 3 does not trim\\nsecond line")
    assert calls[0] == (0, 6) and calls[-1] == (6, 6) and len(calls) == 7
    with open_executor(workers=2) as ex:
        par = run_tasks(_fails_on_three, range(6), executor=ex)
    assert par == got


def test_other_exceptions_propagate():
    with pytest.raises(ZeroDivisionError):
        run_tasks(_not_phugoid, range(3))
    with open_executor(workers=2) as ex, pytest.raises(ZeroDivisionError):
        run_tasks(_not_phugoid, range(3), executor=ex)


def test_a_killed_worker_is_retried(tmp_path):
    marker = tmp_path / "died"
    tasks = [(i, str(marker), 10 * i) for i in range(6)]
    with open_executor(workers=2) as ex:
        got = run_tasks(_dies_once, tasks, executor=ex)
        assert marker.exists()                          # the worker did die once
        assert got == [10 * i + 1 for i in range(6)]
        # the pool restarted itself: the same block keeps working
        assert run_tasks(_fails_on_three, [1, 2], executor=ex) == [1, 4]


def test_a_killed_worker_on_a_plain_pool_is_retried(tmp_path):
    marker = tmp_path / "died"
    tasks = [(i, str(marker), i) for i in range(4)]
    with cf.ProcessPoolExecutor(2) as ex:
        got = run_tasks(_dies_once, tasks, executor=ex)
    assert got == [1, 2, 3, 4]


def test_retries_exhausted_is_a_task_failure(tmp_path):
    marker = tmp_path / "died"
    with open_executor(workers=2) as ex:
        got = run_tasks(_dies_once, [(2, str(marker), 0)], executor=ex, retries=0)
    assert isinstance(got[0], TaskFailure) and got[0].index == 0
    assert "lost with its worker 1 times" in got[0].message and "\n" not in got[0].message


def test_open_executor_kinds():
    with open_executor() as ex:
        assert ex is None
    with open_executor(workers=0) as ex:
        assert (ex is None) == ((os.cpu_count() or 1) == 1)
    with open_executor(workers=3) as ex:
        assert isinstance(ex, ProcessPool) and isinstance(ex, cf.Executor)
        assert repr(ex) == f"ProcessPool(workers=3, start_method='{MP_START_METHOD}')"
    with pytest.raises(DataError, match="--workers"):
        with open_executor(workers=-1):
            pass


def test_dask_missing_is_one_line(monkeypatch):
    import builtins

    real = builtins.__import__

    def no_distributed(name, *args, **kwargs):
        if name == "distributed" or name.startswith("distributed."):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_distributed)
    with pytest.raises(DataError) as err:
        with open_executor(dask="local"):
            pass
    assert str(err.value) == "--dask needs dask[distributed]: pip install 'phugoid[scale]'"


@pytest.fixture(scope="module")
def dask_executor():
    pytest.importorskip("distributed")
    with open_executor(workers=2, dask="local") as ex:
        yield ex


def test_dask_local_cluster_gives_the_same_results(reference, dask_executor):
    got = run_tasks(_sample_chunk, _tasks(1234, 420), executor=dask_executor)
    assert np.array_equal(_flat(got), _flat(reference))
    assert run_tasks(_fails_on_three, range(5), executor=dask_executor) == run_tasks(_fails_on_three, range(5))
