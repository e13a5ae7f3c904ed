/*
 * lvec_short.h - optional short names for one precision.
 *
 * Code that uses one precision only may include this header after setting
 * LVEC_DOUBLE (0: float, the default; 1: double) and write lvec_predict,
 * lvec_state, lvec_real, ... The types are typedefs and the calls static
 * inline functions, so a debugger shows these names in the caller's frames
 * and the precision's real names (lvec_f32_predict) one frame down; nothing
 * is renamed by a macro. The flight module itself uses these names
 * internally (fsw/lvec_module.c).
 */
#ifndef LVEC_SHORT_H
#define LVEC_SHORT_H

#include "lvec.h"

#ifndef LVEC_DOUBLE
#define LVEC_DOUBLE 0
#endif

/* Token of the precision: the only macro here, used to write each line once. */
#if LVEC_DOUBLE
#define LVEC_PREC_(name) lvec_f64_##name
#define LVEC_STATE_SIZE LVEC_F64_STATE_SIZE
#define LVEC_CKPT_SIZE LVEC_F64_CKPT_SIZE
#define LVEC_EST_SIZE LVEC_F64_EST_SIZE
typedef double lvec_real;
#else
#define LVEC_PREC_(name) lvec_f32_##name
#define LVEC_STATE_SIZE LVEC_F32_STATE_SIZE
#define LVEC_CKPT_SIZE LVEC_F32_CKPT_SIZE
#define LVEC_EST_SIZE LVEC_F32_EST_SIZE
typedef float lvec_real;
#endif

typedef LVEC_PREC_(cfg) lvec_cfg;
typedef LVEC_PREC_(state) lvec_state;
typedef LVEC_PREC_(out) lvec_out;
typedef LVEC_PREC_(angles) lvec_angles;
typedef LVEC_PREC_(sun_chk) lvec_sun_chk;
typedef LVEC_PREC_(diagnostics) lvec_diagnostics;
typedef LVEC_PREC_(jac) lvec_jac;
typedef LVEC_PREC_(est_cfg) lvec_est_cfg;
typedef LVEC_PREC_(est_out) lvec_est_out;
typedef LVEC_PREC_(est) lvec_est;
typedef LVEC_PREC_(att) lvec_att;
typedef LVEC_PREC_(illum_stat) lvec_illum_stat;

static inline lvec_status lvec_cfg_defaults(lvec_cfg *cfg) { return LVEC_PREC_(cfg_defaults)(cfg); }
static inline lvec_status lvec_init_lt(lvec_state *st, const lvec_cfg *cfg, const lvec_real L_O[3],
                                       lvec_real T, lvec_real cos_lk, lvec_time_t t0)
{
    return LVEC_PREC_(init_lt)(st, cfg, L_O, T, cos_lk, t0);
}
static inline lvec_status lvec_init_omega(lvec_state *st, const lvec_cfg *cfg,
                                          const lvec_real omega_B[3], const lvec_real q_BO[4],
                                          lvec_time_t t0)
{
    return LVEC_PREC_(init_omega)(st, cfg, omega_B, q_BO, t0);
}
static inline lvec_status lvec_predict(const lvec_state *st, lvec_time_t t, lvec_out *out)
{
    return LVEC_PREC_(predict)(st, t, out);
}
#if LVEC_WITH_BATCH
static inline lvec_status lvec_predict_batch(const lvec_state *st, const lvec_time_t *t, size_t n,
                                             lvec_real (*l_O)[3])
{
    return LVEC_PREC_(predict_batch)(st, t, n, l_O);
}
#endif
static inline lvec_status lvec_predict_angles(const lvec_state *st, lvec_time_t t, lvec_out *out,
                                              lvec_angles *ang)
{
    return LVEC_PREC_(predict_angles)(st, t, out, ang);
}
static inline lvec_status lvec_predict_sun(const lvec_state *st, const lvec_real s_O[3],
                                           int32_t rev, lvec_out *out)
{
    return LVEC_PREC_(predict_sun)(st, s_O, rev, out);
}
static inline lvec_status lvec_sun_check(const lvec_state *st, const lvec_real s_O[3],
                                         lvec_time_t t, lvec_sun_chk *chk)
{
    return LVEC_PREC_(sun_check)(st, s_O, t, chk);
}
static inline lvec_status lvec_reanchor_epoch(lvec_state *st, lvec_time_t t)
{
    return LVEC_PREC_(reanchor_epoch)(st, t);
}
static inline lvec_status lvec_reanchor_l(lvec_state *st, const lvec_real L_O[3], lvec_time_t t)
{
    return LVEC_PREC_(reanchor_l)(st, L_O, t);
}
static inline lvec_status lvec_diag(const lvec_state *st, lvec_diagnostics *diag)
{
    return LVEC_PREC_(diag)(st, diag);
}
static inline lvec_status lvec_checkpoint(const lvec_state *st, uint8_t *buf, size_t len,
                                          size_t *used)
{
    return LVEC_PREC_(checkpoint)(st, buf, len, used);
}
static inline lvec_status lvec_restore(lvec_state *st, const uint8_t *buf, size_t len)
{
    return LVEC_PREC_(restore)(st, buf, len);
}
#if LVEC_WITH_EST
static inline lvec_status lvec_predict_jac(const lvec_state *st, lvec_time_t t, lvec_out *out,
                                           lvec_jac *jac)
{
    return LVEC_PREC_(predict_jac)(st, t, out, jac);
}
static inline lvec_status lvec_est_cfg_defaults(lvec_est_cfg *ecfg)
{
    return LVEC_PREC_(est_cfg_defaults)(ecfg);
}
static inline lvec_status lvec_est_init(lvec_est *est, const lvec_state *st, const lvec_est_cfg *ecfg)
{
    return LVEC_PREC_(est_init)(est, st, ecfg);
}
static inline lvec_status lvec_est_update(lvec_est *est, lvec_time_t t, const lvec_real l_meas_O[3],
                                          lvec_real sigma)
{
    return LVEC_PREC_(est_update)(est, t, l_meas_O, sigma);
}
static inline lvec_status lvec_est_get(const lvec_est *est, lvec_est_out *out)
{
    return LVEC_PREC_(est_get)(est, out);
}
static inline lvec_status lvec_est_state(const lvec_est *est, const lvec_state *st_in, lvec_state *st_out)
{
    return LVEC_PREC_(est_state)(est, st_in, st_out);
}
#endif
static inline lvec_status lvec_predict_attitude(const lvec_state *st, lvec_time_t t, lvec_att *att)
{
    return LVEC_PREC_(predict_attitude)(st, t, att);
}
static inline lvec_status lvec_illum(const lvec_state *st, lvec_time_t t, lvec_illum_stat *ill)
{
    return LVEC_PREC_(illum)(st, t, ill);
}
static inline lvec_status lvec_reanchor_attitude(lvec_state *st, lvec_time_t t,
                                                 const lvec_real q_BO[4], const lvec_real omega_B[3])
{
    return LVEC_PREC_(reanchor_attitude)(st, t, q_BO, omega_B);
}

#endif /* LVEC_SHORT_H */
