/*
 * orbit/phase.c - orbital phase from integer time, in fixed point.
 *
 * Method: rate = rate_hi 2^-64 + rate_lo 2^-128 [rev/ms]. For u = |dt| [ms],
 *   u * rate * 2^64 = u * rate_hi + (u * rate_lo) >> 64
 * is a 128-bit integer whose high word counts whole revolutions and whose
 * low word is the fraction of a revolution in Q0.64. The products are
 * formed from 32-bit halves (portable C99, no __int128), so the result is
 * exact up to the truncation of (u * rate_lo) >> 64, formed without its
 * lowest partial product: < 3 x 2^-64 rev (1.0e-18 rad) for any u.
 * The error of the phase is therefore that of the rate itself (one rounding
 * of the build's precision, relative), times the number of revolutions.
 * Cost: 7 32x32->64 multiplies (UMULL / MUL+MULHU), no loops, no division.
 *
 * Turns (lvec_turn_q64, lvec_turn_frac): the one way the module accumulates
 * a phase over whole orbits. A rate of turns per orbit f (the rotation of l
 * in the Sun-line frame, the a1 solution's period) is held as its fractional
 * part in Q0.64; over dN orbits the phase gained is frac(dN f), formed as
 * the exact product dN * f mod 2^64. So a prediction N orbits from the anchor
 * carries no rounding that grows with N, and l is continuous across
 * aphelion, where dN steps by one and the in-orbit phase by -2 pi.
 *
 * The rate from an integer period (lvec_phase_rate_period) is the exact
 * floor(1e6 2^128 / P): two 128/64 schoolbook divisions in base 2^32 of
 * the normalised divisor, whose quotient digits come from 32-bit divisions
 * only (div64_32: one UDIV instruction each on ARMv7-M and RV32M, no libgcc
 * 64-bit division).
 */

/* 2^64 as a real, exact in both precisions. */
#define TWO64 LVEC_R(18446744073709551616.0)
/* 2^-32, 2^-64 (exact). */
#define TWOM32 LVEC_R(2.3283064365386962890625e-10)
#define TWOM64 LVEC_R(5.42101086242752217003726400434970855712890625e-20)

/* 32 x 32 -> 64 bit product (one UMULL on ARMv7-M, MUL + MULHU on RV32). */
static LVEC_FLAT uint64_t mul32(uint32_t a, uint32_t b) { return (uint64_t)a * (uint64_t)b; }

/* 64 x 64 -> 128 bit unsigned product, *hi:*lo. */
static LVEC_FLAT void mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    const uint32_t a0 = (uint32_t)a, a1 = (uint32_t)(a >> 32);
    const uint32_t b0 = (uint32_t)b, b1 = (uint32_t)(b >> 32);
    const uint64_t p00 = mul32(a0, b0), p01 = mul32(a0, b1), p10 = mul32(a1, b0);
    const uint64_t mid = (p00 >> 32) + (uint32_t)p01 + (uint32_t)p10;
    *lo = (mid << 32) | (uint32_t)p00;
    *hi = mul32(a1, b1) + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

/* One quotient digit of base 2^16 long division: floor(n / v) for a
 * normalised 32-bit v (bit 31 set) and a true n = nh 2^16 + nl < v 2^16
 * (nh < v, nl < 2^16), and the remainder n - q v < v in *rem. The digit is
 * estimated from v's top half by one 32-bit division and corrected at most
 * twice (Knuth's algorithm D); n - q v is formed modulo 2^32, its true
 * value being below v. */
static uint32_t div_digit16(uint32_t nh, uint32_t nl, uint32_t v, uint32_t *rem)
{
    const uint32_t vh = v >> 16, vl = v & 0xFFFFu;
    uint32_t q = nh / vh, r = nh - q * vh;
    int k;
    for (k = 0; k < 2; k++) { /* bound: Knuth D needs at most two corrections */
        if (q >= 0x10000u || q * vl > ((r << 16) | nl)) {
            q -= 1u;
            r += vh;
            if (r < 0x10000u) {
                continue;
            }
        }
        break;
    }
    *rem = ((nh << 16) | nl) - q * v;
    return q;
}

/* floor((u1 2^32 + u0) / v) for a normalised 32-bit v (bit 31 set) and
 * u1 < v (the quotient fits 32 bits), by two base-2^16 digits; the
 * remainder in *rem. */
static uint32_t div64_32(uint32_t u1, uint32_t u0, uint32_t v, uint32_t *rem)
{
    uint32_t r;
    const uint32_t qh = div_digit16(u1, u0 >> 16, v, &r);
    const uint32_t ql = div_digit16(r, u0 & 0xFFFFu, v, rem);
    return (qh << 16) | ql;
}

/* floor(r / v1) and r - q v1 for a normalised 32-bit v1 and r < (v1 + 1)
 * 2^32 (the running remainder of div128_64, below v): a 64/32 division
 * without libgcc. r's high word is at most v1; at v1 the quotient is
 * 2^32 + floor(r_lo / v1), one 32-bit division. */
static uint64_t div_est(uint64_t r, uint32_t v1, uint64_t *rh)
{
    const uint32_t r1 = (uint32_t)(r >> 32), r0 = (uint32_t)r;
    uint32_t rm;
    uint64_t q;
    if (r1 >= v1) {
        q = ((uint64_t)1u << 32) + (uint64_t)(r0 / v1);
        rm = r0 % v1;
    } else {
        q = div64_32(r1, r0, v1, &rm);
    }
    *rh = rm;
    return q;
}

/* (u1 2^64 + u0) / v for a normalised v (bit 63 set) and u1 < v: the 64-bit
 * quotient, and the remainder in *rem. Schoolbook division in base 2^32
 * (Knuth's algorithm D with two quotient digits): each digit is estimated
 * from the top digit of v (div_est) and corrected at most twice.
 * Differences are formed modulo 2^64: the true values are below v < 2^64. */
static uint64_t div128_64(uint64_t u1, uint64_t u0, uint64_t v, uint64_t *rem)
{
    const uint64_t base = (uint64_t)1u << 32;
    const uint64_t v1 = v >> 32, v0 = (uint32_t)v;
    const uint64_t ud[2] = {u0 >> 32, (uint32_t)u0}; /* next digits of the dividend */
    uint64_t r = u1, q = 0u;
    int d, k;
    for (d = 0; d < 2; d++) { /* bound: two quotient digits */
        uint64_t rh;
        uint64_t qh = div_est(r, (uint32_t)v1, &rh);
        for (k = 0; k < 2; k++) { /* bound: Knuth D needs at most two corrections */
            if (qh >= base || qh * v0 > ((rh << 32) | ud[d])) {
                qh -= 1u;
                rh += v1;
                if (rh < base) {
                    continue;
                }
            }
            break;
        }
        r = ((r << 32) | ud[d]) - qh * v;
        q = (q << 32) | qh;
    }
    *rem = r;
    return q;
}

static bool lvec_phase_rate(lvec_real n_rev_ms, uint64_t *rate_hi, uint64_t *rate_lo)
{
    lvec_real x, r;
    uint64_t hi, lo;
    if (!(n_rev_ms > LVEC_R(0.0)) || !(n_rev_ms < LVEC_R(1.0))) {
        return false;
    }
    x = n_rev_ms * TWO64;             /* in (0, 2^64), exact scaling */
    hi = (uint64_t)x;                 /* floor: x > 0 */
    r = x - (lvec_real)hi;            /* exact: hi is x truncated, representable */
    if (r < LVEC_R(0.0)) {            /* LCOV_EXCL_BR_LINE: defensive, unreachable; (lvec_real)hi rounded up past x */
        hi -= 1u;
        r = x - (lvec_real)hi;
    }
    r = r * TWO64;
    lo = (r >= TWO64) ? UINT64_MAX : (uint64_t)r; /* LCOV_EXCL_BR_LINE: defensive, unreachable (docs/robustness.md) */
    if (hi == 0u && lo == 0u) {
        return false;
    }
    *rate_hi = hi;
    *rate_lo = lo;
    return true;
}

static bool lvec_phase_rate_period(uint64_t period_ns, uint64_t *rate_hi, uint64_t *rate_lo)
{
    uint64_t v, n, r;
    int sh;
    if (period_ns <= 1000000u || period_ns > ((uint64_t)1u << 62)) {
        return false;
    }
    /* 1e6 2^128 / P = (1e6 2^sh) 2^128 / (P 2^sh), the divisor normalised */
    sh = __builtin_clzll(period_ns); /* 1..43 */
    v = period_ns << sh;
    n = (uint64_t)1000000u << sh; /* < v: 1 ms over the period < 1 */
    *rate_hi = div128_64(n, 0u, v, &r);
    *rate_lo = div128_64(r, 0u, v, &r);
    return true;
}

/* u rate 2^64 for u = |dt| [ms] >= 0: the whole revolutions into *whole and
 * the fraction of one (Q0.64) returned (lvec_phase_at and lvec_phase_frac;
 * inline, so a caller that drops *whole does not form its products). */
static LVEC_FLAT uint64_t lvec_phase_mul(uint64_t rate_hi, uint64_t rate_lo, uint64_t u, uint64_t *whole)
{
    const uint32_t u0 = (uint32_t)u, u1 = (uint32_t)(u >> 32);
    const uint32_t g0 = (uint32_t)rate_lo, g1 = (uint32_t)(rate_lo >> 32);
    uint64_t ph, pl, frac;
    mul64(u, rate_hi, &ph, &pl);
    /* (u rate_lo) >> 64 without u0 g0 and the carries below 2^64: at most two
     * units of 2^-64 rev short (three in all, with the truncation) */
    frac = pl + (mul32(u1, g1) + (mul32(u0, g1) >> 32) + (mul32(u1, g0) >> 32));
    *whole = ph + ((frac < pl) ? 1u : 0u);
    return frac;
}

static LVEC_HOT void lvec_phase_at(uint64_t rate_hi, uint64_t rate_lo, int64_t dt, int64_t *rev,
                                   uint64_t *frac_q64)
{
    const uint64_t u = (dt < 0) ? ((uint64_t)0u - (uint64_t)dt) : (uint64_t)dt;
    uint64_t whole;
    uint64_t frac = lvec_phase_mul(rate_hi, rate_lo, u, &whole);
    if (dt < 0) {
        /* -(whole + frac 2^-64) = -(whole + 1) + (2^64 - frac) 2^-64 */
        if (frac != 0u) {
            whole += 1u;
            frac = (uint64_t)0u - frac;
        }
        *rev = ((frac >= ((uint64_t)1u << 63)) ? 1 : 0) - (int64_t)whole;
    } else {
        *rev = (int64_t)whole + ((frac >= ((uint64_t)1u << 63)) ? 1 : 0);
    }
    *frac_q64 = frac;
}

#if LVEC_WITH_ATTITUDE
/* The fraction of lvec_phase_at alone (Q0.64, the same bits): a phase whose
 * whole turns nobody reads (the attitude's). A rate without a low word (in
 * float every rate of 2^-40 turn/ms or more: lvec_phase_rate's x is then an
 * integer) takes the low word of u rate_hi alone, the same bits. */
static LVEC_HOT uint64_t lvec_phase_frac(uint64_t rate_hi, uint64_t rate_lo, int64_t dt)
{
    const uint64_t u = (dt < 0) ? ((uint64_t)0u - (uint64_t)dt) : (uint64_t)dt;
    uint64_t whole;
    const uint64_t frac = (rate_lo == 0u) ? u * rate_hi : lvec_phase_mul(rate_hi, rate_lo, u, &whole);
    return (dt < 0) ? (uint64_t)0u - frac : frac;
}
#endif

/* The signed Q0.64 fraction q as turns in [-1/2, 1/2), full relative
 * precision near 0 in both precisions (both words: near perihelion, small
 * M, the low word carries the relative precision high eccentricity needs). */
static lvec_real lvec_q64_turns(uint64_t q)
{
    const bool neg = q >= ((uint64_t)1u << 63);
    const uint64_t m = neg ? ((uint64_t)0u - q) : q; /* |q| in Q0.64, <= 2^63 */
    const lvec_real f = (lvec_real)(uint32_t)(m >> 32) * TWOM32 +
                        (lvec_real)(uint32_t)(m & 0xffffffffu) * TWOM64;
    return neg ? -f : f;
}

/* 2 pi frac [rad] in [-pi, pi] of a Q0.64 fraction. */
static lvec_real lvec_phase_angle(uint64_t frac_q64)
{
    return lvec_q64_turns(frac_q64) * LVEC_R(6.28318530717958647692528676655900577);
}

static bool lvec_time_diff(int64_t a, int64_t b, int64_t *d)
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

/* Q0.64 fraction of f turns (f >= 0 finite, f < 2^31): frac(f) exactly to
 * 2^-64 (f - trunc f is exact; the two 32-bit words are exact products). */
static uint64_t lvec_turn_q64(lvec_real f)
{
    const lvec_real fr = f - (lvec_real)(int32_t)f; /* exact, in [0, 1) */
    const lvec_real hi_r = fr * LVEC_R(4294967296.0);
    const uint32_t hi = (uint32_t)hi_r;
    const uint32_t lo = (uint32_t)((hi_r - (lvec_real)hi) * LVEC_R(4294967296.0));
    return ((uint64_t)hi << 32) | (uint64_t)lo;
}

/* The signed Q0.64 fraction q as turns in [-1/2, 1/2) to an absolute 2^-32
 * turn (1.5e-9 rad): a phase that is used as an angle of order one, whose
 * own rounding in float (6e-8 relative) is far coarser, keeps the high word
 * only in the float build (one conversion); the double build both words
 * (lvec_q64_turns, exact to rounding). */
static LVEC_HOT lvec_real lvec_q64_turns_abs(uint64_t q)
{
#if LVEC_DOUBLE
    return lvec_q64_turns(q);
#else
    const uint32_t hi = (uint32_t)(q >> 32);
    /* the high word as a signed count of 2^-32 turns (two's complement, no
     * implementation-defined conversion) */
    const int32_t sh = (hi >= 0x80000000u) ? (-(int32_t)(~hi) - 1) : (int32_t)hi;
    return (lvec_real)sh * TWOM32;
#endif
}

#if LVEC_WITH_ATTITUDE
/* 2 pi frac [rad] in [-pi, pi] of a Q0.64 fraction, to the absolute
 * precision of lvec_q64_turns_abs (the attitude's phases). */
static LVEC_HOT lvec_real lvec_phase_angle_abs(uint64_t frac_q64)
{
    return lvec_q64_turns_abs(frac_q64) * LVEC_2PI;
}

/* sin and cos of the angle 2 pi f of a Q0.64 fraction f of a turn: the
 * nearest quarter turn k from the top bits, the remainder f - k/4 exact in
 * integers, so the reduction carries no error (lvec_sincos's step 2 is
 * that remainder times 2 pi, one rounding, to lvec_q64_turns_abs) and
 * lvec_sincos's kernel does the rest. Error: the kernel's, plus 2^-32 turn
 * absolute in float. */
static LVEC_HOT void lvec_sincos_turn(uint64_t f, lvec_real *s, lvec_real *c)
{
    const uint64_t k = (f + ((uint64_t)1u << 61)) >> 62; /* mod 2^64: 0 .. 3 */
    const uint64_t t = f - (k << 62);                      /* in [-1/8, 1/8) turn, two's complement */
    lvec_sincos_red(lvec_q64_turns_abs(t) * LVEC_2PI, NULL, (int32_t)k, s, c);
}
#endif

/* frac(dN f) in turns, in [-1/2, 1/2), for f given as lvec_turn_q64(f):
 * the product is exact modulo whole turns (mod 2^64: whole turns drop out),
 * to lvec_q64_turns_abs (an absolute 2^-32 turn is far below the float
 * build's phase rounding). */
static LVEC_HOT lvec_real lvec_turn_frac(int32_t dN, uint64_t f_q64)
{
    return lvec_q64_turns_abs((uint64_t)(int64_t)dN * f_q64);
}
