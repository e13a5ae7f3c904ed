/* rigid_rk4.c - see rigid_rk4.h. Test-side only (host double, libm). */
#include "rigid_rk4.h"

#include <math.h>

static void deriv(const double I[3], const double L[3], double d[3])
{
    double w0 = L[0] / I[0], w1 = L[1] / I[1], w2 = L[2] / I[2];
    d[0] = L[1] * w2 - L[2] * w1;
    d[1] = L[2] * w0 - L[0] * w2;
    d[2] = L[0] * w1 - L[1] * w0;
}

static void rk4_step(const double I[3], double L[3], double h)
{
    double k1[3], k2[3], k3[3], k4[3], t[3];
    deriv(I, L, k1);
    for (int i = 0; i < 3; i++) t[i] = L[i] + 0.5 * h * k1[i];
    deriv(I, t, k2);
    for (int i = 0; i < 3; i++) t[i] = L[i] + 0.5 * h * k2[i];
    deriv(I, t, k3);
    for (int i = 0; i < 3; i++) t[i] = L[i] + h * k3[i];
    deriv(I, t, k4);
    for (int i = 0; i < 3; i++) L[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

int rigid_rk4_average(const double inertia_B[3], const double L0_B[3], double h, int n_periods,
                      long max_steps, rigid_avg *out)
{
    /* axis of intermediate moment */
    int mid = 0;
    for (int i = 0; i < 3; i++) {
        int lo = 0, hi = 0;
        for (int j = 0; j < 3; j++) {
            if (j == i) continue;
            if (inertia_B[j] < inertia_B[i] || (inertia_B[j] == inertia_B[i] && j < i)) lo++;
            else hi++;
        }
        if (lo == 1 && hi == 1) mid = i;
    }
    double L[3] = {L0_B[0], L0_B[1], L0_B[2]};
    double Lmag = sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
    double s1 = 0.0, s2 = 0.0, t_first = 0.0, t_last = 0.0;
    int crossings = 0;
    for (long n = 0; n < max_steps; n++) {
        double y0 = L[mid], z0 = L[2] / Lmag;
        rk4_step(inertia_B, L, h);
        double y1 = L[mid], z1 = L[2] / Lmag;
        double f = -1.0; /* fraction of the step at which an upward crossing happens */
        if (y0 < 0.0 && y1 >= 0.0) f = y0 / (y0 - y1);
        if (crossings == 0) {
            if (f >= 0.0) {
                crossings = 1;
                t_first = ((double)n + f) * h;
                /* part of this step after the crossing (trapezoid, linear interpolation) */
                double zc = z0 + f * (z1 - z0);
                s1 += 0.5 * (zc + z1) * (1.0 - f) * h;
                s2 += 0.5 * (zc * zc + z1 * z1) * (1.0 - f) * h;
            }
            continue;
        }
        if (f >= 0.0) {
            double zc = z0 + f * (z1 - z0);
            s1 += 0.5 * (z0 + zc) * f * h;
            s2 += 0.5 * (z0 * z0 + zc * zc) * f * h;
            t_last = ((double)n + f) * h;
            if (crossings == n_periods) {
                double span = t_last - t_first;
                out->avg_lz = s1 / span;
                out->avg_lz2 = s2 / span;
                out->period = span / n_periods;
                out->periods = n_periods;
                return 0;
            }
            crossings++;
            s1 += 0.5 * (zc + z1) * (1.0 - f) * h;
            s2 += 0.5 * (zc * zc + z1 * z1) * (1.0 - f) * h;
        } else {
            s1 += 0.5 * (z0 + z1) * h;
            s2 += 0.5 * (z0 * z0 + z1 * z1) * h;
        }
    }
    return -1;
}
