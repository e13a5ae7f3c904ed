/*
 * lvec_reanchor.c - move the anchor without re-running the init.
 *
 * The polhode averages (F, G, the regime) depend only on the body and on
 * D = |L|^2 / (2T), which the torque does not change to first order; they
 * are kept. Only the anchor (and, for a new |L|, kappa0 and kappa1) is
 * redone: one Kepler solve and a few multiply-adds, plus the roots of the
 * quartic when the a1 term is in use.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

lvec_status lvec_reanchor_epoch(lvec_state *st, lvec_time_t t)
{
    lvec_state s;
    lvec_anomaly an;
    lvec_out out;
    lvec_status rc;
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_anomaly_at(st, t, &an);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_eval(st, &an, &out);
    if (rc != LVEC_OK) {
        return rc;
    }
    s = *st;
    rc = lvec_anchor(&s, &an, t, out.l_O);
    if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: a1 setup cannot fail after kappa_set (docs/robustness.md) */
        return rc;
    }
    lvec_state_seal(&s);
    *st = s;
    return LVEC_OK;
}

lvec_status lvec_reanchor_l(lvec_state *st, const lvec_real L_O[3], lvec_time_t t)
{
    lvec_state s;
    lvec_anomaly an;
    lvec_real L, l_O[3];
    lvec_status rc;
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (L_O == NULL) {
        return LVEC_E_NULL;
    }
    if (lvec_vec_check(L_O, 3) != LVEC_OK) {
        return LVEC_E_NONFINITE;
    }
    if (!lvec_vec_within(L_O, 3, LVEC_LCOMP_MAX)) {
        return LVEC_E_RANGE;
    }
    L = lvec_sqrt(L_O[0] * L_O[0] + L_O[1] * L_O[1] + L_O[2] * L_O[2]);
    if (!(L >= LVEC_L_MIN)) {
        return LVEC_E_L_ZERO;
    }
    s = *st;
    s.L = L;
    rc = lvec_kappa_set(&s);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_anomaly_at(&s, t, &an);
    if (rc != LVEC_OK) {
        return rc;
    }
    l_O[0] = L_O[0] / L;
    l_O[1] = L_O[1] / L;
    l_O[2] = L_O[2] / L;
    rc = lvec_anchor(&s, &an, t, l_O);
    if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: a1 setup cannot fail after kappa_set (docs/robustness.md) */
        return rc;
    }
    lvec_state_seal(&s);
    *st = s;
    return LVEC_OK;
}
