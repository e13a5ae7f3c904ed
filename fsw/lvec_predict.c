/*
 * lvec_predict.c - prediction at a mission time.
 */
#include "lvec_internal.h"

lvec_status lvec_predict(const lvec_state *st, lvec_time_t t, lvec_out *out)
{
    lvec_anomaly an;
    lvec_status rc;
    if (st == NULL || out == NULL) {
        return LVEC_E_NULL;
    }
    rc = lvec_state_check(st);
    if (rc != LVEC_OK) {
        return rc;
    }
    rc = lvec_anomaly_at(st, t, &an);
    if (rc != LVEC_OK) {
        return rc;
    }
    return lvec_eval(st, &an, out);
}
