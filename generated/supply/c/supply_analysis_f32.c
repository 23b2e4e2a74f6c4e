/*
 * supply_analysis_f32.c: supply (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: supply_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "supply_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void supply_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void supply_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int supply_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of supply_analysis_f32_sincos_ */
static const float supply_analysis_f32_sincos_table_[64][2] = {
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
static inline void supply_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = supply_analysis_f32_sincos_table_[(unsigned int)k & 63u];
        *s = t[0] + (t[0]*cm + t[1]*sr);
        *c = t[1] + (t[1]*cm - t[0]*sr);
    }
}

int supply_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[1];
        res[0] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t0;
        float t2;
        supply_analysis_f32_sincos_(psi, &t0, &t2);
        const float t1 = t0*t0;
        const float t3 = t2*t2;
        const float t4 = -4.5768e+06f*t0*t2;
        const float t5 = 3.401568e+07f*t0;
        const float t6 = -3.401568e+07f*t2;
        float res[9];
        res[0] = 6.7644e+06f*t3 + 1.13412e+07f*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 6.7644e+06f*t1 + 1.13412e+07f*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 4.452378e+09f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 2u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float psi_dot = eta_dot[2];
        const float t2 = 9.1536e+06f*psi_dot*t0*t1;
        const float t3 = 4.5768e+06f*psi_dot;
        const float t4 = t3*t1*t1 - t3*t0*t0;
        const float t5 = 3.401568e+07f*psi_dot;
        const float t6 = t0*t5;
        const float t7 = t1*t5;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 4.5768e+06f*psi_dot*t0*t1;
        const float t3 = psi_dot*t1*t1;
        const float t4 = psi_dot*t0*t0;
        const float t5 = 6.7644e+06f*u;
        const float t6 = t1*t5;
        const float t7 = 1.13412e+07f*v;
        const float t8 = -t7 + 3.401568e+07f*psi_dot;
        const float t9 = t0*t5;
        float res[9];
        res[0] = t2;
        res[1] = 6.7644e+06f*t4 + 1.13412e+07f*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -1.13412e+07f*t4 - 6.7644e+06f*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 1.13412e+07f*t1*v;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -177607.88f*t0*t1;
        float res[9];
        res[0] = 77071.05f*t3 + 254678.94f*t2;
        res[1] = t4;
        res[2] = 2.0341591e+06f*t1;
        res[3] = t4;
        res[4] = 77071.05f*t2 + 254678.94f*t3;
        res[5] = -2.0341591e+06f*t0;
        res[6] = 672584.9f*t1;
        res[7] = -672584.9f*t0;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 3u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = 2.2884e+06f*u;
        const float psi_dot = eta_dot[2];
        const float t3 = -1.700784e+07f*psi_dot + 2.2884e+06f*v;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 9.0528e+06f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = -1.13412e+07f*v + 3.401568e+07f*psi_dot;
        const float t5 = 6.7644e+06f*u;
        const float t6 = 1.700784e+07f*psi_dot;
        const float t7 = t0*t6 + t1*t5;
        const float t8 = t1*t6;
        const float t9 = t0*t5;
        const float t10 = -t4;
        float res[9];
        res[0] = 0.0f;
        res[1] = t3;
        res[2] = -t7 + t0*t4;
        res[3] = -t3;
        res[4] = 0.0f;
        res[5] = t9 - t8 + t1*t4;
        res[6] = t7 + t0*t10;
        res[7] = t8 - t9 + t1*t10;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t2 = p_n1*t0 + p_n2*t1;
        const float t3 = p_n2*t0 - p_n1*t1;
        const float u = 1.4783276e-07f*t2;
        const float p_n3 = p[2];
        const float v = 6.894384e-10f*p_n3 + 9.0241926e-08f*t3;
        const float r = 6.894384e-10f*t3 + 2.298663e-10f*p_n3;
        const float t4 = t1*t1;
        const float t5 = t0*t0;
        const float t6 = -177607.88f*t0*t1;
        const float t7 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t8 = 6.7644e+06f*u;
        const float t9 = t8 - 2.0341591e+06f;
        const float t10 = t0*t3 + t1*t2;
        const float t11 = t1*t3;
        const float t12 = t0*t2;
        const float t13 = -t8 - 672584.9f;
        const float t14 = -t7;
        float res[9];
        res[0] = 77071.05f*t5 + 254678.94f*t4;
        res[1] = t6;
        res[2] = t10 + t0*t7 - t1*t9;
        res[3] = t6;
        res[4] = 77071.05f*t4 + 254678.94f*t5;
        res[5] = t11 - t12 + t0*t9 + t1*t7;
        res[6] = -t10 + t0*t14 - t1*t13;
        res[7] = t12 - t11 + t0*t13 + t1*t14;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float p_n3 = p[2];
        const float r = 6.894384e-10f*p_b2 + 2.298663e-10f*p_n3;
        const float t2 = 4.5768e+06f*r*t0*t1;
        const float t3 = r*t1*t1;
        const float t4 = r*t0*t0;
        const float t5 = p_b1*t1;
        const float t6 = -p_b2 - 3.401568e+07f*r;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = -t2;
        res[1] = 6.7644e+06f*t3 + 1.13412e+07f*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -1.13412e+07f*t3 - 6.7644e+06f*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float p_n3 = p[2];
        const float r = 6.894384e-10f*p_b2 + 2.298663e-10f*p_n3;
        const float t2 = 9.0528e+06f*r;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = p_b1*t1;
        const float t5 = p_b2 + 1.700784e+07f*r;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -177607.88f*t0*t1;
        float res[9];
        res[0] = 77071.05f*t3 + 254678.94f*t2;
        res[1] = t4;
        res[2] = 2.0341591e+06f*t1;
        res[3] = t4;
        res[4] = 77071.05f*t2 + 254678.94f*t3;
        res[5] = -2.0341591e+06f*t0;
        res[6] = 672584.9f*t1;
        res[7] = -672584.9f*t0;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        res[0] = 7.391638e-08f*p_b1*p_b1 + 0.5f*p_b2*(6.894384e-10f*p_b3 + 9.0241926e-08f*p_b2) + 0.5f*p_b3*(6.894384e-10f*p_b2 + 2.298663e-10f*p_b3);
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p_b, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        float res[1];
        const float p_n3 = p[2];
        res[0] = 7.391638e-08f*p_b1*p_b1 + 0.5f*p_b2*(6.894384e-10f*p_n3 + 9.0241926e-08f*p_b2) + 0.5f*p_n3*(6.894384e-10f*p_b2 + 2.298663e-10f*p_n3);
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        supply_analysis_f32_sincos_(psi, &t1, &t0);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t2 = p_n1*t0 + p_n2*t1;
        const float t3 = p_n2*t0 - p_n1*t1;
        const float u = 1.4783276e-07f*t2;
        const float p_n3 = p[2];
        const float v = 6.894384e-10f*p_n3 + 9.0241926e-08f*t3;
        const float r = 6.894384e-10f*t3 + 2.298663e-10f*p_n3;
        const float x_dot = t0*u - t1*v;
        const float y_dot = t0*v + t1*u;
        const float t4 = t1*t1;
        const float t5 = t0*t0;
        const float t6 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t7 = 6.7644e+06f*u;
        const float t8 = t7 - 2.0341591e+06f;
        const float t9 = t0*t3 + t1*t2;
        const float t10 = t1*t3;
        const float t11 = t0*t2;
        const float t12 = -t7 - 672584.9f;
        const float t13 = -t6;
        float res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        res[3] = t0*tau1 - r*(t9 + t0*t6 - t1*t8) - t1*tau2 - x_dot*(77071.05f*t5 + 254678.94f*t4) + 177607.88f*t0*t1*y_dot;
        res[4] = t0*tau2 + t1*tau1 - r*(t10 - t11 + t0*t8 + t1*t6) - y_dot*(77071.05f*t4 + 254678.94f*t5) + 177607.88f*t0*t1*x_dot;
        const float tau3 = tau[2];
        res[5] = tau3 - 3.8500726e+08f*r + t2*v - t3*u - x_dot*(-t9 + t0*t13 - t1*t12) - y_dot*(t11 - t10 + t0*t12 + t1*t13);
        if (!supply_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 6u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) && supply_analysis_f32_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}
