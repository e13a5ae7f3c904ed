/*
 * consumer.c - a program that uses an installed lvec (test/consumers/run.sh):
 * both precisions in one program, each initialised and predicting once; exit 0
 * if both return LVEC_OK with a unit l. Built by the pkg-config project and by
 * the CMake project in the directories next to this file.
 */
#include <stdio.h>

#include "lvec.h"

#define CASE(P, Real)                                                                               \
    static int case_##P(void)                                                                       \
    {                                                                                               \
        static lvec_##P##_state st;                                                                 \
        lvec_##P##_cfg cfg;                                                                         \
        lvec_##P##_out out;                                                                         \
        const Real w[3] = {0.05, 0.02, 0.3}, q[4] = {1.0, 0.0, 0.0, 0.0};                           \
        lvec_status rc = lvec_##P##_cfg_defaults(&cfg);                                             \
        Real n2;                                                                                    \
        cfg.inertia_B[0] = 2000.0;                                                                  \
        cfg.inertia_B[1] = 1500.0;                                                                  \
        cfg.inertia_B[2] = 1000.0;                                                                  \
        cfg.a0 = (Real)2.3e-5;                                                                      \
        cfg.r0 = (Real)1.495978707e11;                                                              \
        cfg.mu = (Real)1.32712440018e20;                                                            \
        cfg.p = (Real)1.4915e11;                                                                    \
        cfg.e = (Real)0.0167;                                                                       \
        if (rc == LVEC_OK) {                                                                        \
            rc = lvec_##P##_init_omega(&st, &cfg, w, q, 0);                                         \
        }                                                                                           \
        if (rc == LVEC_OK) {                                                                        \
            rc = lvec_##P##_predict(&st, 86400000LL * 100, &out);                                   \
        }                                                                                           \
        if (rc != LVEC_OK) {                                                                        \
            printf("consumer: lvec_" #P ": %s\n", lvec_status_name(rc));                           \
            return 1;                                                                               \
        }                                                                                           \
        n2 = out.l_O[0] * out.l_O[0] + out.l_O[1] * out.l_O[1] + out.l_O[2] * out.l_O[2];          \
        printf("consumer: lvec_" #P " l_O = (%.6f, %.6f, %.6f) |l|^2 - 1 = %.1e\n", (double)out.l_O[0], \
               (double)out.l_O[1], (double)out.l_O[2], (double)(n2 - 1));                           \
        return (n2 > (Real)(1.0 - 1e-5) && n2 < (Real)(1.0 + 1e-5)) ? 0 : 1;                       \
    }
CASE(f32, float)
CASE(f64, double)

int main(void)
{
    const int bad = case_f32() + case_f64();
    puts(bad == 0 ? "consumer: ok" : "consumer: FAILED");
    return bad;
}
