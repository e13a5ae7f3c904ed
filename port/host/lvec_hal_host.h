/*
 * lvec_hal_host.h - host implementation of the HAL.
 *   time: the host's clock (CLOCK_MONOTONIC) offset to a mission epoch, or a
 *         manual clock for tests and simulations;
 *   sun:  simulated from the Kepler orbit (double precision, libm), with an
 *         optional angular error, or "not available".
 */
#ifndef LVEC_HAL_HOST_H
#define LVEC_HAL_HOST_H

#include "lvec_hal.h"


/** Use the host clock: mission time = now + offset_ms. */
void lvec_hal_host_clock(lvec_time_t offset_ms);
/** Use a manual clock, set to t_ms. */
void lvec_hal_host_set_time(lvec_time_t t_ms);
/** Simulate the sun from this orbit; mu <= 0 turns the sun sensor off. */
void lvec_hal_host_orbit(double mu, double p, double e, lvec_time_t t_peri_ms);
/** Rotate the simulated sun vector by err_rad about the orbit normal. */
void lvec_hal_host_sun_error(double err_rad);

#endif
