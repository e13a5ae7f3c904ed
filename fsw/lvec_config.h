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
 *   LVEC_WITH_BATCH    1 (default): lvec_f32/f64_predict_batch, the call of
 *                      many times for ground work (fsw/api/batch.c), is built.
 *                      0: it is not (about 650 B of .text at -Os on M4F);
 *                      a link with -ffunction-sections and --gc-sections
 *                      drops it anyway from a program that does not call it.
 *   LVEC_WITH_TENSOR   1 (default): any inertia tensor (cfg.inertia_off_B) and
 *                      torque axis (cfg.k_B) are taken: the build diagonalises
 *                      J (fsw/math/eigsym3.c) and works in its principal frame.
 *                      0: only principal body axes (inertia_off_B zero) and a
 *                      torque axis along a body axis (k_B zero, or +-x, +-y,
 *                      +-z) are taken, anything else is LVEC_E_UNSUPPORTED;
 *                      those inputs give bit-identical results in both
 *                      settings. Saves about 2 KiB of .text at -Os on M4F.
 *   LVEC_WITH_EST      1 (default): the derivatives lvec_f32/f64_predict_jac
 *                      and the on-board estimator lvec_f32/f64_est_* are built.
 *                      0: they are neither built nor declared (about 5.7 KiB
 *                      of .text at -Os on M4F with a1).
 *   LVEC_WITH_ATTITUDE 1 (default): the body's attitude and the
 *                      illumination statistics are built in (lvec_*_predict_
 *                      attitude, lvec_*_illum, lvec_*_reanchor_attitude;
 *                      fsw/model/attitude.c, att_frame.c, att_mean.c,
 *                      illum.c, fsw/api/attitude.c), with their state
 *                      blocks and the anchor's attitude in the checkpoint.
 *                      0: neither their code nor their bytes are built; the
 *                      three calls return LVEC_E_UNSUPPORTED.
 *
 * docs/footprint.md's smallest module is built with every option above 0,
 * its "with a1" size with LVEC_WITH_A1 1 and the others 0 (mk/cross.mk
 * reads the list of options from this file).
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
 *   LVEC_THETA_TERMS_F32/_F64   terms of the attitude's theta series (fsw/model/attitude.c)
 *
 * This header includes nothing.
 */
#ifndef LVEC_CONFIG_H
#define LVEC_CONFIG_H

#ifndef LVEC_WITH_A1
#define LVEC_WITH_A1 1
#endif
#ifndef LVEC_WITH_BATCH
#define LVEC_WITH_BATCH 1
#endif
#ifndef LVEC_WITH_TENSOR
#define LVEC_WITH_TENSOR 1
#endif
#ifndef LVEC_WITH_EST
#define LVEC_WITH_EST 1
#endif

#ifndef LVEC_WITH_ATTITUDE
#define LVEC_WITH_ATTITUDE 1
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
/* the tail 2 q^(J (J + 1)) of the theta series stays below eps down to
 * m1 ~ 2e-10 (float) and 3e-12 (double): nome 0.67 and 0.71 (docs/attitude.md) */
#define LVEC_THETA_TERMS_F32 6
#define LVEC_THETA_TERMS_F64 10

#endif /* LVEC_CONFIG_H */
