"""The result of an envelope sweep: the named modes over a grid of Mach, altitude, weight and c.g.

:class:`SweepResult` holds the state matrices, eigenvalues and mode codes of
every grid point (codes of :mod:`phugoid.core.modal`); :class:`ModeGrid` is one
named mode over the grid, with its metrics from :mod:`phugoid.core.eigen`.
One point can be taken back to a :class:`~phugoid.linear.model.LinearModel`,
its :func:`~phugoid.linear.modes.find_modes` table or its MIL-F-8785C
verdicts; the tables are laid out like GE (1964) Table 3.7 (the XV-5A report).  Nothing here
prints.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.core import eigen as E
from phugoid.core import modal
from phugoid.envelope.tabulated import TableData
from phugoid.errors import DataError, ModelError
from phugoid.io.tables import render, roll_slip_ratio
from phugoid.linear.model import LinearModel
from phugoid.linear.modes import find_modes
from phugoid.qualities import MODES, evaluate_modes
from phugoid.units import FT, LBF

__all__ = ["SweepResult", "ModeGrid", "MODE_AXIS"]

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
#: Largest grid for which :meth:`SweepResult.to_xarray` adds the MIL-F-8785C levels unasked (about 1 s at 1 ms a point).
LEVELS_AUTO_MAX = 1000
_LEVEL_MODE = {"short_period": "short_period", "phugoid": "phugoid", "dutch_roll": "dutch_roll",
               "roll": "roll_mode", "spiral": "spiral"}
_APERIODIC = (modal.APERIODIC_PH, modal.APERIODIC_SP, modal.APERIODIC_BOTH, modal.APERIODIC_DR,
              modal.APERIODIC)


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
    Metrics as :mod:`phugoid.core.eigen` (GE (1964) Tables 3.7-3.13):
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
    def table_rows(self, axis: str = "longitudinal", *, weight_index: int = 0, dxcg_index: int = 0,
                   units: str | None = None):
        """Rows laid out like GE (1964) Table 3.7 (one row per root or pair); altitude and phi/v_e in
        ``units`` ("SI" or "imperial", default the aircraft file's).

        Returns
        -------
        header : list of str
        rows : list of list of str
            M, altitude, roots, omega_n [rad/s], zeta, T_1/2 or T_2 [s]
            (T_2 negative, as the report prints it), P [s], 1/C_1/2, then
            for the lateral axis phi/v_e [deg/(ft/s) or deg/(m/s)], then the mode name;
            M and altitude only on the first row of each point; an
            extrapolated point has ``*`` after its Mach number.
        """
        units = units or self.units
        imperial = units == "imperial"
        alt_unit = "ft" if imperial else "m"
        header = ["M", f"Altitude [{alt_unit}]", "Roots of characteristic equation [1/s]", "omega_n [rad/s]",
                  "zeta", "T1/2 or T2 [s]", "P [s]", "1/C1/2"]
        if axis == "lateral":
            header.append(f"φ/v_e [deg/({alt_unit}/s)]")
        header.append("mode")
        rows = []
        for j in range(self.altitude.size):
            for i in range(self.mach.size):
                idx = (i, j, weight_index, dxcg_index)
                tab = self.mode_table(axis, *idx)
                h = self.altitude[j] / FT if imperial else self.altitude[j]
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
                        row.append(_f(roll_slip_ratio(m, units), "{:.3g}") if m.name == "dutch_roll" else "")
                    row.append(m.name.replace("_", " "))
                    rows.append(row)
                    first = False
        return header, rows

    def table_text(self, axis: str = "longitudinal", **kw) -> str:
        """Plain-text table like GE (1964) Table 3.7 (see :meth:`table_rows`)."""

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
        except ImportError:
            raise DataError("SweepResult.to_dataframe needs pandas: pip install 'phugoid[tables]'") from None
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

    def to_xarray(self, *, levels: bool | None = None, aircraft_class=None, category=None):
        """The sweep as an xarray ``Dataset`` (needs xarray, the ``tables`` extra).

        Parameters
        ----------
        levels : bool, optional
            Add the MIL-F-8785C Level of each named mode (:meth:`qualities` at every point, about
            1 ms a point).  Default: when the aircraft class and category are known and the grid has
            at most :data:`LEVELS_AUTO_MAX` points; ``True`` always (a DataError without class or
            category), ``False`` never.
        aircraft_class, category : str, optional
            Override the aircraft file's, for the Levels.

        Returns
        -------
        xarray.Dataset
            Dimensions ``mach`` [1] and ``altitude`` [m], then ``weight`` [N] and ``dxcg`` [fraction of
            MAC, positive aft] when the sweep has more than one of them (else each is a scalar
            coordinate: the weight only when given, ``nan`` meaning "as tabulated").  Data variables,
            each with ``units`` and ``long_name`` in its attrs: the point's ``V`` [m/s], ``qbar``
            [Pa], ``rho`` [kg/m^3], ``CL1`` [1], ``alpha0`` [rad], ``mass`` [kg], ``n_alpha`` [g/rad],
            ``extrapolated``; per named mode present somewhere in the grid (``short_period``,
            ``phugoid``, ``dutch_roll``, ``roll``, ``spiral``, ``roll_spiral``) ``<mode>_wn`` [rad/s],
            ``<mode>_zeta`` [1], ``<mode>_tau`` [s], ``<mode>_eigenvalue_real`` and
            ``<mode>_eigenvalue_imag`` [1/s] (:class:`ModeGrid`'s arrays, ``nan`` where the mode is
            absent or the metric undefined) and, with ``levels``, ``<mode>_level`` (1, 2, 3; 0 where
            not graded).  Dataset attrs: aircraft, method, extrapolate, aircraft_class, category, notes.

        Raises
        ------
        DataError
            xarray is not installed, or ``levels=True`` without an aircraft class and category.
        """
        try:
            import xarray as xr
        except ImportError:
            raise DataError("SweepResult.to_xarray needs xarray: pip install 'phugoid[tables]'") from None
        keep = (True, True, self.weight.size > 1, self.dxcg.size > 1)
        dims = tuple(d for d, k in zip(("mach", "altitude", "weight", "dxcg"), keep) if k)
        index = tuple(slice(None) if k else 0 for k in keep)

        def var(x, units, long_name, **attrs):
            return dims, np.asarray(x)[index], {"units": units, "long_name": long_name, **attrs}

        coords = {"mach": ("mach", self.mach, {"units": "1", "long_name": "Mach number"}),
                  "altitude": ("altitude", self.altitude, {"units": "m", "long_name": "geometric altitude"})}
        w_attrs = {"units": "N", "long_name": "weight (nan: as tabulated)"}
        x_attrs = {"units": "fraction of MAC", "long_name": "c.g. shift from the tabulated position, positive aft"}
        if keep[2]:
            coords["weight"] = ("weight", self.weight, w_attrs)
        elif np.isfinite(self.weight[0]):
            coords["weight"] = ((), self.weight[0], w_attrs)
        coords["dxcg"] = ("dxcg", self.dxcg, x_attrs) if keep[3] else ((), self.dxcg[0], x_attrs)
        data = {"V": var(self.V, "m/s", "true airspeed"), "qbar": var(self.qbar, "Pa", "dynamic pressure"),
                "rho": var(self.rho, "kg/m^3", "air density"), "CL1": var(self.CL1, "1", "trim lift coefficient"),
                "alpha0": var(self.alpha0, "rad", "trim angle of attack"), "mass": var(self.mass, "kg", "mass"),
                "n_alpha": var(self.n_alpha, "g/rad", "load factor per angle of attack"),
                "extrapolated": var(self.extrapolated, "1", "derivatives outside the tabulated range")}
        present = [n for n, ax in MODE_AXIS.items() if ax in self.roots and np.any(self.mode(n).present)]
        for name in present:
            m, label = self.mode(name), name.replace("_", " ")
            data[f"{name}_wn"] = var(m.wn, "rad/s", f"{label} natural frequency")
            data[f"{name}_zeta"] = var(m.zeta, "1", f"{label} damping ratio")
            data[f"{name}_tau"] = var(m.tau_s, "s", f"{label} time constant -1/lambda")
            data[f"{name}_eigenvalue_real"] = var(m.eigenvalue.real, "1/s", f"{label} eigenvalue, real part")
            data[f"{name}_eigenvalue_imag"] = var(m.eigenvalue.imag, "1/s", f"{label} eigenvalue, imaginary part")
        cls, cat = aircraft_class or self.aircraft_class, category or self.category
        attrs = {"aircraft": self.aircraft, "method": self.method, "extrapolate": self.extrapolate,
                 "aircraft_class": cls or "", "category": cat or "", "notes": "\n".join(self.notes)}
        if levels is None:
            levels = cls is not None and cat is not None and self.size <= LEVELS_AUTO_MAX
            if not levels:
                attrs["levels_note"] = ("MIL-F-8785C levels not computed: " + (
                    "no aircraft class or category" if cls is None or cat is None else
                    f"{self.size} points > {LEVELS_AUTO_MAX}") + " (to_xarray(levels=True) computes them)")
        if levels:
            graded = [n for n in present if n in _LEVEL_MODE]
            for name, lv in zip(graded, self._level_grids(graded, cls, cat)):
                data[f"{name}_level"] = var(lv, "1", f"MIL-F-8785C level of the {name.replace('_', ' ')} "
                                                     f"(0: not graded)", aircraft_class=cls, category=cat)
        return xr.Dataset(data, coords=coords, attrs=attrs)

    def _level_grids(self, names, cls, cat) -> list:
        """MIL-F-8785C Level of each named mode over the full grid (one :meth:`qualities` call a point)."""
        out = [np.zeros(self.shape, dtype=np.int8) for _ in names]
        for idx in np.ndindex(*self.shape):
            rep = self.qualities(*idx, aircraft_class=cls, category=cat)
            for grid, name in zip(out, names):
                lv = rep.level(_LEVEL_MODE[name])
                grid[idx] = 0 if lv is None else lv
        return out

    def __repr__(self) -> str:
        return (f"SweepResult({self.aircraft!r}, {self.mach.size} Mach x {self.altitude.size} altitudes x "
                f"{self.weight.size} weights x {self.dxcg.size} c.g., axes {', '.join(self.axes)}; "
                f"{self.describe()})")


def _f(x, spec):
    if x is None:
        return "-"
    x = float(x)
    return spec.format(x) if math.isfinite(x) else "-"
