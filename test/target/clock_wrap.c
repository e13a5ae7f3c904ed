/*
 * clock_wrap.c - tgt_icount() across counter wraps (the m4f SysTick wraps
 * every 671 M instructions). Reads the counter in a loop for 1.6 x 2^24 x
 * 40 instructions and requires every step to be >= 0 and below a bound,
 * then times a spin loop of known length (2 instructions per iteration)
 * that itself crosses a wrap. Exit 0 on success. Slow (~1.4 G instructions):
 * run by `make target-clock`, not by target-smoke.
 */
#include "tgt.h"


int main(void)
{
    const uint64_t span = (uint64_t)1u << 30; /* 1.07e9 > 1.6 wrap periods */
    uint64_t t0 = tgt_icount(), prev = t0, now = t0, max_step = 0;
    int bad = 0;
    while (now - t0 < span) { /* bounded: the counter advances every pass */
        now = tgt_icount();
        if (now < prev) {
            bad = 1;
        }
        if (now - prev > max_step) {
            max_step = now - prev;
        }
        prev = now;
    }
    tgt_put_kv("clock_wrap: max step", max_step);
    if (bad || max_step > 200u) {
        tgt_puts("clock_wrap: FAIL monotonic/step\n");
        return 1;
    }
    uint64_t s0 = tgt_icount();
    tgt_spin(200000000u); /* 4e8 instructions: crosses the next m4f wrap */
    uint64_t ds = tgt_icount() - s0;
    tgt_put_kv("clock_wrap: spin 4e8 counted", ds);
    if (ds < 400000000u || ds > 400000000u + 200u) {
        tgt_puts("clock_wrap: FAIL spin count\n");
        return 1;
    }
    tgt_puts("clock_wrap: PASS\n");
    return 0;
}
