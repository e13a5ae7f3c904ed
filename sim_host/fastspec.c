/*
 * fastspec.c - see fastspec.h. N samples of the analytic torque-free motion
 * (euler_poinsot.c) over one full polhode period, plain DFTs (N^2, N = 1024),
 * the periodic part of the precession angle by spectral integration.
 */
#include "fastspec.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "euler_poinsot.h"

#define FS_N 1024
#define PI_D 3.14159265358979323846

/* twiddles exp(-2 pi i m / N), m = 0..N-1 */
static void twiddles(double (*tw)[2], int n)
{
    for (int m = 0; m < n; m++) {
        tw[m][0] = cos(2.0 * PI_D * (double)m / (double)n);
        tw[m][1] = -sin(2.0 * PI_D * (double)m / (double)n);
    }
}

/* X[j] = (1/N) sum_i x_i exp(-2 pi i j i / N), j = -hmax..hmax (complex x: re, im) */
static void dft(const double (*tw)[2], const double (*x)[2], int n, int hmax, double (*X)[2])
{
    for (int j = -hmax; j <= hmax; j++) {
        double sr = 0.0, si = 0.0;
        int jm = ((j % n) + n) % n, m = 0;
        for (int i = 0; i < n; i++) {
            double c = tw[m][0], s = tw[m][1];
            sr += x[i][0] * c - x[i][1] * s;
            si += x[i][0] * s + x[i][1] * c;
            m += jm;
            if (m >= n) m -= n;
        }
        X[j + hmax][0] = sr / (double)n;
        X[j + hmax][1] = si / (double)n;
    }
}

static double cabs2(const double z[2]) { return sqrt(z[0] * z[0] + z[1] * z[1]); }

/* sum over lines |X_j| / |w0 + j Om|, lines with |w0 + j Om| < 1e-9 Om skipped as the average */
static double wob(const double (*X)[2], int hmax, double w0, double Om)
{
    double s = 0.0;
    for (int j = -hmax; j <= hmax; j++) {
        double w = fabs(w0 + (double)j * Om);
        if (w < 1e-9 * Om) continue;
        s += cabs2(X[j + hmax]) / w;
    }
    return s;
}


int fastspec(const double inertia_B[3], const double omega_B[3], fastspec_t *s)
{
    ep_solution_t ep;
    double LB[3], L2 = 0.0, T2 = 0.0;
    const int n = FS_N, hs = FS_N / 2 - 2;
    double (*x_)[2], (*y_)[2], (*z_)[2], (*q_)[2], (*w_)[2], (*X_)[2], (*A)[2], (*tw)[2];
    memset(s, 0, sizeof *s);
    for (int i = 0; i < 3; i++) {
        LB[i] = inertia_B[i] * omega_B[i];
        L2 += LB[i] * LB[i];
        T2 += LB[i] * omega_B[i];
    }
    if (!(L2 > 0.0)) return -1;
    s->L = sqrt(L2);
    s->T = 0.5 * T2;
    s->D = L2 / T2;
    int rc = ep_init(&ep, inertia_B, LB);
    if (rc != 0) return rc;
    if (ep.regime == EP_STILL || ep.beta == 0.0) {
        double lk = LB[2] / s->L;
        s->still = 1;
        s->circ_body = -1;
        s->omega_p = s->L / s->D;
        s->F = lk;
        s->c2 = lk * lk;
        s->g[FS_H][0] = sqrt(fmax(0.0, 1.0 - lk * lk));
        s->w0_tr = s->g[FS_H][0] / s->omega_p;
        s->w0 = s->w0_tr;
        s->w1 = fabs(lk) * s->g[FS_H][0] / s->omega_p + s->g[FS_H][0] * s->g[FS_H][0] / (2.0 * s->omega_p);
        s->jres = 0;
        s->cres = s->g[FS_H][0];
        s->wres = s->omega_p;
        return 0;
    }
    x_ = malloc(sizeof(double[2]) * (size_t)(8 * FS_N + 2));
    if (x_ == NULL) return -1;
    y_ = x_ + FS_N;
    z_ = y_ + FS_N;
    q_ = z_ + FS_N;
    w_ = q_ + FS_N;
    tw = w_ + FS_N;
    X_ = tw + FS_N;     /* n + 1 */
    A = X_ + FS_N + 1;  /* 2 hs + 1 <= n - 3 */
    twiddles(tw, n);
    int cb = ep.perm[ep.regime == EP_ABOUT_IMAX ? 2 : 0];
    double Ic = inertia_B[cb];
    s->circ_body = cb;
    s->P = 4.0 * ep_ellip_k(ep.m) / ep.beta;
    s->Om = 2.0 * PI_D / s->P;
    double F = 0.0, c2 = 0.0, wp = 0.0;
    for (int i = 0; i < n; i++) {
        double Lt[3], l[3], u[3], v[3];
        ep_eval(&ep, s->P * (double)i / (double)n, Lt);
        double ln = sqrt(Lt[0] * Lt[0] + Lt[1] * Lt[1] + Lt[2] * Lt[2]);
        for (int j = 0; j < 3; j++) l[j] = Lt[j] / ln;
        double lc = l[cb], sc = sqrt(fmax(1e-300, 1.0 - lc * lc));
        for (int j = 0; j < 3; j++) u[j] = ((j == cb ? 1.0 : 0.0) - lc * l[j]) / sc;
        v[0] = l[1] * u[2] - l[2] * u[1];
        v[1] = l[2] * u[0] - l[0] * u[2];
        v[2] = l[0] * u[1] - l[1] * u[0];
        double Lc = Lt[cb];
        x_[i][0] = s->L * (T2 - Lc * Lc / Ic) / (L2 - Lc * Lc); /* dpsi/dt */
        x_[i][1] = 0.0;
        y_[i][0] = u[2]; /* k.u, k.v */
        y_[i][1] = v[2];
        z_[i][0] = l[2];
        z_[i][1] = 0.0;
        F += l[2];
        c2 += l[2] * l[2];
        wp += x_[i][0];
    }
    F /= (double)n;
    c2 /= (double)n;
    wp /= (double)n;
    s->F = F;
    s->c2 = c2;
    s->omega_p = wp;
    /* psi~ at the samples: spectral integral of dpsi/dt - omega_p */
    dft((const double (*)[2])tw, (const double (*)[2])x_, n, n / 2, X_);
    for (int i = 0; i < n; i++) {
        double ps = 0.0;
        for (int j = -hs; j <= hs; j++) {
            if (j == 0) continue;
            const double *c = X_[j + n / 2];
            int m = (int)(((long)j * i % n + n) % n);
            double w = (double)j * s->Om, ca = tw[m][0], sa = -tw[m][1];
            /* (c / (i w)) exp(i a), real part */
            ps += (c[0] * sa + c[1] * ca) / w;
        }
        double cr = cos(ps), si = sin(ps), gr = y_[i][0] * cr - y_[i][1] * si, gi = y_[i][0] * si + y_[i][1] * cr;
        double lk = z_[i][0];
        y_[i][0] = gr; /* g */
        y_[i][1] = gi;
        z_[i][0] = lk - F;           /* l.k - F */
        q_[i][0] = gr * gr - gi * gi; /* g^2 */
        q_[i][1] = 2.0 * gr * gi;
        x_[i][0] = lk * gr;           /* l.k g (psi rate no longer needed) */
        x_[i][1] = lk * gi;
        w_[i][0] = lk * lk - c2;      /* l.k^2 - <l.k^2> */
        w_[i][1] = 0.0;
    }
    {
        dft((const double (*)[2])tw, (const double (*)[2])z_, n, hs, A);
        s->w0_ax = wob((const double (*)[2])A, hs, 0.0, s->Om);
        for (int j = -FS_H; j <= FS_H; j++) memcpy(s->ax[j + FS_H], A[j + hs], sizeof s->ax[0]);
        dft((const double (*)[2])tw, (const double (*)[2])y_, n, hs, A);
        s->w0_tr = wob((const double (*)[2])A, hs, s->omega_p, s->Om);
        for (int j = -FS_H; j <= FS_H; j++) memcpy(s->g[j + FS_H], A[j + hs], sizeof s->g[0]);
        s->cres = 0.0;
        s->jres = 0;
        s->wres = s->omega_p;
        {
            double best = -1.0;
            for (int j = -hs; j <= hs; j++) {
                double w = fabs(s->omega_p + (double)j * s->Om), c = cabs2(A[j + hs]);
                double r = c / fmax(w, 1e-12 * s->Om);
                if (r > best) {
                    best = r;
                    s->jres = j;
                    s->cres = c;
                    s->wres = w;
                }
            }
        }
        s->w0 = s->w0_ax + s->w0_tr;
        dft((const double (*)[2])tw, (const double (*)[2])w_, n, hs, A);
        s->w1 = wob((const double (*)[2])A, hs, 0.0, s->Om);
        dft((const double (*)[2])tw, (const double (*)[2])x_, n, hs, A);
        s->w1 += wob((const double (*)[2])A, hs, s->omega_p, s->Om);
        dft((const double (*)[2])tw, (const double (*)[2])q_, n, hs, A);
        s->w1 += wob((const double (*)[2])A, hs, 2.0 * s->omega_p, s->Om);
    }
    free(x_);
    return 0;
}

void fastspec_k(const fastspec_t *s, double t, double psi0, double k_out[3])
{
    if (s->still) {
        double a = psi0 + s->omega_p * t;
        k_out[0] = s->g[FS_H][0] * cos(a);
        k_out[1] = s->g[FS_H][0] * sin(a);
        k_out[2] = s->F;
        return;
    }
    double gr = 0.0, gi = 0.0, ax = s->F;
    for (int j = -FS_H; j <= FS_H; j++) {
        double a = (double)j * s->Om * t, c = cos(a), sn = sin(a);
        const double *g = s->g[j + FS_H], *x = s->ax[j + FS_H];
        gr += g[0] * c - g[1] * sn;
        gi += g[0] * sn + g[1] * c;
        ax += x[0] * c - x[1] * sn;
    }
    double a = psi0 + s->omega_p * t, c = cos(a), sn = sin(a);
    k_out[0] = gr * c - gi * sn;
    k_out[1] = gr * sn + gi * c;
    k_out[2] = ax;
}
