/*
 * validity_fam.h - families of scenarios for docs/validity.md: one parameter
 * varied, everything else fixed, the averaged model (flight module, double)
 * against the full dynamics over a few orbits (host side).
 */
#ifndef LVEC_VALIDITY_FAM_H
#define LVEC_VALIDITY_FAM_H

#include "avg_run.h"
#include "scenario.h"
#include "validity_ref.h"

typedef struct {
    double I[3];     /* [kg m^2] body x, y, z */
    double lB[3];    /* direction of L in the body (normalised here) */
    double w_spin;   /* |L| / Imax [rad/s] */
    double e;        /* [-] */
    double eps;      /* orbit rate at perihelion / (|L|/Imax) */
    double f;        /* (|a0|+|a1|)(r0/rp)^2/|L| / orbit rate at perihelion */
    double a1share;  /* |a1| / (|a0| + |a1|) */
    double orbits;   /* horizon */
    int rows_orbit;
    double M0;       /* mean anomaly at t_start [rev] */
} fam_spec;

typedef struct {
    int rc;
    double err_max;
    double err_orb[8];   /* max per orbit from the anchor */
    double rate;         /* [rad/rad] least-squares slope of the per-orbit maxima, orbits 1.. */
    double c0_fit;       /* intercept of that line at dnu = 0 */
    double worst;        /* max over the grid of err / vr_bound */
    double dnu_end;      /* [rad] |nu - nu0| at the last grid point */
    vr_out vo;
    avg_info_t info;
    double *err, *nu;    /* rows (kept when keep != 0; fam_free) */
    long rows;
} fam_res;

/* The families, NULL-terminated; fam_doc[i] says what family i varies. */
extern const char *const fam_names[];
extern const char *const fam_doc[];

/* Point k of family name: fills f and the varied parameter x; returns 0, or -1 past the end. */
int fam_point(const char *name, int k, fam_spec *f, double *x);

void fam_scenario(const fam_spec *f, scenario_t *sc);
void fam_run(const scenario_t *sc, fam_res *r, int keep);
void fam_free(fam_res *r);

/* Direction of L in the body on the energy level D = I2 + sep (I3 - I1), at the point with
 * l2^2 = frac of its range (I in body order, sorted internally). */
void fam_level_point(const double I[3], double sep, double frac, double lB[3]);

/* Tab-separated rows (research output). */
void fam_print_header(void);
void fam_print(const char *name, double x, const fam_res *r);

#endif
