/*
 * test_regress.c - predictions agree with those of the module before its
 * state was re-laid out (layout version 2, git 5f02909), recorded in
 * test/vectors/pre_refactor_{f32,f64}.csv by the recorder described in
 * test/vectors/README.md: 10 configurations (every regime, e up to 0.9,
 * a0 and a1, with and without an integer period), predictions at 171 times
 * over 60 orbits, from the sun vector, after re-anchoring to an epoch and
 * to a measured L. Bars: the angle between the l vectors <= 1e-6 rad in
 * float and 1e-14 in double; nu, rho, eps_L and R/R to the same level, the
 * azimuths chi and sigma to it over sin(rho) (how far a change of l moves
 * them); the revolution number exact.
 *
 * The new phase arithmetic (exact whole turns) is more accurate than the old
 * float product w_m1 * dN far from the anchor; the recorded horizon keeps
 * that old error below the float bar, and the test says by how much each
 * row agrees.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lvec_short.h"

#if LVEC_DOUBLE
#define VEC_FILE "test/vectors/pre_refactor_f64.csv"
#define BAR 1e-14
#else
#define VEC_FILE "test/vectors/pre_refactor_f32.csv"
#define BAR 1e-6
#endif

#define MU 1.32712440018e20
#define NCASE 16

typedef struct {
    double I[3], w[3], q[4], a0, a1, p, e, r0;
    unsigned long long period_ns;
    long long t_peri;
    int have;
} rcase;

static double angle3(const double a[3], const double b[3])
{
    double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

static double ang_diff(double a, double b)
{
    return fabs(remainder(a - b, 2.0 * M_PI));
}

static void init_case(const rcase *c, lvec_state *st, long long t0)
{
    lvec_cfg cfg;
    lvec_real w[3], q[4];
    int i;
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    for (i = 0; i < 3; i++) {
        cfg.inertia_B[i] = (lvec_real)c->I[i];
        w[i] = (lvec_real)c->w[i];
    }
    for (i = 0; i < 4; i++) {
        q[i] = (lvec_real)c->q[i];
    }
    cfg.a0 = (lvec_real)c->a0;
    cfg.a1 = (lvec_real)c->a1;
    cfg.r0 = (lvec_real)c->r0;
    cfg.mu = (lvec_real)MU;
    cfg.p = (lvec_real)c->p;
    cfg.e = (lvec_real)c->e;
    cfg.t_peri = c->t_peri;
    cfg.period_ns = c->period_ns;
    assert_int_equal(lvec_init_omega(st, &cfg, w, q, t0), LVEC_OK);
}

static void test_recorded(void **state)
{
    FILE *f = fopen(VEC_FILE, "r");
    char line[1024];
    rcase cs[NCASE];
    double worst_l = 0.0, worst_a = 0.0, worst_r = 0.0;
    long rows = 0;
    (void)state;
    memset(cs, 0, sizeof cs);
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (fgets(line, sizeof line, f) != NULL) {
        char kind[16];
        int ci, rev, n;
        long long t0, t1, t;
        double Lm[3], l[3], nu, nuf, R, rho, sigma, chi, epsL;
        lvec_state st;
        lvec_out o;
        lvec_angles an;
        char *comma = strchr(line, ',');
        assert_non_null(comma);
        memcpy(kind, line, (size_t)(comma - line));
        kind[comma - line] = '\0';
        if (strcmp(kind, "case") == 0) {
            rcase c;
            n = sscanf(comma + 1, "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%llu,%lld", &ci,
                       &c.I[0], &c.I[1], &c.I[2], &c.w[0], &c.w[1], &c.w[2], &c.q[0], &c.q[1], &c.q[2], &c.q[3],
                       &c.a0, &c.a1, &c.p, &c.e, &c.r0, &c.period_ns, &c.t_peri);
            assert_int_equal(n, 18);
            assert_true(ci >= 0 && ci < NCASE);
            c.have = 1;
            cs[ci] = c;
            continue;
        }
        n = sscanf(comma + 1, "%d,%lld,%lld,%lld,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%lf,%lf,%lf,%lf,%lf", &ci, &t0, &t1,
                   &t, &Lm[0], &Lm[1], &Lm[2], &l[0], &l[1], &l[2], &nu, &nuf, &rev, &R, &rho, &sigma, &chi, &epsL);
        assert_int_equal(n, 18);
        assert_true(ci >= 0 && ci < NCASE && cs[ci].have);
        init_case(&cs[ci], &st, t0);
        if (strcmp(kind, "time") == 0) {
            assert_int_equal(lvec_predict_angles(&st, t, &o, &an), LVEC_OK);
        } else if (strcmp(kind, "sun") == 0) {
            lvec_real s[3];
            lvec_out ot;
            assert_int_equal(lvec_predict(&st, t, &ot), LVEC_OK);
            s[0] = (lvec_real)(-sin((double)ot.nu_frac));
            s[1] = (lvec_real)0.0;
            s[2] = (lvec_real)(-cos((double)ot.nu_frac));
            assert_int_equal(lvec_predict_sun(&st, s, ot.rev, &o), LVEC_OK);
            an.rho = (lvec_real)rho; /* the sun path has no angles: not compared */
            an.sigma = (lvec_real)sigma;
            an.chi = (lvec_real)chi;
            an.eps_L = (lvec_real)epsL;
        } else if (strcmp(kind, "reanchor") == 0) {
            assert_int_equal(lvec_reanchor_epoch(&st, t1), LVEC_OK);
            assert_int_equal(lvec_predict_angles(&st, t, &o, &an), LVEC_OK);
        } else {
            lvec_real L[3] = {(lvec_real)Lm[0], (lvec_real)Lm[1], (lvec_real)Lm[2]};
            assert_string_equal(kind, "reanchor_l");
            assert_int_equal(lvec_reanchor_l(&st, L, t1), LVEC_OK);
            assert_int_equal(lvec_predict_angles(&st, t, &o, &an), LVEC_OK);
        }
        {
            const double lo[3] = {(double)o.l_O[0], (double)o.l_O[1], (double)o.l_O[2]};
            const double dl = angle3(lo, l);
            double da = ang_diff((double)o.nu_frac, nuf);
            const double dr = fabs((double)o.R - R) / R;
            /* azimuths move by |dl| / sin(rho) for a change dl of l: the bar is on l */
            da = fmax(da, ang_diff((double)an.rho, rho));
            da = fmax(da, ang_diff((double)an.sigma, sigma) * sin(rho));
            da = fmax(da, ang_diff((double)an.chi, chi) * sin(rho));
            da = fmax(da, ang_diff((double)an.eps_L, epsL));
            if (getenv("REG_VERBOSE") != NULL && (dl > BAR || da > BAR || dr > BAR)) {
                print_error("  nu %.3g rho %.3g sigma %.3g chi %.3g eps %.3g\n", ang_diff((double)o.nu_frac, nuf), ang_diff((double)an.rho, rho), ang_diff((double)an.sigma, sigma), ang_diff((double)an.chi, chi), ang_diff((double)an.eps_L, epsL));
            }
            if (dl > BAR || da > BAR || dr > BAR) {
                print_error("%s case %d t0 %lld t1 %lld t %lld: dl %.3g dangle %.3g dR %.3g\n", kind, ci, t0, t1,
                            t, dl, da, dr);
            }
            assert_true(dl <= BAR);
            assert_true(da <= BAR);
            assert_true(dr <= BAR);
            assert_true(fabs(remainder((double)o.nu - nu, 2.0 * M_PI)) <= BAR * (1.0 + fabs(nu)));
            assert_int_equal(o.rev - rev, 0);
            worst_l = fmax(worst_l, dl);
            worst_a = fmax(worst_a, da);
            worst_r = fmax(worst_r, dr);
        }
        rows++;
    }
    fclose(f);
    assert_true(rows > 2000);
    print_message("regress: %ld rows; worst l %.3g rad, angles %.3g rad, R %.3g (bar %.0e)\n", rows, worst_l,
                  worst_a, worst_r, BAR);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_recorded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
