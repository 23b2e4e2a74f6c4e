/*
 * remus100_analysis.c: remus100 (6 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: remus100_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "remus100_analysis.h"

#include <math.h>
#include <stddef.h>

static void remus100_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void remus100_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int remus100_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of remus100_analysis_sincos_ */
static const double remus100_analysis_sincos_table_[64][2] = {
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
static inline void remus100_analysis_sincos_(double x, double *s, double *c)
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
        const double *t = remus100_analysis_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int remus100_J_inv(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t4;
        remus100_analysis_sincos_(phi, &t5, &t4);
        const double psi = eta[5];
        double t1;
        double t0;
        remus100_analysis_sincos_(psi, &t1, &t0);
        const double theta = eta[4];
        double t2;
        double cth;
        remus100_analysis_sincos_(theta, &t2, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_potential(const double eta[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        remus100_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        res[0] = -6.2664*cos_phi*cos_theta;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_M_eta(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t3;
        double t7;
        remus100_analysis_sincos_(phi, &t3, &t7);
        const double psi = eta[5];
        double t4;
        double t0;
        remus100_analysis_sincos_(psi, &t4, &t0);
        const double theta = eta[4];
        double t6;
        double cth;
        remus100_analysis_sincos_(theta, &t6, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        const double t1 = cth*cth;
        const double t2 = 32.763802*t1;
        const double t5 = t3*t4;
        const double t8 = t0*t7;
        const double t9 = t6*t8;
        const double t10 = t5 + t9;
        const double t11 = 62.1941*t5;
        const double t12 = t11 + 62.1941*t9;
        const double t13 = t4*t7;
        const double t14 = t0*t3;
        const double t15 = t14*t6;
        const double t16 = t15 - t13;
        const double t17 = -62.1941*t13 + 62.1941*t15;
        const double t18 = t0*t2*t4;
        const double t19 = t5*t6;
        const double t20 = t19 + t8;
        const double t21 = -t14 + t4*t6*t7;
        const double t22 = 32.763802*cth*t6;
        const double t23 = -t0*t22;
        const double t24 = cth*t7;
        const double t25 = cth*t3;
        const double t26 = -0.63801*t15 + 0.63801*t4*t7;
        const double t27 = 0.63801*t8;
        const double t28 = cth*t27;
        const double t29 = 0.63801*t1;
        const double t30 = t14*t29;
        const double t31 = -62.1941*t14 + 62.1941*t4*t6*t7;
        const double t32 = 62.1941*t8 + t11*t6;
        const double t33 = -t22*t4;
        const double t34 = -t27 - 0.63801*t19;
        const double t35 = 0.63801*cth*t13;
        const double t36 = t29*t5;
        const double t37 = 62.1941*t24;
        const double t38 = 62.1941*t25;
        const double t39 = t6*t6;
        const double t40 = t3*t3;
        const double t41 = 62.1941*t1;
        const double t42 = t7*t7;
        const double t43 = -0.63801*t25;
        const double t44 = 0.63801*t6;
        const double t45 = -t44*t7;
        const double t46 = -0.1653923*t6;
        const double t47 = 0.0127602*t25*t7;
        double res[36];
        res[0] = t10*t12 + t16*t17 + t2*t0*t0;
        res[1] = t18 + t12*t21 + t17*t20;
        res[2] = t23 + t12*t24 + t17*t25;
        res[3] = t26;
        res[4] = t28;
        res[5] = t30 - t26*t6;
        res[6] = t18 + t10*t31 + t16*t32;
        res[7] = t2*t4*t4 + t20*t32 + t21*t31;
        res[8] = t33 + t24*t31 + t25*t32;
        res[9] = t34;
        res[10] = t35;
        res[11] = t36 - t34*t6;
        res[12] = t23 + t10*t37 + t16*t38;
        res[13] = t33 + t20*t38 + t21*t37;
        res[14] = 32.763802*t39 + t40*t41 + t41*t42;
        res[15] = t43;
        res[16] = t45;
        res[17] = 0.0;
        res[18] = t26;
        res[19] = t34;
        res[20] = t43;
        res[21] = 0.1653923;
        res[22] = 0.0;
        res[23] = t46;
        res[24] = t28;
        res[25] = t35;
        res[26] = t45;
        res[27] = 0.0;
        res[28] = 7.81459*t40 + 7.8273502*t42;
        res[29] = t47;
        res[30] = t30 + t16*t44;
        res[31] = t36 + t20*t44;
        res[32] = 0.0;
        res[33] = t46;
        res[34] = t47;
        res[35] = 0.1653923*t39 + 7.81459*t1*t42 + 7.8273502*t1*t40;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u) || !remus100_analysis_finite_(eta_dot, 3u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t6;
        remus100_analysis_sincos_(phi, &t5, &t6);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 29.430298*q;
        const double t17 = t16*t2;
        const double t18 = 29.430298*r;
        const double t19 = t18*t2;
        const double t20 = -t11;
        const double t21 = -t12;
        const double t22 = q*t21;
        const double t23 = -29.430298*t22 + 29.430298*r*t20;
        const double t24 = cth*cth;
        const double t25 = t18*t24;
        const double t26 = 0.63801*r;
        const double t27 = t2*t26;
        const double t28 = 0.63801*p;
        const double t29 = t27 + t21*t28;
        const double t30 = t5*t5*t5;
        const double t31 = 1.0/cth;
        const double t32 = t0*t26;
        const double t33 = t31*t32;
        const double t34 = t5*t5;
        const double t35 = 0.63801*q;
        const double t36 = t35*t6;
        const double t37 = t0*t31;
        const double t38 = -t30*t33 + t34*t36*t37;
        const double t39 = t5*t6;
        const double t40 = -t26 - t35*t39 + 0.63801*r*t34;
        const double t41 = 0.63801*t22 + t20*t40 - t2*t38;
        const double t42 = t6*t6;
        const double t43 = t35*t42;
        const double t44 = -t43 + 0.63801*r*t5*t6;
        const double t45 = t37*t5;
        const double t46 = -t28 - t33*t6 - t35*t45 - t26*t34*t37*t6 + 0.63801*q*t0*t31*t42*t5;
        const double t47 = t20*t44 - t2*t46;
        const double t48 = cth*t5;
        const double t49 = cth*t6;
        const double t50 = t16*t4;
        const double t51 = t18*t4;
        const double t52 = -t9;
        const double t53 = -t13*t16 + 29.430298*r*t52;
        const double t54 = t26*t4;
        const double t55 = t54 + t13*t28;
        const double t56 = t13*t35 + t40*t52 - t38*t4;
        const double t57 = t44*t52 - t4*t46;
        const double t58 = t16*t49;
        const double t59 = t58 - t18*t48;
        const double t60 = t0*t16;
        const double t61 = t0*t18;
        const double t62 = -t32 - t28*t49;
        const double t63 = t40*t48;
        const double t64 = -t63 + t0*t38 - t35*t49;
        const double t65 = t44*t5;
        const double t66 = t0*t46 - cth*t65;
        const double t67 = 0.1653923*q;
        const double t68 = t42*t67 - 0.1653923*r*t5*t6;
        const double t69 = -t68;
        const double t70 = t39*t67 - 0.1653923*r*t34;
        const double t71 = -t70;
        const double t72 = t65 - t40*t6;
        const double t73 = t46*t5 - t38*t6;
        const double t74 = t5*t68 - t6*t70;
        const double t75 = q*t37;
        const double t76 = 15.62918*t75*t6*t6*t6 - 15.62918*r*t42*t45;
        const double t77 = r*t37;
        const double t78 = t6*t77;
        const double t79 = -0.0127602*p - 0.0127602*t78 - 15.6419402*t34*t78 - 0.0127602*q*t45 + 15.6419402*q*t0*t31*t42*t5;
        const double t80 = t6*t79;
        const double t81 = -t80 + t5*t76;
        const double t82 = -15.6547004*t30*t77 + 15.6547004*t34*t6*t75;
        const double t83 = t5*t79 - t6*t82;
        const double t84 = -t35*t48 + 0.63801*p*t0;
        const double t85 = -t63 - t44*t49;
        const double t86 = -t32 - t38*t48 - t46*t49;
        const double t87 = -t48*t70 - t49*t68;
        const double t88 = t0*t68 - t49*t76 - cth*t5*t79;
        const double t89 = t0*t70 - cth*t80 - t48*t82;
        double res[36];
        res[0] = t12*t17 + t2*t23 - t11*t19;
        res[1] = t14*t17 + t23*t4 - t19*t9;
        res[2] = -t0*t23 - t10*t25 + 29.430298*q*t1*t24*t6;
        res[3] = t29;
        res[4] = t41*t6 - t47*t5;
        res[5] = t41*t48 + t47*t49 - t0*t29;
        res[6] = t12*t50 + t2*t53 - t11*t51;
        res[7] = t14*t50 + t4*t53 - t51*t9;
        res[8] = -t0*t53 - t25*t8 + 29.430298*q*t24*t3*t6;
        res[9] = t55;
        res[10] = t56*t6 - t5*t57;
        res[11] = t48*t56 + t49*t57 - t0*t55;
        res[12] = t11*t61 + t2*t59 - t12*t60;
        res[13] = t4*t59 + t61*t9 - t14*t60;
        res[14] = -t0*t58 - t0*t59 + 29.430298*cth*r*t0*t5;
        res[15] = t62;
        res[16] = t6*t64 - t5*t66;
        res[17] = t48*t64 + t49*t66 - t0*t62;
        res[18] = t27 - t12*t28;
        res[19] = t54 - t14*t28;
        res[20] = t62;
        res[21] = 0.0;
        res[22] = t6*t71 - t5*t69;
        res[23] = t48*t71 + t49*t69;
        res[24] = t11*t72 + t2*t73 - t12*t36;
        res[25] = t4*t73 + t72*t9 - t14*t36;
        res[26] = -cth*t43 - t0*t73 + cth*t5*t72;
        res[27] = t74;
        res[28] = t6*t83 - t5*t81;
        res[29] = t48*t83 + t49*t81 - t0*t74;
        res[30] = t11*t85 + t12*t84 + t2*t86;
        res[31] = t14*t84 + t4*t86 + t85*t9;
        res[32] = t48*t85 + t49*t84 - t0*t86;
        res[33] = t87;
        res[34] = t6*t89 - t5*t88;
        res[35] = t48*t89 + t49*t88 - t0*t87;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_C_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 32.763802*t2;
        const double t17 = -q*t16 + 62.1941*p*t12;
        const double t18 = 62.1941*p;
        const double t19 = r*t16 - t13*t18;
        const double t20 = 62.1941*q;
        const double t21 = 62.1941*r;
        const double t22 = t13*t20 - t12*t21;
        const double t23 = cth*t5;
        const double t24 = cth*t7;
        const double t25 = 62.1941*w;
        const double t26 = t12*t25;
        const double t27 = 62.1941*v;
        const double t28 = -t27;
        const double t29 = -t28 - 0.63801*p;
        const double t30 = -t26 + t13*t29;
        const double t31 = 0.63801*q;
        const double t32 = 32.763802*u;
        const double t33 = t31 + t32;
        const double t34 = -t33;
        const double t35 = t5*t5;
        const double t36 = 0.63801*r;
        const double t37 = t35*t36;
        const double t38 = t5*t7;
        const double t39 = -t37 + t31*t38;
        const double t40 = t5*t5*t5;
        const double t41 = 1.0/cth;
        const double t42 = t0*t36;
        const double t43 = t41*t42;
        const double t44 = t0*t41;
        const double t45 = t44*t7;
        const double t46 = t35*t45;
        const double t47 = t25 + t40*t43 - t31*t46;
        const double t48 = t12*t39 + t13*t34 + t2*t47;
        const double t49 = t7*t7;
        const double t50 = t31*t49;
        const double t51 = t36*t7;
        const double t52 = t33 + t50 - t5*t51;
        const double t53 = t44*t5;
        const double t54 = t28 + 1.27602*p + t31*t53 + t37*t45 + t43*t7 - t50*t53;
        const double t55 = t12*t52 + t2*t54;
        const double t56 = 32.763802*t4;
        const double t57 = -q*t56 + 62.1941*p*t10;
        const double t58 = t14*t20 - t10*t21;
        const double t59 = r*t56 - t14*t18;
        const double t60 = t10*t25;
        const double t61 = -t60 + t14*t29;
        const double t62 = t10*t39 + t14*t34 + t4*t47;
        const double t63 = t10*t52 + t4*t54;
        const double t64 = t20*t24 - t21*t23;
        const double t65 = 32.763802*t0;
        const double t66 = q*t65 + t18*t23;
        const double t67 = -r*t65 - t18*t24;
        const double t68 = t23*t25;
        const double t69 = t68 - cth*t29*t7;
        const double t70 = -t69;
        const double t71 = t24*t34;
        const double t72 = t71 + t23*t39 - t0*t47;
        const double t73 = t23*t52 - t0*t54;
        const double t74 = 7.81459*r;
        const double t75 = 0.1653923*q;
        const double t76 = t74 - t38*t75 + 0.1653923*r*t35;
        const double t77 = 7.8273502*q;
        const double t78 = t77 + 0.63801*u;
        const double t79 = -t78 - t49*t75 + 0.1653923*r*t5*t7;
        const double t80 = t32*t7;
        const double t81 = -t25*t7 - t29*t5;
        const double t82 = t51 - t34*t5;
        const double t83 = t7*t74;
        const double t84 = -t83 - t5*t78;
        const double t85 = 7.81459*q;
        const double t86 = -t44*t85*t7*t7*t7 + 7.81459*r*t0*t41*t49*t5;
        const double t87 = -0.63801*v;
        const double t88 = t53*t77;
        const double t89 = 7.8273502*r*t44*t7;
        const double t90 = t87 + t88 + t89 + 7.9927425*p + t35*t89 - t49*t88;
        const double t91 = t7*t90 - t5*t86;
        const double t92 = -t46*t77 + 7.8273502*r*t0*t40*t41;
        const double t93 = t53*t85;
        const double t94 = -t87 - t93 - 7.9799823*p - t44*t83 - t49*t93 + 7.81459*r*t0*t35*t41*t7;
        const double t95 = t7*t92 - t5*t94;
        const double t96 = t0*t27 + t23*t32;
        const double t97 = -t42 - t69;
        const double t98 = t71 + t23*t36 - t0*t25;
        const double t99 = -t23*t74 + cth*t7*t78;
        const double t100 = t23*t92 + t24*t94 - t0*t76;
        const double t101 = t23*t90 + t24*t86 - t0*t79;
        double res[36];
        res[0] = t12*t19 + t13*t17 + t2*t22;
        res[1] = t10*t19 + t14*t17 + t22*t4;
        res[2] = t17*t24 + t19*t23 - t0*t22;
        res[3] = t30;
        res[4] = t48*t7 - t5*t55;
        res[5] = t23*t48 + t24*t55 - t0*t30;
        res[6] = t12*t59 + t13*t57 + t2*t58;
        res[7] = t10*t59 + t14*t57 + t4*t58;
        res[8] = t23*t59 + t24*t57 - t0*t58;
        res[9] = t61;
        res[10] = t62*t7 - t5*t63;
        res[11] = t23*t62 + t24*t63 - t0*t61;
        res[12] = t12*t67 + t13*t66 + t2*t64;
        res[13] = t10*t67 + t14*t66 + t4*t64;
        res[14] = t23*t67 + t24*t66 - t0*t64;
        res[15] = t70;
        res[16] = t7*t72 - t5*t73;
        res[17] = t23*t72 + t24*t73 - t0*t70;
        res[18] = t26 + t2*t36 - t13*t27;
        res[19] = t60 + t36*t4 - t14*t27;
        res[20] = t68 - t42 - t24*t27;
        res[21] = 0.0;
        res[22] = t7*t76 - t5*t79;
        res[23] = t23*t76 + t24*t79;
        res[24] = t12*t82 + t13*t80 + t2*t81;
        res[25] = t10*t82 + t14*t80 + t4*t81;
        res[26] = t23*t82 - t0*t81 + cth*t32*t49;
        res[27] = t84;
        res[28] = t7*t95 - t5*t91;
        res[29] = t23*t95 + t24*t91 - t0*t84;
        res[30] = t12*t98 + t13*t96 + t2*t97;
        res[31] = t10*t98 + t14*t96 + t4*t97;
        res[32] = t23*t98 + t24*t96 - t0*t97;
        res[33] = t99;
        res[34] = t100*t7 - t101*t5;
        res[35] = t100*t23 + t101*t24 - t0*t99;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_D_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u) || !remus100_analysis_finite_(eta_dot + 3, 1u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double psi_dot = eta_dot[5];
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t7*theta_dot;
        const double r = t15*t7 - t5*theta_dot;
        const double t16 = 6.22676*fabs(u) + 1.63819;
        const double t17 = cth*cth;
        const double t18 = t16*t17;
        const double t19 = 130.851*fabs(w) + 3.10971;
        const double t20 = 130.851*fabs(v) + 3.10971;
        const double t21 = t13*t19;
        const double t22 = t12*t20;
        const double t23 = t10*t22 + t14*t21 + t1*t18*t3;
        const double t24 = t0*t16;
        const double t25 = cth*t7;
        const double t26 = cth*t5;
        const double t27 = t21*t25 + t22*t26 - t2*t24;
        const double t28 = -t24*t4 + t10*t20*t26 + t14*t19*t25;
        const double t29 = t0*t0;
        const double t30 = t5*t5;
        const double t31 = t17*t30;
        const double t32 = t7*t7;
        const double t33 = t17*t32;
        const double t34 = -0.610826*t0;
        const double t35 = 19.3012*fabs(q) + 11.2056;
        const double t36 = 19.3012*fabs(r) + 7.81459;
        const double t37 = t26*t7;
        const double t38 = t35*t37 - t36*t37;
        double res[36];
        res[0] = t18*t1*t1 + t19*t13*t13 + t20*t12*t12;
        res[1] = t23;
        res[2] = t27;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t23;
        res[7] = t18*t3*t3 + t19*t14*t14 + t20*t10*t10;
        res[8] = t28;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t27;
        res[13] = t28;
        res[14] = t16*t29 + t19*t33 + t20*t31;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = 0.610826;
        res[22] = 0.0;
        res[23] = t34;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t30*t36 + t32*t35;
        res[29] = t38;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t34;
        res[34] = t38;
        res[35] = 0.610826*t29 + t31*t35 + t33*t36;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_g_eta(const double eta[6], double out[6])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 6u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 6u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cth;
        remus100_analysis_sincos_(theta, &sin_theta, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 6u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double res[6];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = 6.2664*cth*sin_phi;
        res[4] = 6.2664*cos_phi*sin_theta;
        res[5] = 0.0;
        if (!remus100_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 6u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 6u);
    }
    return REMUS100_OK;
}

int remus100_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 0.319005*r;
        const double t17 = -t13;
        const double t18 = 0.319005*p;
        const double t19 = t16*t2 + t17*t18;
        const double t20 = 0.63801*t7;
        const double t21 = r*t20;
        const double t22 = 29.430298*u;
        const double t23 = t22*t5;
        const double t24 = -t21 - t23;
        const double t25 = -0.5*t12;
        const double t26 = q*t20;
        const double t27 = t26 - t22*t7;
        const double t28 = 0.5*t17;
        const double t29 = 0.63801*p;
        const double t30 = 29.430298*t5;
        const double t31 = t0/cth;
        const double t32 = t31*t5*t5;
        const double t33 = q*t32;
        const double t34 = t31*t5;
        const double t35 = 0.63801*t33 + t21*t34 + t29*t5 - t30*v - 29.430298*t7*w;
        const double t36 = 0.5*t2;
        const double t37 = t24*t25 + t27*t28 - t35*t36;
        const double t38 = -cth*p*t20 - cth*t30*w + 29.430298*cth*t7*v;
        const double t39 = -cth*t26 + 29.430298*cth*t7*u;
        const double t40 = -cth*t23 - t0*t29 + 0.63801*cth*q*t5;
        const double t41 = t25*t39 + t28*t40 - t36*t38;
        const double t42 = t14*t18 + t16*t4;
        const double t43 = 0.5*t14;
        const double t44 = -0.5*t10;
        const double t45 = 0.5*t4;
        const double t46 = t24*t44 + t27*t43 - t35*t45;
        const double t47 = t39*t44 + t40*t43 - t38*t45;
        const double t48 = cth*t7;
        const double t49 = t0*t16 + t18*t48;
        const double t50 = 0.5*t7;
        const double t51 = cth*t50;
        const double t52 = 0.5*t5;
        const double t53 = cth*t52;
        const double t54 = t24*t53 + t27*t51 - 0.5*t0*t35;
        const double t55 = t39*t53 + t40*t51 - 0.5*t0*t38;
        const double t56 = q*t5;
        const double t57 = r*t7;
        const double t58 = 0.319005*u;
        const double t59 = 0.63801*u;
        const double t60 = -t59 - 0.0127602*q;
        const double t61 = 0.08907625*t57 + 0.08269615*t56 + t5*t58 + t52*t60;
        const double t62 = t48*t58 + t51*t60 - 0.0063801*cth*r*t5;
        const double t63 = t20*v;
        const double t64 = t5*t59;
        const double t65 = 0.1653923*p;
        const double t66 = t31*t7;
        const double t67 = t51*(-t63 + t64*t66 + t65*t7 + 15.6419402*t56*t66 + 15.62918*r*t31*t7*t7) + t53*(15.6547004*t33 + t20*w + t32*t59 + t5*t65 + 15.6419402*t34*t57) - t50*(-cth*t63 + 0.63801*cth*t5*w) - 0.5*t0*(t64 + 0.1653923*t56 + 0.1653923*t57);
        double res[36];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = t19;
        res[4] = t37;
        res[5] = t41;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 0.0;
        res[9] = t42;
        res[10] = t46;
        res[11] = t47;
        res[12] = 0.0;
        res[13] = 0.0;
        res[14] = 0.0;
        res[15] = -t49;
        res[16] = -t54;
        res[17] = -t55;
        res[18] = -t19;
        res[19] = -t42;
        res[20] = t49;
        res[21] = 0.0;
        res[22] = -t61;
        res[23] = t62;
        res[24] = -t37;
        res[25] = -t46;
        res[26] = t54;
        res[27] = t61;
        res[28] = 0.0;
        res[29] = t67;
        res[30] = -t41;
        res[31] = -t47;
        res[32] = t55;
        res[33] = -t62;
        res[34] = -t67;
        res[35] = 0.0;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_S_L_alt(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t21 = 16.381901*t4;
        const double t22 = r*t11 - q*t18;
        const double t23 = 62.1941*t16 + 62.1941*t9;
        const double t24 = q*t4 - p*t11;
        const double t25 = r*t2;
        const double t26 = -t25 + p*t17;
        const double t27 = 31.09705*t10 + 31.09705*t8;
        const double t28 = q*t2 - p*t15;
        const double t29 = -31.09705*t13 + 31.09705*t0*t3*t7;
        const double t30 = -62.1941*t12 + 62.1941*t14;
        const double t31 = r*t4;
        const double t32 = -t31 + p*t18;
        const double t33 = t20*t21 + t26*t27 + t28*t29 - 0.5*t23*t24 - 0.5*t30*t32 - 16.381901*cth*t1*t22;
        const double t34 = q*t7;
        const double t35 = -cth*t34 + cth*r*t5;
        const double t36 = r*t0;
        const double t37 = cth*p;
        const double t38 = t37*t7;
        const double t39 = t36 + t38;
        const double t40 = cth*t5;
        const double t41 = 31.09705*t40;
        const double t42 = cth*t7;
        const double t43 = 31.09705*t42;
        const double t44 = -q*t0 - t37*t5;
        const double t45 = 16.381901*t0;
        const double t46 = t20*t45 + 0.5*t23*t44 + 0.5*t30*t39 - t26*t41 - t28*t43 + 16.381901*t2*t35;
        const double t47 = 62.1941*w;
        const double t48 = t15*t47;
        const double t49 = -62.1941*v + 0.63801*p;
        const double t50 = -t49;
        const double t51 = t48 - t17*t50;
        const double t52 = 0.319005*t25 - 0.319005*p*t17;
        const double t53 = 0.63801*q + 32.763802*u;
        const double t54 = -t53;
        const double t55 = t17*t54 + t2*t47;
        const double t56 = 0.319005*t7;
        const double t57 = t20*t56;
        const double t58 = t15*t53 + t2*t49;
        const double t59 = t5*t5;
        const double t60 = r*t5;
        const double t61 = t34 - t60;
        const double t62 = t0/cth;
        const double t63 = t61*t62;
        const double t64 = t5*t7;
        const double t65 = t63*t64;
        const double t66 = r*t7;
        const double t67 = p + t62*(t66 + q*t5);
        const double t68 = t67 - t65;
        const double t69 = -t5*t68 - t59*t63*t7;
        const double t70 = 0.319005*t2;
        const double t71 = t69*t70;
        const double t72 = 0.319005*t0;
        const double t73 = t26*t72;
        const double t74 = 0.319005*t40;
        const double t75 = t20*t74;
        const double t76 = cth*t61;
        const double t77 = t59*t76;
        const double t78 = t7*t7;
        const double t79 = t76*t78;
        const double t80 = -t77 - t79;
        const double t81 = 0.5*t80;
        const double t82 = t81*(-0.63801*t14 + 0.63801*t3*t7);
        const double t83 = t0*t61;
        const double t84 = t42*t68 - t83*t5*t5*t5;
        const double t85 = t70*t84;
        const double t86 = t21*t35 + t22*t45 + t27*t39 + t29*t44 - t24*t43 - t32*t41;
        const double t87 = t11*t47;
        const double t88 = t87 - t18*t50;
        const double t89 = 0.319005*t31 - 0.319005*p*t18;
        const double t90 = t18*t54 + t4*t47;
        const double t91 = t22*t56;
        const double t92 = t11*t53 + t4*t49;
        const double t93 = 0.319005*t4;
        const double t94 = t69*t93;
        const double t95 = t32*t72;
        const double t96 = t22*t74;
        const double t97 = t81*(-0.63801*t10 - 0.63801*t8);
        const double t98 = t84*t93;
        const double t99 = t40*t47;
        const double t100 = -t99 + 0.319005*t36 + 0.319005*t38;
        const double t101 = t40*t53 - t0*t49;
        const double t102 = t42*t54 - t0*t47;
        const double t103 = t35*t56 + t69*t72;
        const double t104 = -t99 + cth*t50*t7;
        const double t105 = t0*t104;
        const double t106 = t35*t74 + t39*t72 + t72*t84 + t74*t80;
        const double t107 = 7.81459*t66;
        const double t108 = 0.63801*u + 7.8273502*q;
        const double t109 = -t108;
        const double t110 = 7.81459*cth*t60;
        const double t111 = 0.08269615*t77;
        const double t112 = 0.08269615*t79;
        const double t113 = -t47*t7 - t5*t50;
        const double t114 = t53*t7;
        const double t115 = t5*t54;
        const double t116 = cth*t59;
        const double t117 = -t107 - t108*t5;
        const double t118 = -0.63801*v + 0.1653923*p;
        const double t119 = -t118;
        const double t120 = -t65 - t67;
        const double t121 = -3.9136751*t7*t84 + 3.907295*t42*(t120*t7 + t5*t63*t78) + 3.907295*t5*(t120*t40 - t83*t7*t7*t7) + 3.9136751*t40*t69;
        const double t122 = -7.81459*t36 + t119*t42;
        const double t123 = t118*t40 - t0*t109;
        double res[36];
        res[0] = 0.0;
        res[1] = -t33;
        res[2] = t46;
        res[3] = -t51 - t52;
        res[4] = t71 - t57 + t55*t7 - t5*t58;
        res[5] = t82 + t85 - t73 - t75 + t0*t51 + t40*t55 + t42*t58;
        res[6] = t33;
        res[7] = 0.0;
        res[8] = t86;
        res[9] = -t88 - t89;
        res[10] = t94 - t91 + t7*t90 - t5*t92;
        res[11] = t97 + t98 - t95 - t96 + t0*t88 + t40*t90 + t42*t92;
        res[12] = -t46;
        res[13] = -t86;
        res[14] = 0.0;
        res[15] = t100 + t42*t50;
        res[16] = -t103 + t102*t7 - t101*t5;
        res[17] = -t105 - t106 + cth*t101*t7 + cth*t102*t5;
        res[18] = t48 + t52 + t17*t49;
        res[19] = t87 + t89 + t18*t49;
        res[20] = -t100 + cth*t49*t7;
        res[21] = 0.0;
        res[22] = t107 - t109*t5;
        res[23] = t110 - t111 - t112 + t109*t42;
        res[24] = t57 - t71 + t113*t2 + t114*t17 - t115*t15;
        res[25] = t91 - t94 + t113*t4 + t114*t18 - t11*t115;
        res[26] = t103 - t0*t113 - t116*t54 + cth*t53*t78;
        res[27] = t117;
        res[28] = -t118*t64 - t119*t64;
        res[29] = -t121 - t0*t117 - t116*t119 + cth*t118*t78;
        res[30] = t73 + t75 - t82 - t85 + t101*t17 + t102*t15 + t104*t2;
        res[31] = t95 + t96 - t97 - t98 + t101*t18 + t102*t11 + t104*t4;
        res[32] = t106 - t105 + t101*t42 + t102*t40;
        res[33] = t111 + t112 - t110 + t108*t42;
        res[34] = t121 + t122*t7 - t123*t5;
        res[35] = t122*t40 + t123*t42 - t0*(-t110 + cth*t108*t7);
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_L(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t6;
        double t8;
        remus100_analysis_sincos_(phi, &t6, &t8);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t22 = t20*t6;
        const double p_n4 = p[3];
        const double p_n5 = p[4];
        const double t23 = p_n5*t8 + t21*t6 + p_n4*t0*t22;
        const double t24 = t0*t8;
        const double t25 = t21*t8 - p_n5*t6 + p_n4*t20*t24;
        const double u = -0.002491772053764271*t23 + 0.03057001063210009*t5;
        const double v = 0.016741181407049766*t15 + 0.06458003878966445*p_n4;
        const double w = 0.016078695567585993*t19;
        const double p_ = 0.06458003878966445*t15 + 6.295351782085344*p_n4;
        const double q = -0.002491772053764271*t5 + 0.1279602611223428*t23;
        const double r = 0.12796576659811967*t25;
        const double t26 = cth*t6;
        const double t27 = cth*t8;
        const double t28 = r*t8;
        const double t29 = r*t6;
        const double t30 = 6.22676*fabs(u) + 1.63819;
        const double t31 = cth*cth;
        const double t32 = t30*t31;
        const double t33 = 130.851*fabs(w) + 3.10971;
        const double t34 = 130.851*fabs(v) + 3.10971;
        const double t35 = t16*t33;
        const double t36 = t14*t34;
        const double t37 = t11*t36 + t18*t35 + t1*t3*t32;
        const double t38 = t0*t30;
        const double t39 = t26*t36 + t27*t35 - t2*t38;
        const double t40 = 62.1941*w;
        const double t41 = t14*t40;
        const double t42 = -62.1941*v + 0.63801*p_;
        const double t43 = -t42;
        const double t44 = t41 - t16*t43;
        const double t45 = t15*t16 - t14*t19;
        const double t46 = 0.63801*q + 32.763802*u;
        const double t47 = t14*t46 + t2*t42;
        const double t48 = -t46;
        const double t49 = t16*t48 + t2*t40;
        const double t50 = t0*t5;
        const double t51 = cth*t19;
        const double t52 = cth*t15;
        const double t53 = t13*t52 + t51*t9 - t1*t50;
        const double t54 = cth*t5;
        const double t55 = t3*t54;
        const double t56 = t17*t19;
        const double t57 = -t11;
        const double t58 = t15*t57;
        const double t59 = -t38*t4 + t11*t26*t34 + t18*t27*t33;
        const double t60 = t11*t40;
        const double t61 = t60 - t18*t43;
        const double t62 = t15*t18 + t19*t57;
        const double t63 = t11*t46 + t4*t42;
        const double t64 = t18*t48 + t4*t40;
        const double t65 = t10*t52 + t12*t51 - t3*t50;
        const double t66 = t1*t54 + t14*t15 + t16*t19;
        const double t67 = t6*t6;
        const double t68 = t8*t8;
        const double t69 = t26*t40;
        const double t70 = t69 - cth*t43*t8;
        const double t71 = t15*t27 - t19*t26;
        const double t72 = t27*t48 - t0*t40;
        const double t73 = t26*t46 - t0*t42;
        const double t74 = t54 + t19*t24 + t0*t15*t6;
        const double t75 = -t70;
        const double t76 = t26*t72 + t27*t73 - t0*t75;
        const double t77 = 7.81459*t28;
        const double t78 = 0.63801*u + 7.8273502*q;
        const double t79 = -t78;
        const double t80 = t23*t6;
        const double t81 = t25*t8;
        const double t82 = 7.81459*cth*t29;
        const double t83 = 0.610826*t0;
        const double t84 = t23*t27 - t25*t26;
        const double t85 = -t40*t8 - t43*t6;
        const double t86 = t46*t8;
        const double t87 = t48*t6;
        const double t88 = t77 + t6*t78;
        const double t89 = -0.63801*v + 0.1653923*p_;
        const double t90 = -t89;
        const double t91 = 19.3012*fabs(q) + 11.2056;
        const double t92 = t8*t91 - t6*t90;
        const double t93 = 19.3012*fabs(r) + 7.81459;
        const double t94 = t8*t89 - t6*t93;
        const double t95 = cth*p_n4 + t0*t80 + t0*t81;
        const double t96 = t82 + t83 - cth*t78*t8;
        const double t97 = t26*t91 + t27*t90 - 7.81459*r*t0;
        const double t98 = t26*t89 + t27*t93 - t0*t79;
        double res[36];
        res[0] = t32*t1*t1 + t33*t16*t16 + t34*t14*t14;
        res[1] = t37;
        res[2] = t39;
        res[3] = -t44 - t45;
        res[4] = -t53 + t49*t8 - t47*t6;
        res[5] = t55 - t56 - t58 + t0*t44 + t26*t49 + t27*t47;
        res[6] = t37;
        res[7] = t32*t3*t3 + t33*t18*t18 + t34*t11*t11;
        res[8] = t59;
        res[9] = -t61 - t62;
        res[10] = -t65 + t64*t8 - t6*t63;
        res[11] = -t66 + t0*t61 + cth*t6*t64 + cth*t63*t8;
        res[12] = t39;
        res[13] = t59;
        res[14] = t30*t0*t0 + t31*t33*t68 + t31*t34*t67;
        res[15] = -t70 - t71;
        res[16] = t74 + t72*t8 - t6*t73;
        res[17] = t76;
        res[18] = t41 + t45 + t16*t42;
        res[19] = t60 + t62 + t18*t42;
        res[20] = t69 + t71 + t27*t42;
        res[21] = 0.610826;
        res[22] = t77 - t80 - t81 - t6*t79;
        res[23] = t82 + t84 - t83 + t27*t79;
        res[24] = t53 + t16*t86 + t2*t85 - t14*t87;
        res[25] = t65 + t18*t86 + t4*t85 - t11*t87;
        res[26] = -t74 - t0*t85 + cth*t46*t68 - cth*t48*t67;
        res[27] = t80 + t81 - t88;
        res[28] = t8*t92 - t6*t94;
        res[29] = -t95 + t0*t88 + cth*t6*t92 + cth*t8*t94;
        res[30] = t56 + t58 - t55 + t14*t72 + t16*t73 + t2*t75;
        res[31] = t66 + t11*t72 + t18*t73 + t4*t75;
        res[32] = t76;
        res[33] = -t84 - t96;
        res[34] = t95 + t8*t97 - t6*t98;
        res[35] = t0*t96 + t26*t97 + t27*t98;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_E(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double p_ = 0.06458003878966445*p_b2 + 6.295351782085344*p_n4;
        const double q = -0.002491772053764271*p_b1 + 0.1279602611223428*p_b5;
        const double r = 0.12796576659811967*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = q*t17;
        const double t23 = t0*t22;
        const double t24 = r*t19;
        const double t25 = t0*t24;
        const double t26 = q*t7;
        const double t27 = r*t5;
        const double t28 = 62.1941*t2;
        const double t29 = -q*t28 + 62.1941*p_*t12;
        const double t30 = 62.1941*p_;
        const double t31 = r*t28 - t13*t30;
        const double t32 = 32.763802*q;
        const double t33 = r*t12;
        const double t34 = -32.763802*t33 + t13*t32;
        const double t35 = 0.63801*r;
        const double t36 = p_b3*t12;
        const double t37 = 0.63801*p_;
        const double t38 = p_b2 + t37;
        const double t39 = -t36 + t13*t38 - t2*t35;
        const double t40 = p_b1*t12 - p_b2*t2;
        const double t41 = -p_b1 + 0.63801*q;
        const double t42 = -0.63801*t33 + p_b3*t2 + t13*t41;
        const double t43 = 62.1941*t4;
        const double t44 = -q*t43 + 62.1941*p_*t10;
        const double t45 = r*t10;
        const double t46 = -32.763802*t45 + t14*t32;
        const double t47 = r*t43 - t14*t30;
        const double t48 = p_b3*t10;
        const double t49 = -t48 + t14*t38 - t35*t4;
        const double t50 = p_b1*t10 - p_b2*t4;
        const double t51 = -0.63801*t45 + p_b3*t4 + t14*t41;
        const double t52 = 32.763802*cth;
        const double t53 = t26*t52 - t27*t52;
        const double t54 = 62.1941*t0;
        const double t55 = q*t54 + t20*t30;
        const double t56 = -r*t54 - t21*t30;
        const double t57 = t0*t35;
        const double t58 = -p_b3*t20;
        const double t59 = t57 + t58 + t21*t38;
        const double t60 = p_b1*t20 + p_b2*t0;
        const double t61 = p_b3*t0;
        const double t62 = -t61 - 0.63801*cth*t27 + cth*t41*t7;
        const double t63 = t21*t60;
        const double t64 = p_b1*t7;
        const double t65 = t5*t5;
        const double t66 = -0.63801*t26*t5 + 0.63801*r*t65;
        const double t67 = t7*t7;
        const double t68 = 0.63801*q;
        const double t69 = -p_b1 - t67*t68 + 0.63801*r*t5*t7;
        const double t70 = t66*t7 - t5*t69;
        const double t71 = t15*t5*t5*t5;
        const double t72 = -p_b3 - t57*t71 + 0.63801*q*t0*t15*t65*t7;
        const double t73 = 0.63801*t25;
        const double t74 = p_b2 - t37 - t73 - t65*t73 - t0*t17*t68 + 0.63801*q*t0*t15*t5*t67;
        const double t75 = t7*t72 - t5*t74;
        const double t76 = p_b5 - 0.1653923*t27*t7 + 0.1653923*q*t67;
        const double t77 = -p_b6 - 0.1653923*r*t65 + 0.1653923*q*t5*t7;
        const double t78 = t7*t77 - t5*t76;
        const double t79 = 7.81459*t0*t15;
        const double t80 = q*t79*t7*t7*t7 - t27*t67*t79;
        const double t81 = 7.81459*t23;
        const double t82 = 7.81459*t25;
        const double t83 = p_n4 + t81 + t82 + 7.81459*p_ + t67*t81 - t65*t82;
        const double t84 = t7*t83 - t5*t80;
        const double t85 = 7.8273502*t0;
        const double t86 = -r*t71*t85 + t15*t26*t65*t85;
        const double t87 = 7.8273502*t25;
        const double t88 = -p_n4 - t87 - 7.8273502*p_ - 7.8273502*t23 - t65*t87 + 7.8273502*q*t0*t15*t5*t67;
        const double t89 = t7*t86 - t5*t88;
        const double t90 = -t61 + t20*t66 + t21*t69;
        const double t91 = t20*t72 + t21*t74;
        const double t92 = t20*t77 + t21*t76;
        const double t93 = p_b5*t0 + t20*t83 + t21*t80;
        const double t94 = t20*t86 + t21*t88 - p_b6*t0;
        double res[36];
        res[0] = t12*t31 + t13*t29 + t2*t34;
        res[1] = t10*t31 + t14*t29 + t34*t4;
        res[2] = t20*t31 + t21*t29 - t0*t34;
        res[3] = t39;
        res[4] = t42*t7 - t40*t5;
        res[5] = t20*t42 + t21*t40 - t0*t39;
        res[6] = t12*t47 + t13*t44 + t2*t46;
        res[7] = t10*t47 + t14*t44 + t4*t46;
        res[8] = t20*t47 + t21*t44 - t0*t46;
        res[9] = t49;
        res[10] = t51*t7 - t5*t50;
        res[11] = t20*t51 + t21*t50 - t0*t49;
        res[12] = t12*t56 + t13*t55 + t2*t53;
        res[13] = t10*t56 + t14*t55 + t4*t53;
        res[14] = t20*t56 + t21*t55 - t0*t53;
        res[15] = t59;
        res[16] = t62*t7 - t5*t60;
        res[17] = t63 + t20*t62 - t0*t59;
        res[18] = t36 - p_b2*t13;
        res[19] = t48 - p_b2*t14;
        res[20] = -t58 - p_b2*t21;
        res[21] = 0.0;
        res[22] = p_b5*t5 + p_b6*t7;
        res[23] = -p_b5*t21 + cth*p_b6*t5;
        res[24] = t12*t70 + t13*t64 + t2*t75;
        res[25] = t10*t70 + t14*t64 + t4*t75;
        res[26] = t20*t70 - t0*t75 + cth*p_b1*t67;
        res[27] = t78;
        res[28] = t7*t89 - t5*t84;
        res[29] = t20*t89 + t21*t84 - t0*t78;
        res[30] = t12*t90 + t13*t60 + t2*t91;
        res[31] = t10*t90 + t14*t60 + t4*t91;
        res[32] = t63 + t20*t90 - t0*t91;
        res[33] = t92;
        res[34] = t7*t94 - t5*t93;
        res[35] = t20*t94 + t21*t93 - t0*t92;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_S_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double p_ = 0.06458003878966445*p_b2 + 6.295351782085344*p_n4;
        const double q = -0.002491772053764271*p_b1 + 0.1279602611223428*p_b5;
        const double r = 0.12796576659811967*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = q*t17;
        const double t23 = t0*t22;
        const double t24 = r*t19;
        const double t25 = t0*t24;
        const double t26 = q*t7;
        const double t27 = r*t5;
        const double t28 = 47.478951*q;
        const double t29 = -t2*t28 + 62.1941*p_*t12;
        const double t30 = 47.478951*r;
        const double t31 = 62.1941*p_;
        const double t32 = t2*t30 - t13*t31;
        const double t33 = t13*t28 - t12*t30;
        const double t34 = 0.319005*p_;
        const double t35 = p_b2 + t34;
        const double t36 = 0.319005*r;
        const double t37 = p_b3*t12 + t2*t36;
        const double t38 = -t37 + t13*t35;
        const double t39 = p_b1 - 0.319005*q;
        const double t40 = -t39;
        const double t41 = t0*t36;
        const double t42 = t5*t5;
        const double t43 = p_b3 + t15*t41*t5*t5*t5 - 0.319005*t0*t15*t26*t42;
        const double t44 = t36*t42;
        const double t45 = t36 + t44 - 0.319005*q*t5*t7;
        const double t46 = -t45;
        const double t47 = t12*t46 + t13*t40 + t2*t43;
        const double t48 = t7*t7;
        const double t49 = 0.319005*q;
        const double t50 = t48*t49;
        const double t51 = p_b1 + t50 - 0.319005*t27*t7;
        const double t52 = t0*t17;
        const double t53 = t34 - p_b2 + t19*t41 + t49*t52 - t50*t52 + t0*t19*t44;
        const double t54 = t12*t51 + t2*t53;
        const double t55 = -t28*t4 + 62.1941*p_*t10;
        const double t56 = t14*t28 - t10*t30;
        const double t57 = t30*t4 - t14*t31;
        const double t58 = p_b3*t10 + t36*t4;
        const double t59 = -t58 + t14*t35;
        const double t60 = t10*t46 + t14*t40 + t4*t43;
        const double t61 = t10*t51 + t4*t53;
        const double t62 = 47.478951*cth;
        const double t63 = t26*t62 - t27*t62;
        const double t64 = t0*t28 + t20*t31;
        const double t65 = -t0*t30 - t21*t31;
        const double t66 = p_b3*t20;
        const double t67 = t41 - t66 + t21*t35;
        const double t68 = t20*t46 + t21*t40 - t0*t43;
        const double t69 = t20*t51 - t0*t53;
        const double t70 = -t35;
        const double t71 = -t41;
        const double t72 = p_b6 - 0.08269615*t26*t5 + 0.08269615*r*t42;
        const double t73 = p_b5 + 0.08269615*q*t48 - 0.08269615*r*t5*t7;
        const double t74 = -t73;
        const double t75 = t39*t7;
        const double t76 = -t51;
        const double t77 = t45*t7 - t5*t76;
        const double t78 = -t43;
        const double t79 = -t53;
        const double t80 = t7*t78 - t5*t79;
        const double t81 = -t72;
        const double t82 = t7*t81 - t5*t73;
        const double t83 = p_n4 + 7.8209701*p_ + 7.8209701*t23 + 7.8209701*t25 - 0.0063801*t23*t48 + 0.0063801*t25*t42;
        const double t84 = t5*t7;
        const double t85 = -t83;
        const double t86 = t20*t39 - t0*t70;
        const double t87 = t20*t45 + t21*t76 - p_b3*t0;
        const double t88 = t71 + t20*t78 + t21*t79;
        const double t89 = t20*t81 + t21*t73;
        const double t90 = t21*t85 - t0*t72;
        const double t91 = t20*t83 - t0*t74;
        double res[36];
        res[0] = t12*t32 + t13*t29 + t2*t33;
        res[1] = t10*t32 + t14*t29 + t33*t4;
        res[2] = t20*t32 + t21*t29 - t0*t33;
        res[3] = t38;
        res[4] = t47*t7 - t5*t54;
        res[5] = t20*t47 + t21*t54 - t0*t38;
        res[6] = t12*t57 + t13*t55 + t2*t56;
        res[7] = t10*t57 + t14*t55 + t4*t56;
        res[8] = t20*t57 + t21*t55 - t0*t56;
        res[9] = t59;
        res[10] = t60*t7 - t5*t61;
        res[11] = t20*t60 + t21*t61 - t0*t59;
        res[12] = t12*t65 + t13*t64 + t2*t63;
        res[13] = t10*t65 + t14*t64 + t4*t63;
        res[14] = t20*t65 + t21*t64 - t0*t63;
        res[15] = t67;
        res[16] = t68*t7 - t5*t69;
        res[17] = t20*t68 + t21*t69 - t0*t67;
        res[18] = t37 + t13*t70;
        res[19] = t58 + t14*t70;
        res[20] = t66 + t71 + t21*t70;
        res[21] = 0.0;
        res[22] = t7*t72 - t5*t74;
        res[23] = t20*t72 + t21*t74;
        res[24] = t12*t77 + t13*t75 + t2*t80;
        res[25] = t10*t77 + t14*t75 + t4*t80;
        res[26] = t20*t77 - t0*t80 + cth*t39*t48;
        res[27] = t82;
        res[28] = -t83*t84 - t84*t85;
        res[29] = -t0*t82 + cth*t48*t83 - cth*t42*t85;
        res[30] = t12*t87 + t13*t86 + t2*t88;
        res[31] = t10*t87 + t14*t86 + t4*t88;
        res[32] = t20*t87 + t21*t86 - t0*t88;
        res[33] = t89;
        res[34] = t7*t90 - t5*t91;
        res[35] = t20*t90 + t21*t91 - t0*t89;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_D_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double u = -0.002491772053764271*p_b5 + 0.03057001063210009*p_b1;
        const double v = 0.016741181407049766*p_b2 + 0.06458003878966445*p_n4;
        const double w = 0.016078695567585993*p_b3;
        const double q = -0.002491772053764271*p_b1 + 0.1279602611223428*p_b5;
        const double r = 0.12796576659811967*p_b6;
        const double t20 = cth*t5;
        const double t21 = cth*t7;
        const double t22 = 6.22676*fabs(u) + 1.63819;
        const double t23 = cth*cth;
        const double t24 = t22*t23;
        const double t25 = 130.851*fabs(w) + 3.10971;
        const double t26 = 130.851*fabs(v) + 3.10971;
        const double t27 = t13*t25;
        const double t28 = t12*t26;
        const double t29 = t10*t28 + t14*t27 + t1*t24*t3;
        const double t30 = t0*t22;
        const double t31 = t20*t28 + t21*t27 - t2*t30;
        const double t32 = -t30*t4 + t10*t20*t26 + t14*t21*t25;
        const double t33 = t0*t0;
        const double t34 = t5*t5;
        const double t35 = t23*t34;
        const double t36 = t7*t7;
        const double t37 = t23*t36;
        const double t38 = -0.610826*t0;
        const double t39 = 19.3012*fabs(q) + 11.2056;
        const double t40 = 19.3012*fabs(r) + 7.81459;
        const double t41 = t20*t7;
        const double t42 = t39*t41 - t40*t41;
        double res[36];
        res[0] = t24*t1*t1 + t25*t13*t13 + t26*t12*t12;
        res[1] = t29;
        res[2] = t31;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t29;
        res[7] = t24*t3*t3 + t25*t14*t14 + t26*t10*t10;
        res[8] = t32;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t31;
        res[13] = t32;
        res[14] = t22*t33 + t25*t37 + t26*t35;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = 0.610826;
        res[22] = 0.0;
        res[23] = t38;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t34*t40 + t36*t39;
        res[29] = t42;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t38;
        res[34] = t42;
        res[35] = 0.610826*t33 + t35*t39 + t37*t40;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_H_body(const double eta[6], const double p_b[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        remus100_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        const double p_b4 = p_b[3];
        const double p_b5 = p_b[4];
        const double p_b6 = p_b[5];
        res[0] = 0.008039347783792996*p_b3*p_b3 + 0.06398288329905984*p_b6*p_b6 + 0.5*p_b1*(-0.002491772053764271*p_b5 + 0.03057001063210009*p_b1) + 0.5*p_b2*(0.016741181407049766*p_b2 + 0.06458003878966445*p_b4) + 0.5*p_b4*(0.06458003878966445*p_b2 + 6.295351782085344*p_b4) + 0.5*p_b5*(-0.002491772053764271*p_b1 + 0.1279602611223428*p_b5) - 6.2664*cos_phi*cos_theta;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p_b, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_H_inertial(const double eta[6], const double p[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t3;
        double t5;
        remus100_analysis_sincos_(phi, &t3, &t5);
        const double psi = eta[5];
        double t2;
        double t1;
        remus100_analysis_sincos_(psi, &t2, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        res[0] = 0.008039347783792996*p_b3*p_b3 + 0.06398288329905984*p_b6*p_b6 + 0.5*p_b1*(-0.002491772053764271*p_b5 + 0.03057001063210009*p_b1) + 0.5*p_b2*(0.016741181407049766*p_b2 + 0.06458003878966445*p_n4) + 0.5*p_b5*(-0.002491772053764271*p_b1 + 0.1279602611223428*p_b5) + 0.5*p_n4*(0.06458003878966445*p_b2 + 6.295351782085344*p_n4) - 6.2664*cth*t5;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        remus100_analysis_zero_(out, 12u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 12u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t7;
        double t10;
        remus100_analysis_sincos_(phi, &t7, &t10);
        const double psi = eta[5];
        double t4;
        double t2;
        remus100_analysis_sincos_(psi, &t4, &t2);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 12u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) && remus100_analysis_finite_(tau, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t24 = t22*t7;
        const double p_n4 = p[3];
        const double p_n5 = p[4];
        const double t25 = p_n5*t10 + t23*t7 + p_n4*t0*t24;
        const double t26 = t0*t10;
        const double t27 = t10*t23 - p_n5*t7 + p_n4*t22*t26;
        const double u = -0.002491772053764271*t25 + 0.03057001063210009*t6;
        const double v = 0.016741181407049766*t17 + 0.06458003878966445*p_n4;
        const double w = 0.016078695567585993*t21;
        const double p_ = 0.06458003878966445*t17 + 6.295351782085344*p_n4;
        const double q = -0.002491772053764271*t6 + 0.1279602611223428*t25;
        const double r = 0.12796576659811967*t27;
        const double x_dot = t16*v + t18*w + t3*u;
        const double y_dot = t13*v + t20*w + t5*u;
        const double t28 = cth*t7;
        const double t29 = cth*t10;
        const double z_dot = t28*v + t29*w - t0*u;
        const double t30 = q*t24;
        const double t31 = r*t10;
        const double t32 = t22*t31;
        const double phi_dot = p_ + t0*t30 + t0*t32;
        const double t33 = r*t7;
        const double theta_dot = -t33 + q*t10;
        const double psi_dot = t30 + t32;
        const double t34 = 6.22676*fabs(u) + 1.63819;
        const double t35 = cth*cth;
        const double t36 = t34*t35;
        const double t37 = 130.851*fabs(w) + 3.10971;
        const double t38 = 130.851*fabs(v) + 3.10971;
        const double t39 = t0*t34;
        const double t40 = t18*t37;
        const double t41 = t16*t38;
        const double t42 = t28*t41 + t29*t40 - t3*t39;
        const double t43 = t13*t41 + t20*t40 + t2*t36*t4;
        const double t44 = 62.1941*w;
        const double t45 = t16*t44;
        const double t46 = -62.1941*v + 0.63801*p_;
        const double t47 = -t46;
        const double t48 = t45 - t18*t47;
        const double t49 = -t16;
        const double t50 = t17*t18 + t21*t49;
        const double t51 = 0.63801*q + 32.763802*u;
        const double t52 = t16*t51 + t3*t46;
        const double t53 = -t51;
        const double t54 = t18*t53 + t3*t44;
        const double t55 = t0*t6;
        const double t56 = cth*t21;
        const double t57 = cth*t17;
        const double t58 = t11*t56 + t15*t57 - t2*t55;
        const double t59 = cth*t6;
        const double t60 = t4*t59;
        const double t61 = t19*t21;
        const double t62 = -t13;
        const double t63 = t17*t62;
        const double t64 = -t39*t5 + t13*t28*t38 + t20*t29*t37;
        const double t65 = t13*t44;
        const double t66 = t65 - t20*t47;
        const double t67 = t17*t20 + t21*t62;
        const double t68 = t13*t51 + t46*t5;
        const double t69 = t20*t53 + t44*t5;
        const double t70 = t12*t57 + t14*t56 - t4*t55;
        const double t71 = t16*t17 + t18*t21 + t2*t59;
        const double t72 = t0*t0;
        const double t73 = t7*t7;
        const double t74 = t10*t10;
        const double t75 = t29*t53 - t0*t44;
        const double t76 = t28*t44;
        const double t77 = t76 - cth*t10*t47;
        const double t78 = -t77;
        const double t79 = t28*t51 - t0*t46;
        const double t80 = t28*t75 + t29*t79 - t0*t78;
        const double t81 = t17*t29 - t21*t28;
        const double t82 = t0*t7;
        const double t83 = t59 + t17*t82 + t21*t26;
        const double t84 = 7.81459*t31;
        const double t85 = 0.63801*u + 7.8273502*q;
        const double t86 = -t85;
        const double t87 = t25*t7;
        const double t88 = t10*t27;
        const double t89 = 7.81459*cth*t33;
        const double t90 = 0.610826*t0;
        const double t91 = t25*t29 - t27*t28;
        const double t92 = cth*p_n1;
        const double t93 = cth*p_n2;
        const double t94 = 1.0/t35;
        const double t95 = p_n6*t94;
        const double t96 = p_n4*(t72*t94 + 1.0);
        const double t97 = -0.63801*v + 0.1653923*p_;
        const double t98 = -t97;
        const double t99 = 19.3012*fabs(q) + 11.2056;
        const double t100 = t10*t99 - t7*t98;
        const double t101 = 19.3012*fabs(r) + 7.81459;
        const double t102 = t10*t97 - t101*t7;
        const double t103 = t84 + t7*t85;
        const double t104 = cth*p_n4 + t0*t87 + t0*t88;
        const double t105 = -t10*t44 - t47*t7;
        const double t106 = t10*t51;
        const double t107 = t53*t7;
        const double t108 = t89 + t90 - cth*t10*t85;
        const double t109 = t28*t99 + t29*t98 - 7.81459*r*t0;
        const double t110 = t101*t29 + t28*t97 - t0*t86;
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
        res[6] = t16*tau2 + t18*tau3 - phi_dot*(-t48 - t50) - psi_dot*(t60 - t61 - t63 + t0*t48 + t28*t54 + t29*t52) - t42*z_dot - t43*y_dot - theta_dot*(-t58 + t10*t54 - t52*t7) - x_dot*(t36*t2*t2 + t37*t18*t18 + t38*t16*t16) + cth*t2*tau1;
        res[7] = t13*tau2 + t20*tau3 - phi_dot*(-t66 - t67) - psi_dot*(-t71 + t0*t66 + cth*t10*t68 + cth*t69*t7) - t43*x_dot - t64*z_dot - theta_dot*(-t70 + t10*t69 - t68*t7) - y_dot*(t36*t4*t4 + t37*t20*t20 + t38*t13*t13) + cth*t4*tau1;
        res[8] = -phi_dot*(-t77 - t81) - psi_dot*t80 - t0*tau1 - t42*x_dot - t64*y_dot - theta_dot*(t83 + t10*t75 - t7*t79) - z_dot*(t34*t72 + t35*t37*t74 + t35*t38*t73) + cth*t10*tau3 + cth*t7*tau2;
        const double tau4 = tau[3];
        res[9] = tau4 - 0.610826*phi_dot - 6.2664*t28 + r*t25 - psi_dot*(t89 + t91 - t90 + t29*t86) - q*t27 - t21*v - theta_dot*(t84 - t87 - t88 - t7*t86) - w*(-t9 + p_n1*t49 + p_n2*t62) - x_dot*(t45 + t50 + t18*t46) - y_dot*(t65 + t67 + t20*t46) - z_dot*(t76 + t81 + t29*t46);
        const double tau5 = tau[4];
        const double tau6 = tau[5];
        res[10] = -6.2664*t26 + t10*tau5 - phi_dot*(t87 + t88 - t103) - psi_dot*(-t104 + t0*t103 + cth*t10*t102 + cth*t100*t7) - q*(t7*t96 + t82*t95) - r*(t10*t96 + t26*t95) - t7*tau6 - theta_dot*(t10*t100 - t102*t7) - u*(-t8 - p_n1*t0*t2 - p_n2*t0*t4) - v*(t12*t93 + t15*t92 - t1*t7) - w*(t11*t92 + t14*t93 - t1*t10) - x_dot*(t58 + t105*t3 + t106*t18 - t107*t16) - y_dot*(t70 + t105*t5 + t106*t20 - t107*t13) - z_dot*(-t83 - t0*t105 + cth*t51*t74 - cth*t53*t73);
        res[11] = -phi_dot*(-t108 - t91) - psi_dot*(t0*t108 + t109*t28 + t110*t29) - t0*tau4 - t80*z_dot - theta_dot*(t104 + t10*t109 - t110*t7) - u*(-p_n1*t5 + cth*p_n2*t2) - v*(p_n1*t62 + p_n2*t16) - w*(p_n1*t19 + p_n2*t18) - x_dot*(t61 + t63 - t60 + t16*t75 + t18*t79 + t3*t78) - y_dot*(t71 + t13*t75 + t20*t79 + t5*t78) + cth*t10*tau6 + cth*t7*tau5;
        if (!remus100_analysis_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 12u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) && remus100_analysis_finite_(tau, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 12u);
    }
    return REMUS100_OK;
}
