/* naive_libm.h - the closed form the obvious way, with newlib's libm (m4f bench only). */
#ifndef NAIVE_LIBM_H
#define NAIVE_LIBM_H

#include "lvec_short.h"

/** An anchor as the naive version keeps it (from the module's telemetry). */
typedef struct {
    lvec_real cA[3], cB[3], cC[3]; /* Rodrigues' constants in (tau, n, e_r) */
    lvec_real w_mag, nu0, e, p, n; /* n: mean motion [rad/ms] */
    int32_t rev0;
    lvec_time_t t_peri;
} naive_anchor;

/** The anchor of a state from its configuration and telemetry (not timed). */
void naive_setup(naive_anchor *a, const lvec_cfg *cfg, const lvec_diagnostics *d);
/** l and its angles at t from the anchor: libm trigonometry, Newton Kepler to convergence. */
void naive_predict(const naive_anchor *st, lvec_time_t t, lvec_out *out);

#endif
