/*
 * link.ld - RV32IMF QEMU port, board virt with -bios none: everything in
 * the DRAM at 0x80000000, loaded there by QEMU (so .data needs no copy:
 * its load and run addresses coincide). The stack is a fixed region so
 * that it can be painted.
 */
OUTPUT_ARCH("riscv")
ENTRY(_start)

MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 16M
}

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 64K;

SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
    } > RAM
    .rodata : {
        . = ALIGN(8);
        *(.rodata .rodata.* .srodata .srodata.*)
    } > RAM
    .data : ALIGN(8) {
        __data_start = .;
        *(.data .data.*)
        __global_pointer$ = . + 0x800;
        *(.sdata .sdata.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.sbss .sbss.* .bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    .stack (NOLOAD) : {
        . = ALIGN(16);
        __stack_limit = .;
        . += STACK_SIZE;
        . = ALIGN(16);
        __stack_top = .;
    } > RAM
}
