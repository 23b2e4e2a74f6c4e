/*
 * fuzz_controller.c: libFuzzer harness of one tracking controller (tau_body or tau_inertial) of one
 * vessel, double or float. Build (fuzz/run.py does this for every vessel, function and precision):
 *
 *   clang -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined,float-divide-by-zero,float-cast-overflow \
 *         -fno-sanitize-recover=all -I generated/rexrov/c -DFUZZ_HEADER='"rexrov.h"' -DFUZZ_PREFIX=rexrov \
 *         -DFUZZ_LIB_UPPER=REXROV -DFUZZ_UPPER=REXROV -DFUZZ_FLOAT=0 -DFUZZ_FUNCTION=tau_body \
 *         fuzz/fuzz_controller.c generated/rexrov/c/rexrov.c -lm
 *
 * Inputs, in the API order: eta, nu, eta_d, eta_d_dot, eta_d_ddot (DOF each), then the gains Lambda, Pi,
 * Kd (DOF x DOF each, row-major); output tau (DOF), the body-frame force. Decoder and oracle:
 * fuzz_common.h.
 */
#define FUZZ_STR2(x) #x
#define FUZZ_STR(x) FUZZ_STR2(x)
#define FUZZ_FUNCTION_NAME FUZZ_STR(FUZZ_FUNCTION)

#include "fuzz_common.h"

#define N_VEC ((size_t)FUZZ_DOF)
#define N_GAIN ((size_t)FUZZ_DOF * (size_t)FUZZ_DOF)
#define N_IN (5u * N_VEC + 3u * N_GAIN)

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
    FUZZ_GAINS_T gains;
    size_t i;
    int rc, rc2;
    fuzz_range_pose(lo, hi, 0u, (fuzz_real)100.0, (fuzz_real)4.0);         /* eta: m, rad */
    fuzz_range_pose(lo, hi, N_VEC, (fuzz_real)5.0, (fuzz_real)2.0);        /* nu: m/s, rad/s */
    fuzz_range_pose(lo, hi, 2u * N_VEC, (fuzz_real)100.0, (fuzz_real)8.0); /* eta_d: m, rad (unwrapped) */
    fuzz_range_pose(lo, hi, 3u * N_VEC, (fuzz_real)5.0, (fuzz_real)2.0);   /* eta_d_dot: m/s, rad/s */
    fuzz_range_pose(lo, hi, 4u * N_VEC, (fuzz_real)2.0, (fuzz_real)2.0);   /* eta_d_ddot: m/s^2, rad/s^2 */
    fuzz_range_gain(lo, hi, 5u * N_VEC, (fuzz_real)5.0);                   /* Lambda: 1/s */
    fuzz_range_gain(lo, hi, 5u * N_VEC + N_GAIN, (fuzz_real)5.0);          /* Pi */
    fuzz_range_gain(lo, hi, 5u * N_VEC + 2u * N_GAIN, (fuzz_real)5000.0);  /* Kd: N s/m, N m s/rad */
    fuzz_decode(&s, x, N_IN, lo, hi);
    for (i = 0; i < N_GAIN; ++i) {
        gains.Lambda[i] = x[5u * N_VEC + i];
        gains.Pi[i] = x[5u * N_VEC + N_GAIN + i];
        gains.Kd[i] = x[5u * N_VEC + 2u * N_GAIN + i];
    }
    fuzz_prefill(tau, N_VEC);
    fuzz_prefill(tau2, N_VEC);
    rc = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, &gains, tau);
    rc2 = FUZZ_FN(FUZZ_FUNCTION)(x, x + N_VEC, x + 2u * N_VEC, x + 3u * N_VEC, x + 4u * N_VEC, &gains, tau2);
    fuzz_check(x, N_IN, N_VEC == 6u ? x[4] : (fuzz_real)0.0, rc, tau, rc2, tau2, N_VEC);
    return 0;
}
