/*
 * module_init.h - the flight module's configuration and initial state of a
 * scenario, as ground would form them: every field from the scenario, the
 * integer anomalistic period computed in double, lvec_init_omega at t_start.
 * module_init.c is compiled once per precision of the flight module
 * (module_init_f32, module_init_f64); lvec-sim's averaged model, its --fit
 * and the estimator tests share it.
 */
#ifndef LVEC_MODULE_INIT_H
#define LVEC_MODULE_INIT_H

#include <math.h>

#include "lvec.h"
#include "scenario.h"

/* Mission time [ms] of a time in seconds (rounded to the nearest ms). */
static inline long long module_time_ms(double t_s) { return llround(t_s * 1000.0); }

/* cfg, the body rate w and the attitude q from the scenario: the tensor
 * (scenario_J: diag(inertia_B) when given as moments), k_B as given (zero:
 * body z), the period in ns computed in double, as ground would upload it. */
void module_cfg_f32(const scenario_t *sc, lvec_f32_cfg *cfg, float w[3], float q[4]);
void module_cfg_f64(const scenario_t *sc, lvec_f64_cfg *cfg, double w[3], double q[4]);

/* module_cfg, then st = lvec_init_omega at t_start: its status. */
lvec_status module_init_f32(const scenario_t *sc, lvec_f32_cfg *cfg, lvec_f32_state *st);
lvec_status module_init_f64(const scenario_t *sc, lvec_f64_cfg *cfg, lvec_f64_state *st);

/* module_cfg, then st = lvec_init_lt at t_start from the scenario's L and energy, as ground
 * would initialise the module without an attitude (lvec-sim --init lt): L_O = q_BO (J omega_B)
 * [kg m^2/s], T = omega_B . J omega_B / 2 [J], cos_lk = l_B . k_B, all formed in double.
 * The state knows no attitude (lvec_*_predict_attitude: LVEC_E_NO_ATTITUDE). Its status. */
lvec_status module_init_lt_f32(const scenario_t *sc, lvec_f32_cfg *cfg, lvec_f32_state *st);
lvec_status module_init_lt_f64(const scenario_t *sc, lvec_f64_cfg *cfg, lvec_f64_state *st);

#endif
