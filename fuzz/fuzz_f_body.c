/*
 * fuzz_f_body.c: libFuzzer harness of the body-frame port-Hamiltonian vector field f_body of one
 * vessel, double or float (build: as fuzz_controller.c, without -DFUZZ_FUNCTION; fuzz/run.py).
 *
 * Inputs, in the API order: eta (pose in {n}: m, rad), p_b (body momentum M nu: kg m/s, kg m^2/s),
 * tau (body-frame force: N, N m), DOF each; output [eta_dot; p_b_dot] (2 DOF). Decoder and oracle:
 * fuzz_common.h.
 */
#define FUZZ_FUNCTION_NAME "f_body"

#include "fuzz_common.h"

#define N_VEC ((size_t)FUZZ_DOF)
#define N_IN (3u * N_VEC)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_stream_t s = {data, size, 0u};
    fuzz_real x[FUZZ_MAX_SCALARS], lo[FUZZ_MAX_SCALARS], hi[FUZZ_MAX_SCALARS];
    fuzz_real out[FUZZ_MAX_OUT], out2[FUZZ_MAX_OUT];
    int rc, rc2;
    fuzz_range_pose(lo, hi, 0u, (fuzz_real)100.0, (fuzz_real)4.0);         /* eta: m, rad */
    fuzz_range_pose(lo, hi, N_VEC, (fuzz_real)1.0e6, (fuzz_real)1.0e6);    /* p_b: kg m/s, kg m^2/s */
    fuzz_range_pose(lo, hi, 2u * N_VEC, (fuzz_real)1.0e6, (fuzz_real)1.0e6); /* tau: N, N m */
    fuzz_decode(&s, x, N_IN, lo, hi);
    fuzz_prefill(out, 2u * N_VEC);
    fuzz_prefill(out2, 2u * N_VEC);
    rc = FUZZ_FN(f_body)(x, x + N_VEC, x + 2u * N_VEC, out);
    rc2 = FUZZ_FN(f_body)(x, x + N_VEC, x + 2u * N_VEC, out2);
    fuzz_check(x, N_IN, N_VEC == 6u ? x[4] : (fuzz_real)0.0, rc, out, rc2, out2, 2u * N_VEC);
    return 0;
}
