/*
 * model/rotation.c - the closed-form solution of the a0 term: kappa, the
 * rotation constants of an anchor, and l after a given change of anomaly.
 *
 * In the frame that turns with the Sun line, basis (tau, n, e_r) with
 * e_r = (sin nu, 0, cos nu), tau = de_r/dnu = (cos nu, 0, -sin nu), n = Y,
 * the averaged motion for a1 = 0 is dl/dnu = Omega x l with the constant
 * Omega = kappa0 e_r - n, i.e. (0, -1, kappa0). l turns rigidly about
 * w_hat = Omega/|Omega| at |Omega| = sqrt(1 + kappa0^2) per radian of nu.
 * With c0 = l at the anchor in that basis, Rodrigues' formula is
 *   c(phi) = cA + cB cos(phi) + cC sin(phi),
 *   cA = w_hat (w_hat . c0), cB = c0 - cA, cC = w_hat x c0,
 * so a prediction costs one sincos and six multiply-adds. cA has no tau
 * component (w_hat has none): the core keeps its other two.
 *
 * Phase. Over Delta nu = 2 pi dN + d from the anchor (dN whole orbits,
 * |d| < 2 pi), phi = |Omega| Delta nu = (1 + w_m1) (2 pi dN + d) with
 * w_m1 = |Omega| - 1 = kappa0^2 / (1 + |Omega|) (no cancellation), so modulo
 * 2 pi
 *   phi = d + w_m1 d + 2 pi frac(dN w_m1),
 * and frac(dN w_m1) is exact fixed-point arithmetic (orbit/phase.c,
 * lvec_turn_frac). At aphelion d steps by -2 pi and dN by +1: phi changes by
 * -2 pi (1 + w_m1) + 2 pi w_m1 = -2 pi exactly, so l is continuous there,
 * and nothing in the phase grows with dN.
 */

/** Largest |kappa0| accepted: keeps |phi| within the accurate range of
 *  lvec_sincos (|w_m1 d| <= 2 pi KAPPA_MAX). */
#define LVEC_KAPPA_MAX LVEC_R(1000.0)
/** Largest |kappa1| accepted (the a1 solution's range). */
#define LVEC_KAPPA1_MAX LVEC_R(1000.0)

/** kappa0, kappa1 and the rotation rate of a configuration and |L|. */
typedef struct {
    lvec_real k0, k1; /* [-] kappa0, kappa1 */
    lvec_real w_mag;  /* [-] |Omega| = sqrt(1 + kappa0^2) */
    lvec_real w_m1;   /* [-] |Omega| - 1 */
} lvec_kappa;

/* kappa from a0, a1, F, G, kscale = r0^2 / sqrt(mu p) and |L| >= LVEC_L_MIN.
 * The ranges are tested before the divisions, which then cannot overflow.
 * LVEC_E_RANGE beyond LVEC_KAPPA_MAX, LVEC_KAPPA1_MAX. */
static lvec_status lvec_kappa_of(lvec_real a0, lvec_real a1, lvec_real F, lvec_real G,
                                 lvec_real kscale, lvec_real L, lvec_kappa *k)
{
    const lvec_real num0 = a0 * F * kscale;
    const lvec_real num1 = a1 * G * kscale;
    lvec_real w;
    if (!(lvec_abs(num0) <= LVEC_KAPPA_MAX * L) || !(lvec_abs(num1) <= LVEC_KAPPA1_MAX * L)) {
        return LVEC_E_RANGE;
    }
    k->k0 = num0 / L;
    k->k1 = num1 / L;
    w = lvec_sqrt(LVEC_R(1.0) + k->k0 * k->k0);
    k->w_mag = w;
    k->w_m1 = k->k0 * k->k0 / (LVEC_R(1.0) + w);
    return LVEC_OK;
}

/* kscale = r0^2 / sqrt(mu p) [s] of a checked configuration: in [1e-20, 1e33]
 * over the domain of r0, p, mu. */
static lvec_real lvec_kscale_of(const lvec_cfg *cfg)
{
    return (cfg->r0 / lvec_sqrt(cfg->p)) * (cfg->r0 / lvec_sqrt(cfg->mu));
}

#if LVEC_WITH_EST
/* The kappa per torque of a model block [1/(N m)]: kf[0] = d kappa0 / d a0 =
 * F kscale / |L|, kf[1] = d kappa1 / d a1 = G kscale / |L|. In float,
 * LVEC_E_RANGE where kscale / |L| exceeds the real's range (kf untouched;
 * checked before the division, so nothing overflows); in double it cannot
 * (kscale <= 1e33, |L| >= 1e-9). */
static lvec_status lvec_kappa_per_torque(const lvec_model *m, lvec_real kf[2])
{
    const lvec_real ks = lvec_kscale_of(&m->cfg);
    const lvec_real L = m->prim.L;
#if !LVEC_DOUBLE
    if (L < LVEC_R(1.0) && !(ks <= L * LVEC_REAL_MAX)) {
        return LVEC_E_RANGE;
    }
#endif
    kf[0] = m->F * (ks / L);
    kf[1] = m->G * (ks / L);
    return LVEC_OK;
}
#endif

/* l_O (unit) at anomaly (cos_nu, sin_nu) in the turning frame (tau, n, e_r). */
static void lvec_to_turning(const lvec_real l_O[3], lvec_real cos_nu, lvec_real sin_nu,
                            lvec_real c[3])
{
    c[0] = l_O[0] * cos_nu - l_O[2] * sin_nu;
    c[1] = l_O[1];
    c[2] = l_O[0] * sin_nu + l_O[2] * cos_nu;
}

/* c in (tau, n, e_r) back to OXYZ at anomaly (cos_nu, sin_nu). */
static void lvec_from_turning(const lvec_real c[3], lvec_real cos_nu, lvec_real sin_nu,
                              lvec_real l_O[3])
{
    l_O[0] = c[0] * cos_nu + c[2] * sin_nu;
    l_O[1] = c[1];
    l_O[2] = c[2] * cos_nu - c[0] * sin_nu;
}

/* The rotation constants cA, cB, cC of the core for c0 = l at the anchor in
 * (tau, n, e_r), and the turn rate. */
static void lvec_rot_anchor(const lvec_kappa *k, const lvec_real c0[3], lvec_core *core)
{
    const lvec_real w[3] = {LVEC_R(0.0), LVEC_R(-1.0) / k->w_mag, k->k0 / k->w_mag};
    const lvec_real d = lvec_dot3(w, c0);
    /* cA = w_hat d has no tau component (w_hat = (0, -1, kappa0) / |Omega|) */
    core->cA_nr[0] = w[1] * d;
    core->cA_nr[1] = w[2] * d;
    core->cB[0] = c0[0];
    core->cB[1] = c0[1] - core->cA_nr[0];
    core->cB[2] = c0[2] - core->cA_nr[1];
    core->cC[0] = w[1] * c0[2] - w[2] * c0[1];
    core->cC[1] = w[2] * c0[0] - w[0] * c0[2];
    core->cC[2] = w[0] * c0[1] - w[1] * c0[0];
    core->w_m1 = k->w_m1;
    core->turn_q64 = lvec_turn_q64(k->w_m1); /* w_m1 < KAPPA_MAX < 2^31 */
}

/* l in (tau, n, e_r) after dN whole orbits and d = nu - nu0 [rad] (|d| < 2 pi),
 * and the cosine and sine of the rotation's phase phi in cs. */
static void lvec_rot_eval(const lvec_core *core, int32_t dN, lvec_real d, lvec_real c[3], lvec_real cs[2])
{
    const lvec_real f = lvec_turn_frac(dN, core->turn_q64);
    const lvec_real phi = d + (core->w_m1 * d + LVEC_2PI * f);
    lvec_real cp, sp;
    lvec_sincos(phi, &sp, &cp);
    cs[0] = cp;
    cs[1] = sp;
    c[0] = core->cB[0] * cp + core->cC[0] * sp;
    c[1] = core->cA_nr[0] + core->cB[1] * cp + core->cC[1] * sp;
    c[2] = core->cA_nr[1] + core->cB[2] * cp + core->cC[2] * sp;
}
