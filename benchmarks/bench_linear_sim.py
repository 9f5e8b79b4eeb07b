"""Benchmark: ``phugoid.simulate_linear`` against ``scipy.signal.lsim`` (zero-order hold).

The problem: the Boeing 747 cruise-high longitudinal model (``phugoid.longitudinal_model``,
4 states), a 1 deg elevator doublet (start 1 s, 1 s each way) sampled at 0.025 s over
0-300 s: 12,001 samples.  Both sides get the continuous model and the input samples and
return the state history; both discretise with the exact zero-order hold
(``expm`` of the augmented matrix) on every call:

* phugoid: ``phugoid.simulate_linear(model, t, {"elevator": de}, outputs=())`` (states
  only, the work lsim does), with ``backend="auto"`` as a user calls it (numba when it is
  installed), and with ``backend="numpy"`` and ``backend="numba"`` named;
* scipy: ``scipy.signal.lsim((A, B, I, 0), de, t, interp=False)``.

Each phugoid variant is timed against lsim in its own interleaved series (medians of the
same number of samples, each the mean of the same number of consecutive calls on both sides,
NUMBER; the single call right after lsim's, colder, is printed beside).  Two more calls are timed and printed, not in a ratio:
phugoid's default derived outputs (gamma, n_z, h: one more integrated state), and an
input that changes at every sample (random), which the compiled kernel steps sample by
sample instead of filling the doublet's long constant stretches by doubling.  Results
are checked equal (largest difference over each state's largest magnitude below 1e-9)
before timing.  Imports and the first call (numba's import and the load of its on-disk
cache, or a compile the very first time) are printed on their own lines.

Last line:

    linear_sim: vs_lsim=<x>x numpy_vs_lsim=<x>x numba_vs_lsim=<x>x

Run: python benchmarks/bench_linear_sim.py   (about 10 s)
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
#: Calls per sample, the same on both sides (a sample is their mean): repeated responses (a
#: parameter scan, a Monte Carlo of responses) run warm; one call right after a 40-ms lsim mostly
#: refills the caches, so the single cold call is printed beside the auto ratio.
NUMBER = 3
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
    dense = np.radians(0.5) * np.random.default_rng(12).standard_normal(t.size)
    n = model.n_states
    A = np.asarray(model.A, dtype=float)
    B = np.asarray(model.B, dtype=float)[:, [model.input_index("elevator")]]
    sys_ss = (A, B, np.eye(n), np.zeros((n, 1)))
    print(f"model: {model.name}, {n} states, {t.size} samples (dt = {t[1] - t[0]:g} s), elevator doublet")

    def ours(backend, u=de):
        return lambda: phugoid.simulate_linear(model, t, {"elevator": u}, outputs=(), backend=backend)

    def ours_default():
        return phugoid.simulate_linear(model, t, {"elevator": de})

    def theirs(u=de):
        return scipy.signal.lsim(sys_ss, u, t, interp=False)

    numba_loaded_before = "numba" in sys.modules
    t_first, th = timed_once(ours("auto"))
    loaded = "numba" in sys.modules and not numba_loaded_before
    print(f"first call of simulate_linear(backend='auto') in this process: {fmt(t_first)} "
          f"(ran {th.backend}{': numba imported and its kernel loaded from the on-disk cache' if loaded else ''}; "
          f"outside the timed regions)")
    _, _, x_ref = theirs()
    x_ref = np.asarray(x_ref).reshape(t.size, n)

    def check(label, th_, ref=x_ref):
        scale = np.max(np.abs(ref), axis=0)
        err = float(np.max(np.abs(np.asarray(th_.states) - ref) / scale))
        print(f"check {label}: largest difference over each state's largest magnitude {err:.1e} "
              f"(tolerance {TOL:g}; ran {th_.backend})")
        if not err < TOL:
            raise SystemExit(f"{label}: result differs from scipy.signal.lsim by {err:.2e} > {TOL:g}")

    check("simulate_linear auto vs lsim", th)
    check("simulate_linear numpy vs lsim", ours("numpy")())
    try:
        th_nb = ours("numba")()
    except phugoid.PhugoidError as exc:  # numba not installed
        print(f"numba backend: unavailable ({exc})")
        th_nb = None
    else:
        check("simulate_linear numba vs lsim", th_nb)
    check("simulate_linear default outputs vs lsim (states)", ours_default())
    _, _, x_dense = theirs(dense)
    check("simulate_linear auto, dense input vs lsim", ours("auto", dense)(), np.asarray(x_dense).reshape(t.size, n))

    def versus(label, fn, lsim_fn=theirs, number=NUMBER):
        med = interleaved({"ours": fn, "lsim": lsim_fn}, REPEATS, number=number)
        print(f"{label}: {fmt(med['ours'])}; scipy.signal.lsim: {fmt(med['lsim'])}   "
              f"[medians of {REPEATS} interleaved samples of {number} calls]")
        return med["lsim"] / med["ours"]

    ratio_auto = versus(f"simulate_linear(outputs=(), backend='auto' -> {th.backend})", ours("auto"))
    r_cold = versus("simulate_linear(outputs=(), auto), one call a sample, right after lsim's [not in a ratio]",
                    ours("auto"), number=1)
    ratio_np = versus("simulate_linear(outputs=(), backend='numpy')", ours("numpy"))
    ratio_nb = versus("simulate_linear(outputs=(), backend='numba')", ours("numba")) if th_nb else float("nan")
    r_def = versus("simulate_linear default outputs (gamma, n_z, h), auto [not in a ratio]", ours_default)
    r_dense = versus("simulate_linear(outputs=(), auto), random input changing at every sample [not in a ratio]",
                     ours("auto", dense), lambda: theirs(dense))
    print(f"(ratios not in the last line: one cold call {r_cold:.1f}x, default outputs {r_def:.1f}x, "
          f"random input {r_dense:.1f}x)")
    print(f"linear_sim: vs_lsim={ratio_auto:.1f}x numpy_vs_lsim={ratio_np:.1f}x numba_vs_lsim={ratio_nb:.1f}x")


if __name__ == "__main__":
    main()
