"""The single-condition fast path (phugoid.linear.single, core.eigen.eig) gives the general path's numbers.

Cross-checks, not published values: every built-in aircraft, condition and form is built by the
fast path (Python floats) and by the general path (the batched kernels of core.derivatives and
core.linear on numpy arrays, then the change of coordinates by matrix products), and the two must
agree to 1e-12 relative; the closed-form elimination of the mass matrix must equal a general
solve of E x_dot = A0 x + B0 u (Etkin & Reid eq. 4.9,18 and 4.9,19) to 1e-12; the eigen-solver
wrapper must give numpy.linalg.eig's eigenvalues and eigenvectors to 1e-12.
"""
from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
import warnings

import numpy as np
import pytest

import phugoid
from phugoid.core import derivatives as CD
from phugoid.core import eigen as E
from phugoid.core import linear as CL
from phugoid.errors import ModelError
from phugoid.linear import forms, single
from phugoid.linear.model import LinearModel
from phugoid.linear.modes import Mode, ModeTable

RTOL = 1e-12
LON_FORMS = ("napolitano", "stability", "body", "hybrid", "sixth")
LAT_FORMS = ("beta", "v", "fifth")


def _cases():
    for name in phugoid.builtin_names():
        ac = phugoid.load_aircraft(name)
        for cond in ac.conditions:
            for axis, forms_ in (("longitudinal", LON_FORMS), ("lateral", LAT_FORMS)):
                if axis in cond.axes_available:
                    for form in forms_:
                        yield pytest.param(name, cond.name, axis, form, id=f"{name}-{cond.name}-{form}")


def _close(a, b, rtol=RTOL):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape
    scale = max(float(np.max(np.abs(b), initial=0.0)), 1e-300)
    assert float(np.max(np.abs(a - b), initial=0.0)) <= rtol * scale


def _build(ac, cond, axis, form):
    """The model, or the message of the ModelError that refuses it (a form-c matrix without V, ...)."""
    try:
        return (phugoid.longitudinal_model if axis == "longitudinal" else phugoid.lateral_model)(ac, cond, form=form)
    except ModelError as exc:
        return str(exc)


# ---------------------------------------------------------------------------------------------
def test_fast_path_is_taken_for_the_built_in_derivative_data():
    ac = phugoid.load_aircraft("xv5a")
    cond = ac.condition("m06_20k")
    assert single.longitudinal(ac, cond, "napolitano", *_names("napolitano")) is not None
    assert single.lateral(ac, cond, "beta", *_names("beta")) is not None


def _names(form):
    return forms._FORM_STATES[form], forms._FORM_UNITS[form]


@pytest.mark.parametrize("name, cname, axis, form", list(_cases()))
def test_fast_models_equal_the_general_path(name, cname, axis, form, monkeypatch):
    ac = phugoid.load_aircraft(name)
    fast = _build(ac, cname, axis, form)
    monkeypatch.setattr(single, "_plain", lambda cond: False)
    monkeypatch.setattr(single, "_CMATRICES", None)  # the compiled builder reads the packed numbers
    slow = _build(ac, cname, axis, form)
    if isinstance(fast, str) or isinstance(slow, str):
        assert fast == slow
        return
    _close(fast.A, slow.A)
    _close(fast.B, slow.B)
    for f in dataclasses.fields(LinearModel):
        if f.name not in ("A", "B"):
            a, b = getattr(fast, f.name), getattr(slow, f.name)
            assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), f.name
    assert not fast.A.flags.writeable and not fast.B.flags.writeable
    assert fast.A.dtype == np.float64 and fast.A.flags.c_contiguous and fast.B.flags.c_contiguous


@pytest.mark.skipif(single._CMATRICES is None, reason="the compiled builder (phugoid.core._cmatrices) is not built")
@pytest.mark.parametrize("name, cname, axis, form", list(_cases()))
def test_compiled_models_equal_the_python_floats(name, cname, axis, form, monkeypatch):
    """_cmatrices.c evaluates the Python floats' formulas in the same order (no fused multiply-adds):
    the same numbers, bit for bit."""
    ac = phugoid.load_aircraft(name)
    cond = ac.condition(cname)
    build = single.longitudinal if axis == "longitudinal" else single.lateral
    compiled = build(ac, cond, form, *_names(form))
    monkeypatch.setattr(single, "_CMATRICES", None)
    floats = build(ac, cond, form, *_names(form))
    assert (compiled is None) == (floats is None)
    if compiled is not None:
        assert np.array_equal(compiled.A, floats.A) and np.array_equal(compiled.B, floats.B)
        assert vars(compiled).keys() == vars(floats).keys()
        assert all(vars(compiled)[k] == vars(floats)[k] for k in vars(floats) if k not in ("A", "B", "V0", "rho"))


def test_the_compiled_builder_is_taken_for_the_built_in_data():
    if single._CMATRICES is None:
        pytest.skip("the compiled builder (phugoid.core._cmatrices) is not built")
    cond = phugoid.load_aircraft("xv5a").condition("m06_20k")
    for axis in ("longitudinal", "lateral"):
        assert isinstance(single._pack(cond, axis), np.ndarray)


def _tiled(x, n=3):
    return np.full(n, float(x))


@pytest.mark.parametrize("name", phugoid.builtin_names())
def test_fast_canonical_matrices_equal_the_batched_kernels(name):
    """single.*_flat (Python floats) against core.derivatives + core.linear on stacks of 3 conditions."""
    ac = phugoid.load_aircraft(name)
    geo = ac.geometry
    for cond in ac.conditions:
        if cond.form != "nondimensional":
            continue
        nd = {k: _tiled(v) for k, v in cond.derivatives.items()}
        co = cond.coefficients
        V = _tiled(cond.V)
        if "longitudinal" in cond.axes_available:
            suffixes = single.inputs(cond, "longitudinal")[0]
            d = CD.longitudinal(nd, qbar=_tiled(cond.qbar), S=geo.S, c=geo.c, V=V, CL1=co["CL"], CD1=co["CD"],
                                CTx1=co.get("CTx"), Cm1=co["Cm"], CmT1=co["CmT"])
            A, B = CL.longitudinal_matrices(d, mass=_tiled(cond.mass), Iy=_tiled(cond.stability_inertias()[1]),
                                            U0=V, W0=0.0, theta0=_tiled(cond.gamma0), g=cond.g, controls=suffixes)
            fa, fb = single.longitudinal_flat(ac, cond, suffixes)
            for k in range(3):
                _close(np.reshape(fa, (4, 4)), A[k])
                _close(np.reshape(fb, (4, len(suffixes))), B[k])
        if "lateral" in cond.axes_available:
            suffixes = single.inputs(cond, "lateral")[0]
            Ix, _, Iz, Ixz = cond.stability_inertias()
            d = CD.lateral(nd, qbar=_tiled(cond.qbar), S=geo.S, b=geo.b, V=V)
            A, B = CL.lateral_matrices(d, mass=_tiled(cond.mass), Ix=Ix, Iz=_tiled(Iz), Ixz=Ixz, U0=V, W0=0.0,
                                       theta0=cond.gamma0, g=cond.g, controls=suffixes)
            fa, fb = single.lateral_flat(ac, cond, suffixes, 5)
            for k in range(3):
                _close(np.reshape(fa, (5, 5)), A[k])
                _close(np.reshape(fb, (5, len(suffixes))), B[k])


def test_closed_form_elimination_equals_a_general_solve():
    """core.linear's closed-form elimination of E against np.linalg.solve(E, A0) built here from the
    equations of Etkin & Reid (eq. 4.9,18 with X_w_dot; eq. 4.9,19 with I_xz), B included."""
    rng = np.random.default_rng(12)
    n = 20
    r = lambda s=100.0: rng.standard_normal(n) * s  # noqa: E731
    d = {k: r() for k in CL.LON_KEYS + ("X_de", "Z_de", "M_de", "X_dT", "Z_dT", "M_dT")}
    m, Iy, U0, W0, th, g = 1000 + rng.random(n), 5000 + rng.random(n), 100 + r(1), r(3), r(0.1), 9.81
    A, B = CL.longitudinal_matrices(d, mass=m, Iy=Iy, U0=U0, W0=W0, theta0=th, g=g, controls=("de", "dT"))
    z, one = np.zeros(n), np.ones(n)
    E_ = np.stack([np.stack(row, -1) for row in (
        [m - d["Xu_dot"], -d["Xw_dot"], z, z], [-d["Zu_dot"], m - d["Zw_dot"], z, z],
        [-d["Mu_dot"], -d["Mw_dot"], Iy, z], [z, z, z, one])], -2)
    A0 = np.stack([np.stack(row, -1) for row in (
        [d["Xu"], d["Xw"], d["Xq"] - m * W0, -m * g * np.cos(th)],
        [d["Zu"], d["Zw"], d["Zq"] + m * U0, -m * g * np.sin(th)],
        [d["Mu"], d["Mw"], d["Mq"], z], [z, z, one, z])], -2)
    B0 = np.stack([np.stack([d[f"X_{s}"], d[f"Z_{s}"], d[f"M_{s}"], z], -1) for s in ("de", "dT")], -1)
    _close(A, np.linalg.solve(E_, A0))
    _close(B, np.linalg.solve(E_, B0))
    dl = {k: r() for k in CL.LAT_KEYS + ("Y_dr", "L_da", "N_da", "L_dr", "N_dr")}
    Ix, Iz, Ixz = 3000 + rng.random(n), 6000 + rng.random(n), r(300)
    A, B = CL.lateral_matrices(dl, mass=m, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=U0, W0=W0, theta0=th, g=g,
                               controls=("da", "dr"))
    get = lambda k: dl.get(k, z)  # noqa: E731
    E_ = np.stack([np.stack(row, -1) for row in (
        [m, z, z, z, z], [z, Ix, -Ixz, z, z], [z, -Ixz, Iz, z, z], [z, z, z, one, z], [z, z, z, z, one])], -2)
    A0 = np.stack([np.stack(row, -1) for row in (
        [get("Yv"), get("Yp") + m * W0, get("Yr") - m * U0, m * g * np.cos(th), z],
        [get("Lv"), get("Lp"), get("Lr"), z, z], [get("Nv"), get("Np"), get("Nr"), z, z],
        [z, one, np.tan(th), z, z], [z, z, 1 / np.cos(th), z, z])], -2)
    B0 = np.stack([np.stack([get(f"Y_{s}"), get(f"L_{s}"), get(f"N_{s}"), z, z], -1) for s in ("da", "dr")], -1)
    _close(A, np.linalg.solve(E_, A0))
    _close(B, np.linalg.solve(E_, B0))
    # and the Python-float twins give the same matrices, condition by condition
    for k in (0, 7):
        dk = {key: float(v[k]) for key, v in d.items()}
        fa, fb = CL.longitudinal_matrices_scalar(dk, mass=float(m[k]), Iy=float(Iy[k]), U0=float(U0[k]),
                                                 W0=float(W0[k]), theta0=float(th[k]), g=g, controls=("de", "dT"))
        A, B = CL.longitudinal_matrices(d, mass=m, Iy=Iy, U0=U0, W0=W0, theta0=th, g=g, controls=("de", "dT"))
        _close(np.reshape(fa, (4, 4)), A[k])
        _close(np.reshape(fb, (4, 2)), B[k])


def test_a_zero_pivot_is_singular_in_both_paths():
    d = {"Zw_dot": 1000.0}
    with pytest.raises(np.linalg.LinAlgError):
        CL.longitudinal_matrices(d, mass=1000.0, Iy=1.0, U0=1.0, W0=0.0, theta0=0.0, g=9.8)
    with pytest.raises(ZeroDivisionError):
        CL.longitudinal_matrices_scalar(d, mass=1000.0, Iy=1.0, U0=1.0, W0=0.0, theta0=0.0, g=9.8)
    with pytest.raises(np.linalg.LinAlgError):
        CL.lateral_matrices({}, mass=1.0, Ix=2.0, Iz=2.0, Ixz=2.0, U0=1.0, W0=0.0, theta0=0.0, g=9.8)


@pytest.mark.parametrize("field, value", [("mass", 0.0), ("Iy", 0.0), ("V", 1e200), ("qbar", float("inf"))])
def test_bad_data_give_the_general_paths_errors(field, value, monkeypatch):
    """Data the fast path cannot build are passed to the general path, which reports them as before."""
    ac = phugoid.load_aircraft("boeing747")

    def build():
        cond = dataclasses.replace(ac.condition("cruise_high"), **{field: value})  # a fresh condition store
        try:
            return phugoid.longitudinal_model(ac, cond)
        except ModelError as exc:
            return str(exc)
    fast = build()
    monkeypatch.setattr(single, "_plain", lambda cond: False)
    slow = build()
    assert type(fast) is type(slow)
    if isinstance(fast, str):
        assert fast == slow
    else:
        _close(fast.A, slow.A)


def test_numpy_numbers_in_the_data_take_the_general_path():
    ac = phugoid.load_aircraft("xv5a")
    cond = ac.condition("m06_20k")
    odd = dataclasses.replace(cond, derivatives={k: np.float64(v) for k, v in cond.derivatives.items()})
    assert single.longitudinal(ac, odd, "napolitano", *_names("napolitano")) is None
    _close(phugoid.longitudinal_model(ac, odd).A, phugoid.longitudinal_model(ac, cond).A)


def test_the_condition_store_is_not_a_field():
    ac = phugoid.load_aircraft("xv5a")
    cond = ac.condition("m06_20k")
    phugoid.longitudinal_model(ac, cond)
    assert "controls_longitudinal" in cond._derived
    assert "_derived" not in {f.name for f in dataclasses.fields(cond)}
    new = dataclasses.replace(cond)
    assert new == cond and "_derived" not in vars(new)


# ---------------------------------------------------------------------------------------------
def _matrices():
    rng = np.random.default_rng(5)
    out = [rng.standard_normal((n, n)) for n in (1, 2, 4, 5, 6, 9)]
    out.append(np.diag([-1.0, -2.0, -3.0]))  # real roots
    out.append(np.array([[0.0, 1.0], [0.0, 0.0]]))  # a Jordan block
    for name in phugoid.builtin_names():
        ac = phugoid.load_aircraft(name)
        for cond in ac.conditions:
            out.append(np.array(phugoid.longitudinal_model(ac, cond, form="sixth" if cond.form != "matrix"
                                                           else "napolitano").A))
            if "lateral" in cond.axes_available:
                out.append(np.array(phugoid.lateral_model(ac, cond, form="fifth").A))
    return out


def _check_eig(w, v, A):
    w0, v0 = np.linalg.eig(A)
    assert w.dtype == complex and v.dtype == complex and w.shape == w0.shape and v.shape == v0.shape
    np.testing.assert_allclose(w, w0.astype(complex), rtol=RTOL, atol=RTOL * max(1.0, np.max(np.abs(w0))))
    np.testing.assert_allclose(v, v0.astype(complex), rtol=0, atol=1e-10)


_MATRICES = _matrices()


@pytest.mark.parametrize("k", range(len(_MATRICES)))
def test_eig_wrapper_equals_numpy_linalg_eig(k, monkeypatch):
    A = _MATRICES[k]
    w, v = E.eig(A)
    _check_eig(w, v, A)
    vals, vecs, w2, v2 = E.eig_lists(A)
    assert vals == w.tolist() and vecs == v.T.tolist() and w2 is not None and v2 is not None
    monkeypatch.setattr(E, "_GUFUNC_EIG", None)  # numpy without the private gufunc
    _check_eig(*E.eig(A), A)

    def broken(*args, **kwargs):
        raise TypeError("changed signature")
    monkeypatch.setattr(E, "_GUFUNC_EIG", broken)
    _check_eig(*E.eig(A), A)


def test_eig_wrapper_falls_back_on_a_non_finite_result(monkeypatch):
    A = np.array([[1.0, 2.0], [3.0, 4.0]])
    nan = np.full(2, np.nan + 0j)
    monkeypatch.setattr(E, "_GUFUNC_EIG", lambda A, signature: (nan, np.full((2, 2), np.nan + 0j)))
    _check_eig(*E.eig(A), A)


@pytest.mark.parametrize("name, cname, axis, form", list(_cases()))
def test_mode_tables_hold_lapacks_eigenvalues(name, cname, axis, form):
    ac = phugoid.load_aircraft(name)
    model = _build(ac, cname, axis, form)
    if isinstance(model, str):  # refused (the same in both paths: test above)
        return
    table = phugoid.find_modes(model)
    got = np.sort_complex(np.array(table.eigenvalues))
    ref = np.sort_complex(np.linalg.eigvals(model.A))
    assert float(np.max(np.abs(got - ref))) <= RTOL * float(np.max(np.abs(ref)))
    for mode in table.modes:
        # every field as the dataclass constructor makes it, and the eigenvector that of the root
        assert mode == Mode(**{f.name: getattr(mode, f.name) for f in dataclasses.fields(Mode)})
        assert list(vars(mode)) == [f.name for f in dataclasses.fields(Mode)]
        lam, vec = mode.eigenvalues[0], np.array(mode.eigenvector)
        np.testing.assert_allclose(model.A @ vec, lam * vec, atol=1e-9 * max(1.0, np.abs(model.A).max()))
        assert any(abs(x - 1) < 1e-12 for x in mode.eigenvector)  # scaled on its reference state
        if mode.oscillatory:
            assert mode.wn == pytest.approx(abs(lam), rel=1e-15) and mode.tau_s is None
    assert table == ModeTable(model=table.model, eigenvalues=table.eigenvalues, modes=table.modes)


def test_scalar_metrics_equal_the_array_metrics():
    lams = [complex(-0.5, 2.0), complex(0.3, 1.2), complex(-2.0, 0.0), complex(0.1, 0.0), 0j, complex(0.0, 3.0),
            complex(-1e-300, 1.0), complex(5e-324, 0.0)]
    arr = np.array(lams)
    with np.errstate(over="ignore"):  # ln 2/5e-324 and 1/5e-324 overflow to inf, as in Python floats
        cols = [E.natural_frequency(arr), E.damping_ratio(arr), E.period(arr), E.time_to_half(arr),
                E.time_to_double(arr), E.cycles_to_half(arr), E.time_constant(arr)]
    for k, lam in enumerate(lams):
        got = E.scalar_metrics(lam)
        singles = (E.natural_frequency(lam), E.damping_ratio(lam), E.period(lam), E.time_to_half(lam),
                   E.time_to_double(lam), E.cycles_to_half(lam), E.time_constant(lam))
        for g, s, ref in zip(got, singles, (float(c[k]) for c in cols)):
            for x in (g, s):
                assert type(x) is float
                assert (math.isnan(x) and math.isnan(ref)) or x == ref


def test_trusted_models_equal_checked_ones():
    ac = phugoid.load_aircraft("boeing747")
    fast = phugoid.lateral_model(ac, "cruise_high")
    checked = LinearModel(np.array(fast.A), np.array(fast.B), fast.states, fast.state_units, fast.inputs,
                          fast.input_units, axes=fast.axes, form=fast.form, V0=fast.V0, g=fast.g, name=fast.name,
                          rho=fast.rho)
    assert list(vars(fast)) == list(vars(checked)) == [f.name for f in dataclasses.fields(LinearModel)]
    for k in vars(fast):
        a, b = getattr(fast, k), getattr(checked, k)
        assert np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b


def test_a_non_finite_matrix_is_refused_without_a_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        A = np.array([[np.inf, 0.0], [0.0, -np.inf]])
        with pytest.raises(ModelError, match="finite"):
            LinearModel(A, np.zeros((2, 0)), ("a", "b"), ("m", "m"))
        with pytest.raises(ModelError, match="finite"):
            LinearModel(np.eye(2), np.array([[np.nan], [0.0]]), ("a", "b"), ("m", "m"), ("u",), ("-",))
        big = np.full((2, 2), 1e308)  # finite entries whose sum overflows are finite
        LinearModel(big, np.zeros((2, 0)), ("a", "b"), ("m", "m"))


def test_one_condition_imports_neither_scipy_linalg_nor_numba():
    code = ("import sys, phugoid; ac = phugoid.load_aircraft('xv5a'); "
            "phugoid.find_modes(phugoid.longitudinal_model(ac, 'm06_20k')); "
            "phugoid.find_modes(phugoid.lateral_model(ac, 'm06_20k')); "
            "bad = [m for m in ('scipy.linalg', 'numba') if m in sys.modules]; "
            "assert not bad, bad")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_compiled_builder_on_dimensional_and_control_rich_data(tmp_path, monkeypatch):
    """Form a with alpha-dot drag, a c.g. off the stability axes and lateral controls, and the same
    condition's dimensional derivatives as form b: the compiled builder (taken for both) gives the
    Python floats' matrices bit for bit."""
    if single._CMATRICES is None:
        pytest.skip("the compiled builder (phugoid.core._cmatrices) is not built")
    from test_format_forms import FORM_A, HEAD, load, table
    a = load(tmp_path, FORM_A, "a.toml")
    b = load(tmp_path, HEAD + table("conditions.cruise.dimensional", phugoid.dimensional_derivatives(a, "cruise")),
             "b.toml")
    for ac in (a, b):
        cond = ac.condition("cruise")
        cases = [(single.longitudinal, f) for f in ("napolitano", "stability")]
        cases += [(single.lateral, f) for f in ("beta", "v", "fifth")]
        for build, form in cases:
            axis = "longitudinal" if build is single.longitudinal else "lateral"
            assert isinstance(single._pack(cond, axis), np.ndarray), (ac.name, axis)
            compiled = build(ac, cond, form, *_names(form))
            with monkeypatch.context() as mp:
                mp.setattr(single, "_CMATRICES", None)
                floats = build(ac, cond, form, *_names(form))
            assert compiled.B.shape[1] == (1 if axis == "longitudinal" else 2)
            assert np.array_equal(compiled.A, floats.A) and np.array_equal(compiled.B, floats.B), (ac.path, form)
