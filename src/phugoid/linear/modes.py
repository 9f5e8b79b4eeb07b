"""Named modes of a linear model: short period, phugoid, dutch roll, roll, spiral.

The result types Mode and ModeTable are in :mod:`phugoid.linear.mode_table` (and importable from here);
the metrics (omega_n, zeta, T1/2, T2, P, C1/2, tau) in :mod:`phugoid.core.eigen`; the participation
factors that name the control-surface modes in :mod:`phugoid.core.controls_free`.

:func:`find_modes` computes eigenvalues and eigenvectors and names each root
or pair.  Identification never assumes the textbook pattern: a longitudinal
pair that splits into two real roots, or a dutch roll that does, is reported
as ``aperiodic`` with a note, never forced into a name.

A four-state stability-axis model in the usual pattern (two longitudinal pairs; a dutch roll, roll
and spiral) takes the compiled kernel where it is built (:func:`_compiled_table`: roots, eigenvectors
and metrics in C, ``modes_one`` of :mod:`phugoid.core.modal.compiled`, about 5 us a table).  Otherwise one LAPACK call per model
(:func:`phugoid.core.eigen.eig_lists`); the naming and the metrics then work on Python complex
numbers (no numpy call per mode), so one model's table takes tens of microseconds.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.core import controls_free as CF
from phugoid.core import eigen as E
from phugoid.core.modal import compiled
from phugoid.linear.mode_table import Mode, ModeTable, _argmax_abs, _make_mode, _mode, _new, _r, _set  # noqa: F401
from phugoid.linear.model import LinearModel
from phugoid.surfaces import SURFACE_STATES

OSCILLATORY_TOL = 1e-9
#: roots below this fraction of the largest root's magnitude are neutral (exactly zero)
NEUTRAL_TOL = 1e-10
NEAR_NEUTRAL = 0.05   # a real root led by h, x or psi and under 5 % of every other root is neutral-state



def _split(vals, vecs, scale=None):
    """Pairs (positive-imaginary representative, vector) and reals (value, vector), from lists of
    eigenvalues (complex) and eigenvectors (lists of complex); ``scale``: max(1, max |vals|) if known."""
    pairs, reals = [], []
    if scale is None:
        scale = max(1.0, max(map(abs, vals), default=0.0))
    tol = OSCILLATORY_TOL * scale
    for lam, v in zip(vals, vecs):
        if abs(lam.imag) > tol:
            if lam.imag > 0:
                pairs.append((lam, v))
        else:  # a real root: its vector real too when every imaginary part is round-off (np.allclose's 1e-8)
            real_vec = all(abs(x.imag) <= 1e-8 for x in v)
            reals.append((complex(lam.real, 0.0), [complex(x.real, 0.0) for x in v] if real_vec else v))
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
    s = model.states[_argmax_abs(v)]
    return {"x": "range", "h": "altitude", "psi": "heading"}.get(s, "neutral")


_SURFACE_STATE_NAMES = frozenset(x for st, sd, _ in SURFACE_STATES.values() for x in (st, sd))


def find_modes(model, *, states=None, axes=None, V0=None) -> ModeTable:
    """Eigenvalues and named modes of a LinearModel, control.StateSpace or matrix (states, axes, V0 [m/s]: LinearModel.coerce).

    Notes
    -----
    Longitudinal: with two pairs the faster is the short period and the slower
    the phugoid.  With one pair and real roots, the pair is the phugoid when
    its eigenvector is speed-dominated (``|u/V0| > |alpha|``), else the short
    period (when V0 is unknown: phugoid if it is slower than every real root);
    the real roots are then ``aperiodic``, with a note naming the mode that
    split.  Lateral: the pair with the largest sideslip content is the dutch
    roll; of the real roots the fastest is the roll mode and the slowest the
    spiral.  Zero roots of the 5th/6th-order forms are named by their state.
    Models with free control surfaces (:mod:`phugoid.linear.controls_free`) first set
    aside the surface modes (``elevator``, ``rudder``, ``aileron``) by
    participation factor; the airframe modes are then named as above.

    The usual patterns of the four-state forms by the compiled kernel (:func:`_compiled_table`, the
    same names and fields); everything else by one LAPACK call (:func:`phugoid.core.eigen.eig`, the
    eigenvalues and vectors of :func:`numpy.linalg.eig`), the naming and the metrics on Python
    complex numbers.
    """
    model = LinearModel.coerce(model, states=states, axes=axes, V0=V0)
    table = _compiled_table(model)
    if table is not None:
        return table
    raw, vecs, w, v = E.eig_lists(model.A)  # vecs[i]: the eigenvector of raw[i]
    states = model.states
    mags = [abs(l) for l in raw]
    scale = max(1.0, max(mags, default=0.0))
    # a root within round-off of zero (NEUTRAL_TOL relative to the largest) is zero: a matrix's
    # heading root of 5.7e-17 1/s is neutral, not a divergence with T2 = 1.2e16 s
    tol = NEUTRAL_TOL * scale
    vals, modes, named = raw, [], set()
    if min(mags, default=tol) < tol:
        vals = [0j if x < tol else l for l, x in zip(raw, mags)]
        neutral = [i for i, l in enumerate(vals) if l == 0 and states[_argmax_abs(vecs[i])] in ("x", "h", "psi")]
        modes = [_make_mode(_neutral_name(model, vecs[i]), [complex(vals[i].real, 0)], vecs[i], states, ())
                 for i in neutral]
        named = set(neutral)
    # nearly neutral: a real root under NEAR_NEUTRAL of the others, its eigenvector h, x or psi alone
    # (height mode, Etkin; JSBSim's heading); a spiral's phi is V|lambda|/g of its psi: not alone
    for i, l in enumerate(vals):
        others = [x for k, x in enumerate(mags) if k != i and k not in named]
        j = _argmax_abs(vecs[i])
        if (i not in named and l != 0 and l.imag == 0 and states[j] in ("x", "h", "psi") and others
                and mags[i] < NEAR_NEUTRAL * min(others)
                and all(abs(c) < NEAR_NEUTRAL / 5 * abs(vecs[i][j]) for k, c in enumerate(vecs[i]) if k != j)):
            modes.append(_make_mode(_neutral_name(model, vecs[i]), [vals[i]], vecs[i], states, ()))
            named.add(i)
    if not _SURFACE_STATE_NAMES.isdisjoint(states):
        # free control surfaces: their modes are named by phugoid.linear.controls_free, on the arrays
        # numpy.linalg.eig returns (real when every root is)
        if not w.imag.any():
            w, v = w.real, v.real
        surf, surf_idx = surface_modes(model, np.where(np.abs(w) < tol, 0.0, w), v, exclude=sorted(named))
        modes += surf
        named |= surf_idx
    if named:
        keep = [i for i in range(len(raw)) if i not in named]
        pairs, reals = _split([vals[i] for i in keep], [vecs[i] for i in keep])
    else:
        pairs, reals = _split(vals, vecs, scale)
    if model.axes == "longitudinal":
        modes += _name_longitudinal(model, pairs, reals)
    else:
        modes += _name_lateral(model, pairs, reals)
    order = _ORDER
    modes.sort(key=lambda m: (order.get(m.name, 5), -abs(m.eigenvalues[0])))
    table = _new(ModeTable)  # as ModeTable(model=..., eigenvalues=..., modes=...) builds it
    _set(table, "__dict__", {"model": model, "eigenvalues": tuple(raw), "modes": tuple(modes)})
    return table


#: the state tuples of the compiled path, with its axis code (0 longitudinal, 1 lateral)
_COMPILED_STATES = {("u", "alpha", "q", "theta"): 0, ("u", "w", "q", "theta"): 0,
                    ("beta", "p", "r", "phi"): 1, ("v", "p", "r", "phi"): 1}
_AXIS_CODE = {"longitudinal": 0, "lateral": 1}
_ONE_MATRIX = compiled.one_matrix_kernel()


def _compiled_table(model: LinearModel):
    """The ModeTable of ``model`` by the compiled kernel, or ``None`` for the general path.

    The kernel (``modes_one`` in ``phugoid/core/modal/_cmodes.c``) takes the usual patterns of the
    four-state stability-axis forms: longitudinal two pairs (short period, phugoid), lateral one pair
    and two real roots (dutch roll, roll, spiral), no root within NEUTRAL_TOL of zero.  The roots are
    those of the poly path (:mod:`phugoid.core.modal.poly`, trusted to its tests or refused), the
    eigenvectors the adjugate columns of A - lambda I, scaled and measured as :func:`phugoid.linear.mode_table._mode` does, the
    names by the rules below.  Anything else (another pattern, roots it cannot vouch for, a matrix
    that is not float64 and C-contiguous) returns ``None``.  ``tests/test_speed_single.py`` checks
    the two paths equal.
    """
    kernel = _ONE_MATRIX
    if kernel is None or _COMPILED_STATES.get(model.states) != _AXIS_CODE.get(model.axes):
        return None
    A = model.A
    if A.dtype != np.float64 or not A.flags.c_contiguous:
        return None
    out = kernel(A, _AXIS_CODE[model.axes], NEUTRAL_TOL, OSCILLATORY_TOL)
    if out is None:
        return None
    eigenvalues, rows = out
    states = model.states
    modes = []
    for name, lams, wn, zeta, wd, period_, t_half, t_double, c_half, tau, vec in rows:
        mode = _new(Mode)  # as _mode builds it
        _set(mode, "__dict__", {
            "name": name, "eigenvalues": lams, "wn": wn, "zeta": zeta, "wd": wd, "period_s": period_,
            "t_half_s": t_half, "t_double_s": t_double, "cycles_to_half": c_half, "tau_s": tau, "states": states,
            "eigenvector": vec, "roll_slip_ratio": None, "roll_slip_ratio_equivalent": None, "note": ""})
        modes.append(mode)
    if name == "spiral":  # lateral: the dutch roll's roll-to-sideslip ratios
        d = modes[0].__dict__
        d["roll_slip_ratio"], d["roll_slip_ratio_equivalent"] = _roll_slip(model, d["eigenvector"])
    table = _new(ModeTable)
    _set(table, "__dict__", {"model": model, "eigenvalues": eigenvalues, "modes": tuple(modes)})
    return table


_ORDER = {"short_period": 0, "phugoid": 1, "dutch_roll": 0, "roll": 1, "spiral": 2}


def _pair_mode(name, pair, states, refs, note="", roll_slip=(None, None)):
    lam, v = pair
    return _mode(name, (lam, lam.conjugate()), v, states, refs, note, roll_slip[0], roll_slip[1])


SP_REFS = ("alpha", "w", "q")
PH_REFS = ("u", "V", "theta", "gamma")


def _name_longitudinal(model, pairs, reals):
    states = model.states
    out = []
    if len(pairs) >= 2:
        pairs = sorted(pairs, key=lambda p: -abs(p[0]))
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
        out.append(_mode("aperiodic", (lam,), v, states, PH_REFS if "phugoid" in (split or "") else SP_REFS, note))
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
        if len(pairs) > 1:
            pairs = sorted(pairs, key=lambda p: -_slip_content(model, p[1]))
        dr = pairs[0]
        out.append(_pair_mode("dutch_roll", dr, states, ("beta", "v", "r"), roll_slip=_roll_slip(model, dr[1])))
        for p in pairs[1:]:
            out.append(_pair_mode("roll_spiral", p, states, ("phi", "p"),
                                  note="coupled roll-spiral oscillation"))
    if len(reals) > 1:
        reals = sorted(reals, key=lambda x: -abs(x[0]))
    n_named = 2 if len(pairs) <= 1 else 0
    for k, (lam, v) in enumerate(reals):
        if n_named and k == 0:
            out.append(_mode("roll", (lam,), v, states, ("p", "phi")))
        elif n_named and k == len(reals) - 1:
            out.append(_mode("spiral", (lam,), v, states, ("phi", "r")))
        else:
            out.append(_mode("aperiodic", (lam,), v, states, ("beta", "v", "p"),
                             "real root: the dutch roll has split into real roots" if not pairs else "real root"))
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
