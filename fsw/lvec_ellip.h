/*
 * lvec_ellip.h - complete elliptic integrals K(m), E(m) by the AGM.
 * Internal. Parameter m = k^2 in [0, 1]; the complement m1 = 1 - m is passed
 * separately, because near the separatrix the caller knows it far more
 * accurately than 1 - m can be formed.
 */
#ifndef LVEC_ELLIP_H
#define LVEC_ELLIP_H

#include "lvec_config.h"

#define lvec_ellip_agm LVEC_SYM(lvec_ellip_agm)
#define lvec_ellip_ke LVEC_SYM(lvec_ellip_ke)

/**
 * agm = pi / (2 K(m))   (AGM(1, sqrt(m1)); 0 when m1 == 0)
 * s   = (K - E) / (m K) (= <sn^2> over a period; 1/2 at m = 0, 1 at m1 = 0)
 * Both without cancellation for every m in [0, 1]. Fixed LVEC_AGM_ITER steps.
 * Requires 0 <= m, 0 <= m1, m + m1 == 1 to rounding.
 */
void lvec_ellip_agm(lvec_real m, lvec_real m1, lvec_real *agm, lvec_real *s);

/** K(m), E(m) for m1 > 0 (K is infinite at m1 = 0: returns false, K, E untouched). */
bool lvec_ellip_ke(lvec_real m, lvec_real m1, lvec_real *K, lvec_real *E);

#endif /* LVEC_ELLIP_H */
