/*
 * lvec_config.h - every build option of the lvec flight module, in one place.
 * Define an option on the compiler command line (-DLVEC_WITH_A1=0) for every
 * file that includes lvec.h, the module's files included: the public sizes
 * depend on it.
 *
 *   LVEC_WITH_A1       1 (default): the exact solution with the torque's
 *                      a1 cos(eps) term is built in (fsw/model/a1.c, the
 *                      Jacobi kernels, its state block).
 *                      0: neither its code nor its bytes are built; a
 *                      configuration with a1 != 0 is refused with
 *                      LVEC_E_UNSUPPORTED. Saves about 3 KiB of .text and
 *                      the a1 block of the state (docs/footprint.md).
 *
 * Precision is not an option: fsw/lvec_f32.c builds the float module
 * (lvec_f32_*), fsw/lvec_f64.c the double one (lvec_f64_*); compile either or
 * both (docs/interface.md, "Precision and names").
 *
 * Fixed iteration counts (measured, not tuning knobs: each is the smallest
 * count that reaches the precision's floor over the module's domain; changing
 * one needs the measurement in the named file repeated):
 *   LVEC_KEPLER_ITER_F32/_F64   Kepler corrections      (fsw/orbit/kepler.c)
 *   LVEC_AGM_ITER_F32/_F64      AGM steps of K, E       (fsw/math/ellip.c)
 *   LVEC_JACOBI_ITER_F32/_F64   Landen steps of sn, cn  (fsw/math/jacobi.c)
 *   LVEC_A1_BISECT_F32/_F64     bisection steps a root  (fsw/model/a1.c)
 *   LVEC_EIG_SWEEPS_F32/_F64    Jacobi sweeps of the inertia tensor (fsw/math/eigsym3.c)
 *
 * This header includes nothing.
 */
#ifndef LVEC_CONFIG_H
#define LVEC_CONFIG_H

#ifndef LVEC_WITH_A1
#define LVEC_WITH_A1 1
#endif

#define LVEC_KEPLER_ITER_F32 1
#define LVEC_KEPLER_ITER_F64 2
#define LVEC_AGM_ITER_F32 9
#define LVEC_AGM_ITER_F64 13
#define LVEC_JACOBI_ITER_F32 8
#define LVEC_JACOBI_ITER_F64 12
#define LVEC_A1_BISECT_F32 27
#define LVEC_A1_BISECT_F64 56
/* 4 sweeps reach the rounding floor in both precisions (test/test_eigsym3.c);
 * the fifth is margin */
#define LVEC_EIG_SWEEPS_F32 5
#define LVEC_EIG_SWEEPS_F64 5

#endif /* LVEC_CONFIG_H */
