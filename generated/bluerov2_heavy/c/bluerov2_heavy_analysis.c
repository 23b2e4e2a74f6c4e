/*
 * bluerov2_heavy_analysis.c: bluerov2_heavy (6 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: bluerov2_heavy_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "bluerov2_heavy_analysis.h"

#include <math.h>
#include <stddef.h>

static void bluerov2_heavy_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void bluerov2_heavy_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int bluerov2_heavy_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of bluerov2_heavy_analysis_sincos_ */
static const double bluerov2_heavy_analysis_sincos_table_[64][2] = {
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
static inline void bluerov2_heavy_analysis_sincos_(double x, double *s, double *c)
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
        const double *t = bluerov2_heavy_analysis_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int bluerov2_heavy_J_inv(const double eta[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t4;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t4);
        const double psi = eta[5];
        double t1;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t1, &t0);
        const double theta = eta[4];
        double t2;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t2, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t3 = -t2;
        const double t6 = t0*t5;
        const double t7 = t0*t4;
        const double t8 = t1*t5;
        const double t9 = cth*t5;
        const double t10 = cth*t4;
        double res[36];
        res[0] = cth*t0;
        res[1] = cth*t1;
        res[2] = t3;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t2*t6 - t1*t4;
        res[7] = t7 + t2*t8;
        res[8] = t9;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t8 + t2*t7;
        res[13] = -t6 + t1*t2*t4;
        res[14] = t10;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = 1.0;
        res[22] = 0.0;
        res[23] = t3;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t4;
        res[29] = t9;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = 0.0;
        res[34] = -t5;
        res[35] = t10;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_potential(const double eta[6], double out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        bluerov2_heavy_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        bluerov2_heavy_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        const double z = eta[2];
        res[0] = -0.982*z - 1.31588*cos_phi*cos_theta;
        if (!bluerov2_heavy_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 1u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_M_eta(const double eta[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t3;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t3, &t7);
        const double psi = eta[5];
        double t4;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t4, &t0);
        const double theta = eta[4];
        double t6;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t6, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t1 = cth*cth;
        const double t2 = 19.86*t1;
        const double t5 = t3*t4;
        const double t8 = t0*t7;
        const double t9 = t6*t8;
        const double t10 = t5 + t9;
        const double t11 = 32.18*t5 + 32.18*t9;
        const double t12 = t4*t7;
        const double t13 = t0*t3;
        const double t14 = t13*t6;
        const double t15 = t14 - t12;
        const double t16 = -20.62*t12 + 20.62*t14;
        const double t17 = t0*t2*t4;
        const double t18 = t5*t6;
        const double t19 = t18 + t8;
        const double t20 = -t13 + t4*t6*t7;
        const double t21 = 19.86*cth*t6;
        const double t22 = -t0*t21;
        const double t23 = cth*t7;
        const double t24 = cth*t3;
        const double t25 = -32.18*t13 + 32.18*t4*t6*t7;
        const double t26 = 20.62*t18 + 20.62*t8;
        const double t27 = -t21*t4;
        const double t28 = 32.18*t23;
        const double t29 = 20.62*t24;
        const double t30 = t6*t6;
        const double t31 = t3*t3;
        const double t32 = t1*t31;
        const double t33 = t7*t7;
        const double t34 = t1*t33;
        const double t35 = -0.449*t6;
        const double t36 = -0.227*t24*t7;
        double res[36];
        res[0] = t10*t11 + t15*t16 + t2*t0*t0;
        res[1] = t17 + t11*t20 + t16*t19;
        res[2] = t22 + t11*t23 + t16*t24;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t17 + t10*t25 + t15*t26;
        res[7] = t19*t26 + t2*t4*t4 + t20*t25;
        res[8] = t27 + t23*t25 + t24*t26;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t22 + t10*t28 + t15*t29;
        res[13] = t27 + t19*t29 + t20*t28;
        res[14] = 19.86*t30 + 20.62*t32 + 32.18*t34;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = 0.449;
        res[22] = 0.0;
        res[23] = t35;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = 0.365*t33 + 0.592*t31;
        res[29] = t36;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t35;
        res[34] = t36;
        res[35] = 0.365*t32 + 0.592*t34 + 0.449*t30;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u) || !bluerov2_heavy_analysis_finite_(eta_dot, 3u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t6;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t6);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double t7 = t1*t6;
        const double t8 = t3*t5;
        const double t9 = t7 + t0*t8;
        const double t10 = t1*t5;
        const double t11 = t0*t10 - t3*t6;
        const double t12 = t8 + t0*t7;
        const double t13 = t10 - t0*t3*t6;
        const double t14 = -t13;
        const double phi_dot = eta_dot[3];
        const double psi_dot = eta_dot[5];
        const double p = phi_dot - psi_dot*t0;
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t6*theta_dot;
        const double r = t15*t6 - t5*theta_dot;
        const double t16 = 12.32*q;
        const double t17 = -t11;
        const double t18 = 11.56*p;
        const double t19 = t16*t2 + t17*t18;
        const double t20 = 0.76*r;
        const double t21 = -t12;
        const double t22 = -t2*t20 + 11.56*p*t21;
        const double t23 = -t16*t21 + 0.76*r*t17;
        const double t24 = cth*t6;
        const double t25 = cth*t5;
        const double t26 = -t9;
        const double t27 = t16*t4 + t18*t26;
        const double t28 = -t20*t4 + 11.56*p*t13;
        const double t29 = -t13*t16 + 0.76*r*t26;
        const double t30 = t16*t24 - t20*t25;
        const double t31 = -t0*t16 - t18*t25;
        const double t32 = -t18*t24 + 0.76*r*t0;
        const double t33 = t6*t6;
        const double t34 = 0.449*q;
        const double t35 = t33*t34 - 0.449*r*t5*t6;
        const double t36 = -t35;
        const double t37 = t5*t5;
        const double t38 = -0.449*r*t37 + t34*t5*t6;
        const double t39 = -t38;
        const double t40 = t35*t5 - t38*t6;
        const double t41 = t0/cth;
        const double t42 = 1.184*t41;
        const double t43 = q*t42*t6*t6*t6 - r*t33*t42*t5;
        const double t44 = 0.227*t41;
        const double t45 = q*t5;
        const double t46 = r*t6;
        const double t47 = 0.957*t41;
        const double t48 = 0.227*p + t44*t45 + t44*t46 + t33*t45*t47 - t37*t46*t47;
        const double t49 = t48*t6;
        const double t50 = -t49 + t43*t5;
        const double t51 = 0.73*t41;
        const double t52 = -r*t51*t5*t5*t5 + q*t37*t51*t6;
        const double t53 = t48*t5 - t52*t6;
        const double t54 = -t24*t35 - t25*t38;
        const double t55 = t0*t35 - t24*t43 - cth*t48*t5;
        const double t56 = t0*t38 - cth*t49 - t25*t52;
        double res[36];
        res[0] = t11*t22 + t12*t19 + t2*t23;
        res[1] = t14*t19 + t22*t9 + t23*t4;
        res[2] = t19*t24 + t22*t25 - t0*t23;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t11*t28 + t12*t27 + t2*t29;
        res[7] = t14*t27 + t28*t9 + t29*t4;
        res[8] = t24*t27 + t25*t28 - t0*t29;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t11*t32 + t12*t31 + t2*t30;
        res[13] = t14*t31 + t30*t4 + t32*t9;
        res[14] = t24*t31 + t25*t32 - t0*t30;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = 0.0;
        res[22] = t39*t6 - t36*t5;
        res[23] = t24*t36 + t25*t39;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = t40;
        res[28] = t53*t6 - t5*t50;
        res[29] = t24*t50 + t25*t53 - t0*t40;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t54;
        res[34] = t56*t6 - t5*t55;
        res[35] = t24*t55 + t25*t56 - t0*t54;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_C_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double z_dot = eta_dot[2];
        const double u = t2*x_dot + t4*y_dot - t0*z_dot;
        const double t6 = cth*z_dot;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double v = t10*y_dot + t12*x_dot + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = -t11 + t0*t3*t7;
        const double w = t13*x_dot + t14*y_dot + t6*t7;
        const double phi_dot = eta_dot[3];
        const double psi_dot = eta_dot[5];
        const double p = phi_dot - psi_dot*t0;
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t7*theta_dot;
        const double r = t15*t7 - t5*theta_dot;
        const double t16 = 19.86*t2;
        const double t17 = -q*t16 + 20.62*p*t12;
        const double t18 = 32.18*t13;
        const double t19 = r*t16 - p*t18;
        const double t20 = q*t18 - 20.62*r*t12;
        const double t21 = cth*t5;
        const double t22 = cth*t7;
        const double t23 = 20.62*v;
        const double t24 = 32.18*w;
        const double t25 = t13*t23 - t12*t24;
        const double t26 = -t2*t23 + 19.86*t12*u;
        const double t27 = 19.86*u;
        const double t28 = t13*t27;
        const double t29 = -t28 + t2*t24;
        const double t30 = 19.86*t4;
        const double t31 = -q*t30 + 20.62*p*t10;
        const double t32 = 32.18*t14;
        const double t33 = q*t32 - 20.62*r*t10;
        const double t34 = r*t30 - p*t32;
        const double t35 = t14*t23 - t10*t24;
        const double t36 = -t23*t4 + 19.86*t10*u;
        const double t37 = t14*t27;
        const double t38 = -t37 + t24*t4;
        const double t39 = 32.18*t22;
        const double t40 = 20.62*t21;
        const double t41 = q*t39 - r*t40;
        const double t42 = 19.86*t0;
        const double t43 = p*t40 + q*t42;
        const double t44 = -p*t39 - r*t42;
        const double t45 = t22*t23 - t21*t24;
        const double t46 = t0*t23 + t21*t27;
        const double t47 = -t0*t24 - t22*t27;
        const double t48 = t21*t47 + t22*t46 - t0*t45;
        const double t49 = 0.365*q;
        const double t50 = t7*t7;
        const double t51 = 0.449*q;
        const double t52 = -t49 - t50*t51 + 0.449*r*t5*t7;
        const double t53 = 0.592*r;
        const double t54 = t5*t5;
        const double t55 = t53 + 0.449*r*t54 - t5*t51*t7;
        const double t56 = -t23*t5 - t24*t7;
        const double t57 = cth*t27;
        const double t58 = t49*t5;
        const double t59 = t53*t7;
        const double t60 = -t58 - t59;
        const double t61 = 1.0/cth;
        const double t62 = t0*t61;
        const double t63 = 0.592*q;
        const double t64 = -t62*t63*t7*t7*t7 + 0.592*r*t0*t5*t50*t61;
        const double t65 = t58*t62;
        const double t66 = 0.365*r*t62*t7;
        const double t67 = t65 + t66 + 0.814*p + t54*t66 - t50*t65;
        const double t68 = t67*t7 - t5*t64;
        const double t69 = -t49*t54*t62*t7 + 0.365*r*t0*t61*t5*t5*t5;
        const double t70 = t5*t62*t63;
        const double t71 = -t70 - 1.041*p - t50*t70 - t59*t62 + 0.592*r*t0*t54*t61*t7;
        const double t72 = t69*t7 - t5*t71;
        const double t73 = t22*t49 - t21*t53;
        const double t74 = t21*t67 + t22*t64 - t0*t52;
        const double t75 = t21*t69 + t22*t71 - t0*t55;
        double res[36];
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
        res[21] = 0.0;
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
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_D_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double z_dot = eta_dot[2];
        const double u = t2*x_dot + t4*y_dot - t0*z_dot;
        const double t6 = cth*z_dot;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double v = t10*y_dot + t12*x_dot + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = -t11 + t0*t3*t7;
        const double w = t13*x_dot + t14*y_dot + t6*t7;
        const double phi_dot = eta_dot[3];
        const double psi_dot = eta_dot[5];
        const double p = phi_dot - psi_dot*t0;
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t7*theta_dot;
        const double r = t15*t7 - t5*theta_dot;
        const double t16 = 141.0*fabs(u) + 13.7;
        const double t17 = cth*cth;
        const double t18 = t16*t17;
        const double t19 = 217.0*fabs(v);
        const double t20 = 190.0*fabs(w) + 33.0;
        const double t21 = t12*t19;
        const double t22 = t13*t20;
        const double t23 = t10*t21 + t14*t22 + t1*t18*t3;
        const double t24 = t0*t16;
        const double t25 = cth*t5;
        const double t26 = cth*t7;
        const double t27 = t21*t25 + t22*t26 - t2*t24;
        const double t28 = -t24*t4 + t10*t19*t25 + t14*t20*t26;
        const double t29 = t0*t0;
        const double t30 = t5*t5;
        const double t31 = t17*t30;
        const double t32 = t7*t7;
        const double t33 = t17*t32;
        const double t34 = 1.19*fabs(p);
        const double t35 = -t0*t34;
        const double t36 = 1.5*fabs(r);
        const double t37 = 0.47*fabs(q) + 0.8;
        const double t38 = t26*t5;
        const double t39 = t37*t38 - t36*t38;
        double res[36];
        res[0] = t18*t1*t1 + t19*t12*t12 + t20*t13*t13;
        res[1] = t23;
        res[2] = t27;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t23;
        res[7] = t18*t3*t3 + t19*t10*t10 + t20*t14*t14;
        res[8] = t28;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t27;
        res[13] = t28;
        res[14] = t16*t29 + t19*t31 + t20*t33;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = t34;
        res[22] = 0.0;
        res[23] = t35;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t30*t36 + t32*t37;
        res[29] = t39;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t35;
        res[34] = t39;
        res[35] = t29*t34 + t31*t37 + t33*t36;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_g_eta(const double eta[6], double out[6])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t2;
        double t5;
        bluerov2_heavy_analysis_sincos_(phi, &t2, &t5);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 6u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t4 = t2*t3;
        const double t6 = t1*t5;
        const double t7 = 0.982*cth*t5;
        const double t8 = t1*t2;
        const double t9 = cth*t2;
        const double t10 = 0.982*t9;
        const double t11 = 0.982*cth*cth;
        double res[6];
        res[0] = -t10*(t0*t8 - t3*t5) - t7*(t4 + t0*t6) + 0.982*cth*t0*t1;
        res[1] = -t10*(t6 + t0*t4) - t7*(-t8 + t0*t3*t5) + 0.982*cth*t0*t3;
        res[2] = -0.982*t0*t0 - t11*t2*t2 - t11*t5*t5;
        res[3] = 1.31588*t9;
        res[4] = 1.31588*t0*t5;
        res[5] = 0.0;
        if (!bluerov2_heavy_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 6u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 6u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double z_dot = eta_dot[2];
        const double u = t2*x_dot + t4*y_dot - t0*z_dot;
        const double t6 = cth*z_dot;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double v = t10*y_dot + t12*x_dot + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = t11 - t0*t3*t7;
        const double w = t13*x_dot + t6*t7 - t14*y_dot;
        const double phi_dot = eta_dot[3];
        const double psi_dot = eta_dot[5];
        const double p = phi_dot - psi_dot*t0;
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t7*theta_dot;
        const double r = t15*t7 - t5*theta_dot;
        const double t16 = -t12;
        const double t17 = 5.78*w;
        const double t18 = -t13;
        const double t19 = 5.78*v;
        const double t20 = t16*t17 + t18*t19;
        const double t21 = 0.76*v;
        const double t22 = 12.32*w;
        const double t23 = -t21*t5 - t22*t7;
        const double t24 = 0.5*t2;
        const double t25 = t5*u;
        const double t26 = 0.38*t25;
        const double t27 = t7*u;
        const double t28 = 6.16*t27;
        const double t29 = t16*t26 + t18*t28 + t23*t24;
        const double t30 = cth*t7;
        const double t31 = cth*t5;
        const double t32 = t21*t30 - t22*t31;
        const double t33 = 11.56*t0;
        const double t34 = -0.5*t33*w + 0.38*cth*t27;
        const double t35 = -6.16*cth*t25 - 0.5*t33*v;
        const double t36 = t16*t34 + t18*t35 - t24*t32;
        const double t37 = -t10;
        const double t38 = t14*t19 + t17*t37;
        const double t39 = 0.5*t4;
        const double t40 = t14*t28 + t23*t39 + t26*t37;
        const double t41 = t14*t35 + t34*t37 - t32*t39;
        const double t42 = t17*t31 + t19*t30;
        const double t43 = t5*t5;
        const double t44 = cth*u;
        const double t45 = t7*t7;
        const double t46 = 0.5*t0;
        const double t47 = t23*t46 + 0.38*t43*t44 + 6.16*t44*t45;
        const double t48 = t30*t35 + t31*t34 - 0.5*t0*t32;
        const double t49 = q*t5;
        const double t50 = r*t7;
        const double t51 = 0.111*t50 + 0.338*t49;
        const double t52 = 0.1135*q*t30 + 0.1135*r*t31;
        const double t53 = 0.449*p;
        const double t54 = t0/cth;
        const double t55 = 0.957*t54;
        const double t56 = 0.5*t30*(t53*t7 + t49*t55*t7 + 1.184*r*t45*t54) + 0.5*t31*(t5*t53 + t5*t50*t55 + 0.73*q*t43*t54) - t46*(0.449*t49 + 0.449*t50);
        double res[36];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = t20;
        res[4] = -t29;
        res[5] = t36;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 0.0;
        res[9] = t38;
        res[10] = -t40;
        res[11] = t41;
        res[12] = 0.0;
        res[13] = 0.0;
        res[14] = 0.0;
        res[15] = -t42;
        res[16] = t47;
        res[17] = -t48;
        res[18] = -t20;
        res[19] = -t38;
        res[20] = t42;
        res[21] = 0.0;
        res[22] = -t51;
        res[23] = t52;
        res[24] = t29;
        res[25] = t40;
        res[26] = -t47;
        res[27] = t51;
        res[28] = 0.0;
        res[29] = t56;
        res[30] = -t36;
        res[31] = -t41;
        res[32] = t48;
        res[33] = -t52;
        res[34] = -t56;
        res[35] = 0.0;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_S_L_alt(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double z_dot = eta_dot[2];
        const double u = t2*x_dot + t4*y_dot - t0*z_dot;
        const double t6 = cth*z_dot;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t0*t9;
        const double t11 = t10 + t8;
        const double t12 = t3*t7;
        const double t13 = t1*t5;
        const double t14 = t0*t13;
        const double t15 = t14 - t12;
        const double v = t11*y_dot + t15*x_dot + t5*t6;
        const double t16 = t0*t8;
        const double t17 = t16 + t9;
        const double t18 = -t13 + t0*t3*t7;
        const double w = t17*x_dot + t18*y_dot + t6*t7;
        const double phi_dot = eta_dot[3];
        const double psi_dot = eta_dot[5];
        const double p = phi_dot - psi_dot*t0;
        const double t19 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t19*t5 + t7*theta_dot;
        const double r = t19*t7 - t5*theta_dot;
        const double t20 = r*t15 - q*t17;
        const double t21 = 9.93*t4;
        const double t22 = r*t11 - q*t18;
        const double t23 = 32.18*t16 + 32.18*t9;
        const double t24 = q*t4 - p*t11;
        const double t25 = p*t17 - r*t2;
        const double t26 = 10.31*t10 + 10.31*t8;
        const double t27 = q*t2 - p*t15;
        const double t28 = -16.09*t13 + 16.09*t0*t3*t7;
        const double t29 = -20.62*t12 + 20.62*t14;
        const double t30 = p*t18 - r*t4;
        const double t31 = t20*t21 + t25*t26 + t27*t28 - 0.5*t23*t24 - 0.5*t29*t30 - 9.93*cth*t1*t22;
        const double t32 = q*t7;
        const double t33 = cth*t32;
        const double t34 = -t33 + cth*r*t5;
        const double t35 = r*t0;
        const double t36 = cth*p;
        const double t37 = t36*t7;
        const double t38 = t35 + t37;
        const double t39 = cth*t5;
        const double t40 = 10.31*t39;
        const double t41 = cth*t7;
        const double t42 = 16.09*t41;
        const double t43 = q*t0;
        const double t44 = t36*t5;
        const double t45 = -t43 - t44;
        const double t46 = 9.93*t0;
        const double t47 = t20*t46 + 0.5*t23*t45 + 0.5*t29*t38 - t25*t40 - t27*t42 + 9.93*t2*t34;
        const double t48 = 20.62*v;
        const double t49 = 32.18*w;
        const double t50 = t17*t48 - t15*t49;
        const double t51 = -t2*t48 + 19.86*t15*u;
        const double t52 = 19.86*u;
        const double t53 = t17*t52;
        const double t54 = -t53 + t2*t49;
        const double t55 = t21*t34 + t22*t46 + t26*t38 + t28*t45 - t24*t42 - t30*t40;
        const double t56 = t18*t48 - t11*t49;
        const double t57 = -t4*t48 + 19.86*t11*u;
        const double t58 = t18*t52;
        const double t59 = -t58 + t4*t49;
        const double t60 = t41*t48 - t39*t49;
        const double t61 = t0*t48 + t39*t52;
        const double t62 = -t0*t49 - t41*t52;
        const double t63 = t39*t62 + t41*t61 - t0*t60;
        const double t64 = q*t5;
        const double t65 = r*t7;
        const double t66 = 0.365*t64 + 0.592*t65;
        const double t67 = t7*t7;
        const double t68 = cth*t67;
        const double t69 = r*t5;
        const double t70 = t32 - t69;
        const double t71 = 0.2245*t70;
        const double t72 = t5*t5;
        const double t73 = cth*t72;
        const double t74 = 0.365*t33 - 0.592*cth*t69;
        const double t75 = t74 + t68*t71 + t71*t73;
        const double t76 = -t48*t5 - t49*t7;
        const double t77 = -t66;
        const double t78 = t0*t70;
        const double t79 = t0/cth;
        const double t80 = t7*t70*t79;
        const double t81 = t5*t80;
        const double t82 = p + t79*(t64 + t65);
        const double t83 = t82 - t81;
        const double t84 = -t81 - t82;
        const double t85 = -0.1825*t7*(t41*t83 - t78*t5*t5*t5) + 0.296*t41*(t7*t84 + t5*t67*t70*t79) + 0.296*t5*(t39*t84 - t78*t7*t7*t7) + 0.1825*t39*(-t5*t83 - t72*t80);
        const double t86 = -0.449*t37 - 0.592*t35;
        const double t87 = 0.365*t43 + 0.449*t44;
        double res[36];
        res[0] = 0.0;
        res[1] = -t31;
        res[2] = t47;
        res[3] = t50;
        res[4] = t54*t7 - t5*t51;
        res[5] = t39*t54 + t41*t51 - t0*t50;
        res[6] = t31;
        res[7] = 0.0;
        res[8] = t55;
        res[9] = t56;
        res[10] = t59*t7 - t5*t57;
        res[11] = t39*t59 + t41*t57 - t0*t56;
        res[12] = -t47;
        res[13] = -t55;
        res[14] = 0.0;
        res[15] = t60;
        res[16] = t62*t7 - t5*t61;
        res[17] = t63;
        res[18] = -t50;
        res[19] = -t56;
        res[20] = -t60;
        res[21] = 0.0;
        res[22] = t66;
        res[23] = -t75;
        res[24] = t2*t76 + t53*t7 + t15*t5*t52;
        res[25] = t4*t76 + t58*t7 + t11*t5*t52;
        res[26] = t52*t68 + t52*t73 - t0*t76;
        res[27] = t77;
        res[28] = 0.0;
        res[29] = -t85 - t0*t77 + 0.449*cth*p*t67 + 0.449*cth*p*t72;
        res[30] = t15*t62 + t17*t61 + t2*t60;
        res[31] = t11*t62 + t18*t61 + t4*t60;
        res[32] = t63;
        res[33] = t75;
        res[34] = t85 + t7*t86 - t5*t87;
        res[35] = t39*t86 + t41*t87 - t0*t74;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(eta_dot, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_L(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t6;
        double t8;
        bluerov2_heavy_analysis_sincos_(phi, &t6, &t8);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double t5 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const double t7 = cth*p_n3;
        const double t9 = t1*t8;
        const double t10 = t3*t6;
        const double t11 = t9 + t0*t10;
        const double t12 = t3*t8;
        const double t13 = t1*t6;
        const double t14 = -t12 + t0*t13;
        const double t15 = p_n1*t14 + p_n2*t11 + t6*t7;
        const double t16 = t10 + t0*t9;
        const double t17 = t13 - t0*t3*t8;
        const double t18 = -t17;
        const double t19 = p_n1*t16 + p_n2*t18 + t7*t8;
        const double t20 = 1.0/cth;
        const double p_n6 = p[5];
        const double t21 = p_n6*t20;
        const double t22 = t0*t6;
        const double p_n4 = p[3];
        const double t23 = p_n4*t20;
        const double p_n5 = p[4];
        const double t24 = p_n5*t8 + t21*t6 + t22*t23;
        const double t25 = t0*t8;
        const double t26 = t21*t8 + t23*t25 - p_n5*t6;
        const double u = 0.050352467270896276*t5;
        const double v = 0.04849660523763336*t15;
        const double w = 0.031075201988812928*t19;
        const double p_ = 2.2271714922048997*p_n4;
        const double q = 2.73972602739726*t24;
        const double r = 1.6891891891891893*t26;
        const double t27 = cth*t6;
        const double t28 = cth*t8;
        const double t29 = q*t6;
        const double t30 = r*t8;
        const double t31 = q*t8;
        const double t32 = r*t6;
        const double t33 = 141.0*fabs(u) + 13.7;
        const double t34 = cth*cth;
        const double t35 = t33*t34;
        const double t36 = 217.0*fabs(v);
        const double t37 = 190.0*fabs(w) + 33.0;
        const double t38 = t14*t36;
        const double t39 = t16*t37;
        const double t40 = t11*t38 + t18*t39 + t1*t3*t35;
        const double t41 = t0*t33;
        const double t42 = t27*t38 + t28*t39 - t2*t41;
        const double t43 = 32.18*w;
        const double t44 = t14*t43;
        const double t45 = t44 + t15*t16 - t14*t19 - 20.62*t16*v;
        const double t46 = 20.62*v;
        const double t47 = -t2*t46 + 19.86*t14*u;
        const double t48 = 19.86*u;
        const double t49 = t16*t48;
        const double t50 = -t49 + t2*t43;
        const double t51 = t0*t5;
        const double t52 = cth*t19;
        const double t53 = cth*t15;
        const double t54 = t13*t53 + t52*t9 - t1*t51;
        const double t55 = cth*t5;
        const double t56 = t3*t55;
        const double t57 = t17*t19;
        const double t58 = -t11;
        const double t59 = t15*t58;
        const double t60 = -t4*t41 + t11*t27*t36 + t18*t28*t37;
        const double t61 = t11*t43;
        const double t62 = t61 + t15*t18 + t19*t58 - 20.62*t18*v;
        const double t63 = -t4*t46 + 19.86*t11*u;
        const double t64 = t18*t48;
        const double t65 = -t64 + t4*t43;
        const double t66 = t10*t53 + t12*t52 - t3*t51;
        const double t67 = t1*t55 + t14*t15 + t16*t19;
        const double t68 = t6*t6;
        const double t69 = t8*t8;
        const double t70 = t28*t46 - t27*t43;
        const double t71 = t70 + t19*t27 - t15*t28;
        const double t72 = -t0*t43 - t28*t48;
        const double t73 = t0*t46 + t27*t48;
        const double t74 = t55 + t15*t22 + t19*t25;
        const double t75 = t27*t72 + t28*t73 - t0*t70;
        const double t76 = 1.19*fabs(p_);
        const double t77 = t24*t6;
        const double t78 = t26*t8;
        const double t79 = 0.365*t29 + 0.592*t30;
        const double t80 = t79 - t77 - t78;
        const double t81 = t0*t76;
        const double t82 = 0.365*cth*t31;
        const double t83 = 0.592*cth*t32;
        const double t84 = t26*t27;
        const double t85 = t24*t28;
        const double t86 = -t43*t8 - t46*t6;
        const double t87 = 0.449*p_;
        const double t88 = 1.5*fabs(r);
        const double t89 = t8*t87 - t6*t88;
        const double t90 = 0.47*fabs(q) + 0.8;
        const double t91 = t6*t87 + t8*t90;
        const double t92 = cth*p_n4 + t0*t77 + t0*t78;
        const double t93 = t81 + t83 - t82;
        const double t94 = -t28*t87 - 0.592*r*t0 + cth*t6*t90;
        const double t95 = t27*t87 + t28*t88 + 0.365*q*t0;
        double res[36];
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
        res[26] = -t74 - t0*t86 + 19.86*cth*t68*u + 19.86*cth*t69*u;
        res[27] = -t80;
        res[28] = t8*t91 - t6*t89;
        res[29] = -t92 + t0*t79 + cth*t6*t91 + cth*t8*t89;
        res[30] = t57 + t59 - t56 + t14*t72 + t16*t73 + t2*t70;
        res[31] = t67 + t11*t72 + t18*t73 + t4*t70;
        res[32] = t75;
        res[33] = t84 - t85 - t93;
        res[34] = t92 + t8*t94 - t6*t95;
        res[35] = t0*t93 + t27*t94 + t28*t95;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_E(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const double t6 = cth*p_n3;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = -t11 + t0*t3*t7;
        const double p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const double t15 = 1.0/cth;
        const double p_n6 = p[5];
        const double t16 = p_n6*t15;
        const double t17 = t15*t5;
        const double p_n4 = p[3];
        const double t18 = p_n4*t0;
        const double p_n5 = p[4];
        const double p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const double t19 = t15*t7;
        const double p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const double p_ = 2.2271714922048997*p_n4;
        const double q = 2.73972602739726*p_b5;
        const double r = 1.6891891891891893*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = q*t17;
        const double t23 = t0*t22;
        const double t24 = r*t19;
        const double t25 = t0*t24;
        const double t26 = q*t7;
        const double t27 = r*t5;
        const double t28 = 32.18*q;
        const double t29 = -t2*t28 + 32.18*p_*t12;
        const double t30 = 20.62*r;
        const double t31 = 20.62*p_;
        const double t32 = t2*t30 - t13*t31;
        const double t33 = 19.86*q;
        const double t34 = 19.86*r;
        const double t35 = t13*t33 - t12*t34;
        const double t36 = p_b2*t13 - p_b3*t12;
        const double t37 = p_b1*t12 - p_b2*t2;
        const double t38 = p_b1*t13;
        const double t39 = -t38 + p_b3*t2;
        const double t40 = -t28*t4 + 32.18*p_*t10;
        const double t41 = t14*t33 - t10*t34;
        const double t42 = t30*t4 - t14*t31;
        const double t43 = p_b2*t14 - p_b3*t10;
        const double t44 = p_b1*t10 - p_b2*t4;
        const double t45 = p_b1*t14;
        const double t46 = -t45 + p_b3*t4;
        const double t47 = 19.86*cth;
        const double t48 = t26*t47 - t27*t47;
        const double t49 = t0*t28 + 32.18*p_*t20;
        const double t50 = -t0*t30 - t21*t31;
        const double t51 = p_b2*t21 - p_b3*t20;
        const double t52 = p_b1*t20 + p_b2*t0;
        const double t53 = -p_b1*t21 - p_b3*t0;
        const double t54 = t20*t53 + t21*t52 - t0*t51;
        const double t55 = -p_b2*t5 - p_b3*t7;
        const double t56 = t5*t5;
        const double t57 = cth*p_b1;
        const double t58 = t7*t7;
        const double t59 = p_b5 - 0.449*t27*t7 + 0.449*q*t58;
        const double t60 = -p_b6 - 0.449*r*t56 + 0.449*q*t5*t7;
        const double t61 = t60*t7 - t5*t59;
        const double t62 = t0*t15;
        const double t63 = 0.592*t62;
        const double t64 = q*t63*t7*t7*t7 - t27*t58*t63;
        const double t65 = 0.592*t23;
        const double t66 = 0.592*t25;
        const double t67 = p_n4 + t65 + t66 + 0.592*p_ + t58*t65 - t56*t66;
        const double t68 = t67*t7 - t5*t64;
        const double t69 = 0.365*t62;
        const double t70 = t26*t56*t69 - r*t69*t5*t5*t5;
        const double t71 = 0.365*t25;
        const double t72 = -p_n4 - t71 - 0.365*p_ - 0.365*t23 - t56*t71 + 0.365*q*t0*t15*t5*t58;
        const double t73 = t7*t70 - t5*t72;
        const double t74 = t20*t60 + t21*t59;
        const double t75 = p_b5*t0 + t20*t67 + t21*t64;
        const double t76 = t20*t70 + t21*t72 - p_b6*t0;
        double res[36];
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
        res[21] = 0.0;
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
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_S_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const double t6 = cth*p_n3;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = -t11 + t0*t3*t7;
        const double p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const double t15 = 1.0/cth;
        const double p_n6 = p[5];
        const double t16 = p_n6*t15;
        const double t17 = t15*t5;
        const double p_n4 = p[3];
        const double t18 = p_n4*t0;
        const double p_n5 = p[4];
        const double p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const double t19 = t15*t7;
        const double p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const double p_ = 2.2271714922048997*p_n4;
        const double q = 2.73972602739726*p_b5;
        const double r = 1.6891891891891893*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = q*t17;
        const double t23 = t0*t22;
        const double t24 = r*t19;
        const double t25 = t0*t24;
        const double t26 = q*t7;
        const double t27 = r*t5;
        const double t28 = 26.02*q;
        const double t29 = -t2*t28 + 26.4*p_*t12;
        const double t30 = 20.24*r;
        const double t31 = 26.4*p_;
        const double t32 = t2*t30 - t13*t31;
        const double t33 = t13*t28 - t12*t30;
        const double t34 = p_b2*t13 - p_b3*t12;
        const double t35 = p_b1*t12 - p_b2*t2;
        const double t36 = p_b1*t13;
        const double t37 = -t36 + p_b3*t2;
        const double t38 = -t28*t4 + 26.4*p_*t10;
        const double t39 = t14*t28 - t10*t30;
        const double t40 = t30*t4 - t14*t31;
        const double t41 = p_b2*t14 - p_b3*t10;
        const double t42 = p_b1*t10 - p_b2*t4;
        const double t43 = p_b1*t14;
        const double t44 = -t43 + p_b3*t4;
        const double t45 = -20.24*cth*t27 + 26.02*cth*t26;
        const double t46 = t0*t28 + t20*t31;
        const double t47 = -t0*t30 - t21*t31;
        const double t48 = p_b2*t21 - p_b3*t20;
        const double t49 = p_b1*t20 + p_b2*t0;
        const double t50 = -p_b1*t21 - p_b3*t0;
        const double t51 = t20*t50 + t21*t49 - t0*t48;
        const double t52 = t5*t5;
        const double t53 = p_b6 - 0.2245*t26*t5 + 0.2245*r*t52;
        const double t54 = t7*t7;
        const double t55 = p_b5 + 0.2245*q*t54 - 0.2245*r*t5*t7;
        const double t56 = -t55;
        const double t57 = -p_b2*t5 - p_b3*t7;
        const double t58 = cth*p_b1;
        const double t59 = -t53;
        const double t60 = t59*t7 - t5*t55;
        const double t61 = p_n4 + 0.4785*p_ + 0.4785*t23 + 0.4785*t25 - 0.1135*t25*t52 + 0.1135*t23*t54;
        const double t62 = t5*t7;
        const double t63 = -t61;
        const double t64 = t20*t59 + t21*t55;
        const double t65 = t21*t63 - t0*t53;
        const double t66 = t20*t61 - t0*t56;
        double res[36];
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
        res[21] = 0.0;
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
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_D_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        bluerov2_heavy_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double t2 = cth*t1;
        const double t4 = cth*t3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double p_b1 = p_n1*t2 + p_n2*t4 - p_n3*t0;
        const double t6 = cth*p_n3;
        const double t8 = t1*t7;
        const double t9 = t3*t5;
        const double t10 = t8 + t0*t9;
        const double t11 = t1*t5;
        const double t12 = t0*t11 - t3*t7;
        const double p_b2 = p_n1*t12 + p_n2*t10 + t5*t6;
        const double t13 = t9 + t0*t8;
        const double t14 = -t11 + t0*t3*t7;
        const double p_b3 = p_n1*t13 + p_n2*t14 + t6*t7;
        const double t15 = 1.0/cth;
        const double p_n6 = p[5];
        const double t16 = p_n6*t15;
        const double t17 = t15*t5;
        const double p_n4 = p[3];
        const double t18 = p_n4*t0;
        const double p_n5 = p[4];
        const double p_b5 = p_n5*t7 + t16*t5 + t17*t18;
        const double t19 = t15*t7;
        const double p_b6 = t16*t7 + t18*t19 - p_n5*t5;
        const double u = 0.050352467270896276*p_b1;
        const double v = 0.04849660523763336*p_b2;
        const double w = 0.031075201988812928*p_b3;
        const double p_ = 2.2271714922048997*p_n4;
        const double q = 2.73972602739726*p_b5;
        const double r = 1.6891891891891893*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = 141.0*fabs(u) + 13.7;
        const double t23 = cth*cth;
        const double t24 = t22*t23;
        const double t25 = 217.0*fabs(v);
        const double t26 = 190.0*fabs(w) + 33.0;
        const double t27 = t12*t25;
        const double t28 = t13*t26;
        const double t29 = t10*t27 + t14*t28 + t1*t24*t3;
        const double t30 = t0*t22;
        const double t31 = t20*t27 + t21*t28 - t2*t30;
        const double t32 = -t30*t4 + t10*t20*t25 + t14*t21*t26;
        const double t33 = t0*t0;
        const double t34 = t5*t5;
        const double t35 = t23*t34;
        const double t36 = t7*t7;
        const double t37 = t23*t36;
        const double t38 = 1.19*fabs(p_);
        const double t39 = -t0*t38;
        const double t40 = 1.5*fabs(r);
        const double t41 = 0.47*fabs(q) + 0.8;
        const double t42 = t20*t7;
        const double t43 = t41*t42 - t40*t42;
        double res[36];
        res[0] = t24*t1*t1 + t25*t12*t12 + t26*t13*t13;
        res[1] = t29;
        res[2] = t31;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t29;
        res[7] = t24*t3*t3 + t25*t10*t10 + t26*t14*t14;
        res[8] = t32;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t31;
        res[13] = t32;
        res[14] = t22*t33 + t25*t35 + t26*t37;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = t38;
        res[22] = 0.0;
        res[23] = t39;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t34*t40 + t36*t41;
        res[29] = t43;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t39;
        res[34] = t43;
        res[35] = t33*t38 + t35*t41 + t37*t40;
        if (!bluerov2_heavy_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 36u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_H_body(const double eta[6], const double p_b[6], double out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        bluerov2_heavy_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        bluerov2_heavy_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        const double z = eta[2];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        const double p_b4 = p_b[3];
        const double p_b5 = p_b[4];
        const double p_b6 = p_b[5];
        res[0] = -0.982*z + 0.025176233635448138*p_b1*p_b1 + 0.02424830261881668*p_b2*p_b2 + 0.015537600994406464*p_b3*p_b3 + 1.36986301369863*p_b5*p_b5 + 0.8445945945945946*p_b6*p_b6 + 1.1135857461024499*p_b4*p_b4 - 1.31588*cos_phi*cos_theta;
        if (!bluerov2_heavy_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 1u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p_b, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_H_inertial(const double eta[6], const double p[6], double out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t3;
        double t5;
        bluerov2_heavy_analysis_sincos_(phi, &t3, &t5);
        const double psi = eta[5];
        double t2;
        double t1;
        bluerov2_heavy_analysis_sincos_(psi, &t2, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 1u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double p_b1 = -p_n3*t0 + cth*p_n1*t1 + cth*p_n2*t2;
        const double t4 = cth*p_n3;
        const double t6 = t1*t5;
        const double t7 = t2*t3;
        const double t8 = t1*t3;
        const double p_b2 = p_n1*(t0*t8 - t2*t5) + p_n2*(t6 + t0*t7) + t3*t4;
        const double p_b3 = p_n1*(t7 + t0*t6) + p_n2*(-t8 + t0*t2*t5) + t4*t5;
        const double t9 = 1.0/cth;
        const double p_n6 = p[5];
        const double t10 = p_n6*t9;
        const double p_n4 = p[3];
        const double t11 = p_n4*t0*t9;
        const double p_n5 = p[4];
        const double p_b5 = p_n5*t5 + t10*t3 + t11*t3;
        const double p_b6 = t10*t5 + t11*t5 - p_n5*t3;
        double res[1];
        const double z = eta[2];
        res[0] = -0.982*z + 0.025176233635448138*p_b1*p_b1 + 0.02424830261881668*p_b2*p_b2 + 0.015537600994406464*p_b3*p_b3 + 1.36986301369863*p_b5*p_b5 + 0.8445945945945946*p_b6*p_b6 + 1.1135857461024499*p_n4*p_n4 - 1.31588*cth*t5;
        if (!bluerov2_heavy_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 1u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 1u);
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        bluerov2_heavy_analysis_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!bluerov2_heavy_analysis_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t7;
        double t10;
        bluerov2_heavy_analysis_sincos_(phi, &t7, &t10);
        const double psi = eta[5];
        double t4;
        double t2;
        bluerov2_heavy_analysis_sincos_(psi, &t4, &t2);
        const double theta = eta[4];
        double t0;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 12u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) && bluerov2_heavy_analysis_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        const double p_n3 = p[2];
        const double t1 = p_n3*t0;
        const double t3 = cth*t2;
        const double t5 = cth*t4;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t6 = -t1 + p_n1*t3 + p_n2*t5;
        const double t8 = cth*p_n3;
        const double t9 = t7*t8;
        const double t11 = t10*t2;
        const double t12 = t4*t7;
        const double t13 = t11 + t0*t12;
        const double t14 = t10*t4;
        const double t15 = t2*t7;
        const double t16 = -t14 + t0*t15;
        const double t17 = t9 + p_n1*t16 + p_n2*t13;
        const double t18 = t12 + t0*t11;
        const double t19 = t15 - t0*t10*t4;
        const double t20 = -t19;
        const double t21 = p_n1*t18 + p_n2*t20 + t10*t8;
        const double t22 = 1.0/cth;
        const double p_n6 = p[5];
        const double t23 = p_n6*t22;
        const double t24 = t0*t7;
        const double p_n4 = p[3];
        const double t25 = p_n4*t22;
        const double p_n5 = p[4];
        const double t26 = p_n5*t10 + t23*t7 + t24*t25;
        const double t27 = t0*t10;
        const double t28 = t10*t23 + t25*t27 - p_n5*t7;
        const double u = 0.050352467270896276*t6;
        const double v = 0.04849660523763336*t17;
        const double w = 0.031075201988812928*t21;
        const double p_ = 2.2271714922048997*p_n4;
        const double q = 2.73972602739726*t26;
        const double r = 1.6891891891891893*t28;
        const double x_dot = t16*v + t18*w + t3*u;
        const double y_dot = t13*v + t20*w + t5*u;
        const double t29 = cth*t7;
        const double t30 = cth*t10;
        const double z_dot = t29*v + t30*w - t0*u;
        const double t31 = q*t7;
        const double t32 = t22*t31;
        const double t33 = r*t10;
        const double t34 = t22*t33;
        const double phi_dot = p_ + t0*t32 + t0*t34;
        const double t35 = q*t10;
        const double t36 = r*t7;
        const double theta_dot = t35 - t36;
        const double psi_dot = t32 + t34;
        const double t37 = 141.0*fabs(u) + 13.7;
        const double t38 = cth*cth;
        const double t39 = t37*t38;
        const double t40 = 217.0*fabs(v);
        const double t41 = 190.0*fabs(w) + 33.0;
        const double t42 = t0*t37;
        const double t43 = t16*t40;
        const double t44 = t18*t41;
        const double t45 = t29*t43 + t30*t44 - t3*t42;
        const double t46 = t13*t43 + t20*t44 + t2*t39*t4;
        const double t47 = 32.18*w;
        const double t48 = t16*t47;
        const double t49 = -t16;
        const double t50 = t48 + t17*t18 + t21*t49 - 20.62*t18*v;
        const double t51 = 20.62*v;
        const double t52 = -t3*t51 + 19.86*t16*u;
        const double t53 = 19.86*u;
        const double t54 = t18*t53;
        const double t55 = -t54 + t3*t47;
        const double t56 = t0*t6;
        const double t57 = cth*t21;
        const double t58 = cth*t17;
        const double t59 = t11*t57 + t15*t58 - t2*t56;
        const double t60 = cth*t6;
        const double t61 = t4*t60;
        const double t62 = t19*t21;
        const double t63 = -t13;
        const double t64 = t17*t63;
        const double t65 = -t42*t5 + t13*t29*t40 + t20*t30*t41;
        const double t66 = t13*t47;
        const double t67 = t66 + t17*t20 + t21*t63 - 20.62*t20*v;
        const double t68 = -t5*t51 + 19.86*t13*u;
        const double t69 = t20*t53;
        const double t70 = -t69 + t47*t5;
        const double t71 = t12*t58 + t14*t57 - t4*t56;
        const double t72 = t16*t17 + t18*t21 + t2*t60;
        const double t73 = t0*t0;
        const double t74 = t7*t7;
        const double t75 = t10*t10;
        const double t76 = t0*t51 + t29*t53;
        const double t77 = -t0*t47 - t30*t53;
        const double t78 = t30*t51 - t29*t47;
        const double t79 = t29*t77 + t30*t76 - t0*t78;
        const double t80 = t78 + t21*t29 - t17*t30;
        const double t81 = t60 + t17*t24 + t21*t27;
        const double t82 = 1.19*fabs(p_);
        const double t83 = t26*t7;
        const double t84 = t10*t28;
        const double t85 = 0.365*t31 + 0.592*t33;
        const double t86 = t85 - t83 - t84;
        const double t87 = t0*t82;
        const double t88 = 0.365*cth*t35;
        const double t89 = 0.592*cth*t36;
        const double t90 = t28*t29;
        const double t91 = t26*t30;
        const double t92 = cth*p_n1;
        const double t93 = cth*p_n2;
        const double t94 = 1.0/t38;
        const double t95 = p_n6*t94;
        const double t96 = p_n4*(t73*t94 + 1.0);
        const double t97 = 0.449*p_;
        const double t98 = 1.5*fabs(r);
        const double t99 = t10*t97 - t7*t98;
        const double t100 = 0.47*fabs(q) + 0.8;
        const double t101 = t10*t100 + t7*t97;
        const double t102 = cth*p_n4 + t0*t83 + t0*t84;
        const double t103 = -t10*t47 - t51*t7;
        const double t104 = t87 + t89 - t88;
        const double t105 = t29*t97 + t30*t98 + 0.365*q*t0;
        const double t106 = -t30*t97 - 0.592*r*t0 + cth*t100*t7;
        double res[12];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = z_dot;
        res[3] = phi_dot;
        res[4] = theta_dot;
        res[5] = psi_dot;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        const double tau3 = tau[2];
        res[6] = phi_dot*t50 + t16*tau2 + t18*tau3 - psi_dot*(t61 - t62 - t64 + t29*t55 + t30*t52 - t0*(-t48 + t18*t51)) - t45*z_dot - t46*y_dot - theta_dot*(-t59 + t10*t55 - t52*t7) - x_dot*(t39*t2*t2 + t40*t16*t16 + t41*t18*t18) + cth*t2*tau1;
        res[7] = phi_dot*t67 + t13*tau2 + t20*tau3 - psi_dot*(-t72 - t0*(-t66 + t20*t51) + cth*t10*t68 + cth*t7*t70) - t46*x_dot - t65*z_dot - theta_dot*(-t71 + t10*t70 - t68*t7) - y_dot*(t39*t4*t4 + t40*t13*t13 + t41*t20*t20) + cth*t4*tau1;
        res[8] = -phi_dot*t80 - psi_dot*t79 - t0*tau1 - t45*x_dot - t65*y_dot - theta_dot*(t81 + t10*t77 - t7*t76) - z_dot*(t37*t73 + t38*t40*t74 + t38*t41*t75) + cth*t10*tau3 + cth*t7*tau2 + 0.982;
        const double tau4 = tau[3];
        res[9] = tau4 - 1.31588*t29 + r*t26 + t80*z_dot - phi_dot*t82 - psi_dot*(t89 + t91 - t87 - t88 - t90) - q*t28 - t21*v - t50*x_dot - t67*y_dot - t86*theta_dot - w*(-t9 + p_n1*t49 + p_n2*t63);
        const double tau5 = tau[4];
        const double tau6 = tau[5];
        res[10] = -1.31588*t27 + phi_dot*t86 + t10*tau5 - psi_dot*(-t102 + t0*t85 + cth*t10*t99 + cth*t101*t7) - q*(t24*t95 + t7*t96) - r*(t10*t96 + t27*t95) - t7*tau6 - theta_dot*(t10*t101 - t7*t99) - u*(-t8 - p_n1*t0*t2 - p_n2*t0*t4) - v*(t12*t93 + t15*t92 - t1*t7) - w*(t11*t92 + t14*t93 - t1*t10) - x_dot*(t59 + t10*t54 + t103*t3 + t16*t53*t7) - y_dot*(t71 + t10*t69 + t103*t5 + t13*t53*t7) - z_dot*(-t81 - t0*t103 + 19.86*cth*t74*u + 19.86*cth*t75*u);
        res[11] = -phi_dot*(t90 - t104 - t91) - psi_dot*(t0*t104 + t105*t30 + t106*t29) - t0*tau4 - t79*z_dot - theta_dot*(t102 + t10*t106 - t105*t7) - u*(-p_n1*t5 + cth*p_n2*t2) - v*(p_n1*t63 + p_n2*t16) - w*(p_n1*t19 + p_n2*t18) - x_dot*(t62 + t64 - t61 + t16*t77 + t18*t76 + t3*t78) - y_dot*(t72 + t13*t77 + t20*t76 + t5*t78) + cth*t10*tau6 + cth*t7*tau5;
        if (!bluerov2_heavy_analysis_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 12u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) && bluerov2_heavy_analysis_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 12u);
    }
    return BLUEROV2_HEAVY_OK;
}
