/* rv32.h - internal interfaces of the RV32IMF QEMU port (virt). */
#ifndef RV32_H
#define RV32_H

#include <stddef.h>
#include <stdint.h>

#define RV32_MTIME_HZ 10000000u /* virt CLINT timebase */

/** Instructions retired since reset (exact under -icount shift=0). */
uint64_t rv32_minstret(void);
/** Cycles since reset (under -icount, equal to the instruction count). */
uint64_t rv32_mcycle(void);
/** CLINT mtime, RV32_MTIME_HZ ticks of virtual time since reset. */
uint64_t rv32_mtime(void);
/** Write to the 16550 UART, polling for space (not instruction-exact). */
void rv32_uart_write(const char *s, size_t n);

#endif
