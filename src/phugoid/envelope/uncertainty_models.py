"""The state matrices and named modes of N parameter samples of one flight condition, vectorised.

:class:`ConditionData` is what a Monte Carlo task needs of one condition
(plain numbers and dicts, so it pickles to a worker process, which an
:class:`~phugoid.aircraft.Aircraft` does not); :func:`sample_modes` builds the
N samples' matrices and names their modes with no Python loop per sample:

1. the sampled values replace the condition's (derivatives, mass, inertias,
   c.g.); a new mass changes the trim as :func:`phugoid.linear.conditions.vary_condition`
   does (C_L1 = C_L m/m0 at the same dynamic pressure, C_D1 on the parabolic
   polar through C_D0 when the condition gives one, C_Tx1 and alpha0 with
   them); a c.g. shift moves C_m_alpha by C_L_alpha (xcg - xcg0);
2. dimensional derivatives by :func:`phugoid.core.derivatives.longitudinal`
   and :func:`~phugoid.core.derivatives.lateral` (Roskam Part I Tables 5.1,
   5.3), state matrices by :func:`phugoid.core.linear.longitudinal_matrices`
   and :func:`~phugoid.core.linear.lateral_matrices` (Etkin & Reid eqs.
   4.9,18-19) on arrays, body-axis inertias rotated to stability axes through
   each sample's alpha0 (:func:`phugoid.core.envelope.rotate_inertia`), body-axis
   form-b data transformed to stability axes as :mod:`phugoid.linear.forms` does;
3. eigenvalues and mode codes by :func:`phugoid.core.modal.modes_of` (the
   rules of :func:`phugoid.linear.modes.find_modes`), the dutch-roll
   eigenvector from the adjugate (:func:`phugoid.core.modal.adjugate.adjugate_vectors`)
   for |phi/beta|.

``tests/test_uncertainty.py`` checks samples against the scalar route
(:func:`~phugoid.linear.conditions.vary_condition`, :func:`~phugoid.linear.forms.longitudinal_model`,
:func:`~phugoid.linear.modes.find_modes`, :func:`~phugoid.qualities.evaluate_modes`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.core import derivatives as CD
from phugoid.core import envelope as CE
from phugoid.core import linear as CLin
from phugoid.core import modal
from phugoid.core.modal.adjugate import adjugate_vectors
from phugoid.core.modal.poly import sparse_entries
from phugoid.errors import ModelError

__all__ = ["ConditionData", "condition_data", "sample_modes", "MODE_CODES"]

#: the named modes and their codes (:mod:`phugoid.core.modal.naming`)
MODE_CODES = {"short_period": modal.SHORT_PERIOD, "phugoid": modal.PHUGOID, "dutch_roll": modal.DUTCH_ROLL,
              "roll": modal.ROLL, "spiral": modal.SPIRAL}


@dataclass(frozen=True)
class ConditionData:
    """One flight condition as plain numbers [SI, rad] (picklable)."""

    name: str
    form: str
    axes: tuple
    S: float
    c: float
    b: float
    xcg: float
    V: float
    qbar: float
    rho: float
    alpha0: float
    gamma0: float
    mass: float
    g: float
    inertia_axes: str
    inertias: tuple          # (Ix, Iy, Iz, Ixz) as given, in inertia_axes
    derivative_axes: str
    derivatives: dict
    coefficients: dict
    aircraft_class: str | None
    category: str | None


def condition_data(aircraft: Aircraft, cond: FlightCondition) -> ConditionData:
    """The :class:`ConditionData` of ``cond`` (its class and category resolved as the CLI does)."""
    geo = aircraft.geometry
    return ConditionData(
        name=cond.name, form=cond.form, axes=tuple(cond.axes_available), S=geo.S, c=geo.c, b=geo.b,
        xcg=math.nan if geo.xcg is None else float(geo.xcg), V=cond.V, qbar=cond.qbar, rho=cond.rho,
        alpha0=cond.alpha0, gamma0=cond.gamma0, mass=cond.mass, g=cond.g, inertia_axes=cond.inertia_axes,
        inertias=(cond.Ix, cond.Iy, cond.Iz, cond.Ixz), derivative_axes=cond.derivative_axes,
        derivatives={k: float(v) for k, v in cond.derivatives.items()},
        coefficients={k: float(v) for k, v in cond.coefficients.items()},
        aircraft_class=aircraft.aircraft_class, category=cond.category or aircraft.category)


def _trim(cd: ConditionData, d: dict, m):
    """(CL1, CD1, CTx1, alpha0) of samples of mass ``m`` [kg] at the condition's dynamic pressure,
    as :func:`phugoid.linear.conditions.vary_condition` sets them."""
    co = cd.coefficients
    k = m / cd.mass
    CL0, CD0 = co["CL"], co["CD"]
    CL1 = CL0 * k
    cd_min = d.get("CD0")
    if cd_min is not None and CL0 > 0:
        CD1 = np.where(CD0 > cd_min, cd_min + (CD0 - cd_min) * (CL1 / CL0) ** 2, CD0)
    else:
        CD1 = CD0 + 0.0 * k
    CTx1 = CD1 + (co.get("CTx", CD0) - CD0) * k
    cla = np.asarray(d.get("CL_alpha", 0.0), dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha0 = np.where(cla > 0, cd.alpha0 + (CL1 - CL0) / np.where(cla > 0, cla, 1.0), cd.alpha0)
    return CL1, CD1, CTx1, alpha0


def _matrices(cd: ConditionData, names, X, axes):
    """Stability-axis A of each axis, (n, 4, 4), states (u, w, q, theta) and (v, p, r, phi), and n/alpha."""
    n = X.shape[1]
    vals = dict(zip(names, X))
    d = dict(cd.derivatives)
    d.update({k: v for k, v in vals.items() if k not in ("mass", "Ix", "Iy", "Iz", "Ixz", "xcg")})
    m = vals.get("mass", np.full(n, cd.mass))
    Ix, Iy, Iz, Ixz = (vals.get(k, np.full(n, v)) for k, v in zip(("Ix", "Iy", "Iz", "Ixz"), cd.inertias))
    out = {}
    if cd.form == "nondimensional":
        if "xcg" in vals:
            d["Cm_alpha"] = d.get("Cm_alpha", 0.0) + d.get("CL_alpha", 0.0) * (vals["xcg"] - cd.xcg)
        CL1, CD1, CTx1, alpha0 = _trim(cd, d, m)
        if cd.inertia_axes == "body":
            Ixs, Izs, Ixzs = CE.rotate_inertia(Ix, Iz, Ixz, alpha0)
        else:
            Ixs, Izs, Ixzs = Ix, Iz, Ixz
        co = cd.coefficients
        if "longitudinal" in axes:
            dd = CD.longitudinal(d, qbar=cd.qbar, S=cd.S, c=cd.c, V=cd.V, CL1=CL1, CD1=CD1, CTx1=CTx1,
                                 Cm1=co.get("Cm", 0.0), CmT1=co.get("CmT", 0.0))
            out["longitudinal"] = CLin.longitudinal_matrices(dd, mass=m, Iy=Iy, U0=cd.V, W0=0.0, theta0=cd.gamma0,
                                                             g=cd.g)[0]
            cla = np.asarray(d.get("CL_alpha", np.nan), dtype=float)
            out["n_alpha"] = np.broadcast_to(cd.qbar * cd.S * cla / (m * cd.g), (n,))
        if "lateral" in axes:
            dl = CD.lateral(d, qbar=cd.qbar, S=cd.S, b=cd.b, V=cd.V)
            A = CLin.lateral_matrices(dl, mass=m, Ix=Ixs, Iz=Izs, Ixz=Ixzs, U0=cd.V, W0=0.0, theta0=cd.gamma0,
                                      g=cd.g)[0]
            out["lateral"] = A[..., :4, :4]
        return out
    V, a0, g0 = cd.V, cd.alpha0, cd.gamma0
    body = cd.derivative_axes == "body"
    if body or cd.inertia_axes == "stability":
        Ixa, Iza, Ixza = Ix, Iz, Ixz
        if body and cd.inertia_axes == "stability":
            Ixa, Iza, Ixza = CE.rotate_inertia(Ix, Iz, Ixz, -a0)
    else:
        Ixa, Iza, Ixza = CE.rotate_inertia(Ix, Iz, Ixz, a0)
    U0, W0, th = (V * math.cos(a0), V * math.sin(a0), a0 + g0) if body else (V, 0.0, g0)
    if "longitudinal" in axes:
        A = CLin.longitudinal_matrices(d, mass=m, Iy=Iy, U0=U0, W0=W0, theta0=th, g=cd.g)[0]
        if body:
            T = CLin.body_to_stability_lon(a0)
            A = T @ A @ np.linalg.inv(T)
        out["longitudinal"] = A
        out["n_alpha"] = -(A[:, 1, 1] * V + A[:, 1, 3]) / cd.g      # V d(gamma_dot)/d(alpha) / g, hybrid form
    if "lateral" in axes:
        A = CLin.lateral_matrices(d, mass=m, Ix=Ixa, Iz=Iza, Ixz=Ixza, U0=U0, W0=W0, theta0=th, g=cd.g)[0]
        if body:
            T = CLin.body_to_stability_lat(a0, g0)
            A = T @ A @ np.linalg.inv(T)
        out["lateral"] = A[..., :4, :4]
    return out


def _pick(x, y, codes, code):
    """The root of each sample with this code (positive imaginary part for a pair), nan where absent."""
    hit = (codes == code) & (y >= 0)
    j = np.argmax(hit, axis=0)
    cols = np.arange(x.shape[1])
    lam = x[j, cols] + 1j * y[j, cols]
    return np.where(hit.any(axis=0), lam, complex(np.nan, np.nan)), j, hit.any(axis=0)


def sample_modes(cd: ConditionData, names, X, *, axes=None) -> dict:
    """Named modes of every sample.

    Parameters
    ----------
    cd : ConditionData
    names : sequence of str
        The parameters sampled (rows of ``X``).
    X : ndarray (P, n)
        Their values [SI, per rad].
    axes : sequence of str, optional
        Default every axis of the condition.

    Returns
    -------
    dict
        ``short_period``, ``phugoid``, ``dutch_roll``, ``roll``, ``spiral``: the eigenvalue of
        each sample (n,) complex [1/s], nan where the mode is absent; ``phugoid_split_t2``
        (n,) [s]: time to double of a phugoid split into real roots (inf: not divergent; nan
        where it did not split); ``dr_phi_beta`` (n,) |phi/beta| of the dutch roll [rad/rad];
        ``n_alpha`` (n,) [g/rad]; ``A`` the state matrices of each axis.

    Raises
    ------
    ModelError
        A sample's matrices are singular (a mass or inertia of zero).
    """
    axes = tuple(cd.axes if axes is None else axes)
    n = X.shape[1]
    try:
        mats = _matrices(cd, tuple(names), np.asarray(X, dtype=float), axes)
    except np.linalg.LinAlgError:
        raise ModelError(f"condition '{cd.name}': a sample has a singular mass matrix (zero mass or inertia); "
                         "narrow the distributions") from None
    out = {"A": {ax: mats[ax] for ax in axes}, "n_alpha": mats.get("n_alpha", np.full(n, np.nan))}
    nanc = np.full(n, complex(np.nan, np.nan))
    for name in MODE_CODES:
        out[name] = nanc
    out["phugoid_split_t2"] = np.full(n, np.nan)
    out["dr_phi_beta"] = np.full(n, np.nan)
    for ax in axes:
        A = mats[ax]
        ents = sparse_entries(np.ascontiguousarray(A.reshape(n, 16).T))
        x, y, codes = modal.modes_of(ents, n, cd.V, ax)
        names_ax = ("short_period", "phugoid") if ax == "longitudinal" else ("dutch_roll", "roll", "spiral")
        for name in names_ax:
            out[name] = _pick(x, y, codes, MODE_CODES[name])[0]
        if ax == "longitudinal":
            split = np.isin(codes, (modal.APERIODIC_PH, modal.APERIODIC_BOTH))
            grow = split & (x > 0)
            with np.errstate(divide="ignore"):
                t2 = np.where(grow, math.log(2.0) / np.where(grow, x, 1.0), np.inf).min(axis=0)
            out["phugoid_split_t2"] = np.where(split.any(axis=0) & np.isnan(out["phugoid"].real), t2, np.nan)
        else:
            lam, _, has = _pick(x, y, codes, modal.DUTCH_ROLL)
            cols = np.flatnonzero(has)
            if cols.size:
                vec = adjugate_vectors(ents, lam[cols], (0, 1, 2, 3), cols)
                with np.errstate(divide="ignore", invalid="ignore"):
                    out["dr_phi_beta"][cols] = np.abs(vec[:, 3]) / np.abs(vec[:, 0]) * cd.V
    return out

