"""MIL-F-8785C Levels on arrays: every criterion of :func:`phugoid.qualities.evaluate` for N points at once.

:func:`levels_batch` takes the mode numbers of N points (flight conditions,
Monte Carlo samples, envelope grid points) as arrays and grades each against
the same limits as the scalar checks of :mod:`phugoid.qualities.longitudinal`
and :mod:`phugoid.qualities.lateral`, read from the same data file through
the same functions of :mod:`phugoid.qualities.mil_f_8785c` (nothing about the
specification is written here).  The result, :class:`BatchLevels`, holds one
:class:`BatchCriterion` per criterion with the Level and the margin to the
Level-1 boundary at every point.

Conventions (those of :mod:`phugoid.qualities.criteria`)
----------------------------------------------------------
Level
    1, 2, 3, 4 (worse than Level 3) and **0 where the criterion was not graded
    at that point** (the mode is absent there: ``nan`` inputs, e.g. a phugoid
    split into real roots has no ``zeta`` criterion, only ``t_double``).
Margin
    Signed distance to the nearest Level-1 boundary in the criterion's unit,
    positive inside Level 1; ``nan`` where the scalar check gives ``None``
    (not finite) or the criterion was not graded.

Inputs mirror :func:`phugoid.qualities.evaluate`: a mode is graded at the
points where its inputs are finite numbers (``nan`` means "not present");
``ph_zeta = nan`` with a ``ph_t_double_s`` that is not ``nan`` is a
non-oscillatory phugoid (``inf``: not divergent); ``roll_tau_s`` zero,
negative or ``-inf`` is a roll mode that does not converge (Level 4);
``spiral_t_double_s = inf`` (or zero/negative) is a stable spiral.
``tests/test_qualities_batch.py`` checks every Level and margin against the
scalar evaluation on random points and on the boundaries, for every class
and category.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from phugoid.errors import DataError
from phugoid.qualities.mil_f_8785c import (
    MODES,
    Bands,
    _dr_rows,
    _nan_to,
    data,
    display_class,
    limits,
    normalize_cap_form,
    normalize_category,
    normalize_class,
    short_period_cap_bands,
    short_period_damping_bands,
    short_period_floor,
)

__all__ = ["BatchCriterion", "BatchLevels", "levels_batch", "grade_bands"]

_LN2 = math.log(2.0)


@dataclass(frozen=True)
class BatchCriterion:
    """One criterion graded at N points.

    Attributes
    ----------
    mode, criterion : str
        As :class:`phugoid.qualities.Criterion` (``"zeta"``, ``"cap"``, ``"omega_n"``,
        ``"zeta_omega_n"``, ``"tau"``, ``"t_double"``).
    value : ndarray, shape (N,)
        The graded quantity in its unit (:data:`phugoid.qualities.criteria.CRITERION_UNITS`);
        ``nan`` where not graded.
    level : ndarray of int8, shape (N,)
        1, 2, 3, 4 (worse than Level 3), 0 where not graded.
    margin : ndarray, shape (N,)
        Signed distance to the Level-1 boundary [unit of value]; ``nan`` where not finite or not graded.
    paragraph : str
    limits : tuple of (level, low, high)
        The bands when they are the same at every point; for the dutch-roll ``zeta_omega_n``
        (which moves with omega_n for Class III and with ``|phi/beta|``) those of the first graded point.
    """

    mode: str
    criterion: str
    value: np.ndarray
    level: np.ndarray
    margin: np.ndarray
    paragraph: str
    limits: Bands = ()

    @property
    def graded(self) -> np.ndarray:
        return self.level > 0

    def probabilities(self) -> dict:
        """Fractions of the points at Level 1, 2, 3, worse (4) and not graded (0) [-]."""
        n = max(self.level.size, 1)
        counts = np.bincount(self.level.astype(np.intp), minlength=5)
        return {"L1": counts[1] / n, "L2": counts[2] / n, "L3": counts[3] / n, "worse": counts[4] / n,
                "not_graded": counts[0] / n}


@dataclass(frozen=True)
class BatchLevels:
    """MIL-F-8785C verdicts of N points (:func:`levels_batch`)."""

    aircraft_class: str
    category: str
    criteria: tuple

    @property
    def size(self) -> int:
        return self.criteria[0].level.size if self.criteria else 0

    def get(self, mode: str, criterion: str) -> BatchCriterion | None:
        for c in self.criteria:
            if c.mode == mode and c.criterion == criterion:
                return c
        return None

    def mode_names(self) -> tuple:
        return tuple(m for m in MODES if any(c.mode == m for c in self.criteria))

    def overall(self, mode: str) -> np.ndarray:
        """Worst Level of ``mode`` over its criteria at each point (0 where none was graded)."""
        crits = [c.level for c in self.criteria if c.mode == mode]
        if not crits:
            return np.zeros(self.size, dtype=np.int8)
        return np.max(np.stack(crits), axis=0)

    def worst(self) -> np.ndarray:
        """Worst Level over every mode graded at each point (0: nothing graded)."""
        if not self.criteria:
            return np.zeros(0, dtype=np.int8)
        return np.max(np.stack([c.level for c in self.criteria]), axis=0)


def grade_bands(value, bands: Bands):
    """(level, margin) of each value against fixed bands, as :func:`phugoid.qualities.criteria.graded_criterion`.

    Parameters
    ----------
    value : ndarray
        Values in the unit of ``bands`` (finite or infinite; ``nan`` gives Level 4 and margin nan).
    bands : tuple of (level, low, high)
        Closed bands, Level 1 first.

    Returns
    -------
    level : ndarray of int8
        The best Level whose band holds the value (a value on a boundary belongs to the better
        Level), 4 when none does.
    margin : ndarray
        Distance to the Level-1 band, positive inside; ``nan`` where not finite.
    """
    v = np.asarray(value, dtype=float)
    level = np.full(v.shape, 4, dtype=np.int8)
    for lv, lo, hi in reversed(bands):
        level[(lo <= v) & (v <= hi)] = lv
    _, lo1, hi1 = bands[0]
    return level, _margin(v, np.float64(lo1), np.float64(hi1))


def _margin(v, lo, hi):
    """Signed distance from v to [lo, hi] (arrays broadcast), as :func:`phugoid.qualities.criteria._margin`;
    ``nan`` where the distance is not finite."""
    with np.errstate(invalid="ignore"):
        inside = (lo <= v) & (v <= hi)
        d_lo = np.where(np.isfinite(lo), v - lo, np.inf)
        d_hi = np.where(np.isfinite(hi), hi - v, np.inf)
        m = np.where(inside, np.minimum(d_lo, d_hi), np.where(v < lo, -(lo - v), -(v - hi)))
    return np.where(np.isfinite(m), m, np.nan)


def _arr(x, n):
    if x is None:
        return np.full(n, np.nan)
    a = np.asarray(x, dtype=float)
    return np.broadcast_to(a, (n,)).astype(float, copy=True) if a.shape != (n,) else a


def _size(*xs) -> int:
    sizes = {np.size(x) for x in xs if x is not None and np.ndim(x) > 0}
    if len(sizes) > 1:
        raise DataError(f"levels_batch: the mode arrays must have one length, got {sorted(sizes)}")
    return sizes.pop() if sizes else 1


def _criterion(mode, name, value, graded, bands, paragraph):
    lv, mg = grade_bands(value, bands)
    return BatchCriterion(mode, name, np.where(graded, value, np.nan), np.where(graded, lv, 0).astype(np.int8),
                          np.where(graded, mg, np.nan), paragraph, bands)


def _short_period(w, z, na, with_cap, cls, cat, form):
    sp = data()["short_period"]
    g = np.isfinite(w) & np.isfinite(z) & (w > 0)
    out = [_criterion("short_period", "zeta", z, g, short_period_damping_bands(cat), sp["damping"]["paragraph"])]
    gc = g & np.isfinite(na) & (na > 0)
    if with_cap:
        bands, _, para = short_period_cap_bands(cat, form)
        with np.errstate(invalid="ignore", divide="ignore"):
            cap = np.where(gc, w * w / np.where(gc, na, 1.0), np.nan)
        out.append(_criterion("short_period", "cap", cap, gc, bands, para))
    if form == "8785C":
        floor = short_period_floor(cls, cat)
        if floor is not None:
            out.append(_criterion("short_period", "omega_n", w, g, floor[0], sp["frequency"]["paragraph"]))
    return out


def _phugoid(z, w, t2, present):
    """3.2.1.2 (oscillatory) and, for a split phugoid, 3.2.1.1 (aperiodic divergence), as
    :func:`phugoid.qualities.phugoid`: both criteria, each graded where it applies."""
    p, ss = data()["phugoid"], data()["speed_stability"]
    osc = present & np.isfinite(z)
    aper = present & ~np.isfinite(z) & ~np.isnan(t2)
    bands = limits("phugoid", aircraft_class="I", category="A")["zeta"]
    lv, mg = grade_bands(z, bands)
    t3 = float(p["level3_t_double_min_s"])
    with np.errstate(invalid="ignore", divide="ignore"):
        t2o = np.where(np.isfinite(t2) & (t2 > 0), t2, np.where((z < 0) & (w > 0), _LN2 / (-z * w), np.inf))
    lv = np.where(lv == 4, np.where(t2o >= t3, 3, 4), lv)
    zeta = BatchCriterion("phugoid", "zeta", np.where(osc, z, np.nan), np.where(osc, lv, 0).astype(np.int8),
                          np.where(osc, mg, np.nan), p["paragraph"], bands)
    t6 = float(ss["level3_t_double_min_s"])
    tt = np.where(aper & (t2 > 0), t2, np.inf)
    lv = np.where(np.isinf(tt), 1, np.where(tt >= t6, 3, 4))
    split = BatchCriterion("phugoid", "t_double", np.where(aper, tt, np.nan), np.where(aper, lv, 0).astype(np.int8),
                           np.full(z.shape, np.nan), ss["paragraph"],
                           ((1, math.inf, math.inf), (2, math.inf, math.inf), (3, t6, math.inf)))
    return [zeta, split]


def _dutch_roll(w, z, pb, cls, cat, phase):
    """Table VI with its text, per point: the ``|phi/beta|`` increment and the Class III cap
    (the arithmetic of :func:`phugoid.qualities.mil_f_8785c.limits` for ``"dutch_roll"``)."""
    dr = data()["dutch_roll"]
    g = np.isfinite(w) & np.isfinite(z) & (w > 0)
    rows = _dr_rows(cls, cat, phase)
    fixed = limits("dutch_roll", aircraft_class=cls, category=cat, flight_phase=phase)
    zw = [np.full(w.shape, _nan_to(r["zeta_omega_n_min"], -math.inf)) for r in rows]
    x = w * w * np.abs(pb)
    thr = float(dr["phi_beta_threshold"])
    up = np.isfinite(x) & (x > thr)
    if up.any():
        inc = dr["phi_beta_increment"]
        zw = [np.where(up, np.maximum(m, 0.0) + float(inc[f"level{k}"]) * (x - thr), m)
              for k, m in zip((1, 2, 3), zw)]
    if cls == "III":
        cap = float(dr["class_III_zeta_cap"]) * w
        zw = [np.minimum(m, cap) for m in zw]
    for k in range(len(zw) - 2, -1, -1):                 # nested minimums (mil_f_8785c._nest_min)
        zw[k] = np.maximum(zw[k], zw[k + 1])
    para = dr["paragraph"]
    value = z * w
    level = np.full(w.shape, 4, dtype=np.int8)
    for k in (3, 2, 1):
        level[value >= zw[k - 1]] = k
    first = int(np.argmax(g)) if g.any() else 0
    zw_bands = tuple((k, float(zw[k - 1][first]), math.inf) for k in (1, 2, 3))
    zwc = BatchCriterion("dutch_roll", "zeta_omega_n", np.where(g, value, np.nan), np.where(g, level, 0).astype(np.int8),
                         np.where(g, _margin(value, zw[0], np.inf), np.nan), para, zw_bands)
    return [_criterion("dutch_roll", "zeta", z, g, fixed["zeta"], para), zwc,
            _criterion("dutch_roll", "omega_n", w, g, fixed["omega_n"], para)]


def levels_batch(*, aircraft_class: str, category: str, sp_omega_n=None, sp_zeta=None, n_alpha=None,
                 ph_zeta=None, ph_omega_n=None, ph_t_double_s=None, dr_omega_n=None, dr_zeta=None,
                 dr_phi_beta=None, roll_tau_s=None, spiral_t_double_s=None, flight_phase: str | None = None,
                 cap_form: str = "8785C") -> BatchLevels:
    """MIL-F-8785C Level and margin of every criterion at N points.

    Parameters
    ----------
    aircraft_class : str
        Aircraft class (:func:`~phugoid.qualities.mil_f_8785c.normalize_class`).
    category : str
        Flight Phase Category ``"A"``, ``"B"`` or ``"C"``.
    sp_omega_n [rad/s], sp_zeta [-], n_alpha [g/rad] : array_like (N,), optional
        Short period; CAP is graded where ``n_alpha`` is finite and positive.
    ph_zeta [-], ph_omega_n [rad/s], ph_t_double_s [s] : array_like (N,), optional
        Phugoid (module notes for a non-oscillatory one).
    dr_omega_n [rad/s], dr_zeta [-], dr_phi_beta [rad/rad] : array_like (N,), optional
        Dutch roll; the ``|phi/beta|`` increment of Table VI applies where ``dr_phi_beta`` is finite.
    roll_tau_s [s] : array_like (N,), optional
    spiral_t_double_s [s] : array_like (N,), optional
        ``inf`` for a stable spiral.
    flight_phase : str, optional
        ``"CO"`` or ``"GA"`` for Table VI's Category A Class IV row.
    cap_form : {"8785C", "1797"}

    Returns
    -------
    BatchLevels
        A mode none of whose inputs is given is absent; a given mode's criteria are listed even
        where not graded at every point (Level 0 there).

    Notes
    -----
    The rules of :func:`phugoid.qualities.evaluate` point by point (MIL-F-8785C 3.2.1.1, 3.2.1.2,
    3.2.2.1.1, 3.2.2.1.2, 3.3.1.1-3.3.1.3), on limits from :mod:`phugoid.qualities.mil_f_8785c`.
    """
    cls = normalize_class(aircraft_class)
    cat = normalize_category(category)
    form = normalize_cap_form(cap_form)
    n = _size(sp_omega_n, sp_zeta, n_alpha, ph_zeta, ph_omega_n, ph_t_double_s, dr_omega_n, dr_zeta, dr_phi_beta,
              roll_tau_s, spiral_t_double_s)
    crits = []
    with np.errstate(invalid="ignore"):
        if sp_omega_n is not None and sp_zeta is not None:
            crits += _short_period(_arr(sp_omega_n, n), _arr(sp_zeta, n), _arr(n_alpha, n), n_alpha is not None,
                                   cls, cat, form)
        if ph_zeta is not None or ph_t_double_s is not None:
            z, t2 = _arr(ph_zeta, n), _arr(ph_t_double_s, n)
            crits += _phugoid(z, _arr(ph_omega_n, n), t2, np.isfinite(z) | ~np.isnan(t2))
        if dr_omega_n is not None and dr_zeta is not None:
            crits += _dutch_roll(_arr(dr_omega_n, n), _arr(dr_zeta, n), _arr(dr_phi_beta, n), cls, cat, flight_phase)
        if roll_tau_s is not None:
            t = _arr(roll_tau_s, n)
            rm = data()["roll_mode"]
            bands = limits("roll_mode", aircraft_class=cls, category=cat)["tau"]
            conv = np.isfinite(t) & (t > 0)
            lv, mg = grade_bands(t, bands)
            present = ~np.isnan(t)
            crits.append(BatchCriterion("roll_mode", "tau", np.where(present, t, np.nan),
                                        np.where(present, np.where(conv, lv, 4), 0).astype(np.int8),
                                        np.where(conv, mg, np.nan), rm["paragraph"], bands))
        if spiral_t_double_s is not None:
            t = _arr(spiral_t_double_s, n)
            present = ~np.isnan(t)
            t = np.where(present & (t > 0), t, np.where(present, np.inf, np.nan))
            bands = limits("spiral", aircraft_class="I", category=cat)["t_double"]
            crits.append(_criterion("spiral", "t_double", t, present, bands, data()["spiral"]["paragraph"]))
    order = {m: i for i, m in enumerate(MODES)}
    crits.sort(key=lambda c: order[c.mode])
    return BatchLevels(aircraft_class=display_class(aircraft_class), category=cat, criteria=tuple(crits))
