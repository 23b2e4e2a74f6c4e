/*
 * bluerov2_heavy_analysis_f32.c: bluerov2_heavy (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: bluerov2_heavy_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "bluerov2_heavy_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void bluerov2_heavy_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void bluerov2_heavy_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int bluerov2_heavy_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of bluerov2_heavy_analysis_f32_sincos_ */
static const float bluerov2_heavy_analysis_f32_sincos_table_[64][2] = {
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
static inline void bluerov2_heavy_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = bluerov2_heavy_analysis_f32_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int bluerov2_heavy_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t4;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t4);
        const float psi = eta[5];
        float t1;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t1, &t0);
        const float theta = eta[4];
        float t2;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t2, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t3 = -t2;
        const float t6 = t0*t5;
        const float t7 = t0*t4;
        const float t8 = t1*t5;
        const float t9 = cth*t5;
        const float t10 = cth*t4;
        float res[36];
        res[0] = cth*t0;
        res[1] = cth*t1;
        res[2] = t3;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t2*t6 - t1*t4;
        res[7] = t7 + t2*t8;
        res[8] = t9;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t8 + t2*t7;
        res[13] = -t6 + t1*t2*t4;
        res[14] = t10;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = 1.0f;
        res[22] = 0.0f;
        res[23] = t3;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t4;
        res[29] = t9;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = 0.0f;
        res[34] = -t5;
        res[35] = t10;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        bluerov2_heavy_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        bluerov2_heavy_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float res[1];
        const float z = eta[2];
        res[0] = -0.982f*z - 1.31588f*cos_phi*cos_theta;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t3;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t3, &t7);
        const float psi = eta[5];
        float t4;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t4, &t0);
        const float theta = eta[4];
        float t6;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t6, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t1 = cth*cth;
        const float t2 = 19.86f*t1;
        const float t5 = t3*t4;
        const float t8 = t0*t7;
        const float t9 = t6*t8;
        const float t10 = t5 + t9;
        const float t11 = 32.18f*t5 + 32.18f*t9;
        const float t12 = t4*t7;
        const float t13 = t0*t3;
        const float t14 = t13*t6;
        const float t15 = t14 - t12;
        const float t16 = -20.62f*t12 + 20.62f*t14;
        const float t17 = t0*t2*t4;
        const float t18 = t5*t6;
        const float t19 = t18 + t8;
        const float t20 = -t13 + t4*t6*t7;
        const float t21 = 19.86f*cth*t6;
        const float t22 = -t0*t21;
        const float t23 = cth*t7;
        const float t24 = cth*t3;
        const float t25 = -32.18f*t13 + 32.18f*t4*t6*t7;
        const float t26 = 20.62f*t18 + 20.62f*t8;
        const float t27 = -t21*t4;
        const float t28 = 32.18f*t23;
        const float t29 = 20.62f*t24;
        const float t30 = t6*t6;
        const float t31 = t3*t3;
        const float t32 = t1*t31;
        const float t33 = t7*t7;
        const float t34 = t1*t33;
        const float t35 = -0.449f*t6;
        const float t36 = -0.227f*t24*t7;
        float res[36];
        res[0] = t10*t11 + t15*t16 + t2*t0*t0;
        res[1] = t17 + t11*t20 + t16*t19;
        res[2] = t22 + t11*t23 + t16*t24;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t17 + t10*t25 + t15*t26;
        res[7] = t19*t26 + t2*t4*t4 + t20*t25;
        res[8] = t27 + t23*t25 + t24*t26;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t22 + t10*t28 + t15*t29;
        res[13] = t27 + t19*t29 + t20*t28;
        res[14] = 19.86f*t30 + 20.62f*t32 + 32.18f*t34;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = 0.449f;
        res[22] = 0.0f;
        res[23] = t35;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = 0.365f*t33 + 0.592f*t31;
        res[29] = t36;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t35;
        res[34] = t36;
        res[35] = 0.365f*t32 + 0.592f*t34 + 0.449f*t30;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 3u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t6;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t6);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float t7 = t1*t6;
        const float t8 = t3*t5;
        const float t9 = t7 + t0*t8;
        const float t10 = t1*t5;
        const float t11 = t0*t10 - t3*t6;
        const float t12 = t8 + t0*t7;
        const float t13 = t10 - t0*t3*t6;
        const float t14 = -t13;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t6*theta_dot;
        const float r = t15*t6 - t5*theta_dot;
        const float t16 = 12.32f*q;
        const float t17 = -t11;
        const float t18 = 11.56f*p;
        const float t19 = t16*t2 + t17*t18;
        const float t20 = 0.76f*r;
        const float t21 = -t12;
        const float t22 = -t2*t20 + 11.56f*p*t21;
        const float t23 = -t16*t21 + 0.76f*r*t17;
        const float t24 = cth*t6;
        const float t25 = cth*t5;
        const float t26 = -t9;
        const float t27 = t16*t4 + t18*t26;
        const float t28 = -t20*t4 + 11.56f*p*t13;
        const float t29 = -t13*t16 + 0.76f*r*t26;
        const float t30 = t16*t24 - t20*t25;
        const float t31 = -t0*t16 - t18*t25;
        const float t32 = -t18*t24 + 0.76f*r*t0;
        const float t33 = t6*t6;
        const float t34 = 0.449f*q;
        const float t35 = t33*t34 - 0.449f*r*t5*t6;
        const float t36 = -t35;
        const float t37 = t5*t5;
        const float t38 = -0.449f*r*t37 + t34*t5*t6;
        const float t39 = -t38;
        const float t40 = t35*t5 - t38*t6;
        const float t41 = t0/cth;
        const float t42 = 1.184f*t41;
        const float t43 = q*t42*t6*t6*t6 - r*t33*t42*t5;
        const float t44 = 0.227f*t41;
        const float t45 = q*t5;
        const float t46 = r*t6;
        const float t47 = 0.957f*t41;
        const float t48 = 0.227f*p + t44*t45 + t44*t46 + t33*t45*t47 - t37*t46*t47;
        const float t49 = t48*t6;
        const float t50 = -t49 + t43*t5;
        const float t51 = 0.73f*t41;
        const float t52 = -r*t51*t5*t5*t5 + q*t37*t51*t6;
        const float t53 = t48*t5 - t52*t6;
        const float t54 = -t24*t35 - t25*t38;
        const float t55 = t0*t35 - t24*t43 - cth*t48*t5;
        const float t56 = t0*t38 - cth*t49 - t25*t52;
        float res[36];
        res[0] = t11*t22 + t12*t19 + t2*t23;
        res[1] = t14*t19 + t22*t9 + t23*t4;
        res[2] = t19*t24 + t22*t25 - t0*t23;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t11*t28 + t12*t27 + t2*t29;
        res[7] = t14*t27 + t28*t9 + t29*t4;
        res[8] = t24*t27 + t25*t28 - t0*t29;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t11*t32 + t12*t31 + t2*t30;
        res[13] = t14*t31 + t30*t4 + t32*t9;
        res[14] = t24*t31 + t25*t32 - t0*t30;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = 0.0f;
        res[22] = t39*t6 - t36*t5;
        res[23] = t24*t36 + t25*t39;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = t40;
        res[28] = t53*t6 - t5*t50;
        res[29] = t24*t50 + t25*t53 - t0*t40;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t54;
        res[34] = t56*t6 - t5*t55;
        res[35] = t24*t55 + t25*t56 - t0*t54;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float t6 = cth*z_dot;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float v = t10*y_dot + t12*x_dot + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float w = t13*x_dot + t14*y_dot + t6*t7;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = 19.86f*t2;
        const float t17 = -q*t16 + 20.62f*p*t12;
        const float t18 = 32.18f*t13;
        const float t19 = r*t16 - p*t18;
        const float t20 = q*t18 - 20.62f*r*t12;
        const float t21 = cth*t5;
        const float t22 = cth*t7;
        const float t23 = 20.62f*v;
        const float t24 = 32.18f*w;
        const float t25 = t13*t23 - t12*t24;
        const float t26 = -t2*t23 + 19.86f*t12*u;
        const float t27 = 19.86f*u;
        const float t28 = t13*t27;
        const float t29 = -t28 + t2*t24;
        const float t30 = 19.86f*t4;
        const float t31 = -q*t30 + 20.62f*p*t10;
        const float t32 = 32.18f*t14;
        const float t33 = q*t32 - 20.62f*r*t10;
        const float t34 = r*t30 - p*t32;
        const float t35 = t14*t23 - t10*t24;
        const float t36 = -t23*t4 + 19.86f*t10*u;
        const float t37 = t14*t27;
        const float t38 = -t37 + t24*t4;
        const float t39 = 32.18f*t22;
        const float t40 = 20.62f*t21;
        const float t41 = q*t39 - r*t40;
        const float t42 = 19.86f*t0;
        const float t43 = p*t40 + q*t42;
        const float t44 = -p*t39 - r*t42;
        const float t45 = t22*t23 - t21*t24;
        const float t46 = t0*t23 + t21*t27;
        const float t47 = -t0*t24 - t22*t27;
        const float t48 = t21*t47 + t22*t46 - t0*t45;
        const float t49 = 0.365f*q;
        const float t50 = t7*t7;
        const float t51 = 0.449f*q;
        const float t52 = -t49 - t50*t51 + 0.449f*r*t5*t7;
        const float t53 = 0.592f*r;
        const float t54 = t5*t5;
        const float t55 = t53 + 0.449f*r*t54 - t5*t51*t7;
        const float t56 = -t23*t5 - t24*t7;
        const float t57 = cth*t27;
        const float t58 = t49*t5;
        const float t59 = t53*t7;
        const float t60 = -t58 - t59;
        const float t61 = 1.0f/cth;
        const float t62 = t0*t61;
        const float t63 = 0.592f*q;
        const float t64 = -t62*t63*t7*t7*t7 + 0.592f*r*t0*t5*t50*t61;
        const float t65 = t58*t62;
        const float t66 = 0.365f*r*t62*t7;
        const float t67 = t65 + t66 + 0.814f*p + t54*t66 - t50*t65;
        const float t68 = t67*t7 - t5*t64;
        const float t69 = -t49*t54*t62*t7 + 0.365f*r*t0*t61*t5*t5*t5;
        const float t70 = t5*t62*t63;
        const float t71 = -t70 - 1.041f*p - t50*t70 - t59*t62 + 0.592f*r*t0*t54*t61*t7;
        const float t72 = t69*t7 - t5*t71;
        const float t73 = t22*t49 - t21*t53;
        const float t74 = t21*t67 + t22*t64 - t0*t52;
        const float t75 = t21*t69 + t22*t71 - t0*t55;
        float res[36];
        res[0] = t12*t19 + t13*t17 + t2*t20;
        res[1] = t10*t19 + t14*t17 + t20*t4;
        res[2] = t17*t22 + t19*t21 - t0*t20;
        res[3] = t25;
        res[4] = t29*t7 - t26*t5;
        res[5] = t21*t29 + t22*t26 - t0*t25;
        res[6] = t12*t34 + t13*t31 + t2*t33;
        res[7] = t10*t34 + t14*t31 + t33*t4;
        res[8] = t21*t34 + t22*t31 - t0*t33;
        res[9] = t35;
        res[10] = t38*t7 - t36*t5;
        res[11] = t21*t38 + t22*t36 - t0*t35;
        res[12] = t12*t44 + t13*t43 + t2*t41;
        res[13] = t10*t44 + t14*t43 + t4*t41;
        res[14] = t21*t44 + t22*t43 - t0*t41;
        res[15] = t45;
        res[16] = t47*t7 - t46*t5;
        res[17] = t48;
        res[18] = -t25;
        res[19] = -t35;
        res[20] = -t45;
        res[21] = 0.0f;
        res[22] = t55*t7 - t5*t52;
        res[23] = t21*t55 + t22*t52;
        res[24] = t2*t56 + t28*t7 + t12*t27*t5;
        res[25] = t37*t7 + t4*t56 + t10*t27*t5;
        res[26] = t50*t57 + t54*t57 - t0*t56;
        res[27] = t60;
        res[28] = t7*t72 - t5*t68;
        res[29] = t21*t72 + t22*t68 - t0*t60;
        res[30] = t12*t47 + t13*t46 + t2*t45;
        res[31] = t10*t47 + t14*t46 + t4*t45;
        res[32] = t48;
        res[33] = t73;
        res[34] = t7*t75 - t5*t74;
        res[35] = t21*t75 + t22*t74 - t0*t73;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float t6 = cth*z_dot;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float v = t10*y_dot + t12*x_dot + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float w = t13*x_dot + t14*y_dot + t6*t7;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = 141.0f*fabsf(u) + 13.7f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 217.0f*fabsf(v);
        const float t20 = 190.0f*fabsf(w) + 33.0f;
        const float t21 = t12*t19;
        const float t22 = t13*t20;
        const float t23 = t10*t21 + t14*t22 + t1*t18*t3;
        const float t24 = t0*t16;
        const float t25 = cth*t5;
        const float t26 = cth*t7;
        const float t27 = t21*t25 + t22*t26 - t2*t24;
        const float t28 = -t24*t4 + t10*t19*t25 + t14*t20*t26;
        const float t29 = t0*t0;
        const float t30 = t5*t5;
        const float t31 = t17*t30;
        const float t32 = t7*t7;
        const float t33 = t17*t32;
        const float t34 = 1.19f*fabsf(p);
        const float t35 = -t0*t34;
        const float t36 = 1.5f*fabsf(r);
        const float t37 = 0.47f*fabsf(q) + 0.8f;
        const float t38 = t26*t5;
        const float t39 = t37*t38 - t36*t38;
        float res[36];
        res[0] = t18*t1*t1 + t19*t12*t12 + t20*t13*t13;
        res[1] = t23;
        res[2] = t27;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t23;
        res[7] = t18*t3*t3 + t19*t10*t10 + t20*t14*t14;
        res[8] = t28;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t27;
        res[13] = t28;
        res[14] = t16*t29 + t19*t31 + t20*t33;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = t34;
        res[22] = 0.0f;
        res[23] = t35;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t30*t36 + t32*t37;
        res[29] = t39;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t35;
        res[34] = t39;
        res[35] = t29*t34 + t31*t37 + t33*t36;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t2;
        float t5;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t2, &t5);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 6u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t4 = t2*t3;
        const float t6 = t1*t5;
        const float t7 = 0.982f*cth*t5;
        const float t8 = t1*t2;
        const float t9 = cth*t2;
        const float t10 = 0.982f*t9;
        const float t11 = 0.982f*cth*cth;
        float res[6];
        res[0] = -t10*(t0*t8 - t3*t5) - t7*(t4 + t0*t6) + 0.982f*cth*t0*t1;
        res[1] = -t10*(t6 + t0*t4) - t7*(-t8 + t0*t3*t5) + 0.982f*cth*t0*t3;
        res[2] = -0.982f*t0*t0 - t11*t2*t2 - t11*t5*t5;
        res[3] = 1.31588f*t9;
        res[4] = 1.31588f*t0*t5;
        res[5] = 0.0f;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 6u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 6u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float t6 = cth*z_dot;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float v = t10*y_dot + t12*x_dot + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = t11 - t0*t3*t7;
        const float w = t13*x_dot + t6*t7 - t14*y_dot;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = -t12;
        const float t17 = 5.78f*w;
        const float t18 = -t13;
        const float t19 = 5.78f*v;
        const float t20 = t16*t17 + t18*t19;
        const float t21 = 0.76f*v;
        const float t22 = 12.32f*w;
        const float t23 = -t21*t5 - t22*t7;
        const float t24 = 0.5f*t2;
        const float t25 = t5*u;
        const float t26 = 0.38f*t25;
        const float t27 = t7*u;
        const float t28 = 6.16f*t27;
        const float t29 = t16*t26 + t18*t28 + t23*t24;
        const float t30 = cth*t7;
        const float t31 = cth*t5;
        const float t32 = t21*t30 - t22*t31;
        const float t33 = 11.56f*t0;
        const float t34 = -0.5f*t33*w + 0.38f*cth*t27;
        const float t35 = -6.16f*cth*t25 - 0.5f*t33*v;
        const float t36 = t16*t34 + t18*t35 - t24*t32;
        const float t37 = -t10;
        const float t38 = t14*t19 + t17*t37;
        const float t39 = 0.5f*t4;
        const float t40 = t14*t28 + t23*t39 + t26*t37;
        const float t41 = t14*t35 + t34*t37 - t32*t39;
        const float t42 = t17*t31 + t19*t30;
        const float t43 = t5*t5;
        const float t44 = cth*u;
        const float t45 = t7*t7;
        const float t46 = 0.5f*t0;
        const float t47 = t23*t46 + 0.38f*t43*t44 + 6.16f*t44*t45;
        const float t48 = t30*t35 + t31*t34 - 0.5f*t0*t32;
        const float t49 = q*t5;
        const float t50 = r*t7;
        const float t51 = 0.111f*t50 + 0.338f*t49;
        const float t52 = 0.1135f*q*t30 + 0.1135f*r*t31;
        const float t53 = 0.449f*p;
        const float t54 = t0/cth;
        const float t55 = 0.957f*t54;
        const float t56 = 0.5f*t30*(t53*t7 + t49*t55*t7 + 1.184f*r*t45*t54) + 0.5f*t31*(t5*t53 + t5*t50*t55 + 0.73f*q*t43*t54) - t46*(0.449f*t49 + 0.449f*t50);
        float res[36];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = t20;
        res[4] = -t29;
        res[5] = t36;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 0.0f;
        res[9] = t38;
        res[10] = -t40;
        res[11] = t41;
        res[12] = 0.0f;
        res[13] = 0.0f;
        res[14] = 0.0f;
        res[15] = -t42;
        res[16] = t47;
        res[17] = -t48;
        res[18] = -t20;
        res[19] = -t38;
        res[20] = t42;
        res[21] = 0.0f;
        res[22] = -t51;
        res[23] = t52;
        res[24] = t29;
        res[25] = t40;
        res[26] = -t47;
        res[27] = t51;
        res[28] = 0.0f;
        res[29] = t56;
        res[30] = -t36;
        res[31] = -t41;
        res[32] = t48;
        res[33] = -t52;
        res[34] = -t56;
        res[35] = 0.0f;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float t6 = cth*z_dot;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t0*t9;
        const float t11 = t10 + t8;
        const float t12 = t3*t7;
        const float t13 = t1*t5;
        const float t14 = t0*t13;
        const float t15 = t14 - t12;
        const float v = t11*y_dot + t15*x_dot + t5*t6;
        const float t16 = t0*t8;
        const float t17 = t16 + t9;
        const float t18 = -t13 + t0*t3*t7;
        const float w = t17*x_dot + t18*y_dot + t6*t7;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t19 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t19*t5 + t7*theta_dot;
        const float r = t19*t7 - t5*theta_dot;
        const float t20 = r*t15 - q*t17;
        const float t21 = 9.93f*t4;
        const float t22 = r*t11 - q*t18;
        const float t23 = 32.18f*t16 + 32.18f*t9;
        const float t24 = q*t4 - p*t11;
        const float t25 = p*t17 - r*t2;
        const float t26 = 10.31f*t10 + 10.31f*t8;
        const float t27 = q*t2 - p*t15;
        const float t28 = -16.09f*t13 + 16.09f*t0*t3*t7;
        const float t29 = -20.62f*t12 + 20.62f*t14;
        const float t30 = p*t18 - r*t4;
        const float t31 = t20*t21 + t25*t26 + t27*t28 - 0.5f*t23*t24 - 0.5f*t29*t30 - 9.93f*cth*t1*t22;
        const float t32 = q*t7;
        const float t33 = cth*t32;
        const float t34 = -t33 + cth*r*t5;
        const float t35 = r*t0;
        const float t36 = cth*p;
        const float t37 = t36*t7;
        const float t38 = t35 + t37;
        const float t39 = cth*t5;
        const float t40 = 10.31f*t39;
        const float t41 = cth*t7;
        const float t42 = 16.09f*t41;
        const float t43 = q*t0;
        const float t44 = t36*t5;
        const float t45 = -t43 - t44;
        const float t46 = 9.93f*t0;
        const float t47 = t20*t46 + 0.5f*t23*t45 + 0.5f*t29*t38 - t25*t40 - t27*t42 + 9.93f*t2*t34;
        const float t48 = 20.62f*v;
        const float t49 = 32.18f*w;
        const float t50 = t17*t48 - t15*t49;
        const float t51 = -t2*t48 + 19.86f*t15*u;
        const float t52 = 19.86f*u;
        const float t53 = t17*t52;
        const float t54 = -t53 + t2*t49;
        const float t55 = t21*t34 + t22*t46 + t26*t38 + t28*t45 - t24*t42 - t30*t40;
        const float t56 = t18*t48 - t11*t49;
        const float t57 = -t4*t48 + 19.86f*t11*u;
        const float t58 = t18*t52;
        const float t59 = -t58 + t4*t49;
        const float t60 = t41*t48 - t39*t49;
        const float t61 = t0*t48 + t39*t52;
        const float t62 = -t0*t49 - t41*t52;
        const float t63 = t39*t62 + t41*t61 - t0*t60;
        const float t64 = q*t5;
        const float t65 = r*t7;
        const float t66 = 0.365f*t64 + 0.592f*t65;
        const float t67 = t7*t7;
        const float t68 = cth*t67;
        const float t69 = r*t5;
        const float t70 = t32 - t69;
        const float t71 = 0.2245f*t70;
        const float t72 = t5*t5;
        const float t73 = cth*t72;
        const float t74 = 0.365f*t33 - 0.592f*cth*t69;
        const float t75 = t74 + t68*t71 + t71*t73;
        const float t76 = -t48*t5 - t49*t7;
        const float t77 = -t66;
        const float t78 = t0*t70;
        const float t79 = t0/cth;
        const float t80 = t7*t70*t79;
        const float t81 = t5*t80;
        const float t82 = p + t79*(t64 + t65);
        const float t83 = t82 - t81;
        const float t84 = -t81 - t82;
        const float t85 = -0.1825f*t7*(t41*t83 - t78*t5*t5*t5) + 0.296f*t41*(t7*t84 + t5*t67*t70*t79) + 0.296f*t5*(t39*t84 - t78*t7*t7*t7) + 0.1825f*t39*(-t5*t83 - t72*t80);
        const float t86 = -0.449f*t37 - 0.592f*t35;
        const float t87 = 0.365f*t43 + 0.449f*t44;
        float res[36];
        res[0] = 0.0f;
        res[1] = -t31;
        res[2] = t47;
        res[3] = t50;
        res[4] = t54*t7 - t5*t51;
        res[5] = t39*t54 + t41*t51 - t0*t50;
        res[6] = t31;
        res[7] = 0.0f;
        res[8] = t55;
        res[9] = t56;
        res[10] = t59*t7 - t5*t57;
        res[11] = t39*t59 + t41*t57 - t0*t56;
        res[12] = -t47;
        res[13] = -t55;
        res[14] = 0.0f;
        res[15] = t60;
        res[16] = t62*t7 - t5*t61;
        res[17] = t63;
        res[18] = -t50;
        res[19] = -t56;
        res[20] = -t60;
        res[21] = 0.0f;
        res[22] = t66;
        res[23] = -t75;
        res[24] = t2*t76 + t53*t7 + t15*t5*t52;
        res[25] = t4*t76 + t58*t7 + t11*t5*t52;
        res[26] = t52*t68 + t52*t73 - t0*t76;
        res[27] = t77;
        res[28] = 0.0f;
        res[29] = -t85 - t0*t77 + 0.449f*cth*p*t67 + 0.449f*cth*p*t72;
        res[30] = t15*t62 + t17*t61 + t2*t60;
        res[31] = t11*t62 + t18*t61 + t4*t60;
        res[32] = t63;
        res[33] = t75;
        res[34] = t85 + t7*t86 - t5*t87;
        res[35] = t39*t86 + t41*t87 - t0*t74;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t6;
        float t8;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t6, &t8);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float t5 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const float t7 = cth*p_n3;
        const float t9 = t1*t8;
        const float t10 = t3*t6;
        const float t11 = t9 + t0*t10;
        const float t12 = t3*t8;
        const float t13 = t1*t6;
        const float t14 = -t12 + t0*t13;
        const float t15 = p_n1*t14 + p_n2*t11 + t6*t7;
        const float t16 = t10 + t0*t9;
        const float t17 = t13 - t0*t3*t8;
        const float t18 = -t17;
        const float t19 = p_n1*t16 + p_n2*t18 + t7*t8;
        const float t20 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t21 = p_n6*t20;
        const float t22 = t0*t6;
        const float p_n4 = p[3];
        const float t23 = p_n4*t20;
        const float p_n5 = p[4];
        const float t24 = p_n5*t8 + t21*t6 + t22*t23;
        const float t25 = t0*t8;
        const float t26 = t21*t8 + t23*t25 - p_n5*t6;
        const float u = 0.05035247f*t5;
        const float v = 0.048496604f*t15;
        const float w = 0.031075202f*t19;
        const float p_ = 2.2271714f*p_n4;
        const float q = 2.739726f*t24;
        const float r = 1.6891892f*t26;
        const float t27 = cth*t6;
        const float t28 = cth*t8;
        const float t29 = q*t6;
        const float t30 = r*t8;
        const float t31 = q*t8;
        const float t32 = r*t6;
        const float t33 = 141.0f*fabsf(u) + 13.7f;
        const float t34 = cth*cth;
        const float t35 = t33*t34;
        const float t36 = 217.0f*fabsf(v);
        const float t37 = 190.0f*fabsf(w) + 33.0f;
        const float t38 = t14*t36;
        const float t39 = t16*t37;
        const float t40 = t11*t38 + t18*t39 + t1*t3*t35;
        const float t41 = t0*t33;
        const float t42 = t27*t38 + t28*t39 - t2*t41;
        const float t43 = 32.18f*w;
        const float t44 = t14*t43;
        const float t45 = t44 + t15*t16 - t14*t19 - 20.62f*t16*v;
        const float t46 = 20.62f*v;
        const float t47 = -t2*t46 + 19.86f*t14*u;
        const float t48 = 19.86f*u;
        const float t49 = t16*t48;
        const float t50 = -t49 + t2*t43;
        const float t51 = t0*t5;
        const float t52 = cth*t19;
        const float t53 = cth*t15;
        const float t54 = t13*t53 + t52*t9 - t1*t51;
        const float t55 = cth*t5;
        const float t56 = t3*t55;
        const float t57 = t17*t19;
        const float t58 = -t11;
        const float t59 = t15*t58;
        const float t60 = -t4*t41 + t11*t27*t36 + t18*t28*t37;
        const float t61 = t11*t43;
        const float t62 = t61 + t15*t18 + t19*t58 - 20.62f*t18*v;
        const float t63 = -t4*t46 + 19.86f*t11*u;
        const float t64 = t18*t48;
        const float t65 = -t64 + t4*t43;
        const float t66 = t10*t53 + t12*t52 - t3*t51;
        const float t67 = t1*t55 + t14*t15 + t16*t19;
        const float t68 = t6*t6;
        const float t69 = t8*t8;
        const float t70 = t28*t46 - t27*t43;
        const float t71 = t70 + t19*t27 - t15*t28;
        const float t72 = -t0*t43 - t28*t48;
        const float t73 = t0*t46 + t27*t48;
        const float t74 = t55 + t15*t22 + t19*t25;
        const float t75 = t27*t72 + t28*t73 - t0*t70;
        const float t76 = 1.19f*fabsf(p_);
        const float t77 = t24*t6;
        const float t78 = t26*t8;
        const float t79 = 0.365f*t29 + 0.592f*t30;
        const float t80 = t79 - t77 - t78;
        const float t81 = t0*t76;
        const float t82 = 0.365f*cth*t31;
        const float t83 = 0.592f*cth*t32;
        const float t84 = t26*t27;
        const float t85 = t24*t28;
        const float t86 = -t43*t8 - t46*t6;
        const float t87 = 0.449f*p_;
        const float t88 = 1.5f*fabsf(r);
        const float t89 = t8*t87 - t6*t88;
        const float t90 = 0.47f*fabsf(q) + 0.8f;
        const float t91 = t6*t87 + t8*t90;
        const float t92 = cth*p_n4 + t0*t77 + t0*t78;
        const float t93 = t81 + t83 - t82;
        const float t94 = -t28*t87 - 0.592f*r*t0 + cth*t6*t90;
        const float t95 = t27*t87 + t28*t88 + 0.365f*q*t0;
        float res[36];
        res[0] = t35*t1*t1 + t36*t14*t14 + t37*t16*t16;
        res[1] = t40;
        res[2] = t42;
        res[3] = -t45;
        res[4] = -t54 + t50*t8 - t47*t6;
        res[5] = t56 - t57 - t59 + t27*t50 + t28*t47 - t0*(-t44 + t16*t46);
        res[6] = t40;
        res[7] = t35*t3*t3 + t36*t11*t11 + t37*t18*t18;
        res[8] = t60;
        res[9] = -t62;
        res[10] = -t66 + t65*t8 - t6*t63;
        res[11] = -t67 - t0*(-t61 + t18*t46) + cth*t6*t65 + cth*t63*t8;
        res[12] = t42;
        res[13] = t60;
        res[14] = t33*t0*t0 + t34*t36*t68 + t34*t37*t69;
        res[15] = t71;
        res[16] = t74 + t72*t8 - t6*t73;
        res[17] = t75;
        res[18] = t45;
        res[19] = t62;
        res[20] = -t71;
        res[21] = t76;
        res[22] = t80;
        res[23] = t83 + t85 - t81 - t82 - t84;
        res[24] = t54 + t2*t86 + t49*t8 + t14*t48*t6;
        res[25] = t66 + t4*t86 + t64*t8 + t11*t48*t6;
        res[26] = -t74 - t0*t86 + 19.86f*cth*t68*u + 19.86f*cth*t69*u;
        res[27] = -t80;
        res[28] = t8*t91 - t6*t89;
        res[29] = -t92 + t0*t79 + cth*t6*t91 + cth*t8*t89;
        res[30] = t57 + t59 - t56 + t14*t72 + t16*t73 + t2*t70;
        res[31] = t67 + t11*t72 + t18*t73 + t4*t70;
        res[32] = t75;
        res[33] = t84 - t85 - t93;
        res[34] = t92 + t8*t94 - t6*t95;
        res[35] = t0*t93 + t27*t94 + t28*t95;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const float t6 = cth*p_n3;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const float t15 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t16 = p_n6*t15;
        const float t17 = t15*t5;
        const float p_n4 = p[3];
        const float t18 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const float t19 = t15*t7;
        const float p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const float p_ = 2.2271714f*p_n4;
        const float q = 2.739726f*p_b5;
        const float r = 1.6891892f*p_b6;
        const float t20 = cth*t5;
        const float t21 = cth*t7;
        const float t22 = q*t17;
        const float t23 = t0*t22;
        const float t24 = r*t19;
        const float t25 = t0*t24;
        const float t26 = q*t7;
        const float t27 = r*t5;
        const float t28 = 32.18f*q;
        const float t29 = -t2*t28 + 32.18f*p_*t12;
        const float t30 = 20.62f*r;
        const float t31 = 20.62f*p_;
        const float t32 = t2*t30 - t13*t31;
        const float t33 = 19.86f*q;
        const float t34 = 19.86f*r;
        const float t35 = t13*t33 - t12*t34;
        const float t36 = p_b2*t13 - p_b3*t12;
        const float t37 = p_b1*t12 - p_b2*t2;
        const float t38 = p_b1*t13;
        const float t39 = -t38 + p_b3*t2;
        const float t40 = -t28*t4 + 32.18f*p_*t10;
        const float t41 = t14*t33 - t10*t34;
        const float t42 = t30*t4 - t14*t31;
        const float t43 = p_b2*t14 - p_b3*t10;
        const float t44 = p_b1*t10 - p_b2*t4;
        const float t45 = p_b1*t14;
        const float t46 = -t45 + p_b3*t4;
        const float t47 = 19.86f*cth;
        const float t48 = t26*t47 - t27*t47;
        const float t49 = t0*t28 + 32.18f*p_*t20;
        const float t50 = -t0*t30 - t21*t31;
        const float t51 = p_b2*t21 - p_b3*t20;
        const float t52 = p_b1*t20 + p_b2*t0;
        const float t53 = -p_b1*t21 - p_b3*t0;
        const float t54 = t20*t53 + t21*t52 - t0*t51;
        const float t55 = -p_b2*t5 - p_b3*t7;
        const float t56 = t5*t5;
        const float t57 = cth*p_b1;
        const float t58 = t7*t7;
        const float t59 = p_b5 - 0.449f*t27*t7 + 0.449f*q*t58;
        const float t60 = -p_b6 - 0.449f*r*t56 + 0.449f*q*t5*t7;
        const float t61 = t60*t7 - t5*t59;
        const float t62 = t0*t15;
        const float t63 = 0.592f*t62;
        const float t64 = q*t63*t7*t7*t7 - t27*t58*t63;
        const float t65 = 0.592f*t23;
        const float t66 = 0.592f*t25;
        const float t67 = p_n4 + t65 + t66 + 0.592f*p_ + t58*t65 - t56*t66;
        const float t68 = t67*t7 - t5*t64;
        const float t69 = 0.365f*t62;
        const float t70 = t26*t56*t69 - r*t69*t5*t5*t5;
        const float t71 = 0.365f*t25;
        const float t72 = -p_n4 - t71 - 0.365f*p_ - 0.365f*t23 - t56*t71 + 0.365f*q*t0*t15*t5*t58;
        const float t73 = t7*t70 - t5*t72;
        const float t74 = t20*t60 + t21*t59;
        const float t75 = p_b5*t0 + t20*t67 + t21*t64;
        const float t76 = t20*t70 + t21*t72 - p_b6*t0;
        float res[36];
        res[0] = t12*t32 + t13*t29 + t2*t35;
        res[1] = t10*t32 + t14*t29 + t35*t4;
        res[2] = t20*t32 + t21*t29 - t0*t35;
        res[3] = t36;
        res[4] = t39*t7 - t37*t5;
        res[5] = t20*t39 + t21*t37 - t0*t36;
        res[6] = t12*t42 + t13*t40 + t2*t41;
        res[7] = t10*t42 + t14*t40 + t4*t41;
        res[8] = t20*t42 + t21*t40 - t0*t41;
        res[9] = t43;
        res[10] = t46*t7 - t44*t5;
        res[11] = t20*t46 + t21*t44 - t0*t43;
        res[12] = t12*t50 + t13*t49 + t2*t48;
        res[13] = t10*t50 + t14*t49 + t4*t48;
        res[14] = t20*t50 + t21*t49 - t0*t48;
        res[15] = t51;
        res[16] = t53*t7 - t5*t52;
        res[17] = t54;
        res[18] = -t36;
        res[19] = -t43;
        res[20] = -t51;
        res[21] = 0.0f;
        res[22] = p_b5*t5 + p_b6*t7;
        res[23] = -p_b5*t21 + cth*p_b6*t5;
        res[24] = t2*t55 + t38*t7 + p_b1*t12*t5;
        res[25] = t4*t55 + t45*t7 + p_b1*t10*t5;
        res[26] = t56*t57 + t57*t58 - t0*t55;
        res[27] = t61;
        res[28] = t7*t73 - t5*t68;
        res[29] = t20*t73 + t21*t68 - t0*t61;
        res[30] = t12*t53 + t13*t52 + t2*t51;
        res[31] = t10*t53 + t14*t52 + t4*t51;
        res[32] = t54;
        res[33] = t74;
        res[34] = t7*t76 - t5*t75;
        res[35] = t20*t76 + t21*t75 - t0*t74;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const float t6 = cth*p_n3;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const float t15 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t16 = p_n6*t15;
        const float t17 = t15*t5;
        const float p_n4 = p[3];
        const float t18 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const float t19 = t15*t7;
        const float p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const float p_ = 2.2271714f*p_n4;
        const float q = 2.739726f*p_b5;
        const float r = 1.6891892f*p_b6;
        const float t20 = cth*t5;
        const float t21 = cth*t7;
        const float t22 = q*t17;
        const float t23 = t0*t22;
        const float t24 = r*t19;
        const float t25 = t0*t24;
        const float t26 = q*t7;
        const float t27 = r*t5;
        const float t28 = 26.02f*q;
        const float t29 = -t2*t28 + 26.4f*p_*t12;
        const float t30 = 20.24f*r;
        const float t31 = 26.4f*p_;
        const float t32 = t2*t30 - t13*t31;
        const float t33 = t13*t28 - t12*t30;
        const float t34 = p_b2*t13 - p_b3*t12;
        const float t35 = p_b1*t12 - p_b2*t2;
        const float t36 = p_b1*t13;
        const float t37 = -t36 + p_b3*t2;
        const float t38 = -t28*t4 + 26.4f*p_*t10;
        const float t39 = t14*t28 - t10*t30;
        const float t40 = t30*t4 - t14*t31;
        const float t41 = p_b2*t14 - p_b3*t10;
        const float t42 = p_b1*t10 - p_b2*t4;
        const float t43 = p_b1*t14;
        const float t44 = -t43 + p_b3*t4;
        const float t45 = -20.24f*cth*t27 + 26.02f*cth*t26;
        const float t46 = t0*t28 + t20*t31;
        const float t47 = -t0*t30 - t21*t31;
        const float t48 = p_b2*t21 - p_b3*t20;
        const float t49 = p_b1*t20 + p_b2*t0;
        const float t50 = -p_b1*t21 - p_b3*t0;
        const float t51 = t20*t50 + t21*t49 - t0*t48;
        const float t52 = t5*t5;
        const float t53 = p_b6 - 0.2245f*t26*t5 + 0.2245f*r*t52;
        const float t54 = t7*t7;
        const float t55 = p_b5 + 0.2245f*q*t54 - 0.2245f*r*t5*t7;
        const float t56 = -t55;
        const float t57 = -p_b2*t5 - p_b3*t7;
        const float t58 = cth*p_b1;
        const float t59 = -t53;
        const float t60 = t59*t7 - t5*t55;
        const float t61 = p_n4 + 0.4785f*p_ + 0.4785f*t23 + 0.4785f*t25 - 0.1135f*t25*t52 + 0.1135f*t23*t54;
        const float t62 = t5*t7;
        const float t63 = -t61;
        const float t64 = t20*t59 + t21*t55;
        const float t65 = t21*t63 - t0*t53;
        const float t66 = t20*t61 - t0*t56;
        float res[36];
        res[0] = t12*t32 + t13*t29 + t2*t33;
        res[1] = t10*t32 + t14*t29 + t33*t4;
        res[2] = t20*t32 + t21*t29 - t0*t33;
        res[3] = t34;
        res[4] = t37*t7 - t35*t5;
        res[5] = t20*t37 + t21*t35 - t0*t34;
        res[6] = t12*t40 + t13*t38 + t2*t39;
        res[7] = t10*t40 + t14*t38 + t39*t4;
        res[8] = t20*t40 + t21*t38 - t0*t39;
        res[9] = t41;
        res[10] = t44*t7 - t42*t5;
        res[11] = t20*t44 + t21*t42 - t0*t41;
        res[12] = t12*t47 + t13*t46 + t2*t45;
        res[13] = t10*t47 + t14*t46 + t4*t45;
        res[14] = t20*t47 + t21*t46 - t0*t45;
        res[15] = t48;
        res[16] = t50*t7 - t49*t5;
        res[17] = t51;
        res[18] = -t34;
        res[19] = -t41;
        res[20] = -t48;
        res[21] = 0.0f;
        res[22] = t53*t7 - t5*t56;
        res[23] = t20*t53 + t21*t56;
        res[24] = t2*t57 + t36*t7 + p_b1*t12*t5;
        res[25] = t4*t57 + t43*t7 + p_b1*t10*t5;
        res[26] = t52*t58 + t54*t58 - t0*t57;
        res[27] = t60;
        res[28] = -t61*t62 - t62*t63;
        res[29] = -t0*t60 + cth*t54*t61 - cth*t52*t63;
        res[30] = t12*t50 + t13*t49 + t2*t48;
        res[31] = t10*t50 + t14*t49 + t4*t48;
        res[32] = t51;
        res[33] = t64;
        res[34] = t65*t7 - t5*t66;
        res[35] = t20*t65 + t21*t66 - t0*t64;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float t2 = cth*t1;
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const float t6 = cth*p_n3;
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const float t15 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t16 = p_n6*t15;
        const float t17 = t15*t5;
        const float p_n4 = p[3];
        const float t18 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const float t19 = t15*t7;
        const float p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const float u = 0.05035247f*p_b1;
        const float v = 0.048496604f*p_b2;
        const float w = 0.031075202f*p_b3;
        const float p_ = 2.2271714f*p_n4;
        const float q = 2.739726f*p_b5;
        const float r = 1.6891892f*p_b6;
        const float t20 = cth*t5;
        const float t21 = cth*t7;
        const float t22 = 141.0f*fabsf(u) + 13.7f;
        const float t23 = cth*cth;
        const float t24 = t22*t23;
        const float t25 = 217.0f*fabsf(v);
        const float t26 = 190.0f*fabsf(w) + 33.0f;
        const float t27 = t12*t25;
        const float t28 = t13*t26;
        const float t29 = t10*t27 + t14*t28 + t1*t24*t3;
        const float t30 = t0*t22;
        const float t31 = t20*t27 + t21*t28 - t2*t30;
        const float t32 = -t30*t4 + t10*t20*t25 + t14*t21*t26;
        const float t33 = t0*t0;
        const float t34 = t5*t5;
        const float t35 = t23*t34;
        const float t36 = t7*t7;
        const float t37 = t23*t36;
        const float t38 = 1.19f*fabsf(p_);
        const float t39 = -t0*t38;
        const float t40 = 1.5f*fabsf(r);
        const float t41 = 0.47f*fabsf(q) + 0.8f;
        const float t42 = t20*t7;
        const float t43 = t41*t42 - t40*t42;
        float res[36];
        res[0] = t24*t1*t1 + t25*t12*t12 + t26*t13*t13;
        res[1] = t29;
        res[2] = t31;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t29;
        res[7] = t24*t3*t3 + t25*t10*t10 + t26*t14*t14;
        res[8] = t32;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t31;
        res[13] = t32;
        res[14] = t22*t33 + t25*t35 + t26*t37;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = t38;
        res[22] = 0.0f;
        res[23] = t39;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t34*t40 + t36*t41;
        res[29] = t43;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t39;
        res[34] = t43;
        res[35] = t33*t38 + t35*t41 + t37*t40;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        bluerov2_heavy_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        bluerov2_heavy_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float res[1];
        const float z = eta[2];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float p_b4 = p_b[3];
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        res[0] = -0.982f*z + 0.025176235f*p_b1*p_b1 + 0.024248302f*p_b2*p_b2 + 0.015537601f*p_b3*p_b3 + 1.369863f*p_b5*p_b5 + 0.8445946f*p_b6*p_b6 + 1.1135857f*p_b4*p_b4 - 1.31588f*cos_phi*cos_theta;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p_b, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t3;
        float t5;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t3, &t5);
        const float psi = eta[5];
        float t2;
        float t1;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t2, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float p_b1 = -p_n3*t0 + cth*p_n1*t1 + cth*p_n2*t2;
        const float t4 = cth*p_n3;
        const float t6 = t1*t5;
        const float t7 = t2*t3;
        const float t8 = t1*t3;
        const float p_b2 = p_n1*(t0*t8 - t2*t5) + p_n2*(t6 + t0*t7) + t3*t4;
        const float p_b3 = p_n1*(t7 + t0*t6) + p_n2*(-t8 + t0*t2*t5) + t4*t5;
        const float t9 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t10 = p_n6*t9;
        const float p_n4 = p[3];
        const float t11 = p_n4*t0*t9;
        const float p_n5 = p[4];
        const float p_b5 = p_n5*t5 + t10*t3 + t11*t3;
        const float p_b6 = t10*t5 + t11*t5 - p_n5*t3;
        float res[1];
        const float z = eta[2];
        res[0] = -0.982f*z + 0.025176235f*p_b1*p_b1 + 0.024248302f*p_b2*p_b2 + 0.015537601f*p_b3*p_b3 + 1.369863f*p_b5*p_b5 + 0.8445946f*p_b6*p_b6 + 1.1135857f*p_n4*p_n4 - 1.31588f*cth*t5;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t7;
        float t10;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t7, &t10);
        const float psi = eta[5];
        float t4;
        float t2;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t4, &t2);
        const float theta = eta[4];
        float t0;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 12u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) && bluerov2_heavy_analysis_f32_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float t3 = cth*t2;
        const float t5 = cth*t4;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t6 = -t1 + p_n1*t3 + p_n2*t5;
        const float t8 = cth*p_n3;
        const float t9 = t7*t8;
        const float t11 = t10*t2;
        const float t12 = t4*t7;
        const float t13 = t11 + t0*t12;
        const float t14 = t10*t4;
        const float t15 = t2*t7;
        const float t16 = -t14 + t0*t15;
        const float t17 = t9 + p_n1*t16 + p_n2*t13;
        const float t18 = t12 + t0*t11;
        const float t19 = t15 - t0*t10*t4;
        const float t20 = -t19;
        const float t21 = p_n1*t18 + p_n2*t20 + t10*t8;
        const float t22 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t23 = p_n6*t22;
        const float t24 = t0*t7;
        const float p_n4 = p[3];
        const float t25 = p_n4*t22;
        const float p_n5 = p[4];
        const float t26 = p_n5*t10 + t23*t7 + t24*t25;
        const float t27 = t0*t10;
        const float t28 = t10*t23 + t25*t27 - p_n5*t7;
        const float u = 0.05035247f*t6;
        const float v = 0.048496604f*t17;
        const float w = 0.031075202f*t21;
        const float p_ = 2.2271714f*p_n4;
        const float q = 2.739726f*t26;
        const float r = 1.6891892f*t28;
        const float x_dot = t16*v + t18*w + t3*u;
        const float y_dot = t13*v + t20*w + t5*u;
        const float t29 = cth*t7;
        const float t30 = cth*t10;
        const float z_dot = t29*v + t30*w - t0*u;
        const float t31 = q*t7;
        const float t32 = t22*t31;
        const float t33 = r*t10;
        const float t34 = t22*t33;
        const float phi_dot = p_ + t0*t32 + t0*t34;
        const float t35 = q*t10;
        const float t36 = r*t7;
        const float theta_dot = t35 - t36;
        const float psi_dot = t32 + t34;
        const float t37 = 141.0f*fabsf(u) + 13.7f;
        const float t38 = cth*cth;
        const float t39 = t37*t38;
        const float t40 = 217.0f*fabsf(v);
        const float t41 = 190.0f*fabsf(w) + 33.0f;
        const float t42 = t0*t37;
        const float t43 = t16*t40;
        const float t44 = t18*t41;
        const float t45 = t29*t43 + t30*t44 - t3*t42;
        const float t46 = t13*t43 + t20*t44 + t2*t39*t4;
        const float t47 = 32.18f*w;
        const float t48 = t16*t47;
        const float t49 = -t16;
        const float t50 = t48 + t17*t18 + t21*t49 - 20.62f*t18*v;
        const float t51 = 20.62f*v;
        const float t52 = -t3*t51 + 19.86f*t16*u;
        const float t53 = 19.86f*u;
        const float t54 = t18*t53;
        const float t55 = -t54 + t3*t47;
        const float t56 = t0*t6;
        const float t57 = cth*t21;
        const float t58 = cth*t17;
        const float t59 = t11*t57 + t15*t58 - t2*t56;
        const float t60 = cth*t6;
        const float t61 = t4*t60;
        const float t62 = t19*t21;
        const float t63 = -t13;
        const float t64 = t17*t63;
        const float t65 = -t42*t5 + t13*t29*t40 + t20*t30*t41;
        const float t66 = t13*t47;
        const float t67 = t66 + t17*t20 + t21*t63 - 20.62f*t20*v;
        const float t68 = -t5*t51 + 19.86f*t13*u;
        const float t69 = t20*t53;
        const float t70 = -t69 + t47*t5;
        const float t71 = t12*t58 + t14*t57 - t4*t56;
        const float t72 = t16*t17 + t18*t21 + t2*t60;
        const float t73 = t0*t0;
        const float t74 = t7*t7;
        const float t75 = t10*t10;
        const float t76 = t0*t51 + t29*t53;
        const float t77 = -t0*t47 - t30*t53;
        const float t78 = t30*t51 - t29*t47;
        const float t79 = t29*t77 + t30*t76 - t0*t78;
        const float t80 = t78 + t21*t29 - t17*t30;
        const float t81 = t60 + t17*t24 + t21*t27;
        const float t82 = 1.19f*fabsf(p_);
        const float t83 = t26*t7;
        const float t84 = t10*t28;
        const float t85 = 0.365f*t31 + 0.592f*t33;
        const float t86 = t85 - t83 - t84;
        const float t87 = t0*t82;
        const float t88 = 0.365f*cth*t35;
        const float t89 = 0.592f*cth*t36;
        const float t90 = t28*t29;
        const float t91 = t26*t30;
        const float t92 = cth*p_n1;
        const float t93 = cth*p_n2;
        const float t94 = 1.0f/t38;
        const float t95 = p_n6*t94;
        const float t96 = p_n4*(t73*t94 + 1.0f);
        const float t97 = 0.449f*p_;
        const float t98 = 1.5f*fabsf(r);
        const float t99 = t10*t97 - t7*t98;
        const float t100 = 0.47f*fabsf(q) + 0.8f;
        const float t101 = t10*t100 + t7*t97;
        const float t102 = cth*p_n4 + t0*t83 + t0*t84;
        const float t103 = -t10*t47 - t51*t7;
        const float t104 = t87 + t89 - t88;
        const float t105 = t29*t97 + t30*t98 + 0.365f*q*t0;
        const float t106 = -t30*t97 - 0.592f*r*t0 + cth*t100*t7;
        float res[12];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = z_dot;
        res[3] = phi_dot;
        res[4] = theta_dot;
        res[5] = psi_dot;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        const float tau3 = tau[2];
        res[6] = phi_dot*t50 + t16*tau2 + t18*tau3 - psi_dot*(t61 - t62 - t64 + t29*t55 + t30*t52 - t0*(-t48 + t18*t51)) - t45*z_dot - t46*y_dot - theta_dot*(-t59 + t10*t55 - t52*t7) - x_dot*(t39*t2*t2 + t40*t16*t16 + t41*t18*t18) + cth*t2*tau1;
        res[7] = phi_dot*t67 + t13*tau2 + t20*tau3 - psi_dot*(-t72 - t0*(-t66 + t20*t51) + cth*t10*t68 + cth*t7*t70) - t46*x_dot - t65*z_dot - theta_dot*(-t71 + t10*t70 - t68*t7) - y_dot*(t39*t4*t4 + t40*t13*t13 + t41*t20*t20) + cth*t4*tau1;
        res[8] = -phi_dot*t80 - psi_dot*t79 - t0*tau1 - t45*x_dot - t65*y_dot - theta_dot*(t81 + t10*t77 - t7*t76) - z_dot*(t37*t73 + t38*t40*t74 + t38*t41*t75) + cth*t10*tau3 + cth*t7*tau2 + 0.982f;
        const float tau4 = tau[3];
        res[9] = tau4 - 1.31588f*t29 + r*t26 + t80*z_dot - phi_dot*t82 - psi_dot*(t89 + t91 - t87 - t88 - t90) - q*t28 - t21*v - t50*x_dot - t67*y_dot - t86*theta_dot - w*(-t9 + p_n1*t49 + p_n2*t63);
        const float tau5 = tau[4];
        const float tau6 = tau[5];
        res[10] = -1.31588f*t27 + phi_dot*t86 + t10*tau5 - psi_dot*(-t102 + t0*t85 + cth*t10*t99 + cth*t101*t7) - q*(t24*t95 + t7*t96) - r*(t10*t96 + t27*t95) - t7*tau6 - theta_dot*(t10*t101 - t7*t99) - u*(-t8 - p_n1*t0*t2 - p_n2*t0*t4) - v*(t12*t93 + t15*t92 - t1*t7) - w*(t11*t92 + t14*t93 - t1*t10) - x_dot*(t59 + t10*t54 + t103*t3 + t16*t53*t7) - y_dot*(t71 + t10*t69 + t103*t5 + t13*t53*t7) - z_dot*(-t81 - t0*t103 + 19.86f*cth*t74*u + 19.86f*cth*t75*u);
        res[11] = -phi_dot*(t90 - t104 - t91) - psi_dot*(t0*t104 + t105*t30 + t106*t29) - t0*tau4 - t79*z_dot - theta_dot*(t102 + t10*t106 - t105*t7) - u*(-p_n1*t5 + cth*p_n2*t2) - v*(p_n1*t63 + p_n2*t16) - w*(p_n1*t19 + p_n2*t18) - x_dot*(t62 + t64 - t61 + t16*t77 + t18*t76 + t3*t78) - y_dot*(t72 + t13*t77 + t20*t76 + t5*t78) + cth*t10*tau6 + cth*t7*tau5;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 12u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) && bluerov2_heavy_analysis_f32_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 12u);
    }
    return BLUEROV2_HEAVY_OK;
}
