/*
 * lvec_hal_m4f.c - the Cortex-M4F part of hal/lvec_hal.h: uptime from
 * SysTick. lvec_hal_time and lvec_hal_sun themselves are in
 * port/common/lvec_hal_common.c (mission time = epoch set by the harness
 * + this uptime; sun vectors from the harness table).
 */
#include "lvec_port.h"
#include "m4f.h"

lvec_time_t lvec_port_uptime_ms(void)
{
    return (lvec_time_t)(m4f_ticks() / (M4F_CLOCK_HZ / 1000u));
}
