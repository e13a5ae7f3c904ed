/*
 * lvec_hal_host.c - host implementation of the HAL (see lvec_hal_host.h).
 * Host code: it may keep state (the simulated sensors) and use libm.
 */
#include "lvec_hal_host.h"

#include <math.h>
#include <time.h>

static struct {
    int manual;
    lvec_time_t t_ms, offset_ms;
    double mu, p, e, err;
    lvec_time_t t_peri_ms;
} hh = {1, 0, 0, 0.0, 0.0, 0.0, 0.0, 0};

void lvec_hal_host_clock(lvec_time_t offset_ms)
{
    hh.manual = 0;
    hh.offset_ms = offset_ms;
}

void lvec_hal_host_set_time(lvec_time_t t_ms)
{
    hh.manual = 1;
    hh.t_ms = t_ms;
}

void lvec_hal_host_orbit(double mu, double p, double e, lvec_time_t t_peri_ms)
{
    hh.mu = mu;
    hh.p = p;
    hh.e = e;
    hh.t_peri_ms = t_peri_ms;
}

void lvec_hal_host_sun_error(double err_rad)
{
    hh.err = err_rad;
}

lvec_hal_status lvec_hal_time(lvec_time_t *t_ms)
{
    struct timespec ts;
    if (t_ms == NULL) {
        return LVEC_HAL_ERROR;
    }
    if (hh.manual) {
        *t_ms = hh.t_ms;
        return LVEC_HAL_OK;
    }
    if (clock_gettime(CLOCK_MONOTONIC, &ts) != 0) {
        return LVEC_HAL_ERROR;
    }
    *t_ms = (lvec_time_t)ts.tv_sec * 1000 + (lvec_time_t)(ts.tv_nsec / 1000000) + hh.offset_ms;
    return LVEC_HAL_OK;
}

lvec_hal_status lvec_hal_sun(float s_O[3], lvec_time_t *t_ms)
{
    double n, M, E, nu;
    int i;
    lvec_time_t t;
    if (s_O == NULL || t_ms == NULL) {
        return LVEC_HAL_ERROR;
    }
    if (!(hh.mu > 0.0)) {
        return LVEC_HAL_NOT_AVAILABLE;
    }
    if (lvec_hal_time(&t) != LVEC_HAL_OK) {
        return LVEC_HAL_ERROR;
    }
    n = sqrt(hh.mu / (hh.p * hh.p * hh.p)) * pow(1.0 - hh.e * hh.e, 1.5);
    M = remainder(n * (double)(t - hh.t_peri_ms) / 1000.0, 2.0 * M_PI);
    E = (hh.e < 0.8) ? M : (M >= 0.0 ? M_PI : -M_PI);
    for (i = 0; i < 60; i++) {
        E -= (E - hh.e * sin(E) - M) / (1.0 - hh.e * cos(E));
    }
    nu = 2.0 * atan2(sqrt(1.0 + hh.e) * sin(E / 2.0), sqrt(1.0 - hh.e) * cos(E / 2.0)) + hh.err;
    s_O[0] = (float)-sin(nu);
    s_O[1] = 0.0f;
    s_O[2] = (float)-cos(nu);
    *t_ms = t;
    return LVEC_HAL_OK;
}
