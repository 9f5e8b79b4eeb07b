"""Domain objects for an aircraft and its flight conditions (SI units, radians).

Objects are frozen: :meth:`Aircraft.with_condition` and
:func:`dataclasses.replace` return new objects; nothing is mutated.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Mapping

import numpy as np

from phugoid.errors import PhugoidError, UnknownConditionError
from phugoid.surfaces import Controls


def _frozen(d) -> Mapping:
    return MappingProxyType(dict(d or {}))


@dataclass(frozen=True)
class Geometry:
    """Reference geometry.  S [m^2], c (MAC) [m], b (span) [m]; xcg [fraction of MAC]."""

    S: float
    c: float
    b: float
    xcg: float | None = None


@dataclass(frozen=True)
class MatrixData:
    """A state matrix given directly (form c), converted to SI and radians."""

    A: np.ndarray
    B: np.ndarray
    states: tuple[str, ...]
    state_units: tuple[str, ...]
    inputs: tuple[str, ...]
    input_units: tuple[str, ...]


@dataclass(frozen=True)
class FlightCondition:
    """One flight condition of an aircraft, in SI units and radians.

    Attributes
    ----------
    name, title, source, notes : str
    form : str
        ``"nondimensional"`` (a), ``"dimensional"`` (b) or ``"matrix"`` (c).
    altitude [m], V [m/s], mach [-], qbar [Pa], rho [kg/m^3], a [m/s] : float
        ``nan`` where neither given nor derivable (form c only).
    alpha0, gamma0 [rad] : float
        Trim angle of attack (body x axis to the relative wind) and flight-path angle.
    mass [kg], g [m/s^2] : float
    Ix, Iy, Iz, Ixz [kg m^2] : float
        As given, in ``inertia_axes`` (``"body"`` or ``"stability"``).
    coefficients : mapping
        Trim coefficients CL, CD, CTx, Cm, CmT (resolved defaults included).
    derivatives : mapping
        Form a: nondimensional, per rad, u-derivatives in Roskam's U1 dC/du
        definition and rates per (c/2V) after loading.  Form b: dimensional SI,
        absolute (force per m/s, moment per rad/s ...).
    derivative_axes : str
        ``"stability"`` or ``"body"`` (form b only can be ``"body"``).
    matrices : mapping
        Form c: ``{"longitudinal": MatrixData, "lateral": MatrixData}``.
    assumed : mapping
        Mode name (``"phugoid"``, ``"short_period"``, ``"dutch_roll"``,
        ``"roll_mode"``, ``"spiral"``) -> what its numbers rest on that the
        source does not give; flying-qualities verdicts of those modes are
        estimates (the file's ``[assumed]`` tables, aircraft's and condition's).
    """

    name: str
    form: str
    title: str = ""
    source: str = ""
    notes: str = ""
    altitude: float = float("nan")
    V: float = float("nan")
    mach: float = float("nan")
    qbar: float = float("nan")
    rho: float = float("nan")
    a: float = float("nan")
    alpha0: float = 0.0
    gamma0: float = 0.0
    mass: float = float("nan")
    g: float = 9.80665
    inertia_axes: str = "body"
    Ix: float = float("nan")
    Iy: float = float("nan")
    Iz: float = float("nan")
    Ixz: float = 0.0
    coefficients: Mapping[str, float] = field(default_factory=dict)
    derivatives: Mapping[str, float] = field(default_factory=dict)
    derivative_axes: str = "stability"
    matrices: Mapping[str, MatrixData] = field(default_factory=dict)
    axes_available: tuple[str, ...] = ()
    category: str | None = None
    assumed: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "coefficients", _frozen(self.coefficients))
        object.__setattr__(self, "derivatives", _frozen(self.derivatives))
        object.__setattr__(self, "matrices", _frozen(self.matrices))
        object.__setattr__(self, "assumed", _frozen(self.assumed))

    @property
    def weight(self) -> float:
        """Weight m g [N]."""
        return self.mass * self.g

    @property
    def theta0(self) -> float:
        """Trim pitch attitude of the body x axis, alpha0 + gamma0 [rad]."""
        return self.alpha0 + self.gamma0

    def stability_inertias(self) -> tuple[float, float, float, float]:
        """(Ix, Iy, Iz, Ixz) in stability axes [kg m^2].

        Notes
        -----
        Rotation of the inertia tensor J = [[I_x, -I_xz], [-I_xz, I_z]] through
        alpha0 about y, I' = R J R^T (the tensor transformation of Etkin & Reid,
        *Dynamics of Flight*, 3rd ed., ch. 4; stated in docs/aircraft-format.md):
        I_xs = I_x cos^2 a + I_z sin^2 a - I_xz sin 2a,
        I_zs = I_x sin^2 a + I_z cos^2 a + I_xz sin 2a,
        I_xzs = (I_x - I_z)/2 sin 2a + I_xz cos 2a.
        """
        return self._stability_inertias

    def body_inertias(self) -> tuple[float, float, float, float]:
        """(Ix, Iy, Iz, Ixz) in body axes [kg m^2]."""
        return self._body_inertias

    # Derived once per object from this condition's own (frozen) fields, on first use: not fields,
    # so dataclasses.replace gives a new condition that derives them afresh.
    @functools.cached_property
    def _stability_inertias(self) -> tuple[float, float, float, float]:
        if self.inertia_axes == "stability":
            return self.Ix, self.Iy, self.Iz, self.Ixz
        ix, iz, ixz = rotate_inertia(self.Ix, self.Iz, self.Ixz, self.alpha0)
        return ix, self.Iy, iz, ixz

    @functools.cached_property
    def _body_inertias(self) -> tuple[float, float, float, float]:
        if self.inertia_axes == "body":
            return self.Ix, self.Iy, self.Iz, self.Ixz
        ix, iz, ixz = rotate_inertia(self.Ix, self.Iz, self.Ixz, -self.alpha0)
        return ix, self.Iy, iz, ixz

    @functools.cached_property
    def _derived(self) -> dict:
        """A store, kept on this object, of quantities that depend only on this condition's own
        fields (e.g. the control columns of each axis, which :mod:`phugoid.linear.forms` works out
        on first use).  Not a field and not compared; :func:`dataclasses.replace` gives a new
        condition with an empty store.  Never holds results that depend on other arguments."""
        return {}


def rotate_inertia(Ix, Iz, Ixz, eps):
    """Rotate (Ix, Iz, Ixz) from one x-z frame to one turned by ``eps`` [rad] about y.

    Going from body to stability axes, eps = alpha0 (the stability x axis lies
    alpha0 below the body x axis).  Returns (Ix', Iz', Ixz') [kg m^2].
    """
    eps = float(eps)
    c2, s2 = math.cos(eps) ** 2, math.sin(eps) ** 2
    s2e, c2e = math.sin(2 * eps), math.cos(2 * eps)
    ix = Ix * c2 + Iz * s2 - Ixz * s2e
    iz = Ix * s2 + Iz * c2 + Ixz * s2e
    ixz = 0.5 * (Ix - Iz) * s2e + Ixz * c2e
    return float(ix), float(iz), float(ixz)


@dataclass(frozen=True)
class Aircraft:
    """An aircraft: geometry and named flight conditions.

    Build one with :func:`phugoid.load_aircraft`.
    """

    name: str
    geometry: Geometry
    conditions: tuple[FlightCondition, ...]
    title: str = ""
    source: str = ""
    notes: str = ""
    units: str = "SI"
    path: str = ""
    aircraft_class: str | None = None
    category: str | None = None
    atmosphere: str = "us1976"
    controls: Controls | None = None
    extra: Mapping = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "conditions", tuple(self.conditions))
        object.__setattr__(self, "extra", _frozen(self.extra))

    @property
    def condition_names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.conditions)

    def condition(self, name: str | None = None) -> FlightCondition:
        """The named condition; with ``None``, the only one (error if several)."""
        if name is None:
            if len(self.conditions) == 1:
                return self.conditions[0]
            raise UnknownConditionError(
                f"aircraft has {len(self.conditions)} conditions, choose one with --condition "
                f"({', '.join(self.condition_names)}) or use --all", source=self.path or self.name)
        c = self._by_name.get(name)
        if c is not None:
            return c
        raise UnknownConditionError(
            f"unknown condition; expected one of: {', '.join(self.condition_names)}",
            source=self.path or self.name, condition=name)

    @functools.cached_property
    def _by_name(self) -> dict:
        # the conditions by name (the first of a name, as a search would find it), once per object
        out = {}
        for c in self.conditions:
            out.setdefault(c.name, c)
        return out

    def with_condition(self, cond: FlightCondition) -> "Aircraft":
        """A new Aircraft with ``cond`` added (or replacing the one of the same name)."""
        conds = [c for c in self.conditions if c.name != cond.name] + [cond]
        return replace(self, conditions=tuple(conds))


def names_the_aircraft(fn):
    """Decorator for analyses ``fn(aircraft, condition, ...)``: a PhugoidError they raise names the
    aircraft's file (or built-in name) and the condition, so every message says where the data were."""

    @functools.wraps(fn)
    def wrapper(aircraft, condition=None, *args, **kwargs):
        try:
            return fn(aircraft, condition, *args, **kwargs)
        except PhugoidError as exc:
            if not isinstance(aircraft, Aircraft):
                raise
            cname = condition.name if isinstance(condition, FlightCondition) else condition
            located = exc.located(source=aircraft.path or aircraft.name, condition=cname)
            if located is exc:
                raise
            raise located from None

    return wrapper
