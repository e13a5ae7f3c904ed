/*
 * rk4_avg.c - classical RK4 of the averaged equation, for the bench
 * comparison with the closed form (see bench_case.h).
 */
#include "bench_case.h"
#include "lvec_math.h"

static void rhs(lvec_real k0, lvec_real s, lvec_real c, const lvec_real l[3], lvec_real d[3])
{
    /* kappa0 (s, 0, c) x l */
    d[0] = -k0 * c * l[1];
    d[1] = k0 * (c * l[0] - s * l[2]);
    d[2] = k0 * s * l[1];
}

void rk4_avg(lvec_real kappa0, const lvec_real l_a[3], lvec_real nu_a, lvec_real nu_b, uint32_t n,
             lvec_real l_b[3])
{
    lvec_real h = (nu_b - nu_a) / (lvec_real)n, l[3], s0, c0, sm, cm, s1, c1;
    lvec_real k1[3], k2[3], k3[3], k4[3], y[3];
    int i;
    l[0] = l_a[0];
    l[1] = l_a[1];
    l[2] = l_a[2];
    lvec_sincos(nu_a, &s0, &c0);
    for (uint32_t j = 0; j < n; j++) { /* bound: n */
        lvec_real nu = nu_a + h * (lvec_real)j;
        lvec_sincos(nu + LVEC_R(0.5) * h, &sm, &cm);
        lvec_sincos(nu + h, &s1, &c1);
        rhs(kappa0, s0, c0, l, k1);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + LVEC_R(0.5) * h * k1[i];
        }
        rhs(kappa0, sm, cm, y, k2);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + LVEC_R(0.5) * h * k2[i];
        }
        rhs(kappa0, sm, cm, y, k3);
        for (i = 0; i < 3; i++) {
            y[i] = l[i] + h * k3[i];
        }
        rhs(kappa0, s1, c1, y, k4);
        for (i = 0; i < 3; i++) {
            l[i] += h / LVEC_R(6.0) * (k1[i] + LVEC_R(2.0) * (k2[i] + k3[i]) + k4[i]);
        }
        s0 = s1;
        c0 = c1;
    }
    l_b[0] = l[0];
    l_b[1] = l[1];
    l_b[2] = l[2];
}
