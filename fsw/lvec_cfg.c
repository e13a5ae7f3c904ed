/*
 * lvec_cfg.c - configuration defaults and validation.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

lvec_status lvec_cfg_defaults(lvec_cfg *cfg)
{
    lvec_cfg z = {{LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)},
                  LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0),
                  0, LVEC_R(1.0e-3), LVEC_R(0.01), LVEC_R(1.0e-3), LVEC_R(1.0e-3), 0u};
    if (cfg == NULL) {
        return LVEC_E_NULL;
    }
    *cfg = z;
    return LVEC_OK;
}

bool lvec_vec_within(const lvec_real *v, int n, lvec_real m)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 4 at every call site */
        if (!(lvec_abs(v[i]) <= m)) {
            return false;
        }
    }
    return true;
}

lvec_status lvec_vec_check(const lvec_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 13 at every call site */
        if (!lvec_finite(v[i])) {
            return LVEC_E_NONFINITE;
        }
    }
    return LVEC_OK;
}

lvec_status lvec_cfg_check(const lvec_cfg *cfg)
{
    const lvec_real *I;
    lvec_real f[13];
    if (cfg == NULL) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_NULL;
    }
    I = cfg->inertia_B;
    f[0] = I[0];
    f[1] = I[1];
    f[2] = I[2];
    f[3] = cfg->a0;
    f[4] = cfg->a1;
    f[5] = cfg->r0;
    f[6] = cfg->mu;
    f[7] = cfg->p;
    f[8] = cfg->e;
    f[9] = cfg->sep_tol; /* each on its own: a sum of them could be Inf - Inf */
    f[10] = cfg->sun_nu_tol;
    f[11] = cfg->sun_unit_tol;
    f[12] = cfg->quat_unit_tol;
    if (lvec_vec_check(f, 13) != LVEC_OK) {
        return LVEC_E_NONFINITE;
    }
    if (!(I[0] >= LVEC_INERTIA_MIN) || !(I[1] >= LVEC_INERTIA_MIN) ||
        !(I[2] >= LVEC_INERTIA_MIN) || !(I[0] <= LVEC_INERTIA_MAX) ||
        !(I[1] <= LVEC_INERTIA_MAX) || !(I[2] <= LVEC_INERTIA_MAX)) {
        return LVEC_E_INERTIA;
    }
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1]) {
        return LVEC_E_TRIANGLE;
    }
    if (!(cfg->e >= LVEC_R(0.0)) || !(cfg->e < LVEC_R(1.0))) {
        return LVEC_E_ECC;
    }
    if (!(cfg->p >= LVEC_DIST_MIN) || !(cfg->p <= LVEC_DIST_MAX)) {
        return LVEC_E_P;
    }
    if (!(cfg->mu >= LVEC_MU_MIN) || !(cfg->mu <= LVEC_MU_MAX)) {
        return LVEC_E_MU;
    }
    if (!(cfg->r0 >= LVEC_DIST_MIN) || !(cfg->r0 <= LVEC_DIST_MAX)) {
        return LVEC_E_R0;
    }
    if (!(lvec_abs(cfg->a0) <= LVEC_TORQUE_MAX) || !(lvec_abs(cfg->a1) <= LVEC_TORQUE_MAX)) {
        return LVEC_E_RANGE;
    }
    if (!(cfg->sep_tol >= LVEC_R(0.0)) || !(cfg->sep_tol < LVEC_R(1.0)) ||
        !(cfg->sun_nu_tol >= LVEC_R(0.0)) || !(cfg->sun_nu_tol <= LVEC_PI) ||
        !(cfg->sun_unit_tol >= LVEC_R(0.0)) || !(cfg->sun_unit_tol < LVEC_R(0.5)) ||
        !(cfg->quat_unit_tol >= LVEC_R(0.0)) || !(cfg->quat_unit_tol < LVEC_R(0.5))) {
        return LVEC_E_TOL;
    }
    return LVEC_OK;
}

const char *lvec_status_name(lvec_status s)
{
    static const char *const names[] = {
        "LVEC_OK",       "LVEC_E_NULL",        "LVEC_E_NONFINITE", "LVEC_E_INERTIA",
        "LVEC_E_TRIANGLE", "LVEC_E_L_ZERO",    "LVEC_E_ENERGY",    "LVEC_E_ECC",
        "LVEC_E_P",      "LVEC_E_MU",          "LVEC_E_R0",        "LVEC_E_SUN",
        "LVEC_E_TIME",   "LVEC_E_UNSUPPORTED", "LVEC_E_QUAT",      "LVEC_E_STATE",
        "LVEC_E_AMBIGUOUS", "LVEC_E_RANGE",    "LVEC_E_TOL",       "LVEC_E_COSZ",
        "LVEC_E_PERIOD", "LVEC_E_CORRUPT"};
    unsigned i = (unsigned)s;
    return (i < sizeof names / sizeof names[0]) ? names[i] : "LVEC_E_UNKNOWN";
}
