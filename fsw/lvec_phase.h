/*
 * lvec_phase.h - orbital phase from integer time, in fixed point.
 * Internal.
 *
 * The mean motion is held as a 128-bit fixed-point number of revolutions
 * per millisecond (rate_hi 2^-64 + rate_lo 2^-128). The phase at a time
 * difference dt [ms] is dt * rate, formed exactly in integer arithmetic
 * (modulo whole revolutions, which are counted), so the mean anomaly keeps
 * full precision at any mission time, in the float build as well.
 */
#ifndef LVEC_PHASE_H
#define LVEC_PHASE_H

#include "lvec_config.h"

#define lvec_phase_rate LVEC_SYM(lvec_phase_rate)
#define lvec_phase_at LVEC_SYM(lvec_phase_at)
#define lvec_phase_angle LVEC_SYM(lvec_phase_angle)
#define lvec_time_diff LVEC_SYM(lvec_time_diff)

/** Fixed-point rate from n_rev_ms [rev/ms], 0 < n_rev_ms < 1. False if outside. */
bool lvec_phase_rate(lvec_real n_rev_ms, uint64_t *rate_hi, uint64_t *rate_lo);

/**
 * Fixed-point rate 1e6 / period_ns [rev/ms] for 1e6 < period_ns <= 2^62,
 * exact to 2^-128 (the floor; schoolbook division). False if outside.
 */
#define lvec_phase_rate_period LVEC_SYM(lvec_phase_rate_period)
bool lvec_phase_rate_period(uint64_t period_ns, uint64_t *rate_hi, uint64_t *rate_lo);

/**
 * Phase at dt [ms]: dt * rate = rev + frac, rev an integer, frac in
 * [-1/2, 1/2) revolution, returned as a Q0.64 two's-complement fraction
 * (frac_q64 = frac * 2^64 mod 2^64). dt must not be INT64_MIN.
 */
void lvec_phase_at(uint64_t rate_hi, uint64_t rate_lo, int64_t dt, int64_t *rev,
                   uint64_t *frac_q64);

/** 2 pi frac [rad] in [-pi, pi), full relative precision near 0. */
lvec_real lvec_phase_angle(uint64_t frac_q64);

/** *d = a - b; false (d untouched) if it would overflow int64 or equal INT64_MIN. */
bool lvec_time_diff(int64_t a, int64_t b, int64_t *d);

#endif /* LVEC_PHASE_H */
