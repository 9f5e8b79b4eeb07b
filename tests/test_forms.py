"""The three input forms, the unit systems and the model forms describe one aircraft.

Cross-checks (not published numbers): the Boeing 747 cruise-high data of Gehlot et al. (2019),
written (a) nondimensionally, (b) as dimensional derivatives (absolute and per unit
mass; stability and body axes) and (c) as a state matrix, in SI and imperial units,
must give the same eigenvalues to 1e-9 relative.
"""
import copy
import math
import tomllib

import numpy as np
import pytest

import phugoid
from phugoid import units as U
from phugoid.io.aircraft_toml import builtin_path, parse_aircraft

RTOL = 1e-9


def raw747():
    return tomllib.loads(builtin_path("boeing747").read_text())


def raw_xv5a():
    return tomllib.loads(builtin_path("xv5a").read_text())


def eig(model):
    return np.sort_complex(model.eigenvalues())


def same(a, b):
    assert np.allclose(np.sort_complex(a), np.sort_complex(b), rtol=RTOL, atol=1e-12)


def to_si(raw):
    """The same aircraft with every dimensional number converted to SI."""
    r = copy.deepcopy(raw)
    r["units"] = "SI"
    dims = {"S": "area", "c": "length", "b": "length"}
    for k, d in dims.items():
        r["geometry"][k] *= U.factor(d, "imperial")
    cdims = {"altitude": "length", "V": "speed", "qbar": "pressure", "weight": "force", "g": "accel",
             "Ix": "inertia", "Iy": "inertia", "Iz": "inertia", "Ixz": "inertia", "mass": "mass", "rho": "density"}
    for c in r["conditions"].values():
        for k, d in cdims.items():
            if k in c:
                c[k] *= U.factor(d, "imperial")
    return r


@pytest.mark.parametrize("maker", [raw747, raw_xv5a])
def test_si_and_imperial_files_give_identical_eigenvalues(maker):
    imp = parse_aircraft(maker(), source="imperial")
    si = parse_aircraft(to_si(maker()), source="si")
    for c in imp.conditions:
        same(eig(phugoid.longitudinal_model(imp, c.name)), eig(phugoid.longitudinal_model(si, c.name)))
        if "lateral" in c.axes_available:
            same(eig(phugoid.lateral_model(imp, c.name)), eig(phugoid.lateral_model(si, c.name)))


def test_model_forms_share_eigenvalues():
    ac = phugoid.load_aircraft("xv5a")
    for c in ac.conditions:
        ref = eig(phugoid.longitudinal_model(ac, c.name))
        for form in ("stability", "body", "hybrid"):
            same(eig(phugoid.longitudinal_model(ac, c.name, form=form)), ref)
        six = phugoid.longitudinal_model(ac, c.name, form="sixth").eigenvalues()
        nonzero = [x for x in six if abs(x) > 1e-9]
        same(nonzero, ref)
        assert sum(abs(x) <= 1e-9 for x in six) == 2  # range and altitude: neutral
        lref = eig(phugoid.lateral_model(ac, c.name))
        same(eig(phugoid.lateral_model(ac, c.name, form="v")), lref)
        five = phugoid.lateral_model(ac, c.name, form="fifth").eigenvalues()
        same([x for x in five if abs(x) > 1e-9], lref)


def _si_dimensional(ac, cname, *, per_unit):
    """Form b (SI, stability axes) derived from the form-a condition."""
    c = ac.condition(cname)
    d = phugoid.dimensional_derivatives(ac, cname)
    Ix, Iy, Iz, Ixz = c.stability_inertias()
    out = {}
    for k, v in d.items():
        if per_unit == "mass":
            if k[0] in "XYZ":
                v = v / c.mass
            else:
                v = v / {"L": Ix, "M": Iy, "N": Iz}[k[0]]
        out[k] = float(v)
    out = {k: v for k, v in out.items() if not (k == "Xw_dot" and v == 0.0)}
    out["per_unit"] = per_unit
    return out, (Ix, Iy, Iz, Ixz)


def _condition_si(c, inertias, axes):
    Ix, Iy, Iz, Ixz = inertias
    return {"altitude": c.altitude, "V": c.V, "qbar": c.qbar, "alpha": c.alpha0, "gamma": c.gamma0,
            "mass": c.mass, "g": c.g, "inertia_axes": axes, "Ix": Ix, "Iy": Iy, "Iz": Iz, "Ixz": Ixz}


@pytest.mark.parametrize("per_unit", ["absolute", "mass"])
def test_form_b_stability_axes_equals_form_a(per_unit):
    ac = phugoid.load_aircraft("xv5a")
    for c in ac.conditions:
        d, inert = _si_dimensional(ac, c.name, per_unit=per_unit)
        raw = {"name": "x", "units": "SI", "source": "test", "atmosphere": "ardc1959",
               "geometry": {"S": ac.geometry.S, "c": ac.geometry.c, "b": ac.geometry.b},
               "conditions": {"k": {**_condition_si(c, inert, "stability"), "dimensional": d}}}
        b = parse_aircraft(raw, source="formb")
        same(eig(phugoid.longitudinal_model(b, "k")), eig(phugoid.longitudinal_model(ac, c.name)))
        same(eig(phugoid.lateral_model(b, "k")), eig(phugoid.lateral_model(ac, c.name)))


def _rotate_to_body(d, a):
    """Stability-axis absolute derivatives to body axes through alpha0 = a.

    Forces and moments rotate as vectors (F_b = R F_s), velocities and rates as
    u_s = c u_b + s w_b, w_s = -s u_b + c w_b (and p, r likewise); requires zero
    w_dot derivatives (they would create u_dot derivatives in body axes).
    """
    c, s = math.cos(a), math.sin(a)
    g = lambda k: d.get(k, 0.0)  # noqa: E731
    # derivatives wrt body velocities of stability-axis forces
    Xs_ub, Xs_wb = c * g("Xu") - s * g("Xw"), s * g("Xu") + c * g("Xw")
    Zs_ub, Zs_wb = c * g("Zu") - s * g("Zw"), s * g("Zu") + c * g("Zw")
    out = {"Xu": c * Xs_ub - s * Zs_ub, "Xw": c * Xs_wb - s * Zs_wb,
           "Zu": s * Xs_ub + c * Zs_ub, "Zw": s * Xs_wb + c * Zs_wb,
           "Xq": c * g("Xq") - s * g("Zq"), "Zq": s * g("Xq") + c * g("Zq"),
           "Mu": c * g("Mu") - s * g("Mw"), "Mw": s * g("Mu") + c * g("Mw"), "Mq": g("Mq")}
    Ls_pb, Ls_rb = c * g("Lp") - s * g("Lr"), s * g("Lp") + c * g("Lr")
    Ns_pb, Ns_rb = c * g("Np") - s * g("Nr"), s * g("Np") + c * g("Nr")
    out.update({"Yv": g("Yv"), "Yp": c * g("Yp") - s * g("Yr"), "Yr": s * g("Yp") + c * g("Yr"),
                "Lv": c * g("Lv") - s * g("Nv"), "Nv": s * g("Lv") + c * g("Nv"),
                "Lp": c * Ls_pb - s * Ns_pb, "Lr": c * Ls_rb - s * Ns_rb,
                "Np": s * Ls_pb + c * Ns_pb, "Nr": s * Ls_rb + c * Ns_rb})
    for sfx in ("de", "dT"):
        if f"X_{sfx}" in d:
            out[f"X_{sfx}"] = c * g(f"X_{sfx}") - s * g(f"Z_{sfx}")
            out[f"Z_{sfx}"] = s * g(f"X_{sfx}") + c * g(f"Z_{sfx}")
            out[f"M_{sfx}"] = g(f"M_{sfx}")
    return out


def test_form_b_body_axes_equals_form_a():
    raw = raw747()
    # body-axis derivatives need zero w_dot terms (see _rotate_to_body); and lateral data
    # for the lateral path: borrow the XV-5A's, scaled irrelevantly -- only identity matters.
    for c in raw["conditions"].values():
        c["nondimensional"]["CL_alphadot"] = 0.0
        c["nondimensional"]["Cm_alphadot"] = 0.0
        c["nondimensional"].update({"CY_beta": -0.9, "Cl_beta": -0.2, "Cn_beta": 0.15, "Cl_p": -0.4,
                                    "Cn_p": -0.02, "Cl_r": 0.2, "Cn_r": -0.3, "CY_r": 0.1, "CY_p": 0.05})
        c["alpha_deg"] = 6.0  # a large trim alpha exercises the rotation
    ac = parse_aircraft(raw, source="a")
    for c in ac.conditions:
        d = phugoid.dimensional_derivatives(ac, c.name)
        body = _rotate_to_body(d, c.alpha0)
        Ix, Iy, Iz, Ixz = c.body_inertias()
        rawb = {"name": "b", "units": "SI", "source": "t",
                "geometry": {"S": ac.geometry.S, "c": ac.geometry.c, "b": ac.geometry.b},
                "conditions": {"k": {**_condition_si(c, (Ix, Iy, Iz, Ixz), "body"),
                                     "dimensional": {"axes": "body", **body}}}}
        b = parse_aircraft(rawb, source="b")
        same(eig(phugoid.longitudinal_model(b, "k")), eig(phugoid.longitudinal_model(ac, c.name)))
        same(eig(phugoid.lateral_model(b, "k")), eig(phugoid.lateral_model(ac, c.name)))


def test_form_c_matrix_in_imperial_degrees_equals_form_a():
    ac = phugoid.load_aircraft("boeing747")
    for c in ac.conditions:
        m = phugoid.longitudinal_model(ac, c.name, form="hybrid")
        # write it as a user would: V [ft/s], gamma [deg], q [deg/s], alpha [rad]
        D = np.array([1 / U.FT, 1 / U.DEG, 1 / U.DEG, 1.0])
        A = (D[:, None] * m.A) / D[None, :]
        B = (D[:, None] * m.B) / np.array([1 / U.DEG, 1 / U.DEG])[None, :]
        raw = {"name": "c", "units": "imperial", "source": "t",
               "conditions": {"k": {"V": c.V / U.FT, "altitude": c.altitude / U.FT,
                                    "matrix": {"longitudinal": {
                                        "states": ["V", "gamma", "q", "alpha"],
                                        "state_units": ["ft/s", "deg", "deg/s", "rad"],
                                        "inputs": list(m.inputs), "input_units": ["deg", "deg"],
                                        "A": A.tolist(), "B": B.tolist()}}}}}
        cc = parse_aircraft(raw, source="c")
        mc = phugoid.longitudinal_model(cc, "k", form="matrix")
        assert np.allclose(mc.A, m.A, rtol=1e-12, atol=1e-15) and np.allclose(mc.B, m.B, rtol=1e-12)
        same(eig(phugoid.longitudinal_model(cc, "k", form="napolitano")), eig(m))
