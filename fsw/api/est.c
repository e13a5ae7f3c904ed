/*
 * api/est.c - the estimator's calls (the filter: est/est.c).
 *   lvec_*_est_cfg_defaults  the defaults of its configuration's table
 *                            (lvec_fields.h), like lvec_*_cfg_defaults;
 *   lvec_*_est_init          from a checked predictor state: its orbit (a
 *                            copy), F, G, kscale, |L|, its anchor as the a
 *                            priori l; the a priori torque of the configuration;
 *   lvec_*_est_update        one measurement: propagation, gate, update;
 *   lvec_*_est_get           the estimate in N m, with its covariance;
 *   lvec_*_est_state         the predictor state with the estimate in it,
 *                            through the one build path (state/build.c).
 * Every call checks its inputs and the estimator's identity and integrity
 * first, and writes the caller's objects only after every check has passed
 * (lvec_*_est_update's LVEC_REJECTED writes the refusal counters only).
 */

/* The configuration's table as data, for the range checks (state/fields.c). */
#define LVEC_ESTCFG_INT_ROW(type, name, count, lo, hi, st, ...) LVEC_INT_ROW(lvec_est_cfg, type, name, count, lo, hi, st)
#define LVEC_ESTCFG_REAL_ROW(type, name, count, lo, hi, st, ...) LVEC_REAL_ROW(lvec_est_cfg, type, name, count, lo, hi, st)
static const lvec_field lvec_est_cfg_fields[] = {
    LVEC_EST_CFG_INT_FIELDS(LVEC_ESTCFG_INT_ROW) LVEC_EST_CFG_REAL_FIELDS(LVEC_ESTCFG_REAL_ROW, lvec_real)};

lvec_status LVEC_API(est_cfg_defaults)(lvec_est_cfg *ecfg)
{
    lvec_est_cfg *const cfg = ecfg; /* the name LVEC_CFG_SET_DEFAULT writes through */
    int i;
    if (cfg == NULL) {
        return LVEC_E_NULL;
    }
    LVEC_EST_CFG_INT_FIELDS(LVEC_CFG_SET_DEFAULT)
    LVEC_EST_CFG_REAL_FIELDS(LVEC_CFG_SET_DEFAULT, lvec_real)
    return LVEC_OK;
}

/* Every field in its range, estimate_a1 0 or 1, and no a1 in a build without it. */
static lvec_status lvec_est_cfg_check(const lvec_est_cfg *ec)
{
    const lvec_status rc = lvec_fields_check(ec, lvec_est_cfg_fields, LVEC_NFIELDS(lvec_est_cfg_fields));
    if (rc != LVEC_OK) {
        return rc;
    }
    if (ec->estimate_a1 > 1u) {
        return LVEC_E_RANGE;
    }
#if !LVEC_WITH_A1
    if (ec->estimate_a1 != 0u || ec->a1 != LVEC_R(0.0)) {
        return LVEC_E_UNSUPPORTED;
    }
#endif
    return LVEC_OK;
}

/* d kappa / d a of a checked state's model block (lvec_kappa_per_torque), 0
 * below LVEC_EST_KF_MIN: the torque does not act. */
static lvec_status lvec_est_kf_of(const lvec_model *m, lvec_real kf[2])
{
    const lvec_status rc = lvec_kappa_per_torque(m, kf);
    int i;
    for (i = 0; i < 2 && rc == LVEC_OK; i++) { /* bound: 2 */
        if (lvec_abs(kf[i]) < LVEC_EST_KF_MIN) {
            kf[i] = LVEC_R(0.0);
        }
    }
    return rc;
}

/* |v f| <= lim for finite v, f and lim >= 1, without overflow. */
static bool lvec_prod_within(lvec_real v, lvec_real f, lvec_real lim)
{
    const lvec_real av = lvec_abs(v), af = lvec_abs(f);
    return (av <= LVEC_R(1.0)) ? (av * af <= lim) : (af <= lim / av);
}

/* The estimator from a checked state s and configuration ec: validate, then write. */
static lvec_status lvec_est_setup(lvec_est_impl *e, const lvec_state_impl *s, const lvec_est_cfg *ec)
{
    const lvec_model *m = &s->model;
    const lvec_real v[4] = {ec->a0, ec->sigma_a0, ec->a1, ec->sigma_a1};
    lvec_real kf[2], s1;
    lvec_anomaly an;
    uint32_t flags = 0u;
    lvec_status rc = lvec_est_kf_of(m, kf);
    int i;
    for (i = 0; i < 4 && rc == LVEC_OK; i++) { /* bound: 4; the a priori kappa and its sigma */
        if (!lvec_prod_within(v[i], kf[i / 2], LVEC_KAPPA_MAX)) {
            rc = LVEC_E_RANGE;
        }
    }
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_call(&s->core.orb, m->prim.t0, &an); /* the build's anomaly */
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    if (kf[0] == LVEC_R(0.0)) {
        flags |= LVEC_EST_F_A0_UNOBS;
    }
    if (ec->estimate_a1 != 0u) {
        flags |= (kf[1] == LVEC_R(0.0)) ? LVEC_EST_F_A1_UNOBS : LVEC_EST_F_A1;
    }
    s1 = ((flags & LVEC_EST_F_A1) != 0u) ? ec->sigma_a1 * kf[1] : LVEC_R(0.0); /* else kappa1 fixed */
    e->flags = (uint16_t)flags;
    e->rej_run = 0u;
    e->n_used = 0u;
    e->n_rejected = 0u;
    e->rev = an.rev;
    e->t = m->prim.t0;
    e->orb = s->core.orb;
    e->nu = an.nu;
    lvec_to_turning(m->l0_O, an.cos_nu, an.sin_nu, e->c);
    e->kappa[0] = ec->a0 * kf[0];
    e->kappa[1] = ec->a1 * kf[1];
    e->kf[0] = kf[0];
    e->kf[1] = kf[1];
    for (i = 0; i < 10; i++) { /* bound: 10 */
        e->P[i] = LVEC_R(0.0);
    }
    e->P[0] = ec->sigma_l0 * ec->sigma_l0;
    e->P[4] = e->P[0];
    e->P[7] = (ec->sigma_a0 * kf[0]) * (ec->sigma_a0 * kf[0]);
    e->P[9] = s1 * s1;
    e->gate = ec->gate;
    e->q[0] = ec->q_l;
    e->q[1] = ((flags & LVEC_EST_F_A0_UNOBS) != 0u) ? LVEC_R(0.0) : ec->q_k0;
    e->q[2] = ((flags & LVEC_EST_F_A1) != 0u) ? ec->q_k1 : LVEC_R(0.0);
    lvec_est_seal(e);
    return LVEC_OK;
}

lvec_status LVEC_API(est_init)(lvec_est *est, const lvec_state *st, const lvec_est_cfg *ecfg)
{
    const lvec_state_impl *s;
    lvec_status rc;
    if (est == NULL || st == NULL || ecfg == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_model(s); /* the blocks lvec_est_setup reads */
    if (rc == LVEC_OK) {
        rc = lvec_est_cfg_check(ecfg);
    }
    return (rc == LVEC_OK) ? lvec_est_setup(lvec_est_of(est), s, ecfg) : rc;
}

/* A finite direction with | |v| - 1 | <= LVEC_EST_UNIT_TOL, normalised into out. */
static lvec_status lvec_est_unit(const lvec_real v[3], lvec_real out[3])
{
    lvec_real n;
    if (!lvec_all_within(v, 3, LVEC_DOM(LVEC_UNIT_MAX))) {
        return LVEC_E_RANGE;
    }
    n = lvec_sqrt(lvec_dot3(v, v));
    if (!(lvec_abs(n - LVEC_R(1.0)) <= LVEC_DOM(LVEC_EST_UNIT_TOL))) {
        return LVEC_E_RANGE;
    }
    out[0] = v[0] / n;
    out[1] = v[1] / n;
    out[2] = v[2] / n;
    return LVEC_OK;
}

lvec_status LVEC_API(est_update)(lvec_est *est, lvec_time_t t, const lvec_real l_meas_O[3], lvec_real sigma)
{
    lvec_est_impl *e;
    lvec_anomaly an;
    lvec_est_prior pr;
    lvec_real y[3], yc[3];
    lvec_status rc;
    if (est == NULL || l_meas_O == NULL) {
        return LVEC_E_NULL;
    }
    e = lvec_est_of(est);
    rc = lvec_est_check(e);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!lvec_all_finite(l_meas_O, 3) || !lvec_finite(sigma)) {
        return LVEC_E_NONFINITE;
    }
    rc = lvec_est_unit(l_meas_O, y);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!(sigma >= LVEC_DOM(LVEC_EST_SIGMA_MIN)) || !(sigma <= LVEC_DOM(LVEC_EST_SIGMA_MAX))) {
        return LVEC_E_RANGE;
    }
    if (t < e->t) {
        return LVEC_E_TIME;
    }
    rc = lvec_anomaly_call(&e->orb, t, &an);
    if (rc == LVEC_OK) {
        rc = lvec_est_prop(e, &an, &pr);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    lvec_to_turning(y, an.cos_nu, an.sin_nu, yc);
    rc = lvec_est_meas(e, t, &an, &pr, yc, sigma);
    if (rc == LVEC_REJECTED) {
        lvec_est_refused(e);
    }
    if (rc == LVEC_OK || rc == LVEC_REJECTED) {
        lvec_est_seal(e);
    }
    return rc;
}

/* l and the tangent basis of the estimate in OXYZ (its anomaly's sine and
 * cosine from lvec_sincos). */
static void lvec_est_frame(const lvec_est_impl *e, lvec_real l_O[3], lvec_real b1_O[3], lvec_real b2_O[3])
{
    lvec_real sn, cn, b[2][3];
    lvec_sincos_call(e->nu, &sn, &cn);
    lvec_from_turning(e->c, cn, sn, l_O);
    if (b1_O != NULL) {
        lvec_tangent_basis(e->c, b[0], b[1]);
        lvec_from_turning(b[0], cn, sn, b1_O);
        lvec_from_turning(b[1], cn, sn, b2_O);
    }
}

lvec_status LVEC_API(est_get)(const lvec_est *est, lvec_est_out *out)
{
    const lvec_est_impl *e;
    lvec_real ia[4];
    lvec_status rc;
    int i, j;
    if (est == NULL || out == NULL) {
        return LVEC_E_NULL;
    }
    e = lvec_cest_of(est);
    rc = lvec_est_check(e);
    if (rc != LVEC_OK) {
        return rc;
    }
    /* d a / d kappa; 0 where the torque does not act (the flags say so) */
    ia[0] = LVEC_R(1.0);
    ia[1] = LVEC_R(1.0);
    ia[2] = (e->kf[0] != LVEC_R(0.0)) ? LVEC_R(1.0) / e->kf[0] : LVEC_R(0.0);
    ia[3] = (e->kf[1] != LVEC_R(0.0)) ? LVEC_R(1.0) / e->kf[1] : LVEC_R(0.0);
    out->t = e->t;
    out->n_used = e->n_used;
    out->n_rejected = e->n_rejected;
    out->flags = e->flags;
    out->rej_run = e->rej_run;
    lvec_est_frame(e, out->l_O, out->b1_O, out->b2_O);
    out->a0 = e->kappa[0] * ia[2];
    out->a1 = e->kappa[1] * ia[3];
    out->kappa0 = e->kappa[0];
    out->kappa1 = e->kappa[1];
    for (i = 0; i < 4; i++) { /* bound: 4 */
        for (j = 0; j < 4; j++) { /* bound: 4 */
            out->cov[4 * i + j] = (e->P[LVEC_PK(i, j)] * ia[i]) * ia[j];
        }
    }
    out->sigma_l = lvec_sqrt(lvec_eig_max2(e->P[0], e->P[1], e->P[4]));
    out->sigma_a0 = lvec_sqrt(out->cov[10]);
    out->sigma_a1 = lvec_sqrt(out->cov[15]);
    return LVEC_OK;
}

/* The same orbit, field by field. */
static bool lvec_same_orbit(const lvec_orbit *a, const lvec_orbit *b)
{
    return a->t_peri == b->t_peri && a->rate_hi == b->rate_hi && a->rate_lo == b->rate_lo &&
           a->e == b->e && a->p == b->p;
}

lvec_status LVEC_API(est_state)(const lvec_est *est, const lvec_state *st_in, lvec_state *st_out)
{
    const lvec_est_impl *e;
    const lvec_state_impl *si;
    lvec_prim pr;
    lvec_torque tq;
    lvec_real kf[2];
    lvec_status rc;
    if (est == NULL || st_in == NULL || st_out == NULL) {
        return LVEC_E_NULL;
    }
    e = lvec_cest_of(est);
    si = lvec_cimpl(st_in);
    rc = lvec_est_check(e);
    if (rc == LVEC_OK) {
        rc = lvec_check_all(si);
    }
    if (rc == LVEC_OK) {
        rc = lvec_est_kf_of(&si->model, kf);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!lvec_same_orbit(&e->orb, &si->core.orb) || kf[0] != e->kf[0] || kf[1] != e->kf[1]) {
        return LVEC_E_STATE; /* not the state the estimator came from */
    }
    /* a = kappa / kf <= LVEC_KAPPA_MAX / LVEC_EST_KF_MIN: finite */
    tq.a0 = (kf[0] != LVEC_R(0.0)) ? e->kappa[0] / kf[0] : si->model.cfg.a0;
    tq.a1 = (kf[1] != LVEC_R(0.0)) ? e->kappa[1] / kf[1] : si->model.cfg.a1;
    if (!(lvec_abs(tq.a0) <= LVEC_DOM(LVEC_TORQUE_MAX)) || !(lvec_abs(tq.a1) <= LVEC_DOM(LVEC_TORQUE_MAX))) {
        return LVEC_E_RANGE;
    }
    pr = si->model.prim;
    pr.t0 = e->t;
    lvec_est_frame(e, pr.l_in, NULL, NULL);
#if LVEC_WITH_ATTITUDE
    /* the attitude st_in predicts at the epoch, turned onto the estimated l (as lvec_*_reanchor_l) */
    rc = lvec_reanchor_att(si, e->t, pr.l_in, &pr);
    if (rc != LVEC_OK) {
        return rc;
    }
#endif
    return lvec_build_torque(lvec_impl(st_out), &si->model.cfg, &tq, &pr, false);
}
