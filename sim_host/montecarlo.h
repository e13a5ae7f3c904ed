/*
 * montecarlo.h - Monte Carlo of the averaged model against the full model
 * (host side): N dispersed scaled scenarios, run on W worker threads.
 * Sample i is drawn from its own generator seeded by (seed, i), so the set
 * does not depend on W or on the order the workers take the samples.
 * Dispersion, per sample:
 *   inertia  each moment in [1, 3] kg m^2, any order, triangle inequality;
 *   attitude q_BO uniform on the unit quaternions;
 *   spin     body direction of omega uniform on the sphere, redrawn while
 *            |D - I2| / (Imax - Imin) < MC_SEP_MIN (the separatrix, where
 *            the theory does not hold, is excluded); |L|/Imax = 0.3 rad/s;
 *   orbit    e uniform in [0, 0.6]; p = r0 = 1e7 m; mu such that the orbit
 *            rate at perihelion over |L|/Imax is eps, log-uniform in
 *            [2e-3, 1e-2];
 *   torque   a0 = +-(0.3 .. 1) x the a0 that makes eps_torque = eps at
 *            perihelion (sign random);
 *   horizon  one orbit from a random mean anomaly, 400 grid points.
 * Error: the largest angle between averaged (flight module, double) and full
 * (DOP853, rtol 1e-12) l over the grid; eps = max(eps_torque, eps_orbit) at
 * perihelion.
 */
#ifndef LVEC_MONTECARLO_H
#define LVEC_MONTECARLO_H

#include <stddef.h>

#include "avg_run.h"

#define MC_SEP_MIN 0.05

typedef struct {
    double err;     /* [rad] max angle averaged vs full */
    double eps;     /* [-] */
    double kappa0;  /* [-] */
    double e;       /* [-] */
    double sep;     /* [-] (D - I2)/(Imax - Imin) */
    double t_nut;   /* [s] nutation period 4K/beta (the module's t_nut) */
    double eps_nut; /* [-] orbit rate at perihelion x t_nut / (2 pi) */
    double I[3];    /* [kg m^2] */
    int z_circ;     /* body z circulates (F != 0) */
    int ok;         /* 0: a run failed */
    int vcls;       /* the flight module's validity class (lvec_*_diag), LVEC_VALID .. LVEC_INVALID */
    unsigned vreasons; /* its reason bits */
} mc_sample;

/* Statistics of one class of samples. */
typedef struct {
    long n;                    /* samples in the class */
    double med, p95, max;      /* [rad] of err */
    double nmed, np95, nmax;   /* [-] of err/eps */
} mc_stats;

enum { MC_ALL = 0, MC_ZCIRC = 1, MC_FZERO = 2, MC_FASTNUT = 3, MC_NCLASS = 4 };
/* MC_FASTNUT: eps_nut <= MC_NUT_MAX, i.e. the nutation is fast against the orbit too */
#define MC_NUT_MAX 0.02

typedef struct {
    long n, failed;
    double wall;               /* [s] wall time of the whole run */
    double cpu;                /* [s] CPU time of the process during the run */
    mc_stats cls[MC_NCLASS];   /* all; body z circulating (F != 0); F = 0; eps_nut small */
} mc_summary;

/* Run samples 0..n-1 (out: n entries) on `workers` threads. Returns 0, or -1
 * if the threads cannot be started. */
int mc_run(long n, unsigned long long seed, int workers, mc_sample *out, mc_summary *sum);

/* ---- building blocks (docs/validity.md) ---------------------------------- */

#include "scenario.h"
#include "validity_ref.h"

/* Distributions of mc_draw. MC_DIST_LEGACY is the one above (mc_run). The
 * others are described where they are drawn (montecarlo.c, draw_user) and in
 * docs/validity.md. */
enum { MC_DIST_LEGACY = 0, MC_DIST_CALIB = 1, MC_DIST_HOLDOUT = 2 };

/* What a draw chose, beyond the scenario. */
typedef struct {
    int shape;      /* 0 triaxial, 1 near-axisymmetric, 2 exactly axisymmetric */
    int spin;       /* 0 uniform L direction, 1 near the separatrix, 2 near a pure spin */
    int torque;     /* 0 a0 only, 1 a1 only, 2 both */
    double eps;     /* [-] orbit rate at perihelion / (|L|/Imax) */
    double f_torque;/* [-] (|a0|+|a1|)(r0/rp)^2 / (|L| nudot_p): kappa without F or G */
    double orbits;  /* [-] horizon in orbits */
} mc_drawinfo;

/* Sample i of distribution dist with seed: its own generator, seeded by
 * (seed, i), so the set does not depend on workers. sc: the scenario. */
void mc_draw(int dist, unsigned long long seed, long i, scenario_t *sc, mc_drawinfo *di);

/* Averaged (flight module, double) against full (DOP853, rtol 1e-12) over
 * the grid of sc: err[k] the angle [rad], nu[k] the averaged true anomaly
 * (continuous), k < n = scenario_rows(sc). info from the module. Returns 0,
 * 2 when the module rejects the scenario (msg in err_msg), 3 when the full
 * run fails, -1 on allocation failure. */
int mc_compare(const scenario_t *sc, double *err, double *nu, avg_info_t *info, char *err_msg, size_t len);
/* The same, and bound[k] the module's err_bound at grid point k (bound may be NULL). */
int mc_compare_b(const scenario_t *sc, double *err, double *nu, double *bound, avg_info_t *info, char *err_msg,
                 size_t len);

/* Direction of L (sorted-moment coordinates, all components >= 0) on the energy level D
 * (Is[0] < D < Is[2], Is ascending), at the point whose l2^2 is frac of its range. */
void mc_level_point(const double Is[3], double D, double frac, double ls[3]);

/* The inputs of vr_eval for scenario sc, from the flight module's info (t_nut, F). */
void mc_vr_in(const scenario_t *sc, const avg_info_t *info, vr_in *vi);

/* ---- the validity check (docs/validity.md) -------------------------------- */

/* recall: a sample "must be flagged" when its error over the grid exceeds
 * MC_BIG_ABS [rad] or MC_BIG_EPS eps; a false alarm is a flagged sample whose
 * error stays below MC_FA_EPS eps */
#define MC_BIG_ABS 0.1
#define MC_BIG_EPS 20.0
#define MC_FA_EPS 3.0

/* Reason bits counted (LVEC_VAL_R_*: bits 0..8). */
#define MC_NREASON 9

typedef struct {
    long index;        /* sample index in its distribution */
    int ok;            /* 1: both runs completed */
    int rc;            /* mc_compare's code */
    mc_drawinfo di;
    double e, F, sep;  /* [-] eccentricity, the module's F and sep */
    int cls;           /* the flight module's class (lvec_*_diag: LVEC_VALID .. LVEC_INVALID) */
    unsigned reasons;  /* its LVEC_VAL_R_* bits */
    double c0, c1;     /* its bound's constants */
    double eps;        /* [-] max(eps_torque, eps_orbit), the module's */
    vr_out vo;         /* the reference's (sim_host/validity_ref.c) indicators, class, reasons, bound */
    double err_max;    /* [rad] largest angle averaged vs full over the grid */
    double worst;      /* [-] largest err / err_bound over the grid (<= 1: covered); err_bound the
                        * module's, as each prediction returns it */
    double dnu_end;    /* [rad] |nu - nu0| at the last grid point */
    double bound_end;  /* [rad] err_bound there */
    long rows;
} mc_vsample;

typedef struct {
    long n, failed, ncls[3], nreason[MC_NREASON], fa_reason[MC_NREASON];
    long ref_differs;     /* samples where the reference's class differs from the module's */
    long covered, covered_deg, big, big_flagged, flagged, false_alarm;
    double coverage;      /* VALID samples with err <= err_bound at every grid point / VALID */
    double coverage_deg;  /* the same among DEGRADED (information) */
    double sharp_p10, sharp_med, sharp_p90; /* over VALID: bound_end / err_max */
    double recall;        /* flagged / must be flagged */
    double fa_rate;       /* false alarms / flagged */
} mc_vstats;

/* Run the check on samples idx[0..n-1] (idx NULL: 0..n-1) of distribution dist. */
int mc_validity(int dist, unsigned long long seed, long n, const long *idx, int workers, mc_vsample *out);
/* 1 when the sample must be flagged (its error exceeds MC_BIG_ABS or MC_BIG_EPS eps). */
int mc_big(const mc_vsample *v);
/* Statistics over the samples for which sel (NULL: all) returns 1. */
void mc_vstats_of(const mc_vsample *s, long n, int (*sel)(const mc_vsample *), mc_vstats *st);

/* Call fn(i, ctx) for i = 0..n-1 on `workers` threads (next index under a
 * mutex). Returns 0, or -1 if no thread could be started. */
int mc_pool(long n, int workers, void (*fn)(long i, void *ctx), void *ctx);

#endif
