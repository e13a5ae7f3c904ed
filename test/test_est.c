/*
 * test_est.c - the on-board estimator (lvec_*_est_*, fsw/est/, fsw/api/est.c)
 * in the build's precision, through the public calls and the harness of
 * test/support/est_sim.c:
 *   bad input   every status of every call, the caller's objects byte-identical
 *               (LVEC_REJECTED: the refusal counters only);
 *   the torque that does not act (F = 0), and a state the estimator did
 *               not come from;
 *   demo arc    a year of daily measurements on the demo scenario, a priori a0
 *               +-30 %, noise 0.3 .. 3 mrad: a0 within 3 sigma of the truth;
 *   sigma_a0    against n: on a fixed arc as 1/sqrt(n) (1 and 4 a day);
 *   NEES        over 100 seeded Monte Carlo runs (a0 alone, a0 with a1),
 *               inside the 95 % chi^2 band, and along the arc;
 *   outliers    1 % of the rows 100 sigma off: refused, the estimate within 1 sigma;
 *   full dynamics  telemetry from sim_host's rigid-body integration (scaled scenario);
 *   a 60-day gap, the re-anchored predictor over the following year (the
 *   payoff), the predictor state of lvec_*_est_state, a general body (a
 *   tensor with products of inertia, an oblique torque axis), and the sizes.
 * Seeds are fixed; every statistic printed names its seed and count.
 * docs/estimation.md quotes these lines (make est-report).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "est_sim.h"
#include "lvec_test.h"

#define DEMO "sim_host/scenarios/demo.scn"
#define SCALED "sim_host/scenarios/scaled.scn"
#define NDAY 366 /* t0 and one measurement a day for a year */

static sim_case demo;
static int demo_ok;
static long long T[NDAY];
static double TR[NDAY][3];

static void load_demo(void)
{
    if (!demo_ok) {
        assert_int_equal(sim_case_load(DEMO, &demo), 0);
        sim_grid(&demo, NDAY, 1, T);
        sim_truth(&demo, T, NDAY, TR);
        demo_ok = 1;
    }
}

static void to_d3(const lvec_real v[3], double r[3])
{
    r[0] = (double)v[0];
    r[1] = (double)v[1];
    r[2] = (double)v[2];
}

/* ---- bad input -------------------------------------------------------------- */

static void test_bad_input(void **state)
{
    lvec_est_cfg ec, c2;
    lvec_est e, snap, e2;
    lvec_est_out o, os;
    lvec_state st, st2, sts;
    lvec_real y[3];
    const lvec_real nan = from_bits(BITS_NAN), inf = from_bits(BITS_INF);
    int i, rows = 0;
    (void)state;
    load_demo();
    assert_int_equal(sim_state(&demo, 1.3 * demo.a0, demo.l0, &st), 0);
    sim_ecfg(1.3 * demo.a0, 0.3 * demo.a0, 0.0, 1e-5, 1, 1e-3, &ec);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    for (i = 0; i < 3; i++) {
        y[i] = (lvec_real)TR[1][i];
    }
    assert_int_equal(lvec_est_update(&e, T[1], y, LVEC_R(1e-3)), LVEC_OK);
    snap = e;
#define SAME() assert_memory_equal(&e, &snap, sizeof e)
#define ROW(call, want)                                                                            \
    do {                                                                                           \
        assert_int_equal((call), (want));                                                          \
        SAME();                                                                                    \
        rows++;                                                                                    \
    } while (0)
    ROW(lvec_est_update(NULL, T[2], y, LVEC_R(1e-3)), LVEC_E_NULL);
    ROW(lvec_est_update(&e, T[2], NULL, LVEC_R(1e-3)), LVEC_E_NULL);
    for (i = 0; i < 3; i++) {
        const lvec_real keep = y[i];
        y[i] = nan;
        ROW(lvec_est_update(&e, T[2], y, LVEC_R(1e-3)), LVEC_E_NONFINITE);
        y[i] = inf;
        ROW(lvec_est_update(&e, T[2], y, LVEC_R(1e-3)), LVEC_E_NONFINITE);
        y[i] = -inf;
        ROW(lvec_est_update(&e, T[2], y, LVEC_R(1e-3)), LVEC_E_NONFINITE);
        y[i] = keep;
    }
    ROW(lvec_est_update(&e, T[2], y, nan), LVEC_E_NONFINITE);
    ROW(lvec_est_update(&e, T[2], y, inf), LVEC_E_NONFINITE);
    ROW(lvec_est_update(&e, T[2], y, LVEC_R(0.0)), LVEC_E_RANGE);
    ROW(lvec_est_update(&e, T[2], y, LVEC_R(-1e-3)), LVEC_E_RANGE);
    ROW(lvec_est_update(&e, T[2], y, LVEC_R(0.2)), LVEC_E_RANGE);
    {
        const lvec_real keep = y[0];
        y[0] = keep * LVEC_R(1.01) + LVEC_R(0.01); /* not unit within 1e-3 */
        ROW(lvec_est_update(&e, T[2], y, LVEC_R(1e-3)), LVEC_E_RANGE);
        y[0] = LVEC_R(1e30);
        ROW(lvec_est_update(&e, T[2], y, LVEC_R(1e-3)), LVEC_E_RANGE);
        y[0] = keep;
    }
    ROW(lvec_est_update(&e, T[0], y, LVEC_R(1e-3)), LVEC_E_TIME); /* before the epoch */
    ROW(lvec_est_update(&e, INT64_MAX, y, LVEC_R(1e-3)), LVEC_E_TIME);
    ROW(lvec_est_update(&e, T[1] + 1100LL * 31557600000LL, y, LVEC_R(1e-3)), LVEC_E_TIME); /* > 1000 orbits */
    /* a1 estimated: a gap the splitting does not cover (> 64 rad) */
    ROW(lvec_est_update(&e, T[1] + 11LL * 31557600000LL, y, LVEC_R(1e-3)), LVEC_E_RANGE);
    e2 = e;
    ((uint8_t *)&e2)[0] ^= 1u; /* the identity word */
    assert_int_equal(lvec_est_update(&e2, T[2], y, LVEC_R(1e-3)), LVEC_E_STATE);
    assert_int_equal(lvec_est_get(&e2, &o), LVEC_E_STATE);
    assert_int_equal(lvec_est_state(&e2, &st, &st2), LVEC_E_STATE);
    for (i = 8; i < (int)sizeof e2; i += 4) { /* a flipped bit anywhere after the header */
        e2 = e;
        ((uint8_t *)&e2)[i] ^= 0x10u;
        assert_int_equal(lvec_est_update(&e2, T[2], y, LVEC_R(1e-3)), LVEC_E_CORRUPT);
        assert_int_equal(lvec_est_get(&e2, &o), LVEC_E_CORRUPT);
        rows++;
    }
    memset(&o, 0x3C, sizeof o);
    os = o;
    ROW(lvec_est_get(NULL, &o), LVEC_E_NULL);
    ROW(lvec_est_get(&e, NULL), LVEC_E_NULL);
    assert_memory_equal(&o, &os, sizeof o);

    /* lvec_est_state: st_out untouched on every failure */
    st2 = st;
    ((uint8_t *)&st2)[LVEC_STATE_SIZE - 12u] ^= 1u; /* the model block */
    memset(&sts, 0x77, sizeof sts);
    snap = e;
    {
        lvec_state out = sts;
        ROW(lvec_est_state(NULL, &st, &out), LVEC_E_NULL);
        ROW(lvec_est_state(&e, NULL, &out), LVEC_E_NULL);
        ROW(lvec_est_state(&e, &st, NULL), LVEC_E_NULL);
        ROW(lvec_est_state(&e, &st2, &out), LVEC_E_CORRUPT);
        assert_memory_equal(&out, &sts, sizeof out);
        /* another body: another |L| */
        assert_int_equal(sim_state(&demo, demo.a0, demo.l0, &st2), 0);
        {
            lvec_real L_O[3];
            lvec_diagnostics d = lvec_test_diag(&st2);
            for (i = 0; i < 3; i++) {
                L_O[i] = LVEC_R(1.5) * d.L * d.l0_O[i];
            }
            assert_int_equal(lvec_reanchor_l(&st2, L_O, d.t0), LVEC_OK);
        }
        ROW(lvec_est_state(&e, &st2, &out), LVEC_E_STATE);
        assert_memory_equal(&out, &sts, sizeof out);
        /* another orbit: a perihelion a day later */
        {
            sim_case other = demo;
            other.sc.t_peri += 86400.0;
            assert_int_equal(sim_state(&other, 1.3 * demo.a0, demo.l0, &st2), 0);
        }
        ROW(lvec_est_state(&e, &st2, &out), LVEC_E_STATE);
        assert_memory_equal(&out, &sts, sizeof out);
    }

    /* lvec_est_init: the struct untouched on every failure */
    memset(&e2, 0xA5, sizeof e2);
    snap = e2;
#undef SAME
#define SAME() assert_memory_equal(&e2, &snap, sizeof e2)
    ROW(lvec_est_init(NULL, &st, &ec), LVEC_E_NULL);
    ROW(lvec_est_init(&e2, NULL, &ec), LVEC_E_NULL);
    ROW(lvec_est_init(&e2, &st, NULL), LVEC_E_NULL);
    {
        lvec_state bad = st;
        ((uint8_t *)&bad)[20] ^= 1u;
        ROW(lvec_est_init(&e2, &bad, &ec), LVEC_E_CORRUPT);
        memset(&bad, 0, sizeof bad);
        ROW(lvec_est_init(&e2, &bad, &ec), LVEC_E_STATE);
    }
    {
        lvec_real *fields[] = {&c2.a0, &c2.sigma_a0, &c2.a1, &c2.sigma_a1, &c2.sigma_l0,
                               &c2.gate, &c2.q_l, &c2.q_k0, &c2.q_k1};
        size_t f;
        for (f = 0; f < sizeof fields / sizeof fields[0]; f++) {
            c2 = ec;
            *fields[f] = nan;
            ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_NONFINITE);
            c2 = ec;
            *fields[f] = -inf;
            ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_NONFINITE);
            c2 = ec;
            *fields[f] = LVEC_R(-2000.0);
            ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        }
        c2 = ec; c2.sigma_l0 = LVEC_R(0.0); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        c2 = ec; c2.sigma_l0 = LVEC_R(0.2); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        c2 = ec; c2.gate = LVEC_R(0.5); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        c2 = ec; c2.q_l = LVEC_R(2.0); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        c2 = ec; c2.estimate_a1 = 2u; ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        /* an a priori kappa0 (or its sigma) beyond the module's 1000 */
        c2 = ec; c2.a0 = LVEC_R(900.0); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        c2 = ec; c2.sigma_a1 = LVEC_R(900.0); ROW(lvec_est_init(&e2, &st, &c2), LVEC_E_RANGE);
        assert_int_equal(lvec_est_cfg_defaults(NULL), LVEC_E_NULL);
    }
#undef SAME
#undef ROW
    print_message("bad input: %d rows, each with its status and the estimator / outputs unchanged\n", rows);
}

static void test_rejected_counts(void **state)
{
    /* LVEC_REJECTED writes the counters and nothing else */
    lvec_est_cfg ec;
    lvec_est e, snap;
    lvec_est_out o, o2;
    lvec_state st;
    lvec_real y[3];
    double far[3];
    sim_rng r;
    int k;
    (void)state;
    load_demo();
    assert_int_equal(sim_state(&demo, demo.a0, demo.l0, &st), 0);
    sim_ecfg(demo.a0, 0.3 * demo.a0, 0.0, 0.0, 0, 1e-3, &ec);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    sim_rng_seed(&r, 3u);
    for (k = 1; k <= 9; k++) {
        sim_off(TR[k], 0.05, &r, far); /* 50 sigma */
        y[0] = (lvec_real)far[0];
        y[1] = (lvec_real)far[1];
        y[2] = (lvec_real)far[2];
        snap = e;
        assert_int_equal(lvec_est_get(&snap, &o), LVEC_OK);
        assert_int_equal(lvec_est_update(&e, T[k], y, LVEC_R(1e-3)), LVEC_REJECTED);
        assert_int_equal(lvec_est_get(&e, &o2), LVEC_OK);
        assert_int_equal(o2.n_rejected, o.n_rejected + 1u);
        assert_int_equal(o2.rej_run, o.rej_run + 1u);
        assert_int_equal(o2.n_used, o.n_used);
        assert_true(o2.t == o.t && memcmp(o2.l_O, o.l_O, sizeof o.l_O) == 0 && o2.a0 == o.a0 &&
                    memcmp(o2.cov, o.cov, sizeof o.cov) == 0);
        assert_true(((o2.flags & LVEC_EST_F_REJ_RUN) != 0u) == (k >= 8));
    }
    /* a good one clears the run */
    y[0] = (lvec_real)TR[10][0];
    y[1] = (lvec_real)TR[10][1];
    y[2] = (lvec_real)TR[10][2];
    assert_int_equal(lvec_est_update(&e, T[10], y, LVEC_R(1e-3)), LVEC_OK);
    assert_int_equal(lvec_est_get(&e, &o2), LVEC_OK);
    assert_true(o2.rej_run == 0u && o2.n_rejected == 9u && o2.n_used == 1u &&
                (o2.flags & LVEC_EST_F_REJ_RUN) == 0u);
}

static void test_unobservable(void **state)
{
    /* the polhode circulates about body x: F = <l.k> = 0, a0 does not act */
    sim_case c;
    lvec_est_cfg ec;
    lvec_est e;
    lvec_est_out o;
    lvec_state st, st2;
    lvec_diagnostics d;
    lvec_real y[3];
    double l[3];
    int k;
    (void)state;
    load_demo();
    c = demo;
    c.sc.omega_B[0] = 0.95;
    c.sc.omega_B[2] = 0.05;
    c.sc.inertia_B[0] = c.sc.J_B[0] = 1000.0; /* the moments and the tensor's diagonal */
    c.sc.inertia_B[2] = c.sc.J_B[2] = 2000.0;
    assert_int_equal(sim_state(&c, c.a0, NULL, &st), 0);
    d = lvec_test_diag(&st);
    assert_true(d.F == LVEC_R(0.0) && d.kappa0 == LVEC_R(0.0));
    sim_ecfg(c.a0, 0.3 * c.a0, 0.0, 1e-5, 1, 1e-3, &ec);
    assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
    for (k = 1; k < 30; k++) { /* kappa0 = kappa1 = 0 here? G != 0: kappa1 estimated from a1 = 0 */
        y[0] = d.l0_O[0];
        y[1] = d.l0_O[1];
        y[2] = d.l0_O[2];
        assert_int_equal(lvec_est_update(&e, T[k], y, LVEC_R(1e-3)), LVEC_OK);
    }
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true((o.flags & LVEC_EST_F_A0_UNOBS) != 0u);
    assert_true(o.a0 == LVEC_R(0.0) && o.sigma_a0 == LVEC_R(0.0) && o.kappa0 == LVEC_R(0.0));
    to_d3(o.l_O, l);
    /* the state keeps its own a0 where it does not act */
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_OK);
    assert_true(lvec_test_diag(&st2).kappa0 == LVEC_R(0.0));
    print_message("F = 0: a0 not estimated (flags 0x%x), kappa1 %.2e after 29 fixed measurements, l "
                  "error %.1e rad\n",
                  (unsigned)o.flags, (double)o.kappa1, sim_angle(l, (double[3]){d.l0_O[0], d.l0_O[1], d.l0_O[2]}));
}

/* ---- the demo arc ------------------------------------------------------------ */

static void test_arc_demo(void **state)
{
    const double sig[3] = {3e-4, 1e-3, 3e-3}, off[2] = {0.3, -0.3};
    int is, io;
    (void)state;
    load_demo();
    print_message("demo scenario: F %.6f G %.6f |L| %.3f kscale %.5e s, a0 %.3e N m, kappa0 %.6f\n", demo.F,
                  demo.G, demo.L, demo.kscale, demo.a0, demo.k0);
    for (is = 0; is < 3; is++) {
        for (io = 0; io < 2; io++) {
            lvec_est_cfg ec;
            lvec_est e;
            sim_result r;
            sim_rng g;
            const uint64_t seed = 1000u + 10u * (uint64_t)is + (uint64_t)io;
            sim_rng_seed(&g, seed);
            sim_ecfg(demo.a0 * (1.0 + off[io]), 0.3 * demo.a0, 0.0, 0.0, 0, sig[is], &ec);
            assert_int_equal(sim_run(&demo, &ec, T, TR, NDAY, sig[is], &g, NULL, &e, NULL, &r, NULL), 0);
            print_message("  seed %llu sigma %.1e rad, a priori %+3.0f %%: a0 %.6e, error %+.2f sigma, "
                          "sigma_a0/a0 %.2e, l error %.1e rad, accepted %u refused %u\n",
                          (unsigned long long)seed, sig[is], 100.0 * off[io], r.a0, (r.a0 - demo.a0) / r.sa0,
                          r.sa0 / demo.a0, r.l_err, r.n_acc, r.n_rej);
            assert_int_equal(r.errors, 0);
            assert_true(fabs(r.a0 - demo.a0) <= 3.0 * r.sa0);
            assert_true(r.n_acc == NDAY - 1 && r.n_rej == 0u);
        }
    }
}

static void test_sigma_scaling(void **state)
{
    static long long T4[4 * (NDAY - 1) + 1];
    static double TR4[4 * (NDAY - 1) + 1][3], H[4 * (NDAY - 1) + 1][4], H1[NDAY][4];
    const long n4 = 4 * (NDAY - 1) + 1;
    const long marks[] = {30, 60, 91, 182, 273, 365};
    lvec_est_cfg ec;
    lvec_est e;
    sim_result r;
    sim_rng g;
    size_t k;
    (void)state;
    load_demo();
    sim_ecfg(demo.a0, 0.3 * demo.a0, 0.0, 0.0, 0, 1e-3, &ec);
    /* the same year, 1 and 4 measurements a day (seed 7 each), sigma 1 mrad */
    sim_rng_seed(&g, 7u);
    assert_int_equal(sim_run(&demo, &ec, T, TR, NDAY, 1e-3, &g, NULL, &e, NULL, &r, H1), 0);
    sim_grid(&demo, n4, 4, T4);
    sim_truth(&demo, T4, n4, TR4);
    sim_rng_seed(&g, 7u);
    assert_int_equal(sim_run(&demo, &ec, T4, TR4, n4, 1e-3, &g, NULL, &e, NULL, &r, H), 0);
    print_message("sigma_a0/a0 against the arc (1 mrad, 1 / day; 4 / day on the same days):\n");
    for (k = 0; k < sizeof marks / sizeof marks[0]; k++) {
        const long d = marks[k];
        const double s1 = H1[d][0] / demo.a0, s4 = H[4 * d][0] / demo.a0;
        print_message("  day %3ld: n %3ld sigma %.3e (x sqrt(n) %.3e); 4/day %.3e, ratio %.3f\n", d, d, s1,
                      s1 * sqrt((double)d), s4, s1 / s4);
        if (d >= 91) {
            /* four times the measurements on the same arc: sigma / 2 */
            assert_true(s1 / s4 > 1.85 && s1 / s4 < 2.15);
        }
    }
    /* on a growing arc sigma falls faster than 1/sqrt(n): the phase of the
     * cone grows with the arc (d phi / d kappa0 = kappa0 Delta nu / W) */
    assert_true(H1[365][0] * sqrt(365.0) < H1[91][0] * sqrt(91.0));
}

static const double MC_SIG[3] = {3e-4, 1e-3, 3e-3};

/* A Monte Carlo's verdict: no errors, all 100 runs, the mean NEES in its
 * band, and the mean NEES after 1, 10, 30, 91 and 182 days of the same runs,
 * each against the same band. */
static void nees_check(const sim_mc_out *m)
{
    int j;
    assert_int_equal(m->errors, 0);
    assert_int_equal(m->runs, 100);
    assert_true(m->nees_mean >= m->band[0] && m->nees_mean <= m->band[1]);
    print_message("  mean NEES of the same runs after day");
    for (j = 0; j < SIM_NCHK; j++) {
        print_message(" %ld: %.3f%s", sim_chk[j], m->nees_at[j], (j + 1 < SIM_NCHK) ? "," : "\n");
    }
    for (j = 0; j < SIM_NCHK; j++) {
        assert_true(m->nees_at[j] >= m->band[0] && m->nees_at[j] <= m->band[1]);
    }
}

static void test_nees_a0(void **state)
{
    sim_mc_out m;
    (void)state;
    load_demo();
    sim_mc(&demo, T, TR, NDAY, 100, 20240601u, MC_SIG, 3, 0.3, 0, 0.0, &m);
    print_message("NEES, a0 only: seed 20240601, %d runs x %d measurements, sigma 0.3/1/3 mrad, a priori "
                  "a0 ~ N(a0, (0.3 a0)^2): mean NEES %.3f (dim %d), 95 %% band [%.3f, %.3f]; z of a0 mean "
                  "%+.3f std %.3f max %.2f; refusals %u\n",
                  m.runs, NDAY - 1, m.nees_mean, m.dim, m.band[0], m.band[1], m.z_mean, m.z_std, m.z_max,
                  m.n_rej);
    nees_check(&m);
}

static void test_nees_a1(void **state)
{
    static double TRa[NDAY][3];
    sim_case c;
    sim_mc_out m;
    (void)state;
    load_demo();
    c = demo;
    c.a1 = 1.0e-5;
    c.sc.a1 = c.a1;
    sim_case_kappa(&c);
    sim_truth(&c, T, NDAY, TRa);
    sim_mc(&c, T, TRa, NDAY, 100, 20240602u, MC_SIG, 3, 0.3, 1, 1.0e-5, &m);
    print_message("NEES, a0 and a1 (a1 = 1e-5 N m, kappa1 %.4f, a priori a1 ~ N(a1, 1e-5^2)): seed 20240602, "
                  "%d runs: mean NEES %.3f (dim %d), 95 %% band [%.3f, %.3f]; z of a0 %+.3f (std %.3f), of a1 "
                  "%+.3f (std %.3f)\n",
                  c.k1, m.runs, m.nees_mean, m.dim, m.band[0], m.band[1], m.z_mean, m.z_std, m.z1_mean,
                  m.z1_std);
    nees_check(&m);
}

static void test_outliers(void **state)
{
    unsigned char mask[NDAY];
    lvec_est_cfg ec;
    lvec_est e;
    sim_result clean, dirty;
    sim_rng g, pick;
    int k, nout, is;
    (void)state;
    load_demo();
    for (is = 0; is < 3; is++) {
        memset(mask, 0, sizeof mask);
        sim_rng_seed(&pick, 99u + (uint64_t)is);
        for (k = 1; k < NDAY; k++) {
            mask[k] = (unsigned char)(sim_uniform(&pick) < 0.01);
        }
        nout = 0;
        for (k = 0; k < NDAY; k++) {
            nout += mask[k];
        }
        sim_ecfg(1.3 * demo.a0, 0.3 * demo.a0, 0.0, 0.0, 0, MC_SIG[is], &ec);
        sim_rng_seed(&g, 5u);
        assert_int_equal(sim_run(&demo, &ec, T, TR, NDAY, MC_SIG[is], &g, NULL, &e, NULL, &clean, NULL), 0);
        sim_rng_seed(&g, 5u);
        assert_int_equal(sim_run(&demo, &ec, T, TR, NDAY, MC_SIG[is], &g, mask, &e, NULL, &dirty, NULL), 0);
        print_message("outliers (seed 99+%d: %d of %d rows 100 sigma off, sigma %.1e): refused %u, a0 moved by "
                      "%.3f sigma (clean %.6e, with outliers %.6e)\n",
                      is, nout, NDAY - 1, MC_SIG[is], dirty.n_rej, (dirty.a0 - clean.a0) / clean.sa0, clean.a0,
                      dirty.a0);
        assert_true(nout >= 1);
        assert_int_equal((int)dirty.n_rej, nout);
        assert_true(fabs(dirty.a0 - clean.a0) < clean.sa0);
        assert_true(fabs(dirty.a0 - demo.a0) <= 3.0 * dirty.sa0);
    }
}

/* ---- full dynamics ----------------------------------------------------------- */

static void test_full_dynamics(void **state)
{
    enum { NF = 400 };
    static long long tf[NF];
    static double lf[NF][3], la[NF][3];
    const double sig[2] = {3e-4, 1e-3};
    sim_case c;
    long n, k;
    double worst = 0.0;
    int is, io;
    (void)state;
    assert_int_equal(sim_case_load(SCALED, &c), 0);
    n = sim_full(&c, NF, tf, lf);
    assert_true(n == 361);
    sim_truth(&c, tf, n, la);
    for (k = 0; k < n; k++) {
        worst = fmax(worst, sim_angle(lf[k], la[k]));
    }
    print_message("full dynamics (%s, %ld rows over one orbit): kappa0 %.4f, |full - averaged| <= %.2e rad\n",
                  SCALED, n, c.k0, worst);
    for (is = 0; is < 2; is++) {
        for (io = 0; io < 2; io++) {
            lvec_est_cfg ec;
            lvec_est e;
            sim_result r;
            sim_rng g;
            sim_rng_seed(&g, 300u + 2u * (uint64_t)is + (uint64_t)io);
            sim_ecfg(c.a0 * (io ? 0.7 : 1.3), 0.3 * c.a0, 0.0, 0.0, 0, sig[is], &ec);
            assert_int_equal(sim_run(&c, &ec, tf, lf, n, sig[is], &g, NULL, &e, NULL, &r, NULL), 0);
            print_message("  full-model telemetry, seed %d, sigma %.1e, a priori %+.0f %%: a0 %.5e (truth %.5e) "
                          "error %+.2f sigma, sigma_a0/a0 %.2e, NEES %.2f\n",
                          300 + 2 * is + io, sig[is], io ? -30.0 : 30.0, r.a0, c.a0, (r.a0 - c.a0) / r.sa0,
                          r.sa0 / c.a0, r.nees);
            assert_int_equal(r.errors, 0);
            assert_true(fabs(r.a0 - c.a0) <= 3.0 * r.sa0);
        }
    }
    {
        /* the averaging error alone: the full model's l without noise, the
         * filter told sigma = 6e-5 rad (the size of |full - averaged|) */
        lvec_est_cfg ec;
        lvec_est e;
        lvec_state st;
        lvec_real y[3];
        lvec_est_out o;
        sim_ecfg(c.a0 * 1.3, 0.3 * c.a0, 0.0, 0.0, 0, 6e-5, &ec);
        assert_int_equal(sim_state(&c, c.a0 * 1.3, lf[0], &st), 0);
        assert_int_equal(lvec_est_init(&e, &st, &ec), LVEC_OK);
        for (k = 1; k < n; k++) {
            int i;
            for (i = 0; i < 3; i++) {
                y[i] = (lvec_real)lf[k][i];
            }
            assert_true(lvec_est_update(&e, tf[k], y, LVEC_R(6e-5)) == LVEC_OK);
        }
        assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
        print_message("  full-model l without noise (filter sigma 6e-5 rad): a0 %.5e, relative bias %+.2e "
                      "(%+.2f sigma_a0); eps_orbit ~ 1.9e-3, eps_torque ~ 2.3e-4\n",
                      (double)o.a0, (double)o.a0 / c.a0 - 1.0, ((double)o.a0 - c.a0) / (double)o.sigma_a0);
        assert_true(fabs((double)o.a0 / c.a0 - 1.0) < 3e-4); /* O(eps) */
    }
}

static void test_gap(void **state)
{
    /* 60 days without measurements (days 100 .. 159), a0 alone and a0 with a1 */
    static long long tg[NDAY];
    static double trg[NDAY][3];
    sim_case c;
    long k, n;
    int a1;
    (void)state;
    load_demo();
    for (a1 = 0; a1 < 2; a1++) {
        lvec_est_cfg ec;
        lvec_est e;
        lvec_est_out o;
        sim_result r;
        sim_rng g;
        c = demo;
        c.a1 = a1 ? 1e-5 : 0.0;
        c.sc.a1 = c.a1;
        sim_case_kappa(&c);
        n = 0;
        for (k = 0; k < NDAY; k++) {
            if (k < 100 || k >= 160) {
                tg[n++] = T[k];
            }
        }
        sim_truth(&c, tg, n, trg);
        sim_rng_seed(&g, 21u + (uint64_t)a1);
        sim_ecfg(1.3 * c.a0, 0.3 * c.a0, 0.0, 1e-5, a1, 1e-3, &ec);
        assert_int_equal(sim_run(&c, &ec, tg, trg, n, 1e-3, &g, NULL, &e, NULL, &r, NULL), 0);
        assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
        print_message("60-day gap (seed %d, %s): %u accepted, a0 error %+.2f sigma, flags 0x%x\n", 21 + a1,
                      a1 ? "a0 and a1" : "a0", r.n_acc, (r.a0 - c.a0) / r.sa0, (unsigned)o.flags);
        assert_int_equal(r.errors, 0);
        assert_true(r.n_acc == (unsigned)(n - 1));
        assert_true(fabs(r.a0 - c.a0) <= 3.0 * r.sa0);
    }
}

/* ---- the re-anchored predictor ----------------------------------------------- */

static void test_predict_year(void **state)
{
    static long long T2[2 * NDAY - 1];
    static double TR2[2 * NDAY - 1][3], ef[NDAY], sf[NDAY], ep[NDAY];
    sim_result r;
    double wf = 0.0, wp = 0.0, wz = 0.0;
    long k;
    (void)state;
    load_demo();
    sim_grid(&demo, 2 * NDAY - 1, 1, T2);
    sim_truth(&demo, T2, 2 * NDAY - 1, TR2);
    assert_int_equal(sim_predict_ahead(&demo, T2, TR2, NDAY, 2 * NDAY - 1, 1e-3, 0.3, 11u, ef, sf, ep, &r), 0);
    for (k = 0; k < NDAY - 1; k++) {
        wf = fmax(wf, ef[k]);
        wp = fmax(wp, ep[k]);
        wz = fmax(wz, ef[k] / sf[k]);
    }
    print_message("prediction over the following year (seed 11, sigma 1 mrad, a priori +30 %%, fitted a0 %+.2e "
                  "relative): fitted a0 <= %.2e rad (<= %.2f x its predicted sigma), a priori a0 from the same "
                  "anchor <= %.2e rad\n",
                  r.a0 / demo.a0 - 1.0, wf, wz, wp);
    assert_true(wf < 1e-3 && wp > 100.0 * wf);
    assert_true(wz < 4.0);
}

static void test_est_state(void **state)
{
    /* the predictor state of the estimate: at the epoch it predicts the
     * estimated l; in place and into another state alike; a0 in the state */
    lvec_est_cfg ec;
    lvec_est e;
    lvec_est_out o;
    lvec_state st, st2, st3;
    lvec_out p;
    lvec_diagnostics d, d2;
    sim_result r;
    sim_rng g;
    double l[3], le[3];
    (void)state;
    load_demo();
    sim_ecfg(1.3 * demo.a0, 0.3 * demo.a0, 0.0, 0.0, 0, 1e-3, &ec);
    sim_rng_seed(&g, 17u);
    assert_int_equal(sim_run(&demo, &ec, T, TR, 100, 1e-3, &g, NULL, &e, &st, &r, NULL), 0);
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_int_equal(lvec_est_state(&e, &st, &st2), LVEC_OK);
    st3 = st;
    assert_int_equal(lvec_est_state(&e, &st3, &st3), LVEC_OK);
    assert_memory_equal(&st2, &st3, sizeof st2);
    /* again from the re-anchored state: the same state */
    assert_int_equal(lvec_est_state(&e, &st2, &st3), LVEC_OK);
    assert_memory_equal(&st2, &st3, sizeof st2);
    d = lvec_test_diag(&st);
    d2 = lvec_test_diag(&st2);
    assert_true(d2.t0 == o.t && d2.L == d.L && d2.D == d.D && d2.F == d.F);
    assert_true(fabs((double)d2.kappa0 - (double)o.kappa0) <= 8.0 * (double)LVEC_EPS * fabs((double)o.kappa0));
    assert_int_equal(lvec_predict(&st2, o.t, &p), LVEC_OK);
    to_d3(p.l_O, l);
    to_d3(o.l_O, le);
    print_message("lvec_est_state after 99 days: kappa0 %.6f (estimate %.6f), l at the epoch %.1e rad from the "
                  "estimate\n",
                  (double)d2.kappa0, (double)o.kappa0, sim_angle(l, le));
    assert_true(sim_angle(l, le) <= 16.0 * (double)LVEC_EPS);
}

/* ---- a general body ---------------------------------------------------------- */

/* A tensor with products of inertia and a torque axis off the principal axes
 * (cfg.inertia_off_B, cfg.k_B): the estimator takes F, G, kscale and |L| of
 * the state's build and lvec_*_est_state builds through the same path, so
 * it needs nothing of its own. Noise-free daily measurements of the true
 * state's prediction for a year, a priori a0 30 % high: a0 recovered, and
 * the re-anchored predictor against the truth a year later. */
static void test_general_body(void **state)
{
    static const lvec_real w[3] = {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)};
    static const lvec_real q[4] = {LVEC_R(0.9238795), LVEC_R(0.0), LVEC_R(0.3826834), LVEC_R(0.0)};
    const double a0 = 2.3e-5;
    const lvec_time_t day = 86400000;
    lvec_cfg cfg;
    lvec_state truth, prior, post;
    lvec_est e;
    lvec_est_cfg ec;
    lvec_est_out o;
    lvec_out p0, p1, p2;
    lvec_diagnostics dt, dp;
    double l0[3], l1[3], l2[3], err_prior, err_post;
    int k;
    (void)state;
    assert_int_equal(lvec_cfg_defaults(&cfg), LVEC_OK);
    cfg.inertia_B[0] = LVEC_R(2000.0);
    cfg.inertia_B[1] = LVEC_R(1500.0);
    cfg.inertia_B[2] = LVEC_R(1000.0);
    cfg.inertia_off_B[0] = LVEC_R(60.0);
    cfg.inertia_off_B[1] = LVEC_R(-40.0);
    cfg.inertia_off_B[2] = LVEC_R(25.0);
    cfg.k_B[0] = LVEC_R(0.3);
    cfg.k_B[2] = LVEC_R(0.954); /* |k_B| - 1 = 6e-5: normalised by the build */
    cfg.a0 = (lvec_real)a0;
    cfg.r0 = LVEC_R(1.495978707e11);
    cfg.mu = LVEC_R(1.32712440018e20);
    cfg.p = LVEC_R(1.4915e11);
    cfg.e = LVEC_R(0.0167);
    assert_int_equal(lvec_init_omega(&truth, &cfg, w, q, 0), LVEC_OK);
    cfg.a0 = (lvec_real)(1.3 * a0);
    assert_int_equal(lvec_init_omega(&prior, &cfg, w, q, 0), LVEC_OK);
    dt = lvec_test_diag(&truth);
    dp = lvec_test_diag(&prior);
    assert_true(dt.F != LVEC_R(0.0) && dt.F == dp.F && dt.G == dp.G);
    assert_int_equal(lvec_est_cfg_defaults(&ec), LVEC_OK);
    ec.a0 = (lvec_real)(1.3 * a0);
    ec.sigma_a0 = (lvec_real)(0.5 * a0);
    ec.sigma_l0 = LVEC_R(1e-3);
    assert_int_equal(lvec_est_init(&e, &prior, &ec), LVEC_OK);
    for (k = 1; k <= 365; k++) { /* bound: 365 */
        assert_int_equal(lvec_predict(&truth, k * day, &p0), LVEC_OK);
        assert_int_equal(lvec_est_update(&e, k * day, p0.l_O, LVEC_R(1e-4)), LVEC_OK);
    }
    assert_int_equal(lvec_est_get(&e, &o), LVEC_OK);
    assert_true((o.flags & LVEC_EST_F_A0_UNOBS) == 0u);
    assert_true(fabs((double)o.a0 - a0) <= 3.0 * (double)o.sigma_a0);
    assert_true(fabs((double)o.a0 - a0) <= 1e-3 * a0);
    assert_int_equal(lvec_est_state(&e, &prior, &post), LVEC_OK);
    assert_int_equal(lvec_predict(&truth, 730 * day, &p0), LVEC_OK);
    assert_int_equal(lvec_predict(&prior, 730 * day, &p1), LVEC_OK);
    assert_int_equal(lvec_predict(&post, 730 * day, &p2), LVEC_OK);
    to_d3(p0.l_O, l0);
    to_d3(p1.l_O, l1);
    to_d3(p2.l_O, l2);
    err_prior = sim_angle(l0, l1);
    err_post = sim_angle(l0, l2);
    print_message("general body (tensor, k_B oblique, F %.6f G %.6f): a0 %.6e (truth %.6e, %+.2f sigma, "
                  "sigma_a0/a0 %.2e) after 365 noise-free rows at 1e-4 rad; l two years out: %.2e rad from the "
                  "truth (a priori a0: %.2e rad)\n",
                  (double)dt.F, (double)dt.G, (double)o.a0, a0, ((double)o.a0 - a0) / (double)o.sigma_a0,
                  (double)o.sigma_a0 / a0, err_post, err_prior);
    assert_true(err_post <= 1e-3 && err_post * 100.0 <= err_prior);
}

static void test_sizes(void **state)
{
    (void)state;
    print_message("sizeof(lvec_est) %zu B, sizeof(lvec_est_cfg) %zu B, sizeof(lvec_est_out) %zu B, "
                  "sizeof(lvec_jac) %zu B (lvec_real of %zu B)\n",
                  sizeof(lvec_est), sizeof(lvec_est_cfg), sizeof(lvec_est_out), sizeof(lvec_jac), sizeof(lvec_real));
    assert_int_equal(sizeof(lvec_est), LVEC_EST_SIZE);
    if (!LVEC_DOUBLE) {
        assert_true(sizeof(lvec_est) <= 160u);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_input),     cmocka_unit_test(test_rejected_counts),
        cmocka_unit_test(test_unobservable),  cmocka_unit_test(test_arc_demo),
        cmocka_unit_test(test_sigma_scaling), cmocka_unit_test(test_nees_a0),
        cmocka_unit_test(test_nees_a1),       cmocka_unit_test(test_outliers),
        cmocka_unit_test(test_full_dynamics), cmocka_unit_test(test_gap),
        cmocka_unit_test(test_predict_year),  cmocka_unit_test(test_est_state),
        cmocka_unit_test(test_general_body),  cmocka_unit_test(test_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
