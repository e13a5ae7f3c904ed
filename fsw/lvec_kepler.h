/*
 * lvec_kepler.h - true anomaly from mean anomaly (Kepler's equation).
 * Internal.
 */
#ifndef LVEC_KEPLER_H
#define LVEC_KEPLER_H

#include "lvec_config.h"

#define lvec_kepler_nu LVEC_SYM(lvec_kepler_nu)

/**
 * M in [-pi, pi) [rad], 0 <= e <= 0.99 (works, less accurately, up to e < 1).
 * sq1pe = sqrt(1 + e), sq1me = sqrt(1 - e) (precomputed by the caller).
 * Solves E - e sin E = M with LVEC_KEPLER_ITER fixed iterations and returns
 * the true anomaly nu in [-pi, pi], with cos(nu), sin(nu) formed without
 * extra trigonometric calls.
 */
lvec_real lvec_kepler_nu(lvec_real M, lvec_real e, lvec_real sq1pe, lvec_real sq1me,
                         lvec_real *cos_nu, lvec_real *sin_nu);

#endif /* LVEC_KEPLER_H */
