/*
 * main.c: a minimal control loop for the open-frame UUV (open_frame_uuv, 3 DOF: surge, sway, yaw)
 * with the generated float library and the body-frame tracking controller tau_body
 * (Proposition 3, corrected: docs/errata.md E2).
 *
 * Every period (board.h, 20 Hz): read the state, compute the reference, call tau_body, check its
 * status, saturate each DOF to what the thrusters can deliver, write the thrust. C99, no heap, no
 * recursion, fixed stack; the loop runs LOOP_STEPS periods (a firmware would loop forever) and
 * prints a log line every LOG_EVERY periods and a summary, in integers (mm, N, N m): no printf, so
 * no double-precision code and no heap on the Cortex-M4F.
 *
 * Build (host):   cc -std=c99 -I../../generated/open_frame_uuv/c main.c board_stub.c
 *                    ../../generated/open_frame_uuv/c/open_frame_uuv_f32.c -lm
 * Build (M4F):    see docs/firmware.md (adds -DBOARD_SEMIHOSTING, firmware/startup.S, firmware/mps2_an386.ld)
 */
#include "board.h"

#include "open_frame_uuv_f32.h"

#include <math.h>

#define DOF OPEN_FRAME_UUV_F32_DOF

#ifndef LOOP_STEPS
#define LOOP_STEPS 400u
#endif
#ifndef LOG_EVERY
#define LOG_EVERY 50u
#endif

/* Thrust limits per DOF {b}: what the thruster allocation can deliver in each direction,
 * |X| <= 400 N (surge), |Y| <= 400 N (sway), |N| <= 40 N m (yaw) (example values).
 * Saturation is outside the controller's certificate (the paper assumes unbounded tau): from the
 * stub's initial error (2 m, -2 m, 1 rad) these limits are active for the first 0.7 s and the craft
 * still converges to the circle; with |Y| <= 200 N it does not (the sway damping of this craft,
 * 613 + 164|u| N s/m, needs more than 200 N to close a 2 m sway error at the gains of the vessel file). */
static const float TAU_LIMIT[DOF] = {400.0f, 400.0f, 40.0f};

/* Reference: a circle of radius 10 m, one turn in 60 s, heading along the tangent.
 * eta_d = [R sin(w t), R (1 - cos(w t)), w t] {n}, and its first and second time derivatives. */
#define CIRCLE_RADIUS_M 10.0f
#define CIRCLE_RATE_RAD_S (6.2831853f / 60.0f)

static void reference(float t, float eta_d[DOF], float eta_d_dot[DOF], float eta_d_ddot[DOF])
{
    const float r = CIRCLE_RADIUS_M, w = CIRCLE_RATE_RAD_S;
    float s = sinf(w * t), c = cosf(w * t);
    eta_d[0] = r * s;
    eta_d[1] = r * (1.0f - c);
    eta_d[2] = w * t;
    eta_d_dot[0] = r * w * c;
    eta_d_dot[1] = r * w * s;
    eta_d_dot[2] = w;
    eta_d_ddot[0] = -r * w * w * s;
    eta_d_ddot[1] = r * w * w * c;
    eta_d_ddot[2] = 0.0f;
}

/* Clamp x to [-limit, limit]; *hit is set when it had to. */
static float saturate(float x, float limit, int *hit)
{
    if (x > limit) {
        *hit = 1;
        return limit;
    }
    if (x < -limit) {
        *hit = 1;
        return -limit;
    }
    return x;
}

/* Position error |(x, y) - (x_d, y_d)| in mm (the controller itself wraps the heading error). */
static long position_error_mm(const float eta[DOF], const float eta_d[DOF])
{
    float dx = eta[0] - eta_d[0], dy = eta[1] - eta_d[1];
    return lroundf(1000.0f * sqrtf(dx * dx + dy * dy));
}

/* Text output without printf: append a string or a decimal integer to a line buffer. */
#define LINE_MAX 160u

typedef struct {
    char text[LINE_MAX];
    unsigned len;
} line_t;

static void put_str(line_t *line, const char *s)
{
    while (*s != '\0' && line->len + 1u < LINE_MAX) {
        line->text[line->len++] = *s++;
    }
    line->text[line->len] = '\0';
}

static void put_int(line_t *line, long v)
{
    char digits[24];
    unsigned n = 0;
    unsigned long u = (v < 0) ? 0ul - (unsigned long)v : (unsigned long)v;
    do {
        digits[n++] = (char)('0' + (int)(u % 10ul));
        u /= 10ul;
    } while (u != 0ul);
    if (v < 0) {
        put_str(line, "-");
    }
    while (n > 0u) {
        char one[2];
        one[0] = digits[--n];
        one[1] = '\0';
        put_str(line, one);
    }
}

static void put_vec(line_t *line, const char *label, const float v[DOF])
{
    unsigned i;
    put_str(line, label);
    for (i = 0; i < DOF; ++i) {
        put_str(line, i == 0 ? "[" : " ");
        put_int(line, lroundf(v[i]));
    }
    put_str(line, "]");
}

int main(void)
{
    static const open_frame_uuv_f32_gains_t gains = OPEN_FRAME_UUV_F32_DEFAULT_GAINS; /* Lambda, Pi, Kd of the vessel file */
    float eta[DOF], nu[DOF], eta_d[DOF], eta_d_dot[DOF], eta_d_ddot[DOF], tau[DOF], thrust[DOF];
    float thrust_peak[DOF] = {0.0f, 0.0f, 0.0f};
    unsigned long k, ok = 0, rejected = 0, saturated = 0;
    int last_error = OPEN_FRAME_UUV_OK;
    long error_first = -1, error_last = -1;
    line_t line;
    unsigned i;

    board_init();
    for (k = 0; k < LOOP_STEPS; ++k) {
        const float t = (float)k * BOARD_PERIOD_S; /* time of this tick [s] */
        int rc, hit = 0;

        board_read_state(eta, nu);
        reference(t, eta_d, eta_d_dot, eta_d_ddot);
        rc = open_frame_uuv_f32_tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, &gains, tau);
        if (rc != OPEN_FRAME_UUV_OK) {
            /* NULL pointer, or a NaN/inf measurement (tau is all zeros): command zero thrust for this
             * period and report; a firmware would also count consecutive faults and stop the craft. */
            for (i = 0; i < DOF; ++i) {
                thrust[i] = 0.0f;
            }
            ++rejected;
            last_error = rc;
            line.len = 0;
            put_str(&line, "tick ");
            put_int(&line, (long)k);
            put_str(&line, ": tau_body status ");
            put_int(&line, (long)rc);
            put_str(&line, ", zero thrust\n");
            board_console(line.text);
        } else {
            ++ok;
            for (i = 0; i < DOF; ++i) {
                thrust[i] = saturate(tau[i], TAU_LIMIT[i], &hit);
                thrust_peak[i] = fmaxf(thrust_peak[i], fabsf(thrust[i]));
            }
            saturated += (unsigned long)hit;
            if (error_first < 0) {
                error_first = position_error_mm(eta, eta_d);
            }
            error_last = position_error_mm(eta, eta_d);
            if (k % LOG_EVERY == 0u) {
                line.len = 0;
                put_str(&line, "tick ");
                put_int(&line, (long)k);
                put_str(&line, ": |e| ");
                put_int(&line, error_last);
                put_vec(&line, " mm, tau ", tau);
                put_vec(&line, ", thrust ", thrust);
                put_str(&line, hit ? " saturated\n" : "\n");
                board_console(line.text);
            }
        }
        board_write_thrust(thrust);
        board_wait_for_tick();
    }

    line.len = 0;
    put_str(&line, "firmware_loop: ");
    put_int(&line, (long)LOOP_STEPS);
    put_str(&line, " ticks, ");
    put_int(&line, (long)ok);
    put_str(&line, " ok, ");
    put_int(&line, (long)rejected);
    put_str(&line, " rejected (last status ");
    put_int(&line, (long)last_error);
    put_str(&line, "), ");
    put_int(&line, (long)saturated);
    put_str(&line, " saturated, |e| ");
    put_int(&line, error_first);
    put_str(&line, " -> ");
    put_int(&line, error_last);
    put_vec(&line, " mm, peak thrust ", thrust_peak);
    put_str(&line, "\n");
    board_console(line.text);
    return 0;
}
