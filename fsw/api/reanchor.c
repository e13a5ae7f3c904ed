/*
 * api/reanchor.c - move the anchor. Both calls form the new anchor's primary
 * quantities and rebuild the state through the path of init and restore
 * (state/build.c), from the configuration the state keeps:
 *   - lvec_*_reanchor_epoch: l propagated to t (and renormalised by the
 *     build), |L|, D and cos_lk kept;
 *   - lvec_*_reanchor_l: a measured L_O at t: its direction and |L|; D and
 *     cos_lk kept, so the polhode (F, G) is kept and kappa follows |L|.
 * Both carry the attitude (LVEC_WITH_ATTITUDE) to the new anchor: the one
 * predicted at t (for reanchor_l turned by the minimal rotation from the
 * predicted l to the measured one), with its actions (att_L, att_D) kept.
 * Either costs an init (the polhode averages are recomputed from the kept D,
 * bit-identically), and leaves nothing that drifts along a chain of
 * re-anchors: every anchor is unit, and the state is always one that a
 * checkpoint restores.
 */

/* The kept configuration and a new anchor: the build. */
static lvec_status lvec_reanchor(lvec_state_impl *s, const lvec_prim *pr)
{
    return lvec_build(s, &s->model.cfg, pr, false);
}

lvec_status LVEC_API(reanchor_epoch)(lvec_state *st, lvec_time_t t)
{
    lvec_state_impl *s;
    lvec_anomaly an;
    lvec_out out;
    lvec_prim pr;
    lvec_status rc;
    if (st == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_impl(st);
    rc = lvec_check_all(s);
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &an);
    }
    if (rc == LVEC_OK) {
        rc = lvec_eval(s, &an, &out, NULL);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    pr = s->model.prim;
    pr.t0 = t;
    pr.l_in[0] = out.l_O[0];
    pr.l_in[1] = out.l_O[1];
    pr.l_in[2] = out.l_O[2];
#if LVEC_WITH_ATTITUDE
    rc = lvec_reanchor_att(s, t, NULL, &pr);
    if (rc != LVEC_OK) {
        return rc;
    }
#endif
    return lvec_reanchor(s, &pr);
}

lvec_status LVEC_API(reanchor_l)(lvec_state *st, const lvec_real L_O[3], lvec_time_t t)
{
    lvec_state_impl *s;
    lvec_prim pr;
    lvec_status rc;
    if (st == NULL || L_O == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_impl(st);
    rc = lvec_check_all(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!lvec_all_finite(L_O, 3)) {
        return LVEC_E_NONFINITE;
    }
    if (!lvec_all_within(L_O, 3, LVEC_DOM(LVEC_LCOMP_MAX))) {
        return LVEC_E_RANGE;
    }
    pr = s->model.prim;
    pr.t0 = t;
    pr.l_in[0] = L_O[0];
    pr.l_in[1] = L_O[1];
    pr.l_in[2] = L_O[2];
    pr.L = lvec_sqrt(lvec_dot3(L_O, L_O));
    if (!(pr.L >= LVEC_DOM(LVEC_L_MIN))) {
        return LVEC_E_L_ZERO;
    }
#if LVEC_WITH_ATTITUDE
    rc = lvec_reanchor_att(s, t, L_O, &pr);
    if (rc != LVEC_OK) {
        return rc;
    }
#endif
    return lvec_reanchor(s, &pr);
}
