/*
 * ref_avg.h - test-side reference of the averaged motion (long double),
 * written independently of fsw/: explicit rotation matrices in OXYZ for the
 * closed form, an RK4 integration of dl/dnu = kappa0 e_r x l, and a Newton
 * Kepler solve iterated to convergence.
 */
#ifndef LVEC_REF_AVG_H
#define LVEC_REF_AVG_H

/* True anomaly (continuous, [rad]) at mission time t_ms for an orbit. */
long double ref_nu_at(long long t_ms, long long t_peri_ms, long double mu, long double p,
                      long double e);

/* Eccentric anomaly in [-pi, pi] at mission time t_ms, and the revolution of the
 * nearest perihelion in *rev (the Kepler solve of ref_nu_at). */
long double ref_E_at(long long t_ms, long long t_peri_ms, long double mu, long double p,
                     long double e, long double *rev);

/* E - e sin E = M to convergence. */
long double ref_kepler_E(long double M, long double e);

/* l at nu1 from l0 at nu0: closed form, l = R_Y(nu1) R_W(|W| (nu1-nu0)) R_Y(-nu0) l0
 * with W = (0,-1,kappa0) in the turning frame; R_Y(a) maps the turning frame at
 * anomaly a to OXYZ. */
void ref_closed(const long double l0[3], long double nu0, long double nu1, long double kappa0,
                long double l1[3]);

/* l at nu1 by RK4 on dl/dnu = kappa0 (e_r(nu) x l) in OXYZ, with steps of at most h. */
void ref_rk4(const long double l0[3], long double nu0, long double nu1, long double kappa0,
             long double h, long double l1[3]);

/* The same with the a1 term: dl/dnu = [kappa0 + kappa1 (l.e_r)] (e_r x l). */
void ref_rk4_a1(const long double l0[3], long double nu0, long double nu1, long double kappa0,
                long double kappa1, long double h, long double l1[3]);

/* Angle [rad] between two directions (need not be unit). */
double ref_angle(const double a[3], const double b[3]);

#endif
