/*
 * fastspec.h - the spectrum of the torque-free motion as the SRP torque sees
 * it (host side, double, independent of fsw/): a research tool for
 * docs/validity.md.
 *
 * In a frame (U, V, l) fixed in inertial space with l = L/|L|, the body z
 * axis k moves quasi-periodically with two frequencies:
 *   Om      = 2 pi / P, P the full polhode period 4K/beta (l returns in the body);
 *   omega_p = mean precession rate of the circulation axis c about l.
 * Axial part: l.k(t), periodic with period P (lines j Om).
 * Transverse part: k_U + i k_V = g(t) exp(i omega_p t), g periodic with
 * period P (lines omega_p + j Om), g = (k.u + i k.(l x u)) exp(i psi~),
 * u = unit projection of c on the plane normal to l, psi~ the periodic part
 * of the azimuth of u, whose rate is
 *   dpsi/dt = |L| (2T - L_c^2/I_c) / (L^2 - L_c^2).
 * A torque a (r0/R)^2 e_r x k turns l by the integral of its fluctuating
 * part: per unit torque rate A = a (r0/R)^2/|L|, the wobble of l is bounded
 * by w0 = sum over lines |c_line| / |omega_line| [s] (lines at omega = 0
 * excluded: they are the average). For the a1 term the same with the lines
 * of k k^T (l.k^2: j Om; l.k g: omega_p + j Om; g^2: 2 omega_p + j Om): w1.
 */
#ifndef LVEC_FASTSPEC_H
#define LVEC_FASTSPEC_H

#define FS_H 64 /* harmonics kept, |j| <= FS_H */

typedef struct {
    int still;         /* 1: l fixed in the body (pure spin, sphere): one line */
    int circ_body;     /* body index of the circulation axis (-1 if still) */
    double L, T, D;    /* [kg m^2/s], [J], [kg m^2] */
    double P;          /* [s] full polhode period (0 if still) */
    double Om;         /* [rad/s] 2 pi / P */
    double omega_p;    /* [rad/s] mean precession rate (|L|/D if still) */
    double F, c2;      /* <l.k>, <(l.k)^2> (quadrature) */
    double w0, w0_ax, w0_tr; /* [s] a0 wobble: total, axial, transverse */
    double w1;         /* [s] a1 wobble */
    double ax[2 * FS_H + 1][2];  /* Fourier coefficients of l.k, index j + FS_H, (re, im) */
    double g[2 * FS_H + 1][2];   /* of g */
    /* the transverse line with the largest |c|/|omega|: j, |c|, omega [rad/s] */
    int jres;
    double cres, wres;
} fastspec_t;

/* Spectrum of the motion of a body with principal moments inertia_B (body
 * x, y, z) and body rate omega_B. Returns 0, or -2 at the separatrix, -1 on
 * bad input. */
int fastspec(const double inertia_B[3], const double omega_B[3], fastspec_t *s);

/* Reconstruct k in (U, V, l) at time t from the spectrum (psi0 = azimuth of
 * u at t = 0 in (U, V)): for the self-check against an integration. */
void fastspec_k(const fastspec_t *s, double t, double psi0, double k_out[3]);

#endif
