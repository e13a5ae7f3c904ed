/*
 * fit_run.h - lvec-sim --fit: the flight module's estimator over a telemetry
 * file (docs/cli.md, docs/estimation.md). fit_run.c is compiled once per
 * precision of the flight module: fit_run_f32 and fit_run_f64.
 */
#ifndef LVEC_FIT_RUN_H
#define LVEC_FIT_RUN_H

#include <stddef.h>

#include "scenario.h"
#include "telemetry.h"

typedef struct {
    double sigma_a0, sigma_a1; /* [N m] a priori sigmas of the scenario's a0, a1 */
    double sigma_l0;           /* [rad] a priori sigma of the scenario's l at t_start */
    int fit_a1;                /* estimate a1 as well */
} fit_opt_t;

typedef struct {
    double a0, sigma_a0;   /* [N m] the estimate (the a priori where a0 does not act) */
    double a1, sigma_a1;   /* [N m] likewise */
    double rms;            /* [rad] post-fit residual: the accepted rows against the fitted prediction */
    long n, rejected;      /* rows accepted, rows refused by the gate */
    unsigned flags;        /* LVEC_EST_F_* */
    int a0_unobs;          /* a0 does not act (F = 0): a0, sigma_a0 are the a priori */
    double kappa0, kappa1; /* [-] the fitted kappa */
} fit_out_t;

/*
 * The estimator from the scenario's initial state at t_start (lvec_init_omega)
 * with the scenario's a0 and a1 as the a priori values, then one update per
 * row. Returns 0, or 2 with one line in err: "scenario: ..." or "row K: ..."
 * (a row the estimator refuses with an error status).
 */
int fit_run_f32(const scenario_t *sc, const telem_row_t *rows, long n, const fit_opt_t *opt,
                fit_out_t *out, char *err, size_t errlen);
int fit_run_f64(const scenario_t *sc, const telem_row_t *rows, long n, const fit_opt_t *opt,
                fit_out_t *out, char *err, size_t errlen);

#endif
