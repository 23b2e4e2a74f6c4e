/*
 * fuzz_controller.c: libFuzzer harness of one tracking controller (tau_body or tau_inertial, or with
 * -DFUZZ_INTEGRAL=1 tau_body_integral or tau_inertial_integral) of one vessel, double or float. Build
 * (fuzz/run.py does this for every vessel, function and precision):
 *
 *   clang -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined,float-divide-by-zero,float-cast-overflow \
 *         -fno-sanitize-recover=all -I generated/rexrov/c -DFUZZ_HEADER='"rexrov.h"' -DFUZZ_PREFIX=rexrov \
 *         -DFUZZ_LIB_UPPER=REXROV -DFUZZ_UPPER=REXROV -DFUZZ_FLOAT=0 -DFUZZ_FUNCTION=tau_body \
 *         fuzz/fuzz_controller.c generated/rexrov/c/rexrov.c -lm
 *
 * Inputs, in the API order: eta, nu, eta_d, eta_d_dot, eta_d_ddot (DOF each), then the gains Lambda, Pi,
 * Kd (DOF x DOF each, row-major); output tau (DOF), the body-frame force. The laws with integral action
 * also take the integrator state z (DOF, after eta_d_ddot) and the gain Ki (after Kd), and return z_dot
 * (DOF) after tau; the oracle checks both outputs. Decoder and oracle: fuzz_common.h.
 */
#define FUZZ_STR2(x) #x
#define FUZZ_STR(x) FUZZ_STR2(x)
#define FUZZ_FUNCTION_NAME FUZZ_STR(FUZZ_FUNCTION)

#include "fuzz_common.h"

#ifndef FUZZ_INTEGRAL
#define FUZZ_INTEGRAL 0
#endif

#define N_VEC ((size_t)FUZZ_DOF)
#define N_GAIN ((size_t)FUZZ_DOF * (size_t)FUZZ_DOF)
#if FUZZ_INTEGRAL
#define N_VECTORS 6u /* eta, nu, eta_d, eta_d_dot, eta_d_ddot, z */
#define N_GAINS 4u   /* Lambda, Pi, Kd, Ki */
#define N_OUT (2u * N_VEC)
#define FUZZ_CONTROLLER_GAINS_T FUZZ_FN(integral_gains_t)
#else
#define N_VECTORS 5u
#define N_GAINS 3u
#define N_OUT N_VEC
#define FUZZ_CONTROLLER_GAINS_T FUZZ_GAINS_T
#endif
#define N_IN (N_VECTORS * N_VEC + N_GAINS * N_GAIN)
#define GAIN_AT (N_VECTORS * N_VEC)

/* Physical range of a gain matrix: diagonal in [0, d], off-diagonal in [-d/10, d/10]. */
static void fuzz_range_gain(fuzz_real *lo, fuzz_real *hi, size_t at, fuzz_real d)
{
    size_t i, j;
    for (i = 0; i < (size_t)FUZZ_DOF; ++i) {
        for (j = 0; j < (size_t)FUZZ_DOF; ++j) {
            const size_t k = at + i * (size_t)FUZZ_DOF + j;
            if (i == j) {
                fuzz_range(lo, hi, k, 1u, (fuzz_real)0.0, d);
            } else {
                fuzz_range(lo, hi, k, 1u, -d / (fuzz_real)10.0, d / (fuzz_real)10.0);
            }
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_stream_t s = {data, size, 0u};
    fuzz_real x[FUZZ_MAX_SCALARS], lo[FUZZ_MAX_SCALARS], hi[FUZZ_MAX_SCALARS];
    fuzz_real tau[FUZZ_MAX_OUT], tau2[FUZZ_MAX_OUT];
    FUZZ_CONTROLLER_GAINS_T gains;
    size_t i;
    int rc, rc2;
    fuzz_range_pose(lo, hi, 0u, (fuzz_real)100.0, (fuzz_real)4.0);         /* eta: m, rad */
    fuzz_range_pose(lo, hi, N_VEC, (fuzz_real)5.0, (fuzz_real)2.0);        /* nu: m/s, rad/s */
    fuzz_range_pose(lo, hi, 2u * N_VEC, (fuzz_real)100.0, (fuzz_real)8.0); /* eta_d: m, rad (unwrapped) */
    fuzz_range_pose(lo, hi, 3u * N_VEC, (fuzz_real)5.0, (fuzz_real)2.0);   /* eta_d_dot: m/s, rad/s */
    fuzz_range_pose(lo, hi, 4u * N_VEC, (fuzz_real)2.0, (fuzz_real)2.0);   /* eta_d_ddot: m/s^2, rad/s^2 */
#if FUZZ_INTEGRAL
    fuzz_range_pose(lo, hi, 5u * N_VEC, (fuzz_real)100.0, (fuzz_real)8.0); /* z: m, rad */
#endif
    fuzz_range_gain(lo, hi, GAIN_AT, (fuzz_real)5.0);                      /* Lambda: 1/s */
    fuzz_range_gain(lo, hi, GAIN_AT + N_GAIN, (fuzz_real)5.0);             /* Pi */
    fuzz_range_gain(lo, hi, GAIN_AT + 2u * N_GAIN, (fuzz_real)5000.0);     /* Kd: N s/m, N m s/rad */
#if FUZZ_INTEGRAL
    fuzz_range_gain(lo, hi, GAIN_AT + 3u * N_GAIN, (fuzz_real)2500.0);     /* Ki: N/m, N m/rad */
#endif
    fuzz_decode(&s, x, N_IN, lo, hi);
    for (i = 0; i < N_GAIN; ++i) {
        gains.Lambda[i] = x[GAIN_AT + i];
        gains.Pi[i] = x[GAIN_AT + N_GAIN + i];
        gains.Kd[i] = x[GAIN_AT + 2u * N_GAIN + i];
#if FUZZ_INTEGRAL
        gains.Ki[i] = x[GAIN_AT + 3u * N_GAIN + i];
#endif
    }
    fuzz_prefill(tau, N_OUT);
    fuzz_prefill(tau2, N_OUT);
#if FUZZ_INTEGRAL
    rc = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, x + 5u * N_VEC, &gains, tau, tau + N_VEC);
    rc2 = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, x + 5u * N_VEC, &gains, tau2, tau2 + N_VEC);
#else
    rc = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, &gains, tau);
    rc2 = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, &gains, tau2);
#endif
    fuzz_check(x, N_IN, N_VEC == 6u ? x[4] : (fuzz_real)0.0, rc, tau, rc2, tau2, N_OUT);
    return 0;
}
