"""Benchmark: ``phugoid.simulate_linear`` against ``scipy.signal.lsim`` (zero-order hold).

The problem: the Boeing 747 cruise-high longitudinal model (``phugoid.longitudinal_model``,
4 states), a 1 deg elevator doublet (start 1 s, 1 s each way) sampled at 0.025 s over
0-300 s: 12,001 samples.  Both sides get the continuous model and the input samples and
return the state history; both discretise with the exact zero-order hold
(``expm`` of the augmented matrix) on every call:

* phugoid: ``phugoid.simulate_linear(model, t, {"elevator": de}, outputs=())`` (states
  only, the work lsim does), with ``backend="auto"`` as a user calls it, and with
  ``backend="numpy"`` and ``backend="numba"`` named;
* scipy: ``scipy.signal.lsim((A, B, I, 0), de, t, interp=False)``.

The call with phugoid's default derived outputs (gamma, n_z, h: one more integrated state)
is timed too and printed, not in a ratio.  Results are checked equal (largest difference
over each state's largest magnitude below 1e-9) before timing.  Imports, the first call
(numpy warm-up, or the numba compile / on-disk cache load) are printed on their own lines.
``backend="auto"`` picks numba only for large problems or once the kernel is loaded, so the
``auto`` figures are measured first, before the numba kernel is touched.

Last line:

    linear_sim: vs_lsim=<x>x numpy_vs_lsim=<x>x numba_vs_lsim=<x>x

Run: python benchmarks/bench_linear_sim.py   (about 5-10 s)
"""
from __future__ import annotations

import sys
import time

t_start = time.perf_counter()
import numpy as np  # noqa: E402

t_np = time.perf_counter()
import phugoid  # noqa: E402

t_ph = time.perf_counter()
import scipy.signal  # noqa: E402

t_sp = time.perf_counter()

from _timing import fmt, interleaved, machine, timed_once  # noqa: E402

REPEATS = 15
TOL = 1e-9


def doublet(t, amplitude, start, width):
    """+amplitude for ``width`` seconds from ``start``, then -amplitude for ``width``."""
    return amplitude * (((t >= start) & (t < start + width)).astype(float)
                        - ((t >= start + width) & (t < start + 2 * width)).astype(float))


def main():
    print(f"imports: numpy {fmt(t_np - t_start)}, phugoid {fmt(t_ph - t_np)}, "
          f"scipy.signal {fmt(t_sp - t_ph)} (outside every timed region)")
    print(machine())
    model = phugoid.longitudinal_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    t = np.arange(12001) * 0.025
    de = doublet(t, np.radians(1.0), 1.0, 1.0)
    n = model.n_states
    A = np.asarray(model.A, dtype=float)
    B = np.asarray(model.B, dtype=float)[:, [model.input_index("elevator")]]
    sys_ss = (A, B, np.eye(n), np.zeros((n, 1)))
    print(f"model: {model.name}, {n} states, {t.size} samples (dt = {t[1] - t[0]:g} s), elevator doublet")

    def ours(backend):
        return lambda: phugoid.simulate_linear(model, t, {"elevator": de}, outputs=(), backend=backend)

    def ours_default():
        return phugoid.simulate_linear(model, t, {"elevator": de})

    def theirs():
        return scipy.signal.lsim(sys_ss, de, t, interp=False)

    numba_loaded_before = "numba" in sys.modules
    t_first, th = timed_once(ours("auto"))
    auto_backend = "numba" if ("numba" in sys.modules and not numba_loaded_before) else "numpy"
    print(f"first call of simulate_linear(backend='auto') in this process: {fmt(t_first)} "
          f"(ran {auto_backend}: numba {'loaded' if auto_backend == 'numba' else 'not loaded'} by the call)")
    _, _, x_ref = theirs()
    x_ref = np.asarray(x_ref).reshape(t.size, n)
    scale = np.max(np.abs(x_ref), axis=0)

    def check(label, th_):
        err = float(np.max(np.abs(np.asarray(th_.states) - x_ref) / scale))
        print(f"check {label}: largest difference over each state's largest magnitude {err:.1e} "
              f"(tolerance {TOL:g})")
        if not err < TOL:
            raise SystemExit(f"{label}: result differs from scipy.signal.lsim by {err:.2e} > {TOL:g}")

    check("simulate_linear auto vs lsim", th)
    check("simulate_linear numpy vs lsim", ours("numpy")())
    th_def = ours_default()
    if not np.allclose(th_def.states, x_ref, rtol=0, atol=TOL * scale.max()):
        raise SystemExit("simulate_linear with default outputs: states differ from lsim")

    med = interleaved({"auto": ours("auto"), "numpy": ours("numpy"), "default": ours_default,
                       "lsim": theirs}, REPEATS)
    print(f"simulate_linear(outputs=(), backend='auto' -> {auto_backend}): {fmt(med['auto'])}")
    print(f"simulate_linear(outputs=(), backend='numpy'):          {fmt(med['numpy'])}")
    print(f"simulate_linear default outputs (gamma, n_z, h), auto:  {fmt(med['default'])} (not in a ratio)")
    print(f"scipy.signal.lsim(interp=False):                        {fmt(med['lsim'])}"
          f"   [medians of {REPEATS} interleaved]")

    try:
        t_jit, th_nb = timed_once(ours("numba"))
    except phugoid.PhugoidError as exc:  # numba not installed
        print(f"numba backend: unavailable ({exc})")
        ratio_nb = float("nan")
    else:
        print(f"numba kernel, first call of simulate_linear(backend='numba'): {fmt(t_jit)} "
              f"(compile or on-disk cache load, once per process; outside the timed regions)")
        check("simulate_linear numba vs lsim", th_nb)
        med2 = interleaved({"numba": ours("numba"), "lsim": theirs}, REPEATS)
        ratio_nb = med2["lsim"] / med2["numba"]
        print(f"simulate_linear(outputs=(), backend='numba'): {fmt(med2['numba'])}; "
              f"scipy.signal.lsim: {fmt(med2['lsim'])}   [medians of {REPEATS} interleaved]")
    print(f"linear_sim: vs_lsim={med['lsim'] / med['auto']:.1f}x numpy_vs_lsim={med['lsim'] / med['numpy']:.1f}x "
          f"numba_vs_lsim={ratio_nb:.1f}x")


if __name__ == "__main__":
    main()
