"""Flight-envelope sweeps: the modes over a grid of Mach and altitude.

:func:`sweep` builds the linear models of an aircraft at every point of a
grid of Mach number, altitude and, optionally, weight and c.g. position, in
one vectorised pass per chunk of points, and names the modes of each point
with the rules of :func:`phugoid.linear.modes.find_modes`.

Where the nondimensional derivatives come from
-----------------------------------------------
``method="interpolate"``
    The aircraft's conditions tabulate the derivatives on a full grid of
    Mach numbers and altitudes (e.g. the XV-5A: M 0.6 and 0.8 at sea level
    and 20,000 ft; one altitude with several Mach numbers also counts).
    Every derivative, the trim drag coefficient, the zero-lift angle of
    attack, mass, g and the inertias are interpolated bilinearly in Mach and
    altitude.  Outside the tabulated range they are held at the nearest
    edge (``extrapolate="hold"``, the default) or extended linearly
    (``extrapolate="linear"``); such points are flagged in
    :attr:`SweepResult.extrapolated`.
``method="hold"``
    The derivatives of one condition are held fixed over the whole grid
    (the usual "frozen derivatives" sweep); every point other than the
    condition itself is flagged as extrapolated.
``method="auto"``
    ``"hold"`` when ``condition`` is given, else ``"interpolate"`` when the
    conditions form a grid, else an error asking for a condition.

At each point
-------------
Level flight is assumed (gamma = 0): speed from Mach and the aircraft's
standard atmosphere, C_L1 = W/(qbar S), trim angle of attack
alpha0 = alpha_0L + C_L1/C_L_alpha (alpha_0L = alpha0 - C_L1/C_L_alpha of the
tabulated conditions, interpolated), body-axis inertias rotated to stability
axes through alpha0, thrust equal to drag (C_Tx1 = C_D1, the trim drag
coefficient interpolated or held as tabulated).  A weight grid changes the
mass and C_L1 (inertias are held); a c.g. shift ``dxcg`` (fraction of the
MAC, positive aft) changes only C_m_alpha, by C_L_alpha dxcg (the tail arms
in C_m_q and C_m_alphadot are held).  The nonlinear trim of issue 5 is not
used.

Results are :class:`SweepResult` objects; nothing here prints.  A
progress callback ``progress(done, total)`` is called after every chunk of
points; :class:`StderrProgress` draws a bar on stderr for sweeps that take
more than a second.
"""
from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.core import derivatives as CD
from phugoid.core import eigen as E
from phugoid.core import envelope as CE
from phugoid.core import linear as CLin
from phugoid.core import modal
from phugoid.core.atmosphere import atmosphere
from phugoid.errors import DataError, ModelError
from phugoid.linear.model import LinearModel
from phugoid.units import FT, LBF
from phugoid.errors import TrimError
from phugoid.nonlinear.linearize import linearize_batch
from phugoid.nonlinear.model import nonlinear_model
from phugoid.nonlinear.trim import trim_batch
from phugoid.linear.modes import find_modes
from phugoid.qualities.mil_f_8785c import evaluate_modes
from phugoid.qualities.mil_f_8785c import MODES
from phugoid.io.tables import render
from phugoid.io.aircraft_toml import load_aircraft

__all__ = ["sweep", "SweepResult", "ModeGrid", "TableData", "StderrProgress", "table_data",
           "METHODS", "MODE_AXIS"]

METHODS = ("auto", "interpolate", "hold")
LON_STATES = ("u", "w", "q", "theta")
LAT_STATES = ("v", "p", "r", "phi")
_UNITS = {"u": "m/s", "w": "m/s", "q": "rad/s", "theta": "rad", "v": "m/s", "p": "rad/s",
          "r": "rad/s", "phi": "rad"}

#: Axis of each named mode.
MODE_AXIS = {"short_period": "longitudinal", "phugoid": "longitudinal",
             "dutch_roll": "lateral", "roll": "lateral", "spiral": "lateral",
             "roll_spiral": "lateral"}
_MODE_CODE = {"short_period": modal.SHORT_PERIOD, "phugoid": modal.PHUGOID,
              "dutch_roll": modal.DUTCH_ROLL, "roll": modal.ROLL, "spiral": modal.SPIRAL,
              "roll_spiral": modal.ROLL_SPIRAL}
_APERIODIC = (modal.APERIODIC_PH, modal.APERIODIC_SP, modal.APERIODIC_BOTH, modal.APERIODIC_DR,
              modal.APERIODIC)

# values tabulated besides the nondimensional derivatives
_EXTRA = ("_CD", "_Cm", "_CmT", "_alpha0", "_alpha_zl", "_mass", "_g", "_Ix", "_Iy", "_Iz", "_Ixz")


# ---------------------------------------------------------------------------
# progress
# ---------------------------------------------------------------------------
class StderrProgress:
    """A progress callback drawing a one-line bar on stderr once a sweep has run 1 s.

    Parameters
    ----------
    label : str
        Text in front of the bar.
    min_seconds : float
        Nothing is drawn before this much time has passed [s].
    stream : file, optional
        Where to draw (default ``sys.stderr``).

    Notes
    -----
    Call it as ``progress(done, total)``; :func:`sweep` calls it with
    ``done = 0`` before the first chunk and after every chunk.  The bar ends
    with a newline when ``done == total``, and only if it was drawn.
    """

    def __init__(self, label: str = "sweep", *, min_seconds: float = 1.0, stream=None, width: int = 30):
        self.label = label
        self.min_seconds = float(min_seconds)
        self.stream = stream
        self.width = int(width)
        self._t0 = None
        self.shown = False

    def __call__(self, done: int, total: int) -> None:
        now = time.perf_counter()
        if self._t0 is None or done == 0:
            self._t0 = now
            if done == 0:
                return
        elapsed = now - self._t0
        if not self.shown and elapsed < self.min_seconds:
            return
        stream = self.stream if self.stream is not None else sys.stderr
        frac = 1.0 if total <= 0 else min(1.0, done / total)
        n = int(round(frac * self.width))
        stream.write(f"\r{self.label} [{'#' * n}{'.' * (self.width - n)}] {100 * frac:3.0f}% "
                     f"{done}/{total} points, {elapsed:.1f} s")
        self.shown = True
        if done >= total:
            stream.write("\n")
        stream.flush()


# ---------------------------------------------------------------------------
# tabulated data
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class TableData:
    """The tabulated data a sweep draws on.

    Attributes
    ----------
    method : str
        ``"interpolate"`` or ``"hold"``.
    conditions : tuple of str
        Names of the conditions used, Mach-major in node order.
    mach_nodes : ndarray
        Tabulated Mach numbers [-].
    altitude_nodes : ndarray
        Tabulated altitudes [m].
    keys : tuple of str
        Nondimensional derivatives interpolated.
    values : mapping
        Key -> array (n_mach, n_altitude); the derivatives plus ``_CD``,
        ``_Cm``, ``_CmT`` (trim coefficients), ``_alpha0`` and ``_alpha_zl``
        [rad], ``_mass`` [kg], ``_g`` [m/s^2] and the body-axis ``_Ix``,
        ``_Iy``, ``_Iz``, ``_Ixz`` [kg m^2].
    axes : tuple of str
        Axes every condition has data for.
    notes : tuple of str
        What was filled in or assumed.
    """

    method: str
    conditions: tuple
    mach_nodes: np.ndarray
    altitude_nodes: np.ndarray
    keys: tuple
    values: dict
    axes: tuple
    notes: tuple = ()


def _group(values, rtol=1e-6):
    """Sorted distinct values (within rtol) and the node index of each input value."""
    vals = np.asarray(values, dtype=float)
    order = np.argsort(vals, kind="stable")
    nodes: list[float] = []
    index = np.empty(vals.size, dtype=int)
    for k in order:
        v = vals[k]
        if nodes and abs(v - nodes[-1]) <= rtol * max(1.0, abs(v)):
            index[k] = len(nodes) - 1
        else:
            nodes.append(v)
            index[k] = len(nodes) - 1
    return np.array(nodes), index


def _check_sweepable(aircraft: Aircraft, cond):
    src = aircraft.path or aircraft.name
    if cond.form != "nondimensional":
        raise ModelError(f"{src}: condition '{cond.name}' gives {cond.form} data; an envelope sweep needs "
                         f"nondimensional derivatives (form a), which scale with dynamic pressure")
    for k, what in (("mach", "Mach number"), ("altitude", "altitude")):
        if not math.isfinite(getattr(cond, k)):
            raise ModelError(f"{src}: condition '{cond.name}' has no {what}; a sweep needs both "
                             f"'mach' and 'altitude'")


def table_data(aircraft: Aircraft, *, method: str = "auto", condition: str | None = None,
               conditions=None) -> TableData:
    """Collect the tabulated derivatives a sweep interpolates or holds.

    Parameters
    ----------
    aircraft : Aircraft
    method : {"auto", "interpolate", "hold"}
        See the module docstring.
    condition : str, optional
        The condition to hold (``method="hold"``, or ``"auto"``).
    conditions : sequence of str, optional
        Conditions to interpolate between (default: all of them).

    Raises
    ------
    ModelError
        A condition without nondimensional data, Mach or altitude; conditions
        that do not form a Mach-altitude grid (``"interpolate"``); no
        condition to hold.
    """
    if method not in METHODS:
        raise DataError(f"unknown sweep method {method!r}; expected one of {', '.join(METHODS)}")
    src = aircraft.path or aircraft.name
    if method == "auto":
        method = "hold" if condition is not None else "interpolate"
        auto = condition is None
    else:
        auto = False
    if method == "hold":
        if condition is None:
            if len(aircraft.conditions) != 1:
                raise ModelError(f"{src}: method 'hold' needs the condition whose derivatives are held "
                                 f"(one of {', '.join(aircraft.condition_names)})")
            condition = aircraft.conditions[0].name
        conds = [aircraft.condition(condition)]
    else:
        names = list(conditions) if conditions is not None else list(aircraft.condition_names)
        conds = [aircraft.condition(n) for n in names]
    for c in conds:
        _check_sweepable(aircraft, c)
    mach_nodes, im = _group([c.mach for c in conds])
    alt_nodes, ih = _group([c.altitude for c in conds])
    grid = {}
    for c, i, j in zip(conds, im, ih):
        if (i, j) in grid:
            raise ModelError(f"{src}: conditions '{grid[(i, j)].name}' and '{c.name}' are both at "
                             f"M {c.mach:g}, {c.altitude:g} m; cannot interpolate between them")
        grid[(i, j)] = c
    if len(grid) != mach_nodes.size * alt_nodes.size:
        have = ", ".join(f"{c.name} (M {c.mach:g}, {c.altitude / FT:.0f} ft)" for c in conds)
        hint = (" (method 'auto': give condition=... to hold one condition's derivatives)" if auto else "")
        raise ModelError(f"{src}: the conditions do not form a Mach-altitude grid, so the derivatives "
                         f"cannot be interpolated: {have}{hint}")
    axes = tuple(a for a in ("longitudinal", "lateral") if all(a in c.axes_available for c in conds))
    if not axes:
        raise ModelError(f"{src}: the conditions have no axis in common")
    keys = sorted(set().union(*(c.derivatives for c in conds)))
    notes = []
    shape = (mach_nodes.size, alt_nodes.size)
    values = {k: np.zeros(shape) for k in list(keys) + list(_EXTRA)}
    for (i, j), c in grid.items():
        for k in keys:
            if k in c.derivatives:
                values[k][i, j] = c.derivatives[k]
            else:
                notes.append(f"{c.name}: {k} not tabulated, taken as 0")
        co = c.coefficients
        values["_CD"][i, j] = co.get("CD", float("nan"))
        values["_Cm"][i, j] = co.get("Cm", 0.0)
        values["_CmT"][i, j] = co.get("CmT", 0.0)
        values["_alpha0"][i, j] = c.alpha0
        cla = c.derivatives.get("CL_alpha")
        values["_alpha_zl"][i, j] = c.alpha0 - co.get("CL", 0.0) / cla if cla else c.alpha0
        values["_mass"][i, j] = c.mass
        values["_g"][i, j] = c.g
        Ix, Iy, Iz, Ixz = c.body_inertias()
        values["_Ix"][i, j], values["_Iy"][i, j], values["_Iz"][i, j], values["_Ixz"][i, j] = Ix, Iy, Iz, Ixz
        if abs(c.gamma0) > 0:
            notes.append(f"{c.name}: tabulated at gamma = {math.degrees(c.gamma0):.3g} deg; the sweep "
                         f"assumes level flight")
    if "longitudinal" in axes and not np.all(np.isfinite(values["_CD"])):
        raise ModelError(f"{src}: a condition has no trim drag coefficient CD")
    order = sorted(grid, key=lambda ij: ij)
    return TableData(method=method, conditions=tuple(grid[ij].name for ij in order),
                     mach_nodes=mach_nodes, altitude_nodes=alt_nodes, keys=tuple(keys),
                     values=values, axes=axes, notes=tuple(notes))


# ---------------------------------------------------------------------------
# results
# ---------------------------------------------------------------------------
def _nan_complex(shape):
    return np.full(shape, complex(np.nan, np.nan))


@dataclass(frozen=True)
class ModeGrid:
    """One named mode over a sweep grid.

    Attributes
    ----------
    name : str
        ``short_period``, ``phugoid``, ``dutch_roll``, ``roll``, ``spiral``
        or ``roll_spiral``.
    axis : str
        ``"longitudinal"`` or ``"lateral"``.
    eigenvalue : ndarray of complex
        The root (positive imaginary part for a pair) at each grid point
        [1/s]; ``nan`` where the mode does not exist (e.g. a phugoid split
        into real roots).

    Notes
    -----
    Metrics as :mod:`phugoid.core.eigen` (XV-5A report Tables 3.7-3.13):
    ``wn`` and ``zeta`` are ``nan`` for a real root, ``tau_s`` for a pair.
    """

    name: str
    axis: str
    eigenvalue: np.ndarray

    @property
    def present(self) -> np.ndarray:
        return np.isfinite(self.eigenvalue.real)

    @property
    def oscillatory(self) -> np.ndarray:
        return self.present & (self.eigenvalue.imag != 0)

    def _osc(self, x):
        return np.where(self.oscillatory, x, np.nan)

    @property
    def wn(self) -> np.ndarray:
        """Natural frequency [rad/s] (nan for a real root)."""
        return self._osc(E.natural_frequency(self.eigenvalue))

    @property
    def zeta(self) -> np.ndarray:
        """Damping ratio [-] (nan for a real root)."""
        return self._osc(E.damping_ratio(self.eigenvalue))

    @property
    def period_s(self) -> np.ndarray:
        return self._osc(E.period(self.eigenvalue))

    @property
    def t_half_s(self) -> np.ndarray:
        return E.time_to_half(self.eigenvalue)

    @property
    def t_double_s(self) -> np.ndarray:
        return E.time_to_double(self.eigenvalue)

    @property
    def inv_cycles_to_half(self) -> np.ndarray:
        with np.errstate(divide="ignore", invalid="ignore"):
            return self._osc(1.0 / E.cycles_to_half(self.eigenvalue))

    @property
    def tau_s(self) -> np.ndarray:
        """Time constant -1/lambda of a real root [s] (nan for a pair)."""
        return np.where(self.present & ~self.oscillatory, E.time_constant(self.eigenvalue.real + 0j), np.nan)


@dataclass(frozen=True)
class SweepResult:
    """Modes of an aircraft over a grid of Mach, altitude, weight and c.g.

    Every grid array has the shape ``(len(mach), len(altitude), len(weight),
    len(dxcg))``.

    Attributes
    ----------
    aircraft : str
        Aircraft name.
    mach : ndarray
        Mach numbers [-].
    altitude : ndarray
        Altitudes [m].
    weight : ndarray
        Weights [N]; ``nan`` means "as tabulated" (interpolated or held).
    dxcg : ndarray
        c.g. shifts from the tabulated position [fraction of MAC, positive aft].
    V, qbar, rho, CL1, alpha0, mass, n_alpha : ndarray
        True airspeed [m/s], dynamic pressure [Pa], density [kg/m^3], trim
        lift coefficient [-], trim angle of attack [rad], mass [kg] and load
        factor per angle of attack qbar S C_L_alpha / W [g/rad] at each point.
    extrapolated : ndarray of bool
        Points outside the tabulated Mach-altitude range (derivatives held at
        the edge or extended; with ``method="hold"``: every point other than
        the held condition).
    axes : tuple of str
    A : dict
        Axis -> state matrices, shape grid + (4, 4): (u, w, q, theta)
        stability axes [SI] and (v, p, r, phi).
    roots, codes : dict
        Axis -> eigenvalues (grid + (4,)) [1/s] and their mode codes
        (:data:`phugoid.core.modal.CODE_NAMES`).
    data : TableData
        What the derivatives came from.
    extrapolate : str
        ``"hold"`` or ``"linear"``.
    aircraft_class, category : str or None
        From the aircraft file.
    units : str
        The aircraft file's unit system (for display).
    notes : tuple of str
        Assumptions of the sweep, for reports.
    """

    aircraft: str
    mach: np.ndarray
    altitude: np.ndarray
    weight: np.ndarray
    dxcg: np.ndarray
    V: np.ndarray
    qbar: np.ndarray
    rho: np.ndarray
    CL1: np.ndarray
    alpha0: np.ndarray
    mass: np.ndarray
    n_alpha: np.ndarray
    extrapolated: np.ndarray
    axes: tuple
    A: dict
    roots: dict
    codes: dict
    data: TableData
    extrapolate: str = "hold"
    aircraft_class: str | None = None
    category: str | None = None
    units: str = "SI"
    title: str = ""
    notes: tuple = ()
    elapsed_s: float = float("nan")
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    @property
    def shape(self) -> tuple:
        return (self.mach.size, self.altitude.size, self.weight.size, self.dxcg.size)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    @property
    def method(self) -> str:
        return self.data.method

    # -- modes ------------------------------------------------------------
    def mode(self, name: str) -> ModeGrid:
        """The named mode over the grid (``nan`` where it does not exist)."""
        if name not in MODE_AXIS:
            raise ModelError(f"unknown mode '{name}'; expected one of {', '.join(MODE_AXIS)}")
        axis = MODE_AXIS[name]
        if axis not in self.roots:
            raise ModelError(f"the sweep has no {axis} axis (axes: {', '.join(self.axes)})")
        key = ("mode", name)
        if key not in self._cache:
            lam, code = self.roots[axis], self.codes[axis]
            hit = (code == _MODE_CODE[name]) & (lam.imag >= 0)
            j = np.argmax(hit, axis=-1)
            val = np.take_along_axis(lam, j[..., None], axis=-1)[..., 0]
            self._cache[key] = ModeGrid(name, axis, np.where(hit.any(axis=-1), val, complex(np.nan, np.nan)))
        return self._cache[key]

    def aperiodic(self, axis: str = "longitudinal") -> np.ndarray:
        """Real roots named ``aperiodic`` (grid + (4,)), ``nan`` elsewhere [1/s]."""
        lam, code = self.roots[axis], self.codes[axis]
        return np.where(np.isin(code, _APERIODIC), lam.real, np.nan)

    def names(self, axis: str = "longitudinal") -> np.ndarray:
        """Mode name of each root, as :func:`phugoid.linear.modes.find_modes` names it (grid + (4,))."""
        lut = np.array([modal.CODE_NAMES.get(i, "?") for i in range(max(modal.CODE_NAMES) + 1)], dtype=object)
        return lut[self.codes[axis]]

    # -- one point --------------------------------------------------------
    def _index(self, i, j, k=0, l=0):
        return (int(i), int(j), int(k), int(l))

    def point_label(self, i, j, k=0, l=0) -> str:
        idx = self._index(i, j, k, l)
        h = self.altitude[idx[1]]
        alt = f"{h / FT:,.0f} ft" if self.units == "imperial" else f"{h:,.0f} m"
        s = f"M {self.mach[idx[0]]:.3g}, {alt}"
        if self.weight.size > 1 or np.isfinite(self.weight[idx[2]]):
            w = self.mass[idx] * self.data.values["_g"].flat[0]
            s += f", W {w / LBF:,.0f} lbf" if self.units == "imperial" else f", W {w:,.0f} N"
        if self.dxcg.size > 1 or self.dxcg[idx[3]] != 0:
            s += f", dxcg {self.dxcg[idx[3]]:+.3g} MAC"
        return s

    def model(self, axis: str, i, j, k=0, l=0) -> LinearModel:
        """The linear model at one grid point (stability axes, SI)."""
        if axis not in self.A:
            raise ModelError(f"the sweep has no {axis} axis (axes: {', '.join(self.axes)})")
        idx = self._index(i, j, k, l)
        states = LON_STATES if axis == "longitudinal" else LAT_STATES
        return LinearModel(self.A[axis][idx], np.zeros((4, 0)), states, tuple(_UNITS[s] for s in states),
                           axes=axis, form="stability" if axis == "longitudinal" else "v",
                           V0=float(self.V[idx]), g=float(self.data.values["_g"].flat[0]),
                           name=f"{self.aircraft}/{self.point_label(*idx)}", rho=float(self.rho[idx]))

    def mode_table(self, axis: str, i, j, k=0, l=0):
        """:func:`phugoid.linear.modes.find_modes` of one grid point (a :class:`~phugoid.linear.modes.ModeTable`)."""

        return find_modes(self.model(axis, i, j, k, l))

    def qualities(self, i, j, k=0, l=0, *, aircraft_class=None, category=None, cap_form: str = "8785C"):
        """MIL-F-8785C verdicts at one grid point (:class:`~phugoid.qualities.QualityReport`)."""

        cls = aircraft_class or self.aircraft_class
        cat = category or self.category
        if cls is None or cat is None:
            raise DataError("flying qualities need an aircraft class and a category (aircraft file or "
                            "arguments aircraft_class=..., category=...)")
        tables = [self.mode_table(ax, i, j, k, l) for ax in self.axes]
        na = self.n_alpha[self._index(i, j, k, l)] if "longitudinal" in self.axes else None
        na = float(na) if na is not None and np.isfinite(na) and na > 0 else None
        return evaluate_modes(*tables, aircraft_class=cls, category=cat, n_alpha=na, cap_form=cap_form)

    def levels(self, mode: str, *, aircraft_class=None, category=None, weight_index: int = 0,
               dxcg_index: int = 0, cap_form: str = "8785C") -> np.ndarray:
        """Overall MIL-F-8785C Level of a mode at each (Mach, altitude) point, shape (nM, nH).

        0 where the mode was not graded (e.g. no data for its axis).
        """

        qmode = "roll_mode" if mode == "roll" else mode
        if qmode not in MODES:
            raise ModelError(f"unknown mode '{mode}'; expected one of {', '.join(MODES)}")
        out = np.zeros((self.mach.size, self.altitude.size), dtype=int)
        for i in range(self.mach.size):
            for j in range(self.altitude.size):
                rep = self.qualities(i, j, weight_index, dxcg_index, aircraft_class=aircraft_class,
                                     category=category, cap_form=cap_form)
                lv = rep.level(qmode)
                out[i, j] = 0 if lv is None else lv
        return out

    # -- tables -----------------------------------------------------------
    def table_rows(self, axis: str = "longitudinal", *, weight_index: int = 0, dxcg_index: int = 0):
        """Rows laid out like XV-5A Table 3.7 (one row per root or pair).

        Returns
        -------
        header : list of str
        rows : list of list of str
            M, altitude, roots, omega_n [rad/s], zeta, T_1/2 or T_2 [s]
            (T_2 negative, as the report prints it), P [s], 1/C_1/2, then
            for the lateral axis phi/v_e [deg/(ft/s)], then the mode name;
            M and altitude only on the first row of each point; an
            extrapolated point has ``*`` after its Mach number.
        """
        alt_unit = "ft" if self.units == "imperial" else "m"
        header = ["M", f"Altitude [{alt_unit}]", "Roots of characteristic equation [1/s]", "ωn [rad/s]",
                  "ζ", "T1/2 or T2 [s]", "P [s]", "1/C1/2"]
        if axis == "lateral":
            header.append("φ/v_e [deg/(ft/s)]")
        header.append("mode")
        rows = []
        for j in range(self.altitude.size):
            for i in range(self.mach.size):
                idx = (i, j, weight_index, dxcg_index)
                tab = self.mode_table(axis, *idx)
                h = self.altitude[j] / FT if self.units == "imperial" else self.altitude[j]
                first = True
                for m in tab.modes:
                    lam = complex(m.eigenvalues[0])
                    root = f"{lam.real:+.4g} ± j{abs(lam.imag):.4g}" if m.oscillatory else f"{lam.real:+.4g}"
                    th = m.t_half_s if m.t_half_s is not None else (
                        -m.t_double_s if m.t_double_s is not None else None)
                    row = [(f"{self.mach[i]:.3g}" + ("*" if self.extrapolated[idx] else "")) if first else "",
                           (("S.L." if h == 0 else f"{h:,.0f}") if first else ""), root,
                           _f(m.wn, "{:.4g}"), _f(m.zeta, "{:.3f}"), _f(th, "{:.4g}"), _f(m.period_s, "{:.4g}"),
                           _f(m.inv_cycles_to_half, "{:.3f}")]
                    if axis == "lateral":
                        row.append(_f(m.roll_slip_ratio_deg_per_ftps, "{:.3g}") if m.name == "dutch_roll" else "")
                    row.append(m.name.replace("_", " "))
                    rows.append(row)
                    first = False
        return header, rows

    def table_text(self, axis: str = "longitudinal", **kw) -> str:
        """Plain-text table like XV-5A Table 3.7 (see :meth:`table_rows`)."""

        header, rows = self.table_rows(axis, **kw)
        title = f"{self.aircraft}: {axis} modes over the envelope ({self.describe()})"
        return render(header, rows, title) + "\n  T2 (time to double) negative, as in XV-5A Table 3.7" + (
            "; * derivatives extrapolated (see notes)" if np.any(self.extrapolated) else "")

    def describe(self) -> str:
        """One line: where the derivatives come from."""
        d = self.data
        if d.method == "hold":
            return f"derivatives of condition '{d.conditions[0]}' held fixed"
        return (f"derivatives interpolated in Mach and altitude between {len(d.conditions)} tabulated "
                f"conditions, {'held at the nearest edge' if self.extrapolate == 'hold' else 'extended linearly'}"
                f" outside them")

    def to_dict(self) -> dict:
        """JSON-ready summary: grid, flags and each mode's omega_n, zeta, time constants."""
        def lst(x):
            return np.where(np.isfinite(x), x, np.nan).tolist()
        d = {"aircraft": self.aircraft, "method": self.method, "extrapolate": self.extrapolate,
             "mach": self.mach.tolist(), "altitude_m": self.altitude.tolist(),
             "weight_N": lst(self.weight), "dxcg": self.dxcg.tolist(), "shape": list(self.shape),
             "extrapolated": self.extrapolated.tolist(), "notes": list(self.notes), "modes": {}}
        for name, axis in MODE_AXIS.items():
            if axis not in self.roots:
                continue
            m = self.mode(name)
            if not np.any(m.present):
                continue
            d["modes"][name] = {"wn_radps": lst(m.wn), "zeta": lst(m.zeta), "tau_s": lst(m.tau_s),
                                "t_double_s": lst(m.t_double_s)}
        return d

    def to_dataframe(self):
        """Long-format pandas DataFrame: one row per grid point and named mode (needs pandas).

        Columns: mach, altitude_m, weight_N, dxcg, extrapolated, mode, wn_radps,
        zeta, tau_s, t_half_s, t_double_s.
        """
        try:
            import pandas as pd
        except ImportError as exc:
            raise ModelError("to_dataframe needs pandas: pip install pandas") from exc
        grid = np.meshgrid(self.mach, self.altitude, self.weight, self.dxcg, indexing="ij")
        frames = []
        for name, axis in MODE_AXIS.items():
            if axis not in self.roots:
                continue
            m = self.mode(name)
            if not np.any(m.present):
                continue
            frames.append(pd.DataFrame({
                "mach": grid[0].ravel(), "altitude_m": grid[1].ravel(), "weight_N": grid[2].ravel(),
                "dxcg": grid[3].ravel(), "extrapolated": self.extrapolated.ravel(), "mode": name,
                "wn_radps": m.wn.ravel(), "zeta": m.zeta.ravel(), "tau_s": m.tau_s.ravel(),
                "t_half_s": m.t_half_s.ravel(), "t_double_s": m.t_double_s.ravel()}))
        return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()

    def __repr__(self) -> str:
        return (f"SweepResult({self.aircraft!r}, {self.mach.size} Mach x {self.altitude.size} altitudes x "
                f"{self.weight.size} weights x {self.dxcg.size} c.g., axes {', '.join(self.axes)}; "
                f"{self.describe()})")


def _f(x, spec):
    if x is None:
        return "-"
    x = float(x)
    return spec.format(x) if math.isfinite(x) else "-"


# ---------------------------------------------------------------------------
# the sweep
# ---------------------------------------------------------------------------
def _as_1d(name, x, *, positive=False, allow_none=False):
    if x is None:
        if allow_none:
            return None
        raise DataError(f"'{name}' is required")
    a = np.atleast_1d(np.asarray(x, dtype=float))
    if a.ndim != 1 or a.size == 0:
        raise DataError(f"'{name}' must be a number or a 1-D sequence of numbers")
    if not np.all(np.isfinite(a)):
        raise DataError(f"'{name}' must be finite")
    if positive and np.any(a <= 0):
        raise DataError(f"'{name}' must be positive")
    return a


#: Nondimensional derivatives that enter each axis' state matrix.
USED_KEYS = {
    "longitudinal": ("CD_u", "CTx_u", "CD_alpha", "CD_q", "CL_u", "CL_alpha", "CL_q", "CL_alphadot", "Cm_u",
                     "CmT_u", "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot"),
    "lateral": ("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r"),
}
BUILDERS = ("closed", "linear")


def sweep(aircraft, *, mach, altitude, weight=None, dxcg=None, axes=None, method: str = "auto",
          condition: str | None = None, conditions=None, extrapolate: str = "hold",
          backend: str = "auto", builder: str = "closed", progress=None, chunk: int = 4096,
          trim: bool = False) -> SweepResult:
    """Modes of an aircraft over a grid of Mach number and altitude.

    Parameters
    ----------
    aircraft : Aircraft or str
        The aircraft (or a built-in name or file path).
    mach : array_like, shape (nM,)
        Mach numbers [-].
    altitude : array_like, shape (nH,)
        Geometric altitudes [m].
    weight : array_like, shape (nW,), optional
        Weights [N]; default: as tabulated.
    dxcg : array_like, shape (nX,), optional
        c.g. shifts from the tabulated position [fraction of MAC, positive
        aft]; C_m_alpha changes by C_L_alpha dxcg.
    axes : sequence of str, optional
        ``"longitudinal"`` and/or ``"lateral"``; default every axis the data has.
    method : {"auto", "interpolate", "hold"}
        Where the derivatives come from (module docstring).
    condition : str, optional
        The condition held with ``method="hold"``.
    conditions : sequence of str, optional
        The conditions interpolated (default all).
    extrapolate : {"hold", "linear"}
        Outside the tabulated Mach-altitude range.
    backend : {"auto", "numba", "numpy"}
        Eigenvalue and naming backend (:func:`phugoid.core.modal.modes4`).
    builder : {"closed", "linear"}
        State matrices from :func:`phugoid.core.envelope.level_longitudinal_matrices`
        (closed-form elimination of the mass matrix, the default) or from
        :func:`phugoid.core.linear.longitudinal_matrices` (general solve);
        the same equations, equal to rounding.
    progress : callable, optional
        ``progress(done, total)`` [points], called before the first and
        after every chunk, e.g. :class:`StderrProgress`.
    chunk : int
        Points per vectorised pass (bounds memory).
    trim : bool
        Trim the nonlinear model (:func:`phugoid.nonlinear.model.nonlinear_model`,
        built from ``condition``) in level flight at every point with
        :func:`phugoid.nonlinear.trim.trim_batch` and take the longitudinal matrices from
        :func:`phugoid.nonlinear.linearize.linearize_batch` (central differences, hybrid
        states, transformed exactly to (u, w, q, theta)), instead of the
        derivative build-up with C_L1 = W/(qbar S).  Needs ``method="hold"``
        (one condition defines the model); weight and c.g. grids are refused.
        A point that does not trim raises :class:`~phugoid.errors.TrimError`.

    Returns
    -------
    SweepResult

    Notes
    -----
    Dimensional derivatives from :func:`phugoid.core.derivatives.longitudinal`
    and :func:`~phugoid.core.derivatives.lateral` (Roskam Part I Tables 5.1
    and 5.3), state matrices from Etkin & Reid eqs. 4.9,18 and 4.9,19 (see
    ``builder``), all broadcast over the chunk; eigenvalues and mode names by
    :func:`phugoid.core.modal.modes4`, which follows
    :func:`phugoid.linear.modes.find_modes`.  Level flight, C_L1 = W/(qbar S); see
    the module docstring for what is held.
    """
    t_start = time.perf_counter()
    if not isinstance(aircraft, Aircraft):

        aircraft = load_aircraft(aircraft)
    if extrapolate not in ("hold", "linear"):
        raise DataError(f"extrapolate must be 'hold' or 'linear', got {extrapolate!r}")
    if builder not in BUILDERS:
        raise DataError(f"builder must be 'closed' or 'linear', got {builder!r}")
    M1 = _as_1d("mach", mach, positive=True)
    H1 = _as_1d("altitude", altitude)
    W1 = _as_1d("weight", weight, positive=True, allow_none=True)
    X1 = _as_1d("dxcg", dxcg, allow_none=True)
    data = table_data(aircraft, method=method, condition=condition, conditions=conditions)
    if axes is None:
        axes = data.axes
    else:
        axes = tuple(axes)
        for a in axes:
            if a not in ("longitudinal", "lateral"):
                raise DataError(f"unknown axis {a!r}; expected 'longitudinal' or 'lateral'")
            if a not in data.axes:
                raise ModelError(f"{aircraft.path or aircraft.name}: no {a} data in the conditions used "
                                 f"({', '.join(data.conditions)})")
    if int(chunk) < 1:
        raise DataError("chunk must be a positive number of points")
    atm = atmosphere(H1, model=aircraft.atmosphere)  # validates the altitude range
    Wg = W1 if W1 is not None else np.array([np.nan])
    Xg = X1 if X1 is not None else np.array([0.0])
    shape = (M1.size, H1.size, Wg.size, Xg.size)
    total = int(np.prod(shape))
    iM, iH, iW, iX = (a.ravel() for a in np.meshgrid(np.arange(M1.size), np.arange(H1.size),
                                                      np.arange(Wg.size), np.arange(Xg.size), indexing="ij"))
    # separable interpolation: along Mach once per distinct Mach, along altitude per chunk
    keys = [k for k in data.keys if any(k in USED_KEYS[ax] for ax in axes)]
    names = keys + list(_EXTRA)
    table = np.stack([data.values[k] for k in names])                      # (K, nm, nh)
    i_m, t_m, out_m = CE.axis_weights(data.mach_nodes, M1, extrapolate=extrapolate)
    i_m1 = np.minimum(i_m + 1, table.shape[1] - 1)
    T1 = (1 - t_m)[None, :, None] * table[:, i_m, :] + t_m[None, :, None] * table[:, i_m1, :]  # (K, nM, nh)
    j_h, s_h, out_h = CE.axis_weights(data.altitude_nodes, H1, extrapolate=extrapolate)
    j_h1 = np.minimum(j_h + 1, table.shape[2] - 1)
    col = {k: n for n, k in enumerate(names)}
    out = {k: np.empty(total) for k in ("V", "qbar", "rho", "CL1", "alpha0", "mass", "n_alpha")}
    out["extrapolated"] = (out_m[iM] | out_h[iH])
    A_out = {ax: np.empty((total, 4, 4)) for ax in axes}
    geo = aircraft.geometry
    a_h, rho_h = np.asarray(atm.a, dtype=float).reshape(-1), np.asarray(atm.rho, dtype=float).reshape(-1)
    if progress is not None:
        progress(0, total)
    step = int(chunk)
    for s0 in range(0, total, step):
        sl = slice(s0, min(total, s0 + step))
        im, ih = iM[sl], iH[sl]
        M = M1[im]
        V = M * a_h[ih]
        rho = rho_h[ih]
        q = 0.5 * rho * V * V
        sw = s_h[ih]
        vals = (1 - sw) * T1[:, im, j_h[ih]] + sw * T1[:, im, j_h1[ih]]        # (K, n)
        val = {k: vals[col[k]] for k in names}
        nd = {k: val[k] for k in keys}
        dx = Xg[iX[sl]]
        if np.any(dx != 0):
            if "CL_alpha" not in nd:
                raise ModelError("a c.g. shift needs C_L_alpha")
            nd["Cm_alpha"] = nd.get("Cm_alpha", 0.0) + nd["CL_alpha"] * dx
        g = val["_g"]
        Wp = Wg[iW[sl]]
        mass = np.where(np.isfinite(Wp), Wp / g, val["_mass"])
        CL1 = CE.level_flight_CL(mass * g, q, geo.S)
        if "CL_alpha" in nd:
            alpha0 = val["_alpha_zl"] + CL1 / nd["CL_alpha"]
            n_alpha = q * geo.S * nd["CL_alpha"] / (mass * g)
        else:
            alpha0 = val["_alpha0"]
            n_alpha = np.full(M.shape, np.nan)
        if "longitudinal" in axes:
            dd = CD.longitudinal(nd, qbar=q, S=geo.S, c=geo.c, V=V, CL1=CL1, CD1=val["_CD"],
                                 CTx1=val["_CD"], Cm1=val["_Cm"], CmT1=val["_CmT"])
            if builder == "closed":
                A_out["longitudinal"][sl] = CE.level_longitudinal_matrices(dd, mass=mass, Iy=val["_Iy"], U0=V, g=g)
            else:
                A_out["longitudinal"][sl] = CLin.longitudinal_matrices(dd, mass=mass, Iy=val["_Iy"], U0=V,
                                                                       W0=0.0, theta0=0.0, g=g)[0]
        if "lateral" in axes:
            Ix, Iz, Ixz = CE.rotate_inertia(val["_Ix"], val["_Iz"], val["_Ixz"], alpha0)
            dl = CD.lateral(nd, qbar=q, S=geo.S, b=geo.b, V=V)
            if builder == "closed":
                A_out["lateral"][sl] = CE.level_lateral_matrices(dl, mass=mass, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=V, g=g)
            else:
                A_out["lateral"][sl] = CLin.lateral_matrices(dl, mass=mass, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=V, W0=0.0,
                                                             theta0=0.0, g=g)[0][..., :4, :4]
        for k, v in (("V", V), ("qbar", q), ("rho", rho), ("CL1", CL1), ("alpha0", alpha0),
                     ("mass", mass), ("n_alpha", n_alpha)):
            out[k][sl] = v
        if progress is not None and sl.stop < total:
            progress(sl.stop, total)
    if trim:
        if data.method != "hold" or W1 is not None or X1 is not None:
            raise ModelError("trim=True trims the nonlinear model of one condition: use method='hold' with "
                             "condition=..., and no weight or c.g. grid")
        if "longitudinal" in axes:
            A_out["longitudinal"], out["alpha0"] = _trimmed_longitudinal(aircraft, data.conditions[0],
                                                                         out["V"], H1[iH])
    roots, codes = {}, {}
    for ax, A in A_out.items():
        lam, code = modal.modes4(A, out["V"], axis=ax, backend=backend)
        codes[ax] = code.reshape(shape + (4,))
        roots[ax] = lam.reshape(shape + (4,))
        A_out[ax] = A.reshape(shape + (4, 4))
    if progress is not None:
        progress(total, total)
    notes = [f"derivatives: {_describe(data, extrapolate)}",
             "level flight at every point: C_L1 = W/(qbar S), thrust = drag (C_Tx1 = C_D1), "
             "trim angle of attack alpha_0L + C_L1/C_L_alpha",
             f"speed from Mach and the {aircraft.atmosphere} standard atmosphere"]
    if W1 is not None:
        notes.append("weight varied: mass and C_L1 change, inertias held")
    if X1 is not None:
        notes.append("c.g. varied: C_m_alpha shifted by C_L_alpha dxcg; C_m_q and C_m_alphadot held")
    if trim:
        notes.append("longitudinal: nonlinear model trimmed in level flight at every point (trim_batch) and "
                     "linearised by central differences; lateral: derivative build-up at the derivative trim")
    notes += list(data.notes)
    return SweepResult(
        aircraft=aircraft.name, mach=M1, altitude=H1, weight=Wg, dxcg=Xg,
        **{k: v.reshape(shape) for k, v in out.items()},
        axes=tuple(axes), A=A_out, roots=roots, codes=codes, data=data, extrapolate=extrapolate,
        aircraft_class=aircraft.aircraft_class, category=aircraft.category, units=aircraft.units,
        title=aircraft.title, notes=tuple(notes), elapsed_s=time.perf_counter() - t_start)


def _trimmed_longitudinal(aircraft, condition, V, h):
    """(A (N, 4, 4) in (u, w, q, theta), alpha0 (N,)) from trimming the nonlinear model at each point."""

    nm = nonlinear_model(aircraft, condition)
    res = trim_batch(nm, V, h)
    bad = np.flatnonzero(~np.asarray(res["converged"], dtype=bool))
    if bad.size:
        i = int(bad[0])
        raise TrimError(f"{bad.size} of {V.size} sweep points did not trim (first: V {V[i]:.1f} m/s, "
                        f"h {h[i]:.0f} m, cost {float(res['cost'][i]):.3g} g^2)",
                        residual=float(res["cost"][i]), point={"V": float(V[i]), "h": float(h[i])})
    F, _ = linearize_batch(nm, res["x"], res["u"], form="hybrid", h=h)
    # hybrid (V, gamma, q, alpha) = T (u, w, q, theta): V = u, gamma = theta - w/V0, alpha = w/V0
    n = V.size
    T = np.zeros((n, 4, 4))
    T[:, 0, 0] = 1.0
    T[:, 1, 1], T[:, 1, 3] = -1.0 / V, 1.0
    T[:, 2, 2] = 1.0
    T[:, 3, 1] = 1.0 / V
    A = np.linalg.solve(T, F @ T)
    return A, np.asarray(res["alpha"], dtype=float)


def _describe(data: TableData, extrapolate: str) -> str:
    if data.method == "hold":
        return f"nondimensional derivatives of condition '{data.conditions[0]}' held fixed at every point"
    mach = ", ".join(f"{m:g}" for m in data.mach_nodes)
    alt = ", ".join(f"{h / FT:,.0f} ft" for h in data.altitude_nodes)
    edge = ("held at the nearest tabulated value" if extrapolate == "hold" else "extended linearly")
    return (f"interpolated bilinearly between conditions {', '.join(data.conditions)} "
            f"(Mach {mach}; altitude {alt}); outside that range {edge}")
