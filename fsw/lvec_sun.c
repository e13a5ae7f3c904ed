/*
 * lvec_sun.c - prediction from a measured sun vector, and its consistency
 * check against Kepler.
 *
 * The sun vector s_O points from the spacecraft to the Sun, so
 * e_r = -s_O / |s_O| = (sin nu, 0, cos nu): nu = atan2(-s_x, -s_z), and
 * cos nu, sin nu come from the in-plane components without trigonometry.
 * The out-of-plane component s_y is not used beyond the norm check.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

/* Smallest accepted in-plane fraction |(s_x, s_z)| / |s|: a sun vector more
 * than 60 degrees out of the orbit plane cannot come from this orbit. */
#define SUN_INPLANE_MIN LVEC_R(0.5)

static lvec_status sun_anomaly(const lvec_state *st, const lvec_real s_O[3], lvec_anomaly *an)
{
    lvec_real n2, n, h;
    if (lvec_vec_check(s_O, 3) != LVEC_OK) {
        return LVEC_E_NONFINITE;
    }
    if (!lvec_vec_within(s_O, 3, LVEC_UNIT_MAX)) {
        return LVEC_E_SUN;
    }
    n2 = s_O[0] * s_O[0] + s_O[1] * s_O[1] + s_O[2] * s_O[2];
    n = lvec_sqrt(n2);
    if (!(lvec_abs(n - LVEC_R(1.0)) <= st->sun_unit_tol)) {
        return LVEC_E_SUN;
    }
    h = lvec_sqrt(s_O[0] * s_O[0] + s_O[2] * s_O[2]);
    if (!(h >= SUN_INPLANE_MIN * n)) {
        return LVEC_E_SUN;
    }
    an->cos_nu = -s_O[2] / h;
    an->sin_nu = -s_O[0] / h;
    an->nu = lvec_atan2(-s_O[0], -s_O[2]);
    return LVEC_OK;
}

lvec_status lvec_predict_sun(const lvec_state *st, const lvec_real s_O[3], int32_t rev,
                             lvec_out *out)
{
    lvec_anomaly an;
    lvec_status rc;
    if (st == NULL || s_O == NULL || out == NULL) {
        return LVEC_E_NULL;
    }
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = sun_anomaly(st, s_O, &an);
    if (rc != LVEC_OK) {
        return rc;
    }
    an.rev = rev;
    return lvec_eval(st, &an, out);
}

lvec_status lvec_sun_check(const lvec_state *st, const lvec_real s_O[3], lvec_time_t t,
                           lvec_sun_chk *chk)
{
    lvec_anomaly as, ak;
    lvec_real d, nu_s;
    int32_t rev;
    lvec_status rc;
    if (st == NULL || s_O == NULL || chk == NULL) {
        return LVEC_E_NULL;
    }
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = sun_anomaly(st, s_O, &as);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_anomaly_at(st, t, &ak);
    if (rc != LVEC_OK) {
        return rc;
    }
    d = as.nu - ak.nu; /* in [-2 pi, 2 pi] */
    if (d >= LVEC_PI) {
        d -= LVEC_2PI;
    } else if (d < -LVEC_PI) {
        d += LVEC_2PI;
    }
    /* the sun's nu, continued from Kepler's: ak.nu + d, may cross +-pi */
    nu_s = ak.nu + d;
    rev = ak.rev;
    if (nu_s > LVEC_PI && rev < INT32_MAX) {
        rev += 1;
    } else if (nu_s < -LVEC_PI && rev > -INT32_MAX) {
        rev -= 1;
    }
    chk->nu_sun = as.nu;
    chk->nu_kepler = ak.nu;
    chk->dnu = d;
    chk->rev = rev;
    chk->mismatch = !(lvec_abs(d) <= st->sun_nu_tol);
    return LVEC_OK;
}
