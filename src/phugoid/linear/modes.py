"""Named modes of a linear model: short period, phugoid, dutch roll, roll, spiral.

The metrics (omega_n, zeta, T1/2, T2, P, C1/2, tau) are in :mod:`phugoid.core.eigen`; the participation
factors that name the control-surface modes in :mod:`phugoid.core.controls_free`.

:func:`find_modes` computes eigenvalues and eigenvectors and names each root
or pair.  Identification never assumes the textbook pattern: a longitudinal
pair that splits into two real roots, or a dutch roll that does, is reported
as ``aperiodic`` with a note, never forced into a name.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.core import controls_free as CF
from phugoid.core import eigen as E
from phugoid.io.tables import mode_table_text
from phugoid.linear.model import LinearModel
from phugoid.surfaces import SURFACE_STATES
from phugoid.units import DEG, FT

OSCILLATORY_TOL = 1e-9
#: roots below this fraction of the largest root's magnitude are neutral (exactly zero)
NEUTRAL_TOL = 1e-10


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
        Dutch roll |phi|/|v| [rad per m/s], v the true sideslip velocity.
    roll_slip_ratio_equivalent : float or None
        Dutch roll |phi|/|v_e| [rad per m/s], v_e = v sqrt(rho/rho_0) the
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
def _make_mode(name, lams, vec, states, ref_candidates, note="", roll_slip=None, roll_slip_e=None):
    lams = tuple(complex(l) for l in lams)
    lam = lams[0]
    vec = np.asarray(vec, dtype=complex)
    ref = None
    for r in ref_candidates:
        if r in states and abs(vec[states.index(r)]) > 1e-12 * np.max(np.abs(vec)):
            ref = states.index(r)
            break
    if ref is None:
        ref = int(np.argmax(np.abs(vec)))
    vec = vec / vec[ref]
    osc = len(lams) == 2
    def f(x):
        x = float(x)
        return x if math.isfinite(x) else None
    return Mode(name=name, eigenvalues=lams,
                wn=f(E.natural_frequency(lam)) if osc else None,
                zeta=f(E.damping_ratio(lam)) if osc else None,
                wd=abs(lam.imag) if osc else None,
                period_s=f(E.period(lam)) if osc else None,
                t_half_s=f(E.time_to_half(lam)), t_double_s=f(E.time_to_double(lam)),
                cycles_to_half=f(E.cycles_to_half(lam)) if osc else None,
                tau_s=None if osc else f(E.time_constant(lam)),
                states=tuple(states), eigenvector=tuple(vec), roll_slip_ratio=roll_slip,
                roll_slip_ratio_equivalent=roll_slip_e, note=note)


def _split(vals, vecs):
    """Pairs (positive-imaginary representative, vector) and reals (value, vector)."""
    pairs, reals = [], []
    scale = max(1.0, float(np.max(np.abs(vals)))) if len(vals) else 1.0
    for lam, v in zip(vals, vecs.T):
        if abs(lam.imag) > OSCILLATORY_TOL * scale:
            if lam.imag > 0:
                pairs.append((lam, v))
        else:
            reals.append((complex(lam.real, 0.0), v.real.astype(complex) if np.allclose(v.imag, 0) else v))
    return pairs, reals


def _canonical_vec(model: LinearModel, v):
    """Eigenvector components as a dict of canonical quantities (SI): u/V, alpha, q, theta, beta, p, r, phi."""
    out = dict(zip(model.states, v))
    V0 = model.V0 if math.isfinite(model.V0) else None
    if "w" in out and "alpha" not in out and V0:
        out["alpha"] = out["w"] / V0
    if "V" in out and "u" not in out:
        out["u"] = out["V"]
    if "v" in out and "beta" not in out and V0:
        out["beta"] = out["v"] / V0
    if "beta" in out and "v" not in out and V0:
        out["v"] = out["beta"] * V0
    return out


def _speed_ratio(model, v):
    """|u/V0| / |alpha| of an eigenvector (large: phugoid-like; small: short-period-like)."""
    c = _canonical_vec(model, v)
    V0 = model.V0 if math.isfinite(model.V0) else None
    if "u" not in c or "alpha" not in c or not V0:
        return None
    a = abs(c["alpha"])
    return abs(c["u"]) / V0 / a if a > 0 else math.inf


def _neutral_name(model, v):
    i = int(np.argmax(np.abs(v)))
    s = model.states[i]
    return {"x": "range", "h": "altitude", "psi": "heading"}.get(s, "neutral")


def find_modes(model: LinearModel) -> ModeTable:
    """Eigenvalues and named modes of a longitudinal or lateral model.

    Notes
    -----
    Longitudinal: with two pairs the faster is the short period and the slower
    the phugoid.  With one pair and real roots, the pair is the phugoid when
    its eigenvector is speed-dominated (|u/V0| > |alpha|), else the short
    period (when V0 is unknown: phugoid if it is slower than every real root);
    the real roots are then ``aperiodic``, with a note naming the mode that
    split.  Lateral: the pair with the largest sideslip content is the dutch
    roll; of the real roots the fastest is the roll mode and the slowest the
    spiral.  Zero roots of the 5th/6th-order forms are named by their state.
    Models with free control surfaces (:mod:`phugoid.linear.controls_free`) first set
    aside the surface modes (``elevator``, ``rudder``, ``aileron``) by
    participation factor; the airframe modes are then named as above.
    """
    raw, vecs = np.linalg.eig(model.A)
    states = model.states
    scale = max(1.0, float(np.max(np.abs(raw)))) if len(raw) else 1.0
    # a root within round-off of zero (NEUTRAL_TOL relative to the largest) is zero: a matrix's
    # heading root of 5.7e-17 1/s is neutral, not a divergence with T2 = 1.2e16 s
    vals = np.where(np.abs(raw) < NEUTRAL_TOL * scale, 0.0, raw)
    neutral_idx = [i for i, l in enumerate(vals) if l == 0
                   and states[int(np.argmax(np.abs(vecs[:, i])))] in ("x", "h", "psi")]
    modes = []
    for i in neutral_idx:
        modes.append(_make_mode(_neutral_name(model, vecs[:, i]), [complex(vals[i].real, 0)], vecs[:, i], states, ()))
    # free control surfaces: their modes are named by phugoid.linear.controls_free
    surf, surf_idx = surface_modes(model, vals, vecs, exclude=neutral_idx)
    modes += surf
    keep = [i for i in range(len(vals)) if i not in neutral_idx and i not in surf_idx]
    pairs, reals = _split(vals[keep], vecs[:, keep])
    if model.axes == "longitudinal":
        modes += _name_longitudinal(model, pairs, reals)
    else:
        modes += _name_lateral(model, pairs, reals)
    order = {"short_period": 0, "phugoid": 1, "dutch_roll": 0, "roll": 1, "spiral": 2}
    modes.sort(key=lambda m: (order.get(m.name, 5), -abs(m.eigenvalue)))
    return ModeTable(model=model, eigenvalues=tuple(complex(v) for v in raw), modes=tuple(modes))


def _pair_mode(name, pair, states, refs, note="", roll_slip=(None, None)):
    lam, v = pair
    return _make_mode(name, [lam, lam.conjugate()], v, states, refs, note=note, roll_slip=roll_slip[0],
                      roll_slip_e=roll_slip[1])


SP_REFS = ("alpha", "w", "q")
PH_REFS = ("u", "V", "theta", "gamma")


def _name_longitudinal(model, pairs, reals):
    states = model.states
    out = []
    pairs = sorted(pairs, key=lambda p: -abs(p[0]))
    if len(pairs) >= 2:
        out.append(_pair_mode("short_period", pairs[0], states, SP_REFS))
        out.append(_pair_mode("phugoid", pairs[-1], states, PH_REFS))
        for p in pairs[1:-1]:
            out.append(_pair_mode("oscillatory", p, states, ()))
        split = None
    elif len(pairs) == 1:
        r = _speed_ratio(model, pairs[0][1])
        if r is not None:
            is_ph = r > 1.0
        else:
            is_ph = all(abs(pairs[0][0]) < abs(x[0]) for x in reals)
        name = "phugoid" if is_ph else "short_period"
        out.append(_pair_mode(name, pairs[0], states, PH_REFS if is_ph else SP_REFS))
        split = "short_period" if is_ph else "phugoid"
    else:
        split = "short_period and phugoid"
    for lam, v in reals:
        note = f"real root: the {split} pair has split into real roots" if split and len(reals) >= 2 else "real root"
        out.append(_make_mode("aperiodic", [lam], v, states, PH_REFS if "phugoid" in (split or "") else SP_REFS,
                              note=note))
    return out


def _slip_content(model, v):
    c = _canonical_vec(model, v)
    b = abs(c.get("beta", c.get("v", 0.0)))
    rest = max(abs(c.get("p", 0.0)), abs(c.get("r", 0.0)), 1e-300)
    return b / rest


RHO0 = 1.225  # kg/m^3, standard sea-level density (US 1976 / ARDC 1959)


def _roll_slip(model, v):
    """(|phi|/|v|, |phi|/|v_e|) [rad per m/s] of a dutch-roll eigenvector."""
    c = _canonical_vec(model, v)
    if "phi" in c and "v" in c and abs(c["v"]) > 0:
        r = abs(c["phi"]) / abs(c["v"])
        re = r / math.sqrt(model.rho / RHO0) if math.isfinite(model.rho) and model.rho > 0 else None
        return r, re
    return None, None


def _name_lateral(model, pairs, reals):
    states = model.states
    out = []
    if pairs:
        pairs = sorted(pairs, key=lambda p: -_slip_content(model, p[1]))
        dr = pairs[0]
        out.append(_pair_mode("dutch_roll", dr, states, ("beta", "v", "r"), roll_slip=_roll_slip(model, dr[1])))
        for p in pairs[1:]:
            out.append(_pair_mode("roll_spiral", p, states, ("phi", "p"),
                                  note="coupled roll-spiral oscillation"))
    reals = sorted(reals, key=lambda x: -abs(x[0]))
    n_named = 2 if len(pairs) <= 1 else 0
    for k, (lam, v) in enumerate(reals):
        if n_named and k == 0:
            out.append(_make_mode("roll", [lam], v, states, ("p", "phi")))
        elif n_named and k == len(reals) - 1:
            out.append(_make_mode("spiral", [lam], v, states, ("phi", "r")))
        else:
            out.append(_make_mode("aperiodic", [lam], v, states, ("beta", "v", "p"),
                                  note="real root: the dutch roll has split into real roots" if not pairs
                                  else "real root"))
    return out


def surface_modes(model: LinearModel, vals, vecs, exclude=()):
    """Modes of the free control surfaces of ``model`` and the eigenvalue indices they use.

    Parameters
    ----------
    model : LinearModel
    vals : ndarray (n,)
        Eigenvalues of ``model.A`` [1/s].
    vecs : ndarray (n, n)
        Right eigenvectors (columns).
    exclude : iterable of int
        Indices already named (neutral roots).

    Returns
    -------
    modes : list of Mode
        One mode named after the surface (``elevator``, ``rudder``,
        ``aileron``) per free surface: the pair with the largest participation
        of the surface's states (two real roots, each a mode of that name with
        a note, when the surface motion is aperiodic).
    used : set of int

    Notes
    -----
    Participation factors (:func:`phugoid.core.controls_free.participation`)
    are unit-independent, so a deflection in rad and a speed in m/s compare
    fairly.  A model without surface states returns ``([], set())``.
    """
    present = [(name, st, sd) for name, (st, sd, _) in SURFACE_STATES.items()
               if st in model.states and sd in model.states]
    if not present:
        return [], set()
    vals = np.asarray(vals)
    P = CF.participation(vecs)
    scale = max(1.0, float(np.max(np.abs(vals))))
    used = set(int(i) for i in exclude)
    out = []
    states = model.states
    for name, st, sd in present:
        rows = [states.index(st), states.index(sd)]
        score = P[rows].sum(axis=0)
        order = [int(i) for i in np.argsort(-score) if int(i) not in used]
        if not order:
            break
        i = order[0]
        lam = complex(vals[i])
        if abs(lam.imag) > OSCILLATORY_TOL * scale:
            j = min((k for k in order[1:]), key=lambda k: abs(vals[k] - lam.conjugate()))
            pos = i if lam.imag > 0 else j
            lp = complex(vals[pos])
            out.append(_make_mode(name, [lp, lp.conjugate()], vecs[:, pos], states, (st, sd)))
            used |= {i, j}
        else:
            reals = [k for k in order if abs(complex(vals[k]).imag) <= OSCILLATORY_TOL * scale]
            idx = reals[:2]
            for k in idx:
                out.append(_make_mode(name, [complex(vals[k].real, 0.0)], vecs[:, k], states, (st, sd),
                                      note=f"real root: the {name} motion is aperiodic"))
            used |= set(idx)
    return out, used
