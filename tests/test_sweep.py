"""Envelope sweeps: phugoid.envelope.sweep, phugoid.core.modal, phugoid.core.envelope, plotting.envelope.

Validation tests name their source and tolerance; tests comparing the sweep
with phugoid's own per-condition analysis are consistency checks (the same
equations reached two ways), not validation.
"""
from __future__ import annotations

import io
import json
from collections import Counter
from dataclasses import replace

import numpy as np
import pytest

import phugoid
from phugoid.core import envelope as CE
from phugoid.core import linear as CLin
from phugoid.core import modal
from phugoid.errors import DataError, ModelError
from phugoid.linear.model import LinearModel
from phugoid.linear.modes import find_modes
from phugoid.envelope.progress import StderrProgress
from phugoid.envelope.sweep import sweep
from phugoid.envelope.tabulated import table_data
from phugoid.units import FT

BACKENDS = ["numpy", "poly", "auto"] + (["numba"] if modal.numba_available() else [])


@pytest.fixture(scope="module")
def xv5a():
    return phugoid.load_aircraft("xv5a")


@pytest.fixture(scope="module")
def b747():
    return phugoid.load_aircraft("boeing747")


def _names_and_roots(table):
    names = Counter()
    roots = []
    for m in table.modes:
        names[m.name] += len(m.eigenvalues)
        roots += [complex(x) for x in m.eigenvalues]
    return names, np.sort_complex(np.array(roots))


# ---------------------------------------------------------------------------
# consistency with the per-condition analysis
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_tabulated_points_reproduce_the_condition_models(xv5a, backend):
    """Consistency: at the four tabulated (M, h) of the XV-5A the interpolated sweep builds the
    same models as phugoid.longitudinal_model / lateral_model (eigenvalues to 1e-9 relative)."""
    res = sweep(xv5a, mach=[0.6, 0.7, 0.8], altitude=[0.0, 10000 * FT, 20000 * FT], backend=backend)
    for cond in xv5a.conditions:
        i = [0.6, 0.7, 0.8].index(cond.mach)
        j = 0 if cond.altitude == 0 else 2
        assert not res.extrapolated[i, j, 0, 0]
        for ax, build in (("longitudinal", phugoid.longitudinal_model), ("lateral", phugoid.lateral_model)):
            ref = np.sort_complex(np.linalg.eigvals(build(xv5a, cond).A))
            got = np.sort_complex(res.roots[ax][i, j, 0, 0])
            np.testing.assert_allclose(got, ref, rtol=1e-9, atol=1e-12)
        assert res.CL1[i, j, 0, 0] == pytest.approx(cond.coefficients["CL"], rel=1e-12)
        assert res.alpha0[i, j, 0, 0] == pytest.approx(cond.alpha0, rel=1e-9)


def test_xv5a_table_3_8_and_3_11_roots(xv5a):
    """Validation: GE report R64FPD151 (GE (1964)) Table 3.8 (elastic, controls fixed), short period
    at M 0.6 S.L. -3.487 +/- j2.555 and at M 0.6 20,000 ft -1.806 +/- j2.362 (0.5 % tolerance;
    docs/validation.md reports 0.3 %); Table 3.11 dutch roll at M 0.6 S.L. -1.093 +/- j5.597 and at
    M 0.8 20,000 ft -0.710 +/- j3.719 (2 % on omega_n and 5 % on the real part)."""
    res = sweep(xv5a, mach=[0.6, 0.8], altitude=[0.0, 20000 * FT])
    sp = res.mode("short_period").eigenvalue
    for (i, j), ref in (((0, 0), -3.487 + 2.555j), ((0, 1), -1.806 + 2.362j)):
        assert abs(sp[i, j, 0, 0] - ref) / abs(ref) < 0.005
    dr = res.mode("dutch_roll").eigenvalue
    for (i, j), ref in (((0, 0), -1.093 + 5.597j), ((1, 1), -0.710 + 3.719j)):
        lam = dr[i, j, 0, 0]
        assert abs(abs(lam) - abs(ref)) / abs(ref) < 0.02
        assert abs(lam.real - ref.real) / abs(ref.real) < 0.05


def test_interpolated_point_equals_a_hand_built_condition(xv5a):
    """Consistency: at M 0.7, 10,000 ft the derivatives are the mean of the four tabulated columns
    (bilinear, midpoint) and the trim is level flight; a FlightCondition built by hand with those
    numbers gives the same eigenvalues through phugoid.longitudinal_model (1e-9 relative)."""
    from phugoid.core.atmosphere import atmosphere

    h = 10000 * FT
    res = sweep(xv5a, mach=[0.7], altitude=[h])
    st = atmosphere(h, model="ardc1959")
    V = 0.7 * float(st.a)
    q = 0.5 * float(st.rho) * V * V
    conds = xv5a.conditions
    d = {k: float(np.mean([c.derivatives[k] for c in conds])) for k in conds[0].derivatives}
    W = conds[0].weight
    CL = W / (q * xv5a.geometry.S)
    azl = np.mean([c.alpha0 - c.coefficients["CL"] / c.derivatives["CL_alpha"] for c in conds])
    cond = replace(conds[0], name="mid", mach=0.7, altitude=h, V=V, qbar=q, rho=float(st.rho), derivatives=d,
                   alpha0=float(azl + CL / d["CL_alpha"]),
                   coefficients={**dict(conds[0].coefficients), "CL": CL})
    for ax, build in (("longitudinal", phugoid.longitudinal_model), ("lateral", phugoid.lateral_model)):
        ref = np.sort_complex(np.linalg.eigvals(build(xv5a, cond).A))
        np.testing.assert_allclose(np.sort_complex(res.roots[ax][0, 0, 0, 0]), ref, rtol=1e-9)


def test_hold_method_at_its_condition(b747):
    """Consistency: holding the 747 cruise_high derivatives, the point M 0.9 at 40,000 ft is that
    condition (speed from the US 1976 atmosphere instead of the file's V = 871 ft/s, so 0.2 %)."""
    res = sweep(b747, mach=[0.8, 0.9], altitude=[40000 * FT], method="hold", condition="cruise_high")
    ref = phugoid.find_modes(phugoid.longitudinal_model(b747, "cruise_high"))
    assert res.mode("short_period").wn[1, 0, 0, 0] == pytest.approx(ref["short_period"].wn, rel=2e-3)
    assert res.mode("phugoid").zeta[1, 0, 0, 0] == pytest.approx(ref["phugoid"].zeta, rel=2e-3)
    assert res.extrapolated[0, 0, 0, 0] and not res.extrapolated[1, 0, 0, 0]
    assert "longitudinal" in res.axes


# ---------------------------------------------------------------------------
# mode naming: vectorised classifier against find_modes at every point
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("backend", BACKENDS)
def test_names_match_find_modes_on_every_grid_point(xv5a, backend):
    """Every point of a grid that contains split phugoids (M >= 0.7), a split short period
    (c.g. 5 % and 15 % MAC aft: C_m_alpha > 0) and ordinary points: the same mode names and
    eigenvalues as phugoid.find_modes on the point's own model."""
    res = sweep(xv5a, mach=np.linspace(0.4, 0.9, 6), altitude=np.array([0, 10000, 20000, 35000]) * FT,
                dxcg=[0.0, 0.05, 0.15], backend=backend)
    seen = Counter()
    for idx in np.ndindex(res.shape):
        for ax in res.axes:
            table = res.mode_table(ax, *idx)
            names, roots = _names_and_roots(table)
            got = Counter(res.names(ax)[idx])
            assert got == names, (ax, idx)
            np.testing.assert_allclose(np.sort_complex(res.roots[ax][idx]), roots, rtol=1e-8, atol=1e-12)
            seen.update(f"{ax}:{n}" for n in names)
            for m in table.modes:            # representative metrics agree too
                if m.name in ("short_period", "phugoid", "dutch_roll") and m.oscillatory:
                    assert res.mode(m.name).wn[idx] == pytest.approx(m.wn, rel=1e-8)
                    assert res.mode(m.name).zeta[idx] == pytest.approx(m.zeta, rel=1e-7, abs=1e-12)
    # the grid exercises the split cases
    assert seen["longitudinal:aperiodic"] > 0 and seen["longitudinal:phugoid"] > 0
    assert any(np.isnan(res.mode("short_period").wn[:, :, 0, 2]).ravel())


@pytest.mark.parametrize("axis,states", [("longitudinal", ("u", "w", "q", "theta")),
                                         ("lateral", ("v", "p", "r", "phi"))])
@pytest.mark.parametrize("backend", BACKENDS)
def test_classifier_matches_find_modes_on_random_matrices(axis, states, backend):
    """Random 4x4 matrices (all pair/real patterns, including two lateral pairs): the codes of
    modal.modes4 name the roots as find_modes does."""
    rng = np.random.default_rng(7)
    A = rng.standard_normal((400, 4, 4))
    V = np.full(400, 120.0)
    lam, codes = modal.modes4(A, V, axis=axis, backend=backend)
    patterns = Counter()
    for k in range(A.shape[0]):
        m = LinearModel(A[k], np.zeros((4, 0)), states, ("m/s", "rad/s", "rad/s", "rad"), axes=axis, V0=120.0)
        names, roots = _names_and_roots(find_modes(m))
        assert Counter(modal.CODE_NAMES[int(c)] for c in codes[k]) == names, k
        np.testing.assert_allclose(np.sort_complex(lam[k]), roots, rtol=1e-7, atol=1e-10)
        patterns[int(np.sum(np.abs(lam[k].imag) > 0)) // 2] += 1
    assert set(patterns) == {0, 1, 2}


def test_eigvals4_backends_agree_on_the_library():
    """The compiled Bairstow kernel against LAPACK on every model of the built-in library."""
    if not modal.numba_available():
        pytest.skip("numba not installed")
    mats = []
    for name in ("xv5a", "boeing747", "bizjet"):
        ac = phugoid.load_aircraft(name)
        for c in ac.conditions:
            mats.append(phugoid.longitudinal_model(ac, c, form="stability" if c.form != "matrix" else "hybrid").A)
            if "lateral" in c.axes_available:
                mats.append(phugoid.lateral_model(ac, c, form="v").A)
    A = np.array(mats)
    got = modal.eigvals4(A, backend="numba")
    ref = np.linalg.eigvals(A)
    for g, r in zip(got, ref):
        np.testing.assert_allclose(np.sort_complex(g), np.sort_complex(r), rtol=1e-10)
    np.testing.assert_allclose(modal.charpoly4(A[0]), np.poly(np.linalg.eigvals(A[0]))[1:].real, rtol=1e-10)


def test_closed_form_builders_equal_core_linear():
    """core.envelope's closed-form elimination equals core.linear's general solve (1e-12)."""
    rng = np.random.default_rng(3)
    n = 50
    keys = ("Xu", "Xw", "Xq", "Xw_dot", "Zu", "Zw", "Zq", "Zw_dot", "Mu", "Mw", "Mq", "Mw_dot")
    d = {k: rng.standard_normal(n) * 100 for k in keys}
    m, Iy, U0, th = 1000 + rng.random(n) * 100, 5000 + rng.random(n), 100 + rng.random(n) * 50, rng.random(n) * 0.2
    A1 = CE.level_longitudinal_matrices(d, mass=m, Iy=Iy, U0=U0, g=9.81, theta0=th)
    A2, _ = CLin.longitudinal_matrices(d, mass=m, Iy=Iy, U0=U0, W0=0.0, theta0=th, g=9.81)
    np.testing.assert_allclose(A1, A2, rtol=1e-12, atol=1e-12)
    dl = {k: rng.standard_normal(n) * 100 for k in ("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr")}
    Ix, Iz, Ixz = 3000 + rng.random(n), 6000 + rng.random(n), rng.standard_normal(n) * 300
    B1 = CE.level_lateral_matrices(dl, mass=m, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=U0, g=9.81, theta0=th)
    B2, _ = CLin.lateral_matrices(dl, mass=m, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=U0, W0=0.0, theta0=th, g=9.81)
    np.testing.assert_allclose(B1, B2[..., :4, :4], rtol=1e-12, atol=1e-12)


def test_builders_give_the_same_sweep(xv5a):
    a = sweep(xv5a, mach=[0.5, 0.8], altitude=[0.0, 9000.0], builder="closed", backend="numpy")
    b = sweep(xv5a, mach=[0.5, 0.8], altitude=[0.0, 9000.0], builder="linear", backend="numpy")
    for ax in a.axes:
        np.testing.assert_allclose(a.A[ax], b.A[ax], rtol=1e-12, atol=1e-14)


# ---------------------------------------------------------------------------
# grid options
# ---------------------------------------------------------------------------
def test_weight_and_cg(xv5a):
    """C_L1 scales with weight; moving the c.g. aft lowers the short-period frequency
    (C_m_alpha = C_L_alpha (h - h_n), Etkin & Reid ch. 2)."""
    W0 = xv5a.conditions[0].weight
    res = sweep(xv5a, mach=[0.6], altitude=[0.0], weight=[W0, 1.2 * W0], dxcg=[-0.05, 0.0, 0.02])
    assert res.shape == (1, 1, 2, 3)
    assert res.CL1[0, 0, 1, 1] / res.CL1[0, 0, 0, 1] == pytest.approx(1.2)
    wn = res.mode("short_period").wn[0, 0, 0, :]
    assert wn[0] > wn[1] > wn[2]
    base = sweep(xv5a, mach=[0.6], altitude=[0.0])
    assert res.mode("short_period").wn[0, 0, 0, 1] == pytest.approx(base.mode("short_period").wn[0, 0, 0, 0])


def test_extrapolation_flags_and_modes(xv5a):
    res = sweep(xv5a, mach=[0.4, 0.6, 0.8], altitude=[0.0, 30000 * FT])
    ex = res.extrapolated[:, :, 0, 0]
    assert ex.tolist() == [[True, True], [False, True], [False, True]]
    lin = sweep(xv5a, mach=[0.4], altitude=[0.0], extrapolate="linear")
    hold = sweep(xv5a, mach=[0.4], altitude=[0.0], extrapolate="hold")
    assert lin.mode("short_period").wn[0, 0, 0, 0] != pytest.approx(hold.mode("short_period").wn[0, 0, 0, 0])
    assert "held at the nearest" in res.notes[0]


def test_table_data_and_errors(xv5a, b747):
    td = table_data(xv5a)
    assert td.method == "interpolate" and td.mach_nodes.tolist() == [0.6, 0.8]
    assert td.altitude_nodes.tolist() == pytest.approx([0.0, 20000 * FT])
    with pytest.raises(ModelError, match="grid"):
        sweep(b747, mach=[0.5], altitude=[0.0])
    with pytest.raises(ModelError, match="matrix"):
        sweep(phugoid.load_aircraft("bizjet"), mach=[0.5], altitude=[0.0], method="hold")
    with pytest.raises(DataError):
        sweep(xv5a, mach=[0.5], altitude=[0.0], extrapolate="cubic")
    with pytest.raises(DataError):
        sweep(xv5a, mach=[-0.5], altitude=[0.0])
    with pytest.raises(DataError):
        sweep(xv5a, mach=[0.5], altitude=[1e6])
    with pytest.raises(DataError, match="axis"):
        sweep(b747, mach=[0.5], altitude=[0.0], method="hold", condition="cruise_low", axes=("vertical",))


def test_progress_callback(xv5a):
    calls = []
    sweep(xv5a, mach=np.linspace(0.5, 0.8, 10), altitude=[0.0, 5000.0], chunk=7,
          progress=lambda d, t: calls.append((d, t)))
    assert calls[0] == (0, 20) and calls[-1] == (20, 20)
    assert [d for d, _ in calls] == sorted(d for d, _ in calls) and len(calls) == 4
    quiet = io.StringIO()
    bar = StderrProgress(stream=quiet)
    for d in (0, 10, 20):
        bar(d, 20)
    assert quiet.getvalue() == "" and not bar.shown          # fast: nothing drawn
    loud = io.StringIO()
    bar = StderrProgress("sweep", min_seconds=0.0, stream=loud)
    for d in (0, 10, 20):
        bar(d, 20)
    assert "100%" in loud.getvalue() and loud.getvalue().endswith("\n")


def test_tables_and_dict(xv5a):
    res = sweep(xv5a, mach=[0.6, 0.8], altitude=[0.0, 20000 * FT])
    header, rows = res.table_rows("longitudinal")
    assert header[:3] == ["M", "Altitude [ft]", "Roots of characteristic equation [1/s]"]
    # M 0.8 S.L. phugoid split: one divergent root, T2 printed negative as in XV-5A Table 3.7
    t2 = [r for r in rows if r[-1] == "aperiodic" and r[2].startswith("+")]
    assert t2 and all(float(r[5]) < 0 for r in t2)
    assert "φ/v_e [deg/(ft/s)]" in res.table_rows("lateral")[0]
    text = res.table_text("lateral")
    assert "dutch roll" in text and "S.L." in text
    json.dumps(res.to_dict())
    lv = res.levels("short_period")
    assert lv.shape == (2, 2) and set(lv.ravel()) <= {1, 2, 3, 4}


# ---------------------------------------------------------------------------
# charts
# ---------------------------------------------------------------------------
def test_envelope_plot_structure(xv5a):
    pytest.importorskip("matplotlib")
    from phugoid.plotting.envelope import cap_chart, dutch_roll_chart, envelope_plot

    res = sweep(xv5a, mach=np.linspace(0.4, 0.8, 5), altitude=np.array([0, 20000, 40000]) * FT)
    fig = envelope_plot(res, "short_period")
    axes = fig.get_axes()
    assert len(axes) == 2
    assert axes[0].get_xlabel() == "Mach number M [-]" and "[rad/s]" in axes[0].get_ylabel()
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["S.L.", "20,000 ft", "40,000 ft"]
    # the file's category B: Level-1 short-period damping floor 0.30 (MIL-F-8785C Table IV)
    assert any(abs(l.get_ydata()[0] - 0.30) < 1e-12 for l in axes[1].get_lines() if len(l.get_ydata()) == 2)
    assert len(envelope_plot(res, "dutch_roll").get_axes()) == 3
    fig = envelope_plot(res, "phugoid")
    assert "x: mode absent" in " ".join(t.get_text() for t in fig.texts)
    pts = [("a", 20.0, 3.0), ("b", 50.0, 4.0)]
    assert cap_chart(pts, aircraft_class="I", category="A").get_axes()[0].get_xscale() == "log"
    assert len(dutch_roll_chart([("a", 4.0, 0.15)], aircraft_class="I", category="A").get_axes()) == 1
    with pytest.raises(phugoid.PhugoidError):
        envelope_plot(res, "nonsense")


def test_trimmed_sweep_matches_linear_model_at_reference_condition():
    """trim=True (nonlinear model trimmed by trim_batch, linearised by central differences)
    reproduces the linear model of the condition that defines it (747 cruise high, 0.5 %),
    a cross-check of the two paths."""
    import phugoid
    from phugoid.envelope.sweep import sweep

    ac = phugoid.load_aircraft("boeing747")
    c = ac.condition("cruise_high")
    res = sweep(ac, mach=[c.mach], altitude=[c.altitude], method="hold", condition="cruise_high",
                axes=["longitudinal"], trim=True)
    got = np.sort_complex(res.roots["longitudinal"].reshape(-1))
    ref = np.sort_complex(phugoid.longitudinal_model(ac, "cruise_high").eigenvalues())
    assert np.allclose(got, ref, rtol=5e-3)
    # the short period is insensitive to the trim model over the envelope (0.5 %)
    kw = dict(mach=[0.6, 0.75, 0.9], altitude=np.array([20000.0, 40000.0]) * FT, method="hold",
              condition="cruise_high", axes=["longitudinal"])
    a, b = sweep(ac, **kw), sweep(ac, trim=True, **kw)
    sp = lambda r: np.max(np.abs(r.roots["longitudinal"]), axis=-1)  # noqa: E731
    assert np.allclose(sp(a), sp(b), rtol=5e-3)


def test_trimmed_sweep_refuses_weight_grid():
    import phugoid
    from phugoid.errors import ModelError
    from phugoid.envelope.sweep import sweep

    with pytest.raises(ModelError, match="trim=True"):
        sweep(phugoid.load_aircraft("boeing747"), mach=[0.8], altitude=[9000.0], weight=[2.0e6, 2.5e6],
              method="hold", condition="cruise_high", trim=True)
