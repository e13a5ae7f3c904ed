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
    lvec_real L;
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
    rc = lvec_l_norm(L_O, &L);
    if (rc != LVEC_OK) {
        return rc;
    }
    s = *st;
    s.L = L;
    return lvec_restart(&s, st, L_O, L, t);
}
