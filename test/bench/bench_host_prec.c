/*
 * bench_host_prec.c - the per-precision part of the host bench (compiled
 * as bench_host_f32 / _f64): throughput of lvec_predict and of
 * lvec_predict_batch against the naive libm version (naive_libm.c), and the
 * RK4 comparison data (closed form and RK4 at a given step count).
 */
#include <time.h>

#include "bench_case.h"
#include "bench_host.h"
#include "naive_libm.h"

#if LVEC_DOUBLE
#define bench_throughput bench_throughput_f64
#define bench_batch bench_batch_f64
#define bench_rk4 bench_rk4_f64
#else
#define bench_throughput bench_throughput_f32
#define bench_batch bench_batch_f32
#define bench_rk4 bench_rk4_f32
#endif

static lvec_state st;

static lvec_real lvec_test_kappa0(void)
{
    lvec_diagnostics d;
    return (lvec_diag(&st, &d) == LVEC_OK) ? d.kappa0 : LVEC_R(0.0);
}

static int setup(void)
{
    lvec_cfg cfg;
    bench_cfg(&cfg, BENCH_E, BENCH_PERIOD_NS);
    return lvec_init_omega(&st, &cfg, bench_w, bench_q, BENCH_T0) == LVEC_OK ? 0 : -1;
}

double bench_throughput(double seconds)
{
    struct timespec a, b;
    lvec_out out;
    volatile lvec_real sink = LVEC_R(0.0);
    uint64_t calls = 0;
    double el;
    if (setup() != 0) {
        return -1.0;
    }
    clock_gettime(CLOCK_MONOTONIC, &a);
    do {
        for (int i = 0; i < 100000; i++) {
            lvec_time_t t = BENCH_T0 + (lvec_time_t)i * 3155760 + (lvec_time_t)calls;
            (void)lvec_predict(&st, t, &out);
            sink = out.l_O[0];
        }
        calls += 100000u;
        clock_gettime(CLOCK_MONOTONIC, &b);
        el = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
    } while (el < seconds);
    (void)sink;
    return (double)calls / el;
}

/* CPU time of this thread [s]: what one core spent, whoever else shares it. */
static double cpu_s(void)
{
    struct timespec a;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    return (double)a.tv_sec + 1e-9 * (double)a.tv_nsec;
}

#define BATCH_N 4096
static lvec_time_t batch_t[BATCH_N];
static lvec_real batch_l[BATCH_N][3];

/* Predictions per CPU second of fn over batch_t, for at least `seconds`. */
static double per_cpu_s(void (*fn)(void), double seconds)
{
    double a = cpu_s(), el;
    uint64_t n = 0;
    do {
        for (int k = 0; k < 16; k++) {
            fn();
        }
        n += 16u * BATCH_N;
        el = cpu_s() - a;
    } while (el < seconds);
    return (double)n / el;
}

static naive_anchor batch_na;
static volatile lvec_real batch_sink;

static void run_batch(void)
{
    if (lvec_predict_batch(&st, batch_t, BATCH_N, batch_l) != LVEC_OK) {
        batch_l[0][0] = LVEC_R(-2.0); /* seen by bench_batch: no figure */
    }
    batch_sink = batch_l[BATCH_N - 1][0];
}

static void run_naive(void)
{
    lvec_out o;
    lvec_real c[3];
    for (int i = 0; i < BATCH_N; i++) {
        naive_predict_l(&batch_na, batch_t[i], &o, c);
        batch_l[i][0] = o.l_O[0];
        batch_l[i][1] = o.l_O[1];
        batch_l[i][2] = o.l_O[2];
    }
    batch_sink = batch_l[BATCH_N - 1][0];
}

int bench_batch(double seconds, int rounds, bench_batch_res *r)
{
    lvec_cfg cfg;
    lvec_diagnostics d;
    uint64_t seed = 12345u;
    if (setup() != 0 || lvec_diag(&st, &d) != LVEC_OK) {
        return -1;
    }
    bench_cfg(&cfg, BENCH_E, BENCH_PERIOD_NS);
    naive_setup(&batch_na, &cfg, &d);
    /* pseudo-random times within 15 years either side of the anchor (Monte Carlo) */
    for (int i = 0; i < BATCH_N; i++) {
        seed = seed * 6364136223846793005u + 1442695040888963407u;
        batch_t[i] = BENCH_T0 + (lvec_time_t)((seed >> 11) % 946728000001u) - 473364000000;
    }
    r->batch = r->naive = 0.0;
    for (int k = 0; k < rounds; k++) { /* alternated, the best of each */
        double b = per_cpu_s(run_batch, seconds), n = per_cpu_s(run_naive, seconds);
        if (batch_l[0][0] < LVEC_R(-1.0)) {
            return -1;
        }
        r->batch = (b > r->batch) ? b : r->batch;
        r->naive = (n > r->naive) ? n : r->naive;
    }
    return 0;
}

int bench_rk4(double horizon_orbits, uint32_t n, bench_rk4_res *r)
{
    lvec_out o0, o1;
    lvec_real l[3];
    lvec_time_t t1 = BENCH_T0 + (lvec_time_t)(horizon_orbits * (double)BENCH_PERIOD_NS * 1e-6);
    if (setup() != 0 || lvec_predict(&st, BENCH_T0, &o0) != LVEC_OK ||
        lvec_predict(&st, t1, &o1) != LVEC_OK) {
        return -1;
    }
    if (n > 0u) {
        rk4_avg(lvec_test_kappa0(), o0.l_O, o0.nu, o1.nu, n, l);
    } else {
        l[0] = l[1] = l[2] = LVEC_R(0.0);
    }
    for (int i = 0; i < 3; i++) {
        r->l_a[i] = (double)o0.l_O[i];
        r->l_cf[i] = (double)o1.l_O[i];
        r->l_rk[i] = (double)l[i];
    }
    r->nu_a = (double)o0.nu;
    r->nu_b = (double)o1.nu;
    r->kappa0 = (double)lvec_test_kappa0();
    return 0;
}
