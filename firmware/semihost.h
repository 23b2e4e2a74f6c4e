/*
 * semihost.h: the two semihosting calls of firmware/startup.S, for programs that do not use newlib's
 * stdio (Arm semihosting: BKPT 0xAB with the operation in r0; QEMU needs -semihosting-config enable=on).
 * Without a debugger or an emulator attached, BKPT halts a real core: use these under QEMU only.
 */
#ifndef FIRMWARE_SEMIHOST_H
#define FIRMWARE_SEMIHOST_H

/* Write the NUL-terminated string s to the host's console (SYS_WRITE0). */
void semihost_write0(const char *s);

/* End the program: the emulator exits with status (SYS_EXIT_EXTENDED, ADP_Stopped_ApplicationExit). */
void semihost_exit(int status);

#endif
