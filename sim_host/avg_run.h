/*
 * avg_run.h - run the flight module (averaged model) over a scenario grid.
 * avg_run.c is compiled twice, once per precision of the flight module:
 * avg_run_f32 and avg_run_f64.
 */
#ifndef LVEC_AVG_RUN_H
#define LVEC_AVG_RUN_H

#include <stddef.h>

#include "lvec.h"
#include "scenario.h"

/* Columns of one averaged row, after t. */
#define AVG_NCOL 12
/* The columns of an averaged run: the prediction, then the module's validity class and
 * err_bound [rad] (docs/validity.md); the compare CSV puts those two last. */
#define AVG_HEADER_BASE "t,nu,lx,ly,lz,rho,sigma,chi,eps_L,R,rev"
#define AVG_HEADER AVG_HEADER_BASE ",validity,err_bound"

typedef struct {
    double t;        /* [s] */
    double nu;       /* [rad] continuous */
    double l_O[3];   /* [-] */
    double rho, sigma, chi, eps_L; /* [rad] */
    double R;        /* [m] */
    long rev;        /* [rev] */
    int validity;    /* the module's lvec_validity_class of the anchor (-1: not the module's row) */
    double err_bound; /* [rad] the module's error bound (docs/validity.md); NaN: not the module's row */
} avg_row_t;

typedef struct {
    double F, G, kappa0, k2, sep, t_nut; /* from the module's state */
    unsigned regime, flags;
    /* the module's validity (lvec_*_diag, docs/validity.md) */
    unsigned validity, reasons;
    double c0, c1, kappa1, eps_torque, eps_orbit, eps_nut, eps_res, res, sep_margin, W, S;
} avg_info_t;

typedef int (*avg_row_fn)(const avg_row_t *row, void *ctx);

/* Returns 0, or 2 with "key: reason" in err (no row emitted then). */
int avg_run_f32(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);
int avg_run_f64(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);

/* The flight module's inputs of a scenario, as the runs above pass them:
 * the configuration (the period in ns computed in double, as ground would
 * upload it), the body rate and the attitude; the epoch is avg_time_ms(t_start). */
void avg_cfg_f32(const scenario_t *sc, lvec_f32_cfg *cfg, float w[3], float q[4]);
void avg_cfg_f64(const scenario_t *sc, lvec_f64_cfg *cfg, double w[3], double q[4]);

/* Mission time [ms] of a time in seconds (rounded to the nearest ms). */
long long avg_time_ms(double t_s);

/* What a status of the module's init means for a scenario: "KEY: reason". */
const char *avg_status_key(lvec_status s);

#endif
