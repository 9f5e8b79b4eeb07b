"""Monte Carlo over uncertain derivatives (phugoid.monte_carlo): the vectorised samples against the scalar
route, the linearised (first-order) statistics for small sigma, and the same seed on 1, 2, 4 workers and Dask.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import phugoid
from phugoid.envelope.executor import open_executor
from phugoid.envelope.uncertainty import linearised_check, monte_carlo, uncertainty_envelope
from phugoid.envelope.uncertainty_models import condition_data, sample_modes
from phugoid.envelope.uncertainty_sampling import draw, sampling_plan
from phugoid.io.uncertainty_toml import default_spec, parse_uncertainty
from phugoid.linear.conditions import vary_condition
from phugoid.linear.forms import dimensional_derivatives
from phugoid.qualities import evaluate_modes

AC = phugoid.load_aircraft("boeing747")
SPEC = parse_uncertainty({"default_sigma_pct": 10, "mass": {"sigma_pct": 5}, "Ix": {"sigma_pct": 5},
                          "Iy": {"sigma_pct": 5}, "Iz": {"sigma_pct": 5}, "Ixz": {"sigma_pct": 20},
                          "xcg": {"sigma": 0.03}}, source="test")


def _sorted(lam):
    lam = np.asarray(lam, dtype=complex)
    return lam[np.lexsort((lam.imag, lam.real))]


@pytest.mark.parametrize("condition", ["approach", "cruise_high"])
def test_samples_equal_the_scalar_route(condition):
    """Each sample's matrices, modes and MIL-F-8785C verdicts equal those of the scalar route
    (vary_condition -> longitudinal_model/lateral_model -> find_modes -> evaluate_modes) to 1e-9."""
    cond = AC.condition(condition)
    plan = sampling_plan(AC, cond, SPEC)
    X = draw(plan, 25, np.random.SeedSequence(7))
    cd = condition_data(AC, cond)
    out = sample_modes(cd, plan.names, X)
    from phugoid.envelope.uncertainty import grade_samples

    lv = grade_samples(out, aircraft_class=AC.aircraft_class, category=cond.category or AC.category)
    for k in range(X.shape[1]):
        vals = dict(zip(plan.names, X[:, k].tolist()))
        phys = {n: vals.pop(n) for n in ("mass", "Ix", "Iy", "Iz", "xcg")}
        c2 = dataclasses.replace(cond, Ixz=vals.pop("Ixz"))
        c2 = vary_condition(AC, c2, derivatives=vals, **phys)
        lon = phugoid.longitudinal_model(AC, c2, form="stability")
        lat = phugoid.lateral_model(AC, c2, form="v")
        np.testing.assert_allclose(out["A"]["longitudinal"][k], lon.A, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(out["A"]["lateral"][k], lat.A, rtol=1e-9, atol=1e-12)
        tl, tr = phugoid.find_modes(lon), phugoid.find_modes(lat)
        for name in ("short_period", "phugoid", "dutch_roll", "roll", "spiral"):
            m = (tl if name in ("short_period", "phugoid") else tr).get(name)
            if m is None:
                assert math.isnan(out[name][k].real), (k, name)
            else:
                assert out[name][k] == pytest.approx(complex(m.eigenvalues[0]), rel=1e-9), (k, name)
        rep = evaluate_modes(tl, tr, aircraft_class=AC.aircraft_class, category=cond.category or AC.category,
                             n_alpha=phugoid.n_alpha(AC, c2))
        for c in rep.modes:
            b = lv.get(c.mode, c.criterion)
            assert b.level[k] == c.level, (k, c.mode, c.criterion, b.value[k], c.value)
        graded = {(c.mode, c.criterion) for c in lv.criteria if c.level[k] > 0}
        assert graded == {(c.mode, c.criterion) for c in rep.modes}


def test_dimensional_condition_samples_equal_the_scalar_route():
    """A form-b condition (the 747 cruise_high's dimensional derivatives): the batch matrices equal
    longitudinal_model/lateral_model of the perturbed condition and n/alpha equals phugoid.n_alpha."""
    cond = AC.condition("cruise_high")
    dim = dataclasses.replace(cond, form="dimensional", derivatives=dimensional_derivatives(AC, cond),
                              derivative_axes="stability")
    ac = AC.with_condition(dim)
    plan = sampling_plan(ac, dim, parse_uncertainty({"default_sigma_pct": 10, "mass": {"sigma_pct": 5},
                                                     "Iz": {"sigma_pct": 5}}, source="test"))
    X = draw(plan, 6, np.random.SeedSequence(3))
    out = sample_modes(condition_data(ac, dim), plan.names, X)
    for k in range(X.shape[1]):
        vals = dict(zip(plan.names, X[:, k].tolist()))
        c2 = vary_condition(ac, dim, mass=vals.pop("mass"), Iz=vals.pop("Iz"), derivatives=vals)
        np.testing.assert_allclose(out["A"]["longitudinal"][k], phugoid.longitudinal_model(ac, c2, form="stability").A,
                                   rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(out["A"]["lateral"][k], phugoid.lateral_model(ac, c2, form="v").A,
                                   rtol=1e-9, atol=1e-12)
        assert out["n_alpha"][k] == pytest.approx(phugoid.n_alpha(ac, c2), rel=1e-9)


@pytest.mark.parametrize("mode,quantity", [("short_period", "wn"), ("phugoid", "wn"), ("dutch_roll", "wn"),
                                           ("short_period", "zeta"), ("roll", "tau")])
def test_small_sigma_matches_the_first_order_prediction(mode, quantity):
    """sigma = 1 %: the Monte Carlo mean equals the nominal value and the variance the linearised one,
    sum_i (dq/dp_i sigma_i)^2 from phugoid.mode_sensitivities, within the sampling error.

    Bounds (normal theory, N = 20000 independent samples, q close to normal for small sigma):
    standard error of the mean sqrt(var/N), of the variance var sqrt(2/(N-1)); we allow 4 standard
    errors (a false alarm below 1e-4 for a fixed seed) plus 1 % of the variance for the second-order
    terms the linearisation leaves out (O(sigma^2) relative: 1e-4 at 1 %).  The first-order Sobol
    indices match the linearised shares (dq/dp_i sigma_i)^2/var to 0.03 (the estimator's spread at
    this N, its batch-means interval being about +-0.01)."""
    N = 20000
    res = monte_carlo(AC, "cruise_high", samples=N, seed=11, sigma_pct=1)
    chk = linearised_check(AC, "cruise_high", res, mode, quantity)
    assert chk["n"] == N
    assert abs(chk["mc_mean"] - chk["nominal"]) < 4 * math.sqrt(chk["lin_var"] / N)
    assert abs(chk["mc_var"] - chk["lin_var"]) < (4 * math.sqrt(2 / (N - 1)) + 0.01) * chk["lin_var"]
    s1 = {p: s for p, s, _, _ in res.sobol(mode, quantity)}
    for p, share in chk["lin_share"].items():
        if p not in chk["missing"]:
            assert s1[p] == pytest.approx(share, abs=0.03), p


def _run(executor):
    return monte_carlo(AC, "cruise_high", samples=2500, seed=5, uncertainty=SPEC, executor=executor)


def test_same_seed_same_result_on_1_2_4_workers_and_dask():
    """Fixed chunks seeded by chunk_seeds: bit-identical samples, eigenvalues and Levels whatever runs them."""
    ref = _run(None)
    runs = []
    for workers in (2, 4):
        with open_executor(workers=workers) as ex:
            runs.append(_run(ex))
    pytest.importorskip("distributed")
    with open_executor(workers=2, dask="local") as ex:
        runs.append(_run(ex))
    for r in runs:
        assert np.array_equal(r.X, ref.X)
        for m in ref.eigenvalues:
            assert np.array_equal(r.eigenvalues[m], ref.eigenvalues[m], equal_nan=True)
        for a, b in zip(r.levels.criteria, ref.levels.criteria):
            assert np.array_equal(a.level, b.level)


def test_seed_reproducible_and_chunk_prefix_stable():
    a = monte_carlo(AC, "approach", samples=1500, seed=3, sigma_pct=10)
    b = monte_carlo(AC, "approach", samples=3000, seed=3, sigma_pct=10)
    assert np.array_equal(a.X, b.X[:, :1500])          # chunk k's stream does not depend on the total
    c = monte_carlo(AC, "approach", samples=1500, seed=4, sigma_pct=10)
    assert not np.array_equal(a.X, c.X)


def test_distributions_truncation_uniform_and_correlation():
    """keep_sign truncates at 0 (all samples keep the nominal's sign); uniform pct bounds hold; the sample
    correlation of a correlated group is the given one within 4/sqrt(N) (normal theory, |r| s.e. <= 1/sqrt(N))."""
    cond = AC.condition("cruise_high")
    spec = parse_uncertainty({"Cm_alpha": {"sigma_pct": 80, "keep_sign": True}, "CL_alpha": {"pct": 5},
                              "Cm_q": {"sigma_pct": 10}, "Cl_p": {"sigma_pct": 10},
                              "correlated": [{"parameters": ["Cm_q", "Cl_p"], "correlation": [[1, 0.7], [0.7, 1]]}]},
                             source="test")
    plan = sampling_plan(AC, cond, spec)
    N = 20000
    X = draw(plan, N, np.random.SeedSequence(1))
    x = dict(zip(plan.names, X))
    assert np.all(x["Cm_alpha"] < 0) and cond.derivatives["Cm_alpha"] < 0
    cla = cond.derivatives["CL_alpha"]
    assert np.all(np.abs(x["CL_alpha"] - cla) <= 0.05 * abs(cla) * (1 + 1e-12))
    assert np.corrcoef(x["Cm_q"], x["Cl_p"])[0, 1] == pytest.approx(0.7, abs=4 / math.sqrt(N))
    assert np.std(x["Cm_q"]) == pytest.approx(0.1 * abs(cond.derivatives["Cm_q"]), rel=4 / math.sqrt(2 * N))


def test_result_tables_and_outputs(tmp_path):
    res = monte_carlo(AC, "cruise_high", samples=2000, seed=1, sigma_pct=10)
    text = res.to_text()
    assert "P(L1)" in text and "--sigma-pct" in text and "Sobol" in text
    rows = {(r[0], r[1]): r for r in res.probability_rows()}
    for r in rows.values():
        assert sum(r[2:]) == pytest.approx(1.0)
    d = res.to_dict()
    assert d["samples"] == 2000 and d["drivers"]["roll"]["sobol"][0]["parameter"] == "Cl_p"
    ds = res.to_xarray()
    assert ds.sizes["sample"] == 2000 and "level_short_period_zeta" in ds
    res.to_csv(tmp_path / "s.csv")
    head = (tmp_path / "s.csv").read_text().splitlines()
    assert len(head) == 2001 and head[0].startswith("param_")


def test_envelope_probabilities():
    env = uncertainty_envelope(AC, condition="cruise_high", mach=[0.6, 0.8], altitude=[6000.0, 9000.0],
                               samples=1200, seed=2, sigma_pct=10)
    p = env.probability("short_period", "zeta")
    assert p.shape == (2, 2) and np.all((0 <= p) & (p <= 1))
    total = env.counts.sum(axis=-1)
    assert np.all(total == 1200)
    # the nominal grid point of the 747 (cruise_high, M 0.8, 40,000 ft) is covered by the sweep machinery;
    # here: a point's probabilities equal a single-condition Monte Carlo of that point with the same seed
    cond = vary_condition(AC, "cruise_high", mach=0.8, altitude=9000.0, hold="mach")
    one = monte_carlo(AC.with_condition(cond), cond.name, samples=1200, seed=2, sigma_pct=10)
    lv = one.levels.get("short_period", "zeta").level
    assert p[1, 1] == pytest.approx(np.mean(lv == 1))


def test_no_table_without_sigma_is_an_error():
    with pytest.raises(phugoid.DataError, match="no \\[uncertainty\\] table"):
        monte_carlo(AC, "cruise_high", samples=10)


@pytest.mark.parametrize("table,match", [
    ({"Cm_alpha": {"sigma_pct": 10, "pct": 3}}, "exactly one"),
    ({"Cm_alpha": {"sigma": -1}}, ">= 0"),
    ({"Cm_alpha": {"low": 1, "high": 0}}, "low < high"),
    ({"Cm_alpha": {"sigma_pct": 10}, "Cm_q": {"sigma_pct": 10},
      "correlated": [{"parameters": ["Cm_alpha", "Cm_q"], "correlation": [[1, 1.0], [1.0, 1]]}]}, "positive definite"),
    ({"Cm_alpha": {"sigma_pct": 10}, "correlated": [{"parameters": ["Cm_alpha", "Cm_q"],
                                                      "correlation": [[1, 0.5], [0.5, 1]]}]}, "no distribution"),
    ({"Cm_alpha": {"spread": 3}}, "unknown key"),
])
def test_bad_tables_are_one_line_errors(table, match):
    with pytest.raises(phugoid.DataError, match=match) as e:
        parse_uncertainty(table, source="u.toml")
    assert "\n" not in str(e.value) and "u.toml" in str(e.value)


def test_unknown_parameter_names_the_key():
    spec = parse_uncertainty({"Cm_alfa": {"sigma_pct": 10}}, source="u.toml")
    with pytest.raises(phugoid.DataError, match="did you mean 'Cm_alpha'") as e:
        sampling_plan(AC, AC.condition("cruise_high"), spec)
    assert "uncertainty.Cm_alfa" in str(e.value)


def test_default_spec_skips_zero_and_polar_only_derivatives():
    plan = sampling_plan(AC, AC.condition("cruise_high"), default_spec(10))
    assert "CD0" not in plan.names and all(v != 0 for v in plan.nominal)
