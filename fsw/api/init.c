/*
 * api/init.c - the two ways to initialise a state. Both reduce their inputs
 * to the primary quantities of an anchor (state/layout.h) and build the state
 * from them (state/build.c), so init, re-anchoring and restore share one path.
 */

/* D = |L|^2 / (2 T), as L/T = 2D/L: no intermediate exceeds max(L, D). */
static lvec_real lvec_D_of(lvec_real L, lvec_real T)
{
    return (LVEC_R(0.5) * L) * (L / T);
}

/* L_O, T and cos_lk (all finite, cos_lk in [-1, 1]) and the attitude q
 * (unit; NULL: none known) to the primary quantities, then the build (the
 * attitude's actions those of L and T, measured). */
static lvec_status lvec_init_from(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                                  lvec_real T, lvec_real cos_lk, const lvec_real *q, lvec_time_t t0)
{
    lvec_prim pr;
    lvec_real imax;
    lvec_status rc;
    if (!lvec_all_within(L_O, 3, LVEC_DOM(LVEC_LCOMP_MAX))) {
        return LVEC_E_RANGE;
    }
    pr.L = lvec_sqrt(lvec_dot3(L_O, L_O));
    if (!(pr.L >= LVEC_DOM(LVEC_L_MIN))) {
        return LVEC_E_L_ZERO;
    }
    /* T >= L^2/(2 Imax) is required (the polhode checks it to rounding);
     * refusing T < L^2/(4 Imax) here keeps D finite. cfg is checked, so the
     * moments are in their domain. */
    imax = (cfg->inertia_B[0] > cfg->inertia_B[1]) ? cfg->inertia_B[0] : cfg->inertia_B[1];
    imax = (cfg->inertia_B[2] > imax) ? cfg->inertia_B[2] : imax;
    if (!(T > LVEC_R(0.0)) || !(T >= pr.L * (pr.L / (LVEC_R(4.0) * imax)))) {
        return LVEC_E_ENERGY;
    }
    pr.t0 = t0;
    pr.l_in[0] = L_O[0];
    pr.l_in[1] = L_O[1];
    pr.l_in[2] = L_O[2];
    pr.D = lvec_D_of(pr.L, T);
    pr.cos_lk = cos_lk;
#if LVEC_WITH_ATTITUDE
    {
        int i;
        const bool has = (q != NULL) && (cfg->a1 == LVEC_R(0.0));
        for (i = 0; i < 4; i++) { /* bound: 4 */
            pr.att_q[i] = has ? q[i] : LVEC_R(0.0);
        }
        pr.att_L = has ? pr.L : LVEC_R(0.0);
        pr.att_D = has ? pr.D : LVEC_R(0.0);
    }
#else
    (void)q;
#endif
    rc = lvec_build(lvec_impl(st), cfg, &pr, true);
    return rc;
}

lvec_status LVEC_API(init_lt)(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                              lvec_real T, lvec_real cos_lk, lvec_time_t t0)
{
    lvec_real v[5];
    lvec_status rc;
    if (st == NULL || cfg == NULL || L_O == NULL) {
        return LVEC_E_NULL;
    }
    v[0] = L_O[0];
    v[1] = L_O[1];
    v[2] = L_O[2];
    v[3] = T;
    v[4] = cos_lk;
    if (!lvec_all_finite(v, 5)) {
        return LVEC_E_NONFINITE;
    }
    if (!(cos_lk >= LVEC_R(-1.0)) || !(cos_lk <= LVEC_R(1.0))) {
        return LVEC_E_COS_LK;
    }
    rc = lvec_cfg_check(cfg);
    if (rc != LVEC_OK) {
        return rc;
    }
    return lvec_init_from(st, cfg, L_O, T, cos_lk, NULL, t0);
}

/*
 * cos_lk of a body state: l.k, except that where l circulates about a
 * principal axis c with k_c != 0 it carries the sign of F, that of
 * (l.e_c)(k.e_c) (the component of l on the circulation axis keeps its
 * sign; l.k itself need not when k is off the principal axes). For k on a
 * principal axis the two signs agree and nothing changes; for body z with
 * principal body axes cos_lk is L_B[2] / L as the paper's form has it. A
 * zero l.k that must carry a minus sign is -LVEC_REAL_MIN. LVEC_OK, or the
 * principal frame's LVEC_E_INERTIA / LVEC_E_TRIANGLE.
 */
static LVEC_COLD lvec_status lvec_init_cos_lk(const lvec_cfg *cfg, const lvec_real L_B[3],
                                              lvec_real L, lvec_real T, lvec_real *cos_lk)
{
    lvec_real kb[3], c;
#if LVEC_WITH_TENSOR
    lvec_principal pf;
    int ax;
    lvec_status rc;
#endif
#if !LVEC_WITH_TENSOR
    (void)T; /* the polhode's circulation axis is needed for an oblique k only */
#endif
    lvec_torque_axis_B(cfg, kb);
    if (kb[0] == LVEC_R(0.0) && kb[1] == LVEC_R(0.0) && kb[2] == LVEC_R(1.0)) {
        c = L_B[2] / L; /* body z (the paper's form, bit for bit: -0 stays -0) */
    } else {
        c = lvec_dot3(L_B, kb) / L;
    }
    c = (c > LVEC_R(1.0)) ? LVEC_R(1.0) : ((c < LVEC_R(-1.0)) ? LVEC_R(-1.0) : c);
    if (lvec_body_principal(cfg) && lvec_on_body_axis(kb)) {
        *cos_lk = c; /* k on a principal axis: l.k has F's sign (the paper's form) */
        return LVEC_OK;
    }
#if LVEC_WITH_TENSOR /* else the configuration check refused any other form */
    rc = lvec_principal_of(cfg, pf.I, pf.k, pf.V);
    if (rc != LVEC_OK) {
        return rc;
    }
    ax = lvec_polhode_axis(pf.I, lvec_D_of(L, T));
    if (ax >= 0 && pf.k[ax] != LVEC_R(0.0)) {
        const lvec_real l_c = pf.V[0][ax] * L_B[0] + pf.V[1][ax] * L_B[1] + pf.V[2][ax] * L_B[2];
        const bool k_neg = (pf.k[ax] < LVEC_R(0.0)), l_neg = (l_c < LVEC_R(0.0));
        const bool c_neg = (c < LVEC_R(0.0));
        if ((k_neg != l_neg) != c_neg) {
            c = (c == LVEC_R(0.0)) ? -LVEC_REAL_MIN : -c;
        }
    }
#endif
    *cos_lk = c;
    return LVEC_OK;
}

/* L_B = J omega_B; with principal body axes the three products alone (the
 * paper's form, bit for bit). */
static void lvec_inertia_times(const lvec_cfg *cfg, const lvec_real omega_B[3], lvec_real L_B[3])
{
    const lvec_real *d = cfg->inertia_B;
#if LVEC_WITH_TENSOR
    const lvec_real *o = cfg->inertia_off_B;
    if (!lvec_body_principal(cfg)) {
        L_B[0] = d[0] * omega_B[0] + o[0] * omega_B[1] + o[1] * omega_B[2];
        L_B[1] = o[0] * omega_B[0] + d[1] * omega_B[1] + o[2] * omega_B[2];
        L_B[2] = o[1] * omega_B[0] + o[2] * omega_B[1] + d[2] * omega_B[2];
    } else
#endif
    {
        L_B[0] = d[0] * omega_B[0];
        L_B[1] = d[1] * omega_B[1];
        L_B[2] = d[2] * omega_B[2];
    }
}

/*
 * A measured body state (finite omega_B [rad/s] and q_BO, cfg checked): the
 * unit q, L_B = J omega_B, |L_B| and T. LVEC_OK, or LVEC_E_RANGE
 * (|omega_B[i]| > 1e3), LVEC_E_QUAT (q not unit within cfg.quat_unit_tol),
 * LVEC_E_L_ZERO. Shared by init_omega and reanchor_attitude.
 */
static lvec_status lvec_body_measured(const lvec_cfg *cfg, const lvec_real omega_B[3], const lvec_real q_BO[4],
                                      lvec_real q[4], lvec_real L_B[3], lvec_real *L, lvec_real *T)
{
    lvec_real qn;
    int i;
    if (!lvec_all_within(omega_B, 3, LVEC_DOM(LVEC_OMEGA_MAX))) {
        return LVEC_E_RANGE;
    }
    if (!lvec_all_within(q_BO, 4, LVEC_DOM(LVEC_UNIT_MAX))) {
        return LVEC_E_QUAT;
    }
    qn = lvec_sqrt(q_BO[0] * q_BO[0] + q_BO[1] * q_BO[1] + q_BO[2] * q_BO[2] + q_BO[3] * q_BO[3]);
    if (!(lvec_abs(qn - LVEC_R(1.0)) <= cfg->quat_unit_tol)) {
        return LVEC_E_QUAT;
    }
    for (i = 0; i < 4; i++) { /* bound: 4 */
        q[i] = q_BO[i] / qn;
    }
    lvec_inertia_times(cfg, omega_B, L_B);
    *T = LVEC_R(0.5) * lvec_dot3(L_B, omega_B);
    *L = lvec_sqrt(lvec_dot3(L_B, L_B));
    return (*L >= LVEC_DOM(LVEC_L_MIN)) ? LVEC_OK : LVEC_E_L_ZERO;
}

lvec_status LVEC_API(init_omega)(lvec_state *st, const lvec_cfg *cfg, const lvec_real omega_B[3],
                                 const lvec_real q_BO[4], lvec_time_t t0)
{
    lvec_real q[4], L_B[3], L_O[3], T, L, cz;
    lvec_status rc;
    if (st == NULL || cfg == NULL || omega_B == NULL || q_BO == NULL) {
        return LVEC_E_NULL;
    }
    if (!lvec_all_finite(omega_B, 3) || !lvec_all_finite(q_BO, 4)) {
        return LVEC_E_NONFINITE;
    }
    rc = lvec_cfg_check(cfg);
    if (rc == LVEC_OK) {
        rc = lvec_body_measured(cfg, omega_B, q_BO, q, L_B, &L, &T);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    /* a tensor that is not positive definite is LVEC_E_INERTIA here; T <= 0
     * (which only such a tensor, or rounding in a near-singular one, gives)
     * is then LVEC_E_ENERGY in lvec_init_from */
    rc = lvec_init_cos_lk(cfg, L_B, L, T, &cz);
    if (rc != LVEC_OK) {
        return rc;
    }
    lvec_quat_rotate(q, L_B, L_O);
    return lvec_init_from(st, cfg, L_O, T, cz, q, t0);
}
