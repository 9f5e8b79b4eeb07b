"""Pilot-input library: sampled control and disturbance time histories.

Every function takes a time vector ``t`` [s] and returns an array of the same
length with the input value at each sample, in SI units (radians for control
surfaces).  Samples are meant for a zero-order hold: ``u[k]`` acts over
``[t[k], t[k+1])``.  A sample belongs to an interval ``[start, end)`` when
``start <= t[k] < end`` up to a tolerance of 1e-9 of the time step, so that
``0.025 * 200`` lands on 5 s and not on 4.999999.

The five elevator manoeuvres of Gehlot et al. (2019) (Appendix A, Boeing 747 MATLAB
script) are reproduced index for index by :func:`b747_study_maneuver`.
"""
from __future__ import annotations

import math

import numpy as np

from phugoid.errors import DataError

__all__ = [
    "step", "pulse", "impulse", "doublet", "multi_doublet", "three_two_one_one",
    "chirp", "ramp", "from_samples", "b747_study_time", "b747_study_maneuver",
    "B747_STUDY_MANEUVERS", "INPUT_SHAPES", "make_input",
]


# ---------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------

def _time(t) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0:
        raise DataError(f"t must be a non-empty 1-D array of times [s], got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise DataError("t must be finite (no NaN or inf)")
    if t.size > 1 and np.any(np.diff(t) <= 0):
        raise DataError("t must be strictly increasing")
    return t


def _tol(t: np.ndarray) -> float:
    if t.size > 1:
        return 1e-9 * float(np.min(np.diff(t)))
    return 1e-12


def _window(t: np.ndarray, start: float, end: float) -> np.ndarray:
    """Boolean mask of the samples with ``start <= t < end`` (tolerant)."""
    tol = _tol(t)
    return (t >= start - tol) & (t < end - tol)


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not (np.isfinite(value) and value > 0):
        raise DataError(f"{name} must be a positive number of seconds, got {value}")
    return value


# ---------------------------------------------------------------------------
# standard shapes
# ---------------------------------------------------------------------------

def step(t, *, amplitude: float, start: float = 0.0) -> np.ndarray:
    """Step of height ``amplitude`` from ``start`` on.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Step height [rad for surfaces, SI otherwise].
    start : float
        Time of the step [s].

    Returns
    -------
    ndarray
        ``amplitude`` where ``t >= start``, else 0.
    """
    t = _time(t)
    return np.where(t >= start - _tol(t), float(amplitude), 0.0)


def pulse(t, *, amplitude: float, start: float, width: float) -> np.ndarray:
    """Rectangular pulse of height ``amplitude`` on ``[start, start + width)``.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Pulse height [rad for surfaces].
    start : float
        Pulse start [s].
    width : float
        Pulse duration [s].
    """
    t = _time(t)
    width = _positive("width", width)
    return np.where(_window(t, start, start + width), float(amplitude), 0.0)


def impulse(t, *, area: float, start: float = 0.0) -> np.ndarray:
    """Discrete approximation of an impulse: one sample of height ``area / dt``.

    Parameters
    ----------
    t : array_like
        Sample times [s], uniform spacing ``dt``.
    area : float
        Impulse strength [rad s for surfaces].
    start : float
        Time of the impulse [s]; the first sample at or after ``start`` carries it.

    Notes
    -----
    Under a zero-order hold this is a pulse of width ``dt`` and the same area;
    it tends to the Dirac impulse response as ``dt -> 0``.  Gehlot et al. (2019) calls
    its 5- and 15-sample pulses "impulses"; those are in :func:`b747_study_maneuver`.
    """
    t = _time(t)
    if t.size < 2:
        raise DataError("impulse needs at least two samples to know dt")
    k = int(np.searchsorted(t, start - _tol(t)))
    u = np.zeros_like(t)
    if k < t.size - 1:
        u[k] = float(area) / (t[k + 1] - t[k])
    return u


def doublet(t, *, amplitude: float, start: float, width: float) -> np.ndarray:
    """Doublet: ``+amplitude`` for ``width``, then ``-amplitude`` for ``width``.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Height of the first half [rad]; pass a negative value for a
        trailing-edge-up first half (as Gehlot et al. (2019) does).
    start : float
        Start of the first half [s].
    width : float
        Duration of each half [s] (the doublet lasts ``2 * width``).
    """
    t = _time(t)
    width = _positive("width", width)
    a = float(amplitude)
    return (np.where(_window(t, start, start + width), a, 0.0)
            + np.where(_window(t, start + width, start + 2 * width), -a, 0.0))


def multi_doublet(t, *, amplitudes, start: float, width: float, spacing: float | None = None) -> np.ndarray:
    """A train of doublets with the given first-half amplitudes.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitudes : sequence of float
        First-half height of each doublet [rad].
    start : float
        Start of the first doublet [s].
    width : float
        Half-duration of every doublet [s].
    spacing : float, optional
        Time between the starts of successive doublets [s]; default
        ``2 * width`` (back to back).
    """
    width = _positive("width", width)
    spacing = 2 * width if spacing is None else _positive("spacing", spacing)
    t = _time(t)
    u = np.zeros_like(t)
    for i, a in enumerate(np.atleast_1d(np.asarray(amplitudes, dtype=float))):
        u = u + doublet(t, amplitude=a, start=start + i * spacing, width=width)
    return u


def three_two_one_one(t, *, amplitude: float, start: float, unit: float) -> np.ndarray:
    """The 3-2-1-1 system-identification input.

    Pulses of ``+a, -a, +a, -a`` lasting ``3, 2, 1, 1`` times ``unit``, back to back.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Pulse height [rad].
    start : float
        Start of the first pulse [s].
    unit : float
        Duration of the shortest pulse [s] (the input lasts ``7 * unit``).

    Notes
    -----
    Koehler's 3-2-1-1 manoeuvre (DLR), e.g. Jategaonkar, *Flight Vehicle System
    Identification*, AIAA 2006, sec. 2.5.
    """
    t = _time(t)
    unit = _positive("unit", unit)
    u = np.zeros_like(t)
    t0 = float(start)
    for n, sign in zip((3, 2, 1, 1), (1.0, -1.0, 1.0, -1.0)):
        u = np.where(_window(t, t0, t0 + n * unit), sign * float(amplitude), u)
        t0 += n * unit
    return u


def chirp(t, *, amplitude: float, f0_hz: float, f1_hz: float, start: float, duration: float,
          method: str = "linear") -> np.ndarray:
    """Frequency sweep ``amplitude * sin(phase(t))`` from ``f0_hz`` to ``f1_hz``.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Sweep amplitude [rad].
    f0_hz, f1_hz : float
        Start and end frequencies [Hz].
    start : float
        Start of the sweep [s]; zero before.
    duration : float
        Sweep length [s]; zero after ``start + duration``.
    method : {"linear", "logarithmic"}
        Frequency law, as in :func:`scipy.signal.chirp`.

    Notes
    -----
    The phase starts at zero so the sweep starts without a jump.
    """
    from scipy.signal import chirp as _chirp

    t = _time(t)
    duration = _positive("duration", duration)
    if not (f0_hz > 0 and f1_hz > 0 and math.isfinite(f0_hz) and math.isfinite(f1_hz)):
        raise DataError("f0_hz and f1_hz must be positive, finite frequencies [Hz]")
    if t.size > 1:
        nyquist = 0.5 / float(np.max(np.diff(t)))
        if max(f0_hz, f1_hz) > nyquist:
            raise DataError(f"chirp frequencies up to {max(f0_hz, f1_hz):.4g} Hz cannot be sampled at this time "
                            f"step: keep them below the Nyquist frequency {nyquist:.4g} Hz (or lower --dt)")
    if method not in ("linear", "logarithmic"):
        raise DataError(f"method must be 'linear' or 'logarithmic', got {method!r}")
    on = _window(t, start, start + duration)
    u = np.zeros_like(t)
    tau = t[on] - start
    u[on] = float(amplitude) * _chirp(tau, f0=f0_hz, t1=duration, f1=f1_hz, method=method, phi=-90.0)
    return u


def ramp(t, *, amplitude: float, start: float, duration: float) -> np.ndarray:
    """Ramp from 0 at ``start`` to ``amplitude`` at ``start + duration``, then held.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    amplitude : float
        Final value [rad].
    start : float
        Ramp start [s].
    duration : float
        Ramp length [s].
    """
    t = _time(t)
    duration = _positive("duration", duration)
    return float(amplitude) * np.clip((t - start) / duration, 0.0, 1.0)


def from_samples(t, t_samples, values, *, kind: str = "hold") -> np.ndarray:
    """Resample a user-given (time, value) table onto ``t``.

    Parameters
    ----------
    t : array_like
        Output sample times [s].
    t_samples : array_like
        Times of the table [s], strictly increasing.
    values : array_like
        Values of the table [SI].
    kind : {"hold", "linear"}
        ``"hold"``: each value holds until the next table time (zero-order
        hold, keeps step edges sharp); ``"linear"``: linear interpolation.
        Before the first table time the first value is used, after the last
        the last value.
    """
    t = _time(t)
    ts = _time(t_samples)
    v = np.asarray(values, dtype=float)
    if v.shape != ts.shape:
        raise DataError(f"values must match t_samples: {v.shape} vs {ts.shape}")
    if not np.all(np.isfinite(v)):
        raise DataError("values must be finite (no NaN or inf)")
    if kind == "linear":
        return np.interp(t, ts, v)
    if kind != "hold":
        raise DataError(f"kind must be 'hold' or 'linear', got {kind!r}")
    tol = 1e-9 * (float(np.min(np.diff(ts))) if ts.size > 1 else 1.0)
    idx = np.searchsorted(ts, t + tol, side="right") - 1
    return v[np.clip(idx, 0, v.size - 1)]


# ---------------------------------------------------------------------------
# Gehlot et al. (2019) Appendix A
# ---------------------------------------------------------------------------

#: Gehlot et al. (2019)'s own degree-to-radian factor (``deg2rad = 1/57.3`` in its script).
B747_STUDY_DEG_PER_RAD = 57.3

# Each manoeuvre as the script's sequence of ``for i = a:b, de(i,1) = v/57.3``
# loops (MATLAB 1-based, inclusive, applied in order so later loops overwrite
# earlier ones, e.g. ``216:400`` then ``400:415``).  Values in degrees.
_B747_STUDY_LOOPS: dict[int, tuple[tuple[int, int, float], ...]] = {
    1: ((1, 200, 0.0), (201, 205, -4.0), (206, 1200, 0.0), (1201, 1205, 4.0),
        (1206, 12001, 0.0)),
    2: ((1, 200, 0.0), (201, 215, -4.0), (216, 400, 0.0), (400, 415, 4.0),
        (416, 800, 0.0), (801, 815, -2.0), (816, 1000, 0.0), (1001, 1015, 2.0),
        (1016, 12001, 0.0)),
    3: ((1, 200, 0.0), (201, 400, -2.0), (400, 1200, 0.0), (1201, 1400, 2.0),
        (1401, 12001, 0.0)),
    4: ((1, 200, 0.0), (201, 300, -2.0), (301, 1600, 0.0), (1601, 1700, 2.0),
        (1701, 3000, 0.0), (3001, 3100, -1.0), (3101, 4400, 0.0), (4401, 4500, 1.0),
        (4501, 12001, 0.0)),
    5: ((1, 200, 0.0), (201, 500, -2.0), (501, 800, 2.0), (801, 1100, -2.0),
        (1101, 1400, 2.0), (1401, 1700, -2.0), (1701, 2000, 2.0), (2001, 2500, -2.0),
        (2501, 12001, 0.0)),
}

#: Names of the Gehlot et al. (2019) manoeuvres (the script's menu entries).
B747_STUDY_MANEUVERS: dict[str, str] = {
    "b747-study-1": "single doublet impulse",
    "b747-study-2": "multiple doublet impulses",
    "b747-study-3": "single doublet",
    "b747-study-4": "multiple doublets",
    "b747-study-5": "custom sequence (New_by_MS_SIR)",
}

#: Hidden aliases: the manoeuvres' names in phugoid 0.1 (accepted, never listed).
_OLD_NAMES = {f"seed003-{k}": f"b747-study-{k}" for k in range(1, 6)}


def maneuver_name(name: str) -> str:
    """The current name of a manoeuvre given by its current or its old (0.1) name, case-insensitive."""
    key = str(name).strip().lower()
    return _OLD_NAMES.get(key, key)


def b747_study_time() -> np.ndarray:
    """The script's time vector ``t = 0:0.025:300`` (12001 samples) [s].

    Notes
    -----
    Built as MATLAB's colon operator does (``a + k d`` for the first half,
    ``b - (n - k) d`` for the second), so the last sample is exactly 300.
    """
    n = 12000
    k = np.arange(n + 1, dtype=float)
    t = 0.0 + k * 0.025
    half = k > n / 2
    t[half] = 300.0 - (n - k[half]) * 0.025
    return t


def b747_study_maneuver(name: str | int) -> tuple[np.ndarray, np.ndarray]:
    """One of the five elevator manoeuvres of Gehlot et al. (2019), exactly as its script builds it.

    Parameters
    ----------
    name : str or int
        ``"b747-study-1"`` ... ``"b747-study-5"`` (or 1 ... 5): single doublet
        impulse, multiple doublet impulses, single doublet, multiple doublets,
        custom sequence.

    Returns
    -------
    t : ndarray, shape (12001,)
        ``0:0.025:300`` [s].
    de : ndarray, shape (12001,)
        Elevator deflection [rad], ``value_deg / 57.3`` as in the script.

    Notes
    -----
    Gehlot et al. (2019) (Boeing 747 longitudinal simulation, Appendix A, "Small Library
    of pilot maneuvers").  The script's MATLAB 1-based inclusive ranges are
    applied in order, so overlapping ranges overwrite as in MATLAB: in
    manoeuvre 2 sample 400 (t = 9.975 s) is +4 deg, in manoeuvre 3 sample 400
    is 0.  Its degree factor is 57.3, not 180/pi.
    """
    if isinstance(name, (int, np.integer)):
        number = int(name)
    else:
        key = str(name).strip().lower()
        key = _OLD_NAMES.get(key, key)
        if key not in B747_STUDY_MANEUVERS:
            raise DataError(f"unknown manoeuvre {name!r}: expected one of {', '.join(B747_STUDY_MANEUVERS)}")
        number = int(key.rsplit("-", 1)[1])
    if number not in _B747_STUDY_LOOPS:
        raise DataError(f"Gehlot et al. (2019) manoeuvre number must be 1..5, got {number}")
    de = np.zeros(12001)
    for first, last, value_deg in _B747_STUDY_LOOPS[number]:
        de[first - 1:last] = value_deg / B747_STUDY_DEG_PER_RAD
    return b747_study_time(), de


# ---------------------------------------------------------------------------
# name -> shape (for the command line)
# ---------------------------------------------------------------------------

#: Input shapes available by name, with the keyword arguments each needs.
INPUT_SHAPES: dict[str, tuple[str, ...]] = {
    "step": ("amplitude", "start"),
    "pulse": ("amplitude", "start", "width"),
    "impulse": ("area", "start"),
    "doublet": ("amplitude", "start", "width"),
    "3211": ("amplitude", "start", "unit"),
    "chirp": ("amplitude", "f0_hz", "f1_hz", "start", "duration"),
    "ramp": ("amplitude", "start", "duration"),
}

_SHAPE_FUNCS = {
    "step": step, "pulse": pulse, "impulse": impulse, "doublet": doublet,
    "3211": three_two_one_one, "chirp": chirp, "ramp": ramp,
}


def make_input(kind: str, t, **params) -> np.ndarray:
    """Build a named input shape on ``t``.

    Parameters
    ----------
    kind : str
        One of :data:`INPUT_SHAPES` (``"step"``, ``"pulse"``, ``"impulse"``,
        ``"doublet"``, ``"3211"``, ``"chirp"``, ``"ramp"``).
    t : array_like
        Sample times [s].
    **params
        The keyword arguments of the shape function (SI, radians); extra
        keywords are ignored so one parameter set can serve every shape.
    """
    if kind not in _SHAPE_FUNCS:
        raise DataError(f"unknown input shape {kind!r}: expected one of {', '.join(_SHAPE_FUNCS)}")
    need = INPUT_SHAPES[kind]
    missing = [p for p in need if params.get(p) is None and p != "start"]
    if missing:
        raise DataError(f"input '{kind}' needs {', '.join(missing)}")
    kwargs = {p: params[p] for p in need if params.get(p) is not None}
    return _SHAPE_FUNCS[kind](t, **kwargs)
