/*
 * api/sun.c - prediction from a measured sun vector, and its consistency
 * check against Kepler.
 *
 * The sun vector s_O points from the spacecraft to the Sun, so
 * e_r = -s_O / |s_O| = (sin nu, 0, cos nu): nu = atan2(-s_x, -s_z), wrapped
 * to [-pi, pi), and cos nu, sin nu come from the in-plane components without
 * trigonometry. The out-of-plane component s_y is used only in the norm check.
 */

/* Smallest accepted in-plane fraction |(s_x, s_z)| / |s|: a sun vector more
 * than 60 degrees out of the orbit plane cannot come from this orbit. */
#define SUN_INPLANE_MIN LVEC_R(0.5)

static lvec_status lvec_sun_anomaly(const lvec_core *core, const lvec_real s_O[3],
                                    lvec_anomaly *an)
{
    lvec_real n, h;
    if (!lvec_all_finite(s_O, 3)) {
        return LVEC_E_NONFINITE;
    }
    if (!lvec_all_within(s_O, 3, LVEC_DOM(LVEC_UNIT_MAX))) {
        return LVEC_E_SUN;
    }
    n = lvec_sqrt(lvec_dot3(s_O, s_O));
    if (!(lvec_abs(n - LVEC_R(1.0)) <= core->sun_unit_tol)) {
        return LVEC_E_SUN;
    }
    h = lvec_sqrt(s_O[0] * s_O[0] + s_O[2] * s_O[2]);
    if (!(h >= SUN_INPLANE_MIN * n)) {
        return LVEC_E_SUN;
    }
    an->cos_nu = -s_O[2] / h;
    an->sin_nu = -s_O[0] / h;
    an->nu = lvec_wrap_pi(lvec_atan2(-s_O[0], -s_O[2]));
    return LVEC_OK;
}

lvec_status LVEC_API(predict_sun)(const lvec_state *st, const lvec_real s_O[3], int32_t rev,
                                  lvec_out *out)
{
    const lvec_state_impl *s;
    lvec_anomaly an;
    lvec_status rc;
    if (st == NULL || s_O == NULL || out == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_predict(s);
    if (rc == LVEC_OK) {
        rc = lvec_sun_anomaly(&s->core, s_O, &an);
    }
    if (rc == LVEC_OK) {
        an.rev = rev;
        rc = lvec_eval(s, &an, out, NULL);
    }
    return rc;
}

lvec_status LVEC_API(sun_check)(const lvec_state *st, const lvec_real s_O[3], lvec_time_t t,
                                lvec_sun_chk *chk)
{
    const lvec_state_impl *s;
    lvec_anomaly as, ak;
    lvec_real d, nu_s;
    int32_t rev;
    lvec_status rc;
    if (st == NULL || s_O == NULL || chk == NULL) {
        return LVEC_E_NULL;
    }
    s = lvec_cimpl(st);
    rc = lvec_check_predict(s);
    if (rc == LVEC_OK) {
        rc = lvec_sun_anomaly(&s->core, s_O, &as);
    }
    if (rc == LVEC_OK) {
        rc = lvec_anomaly_at(&s->core.orb, t, &ak);
    }
    if (rc != LVEC_OK) {
        return rc;
    }
    d = lvec_wrap_pi(as.nu - ak.nu);
    /* the sun's nu, continued from Kepler's: ak.nu + d, may leave [-pi, pi):
     * then it belongs to the next (or the previous) revolution */
    nu_s = ak.nu + d;
    rev = ak.rev;
    if (nu_s >= LVEC_PI && rev < INT32_MAX) {
        rev += 1;
    } else if (nu_s < -LVEC_PI && rev > -INT32_MAX) {
        rev -= 1;
    } else {
        /* the same revolution */
    }
    chk->nu_sun = as.nu;
    chk->nu_kepler = ak.nu;
    chk->dnu = d;
    chk->rev = rev;
    chk->mismatch = !(lvec_abs(d) <= s->core.sun_nu_tol);
    return LVEC_OK;
}
