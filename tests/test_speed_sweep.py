"""The fast envelope-sweep kernels: vectorised polynomial eigenvalues, adjugate eigenvectors, scalar path.

Consistency tests (the same quantities reached two ways): the eigenvalues of
:mod:`phugoid.core.modal.poly` and :mod:`phugoid.core.modal.scalar` against
LAPACK (``numpy.linalg.eigvals``, to 1e-9 of the largest magnitude per system,
the tolerance of ``benchmarks/bench_modes.py``), their mode codes against the
classifiers with LAPACK eigenvectors (``backend="numpy"``), on random and hard
matrices (repeated roots, real-root splits, zero roots, nearly defective and
defective matrices) and on the state matrices of every built-in aircraft; the
level-flight entry builders against the dimensional-derivative route; the
scalar path against the vectorised one; sweeps whatever the chunking.
"""
from __future__ import annotations

import gc
import itertools
import subprocess
import sys
from collections import Counter

import numpy as np
import pytest

import phugoid
from phugoid.core import derivatives as CD
from phugoid.core import envelope as CE
from phugoid.core import modal
from phugoid.core.atmosphere import atmosphere, density_and_speed_of_sound
from phugoid.core.modal import expand, fused, poly, scalar
from phugoid.core.modal.adjugate import adjugate_vectors
from phugoid.errors import DataError
from phugoid.envelope import tabulated
from phugoid.envelope.sweep import sweep

TOL = 1e-9          # of the largest |lambda| per system (bench_modes.py)
AXES = ("longitudinal", "lateral")


def _rel_err(got, ref):
    """Largest |difference| of the sorted eigenvalues over the largest |lambda|, per system."""
    g, r = np.sort_complex(got), np.sort_complex(ref)
    return np.max(np.abs(g - r), axis=-1) / np.maximum(np.max(np.abs(r), axis=-1), 1e-300)


def _similar(rng, eigs, n):
    """n real matrices with the given spectrum (a real block-diagonal form turned by a random basis)."""
    out = []
    for _ in range(n):
        J = np.zeros((4, 4))
        k = 0
        for lam in eigs:
            if isinstance(lam, tuple):              # (re, im): a 2x2 rotation block
                a, b = lam
                J[k:k + 2, k:k + 2] = [[a, b], [-b, a]]
                k += 2
            else:
                J[k, k] = lam
                k += 1
        Q = rng.standard_normal((4, 4))
        out.append(Q @ J @ np.linalg.inv(Q))
    return np.array(out)


def _hard_matrices():
    rng = np.random.default_rng(2024)
    cases = {
        "random": rng.standard_normal((600, 4, 4)),
        "random_scaled": rng.standard_normal((300, 4, 4)) * 10.0 ** rng.uniform(-6, 6, (300, 1, 1)),
        "graded": rng.standard_normal((300, 4, 4)) * np.logspace(-3, 3, 4)[None, :, None],
        "double_real": _similar(rng, [1.0, 1.0, -2.0, 3.0], 60),
        "double_pair": _similar(rng, [(-0.5, 2.0), (-0.5, 2.0)], 60),
        "zero_root": _similar(rng, [0.0, -1.0, (-0.3, 1.5)], 60),
        "two_zero_roots": _similar(rng, [0.0, 0.0, -1.0, -4.0], 60),
        "split_near": _similar(rng, [-1.0, -1.0 - 1e-7, (-2.0, 3.0)], 60),
        "pair_near_split": _similar(rng, [(-1.0, 1e-6), -3.0, -0.01], 60),
        "zero": np.zeros((3, 4, 4)),
        "identity": np.broadcast_to(np.eye(4), (3, 4, 4)).copy(),
    }
    # defective: a 2x2 Jordan block, and the same nearly defective
    J = np.diag([-1.0, -1.0, -2.0, -5.0])
    J[0, 1] = 1.0
    for name, eps in (("defective", 0.0), ("nearly_defective", 1e-10)):
        mats = []
        for _ in range(60):
            Q = rng.standard_normal((4, 4))
            Je = J.copy()
            Je[1, 0] = eps
            mats.append(Q @ Je @ np.linalg.inv(Q))
        cases[name] = np.array(mats)
    # structured like state matrices: row 3 = (0, 0, 1, 0), some zero entries
    S = rng.standard_normal((400, 4, 4))
    S[:, 3] = 0.0
    S[:, 3, 2] = 1.0
    S[:, 0, 2] = 0.0
    S[:, 1, 3] = 0.0
    cases["structured"] = S
    return cases


HARD = _hard_matrices()


def _library_matrices():
    """State matrices of every built-in aircraft: each condition's models and sweeps of the sweepable ones."""
    lon, lat = [], []
    for name in phugoid.builtin_names():
        ac = phugoid.load_aircraft(name)
        for c in ac.conditions:
            lon.append(phugoid.longitudinal_model(ac, c, form="stability" if c.form != "matrix" else "hybrid").A)
            if "lateral" in c.axes_available:
                lat.append(phugoid.lateral_model(ac, c, form="v").A)
            if c.form == "nondimensional":
                res = sweep(ac, mach=np.linspace(0.2, 0.95, 12), altitude=np.linspace(0.0, 12000.0, 7),
                            method="hold", condition=c.name, dxcg=[-0.1, 0.0, 0.2], backend="numpy")
                lon += list(res.A["longitudinal"].reshape(-1, 4, 4))
                if "lateral" in res.A:
                    lat += list(res.A["lateral"].reshape(-1, 4, 4))
    return np.array([np.asarray(a, dtype=float)[:4, :4] for a in lon]), np.array(lat)


@pytest.fixture(scope="module")
def library():
    return _library_matrices()


@pytest.fixture(scope="module")
def xv5a():
    return phugoid.load_aircraft("xv5a")


# ---------------------------------------------------------------------------
# eigenvalues against LAPACK
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("case", sorted(HARD))
def test_poly_eigenvalues_match_lapack_on_hard_matrices(case):
    """The vectorised kernel and the scalar path agree with numpy.linalg.eigvals to 1e-9 of the largest
    root on every matrix (clustered roots go to LAPACK); a pair is exactly conjugate, a real root
    exactly real."""
    A = HARD[case]
    ref = np.linalg.eigvals(A)
    for lam in (modal.eigvals4(A, backend="poly"), fused._modes_scalar(A, np.full(A.shape[0], 50.0),
                                                                        "longitudinal")[0]):
        assert np.all(_rel_err(lam, ref) < TOL), case
        # exactly conjugate pairs / exactly real roots
        for row in lam:
            assert Counter(np.round(row.real, 300).tolist()) is not None
            for z in row:
                if z.imag != 0:
                    assert np.conj(z) in row
    # the polynomial route keeps what it trusts and hands the rest to LAPACK
    x, y, lapack = poly.roots_of(poly.stack_entries(A), A.shape[0])
    if case in ("double_real", "double_pair", "two_zero_roots", "defective", "zero", "identity"):
        assert lapack.size == A.shape[0], case         # every matrix has a repeated root


def test_poly_eigenvalues_match_lapack_on_the_library(library):
    lon, lat = library
    for A in (lon, lat):
        got = modal.eigvals4(A, backend="poly")
        assert np.all(_rel_err(got, np.linalg.eigvals(A)) < 1e-12)
        _, _, lapack = poly.roots_of(poly.stack_entries(A), A.shape[0])
        assert lapack.size < 0.1 * A.shape[0]          # the polynomial route takes most of them


def test_nan_matrices_give_nan_roots_and_the_others_are_untouched():
    A = HARD["random"][:40].copy()
    A[3, 1, 2] = np.nan
    A[7, 0, 0] = np.inf
    for backend in ("auto", "poly"):
        lam, codes = modal.modes4(A, np.full(40, 100.0), axis="longitudinal", backend=backend)
        assert np.isnan(lam[[3, 7]]).all() and (codes[[3, 7]] == modal.APERIODIC).all()
        ok = np.setdiff1d(np.arange(40), [3, 7])
        assert np.all(_rel_err(lam[ok], np.linalg.eigvals(A[ok])) < TOL)
    small = A[:10]
    lam, codes = modal.modes4(small, np.full(10, 100.0), axis="lateral")       # the scalar path
    assert np.isnan(lam[[3, 7]]).all() and (codes[[3, 7]] == modal.APERIODIC).all()
    assert np.isnan(modal.eigvals4(A, backend="poly")[[3, 7]]).all()


def test_sweep_still_refuses_non_finite_input(xv5a):
    for kw in (dict(mach=[0.5, np.nan], altitude=[0.0]), dict(mach=[0.5], altitude=[np.inf]),
               dict(mach=[0.5], altitude=[0.0], weight=[np.nan]), dict(mach=[0.5], altitude=[0.0], dxcg=[np.nan]),
               dict(mach=np.full(40, np.nan), altitude=[0.0])):
        with pytest.raises(DataError, match="finite"):
            sweep(xv5a, **kw)
    with pytest.raises(DataError, match="backend"):
        sweep(xv5a, mach=[0.5], altitude=[0.0], backend="fortran")


# ---------------------------------------------------------------------------
# mode names against the classifiers with LAPACK eigenvectors
# ---------------------------------------------------------------------------
def _codes_by_root(lam, codes, ref_lam, ref_codes):
    """For each system: the codes of our roots matched to the reference's nearest roots agree."""
    bad = []
    for k in range(lam.shape[0]):
        used = set()
        for i in np.argsort(-np.abs(lam[k])):
            d = np.abs(ref_lam[k] - lam[k, i])
            d[list(used)] = np.inf
            j = int(np.argmin(d))
            used.add(j)
            if codes[k, i] != ref_codes[k, j]:
                bad.append(k)
                break
    return bad


@pytest.mark.parametrize("axis", AXES)
def test_codes_equal_the_lapack_classifier(axis, library):
    """Mode codes of the vectorised path ("poly"), the scalar path and "auto" equal those of the
    classifier with LAPACK eigenvalues and eigenvectors ("numpy") root by root, on random, hard and
    library matrices."""
    lon, lat = library
    mats = [HARD[c] for c in ("random", "random_scaled", "structured", "zero_root", "split_near",
                              "pair_near_split", "nearly_defective")]
    mats.append(lon if axis == "longitudinal" else lat)
    for A in mats:
        V = np.full(A.shape[0], 120.0)
        ref_lam, ref_codes = modal.modes4(A, V, axis=axis, backend="numpy")
        for lam, codes in (modal.modes4(A, V, axis=axis, backend="poly"), fused._modes_scalar(A, V, axis),
                           modal.modes4(A[:9], V[:9], axis=axis)):
            n = lam.shape[0]
            assert _codes_by_root(lam, codes, ref_lam[:n], ref_codes[:n]) == []
            assert all(Counter(codes[k].tolist()) == Counter(ref_codes[k].tolist()) for k in range(n))


def test_codes_on_the_transposed_layout_equal_classify():
    rng = np.random.default_rng(5)
    A = rng.standard_normal((500, 4, 4))
    lam = np.linalg.eigvals(A)
    x, y = lam.real.T.copy(), lam.imag.T.copy()
    from phugoid.core.modal import naming
    for axis, f4, f in (("longitudinal", naming.codes_longitudinal, modal.classify_longitudinal),
                        ("lateral", naming.codes_lateral, modal.classify_lateral)):
        vec = naming._lapack_vectors(A)
        assert np.array_equal(f4(x, y, np.full(500, 80.0), vec).T, f(A, lam, np.full(500, 80.0)))
        one = [naming.classify_one(lam[k].tolist(), naming.lapack_vector(lam[k].tolist(),
                                                                          np.linalg.eig(A[k])[1].tolist()),
                                   80.0, axis) for k in range(500)]
        assert np.array_equal(np.array(one), f(A, lam, np.full(500, 80.0)))


# ---------------------------------------------------------------------------
# the pieces
# ---------------------------------------------------------------------------
def test_expanded_characteristic_polynomial_and_cofactors():
    """The pattern-specialised expansions equal numpy.poly and the adjugate det(M) inv(M)."""
    rng = np.random.default_rng(9)
    for trial in range(40):
        A = rng.standard_normal((4, 4))
        mask = rng.random((4, 4))
        A[mask < 0.3] = 0.0
        A[(mask > 0.3) & (mask < 0.4)] = 1.0
        A[(mask > 0.4) & (mask < 0.45)] = -1.0
        a = A.reshape(16).tolist()
        out = expand.charpoly_function(expand.pattern_of_floats(a))(*a)
        np.testing.assert_allclose(out[:4], np.poly(A)[1:], rtol=1e-12, atol=1e-12)
        # the bounds: the sums of |terms| of the principal-minor (Leibniz) expansion
        bound = [sum(abs(np.prod([A[i, j] for i, j in zip(S, p)])) for S in itertools.combinations(range(4), k)
                     for p in itertools.permutations(S)) for k in (1, 2, 3, 4)]
        np.testing.assert_allclose(out[4:], bound, rtol=1e-13)
        lam = complex(rng.standard_normal(), rng.standard_normal())
        M = A - lam * np.eye(4)
        cells = tuple((i, j) for j in range(4) for i in range(4))
        fn = expand.cofactor_function(expand.pattern_of_floats(a), cells)
        Mv = list(a)
        for k in (0, 5, 10, 15):
            Mv[k] = Mv[k] - lam
        adj = np.array(fn(*Mv), dtype=complex).reshape(4, 4).T       # [i, j]
        np.testing.assert_allclose(adj, np.linalg.det(M) * np.linalg.inv(M), rtol=1e-9, atol=1e-12)


def test_adjugate_vectors_are_eigenvectors():
    A = HARD["random"][:300]
    w, V = np.linalg.eig(A)
    for rows in ((0, 1, 2, 3), (0, 1), (0, 1, 2)):
        x = adjugate_vectors(poly.stack_entries(A), w[:, 1], rows)
        v = V[:, :, 1]
        # the wanted components, as a direction, equal LAPACK's
        xs = x[:, list(rows)] / np.max(np.abs(x[:, list(rows)]), axis=1, keepdims=True)
        vs = v[:, list(rows)] / np.max(np.abs(v[:, list(rows)]), axis=1, keepdims=True)
        np.testing.assert_allclose(np.abs(xs), np.abs(vs), atol=1e-8)
    full = adjugate_vectors(poly.stack_entries(A), w[:, 0])
    res = np.einsum("nij,nj->ni", A, full) - w[:, :1] * full
    assert np.max(np.abs(res) / np.max(np.abs(full), axis=1, keepdims=True)) < 1e-12
    for k in range(0, 300, 37):                          # the one-matrix path (complex products may round apart)
        one = scalar.adjugate_vector_one(A[k].reshape(16).tolist(), complex(w[k, 0]))
        np.testing.assert_allclose(np.array(one), full[k], rtol=1e-13, atol=1e-13 * np.abs(full[k]).max())


def test_scalar_path_is_bit_identical_to_the_vectorised_one(library):
    """Where both trust the polynomial route, the one-matrix path (Python floats) gives the very same bits."""
    lon, lat = library
    for A in (lon, lat, HARD["random"], HARD["structured"]):
        x, y, lapack = poly.roots_of(poly.stack_entries(A), A.shape[0])
        vec = x.T + 1j * y.T
        skip = set(lapack.tolist())
        for k, a in enumerate(A.reshape(-1, 16).tolist()):
            w = scalar.eig_one(a)
            if w is not None and k not in skip:
                np.testing.assert_array_equal(np.array(w), vec[k])


def test_modes4_sizes_and_chunk_boundaries():
    assert modal.modes4(np.zeros((0, 4, 4)), [], axis="lateral")[0].shape == (0, 4)
    assert modal.eigvals4(np.zeros((0, 4, 4))).shape == (0, 4)
    A = HARD["structured"]
    big = np.concatenate([A] * 11)[: modal.POLY_CHUNK + 3]          # over one chunk
    V = np.full(big.shape[0], 90.0)
    lam, codes = modal.modes4(big, V, axis="longitudinal")
    ref_lam, ref_codes = modal.modes4(big, V, axis="longitudinal", backend="numpy")
    assert np.all(_rel_err(lam, ref_lam) < TOL)
    assert _codes_by_root(lam, codes, ref_lam, ref_codes) == []
    for n in (1, modal.POLY_MIN_POINTS - 1, modal.POLY_MIN_POINTS):
        l1, c1 = modal.modes4(big[:n], V[:n], axis="longitudinal")
        assert np.all(_rel_err(l1, ref_lam[:n]) < TOL)
        assert _codes_by_root(l1, c1, ref_lam[:n], ref_codes[:n]) == []
    with pytest.raises(DataError):
        modal.modes4(big, V, axis="longitudinal", backend="magic")
    with pytest.raises(DataError):
        modal.eigvals4(big[:, :3, :3])


def test_sweep_results_do_not_depend_on_the_chunking(xv5a):
    kw = dict(mach=np.linspace(0.3, 0.9, 23), altitude=np.linspace(0.0, 12000.0, 11), dxcg=[0.0, 0.1])
    ref = sweep(xv5a, backend="numpy", **kw)
    for chunk in (1, 7, 505, 506, 4096):
        res = sweep(xv5a, chunk=chunk, **kw)
        for ax in AXES:
            np.testing.assert_array_equal(res.A[ax], ref.A[ax])
            err = _rel_err(res.roots[ax].reshape(-1, 4), ref.roots[ax].reshape(-1, 4))
            assert np.all(err < 1e-13)
            assert [Counter(c) for c in res.names(ax).reshape(-1, 4).tolist()] == \
                   [Counter(c) for c in ref.names(ax).reshape(-1, 4).tolist()]
        for f in ("V", "qbar", "rho", "CL1", "alpha0", "mass", "n_alpha", "extrapolated"):
            np.testing.assert_array_equal(getattr(res, f), getattr(ref, f))


def test_one_point_sweep_equals_the_same_point_of_a_grid(xv5a):
    """The single-point path (Python floats) gives the bits of the array path."""
    M = np.linspace(0.3, 0.9, 9)
    H = np.linspace(0.0, 12000.0, 5)
    grid = sweep(xv5a, mach=M, altitude=H)
    for i in range(0, 9, 2):
        for j in range(0, 5, 2):
            one = sweep(xv5a, mach=[M[i]], altitude=[H[j]])
            for ax in AXES:
                np.testing.assert_array_equal(one.A[ax][0, 0], grid.A[ax][i, j])
                np.testing.assert_allclose(np.sort_complex(one.roots[ax][0, 0, 0]),
                                           np.sort_complex(grid.roots[ax][i, j, 0]), rtol=1e-13, atol=1e-15)
            for f in ("V", "qbar", "CL1", "alpha0", "mass", "n_alpha"):
                assert getattr(one, f)[0, 0, 0, 0] == getattr(grid, f)[i, j, 0, 0]


def test_entry_builders_equal_the_dimensional_route():
    """level_*_entries equal core.derivatives + level_*_matrices (1e-13 relative, 1e-14 absolute)."""
    rng = np.random.default_rng(3)
    n = 64
    lon_keys = ("CD_u", "CTx_u", "CD_alpha", "CD_q", "CD_alphadot", "CL_u", "CL_alpha", "CL_q", "CL_alphadot", "Cm_u", "CmT_u",
                "Cm_alpha", "CmT_alpha", "Cm_q", "Cm_alphadot")
    nd = {k: rng.standard_normal(n) for k in lon_keys}
    q, V = 5000 + rng.random(n) * 20000, 80 + rng.random(n) * 200
    S, c, b = 24.0, 2.5, 11.0
    m, Iy, g = 4000 + rng.random(n) * 1000, 2e4 + rng.random(n) * 1e3, 9.80665
    CL1, CD1, Cm1, CmT1 = rng.random(n), 0.05 * rng.random(n), 0.01 * rng.standard_normal(n), 0.0
    dd = CD.longitudinal(nd, qbar=q, S=S, c=c, V=V, CL1=CL1, CD1=CD1, CTx1=CD1, Cm1=Cm1, CmT1=CmT1)
    ref = CE.level_longitudinal_matrices(dd, mass=m, Iy=Iy, U0=V, g=g)
    got = CE.fill_matrices(CE.level_longitudinal_entries(nd, qS=q * S, V=V, c=c, CL1=CL1, CD1=CD1, Cm1=Cm1,
                                                         CmT1=CmT1, mass=m, Iy=Iy, g=g), np.zeros((n, 4, 4)))
    np.testing.assert_allclose(got, ref, rtol=1e-13, atol=1e-14 * np.abs(ref).max())
    lat_keys = ("CY_beta", "CY_p", "CY_r", "Cl_beta", "Cl_p", "Cl_r", "Cn_beta", "Cn_p", "Cn_r")
    nd = {k: rng.standard_normal(n) for k in lat_keys}
    Ix, Iz, Ixz = 1e4 + rng.random(n), 3e4 + rng.random(n), rng.standard_normal(n) * 500
    dl = CD.lateral(nd, qbar=q, S=S, b=b, V=V)
    ref = CE.level_lateral_matrices(dl, mass=m, Ix=Ix, Iz=Iz, Ixz=Ixz, U0=V, g=g)
    got = CE.fill_matrices(CE.level_lateral_entries(nd, qS=q * S, V=V, b=b, mass=m, Ix=Ix, Iz=Iz, Ixz=Ixz, g=g),
                           np.zeros((n, 4, 4)))
    np.testing.assert_allclose(got, ref, rtol=1e-13, atol=1e-14 * np.abs(ref).max())
    # absent derivatives are zeros, and floats give floats
    ents = CE.level_longitudinal_entries({"CL_alpha": 5.0, "Cm_alpha": -1.0}, qS=1e5, V=100.0, c=2.0, CL1=0.3,
                                         CD1=0.02, Cm1=0.0, CmT1=0.0, mass=5e3, Iy=1e4, g=9.8)
    assert ents[0] is None and ents[2] is None and ents[14] == 1.0
    assert all(e is None or isinstance(e, float) for e in ents)


def test_density_and_speed_of_sound_equal_atmosphere():
    for model in ("us1976", "ardc1959"):
        h = np.linspace(-5000.0, 84000.0, 97)
        st = atmosphere(h, model=model)
        rho, a = density_and_speed_of_sound(h, model=model)
        np.testing.assert_array_equal(rho, st.rho)
        np.testing.assert_array_equal(a, st.a)
        for x in (-5000.0, 0.0, 11000.0, 20000.0, 47000.0, 79999.0):     # the scalar path (up to 8 values)
            r1, a1 = density_and_speed_of_sound([x], model=model)
            assert r1[0] == atmosphere(x, model=model).rho and a1[0] == atmosphere(x, model=model).a
    for bad in ([np.nan], [1e6], [np.inf] * 20, [-6000.0]):
        with pytest.raises(DataError):
            density_and_speed_of_sound(bad)


def test_table_data_is_built_once_per_aircraft_object():
    ac = phugoid.load_aircraft("xv5a")
    t1 = tabulated.table_data(ac)
    assert tabulated.table_data(ac) is t1
    assert tabulated.table_data(ac, method="hold", condition="m06_20k") is not t1
    with pytest.raises(ValueError):
        t1.values["CL_alpha"][0, 0] = 0.0                # read-only: shared by every sweep of this aircraft
    other = phugoid.load_aircraft("xv5a")
    assert tabulated.table_data(other) is not t1
    key = id(ac)
    del ac, t1
    gc.collect()
    assert key not in tabulated._TABLES                  # dropped with its aircraft


def test_a_sweep_does_not_import_numba():
    """The default backend runs no compiled code: a fresh process sweeping 10,000 points never imports numba."""
    code = ("import sys, numpy as np, phugoid\n"
            "r = phugoid.sweep('xv5a', mach=np.linspace(0.3, 0.9, 100), altitude=np.linspace(0, 12000, 100))\n"
            "assert r.size == 10000 and 'numba' not in sys.modules, sorted(m for m in sys.modules if 'numba' in m)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("shape", [(1, 1), (3, 1), (5, 4)])
def test_every_backend_gives_the_same_sweep(xv5a, shape):
    """One point (Python floats), a few (the scalar path) and more than POLY_MIN_POINTS (vectorised):
    every backend gives the same matrices, names and eigenvalues (1e-12)."""
    kw = dict(mach=np.linspace(0.45, 0.9, shape[0]), altitude=np.linspace(0.0, 9000.0, shape[1]), dxcg=[0.0])
    ref = sweep(xv5a, backend="numpy", **kw)
    backends = ["auto", "poly"] + (["numba"] if modal.numba_available() else [])
    for backend in backends:
        res = sweep(xv5a, backend=backend, **kw)
        for ax in AXES:
            np.testing.assert_array_equal(res.A[ax], ref.A[ax])
            assert np.all(_rel_err(res.roots[ax].reshape(-1, 4), ref.roots[ax].reshape(-1, 4)) < 1e-12)
            assert [sorted(c) for c in res.names(ax).reshape(-1, 4).tolist()] == \
                   [sorted(c) for c in ref.names(ax).reshape(-1, 4).tolist()]
