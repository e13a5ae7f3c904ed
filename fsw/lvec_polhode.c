/*
 * lvec_polhode.c - averages of the body z axis over torque-free motion.
 *
 * Method (THEORY.md, "The averages F and G for any ordering of the moments";
 * docs/polhode.md): sort the moments I1 <= I2 <= I3, remembering where body z
 * went. D = L^2/(2T). D > I2: the polhode circulates about I3 (AXIS_MAX),
 * D < I2: about I1 (AXIS_MIN). With d1 = D - I1, d2 = D - I2, d3 = I3 - D,
 * eij = Ii - Ij, for AXIS_MAX
 *   k^2 = (e21/d1)(d3/e32),     1 - k^2 = (d2/d1)(e31/e32),
 *   a1^2 = (I1/D)(d3/e31) [cn], a2^2 = (I2/D)(d3/e32) [sn], a3^2 = (I3/D)(d1/e31) [dn],
 * and AXIS_MIN is the same with 1 and 3 swapped (d1 <-> d3, e21 <-> e32; the
 * signs work out so that every factor above is >= 0). Each factor is a ratio
 * in [0, 1] or a ratio of two differences of the moments, so nothing
 * overflows and 1 - k^2 never comes from 1 - k^2. With agm = pi/(2K) and
 * s = (K - E)/(k^2 K) from lvec_ellip_agm:
 *   dn: F = sign(cos_lz) a agm, <cos^2> = a^2 (1 - k^2 s)
 *   cn: F = 0,                  <cos^2> = a^2 (1 - s)
 *   sn: F = 0,                  <cos^2> = a^2 s
 *   G = (3 <cos^2> - 1)/2.
 * Limits, none of them by dividing through:
 *   - k^2 = 0 (two equal moments with D off the pair, or a pure spin): the
 *     formulas above are finite there (agm = 1, s = 1/2 exactly).
 *   - D within LVEC_POLHODE_D_TOL of I1 or I3 (inside or outside): snapped to
 *     it. Outside by more: LVEC_E_ENERGY. A pure spin (PURE_SPIN) about an
 *     axis whose moment is not shared has a = 1 or 0 exactly.
 *   - D == I2 with I2 equal to I1 or I3 (after the snap): l is fixed in the
 *     body along a direction that is principal only because two moments are
 *     equal. F = cos_lz, <cos^2> = cos_lz^2 if z is one of the equal pair,
 *     F = 0, <cos^2> = 0 otherwise. PURE_SPIN | EQUAL_MOMENTS, t_nut = 0.
 *   - D == I2, moments distinct: SEPARATRIX, k^2 = 1, the K -> infinity
 *     limits: F = 0, <cos^2> = 1 if z is the I2 axis, else 0. t_nut = 0.
 *   - all moments equal: SPHERE. omega is parallel to L, the body spins
 *     rigidly about l and l.k stays at cos_lz: F = cos_lz,
 *     <cos^2> = cos_lz^2. sep = 0, k^2 = 0, t_nut = 0. (THEORY.md lists
 *     "F = 0, G = 0" for a sphere; that holds only for cos_lz = 0 here -
 *     the full-dynamics reference in sim_host shows L turning for a
 *     spherical inertia with an offset centre of pressure.)
 * Nutation period of l.k in the body frame: dn 2K/beta, cn and sn 4K/beta,
 * beta^2 = e32 d1 L^2/(D I1 I2 I3) (AXIS_MAX), e21 d3 L^2/(D I1 I2 I3)
 * (AXIS_MIN); 0 when l is fixed in the body or at the separatrix.
 *
 * Accuracy (test/test_polhode.c against test/vectors/polhode_vectors.h,
 * inputs rounded to the build's precision first): see docs/polhode.md.
 */
#include "lvec_polhode.h"
#include "lvec_ellip.h"
#include "lvec_math.h"

/* Accepted distance of D from I1 or I3, relative, before LVEC_E_ENERGY;
 * closer than this D is snapped to the end point. The caller's T and D
 * carry a few roundings each. */
#define LVEC_POLHODE_D_TOL (LVEC_R(8.0) * LVEC_EPS)

/* Form of the body-z component of l over the polhode. */
enum { FORM_DN, FORM_CN, FORM_SN };

/* Sort v ascending in place, carrying the body-axis index in ix. */
static void sort3(lvec_real v[3], int ix[3])
{
    /* Three compare-exchanges (0,1), (1,2), (0,1): a sorting network. */
    static const int pa[3] = {0, 1, 0};
    for (int k = 0; k < 3; k++) {
        int i = pa[k];
        if (v[i + 1] < v[i]) {
            lvec_real tv = v[i];
            int ti = ix[i];
            v[i] = v[i + 1];
            ix[i] = ix[i + 1];
            v[i + 1] = tv;
            ix[i + 1] = ti;
        }
    }
}

lvec_status lvec_polhode_avg(const lvec_real inertia_B[3], lvec_real L, lvec_real T,
                             lvec_real cos_lz, lvec_real sep_tol, lvec_polhode *out)
{
    lvec_real I[3] = {inertia_B[0], inertia_B[1], inertia_B[2]};
    int ix[3] = {0, 1, 2};
    sort3(I, ix);
    int zpos = (ix[0] == 2) ? 0 : ((ix[1] == 2) ? 1 : 2);

    /* D = (L/2)(L/T): L/T = 2D/L, so no intermediate exceeds max(L, D). */
    lvec_real D = (LVEC_R(0.5) * L) * (L / T);
    if (!lvec_finite(D)) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_ENERGY;
    }
    lvec_real tol1 = LVEC_POLHODE_D_TOL * I[0];
    lvec_real tol3 = LVEC_POLHODE_D_TOL * I[2];
    if (D < I[0] - tol1 || D > I[2] + tol3) {
        return LVEC_E_ENERGY;
    }
    if (lvec_abs(D - I[0]) <= tol1) {
        D = I[0];
    } else if (lvec_abs(D - I[2]) <= tol3) {
        D = I[2];
    }

    if (!(D >= I[0]) || !(D <= I[2])) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_ENERGY; /* every ratio below assumes I1 <= D <= I3 */
    }
    const lvec_real e21 = I[1] - I[0];
    const lvec_real e32 = I[2] - I[1];
    const lvec_real e31 = I[2] - I[0];
    const lvec_real d1 = D - I[0];
    const lvec_real d2 = D - I[1];
    const lvec_real d3 = I[2] - D;
    const lvec_real sgn = (cos_lz < LVEC_R(0.0)) ? LVEC_R(-1.0) : LVEC_R(1.0);

    lvec_polhode r;
    r.flags = 0u;
    r.t_nut = LVEC_R(0.0);
    r.sep = LVEC_R(0.0);
    r.k2 = LVEC_R(0.0);
    r.m1 = LVEC_R(1.0);
    if (e21 == LVEC_R(0.0) || e32 == LVEC_R(0.0)) {
        r.flags |= LVEC_FLAG_EQUAL_MOMENTS;
    }
    lvec_real F = LVEC_R(0.0);
    lvec_real c2 = LVEC_R(0.0); /* <cos^2 theta> */

    if (e31 == LVEC_R(0.0)) {
        /* Sphere: l is fixed in the body, l.k = cos_lz for ever. */
        r.regime = LVEC_REGIME_SPHERE;
        r.flags |= LVEC_FLAG_PURE_SPIN | LVEC_FLAG_Z_CIRCULATES;
        F = cos_lz;
        c2 = cos_lz * cos_lz;
    } else {
        r.sep = d2 / e31;
        if (d2 == LVEC_R(0.0) && (e21 == LVEC_R(0.0) || e32 == LVEC_R(0.0))) {
            /* D == I2 == I1 (or I3): l fixed in the body, in the plane of the
             * equal pair; principal only because the pair is equal. */
            r.regime = (e21 == LVEC_R(0.0)) ? LVEC_REGIME_AXIS_MIN : LVEC_REGIME_AXIS_MAX;
            r.flags |= LVEC_FLAG_PURE_SPIN;
            int odd = (e21 == LVEC_R(0.0)) ? 2 : 0;
            if (zpos != odd) {
                lvec_real cz = cos_lz;
                if (cz > LVEC_R(1.0)) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
                    cz = LVEC_R(1.0);
                } else if (cz < LVEC_R(-1.0)) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
                    cz = LVEC_R(-1.0);
                }
                F = cz;
                c2 = cz * cz;
                r.flags |= LVEC_FLAG_Z_CIRCULATES;
            }
        } else if (d2 == LVEC_R(0.0)) {
            /* Exact separatrix, distinct moments: K -> infinity limits. */
            r.regime = LVEC_REGIME_SEPARATRIX;
            r.k2 = LVEC_R(1.0);
            r.m1 = LVEC_R(0.0);
            c2 = (zpos == 1) ? LVEC_R(1.0) : LVEC_R(0.0);
        } else {
            /* Circulation. Map AXIS_MIN onto AXIS_MAX by swapping 1 <-> 3:
             * c = circulation axis, o = opposite end, with dc = |D - Ic|,
             * do = |D - Io|, ecm = |Ic - I2|, eom = |I2 - Io|. */
            const bool amax = (d2 > LVEC_R(0.0));
            const int c = amax ? 2 : 0;
            const int o = 2 - c;
            const lvec_real dc = amax ? d3 : d1;  /* 0 at a pure spin */
            const lvec_real dof = amax ? d1 : d3; /* > |d2| > 0 */
            const lvec_real ecm = amax ? e32 : e21;
            const lvec_real eom = amax ? e21 : e32;
            const lvec_real ad2 = lvec_abs(d2);
            r.regime = amax ? LVEC_REGIME_AXIS_MAX : LVEC_REGIME_AXIS_MIN;
            /* ad2 <= ecm, dc < ecm, eom < dof: each ratio in [0, 1]. */
            lvec_real k2 = (eom / dof) * (dc / ecm);
            lvec_real m1 = (ad2 / dof) * (e31 / ecm);
            if (k2 > LVEC_R(1.0)) {
                k2 = LVEC_R(1.0);
            }
            if (m1 > LVEC_R(1.0)) {
                m1 = LVEC_R(1.0);
            }
            r.k2 = k2;
            r.m1 = m1;
            if (dc == LVEC_R(0.0)) {
                r.flags |= LVEC_FLAG_PURE_SPIN;
            }
            int form;
            lvec_real a2;
            if (zpos == c) {
                form = FORM_DN;
                a2 = (I[c] / D) * (dof / e31);
            } else if (zpos == o) {
                form = FORM_CN;
                a2 = (I[o] / D) * (dc / e31);
            } else {
                form = FORM_SN;
                a2 = (I[1] / D) * (dc / ecm);
            }
            if (a2 > LVEC_R(1.0)) {
                a2 = LVEC_R(1.0);
            }
            lvec_real agm, s;
            lvec_ellip_agm(k2, m1, &agm, &s);
            if (form == FORM_DN) {
                F = sgn * lvec_sqrt(a2) * agm;
                c2 = a2 * (LVEC_R(1.0) - k2 * s);
                r.flags |= LVEC_FLAG_Z_CIRCULATES;
            } else if (form == FORM_CN) {
                c2 = a2 * (LVEC_R(1.0) - s);
            } else {
                c2 = a2 * s;
            }
            if (dc > LVEC_R(0.0)) {
                /* beta^2 from the header as L^2 times ratios (2T = L^2/D),
                 * so that nothing overflows for large L. */
                lvec_real bq = amax ? (e32 / I[2]) * (d1 / D) / (I[0] * I[1])
                                    : (e21 / I[0]) * (d3 / D) / (I[1] * I[2]);
                lvec_real beta = L * lvec_sqrt(bq);
                /* 2K = pi/agm: dn period 2K/beta, cn and sn 4K/beta. */
                lvec_real per = LVEC_PI / (agm * beta);
                r.t_nut = (form == FORM_DN) ? per : LVEC_R(2.0) * per;
            }
        }
    }
    r.G = LVEC_R(1.5) * c2 - LVEC_R(0.5);
    r.F = F;
    /* with two equal moments there is no separatrix to be near */
    if (e21 != LVEC_R(0.0) && e32 != LVEC_R(0.0) && lvec_abs(r.sep) < sep_tol) {
        r.flags |= LVEC_FLAG_NEAR_SEPARATRIX;
    }
    if (!lvec_finite(r.F) || !lvec_finite(r.G) || !lvec_finite(r.k2) || !lvec_finite(r.m1) || /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        !lvec_finite(r.sep) || !lvec_finite(r.t_nut)) { /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
        return LVEC_E_RANGE;
    }
    *out = r;
    return LVEC_OK;
}
