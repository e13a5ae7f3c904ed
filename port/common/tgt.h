/*
 * tgt.h - the bare-metal test harness interface shared by the QEMU ports
 * (port/cortex-m4f, port/rv32imf). Target test and bench programs include
 * this; the flight module (fsw/) never does.
 *
 * Provided by each port (port/<target>/):
 *   tgt_write, tgt_exit, tgt_icount, tgt_sp, tgt_fpu_used, TGT_NAME,
 *   TGT_ICOUNT_RES, and the linker symbols __stack_limit / __stack_top.
 * Provided by port/common/: the print helpers, tgt_stack_measure, the
 * freestanding memcpy/memset/memmove/memcmp, the sun-table HAL.
 */
#ifndef TGT_H
#define TGT_H

#include <stddef.h>
#include <stdint.h>

/* Exit codes the ports use themselves. */
#define TGT_EXIT_FAULT 126   /* CPU exception / trap: the fault handler exits with it */
#define TGT_EXIT_MAIN_RET 0  /* main's return value is passed on unchanged */

#if defined(__arm__)
#define TGT_NAME "m4f"
/* tgt_icount counts SysTick ticks x 40: resolution 40 instructions. */
#define TGT_ICOUNT_RES 40u
#elif defined(__riscv)
#define TGT_NAME "rv32"
/* tgt_icount reads minstret: exact. */
#define TGT_ICOUNT_RES 1u
#else
#error "tgt.h: unknown target"
#endif

/* ---- port ---------------------------------------------------------------- */
/** Write n bytes to the console (semihosting: QEMU's stderr). */
void tgt_write(const char *s, size_t n);
/** Stop QEMU with this exit status (0..255 survive on both targets). */
void tgt_exit(int code) __attribute__((noreturn));
/**
 * Instructions executed since reset (run QEMU with -icount shift=0).
 * Exact on rv32 (minstret); on m4f SysTick based, granularity TGT_ICOUNT_RES.
 */
uint64_t tgt_icount(void);
/** Current stack pointer. */
uintptr_t tgt_sp(void);
/** 1 if a floating-point instruction has executed since reset (FPCA / mstatus.FS). */
int tgt_fpu_used(void);
/** tgt_fpu_used() as sampled by the startup code just before main(). */
extern int tgt_fpu_used_before_main;

/* ---- common -------------------------------------------------------------- */
void tgt_puts(const char *s);            /* no newline added */
void tgt_put_u64(uint64_t v);
void tgt_put_i64(int64_t v);
void tgt_put_hex32(uint32_t v);          /* 0x%08x */
/** x with ndec (<= 9) decimals, by integer arithmetic; |x| < 9.2e18 / 10^ndec. */
void tgt_put_fix(float x, unsigned ndec);
/** "name=value\n" helper for bench and test output. */
void tgt_put_kv(const char *name, uint64_t v);

/** Busy loop of exactly 2 instructions per iteration, n >= 1 (a known count). */
static inline void tgt_spin(uint32_t n)
{
#if defined(__arm__)
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n)::"cc");
#else
    __asm__ volatile("1: addi %0, %0, -1\n\tbnez %0, 1b" : "+r"(n));
#endif
}

/** Stack painting pattern. */
#define TGT_STACK_PAINT 0xC5A3C5A3u
/**
 * Paint the free stack below the caller with TGT_STACK_PAINT, call fn(ctx),
 * and return the peak number of bytes used below the caller's stack
 * pointer during the call (the call's own frame and everything it calls).
 * Returns SIZE_MAX if the paint was used up to __stack_limit (overflow).
 */
size_t tgt_stack_measure(void (*fn)(void *ctx), void *ctx);

extern uint32_t __stack_limit[]; /* lowest stack address (linker script) */
extern uint32_t __stack_top[];   /* initial stack pointer (linker script) */

#endif
