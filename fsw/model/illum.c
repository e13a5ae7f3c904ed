/*
 * model/illum.c - the statistics of cos eps = k . e_r over the tumbling
 * cycle (docs/attitude.md, section 6): over the polhode and the precession
 * about l, which are independent away from resonances.
 *
 *   mean       <cos eps> = e_r . <k> = F z,  z = l . e_r = cos eps_L;
 *   second     <k k^T> = (1 - c2)/2 (Id - l l^T) + c2 l l^T, c2 = <(l.k)^2>
 *              = (2 G + 1)/3, so <cos^2 eps> = (1 - c2)/2 (1 - z^2) + c2 z^2;
 *   range      k sweeps every azimuth about l at every polar angle whose
 *              cosine lies in the polhode's range [lo, hi] of l . k, so the
 *              largest cos eps is the cosine of the angular distance from e_r
 *              to that band: hi z + s_hi s_L if z > hi, lo z + s_lo s_L if
 *              z < lo, 1 otherwise (s = sqrt(1 - x^2)); the least is minus
 *              the largest for -e_r.
 * A prediction costs one square root and no trigonometry.
 *
 * The band, from the polhode (model/polhode.c: amplitudes a_i on the sorted
 * principal axes, k on them): l . k = k_o a_o cn + k_2 a_2 sn + k_c s a_c dn
 * over the polhode phase, s the sign of l on the circulation axis (F's).
 * With k on one principal axis it is exact: s k_c a_c [sqrt(m1), 1] on the
 * circulation axis, +-|k_i| a_i on another; for an oblique k, the extremes
 * of LVEC_ILLUM_NS samples, each refined by LVEC_ILLUM_GOLD golden-section
 * steps (init only). l fixed in the body (a sphere, a pure spin, D on a pair
 * of equal moments): the band is the point F. On the separatrix the band is
 * taken as [-1, 1] (conservative: the motion passes arbitrarily close to
 * both ends of the middle axis).
 */

/** Samples of the polhode phase and golden-section steps of an oblique band. */
#define LVEC_ILLUM_NS 64
#define LVEC_ILLUM_GOLD 28

/* l . k at polhode phase th for f = co cn + c2 sn + cc dn (moduli kl, k1m). */
static lvec_real lvec_illum_f(const lvec_real co[3], const lvec_real *kl, const lvec_real *k1m, lvec_real th)
{
    lvec_real s, c, sn, cn, dn;
    lvec_sincos(th, &s, &c);
    lvec_jacobi_up(kl, k1m, LVEC_JACOBI_ITER, s, c, &sn, &cn, &dn);
    return co[0] * cn + co[1] * sn + co[2] * dn;
}

/* The largest of sg f over the period (sg = +-1): the best sample, then
 * golden-section steps on its two neighbouring intervals. */
static lvec_real lvec_illum_peak(const lvec_real co[3], const lvec_real *kl, const lvec_real *k1m, lvec_real sg)
{
    const lvec_real h = LVEC_2PI / (lvec_real)LVEC_ILLUM_NS;
    const lvec_real gr = LVEC_R(0.3819660112501051); /* (3 - sqrt 5) / 2 */
    lvec_real best = -LVEC_R(2.0), tb = LVEC_R(0.0), lo, hi, t1, t2, f1, f2;
    int j;
    for (j = 0; j < LVEC_ILLUM_NS; j++) { /* bound: LVEC_ILLUM_NS */
        const lvec_real jr = (lvec_real)j;
        const lvec_real th = h * jr - LVEC_PI;
        const lvec_real f = sg * lvec_illum_f(co, kl, k1m, th);
        if (f > best) {
            best = f;
            tb = th;
        }
    }
    lo = tb - h;
    hi = tb + h;
    t1 = lo + gr * (hi - lo);
    t2 = hi - gr * (hi - lo);
    f1 = sg * lvec_illum_f(co, kl, k1m, t1);
    f2 = sg * lvec_illum_f(co, kl, k1m, t2);
    for (j = 0; j < LVEC_ILLUM_GOLD; j++) { /* bound: LVEC_ILLUM_GOLD */
        if (f1 > f2) {
            hi = t2;
            t2 = t1;
            f2 = f1;
            t1 = lo + gr * (hi - lo);
            f1 = sg * lvec_illum_f(co, kl, k1m, t1);
        } else {
            lo = t1;
            t1 = t2;
            f1 = f2;
            t2 = hi - gr * (hi - lo);
            f2 = sg * lvec_illum_f(co, kl, k1m, t2);
        }
    }
    best = (f1 > best) ? f1 : best;
    best = (f2 > best) ? f2 : best;
    return sg * best;
}

/* The band [lo, hi] of l . k over a circulating polhode (ph: not the
 * separatrix, l not fixed in the body); sgn the sign of F's convention. */
static LVEC_COLD void lvec_illum_band(const lvec_polhode *ph, lvec_real sgn, lvec_real *lo, lvec_real *hi)
{
    const int c = (ph->regime == (uint32_t)LVEC_REGIME_AXIS_MAX) ? 2 : 0;
    const int o = 2 - c;
    const lvec_real s = ((ph->ks[c] < LVEC_R(0.0)) ? -sgn : sgn);
    /* f = co[0] cn + co[1] sn + co[2] dn */
    const lvec_real co[3] = {ph->ks[o] * ph->amp[o], ph->ks[1] * ph->amp[1], s * ph->ks[c] * ph->amp[c]};
    if (co[0] == LVEC_R(0.0) && co[1] == LVEC_R(0.0)) {
        /* on the circulation axis: dn in [sqrt(m1), 1] */
        const lvec_real kp = lvec_sqrt(ph->m1);
        *lo = (co[2] >= LVEC_R(0.0)) ? co[2] * kp : co[2];
        *hi = (co[2] >= LVEC_R(0.0)) ? co[2] : co[2] * kp;
    } else if (co[2] == LVEC_R(0.0) && (co[0] == LVEC_R(0.0) || co[1] == LVEC_R(0.0))) {
        /* on the opposite end (cn) or the middle axis (sn): +-|k_i| a_i */
        const lvec_real A = lvec_abs(co[0]) + lvec_abs(co[1]);
        *lo = -A;
        *hi = A;
    } else {
        lvec_real kl[LVEC_JACOBI_ITER], k1m[LVEC_JACOBI_ITER];
        lvec_landen(ph->k2, ph->m1, NULL, kl, k1m);
        *lo = lvec_illum_peak(co, kl, k1m, LVEC_R(-1.0));
        *hi = lvec_illum_peak(co, kl, k1m, LVEC_R(1.0));
    }
}

/* sqrt(1 - v^2) for |v| <= 1 (no cancellation near +-1). */
static lvec_real lvec_illum_sin(lvec_real v)
{
    return lvec_sqrt((LVEC_R(1.0) - v) * (LVEC_R(1.0) + v));
}

/* The illumination block of a build from its polhode averages ph and the
 * anchor's cos_lk (the sign of F's convention). Cannot fail. */
static LVEC_COLD void lvec_illum_write(const lvec_polhode *ph, lvec_real cos_lk, lvec_illumblk *b)
{
    lvec_real lo, hi;
    if ((ph->flags & LVEC_FLAG_PURE_SPIN) != 0u) {
        /* l fixed in the body: l . k = F for ever */
        lo = ph->F;
        hi = ph->F;
    } else if (ph->regime == (uint32_t)LVEC_REGIME_SEPARATRIX) {
        lo = LVEC_R(-1.0);
        hi = LVEC_R(1.0);
    } else {
        lvec_illum_band(ph, (cos_lk < LVEC_R(0.0)) ? LVEC_R(-1.0) : LVEC_R(1.0), &lo, &hi);
    }
    lo = (lo < LVEC_R(-1.0)) ? LVEC_R(-1.0) : ((lo > LVEC_R(1.0)) ? LVEC_R(1.0) : lo);
    hi = (hi < lo) ? lo : ((hi > LVEC_R(1.0)) ? LVEC_R(1.0) : hi);
    b->F = ph->F;
    b->c2 = (LVEC_R(2.0) * ph->G + LVEC_R(1.0)) / LVEC_R(3.0);
    b->lo[0] = lo;
    b->lo[1] = lvec_illum_sin(lo);
    b->hi[0] = hi;
    b->hi[1] = lvec_illum_sin(hi);
    lvec_block_seal(b, sizeof *b, LVEC_ILLUM_ID);
}

/* The statistics for z = l . e_r (any real; clamped to [-1, 1]). */
static LVEC_HOT void lvec_illum_of(const lvec_illumblk *b, lvec_real z, lvec_illum_stat *o)
{
    lvec_real sL, zz;
    zz = (z > LVEC_R(1.0)) ? LVEC_R(1.0) : ((z < LVEC_R(-1.0)) ? LVEC_R(-1.0) : z);
    sL = lvec_illum_sin(zz);
    o->cos_eps_mean = b->F * zz;
    o->cos2_eps_mean = LVEC_R(0.5) * (LVEC_R(1.0) - b->c2) * (LVEC_R(1.0) - zz * zz) + b->c2 * zz * zz;
    if (zz > b->hi[0]) {
        o->cos_eps_max = b->hi[0] * zz + b->hi[1] * sL;
    } else if (zz < b->lo[0]) {
        o->cos_eps_max = b->lo[0] * zz + b->lo[1] * sL;
    } else {
        o->cos_eps_max = LVEC_R(1.0);
    }
    if (-zz > b->hi[0]) {
        o->cos_eps_min = b->hi[0] * zz - b->hi[1] * sL;
    } else if (-zz < b->lo[0]) {
        o->cos_eps_min = b->lo[0] * zz - b->lo[1] * sL;
    } else {
        o->cos_eps_min = LVEC_R(-1.0);
    }
}
