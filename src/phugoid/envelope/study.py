"""Parameter studies: how the modes move with airspeed, altitude, mass, inertia and c.g.

>>> import phugoid
>>> from phugoid.envelope.study import parameter_study
>>> ac = phugoid.load_aircraft("boeing747")
>>> res = parameter_study(ac, "cruise_high", vary=("airspeed", [200.0, 265.48, 300.0]))
>>> len(res.points)
3

What is varied and what is held fixed (form-a, nondimensional data):

* every nondimensional stability and control derivative is held fixed (no
  Mach, Reynolds-number or aeroelastic effects), as are the geometry, the
  body-axis inertias (unless varied), the flight-path angle and C_m1 = C_mT1
  (the elevator re-trim is not modelled);
* ``airspeed`` (or ``mach``) at constant altitude: the density stays, the
  dynamic pressure scales with V^2 (a Mach number is converted as
  V = V0 M/M0, a ratio to the nominal point, so that printed data whose V and
  M disagree slightly with the atmosphere still reproduce the nominal point);
* ``altitude`` at constant dynamic pressure (``hold="qbar"``, the default,
  Stengel (2012)'s "altitude variation with constant dynamic pressure"), constant
  Mach (``hold="mach"``) or constant true airspeed (``hold="airspeed"``);
  density and speed of sound come from the aircraft's standard atmosphere as
  ratios to the nominal altitude's, so the nominal point is reproduced exactly;
* after any change the trim is recomputed: C_L1 = W cos(gamma)/(qbar S)
  (scaled from the nominal C_L1), C_D1 from a parabolic polar
  C_D = C_D0 + K C_L^2 through the nominal trim point when C_D0 is given
  (else C_D1 is held), C_Tx1 = C_D1 + W sin(gamma)/(qbar S), and the trim
  angle of attack alpha0 + (C_L1,new - C_L1)/C_L_alpha (it rotates the inertias
  into stability axes);
* ``mass`` holds the inertias; ``Iyy`` (``Ixx``, ``Izz``) holds the mass;
* ``xcg`` (fraction of the MAC) shifts C_m_alpha by C_L_alpha (x_cg - x_cg,0)
  (the static margin: C_m_alpha = -C_L_alpha (h_n - h), Etkin & Reid, 3rd ed.,
  ch. 2); C_m_q, C_m_alphadot and C_m_de are held (the tail-arm change is
  neglected);
* any nondimensional derivative name (e.g. ``Cm_alpha``) sets that
  derivative and nothing else.

For form-b (dimensional) data only ``mass`` and the inertias can be varied
(the dimensional derivatives are held); form-c (matrix) data cannot be varied.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from phugoid import units as U
from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.errors import DataError, ModelError, PhugoidError
from phugoid.linear.conditions import _cond, vary_condition
from phugoid.linear.forms import lateral_model, longitudinal_model
from phugoid.linear.modes import ModeTable, find_modes, _r
from phugoid.io.tables import display_unit, render

__all__ = ["PARAMETERS", "MAX_POINTS", "parse_range", "parameter_study", "StudyPoint", "StudyResult"]

LB = 0.45359237  # kg per pound (mass)

#: study parameter -> (condition quantity, factor to SI, unit label)
PARAMETERS = {
    "airspeed": ("V", 1.0, "m/s"),
    "airspeed_kt": ("V", U.KT, "kt"),
    "airspeed_fps": ("V", U.FT, "ft/s"),
    "mach": ("mach", 1.0, "-"),
    "altitude": ("altitude", 1.0, "m"),
    "altitude_ft": ("altitude", U.FT, "ft"),
    "mass": ("mass", 1.0, "kg"),
    "mass_lb": ("mass", LB, "lb"),
    "mass_pct": ("mass_pct", 1.0, "% change"),
    "Iyy": ("Iy", 1.0, "kg m^2"),
    "Iyy_slugft2": ("Iy", U.SLUG * U.FT ** 2, "slug ft^2"),
    "Iyy_pct": ("Iy_pct", 1.0, "% change"),
    "Ixx": ("Ix", 1.0, "kg m^2"),
    "Ixx_pct": ("Ix_pct", 1.0, "% change"),
    "Izz": ("Iz", 1.0, "kg m^2"),
    "Izz_pct": ("Iz_pct", 1.0, "% change"),
    "xcg": ("xcg", 1.0, "fraction of MAC"),
    "dxcg": ("dxcg", 1.0, "fraction of MAC"),
}
#: The most values a range or list may give (one study point each, or each row of a grid).
MAX_POINTS = 2000


def parse_range(text: str, *, option: str = "--vary"):
    """Parse ``name=start:stop:step``, ``name=v1,v2,...`` or ``name=value``.

    Parameters
    ----------
    text : str
        ``stop`` is included when it falls on the grid (within 1e-9 of a step).
    option : str
        Where the text came from (e.g. ``"--vary2"``), named in error messages.

    Returns
    -------
    (name, values) : (str, ndarray)
        At most :data:`MAX_POINTS` values, all finite.

    Raises
    ------
    DataError
        A malformed range, a value that is not a finite number, a step of 0
        or away from STOP, or more than :data:`MAX_POINTS` values (one line
        naming ``option``, the text, the fault and the expected form).
    """
    def bad(fault):
        return DataError(f"{option}: bad range {text!r}: {fault}; expected NAME=START:STOP:STEP (STOP included) or "
                         f"NAME=V1,V2,... with finite numbers and at most {MAX_POINTS} values "
                         f"(e.g. airspeed=100:300:20)")

    def number(token, what):
        token = token.strip()
        if not token:
            raise bad(f"{what} is empty")
        try:
            x = float(token)
        except ValueError:
            raise bad(f"{what} {token!r} is not a number") from None
        if not math.isfinite(x):
            raise bad(f"{what} {token} is not a finite number")
        return x

    if "=" not in text:
        raise bad("no '=' between NAME and the values")
    name, spec = (s.strip() for s in text.split("=", 1))
    if not name:
        raise bad("NAME is empty")
    if not spec:
        raise bad("no values after '='")
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) != 3:
            raise bad(f"{len(parts)} parts separated by ':'")
        start, stop, step = (number(p, w) for p, w in zip(parts, ("START", "STOP", "STEP")))
        if step == 0:
            raise bad("STEP is 0")
        if (stop - start) * step < 0:
            raise bad(f"STEP {parts[2].strip()} goes from START {parts[0].strip()} away from STOP {parts[1].strip()}")
        q = (stop - start) / step
        if not math.isfinite(q):            # STOP - START overflows
            q = stop / step - start / step
        if not q + 1e-9 < MAX_POINTS:
            count = f"about {q + 1:.3g} points" if math.isfinite(q) else f"more than {MAX_POINTS} points"
            raise bad(f"{count}, at most {MAX_POINTS}")
        n = int(math.floor(q + 1e-9)) + 1
        with np.errstate(over="ignore", invalid="ignore"):
            values = start + step * np.arange(n)
            if not np.all(np.isfinite(values)):     # START + k STEP overflows on the way to STOP
                values = 2.0 * (0.5 * start + 0.5 * step * np.arange(n))
    else:
        items = spec.split(",")
        if len(items) > MAX_POINTS:
            raise bad(f"{len(items)} values, at most {MAX_POINTS}")
        values = np.array([number(p, "a value") for p in items])
    if not np.all(np.isfinite(values)):
        raise bad("a value is not a finite number")
    return name, values


def _apply(aircraft, cond, name, value, hold):
    """Condition with study parameter ``name`` set to ``value`` (in the parameter's unit)."""
    if name in PARAMETERS:
        q, f, _ = PARAMETERS[name]
        v = float(value) * f
        if q == "V":
            return vary_condition(aircraft, cond, V=v, hold=hold)
        if q == "mach":
            return vary_condition(aircraft, cond, mach=v, hold=hold)
        if q == "altitude":
            return vary_condition(aircraft, cond, altitude=v, hold=hold)
        if q == "mass":
            return vary_condition(aircraft, cond, mass=v)
        if q == "mass_pct":
            return vary_condition(aircraft, cond, mass=cond.mass * (1 + v / 100.0))
        if q in ("Iy", "Ix", "Iz"):
            return vary_condition(aircraft, cond, **{q: v})
        if q.endswith("_pct"):
            key = q[:-4]
            return vary_condition(aircraft, cond, **{key: getattr(cond, key) * (1 + v / 100.0)})
        if q == "xcg":
            return vary_condition(aircraft, cond, xcg=v)
        if q == "dxcg":
            x0 = aircraft.geometry.xcg if aircraft.geometry.xcg is not None else 0.0
            c0 = replace(aircraft, geometry=replace(aircraft.geometry, xcg=x0))
            return vary_condition(c0, cond, xcg=x0 + v)
    if name in cond.derivatives:
        return vary_condition(aircraft, cond, derivatives={name: float(value)})
    known = list(PARAMETERS) + sorted(k for k in cond.derivatives)
    raise PhugoidError(f"unknown study parameter '{name}'; expected one of: {', '.join(known)}")


def _unit(name):
    return PARAMETERS[name][2] if name in PARAMETERS else "-"


def _held(cond, names, hold):
    q = {PARAMETERS[n][0] if n in PARAMETERS else n for n in names}
    out = []
    if cond.form == "nondimensional":
        out.append("nondimensional derivatives (no Mach, Reynolds-number or aeroelastic effects)"
                   + ("" if not (q & set(cond.derivatives)) else ", except the one varied"))
        out.append("geometry; flight-path angle; C_m1 and C_mT1 (elevator re-trim not modelled)")
        if "CD0" in cond.derivatives:
            out.append("C_D0 and the induced-drag factor K of a parabolic polar through the nominal trim point")
        else:
            out.append("C_D1 (no C_D0 given)")
    else:
        out.append("dimensional derivatives (absolute)")
    if not q & {"V", "mach", "altitude"}:
        out.append("airspeed, altitude and dynamic pressure")
    elif "altitude" in q and not q & {"V", "mach"}:
        out.append({"qbar": "dynamic pressure", "mach": "Mach number", "airspeed": "true airspeed"}[hold]
                   + " (altitude varied)")
    else:
        out.append("altitude (density and speed of sound)")
    if not q & {"mass", "mass_pct"}:
        out.append("mass")
    if not q & {"Iy", "Iy_pct", "Ix", "Ix_pct", "Iz", "Iz_pct"}:
        out.append("moments of inertia (body axes)")
    if not q & {"xcg", "dxcg"}:
        out.append("c.g. position")
    return tuple(out)


def _labelled(table: ModeTable):
    """(label, Mode) with unique labels: a second real root of a split pair is ``aperiodic_2``."""
    seen, out = {}, []
    for m in table.modes:
        k = seen.get(m.name, 0) + 1
        seen[m.name] = k
        out.append((m.name if k == 1 else f"{m.name}_{k}", m))
    return out


@dataclass(frozen=True)
class StudyPoint:
    """One point of a study: the parameter values, the condition and its modes."""

    values: dict
    condition: FlightCondition
    modes: ModeTable

    def to_dict(self) -> dict:
        c = self.condition
        d = dict(self.values)
        d.update({"V_mps": _r(c.V), "qbar_Pa": _r(c.qbar), "mach": _r(c.mach), "alpha_deg": _r(math.degrees(c.alpha0)),
                  "mass_kg": _r(c.mass)})
        d["modes"] = {label: {"wn": _r(m.wn), "zeta": _r(m.zeta), "period_s": _r(m.period_s), "tau_s": _r(m.tau_s),
                               "eigenvalues": [[_r(complex(l).real), _r(complex(l).imag)] for l in m.eigenvalues]}
                      for label, m in _labelled(self.modes)}
        return d

    def mode(self, label: str):
        """The mode with this label (``phugoid``, ``aperiodic_2`` ...), or None."""
        return dict(_labelled(self.modes)).get(label)


@dataclass(frozen=True)
class StudyResult:
    """A one- or two-parameter study, laid out like Stengel (2012)'s fighter tables.

    Attributes
    ----------
    name : str
    axes : str
    parameters : tuple of str
    units : tuple of str
    hold : str
    held_fixed : tuple of str
        What the study keeps constant, in words.
    points : tuple of StudyPoint
    left_out : tuple of str
        Points that could not be computed (an AVL run that failed), one line each.
    """

    name: str
    axes: str
    parameters: tuple
    units: tuple
    hold: str
    held_fixed: tuple
    points: tuple
    left_out: tuple = ()

    def mode_names(self) -> tuple:
        seen = []
        for p in self.points:
            for label, _ in _labelled(p.modes):
                if label not in seen:
                    seen.append(label)
        return tuple(seen)

    def loci(self, mode: str) -> dict:
        """Eigenvalue locus of ``mode`` (a label of :meth:`mode_names`) against the parameter(s).

        Returns
        -------
        dict
            ``"values"``: ndarray (n_points, n_parameters) in the parameters'
            units; ``"eigenvalue"``: complex ndarray (n_points,) [1/s], the
            upper root of the pair (nan where the mode is absent); ``"wn"``,
            ``"zeta"``, ``"period_s"``: float ndarrays (nan where undefined).
        """
        vals = np.array([[p.values[n] for n in self.parameters] for p in self.points], dtype=float)
        lam, wn, ze, per = [], [], [], []
        for p in self.points:
            m = p.mode(mode)
            lam.append(complex(m.eigenvalue) if m else complex("nan"))
            wn.append(m.wn if m and m.wn is not None else np.nan)
            ze.append(m.zeta if m and m.zeta is not None else np.nan)
            per.append(m.period_s if m and m.period_s is not None else np.nan)
        return {"values": vals, "eigenvalue": np.array(lam), "wn": np.array(wn), "zeta": np.array(ze),
                "period_s": np.array(per)}

    def to_dict(self) -> dict:
        return {"name": self.name, "axes": self.axes,
                "vary": [{"name": n, "unit": u, "values": sorted({_r(p.values[n]) for p in self.points})}
                         for n, u in zip(self.parameters, self.units)],
                "hold": self.hold, "held_fixed": list(self.held_fixed),
                "points": [p.to_dict() for p in self.points], "left_out": list(self.left_out)}

    def to_text(self, units: str = "SI") -> str:
        """The tables of every mode against the parameters; V and qbar in ``units`` ("SI" or "imperial"),
        each varied parameter in its own unit."""
        vu, fv = display_unit("m/s", units)
        qu, fq = display_unit("Pa", units)

        def f(x, spec="{:.4g}"):
            return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else spec.format(x)

        out = [f"{self.name}: {self.axes} modes against {', '.join(self.parameters)}",
               "held fixed: " + "; ".join(self.held_fixed)]
        for mode in self.mode_names():
            rows = []
            for p in self.points:
                m = p.mode(mode)
                c = p.condition
                row = [f(p.values[n]) for n in self.parameters]
                row += [f(c.V * fv), f(c.qbar * fq), f(math.degrees(c.alpha0), "{:.3g}")]
                if m is None:
                    row += ["-", "-", "-", "-"]
                else:
                    row += [f(m.wn), f(m.period_s), f(m.zeta, "{:.3f}"), f(m.tau_s)]
                rows.append(row)
            hdr = [f"{n} [{u}]" for n, u in zip(self.parameters, self.units)]
            hdr += [f"V [{vu}]", f"qbar [{qu}]", "alpha [deg]", "omega_n [rad/s]", "period [s]", "zeta", "tau [s]"]
            out.append(render(hdr, rows, title=f"\n{mode}"))
        out += [f"left out: {x}" for x in self.left_out]
        return "\n".join(out)

    def __repr__(self) -> str:
        return self.to_text()


def parameter_study(aircraft: Aircraft, condition, *, vary, vary2=None, axes: str = "longitudinal",
                    hold: str = "qbar") -> StudyResult:
    """Modes over a grid of one or two varied inputs.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str or FlightCondition
        The nominal condition.
    vary : (str, sequence of float)
        Parameter name (:data:`PARAMETERS` or a nondimensional derivative)
        and its values in the parameter's unit (``airspeed`` [m/s],
        ``airspeed_kt`` [kt], ``altitude`` [m], ``mass`` [kg], ``mass_pct``
        [% change], ``Iyy`` [kg m^2], ``xcg`` [fraction of MAC] ...).
    vary2 : (str, sequence of float), optional
        A second parameter; the grid is every combination (vary outer).
    axes : {"longitudinal", "lateral"}
    hold : {"qbar", "mach", "airspeed"}
        Held when the altitude varies.

    Returns
    -------
    StudyResult
    """
    cond = _cond(aircraft, condition)
    if axes not in ("longitudinal", "lateral"):
        raise ModelError(f"unknown axes '{axes}'; expected 'longitudinal' or 'lateral'")
    if axes not in cond.axes_available:
        raise ModelError(f"condition '{cond.name}' has no {axes} data (it has: {', '.join(cond.axes_available)})")
    specs = [vary] + ([vary2] if vary2 is not None else [])
    names = tuple(s[0] for s in specs)
    if len(set(names)) != len(names):
        raise PhugoidError("vary and vary2 must name different parameters")
    grids = [np.atleast_1d(np.asarray(s[1], dtype=float)) for s in specs]
    if any(g.size == 0 for g in grids):
        raise PhugoidError("a study needs at least one value per parameter")
    build = longitudinal_model if axes == "longitudinal" else lateral_model
    form = "napolitano" if axes == "longitudinal" else "beta"
    points = []
    combos = [(a,) for a in grids[0]] if len(grids) == 1 else [(a, b) for a in grids[0] for b in grids[1]]
    for combo in combos:
        c = cond
        # altitude first, so that an airspeed or Mach number given with it is taken at the new altitude
        for n, v in sorted(zip(names, combo), key=lambda nv: PARAMETERS.get(nv[0], ("",))[0] != "altitude"):
            c = _apply(aircraft, c, n, v, hold)
        t = find_modes(build(aircraft, c, form=form))
        points.append(StudyPoint(values={n: float(v) for n, v in zip(names, combo)}, condition=c, modes=t))
    return StudyResult(name=f"{aircraft.name}/{cond.name}", axes=axes, parameters=names,
                       units=tuple(_unit(n) for n in names), hold=hold, held_fixed=_held(cond, names, hold),
                       points=tuple(points))
