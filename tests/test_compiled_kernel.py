"""The compiled 4x4 mode kernel (phugoid.core.modal.compiled, _cmodes.c) against LAPACK and the numpy path.

The kernel is the algorithm of phugoid.core.modal.poly written for one matrix, so its eigenvalues
must equal LAPACK's (numpy.linalg.eigvals) to the same tolerance the poly path is held to
(1e-13 of the largest root, tests/test_speed_sweep.py) and its mode codes must equal the poly
path's, root for root.  The development install builds it (a C compiler is on every machine the
project supports, CI included), so a missing build is a failure here where a compiler is present;
without one (or with PHUGOID_NO_COMPILED set) the tests of the kernel itself are skipped.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import phugoid
from phugoid.core.modal import compiled, fused
from phugoid.core.modal.naming import APERIODIC

TOL = 1e-13
needs_kernel = pytest.mark.skipif(not compiled.available(), reason="the C kernel is not built (see test_kernel_is_built)")


def _sorted(lam, codes):
    order = np.argsort(lam, axis=1)          # complex: by real part, then imaginary part
    return np.take_along_axis(lam, order, 1), np.take_along_axis(codes, order, 1)


def _check(A, V, axis, tol=TOL):
    lam_c, codes_c = fused.modes4(A, V, axis=axis, backend="compiled")
    lam_p, codes_p = fused.modes4(A, V, axis=axis, backend="poly")
    ref = np.sort_complex(np.linalg.eigvals(A))
    scale = np.abs(ref).max(axis=1)
    err = np.abs(np.sort_complex(lam_c) - ref).max(axis=1) / np.where(scale > 0, scale, 1.0)
    assert err.max() < tol, f"largest eigenvalue difference to LAPACK {err.max():.2e} (tolerance {tol:g})"
    lc, cc = _sorted(lam_c, codes_c)
    lp, cp = _sorted(lam_p, codes_p)
    np.testing.assert_array_equal(cc, cp)
    return lam_c, codes_c


def test_kernel_is_built():
    if os.environ.get("PHUGOID_NO_COMPILED", "") not in ("", "0"):
        pytest.skip("PHUGOID_NO_COMPILED is set: the numpy paths are under test")
    if not compiled.available() and not any(shutil.which(cc) for cc in ("cc", "gcc", "clang")):
        pytest.skip("no C compiler on this machine: the kernel could not be built (the numpy paths run)")
    assert compiled.available(), ("the C kernel phugoid.core.modal._cmodes is not built although a C compiler "
                                  "is present: reinstall with `pip install -e .`")


@needs_kernel
@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_xv5a_grid_against_lapack_and_poly(axis):
    res = phugoid.sweep("xv5a", mach=np.linspace(0.3, 0.9, 30), altitude=np.linspace(0.0, 12000.0, 20),
                        axes=(axis,), backend="poly")
    A = np.ascontiguousarray(res.A[axis].reshape(-1, 4, 4))
    V = np.ascontiguousarray(res.V.reshape(-1))
    _check(A, V, axis)


@needs_kernel
@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_b747_grid_against_lapack_and_poly(axis):
    res = phugoid.sweep("boeing747", mach=np.linspace(0.2, 0.9, 25), altitude=np.linspace(0.0, 12000.0, 20),
                        axes=(axis,), method="hold", condition="cruise_high", backend="poly")
    _check(np.ascontiguousarray(res.A[axis].reshape(-1, 4, 4)), np.ascontiguousarray(res.V.reshape(-1)), axis)


@needs_kernel
@pytest.mark.parametrize("axis", ["longitudinal", "lateral"])
def test_random_matrices(axis):
    rng = np.random.default_rng(7)
    A = rng.normal(size=(3000, 4, 4))
    lam, codes = _check(A, np.full(3000, 80.0), axis, tol=1e-12)
    _, _, ok = compiled.modes_compiled(A, np.full(3000, 80.0), axis)
    assert 0.9 < ok.mean() < 1.0, "most random matrices by the kernel, a few (clustered roots) by LAPACK"


@needs_kernel
def test_random_longitudinal_layout_one_pair():
    """Matrices with theta_dot = q (the longitudinal layout) and one complex pair: the kernel's 2 x 2 solve
    for |u| : |w| of the pair's eigenvector names the pair as the adjugate route of the poly path does."""
    rng = np.random.default_rng(11)
    A = rng.normal(size=(4000, 4, 4))
    A[:, 3] = (0.0, 0.0, 1.0, 0.0)
    lam = np.linalg.eigvals(A)
    one_pair = (np.abs(lam.imag) > 1e-6).sum(axis=1) == 2
    assert one_pair.sum() > 500
    _check(np.ascontiguousarray(A[one_pair]), np.full(int(one_pair.sum()), 60.0), "longitudinal", tol=1e-12)


@needs_kernel
def test_repeated_defective_and_non_finite_matrices():
    A = np.array([np.diag([-1.0, -1.0, -2.0, -2.0]),
                  [[-1.0, 1.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, -3.0, 0.0], [0.0, 0.0, 0.0, -4.0]],
                  np.full((4, 4), np.nan)])
    V = np.full(3, 50.0)
    _, _, ok = compiled.modes_compiled(A, V, "longitudinal")
    assert not ok.any(), "double roots and non-finite matrices are not vouched for by the kernel"
    lam, codes = fused.modes4(A, V, axis="longitudinal", backend="compiled")
    np.testing.assert_allclose(np.sort_complex(lam[0]), [-2, -2, -1, -1], atol=1e-12)
    np.testing.assert_allclose(np.sort_complex(lam[1]), [-4, -3, -1, -1], atol=1e-7)   # defective: LAPACK's
    assert np.isnan(lam[2]).all() and (codes[2] == APERIODIC).all()


def test_auto_sweep_runs_the_kernel_and_equals_the_numpy_path():
    kw = dict(mach=np.linspace(0.3, 0.9, 12), altitude=np.linspace(0.0, 12000.0, 9))
    auto = phugoid.sweep("xv5a", **kw)
    poly = phugoid.sweep("xv5a", backend="poly", **kw)
    for ax in auto.axes:
        np.testing.assert_array_equal(auto.A[ax], poly.A[ax])
        a = np.sort_complex(auto.roots[ax].reshape(-1, 4))
        p = np.sort_complex(poly.roots[ax].reshape(-1, 4))
        assert np.abs(a - p).max() / np.abs(p).max() < TOL
        la, ca = _sorted(auto.roots[ax].reshape(-1, 4), auto.codes[ax].reshape(-1, 4))
        lp, cp = _sorted(poly.roots[ax].reshape(-1, 4), poly.codes[ax].reshape(-1, 4))
        np.testing.assert_array_equal(ca, cp)


def test_switch_off_with_environment_variable():
    code = ("import numpy as np, phugoid; from phugoid.core.modal import compiled; "
            "r = phugoid.sweep('xv5a', mach=np.array([0.5, 0.7]), altitude=np.array([0.0, 3000.0])); "
            "print(compiled.available(), r.size)")
    env = dict(os.environ, PHUGOID_NO_COMPILED="1")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "4"]


def test_unknown_backend_names_the_choices():
    with pytest.raises(phugoid.PhugoidError, match="compiled"):
        fused.modes4(np.zeros((1, 4, 4)), [50.0], axis="longitudinal", backend="fortran")
