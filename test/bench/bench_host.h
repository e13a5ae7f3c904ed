/* bench_host.h - the host bench's precision-neutral interface (bench_host_prec.c). */
#ifndef BENCH_HOST_H
#define BENCH_HOST_H

#include <stdint.h>

typedef struct {
    double l_a[3], l_cf[3], l_rk[3]; /* anchor l, closed form at the horizon, RK4 there */
    double nu_a, nu_b, kappa0;
} bench_rk4_res;

/** lvec_predict calls per second on one core, over at least `seconds`. */
double bench_throughput_f32(double seconds);
double bench_throughput_f64(double seconds);
typedef struct {
    double batch, naive; /* l_O predictions per CPU second: lvec_predict_batch, naive_predict_l */
} bench_batch_res;

/** lvec_predict_batch over 4096 pseudo-random times of a 30-year span, and the
 *  naive libm version (naive_libm.c, l_O only) over the same times, in
 *  predictions per second of the thread's CPU time: `rounds` alternated
 *  rounds of at least `seconds` each, the best round of each. 0, or -1. */
int bench_batch_f32(double seconds, int rounds, bench_batch_res *r);
int bench_batch_f64(double seconds, int rounds, bench_batch_res *r);
/** Closed form and n-step RK4 over horizon_orbits from the bench anchor (n = 0: no RK4). */
int bench_rk4_f32(double horizon_orbits, uint32_t n, bench_rk4_res *r);
int bench_rk4_f64(double horizon_orbits, uint32_t n, bench_rk4_res *r);

#endif
