"""Domain data of control surfaces and aeroelastic ratios: the parsed ``[controls]`` table.

:class:`Controls` holds the hinge-moment data of each control surface
(:class:`HingeSurface`) and, optionally, the elastic/rigid derivative ratios
of the XV-5A report's method (:class:`AeroelasticData`, GE R64FPD151,
section 3.1-3.2, Tables 3.1 and 3.2).  The aircraft loader
(:mod:`phugoid.io.controls`) builds them once, at load time, and stores them
on :attr:`phugoid.aircraft.Aircraft.controls`; the analyses
(:mod:`phugoid.linear.controls_free`, :mod:`phugoid.linear.aeroelastic`)
only read them.  All values are SI units and radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Mapping

import numpy as np

from phugoid.errors import DataError, ModelError

#: surface name -> (deflection state, rate state, axes)
SURFACE_STATES = {
    "elevator": ("delta_e", "delta_e_dot", "longitudinal"),
    "rudder": ("delta_r", "delta_r_dot", "lateral"),
    "aileron": ("delta_a", "delta_a_dot", "lateral"),
}
SURFACES = tuple(SURFACE_STATES)


@dataclass(frozen=True)
class HingeSurface:
    """Hinge-moment data of one control surface, in SI units and radians.

    Attributes
    ----------
    name : str
        ``"elevator"``, ``"rudder"`` or ``"aileron"``.
    area : float
        Area aft of the hinge line of the free surface S_s [m^2] (the tab's
        for ``free = "tab"``).
    chord : float
        Mean chord of that area c_s [m]; normalises the rate derivatives
        (x c_s / 2U0).
    inertia : float
        Mass moment of inertia about the hinge line I_s [kg m^2].
    mach : tuple of float
        Mach numbers at which the derivatives are tabulated; empty when each
        derivative is a single Mach-independent value.
    derivatives : mapping of str to tuple of float
        Hinge-moment derivatives [per rad], one value per ``mach`` (or one).
    free : str
        ``"surface"``: the surface itself floats; ``"tab"``: the aileron
        follows its free tab through ``gearing`` (XV-5A).
    gearing : float
        d(delta_a)/d(delta_t) [-] for ``free = "tab"`` (1 otherwise).
    source, notes : str
    """

    name: str
    area: float
    chord: float
    inertia: float
    mach: tuple = ()
    derivatives: Mapping[str, tuple] = field(default_factory=dict)
    free: str = "surface"
    gearing: float = 1.0
    source: str = ""
    notes: str = ""

    def __post_init__(self):
        object.__setattr__(self, "mach", tuple(float(m) for m in self.mach))
        object.__setattr__(self, "derivatives", MappingProxyType(
            {k: tuple(float(x) for x in np.atleast_1d(v)) for k, v in dict(self.derivatives).items()}))

    @property
    def axes(self) -> str:
        return SURFACE_STATES[self.name][2]

    def at(self, mach: float) -> dict:
        """Hinge-moment derivatives at Mach ``mach`` [-], linear in Mach between tabulated values.

        Raises
        ------
        ModelError
            ``mach`` outside the tabulated range.
        """
        if not self.mach:
            return {k: v[0] for k, v in self.derivatives.items()}
        lo, hi = self.mach[0], self.mach[-1]
        tol = 1e-6 * max(1.0, abs(hi))
        if not (math.isfinite(mach) and lo - tol <= mach <= hi + tol):
            rng = f"Mach {lo:g}" if lo == hi else f"Mach {lo:g} to {hi:g}"
            raise ModelError(f"{self.name} hinge-moment derivatives are tabulated for {rng} only; "
                             f"the condition is at Mach {mach:.4g} (extend [controls.{self.name}] mach)")
        m = min(max(mach, lo), hi)
        if len(self.mach) == 1:
            return {k: v[0] for k, v in self.derivatives.items()}
        return {k: (v[0] if len(v) == 1 else float(np.interp(m, self.mach, v)))
                for k, v in self.derivatives.items()}


@dataclass(frozen=True)
class Controls:
    """The parsed ``[controls]`` table of an aircraft file.

    Attributes
    ----------
    surfaces : mapping of str to HingeSurface
    aeroelastic : AeroelasticData or None
    source, notes : str
    """

    surfaces: Mapping[str, HingeSurface] = field(default_factory=dict)
    aeroelastic: object = None
    source: str = ""
    notes: str = ""

    def __post_init__(self):
        object.__setattr__(self, "surfaces", MappingProxyType(dict(self.surfaces)))

    def surface(self, name: str, *, where: str = "") -> HingeSurface:
        if name not in self.surfaces:
            have = ", ".join(self.surfaces) or "none"
            raise DataError(f"no hinge-moment data for the {name}: add a [controls.{name}] table "
                            f"(has: {have}; see docs/aircraft-format.md)", source=where or None,
                            key=f"controls.{name}")
        return self.surfaces[name]



#: ratio rows of XV-5A Tables 3.1 (M-T) and 3.2 (empennage), elastic/rigid
RATIO_NAMES = {
    "MT_alpha_OL": "zero-lift angle of attack, model minus tail (trim only; not applied to derivatives)",
    "MT_Cm_OL": "zero-lift pitching moment, model minus tail (trim only; not applied to derivatives)",
    "MT_CL_alpha": "lift-curve slope, model minus tail (also its C_L_q and C_m_q, proportional to it)",
    "MT_Cm_alpha": "pitch stiffness, model minus tail, at the aircraft's c.g.",
    "MT_Cl_p": "roll damping, model minus tail",
    "MT_Cl_da": "aileron effectiveness C_l_da",
    "HT_CL_alpha": "horizontal-tail lift-curve slope: the tail parts of C_L_alpha, C_m_alpha, C_L_q, C_m_q, "
                   "C_L_alphadot, C_m_alphadot",
    "HT_CL_de": "elevator effectiveness: C_L_de and C_m_de",
    "VT_CY_beta": "vertical-tail side force slope: the fin parts of C_Y_beta, C_n_beta, C_l_beta, C_Y_r, "
                  "C_n_r, C_l_r, C_l_p",
    "VT_CY_p": "fin part of C_Y_p",
    "VT_Cn_p": "fin part of C_n_p",
    "VT_CY_dr": "rudder side force C_Y_dr",
    "VT_Cn_dr": "rudder effectiveness C_n_dr",
    "VT_Cl_dr": "rudder rolling moment C_l_dr",
}

COMPONENTS = ("MT", "HT", "VT", "rigid")

_HT = ("CL_alpha", "Cm_alpha", "CL_q", "Cm_q", "CL_alphadot", "Cm_alphadot")
_VT = ("CY_beta", "Cn_beta", "Cl_beta", "CY_r", "Cn_r", "Cl_r", "Cl_p")

#: (derivative, component) -> ratio row (report section 3.1, 3.2)
COMPONENT_RATIO = {
    ("CL_alpha", "MT"): "MT_CL_alpha", ("Cm_alpha", "MT"): "MT_Cm_alpha",
    ("CL_q", "MT"): "MT_CL_alpha", ("Cm_q", "MT"): "MT_CL_alpha",
    **{(d, "HT"): "HT_CL_alpha" for d in _HT},
    ("CL_de", "HT"): "HT_CL_de", ("Cm_de", "HT"): "HT_CL_de",
    **{(d, "VT"): "VT_CY_beta" for d in _VT},
    ("CY_p", "VT"): "VT_CY_p", ("Cn_p", "VT"): "VT_Cn_p",
    ("Cl_p", "MT"): "MT_Cl_p",
    ("CY_dr", "VT"): "VT_CY_dr", ("Cn_dr", "VT"): "VT_Cn_dr", ("Cl_dr", "VT"): "VT_Cl_dr",
    ("Cl_da", "MT"): "MT_Cl_da",
}

#: component that receives the part of a derivative not given explicitly
REST_COMPONENT = {
    **{d: "HT" for d in _HT}, "CL_de": "HT", "Cm_de": "HT",
    "Cl_p": "MT", "Cl_da": "MT", "CY_dr": "VT", "Cn_dr": "VT", "Cl_dr": "VT",
    "CY_beta": "rigid", "Cn_beta": "rigid", "Cl_beta": "rigid", "CY_r": "rigid", "Cn_r": "rigid",
    "Cl_r": "rigid", "CY_p": "rigid", "Cn_p": "rigid",
}

#: allowed part keys, "<derivative>_<component>"
PART_KEYS = tuple(sorted({f"{d}_{c}" for (d, c) in COMPONENT_RATIO} | {f"{d}_rigid" for d in REST_COMPONENT}))


@dataclass(frozen=True)
class ElasticRatios:
    """Elastic/rigid ratio tables on a Mach x altitude grid.

    Attributes
    ----------
    mach : tuple of float
        Tabulated Mach numbers, increasing.
    altitude : tuple of float
        Tabulated altitudes [m], increasing.
    rows : mapping of str to ndarray (n_altitude, n_mach)
        One table per ratio name (:data:`RATIO_NAMES`).
    """

    mach: tuple
    altitude: tuple
    rows: Mapping[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        m = tuple(float(x) for x in self.mach)
        h = tuple(float(x) for x in self.altitude)
        for name, axis in (("mach", m), ("altitude", h)):
            if not axis or any(b <= a for a, b in zip(axis, axis[1:])):
                raise DataError(f"ratio grid '{name}' must be a non-empty increasing list")
        rows = {}
        for k, v in dict(self.rows).items():
            a = np.array(v, dtype=float).reshape(len(h), len(m))
            a.setflags(write=False)
            rows[k] = a
        object.__setattr__(self, "mach", m)
        object.__setattr__(self, "altitude", h)
        object.__setattr__(self, "rows", MappingProxyType(rows))

    def at(self, mach: float, altitude: float) -> dict:
        """Every ratio at (``mach`` [-], ``altitude`` [m]), bilinear between tabulated points.

        Raises
        ------
        ModelError
            The point lies outside the tabulated grid (no extrapolation).
        """
        wm = _weights(self.mach, mach, "Mach", "{:g}")
        wh = _weights(self.altitude, altitude, "altitude", "{:.0f} m")
        return {k: float(wh @ v @ wm) for k, v in self.rows.items()}


def _weights(axis, x, what, fmt):
    axis = np.asarray(axis)
    tol = 1e-6 * max(1.0, float(np.max(np.abs(axis))))
    if not (math.isfinite(x) and axis[0] - tol <= x <= axis[-1] + tol):
        rng = fmt.format(axis[0]) if len(axis) == 1 else f"{fmt.format(axis[0])} to {fmt.format(axis[-1])}"
        raise ModelError(f"elastic/rigid ratios are tabulated for {what} {rng}; {fmt.format(x)} is outside "
                         f"(no extrapolation)")
    w = np.zeros(len(axis))
    if len(axis) == 1:
        w[0] = 1.0
        return w
    x = min(max(x, axis[0]), axis[-1])
    j = int(np.clip(np.searchsorted(axis, x, side="right") - 1, 0, len(axis) - 2))
    t = (x - axis[j]) / (axis[j + 1] - axis[j])
    w[j], w[j + 1] = 1.0 - t, t
    return w


@dataclass(frozen=True)
class AeroelasticData:
    """An aircraft's aeroelastic data (``[controls.aeroelastic]``).

    Attributes
    ----------
    ratios : ElasticRatios
    parts : mapping of condition name to mapping of part key to float
        Components of derivatives, ``"<derivative>_<component>"`` (e.g.
        ``CL_alpha_MT``), per rad, rates per c/2V, in the same state (rigid
        or elastic) as the conditions' derivatives.
    state : str
        ``"rigid"`` or ``"elastic"``: what the conditions' derivatives are.
    source, notes : str
    """

    ratios: ElasticRatios
    parts: Mapping[str, Mapping[str, float]] = field(default_factory=dict)
    state: str = "rigid"
    source: str = ""
    notes: str = ""

    def __post_init__(self):
        object.__setattr__(self, "parts", MappingProxyType({k: MappingProxyType(dict(v))
                                                            for k, v in dict(self.parts).items()}))
