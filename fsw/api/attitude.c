/*
 * api/attitude.c - the body's attitude and the illumination statistics at a
 * mission time, and the re-anchoring of the attitude's phases
 * (docs/attitude.md).
 *
 * A prediction of the attitude is a prediction of l (api/predict.c: the
 * anomaly at t, the a0 rotation and its phase), then the frame of the
 * averaged L there (model/att_frame.c) and the torque-free attitude at the
 * anchor's phases advanced to t in fixed point (model/attitude.c). It reads
 * the core and the attitude block and checks both. The illumination
 * statistics need l(t) and the illumination block only.
 *
 * With LVEC_WITH_ATTITUDE 0 the three calls return LVEC_E_UNSUPPORTED.
 */

#if LVEC_WITH_ATTITUDE
/* The attitude at mission time t, anomaly an, into *att, after the checks of
 * the blocks it reads. LVEC_OK, the block's status (no attitude known),
 * LVEC_E_TIME; *att and *out written only on LVEC_OK (*out: l at t). */
static LVEC_HOT lvec_status lvec_att_at(const lvec_state_impl *s, lvec_time_t t, const lvec_anomaly *an,
                                        lvec_att *att, lvec_out *out)
{
    const lvec_attblk *a = &s->att;
    lvec_where w;
    lvec_real q_OF[4];
    uint64_t dpq, dxq;
    int64_t dt;
    lvec_status rc;
    if (a->status != (uint32_t)LVEC_OK) {
        return (lvec_status)a->status;
    }
    if (!lvec_time_diff(t, a->t0, &dt)) {
        return LVEC_E_TIME;
    }
    rc = lvec_eval_at(s, an, out, NULL, &w);
    if (rc != LVEC_OK) {
        return rc;
    }
    lvec_att_frame_at(a, &s->core, w.dN, w.d, an->cos_nu, an->sin_nu, w.cs[0], w.cs[1], q_OF, &dpq, &dxq);
    lvec_att_eval(a, a->x0 + lvec_phase_frac(a->wx_hi, a->wx_lo, dt) + dxq,
                  lvec_phase_frac(a->wp_hi, a->wp_lo, dt) + dpq, q_OF, att);
    return LVEC_OK;
}

lvec_status LVEC_API(predict_attitude)(const lvec_state *st, lvec_time_t t, lvec_att *att)
{
    const lvec_state_impl *s;
    lvec_anomaly an;
    lvec_out out;
    lvec_status rc;
    if (st == NULL || att == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_att(s);
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &an);
    }
    if (rc == LVEC_OK) {
        rc = lvec_att_at(s, t, &an, att, &out);
    }
    return rc;
}

lvec_status LVEC_API(illum)(const lvec_state *st, lvec_time_t t, lvec_illum_stat *ill)
{
    const lvec_state_impl *s;
    lvec_anomaly an;
    lvec_out out;
    lvec_real c[3];
    lvec_status rc;
    if (st == NULL || ill == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_illum(s);
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &an);
    }
    if (rc == LVEC_OK) {
        rc = lvec_eval(s, &an, &out, c);
    }
    if (rc == LVEC_OK) {
        /* l . e_r is l's e_r component in the turning frame */
        lvec_illum_of(&s->illum, c[2], ill);
    }
    return rc;
}

/*
 * The anchor's attitude of a re-anchor at t into pr: the attitude predicted
 * there, turned by the minimal rotation from the predicted l to l_new (a
 * measured direction; NULL: the prediction's own), with the attitude's
 * actions kept. A state without an attitude, or an l_new within 1e-3 rad of
 * the prediction's antipode (a measurement of another motion), gives an
 * anchor without one. At the anchor's own epoch the anchor's attitude and
 * l are taken as they are stored, so that lvec_*_est_state from a state
 * it made rebuilds the same bytes (a re-anchor there keeps the attitude
 * exactly; its l, propagated and renormalised, may move by an ulp).
 * LVEC_OK or LVEC_E_TIME.
 */
static LVEC_COLD lvec_status lvec_reanchor_att(const lvec_state_impl *s, lvec_time_t t, const lvec_real *l_new,
                                               lvec_prim *pr)
{
    lvec_att att;
    lvec_out out;
    lvec_anomaly an;
    lvec_real g[4];
    int i;
    const lvec_real *u = s->model.l0_O; /* the predicted l at t */
    lvec_status rc = (lvec_status)s->att.status;
    if (rc == LVEC_OK && t == s->model.prim.t0) {
        /* at the anchor itself: its attitude and l, exactly (a re-anchor at
         * the anchor's epoch rebuilds the same state) */
        for (i = 0; i < 4; i++) { /* bound: 4 */
            att.q_BO[i] = s->model.prim.att_q[i];
        }
    } else if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &an);
        if (rc == LVEC_OK) {
            rc = lvec_att_at(s, t, &an, &att, &out);
            if (rc == LVEC_OK) { /* out is written only then */
                u = out.l_O;
            }
        }
    }
    if (rc == LVEC_OK && l_new != NULL) {
        const lvec_real n = LVEC_R(1.0) / lvec_sqrt(lvec_dot3(l_new, l_new));
        const lvec_real v[3] = {l_new[0] * n, l_new[1] * n, l_new[2] * n};
        lvec_quat_arc(u, v, g);
        if (g[0] < LVEC_R(5.0e-7)) {
            rc = LVEC_E_NO_ATTITUDE;
        } else {
            lvec_quat_unit(g);
            lvec_quat_mul(g, att.q_BO, att.q_BO);
        }
    }
    if (rc == LVEC_E_TIME) {
        return rc;
    }
    if (rc == LVEC_OK) {
        for (i = 0; i < 4; i++) { /* bound: 4 */
            pr->att_q[i] = att.q_BO[i];
        }
    } else {
        for (i = 0; i < 4; i++) { /* bound: 4 */
            pr->att_q[i] = LVEC_R(0.0);
        }
        pr->att_L = LVEC_R(0.0);
        pr->att_D = LVEC_R(0.0);
    }
    return LVEC_OK;
}

lvec_status LVEC_API(reanchor_attitude)(lvec_state *st, lvec_time_t t, const lvec_real q_BO[4],
                                        const lvec_real omega_B[3])
{
    lvec_state_impl *s;
    const lvec_cfg *cfg;
    lvec_prim pr;
    lvec_real q[4], L_B[3], Lb, Tb, cz;
    bool has;
    lvec_status rc;
    int i;
    if (st == NULL || q_BO == NULL || omega_B == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_impl(st);
    rc = lvec_check_all(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    cfg = &s->model.cfg;
    if (!lvec_all_finite(omega_B, 3) || !lvec_all_finite(q_BO, 4)) {
        return LVEC_E_NONFINITE;
    }
    if (cfg->a1 != LVEC_R(0.0)) {
        return LVEC_E_ATT_A1;
    }
    rc = lvec_body_measured(cfg, omega_B, q_BO, q, L_B, &Lb, &Tb);
    if (rc != LVEC_OK) {
        return rc;
    }
    pr = s->model.prim;
    /* the sign of cos_lk from the measured L_B on the kept polhode (api/init.c) */
    (void)lvec_init_cos_lk(cfg, L_B, Lb, LVEC_R(0.5) * Lb * (Lb / pr.D), &cz); /* the kept tensor is valid */
    has = lvec_prim_has_att(&pr);
    pr.t0 = t;
    lvec_quat_rotate(q, L_B, pr.l_in);
    pr.cos_lk = cz;
    for (i = 0; i < 4; i++) { /* bound: 4 */
        pr.att_q[i] = q[i];
    }
    if (!has) {
        /* a state without an attitude: the actions of its L, measured */
        pr.att_L = pr.L;
        pr.att_D = pr.D;
    }
    return lvec_build(s, cfg, &pr, !has);
}

#else

lvec_status LVEC_API(predict_attitude)(const lvec_state *st, lvec_time_t t, lvec_att *att)
{
    (void)st;
    (void)t;
    (void)att;
    return LVEC_E_UNSUPPORTED;
}

lvec_status LVEC_API(illum)(const lvec_state *st, lvec_time_t t, lvec_illum_stat *ill)
{
    (void)st;
    (void)t;
    (void)ill;
    return LVEC_E_UNSUPPORTED;
}

lvec_status LVEC_API(reanchor_attitude)(lvec_state *st, lvec_time_t t, const lvec_real q_BO[4],
                                        const lvec_real omega_B[3])
{
    (void)st;
    (void)t;
    (void)q_BO;
    (void)omega_B;
    return LVEC_E_UNSUPPORTED;
}

#endif
