/*
 * test_att_mean.c - the attitude's mean-action transform (fsw/model/
 * att_mean.c) against the direct sum it replaces: for each body the
 * anchor's attitude block and setup are formed as the build forms them,
 * and dG = -a0r Re[conj(E) sum_n K_n / (n omega_x + Omega_psi)] is summed
 * here in long double, harmonic by harmonic and sample by sample, from the
 * module's own samples of the attitude (lvec_att_body) at phases taken from
 * libm, with the same resonance rule. The module pairs the harmonics and
 * sums them by Clenshaw's recurrence; a third of the bodies are forced onto
 * a resonance n omega_x = Omega_psi (exact, or within its 1e-3 window) so
 * that the dropped-line branch runs. The function is static in the module's
 * translation unit, which this test includes.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "lvec_module.c"

static double urand(uint32_t *s)
{
    *s = *s * 1103515245u + 12345u;
    return (double)((*s >> 8) & 0xffffffu) / 16777216.0;
}

/* The direct sum of the transform: the |L| it gives (the module's Tm and clamps are not
 * re-derived: only L = x->L - dG is compared). */
static long double direct_L(const lvec_attblk *a, const lvec_att_aux *x, lvec_real a0r, lvec_real cos_nu0,
                            lvec_real sin_nu0)
{
    const lvec_real e_r[3] = {sin_nu0, LVEC_R(0.0), cos_nu0};
    const long double x0 = (long double)lvec_phase_angle(a->x0);
    lvec_real eF[3];
    long double sr = 0.0L, si = 0.0L;
    lvec_quat_unrotate(x->q_OF0, e_r, eF);
    for (int j = 0; j < LVEC_ATT_NF; j++) {
        const long double th = 2.0L * 3.14159265358979323846264338327950288L * j / LVEC_ATT_NF;
        lvec_real q[4], l[3], kF[3];
        lvec_att_body(a, (lvec_real)sinl(x0 + th), (lvec_real)cosl(x0 + th), LVEC_R(1.0), LVEC_R(0.0), q, l);
        lvec_quat_unit(q);
        lvec_quat_rotate(q, x->kC, kF);
        for (int n = -(LVEC_ATT_NF / 2 - 1); n < LVEC_ATT_NF / 2; n++) {
            const long double d = (long double)n * x->wx + x->wp;
            const long double wr = cosl(n * th), wi = -sinl(n * th);
            if (fabsl(d) >= 1.0e-3L * (long double)x->wp) {
                sr += ((long double)kF[0] * wr - (long double)kF[1] * wi) / d;
                si += ((long double)kF[1] * wr + (long double)kF[0] * wi) / d;
            }
        }
    }
    sr /= LVEC_ATT_NF;
    si /= LVEC_ATT_NF;
    return (long double)x->L + (long double)a0r * ((long double)eF[0] * sr + (long double)eF[1] * si);
}

static void test_transform_vs_direct_sum(void **unused)
{
    uint32_t seed = 20261215u;
    int used = 0, forced = 0;
    double worst = 0.0;
    (void)unused;
    for (int i = 0; i < 600; i++) {
        lvec_cfg c;
        lvec_state st;
        lvec_real w[3], q[4], l_O[3], l_B[3], k_B[3], Lm, Dm;
        double qn = 0.0;
        lvec_cfg_defaults(&c);
        for (int k = 0; k < 3; k++) c.inertia_B[k] = (lvec_real)(1.0 + 2.0 * urand(&seed));
        if (i % 7 == 0) c.inertia_B[1] = c.inertia_B[0]; /* axisymmetric */
        c.r0 = LVEC_R(1.0e7);
        c.mu = LVEC_R(7.6e14);
        c.p = LVEC_R(1.0e7);
        c.e = (lvec_real)(0.5 * urand(&seed));
        c.a0 = LVEC_R(1.0e-3);
        for (int k = 0; k < 3; k++) w[k] = (lvec_real)((urand(&seed) - 0.5) * 0.6);
        for (int k = 0; k < 4; k++) {
            const double v = urand(&seed) - 0.5;
            q[k] = (lvec_real)v;
            qn += v * v;
        }
        for (int k = 0; k < 4; k++) q[k] = (lvec_real)((double)q[k] / sqrt(qn));
        if (lvec_init_omega(&st, &c, w, q, 0) != LVEC_OK) continue;
        const lvec_state_impl *s = lvec_cimpl(&st);
        if (s->att.status != (uint32_t)LVEC_OK) continue;
        lvec_attblk a = s->att;
        lvec_att_aux x;
        lvec_build_in b;
        const lvec_prim pr = s->model.prim;
        assert_int_equal(lvec_principal_of(&c, b.I_P, b.k_P, b.V_P), LVEC_OK);
        lvec_torque_axis_B(&c, k_B);
        lvec_l_unit(&pr, l_O);
        lvec_quat_unrotate(q, l_O, l_B);
        assert_int_equal(lvec_att_setup(b.I_P, (const lvec_real(*)[3])b.V_P, pr.att_L, pr.att_D, l_B, k_B, c.sep_tol, &a, &x), LVEC_OK);
        lvec_att_anchor(&a, &x, q, 0);
        if (i % 3 == 1 && x.wx > LVEC_R(0.0)) {
            /* onto the resonance of harmonic m: exact, or anywhere in its window */
            const int m = 1 + (i / 3) % (LVEC_ATT_NF / 2 - 1);
            const double delta = (i % 2 == 0) ? 0.0 : (urand(&seed) - 0.5) * 1.8e-3 * m;
            x.wp = (lvec_real)((m + delta) * (double)x.wx);
            forced++;
        }
        lvec_att_mean(&a, &x, q, k_B, LVEC_R(1.0e-3), LVEC_R(0.6), LVEC_R(0.8), &Lm, &Dm);
        const long double Lref = direct_L(&a, &x, LVEC_R(1.0e-3), LVEC_R(0.6), LVEC_R(0.8));
        if (Lm == x.L && Dm == x.D) continue; /* the conversion was not defined: measured values */
        const double dG = fabs((double)(x.L - Lref)), err = fabs((double)((long double)Lm - Lref));
        /* the mean |L| to rounding of the sum, and dG itself to a small fraction */
#if LVEC_DOUBLE
        const double tol = 1e-13 * (double)x.L + 1e-8 * dG;
#else
        const double tol = 2e-6 * (double)x.L + 2e-2 * dG;
#endif
        if (err > tol) printf("body %d: |L| %.17g direct %.17Lg (dG %.3g) err %.3g tol %.3g\n", i, (double)Lm, Lref, dG, err, tol);
        assert_true(err <= tol);
        worst = fmax(worst, err / (double)x.L);
        used++;
    }
    printf("    %d bodies (%d forced onto a resonance): largest |L| - direct, relative: %.3g\n", used, forced, worst);
    assert_true(used >= 400 && forced >= 100);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_transform_vs_direct_sum),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
