/*
 * api/jac.c - a prediction and its derivatives with respect to the anchor's
 * l0 (on its tangent plane), kappa0 and kappa1 (model/jac.c), in OXYZ.
 *
 * The prediction is lvec_*_predict's, bit for bit. The derivatives come from
 * the anchor as the model block keeps it: l0_O turned into the frame of the
 * anchor's anomaly nu0 (by the sine and cosine the build formed, which the
 * model block keeps: no sincos here), kappa0 and kappa1; d1, d2 lie along the
 * tangent basis of that l0 (jac->b1_O, jac->b2_O). The columns, found in the
 * frame turning with the Sun line, are turned into OXYZ at nu(t) like l.
 * The call reads the prediction's blocks and the model block (its kappa, F, G
 * and |L|), not the attitude's.
 */

lvec_status LVEC_API(predict_jac)(const lvec_state *st, lvec_time_t t, lvec_out *out, lvec_jac *jac)
{
    const lvec_state_impl *s;
    const lvec_model *m;
    lvec_anomaly an;
    lvec_out o;
    lvec_jprop jp;
    lvec_real c0[3], b[2][3], kf[2], s0, cs0;
    uint32_t mode = LVEC_PROP_K1;
    lvec_status rc;
    if (st == NULL || out == NULL || jac == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    m = &s->model;
    rc = lvec_check_model(s); /* not the attitude's blocks: the call does not read them */
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &an);
    }
    if (rc == LVEC_OK) {
        rc = lvec_eval(s, &an, &o, NULL); /* LVEC_E_TIME beyond LVEC_DREV_MAX: dN fits below */
    }
    if (rc == LVEC_OK) {
        rc = lvec_kappa_per_torque(m, kf);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
#if LVEC_WITH_A1
    if ((s->core.flags & LVEC_FLAG_A1) != 0u) {
        mode |= LVEC_PROP_SPLIT;
    }
#endif
    s0 = m->sc_nu0[0];
    cs0 = m->sc_nu0[1];
    lvec_to_turning(m->l0_O, cs0, s0, c0);
    rc = lvec_jac_prop(m->kappa0, m->kappa1, mode, 0u, c0,
                       (int32_t)((int64_t)an.rev - (int64_t)s->core.rev0), an.nu - s->core.nu0, b, &jp);
    if (rc != LVEC_OK) {
        return rc;
    }
    *out = o;
    jac->flags = jp.flags;
    jac->nsub = jp.nsub;
    lvec_from_turning(b[0], cs0, s0, jac->b1_O);
    lvec_from_turning(b[1], cs0, s0, jac->b2_O);
    lvec_from_turning(jp.J[0], an.cos_nu, an.sin_nu, jac->dl_d1);
    lvec_from_turning(jp.J[1], an.cos_nu, an.sin_nu, jac->dl_d2);
    lvec_from_turning(jp.J[2], an.cos_nu, an.sin_nu, jac->dl_dk0);
    lvec_from_turning(jp.J[3], an.cos_nu, an.sin_nu, jac->dl_dk1);
    jac->dk0_da0 = kf[0];
    jac->dk1_da1 = kf[1];
    return LVEC_OK;
}
