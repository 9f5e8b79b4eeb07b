"""numba's on-disk cache shared by several processes (the linear simulation's compiled entries).

numba names a compiled function's symbol after its qualified name and a counter that starts afresh in
every process.  The single-run entries of core/lsim_kernels.py are closures, one per size: compiled
first in two different processes, two sizes of one closure would get the same symbol, and a third
process loading both from the cache would run one size's code with the other's environment (found in
a fresh clone: the benchmarks compiled one size each, the next run crashed with "SystemError ...
returned a result with an exception set").  Each size now has its own name; this test replays the
sequence in a fresh cache directory and checks the third process's responses against the numpy path.
"""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

CODE = """
import sys
import numpy as np
import phugoid
ac = phugoid.load_aircraft("boeing747")
t = np.arange(2001) * 0.01
u = np.where((t > 1.0) & (t < 2.0), 0.01, 0.0)
for size in sys.argv[1].split(","):
    if size == "4":
        model, inp = phugoid.longitudinal_model(ac, "cruise_high"), {"elevator": u}
    else:
        model, inp = phugoid.lateral_model(ac, "cruise_high", form="fifth"), {"aileron": u}
    x = [phugoid.simulate_linear(model, t, inp, outputs=(), backend=b).states for b in ("numba", "numpy")]
    err = float(np.abs(x[0] - x[1]).max() / np.abs(x[1]).max())
    assert err < 1e-9, (size, err)
    print(size, "ok")
"""


def _run(sizes, env):
    return subprocess.run([sys.executable, "-c", CODE, sizes], env=env, capture_output=True, text=True, timeout=300)


def test_two_sizes_compiled_in_two_processes_run_together_from_the_cache(tmp_path):
    pytest.importorskip("numba")
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), OPENBLAS_NUM_THREADS="1")
    for sizes in ("4", "5", "4,5", "5,4"):
        r = _run(sizes, env)
        assert r.returncode == 0, f"sizes {sizes}: {r.stderr[-600:]}"
        assert r.stdout.split() == [x for s in sizes.split(",") for x in (s, "ok")]
    assert any(tmp_path.rglob("*entry_na4_m1*.nbi")) and any(tmp_path.rglob("*entry_na5_m1*.nbi"))
