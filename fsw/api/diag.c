/*
 * api/diag.c - telemetry: what the state knows, for ground.
 */

lvec_status LVEC_API(diag)(const lvec_state *st, lvec_diagnostics *diag)
{
    const lvec_state_impl *s;
    const lvec_model *m;
    lvec_status rc;
    if (st == NULL || diag == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_all(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    m = &s->model;
    diag->t0 = m->prim.t0;
    diag->rev0 = s->core.rev0;
    diag->regime = m->regime;
    diag->flags = s->core.flags;
    diag->validity = m->validity;
    diag->reasons = m->reasons;
    diag->nu0 = s->core.nu0;
    diag->l0_O[0] = m->l0_O[0];
    diag->l0_O[1] = m->l0_O[1];
    diag->l0_O[2] = m->l0_O[2];
    diag->L = m->prim.L;
    diag->D = m->prim.D;
    diag->cos_lk = m->prim.cos_lk;
    diag->F = m->F;
    diag->G = m->G;
    diag->k2 = m->k2;
    diag->sep = m->sep;
    diag->t_nut = m->t_nut;
    diag->kappa0 = m->kappa0;
    diag->kappa1 = m->kappa1;
    diag->period_nu = m->period_nu;
    diag->c0 = s->core.c0;
    diag->c1 = s->core.c1;
    diag->eps_torque = m->eps_torque;
    diag->eps_orbit = m->eps_orbit;
    diag->eps_nut = m->eps_nut;
    diag->eps_res = m->eps_res;
    diag->res = m->res;
    diag->sep_margin = m->sep_margin;
    diag->W = m->W;
    diag->S = m->S;
#if LVEC_WITH_ATTITUDE
    diag->omega_x = lvec_att_rate_of(s->att.wx_hi, s->att.wx_lo);
    diag->omega_psi = lvec_att_rate_of(s->att.wp_hi, s->att.wp_lo);
    diag->att_L = m->prim.att_L;
    diag->att_D = m->prim.att_D;
    diag->att_status = s->att.status;
    diag->att_flags = s->att.flags;
#else
    diag->omega_x = LVEC_R(0.0);
    diag->omega_psi = LVEC_R(0.0);
    diag->att_L = LVEC_R(0.0);
    diag->att_D = LVEC_R(0.0);
    diag->att_status = (uint32_t)LVEC_E_UNSUPPORTED;
    diag->att_flags = 0u;
#endif
    return LVEC_OK;
}
