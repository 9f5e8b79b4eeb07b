"""Random samples of a condition's uncertain parameters: the plan (:func:`sampling_plan`) and the draw (:func:`draw`).

An :class:`~phugoid.io.uncertainty_toml.UncertaintySpec` applied to one
flight condition gives a :class:`SamplingPlan`: the parameters in a fixed
order with their nominal values and distributions in SI.  :func:`draw` turns
a plan, a number of samples and one chunk's
:class:`numpy.random.SeedSequence` into the samples, shape (P, n).

How a sample is made (docs/uncertainty.md)
------------------------------------------
Every parameter gets a standard normal score z (``Generator.standard_normal``,
sample after sample, the parameters of a sample in plan order).  The scores of a
correlated group are mixed by the Cholesky factor L of its correlation matrix,
z <- L z, so that the group's scores have that correlation (a Gaussian
copula: for normal parameters it is their correlation).  Then, with
Phi the standard normal distribution function:

* normal: x = mu + sigma z;
* normal, ``keep_sign``: the normal truncated at zero on the nominal's side,
  by inversion, x = mu + sigma Phi^-1(a + (b - a) Phi(z)) with
  [a, b] = [Phi(-mu/sigma), 1] (mu > 0) or [0, Phi(-mu/sigma)] (mu < 0)
  (Devroye, *Non-Uniform Random Variate Generation*, 1986, sec. II.2);
* uniform: x = low + (high - low) Phi(z), with ``keep_sign`` the bounds cut at zero.

Mass and the moments of inertia I_x, I_y, I_z always keep their sign (a
negative mass has no meaning); derivatives do not unless asked, since a
change of sign (C_m_alpha > 0) is what the Monte Carlo is there to find.
The dimensional derivatives a form-b condition may make uncertain are those
of ``core.linear`` (``LON_KEYS``, ``LAT_KEYS``).  Chunk k of a computation always uses ``chunk_seeds(seed, n_chunks)[k]``
(:func:`phugoid.envelope.executor.chunk_seeds`), so the samples do not depend
on how many workers run the chunks.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from phugoid.aircraft import Aircraft, FlightCondition
from phugoid.core import linear as CLin
from phugoid.envelope.buildup import USED_KEYS
from phugoid.errors import DataError
from phugoid.io.schema import close_match
from phugoid.io.uncertainty_toml import PHYSICAL, UncertaintySpec

__all__ = ["SamplingPlan", "sampling_plan", "draw", "parameter_keys", "CHUNK"]

#: samples per task: fixed, so that results do not depend on the number of workers
CHUNK = 1000


@dataclass(frozen=True)
class SamplingPlan:
    """The parameters of one condition to sample, in SI.

    Attributes
    ----------
    names : tuple of str
        Parameter names in sampling order (the table's order, then those given by ``default_sigma_pct``).
    nominal : ndarray (P,)
        Nominal values [SI, per rad].
    normal : ndarray of bool (P,)
        Normal (else uniform).
    sigma : ndarray (P,)
        Standard deviation of a normal parameter [SI] (nan for uniform).
    low, high : ndarray (P,)
        Bounds of a uniform parameter [SI] (nan for normal).
    keep_sign : ndarray of bool (P,)
    groups : tuple of (ndarray of int, ndarray)
        Indices into ``names`` and the lower Cholesky factor of each correlated group.
    defaulted : tuple of str
        The names that got ``default_sigma_pct``.
    source : str
        Where the distributions came from.
    """

    names: tuple
    nominal: np.ndarray
    normal: np.ndarray
    sigma: np.ndarray
    low: np.ndarray
    high: np.ndarray
    keep_sign: np.ndarray
    groups: tuple = ()
    defaulted: tuple = ()
    source: str = ""

    @property
    def size(self) -> int:
        return len(self.names)

    def std(self) -> np.ndarray:
        """Standard deviation of each parameter's distribution before truncation [SI]:
        sigma, or (high - low)/sqrt(12) for a uniform one."""
        return np.where(self.normal, self.sigma, (self.high - self.low) / math.sqrt(12.0))


def parameter_keys(cond: FlightCondition) -> tuple:
    """The derivative keys that enter the state matrices of ``cond`` (form a or b), present or not
    (those of ``envelope.buildup.USED_KEYS``, or ``core.linear.LON_KEYS`` and ``LAT_KEYS``)."""
    if cond.form == "nondimensional":
        keys = [k for ax in ("longitudinal", "lateral") if ax in cond.axes_available for k in USED_KEYS[ax]]
        return tuple(keys) + (("CD0",) if "longitudinal" in cond.axes_available else ())
    if cond.form == "dimensional":
        keys = (CLin.LON_KEYS if "longitudinal" in cond.axes_available else ()) + (
            CLin.LAT_KEYS if "lateral" in cond.axes_available else ())
        return tuple(keys)
    raise DataError(f"condition '{cond.name}' gives its state matrix directly (form c): it has no derivatives, "
                    f"mass or inertias to make uncertain")


def _nominal(aircraft: Aircraft, cond: FlightCondition, name: str, source: str) -> float:
    if name == "xcg":
        if cond.form != "nondimensional":
            raise DataError("a c.g. uncertainty needs nondimensional derivatives (form a): C_m_alpha moves by "
                            "C_L_alpha dxcg", source=source, key="uncertainty.xcg")
        if aircraft.geometry.xcg is None:
            raise DataError("a c.g. uncertainty needs the reference c.g. geometry.xcg", source=source,
                            key="uncertainty.xcg")
        return float(aircraft.geometry.xcg)
    if name in PHYSICAL:
        v = float(getattr(cond, name))
        if not math.isfinite(v):
            raise DataError(f"condition '{cond.name}' has no {name}", source=source, key=f"uncertainty.{name}")
        return v
    return float(cond.derivatives.get(name, 0.0))


def sampling_plan(aircraft: Aircraft, cond: FlightCondition, spec: UncertaintySpec) -> SamplingPlan:
    """The :class:`SamplingPlan` of ``spec`` applied to condition ``cond``.

    Raises
    ------
    DataError
        A parameter the condition does not have, a c.g. uncertainty without form a and
        ``geometry.xcg``, or a form-c condition.
    """
    keys = parameter_keys(cond)
    allowed = set(keys) | set(PHYSICAL)
    src = spec.source or aircraft.path or aircraft.name
    rows = []
    for p in spec.parameters:
        if p.name not in allowed:
            close = close_match(p.name, sorted(allowed))
            hint = f"; did you mean '{close}'?" if close else ""
            raise DataError(f"not a parameter of condition '{cond.name}'{hint} (derivatives that enter its state "
                            f"matrices, or {', '.join(PHYSICAL)})", source=src, key=f"uncertainty.{p.name}")
        mu = _nominal(aircraft, cond, p.name, src)
        if p.kind == "normal":
            s = p.sigma if p.sigma is not None else abs(mu) * p.sigma_pct / 100.0
            rows.append((p.name, mu, True, s, math.nan, math.nan, p.keep_sign))
        else:
            lo, hi = (p.low, p.high) if p.low is not None else (mu - abs(mu) * p.pct / 100.0, mu + abs(mu) * p.pct / 100.0)
            if p.keep_sign and mu != 0:
                lo, hi = (max(lo, 0.0), hi) if mu > 0 else (lo, min(hi, 0.0))
            if not lo <= mu <= hi:
                raise DataError(f"the bounds [{lo:g}, {hi:g}] do not hold the nominal value {mu:g}", source=src,
                                key=f"uncertainty.{p.name}")
            rows.append((p.name, mu, False, math.nan, lo, hi, p.keep_sign))
    listed = {p.name for p in spec.parameters}
    defaulted = []
    if spec.default_sigma_pct is not None:
        for k in keys:
            v = cond.derivatives.get(k)
            if k in listed or k == "CD0" or v is None or float(v) == 0.0:      # CD0: the polar only
                continue
            rows.append((k, float(v), True, abs(float(v)) * spec.default_sigma_pct / 100.0, math.nan, math.nan, False))
            defaulted.append(k)
    if not rows:
        raise DataError(f"no parameter of condition '{cond.name}' is uncertain", source=src, key="uncertainty")
    names = tuple(r[0] for r in rows)
    cols = list(zip(*rows))
    index = {n: i for i, n in enumerate(names)}
    groups = tuple((np.array([index[n] for n in ps], dtype=np.intp), np.linalg.cholesky(R)) for ps, R in spec.groups)
    return SamplingPlan(names=names, nominal=np.array(cols[1], dtype=float), normal=np.array(cols[2], dtype=bool),
                        sigma=np.array(cols[3], dtype=float), low=np.array(cols[4], dtype=float),
                        high=np.array(cols[5], dtype=float), keep_sign=np.array(cols[6], dtype=bool),
                        groups=groups, defaulted=tuple(defaulted), source=src)


def draw(plan: SamplingPlan, n: int, seed) -> np.ndarray:
    """Samples of every parameter of ``plan``, shape (P, n) [SI] (module notes).

    Parameters
    ----------
    plan : SamplingPlan
    n : int
        Number of samples.
    seed : numpy.random.SeedSequence or int or None
        The chunk's stream (:func:`phugoid.envelope.executor.chunk_seeds`).
    """
    from scipy.special import ndtr, ndtri

    # sample by sample (rows of (n, P)), so the first m samples of a chunk do not depend on n
    z = np.ascontiguousarray(np.random.default_rng(seed).standard_normal((int(n), plan.size)).T)
    for idx, L in plan.groups:
        z[idx] = L @ z[idx]
    mu = plan.nominal[:, None]
    out = np.empty_like(z)
    normal, keep = plan.normal, plan.keep_sign & (plan.nominal != 0)
    plain = normal & ~keep
    out[plain] = mu[plain] + plan.sigma[plain, None] * z[plain]
    trunc = np.flatnonzero(normal & keep & (plan.sigma > 0))
    if trunc.size:
        m, s = plan.nominal[trunc, None], plan.sigma[trunc, None]
        c = ndtr(-m / s)                                   # Phi at the zero bound
        a, b = np.where(m > 0, c, 0.0), np.where(m > 0, 1.0, c)
        u = a + (b - a) * ndtr(z[trunc])
        out[trunc] = m + s * ndtri(u)
    fixed = np.flatnonzero(normal & keep & ~(plan.sigma > 0))
    out[fixed] = mu[fixed]
    uni = ~normal
    out[uni] = plan.low[uni, None] + (plan.high - plan.low)[uni, None] * ndtr(z[uni])
    return out
