"""Mode sensitivities: what moves each eigenvalue, and by how much.

>>> import phugoid
>>> from phugoid.linear.sensitivity import mode_sensitivities
>>> ac = phugoid.load_aircraft("boeing747")
>>> table = mode_sensitivities(ac, "cruise_high", "phugoid")
>>> table.ranked("zeta", kinds=("nondimensional",))[0].parameter
'CTx_u'

For each parameter p the derivative d lambda/d p of the mode's eigenvalue
comes from its left and right eigenvectors,
d lambda = w^H (dA/dp) v / (w^H v) (:mod:`phugoid.core.sensitivity`), with
dA/dp by a central difference of the model-building chain (A is affine in
most derivatives, so this is exact to round-off).  From it follow
d omega_n/d p and d zeta/d p (pairs) or d tau/d p (real roots), and the
normalised ("logarithmic") sensitivities p d omega_n/d p, p d zeta/d p: the
change per unit *fractional* change of p, which puts every parameter on one
scale.  Rankings use these; parameters whose value is zero have a zero
normalised sensitivity and are ranked last (their plain derivative is still
reported).

Parameter kinds:

``nondimensional``
    every stability derivative of the condition (``Cm_alpha``, ``CTx_u`` ...)
    and the trim coefficients ``CL``, ``CD``, ``CTx`` (form a only), each
    changed alone;
``dimensional``
    the absolute dimensional derivatives (``Xu`` [N s/m], ``Mq`` [N m s/rad]
    ...) in the axes the model is built in, each changed alone;
``physical``
    ``mass`` [kg], ``Iy`` (``Ix``, ``Iz``) [kg m^2] and, for form-a data,
    ``V`` [m/s] (airspeed at constant altitude), through
    :func:`phugoid.linear.conditions.vary_condition` (nondimensional derivatives held,
    trim recomputed: a heavier aircraft flies at a higher C_L1);
``matrix``
    the entries of the state matrix, d lambda/d A_ij (always available, also
    for a matrix given directly).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition, names_the_aircraft
from phugoid.core import sensitivity as CS
from phugoid.errors import ModelError
from phugoid.io.schema import DIM_LAT, DIM_LON, NONDIM_LAT, NONDIM_LON
from phugoid.linear.conditions import vary_condition
from phugoid.linear.forms import dimensional_derivatives, lateral_model, longitudinal_model
from phugoid.linear.modes import Mode, find_modes, _r
from phugoid.io.tables import render

__all__ = ["Sensitivity", "SensitivityTable", "mode_sensitivities", "finite_difference", "KINDS", "RANK_BY"]

KINDS = ("nondimensional", "dimensional", "physical", "matrix")
RANK_BY = ("zeta", "wn", "real", "imag", "tau")
LON_MODES = ("short_period", "phugoid")
LAT_MODES = ("dutch_roll", "roll", "spiral")
REL_STEP = 1e-6


@dataclass(frozen=True)
class Sensitivity:
    """Sensitivity of one mode to one parameter.

    Attributes
    ----------
    parameter : str
    kind : str
        ``nondimensional``, ``dimensional``, ``physical`` or ``matrix``.
    value : float
        The parameter's nominal value [``unit``].
    unit : str
    dlambda : complex
        d lambda / d p [1/s per unit p].
    dwn, dzeta : float or None
        d omega_n/d p [rad/s per unit p], d zeta/d p [per unit p] (pairs).
    dtau : float or None
        d tau/d p [s per unit p] (real roots).
    fd_dlambda : complex or None
        The same derivative by central differences of the eigenvalue itself
        (only when asked for with ``check=True``).
    """

    parameter: str
    kind: str
    value: float
    unit: str
    dlambda: complex
    dwn: float | None
    dzeta: float | None
    dtau: float | None
    fd_dlambda: complex | None = None

    def normalised(self, by: str) -> float:
        """p times d(quantity)/dp: change per unit fractional change of p."""
        d = self.derivative(by)
        return float("nan") if d is None else self.value * d

    def derivative(self, by: str) -> float | None:
        if by == "zeta":
            return self.dzeta
        if by == "wn":
            return self.dwn
        if by == "tau":
            return self.dtau
        if by == "real":
            return self.dlambda.real
        if by == "imag":
            return self.dlambda.imag
        raise ModelError(f"unknown ranking '{by}'; expected one of {', '.join(RANK_BY)}")

    def to_dict(self) -> dict:
        d = {"parameter": self.parameter, "kind": self.kind, "value": _r(self.value), "unit": self.unit,
             "dlambda": [_r(self.dlambda.real), _r(self.dlambda.imag)],
             "dlambda_dlnp": [_r(self.value * self.dlambda.real), _r(self.value * self.dlambda.imag)]}
        if self.dzeta is not None:
            d.update(dwn=_r(self.dwn), dzeta=_r(self.dzeta), dwn_dlnp=_r(self.value * self.dwn),
                     dzeta_dlnp=_r(self.value * self.dzeta))
        if self.dtau is not None:
            d.update(dtau=_r(self.dtau), dtau_dlnp=_r(self.value * self.dtau))
        if self.fd_dlambda is not None:
            d["fd_dlambda"] = [_r(self.fd_dlambda.real), _r(self.fd_dlambda.imag)]
        return d


@dataclass(frozen=True)
class SensitivityTable:
    """Sensitivities of one mode to every parameter of a condition."""

    name: str
    axes: str
    mode: Mode
    sensitivities: tuple

    def get(self, parameter: str, kind: str | None = None) -> Sensitivity | None:
        for s in self.sensitivities:
            if s.parameter == parameter and (kind is None or s.kind == kind):
                return s
        return None

    def default_rank(self) -> str:
        """``zeta`` for an oscillatory mode, ``tau`` for a real root."""
        return "zeta" if self.mode.oscillatory else "tau"

    def ranked(self, by: str | None = None, *, kinds=None, top: int | None = None) -> tuple:
        """Sensitivities sorted by |p d(by)/dp|, largest first (zero-valued parameters last).

        Parameters
        ----------
        by : {"zeta", "wn", "real", "imag", "tau"}, optional
            Default :meth:`default_rank`.
        kinds : sequence of str, optional
            Keep only these kinds (default: all but ``matrix``, unless only
            ``matrix`` is present).
        top : int, optional
        """
        by = by or self.default_rank()
        if by not in RANK_BY:
            raise ModelError(f"unknown ranking '{by}'; expected one of {', '.join(RANK_BY)}")
        osc = self.mode.oscillatory
        if by in ("zeta", "wn") and not osc:
            raise ModelError(f"mode '{self.mode.name}' is a real root: rank by 'tau' or 'real', not '{by}'")
        if by == "tau" and osc:
            raise ModelError(f"mode '{self.mode.name}' is oscillatory: rank by 'zeta', 'wn', 'real' or 'imag'")
        present = {s.kind for s in self.sensitivities}
        if kinds is None:
            kinds = tuple(k for k in KINDS if k != "matrix") if present - {"matrix"} else ("matrix",)
        bad = [k for k in kinds if k not in KINDS]
        if bad:
            raise ModelError(f"unknown kind '{bad[0]}'; expected one of {', '.join(KINDS)}")
        rows = [s for s in self.sensitivities if s.kind in kinds]

        def key(s):
            n = s.normalised(by)
            return (s.value == 0, -abs(n) if math.isfinite(n) else 0.0, -abs(s.derivative(by) or 0.0))
        rows.sort(key=key)
        return tuple(rows[:top] if top else rows)

    def to_dict(self, by: str | None = None, *, kinds=None, top=None) -> dict:
        by = by or self.default_rank()
        return {"name": self.name, "mode": self.mode.to_dict(), "rank_by": by,
                "sensitivities": [s.to_dict() for s in self.ranked(by, kinds=kinds, top=top)]}

    def to_text(self, by: str | None = None, *, kinds=None, top=None) -> str:
        by = by or self.default_rank()
        rows = []
        for k, s in enumerate(self.ranked(by, kinds=kinds, top=top), 1):
            n = s.normalised(by)
            dv = s.derivative(by)
            rows.append([k, s.parameter, s.kind, f"{s.value:.5g}", s.unit or "-",
                         "-" if dv is None or not math.isfinite(dv) else f"{dv:.4g}",
                         f"{n:+.4g}" if n is not None and math.isfinite(n) else "-",
                         f"{s.dlambda.real:+.4g}{s.dlambda.imag:+.4g}j"])
        lam = self.mode.eigenvalue
        head = (f"{self.name}: what drives the {self.mode.name} {by} "
                f"(lambda = {lam.real:.5g} {lam.imag:+.5g}j 1/s"
                + (f", wn = {self.mode.wn:.5g} rad/s, zeta = {self.mode.zeta:.5g}" if self.mode.oscillatory else "")
                + ")")
        return render(["rank", "parameter", "kind", "value", "unit", f"d{by}/dp", f"p d{by}/dp", "dlambda/dp"],
                      rows, title=head)

    def __repr__(self) -> str:
        return self.to_text()


# ---------------------------------------------------------------------------
def _cond(aircraft, condition):
    return condition if isinstance(condition, FlightCondition) else aircraft.condition(condition)


def _axes_for(mode):
    if mode in LON_MODES:
        return "longitudinal"
    if mode in LAT_MODES:
        return "lateral"
    return None


def _model(aircraft, cond, axes):
    if axes == "longitudinal":
        return longitudinal_model(aircraft, cond, form="napolitano")
    return lateral_model(aircraft, cond, form="beta")


def _parameters(aircraft, cond, axes, kinds):
    """(name, kind, value, unit, builder) with builder(value) -> A."""
    out = []
    lon = axes == "longitudinal"
    if "nondimensional" in kinds and cond.form == "nondimensional":
        table = NONDIM_LON if lon else NONDIM_LAT
        controls = ("_de", "_ih", "_df", "_dT", "_da", "_dr")
        for k, v in cond.derivatives.items():
            if k in table and not k.endswith(controls) and k not in ("CL0", "CD0", "Cm0"):
                out.append((k, "nondimensional", float(v), "-",
                            lambda x, k=k: _model(aircraft, replace(cond, derivatives={**cond.derivatives, k: x}),
                                                  axes).A))
        if lon:
            for k in ("CL", "CD", "CTx"):
                if k in cond.coefficients:
                    out.append((k, "nondimensional", float(cond.coefficients[k]), "-",
                                lambda x, k=k: _model(aircraft, replace(
                                    cond, coefficients={**cond.coefficients, k: x}), axes).A))
    if "dimensional" in kinds and cond.form in ("nondimensional", "dimensional"):
        d = dimensional_derivatives(aircraft, cond)
        daxes = "stability" if cond.form == "nondimensional" else cond.derivative_axes
        table = DIM_LON if lon else DIM_LAT
        units = {("force", "velocity"): "N s/m", ("force", "rate"): "N s/rad", ("force", "accel"): "N s^2/m",
                 ("moment", "velocity"): "N s", ("moment", "rate"): "N m s/rad", ("moment", "accel"): "N s^2"}
        for k in table:
            if "_" in k and not k.endswith("_dot"):
                continue  # control derivatives
            if k not in d:
                continue
            unit = units[table[k][0]]
            out.append((k, "dimensional", float(d[k]), unit,
                        lambda x, k=k: _model(aircraft, replace(cond, form="dimensional", derivatives={**d, k: x},
                                                                derivative_axes=daxes), axes).A))
    if "physical" in kinds and cond.form in ("nondimensional", "dimensional"):
        out.append(("mass", "physical", cond.mass, "kg",
                    lambda x: _model(aircraft, vary_condition(aircraft, cond, mass=x), axes).A))
        for k in (("Iy",) if lon else ("Ix", "Iz")):
            out.append((k, "physical", float(getattr(cond, k)), "kg m^2",
                        lambda x, k=k: _model(aircraft, vary_condition(aircraft, cond, **{k: x}), axes).A))
        if cond.form == "nondimensional":
            out.append(("V", "physical", cond.V, "m/s",
                        lambda x: _model(aircraft, vary_condition(aircraft, cond, V=x), axes).A))
    return out


def _step(value, scale, rel=None):
    """Central-difference step for a parameter [its unit]: relative to the value, never below
    ``rel`` times the scale of its kind (a tiny or zero value would give a step that underflows)."""
    return (REL_STEP if rel is None else rel) * max(abs(value), scale)


def _entry_steps(A, lam, v, rel):
    """Unit-consistent central-difference steps for the entries of ``A`` [units of A_ij].

    A_ij has the unit of x_i / (x_j s); ``rel |lambda| |v_i| / |v_j|``, with ``v`` the mode's
    right eigenvector, has the same unit and perturbs the eigenvalue by about ``rel |lambda|``
    times the entry's participation, so round-off (eps |A| cond / h) stays far below the
    truncation error whatever the states' units.  Entries whose column state does not move in
    the mode (|v_j| ~ 0) get the step of the largest entry of their row.
    """
    av = np.abs(np.asarray(v))
    big = float(np.max(av))
    vj = np.where(av > 1e-9 * big, av, np.nan)
    H = rel * abs(lam) * av[:, None] / vj[None, :]
    H = np.where(np.isfinite(H) & (H > 0), H, np.nan)
    row = np.nanmax(np.where(np.isfinite(H), H, -np.inf), axis=1, keepdims=True)
    fallback = rel * max(abs(lam), 1e-300) * np.ones_like(A)
    H = np.where(np.isfinite(H), H, np.where(np.isfinite(row) & (row > 0), row, fallback))
    return H


def _scales(params):
    """Step scale for zero-valued parameters: 1 % of the largest magnitude of the same kind and first letter."""
    sc = {}
    for name, kind, value, _, _ in params:
        key = (kind, name[0])
        sc[key] = max(sc.get(key, 0.0), abs(value))
    return {k: (0.01 * v if v > 1e-150 else 1.0) for k, v in sc.items()}


def _resolve_mode(aircraft, cond, mode, axes):
    axes = axes or _axes_for(mode)
    if axes is None:
        raise ModelError(f"unknown mode '{mode}'; expected one of {', '.join(LON_MODES + LAT_MODES)}")
    if axes not in cond.axes_available:
        raise ModelError(f"condition '{cond.name}' has no {axes} data (it has: {', '.join(cond.axes_available)})")
    model = _model(aircraft, cond, axes)
    table = find_modes(model)
    m = table.get(mode)
    if m is None:
        have = ", ".join(x.name for x in table.modes)
        raise ModelError(f"condition '{cond.name}' has no '{mode}' mode (modes: {have})")
    return axes, model, m


@names_the_aircraft
def mode_sensitivities(aircraft: Aircraft, condition, mode: str = "phugoid", *, axes: str | None = None,
                       kinds=KINDS, check: bool = False, fd_rel_step: float = 1e-4) -> SensitivityTable:
    """Sensitivities of one mode's eigenvalue to the condition's parameters.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str or FlightCondition
    mode : str
        ``short_period``, ``phugoid``, ``dutch_roll``, ``roll`` or ``spiral``.
    axes : str, optional
        Inferred from ``mode``.
    kinds : sequence of str
        Parameter kinds to include (module notes).
    check : bool
        Also compute each derivative by central finite differences of the
        eigenvalue (``fd_dlambda``).
    fd_rel_step : float
        Relative step of that check [-].

    Returns
    -------
    SensitivityTable
    """
    cond = _cond(aircraft, condition)
    axes, model, m = _resolve_mode(aircraft, cond, mode, axes)
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise ModelError(f"unknown kind '{bad[0]}'; expected one of {', '.join(KINDS)}")
    A0, lam0 = model.A, complex(m.eigenvalue)
    params = _parameters(aircraft, cond, axes, kinds)
    scales = _scales(params)
    rows = []
    for name, kind, value, unit, build in params:
        h = _step(value, scales[(kind, name[0])])
        dA = (build(value + h) - build(value - h)) / (2 * h)
        dl = complex(CS.eigenvalue_derivative(A0, dA, lam0))
        md = CS.modal_derivatives(lam0, dl)
        fd = None
        if check:
            hf = _step(value, scales[(kind, name[0])], fd_rel_step)
            fd = complex(_nearest(build(value + hf), lam0) - _nearest(build(value - hf), lam0)) / (2 * hf)
        rows.append(_row(name, kind, value, unit, dl, md, fd))
    if "matrix" in kinds:
        S = CS.entry_sensitivity(A0, lam0)
        st = model.states
        if check:
            vals, vecs = np.linalg.eig(A0)
            H = _entry_steps(A0, lam0, vecs[:, int(np.argmin(np.abs(vals - lam0)))], fd_rel_step)
        for i in range(S.shape[0]):
            for j in range(S.shape[1]):
                dl = complex(S[i, j])
                md = CS.modal_derivatives(lam0, dl)
                fd = None
                if check:
                    hf = float(H[i, j])
                    E = np.zeros_like(A0)
                    E[i, j] = hf
                    fd = complex(_nearest(A0 + E, lam0) - _nearest(A0 - E, lam0)) / (2 * hf)
                rows.append(_row(f"A[{st[i]},{st[j]}]", "matrix", float(A0[i, j]), "SI", dl, md, fd))
    return SensitivityTable(name=f"{aircraft.name}/{cond.name}", axes=axes, mode=m, sensitivities=tuple(rows))


def _row(name, kind, value, unit, dl, md, fd):
    def f(x):
        x = float(x)
        return x if math.isfinite(x) else None
    return Sensitivity(parameter=name, kind=kind, value=value, unit=unit, dlambda=dl, dwn=f(md["dwn"]),
                       dzeta=f(md["dzeta"]), dtau=f(md["dtau"]), fd_dlambda=fd)


def _nearest(A, lam):
    vals = np.linalg.eigvals(A)
    return complex(vals[int(np.argmin(np.abs(vals - lam)))])


@names_the_aircraft
def finite_difference(aircraft: Aircraft, condition, mode: str, parameter: str, *, kind: str | None = None,
                      rel_step: float = 1e-4) -> complex:
    """d lambda/d p of ``mode`` by central differences of the eigenvalue [1/s per unit p].

    The independent check of :func:`mode_sensitivities` (the eigenvalue of
    the perturbed model nearest the nominal one is tracked).
    """
    cond = _cond(aircraft, condition)
    axes, model, m = _resolve_mode(aircraft, cond, mode, None)
    kinds = (kind,) if kind else KINDS
    params = _parameters(aircraft, cond, axes, kinds)
    scales = _scales(params)
    for name, k, value, _, build in params:
        if name == parameter:
            h = rel_step * (abs(value) if value != 0 else scales[(k, name[0])])
            lam0 = complex(m.eigenvalue)
            return (_nearest(build(value + h), lam0) - _nearest(build(value - h), lam0)) / (2 * h)
    raise ModelError(f"unknown parameter '{parameter}' for this condition")
