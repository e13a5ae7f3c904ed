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
 *
 * With kappa1 != 0 (the a1 cos(eps) term) Omega depends on l and the motion
 * is the elliptic-function solution of lvec_a1.c, set up here through the
 * anchor; the rotation constants are still kept (they are the kappa1 -> 0
 * limit and cost nothing).
 */
#include "lvec_internal.h"
#include "lvec_math.h"

lvec_status lvec_kappa_set(lvec_state *st)
{
    /* |a0 F kscale| <= KAPPA_MAX L and |a1 G kscale| <= A1_KMAX L are tested
     * before the divisions, which then cannot overflow (L >= LVEC_L_MIN:
     * init, re-anchor and restore check it) */
    const lvec_real num0 = st->a0 * st->F * st->kscale;
    const lvec_real num1 = st->a1 * st->G * st->kscale;
    lvec_real k0, k1, w;
    if (!(lvec_abs(num0) <= LVEC_KAPPA_MAX * st->L) || !(lvec_abs(num1) <= LVEC_A1_KMAX * st->L)) {
        return LVEC_E_RANGE;
    }
    k0 = num0 / st->L;
    k1 = num1 / st->L;
    w = lvec_sqrt(LVEC_R(1.0) + k0 * k0);
    st->kappa0 = k0;
    st->kappa1 = k1;
    st->flags &= ~(LVEC_FLAG_A1 | LVEC_FLAG_A1_ROOTS4 | LVEC_FLAG_A1_EQUILIBRIUM | LVEC_FLAG_A1_NEAR_SEP);
    if (k1 != LVEC_R(0.0)) {
        st->flags |= LVEC_FLAG_A1;
    }
    st->period_nu = LVEC_2PI / w;
    st->w_mag = w;
    st->w_m1 = k0 * k0 / (LVEC_R(1.0) + w);
    st->w_hat[0] = LVEC_R(0.0);
    st->w_hat[1] = LVEC_R(-1.0) / w;
    st->w_hat[2] = k0 / w;
    return LVEC_OK;
}

/* The a1 part of an anchor: sol_a1, its flags and period_nu from kappa0,
 * kappa1 and c0 (l at the anchor in (tau, n, e_r)). */
static lvec_status lvec_anchor_a1(lvec_state *st, const lvec_real c0[3])
{
    lvec_status rc = lvec_a1_setup(st->kappa0, st->kappa1, c0, &st->sol_a1);
    if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: a1 setup cannot fail after kappa_set (docs/robustness.md) */
        return rc;
    }
    st->flags &= ~(LVEC_FLAG_A1_ROOTS4 | LVEC_FLAG_A1_EQUILIBRIUM | LVEC_FLAG_A1_NEAR_SEP);
    st->flags |= (((st->sol_a1.flags & LVEC_A1_F_ROOTS4) != 0u) ? LVEC_FLAG_A1_ROOTS4 : 0u) |
                 (((st->sol_a1.flags & LVEC_A1_F_FIXED) != 0u) ? LVEC_FLAG_A1_EQUILIBRIUM : 0u) |
                 (((st->sol_a1.flags & LVEC_A1_F_NEAR_SEP) != 0u) ? LVEC_FLAG_A1_NEAR_SEP : 0u);
    st->period_nu = st->sol_a1.period_nu;
    return LVEC_OK;
}

lvec_status lvec_anchor(lvec_state *st, const lvec_anomaly *an, lvec_time_t t0,
                        const lvec_real l_O[3])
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
    if ((st->flags & LVEC_FLAG_A1) != 0u) {
        lvec_status rc = lvec_anchor_a1(st, c0);
        if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: a1 setup cannot fail after kappa_set (docs/robustness.md) */
            return rc;
        }
    }
    st->t0 = t0;
    st->rev0 = an->rev;
    st->nu0 = an->nu;
    return LVEC_OK;
}

lvec_status lvec_l_norm(const lvec_real L_O[3], lvec_real *L)
{
    if (!lvec_vec_within(L_O, 3, LVEC_LCOMP_MAX)) {
        return LVEC_E_RANGE;
    }
    *L = lvec_sqrt(L_O[0] * L_O[0] + L_O[1] * L_O[1] + L_O[2] * L_O[2]);
    if (!(*L >= LVEC_L_MIN)) {
        return LVEC_E_L_ZERO;
    }
    return LVEC_OK;
}

lvec_status lvec_restart(lvec_state *s, lvec_state *st, const lvec_real L_O[3], lvec_real L,
                         lvec_time_t t)
{
    lvec_anomaly an;
    lvec_real l_O[3];
    lvec_status rc;
    rc = lvec_kappa_set(s);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_anomaly_at(s, t, &an);
    if (rc != LVEC_OK) {
        return rc;
    }
    l_O[0] = L_O[0] / L;
    l_O[1] = L_O[1] / L;
    l_O[2] = L_O[2] / L;
    rc = lvec_anchor(s, &an, t, l_O);
    if (rc != LVEC_OK) { /* LCOV_EXCL_BR_LINE: a1 setup cannot fail after kappa_set (docs/robustness.md) */
        return rc;
    }
    lvec_state_seal(s);
    *st = *s;
    return LVEC_OK;
}
