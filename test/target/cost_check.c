/*
 * cost_check.c - instructions of the state's integrity checks on the
 * target, against the prediction they protect and two CRC-32 alternatives
 * over the whole state (bitwise, as lvec_crc32 of fsw/lvec_common.c, and
 * with a const 256-entry table). Numbers for docs/robustness.md:
 *   make target-run T=m4f P=f32 MAIN=test/target/cost_check.c
 *
 * The checks are the module's static kernels: this file includes the module
 * of its precision (as test/bench/bench_kern.c does), its copy of the public
 * calls renamed (LVEC_API) so that the prediction timed is the library's.
 * Compiled with the test programs' flags (mk/cross.mk), so the check figures
 * can differ a little from the library's build (make bench has those).
 */
#define LVEC_API(name) LVEC_PREC_(cost_##name)
#include "lvec_module.c"

#include "tgt.h"

#define N 200u

static uint32_t crc_tab[256];

static uint32_t crc32_table(const uint8_t *b, uint32_t n)
{
    uint32_t c = 0xFFFFFFFFu, i;
    for (i = 0u; i < n; i++) {
        c = crc_tab[(c ^ b[i]) & 0xFFu] ^ (c >> 8);
    }
    return ~c;
}

int main(void)
{
    static lvec_state st;
    lvec_cfg cfg;
    lvec_out o;
    const lvec_real w[3] = {LVEC_R(0.02), LVEC_R(-0.01), LVEC_R(0.4)};
    const lvec_real q[4] = {LVEC_R(0.6), LVEC_R(0.0), LVEC_R(0.0), LVEC_R(0.8)};
    volatile uint32_t sink = 0u;
    /* read anew by every iteration: the checks cannot be hoisted out of the loops */
    const lvec_state *volatile sp = &st;
    uint64_t t0, t1;
    uint32_t i, k;
    for (i = 0u; i < 256u; i++) {
        uint32_t r = i;
        for (k = 0u; k < 8u; k++) {
            r = (r & 1u) ? (r >> 1) ^ 0xEDB88320u : r >> 1;
        }
        crc_tab[i] = r;
    }
    (void)lvec_cfg_defaults(&cfg);
    cfg.inertia_B[0] = LVEC_R(1200.0);
    cfg.inertia_B[1] = LVEC_R(1700.0);
    cfg.inertia_B[2] = LVEC_R(2100.0);
    cfg.a0 = LVEC_R(3.0e-4);
    cfg.r0 = LVEC_R(1.495978707e11);
    cfg.mu = LVEC_R(1.32712440018e20);
    cfg.p = LVEC_R(1.3e11);
    cfg.e = LVEC_R(0.3);
    if (lvec_init_omega(&st, &cfg, w, q, 0) != LVEC_OK) {
        tgt_puts("init failed\n");
        return 1;
    }
    tgt_put_kv("state_bytes", sizeof st);
    tgt_put_kv("core_bytes", sizeof(lvec_core));
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += (uint32_t)lvec_predict(sp, (lvec_time_t)i * 86400000, &o);
    }
    t1 = tgt_icount();
    tgt_put_kv("predict_x100", (t1 - t0) * 100u / N);
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += (uint32_t)lvec_check_predict(lvec_cimpl(sp));
    }
    t1 = tgt_icount();
    tgt_put_kv("check_predict_x100", (t1 - t0) * 100u / N);
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += (uint32_t)lvec_check_all(lvec_cimpl(sp));
    }
    t1 = tgt_icount();
    tgt_put_kv("check_all_x100", (t1 - t0) * 100u / N);
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += lvec_crc32((const uint8_t *)sp, sizeof st);
    }
    t1 = tgt_icount();
    tgt_put_kv("crc32_bitwise_x100", (t1 - t0) * 100u / N);
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += crc32_table((const uint8_t *)sp, sizeof st);
    }
    t1 = tgt_icount();
    tgt_put_kv("crc32_table_x100", (t1 - t0) * 100u / N);
    t0 = tgt_icount();
    for (i = 0u; i < N; i++) {
        sink += (uint32_t)i;
    }
    t1 = tgt_icount();
    tgt_put_kv("loop_overhead_x100", (t1 - t0) * 100u / N);
    return (int)(sink & 0u);
}
