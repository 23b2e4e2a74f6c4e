/*
 * cybership2.c: cybership2 (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void cybership2_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void cybership2_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int cybership2_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of cybership2_sincos_ */
static const double cybership2_sincos_table_[64][2] = {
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
static inline void cybership2_sincos_(double x, double *s, double *c)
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
        const double *t = cybership2_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two doubles, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain double.
 * Sums by Knuth's TwoSum and Dekker's FastTwoSum; products by Dekker's TwoProduct, each factor split by
 * masking the low 27 bits of its significand (no multiplication, so a fused multiply-add cannot change
 * the split, and nothing overflows in it; the union reinterprets the bits, C99 6.5.2.3). Each operation is
 * printed in place: the routines call nothing but libm.
 */


/* nu = M^-1 p_b, rounded once */
static void cybership2_dw_minv_(const double p[3], double nu[3])
{
    double h[3];
    double l[3];
    int i;
    for (i = 0; i < 3; ++i) {
        h[i] = p[i];
        l[i] = 0.0;
    }
    union { double v; uint64_t u; } w1_m;
    w1_m.v = h[0];
    w1_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w1_1 = w1_m.v;
    const double w1_2 = h[0] - w1_1;
    const double x1_0 = w1_1;
    const double x2_0 = w1_2;
    union { double v; uint64_t u; } w2_m;
    w2_m.v = h[1];
    w2_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w2_1 = w2_m.v;
    const double w2_2 = h[1] - w2_1;
    const double x1_1 = w2_1;
    const double x2_1 = w2_2;
    union { double v; uint64_t u; } w3_m;
    w3_m.v = h[2];
    w3_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w3_1 = w3_m.v;
    const double w3_2 = h[2] - w3_1;
    const double x1_2 = w3_1;
    const double x2_2 = w3_2;
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.03875968992248062 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.03875968977808952) * x1_0 - pr) + (0.03875968977808952) * x2_0) + (1.4439109630171032e-10) * x1_0) + (1.4439109630171032e-10) * x2_0) + ((5.378987522408704e-19) * h[0] + (0.03875968992248062) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.029970871937276104 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.02997087175026536) * x1_1 - pr) + (0.02997087175026536) * x2_1) + (1.870107436963142e-10) * x1_1) + (1.870107436963142e-10) * x2_1) + ((-2.56902784163238e-19) * h[1] + (0.029970871937276104) * l[1]));
            s = t;
        }
        {
            const double pr = -0.011888446729934502 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.01188844651915133) * x1_2 - pr) + (-0.01188844651915133) * x2_2) + (-2.1078317216649545e-10) * x1_2) + (-2.1078317216649545e-10) * x2_2) + ((7.478733595442009e-19) * h[2] + (-0.011888446729934502) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = -0.011888446729934502 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.01188844651915133) * x1_1 - pr) + (-0.01188844651915133) * x2_1) + (-2.1078317216649545e-10) * x1_1) + (-2.1078317216649545e-10) * x2_1) + ((7.478733595442009e-19) * h[1] + (-0.011888446729934502) * l[1]));
            s = t;
        }
        {
            const double pr = 0.3670346177126289 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.3670346140861511) * x1_2 - pr) + (0.3670346140861511) * x2_2) + (3.626477784735016e-09) * x1_2) + (3.626477784735016e-09) * x2_2) + ((1.7824103375875e-17) * h[2] + (0.3670346177126289) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

int cybership2_J(const double eta[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        double res[9];
        res[0] = t0;
        res[1] = -t1;
        res[2] = 0.0;
        res[3] = t1;
        res[4] = t0;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 1.0;
        if (!cybership2_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(out, 9u);
            return cybership2_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_mass_matrix(double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    {
        out[0] = 25.8;
        out[1] = 0.0;
        out[2] = 0.0;
        out[3] = 0.0;
        out[4] = 33.8;
        out[5] = 1.0948;
        out[6] = 0.0;
        out[7] = 1.0948;
        out[8] = 2.7599998;
    }
    return CYBERSHIP2_OK;
}

int cybership2_coriolis(const double nu[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    {
        const double v = nu[1];
        const double r = nu[2];
        const double t0 = 33.8*v + 1.0948*r;
        const double u = nu[0];
        const double t1 = 25.8*u;
        double res[9];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = -t0;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = t1;
        res[6] = t0;
        res[7] = -t1;
        res[8] = 0.0;
        if (!cybership2_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(out, 9u);
            return cybership2_finite_(nu, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_damping(const double nu[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    {
        const double r = nu[2];
        const double t0 = fabs(r);
        const double v = nu[1];
        const double t1 = fabs(v);
        double res[9];
        const double u = nu[0];
        res[0] = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = 0.0;
        res[4] = 0.805*t0 + 36.47287*t1 + 0.88965;
        res[5] = 3.45*t0 + 0.845*t1 + 7.25;
        res[6] = 0.0;
        res[7] = -3.95645*t1 - 0.13*t0 - 0.0313;
        res[8] = 0.08*t1 + 0.75*t0 + 1.9;
        if (!cybership2_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(out, 9u);
            return cybership2_finite_(nu, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_restoring(const double eta[3], double out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        double res[3];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        if (!cybership2_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(out, 3u);
            return cybership2_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(out, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f_body(const double eta[3], const double p_b[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        cybership2_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        double nu_dw[3];
        cybership2_dw_minv_(p_b, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        const double t2 = fabs(r);
        const double t3 = fabs(v);
        double res[6];
        res[0] = t0*u - t1*v;
        res[1] = t0*v + t1*u;
        res[2] = r;
        const double p_b2 = p_b[1];
        const double tau1 = tau[0];
        res[3] = tau1 + p_b2*r - u*(1.32742*fabs(u) + 5.86643*u*u + 0.72253);
        const double p_b1 = p_b[0];
        const double tau2 = tau[1];
        res[4] = tau2 - r*(p_b1 + 3.45*t2 + 0.845*t3 + 7.25) - v*(0.805*t2 + 36.47287*t3 + 0.88965);
        const double tau3 = tau[2];
        res[5] = tau3 - p_b2*u - r*(0.08*t3 + 0.75*t2 + 1.9) - v*(-p_b1 - 3.95645*t3 - 0.13*t2 - 0.0313);
        if (!cybership2_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(out, 6u);
            return cybership2_finite_(eta, 3u) && cybership2_finite_(p_b, 3u) && cybership2_finite_(tau, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(out, res, 6u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_body(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const cybership2_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double nu_r1 = t0*v_ref1 + t1*v_ref2;
        const double nu_r2 = t0*v_ref2 - t1*v_ref1;
        const double u = nu[0];
        const double v = nu[1];
        const double eta_dot_m1 = t0*u - t1*v;
        const double eta_dot_m2 = t0*v + t1*u;
        const double e_dot1 = eta_dot_m1 - eta_d_dot1;
        const double e_dot2 = eta_dot_m2 - eta_d_dot2;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t2 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t3 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double nu_r_dot1 = nu_r2*r + t0*t2 + t1*t3;
        const double nu_r_dot2 = t0*t3 - nu_r1*r - t1*t2;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const double p_m1 = 25.8*u;
        const double p_m2 = 33.8*v + 1.0948*r;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        const double tau_fb1 = t0*w_fb1 + t1*w_fb2;
        const double tau_fb2 = t0*w_fb2 - t1*w_fb1;
        const double t4 = u - nu_r1;
        const double t5 = v - nu_r2;
        const double t6 = r - v_ref3;
        const double t7 = fabs(r);
        const double t8 = fabs(v);
        double res[3];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 25.8*nu_r_dot1 + nu_r1*(1.32742*fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3;
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 + 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t7 + 36.47287*t8 + 0.88965) + v_ref3*(p_m1 + 3.45*t7 + 0.845*t8 + 7.25) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6;
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        res[2] = w_fb3 + 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645*t8 - 0.13*t7 - 0.0313) + v_ref3*(0.08*t8 + 0.75*t7 + 1.9) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6;
        if (!cybership2_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(tau, 3u);
            return cybership2_finite_(eta, 3u) && cybership2_finite_(nu, 3u) && cybership2_finite_(eta_d, 3u) && cybership2_finite_(eta_d_dot, 3u) && cybership2_finite_(eta_d_ddot, 3u) && cybership2_finite_(gains->Lambda, 9u) && cybership2_finite_(gains->Pi, 9u) && cybership2_finite_(gains->Kd, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(tau, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_inertial(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const cybership2_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double u = nu[0];
        const double v = nu[1];
        const double x_dot = t0*u - t1*v;
        const double y_dot = t0*v + t1*u;
        const double t2 = -x_dot;
        const double e_dot1 = -eta_d_dot1 - t2;
        const double t3 = -y_dot;
        const double e_dot2 = -eta_d_dot2 - t3;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double nu_r1 = t0*v_ref1 + t1*v_ref2;
        const double nu_r2 = t0*v_ref2 - t1*v_ref1;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5;
        const double nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const double t6 = 33.8*v + 1.0948*r;
        const double t7 = -t2 - v_ref1;
        const double t8 = -t3 - v_ref2;
        const double t9 = r - v_ref3;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        const double t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        const double t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const double t12 = fabs(r);
        const double t13 = fabs(v);
        const double t14 = 25.8*u;
        double res[3];
        res[0] = 25.8*nu_r_dot1 + nu_r1*(1.32742*fabs(u) + 5.86643*u*u + 0.72253) + t0*t10 + t1*t11 - t6*v_ref3;
        res[1] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t12 + 36.47287*t13 + 0.88965) + t0*t11 + v_ref3*(t14 + 3.45*t12 + 0.845*t13 + 7.25) - t1*t10;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        res[2] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t6 + nu_r2*(-t14 - 3.95645*t13 - 0.13*t12 - 0.0313) + v_ref3*(0.08*t13 + 0.75*t12 + 1.9) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        if (!cybership2_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(tau, 3u);
            return cybership2_finite_(eta, 3u) && cybership2_finite_(nu, 3u) && cybership2_finite_(eta_d, 3u) && cybership2_finite_(eta_d_dot, 3u) && cybership2_finite_(eta_d_ddot, 3u) && cybership2_finite_(gains->Lambda, 9u) && cybership2_finite_(gains->Pi, 9u) && cybership2_finite_(gains->Kd, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(tau, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_body_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const cybership2_integral_gains_t *gains, double tau[3], double z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            cybership2_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            cybership2_zero_(z_dot, 3u);
        }
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        cybership2_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(tau, 3u);
        cybership2_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double nu_r1 = t0*v_ref1 + t1*v_ref2;
        const double nu_r2 = t0*v_ref2 - t1*v_ref1;
        const double v = nu[1];
        const double t2 = t1*v;
        const double u = nu[0];
        const double eta_dot_m1 = -t2 + t0*u;
        const double t3 = t0*v + t1*u;
        const double e_dot1 = eta_dot_m1 - eta_d_dot1;
        const double e_dot2 = t3 - eta_d_dot2;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5;
        const double nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const double p_m1 = 25.8*u;
        const double p_m2 = 33.8*v + 1.0948*r;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        const double tau_fb1 = t0*w_fb1 + t1*w_fb2;
        const double tau_fb2 = t0*w_fb2 - t1*w_fb1;
        const double t6 = u - nu_r1;
        const double t7 = v - nu_r2;
        const double t8 = r - v_ref3;
        const double z1 = z[0];
        const double z2 = z[1];
        const double z3 = z[2];
        const double Ki_11 = gains->Ki[0];
        const double Ki_12 = gains->Ki[1];
        const double Ki_13 = gains->Ki[2];
        const double t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3;
        const double Ki_21 = gains->Ki[3];
        const double Ki_22 = gains->Ki[4];
        const double Ki_23 = gains->Ki[5];
        const double t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3;
        const double t11 = fabs(r);
        const double t12 = fabs(v);
        double res[6];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 25.8*nu_r_dot1 + nu_r1*(1.32742*fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10;
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 + 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t11 + 36.47287*t12 + 0.88965) + t1*t9 + v_ref3*(p_m1 + 3.45*t11 + 0.845*t12 + 7.25) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10;
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        const double Ki_31 = gains->Ki[6];
        const double Ki_32 = gains->Ki[7];
        const double Ki_33 = gains->Ki[8];
        res[2] = w_fb3 + 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645*t12 - 0.13*t11 - 0.0313) + v_ref3*(0.08*t12 + 0.75*t11 + 1.9) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r - v_ref3;
        if (!cybership2_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(tau, 3u);
            cybership2_zero_(z_dot, 3u);
            return cybership2_finite_(eta, 3u) && cybership2_finite_(nu, 3u) && cybership2_finite_(eta_d, 3u) && cybership2_finite_(eta_d_dot, 3u) && cybership2_finite_(eta_d_ddot, 3u) && cybership2_finite_(z, 3u) && cybership2_finite_(gains->Lambda, 9u) && cybership2_finite_(gains->Pi, 9u) && cybership2_finite_(gains->Kd, 9u) && cybership2_finite_(gains->Ki, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(tau, res, 3u);
        cybership2_copy_(z_dot, res + 3, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_inertial_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const cybership2_integral_gains_t *gains, double tau[3], double z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            cybership2_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            cybership2_zero_(z_dot, 3u);
        }
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        cybership2_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(tau, 3u);
        cybership2_zero_(z_dot, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        cybership2_sincos_(psi, &t1, &t0);
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double v = nu[1];
        const double t2 = t1*v;
        const double u = nu[0];
        const double x_dot = -t2 + t0*u;
        const double t3 = t0*v + t1*u;
        const double t4 = -x_dot;
        const double e_dot1 = -eta_d_dot1 - t4;
        const double t5 = -t3;
        const double e_dot2 = -eta_d_dot2 - t5;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double nu_r1 = t0*v_ref1 + t1*v_ref2;
        const double nu_r2 = t0*v_ref2 - t1*v_ref1;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t6 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t7 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double nu_r_dot1 = nu_r2*r + t0*t6 + t1*t7;
        const double nu_r_dot2 = t0*t7 - nu_r1*r - t1*t6;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const double t8 = 33.8*v + 1.0948*r;
        const double z1 = z[0];
        const double z2 = z[1];
        const double z3 = z[2];
        const double Ki_11 = gains->Ki[0];
        const double Ki_12 = gains->Ki[1];
        const double Ki_13 = gains->Ki[2];
        const double t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3;
        const double Ki_21 = gains->Ki[3];
        const double Ki_22 = gains->Ki[4];
        const double Ki_23 = gains->Ki[5];
        const double t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3;
        const double t11 = -t4 - v_ref1;
        const double t12 = -t5 - v_ref2;
        const double t13 = -v_ref3;
        const double t14 = r + t13;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        const double t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3;
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        const double t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3;
        const double t17 = fabs(r);
        const double t18 = fabs(v);
        const double t19 = 25.8*u;
        double res[6];
        res[0] = 25.8*nu_r_dot1 + nu_r1*(1.32742*fabs(u) + 5.86643*u*u + 0.72253) + t0*t15 + t1*t16 - t0*t9 - t1*t10 - t8*v_ref3;
        res[1] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t17 + 36.47287*t18 + 0.88965) + t0*t16 + t1*t9 + v_ref3*(t19 + 3.45*t17 + 0.845*t18 + 7.25) - t0*t10 - t1*t15;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        const double Ki_31 = gains->Ki[6];
        const double Ki_32 = gains->Ki[7];
        const double Ki_33 = gains->Ki[8];
        res[2] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t8 + nu_r2*(-t19 - 3.95645*t18 - 0.13*t17 - 0.0313) + v_ref3*(0.08*t18 + 0.75*t17 + 1.9) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r + t13;
        if (!cybership2_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_zero_(tau, 3u);
            cybership2_zero_(z_dot, 3u);
            return cybership2_finite_(eta, 3u) && cybership2_finite_(nu, 3u) && cybership2_finite_(eta_d, 3u) && cybership2_finite_(eta_d_dot, 3u) && cybership2_finite_(eta_d_ddot, 3u) && cybership2_finite_(z, 3u) && cybership2_finite_(gains->Lambda, 9u) && cybership2_finite_(gains->Pi, 9u) && cybership2_finite_(gains->Kd, 9u) && cybership2_finite_(gains->Ki, 9u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_copy_(tau, res, 3u);
        cybership2_copy_(z_dot, res + 3, 3u);
    }
    return CYBERSHIP2_OK;
}

/* ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle wrapped to [-pi, pi); from a wrapped state and a
 * step of less than a turn exact, the rounded x moved by whole turns of the rounded 2 pi (docs/codegen.md) */
static double cybership2_wrap_(double x)
{
    return x - 6.283185307179586 * floor((x + 3.141592653589793) * 0.15915494309189535);
}

int cybership2_reference_init(cybership2_reference_t *state, const double eta[3])
{
    size_t i;
    if (state == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || !cybership2_finite_(eta, 3u)) {
        cybership2_zero_(state->eta_d, 3u);
        cybership2_zero_(state->eta_d_dot, 3u);
        cybership2_zero_(state->eta_d_ddot, 3u);
        return eta == NULL ? CYBERSHIP2_ERR_NULL : CYBERSHIP2_ERR_NONFINITE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0;
        state->eta_d_ddot[i] = 0.0;
    }
    state->eta_d[2] = cybership2_wrap_(state->eta_d[2]);
    return CYBERSHIP2_OK;
}

static void cybership2_zero3_(double *a, double *b, double *c)
{
    if (a != NULL) {
        cybership2_zero_(a, 3u);
    }
    if (b != NULL) {
        cybership2_zero_(b, 3u);
    }
    if (c != NULL) {
        cybership2_zero_(c, 3u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void cybership2_reference_dof_(double x0, double v0, double a0, double r, double dt, double w, double zeta, double vmax,
    double amax, int angular, double *x, double *v, double *a)
{
    const double k = 2.0 * zeta + 1.0;
    double e = r - x0;
    double jerk;
    double a1;
    double x1;
    double lo = -amax;
    double hi = amax;
    double bound;
    if (angular) {
        /* ssa(r - x0) = (r - 2 pi k) - x0, k = floor((r - x0 + pi) / (2 pi)): the turns come off r before x0 does, so
         * a setpoint whole turns from x0 gives the small difference without the rounding of r - x0 (docs/codegen.md) */
        e = (r - 6.283185307179586 * floor((e + 3.141592653589793) * 0.15915494309189535)) - x0;
    }
    jerk = w * w * w * e - k * w * w * v0 - k * w * a0;
    a1 = a0 + jerk * dt;
    /* |a1| <= amax, and v1 = v0 + (a0 + a1) dt / 2 can reach the velocity limit with zero acceleration
     * within the next step: |a1| <= 2 (vmax -+ v1) / dt, that is a1 within these bounds */
    bound = -(vmax + v0) / dt - a0 / 2.0;
    if (bound > lo) {
        lo = bound;
    }
    bound = (vmax - v0) / dt - a0 / 2.0;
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
    x1 = x0 + (v0 + (a0 / 2.0 + jerk * dt / 6.0) * dt) * dt;
    if (angular) {
        x1 = cybership2_wrap_(x1); /* the new angle wrapped: the state keeps its angles in [-pi, pi) */
    }
    *x = x1;
    *v = v0 + (a0 + jerk * dt / 2.0) * dt;
    *a = a1;
}

int cybership2_reference_step(cybership2_reference_t *state, const double setpoint[3], double dt, double eta_d[3],
    double eta_d_dot[3], double eta_d_ddot[3])
{
    double x[3];
    double v[3];
    double a[3];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!isfinite(dt) || !cybership2_finite_(setpoint, 3u) || !cybership2_finite_(state->eta_d, 3u)
        || !cybership2_finite_(state->eta_d_dot, 3u) || !cybership2_finite_(state->eta_d_ddot, 3u)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    if (!(dt > 0.0 && dt <= CYBERSHIP2_REFERENCE_DT_MAX)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_DOMAIN;
    }
    cybership2_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.25, 1.0,
        1.0, 0.25, 0, &x[0], &v[0], &a[0]);
    cybership2_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.25, 1.0,
        1.0, 0.25, 0, &x[1], &v[1], &a[1]);
    cybership2_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.25, 1.0,
        1.0, 0.25, 1, &x[2], &v[2], &a[2]);
    if (!cybership2_finite_(x, 3u) || !cybership2_finite_(v, 3u) || !cybership2_finite_(a, 3u)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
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
