"""Longitudinal flying qualities, MIL-F-8785C 3.2: phugoid and short period (with CAP).

Each function takes plain numbers (SI, radians) and returns a tuple of
:class:`~phugoid.qualities.criteria.Criterion`, one per requirement checked.
The mode numbers (omega_n, zeta, time to double) come from
:mod:`phugoid.linear.modes`; the limits from
:mod:`phugoid.qualities.mil_f_8785c`.
"""
from __future__ import annotations

import math

from phugoid.errors import DataError
from phugoid.qualities.criteria import Criterion, finite_number, graded_criterion
from phugoid.qualities.mil_f_8785c import (
    Bands,
    data,
    normalize_cap_form,
    normalize_category,
    normalize_class,
    short_period_cap_bands,
    short_period_damping_bands,
    short_period_floor,
    status_note,
)

__all__ = ["phugoid", "short_period"]


def phugoid(zeta: float | None, omega_n: float | None = None, *,
            t_double_s: float | None = None) -> tuple[Criterion, ...]:
    """Phugoid stability, MIL-F-8785C 3.2.1.2.

    Parameters
    ----------
    zeta : float or None
        Phugoid damping ratio [-]. ``None`` when the phugoid has split into
        two real roots (no oscillation).
    omega_n : float, optional
        Phugoid natural frequency [rad/s]; used to get the time to double of
        an unstable oscillation when ``t_double_s`` is not given.
    t_double_s : float, optional
        Time to double amplitude [s] of an unstable phugoid; ``None`` or
        ``math.inf`` when it does not diverge.

    Returns
    -------
    tuple of Criterion
        One criterion: ``"zeta"`` for an oscillatory phugoid, ``"t_double"``
        for a non-oscillatory one.

    Notes
    -----
    Level 1 zeta >= 0.04, Level 2 zeta >= 0, Level 3 T2 >= 55 s (3.2.1.2).
    Margin is zeta - 0.04. A phugoid split into two real roots is not an
    oscillation; it is graded under 3.2.1.1 instead: no aperiodic airspeed
    divergence for Levels 1 and 2, and a time to double of at least 6 s for
    Level 3. So two stable real roots are Level 1, and a divergent one is
    Level 3 if T2 >= 6 s, else worse than Level 3 (margin ``None``: the
    Level-1 boundary is "no divergence", not a time).
    """
    p = data()["phugoid"]
    verified, note = status_note(p)
    para = p["paragraph"]
    z1, z2 = float(p["level1_zeta_min"]), float(p["level2_zeta_min"])
    t3 = float(p["level3_t_double_min_s"])
    bands: Bands = ((1, z1, math.inf), (2, z2, math.inf))
    t2 = math.inf if t_double_s is None else float(t_double_s)
    if t2 <= 0 or math.isnan(t2):
        raise DataError(f"t_double_s must be positive [s] (None for a non-divergent mode), got "
                        f"{t_double_s}", key="t_double_s")
    if zeta is None:
        ss = data()["speed_stability"]
        sv, snote = status_note(ss)
        t6 = float(ss["level3_t_double_min_s"])
        level = 1 if math.isinf(t2) else (3 if t2 >= t6 else 4)
        return (Criterion("phugoid", "t_double", t2, level, None, ss["paragraph"],
                          ((1, math.inf, math.inf), (2, math.inf, math.inf), (3, t6, math.inf)),
                          sv, snote or "non-oscillatory phugoid: graded as an aperiodic "
                          "airspeed divergence (3.2.1.1)"),)
    z = finite_number("zeta", zeta)
    c = graded_criterion("phugoid", "zeta", z, bands, para, verified=verified, note=note)
    if c.level == 4:  # unstable oscillation: Level 3 if T2 >= 55 s
        if math.isinf(t2) and omega_n is not None:
            w = finite_number("omega_n", omega_n)
            t2 = math.log(2.0) / (-z * w) if z < 0 and w > 0 else math.inf
        if math.isinf(t2):
            raise DataError("an unstable phugoid (zeta < 0) needs t_double_s or omega_n to be "
                            "graded against 3.2.1.2 c", key="t_double_s")
        level = 3 if t2 >= t3 else 4
        c = Criterion(c.mode, c.criterion, c.value, level, c.margin, para, bands, verified,
                      (note + "; " if note else "")
                      + f"zeta < 0: Level 3 needs T2 >= {t3:g} s; T2 = {t2:.4g} s")
    return (c,)


def short_period(omega_n: float, zeta: float, n_alpha: float | None = None, *,
                 aircraft_class: str, category: str,
                 cap_form: str = "8785C") -> tuple[Criterion, ...]:
    """Short-period damping (3.2.2.1.2) and frequency (3.2.2.1.1).

    Parameters
    ----------
    omega_n : float
        Short-period natural frequency omega_nsp [rad/s].
    zeta : float
        Short-period damping ratio zeta_sp [-].
    n_alpha : float, optional
        Steady normal load factor per angle of attack n/alpha [g/rad]. When
        omitted the CAP criterion is skipped.
    aircraft_class : str
        Aircraft class (see :func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    cap_form : {"8785C", "1797"}
        ``"8785C"``: Figures 1-3, CAP band plus omega_nsp floor.
        ``"1797"``: MIL-HDBK-1797 CAP form, CAP band only.

    Returns
    -------
    tuple of Criterion
        ``"zeta"`` (Table IV), ``"cap"`` when ``n_alpha`` is given, and
        ``"omega_n"`` when the figure has a floor for this category and class
        (Figures 1 and 3; Figure 2 has none).

    Notes
    -----
    CAP = omega_nsp**2 / (n/alpha) [(rad/s)^2/(g/rad)], the control
    anticipation parameter: the sloping boundaries of Figures 1-3 are lines
    of constant CAP (MIL-F-8785C 3.2.2.1.1).
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    form = normalize_cap_form(cap_form)
    w = finite_number("omega_n", omega_n)
    z = finite_number("zeta", zeta)
    if w <= 0:
        raise DataError(f"omega_n must be positive [rad/s], got {w}", key="omega_n")
    sp = data()["short_period"]
    out: list[Criterion] = []
    v, note = status_note(sp["damping"])
    out.append(graded_criterion("short_period", "zeta", z, short_period_damping_bands(cat),
                                sp["damping"]["paragraph"], verified=v, note=note))
    if n_alpha is not None:
        na = finite_number("n_alpha", n_alpha)
        if na <= 0:
            raise DataError(f"n_alpha must be positive [g/rad], got {na}", key="n_alpha")
        bands, meta, para = short_period_cap_bands(cat, form)
        v, note = status_note(meta)
        out.append(graded_criterion("short_period", "cap", w * w / na, bands, para,
                                    verified=v, note=note))
    if form == "8785C":
        floor = short_period_floor(cls, cat)
        if floor is not None:
            bands, row = floor
            v, note = status_note(row)
            out.append(graded_criterion("short_period", "omega_n", w, bands,
                                        sp["frequency"]["paragraph"], verified=v, note=note))
    return tuple(out)
