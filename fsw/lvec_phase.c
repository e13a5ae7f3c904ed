/*
 * lvec_phase.c - orbital phase from integer time, in fixed point.
 *
 * Method: rate = rate_hi 2^-64 + rate_lo 2^-128 [rev/ms]. For u = |dt| [ms],
 *   u * rate * 2^64 = u * rate_hi + (u * rate_lo) >> 64
 * is a 128-bit integer whose high word counts whole revolutions and whose
 * low word is the fraction of a revolution in Q0.64. The products are
 * formed from 32-bit halves (portable C99, no __int128), so the result is
 * exact up to the truncation of (u * rate_lo) >> 64 (< 2^-64 rev).
 * The error of the phase is therefore that of the rate itself (one rounding
 * of the build's precision, relative), times the number of revolutions.
 * Cost: 6 32x32->64 multiplies, no loops, no division.
 */
#include "lvec_phase.h"

/* 2^64 as a real, exact in both precisions. */
#define TWO64 LVEC_R(18446744073709551616.0)
/* 2^-32, 2^-64 (exact). */
#define TWOM32 LVEC_R(2.3283064365386962890625e-10)
#define TWOM64 LVEC_R(5.42101086242752217003726400434970855712890625e-20)

/* 64 x 64 -> 128 bit unsigned product, *hi:*lo. */
static void mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    uint64_t a0 = a & 0xffffffffu, a1 = a >> 32;
    uint64_t b0 = b & 0xffffffffu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    *lo = (mid << 32) | (p00 & 0xffffffffu);
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

bool lvec_phase_rate(lvec_real n_rev_ms, uint64_t *rate_hi, uint64_t *rate_lo)
{
    lvec_real x, r;
    uint64_t hi, lo;
    if (!(n_rev_ms > LVEC_R(0.0)) || !(n_rev_ms < LVEC_R(1.0))) {
        return false;
    }
    x = n_rev_ms * TWO64;             /* in (0, 2^64), exact scaling */
    hi = (uint64_t)x;                 /* floor: x > 0 */
    r = x - (lvec_real)hi;            /* exact: hi is x truncated, representable */
    if (r < LVEC_R(0.0)) {            /* (lvec_real)hi rounded up past x */
        hi -= 1u;
        r = x - (lvec_real)hi;
    }
    r = r * TWO64;
    lo = (r >= TWO64) ? UINT64_MAX : (uint64_t)r;
    if (hi == 0u && lo == 0u) {
        return false;
    }
    *rate_hi = hi;
    *rate_lo = lo;
    return true;
}

bool lvec_phase_rate_period(uint64_t period_ns, uint64_t *rate_hi, uint64_t *rate_lo)
{
    uint64_t r = 1000000u, hi = 0u, lo = 0u; /* 1 ms in ns over the period */
    int i;
    if (period_ns <= 1000000u || period_ns > ((uint64_t)1u << 62)) {
        return false;
    }
    for (i = 0; i < 128; i++) { /* bound: 128 quotient bits */
        uint64_t bit;
        r <<= 1; /* r < 2 period_ns <= 2^63 */
        bit = (r >= period_ns) ? 1u : 0u;
        if (bit != 0u) {
            r -= period_ns;
        }
        hi = (hi << 1) | (lo >> 63);
        lo = (lo << 1) | bit;
    }
    *rate_hi = hi;
    *rate_lo = lo;
    return true;
}

void lvec_phase_at(uint64_t rate_hi, uint64_t rate_lo, int64_t dt, int64_t *rev,
                   uint64_t *frac_q64)
{
    uint64_t u = (dt < 0) ? (uint64_t)(-dt) : (uint64_t)dt;
    uint64_t ph, pl, qh, ql, whole, frac;
    mul64(u, rate_hi, &ph, &pl);
    mul64(u, rate_lo, &qh, &ql);
    (void)ql;
    frac = pl + qh;
    whole = ph + ((frac < pl) ? 1u : 0u);
    if (dt < 0) {
        /* -(whole + frac 2^-64) = -(whole + 1) + (2^64 - frac) 2^-64 */
        if (frac != 0u) {
            whole += 1u;
            frac = (uint64_t)0u - frac;
        }
        if (frac >= ((uint64_t)1u << 63)) {
            *rev = -(int64_t)whole + 1;
        } else {
            *rev = -(int64_t)whole;
        }
    } else {
        *rev = (int64_t)whole + ((frac >= ((uint64_t)1u << 63)) ? 1 : 0);
    }
    *frac_q64 = frac;
}

lvec_real lvec_phase_angle(uint64_t frac_q64)
{
    bool neg = frac_q64 >= ((uint64_t)1u << 63);
    uint64_t m = neg ? ((uint64_t)0u - frac_q64) : frac_q64; /* |frac| in Q0.64, <= 2^63 */
    /* both words in both precisions: near perihelion (small M) the low word
     * carries the relative precision that high eccentricity needs */
    lvec_real f = (lvec_real)(uint32_t)(m >> 32) * TWOM32 +
                  (lvec_real)(uint32_t)(m & 0xffffffffu) * TWOM64;
    f *= LVEC_R(6.28318530717958647692528676655900577);
    return neg ? -f : f;
}

bool lvec_time_diff(int64_t a, int64_t b, int64_t *d)
{
    if ((b > 0 && a < INT64_MIN + b) || (b < 0 && a > INT64_MAX + b)) {
        return false;
    }
    if (a - b == INT64_MIN) {
        return false;
    }
    *d = a - b;
    return true;
}
