/*
 * open_frame_uuv_analysis_f32.c: open_frame_uuv (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: open_frame_uuv_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "open_frame_uuv_analysis_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void open_frame_uuv_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void open_frame_uuv_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int open_frame_uuv_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of open_frame_uuv_analysis_f32_sincos_ */
static const float open_frame_uuv_analysis_f32_sincos_table_[64][2] = {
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
static inline void open_frame_uuv_analysis_f32_sincos_(float x, float *s, float *c)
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
        const float *t = open_frame_uuv_analysis_f32_sincos_table_[(unsigned int)k & 63u];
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
static const float open_frame_uuv_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float open_frame_uuv_analysis_f32_DW_COS_[8][2] = {
    { 1.0f, 0.0f },
    { -0.5f, 0.0f },
    { 0.041666668f, -1.2417635e-09f },
    { -0.0013888889f, 3.3631094e-11f },
    { 2.4801588e-05f, -3.406996e-13f },
    { -2.755732e-07f, 7.575112e-15f },
    { 2.0876756e-09f, 1.1082839e-16f },
    { -1.1470745e-11f, -2.3722077e-19f }
};


/* nu = M^-1 p_b, rounded once */
static void open_frame_uuv_analysis_f32_dw_minv_(const float p[3], float nu[3])
{
    float h[3];
    float l[3];
    int i;
    for (i = 0; i < 3; ++i) {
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
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.0034482758f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0034475327f) * x1_0 - pr) + (0.0034475327f) * x2_0) + (7.431954e-07f) * x1_0) + (7.431954e-07f) * x2_0) + ((1.2845829e-11f) * h[0] + (0.0034482758f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.0025969937f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0025968552f) * x1_1 - pr) + (0.0025968552f) * x2_1) + (1.3853423e-07f) * x1_1) + (1.3853423e-07f) * x2_1) + ((8.5147084e-11f) * h[1] + (0.0025969937f) * l[1]));
            s = t;
        }
        {
            const float pr = -0.0009837098f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0009832382f) * x1_2 - pr) + (-0.0009832382f) * x2_2) + (-4.7159847e-07f) * x1_2) + (-4.7159847e-07f) * x2_2) + ((5.2413004e-11f) * h[2] + (-0.0009837098f) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -0.0009837098f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0009832382f) * x1_1 - pr) + (-0.0009832382f) * x2_1) + (-4.7159847e-07f) * x1_1) + (-4.7159847e-07f) * x2_1) + ((5.2413004e-11f) * h[1] + (-0.0009837098f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.007948375f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.007946014f) * x1_2 - pr) + (0.007946014f) * x2_2) + (2.3609027e-06f) * x1_2) + (2.3609027e-06f) * x2_2) + ((-3.955574e-10f) * h[2] + (0.007948375f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

/* sin x and cos x as hi + lo, for |x| <= 6432.0f: x = k pi/2 + r, pi/2 in three pieces (k P1 exact for
   |k| < 2^12), the Taylor series of sin r / r and cos r in r^2 to the first term below 2^-48 at
   |r| = 0.8, the quadrant of k selected by products with exact 0 and 1; above the bound the libm values */
/* p_b = J(eta)^T p (codegen/extended.py jt_p) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void open_frame_uuv_analysis_f32_dw_jt_minv_(const float eta[3], const float p[3], float pb[3], float nu[3])
{
    float h[3];
    float l[3];
    int i;
    float s_h[1];
    float s_l[1];
    float c_h[1];
    float c_l[1];
    for (i = 0; i < 3; ++i) {
        h[i] = p[i];
        l[i] = 0.0f;
    }
    {
        int j;
        const float big = (float)(fabsf(eta[2]) > 6432.0f);
        const float xr = eta[2] * (1.0f - big);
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
        acc_h = open_frame_uuv_analysis_f32_DW_SIN_[7][0];
        acc_l = open_frame_uuv_analysis_f32_DW_SIN_[7][1];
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
                const float s_ = acc_h + open_frame_uuv_analysis_f32_DW_SIN_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (open_frame_uuv_analysis_f32_DW_SIN_[j][0] - z_)) + (acc_l + open_frame_uuv_analysis_f32_DW_SIN_[j][1]);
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
        acc_h = open_frame_uuv_analysis_f32_DW_COS_[7][0];
        acc_l = open_frame_uuv_analysis_f32_DW_COS_[7][1];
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
                const float s_ = acc_h + open_frame_uuv_analysis_f32_DW_COS_[j][0];
                const float z_ = s_ - acc_h;
                const float e_ = ((acc_h - (s_ - z_)) + (open_frame_uuv_analysis_f32_DW_COS_[j][0] - z_)) + (acc_l + open_frame_uuv_analysis_f32_DW_COS_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        cr_h = acc_h;
        cr_l = acc_l;
        s_h[0] = s_sign * ((1.0f - a) * sr_h + a * cr_h) + big * sinf(eta[2]);
        s_l[0] = s_sign * ((1.0f - a) * sr_l + a * cr_l);
        c_h[0] = c_sign * ((1.0f - a) * cr_h + a * sr_h) + big * cosf(eta[2]);
        c_l[0] = c_sign * ((1.0f - a) * cr_l + a * sr_l);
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
            union { float v; uint32_t u; } w11_m;
            w11_m.v = s_h[0];
            w11_m.u &= UINT32_C(0xFFFFF000);
            const float w11_1 = w11_m.v;
            const float w11_2 = s_h[0] - w11_1;
            union { float v; uint32_t u; } w12_m;
            w12_m.v = h[0];
            w12_m.u &= UINT32_C(0xFFFFF000);
            const float w12_1 = w12_m.v;
            const float w12_2 = h[0] - w12_1;
            const float p_ = s_h[0] * h[0];
            const float e_ = ((((w11_1 * w12_1 - p_) + w11_1 * w12_2) + w11_2 * w12_1) + w11_2 * w12_2) + (s_h[0] * l[0] + s_l[0] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { float v; uint32_t u; } w13_m;
            w13_m.v = s_h[0];
            w13_m.u &= UINT32_C(0xFFFFF000);
            const float w13_1 = w13_m.v;
            const float w13_2 = s_h[0] - w13_1;
            union { float v; uint32_t u; } w14_m;
            w14_m.v = h[1];
            w14_m.u &= UINT32_C(0xFFFFF000);
            const float w14_1 = w14_m.v;
            const float w14_2 = h[1] - w14_1;
            const float p_ = s_h[0] * h[1];
            const float e_ = ((((w13_1 * w14_1 - p_) + w13_1 * w14_2) + w13_2 * w14_1) + w13_2 * w14_2) + (s_h[0] * l[1] + s_l[0] * h[1]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { float v; uint32_t u; } w15_m;
            w15_m.v = c_h[0];
            w15_m.u &= UINT32_C(0xFFFFF000);
            const float w15_1 = w15_m.v;
            const float w15_2 = c_h[0] - w15_1;
            union { float v; uint32_t u; } w16_m;
            w16_m.v = h[0];
            w16_m.u &= UINT32_C(0xFFFFF000);
            const float w16_1 = w16_m.v;
            const float w16_2 = h[0] - w16_1;
            const float p_ = c_h[0] * h[0];
            const float e_ = ((((w15_1 * w16_1 - p_) + w15_1 * w16_2) + w15_2 * w16_1) + w15_2 * w16_2) + (c_h[0] * l[0] + c_l[0] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { float v; uint32_t u; } w17_m;
            w17_m.v = c_h[0];
            w17_m.u &= UINT32_C(0xFFFFF000);
            const float w17_1 = w17_m.v;
            const float w17_2 = c_h[0] - w17_1;
            union { float v; uint32_t u; } w18_m;
            w18_m.v = h[1];
            w18_m.u &= UINT32_C(0xFFFFF000);
            const float w18_1 = w18_m.v;
            const float w18_2 = h[1] - w18_1;
            const float p_ = c_h[0] * h[1];
            const float e_ = ((((w17_1 * w18_1 - p_) + w17_1 * w18_2) + w17_2 * w18_1) + w17_2 * w18_2) + (c_h[0] * l[1] + c_l[0] * h[1]);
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
    for (i = 0; i < 3; ++i) {
        pb[i] = h[i];
    }
    union { float v; uint32_t u; } w19_m;
    w19_m.v = h[0];
    w19_m.u &= UINT32_C(0xFFFFF000);
    const float w19_1 = w19_m.v;
    const float w19_2 = h[0] - w19_1;
    const float x1_0 = w19_1;
    const float x2_0 = w19_2;
    union { float v; uint32_t u; } w20_m;
    w20_m.v = h[1];
    w20_m.u &= UINT32_C(0xFFFFF000);
    const float w20_1 = w20_m.v;
    const float w20_2 = h[1] - w20_1;
    const float x1_1 = w20_1;
    const float x2_1 = w20_2;
    union { float v; uint32_t u; } w21_m;
    w21_m.v = h[2];
    w21_m.u &= UINT32_C(0xFFFFF000);
    const float w21_1 = w21_m.v;
    const float w21_2 = h[2] - w21_1;
    const float x1_2 = w21_1;
    const float x2_2 = w21_2;
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.0034482758f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0034475327f) * x1_0 - pr) + (0.0034475327f) * x2_0) + (7.431954e-07f) * x1_0) + (7.431954e-07f) * x2_0) + ((1.2845829e-11f) * h[0] + (0.0034482758f) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 0.0025969937f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0025968552f) * x1_1 - pr) + (0.0025968552f) * x2_1) + (1.3853423e-07f) * x1_1) + (1.3853423e-07f) * x2_1) + ((8.5147084e-11f) * h[1] + (0.0025969937f) * l[1]));
            s = t;
        }
        {
            const float pr = -0.0009837098f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0009832382f) * x1_2 - pr) + (-0.0009832382f) * x2_2) + (-4.7159847e-07f) * x1_2) + (-4.7159847e-07f) * x2_2) + ((5.2413004e-11f) * h[2] + (-0.0009837098f) * l[2]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -0.0009837098f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0009832382f) * x1_1 - pr) + (-0.0009832382f) * x2_1) + (-4.7159847e-07f) * x1_1) + (-4.7159847e-07f) * x2_1) + ((5.2413004e-11f) * h[1] + (-0.0009837098f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.007948375f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.007946014f) * x1_2 - pr) + (0.007946014f) * x2_2) + (2.3609027e-06f) * x1_2) + (2.3609027e-06f) * x2_2) + ((-3.955574e-10f) * h[2] + (0.007948375f) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
}

int open_frame_uuv_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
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
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float res[1];
        res[0] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t0;
        float t2;
        open_frame_uuv_analysis_f32_sincos_(psi, &t0, &t2);
        const float t1 = t0*t0;
        const float t3 = t2*t2;
        const float t4 = -114.0f*t0*t2;
        const float t5 = -50.0f*t0;
        const float t6 = 50.0f*t2;
        float res[9];
        res[0] = 290.0f*t3 + 404.0f*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 290.0f*t1 + 404.0f*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 132.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u) || !open_frame_uuv_analysis_f32_finite_(eta_dot, 2u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float psi_dot = eta_dot[2];
        const float t2 = 228.0f*psi_dot*t0*t1;
        const float t3 = 114.0f*psi_dot;
        const float t4 = t3*t1*t1 - t3*t0*t0;
        const float t5 = 50.0f*psi_dot;
        const float t6 = -t0*t5;
        const float t7 = -t1*t5;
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
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 114.0f*psi_dot*t0*t1;
        const float t3 = psi_dot*t1*t1;
        const float t4 = psi_dot*t0*t0;
        const float t5 = 290.0f*u;
        const float t6 = t1*t5;
        const float t7 = 404.0f*v;
        const float t8 = -t7 - 50.0f*psi_dot;
        const float t9 = t0*t5;
        float res[9];
        res[0] = t2;
        res[1] = 290.0f*t4 + 404.0f*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -404.0f*t4 - 290.0f*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 404.0f*t1*v;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u) || !open_frame_uuv_analysis_f32_finite_(eta_dot + 2, 1u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = t1*t1;
        const float t3 = 164.0f*fabsf(u) + 613.0f;
        const float t4 = t0*t0;
        const float t5 = 268.0f*fabsf(v) + 95.0f;
        const float t6 = t0*t1*t5 - t0*t1*t3;
        float res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0f;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 3u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 3u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = 57.0f*u;
        const float psi_dot = eta_dot[2];
        const float t3 = 25.0f*psi_dot + 57.0f*v;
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
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 347.0f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = 25.0f*psi_dot;
        const float t5 = t0*t4;
        const float t6 = 290.0f*u;
        const float t7 = t1*t6;
        const float t8 = 50.0f*psi_dot + 404.0f*v;
        const float t9 = -t8;
        const float t10 = t0*t6 + t1*t4;
        float res[9];
        res[0] = 0.0f;
        res[1] = t3;
        res[2] = t5 - t7 + t0*t9;
        res[3] = -t3;
        res[4] = 0.0f;
        res[5] = t10 + t1*t9;
        res[6] = t7 - t5 + t0*t8;
        res[7] = -t10 + t1*t8;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t2;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t2, &t0);
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float t1 = t0*u;
        const float t3 = t2*u;
        const float t4 = t2*t2;
        const float t5 = 164.0f*fabsf(u) + 613.0f;
        const float t6 = t0*t0;
        const float t7 = 268.0f*fabsf(v) + 95.0f;
        const float t8 = t0*t2*t7 - t0*t2*t5;
        const float t9 = 290.0f*t3;
        const float t10 = 50.0f*r + 404.0f*v;
        const float t11 = -t10;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t12 = p_n1*t0 + p_n2*t2;
        const float t13 = t12*t2;
        const float t14 = p_n2*t0 - p_n1*t2;
        const float t15 = t0*t14;
        const float t16 = 290.0f*t1 + t14*t2 - t0*t12;
        float res[9];
        res[0] = t4*t5 + t6*t7;
        res[1] = t8;
        res[2] = t13 + t15 - t9 + t0*t11;
        res[3] = t8;
        res[4] = t4*t7 + t5*t6;
        res[5] = t16 + t11*t2;
        res[6] = t9 - t13 - t15 + t0*t10;
        res[7] = -t16 + t10*t2;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float r = nu_dw[2];
        const float t2 = 114.0f*r*t0*t1;
        const float t3 = r*t1*t1;
        const float t4 = r*t0*t0;
        const float t5 = p_b1*t1;
        const float t6 = -p_b2 + 50.0f*r;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = -t2;
        res[1] = 290.0f*t3 + 404.0f*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -404.0f*t3 - 290.0f*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float r = nu_dw[2];
        const float t2 = 347.0f*r;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = p_b1*t1;
        const float t5 = p_b2 - 25.0f*r;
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
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t1;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t1, &t0);
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float t2 = t1*t1;
        const float t3 = 164.0f*fabsf(u) + 613.0f;
        const float t4 = t0*t0;
        const float t5 = 268.0f*fabsf(v) + 95.0f;
        const float t6 = t0*t1*t5 - t0*t1*t3;
        float res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0f;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0f;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 105.0f;
        if (!open_frame_uuv_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 9u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p_b, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float p_b1 = pb_dw[0];
        const float p_b2 = pb_dw[1];
        const float p_b3 = pb_dw[2];
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!open_frame_uuv_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 1u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        open_frame_uuv_analysis_f32_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_f32_finite_(eta, 3u)) {
        open_frame_uuv_analysis_f32_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        float t2;
        float t0;
        open_frame_uuv_analysis_f32_sincos_(psi, &t2, &t0);
        float pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float t1 = t0*u;
        const float x_dot = t1 - t2*v;
        const float t3 = t2*u;
        const float y_dot = t3 + t0*v;
        const float t4 = t2*t2;
        const float t5 = 164.0f*fabsf(u) + 613.0f;
        const float t6 = t0*t0;
        const float t7 = 268.0f*fabsf(v) + 95.0f;
        const float t8 = t0*t2*t7 - t0*t2*t5;
        const float t9 = 290.0f*t3;
        const float t10 = 50.0f*r + 404.0f*v;
        const float t11 = -t10;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t12 = p_n1*t0 + p_n2*t2;
        const float t13 = t12*t2;
        const float t14 = p_n2*t0 - p_n1*t2;
        const float t15 = t0*t14;
        const float t16 = 290.0f*t1 + t14*t2 - t0*t12;
        float res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        res[3] = t0*tau1 - r*(t13 + t15 - t9 + t0*t11) - t2*tau2 - t8*y_dot - x_dot*(t4*t5 + t6*t7);
        res[4] = t0*tau2 + t2*tau1 - r*(t16 + t11*t2) - t8*x_dot - y_dot*(t4*t7 + t5*t6);
        const float tau3 = tau[2];
        res[5] = tau3 - 105.0f*r + t12*v - t14*u - x_dot*(t9 - t13 - t15 + t0*t10) - y_dot*(-t16 + t10*t2);
        if (!open_frame_uuv_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_f32_zero_(out, 6u);
            return open_frame_uuv_analysis_f32_finite_(eta, 3u) && open_frame_uuv_analysis_f32_finite_(p, 3u) && open_frame_uuv_analysis_f32_finite_(tau, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_f32_copy_(out, res, 6u);
    }
    return OPEN_FRAME_UUV_OK;
}
