"""The result of a Monte Carlo over uncertain derivatives: :class:`UncertaintyResult`.

Per sample: the parameter values, each named mode's eigenvalue and its
MIL-F-8785C verdicts (:func:`phugoid.qualities.batch.levels_batch`); and the
summaries people read: each mode's omega_n, zeta, T2 ... with quantiles, the
probability of each Level per criterion, and the parameters that drive the
spread (first-order Sobol indices, :mod:`phugoid.envelope.uncertainty_sobol`).
Nothing here prints.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from phugoid.envelope.uncertainty_sobol import first_order_indices
from phugoid.errors import DataError, ModelError
from phugoid.io.tables import render

__all__ = ["UncertaintyResult", "QUANTITIES", "QUANTITY_UNITS", "DRIVER_QUANTITY", "mode_quantity", "format_value"]

#: quantities reported per mode
QUANTITIES = {"short_period": ("wn", "zeta", "t2"), "phugoid": ("wn", "zeta", "t2"),
              "dutch_roll": ("wn", "zeta", "t2"), "roll": ("tau",), "spiral": ("sigma", "t2")}
QUANTITY_UNITS = {"wn": "rad/s", "zeta": "-", "t2": "s", "tau": "s", "sigma": "1/s"}
#: the quantity whose spread the drivers are ranked by
DRIVER_QUANTITY = {"short_period": "zeta", "phugoid": "zeta", "dutch_roll": "zeta", "roll": "tau", "spiral": "sigma"}
_LN2 = math.log(2.0)
_QUANTILE = "inverted_cdf"          # the sample quantile, well defined with infinite values (T2 of a stable mode)


def mode_quantity(lam, quantity: str) -> np.ndarray:
    """A quantity of eigenvalues ``lam`` (nan where the mode is absent).

    ``wn`` = |lambda| [rad/s] and ``zeta`` = -Re/|lambda| (pairs); ``t2`` = ln 2/Re [s] for a
    growing root, inf for a decaying one; ``tau`` = -1/Re [s] (real roots); ``sigma`` = Re [1/s].
    (XV-5A report, GE R64FPD151, Tables 3.7-3.13; :mod:`phugoid.core.eigen`.)
    """
    lam = np.asarray(lam, dtype=complex)
    s = lam.real
    with np.errstate(divide="ignore", invalid="ignore"):
        if quantity == "wn":
            return np.abs(lam)
        if quantity == "zeta":
            return -s / np.abs(lam)
        if quantity == "t2":
            return np.where(np.isnan(s), np.nan, np.where(s > 0, _LN2 / np.where(s > 0, s, 1.0), np.inf))
        if quantity == "tau":
            return np.where(s != 0, -1.0 / np.where(s != 0, s, 1.0), np.where(np.isnan(s), np.nan, -np.inf))
        if quantity == "sigma":
            return s.copy()
    raise DataError(f"unknown quantity '{quantity}'; expected one of {', '.join(QUANTITY_UNITS)}")


@dataclass(frozen=True)
class UncertaintyResult:
    """A Monte Carlo of one flight condition (:func:`phugoid.monte_carlo`).

    Attributes
    ----------
    aircraft, condition : str
    samples : int
    seed : int or None
    names : tuple of str
        The uncertain parameters (rows of ``X``).
    nominal, std : ndarray (P,)
        Their nominal values and the standard deviations of their distributions [SI, per rad].
    X : ndarray (P, N)
        The samples [SI, per rad].
    eigenvalues : dict
        Mode name -> (N,) complex eigenvalue [1/s] (positive imaginary part; nan where absent).
    n_alpha, dr_phi_beta, phugoid_split_t2 : ndarray (N,)
        n/alpha [g/rad], dutch-roll ``|phi/beta|`` [rad/rad], time to double of a split phugoid [s].
    levels : BatchLevels or None
        MIL-F-8785C verdicts of every sample (None without a class and category).
    aircraft_class, category : str or None
    defaulted : tuple of str
        Parameters whose distribution came from a default sigma (``--sigma-pct``).
    source : str
        Where the distributions came from.
    notes : tuple of str
    elapsed_s : float
    """

    aircraft: str
    condition: str
    samples: int
    seed: int | None
    names: tuple
    nominal: np.ndarray
    std: np.ndarray
    X: np.ndarray
    eigenvalues: dict
    n_alpha: np.ndarray
    dr_phi_beta: np.ndarray
    phugoid_split_t2: np.ndarray
    levels: object = None
    aircraft_class: str | None = None
    category: str | None = None
    defaulted: tuple = ()
    source: str = ""
    notes: tuple = ()
    elapsed_s: float = float("nan")
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    # -- per-sample arrays -------------------------------------------------
    def modes(self) -> tuple:
        """The modes present in at least one sample."""
        return tuple(m for m in QUANTITIES if m in self.eigenvalues and np.isfinite(self.eigenvalues[m].real).any())

    def quantity(self, mode: str, quantity: str) -> np.ndarray:
        """One quantity of one mode at every sample (:func:`mode_quantity`)."""
        if mode not in self.eigenvalues:
            raise ModelError(f"no mode '{mode}' (modes: {', '.join(self.eigenvalues)})")
        return mode_quantity(self.eigenvalues[mode], quantity)

    def parameter(self, name: str) -> np.ndarray:
        try:
            return self.X[self.names.index(name)]
        except ValueError:
            raise ModelError(f"'{name}' is not an uncertain parameter ({', '.join(self.names)})") from None

    # -- summaries --------------------------------------------------------
    def stats_rows(self) -> list:
        """(mode, quantity, mean, std, q05, q50, q95, unit, present) per mode and quantity.

        Over the samples where the mode is present (``present`` the fraction of them); mean and
        std are nan when a value is infinite (a T2 of a stable sample), the quantiles are sample
        quantiles (``inverted_cdf``).
        """
        rows = []
        for mode in self.modes():
            for q in QUANTITIES[mode]:
                v = self.quantity(mode, q)
                v = v[~np.isnan(v)]
                frac = v.size / max(self.samples, 1)
                if v.size == 0:
                    continue
                fin = bool(np.all(np.isfinite(v)))
                mean = float(v.mean()) if fin else math.nan
                std = float(v.std(ddof=1)) if fin and v.size > 1 else math.nan
                q05, q50, q95 = (float(x) for x in np.quantile(v, [0.05, 0.5, 0.95], method=_QUANTILE))
                rows.append((mode, q, mean, std, q05, q50, q95, QUANTITY_UNITS[q], frac))
        return rows

    def probability_rows(self) -> list:
        """(mode, criterion, P(L1), P(L2), P(L3), P(worse), P(not graded)) per criterion, then per mode
        ``overall`` (the worst Level of its criteria); empty without verdicts."""
        if self.levels is None:
            return []
        rows = []
        n = max(self.samples, 1)
        for mode in self.levels.mode_names():
            for c in self.levels.criteria:
                if c.mode != mode:
                    continue
                p = c.probabilities()
                rows.append((mode, c.criterion, p["L1"], p["L2"], p["L3"], p["worse"], p["not_graded"]))
            cnt = np.bincount(self.levels.overall(mode).astype(np.intp), minlength=5) / n
            rows.append((mode, "overall", cnt[1], cnt[2], cnt[3], cnt[4], cnt[0]))
        return rows

    def sobol(self, mode: str, quantity: str | None = None) -> list:
        """First-order Sobol indices of ``quantity`` of ``mode``: (parameter, S1, low, high), largest first.

        Given-data estimator with a 95 % batch-means interval
        (:func:`~phugoid.envelope.uncertainty_sobol.first_order_indices`).  Samples where the quantity
        is not finite (mode absent, T2 of a stable sample) are left out.
        """
        quantity = quantity or DRIVER_QUANTITY[mode]
        key = ("sobol", mode, quantity)
        if key not in self._cache:
            s1, lo, hi, _ = first_order_indices(self.X, self.quantity(mode, quantity))
            order = np.argsort(-np.nan_to_num(s1, nan=-np.inf), kind="stable")
            self._cache[key] = [(self.names[i], float(s1[i]), float(lo[i]), float(hi[i])) for i in order]
        return self._cache[key]

    # -- output -----------------------------------------------------------
    def to_text(self, *, top: int = 5) -> str:
        head = (f"{self.aircraft}/{self.condition}: Monte Carlo, {self.samples} samples"
                f"{'' if self.seed is None else f', seed {self.seed}'}, {len(self.names)} uncertain parameters "
                f"({self.source})")
        rows = [[m, q, *map(format_value, (mean, std, q05, q50, q95)), u] + ([f"{fr:.3f}"] if fr < 1 else ["1"])
                for m, q, mean, std, q05, q50, q95, u, fr in self.stats_rows()]
        out = [render(["mode", "quantity", "mean", "std", "q05", "q50", "q95", "unit", "present"], rows, title=head)]
        prob = self.probability_rows()
        if prob:
            out.append(render(["mode", "criterion", "P(L1)", "P(L2)", "P(L3)", "P(worse)", "not graded"],
                              [[m, c] + [f"{x:.4f}" for x in ps] for m, c, *ps in prob],
                              title=f"MIL-F-8785C verdicts (class {self.aircraft_class}, category {self.category})"))
        drv = []
        for mode in self.modes():
            q = DRIVER_QUANTITY[mode]
            for k, (p, s, lo, hi) in enumerate(self.sobol(mode, q)[:top], 1):
                drv.append([mode, q, k, p, f"{s:.3f}", f"[{lo:.3f}, {hi:.3f}]"])
        if drv:
            out.append(render(["mode", "quantity", "rank", "parameter", "S1", "95 % interval"], drv,
                              title="drivers of the spread: first-order Sobol indices (given-data estimator)"))
        out.extend(f"note: {n}" for n in self.notes)
        return "\n\n".join(out[:3]) + ("\n" + "\n".join(out[3:]) if len(out) > 3 else "")

    def __repr__(self) -> str:
        return (f"UncertaintyResult({self.aircraft!r}/{self.condition!r}, {self.samples} samples, "
                f"{len(self.names)} parameters)")

    def to_dict(self, *, top: int = 5) -> dict:
        """JSON-ready summary: stats, verdict probabilities and drivers (no per-sample arrays)."""
        def f(x):
            return x if isinstance(x, float) and math.isfinite(x) else None
        return {
            "aircraft": self.aircraft, "condition": self.condition, "samples": self.samples, "seed": self.seed,
            "source": self.source, "parameters": [{"name": n, "nominal": f(float(v)), "std": f(float(s)),
                                                    "default": n in self.defaulted}
                                                   for n, v, s in zip(self.names, self.nominal, self.std)],
            "aircraft_class": self.aircraft_class, "category": self.category,
            "stats": [{"mode": m, "quantity": q, "mean": f(a), "std": f(b), "q05": f(c), "q50": f(d), "q95": f(e),
                       "unit": u, "present": fr} for m, q, a, b, c, d, e, u, fr in self.stats_rows()],
            "levels": [{"mode": m, "criterion": c, "P1": p1, "P2": p2, "P3": p3, "P_worse": p4, "P_not_graded": p0}
                       for m, c, p1, p2, p3, p4, p0 in [(r[0], r[1], *map(float, r[2:])) for r in self.probability_rows()]],
            "drivers": {m: {"quantity": DRIVER_QUANTITY[m],
                            "sobol": [{"parameter": p, "S1": f(s), "low": f(lo), "high": f(hi)}
                                      for p, s, lo, hi in self.sobol(m)[:top]]} for m in self.modes()},
            "notes": list(self.notes)}

    def columns(self) -> dict:
        """Per-sample columns: each parameter, each mode quantity and each Level (name -> (N,) array, unit, long name)."""
        cols = {}
        for n, x in zip(self.names, self.X):
            cols[f"param_{n}"] = (x, "SI", f"sampled {n}")
        for mode in self.modes():
            for q in QUANTITIES[mode]:
                cols[f"{mode}_{q}"] = (self.quantity(mode, q), QUANTITY_UNITS[q], f"{mode.replace('_', ' ')} {q}")
        cols["n_alpha"] = (self.n_alpha, "g/rad", "load factor per angle of attack")
        if self.levels is not None:
            for c in self.levels.criteria:
                cols[f"level_{c.mode}_{c.criterion}"] = (c.level, "1", f"MIL-F-8785C level, {c.mode} {c.criterion} "
                                                                        f"(0: not graded, 4: worse than 3)")
        return cols

    def to_xarray(self):
        """The samples as an xarray ``Dataset`` (dimension ``sample``; needs the ``tables`` extra).

        Data variables: ``param_<name>`` [SI], ``<mode>_<quantity>`` (:data:`QUANTITY_UNITS`),
        ``n_alpha`` [g/rad] and ``level_<mode>_<criterion>`` (0 not graded, 4 worse than Level 3);
        attrs: aircraft, condition, samples, seed, source, class, category, notes.
        """
        try:
            import xarray as xr
        except ImportError:
            raise DataError("UncertaintyResult.to_xarray needs xarray: pip install 'phugoid[tables]'") from None
        data = {k: ("sample", np.asarray(v), {"units": u, "long_name": ln}) for k, (v, u, ln) in self.columns().items()}
        attrs = {"aircraft": self.aircraft, "condition": self.condition, "samples": self.samples,
                 "seed": -1 if self.seed is None else int(self.seed), "source": self.source,
                 "aircraft_class": self.aircraft_class or "", "category": self.category or "",
                 "notes": "\n".join(self.notes)}
        return xr.Dataset(data, coords={"sample": np.arange(self.samples)}, attrs=attrs)

    def to_csv(self, path) -> None:
        """One row per sample, the columns of :meth:`columns` (``inf`` and ``nan`` as written by numpy)."""
        cols = self.columns()
        names = list(cols)
        M = np.column_stack([np.asarray(cols[k][0], dtype=float) for k in names])
        np.savetxt(path, M, delimiter=",", header=",".join(names), comments="", fmt="%.10g")


def format_value(x, infinity: str = "inf") -> str:
    """A statistic as the tables print it: 4 significant digits, ``-`` for none or nan, +-``infinity``."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if math.isinf(x):
        return infinity if x > 0 else "-" + infinity
    return f"{x:.4g}"

