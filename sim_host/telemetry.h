/*
 * telemetry.h - a telemetry file of lvec-sim --fit (docs/cli.md): CSV with
 * the header t,lx,ly,lz and an optional fifth column sigma; t [s] of mission
 * time, the unit L in OXYZ, sigma [rad] the row's angular noise.
 */
#ifndef LVEC_TELEMETRY_H
#define LVEC_TELEMETRY_H

#include <stddef.h>

typedef struct {
    double t;     /* [s] mission time */
    double l[3];  /* [-] unit L in OXYZ */
    double sigma; /* [rad] angular noise per tangent axis */
} telem_row_t;

/* Accepted | |l| - 1 | of a row, and the range of sigma (the estimator's). */
#define TELEM_UNIT_TOL 1e-3
#define TELEM_SIGMA_MIN 1e-9
#define TELEM_SIGMA_MAX 0.1

/*
 * Read every row of path: the header, then rows of 4 or 5 numbers (as many
 * as the header names; empty lines are skipped); sigma_default where there
 * is no sigma column. Every row is checked: numbers, finite, times strictly
 * increasing and not before t_min, the vector unit within TELEM_UNIT_TOL,
 * sigma in [TELEM_SIGMA_MIN, TELEM_SIGMA_MAX]. Returns 0 with *rows (malloc'd,
 * the caller frees) and *n >= 1, or 2 with one line in err: "PATH: reason"
 * or "PATH: row K (line L): reason" (K counts the rows after the header).
 */
int telem_read(const char *path, double sigma_default, double t_min, telem_row_t **rows, long *n,
               char *err, size_t errlen);

#endif
