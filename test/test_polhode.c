/*
 * test_polhode.c - lvec_polhode_avg (fsw/model/polhode.c) against
 * independent truth: the reference vectors (test/vectors, all six orderings
 * of the moments), analytic limits (axisymmetric precession, pure spins,
 * sphere, l fixed in the body on an equal pair, separatrix asymptote
 * K ~ ln(4/k')), relabelled axes, and brute-force averages of RK4-integrated
 * torque-free motion (test/support/rigid_rk4.c); and that the float and the
 * double module take the same branch for a body on an equal pair.
 * The polhode takes D = |L|^2/(2T); the test forms it from L and T as the
 * module's init does, D = (L/2)(L/T). Built for f32 and f64; the function is
 * static in the module's translation unit, which this test includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "lvec_module.c"
#include "support/rigid_rk4.h"
#include "vectors/polhode_vectors.h"

#define PI_D 3.14159265358979323846

/* Absolute tolerances on F, G, k2, about twice the measured maximum.
 * In f32 the inputs (moments, L, T, cos_lk) are rounded to float first, so the
 * error includes the conditioning of F, G in the inputs. */
#if LVEC_DOUBLE
/* some CSV values carry only 15 significant digits (e.g. row 16: 5e-15) */
#define TOL_FG 6e-15
#define TOL_K2 6e-15
#define TOL_LIM 1e-15
#else
#define TOL_FG 4e-6
#define TOL_K2 2e-6
#define TOL_LIM 6e-7
#endif
#define SEP_TOL LVEC_R(1e-3)

/* The averages from |L| and T: D = |L|^2/(2T) formed as the module's init
 * forms it (api/init.c), (L/2)(L/T). */
static lvec_status avg_lt(const lvec_real I[3], lvec_real L, lvec_real T, lvec_real cos_lk,
                          lvec_polhode *out)
{
    static const lvec_real k_z[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)}; /* body z, principal axes */
    const lvec_real D = lvec_D_of(L, T);
    return lvec_polhode_avg(I, k_z, L, D, cos_lk, SEP_TOL, out);
}

/* Inputs from a body-frame angular momentum, computed in double. */
static lvec_status run(const double I[3], const double Lb[3], lvec_polhode *out)
{
    double L = sqrt(Lb[0] * Lb[0] + Lb[1] * Lb[1] + Lb[2] * Lb[2]);
    double T = 0.5 * (Lb[0] * Lb[0] / I[0] + Lb[1] * Lb[1] / I[1] + Lb[2] * Lb[2] / I[2]);
    lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
    return avg_lt(Ir, (lvec_real)L, (lvec_real)T, (lvec_real)(Lb[2] / L), out);
}

static void test_vectors(void **state)
{
    (void)state;
    double ef = 0.0, eg = 0.0, ek = 0.0;
    for (size_t i = 0; i < POLHODE_NVEC; i++) {
        const polhode_vec *v = &polhode_vectors[i];
        lvec_polhode o;
        assert_int_equal(run(v->inertia_B, v->L_B, &o), LVEC_OK);
        double dF = fabs((double)o.F - v->F), dG = fabs((double)o.G - v->G);
        double dk = fabs((double)o.k2 - v->k2);
        if (dF > ef) ef = dF;
        if (dG > eg) eg = dG;
        if (dk > ek) ek = dk;
        /* form: dn <=> z circulates (F != 0 possible); cn, sn => F == 0 exactly */
        bool dn = (o.flags & LVEC_FLAG_K_CIRCULATES) != 0u;
        if (dF > TOL_FG || dG > TOL_FG || dk > TOL_K2 || dn != (v->form == PV_DN) ||
            (!dn && o.F != LVEC_R(0.0)) || fabs((double)o.m1 - (1.0 - v->k2)) > TOL_K2) {
            print_error("row %u: F %.17g (%.17g) G %.17g (%.17g) k2 %.17g (%.17g) flags %x\n",
                        (unsigned)i, (double)o.F, v->F, (double)o.G, v->G, (double)o.k2, v->k2,
                        (unsigned)o.flags);
            fail();
        }
        /* equal moments flagged exactly when two are equal */
        const double *I = v->inertia_B;
        bool eq = I[0] == I[1] || I[1] == I[2] || I[0] == I[2];
        assert_true(eq == ((o.flags & LVEC_FLAG_EQUAL_MOMENTS) != 0u));
        assert_true(o.t_nut > LVEC_R(0.0));
    }
    print_message("vectors (%u rows): max abs err F %.2e, G %.2e, k2 %.2e\n",
                  (unsigned)POLHODE_NVEC, ef, eg, ek);
}

/* Swapping the labels x <-> y (z stays the sunlit axis) is the same body. */
static void test_relabel(void **state)
{
    (void)state;
    for (size_t i = 0; i < POLHODE_NVEC; i++) {
        const polhode_vec *v = &polhode_vectors[i];
        double I2[3] = {v->inertia_B[1], v->inertia_B[0], v->inertia_B[2]};
        double L2[3] = {v->L_B[1], v->L_B[0], v->L_B[2]};
        lvec_polhode a, b;
        assert_int_equal(run(v->inertia_B, v->L_B, &a), LVEC_OK);
        assert_int_equal(run(I2, L2, &b), LVEC_OK);
        assert_true(fabs((double)(a.F - b.F)) <= TOL_LIM && fabs((double)(a.G - b.G)) <= TOL_LIM);
        assert_true(a.regime == b.regime && a.flags == b.flags);
    }
}

/* Axisymmetric body: l keeps a fixed angle to the symmetry axis s.
 * z = s: F = cos(theta0), G = P2(cos theta0). z in the equal pair:
 * F = 0, <cos^2> = sin^2(alpha)/2 with alpha the angle of l from s. */
static void test_axisymmetric(void **state)
{
    (void)state;
    static const double bodies[4][3] = {{2, 2, 1}, {1, 1, 1.8}, {2, 1, 2}, {1, 1.8, 1}};
    double emax = 0.0;
    for (int b = 0; b < 4; b++) {
        const double *I = bodies[b];
        int sym = (I[0] == I[1]) ? 2 : 1; /* odd axis */
        for (int j = 1; j < 40; j++) {
            if (j == 20) continue; /* l perpendicular to s: D on the equal pair, test_degenerate */
            double th = PI_D * j / 40.0, az = 0.3 + 0.1 * j;
            double Lb[3];
            /* angle th from the symmetry axis, azimuth az about it */
            double u = sin(th) * cos(az), w = sin(th) * sin(az), c = cos(th);
            if (sym == 2) {
                Lb[0] = u; Lb[1] = w; Lb[2] = c;
            } else {
                Lb[0] = u; Lb[1] = c; Lb[2] = w;
            }
            for (int k = 0; k < 3; k++) Lb[k] *= 7.5;
            lvec_polhode o;
            assert_int_equal(run(I, Lb, &o), LVEC_OK);
            double Fr, c2;
            if (sym == 2) {
                Fr = c;
                c2 = c * c;
            } else {
                Fr = 0.0;
                c2 = 0.5 * sin(th) * sin(th);
            }
            double dF = fabs((double)o.F - Fr), dG = fabs((double)o.G - (1.5 * c2 - 0.5));
            if (dF > emax) emax = dF;
            if (dG > emax) emax = dG;
            if (dF > 2 * TOL_FG || dG > 2 * TOL_FG || o.k2 != LVEC_R(0.0) ||
                (o.flags & LVEC_FLAG_EQUAL_MOMENTS) == 0u ||
                ((o.flags & LVEC_FLAG_K_CIRCULATES) != 0u) != (sym == 2)) {
                print_error("body %d th %g: F %.17g (%.17g) G %.17g flags %x\n", b, th,
                            (double)o.F, Fr, (double)o.G, (unsigned)o.flags);
                fail();
            }
        }
    }
    print_message("axisymmetric vs analytic: max abs err %.2e\n", emax);
}

static void test_sphere(void **state)
{
    (void)state;
    lvec_real I[3] = {LVEC_R(2.0), LVEC_R(2.0), LVEC_R(2.0)};
    lvec_polhode o;
    /* L = 4, D = 2: T = 4 */
    assert_int_equal(avg_lt(I, LVEC_R(4.0), LVEC_R(4.0), LVEC_R(0.6), &o), LVEC_OK);
    /* rigid spin about l: l.k = 0.6 for ever, so F = 0.6, G = P2(0.6) = 0.04 */
    assert_true(fabs((double)o.F - 0.6) < 1e-7 && fabs((double)o.G - 0.04) < 1e-6);
    assert_true(o.t_nut == LVEC_R(0.0));
    assert_int_equal(o.regime, LVEC_REGIME_SPHERE);
    assert_true((o.flags & (LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_PURE_SPIN)) ==
                (LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_PURE_SPIN));
    assert_true((o.flags & LVEC_FLAG_NEAR_SEPARATRIX) == 0u && o.sep == LVEC_R(0.0));
    assert_int_equal(avg_lt(I, LVEC_R(4.0), LVEC_R(4.0), LVEC_R(-1.0), &o), LVEC_OK);
    assert_true(o.F == LVEC_R(-1.0) && o.G == LVEC_R(1.0));
}

/* Pure spin about each principal axis of a triaxial body, z placed on each. */
static void test_pure_spin(void **state)
{
    (void)state;
    static const double perm[6][3] = {{3, 2, 1.5}, {3, 1.5, 2}, {2, 3, 1.5},
                                      {2, 1.5, 3}, {1.5, 3, 2}, {1.5, 2, 3}};
    for (int p = 0; p < 6; p++) {
        for (int ax = 0; ax < 3; ax++) {
            for (int sg = -1; sg <= 1; sg += 2) {
                double Lb[3] = {0, 0, 0};
                Lb[ax] = 5.0 * sg;
                lvec_polhode o;
                assert_int_equal(run(perm[p], Lb, &o), LVEC_OK);
                bool mid = perm[p][ax] == 2.0;
                if (mid) { /* intermediate axis: D == I2, separatrix */
                    assert_int_equal(o.regime, LVEC_REGIME_SEPARATRIX);
                    assert_true(o.F == LVEC_R(0.0) && o.t_nut == LVEC_R(0.0));
                    continue;
                }
                assert_true((o.flags & LVEC_FLAG_PURE_SPIN) != 0u && o.t_nut == LVEC_R(0.0));
                assert_true(o.k2 == LVEC_R(0.0));
                if (ax == 2) {
                    assert_true(o.F == (lvec_real)sg && o.G == LVEC_R(1.0));
                    assert_true((o.flags & LVEC_FLAG_K_CIRCULATES) != 0u);
                } else {
                    assert_true(o.F == LVEC_R(0.0) && o.G == LVEC_R(-0.5));
                }
            }
        }
    }
}

/* D == I1 == I2 (or I2 == I3 == D): l fixed in the body in the plane of the
 * equal pair, l.k = cos_lk for ever: F = cos_lk, G = P2(cos_lk), flagged
 * PURE_SPIN | EQUAL_MOMENTS | K_CIRCULATES with t_nut = 0, whether z is in the
 * pair or the odd axis (in this plane cos_lk = 0 then: F = 0, G = -1/2). */
static void test_degenerate(void **state)
{
    (void)state;
    static const double bodies[4][3] = {{1, 1, 1.8}, {1, 1.8, 1}, {2, 2, 1}, {2, 1, 2}};
    const uint32_t fixed = LVEC_FLAG_PURE_SPIN | LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_K_CIRCULATES;
    for (int b = 0; b < 4; b++) {
        const double *I = bodies[b];
        int odd = (I[0] == I[1]) ? 2 : 1;
        int pair_other = (odd == 2) ? 1 : 0; /* the pair is {0, pair_other} or {0, 2} */
        /* the pair is the smaller moment: the (degenerate) circulation is about I1 */
        const unsigned regime = (I[0] < I[odd]) ? LVEC_REGIME_AXIS_MIN : LVEC_REGIME_AXIS_MAX;
        for (int j = 0; j <= 12; j++) {
            double ph = PI_D * j / 12.0;
            double Lb[3] = {0, 0, 0};
            Lb[0] = 3.0 * cos(ph);
            if (odd == 2) Lb[pair_other] = 3.0 * sin(ph); else Lb[2] = 3.0 * sin(ph);
            lvec_polhode o;
            assert_int_equal(run(I, Lb, &o), LVEC_OK);
            assert_true((o.flags & fixed) == fixed && o.t_nut == LVEC_R(0.0));
            assert_int_equal(o.regime, regime);
            assert_true(o.k2 == LVEC_R(0.0) && o.sep == LVEC_R(0.0));
            double cz = Lb[2] / 3.0;
            if (odd == 2) {
                assert_true(o.F == LVEC_R(0.0) && o.G == LVEC_R(-0.5));
            } else {
                assert_true(fabs((double)o.F - cz) <= TOL_LIM);
                assert_true(fabs((double)o.G - (1.5 * cz * cz - 0.5)) <= 2 * TOL_LIM);
            }
        }
    }
}

/* An axisymmetric body with z the odd axis and l just out of the plane of the
 * pair, l_z = sin(beta): D is within 1e-6 of the pair (LVEC_POLHODE_SNAP) for
 * sin(beta) = 1e-4 (4.4e-9 relative), so l is taken as fixed in the body,
 * F = cos_lk exactly as given (not 0: l.z is in fact constant for this body),
 * G = P2(cos_lk). For sin(beta) = 1e-2 (4.4e-5) the polhode circulates about
 * z and the average is the analytic one of the symmetric top: F = cos_lk
 * again, now with a nutation period, and to the conditioning of F in D there
 * (D - I_pair carries D's rounding: eps / 4.4e-5, 2.7e-3 in float - why the
 * snap exists). */
static void test_equal_pair_odd_z(void **state)
{
    (void)state;
    static const double bodies[2][3] = {{1, 1, 1.8}, {2, 2, 1}};
    const uint32_t fixed = LVEC_FLAG_PURE_SPIN | LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_K_CIRCULATES;
    for (int b = 0; b < 2; b++) {
        const double *I = bodies[b];
        for (int k = 0; k < 2; k++) {
            const double sb = (k == 0) ? 1e-4 : 1e-2, cb = sqrt(1.0 - sb * sb);
            for (int sg = -1; sg <= 1; sg += 2) {
                const double Lb[3] = {3.0 * cb * cos(0.7), 3.0 * cb * sin(0.7), 3.0 * sb * sg};
                const double L = 3.0;
                const double T = 0.5 * (Lb[0] * Lb[0] / I[0] + Lb[1] * Lb[1] / I[1] + Lb[2] * Lb[2] / I[2]);
                const double dpair = fabs(L * L / (2.0 * T) - I[0]) / I[0];
                const lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
                const lvec_real cz = (lvec_real)(Lb[2] / L);
                lvec_polhode o;
                assert_int_equal(avg_lt(Ir, (lvec_real)L, (lvec_real)T, cz, &o), LVEC_OK);
                print_message("I (%g, %g, %g), l_z %+.0e: D off the pair %.2e, F %.9g, flags %#x\n",
                              I[0], I[1], I[2], Lb[2] / L, dpair, (double)o.F, (unsigned)o.flags);
                assert_true(fabs((double)o.G - (1.5 * (double)cz * (double)cz - 0.5)) <= 2 * TOL_LIM);
                assert_true(o.F != LVEC_R(0.0));
                if (k == 0) {
                    assert_true(dpair < 1e-6);
                    assert_true(o.F == cz);
                    assert_true((o.flags & fixed) == fixed && o.t_nut == LVEC_R(0.0));
                } else {
                    assert_true(dpair > 1e-6);
                    /* F comes from D - I_pair here, which carries D's rounding:
                     * relative error ~ eps / (2 dpair), 1.3e-3 in float */
                    const double cond = (double)LVEC_EPS / dpair;
                    print_message("   |F - cos_lk| / |cos_lk| %.2e (eps / dpair %.2e)\n",
                                  fabs((double)o.F - (double)cz) / fabs((double)cz), cond);
                    assert_true(fabs((double)o.F - (double)cz) <= fabs((double)cz) * cond + 2 * TOL_FG);
                    assert_true((o.flags & LVEC_FLAG_K_CIRCULATES) != 0u);
                    assert_true((o.flags & LVEC_FLAG_PURE_SPIN) == 0u && o.t_nut > LVEC_R(0.0));
                }
            }
        }
    }
}

/* The init of one precision from omega_B, and the polhode's branch it took. */
#define DEFINE_BRANCH_OF(P)                                                                        \
    static uint32_t branch_##P(const double I[3], const double w[3], uint32_t *regime)             \
    {                                                                                              \
        lvec_##P##_cfg cfg;                                                                        \
        lvec_##P##_state st;                                                                       \
        lvec_##P##_diagnostics dg;                                                                 \
        lvec_##P##_real_t wr[3], q[4] = {1, 0, 0, 0};                                              \
        assert_int_equal(lvec_##P##_cfg_defaults(&cfg), LVEC_OK);                                  \
        for (int i = 0; i < 3; i++) {                                                              \
            cfg.inertia_B[i] = (lvec_##P##_real_t)I[i];                                            \
            wr[i] = (lvec_##P##_real_t)w[i];                                                       \
        }                                                                                          \
        cfg.r0 = (lvec_##P##_real_t)1.495978707e11;                                                \
        cfg.p = (lvec_##P##_real_t)1.495978707e11;                                                 \
        cfg.mu = (lvec_##P##_real_t)1.32712440018e20;                                              \
        cfg.e = (lvec_##P##_real_t)0.1;                                                            \
        assert_int_equal(lvec_##P##_init_omega(&st, &cfg, wr, q, 0), LVEC_OK);                     \
        assert_int_equal(lvec_##P##_diag(&st, &dg), LVEC_OK);                                      \
        *regime = dg.regime;                                                                       \
        return dg.flags & (LVEC_FLAG_PURE_SPIN | LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_K_CIRCULATES | \
                           LVEC_FLAG_NEAR_SEPARATRIX);                                             \
    }
typedef float lvec_f32_real_t;
typedef double lvec_f64_real_t;
DEFINE_BRANCH_OF(f32)
DEFINE_BRANCH_OF(f64)

/* Inertia (1000, 2000, 1000), omega_B = (0.01, w_y, 0.01): D sits
 * 1e4 w_y^2 (relative) above the pair I_x = I_z. For w_y = 1e-6 .. 5e-6
 * (1e-8 .. 2.5e-7, below the float D's own rounding) both builds take l as
 * fixed in the body: F = cos_lk, G = P2(cos_lk), PURE_SPIN | EQUAL_MOMENTS |
 * K_CIRCULATES; for w_y = 1e-4 (1e-4) both circulate about body y, with the
 * symmetric top's averages F = 0, <l_z^2> = sin^2(l, y) / 2. The module's own
 * precision is checked from L and T formed as init_omega forms them; both
 * precisions through the public init and telemetry, in this one binary. */
static void test_equal_pair_branch(void **state)
{
    (void)state;
    static const double wys[6] = {1e-6, 2e-6, 3e-6, 4e-6, 5e-6, 1e-4};
    const double I[3] = {1000.0, 2000.0, 1000.0};
    const uint32_t fixed = LVEC_FLAG_PURE_SPIN | LVEC_FLAG_EQUAL_MOMENTS | LVEC_FLAG_K_CIRCULATES;
    for (int k = 0; k < 6; k++) {
        const double w[3] = {0.01, wys[k], 0.01};
        const bool snap = wys[k] < 1e-5;
        /* D relative to the pair, exactly: (1 + 2e4 w^2)/(1 + 1e4 w^2) - 1 */
        const long double w2 = (long double)wys[k] * (long double)wys[k];
        const long double dpair = (1.0L + 2e4L * w2) / (1.0L + 1e4L * w2) - 1.0L;
        /* this precision, L and T as api/init.c forms them */
        const lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
        lvec_real LB[3], wr[3];
        for (int i = 0; i < 3; i++) {
            wr[i] = (lvec_real)w[i];
            LB[i] = Ir[i] * wr[i];
        }
        const lvec_real T = LVEC_R(0.5) * lvec_dot3(LB, wr);
        const lvec_real L = lvec_sqrt(lvec_dot3(LB, LB));
        const lvec_real cz = LB[2] / L;
        lvec_polhode o;
        assert_int_equal(avg_lt(Ir, L, T, cz, &o), LVEC_OK);
        /* the two precisions, through the public API */
        uint32_t reg32, reg64;
        const uint32_t f32 = branch_f32(I, w, &reg32), f64 = branch_f64(I, w, &reg64);
        print_message("w_y %.0e: D - I_pair %.2Le relative; flags f32 %#x f64 %#x, regime %u %u\n",
                      wys[k], dpair, (unsigned)f32, (unsigned)f64, (unsigned)reg32, (unsigned)reg64);
        assert_true(f32 == f64 && reg32 == reg64);
        assert_true(f32 == (o.flags & (fixed | LVEC_FLAG_NEAR_SEPARATRIX)) && reg32 == o.regime);
        const double czd = 10.0 / sqrt(200.0 + 4e6 * wys[k] * wys[k]);
        if (snap) {
            assert_true(dpair >= 9e-9L && dpair <= 2.6e-7L);
            assert_true((o.flags & fixed) == fixed);
            assert_int_equal(o.regime, LVEC_REGIME_AXIS_MIN);
            assert_true(o.F == cz && o.t_nut == LVEC_R(0.0));
            assert_true(fabs((double)o.G - (1.5 * czd * czd - 0.5)) <= 2 * TOL_FG);
        } else {
            assert_true(dpair > 9e-5L);
            assert_true((o.flags & fixed) == LVEC_FLAG_EQUAL_MOMENTS);
            assert_int_equal(o.regime, LVEC_REGIME_AXIS_MAX);
            assert_true(o.F == LVEC_R(0.0) && o.t_nut > LVEC_R(0.0));
            assert_true(fabs((double)o.G - (1.5 * 0.5 * (2.0 * czd * czd) - 0.5)) <= 2 * TOL_FG);
        }
    }
}

/* Approach to the separatrix from both sides, for z on each axis:
 * F -> 0 as a pi/(2K), K = ln(4/k') + O(m1 ln m1) (k' = sqrt(m1)), and G
 * tends to the separatrix value. At D == I2 exactly: those limits. */
static void test_separatrix(void **state)
{
    (void)state;
    static const double perm[3][3] = {{2, 3, 1.5}, {3, 1.5, 2}, {1.5, 2, 3}}; /* z = I1, I2, I3 */
    for (int p = 0; p < 3; p++) {
        const double *I = perm[p];
        double I1 = 1.5, I2 = 2.0, I3 = 3.0;
        for (int side = -1; side <= 1; side += 2) {
            double prevF = 2.0;
            for (int j = 4; j <= (LVEC_DOUBLE ? 40 : 18); j += 2) {
                double D = I2 + side * ldexp(1.0, -j);
                double Lm = 4.0, T = Lm * Lm / (2.0 * D);
                lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
                /* l_z at the start of the motion: largest |component| along the dn axis */
                lvec_polhode o;
                assert_int_equal(avg_lt(Ir, (lvec_real)Lm, (lvec_real)T, LVEC_R(0.5), &o),
                                 LVEC_OK);
                double Dr = (double)((lvec_real)(0.5 * Lm) * ((lvec_real)Lm / (lvec_real)T));
                double m1 = (side > 0) ? (I3 - I1) * (Dr - I2) / ((I3 - I2) * (Dr - I1))
                                       : (I3 - I1) * (I2 - Dr) / ((I2 - I1) * (I3 - Dr));
                assert_true(fabs((double)o.m1 - m1) <= 8.0 * (double)LVEC_EPS * m1 + 1e-300);
                bool zc = (p == 2 && side > 0) || (p == 0 && side < 0);
                if (zc) {
                    double a = (side > 0) ? sqrt(I3 * (Dr - I1) / (Dr * (I3 - I1)))
                                          : sqrt(I1 * (I3 - Dr) / (Dr * (I3 - I1)));
                    double Kasy = 0.5 * log(16.0 / m1);
                    double Fasy = a * PI_D / (2.0 * Kasy);
                    assert_true(fabs((double)o.F - Fasy) <= 0.5 * m1 * Fasy * log(16.0 / m1) + 8 * TOL_LIM);
                    assert_true((double)o.F < prevF);
                    prevF = (double)o.F;
                } else {
                    assert_true(o.F == LVEC_R(0.0));
                }
                assert_true((o.flags & LVEC_FLAG_NEAR_SEPARATRIX) != 0u || fabs((double)o.sep) >= 1e-3);
            }
        }
        /* exactly at D == I2 */
        lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
        lvec_polhode o;
        assert_int_equal(avg_lt(Ir, LVEC_R(4.0), LVEC_R(4.0), LVEC_R(0.5), &o),
                         LVEC_OK);
        assert_int_equal(o.regime, LVEC_REGIME_SEPARATRIX);
        assert_true(o.F == LVEC_R(0.0) && o.k2 == LVEC_R(1.0) && o.m1 == LVEC_R(0.0));
        assert_true(o.G == ((p == 1) ? LVEC_R(1.0) : LVEC_R(-0.5)));
        assert_true((o.flags & LVEC_FLAG_NEAR_SEPARATRIX) != 0u && o.t_nut == LVEC_R(0.0));
    }
}

/* k^2 -> 0 towards a pure spin about I3 (z = I3): F -> 1, G -> 1 linearly
 * in d3 = I3 - D, and the values just off are within O(d3) of the limit. */
static void test_continuity_k2_zero(void **state)
{
    (void)state;
    double I[3] = {1.5, 2.0, 3.0};
    for (int j = 4; j <= (LVEC_DOUBLE ? 44 : 20); j++) {
        double d3 = ldexp(1.0, -j);
        double D = 3.0 - d3;
        double Lm = 2.0, T = Lm * Lm / (2.0 * D);
        lvec_real Ir[3] = {(lvec_real)I[0], (lvec_real)I[1], (lvec_real)I[2]};
        lvec_polhode o;
        assert_int_equal(avg_lt(Ir, (lvec_real)Lm, (lvec_real)T, LVEC_R(0.9), &o),
                         LVEC_OK);
        /* 1 - F and 1 - G are O(d3): bound by 2 d3 / (I3 - I2) */
        assert_true(1.0 - (double)o.F <= 2.0 * d3 + 4 * TOL_LIM && (double)o.F <= 1.0);
        assert_true(1.0 - (double)o.G <= 6.0 * d3 + 8 * TOL_LIM && (double)o.G <= 1.0);
        assert_true((double)o.k2 <= 2.0 * d3 + 1e-300);
    }
}

/* Brute force: RK4-integrated torque-free motion, averaged over whole periods. */
static void test_brute_force(void **state)
{
    (void)state;
    static const double cases[4][6] = {
        {3.0, 2.0, 1.5, -6.0, 1.9, -14.6}, /* z = I1, dn */
        {1.5, 3.0, 2.0, -3.0, 0.24, 1.94}, /* z = I2, sn */
        {2.0, 1.5, 3.0, 15.9, -7.1, -0.35}, /* z = I3, cn */
        {1.2, 2.9, 2.0, 0.4, 0.1, 1.0},   /* z = I2 near-ish the separatrix */
    };
    double ef = 0.0, eg = 0.0, et = 0.0;
    for (int c = 0; c < 4; c++) {
        const double *I = cases[c];
        const double *Lb = cases[c] + 3;
        lvec_polhode o;
        assert_int_equal(run(I, Lb, &o), LVEC_OK);
        double Lm = sqrt(Lb[0] * Lb[0] + Lb[1] * Lb[1] + Lb[2] * Lb[2]);
        double h = (double)o.t_nut * ((o.flags & LVEC_FLAG_K_CIRCULATES) ? 2.0 : 1.0) / 4000.0;
        rigid_avg r;
        assert_int_equal(rigid_rk4_average(I, Lb, h, 20, 4000L * 25, &r), 0);
        (void)Lm;
        double dF = fabs((double)o.F - r.avg_lz);
        double dG = fabs((double)o.G - (1.5 * r.avg_lz2 - 0.5));
        double pr = (o.flags & LVEC_FLAG_K_CIRCULATES) ? 2.0 * (double)o.t_nut : (double)o.t_nut;
        double dt = fabs(pr - r.period) / r.period;
        if (dF > ef) ef = dF;
        if (dG > eg) eg = dG;
        if (dt > et) et = dt;
        if (dF > 1e-6 || dG > 1e-6 || dt > 1e-6) {
            print_error("case %d: F %.9f vs %.9f, G %.9f vs %.9f, period %.9g vs %.9g\n", c,
                        (double)o.F, r.avg_lz, (double)o.G, 1.5 * r.avg_lz2 - 0.5, pr, r.period);
            fail();
        }
    }
    print_message("brute force (RK4, 20 periods): max abs err F %.2e, G %.2e, rel period %.2e\n",
                  ef, eg, et);
}

/* Large |L|: D is formed without overflow; F, G do not depend on the scale. */
static void test_large_L(void **state)
{
    (void)state;
    const polhode_vec *v = &polhode_vectors[0];
    lvec_polhode a, b;
    assert_int_equal(run(v->inertia_B, v->L_B, &a), LVEC_OK);
    double Ls[3] = {v->L_B[0] * 1e17, v->L_B[1] * 1e17, v->L_B[2] * 1e17};
    assert_int_equal(run(v->inertia_B, Ls, &b), LVEC_OK);
    assert_true(fabs((double)(a.F - b.F)) <= 4 * TOL_LIM && fabs((double)(a.G - b.G)) <= 4 * TOL_LIM);
    /* beta scales with |L|: t_nut with 1/|L| */
    double tn = (double)a.t_nut / 1e17;
    assert_true(fabs((double)b.t_nut - tn) <= 1e-5 * tn);
}

/* D outside [Imin, Imax] beyond rounding: LVEC_E_ENERGY, out untouched.
 * Within a few ulp outside: clamped (pure spin). */
static void test_bad_energy(void **state)
{
    (void)state;
    lvec_real I[3] = {LVEC_R(1.5), LVEC_R(2.0), LVEC_R(3.0)};
    lvec_polhode o, ref;
    memset(&o, 0xA5, sizeof o);
    memcpy(&ref, &o, sizeof o);
    /* L = 3: D = 9/(2T). D = 3.003 and D = 1.4985 */
    assert_int_equal(avg_lt(I, LVEC_R(3.0), LVEC_R(9.0) / LVEC_R(6.006), LVEC_R(1.0), &o),
                     LVEC_E_ENERGY);
    assert_int_equal(avg_lt(I, LVEC_R(3.0), LVEC_R(9.0) / LVEC_R(2.997), LVEC_R(1.0), &o),
                     LVEC_E_ENERGY);
    assert_true(memcmp(&o, &ref, sizeof o) == 0);
    /* D = 3 (1 + 2 eps): clamped to a pure spin about I3 */
    lvec_real D = LVEC_R(3.0) * (LVEC_R(1.0) + LVEC_R(2.0) * LVEC_EPS);
    assert_int_equal(avg_lt(I, LVEC_R(3.0), LVEC_R(4.5) / D * LVEC_R(1.0), LVEC_R(-1.0), &o),
                     LVEC_OK);
    assert_true(o.F == LVEC_R(-1.0) && (o.flags & LVEC_FLAG_PURE_SPIN) != 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_vectors),        cmocka_unit_test(test_relabel),
        cmocka_unit_test(test_axisymmetric),   cmocka_unit_test(test_sphere),
        cmocka_unit_test(test_pure_spin),      cmocka_unit_test(test_degenerate),
        cmocka_unit_test(test_equal_pair_odd_z), cmocka_unit_test(test_equal_pair_branch),
        cmocka_unit_test(test_separatrix),     cmocka_unit_test(test_continuity_k2_zero),
        cmocka_unit_test(test_brute_force),    cmocka_unit_test(test_large_L),
        cmocka_unit_test(test_bad_energy),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
