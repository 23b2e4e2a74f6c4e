/*
 * cybership2_f32.c: cybership2 (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void cybership2_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void cybership2_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int cybership2_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of cybership2_f32_sincos_ */
static const float cybership2_f32_sincos_table_[64][2] = {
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
static inline void cybership2_f32_sincos_(float x, float *s, float *c)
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
        const float *t = cybership2_f32_sincos_table_[(unsigned int)k & 63u];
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
static void cybership2_f32_dw_minv_(const float p[3], float nu[3])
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
            const float pr = 0.03875969f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.038757324f) * x1_0 - pr) + (0.038757324f) * x2_0) + (2.3655593e-06f) * x1_0) + (2.3655593e-06f) * x2_0) + ((1.443911e-10f) * h[0] + (0.03875969f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.029970871f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.029968262f) * x1_1 - pr) + (0.029968262f) * x2_1) + (2.6095659e-06f) * x1_1) + (2.6095659e-06f) * x2_1) + ((6.52672e-10f) * h[1] + (0.029970871f) * l[1]));
            s = t;
        }
        {
            const float pr = -0.011888446f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.011886597f) * x1_2 - pr) + (-0.011886597f) * x2_2) + (-1.8496066e-06f) * x1_2) + (-1.8496066e-06f) * x2_2) + ((-4.436138e-10f) * h[2] + (-0.011888446f) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -0.011888446f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.011886597f) * x1_1 - pr) + (-0.011886597f) * x2_1) + (-1.8496066e-06f) * x1_1) + (-1.8496066e-06f) * x2_1) + ((-4.436138e-10f) * h[1] + (-0.011888446f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.3670346f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.36694336f) * x1_2 - pr) + (0.36694336f) * x2_2) + (9.125471e-05f) * x1_2) + (9.125471e-05f) * x2_2) + ((3.6264778e-09f) * h[2] + (0.3670346f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

int cybership2_f32_J(const float eta[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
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
        if (!cybership2_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(out, 9u);
            return cybership2_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_mass_matrix(float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    {
        out[0] = 25.8f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = 0.0f;
        out[4] = 33.8f;
        out[5] = 1.0948f;
        out[6] = 0.0f;
        out[7] = 1.0948f;
        out[8] = 2.7599998f;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_coriolis(const float nu[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    {
        const float v = nu[1];
        const float r = nu[2];
        const float t0 = 33.8f*v + 1.0948f*r;
        const float u = nu[0];
        const float t1 = 25.8f*u;
        float res[9];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = -t0;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = t1;
        res[6] = t0;
        res[7] = -t1;
        res[8] = 0.0f;
        if (!cybership2_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(out, 9u);
            return cybership2_f32_finite_(nu, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_damping(const float nu[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    {
        const float r = nu[2];
        const float t0 = fabsf(r);
        const float v = nu[1];
        const float t1 = fabsf(v);
        float res[9];
        const float u = nu[0];
        res[0] = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = 0.0f;
        res[4] = 0.805f*t0 + 36.47287f*t1 + 0.88965f;
        res[5] = 3.45f*t0 + 0.845f*t1 + 7.25f;
        res[6] = 0.0f;
        res[7] = -3.95645f*t1 - 0.13f*t0 - 0.0313f;
        res[8] = 0.08f*t1 + 0.75f*t0 + 1.9f;
        if (!cybership2_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(out, 9u);
            return cybership2_f32_finite_(nu, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_restoring(const float eta[3], float out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!cybership2_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(out, 3u);
            return cybership2_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(out, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_f_body(const float eta[3], const float p_b[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        cybership2_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
        float nu_dw[3];
        cybership2_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float t2 = fabsf(r);
        const float t3 = fabsf(v);
        float res[6];
        res[0] = t0*u - t1*v;
        res[1] = t0*v + t1*u;
        res[2] = r;
        const float p_b2 = p_b[1];
        const float tau1 = tau[0];
        res[3] = tau1 + p_b2*r - u*(1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f);
        const float p_b1 = p_b[0];
        const float tau2 = tau[1];
        res[4] = tau2 - r*(p_b1 + 3.45f*t2 + 0.845f*t3 + 7.25f) - v*(0.805f*t2 + 36.47287f*t3 + 0.88965f);
        const float tau3 = tau[2];
        res[5] = tau3 - p_b2*u - r*(0.08f*t3 + 0.75f*t2 + 1.9f) - v*(-p_b1 - 3.95645f*t3 - 0.13f*t2 - 0.0313f);
        if (!cybership2_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(out, 6u);
            return cybership2_f32_finite_(eta, 3u) && cybership2_f32_finite_(p_b, 3u) && cybership2_f32_finite_(tau, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(out, res, 6u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_tau_body(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_f32_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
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
        const float p_m1 = 25.8f*u;
        const float p_m2 = 33.8f*v + 1.0948f*r;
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
        const float t7 = fabsf(r);
        const float t8 = fabsf(v);
        float res[3];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 25.8f*nu_r_dot1 + nu_r1*(1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f) - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3;
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 + 33.8f*nu_r_dot2 + 1.0948f*nu_r_dot3 + nu_r2*(0.805f*t7 + 36.47287f*t8 + 0.88965f) + v_ref3*(p_m1 + 3.45f*t7 + 0.845f*t8 + 7.25f) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6;
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        res[2] = w_fb3 + 1.0948f*nu_r_dot2 + 2.7599998f*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645f*t8 - 0.13f*t7 - 0.0313f) + v_ref3*(0.08f*t8 + 0.75f*t7 + 1.9f) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6;
        if (!cybership2_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(tau, 3u);
            return cybership2_f32_finite_(eta, 3u) && cybership2_f32_finite_(nu, 3u) && cybership2_f32_finite_(eta_d, 3u) && cybership2_f32_finite_(eta_d_dot, 3u) && cybership2_f32_finite_(eta_d_ddot, 3u) && cybership2_f32_finite_(gains->Lambda, 9u) && cybership2_f32_finite_(gains->Pi, 9u) && cybership2_f32_finite_(gains->Kd, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(tau, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_tau_inertial(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_f32_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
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
        const float t6 = 33.8f*v + 1.0948f*r;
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
        const float t12 = fabsf(r);
        const float t13 = fabsf(v);
        const float t14 = 25.8f*u;
        float res[3];
        res[0] = 25.8f*nu_r_dot1 + nu_r1*(1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f) + t0*t10 + t1*t11 - t6*v_ref3;
        res[1] = 33.8f*nu_r_dot2 + 1.0948f*nu_r_dot3 + nu_r2*(0.805f*t12 + 36.47287f*t13 + 0.88965f) + t0*t11 + v_ref3*(t14 + 3.45f*t12 + 0.845f*t13 + 7.25f) - t1*t10;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        res[2] = 1.0948f*nu_r_dot2 + 2.7599998f*nu_r_dot3 + nu_r1*t6 + nu_r2*(-t14 - 3.95645f*t13 - 0.13f*t12 - 0.0313f) + v_ref3*(0.08f*t13 + 0.75f*t12 + 1.9f) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        if (!cybership2_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(tau, 3u);
            return cybership2_f32_finite_(eta, 3u) && cybership2_f32_finite_(nu, 3u) && cybership2_f32_finite_(eta_d, 3u) && cybership2_f32_finite_(eta_d_dot, 3u) && cybership2_f32_finite_(eta_d_ddot, 3u) && cybership2_f32_finite_(gains->Lambda, 9u) && cybership2_f32_finite_(gains->Pi, 9u) && cybership2_f32_finite_(gains->Kd, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(tau, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_tau_body_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const cybership2_f32_integral_gains_t *gains, float tau[3], float z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            cybership2_f32_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            cybership2_f32_zero_(z_dot, 3u);
        }
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        cybership2_f32_zero_(tau, 3u);
        cybership2_f32_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(tau, 3u);
        cybership2_f32_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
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
        const float p_m1 = 25.8f*u;
        const float p_m2 = 33.8f*v + 1.0948f*r;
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
        const float t11 = fabsf(r);
        const float t12 = fabsf(v);
        float res[6];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 25.8f*nu_r_dot1 + nu_r1*(1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10;
        const float Kd_21 = gains->Kd[3];
        const float Kd_22 = gains->Kd[4];
        const float Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 + 33.8f*nu_r_dot2 + 1.0948f*nu_r_dot3 + nu_r2*(0.805f*t11 + 36.47287f*t12 + 0.88965f) + t1*t9 + v_ref3*(p_m1 + 3.45f*t11 + 0.845f*t12 + 7.25f) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10;
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        const float Ki_31 = gains->Ki[6];
        const float Ki_32 = gains->Ki[7];
        const float Ki_33 = gains->Ki[8];
        res[2] = w_fb3 + 1.0948f*nu_r_dot2 + 2.7599998f*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645f*t12 - 0.13f*t11 - 0.0313f) + v_ref3*(0.08f*t12 + 0.75f*t11 + 1.9f) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r - v_ref3;
        if (!cybership2_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(tau, 3u);
            cybership2_f32_zero_(z_dot, 3u);
            return cybership2_f32_finite_(eta, 3u) && cybership2_f32_finite_(nu, 3u) && cybership2_f32_finite_(eta_d, 3u) && cybership2_f32_finite_(eta_d_dot, 3u) && cybership2_f32_finite_(eta_d_ddot, 3u) && cybership2_f32_finite_(z, 3u) && cybership2_f32_finite_(gains->Lambda, 9u) && cybership2_f32_finite_(gains->Pi, 9u) && cybership2_f32_finite_(gains->Kd, 9u) && cybership2_f32_finite_(gains->Ki, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(tau, res, 3u);
        cybership2_f32_copy_(z_dot, res + 3, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_tau_inertial_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const cybership2_f32_integral_gains_t *gains, float tau[3], float z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            cybership2_f32_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            cybership2_f32_zero_(z_dot, 3u);
        }
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        cybership2_f32_zero_(tau, 3u);
        cybership2_f32_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(tau, 3u);
        cybership2_f32_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        cybership2_f32_sincos_(psi, &t1, &t0);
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
        const float t8 = 33.8f*v + 1.0948f*r;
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
        const float t17 = fabsf(r);
        const float t18 = fabsf(v);
        const float t19 = 25.8f*u;
        float res[6];
        res[0] = 25.8f*nu_r_dot1 + nu_r1*(1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f) + t0*t15 + t1*t16 - t0*t9 - t1*t10 - t8*v_ref3;
        res[1] = 33.8f*nu_r_dot2 + 1.0948f*nu_r_dot3 + nu_r2*(0.805f*t17 + 36.47287f*t18 + 0.88965f) + t0*t16 + t1*t9 + v_ref3*(t19 + 3.45f*t17 + 0.845f*t18 + 7.25f) - t0*t10 - t1*t15;
        const float Pi_31 = gains->Pi[6];
        const float Pi_32 = gains->Pi[7];
        const float Pi_33 = gains->Pi[8];
        const float Kd_31 = gains->Kd[6];
        const float Kd_32 = gains->Kd[7];
        const float Kd_33 = gains->Kd[8];
        const float Ki_31 = gains->Ki[6];
        const float Ki_32 = gains->Ki[7];
        const float Ki_33 = gains->Ki[8];
        res[2] = 1.0948f*nu_r_dot2 + 2.7599998f*nu_r_dot3 + nu_r1*t8 + nu_r2*(-t19 - 3.95645f*t18 - 0.13f*t17 - 0.0313f) + v_ref3*(0.08f*t18 + 0.75f*t17 + 1.9f) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r + t13;
        if (!cybership2_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_f32_zero_(tau, 3u);
            cybership2_f32_zero_(z_dot, 3u);
            return cybership2_f32_finite_(eta, 3u) && cybership2_f32_finite_(nu, 3u) && cybership2_f32_finite_(eta_d, 3u) && cybership2_f32_finite_(eta_d_dot, 3u) && cybership2_f32_finite_(eta_d_ddot, 3u) && cybership2_f32_finite_(z, 3u) && cybership2_f32_finite_(gains->Lambda, 9u) && cybership2_f32_finite_(gains->Pi, 9u) && cybership2_f32_finite_(gains->Kd, 9u) && cybership2_f32_finite_(gains->Ki, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_f32_copy_(tau, res, 3u);
        cybership2_f32_copy_(z_dot, res + 3, 3u);
    }
    return CYBERSHIP2_OK;
}

/* ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle wrapped to [-pi, pi); from a wrapped state and a
 * step of less than a turn exact, the rounded x moved by whole turns of the rounded 2 pi (docs/codegen.md) */
static float cybership2_f32_wrap_(float x)
{
    return x - 6.2831855f * floorf((x + 3.1415927f) * 0.15915494f);
}

int cybership2_f32_reference_init(cybership2_f32_reference_t *state, const float eta[3])
{
    size_t i;
    if (state == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || !cybership2_f32_finite_(eta, 3u)) {
        cybership2_f32_zero_(state->eta_d, 3u);
        cybership2_f32_zero_(state->eta_d_dot, 3u);
        cybership2_f32_zero_(state->eta_d_ddot, 3u);
        return eta == NULL ? CYBERSHIP2_ERR_NULL : CYBERSHIP2_ERR_NONFINITE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0f;
        state->eta_d_ddot[i] = 0.0f;
    }
    state->eta_d[2] = cybership2_f32_wrap_(state->eta_d[2]);
    return CYBERSHIP2_OK;
}

static void cybership2_f32_zero3_(float *a, float *b, float *c)
{
    if (a != NULL) {
        cybership2_f32_zero_(a, 3u);
    }
    if (b != NULL) {
        cybership2_f32_zero_(b, 3u);
    }
    if (c != NULL) {
        cybership2_f32_zero_(c, 3u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void cybership2_f32_reference_dof_(float x0, float v0, float a0, float r, float dt, float w, float zeta, float vmax,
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
        x1 = cybership2_f32_wrap_(x1); /* the new angle wrapped: the state keeps its angles in [-pi, pi) */
    }
    *x = x1;
    *v = v0 + (a0 + jerk * dt / 2.0f) * dt;
    *a = a1;
}

int cybership2_f32_reference_step(cybership2_f32_reference_t *state, const float setpoint[3], float dt, float eta_d[3],
    float eta_d_dot[3], float eta_d_ddot[3])
{
    float x[3];
    float v[3];
    float a[3];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        cybership2_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!isfinite(dt) || !cybership2_f32_finite_(setpoint, 3u) || !cybership2_f32_finite_(state->eta_d, 3u)
        || !cybership2_f32_finite_(state->eta_d_dot, 3u) || !cybership2_f32_finite_(state->eta_d_ddot, 3u)) {
        cybership2_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    if (!(dt > 0.0f && dt <= CYBERSHIP2_F32_REFERENCE_DT_MAX)) {
        cybership2_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_DOMAIN;
    }
    cybership2_f32_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.25f, 1.0f,
        1.0f, 0.25f, 0, &x[0], &v[0], &a[0]);
    cybership2_f32_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.25f, 1.0f,
        1.0f, 0.25f, 0, &x[1], &v[1], &a[1]);
    cybership2_f32_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.25f, 1.0f,
        1.0f, 0.25f, 1, &x[2], &v[2], &a[2]);
    if (!cybership2_f32_finite_(x, 3u) || !cybership2_f32_finite_(v, 3u) || !cybership2_f32_finite_(a, 3u)) {
        cybership2_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_RANGE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = x[i];
        state->eta_d_dot[i] = v[i];
        state->eta_d_ddot[i] = a[i];
        eta_d[i] = x[i];
        eta_d_dot[i] = v[i];
        eta_d_ddot[i] = a[i];
    }
    return CYBERSHIP2_OK;
}
