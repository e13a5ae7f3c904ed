/*
 * lvec_test.h - what the tests of the public API share: the short names of
 * the precision under test (lvec_short.h, -DLVEC_DOUBLE=0/1) and that
 * precision's literal and limits.
 */
#ifndef LVEC_TEST_H
#define LVEC_TEST_H

#include <float.h>

#include "lvec_short.h"

#if LVEC_DOUBLE
#define LVEC_R(x) (x)
#define LVEC_EPS DBL_EPSILON
#define LVEC_REAL_MAX DBL_MAX
#define LVEC_REAL_MIN DBL_MIN
#else
#define LVEC_R(x) (x##f)
#define LVEC_EPS FLT_EPSILON
#define LVEC_REAL_MAX FLT_MAX
#define LVEC_REAL_MIN FLT_MIN
#endif

/* Special values from their bit patterns (no floating-point operation makes
 * them, so the tests run unchanged under floating-point traps). */
#if LVEC_DOUBLE
typedef uint64_t ubits;
#define BITS_NAN 0x7ff8000000000000ull
#define BITS_INF 0x7ff0000000000000ull
#define BITS_SIGN 0x8000000000000000ull
#define BITS_DENORM 0x0000000000000001ull
#else
typedef uint32_t ubits;
#define BITS_NAN 0x7fc00000u
#define BITS_INF 0x7f800000u
#define BITS_SIGN 0x80000000u
#define BITS_DENORM 0x00000001u
#endif

/** The real with the bit pattern b. */
static inline lvec_real from_bits(ubits b)
{
    lvec_real x;
    __builtin_memcpy(&x, &b, sizeof x);
    return x;
}

/** Telemetry of a state that must be valid (the test fails otherwise). */
static inline lvec_diagnostics lvec_test_diag(const lvec_state *st)
{
    lvec_diagnostics d;
    if (lvec_diag(st, &d) != LVEC_OK) {
        __builtin_memset(&d, 0xFF, sizeof d); /* NaN fields: every comparison then fails */
    }
    return d;
}

#endif
