/*
 * selftest_fake.c: a fake FUZZ_PREFIX_tau_body that wraps the real one and breaks the contract in one
 * way (FUZZ_FAKE_MODE), to show that a harness run cannot pass vacuously: the oracle of fuzz_common.h
 * and the sanitizers must turn each mode into a crash (tests/test_hardening.py). The library source is
 * compiled with -DFUZZ_PREFIX_tau_body=fuzz_real_tau_body, so that the real function is still linked,
 * under that name. Modes:
 *   0  none (the control: the run must be clean)
 *   1  OK with an infinite output element
 *   2  an error code with an output element that is not 0
 *   3  a NaN or infinite input answered with OK (and zeroed outputs)
 *   4  two calls on the same inputs differ (in the last bit of an output)
 *   5  an undocumented return code
 *   6  a floating-point division by zero (UBSan, -fsanitize=float-divide-by-zero)
 *   7  a write past the end of a stack array (ASan)
 */
#define FUZZ_FUNCTION_NAME "selftest"

#include "fuzz_common.h"

#define N_VEC ((size_t)FUZZ_DOF)

int fuzz_real_tau_body(const fuzz_real eta[FUZZ_DOF], const fuzz_real nu[FUZZ_DOF], const fuzz_real eta_d[FUZZ_DOF], const fuzz_real eta_d_dot[FUZZ_DOF],
                       const fuzz_real eta_d_ddot[FUZZ_DOF], const FUZZ_GAINS_T *gains, fuzz_real tau[FUZZ_DOF]);

int FUZZ_FN(tau_body)(const fuzz_real eta[FUZZ_DOF], const fuzz_real nu[FUZZ_DOF], const fuzz_real eta_d[FUZZ_DOF], const fuzz_real eta_d_dot[FUZZ_DOF],
                      const fuzz_real eta_d_ddot[FUZZ_DOF], const FUZZ_GAINS_T *gains, fuzz_real tau[FUZZ_DOF])
{
    static unsigned calls = 0u;
    int rc = fuzz_real_tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, gains, tau);
    ++calls;
    switch (FUZZ_FAKE_MODE) {
    case 1:
        if (rc == FUZZ_CODE(OK)) {
            tau[0] = (fuzz_real)INFINITY;
        }
        break;
    case 2:
        if (rc != FUZZ_CODE(OK)) {
            tau[N_VEC - 1u] = (fuzz_real)1.0;
        }
        break;
    case 3:
        if (rc == FUZZ_CODE(ERR_NONFINITE)) {
            rc = FUZZ_CODE(OK);
        }
        break;
    case 4:
        if (rc == FUZZ_CODE(OK) && (calls & 1u)) {
            fuzz_bits_t b;
            memcpy(&b, &tau[0], sizeof b);
            b ^= 1u; /* the last significand bit: still finite */
            memcpy(&tau[0], &b, sizeof b);
        }
        break;
    case 5:
        if (rc == FUZZ_CODE(OK)) {
            rc = -77;
            memset(tau, 0, N_VEC * sizeof tau[0]);
        }
        break;
    case 6:
        if (rc == FUZZ_CODE(OK)) {
            volatile fuzz_real zero = (fuzz_real)0.0;
            tau[0] = tau[0] / zero;
        }
        break;
    case 7:
        if (rc == FUZZ_CODE(OK)) {
            fuzz_real scratch[FUZZ_DOF];
            fuzz_real *volatile p = scratch; /* through a pointer: for ASan, not UBSan's bounds check */
            p[N_VEC] = tau[0];
            tau[0] = p[0] * (fuzz_real)0.0 + tau[0];
        }
        break;
    default:
        break;
    }
    return rc;
}
