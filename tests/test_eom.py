"""Equations of motion (phugoid.core.eom) and the nonlinear model's state derivatives.

Validation here is against physical identities, each named in its test:
conservation of rotational kinetic energy and angular momentum in
torque-free motion (Euler's equations, e.g. Goldstein, *Classical
Mechanics*, 3rd ed., section 5.6), orthonormality of the direction-cosine
matrix, the transformation between body and hybrid states (Stengel, seed
000: V = sqrt(u^2 + w^2), alpha = atan(w/u), gamma = theta - alpha), and the
reduction of the 12-state equations to the longitudinal set (Stengel (2014b)).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import phugoid
from phugoid.core import eom
from phugoid.nonlinear.model import FORMS, nonlinear_model


@pytest.fixture(scope="module")
def b747():
    return nonlinear_model(phugoid.load_aircraft("boeing747"), "cruise_high")


@pytest.fixture(scope="module")
def xv5a():
    return nonlinear_model(phugoid.load_aircraft("xv5a"), "m06_sl")


def _rk4(f, x, dt, n):
    for _ in range(n):
        k1 = f(x)
        k2 = f(x + 0.5 * dt * k1)
        k3 = f(x + 0.5 * dt * k2)
        k4 = f(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def test_torque_free_rotation_conserves_energy_and_momentum():
    """Euler's equations with M = 0: T = w.Iw/2 and |Iw| are invariants (Goldstein 5.6); RK4, 1e-9 relative."""
    Ix, Iy, Iz, Ixz = 4252.0, 15139.0, 17418.0, 919.0   # XV-5A Table 3.6 magnitudes [slug ft^2]
    I = np.array([[Ix, 0, -Ixz], [0, Iy, 0], [-Ixz, 0, Iz]])

    def f(w):
        return np.array(eom.rotational_accelerations(*w, 0.0, 0.0, 0.0, Ix=Ix, Iy=Iy, Iz=Iz, Ixz=Ixz))

    w0 = np.array([0.7, -0.4, 0.3])
    w1 = _rk4(f, w0, 1e-3, 5000)
    E0, E1 = w0 @ I @ w0, w1 @ I @ w1
    H0, H1 = np.linalg.norm(I @ w0), np.linalg.norm(I @ w1)
    assert abs(E1 - E0) / E0 < 1e-9
    assert abs(H1 - H0) / H0 < 1e-9
    assert np.linalg.norm(w1 - w0) > 0.05          # it did move


def test_rotational_accelerations_solve_the_inertia_tensor():
    """I w_dot + w x I w = M solved exactly, including I_xz (identity check)."""
    Ix, Iy, Iz, Ixz = 1.2e7, 3.1e7, 4.4e7, 0.9e6
    I = np.array([[Ix, 0, -Ixz], [0, Iy, 0], [-Ixz, 0, Iz]])
    w = np.array([0.1, -0.2, 0.05])
    M = np.array([3e5, -1e5, 2e5])
    wd = np.array(eom.rotational_accelerations(*w, *M, Ix=Ix, Iy=Iy, Iz=Iz, Ixz=Ixz))
    np.testing.assert_allclose(I @ wd + np.cross(w, I @ w), M, rtol=1e-12, atol=1e-6)


def test_direction_cosines_orthonormal_and_match_earth_velocity():
    """H is a rotation (H^T H = I, det 1) and earth_velocity = H @ (u, v, w) (Stengel (2014b))."""
    phi, th, psi = 0.3, -0.2, 2.1
    H = eom.body_to_earth(phi, th, psi)
    np.testing.assert_allclose(H.T @ H, np.eye(3), atol=1e-14)
    assert np.linalg.det(H) == pytest.approx(1.0, abs=1e-14)
    np.testing.assert_allclose(eom.earth_velocity(50.0, 3.0, -4.0, phi, th, psi), H @ [50.0, 3.0, -4.0],
                               atol=1e-12)


def test_euler_rates_invert_body_rates():
    """Body rates from Euler rates (p = phi_dot - psi_dot sin theta ...) round-trip (Stengel (2014b) kinematics)."""
    phi, th = 0.4, 0.25
    phid, thd, psid = 0.03, -0.02, 0.05
    p = phid - psid * math.sin(th)
    q = thd * math.cos(phi) + psid * math.sin(phi) * math.cos(th)
    r = -thd * math.sin(phi) + psid * math.cos(phi) * math.cos(th)
    np.testing.assert_allclose(eom.euler_rates(p, q, r, phi, th), (phid, thd, psid), atol=1e-15)


def test_body_equations_static_balance():
    """Forces balancing gravity and no rates give zero accelerations (Stengel (2012) 6th-order equations)."""
    m, g, th = 1000.0, 9.81, 0.1
    out = eom.body_longitudinal(100.0, 5.0, 0.0, th, m * g * math.sin(th), -m * g * math.cos(th), 0.0,
                                mass=m, Iy=1e4, g=g)
    np.testing.assert_allclose(out[:3], 0.0, atol=1e-12)
    assert out[4] == pytest.approx(100 * math.cos(th) + 5 * math.sin(th))


def test_alphadot_terms_are_solved_exactly():
    """The returned derivatives satisfy the implicit equations with alpha_dot = (u w_dot - w u_dot)/V^2."""
    m, Iy, g = 2000.0, 5e4, 9.81
    u, w, q, th = 150.0, 12.0, 0.05, 0.2
    X, Z, M, Xa, Za, Ma = 3e3, -2.1e4, 4e3, 120.0, -9e3, -2.5e4
    ud, wd, qd, *_ = eom.body_longitudinal(u, w, q, th, X, Z, M, mass=m, Iy=Iy, g=g, X_ad=Xa, Z_ad=Za, M_ad=Ma)
    ad = (u * wd - w * ud) / (u * u + w * w)
    assert m * ud == pytest.approx(X + Xa * ad - m * g * math.sin(th) - m * q * w, rel=1e-12)
    assert m * wd == pytest.approx(Z + Za * ad + m * g * math.cos(th) + m * q * u, rel=1e-12)
    assert Iy * qd == pytest.approx(M + Ma * ad, rel=1e-12)
    V, gam, q2, al = 151.0, 0.05, 0.05, 0.08
    Vd, gd, qd, ad, *_ = eom.hybrid_longitudinal(V, gam, q2, al, 5e4, 3e4, 2.5e5, 1e4, mass=m * 10, Iy=Iy, g=g,
                                                 D_ad=50.0, L_ad=4e4, M_ad=-3e4, thrust_incidence=0.02)
    assert ad == pytest.approx(q2 - gd, rel=1e-14)
    L_tot = 2.5e5 + 4e4 * ad
    assert gd == pytest.approx((5e4 * math.sin(al + 0.02) + L_tot - m * 10 * g * math.cos(gam)) / (m * 10 * V),
                               rel=1e-12)


def test_scalar_and_batched_paths_agree(b747):
    """Python-float and stacked-array evaluations give the same derivatives (regression of the two paths)."""
    rng = np.random.default_rng(1)
    for form, n in (("hybrid", 4), ("body6", 6), ("full", 12)):
        m = len(b747.inputs_for(form))
        if form == "hybrid":
            X = np.column_stack([rng.uniform(230, 280, 5), rng.uniform(-0.1, 0.1, 5), rng.uniform(-0.05, 0.05, 5),
                                 rng.uniform(0.0, 0.08, 5)])
        elif form == "body6":
            X = np.column_stack([rng.uniform(230, 280, 5), rng.uniform(-5, 15, 5), rng.uniform(-0.05, 0.05, 5),
                                 rng.uniform(-0.1, 0.1, 5), rng.uniform(0, 1e3, 5), -rng.uniform(11e3, 13e3, 5)])
        else:
            X = np.column_stack([rng.uniform(230, 280, 5), rng.uniform(-3, 3, 5), rng.uniform(-5, 15, 5),
                                 np.zeros(5), np.zeros(5), -rng.uniform(11e3, 13e3, 5),
                                 *(rng.uniform(-0.05, 0.05, 5) for _ in range(3)),
                                 rng.uniform(-0.3, 0.3, 5), rng.uniform(-0.1, 0.1, 5), rng.uniform(0, 3, 5)])
        U = rng.uniform(0, 0.05, (5, m))
        batch = b747.f(form, X, U)
        for k in range(5):
            np.testing.assert_allclose(b747.f(form, X[k], U[k]), batch[k], rtol=1e-12, atol=1e-12)
        assert X.shape[1] == n


def test_body_hybrid_and_full_forms_are_the_same_physics(xv5a):
    """At an arbitrary non-equilibrium state the three forms' derivatives map onto each other
    (V_dot = (u u_dot + w w_dot)/V, alpha_dot = (u w_dot - w u_dot)/V^2, gamma = theta - alpha; Stengel (2012))."""
    u, w, q, th = 200.0, 9.0, 0.04, 0.12
    ctl = np.array([0.02, 1.1])                      # elevator, throttle
    xb = np.array([u, w, q, th])
    V, gam, al = eom.hybrid_from_body(u, w, th)
    ub, wbd, qd, thd = xv5a.f_body(xb, ctl)
    Vd, gd, qd_h, ad = xv5a.f_hybrid(np.array([V, gam, q, al]), ctl)
    assert Vd == pytest.approx((u * ub + w * wbd) / V, rel=1e-10)
    assert ad == pytest.approx((u * wbd - w * ub) / V ** 2, rel=1e-10)
    assert gd == pytest.approx(thd - ad, rel=1e-10, abs=1e-14)
    assert qd_h == pytest.approx(qd, rel=1e-10)
    # the 12-state model with the lateral states zero reduces to the longitudinal one (Stengel (2014b))
    xf = np.array([u, 0.0, w, 0.0, 0.0, -xv5a.h_ref, 0.0, q, 0.0, 0.0, th, 0.0])
    uf = np.array([0.02, 1.1, 0.0, 0.0])              # elevator, throttle, aileron, rudder
    full = xv5a.f_full(xf, uf)
    np.testing.assert_allclose(full[[0, 2, 7, 10]], [ub, wbd, qd, thd], rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(full[[1, 6, 8, 9, 11]], 0.0, atol=1e-13)


def test_forms_table_and_inputs(xv5a, b747):
    assert FORMS["full"] == ("u", "v", "w", "x", "y", "z", "p", "q", "r", "phi", "theta", "psi")
    assert xv5a.inputs_for("hybrid") == ("elevator", "throttle")
    assert xv5a.inputs_for("full") == ("elevator", "throttle", "aileron", "rudder")
    assert b747.inputs_for("body") == ("elevator", "stabilizer", "throttle")
    with pytest.raises(phugoid.ModelError, match="unknown form"):
        b747.f("wind", np.zeros(4), np.zeros(3))


def test_atmosphere_reproduces_file_dynamic_pressure(b747):
    """rho at the file altitude gives the file's qbar exactly (the model is scaled to it)."""
    ac = phugoid.load_aircraft("boeing747")
    cond = ac.condition("cruise_high")
    rho, a = b747.air(cond.altitude)
    assert 0.5 * rho * cond.V ** 2 == pytest.approx(cond.qbar, rel=1e-12)
    assert a == pytest.approx(cond.a, rel=1e-12)
    rho_hi, _ = b747.air(cond.altitude + 1000.0)
    assert rho_hi < rho                                 # density falls with altitude (US76)


# --- issue 10: the alpha_dot terms see the air-relative angle of attack -----------------------

def _rotate_into_body(phi, th, psi, vec):
    """Body components of an earth-axis vector (H^T vec)."""
    return eom.body_to_earth(phi, th, psi).T @ np.asarray(vec, dtype=float)


@pytest.mark.parametrize("name, cond", [("boeing747", "approach"), ("xv5a", "m06_sl")])
def test_steady_wind_changes_no_air_relative_derivative(name, cond):
    """Galilean invariance: in a steady uniform wind the air-relative velocity obeys the still-air
    equations (the wind's body components turn with the body, d/dt W_b = -omega x W_b), so for the
    same air-relative state a -20 m/s horizontal wind changes none of the air-relative derivatives
    (body, hybrid and 12-state forms; 1e-12 relative).  Regression of issue 10: alpha_dot was taken
    from the earth-relative velocity, and this wind changed the 747's q_dot by 4.2 %."""
    model = phugoid.nonlinear_model(phugoid.load_aircraft(name), cond)
    assert model.aero.alphadot_derivatives[2] != 0.0          # the test needs C_m_alphadot
    V0 = model.V_ref
    wx = -20.0                                                # headwind, earth x forward

    def check(air, still):
        air, still = np.asarray(air, dtype=float), np.asarray(still, dtype=float)
        np.testing.assert_allclose(air, still, rtol=1e-12, atol=1e-12 * np.max(np.abs(still)))

    # body axes (u, w, q, theta): earth-relative u = u_a + W_bx, w = w_a + W_bz
    ua, wa, q, th = V0 * 0.995, V0 * 0.06, 0.03, 0.09
    u_in = np.array([0.01] + [0.0] * (len(model.inputs_for("body")) - 2) + [1.05])
    Wbx, Wbz = wx * math.cos(th), wx * math.sin(th)
    still = model.f_body(np.array([ua, wa, q, th]), u_in)
    ud, wd, qd, thd = model.f_body(np.array([ua + Wbx, wa + Wbz, q, th]), u_in, np.array([wx, 0.0]))
    check([ud + q * Wbz, wd - q * Wbx, qd, thd], still)
    # the same with range and height (body6): the dynamic rows
    z = -model.h_ref
    still6 = model.f_body(np.array([ua, wa, q, th, 0.0, z]), u_in)
    out6 = model.f_body(np.array([ua + Wbx, wa + Wbz, q, th, 0.0, z]), u_in, np.array([wx, 0.0]))
    check([out6[0] + q * Wbz, out6[1] - q * Wbx, out6[2], out6[3]], still6[:4])

    # hybrid (V, gamma, q, alpha): earth-relative velocity = air-relative velocity + wind
    Va, ga, aa = V0 * 0.99, 0.04, 0.07
    vx, vh = Va * math.cos(ga) + wx, Va * math.sin(ga)
    V, gam = math.hypot(vx, vh), math.atan2(vh, vx)
    alpha = aa + ga - gam
    eps = ga - gam
    still = model.f_hybrid(np.array([Va, ga, q, aa]), u_in)
    Vd, gd, qd, ad = model.f_hybrid(np.array([V, gam, q, alpha]), u_in, np.array([wx, 0.0]))
    Va_dot = Vd * math.cos(eps) + V * gd * math.sin(eps)
    ga_dot = (V * gd * math.cos(eps) - Vd * math.sin(eps)) / Va
    check([Va_dot, ga_dot, qd, q - ga_dot], still)
    assert ad == pytest.approx(q - gd, rel=1e-14)

    # 12 states: earth-relative body velocity = air-relative + H^T W; rates of W_b = -omega x W_b
    vel_a = np.array([V0 * 0.99, 4.0, V0 * 0.05])
    p, q, r, phi, th, psi = 0.02, 0.03, -0.015, 0.2, 0.08, 0.7
    Wb = _rotate_into_body(phi, th, psi, [wx, 0.0, 0.0])
    omega = np.array([p, q, r])
    u_full = np.zeros(len(model.inputs))
    u_full[model.inputs.index("throttle")] = 1.05
    u_full[model.inputs.index("elevator")] = 0.01
    rest = [0.0, 0.0, -model.h_ref, p, q, r, phi, th, psi]
    still = model.f_full(np.array([*vel_a, *rest]), u_full)
    out = model.f_full(np.array([*(vel_a + Wb), *rest]), u_full, np.array([wx, 0.0, 0.0]))
    vel_a_dot = out[:3] + np.cross(omega, Wb)
    check(np.concatenate([vel_a_dot, out[6:]]), np.concatenate([still[:3], still[6:]]))
