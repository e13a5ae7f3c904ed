/*
 * lvec_internal.h - what every file of the module shares: the precision's
 * constants, the public names of this build, the domain as reals, and the
 * small inline helpers (finite, abs, sqrt, wrap). Internal.
 *
 * The module is one translation unit per precision (fsw/lvec_module.c,
 * included by fsw/lvec_f32.c and fsw/lvec_f64.c): every function below and
 * in the concept files is static, so each keeps its own name in a debugger
 * and in the map file, and only the lvec_f32_* / lvec_f64_* calls of lvec.h
 * are exported.
 */
#ifndef LVEC_INTERNAL_H
#define LVEC_INTERNAL_H

#ifndef LVEC_MODULE
#error "lvec: compile fsw/lvec_f32.c or fsw/lvec_f64.c (the module's files are parts of those)"
#endif

#include <float.h>
#include <limits.h>

#include "lvec_short.h"

/* ---- the precision ------------------------------------------------------- */
#if LVEC_DOUBLE
/** Literal of the build's precision: LVEC_R(0.5) is 0.5 or 0.5f. */
#define LVEC_R(x) (x)
#define LVEC_EPS DBL_EPSILON
#define LVEC_REAL_MAX DBL_MAX
#define LVEC_REAL_MIN DBL_MIN
#define LVEC_PRECISION_ID 64u
#define LVEC_KEPLER_ITER LVEC_KEPLER_ITER_F64
#define LVEC_EIG_SWEEPS LVEC_EIG_SWEEPS_F64
#define LVEC_AGM_ITER LVEC_AGM_ITER_F64
#define LVEC_JACOBI_ITER LVEC_JACOBI_ITER_F64
#define LVEC_A1_BISECT LVEC_A1_BISECT_F64
#define LVEC_THETA_TERMS LVEC_THETA_TERMS_F64
#else
#define LVEC_R(x) (x##f)
#define LVEC_EPS FLT_EPSILON
#define LVEC_REAL_MAX FLT_MAX
#define LVEC_REAL_MIN FLT_MIN
#define LVEC_PRECISION_ID 32u
#define LVEC_KEPLER_ITER LVEC_KEPLER_ITER_F32
#define LVEC_EIG_SWEEPS LVEC_EIG_SWEEPS_F32
#define LVEC_AGM_ITER LVEC_AGM_ITER_F32
#define LVEC_JACOBI_ITER LVEC_JACOBI_ITER_F32
#define LVEC_A1_BISECT LVEC_A1_BISECT_F32
#define LVEC_THETA_TERMS LVEC_THETA_TERMS_F32
#endif

/** The definition of a public call of this precision: LVEC_API(predict) is
 *  lvec_f32_predict in fsw/lvec_f32.c and lvec_f64_predict in lvec_f64.c
 *  (declared, with that name, in lvec.h). A test program that includes the
 *  module next to the library to reach its static kernels (test/bench/
 *  bench_kern.c) defines LVEC_API first, to give its copy other names. */
#ifndef LVEC_API
#define LVEC_API(name) LVEC_PREC_(name)
#endif

/** A domain limit of lvec_fields.h (a double literal) in this precision. */
#define LVEC_DOM(x) ((lvec_real)(x))
/** The largest real below x (x a power of two): the upper end of [0, x). */
#define LVEC_BELOW(x) ((x) - (x) * ((double)LVEC_EPS / 2.0))

/** 1 / (2 pi 1000): [rev/ms] per [rad/s] */
#define REV_MS_PER_RAD_S LVEC_R(1.59154943091895335768883763372514362e-4)

#define LVEC_PI LVEC_R(3.14159265358979323846)
#define LVEC_2PI LVEC_R(6.28318530717958647693)
#define LVEC_PI_2 LVEC_R(1.57079632679489661923)

/** Compile-time assertion (C99): a negative array size fails the build. */
#ifndef LVEC_STATIC_ASSERT
#define LVEC_STATIC_ASSERT(name, cond) typedef char lvec_assert_##name[(cond) ? 1 : -1]
#endif

/** A state block is reached through a cast of the caller's storage
 *  (docs/misra-deviations.md, rule 11.3): may_alias tells the compiler that
 *  this type may alias the storage's type. */
#define LVEC_MAY_ALIAS __attribute__((__may_alias__))

/** A function on the prediction path: inlined into its callers where the
 *  build optimises for speed (-O2: the instruction counts of docs/
 *  footprint.md), an ordinary function where it optimises for size (-Os)
 *  and where it does not optimise (-O0: a debugger steps through it, and
 *  coverage counts its branches once, not once per call site). */
#if defined(__OPTIMIZE__) && !defined(__OPTIMIZE_SIZE__)
#define LVEC_HOT inline __attribute__((__always_inline__))
#else
#define LVEC_HOT
#endif

/** A small step of the prediction path inlined wherever the build optimises,
 *  for size too (-Os): its own frame, saved registers and return address
 *  would otherwise add to the predict family's stack (the 192 B bar of
 *  docs/footprint.md; at -Os the 64-bit phase product alone was a 24 B
 *  frame under the anomaly's). Not inlined at -O0. */
#if defined(__OPTIMIZE__)
#define LVEC_FLAT inline __attribute__((__always_inline__))
#else
#define LVEC_FLAT inline
#endif

/** A large step of a build (the polhode averages, the a1 plan): never
 *  inlined, so that its locals share the stack with its siblings' instead of
 *  adding to the caller's frame (the 512 B stack bar of docs/footprint.md). */
#define LVEC_COLD __attribute__((__noinline__))

/** The batch's Kepler stage over a block of times (api/batch.c): where GCC
 *  builds for an x86-64 host with optimisation for speed, its loop is
 *  compiled at -O3 with every call inlined into it and floating-point
 *  operations taken as non-trapping, so that the vectoriser turns the
 *  branches of the solver into selects and runs two (double) or four (float)
 *  lanes at once; the operations, and so the results, are those of one
 *  prediction, bit for bit (test/test_batch.c). Speculation raises no
 *  exception: both sides of each select are finite for every anomaly.
 *  Everywhere else (targets, -Os, clang, -O0) an ordinary function. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__OPTIMIZE__) &&       \
    !defined(__OPTIMIZE_SIZE__)
#define LVEC_LANES __attribute__((__optimize__("O3", "no-trapping-math"), __flatten__))
#else
#define LVEC_LANES
#endif

/** GCC builtin of the build's precision (__builtin_sqrt or __builtin_sqrtf):
 *  inline instructions, never a libm call, with -fno-math-errno. */
#if LVEC_DOUBLE
#define LVEC_BUILTIN(fn) __builtin_##fn
#else
#define LVEC_BUILTIN(fn) __builtin_##fn##f
#endif

/** Square root: the hardware instruction where there is one. Build with
 *  -fno-math-errno: otherwise GCC adds, for negative arguments, a call to
 *  libm's sqrtf/sqrt (to set errno) next to the instruction. */
static inline lvec_real lvec_sqrt(lvec_real x) { return LVEC_BUILTIN(sqrt)(x); }

/** |x| (the sign bit cleared; |-0| = +0). */
static inline lvec_real lvec_abs(lvec_real x) { return LVEC_BUILTIN(fabs)(x); }

/** True when x is neither NaN nor +-Inf, from the exponent bits, so that no
 *  input raises a floating-point exception (a comparison would, for a
 *  signalling NaN, even x == x). */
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

/** The one angle wrap of the module: x in [-3 pi, 3 pi) to [-pi, pi). */
static inline lvec_real lvec_wrap_pi(lvec_real x)
{
    if (x >= LVEC_PI) {
        return x - LVEC_2PI;
    }
    if (x < -LVEC_PI) {
        return x + LVEC_2PI;
    }
    return x;
}

/** True if v[0..n-1] are all finite (n <= 9 at every call site). */
static inline bool lvec_all_finite(const lvec_real *v, int n)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 9 */
        if (!lvec_finite(v[i])) {
            return false;
        }
    }
    return true;
}

/** True if |v[i]| <= m for i < n (v already finite; n <= 4 at every call site). */
static inline bool lvec_all_within(const lvec_real *v, int n, lvec_real m)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 4 */
        if (!(lvec_abs(v[i]) <= m)) {
            return false;
        }
    }
    return true;
}

/* Pointer to the first element of a field: &cfg->a0, or cfg->inertia_B. */
#define LVEC_FIRST_1(x) (&(x))
#define LVEC_FIRST_2(x) (&(x)[0])
#define LVEC_FIRST_3(x) (&(x)[0])
#define LVEC_FIRST(x, count) LVEC_FIRST_##count(x)

/* True if v[0..n-1] all lie in [lo, hi] (v finite). */
static inline bool lvec_in_range(const lvec_real *v, int n, lvec_real lo, lvec_real hi)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 3 */
        if (!(v[i] >= lo) || !(v[i] <= hi)) {
            return false;
        }
    }
    return true;
}

static inline lvec_real lvec_dot3(const lvec_real a[3], const lvec_real b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

#endif /* LVEC_INTERNAL_H */
