/*
 * supply_analysis.c: supply (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: supply_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "supply_analysis.h"

#include <math.h>
#include <stddef.h>

static void supply_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void supply_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int supply_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of supply_analysis_sincos_ */
static const double supply_analysis_sincos_table_[64][2] = {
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
static inline void supply_analysis_sincos_(double x, double *s, double *c)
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
        const double *t = supply_analysis_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int supply_J_inv(const double eta[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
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
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_potential(const double eta[3], double out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        double res[1];
        res[0] = 0.0;
        if (!supply_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 1u);
            return supply_analysis_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_M_eta(const double eta[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t0;
        double t2;
        supply_analysis_sincos_(psi, &t0, &t2);
        const double t1 = t0*t0;
        const double t3 = t2*t2;
        const double t4 = -4576800.0*t0*t2;
        const double t5 = 34015680.0*t0;
        const double t6 = -34015680.0*t2;
        double res[9];
        res[0] = 6764400.0*t3 + 11341200.0*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 6764400.0*t1 + 11341200.0*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 4452378192.0;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u) || !supply_analysis_finite_(eta_dot, 2u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double psi_dot = eta_dot[2];
        const double t2 = 9153600.0*psi_dot*t0*t1;
        const double t3 = 4576800.0*psi_dot;
        const double t4 = t3*t1*t1 - t3*t0*t0;
        const double t5 = 34015680.0*psi_dot;
        const double t6 = t0*t5;
        const double t7 = t1*t5;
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
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_C_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 4576800.0*psi_dot*t0*t1;
        const double t3 = psi_dot*t1*t1;
        const double t4 = psi_dot*t0*t0;
        const double t5 = 6764400.0*u;
        const double t6 = t1*t5;
        const double t7 = 11341200.0*v;
        const double t8 = -t7 + 34015680.0*psi_dot;
        const double t9 = t0*t5;
        double res[9];
        res[0] = t2;
        res[1] = 6764400.0*t4 + 11341200.0*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -11341200.0*t4 - 6764400.0*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 11341200.0*t1*v;
        res[8] = 0.0;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_D_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u) || !supply_analysis_finite_(eta_dot, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double t2 = t1*t1;
        const double t3 = t0*t0;
        const double t4 = -177607.88*t0*t1;
        double res[9];
        res[0] = 77071.05*t3 + 254678.93*t2;
        res[1] = t4;
        res[2] = 2034159.13*t1;
        res[3] = t4;
        res[4] = 77071.05*t2 + 254678.93*t3;
        res[5] = -2034159.13*t0;
        res[6] = 672584.87*t1;
        res[7] = -672584.87*t0;
        res[8] = 385007267.62;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_g_eta(const double eta[3], double out[3])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_zero_(out, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        double res[3];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        if (!supply_analysis_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 3u);
            return supply_analysis_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = 2288400.0*u;
        const double psi_dot = eta_dot[2];
        const double t3 = -17007840.0*psi_dot + 2288400.0*v;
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
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_S_L_alt(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 9052800.0*psi_dot;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = -11341200.0*v + 34015680.0*psi_dot;
        const double t5 = 6764400.0*u;
        const double t6 = 17007840.0*psi_dot;
        const double t7 = t0*t6 + t1*t5;
        const double t8 = t1*t6;
        const double t9 = t0*t5;
        const double t10 = -t4;
        double res[9];
        res[0] = 0.0;
        res[1] = t3;
        res[2] = -t7 + t0*t4;
        res[3] = -t3;
        res[4] = 0.0;
        res[5] = t9 - t8 + t1*t4;
        res[6] = t7 + t0*t10;
        res[7] = t8 - t9 + t1*t10;
        res[8] = 0.0;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_L(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t2 = p_n1*t0 + p_n2*t1;
        const double t3 = p_n2*t0 - p_n1*t1;
        const double u = 1.4783277156880138e-07*t2;
        const double p_n3 = p[2];
        const double v = 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t3;
        const double r = 6.894383850705578e-10*t3 + 2.2986630320964362e-10*p_n3;
        const double t4 = t1*t1;
        const double t5 = t0*t0;
        const double t6 = -177607.88*t0*t1;
        const double t7 = -11341200.0*v + 34015680.0*r;
        const double t8 = 6764400.0*u;
        const double t9 = t8 - 2034159.13;
        const double t10 = t0*t3 + t1*t2;
        const double t11 = t1*t3;
        const double t12 = t0*t2;
        const double t13 = -t8 - 672584.87;
        const double t14 = -t7;
        double res[9];
        res[0] = 77071.05*t5 + 254678.93*t4;
        res[1] = t6;
        res[2] = t10 + t0*t7 - t1*t9;
        res[3] = t6;
        res[4] = 77071.05*t4 + 254678.93*t5;
        res[5] = t11 - t12 + t0*t9 + t1*t7;
        res[6] = -t10 + t0*t14 - t1*t13;
        res[7] = t12 - t11 + t0*t13 + t1*t14;
        res[8] = 385007267.62;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_E(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double p_n3 = p[2];
        const double r = 6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_n3;
        const double t2 = 4576800.0*r*t0*t1;
        const double t3 = r*t1*t1;
        const double t4 = r*t0*t0;
        const double t5 = p_b1*t1;
        const double t6 = -p_b2 - 34015680.0*r;
        const double t7 = p_b1*t0;
        double res[9];
        res[0] = -t2;
        res[1] = 6764400.0*t3 + 11341200.0*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -11341200.0*t3 - 6764400.0*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_S_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double p_n3 = p[2];
        const double r = 6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_n3;
        const double t2 = 9052800.0*r;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = p_b1*t1;
        const double t5 = p_b2 + 17007840.0*r;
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
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_D_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u) || !supply_analysis_finite_(p, 3u)) {
        supply_analysis_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double t2 = t1*t1;
        const double t3 = t0*t0;
        const double t4 = -177607.88*t0*t1;
        double res[9];
        res[0] = 77071.05*t3 + 254678.93*t2;
        res[1] = t4;
        res[2] = 2034159.13*t1;
        res[3] = t4;
        res[4] = 77071.05*t2 + 254678.93*t3;
        res[5] = -2034159.13*t0;
        res[6] = 672584.87*t1;
        res[7] = -672584.87*t0;
        res[8] = 385007267.62;
        if (!supply_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 9u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_H_body(const double eta[3], const double p_b[3], double out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        res[0] = 7.391638578440069e-08*p_b1*p_b1 + 0.5*p_b2*(6.894383850705578e-10*p_b3 + 9.024192461875964e-08*p_b2) + 0.5*p_b3*(6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_b3);
        if (!supply_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 1u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p_b, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_H_inertial(const double eta[3], const double p[3], double out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        double res[1];
        const double p_n3 = p[2];
        res[0] = 7.391638578440069e-08*p_b1*p_b1 + 0.5*p_b2*(6.894383850705578e-10*p_n3 + 9.024192461875964e-08*p_b2) + 0.5*p_n3*(6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_n3);
        if (!supply_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 1u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        supply_analysis_zero_(out, 6u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_finite_(eta, 3u)) {
        supply_analysis_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        double t1;
        double t0;
        supply_analysis_sincos_(psi, &t1, &t0);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t2 = p_n1*t0 + p_n2*t1;
        const double t3 = p_n2*t0 - p_n1*t1;
        const double u = 1.4783277156880138e-07*t2;
        const double p_n3 = p[2];
        const double v = 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t3;
        const double r = 6.894383850705578e-10*t3 + 2.2986630320964362e-10*p_n3;
        const double x_dot = t0*u - t1*v;
        const double y_dot = t0*v + t1*u;
        const double t4 = t1*t1;
        const double t5 = t0*t0;
        const double t6 = -11341200.0*v + 34015680.0*r;
        const double t7 = 6764400.0*u;
        const double t8 = t7 - 2034159.13;
        const double t9 = t0*t3 + t1*t2;
        const double t10 = t1*t3;
        const double t11 = t0*t2;
        const double t12 = -t7 - 672584.87;
        const double t13 = -t6;
        double res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        res[3] = t0*tau1 - r*(t9 + t0*t6 - t1*t8) - t1*tau2 - x_dot*(77071.05*t5 + 254678.93*t4) + 177607.88*t0*t1*y_dot;
        res[4] = t0*tau2 + t1*tau1 - r*(t10 - t11 + t0*t8 + t1*t6) - y_dot*(77071.05*t4 + 254678.93*t5) + 177607.88*t0*t1*x_dot;
        const double tau3 = tau[2];
        res[5] = tau3 - 385007267.62*r + t2*v - t3*u - x_dot*(-t9 + t0*t13 - t1*t12) - y_dot*(t11 - t10 + t0*t12 + t1*t13);
        if (!supply_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 6u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) && supply_analysis_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}
