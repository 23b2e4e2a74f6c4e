/*
 * board_stub.c: a stub board for the control loop of main.c. It runs on a desktop (host gcc) and on
 * a Cortex-M4F under QEMU (build with -DBOARD_SEMIHOSTING and firmware/startup.S: the console is
 * the semihosting SYS_WRITE0 call). No heap, no stdio on the M4F.
 *
 * Instead of hardware, the stub simulates the craft: the thrust written by board_write_thrust is
 * held for one period, and board_wait_for_tick integrates the body-frame port-Hamiltonian model
 * (eq. pH-body, open_frame_uuv_f32_f_body: state eta and p_b = M nu) over that period with one RK4
 * step. The state is file-scope: the stub is the "hardware", not reentrant, like a real board.
 * Each function says what a real board does instead.
 */
#include "board.h"

#include "open_frame_uuv_f32.h"

#include <math.h>

#ifdef BOARD_SEMIHOSTING
#include "semihost.h"
#else
#include <stdio.h>
#endif

/* Tick at which board_read_state returns NaN for the surge velocity, to exercise the status check. */
#ifndef BOARD_FAULT_TICK
#define BOARD_FAULT_TICK 100u
#endif

/* Initial pose of the simulated craft {n} [m, m, rad], at rest: 2 m, -2 m, 1 rad off the reference at t = 0. */
static const float INITIAL_ETA[3] = {2.0f, -2.0f, 1.0f};

static float sim_eta[3];      /* pose {n} */
static float sim_p_b[3];      /* body momentum p_b = M nu {b} [kg m/s, kg m/s, kg m^2/s] */
static float sim_tau[3];      /* thrust held over the current period {b} */
static float sim_m_inv[9];    /* M^-1, row-major */
static unsigned long sim_tick;

/* M^-1 of the 3 x 3 inertia by the adjugate (M is symmetric positive definite: det > 0). */
static void invert3(const float m[9], float inv[9])
{
    float c00 = m[4] * m[8] - m[5] * m[7];
    float c01 = m[5] * m[6] - m[3] * m[8];
    float c02 = m[3] * m[7] - m[4] * m[6];
    float det = m[0] * c00 + m[1] * c01 + m[2] * c02;
    float r = 1.0f / det;
    inv[0] = c00 * r;
    inv[1] = (m[2] * m[7] - m[1] * m[8]) * r;
    inv[2] = (m[1] * m[5] - m[2] * m[4]) * r;
    inv[3] = c01 * r;
    inv[4] = (m[0] * m[8] - m[2] * m[6]) * r;
    inv[5] = (m[2] * m[3] - m[0] * m[5]) * r;
    inv[6] = c02 * r;
    inv[7] = (m[1] * m[6] - m[0] * m[7]) * r;
    inv[8] = (m[0] * m[4] - m[1] * m[3]) * r;
}

void board_init(void)
{
    /* A real board: clocks, the control timer at 1 / BOARD_PERIOD_S, the INS/DVL and ESC buses. */
    float m[9];
    unsigned i;
    (void)open_frame_uuv_f32_mass_matrix(m);
    invert3(m, sim_m_inv);
    for (i = 0; i < 3u; ++i) {
        sim_eta[i] = INITIAL_ETA[i];
        sim_p_b[i] = 0.0f;
        sim_tau[i] = 0.0f;
    }
    sim_tick = 0u;
}

/* x + h k (6 entries: [eta; p_b]). */
static void axpy6(const float x[6], float h, const float k[6], float out[6])
{
    unsigned i;
    for (i = 0; i < 6u; ++i) {
        out[i] = x[i] + h * k[i];
    }
}

void board_wait_for_tick(void)
{
    /* A real board: sleep (WFI) until the timer interrupt of the next period. The stub advances
     * the simulated craft by one period under the held thrust (RK4 on f_body). */
    const float h = BOARD_PERIOD_S;
    float x[6], k1[6], k2[6], k3[6], k4[6], y[6];
    unsigned i;
    for (i = 0; i < 3u; ++i) {
        x[i] = sim_eta[i];
        x[3u + i] = sim_p_b[i];
    }
    (void)open_frame_uuv_f32_f_body(x, x + 3, sim_tau, k1);
    axpy6(x, 0.5f * h, k1, y);
    (void)open_frame_uuv_f32_f_body(y, y + 3, sim_tau, k2);
    axpy6(x, 0.5f * h, k2, y);
    (void)open_frame_uuv_f32_f_body(y, y + 3, sim_tau, k3);
    axpy6(x, h, k3, y);
    (void)open_frame_uuv_f32_f_body(y, y + 3, sim_tau, k4);
    for (i = 0; i < 6u; ++i) {
        x[i] += h / 6.0f * (k1[i] + 2.0f * k2[i] + 2.0f * k3[i] + k4[i]);
    }
    for (i = 0; i < 3u; ++i) {
        sim_eta[i] = x[i];
        sim_p_b[i] = x[3u + i];
    }
    ++sim_tick;
}

void board_read_state(float eta[3], float nu[3])
{
    /* A real board: the latest INS pose (x, y from GNSS/USBL, psi from the compass) and the DVL
     * and gyro velocities, time-aligned to the tick. The stub returns the simulated state, and
     * NaN for u at tick BOARD_FAULT_TICK (a lost DVL message). */
    unsigned i, j;
    for (i = 0; i < 3u; ++i) {
        eta[i] = sim_eta[i];
        nu[i] = 0.0f;
        for (j = 0; j < 3u; ++j) {
            nu[i] += sim_m_inv[3u * i + j] * sim_p_b[j];
        }
    }
    if (sim_tick == BOARD_FAULT_TICK) {
        nu[0] = NAN;
    }
}

void board_write_thrust(const float tau[3])
{
    /* A real board: thrust allocation (tau = B f, f = B^+ tau), then the ESC commands. The stub
     * holds tau as the simulated craft's input for the next period. */
    unsigned i;
    for (i = 0; i < 3u; ++i) {
        sim_tau[i] = tau[i];
    }
}

void board_console(const char *text)
{
    /* A real board: the debug UART. */
#ifdef BOARD_SEMIHOSTING
    semihost_write0(text);
#else
    (void)fputs(text, stdout);
#endif
}
