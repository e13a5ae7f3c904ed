/*
 * lvec_hal.h - what the lvec application step needs from the platform.
 * Each port (port/<target>/) implements these; the flight module (fsw/)
 * calls none of them: the application step (hal/lvec_app.c) reads the HAL
 * and passes time and measurements into the module. The HAL has no
 * precision: a sun sensor's unit vector is float, whatever the module's.
 */
#ifndef LVEC_HAL_H
#define LVEC_HAL_H

#include "lvec.h"

typedef enum {
    LVEC_HAL_OK = 0,
    LVEC_HAL_NOT_AVAILABLE = 1,   /* no fresh measurement this cycle */
    LVEC_HAL_NOT_IMPLEMENTED = 2, /* the port has no such source */
    LVEC_HAL_ERROR = 3
} lvec_hal_status;

/** Current mission time [ms]. */
lvec_hal_status lvec_hal_time(lvec_time_t *t_ms);

/** Measured unit vector spacecraft -> Sun in OXYZ [-], and the time it was taken [ms]. */
lvec_hal_status lvec_hal_sun(float s_O[3], lvec_time_t *t_ms);

#endif
