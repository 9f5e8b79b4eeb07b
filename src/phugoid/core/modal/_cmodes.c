/*
 * Eigenvalues and mode codes of a stack of 4x4 state matrices: the compiled loop of
 * phugoid.core.modal.compiled (an optional extension module, built by `pip install` when a C
 * compiler is present, skipped otherwise).
 *
 * Each matrix goes through the algorithm of phugoid/core/modal/poly.py written for one matrix:
 * the characteristic polynomial by principal minors and its rounding bounds, a quadratic factor by
 * the approximate factorisation, fixed-point sweeps and Bairstow steps, the four roots and the
 * rounding and truncation tests of poly.factor_roots (more Bairstow steps if they fail); a matrix
 * that still fails gets ok = 0 and is left to LAPACK by the caller.  The naming rules are those of
 * phugoid.core.modal.naming as written for the numba kernel in fused.py (_modes_kernel_py), with
 * the adjugate eigenvector (_null_vector) where a rule needs one.
 *
 * Two Python entry points: modes4 takes a stack of matrices through the buffer protocol; modes_one
 * names the modes of one matrix, eigenvectors and metrics included (find_modes' fast path).
 */
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

typedef struct { double re, im; } cplx;

static double cabs_(cplx z) { return hypot(z.re, z.im); }
/* |z|^2: for comparisons of magnitudes (monotonic in |z|, no hypot on the hot path) */
static double mag2(cplx z) { return z.re * z.re + z.im * z.im; }
static cplx cmul(cplx a, cplx b) { cplx r = {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; return r; }
static cplx csub(cplx a, cplx b) { cplx r = {a.re - b.re, a.im - b.im}; return r; }
static cplx cadd(cplx a, cplx b) { cplx r = {a.re + b.re, a.im + b.im}; return r; }

#define EPS 2.220446049250313e-16
#define GAMMA (8.0 * EPS)          /* a coefficient's rounding error is below GAMMA x the sum of its |terms| */
#define ACCEPT_RTOL 1e-11           /* poly.ACCEPT_RTOL */
#define CONVERGED_RTOL 1e-13        /* poly._CONVERGED_RTOL */
#define FP_SWEEPS 2
#define FIRST_STEPS 2
#define MAX_STEPS 40
#define STEP_RTOL 1e-9

/* absolute = 0: det(sI - A) = s^4 + c[0] s^3 + c[1] s^2 + c[2] s + c[3] by sums of principal minors
 * (Horn & Johnson sec. 1.2); absolute = 1: c[k] <- the sum of the absolute values of the terms of
 * coefficient k, its rounding bound (the same expansions on |A| with every sign +: each permutation
 * term appears once) */
static void charpoly(const double *A, double *c, int absolute)
{
    double a[16];
    int i;
    const double sg = absolute ? 1.0 : -1.0;     /* the sign of the odd terms */
    for (i = 0; i < 16; i++) a[i] = absolute ? fabs(A[i]) : A[i];
#define X(r, k) a[4 * (r) + (k)]
#define M2(r0, r1, k0, k1) (X(r0, k0) * X(r1, k1) + sg * X(r0, k1) * X(r1, k0))
    const double m01_01 = M2(0, 1, 0, 1), m01_02 = M2(0, 1, 0, 2), m01_03 = M2(0, 1, 0, 3);
    const double m01_12 = M2(0, 1, 1, 2), m01_13 = M2(0, 1, 1, 3), m01_23 = M2(0, 1, 2, 3);
    const double m23_01 = M2(2, 3, 0, 1), m23_02 = M2(2, 3, 0, 2), m23_03 = M2(2, 3, 0, 3);
    const double m23_12 = M2(2, 3, 1, 2), m23_13 = M2(2, 3, 1, 3), m23_23 = M2(2, 3, 2, 3);
    const double p02 = M2(0, 2, 0, 2), p03 = M2(0, 3, 0, 3), p12 = M2(1, 2, 1, 2), p13 = M2(1, 3, 1, 3);
    /* 3x3 principal minors, along their first row */
    const double c012 = X(0, 0) * p12 + sg * X(0, 1) * M2(1, 2, 0, 2) + X(0, 2) * M2(1, 2, 0, 1);
    const double c013 = X(0, 0) * p13 + sg * X(0, 1) * M2(1, 3, 0, 3) + X(0, 3) * M2(1, 3, 0, 1);
    const double c023 = X(0, 0) * m23_23 + sg * X(0, 2) * M2(2, 3, 0, 3) + X(0, 3) * m23_02;
    const double c123 = X(1, 1) * m23_23 + sg * X(1, 2) * M2(2, 3, 1, 3) + X(1, 3) * m23_12;
    const double tr = X(0, 0) + X(1, 1) + X(2, 2) + X(3, 3);
    const double e2 = m01_01 + p02 + p03 + p12 + p13 + m23_23;
    const double e3 = c012 + c013 + c023 + c123;
    /* det: Laplace expansion in the 2x2 minors of rows (0, 1) and (2, 3) */
    const double e4 = m01_01 * m23_23 + sg * m01_02 * m23_13 + m01_03 * m23_12 + m01_12 * m23_03
                      + sg * m01_13 * m23_02 + m01_23 * m23_01;
#undef M2
#undef X
    if (absolute) { c[0] = tr; c[1] = e2; c[2] = e3; c[3] = e4; }
    else { c[0] = -tr; c[1] = e2; c[2] = -e3; c[3] = e4; }
}

/* k Bairstow steps on s^2 + u s + v (poly._bairstow_steps); returns |du| + |dv| of the last */
static double bairstow(const double *c, double *u_, double *v_, int k)
{
    double u = *u_, v = *v_, du = 0.0, dv = 0.0;
    int i;
    for (i = 0; i < k; i++) {
        double b1 = c[0] - u;
        double b0 = c[1] - u * b1 - v;
        double cc = c[2] - u * b0 - v * b1;
        double d = c[3] - v * b0;
        double g = b1 - u;
        double h = b0 - v;
        double det = v * g * g + h * (h - u * g);
        du = (g * d - h * cc) / det;
        dv = ((g * u - h) * d - g * v * cc) / det;
        u = u - du;
        v = v - dv;
    }
    *u_ = u;
    *v_ = v;
    return fabs(du) + fabs(dv);
}

/* the four roots from the factor s^2 + u s + v and its cofactor, and whether to trust them
 * (poly.factor_roots, one matrix) */
static int factor_roots(const double *c, const double *b, double u, double v, cplx *out)
{
    const double a3 = c[0], a2 = c[1], a1 = c[2], a0 = c[3];
    const double p = a3 - u;
    const double q_fwd = a2 - u * p - v;
    const double q_bwd = a0 / v;
    const int fwd = fabs(v) <= fabs(q_fwd);
    const double q = fwd ? q_fwd : q_bwd;
    double adisc[2], s2s[2], g2[4];
    int slot, i;
    for (slot = 0; slot < 2; slot++) {
        const double P = slot == 0 ? u : p, Q = slot == 0 ? v : q;
        const double disc = P * P - 4.0 * Q;
        const double sq = sqrt(fabs(disc));
        const double t = -0.5 * (P + copysign(sq, P));
        adisc[slot] = fabs(disc);
        if (disc >= 0.0) {
            out[2 * slot].re = t;
            out[2 * slot + 1].re = t == 0.0 ? 0.0 : Q / t;
            out[2 * slot].im = 0.0;
            out[2 * slot + 1].im = 0.0;
            s2s[slot] = t * t;
        } else {
            out[2 * slot].re = out[2 * slot + 1].re = -0.5 * P;
            out[2 * slot].im = 0.5 * sq;
            out[2 * slot + 1].im = -0.5 * sq;
            s2s[slot] = Q;
        }
    }
    /* |p'(lambda)|^2 = |f'(lambda)|^2 |g(lambda)|^2, g(lambda) = +-((p - u) lambda + (q - v)) */
    const double dP = p - u, dQ = q - v;
    for (i = 0; i < 4; i++) {
        const double gr = dP * out[i].re + dQ, gi = dP * out[i].im;
        g2[i] = gr * gr + gi * gi;
    }
    const double s2 = fmax(s2s[0], s2s[1]);
    const double s = sqrt(s2);
    double Er = (((4.0 * EPS * s + GAMMA * b[0]) * s + GAMMA * b[1]) * s + GAMMA * b[2]) * s;
    Er += GAMMA * b[3];
    double Et = ((fwd ? 0.0 : fabs(a2 - (v + u * p + q))) * s + fabs(a1 - (u * q + v * p))) * s;
    Et += fabs(a0 - v * q);
    const double dmin = fmin(fmin(g2[0], g2[1]) * adisc[0], fmin(g2[2], g2[3]) * adisc[1]) * s2;
    return (Er * Er <= (ACCEPT_RTOL * ACCEPT_RTOL) * dmin) && (Et * Et <= (CONVERGED_RTOL * CONVERGED_RTOL) * dmin);
}

/* roots of A (16 doubles, row by row) into out[4] by the algorithm of phugoid.core.modal.poly;
 * returns 0 when they cannot be vouched for (the caller asks LAPACK) */
static int eig_one(const double *A, cplx *out)
{
    double c[4], b[4];
    int i;
    charpoly(A, c, 0);
    charpoly(A, b, 1);
    for (i = 0; i < 4; i++) if (!isfinite(c[i]) || !isfinite(b[i])) return 0;
    const double a3 = c[0], a2 = c[1], a1 = c[2], a0 = c[3];
    /* poly.quadratic_factor: the approximate factorisation, fixed-point sweeps, two Bairstow steps */
    double u = (a1 * a2 - a0 * a3) / (a2 * a2);
    double v = a0 / a2;
    for (i = 0; i < FP_SWEEPS; i++) {
        const double p = a3 - u;
        const double q = a2 - v - u * p;
        v = a0 / q;
        u = (a1 - v * p) / q;
    }
    bairstow(c, &u, &v, FIRST_STEPS);
    if (isfinite(u) && isfinite(v) && factor_roots(c, b, u, v, out)) return 1;
    /* poly.refine_factor: carry on until the step is below STEP_RTOL (at most MAX_STEPS in all) */
    double U = u, W = v;
    int done = FIRST_STEPS;
    if (!(isfinite(u) && isfinite(v))) return 0;
    while (done < MAX_STEPS) {
        const int k = done < 8 ? 1 : 4;
        const double step = bairstow(c, &U, &W, k);
        done += k;
        if (step <= STEP_RTOL * (fabs(U) + fabs(W)) || !isfinite(U) || !isfinite(W)) break;
    }
    if (!(isfinite(U) && isfinite(W))) return 0;
    return factor_roots(c, b, U, W, out);
}

static cplx det3(cplx a00, cplx a01, cplx a02, cplx a10, cplx a11, cplx a12, cplx a20, cplx a21, cplx a22)
{
    cplx t0 = cmul(a00, csub(cmul(a11, a22), cmul(a12, a21)));
    cplx t1 = cmul(a01, csub(cmul(a10, a22), cmul(a12, a20)));
    cplx t2 = cmul(a02, csub(cmul(a10, a21), cmul(a11, a20)));
    return cadd(csub(t0, t1), t2);
}

/* vec <- the largest column of adj(A - lam I): a right eigenvector for lam */
static void null_vector(const double *A, cplx lam, cplx *vec)
{
    cplx M[16], cand[4];
    int rows[3], cols[3], i, j, r, cc, n;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) { M[4 * i + j].re = A[4 * i + j]; M[4 * i + j].im = 0.0; }
    for (i = 0; i < 4; i++) M[5 * i] = csub(M[5 * i], lam);
    double best = -1.0;
    for (j = 0; j < 4; j++) {
        n = 0;
        for (r = 0; r < 4; r++) if (r != j) rows[n++] = r;
        double norm = 0.0;
        for (i = 0; i < 4; i++) {
            n = 0;
            for (cc = 0; cc < 4; cc++) if (cc != i) cols[n++] = cc;
#define E(a, b) M[4 * rows[a] + cols[b]]
            cplx d = det3(E(0, 0), E(0, 1), E(0, 2), E(1, 0), E(1, 1), E(1, 2), E(2, 0), E(2, 1), E(2, 2));
#undef E
            if ((i + j) % 2 == 1) { d.re = -d.re; d.im = -d.im; }
            cand[i] = d;
            norm += d.re * d.re + d.im * d.im;
        }
        if (norm > best) {
            best = norm;
            for (i = 0; i < 4; i++) vec[i] = cand[i];
        }
    }
}

/* |u| and |w| (to a common factor) of the right eigenvector for the complex root z of a
 * longitudinal matrix whose last row is theta_dot = q (0 0 1 0): with theta = 1, q = z and rows 0 and
 * 1 of (A - z I) v = 0 a 2 x 2 system for (u, w), solved by Cramer's rule (the common determinant
 * left out: only |u| : |w| is used).  Returns 0 (the caller takes the adjugate) for another last row
 * or a 2 x 2 system too near singular to trust. */
static int uw_ratio(const double *A, cplx z, double *au, double *aw)
{
    if (A[12] != 0.0 || A[13] != 0.0 || A[14] != 1.0 || A[15] != 0.0) return 0;
    const cplx m00 = {A[0] - z.re, -z.im}, m01 = {A[1], 0.0}, m10 = {A[4], 0.0}, m11 = {A[5] - z.re, -z.im};
    const cplx r0 = {-(A[2] * z.re + A[3]), -A[2] * z.im}, r1 = {-(A[6] * z.re + A[7]), -A[6] * z.im};
    const cplx det = csub(cmul(m00, m11), cmul(m01, m10));
    const double size = cabs_(m00) * cabs_(m11) + cabs_(m01) * cabs_(m10);
    if (!(cabs_(det) > 1e-8 * size)) return 0;
    *au = cabs_(csub(cmul(r0, m11), cmul(m01, r1)));
    *aw = cabs_(csub(cmul(m00, r1), cmul(r0, m10)));
    return isfinite(*au) && isfinite(*aw);
}

/*
 * A: N x 16 doubles; V: N airspeeds [m/s]; axis 0 longitudinal, 1 lateral;
 * lam: N x 4 complex as 8 doubles (re, im) per matrix; codes: N x 4 int8; ok: N uint8.
 */
static void phugoid_modes4(const double *A, const double *V, int64_t N, int axis, double *lam, int8_t *codes,
                    uint8_t *ok)
{
    int64_t k;
    cplx row[4], vec[4], vec2[4];
    int i;
    for (k = 0; k < N; k++) {
        const double *Ak = A + 16 * k;
        int8_t *ck = codes + 4 * k;
        ok[k] = (uint8_t)eig_one(Ak, row);
        if (!ok[k]) continue;
        double scale2 = 1.0;
        for (i = 0; i < 4; i++) {
            lam[8 * k + 2 * i] = row[i].re;
            lam[8 * k + 2 * i + 1] = row[i].im;
            double m = mag2(row[i]);
            if (m > scale2) scale2 = m;
        }
        double tol = 1e-9 * sqrt(scale2);
        int npair = 0, iu0 = -1, iu1 = -1;
        for (i = 0; i < 4; i++) {
            if (fabs(row[i].im) > tol && row[i].im > 0) {
                npair += 1;
                if (iu0 < 0) iu0 = i; else iu1 = i;
            }
        }
        if (axis == 0) {
            if (npair == 2) {
                double hi = fmax(mag2(row[iu0]), mag2(row[iu1]));
                for (i = 0; i < 4; i++) ck[i] = mag2(row[i]) >= hi ? 0 : 1;
            } else if (npair == 0) {
                for (i = 0; i < 4; i++) ck[i] = 4;
            } else {
                cplx z = row[iu0];
                int is_ph;
                double au, aw, v0 = V[k];
                if (!uw_ratio(Ak, z, &au, &aw)) {
                    null_vector(Ak, z, vec);
                    au = cabs_(vec[0]);
                    aw = cabs_(vec[1]);
                }
                if (isfinite(v0) && v0 > 0) {
                    is_ph = aw > 0 ? (au > aw) : 1;
                } else {
                    is_ph = 1;
                    for (i = 0; i < 4; i++)
                        if (fabs(row[i].im) <= tol && !(cabs_(row[i]) > cabs_(z))) is_ph = 0;
                }
                for (i = 0; i < 4; i++) {
                    if (fabs(row[i].im) > tol) ck[i] = is_ph ? 1 : 0;
                    else ck[i] = is_ph ? 3 : 2;
                }
            }
        } else {
            if (npair <= 1) {
                double hi = -1.0, lo = INFINITY;
                int ihi = -1, ilo = -1, nreal = 0;
                for (i = 0; i < 4; i++) {
                    if (fabs(row[i].im) <= tol) {
                        nreal += 1;
                        double m = mag2(row[i]);
                        if (m > hi) { hi = m; ihi = i; }
                        if (m <= lo) { lo = m; ilo = i; }
                    }
                }
                for (i = 0; i < 4; i++) {
                    if (fabs(row[i].im) > tol) ck[i] = 6;
                    else if (i == ihi) ck[i] = 7;
                    else if (i == ilo && nreal >= 2) ck[i] = 8;
                    else ck[i] = npair == 1 ? 11 : 10;
                }
            } else {
                double v0 = V[k];
                null_vector(Ak, row[iu0], vec);
                null_vector(Ak, row[iu1], vec2);
                double c0 = (cabs_(vec[0]) / v0) / fmax(fmax(cabs_(vec[1]), cabs_(vec[2])), 1e-300);
                double c1 = (cabs_(vec2[0]) / v0) / fmax(fmax(cabs_(vec2[1]), cabs_(vec2[2])), 1e-300);
                cplx dr = c0 >= c1 ? row[iu0] : row[iu1];
                for (i = 0; i < 4; i++) {
                    cplx z = row[i];
                    if (fabs(z.im) <= tol) ck[i] = 11;
                    else if (z.re == dr.re && (z.im == dr.im || z.im == -dr.im)) ck[i] = 6;
                    else ck[i] = 9;
                }
            }
        }
    }
}

/* modes4(A, V, axis, lam, codes, ok): the buffers as phugoid_modes4 takes them (C-contiguous float64
 * A (N, 4, 4), V (N,), complex128 lam (N, 4), int8 codes (N, 4), bool ok (N,)); sizes checked */
static PyObject *py_modes4(PyObject *self, PyObject *args)
{
    Py_buffer A, V, lam, codes, ok;
    int axis;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*y*iw*w*w*", &A, &V, &axis, &lam, &codes, &ok)) return NULL;
    Py_ssize_t N = V.len / (Py_ssize_t)sizeof(double);
    PyObject *ret = NULL;
    if (A.len != 16 * N * (Py_ssize_t)sizeof(double) || lam.len != 8 * N * (Py_ssize_t)sizeof(double)
        || codes.len != 4 * N || ok.len != N) {
        PyErr_SetString(PyExc_ValueError, "modes4: buffer sizes do not match N matrices");
    } else {
        Py_BEGIN_ALLOW_THREADS
        phugoid_modes4((const double *)A.buf, (const double *)V.buf, (int64_t)N, axis, (double *)lam.buf,
                       (int8_t *)codes.buf, (uint8_t *)ok.buf);
        Py_END_ALLOW_THREADS
        ret = Py_None;
        Py_INCREF(ret);
    }
    PyBuffer_Release(&A);
    PyBuffer_Release(&V);
    PyBuffer_Release(&lam);
    PyBuffer_Release(&codes);
    PyBuffer_Release(&ok);
    return ret;
}

/* ---- one matrix's named modes (phugoid.linear.modes.find_modes, the usual patterns) ---- */

/* a Python float, or None where x is not finite (Mode's convention) */
static PyObject *num_or_none(double x)
{
    if (isfinite(x)) return PyFloat_FromDouble(x);
    Py_RETURN_NONE;
}

/* z / w by Smith's algorithm (as CPython's complex division) */
static cplx cdiv(cplx z, cplx w)
{
    cplx r;
    if (fabs(w.re) >= fabs(w.im)) {
        const double t = w.im / w.re, d = w.re + w.im * t;
        r.re = (z.re + z.im * t) / d;
        r.im = (z.im - z.re * t) / d;
    } else {
        const double t = w.re / w.im, d = w.re * t + w.im;
        r.re = (z.re * t + z.im) / d;
        r.im = (z.im * t - z.re) / d;
    }
    return r;
}

/* the fields of phugoid.linear.mode_table._mode for the mode of root lam (a pair when osc: lam has the
 * positive imaginary part) with the eigenvector of A for lam scaled on its reference component
 * (ref0, else ref1, else the largest: the first above 1e-12 x the largest magnitude), as the tuple
 * (name, eigenvalues, wn, zeta, wd, period, t_half, t_double, cycles_to_half, tau, eigenvector) */
static PyObject *mode_fields(const double *A, cplx lam, int osc, int ref0, int ref1, PyObject *name)
{
    cplx vec[4];
    int i, ref = -1, big = 0;
    double mags[4], top = -1.0;
    null_vector(A, lam, vec);
    for (i = 0; i < 4; i++) {
        mags[i] = cabs_(vec[i]);
        if (mags[i] > top) { top = mags[i]; big = i; }
    }
    const double thresh = 1e-12 * top;
    if (mags[ref0] > thresh) ref = ref0;
    else if (mags[ref1] > thresh) ref = ref1;
    else ref = big;
    const cplx p = vec[ref];
    if (!(mags[ref] > 0.0) || !isfinite(top)) return NULL;   /* no eigenvector: the caller falls back */
    /* phugoid.core.eigen.scalar_metrics */
    const double s = lam.re, wd = fabs(lam.im), w = hypot(lam.re, lam.im);
    const double nan = NAN;
    const double period = wd > 0 ? 2.0 * M_PI / wd : nan;
    const double t_half = s < 0 ? M_LN2 / -s : nan;
    const double t_double = s > 0 ? M_LN2 / s : nan;
    const double zeta = w > 0 ? -s / w : nan;
    const double tau = (lam.im == 0.0 && s != 0.0) ? -1.0 / s : nan;
    PyObject *v = PyTuple_New(4);
    if (v == NULL) return NULL;
    for (i = 0; i < 4; i++) {
        const cplx one = {1.0, 0.0}, x = i == ref ? one : cdiv(vec[i], p);
        PyObject *c = PyComplex_FromDoubles(x.re, x.im);
        if (c == NULL) { Py_DECREF(v); return NULL; }
        PyTuple_SET_ITEM(v, i, c);
    }
    PyObject *lams = osc ? Py_BuildValue("(DD)", (Py_complex *)&lam, &(Py_complex){lam.re, -lam.im})
                         : Py_BuildValue("(D)", (Py_complex *)&lam);
    if (lams == NULL) { Py_DECREF(v); return NULL; }
    if (osc)
        return Py_BuildValue("(ONNNdNNNNON)", name, lams, num_or_none(w), num_or_none(zeta), wd, num_or_none(period),
                             num_or_none(t_half), num_or_none(t_double), num_or_none(t_half / period), Py_None, v);
    return Py_BuildValue("(ONOOOONNONN)", name, lams, Py_None, Py_None, Py_None, Py_None, num_or_none(t_half),
                         num_or_none(t_double), Py_None, num_or_none(tau), v);
}

static PyObject *S_SP, *S_PH, *S_DR, *S_ROLL, *S_SPIRAL;

/* modes_one(A, axis, neutral_tol, oscillatory_tol): the named modes of one 4x4 state matrix in the
 * usual patterns, or None for the caller's general path.
 * axis 0: states (u, alpha or w, q, theta) with two complex pairs: the short period (the faster;
 * reference alpha/w, then q) and the phugoid (u, then theta).  axis 1: states (beta or v, p, r, phi)
 * with one pair and two real roots: dutch roll (beta/v, then r), roll (the faster real root; p,
 * then phi), spiral (phi, then r).  None as well when the roots cannot be vouched for (eig_one),
 * a root is within neutral_tol x max(1, |lambda|max) of zero, or two candidates tie.
 * Returns (eigenvalues, modes): the roots in the modes' order, and one tuple of
 * mode_fields per mode. */
static PyObject *py_modes_one(PyObject *self, PyObject *args)
{
    Py_buffer Ab;
    int axis, i;
    double neutral_tol, osc_tol;
    cplx row[4];
    (void)self;
    if (!PyArg_ParseTuple(args, "y*idd", &Ab, &axis, &neutral_tol, &osc_tol)) return NULL;
    double A[16];
    int ok = Ab.len == 16 * (Py_ssize_t)sizeof(double);
    if (ok) memcpy(A, Ab.buf, sizeof A);
    PyBuffer_Release(&Ab);
    if (!ok || !eig_one(A, row)) Py_RETURN_NONE;
    double scale = 1.0, small = INFINITY;
    for (i = 0; i < 4; i++) {
        const double m = cabs_(row[i]);
        if (m > scale) scale = m;
        if (m < small) small = m;
    }
    if (!(small >= neutral_tol * scale)) Py_RETURN_NONE;
    const double tol = osc_tol * scale;
    int up[2], re_[2], nup = 0, nre = 0, ndown = 0;
    for (i = 0; i < 4; i++) {
        if (fabs(row[i].im) > tol) {
            if (row[i].im > 0) { if (nup < 2) up[nup] = i; nup++; }
            else ndown++;
        } else {
            if (nre < 2) re_[nre] = i;
            nre++;
        }
    }
    PyObject *m0 = NULL, *m1 = NULL, *m2 = NULL, *out = NULL;
    if (axis == 0 && nup == 2 && ndown == 2) {
        cplx a = row[up[0]], b = row[up[1]];
        const double ma = cabs_(a), mb = cabs_(b);
        if (ma == mb) Py_RETURN_NONE;
        if (mb > ma) { cplx t = a; a = b; b = t; }
        m0 = mode_fields(A, a, 1, 1, 2, S_SP);
        m1 = m0 ? mode_fields(A, b, 1, 0, 3, S_PH) : NULL;
        if (m0 && m1)
            out = Py_BuildValue("((DDDD)(OO))", (Py_complex *)&a, &(Py_complex){a.re, -a.im}, (Py_complex *)&b,
                                &(Py_complex){b.re, -b.im}, m0, m1);
    } else if (axis == 1 && nup == 1 && ndown == 1 && nre == 2) {
        cplx d = row[up[0]], r = {row[re_[0]].re, 0.0}, sp = {row[re_[1]].re, 0.0};
        if (fabs(r.re) == fabs(sp.re)) Py_RETURN_NONE;
        if (fabs(sp.re) > fabs(r.re)) { cplx t = r; r = sp; sp = t; }
        m0 = mode_fields(A, d, 1, 0, 2, S_DR);
        m1 = m0 ? mode_fields(A, r, 0, 1, 3, S_ROLL) : NULL;
        m2 = m1 ? mode_fields(A, sp, 0, 3, 2, S_SPIRAL) : NULL;
        if (m0 && m1 && m2)
            out = Py_BuildValue("((DDDD)(OOO))", (Py_complex *)&d, &(Py_complex){d.re, -d.im}, (Py_complex *)&r,
                                (Py_complex *)&sp, m0, m1, m2);
    } else {
        Py_RETURN_NONE;
    }
    Py_XDECREF(m0);
    Py_XDECREF(m1);
    Py_XDECREF(m2);
    if (out == NULL && !PyErr_Occurred()) Py_RETURN_NONE;
    return out;
}

static PyMethodDef cmodes_methods[] = {
    {"modes4", py_modes4, METH_VARARGS, "modes4(A, V, axis, lam, codes, ok): eigenvalues and mode codes in place"},
    {"modes_one", py_modes_one, METH_VARARGS,
     "modes_one(A, axis, neutral_tol, oscillatory_tol): (eigenvalues, mode fields) of one 4x4 matrix, or None"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef cmodes_module = {PyModuleDef_HEAD_INIT, "_cmodes",
                                           "compiled 4x4 mode kernel (phugoid.core.modal.compiled)", -1,
                                           cmodes_methods};

PyMODINIT_FUNC PyInit__cmodes(void)
{
    S_SP = PyUnicode_InternFromString("short_period");
    S_PH = PyUnicode_InternFromString("phugoid");
    S_DR = PyUnicode_InternFromString("dutch_roll");
    S_ROLL = PyUnicode_InternFromString("roll");
    S_SPIRAL = PyUnicode_InternFromString("spiral");
    if (!S_SP || !S_PH || !S_DR || !S_ROLL || !S_SPIRAL) return NULL;
    return PyModule_Create(&cmodes_module);
}
