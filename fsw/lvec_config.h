/*
 * lvec_config.h - every build option of the lvec flight module, in one place.
 *
 * Options (define on the compiler command line, e.g. -DLVEC_DOUBLE=1):
 *
 *   LVEC_DOUBLE        0 (default): the module computes in IEEE-754 binary32
 *                      (float). This is the flight configuration for FPUs with
 *                      single precision only (Cortex-M4F, RV32IMF).
 *                      1: the module computes in binary64 (double). Use it on
 *                      targets with a double FPU, or as the host reference.
 *                      The two builds export different symbol names (suffix
 *                      _f32 / _f64, see LVEC_SYM), so both can be linked into
 *                      one program, as the host CLI does.
 *
 *   LVEC_KEPLER_ITER   Number of Kepler-equation iterations; fixed, not
 *                      convergence-tested. Default chosen from the measured
 *                      worst case over 0 <= e <= 0.99 (see lvec_kepler.c).
 *
 *   LVEC_AGM_ITER      Number of arithmetic-geometric-mean steps for the
 *                      complete elliptic integrals; fixed. Default covers
 *                      1 - m down to the smallest normal number of the build.
 *
 * Nothing else is configurable at compile time. Run-time settings (tolerances)
 * live in lvec_config_t (lvec.h).
 *
 * This header includes only <stdint.h>, <stddef.h>, <stdbool.h>, <float.h>.
 */
#ifndef LVEC_CONFIG_H
#define LVEC_CONFIG_H

#include <float.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifndef LVEC_DOUBLE
#define LVEC_DOUBLE 0
#endif

#if LVEC_DOUBLE
typedef double lvec_real;
/** Literal of the build's precision: LVEC_R(0.5) is 0.5 or 0.5f. */
#define LVEC_R(x) (x)
/** Symbol of the build's precision: LVEC_SYM(lvec_init) is lvec_init_f64. */
#define LVEC_SYM(name) name##_f64
#define LVEC_EPS DBL_EPSILON
#define LVEC_REAL_MAX DBL_MAX
#define LVEC_REAL_MIN DBL_MIN
#define LVEC_PRECISION_ID 64u
#else
typedef float lvec_real;
#define LVEC_R(x) (x##f)
#define LVEC_SYM(name) name##_f32
#define LVEC_EPS FLT_EPSILON
#define LVEC_REAL_MAX FLT_MAX
#define LVEC_REAL_MIN FLT_MIN
#define LVEC_PRECISION_ID 32u
#endif

#ifndef LVEC_KEPLER_ITER
/* Measured (test/test_kepler.c, docs/math.md): from Mikkola's starter float
   reaches its floor in 1, double needs 2. */
#if LVEC_DOUBLE
#define LVEC_KEPLER_ITER 2
#else
#define LVEC_KEPLER_ITER 1
#endif
#endif

#ifndef LVEC_AGM_ITER
/* Measured need down to 1 - m = smallest normal: 8 (binary32), 12 (binary64);
 * one spare step each (tools/agm_iter.sh, fsw/lvec_ellip.c). */
#if LVEC_DOUBLE
#define LVEC_AGM_ITER 13
#else
#define LVEC_AGM_ITER 9
#endif
#endif

#endif /* LVEC_CONFIG_H */
