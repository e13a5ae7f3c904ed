/*
 * api/predict.c - prediction at a mission time, with or without the angles.
 *
 * A prediction reads the core (and, with LVEC_FLAG_A1, the a1 block) and
 * checks their integrity first. From the anomaly at t (revolution rev, nu in
 * [-pi, pi)) it takes dN = rev - rev0 whole orbits and d = nu - nu0 from the
 * anchor, evaluates the solution in the frame turning with the Sun line
 * (model/rotation.c, model/a1.c) and turns the result back into OXYZ:
 *   l_O = (c_tau cos nu + c_r sin nu, c_n, c_r cos nu - c_tau sin nu).
 * The angles, on request:
 *   chi = atan2(l.tau, l.e_r), rho = atan2(|l x n|, l.n),
 *   eps_L = atan2(|l x e_r|, l.e_r), sigma = chi + nu, each wrapped to
 *   [-pi, pi) where it is an azimuth.
 * Every prediction carries err_bound = c0 + c1 |2 pi dN + d| [rad], the
 * error bound of the anchor's validity (model/validity.c, docs/validity.md);
 * the class itself is telemetry (lvec_*_diag): the status stays LVEC_OK.
 */

/** Largest |rev - rev0| a prediction accepts (re-anchor beyond). The phase
 *  of the solution is exact for any count (orbit/phase.c); this bounds the
 *  growth of the error that comes from kappa's own rounding, 2 pi |dN|
 *  |d|Omega|/d kappa0| eps |kappa0| (docs/accuracy.md). */
#define LVEC_DREV_MAX 1000000

/* Where a prediction is on its solution: dN whole orbits and d = nu - nu0
 * [rad] from the anchor, and (a0 rotation) the cosine and sine of the
 * rotation's phase (1, 0 on the a1 solution). */
typedef struct {
    int32_t dN;
    lvec_real d;
    lvec_real cs[2];
} lvec_where;

/* l at anomaly an into out, and (c_out not NULL) in the turning frame; where
 * it is into *w (may be NULL). LVEC_E_TIME if an->rev is too far from rev0;
 * out untouched then. */
static LVEC_HOT lvec_status lvec_eval_at(const lvec_state_impl *s, const lvec_anomaly *an, lvec_out *out,
                                         lvec_real *c_out, lvec_where *w)
{
    const lvec_core *core = &s->core;
    const int64_t dn64 = (int64_t)an->rev - (int64_t)core->rev0;
    const lvec_real d = an->nu - core->nu0;
    lvec_real c[3], cs[2] = {LVEC_R(1.0), LVEC_R(0.0)};
    int32_t dN;
    if (dn64 > LVEC_DREV_MAX || dn64 < -LVEC_DREV_MAX) {
        return LVEC_E_TIME;
    }
    dN = (int32_t)dn64;
#if LVEC_WITH_A1
    if ((core->flags & LVEC_FLAG_A1) != 0u) {
        lvec_a1_eval(&s->a1, dN, d, c);
    } else
#endif
    {
        lvec_rot_eval(core, dN, d, c, cs);
    }
    if (w != NULL) {
        w->dN = dN;
        w->d = d;
        w->cs[0] = cs[0];
        w->cs[1] = cs[1];
    }
    lvec_from_turning(c, an->cos_nu, an->sin_nu, out->l_O);
    if (c_out != NULL) {
        c_out[0] = c[0];
        c_out[1] = c[1];
        c_out[2] = c[2];
    }
    out->nu_frac = an->nu;
    out->rev = an->rev;
    out->nu = LVEC_2PI * (lvec_real)an->rev + an->nu;
    out->R = core->orb.p / (LVEC_R(1.0) + core->orb.e * an->cos_nu);
    out->err_bound = core->c0 + core->c1 * lvec_abs(LVEC_2PI * (lvec_real)dN + d);
    return LVEC_OK;
}

/* l at anomaly an (lvec_eval_at without where it is). */
static LVEC_HOT lvec_status lvec_eval(const lvec_state_impl *s, const lvec_anomaly *an, lvec_out *out,
                                      lvec_real *c_out)
{
    return lvec_eval_at(s, an, out, c_out, NULL);
}

/* The angles of c = l in (tau, n, e_r) at anomaly nu. The sines are >= 0
 * where the half-plane atan2 is used. */
static void lvec_angles_of(const lvec_real c[3], lvec_real nu, lvec_angles *ang)
{
    const lvec_real t2 = c[0] * c[0];
    ang->chi = lvec_wrap_pi(lvec_atan2(c[0], c[2]));
    ang->rho = lvec_atan2_hp(lvec_sqrt(t2 + c[2] * c[2]), c[1]);
    ang->eps_L = lvec_atan2_hp(lvec_sqrt(t2 + c[1] * c[1]), c[2]);
    ang->sigma = lvec_wrap_pi(ang->chi + nu);
}

/* The shared start of the time predictions: arguments, integrity, anomaly. */
static LVEC_FLAT lvec_status lvec_predict_at(const lvec_state *st, lvec_time_t t, lvec_out *out,
                                   lvec_real c[3], lvec_anomaly *an)
{
    const lvec_state_impl *s;
    lvec_status rc;
    if (st == NULL || out == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_predict(s);
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, an);
    }
    if (rc == LVEC_OK) {
        rc = lvec_eval(s, an, out, c);
    }
    return rc;
}

lvec_status LVEC_API(predict)(const lvec_state *st, lvec_time_t t, lvec_out *out)
{
    lvec_anomaly an;
    return lvec_predict_at(st, t, out, NULL, &an);
}

lvec_status LVEC_API(predict_angles)(const lvec_state *st, lvec_time_t t, lvec_out *out,
                                     lvec_angles *ang)
{
    lvec_anomaly an;
    lvec_real c[3];
    lvec_status rc;
    if (ang == NULL) {
        return LVEC_E_NULL;
    }
    rc = lvec_predict_at(st, t, out, c, &an);
    if (rc == LVEC_OK) {
        lvec_angles_of(c, an.nu, ang);
    }
    return rc;
}
