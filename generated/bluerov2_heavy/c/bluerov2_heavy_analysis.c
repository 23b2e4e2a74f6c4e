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
#include <stdint.h>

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
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two doubles, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain double.
 * Sums by Knuth's TwoSum and Dekker's FastTwoSum; products by Dekker's TwoProduct, each factor split by
 * masking the low 27 bits of its significand (no multiplication, so a fused multiply-add cannot change
 * the split, and nothing overflows in it; the union reinterprets the bits, C99 6.5.2.3). Each operation is
 * printed in place: the routines call nothing but libm.
 */
static const double bluerov2_heavy_analysis_DW_SIN_[14][2] = {
    { 1.0, 0.0 },
    { -0.16666666666666666, -9.25185853854297e-18 },
    { 0.008333333333333333, 1.1564823173178714e-19 },
    { -0.0001984126984126984, -1.7209558293420705e-22 },
    { 2.7557319223985893e-06, -1.858393274046472e-22 },
    { -2.505210838544172e-08, 1.448814070935912e-24 },
    { 1.6059043836821613e-10, 1.2585294588752098e-26 },
    { -7.647163731819816e-13, -7.03872877733453e-30 },
    { 2.8114572543455206e-15, 1.6508842730861433e-31 },
    { -8.22063524662433e-18, -2.2141894119604265e-34 },
    { 1.9572941063391263e-20, -1.3643503830087908e-36 },
    { -3.868170170630684e-23, 8.843177655482344e-40 },
    { 6.446950284384474e-26, -1.9330404233703465e-42 },
    { -9.183689863795546e-29, -1.4303150396787322e-45 }
};

static const double bluerov2_heavy_analysis_DW_COS_[14][2] = {
    { 1.0, 0.0 },
    { -0.5, 0.0 },
    { 0.041666666666666664, 2.3129646346357427e-18 },
    { -0.001388888888888889, 5.300543954373577e-20 },
    { 2.48015873015873e-05, 2.1511947866775882e-23 },
    { -2.755731922398589e-07, -2.3767714622250297e-23 },
    { 2.08767569878681e-09, -1.20734505911326e-25 },
    { -1.1470745597729725e-11, -2.0655512752830745e-28 },
    { 4.779477332387385e-14, 4.399205485834081e-31 },
    { -1.5619206968586225e-16, -1.1910679660273754e-32 },
    { 4.110317623312165e-19, 1.4412973378659527e-36 },
    { -8.896791392450574e-22, 7.911402614872376e-38 },
    { 1.6117375710961184e-24, -3.6846573564509766e-41 },
    { -2.4795962632247976e-27, 1.2953730964765229e-43 }
};


/* sin x and cos x as hi + lo, for |x| <= 1647097.0: x = k pi/2 + r, pi/2 in three pieces (k P1 exact for
   |k| < 2^20), the Taylor series of sin r / r and cos r in r^2 to the first term below 2^-106 at
   |r| = 0.8, the quadrant of k selected by products with exact 0 and 1; above the bound the libm values */
static void bluerov2_heavy_analysis_dw_sincos_(const double x, double s[2], double c[2])
{
    {
        int j;
        const double big = (double)(fabs(x) > 1647097.0);
        const double xr = x * (1.0 - big);
        const double k = floor(xr * 0.6366197723675814 + 0.5);
        const double q = k - 4.0 * floor(0.25 * k);
        const double b = floor(0.5 * q); /* q is 2 or 3 */
        const double a = q - 2.0 * b; /* q is odd */
        const double s_sign = (1.0 - 2.0 * b) * (1.0 - big);
        const double c_sign = (1.0 - 2.0 * (a + b - 2.0 * a * b)) * (1.0 - big); /* q is 1 or 2 */
        const double nk = -k;
        double r_h;
        double r_l;
        double z_h;
        double z_l;
        double sr_h;
        double sr_l;
        double cr_h;
        double cr_l;
        double acc_h;
        double acc_l;
        r_h = xr - k * 1.5707963267341256;
        r_l = 0.0;
        {
            union { double v; uint64_t u; } w1_m;
            w1_m.v = nk;
            w1_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w1_1 = w1_m.v;
            const double w1_2 = nk - w1_1;
            union { double v; uint64_t u; } w2_m;
            w2_m.v = 6.077100506506192e-11;
            w2_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w2_1 = w2_m.v;
            const double w2_2 = 6.077100506506192e-11 - w2_1;
            const double p_ = nk * 6.077100506506192e-11;
            const double e_ = ((((w1_1 * w2_1 - p_) + w1_1 * w2_2) + w1_2 * w2_1) + w1_2 * w2_2) + (nk * 3.5215598651832e-27 + 0.0 * 6.077100506506192e-11);
            z_h = p_ + e_;
            z_l = e_ - (z_h - p_);
        }
        {
            const double s_ = r_h + z_h;
            const double z_ = s_ - r_h;
            const double e_ = ((r_h - (s_ - z_)) + (z_h - z_)) + (r_l + z_l);
            r_h = s_ + e_;
            r_l = e_ - (r_h - s_);
        }
        {
            union { double v; uint64_t u; } w3_m;
            w3_m.v = r_h;
            w3_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w3_1 = w3_m.v;
            const double w3_2 = r_h - w3_1;
            union { double v; uint64_t u; } w4_m;
            w4_m.v = r_h;
            w4_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w4_1 = w4_m.v;
            const double w4_2 = r_h - w4_1;
            const double p_ = r_h * r_h;
            const double e_ = ((((w3_1 * w4_1 - p_) + w3_1 * w4_2) + w3_2 * w4_1) + w3_2 * w4_2) + (r_h * r_l + r_l * r_h);
            z_h = p_ + e_;
            z_l = e_ - (z_h - p_);
        }
        acc_h = bluerov2_heavy_analysis_DW_SIN_[13][0];
        acc_l = bluerov2_heavy_analysis_DW_SIN_[13][1];
        for (j = 12; j >= 0; --j) {
            {
                union { double v; uint64_t u; } w5_m;
                w5_m.v = acc_h;
                w5_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w5_1 = w5_m.v;
                const double w5_2 = acc_h - w5_1;
                union { double v; uint64_t u; } w6_m;
                w6_m.v = z_h;
                w6_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w6_1 = w6_m.v;
                const double w6_2 = z_h - w6_1;
                const double p_ = acc_h * z_h;
                const double e_ = ((((w5_1 * w6_1 - p_) + w5_1 * w6_2) + w5_2 * w6_1) + w5_2 * w6_2) + (acc_h * z_l + acc_l * z_h);
                acc_h = p_ + e_;
                acc_l = e_ - (acc_h - p_);
            }
            {
                const double s_ = acc_h + bluerov2_heavy_analysis_DW_SIN_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (bluerov2_heavy_analysis_DW_SIN_[j][0] - z_)) + (acc_l + bluerov2_heavy_analysis_DW_SIN_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        {
            union { double v; uint64_t u; } w7_m;
            w7_m.v = r_h;
            w7_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w7_1 = w7_m.v;
            const double w7_2 = r_h - w7_1;
            union { double v; uint64_t u; } w8_m;
            w8_m.v = acc_h;
            w8_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w8_1 = w8_m.v;
            const double w8_2 = acc_h - w8_1;
            const double p_ = r_h * acc_h;
            const double e_ = ((((w7_1 * w8_1 - p_) + w7_1 * w8_2) + w7_2 * w8_1) + w7_2 * w8_2) + (r_h * acc_l + r_l * acc_h);
            sr_h = p_ + e_;
            sr_l = e_ - (sr_h - p_);
        }
        acc_h = bluerov2_heavy_analysis_DW_COS_[13][0];
        acc_l = bluerov2_heavy_analysis_DW_COS_[13][1];
        for (j = 12; j >= 0; --j) {
            {
                union { double v; uint64_t u; } w9_m;
                w9_m.v = acc_h;
                w9_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w9_1 = w9_m.v;
                const double w9_2 = acc_h - w9_1;
                union { double v; uint64_t u; } w10_m;
                w10_m.v = z_h;
                w10_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w10_1 = w10_m.v;
                const double w10_2 = z_h - w10_1;
                const double p_ = acc_h * z_h;
                const double e_ = ((((w9_1 * w10_1 - p_) + w9_1 * w10_2) + w9_2 * w10_1) + w9_2 * w10_2) + (acc_h * z_l + acc_l * z_h);
                acc_h = p_ + e_;
                acc_l = e_ - (acc_h - p_);
            }
            {
                const double s_ = acc_h + bluerov2_heavy_analysis_DW_COS_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (bluerov2_heavy_analysis_DW_COS_[j][0] - z_)) + (acc_l + bluerov2_heavy_analysis_DW_COS_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        cr_h = acc_h;
        cr_l = acc_l;
        s[0] = s_sign * ((1.0 - a) * sr_h + a * cr_h) + big * sin(x);
        s[1] = s_sign * ((1.0 - a) * sr_l + a * cr_l);
        c[0] = c_sign * ((1.0 - a) * cr_h + a * sr_h) + big * cos(x);
        c[1] = c_sign * ((1.0 - a) * cr_l + a * sr_l);
    }
}

/* nu = M^-1 p_b, rounded once */
static void bluerov2_heavy_analysis_dw_minv_(const double p[6], double nu[6])
{
    double h[6];
    double l[6];
    int i;
    for (i = 0; i < 6; ++i) {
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
    union { double v; uint64_t u; } w4_m;
    w4_m.v = h[3];
    w4_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w4_1 = w4_m.v;
    const double w4_2 = h[3] - w4_1;
    const double x1_3 = w4_1;
    const double x2_3 = w4_2;
    union { double v; uint64_t u; } w5_m;
    w5_m.v = h[4];
    w5_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w5_1 = w5_m.v;
    const double w5_2 = h[4] - w5_1;
    const double x1_4 = w5_1;
    const double x2_4 = w5_2;
    union { double v; uint64_t u; } w6_m;
    w6_m.v = h[5];
    w6_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w6_1 = w6_m.v;
    const double w6_2 = h[5] - w6_1;
    const double x1_5 = w6_1;
    const double x2_5 = w6_2;
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.050352467270896276 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.050352467224001884) * x1_0 - pr) + (0.050352467224001884) * x2_0) + (4.689439114802241e-11) * x1_0) + (4.689439114802241e-11) * x2_0) + ((-1.6910496724527182e-18) * h[0] + (0.050352467270896276) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.04849660523763336 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.04849660489708185) * x1_1 - pr) + (0.04849660489708185) * x2_1) + (3.40551510602527e-10) * x1_1) + (3.40551510602527e-10) * x2_1) + ((3.1026480016500798e-18) * h[1] + (0.04849660523763336) * l[1]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.031075201988812928 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.03107520192861557) * x1_2 - pr) + (0.03107520192861557) * x2_2) + (6.019735751539024e-11) * x1_2) + (6.019735751539024e-11) * x2_2) + ((-2.9972226620357513e-19) * h[2] + (0.031075201988812928) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.2271714922048997 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.22717148065567) * x1_3 - pr) + (2.22717148065567) * x2_3) + (1.1549229572693775e-08) * x1_3) + (1.1549229572693775e-08) * x2_3) + ((3.8573450298780493e-17) * h[3] + (2.2271714922048997) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.73972602739726 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.7397260069847107) * x1_4 - pr) + (2.7397260069847107) * x2_4) + (2.0412549428527882e-08) * x1_4) + (2.0412549428527882e-08) * x2_4) + ((1.5208534583906253e-16) * h[4] + (2.73972602739726) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 1.6891891891891893 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.6891891658306122) * x1_5 - pr) + (1.6891891658306122) * x2_5) + (2.3358577072585263e-08) * x1_5) + (2.3358577072585263e-08) * x2_5) + ((-6.601326092365796e-17) * h[5] + (1.6891891891891893) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void bluerov2_heavy_analysis_dw_jt_minv_(const double eta[6], const double p[6], double pb[6], double nu[6])
{
    double h[6];
    double l[6];
    int i;
    double s_h[3];
    double s_l[3];
    double c_h[3];
    double c_l[3];
    for (i = 0; i < 6; ++i) {
        h[i] = p[i];
        l[i] = 0.0;
    }
    for (i = 0; i < 3; ++i) {
        double sv[2];
        double cv[2];
        bluerov2_heavy_analysis_dw_sincos_(eta[3 + i], sv, cv);
        s_h[i] = sv[0];
        s_l[i] = sv[1];
        c_h[i] = cv[0];
        c_l[i] = cv[1];
    }
    {
        double sa_h;
        double sa_l;
        double sb_h;
        double sb_l;
        double ca_h;
        double ca_l;
        double cb_h;
        double cb_l;
        {
            union { double v; uint64_t u; } w1_m;
            w1_m.v = s_h[2];
            w1_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w1_1 = w1_m.v;
            const double w1_2 = s_h[2] - w1_1;
            union { double v; uint64_t u; } w2_m;
            w2_m.v = h[0];
            w2_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w2_1 = w2_m.v;
            const double w2_2 = h[0] - w2_1;
            const double p_ = s_h[2] * h[0];
            const double e_ = ((((w1_1 * w2_1 - p_) + w1_1 * w2_2) + w1_2 * w2_1) + w1_2 * w2_2) + (s_h[2] * l[0] + s_l[2] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { double v; uint64_t u; } w3_m;
            w3_m.v = s_h[2];
            w3_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w3_1 = w3_m.v;
            const double w3_2 = s_h[2] - w3_1;
            union { double v; uint64_t u; } w4_m;
            w4_m.v = h[1];
            w4_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w4_1 = w4_m.v;
            const double w4_2 = h[1] - w4_1;
            const double p_ = s_h[2] * h[1];
            const double e_ = ((((w3_1 * w4_1 - p_) + w3_1 * w4_2) + w3_2 * w4_1) + w3_2 * w4_2) + (s_h[2] * l[1] + s_l[2] * h[1]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { double v; uint64_t u; } w5_m;
            w5_m.v = c_h[2];
            w5_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w5_1 = w5_m.v;
            const double w5_2 = c_h[2] - w5_1;
            union { double v; uint64_t u; } w6_m;
            w6_m.v = h[0];
            w6_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w6_1 = w6_m.v;
            const double w6_2 = h[0] - w6_1;
            const double p_ = c_h[2] * h[0];
            const double e_ = ((((w5_1 * w6_1 - p_) + w5_1 * w6_2) + w5_2 * w6_1) + w5_2 * w6_2) + (c_h[2] * l[0] + c_l[2] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { double v; uint64_t u; } w7_m;
            w7_m.v = c_h[2];
            w7_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w7_1 = w7_m.v;
            const double w7_2 = c_h[2] - w7_1;
            union { double v; uint64_t u; } w8_m;
            w8_m.v = h[1];
            w8_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w8_1 = w8_m.v;
            const double w8_2 = h[1] - w8_1;
            const double p_ = c_h[2] * h[1];
            const double e_ = ((((w7_1 * w8_1 - p_) + w7_1 * w8_2) + w7_2 * w8_1) + w7_2 * w8_2) + (c_h[2] * l[1] + c_l[2] * h[1]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const double s_ = ca_h + sb_h;
            const double z_ = s_ - ca_h;
            const double e_ = ((ca_h - (s_ - z_)) + (sb_h - z_)) + (ca_l + sb_l);
            h[0] = s_ + e_;
            l[0] = e_ - (h[0] - s_);
        }
        {
            const double s_ = cb_h + -sa_h;
            const double z_ = s_ - cb_h;
            const double e_ = ((cb_h - (s_ - z_)) + (-sa_h - z_)) + (cb_l + -sa_l);
            h[1] = s_ + e_;
            l[1] = e_ - (h[1] - s_);
        }
    }
    {
        double sa_h;
        double sa_l;
        double sb_h;
        double sb_l;
        double ca_h;
        double ca_l;
        double cb_h;
        double cb_l;
        {
            union { double v; uint64_t u; } w9_m;
            w9_m.v = s_h[1];
            w9_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w9_1 = w9_m.v;
            const double w9_2 = s_h[1] - w9_1;
            union { double v; uint64_t u; } w10_m;
            w10_m.v = h[0];
            w10_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w10_1 = w10_m.v;
            const double w10_2 = h[0] - w10_1;
            const double p_ = s_h[1] * h[0];
            const double e_ = ((((w9_1 * w10_1 - p_) + w9_1 * w10_2) + w9_2 * w10_1) + w9_2 * w10_2) + (s_h[1] * l[0] + s_l[1] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { double v; uint64_t u; } w11_m;
            w11_m.v = s_h[1];
            w11_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w11_1 = w11_m.v;
            const double w11_2 = s_h[1] - w11_1;
            union { double v; uint64_t u; } w12_m;
            w12_m.v = h[2];
            w12_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w12_1 = w12_m.v;
            const double w12_2 = h[2] - w12_1;
            const double p_ = s_h[1] * h[2];
            const double e_ = ((((w11_1 * w12_1 - p_) + w11_1 * w12_2) + w11_2 * w12_1) + w11_2 * w12_2) + (s_h[1] * l[2] + s_l[1] * h[2]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { double v; uint64_t u; } w13_m;
            w13_m.v = c_h[1];
            w13_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w13_1 = w13_m.v;
            const double w13_2 = c_h[1] - w13_1;
            union { double v; uint64_t u; } w14_m;
            w14_m.v = h[0];
            w14_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w14_1 = w14_m.v;
            const double w14_2 = h[0] - w14_1;
            const double p_ = c_h[1] * h[0];
            const double e_ = ((((w13_1 * w14_1 - p_) + w13_1 * w14_2) + w13_2 * w14_1) + w13_2 * w14_2) + (c_h[1] * l[0] + c_l[1] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { double v; uint64_t u; } w15_m;
            w15_m.v = c_h[1];
            w15_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w15_1 = w15_m.v;
            const double w15_2 = c_h[1] - w15_1;
            union { double v; uint64_t u; } w16_m;
            w16_m.v = h[2];
            w16_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w16_1 = w16_m.v;
            const double w16_2 = h[2] - w16_1;
            const double p_ = c_h[1] * h[2];
            const double e_ = ((((w15_1 * w16_1 - p_) + w15_1 * w16_2) + w15_2 * w16_1) + w15_2 * w16_2) + (c_h[1] * l[2] + c_l[1] * h[2]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const double s_ = ca_h + -sb_h;
            const double z_ = s_ - ca_h;
            const double e_ = ((ca_h - (s_ - z_)) + (-sb_h - z_)) + (ca_l + -sb_l);
            h[0] = s_ + e_;
            l[0] = e_ - (h[0] - s_);
        }
        {
            const double s_ = cb_h + sa_h;
            const double z_ = s_ - cb_h;
            const double e_ = ((cb_h - (s_ - z_)) + (sa_h - z_)) + (cb_l + sa_l);
            h[2] = s_ + e_;
            l[2] = e_ - (h[2] - s_);
        }
    }
    {
        double t_h;
        double t_l;
        {
            union { double v; uint64_t u; } w17_m;
            w17_m.v = s_h[1];
            w17_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w17_1 = w17_m.v;
            const double w17_2 = s_h[1] - w17_1;
            union { double v; uint64_t u; } w18_m;
            w18_m.v = h[3];
            w18_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w18_1 = w18_m.v;
            const double w18_2 = h[3] - w18_1;
            const double p_ = s_h[1] * h[3];
            const double e_ = ((((w17_1 * w18_1 - p_) + w17_1 * w18_2) + w17_2 * w18_1) + w17_2 * w18_2) + (s_h[1] * l[3] + s_l[1] * h[3]);
            t_h = p_ + e_;
            t_l = e_ - (t_h - p_);
        }
        {
            const double s_ = t_h + h[5];
            const double z_ = s_ - t_h;
            const double e_ = ((t_h - (s_ - z_)) + (h[5] - z_)) + (t_l + l[5]);
            t_h = s_ + e_;
            t_l = e_ - (t_h - s_);
        }
        {
            const double q = t_h / c_h[1];
            double m_h;
            double m_l;
            double d_h;
            double d_l;
            {
                union { double v; uint64_t u; } w19_m;
                w19_m.v = q;
                w19_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w19_1 = w19_m.v;
                const double w19_2 = q - w19_1;
                union { double v; uint64_t u; } w20_m;
                w20_m.v = c_h[1];
                w20_m.u &= UINT64_C(0xFFFFFFFFF8000000);
                const double w20_1 = w20_m.v;
                const double w20_2 = c_h[1] - w20_1;
                const double p_ = q * c_h[1];
                const double e_ = ((((w19_1 * w20_1 - p_) + w19_1 * w20_2) + w19_2 * w20_1) + w19_2 * w20_2) + (q * c_l[1] + 0.0 * c_h[1]);
                m_h = p_ + e_;
                m_l = e_ - (m_h - p_);
            }
            {
                const double s_ = t_h + -m_h;
                const double z_ = s_ - t_h;
                const double e_ = ((t_h - (s_ - z_)) + (-m_h - z_)) + (t_l + -m_l);
                d_h = s_ + e_;
                d_l = e_ - (d_h - s_);
            }
            const double q2 = (d_h + d_l) / c_h[1];
            h[5] = q + q2;
            l[5] = q2 - (h[5] - q);
        }
    }
    {
        double sa_h;
        double sa_l;
        double sb_h;
        double sb_l;
        double ca_h;
        double ca_l;
        double cb_h;
        double cb_l;
        {
            union { double v; uint64_t u; } w21_m;
            w21_m.v = s_h[0];
            w21_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w21_1 = w21_m.v;
            const double w21_2 = s_h[0] - w21_1;
            union { double v; uint64_t u; } w22_m;
            w22_m.v = h[1];
            w22_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w22_1 = w22_m.v;
            const double w22_2 = h[1] - w22_1;
            const double p_ = s_h[0] * h[1];
            const double e_ = ((((w21_1 * w22_1 - p_) + w21_1 * w22_2) + w21_2 * w22_1) + w21_2 * w22_2) + (s_h[0] * l[1] + s_l[0] * h[1]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { double v; uint64_t u; } w23_m;
            w23_m.v = s_h[0];
            w23_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w23_1 = w23_m.v;
            const double w23_2 = s_h[0] - w23_1;
            union { double v; uint64_t u; } w24_m;
            w24_m.v = h[2];
            w24_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w24_1 = w24_m.v;
            const double w24_2 = h[2] - w24_1;
            const double p_ = s_h[0] * h[2];
            const double e_ = ((((w23_1 * w24_1 - p_) + w23_1 * w24_2) + w23_2 * w24_1) + w23_2 * w24_2) + (s_h[0] * l[2] + s_l[0] * h[2]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { double v; uint64_t u; } w25_m;
            w25_m.v = c_h[0];
            w25_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w25_1 = w25_m.v;
            const double w25_2 = c_h[0] - w25_1;
            union { double v; uint64_t u; } w26_m;
            w26_m.v = h[1];
            w26_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w26_1 = w26_m.v;
            const double w26_2 = h[1] - w26_1;
            const double p_ = c_h[0] * h[1];
            const double e_ = ((((w25_1 * w26_1 - p_) + w25_1 * w26_2) + w25_2 * w26_1) + w25_2 * w26_2) + (c_h[0] * l[1] + c_l[0] * h[1]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { double v; uint64_t u; } w27_m;
            w27_m.v = c_h[0];
            w27_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w27_1 = w27_m.v;
            const double w27_2 = c_h[0] - w27_1;
            union { double v; uint64_t u; } w28_m;
            w28_m.v = h[2];
            w28_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w28_1 = w28_m.v;
            const double w28_2 = h[2] - w28_1;
            const double p_ = c_h[0] * h[2];
            const double e_ = ((((w27_1 * w28_1 - p_) + w27_1 * w28_2) + w27_2 * w28_1) + w27_2 * w28_2) + (c_h[0] * l[2] + c_l[0] * h[2]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const double s_ = ca_h + sb_h;
            const double z_ = s_ - ca_h;
            const double e_ = ((ca_h - (s_ - z_)) + (sb_h - z_)) + (ca_l + sb_l);
            h[1] = s_ + e_;
            l[1] = e_ - (h[1] - s_);
        }
        {
            const double s_ = cb_h + -sa_h;
            const double z_ = s_ - cb_h;
            const double e_ = ((cb_h - (s_ - z_)) + (-sa_h - z_)) + (cb_l + -sa_l);
            h[2] = s_ + e_;
            l[2] = e_ - (h[2] - s_);
        }
    }
    {
        double sa_h;
        double sa_l;
        double sb_h;
        double sb_l;
        double ca_h;
        double ca_l;
        double cb_h;
        double cb_l;
        {
            union { double v; uint64_t u; } w29_m;
            w29_m.v = s_h[0];
            w29_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w29_1 = w29_m.v;
            const double w29_2 = s_h[0] - w29_1;
            union { double v; uint64_t u; } w30_m;
            w30_m.v = h[5];
            w30_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w30_1 = w30_m.v;
            const double w30_2 = h[5] - w30_1;
            const double p_ = s_h[0] * h[5];
            const double e_ = ((((w29_1 * w30_1 - p_) + w29_1 * w30_2) + w29_2 * w30_1) + w29_2 * w30_2) + (s_h[0] * l[5] + s_l[0] * h[5]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { double v; uint64_t u; } w31_m;
            w31_m.v = s_h[0];
            w31_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w31_1 = w31_m.v;
            const double w31_2 = s_h[0] - w31_1;
            union { double v; uint64_t u; } w32_m;
            w32_m.v = h[4];
            w32_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w32_1 = w32_m.v;
            const double w32_2 = h[4] - w32_1;
            const double p_ = s_h[0] * h[4];
            const double e_ = ((((w31_1 * w32_1 - p_) + w31_1 * w32_2) + w31_2 * w32_1) + w31_2 * w32_2) + (s_h[0] * l[4] + s_l[0] * h[4]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { double v; uint64_t u; } w33_m;
            w33_m.v = c_h[0];
            w33_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w33_1 = w33_m.v;
            const double w33_2 = c_h[0] - w33_1;
            union { double v; uint64_t u; } w34_m;
            w34_m.v = h[5];
            w34_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w34_1 = w34_m.v;
            const double w34_2 = h[5] - w34_1;
            const double p_ = c_h[0] * h[5];
            const double e_ = ((((w33_1 * w34_1 - p_) + w33_1 * w34_2) + w33_2 * w34_1) + w33_2 * w34_2) + (c_h[0] * l[5] + c_l[0] * h[5]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { double v; uint64_t u; } w35_m;
            w35_m.v = c_h[0];
            w35_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w35_1 = w35_m.v;
            const double w35_2 = c_h[0] - w35_1;
            union { double v; uint64_t u; } w36_m;
            w36_m.v = h[4];
            w36_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w36_1 = w36_m.v;
            const double w36_2 = h[4] - w36_1;
            const double p_ = c_h[0] * h[4];
            const double e_ = ((((w35_1 * w36_1 - p_) + w35_1 * w36_2) + w35_2 * w36_1) + w35_2 * w36_2) + (c_h[0] * l[4] + c_l[0] * h[4]);
            cb_h = p_ + e_;
            cb_l = e_ - (cb_h - p_);
        }
        {
            const double s_ = ca_h + -sb_h;
            const double z_ = s_ - ca_h;
            const double e_ = ((ca_h - (s_ - z_)) + (-sb_h - z_)) + (ca_l + -sb_l);
            h[5] = s_ + e_;
            l[5] = e_ - (h[5] - s_);
        }
        {
            const double s_ = cb_h + sa_h;
            const double z_ = s_ - cb_h;
            const double e_ = ((cb_h - (s_ - z_)) + (sa_h - z_)) + (cb_l + sa_l);
            h[4] = s_ + e_;
            l[4] = e_ - (h[4] - s_);
        }
    }
    for (i = 0; i < 6; ++i) {
        pb[i] = h[i];
    }
    union { double v; uint64_t u; } w37_m;
    w37_m.v = h[0];
    w37_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w37_1 = w37_m.v;
    const double w37_2 = h[0] - w37_1;
    const double x1_0 = w37_1;
    const double x2_0 = w37_2;
    union { double v; uint64_t u; } w38_m;
    w38_m.v = h[1];
    w38_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w38_1 = w38_m.v;
    const double w38_2 = h[1] - w38_1;
    const double x1_1 = w38_1;
    const double x2_1 = w38_2;
    union { double v; uint64_t u; } w39_m;
    w39_m.v = h[2];
    w39_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w39_1 = w39_m.v;
    const double w39_2 = h[2] - w39_1;
    const double x1_2 = w39_1;
    const double x2_2 = w39_2;
    union { double v; uint64_t u; } w40_m;
    w40_m.v = h[3];
    w40_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w40_1 = w40_m.v;
    const double w40_2 = h[3] - w40_1;
    const double x1_3 = w40_1;
    const double x2_3 = w40_2;
    union { double v; uint64_t u; } w41_m;
    w41_m.v = h[4];
    w41_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w41_1 = w41_m.v;
    const double w41_2 = h[4] - w41_1;
    const double x1_4 = w41_1;
    const double x2_4 = w41_2;
    union { double v; uint64_t u; } w42_m;
    w42_m.v = h[5];
    w42_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w42_1 = w42_m.v;
    const double w42_2 = h[5] - w42_1;
    const double x1_5 = w42_1;
    const double x2_5 = w42_2;
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.050352467270896276 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.050352467224001884) * x1_0 - pr) + (0.050352467224001884) * x2_0) + (4.689439114802241e-11) * x1_0) + (4.689439114802241e-11) * x2_0) + ((-1.6910496724527182e-18) * h[0] + (0.050352467270896276) * l[0]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.04849660523763336 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.04849660489708185) * x1_1 - pr) + (0.04849660489708185) * x2_1) + (3.40551510602527e-10) * x1_1) + (3.40551510602527e-10) * x2_1) + ((3.1026480016500798e-18) * h[1] + (0.04849660523763336) * l[1]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.031075201988812928 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.03107520192861557) * x1_2 - pr) + (0.03107520192861557) * x2_2) + (6.019735751539024e-11) * x1_2) + (6.019735751539024e-11) * x2_2) + ((-2.9972226620357513e-19) * h[2] + (0.031075201988812928) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.2271714922048997 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.22717148065567) * x1_3 - pr) + (2.22717148065567) * x2_3) + (1.1549229572693775e-08) * x1_3) + (1.1549229572693775e-08) * x2_3) + ((3.8573450298780493e-17) * h[3] + (2.2271714922048997) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.73972602739726 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.7397260069847107) * x1_4 - pr) + (2.7397260069847107) * x2_4) + (2.0412549428527882e-08) * x1_4) + (2.0412549428527882e-08) * x2_4) + ((1.5208534583906253e-16) * h[4] + (2.73972602739726) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 1.6891891891891893 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.6891891658306122) * x1_5 - pr) + (1.6891891658306122) * x2_5) + (2.3358577072585263e-08) * x1_5) + (2.3358577072585263e-08) * x2_5) + ((-6.601326092365796e-17) * h[5] + (1.6891891891891893) * l[5]));
            s = t;
        }
        nu[5] = s + err;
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
        double t2;
        double t6;
        bluerov2_heavy_analysis_sincos_(phi, &t2, &t6);
        const double psi = eta[5];
        double t3;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t0);
        const double theta = eta[4];
        double t5;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t5, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t1 = cth*u;
        const double t4 = t2*t3;
        const double t7 = t0*t6;
        const double t8 = t4 + t5*t7;
        const double t9 = t3*t6;
        const double t10 = t0*t2;
        const double t11 = -t9 + t10*t5;
        const double t12 = t7 + t4*t5;
        const double t13 = t10 - t3*t5*t6;
        const double t14 = -t13;
        const double t15 = cth*t2;
        const double t16 = cth*t6;
        const double t17 = 1.0/cth;
        const double t18 = t17*t2;
        const double t19 = t17*t6;
        const double t20 = q*t6;
        const double t21 = r*t2;
        const double t22 = 141.0*fabs(u) + 13.7;
        const double t23 = cth*cth;
        const double t24 = t22*t23;
        const double t25 = 217.0*fabs(v);
        const double t26 = 190.0*fabs(w) + 33.0;
        const double t27 = t11*t25;
        const double t28 = t26*t8;
        const double t29 = t12*t27 + t14*t28 + t0*t24*t3;
        const double t30 = cth*t0;
        const double t31 = t22*t5;
        const double t32 = t15*t27 + t16*t28 - t30*t31;
        const double t33 = 32.18*w;
        const double t34 = t11*t33;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double t35 = p_n1*t11 + p_n2*t12 + p_n3*t15;
        const double t36 = p_n1*t8 + p_n2*t14 + p_n3*t16;
        const double t37 = t34 + t35*t8 - t11*t36 - 20.62*t8*v;
        const double t38 = 20.62*v;
        const double t39 = -t30*t38 + 19.86*t11*u;
        const double t40 = 19.86*u;
        const double t41 = t40*t8;
        const double t42 = -t41 + t30*t33;
        const double t43 = cth*t3;
        const double t44 = p_n1*t30 + p_n2*t43 - p_n3*t5;
        const double t45 = t44*t5;
        const double t46 = cth*t36;
        const double t47 = cth*t35;
        const double t48 = t10*t47 + t46*t7 - t0*t45;
        const double t49 = cth*t44;
        const double t50 = t3*t49;
        const double t51 = t13*t36;
        const double t52 = -t12;
        const double t53 = t35*t52;
        const double t54 = -t31*t43 + t12*t15*t25 + t14*t16*t26;
        const double t55 = t12*t33;
        const double t56 = t55 + t14*t35 + t36*t52 - 20.62*t14*v;
        const double t57 = -t38*t43 + 19.86*t12*u;
        const double t58 = t14*t40;
        const double t59 = -t58 + t33*t43;
        const double t60 = t4*t47 + t46*t9 - t3*t45;
        const double t61 = t0*t49 + t11*t35 + t36*t8;
        const double t62 = t2*t2;
        const double t63 = t6*t6;
        const double t64 = t16*t38 - t15*t33;
        const double t65 = t64 + t15*t36 - t16*t35;
        const double t66 = 19.86*t1;
        const double t67 = -t33*t5 - t6*t66;
        const double t68 = t2*t66 + t38*t5;
        const double t69 = t49 + t2*t35*t5 + t36*t5*t6;
        const double t70 = t15*t67 + t16*t68 - t5*t64;
        const double t71 = 1.19*fabs(p_);
        const double p_n4 = p[3];
        const double t72 = p_n4*t5;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t73 = p_n5*t6 + p_n6*t18 + t18*t72;
        const double t74 = t2*t73;
        const double t75 = p_n6*t19 + t19*t72 - p_n5*t2;
        const double t76 = t6*t75;
        const double t77 = 0.365*q;
        const double t78 = 0.592*r;
        const double t79 = t2*t77 + t6*t78;
        const double t80 = t79 - t74 - t76;
        const double t81 = t5*t71;
        const double t82 = 0.365*cth*t20;
        const double t83 = 0.592*cth*t21;
        const double t84 = t15*t75;
        const double t85 = t16*t73;
        const double t86 = -t2*t38 - t33*t6;
        const double t87 = 0.449*p_;
        const double t88 = 1.5*fabs(r);
        const double t89 = t6*t87 - t2*t88;
        const double t90 = 0.47*fabs(q) + 0.8;
        const double t91 = t2*t87 + t6*t90;
        const double t92 = cth*p_n4 + t5*t74 + t5*t76;
        const double t93 = t81 + t83 - t82;
        const double t94 = -t16*t87 - t5*t78 + cth*t2*t90;
        const double t95 = t15*t87 + t16*t88 + t5*t77;
        double res[36];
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
        res[26] = -t69 - t5*t86 + 19.86*cth*t62*u + 19.86*cth*t63*u;
        res[27] = -t80;
        res[28] = t6*t91 - t2*t89;
        res[29] = -t92 + t5*t79 + cth*t2*t91 + cth*t6*t89;
        res[30] = t51 + t53 - t50 + t11*t67 + t30*t64 + t68*t8;
        res[31] = t61 + t12*t67 + t14*t68 + t43*t64;
        res[32] = t70;
        res[33] = t84 - t85 - t93;
        res[34] = t92 + t6*t94 - t2*t95;
        res[35] = t15*t94 + t16*t95 + t5*t93;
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
        double t1;
        double t5;
        bluerov2_heavy_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double p_b3 = pb_dw[2];
        const double p_b4 = pb_dw[3];
        const double p_b5 = pb_dw[4];
        const double p_b6 = pb_dw[5];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t3 = t1*t2;
        const double t6 = t0*t5;
        const double t7 = t3 + t4*t6;
        const double t8 = t0*t1;
        const double t9 = t4*t8 - t2*t5;
        const double t10 = t6 + t3*t4;
        const double t11 = -t8 + t2*t4*t5;
        const double t12 = cth*t1;
        const double t13 = cth*t5;
        const double t14 = 1.0/cth;
        const double t15 = q*t14;
        const double t16 = t1*t15;
        const double t17 = t16*t4;
        const double t18 = r*t14;
        const double t19 = t18*t5;
        const double t20 = t19*t4;
        const double t21 = q*t5;
        const double t22 = r*t1;
        const double t23 = cth*t0;
        const double t24 = 32.18*q;
        const double t25 = -t23*t24 + 32.18*p_*t9;
        const double t26 = 20.62*r;
        const double t27 = 20.62*p_;
        const double t28 = t23*t26 - t27*t7;
        const double t29 = 19.86*q;
        const double t30 = 19.86*r;
        const double t31 = t29*t7 - t30*t9;
        const double t32 = cth*t31;
        const double t33 = p_b2*t7 - p_b3*t9;
        const double t34 = p_b1*t9 - p_b2*t23;
        const double t35 = p_b1*t7;
        const double t36 = -t35 + p_b3*t23;
        const double t37 = cth*t2;
        const double t38 = -t24*t37 + 32.18*p_*t10;
        const double t39 = t11*t29 - t10*t30;
        const double t40 = t26*t37 - t11*t27;
        const double t41 = p_b2*t11 - p_b3*t10;
        const double t42 = p_b1*t10 - p_b2*t37;
        const double t43 = p_b1*t11;
        const double t44 = -t43 + p_b3*t37;
        const double t45 = 19.86*cth;
        const double t46 = t21*t45 - t22*t45;
        const double t47 = t24*t4 + 32.18*p_*t12;
        const double t48 = -t13*t27 - t26*t4;
        const double t49 = p_b2*t13 - p_b3*t12;
        const double t50 = p_b1*t12 + p_b2*t4;
        const double t51 = -p_b1*t13 - p_b3*t4;
        const double t52 = t12*t51 + t13*t50 - t4*t49;
        const double t53 = -p_b2*t1 - p_b3*t5;
        const double t54 = t1*t1;
        const double t55 = cth*p_b1;
        const double t56 = t5*t5;
        const double t57 = p_b5 - 0.449*t22*t5 + 0.449*q*t56;
        const double t58 = -p_b6 - 0.449*r*t54 + 0.449*q*t1*t5;
        const double t59 = t5*t58 - t1*t57;
        const double t60 = 0.592*t4;
        const double t61 = t15*t60*t5*t5*t5 - t14*t22*t56*t60;
        const double t62 = 0.592*t17;
        const double t63 = 0.592*t20;
        const double t64 = p_b4 + t62 + t63 + 0.592*p_ + t56*t62 - t54*t63;
        const double t65 = t5*t64 - t1*t61;
        const double t66 = 0.365*t4;
        const double t67 = -t18*t66*t1*t1*t1 + t14*t21*t54*t66;
        const double t68 = 0.365*t20;
        const double t69 = -p_b4 - t68 - 0.365*p_ - 0.365*t17 - t54*t68 + 0.365*q*t1*t14*t4*t56;
        const double t70 = t5*t67 - t1*t69;
        const double t71 = t12*t58 + t13*t57;
        const double t72 = p_b5*t4 + t12*t64 + t13*t61;
        const double t73 = t12*t67 + t13*t69 - p_b6*t4;
        double res[36];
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
        res[21] = 0.0;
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
        double t1;
        double t5;
        bluerov2_heavy_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double p_b3 = pb_dw[2];
        const double p_b4 = pb_dw[3];
        const double p_b5 = pb_dw[4];
        const double p_b6 = pb_dw[5];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t3 = t1*t2;
        const double t6 = t0*t5;
        const double t7 = t3 + t4*t6;
        const double t8 = t0*t1;
        const double t9 = t4*t8 - t2*t5;
        const double t10 = t6 + t3*t4;
        const double t11 = -t8 + t2*t4*t5;
        const double t12 = cth*t1;
        const double t13 = cth*t5;
        const double t14 = 1.0/cth;
        const double t15 = q*t1*t14;
        const double t16 = t15*t4;
        const double t17 = r*t14*t5;
        const double t18 = t17*t4;
        const double t19 = q*t5;
        const double t20 = r*t1;
        const double t21 = 26.02*q;
        const double t22 = cth*t0;
        const double t23 = -t21*t22 + 26.4*p_*t9;
        const double t24 = 20.24*r;
        const double t25 = 26.4*p_;
        const double t26 = t22*t24 - t25*t7;
        const double t27 = t21*t7 - t24*t9;
        const double t28 = cth*t27;
        const double t29 = p_b2*t7 - p_b3*t9;
        const double t30 = p_b1*t9 - p_b2*t22;
        const double t31 = p_b1*t7;
        const double t32 = -t31 + p_b3*t22;
        const double t33 = cth*t2;
        const double t34 = -t21*t33 + 26.4*p_*t10;
        const double t35 = t11*t21 - t10*t24;
        const double t36 = t24*t33 - t11*t25;
        const double t37 = p_b2*t11 - p_b3*t10;
        const double t38 = p_b1*t10 - p_b2*t33;
        const double t39 = p_b1*t11;
        const double t40 = -t39 + p_b3*t33;
        const double t41 = -20.24*cth*t20 + 26.02*cth*t19;
        const double t42 = t12*t25 + t21*t4;
        const double t43 = -t13*t25 - t24*t4;
        const double t44 = p_b2*t13 - p_b3*t12;
        const double t45 = p_b1*t12 + p_b2*t4;
        const double t46 = -p_b1*t13 - p_b3*t4;
        const double t47 = t12*t46 + t13*t45 - t4*t44;
        const double t48 = t1*t1;
        const double t49 = p_b6 - 0.2245*t1*t19 + 0.2245*r*t48;
        const double t50 = t5*t5;
        const double t51 = p_b5 + 0.2245*q*t50 - 0.2245*r*t1*t5;
        const double t52 = -t51;
        const double t53 = -p_b2*t1 - p_b3*t5;
        const double t54 = cth*p_b1;
        const double t55 = -t49;
        const double t56 = t5*t55 - t1*t51;
        const double t57 = p_b4 + 0.4785*p_ + 0.4785*t16 + 0.4785*t18 - 0.1135*t18*t48 + 0.1135*t16*t50;
        const double t58 = t1*t5;
        const double t59 = -t57;
        const double t60 = t12*t55 + t13*t51;
        const double t61 = t13*t59 - t4*t49;
        const double t62 = t12*t57 - t4*t52;
        double res[36];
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
        res[21] = 0.0;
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
        double t1;
        double t5;
        bluerov2_heavy_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 36u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t3 = t1*t2;
        const double t6 = t0*t5;
        const double t7 = t3 + t4*t6;
        const double t8 = t0*t1;
        const double t9 = t4*t8 - t2*t5;
        const double t10 = t6 + t3*t4;
        const double t11 = -t8 + t2*t4*t5;
        const double t12 = cth*t1;
        const double t13 = cth*t5;
        const double t14 = 141.0*fabs(u) + 13.7;
        const double t15 = cth*cth;
        const double t16 = t14*t15;
        const double t17 = 217.0*fabs(v);
        const double t18 = 190.0*fabs(w) + 33.0;
        const double t19 = t17*t9;
        const double t20 = t18*t7;
        const double t21 = t10*t19 + t11*t20 + t0*t16*t2;
        const double t22 = cth*t14*t4;
        const double t23 = t12*t19 + t13*t20 - t0*t22;
        const double t24 = -t2*t22 + t10*t12*t17 + t11*t13*t18;
        const double t25 = t4*t4;
        const double t26 = t1*t1;
        const double t27 = t15*t26;
        const double t28 = t5*t5;
        const double t29 = t15*t28;
        const double t30 = 1.19*fabs(p_);
        const double t31 = -t30*t4;
        const double t32 = 1.5*fabs(r);
        const double t33 = 0.47*fabs(q) + 0.8;
        const double t34 = t12*t5;
        const double t35 = t33*t34 - t32*t34;
        double res[36];
        res[0] = t16*t0*t0 + t17*t9*t9 + t18*t7*t7;
        res[1] = t21;
        res[2] = t23;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t21;
        res[7] = t16*t2*t2 + t17*t10*t10 + t18*t11*t11;
        res[8] = t24;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t23;
        res[13] = t24;
        res[14] = t14*t25 + t17*t27 + t18*t29;
        res[15] = 0.0;
        res[16] = 0.0;
        res[17] = 0.0;
        res[18] = 0.0;
        res[19] = 0.0;
        res[20] = 0.0;
        res[21] = t30;
        res[22] = 0.0;
        res[23] = t31;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t26*t32 + t28*t33;
        res[29] = t35;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t31;
        res[34] = t35;
        res[35] = t25*t30 + t27*t33 + t29*t32;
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
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_minv_(p_b, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        double res[1];
        const double z = eta[2];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        const double p_b4 = p_b[3];
        const double p_b5 = p_b[4];
        const double p_b6 = p_b[5];
        res[0] = -0.982*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*cos_phi*cos_theta;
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
        double sin_phi;
        double cos_phi;
        bluerov2_heavy_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &sin_theta, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 1u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double p_b3 = pb_dw[2];
        const double p_b4 = pb_dw[3];
        const double p_b5 = pb_dw[4];
        const double p_b6 = pb_dw[5];
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        double res[1];
        const double z = eta[2];
        res[0] = -0.982*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 1.31588*cos_phi*cth;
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
        double t2;
        double t6;
        bluerov2_heavy_analysis_sincos_(phi, &t2, &t6);
        const double psi = eta[5];
        double t3;
        double t0;
        bluerov2_heavy_analysis_sincos_(psi, &t3, &t0);
        const double theta = eta[4];
        double t5;
        double cth;
        bluerov2_heavy_analysis_sincos_(theta, &t5, &cth);
        if (!(fabs(cth) >= BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_zero_(out, 12u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) && bluerov2_heavy_analysis_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_SINGULAR : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        bluerov2_heavy_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t1 = cth*u;
        const double t4 = t2*t3;
        const double t7 = t0*t6;
        const double t8 = t4 + t5*t7;
        const double t9 = t3*t6;
        const double t10 = t0*t2;
        const double t11 = -t9 + t10*t5;
        const double x_dot = t0*t1 + t11*v + t8*w;
        const double t12 = t7 + t4*t5;
        const double t13 = t10 - t3*t5*t6;
        const double t14 = -t13;
        const double y_dot = t1*t3 + t12*v + t14*w;
        const double t15 = cth*t2;
        const double t16 = cth*t6;
        const double z_dot = t15*v + t16*w - t5*u;
        const double t17 = 1.0/cth;
        const double t18 = t17*t2;
        const double t19 = q*t18;
        const double t20 = t17*t6;
        const double t21 = r*t20;
        const double phi_dot = p_ + t19*t5 + t21*t5;
        const double t22 = q*t6;
        const double t23 = r*t2;
        const double theta_dot = t22 - t23;
        const double psi_dot = t19 + t21;
        const double t24 = 141.0*fabs(u) + 13.7;
        const double t25 = cth*cth;
        const double t26 = t24*t25;
        const double t27 = 217.0*fabs(v);
        const double t28 = 190.0*fabs(w) + 33.0;
        const double t29 = cth*t0;
        const double t30 = t24*t5;
        const double t31 = t11*t27;
        const double t32 = t28*t8;
        const double t33 = t15*t31 + t16*t32 - t29*t30;
        const double t34 = t12*t31 + t14*t32 + t0*t26*t3;
        const double t35 = 32.18*w;
        const double t36 = t11*t35;
        const double p_n3 = p[2];
        const double t37 = cth*p_n3;
        const double t38 = t2*t37;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t39 = t38 + p_n1*t11 + p_n2*t12;
        const double t40 = -t11;
        const double t41 = p_n1*t8 + p_n2*t14 + t37*t6;
        const double t42 = t36 + t39*t8 + t40*t41 - 20.62*t8*v;
        const double t43 = 20.62*v;
        const double t44 = -t29*t43 + 19.86*t11*u;
        const double t45 = 19.86*u;
        const double t46 = t45*t8;
        const double t47 = -t46 + t29*t35;
        const double t48 = p_n3*t5;
        const double t49 = cth*t3;
        const double t50 = -t48 + p_n1*t29 + p_n2*t49;
        const double t51 = t5*t50;
        const double t52 = cth*t41;
        const double t53 = cth*t39;
        const double t54 = t10*t53 + t52*t7 - t0*t51;
        const double t55 = cth*t50;
        const double t56 = t3*t55;
        const double t57 = t13*t41;
        const double t58 = -t12;
        const double t59 = t39*t58;
        const double t60 = -t30*t49 + t12*t15*t27 + t14*t16*t28;
        const double t61 = t12*t35;
        const double t62 = t61 + t14*t39 + t41*t58 - 20.62*t14*v;
        const double t63 = -t43*t49 + 19.86*t12*u;
        const double t64 = t14*t45;
        const double t65 = -t64 + t35*t49;
        const double t66 = t4*t53 + t52*t9 - t3*t51;
        const double t67 = t0*t55 + t11*t39 + t41*t8;
        const double t68 = t5*t5;
        const double t69 = t2*t2;
        const double t70 = t6*t6;
        const double t71 = 19.86*t1;
        const double t72 = t2*t71 + t43*t5;
        const double t73 = -t35*t5 - t6*t71;
        const double t74 = t16*t43 - t15*t35;
        const double t75 = t15*t73 + t16*t72 - t5*t74;
        const double t76 = t74 + t15*t41 - t16*t39;
        const double t77 = t5*t6;
        const double t78 = t2*t5;
        const double t79 = t55 + t39*t78 + t41*t77;
        const double t80 = 1.19*fabs(p_);
        const double p_n4 = p[3];
        const double t81 = p_n4*t5;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t82 = p_n6*t20 + t20*t81 - p_n5*t2;
        const double t83 = p_n5*t6 + p_n6*t18 + t18*t81;
        const double t84 = t2*t83;
        const double t85 = t6*t82;
        const double t86 = 0.365*q;
        const double t87 = 0.592*r;
        const double t88 = t2*t86 + t6*t87;
        const double t89 = t88 - t84 - t85;
        const double t90 = t5*t80;
        const double t91 = 0.365*cth*t22;
        const double t92 = 0.592*cth*t23;
        const double t93 = t15*t82;
        const double t94 = t16*t83;
        const double t95 = cth*p_n1;
        const double t96 = cth*p_n2;
        const double t97 = 1.0/t25;
        const double t98 = p_n6*t97;
        const double t99 = p_n4*(t68*t97 + 1.0);
        const double t100 = 0.449*p_;
        const double t101 = 1.5*fabs(r);
        const double t102 = t100*t6 - t101*t2;
        const double t103 = 0.47*fabs(q) + 0.8;
        const double t104 = t100*t2 + t103*t6;
        const double t105 = cth*p_n4 + t5*t84 + t5*t85;
        const double t106 = -t2*t43 - t35*t6;
        const double t107 = t90 + t92 - t91;
        const double t108 = t100*t15 + t101*t16 + t5*t86;
        const double t109 = -t100*t16 - t5*t87 + cth*t103*t2;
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
        res[6] = phi_dot*t42 + t11*tau2 + t8*tau3 - psi_dot*(t56 - t57 - t59 + t15*t47 + t16*t44 - t5*(-t36 + t43*t8)) - t33*z_dot - t34*y_dot - theta_dot*(-t54 + t47*t6 - t2*t44) - x_dot*(t26*t0*t0 + t27*t11*t11 + t28*t8*t8) + cth*t0*tau1;
        res[7] = phi_dot*t62 + t12*tau2 + t14*tau3 - psi_dot*(-t67 - t5*(-t61 + t14*t43) + cth*t2*t65 + cth*t6*t63) - t34*x_dot - t60*z_dot - theta_dot*(-t66 + t6*t65 - t2*t63) - y_dot*(t26*t3*t3 + t27*t12*t12 + t28*t14*t14) + cth*t3*tau1;
        res[8] = -phi_dot*t76 - psi_dot*t75 - t33*x_dot - t5*tau1 - t60*y_dot - theta_dot*(t79 + t6*t73 - t2*t72) - z_dot*(t24*t68 + t25*t27*t69 + t25*t28*t70) + cth*t2*tau2 + cth*t6*tau3 + 0.982;
        const double tau4 = tau[3];
        res[9] = tau4 - 1.31588*t15 + r*t83 + t76*z_dot - phi_dot*t80 - psi_dot*(t92 + t94 - t90 - t91 - t93) - q*t82 - t41*v - t42*x_dot - t62*y_dot - t89*theta_dot - w*(-t38 + p_n1*t40 + p_n2*t58);
        const double tau5 = tau[4];
        const double tau6 = tau[5];
        res[10] = -1.31588*t77 + phi_dot*t89 + t6*tau5 - psi_dot*(-t105 + t5*t88 + cth*t102*t6 + cth*t104*t2) - q*(t2*t99 + t78*t98) - r*(t6*t99 + t77*t98) - t2*tau6 - theta_dot*(t104*t6 - t102*t2) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t95 + t4*t96 - t2*t48) - w*(t7*t95 + t9*t96 - t48*t6) - x_dot*(t54 + t106*t29 + t46*t6 + t11*t2*t45) - y_dot*(t66 + t106*t49 + t6*t64 + t12*t2*t45) - z_dot*(-t79 - t106*t5 + 19.86*cth*t69*u + 19.86*cth*t70*u);
        res[11] = -phi_dot*(t93 - t107 - t94) - psi_dot*(t107*t5 + t108*t16 + t109*t15) - t5*tau4 - t75*z_dot - theta_dot*(t105 + t109*t6 - t108*t2) - u*(-p_n1*t49 + cth*p_n2*t0) - v*(p_n1*t58 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t57 + t59 - t56 + t11*t73 + t29*t74 + t72*t8) - y_dot*(t67 + t12*t73 + t14*t72 + t49*t74) + cth*t2*tau5 + cth*t6*tau6;
        if (!bluerov2_heavy_analysis_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            bluerov2_heavy_analysis_zero_(out, 12u);
            return bluerov2_heavy_analysis_finite_(eta, 6u) && bluerov2_heavy_analysis_finite_(p, 6u) && bluerov2_heavy_analysis_finite_(tau, 6u) ? BLUEROV2_HEAVY_ERR_RANGE : BLUEROV2_HEAVY_ERR_NONFINITE;
        }
        bluerov2_heavy_analysis_copy_(out, res, 12u);
    }
    return BLUEROV2_HEAVY_OK;
}
