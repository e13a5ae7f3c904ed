/*
 * lvec_module.c - the flight module of one precision, as one translation
 * unit: every concept file in the order they build on each other. Not
 * compiled by itself: fsw/lvec_f32.c and fsw/lvec_f64.c set the precision
 * and include it. Every function in these files is static; the public calls
 * are defined through LVEC_API (lvec_internal.h) with the names of lvec.h.
 *
 *   math/    in-house kernels (no libm): sincos, atan2, the AGM, the symmetric
 *            3x3 eigen-decomposition, quaternions, Jacobi sn/cn/dn
 *   orbit/   fixed-point orbital phase and turns, Kepler, the anomaly at a time
 *   state/   the layout of a state, its blocks' integrity, the one build path
 *            (what its checks give its writes, state/build_in.h, comes before
 *            the validity step, which reads it)
 *   model/   the polhode averages, the principal frame, the a0 rotation, the
 *            validity indicators and error bound, the a1 solution, the
 *            solution's derivatives, the body's attitude (its torque-free
 *            motion, the frame of the averaged L, the mean elements) and the
 *            illumination
 *   est/     the estimator: its layout and its filter
 *   api/     configuration, init, predict (one time, or many: batch), derivatives,
 *            sun vector, re-anchor, attitude, telemetry, the estimator's calls
 *   ckpt/    checkpoint and restore
 */
#ifndef LVEC_DOUBLE
#error "lvec: compile fsw/lvec_f32.c or fsw/lvec_f64.c, not fsw/lvec_module.c"
#endif
#define LVEC_MODULE 1

#include "lvec_internal.h"

#include "math/sincos.c"
#include "math/atan2.c"
#include "math/ellip.c"
#if LVEC_WITH_TENSOR
#include "math/eigsym3.c"
#endif
#include "math/quat.c"
#if LVEC_WITH_A1 || LVEC_WITH_ATTITUDE
#include "math/jacobi.c"
#endif
#include "orbit/phase.c"
#include "orbit/kepler.c"
#include "state/layout.h"
#include "orbit/anomaly.c"
#include "state/state.c"
#include "model/polhode.c"
#include "model/principal.c"
#include "model/rotation.c"
#include "state/build_in.h"
#include "model/validity.c"
#if LVEC_WITH_A1
#include "model/a1.c"
#endif
#if LVEC_WITH_EST
#include "model/jac.c"
#include "est/layout.h"
#include "est/est.c"
#endif
#if LVEC_WITH_ATTITUDE
#include "model/attitude.c"
#include "model/att_frame.c"
#include "model/att_mean.c"
#include "model/illum.c"
#endif
#include "state/fields.c"
#include "api/cfg.c"
#include "state/build.c"
#include "api/init.c"
#include "api/predict.c"
#if LVEC_WITH_BATCH
#include "api/batch.c"
#endif
#if LVEC_WITH_EST
#include "api/jac.c"
#endif
#include "api/sun.c"
#include "api/attitude.c"
#include "api/reanchor.c"
#if LVEC_WITH_EST
#include "api/est.c"
#endif
#include "api/diag.c"
#include "ckpt/ckpt.c"
