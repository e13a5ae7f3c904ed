/*
 * bench.c - instructions per call of the flight API and its kernels, in
 * QEMU with -icount shift=0 (tools/qemu-run.sh): every count repeats
 * exactly from run to run. Prints "bench <what> <instructions>" lines;
 * `make bench` turns them into build/bench.csv.
 *
 * A count is that of one call through a function pointer, including the
 * loading of its arguments, minus the same loop around an empty function
 * (the harness). Mean: over 64 different inputs of the nominal case
 * (bench_case.h), one call each. Max (":max"): the largest per-call count
 * over the sweep below, each point timed over 8 repeated calls (m4f counts
 * in steps of 40 instructions: +-5 per call there; rv32 is exact; the means
 * are dithered against those steps, DITHER below).
 * Sweep: e in {0, 0.0167, 0.5, 0.9, 0.99}, with and without the integer
 * period; init_lt over m in {0, 0.5, 0.99, 1 - 1e-6} in both regimes,
 * axisymmetric body and sphere; init_omega over 16 rates and attitudes;
 * predict over 32 times per orbit (mean anomaly over the full circle);
 * predict_sun and sun_check over 32 sun directions (full circle); the
 * estimator's update over 32 daily measurements per e (each timed from the
 * same copy of the estimator, the copy's own cost removed), predict_jac over
 * the predict times.
 * Attitude (a1 = 0): lvec_predict_attitude and lvec_illum, means over the
 * nominal case's times; ":max" over e in the sweep's five values, 32 times
 * per orbit and four kinds of body and rate, each kind's largest count as
 * ":max_<kind>": triaxial (both circulation regimes, two orderings of the
 * moments), near the separatrix (D = I2 (1 +- 1e-3), (1 +- 1e-5)),
 * axisymmetric (prolate and oblate, with nutation) and rigid (a sphere, a
 * pure spin about an axis, a spin in the plane of two equal moments).
 * Estimator (nominal case, a priori a0 +30 %, one measurement a day on the
 * prediction with a1 = 0 plus a deterministic tilt of about 1 mrad): means of
 * 64 consecutive daily lvec_est_update calls with a0 (and with a1
 * estimated: lvec_est_update_a1), lvec_est_get, lvec_est_init,
 * lvec_est_state; lvec_predict_jac at the predict times and, with a1 in
 * use, one day from the anchor (lvec_predict_jac_a1_1d) and 30 days
 * (lvec_predict_jac_a1_30d: more substeps of the splitting).
 * Also: the kernels (lvec_sincos, lvec_atan2, lvec_kepler_nu, the polhode
 * averages, the AGM, the exact integer period division, the phase, the
 * integrity check a prediction runs, the validity step of a build:
 * lvec_validity_of, mean over the init_omega inputs of the nominal case and
 * max over the init sweep, each on the anchor that init wrote and checked
 * against it) for the profile, from bench_kern.c
 * (the module's static kernels compiled as in the library; the public calls
 * timed here are the library's), RK4 of the averaged equation (cost a + b n from n = 16 and
 * n = 80; the step counts that match the closed form come from the host,
 * build/bench/rk4_steps.h), and on m4f the same closed form written with
 * newlib's libm (naive_libm.c).
 */
#include "bench_case.h"
#include "rk4_steps.h"
#include "tgt.h"

#if defined(__arm__)
#include "naive_libm.h"
#endif

#if LVEC_DOUBLE
#define BENCH_SQRT __builtin_sqrt
#else
#define BENCH_SQRT __builtin_sqrtf
#endif

#define NMEAN 64u
#define KREP 8u
/* Before each single-call reading of a mean (and of its harness), outside the timed part, a
 * spin of 2 to 40 instructions: the m4f counter's 40-instruction steps then fall at every
 * phase of the call, and the mean carries no bias from them (without it a call of constant
 * length, read at a constant phase, can be off by up to 40 on every input alike). */
#define DITHER(i) tgt_spin(1u + (uint32_t)(i) % 20u)

typedef void (*bfn)(void *ctx);

typedef struct {
    lvec_state st;
    lvec_cfg cfg;
    lvec_out out;
    lvec_angles ang;
    lvec_sun_chk chk;
    lvec_time_t t;
    lvec_real v[7], T, cz, x, y, e, s_, c_, D;
    lvec_real L_O[3];
    int32_t rev0;
    lvec_diagnostics dg;
    lvec_jac jac;
    lvec_est est, est0;
    lvec_est_cfg ecfg;
    lvec_est_out eout;
    lvec_att att;
    lvec_illum_stat ill;
    lvec_real ym[3]; /* a measured l */
    uint32_t n;
#if defined(__arm__)
    naive_anchor na;
#endif
} bctx;

static bctx C;
static volatile int sink;

static void f_empty(void *p) { (void)p; }
static void f_init_omega(void *p)
{
    bctx *c = p;
    lvec_state s;
    sink = lvec_init_omega(&s, &c->cfg, &c->v[0], &c->v[3], c->t);
}
static void f_init_lt(void *p)
{
    bctx *c = p;
    lvec_state s;
    sink = lvec_init_lt(&s, &c->cfg, c->L_O, c->T, c->cz, c->t);
}
static void f_predict(void *p)
{
    bctx *c = p;
    sink = lvec_predict(&c->st, c->t, &c->out);
}
static void f_predict_angles(void *p)
{
    bctx *c = p;
    sink = lvec_predict_angles(&c->st, c->t, &c->out, &c->ang);
}
static void f_predict_sun(void *p)
{
    bctx *c = p;
    sink = lvec_predict_sun(&c->st, c->v, c->rev0, &c->out);
}
static void f_sun_check(void *p)
{
    bctx *c = p;
    sink = lvec_sun_check(&c->st, c->v, c->t, &c->chk);
}
static lvec_state st2; /* scratch state of the re-anchor bench (a copy of C.st) */
static lvec_state sva; /* the anchor whose validity step is timed */
static lvec_state st3; /* scratch state the timed validity step writes */
static void f_validity(void *p)
{
    (void)p;
    BENCH_NAME(kern_validity)(&st3);
}
static void f_reanchor_epoch(void *p)
{
    bctx *c = p;
    sink = lvec_reanchor_epoch(&st2, c->t);
}
static void f_state_check(void *p)
{
    bctx *c = p;
    sink = BENCH_NAME(kern_state_check)(&c->st);
}
static void f_sincos(void *p)
{
    bctx *c = p;
    BENCH_NAME(kern_sincos)(c->x, &c->s_, &c->c_);
}
static void f_atan2(void *p)
{
    bctx *c = p;
    c->s_ = BENCH_NAME(kern_atan2)(c->y, c->x);
}
static void f_kepler(void *p)
{
    bctx *c = p;
    c->x = BENCH_NAME(kern_kepler)(c->y, c->e, &c->s_, &c->c_);
}
static void f_polhode(void *p)
{
    bctx *c = p;
    sink = BENCH_NAME(kern_polhode)(c->cfg.inertia_B, c->x, c->D, c->cz);
}
static void f_ellip(void *p)
{
    bctx *c = p;
    BENCH_NAME(kern_agm)(c->x, &c->s_, &c->c_);
}
static void f_period(void *p)
{
    bctx *c = p;
    sink = BENCH_NAME(kern_period)(c->cfg.period_ns);
}
static void f_phase(void *p)
{
    bctx *c = p;
    c->x = BENCH_NAME(kern_phase)(&c->st, c->t);
}
static void f_rk4(void *p)
{
    bctx *c = p;
    rk4_avg(c->D, c->L_O, c->x, c->y, c->n, c->v); /* D holds kappa0 here */
}
static void f_predict_jac(void *p)
{
    bctx *c = p;
    sink = lvec_predict_jac(&c->st, c->t, &c->out, &c->jac);
}
static void f_est_update(void *p)
{
    bctx *c = p;
    sink = lvec_est_update(&c->est, c->t, c->ym, LVEC_R(1e-3));
}
static void f_est_copy(void *p)
{
    bctx *c = p;
    c->est = c->est0;
}
static void f_est_update_from(void *p) /* the update from the same estimator each time */
{
    bctx *c = p;
    c->est = c->est0;
    sink = lvec_est_update(&c->est, c->t, c->ym, LVEC_R(1e-3));
}
static void f_est_get(void *p)
{
    bctx *c = p;
    sink = lvec_est_get(&c->est, &c->eout);
}
static void f_est_init(void *p)
{
    bctx *c = p;
    sink = lvec_est_init(&c->est, &c->st, &c->ecfg);
}
static void f_est_state(void *p)
{
    bctx *c = p;
    sink = lvec_est_state(&c->est, &c->st, &st2);
}
static void f_predict_attitude(void *p)
{
    bctx *c = p;
    sink = lvec_predict_attitude(&c->st, c->t, &c->att);
}
static void f_illum(void *p)
{
    bctx *c = p;
    sink = lvec_illum(&c->st, c->t, &c->ill);
}
#if defined(__arm__)
static void f_naive(void *p)
{
    bctx *c = p;
    naive_predict(&c->na, c->t, &c->out);
}
#endif

/* Instructions of k calls of f (harness included). */
static uint64_t run(bfn f, unsigned k)
{
    uint64_t t0 = tgt_icount();
    for (unsigned i = 0; i < k; i++) {
        f(&C);
    }
    return tgt_icount() - t0;
}

static uint64_t harness8;
/* Per-call instructions of f at the current inputs, over KREP calls. */
static uint64_t one(bfn f)
{
    uint64_t n = run(f, KREP);
    return n > harness8 ? (n - harness8 + KREP / 2u) / KREP : 0u;
}

/* one(f), kept in *m where it is the largest yet (a sweep's worst case). */
static uint64_t one_max(bfn f, uint64_t *m)
{
    const uint64_t n = one(f);
    *m = n > *m ? n : *m;
    return n;
}

static void put(const char *what, uint64_t v)
{
    tgt_puts("bench ");
    tgt_puts(what);
    tgt_puts(" ");
    tgt_put_u64(v);
    tgt_puts("\n");
}

/* ---- inputs ---------------------------------------------------------------- */
static uint64_t rng = 0x243F6A8885A308D3u;
static lvec_real urand(void) /* [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (lvec_real)(uint32_t)(rng >> 40) * LVEC_R(5.9604644775390625e-8); /* 2^-24 */
}

static void sun_vec(lvec_real nu, lvec_real *v)
{
    lvec_real s, c;
    BENCH_NAME(kern_sincos)(nu, &s, &c);
    v[0] = -s;
    v[1] = LVEC_R(0.01);
    v[2] = -c;
}

static int nominal(lvec_real e, uint64_t period_ns)
{
    bench_cfg(&C.cfg, e, period_ns);
    /* same semi-major axis (period ~1 year) for every e */
    C.cfg.p = C.cfg.p * ((LVEC_R(1.0) - e * e) / (LVEC_R(1.0) - BENCH_E * BENCH_E));
    if (lvec_init_omega(&C.st, &C.cfg, bench_w, bench_q, BENCH_T0) != LVEC_OK ||
        lvec_diag(&C.st, &C.dg) != LVEC_OK) {
        return 1;
    }
    C.rev0 = C.dg.rev0;
    return 0;
}

static lvec_real period_ms(void) { return BENCH_NAME(kern_period_ms)(&C.st); }

/* Time k of 32 over the orbit of period P [ms] from the anchor, jittered by half a step. */
static lvec_time_t sweep_t(unsigned k, lvec_real P)
{
    return BENCH_T0 + (lvec_time_t)(((lvec_real)k + LVEC_R(0.5) * urand()) / LVEC_R(32.0) * P);
}

/* "bench: WHAT I\n" (a refused setup or call of a sweep). */
static void refused(const char *what, uint64_t i)
{
    tgt_puts("bench: ");
    tgt_puts(what);
    tgt_puts(" ");
    tgt_put_u64(i);
    tgt_puts("\n");
}

/* The anchor of init_omega (lt: init_lt) at C's inputs into sva, and its validity step's inputs. */
static int validity_setup(int lt)
{
    const lvec_status rc = lt ? lvec_init_lt(&sva, &C.cfg, C.L_O, C.T, C.cz, C.t)
                              : lvec_init_omega(&sva, &C.cfg, &C.v[0], &C.v[3], C.t);
    return rc != LVEC_OK || BENCH_NAME(kern_validity_prep)(&sva) != 0;
}

#define DAY_MS INT64_C(86400000)

/* The measurement k days after the anchor of C.st: its prediction tilted by
 * about 1 mrad (deterministic), unit. */
static int meas_of(unsigned k, lvec_real y[3])
{
    lvec_out o;
    lvec_real n;
    if (lvec_predict(&C.st, BENCH_T0 + (lvec_time_t)k * DAY_MS, &o) != LVEC_OK) {
        return 1;
    }
    y[0] = o.l_O[0] + LVEC_R(1e-3) * (urand() - LVEC_R(0.5));
    y[1] = o.l_O[1] + LVEC_R(1e-3) * (urand() - LVEC_R(0.5));
    y[2] = o.l_O[2] + LVEC_R(1e-3) * (urand() - LVEC_R(0.5));
    n = BENCH_SQRT(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    y[0] /= n;
    y[1] /= n;
    y[2] /= n;
    return 0;
}

/* The estimator of C.st with the a priori a0 +30 % (and a1 estimated). */
static int est_setup(int with_a1)
{
    (void)lvec_est_cfg_defaults(&C.ecfg);
    C.ecfg.a0 = LVEC_R(1.3) * LVEC_R(2.3e-5);
    C.ecfg.sigma_a0 = LVEC_R(0.3) * LVEC_R(2.3e-5);
    C.ecfg.sigma_a1 = LVEC_R(1e-5);
    C.ecfg.estimate_a1 = with_a1 ? 1u : 0u;
    C.ecfg.sigma_l0 = LVEC_R(1e-3);
    return lvec_est_init(&C.est, &C.st, &C.ecfg) != LVEC_OK;
}

/* D for elliptic parameter m about I3 (about3) or I1, for I = 1000, 1500, 2000. */
static lvec_real d_for_m(lvec_real m, int about3)
{
    const lvec_real I1 = LVEC_R(1000.0), I2 = LVEC_R(1500.0), I3 = LVEC_R(2000.0);
    if (about3) {
        return ((I2 - I1) * I3 + m * (I3 - I2) * I1) / (m * (I3 - I2) + (I2 - I1));
    }
    return ((I3 - I2) * I1 + m * (I2 - I1) * I3) / (m * (I2 - I1) + (I3 - I2));
}

int main(void)
{
    static const lvec_real es[5] = {LVEC_R(0.0), LVEC_R(0.0167), LVEC_R(0.5), LVEC_R(0.9),
                                    LVEC_R(0.99)};
    uint64_t mx[11] = {0}, tot, h64 = 0u;
    int bad = 0;

    harness8 = run(f_empty, KREP);
    for (unsigned i = 0; i < NMEAN; i++) {
        DITHER(i);
        h64 += run(f_empty, 1u); /* the harness of NMEAN single calls */
    }
    tgt_puts("bench target " TGT_NAME "\n");

    /* ---- means over the nominal case ---- */
    bad |= nominal(BENCH_E, BENCH_PERIOD_NS);
    {
        lvec_real P = period_ms();
        lvec_time_t ts[NMEAN];
        lvec_real sv[NMEAN][3];
        for (unsigned i = 0; i < NMEAN; i++) {
            ts[i] = BENCH_T0 + (lvec_time_t)(urand() * LVEC_R(30.0) * P);
            sun_vec(LVEC_R(6.2831853) * urand() - LVEC_R(3.1415926), sv[i]);
        }
#define MEAN(name, fn, setup)                                                                      \
    do {                                                                                           \
        tot = 0u;                                                                                  \
        for (unsigned i = 0; i < NMEAN; i++) {                                                     \
            setup;                                                                                 \
            DITHER(i);                                                                             \
            tot += run(fn, 1u);                                                                    \
        }                                                                                          \
        put(name, (tot - h64 + NMEAN / 2u) / NMEAN);                                               \
    } while (0)
        MEAN("lvec_predict", f_predict, C.t = ts[i]);
        MEAN("lvec_predict_angles", f_predict_angles, C.t = ts[i]);
        MEAN("lvec_predict_attitude", f_predict_attitude, C.t = ts[i]);
        bad |= sink != LVEC_OK;
        MEAN("lvec_illum", f_illum, C.t = ts[i]);
        bad |= sink != LVEC_OK;
        MEAN("state_check", f_state_check, (void)0);
        MEAN("lvec_predict_sun", f_predict_sun, (C.v[0] = sv[i][0], C.v[1] = sv[i][1], C.v[2] = sv[i][2]));
        MEAN("lvec_sun_check", f_sun_check,
             (C.t = ts[i], C.v[0] = sv[i][0], C.v[1] = sv[i][1], C.v[2] = sv[i][2]));
        MEAN("lvec_reanchor_epoch", f_reanchor_epoch, (st2 = C.st, C.t = ts[i]));
        MEAN("lvec_sincos", f_sincos, C.x = LVEC_R(12.0) * urand() - LVEC_R(6.0));
        MEAN("lvec_atan2", f_atan2, (C.x = sv[i][0], C.y = sv[i][2]));
        MEAN("lvec_kepler_nu", f_kepler, (C.e = BENCH_E, C.y = LVEC_R(6.2831853) * urand() - LVEC_R(3.1415926)));
        MEAN("lvec_phase_at+angle", f_phase, C.t = ts[i]);
#if defined(__arm__)
        naive_setup(&C.na, &C.cfg, &C.dg);
        MEAN("naive_libm_predict", f_naive, C.t = ts[i]);
#endif
        for (unsigned i = 0; i < 7; i++) {
            C.v[i] = (i < 3) ? bench_w[i] : bench_q[i - 3];
        }
        C.t = BENCH_T0;
        MEAN("lvec_predict_jac", f_predict_jac, C.t = ts[i]);
        {
            static lvec_real ys[NMEAN][3];
            int a1;
            for (unsigned i = 0; i < NMEAN; i++) {
                bad |= meas_of(i + 1u, ys[i]);
            }
            for (a1 = 0; a1 < 2; a1++) {
                bad |= est_setup(a1);
                MEAN(a1 ? "lvec_est_update_a1" : "lvec_est_update", f_est_update,
                     (C.t = BENCH_T0 + (lvec_time_t)(i + 1u) * DAY_MS, C.ym[0] = ys[i][0],
                      C.ym[1] = ys[i][1], C.ym[2] = ys[i][2]));
                bad |= sink != LVEC_OK;
            }
            MEAN("lvec_est_get", f_est_get, (void)0);
            MEAN("lvec_est_state", f_est_state, (void)0);
            bad |= sink != LVEC_OK;
            MEAN("lvec_est_init", f_est_init, (void)0);
            put("sizeof_lvec_est", sizeof(lvec_est));
        }
        MEAN("lvec_init_omega", f_init_omega, C.v[0] = bench_w[0] + LVEC_R(0.01) * urand());
        /* the same rates as init_omega's mean, evenly spaced (the random sequence left as it was) */
        MEAN("lvec_validity_of", f_validity,
             (C.v[0] = bench_w[0] + LVEC_R(0.01) * ((lvec_real)i / (lvec_real)NMEAN), bad |= validity_setup(0)));
        bad |= BENCH_NAME(kern_validity_differs)(&st3, &sva);
        {
            lvec_real L = LVEC_R(600.0);
            C.L_O[0] = LVEC_R(0.36) * L;
            C.L_O[1] = LVEC_R(0.48) * L;
            C.L_O[2] = LVEC_R(0.8) * L;
            C.cz = LVEC_R(0.8);
            MEAN("lvec_init_lt", f_init_lt, C.T = L * L / (LVEC_R(2.0) * d_for_m(LVEC_R(0.9) * urand(), 1)));
            C.x = L;
            MEAN("lvec_polhode_avg", f_polhode, C.D = d_for_m(LVEC_R(0.9) * urand(), 1));
        }
        MEAN("lvec_ellip_agm", f_ellip, C.x = LVEC_R(0.9) * urand());
        MEAN("lvec_phase_rate_period", f_period, (void)0);
        /* the a1 (cos eps) term, a1 = 2 a0: the elliptic-function solution */
        C.cfg.a1 = LVEC_R(2.0) * C.cfg.a0;
        C.t = BENCH_T0;
        MEAN("lvec_init_omega_a1", f_init_omega, C.v[0] = bench_w[0] + LVEC_R(0.01) * urand());
        bad |= lvec_init_omega(&C.st, &C.cfg, bench_w, bench_q, BENCH_T0) != LVEC_OK;
        bad |= lvec_diag(&C.st, &C.dg) != LVEC_OK || (C.dg.flags & LVEC_FLAG_A1) == 0u;
        MEAN("lvec_predict_a1", f_predict, C.t = ts[i]);
        MEAN("lvec_predict_jac_a1_1d", f_predict_jac, C.t = BENCH_T0 + DAY_MS + (lvec_time_t)i * 1000);
        bad |= sink != LVEC_OK || (C.jac.flags & LVEC_JAC_F_SPLIT) == 0u;
        put("lvec_predict_jac_a1_1d:nsub", C.jac.nsub);
        MEAN("lvec_predict_jac_a1_30d", f_predict_jac, C.t = BENCH_T0 + 30 * DAY_MS + (lvec_time_t)i * 1000);
        bad |= sink != LVEC_OK;
        put("lvec_predict_jac_a1_30d:nsub", C.jac.nsub);
        MEAN("state_check_a1", f_state_check, (void)0);
        C.cfg.a1 = LVEC_R(0.0);
    }

    /* ---- RK4 of the averaged equation: a + b n ---- */
    {
        lvec_out o0;
        uint64_t c16, c80, a, b;
        bad |= nominal(BENCH_E, BENCH_PERIOD_NS);
        bad |= lvec_predict(&C.st, BENCH_T0, &o0) != LVEC_OK;
        C.L_O[0] = o0.l_O[0];
        C.L_O[1] = o0.l_O[1];
        C.L_O[2] = o0.l_O[2];
        C.D = C.dg.kappa0;
        C.x = o0.nu;
        C.y = o0.nu + LVEC_R(6.2831853);
        C.n = 16u;
        c16 = run(f_rk4, 1u) - harness8 / KREP;
        C.n = 80u;
        c80 = run(f_rk4, 1u) - harness8 / KREP;
        b = (c80 - c16 + 32u) / 64u;
        a = c16 > 16u * b ? c16 - 16u * b : 0u;
        put("rk4:per_step", b);
        put("rk4:fixed", a);
#if LVEC_DOUBLE
        put("rk4_0.1orb", a + b * RK4_N_f64_0);
        put("rk4_1orb", a + b * RK4_N_f64_1);
        put("rk4_10orb", a + b * RK4_N_f64_2);
#else
        put("rk4_0.1orb", a + b * RK4_N_f32_0);
        put("rk4_1orb", a + b * RK4_N_f32_1);
        put("rk4_10orb", a + b * RK4_N_f32_2);
#endif
    }

    /* ---- worst case over the sweep ---- */
    for (unsigned ie = 0; ie < 5; ie++) {
        for (unsigned wp = 0; wp < 2; wp++) {
            lvec_real P;
            uint64_t pn = 0u;
            bench_cfg(&C.cfg, es[ie], 0u);
            if (wp) { /* the integer period of this orbit, from the float-free mean motion */
                if (nominal(es[ie], 0u) != 0) {
                    bad = 1;
                    continue;
                }
                pn = (uint64_t)(period_ms() * LVEC_R(1.0e6));
            }
            if (nominal(es[ie], pn) != 0) {
                tgt_puts("bench: sweep setup refused, e index ");
                tgt_put_u64(ie);
                tgt_puts(wp ? " with period\n" : "\n");
                bad = 1;
                continue;
            }
            P = period_ms();
            for (unsigned k = 0; k < 32; k++) {
                C.t = sweep_t(k, P);
                (void)one_max(f_predict, &mx[2]);
                (void)one_max(f_predict_angles, &mx[7]);
                sun_vec(LVEC_R(6.2831853) * (((lvec_real)k + urand()) / LVEC_R(32.0)) - LVEC_R(3.1415926), C.v);
                (void)one_max(f_predict_sun, &mx[3]);
                (void)one_max(f_sun_check, &mx[4]);
                st2 = C.st;
                (void)one_max(f_reanchor_epoch, &mx[5]);
                C.e = es[ie];
                C.y = LVEC_R(6.2831853) * (((lvec_real)k + urand()) / LVEC_R(32.0)) - LVEC_R(3.1415926);
                (void)one_max(f_kepler, &mx[6]);
                (void)one_max(f_predict_jac, &mx[8]);
            }
            { /* the update: 32 days, each timed from the same copy, the copy removed */
                uint64_t cp;
                bad |= est_setup(0);
                C.est0 = C.est;
                cp = one(f_est_copy);
                for (unsigned k = 1; k <= 32; k++) {
                    uint64_t n;
                    bad |= meas_of(k, C.ym);
                    C.t = BENCH_T0 + (lvec_time_t)k * DAY_MS;
                    n = one(f_est_update_from);
                    n = n > cp ? n - cp : 0u;
                    mx[9] = n > mx[9] ? n : mx[9];
                    C.est = C.est0;
                    f_est_update(&C);
                    bad |= sink != LVEC_OK;
                    C.est0 = C.est;
                }
            }
            for (unsigned k = 0; k < 16; k++) { /* init_omega: rates and attitudes */
                lvec_real qn = LVEC_R(0.0);
                for (unsigned i = 0; i < 3; i++) {
                    C.v[i] = LVEC_R(0.6) * urand() - LVEC_R(0.3);
                }
                C.v[k % 3] += LVEC_R(0.5);
                for (unsigned i = 3; i < 7; i++) {
                    C.v[i] = LVEC_R(2.0) * urand() - LVEC_R(1.0);
                    qn += C.v[i] * C.v[i];
                }
                qn = BENCH_SQRT(qn);
                for (unsigned i = 3; i < 7; i++) {
                    C.v[i] /= qn;
                }
                C.t = BENCH_T0 + (lvec_time_t)(urand() * P);
                (void)one_max(f_init_omega, &mx[0]);
                bad |= validity_setup(0);
                (void)one_max(f_validity, &mx[10]);
                bad |= BENCH_NAME(kern_validity_differs)(&st3, &sva);
            }
            { /* init_lt: m over [0, 1 - 1e-6], both regimes, and other bodies */
                static const lvec_real ms[4] = {LVEC_R(0.0), LVEC_R(0.5), LVEC_R(0.99), LVEC_R(0.999999)};
                static const lvec_real bodies[3][3] = {
                    {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)},
                    {LVEC_R(1000.0), LVEC_R(1000.0), LVEC_R(600.0)},
                    {LVEC_R(800.0), LVEC_R(800.0), LVEC_R(800.0)}};
                lvec_real L = LVEC_R(700.0);
                C.L_O[0] = LVEC_R(0.6) * L;
                C.L_O[1] = LVEC_R(0.0);
                C.L_O[2] = LVEC_R(-0.8) * L;
                for (unsigned b = 0; b < 3; b++) {
                    for (unsigned i = 0; i < 3; i++) {
                        C.cfg.inertia_B[i] = bodies[b][i];
                    }
                    for (unsigned k = 0; k < 8; k++) {
                        lvec_real D = (b == 0) ? d_for_m(ms[k % 4], (int)(k / 4))
                                               : bodies[b][2] + (bodies[b][0] - bodies[b][2]) * urand();
                        C.T = L * L / (LVEC_R(2.0) * D);
                        C.cz = (k % 2) ? LVEC_R(0.7) : LVEC_R(-0.3);
                        C.t = BENCH_T0 + (lvec_time_t)(urand() * P);
                        (void)one_max(f_init_lt, &mx[1]);
                        bad |= validity_setup(1);
                        (void)one_max(f_validity, &mx[10]);
                        bad |= BENCH_NAME(kern_validity_differs)(&st3, &sva);
                        if (sink != LVEC_OK) {
                            tgt_puts("bench: init_lt sweep point refused, status ");
                            tgt_put_u64((uint64_t)sink);
                            tgt_puts("\n");
                        }
                    }
                }
            }
        }
    }
    /* ---- the attitude and the illumination: worst case over kinds of body and rate ---- */
    {
        /* D = I2 (1 + d) on (2000, 1500, 1000) with L_B in the x-z plane, l_z = 300 */
#define SEP_W(d)                                                                                   \
    {BENCH_SQRT((LVEC_R(1.5) * (LVEC_R(1.0) + (d)) - LVEC_R(1.0)) /                                \
                (LVEC_R(1.0) - LVEC_R(0.75) * (LVEC_R(1.0) + (d)))) * LVEC_R(0.15),                \
     LVEC_R(0.0), LVEC_R(0.3)}
        enum { K_TRI, K_SEP, K_AXI, K_RIGID, NKIND };
        static const char *const kname[NKIND] = {"lvec_predict_attitude:max_triaxial",
                                                 "lvec_predict_attitude:max_separatrix",
                                                 "lvec_predict_attitude:max_axisym",
                                                 "lvec_predict_attitude:max_rigid"};
        const struct { /* automatic: SEP_W is not a constant expression */
            unsigned kind;
            lvec_real I[3]; /* [kg m^2] */
            lvec_real w[3]; /* [rad/s] */
        } ac[] = {
            {K_TRI, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)}},
            {K_TRI, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.3), LVEC_R(0.02), LVEC_R(0.05)}},
            {K_TRI, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.1), LVEC_R(0.1), LVEC_R(0.1)}},
            {K_TRI, {LVEC_R(1500.0), LVEC_R(1000.0), LVEC_R(2000.0)}, {LVEC_R(0.02), LVEC_R(0.3), LVEC_R(0.05)}},
            {K_SEP, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, SEP_W(LVEC_R(1e-3))},
            {K_SEP, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, SEP_W(LVEC_R(-1e-3))},
            {K_SEP, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, SEP_W(LVEC_R(1e-5))},
            {K_SEP, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, SEP_W(LVEC_R(-1e-5))},
            {K_AXI, {LVEC_R(1500.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)}},
            {K_AXI, {LVEC_R(2000.0), LVEC_R(1000.0), LVEC_R(2000.0)}, {LVEC_R(0.05), LVEC_R(0.3), LVEC_R(0.02)}},
            {K_RIGID, {LVEC_R(800.0), LVEC_R(800.0), LVEC_R(800.0)}, {LVEC_R(0.05), LVEC_R(0.02), LVEC_R(0.3)}},
            {K_RIGID, {LVEC_R(2000.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.3)}},
            {K_RIGID, {LVEC_R(1500.0), LVEC_R(1500.0), LVEC_R(1000.0)}, {LVEC_R(0.2), LVEC_R(0.1), LVEC_R(0.0)}},
        };
#undef SEP_W
        uint64_t ka[NKIND] = {0u}, kall = 0u, kill = 0u;
        for (unsigned ie = 0; ie < 5; ie++) {
            for (unsigned a = 0; a < sizeof ac / sizeof ac[0]; a++) {
                lvec_real P;
                bench_cfg(&C.cfg, es[ie], 0u);
                C.cfg.p = C.cfg.p * ((LVEC_R(1.0) - es[ie] * es[ie]) / (LVEC_R(1.0) - BENCH_E * BENCH_E));
                for (unsigned i = 0; i < 3; i++) {
                    C.cfg.inertia_B[i] = ac[a].I[i];
                }
                if (lvec_init_omega(&C.st, &C.cfg, ac[a].w, bench_q, BENCH_T0) != LVEC_OK) {
                    refused("attitude sweep setup refused, case", a);
                    bad = 1;
                    continue;
                }
                P = period_ms();
                for (unsigned k = 0; k < 32; k++) {
                    uint64_t n;
                    C.t = sweep_t(k, P);
                    n = one_max(f_predict_attitude, &kall);
                    if (sink != LVEC_OK) {
                        refused("predict_attitude refused in the sweep, case", a);
                        refused("... with status", (uint64_t)sink);
                        bad = 1;
                    }
                    ka[ac[a].kind] = n > ka[ac[a].kind] ? n : ka[ac[a].kind];
                    (void)one_max(f_illum, &kill);
                    bad |= sink != LVEC_OK;
                }
            }
        }
        put("lvec_predict_attitude:max", kall);
        for (unsigned k = 0; k < NKIND; k++) {
            put(kname[k], ka[k]);
        }
        put("lvec_illum:max", kill);
    }

    put("lvec_init_omega:max", mx[0]);
    put("lvec_init_lt:max", mx[1]);
    put("lvec_validity_of:max", mx[10]);
    put("lvec_predict:max", mx[2]);
    put("lvec_predict_sun:max", mx[3]);
    put("lvec_sun_check:max", mx[4]);
    put("lvec_reanchor_epoch:max", mx[5]);
    put("lvec_kepler_nu:max", mx[6]);
    put("lvec_predict_angles:max", mx[7]);
    put("lvec_predict_jac:max", mx[8]);
    put("lvec_est_update:max", mx[9]);
    put("sizeof_lvec_state", sizeof(lvec_state));
    put("sizeof_lvec_out", sizeof(lvec_out));
    put("harness:icount_res", TGT_ICOUNT_RES); /* resolution of one counter reading */
    put("harness:nmean", NMEAN);               /* inputs of a mean */
    put("harness:krep", KREP);                 /* calls per point of a max */
    put("size:core_bytes", BENCH_NAME(kern_core_bytes)());
    put("size:a1_bytes", BENCH_NAME(kern_a1_bytes)());
    put("size:model_bytes", BENCH_NAME(kern_model_bytes)());
    tgt_puts(bad ? "bench: FAILED (a setup call was refused)\n" : "bench: done\n");
    return bad;
}
