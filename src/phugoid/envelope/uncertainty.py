"""Monte Carlo over uncertain derivatives: how sure is a flying-qualities verdict?

:func:`monte_carlo` samples a flight condition's derivatives, mass, inertias
and c.g. from the distributions of an ``[uncertainty]`` table
(:mod:`phugoid.io.uncertainty_toml`; ``docs/uncertainty.md``), builds every
sample's state matrices and names its modes in one vectorised pass per chunk
(:mod:`phugoid.envelope.uncertainty_models`, on the array kernels
``core.derivatives``, ``core.linear``, ``core.envelope`` and ``core.modal``),
grades every sample against MIL-F-8785C on arrays
(:func:`phugoid.qualities.batch.levels_batch`) and returns an
:class:`~phugoid.envelope.uncertainty_result.UncertaintyResult`: each mode's
omega_n, zeta, T2 with quantiles, the probability of each Level per
criterion and the parameters that drive the spread (first-order Sobol
indices, :mod:`phugoid.envelope.uncertainty_sobol`).
:func:`linearised_check` compares the Monte Carlo variance with the
first-order one from the eigenvalue sensitivities
(:func:`phugoid.mode_sensitivities`).  :func:`uncertainty_envelope` does the
same over a Mach-altitude grid and gives P(Level 1) of each criterion.

Determinism
-----------
The samples are drawn in chunks of :data:`~phugoid.envelope.uncertainty_sampling.CHUNK`
(a fixed size), chunk k from ``chunk_seeds(seed, n_chunks)[k]``
(:func:`phugoid.envelope.executor.chunk_seeds`), and the chunks, :data:`TASK_CHUNKS` a task, are run by
:func:`phugoid.envelope.executor.run_tasks` on any executor: the same seed
gives bit-identical results in this process, on 2 or 4 worker processes and
on a Dask cluster.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from phugoid.aircraft import Aircraft
from phugoid.envelope.executor import TaskFailure, chunk_seeds, run_tasks
from phugoid.envelope.uncertainty_models import ConditionData, condition_data, sample_modes
from phugoid.envelope.uncertainty_result import QUANTITIES, UncertaintyResult, mode_quantity
from phugoid.envelope.uncertainty_sampling import CHUNK, SamplingPlan, draw, sampling_plan
from phugoid.errors import DataError, ModelError
from phugoid.io.aircraft_toml import load_aircraft
from phugoid.io.uncertainty_toml import UncertaintySpec, aircraft_uncertainty, default_spec, read_uncertainty
from phugoid.linear.conditions import vary_condition
from phugoid.linear.sensitivity import mode_sensitivities
from phugoid.qualities.batch import levels_batch

__all__ = ["monte_carlo", "uncertainty_envelope", "linearised_check", "resolve_spec", "grade_samples",
           "UncertaintyEnvelope", "MAX_SAMPLES"]

MAX_SAMPLES = 50_000_000
_NAN = float("nan")


def resolve_spec(aircraft: Aircraft, uncertainty=None, sigma_pct: float | None = None):
    """The distributions to use and a note saying where they came from.

    ``uncertainty`` (an :class:`~phugoid.io.uncertainty_toml.UncertaintySpec` or a file path) wins;
    else the aircraft file's own ``[uncertainty]`` table; ``sigma_pct`` [%] sets the normal sigma of
    every derivative not listed (replacing the table's ``default_sigma_pct``), or is the whole
    specification when there is no table.
    """
    spec = None
    if isinstance(uncertainty, UncertaintySpec):
        spec = uncertainty
    elif uncertainty is not None:
        spec = read_uncertainty(str(uncertainty), units=aircraft.units)
    else:
        spec = aircraft_uncertainty(aircraft)
    if spec is None:
        if sigma_pct is None:
            raise DataError(f"{aircraft.path or aircraft.name}: no [uncertainty] table; give one in the file, "
                            f"a separate file (--uncertainty FILE) or a default sigma (--sigma-pct 10)",
                            key="uncertainty")
        return default_spec(sigma_pct), (f"no [uncertainty] table: every derivative normal with sigma = "
                                         f"{float(sigma_pct):g} % of its nominal value (--sigma-pct)")
    if sigma_pct is not None:
        spec = UncertaintySpec(parameters=spec.parameters, groups=spec.groups,
                               default_sigma_pct=float(default_spec(sigma_pct).default_sigma_pct), source=spec.source)
        return spec, f"distributions from {spec.source}; derivatives not listed: sigma = {float(sigma_pct):g} %"
    return spec, f"distributions from {spec.source}"


def _chunk(task):
    """Some chunks of samples (runs in a worker): draw each chunk from its own stream, build, name the modes."""
    cd, plan, sizes, seeds, axes = task
    X = np.concatenate([draw(plan, n, s) for n, s in zip(sizes, seeds)], axis=1)
    out = sample_modes(cd, plan.names, X, axes=axes)
    out.pop("A")
    return X, out


#: chunks of samples per task (fixed, like the chunk size: the results never depend on it)
TASK_CHUNKS = 8


def _count(n) -> int:
    try:
        k = int(n)
    except (TypeError, ValueError):
        raise DataError(f"samples must be a whole number, got {n!r}", key="samples") from None
    if not 2 <= k <= MAX_SAMPLES or k != n:
        raise DataError(f"samples must be a whole number from 2 to {MAX_SAMPLES:,}, got {n!r}", key="samples")
    return k


def _seed(seed):
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise DataError(f"seed must be a whole number >= 0, got {seed!r}", key="seed")
    return int(seed)


def _inputs(aircraft, condition, samples, seed):
    """(Aircraft, FlightCondition, sample count, seed) of a Monte Carlo call, each checked (a one-line
    DataError otherwise)."""
    if not isinstance(aircraft, Aircraft):
        aircraft = load_aircraft(aircraft)
    n = _count(samples)
    seed = _seed(seed)
    return aircraft, aircraft.condition(condition), n, seed


def grade_samples(modes: dict, *, aircraft_class, category, cap_form: str = "8785C"):
    """MIL-F-8785C verdicts of the samples' modes (the reading of :func:`phugoid.qualities.evaluate_modes`).

    A pair grades its omega_n and zeta; a phugoid split into real roots its time to double
    (3.2.1.1); the roll mode its time constant (a root that does not converge: Level 4); the spiral
    its time to double (inf: stable).  A mode absent in a sample is not graded there.
    """
    def q(mode, what):
        return mode_quantity(modes[mode], what)
    ph_present = np.isfinite(modes["phugoid"].real)
    return levels_batch(
        aircraft_class=aircraft_class, category=category, cap_form=cap_form,
        sp_omega_n=q("short_period", "wn"), sp_zeta=q("short_period", "zeta"), n_alpha=modes["n_alpha"],
        ph_zeta=q("phugoid", "zeta"), ph_omega_n=q("phugoid", "wn"),
        ph_t_double_s=np.where(ph_present, q("phugoid", "t2"), modes["phugoid_split_t2"]),
        dr_omega_n=q("dutch_roll", "wn"), dr_zeta=q("dutch_roll", "zeta"), dr_phi_beta=modes["dr_phi_beta"],
        roll_tau_s=q("roll", "tau"), spiral_t_double_s=q("spiral", "t2"))


def _run(cd: ConditionData, plan: SamplingPlan, n: int, seed, axes, executor, progress):
    """Every chunk of one condition's samples, concatenated: X (P, n) and the mode arrays."""
    n_chunks = -(-n // CHUNK)
    seeds = chunk_seeds(seed, n_chunks)
    sizes = [min(CHUNK, n - k * CHUNK) for k in range(n_chunks)]
    tasks = [(cd, plan, tuple(sizes[k:k + TASK_CHUNKS]), tuple(seeds[k:k + TASK_CHUNKS]), axes)
             for k in range(0, n_chunks, TASK_CHUNKS)]
    res = run_tasks(_chunk, tasks, executor=executor, progress=progress)
    bad = [r for r in res if isinstance(r, TaskFailure)]
    if bad:
        raise ModelError(f"{len(bad)} of {len(tasks)} tasks of samples failed; the first: {bad[0].message}")
    X = np.concatenate([r[0] for r in res], axis=1)
    keys = res[0][1].keys()
    return X, {k: np.concatenate([r[1][k] for r in res]) for k in keys}


def monte_carlo(aircraft, condition=None, *, samples: int = 10_000, seed: int | None = None, uncertainty=None,
                sigma_pct: float | None = None, axes=None, executor=None, progress=None,
                aircraft_class: str | None = None, category: str | None = None,
                cap_form: str = "8785C") -> UncertaintyResult:
    """Monte Carlo of one flight condition's modes and MIL-F-8785C verdicts over uncertain parameters.

    Parameters
    ----------
    aircraft : Aircraft or str
        The aircraft (or a built-in name or file path).
    condition : str, optional
        The condition (default the only one).
    samples : int
        Number of samples.
    seed : int, optional
        Seed of the whole computation (None: not reproducible).
    uncertainty : UncertaintySpec or path, optional
        The distributions; default the aircraft file's ``[uncertainty]`` table.
    sigma_pct : float, optional
        Normal sigma [% of nominal] of every derivative the table does not list (or of every
        derivative, without a table).
    axes : sequence of str, optional
        ``"longitudinal"``, ``"lateral"``; default every axis of the condition.
    executor : concurrent.futures.Executor, optional
        Where the chunks run (:func:`phugoid.envelope.executor.open_executor`); None: here.
    progress : callable, optional
        ``progress(done, total)`` [tasks of TASK_CHUNKS chunks].
    aircraft_class, category : str, optional
        Override the aircraft file's, for the verdicts (none known: no verdicts, a note says so).
    cap_form : {"8785C", "1797"}

    Returns
    -------
    UncertaintyResult

    Notes
    -----
    Model: the condition's linear model (Roskam Part I Tables 5.1, 5.3; Etkin & Reid eqs.
    4.9,18-19) with each sample's values, the trim following the mass as in
    :func:`phugoid.linear.conditions.vary_condition`; modes named by the rules of
    :func:`phugoid.find_modes`; verdicts as :func:`phugoid.qualities.evaluate_modes` gives them.
    """
    t0 = time.perf_counter()
    aircraft, cond, n, seed = _inputs(aircraft, condition, samples, seed)
    spec, where = resolve_spec(aircraft, uncertainty, sigma_pct)
    plan = sampling_plan(aircraft, cond, spec)
    cd = condition_data(aircraft, cond)
    axes = tuple(cond.axes_available if axes is None else axes)
    for a in axes:
        if a not in cond.axes_available:
            raise ModelError(f"condition '{cond.name}' has no {a} data (it has: {', '.join(cond.axes_available)})")
    X, modes = _run(cd, plan, n, seed, axes, executor, progress)
    cls = aircraft_class or aircraft.aircraft_class
    cat = category or cond.category or aircraft.category
    notes = [where]
    if plan.defaulted:
        notes.append(f"{len(plan.defaulted)} derivatives with the default sigma: {', '.join(plan.defaulted)}")
    levels = None
    if cls and cat:
        levels = grade_samples(modes, aircraft_class=cls, category=cat, cap_form=cap_form)
    else:
        notes.append("no aircraft class or category: MIL-F-8785C verdicts not computed (give --class and --category)")
    if np.isnan(modes["dr_phi_beta"]).all() and "lateral" in axes:
        notes.append("dutch roll absent in every sample: Table VI not checked")
    return UncertaintyResult(
        aircraft=aircraft.name, condition=cond.name, samples=n, seed=seed, names=plan.names, nominal=plan.nominal,
        std=plan.std(), X=X, eigenvalues={m: modes[m] for m in QUANTITIES}, n_alpha=modes["n_alpha"],
        dr_phi_beta=modes["dr_phi_beta"], phugoid_split_t2=modes["phugoid_split_t2"], levels=levels,
        aircraft_class=cls, category=cat, defaulted=plan.defaulted, source=spec.source, notes=tuple(notes),
        elapsed_s=time.perf_counter() - t0)


def linearised_check(aircraft, condition, result: UncertaintyResult, mode: str, quantity: str = "wn") -> dict:
    """The Monte Carlo mean and variance of a mode quantity beside the first-order (linearised) ones.

    Parameters
    ----------
    aircraft : Aircraft
    condition : str
    result : UncertaintyResult
        Of independent parameters (a correlated group is taken as independent here).
    mode : str
    quantity : {"wn", "zeta", "tau"}

    Returns
    -------
    dict
        ``nominal``, ``mc_mean``, ``mc_var``, ``lin_var`` = sum_i (dq/dp_i sigma_i)^2 [unit^2],
        ``lin_share`` (parameter -> (dq/dp_i sigma_i)^2 / lin_var, the first-order Sobol indices of the
        linearised model), ``missing`` (parameters without a sensitivity, e.g. ``Ixz``, ``xcg``).

    Notes
    -----
    dq/dp_i from :func:`phugoid.mode_sensitivities` (eigenvector perturbation theory, Wilkinson
    1965), sigma_i the standard deviation of each parameter's distribution.
    """
    if not isinstance(aircraft, Aircraft):
        aircraft = load_aircraft(aircraft)
    table = mode_sensitivities(aircraft, condition, mode, kinds=("nondimensional", "dimensional", "physical"))
    attr = {"wn": "dwn", "zeta": "dzeta", "tau": "dtau"}[quantity]
    m = table.mode
    nominal = {"wn": m.wn, "zeta": m.zeta, "tau": m.tau_s}[quantity]
    grads, missing = [], []
    for name, s in zip(result.names, result.std):
        row = table.get(name)
        g = None if row is None else getattr(row, attr)
        if g is None:
            missing.append(name)
            g = 0.0
        grads.append(g * s)
    part = np.array(grads) ** 2
    lin = float(part.sum())
    y = result.quantity(mode, quantity)
    y = y[np.isfinite(y)]
    return {"nominal": float(nominal), "mc_mean": float(y.mean()), "mc_var": float(y.var(ddof=1)), "n": int(y.size),
            "lin_var": lin, "lin_share": dict(zip(result.names, (part / lin if lin > 0 else part).tolist())),
            "missing": tuple(missing)}


# -- over the envelope ---------------------------------------------------------
@dataclass(frozen=True)
class UncertaintyEnvelope:
    """P(Level 1) (and the other Levels) of each criterion over a Mach x altitude grid.

    Attributes
    ----------
    aircraft, condition : str
    mach : ndarray (nM,) [-]
    altitude : ndarray (nH,) [m]
    criteria : tuple of (mode, criterion)
    counts : ndarray (nM, nH, n_criteria, 5)
        Samples at Level 0 (not graded), 1, 2, 3, 4 (worse) per point and criterion.
    samples : int
    seed : int or None
    notes : tuple of str
    """

    aircraft: str
    condition: str
    mach: np.ndarray
    altitude: np.ndarray
    criteria: tuple
    counts: np.ndarray
    samples: int
    seed: int | None
    aircraft_class: str = ""
    category: str = ""
    notes: tuple = ()
    elapsed_s: float = _NAN
    _cache: dict = field(default_factory=dict, compare=False, repr=False)

    def probability(self, mode: str, criterion: str = "overall", level: int = 1) -> np.ndarray:
        """P(Level ``level``) of a criterion (``"overall"``: the mode's worst) at each point, (nM, nH) [-]."""
        try:
            k = self.criteria.index((mode, criterion))
        except ValueError:
            raise ModelError(f"no criterion {mode}/{criterion} (have: "
                             f"{', '.join(f'{m}/{c}' for m, c in self.criteria)})") from None
        return self.counts[:, :, k, level] / self.samples

    def to_xarray(self):
        """``Dataset`` with dims ``mach``, ``altitude`` [m]: ``p_level1_<mode>_<criterion>`` [-] (needs xarray)."""
        try:
            import xarray as xr
        except ImportError:
            raise DataError("UncertaintyEnvelope.to_xarray needs xarray: pip install 'phugoid[tables]'") from None
        data = {}
        for m, c in self.criteria:
            for lv, tag in ((1, "p_level1"), (2, "p_level2"), (3, "p_level3"), (4, "p_worse")):
                data[f"{tag}_{m}_{c}"] = (("mach", "altitude"), self.probability(m, c, lv),
                                          {"units": "1", "long_name": f"probability of {tag[2:]}, {m} {c}"})
        return xr.Dataset(data, coords={"mach": ("mach", self.mach, {"units": "1"}),
                                        "altitude": ("altitude", self.altitude, {"units": "m"})},
                          attrs={"aircraft": self.aircraft, "condition": self.condition, "samples": self.samples,
                                 "seed": -1 if self.seed is None else self.seed, "notes": "\n".join(self.notes)})


def _envelope_chunk(task):
    """Level counts of one (grid chunk, sample chunk) task (runs in a worker)."""
    cds, plan, n, seed, axes, cls, cat, cap_form = task
    X = draw(plan, n, seed)
    out = []
    for cd in cds:
        modes = sample_modes(cd, plan.names, X, axes=axes)
        lv = grade_samples(modes, aircraft_class=cls, category=cat, cap_form=cap_form)
        rows = [np.bincount(c.level.astype(np.intp), minlength=5) for c in lv.criteria]
        rows += [np.bincount(lv.overall(m).astype(np.intp), minlength=5) for m in lv.mode_names()]
        keys = [(c.mode, c.criterion) for c in lv.criteria] + [(m, "overall") for m in lv.mode_names()]
        out.append((keys, np.array(rows)))
    return out


GRID_CHUNK = 16


def uncertainty_envelope(aircraft, *, mach, altitude, condition=None, samples: int = 1000, seed: int | None = None,
                         uncertainty=None, sigma_pct: float | None = None, executor=None, progress=None,
                         aircraft_class: str | None = None, category: str | None = None,
                         cap_form: str = "8785C") -> UncertaintyEnvelope:
    """Probability of each MIL-F-8785C Level over a Mach x altitude grid.

    Parameters
    ----------
    aircraft : Aircraft or str
    mach : array_like (nM,) [-]
    altitude : array_like (nH,) [m]
    condition : str, optional
        The condition whose nondimensional derivatives are held at every point (default the only one).
    samples, seed, uncertainty, sigma_pct, executor, progress, aircraft_class, category, cap_form
        As :func:`monte_carlo`; ``progress`` counts tasks.

    Returns
    -------
    UncertaintyEnvelope

    Notes
    -----
    Each grid point is ``condition`` moved to that Mach number and altitude by
    :func:`phugoid.linear.conditions.vary_condition` (nondimensional derivatives held, the trim
    recomputed, as ``phugoid sweep --method hold``); the samples are the same at every point
    (common random numbers: sample chunk k uses ``chunk_seeds(seed, n)[k]`` at every point), so the
    maps are smooth and differences between points are not sampling noise.  Tasks are
    (16 grid points, :data:`~phugoid.envelope.uncertainty_sampling.CHUNK` samples).
    """
    t0 = time.perf_counter()
    aircraft, cond, n, seed = _inputs(aircraft, condition, samples, seed)
    M = np.atleast_1d(np.asarray(mach, dtype=float))
    H = np.atleast_1d(np.asarray(altitude, dtype=float))
    if M.ndim != 1 or H.ndim != 1 or not (np.all(np.isfinite(M)) and np.all(np.isfinite(H))) or np.any(M <= 0):
        raise DataError("mach must be positive numbers and altitude finite numbers [m]")
    cls = aircraft_class or aircraft.aircraft_class
    cat = category or cond.category or aircraft.category
    if not (cls and cat):
        raise DataError("verdict probabilities need an aircraft class and a category (file or --class/--category)")
    spec, where = resolve_spec(aircraft, uncertainty, sigma_pct)
    plan = sampling_plan(aircraft, cond, spec)
    points = [condition_data(aircraft, vary_condition(aircraft, cond, mach=float(m), altitude=float(h), hold="mach"))
              for m in M for h in H]
    axes = tuple(cond.axes_available)
    n_chunks = -(-n // CHUNK)
    seeds = chunk_seeds(seed, n_chunks)
    tasks = [(tuple(points[g:g + GRID_CHUNK]), plan, min(CHUNK, n - k * CHUNK), seeds[k], axes, cls, cat, cap_form)
             for g in range(0, len(points), GRID_CHUNK) for k in range(n_chunks)]
    res = run_tasks(_envelope_chunk, tasks, executor=executor, progress=progress)
    bad = [r for r in res if isinstance(r, TaskFailure)]
    if bad:
        raise ModelError(f"{len(bad)} of {len(tasks)} tasks failed; the first: {bad[0].message}")
    keys = res[0][0][0]
    counts = np.zeros((len(points), len(keys), 5), dtype=np.int64)
    for t, r in enumerate(res):
        g0 = (t // n_chunks) * GRID_CHUNK
        for j, (kk, c) in enumerate(r):
            if kk != keys:
                raise ModelError("the criteria differ between grid points")  # pragma: no cover - defect
            counts[g0 + j] += c
    return UncertaintyEnvelope(
        aircraft=aircraft.name, condition=cond.name, mach=M, altitude=H, criteria=tuple(keys),
        counts=counts.reshape(M.size, H.size, len(keys), 5), samples=n, seed=seed, aircraft_class=cls,
        category=cat, notes=(where, f"condition '{cond.name}' moved to each point (nondimensional derivatives held)"),
        elapsed_s=time.perf_counter() - t0)
