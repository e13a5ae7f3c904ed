/*
 * gen_vectors.c - host generator of the target test vectors.
 *
 * Usage: gen_vectors OUT.h
 * Builds a sequence of operations on the flight API (tv.h): both init
 * paths over several bodies (general triaxial in every axis order,
 * axisymmetric, sphere, pure spin, near the separatrix down to
 * 1 - m = 1e-6, the a1 solution) and orbits (e = 0 ... 0.99, with and
 * without the integer period), predictions with and without the angles at
 * many times (up to 30-year mission times, before the epoch too),
 * sun-vector predictions over the full circle, sun checks with and without
 * a mismatch, re-anchoring by epoch and by a new L, the telemetry,
 * checkpoints (their bytes' CRC) and restores, bad inputs of every class and
 * corrupted states and checkpoints (each expecting its status and the
 * objects left unchanged), and the port's double sqrt. Each operation runs here on the
 * host's double build (expected values of the target's double builds, to
 * the bit) and on the host's float build (expected statuses and integers
 * of the target's float builds, and the float results for reference), and
 * everything is written as a C header with exact hex floats.
 *
 * On stderr: the largest float-vs-double deviation per result class, the
 * measurement behind the tolerances in target_test.c.
 * TV_VERBOSE=1: every float-vs-double deviation above 1e-5; TV_LIST=1:
 * every operation with its float and double status.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tv.h"

#define MAX_OPS 4000
#define MAX_CFG 64
#define AU 1.495978707e11
#define MU_SUN 1.32712440018e20
#define YEAR_MS (365.25 * 86400e3)

static tv_cfg cfgs[MAX_CFG];
static unsigned ncfg;
static tv_in ins[MAX_OPS];
static tv_res x64[MAX_OPS], x32[MAX_OPS];
static unsigned nops;
static double period_ms_cur = 1.0; /* orbital period of the current state's orbit [ms] */
static int64_t t0_cur;

static uint64_t rng = 0x9E3779B97F4A7C15u;
static double urand(void) /* [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}
static double fr(double x) { return (double)(float)x; } /* float-representable */

/* What decides the float-vs-double category: the double state and its orbit
 * (ck: the same at the last checkpoint, what a restore brings back). */
typedef struct {
    double e, kappa0, k2;
    int32_t rev0;
    int with_period, valid;
} tv_case;
static tv_case cur, ck;
/* restores that gave back the checkpointed state's bytes, of those that succeeded */
static unsigned nrestore, nrestore_same;
static uint32_t crc_state[2], crc_ck[2]; /* [f32, f64] */

static uint8_t category(const tv_res *r)
{
    int32_t drev = r->rev - cur.rev0;
    if (!cur.valid || cur.k2 > 0.99) {
        return TV_CAT_NONE;
    }
    if (cur.e > 0.6 || fabs(cur.kappa0) > 1.0 || (!cur.with_period && (drev > 2 || drev < -2))) {
        return TV_CAT_STRESSED;
    }
    return TV_CAT_NOMINAL;
}

static unsigned emit(const tv_in *in)
{
    tv_res *a = &x32[nops], *b = &x64[nops];
    if (nops >= MAX_OPS) {
        fprintf(stderr, "gen_vectors: too many operations\n");
        exit(1);
    }
    ins[nops] = *in;
    tv_exec_f64(in, cfgs, b);
    tv_exec_f32(in, cfgs, a);
    if ((tv_state_op(in->op) || in->op == TV_CHECKPOINT) && (a->status == 0) != (b->status == 0)) {
        /* the two builds would go on from different states */
        fprintf(stderr, "gen_vectors: op %u: float status %d, double %d: change the case\n",
                nops, a->status, b->status);
        exit(1);
    }
    if (in->op == TV_CHECKPOINT && b->status == 0) {
        ck = cur;
        crc_ck[0] = crc_state[0];
        crc_ck[1] = crc_state[1];
    }
    if (in->op == TV_RESTORE && b->status == 0) {
        cur = ck;
        nrestore++;
        nrestore_same += (a->crc == crc_ck[0]) && (b->crc == crc_ck[1]);
    }
    if (tv_state_op(in->op) && b->status == 0) {
        if (in->op == TV_INIT_OMEGA || in->op == TV_INIT_LT) {
            cur.e = cfgs[in->cfg].e;
            cur.with_period = cfgs[in->cfg].period_ns != 0u;
        }
        cur.kappa0 = b->r[TV_D_KAPPA0];
        cur.k2 = b->r[TV_D_K2];
        cur.rev0 = b->rev;
        cur.valid = 1;
        crc_state[0] = a->crc;
        crc_state[1] = b->crc;
    }
    if (in->op == TV_FORGET) {
        cur.valid = 0;
    }
    ins[nops].cat = category(b);
    return nops++;
}

static unsigned add_cfg(double Ix, double Iy, double Iz, double a0, double p, double e,
                        int with_period, int64_t t_peri)
{
    tv_cfg *c = &cfgs[ncfg];
    double n;
    memset(c, 0, sizeof *c);
    c->inertia_B[0] = fr(Ix);
    c->inertia_B[1] = fr(Iy);
    c->inertia_B[2] = fr(Iz);
    c->a0 = fr(a0);
    c->r0 = fr(AU);
    c->mu = fr(MU_SUN);
    c->p = fr(p);
    c->e = fr(e);
    c->sep_tol = fr(1e-3);
    c->sun_nu_tol = fr(0.01);
    c->sun_unit_tol = fr(1e-3);
    c->quat_unit_tol = fr(1e-3);
    c->t_peri = t_peri;
    n = sqrt(c->mu / c->p) / c->p * pow((1.0 - c->e) * (1.0 + c->e), 1.5); /* [rad/s] */
    c->period_ns = with_period ? (uint64_t)llround(2.0 * M_PI / n * 1e9) : 0u;
    period_ms_cur = 2.0 * M_PI / n * 1e3;
    return ncfg++;
}

static unsigned op_init_omega(unsigned cfg, const double w[3], const double q[4], int64_t t0,
                              unsigned nulls)
{
    tv_in in = {TV_INIT_OMEGA, (uint8_t)nulls, (uint8_t)cfg, 0, 0, t0, {0}};
    double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 3; i++) {
        in.v[i] = fr(w[i]);
    }
    for (int i = 0; i < 4; i++) {
        in.v[3 + i] = fr(q[i] / qn);
    }
    t0_cur = t0;
    return emit(&in);
}

static unsigned op_init_lt(unsigned cfg, const double L[3], double T, double cos_lk, int64_t t0,
                           unsigned nulls)
{
    tv_in in = {TV_INIT_LT, (uint8_t)nulls, (uint8_t)cfg, 0, 0, t0,
                {fr(L[0]), fr(L[1]), fr(L[2]), fr(T), fr(cos_lk), 0, 0}};
    t0_cur = t0;
    return emit(&in);
}

static unsigned op_t(unsigned op, int64_t t, unsigned nulls)
{
    tv_in in = {(uint8_t)op, (uint8_t)nulls, 0, 0, 0, t, {0}};
    return emit(&in);
}

static unsigned op_v(unsigned op, const double v[3], int32_t rev, int64_t t, unsigned nulls)
{
    tv_in in = {(uint8_t)op, (uint8_t)nulls, 0, 0, rev, t, {v[0], v[1], v[2], 0, 0, 0, 0}};
    return emit(&in);
}

/* Checkpoint into a buffer of len bytes (0: the full size). */
static unsigned op_ckpt(int32_t len, unsigned nulls)
{
    tv_in in = {TV_CHECKPOINT, (uint8_t)nulls, 0, 0, len, 0, {0}};
    return emit(&in);
}

/* Restore the last checkpoint with byte `byte` xor mask (CRC recomputed if
 * recrc), len bytes of it (0: all). */
static unsigned op_restore(double byte, unsigned mask, int recrc, int32_t len, unsigned nulls)
{
    tv_in in = {TV_RESTORE, (uint8_t)nulls, 0, 0, len, 0, {byte, (double)mask, recrc, 0, 0, 0, 0}};
    return emit(&in);
}

/* xor byte `byte` of the current state (< 0: from the end) with mask. */
static unsigned op_flip(double byte, unsigned mask)
{
    tv_in in = {TV_FLIP, 0, 0, 0, 0, 0, {byte, (double)mask, 0, 0, 0, 0, 0}};
    return emit(&in);
}

/* Sun vector (spacecraft -> Sun) at true anomaly nu, tilted by y out of the plane. */
static void sun_at(double nu, double y, double s[3])
{
    double a = -sin(nu), c = -cos(nu), n = sqrt(a * a + y * y + c * c);
    s[0] = fr(a / n);
    s[1] = fr(y / n);
    s[2] = fr(c / n);
}

/* nu_frac and rev of the double build at t (not recorded). */
static double nu_at(int64_t t, int32_t *rev)
{
    tv_in in = {TV_PREDICT, 0, 0, 0, 0, t, {0}};
    tv_res r;
    tv_exec_f64(&in, cfgs, &r);
    *rev = r.rev;
    return r.status == 0 ? r.r[TV_O_NUFRAC] : 0.0;
}

static int64_t off(double frac_period) { return t0_cur + (int64_t)llround(frac_period * period_ms_cur); }

/* Predictions, sun predictions and sun checks on the current state. */
static void exercise(int full)
{
    static const double fp[] = {0.0, 0.1, 0.25, 0.5, 0.77, 1.0, 3.3, 10.1, -0.4, -1.7};
    static const int64_t dt[] = {1000, 3600000, 86400000};
    int32_t rev;
    op_t(TV_DIAG, 0, 0);
    for (unsigned i = 0; i < sizeof fp / sizeof fp[0]; i++) {
        op_t(TV_PREDICT, off(fp[i]), 0);
        op_t(TV_PREDICT_ANGLES, off(fp[i]), 0);
    }
    for (unsigned i = 0; i < 3; i++) {
        op_t(TV_PREDICT_ANGLES, t0_cur + dt[i], 0);
    }
    /* 30-year mission times */
    op_t(TV_PREDICT, (int64_t)(30.0 * YEAR_MS), 0);
    op_t(TV_PREDICT_ANGLES, (int64_t)(30.0 * YEAR_MS) + 12345, 0);
    for (int i = 0; i < (full ? 6 : 2); i++) {
        op_t((i % 2) ? TV_PREDICT : TV_PREDICT_ANGLES, off(-2.0 + 40.0 * urand()), 0);
    }
    for (int i = 0; i < (full ? 8 : 3); i++) {
        double s[3], nu = -M_PI + 2.0 * M_PI * (i + urand()) / (full ? 8 : 3);
        sun_at(nu, 0.02 * sin(3.0 * nu), s);
        op_v(TV_PREDICT_SUN, s, (int32_t)(urand() * 34.0) - 3, 0, 0);
    }
    for (int i = 0; i < (full ? 4 : 2); i++) {
        static const double dnu[] = {0.0, 0.003, -0.02, 0.3};
        double s[3];
        int64_t t = off(10.0 * urand());
        double nu = nu_at(t, &rev);
        sun_at(nu + dnu[i], 0.0, s);
        op_v(TV_SUN_CHECK, s, 0, t, 0);
    }
}

static void random_quat(double q[4])
{
    double n = 0.0;
    for (int i = 0; i < 4; i++) {
        q[i] = 2.0 * urand() - 1.0;
        n += q[i] * q[i];
    }
    n = sqrt(n);
    for (int i = 0; i < 4; i++) {
        q[i] /= n;
    }
}

/* D for elliptic parameter m, circulation about I3 (D > I2) or I1 (D < I2). */
static double d_for_m(double I1, double I2, double I3, double m, int about3)
{
    if (about3) {
        return ((I2 - I1) * I3 + m * (I3 - I2) * I1) / (m * (I3 - I2) + (I2 - I1));
    }
    return ((I3 - I2) * I1 + m * (I2 - I1) * I3) / (m * (I2 - I1) + (I3 - I2));
}

static void good_cases(void)
{
    static const double bodies[][3] = {
        {2000, 1500, 1000}, {1000, 1500, 2000}, {1500, 2000, 1000}, {1000, 600, 1500},
        {1000, 1000, 600},  {600, 1000, 1000},  {800, 800, 800},
    };
    static const double orbits[][3] = { /* p [m], e, with period */
        {1.4915e11, 0.0167, 0}, {1.4915e11, 0.0167, 1}, {1.0e11, 0.0, 1}, {1.0e11, 0.5, 1},
        {5.0e10, 0.9, 0},       {1.0e9, 0.99, 1},      {2.0e11, 0.3, 0},
    };
    unsigned nb = sizeof bodies / sizeof bodies[0], no = sizeof orbits / sizeof orbits[0];
    for (unsigned k = 0; k < 10; k++) {
        const double *I = bodies[k % nb], *o = orbits[k % no];
        double a0 = (k % 3 == 0) ? 2.3e-5 : (k % 3 == 1) ? 4e-4 : 3e-3;
        unsigned c = add_cfg(I[0], I[1], I[2], a0, o[0], o[1], (int)o[2],
                             (int64_t)(-3.3e9 + 1e9 * k));
        double q[4], w[3];
        random_quat(q);
        for (int i = 0; i < 3; i++) {
            w[i] = 0.05 + 0.3 * urand();
        }
        w[k % 3] += 0.6; /* mostly about one axis */
        op_init_omega(c, w, q, (int64_t)1e10 + (int64_t)k * 777777, 0);
        op_ckpt(0, 0);
        if (k % 3 == 1) { /* the predictions below from the restored state */
            op_restore(0, 0, 0, 0, 0);
        }
        exercise(1);
        if (k % 2 == 0) { /* re-anchoring, then predictions from the new anchor */
            double L[3];
            int32_t rev;
            op_t(TV_REANCHOR_EPOCH, off(2.5), 0);
            t0_cur = off(2.5);
            op_t(TV_PREDICT, off(0.3), 0);
            op_t(TV_PREDICT, off(7.0), 0);
            (void)nu_at(off(5.0), &rev);
            L[0] = 300.0 + 100.0 * urand();
            L[1] = -200.0 + 50.0 * urand();
            L[2] = 700.0 + 100.0 * urand();
            op_v(TV_REANCHOR_L, L, 0, off(5.0), 0);
            t0_cur = off(5.0);
            op_t(TV_PREDICT, off(0.6), 0);
            op_t(TV_PREDICT_ANGLES, off(-1.2), 0);
            /* a checkpoint of a re-anchored state, restored */
            op_ckpt(0, 0);
            op_t(TV_FORGET, 0, 0);
            op_restore(0, 0, 0, 0, 0);
            op_t(TV_PREDICT_ANGLES, off(3.4), 0);
        }
    }
    /* the a1 (cos eps) solution: a1 = 2 a0, -a0 and 0.5 a0 on three bodies and orbits */
    {
        static const double a1r[3] = {2.0, -1.0, 0.5};
        for (unsigned k = 0; k < 3; k++) {
            const double *I = bodies[k], *o = orbits[2 * k];
            double a0 = (k == 0) ? 2.3e-5 : 4e-4;
            unsigned c = add_cfg(I[0], I[1], I[2], a0, o[0], o[1], (int)o[2], (int64_t)(1e9 * k));
            double q[4], w[3];
            cfgs[c].a1 = fr(a1r[k] * a0);
            random_quat(q);
            for (int i = 0; i < 3; i++) {
                w[i] = 0.05 + 0.3 * urand();
            }
            w[(k + 2) % 3] += 0.6;
            op_init_omega(c, w, q, (int64_t)2e10 + (int64_t)k * 999, 0);
            op_ckpt(0, 0);
            op_restore(0, 0, 0, 0, 0);
            exercise(k == 0);
            op_t(TV_REANCHOR_EPOCH, off(1.5), 0);
            t0_cur = off(1.5);
            op_t(TV_PREDICT_ANGLES, off(0.4), 0);
        }
    }
    /* pure spin about z and about x (no nutation) */
    {
        unsigned c = add_cfg(2000, 1500, 1000, 4e-4, 1.4915e11, 0.0167, 1, 0);
        double w[3] = {0, 0, 0.7}, q[4];
        random_quat(q);
        op_init_omega(c, w, q, 5000, 0);
        exercise(0);
        w[0] = 0.4;
        w[2] = 0.0;
        op_init_omega(c, w, q, 5000, 0);
        exercise(0);
    }
    /* init from L and T: regimes, near the separatrix down to 1 - m = 1e-6, e up to 0.99 */
    {
        static const double ms[] = {1e-4, 0.3, 0.9, 1.0 - 1e-3, 1.0 - 1e-6};
        static const double es[] = {0.0167, 0.5, 0.9, 0.99, 0.2};
        for (unsigned k = 0; k < 10; k++) {
            double I1 = 1000, I2 = 1500, I3 = 2000;
            int about3 = (int)(k % 2);
            double m = ms[k % 5], e = es[(k / 2) % 5];
            double p = (e > 0.95) ? 1e9 : 1.2e11;
            unsigned c = (k % 4 < 2) ? add_cfg(I3, I2, I1, 1e-3, p, e, (int)(k % 3 != 0), 0)
                                     : add_cfg(I1, I3, I2, 1e-3, p, e, (int)(k % 3 != 0), 0);
            double D = d_for_m(I1, I2, I3, m, about3);
            double Lm = 800.0 + 400.0 * urand(), L[3], th = 2 * M_PI * urand(), ph = acos(2 * urand() - 1);
            L[0] = Lm * sin(ph) * cos(th);
            L[1] = Lm * sin(ph) * sin(th);
            L[2] = Lm * cos(ph);
            op_init_lt(c, L, Lm * Lm / (2.0 * D), (k % 3 == 0) ? -0.6 : 0.8, (int64_t)2e9 + k, 0);
            exercise(k < 4);
        }
    }
}

static void bad_cases(void)
{
    static const double w[3] = {0.1, 0.2, 0.6}, q[4] = {0.5, 0.5, 0.5, 0.5};
    double wb[3], L[3] = {300, 400, 500}, s[3];
    unsigned good = add_cfg(2000, 1500, 1000, 4e-4, 1.4915e11, 0.0167, 1, 0);
    tv_cfg base = cfgs[good];
    op_init_omega(good, w, q, 1000, 0);
    /* configuration classes */
    {
        tv_cfg bad[20];
        unsigned nb = 0;
        for (unsigned i = 0; i < 20; i++) {
            bad[i] = base;
        }
        bad[nb++].inertia_B[1] = 0.0;
        bad[nb++].inertia_B[2] = -5.0;
        bad[nb].inertia_B[0] = 3000; bad[nb].inertia_B[1] = 1000; bad[nb++].inertia_B[2] = 1000;
        bad[nb++].e = -0.1;
        bad[nb++].e = 1.0;
        bad[nb++].p = 0.0;
        bad[nb++].mu = -1.0;
        bad[nb++].r0 = 0.0;
        bad[nb++].a1 = 1e-6;
        bad[nb++].sep_tol = -1.0;
        bad[nb++].sun_unit_tol = 0.6;
        bad[nb++].a0 = 1.0 / 0.0;
        bad[nb++].inertia_B[0] = 0.0 / 0.0;
        bad[nb++].period_ns = base.period_ns + base.period_ns / 50u; /* 2 % off */
        bad[nb++].period_ns = 1000u;
        bad[nb++].a0 = 1e3; /* kappa0 out of range */
        for (unsigned i = 0; i < nb; i++) {
            cfgs[ncfg] = bad[i];
            op_init_omega(ncfg++, w, q, 1000, 0);
        }
    }
    /* init inputs */
    for (unsigned k = 0; k < 4; k++) {
        op_init_omega(good, w, q, 1000, 1u << k); /* each pointer NULL */
    }
    memcpy(wb, w, sizeof wb);
    wb[1] = 0.0 / 0.0;
    op_init_omega(good, wb, q, 1000, 0);
    wb[0] = wb[1] = wb[2] = 0.0;
    op_init_omega(good, wb, q, 1000, 0); /* L = 0 */
    { /* |q| = 1.05 (op_init_omega normalises, so set it directly) */
        tv_in in = {TV_INIT_OMEGA, 0, (uint8_t)good, 0, 0, 1000, {w[0], w[1], w[2], 0.6, 0.5, 0.5, 0.5}};
        emit(&in);
        in.v[4] = 1.0 / 0.0;
        emit(&in);
    }
    for (unsigned k = 0; k < 3; k++) {
        op_init_lt(good, L, 100.0, 0.5, 0, 1u << k);
    }
    op_init_lt(good, L, 0.0, 0.5, 0, 0);      /* T = 0 */
    op_init_lt(good, L, 1000.0, 0.5, 0, 0);   /* T above L^2 / (2 Imin) = 125 */
    op_init_lt(good, L, 10.0, 0.5, 0, 0);     /* T below L^2 / (2 Imax) = 62.5 */
    op_init_lt(good, L, 100.0, 1.5, 0, 0);    /* cos_lk > 1 */
    op_init_lt(good, L, 100.0, 0.0 / 0.0, 0, 0);
    {
        double Lz[3] = {0, 0, 0}, Li[3] = {1.0 / 0.0, 0, 0};
        op_init_lt(good, Lz, 100.0, 0.5, 0, 0);
        op_init_lt(good, Li, 100.0, 0.5, 0, 0);
    }
    op_init_omega(good, w, q, INT64_MIN, 0); /* t0 - t_peri fine, but far: time check */
    /* a good state, then bad calls on it */
    op_init_omega(good, w, q, 1000, 0);
    op_t(TV_PREDICT, 1000, 1u);
    op_t(TV_PREDICT, 1000, 2u);
    op_t(TV_PREDICT, INT64_MIN, 0);
    op_t(TV_PREDICT, INT64_MAX, 0);
    op_t(TV_PREDICT, (int64_t)(2.0e6 * period_ms_cur), 0); /* > 1e6 revolutions from the anchor */
    sun_at(0.7, 0.0, s);
    for (unsigned k = 0; k < 3; k++) {
        op_v(TV_PREDICT_SUN, s, 0, 0, 1u << k);
        op_v(TV_SUN_CHECK, s, 0, 1000, 1u << k);
    }
    op_v(TV_PREDICT_SUN, s, 2000000, 0, 0); /* rev too far */
    op_v(TV_SUN_CHECK, s, 0, INT64_MIN, 0);
    {
        double z[3] = {0, 0, 0}, big[3] = {s[0] * 1.01, s[1] * 1.01, s[2] * 1.01};
        double out[3] = {0.3, -0.9, 0.3}, nan3[3] = {0.0 / 0.0, 0, -1};
        double nn = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        for (int i = 0; i < 3; i++) {
            out[i] = fr(out[i] / nn);
        }
        op_v(TV_PREDICT_SUN, z, 0, 0, 0);
        op_v(TV_PREDICT_SUN, big, 0, 0, 0);
        op_v(TV_PREDICT_SUN, out, 0, 0, 0); /* 64 degrees out of the plane */
        op_v(TV_PREDICT_SUN, nan3, 0, 0, 0);
        op_v(TV_SUN_CHECK, big, 0, 1000, 0);
        op_v(TV_SUN_CHECK, nan3, 0, 1000, 0);
    }
    op_t(TV_REANCHOR_EPOCH, INT64_MAX, 0);
    op_t(TV_REANCHOR_EPOCH, 1000, 1u);
    {
        double Lz[3] = {0, 0, 0}, Ln[3] = {0.0 / 0.0, 1, 1};
        op_v(TV_REANCHOR_L, Lz, 0, 1000, 0);
        op_v(TV_REANCHOR_L, Ln, 0, 1000, 0);
        op_v(TV_REANCHOR_L, L, 0, 1000, 1u);
        op_v(TV_REANCHOR_L, L, 0, 1000, 2u);
        op_v(TV_REANCHOR_L, L, 0, INT64_MIN, 0);
    }
    for (unsigned k = 0; k < 3; k++) {
        op_t(TV_PREDICT_ANGLES, 1000, 1u << k);
    }
    op_t(TV_PREDICT_ANGLES, INT64_MAX, 0);
    op_t(TV_DIAG, 0, 1u);
    op_t(TV_DIAG, 0, 2u);
    op_t(TV_PREDICT, 5000, 0); /* the state still works */
    /* checkpoints refused: each pointer NULL, buffers too short */
    for (unsigned k = 0; k < 3; k++) {
        op_ckpt(0, 1u << k);
    }
    op_ckpt(16, 0);
    op_ckpt(100, 0); /* shorter than either precision's checkpoint */
    op_ckpt(0, 0);   /* the one the restores below edit */
    /* restores refused, the state unchanged */
    op_restore(0, 0, 0, 0, 1u);
    op_restore(0, 0, 0, 0, 2u);
    op_restore(0, 0, 0, 15, 0);         /* truncated below the header */
    op_restore(0, 0, 0, 100, 0);        /* truncated: shorter than its length field */
    op_restore(0, 0x01u, 0, 0, 0);      /* magic */
    op_restore(-1, 0x80u, 0, 0, 0);     /* the CRC */
    op_restore(40, 0x04u, 0, 0, 0);     /* a payload byte: CRC mismatch */
    op_restore(4, 0x01u, 1, 0, 0);      /* another layout version, CRC valid */
    op_restore(6, 0x60u, 1, 0, 0);      /* the other precision (32 <-> 64), CRC valid */
    op_restore(8, 0x04u, 1, 0, 0);      /* a length other than this build's, CRC valid */
    op_restore(27, 0x01u, 1, 0, 0);     /* period_ns off by 2^56 ns, CRC valid: refused contents */
    op_restore(0, 0x00u, 0, 0, 0);      /* unedited: restores */
    op_t(TV_PREDICT, 5000, 0);
    /* corrupted state: a bit of the core (every call refuses it), then of
     * the model block (predictions go on; telemetry, checkpoint, re-anchor refuse) */
    op_flip(20, 0x10u);
    op_t(TV_PREDICT, 5000, 0);
    op_t(TV_PREDICT_ANGLES, 5000, 0);
    op_v(TV_PREDICT_SUN, s, 0, 0, 0);
    op_v(TV_SUN_CHECK, s, 0, 1000, 0);
    op_t(TV_DIAG, 0, 0);
    op_ckpt(0, 0);
    op_t(TV_REANCHOR_EPOCH, 2000, 0);
    op_v(TV_REANCHOR_L, L, 0, 2000, 0);
    op_flip(20, 0x10u);
    op_t(TV_PREDICT, 5000, 0);
    op_flip(-4, 0x01u);
    op_t(TV_PREDICT, 5000, 0);
    op_t(TV_DIAG, 0, 0);
    op_ckpt(0, 0);
    op_t(TV_REANCHOR_EPOCH, 2000, 0);
    op_flip(-4, 0x01u);
    op_t(TV_DIAG, 0, 0);
    /* a state never initialised */
    op_t(TV_FORGET, 0, 0);
    op_t(TV_PREDICT, 1000, 0);
    op_t(TV_PREDICT_ANGLES, 1000, 0);
    op_v(TV_PREDICT_SUN, s, 0, 0, 0);
    op_v(TV_SUN_CHECK, s, 0, 1000, 0);
    op_t(TV_REANCHOR_EPOCH, 1000, 0);
    op_v(TV_REANCHOR_L, L, 0, 1000, 0);
    op_t(TV_DIAG, 0, 0);
    op_ckpt(0, 0);
    op_restore(0, 0, 0, 0, 0); /* a checkpoint restores into any storage */
    op_t(TV_PREDICT, 1000, 0);
    op_init_omega(good, w, q, 1000, 0);
    op_t(TV_PREDICT, 1000, 0);
}

static void sqrt_cases(void)
{
    static const double sp[] = {0.0, -0.0, 1.0, 2.0, 4.0, 0.25, 3.0, 1e-300, 1e300,
                                0x1p-1074, 0x1p-1073, 0x1.fffffffffffffp-1023, 0x1p-1022,
                                0x1.fffffffffffffp1023, 1.0 / 0.0, -1.0 / 0.0, -1.0, -0x1p-1074};
    tv_in in = {TV_SQRT, 0, 0, 0, 0, 0, {0}};
    for (unsigned i = 0; i < sizeof sp / sizeof sp[0]; i++) {
        in.v[0] = sp[i];
        emit(&in);
    }
    in.v[0] = 0.0 / 0.0;
    emit(&in);
    for (int i = 0; i < 120; i++) { /* random bit patterns, positive; every 4th subnormal */
        uint64_t u = rng;
        double x;
        (void)urand();
        u &= 0x7FFFFFFFFFFFFFFFu;
        if (i % 4 == 0) {
            u &= 0x000FFFFFFFFFFFFFu;
        }
        memcpy(&x, &u, sizeof x);
        in.v[0] = x;
        emit(&in);
    }
    for (int i = 0; i < 40; i++) { /* k^2 and its neighbours */
        double k = floor(urand() * 9.0e7) + 1.0, k2 = k * k;
        in.v[0] = k2;
        emit(&in);
        in.v[0] = nextafter(k2, 0.0);
        emit(&in);
        in.v[0] = nextafter(k2, 1e300);
        emit(&in);
    }
}

static void pd(FILE *f, double x)
{
    if (isnan(x)) {
        fputs("TV_NAN", f);
    } else if (isinf(x)) {
        fputs(x > 0 ? "TV_INF" : "-TV_INF", f);
    } else {
        fprintf(f, "%a", x);
    }
}

static const char *i64(int64_t v)
{
    static char buf[4][32];
    static unsigned k;
    k = (k + 1u) % 4u;
    if (v == INT64_MIN) {
        return "INT64_MIN";
    }
    snprintf(buf[k], sizeof buf[k], "INT64_C(%lld)", (long long)v);
    return buf[k];
}

static void put_res(FILE *f, const tv_res *r)
{
    fprintf(f, "  {%d, %d, %d, %uu, %uu, %uu, %s, 0x%08Xu, %uu, %uu, {", r->status, r->unchanged,
            r->rev, r->regime, r->flags, r->mismatch, i64(r->t0), r->crc, r->used, r->nr);
    for (unsigned k = 0; k < r->nr; k++) {
        pd(f, r->r[k]);
        fputs(k + 1 < r->nr ? ", " : "", f);
    }
    fputs(r->nr == 0 ? "0}},\n" : "}},\n", f);
}

int main(int argc, char **argv)
{
    static const char *const cls[] = {"unit (abs)", "angle (abs, mod 2pi)", "nu (abs)", "relative"};
    double worst[2][2][4] = {{{0}}}; /* [category][state?][class] */
    unsigned wop[2][2][4] = {{{0}}}, stdiff = 0, ok = 0, bad = 0;
    FILE *f;
    if (argc != 2) {
        fprintf(stderr, "usage: gen_vectors OUT.h\n");
        return 2;
    }
    good_cases();
    bad_cases();
    sqrt_cases();
    for (unsigned i = 0; i < nops; i++) {
        const tv_res *a = &x32[i], *b = &x64[i];
        unsigned op = ins[i].op;
        int st = tv_state_op(op);
        if (a->status != b->status) {
            stdiff++;
        }
        if (b->status == 0) {
            ok++;
        } else {
            bad++;
        }
        if (a->status != 0 || b->status != 0 || op == TV_SQRT || ins[i].cat == TV_CAT_NONE) {
            continue;
        }
        for (unsigned k = 0; k < b->nr; k++) {
            double d = tv_dev(op, k, a->r[k], b->r[k]);
            int c = tv_class(op, k);
            if (op == TV_PREDICT_ANGLES && (k == TV_O_SIGMA || k == TV_O_CHI)) {
                d *= sin(b->r[TV_O_RHO]); /* azimuth error as a displacement on the sphere */
            }
            if (c == TV_C_NONE) {
                continue; /* conditioning of the input, not of the arithmetic */
            }
            if (getenv("TV_VERBOSE") != NULL && d > 1e-5) {
                fprintf(stderr, "op %u type %u cfg %u slot %u: f32 %a f64 %a dev %.3g\n", i, op,
                        ins[i].cfg, k, a->r[k], b->r[k], d);
            }
            if (d > worst[ins[i].cat][st][c]) {
                worst[ins[i].cat][st][c] = d;
                wop[ins[i].cat][st][c] = i;
            }
        }
    }
    fprintf(stderr, "gen_vectors: %u operations (%u OK, %u errors), %u configurations; "
                    "float/double status differs in %u; %u of %u restores gave back the "
                    "checkpointed state's bytes\n", nops, ok, bad, ncfg, stdiff, nrestore_same, nrestore);
    if (getenv("TV_LIST") != NULL) { /* every operation and its statuses */
        for (unsigned i = 0; i < nops; i++) {
            fprintf(stderr, "op %4u type %2u nulls %u rev %d v0 %g: float %d, double %d\n", i,
                    ins[i].op, ins[i].nulls, ins[i].rev, ins[i].v[0], x32[i].status, x64[i].status);
        }
    }
    for (unsigned i = 0; i < nops; i++) { /* the contract on the host builds themselves */
        if (x32[i].unchanged != 1 || x64[i].unchanged != 1 || x32[i].status < 0 || x64[i].status < 0) {
            fprintf(stderr, "gen_vectors: op %u (type %u): status %d/%d, objects %s on the host "
                            "(float/double)\n", i, ins[i].op, x32[i].status, x64[i].status,
                    x32[i].unchanged == 1 && x64[i].unchanged == 1 ? "unchanged" : "CHANGED");
            return 1;
        }
    }
    for (int g = 0; g < 2; g++) {
        for (int s = 0; s < 2; s++) {
            for (int c = 0; c < 4; c++) {
                if (worst[g][s][c] > 0.0) {
                    fprintf(stderr, "  float vs double, %s %s %-22s max %.3g (op %u)\n",
                            g ? "stressed" : "nominal ", s ? "state " : "output", cls[c],
                            worst[g][s][c], wop[g][s][c]);
                }
            }
        }
    }
    f = fopen(argv[1], "w");
    if (f == NULL) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "/* Generated by test/target/gen_vectors.c on the host: do not edit. */\n"
               "#define TV_INF (__builtin_inf())\n#define TV_NAN (__builtin_nan(\"\"))\n"
               "#define TV_NOPS_TOTAL %u\n#define TV_NCFG %u\n", nops, ncfg);
    fputs("static const tv_cfg tv_cfgs[TV_NCFG] = {\n", f);
    for (unsigned i = 0; i < ncfg; i++) {
        const tv_cfg *c = &cfgs[i];
        const double *r = &c->inertia_B[0];
        fputs("  {{", f);
        pd(f, r[0]); fputs(", ", f); pd(f, r[1]); fputs(", ", f); pd(f, r[2]); fputs("}", f);
        const double more[] = {c->a0, c->a1, c->r0, c->mu, c->p, c->e, c->sep_tol,
                               c->sun_nu_tol, c->sun_unit_tol, c->quat_unit_tol};
        for (unsigned k = 0; k < 10; k++) {
            fputs(", ", f);
            pd(f, more[k]);
        }
        fprintf(f, ", %s, UINT64_C(%llu)},\n", i64(c->t_peri),
                (unsigned long long)c->period_ns);
    }
    fputs("};\nstatic const tv_in tv_ins[TV_NOPS_TOTAL] = {\n", f);
    for (unsigned i = 0; i < nops; i++) {
        const tv_in *in = &ins[i];
        fprintf(f, "  {%u, %u, %u, %u, %d, %s, {", in->op, in->nulls, in->cfg, in->cat, in->rev,
                i64(in->t));
        for (unsigned k = 0; k < 7; k++) {
            pd(f, in->v[k]);
            fputs(k < 6 ? ", " : "}},\n", f);
        }
    }
    fputs("};\n/* expected: host double build */\nstatic const tv_res tv_x64[TV_NOPS_TOTAL] = {\n", f);
    for (unsigned i = 0; i < nops; i++) {
        put_res(f, &x64[i]);
    }
    fputs("};\n/* expected: host float build */\nstatic const tv_res tv_x32[TV_NOPS_TOTAL] = {\n", f);
    for (unsigned i = 0; i < nops; i++) {
        put_res(f, &x32[i]);
    }
    fputs("};\n", f);
    return fclose(f) == 0 ? 0 : 1;
}
