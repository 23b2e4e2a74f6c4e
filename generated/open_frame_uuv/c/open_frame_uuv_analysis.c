/*
 * open_frame_uuv_analysis.c: open_frame_uuv (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: open_frame_uuv_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "open_frame_uuv_analysis.h"

#include <math.h>
#include <stddef.h>

static void open_frame_uuv_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void open_frame_uuv_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int open_frame_uuv_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of open_frame_uuv_analysis_sincos_ */
static const double open_frame_uuv_analysis_sincos_table_[64][2] = {
    {0.0, 1.0},
    {0.0980171403295606, 0.9951847266721969},
    {0.19509032201612828, 0.9807852804032304},
    {0.2902846772544624, 0.9569403357322088},
    {0.3826834323650898, 0.9238795325112867},
    {0.47139673682599764, 0.881921264348355},
    {0.5555702330196022, 0.8314696123025452},
    {0.6343932841636455, 0.773010453362737},
    {0.7071067811865476, 0.7071067811865476},
    {0.773010453362737, 0.6343932841636455},
    {0.8314696123025452, 0.5555702330196022},
    {0.881921264348355, 0.47139673682599764},
    {0.9238795325112867, 0.3826834323650898},
    {0.9569403357322088, 0.2902846772544624},
    {0.9807852804032304, 0.19509032201612828},
    {0.9951847266721969, 0.0980171403295606},
    {1.0, 0.0},
    {0.9951847266721969, -0.0980171403295606},
    {0.9807852804032304, -0.19509032201612828},
    {0.9569403357322088, -0.2902846772544624},
    {0.9238795325112867, -0.3826834323650898},
    {0.881921264348355, -0.47139673682599764},
    {0.8314696123025452, -0.5555702330196022},
    {0.773010453362737, -0.6343932841636455},
    {0.7071067811865476, -0.7071067811865476},
    {0.6343932841636455, -0.773010453362737},
    {0.5555702330196022, -0.8314696123025452},
    {0.47139673682599764, -0.881921264348355},
    {0.3826834323650898, -0.9238795325112867},
    {0.2902846772544624, -0.9569403357322088},
    {0.19509032201612828, -0.9807852804032304},
    {0.0980171403295606, -0.9951847266721969},
    {0.0, -1.0},
    {-0.0980171403295606, -0.9951847266721969},
    {-0.19509032201612828, -0.9807852804032304},
    {-0.2902846772544624, -0.9569403357322088},
    {-0.3826834323650898, -0.9238795325112867},
    {-0.47139673682599764, -0.881921264348355},
    {-0.5555702330196022, -0.8314696123025452},
    {-0.6343932841636455, -0.773010453362737},
    {-0.7071067811865476, -0.7071067811865476},
    {-0.773010453362737, -0.6343932841636455},
    {-0.8314696123025452, -0.5555702330196022},
    {-0.881921264348355, -0.47139673682599764},
    {-0.9238795325112867, -0.3826834323650898},
    {-0.9569403357322088, -0.2902846772544624},
    {-0.9807852804032304, -0.19509032201612828},
    {-0.9951847266721969, -0.0980171403295606},
    {-1.0, 0.0},
    {-0.9951847266721969, 0.0980171403295606},
    {-0.9807852804032304, 0.19509032201612828},
    {-0.9569403357322088, 0.2902846772544624},
    {-0.9238795325112867, 0.3826834323650898},
    {-0.881921264348355, 0.47139673682599764},
    {-0.8314696123025452, 0.5555702330196022},
    {-0.773010453362737, 0.6343932841636455},
    {-0.7071067811865476, 0.7071067811865476},
    {-0.6343932841636455, 0.773010453362737},
    {-0.5555702330196022, 0.8314696123025452},
    {-0.47139673682599764, 0.881921264348355},
    {-0.3826834323650898, 0.9238795325112867},
    {-0.2902846772544624, 0.9569403357322088},
    {-0.19509032201612828, 0.9807852804032304},
    {-0.0980171403295606, 0.9951847266721969}
};

/*
 * *s = sin(x), *c = cos(x) (docs/codegen.md, "Sine and cosine"). For |x| <= 1600: x = k h + r with k the
 * integer nearest to x/h and h = 0.09817477042452083 + 1.6020900947441083e-13 + 2.4659713541020034e-25
 * (k times each of the first 2 pieces is exact for |k| < 2^14), minimax polynomials for sin r and
 * cos r - 1 on |r| <= h/2, and the table entry j = k mod 64. Otherwise (huge angles, NaN, +-inf) libm's sin and cos.
 */
static inline void open_frame_uuv_analysis_sincos_(double x, double *s, double *c)
{
    if (!(fabs(x) <= 1600.0)) {
        *s = sin(x);
        *c = cos(x);
    } else {
        const int k = (int)(x*10.185916357881302 + 16384.5) - 16384;
        const double kf = (double)k;
        const double r = x - kf*0.09817477042452083 - kf*1.6020900947441083e-13 - kf*2.4659713541020034e-25;
        const double z = r*r;
        const double sr = r + r*z*(-0.16666666666665958 + z*(0.008333333315517581 + z*(-0.00019839994368132843)));
        const double cm = z*(-0.5 + z*(0.04166666658349882 + z*(-0.0013887957445921422)));
        const double *t = open_frame_uuv_analysis_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int open_frame_uuv_J_inv(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        double res[9];
        res[0] = t0;
        res[1] = t1;
        res[2] = 0.0;
        res[3] = -t1;
        res[4] = t0;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 1.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_potential(const double eta[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        double res[1];
        res[0] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t0;
        double t2;
        open_frame_uuv_analysis_sincos_(psi, &t0, &t2);
        const double t1 = t0*t0;
        const double t3 = t2*t2;
        const double t4 = -114.0*t0*t2;
        const double t5 = -50.0*t0;
        const double t6 = 50.0*t2;
        double res[9];
        res[0] = 290.0*t3 + 404.0*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 290.0*t1 + 404.0*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 132.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 2u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double psi_dot = eta_dot[2];
        const double t2 = 228.0*psi_dot*t0*t1;
        const double t3 = 114.0*psi_dot;
        const double t4 = t3*t1*t1 - t3*t0*t0;
        const double t5 = 50.0*psi_dot;
        const double t6 = -t0*t5;
        const double t7 = -t1*t5;
        double res[9];
        res[0] = t2;
        res[1] = t4;
        res[2] = t6;
        res[3] = t4;
        res[4] = -t2;
        res[5] = t7;
        res[6] = t6;
        res[7] = t7;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_C_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 114.0*psi_dot*t0*t1;
        const double t3 = psi_dot*t1*t1;
        const double t4 = psi_dot*t0*t0;
        const double t5 = 290.0*u;
        const double t6 = t1*t5;
        const double t7 = 404.0*v;
        const double t8 = -t7 - 50.0*psi_dot;
        const double t9 = t0*t5;
        double res[9];
        res[0] = t2;
        res[1] = 290.0*t4 + 404.0*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -404.0*t4 - 290.0*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 404.0*t1*v;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot + 2, 1u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = t1*t1;
        const double t3 = 164.0*fabs(u) + 613.0;
        const double t4 = t0*t0;
        const double t5 = 268.0*fabs(v) + 95.0;
        const double t6 = t0*t1*t5 - t0*t1*t3;
        double res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_g_eta(const double eta[3], double out[3])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        double res[3];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 3u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 3u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = 57.0*u;
        const double psi_dot = eta_dot[2];
        const double t3 = 25.0*psi_dot + 57.0*v;
        const double t4 = t1*t2 - t0*t3;
        const double t5 = t0*t2 + t1*t3;
        double res[9];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = t4;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = -t5;
        res[6] = -t4;
        res[7] = t5;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_alt(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 347.0*psi_dot;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = 25.0*psi_dot;
        const double t5 = t0*t4;
        const double t6 = 290.0*u;
        const double t7 = t1*t6;
        const double t8 = 50.0*psi_dot + 404.0*v;
        const double t9 = -t8;
        const double t10 = t0*t6 + t1*t4;
        double res[9];
        res[0] = 0.0;
        res[1] = t3;
        res[2] = t5 - t7 + t0*t9;
        res[3] = -t3;
        res[4] = 0.0;
        res[5] = t10 + t1*t9;
        res[6] = t7 - t5 + t0*t8;
        res[7] = -t10 + t1*t8;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_L(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t2 = p_n1*t0 + p_n2*t1;
        const double t3 = p_n2*t0 - p_n1*t1;
        const double u = 0.0034482758620689655*t2;
        const double p_n3 = p[2];
        const double v = -0.0009837097662705595*p_n3 + 0.002596993782954277*t3;
        const double r = -0.0009837097662705595*t3 + 0.00794837491146612*p_n3;
        const double t4 = t0*u;
        const double t5 = t1*u;
        const double t6 = t1*t1;
        const double t7 = 164.0*fabs(u) + 613.0;
        const double t8 = t0*t0;
        const double t9 = 268.0*fabs(v) + 95.0;
        const double t10 = t0*t1*t9 - t0*t1*t7;
        const double t11 = 290.0*t5;
        const double t12 = 50.0*r + 404.0*v;
        const double t13 = -t12;
        const double t14 = t1*t2;
        const double t15 = t0*t3;
        const double t16 = 290.0*t4 + t1*t3 - t0*t2;
        double res[9];
        res[0] = t6*t7 + t8*t9;
        res[1] = t10;
        res[2] = t14 + t15 - t11 + t0*t13;
        res[3] = t10;
        res[4] = t6*t9 + t7*t8;
        res[5] = t16 + t1*t13;
        res[6] = t11 - t14 - t15 + t0*t12;
        res[7] = -t16 + t1*t12;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_E(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double p_n3 = p[2];
        const double r = -0.0009837097662705595*p_b2 + 0.00794837491146612*p_n3;
        const double t2 = 114.0*r*t0*t1;
        const double t3 = r*t1*t1;
        const double t4 = r*t0*t0;
        const double t5 = p_b1*t1;
        const double t6 = -p_b2 + 50.0*r;
        const double t7 = p_b1*t0;
        double res[9];
        res[0] = -t2;
        res[1] = 290.0*t3 + 404.0*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -404.0*t3 - 290.0*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double p_n3 = p[2];
        const double r = -0.0009837097662705595*p_b2 + 0.00794837491146612*p_n3;
        const double t2 = 347.0*r;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = p_b1*t1;
        const double t5 = p_b2 - 25.0*r;
        const double t6 = -t5;
        const double t7 = p_b1*t0;
        double res[9];
        res[0] = 0.0;
        res[1] = t3;
        res[2] = -t4 + t0*t6;
        res[3] = -t3;
        res[4] = 0.0;
        res[5] = t7 + t1*t6;
        res[6] = t4 + t0*t5;
        res[7] = -t7 + t1*t5;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double u = 0.0034482758620689655*p_b1;
        const double p_n3 = p[2];
        const double v = -0.0009837097662705595*p_n3 + 0.002596993782954277*p_b2;
        const double t2 = t1*t1;
        const double t3 = 164.0*fabs(u) + 613.0;
        const double t4 = t0*t0;
        const double t5 = 268.0*fabs(v) + 95.0;
        const double t6 = t0*t1*t5 - t0*t1*t3;
        double res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_body(const double eta[3], const double p_b[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        res[0] = 0.0017241379310344827*p_b1*p_b1 + 0.5*p_b2*(-0.0009837097662705595*p_b3 + 0.002596993782954277*p_b2) + 0.5*p_b3*(-0.0009837097662705595*p_b2 + 0.00794837491146612*p_b3);
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p_b, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_inertial(const double eta[3], const double p[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        double res[1];
        const double p_n3 = p[2];
        res[0] = 0.0017241379310344827*p_b1*p_b1 + 0.5*p_b2*(-0.0009837097662705595*p_n3 + 0.002596993782954277*p_b2) + 0.5*p_n3*(-0.0009837097662705595*p_b2 + 0.00794837491146612*p_n3);
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        open_frame_uuv_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t2 = p_n1*t0 + p_n2*t1;
        const double t3 = p_n2*t0 - p_n1*t1;
        const double u = 0.0034482758620689655*t2;
        const double p_n3 = p[2];
        const double v = -0.0009837097662705595*p_n3 + 0.002596993782954277*t3;
        const double r = -0.0009837097662705595*t3 + 0.00794837491146612*p_n3;
        const double t4 = t0*u;
        const double x_dot = t4 - t1*v;
        const double t5 = t1*u;
        const double y_dot = t5 + t0*v;
        const double t6 = t1*t1;
        const double t7 = 164.0*fabs(u) + 613.0;
        const double t8 = t0*t0;
        const double t9 = 268.0*fabs(v) + 95.0;
        const double t10 = t0*t1*t9 - t0*t1*t7;
        const double t11 = 290.0*t5;
        const double t12 = 50.0*r + 404.0*v;
        const double t13 = -t12;
        const double t14 = t1*t2;
        const double t15 = t0*t3;
        const double t16 = 290.0*t4 + t1*t3 - t0*t2;
        double res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        res[3] = t0*tau1 - r*(t14 + t15 - t11 + t0*t13) - t1*tau2 - t10*y_dot - x_dot*(t6*t7 + t8*t9);
        res[4] = t0*tau2 + t1*tau1 - r*(t16 + t1*t13) - t10*x_dot - y_dot*(t6*t9 + t7*t8);
        const double tau3 = tau[2];
        res[5] = tau3 - 105.0*r + t2*v - t3*u - x_dot*(t11 - t14 - t15 + t0*t12) - y_dot*(-t16 + t1*t12);
        if (!open_frame_uuv_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 6u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) && open_frame_uuv_analysis_finite_(tau, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 6u);
    }
    return OPEN_FRAME_UUV_OK;
}
