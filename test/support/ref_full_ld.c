/* ref_full_ld.c - see ref_full_ld.h. Test-side only (host, long double, libm). */
#include "ref_full_ld.h"

#include <math.h>

#include "ref_avg.h"

typedef long double ld;

static const ld PI_L = 3.141592653589793238462643383279502884L;

typedef struct {
    ld inv_I[3];
    ld a0, a1, r0, p, e, n, t_peri, sq1pe, sq1me;
} ref_par;

/* state: L_O (0..2), A row-major (3..11) */
#define NS 12

static void sun(const ref_par *P, ld t, ld er[3], ld *rr2)
{
    ld M = P->n * (t - P->t_peri);
    ld Mf = M - 2.0L * PI_L * roundl(M / (2.0L * PI_L));
    ld E = ref_kepler_E(Mf, P->e);
    ld nu = 2.0L * atan2l(P->sq1pe * sinl(E / 2.0L), P->sq1me * cosl(E / 2.0L));
    ld g = (1.0L + P->e * cosl(nu)) * P->r0 / P->p; /* r0 / R */
    er[0] = sinl(nu);
    er[1] = 0.0L;
    er[2] = cosl(nu);
    *rr2 = g * g;
}

static void deriv(const ref_par *P, ld t, const ld *s, ld *d)
{
    const ld *L = s, *A = s + 3;
    ld Lb[3], w[3], er[3], rr2, k[3], c;
    int i, j;
    /* L_B = A^T L_O; omega_O = A (L_B / I) */
    for (j = 0; j < 3; j++) {
        Lb[j] = (A[j] * L[0] + A[3 + j] * L[1] + A[6 + j] * L[2]) * P->inv_I[j];
    }
    for (i = 0; i < 3; i++) {
        w[i] = A[3 * i] * Lb[0] + A[3 * i + 1] * Lb[1] + A[3 * i + 2] * Lb[2];
    }
    /* dA/dt = [w]x A, column by column */
    for (j = 0; j < 3; j++) {
        ld a0 = A[j], a1 = A[3 + j], a2 = A[6 + j];
        d[3 + j] = w[1] * a2 - w[2] * a1;
        d[6 + j] = w[2] * a0 - w[0] * a2;
        d[9 + j] = w[0] * a1 - w[1] * a0;
    }
    sun(P, t, er, &rr2);
    k[0] = A[2];
    k[1] = A[5];
    k[2] = A[8];
    c = (P->a0 + P->a1 * (er[0] * k[0] + er[1] * k[1] + er[2] * k[2])) * rr2;
    d[0] = c * (er[1] * k[2] - er[2] * k[1]);
    d[1] = c * (er[2] * k[0] - er[0] * k[2]);
    d[2] = c * (er[0] * k[1] - er[1] * k[0]);
}

static void rk4(const ref_par *P, ld t, ld *s, ld h)
{
    ld k1[NS], k2[NS], k3[NS], k4[NS], u[NS];
    int i;
    deriv(P, t, s, k1);
    for (i = 0; i < NS; i++) u[i] = s[i] + 0.5L * h * k1[i];
    deriv(P, t + 0.5L * h, u, k2);
    for (i = 0; i < NS; i++) u[i] = s[i] + 0.5L * h * k2[i];
    deriv(P, t + 0.5L * h, u, k3);
    for (i = 0; i < NS; i++) u[i] = s[i] + h * k3[i];
    deriv(P, t + h, u, k4);
    for (i = 0; i < NS; i++) s[i] += h / 6.0L * (k1[i] + 2.0L * (k2[i] + k3[i]) + k4[i]);
}

static void emit(const ld *s, long k, double t, ref_full_row_fn row, void *ctx)
{
    ld n = sqrtl(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    double l[3] = {(double)(s[0] / n), (double)(s[1] / n), (double)(s[2] / n)};
    if (row != NULL) row(k, t, l, ctx);
}

long ref_full_ld_run(const scenario_t *sc, double h, ref_full_row_fn row, void *ctx)
{
    ref_par P;
    ld s[NS], q[4], qn = 0.0L, Lb[3];
    long rows = scenario_rows(sc), k, steps = 0;
    int i;
    if (!(h > 0.0) || rows < 1 || !(sc->e >= 0.0 && sc->e < 1.0)) return -1;
    for (i = 0; i < 3; i++) {
        if (!(sc->inertia_B[i] > 0.0)) return -1;
        P.inv_I[i] = 1.0L / (ld)sc->inertia_B[i];
        Lb[i] = (ld)sc->inertia_B[i] * (ld)sc->omega_B[i];
    }
    P.a0 = sc->a0;
    P.a1 = sc->a1;
    P.r0 = sc->r0;
    P.p = sc->p;
    P.e = sc->e;
    P.t_peri = sc->t_peri;
    P.n = sqrtl((ld)sc->mu / ((ld)sc->p * sc->p * sc->p)) * powl(1.0L - P.e * P.e, 1.5L);
    P.sq1pe = sqrtl(1.0L + P.e);
    P.sq1me = sqrtl(1.0L - P.e);
    for (i = 0; i < 4; i++) qn += (ld)sc->q_BO[i] * sc->q_BO[i];
    qn = sqrtl(qn);
    for (i = 0; i < 4; i++) q[i] = sc->q_BO[i] / qn;
    {
        ld w = q[0], x = q[1], y = q[2], z = q[3], *A = s + 3;
        A[0] = 1 - 2 * (y * y + z * z); A[1] = 2 * (x * y - w * z);     A[2] = 2 * (x * z + w * y);
        A[3] = 2 * (x * y + w * z);     A[4] = 1 - 2 * (x * x + z * z); A[5] = 2 * (y * z - w * x);
        A[6] = 2 * (x * z - w * y);     A[7] = 2 * (y * z + w * x);     A[8] = 1 - 2 * (x * x + y * y);
        for (i = 0; i < 3; i++) s[i] = A[3 * i] * Lb[0] + A[3 * i + 1] * Lb[1] + A[3 * i + 2] * Lb[2];
    }
    emit(s, 0, sc->t_start, row, ctx);
    {
        long m = (long)ceill((ld)sc->dt / (ld)h - 1e-9L);
        ld hh;
        if (m < 1) m = 1;
        hh = (ld)sc->dt / (ld)m;
        for (k = 1; k < rows; k++) {
            ld t0 = (ld)sc->t_start + (ld)(k - 1) * (ld)sc->dt;
            long j;
            for (j = 0; j < m; j++) rk4(&P, t0 + (ld)j * hh, s, hh);
            steps += m;
            emit(s, k, sc->t_start + (double)k * sc->dt, row, ctx);
        }
    }
    return steps;
}
