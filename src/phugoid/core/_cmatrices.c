/*
 * One flight condition's stability-axis state matrices: the compiled builder of
 * phugoid.linear.single (an optional extension module, built by `pip install` when a C compiler is
 * present, skipped otherwise).
 *
 * The formulas are those of phugoid.core.derivatives (_lon, _lat: nondimensional to absolute
 * dimensional derivatives, Roskam Part I Tables 5.1 and 5.3) and phugoid.core.linear (_lon_rows
 * without u-dot derivatives, _lat_rows: the mass matrix eliminated in closed form, Etkin & Reid eqs.
 * 4.9,18 and 4.9,19), in the same order of operations, followed by the diagonal change of
 * coordinates of phugoid.linear.single.scale_state.  The input is the condition's numbers packed by
 * phugoid.linear.single._pack (the layouts below); the output A (n x n) and B (n x m), row by row,
 * into one buffer.  A zero pivot, a non-finite entry or a state matrix whose 2-norm exceeds
 * MAX_ENTRY returns 0: the caller's general path then builds the model or reports the error.
 */
#include <Python.h>
#include <math.h>
#include <string.h>

#define MAX_ENTRY 1e150   /* phugoid.linear.single.MAX_ENTRY */

/* packed layouts (doubles); m controls follow the fixed part:
 *   longitudinal, nondimensional (p[0] = 0): qbar, V, mass, Iy, theta0, g, CL1, CD1, CTx1, Cm1, CmT1,
 *     CD_u, CTx_u, CD_alpha, CD_alphadot, CD_q, CL_u, CL_alpha, CL_q, CL_alphadot, Cm_u, CmT_u,
 *     Cm_alpha, CmT_alpha, Cm_q, Cm_alphadot; per control CL_s, CD_s, Cm_s, CTx_s
 *   longitudinal, dimensional (p[0] = 1): the same first six, five unused, Xu, Xw, Xq, Xw_dot, Zu, Zw,
 *     Zq, Zw_dot, Mu, Mw, Mq, Mw_dot, three unused; per control X_s, Z_s, M_s (the fourth unused)
 *   lateral, nondimensional (p[0] = 0): qbar, V, mass, Ix, Iz, Ixz, theta0, g, CY_beta, CY_p, CY_r,
 *     Cl_beta, Cl_p, Cl_r, Cn_beta, Cn_p, Cn_r; per control CY_s, Cl_s, Cn_s
 *   lateral, dimensional (p[0] = 1): the same first eight, Yv, Yp, Yr, Lv, Lp, Lr, Nv, Np, Nr; per
 *     control Y_s, L_s, N_s */
#define LON_FIXED 27
#define LON_PER 4
#define LAT_FIXED 18
#define LAT_PER 3

/* the 2-norm of x[0..n) without overflow (math.hypot) */
static double norm2(const double *x, int n)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++) s = hypot(s, x[i]);
    return s;
}

static int all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; i++) if (!isfinite(x[i])) return 0;
    return 1;
}

/* T A T^-1, T B for T = diag(1, .., t, .., 1), t at state k (phugoid.linear.single.scale_state) */
static void scale_state(double *A, double *B, int n, int m, int k, double t)
{
    const double ti = 1.0 / t;
    int j;
    for (j = 0; j < n; j++) A[k * n + j] *= t;
    for (j = 0; j < n; j++) A[j * n + k] *= ti;
    for (j = k * m; j < (k + 1) * m; j++) B[j] *= t;
}

/* out: A (16) then B (4 m); returns 1 on success */
static int lon(const double *p, int m, double S, double c, int napolitano, double *out)
{
    const double qbar = p[1], V = p[2], mass = p[3], Iy = p[4], th = p[5], g = p[6];
    double Xu, Xw, Xq, Xwd, Zu, Zw, Zq, Zwd, Mu, Mw, Mq, Mwd;
    const double *ctrl = p + LON_FIXED;
    double *A = out, *B = out + 16;
    int s;
    if (V == 0.0 || mass == 0.0 || Iy == 0.0) return 0;
    const double qS = qbar * S, qSc = qS * c, V2 = 2 * V;
    if (p[0] == 0.0) {
        const double CL1 = p[7], CD1 = p[8], CTx1 = p[9], Cm1 = p[10], CmT1 = p[11];
        const double *d = p + 12;   /* CD_u CTx_u CD_alpha CD_alphadot CD_q CL_u CL_alpha CL_q CL_alphadot
                                       Cm_u CmT_u Cm_alpha CmT_alpha Cm_q Cm_alphadot */
        Xu = (-qS * (d[0] + 2 * CD1) + qS * (d[1] + 2 * CTx1)) / V;
        Xw = -qS * (d[2] - CL1) / V;
        Xq = -qSc * d[4] / V2;
        Xwd = -qSc * d[3] / (V2 * V) + 0.0;
        Zu = -qS * (d[5] + 2 * CL1) / V;
        Zw = -qS * (d[6] + CD1) / V;
        Zq = -qSc * d[7] / V2;
        Zwd = -qSc * d[8] / (V2 * V);
        Mu = qSc * (d[9] + 2 * Cm1 + d[10] + 2 * CmT1) / V;
        Mw = qSc * (d[11] + d[12]) / V;
        Mq = qSc * c * d[13] / V2;
        Mwd = qSc * c * d[14] / (V2 * V);
    } else {
        const double *d = p + 12;
        Xu = d[0]; Xw = d[1]; Xq = d[2]; Xwd = d[3];
        Zu = d[4]; Zw = d[5]; Zq = d[6]; Zwd = d[7];
        Mu = d[8]; Mw = d[9]; Mq = d[10]; Mwd = d[11];
    }
    const double den = mass - Zwd;
    if (den == 0.0) return 0;
    const double mg = mass * g, cth = cos(th), sth = sin(th);
    const double w0 = Zu / den, w1 = Zw / den, w2 = (Zq + mass * V) / den, w3 = -mg * sth / den;
    A[0] = (Xu + Xwd * w0) / mass;
    A[1] = (Xw + Xwd * w1) / mass;
    A[2] = (Xq - mass * 0.0 + Xwd * w2) / mass;
    A[3] = (-mg * cth + Xwd * w3) / mass;
    A[4] = w0; A[5] = w1; A[6] = w2; A[7] = w3;
    A[8] = (Mu + Mwd * w0) / Iy;
    A[9] = (Mw + Mwd * w1) / Iy;
    A[10] = (Mq + Mwd * w2) / Iy;
    A[11] = (0.0 + Mwd * w3) / Iy;
    A[12] = 0.0; A[13] = 0.0; A[14] = 1.0; A[15] = 0.0;
    for (s = 0; s < m; s++) {
        const double *k = ctrl + LON_PER * s;
        double X, Z, M;
        if (p[0] == 0.0) {      /* CL_s CD_s Cm_s CTx_s */
            X = qS * (-k[1] + k[3]);
            Z = -qS * k[0];
            M = qSc * k[2];
        } else {
            X = k[0]; Z = k[1]; M = k[2];
        }
        const double x = Z / den;
        B[s] = (X + Xwd * x) / mass;
        B[m + s] = x;
        B[2 * m + s] = (M + Mwd * x) / Iy;
        B[3 * m + s] = 0.0;
    }
    if (!(norm2(A, 16) <= MAX_ENTRY)) return 0;
    if (napolitano) scale_state(A, B, 4, m, 1, 1 / V);
    return all_finite(out, 16 + 4 * m);
}

/* out: A (n n) then B (n m), n = 4 (v, p, r, phi) or 5 (psi too); beta: v scaled to beta = v/V */
static int lat(const double *p, int m, double S, double b, int n, int beta, double *out)
{
    const double qbar = p[1], V = p[2], mass = p[3], Ix = p[4], Iz = p[5], Ixz = p[6], th = p[7], g = p[8];
    double A5[25], B5[5 * 8];
    double Yv, Yp, Yr, Lv, Lp, Lr, Nv, Np, Nr;
    const double *ctrl = p + LAT_FIXED;
    int s, i, j;
    if (m > 8 || V == 0.0 || mass == 0.0) return 0;
    const double D = Ix * Iz - Ixz * Ixz, cth = cos(th), tth = tan(th);
    if (D == 0.0 || cth == 0.0) return 0;
    const double qS = qbar * S, qSb = qS * b, V2 = 2 * V, qSbb = qSb * b;
    const double *d = p + 9;
    if (p[0] == 0.0) {          /* CY_beta CY_p CY_r Cl_beta Cl_p Cl_r Cn_beta Cn_p Cn_r */
        Yv = qS * d[0] / V; Yp = qSb * d[1] / V2; Yr = qSb * d[2] / V2;
        Lv = qSb * d[3] / V; Lp = qSbb * d[4] / V2; Lr = qSbb * d[5] / V2;
        Nv = qSb * d[6] / V; Np = qSbb * d[7] / V2; Nr = qSbb * d[8] / V2;
    } else {
        Yv = d[0]; Yp = d[1]; Yr = d[2]; Lv = d[3]; Lp = d[4]; Lr = d[5]; Nv = d[6]; Np = d[7]; Nr = d[8];
    }
    const double a[25] = {
        Yv / mass, (Yp + mass * 0.0) / mass, (Yr - mass * V) / mass, mass * g * cth / mass, 0.0,
        (Iz * Lv + Ixz * Nv) / D, (Iz * Lp + Ixz * Np) / D, (Iz * Lr + Ixz * Nr) / D, 0.0, 0.0,
        (Ixz * Lv + Ix * Nv) / D, (Ixz * Lp + Ix * Np) / D, (Ixz * Lr + Ix * Nr) / D, 0.0, 0.0,
        0.0, 1.0, tth, 0.0, 0.0,
        0.0, 0.0, 1.0 / cth, 0.0, 0.0};
    memcpy(A5, a, sizeof a);
    for (s = 0; s < m; s++) {
        const double *k = ctrl + LAT_PER * s;
        double Y, L, N;
        if (p[0] == 0.0) { Y = qS * k[0]; L = qSb * k[1]; N = qSb * k[2]; }
        else { Y = k[0]; L = k[1]; N = k[2]; }
        B5[s] = Y / mass;
        B5[m + s] = (Iz * L + Ixz * N) / D;
        B5[2 * m + s] = (Ixz * L + Ix * N) / D;
        B5[3 * m + s] = 0.0;
        B5[4 * m + s] = 0.0;
    }
    if (!(norm2(A5, 25) <= MAX_ENTRY)) return 0;
    double *A = out, *B = out + n * n;
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) A[n * i + j] = A5[5 * i + j];
    for (i = 0; i < n * m; i++) B[i] = B5[i];
    if (beta) scale_state(A, B, n, m, 0, 1 / V);
    return all_finite(out, n * n + n * m);
}

/* lon(packed, m, S, c, napolitano, out) -> bool */
static PyObject *py_lon(PyObject *self, PyObject *args)
{
    Py_buffer P, O;
    int m, nap, ok = 0;
    double S, c;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*iddpw*", &P, &m, &S, &c, &nap, &O)) return NULL;
    if (m >= 0 && P.len == (Py_ssize_t)sizeof(double) * (LON_FIXED + LON_PER * m)
        && O.len == (Py_ssize_t)sizeof(double) * (16 + 4 * m))
        ok = lon((const double *)P.buf, m, S, c, nap, (double *)O.buf);
    PyBuffer_Release(&P);
    PyBuffer_Release(&O);
    return PyBool_FromLong(ok);
}

/* lat(packed, m, S, b, n, beta, out) -> bool */
static PyObject *py_lat(PyObject *self, PyObject *args)
{
    Py_buffer P, O;
    int m, n, beta, ok = 0;
    double S, b;
    (void)self;
    if (!PyArg_ParseTuple(args, "y*iddipw*", &P, &m, &S, &b, &n, &beta, &O)) return NULL;
    if (m >= 0 && (n == 4 || n == 5) && P.len == (Py_ssize_t)sizeof(double) * (LAT_FIXED + LAT_PER * m)
        && O.len == (Py_ssize_t)sizeof(double) * (n * n + n * m))
        ok = lat((const double *)P.buf, m, S, b, n, beta, (double *)O.buf);
    PyBuffer_Release(&P);
    PyBuffer_Release(&O);
    return PyBool_FromLong(ok);
}

static PyMethodDef cmatrices_methods[] = {
    {"lon", py_lon, METH_VARARGS, "lon(packed, m, S, c, napolitano, out): the longitudinal A and B into out"},
    {"lat", py_lat, METH_VARARGS, "lat(packed, m, S, b, n, beta, out): the lateral A and B into out"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef cmatrices_module = {PyModuleDef_HEAD_INIT, "_cmatrices",
                                              "compiled one-condition state matrices (phugoid.linear.single)", -1,
                                              cmatrices_methods};

PyMODINIT_FUNC PyInit__cmatrices(void) { return PyModule_Create(&cmatrices_module); }
