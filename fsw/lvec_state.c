/*
 * lvec_state.c - is a state usable?
 */
#include "lvec_internal.h"

lvec_status lvec_state_check(const lvec_state *st)
{
    if (st == NULL) {
        return LVEC_E_NULL;
    }
    if (st->magic != LVEC_MAGIC) {
        return LVEC_E_STATE;
    }
    return LVEC_OK;
}
