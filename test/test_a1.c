/*
 * test_a1.c - the a1 solution (fsw/model/a1.c: closed-form a0 + a1 cos(eps)
 * motion; lvec_a1_plan_of, lvec_a1_write, lvec_a1_eval, lvec_a1_period)
 * against a brute-force truth: the averaged equation integrated in the INERTIAL orbit
 * frame, dl_O/dnu = (k0 + k1 l.e_r) e_r x l_O, e_r = (sin nu, 0, cos nu), by
 * the 3-stage Gauss-Legendre method (order 6, double, 2048 steps per orbit;
 * its own step-halving error is checked), then projected on (tau, n, e_r).
 * So the turning-frame equations, the root finder, the reduction and the
 * phase bookkeeping are all tested at once. Regimes: two and four real
 * roots, pure a1 (k0 = 0), k1 of both signs, near a relative equilibrium (and
 * on one), near and on a separatrix, k1 -> 0 against the rigid rotation
 * (host libm closed form), horizon independence, conservation, extreme
 * inputs. The inputs are those the module's caller guarantees (|k0|, |k1| <=
 * 1e3, c0 unit to rounding, |dnu_frac| < 2 pi). Built for f32 and f64; the
 * f32 build is held against the same double truth over 10 orbits. The
 * functions are static in the module's translation unit, which this test
 * includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "lvec_module.c"

/* A solution as the module keeps it: the plan, and the block written from it. */
typedef struct {
    lvec_a1_plan p;
    lvec_a1blk b;
} a1sol;

static lvec_status a1_setup(lvec_real k0, lvec_real k1, const lvec_real c0[3], a1sol *s)
{
    lvec_real zab[2];
    lvec_status rc;
    lvec_a1_libration(k0, k1, c0, zab); /* as state/build.c plans */
    rc = lvec_a1_plan_of(k0, k1, c0, zab, &s->p);
    if (rc == LVEC_OK) {
        lvec_a1_write(&s->p, &s->b);
    }
    return rc;
}

#define PI_D 3.14159265358979323846
#define NSTEP 1024 /* truth steps per orbit (the truth runs at half this step) */

#if defined(__SANITIZE_ADDRESS__)
/* Under ASan+UBSan the long-double truth is ~4x slower: the sanitizer runs
 * check memory and UB on a shorter horizon; the bars' horizons run in the
 * plain f32/f64 builds. */
#define ORBITS 10
#elif LVEC_DOUBLE
#define ORBITS 100
#else
#define ORBITS 10
#endif

/* ---- truth: Gauss-Legendre 6 on the inertial-frame equation ------------- */
/* In long double (x86: 64-bit mantissa): near a separatrix the solution is so
 * sensitive to the energy that a double integrator's rounding drift in H
 * would dominate the comparison. */
typedef long double ld;
typedef struct {
    ld k0, k1;
} rhs_par;

static void rhs(const rhs_par *p, ld nu, const ld l[3], ld d[3])
{
    ld er[3] = {sinl(nu), 0.0L, cosl(nu)};
    ld w = p->k0 + p->k1 * (er[0] * l[0] + er[2] * l[2]);
    d[0] = w * (er[1] * l[2] - er[2] * l[1]);
    d[1] = w * (er[2] * l[0] - er[0] * l[2]);
    d[2] = w * (er[0] * l[1] - er[1] * l[0]);
}

static void gl6_step(const rhs_par *p, ld nu, ld h, ld l[3])
{
    const ld r = sqrtl(15.0L);
    const ld a[3][3] = {{5.0L / 36, 2.0L / 9 - r / 15, 5.0L / 36 - r / 30},
                        {5.0L / 36 + r / 24, 2.0L / 9, 5.0L / 36 - r / 24},
                        {5.0L / 36 + r / 30, 2.0L / 9 + r / 15, 5.0L / 36}};
    const ld b[3] = {5.0L / 18, 4.0L / 9, 5.0L / 18};
    const ld c[3] = {0.5L - r / 10, 0.5L, 0.5L + r / 10};
    ld k[3][3], y[3];
    for (int i = 0; i < 3; i++) rhs(p, nu, l, k[i]);
    for (int it = 0; it < 60; it++) {
        ld kn[3][3], dmax = 0;
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++)
                y[j] = l[j] + h * (a[i][0] * k[0][j] + a[i][1] * k[1][j] + a[i][2] * k[2][j]);
            rhs(p, nu + c[i] * h, y, kn[i]);
        }
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                dmax = fmaxl(dmax, fabsl(kn[i][j] - k[i][j]));
                k[i][j] = kn[i][j];
            }
        if (dmax < 1e-19L) break;
    }
    for (int j = 0; j < 3; j++) l[j] += h * (b[0] * k[0][j] + b[1] * k[1][j] + b[2] * k[2][j]);
}

/* l in (tau, n, e_r) at nu from l_O */
static void to_turning(ld nu, const ld lO[3], double c[3])
{
    c[0] = (double)(cosl(nu) * lO[0] - sinl(nu) * lO[2]);
    c[1] = (double)lO[1];
    c[2] = (double)(sinl(nu) * lO[0] + cosl(nu) * lO[2]);
}

static double dist3(const double a[3], const lvec_real b[3])
{
    double d = 0;
    for (int i = 0; i < 3; i++) d = fmax(d, fabs(a[i] - (double)b[i]));
    return d;
}

static void unit(double v[3])
{
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++) v[i] /= n;
}

typedef struct {
    double self;  /* max |truth(h) - truth(h/2)|: the truth's own error */
    double err;   /* max |l - truth| (component) */
    double dnorm; /* max | |l| - 1 | */
    double dH;    /* max |H - H0| */
    double m1;    /* native complementary parameter of the solution */
    double cond;  /* eps x the module's own sensitivity of l to the anchor's y0 */
} run_res;

/*
 * Integrate from c0 (turning frame at nu = 0, = OXYZ there) over `orbits`,
 * comparing lvec_a1_eval every `every` steps of h = 2 pi / NSTEP. The truth
 * starts from exactly the (rounded) k0, k1, c0 the module sees and runs at
 * h/2; the same run at h estimates its error (order 6: err(h/2) ~ self / 64).
 */
static run_res run(double k0_in, double k1_in, const double c0_in[3], int orbits, int every,
                   uint32_t *flags, double *self)
{
    double c0[3] = {c0_in[0], c0_in[1], c0_in[2]};
    unit(c0);
    a1sol sol;
    lvec_real c0r[3] = {(lvec_real)c0[0], (lvec_real)c0[1], (lvec_real)c0[2]};
    lvec_real k0r = (lvec_real)k0_in, k1r = (lvec_real)k1_in;
    assert_int_equal(a1_setup(k0r, k1r, c0r, &sol), LVEC_OK);
    if (flags) *flags = sol.p.flags;
    double k0 = (double)k0r, k1 = (double)k1r;
    for (int j = 0; j < 3; j++) c0[j] = (double)c0r[j];
    unit(c0);
    rhs_par p = {k0, k1};
    double H0 = c0[1] - k0 * c0[2] - 0.5 * k1 * c0[2] * c0[2];
    ld l[3] = {c0[0], c0[1], c0[2]}, l2[3] = {c0[0], c0[1], c0[2]};
    const ld h = 2 * 3.141592653589793238462643383279503L / NSTEP;
    run_res r = {0, 0, 0, 0, (double)sol.p.m1, 0};
    /* conditioning: the same module from y0 shifted by 30 eps */
    a1sol solp;
    const double dlt = 30.0 * (double)LVEC_EPS;
    {
        double cp[3] = {c0[0], c0[1] + dlt, c0[2]};
        unit(cp);
        lvec_real cpr[3] = {(lvec_real)cp[0], (lvec_real)cp[1], (lvec_real)cp[2]};
        assert_int_equal(a1_setup(k0r, k1r, cpr, &solp), LVEC_OK);
    }
    for (long i = 1; i <= (long)orbits * NSTEP; i++) {
        gl6_step(&p, (ld)(i - 1) * h, h, l);
        gl6_step(&p, (ld)(i - 1) * h, h / 2, l2);
        gl6_step(&p, ((ld)i - 0.5L) * h, h / 2, l2);
        if (i % every) continue;
        int32_t dN = (int32_t)(i / NSTEP);
        double frac = (double)((ld)(i % NSTEP) * h);
        ld nu = (ld)i * h;
        double t[3], t1[3];
        lvec_real c[3];
        to_turning(nu, l2, t);
        to_turning(nu, l, t1);
        lvec_a1_eval(&sol.b, dN, (lvec_real)frac, c);
        {
            lvec_real cq[3];
            lvec_a1_eval(&solp.b, dN, (lvec_real)frac, cq);
            for (int j = 0; j < 3; j++)
                r.cond = fmax(r.cond, fabs((double)cq[j] - (double)c[j]) / dlt * (double)LVEC_EPS);
        }
        double cn = sqrt((double)c[0] * (double)c[0] + (double)c[1] * (double)c[1] +
                         (double)c[2] * (double)c[2]);
        double H = (double)c[1] - k0 * (double)c[2] - 0.5 * k1 * (double)c[2] * (double)c[2];
        r.err = fmax(r.err, dist3(t, c));
        r.dnorm = fmax(r.dnorm, fabs(cn - 1));
        r.dH = fmax(r.dH, fabs(H - H0));
        for (int j = 0; j < 3; j++) r.self = fmax(r.self, fabs(t[j] - t1[j]));
    }
    if (self) *self = r.self;
    return r;
}

/* Tolerances. Double: the 1e-9 rad bar over 100 orbits; float: 1e-4 over 10. */
#if LVEC_DOUBLE
#define TOL_L 1e-9
#define TOL_NORM 4e-16
#define TOL_H 2e-15
#define TOL_PER 4.5e-16 /* period of the rigid rotation, relative (measured 0) */
#else
#define TOL_L 1e-4
#define TOL_NORM 2.5e-7
#define TOL_H 2e-6
#define TOL_PER 2.4e-7 /* (measured 3.3e-8) */
#endif

static void check(const char *name, run_res r, double tol)
{
    print_message("%-30s |dl| %.2e  | |l|-1 | %.1e  |dH| %.1e  m1 %.1e  eps*cond %.0e (truth %.0e)\n",
                  name, r.err, r.dnorm, r.dH, r.m1, r.cond, r.self / 64);
    assert_true(r.self / 64 <= 0.1 * tol); /* the truth must be good enough to judge */
    assert_true(r.err <= tol);
    assert_true(r.dnorm <= TOL_NORM);
    assert_true(r.dH <= TOL_H);
}

/* l finite and unit to rounding */
static void check_unit(const lvec_real c[3])
{
    double n = 0;
    for (int i = 0; i < 3; i++) {
        assert_true(isfinite((double)c[i]));
        n += (double)c[i] * (double)c[i];
    }
    assert_true(fabs(sqrt(n) - 1.0) <= TOL_NORM);
}

/* ---- regimes ------------------------------------------------------------- */
static void test_two_roots(void **state)
{
    (void)state;
    uint32_t f;
    double self;
    const double c0[3] = {0.6, 0.0, 0.8};
    run_res r = run(0.3, -0.8, c0, ORBITS, 97, &f, &self);
    print_message("truth self-check (h vs h/2): %.2e\n", self);
    assert_true(self <= 1e-10);
    assert_false(f & LVEC_A1_F_ROOTS4);
    check("two real roots k0=.3 k1=-.8", r, TOL_L);
    const double c1[3] = {0.7, -0.3, -0.2};
    r = run(0.1, -4.0, c1, ORBITS, 101, &f, NULL);
    assert_false(f & LVEC_A1_F_ROOTS4);
    check("two real roots k0=.1 k1=-4", r, TOL_L);
}

static void test_four_roots(void **state)
{
    (void)state;
    uint32_t f;
    const double c0[3] = {0.1078, 0.2157, 0.9705};
    run_res r = run(0.2, 3.0, c0, ORBITS, 97, &f, NULL);
    assert_true(f & LVEC_A1_F_ROOTS4);
    check("four real roots k0=.2 k1=3", r, TOL_L);
    /* more four-root cases, k1 < 0 and k0 = 0: scan anchors on a grid, take the first two */
    const double ks[2][2] = {{-0.4, -2.5}, {0.0, 4.0}};
    for (int kk = 0; kk < 2; kk++) {
        int taken = 0;
        for (int i = 0; i < 400 && taken < 2; i++) {
            double a = 0.37 + 2 * PI_D * i / 400.0, b = 0.11 + PI_D * (i % 17) / 17.0;
            double c[3] = {sin(b) * cos(a), sin(b) * sin(a), cos(b)};
            lvec_real cr[3] = {(lvec_real)c[0], (lvec_real)c[1], (lvec_real)c[2]};
            a1sol sol;
            assert_int_equal(a1_setup((lvec_real)ks[kk][0], (lvec_real)ks[kk][1], cr, &sol),
                             LVEC_OK);
            if (!(sol.p.flags & LVEC_A1_F_ROOTS4) || (sol.p.flags & LVEC_A1_F_NEAR_SEP) ||
                sol.p.m1 < LVEC_R(0.01))
                continue;
            taken++;
            char name[64];
            snprintf(name, sizeof name, "four real roots k0=%.1f k1=%.1f #%d", ks[kk][0],
                     ks[kk][1], taken);
            r = run(ks[kk][0], ks[kk][1], c, ORBITS, 97, &f, NULL);
            assert_true(f & LVEC_A1_F_ROOTS4);
            check(name, r, TOL_L);
        }
        assert_int_equal(taken, 2);
    }
}

static void test_pure_a1(void **state)
{
    (void)state;
    uint32_t f;
    const double c0[3] = {0.6, 0.1, 0.3};
    check("pure a1 k0=0 k1=2", run(0.0, 2.0, c0, ORBITS, 89, &f, NULL), TOL_L);
    const double c1[3] = {0.2, 0.9, -0.3};
    run_res r = run(0.0, -1.5, c1, ORBITS, 89, &f, NULL); /* passes close to the saddle */
    check("pure a1 k0=0 k1=-1.5 (near saddle)", r, fmax(TOL_L, 10 * r.cond));
    const double c2[3] = {0.0, 0.5, 0.1}; /* anchor at a turning point, x0 = 0 */
    check("pure a1 k0=0 k1=3, x0=0", run(0.0, 3.0, c2, ORBITS, 89, &f, NULL), TOL_L);
}

/* Relative equilibria: x = 0, z + (k0 + k1 z) y = 0 on y^2 + z^2 = 1. */
static int equilibria(double k0, double k1, double al[4])
{
    int n = 0;
    const int M = 4000;
    for (int i = 0; i < M && n < 4; i++) {
        double a = 2 * PI_D * i / M, b = 2 * PI_D * (i + 1) / M;
        double fa = cos(a) + (k0 + k1 * cos(a)) * sin(a);
        double fb = cos(b) + (k0 + k1 * cos(b)) * sin(b);
        if ((fa < 0) == (fb < 0)) continue;
        for (int j = 0; j < 200; j++) {
            double m = 0.5 * (a + b), fm = cos(m) + (k0 + k1 * cos(m)) * sin(m);
            if ((fm < 0) == (fa < 0)) a = m; else b = m;
        }
        al[n++] = 0.5 * (a + b);
    }
    return n;
}

/* e2 = P''/2 at the equilibrium: < 0 centre, > 0 saddle */
static double e2_at(double k0, double k1, double a)
{
    double y = sin(a), z = cos(a), w = k0 + k1 * z;
    return -(1 + w * w + k1 * y);
}

static void test_equilibrium(void **state)
{
    (void)state;
    const double k0 = 0.25, k1 = 1.7;
    double al[4];
    int n = equilibria(k0, k1, al), found = 0;
    for (int i = 0; i < n; i++) {
        if (e2_at(k0, k1, al[i]) >= 0) continue;
        found++;
        double le[3] = {0.0, sin(al[i]), cos(al[i])};
        a1sol sol;
        lvec_real c0[3] = {(lvec_real)le[0], (lvec_real)le[1], (lvec_real)le[2]}, c[3];
        assert_int_equal(a1_setup((lvec_real)k0, (lvec_real)k1, c0, &sol), LVEC_OK);
        double emax = 0;
        for (int j = 0; j <= 200; j++) {
            lvec_a1_eval(&sol.b, j / 2, (lvec_real)(0.37 * (j % 17)), c);
            emax = fmax(emax, dist3(le, c));
        }
        print_message("on the centre at alpha %.4f: flags %#x, max drift %.2e\n", al[i],
                      sol.p.flags, emax);
        assert_true(emax <= 8.0 * (double)LVEC_EPS);
        /* near it: amplitudes 1e-3 and 1e-7 */
        const double amp[2] = {1e-3, 1e-7};
        for (int j = 0; j < 2; j++) {
            double cn0[3] = {amp[j], le[1] - 0.5 * amp[j] * le[2], le[2] + 0.5 * amp[j] * le[1]};
            char name[64];
            snprintf(name, sizeof name, "near centre, amplitude %.0e", amp[j]);
            check(name, run(k0, k1, cn0, ORBITS, 97, NULL, NULL), TOL_L);
        }
    }
    assert_true(found >= 1);
}

/* A point on the separatrix through the saddle of (k0, k1), shifted in y by dy. */
static int sep_point(double k0, double k1, double dy, double c0[3], double *a_sad)
{
    double al[4];
    int n = equilibria(k0, k1, al);
    for (int i = 0; i < n; i++) {
        if (e2_at(k0, k1, al[i]) <= 0) continue;
        double ys = sin(al[i]), zs = cos(al[i]);
        double H = ys - k0 * zs - 0.5 * k1 * zs * zs;
        /* walk away from zs to the side where P > 0, up to the next root */
        for (int side = -1; side <= 1; side += 2) {
            double z = zs, zr = zs;
            for (int j = 1; j <= 20000; j++) {
                double zt = zs + side * 1e-4 * j;
                if (fabs(zt) > 1) break;
                double y = H + k0 * zt + 0.5 * k1 * zt * zt, P = 1 - zt * zt - y * y;
                if (P < 0) break;
                zr = zt;
            }
            if (fabs(zr - zs) < 1e-2) continue;
            z = 0.5 * (zs + zr);
            double y = H + k0 * z + 0.5 * k1 * z * z;
            c0[0] = sqrt(1 - z * z - y * y);
            c0[1] = y + dy;
            c0[2] = z;
            *a_sad = al[i];
            return 1;
        }
    }
    return 0;
}

static void test_separatrix(void **state)
{
    (void)state;
    const double k0 = 0.0, k1 = 3.0;
    double c0[3], as;
    uint32_t f;
    /* near: 1e-4 and 1e-5 off the separatrix level, both sides */
    const double dys[4] = {1e-4, -1e-4, 1e-5, -1e-5};
    for (int j = 0; j < 4; j++) {
        assert_true(sep_point(k0, k1, dys[j], c0, &as));
        char name[64];
        snprintf(name, sizeof name, "near separatrix, dH %+.0e", dys[j]);
        run_res r = run(k0, k1, c0, ORBITS, 97, &f, NULL);
        print_message("   flags %#x\n", f);
        /* near the separatrix the problem's own conditioning dominates: the
         * bar, or 10x eps times the sensitivity, whichever is larger */
        check(name, r, fmax(TOL_L, 10 * r.cond));
    }
    /* closer (1e-7): the problem's own conditioning takes over. Measured
     * against eps times the sensitivity to the anchor (from the module itself,
     * with a 1e-9 shift in y0): the error must stay within 50x that
     * (measured: 20x). */
#if LVEC_DOUBLE
    {
        assert_true(sep_point(k0, k1, 1e-7, c0, &as));
        run_res r = run(k0, k1, c0, ORBITS, 97, &f, NULL);
        a1sol s1, s2;
        lvec_real a[3], b[3];
        double c1[3] = {c0[0], c0[1], c0[2]}, c2[3] = {c0[0], c0[1] + 1e-9, c0[2]}, sens = 0;
        unit(c1);
        unit(c2);
        assert_int_equal(a1_setup(0, 3, (lvec_real[3]){c1[0], c1[1], c1[2]}, &s1), LVEC_OK);
        assert_int_equal(a1_setup(0, 3, (lvec_real[3]){c2[0], c2[1], c2[2]}, &s2), LVEC_OK);
        for (int i = 0; i <= ORBITS * 8; i++) {
            lvec_a1_eval(&s1.b, i / 8, 0.785 * (i % 8), a);
            lvec_a1_eval(&s2.b, i / 8, 0.785 * (i % 8), b);
            for (int j = 0; j < 3; j++) sens = fmax(sens, fabs(a[j] - b[j]) / 1e-9);
        }
        print_message("near separatrix, dH +1e-07: |dl| %.2e, m1 %.1e, eps x sensitivity %.1e\n",
                      r.err, r.m1, sens * 2.2e-16);
        assert_true(r.err <= 50 * sens * 2.2e-16 + TOL_L);
    }
#endif
    /* on it: solved (in both precisions), flagged, finite, and it follows the
     * truth for one orbit. (binary32 used to refuse it: its rounding of this
     * anchor lands just outside the separatrix, where the discriminant of Q
     * came out with the wrong sign; lvec_a1_param now takes dl > 0 with
     * Qt < 0 as that rounding.) */
    assert_true(sep_point(k0, k1, 0.0, c0, &as));
    a1sol sol;
    lvec_real c0r[3] = {(lvec_real)c0[0], (lvec_real)c0[1], (lvec_real)c0[2]}, c[3];
    assert_int_equal(a1_setup((lvec_real)k0, (lvec_real)k1, c0r, &sol), LVEC_OK);
    print_message("on separatrix: flags %#x, m1 %.2e, period %.1f rad\n", sol.p.flags,
                  (double)sol.p.m1, (double)lvec_a1_period(&sol.p));
    assert_true(sol.p.flags & LVEC_A1_F_NEAR_SEP);
    run_res r = run(k0, k1, c0, 1, 16, NULL, NULL);
    print_message("on separatrix, 1 orbit: |dl| %.2e\n", r.err);
    assert_true(r.err <= (LVEC_DOUBLE ? 1e-6 : 1e-3));
    for (int j = 0; j < 1000; j += 7) {
        lvec_a1_eval(&sol.b, j, LVEC_R(0.5), c);
        for (int i = 0; i < 3; i++) assert_true(isfinite((double)c[i]));
    }
}

/* Anchors across the separatrix level, y0 shifted by dy in [-2e-5, 2e-5]
 * (step 1e-8): each is planned, in both precisions, with finite unit l over
 * an orbit. (binary32 used to refuse 64 of them, all within 1.27e-6 on the
 * outer side, with LVEC_E_RANGE: the rounding that test_separatrix names.) */
static void test_sep_band(void **state)
{
    (void)state;
    double c0[3], as;
    int refused = 0;
    assert_true(sep_point(0.0, 3.0, 0.0, c0, &as));
    for (int k = -2000; k <= 2000; k++) {
        const double dy = 1e-8 * k;
        double cd[3] = {c0[0], c0[1] + dy, c0[2]};
        unit(cd);
        const lvec_real cr[3] = {(lvec_real)cd[0], (lvec_real)cd[1], (lvec_real)cd[2]};
        a1sol sol;
        if (a1_setup(LVEC_R(0.0), LVEC_R(3.0), cr, &sol) != LVEC_OK) {
            refused++;
            continue;
        }
        for (int j = 0; j < 8; j++) {
            lvec_real c[3];
            lvec_a1_eval(&sol.b, j, LVEC_R(0.785) * (lvec_real)j, c);
            check_unit(c);
        }
    }
    print_message("separatrix band: %d of 4001 anchors refused\n", refused);
    assert_int_equal(refused, 0);
}

/* Rigid rotation about Omega = (0, -1, k0) by |Omega| nu (Rodrigues, libm). */
static void rigid(double k0, const double c0[3], double nu, double out[3])
{
    double w = sqrt(1 + k0 * k0), u[3] = {0, -1 / w, k0 / w};
    double ca = cos(w * nu), sa = sin(w * nu);
    double ud = u[0] * c0[0] + u[1] * c0[1] + u[2] * c0[2];
    double ux[3] = {u[1] * c0[2] - u[2] * c0[1], u[2] * c0[0] - u[0] * c0[2],
                    u[0] * c0[1] - u[1] * c0[0]};
    for (int i = 0; i < 3; i++) out[i] = c0[i] * ca + ux[i] * sa + u[i] * ud * (1 - ca);
}

static void test_rigid_limit(void **state)
{
    (void)state;
    const double k0 = 0.45;
    double c0[3] = {0.3, 0.4, 0.5};
    unit(c0);
    lvec_real c0r[3] = {(lvec_real)c0[0], (lvec_real)c0[1], (lvec_real)c0[2]};
    const double k1s[4] = {0.0, 1e-13, -1e-13, 1e-7};
    for (int j = 0; j < 4; j++) {
        a1sol sol;
        lvec_real c[3];
        assert_int_equal(a1_setup((lvec_real)k0, (lvec_real)k1s[j], c0r, &sol), LVEC_OK);
        /* k1 = 0: P is quadratic, two roots; the period is that of the rotation, 2 pi/|Omega| */
        assert_true((sol.p.flags & (LVEC_A1_F_ROOTS4 | LVEC_A1_F_FIXED)) == 0u);
        if (k1s[j] == 0.0) {
            const double P = (double)lvec_a1_period(&sol.p), Pr = 2 * PI_D / sqrt(1 + k0 * k0);
            print_message("k1 = 0: period %.17g rad, 2 pi/|Omega| %.17g (rel %.1e)\n", P, Pr,
                          fabs(P - Pr) / Pr);
            assert_true(fabs(P - Pr) <= TOL_PER * Pr);
        }
        double emax = 0;
        for (int i = 0; i <= 1000; i++) {
            int32_t dN = (int32_t)(i / 10);
            double fr = 0.6283 * (i % 10), ref[3];
            rigid(k0, c0, 2 * PI_D * dN + fr, ref);
            lvec_a1_eval(&sol.b, dN, (lvec_real)fr, c);
            emax = fmax(emax, dist3(ref, c));
        }
        /* the a1 term itself moves l by ~ |k1| nu: allow that on top of rounding */
        double tol = (LVEC_DOUBLE ? 2e-13 : 3e-5) + 4 * fabs(k1s[j]) * 2 * PI_D * 100.0;
        print_message("k1 = %+.0e vs rigid rotation, 100 orbits: %.2e (tol %.1e)\n", k1s[j],
                      emax, tol);
        assert_true(emax <= tol);
    }
    /* and against the truth with k1 tiny */
    check("k1 = 1e-13 vs truth", run(k0, 1e-13, c0, ORBITS, 97, NULL, NULL), TOL_L);
}

/* The same Delta nu split differently over dN (|dnu_frac| < 2 pi either way)
 * gives the same l; far horizons stay finite; lvec_a1_period brings l back. */
static void test_horizon(void **state)
{
    (void)state;
    a1sol sol;
    lvec_real c0[3] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.8)}, a[3], b[3];
    assert_int_equal(a1_setup(LVEC_R(0.3), LVEC_R(-0.8), c0, &sol), LVEC_OK);
    double emax = 0;
    const int32_t dNs[5] = {1, 1000, 1000000, 2000000000, -2000000000};
    for (int j = 0; j < 5; j++) {
        const int sg = (dNs[j] > 0) ? 1 : -1;
        /* 2 pi dN - 3 sg = 2 pi (dN - sg) + (2 pi - 3) sg */
        lvec_a1_eval(&sol.b, dNs[j], (lvec_real)(-3.0 * sg), a);
        lvec_a1_eval(&sol.b, dNs[j] - sg, (lvec_real)((2 * PI_D - 3.0) * sg), b);
        double d = 0;
        for (int i = 0; i < 3; i++) {
            assert_true(isfinite((double)a[i]));
            d = fmax(d, fabs((double)a[i] - (double)b[i]));
        }
        emax = fmax(emax, d);
    }
    print_message("horizon: split dN vs dN -/+ 1: %.2e\n", emax);
    assert_true(emax <= (LVEC_DOUBLE ? 1e-14 : 4e-6));
    /* one full period of l, in nu, brings l back: nu = 0.1 and 0.1 + P split
     * into whole orbits and the rest */
    const double P = (double)lvec_a1_period(&sol.p);
    assert_true(P > 0.0);
    const double nu2 = 0.1 + P;
    const int32_t n2 = (int32_t)floor(nu2 / (2 * PI_D));
    lvec_a1_eval(&sol.b, 0, LVEC_R(0.1), a);
    lvec_a1_eval(&sol.b, n2, (lvec_real)(nu2 - 2 * PI_D * n2), b);
    double d = 0;
    for (int i = 0; i < 3; i++) d = fmax(d, fabs((double)a[i] - (double)b[i]));
    print_message("period %.15g rad: l(nu + P) - l(nu) %.2e\n", P, d);
    assert_true(d <= (LVEC_DOUBLE ? 1e-14 : 2e-6));
}

/* The ends of what the caller passes (|k0|, |k1| = 1e3, c0 on the poles, far
 * dN): a plan, and finite unit l. */
static void test_extremes(void **state)
{
    (void)state;
    a1sol sol;
    const lvec_real good[3] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.8)};
    lvec_real c[3];
    const lvec_real ks[4][2] = {{1e3, -1e3}, {-1e3, 1e3}, {1e3, 1e3}, {0, -1e3}};
    for (int j = 0; j < 4; j++) {
        assert_int_equal(a1_setup(ks[j][0], ks[j][1], good, &sol), LVEC_OK);
        lvec_a1_eval(&sol.b, 123456, LVEC_R(1.0), c);
        check_unit(c);
        lvec_a1_eval(&sol.b, -2000000000, LVEC_R(-6.28), c);
        check_unit(c);
    }
    /* poles: l = +-e_r and l = +-n */
    const lvec_real poles[4][3] = {{0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {0, -1, 0}};
    for (int j = 0; j < 4; j++) {
        assert_int_equal(a1_setup(LVEC_R(0.3), LVEC_R(1.1), poles[j], &sol), LVEC_OK);
        for (int k = 0; k < 50; k++) {
            lvec_a1_eval(&sol.b, k, LVEC_R(0.3) * (lvec_real)(k % 20), c);
            check_unit(c);
        }
    }
}

/* A sweep of random anchors and k: no failure, unit output, short-horizon truth. */
static void test_sweep(void **state)
{
    (void)state;
    uint32_t s = 12345u;
    double emax = 0;
    for (int n = 0; n < 60; n++) {
        double v[5];
        for (int i = 0; i < 5; i++) {
            s = s * 1664525u + 1013904223u;
            v[i] = (double)s / 4294967296.0 * 2 - 1;
        }
        double c0[3] = {v[0], v[1], v[2]};
        run_res r = run(2 * v[3], 4 * v[4], c0, 2, 64, NULL, NULL);
        emax = fmax(emax, r.err);
        assert_true(r.dnorm <= TOL_NORM);
    }
    print_message("sweep, 60 random (k0, k1, l0), 2 orbits: |dl| %.2e\n", emax);
    assert_true(emax <= (LVEC_DOUBLE ? 1e-10 : 1e-4));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_roots),    cmocka_unit_test(test_four_roots),
        cmocka_unit_test(test_pure_a1),      cmocka_unit_test(test_equilibrium),
        cmocka_unit_test(test_separatrix),   cmocka_unit_test(test_sep_band),
        cmocka_unit_test(test_rigid_limit),  cmocka_unit_test(test_horizon),
        cmocka_unit_test(test_extremes),     cmocka_unit_test(test_sweep),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
