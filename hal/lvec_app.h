/*
 * lvec_app.h - the application step: how firmware drives lvec through the HAL.
 *
 * Once per control cycle the firmware calls lvec_app_step(). It reads the
 * mission time and, when there is one, a fresh sun measurement from the HAL,
 * predicts l at that time from Kepler, checks the sun vector against Kepler
 * and, when they agree, predicts again from the measured sun direction
 * (which then takes precedence: it carries the real orbit). Nothing here is
 * platform-specific; the port supplies lvec_hal_time and lvec_hal_sun.
 * The step uses the float module (lvec_f32_*), the flight configuration of
 * the single-precision FPUs this is written for; a double build is the same
 * code with lvec_f64_*.
 */
#ifndef LVEC_APP_H
#define LVEC_APP_H

#include "lvec.h"
#include "lvec_hal.h"

typedef struct {
    lvec_f32_state st;      /* initialised by the caller (lvec_f32_init_*) */
    lvec_f32_out out;       /* last prediction */
    lvec_f32_sun_chk chk;   /* last sun check */
    lvec_time_t t_last;     /* [ms] time of the last prediction */
    lvec_status status;     /* status of the last step */
    uint32_t steps;         /* [-] successful steps */
    uint32_t sun_used;      /* [-] steps whose output came from the sun vector */
    uint32_t sun_rejected;  /* [-] sun vectors that disagreed with Kepler */
    bool from_sun;          /* the last output came from the sun vector */
} lvec_app;

/** One control cycle. LVEC_OK, or the module's status (out unchanged). */
lvec_status lvec_app_step(lvec_app *app);

#endif
