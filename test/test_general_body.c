/*
 * test_general_body.c - inputs as a spacecraft has them: an inertia tensor with
 * products of inertia (cfg.inertia_off_B) and a torque axis off the
 * principal axes (cfg.k_B), through the public API, against independent
 * truth:
 *   1. invariance: the same body described in rotated body axes (J' = R J R^T,
 *      k' = R k, omega' = R omega, q' = q conj(q_R)) predicts the same l_O;
 *   2. F and G against the host's own quadrature of the analytic Euler-
 *      Poinsot motion in the principal frame (sim_host/avg_ode.c avgode_FG,
 *      with its own Jacobi eigenvectors, sim_host/scenario.c), for random
 *      bodies and random k, including k where l.k and F have opposite signs;
 *   3. the full dynamics (sim_host full_run: Euler's equations with J in the
 *      body frame and the torque about k_B, DOP853) on a scaled scenario with
 *      a rotated tensor and an oblique k: within VAL_C eps, as
 *      test/test_validate.c holds the paper's form;
 *   4. the paper's form is the special case: k_B = 0 and k_B = (0, 0, 1) give
 *      the same bytes of state, and statuses for a bad k_B or tensor.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "avg_ode.h"
#include "full_run.h"
#include "lvec_test.h"
#include "scenario.h"
#include "test_geom.h"

#define VAL_C 1.0 /* bar of test_validate.c: max angle <= VAL_C eps against the full model */

static uint64_t rng = 0xD1B54A32D192ED03ull;
static double urand(void) { return tg_urand(&rng); }
static void rand_quat(double q[4]) { tg_rand_quat(&rng, q); }
#define angle tg_angle
#define quat_mat tg_quat_mat
#define qmul tg_qmul

/* A body: tensor J (6: xx yy zz xy xz yz), k, omega, q; scenario orbit. */
typedef struct {
    double J[6], k[3], w[3], q[4];
} body_t;

/* The same body in axes rotated by q_R (v_B' = R v_B). */
static body_t rotated(const body_t *b, const double q_R[4])
{
    double R[3][3], J[3][3], Jr[3][3], qc[4] = {q_R[0], -q_R[1], -q_R[2], -q_R[3]};
    body_t r;
    quat_mat(q_R, R);
    J[0][0] = b->J[0];
    J[1][1] = b->J[1];
    J[2][2] = b->J[2];
    J[0][1] = J[1][0] = b->J[3];
    J[0][2] = J[2][0] = b->J[4];
    J[1][2] = J[2][1] = b->J[5];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            long double s = 0.0L;
            for (int m = 0; m < 3; m++) {
                for (int n = 0; n < 3; n++) s += (long double)R[i][m] * J[m][n] * R[j][n];
            }
            Jr[i][j] = (double)s;
        }
        r.k[i] = R[i][0] * b->k[0] + R[i][1] * b->k[1] + R[i][2] * b->k[2];
        r.w[i] = R[i][0] * b->w[0] + R[i][1] * b->w[1] + R[i][2] * b->w[2];
    }
    r.J[0] = Jr[0][0];
    r.J[1] = Jr[1][1];
    r.J[2] = Jr[2][2];
    r.J[3] = 0.5 * (Jr[0][1] + Jr[1][0]);
    r.J[4] = 0.5 * (Jr[0][2] + Jr[2][0]);
    r.J[5] = 0.5 * (Jr[1][2] + Jr[2][1]);
    qmul(b->q, qc, r.q);
    return r;
}

/* SI: 1 au circular orbit, a0 a few uN m: kappa0 ~ 1. */
static lvec_cfg cfg_si(const body_t *b)
{
    lvec_cfg c;
    lvec_cfg_defaults(&c);
    for (int i = 0; i < 3; i++) {
        c.inertia_B[i] = (lvec_real)b->J[i];
        c.inertia_off_B[i] = (lvec_real)b->J[3 + i];
        c.k_B[i] = (lvec_real)b->k[i];
    }
    c.a0 = LVEC_R(4.0e-6);
    c.a1 = LVEC_R(0.0);
    c.r0 = LVEC_R(1.495978707e11);
    c.mu = LVEC_R(1.32712440018e20);
    c.p = LVEC_R(1.495978707e11);
    c.e = LVEC_R(0.2);
    c.t_peri = 0;
    return c;
}

static lvec_status init_body(lvec_state *st, const body_t *b, lvec_cfg *c)
{
    lvec_real w[3], q[4];
    *c = cfg_si(b);
    for (int i = 0; i < 3; i++) w[i] = (lvec_real)b->w[i];
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)b->q[i];
    return lvec_init_omega(st, c, w, q, 0);
}

/* a triaxial body away from its separatrix, k = body z, principal axes */
static body_t body_diag(void)
{
    body_t b = {{1200.0, 1000.0, 800.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, {0.01, 0.004, 0.06}, {0}};
    rand_quat(b.q);
    return b;
}

static void test_invariance(void **unused)
{
    double worst = 0.0;
    const double bar = LVEC_DOUBLE ? 1e-9 : 2e-3;
    (void)unused;
    for (int n = 0; n < 20; n++) {
        body_t b = body_diag(), r;
        double qR[4];
        lvec_state s1, s2;
        lvec_cfg c1, c2;
        if (n % 2 == 1) { /* an oblique torque axis as well */
            const double kn = sqrt(0.09 + 0.04 + 1.0);
            b.k[0] = 0.3 / kn;
            b.k[1] = -0.2 / kn;
            b.k[2] = 1.0 / kn;
        }
        rand_quat(qR);
        r = rotated(&b, qR);
        assert_int_equal(init_body(&s1, &b, &c1), LVEC_OK);
        assert_int_equal(init_body(&s2, &r, &c2), LVEC_OK);
        for (int d = 0; d <= 5 * 365; d += 30) {
            lvec_out o1, o2;
            double l1[3], l2[3];
            const lvec_time_t t = (lvec_time_t)d * 86400000;
            assert_int_equal(lvec_predict(&s1, t, &o1), LVEC_OK);
            assert_int_equal(lvec_predict(&s2, t, &o2), LVEC_OK);
            for (int i = 0; i < 3; i++) {
                l1[i] = (double)o1.l_O[i];
                l2[i] = (double)o2.l_O[i];
            }
            worst = fmax(worst, angle(l1, l2));
        }
    }
    print_message("rotated body axes, 20 bodies x 5 years: max angle %.3e rad (bar %.1e)\n", worst, bar);
    assert_true(worst <= bar);
}

/* F, G of the module against the host quadrature (independent code). */
static void test_FG_quadrature(void **unused)
{
    double wF = 0.0, wG = 0.0;
    int opposite = 0, n_ok = 0;
    const double bar = LVEC_DOUBLE ? 1e-8 : 2e-5;
    (void)unused;
    for (int n = 0; n < 200; n++) {
        body_t b, r;
        double qR[4], kn = 0.0, F, G, LB[3], ldotk;
        lvec_state st;
        lvec_cfg c;
        lvec_diagnostics d;
        scenario_t sc;
        const double I[3] = {800.0 + 300.0 * urand(), 1000.0 + 300.0 * urand(), 1400.0 + 300.0 * urand()};
        b.J[0] = I[0];
        b.J[1] = I[1];
        b.J[2] = I[2];
        b.J[3] = b.J[4] = b.J[5] = 0.0;
        for (int i = 0; i < 3; i++) {
            b.k[i] = urand() - 0.5;
            kn += b.k[i] * b.k[i];
            b.w[i] = 0.05 * (urand() - 0.5);
        }
        for (int i = 0; i < 3; i++) b.k[i] /= sqrt(kn);
        rand_quat(b.q);
        rand_quat(qR);
        r = (n % 4 == 0) ? b : rotated(&b, qR);
        if (init_body(&st, &r, &c) != LVEC_OK) continue;
        d = lvec_test_diag(&st);
        if ((d.flags & LVEC_FLAG_NEAR_SEPARATRIX) != 0u || fabs((double)d.sep) < 0.05) continue;
        memset(&sc, 0, sizeof sc);
        for (int i = 0; i < 6; i++) sc.J_B[i] = r.J[i];
        for (int i = 0; i < 3; i++) {
            sc.inertia_B[i] = r.J[i];
            sc.k_B[i] = r.k[i];
            sc.omega_B[i] = r.w[i];
        }
        for (int i = 0; i < 4; i++) sc.q_BO[i] = r.q[i];
        assert_int_equal(avgode_FG(&sc, &F, &G), 0);
        wF = fmax(wF, fabs((double)d.F - F));
        wG = fmax(wG, fabs((double)d.G - G));
        scenario_L_B(&sc, LB);
        ldotk = LB[0] * r.k[0] + LB[1] * r.k[1] + LB[2] * r.k[2];
        if (F * ldotk < 0.0 && fabs(F) > 0.05) opposite++;
        n_ok++;
    }
    print_message("F, G vs quadrature, %d bodies (random J axes, random k): |dF| %.2e, |dG| %.2e "
                  "(bar %.0e); %d with sign(l.k) != sign(F)\n",
                  n_ok, wF, wG, bar, opposite);
    assert_true(n_ok >= 100);
    assert_true(opposite >= 5); /* the sign rule of cos_lk is exercised */
    assert_true(wF <= bar && wG <= bar);
}

/* The scaled scenario of test_validate.c (spin 0.3 rad/s, a two-hour orbit),
 * given as a rotated tensor with an oblique torque axis. */
static void test_full_dynamics(void **unused)
{
    static tg_rows f;
    scenario_t sc;
    body_t b = {{2.0, 1.6, 1.0, 0.0, 0.0, 0.0}, {0.25, -0.1, 0.96}, {0.03, 0.04, 0.3}, {0.9, 0.3, 0.2, 0.1}};
    double qR[4] = {0.8, 0.4, -0.2, 0.4}, qn = 0.0, kn = 0.0, eps, worst = 0.0;
    char err[256];
    lvec_cfg c;
    lvec_state st;
    lvec_real w[3], q[4];
    (void)unused;
    for (int i = 0; i < 4; i++) qn += b.q[i] * b.q[i];
    for (int i = 0; i < 4; i++) b.q[i] /= sqrt(qn);
    for (int i = 0; i < 3; i++) kn += b.k[i] * b.k[i];
    for (int i = 0; i < 3; i++) b.k[i] /= sqrt(kn);
    qn = 0.0;
    for (int i = 0; i < 4; i++) qn += qR[i] * qR[i];
    for (int i = 0; i < 4; i++) qR[i] /= sqrt(qn);
    b = rotated(&b, qR);
    memset(&sc, 0, sizeof sc);
    for (int i = 0; i < 6; i++) sc.J_B[i] = b.J[i];
    for (int i = 0; i < 3; i++) {
        sc.inertia_B[i] = b.J[i];
        sc.k_B[i] = b.k[i];
        sc.omega_B[i] = b.w[i];
    }
    for (int i = 0; i < 4; i++) sc.q_BO[i] = b.q[i];
    sc.a0 = 1.4e-4;
    sc.r0 = 1.0e7;
    sc.p = 1.0e7;
    sc.mu = 7.6e14;
    sc.e = 0.1;
    sc.t_peri = 1000.0;
    sc.t_start = 0.0;
    sc.t_end = 14400.0;
    sc.dt = 7.2;
    f.k = 0;
    assert_int_equal(full_run(&sc, 1e-11, tg_keep_row, &f, err, sizeof err), 0);
    lvec_cfg_defaults(&c);
    for (int i = 0; i < 3; i++) {
        c.inertia_B[i] = (lvec_real)b.J[i];
        c.inertia_off_B[i] = (lvec_real)b.J[3 + i];
        c.k_B[i] = (lvec_real)b.k[i];
        w[i] = (lvec_real)b.w[i];
    }
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)b.q[i];
    c.a0 = (lvec_real)sc.a0;
    c.r0 = (lvec_real)sc.r0;
    c.mu = (lvec_real)sc.mu;
    c.p = (lvec_real)sc.p;
    c.e = (lvec_real)sc.e;
    c.t_peri = 1000000;
    assert_int_equal(lvec_init_omega(&st, &c, w, q, 0), LVEC_OK);
    assert_int_equal(f.k, scenario_rows(&sc));
    for (long k = 0; k < f.k; k++) {
        lvec_out o;
        double l[3];
        assert_int_equal(lvec_predict(&st, (lvec_time_t)llround(7.2 * 1000.0 * (double)k), &o), LVEC_OK);
        for (int i = 0; i < 3; i++) l[i] = (double)o.l_O[i];
        worst = fmax(worst, angle(l, f.l[k]));
    }
    eps = fmax(full_eps_torque(&sc, sc.t_peri), full_eps_orbit(&sc, sc.t_peri));
    {
        const lvec_diagnostics d = lvec_test_diag(&st);
        print_message("full dynamics, rotated tensor, oblique k (F = %.4f, G = %.4f): max angle %.3e rad "
                      "= %.3f eps (bar %.1f eps); the motion itself %.3e rad\n",
                      (double)d.F, (double)d.G, worst, worst / eps, VAL_C, angle(f.l[0], f.l[f.k - 1]));
    }
    assert_true(worst / eps <= VAL_C);
    assert_true(angle(f.l[0], f.l[f.k - 1]) > 50.0 * worst); /* l moved: the check can see an error */
}

/* The paper's form is the special case, byte for byte; bad inputs. */
static void test_special_case_and_statuses(void **unused)
{
    body_t b = body_diag();
    lvec_state s1, s2;
    lvec_cfg c1, c2;
    lvec_real w[3], q[4];
    (void)unused;
    assert_int_equal(init_body(&s1, &b, &c1), LVEC_OK);
    b.k[2] = 0.0; /* k_B = 0: body z */
    assert_int_equal(init_body(&s2, &b, &c2), LVEC_OK);
    /* the states differ only in the kept configuration's k_B: the same bits out */
    {
        lvec_out o1, o2;
        assert_int_equal(lvec_predict(&s1, 86400000LL * 400, &o1), LVEC_OK);
        assert_int_equal(lvec_predict(&s2, 86400000LL * 400, &o2), LVEC_OK);
        assert_memory_equal(o1.l_O, o2.l_O, sizeof o1.l_O);
        assert_true(o1.nu == o2.nu && o1.R == o2.R && o1.rev == o2.rev);
    }
    {
        /* k = -z, and k = +-y: the same body, the torque axis reversed or moved */
        lvec_state s3;
        lvec_cfg c3;
        const lvec_diagnostics dz = lvec_test_diag(&s1);
        b.k[2] = -1.0;
        assert_int_equal(init_body(&s3, &b, &c3), LVEC_OK);
        const lvec_diagnostics dm = lvec_test_diag(&s3);
        assert_true(dm.F == -dz.F && dm.G == dz.G); /* F odd in k, G even */
        b.k[2] = 0.0;
        b.k[1] = 1.0;
        assert_int_equal(init_body(&s3, &b, &c3), LVEC_OK);
        const lvec_diagnostics dy = lvec_test_diag(&s3);
        b.k[1] = -1.0;
        assert_int_equal(init_body(&s3, &b, &c3), LVEC_OK);
        const lvec_diagnostics dym = lvec_test_diag(&s3);
        assert_true(dy.F == -dym.F && dy.G == dym.G);
        b.k[1] = 0.0;
    }
    for (int i = 0; i < 3; i++) w[i] = (lvec_real)b.w[i];
    for (int i = 0; i < 4; i++) q[i] = (lvec_real)b.q[i];
    {
        lvec_state before;
        memcpy(&before, &s2, sizeof before);
        c2.k_B[0] = LVEC_R(0.5); /* neither zero nor unit */
        assert_int_equal(lvec_init_omega(&s2, &c2, w, q, 0), LVEC_E_AXIS);
        c2.k_B[0] = LVEC_R(0.0);
        c2.k_B[2] = LVEC_R(1.002);
        assert_int_equal(lvec_init_omega(&s2, &c2, w, q, 0), LVEC_E_AXIS);
        c2.k_B[2] = LVEC_R(1.0005); /* within 1e-3: normalised */
        assert_int_equal(lvec_init_omega(&s2, &c2, w, q, 0), LVEC_OK);
        memcpy(&s2, &before, sizeof s2);
        c2.k_B[2] = LVEC_R(0.0);
        /* an indefinite tensor whose diagonal looks fine */
        c2.inertia_off_B[0] = LVEC_R(1150.0);
        assert_int_equal(lvec_init_omega(&s2, &c2, w, q, 0), LVEC_E_INERTIA);
        assert_memory_equal(&s2, &before, sizeof s2);
        c2.inertia_off_B[0] = LVEC_R(2.0e9);
        assert_int_equal(lvec_init_omega(&s2, &c2, w, q, 0), LVEC_E_INERTIA);
        assert_memory_equal(&s2, &before, sizeof s2);
    }
}

/* A spin about the torque axis itself (L parallel to k): cos_lk is +-1 to
 * rounding, and init must not refuse it for a rounding past 1 (an oblique k
 * normalised by the module carries one). */
static void test_spin_about_k(void **unused)
{
    int n_ok = 0;
    (void)unused;
    for (int n = 0; n < 2000; n++) {
        body_t b = body_diag();
        double kn = 0.0;
        lvec_state st;
        lvec_cfg c;
        const double s = (n % 2 == 0) ? 30.0 : -30.0; /* |L| [kg m^2/s], along +k or -k */
        for (int i = 0; i < 3; i++) {
            b.k[i] = urand() - 0.5;
            kn += b.k[i] * b.k[i];
        }
        for (int i = 0; i < 3; i++) {
            b.k[i] /= sqrt(kn);
            b.w[i] = s * b.k[i] / b.J[i]; /* L_B = J omega = s k */
        }
        assert_int_equal(init_body(&st, &b, &c), LVEC_OK);
        {
            const lvec_diagnostics d = lvec_test_diag(&st);
            assert_true(fabs(fabs((double)d.cos_lk) - 1.0) <= 8.0 * (double)LVEC_EPS);
            assert_true(((double)d.cos_lk > 0.0) == (s > 0.0));
        }
        n_ok++;
    }
    assert_int_equal(n_ok, 2000);
}

/* Edges of the sign rule and of the principal frame, each against the host
 * quadrature (sim_host/avg_ode.c) where F is defined:
 *   - l.k exactly 0 at the anchor while l circulates about an axis k has a
 *     component on: F != 0 all the same (cos_lk is then -LVEC_REAL_MIN or +0);
 *   - a spherical inertia with an oblique k: l fixed in the body, F = l.k;
 *   - an indefinite tensor whose omega_B J omega_B is negative: LVEC_E_INERTIA
 *     (the tensor's status, not the energy's). */
static void scenario_of(const body_t *b, scenario_t *sc)
{
    memset(sc, 0, sizeof *sc);
    for (int i = 0; i < 6; i++) sc->J_B[i] = b->J[i];
    for (int i = 0; i < 3; i++) {
        sc->inertia_B[i] = b->J[i];
        sc->k_B[i] = b->k[i];
        sc->omega_B[i] = b->w[i];
    }
    for (int i = 0; i < 4; i++) sc->q_BO[i] = b->q[i];
}

static void test_sign_rule_edges(void **unused)
{
    int found = 0;
    (void)unused;
    for (int n = 0; n < 1000 && found < 4; n++) {
        /* k = (kx, 0, kz) with kx^2 + kz^2 == 1 in the build's precision (the module keeps it) */
        const double ang = 0.96 + 0.3 * urand(); /* kx^2 > 2/3: D > I2, l circulates about z */
        const lvec_real kx = (lvec_real)sin(ang), kz = (lvec_real)cos(ang);
        if (kx * kx + LVEC_R(0.0) * LVEC_R(0.0) + kz * kz != LVEC_R(1.0)) continue;
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            /* I = (2, 3, 4), L_B = sgn (kz, 0, -kx): exact in both precisions, l.k = 0 exactly */
            body_t b = {{2.0, 3.0, 4.0, 0.0, 0.0, 0.0},
                        {(double)kx, 0.0, (double)kz},
                        {sgn * (double)kz / 2.0, 0.0, -sgn * (double)kx / 4.0},
                        {1.0, 0.0, 0.0, 0.0}};
            lvec_state st;
            lvec_cfg c;
            scenario_t sc;
            double F, G;
            assert_int_equal(init_body(&st, &b, &c), LVEC_OK);
            const lvec_diagnostics d = lvec_test_diag(&st);
            scenario_of(&b, &sc);
            assert_int_equal(avgode_FG(&sc, &F, &G), 0);
            assert_true(fabs((double)d.cos_lk) <= (double)LVEC_REAL_MIN); /* l.k = 0 */
            assert_true(fabs(F) > 0.1);                                  /* but F is not */
            assert_true(fabs((double)d.F - F) <= (LVEC_DOUBLE ? 1e-9 : 1e-5));
            found++;
        }
    }
    assert_true(found >= 2);
    {
        /* a sphere, oblique k: F = l.k, G = P2(l.k) */
        body_t b = {{1000.0, 1000.0, 1000.0, 0.0, 0.0, 0.0}, {0.6, 0.0, 0.8}, {0.01, 0.02, -0.005}, {1, 0, 0, 0}};
        lvec_state st;
        lvec_cfg c;
        scenario_t sc;
        double F, G;
        assert_int_equal(init_body(&st, &b, &c), LVEC_OK);
        const lvec_diagnostics d = lvec_test_diag(&st);
        scenario_of(&b, &sc);
        assert_int_equal(avgode_FG(&sc, &F, &G), 0);
        assert_int_equal(d.regime, LVEC_REGIME_SPHERE);
        assert_true(fabs((double)d.F - F) <= 4.0 * (double)LVEC_EPS);
        assert_true(fabs((double)d.G - G) <= 8.0 * (double)LVEC_EPS);
    }
    {
        /* indefinite: eigenvalues (1000, 1000 + 1100, 1000 - 1100) of [[1000 1100 0] [1100 1000 0] [0 0 800]];
         * omega along (1, -1, 0) gives omega J omega < 0 */
        body_t b = {{1000.0, 1000.0, 800.0, 1100.0, 0.0, 0.0}, {0, 0, 0}, {0.01, -0.01, 0.0}, {1, 0, 0, 0}};
        lvec_state st, before;
        lvec_cfg c;
        memset(&st, 0x3C, sizeof st);
        memcpy(&before, &st, sizeof st);
        assert_int_equal(init_body(&st, &b, &c), LVEC_E_INERTIA);
        assert_memory_equal(&st, &before, sizeof st);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_invariance),
        cmocka_unit_test(test_FG_quadrature),
        cmocka_unit_test(test_full_dynamics),
        cmocka_unit_test(test_special_case_and_statuses),
        cmocka_unit_test(test_spin_about_k),
        cmocka_unit_test(test_sign_rule_edges),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
