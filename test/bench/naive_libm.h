/* naive_libm.h - the closed form the obvious way, with libm (newlib's on m4f, glibc's on the host). */
#ifndef NAIVE_LIBM_H
#define NAIVE_LIBM_H

#include "bench_case.h"

/** An anchor as the naive version keeps it (from the module's telemetry). */
typedef struct {
    lvec_real cA[3], cB[3], cC[3]; /* Rodrigues' constants in (tau, n, e_r) */
    lvec_real w_mag, nu0, e, p, n; /* n: mean motion [rad/ms] */
    int32_t rev0;
    lvec_time_t t_peri;
} naive_anchor;

/* Names of the precision (the host bench links both). */
#define naive_setup BENCH_NAME(naive_setup)
#define naive_predict BENCH_NAME(naive_predict)
#define naive_predict_l BENCH_NAME(naive_predict_l)

/** The anchor of a state from its configuration and telemetry (not timed). */
void naive_setup(naive_anchor *a, const lvec_cfg *cfg, const lvec_diagnostics *d);
/** l and its angles at t from the anchor: libm trigonometry, Newton Kepler to convergence. */
void naive_predict(const naive_anchor *st, lvec_time_t t, lvec_out *out);
/** l_O, nu, R at t (no angles); c: l in the turning frame. */
void naive_predict_l(const naive_anchor *st, lvec_time_t t, lvec_out *out, lvec_real c[3]);

#endif
