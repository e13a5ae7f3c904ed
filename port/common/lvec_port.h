/*
 * lvec_port.h - what a bare-metal harness sets up for the HAL of the QEMU
 * ports (hal/lvec_hal.h).
 */
#ifndef LVEC_PORT_H
#define LVEC_PORT_H

#include "lvec_hal.h"


/** One tabulated sun-sensor measurement. */
typedef struct {
    lvec_time_t t_ms;  /* [ms] mission time the measurement was taken */
    float s_O[3];      /* [-] unit vector spacecraft -> Sun in OXYZ */
} lvec_port_sun_sample;

/**
 * Give lvec_hal_sun a table, sorted by t_ms, that it plays back against
 * lvec_hal_time: each call returns the latest sample with t_ms <= now that
 * was not returned before (older unread ones are skipped), else
 * LVEC_HAL_NOT_AVAILABLE. Without a table (or tab == NULL) lvec_hal_sun
 * returns LVEC_HAL_NOT_IMPLEMENTED. The table must outlive its use.
 */
void lvec_port_set_sun_table(const lvec_port_sun_sample *tab, size_t n);

/** Make lvec_hal_time return t_ms now, advancing with the port's timer from here. */
void lvec_port_set_time(lvec_time_t t_ms);

/** Milliseconds since reset from the port's timer (implemented per port). */
lvec_time_t lvec_port_uptime_ms(void);

#endif
