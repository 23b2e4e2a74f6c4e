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
#include <stdint.h>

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
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two floats, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain float.
 * Sums by Knuth's TwoSum and Dekker's FastTwoSum; products by Dekker's TwoProduct, each factor split by
 * masking the low 12 bits of its significand (no multiplication, so a fused multiply-add cannot change
 * the split, and nothing overflows in it; the union reinterprets the bits, C99 6.5.2.3). Each operation is
 * printed in place: the routines call nothing but libm.
 */
static const float bluerov2_heavy_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float bluerov2_heavy_analysis_f32_DW_COS_[8][2] = {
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
static void bluerov2_heavy_analysis_f32_dw_sincos_(const float x, float s[2], float c[2])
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
        acc_h = bluerov2_heavy_analysis_f32_DW_SIN_[7][0];
        acc_l = bluerov2_heavy_analysis_f32_DW_SIN_[7][1];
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
                const float s_ = acc_h + bluerov2_heavy_analysis_f32_DW_SIN_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (bluerov2_heavy_analysis_f32_DW_SIN_[j][0] - z_)) + (acc_l + bluerov2_heavy_analysis_f32_DW_SIN_[j][1]);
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
        acc_h = bluerov2_heavy_analysis_f32_DW_COS_[7][0];
        acc_l = bluerov2_heavy_analysis_f32_DW_COS_[7][1];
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
                const float s_ = acc_h + bluerov2_heavy_analysis_f32_DW_COS_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (bluerov2_heavy_analysis_f32_DW_COS_[j][0] - z_)) + (acc_l + bluerov2_heavy_analysis_f32_DW_COS_[j][1]);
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
static void bluerov2_heavy_analysis_f32_dw_minv_(const float p[6], float nu[6])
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
            const float pr = 0.05035247f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.050338745f) * x1_0 - pr) + (0.050338745f) * x2_0) + (1.37239695e-05f) * x1_0) + (1.37239695e-05f) * x2_0) + ((-1.8157508e-09f) * h[0] + (0.05035247f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.048496604f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.04849243f) * x1_1 - pr) + (0.04849243f) * x2_1) + (4.172325e-06f) * x1_1) + (4.172325e-06f) * x2_1) + ((1.271874e-09f) * h[1] + (0.048496604f) * l[1]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.031075202f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.031074524f) * x1_2 - pr) + (0.031074524f) * x2_2) + (6.7800283e-07f) * x1_2) + (6.7800283e-07f) * x2_2) + ((6.0197354e-11f) * h[2] + (0.031075202f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.2271714f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2265625f) * x1_3 - pr) + (2.2265625f) * x2_3) + (0.00060892105f) * x1_3) + (0.00060892105f) * x2_3) + ((7.115388e-08f) * h[3] + (2.2271714f) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.739726f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.7392578f) * x1_4 - pr) + (2.7392578f) * x2_4) + (0.0004682541f) * x1_4) + (0.0004682541f) * x2_4) + ((-3.9192095e-08f) * h[4] + (2.739726f) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.6891892f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.6889648f) * x1_5 - pr) + (1.6889648f) * x2_5) + (0.00022435188f) * x1_5) + (0.00022435188f) * x2_5) + ((-6.4437455e-09f) * h[5] + (1.6891892f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void bluerov2_heavy_analysis_f32_dw_jt_minv_(const float eta[6], const float p[6], float pb[6], float nu[6])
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
        bluerov2_heavy_analysis_f32_dw_sincos_(eta[3 + i], sv, cv);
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
            const float pr = 0.05035247f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.050338745f) * x1_0 - pr) + (0.050338745f) * x2_0) + (1.37239695e-05f) * x1_0) + (1.37239695e-05f) * x2_0) + ((-1.8157508e-09f) * h[0] + (0.05035247f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.048496604f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.04849243f) * x1_1 - pr) + (0.04849243f) * x2_1) + (4.172325e-06f) * x1_1) + (4.172325e-06f) * x2_1) + ((1.271874e-09f) * h[1] + (0.048496604f) * l[1]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.031075202f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.031074524f) * x1_2 - pr) + (0.031074524f) * x2_2) + (6.7800283e-07f) * x1_2) + (6.7800283e-07f) * x2_2) + ((6.0197354e-11f) * h[2] + (0.031075202f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.2271714f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2265625f) * x1_3 - pr) + (2.2265625f) * x2_3) + (0.00060892105f) * x1_3) + (0.00060892105f) * x2_3) + ((7.115388e-08f) * h[3] + (2.2271714f) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.739726f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.7392578f) * x1_4 - pr) + (2.7392578f) * x2_4) + (0.0004682541f) * x1_4) + (0.0004682541f) * x2_4) + ((-3.9192095e-08f) * h[4] + (2.739726f) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.6891892f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.6889648f) * x1_5 - pr) + (1.6889648f) * x2_5) + (0.00022435188f) * x1_5) + (0.00022435188f) * x2_5) + ((-6.4437455e-09f) * h[5] + (1.6891892f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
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
        float t2;
        float t6;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t2, &t6);
        const float psi = eta[5];
        float t3;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t0);
        const float theta = eta[4];
        float t5;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t5, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t12 = t7 + t4*t5;
        const float t13 = t10 - t3*t5*t6;
        const float t14 = -t13;
        const float t15 = cth*t2;
        const float t16 = cth*t6;
        const float t17 = 1.0f/cth;
        const float t18 = t17*t2;
        const float t19 = t17*t6;
        const float t20 = q*t6;
        const float t21 = r*t2;
        const float t22 = 141.0f*fabsf(u) + 13.7f;
        const float t23 = cth*cth;
        const float t24 = t22*t23;
        const float t25 = 217.0f*fabsf(v);
        const float t26 = 190.0f*fabsf(w) + 33.0f;
        const float t27 = t11*t25;
        const float t28 = t26*t8;
        const float t29 = t12*t27 + t14*t28 + t0*t24*t3;
        const float t30 = cth*t0;
        const float t31 = t22*t5;
        const float t32 = t15*t27 + t16*t28 - t30*t31;
        const float t33 = 32.18f*w;
        const float t34 = t11*t33;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float t35 = p_n1*t11 + p_n2*t12 + p_n3*t15;
        const float t36 = p_n1*t8 + p_n2*t14 + p_n3*t16;
        const float t37 = t34 + t35*t8 - t11*t36 - 20.62f*t8*v;
        const float t38 = 20.62f*v;
        const float t39 = -t30*t38 + 19.86f*t11*u;
        const float t40 = 19.86f*u;
        const float t41 = t40*t8;
        const float t42 = -t41 + t30*t33;
        const float t43 = cth*t3;
        const float t44 = p_n1*t30 + p_n2*t43 - p_n3*t5;
        const float t45 = t44*t5;
        const float t46 = cth*t36;
        const float t47 = cth*t35;
        const float t48 = t10*t47 + t46*t7 - t0*t45;
        const float t49 = cth*t44;
        const float t50 = t3*t49;
        const float t51 = t13*t36;
        const float t52 = -t12;
        const float t53 = t35*t52;
        const float t54 = -t31*t43 + t12*t15*t25 + t14*t16*t26;
        const float t55 = t12*t33;
        const float t56 = t55 + t14*t35 + t36*t52 - 20.62f*t14*v;
        const float t57 = -t38*t43 + 19.86f*t12*u;
        const float t58 = t14*t40;
        const float t59 = -t58 + t33*t43;
        const float t60 = t4*t47 + t46*t9 - t3*t45;
        const float t61 = t0*t49 + t11*t35 + t36*t8;
        const float t62 = t2*t2;
        const float t63 = t6*t6;
        const float t64 = t16*t38 - t15*t33;
        const float t65 = t64 + t15*t36 - t16*t35;
        const float t66 = 19.86f*t1;
        const float t67 = -t33*t5 - t6*t66;
        const float t68 = t2*t66 + t38*t5;
        const float t69 = t49 + t2*t35*t5 + t36*t5*t6;
        const float t70 = t15*t67 + t16*t68 - t5*t64;
        const float t71 = 1.19f*fabsf(p_);
        const float p_n4 = p[3];
        const float t72 = p_n4*t5;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t73 = p_n5*t6 + p_n6*t18 + t18*t72;
        const float t74 = t2*t73;
        const float t75 = p_n6*t19 + t19*t72 - p_n5*t2;
        const float t76 = t6*t75;
        const float t77 = 0.365f*q;
        const float t78 = 0.592f*r;
        const float t79 = t2*t77 + t6*t78;
        const float t80 = t79 - t74 - t76;
        const float t81 = t5*t71;
        const float t82 = 0.365f*cth*t20;
        const float t83 = 0.592f*cth*t21;
        const float t84 = t15*t75;
        const float t85 = t16*t73;
        const float t86 = -t2*t38 - t33*t6;
        const float t87 = 0.449f*p_;
        const float t88 = 1.5f*fabsf(r);
        const float t89 = t6*t87 - t2*t88;
        const float t90 = 0.47f*fabsf(q) + 0.8f;
        const float t91 = t2*t87 + t6*t90;
        const float t92 = cth*p_n4 + t5*t74 + t5*t76;
        const float t93 = t81 + t83 - t82;
        const float t94 = -t16*t87 - t5*t78 + cth*t2*t90;
        const float t95 = t15*t87 + t16*t88 + t5*t77;
        float res[36];
        res[0] = t24*t0*t0 + t25*t11*t11 + t26*t8*t8;
        res[1] = t29;
        res[2] = t32;
        res[3] = -t37;
        res[4] = -t48 + t42*t6 - t2*t39;
        res[5] = t50 - t51 - t53 + t15*t42 + t16*t39 - t5*(-t34 + t38*t8);
        res[6] = t29;
        res[7] = t24*t3*t3 + t25*t12*t12 + t26*t14*t14;
        res[8] = t54;
        res[9] = -t56;
        res[10] = -t60 + t59*t6 - t2*t57;
        res[11] = -t61 - t5*(-t55 + t14*t38) + cth*t2*t59 + cth*t57*t6;
        res[12] = t32;
        res[13] = t54;
        res[14] = t22*t5*t5 + t23*t25*t62 + t23*t26*t63;
        res[15] = t65;
        res[16] = t69 + t6*t67 - t2*t68;
        res[17] = t70;
        res[18] = t37;
        res[19] = t56;
        res[20] = -t65;
        res[21] = t71;
        res[22] = t80;
        res[23] = t83 + t85 - t81 - t82 - t84;
        res[24] = t48 + t30*t86 + t41*t6 + t11*t2*t40;
        res[25] = t60 + t43*t86 + t58*t6 + t12*t2*t40;
        res[26] = -t69 - t5*t86 + 19.86f*cth*t62*u + 19.86f*cth*t63*u;
        res[27] = -t80;
        res[28] = t6*t91 - t2*t89;
        res[29] = -t92 + t5*t79 + cth*t2*t91 + cth*t6*t89;
        res[30] = t51 + t53 - t50 + t11*t67 + t30*t64 + t68*t8;
        res[31] = t61 + t12*t67 + t14*t68 + t43*t64;
        res[32] = t70;
        res[33] = t84 - t85 - t93;
        res[34] = t92 + t6*t94 - t2*t95;
        res[35] = t15*t94 + t16*t95 + t5*t93;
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
        float t1;
        float t5;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t18 = r*t14;
        const float t19 = t18*t5;
        const float t20 = t19*t4;
        const float t21 = q*t5;
        const float t22 = r*t1;
        const float t23 = cth*t0;
        const float t24 = 32.18f*q;
        const float t25 = -t23*t24 + 32.18f*p_*t9;
        const float t26 = 20.62f*r;
        const float t27 = 20.62f*p_;
        const float t28 = t23*t26 - t27*t7;
        const float t29 = 19.86f*q;
        const float t30 = 19.86f*r;
        const float t31 = t29*t7 - t30*t9;
        const float t32 = cth*t31;
        const float t33 = p_b2*t7 - p_b3*t9;
        const float t34 = p_b1*t9 - p_b2*t23;
        const float t35 = p_b1*t7;
        const float t36 = -t35 + p_b3*t23;
        const float t37 = cth*t2;
        const float t38 = -t24*t37 + 32.18f*p_*t10;
        const float t39 = t11*t29 - t10*t30;
        const float t40 = t26*t37 - t11*t27;
        const float t41 = p_b2*t11 - p_b3*t10;
        const float t42 = p_b1*t10 - p_b2*t37;
        const float t43 = p_b1*t11;
        const float t44 = -t43 + p_b3*t37;
        const float t45 = 19.86f*cth;
        const float t46 = t21*t45 - t22*t45;
        const float t47 = t24*t4 + 32.18f*p_*t12;
        const float t48 = -t13*t27 - t26*t4;
        const float t49 = p_b2*t13 - p_b3*t12;
        const float t50 = p_b1*t12 + p_b2*t4;
        const float t51 = -p_b1*t13 - p_b3*t4;
        const float t52 = t12*t51 + t13*t50 - t4*t49;
        const float t53 = -p_b2*t1 - p_b3*t5;
        const float t54 = t1*t1;
        const float t55 = cth*p_b1;
        const float t56 = t5*t5;
        const float t57 = p_b5 - 0.449f*t22*t5 + 0.449f*q*t56;
        const float t58 = -p_b6 - 0.449f*r*t54 + 0.449f*q*t1*t5;
        const float t59 = t5*t58 - t1*t57;
        const float t60 = 0.592f*t4;
        const float t61 = t15*t60*t5*t5*t5 - t14*t22*t56*t60;
        const float t62 = 0.592f*t17;
        const float t63 = 0.592f*t20;
        const float t64 = p_b4 + t62 + t63 + 0.592f*p_ + t56*t62 - t54*t63;
        const float t65 = t5*t64 - t1*t61;
        const float t66 = 0.365f*t4;
        const float t67 = -t18*t66*t1*t1*t1 + t14*t21*t54*t66;
        const float t68 = 0.365f*t20;
        const float t69 = -p_b4 - t68 - 0.365f*p_ - 0.365f*t17 - t54*t68 + 0.365f*q*t1*t14*t4*t56;
        const float t70 = t5*t67 - t1*t69;
        const float t71 = t12*t58 + t13*t57;
        const float t72 = p_b5*t4 + t12*t64 + t13*t61;
        const float t73 = t12*t67 + t13*t69 - p_b6*t4;
        float res[36];
        res[0] = t0*t32 + t25*t7 + t28*t9;
        res[1] = t10*t28 + t11*t25 + t2*t32;
        res[2] = t12*t28 + t13*t25 - t31*t4;
        res[3] = t33;
        res[4] = t36*t5 - t1*t34;
        res[5] = t12*t36 + t13*t34 - t33*t4;
        res[6] = t23*t39 + t38*t7 + t40*t9;
        res[7] = t10*t40 + t11*t38 + t37*t39;
        res[8] = t12*t40 + t13*t38 - t39*t4;
        res[9] = t41;
        res[10] = t44*t5 - t1*t42;
        res[11] = t12*t44 + t13*t42 - t4*t41;
        res[12] = t23*t46 + t47*t7 + t48*t9;
        res[13] = t10*t48 + t11*t47 + t37*t46;
        res[14] = t12*t48 + t13*t47 - t4*t46;
        res[15] = t49;
        res[16] = t5*t51 - t1*t50;
        res[17] = t52;
        res[18] = -t33;
        res[19] = -t41;
        res[20] = -t49;
        res[21] = 0.0f;
        res[22] = p_b5*t1 + p_b6*t5;
        res[23] = -p_b5*t13 + cth*p_b6*t1;
        res[24] = t23*t53 + t35*t5 + p_b1*t1*t9;
        res[25] = t37*t53 + t43*t5 + p_b1*t1*t10;
        res[26] = t54*t55 + t55*t56 - t4*t53;
        res[27] = t59;
        res[28] = t5*t70 - t1*t65;
        res[29] = t12*t70 + t13*t65 - t4*t59;
        res[30] = t23*t49 + t50*t7 + t51*t9;
        res[31] = t10*t51 + t11*t50 + t37*t49;
        res[32] = t52;
        res[33] = t71;
        res[34] = t5*t73 - t1*t72;
        res[35] = t12*t73 + t13*t72 - t4*t71;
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
        float t1;
        float t5;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t15 = q*t1*t14;
        const float t16 = t15*t4;
        const float t17 = r*t14*t5;
        const float t18 = t17*t4;
        const float t19 = q*t5;
        const float t20 = r*t1;
        const float t21 = 26.02f*q;
        const float t22 = cth*t0;
        const float t23 = -t21*t22 + 26.4f*p_*t9;
        const float t24 = 20.24f*r;
        const float t25 = 26.4f*p_;
        const float t26 = t22*t24 - t25*t7;
        const float t27 = t21*t7 - t24*t9;
        const float t28 = cth*t27;
        const float t29 = p_b2*t7 - p_b3*t9;
        const float t30 = p_b1*t9 - p_b2*t22;
        const float t31 = p_b1*t7;
        const float t32 = -t31 + p_b3*t22;
        const float t33 = cth*t2;
        const float t34 = -t21*t33 + 26.4f*p_*t10;
        const float t35 = t11*t21 - t10*t24;
        const float t36 = t24*t33 - t11*t25;
        const float t37 = p_b2*t11 - p_b3*t10;
        const float t38 = p_b1*t10 - p_b2*t33;
        const float t39 = p_b1*t11;
        const float t40 = -t39 + p_b3*t33;
        const float t41 = -20.24f*cth*t20 + 26.02f*cth*t19;
        const float t42 = t12*t25 + t21*t4;
        const float t43 = -t13*t25 - t24*t4;
        const float t44 = p_b2*t13 - p_b3*t12;
        const float t45 = p_b1*t12 + p_b2*t4;
        const float t46 = -p_b1*t13 - p_b3*t4;
        const float t47 = t12*t46 + t13*t45 - t4*t44;
        const float t48 = t1*t1;
        const float t49 = p_b6 - 0.2245f*t1*t19 + 0.2245f*r*t48;
        const float t50 = t5*t5;
        const float t51 = p_b5 + 0.2245f*q*t50 - 0.2245f*r*t1*t5;
        const float t52 = -t51;
        const float t53 = -p_b2*t1 - p_b3*t5;
        const float t54 = cth*p_b1;
        const float t55 = -t49;
        const float t56 = t5*t55 - t1*t51;
        const float t57 = p_b4 + 0.4785f*p_ + 0.4785f*t16 + 0.4785f*t18 - 0.1135f*t18*t48 + 0.1135f*t16*t50;
        const float t58 = t1*t5;
        const float t59 = -t57;
        const float t60 = t12*t55 + t13*t51;
        const float t61 = t13*t59 - t4*t49;
        const float t62 = t12*t57 - t4*t52;
        float res[36];
        res[0] = t0*t28 + t23*t7 + t26*t9;
        res[1] = t10*t26 + t11*t23 + t2*t28;
        res[2] = t12*t26 + t13*t23 - t27*t4;
        res[3] = t29;
        res[4] = t32*t5 - t1*t30;
        res[5] = t12*t32 + t13*t30 - t29*t4;
        res[6] = t22*t35 + t34*t7 + t36*t9;
        res[7] = t10*t36 + t11*t34 + t33*t35;
        res[8] = t12*t36 + t13*t34 - t35*t4;
        res[9] = t37;
        res[10] = t40*t5 - t1*t38;
        res[11] = t12*t40 + t13*t38 - t37*t4;
        res[12] = t22*t41 + t42*t7 + t43*t9;
        res[13] = t10*t43 + t11*t42 + t33*t41;
        res[14] = t12*t43 + t13*t42 - t4*t41;
        res[15] = t44;
        res[16] = t46*t5 - t1*t45;
        res[17] = t47;
        res[18] = -t29;
        res[19] = -t37;
        res[20] = -t44;
        res[21] = 0.0f;
        res[22] = t49*t5 - t1*t52;
        res[23] = t12*t49 + t13*t52;
        res[24] = t22*t53 + t31*t5 + p_b1*t1*t9;
        res[25] = t33*t53 + t39*t5 + p_b1*t1*t10;
        res[26] = t48*t54 + t50*t54 - t4*t53;
        res[27] = t56;
        res[28] = -t57*t58 - t58*t59;
        res[29] = -t4*t56 + cth*t50*t57 - cth*t48*t59;
        res[30] = t22*t44 + t45*t7 + t46*t9;
        res[31] = t10*t46 + t11*t45 + t33*t44;
        res[32] = t47;
        res[33] = t60;
        res[34] = t5*t61 - t1*t62;
        res[35] = t12*t61 + t13*t62 - t4*t60;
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
        float t1;
        float t5;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t1, &t5);
        const float psi = eta[5];
        float t2;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t2, &t0);
        const float theta = eta[4];
        float t4;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t4, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t14 = 141.0f*fabsf(u) + 13.7f;
        const float t15 = cth*cth;
        const float t16 = t14*t15;
        const float t17 = 217.0f*fabsf(v);
        const float t18 = 190.0f*fabsf(w) + 33.0f;
        const float t19 = t17*t9;
        const float t20 = t18*t7;
        const float t21 = t10*t19 + t11*t20 + t0*t16*t2;
        const float t22 = cth*t14*t4;
        const float t23 = t12*t19 + t13*t20 - t0*t22;
        const float t24 = -t2*t22 + t10*t12*t17 + t11*t13*t18;
        const float t25 = t4*t4;
        const float t26 = t1*t1;
        const float t27 = t15*t26;
        const float t28 = t5*t5;
        const float t29 = t15*t28;
        const float t30 = 1.19f*fabsf(p_);
        const float t31 = -t30*t4;
        const float t32 = 1.5f*fabsf(r);
        const float t33 = 0.47f*fabsf(q) + 0.8f;
        const float t34 = t12*t5;
        const float t35 = t33*t34 - t32*t34;
        float res[36];
        res[0] = t16*t0*t0 + t17*t9*t9 + t18*t7*t7;
        res[1] = t21;
        res[2] = t23;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = t21;
        res[7] = t16*t2*t2 + t17*t10*t10 + t18*t11*t11;
        res[8] = t24;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = t23;
        res[13] = t24;
        res[14] = t14*t25 + t17*t27 + t18*t29;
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
        res[28] = t26*t32 + t28*t33;
        res[29] = t35;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = t31;
        res[34] = t35;
        res[35] = t25*t30 + t27*t33 + t29*t32;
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
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_minv_(p_b, nu_dw);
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
        res[0] = -0.982f*z + 0.5f*p*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 1.31588f*cos_phi*cos_theta;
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
        float sin_phi;
        float cos_phi;
        bluerov2_heavy_analysis_f32_sincos_(phi, &sin_phi, &cos_phi);
        const float theta = eta[4];
        float sin_theta;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &sin_theta, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        res[0] = -0.982f*z + 0.5f*p_*p_b4 + 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*w + 0.5f*p_b5*q + 0.5f*p_b6*r - 1.31588f*cos_phi*cth;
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
        float t2;
        float t6;
        bluerov2_heavy_analysis_f32_sincos_(phi, &t2, &t6);
        const float psi = eta[5];
        float t3;
        float t0;
        bluerov2_heavy_analysis_f32_sincos_(psi, &t3, &t0);
        const float theta = eta[4];
        float t5;
        float cth;
        bluerov2_heavy_analysis_f32_sincos_(theta, &t5, &cth);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 12u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) && bluerov2_heavy_analysis_f32_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        float pb_dw[6];
        float nu_dw[6];
        bluerov2_heavy_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const float t22 = q*t6;
        const float t23 = r*t2;
        const float theta_dot = t22 - t23;
        const float psi_dot = t19 + t21;
        const float t24 = 141.0f*fabsf(u) + 13.7f;
        const float t25 = cth*cth;
        const float t26 = t24*t25;
        const float t27 = 217.0f*fabsf(v);
        const float t28 = 190.0f*fabsf(w) + 33.0f;
        const float t29 = cth*t0;
        const float t30 = t24*t5;
        const float t31 = t11*t27;
        const float t32 = t28*t8;
        const float t33 = t15*t31 + t16*t32 - t29*t30;
        const float t34 = t12*t31 + t14*t32 + t0*t26*t3;
        const float t35 = 32.18f*w;
        const float t36 = t11*t35;
        const float p_n3 = p[2];
        const float t37 = cth*p_n3;
        const float t38 = t2*t37;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t39 = t38 + p_n1*t11 + p_n2*t12;
        const float t40 = -t11;
        const float t41 = p_n1*t8 + p_n2*t14 + t37*t6;
        const float t42 = t36 + t39*t8 + t40*t41 - 20.62f*t8*v;
        const float t43 = 20.62f*v;
        const float t44 = -t29*t43 + 19.86f*t11*u;
        const float t45 = 19.86f*u;
        const float t46 = t45*t8;
        const float t47 = -t46 + t29*t35;
        const float t48 = p_n3*t5;
        const float t49 = cth*t3;
        const float t50 = -t48 + p_n1*t29 + p_n2*t49;
        const float t51 = t5*t50;
        const float t52 = cth*t41;
        const float t53 = cth*t39;
        const float t54 = t10*t53 + t52*t7 - t0*t51;
        const float t55 = cth*t50;
        const float t56 = t3*t55;
        const float t57 = t13*t41;
        const float t58 = -t12;
        const float t59 = t39*t58;
        const float t60 = -t30*t49 + t12*t15*t27 + t14*t16*t28;
        const float t61 = t12*t35;
        const float t62 = t61 + t14*t39 + t41*t58 - 20.62f*t14*v;
        const float t63 = -t43*t49 + 19.86f*t12*u;
        const float t64 = t14*t45;
        const float t65 = -t64 + t35*t49;
        const float t66 = t4*t53 + t52*t9 - t3*t51;
        const float t67 = t0*t55 + t11*t39 + t41*t8;
        const float t68 = t5*t5;
        const float t69 = t2*t2;
        const float t70 = t6*t6;
        const float t71 = 19.86f*t1;
        const float t72 = t2*t71 + t43*t5;
        const float t73 = -t35*t5 - t6*t71;
        const float t74 = t16*t43 - t15*t35;
        const float t75 = t15*t73 + t16*t72 - t5*t74;
        const float t76 = t74 + t15*t41 - t16*t39;
        const float t77 = t5*t6;
        const float t78 = t2*t5;
        const float t79 = t55 + t39*t78 + t41*t77;
        const float t80 = 1.19f*fabsf(p_);
        const float p_n4 = p[3];
        const float t81 = p_n4*t5;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float t82 = p_n6*t20 + t20*t81 - p_n5*t2;
        const float t83 = p_n5*t6 + p_n6*t18 + t18*t81;
        const float t84 = t2*t83;
        const float t85 = t6*t82;
        const float t86 = 0.365f*q;
        const float t87 = 0.592f*r;
        const float t88 = t2*t86 + t6*t87;
        const float t89 = t88 - t84 - t85;
        const float t90 = t5*t80;
        const float t91 = 0.365f*cth*t22;
        const float t92 = 0.592f*cth*t23;
        const float t93 = t15*t82;
        const float t94 = t16*t83;
        const float t95 = cth*p_n1;
        const float t96 = cth*p_n2;
        const float t97 = 1.0f/t25;
        const float t98 = p_n6*t97;
        const float t99 = p_n4*(t68*t97 + 1.0f);
        const float t100 = 0.449f*p_;
        const float t101 = 1.5f*fabsf(r);
        const float t102 = t100*t6 - t101*t2;
        const float t103 = 0.47f*fabsf(q) + 0.8f;
        const float t104 = t100*t2 + t103*t6;
        const float t105 = cth*p_n4 + t5*t84 + t5*t85;
        const float t106 = -t2*t43 - t35*t6;
        const float t107 = t90 + t92 - t91;
        const float t108 = t100*t15 + t101*t16 + t5*t86;
        const float t109 = -t100*t16 - t5*t87 + cth*t103*t2;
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
        res[6] = phi_dot*t42 + t11*tau2 + t8*tau3 - psi_dot*(t56 - t57 - t59 + t15*t47 + t16*t44 - t5*(-t36 + t43*t8)) - t33*z_dot - t34*y_dot - theta_dot*(-t54 + t47*t6 - t2*t44) - x_dot*(t26*t0*t0 + t27*t11*t11 + t28*t8*t8) + cth*t0*tau1;
        res[7] = phi_dot*t62 + t12*tau2 + t14*tau3 - psi_dot*(-t67 - t5*(-t61 + t14*t43) + cth*t2*t65 + cth*t6*t63) - t34*x_dot - t60*z_dot - theta_dot*(-t66 + t6*t65 - t2*t63) - y_dot*(t26*t3*t3 + t27*t12*t12 + t28*t14*t14) + cth*t3*tau1;
        res[8] = -phi_dot*t76 - psi_dot*t75 - t33*x_dot - t5*tau1 - t60*y_dot - theta_dot*(t79 + t6*t73 - t2*t72) - z_dot*(t24*t68 + t25*t27*t69 + t25*t28*t70) + cth*t2*tau2 + cth*t6*tau3 + 0.982f;
        const float tau4 = tau[3];
        res[9] = tau4 - 1.31588f*t15 + r*t83 + t76*z_dot - phi_dot*t80 - psi_dot*(t92 + t94 - t90 - t91 - t93) - q*t82 - t41*v - t42*x_dot - t62*y_dot - t89*theta_dot - w*(-t38 + p_n1*t40 + p_n2*t58);
        const float tau5 = tau[4];
        const float tau6 = tau[5];
        res[10] = -1.31588f*t77 + phi_dot*t89 + t6*tau5 - psi_dot*(-t105 + t5*t88 + cth*t102*t6 + cth*t104*t2) - q*(t2*t99 + t78*t98) - r*(t6*t99 + t77*t98) - t2*tau6 - theta_dot*(t104*t6 - t102*t2) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t95 + t4*t96 - t2*t48) - w*(t7*t95 + t9*t96 - t48*t6) - x_dot*(t54 + t106*t29 + t46*t6 + t11*t2*t45) - y_dot*(t66 + t106*t49 + t6*t64 + t12*t2*t45) - z_dot*(-t79 - t106*t5 + 19.86f*cth*t69*u + 19.86f*cth*t70*u);
        res[11] = -phi_dot*(t93 - t107 - t94) - psi_dot*(t107*t5 + t108*t16 + t109*t15) - t5*tau4 - t75*z_dot - theta_dot*(t105 + t109*t6 - t108*t2) - u*(-p_n1*t49 + cth*p_n2*t0) - v*(p_n1*t58 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t57 + t59 - t56 + t11*t73 + t29*t74 + t72*t8) - y_dot*(t67 + t12*t73 + t14*t72 + t49*t74) + cth*t2*tau5 + cth*t6*tau6;
        if (!bluerov2_heavy_analysis_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_f32_zero_(out, 12u);
            return bluerov2_heavy_analysis_f32_finite_(eta, 6u) && bluerov2_heavy_analysis_f32_finite_(p, 6u) && bluerov2_heavy_analysis_f32_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_f32_copy_(out, res, 12u);
    }
    return BLUEROV2_HEAVY_OK;
}
