"""Benchmark: trim + linearise a nonlinear model, phugoid against python-control.

The model: the Boeing 747 built from its cruise-high derivatives
(``phugoid.nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")``, Gehlot et al.
(2019)), hybrid states (V, gamma, q, alpha), inputs (elevator, stabilizer, throttle), the
atmosphere at each altitude.  Level-flight trim: V, gamma = 0, q = 0 and the stabilizer fixed;
alpha, elevator and throttle solved from V_dot = gamma_dot = q_dot = 0; then the Jacobians
F, G at the trim point.

* phugoid, one condition: ``phugoid.trim(model, V=..., h=...)`` + ``phugoid.linearize(point)``;
* phugoid, 200 conditions (20 speeds x 10 altitudes) at once: ``phugoid.trim_batch`` +
  ``phugoid.linearize_batch``;
  both with the default ``backend="auto"``, which runs the compiled kernels
  (:mod:`phugoid.nonlinear.compiled`: Newton and central differences in numba loops) once numba
  is loaded in the process: here it is imported on the import line and its cached kernels are
  loaded (or compiled, on a first run) on their own line, outside every timed region;
* python-control, in its best fair form: ``control.nlsys`` on a hand-written scalar model
  function (below; the same equations and numbers as phugoid's model, checked equal to 1e-12
  before timing, not phugoid's general vectorised function), ``control.find_operating_point``
  (scipy root) + ``nlsys.linearize``, from the starting guess of ``phugoid.trim_batch`` (``max_iter=0``), for one
  condition, and in a loop over the 200.

Not timed: building the models (``nonlinear_model``, ``nlsys``) and the eigenvalues.  The
poles of the three are checked equal before timing: at each point the largest pole difference
over the largest pole magnitude below 1e-6 (both sides use finite-difference Jacobians, of
different steps).  ``import control`` (which
pulls in matplotlib) is timed on its own line, outside every timed region.

Last line:

    trim_linearize: single=<x>x batch200=<x>x

Run: python benchmarks/bench_trim_linearize.py   (about 10-20 s)
"""
from __future__ import annotations

import math
import time
import warnings

t0_import = time.perf_counter()
import numpy as np  # noqa: E402

import phugoid  # noqa: E402

t1_import = time.perf_counter()
phugoid.trim, phugoid.linearize  # noqa: B018  (resolve the lazy imports here, not in a timed region)
t2_import = time.perf_counter()
try:
    import control  # noqa: E402
except ImportError:  # pragma: no cover
    control = None
t3_import = time.perf_counter()
try:
    import numba  # noqa: E402, F401
except ImportError:  # pragma: no cover
    numba = None
t4_import = time.perf_counter()

from _timing import fmt, interleaved, machine, timed_once  # noqa: E402

REPEATS_SINGLE = 21
REPEATS_BATCH = 5
POLE_TOL = 1e-6


def hand_model(model):
    """A scalar model function with the numbers of ``model`` (the Boeing 747 case: linear
    aerodynamics in alpha, Mach and q_hat; thrust ~ throttle V^k; tabulated atmosphere)."""
    ae, th = model.aero, model.thrust
    if ae.tables or ae.callables or th.function is not None or th.moment_arm != 0.0:
        raise SystemExit("hand-written model: this aircraft uses tables, callables or a thrust moment")
    dv, ref = ae.derivs, ae.ref
    CL0, CLa, CLu, CLq = ref["CL"], dv["CL"]["alpha"], dv["CL"]["u"], dv["CL"]["q"]
    CD0, CDa, CDu, CDq = ref["CD"], dv["CD"]["alpha"], dv["CD"]["u"], dv["CD"]["q"]
    Cm0, Cma, Cmu, Cmq = ref["Cm"], dv["Cm"]["alpha"], dv["Cm"]["u"], dv["Cm"]["q"]
    Cmu += ae.dCm_thrust_u
    Cma += ae.dCm_thrust_alpha
    CLe, CLs = dv["CL"]["elevator"], dv["CL"]["stabilizer"]
    CDe, CDs = dv["CD"]["elevator"], dv["CD"]["stabilizer"]
    Cme, Cms = dv["Cm"]["elevator"], dv["Cm"]["stabilizer"]
    CLad, CDad, Cmad = ae.alphadot_derivatives
    a0, M0, S, c = ae.alpha_ref, ae.mach_ref, ae.S, ae.c
    Tt, Vr, kV, kr, rr, inc = (th.T_per_throttle, th.V_ref, th.velocity_exponent, th.density_exponent,
                               th.rho_ref, th.incidence)
    mass, Iy, g = model.mass, model.Iy, model.g
    h0 = float(model.atm_h[0])
    dh = float(model.atm_h[1] - model.atm_h[0])
    rho_t = (np.asarray(model.atm_rho) * model.rho_ref).tolist()
    a_t = (np.asarray(model.atm_a) * model.a_ref).tolist()
    last = len(rho_t) - 2

    def f(t, x, u, params):
        V, gam, q, alpha = x[0], x[1], x[2], x[3]
        de, ds, dt = u[0], u[1], u[2]
        k = (params["h"] - h0) / dh
        i = min(int(k), last)
        w = k - i
        rho = rho_t[i] + w * (rho_t[i + 1] - rho_t[i])
        a = a_t[i] + w * (a_t[i + 1] - a_t[i])
        da = alpha - a0
        dM = V / a / M0 - 1.0
        qh = q * c / (2.0 * V)
        CL = CL0 + CLa * da + CLu * dM + CLq * qh + CLe * de + CLs * ds
        CD = CD0 + CDa * da + CDu * dM + CDq * qh + CDe * de + CDs * ds
        Cm = Cm0 + Cma * da + Cmu * dM + Cmq * qh + Cme * de + Cms * ds
        qS = 0.5 * rho * V * V * S
        T = dt * Tt * (V / Vr) ** kV * (rho / rr) ** kr
        kad = qS * c / (2.0 * V)
        Lad, Dad, Mad = kad * CLad, kad * CDad, kad * c * Cmad
        ai = alpha + inc
        Vd = (T * math.cos(ai) - qS * CD) / mass - g * math.sin(gam)
        gd = ((T * math.sin(ai) + qS * CL) / mass - g * math.cos(gam)) / V
        qd = qS * c * Cm / Iy
        ad = (q - gd) / (1.0 + Lad / (mass * V))
        return np.array([Vd - Dad * ad / mass, q - ad, qd + Mad * ad / Iy, ad])

    return f


def main():
    print(f"imports: numpy + phugoid {fmt(t1_import - t0_import)}, phugoid.trim/linearize (lazy) "
          f"{fmt(t2_import - t1_import)}, control {fmt(t3_import - t2_import)}, numba {fmt(t4_import - t3_import)} "
          f"(outside every timed region)")
    print(machine())
    if control is None:
        print("python-control is not installed: pip install 'phugoid[control]'")
        print("trim_linearize: single=nanx batch200=nanx")
        return
    # the built-in 747 cruise-high thrust law is flagged by the loader (docs/validation.md); not news here
    warnings.filterwarnings("ignore", message=".*thrust.*", category=UserWarning)
    warnings.filterwarnings("ignore", message="number of constraints", category=UserWarning)
    model = phugoid.nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")
    names = tuple(model.inputs_for("hybrid"))
    if names != ("elevator", "stabilizer", "throttle"):
        raise SystemExit(f"unexpected hybrid inputs {names}")
    V = np.linspace(0.85, 1.10, 20) * model.V_ref
    h = model.h_ref + np.linspace(-3000.0, 1500.0, 10)
    HH, VV = np.meshgrid(h, V, indexing="ij")
    V, h = VV.ravel(), HH.ravel()
    N = V.size
    print(f"model: {model.name}, hybrid states, {N} level-flight conditions "
          f"(V {V.min():.0f}-{V.max():.0f} m/s, h {h.min():.0f}-{h.max():.0f} m)")

    if numba is not None:
        def load_kernels():
            pt = phugoid.trim(model, backend="numba")
            phugoid.linearize(pt, backend="numba")
            res = phugoid.trim_batch(model, V[:2], h[:2], backend="numba")
            phugoid.linearize_batch(model, res["x"], res["u"], form="hybrid", h=h[:2], backend="numba")

        t_jit, _ = timed_once(load_kernels)
        print(f"numba kernels: compile (first run) or cache load {fmt(t_jit)} (outside every timed region); "
              f"backend 'auto' runs them from here on")
    else:
        print("numba is not installed: phugoid runs its Python right-hand side (pip install 'phugoid[fast]')")

    f = hand_model(model)
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(20):
        x = np.array([rng.uniform(200, 300), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                      rng.uniform(-0.05, 0.15)])
        u = np.array([rng.uniform(-0.1, 0.1), rng.uniform(-0.05, 0.05), rng.uniform(0.2, 1.5)])
        hh = float(rng.uniform(8000, 14000))
        ref = np.asarray(model.f_hybrid(x, u, h=hh))
        worst = max(worst, float(np.max(np.abs(f(0.0, x, u, {"h": hh}) - ref) / (np.abs(ref) + 1e-12))))
    print(f"check hand-written model function vs phugoid's f_hybrid at 20 random points: "
          f"largest relative difference {worst:.1e} (tolerance 1e-12)")
    if not worst < 1e-12:
        raise SystemExit("the hand-written model differs from phugoid's")
    sys_c = control.nlsys(f, None, inputs=list(names), states=["V", "gamma", "q", "alpha"], name="b747",
                          params={"h": model.h_ref})

    # phugoid's own initial guess for every point, given to python-control as well
    guess = phugoid.trim_batch(model, V, h, max_iter=0)

    def pc_one(k):
        x0 = [V[k], 0.0, 0.0, float(guess["alpha"][k])]
        u0 = [float(v) for v in guess["u"][k]]
        op = control.find_operating_point(sys_c, x0, u0, ix=[0, 1, 2], iu=[1], idx=[0, 1, 2],
                                          params={"h": float(h[k])})
        return sys_c.linearize(op.states, op.inputs, params={"h": float(h[k])})

    def ph_one(k):
        return phugoid.linearize(phugoid.trim(model, V=float(V[k]), h=float(h[k])), form="hybrid")

    def ph_batch():
        res = phugoid.trim_batch(model, V, h)
        return phugoid.linearize_batch(model, res["x"], res["u"], form="hybrid", h=h), res

    def pc_batch():
        return [pc_one(k) for k in range(N)]

    (F_b, _), res = ph_batch()
    poles_b = np.linalg.eigvals(F_b)
    poles_c = np.array([lin.poles() for lin in pc_batch()])
    k0 = int(np.argmin(np.abs(V - model.V_ref) + np.abs(h - model.h_ref)))
    poles_s = np.linalg.eigvals(np.asarray(ph_one(k0).F))

    def rel(a, b):
        a, b = np.sort_complex(np.ravel(a)), np.sort_complex(np.ravel(b))
        return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))

    e_b = max(rel(poles_b[k], poles_c[k]) for k in range(N))
    e_s = rel(poles_s, poles_c[k0])
    print(f"check poles (largest difference / largest magnitude, per point): batch vs python-control over {N} points {e_b:.1e}, "
          f"single (V {V[k0]:.1f} m/s, h {h[k0]:.0f} m) vs python-control {e_s:.1e} (tolerance {POLE_TOL:g}); "
          f"{int(res['converged'].sum())}/{N} batch points converged")
    if not (e_b < POLE_TOL and e_s < POLE_TOL and res["converged"].all()):
        raise SystemExit("poles differ, or a batch point did not converge")

    m1 = interleaved({"phugoid": lambda: ph_one(k0), "control": lambda: pc_one(k0)}, REPEATS_SINGLE)
    print(f"one condition: phugoid.trim + phugoid.linearize {fmt(m1['phugoid'])}; "
          f"control.find_operating_point + linearize {fmt(m1['control'])}   [medians of {REPEATS_SINGLE} interleaved]")
    m2 = interleaved({"phugoid": ph_batch, "control": pc_batch}, REPEATS_BATCH)
    print(f"{N} conditions: phugoid.trim_batch + phugoid.linearize_batch {fmt(m2['phugoid'])} "
          f"({fmt(m2['phugoid'] / N)} each); python-control loop {fmt(m2['control'])} "
          f"({fmt(m2['control'] / N)} each)   [medians of {REPEATS_BATCH} interleaved]")
    print(f"trim_linearize: single={m1['control'] / m1['phugoid']:.2f}x batch200={m2['control'] / m2['phugoid']:.1f}x")


if __name__ == "__main__":
    main()
