/*
 * est_sim.h - the host-side harness of the estimator tests and of
 * docs/estimation.md (test/test_est.c, tools/est_report.c): a scenario's
 * torque and orbit, the averaged truth, seeded noise, one filter run over an
 * arc, NEES, Monte Carlo, telemetry from the full dynamics, the year-ahead
 * prediction. It drives the flight module through its public calls only, in
 * the precision of the build (lvec_short.h, -DLVEC_DOUBLE).
 * Truth: the averaged motion from test/support/ref_avg.c (long double,
 * written independently of fsw/: rotation matrices for kappa1 = 0, RK4 with
 * kappa1), nu(t) from its long-double Kepler solve; F and G from sim_host's
 * quadrature (avgode_FG).
 */
#ifndef LVEC_EST_SIM_H
#define LVEC_EST_SIM_H

#include <stdint.h>

#include "lvec_short.h"
#include "scenario.h"

typedef struct {
    scenario_t sc;          /* the scenario (its a0, a1: the truth) */
    long long t_peri_ms, t0_ms;
    double F, G, L, kscale; /* polhode averages (quadrature), |L|, r0^2/sqrt(mu p) */
    double a0, a1;          /* [N m] truth */
    double k0, k1;          /* truth kappas */
    double l0[3];           /* l at t0, OXYZ */
} sim_case;

/* From a scenario file. 0, or -1. */
int sim_case_load(const char *path, sim_case *c);
/* kappa0, kappa1 from a0, a1 (after changing them). */
void sim_case_kappa(sim_case *c);

/* Continuous true anomaly at t [ms]. */
double sim_nu(const sim_case *c, long long t_ms);
/* The averaged truth at the times t[0..n-1] (t[0] = the case's t0 is l0). */
void sim_truth(const sim_case *c, const long long *t, long n, double (*l)[3]);

typedef struct {
    uint64_t s;
    int have;
    double spare;
} sim_rng;
void sim_rng_seed(sim_rng *r, uint64_t seed);
double sim_uniform(sim_rng *r); /* (0, 1) */
double sim_gauss(sim_rng *r);   /* N(0, 1), Box-Muller */

/* An orthonormal tangent basis at the unit l. */
void sim_tangent(const double l[3], double u[2][3]);
/* l + sigma (g1 u1 + g2 u2), normalised: the filter's measurement model. */
void sim_noisy(const double l[3], double sigma, sim_rng *r, double y[3]);
/* A direction at angle ang from l, azimuth at random. */
void sim_off(const double l[3], double ang, sim_rng *r, double y[3]);
double sim_angle(const double a[3], const double b[3]);

/* The predictor state of the case with a0 = a0_prior (a1 the case's) at its
 * t0, anchored on the direction l_dir (unit, OXYZ) with the case's |L|, D
 * and cos_lk (lvec_init_omega, then lvec_reanchor_l). The configuration is
 * built as sim_host/avg_run.c builds it (with the integer period). 0, or -1. */
int sim_state(const sim_case *c, double a0_prior, const double l_dir[3], lvec_state *st);

/* The estimator's configuration with the given a priori (defaults otherwise). */
void sim_ecfg(double a0_prior, double sa0, double a1_prior, double sa1, int est_a1, double sigma_l0,
              lvec_est_cfg *ec);

typedef struct {
    double a0, sa0, a1, sa1; /* final estimates [N m] */
    double l_err;            /* [rad] final direction error */
    double nees;             /* final NEES */
    int dim;                 /* its dimension */
    unsigned n_acc, n_rej;
    int errors;              /* calls that returned an error status */
} sim_result;

/*
 * One arc: the state anchored on the noisy row 0 (sigma), est_init with
 * sigma_l0 = sigma and the a priori of ec (its a0 also the state's), est_update
 * on rows 1..n-1 (each noisy; rows with outlier[k] != 0 replaced by a
 * direction 100 sigma off). st (may be NULL) receives the state. hist (may be
 * NULL): n x 4 (sigma_a0, a0, sigma_a1, NEES) after each row. 0, or -1.
 */
int sim_run(const sim_case *c, const lvec_est_cfg *ec, const long long *t, double (*truth)[3], long n,
            double sigma, sim_rng *r, const unsigned char *outlier, lvec_est *est, lvec_state *st,
            sim_result *res, double (*hist)[4]);

/* NEES of the estimate against the truth (dimension in *dim); -1 on failure. */
double sim_nees(const lvec_est *e, const sim_case *c, const double l_true[3], int *dim);

/* Times t0 + k day / per_day, k = 0 .. n-1 (a day is 86400000 ms). */
void sim_grid(const sim_case *c, long n, long per_day, long long *t);

/* Rows at which sim_mc also averages the NEES. */
#define SIM_NCHK 5
extern const long sim_chk[SIM_NCHK];

/* Monte Carlo of whole arcs: run i uses sigma = sigmas[i % nsig], an a priori
 * a0 drawn from N(a0, (rel_a0 a0)^2) (and a1 from N(a1, sa1^2) when est_a1),
 * all from one seeded stream. */
typedef struct {
    int runs, dim;             /* runs, NEES dimension */
    double nees_mean;          /* mean final NEES */
    double band[2];            /* its two-sided 95 % chi^2 band: chi2(runs dim)/runs */
    double nees_at[SIM_NCHK];  /* mean NEES after the rows sim_chk[] (those < n) */
    double z_mean, z_std;      /* of (a0_est - a0) / sigma_a0 */
    double z_max;              /* largest |z| */
    double z1_mean, z1_std;    /* the same for a1 (est_a1) */
    int errors;                /* calls that returned an error */
    unsigned n_rej;            /* gate refusals in all runs (no outliers injected) */
} sim_mc_out;
void sim_mc(const sim_case *c, const long long *t, double (*truth)[3], long n, int runs, uint64_t seed,
            const double *sigmas, int nsig, double rel_a0, int est_a1, double sa1, sim_mc_out *out);

/* Rows of the full (unaveraged) model, sim_host's full_run at rtol 1e-11, on
 * the scenario's grid: up to nmax rows of t [ms] and l (OXYZ). The count, or -1. */
long sim_full(const sim_case *c, long nmax, long long *t, double (*l)[3]);

/*
 * Fit one arc (rows 0 .. nfit-1, a priori a0 (1 + a0_rel), sigma, seed), then
 * predict rows nfit .. n-1 from lvec_est_state's state: err_fit[k] = its angle
 * to the truth, sig_fit[k] = its predicted sigma (the estimate's covariance
 * through lvec_predict_jac), err_prior[k] = the angle of the prediction from
 * the same anchor with the a priori a0 (k = 0 .. n - nfit - 1). 0, or -1.
 */
int sim_predict_ahead(const sim_case *c, const long long *t, double (*truth)[3], long nfit, long n,
                      double sigma, double a0_rel, uint64_t seed, double *err_fit, double *sig_fit,
                      double *err_prior, sim_result *res);

/* chi^2 quantile with k dof at the standard normal quantile z (Wilson-Hilferty). */
double sim_chi2_q(double k, double z);

#endif
