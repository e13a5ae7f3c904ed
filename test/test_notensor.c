/*
 * test_notensor.c - the module built with LVEC_WITH_TENSOR 0 (lvec_config.h):
 * only principal body axes and a torque axis along a body axis are taken.
 *   - a configuration with a product of inertia, or with k_B off the body
 *     axes, is LVEC_E_UNSUPPORTED from both inits, the state untouched; a
 *     configuration the full build would refuse for another reason still
 *     gets that reason (a k_B that is not unit is LVEC_E_AXIS);
 *   - k_B = 0 and k_B = (0, 0, 1) give the same state, byte for byte;
 *   - the same physical body described with its axes relabelled (a cyclic
 *     permutation, a proper rotation: k along body x with moments (A, B, C)
 *     is k along body z with moments (B, C, A)) gives the same predictions:
 *     the same L_O, T and cos_lk, so the averaged motion is the same, to
 *     rounding (bar 4 eps over a year of predictions);
 *   - the build has no eigen-decomposition (it is not compiled in).
 * The module is included with the option set, as the size report builds it
 * (mk/cross.mk, fsw-Os-noa1/ and fsw-Os-a1/).
 */
#define LVEC_WITH_TENSOR 0
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lvec_module.c"

#if LVEC_WITH_TENSOR
#error "test_notensor: the module was built with the tensor"
#endif

static lvec_cfg base_cfg(const lvec_real I[3], const lvec_real k[3])
{
    lvec_cfg c;
    lvec_cfg_defaults(&c);
    c.r0 = LVEC_R(1.496e11);
    c.mu = LVEC_R(1.327e20);
    c.p = LVEC_R(1.45e11);
    c.e = LVEC_R(0.0167);
    c.a0 = LVEC_R(2.3e-5);
    for (int i = 0; i < 3; i++) {
        c.inertia_B[i] = I[i];
        c.k_B[i] = k[i];
    }
    return c;
}

static const lvec_real I0[3] = {LVEC_R(1000.0), LVEC_R(1500.0), LVEC_R(2000.0)};
static const lvec_real L_O[3] = {LVEC_R(30.0), LVEC_R(-40.0), LVEC_R(120.0)};

/* T of L = |L_O| circulating: between L^2/(2 Imax) and L^2/(2 Imin) */
static lvec_real energy(void)
{
    const lvec_real L2 = lvec_dot3(L_O, L_O);
    return LVEC_R(0.5) * L2 * (LVEC_R(0.5) / LVEC_R(1000.0) + LVEC_R(0.5) / LVEC_R(1800.0));
}

static void test_refusals(void **unused)
{
    static const lvec_real kz[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    static const lvec_real kob[3] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.8)};
    static const lvec_real kshort[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.5)};
    const lvec_real w[3] = {LVEC_R(0.01), LVEC_R(0.02), LVEC_R(0.03)};
    const lvec_real q[4] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    lvec_state st, before;
    lvec_cfg c;
    (void)unused;
    memset(&st, 0x5A, sizeof st);
    before = st;
    c = base_cfg(I0, kz);
    c.inertia_off_B[1] = LVEC_R(10.0);
    assert_int_equal(lvec_init_omega(&st, &c, w, q, 0), LVEC_E_UNSUPPORTED);
    assert_int_equal(lvec_init_lt(&st, &c, L_O, energy(), LVEC_R(0.5), 0), LVEC_E_UNSUPPORTED);
    c = base_cfg(I0, kob);
    assert_int_equal(lvec_init_omega(&st, &c, w, q, 0), LVEC_E_UNSUPPORTED);
    assert_int_equal(lvec_init_lt(&st, &c, L_O, energy(), LVEC_R(0.5), 0), LVEC_E_UNSUPPORTED);
    c = base_cfg(I0, kshort);
    assert_int_equal(lvec_init_omega(&st, &c, w, q, 0), LVEC_E_AXIS);
    assert_memory_equal(&st, &before, sizeof st);
}

static void test_default_axis(void **unused)
{
    static const lvec_real k0[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.0)};
    static const lvec_real kz[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    const lvec_real w[3] = {LVEC_R(0.01), LVEC_R(0.02), LVEC_R(0.03)};
    const lvec_real q[4] = {LVEC_R(0.8), LVEC_R(0.2), LVEC_R(-0.4), LVEC_R(0.4)};
    lvec_state a, b;
    lvec_cfg ca = base_cfg(I0, k0), cb = base_cfg(I0, kz);
    lvec_real qn[4];
    lvec_real n = lvec_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    (void)unused;
    for (int i = 0; i < 4; i++) qn[i] = q[i] / n;
    assert_int_equal(lvec_init_omega(&a, &ca, w, qn, 1000), LVEC_OK);
    assert_int_equal(lvec_init_omega(&b, &cb, w, qn, 1000), LVEC_OK);
    /* the configurations differ in k_B, which the model block keeps verbatim:
     * compare the blocks a prediction reads, and the predictions */
    assert_memory_equal(&lvec_cimpl(&a)->core, &lvec_cimpl(&b)->core, sizeof(lvec_core));
    for (int64_t t = 0; t < 400; t++) {
        lvec_out oa, ob;
        assert_int_equal(lvec_predict(&a, 1000 + t * 86400000LL, &oa), LVEC_OK);
        assert_int_equal(lvec_predict(&b, 1000 + t * 86400000LL, &ob), LVEC_OK);
        assert_memory_equal(oa.l_O, ob.l_O, sizeof oa.l_O);
    }
}

static void test_relabelled_body(void **unused)
{
    /* k along body x, moments (A, B, C); relabelled: x' = y, y' = z, z' = x,
     * so k along z' and moments (B, C, A) */
    static const lvec_real kx[3] = {LVEC_R(1.0), LVEC_R(0.0), LVEC_R(0.0)};
    static const lvec_real kz[3] = {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(1.0)};
    const lvec_real Ib[3] = {I0[1], I0[2], I0[0]};
    lvec_cfg ca = base_cfg(I0, kx), cb = base_cfg(Ib, kz);
    lvec_state a, b;
    double worst = 0.0;
    (void)unused;
    for (int s = 0; s < 2; s++) {
        const lvec_real cos_lk = (s == 0) ? LVEC_R(0.45) : LVEC_R(-0.3);
        assert_int_equal(lvec_init_lt(&a, &ca, L_O, energy(), cos_lk, 0), LVEC_OK);
        assert_int_equal(lvec_init_lt(&b, &cb, L_O, energy(), cos_lk, 0), LVEC_OK);
        for (int64_t day = 0; day <= 366; day++) {
            lvec_out oa, ob;
            double d2 = 0.0;
            assert_int_equal(lvec_predict(&a, day * 86400000LL, &oa), LVEC_OK);
            assert_int_equal(lvec_predict(&b, day * 86400000LL, &ob), LVEC_OK);
            for (int i = 0; i < 3; i++) d2 += pow((double)oa.l_O[i] - (double)ob.l_O[i], 2.0);
            worst = fmax(worst, sqrt(d2));
        }
    }
    print_message("notensor: k on body x vs the relabelled body with k on z, a year: %.3g eps\n",
                  worst / (double)LVEC_EPS);
    assert_true(worst <= 4.0 * (double)LVEC_EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_default_axis),
        cmocka_unit_test(test_relabelled_body),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
