/*
 * avg_run.h - run the flight module (averaged model) over a scenario grid.
 * avg_run.c is compiled twice, once per precision of the flight module:
 * avg_run_f32 and avg_run_f64.
 */
#ifndef LVEC_AVG_RUN_H
#define LVEC_AVG_RUN_H

#include <stddef.h>

#include "scenario.h"

/* Columns of one averaged row, after t. */
#define AVG_NCOL 10
#define AVG_HEADER "t,nu,lx,ly,lz,rho,sigma,chi,eps_L,R,rev"

typedef struct {
    double t;        /* [s] */
    double nu;       /* [rad] continuous */
    double l_O[3];   /* [-] */
    double rho, sigma, chi, eps_L; /* [rad] */
    double R;        /* [m] */
    long rev;        /* [rev] */
} avg_row_t;

typedef struct {
    double F, G, kappa0, k2, sep, t_nut; /* from the module's state */
    unsigned regime, flags;
} avg_info_t;

typedef int (*avg_row_fn)(const avg_row_t *row, void *ctx);

/* Returns 0, or 2 with "key: reason" in err (no row emitted then). */
int avg_run_f32(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);
int avg_run_f64(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
                size_t errlen);

#endif
