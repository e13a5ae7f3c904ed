/*
 * ref_avg.c - test-side reference of the averaged motion (long double).
 */
#include "ref_avg.h"

#include <math.h>

static const long double PI_L = 3.141592653589793238462643383279502884L;

long double ref_kepler_E(long double M, long double e)
{
    long double E = (e < 0.8L) ? M : (M >= 0 ? PI_L : -PI_L);
    int i;
    for (i = 0; i < 200; i++) {
        long double d = (E - e * sinl(E) - M) / (1.0L - e * cosl(E));
        E -= d;
        if (fabsl(d) < 1e-19L) {
            break;
        }
    }
    return E;
}

long double ref_E_at(long long t_ms, long long t_peri_ms, long double mu, long double p,
                            long double e, long double *rev)
{
    long double n = sqrtl(mu / (p * p * p)) * powl(1.0L - e * e, 1.5L);
    long double M = n * (long double)(t_ms - t_peri_ms) / 1000.0L;
    *rev = roundl(M / (2.0L * PI_L));
    return ref_kepler_E(M - 2.0L * PI_L * *rev, e);
}

long double ref_nu_at(long long t_ms, long long t_peri_ms, long double mu, long double p,
                      long double e)
{
    long double rev, E = ref_E_at(t_ms, t_peri_ms, mu, p, e, &rev), nu;
    nu = 2.0L * atan2l(sqrtl(1.0L + e) * sinl(E / 2.0L), sqrtl(1.0L - e) * cosl(E / 2.0L));
    return 2.0L * PI_L * rev + nu;
}

/* y = R x, R 3x3 row-major */
static void mat_vec(const long double R[9], const long double x[3], long double y[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        y[i] = R[3 * i] * x[0] + R[3 * i + 1] * x[1] + R[3 * i + 2] * x[2];
    }
}

/* columns tau, n, e_r at anomaly a: turning frame -> OXYZ */
static void frame(long double a, long double R[9])
{
    long double s = sinl(a), c = cosl(a);
    R[0] = c;  R[1] = 0; R[2] = s;
    R[3] = 0;  R[4] = 1; R[5] = 0;
    R[6] = -s; R[7] = 0; R[8] = c;
}

void ref_closed(const long double l0[3], long double nu0, long double nu1, long double kappa0,
                long double l1[3])
{
    long double R[9], Rt[9], A[9], c0[3], c1[3];
    long double wm = sqrtl(1.0L + kappa0 * kappa0);
    long double u[3] = {0.0L, -1.0L / wm, kappa0 / wm};
    long double ang = wm * (nu1 - nu0), s = sinl(ang), c = cosl(ang), C = 1.0L - c;
    int i, j;
    frame(nu0, R);
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            Rt[3 * i + j] = R[3 * j + i];
        }
    }
    mat_vec(Rt, l0, c0);
    /* axis-angle matrix about u */
    A[0] = c + u[0] * u[0] * C;        A[1] = u[0] * u[1] * C - u[2] * s; A[2] = u[0] * u[2] * C + u[1] * s;
    A[3] = u[1] * u[0] * C + u[2] * s; A[4] = c + u[1] * u[1] * C;        A[5] = u[1] * u[2] * C - u[0] * s;
    A[6] = u[2] * u[0] * C - u[1] * s; A[7] = u[2] * u[1] * C + u[0] * s; A[8] = c + u[2] * u[2] * C;
    mat_vec(A, c0, c1);
    frame(nu1, R);
    mat_vec(R, c1, l1);
}

static void rhs(long double nu, const long double l[3], long double kappa0, long double kappa1,
                long double d[3])
{
    long double er[3] = {sinl(nu), 0.0L, cosl(nu)};
    long double k = kappa0 + kappa1 * (er[0] * l[0] + er[2] * l[2]);
    d[0] = k * (er[1] * l[2] - er[2] * l[1]);
    d[1] = k * (er[2] * l[0] - er[0] * l[2]);
    d[2] = k * (er[0] * l[1] - er[1] * l[0]);
}

void ref_rk4(const long double l0[3], long double nu0, long double nu1, long double kappa0,
             long double h, long double l1[3])
{
    ref_rk4_a1(l0, nu0, nu1, kappa0, 0.0L, h, l1);
}

void ref_rk4_a1(const long double l0[3], long double nu0, long double nu1, long double kappa0,
                long double kappa1, long double h, long double l1[3])
{
    long double span = nu1 - nu0;
    long nstep = (long)ceill(fabsl(span) / h);
    long double dh, l[3], k1[3], k2[3], k3[3], k4[3], y[3], nu = nu0;
    long k;
    int i;
    if (nstep < 1) {
        nstep = 1;
    }
    dh = span / (long double)nstep;
    for (i = 0; i < 3; i++) {
        l[i] = l0[i];
    }
    for (k = 0; k < nstep; k++) {
        rhs(nu, l, kappa0, kappa1, k1);
        for (i = 0; i < 3; i++) y[i] = l[i] + 0.5L * dh * k1[i];
        rhs(nu + 0.5L * dh, y, kappa0, kappa1, k2);
        for (i = 0; i < 3; i++) y[i] = l[i] + 0.5L * dh * k2[i];
        rhs(nu + 0.5L * dh, y, kappa0, kappa1, k3);
        for (i = 0; i < 3; i++) y[i] = l[i] + dh * k3[i];
        rhs(nu + dh, y, kappa0, kappa1, k4);
        for (i = 0; i < 3; i++) {
            l[i] += dh / 6.0L * (k1[i] + 2.0L * k2[i] + 2.0L * k3[i] + k4[i]);
        }
        nu = nu0 + (long double)(k + 1) * dh;
    }
    for (i = 0; i < 3; i++) {
        l1[i] = l[i];
    }
}

double ref_angle(const double a[3], const double b[3])
{
    double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
           cz = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}
