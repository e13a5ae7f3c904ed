/*
 * state/build.c - the one way a state is written: from a configuration and
 * the primary quantities of an anchor (epoch t0, the direction l_in of L, |L|,
 * D = |L|^2/(2T), cos_lk, and its attitude: q_BO, the attitude's |L| and D). Init, re-anchoring and restore all end here, so a
 * restored state is by construction one that init or re-anchoring wrote, and
 * predicts bit-identically to it.
 *
 * Validate, then write: every check that can fail runs first, on the inputs
 * and on small locals (the orbit, the polhode averages, kappa, the anomaly
 * at t0, the a1 plan); only then are the blocks written and sealed. The
 * attitude's own steps (model/attitude.c) cannot fail: a body whose phase
 * rates the fixed point cannot hold gets an attitude block whose status says
 * so, and the L prediction still works.
 * On any error the caller's state is untouched, without a copy of it.
 *
 * l_in is normalised here: an init passes L_O, a re-anchor the propagated l,
 * so a chain of re-anchors keeps |l| = 1 to rounding at every anchor.
 */

/* Accepted relative disagreement of period_ns with mu, p, e. */
#define LVEC_PERIOD_TOL LVEC_R(1.0e-3)

/* The model block's copy of a checked configuration, its tail padding (the
 * float lvec_cfg's last 4 bytes; the fields themselves have none,
 * state/state.c) zeroed, so that states from equal inputs are equal bytes.
 * A re-anchor builds from the copy itself: nothing to do. */
#define LVEC_CFG_BYTES (0u LVEC_CFG_INT_FIELDS(LVEC_FIELD_BYTES) LVEC_CFG_REAL_FIELDS(LVEC_FIELD_BYTES, lvec_real))

static void lvec_cfg_store(const lvec_cfg *cfg, lvec_model *m)
{
    if (cfg == &m->cfg) {
        return;
    }
    m->cfg = *cfg;
    __builtin_memset(&((uint8_t *)&m->cfg)[LVEC_CFG_BYTES], 0, sizeof m->cfg - LVEC_CFG_BYTES);
}

/* The primary quantities in their ranges (state/layout.h). */
static lvec_status lvec_prim_check(const lvec_prim *pr)
{
    return lvec_fields_check(pr, lvec_prim_fields, LVEC_NFIELDS(lvec_prim_fields));
}

/* The orbit of a checked configuration: n = sqrt(mu/p)/p (1 - e^2)^(3/2)
 * [rad/s], the fixed-point rate from period_ns when given (it must describe
 * the same orbit) or from n. */
static lvec_status lvec_orbit_of(const lvec_cfg *cfg, lvec_orbit *o)
{
    const lvec_real e2c = (LVEC_R(1.0) - cfg->e) * (LVEC_R(1.0) + cfg->e);
    const lvec_real n = lvec_sqrt(cfg->mu / cfg->p) / cfg->p * e2c * lvec_sqrt(e2c);
    if (!lvec_finite(n) || !(n > LVEC_R(0.0))) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_RANGE;
    }
    if (cfg->period_ns != 0u) {
        const lvec_real ratio = n * ((lvec_real)cfg->period_ns * LVEC_R(1.0e-9)) / LVEC_2PI;
        if (!lvec_phase_rate_period(cfg->period_ns, &o->rate_hi, &o->rate_lo) ||
            !(lvec_abs(ratio - LVEC_R(1.0)) <= LVEC_PERIOD_TOL)) {
            return LVEC_E_PERIOD;
        }
    } else if (!lvec_phase_rate(n * REV_MS_PER_RAD_S, &o->rate_hi, &o->rate_lo)) {
        return LVEC_E_RANGE;
    }
    o->t_peri = cfg->t_peri;
    o->e = cfg->e;
    o->p = cfg->p;
    return LVEC_OK;
}

/* What the checks of a build produce for the writes: lvec_build_in (state/build_in.h). */

/* l = l_in / |l_in| in OXYZ, for |l_in| >= LVEC_L_MIN (lvec_build_prim):
 * formed where it is needed (the turning frame, the model block), the same
 * bits each time. */
static void lvec_l_unit(const lvec_prim *pr, lvec_real l[3])
{
    const lvec_real n = lvec_sqrt(lvec_dot3(pr->l_in, pr->l_in));
    l[0] = pr->l_in[0] / n;
    l[1] = pr->l_in[1] / n;
    l[2] = pr->l_in[2] / n;
}

#if LVEC_WITH_ATTITUDE
/* True if the anchor holds an attitude (att_q not all zero). */
static bool lvec_prim_has_att(const lvec_prim *pr)
{
    return (pr->att_q[0] != LVEC_R(0.0)) || (pr->att_q[1] != LVEC_R(0.0)) ||
           (pr->att_q[2] != LVEC_R(0.0)) || (pr->att_q[3] != LVEC_R(0.0));
}

/* The anchor's attitude: none (all zero), or a unit att_q (within the
 * configuration's tolerance) with att_L >= LVEC_L_MIN; att_D is checked
 * against the principal moments (lvec_build_polhode). */
static lvec_status lvec_prim_att_check(const lvec_cfg *cfg, const lvec_prim *pr)
{
    const lvec_real *q = pr->att_q;
    if (!lvec_prim_has_att(pr)) {
        return (pr->att_L == LVEC_R(0.0) && pr->att_D == LVEC_R(0.0)) ? LVEC_OK : LVEC_E_QUAT;
    }
    if (!(lvec_abs(lvec_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - LVEC_R(1.0)) <=
          cfg->quat_unit_tol)) {
        return LVEC_E_QUAT;
    }
    return (pr->att_L >= LVEC_DOM(LVEC_L_MIN)) ? LVEC_OK : LVEC_E_L_ZERO;
}
#endif

/* The checks of a build on the primary quantities: their ranges, l_in long
 * enough to give a direction, and the anchor's attitude. */
static lvec_status lvec_build_prim(const lvec_cfg *cfg, const lvec_prim *pr)
{
    const lvec_status rc = lvec_prim_check(pr);
    if (rc != LVEC_OK) {
        return rc;
    }
    if (!(lvec_sqrt(lvec_dot3(pr->l_in, pr->l_in)) >= LVEC_DOM(LVEC_L_MIN))) {
        return LVEC_E_L_ZERO;
    }
#if LVEC_WITH_ATTITUDE
    return lvec_prim_att_check(cfg, pr);
#else
    (void)cfg;
    return LVEC_OK;
#endif
}

/** Torque coefficients [N m] that replace the configuration's in a build
 *  (lvec_*_est_state), in the configuration's range. */
typedef struct {
    lvec_real a0, a1;
} lvec_torque;

/* The principal moments and torque axis of the configuration (LVEC_E_INERTIA,
 * LVEC_E_TRIANGLE for a tensor), kept in b for the validity step, then the
 * polhode averages (LVEC_E_ENERGY). */
static LVEC_COLD lvec_status lvec_build_polhode(const lvec_cfg *cfg, const lvec_prim *pr,
                                                lvec_build_in *b)
{
#if LVEC_WITH_ATTITUDE
    lvec_status rc = lvec_principal_of(cfg, b->I_P, b->k_P, b->V_P);
#else
    lvec_status rc = lvec_principal_of(cfg, b->I_P, b->k_P, NULL);
#endif
    if (rc == LVEC_OK) {
        rc = lvec_polhode_avg(b->I_P, b->k_P, pr->L, pr->D, pr->cos_lk, cfg->sep_tol, &b->ph);
    }
#if LVEC_WITH_ATTITUDE
    /* the attitude's D: within the moments but for rounding, by D's rule */
    if (rc == LVEC_OK && lvec_prim_has_att(pr)) {
        lvec_real D = pr->att_D, Imin, Imax; /* the snap is the attitude setup's, not kept here */
        lvec_moment_range(b->I_P, &Imin, &Imax);
        rc = lvec_D_onto_moments(Imin, Imax, &D);
    }
#endif
    return rc;
}

/* The checks of a build after the polhode averages: the orbit, the torque
 * the build uses (tq, or cfg's where tq is NULL: into b, the one place it is
 * chosen) and its kappa, the anomaly at t0, and l at t0 in the turning frame
 * (into b; nothing of the state written). cfg is checked by the caller. */
static LVEC_COLD lvec_status lvec_build_orbit(const lvec_cfg *cfg, const lvec_torque *tq,
                                              const lvec_prim *pr, lvec_build_in *b)
{
    lvec_anomaly an;
    lvec_real l[3]; /* [-] unit l at t0 in OXYZ */
    lvec_status rc = lvec_orbit_of(cfg, &b->orb);
    b->a0 = (tq != NULL) ? tq->a0 : cfg->a0;
    b->a1 = (tq != NULL) ? tq->a1 : cfg->a1;
    if (rc == LVEC_OK) {
        rc = lvec_kappa_of(b->a0, b->a1, b->ph.F, b->ph.G, lvec_kscale_of(cfg), pr->L, &b->kap);
    }
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&b->orb, pr->t0, &an);
    }
    if (rc == LVEC_OK) {
        b->rev0 = an.rev;
        b->nu0 = an.nu;
        b->sc0[0] = an.sin_nu;
        b->sc0[1] = an.cos_nu;
        lvec_l_unit(pr, l);
        lvec_to_turning(l, an.cos_nu, an.sin_nu, b->c0);
    }
    return rc;
}

#if LVEC_WITH_A1
/* The last check of a build and its first write: with kappa1 != 0 the a1
 * solution's plan (lvec_a1_plan_of, on the libration interval zab), then, the plan found, the a1 block
 * (nothing after it can fail) and its flags and period in *flags,
 * *period_nu. With kappa1 = 0 the block is zeros: not in use, no identity,
 * not checked. On error nothing is written. */
static LVEC_COLD lvec_status lvec_build_a1(const lvec_build_in *b, const lvec_real zab[2],
                                           uint32_t *flags, lvec_real *period_nu, lvec_a1blk *blk)
{
    lvec_a1_plan plan;
    lvec_status rc;
    if (b->kap.k1 == LVEC_R(0.0)) {
        __builtin_memset(blk, 0, sizeof *blk);
        return LVEC_OK;
    }
    rc = lvec_a1_plan_of(b->kap.k0, b->kap.k1, b->c0, zab, &plan);
    if (rc != LVEC_OK) {
        return rc;
    }
    *flags |= LVEC_FLAG_A1 |
              (((plan.flags & LVEC_A1_F_ROOTS4) != 0u) ? LVEC_FLAG_A1_ROOTS4 : 0u) |
              (((plan.flags & LVEC_A1_F_FIXED) != 0u) ? LVEC_FLAG_A1_EQUILIBRIUM : 0u) |
              (((plan.flags & LVEC_A1_F_NEAR_SEP) != 0u) ? LVEC_FLAG_A1_NEAR_SEP : 0u);
    *period_nu = lvec_a1_period(&plan);
    lvec_a1_write(&plan, blk);
    lvec_block_seal(blk, sizeof *blk, LVEC_A1_ID);
    return LVEC_OK;
}
#endif

#if LVEC_WITH_ATTITUDE
/* The anchor's attitude into the attitude block of s (zeroed first; sealed by
 * the caller; its frame reads the core's rotation constants): the
 * torque-free motion of the principal frame through l and
 * q = att_q / |att_q|, its anchor phases, the frame's constants. measured:
 * att_L and att_D are a measurement's, converted first to their means
 * (model/att_mean.c) when the torque acts (a0 != 0): LD receives the
 * actions the block is built from, |L| and D (the anchor's as given otherwise). The
 * status: LVEC_OK, LVEC_E_ATT_A1 (a1 != 0), LVEC_E_NO_ATTITUDE, or
 * LVEC_E_RANGE (a rate of this body beyond the fixed point's range). On
 * any status but LVEC_OK the block is left all zero, as it came (the caller
 * then writes the status alone). Cannot fail otherwise. */
static LVEC_COLD lvec_status lvec_build_att_motion(const lvec_cfg *cfg, const lvec_prim *pr,
                                                   const lvec_build_in *b, bool measured,
                                                   lvec_state_impl *s, lvec_real LD[2])
{
    lvec_attblk *a = &s->att;
    lvec_real *Lm = &LD[0], *Dm = &LD[1];
    lvec_att_aux x;
    lvec_real q[4], l_O[3], l_B[3], k_B[3], sn0, cn0, qn;
    lvec_status rc;
    int i;
    *Lm = pr->att_L;
    *Dm = pr->att_D;
    if (b->a1 != LVEC_R(0.0)) {
        return LVEC_E_ATT_A1;
    }
    if (!lvec_prim_has_att(pr)) {
        return LVEC_E_NO_ATTITUDE;
    }
    qn = lvec_sqrt(lvec_dot3(&pr->att_q[1], &pr->att_q[1]) + pr->att_q[0] * pr->att_q[0]);
    for (i = 0; i < 4; i++) { /* bound: 4 */
        q[i] = pr->att_q[i] / qn;
    }
    lvec_torque_axis_B(cfg, k_B);
    lvec_l_unit(pr, l_O);
    lvec_quat_unrotate(q, l_O, l_B);
    sn0 = b->sc0[0];
    cn0 = b->sc0[1];
    rc = lvec_att_setup(b->I_P, b->V_P, *Lm, *Dm, l_B, k_B, cfg->sep_tol, a, &x);
    if (rc == LVEC_OK && measured && b->a0 != LVEC_R(0.0)) {
        const lvec_real rr = cfg->r0 * (LVEC_R(1.0) + cfg->e * cn0) / cfg->p; /* r0 / R */
        lvec_att_anchor(a, &x, q, pr->t0);
        lvec_att_mean(a, &x, q, k_B, b->a0 * rr * rr, cn0, sn0, Lm, Dm);
        __builtin_memset(a, 0, sizeof *a);
        rc = lvec_att_setup(b->I_P, b->V_P, *Lm, *Dm, l_B, k_B, cfg->sep_tol, a, &x);
    }
    if (rc == LVEC_OK) {
        lvec_att_anchor(a, &x, q, pr->t0);
        lvec_att_onto(&x, l_O);
        rc = lvec_att_frame_init(a, &x, &b->kap, s->core.cA_nr[1], cn0, sn0, b->a0 * lvec_kscale_of(cfg));
    }
    if (rc != LVEC_OK) {
        __builtin_memset(a, 0, sizeof *a); /* a setup's or the frame's partial writes */
    }
    return rc;
}

/* The illumination and attitude blocks (after the core: the frame reads its
 * rotation constants). LD: the attitude's actions (|L|, D) for the model's
 * primary quantities. Cannot fail. */
static LVEC_COLD void lvec_build_att(const lvec_cfg *cfg, const lvec_prim *pr,
                                     const lvec_build_in *b, bool measured, lvec_state_impl *s, lvec_real LD[2])
{
    lvec_attblk *a = &s->att;
    lvec_status rc;
    lvec_illum_write(&b->ph, pr->cos_lk, &s->illum);
    __builtin_memset(a, 0, sizeof *a);
    rc = lvec_build_att_motion(cfg, pr, b, measured, s, LD);
    a->status = (uint32_t)rc;
    lvec_block_seal(a, sizeof *a, LVEC_ATT_ID);
}
#endif

/* The core from the checked inputs. */
static LVEC_COLD void lvec_core_write(const lvec_cfg *cfg, const lvec_build_in *b, uint32_t flags,
                            lvec_core *core)
{
    core->flags = flags;
    core->rev0 = b->rev0;
    core->orb = b->orb;
    core->nu0 = b->nu0;
    lvec_rot_anchor(&b->kap, b->c0, core);
    core->sun_nu_tol = cfg->sun_nu_tol;
    core->sun_unit_tol = cfg->sun_unit_tol;
    lvec_block_seal(core, sizeof *core, LVEC_CORE_ID);
}

/* The model block: the configuration (with the torque the build uses), the
 * primary quantities (with the attitude's actions as built), the telemetry. */
static LVEC_COLD void lvec_model_write(const lvec_cfg *cfg, const lvec_prim *pr,
                                       const lvec_build_in *b, lvec_real period_nu, const lvec_real att_LD[2],
                                       lvec_model *m)
{
    lvec_cfg_store(cfg, m);
    m->cfg.a0 = b->a0;
    m->cfg.a1 = b->a1;
    m->prim = *pr;
#if LVEC_WITH_ATTITUDE
    m->prim.att_L = att_LD[0];
    m->prim.att_D = att_LD[1];
#else
    (void)att_LD;
#endif
    lvec_l_unit(pr, m->l0_O);
    m->sc_nu0[0] = b->sc0[0];
    m->sc_nu0[1] = b->sc0[1];
    m->F = b->ph.F;
    m->G = b->ph.G;
    m->k2 = b->ph.k2;
    m->sep = b->ph.sep;
    m->t_nut = b->ph.t_nut;
    m->kappa0 = b->kap.k0;
    m->kappa1 = b->kap.k1;
    m->period_nu = period_nu;
    m->regime = b->ph.regime;
#if LVEC_DOUBLE
    m->spare_u = 0u;
#endif
    lvec_block_seal(m, sizeof *m, LVEC_MODEL_ID);
}

/*
 * Build *s from cfg, its torque replaced by tq unless tq is NULL, and the
 * primary quantities pr. cfg has passed lvec_cfg_check: init and restore run
 * it; a re-anchor passes the model block's copy, which a build wrote after
 * that check and whose integrity the re-anchor verified; tq
 * (lvec_*_est_state) holds values in the range of cfg's a0, a1 (a1 = 0
 * without LVEC_WITH_A1). Returns LVEC_OK, or the status of the first check
 * that fails (the primary quantities', LVEC_E_L_ZERO, LVEC_E_INERTIA and
 * LVEC_E_TRIANGLE of a tensor's principal moments, LVEC_E_ENERGY,
 * LVEC_E_PERIOD, LVEC_E_RANGE, LVEC_E_TIME), s untouched. pr and tq must not
 * point into *s; cfg may be the model block's own copy (a re-anchor),
 * nothing else inside *s. measured: the anchor's attitude actions (att_L,
 * att_D) are a measurement's, to be converted to their means (init_omega,
 * and lvec_*_reanchor_attitude of a state that had none); the model keeps
 * the converted ones, so that a restore (not measured) rebuilds the same state.
 */
static lvec_status lvec_build_torque(lvec_state_impl *s, const lvec_cfg *cfg, const lvec_torque *tq,
                                     const lvec_prim *pr, bool measured)
{
    lvec_build_in b;
    uint32_t flags;
    lvec_real period_nu;
    lvec_real att_LD[2] = {LVEC_R(0.0), LVEC_R(0.0)}; /* the attitude's actions as built */
#if LVEC_WITH_A1
    lvec_real zab[2] = {LVEC_R(0.0), LVEC_R(0.0)}; /* [-] libration interval of the a1 solution */
#endif
    /* the checks, in this order; each step's locals live in its own frame */
    lvec_status rc = lvec_build_prim(cfg, pr);
    if (rc == LVEC_OK) {
        rc = lvec_build_polhode(cfg, pr, &b);
    }
    if (rc == LVEC_OK) {
        rc = lvec_build_orbit(cfg, tq, pr, &b);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    flags = b.ph.flags;
    period_nu = LVEC_2PI / b.kap.w_mag;
#if LVEC_WITH_A1
    if (b.kap.k1 != LVEC_R(0.0)) {
        lvec_a1_libration(b.kap.k0, b.kap.k1, b.c0, zab); /* cannot fail */
    }
    rc = lvec_build_a1(&b, zab, &flags, &period_nu, &s->a1);
    if (rc != LVEC_OK) {
        return rc;
    }
#endif
    /* the first write, after every check: the validity indicators, class and bound (model/
     * validity.c; cannot fail) into the core's c0, c1 and the model block's telemetry, from
     * the principal frame of the polhode step and the torque the build uses (the estimator's
     * in place of cfg's: lvec_*_est_state); then the two blocks are completed and sealed */
    lvec_validity_of(cfg, pr, &b, s);
    lvec_core_write(cfg, &b, flags, &s->core);
#if LVEC_WITH_ATTITUDE
    lvec_build_att(cfg, pr, &b, measured, s, att_LD);
#else
    (void)measured;
#endif
    lvec_model_write(cfg, pr, &b, period_nu, att_LD, &s->model);
    return LVEC_OK;
}

/* The build with the configuration's own torque: init, re-anchoring, restore
 * (a tail call: no frame of its own). */
static lvec_status lvec_build(lvec_state_impl *s, const lvec_cfg *cfg, const lvec_prim *pr, bool measured)
{
    return lvec_build_torque(s, cfg, NULL, pr, measured);
}

/* The build of a configuration that has not been checked yet (restore): the
 * configuration's checks (api/cfg.c), then lvec_build. */
static lvec_status lvec_rebuild(lvec_state_impl *s, const lvec_cfg *cfg, const lvec_prim *pr)
{
    const lvec_status rc = lvec_cfg_check(cfg);
    return (rc == LVEC_OK) ? lvec_build(s, cfg, pr, false) : rc;
}
