/*
 * startup.c - reset and exception vectors of the Cortex-M4F QEMU port
 * (mps2-an386: code at 0x00000000, RAM at 0x20000000, see link.ld).
 *
 * Reset: enable the FPU (CPACR: full access to CP10/CP11) before anything
 * can execute a floating-point instruction, copy .data from its load
 * address, zero .bss, start SysTick, call main(), exit through
 * semihosting with main's return value. Every fault prints its name and
 * the fault status registers and exits with TGT_EXIT_FAULT.
 */
#include <stdint.h>

#include "m4f.h"
#include "tgt.h"

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)
#define SCB_CFSR (*(volatile uint32_t *)0xE000ED28u)
#define SCB_HFSR (*(volatile uint32_t *)0xE000ED2Cu)
#define SCB_MMFAR (*(volatile uint32_t *)0xE000ED34u)
#define SCB_BFAR (*(volatile uint32_t *)0xE000ED38u)
#define CPACR_CP10_CP11_FULL (0xFu << 20)

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];

int main(void);
void Reset_Handler(void) __attribute__((noreturn));
static void Fault_Handler(void);
static void Unused_Handler(void);

int tgt_fpu_used_before_main;

typedef union {
    void (*fn)(void);
    void *sp;
} m4f_vector;

__attribute__((section(".vectors"), used)) static const m4f_vector vectors[16] = {
    {.sp = __stack_top},     {.fn = Reset_Handler},  {.fn = Fault_Handler},  /* NMI */
    {.fn = Fault_Handler},   /* HardFault */        {.fn = Fault_Handler},  /* MemManage */
    {.fn = Fault_Handler},   /* BusFault */         {.fn = Fault_Handler},  /* UsageFault */
    {.fn = 0},               {.fn = 0},             {.fn = 0},
    {.fn = 0},               {.fn = Unused_Handler}, /* SVCall */
    {.fn = Unused_Handler},  /* DebugMon */         {.fn = 0},
    {.fn = Unused_Handler},  /* PendSV */           {.fn = SysTick_Handler},
};

void Reset_Handler(void)
{
    SCB_CPACR |= CPACR_CP10_CP11_FULL;
    __asm__ volatile("dsb\n\tisb" ::: "memory");

    volatile uint32_t *dst = __data_start;
    const volatile uint32_t *src = __data_load;
    while (dst < __data_end) {
        *dst++ = *src++;
    }
    for (dst = __bss_start; dst < __bss_end; dst++) {
        *dst = 0u;
    }
    m4f_clock_init();
    tgt_fpu_used_before_main = tgt_fpu_used();
    tgt_exit(main());
}

uintptr_t tgt_sp(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

int tgt_fpu_used(void)
{
    uint32_t control;
    __asm__ volatile("mrs %0, control" : "=r"(control));
    return (control & 0x4u) != 0u; /* CONTROL.FPCA */
}

static void Fault_Handler(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    tgt_puts("\nFAULT exception=");
    tgt_put_u64(ipsr & 0x1FFu);
    tgt_puts(" CFSR=");
    tgt_put_hex32(SCB_CFSR);
    tgt_puts(" HFSR=");
    tgt_put_hex32(SCB_HFSR);
    tgt_puts(" MMFAR=");
    tgt_put_hex32(SCB_MMFAR);
    tgt_puts(" BFAR=");
    tgt_put_hex32(SCB_BFAR);
    tgt_puts("\n");
    tgt_exit(TGT_EXIT_FAULT);
}

static void Unused_Handler(void)
{
    tgt_puts("\nFAULT unexpected exception\n");
    tgt_exit(TGT_EXIT_FAULT);
}
