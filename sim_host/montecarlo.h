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

#endif
