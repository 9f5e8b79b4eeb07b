"""Report section "Uncertainty" (optional): how sure each MIL-F-8785C verdict is, by Monte Carlo.

Per condition, :func:`phugoid.envelope.uncertainty.monte_carlo` with the
aircraft file's ``[uncertainty]`` table (or, without one, every derivative
normal with :data:`DEFAULT_SIGMA_PCT` % of its value, said in the section),
:data:`SAMPLES` samples and seed :data:`SEED` (so the report is
reproducible): the spread of each mode's omega_n, zeta, T2, the probability
of each Level per criterion, the parameters that drive the spread
(first-order Sobol indices) and the histogram and tornado figure of
:func:`phugoid.plotting.uncertainty.uncertainty_plot`.  ``docs/uncertainty.md``
gives the method.
"""
from __future__ import annotations

from functools import partial

from phugoid.envelope.uncertainty import monte_carlo
from phugoid.envelope.uncertainty_result import format_value
from phugoid.errors import PhugoidError
from phugoid.io.uncertainty_toml import aircraft_uncertainty
from phugoid.report.context import ReportContext
from phugoid.report.document import Note, Paragraph, Table, slug

__all__ = ["uncertainty_blocks", "SAMPLES", "SEED", "DEFAULT_SIGMA_PCT"]

SAMPLES = 4000
SEED = 0
DEFAULT_SIGMA_PCT = 10.0


_g = partial(format_value, infinity="∞")


def uncertainty_blocks(ctx: ReportContext, cond):
    """"Uncertainty" of one condition: stats, Level probabilities, drivers and the figure."""
    from phugoid.plotting.uncertainty import uncertainty_plot

    sigma = None if aircraft_uncertainty(ctx.ac) is not None else DEFAULT_SIGMA_PCT
    cls, cat = ctx.class_category(cond)
    try:
        res = monte_carlo(ctx.ac, cond.name, samples=SAMPLES, seed=SEED, sigma_pct=sigma, aircraft_class=cls,
                          category=cat, cap_form=ctx.cap_form)
    except PhugoidError as exc:
        return [Note(f"no Monte Carlo at this condition: {' '.join(str(exc).split())}", "missing")]
    sid = slug(cond.name)
    blocks = [Paragraph(f"{res.samples} samples (seed {res.seed}) of the {len(res.names)} uncertain parameters; "
                        + "; ".join(res.notes) + ". Each sample's linear model, modes and MIL-F-8785C verdicts are "
                        "computed as for the nominal condition (docs/uncertainty.md).")]
    rows = tuple((m.replace("_", " "), q, _g(mean), _g(std), _g(q05), _g(q50), _g(q95), u, f"{fr:.3f}")
                 for m, q, mean, std, q05, q50, q95, u, fr in res.stats_rows())
    blocks.append(Table(("mode", "quantity", "mean", "std", "5 %", "50 %", "95 %", "unit", "present"), rows,
                        caption="Spread of the modes", id=f"unc-stats-{sid}",
                        footnote="Over the samples where the mode is present; T2 of a stable sample is ∞."))
    prob = res.probability_rows()
    if prob:
        blocks.append(Table(("mode", "criterion", "P(Level 1)", "P(Level 2)", "P(Level 3)", "P(worse)", "not graded"),
                            tuple((m.replace("_", " "), c, *(f"{x:.3f}" for x in ps)) for m, c, *ps in prob),
                            caption=f"Probability of each MIL-F-8785C Level (class {res.aircraft_class}, "
                                    f"category {res.category})", id=f"unc-levels-{sid}"))
    drv = []
    for mode in res.modes():
        for k, (p, s, lo, hi) in enumerate(res.sobol(mode)[:3], 1):
            drv.append((mode.replace("_", " "), k, p, f"{s:.3f}", f"{lo:.3f} to {hi:.3f}"))
    if drv:
        blocks.append(Table(("mode", "rank", "parameter", "S1", "95 % interval"), tuple(drv),
                            caption="What drives the spread: first-order Sobol indices", id=f"unc-drivers-{sid}",
                            footnote="Given-data estimator (Plischke, Borgonovo & Smith 2013), batch-means interval."))
    blocks.append(ctx.fig(partial(uncertainty_plot, res),
                          "Mode-parameter histograms with the MIL-F-8785C Level boundaries, and the drivers",
                          id=f"fig-unc-{sid}"))
    return blocks
