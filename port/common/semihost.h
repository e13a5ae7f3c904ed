/*
 * semihost.h - ARM/RISC-V semihosting as used by the QEMU ports. Run QEMU
 * with -semihosting-config enable=on,target=native; the output appears on
 * QEMU's stderr. A semihosting call is one trap handled by QEMU before the
 * next instruction, so output never changes the instruction count (a UART
 * polled for space would, depending on the host).
 */
#ifndef SEMIHOST_H
#define SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

#define SEMIHOST_SYS_WRITE0 0x04u        /* write a NUL-terminated string */
#define SEMIHOST_SYS_EXIT_EXTENDED 0x20u /* exit with an arbitrary status */
#define SEMIHOST_ADP_APP_EXIT 0x20026u   /* ADP_Stopped_ApplicationExit */

/** The trap itself: operation op, argument block arg; per port. */
uintptr_t semihost_call(uintptr_t op, const void *arg);
/** Write n bytes (in chunks through SYS_WRITE0). */
void semihost_write(const char *s, size_t n);
/** Leave QEMU with exit status code (SYS_EXIT_EXTENDED). */
void semihost_exit(int code) __attribute__((noreturn));

#endif
