/*
 * startup.S: reset and exception entry for a Cortex-M4F (ARMv7E-M with FPv4-SP) on the MPS2 AN386
 * board, as emulated by qemu-system-arm -M mps2-an386. Written for this project; used with
 * mps2_an386.ld and newlib's semihosting library librdimon (link with -nostartfiles
 * --specs=rdimon.specs, so newlib's own crt0 is not used).
 *
 * Reset_Handler, in this order:
 *   1. enables the FPU (CPACR: full access to CP10 and CP11) before any floating-point
 *      instruction can run: code built with -mfloat-abi=hard uses s0-s15 for arguments, and an
 *      FPU instruction with the coprocessor disabled faults (UsageFault NOCP);
 *   2. copies the initial values of .data from their load address (__data_load, in SSRAM1) to
 *      __data_start..__data_end (SSRAM2/3);
 *   3. zeroes .bss (__bss_start..__bss_end);
 *   4. opens the semihosting standard streams (newlib's initialise_monitor_handles), so that
 *      printf reaches the host's terminal (only if the program links newlib's stdio);
 *   5. calls main(void), flushes every stdio stream (fflush(NULL), idem);
 *   6. exits through the semihosting call SYS_EXIT_EXTENDED with main's return value as the
 *      exit status, which QEMU (-semihosting-config enable=on,target=native) returns as its own
 *      exit status.
 * Any other exception (NMI, HardFault, MemManage, BusFault, UsageFault, SVC, DebugMon, PendSV,
 * SysTick; no interrupt is enabled) prints one line through semihosting and exits with status
 * 128 + the exception number (HardFault: 131), so a fault ends the run instead of hanging it.
 * No C runtime constructors are run (C99 code has none).
 */
    .syntax unified
    .cpu cortex-m4
    .fpu fpv4-sp-d16
    .thumb

    .equ CPACR, 0xE000ED88               /* Coprocessor Access Control Register (SCB) */
    .equ SEMIHOST_SYS_WRITE0, 0x04       /* write a NUL-terminated string to the debug console */
    .equ SEMIHOST_SYS_EXIT_EXTENDED, 0x20
    .equ ADP_STOPPED_APPLICATION_EXIT, 0x20026

/* Vector table: the 16 system entries of ARMv7-M, at address 0 (VTOR's reset value). */
    .section .isr_vector, "a", %progbits
    .align 2
    .global vector_table
vector_table:
    .word __stack_top                    /*  0: initial main stack pointer */
    .word Reset_Handler                  /*  1: reset */
    .word Default_Handler                /*  2: NMI */
    .word Default_Handler                /*  3: HardFault */
    .word Default_Handler                /*  4: MemManage */
    .word Default_Handler                /*  5: BusFault */
    .word Default_Handler                /*  6: UsageFault */
    .word 0, 0, 0, 0                     /*  7-10: reserved */
    .word Default_Handler                /* 11: SVCall */
    .word Default_Handler                /* 12: DebugMonitor */
    .word 0                              /* 13: reserved */
    .word Default_Handler                /* 14: PendSV */
    .word Default_Handler                /* 15: SysTick */
    .size vector_table, . - vector_table

    .weak initialise_monitor_handles
    .weak fflush

    .text

    .thumb_func
    .global Reset_Handler
    .type Reset_Handler, %function
Reset_Handler:
    /* 1. FPU on: CPACR bits 20-23 = 0b1111 (CP10, CP11 full access), then barriers. */
    ldr r0, =CPACR
    ldr r1, [r0]
    orr r1, r1, #(0xF << 20)
    str r1, [r0]
    dsb
    isb

    /* 2. .data: word copy from __data_load to __data_start..__data_end (both 4-byte aligned). */
    ldr r0, =__data_load
    ldr r1, =__data_start
    ldr r2, =__data_end
1:  cmp r1, r2
    bhs 2f
    ldr r3, [r0], #4
    str r3, [r1], #4
    b 1b

    /* 3. .bss: zero __bss_start..__bss_end. */
2:  ldr r1, =__bss_start
    ldr r2, =__bss_end
    movs r3, #0
3:  cmp r1, r2
    bhs 4f
    str r3, [r1], #4
    b 3b

    /* 4. stdin/stdout/stderr through semihosting (librdimon), if the program uses newlib's stdio:
     *    both symbols are weak references, so a program without stdio links neither (nor malloc). */
4:  ldr r0, =initialise_monitor_handles
    cbz r0, 5f
    blx r0

    /* 5. main, then flush all streams (if stdio is linked); keep main's status in r4 (callee-saved). */
5:  bl main
    mov r4, r0
    ldr r1, =fflush
    cbz r1, 6f
    movs r0, #0
    blx r1

    /* 6. SYS_EXIT_EXTENDED {ADP_Stopped_ApplicationExit, status}: QEMU exits with status. */
6:  mov r0, r4
    b semihost_exit
    .size Reset_Handler, . - Reset_Handler

/* semihost_exit(int status): never returns. The parameter block lives on the stack. */
    .thumb_func
    .global semihost_exit
    .type semihost_exit, %function
semihost_exit:
    sub sp, sp, #8
    ldr r1, =ADP_STOPPED_APPLICATION_EXIT
    str r1, [sp]
    str r0, [sp, #4]
    movs r0, #SEMIHOST_SYS_EXIT_EXTENDED
    mov r1, sp
    bkpt 0xab
7:  b 7b                                 /* not reached under QEMU; a debugger would stop here */
    .size semihost_exit, . - semihost_exit

/* semihost_write0(const char *s): write a NUL-terminated string to the host's console (SYS_WRITE0). */
    .thumb_func
    .global semihost_write0
    .type semihost_write0, %function
semihost_write0:
    mov r1, r0
    movs r0, #SEMIHOST_SYS_WRITE0
    bkpt 0xab
    bx lr
    .size semihost_write0, . - semihost_write0

/* Every exception other than reset: report it and exit with status 128 + exception number. */
    .thumb_func
    .global Default_Handler
    .type Default_Handler, %function
Default_Handler:
    movs r0, #SEMIHOST_SYS_WRITE0
    ldr r1, =fault_message
    bkpt 0xab
    mrs r0, ipsr
    ubfx r0, r0, #0, #9                  /* IPSR[8:0]: the exception number */
    add r0, r0, #128
    b semihost_exit
    .size Default_Handler, . - Default_Handler

    .section .rodata.fault_message, "a", %progbits
fault_message:
    .asciz "startup.S: unexpected exception (exit status = 128 + exception number)\n"
