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
    /* The attitude and the illumination of the torque axis (lvec-sim --attitude, --illum);
     * NaN where not asked for or not available. */
    double q_BO[4];      /* [-] attitude, body -> OXYZ, scalar first */
    double omega_B[3];   /* [rad/s] body rate in the body frame */
    double cos_eps_mean; /* [-] cos eps = k_O . e_r over the tumbling cycle: mean */
    double cos_eps_min;  /* [-] least */
    double cos_eps_max;  /* [-] largest */
} avg_row_t;

/* What avg_run_opt adds to the plain run (lvec-sim --init, --attitude, --illum). */
typedef struct {
    int init_lt;   /* 1: the state from module_init_lt (L and T, no attitude); 0: module_init */
    int attitude;  /* 1: q_BO, omega_B of each row from lvec_*_predict_attitude */
    int illum;     /* 1: cos_eps_* of each row from lvec_*_illum */
} avg_opt_t;

typedef struct {
    double F, G, kappa0, k2, sep, t_nut; /* from the module's state */
    unsigned regime, flags;
    /* the module's validity (lvec_*_diag, docs/validity.md) */
    unsigned validity, reasons;
    double c0, c1, kappa1, eps_torque, eps_orbit, eps_nut, eps_res, res, sep_margin, W, S;
    /* avg_run_opt: the first status other than LVEC_OK of lvec_*_predict_attitude and of
     * lvec_*_illum (LVEC_OK: none), and the rows whose columns are NaN for it */
    lvec_status att_status, ill_status;
    long att_nan_rows, ill_nan_rows;
} avg_info_t;

typedef int (*avg_row_fn)(const avg_row_t *row, void *ctx);

/* Returns 0, or 2 with "key: reason" in err (no row emitted then). */
int avg_run_f32(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);
int avg_run_f64(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);

/* avg_run with the options of opt (NULL: none, the same rows as avg_run). A status of the
 * attitude or the illumination call other than LVEC_OK does not stop the run: the row's
 * columns are NaN and info counts it. */
int avg_run_opt_f32(const scenario_t *sc, const avg_opt_t *opt, avg_row_fn fn, void *ctx,
                    avg_info_t *info, char *err, size_t errlen);
int avg_run_opt_f64(const scenario_t *sc, const avg_opt_t *opt, avg_row_fn fn, void *ctx,
                    avg_info_t *info, char *err, size_t errlen);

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
