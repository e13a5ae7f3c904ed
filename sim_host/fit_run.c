/*
 * fit_run.c - lvec-sim --fit (see fit_run.h), compiled per precision.
 */
#include "fit_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "lvec_short.h"
#include "module_init.h"

#if LVEC_DOUBLE
#define FIT_RUN fit_run_f64
#define MODULE_INIT module_init_f64
#else
#define FIT_RUN fit_run_f32
#define MODULE_INIT module_init_f32
#endif

/* Angle [rad] between the unit a and b. */
static double angle(const double a[3], const lvec_real b[3])
{
    const double bx = (double)b[0], by = (double)b[1], bz = (double)b[2];
    const double cx = a[1] * bz - a[2] * by, cy = a[2] * bx - a[0] * bz, cz = a[0] * by - a[1] * bx;
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), a[0] * bx + a[1] * by + a[2] * bz);
}

int FIT_RUN(const scenario_t *sc, const telem_row_t *rows, long n, const fit_opt_t *opt,
            fit_out_t *out, char *err, size_t errlen)
{
    lvec_cfg cfg;
    lvec_state st, st2;
    lvec_est e;
    lvec_est_cfg ec;
    lvec_est_out o;
    lvec_status rc;
    unsigned char *used;
    double ss = 0.0;
    long k;
    rc = MODULE_INIT(sc, &cfg, &st);
    if (rc != LVEC_OK) {
        snprintf(err, errlen, "scenario: refused by the flight module (%s)", lvec_status_name(rc));
        return 2;
    }
    (void)lvec_est_cfg_defaults(&ec);
    ec.a0 = (lvec_real)sc->a0;
    ec.a1 = (lvec_real)sc->a1;
    ec.sigma_a0 = (lvec_real)opt->sigma_a0;
    ec.sigma_a1 = (lvec_real)opt->sigma_a1;
    ec.sigma_l0 = (lvec_real)opt->sigma_l0;
    ec.estimate_a1 = opt->fit_a1 ? 1u : 0u;
    rc = lvec_est_init(&e, &st, &ec);
    if (rc != LVEC_OK) {
        snprintf(err, errlen, "scenario: the estimator refuses the a priori a0, a1 and their sigmas (%s)",
                 lvec_status_name(rc));
        return 2;
    }
    used = calloc((size_t)n, 1);
    if (used == NULL) {
        snprintf(err, errlen, "out of memory");
        return 2;
    }
    out->n = 0;
    out->rejected = 0;
    for (k = 0; k < n; k++) {
        const lvec_real y[3] = {(lvec_real)rows[k].l[0], (lvec_real)rows[k].l[1], (lvec_real)rows[k].l[2]};
        rc = lvec_est_update(&e, module_time_ms(rows[k].t), y, (lvec_real)rows[k].sigma);
        if (rc == LVEC_OK) {
            used[k] = 1u;
            out->n++;
        } else if (rc == LVEC_REJECTED) {
            out->rejected++;
        } else {
            snprintf(err, errlen, "row %ld: the estimator refuses it (%s)", k + 1, lvec_status_name(rc));
            free(used);
            return 2;
        }
    }
    if (lvec_est_get(&e, &o) != LVEC_OK || lvec_est_state(&e, &st, &st2) != LVEC_OK) {
        snprintf(err, errlen, "scenario: the fitted torque is outside the module's range");
        free(used);
        return 2;
    }
    /* the post-fit residual: every accepted row against the fitted prediction */
    for (k = 0; k < n; k++) {
        lvec_out p;
        if (used[k] && lvec_predict(&st2, module_time_ms(rows[k].t), &p) == LVEC_OK) {
            const double a = angle(rows[k].l, p.l_O);
            ss += a * a;
        }
    }
    free(used);
    out->rms = (out->n > 0) ? sqrt(ss / (double)out->n) : 0.0;
    out->flags = o.flags;
    out->a0_unobs = (o.flags & LVEC_EST_F_A0_UNOBS) != 0u;
    out->kappa0 = (double)o.kappa0;
    out->kappa1 = (double)o.kappa1;
    /* where the torque does not act, what is known of it is the a priori */
    out->a0 = ((o.flags & LVEC_EST_F_A0_UNOBS) != 0u) ? sc->a0 : (double)o.a0;
    out->sigma_a0 = ((o.flags & LVEC_EST_F_A0_UNOBS) != 0u) ? opt->sigma_a0 : (double)o.sigma_a0;
    out->a1 = ((o.flags & LVEC_EST_F_A1) != 0u) ? (double)o.a1 : sc->a1;
    out->sigma_a1 = ((o.flags & LVEC_EST_F_A1) != 0u) ? (double)o.sigma_a1 : opt->sigma_a1;
    return 0;
}
