/*
 * open_frame_uuv_analysis_f32.c: open_frame_uuv (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: open_frame_uuv_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "open_frame_uuv_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void open_frame_uuv_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void open_frame_uuv_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int open_frame_uuv_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of open_frame_uuv_analysis_f32_sincos_ */
static const float open_frame_uuv_analysis_f32_sincos_table_[64][2] = {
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
static inline void open_frame_uuv_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = open_frame_uuv_analysis_f32_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int open_frame_uuv_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        float res[9];
        res[0] = t0;
        res[1] = t1;
        res[2] = 0.0f;
        res[3] = -t1;
        res[4] = t0;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 1.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float res[1];
        res[0] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t0;
        float t2;
        open_frame_uuv_analysis_f32_sincos_(psi, &t0, &t2);
        const float t1 = t0*t0;
        const float t3 = t2*t2;
        const float t4 = -114.0f*t0*t2;
        const float t5 = -50.0f*t0;
        const float t6 = 50.0f*t2;
        float res[9];
        res[0] = 290.0f*t3 + 404.0f*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 290.0f*t1 + 404.0f*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 132.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u) || !open_frame_uuv_analysis_f32_finite_(eta_dot, 2u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float psi_dot = eta_dot[2];
        const float t2 = 228.0f*psi_dot*t0*t1;
        const float t3 = 114.0f*psi_dot;
        const float t4 = t3*t1*t1 - t3*t0*t0;
        const float t5 = 50.0f*psi_dot;
        const float t6 = -t0*t5;
        const float t7 = -t1*t5;
        float res[9];
        res[0] = t2;
        res[1] = t4;
        res[2] = t6;
        res[3] = t4;
        res[4] = -t2;
        res[5] = t7;
        res[6] = t6;
        res[7] = t7;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 114.0f*psi_dot*t0*t1;
        const float t3 = psi_dot*t1*t1;
        const float t4 = psi_dot*t0*t0;
        const float t5 = 290.0f*u;
        const float t6 = t1*t5;
        const float t7 = 404.0f*v;
        const float t8 = -t7 - 50.0f*psi_dot;
        const float t9 = t0*t5;
        float res[9];
        res[0] = t2;
        res[1] = 290.0f*t4 + 404.0f*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -404.0f*t4 - 290.0f*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 404.0f*t1*v;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u) || !open_frame_uuv_analysis_f32_finite_(eta_dot + 2, 1u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = t1*t1;
        const float t3 = 164.0f*fabsf(u) + 613.0f;
        const float t4 = t0*t0;
        const float t5 = 268.0f*fabsf(v) + 95.0f;
        const float t6 = t0*t1*t5 - t0*t1*t3;
        float res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0f;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 3u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 3u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = 57.0f*u;
        const float psi_dot = eta_dot[2];
        const float t3 = 25.0f*psi_dot + 57.0f*v;
        const float t4 = t1*t2 - t0*t3;
        const float t5 = t0*t2 + t1*t3;
        float res[9];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = t4;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = -t5;
        res[6] = -t4;
        res[7] = t5;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 347.0f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = 25.0f*psi_dot;
        const float t5 = t0*t4;
        const float t6 = 290.0f*u;
        const float t7 = t1*t6;
        const float t8 = 50.0f*psi_dot + 404.0f*v;
        const float t9 = -t8;
        const float t10 = t0*t6 + t1*t4;
        float res[9];
        res[0] = 0.0f;
        res[1] = t3;
        res[2] = t5 - t7 + t0*t9;
        res[3] = -t3;
        res[4] = 0.0f;
        res[5] = t10 + t1*t9;
        res[6] = t7 - t5 + t0*t8;
        res[7] = -t10 + t1*t8;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t2 = p_n1*t0 + p_n2*t1;
        const float t3 = p_n2*t0 - p_n1*t1;
        const float u = 0.0034482758f*t2;
        const float p_n3 = p[2];
        const float v = -0.0009837098f*p_n3 + 0.0025969937f*t3;
        const float r = -0.0009837098f*t3 + 0.007948375f*p_n3;
        const float t4 = t0*u;
        const float t5 = t1*u;
        const float t6 = t1*t1;
        const float t7 = 164.0f*fabsf(u) + 613.0f;
        const float t8 = t0*t0;
        const float t9 = 268.0f*fabsf(v) + 95.0f;
        const float t10 = t0*t1*t9 - t0*t1*t7;
        const float t11 = 290.0f*t5;
        const float t12 = 50.0f*r + 404.0f*v;
        const float t13 = -t12;
        const float t14 = t1*t2;
        const float t15 = t0*t3;
        const float t16 = 290.0f*t4 + t1*t3 - t0*t2;
        float res[9];
        res[0] = t6*t7 + t8*t9;
        res[1] = t10;
        res[2] = t14 + t15 - t11 + t0*t13;
        res[3] = t10;
        res[4] = t6*t9 + t7*t8;
        res[5] = t16 + t1*t13;
        res[6] = t11 - t14 - t15 + t0*t12;
        res[7] = -t16 + t1*t12;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float p_n3 = p[2];
        const float r = -0.0009837098f*p_b2 + 0.007948375f*p_n3;
        const float t2 = 114.0f*r*t0*t1;
        const float t3 = r*t1*t1;
        const float t4 = r*t0*t0;
        const float t5 = p_b1*t1;
        const float t6 = -p_b2 + 50.0f*r;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = -t2;
        res[1] = 290.0f*t3 + 404.0f*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -404.0f*t3 - 290.0f*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float p_n3 = p[2];
        const float r = -0.0009837098f*p_b2 + 0.007948375f*p_n3;
        const float t2 = 347.0f*r;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = p_b1*t1;
        const float t5 = p_b2 - 25.0f*r;
        const float t6 = -t5;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = 0.0f;
        res[1] = t3;
        res[2] = -t4 + t0*t6;
        res[3] = -t3;
        res[4] = 0.0f;
        res[5] = t7 + t1*t6;
        res[6] = t4 + t0*t5;
        res[7] = -t7 + t1*t5;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float u = 0.0034482758f*p_b1;
        const float p_n3 = p[2];
        const float v = -0.0009837098f*p_n3 + 0.0025969937f*p_b2;
        const float t2 = t1*t1;
        const float t3 = 164.0f*fabsf(u) + 613.0f;
        const float t4 = t0*t0;
        const float t5 = 268.0f*fabsf(v) + 95.0f;
        const float t6 = t0*t1*t5 - t0*t1*t3;
        float res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0f;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        res[0] = 0.0017241379f*p_b1*p_b1 + 0.5f*p_b2*(-0.0009837098f*p_b3 + 0.0025969937f*p_b2) + 0.5f*p_b3*(-0.0009837098f*p_b2 + 0.007948375f*p_b3);
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p_b, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        float res[1];
        const float p_n3 = p[2];
        res[0] = 0.0017241379f*p_b1*p_b1 + 0.5f*p_b2*(-0.0009837098f*p_n3 + 0.0025969937f*p_b2) + 0.5f*p_n3*(-0.0009837098f*p_b2 + 0.007948375f*p_n3);
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t2 = p_n1*t0 + p_n2*t1;
        const float t3 = p_n2*t0 - p_n1*t1;
        const float u = 0.0034482758f*t2;
        const float p_n3 = p[2];
        const float v = -0.0009837098f*p_n3 + 0.0025969937f*t3;
        const float r = -0.0009837098f*t3 + 0.007948375f*p_n3;
        const float t4 = t0*u;
        const float x_dot = t4 - t1*v;
        const float t5 = t1*u;
        const float y_dot = t5 + t0*v;
        const float t6 = t1*t1;
        const float t7 = 164.0f*fabsf(u) + 613.0f;
        const float t8 = t0*t0;
        const float t9 = 268.0f*fabsf(v) + 95.0f;
        const float t10 = t0*t1*t9 - t0*t1*t7;
        const float t11 = 290.0f*t5;
        const float t12 = 50.0f*r + 404.0f*v;
        const float t13 = -t12;
        const float t14 = t1*t2;
        const float t15 = t0*t3;
        const float t16 = 290.0f*t4 + t1*t3 - t0*t2;
        float res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        res[3] = t0*tau1 - r*(t14 + t15 - t11 + t0*t13) - t1*tau2 - t10*y_dot - x_dot*(t6*t7 + t8*t9);
        res[4] = t0*tau2 + t1*tau1 - r*(t16 + t1*t13) - t10*x_dot - y_dot*(t6*t9 + t7*t8);
        const float tau3 = tau[2];
        res[5] = tau3 - 105.0f*r + t2*v - t3*u - x_dot*(t11 - t14 - t15 + t0*t12) - y_dot*(-t16 + t1*t12);
        if (!open_frame_uuv_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 6u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) && open_frame_uuv_analysis_f32_finite_(tau, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 6u);
    }
    return OPEN_FRAME_UUV_OK;
}
