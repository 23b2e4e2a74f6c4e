/*
 * supply_f32.c: supply (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: supply_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "supply_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void supply_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void supply_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int supply_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of supply_f32_sincos_ */
static const float supply_f32_sincos_table_[64][2] = {
    {0.0f, 1.0f},
    {0.09801714f, 0.9951847f},
    {0.19509032f, 0.98078525f},
    {0.29028466f, 0.95694035f},
    {0.38268343f, 0.9238795f},
    {0.47139674f, 0.8819213f},
    {0.55557024f, 0.8314696f},
    {0.6343933f, 0.77301043f},
    {0.70710677f, 0.70710677f},
    {0.77301043f, 0.6343933f},
    {0.8314696f, 0.55557024f},
    {0.8819213f, 0.47139674f},
    {0.9238795f, 0.38268343f},
    {0.95694035f, 0.29028466f},
    {0.98078525f, 0.19509032f},
    {0.9951847f, 0.09801714f},
    {1.0f, 0.0f},
    {0.9951847f, -0.09801714f},
    {0.98078525f, -0.19509032f},
    {0.95694035f, -0.29028466f},
    {0.9238795f, -0.38268343f},
    {0.8819213f, -0.47139674f},
    {0.8314696f, -0.55557024f},
    {0.77301043f, -0.6343933f},
    {0.70710677f, -0.70710677f},
    {0.6343933f, -0.77301043f},
    {0.55557024f, -0.8314696f},
    {0.47139674f, -0.8819213f},
    {0.38268343f, -0.9238795f},
    {0.29028466f, -0.95694035f},
    {0.19509032f, -0.98078525f},
    {0.09801714f, -0.9951847f},
    {0.0f, -1.0f},
    {-0.09801714f, -0.9951847f},
    {-0.19509032f, -0.98078525f},
    {-0.29028466f, -0.95694035f},
    {-0.38268343f, -0.9238795f},
    {-0.47139674f, -0.8819213f},
    {-0.55557024f, -0.8314696f},
    {-0.6343933f, -0.77301043f},
    {-0.70710677f, -0.70710677f},
    {-0.77301043f, -0.6343933f},
    {-0.8314696f, -0.55557024f},
    {-0.8819213f, -0.47139674f},
    {-0.9238795f, -0.38268343f},
    {-0.95694035f, -0.29028466f},
    {-0.98078525f, -0.19509032f},
    {-0.9951847f, -0.09801714f},
    {-1.0f, 0.0f},
    {-0.9951847f, 0.09801714f},
    {-0.98078525f, 0.19509032f},
    {-0.95694035f, 0.29028466f},
    {-0.9238795f, 0.38268343f},
    {-0.8819213f, 0.47139674f},
    {-0.8314696f, 0.55557024f},
    {-0.77301043f, 0.6343933f},
    {-0.70710677f, 0.70710677f},
    {-0.6343933f, 0.77301043f},
    {-0.55557024f, 0.8314696f},
    {-0.47139674f, 0.8819213f},
    {-0.38268343f, 0.9238795f},
    {-0.29028466f, 0.95694035f},
    {-0.19509032f, 0.98078525f},
    {-0.09801714f, 0.9951847f}
};

/*
 * *s = sin(x), *c = cos(x) (docs/codegen.md, "Sine and cosine"). For |x| <= 100: x = k h + r with k the
 * integer nearest to x/h and h = 0.09816742f + 7.350929e-06f + 6.200585e-11f
 * (k times each of the first 2 pieces is exact for |k| < 2^10), minimax polynomials for sin r and
 * cos r - 1 on |r| <= h/2, and the table entry j = k mod 64. Otherwise (huge angles, NaN, +-inf) libm's sinf and cosf.
 */
static inline void supply_f32_sincos_(float x, float *s, float *c)
{
    if (!(fabsf(x) <= 100.0f)) {
        *s = sinf(x);
        *c = cosf(x);
    } else {
        const int k = (int)(x*10.185916f + 1024.5f) - 1024;
        const float kf = (float)k;
        const float r = x - kf*0.09816742f - kf*7.350929e-06f - kf*6.200585e-11f;
        const float z = r*r;
        const float sr = r + r*z*(-0.16664936f);
        const float cm = z*(-0.5f + z*(0.041663554f));
        const float *t = supply_f32_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two floats, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain float.
 * Sums by Knuth's TwoSum and Dekker's FastTwoSum; products by Dekker's TwoProduct, each factor split by
 * masking the low 12 bits of its significand (no multiplication, so a fused multiply-add cannot change
 * the split, and nothing overflows in it; the union reinterprets the bits, C99 6.5.2.3). Each operation is
 * printed in place: the routines call nothing but libm.
 */


/* nu = M^-1 p_b, rounded once */
static void supply_f32_dw_minv_(const float p[3], float nu[3])
{
    float h[3];
    float l[3];
    int i;
    for (i = 0; i < 3; ++i) {
        h[i] = p[i];
        l[i] = 0.0f;
    }
    union { float v; uint32_t u; } w1_m;
    w1_m.v = h[0];
    w1_m.u &= UINT32_C(0xFFFFF000);
    const float w1_1 = w1_m.v;
    const float w1_2 = h[0] - w1_1;
    const float x1_0 = w1_1;
    const float x2_0 = w1_2;
    union { float v; uint32_t u; } w2_m;
    w2_m.v = h[1];
    w2_m.u &= UINT32_C(0xFFFFF000);
    const float w2_1 = w2_m.v;
    const float w2_2 = h[1] - w2_1;
    const float x1_1 = w2_1;
    const float x2_1 = w2_2;
    union { float v; uint32_t u; } w3_m;
    w3_m.v = h[2];
    w3_m.u &= UINT32_C(0xFFFFF000);
    const float w3_1 = w3_m.v;
    const float w3_2 = h[2] - w3_1;
    const float x1_2 = w3_1;
    const float x2_2 = w3_2;
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.4783276e-07f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.4778925e-07f) * x1_0 - pr) + (1.4778925e-07f) * x2_0) + (4.3513637e-11f) * x1_0) + (4.3513637e-11f) * x2_0) + ((6.8723696e-15f) * h[0] + (1.4783276e-07f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 9.0241926e-08f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.0221874e-08f) * x1_1 - pr) + (9.0221874e-08f) * x2_1) + (2.0051516e-11f) * x1_1) + (2.0051516e-11f) * x2_1) + ((-1.313118e-15f) * h[1] + (9.0241926e-08f) * l[1]));
            s = t;
        }
        {
            const float pr = 6.894384e-10f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.89397e-10f) * x1_2 - pr) + (6.89397e-10f) * x2_2) + (4.141132e-14f) * x1_2) + (4.141132e-14f) * x2_2) + ((-1.0192141e-17f) * h[2] + (6.894384e-10f) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 6.894384e-10f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.89397e-10f) * x1_1 - pr) + (6.89397e-10f) * x2_1) + (4.141132e-14f) * x1_1) + (4.141132e-14f) * x2_1) + ((-1.0192141e-17f) * h[1] + (6.894384e-10f) * l[1]));
            s = t;
        }
        {
            const float pr = 2.298663e-10f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2981794e-10f) * x1_2 - pr) + (2.2981794e-10f) * x2_2) + (4.836409e-14f) * x1_2) + (4.836409e-14f) * x2_2) + ((-3.3351134e-18f) * h[2] + (2.298663e-10f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

int supply_f32_J(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        float res[9];
        res[0] = t0;
        res[1] = -t1;
        res[2] = 0.0f;
        res[3] = t1;
        res[4] = t0;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 1.0f;
        if (!supply_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(out, 9u);
            return supply_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_mass_matrix(float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    {
        out[0] = 6.7644e+06f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = 0.0f;
        out[4] = 1.13412e+07f;
        out[5] = -3.401568e+07f;
        out[6] = 0.0f;
        out[7] = -3.401568e+07f;
        out[8] = 4.452378e+09f;
    }
    return SUPPLY_OK;
}

int supply_f32_coriolis(const float nu[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (nu == NULL) {
        supply_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    {
        const float v = nu[1];
        const float r = nu[2];
        const float t0 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float u = nu[0];
        const float t1 = 6.7644e+06f*u;
        float res[9];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = t0;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = t1;
        res[6] = -t0;
        res[7] = -t1;
        res[8] = 0.0f;
        if (!supply_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(out, 9u);
            return supply_f32_finite_(nu, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_damping(const float nu[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (nu == NULL) {
        supply_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(nu, 3u)) {
        supply_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[9];
        res[0] = 77071.05f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = 0.0f;
        res[4] = 254678.94f;
        res[5] = -2.0341591e+06f;
        res[6] = 0.0f;
        res[7] = -672584.9f;
        res[8] = 3.8500726e+08f;
        if (!supply_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(out, 9u);
            return supply_f32_finite_(nu, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_restoring(const float eta[3], float out[3])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_f32_zero_(out, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!supply_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(out, 3u);
            return supply_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(out, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_f_body(const float eta[3], const float p_b[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        supply_f32_zero_(out, 6u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        float nu_dw[3];
        supply_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[6];
        res[0] = t0*u - t1*v;
        res[1] = t0*v + t1*u;
        res[2] = r;
        const float p_b2 = p_b[1];
        const float tau1 = tau[0];
        res[3] = tau1 - 77071.05f*u + p_b2*r;
        const float p_b1 = p_b[0];
        const float tau2 = tau[1];
        res[4] = tau2 - 254678.94f*v - r*(p_b1 - 2.0341591e+06f);
        const float tau3 = tau[2];
        res[5] = tau3 - 3.8500726e+08f*r - p_b2*u - v*(-p_b1 - 672584.9f);
        if (!supply_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(out, 6u);
            return supply_f32_finite_(eta, 3u) && supply_f32_finite_(p_b, 3u) && supply_f32_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}

int supply_f32_tau_body(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const supply_f32_gains_t *gains, float tau[3])
{
    if (tau == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        supply_f32_zero_(tau, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(tau, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float eta_d3 = eta_d[2];
        const float e3 = psi - eta_d3 - 6.2831855f*floorf(0.15915494f*(psi - eta_d3 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[3];
        const float Lambda_22 = gains->Lambda[4];
        const float Lambda_23 = gains->Lambda[5];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[6];
        const float Lambda_32 = gains->Lambda[7];
        const float Lambda_33 = gains->Lambda[8];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const float nu_r1 = t0*v_ref1 + t1*v_ref2;
        const float nu_r2 = t0*v_ref2 - t1*v_ref1;
        const float u = nu[0];
        const float v = nu[1];
        const float eta_dot_m1 = t0*u - t1*v;
        const float eta_dot_m2 = t0*v + t1*u;
        const float e_dot1 = eta_dot_m1 - eta_d_dot1;
        const float e_dot2 = eta_dot_m2 - eta_d_dot2;
        const float r = nu[2];
        const float e_dot3 = r - eta_d_dot3;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t2 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t3 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const float nu_r_dot1 = nu_r2*r + t0*t2 + t1*t3;
        const float nu_r_dot2 = t0*t3 - nu_r1*r - t1*t2;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const float p_m1 = 6.7644e+06f*u;
        const float p_m2 = -3.401568e+07f*r + 1.13412e+07f*v;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const float Pi_21 = gains->Pi[3];
        const float Pi_22 = gains->Pi[4];
        const float Pi_23 = gains->Pi[5];
        const float w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        const float tau_fb1 = t0*w_fb1 + t1*w_fb2;
        const float tau_fb2 = t0*w_fb2 - t1*w_fb1;
        const float t4 = u - nu_r1;
        const float t5 = v - nu_r2;
        const float t6 = r - v_ref3;
        float res[3];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 6.7644e+06f*nu_r_dot1 + 77071.05f*nu_r1 - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3;
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 - 3.401568e+07f*nu_r_dot3 + 1.13412e+07f*nu_r_dot2 + 254678.94f*nu_r2 + v_ref3*(p_m1 - 2.0341591e+06f) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6;
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        res[2] = w_fb3 - 3.401568e+07f*nu_r_dot2 + 4.452378e+09f*nu_r_dot3 + 3.8500726e+08f*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.9f) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6;
        if (!supply_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(tau, 3u);
            return supply_f32_finite_(eta, 3u) && supply_f32_finite_(nu, 3u) && supply_f32_finite_(eta_d, 3u) && supply_f32_finite_(eta_d_dot, 3u) && supply_f32_finite_(eta_d_ddot, 3u) && supply_f32_finite_(gains->Lambda, 9u) && supply_f32_finite_(gains->Pi, 9u) && supply_f32_finite_(gains->Kd, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(tau, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_tau_inertial(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const supply_f32_gains_t *gains, float tau[3])
{
    if (tau == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        supply_f32_zero_(tau, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(tau, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float eta_d3 = eta_d[2];
        const float e3 = psi - eta_d3 - 6.2831855f*floorf(0.15915494f*(psi - eta_d3 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[3];
        const float Lambda_22 = gains->Lambda[4];
        const float Lambda_23 = gains->Lambda[5];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[6];
        const float Lambda_32 = gains->Lambda[7];
        const float Lambda_33 = gains->Lambda[8];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const float u = nu[0];
        const float v = nu[1];
        const float x_dot = t0*u - t1*v;
        const float y_dot = t0*v + t1*u;
        const float t2 = -x_dot;
        const float e_dot1 = -eta_d_dot1 - t2;
        const float t3 = -y_dot;
        const float e_dot2 = -eta_d_dot2 - t3;
        const float r = nu[2];
        const float e_dot3 = r - eta_d_dot3;
        const float nu_r1 = t0*v_ref1 + t1*v_ref2;
        const float nu_r2 = t0*v_ref2 - t1*v_ref1;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const float nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5;
        const float nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const float t6 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t7 = -t2 - v_ref1;
        const float t8 = -t3 - v_ref2;
        const float t9 = r - v_ref3;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const float Pi_21 = gains->Pi[3];
        const float Pi_22 = gains->Pi[4];
        const float Pi_23 = gains->Pi[5];
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        const float t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const float t12 = 6.7644e+06f*u;
        float res[3];
        res[0] = 6.7644e+06f*nu_r_dot1 + 77071.05f*nu_r1 + t0*t10 + t1*t11 + t6*v_ref3;
        res[1] = -3.401568e+07f*nu_r_dot3 + 1.13412e+07f*nu_r_dot2 + 254678.94f*nu_r2 + t0*t11 + v_ref3*(t12 - 2.0341591e+06f) - t1*t10;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        res[2] = -3.401568e+07f*nu_r_dot2 + 4.452378e+09f*nu_r_dot3 + 3.8500726e+08f*v_ref3 + nu_r2*(-t12 - 672584.9f) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t6;
        if (!supply_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(tau, 3u);
            return supply_f32_finite_(eta, 3u) && supply_f32_finite_(nu, 3u) && supply_f32_finite_(eta_d, 3u) && supply_f32_finite_(eta_d_dot, 3u) && supply_f32_finite_(eta_d_ddot, 3u) && supply_f32_finite_(gains->Lambda, 9u) && supply_f32_finite_(gains->Pi, 9u) && supply_f32_finite_(gains->Kd, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(tau, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_tau_body_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const supply_f32_integral_gains_t *gains, float tau[3], float z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            supply_f32_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            supply_f32_zero_(z_dot, 3u);
        }
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        supply_f32_zero_(tau, 3u);
        supply_f32_zero_(z_dot, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(tau, 3u);
        supply_f32_zero_(z_dot, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float eta_d3 = eta_d[2];
        const float e3 = psi - eta_d3 - 6.2831855f*floorf(0.15915494f*(psi - eta_d3 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[3];
        const float Lambda_22 = gains->Lambda[4];
        const float Lambda_23 = gains->Lambda[5];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[6];
        const float Lambda_32 = gains->Lambda[7];
        const float Lambda_33 = gains->Lambda[8];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const float nu_r1 = t0*v_ref1 + t1*v_ref2;
        const float nu_r2 = t0*v_ref2 - t1*v_ref1;
        const float v = nu[1];
        const float t2 = t1*v;
        const float u = nu[0];
        const float eta_dot_m1 = -t2 + t0*u;
        const float t3 = t0*v + t1*u;
        const float e_dot1 = eta_dot_m1 - eta_d_dot1;
        const float e_dot2 = t3 - eta_d_dot2;
        const float r = nu[2];
        const float e_dot3 = r - eta_d_dot3;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const float nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5;
        const float nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const float p_m1 = 6.7644e+06f*u;
        const float p_m2 = -3.401568e+07f*r + 1.13412e+07f*v;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const float Pi_21 = gains->Pi[3];
        const float Pi_22 = gains->Pi[4];
        const float Pi_23 = gains->Pi[5];
        const float w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        const float tau_fb1 = t0*w_fb1 + t1*w_fb2;
        const float tau_fb2 = t0*w_fb2 - t1*w_fb1;
        const float t6 = u - nu_r1;
        const float t7 = v - nu_r2;
        const float t8 = r - v_ref3;
        const float z1 = z[0];
        const float z2 = z[1];
        const float z3 = z[2];
        const float Ki_11 = gains->Ki[0];
        const float Ki_12 = gains->Ki[1];
        const float Ki_13 = gains->Ki[2];
        const float t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3;
        const float Ki_21 = gains->Ki[3];
        const float Ki_22 = gains->Ki[4];
        const float Ki_23 = gains->Ki[5];
        const float t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3;
        float res[6];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 6.7644e+06f*nu_r_dot1 + 77071.05f*nu_r1 - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10;
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 - 3.401568e+07f*nu_r_dot3 + 1.13412e+07f*nu_r_dot2 + 254678.94f*nu_r2 + t1*t9 + v_ref3*(p_m1 - 2.0341591e+06f) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10;
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        const float Ki_31 = gains->Ki[6];
        const float Ki_32 = gains->Ki[7];
        const float Ki_33 = gains->Ki[8];
        res[2] = w_fb3 - 3.401568e+07f*nu_r_dot2 + 4.452378e+09f*nu_r_dot3 + 3.8500726e+08f*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.9f) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r - v_ref3;
        if (!supply_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(tau, 3u);
            supply_f32_zero_(z_dot, 3u);
            return supply_f32_finite_(eta, 3u) && supply_f32_finite_(nu, 3u) && supply_f32_finite_(eta_d, 3u) && supply_f32_finite_(eta_d_dot, 3u) && supply_f32_finite_(eta_d_ddot, 3u) && supply_f32_finite_(z, 3u) && supply_f32_finite_(gains->Lambda, 9u) && supply_f32_finite_(gains->Pi, 9u) && supply_f32_finite_(gains->Kd, 9u) && supply_f32_finite_(gains->Ki, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(tau, res, 3u);
        supply_f32_copy_(z_dot, res + 3, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_tau_inertial_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const supply_f32_integral_gains_t *gains, float tau[3], float z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            supply_f32_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            supply_f32_zero_(z_dot, 3u);
        }
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        supply_f32_zero_(tau, 3u);
        supply_f32_zero_(z_dot, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(tau, 3u);
        supply_f32_zero_(z_dot, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_f32_sincos_(psi, &t1, &t0);
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float eta_d3 = eta_d[2];
        const float e3 = psi - eta_d3 - 6.2831855f*floorf(0.15915494f*(psi - eta_d3 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[3];
        const float Lambda_22 = gains->Lambda[4];
        const float Lambda_23 = gains->Lambda[5];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[6];
        const float Lambda_32 = gains->Lambda[7];
        const float Lambda_33 = gains->Lambda[8];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const float v = nu[1];
        const float t2 = t1*v;
        const float u = nu[0];
        const float x_dot = -t2 + t0*u;
        const float t3 = t0*v + t1*u;
        const float t4 = -x_dot;
        const float e_dot1 = -eta_d_dot1 - t4;
        const float t5 = -t3;
        const float e_dot2 = -eta_d_dot2 - t5;
        const float r = nu[2];
        const float e_dot3 = r - eta_d_dot3;
        const float nu_r1 = t0*v_ref1 + t1*v_ref2;
        const float nu_r2 = t0*v_ref2 - t1*v_ref1;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t6 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t7 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const float nu_r_dot1 = nu_r2*r + t0*t6 + t1*t7;
        const float nu_r_dot2 = t0*t7 - nu_r1*r - t1*t6;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const float t8 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float z1 = z[0];
        const float z2 = z[1];
        const float z3 = z[2];
        const float Ki_11 = gains->Ki[0];
        const float Ki_12 = gains->Ki[1];
        const float Ki_13 = gains->Ki[2];
        const float t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3;
        const float Ki_21 = gains->Ki[3];
        const float Ki_22 = gains->Ki[4];
        const float Ki_23 = gains->Ki[5];
        const float t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3;
        const float t11 = -t4 - v_ref1;
        const float t12 = -t5 - v_ref2;
        const float t13 = -v_ref3;
        const float t14 = r + t13;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const float Pi_21 = gains->Pi[3];
        const float Pi_22 = gains->Pi[4];
        const float Pi_23 = gains->Pi[5];
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        const float t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const float t17 = 6.7644e+06f*u;
        float res[6];
        res[0] = 6.7644e+06f*nu_r_dot1 + 77071.05f*nu_r1 + t0*t15 + t1*t16 + t8*v_ref3 - t0*t9 - t1*t10;
        res[1] = -3.401568e+07f*nu_r_dot3 + 1.13412e+07f*nu_r_dot2 + 254678.94f*nu_r2 + t0*t16 + t1*t9 + v_ref3*(t17 - 2.0341591e+06f) - t0*t10 - t1*t15;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        const float Ki_31 = gains->Ki[6];
        const float Ki_32 = gains->Ki[7];
        const float Ki_33 = gains->Ki[8];
        res[2] = -3.401568e+07f*nu_r_dot2 + 4.452378e+09f*nu_r_dot3 + 3.8500726e+08f*v_ref3 + nu_r2*(-t17 - 672584.9f) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t8;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r + t13;
        if (!supply_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_f32_zero_(tau, 3u);
            supply_f32_zero_(z_dot, 3u);
            return supply_f32_finite_(eta, 3u) && supply_f32_finite_(nu, 3u) && supply_f32_finite_(eta_d, 3u) && supply_f32_finite_(eta_d_dot, 3u) && supply_f32_finite_(eta_d_ddot, 3u) && supply_f32_finite_(z, 3u) && supply_f32_finite_(gains->Lambda, 9u) && supply_f32_finite_(gains->Pi, 9u) && supply_f32_finite_(gains->Kd, 9u) && supply_f32_finite_(gains->Ki, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_f32_copy_(tau, res, 3u);
        supply_f32_copy_(z_dot, res + 3, 3u);
    }
    return SUPPLY_OK;
}

/* ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle wrapped to [-pi, pi); from a wrapped state and a
 * step of less than a turn exact, the rounded x moved by whole turns of the rounded 2 pi (docs/codegen.md) */
static float supply_f32_wrap_(float x)
{
    return x - 6.2831855f * floorf((x + 3.1415927f) * 0.15915494f);
}

int supply_f32_reference_init(supply_f32_reference_t *state, const float eta[3])
{
    size_t i;
    if (state == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || !supply_f32_finite_(eta, 3u)) {
        supply_f32_zero_(state->eta_d, 3u);
        supply_f32_zero_(state->eta_d_dot, 3u);
        supply_f32_zero_(state->eta_d_ddot, 3u);
        return eta == NULL ? SUPPLY_ERR_NULL : SUPPLY_ERR_NONFINITE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0f;
        state->eta_d_ddot[i] = 0.0f;
    }
    state->eta_d[2] = supply_f32_wrap_(state->eta_d[2]);
    return SUPPLY_OK;
}

static void supply_f32_zero3_(float *a, float *b, float *c)
{
    if (a != NULL) {
        supply_f32_zero_(a, 3u);
    }
    if (b != NULL) {
        supply_f32_zero_(b, 3u);
    }
    if (c != NULL) {
        supply_f32_zero_(c, 3u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void supply_f32_reference_dof_(float x0, float v0, float a0, float r, float dt, float w, float zeta, float vmax,
    float amax, int angular, float *x, float *v, float *a)
{
    const float k = 2.0f * zeta + 1.0f;
    float e = r - x0;
    float jerk;
    float a1;
    float x1;
    float lo = -amax;
    float hi = amax;
    float bound;
    if (angular) {
        /* ssa(r - x0) = (r - 2 pi k) - x0, k = floor((r - x0 + pi) / (2 pi)): the turns come off r before x0 does, so
         * a setpoint whole turns from x0 gives the small difference without the rounding of r - x0 (docs/codegen.md) */
        e = (r - 6.2831855f * floorf((e + 3.1415927f) * 0.15915494f)) - x0;
    }
    jerk = w * w * w * e - k * w * w * v0 - k * w * a0;
    a1 = a0 + jerk * dt;
    /* |a1| <= amax, and v1 = v0 + (a0 + a1) dt / 2 can reach the velocity limit with zero acceleration
     * within the next step: |a1| <= 2 (vmax -+ v1) / dt, that is a1 within these bounds */
    bound = -(vmax + v0) / dt - a0 / 2.0f;
    if (bound > lo) {
        lo = bound;
    }
    bound = (vmax - v0) / dt - a0 / 2.0f;
    if (bound < hi) {
        hi = bound;
    }
    if (a1 < lo) {
        a1 = lo;
    }
    if (a1 > hi) {
        a1 = hi;
    }
    jerk = (a1 - a0) / dt;
    x1 = x0 + (v0 + (a0 / 2.0f + jerk * dt / 6.0f) * dt) * dt;
    if (angular) {
        x1 = supply_f32_wrap_(x1); /* the new angle wrapped: the state keeps its angles in [-pi, pi) */
    }
    *x = x1;
    *v = v0 + (a0 + jerk * dt / 2.0f) * dt;
    *a = a1;
}

int supply_f32_reference_step(supply_f32_reference_t *state, const float setpoint[3], float dt, float eta_d[3],
    float eta_d_dot[3], float eta_d_ddot[3])
{
    float x[3];
    float v[3];
    float a[3];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        supply_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_NULL;
    }
    if (!isfinite(dt) || !supply_f32_finite_(setpoint, 3u) || !supply_f32_finite_(state->eta_d, 3u)
        || !supply_f32_finite_(state->eta_d_dot, 3u) || !supply_f32_finite_(state->eta_d_ddot, 3u)) {
        supply_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_NONFINITE;
    }
    if (!(dt > 0.0f && dt <= SUPPLY_F32_REFERENCE_DT_MAX)) {
        supply_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_DOMAIN;
    }
    supply_f32_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.025f, 1.0f,
        5.0f, 0.125f, 0, &x[0], &v[0], &a[0]);
    supply_f32_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.025f, 1.0f,
        5.0f, 0.125f, 0, &x[1], &v[1], &a[1]);
    supply_f32_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.025f, 1.0f,
        2.0f, 0.05f, 1, &x[2], &v[2], &a[2]);
    if (!supply_f32_finite_(x, 3u) || !supply_f32_finite_(v, 3u) || !supply_f32_finite_(a, 3u)) {
        supply_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_RANGE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = x[i];
        state->eta_d_dot[i] = v[i];
        state->eta_d_ddot[i] = a[i];
        eta_d[i] = x[i];
        eta_d_dot[i] = v[i];
        eta_d_ddot[i] = a[i];
    }
    return SUPPLY_OK;
}

/*
 * Allocator constants (codegen.allocation, rounded from 50-digit values): facets of (1 - margin) Z in
 * beta = P^T b coordinates (-normal . beta >= -offset), the factor
 * J = L^-T of the stage-1 Hessian P^T Q P = L L^T, P^T B (stage-2 equalities), B, 1/sqrt(W_i), the limits.
 */
static const float supply_f32_alloc_normals_[20][3] = {
    { -0.2575291f, -0.9657342f, -0.03219114f },
    { -0.2575291f, -0.9657342f, 0.03219114f },
    { -0.2575291f, 0.9657342f, -0.03219114f },
    { -0.2575291f, 0.9657342f, 0.03219114f },
    { -0.34143168f, -0.9389371f, -0.04267896f },
    { -0.34143168f, -0.9389371f, 0.04267896f },
    { -0.34143168f, 0.9389371f, -0.04267896f },
    { -0.34143168f, 0.9389371f, 0.04267896f },
    { -1.0f, 0.0f, 0.0f },
    { 0.0f, -1.0f, 0.0f },
    { 0.0f, 1.0f, 0.0f },
    { 0.2575291f, -0.9657342f, -0.03219114f },
    { 0.2575291f, -0.9657342f, 0.03219114f },
    { 0.2575291f, 0.9657342f, -0.03219114f },
    { 0.2575291f, 0.9657342f, 0.03219114f },
    { 0.34143168f, -0.9389371f, -0.04267896f },
    { 0.34143168f, -0.9389371f, 0.04267896f },
    { 0.34143168f, 0.9389371f, -0.04267896f },
    { 0.34143168f, 0.9389371f, 0.04267896f },
    { 1.0f, 0.0f, 0.0f },
};
static const float supply_f32_alloc_offsets_[20] = { 1.1839024e+06f, 1.1839024e+06f, 1.1839024e+06f, 1.1839024e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.5973425e+06f, 799951.2f, 799951.2f, 1.1839024e+06f, 1.1839024e+06f, 1.1839024e+06f, 1.1839024e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.4330515e+06f, 1.5973425e+06f };
static const float supply_f32_alloc_j1_[3][3] = {
    { 1.0f, 0.0f, 0.0f },
    { 0.0f, 1.0f, 0.0f },
    { 0.0f, 0.0f, 1.0f },
};
static const float supply_f32_alloc_a_[3][6] = {
    { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f },
    { 1.0f, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f },
    { 30.0f, 22.0f, -22.0f, -30.0f, -8.0f, 8.0f },
};
static const float supply_f32_alloc_b_[3][6] = {
    { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f },
    { 1.0f, 1.0f, 1.0f, 1.0f, 0.0f, 0.0f },
    { 30.0f, 22.0f, -22.0f, -30.0f, -8.0f, 8.0f },
};
static const float supply_f32_alloc_w_isqrt_[6] = { 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f };
static const float supply_f32_alloc_umin_[6] = { -200000.0f, -200000.0f, -200000.0f, -200000.0f, -798720.0f, -798720.0f };
static const float supply_f32_alloc_umax_[6] = { 200000.0f, 200000.0f, 200000.0f, 200000.0f, 798720.0f, 798720.0f };

/* Solver status besides the error codes: solved, or infeasible within rounding (stage 2 only). */
#define SUPPLY_F32_QP_SOLVED_ 0
#define SUPPLY_F32_QP_INFEASIBLE_ 1

/* Constraint i of a stage as a^T x >= b (a in a[0..nv), the rest zero; returns b). Stage 1: facet i,
 * -normal_i . beta >= -offset_i; stage 2: u_i >= u_min_i (i < 6), -u_j >= -u_max_j (j = i - 6). */
static float supply_f32_alloc_row_(int stage, size_t i, float a[6])
{
    size_t j;
    for (j = 0u; j < 6u; ++j) {
        a[j] = 0.0f;
    }
    if (stage == 1) {
        for (j = 0u; j < 3u; ++j) {
            a[j] = -supply_f32_alloc_normals_[i][j];
        }
        return -supply_f32_alloc_offsets_[i];
    }
    if (i < 6u) {
        a[i] = 1.0f;
        return supply_f32_alloc_umin_[i];
    }
    a[i - 6u] = -1.0f;
    return -supply_f32_alloc_umax_[i - 6u];
}

static float supply_f32_alloc_dot_(const float *a, const float *x, size_t nv)
{
    float acc = 0.0f;
    size_t j;
    for (j = 0u; j < nv; ++j) {
        acc += a[j] * x[j];
    }
    return acc;
}

/* dims = (nv, iq). d = dzr[0] = J^T a; z = dzr[1] = sum over j >= iq of d_j J[.][j] (the primal step);
 * r = dzr[2] = R^-1 d[0..iq) (the dual step); norms[0] = |d[iq..nv)|^2 = z . a, norms[1] = |d|^2.
 * (At most six arguments, each in a register of the x86-64 and AArch64 calling conventions: no stack-passed
 * arguments, so every frame is static.) */
static void supply_f32_alloc_directions_(const size_t dims[2], float J[6][6], float R[6][6], const float a[6],
    float dzr[3][6], float norms[2])
{
    const size_t nv = dims[0], iq = dims[1];
    float *const d = dzr[0];
    float *const z = dzr[1];
    float *const r = dzr[2];
    float *const zn = &norms[0];
    float *const dn = &norms[1];
    size_t i, j, k;
    *zn = 0.0f;
    *dn = 0.0f;
    for (j = 0u; j < nv; ++j) {
        float acc = 0.0f;
        for (k = 0u; k < nv; ++k) {
            acc += J[k][j] * a[k];
        }
        d[j] = acc;
        *dn += acc * acc;
        if (j >= iq) {
            *zn += acc * acc;
        }
    }
    for (k = 0u; k < nv; ++k) {
        float acc = 0.0f;
        for (j = iq; j < nv; ++j) {
            acc += J[k][j] * d[j];
        }
        z[k] = acc;
    }
    for (i = iq; i-- > 0u;) {
        float acc = d[i];
        for (j = i + 1u; j < iq; ++j) {
            acc -= R[i][j] * r[j];
        }
        r[i] = acc / R[i][i];
    }
}

/* Rotate columns c and c + 1 of J by (cc, ss). */
static void supply_f32_alloc_rotate_(size_t nv, float J[6][6], size_t c, float cc, float ss)
{
    size_t k;
    for (k = 0u; k < nv; ++k) {
        const float t1 = J[k][c];
        const float t2 = J[k][c + 1u];
        J[k][c] = cc * t1 + ss * t2;
        J[k][c + 1u] = cc * t2 - ss * t1;
    }
}

/* Add the constraint with d = J^T a as active position iq: Givens rotations zero d[iq+1..nv) (updating J),
 * and d[0..iq] becomes column iq of R. Here and in supply_f32_alloc_drop_ the loops over positions run over the workspace
 * (bounds fixed at compile time) and skip the positions outside the range they work on, so that no index can pass
 * the arrays on any path, r = 1 included (one position: nothing to rotate or shift). */
static void supply_f32_alloc_add_(size_t nv, size_t iq, float J[6][6], float R[6][6], float d[6])
{
    size_t i, j;
    for (j = 5u; j > iq; --j) { /* j = nv - 1, ..., iq + 1 */
        float x, y, hyp;
        if (j >= nv) {
            continue;
        }
        x = d[j - 1u];
        y = d[j];
        if (!(fabsf(y) > 0.0f)) {
            continue;
        }
        hyp = sqrtf(x * x + y * y);
        supply_f32_alloc_rotate_(nv, J, j - 1u, x / hyp, y / hyp);
        d[j - 1u] = hyp;
        d[j] = 0.0f;
    }
    for (i = 0u; i <= iq; ++i) {
        R[i][iq] = d[i];
    }
}

/* Drop active position pos of iq: shift the later ones down, then restore R to upper triangular form by Givens
 * rotations of its rows (and of the columns of J). */
static void supply_f32_alloc_drop_(const size_t dims[3], float J[6][6], float R[6][6], float u[6],
    size_t active[6])
{
    const size_t nv = dims[0], iq = dims[1], pos = dims[2];
    size_t i, j, c;
    for (i = 0u; i + 1u < 6u; ++i) { /* i = pos, ..., iq - 2 */
        if (i < pos || i + 1u >= iq) {
            continue;
        }
        active[i] = active[i + 1u];
        u[i] = u[i + 1u];
        for (j = 0u; j < nv; ++j) {
            R[j][i] = R[j][i + 1u];
        }
    }
    u[iq - 1u] = 0.0f;
    for (j = 0u; j < nv; ++j) {
        R[j][iq - 1u] = 0.0f;
    }
    for (j = 0u; j + 1u < 6u; ++j) { /* j = pos, ..., iq - 2 */
        float x, y, hyp, cc, ss;
        if (j < pos || j + 1u >= iq) {
            continue;
        }
        x = R[j][j];
        y = R[j + 1u][j];
        if (!(fabsf(y) > 0.0f)) {
            continue;
        }
        hyp = sqrtf(x * x + y * y);
        cc = x / hyp;
        ss = y / hyp;
        for (c = j; c + 1u < iq; ++c) {
            const float t1 = R[j][c];
            const float t2 = R[j + 1u][c];
            R[j][c] = cc * t1 + ss * t2;
            R[j + 1u][c] = cc * t2 - ss * t1;
        }
        R[j + 1u][j] = 0.0f;
        supply_f32_alloc_rotate_(nv, J, j, cc, ss);
    }
}

/*
 * Goldfarb-Idnani dual active-set method: minimise 1/2 x^T G x + g^T x subject to the stage's equalities
 * (stage 2: (P^T B) x = beq) and inequalities (supply_f32_alloc_row_), from J = L^-T (G = L L^T) and x = -G^-1 g,
 * both updated in place. A constraint is violated when a^T x - b < -tol; a normal whose squared distance from
 * the span of the active normals (relative to its length) is at most dep gives no primal step. *active is the
 * number of active inequalities at the end, *steps the steps taken (each adds or drops one constraint).
 */
typedef struct {
    int stage;        /* 1 or 2 */
    size_t nv;        /* variables */
    size_t neq;       /* equalities (stage 2: the rank of B) */
    size_t nin;       /* inequalities */
    size_t max_steps; /* the step bound: beyond it, ERR_ITERATIONS */
    float tol;          /* violation tolerance */
    float dep;          /* dependence threshold */
    const float *beq;   /* right-hand sides of the equalities */
} supply_f32_alloc_stage_t;

static int supply_f32_alloc_qp_(const supply_f32_alloc_stage_t *stg, float J[6][6], float x[6], size_t *active_count, size_t *steps)
{
    const int stage = stg->stage;
    const size_t nv = stg->nv, neq = stg->neq, nin = stg->nin, max_steps = stg->max_steps;
    const float tol = stg->tol, dep = stg->dep;
    const float *const beq = stg->beq;
    float R[6][6];
    float u[6];
    float dzr[3][6];
    float *const d = dzr[0];
    float *const z = dzr[1];
    float *const r = dzr[2];
    float norms[2];
    float np[6];
    float a[6];
    size_t active[6];
    size_t iq = 0u, i, j, e;
    *active_count = 0u;
    *steps = 0u;
    for (i = 0u; i < 6u; ++i) {
        u[i] = 0.0f;
        active[i] = 0u;
        for (j = 0u; j < 6u; ++j) {
            R[i][j] = 0.0f;
        }
    }
    for (e = 0u; e < neq && e < 3u; ++e) {
        float zn, dn, t;
        for (j = 0u; j < 6u; ++j) {
            a[j] = supply_f32_alloc_a_[e][j];
        }
        {
            const size_t dims[2] = {nv, iq};
            supply_f32_alloc_directions_(dims, J, R, a, dzr, norms);
        }
        zn = norms[0];
        dn = norms[1];
        if (!(zn > dep * dn)) {
            return SUPPLY_ERR_SINGULAR;
        }
        t = (beq[e] - supply_f32_alloc_dot_(a, x, nv)) / zn;
        for (j = 0u; j < nv; ++j) {
            x[j] += t * z[j];
        }
        for (i = 0u; i < iq; ++i) {
            u[i] -= t * r[i];
        }
        u[iq] = t;
        supply_f32_alloc_add_(nv, iq, J, R, d);
        active[iq] = nin + e;
        ++iq;
    }
    for (;;) {
        float worst = -tol, slack, b, up = 0.0f;
        size_t p = nin;
        for (i = 0u; i < nin; ++i) {
            int is_active = 0;
            for (j = neq; j < iq && j < 6u; ++j) {
                if (active[j] == i) {
                    is_active = 1;
                }
            }
            if (is_active) {
                continue;
            }
            b = supply_f32_alloc_row_(stage, i, a);
            slack = supply_f32_alloc_dot_(a, x, nv) - b;
            if (!isfinite(slack)) {
                return SUPPLY_ERR_RANGE;
            }
            if (slack < worst) {
                worst = slack;
                p = i;
            }
        }
        if (p == nin) {
            *active_count = iq - neq;
            return SUPPLY_F32_QP_SOLVED_;
        }
        b = supply_f32_alloc_row_(stage, p, np);
        slack = supply_f32_alloc_dot_(np, x, nv) - b;
        for (;;) {
            float zn, dn, t1 = 0.0f, t2 = 0.0f;
            size_t pos = iq;
            int full;
            if (*steps >= max_steps) {
                return SUPPLY_ERR_ITERATIONS;
            }
            ++*steps;
            {
                const size_t dims[2] = {nv, iq};
                supply_f32_alloc_directions_(dims, J, R, np, dzr, norms);
            }
            zn = norms[0];
            dn = norms[1];
            for (i = neq; i < iq && i < 6u; ++i) {
                if (r[i] > 0.0f) {
                    const float ratio = u[i] / r[i];
                    if (pos == iq || ratio < t1) {
                        t1 = ratio;
                        pos = i;
                    }
                }
            }
            full = zn > dep * dn;
            if (!full && pos == iq) {
                *active_count = iq - neq;
                return SUPPLY_F32_QP_INFEASIBLE_;
            }
            if (full) {
                t2 = -slack / zn;
            }
            /* A full step adds p at active position iq, which needs iq < nv <= 6: zn > dep * dn implies it (zn
             * sums d[iq..nv), 0 when iq = nv). The explicit test against the workspace size, a constant, puts that
             * bound where the compiler sees it; with the loops over active positions stopping at 6 as well, no
             * index into the workspace can pass it. */
            if (full && iq < 6u && (pos == iq || t2 <= t1)) {
                for (j = 0u; j < nv; ++j) {
                    x[j] += t2 * z[j];
                }
                for (i = 0u; i < iq; ++i) {
                    u[i] -= t2 * r[i];
                }
                u[iq] = up + t2;
                supply_f32_alloc_add_(nv, iq, J, R, d);
                active[iq] = p;
                ++iq;
                break;
            }
            if (full) {
                for (j = 0u; j < nv; ++j) {
                    x[j] += t1 * z[j];
                }
            }
            for (i = 0u; i < iq; ++i) {
                u[i] -= t1 * r[i];
            }
            up += t1;
            {
                const size_t dims[3] = {nv, iq, pos};
                supply_f32_alloc_drop_(dims, J, R, u, active);
            }
            --iq;
            slack = supply_f32_alloc_dot_(np, x, nv) - b;
            if (!isfinite(slack)) {
                return SUPPLY_ERR_RANGE;
            }
        }
    }
}

static void supply_f32_alloc_fail_(float *u, float *tau_achieved)
{
    if (u != NULL) {
        supply_f32_zero_(u, 6u);
    }
    if (tau_achieved != NULL) {
        supply_f32_zero_(tau_achieved, 3u);
    }
}

int supply_f32_allocate(const float tau[3], float u[6], float tau_achieved[3])
{
    float t[3];
    float beta[6];
    float x[6];
    float out[3];
    float J[6][6];
    size_t i, j, active1 = 0u, active2 = 0u, steps = 0u;
    int rc, rc2, out_of_range = 0;
    if (tau == NULL || u == NULL || tau_achieved == NULL) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_NULL;
    }
    if (!supply_f32_finite_(tau, 3u)) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_NONFINITE;
    }
    for (i = 0u; i < 3u; ++i) {
        t[i] = tau[i];
    }
    for (i = 0u; i < 6u; ++i) {
        beta[i] = 0.0f;
        x[i] = 0.0f;
        for (j = 0u; j < 6u; ++j) {
            J[i][j] = (i < 3u && j < 3u) ? supply_f32_alloc_j1_[i][j] : 0.0f;
        }
    }
    /* stage 1: the unconstrained minimum beta = tau (P = I, B has full row rank), then the facets */
    for (i = 0u; i < 3u; ++i) {
        beta[i] = t[i];
    }
    if (!supply_f32_finite_(beta, 3u)) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_RANGE;
    }
    {
        const supply_f32_alloc_stage_t stage1 = {1, 3u, 0u, 20u, 92u, 24.375f, 5.820766e-11f, beta};
        rc = supply_f32_alloc_qp_(&stage1, J, beta, &active1, &steps);
    }
    if (rc < 0) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return rc;
    }
    /* stage 2: from u = 0 (the minimum of u^T W u), J = W^-1/2; the equalities (P^T B) u = beta, then the bounds */
    for (i = 0u; i < 6u; ++i) {
        for (j = 0u; j < 6u; ++j) {
            J[i][j] = i == j ? supply_f32_alloc_w_isqrt_[i] : 0.0f;
        }
    }
    {
        const supply_f32_alloc_stage_t stage2 = {2, 6u, 3u, 12u, 72u, 12.1875f, 5.820766e-11f, beta};
        rc2 = supply_f32_alloc_qp_(&stage2, J, x, &active2, &steps);
    }
    if (rc2 < 0) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return rc2;
    }
    /* the bounds hold to the tolerance; clamp the rounding */
    for (j = 0u; j < 6u; ++j) {
        if (x[j] < supply_f32_alloc_umin_[j]) {
            x[j] = supply_f32_alloc_umin_[j];
        }
        if (x[j] > supply_f32_alloc_umax_[j]) {
            x[j] = supply_f32_alloc_umax_[j];
        }
    }
    for (i = 0u; i < 3u; ++i) {
        out[i] = supply_f32_alloc_dot_(supply_f32_alloc_b_[i], x, 6u);
    }
    if (!supply_f32_finite_(x, 6u) || !supply_f32_finite_(out, 3u)) {
        supply_f32_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_RANGE;
    }
    for (j = 0u; j < 6u; ++j) {
        u[j] = x[j];
    }
    for (i = 0u; i < 3u; ++i) {
        tau_achieved[i] = out[i];
    }
    return (active1 > 0u || out_of_range || rc2 == SUPPLY_F32_QP_INFEASIBLE_) ? SUPPLY_SATURATED : SUPPLY_OK;
}
