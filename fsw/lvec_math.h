/*
 * lvec_math.h - in-house math kernels of the flight module (no libm).
 * Internal: not part of the public API. One kernel per .c file.
 * Every kernel: no loops (or a fixed, documented bound), no state, no
 * float->double promotion in the float build. The maximum error of each,
 * measured against host libm over a dense sweep, is in its .c file header
 * and in docs/footprint.md; test/test_math.c enforces it.
 */
#ifndef LVEC_MATH_H
#define LVEC_MATH_H

#include "lvec_config.h"

#define LVEC_PI LVEC_R(3.14159265358979323846)
#define LVEC_2PI LVEC_R(6.28318530717958647693)
#define LVEC_PI_2 LVEC_R(1.57079632679489661923)

#define lvec_sincos LVEC_SYM(lvec_sincos)
#define lvec_atan2 LVEC_SYM(lvec_atan2)
#define lvec_atan2_hp LVEC_SYM(lvec_atan2_hp)
#define lvec_asin LVEC_SYM(lvec_asin)
#define lvec_acos LVEC_SYM(lvec_acos)
#define lvec_wrap_pi LVEC_SYM(lvec_wrap_pi)

/** sin and cos of x [rad]. Documented accuracy for |x| <= LVEC_SINCOS_XMAX. */
void lvec_sincos(lvec_real x, lvec_real *s, lvec_real *c);
#if LVEC_DOUBLE
#define LVEC_SINCOS_XMAX LVEC_R(1.0e6)
#else
#define LVEC_SINCOS_XMAX LVEC_R(1.0e4)
#endif

/** atan2(y, x) in [-pi, pi]; atan2(0, 0) = 0. Finite for finite inputs. */
lvec_real lvec_atan2(lvec_real y, lvec_real x);

/** atan2(y, x) for the upper half plane, in [0, pi]: y >= 0 (not -0 with x < 0
    intended as -pi), |x|, y <= LVEC_ATAN2_HP_MAX. Same accuracy as lvec_atan2,
    a few instructions less (no sign of y, no overflow guard). */
lvec_real lvec_atan2_hp(lvec_real y, lvec_real x);
#define LVEC_ATAN2_HP_MAX (LVEC_REAL_MAX * LVEC_R(0.25))

/** asin(x), acos(x) for x in [-1, 1]; x outside is clamped. */
lvec_real lvec_asin(lvec_real x);
lvec_real lvec_acos(lvec_real x);

/** x wrapped to [-pi, pi), for |x| <= LVEC_SINCOS_XMAX. */
lvec_real lvec_wrap_pi(lvec_real x);

/** GCC builtin of the build's precision: __builtin_sqrt or __builtin_sqrtf
    (inline instructions, never a libm call with -fno-math-errno). */
#if LVEC_DOUBLE
#define LVEC_BUILTIN(fn) __builtin_##fn
#else
#define LVEC_BUILTIN(fn) __builtin_##fn##f
#endif

/** Square root: the hardware instruction where there is one. Build with
    -fno-math-errno: otherwise GCC adds, for negative arguments, a call to
    libm's sqrtf/sqrt (to set errno) next to the instruction. */
static inline lvec_real lvec_sqrt(lvec_real x) { return LVEC_BUILTIN(sqrt)(x); }

/** True when x is neither NaN nor +-Inf. By the exponent bits, so that no
    input raises a floating-point exception (a comparison would, for a
    signalling NaN, even x == x). */
static inline bool lvec_finite(lvec_real x)
{
#if LVEC_DOUBLE
    uint64_t u;
    __builtin_memcpy(&u, &x, sizeof u);
    return ((u >> 52) & 0x7FFu) != 0x7FFu;
#else
    uint32_t u;
    __builtin_memcpy(&u, &x, sizeof u);
    return ((u >> 23) & 0xFFu) != 0xFFu;
#endif
}

/** |x| (the sign bit cleared: one instruction with an FPU; |-0| = +0). */
static inline lvec_real lvec_abs(lvec_real x) { return LVEC_BUILTIN(fabs)(x); }

#endif /* LVEC_MATH_H */
