/*
 * board.h: what the control loop of main.c needs from the board. The implementation in board_stub.c
 * is a stub: it simulates the craft instead of reading sensors and driving thrusters, and each
 * function says what a real board would do instead.
 *
 * Frames and units (Fossen's, as in open_frame_uuv_f32.h): {n} North-East-Down, {b} x forward,
 * y starboard. eta = [x, y, psi] in {n} [m, m, rad]; nu = [u, v, r] in {b} [m/s, m/s, rad/s];
 * tau = [X, Y, N] in {b} [N, N, N m].
 */
#ifndef BOARD_H
#define BOARD_H

/* Control period [s]: the loop runs at 1 / BOARD_PERIOD_S = 20 Hz. */
#define BOARD_PERIOD_S 0.05f

/* Bring up clocks, the timer, the sensor and thruster buses. */
void board_init(void);

/* Block until the next control tick. */
void board_wait_for_tick(void);

/* Latest pose eta {n} and body velocity nu {b}. May return NaN for a missing measurement. */
void board_read_state(float eta[3], float nu[3]);

/* Command the body-frame force tau {b} (already saturated) to the thruster allocation. */
void board_write_thrust(const float tau[3]);

/* Write a NUL-terminated line of text to the console (debug UART, or the host under QEMU). */
void board_console(const char *text);

#endif
