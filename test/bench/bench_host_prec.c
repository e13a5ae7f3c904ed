/*
 * bench_host_prec.c - the per-precision part of the host bench (compiled
 * as bench_host_f32 / _f64): throughput of lvec_predict, and the RK4
 * comparison data (closed form and RK4 at a given step count).
 */
#include <time.h>

#include "bench_case.h"
#include "bench_host.h"

#if LVEC_DOUBLE
#define bench_throughput bench_throughput_f64
#define bench_rk4 bench_rk4_f64
#else
#define bench_throughput bench_throughput_f32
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
