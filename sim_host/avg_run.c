/*
 * avg_run.c - the flight module over a scenario grid (compiled per precision).
 */
#include "avg_run.h"

#include <math.h>
#include <stdio.h>

#include "lvec_short.h"
#include "module_init.h"

#if LVEC_DOUBLE
#define AVG_RUN avg_run_f64
#define AVG_RUN_OPT avg_run_opt_f64
#define AVG_CFG avg_cfg_f64
#define MODULE_CFG module_cfg_f64
#define MODULE_INIT module_init_f64
#define MODULE_INIT_LT module_init_lt_f64
#else
#define AVG_RUN avg_run_f32
#define AVG_RUN_OPT avg_run_opt_f32
#define AVG_CFG avg_cfg_f32
#define MODULE_CFG module_cfg_f32
#define MODULE_INIT module_init_f32
#define MODULE_INIT_LT module_init_lt_f32
#endif

#if LVEC_DOUBLE
/* module_time_ms (module_init.h) as an exported function, for the ground library */
long long avg_time_ms(double t_s)
{
    return module_time_ms(t_s);
}

const char *avg_status_key(lvec_status s)
{
    switch (s) {
    case LVEC_E_INERTIA: return "inertia: moments must be > 0";
    case LVEC_E_TRIANGLE: return "inertia: moments violate the triangle inequality";
    case LVEC_E_L_ZERO: return "omega: zero angular momentum";
    case LVEC_E_ENERGY: return "omega: kinetic energy inconsistent with the inertia";
    case LVEC_E_ECC: return "e: must be in [0, 1)";
    case LVEC_E_P: return "p: must be > 0";
    case LVEC_E_MU: return "mu: must be > 0";
    case LVEC_E_R0: return "r0: must be > 0";
    case LVEC_E_TIME: return "t_start: time out of the module's range";
    case LVEC_E_QUAT: return "q_BO: not a unit quaternion";
    case LVEC_E_RANGE: return "a0: derived quantity (kappa0, kappa1 or mean motion) out of range";
    case LVEC_E_PERIOD: return "p: orbital period out of the module's range (1 ms .. 146 years)";
    case LVEC_E_NONFINITE: return "scenario: value not representable in this precision";
    default: return "scenario: rejected by the flight module";
    }
}
#endif

/* The flight module's inputs of a scenario (module_init.c), under the name the
 * ground library exports (sim_host/ground.h). */
void AVG_CFG(const scenario_t *sc, lvec_cfg *cfg, lvec_real w[3], lvec_real q[4])
{
    MODULE_CFG(sc, cfg, w, q);
}

int AVG_RUN(const scenario_t *sc, avg_row_fn fn, void *ctx, avg_info_t *info, char *err,
            size_t errlen)
{
    return AVG_RUN_OPT(sc, NULL, fn, ctx, info, err, errlen);
}

/* The attitude and illumination columns of row r at t (NaN where not asked for or refused);
 * the first refusal and the count in info. */
static void att_cols(const lvec_state *st, lvec_time_t t, const avg_opt_t *opt, avg_row_t *r,
                     avg_info_t *info)
{
    int i;
    for (i = 0; i < 4; i++) {
        r->q_BO[i] = NAN;
    }
    for (i = 0; i < 3; i++) {
        r->omega_B[i] = NAN;
    }
    r->cos_eps_mean = r->cos_eps_min = r->cos_eps_max = NAN;
    if (opt == NULL) {
        return;
    }
    if (opt->attitude) {
        lvec_att att;
        lvec_status s = lvec_predict_attitude(st, t, &att);
        if (s == LVEC_OK) {
            for (i = 0; i < 4; i++) {
                r->q_BO[i] = (double)att.q_BO[i];
            }
            for (i = 0; i < 3; i++) {
                r->omega_B[i] = (double)att.omega_B[i];
            }
        } else if (info != NULL) {
            info->att_status = info->att_nan_rows == 0 ? s : info->att_status;
            info->att_nan_rows++;
        }
    }
    if (opt->illum) {
        lvec_illum_stat ill;
        lvec_status s = lvec_illum(st, t, &ill);
        if (s == LVEC_OK) {
            r->cos_eps_mean = (double)ill.cos_eps_mean;
            r->cos_eps_min = (double)ill.cos_eps_min;
            r->cos_eps_max = (double)ill.cos_eps_max;
        } else if (info != NULL) {
            info->ill_status = info->ill_nan_rows == 0 ? s : info->ill_status;
            info->ill_nan_rows++;
        }
    }
}

int AVG_RUN_OPT(const scenario_t *sc, const avg_opt_t *opt, avg_row_fn fn, void *ctx,
                avg_info_t *info, char *err, size_t errlen)
{
    lvec_cfg cfg;
    lvec_state st;
    lvec_out out;
    lvec_angles ang;
    lvec_diagnostics dg;
    lvec_status rc;
    long n = scenario_rows(sc), k;
    int i;
    rc = (opt != NULL && opt->init_lt) ? MODULE_INIT_LT(sc, &cfg, &st) : MODULE_INIT(sc, &cfg, &st);
    if (rc != LVEC_OK) {
        snprintf(err, errlen, "%s (%s)", avg_status_key(rc), lvec_status_name(rc));
        return 2;
    }
    /* pre-flight: both ends of the grid must be predictable, so no partial CSV */
    if (lvec_predict(&st, module_time_ms(sc->t_end), &out) != LVEC_OK) {
        snprintf(err, errlen, "t_end: beyond the module's time range from t_start (re-anchor)");
        return 2;
    }
    if (lvec_diag(&st, &dg) != LVEC_OK) {
        snprintf(err, errlen, "scenario: telemetry of the flight module's state failed");
        return 2;
    }
    if (info != NULL) {
        info->F = (double)dg.F;
        info->G = (double)dg.G;
        info->kappa0 = (double)dg.kappa0;
        info->k2 = (double)dg.k2;
        info->sep = (double)dg.sep;
        info->t_nut = (double)dg.t_nut;
        info->regime = dg.regime;
        info->flags = dg.flags;
        info->validity = dg.validity;
        info->reasons = dg.reasons;
        info->c0 = (double)dg.c0;
        info->c1 = (double)dg.c1;
        info->kappa1 = (double)dg.kappa1;
        info->eps_torque = (double)dg.eps_torque;
        info->eps_orbit = (double)dg.eps_orbit;
        info->eps_nut = (double)dg.eps_nut;
        info->eps_res = (double)dg.eps_res;
        info->res = (double)dg.res;
        info->sep_margin = (double)dg.sep_margin;
        info->W = (double)dg.W;
        info->S = (double)dg.S;
        info->att_status = LVEC_OK;
        info->ill_status = LVEC_OK;
        info->att_nan_rows = 0;
        info->ill_nan_rows = 0;
    }
    for (k = 0; k < n; k++) {
        avg_row_t r;
        double t = sc->t_start + (double)k * sc->dt;
        rc = lvec_predict_angles(&st, module_time_ms(t), &out, &ang);
        if (rc != LVEC_OK) {
            snprintf(err, errlen, "t_end: prediction failed at t = %.17g (%s)", t,
                     lvec_status_name(rc));
            return 2;
        }
        r.t = t;
        r.nu = (double)out.nu;
        for (i = 0; i < 3; i++) {
            r.l_O[i] = (double)out.l_O[i];
        }
        r.rho = (double)ang.rho;
        r.sigma = (double)ang.sigma;
        r.chi = (double)ang.chi;
        r.eps_L = (double)ang.eps_L;
        r.R = (double)out.R;
        r.rev = (long)out.rev;
        r.validity = (int)dg.validity;
        r.err_bound = (double)out.err_bound;
        att_cols(&st, module_time_ms(t), opt, &r, info);
        if (fn(&r, ctx) != 0) {
            snprintf(err, errlen, "output: write failed");
            return 2;
        }
    }
    return 0;
}
