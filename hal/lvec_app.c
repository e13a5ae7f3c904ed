/*
 * lvec_app.c - the application step (see lvec_app.h).
 */
#include "lvec_app.h"

lvec_status lvec_app_step(lvec_app *app)
{
    lvec_time_t t, ts;
    float s_O[3];
    lvec_f32_out o;
    lvec_f32_sun_chk chk;
    lvec_status rc;
    if (app == NULL) {
        return LVEC_E_NULL;
    }
    if (lvec_hal_time(&t) != LVEC_HAL_OK) {
        app->status = LVEC_E_TIME;
        return app->status;
    }
    rc = lvec_f32_predict(&app->st, t, &o);
    if (rc != LVEC_OK) {
        app->status = rc;
        return rc;
    }
    app->from_sun = false;
    if (lvec_hal_sun(s_O, &ts) == LVEC_HAL_OK &&
        lvec_f32_sun_check(&app->st, s_O, ts, &chk) == LVEC_OK) {
        app->chk = chk;
        if (chk.mismatch) {
            app->sun_rejected++;
        } else if (ts == t && lvec_f32_predict_sun(&app->st, s_O, chk.rev, &o) == LVEC_OK) {
            app->sun_used++;
            app->from_sun = true;
        }
    }
    app->out = o;
    app->t_last = t;
    app->steps++;
    app->status = LVEC_OK;
    return LVEC_OK;
}
