/*
 * rexrov_analysis_f32.c: rexrov (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: rexrov_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "rexrov_analysis_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void rexrov_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void rexrov_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int rexrov_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of rexrov_analysis_f32_sincos_ */
static const float rexrov_analysis_f32_sincos_table_[64][2] = {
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
static inline void rexrov_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = rexrov_analysis_f32_sincos_table_[(unsigned int)k & 63u];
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
static const float rexrov_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float rexrov_analysis_f32_DW_COS_[8][2] = {
    { 1.0f, 0.0f },
    { -0.5f, 0.0f },
    { 0.041666668f, -1.2417635e-09f },
    { -0.0013888889f, 3.3631094e-11f },
    { 2.4801588e-05f, -3.406996e-13f },
    { -2.755732e-07f, 7.575112e-15f },
    { 2.0876756e-09f, 1.1082839e-16f },
    { -1.1470745e-11f, -2.3722077e-19f }
};


/* sin x and cos x as hi + lo, for |x| <= 6432.0f: x = k pi/2 + r, pi/2 in three pieces (k P1 exact for
   |k| < 2^12), the Taylor series of sin r / r and cos r in r^2 to the first term below 2^-48 at
   |r| = 0.8, the quadrant of k selected by products with exact 0 and 1; above the bound the libm values */
static void rexrov_analysis_f32_dw_sincos_(const float x, float s[2], float c[2])
{
    {
        int j;
        const float big = (float)(fabsf(x) > 6432.0f);
        const float xr = x * (1.0f - big);
        const float k = floorf(xr * 0.63661975f + 0.5f);
        const float q = k - 4.0f * floorf(0.25f * k);
        const float b = floorf(0.5f * q); /* q is 2 or 3 */
        const float a = q - 2.0f * b; /* q is odd */
        const float s_sign = (1.0f - 2.0f * b) * (1.0f - big);
        const float c_sign = (1.0f - 2.0f * (a + b - 2.0f * a * b)) * (1.0f - big); /* q is 1 or 2 */
        const float nk = -k;
        float r_h;
        float r_l;
        float z_h;
        float z_l;
        float sr_h;
        float sr_l;
        float cr_h;
        float cr_l;
        float acc_h;
        float acc_l;
        r_h = xr - k * 1.5708008f;
        r_l = 0.0f;
        {
            union { float v; uint32_t u; } w1_m;
            w1_m.v = nk;
            w1_m.u &= UINT32_C(0xFFFFF000);
            const float w1_1 = w1_m.v;
            const float w1_2 = nk - w1_1;
            union { float v; uint32_t u; } w2_m;
            w2_m.v = -4.454455e-06f;
            w2_m.u &= UINT32_C(0xFFFFF000);
            const float w2_1 = w2_m.v;
            const float w2_2 = -4.454455e-06f - w2_1;
            const float p_ = nk * -4.454455e-06f;
            const float e_ = ((((w1_1 * w2_1 - p_) + w1_1 * w2_2) + w1_2 * w2_1) + w1_2 * w2_2) + (nk * -1.6513996e-13f + 0.0f * -4.454455e-06f);
            z_h = p_ + e_;
            z_l = e_ - (z_h - p_);
        }
        {
            const float s_ = r_h + z_h;
            const float z_ = s_ - r_h;
            const float e_ = ((r_h - (s_ - z_)) + (z_h - z_)) + (r_l + z_l);
            r_h = s_ + e_;
            r_l = e_ - (r_h - s_);
        }
        {
            union { float v; uint32_t u; } w3_m;
            w3_m.v = r_h;
            w3_m.u &= UINT32_C(0xFFFFF000);
            const float w3_1 = w3_m.v;
            const float w3_2 = r_h - w3_1;
            union { float v; uint32_t u; } w4_m;
            w4_m.v = r_h;
            w4_m.u &= UINT32_C(0xFFFFF000);
            const float w4_1 = w4_m.v;
            const float w4_2 = r_h - w4_1;
            const float p_ = r_h * r_h;
            const float e_ = ((((w3_1 * w4_1 - p_) + w3_1 * w4_2) + w3_2 * w4_1) + w3_2 * w4_2) + (r_h * r_l + r_l * r_h);
            z_h = p_ + e_;
            z_l = e_ - (z_h - p_);
        }
        acc_h = rexrov_analysis_f32_DW_SIN_[7][0];
        acc_l = rexrov_analysis_f32_DW_SIN_[7][1];
        for (j = 6; j >= 0; --j) {
            {
                union { float v; uint32_t u; } w5_m;
                w5_m.v = acc_h;
                w5_m.u &= UINT32_C(0xFFFFF000);
                const float w5_1 = w5_m.v;
                const float w5_2 = acc_h - w5_1;
                union { float v; uint32_t u; } w6_m;
                w6_m.v = z_h;
                w6_m.u &= UINT32_C(0xFFFFF000);
                const float w6_1 = w6_m.v;
                const float w6_2 = z_h - w6_1;
                const float p_ = acc_h * z_h;
                const float e_ = ((((w5_1 * w6_1 - p_) + w5_1 * w6_2) + w5_2 * w6_1) + w5_2 * w6_2) + (acc_h * z_l + acc_l * z_h);
                acc_h = p_ + e_;
                acc_l = e_ - (acc_h - p_);
            }
            {
                const float s_ = acc_h + rexrov_analysis_f32_DW_SIN_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (rexrov_analysis_f32_DW_SIN_[j][0] - z_)) + (acc_l + rexrov_analysis_f32_DW_SIN_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        {
            union { float v; uint32_t u; } w7_m;
            w7_m.v = r_h;
            w7_m.u &= UINT32_C(0xFFFFF000);
            const float w7_1 = w7_m.v;
            const float w7_2 = r_h - w7_1;
            union { float v; uint32_t u; } w8_m;
            w8_m.v = acc_h;
            w8_m.u &= UINT32_C(0xFFFFF000);
            const float w8_1 = w8_m.v;
            const float w8_2 = acc_h - w8_1;
            const float p_ = r_h * acc_h;
            const float e_ = ((((w7_1 * w8_1 - p_) + w7_1 * w8_2) + w7_2 * w8_1) + w7_2 * w8_2) + (r_h * acc_l + r_l * acc_h);
            sr_h = p_ + e_;
            sr_l = e_ - (sr_h - p_);
        }
        acc_h = rexrov_analysis_f32_DW_COS_[7][0];
        acc_l = rexrov_analysis_f32_DW_COS_[7][1];
        for (j = 6; j >= 0; --j) {
            {
                union { float v; uint32_t u; } w9_m;
                w9_m.v = acc_h;
                w9_m.u &= UINT32_C(0xFFFFF000);
                const float w9_1 = w9_m.v;
                const float w9_2 = acc_h - w9_1;
                union { float v; uint32_t u; } w10_m;
                w10_m.v = z_h;
                w10_m.u &= UINT32_C(0xFFFFF000);
                const float w10_1 = w10_m.v;
                const float w10_2 = z_h - w10_1;
                const float p_ = acc_h * z_h;
                const float e_ = ((((w9_1 * w10_1 - p_) + w9_1 * w10_2) + w9_2 * w10_1) + w9_2 * w10_2) + (acc_h * z_l + acc_l * z_h);
                acc_h = p_ + e_;
                acc_l = e_ - (acc_h - p_);
            }
            {
                const float s_ = acc_h + rexrov_analysis_f32_DW_COS_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (rexrov_analysis_f32_DW_COS_[j][0] - z_)) + (acc_l + rexrov_analysis_f32_DW_COS_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        cr_h = acc_h;
        cr_l = acc_l;
        s[0] = s_sign * ((1.0f - a) * sr_h + a * cr_h) + big * sinf(x);
        s[1] = s_sign * ((1.0f - a) * sr_l + a * cr_l);
        c[0] = c_sign * ((1.0f - a) * cr_h + a * sr_h) + big * cosf(x);
        c[1] = c_sign * ((1.0f - a) * cr_l + a * sr_l);
    }
}

/* nu = M^-1 p_b, rounded once */
static void rexrov_analysis_f32_dw_minv_(const float p[6], float nu[6])
{
    float h[6];
    float l[6];
    int i;
    for (i = 0; i < 6; ++i) {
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
    union { float v; uint32_t u; } w4_m;
    w4_m.v = h[3];
    w4_m.u &= UINT32_C(0xFFFFF000);
    const float w4_1 = w4_m.v;
    const float w4_2 = h[3] - w4_1;
    const float x1_3 = w4_1;
    const float x2_3 = w4_2;
    union { float v; uint32_t u; } w5_m;
    w5_m.v = h[4];
    w5_m.u &= UINT32_C(0xFFFFF000);
    const float w5_1 = w5_m.v;
    const float w5_2 = h[4] - w5_1;
    const float x1_4 = w5_1;
    const float x2_4 = w5_2;
    union { float v; uint32_t u; } w6_m;
    w6_m.v = h[5];
    w6_m.u &= UINT32_C(0xFFFFF000);
    const float w6_1 = w6_m.v;
    const float w6_2 = h[5] - w6_1;
    const float x1_5 = w6_1;
    const float x2_5 = w6_2;
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.00038138093f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00038135052f) * x1_0 - pr) + (0.00038135052f) * x2_0) + (3.0413503e-08f) * x1_0) + (3.0413503e-08f) * x2_0) + ((9.995352e-12f) * h[0] + (0.00038138093f) * l[0]));
            s = t;
        }
        {
            const float pr = 1.1109436e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_1 - pr) + (1.1106022e-06f) * x2_1) + (3.4140157e-10f) * x1_1) + (3.4140157e-10f) * x2_1) + ((-2.8255743e-14f) * h[1] + (1.1109436e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 9.984353e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_2 - pr) + (9.983778e-06f) * x2_2) + (5.7480065e-10f) * x1_2) + (5.7480065e-10f) * x2_2) + ((1.206218e-13f) * h[2] + (9.984353e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -3.0824172e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_3 - pr) + (-3.0817464e-06f) * x2_3) + (-6.7075234e-10f) * x1_3) + (-6.7075234e-10f) * x2_3) + ((3.0119204e-15f) * h[3] + (-3.0824172e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.0906067e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_4 - pr) + (4.0903687e-05f) * x2_4) + (2.3792381e-09f) * x1_4) + (2.3792381e-09f) * x2_4) + ((-5.762369e-13f) * h[4] + (4.0906067e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.9489136e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_5 - pr) + (2.9485673e-06f) * x2_5) + (3.462901e-10f) * x1_5) + (3.462901e-10f) * x2_5) + ((-2.518078e-14f) * h[5] + (2.9489136e-06f) * l[5]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.1109436e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_0 - pr) + (1.1106022e-06f) * x2_0) + (3.4140157e-10f) * x1_0) + (3.4140157e-10f) * x2_0) + ((-2.8255743e-14f) * h[0] + (1.1109436e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = 0.00034230947f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00034224987f) * x1_1 - pr) + (0.00034224987f) * x2_1) + (5.9604645e-08f) * x1_1) + (5.9604645e-08f) * x2_1) + ((-6.1569708e-12f) * h[1] + (0.00034230947f) * l[1]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_2 - pr) + (-2.9811636e-06f) * x2_2) + (-4.73392e-10f) * x1_2) + (-4.73392e-10f) * x2_2) + ((-7.610873e-14f) * h[2] + (-2.981637e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_3 - pr) + (-0.00013244152f) * x2_3) + (-3.3411197e-08f) * x1_3) + (-3.3411197e-08f) * x2_3) + ((-4.5544783e-12f) * h[3] + (-0.00013247493f) * l[3]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_4 - pr) + (-2.73576e-07f) * x2_4) + (-2.643219e-11f) * x1_4) + (-2.643219e-11f) * x2_4) + ((1.2592111e-14f) * h[4] + (-2.7360244e-07f) * l[4]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_5 - pr) + (-2.5197864e-05f) * x2_5) + (-2.2901077e-09f) * x1_5) + (-2.2901077e-09f) * x2_5) + ((7.3854676e-13f) * h[5] + (-2.5200154e-05f) * l[5]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 9.984353e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_0 - pr) + (9.983778e-06f) * x2_0) + (5.7480065e-10f) * x1_0) + (5.7480065e-10f) * x2_0) + ((1.206218e-13f) * h[0] + (9.984353e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_1 - pr) + (-2.9811636e-06f) * x2_1) + (-4.73392e-10f) * x1_1) + (-4.73392e-10f) * x2_1) + ((-7.610873e-14f) * h[1] + (-2.981637e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.00018440242f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00018435717f) * x1_2 - pr) + (0.00018435717f) * x2_2) + (4.5256456e-08f) * x1_2) + (4.5256456e-08f) * x2_2) + ((5.9252213e-12f) * h[2] + (0.00018440242f) * l[2]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_3 - pr) + (4.6694186e-07f) * x2_3) + (6.448886e-11f) * x1_3) + (6.448886e-11f) * x2_3) + ((1.1779635e-14f) * h[3] + (4.6700634e-07f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_4 - pr) + (4.452467e-05f) * x2_4) + (1.12486305e-08f) * x1_4) + (1.12486305e-08f) * x2_4) + ((9.269656e-13f) * h[4] + (4.453592e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_5 - pr) + (-1.9464642e-06f) * x2_5) + (-1.2823875e-10f) * x1_5) + (-1.2823875e-10f) * x2_5) + ((7.256473e-14f) * h[5] + (-1.9465924e-06f) * l[5]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -3.0824172e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_0 - pr) + (-3.0817464e-06f) * x2_0) + (-6.7075234e-10f) * x1_0) + (-6.7075234e-10f) * x2_0) + ((3.0119204e-15f) * h[0] + (-3.0824172e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_1 - pr) + (-0.00013244152f) * x2_1) + (-3.3411197e-08f) * x1_1) + (-3.3411197e-08f) * x2_1) + ((-4.5544783e-12f) * h[1] + (-0.00013247493f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_2 - pr) + (4.6694186e-07f) * x2_2) + (6.448886e-11f) * x1_2) + (6.448886e-11f) * x2_2) + ((1.1779635e-14f) * h[2] + (4.6700634e-07f) * l[2]));
            s = t;
        }
        {
            const float pr = 0.0009946474f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0009942055f) * x1_3 - pr) + (0.0009942055f) * x2_3) + (4.4191256e-07f) * x1_3) + (4.4191256e-07f) * x2_3) + ((9.062461e-12f) * h[3] + (0.0009946474f) * l[3]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_4 - pr) + (6.271526e-06f) * x2_4) + (1.1132215e-09f) * x1_4) + (1.1132215e-09f) * x2_4) + ((-1.7792477e-13f) * h[4] + (6.2726394e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_5 - pr) + (2.2493303e-05f) * x2_5) + (2.3628672e-09f) * x1_5) + (2.3628672e-09f) * x2_5) + ((-1.0559781e-13f) * h[5] + (2.2495666e-05f) * l[5]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 4.0906067e-05f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_0 - pr) + (4.0903687e-05f) * x2_0) + (2.3792381e-09f) * x1_0) + (2.3792381e-09f) * x2_0) + ((-5.762369e-13f) * h[0] + (4.0906067e-05f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_1 - pr) + (-2.73576e-07f) * x2_1) + (-2.643219e-11f) * x1_1) + (-2.643219e-11f) * x2_1) + ((1.2592111e-14f) * h[1] + (-2.7360244e-07f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_2 - pr) + (4.452467e-05f) * x2_2) + (1.12486305e-08f) * x1_2) + (1.12486305e-08f) * x2_2) + ((9.269656e-13f) * h[2] + (4.453592e-05f) * l[2]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_3 - pr) + (6.271526e-06f) * x2_3) + (1.1132215e-09f) * x1_3) + (1.1132215e-09f) * x2_3) + ((-1.7792477e-13f) * h[3] + (6.2726394e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 0.000625609f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00062537193f) * x1_4 - pr) + (0.00062537193f) * x2_4) + (2.370798e-07f) * x1_4) + (2.370798e-07f) * x2_4) + ((-2.3052098e-11f) * h[4] + (0.000625609f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_5 - pr) + (-1.0854565e-06f) * x2_5) + (-2.7591796e-10f) * x1_5) + (-2.7591796e-10f) * x2_5) + ((-3.9751632e-14f) * h[5] + (-1.0857324e-06f) * l[5]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.9489136e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_0 - pr) + (2.9485673e-06f) * x2_0) + (3.462901e-10f) * x1_0) + (3.462901e-10f) * x2_0) + ((-2.518078e-14f) * h[0] + (2.9489136e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_1 - pr) + (-2.5197864e-05f) * x2_1) + (-2.2901077e-09f) * x1_1) + (-2.2901077e-09f) * x2_1) + ((7.3854676e-13f) * h[1] + (-2.5200154e-05f) * l[1]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_2 - pr) + (-1.9464642e-06f) * x2_2) + (-1.2823875e-10f) * x1_2) + (-1.2823875e-10f) * x2_2) + ((7.256473e-14f) * h[2] + (-1.9465924e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_3 - pr) + (2.2493303e-05f) * x2_3) + (2.3628672e-09f) * x1_3) + (2.3628672e-09f) * x2_3) + ((-1.0559781e-13f) * h[3] + (2.2495666e-05f) * l[3]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_4 - pr) + (-1.0854565e-06f) * x2_4) + (-2.7591796e-10f) * x1_4) + (-2.7591796e-10f) * x2_4) + ((-3.9751632e-14f) * h[4] + (-1.0857324e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 0.0010943204f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0010938644f) * x1_5 - pr) + (0.0010938644f) * x2_5) + (4.5599882e-07f) * x1_5) + (4.5599882e-07f) * x2_5) + ((-3.733931e-11f) * h[5] + (0.0010943204f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void rexrov_analysis_f32_dw_jt_minv_(const float eta[6], const float p[6], float pb[6], float nu[6])
{
    float h[6];
    float l[6];
    int i;
    float s_h[3];
    float s_l[3];
    float c_h[3];
    float c_l[3];
    for (i = 0; i < 6; ++i) {
        h[i] = p[i];
        l[i] = 0.0f;
    }
    for (i = 0; i < 3; ++i) {
        float sv[2];
        float cv[2];
        rexrov_analysis_f32_dw_sincos_(eta[3 + i], sv, cv);
        s_h[i] = sv[0];
        s_l[i] = sv[1];
        c_h[i] = cv[0];
        c_l[i] = cv[1];
    }
    {
        float sa_h;
        float sa_l;
        float sb_h;
        float sb_l;
        float ca_h;
        float ca_l;
        float cb_h;
        float cb_l;
        {
            union { float v; uint32_t u; } w1_m;
            w1_m.v = s_h[2];
            w1_m.u &= UINT32_C(0xFFFFF000);
            const float w1_1 = w1_m.v;
            const float w1_2 = s_h[2] - w1_1;
            union { float v; uint32_t u; } w2_m;
            w2_m.v = h[0];
            w2_m.u &= UINT32_C(0xFFFFF000);
            const float w2_1 = w2_m.v;
            const float w2_2 = h[0] - w2_1;
            const float p_ = s_h[2] * h[0];
            const float e_ = ((((w1_1 * w2_1 - p_) + w1_1 * w2_2) + w1_2 * w2_1) + w1_2 * w2_2) + (s_h[2] * l[0] + s_l[2] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { float v; uint32_t u; } w3_m;
            w3_m.v = s_h[2];
            w3_m.u &= UINT32_C(0xFFFFF000);
            const float w3_1 = w3_m.v;
            const float w3_2 = s_h[2] - w3_1;
            union { float v; uint32_t u; } w4_m;
            w4_m.v = h[1];
            w4_m.u &= UINT32_C(0xFFFFF000);
            const float w4_1 = w4_m.v;
            const float w4_2 = h[1] - w4_1;
            const float p_ = s_h[2] * h[1];
            const float e_ = ((((w3_1 * w4_1 - p_) + w3_1 * w4_2) + w3_2 * w4_1) + w3_2 * w4_2) + (s_h[2] * l[1] + s_l[2] * h[1]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { float v; uint32_t u; } w5_m;
            w5_m.v = c_h[2];
            w5_m.u &= UINT32_C(0xFFFFF000);
            const float w5_1 = w5_m.v;
            const float w5_2 = c_h[2] - w5_1;
            union { float v; uint32_t u; } w6_m;
            w6_m.v = h[0];
            w6_m.u &= UINT32_C(0xFFFFF000);
            const float w6_1 = w6_m.v;
            const float w6_2 = h[0] - w6_1;
            const float p_ = c_h[2] * h[0];
            const float e_ = ((((w5_1 * w6_1 - p_) + w5_1 * w6_2) + w5_2 * w6_1) + w5_2 * w6_2) + (c_h[2] * l[0] + c_l[2] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { float v; uint32_t u; } w7_m;
            w7_m.v = c_h[2];
            w7_m.u &= UINT32_C(0xFFFFF000);
            const float w7_1 = w7_m.v;
            const float w7_2 = c_h[2] - w7_1;
            union { float v; uint32_t u; } w8_m;
            w8_m.v = h[1];
            w8_m.u &= UINT32_C(0xFFFFF000);
            const float w8_1 = w8_m.v;
            const float w8_2 = h[1] - w8_1;
            const float p_ = c_h[2] * h[1];
            const float e_ = ((((w7_1 * w8_1 - p_) + w7_1 * w8_2) + w7_2 * w8_1) + w7_2 * w8_2) + (c_h[2] * l[1] + c_l[2] * h[1]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const float s_ = ca_h + sb_h;
            const float z_ = s_ - ca_h;
            const float e_ = ((ca_h - (s_ - z_)) + (sb_h - z_)) + (ca_l + sb_l);
            h[0] = s_ + e_;
            l[0] = e_ - (h[0] - s_);
        }
        {
            const float s_ = cb_h + -sa_h;
            const float z_ = s_ - cb_h;
            const float e_ = ((cb_h - (s_ - z_)) + (-sa_h - z_)) + (cb_l + -sa_l);
            h[1] = s_ + e_;
            l[1] = e_ - (h[1] - s_);
        }
    }
    {
        float sa_h;
        float sa_l;
        float sb_h;
        float sb_l;
        float ca_h;
        float ca_l;
        float cb_h;
        float cb_l;
        {
            union { float v; uint32_t u; } w9_m;
            w9_m.v = s_h[1];
            w9_m.u &= UINT32_C(0xFFFFF000);
            const float w9_1 = w9_m.v;
            const float w9_2 = s_h[1] - w9_1;
            union { float v; uint32_t u; } w10_m;
            w10_m.v = h[0];
            w10_m.u &= UINT32_C(0xFFFFF000);
            const float w10_1 = w10_m.v;
            const float w10_2 = h[0] - w10_1;
            const float p_ = s_h[1] * h[0];
            const float e_ = ((((w9_1 * w10_1 - p_) + w9_1 * w10_2) + w9_2 * w10_1) + w9_2 * w10_2) + (s_h[1] * l[0] + s_l[1] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { float v; uint32_t u; } w11_m;
            w11_m.v = s_h[1];
            w11_m.u &= UINT32_C(0xFFFFF000);
            const float w11_1 = w11_m.v;
            const float w11_2 = s_h[1] - w11_1;
            union { float v; uint32_t u; } w12_m;
            w12_m.v = h[2];
            w12_m.u &= UINT32_C(0xFFFFF000);
            const float w12_1 = w12_m.v;
            const float w12_2 = h[2] - w12_1;
            const float p_ = s_h[1] * h[2];
            const float e_ = ((((w11_1 * w12_1 - p_) + w11_1 * w12_2) + w11_2 * w12_1) + w11_2 * w12_2) + (s_h[1] * l[2] + s_l[1] * h[2]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { float v; uint32_t u; } w13_m;
            w13_m.v = c_h[1];
            w13_m.u &= UINT32_C(0xFFFFF000);
            const float w13_1 = w13_m.v;
            const float w13_2 = c_h[1] - w13_1;
            union { float v; uint32_t u; } w14_m;
            w14_m.v = h[0];
            w14_m.u &= UINT32_C(0xFFFFF000);
            const float w14_1 = w14_m.v;
            const float w14_2 = h[0] - w14_1;
            const float p_ = c_h[1] * h[0];
            const float e_ = ((((w13_1 * w14_1 - p_) + w13_1 * w14_2) + w13_2 * w14_1) + w13_2 * w14_2) + (c_h[1] * l[0] + c_l[1] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { float v; uint32_t u; } w15_m;
            w15_m.v = c_h[1];
            w15_m.u &= UINT32_C(0xFFFFF000);
            const float w15_1 = w15_m.v;
            const float w15_2 = c_h[1] - w15_1;
            union { float v; uint32_t u; } w16_m;
            w16_m.v = h[2];
            w16_m.u &= UINT32_C(0xFFFFF000);
            const float w16_1 = w16_m.v;
            const float w16_2 = h[2] - w16_1;
            const float p_ = c_h[1] * h[2];
            const float e_ = ((((w15_1 * w16_1 - p_) + w15_1 * w16_2) + w15_2 * w16_1) + w15_2 * w16_2) + (c_h[1] * l[2] + c_l[1] * h[2]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const float s_ = ca_h + -sb_h;
            const float z_ = s_ - ca_h;
            const float e_ = ((ca_h - (s_ - z_)) + (-sb_h - z_)) + (ca_l + -sb_l);
            h[0] = s_ + e_;
            l[0] = e_ - (h[0] - s_);
        }
        {
            const float s_ = cb_h + sa_h;
            const float z_ = s_ - cb_h;
            const float e_ = ((cb_h - (s_ - z_)) + (sa_h - z_)) + (cb_l + sa_l);
            h[2] = s_ + e_;
            l[2] = e_ - (h[2] - s_);
        }
    }
    {
        float t_h;
        float t_l;
        {
            union { float v; uint32_t u; } w17_m;
            w17_m.v = s_h[1];
            w17_m.u &= UINT32_C(0xFFFFF000);
            const float w17_1 = w17_m.v;
            const float w17_2 = s_h[1] - w17_1;
            union { float v; uint32_t u; } w18_m;
            w18_m.v = h[3];
            w18_m.u &= UINT32_C(0xFFFFF000);
            const float w18_1 = w18_m.v;
            const float w18_2 = h[3] - w18_1;
            const float p_ = s_h[1] * h[3];
            const float e_ = ((((w17_1 * w18_1 - p_) + w17_1 * w18_2) + w17_2 * w18_1) + w17_2 * w18_2) + (s_h[1] * l[3] + s_l[1] * h[3]);
            t_h = p_ + e_;
            t_l = e_ - (t_h - p_);
        }
        {
            const float s_ = t_h + h[5];
            const float z_ = s_ - t_h;
            const float e_ = ((t_h - (s_ - z_)) + (h[5] - z_)) + (t_l + l[5]);
            t_h = s_ + e_;
            t_l = e_ - (t_h - s_);
        }
        {
            const float q = t_h / c_h[1];
            float m_h;
            float m_l;
            float d_h;
            float d_l;
            {
                union { float v; uint32_t u; } w19_m;
                w19_m.v = q;
                w19_m.u &= UINT32_C(0xFFFFF000);
                const float w19_1 = w19_m.v;
                const float w19_2 = q - w19_1;
                union { float v; uint32_t u; } w20_m;
                w20_m.v = c_h[1];
                w20_m.u &= UINT32_C(0xFFFFF000);
                const float w20_1 = w20_m.v;
                const float w20_2 = c_h[1] - w20_1;
                const float p_ = q * c_h[1];
                const float e_ = ((((w19_1 * w20_1 - p_) + w19_1 * w20_2) + w19_2 * w20_1) + w19_2 * w20_2) + (q * c_l[1] + 0.0f * c_h[1]);
                m_h = p_ + e_;
                m_l = e_ - (m_h - p_);
            }
            {
                const float s_ = t_h + -m_h;
                const float z_ = s_ - t_h;
                const float e_ = ((t_h - (s_ - z_)) + (-m_h - z_)) + (t_l + -m_l);
                d_h = s_ + e_;
                d_l = e_ - (d_h - s_);
            }
            const float q2 = (d_h + d_l) / c_h[1];
            h[5] = q + q2;
            l[5] = q2 - (h[5] - q);
        }
    }
    {
        float sa_h;
        float sa_l;
        float sb_h;
        float sb_l;
        float ca_h;
        float ca_l;
        float cb_h;
        float cb_l;
        {
            union { float v; uint32_t u; } w21_m;
            w21_m.v = s_h[0];
            w21_m.u &= UINT32_C(0xFFFFF000);
            const float w21_1 = w21_m.v;
            const float w21_2 = s_h[0] - w21_1;
            union { float v; uint32_t u; } w22_m;
            w22_m.v = h[1];
            w22_m.u &= UINT32_C(0xFFFFF000);
            const float w22_1 = w22_m.v;
            const float w22_2 = h[1] - w22_1;
            const float p_ = s_h[0] * h[1];
            const float e_ = ((((w21_1 * w22_1 - p_) + w21_1 * w22_2) + w21_2 * w22_1) + w21_2 * w22_2) + (s_h[0] * l[1] + s_l[0] * h[1]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { float v; uint32_t u; } w23_m;
            w23_m.v = s_h[0];
            w23_m.u &= UINT32_C(0xFFFFF000);
            const float w23_1 = w23_m.v;
            const float w23_2 = s_h[0] - w23_1;
            union { float v; uint32_t u; } w24_m;
            w24_m.v = h[2];
            w24_m.u &= UINT32_C(0xFFFFF000);
            const float w24_1 = w24_m.v;
            const float w24_2 = h[2] - w24_1;
            const float p_ = s_h[0] * h[2];
            const float e_ = ((((w23_1 * w24_1 - p_) + w23_1 * w24_2) + w23_2 * w24_1) + w23_2 * w24_2) + (s_h[0] * l[2] + s_l[0] * h[2]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { float v; uint32_t u; } w25_m;
            w25_m.v = c_h[0];
            w25_m.u &= UINT32_C(0xFFFFF000);
            const float w25_1 = w25_m.v;
            const float w25_2 = c_h[0] - w25_1;
            union { float v; uint32_t u; } w26_m;
            w26_m.v = h[1];
            w26_m.u &= UINT32_C(0xFFFFF000);
            const float w26_1 = w26_m.v;
            const float w26_2 = h[1] - w26_1;
            const float p_ = c_h[0] * h[1];
            const float e_ = ((((w25_1 * w26_1 - p_) + w25_1 * w26_2) + w25_2 * w26_1) + w25_2 * w26_2) + (c_h[0] * l[1] + c_l[0] * h[1]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { float v; uint32_t u; } w27_m;
            w27_m.v = c_h[0];
            w27_m.u &= UINT32_C(0xFFFFF000);
            const float w27_1 = w27_m.v;
            const float w27_2 = c_h[0] - w27_1;
            union { float v; uint32_t u; } w28_m;
            w28_m.v = h[2];
            w28_m.u &= UINT32_C(0xFFFFF000);
            const float w28_1 = w28_m.v;
            const float w28_2 = h[2] - w28_1;
            const float p_ = c_h[0] * h[2];
            const float e_ = ((((w27_1 * w28_1 - p_) + w27_1 * w28_2) + w27_2 * w28_1) + w27_2 * w28_2) + (c_h[0] * l[2] + c_l[0] * h[2]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const float s_ = ca_h + sb_h;
            const float z_ = s_ - ca_h;
            const float e_ = ((ca_h - (s_ - z_)) + (sb_h - z_)) + (ca_l + sb_l);
            h[1] = s_ + e_;
            l[1] = e_ - (h[1] - s_);
        }
        {
            const float s_ = cb_h + -sa_h;
            const float z_ = s_ - cb_h;
            const float e_ = ((cb_h - (s_ - z_)) + (-sa_h - z_)) + (cb_l + -sa_l);
            h[2] = s_ + e_;
            l[2] = e_ - (h[2] - s_);
        }
    }
    {
        float sa_h;
        float sa_l;
        float sb_h;
        float sb_l;
        float ca_h;
        float ca_l;
        float cb_h;
        float cb_l;
        {
            union { float v; uint32_t u; } w29_m;
            w29_m.v = s_h[0];
            w29_m.u &= UINT32_C(0xFFFFF000);
            const float w29_1 = w29_m.v;
            const float w29_2 = s_h[0] - w29_1;
            union { float v; uint32_t u; } w30_m;
            w30_m.v = h[5];
            w30_m.u &= UINT32_C(0xFFFFF000);
            const float w30_1 = w30_m.v;
            const float w30_2 = h[5] - w30_1;
            const float p_ = s_h[0] * h[5];
            const float e_ = ((((w29_1 * w30_1 - p_) + w29_1 * w30_2) + w29_2 * w30_1) + w29_2 * w30_2) + (s_h[0] * l[5] + s_l[0] * h[5]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { float v; uint32_t u; } w31_m;
            w31_m.v = s_h[0];
            w31_m.u &= UINT32_C(0xFFFFF000);
            const float w31_1 = w31_m.v;
            const float w31_2 = s_h[0] - w31_1;
            union { float v; uint32_t u; } w32_m;
            w32_m.v = h[4];
            w32_m.u &= UINT32_C(0xFFFFF000);
            const float w32_1 = w32_m.v;
            const float w32_2 = h[4] - w32_1;
            const float p_ = s_h[0] * h[4];
            const float e_ = ((((w31_1 * w32_1 - p_) + w31_1 * w32_2) + w31_2 * w32_1) + w31_2 * w32_2) + (s_h[0] * l[4] + s_l[0] * h[4]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { float v; uint32_t u; } w33_m;
            w33_m.v = c_h[0];
            w33_m.u &= UINT32_C(0xFFFFF000);
            const float w33_1 = w33_m.v;
            const float w33_2 = c_h[0] - w33_1;
            union { float v; uint32_t u; } w34_m;
            w34_m.v = h[5];
            w34_m.u &= UINT32_C(0xFFFFF000);
            const float w34_1 = w34_m.v;
            const float w34_2 = h[5] - w34_1;
            const float p_ = c_h[0] * h[5];
            const float e_ = ((((w33_1 * w34_1 - p_) + w33_1 * w34_2) + w33_2 * w34_1) + w33_2 * w34_2) + (c_h[0] * l[5] + c_l[0] * h[5]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { float v; uint32_t u; } w35_m;
            w35_m.v = c_h[0];
            w35_m.u &= UINT32_C(0xFFFFF000);
            const float w35_1 = w35_m.v;
            const float w35_2 = c_h[0] - w35_1;
            union { float v; uint32_t u; } w36_m;
            w36_m.v = h[4];
            w36_m.u &= UINT32_C(0xFFFFF000);
            const float w36_1 = w36_m.v;
            const float w36_2 = h[4] - w36_1;
            const float p_ = c_h[0] * h[4];
            const float e_ = ((((w35_1 * w36_1 - p_) + w35_1 * w36_2) + w35_2 * w36_1) + w35_2 * w36_2) + (c_h[0] * l[4] + c_l[0] * h[4]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const float s_ = ca_h + -sb_h;
            const float z_ = s_ - ca_h;
            const float e_ = ((ca_h - (s_ - z_)) + (-sb_h - z_)) + (ca_l + -sb_l);
            h[5] = s_ + e_;
            l[5] = e_ - (h[5] - s_);
        }
        {
            const float s_ = cb_h + sa_h;
            const float z_ = s_ - cb_h;
            const float e_ = ((cb_h - (s_ - z_)) + (sa_h - z_)) + (cb_l + sa_l);
            h[4] = s_ + e_;
            l[4] = e_ - (h[4] - s_);
        }
    }
    for (i = 0; i < 6; ++i) {
        pb[i] = h[i];
    }
    union { float v; uint32_t u; } w37_m;
    w37_m.v = h[0];
    w37_m.u &= UINT32_C(0xFFFFF000);
    const float w37_1 = w37_m.v;
    const float w37_2 = h[0] - w37_1;
    const float x1_0 = w37_1;
    const float x2_0 = w37_2;
    union { float v; uint32_t u; } w38_m;
    w38_m.v = h[1];
    w38_m.u &= UINT32_C(0xFFFFF000);
    const float w38_1 = w38_m.v;
    const float w38_2 = h[1] - w38_1;
    const float x1_1 = w38_1;
    const float x2_1 = w38_2;
    union { float v; uint32_t u; } w39_m;
    w39_m.v = h[2];
    w39_m.u &= UINT32_C(0xFFFFF000);
    const float w39_1 = w39_m.v;
    const float w39_2 = h[2] - w39_1;
    const float x1_2 = w39_1;
    const float x2_2 = w39_2;
    union { float v; uint32_t u; } w40_m;
    w40_m.v = h[3];
    w40_m.u &= UINT32_C(0xFFFFF000);
    const float w40_1 = w40_m.v;
    const float w40_2 = h[3] - w40_1;
    const float x1_3 = w40_1;
    const float x2_3 = w40_2;
    union { float v; uint32_t u; } w41_m;
    w41_m.v = h[4];
    w41_m.u &= UINT32_C(0xFFFFF000);
    const float w41_1 = w41_m.v;
    const float w41_2 = h[4] - w41_1;
    const float x1_4 = w41_1;
    const float x2_4 = w41_2;
    union { float v; uint32_t u; } w42_m;
    w42_m.v = h[5];
    w42_m.u &= UINT32_C(0xFFFFF000);
    const float w42_1 = w42_m.v;
    const float w42_2 = h[5] - w42_1;
    const float x1_5 = w42_1;
    const float x2_5 = w42_2;
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.00038138093f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00038135052f) * x1_0 - pr) + (0.00038135052f) * x2_0) + (3.0413503e-08f) * x1_0) + (3.0413503e-08f) * x2_0) + ((9.995352e-12f) * h[0] + (0.00038138093f) * l[0]));
            s = t;
        }
        {
            const float pr = 1.1109436e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_1 - pr) + (1.1106022e-06f) * x2_1) + (3.4140157e-10f) * x1_1) + (3.4140157e-10f) * x2_1) + ((-2.8255743e-14f) * h[1] + (1.1109436e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 9.984353e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_2 - pr) + (9.983778e-06f) * x2_2) + (5.7480065e-10f) * x1_2) + (5.7480065e-10f) * x2_2) + ((1.206218e-13f) * h[2] + (9.984353e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -3.0824172e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_3 - pr) + (-3.0817464e-06f) * x2_3) + (-6.7075234e-10f) * x1_3) + (-6.7075234e-10f) * x2_3) + ((3.0119204e-15f) * h[3] + (-3.0824172e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.0906067e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_4 - pr) + (4.0903687e-05f) * x2_4) + (2.3792381e-09f) * x1_4) + (2.3792381e-09f) * x2_4) + ((-5.762369e-13f) * h[4] + (4.0906067e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.9489136e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_5 - pr) + (2.9485673e-06f) * x2_5) + (3.462901e-10f) * x1_5) + (3.462901e-10f) * x2_5) + ((-2.518078e-14f) * h[5] + (2.9489136e-06f) * l[5]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.1109436e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_0 - pr) + (1.1106022e-06f) * x2_0) + (3.4140157e-10f) * x1_0) + (3.4140157e-10f) * x2_0) + ((-2.8255743e-14f) * h[0] + (1.1109436e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = 0.00034230947f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00034224987f) * x1_1 - pr) + (0.00034224987f) * x2_1) + (5.9604645e-08f) * x1_1) + (5.9604645e-08f) * x2_1) + ((-6.1569708e-12f) * h[1] + (0.00034230947f) * l[1]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_2 - pr) + (-2.9811636e-06f) * x2_2) + (-4.73392e-10f) * x1_2) + (-4.73392e-10f) * x2_2) + ((-7.610873e-14f) * h[2] + (-2.981637e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_3 - pr) + (-0.00013244152f) * x2_3) + (-3.3411197e-08f) * x1_3) + (-3.3411197e-08f) * x2_3) + ((-4.5544783e-12f) * h[3] + (-0.00013247493f) * l[3]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_4 - pr) + (-2.73576e-07f) * x2_4) + (-2.643219e-11f) * x1_4) + (-2.643219e-11f) * x2_4) + ((1.2592111e-14f) * h[4] + (-2.7360244e-07f) * l[4]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_5 - pr) + (-2.5197864e-05f) * x2_5) + (-2.2901077e-09f) * x1_5) + (-2.2901077e-09f) * x2_5) + ((7.3854676e-13f) * h[5] + (-2.5200154e-05f) * l[5]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 9.984353e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_0 - pr) + (9.983778e-06f) * x2_0) + (5.7480065e-10f) * x1_0) + (5.7480065e-10f) * x2_0) + ((1.206218e-13f) * h[0] + (9.984353e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_1 - pr) + (-2.9811636e-06f) * x2_1) + (-4.73392e-10f) * x1_1) + (-4.73392e-10f) * x2_1) + ((-7.610873e-14f) * h[1] + (-2.981637e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.00018440242f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00018435717f) * x1_2 - pr) + (0.00018435717f) * x2_2) + (4.5256456e-08f) * x1_2) + (4.5256456e-08f) * x2_2) + ((5.9252213e-12f) * h[2] + (0.00018440242f) * l[2]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_3 - pr) + (4.6694186e-07f) * x2_3) + (6.448886e-11f) * x1_3) + (6.448886e-11f) * x2_3) + ((1.1779635e-14f) * h[3] + (4.6700634e-07f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_4 - pr) + (4.452467e-05f) * x2_4) + (1.12486305e-08f) * x1_4) + (1.12486305e-08f) * x2_4) + ((9.269656e-13f) * h[4] + (4.453592e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_5 - pr) + (-1.9464642e-06f) * x2_5) + (-1.2823875e-10f) * x1_5) + (-1.2823875e-10f) * x2_5) + ((7.256473e-14f) * h[5] + (-1.9465924e-06f) * l[5]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -3.0824172e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_0 - pr) + (-3.0817464e-06f) * x2_0) + (-6.7075234e-10f) * x1_0) + (-6.7075234e-10f) * x2_0) + ((3.0119204e-15f) * h[0] + (-3.0824172e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_1 - pr) + (-0.00013244152f) * x2_1) + (-3.3411197e-08f) * x1_1) + (-3.3411197e-08f) * x2_1) + ((-4.5544783e-12f) * h[1] + (-0.00013247493f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_2 - pr) + (4.6694186e-07f) * x2_2) + (6.448886e-11f) * x1_2) + (6.448886e-11f) * x2_2) + ((1.1779635e-14f) * h[2] + (4.6700634e-07f) * l[2]));
            s = t;
        }
        {
            const float pr = 0.0009946474f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0009942055f) * x1_3 - pr) + (0.0009942055f) * x2_3) + (4.4191256e-07f) * x1_3) + (4.4191256e-07f) * x2_3) + ((9.062461e-12f) * h[3] + (0.0009946474f) * l[3]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_4 - pr) + (6.271526e-06f) * x2_4) + (1.1132215e-09f) * x1_4) + (1.1132215e-09f) * x2_4) + ((-1.7792477e-13f) * h[4] + (6.2726394e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_5 - pr) + (2.2493303e-05f) * x2_5) + (2.3628672e-09f) * x1_5) + (2.3628672e-09f) * x2_5) + ((-1.0559781e-13f) * h[5] + (2.2495666e-05f) * l[5]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 4.0906067e-05f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_0 - pr) + (4.0903687e-05f) * x2_0) + (2.3792381e-09f) * x1_0) + (2.3792381e-09f) * x2_0) + ((-5.762369e-13f) * h[0] + (4.0906067e-05f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_1 - pr) + (-2.73576e-07f) * x2_1) + (-2.643219e-11f) * x1_1) + (-2.643219e-11f) * x2_1) + ((1.2592111e-14f) * h[1] + (-2.7360244e-07f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_2 - pr) + (4.452467e-05f) * x2_2) + (1.12486305e-08f) * x1_2) + (1.12486305e-08f) * x2_2) + ((9.269656e-13f) * h[2] + (4.453592e-05f) * l[2]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_3 - pr) + (6.271526e-06f) * x2_3) + (1.1132215e-09f) * x1_3) + (1.1132215e-09f) * x2_3) + ((-1.7792477e-13f) * h[3] + (6.2726394e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 0.000625609f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00062537193f) * x1_4 - pr) + (0.00062537193f) * x2_4) + (2.370798e-07f) * x1_4) + (2.370798e-07f) * x2_4) + ((-2.3052098e-11f) * h[4] + (0.000625609f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_5 - pr) + (-1.0854565e-06f) * x2_5) + (-2.7591796e-10f) * x1_5) + (-2.7591796e-10f) * x2_5) + ((-3.9751632e-14f) * h[5] + (-1.0857324e-06f) * l[5]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.9489136e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_0 - pr) + (2.9485673e-06f) * x2_0) + (3.462901e-10f) * x1_0) + (3.462901e-10f) * x2_0) + ((-2.518078e-14f) * h[0] + (2.9489136e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_1 - pr) + (-2.5197864e-05f) * x2_1) + (-2.2901077e-09f) * x1_1) + (-2.2901077e-09f) * x2_1) + ((7.3854676e-13f) * h[1] + (-2.5200154e-05f) * l[1]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_2 - pr) + (-1.9464642e-06f) * x2_2) + (-1.2823875e-10f) * x1_2) + (-1.2823875e-10f) * x2_2) + ((7.256473e-14f) * h[2] + (-1.9465924e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_3 - pr) + (2.2493303e-05f) * x2_3) + (2.3628672e-09f) * x1_3) + (2.3628672e-09f) * x2_3) + ((-1.0559781e-13f) * h[3] + (2.2495666e-05f) * l[3]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_4 - pr) + (-1.0854565e-06f) * x2_4) + (-2.7591796e-10f) * x1_4) + (-2.7591796e-10f) * x2_4) + ((-3.9751632e-14f) * h[4] + (-1.0857324e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 0.0010943204f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0010938644f) * x1_5 - pr) + (0.0010938644f) * x2_5) + (4.5599882e-07f) * x1_5) + (4.5599882e-07f) * x2_5) + ((-3.733931e-11f) * h[5] + (0.0010943204f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

int rexrov_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t4;
        rexrov_analysis_f32_sincos_(phi, &t5, &t4);
        const float psi = eta[5];
        float t1;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t1, &t0);
        const float theta = eta[4];
        float t2;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t2, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        rexrov_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        rexrov_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float res[1];
        const float z = eta[2];
        res[0] = 263.51f*z - 5561.478f*cos_phi*cos_theta;
        if (!rexrov_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 1u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t4;
        rexrov_analysis_f32_sincos_(phi, &t1, &t4);
        const float psi = eta[5];
        float t2;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t6;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t6, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float t3 = t1*t2;
        const float t5 = t0*t1;
        const float t7 = 6.8773f*t6;
        const float t8 = t0*t4;
        const float t9 = 103.32f*t6;
        const float t10 = -103.32f*t3 - t5*t7 - t8*t9 + 6.8773f*t2*t4 + 2642.66f*cth*t0;
        const float t11 = cth*t0;
        const float t12 = t6*t8;
        const float t13 = t12 + t3;
        const float t14 = t2*t4;
        const float t15 = 51.29f*t14;
        const float t16 = t5*t6;
        const float t17 = -t15 - 103.32f*t11 + 51.29f*t16 + 5522.77f*t12 + 5522.77f*t3;
        const float t18 = t16 - t14;
        const float t19 = 51.29f*t3;
        const float t20 = t19 - 3084.87f*t14 - 6.8773f*t11 + 51.29f*t12 + 3084.87f*t16;
        const float t21 = cth*t2;
        const float t22 = t3*t6;
        const float t23 = t22 + t8;
        const float t24 = -t5 + t2*t4*t6;
        const float t25 = cth*t4;
        const float t26 = cth*t1;
        const float t27 = 409.44f*t6;
        const float t28 = 6.1112f*t6;
        const float t29 = -409.44f*t14 + 6.1112f*t3 + 8.5426f*t11 + t27*t5 + t28*t8;
        const float t30 = -386.42f*t12 - 386.42f*t3 - 165.54f*t11 - 5.8488f*t16 + 5.8488f*t2*t4;
        const float t31 = -7.8033f*t11 - 62.726f*t14 + 10.7745f*t12 + 10.7745f*t3 + 62.726f*t16;
        const float t32 = -6.8773f*t8 - t14*t9 - t3*t7 + 103.32f*t0*t1 + 2642.66f*cth*t2;
        const float t33 = t14*t6;
        const float t34 = -5522.77f*t5 - 103.32f*t21 + 51.29f*t8 + 5522.77f*t33 + t19*t6;
        const float t35 = -6.8773f*t21 - 51.29f*t5 + 3084.87f*t22 + 3084.87f*t8 + t15*t6;
        const float t36 = -6.1112f*t5 + 409.44f*t8 + 8.5426f*t21 + t14*t28 + t27*t3;
        const float t37 = -386.42f*t33 - 165.54f*t21 - 5.8488f*t22 - 5.8488f*t8 + 386.42f*t0*t1;
        const float t38 = -7.8033f*t21 - 10.7745f*t5 + 10.7745f*t33 + 62.726f*t22 + 62.726f*t8;
        const float t39 = -2642.66f*t6 - 6.8773f*t26 - 103.32f*t25;
        const float t40 = t9 + 51.29f*t26 + 5522.77f*t25;
        const float t41 = t7 + 51.29f*t25 + 3084.87f*t26;
        const float t42 = 8.5426f*t6;
        const float t43 = -t42 + 6.1112f*t25 + 409.44f*t26;
        const float t44 = 5.8488f*t26;
        const float t45 = 386.42f*t4;
        const float t46 = -t44 + 165.54f*t6 - cth*t45;
        const float t47 = 62.726f*t1;
        const float t48 = 10.7745f*t25 + 7.8033f*t6 + cth*t47;
        const float t49 = -11.467f*t4 + 12.391f*t1;
        const float t50 = -1060.29f*t6 - 12.391f*t25 - 11.467f*t26;
        const float t51 = -165.54f*t4 + 7.8033f*t1;
        const float t52 = -t45 - 10.7745f*t1;
        const float t53 = -t47 - 5.8488f*t4;
        const float t54 = -915.55f*t1 + 1.4838f*t4;
        const float t55 = 1.4838f*t1;
        const float t56 = -t55 + 1636.89f*t4;
        const float t57 = -t42 - 7.8033f*t25 - 165.54f*t26;
        const float t58 = -t28 - 386.42f*t26 + 10.7745f*cth*t4;
        const float t59 = -t27 - t44 + 62.726f*cth*t4;
        const float t60 = 12.391f*t6 + 915.55f*t25 + cth*t55;
        const float t61 = 11.467f*t6 + 1636.89f*t26 + 1.4838f*cth*t4;
        float res[36];
        res[0] = t10*t11 + t13*t17 + t18*t20;
        res[1] = t10*t21 + t17*t24 + t20*t23;
        res[2] = t17*t25 + t20*t26 - t10*t6;
        res[3] = t29;
        res[4] = t30*t4 - t1*t31;
        res[5] = t25*t31 + t26*t30 - t29*t6;
        res[6] = t11*t32 + t13*t34 + t18*t35;
        res[7] = t21*t32 + t23*t35 + t24*t34;
        res[8] = t25*t34 + t26*t35 - t32*t6;
        res[9] = t36;
        res[10] = t37*t4 - t1*t38;
        res[11] = t25*t38 + t26*t37 - t36*t6;
        res[12] = t11*t39 + t13*t40 + t18*t41;
        res[13] = t21*t39 + t23*t41 + t24*t40;
        res[14] = t25*t40 + t26*t41 - t39*t6;
        res[15] = t43;
        res[16] = t4*t46 - t1*t48;
        res[17] = t25*t48 + t26*t46 - t43*t6;
        res[18] = t29;
        res[19] = t36;
        res[20] = t43;
        res[21] = 1060.29f;
        res[22] = t49;
        res[23] = t50;
        res[24] = t11*t51 + t13*t52 + t18*t53;
        res[25] = t21*t51 + t23*t53 + t24*t52;
        res[26] = t25*t52 + t26*t53 - t51*t6;
        res[27] = t49;
        res[28] = t4*t56 - t1*t54;
        res[29] = t25*t54 + t26*t56 - t49*t6;
        res[30] = t11*t57 + t13*t58 + t18*t59;
        res[31] = t21*t57 + t23*t59 + t24*t58;
        res[32] = t25*t58 + t26*t59 - t57*t6;
        res[33] = t50;
        res[34] = t4*t61 - t1*t60;
        res[35] = t25*t60 + t26*t61 - t50*t6;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 3u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t6;
        rexrov_analysis_f32_sincos_(phi, &t5, &t6);
        const float psi = eta[5];
        float t3;
        float t1;
        rexrov_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const float t16 = 206.64f*q;
        const float t17 = 13.7546f*r;
        const float t18 = t16 - t17;
        const float t19 = -51.29f*q - 103.32f*p + 442.21f*r;
        const float t20 = -t11;
        const float t21 = -2880.11f*q + 51.29f*r + 6.8773f*p;
        const float t22 = -t12;
        const float t23 = t19*t20 + t21*t22 - t18*t2;
        const float t24 = 102.58f*p;
        const float t25 = -t16 - t24;
        const float t26 = -6.8773f*q + 103.32f*r + 2437.9f*p;
        const float t27 = t20*t26 + t22*t25 - t2*t21;
        const float t28 = t17 + t24;
        const float t29 = t20*t28 + t22*t26 - t19*t2;
        const float t30 = cth*t5;
        const float t31 = cth*t6;
        const float t32 = 6.1112f*q;
        const float t33 = t32 - 409.44f*r;
        const float t34 = -t33;
        const float t35 = 8.5426f*r;
        const float t36 = -t35 + 6.1112f*p;
        const float t37 = -8.5426f*q + 409.44f*p;
        const float t38 = -t37;
        const float t39 = t20*t36 + t22*t38 - t2*t34;
        const float t40 = 5.8488f*r;
        const float t41 = t5*t5;
        const float t42 = 7.8033f*q;
        const float t43 = 1.0f/cth;
        const float t44 = t0*t43;
        const float t45 = t44*t5;
        const float t46 = t42*t45;
        const float t47 = 7.8033f*r;
        const float t48 = t44*t6;
        const float t49 = t5*t5*t5;
        const float t50 = t6*t6;
        const float t51 = 165.54f*q;
        const float t52 = t41*t48;
        const float t53 = -t40 - t46 - 7.8033f*p + 386.42f*q - t35*t41 - t46*t50 - t47*t48 - t51*t52 + 8.5426f*q*t5*t6 + 165.54f*r*t0*t43*t49 + 7.8033f*r*t0*t41*t43*t6;
        const float t54 = 323.694f*p;
        const float t55 = 165.54f*r;
        const float t56 = 409.44f*r;
        const float t57 = t5*t6;
        const float t58 = q*t57;
        const float t59 = q*t45;
        const float t60 = 62.726f*r;
        const float t61 = t48*t60;
        const float t62 = t44*t49;
        const float t63 = q*t50;
        const float t64 = t45*t63;
        const float t65 = q*t52;
        const float t66 = t55 + t61 - t54 - 5.8488f*t65 + 409.44f*t58 + 62.726f*t59 + 62.726f*t64 + t40*t62 - t41*t56 - t41*t61;
        const float t67 = 16.6233f*p;
        const float t68 = r*t41;
        const float t69 = 10.7745f*q;
        const float t70 = t45*t69;
        const float t71 = r*t48;
        const float t72 = 386.42f*r;
        const float t73 = 386.42f*q;
        const float t74 = t48*t68;
        const float t75 = t67 + t70 - t51 - 10.7745f*t74 - 6.1112f*t68 + 10.7745f*t71 + t32*t57 + t50*t70 + t62*t72 - t52*t73;
        const float t76 = t20*t66 + t22*t75 - t2*t53;
        const float t77 = t45*t51;
        const float t78 = t48*t55;
        const float t79 = t6*t6*t6;
        const float t80 = t44*t79;
        const float t81 = t45*t50;
        const float t82 = t60 + t77 + t78 - t69 + 165.54f*p + t41*t78 + t47*t81 - t35*t57 - t42*t80 - t50*t77 + 8.5426f*q*t50;
        const float t83 = t40*t48;
        const float t84 = t47 + t67 + t83 - 5.8488f*t64 + 5.8488f*t59 + 409.44f*t63 + t41*t83 - t56*t57 - t60*t81 + 62.726f*q*t80;
        const float t85 = t45*t73;
        const float t86 = r*t81;
        const float t87 = t54 + t85 - t42 - 10.7745f*t86 + 386.42f*t74 + t32*t50 + t48*t72 + t69*t80 - t50*t85 - 6.1112f*r*t57;
        const float t88 = t20*t84 + t22*t87 - t2*t82;
        const float t89 = -t9;
        const float t90 = t13*t21 + t19*t89 - t18*t4;
        const float t91 = t13*t25 + t26*t89 - t21*t4;
        const float t92 = t13*t26 + t28*t89 - t19*t4;
        const float t93 = t13*t38 + t36*t89 - t34*t4;
        const float t94 = t13*t75 + t66*t89 - t4*t53;
        const float t95 = t13*t87 + t84*t89 - t4*t82;
        const float t96 = t0*t18 - t19*t30 - t21*t31;
        const float t97 = t0*t21 - t25*t31 - t26*t30;
        const float t98 = t0*t19 - t26*t31 - t28*t30;
        const float t99 = -t0*t34;
        const float t100 = -t99 - t30*t36 - t31*t38;
        const float t101 = t30*t66;
        const float t102 = t6*t75;
        const float t103 = -t101 + t0*t53 - cth*t102;
        const float t104 = t31*t87;
        const float t105 = -t104 + t0*t82 - cth*t5*t84;
        const float t106 = -t36;
        const float t107 = 11.467f*p + 11.467f*t59 + 11.467f*t71 + 11.467f*t74 + 12.391f*t86 + 1060.29f*t63 - 1060.29f*r*t5*t6 - 12.391f*q*t0*t43*t79 - 11.467f*q*t0*t43*t5*t50;
        const float t108 = -t107;
        const float t109 = r*t62;
        const float t110 = -1060.29f*t58 - 11.467f*t109 + 11.467f*t65 + 12.391f*p + 12.391f*t59 + 12.391f*t64 + 12.391f*t71 + 1060.29f*t68 - 12.391f*t48*t68;
        const float t111 = t5*t82 - t53*t6;
        const float t112 = -t102 + t5*t87;
        const float t113 = t5*t84 - t6*t66;
        const float t114 = -t110;
        const float t115 = t107*t5 - t114*t6;
        const float t116 = 2.9676f*t74;
        const float t117 = 2.9676f*p + 2.9676f*t59 + 2.9676f*t71;
        const float t118 = -t116 - t117 - 1831.1f*t86 - 24.782f*t63 + 24.782f*r*t5*t6 + 1831.1f*q*t0*t43*t79 + 2.9676f*q*t0*t43*t5*t50;
        const float t119 = -2552.44f*t74 - 721.34f*p - 721.34f*t59 - 721.34f*t71 - 12.391f*t58 - 11.467f*t63 - 1.4838f*t109 - 1.4838f*t86 + 12.391f*r*t41 + 11.467f*r*t5*t6 + 1.4838f*q*t0*t43*t79 + 1.4838f*q*t0*t41*t43*t6 + 2552.44f*q*t0*t43*t5*t50;
        const float t120 = t119*t6;
        const float t121 = -t120 + t118*t5;
        const float t122 = t117 - t116 - 3273.78f*t109 - 22.934f*t58 + 2.9676f*t64 + 22.934f*t68 + 3273.78f*t65;
        const float t123 = t119*t5 - t122*t6;
        const float t124 = -t99 - t30*t53 - t31*t82;
        const float t125 = -t104 + t0*t38 - t30*t75;
        const float t126 = -t101 + t0*t36 - t31*t84;
        const float t127 = -t107*t31 - t114*t30;
        const float t128 = t0*t107 - t118*t31 - cth*t119*t5;
        const float t129 = t0*t114 - cth*t120 - t122*t30;
        float res[36];
        res[0] = t11*t29 + t12*t27 + t2*t23;
        res[1] = t14*t27 + t23*t4 + t29*t9;
        res[2] = t27*t31 + t29*t30 - t0*t23;
        res[3] = t39;
        res[4] = t6*t76 - t5*t88;
        res[5] = t30*t76 + t31*t88 - t0*t39;
        res[6] = t11*t92 + t12*t91 + t2*t90;
        res[7] = t14*t91 + t4*t90 + t9*t92;
        res[8] = t30*t92 + t31*t91 - t0*t90;
        res[9] = t93;
        res[10] = t6*t94 - t5*t95;
        res[11] = t30*t94 + t31*t95 - t0*t93;
        res[12] = t11*t98 + t12*t97 + t2*t96;
        res[13] = t14*t97 + t4*t96 + t9*t98;
        res[14] = t30*t98 + t31*t97 - t0*t96;
        res[15] = t100;
        res[16] = t103*t6 - t105*t5;
        res[17] = t103*t30 + t105*t31 - t0*t100;
        res[18] = t106*t11 + t12*t37 + t2*t33;
        res[19] = t106*t9 + t14*t37 + t33*t4;
        res[20] = t106*t30 + t31*t37 - t0*t33;
        res[21] = 0.0f;
        res[22] = t110*t6 - t108*t5;
        res[23] = t108*t31 + t110*t30;
        res[24] = t11*t113 + t111*t2 + t112*t12;
        res[25] = t111*t4 + t112*t14 + t113*t9;
        res[26] = t112*t31 + t113*t30 - t0*t111;
        res[27] = t115;
        res[28] = t123*t6 - t121*t5;
        res[29] = t121*t31 + t123*t30 - t0*t115;
        res[30] = t11*t126 + t12*t125 + t124*t2;
        res[31] = t124*t4 + t125*t14 + t126*t9;
        res[32] = t125*t31 + t126*t30 - t0*t124;
        res[33] = t127;
        res[34] = t129*t6 - t128*t5;
        res[35] = t128*t31 + t129*t30 - t0*t127;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        rexrov_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        rexrov_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const float t16 = 103.32f*q;
        const float t17 = 6.8773f*r;
        const float t18 = t17 - t16;
        const float t19 = -51.29f*r + 5522.77f*q;
        const float t20 = -3084.87f*r + 51.29f*q;
        const float t21 = t12*t20 + t13*t19 + t18*t2;
        const float t22 = -2642.66f*q - 6.8773f*p;
        const float t23 = 51.29f*p;
        const float t24 = t16 + t23;
        const float t25 = 6.8773f*q + 3084.87f*p;
        const float t26 = t12*t25 + t13*t24 + t2*t22;
        const float t27 = 103.32f*p + 2642.66f*r;
        const float t28 = -5522.77f*p - 103.32f*r;
        const float t29 = -t17 - t23;
        const float t30 = t12*t29 + t13*t28 + t2*t27;
        const float t31 = cth*t7;
        const float t32 = cth*t5;
        const float t33 = 409.44f*p;
        const float t34 = 5.8488f*q;
        const float t35 = 62.726f*r;
        const float t36 = -6.8773f*u + 51.29f*w + 3084.87f*v;
        const float t37 = t35 + t36;
        const float t38 = t37 - t34;
        const float t39 = t33 + t38;
        const float t40 = 6.1112f*p;
        const float t41 = 10.7745f*r;
        const float t42 = 386.42f*q;
        const float t43 = -103.32f*u + 51.29f*v + 5522.77f*w;
        const float t44 = t43 - t42;
        const float t45 = t41 + t44;
        const float t46 = -t40 - t45;
        const float t47 = t12*t46 + t13*t39;
        const float t48 = 386.42f*p;
        const float t49 = t7*t7;
        const float t50 = 6.1112f*q;
        const float t51 = 1.0f/cth;
        const float t52 = t0*t51;
        const float t53 = t5*t52;
        const float t54 = t52*t7;
        const float t55 = 386.42f*r;
        const float t56 = t7*t7*t7;
        const float t57 = t52*t56;
        const float t58 = q*t57;
        const float t59 = t5*t5;
        const float t60 = r*t59;
        const float t61 = t54*t60;
        const float t62 = -t48 - 10.7745f*t58 - 386.42f*t61 - t42*t53 - t49*t50 - t54*t55 + 6.1112f*r*t5*t7 + 386.42f*q*t0*t49*t5*t51 + 10.7745f*r*t0*t49*t5*t51;
        const float t63 = q*t49;
        const float t64 = 165.54f*q;
        const float t65 = 165.54f*r;
        const float t66 = t54*t65;
        const float t67 = 7.8033f*r;
        const float t68 = t49*t53;
        const float t69 = -t38 - t66 - 8.5426f*t63 - 574.98f*p - t53*t64 - t59*t66 - t67*t68 + 8.5426f*r*t5*t7 + 7.8033f*q*t0*t51*t56 + 165.54f*q*t0*t49*t5*t51;
        const float t70 = 5.8488f*r;
        const float t71 = 2642.66f*u;
        const float t72 = 103.32f*w;
        const float t73 = 6.8773f*v;
        const float t74 = t72 + t73 - t71;
        const float t75 = t64 + t74;
        const float t76 = t67 - 2.6938f*p;
        const float t77 = -t75 - t76 - 62.726f*t58 - 409.44f*t63 - 5.8488f*t61 - t34*t53 - t54*t70 + 409.44f*r*t5*t7 + 5.8488f*q*t0*t49*t5*t51 + 62.726f*r*t0*t49*t5*t51;
        const float t78 = t12*t77 + t13*t62 + t2*t69;
        const float t79 = 62.726f*p;
        const float t80 = t5*t7;
        const float t81 = q*t80;
        const float t82 = q*t53;
        const float t83 = t5*t5*t5;
        const float t84 = t52*t83;
        const float t85 = t53*t63;
        const float t86 = -t79 - 62.726f*t82 - 62.726f*t85 - 409.44f*t81 - t35*t54 - t70*t84 + 409.44f*r*t59 + 5.8488f*q*t0*t51*t59*t7 + 62.726f*r*t0*t51*t59*t7;
        const float t87 = 7.8033f*q;
        const float t88 = t53*t87;
        const float t89 = t54*t67;
        const float t90 = t54*t59;
        const float t91 = t45 + t88 + t89 - 8.5426f*t81 + 13.9145f*p + 8.5426f*t60 + t49*t88 + t64*t90 - t59*t89 - t65*t84;
        const float t92 = 19.3171f*p;
        const float t93 = t64 + t67 + t72 + t73 - t71 - t92 - 10.7745f*t82 - 10.7745f*t85 - t41*t54 - t50*t80 - t55*t84 + 6.1112f*r*t59 + 386.42f*q*t0*t51*t59*t7 + 10.7745f*r*t0*t51*t59*t7;
        const float t94 = t12*t86 + t13*t93 + t2*t91;
        const float t95 = t10*t20 + t14*t19 + t18*t4;
        const float t96 = t10*t25 + t14*t24 + t22*t4;
        const float t97 = t10*t29 + t14*t28 + t27*t4;
        const float t98 = t10*t46 + t14*t39;
        const float t99 = t10*t77 + t14*t62 + t4*t69;
        const float t100 = t10*t86 + t14*t93 + t4*t91;
        const float t101 = t19*t31 + t20*t32 - t0*t18;
        const float t102 = t24*t31 + t25*t32 - t0*t22;
        const float t103 = t28*t31 + t29*t32 - t0*t27;
        const float t104 = t31*t39 + t32*t46;
        const float t105 = t31*t62 + t32*t77 - t0*t69;
        const float t106 = t31*t93 + t32*t86 - t0*t91;
        const float t107 = t50 - 409.44f*r;
        const float t108 = -t37 - 2.6938f*q;
        const float t109 = t44 + 19.3171f*r;
        const float t110 = -t0*t107;
        const float t111 = 1636.89f*q;
        const float t112 = 1.4838f*r;
        const float t113 = 165.54f*u;
        const float t114 = 5.8488f*v;
        const float t115 = 386.42f*w;
        const float t116 = 11.467f*q;
        const float t117 = 11.467f*r;
        const float t118 = 12.391f*r;
        const float t119 = 11.467f*t60;
        const float t120 = t113 + t114 + t115 - t111 - t112 - 1060.29f*t63 - t116*t53 - t117*t54 - t118*t68 - t119*t54 + 1060.29f*r*t5*t7 + 12.391f*q*t0*t51*t56 + 11.467f*q*t0*t49*t5*t51;
        const float t121 = t118*t59;
        const float t122 = 12.391f*t63;
        const float t123 = 1.4838f*q;
        const float t124 = 915.55f*r;
        const float t125 = t123 + t124 - 7.8033f*u + 10.7745f*w + 62.726f*v;
        const float t126 = t125 - 1060.29f*t81 + 12.391f*t82 + 1060.29f*t60 + t116*t90 + t118*t54 + t122*t53 - t117*t84 - t121*t54;
        const float t127 = -t40 - t43 - 4.9257f*r;
        const float t128 = t33 + t36 + 4.9257f*q;
        const float t129 = t127*t7 - t128*t5;
        const float t130 = t79 + t87;
        const float t131 = -t74 - t76;
        const float t132 = t131*t7 - t130*t5;
        const float t133 = t48 - t65;
        const float t134 = t75 - t92;
        const float t135 = t133*t7 - t134*t5;
        const float t136 = t111 + t112 - t113 - t114 - t115 - 11.467f*p;
        const float t137 = -t125 + 12.391f*p;
        const float t138 = t137*t7 - t136*t5;
        const float t139 = t123*t53;
        const float t140 = t139*t49;
        const float t141 = t112*t54;
        const float t142 = t139 + t141 + 1.4838f*p;
        const float t143 = -t119 - t140 - t142 - t111*t90 + 11.467f*q*t5*t7 + 1636.89f*r*t0*t51*t83 + 1.4838f*r*t0*t51*t59*t7;
        const float t144 = -t116 - t118 + 6.1112f*w + 409.44f*v + 8.5426f*u;
        const float t145 = -t121 - t144 - 1975.84f*p - 915.55f*t82 - 915.55f*t85 - t123*t90 - t124*t54 + 12.391f*q*t5*t7 + 1.4838f*r*t0*t51*t83 + 915.55f*r*t0*t51*t59*t7;
        const float t146 = t143*t7 - t145*t5;
        const float t147 = t122 + t142 - t140 - 915.55f*t58 + t124*t68 + t141*t59 - t118*t80;
        const float t148 = t111*t53;
        const float t149 = t144 + t148 + 2697.18f*p + 1636.89f*t61 + t112*t68 + t116*t49 - t123*t57 - t148*t49 - 11.467f*r*t80 + 1636.89f*r*t54;
        const float t150 = t149*t7 - t147*t5;
        const float t151 = t110 + t127*t32 + t128*t31;
        const float t152 = t130*t31 + t131*t32 - t0*t108;
        const float t153 = t133*t32 + t134*t31 - t0*t109;
        const float t154 = t136*t31 + t137*t32;
        const float t155 = t143*t32 + t145*t31 - t0*t126;
        const float t156 = t147*t31 + t149*t32 - t0*t120;
        float res[36];
        res[0] = t12*t30 + t13*t26 + t2*t21;
        res[1] = t10*t30 + t14*t26 + t21*t4;
        res[2] = t26*t31 + t30*t32 - t0*t21;
        res[3] = t47;
        res[4] = t7*t94 - t5*t78;
        res[5] = t31*t78 + t32*t94 - t0*t47;
        res[6] = t12*t97 + t13*t96 + t2*t95;
        res[7] = t10*t97 + t14*t96 + t4*t95;
        res[8] = t31*t96 + t32*t97 - t0*t95;
        res[9] = t98;
        res[10] = t100*t7 - t5*t99;
        res[11] = t100*t32 + t31*t99 - t0*t98;
        res[12] = t101*t2 + t102*t13 + t103*t12;
        res[13] = t10*t103 + t101*t4 + t102*t14;
        res[14] = t102*t31 + t103*t32 - t0*t101;
        res[15] = t104;
        res[16] = t106*t7 - t105*t5;
        res[17] = t105*t31 + t106*t32 - t0*t104;
        res[18] = t107*t2 + t108*t13 + t109*t12;
        res[19] = t10*t109 + t107*t4 + t108*t14;
        res[20] = t110 + t108*t31 + t109*t32;
        res[21] = 0.0f;
        res[22] = t126*t7 - t120*t5;
        res[23] = t120*t31 + t126*t32;
        res[24] = t12*t135 + t129*t2 + t13*t132;
        res[25] = t10*t135 + t129*t4 + t132*t14;
        res[26] = t132*t31 + t135*t32 - t0*t129;
        res[27] = t138;
        res[28] = t146*t7 - t150*t5;
        res[29] = t146*t32 + t150*t31 - t0*t138;
        res[30] = t12*t153 + t13*t152 + t151*t2;
        res[31] = t10*t153 + t14*t152 + t151*t4;
        res[32] = t152*t31 + t153*t32 - t0*t151;
        res[33] = t154;
        res[34] = t155*t7 - t156*t5;
        res[35] = t155*t32 + t156*t31 - t0*t154;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        rexrov_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        rexrov_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const float t16 = 748.22f*fabsf(u) + 74.82f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 1821.01f*fabsf(w) + 728.4f;
        const float t20 = 992.53f*fabsf(v) + 69.48f;
        const float t21 = t13*t19;
        const float t22 = t12*t20;
        const float t23 = t10*t22 + t14*t21 + t1*t18*t3;
        const float t24 = t0*t16;
        const float t25 = cth*t7;
        const float t26 = cth*t5;
        const float t27 = t21*t25 + t22*t26 - t2*t24;
        const float t28 = -t24*t4 + t10*t20*t26 + t14*t19*t25;
        const float t29 = t0*t0;
        const float t30 = t5*t5;
        const float t31 = t17*t30;
        const float t32 = t7*t7;
        const float t33 = t17*t32;
        const float t34 = 672.0f*fabsf(p) + 268.8f;
        const float t35 = -t0*t34;
        const float t36 = 774.44f*fabsf(q) + 309.77f;
        const float t37 = 523.27f*fabsf(r) + 105.0f;
        const float t38 = t26*t7;
        const float t39 = t36*t38 - t37*t38;
        float res[36];
        res[0] = t18*t1*t1 + t19*t13*t13 + t20*t12*t12;
        res[1] = t23;
        res[2] = t27;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t23;
        res[7] = t18*t3*t3 + t19*t14*t14 + t20*t10*t10;
        res[8] = t28;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t27;
        res[13] = t28;
        res[14] = t16*t29 + t19*t33 + t20*t31;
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
        res[28] = t30*t37 + t32*t36;
        res[29] = t39;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t35;
        res[34] = t39;
        res[35] = t29*t34 + t31*t36 + t33*t37;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t4;
        float t7;
        rexrov_analysis_f32_sincos_(phi, &t4, &t7);
        const float psi = eta[5];
        float t5;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t5, &t0);
        const float theta = eta[4];
        float t1;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t1, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 6u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float t2 = 263.51f*cth;
        const float t3 = t1*t2;
        const float t6 = t4*t5;
        const float t8 = t0*t7;
        const float t9 = t2*t7;
        const float t10 = t0*t4;
        const float t11 = cth*t4;
        const float t12 = 263.51f*t11;
        const float t13 = 263.51f*cth*cth;
        float res[6];
        res[0] = t12*(t1*t10 - t5*t7) + t9*(t6 + t1*t8) - t0*t3;
        res[1] = t12*(t8 + t1*t6) + t9*(-t10 + t1*t5*t7) - t3*t5;
        res[2] = 263.51f*t1*t1 + t13*t4*t4 + t13*t7*t7;
        res[3] = 5561.478f*t11;
        res[4] = 5561.478f*t1*t7;
        res[5] = 0.0f;
        if (!rexrov_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 6u);
            return rexrov_analysis_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 6u);
    }
    return REXROV_OK;
}

int rexrov_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        rexrov_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        rexrov_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const float t16 = -7.8033f*q - 103.32f*v + 165.54f*r + 6.8773f*w;
        const float t17 = 0.5f*t2;
        const float t18 = -323.694f*q - 103.32f*u + 102.58f*v + 6.1112f*p + 2437.9f*w + 16.6233f*r;
        const float t19 = -0.5f*t12;
        const float t20 = -409.44f*p - 102.58f*w + 2437.9f*v + 6.8773f*u + 323.694f*r + 16.6233f*q;
        const float t21 = -0.5f*t13;
        const float t22 = t18*t19 + t20*t21 - t16*t17;
        const float t23 = 8.5426f*p;
        const float t24 = 13.7546f*t5;
        const float t25 = -442.21f*t5 - 51.29f*t7;
        const float t26 = -6.8773f*t7 - 103.32f*t5;
        const float t27 = 5.8488f*t0;
        const float t28 = 1.0f/cth;
        const float t29 = t28*t5*t5;
        const float t30 = 62.726f*t5;
        const float t31 = t28*t7;
        const float t32 = t0*t31;
        const float t33 = 243.9f*t5 + t30*t32 - t27*t29;
        const float t34 = 7.8033f*t5;
        const float t35 = t7*t7;
        const float t36 = t31*t5;
        const float t37 = -t34 + 409.44f*t7 - t27*t36 + 62.726f*t0*t28*t35;
        const float t38 = q*t33 + r*t37 + t23*t5 + t25*u + t26*w - t24*v;
        const float t39 = 206.64f*t7;
        const float t40 = 51.29f*t5;
        const float t41 = -t40 - 2880.11f*t7;
        const float t42 = 386.42f*t7;
        const float t43 = t0*t28*t5;
        const float t44 = -1.6921f*t7 - t42*t43 + 10.7745f*t0*t28*t35;
        const float t45 = 6.1112f*t5;
        const float t46 = 165.54f*t7;
        const float t47 = 386.42f*t0;
        const float t48 = 10.7745f*t0;
        const float t49 = t45 - t46 + t36*t48 - t29*t47;
        const float t50 = q*t49 + r*t44 + t23*t7 + t26*v + t41*u - t39*w;
        const float t51 = -409.44f*t5 - 6.1112f*t7;
        const float t52 = t0*t29;
        const float t53 = t42 - 165.54f*t52 + 14.3914f*t5 - t32*t34;
        const float t54 = t0*t28*t35;
        const float t55 = -t30 - 7.8033f*t54 - 2.2319f*t7 - t43*t46;
        const float t56 = p*t51 + q*t53 + r*t55 + t25*v + t41*w + u*(t24 + t39);
        const float t57 = t19*t38 + t21*t50 - t17*t56;
        const float t58 = -cth*t45 + 409.44f*cth*t7;
        const float t59 = cth*t5;
        const float t60 = cth*t7;
        const float t61 = -5.8488f*t60 + 386.42f*t59;
        const float t62 = -10.7745f*t59 + 62.726f*cth*t7;
        const float t63 = 206.64f*t59;
        const float t64 = 13.7546f*t60;
        const float t65 = 103.32f*t0 + 442.21f*t60 - cth*t40;
        const float t66 = -2880.11f*t59 - 6.8773f*t0 + 51.29f*cth*t7;
        const float t67 = p*t58 + q*t61 + r*t62 + t65*v + t66*w + u*(t63 - t64);
        const float t68 = -8.5426f*t60 - 6.1112f*t0;
        const float t69 = t47 + cth*t46;
        const float t70 = -t48 + 7.8033f*t60;
        const float t71 = -102.58f*t0;
        const float t72 = -6.8773f*t59 - 2437.9f*t0 + 103.32f*cth*t7;
        const float t73 = p*t68 + q*t69 + r*t70 + t65*u + t72*w + v*(t64 + t71);
        const float t74 = 409.44f*t0 + 8.5426f*t59;
        const float t75 = -t27 - 165.54f*t59;
        const float t76 = 62.726f*t0 - cth*t34;
        const float t77 = p*t74 + q*t75 + r*t76 + t66*u + t72*v + w*(-t63 - t71);
        const float t78 = t19*t73 + t21*t77 - t17*t67;
        const float t79 = 0.5f*t4;
        const float t80 = 0.5f*t14;
        const float t81 = -0.5f*t10;
        const float t82 = t18*t81 + t20*t80 - t16*t79;
        const float t83 = t38*t81 + t50*t80 - t56*t79;
        const float t84 = t73*t81 + t77*t80 - t67*t79;
        const float t85 = 0.5f*t60;
        const float t86 = 0.5f*t59;
        const float t87 = t18*t86 + t20*t85 - 0.5f*t0*t16;
        const float t88 = t38*t86 + t50*t85 - 0.5f*t0*t56;
        const float t89 = t73*t86 + t77*t85 - 0.5f*t0*t67;
        const float t90 = t5*v;
        const float t91 = t7*w;
        const float t92 = t51*u;
        const float t93 = -323.694f*v - 7.8033f*u - 721.34f*r - 12.391f*p + 2.9676f*q + 16.6233f*w;
        const float t94 = -721.34f*q - 2.9676f*r + 165.54f*u + 11.467f*p + 323.694f*w + 16.6233f*v;
        const float t95 = 0.5f*t5;
        const float t96 = 12.391f*t5;
        const float t97 = -11.467f*t52 + 1060.29f*t5 - t32*t96;
        const float t98 = q*t97;
        const float t99 = 11.467f*t7;
        const float t100 = -12.391f*t54 + 1060.29f*t7 - t43*t99;
        const float t101 = r*t100;
        const float t102 = 0.5f*t101 + 0.5f*t92 + 0.5f*t98 + 4.2713f*t90 + 4.2713f*t91 + t94*t95 - 0.5f*t7*t93;
        const float t103 = 0.5f*t0;
        const float t104 = t103*(-12.391f*q - 409.44f*w + 6.1112f*v + 11.467f*r) + 0.5f*t58*u + 0.5f*t68*v + 0.5f*t74*w - 0.5f*cth*t5*t93 - 0.5f*cth*t7*t94;
        const float t105 = t32*t5;
        const float t106 = 2.9676f*t105;
        const float t107 = -t96 - t99 + 1.4838f*t52 + 1.4838f*t54 + 2552.44f*t105;
        const float t108 = t85*(p*t100 + q*t107 + r*(t106 - 24.782f*t7 + 1831.1f*t54) + t37*v + t44*w + t55*u) + t86*(p*t97 + q*(t106 - 22.934f*t5 + 3273.78f*t52) + r*t107 + t33*v + t49*w + t53*u) + t95*(t62*u + t70*v + t76*w) - t103*(t101 + t92 + t98 + 8.5426f*t90 + 8.5426f*t91) - 0.5f*t7*(t61*u + t69*v + t75*w);
        float res[36];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = t22;
        res[4] = t57;
        res[5] = t78;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 0.0f;
        res[9] = t82;
        res[10] = t83;
        res[11] = t84;
        res[12] = 0.0f;
        res[13] = 0.0f;
        res[14] = 0.0f;
        res[15] = -t87;
        res[16] = -t88;
        res[17] = -t89;
        res[18] = -t22;
        res[19] = -t82;
        res[20] = t87;
        res[21] = 0.0f;
        res[22] = -t102;
        res[23] = -t104;
        res[24] = -t57;
        res[25] = -t83;
        res[26] = t88;
        res[27] = t102;
        res[28] = 0.0f;
        res[29] = t108;
        res[30] = -t78;
        res[31] = -t84;
        res[32] = t89;
        res[33] = t104;
        res[34] = -t108;
        res[35] = 0.0f;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        rexrov_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        rexrov_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const float t20 = q*t4;
        const float t21 = p*t11;
        const float t22 = t20 - t21;
        const float t23 = -51.29f*t12 - 103.32f*t2 + 51.29f*t14 + 5522.77f*t16 + 5522.77f*t9;
        const float t24 = t0*t12;
        const float t25 = -6.8773f*t4 - 51.29f*t13 + 51.29f*t24 + 3084.87f*t10 + 3084.87f*t8;
        const float t26 = r*t2;
        const float t27 = -0.5f*t26 + 0.5f*p*t17;
        const float t28 = -5522.77f*t13 - 103.32f*t4 + 51.29f*t10 + 51.29f*t8 + 5522.77f*t24;
        const float t29 = q*t2;
        const float t30 = p*t15;
        const float t31 = 0.5f*t29 - 0.5f*t30;
        const float t32 = r*t4;
        const float t33 = -t32 + p*t18;
        const float t34 = -3084.87f*t12 - 6.8773f*t2 + 51.29f*t16 + 51.29f*t9 + 3084.87f*t14;
        const float t35 = 6.8773f*t0;
        const float t36 = 103.32f*t0;
        const float t37 = -6.8773f*t8 - t12*t36 - t35*t9 + 103.32f*t1*t5 + 2642.66f*cth*t3;
        const float t38 = q*t17;
        const float t39 = -0.5f*t38 + 0.5f*r*t15;
        const float t40 = q*t18;
        const float t41 = -t40 + r*t11;
        const float t42 = -103.32f*t9 - t13*t35 - t36*t8 + 6.8773f*t3*t7 + 2642.66f*cth*t1;
        const float t43 = t25*t27 + t28*t31 + t37*t39 - 0.5f*t22*t23 - 0.5f*t33*t34 - 0.5f*t41*t42;
        const float t44 = cth*t5;
        const float t45 = cth*t7;
        const float t46 = t35 + 51.29f*t45 + 3084.87f*t44;
        const float t47 = t36 + 51.29f*t44 + 5522.77f*t45;
        const float t48 = r*t0;
        const float t49 = cth*p;
        const float t50 = t49*t7;
        const float t51 = t48 + t50;
        const float t52 = q*t0;
        const float t53 = t49*t5;
        const float t54 = -t52 - t53;
        const float t55 = q*t7;
        const float t56 = cth*t55;
        const float t57 = -t56 + cth*r*t5;
        const float t58 = -2642.66f*t0 - 6.8773f*t44 - 103.32f*t45;
        const float t59 = t27*t46 + t31*t47 + t39*t58 - 0.5f*t23*t54 - 0.5f*t34*t51 - 0.5f*t42*t57;
        const float t60 = 4.2713f*r*t15;
        const float t61 = 204.72f*p*t17;
        const float t62 = 3.0556f*t30;
        const float t63 = 4.2713f*t38;
        const float t64 = 3.0556f*t29;
        const float t65 = 204.72f*t26;
        const float t66 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t67 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float t68 = -t67;
        const float t69 = t15*t68 + t17*t66;
        const float t70 = -t66;
        const float t71 = -2642.66f*u - 8.5426f*p + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t72 = -t71;
        const float t73 = t15*t72 + t2*t70;
        const float t74 = t17*t71 + t2*t67;
        const float t75 = 62.726f*t5;
        const float t76 = -t75 - 5.8488f*t7;
        const float t77 = 386.42f*t7;
        const float t78 = -t77 - 10.7745f*t5;
        const float t79 = -165.54f*t7 + 7.8033f*t5;
        const float t80 = t7*t7;
        const float t81 = r*t5;
        const float t82 = t55 - t81;
        const float t83 = t0/cth;
        const float t84 = t82*t83;
        const float t85 = t5*t80*t84;
        const float t86 = t5*t7;
        const float t87 = t84*t86;
        const float t88 = p + t83*(q*t5 + r*t7);
        const float t89 = -t87 - t88;
        const float t90 = t7*t89;
        const float t91 = t85 + t90;
        const float t92 = -3.90165f*t2 - 31.363f*t12 + 5.38725f*t16 + 5.38725f*t9 + 31.363f*t14;
        const float t93 = t5*t5;
        const float t94 = t7*t84*t93;
        const float t95 = t88 - t87;
        const float t96 = t5*t95;
        const float t97 = -t94 - t96;
        const float t98 = -193.21f*t16 - 193.21f*t9 - 82.77f*t2 - 2.9244f*t14 + 2.9244f*t3*t7;
        const float t99 = t27*t76 + t31*t78 + t39*t79 - t91*t92 - t97*t98;
        const float t100 = 409.44f*t0;
        const float t101 = 5.8488f*t44;
        const float t102 = -t100 - t101 + 62.726f*cth*t7;
        const float t103 = t102*t27;
        const float t104 = 6.1112f*t0;
        const float t105 = -t104 - 386.42f*t44 + 10.7745f*cth*t7;
        const float t106 = t105*t31;
        const float t107 = 8.5426f*t0;
        const float t108 = -t107 - 7.8033f*t45 - 165.54f*t44;
        const float t109 = t108*t39;
        const float t110 = cth*t82;
        const float t111 = t110*t93;
        const float t112 = t110*t80;
        const float t113 = -0.5f*t111 - 0.5f*t112;
        const float t114 = t113*(-409.44f*t12 + 6.1112f*t9 + 8.5426f*t2 + t100*t13 + t104*t8);
        const float t115 = t0*t82;
        const float t116 = t115*t5*t5*t5;
        const float t117 = t45*t95;
        const float t118 = t117 - t116;
        const float t119 = t118*t98;
        const float t120 = t115*t7*t7*t7;
        const float t121 = t44*t89;
        const float t122 = t121 - t120;
        const float t123 = t122*t92;
        const float t124 = 0.5f*t22;
        const float t125 = 0.5f*t33;
        const float t126 = 0.5f*t41;
        const float t127 = t124*t47 + t125*t46 + t126*t58 - 0.5f*t25*t51 - 0.5f*t28*t54 - 0.5f*t37*t57;
        const float t128 = 4.2713f*r*t11;
        const float t129 = 204.72f*p*t18;
        const float t130 = 3.0556f*t21;
        const float t131 = 4.2713f*t40;
        const float t132 = 3.0556f*t20;
        const float t133 = 204.72f*t32;
        const float t134 = t11*t68 + t18*t66;
        const float t135 = t11*t72 + t4*t70;
        const float t136 = t18*t71 + t4*t67;
        const float t137 = -3.90165f*t4 - 5.38725f*t13 + 5.38725f*t24 + 31.363f*t10 + 31.363f*t8;
        const float t138 = -193.21f*t24 - 82.77f*t4 - 2.9244f*t10 - 2.9244f*t8 + 193.21f*t1*t5;
        const float t139 = t124*t78 + t125*t76 + t126*t79 - t137*t91 - t138*t97;
        const float t140 = t105*t124;
        const float t141 = t102*t125;
        const float t142 = t108*t126;
        const float t143 = t113*(-6.1112f*t13 + 409.44f*t8 + 8.5426f*t4 + t100*t9 + t104*t12);
        const float t144 = t118*t138;
        const float t145 = t122*t137;
        const float t146 = 204.72f*t48;
        const float t147 = 3.0556f*t52;
        const float t148 = 4.2713f*cth*t81;
        const float t149 = 204.72f*t50;
        const float t150 = 3.0556f*t53;
        const float t151 = 4.2713f*t56;
        const float t152 = t44*t68 + t45*t66;
        const float t153 = 0.5f*t51;
        const float t154 = t153*t76;
        const float t155 = 0.5f*t54;
        const float t156 = t155*t78;
        const float t157 = 0.5f*t57;
        const float t158 = t157*t79;
        const float t159 = t44*t72 - t0*t70;
        const float t160 = t45*t71 - t0*t67;
        const float t161 = -0.5f*t101 + 82.77f*t0 - 0.5f*cth*t77;
        const float t162 = t161*t97;
        const float t163 = 5.38725f*t45 + 3.90165f*t0 + 0.5f*cth*t75;
        const float t164 = t163*t91;
        const float t165 = t118*t161;
        const float t166 = t122*t163;
        const float t167 = t113*(-t107 + 6.1112f*t45 + 409.44f*t44);
        const float t168 = t102*t153;
        const float t169 = t105*t155;
        const float t170 = t108*t157;
        const float t171 = t159*t45 + t160*t44 - t0*t152;
        const float t172 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float t173 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t174 = -5.7335f*t94 - 5.7335f*t96 + 6.1955f*t85 + 6.1955f*t90;
        const float t175 = -6.1955f*t120 - 5.7335f*t116 + 5.7335f*t117 + 6.1955f*t121 + 530.145f*t111 + 530.145f*t112;
        const float t176 = t68*t7 - t5*t66;
        const float t177 = t7*t72;
        const float t178 = t5*t71;
        const float t179 = cth*t93;
        const float t180 = -t173;
        const float t181 = -t172;
        const float t182 = t181*t5;
        const float t183 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float t184 = -t183;
        const float t185 = t113*(-11.467f*t7 + 12.391f*t5);
        const float t186 = 1.4838f*t5;
        const float t187 = 0.5f*t118*(-t186 + 1636.89f*t7);
        const float t188 = 0.5f*t122*(-915.55f*t5 + 1.4838f*t7);
        const float t189 = 0.5f*t97*(11.467f*t0 + 1636.89f*t44 + 1.4838f*cth*t7);
        const float t190 = 0.5f*t91*(12.391f*t0 + 915.55f*t45 + cth*t186);
        const float t191 = t180*t44 + t181*t45;
        const float t192 = t183*t44 - t0*t172;
        const float t193 = t184*t45 - t0*t173;
        float res[36];
        res[0] = 0.0f;
        res[1] = -t43;
        res[2] = -t59;
        res[3] = t62 + t63 + t65 + t69 - t60 - t61 - t64;
        res[4] = -t99 + t7*t74 - t5*t73;
        res[5] = t114 + t119 + t123 - t103 - t106 - t109 + t44*t74 + t45*t73 - t0*t69;
        res[6] = t43;
        res[7] = 0.0f;
        res[8] = -t127;
        res[9] = t130 + t131 + t133 + t134 - t128 - t129 - t132;
        res[10] = -t139 + t136*t7 - t135*t5;
        res[11] = t143 + t144 + t145 - t140 - t141 - t142 + t135*t45 + t136*t44 - t0*t134;
        res[12] = t59;
        res[13] = t127;
        res[14] = 0.0f;
        res[15] = t147 + t150 + t151 + t152 - t146 - t148 - t149;
        res[16] = t162 + t164 - t154 - t156 - t158 + t160*t7 - t159*t5;
        res[17] = t165 + t166 + t167 + t171 - t168 - t169 - t170;
        res[18] = t60 + t61 + t64 - t62 - t63 - t65 + t15*t67 + t17*t70;
        res[19] = t128 + t129 + t132 - t130 - t131 - t133 + t11*t67 + t18*t70;
        res[20] = t146 + t148 + t149 - t147 - t150 - t151 + t44*t67 + t45*t70;
        res[21] = 0.0f;
        res[22] = -t174 + t173*t7 - t172*t5;
        res[23] = -t175 + cth*t172*t7 + cth*t173*t5;
        res[24] = t99 + t17*t177 + t176*t2 - t15*t178;
        res[25] = t139 + t176*t4 + t177*t18 - t11*t178;
        res[26] = t154 + t156 + t158 - t162 - t164 - t0*t176 - t179*t71 + cth*t72*t80;
        res[27] = t174 - t182 + t180*t7;
        res[28] = -t183*t86 - t184*t86;
        res[29] = t185 + t187 + t188 - t189 - t190 - t0*(-t182 + t180*t7) - t179*t184 + cth*t183*t80;
        res[30] = t103 + t106 + t109 - t114 - t119 - t123 + t15*t160 + t152*t2 + t159*t17;
        res[31] = t140 + t141 + t142 - t143 - t144 - t145 + t11*t160 + t152*t4 + t159*t18;
        res[32] = t168 + t169 + t170 + t171 - t165 - t166 - t167;
        res[33] = t175 + t191;
        res[34] = t189 + t190 - t185 - t187 - t188 + t193*t7 - t192*t5;
        res[35] = t192*t45 + t193*t44 - t0*t191;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        rexrov_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t3 = t1*t2;
        const float t6 = t0*t5;
        const float t7 = t3 + t4*t6;
        const float t8 = t2*t5;
        const float t9 = t0*t1;
        const float t10 = -t8 + t4*t9;
        const float t11 = t6 + t3*t4;
        const float t12 = t9 - t2*t4*t5;
        const float t13 = -t12;
        const float t14 = cth*t1;
        const float t15 = cth*t5;
        const float t16 = 1.0f/cth;
        const float t17 = t1*t16;
        const float t18 = t16*t5;
        const float t19 = 748.22f*fabsf(u) + 74.82f;
        const float t20 = cth*cth;
        const float t21 = t19*t20;
        const float t22 = 1821.01f*fabsf(w) + 728.4f;
        const float t23 = 992.53f*fabsf(v) + 69.48f;
        const float t24 = t22*t7;
        const float t25 = t10*t23;
        const float t26 = t11*t25 + t13*t24 + t0*t2*t21;
        const float t27 = cth*t0;
        const float t28 = t19*t4;
        const float t29 = t14*t25 + t15*t24 - t27*t28;
        const float t30 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t31 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p_ + 10.7745f*r + 5522.77f*w;
        const float t32 = -t31;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float t33 = p_n1*t7 + p_n2*t13 + p_n3*t15;
        const float t34 = p_n1*t10 + p_n2*t11 + p_n3*t14;
        const float t35 = t34*t7 - t10*t33;
        const float t36 = -t30;
        const float t37 = -2642.66f*u - 8.5426f*p_ + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t38 = -t37;
        const float t39 = t10*t38 + t27*t36;
        const float t40 = t27*t31 + t37*t7;
        const float t41 = cth*t2;
        const float t42 = p_n1*t27 + p_n2*t41 - p_n3*t4;
        const float t43 = t4*t42;
        const float t44 = cth*t33;
        const float t45 = cth*t34;
        const float t46 = t44*t6 + t45*t9 - t0*t43;
        const float t47 = cth*t42;
        const float t48 = t2*t47;
        const float t49 = t12*t33;
        const float t50 = -t11;
        const float t51 = t34*t50;
        const float t52 = -t28*t41 + t11*t14*t23 + t13*t15*t22;
        const float t53 = t13*t34 + t33*t50;
        const float t54 = t11*t38 + t36*t41;
        const float t55 = t13*t37 + t31*t41;
        const float t56 = t3*t45 + t44*t8 - t2*t43;
        const float t57 = t0*t47 + t10*t34 + t33*t7;
        const float t58 = t1*t1;
        const float t59 = t5*t5;
        const float t60 = t14*t33;
        const float t61 = t15*t34;
        const float t62 = t14*t32 + t15*t30;
        const float t63 = t15*t37 - t31*t4;
        const float t64 = t14*t38 - t36*t4;
        const float t65 = t47 + t1*t34*t4 + t33*t4*t5;
        const float t66 = t14*t63 + t15*t64 - t4*t62;
        const float t67 = 672.0f*fabsf(p_) + 268.8f;
        const float t68 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t69 = -7.8033f*u - 12.391f*p_ + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float p_n4 = p[3];
        const float t70 = p_n4*t4;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t71 = p_n5*t5 + p_n6*t17 + t17*t70;
        const float t72 = t1*t71;
        const float t73 = p_n6*t18 + t18*t70 - p_n5*t1;
        const float t74 = t5*t73;
        const float t75 = t72 + t74;
        const float t76 = -t4*t67;
        const float t77 = t15*t71;
        const float t78 = t14*t73;
        const float t79 = t32*t5 - t1*t30;
        const float t80 = t38*t5;
        const float t81 = t1*t37;
        const float t82 = -t69;
        const float t83 = -t68;
        const float t84 = t1*t83;
        const float t85 = 774.44f*fabsf(q) + 309.77f;
        const float t86 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t87 = -t86;
        const float t88 = t5*t85 - t1*t87;
        const float t89 = 523.27f*fabsf(r) + 105.0f;
        const float t90 = t5*t86 - t1*t89;
        const float t91 = cth*p_n4 + t4*t72 + t4*t74;
        const float t92 = t76 + t14*t82 + t15*t83;
        const float t93 = t14*t85 + t15*t87 - t4*t69;
        const float t94 = t14*t86 + t15*t89 - t4*t68;
        float res[36];
        res[0] = t21*t0*t0 + t22*t7*t7 + t23*t10*t10;
        res[1] = t26;
        res[2] = t29;
        res[3] = -t35 + t10*t32 + t30*t7;
        res[4] = -t46 + t40*t5 - t1*t39;
        res[5] = t48 - t49 - t51 + t14*t40 + t15*t39 - t4*(t10*t32 + t30*t7);
        res[6] = t26;
        res[7] = t21*t2*t2 + t22*t13*t13 + t23*t11*t11;
        res[8] = t52;
        res[9] = -t53 + t11*t32 + t13*t30;
        res[10] = -t56 + t5*t55 - t1*t54;
        res[11] = -t57 - t4*(t11*t32 + t13*t30) + cth*t1*t55 + cth*t5*t54;
        res[12] = t29;
        res[13] = t52;
        res[14] = t19*t4*t4 + t20*t22*t59 + t20*t23*t58;
        res[15] = t60 + t62 - t61;
        res[16] = t65 + t5*t63 - t1*t64;
        res[17] = t66;
        res[18] = t35 + t10*t31 + t36*t7;
        res[19] = t53 + t11*t31 + t13*t36;
        res[20] = t61 - t60 + t14*t31 + t15*t36;
        res[21] = t67;
        res[22] = -t75 + t5*t69 - t1*t68;
        res[23] = t76 + t77 - t78 + t14*t69 + t15*t68;
        res[24] = t46 + t27*t79 + t7*t80 - t10*t81;
        res[25] = t56 + t13*t80 + t41*t79 - t11*t81;
        res[26] = -t65 - t4*t79 + cth*t38*t59 - cth*t37*t58;
        res[27] = t75 - t84 + t5*t82;
        res[28] = t5*t88 - t1*t90;
        res[29] = -t91 - t4*(-t84 + t5*t82) + cth*t1*t88 + cth*t5*t90;
        res[30] = t49 + t51 - t48 + t10*t63 + t27*t62 + t64*t7;
        res[31] = t57 + t11*t63 + t13*t64 + t41*t62;
        res[32] = t66;
        res[33] = t78 + t92 - t77;
        res[34] = t91 + t5*t93 - t1*t94;
        res[35] = t14*t93 + t15*t94 - t4*t92;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        rexrov_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float p_b3 = pb_dw[2];
        const float p_b4 = pb_dw[3];
        const float p_b5 = pb_dw[4];
        const float p_b6 = pb_dw[5];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t3 = t1*t2;
        const float t6 = t0*t5;
        const float t7 = t3 + t4*t6;
        const float t8 = t0*t1;
        const float t9 = t4*t8 - t2*t5;
        const float t10 = t6 + t3*t4;
        const float t11 = -t8 + t2*t4*t5;
        const float t12 = cth*t1;
        const float t13 = cth*t5;
        const float t14 = 1.0f/cth;
        const float t15 = q*t14;
        const float t16 = t1*t15;
        const float t17 = t16*t4;
        const float t18 = t14*t5;
        const float t19 = r*t18;
        const float t20 = t19*t4;
        const float t21 = q*t5;
        const float t22 = r*t1;
        const float t23 = 103.32f*q;
        const float t24 = 6.8773f*r;
        const float t25 = t23 - t24;
        const float t26 = cth*t0;
        const float t27 = 6.8773f*p_ + 2642.66f*q;
        const float t28 = -2642.66f*r - 103.32f*p_;
        const float t29 = t25*t26 + t27*t7 + t28*t9;
        const float t30 = -5522.77f*q + 51.29f*r;
        const float t31 = 51.29f*p_;
        const float t32 = -t23 - t31;
        const float t33 = 103.32f*r + 5522.77f*p_;
        const float t34 = t26*t30 + t32*t7 + t33*t9;
        const float t35 = -51.29f*q + 3084.87f*r;
        const float t36 = -3084.87f*p_ - 6.8773f*q;
        const float t37 = t24 + t31;
        const float t38 = t26*t35 + t36*t7 + t37*t9;
        const float t39 = cth*t2;
        const float t40 = 6.1112f*q;
        const float t41 = -t40 + 409.44f*r;
        const float t42 = 8.5426f*q;
        const float t43 = p_b2 + t42 - 409.44f*p_;
        const float t44 = 8.5426f*r;
        const float t45 = -p_b3 - t44 + 6.1112f*p_;
        const float t46 = t26*t41 + t43*t7 + t45*t9;
        const float t47 = 10.7745f*q;
        const float t48 = -p_b2 - t47 + 62.726f*r;
        const float t49 = 62.726f*p_;
        const float t50 = 7.8033f*q;
        const float t51 = -t49 - t50;
        const float t52 = 7.8033f*r;
        const float t53 = p_b1 + 10.7745f*p_;
        const float t54 = t52 + t53;
        const float t55 = t26*t48 + t51*t7 + t54*t9;
        const float t56 = 386.42f*q;
        const float t57 = 5.8488f*r;
        const float t58 = p_b3 + t56 - t57;
        const float t59 = 386.42f*p_;
        const float t60 = -t59 + 165.54f*r;
        const float t61 = 165.54f*q;
        const float t62 = -p_b1 - t61 + 5.8488f*p_;
        const float t63 = t26*t58 + t60*t9 + t62*t7;
        const float t64 = t10*t28 + t11*t27 + t25*t39;
        const float t65 = t10*t33 + t11*t32 + t30*t39;
        const float t66 = t10*t37 + t11*t36 + t35*t39;
        const float t67 = t10*t45 + t11*t43 + t39*t41;
        const float t68 = t10*t54 + t11*t51 + t39*t48;
        const float t69 = t10*t60 + t11*t62 + t39*t58;
        const float t70 = t12*t28 + t13*t27 - t25*t4;
        const float t71 = t12*t33 + t13*t32 - t30*t4;
        const float t72 = t12*t37 + t13*t36 - t35*t4;
        const float t73 = t12*t45 + t13*t43 - t4*t41;
        const float t74 = t12*t60 + t13*t62 - t4*t58;
        const float t75 = t12*t54 + t13*t51 - t4*t48;
        const float t76 = t5*t5;
        const float t77 = t22*t5;
        const float t78 = t1*t4;
        const float t79 = t14*t78;
        const float t80 = t61*t79;
        const float t81 = t18*t4;
        const float t82 = 165.54f*r*t81;
        const float t83 = t5*t5*t5;
        const float t84 = t4*t83;
        const float t85 = t14*t4;
        const float t86 = t22*t76*t85;
        const float t87 = t1*t1;
        const float t88 = p_b2 + t80 + t82 - 8.5426f*t77 + 165.54f*p_ + 7.8033f*t86 + t42*t76 + t82*t87 - t76*t80 - t14*t50*t84;
        const float t89 = t50*t79;
        const float t90 = t1*t1*t1;
        const float t91 = t21*t85*t87;
        const float t92 = -p_b3 - t89 - 7.8033f*p_ - 165.54f*t91 - t44*t87 - t52*t81 - t76*t89 + 8.5426f*q*t1*t5 + 165.54f*r*t14*t4*t90 + 7.8033f*r*t14*t4*t5*t87;
        const float t93 = t5*t92 - t1*t88;
        const float t94 = t56*t79;
        const float t95 = 386.42f*t20;
        const float t96 = t14*t47;
        const float t97 = t59 + t94 + t95 - 10.7745f*t86 - 6.1112f*t77 + t40*t76 + t84*t96 + t87*t95 - t76*t94;
        const float t98 = r*t87;
        const float t99 = t1*t21;
        const float t100 = t14*t90;
        const float t101 = r*t100*t4;
        const float t102 = t78*t96;
        const float t103 = 10.7745f*t20;
        const float t104 = t102 + t103 + t53 - 386.42f*t91 - 6.1112f*t98 + 6.1112f*t99 + 386.42f*t101 + t102*t76 - t103*t87;
        const float t105 = t104*t5 - t1*t97;
        const float t106 = 62.726f*t17;
        const float t107 = 62.726f*r*t81;
        const float t108 = t4*t57;
        const float t109 = t106 + t107 + t49 - 5.8488f*t91 + 409.44f*t99 + t100*t108 + t106*t76 - t107*t87 - 409.44f*r*t87;
        const float t110 = q*t76;
        const float t111 = 5.8488f*t17;
        const float t112 = t108*t18;
        const float t113 = t15*t84;
        const float t114 = t111 + t112 - p_b1 - 62.726f*t86 - 409.44f*t77 + 5.8488f*p_ + 409.44f*t110 + 62.726f*t113 + t112*t87 - t111*t76;
        const float t115 = t109*t5 - t1*t114;
        const float t116 = 11.467f*t17;
        const float t117 = 11.467f*t20;
        const float t118 = p_b5 + t116 + t117 - 1060.29f*t77 - 12.391f*t113 + 11.467f*p_ + 12.391f*t86 + 1060.29f*t110 + t117*t87 - t116*t76;
        const float t119 = 12.391f*t17;
        const float t120 = -p_b6 - t119 - 1060.29f*t98 - 12.391f*p_ - 12.391f*t20 - 11.467f*t91 - t119*t76 + 1060.29f*q*t1*t5 + 11.467f*r*t14*t4*t90 + 12.391f*r*t14*t4*t5*t87;
        const float t121 = t120*t5 - t1*t118;
        const float t122 = 1.4838f*t20;
        const float t123 = t122*t87;
        const float t124 = 1.4838f*t17;
        const float t125 = t122 + t124 + 1.4838f*p_;
        const float t126 = -t123 - t125 - 915.55f*t86 - 12.391f*t110 + 12.391f*r*t1*t5 + 915.55f*q*t14*t4*t83 + 1.4838f*q*t1*t14*t4*t76;
        const float t127 = 915.55f*t17;
        const float t128 = 915.55f*t20;
        const float t129 = p_b4 + t127 + t128 - 12.391f*t99 - 1.4838f*t101 + 1.4838f*t91 + 12.391f*t98 + 915.55f*p_ + t127*t76 - t128*t87;
        const float t130 = t129*t5 - t1*t126;
        const float t131 = t125 - t123 - 1636.89f*t101 - 11.467f*t99 + 11.467f*t98 + 1636.89f*t91 + t124*t76;
        const float t132 = 1636.89f*t20;
        const float t133 = -p_b4 - t132 - 1636.89f*p_ - 1636.89f*t17 - 11.467f*t110 - 1.4838f*t86 - t132*t87 + 11.467f*r*t1*t5 + 1.4838f*q*t14*t4*t83 + 1636.89f*q*t1*t14*t4*t76;
        const float t134 = t131*t5 - t1*t133;
        const float t135 = t12*t92 + t13*t88;
        const float t136 = p_b2*t4 + t104*t12 + t13*t97;
        const float t137 = t109*t12 + t114*t13 - p_b3*t4;
        const float t138 = t118*t13 + t12*t120;
        const float t139 = p_b5*t4 + t12*t129 + t126*t13;
        const float t140 = t12*t131 + t13*t133 - p_b6*t4;
        float res[36];
        res[0] = t26*t29 + t34*t7 + t38*t9;
        res[1] = t10*t38 + t11*t34 + t29*t39;
        res[2] = t12*t38 + t13*t34 - t29*t4;
        res[3] = t46;
        res[4] = t5*t63 - t1*t55;
        res[5] = t12*t63 + t13*t55 - t4*t46;
        res[6] = t26*t64 + t65*t7 + t66*t9;
        res[7] = t10*t66 + t11*t65 + t39*t64;
        res[8] = t12*t66 + t13*t65 - t4*t64;
        res[9] = t67;
        res[10] = t5*t69 - t1*t68;
        res[11] = t12*t69 + t13*t68 - t4*t67;
        res[12] = t26*t70 + t7*t71 + t72*t9;
        res[13] = t10*t72 + t11*t71 + t39*t70;
        res[14] = t12*t72 + t13*t71 - t4*t70;
        res[15] = t73;
        res[16] = t5*t74 - t1*t75;
        res[17] = t12*t74 + t13*t75 - t4*t73;
        res[18] = p_b3*t9 - p_b2*t7;
        res[19] = p_b3*t10 - p_b2*t11;
        res[20] = -p_b2*t13 + cth*p_b3*t1;
        res[21] = 0.0f;
        res[22] = p_b5*t1 + p_b6*t5;
        res[23] = -p_b5*t13 + cth*p_b6*t1;
        res[24] = t105*t7 + t115*t9 + t26*t93;
        res[25] = t10*t115 + t105*t11 + t39*t93;
        res[26] = t105*t13 + t115*t12 - t4*t93;
        res[27] = t121;
        res[28] = t134*t5 - t1*t130;
        res[29] = t12*t134 + t13*t130 - t121*t4;
        res[30] = t135*t26 + t136*t7 + t137*t9;
        res[31] = t10*t137 + t11*t136 + t135*t39;
        res[32] = t12*t137 + t13*t136 - t135*t4;
        res[33] = t138;
        res[34] = t140*t5 - t1*t139;
        res[35] = t12*t140 + t13*t139 - t138*t4;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        rexrov_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float p_b3 = pb_dw[2];
        const float p_b4 = pb_dw[3];
        const float p_b5 = pb_dw[4];
        const float p_b6 = pb_dw[5];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t3 = t1*t2;
        const float t6 = t0*t5;
        const float t7 = t3 + t4*t6;
        const float t8 = t0*t1;
        const float t9 = t4*t8 - t2*t5;
        const float t10 = t6 + t3*t4;
        const float t11 = -t8 + t2*t4*t5;
        const float t12 = cth*t1;
        const float t13 = cth*t5;
        const float t14 = 1.0f/cth;
        const float t15 = t1*t14;
        const float t16 = q*t15;
        const float t17 = t16*t4;
        const float t18 = r*t14;
        const float t19 = t18*t5;
        const float t20 = t19*t4;
        const float t21 = q*t5;
        const float t22 = r*t1;
        const float t23 = -25.645f*r + 3.43865f*p_ + 4082.715f*q;
        const float t24 = -t23;
        const float t25 = cth*t0;
        const float t26 = 51.66f*r + 3.43865f*q + 4303.82f*p_;
        const float t27 = t24*t25 + t26*t9;
        const float t28 = -25.645f*q + 51.66f*p_ + 2863.765f*r;
        const float t29 = -t26;
        const float t30 = t25*t28 + t29*t7;
        const float t31 = -t28;
        const float t32 = t23*t7 + t31*t9;
        const float t33 = cth*t2;
        const float t34 = 3.0556f*q;
        const float t35 = t34 - 204.72f*r;
        const float t36 = -t35;
        const float t37 = 4.2713f*q;
        const float t38 = p_b2 + t37 - 204.72f*p_;
        const float t39 = 4.2713f*r;
        const float t40 = p_b3 + t39 - 3.0556f*p_;
        const float t41 = -t40;
        const float t42 = t25*t36 + t38*t7 + t41*t9;
        const float t43 = 5.38725f*q;
        const float t44 = t5*t5;
        const float t45 = 82.77f*q;
        const float t46 = t15*t4;
        const float t47 = 82.77f*r;
        const float t48 = t14*t4;
        const float t49 = t48*t5;
        const float t50 = t47*t49;
        const float t51 = t5*t5*t5;
        const float t52 = t22*t44*t48;
        const float t53 = t1*t1;
        const float t54 = p_b2 + t43 + t50 - 31.363f*r + 82.77f*p_ + 3.90165f*t52 + t37*t44 + t45*t46 + t50*t53 - 4.2713f*r*t1*t5 - 3.90165f*q*t14*t4*t51 - 82.77f*q*t1*t14*t4*t44;
        const float t55 = -t54;
        const float t56 = 224.573f*p_;
        const float t57 = 3.90165f*q;
        const float t58 = 193.21f*q;
        const float t59 = 193.21f*t20;
        const float t60 = t48*t51;
        const float t61 = t56 + t57 + t59 + t34*t44 + t43*t60 + t46*t58 + t53*t59 - 3.0556f*r*t1*t5 - 5.38725f*r*t1*t14*t4*t44 - 193.21f*q*t1*t14*t4*t44;
        const float t62 = -t61;
        const float t63 = 3.90165f*r;
        const float t64 = q*t44;
        const float t65 = t22*t5;
        const float t66 = q*t60;
        const float t67 = 2.9244f*t17;
        const float t68 = 2.9244f*r;
        const float t69 = t49*t68;
        const float t70 = p_b1 + 2.46285f*p_;
        const float t71 = t63 + t70 - t67 - t69 - 31.363f*t66 - 204.72f*t64 + 204.72f*t65 + 31.363f*t52 + t44*t67 - t53*t69;
        const float t72 = t25*t55 + t62*t7 + t71*t9;
        const float t73 = t1*t21;
        const float t74 = t46*t57;
        const float t75 = t49*t63;
        const float t76 = t4*t1*t1*t1;
        const float t77 = t14*t76;
        const float t78 = t21*t48*t53;
        const float t79 = p_b3 + t58 + t74 + t75 - t68 - 4.2713f*t73 + 82.77f*t78 + 3.90165f*p_ + t39*t53 + t44*t74 - t47*t77 - t53*t75;
        const float t80 = 31.363f*t17;
        const float t81 = t56 + t80 - 82.77f*r + 204.72f*t73 + t44*t80 + t68*t77 - 204.72f*r*t53 + 31.363f*r*t49 - 31.363f*r*t14*t4*t5*t53 - 2.9244f*q*t14*t4*t5*t53;
        const float t82 = -t81;
        const float t83 = t18*t76;
        const float t84 = t43*t46;
        const float t85 = t45 + t70 + t84 + 3.0556f*t73 + 193.21f*t83 + 5.38725f*t20 + t44*t84 - 3.0556f*r*t53 - 5.38725f*r*t14*t4*t5*t53 - 193.21f*q*t14*t4*t5*t53;
        const float t86 = -t85;
        const float t87 = t25*t79 + t7*t86 + t82*t9;
        const float t88 = t10*t26 + t24*t33;
        const float t89 = t10*t31 + t11*t23;
        const float t90 = t11*t29 + t28*t33;
        const float t91 = t10*t41 + t11*t38 + t33*t36;
        const float t92 = t10*t71 + t11*t62 + t33*t55;
        const float t93 = t10*t82 + t11*t86 + t33*t79;
        const float t94 = t12*t31 + t13*t23;
        const float t95 = t12*t26 - t24*t4;
        const float t96 = t13*t29 - t28*t4;
        const float t97 = t12*t41 + t13*t38 - t36*t4;
        const float t98 = t12*t71 + t13*t62 - t4*t55;
        const float t99 = t12*t82 + t13*t86 - t4*t79;
        const float t100 = -t38;
        const float t101 = -t35*t4;
        const float t102 = r*t53;
        const float t103 = 6.1955f*t17;
        const float t104 = 6.1955f*t20;
        const float t105 = p_b6 + t103 + t104 - 530.145f*t73 - 5.7335f*t83 + 5.7335f*t78 + 6.1955f*p_ + 530.145f*t102 + t103*t44 - t104*t53;
        const float t106 = 5.7335f*t20;
        const float t107 = p_b5 + t106 + 5.7335f*p_ + 5.7335f*t17 + 6.1955f*t52 + 530.145f*t64 + t106*t53 - 530.145f*r*t1*t5 - 6.1955f*q*t14*t4*t51 - 5.7335f*q*t1*t14*t4*t44;
        const float t108 = -t107;
        const float t109 = -t79;
        const float t110 = t109*t5 - t1*t54;
        const float t111 = t5*t85 - t1*t61;
        const float t112 = -t71;
        const float t113 = t5*t81 - t1*t112;
        const float t114 = -t105;
        const float t115 = t114*t5 - t1*t107;
        const float t116 = p_b4 - 6.1955f*t73 - 5.7335f*t65 - 0.7419f*t66 - 0.7419f*t83 + 0.7419f*t52 + 0.7419f*t78 + 5.7335f*t64 + 6.1955f*t102 + 1276.22f*p_ + 1276.22f*t17 + 1276.22f*t20 - 360.67f*t17*t44 + 360.67f*t20*t53;
        const float t117 = t1*t5;
        const float t118 = -t116;
        const float t119 = t101 + t109*t12 + t13*t54;
        const float t120 = t12*t85 + t13*t61 - t100*t4;
        const float t121 = t112*t13 + t12*t81 - t4*t40;
        const float t122 = t107*t13 + t114*t12;
        const float t123 = t118*t13 - t105*t4;
        const float t124 = t116*t12 - t108*t4;
        float res[36];
        res[0] = t25*t32 + t27*t7 + t30*t9;
        res[1] = t10*t30 + t11*t27 + t32*t33;
        res[2] = t12*t30 + t13*t27 - t32*t4;
        res[3] = t42;
        res[4] = t5*t87 - t1*t72;
        res[5] = t12*t87 + t13*t72 - t4*t42;
        res[6] = t25*t89 + t7*t88 + t9*t90;
        res[7] = t10*t90 + t11*t88 + t33*t89;
        res[8] = t12*t90 + t13*t88 - t4*t89;
        res[9] = t91;
        res[10] = t5*t93 - t1*t92;
        res[11] = t12*t93 + t13*t92 - t4*t91;
        res[12] = t25*t94 + t7*t95 + t9*t96;
        res[13] = t10*t96 + t11*t95 + t33*t94;
        res[14] = t12*t96 + t13*t95 - t4*t94;
        res[15] = t97;
        res[16] = t5*t99 - t1*t98;
        res[17] = t12*t99 + t13*t98 - t4*t97;
        res[18] = t100*t7 + t25*t35 + t40*t9;
        res[19] = t10*t40 + t100*t11 + t33*t35;
        res[20] = t101 + t100*t13 + t12*t40;
        res[21] = 0.0f;
        res[22] = t105*t5 - t1*t108;
        res[23] = t105*t12 + t108*t13;
        res[24] = t110*t25 + t111*t7 + t113*t9;
        res[25] = t10*t113 + t11*t111 + t110*t33;
        res[26] = t111*t13 + t113*t12 - t110*t4;
        res[27] = t115;
        res[28] = -t116*t117 - t117*t118;
        res[29] = -t115*t4 + cth*t116*t44 - cth*t118*t53;
        res[30] = t119*t25 + t120*t7 + t121*t9;
        res[31] = t10*t121 + t11*t120 + t119*t33;
        res[32] = t12*t121 + t120*t13 - t119*t4;
        res[33] = t122;
        res[34] = t123*t5 - t1*t124;
        res[35] = t12*t123 + t124*t13 - t122*t4;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        rexrov_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t3 = t1*t2;
        const float t6 = t0*t5;
        const float t7 = t3 + t4*t6;
        const float t8 = t0*t1;
        const float t9 = t4*t8 - t2*t5;
        const float t10 = t6 + t3*t4;
        const float t11 = -t8 + t2*t4*t5;
        const float t12 = cth*t1;
        const float t13 = cth*t5;
        const float t14 = 748.22f*fabsf(u) + 74.82f;
        const float t15 = cth*cth;
        const float t16 = t14*t15;
        const float t17 = 1821.01f*fabsf(w) + 728.4f;
        const float t18 = 992.53f*fabsf(v) + 69.48f;
        const float t19 = t17*t7;
        const float t20 = t18*t9;
        const float t21 = t10*t20 + t11*t19 + t0*t16*t2;
        const float t22 = cth*t14*t4;
        const float t23 = t12*t20 + t13*t19 - t0*t22;
        const float t24 = -t2*t22 + t10*t12*t18 + t11*t13*t17;
        const float t25 = t4*t4;
        const float t26 = t1*t1;
        const float t27 = t15*t26;
        const float t28 = t5*t5;
        const float t29 = t15*t28;
        const float t30 = 672.0f*fabsf(p_) + 268.8f;
        const float t31 = -t30*t4;
        const float t32 = 774.44f*fabsf(q) + 309.77f;
        const float t33 = 523.27f*fabsf(r) + 105.0f;
        const float t34 = t12*t5;
        const float t35 = t32*t34 - t33*t34;
        float res[36];
        res[0] = t16*t0*t0 + t17*t7*t7 + t18*t9*t9;
        res[1] = t21;
        res[2] = t23;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t21;
        res[7] = t16*t2*t2 + t17*t11*t11 + t18*t10*t10;
        res[8] = t24;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t23;
        res[13] = t24;
        res[14] = t14*t25 + t17*t29 + t18*t27;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = t30;
        res[22] = 0.0f;
        res[23] = t31;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t26*t33 + t28*t32;
        res[29] = t35;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t31;
        res[34] = t35;
        res[35] = t25*t30 + t27*t32 + t29*t33;
        if (!rexrov_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 36u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        rexrov_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        rexrov_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float nu_dw[6];
        rexrov_analysis_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        float res[1];
        const float z = eta[2];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float p_b4 = p_b[3];
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        res[0] = 263.51f*z + 0.5f*p*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 5561.478f*cos_phi*cos_theta;
        if (!rexrov_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 1u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p_b, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        rexrov_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &sin_theta, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 1u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float p_b3 = pb_dw[2];
        const float p_b4 = pb_dw[3];
        const float p_b5 = pb_dw[4];
        const float p_b6 = pb_dw[5];
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        float res[1];
        const float z = eta[2];
        res[0] = 263.51f*z + 0.5f*p_*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 5561.478f*cos_phi*cth;
        if (!rexrov_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 1u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        rexrov_analysis_f32_zero_(out, 12u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 12u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t2;
        float t6;
        rexrov_analysis_f32_sincos_(phi, &t2, &t6);
        const float psi = eta[5];
        float t3;
        float t0;
        rexrov_analysis_f32_sincos_(psi, &t3, &t0);
        const float theta = eta[4];
        float t5;
        float cth;
        rexrov_analysis_f32_sincos_(theta, &t5, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 12u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) && rexrov_analysis_f32_finite_(tau, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        rexrov_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p_ = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t1 = cth*u;
        const float t4 = t2*t3;
        const float t7 = t0*t6;
        const float t8 = t4 + t5*t7;
        const float t9 = t3*t6;
        const float t10 = t0*t2;
        const float t11 = -t9 + t10*t5;
        const float x_dot = t0*t1 + t11*v + t8*w;
        const float t12 = t7 + t4*t5;
        const float t13 = t10 - t3*t5*t6;
        const float t14 = -t13;
        const float y_dot = t1*t3 + t12*v + t14*w;
        const float t15 = cth*t2;
        const float t16 = cth*t6;
        const float z_dot = t15*v + t16*w - t5*u;
        const float t17 = 1.0f/cth;
        const float t18 = t17*t2;
        const float t19 = q*t18;
        const float t20 = t17*t6;
        const float t21 = r*t20;
        const float phi_dot = p_ + t19*t5 + t21*t5;
        const float theta_dot = q*t6 - r*t2;
        const float psi_dot = t19 + t21;
        const float t22 = 748.22f*fabsf(u) + 74.82f;
        const float t23 = cth*cth;
        const float t24 = t22*t23;
        const float t25 = 1821.01f*fabsf(w) + 728.4f;
        const float t26 = 992.53f*fabsf(v) + 69.48f;
        const float t27 = cth*t0;
        const float t28 = t22*t5;
        const float t29 = t25*t8;
        const float t30 = t11*t26;
        const float t31 = t15*t30 + t16*t29 - t27*t28;
        const float t32 = t12*t30 + t14*t29 + t0*t24*t3;
        const float t33 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t34 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p_ + 10.7745f*r + 5522.77f*w;
        const float t35 = -t34;
        const float t36 = -t11;
        const float p_n3 = p[2];
        const float t37 = cth*p_n3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t38 = p_n1*t8 + p_n2*t14 + t37*t6;
        const float t39 = t2*t37;
        const float t40 = t39 + p_n1*t11 + p_n2*t12;
        const float t41 = t36*t38 + t40*t8;
        const float t42 = -t33;
        const float t43 = -2642.66f*u - 8.5426f*p_ + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t44 = -t43;
        const float t45 = t11*t44 + t27*t42;
        const float t46 = t27*t34 + t43*t8;
        const float t47 = p_n3*t5;
        const float t48 = cth*t3;
        const float t49 = -t47 + p_n1*t27 + p_n2*t48;
        const float t50 = t49*t5;
        const float t51 = cth*t38;
        const float t52 = cth*t40;
        const float t53 = t10*t52 + t51*t7 - t0*t50;
        const float t54 = cth*t49;
        const float t55 = t3*t54;
        const float t56 = t13*t38;
        const float t57 = -t12;
        const float t58 = t40*t57;
        const float t59 = -t28*t48 + t12*t15*t26 + t14*t16*t25;
        const float t60 = t14*t40 + t38*t57;
        const float t61 = t12*t44 + t42*t48;
        const float t62 = t14*t43 + t34*t48;
        const float t63 = t4*t52 + t51*t9 - t3*t50;
        const float t64 = t0*t54 + t11*t40 + t38*t8;
        const float t65 = t5*t5;
        const float t66 = t2*t2;
        const float t67 = t6*t6;
        const float t68 = t15*t38;
        const float t69 = t16*t40;
        const float t70 = t15*t35 + t16*t33;
        const float t71 = t16*t43 - t34*t5;
        const float t72 = t15*t44 - t42*t5;
        const float t73 = t15*t71 + t16*t72 - t5*t70;
        const float t74 = t5*t6;
        const float t75 = t2*t5;
        const float t76 = t54 + t38*t74 + t40*t75;
        const float t77 = 672.0f*fabsf(p_) + 268.8f;
        const float p_n4 = p[3];
        const float t78 = p_n4*t5;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t79 = p_n6*t20 + t20*t78 - p_n5*t2;
        const float t80 = p_n5*t6 + p_n6*t18 + t18*t78;
        const float t81 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t82 = -7.8033f*u - 12.391f*p_ + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t83 = t2*t80;
        const float t84 = t6*t79;
        const float t85 = t83 + t84;
        const float t86 = -t5*t77;
        const float t87 = t16*t80;
        const float t88 = t15*t79;
        const float t89 = cth*p_n1;
        const float t90 = cth*p_n2;
        const float t91 = 1.0f/t23;
        const float t92 = p_n6*t91;
        const float t93 = p_n4*(t65*t91 + 1.0f);
        const float t94 = 774.44f*fabsf(q) + 309.77f;
        const float t95 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t96 = -t95;
        const float t97 = t6*t94 - t2*t96;
        const float t98 = 523.27f*fabsf(r) + 105.0f;
        const float t99 = t6*t95 - t2*t98;
        const float t100 = -t82;
        const float t101 = -t81;
        const float t102 = t101*t2;
        const float t103 = cth*p_n4 + t5*t83 + t5*t84;
        const float t104 = t35*t6 - t2*t33;
        const float t105 = t44*t6;
        const float t106 = t2*t43;
        const float t107 = t86 + t100*t15 + t101*t16;
        const float t108 = t15*t94 + t16*t96 - t5*t82;
        const float t109 = t15*t95 + t16*t98 - t5*t81;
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
        res[6] = t11*tau2 + t8*tau3 - phi_dot*(-t41 + t11*t35 + t33*t8) - psi_dot*(t55 - t56 - t58 + t15*t46 + t16*t45 - t5*(t11*t35 + t33*t8)) - t31*z_dot - t32*y_dot - theta_dot*(-t53 + t46*t6 - t2*t45) - x_dot*(t24*t0*t0 + t25*t8*t8 + t26*t11*t11) + cth*t0*tau1;
        res[7] = t12*tau2 + t14*tau3 - phi_dot*(-t60 + t12*t35 + t14*t33) - psi_dot*(-t64 - t5*(t12*t35 + t14*t33) + cth*t2*t62 + cth*t6*t61) - t32*x_dot - t59*z_dot - theta_dot*(-t63 + t6*t62 - t2*t61) - y_dot*(t24*t3*t3 + t25*t14*t14 + t26*t12*t12) + cth*t3*tau1;
        res[8] = -phi_dot*(t68 + t70 - t69) - psi_dot*t73 - t31*x_dot - t5*tau1 - t59*y_dot - theta_dot*(t76 + t6*t71 - t2*t72) - z_dot*(t22*t65 + t23*t25*t67 + t23*t26*t66) + cth*t2*tau2 + cth*t6*tau3 - 263.51f;
        const float tau4 = tau[3];
        res[9] = tau4 - 5561.478f*t15 + r*t80 - phi_dot*t77 - psi_dot*(t86 + t87 - t88 + t15*t82 + t16*t81) - q*t79 - t38*v - theta_dot*(-t85 + t6*t82 - t2*t81) - w*(-t39 + p_n1*t36 + p_n2*t57) - x_dot*(t41 + t11*t34 + t42*t8) - y_dot*(t60 + t12*t34 + t14*t42) - z_dot*(t69 - t68 + t15*t34 + t16*t42);
        const float tau5 = tau[4];
        const float tau6 = tau[5];
        res[10] = -5561.478f*t74 + t6*tau5 - phi_dot*(t85 - t102 + t100*t6) - psi_dot*(-t103 - t5*(-t102 + t100*t6) + cth*t2*t97 + cth*t6*t99) - q*(t2*t93 + t75*t92) - r*(t6*t93 + t74*t92) - t2*tau6 - theta_dot*(t6*t97 - t2*t99) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t89 + t4*t90 - t2*t47) - w*(t7*t89 + t9*t90 - t47*t6) - x_dot*(t53 + t104*t27 + t105*t8 - t106*t11) - y_dot*(t63 + t104*t48 + t105*t14 - t106*t12) - z_dot*(-t76 - t104*t5 + cth*t44*t67 - cth*t43*t66);
        res[11] = -phi_dot*(t107 + t88 - t87) - psi_dot*(t108*t15 + t109*t16 - t107*t5) - t5*tau4 - t73*z_dot - theta_dot*(t103 + t108*t6 - t109*t2) - u*(-p_n1*t48 + cth*p_n2*t0) - v*(p_n1*t57 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t56 + t58 - t55 + t11*t71 + t27*t70 + t72*t8) - y_dot*(t64 + t12*t71 + t14*t72 + t48*t70) + cth*t2*tau5 + cth*t6*tau6;
        if (!rexrov_analysis_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_f32_zero_(out, 12u);
            return rexrov_analysis_f32_finite_(eta, 6u) && rexrov_analysis_f32_finite_(p, 6u) && rexrov_analysis_f32_finite_(tau, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_f32_copy_(out, res, 12u);
    }
    return REXROV_OK;
}
