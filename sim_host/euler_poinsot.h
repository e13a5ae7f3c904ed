/*
 * euler_poinsot.h - analytic torque-free motion of a triaxial rigid body
 * (Landau & Lifshitz, Mechanics, Sec. 37): L_B(t) from Jacobi elliptic
 * functions. Host side, double; truth for the integrator tests.
 * Independent of fsw/ (own sn/cn/dn, K, F).
 */
#ifndef LVEC_EULER_POINSOT_H
#define LVEC_EULER_POINSOT_H

/* Jacobi sn, cn, dn of argument u and parameter m = k^2, 0 <= m < 1
 * (descending Landen / AGM, A&S 16.4.3). Any pointer may be NULL. */
void ep_jacobi(double u, double m, double *sn, double *cn, double *dn);

/* Complete elliptic integral K(m) = pi / (2 AGM(1, sqrt(1-m))), 0 <= m < 1. */
double ep_ellip_k(double m);

/* Incomplete elliptic integral of the first kind F(phi | m), any phi,
 * 0 <= m < 1 (Carlson R_F with duplication; F(phi + j pi) = F(phi) + 2 j K). */
double ep_ellip_f(double phi, double m);

/* Carlson's symmetric integral R_F(x, y, z), x, y, z >= 0, at most one zero. */
double ep_carlson_rf(double x, double y, double z);

enum { EP_STILL = 0, EP_ABOUT_IMIN = 1, EP_ABOUT_IMAX = 3 };

typedef struct {
    int perm[3];       /* sorted slot i (I ascending) -> body axis */
    double sgn[3];     /* +-1: keeps the sorted frame right-handed */
    int regime;        /* EP_ABOUT_IMAX, EP_ABOUT_IMIN, or EP_STILL (L_B constant) */
    double amp[3];     /* [kg m^2/s] signed amplitudes of L in the sorted slots */
    double m;          /* [-] parameter k^2 */
    double beta;       /* [1/s] tau = beta t + tau0 */
    double tau0;       /* [-] */
    double L0_B[3];    /* [kg m^2/s] initial L_B (for EP_STILL) */
} ep_solution_t;

/*
 * Fit the solution to L_B(0) = L0_B for principal moments inertia_B (any order).
 * Returns 0, or -1 for bad input (a moment <= 0, |L| = 0) or -2 when the
 * motion is within 1e-12 (relative) of the separatrix D = |L|^2/(2T) = I_mid.
 */
int ep_init(ep_solution_t *s, const double inertia_B[3], const double L0_B[3]);

/* L_B at time t [s] after the fit. */
void ep_eval(const ep_solution_t *s, double t, double L_B[3]);

#endif /* LVEC_EULER_POINSOT_H */
