"""numba kernels work where no cache directory can be written.

numba refuses ``cache=True`` with "no locator available" when neither the
``__pycache__`` next to the source nor the user cache directory can be
written (a read-only install with a read-only home); the kernels must then
compile in memory and give the numpy backend's results.
"""
from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

import phugoid

pytest.importorskip("numba")

CODE = """
import warnings
warnings.simplefilter("error")
import numpy as np
import phugoid
assert phugoid.__file__.startswith({root!r}), phugoid.__file__
kw = dict(mach=np.linspace(0.5, 0.8, 4), altitude=[0.0, 3000.0])
a = phugoid.sweep("xv5a", backend="numba", **kw)
b = phugoid.sweep("xv5a", backend="numpy", **kw)
for ax in a.axes:
    np.testing.assert_allclose(np.sort_complex(a.roots[ax]), np.sort_complex(b.roots[ax]), rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(np.sort(a.codes[ax]), np.sort(b.codes[ax]))
ac = phugoid.load_aircraft("boeing747")
m = phugoid.longitudinal_model(ac, ac.condition("cruise_high"))
t = np.arange(2001) * 0.025
u = {{"elevator": np.where((t > 1) & (t < 2), 0.01, 0.0)}}
y1 = phugoid.simulate_linear(m, t, u, backend="numba")
y0 = phugoid.simulate_linear(m, t, u, backend="numpy")
np.testing.assert_allclose(y1.states, y0.states, rtol=1e-10, atol=1e-12)
"""


def test_numba_without_writable_cache(tmp_path):
    src = pathlib.Path(phugoid.__file__).parent
    root = tmp_path / "site"
    shutil.copytree(src, root / "phugoid", ignore=shutil.ignore_patterns("__pycache__"))
    for d in [root / "phugoid", *(p for p in (root / "phugoid").rglob("*") if p.is_dir())]:
        (d / "__pycache__").write_text("")          # a file: no cache directory can be made here
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(PYTHONPATH=str(root), HOME="/dev/null", XDG_CACHE_HOME="/dev/null/cache",
               PYTHONDONTWRITEBYTECODE="1")
    r = subprocess.run([sys.executable, "-c", CODE.format(root=str(root))], capture_output=True,
                       text=True, timeout=120, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
