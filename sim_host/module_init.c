/*
 * module_init.c - a scenario's configuration and initial state of the flight
 * module (see module_init.h), compiled per precision.
 */
#include "module_init.h"

#include <math.h>

#include "full_model.h"
#include "lvec_short.h"

#if LVEC_DOUBLE
#define MODULE_INIT module_init_f64
#define MODULE_INIT_LT module_init_lt_f64
#define MODULE_CFG module_cfg_f64
#else
#define MODULE_INIT module_init_f32
#define MODULE_INIT_LT module_init_lt_f32
#define MODULE_CFG module_cfg_f32
#endif

void MODULE_CFG(const scenario_t *sc, lvec_cfg *cfg, lvec_real w[3], lvec_real q[4])
{
    int i;
    double J[3][3];
    /* the scenario's tensor (diag(inertia_B) when given as moments, or when a
     * caller filled only inertia_B); k_B as given (zero: body z) */
    scenario_J(sc, J);
    lvec_cfg_defaults(cfg);
    cfg->inertia_off_B[0] = (lvec_real)J[0][1];
    cfg->inertia_off_B[1] = (lvec_real)J[0][2];
    cfg->inertia_off_B[2] = (lvec_real)J[1][2];
    for (i = 0; i < 3; i++) {
        cfg->inertia_B[i] = (lvec_real)J[i][i];
        cfg->k_B[i] = (lvec_real)sc->k_B[i];
        w[i] = (lvec_real)sc->omega_B[i];
    }
    for (i = 0; i < 4; i++) {
        q[i] = (lvec_real)sc->q_BO[i];
    }
    cfg->a0 = (lvec_real)sc->a0;
    cfg->a1 = (lvec_real)sc->a1;
    cfg->r0 = (lvec_real)sc->r0;
    cfg->mu = (lvec_real)sc->mu;
    cfg->p = (lvec_real)sc->p;
    cfg->e = (lvec_real)sc->e;
    cfg->t_peri = module_time_ms(sc->t_peri);
    /* the anomalistic period, computed here in double, as ground would upload it */
    {
        double mm = sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5);
        double P = 2.0 * M_PI / mm * 1e9;
        cfg->period_ns = (P > 1e6 && P < 4.0e18) ? (uint64_t)llround(P) : 0u;
    }
}

lvec_status MODULE_INIT(const scenario_t *sc, lvec_cfg *cfg, lvec_state *st)
{
    lvec_real w[3], q[4];
    MODULE_CFG(sc, cfg, w, q);
    return lvec_init_omega(st, cfg, w, q, module_time_ms(sc->t_start));
}

lvec_status MODULE_INIT_LT(const scenario_t *sc, lvec_cfg *cfg, lvec_state *st)
{
    lvec_real w[3], q[4], L_O[3];
    double L_B[3], L_O_d[3], k_B[3], T_J = 0.0, L_abs, cos_lk;
    int i;
    MODULE_CFG(sc, cfg, w, q);
    scenario_L_B(sc, L_B);
    scenario_k(sc, k_B);
    full_quat_rotate(sc->q_BO, L_B, L_O_d);
    L_abs = sqrt(L_B[0] * L_B[0] + L_B[1] * L_B[1] + L_B[2] * L_B[2]);
    for (i = 0; i < 3; i++) {
        T_J += 0.5 * sc->omega_B[i] * L_B[i];
        L_O[i] = (lvec_real)L_O_d[i];
    }
    cos_lk = L_abs > 0.0 ? (L_B[0] * k_B[0] + L_B[1] * k_B[1] + L_B[2] * k_B[2]) / L_abs : 0.0;
    return lvec_init_lt(st, cfg, L_O, (lvec_real)T_J, (lvec_real)cos_lk, module_time_ms(sc->t_start));
}
