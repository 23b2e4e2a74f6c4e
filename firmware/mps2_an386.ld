/*
 * mps2_an386.ld: linker script for the Arm MPS2 board with the AN386 FPGA image (Cortex-M4 with
 * FPU), as QEMU models it (qemu-system-arm -M mps2-an386). Written for this project.
 *
 * Memory map (QEMU 7.2 hw/arm/mps2.c; check with `info mtree` in the QEMU monitor):
 *   0x00000000 - 0x003fffff  ZBT SSRAM1, 4 MiB: code and read-only data. The core boots from
 *                            address 0 (VTOR reset value 0): initial SP at 0x0, reset vector at 0x4.
 *   0x20000000 - 0x203fffff  ZBT SSRAM2/3, 4 MiB: .data, .bss, heap, stack.
 * QEMU loads every segment of the ELF at its load address (LMA); the initial values of .data
 * are stored after the read-only data in SSRAM1 and copied to SSRAM2/3 by Reset_Handler.
 *
 * Symbols used by startup.S: __data_load, __data_start, __data_end, __bss_start, __bss_end,
 * __stack_top. Symbols used by newlib's _sbrk (librdimon): end (start of the heap); the heap
 * grows up to the stack limit __stack_limit.
 */
ENTRY(Reset_Handler)

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x10000;   /* 64 KiB of main stack */

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS
{
    .isr_vector : {
        KEEP(*(.isr_vector))
    } > CODE

    .text : {
        *(.text .text.* .gnu.linkonce.t.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
        KEEP(*(.init)) KEEP(*(.fini))
    } > CODE

    .rodata : {
        . = ALIGN(4);
        *(.rodata .rodata.* .gnu.linkonce.r.*)
        . = ALIGN(4);
    } > CODE

    /* Exception-unwinding tables of newlib (libgcc); unused, kept so that the link does not fail. */
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
    .ARM.exidx : {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > CODE

    /* Constructor tables (C has none; newlib's __libc_init_array walks them if called). */
    .init_array : {
        . = ALIGN(4);
        PROVIDE_HIDDEN(__preinit_array_start = .);
        KEEP(*(.preinit_array))
        PROVIDE_HIDDEN(__preinit_array_end = .);
        PROVIDE_HIDDEN(__init_array_start = .);
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        PROVIDE_HIDDEN(__init_array_end = .);
        PROVIDE_HIDDEN(__fini_array_start = .);
        KEEP(*(SORT(.fini_array.*)))
        KEEP(*(.fini_array))
        PROVIDE_HIDDEN(__fini_array_end = .);
        . = ALIGN(4);
    } > CODE

    .data : {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.* .gnu.linkonce.d.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* .gnu.linkonce.b.*)
        *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    /* Heap (newlib's malloc, used by its stdio only): from `end` up to the stack. */
    . = ALIGN(8);
    PROVIDE(end = .);
    PROVIDE(_end = .);
    PROVIDE(__end__ = .);

    /* Main stack at the top of SSRAM2/3, full-descending, 8-byte aligned (AAPCS). */
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __stack_top - STACK_SIZE;
    ASSERT(__stack_limit >= end, "mps2_an386.ld: .data + .bss overlap the stack")

    /DISCARD/ : { *(.note.GNU-stack) }
}
