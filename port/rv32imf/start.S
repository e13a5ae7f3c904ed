/*
 * start.S - reset entry of the RV32IMF QEMU port (virt, -bios none: QEMU
 * jumps to the ELF entry at 0x80000000 in machine mode).
 *
 * Sets sp and gp, points mtvec at the trap handler, sets mstatus.FS =
 * Initial so that floating-point instructions do not trap (FS = Off at
 * reset), then calls rv32_c_start (startup.c). No FP instruction or
 * fcsr write here: fcsr is 0 at reset, and FS must stay Initial until the
 * program's first FP instruction (tgt_fpu_used).
 */
    .section .text.start, "ax"
    .globl _start
_start:
    la      sp, __stack_top
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    la      t0, rv32_trap_entry
    csrw    mtvec, t0
    li      t0, 0x2000          /* mstatus.FS = 01 (Initial) */
    csrs    mstatus, t0
    call    rv32_c_start
1:  j       1b

    .balign 4
    .globl rv32_trap_entry
rv32_trap_entry:
    la      sp, __stack_top     /* the program is over: reuse the stack */
    call    rv32_trap
2:  j       2b
