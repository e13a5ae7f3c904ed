/*
 * model/polhode.c - averages of the torque axis over the torque-free motion
 * (Euler-Poinsot): F = <l.k>, G = (3 <(l.k)^2> - 1) / 2, the regime, the
 * polhode's elliptic parameter and the nutation period.
 *
 * Method (docs/polhode.md): sort the moments I1 <= I2 <= I3, remembering
 * where body z went. D = |L|^2/(2T) in [I1, I3]. D > I2: the polhode
 * circulates about I3 (AXIS_MAX), D < I2: about I1 (AXIS_MIN). With
 * d1 = D - I1, d2 = D - I2, d3 = I3 - D, eij = Ii - Ij, for AXIS_MAX
 *   k^2 = (e21/d1)(d3/e32),     1 - k^2 = (d2/d1)(e31/e32),
 *   a1^2 = (I1/D)(d3/e31) [cn], a2^2 = (I2/D)(d3/e32) [sn], a3^2 = (I3/D)(d1/e31) [dn],
 * and AXIS_MIN is the same with 1 and 3 swapped (d1 <-> d3, e21 <-> e32; the
 * signs work out so that every factor is >= 0). Each factor is a ratio in
 * [0, 1] or a ratio of two differences of the moments, so nothing overflows
 * and 1 - k^2 never comes from 1 - k^2. With agm = pi/(2K) and
 * s = (K - E)/(k^2 K) from lvec_ellip_agm, the body components of l average
 * to
 *   circulation axis (dn):  <l_c> = sign a_c agm,   <l_c^2> = a_c^2 (1 - k^2 s)
 *   opposite end     (cn):  <l_o> = 0,              <l_o^2> = a_o^2 (1 - s)
 *   middle axis      (sn):  <l_2> = 0,              <l_2^2> = a_2^2 s
 * and, the cross terms <l_i l_j> vanishing (docs/theory.md), for the torque
 * axis k (unit, components k_i on the sorted principal axes, model/
 * principal.c): F = k_c <l_c>, <(l.k)^2> = sum k_i^2 <l_i^2>. The sign of
 * F = |k_c| |<l_c>| sign(k_c l_c) is the sign the anchor's cos_lk carries
 * (api/init.c forms it; for k on a principal axis it is that of l.k).
 *
 * Limits, none of them by dividing through:
 *   - k^2 = 0 (two equal moments with D off the pair, or a pure spin): the
 *     formulas are finite there (agm = 1, s = 1/2 exactly).
 *   - D within LVEC_POLHODE_ROUND (relative) of I1 or I3, inside or outside:
 *     snapped to it (the caller's D carries a few roundings). Outside by
 *     more: LVEC_E_ENERGY. A pure spin (PURE_SPIN) about an axis whose moment
 *     is not shared then has a = 1 or 0 exactly.
 *   - Two equal moments and D within LVEC_POLHODE_SNAP (1e-6, relative, the
 *     same in both builds) of the pair: D is taken as the pair's moment and l
 *     as fixed in the body, in the plane of the pair (PURE_SPIN |
 *     EQUAL_MOMENTS): F = cos_lk, <(l.k)^2> = cos_lk^2, t_nut = 0. The snap is
 *     physical, not a rounding allowance: a float D cannot tell such a body
 *     from the pair (its D carries ~1e-7 relative), and both builds must
 *     take the same branch for the same body. Its nutation period is very
 *     long; docs/polhode.md discusses what that means for the averaging.
 *   - D == I2, moments distinct: SEPARATRIX, k^2 = 1, the K -> infinity
 *     limits: F = 0, <l_2^2> = 1, the others 0; t_nut = 0.
 *   - all moments equal: SPHERE. omega is parallel to L, the body spins
 *     rigidly about l and l.k stays at cos_lk: F = cos_lk,
 *     <(l.k)^2> = cos_lk^2, sep = 0, k^2 = 0, t_nut = 0. (The usual
 *     statement "F = 0, G = 0" for a sphere holds only for cos_lk = 0 - the
 *     full-dynamics reference in sim_host shows L turning for a spherical
 *     inertia with an offset centre of pressure; docs/theory.md, section 5.)
 * Nutation period of l.k in the body frame: dn 2K/beta, cn and sn 4K/beta,
 * beta^2 = e32 d1 L^2/(D I1 I2 I3) (AXIS_MAX), e21 d3 L^2/(D I1 I2 I3)
 * (AXIS_MIN); 0 when l is fixed in the body or on the separatrix.
 *
 * Accuracy (test/test_polhode.c against test/vectors/polhode_vectors.h,
 * inputs rounded to the build's precision first): see docs/polhode.md.
 */

/* Accepted distance of D from I1 or I3, relative, before LVEC_E_ENERGY;
 * closer than this D is snapped to the end point (rounding of the caller's D). */
#define LVEC_POLHODE_ROUND (LVEC_R(8.0) * LVEC_EPS)
/* Distance of D from an equal pair of moments, relative, below which l is
 * taken as fixed in the body (physical; the same in both builds). */
#define LVEC_POLHODE_SNAP LVEC_R(1.0e-6)

/** What the polhode averages give. */
typedef struct {
    lvec_real F;     /* [-] <l.k>, with the sign of cos_lk */
    lvec_real G;     /* [-] (3 <(l.k)^2> - 1) / 2 */
    lvec_real k2;    /* [-] elliptic parameter m = k^2 */
    lvec_real m1;    /* [-] 1 - k^2, formed without cancellation */
    lvec_real sep;   /* [-] (D - I2) / (Imax - Imin); 0 for a sphere */
    lvec_real t_nut; /* [s] period of l.k in the body frame; 0 if l is fixed in the body */
    uint32_t regime; /* lvec_regime */
    uint32_t flags;  /* LVEC_FLAG_* of the polhode (NEAR_SEPARATRIX against sep_tol) */
#if LVEC_WITH_ATTITUDE
    lvec_real amp[3]; /* [-] amplitudes a_i of l on the sorted axes (circulation; else 0) */
    lvec_real ks[3];  /* [-] the torque axis on the sorted axes */
#endif
} lvec_polhode;

/* The sorted moments and the sorted position of the torque axis. */
typedef struct {
    lvec_real I[3];  /* [kg m^2] I1 <= I2 <= I3 */
    lvec_real k[3];  /* [-] torque axis on the sorted axes */
    lvec_real D;     /* [kg m^2] after the snaps */
} lvec_polhode_in;

/* Sort the principal moments ascending (a sorting network of three
 * compare-exchanges), carrying the torque axis's components along and, in
 * pos, where each sorted axis came from. */
static void lvec_polhode_sort(const lvec_real I_P[3], const lvec_real k_P[3], lvec_polhode_in *in,
                              int pos[3])
{
    static const int pa[3] = {0, 1, 0};
    int k;
    for (k = 0; k < 3; k++) { /* bound: 3 */
        in->I[k] = I_P[k];
        in->k[k] = k_P[k];
        pos[k] = k;
    }
    for (k = 0; k < 3; k++) { /* bound: 3 */
        const int i = pa[k];
        if (in->I[i + 1] < in->I[i]) {
            const lvec_real tv = in->I[i], tk = in->k[i];
            const int tp = pos[i];
            in->I[i] = in->I[i + 1];
            in->k[i] = in->k[i + 1];
            pos[i] = pos[i + 1];
            in->I[i + 1] = tv;
            in->k[i + 1] = tk;
            pos[i + 1] = tp;
        }
    }
}

#if LVEC_WITH_ATTITUDE
/* The smallest and the largest of three moments [kg m^2], in any order (the
 * attitude's: the build's check of its D, its mean actions). */
static void lvec_moment_range(const lvec_real I[3], lvec_real *Imin, lvec_real *Imax)
{
    const lvec_real lo01 = (I[1] < I[0]) ? I[1] : I[0], hi01 = (I[1] < I[0]) ? I[0] : I[1];
    *Imin = (I[2] < lo01) ? I[2] : lo01;
    *Imax = (I[2] > hi01) ? I[2] : hi01;
}
#endif

/* The rule for a D [kg m^2] against the extreme moments Imin <= Imax (the
 * polhode's, the attitude's, and the build's check of the anchor attitude's D
 * use it): beyond either by more than LVEC_POLHODE_ROUND relative,
 * LVEC_E_ENERGY; within that distance of one, *D is snapped onto it. The
 * differences are compared, as the snap forms them (Imax + tol rounds up past
 * a D that is more than tol above Imax: such a D would pass and not be
 * snapped, and D - Imax < 0 reach a square root). */
static lvec_status lvec_D_onto_moments(lvec_real Imin, lvec_real Imax, lvec_real *D)
{
    const lvec_real tol1 = LVEC_POLHODE_ROUND * Imin, tol3 = LVEC_POLHODE_ROUND * Imax;
    const lvec_real d1 = *D - Imin, d3 = *D - Imax;
    if (!(d1 >= -tol1) || !(d3 <= tol3)) {
        return LVEC_E_ENERGY;
    }
    if (lvec_abs(d1) <= tol1) {
        *D = Imin;
    } else if (lvec_abs(d3) <= tol3) {
        *D = Imax;
    } else {
        /* D inside (Imin, Imax) */
    }
    return LVEC_OK;
}

/* D onto [I1, I3] (rounding) and onto an equal pair (physical). */
static lvec_status lvec_polhode_snap(lvec_polhode_in *in, lvec_real D)
{
    const lvec_real *I = in->I;
    if (lvec_D_onto_moments(I[0], I[2], &D) != LVEC_OK) {
        return LVEC_E_ENERGY;
    }
    if ((I[0] == I[1] || I[1] == I[2]) && lvec_abs(D - I[1]) <= LVEC_POLHODE_SNAP * I[1]) {
        D = I[1];
    }
    in->D = D;
    return LVEC_OK;
}

/* Circulation (D != I2): <l_c>, <l_i^2> on the sorted axes, k^2, m1, the
 * nutation period; fills r (but F, G). */
static void lvec_polhode_circ(const lvec_polhode_in *in, lvec_real L, lvec_real sgn,
                              lvec_polhode *r, lvec_real *mean_c, lvec_real mean2[3])
{
    const lvec_real *I = in->I;
    const lvec_real D = in->D;
    const lvec_real e21 = I[1] - I[0], e32 = I[2] - I[1], e31 = I[2] - I[0];
    const lvec_real d2 = D - I[1];
    const bool amax = (d2 > LVEC_R(0.0));
    const int c = amax ? 2 : 0;
    const int o = 2 - c;
    /* AXIS_MIN maps onto AXIS_MAX by swapping 1 <-> 3: c = circulation axis,
     * o = opposite end, dc = |D - Ic| (0 at a pure spin), dof = |D - Io| > |d2| > 0 */
    const lvec_real dc = amax ? (I[2] - D) : (D - I[0]);
    const lvec_real dof = amax ? (D - I[0]) : (I[2] - D);
    const lvec_real ecm = amax ? e32 : e21;
    const lvec_real eom = amax ? e21 : e32;
    lvec_real k2, m1, agm, s, ac2, ao2, a22;
    r->regime = amax ? (uint32_t)LVEC_REGIME_AXIS_MAX : (uint32_t)LVEC_REGIME_AXIS_MIN;
    /* |d2| <= ecm, dc < ecm, eom < dof: each ratio in [0, 1] */
    k2 = (eom / dof) * (dc / ecm);
    m1 = (lvec_abs(d2) / dof) * (e31 / ecm);
    k2 = (k2 > LVEC_R(1.0)) ? LVEC_R(1.0) : k2;
    m1 = (m1 > LVEC_R(1.0)) ? LVEC_R(1.0) : m1;
    r->k2 = k2;
    r->m1 = m1;
    if (dc == LVEC_R(0.0)) {
        r->flags |= LVEC_FLAG_PURE_SPIN;
    }
    ac2 = (I[c] / D) * (dof / e31);
    ao2 = (I[o] / D) * (dc / e31);
    a22 = (I[1] / D) * (dc / ecm);
    lvec_ellip_agm(k2, m1, &agm, &s);
    *mean_c = sgn * lvec_sqrt((ac2 > LVEC_R(1.0)) ? LVEC_R(1.0) : ac2) * agm;
#if LVEC_WITH_ATTITUDE
    /* the amplitudes in [0, 1]: dc < 0 by rounding (D an ulp beyond Ic,
     * which the polhode accepts) makes ao2 and a22 a rounding below 0 */
    r->amp[c] = lvec_sqrt((ac2 > LVEC_R(1.0)) ? LVEC_R(1.0) : ac2);
    r->amp[o] = lvec_sqrt((ao2 > LVEC_R(1.0)) ? LVEC_R(1.0) : ((ao2 > LVEC_R(0.0)) ? ao2 : LVEC_R(0.0)));
    r->amp[1] = lvec_sqrt((a22 > LVEC_R(1.0)) ? LVEC_R(1.0) : ((a22 > LVEC_R(0.0)) ? a22 : LVEC_R(0.0)));
#endif
    mean2[c] = ((ac2 > LVEC_R(1.0)) ? LVEC_R(1.0) : ac2) * (LVEC_R(1.0) - k2 * s);
    mean2[o] = ((ao2 > LVEC_R(1.0)) ? LVEC_R(1.0) : ao2) * (LVEC_R(1.0) - s);
    mean2[1] = ((a22 > LVEC_R(1.0)) ? LVEC_R(1.0) : a22) * s;
    if (dc > LVEC_R(0.0)) {
        /* beta^2 as L^2 times ratios (2T = L^2/D): nothing overflows for large L */
        const lvec_real bq = amax ? (e32 / I[2]) * ((D - I[0]) / D) / (I[0] * I[1])
                                  : (e21 / I[0]) * ((I[2] - D) / D) / (I[1] * I[2]);
        /* 2K = pi/agm: the dn period is 2K/beta, cn and sn 4K/beta */
        const lvec_real per = LVEC_PI / (agm * (L * lvec_sqrt(bq)));
        /* l.k has the dn period only when k lies on the circulation axis */
        r->t_nut = (in->k[o] == LVEC_R(0.0) && in->k[1] == LVEC_R(0.0)) ? per : LVEC_R(2.0) * per;
    }
}

/*
 * The principal moments I_P (any order, validated: in the domain, triangle
 * inequality) and the unit torque axis k_P on those axes (model/
 * principal.c). L [kg m^2/s] >= LVEC_L_MIN, D [kg m^2] in the moment
 * domain; cos_lk in [-1, 1]. Returns LVEC_OK or LVEC_E_ENERGY (D outside
 * [I1, I3] beyond rounding); out is written only on LVEC_OK.
 */
static LVEC_COLD lvec_status lvec_polhode_avg(const lvec_real I_P[3], const lvec_real k_P[3],
                                              lvec_real L, lvec_real D, lvec_real cos_lk,
                                              lvec_real sep_tol, lvec_polhode *out)
{
    lvec_polhode_in in;
    lvec_polhode r = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0), LVEC_R(0.0),
                      LVEC_R(0.0), 0u, 0u
#if LVEC_WITH_ATTITUDE
                      , {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)}, {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)}
#endif
    };
    lvec_real F = LVEC_R(0.0), c2 = LVEC_R(0.0), mean_c = LVEC_R(0.0);
    lvec_real mean2[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    lvec_real e21, e32, e31;
    int i, pos[3];
    lvec_polhode_sort(I_P, k_P, &in, pos);
    if (lvec_polhode_snap(&in, D) != LVEC_OK) {
        return LVEC_E_ENERGY;
    }
#if LVEC_WITH_ATTITUDE
    r.ks[0] = in.k[0];
    r.ks[1] = in.k[1];
    r.ks[2] = in.k[2];
#endif
    e21 = in.I[1] - in.I[0];
    e32 = in.I[2] - in.I[1];
    e31 = in.I[2] - in.I[0];
    if (e21 == LVEC_R(0.0) || e32 == LVEC_R(0.0)) {
        r.flags |= LVEC_FLAG_EQUAL_MOMENTS;
    }
    if (e31 == LVEC_R(0.0) || (in.D == in.I[1] && (r.flags & LVEC_FLAG_EQUAL_MOMENTS) != 0u)) {
        /* l fixed in the body (a sphere, or D on an equal pair): l.k = cos_lk for ever */
        r.regime = (e31 == LVEC_R(0.0)) ? (uint32_t)LVEC_REGIME_SPHERE
                   : (e21 == LVEC_R(0.0)) ? (uint32_t)LVEC_REGIME_AXIS_MIN
                                          : (uint32_t)LVEC_REGIME_AXIS_MAX;
        r.flags |= LVEC_FLAG_PURE_SPIN | LVEC_FLAG_K_CIRCULATES;
        F = cos_lk;
        c2 = cos_lk * cos_lk;
    } else if (in.D == in.I[1]) {
        /* exact separatrix, distinct moments: the K -> infinity limits */
        r.regime = (uint32_t)LVEC_REGIME_SEPARATRIX;
        r.k2 = LVEC_R(1.0);
        r.m1 = LVEC_R(0.0);
        c2 = in.k[1] * in.k[1];
    } else {
        const lvec_real sgn = (cos_lk < LVEC_R(0.0)) ? LVEC_R(-1.0) : LVEC_R(1.0);
        const int c = (in.D > in.I[1]) ? 2 : 0;
        lvec_polhode_circ(&in, L, sgn, &r, &mean_c, mean2);
        F = (in.k[c] != LVEC_R(0.0)) ? lvec_abs(in.k[c]) * mean_c : LVEC_R(0.0); /* +0, never -0 */
        if (in.k[c] != LVEC_R(0.0)) {
            r.flags |= LVEC_FLAG_K_CIRCULATES;
        }
        for (i = 0; i < 3; i++) { /* bound: 3 */
            c2 += (in.k[i] * in.k[i]) * mean2[i];
        }
    }
    if (e31 != LVEC_R(0.0)) {
        r.sep = (in.D - in.I[1]) / e31;
    }
    r.G = LVEC_R(1.5) * c2 - LVEC_R(0.5);
    r.F = F;
    /* with two equal moments there is no separatrix to be near */
    if ((r.flags & LVEC_FLAG_EQUAL_MOMENTS) == 0u && lvec_abs(r.sep) < sep_tol) {
        r.flags |= LVEC_FLAG_NEAR_SEPARATRIX;
    }
    *out = r;
    return LVEC_OK;
}

#if LVEC_WITH_TENSOR /* init's sign rule for an oblique k needs it */
/*
 * The principal axis about which l circulates for (I_P, D) - the axis whose
 * component of l keeps its sign - as an index into I_P, or -1 where l does
 * not circulate (l fixed in the body: a sphere or D on an equal pair; the
 * separatrix; D outside the moments). The same sort and snaps as
 * lvec_polhode_avg, so that init forms cos_lk's sign for the branch the
 * build takes.
 */
static int lvec_polhode_axis(const lvec_real I_P[3], lvec_real D)
{
    static const lvec_real k0[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    lvec_polhode_in in;
    int pos[3];
    lvec_polhode_sort(I_P, k0, &in, pos);
    if (lvec_polhode_snap(&in, D) != LVEC_OK || in.D == in.I[1] || in.I[0] == in.I[2]) {
        return -1;
    }
    return (in.D > in.I[1]) ? pos[2] : pos[0];
}
#endif
