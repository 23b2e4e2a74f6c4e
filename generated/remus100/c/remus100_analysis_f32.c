/*
 * remus100_analysis_f32.c: remus100 (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: remus100_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "remus100_analysis_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void remus100_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void remus100_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int remus100_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of remus100_analysis_f32_sincos_ */
static const float remus100_analysis_f32_sincos_table_[64][2] = {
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
static inline void remus100_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = remus100_analysis_f32_sincos_table_[(unsigned int)k & 63u];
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
static const float remus100_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float remus100_analysis_f32_DW_COS_[8][2] = {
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
static void remus100_analysis_f32_dw_sincos_(const float x, float s[2], float c[2])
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
        acc_h = remus100_analysis_f32_DW_SIN_[7][0];
        acc_l = remus100_analysis_f32_DW_SIN_[7][1];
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
                const float s_ = acc_h + remus100_analysis_f32_DW_SIN_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (remus100_analysis_f32_DW_SIN_[j][0] - z_)) + (acc_l + remus100_analysis_f32_DW_SIN_[j][1]);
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
        acc_h = remus100_analysis_f32_DW_COS_[7][0];
        acc_l = remus100_analysis_f32_DW_COS_[7][1];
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
                const float s_ = acc_h + remus100_analysis_f32_DW_COS_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (remus100_analysis_f32_DW_COS_[j][0] - z_)) + (acc_l + remus100_analysis_f32_DW_COS_[j][1]);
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
static void remus100_analysis_f32_dw_minv_(const float p[6], float nu[6])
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
            const float pr = 0.03057001f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.030563354f) * x1_0 - pr) + (0.030563354f) * x2_0) + (6.655231e-06f) * x1_0) + (6.655231e-06f) * x2_0) + ((9.087944e-10f) * h[0] + (0.03057001f) * l[0]));
            s = t;
        }
        {
            const float pr = -0.002491772f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024909973f) * x1_4 - pr) + (-0.0024909973f) * x2_4) + (-7.7462755e-07f) * x1_4) + (-7.7462755e-07f) * x2_4) + ((-1.1175971e-10f) * h[4] + (-0.002491772f) * l[4]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.01674118f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016738892f) * x1_1 - pr) + (0.016738892f) * x2_1) + (2.289191e-06f) * x1_1) + (2.289191e-06f) * x2_1) + ((6.1459887e-10f) * h[1] + (0.01674118f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.06458004f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064575195f) * x1_3 - pr) + (0.064575195f) * x2_3) + (4.8428774e-06f) * x1_3) + (4.8428774e-06f) * x2_3) + ((5.9977645e-10f) * h[3] + (0.06458004f) * l[3]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.016078696f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016075134f) * x1_2 - pr) + (0.016075134f) * x2_2) + (3.5613775e-06f) * x1_2) + (3.5613775e-06f) * x2_2) + ((-8.7283084e-11f) * h[2] + (0.016078696f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.06458004f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064575195f) * x1_1 - pr) + (0.064575195f) * x2_1) + (4.8428774e-06f) * x1_1) + (4.8428774e-06f) * x2_1) + ((5.9977645e-10f) * h[1] + (0.06458004f) * l[1]));
            s = t;
        }
        {
            const float pr = 6.295352f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.294922f) * x1_3 - pr) + (6.294922f) * x2_3) + (0.00043010712f) * x1_3) + (0.00043010712f) * x2_3) + ((-2.0003135e-07f) * h[3] + (6.295352f) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -0.002491772f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024909973f) * x1_0 - pr) + (-0.0024909973f) * x2_0) + (-7.7462755e-07f) * x1_0) + (-7.7462755e-07f) * x2_0) + ((-1.1175971e-10f) * h[0] + (-0.002491772f) * l[0]));
            s = t;
        }
        {
            const float pr = 0.12796026f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12792969f) * x1_4 - pr) + (0.12792969f) * x2_4) + (3.0577183e-05f) * x1_4) + (3.0577183e-05f) * x2_4) + ((-3.560427e-09f) * h[4] + (0.12796026f) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.12796576f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12792969f) * x1_5 - pr) + (0.12792969f) * x2_5) + (3.607571e-05f) * x1_5) + (3.607571e-05f) * x2_5) + ((3.3868695e-09f) * h[5] + (0.12796576f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void remus100_analysis_f32_dw_jt_minv_(const float eta[6], const float p[6], float pb[6], float nu[6])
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
        remus100_analysis_f32_dw_sincos_(eta[3 + i], sv, cv);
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
            const float pr = 0.03057001f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.030563354f) * x1_0 - pr) + (0.030563354f) * x2_0) + (6.655231e-06f) * x1_0) + (6.655231e-06f) * x2_0) + ((9.087944e-10f) * h[0] + (0.03057001f) * l[0]));
            s = t;
        }
        {
            const float pr = -0.002491772f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024909973f) * x1_4 - pr) + (-0.0024909973f) * x2_4) + (-7.7462755e-07f) * x1_4) + (-7.7462755e-07f) * x2_4) + ((-1.1175971e-10f) * h[4] + (-0.002491772f) * l[4]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.01674118f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016738892f) * x1_1 - pr) + (0.016738892f) * x2_1) + (2.289191e-06f) * x1_1) + (2.289191e-06f) * x2_1) + ((6.1459887e-10f) * h[1] + (0.01674118f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.06458004f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064575195f) * x1_3 - pr) + (0.064575195f) * x2_3) + (4.8428774e-06f) * x1_3) + (4.8428774e-06f) * x2_3) + ((5.9977645e-10f) * h[3] + (0.06458004f) * l[3]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.016078696f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016075134f) * x1_2 - pr) + (0.016075134f) * x2_2) + (3.5613775e-06f) * x1_2) + (3.5613775e-06f) * x2_2) + ((-8.7283084e-11f) * h[2] + (0.016078696f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.06458004f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064575195f) * x1_1 - pr) + (0.064575195f) * x2_1) + (4.8428774e-06f) * x1_1) + (4.8428774e-06f) * x2_1) + ((5.9977645e-10f) * h[1] + (0.06458004f) * l[1]));
            s = t;
        }
        {
            const float pr = 6.295352f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.294922f) * x1_3 - pr) + (6.294922f) * x2_3) + (0.00043010712f) * x1_3) + (0.00043010712f) * x2_3) + ((-2.0003135e-07f) * h[3] + (6.295352f) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -0.002491772f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024909973f) * x1_0 - pr) + (-0.0024909973f) * x2_0) + (-7.7462755e-07f) * x1_0) + (-7.7462755e-07f) * x2_0) + ((-1.1175971e-10f) * h[0] + (-0.002491772f) * l[0]));
            s = t;
        }
        {
            const float pr = 0.12796026f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12792969f) * x1_4 - pr) + (0.12792969f) * x2_4) + (3.0577183e-05f) * x1_4) + (3.0577183e-05f) * x2_4) + ((-3.560427e-09f) * h[4] + (0.12796026f) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.12796576f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12792969f) * x1_5 - pr) + (0.12792969f) * x2_5) + (3.607571e-05f) * x1_5) + (3.607571e-05f) * x2_5) + ((3.3868695e-09f) * h[5] + (0.12796576f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

int remus100_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t4;
        remus100_analysis_f32_sincos_(phi, &t5, &t4);
        const float psi = eta[5];
        float t1;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t1, &t0);
        const float theta = eta[4];
        float t2;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t2, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        remus100_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        remus100_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float res[1];
        res[0] = -6.2664f*cos_phi*cos_theta;
        if (!remus100_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 1u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t3;
        float t7;
        remus100_analysis_f32_sincos_(phi, &t3, &t7);
        const float psi = eta[5];
        float t4;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t4, &t0);
        const float theta = eta[4];
        float t6;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t6, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        const float t1 = cth*cth;
        const float t2 = 32.7638f*t1;
        const float t5 = t3*t4;
        const float t8 = t0*t7;
        const float t9 = t6*t8;
        const float t10 = t5 + t9;
        const float t11 = 62.1941f*t5;
        const float t12 = t11 + 62.1941f*t9;
        const float t13 = t4*t7;
        const float t14 = t0*t3;
        const float t15 = t14*t6;
        const float t16 = t15 - t13;
        const float t17 = -62.1941f*t13 + 62.1941f*t15;
        const float t18 = t0*t2*t4;
        const float t19 = t5*t6;
        const float t20 = t19 + t8;
        const float t21 = -t14 + t4*t6*t7;
        const float t22 = 32.7638f*cth*t6;
        const float t23 = -t0*t22;
        const float t24 = cth*t7;
        const float t25 = cth*t3;
        const float t26 = -0.63801f*t15 + 0.63801f*t4*t7;
        const float t27 = 0.63801f*t8;
        const float t28 = cth*t27;
        const float t29 = 0.63801f*t1;
        const float t30 = t14*t29;
        const float t31 = -62.1941f*t14 + 62.1941f*t4*t6*t7;
        const float t32 = 62.1941f*t8 + t11*t6;
        const float t33 = -t22*t4;
        const float t34 = -t27 - 0.63801f*t19;
        const float t35 = 0.63801f*cth*t13;
        const float t36 = t29*t5;
        const float t37 = 62.1941f*t24;
        const float t38 = 62.1941f*t25;
        const float t39 = t6*t6;
        const float t40 = t3*t3;
        const float t41 = 62.1941f*t1;
        const float t42 = t7*t7;
        const float t43 = -0.63801f*t25;
        const float t44 = 0.63801f*t6;
        const float t45 = -t44*t7;
        const float t46 = -0.1653923f*t6;
        const float t47 = 0.0127602f*t25*t7;
        float res[36];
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
        res[14] = 32.7638f*t39 + t40*t41 + t41*t42;
        res[15] = t43;
        res[16] = t45;
        res[17] = 0.0f;
        res[18] = t26;
        res[19] = t34;
        res[20] = t43;
        res[21] = 0.1653923f;
        res[22] = 0.0f;
        res[23] = t46;
        res[24] = t28;
        res[25] = t35;
        res[26] = t45;
        res[27] = 0.0f;
        res[28] = 7.81459f*t40 + 7.82735f*t42;
        res[29] = t47;
        res[30] = t30 + t16*t44;
        res[31] = t36 + t20*t44;
        res[32] = 0.0f;
        res[33] = t46;
        res[34] = t47;
        res[35] = 0.1653923f*t39 + 7.81459f*t1*t42 + 7.82735f*t1*t40;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 3u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t6;
        remus100_analysis_f32_sincos_(phi, &t5, &t6);
        const float psi = eta[5];
        float t3;
        float t1;
        remus100_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const float t16 = 29.430298f*q;
        const float t17 = t16*t2;
        const float t18 = 29.430298f*r;
        const float t19 = t18*t2;
        const float t20 = -t11;
        const float t21 = -t12;
        const float t22 = q*t21;
        const float t23 = -29.430298f*t22 + 29.430298f*r*t20;
        const float t24 = cth*cth;
        const float t25 = t18*t24;
        const float t26 = 0.63801f*r;
        const float t27 = t2*t26;
        const float t28 = 0.63801f*p;
        const float t29 = t27 + t21*t28;
        const float t30 = t5*t5*t5;
        const float t31 = 1.0f/cth;
        const float t32 = t0*t26;
        const float t33 = t31*t32;
        const float t34 = t5*t5;
        const float t35 = 0.63801f*q;
        const float t36 = t35*t6;
        const float t37 = t0*t31;
        const float t38 = -t30*t33 + t34*t36*t37;
        const float t39 = t5*t6;
        const float t40 = -t26 - t35*t39 + 0.63801f*r*t34;
        const float t41 = 0.63801f*t22 + t20*t40 - t2*t38;
        const float t42 = t6*t6;
        const float t43 = t35*t42;
        const float t44 = -t43 + 0.63801f*r*t5*t6;
        const float t45 = t37*t5;
        const float t46 = -t28 - t33*t6 - t35*t45 - t26*t34*t37*t6 + 0.63801f*q*t0*t31*t42*t5;
        const float t47 = t20*t44 - t2*t46;
        const float t48 = cth*t5;
        const float t49 = cth*t6;
        const float t50 = t16*t4;
        const float t51 = t18*t4;
        const float t52 = -t9;
        const float t53 = -t13*t16 + 29.430298f*r*t52;
        const float t54 = t26*t4;
        const float t55 = t54 + t13*t28;
        const float t56 = t13*t35 + t40*t52 - t38*t4;
        const float t57 = t44*t52 - t4*t46;
        const float t58 = t16*t49;
        const float t59 = t58 - t18*t48;
        const float t60 = t0*t16;
        const float t61 = t0*t18;
        const float t62 = -t32 - t28*t49;
        const float t63 = t40*t48;
        const float t64 = -t63 + t0*t38 - t35*t49;
        const float t65 = t44*t5;
        const float t66 = t0*t46 - cth*t65;
        const float t67 = 0.1653923f*q;
        const float t68 = t42*t67 - 0.1653923f*r*t5*t6;
        const float t69 = -t68;
        const float t70 = t39*t67 - 0.1653923f*r*t34;
        const float t71 = -t70;
        const float t72 = t65 - t40*t6;
        const float t73 = t46*t5 - t38*t6;
        const float t74 = t5*t68 - t6*t70;
        const float t75 = q*t37;
        const float t76 = 15.62918f*t75*t6*t6*t6 - 15.62918f*r*t42*t45;
        const float t77 = r*t37;
        const float t78 = t6*t77;
        const float t79 = -0.0127602f*p - 0.0127602f*t78 - 15.64194f*t34*t78 - 0.0127602f*q*t45 + 15.64194f*q*t0*t31*t42*t5;
        const float t80 = t6*t79;
        const float t81 = -t80 + t5*t76;
        const float t82 = -15.6547f*t30*t77 + 15.6547f*t34*t6*t75;
        const float t83 = t5*t79 - t6*t82;
        const float t84 = -t35*t48 + 0.63801f*p*t0;
        const float t85 = -t63 - t44*t49;
        const float t86 = -t32 - t38*t48 - t46*t49;
        const float t87 = -t48*t70 - t49*t68;
        const float t88 = t0*t68 - t49*t76 - cth*t5*t79;
        const float t89 = t0*t70 - cth*t80 - t48*t82;
        float res[36];
        res[0] = t12*t17 + t2*t23 - t11*t19;
        res[1] = t14*t17 + t23*t4 - t19*t9;
        res[2] = -t0*t23 - t10*t25 + 29.430298f*q*t1*t24*t6;
        res[3] = t29;
        res[4] = t41*t6 - t47*t5;
        res[5] = t41*t48 + t47*t49 - t0*t29;
        res[6] = t12*t50 + t2*t53 - t11*t51;
        res[7] = t14*t50 + t4*t53 - t51*t9;
        res[8] = -t0*t53 - t25*t8 + 29.430298f*q*t24*t3*t6;
        res[9] = t55;
        res[10] = t56*t6 - t5*t57;
        res[11] = t48*t56 + t49*t57 - t0*t55;
        res[12] = t11*t61 + t2*t59 - t12*t60;
        res[13] = t4*t59 + t61*t9 - t14*t60;
        res[14] = -t0*t58 - t0*t59 + 29.430298f*cth*r*t0*t5;
        res[15] = t62;
        res[16] = t6*t64 - t5*t66;
        res[17] = t48*t64 + t49*t66 - t0*t62;
        res[18] = t27 - t12*t28;
        res[19] = t54 - t14*t28;
        res[20] = t62;
        res[21] = 0.0f;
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
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        remus100_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        remus100_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const float t16 = 32.7638f*t2;
        const float t17 = -q*t16 + 62.1941f*p*t12;
        const float t18 = 62.1941f*p;
        const float t19 = r*t16 - t13*t18;
        const float t20 = 62.1941f*q;
        const float t21 = 62.1941f*r;
        const float t22 = t13*t20 - t12*t21;
        const float t23 = cth*t5;
        const float t24 = cth*t7;
        const float t25 = 62.1941f*w;
        const float t26 = t12*t25;
        const float t27 = 62.1941f*v;
        const float t28 = -t27;
        const float t29 = -t28 - 0.63801f*p;
        const float t30 = -t26 + t13*t29;
        const float t31 = 0.63801f*q;
        const float t32 = 32.7638f*u;
        const float t33 = t31 + t32;
        const float t34 = -t33;
        const float t35 = t5*t5;
        const float t36 = 0.63801f*r;
        const float t37 = t35*t36;
        const float t38 = t5*t7;
        const float t39 = -t37 + t31*t38;
        const float t40 = t5*t5*t5;
        const float t41 = 1.0f/cth;
        const float t42 = t0*t36;
        const float t43 = t41*t42;
        const float t44 = t0*t41;
        const float t45 = t44*t7;
        const float t46 = t35*t45;
        const float t47 = t25 + t40*t43 - t31*t46;
        const float t48 = t12*t39 + t13*t34 + t2*t47;
        const float t49 = t7*t7;
        const float t50 = t31*t49;
        const float t51 = t36*t7;
        const float t52 = t33 + t50 - t5*t51;
        const float t53 = t44*t5;
        const float t54 = t28 + 1.27602f*p + t31*t53 + t37*t45 + t43*t7 - t50*t53;
        const float t55 = t12*t52 + t2*t54;
        const float t56 = 32.7638f*t4;
        const float t57 = -q*t56 + 62.1941f*p*t10;
        const float t58 = t14*t20 - t10*t21;
        const float t59 = r*t56 - t14*t18;
        const float t60 = t10*t25;
        const float t61 = -t60 + t14*t29;
        const float t62 = t10*t39 + t14*t34 + t4*t47;
        const float t63 = t10*t52 + t4*t54;
        const float t64 = t20*t24 - t21*t23;
        const float t65 = 32.7638f*t0;
        const float t66 = q*t65 + t18*t23;
        const float t67 = -r*t65 - t18*t24;
        const float t68 = t23*t25;
        const float t69 = t68 - cth*t29*t7;
        const float t70 = -t69;
        const float t71 = t24*t34;
        const float t72 = t71 + t23*t39 - t0*t47;
        const float t73 = t23*t52 - t0*t54;
        const float t74 = 7.81459f*r;
        const float t75 = 0.1653923f*q;
        const float t76 = t74 - t38*t75 + 0.1653923f*r*t35;
        const float t77 = 7.82735f*q;
        const float t78 = t77 + 0.63801f*u;
        const float t79 = -t78 - t49*t75 + 0.1653923f*r*t5*t7;
        const float t80 = t32*t7;
        const float t81 = -t25*t7 - t29*t5;
        const float t82 = t51 - t34*t5;
        const float t83 = t7*t74;
        const float t84 = -t83 - t5*t78;
        const float t85 = 7.81459f*q;
        const float t86 = -t44*t85*t7*t7*t7 + 7.81459f*r*t0*t41*t49*t5;
        const float t87 = -0.63801f*v;
        const float t88 = t53*t77;
        const float t89 = 7.82735f*r*t44*t7;
        const float t90 = t87 + t88 + t89 + 7.9927425f*p + t35*t89 - t49*t88;
        const float t91 = t7*t90 - t5*t86;
        const float t92 = -t46*t77 + 7.82735f*r*t0*t40*t41;
        const float t93 = t53*t85;
        const float t94 = -t87 - t93 - 7.9799824f*p - t44*t83 - t49*t93 + 7.81459f*r*t0*t35*t41*t7;
        const float t95 = t7*t92 - t5*t94;
        const float t96 = t0*t27 + t23*t32;
        const float t97 = -t42 - t69;
        const float t98 = t71 + t23*t36 - t0*t25;
        const float t99 = -t23*t74 + cth*t7*t78;
        const float t100 = t23*t92 + t24*t94 - t0*t76;
        const float t101 = t23*t90 + t24*t86 - t0*t79;
        float res[36];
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
        res[21] = 0.0f;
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
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot + 3, 1u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        remus100_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        remus100_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const float psi_dot = eta_dot[5];
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = 6.22676f*fabsf(u) + 1.63819f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 130.851f*fabsf(w) + 3.10971f;
        const float t20 = 130.851f*fabsf(v) + 3.10971f;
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
        const float t34 = -0.610826f*t0;
        const float t35 = 19.3012f*fabsf(q) + 11.2056f;
        const float t36 = 19.3012f*fabsf(r) + 7.81459f;
        const float t37 = t26*t7;
        const float t38 = t35*t37 - t36*t37;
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
        res[21] = 0.610826f;
        res[22] = 0.0f;
        res[23] = t34;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t30*t36 + t32*t35;
        res[29] = t38;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t34;
        res[34] = t38;
        res[35] = 0.610826f*t29 + t31*t35 + t33*t36;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 6u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 6u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        remus100_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cth;
        remus100_analysis_f32_sincos_(theta, &sin_theta, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 6u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float res[6];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = 6.2664f*cth*sin_phi;
        res[4] = 6.2664f*cos_phi*sin_theta;
        res[5] = 0.0f;
        if (!remus100_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 6u);
            return remus100_analysis_f32_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 6u);
    }
    return REMUS100_OK;
}

int remus100_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        remus100_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        remus100_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const float t16 = 0.319005f*r;
        const float t17 = -t13;
        const float t18 = 0.319005f*p;
        const float t19 = t16*t2 + t17*t18;
        const float t20 = 0.63801f*t7;
        const float t21 = r*t20;
        const float t22 = 29.430298f*u;
        const float t23 = t22*t5;
        const float t24 = -t21 - t23;
        const float t25 = -0.5f*t12;
        const float t26 = q*t20;
        const float t27 = t26 - t22*t7;
        const float t28 = 0.5f*t17;
        const float t29 = 0.63801f*p;
        const float t30 = 29.430298f*t5;
        const float t31 = t0/cth;
        const float t32 = t31*t5*t5;
        const float t33 = q*t32;
        const float t34 = t31*t5;
        const float t35 = 0.63801f*t33 + t21*t34 + t29*t5 - t30*v - 29.430298f*t7*w;
        const float t36 = 0.5f*t2;
        const float t37 = t24*t25 + t27*t28 - t35*t36;
        const float t38 = -cth*p*t20 - cth*t30*w + 29.430298f*cth*t7*v;
        const float t39 = -cth*t26 + 29.430298f*cth*t7*u;
        const float t40 = -cth*t23 - t0*t29 + 0.63801f*cth*q*t5;
        const float t41 = t25*t39 + t28*t40 - t36*t38;
        const float t42 = t14*t18 + t16*t4;
        const float t43 = 0.5f*t14;
        const float t44 = -0.5f*t10;
        const float t45 = 0.5f*t4;
        const float t46 = t24*t44 + t27*t43 - t35*t45;
        const float t47 = t39*t44 + t40*t43 - t38*t45;
        const float t48 = cth*t7;
        const float t49 = t0*t16 + t18*t48;
        const float t50 = 0.5f*t7;
        const float t51 = cth*t50;
        const float t52 = 0.5f*t5;
        const float t53 = cth*t52;
        const float t54 = t24*t53 + t27*t51 - 0.5f*t0*t35;
        const float t55 = t39*t53 + t40*t51 - 0.5f*t0*t38;
        const float t56 = q*t5;
        const float t57 = r*t7;
        const float t58 = 0.319005f*u;
        const float t59 = 0.63801f*u;
        const float t60 = -t59 - 0.0127602f*q;
        const float t61 = 0.08907625f*t57 + 0.08269615f*t56 + t5*t58 + t52*t60;
        const float t62 = t48*t58 + t51*t60 - 0.0063801f*cth*r*t5;
        const float t63 = t20*v;
        const float t64 = t5*t59;
        const float t65 = 0.1653923f*p;
        const float t66 = t31*t7;
        const float t67 = t51*(-t63 + t64*t66 + t65*t7 + 15.64194f*t56*t66 + 15.62918f*r*t31*t7*t7) + t53*(15.6547f*t33 + t20*w + t32*t59 + t5*t65 + 15.64194f*t34*t57) - t50*(-cth*t63 + 0.63801f*cth*t5*w) - 0.5f*t0*(t64 + 0.1653923f*t56 + 0.1653923f*t57);
        float res[36];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = t19;
        res[4] = t37;
        res[5] = t41;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 0.0f;
        res[9] = t42;
        res[10] = t46;
        res[11] = t47;
        res[12] = 0.0f;
        res[13] = 0.0f;
        res[14] = 0.0f;
        res[15] = -t49;
        res[16] = -t54;
        res[17] = -t55;
        res[18] = -t19;
        res[19] = -t42;
        res[20] = t49;
        res[21] = 0.0f;
        res[22] = -t61;
        res[23] = t62;
        res[24] = -t37;
        res[25] = -t46;
        res[26] = t54;
        res[27] = t61;
        res[28] = 0.0f;
        res[29] = t67;
        res[30] = -t41;
        res[31] = -t47;
        res[32] = t55;
        res[33] = -t62;
        res[34] = -t67;
        res[35] = 0.0f;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t5;
        float t7;
        remus100_analysis_f32_sincos_(phi, &t5, &t7);
        const float psi = eta[5];
        float t3;
        float t1;
        remus100_analysis_f32_sincos_(psi, &t3, &t1);
        const float theta = eta[4];
        float t0;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t0, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const float t21 = 16.3819f*t4;
        const float t22 = r*t11 - q*t18;
        const float t23 = 62.1941f*t16 + 62.1941f*t9;
        const float t24 = q*t4 - p*t11;
        const float t25 = r*t2;
        const float t26 = -t25 + p*t17;
        const float t27 = 31.09705f*t10 + 31.09705f*t8;
        const float t28 = q*t2 - p*t15;
        const float t29 = -31.09705f*t13 + 31.09705f*t0*t3*t7;
        const float t30 = -62.1941f*t12 + 62.1941f*t14;
        const float t31 = r*t4;
        const float t32 = -t31 + p*t18;
        const float t33 = t20*t21 + t26*t27 + t28*t29 - 0.5f*t23*t24 - 0.5f*t30*t32 - 16.3819f*cth*t1*t22;
        const float t34 = q*t7;
        const float t35 = -cth*t34 + cth*r*t5;
        const float t36 = r*t0;
        const float t37 = cth*p;
        const float t38 = t37*t7;
        const float t39 = t36 + t38;
        const float t40 = cth*t5;
        const float t41 = 31.09705f*t40;
        const float t42 = cth*t7;
        const float t43 = 31.09705f*t42;
        const float t44 = -q*t0 - t37*t5;
        const float t45 = 16.3819f*t0;
        const float t46 = t20*t45 + 0.5f*t23*t44 + 0.5f*t30*t39 - t26*t41 - t28*t43 + 16.3819f*t2*t35;
        const float t47 = 62.1941f*w;
        const float t48 = t15*t47;
        const float t49 = -62.1941f*v + 0.63801f*p;
        const float t50 = -t49;
        const float t51 = t48 - t17*t50;
        const float t52 = 0.319005f*t25 - 0.319005f*p*t17;
        const float t53 = 0.63801f*q + 32.7638f*u;
        const float t54 = -t53;
        const float t55 = t17*t54 + t2*t47;
        const float t56 = 0.319005f*t7;
        const float t57 = t20*t56;
        const float t58 = t15*t53 + t2*t49;
        const float t59 = t5*t5;
        const float t60 = r*t5;
        const float t61 = t34 - t60;
        const float t62 = t0/cth;
        const float t63 = t61*t62;
        const float t64 = t5*t7;
        const float t65 = t63*t64;
        const float t66 = r*t7;
        const float t67 = p + t62*(t66 + q*t5);
        const float t68 = t67 - t65;
        const float t69 = -t5*t68 - t59*t63*t7;
        const float t70 = 0.319005f*t2;
        const float t71 = t69*t70;
        const float t72 = 0.319005f*t0;
        const float t73 = t26*t72;
        const float t74 = 0.319005f*t40;
        const float t75 = t20*t74;
        const float t76 = cth*t61;
        const float t77 = t59*t76;
        const float t78 = t7*t7;
        const float t79 = t76*t78;
        const float t80 = -t77 - t79;
        const float t81 = 0.5f*t80;
        const float t82 = t81*(-0.63801f*t14 + 0.63801f*t3*t7);
        const float t83 = t0*t61;
        const float t84 = t42*t68 - t83*t5*t5*t5;
        const float t85 = t70*t84;
        const float t86 = t21*t35 + t22*t45 + t27*t39 + t29*t44 - t24*t43 - t32*t41;
        const float t87 = t11*t47;
        const float t88 = t87 - t18*t50;
        const float t89 = 0.319005f*t31 - 0.319005f*p*t18;
        const float t90 = t18*t54 + t4*t47;
        const float t91 = t22*t56;
        const float t92 = t11*t53 + t4*t49;
        const float t93 = 0.319005f*t4;
        const float t94 = t69*t93;
        const float t95 = t32*t72;
        const float t96 = t22*t74;
        const float t97 = t81*(-0.63801f*t10 - 0.63801f*t8);
        const float t98 = t84*t93;
        const float t99 = t40*t47;
        const float t100 = -t99 + 0.319005f*t36 + 0.319005f*t38;
        const float t101 = t40*t53 - t0*t49;
        const float t102 = t42*t54 - t0*t47;
        const float t103 = t35*t56 + t69*t72;
        const float t104 = -t99 + cth*t50*t7;
        const float t105 = t0*t104;
        const float t106 = t35*t74 + t39*t72 + t72*t84 + t74*t80;
        const float t107 = 7.81459f*t66;
        const float t108 = 0.63801f*u + 7.82735f*q;
        const float t109 = -t108;
        const float t110 = 7.81459f*cth*t60;
        const float t111 = 0.08269615f*t77;
        const float t112 = 0.08269615f*t79;
        const float t113 = -t47*t7 - t5*t50;
        const float t114 = t53*t7;
        const float t115 = t5*t54;
        const float t116 = cth*t59;
        const float t117 = -t107 - t108*t5;
        const float t118 = -0.63801f*v + 0.1653923f*p;
        const float t119 = -t118;
        const float t120 = -t65 - t67;
        const float t121 = -3.913675f*t7*t84 + 3.907295f*t42*(t120*t7 + t5*t63*t78) + 3.907295f*t5*(t120*t40 - t83*t7*t7*t7) + 3.913675f*t40*t69;
        const float t122 = -7.81459f*t36 + t119*t42;
        const float t123 = t118*t40 - t0*t109;
        float res[36];
        res[0] = 0.0f;
        res[1] = -t33;
        res[2] = t46;
        res[3] = -t51 - t52;
        res[4] = t71 - t57 + t55*t7 - t5*t58;
        res[5] = t82 + t85 - t73 - t75 + t0*t51 + t40*t55 + t42*t58;
        res[6] = t33;
        res[7] = 0.0f;
        res[8] = t86;
        res[9] = -t88 - t89;
        res[10] = t94 - t91 + t7*t90 - t5*t92;
        res[11] = t97 + t98 - t95 - t96 + t0*t88 + t40*t90 + t42*t92;
        res[12] = -t46;
        res[13] = -t86;
        res[14] = 0.0f;
        res[15] = t100 + t42*t50;
        res[16] = -t103 + t102*t7 - t101*t5;
        res[17] = -t105 - t106 + cth*t101*t7 + cth*t102*t5;
        res[18] = t48 + t52 + t17*t49;
        res[19] = t87 + t89 + t18*t49;
        res[20] = -t100 + cth*t49*t7;
        res[21] = 0.0f;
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
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        remus100_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t19 = r*t1;
        const float t20 = 6.22676f*fabsf(u) + 1.63819f;
        const float t21 = cth*cth;
        const float t22 = t20*t21;
        const float t23 = 130.851f*fabsf(w) + 3.10971f;
        const float t24 = 130.851f*fabsf(v) + 3.10971f;
        const float t25 = t23*t7;
        const float t26 = t10*t24;
        const float t27 = t11*t26 + t13*t25 + t0*t2*t22;
        const float t28 = cth*t0;
        const float t29 = t20*t4;
        const float t30 = t14*t26 + t15*t25 - t28*t29;
        const float t31 = 62.1941f*w;
        const float t32 = t10*t31;
        const float t33 = -62.1941f*v + 0.63801f*p_;
        const float t34 = -t33;
        const float t35 = t32 - t34*t7;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float t36 = p_n1*t7 + p_n2*t13 + p_n3*t15;
        const float t37 = p_n1*t10 + p_n2*t11 + p_n3*t14;
        const float t38 = t37*t7 - t10*t36;
        const float t39 = 0.63801f*q + 32.7638f*u;
        const float t40 = t10*t39 + t28*t33;
        const float t41 = -t39;
        const float t42 = t28*t31 + t41*t7;
        const float t43 = cth*t2;
        const float t44 = p_n1*t28 + p_n2*t43 - p_n3*t4;
        const float t45 = t4*t44;
        const float t46 = cth*t36;
        const float t47 = cth*t37;
        const float t48 = t46*t6 + t47*t9 - t0*t45;
        const float t49 = cth*t44;
        const float t50 = t2*t49;
        const float t51 = t12*t36;
        const float t52 = -t11;
        const float t53 = t37*t52;
        const float t54 = -t29*t43 + t11*t14*t24 + t13*t15*t23;
        const float t55 = t11*t31;
        const float t56 = t55 - t13*t34;
        const float t57 = t13*t37 + t36*t52;
        const float t58 = t11*t39 + t33*t43;
        const float t59 = t13*t41 + t31*t43;
        const float t60 = t3*t47 + t46*t8 - t2*t45;
        const float t61 = t0*t49 + t10*t37 + t36*t7;
        const float t62 = t1*t1;
        const float t63 = t5*t5;
        const float t64 = t14*t31;
        const float t65 = t64 - cth*t34*t5;
        const float t66 = t15*t37 - t14*t36;
        const float t67 = t15*t41 - t31*t4;
        const float t68 = t14*t39 - t33*t4;
        const float t69 = t49 + t1*t37*t4 + t36*t4*t5;
        const float t70 = -t65;
        const float t71 = t14*t67 + t15*t68 - t4*t70;
        const float t72 = 7.81459f*r;
        const float t73 = t5*t72;
        const float t74 = 0.63801f*u + 7.82735f*q;
        const float t75 = -t74;
        const float p_n4 = p[3];
        const float t76 = p_n4*t4;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t77 = p_n5*t5 + p_n6*t17 + t17*t76;
        const float t78 = t1*t77;
        const float t79 = p_n6*t18 + t18*t76 - p_n5*t1;
        const float t80 = t5*t79;
        const float t81 = 7.81459f*cth*t19;
        const float t82 = 0.610826f*t4;
        const float t83 = t15*t77 - t14*t79;
        const float t84 = -t1*t34 - t31*t5;
        const float t85 = t39*t5;
        const float t86 = t1*t41;
        const float t87 = t73 + t1*t74;
        const float t88 = -0.63801f*v + 0.1653923f*p_;
        const float t89 = -t88;
        const float t90 = 19.3012f*fabsf(q) + 11.2056f;
        const float t91 = t5*t90 - t1*t89;
        const float t92 = 19.3012f*fabsf(r) + 7.81459f;
        const float t93 = t5*t88 - t1*t92;
        const float t94 = cth*p_n4 + t4*t78 + t4*t80;
        const float t95 = t81 + t82 - cth*t5*t74;
        const float t96 = t14*t90 + t15*t89 - t4*t72;
        const float t97 = t14*t88 + t15*t92 - t4*t75;
        float res[36];
        res[0] = t22*t0*t0 + t23*t7*t7 + t24*t10*t10;
        res[1] = t27;
        res[2] = t30;
        res[3] = -t35 - t38;
        res[4] = -t48 + t42*t5 - t1*t40;
        res[5] = t50 - t51 - t53 + t14*t42 + t15*t40 + t35*t4;
        res[6] = t27;
        res[7] = t22*t2*t2 + t23*t13*t13 + t24*t11*t11;
        res[8] = t54;
        res[9] = -t56 - t57;
        res[10] = -t60 + t5*t59 - t1*t58;
        res[11] = -t61 + t4*t56 + cth*t1*t59 + cth*t5*t58;
        res[12] = t30;
        res[13] = t54;
        res[14] = t20*t4*t4 + t21*t23*t63 + t21*t24*t62;
        res[15] = -t65 - t66;
        res[16] = t69 + t5*t67 - t1*t68;
        res[17] = t71;
        res[18] = t32 + t38 + t33*t7;
        res[19] = t55 + t57 + t13*t33;
        res[20] = t64 + t66 + t15*t33;
        res[21] = 0.610826f;
        res[22] = t73 - t78 - t80 - t1*t75;
        res[23] = t81 + t83 - t82 + t15*t75;
        res[24] = t48 + t28*t84 + t7*t85 - t10*t86;
        res[25] = t60 + t13*t85 + t43*t84 - t11*t86;
        res[26] = -t69 - t4*t84 + cth*t39*t63 - cth*t41*t62;
        res[27] = t78 + t80 - t87;
        res[28] = t5*t91 - t1*t93;
        res[29] = -t94 + t4*t87 + cth*t1*t91 + cth*t5*t93;
        res[30] = t51 + t53 - t50 + t10*t67 + t28*t70 + t68*t7;
        res[31] = t61 + t11*t67 + t13*t68 + t43*t70;
        res[32] = t71;
        res[33] = -t83 - t95;
        res[34] = t94 + t5*t96 - t1*t97;
        res[35] = t14*t96 + t15*t97 + t4*t95;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        remus100_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t23 = cth*t0;
        const float t24 = 62.1941f*t23;
        const float t25 = -q*t24 + 62.1941f*p_*t9;
        const float t26 = 62.1941f*p_;
        const float t27 = r*t24 - t26*t7;
        const float t28 = 32.7638f*q;
        const float t29 = r*t9;
        const float t30 = -32.7638f*t29 + t28*t7;
        const float t31 = cth*t30;
        const float t32 = 0.63801f*r;
        const float t33 = p_b3*t9;
        const float t34 = 0.63801f*p_;
        const float t35 = p_b2 + t34;
        const float t36 = -t33 + t35*t7 - t23*t32;
        const float t37 = p_b1*t9 - p_b2*t23;
        const float t38 = -p_b1 + 0.63801f*q;
        const float t39 = -0.63801f*t29 + p_b3*t23 + t38*t7;
        const float t40 = cth*t2;
        const float t41 = 62.1941f*t40;
        const float t42 = -q*t41 + 62.1941f*p_*t10;
        const float t43 = r*t10;
        const float t44 = -32.7638f*t43 + t11*t28;
        const float t45 = r*t41 - t11*t26;
        const float t46 = p_b3*t10;
        const float t47 = -t46 + t11*t35 - t32*t40;
        const float t48 = p_b1*t10 - p_b2*t40;
        const float t49 = -0.63801f*t43 + p_b3*t40 + t11*t38;
        const float t50 = 32.7638f*cth;
        const float t51 = t21*t50 - t22*t50;
        const float t52 = 62.1941f*t4;
        const float t53 = q*t52 + t12*t26;
        const float t54 = -r*t52 - t13*t26;
        const float t55 = -p_b3*t12;
        const float t56 = t55 + t13*t35 + t32*t4;
        const float t57 = p_b1*t12 + p_b2*t4;
        const float t58 = p_b3*t4;
        const float t59 = -t58 - 0.63801f*cth*t22 + cth*t38*t5;
        const float t60 = t13*t57;
        const float t61 = p_b1*t5;
        const float t62 = t1*t1;
        const float t63 = -0.63801f*t1*t21 + 0.63801f*r*t62;
        const float t64 = t5*t5;
        const float t65 = 0.63801f*q;
        const float t66 = -p_b1 - t64*t65 + 0.63801f*r*t1*t5;
        const float t67 = t5*t63 - t1*t66;
        const float t68 = t18*t1*t1*t1;
        const float t69 = -p_b3 - 0.63801f*t4*t68 + 0.63801f*q*t14*t4*t5*t62;
        const float t70 = 0.63801f*t20;
        const float t71 = p_b2 - t34 - t70 - t62*t70 - t15*t4*t65 + 0.63801f*q*t1*t14*t4*t64;
        const float t72 = t5*t69 - t1*t71;
        const float t73 = p_b5 - 0.1653923f*t22*t5 + 0.1653923f*q*t64;
        const float t74 = -p_b6 - 0.1653923f*r*t62 + 0.1653923f*q*t1*t5;
        const float t75 = t5*t74 - t1*t73;
        const float t76 = 7.81459f*t14*t4;
        const float t77 = q*t76*t5*t5*t5 - t22*t64*t76;
        const float t78 = 7.81459f*t17;
        const float t79 = 7.81459f*t20;
        const float t80 = p_b4 + t78 + t79 + 7.81459f*p_ + t64*t78 - t62*t79;
        const float t81 = t5*t80 - t1*t77;
        const float t82 = 7.82735f*t4;
        const float t83 = -t68*t82 + t14*t21*t62*t82;
        const float t84 = 7.82735f*t20;
        const float t85 = -p_b4 - t84 - 7.82735f*p_ - 7.82735f*t17 - t62*t84 + 7.82735f*q*t1*t14*t4*t64;
        const float t86 = t5*t83 - t1*t85;
        const float t87 = -t58 + t12*t63 + t13*t66;
        const float t88 = t12*t69 + t13*t71;
        const float t89 = t12*t74 + t13*t73;
        const float t90 = p_b5*t4 + t12*t80 + t13*t77;
        const float t91 = t12*t83 + t13*t85 - p_b6*t4;
        float res[36];
        res[0] = t0*t31 + t25*t7 + t27*t9;
        res[1] = t10*t27 + t11*t25 + t2*t31;
        res[2] = t12*t27 + t13*t25 - t30*t4;
        res[3] = t36;
        res[4] = t39*t5 - t1*t37;
        res[5] = t12*t39 + t13*t37 - t36*t4;
        res[6] = t23*t44 + t42*t7 + t45*t9;
        res[7] = t10*t45 + t11*t42 + t40*t44;
        res[8] = t12*t45 + t13*t42 - t4*t44;
        res[9] = t47;
        res[10] = t49*t5 - t1*t48;
        res[11] = t12*t49 + t13*t48 - t4*t47;
        res[12] = t23*t51 + t53*t7 + t54*t9;
        res[13] = t10*t54 + t11*t53 + t40*t51;
        res[14] = t12*t54 + t13*t53 - t4*t51;
        res[15] = t56;
        res[16] = t5*t59 - t1*t57;
        res[17] = t60 + t12*t59 - t4*t56;
        res[18] = t33 - p_b2*t7;
        res[19] = t46 - p_b2*t11;
        res[20] = -t55 - p_b2*t13;
        res[21] = 0.0f;
        res[22] = p_b5*t1 + p_b6*t5;
        res[23] = -p_b5*t13 + cth*p_b6*t1;
        res[24] = t23*t72 + t61*t7 + t67*t9;
        res[25] = t10*t67 + t11*t61 + t40*t72;
        res[26] = t12*t67 - t4*t72 + cth*p_b1*t64;
        res[27] = t75;
        res[28] = t5*t86 - t1*t81;
        res[29] = t12*t86 + t13*t81 - t4*t75;
        res[30] = t23*t88 + t57*t7 + t87*t9;
        res[31] = t10*t87 + t11*t57 + t40*t88;
        res[32] = t60 + t12*t87 - t4*t88;
        res[33] = t89;
        res[34] = t5*t91 - t1*t90;
        res[35] = t12*t91 + t13*t90 - t4*t89;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        remus100_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t18 = t14*t5;
        const float t19 = r*t18;
        const float t20 = t19*t4;
        const float t21 = q*t5;
        const float t22 = r*t1;
        const float t23 = 47.47895f*q;
        const float t24 = cth*t0;
        const float t25 = -t23*t24 + 62.1941f*p_*t9;
        const float t26 = 47.47895f*r;
        const float t27 = 62.1941f*p_;
        const float t28 = t24*t26 - t27*t7;
        const float t29 = t23*t7 - t26*t9;
        const float t30 = cth*t29;
        const float t31 = 0.319005f*p_;
        const float t32 = p_b2 + t31;
        const float t33 = 0.319005f*r;
        const float t34 = p_b3*t9 + t24*t33;
        const float t35 = -t34 + t32*t7;
        const float t36 = p_b1 - 0.319005f*q;
        const float t37 = -t36;
        const float t38 = t33*t4;
        const float t39 = t1*t1;
        const float t40 = p_b3 + t14*t38*t1*t1*t1 - 0.319005f*t14*t21*t39*t4;
        const float t41 = t33*t39;
        const float t42 = t33 + t41 - 0.319005f*q*t1*t5;
        const float t43 = -t42;
        const float t44 = t24*t40 + t37*t7 + t43*t9;
        const float t45 = t5*t5;
        const float t46 = 0.319005f*q;
        const float t47 = t45*t46;
        const float t48 = p_b1 + t47 - 0.319005f*t22*t5;
        const float t49 = t15*t4;
        const float t50 = t31 - p_b2 + t18*t38 + t46*t49 - t47*t49 + t18*t4*t41;
        const float t51 = t24*t50 + t48*t9;
        const float t52 = cth*t2;
        const float t53 = -t23*t52 + 62.1941f*p_*t10;
        const float t54 = t11*t23 - t10*t26;
        const float t55 = t26*t52 - t11*t27;
        const float t56 = p_b3*t10 + t33*t52;
        const float t57 = -t56 + t11*t32;
        const float t58 = t10*t43 + t11*t37 + t40*t52;
        const float t59 = t10*t48 + t50*t52;
        const float t60 = 47.47895f*cth;
        const float t61 = t21*t60 - t22*t60;
        const float t62 = t12*t27 + t23*t4;
        const float t63 = -t13*t27 - t26*t4;
        const float t64 = p_b3*t12;
        const float t65 = t38 - t64 + t13*t32;
        const float t66 = t12*t43 + t13*t37 - t4*t40;
        const float t67 = t12*t48 - t4*t50;
        const float t68 = -t32;
        const float t69 = -t38;
        const float t70 = p_b6 - 0.08269615f*t1*t21 + 0.08269615f*r*t39;
        const float t71 = p_b5 + 0.08269615f*q*t45 - 0.08269615f*r*t1*t5;
        const float t72 = -t71;
        const float t73 = t36*t5;
        const float t74 = -t48;
        const float t75 = t42*t5 - t1*t74;
        const float t76 = -t40;
        const float t77 = -t50;
        const float t78 = t5*t76 - t1*t77;
        const float t79 = -t70;
        const float t80 = t5*t79 - t1*t71;
        const float t81 = p_b4 + 7.82097f*p_ + 7.82097f*t17 + 7.82097f*t20 - 0.0063801f*t17*t45 + 0.0063801f*t20*t39;
        const float t82 = t1*t5;
        const float t83 = -t81;
        const float t84 = t12*t36 - t4*t68;
        const float t85 = t12*t42 + t13*t74 - p_b3*t4;
        const float t86 = t69 + t12*t76 + t13*t77;
        const float t87 = t12*t79 + t13*t71;
        const float t88 = t13*t83 - t4*t70;
        const float t89 = t12*t81 - t4*t72;
        float res[36];
        res[0] = t0*t30 + t25*t7 + t28*t9;
        res[1] = t10*t28 + t11*t25 + t2*t30;
        res[2] = t12*t28 + t13*t25 - t29*t4;
        res[3] = t35;
        res[4] = t44*t5 - t1*t51;
        res[5] = t12*t44 + t13*t51 - t35*t4;
        res[6] = t24*t54 + t53*t7 + t55*t9;
        res[7] = t10*t55 + t11*t53 + t52*t54;
        res[8] = t12*t55 + t13*t53 - t4*t54;
        res[9] = t57;
        res[10] = t5*t58 - t1*t59;
        res[11] = t12*t58 + t13*t59 - t4*t57;
        res[12] = t24*t61 + t62*t7 + t63*t9;
        res[13] = t10*t63 + t11*t62 + t52*t61;
        res[14] = t12*t63 + t13*t62 - t4*t61;
        res[15] = t65;
        res[16] = t5*t66 - t1*t67;
        res[17] = t12*t66 + t13*t67 - t4*t65;
        res[18] = t34 + t68*t7;
        res[19] = t56 + t11*t68;
        res[20] = t64 + t69 + t13*t68;
        res[21] = 0.0f;
        res[22] = t5*t70 - t1*t72;
        res[23] = t12*t70 + t13*t72;
        res[24] = t24*t78 + t7*t73 + t75*t9;
        res[25] = t10*t75 + t11*t73 + t52*t78;
        res[26] = t12*t75 - t4*t78 + cth*t36*t45;
        res[27] = t80;
        res[28] = -t81*t82 - t82*t83;
        res[29] = -t4*t80 + cth*t45*t81 - cth*t39*t83;
        res[30] = t24*t86 + t7*t84 + t85*t9;
        res[31] = t10*t85 + t11*t84 + t52*t86;
        res[32] = t12*t85 + t13*t84 - t4*t86;
        res[33] = t87;
        res[34] = t5*t88 - t1*t89;
        res[35] = t12*t88 + t13*t89 - t4*t87;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float t5;
        remus100_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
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
        const float t14 = 6.22676f*fabsf(u) + 1.63819f;
        const float t15 = cth*cth;
        const float t16 = t14*t15;
        const float t17 = 130.851f*fabsf(w) + 3.10971f;
        const float t18 = 130.851f*fabsf(v) + 3.10971f;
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
        const float t30 = -0.610826f*t4;
        const float t31 = 19.3012f*fabsf(q) + 11.2056f;
        const float t32 = 19.3012f*fabsf(r) + 7.81459f;
        const float t33 = t12*t5;
        const float t34 = t31*t33 - t32*t33;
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
        res[21] = 0.610826f;
        res[22] = 0.0f;
        res[23] = t30;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t26*t32 + t28*t31;
        res[29] = t34;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t30;
        res[34] = t34;
        res[35] = 0.610826f*t25 + t27*t31 + t29*t32;
        if (!remus100_analysis_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 36u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        remus100_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cos_theta;
        remus100_analysis_f32_sincos_(theta, &sin_theta, &cos_theta);
        float nu_dw[6];
        remus100_analysis_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float p_b4 = p_b[3];
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        res[0] = 0.5f*p*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 6.2664f*cos_phi*cos_theta;
        if (!remus100_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 1u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p_b, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float sin_phi;
        float cos_phi;
        remus100_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cth;
        remus100_analysis_f32_sincos_(theta, &sin_theta, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 1u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        res[0] = 0.5f*p_*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 6.2664f*cos_phi*cth;
        if (!remus100_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 1u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        remus100_analysis_f32_zero_(out, 12u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 12u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t2;
        float t6;
        remus100_analysis_f32_sincos_(phi, &t2, &t6);
        const float psi = eta[5];
        float t3;
        float t0;
        remus100_analysis_f32_sincos_(psi, &t3, &t0);
        const float theta = eta[4];
        float t5;
        float cth;
        remus100_analysis_f32_sincos_(theta, &t5, &cth);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 12u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) && remus100_analysis_f32_finite_(tau, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        remus100_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t22 = r*t2;
        const float theta_dot = -t22 + q*t6;
        const float psi_dot = t19 + t21;
        const float t23 = 6.22676f*fabsf(u) + 1.63819f;
        const float t24 = cth*cth;
        const float t25 = t23*t24;
        const float t26 = 130.851f*fabsf(w) + 3.10971f;
        const float t27 = 130.851f*fabsf(v) + 3.10971f;
        const float t28 = cth*t0;
        const float t29 = t23*t5;
        const float t30 = t26*t8;
        const float t31 = t11*t27;
        const float t32 = t15*t31 + t16*t30 - t28*t29;
        const float t33 = t12*t31 + t14*t30 + t0*t25*t3;
        const float t34 = 62.1941f*w;
        const float t35 = t11*t34;
        const float t36 = -62.1941f*v + 0.63801f*p_;
        const float t37 = -t36;
        const float t38 = t35 - t37*t8;
        const float t39 = -t11;
        const float p_n3 = p[2];
        const float t40 = cth*p_n3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t41 = p_n1*t8 + p_n2*t14 + t40*t6;
        const float t42 = t2*t40;
        const float t43 = t42 + p_n1*t11 + p_n2*t12;
        const float t44 = t39*t41 + t43*t8;
        const float t45 = 0.63801f*q + 32.7638f*u;
        const float t46 = t11*t45 + t28*t36;
        const float t47 = -t45;
        const float t48 = t28*t34 + t47*t8;
        const float t49 = p_n3*t5;
        const float t50 = cth*t3;
        const float t51 = -t49 + p_n1*t28 + p_n2*t50;
        const float t52 = t5*t51;
        const float t53 = cth*t41;
        const float t54 = cth*t43;
        const float t55 = t10*t54 + t53*t7 - t0*t52;
        const float t56 = cth*t51;
        const float t57 = t3*t56;
        const float t58 = t13*t41;
        const float t59 = -t12;
        const float t60 = t43*t59;
        const float t61 = -t29*t50 + t12*t15*t27 + t14*t16*t26;
        const float t62 = t12*t34;
        const float t63 = t62 - t14*t37;
        const float t64 = t14*t43 + t41*t59;
        const float t65 = t12*t45 + t36*t50;
        const float t66 = t14*t47 + t34*t50;
        const float t67 = t4*t54 + t53*t9 - t3*t52;
        const float t68 = t0*t56 + t11*t43 + t41*t8;
        const float t69 = t5*t5;
        const float t70 = t2*t2;
        const float t71 = t6*t6;
        const float t72 = t16*t47 - t34*t5;
        const float t73 = t15*t34;
        const float t74 = t73 - cth*t37*t6;
        const float t75 = -t74;
        const float t76 = t15*t45 - t36*t5;
        const float t77 = t15*t72 + t16*t76 - t5*t75;
        const float t78 = t16*t43 - t15*t41;
        const float t79 = t5*t6;
        const float t80 = t2*t5;
        const float t81 = t56 + t41*t79 + t43*t80;
        const float p_n4 = p[3];
        const float t82 = p_n4*t5;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t83 = p_n6*t20 + t20*t82 - p_n5*t2;
        const float t84 = p_n5*t6 + p_n6*t18 + t18*t82;
        const float t85 = 7.81459f*r;
        const float t86 = t6*t85;
        const float t87 = 0.63801f*u + 7.82735f*q;
        const float t88 = -t87;
        const float t89 = t2*t84;
        const float t90 = t6*t83;
        const float t91 = 7.81459f*cth*t22;
        const float t92 = 0.610826f*t5;
        const float t93 = t16*t84 - t15*t83;
        const float t94 = cth*p_n1;
        const float t95 = cth*p_n2;
        const float t96 = 1.0f/t24;
        const float t97 = p_n6*t96;
        const float t98 = p_n4*(t69*t96 + 1.0f);
        const float t99 = -0.63801f*v + 0.1653923f*p_;
        const float t100 = -t99;
        const float t101 = 19.3012f*fabsf(q) + 11.2056f;
        const float t102 = t101*t6 - t100*t2;
        const float t103 = 19.3012f*fabsf(r) + 7.81459f;
        const float t104 = t6*t99 - t103*t2;
        const float t105 = t86 + t2*t87;
        const float t106 = cth*p_n4 + t5*t89 + t5*t90;
        const float t107 = -t2*t37 - t34*t6;
        const float t108 = t45*t6;
        const float t109 = t2*t47;
        const float t110 = t91 + t92 - cth*t6*t87;
        const float t111 = t100*t16 + t101*t15 - t5*t85;
        const float t112 = t103*t16 + t15*t99 - t5*t88;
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
        res[6] = t11*tau2 + t8*tau3 - phi_dot*(-t38 - t44) - psi_dot*(t57 - t58 - t60 + t15*t48 + t16*t46 + t38*t5) - t32*z_dot - t33*y_dot - theta_dot*(-t55 + t48*t6 - t2*t46) - x_dot*(t25*t0*t0 + t26*t8*t8 + t27*t11*t11) + cth*t0*tau1;
        res[7] = t12*tau2 + t14*tau3 - phi_dot*(-t63 - t64) - psi_dot*(-t68 + t5*t63 + cth*t2*t66 + cth*t6*t65) - t33*x_dot - t61*z_dot - theta_dot*(-t67 + t6*t66 - t2*t65) - y_dot*(t25*t3*t3 + t26*t14*t14 + t27*t12*t12) + cth*t3*tau1;
        res[8] = -phi_dot*(-t74 - t78) - psi_dot*t77 - t32*x_dot - t5*tau1 - t61*y_dot - theta_dot*(t81 + t6*t72 - t2*t76) - z_dot*(t23*t69 + t24*t26*t71 + t24*t27*t70) + cth*t2*tau2 + cth*t6*tau3;
        const float tau4 = tau[3];
        res[9] = tau4 - 0.610826f*phi_dot - 6.2664f*t15 + r*t84 - psi_dot*(t91 + t93 - t92 + t16*t88) - q*t83 - t41*v - theta_dot*(t86 - t89 - t90 - t2*t88) - w*(-t42 + p_n1*t39 + p_n2*t59) - x_dot*(t35 + t44 + t36*t8) - y_dot*(t62 + t64 + t14*t36) - z_dot*(t73 + t78 + t16*t36);
        const float tau5 = tau[4];
        const float tau6 = tau[5];
        res[10] = -6.2664f*t79 + t6*tau5 - phi_dot*(t89 + t90 - t105) - psi_dot*(-t106 + t105*t5 + cth*t102*t2 + cth*t104*t6) - q*(t2*t98 + t80*t97) - r*(t6*t98 + t79*t97) - t2*tau6 - theta_dot*(t102*t6 - t104*t2) - u*(-t40 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t94 + t4*t95 - t2*t49) - w*(t7*t94 + t9*t95 - t49*t6) - x_dot*(t55 + t107*t28 + t108*t8 - t109*t11) - y_dot*(t67 + t107*t50 + t108*t14 - t109*t12) - z_dot*(-t81 - t107*t5 + cth*t45*t71 - cth*t47*t70);
        res[11] = -phi_dot*(-t110 - t93) - psi_dot*(t110*t5 + t111*t15 + t112*t16) - t5*tau4 - t77*z_dot - theta_dot*(t106 + t111*t6 - t112*t2) - u*(-p_n1*t50 + cth*p_n2*t0) - v*(p_n1*t59 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t58 + t60 - t57 + t11*t72 + t28*t75 + t76*t8) - y_dot*(t68 + t12*t72 + t14*t76 + t50*t75) + cth*t2*tau5 + cth*t6*tau6;
        if (!remus100_analysis_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_f32_zero_(out, 12u);
            return remus100_analysis_f32_finite_(eta, 6u) && remus100_analysis_f32_finite_(p, 6u) && remus100_analysis_f32_finite_(tau, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_f32_copy_(out, res, 12u);
    }
    return REMUS100_OK;
}
