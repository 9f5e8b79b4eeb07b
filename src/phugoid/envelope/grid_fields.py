"""What a chunked envelope sweep stores at every grid point: the variables and how they are filled.

The same variables for a phugoid aircraft (from a :class:`~phugoid.envelope.result.SweepResult`,
:func:`sweep_fields`) and for a JSBSim aircraft (from the mode tables of each trimmed point,
:func:`table_fields`): the point (``V``, ``qbar``, ``rho``, ``alpha0``, ``mass``, ``n_alpha``,
``extrapolated``; ``CL1`` for a phugoid aircraft), per named mode of the axes swept its
eigenvalue, ``wn``, ``zeta`` and ``tau`` (as :class:`~phugoid.envelope.result.ModeGrid`; the metrics of
``core.eigen``, :mod:`phugoid.core.eigen`), and with
``levels`` the overall MIL-F-8785C Level of each graded mode (1-3, 4 worse than Level 3, 0 not graded),
from :meth:`SweepResult.qualities` / :func:`phugoid.qualities.evaluate_modes` at each point
(the scalar evaluation, with the dutch roll's |phi/beta| from its eigenvector and a split
phugoid graded on its time to double, as the report does).  Nothing here prints.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core import eigen as E
from phugoid.envelope.result import SweepResult
from phugoid.qualities import evaluate_modes

__all__ = ["MODES_BY_AXIS", "GRADED", "schema", "sweep_fields", "table_fields"]

#: The named modes of each axis (:data:`phugoid.envelope.result.MODE_AXIS`).
MODES_BY_AXIS = {"longitudinal": ("short_period", "phugoid"),
                 "lateral": ("dutch_roll", "roll", "spiral", "roll_spiral")}
#: Mode -> its name in a :class:`~phugoid.qualities.QualityReport` (the graded modes).
GRADED = {"short_period": "short_period", "phugoid": "phugoid", "dutch_roll": "dutch_roll", "roll": "roll_mode",
          "spiral": "spiral"}

_POINT = {"V": ("m/s", "true airspeed"), "qbar": ("Pa", "dynamic pressure"), "rho": ("kg/m^3", "air density"),
          "alpha0": ("rad", "trim angle of attack"), "mass": ("kg", "mass"),
          "n_alpha": ("g/rad", "load factor per angle of attack")}
_MODE = {"eigenvalue_real": ("1/s", "eigenvalue, real part"), "eigenvalue_imag": ("1/s", "eigenvalue, imaginary part"),
         "wn": ("rad/s", "natural frequency"), "zeta": ("1", "damping ratio"), "tau": ("s", "time constant -1/lambda")}


def schema(axes, *, levels: bool, analytic: bool) -> dict:
    """Variable -> (dtype, attrs) of a sweep over ``axes`` (see the module docstring)."""
    out = {k: ("f8", {"units": u, "long_name": n}) for k, (u, n) in _POINT.items()}
    if analytic:
        out["CL1"] = ("f8", {"units": "1", "long_name": "trim lift coefficient"})
    out["extrapolated"] = ("i1", {"units": "1", "long_name": "derivatives outside the tabulated range (1: yes; "
                                                           "the '*' of the report)"})
    for ax in axes:
        for mode in MODES_BY_AXIS[ax]:
            label = mode.replace("_", " ")
            for k, (u, n) in _MODE.items():
                out[f"{mode}_{k}"] = ("f8", {"units": u, "long_name": f"{label} {n}"})
    if levels:
        for ax in axes:
            for mode in MODES_BY_AXIS[ax]:
                if mode in GRADED:
                    out[f"{mode}_level"] = ("i1", {"units": "1", "long_name": f"MIL-F-8785C level of the "
                                                   f"{mode.replace('_', ' ')} (4: worse than Level 3; 0: not graded)"})
    return out


def _level(rep, mode) -> int:
    lv = rep.level(GRADED[mode])
    return 0 if lv is None else int(lv)


def sweep_fields(res: SweepResult, *, levels=None) -> dict:
    """The variables of every point of a sweep, flat in the order (mach, altitude, weight, dxcg).

    Parameters
    ----------
    res : SweepResult
    levels : (aircraft_class, category, cap_form), optional
        Grade the modes (:meth:`SweepResult.qualities` at each point, about 1 ms a point).
    """
    out = {"V": res.V, "qbar": res.qbar, "rho": res.rho, "alpha0": res.alpha0, "mass": res.mass,
           "n_alpha": res.n_alpha, "CL1": res.CL1, "extrapolated": res.extrapolated.astype(np.int8)}
    out = {k: np.asarray(v).reshape(-1) for k, v in out.items()}
    for ax in res.axes:
        for mode in MODES_BY_AXIS[ax]:
            m = res.mode(mode)
            for k, v in (("eigenvalue_real", m.eigenvalue.real), ("eigenvalue_imag", m.eigenvalue.imag),
                         ("wn", m.wn), ("zeta", m.zeta), ("tau", m.tau_s)):
                out[f"{mode}_{k}"] = np.asarray(v, dtype=float).reshape(-1)
    if levels is not None:
        cls, cat, cap_form = levels
        graded = [m for ax in res.axes for m in MODES_BY_AXIS[ax] if m in GRADED]
        grids = {m: np.zeros(res.shape, dtype=np.int8) for m in graded}
        for idx in np.ndindex(*res.shape):
            rep = res.qualities(*idx, aircraft_class=cls, category=cat, cap_form=cap_form)
            for m in graded:
                grids[m][idx] = _level(rep, m)
        out.update({f"{m}_level": g.reshape(-1) for m, g in grids.items()})
    return out


def _mode_values(table, mode):
    """(eigenvalue, wn, zeta, tau) of a named mode in a ModeTable (nan where absent or undefined)."""
    m = table.get(mode) if table is not None else None
    if m is None:
        return complex(math.nan, math.nan), math.nan, math.nan, math.nan
    lam = [complex(x) for x in m.eigenvalues]
    lam = max(lam, key=lambda z: z.imag)              # the root with the positive imaginary part
    if lam.imag != 0:
        return lam, float(E.natural_frequency(lam)), float(E.damping_ratio(lam)), math.nan
    tau = float(E.time_constant(complex(lam.real, 0.0)))
    return lam, math.nan, math.nan, tau


def table_fields(point: dict, tables: dict, axes, *, n_alpha=None, levels=None) -> dict:
    """The variables of one point from its mode tables (a JSBSim point, :mod:`phugoid.envelope.jsbsim_grid`).

    Parameters
    ----------
    point : dict
        ``V`` [m/s], ``qbar`` [Pa], ``rho`` [kg/m^3], ``alpha0`` [rad], ``mass`` [kg].
    tables : dict
        Axis -> :class:`~phugoid.linear.modes.ModeTable` (:func:`phugoid.linear.modes.find_modes`).
    axes : sequence of str
    n_alpha : float, optional
        [g/rad], for the CAP criterion.
    levels : (aircraft_class, category, cap_form), optional
    """
    out = {k: float(point[k]) for k in ("V", "qbar", "rho", "alpha0", "mass")}
    out["n_alpha"] = math.nan if n_alpha is None else float(n_alpha)
    out["extrapolated"] = 0
    for ax in axes:
        for mode in MODES_BY_AXIS[ax]:
            lam, wn, zeta, tau = _mode_values(tables.get(ax), mode)
            out.update({f"{mode}_eigenvalue_real": lam.real, f"{mode}_eigenvalue_imag": lam.imag,
                        f"{mode}_wn": wn, f"{mode}_zeta": zeta, f"{mode}_tau": tau})
    if levels is not None:
        cls, cat, cap_form = levels
        na = n_alpha if n_alpha is not None and math.isfinite(n_alpha) and n_alpha > 0 else None
        rep = evaluate_modes(*[tables[ax] for ax in axes], aircraft_class=cls, category=cat, n_alpha=na,
                             cap_form=cap_form)
        for ax in axes:
            for mode in MODES_BY_AXIS[ax]:
                if mode in GRADED:
                    out[f"{mode}_level"] = _level(rep, mode)
    return out
