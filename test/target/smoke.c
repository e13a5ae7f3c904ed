/*
 * smoke.c - self-test of the bare-metal QEMU infrastructure (not of lvec):
 * console output, exit status, the FPU, an indirect call, libgcc 64-bit
 * helpers, the instruction counter, stack painting and the port HAL. Prints
 * "smoke: PASS" and returns 0, or prints what failed and returns 1.
 * Built for every target and precision by `make target-smoke`, which also
 * runs it twice and requires identical output (counts are repeatable).
 *
 * Truths used: odd-number sums are exact squares; e from its series is
 * compared with the tabulated constant; sqrt(2) from the FPU square root is
 * compared with the tabulated constant; the asm loop's instruction count
 * is known from its two instructions per iteration.
 */
#include "lvec_port.h"
#include "lvec_test.h" /* the build's precision: lvec_real, LVEC_R, LVEC_EPS */
#include "tgt.h"

static int failures;

static void check(int ok, const char *what)
{
    if (!ok) {
        tgt_puts("smoke: FAIL ");
        tgt_puts(what);
        tgt_puts("\n");
        failures++;
    }
}

typedef lvec_real (*binop)(lvec_real a, lvec_real b);
static lvec_real op_add(lvec_real a, lvec_real b) { return a + b; }
static lvec_real op_mul(lvec_real a, lvec_real b) { return a * b; }
static lvec_real op_div(lvec_real a, lvec_real b) { return a / b; }
static const binop ops[3] = {op_add, op_mul, op_div};
static volatile unsigned op_sel[3] = {0u, 1u, 2u}; /* volatile: the call stays indirect */

static uint64_t spin_count(uint32_t n)
{
    uint64_t t0 = tgt_icount();
    tgt_spin(n);
    return tgt_icount() - t0;
}

static void uses_256(void *ctx)
{
    volatile uint8_t buf[256];
    for (unsigned i = 0; i < sizeof buf; i++) {
        buf[i] = (uint8_t)i;
    }
    *(uint8_t *)ctx = buf[255];
}

int main(void)
{
    tgt_puts("smoke: target=" TGT_NAME " precision=");
    tgt_put_u64(LVEC_DOUBLE ? 64u : 32u);
    tgt_puts("\n");
    check(tgt_fpu_used_before_main == 0, "FPU used before main");

    /* Float loop on the FPU (single precision in both builds). */
    float odd = 0.0f;
    for (int k = 1; k <= 2000; k++) {
        odd += (float)(2 * k - 1);
    }
    check(odd == 4000000.0f, "float odd-number sum");
    volatile float two = 2.0f;
    float r2 = __builtin_sqrtf(two);
    check(r2 == 0x1.6a09e6p+0f, "sqrtf(2)"); /* 1.41421354, correctly rounded */
    check(tgt_fpu_used() == 1, "FPU not used by float code");
    tgt_puts("smoke: sqrtf(2)=");
    tgt_put_fix(r2, 7);
    tgt_puts("\n");

    /* Series for e in the build precision, through the function pointers. */
    lvec_real e = LVEC_R(1.0), term = LVEC_R(1.0);
    for (int k = 1; k <= 20; k++) {
        term = ops[op_sel[2]](term, (lvec_real)k);
        e = ops[op_sel[0]](e, term);
    }
    lvec_real e_ref = LVEC_R(2.718281828459045);
    lvec_real de = e - e_ref;
    check(ops[op_sel[1]](de, de) <= LVEC_R(16.0) * LVEC_EPS * LVEC_EPS * e_ref * e_ref,
          "e series");
    tgt_puts("smoke: e=");
    tgt_put_fix((float)e, 6);
    tgt_puts("\n");

    /* 64-bit integer division (a libgcc helper on both targets). */
    volatile int64_t big = -123456789012345;
    volatile int64_t thousand = 1000;
    check(big / thousand == -123456789012 && big % thousand == -345, "int64 divide");

    /* Instruction counter: 2 instructions per iteration. */
    uint64_t c1 = spin_count(1000u);
    uint64_t c2 = spin_count(11000u);
    uint64_t d = c2 - c1;
    check(d + TGT_ICOUNT_RES >= 20000u && d <= 20000u + TGT_ICOUNT_RES, "icount slope");
    tgt_put_kv("smoke: icount spin(1000)", c1);
    tgt_put_kv("smoke: icount spin(11000)", c2);
    tgt_put_kv("smoke: icount now", tgt_icount());

    /* Stack painting. */
    uint8_t sink = 0;
    size_t used = tgt_stack_measure(uses_256, &sink);
    check(used >= 256u && used <= 512u, "stack measure");
    tgt_put_kv("smoke: stack uses_256", used);

    /* HAL: mission time from the set epoch, sun vectors from the table. */
    static const lvec_port_sun_sample sun[2] = {
        {5000, {0.0f, 0.0f, -1.0f}},
        {INT64_C(1000000000000), {1.0f, 0.0f, 0.0f}},
    };
    float s_O[3]; /* the HAL has no precision: a sun sensor's vector is float */
    lvec_time_t t_now = 0, t_sun = 0;
    check(lvec_hal_sun(s_O, &t_sun) == LVEC_HAL_NOT_IMPLEMENTED, "hal sun without table");
    lvec_port_set_time(7000);
    check(lvec_hal_time(&t_now) == LVEC_HAL_OK && t_now >= 7000 && t_now < 7010, "hal time");
    lvec_port_set_sun_table(sun, 2u);
    check(lvec_hal_sun(s_O, &t_sun) == LVEC_HAL_OK && t_sun == 5000 && s_O[2] == -1.0f,
          "hal sun sample");
    check(lvec_hal_sun(s_O, &t_sun) == LVEC_HAL_NOT_AVAILABLE, "hal sun not yet due");

    tgt_puts(failures == 0 ? "smoke: PASS\n" : "smoke: FAILED\n");
    return failures == 0 ? 0 : 1;
}
