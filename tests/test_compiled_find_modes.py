"""find_modes' compiled path (``modes_one`` in _cmodes.c) against its general path (LAPACK, Python naming).

The compiled path names one four-state matrix's modes in the usual patterns (longitudinal two pairs,
lateral one pair and two real roots) with the poly path's roots, adjugate eigenvectors and the metric
formulas of phugoid.core.eigen.scalar_metrics.  The general path is the reference: the same names,
notes and field layout; eigenvalues equal to LAPACK's to 1e-13 of the largest root (the poly path's
tolerance, tests/test_speed_sweep.py); the metrics equal scalar_metrics of the compiled root exactly
(the same formulas in C, so bit for bit) and the general path's to the relative error that a root
error of 1e-13 |lambda|max can make (``_metric_tol``); eigenvectors scaled on the same reference
state and equal to the general path's to 1e-9 of their largest component.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import phugoid
from phugoid.core import eigen as E
from phugoid.core.modal import compiled
from phugoid.errors import ModelError
from phugoid.linear import modes as M
from phugoid.linear.model import LinearModel

ROOT_TOL = 1e-13
VEC_TOL = 1e-9
pytestmark = pytest.mark.skipif(not compiled.available(), reason="the C kernel is not built "
                                "(tests/test_compiled_kernel.py::test_kernel_is_built says why)")
METRICS = ("wn", "zeta", "wd", "period_s", "t_half_s", "t_double_s", "cycles_to_half", "tau_s")


def _models():
    for name in phugoid.builtin_names():
        ac = phugoid.load_aircraft(name)
        for cond in ac.conditions:
            for axis, form_list in (("longitudinal", ("napolitano", "stability")), ("lateral", ("beta", "v"))):
                if axis not in cond.axes_available:
                    continue
                build = phugoid.longitudinal_model if axis == "longitudinal" else phugoid.lateral_model
                for form in form_list:
                    try:
                        yield build(ac, cond, form=form)
                    except ModelError:  # refused in both paths (tests/test_speed_single.py)
                        pass


MODELS = list(_models())


def _general(model, monkeypatch):
    with monkeypatch.context() as mp:
        mp.setattr(M, "_ONE_MATRIX", None)
        return phugoid.find_modes(model)


def _metric_tol(lam, lam_max):
    """Relative error bound of a metric from a root error of ROOT_TOL |lambda|max: the metrics are
    ratios of |lambda|, sigma and omega_d, each off by at most that much."""
    parts = [abs(lam), abs(lam.real), abs(lam.imag)]
    smallest = min(p for p in parts if p > 0)
    return 4 * ROOT_TOL * lam_max / smallest + 1e-15


def _finite(x):
    return x if math.isfinite(x) else None


def _compare(fast, slow):
    assert [m.name for m in fast.modes] == [m.name for m in slow.modes]
    lam_max = max(abs(x) for x in slow.eigenvalues)
    got, ref = np.sort_complex(np.array(fast.eigenvalues)), np.sort_complex(np.array(slow.eigenvalues))
    assert np.abs(got - ref).max() <= ROOT_TOL * lam_max
    for f, s in zip(fast.modes, slow.modes):
        assert list(vars(f)) == [fl.name for fl in dataclasses.fields(M.Mode)]
        assert f == M.Mode(**vars(f))
        assert f.note == s.note and f.states == s.states and len(f.eigenvalues) == len(s.eigenvalues)
        lam = f.eigenvalues[0]
        assert abs(lam - s.eigenvalues[0]) <= ROOT_TOL * lam_max
        wn, zeta, period_, t_half, t_double, c_half, tau = map(_finite, E.scalar_metrics(lam))
        if f.oscillatory:
            assert f.eigenvalues[1] == lam.conjugate() and lam.imag > 0
            assert (f.wn, f.zeta, f.wd, f.period_s, f.cycles_to_half, f.tau_s) == (wn, zeta, abs(lam.imag), period_,
                                                                                   c_half, None)
        else:
            assert lam.imag == 0 and (f.wn, f.zeta, f.wd, f.period_s, f.cycles_to_half) == (None,) * 5
            assert f.tau_s == tau
        assert (f.t_half_s, f.t_double_s) == (t_half, t_double)
        tol = _metric_tol(lam, lam_max)
        for k in METRICS:
            a, b = getattr(f, k), getattr(s, k)
            assert (a is None) == (b is None), k
            if a is not None:
                assert abs(a - b) <= tol * abs(b), (k, a, b, tol)
        vf, vs = np.array(f.eigenvector), np.array(s.eigenvector)
        assert np.abs(vf - vs).max() <= VEC_TOL * np.abs(vs).max(), f.name
        for k in ("roll_slip_ratio", "roll_slip_ratio_equivalent"):
            a, b = getattr(f, k), getattr(s, k)
            assert (a is None) == (b is None) and (a is None or abs(a - b) <= VEC_TOL * b), k


@pytest.mark.parametrize("k", range(len(MODELS)), ids=[f"{m.name}-{m.form}" for m in MODELS])
def test_built_in_models_equal_the_general_path(k, monkeypatch):
    model = MODELS[k]
    _compare(phugoid.find_modes(model), _general(model, monkeypatch))


def test_the_usual_patterns_take_the_compiled_path():
    taken = sum(M._compiled_table(m) is not None for m in MODELS)
    assert taken >= 0.8 * len(MODELS), f"{taken} of {len(MODELS)} built-in models by the compiled path"
    ac = phugoid.load_aircraft("xv5a")
    for build in (phugoid.longitudinal_model, phugoid.lateral_model):
        assert M._compiled_table(build(ac, "m06_20k")) is not None


def _random_models(axis, n, seed):
    """Random matrices in the layout of the four-state forms (theta_dot = q, phi_dot = p), named."""
    rng = np.random.default_rng(seed)
    states = ("u", "alpha", "q", "theta") if axis == "longitudinal" else ("beta", "p", "r", "phi")
    units = ("m/s", "rad", "rad/s", "rad") if axis == "longitudinal" else ("rad", "rad/s", "rad/s", "rad")
    out = []
    for _ in range(n):
        A = rng.normal(size=(4, 4)) * rng.choice([0.1, 1.0, 3.0], size=(4, 4))
        A[3] = (0.0, 0.0, 1.0, 0.0) if axis == "longitudinal" else (0.0, 1.0, 0.0, 0.0)
        out.append(LinearModel(A, np.zeros((4, 0)), states, units, axes=axis, V0=70.0, g=9.80665))
    return out


@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_random_matrices_equal_the_general_path(axis, monkeypatch):
    """Every pattern: the compiled path takes its own and leaves the rest (split pairs, three pairs of
    reals ...) to the general path, whose answers are then the same by construction."""
    taken = 0
    for model in _random_models(axis, 400, 3 if axis == "longitudinal" else 4):
        fast = phugoid.find_modes(model)
        taken += M._compiled_table(model) is not None
        _compare(fast, _general(model, monkeypatch))
    assert taken > 30, taken  # 44 longitudinal, the two-pair pattern being the rarer at random


def test_other_patterns_fall_back():
    # a longitudinal matrix with one pair and two real roots (a split pair): the general path's names and note
    model = next(m for m in _random_models("longitudinal", 50, 5)
                 if (np.abs(np.linalg.eigvals(m.A).imag) > 1e-6).sum() == 2)
    assert M._compiled_table(model) is None
    names = [m.name for m in phugoid.find_modes(model).modes]
    assert names.count("aperiodic") == 2 and ("phugoid" in names or "short_period" in names)
    # a zero root, and a matrix of other states: the general path
    Z = model.A.copy()
    Z[:, 0] = 0.0
    assert M._compiled_table(LinearModel(Z, np.zeros((4, 0)), model.states, model.state_units,
                                         axes="longitudinal", V0=70.0)) is None
    assert M._compiled_table(LinearModel(model.A, np.zeros((4, 0)), ("a", "b", "c", "d"), ("-",) * 4,
                                         axes="longitudinal")) is None
