/*
 * supply.c: supply (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: supply.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "supply.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void supply_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void supply_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int supply_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of supply_sincos_ */
static const double supply_sincos_table_[64][2] = {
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
static inline void supply_sincos_(double x, double *s, double *c)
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
        const double *t = supply_sincos_table_[(unsigned int)k & 63u];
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
static void supply_dw_minv_(const double p[3], double nu[3])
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
            const double pr = 1.4783277156880138e-07 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.4783276824914537e-07) * x1_0 - pr) + (1.4783276824914537e-07) * x2_0) + (3.3196560044348284e-15) * x1_0) + (3.3196560044348284e-15) * x2_0) + ((-6.830834117685136e-24) * h[0] + (1.4783277156880138e-07) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 9.024192461875964e-08 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.024192415552079e-08) * x1_1 - pr) + (9.024192415552079e-08) * x2_1) + (4.63238851312249e-16) * x1_1) + (4.63238851312249e-16) * x2_1) + ((6.708947640938147e-25) * h[1] + (9.024192461875964e-08) * l[1]));
            s = t;
        }
        {
            const double pr = 6.894383850705578e-10 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.894383813849103e-10) * x1_2 - pr) + (6.894383813849103e-10) * x2_2) + (3.685647458849329e-18) * x1_2) + (3.685647458849329e-18) * x2_2) + ((5.117305051597645e-26) * h[2] + (6.894383850705578e-10) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 6.894383850705578e-10 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.894383813849103e-10) * x1_1 - pr) + (6.894383813849103e-10) * x2_1) + (3.685647458849329e-18) * x1_1) + (3.685647458849329e-18) * x2_1) + ((5.117305051597645e-26) * h[1] + (6.894383850705578e-10) * l[1]));
            s = t;
        }
        {
            const double pr = 2.2986630320964362e-10 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2986630307531009e-10) * x1_2 - pr) + (2.2986630307531009e-10) * x2_2) + (1.3433353694254642e-19) * x1_2) + (1.3433353694254642e-19) * x2_2) + ((7.9316276240300315e-28) * h[2] + (2.2986630320964362e-10) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

int supply_J(const double eta[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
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
        if (!supply_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(out, 9u);
            return supply_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_mass_matrix(double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    {
        out[0] = 6764400.0;
        out[1] = 0.0;
        out[2] = 0.0;
        out[3] = 0.0;
        out[4] = 11341200.0;
        out[5] = -34015680.0;
        out[6] = 0.0;
        out[7] = -34015680.0;
        out[8] = 4452378192.0;
    }
    return SUPPLY_OK;
}

int supply_coriolis(const double nu[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (nu == NULL) {
        supply_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    {
        const double v = nu[1];
        const double r = nu[2];
        const double t0 = -11341200.0*v + 34015680.0*r;
        const double u = nu[0];
        const double t1 = 6764400.0*u;
        double res[9];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = t0;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = t1;
        res[6] = -t0;
        res[7] = -t1;
        res[8] = 0.0;
        if (!supply_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(out, 9u);
            return supply_finite_(nu, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_damping(const double nu[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (nu == NULL) {
        supply_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(nu, 3u)) {
        supply_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        double res[9];
        res[0] = 77071.05;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = 0.0;
        res[4] = 254678.93;
        res[5] = -2034159.13;
        res[6] = 0.0;
        res[7] = -672584.87;
        res[8] = 385007267.62;
        if (!supply_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(out, 9u);
            return supply_finite_(nu, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_restoring(const double eta[3], double out[3])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_zero_(out, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        double res[3];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        if (!supply_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(out, 3u);
            return supply_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(out, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f_body(const double eta[3], const double p_b[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        supply_zero_(out, 6u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
        double nu_dw[3];
        supply_dw_minv_(p_b, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        double res[6];
        res[0] = t0*u - t1*v;
        res[1] = t0*v + t1*u;
        res[2] = r;
        const double p_b2 = p_b[1];
        const double tau1 = tau[0];
        res[3] = tau1 - 77071.05*u + p_b2*r;
        const double p_b1 = p_b[0];
        const double tau2 = tau[1];
        res[4] = tau2 - 254678.93*v - r*(p_b1 - 2034159.13);
        const double tau3 = tau[2];
        res[5] = tau3 - 385007267.62*r - p_b2*u - v*(-p_b1 - 672584.87);
        if (!supply_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(out, 6u);
            return supply_finite_(eta, 3u) && supply_finite_(p_b, 3u) && supply_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}

int supply_tau_body(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        supply_zero_(tau, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(tau, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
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
        const double p_m1 = 6764400.0*u;
        const double p_m2 = -34015680.0*r + 11341200.0*v;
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
        double res[3];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 6764400.0*nu_r_dot1 + 77071.05*nu_r1 - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3;
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 - 34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + v_ref3*(p_m1 - 2034159.13) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6;
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        res[2] = w_fb3 - 34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.87) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6;
        if (!supply_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(tau, 3u);
            return supply_finite_(eta, 3u) && supply_finite_(nu, 3u) && supply_finite_(eta_d, 3u) && supply_finite_(eta_d_dot, 3u) && supply_finite_(eta_d_ddot, 3u) && supply_finite_(gains->Lambda, 9u) && supply_finite_(gains->Pi, 9u) && supply_finite_(gains->Kd, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(tau, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_tau_inertial(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        supply_zero_(tau, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(tau, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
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
        const double t6 = -11341200.0*v + 34015680.0*r;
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
        const double t12 = 6764400.0*u;
        double res[3];
        res[0] = 6764400.0*nu_r_dot1 + 77071.05*nu_r1 + t0*t10 + t1*t11 + t6*v_ref3;
        res[1] = -34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t0*t11 + v_ref3*(t12 - 2034159.13) - t1*t10;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        res[2] = -34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r2*(-t12 - 672584.87) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t6;
        if (!supply_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(tau, 3u);
            return supply_finite_(eta, 3u) && supply_finite_(nu, 3u) && supply_finite_(eta_d, 3u) && supply_finite_(eta_d_dot, 3u) && supply_finite_(eta_d_ddot, 3u) && supply_finite_(gains->Lambda, 9u) && supply_finite_(gains->Pi, 9u) && supply_finite_(gains->Kd, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(tau, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_tau_body_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const supply_integral_gains_t *gains, double tau[3], double z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            supply_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            supply_zero_(z_dot, 3u);
        }
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        supply_zero_(tau, 3u);
        supply_zero_(z_dot, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(tau, 3u);
        supply_zero_(z_dot, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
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
        const double p_m1 = 6764400.0*u;
        const double p_m2 = -34015680.0*r + 11341200.0*v;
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
        double res[6];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        res[0] = tau_fb1 + 6764400.0*nu_r_dot1 + 77071.05*nu_r1 - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10;
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        res[1] = tau_fb2 - 34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t1*t9 + v_ref3*(p_m1 - 2034159.13) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10;
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        const double Ki_31 = gains->Ki[6];
        const double Ki_32 = gains->Ki[7];
        const double Ki_33 = gains->Ki[8];
        res[2] = w_fb3 - 34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.87) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r - v_ref3;
        if (!supply_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(tau, 3u);
            supply_zero_(z_dot, 3u);
            return supply_finite_(eta, 3u) && supply_finite_(nu, 3u) && supply_finite_(eta_d, 3u) && supply_finite_(eta_d_dot, 3u) && supply_finite_(eta_d_ddot, 3u) && supply_finite_(z, 3u) && supply_finite_(gains->Lambda, 9u) && supply_finite_(gains->Pi, 9u) && supply_finite_(gains->Kd, 9u) && supply_finite_(gains->Ki, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(tau, res, 3u);
        supply_copy_(z_dot, res + 3, 3u);
    }
    return SUPPLY_OK;
}

int supply_tau_inertial_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const supply_integral_gains_t *gains, double tau[3], double z_dot[3])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            supply_zero_(tau, 3u);
        }
        if (z_dot != NULL) {
            supply_zero_(z_dot, 3u);
        }
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        supply_zero_(tau, 3u);
        supply_zero_(z_dot, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_finite_(eta, 3u)) {
        supply_zero_(tau, 3u);
        supply_zero_(z_dot, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_sincos_(psi, &t1, &t0);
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
        const double t8 = -11341200.0*v + 34015680.0*r;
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
        const double t17 = 6764400.0*u;
        double res[6];
        res[0] = 6764400.0*nu_r_dot1 + 77071.05*nu_r1 + t0*t15 + t1*t16 + t8*v_ref3 - t0*t9 - t1*t10;
        res[1] = -34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t0*t16 + t1*t9 + v_ref3*(t17 - 2034159.13) - t0*t10 - t1*t15;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        const double Ki_31 = gains->Ki[6];
        const double Ki_32 = gains->Ki[7];
        const double Ki_33 = gains->Ki[8];
        res[2] = -34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r2*(-t17 - 672584.87) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t8;
        res[3] = -t2 - v_ref1 + t0*u;
        res[4] = t3 - v_ref2;
        res[5] = r + t13;
        if (!supply_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_zero_(tau, 3u);
            supply_zero_(z_dot, 3u);
            return supply_finite_(eta, 3u) && supply_finite_(nu, 3u) && supply_finite_(eta_d, 3u) && supply_finite_(eta_d_dot, 3u) && supply_finite_(eta_d_ddot, 3u) && supply_finite_(z, 3u) && supply_finite_(gains->Lambda, 9u) && supply_finite_(gains->Pi, 9u) && supply_finite_(gains->Kd, 9u) && supply_finite_(gains->Ki, 9u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_copy_(tau, res, 3u);
        supply_copy_(z_dot, res + 3, 3u);
    }
    return SUPPLY_OK;
}

/* ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle wrapped to [-pi, pi); from a wrapped state and a
 * step of less than a turn exact, the rounded x moved by whole turns of the rounded 2 pi (docs/codegen.md) */
static double supply_wrap_(double x)
{
    return x - 6.283185307179586 * floor((x + 3.141592653589793) * 0.15915494309189535);
}

int supply_reference_init(supply_reference_t *state, const double eta[3])
{
    size_t i;
    if (state == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || !supply_finite_(eta, 3u)) {
        supply_zero_(state->eta_d, 3u);
        supply_zero_(state->eta_d_dot, 3u);
        supply_zero_(state->eta_d_ddot, 3u);
        return eta == NULL ? SUPPLY_ERR_NULL : SUPPLY_ERR_NONFINITE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0;
        state->eta_d_ddot[i] = 0.0;
    }
    state->eta_d[2] = supply_wrap_(state->eta_d[2]);
    return SUPPLY_OK;
}

static void supply_zero3_(double *a, double *b, double *c)
{
    if (a != NULL) {
        supply_zero_(a, 3u);
    }
    if (b != NULL) {
        supply_zero_(b, 3u);
    }
    if (c != NULL) {
        supply_zero_(c, 3u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void supply_reference_dof_(double x0, double v0, double a0, double r, double dt, double w, double zeta, double vmax,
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
        x1 = supply_wrap_(x1); /* the new angle wrapped: the state keeps its angles in [-pi, pi) */
    }
    *x = x1;
    *v = v0 + (a0 + jerk * dt / 2.0) * dt;
    *a = a1;
}

int supply_reference_step(supply_reference_t *state, const double setpoint[3], double dt, double eta_d[3],
    double eta_d_dot[3], double eta_d_ddot[3])
{
    double x[3];
    double v[3];
    double a[3];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        supply_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_NULL;
    }
    if (!isfinite(dt) || !supply_finite_(setpoint, 3u) || !supply_finite_(state->eta_d, 3u)
        || !supply_finite_(state->eta_d_dot, 3u) || !supply_finite_(state->eta_d_ddot, 3u)) {
        supply_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_NONFINITE;
    }
    if (!(dt > 0.0 && dt <= SUPPLY_REFERENCE_DT_MAX)) {
        supply_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return SUPPLY_ERR_DOMAIN;
    }
    supply_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.025, 1.0,
        5.0, 0.125, 0, &x[0], &v[0], &a[0]);
    supply_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.025, 1.0,
        5.0, 0.125, 0, &x[1], &v[1], &a[1]);
    supply_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.025, 1.0,
        2.0, 0.05, 1, &x[2], &v[2], &a[2]);
    if (!supply_finite_(x, 3u) || !supply_finite_(v, 3u) || !supply_finite_(a, 3u)) {
        supply_zero3_(eta_d, eta_d_dot, eta_d_ddot);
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
static const double supply_alloc_normals_[20][3] = {
    { -0.2575291119918602, -0.9657341699694757, -0.03219113899898252 },
    { -0.2575291119918602, -0.9657341699694757, 0.03219113899898252 },
    { -0.2575291119918602, 0.9657341699694757, -0.03219113899898252 },
    { -0.2575291119918602, 0.9657341699694757, 0.03219113899898252 },
    { -0.34143167982105593, -0.9389371195079038, -0.04267895997763199 },
    { -0.34143167982105593, -0.9389371195079038, 0.04267895997763199 },
    { -0.34143167982105593, 0.9389371195079038, -0.04267895997763199 },
    { -0.34143167982105593, 0.9389371195079038, 0.04267895997763199 },
    { -1.0, 0.0, 0.0 },
    { 0.0, -1.0, 0.0 },
    { 0.0, 1.0, 0.0 },
    { 0.2575291119918602, -0.9657341699694757, -0.03219113899898252 },
    { 0.2575291119918602, -0.9657341699694757, 0.03219113899898252 },
    { 0.2575291119918602, 0.9657341699694757, -0.03219113899898252 },
    { 0.2575291119918602, 0.9657341699694757, 0.03219113899898252 },
    { 0.34143167982105593, -0.9389371195079038, -0.04267895997763199 },
    { 0.34143167982105593, -0.9389371195079038, 0.04267895997763199 },
    { 0.34143167982105593, 0.9389371195079038, -0.04267895997763199 },
    { 0.34143167982105593, 0.9389371195079038, 0.04267895997763199 },
    { 1.0, 0.0, 0.0 },
};
static const double supply_alloc_offsets_[20] = { 1183974.6395331954, 1183974.6395331954, 1183974.6395331954, 1183974.6395331954, 1433138.9888133784, 1433138.9888133784, 1433138.9888133784, 1433138.9888133784, 1597439.998512268, 799999.9992549419, 799999.9992549419, 1183974.6395331954, 1183974.6395331954, 1183974.6395331954, 1183974.6395331954, 1433138.9888133784, 1433138.9888133784, 1433138.9888133784, 1433138.9888133784, 1597439.998512268 };
static const double supply_alloc_j1_[3][3] = {
    { 1.0, 0.0, 0.0 },
    { 0.0, 1.0, 0.0 },
    { 0.0, 0.0, 1.0 },
};
static const double supply_alloc_a_[3][6] = {
    { 0.0, 0.0, 0.0, 0.0, 1.0, 1.0 },
    { 1.0, 1.0, 1.0, 1.0, 0.0, 0.0 },
    { 30.0, 22.0, -22.0, -30.0, -8.0, 8.0 },
};
static const double supply_alloc_b_[3][6] = {
    { 0.0, 0.0, 0.0, 0.0, 1.0, 1.0 },
    { 1.0, 1.0, 1.0, 1.0, 0.0, 0.0 },
    { 30.0, 22.0, -22.0, -30.0, -8.0, 8.0 },
};
static const double supply_alloc_w_isqrt_[6] = { 1.0, 1.0, 1.0, 1.0, 1.0, 1.0 };
static const double supply_alloc_umin_[6] = { -200000.0, -200000.0, -200000.0, -200000.0, -798720.0, -798720.0 };
static const double supply_alloc_umax_[6] = { 200000.0, 200000.0, 200000.0, 200000.0, 798720.0, 798720.0 };

/* Solver status besides the error codes: solved, or infeasible within rounding (stage 2 only). */
#define SUPPLY_QP_SOLVED_ 0
#define SUPPLY_QP_INFEASIBLE_ 1

/* Constraint i of a stage as a^T x >= b (a in a[0..nv), the rest zero; returns b). Stage 1: facet i,
 * -normal_i . beta >= -offset_i; stage 2: u_i >= u_min_i (i < 6), -u_j >= -u_max_j (j = i - 6). */
static double supply_alloc_row_(int stage, size_t i, double a[6])
{
    size_t j;
    for (j = 0u; j < 6u; ++j) {
        a[j] = 0.0;
    }
    if (stage == 1) {
        for (j = 0u; j < 3u; ++j) {
            a[j] = -supply_alloc_normals_[i][j];
        }
        return -supply_alloc_offsets_[i];
    }
    if (i < 6u) {
        a[i] = 1.0;
        return supply_alloc_umin_[i];
    }
    a[i - 6u] = -1.0;
    return -supply_alloc_umax_[i - 6u];
}

static double supply_alloc_dot_(const double *a, const double *x, size_t nv)
{
    double acc = 0.0;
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
static void supply_alloc_directions_(const size_t dims[2], double J[6][6], double R[6][6], const double a[6],
    double dzr[3][6], double norms[2])
{
    const size_t nv = dims[0], iq = dims[1];
    double *const d = dzr[0];
    double *const z = dzr[1];
    double *const r = dzr[2];
    double *const zn = &norms[0];
    double *const dn = &norms[1];
    size_t i, j, k;
    *zn = 0.0;
    *dn = 0.0;
    for (j = 0u; j < nv; ++j) {
        double acc = 0.0;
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
        double acc = 0.0;
        for (j = iq; j < nv; ++j) {
            acc += J[k][j] * d[j];
        }
        z[k] = acc;
    }
    for (i = iq; i-- > 0u;) {
        double acc = d[i];
        for (j = i + 1u; j < iq; ++j) {
            acc -= R[i][j] * r[j];
        }
        r[i] = acc / R[i][i];
    }
}

/* Rotate columns c and c + 1 of J by (cc, ss). */
static void supply_alloc_rotate_(size_t nv, double J[6][6], size_t c, double cc, double ss)
{
    size_t k;
    for (k = 0u; k < nv; ++k) {
        const double t1 = J[k][c];
        const double t2 = J[k][c + 1u];
        J[k][c] = cc * t1 + ss * t2;
        J[k][c + 1u] = cc * t2 - ss * t1;
    }
}

/* Add the constraint with d = J^T a as active position iq: Givens rotations zero d[iq+1..nv) (updating J),
 * and d[0..iq] becomes column iq of R. Here and in supply_alloc_drop_ the loops over positions run over the workspace
 * (bounds fixed at compile time) and skip the positions outside the range they work on, so that no index can pass
 * the arrays on any path, r = 1 included (one position: nothing to rotate or shift). */
static void supply_alloc_add_(size_t nv, size_t iq, double J[6][6], double R[6][6], double d[6])
{
    size_t i, j;
    for (j = 5u; j > iq; --j) { /* j = nv - 1, ..., iq + 1 */
        double x, y, hyp;
        if (j >= nv) {
            continue;
        }
        x = d[j - 1u];
        y = d[j];
        if (!(fabs(y) > 0.0)) {
            continue;
        }
        hyp = sqrt(x * x + y * y);
        supply_alloc_rotate_(nv, J, j - 1u, x / hyp, y / hyp);
        d[j - 1u] = hyp;
        d[j] = 0.0;
    }
    for (i = 0u; i <= iq; ++i) {
        R[i][iq] = d[i];
    }
}

/* Drop active position pos of iq: shift the later ones down, then restore R to upper triangular form by Givens
 * rotations of its rows (and of the columns of J). */
static void supply_alloc_drop_(const size_t dims[3], double J[6][6], double R[6][6], double u[6],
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
    u[iq - 1u] = 0.0;
    for (j = 0u; j < nv; ++j) {
        R[j][iq - 1u] = 0.0;
    }
    for (j = 0u; j + 1u < 6u; ++j) { /* j = pos, ..., iq - 2 */
        double x, y, hyp, cc, ss;
        if (j < pos || j + 1u >= iq) {
            continue;
        }
        x = R[j][j];
        y = R[j + 1u][j];
        if (!(fabs(y) > 0.0)) {
            continue;
        }
        hyp = sqrt(x * x + y * y);
        cc = x / hyp;
        ss = y / hyp;
        for (c = j; c + 1u < iq; ++c) {
            const double t1 = R[j][c];
            const double t2 = R[j + 1u][c];
            R[j][c] = cc * t1 + ss * t2;
            R[j + 1u][c] = cc * t2 - ss * t1;
        }
        R[j + 1u][j] = 0.0;
        supply_alloc_rotate_(nv, J, j, cc, ss);
    }
}

/*
 * Goldfarb-Idnani dual active-set method: minimise 1/2 x^T G x + g^T x subject to the stage's equalities
 * (stage 2: (P^T B) x = beq) and inequalities (supply_alloc_row_), from J = L^-T (G = L L^T) and x = -G^-1 g,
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
    double tol;          /* violation tolerance */
    double dep;          /* dependence threshold */
    const double *beq;   /* right-hand sides of the equalities */
} supply_alloc_stage_t;

static int supply_alloc_qp_(const supply_alloc_stage_t *stg, double J[6][6], double x[6], size_t *active_count, size_t *steps)
{
    const int stage = stg->stage;
    const size_t nv = stg->nv, neq = stg->neq, nin = stg->nin, max_steps = stg->max_steps;
    const double tol = stg->tol, dep = stg->dep;
    const double *const beq = stg->beq;
    double R[6][6];
    double u[6];
    double dzr[3][6];
    double *const d = dzr[0];
    double *const z = dzr[1];
    double *const r = dzr[2];
    double norms[2];
    double np[6];
    double a[6];
    size_t active[6];
    size_t iq = 0u, i, j, e;
    *active_count = 0u;
    *steps = 0u;
    for (i = 0u; i < 6u; ++i) {
        u[i] = 0.0;
        active[i] = 0u;
        for (j = 0u; j < 6u; ++j) {
            R[i][j] = 0.0;
        }
    }
    for (e = 0u; e < neq && e < 3u; ++e) {
        double zn, dn, t;
        for (j = 0u; j < 6u; ++j) {
            a[j] = supply_alloc_a_[e][j];
        }
        {
            const size_t dims[2] = {nv, iq};
            supply_alloc_directions_(dims, J, R, a, dzr, norms);
        }
        zn = norms[0];
        dn = norms[1];
        if (!(zn > dep * dn)) {
            return SUPPLY_ERR_SINGULAR;
        }
        t = (beq[e] - supply_alloc_dot_(a, x, nv)) / zn;
        for (j = 0u; j < nv; ++j) {
            x[j] += t * z[j];
        }
        for (i = 0u; i < iq; ++i) {
            u[i] -= t * r[i];
        }
        u[iq] = t;
        supply_alloc_add_(nv, iq, J, R, d);
        active[iq] = nin + e;
        ++iq;
    }
    for (;;) {
        double worst = -tol, slack, b, up = 0.0;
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
            b = supply_alloc_row_(stage, i, a);
            slack = supply_alloc_dot_(a, x, nv) - b;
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
            return SUPPLY_QP_SOLVED_;
        }
        b = supply_alloc_row_(stage, p, np);
        slack = supply_alloc_dot_(np, x, nv) - b;
        for (;;) {
            double zn, dn, t1 = 0.0, t2 = 0.0;
            size_t pos = iq;
            int full;
            if (*steps >= max_steps) {
                return SUPPLY_ERR_ITERATIONS;
            }
            ++*steps;
            {
                const size_t dims[2] = {nv, iq};
                supply_alloc_directions_(dims, J, R, np, dzr, norms);
            }
            zn = norms[0];
            dn = norms[1];
            for (i = neq; i < iq && i < 6u; ++i) {
                if (r[i] > 0.0) {
                    const double ratio = u[i] / r[i];
                    if (pos == iq || ratio < t1) {
                        t1 = ratio;
                        pos = i;
                    }
                }
            }
            full = zn > dep * dn;
            if (!full && pos == iq) {
                *active_count = iq - neq;
                return SUPPLY_QP_INFEASIBLE_;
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
                supply_alloc_add_(nv, iq, J, R, d);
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
                supply_alloc_drop_(dims, J, R, u, active);
            }
            --iq;
            slack = supply_alloc_dot_(np, x, nv) - b;
            if (!isfinite(slack)) {
                return SUPPLY_ERR_RANGE;
            }
        }
    }
}

static void supply_alloc_fail_(double *u, double *tau_achieved)
{
    if (u != NULL) {
        supply_zero_(u, 6u);
    }
    if (tau_achieved != NULL) {
        supply_zero_(tau_achieved, 3u);
    }
}

int supply_allocate(const double tau[3], double u[6], double tau_achieved[3])
{
    double t[3];
    double beta[6];
    double x[6];
    double out[3];
    double J[6][6];
    size_t i, j, active1 = 0u, active2 = 0u, steps = 0u;
    int rc, rc2, out_of_range = 0;
    if (tau == NULL || u == NULL || tau_achieved == NULL) {
        supply_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_NULL;
    }
    if (!supply_finite_(tau, 3u)) {
        supply_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_NONFINITE;
    }
    for (i = 0u; i < 3u; ++i) {
        t[i] = tau[i];
    }
    for (i = 0u; i < 6u; ++i) {
        beta[i] = 0.0;
        x[i] = 0.0;
        for (j = 0u; j < 6u; ++j) {
            J[i][j] = (i < 3u && j < 3u) ? supply_alloc_j1_[i][j] : 0.0;
        }
    }
    /* stage 1: the unconstrained minimum beta = tau (P = I, B has full row rank), then the facets */
    for (i = 0u; i < 3u; ++i) {
        beta[i] = t[i];
    }
    if (!supply_finite_(beta, 3u)) {
        supply_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_RANGE;
    }
    {
        const supply_alloc_stage_t stage1 = {1, 3u, 0u, 20u, 92u, 2.3245811462402344e-05, 8.271806125530277e-25, beta};
        rc = supply_alloc_qp_(&stage1, J, beta, &active1, &steps);
    }
    if (rc < 0) {
        supply_alloc_fail_(u, tau_achieved);
        return rc;
    }
    /* stage 2: from u = 0 (the minimum of u^T W u), J = W^-1/2; the equalities (P^T B) u = beta, then the bounds */
    for (i = 0u; i < 6u; ++i) {
        for (j = 0u; j < 6u; ++j) {
            J[i][j] = i == j ? supply_alloc_w_isqrt_[i] : 0.0;
        }
    }
    {
        const supply_alloc_stage_t stage2 = {2, 6u, 3u, 12u, 72u, 1.1622905731201172e-05, 8.271806125530277e-25, beta};
        rc2 = supply_alloc_qp_(&stage2, J, x, &active2, &steps);
    }
    if (rc2 < 0) {
        supply_alloc_fail_(u, tau_achieved);
        return rc2;
    }
    /* the bounds hold to the tolerance; clamp the rounding */
    for (j = 0u; j < 6u; ++j) {
        if (x[j] < supply_alloc_umin_[j]) {
            x[j] = supply_alloc_umin_[j];
        }
        if (x[j] > supply_alloc_umax_[j]) {
            x[j] = supply_alloc_umax_[j];
        }
    }
    for (i = 0u; i < 3u; ++i) {
        out[i] = supply_alloc_dot_(supply_alloc_b_[i], x, 6u);
    }
    if (!supply_finite_(x, 6u) || !supply_finite_(out, 3u)) {
        supply_alloc_fail_(u, tau_achieved);
        return SUPPLY_ERR_RANGE;
    }
    for (j = 0u; j < 6u; ++j) {
        u[j] = x[j];
    }
    for (i = 0u; i < 3u; ++i) {
        tau_achieved[i] = out[i];
    }
    return (active1 > 0u || out_of_range || rc2 == SUPPLY_QP_INFEASIBLE_) ? SUPPLY_SATURATED : SUPPLY_OK;
}
