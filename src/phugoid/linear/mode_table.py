"""The result types of :func:`phugoid.linear.modes.find_modes`: Mode (one pair or real root, its metrics and
eigenvector) and ModeTable (a model's eigenvalues and named modes), and how one Mode is made from its
root(s) and eigenvector.

The metrics (omega_n, zeta, T1/2, T2, P, C1/2, tau) are those of :mod:`phugoid.core.eigen`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.core import eigen as E
from phugoid.io.tables import mode_table_text
from phugoid.linear.model import LinearModel
from phugoid.units import DEG, FT


@dataclass(frozen=True)
class Mode:
    """One mode: a complex pair or a real root.

    Attributes
    ----------
    name : str
        ``short_period``, ``phugoid``, ``dutch_roll``, ``roll``, ``spiral``,
        ``roll_spiral`` (a coupled roll-spiral oscillation), ``aperiodic``
        (a real root that is neither roll nor spiral, e.g. a split phugoid),
        ``oscillatory`` (a pair that fits no name), ``range``, ``altitude``,
        ``heading`` (neutral roots of the 5th/6th-order models), or a control-surface mode.
    eigenvalues : tuple of complex
        The pair (positive imaginary part first) or the single real root [1/s].
    wn [rad/s], zeta [-], wd [rad/s], period_s [s] : float or None
        ``None`` for a real root (wn and zeta are not defined for one root).
    t_half_s, t_double_s [s] : float or None
        Time to half (stable) or double (unstable) amplitude.
    cycles_to_half : float or None
        C_1/2 = T_1/2/P; ``inv_cycles_to_half`` = 1/C_1/2 as tabulated by the XV-5A report.
    tau_s : float or None
        Time constant -1/lambda of a real root [s].
    states : tuple of str
    eigenvector : tuple of complex
        Right eigenvector in SI units and radians, scaled so that the reference
        state (alpha for the short period, u or V for the phugoid, beta or v for
        the dutch roll, p for roll, phi for spiral, else the largest) is 1.
    roll_slip_ratio : float or None
        Dutch roll ``|phi|/|v|`` [rad per m/s], v the true sideslip velocity.
    roll_slip_ratio_equivalent : float or None
        Dutch roll ``|phi|/|v_e|`` [rad per m/s], v_e = v sqrt(rho/rho_0) the
        equivalent sideslip velocity (rho_0 = 1.225 kg/m^3); in deg per ft/s
        (``roll_slip_ratio_deg_per_ftps``) this is the XV-5A report's phi/v_e
        column (Tables 3.10-3.13).
    note : str
    """

    name: str
    eigenvalues: tuple
    wn: float | None
    zeta: float | None
    wd: float | None
    period_s: float | None
    t_half_s: float | None
    t_double_s: float | None
    cycles_to_half: float | None
    tau_s: float | None
    states: tuple = ()
    eigenvector: tuple = ()
    roll_slip_ratio: float | None = None
    roll_slip_ratio_equivalent: float | None = None
    note: str = ""

    def __repr__(self) -> str:
        lam = complex(self.eigenvalues[0])
        root = f"{lam.real:.4g} ± {abs(lam.imag):.4g}j" if self.oscillatory else f"{lam.real:.4g}"
        if self.oscillatory:
            extra = f"wn={self.wn:.4g} rad/s, zeta={self.zeta:.4g}, P={self.period_s:.4g} s"
        else:
            extra = f"tau={self.tau_s:.4g} s" if self.tau_s is not None else "neutral"
        return f"Mode({self.name}: {root} 1/s, {extra})"

    @property
    def oscillatory(self) -> bool:
        return len(self.eigenvalues) == 2

    @property
    def stable(self) -> bool:
        return all(complex(l).real < 0 for l in self.eigenvalues)

    @property
    def inv_cycles_to_half(self) -> float | None:
        return None if not self.cycles_to_half else 1.0 / self.cycles_to_half

    @property
    def cycles_to_double(self) -> float | None:
        if self.t_double_s is None or self.period_s is None:
            return None
        return self.t_double_s / self.period_s

    @property
    def roll_slip_ratio_deg_per_ftps(self) -> float | None:
        r = self.roll_slip_ratio_equivalent
        return None if r is None else r / DEG * FT

    @property
    def eigenvalue(self) -> complex:
        return self.eigenvalues[0]

    def shape(self) -> dict:
        """Eigenvector as {state: (magnitude, phase_deg)}."""
        return {s: (abs(v), math.degrees(np.angle(v))) for s, v in zip(self.states, self.eigenvector)}

    def to_dict(self) -> dict:
        ev = [[_r(complex(l).real), _r(complex(l).imag)] for l in self.eigenvalues]
        d = {"name": self.name, "eigenvalues": ev, "wn": _r(self.wn), "zeta": _r(self.zeta),
             "period_s": _r(self.period_s), "t_half_s": _r(self.t_half_s), "t_double_s": _r(self.t_double_s),
             "cycles_to_half": _r(self.cycles_to_half), "inv_cycles_to_half": _r(self.inv_cycles_to_half),
             "wd": _r(self.wd), "tau_s": _r(self.tau_s)}
        if self.roll_slip_ratio is not None:
            d["roll_slip_ratio_rad_per_mps"] = _r(self.roll_slip_ratio)
            d["roll_slip_ratio_equivalent_rad_per_mps"] = _r(self.roll_slip_ratio_equivalent)
            d["roll_slip_ratio_deg_per_ftps"] = _r(self.roll_slip_ratio_deg_per_ftps)
        d["eigenvector"] = {s: {"magnitude": _r(m), "phase_deg": _r(p)} for s, (m, p) in self.shape().items()}
        if self.note:
            d["note"] = self.note
        return d


def _r(x, digits=6):
    if x is None:
        return None
    x = float(x)
    if not math.isfinite(x):
        return None
    if x == 0:
        return 0.0
    return float(f"{x:.{digits}g}")


@dataclass(frozen=True)
class ModeTable:
    """Eigenvalues of a model and its named modes."""

    model: LinearModel
    eigenvalues: tuple
    modes: tuple[Mode, ...] = field(default_factory=tuple)

    def get(self, name: str) -> Mode | None:
        """The first mode called ``name``, or None."""
        for m in self.modes:
            if m.name == name:
                return m
        return None

    def __getitem__(self, name: str) -> Mode:
        m = self.get(name)
        if m is None:
            raise KeyError(f"no mode '{name}' (modes: {', '.join(x.name for x in self.modes)})")
        return m

    def to_dict(self) -> dict:
        ev = sorted(self.eigenvalues, key=lambda l: (-abs(l), -l.imag))
        return {"eigenvalues": [[_r(l.real), _r(l.imag)] for l in ev],
                "modes": [m.to_dict() for m in self.modes]}

    def __repr__(self) -> str:
        return mode_table_text(self)


# ---------------------------------------------------------------------------
_new = object.__new__
_set = object.__setattr__


def _argmax_abs(vec) -> int:
    """Index of the largest |component| (the first of equals, as ``np.argmax``)."""
    mags = [abs(x) for x in vec]
    return mags.index(max(mags))


def _ref_indices(states, refs):
    """Indices in ``states`` of the reference-state candidates ``refs`` present (worked out once per
    pair of name tuples: it depends on the names alone)."""
    key = (states, refs)
    idx = _REF_INDICES.get(key)
    if idx is None:
        idx = _REF_INDICES[key] = tuple(states.index(r) for r in refs if r in states)
    return idx


_REF_INDICES: dict = {}


def _make_mode(name, lams, vec, states, ref_candidates, note="", roll_slip=None, roll_slip_e=None):
    """A Mode from its eigenvalue(s) (the pair, positive imaginary part first, or the real root) and
    right eigenvector (a sequence or array of n components).

    The eigenvector is scaled so that its reference component (the first of ``ref_candidates``
    present and not negligible, else the largest) is 1; the metrics are
    :func:`phugoid.core.eigen.scalar_metrics` (``None`` where not finite or not defined).
    """
    vec = vec.tolist() if isinstance(vec, np.ndarray) else list(vec)
    return _mode(name, tuple(map(complex, lams)), [complex(x) for x in vec], tuple(states), tuple(ref_candidates),
                 note, roll_slip, roll_slip_e)


def _mode(name, lams, vec, states, refs, note="", roll_slip=None, roll_slip_e=None):
    """:func:`_make_mode` for a tuple of complex ``lams``, a list of complex ``vec`` and tuples of names.

    Notes
    -----
    Built as ``Mode(**fields)`` would build it (a frozen dataclass without ``__post_init__``), its
    field dict set directly (``tests/test_speed_single.py`` checks the two equal).
    """
    lam = lams[0]
    thresh = 1e-12 * max(map(abs, vec))
    for i in _ref_indices(states, refs):
        p = vec[i]
        if abs(p) > thresh:
            break
    else:
        p = vec[_argmax_abs(vec)]
    wn, zeta, period_, t_half, t_double, c_half, tau = E.scalar_metrics(lam)
    isfinite = math.isfinite
    osc = len(lams) == 2
    mode = _new(Mode)
    _set(mode, "__dict__", {
        "name": name, "eigenvalues": lams,
        "wn": wn if osc and isfinite(wn) else None,
        "zeta": zeta if osc and isfinite(zeta) else None,
        "wd": abs(lam.imag) if osc else None,
        "period_s": period_ if osc and isfinite(period_) else None,
        "t_half_s": t_half if isfinite(t_half) else None,
        "t_double_s": t_double if isfinite(t_double) else None,
        "cycles_to_half": c_half if osc and isfinite(c_half) else None,
        "tau_s": None if osc or not isfinite(tau) else tau,
        "states": states, "eigenvector": tuple([x / p for x in vec]), "roll_slip_ratio": roll_slip,
        "roll_slip_ratio_equivalent": roll_slip_e, "note": note})
    return mode
