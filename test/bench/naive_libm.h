/* naive_libm.h - the closed form the obvious way, with newlib's libm (m4f bench only). */
#ifndef NAIVE_LIBM_H
#define NAIVE_LIBM_H

#include "lvec_short.h"

#define naive_predict LVEC_SYM(naive_predict)
/** l and its angles at t from st's anchor: libm trigonometry, Newton Kepler to convergence. */
void naive_predict(const lvec_state *st, lvec_time_t t, lvec_out *out);

#endif
