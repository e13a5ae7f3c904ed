/*
 * startup.c - C part of the RV32IMF QEMU port's start-up, the trap report,
 * console and exit.
 *
 * Console: semihosting (semihost.c), so that output costs the same number
 * of instructions on every run; rv32_uart_write() drives the virt board's
 * 16550 UART at 0x10000000 (QEMU -serial stdio) instead, but polls it for
 * space, so the instruction count then depends on the host.
 * Exit: the sifive_test device at 0x100000: 0x5555 = pass (status 0),
 * (code << 16) | 0x3333 = fail with status code.
 */
#include <stdint.h>

#include "rv32.h"
#include "semihost.h"
#include "tgt.h"

#define UART_THR (*(volatile uint8_t *)0x10000000u)
#define UART_LSR (*(volatile uint8_t *)0x10000005u)
#define UART_LSR_THRE 0x20u
#define SIFIVE_TEST (*(volatile uint32_t *)0x00100000u)
#define SIFIVE_TEST_PASS 0x5555u
#define SIFIVE_TEST_FAIL 0x3333u
#define MSTATUS_FS_MASK (3u << 13)
#define MSTATUS_FS_DIRTY (3u << 13)

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];

int main(void);
void rv32_c_start(void) __attribute__((noreturn));
void rv32_trap(void) __attribute__((noreturn));

int tgt_fpu_used_before_main;

void rv32_c_start(void)
{
    volatile uint32_t *dst = __data_start;
    const volatile uint32_t *src = __data_load;
    if (src != dst) {
        while (dst < __data_end) {
            *dst++ = *src++;
        }
    }
    for (dst = __bss_start; dst < __bss_end; dst++) {
        *dst = 0u;
    }
    tgt_fpu_used_before_main = tgt_fpu_used();
    tgt_exit(main());
}

void tgt_write(const char *s, size_t n)
{
    semihost_write(s, n);
}

void rv32_uart_write(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        while ((UART_LSR & UART_LSR_THRE) == 0u) {
        }
        UART_THR = (uint8_t)s[i];
    }
}

void tgt_exit(int code)
{
    uint32_t c = (uint32_t)code & 0xFFFFu;
    for (;;) {
        SIFIVE_TEST = c == 0u ? SIFIVE_TEST_PASS : (c << 16) | SIFIVE_TEST_FAIL;
    }
}

uintptr_t tgt_sp(void)
{
    uintptr_t sp;
    __asm__ volatile("mv %0, sp" : "=r"(sp));
    return sp;
}

int tgt_fpu_used(void)
{
    uint32_t mstatus;
    __asm__ volatile("csrr %0, mstatus" : "=r"(mstatus));
    return (mstatus & MSTATUS_FS_MASK) == MSTATUS_FS_DIRTY;
}

void rv32_trap(void)
{
    uint32_t mcause, mepc, mtval;
    __asm__ volatile("csrr %0, mcause" : "=r"(mcause));
    __asm__ volatile("csrr %0, mepc" : "=r"(mepc));
    __asm__ volatile("csrr %0, mtval" : "=r"(mtval));
    tgt_puts("\nFAULT mcause=");
    tgt_put_hex32(mcause);
    tgt_puts(" mepc=");
    tgt_put_hex32(mepc);
    tgt_puts(" mtval=");
    tgt_put_hex32(mtval);
    tgt_puts("\n");
    tgt_exit(TGT_EXIT_FAULT);
}
