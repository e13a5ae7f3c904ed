/*
 * lvec_hal_rv32.c - the RV32IMF part of hal/lvec_hal.h: uptime from the
 * CLINT mtime timebase. lvec_hal_time and lvec_hal_sun themselves are in
 * port/common/lvec_hal_common.c.
 */
#include "lvec_port.h"
#include "rv32.h"

lvec_time_t lvec_port_uptime_ms(void)
{
    return (lvec_time_t)(rv32_mtime() / (RV32_MTIME_HZ / 1000u));
}
