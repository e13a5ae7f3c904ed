/*
 * lvec_init.c - the two ways to initialise a state.
 *
 * Both build the complete state in a local copy and store it into the
 * caller's object only on success, so a failed init leaves *st as it was.
 */
#include "lvec_internal.h"
#include "lvec_math.h"
#include "lvec_phase.h"
#include "lvec_polhode.h"

/* 1 / (2 pi 1000): [rev/ms] per [rad/s] */
#define REV_MS_PER_RAD_S LVEC_R(1.59154943091895335768883763372514362e-4)

static lvec_status init_common(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                               lvec_real T, lvec_real cos_lz, lvec_time_t t0)
{
    lvec_state s = {0};
    lvec_polhode ph;
    lvec_real L, n, e2c, sp, sm, imax;
    lvec_status rc;

    rc = lvec_cfg_check(cfg);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_l_norm(L_O, &L);
    if (rc != LVEC_OK) {
        return rc;
    }
    /* T >= L^2/(2 Imax) is required (lvec_polhode_avg checks it to rounding);
     * refusing T < L^2/(4 Imax) here keeps L/T, D finite */
    imax = (cfg->inertia_B[0] > cfg->inertia_B[1]) ? cfg->inertia_B[0] : cfg->inertia_B[1];
    imax = (cfg->inertia_B[2] > imax) ? cfg->inertia_B[2] : imax;
    if (!(T > LVEC_R(0.0)) || !(T >= L * (L / (LVEC_R(4.0) * imax)))) {
        return LVEC_E_ENERGY;
    }
    rc = lvec_polhode_avg(cfg->inertia_B, L, T, cos_lz, cfg->sep_tol, &ph);
    if (rc != LVEC_OK) {
        return rc;
    }
    /* orbit: n = sqrt(mu/p)/p (1 - e^2)^(3/2) [rad/s] */
    e2c = (LVEC_R(1.0) - cfg->e) * (LVEC_R(1.0) + cfg->e);
    n = lvec_sqrt(cfg->mu / cfg->p) / cfg->p * e2c * lvec_sqrt(e2c);
    if (!lvec_finite(n) || !(n > LVEC_R(0.0))) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_RANGE;
    }
    if (cfg->period_ns != 0u) {
        /* integer period: exact rate; it must describe the same orbit */
        lvec_real ratio = n * ((lvec_real)cfg->period_ns * LVEC_R(1.0e-9)) / LVEC_2PI;
        if (!lvec_phase_rate_period(cfg->period_ns, &s.rate_hi, &s.rate_lo) ||
            !(lvec_abs(ratio - LVEC_R(1.0)) <= LVEC_R(1.0e-3))) {
            return LVEC_E_PERIOD;
        }
    } else if (!lvec_phase_rate(n * REV_MS_PER_RAD_S, &s.rate_hi, &s.rate_lo)) {
        return LVEC_E_RANGE;
    }
    sp = lvec_sqrt(cfg->p);
    sm = lvec_sqrt(cfg->mu);
    /* in [1e-20, 1e33] over the domain of r0, p, mu (lvec_internal.h) */
    s.kscale = (cfg->r0 / sp) * (cfg->r0 / sm);
    s.t_peri = cfg->t_peri;
    s.e = cfg->e;
    s.p = cfg->p;
    s.sq1pe = lvec_sqrt(LVEC_R(1.0) + cfg->e);
    s.sq1me = lvec_sqrt(LVEC_R(1.0) - cfg->e);
    s.inertia_B[0] = cfg->inertia_B[0];
    s.inertia_B[1] = cfg->inertia_B[1];
    s.inertia_B[2] = cfg->inertia_B[2];
    s.a0 = cfg->a0;
    s.a1 = cfg->a1;
    s.L = L;
    s.D = L * (L / (LVEC_R(2.0) * T));
    s.F = ph.F;
    s.G = ph.G;
    s.k2 = ph.k2;
    s.sep = ph.sep;
    s.t_nut = ph.t_nut;
    s.regime = ph.regime;
    s.flags = ph.flags;
    s.sun_nu_tol = cfg->sun_nu_tol;
    s.sun_unit_tol = cfg->sun_unit_tol;
    return lvec_restart(&s, st, L_O, L, t0);
}

lvec_status lvec_init_lt(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                         lvec_real T, lvec_real cos_lz, lvec_time_t t0)
{
    lvec_real v[5];
    if (st == NULL || cfg == NULL || L_O == NULL) {
        return LVEC_E_NULL;
    }
    v[0] = L_O[0];
    v[1] = L_O[1];
    v[2] = L_O[2];
    v[3] = T;
    v[4] = cos_lz;
    if (lvec_vec_check(v, 5) != LVEC_OK) {
        return LVEC_E_NONFINITE;
    }
    if (!(cos_lz >= LVEC_R(-1.0)) || !(cos_lz <= LVEC_R(1.0))) {
        return LVEC_E_COSZ;
    }
    return init_common(st, cfg, L_O, T, cos_lz, t0);
}

lvec_status lvec_init_omega(lvec_state *st, const lvec_cfg *cfg, const lvec_real omega_B[3],
                            const lvec_real q_BO[4], lvec_time_t t0)
{
    lvec_real q[4], qn, L_B[3], L_O[3], T, L, w, x, y, z;
    lvec_status rc;
    int i;
    if (st == NULL || cfg == NULL || omega_B == NULL || q_BO == NULL) {
        return LVEC_E_NULL;
    }
    if (lvec_vec_check(omega_B, 3) != LVEC_OK || lvec_vec_check(q_BO, 4) != LVEC_OK) {
        return LVEC_E_NONFINITE;
    }
    rc = lvec_cfg_check(cfg);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!lvec_vec_within(omega_B, 3, LVEC_OMEGA_MAX)) {
        return LVEC_E_RANGE;
    }
    if (!lvec_vec_within(q_BO, 4, LVEC_UNIT_MAX)) {
        return LVEC_E_QUAT;
    }
    qn = lvec_sqrt(q_BO[0] * q_BO[0] + q_BO[1] * q_BO[1] + q_BO[2] * q_BO[2] + q_BO[3] * q_BO[3]);
    if (!(lvec_abs(qn - LVEC_R(1.0)) <= cfg->quat_unit_tol)) {
        return LVEC_E_QUAT;
    }
    for (i = 0; i < 4; i++) { /* bound: 4 */
        q[i] = q_BO[i] / qn;
    }
    for (i = 0; i < 3; i++) { /* bound: 3 */
        L_B[i] = cfg->inertia_B[i] * omega_B[i];
    }
    T = LVEC_R(0.5) * (L_B[0] * omega_B[0] + L_B[1] * omega_B[1] + L_B[2] * omega_B[2]);
    L = lvec_sqrt(L_B[0] * L_B[0] + L_B[1] * L_B[1] + L_B[2] * L_B[2]);
    if (!(L >= LVEC_L_MIN)) {
        return LVEC_E_L_ZERO;
    }
    /* v_O = q v_B q*, q = (w, x, y, z) scalar first */
    w = q[0];
    x = q[1];
    y = q[2];
    z = q[3];
    L_O[0] = (LVEC_R(1.0) - LVEC_R(2.0) * (y * y + z * z)) * L_B[0] +
             LVEC_R(2.0) * (x * y - w * z) * L_B[1] + LVEC_R(2.0) * (x * z + w * y) * L_B[2];
    L_O[1] = LVEC_R(2.0) * (x * y + w * z) * L_B[0] +
             (LVEC_R(1.0) - LVEC_R(2.0) * (x * x + z * z)) * L_B[1] +
             LVEC_R(2.0) * (y * z - w * x) * L_B[2];
    L_O[2] = LVEC_R(2.0) * (x * z - w * y) * L_B[0] + LVEC_R(2.0) * (y * z + w * x) * L_B[1] +
             (LVEC_R(1.0) - LVEC_R(2.0) * (x * x + y * y)) * L_B[2];
    return init_common(st, cfg, L_O, T, L_B[2] / L, t0);
}
