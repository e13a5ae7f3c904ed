/*
 * lvec_anchor.c - the closed-form solution's constants.
 *
 * In the frame that turns with the Sun line, basis (tau, n, e_r) with
 * e_r = (sin nu, 0, cos nu), tau = de_r/dnu = (cos nu, 0, -sin nu), n = Y,
 * the averaged motion for a1 = 0 is dl/dnu = Omega x l with the constant
 * Omega = kappa0 e_r - n, i.e. (0, -1, kappa0). l turns rigidly about
 * w_hat = Omega/|Omega| at |Omega| = sqrt(1 + kappa0^2) per radian of nu.
 * With c0 = l at the anchor in that basis, Rodrigues' formula is
 *   c(phi) = cA + cB cos(phi) + cC sin(phi),
 *   cA = w_hat (w_hat . c0), cB = c0 - cA, cC = w_hat x c0,
 * so a prediction costs one sincos and six multiply-adds.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

lvec_status lvec_kappa_set(lvec_state *st)
{
    /* |a0 F kscale| <= KAPPA_MAX L is tested before the division, which then
     * cannot overflow (L >= LVEC_L_MIN: init, re-anchor and restore check it) */
    const lvec_real num = st->a0 * st->F * st->kscale;
    lvec_real k0, w;
    if (!(lvec_abs(num) <= LVEC_KAPPA_MAX * st->L)) {
        return LVEC_E_RANGE;
    }
    k0 = num / st->L;
    w = lvec_sqrt(LVEC_R(1.0) + k0 * k0);
    st->kappa0 = k0;
    st->kappa1 = LVEC_R(0.0);
    st->w_mag = w;
    st->w_m1 = k0 * k0 / (LVEC_R(1.0) + w);
    st->w_hat[0] = LVEC_R(0.0);
    st->w_hat[1] = LVEC_R(-1.0) / w;
    st->w_hat[2] = k0 / w;
    return LVEC_OK;
}

void lvec_anchor(lvec_state *st, const lvec_anomaly *an, lvec_time_t t0, const lvec_real l_O[3])
{
    const lvec_real *w = st->w_hat;
    lvec_real c0[3], d;
    int i;
    /* l in (tau, n, e_r) at nu0 */
    c0[0] = l_O[0] * an->cos_nu - l_O[2] * an->sin_nu;
    c0[1] = l_O[1];
    c0[2] = l_O[0] * an->sin_nu + l_O[2] * an->cos_nu;
    d = w[0] * c0[0] + w[1] * c0[1] + w[2] * c0[2];
    for (i = 0; i < 3; i++) { /* bound: 3 */
        st->cA[i] = w[i] * d;
        st->cB[i] = c0[i] - st->cA[i];
    }
    st->cC[0] = w[1] * c0[2] - w[2] * c0[1];
    st->cC[1] = w[2] * c0[0] - w[0] * c0[2];
    st->cC[2] = w[0] * c0[1] - w[1] * c0[0];
    st->t0 = t0;
    st->rev0 = an->rev;
    st->nu0 = an->nu;
}
