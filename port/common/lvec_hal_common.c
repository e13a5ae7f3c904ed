/*
 * lvec_hal_common.c - the parts of hal/lvec_hal.h that are the same on
 * every QEMU port: mission time = set epoch + port uptime, and the sun
 * sensor played back from a harness table (see lvec_port.h). The port
 * provides lvec_port_uptime_ms() from its own timer.
 */
#include "lvec_port.h"

static const lvec_port_sun_sample *sun_tab;
static size_t sun_n;
static size_t sun_next;            /* first sample not yet returned */
static lvec_time_t time_offset_ms; /* mission time - uptime */

void lvec_port_set_time(lvec_time_t t_ms)
{
    time_offset_ms = t_ms - lvec_port_uptime_ms();
}

lvec_hal_status lvec_hal_time(lvec_time_t *t_ms)
{
    if (t_ms == NULL) {
        return LVEC_HAL_ERROR;
    }
    *t_ms = time_offset_ms + lvec_port_uptime_ms();
    return LVEC_HAL_OK;
}

void lvec_port_set_sun_table(const lvec_port_sun_sample *tab, size_t n)
{
    sun_tab = tab;
    sun_n = tab != NULL ? n : 0u;
    sun_next = 0u;
}

lvec_hal_status lvec_hal_sun(float s_O[3], lvec_time_t *t_ms)
{
    lvec_time_t now;
    size_t k;

    if (s_O == NULL || t_ms == NULL) {
        return LVEC_HAL_ERROR;
    }
    if (sun_tab == NULL) {
        return LVEC_HAL_NOT_IMPLEMENTED;
    }
    (void)lvec_hal_time(&now);
    /* Bounded by the table length. */
    for (k = sun_next; k < sun_n && sun_tab[k].t_ms <= now; k++) {
    }
    if (k == sun_next) {
        return LVEC_HAL_NOT_AVAILABLE;
    }
    sun_next = k;
    s_O[0] = sun_tab[k - 1u].s_O[0];
    s_O[1] = sun_tab[k - 1u].s_O[1];
    s_O[2] = sun_tab[k - 1u].s_O[2];
    *t_ms = sun_tab[k - 1u].t_ms;
    return LVEC_HAL_OK;
}
