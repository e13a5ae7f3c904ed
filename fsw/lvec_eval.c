/*
 * lvec_eval.c - the closed-form prediction at a given true anomaly.
 *
 * Rotation phase from the anchor: phi = |Omega| (nu_total - nu0_total).
 * With nu_total - nu0_total = 2 pi dN + d (dN whole revolutions,
 * |d| < 2 pi), phi = |Omega| d + 2 pi dN |Omega| and, modulo 2 pi,
 *   phi = |Omega| d + 2 pi frac((|Omega| - 1) dN),
 * where |Omega| - 1 = kappa0^2 / (1 + |Omega|) is small and exact to the
 * build's precision. So the phase keeps its precision over any number of
 * revolutions, even in float. Then back to OXYZ from (tau, n, e_r) and the
 * angles:
 *   chi = atan2(l.tau, l.e_r), rho = atan2(|l x n|, l.n),
 *   eps_L = atan2(|l x e_r|, l.e_r), sigma = chi + nu.
 */
#include "lvec_internal.h"
#include "lvec_math.h"

lvec_status lvec_eval(const lvec_state *st, const lvec_anomaly *an, lvec_out *out)
{
    int32_t dN;
    lvec_real x, f, phi, cp, sp, c[3], sig;
    int32_t k;
    if (an->rev - (int64_t)st->rev0 > LVEC_DREV_MAX || an->rev - (int64_t)st->rev0 < -LVEC_DREV_MAX) {
        return LVEC_E_TIME;
    }
    dN = an->rev - st->rev0;
    if ((st->flags & LVEC_FLAG_A1) != 0u) {
        lvec_status rc = lvec_a1_eval(&st->sol_a1, dN, an->nu - st->nu0, c);
        if (rc != LVEC_OK) {
            return rc;
        }
    } else {
        x = st->w_m1 * (lvec_real)dN; /* |x| <= 1e9 */
        k = (int32_t)(x + ((x < LVEC_R(0.0)) ? LVEC_R(-0.5) : LVEC_R(0.5)));
        f = x - (lvec_real)k;
        phi = st->w_mag * (an->nu - st->nu0) + LVEC_2PI * f;
        lvec_sincos(phi, &sp, &cp);
        c[0] = st->cA[0] + st->cB[0] * cp + st->cC[0] * sp;
        c[1] = st->cA[1] + st->cB[1] * cp + st->cC[1] * sp;
        c[2] = st->cA[2] + st->cB[2] * cp + st->cC[2] * sp;
    }
    out->l_O[0] = c[0] * an->cos_nu + c[2] * an->sin_nu;
    out->l_O[1] = c[1];
    out->l_O[2] = c[2] * an->cos_nu - c[0] * an->sin_nu;
    {
        const lvec_real t2 = c[0] * c[0]; /* the sines are >= 0: half-plane atan2 */
        out->chi = lvec_atan2(c[0], c[2]);
        out->rho = lvec_atan2_hp(lvec_sqrt(t2 + c[2] * c[2]), c[1]);
        out->eps_L = lvec_atan2_hp(lvec_sqrt(t2 + c[1] * c[1]), c[2]);
    }
    sig = out->chi + an->nu;
    if (sig >= LVEC_PI) {
        sig -= LVEC_2PI;
    } else if (sig < -LVEC_PI) {
        sig += LVEC_2PI;
    }
    out->sigma = sig;
    out->nu_frac = an->nu;
    out->rev = an->rev;
    out->nu = LVEC_2PI * (lvec_real)an->rev + an->nu;
    out->R = st->p / (LVEC_R(1.0) + st->e * an->cos_nu);
    return LVEC_OK;
}
