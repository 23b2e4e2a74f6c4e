/*
 * rexrov_analysis.c: rexrov (6 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: rexrov_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "rexrov_analysis.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void rexrov_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void rexrov_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int rexrov_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of rexrov_analysis_sincos_ */
static const double rexrov_analysis_sincos_table_[64][2] = {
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
static inline void rexrov_analysis_sincos_(double x, double *s, double *c)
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
        const double *t = rexrov_analysis_sincos_table_[(unsigned int)k & 63u];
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
static const double rexrov_analysis_DW_SIN_[14][2] = {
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

static const double rexrov_analysis_DW_COS_[14][2] = {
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
static void rexrov_analysis_dw_sincos_(const double x, double s[2], double c[2])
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
        acc_h = rexrov_analysis_DW_SIN_[13][0];
        acc_l = rexrov_analysis_DW_SIN_[13][1];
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
                const double s_ = acc_h + rexrov_analysis_DW_SIN_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (rexrov_analysis_DW_SIN_[j][0] - z_)) + (acc_l + rexrov_analysis_DW_SIN_[j][1]);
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
        acc_h = rexrov_analysis_DW_COS_[13][0];
        acc_l = rexrov_analysis_DW_COS_[13][1];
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
                const double s_ = acc_h + rexrov_analysis_DW_COS_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (rexrov_analysis_DW_COS_[j][0] - z_)) + (acc_l + rexrov_analysis_DW_COS_[j][1]);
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
static void rexrov_analysis_dw_minv_(const double p[6], double nu[6])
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
            const double pr = 0.0003813809407711281 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0003813809380517341) * x1_0 - pr) + (0.0003813809380517341) * x2_0) + (2.7193939916743404e-12) * x1_0) + (2.7193939916743404e-12) * x2_0) + ((-1.9192754976404798e-20) * h[0] + (0.0003813809407711281) * l[0]));
            s = t;
        }
        {
            const double pr = 1.1109435435468927e-06 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1109435433809267e-06) * x1_1 - pr) + (1.1109435433809267e-06) * x2_1) + (1.659659416191131e-16) * x1_1) + (1.659659416191131e-16) * x2_1) + ((-2.6629330349204194e-23) * h[1] + (1.1109435435468927e-06) * l[1]));
            s = t;
        }
        {
            const double pr = 9.984352921151252e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.98435280052945e-06) * x1_2 - pr) + (9.98435280052945e-06) * x2_2) + (1.20621801392648e-13) * x1_2) + (1.20621801392648e-13) * x2_2) + ((-2.4679122771309656e-22) * h[2] + (9.984352921151252e-06) * l[2]));
            s = t;
        }
        {
            const double pr = -3.0824171487332555e-06 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.082417094901757e-06) * x1_3 - pr) + (-3.082417094901757e-06) * x2_3) + (-5.3831498449379706e-14) * x1_3) + (-5.3831498449379706e-14) * x2_3) + ((6.871946309300569e-23) * h[3] + (-3.0824171487332555e-06) * l[3]));
            s = t;
        }
        {
            const double pr = 4.0906066139014734e-05 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.090606580575695e-05) * x1_4 - pr) + (4.090606580575695e-05) * x2_4) + (3.3325778118001304e-13) * x1_4) + (3.3325778118001304e-13) * x2_4) + ((1.6071504918644934e-21) * h[4] + (4.0906066139014734e-05) * l[4]));
            s = t;
        }
        {
            const double pr = 2.9489135361595253e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.948913504496886e-06) * x1_5 - pr) + (2.948913504496886e-06) * x2_5) + (3.1662639175166147e-14) * x1_5) + (3.1662639175166147e-14) * x2_5) + ((4.5518694009396837e-23) * h[5] + (2.9489135361595253e-06) * l[5]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 1.1109435435468927e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1109435433809267e-06) * x1_0 - pr) + (1.1109435433809267e-06) * x2_0) + (1.659659416191131e-16) * x1_0) + (1.659659416191131e-16) * x2_0) + ((-2.6629330349204194e-23) * h[0] + (1.1109435435468927e-06) * l[0]));
            s = t;
        }
        {
            const double pr = 0.00034230946878809743 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00034230946766911075) * x1_1 - pr) + (0.00034230946766911075) * x2_1) + (1.1189866849954655e-12) * x1_1) + (1.1189866849954655e-12) * x2_1) + ((3.945776876026825e-21) * h[1] + (0.00034230946878809743) * l[1]));
            s = t;
        }
        {
            const double pr = -2.981637029445151e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9816370101798384e-06) * x1_2 - pr) + (-2.9816370101798384e-06) * x2_2) + (-1.92653124932217e-14) * x1_2) + (-1.92653124932217e-14) * x2_2) + ((1.4750796612794228e-22) * h[2] + (-2.981637029445151e-06) * l[2]));
            s = t;
        }
        {
            const double pr = -0.00013247493644276057 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0001324749355262611) * x1_3 - pr) + (-0.0001324749355262611) * x2_3) + (-9.16499460958814e-13) * x1_3) + (-9.16499460958814e-13) * x2_3) + ((1.620362671538022e-21) * h[3] + (-0.00013247493644276057) * l[3]));
            s = t;
        }
        {
            const double pr = -2.7360242589095586e-07 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.736024242722124e-07) * x1_4 - pr) + (-2.736024242722124e-07) * x2_4) + (-1.618743489674012e-15) * x1_4) + (-1.618743489674012e-15) * x2_4) + ((-1.9358151170060972e-23) * h[4] + (-2.7360242589095586e-07) * l[4]));
            s = t;
        }
        {
            const double pr = -2.520015294790868e-05 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.520015277696075e-05) * x1_5 - pr) + (-2.520015277696075e-05) * x2_5) + (-1.7094793191684693e-13) * x1_5) + (-1.7094793191684693e-13) * x2_5) + ((4.38547392040446e-22) * h[5] + (-2.520015294790868e-05) * l[5]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 9.984352921151252e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.98435280052945e-06) * x1_0 - pr) + (9.98435280052945e-06) * x2_0) + (1.20621801392648e-13) * x1_0) + (1.20621801392648e-13) * x2_0) + ((-2.4679122771309656e-22) * h[0] + (9.984352921151252e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -2.981637029445151e-06 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9816370101798384e-06) * x1_1 - pr) + (-2.9816370101798384e-06) * x2_1) + (-1.92653124932217e-14) * x1_1) + (-1.92653124932217e-14) * x2_1) + ((1.4750796612794228e-22) * h[1] + (-2.981637029445151e-06) * l[1]));
            s = t;
        }
        {
            const double pr = 0.00018440242867186473 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00018440242638462223) * x1_2 - pr) + (0.00018440242638462223) * x2_2) + (2.2872424982646467e-12) * x1_2) + (2.2872424982646467e-12) * x2_2) + ((8.635613127140757e-21) * h[2] + (0.00018440242867186473) * l[2]));
            s = t;
        }
        {
            const double pr = 4.670063564861676e-07 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.670063518119605e-07) * x1_3 - pr) + (4.670063518119605e-07) * x2_3) + (4.674207112063586e-15) * x1_3) + (4.674207112063586e-15) * x2_3) + ((2.0009912106814995e-23) * h[3] + (4.670063564861676e-07) * l[3]));
            s = t;
        }
        {
            const double pr = 4.453591920465397e-05 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.4535919187183026e-05) * x1_4 - pr) + (4.4535919187183026e-05) * x2_4) + (1.7470942227648667e-14) * x1_4) + (1.7470942227648667e-14) * x2_4) + ((1.3164226209132941e-21) * h[4] + (4.453591920465397e-05) * l[4]));
            s = t;
        }
        {
            const double pr = -1.9465923471345707e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9465923060124624e-06) * x1_5 - pr) + (-1.9465923060124624e-06) * x2_5) + (-4.1122108312524304e-14) * x1_5) + (-4.1122108312524304e-14) * x2_5) + ((2.0317648483325881e-22) * h[5] + (-1.9465923471345707e-06) * l[5]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = -3.0824171487332555e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.082417094901757e-06) * x1_0 - pr) + (-3.082417094901757e-06) * x2_0) + (-5.3831498449379706e-14) * x1_0) + (-5.3831498449379706e-14) * x2_0) + ((6.871946309300569e-23) * h[0] + (-3.0824171487332555e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -0.00013247493644276057 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0001324749355262611) * x1_1 - pr) + (-0.0001324749355262611) * x2_1) + (-9.16499460958814e-13) * x1_1) + (-9.16499460958814e-13) * x2_1) + ((1.620362671538022e-21) * h[1] + (-0.00013247493644276057) * l[1]));
            s = t;
        }
        {
            const double pr = 4.670063564861676e-07 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.670063518119605e-07) * x1_2 - pr) + (4.670063518119605e-07) * x2_2) + (4.674207112063586e-15) * x1_2) + (4.674207112063586e-15) * x2_2) + ((2.0009912106814995e-23) * h[2] + (4.670063564861676e-07) * l[2]));
            s = t;
        }
        {
            const double pr = 0.0009946473964776313 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0009946473874151707) * x1_3 - pr) + (0.0009946473874151707) * x2_3) + (9.06246063435423e-12) * x1_3) + (9.06246063435423e-12) * x2_3) + ((-7.296300416032635e-20) * h[3] + (0.0009946473964776313) * l[3]));
            s = t;
        }
        {
            const double pr = 6.2726392610508295e-06 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.272639211601927e-06) * x1_4 - pr) + (6.272639211601927e-06) * x2_4) + (4.944890254644091e-14) * x1_4) + (4.944890254644091e-14) * x2_4) + ((-4.2585245960756294e-23) * h[4] + (6.2726392610508295e-06) * l[4]));
            s = t;
        }
        {
            const double pr = 2.2495665583750435e-05 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2495665234600892e-05) * x1_5 - pr) + (2.2495665234600892e-05) * x2_5) + (3.491495422858551e-13) * x1_5) + (3.491495422858551e-13) * x2_5) + ((-2.293505904706246e-22) * h[5] + (2.2495665583750435e-05) * l[5]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 4.0906066139014734e-05 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.090606580575695e-05) * x1_0 - pr) + (4.090606580575695e-05) * x2_0) + (3.3325778118001304e-13) * x1_0) + (3.3325778118001304e-13) * x2_0) + ((1.6071504918644934e-21) * h[0] + (4.0906066139014734e-05) * l[0]));
            s = t;
        }
        {
            const double pr = -2.7360242589095586e-07 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.736024242722124e-07) * x1_1 - pr) + (-2.736024242722124e-07) * x2_1) + (-1.618743489674012e-15) * x1_1) + (-1.618743489674012e-15) * x2_1) + ((-1.9358151170060972e-23) * h[1] + (-2.7360242589095586e-07) * l[1]));
            s = t;
        }
        {
            const double pr = 4.453591920465397e-05 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.4535919187183026e-05) * x1_2 - pr) + (4.4535919187183026e-05) * x2_2) + (1.7470942227648667e-14) * x1_2) + (1.7470942227648667e-14) * x2_2) + ((1.3164226209132941e-21) * h[2] + (4.453591920465397e-05) * l[2]));
            s = t;
        }
        {
            const double pr = 6.2726392610508295e-06 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.272639211601927e-06) * x1_3 - pr) + (6.272639211601927e-06) * x2_3) + (4.944890254644091e-14) * x1_3) + (4.944890254644091e-14) * x2_3) + ((-4.2585245960756294e-23) * h[3] + (6.2726392610508295e-06) * l[3]));
            s = t;
        }
        {
            const double pr = 0.0006256089897342003 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0006256089836824685) * x1_4 - pr) + (0.0006256089836824685) * x2_4) + (6.051731815323591e-12) * x1_4) + (6.051731815323591e-12) * x2_4) + ((3.017099531643972e-20) * h[4] + (0.0006256089897342003) * l[4]));
            s = t;
        }
        {
            const double pr = -1.085732418421124e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0857324070912e-06) * x1_5 - pr) + (-1.0857324070912e-06) * x2_5) + (-1.1329923925660072e-14) * x1_5) + (-1.1329923925660072e-14) * x2_5) + ((-1.0490099031219456e-22) * h[5] + (-1.085732418421124e-06) * l[5]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.9489135361595253e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.948913504496886e-06) * x1_0 - pr) + (2.948913504496886e-06) * x2_0) + (3.1662639175166147e-14) * x1_0) + (3.1662639175166147e-14) * x2_0) + ((4.5518694009396837e-23) * h[0] + (2.9489135361595253e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -2.520015294790868e-05 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.520015277696075e-05) * x1_1 - pr) + (-2.520015277696075e-05) * x2_1) + (-1.7094793191684693e-13) * x1_1) + (-1.7094793191684693e-13) * x2_1) + ((4.38547392040446e-22) * h[1] + (-2.520015294790868e-05) * l[1]));
            s = t;
        }
        {
            const double pr = -1.9465923471345707e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9465923060124624e-06) * x1_2 - pr) + (-1.9465923060124624e-06) * x2_2) + (-4.1122108312524304e-14) * x1_2) + (-4.1122108312524304e-14) * x2_2) + ((2.0317648483325881e-22) * h[2] + (-1.9465923471345707e-06) * l[2]));
            s = t;
        }
        {
            const double pr = 2.2495665583750435e-05 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2495665234600892e-05) * x1_3 - pr) + (2.2495665234600892e-05) * x2_3) + (3.491495422858551e-13) * x1_3) + (3.491495422858551e-13) * x2_3) + ((-2.293505904706246e-22) * h[3] + (2.2495665583750435e-05) * l[3]));
            s = t;
        }
        {
            const double pr = -1.085732418421124e-06 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0857324070912e-06) * x1_4 - pr) + (-1.0857324070912e-06) * x2_4) + (-1.1329923925660072e-14) * x1_4) + (-1.1329923925660072e-14) * x2_4) + ((-1.0490099031219456e-22) * h[4] + (-1.085732418421124e-06) * l[4]));
            s = t;
        }
        {
            const double pr = 0.0010943204023942572 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.001094320381525904) * x1_5 - pr) + (0.001094320381525904) * x2_5) + (2.0868353269379303e-11) * x1_5) + (2.0868353269379303e-11) * x2_5) + ((-5.2840792237858776e-20) * h[5] + (0.0010943204023942572) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void rexrov_analysis_dw_jt_minv_(const double eta[6], const double p[6], double pb[6], double nu[6])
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
        rexrov_analysis_dw_sincos_(eta[3 + i], sv, cv);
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
            const double pr = 0.0003813809407711281 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0003813809380517341) * x1_0 - pr) + (0.0003813809380517341) * x2_0) + (2.7193939916743404e-12) * x1_0) + (2.7193939916743404e-12) * x2_0) + ((-1.9192754976404798e-20) * h[0] + (0.0003813809407711281) * l[0]));
            s = t;
        }
        {
            const double pr = 1.1109435435468927e-06 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1109435433809267e-06) * x1_1 - pr) + (1.1109435433809267e-06) * x2_1) + (1.659659416191131e-16) * x1_1) + (1.659659416191131e-16) * x2_1) + ((-2.6629330349204194e-23) * h[1] + (1.1109435435468927e-06) * l[1]));
            s = t;
        }
        {
            const double pr = 9.984352921151252e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.98435280052945e-06) * x1_2 - pr) + (9.98435280052945e-06) * x2_2) + (1.20621801392648e-13) * x1_2) + (1.20621801392648e-13) * x2_2) + ((-2.4679122771309656e-22) * h[2] + (9.984352921151252e-06) * l[2]));
            s = t;
        }
        {
            const double pr = -3.0824171487332555e-06 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.082417094901757e-06) * x1_3 - pr) + (-3.082417094901757e-06) * x2_3) + (-5.3831498449379706e-14) * x1_3) + (-5.3831498449379706e-14) * x2_3) + ((6.871946309300569e-23) * h[3] + (-3.0824171487332555e-06) * l[3]));
            s = t;
        }
        {
            const double pr = 4.0906066139014734e-05 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.090606580575695e-05) * x1_4 - pr) + (4.090606580575695e-05) * x2_4) + (3.3325778118001304e-13) * x1_4) + (3.3325778118001304e-13) * x2_4) + ((1.6071504918644934e-21) * h[4] + (4.0906066139014734e-05) * l[4]));
            s = t;
        }
        {
            const double pr = 2.9489135361595253e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.948913504496886e-06) * x1_5 - pr) + (2.948913504496886e-06) * x2_5) + (3.1662639175166147e-14) * x1_5) + (3.1662639175166147e-14) * x2_5) + ((4.5518694009396837e-23) * h[5] + (2.9489135361595253e-06) * l[5]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 1.1109435435468927e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1109435433809267e-06) * x1_0 - pr) + (1.1109435433809267e-06) * x2_0) + (1.659659416191131e-16) * x1_0) + (1.659659416191131e-16) * x2_0) + ((-2.6629330349204194e-23) * h[0] + (1.1109435435468927e-06) * l[0]));
            s = t;
        }
        {
            const double pr = 0.00034230946878809743 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00034230946766911075) * x1_1 - pr) + (0.00034230946766911075) * x2_1) + (1.1189866849954655e-12) * x1_1) + (1.1189866849954655e-12) * x2_1) + ((3.945776876026825e-21) * h[1] + (0.00034230946878809743) * l[1]));
            s = t;
        }
        {
            const double pr = -2.981637029445151e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9816370101798384e-06) * x1_2 - pr) + (-2.9816370101798384e-06) * x2_2) + (-1.92653124932217e-14) * x1_2) + (-1.92653124932217e-14) * x2_2) + ((1.4750796612794228e-22) * h[2] + (-2.981637029445151e-06) * l[2]));
            s = t;
        }
        {
            const double pr = -0.00013247493644276057 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0001324749355262611) * x1_3 - pr) + (-0.0001324749355262611) * x2_3) + (-9.16499460958814e-13) * x1_3) + (-9.16499460958814e-13) * x2_3) + ((1.620362671538022e-21) * h[3] + (-0.00013247493644276057) * l[3]));
            s = t;
        }
        {
            const double pr = -2.7360242589095586e-07 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.736024242722124e-07) * x1_4 - pr) + (-2.736024242722124e-07) * x2_4) + (-1.618743489674012e-15) * x1_4) + (-1.618743489674012e-15) * x2_4) + ((-1.9358151170060972e-23) * h[4] + (-2.7360242589095586e-07) * l[4]));
            s = t;
        }
        {
            const double pr = -2.520015294790868e-05 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.520015277696075e-05) * x1_5 - pr) + (-2.520015277696075e-05) * x2_5) + (-1.7094793191684693e-13) * x1_5) + (-1.7094793191684693e-13) * x2_5) + ((4.38547392040446e-22) * h[5] + (-2.520015294790868e-05) * l[5]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 9.984352921151252e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.98435280052945e-06) * x1_0 - pr) + (9.98435280052945e-06) * x2_0) + (1.20621801392648e-13) * x1_0) + (1.20621801392648e-13) * x2_0) + ((-2.4679122771309656e-22) * h[0] + (9.984352921151252e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -2.981637029445151e-06 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9816370101798384e-06) * x1_1 - pr) + (-2.9816370101798384e-06) * x2_1) + (-1.92653124932217e-14) * x1_1) + (-1.92653124932217e-14) * x2_1) + ((1.4750796612794228e-22) * h[1] + (-2.981637029445151e-06) * l[1]));
            s = t;
        }
        {
            const double pr = 0.00018440242867186473 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00018440242638462223) * x1_2 - pr) + (0.00018440242638462223) * x2_2) + (2.2872424982646467e-12) * x1_2) + (2.2872424982646467e-12) * x2_2) + ((8.635613127140757e-21) * h[2] + (0.00018440242867186473) * l[2]));
            s = t;
        }
        {
            const double pr = 4.670063564861676e-07 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.670063518119605e-07) * x1_3 - pr) + (4.670063518119605e-07) * x2_3) + (4.674207112063586e-15) * x1_3) + (4.674207112063586e-15) * x2_3) + ((2.0009912106814995e-23) * h[3] + (4.670063564861676e-07) * l[3]));
            s = t;
        }
        {
            const double pr = 4.453591920465397e-05 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.4535919187183026e-05) * x1_4 - pr) + (4.4535919187183026e-05) * x2_4) + (1.7470942227648667e-14) * x1_4) + (1.7470942227648667e-14) * x2_4) + ((1.3164226209132941e-21) * h[4] + (4.453591920465397e-05) * l[4]));
            s = t;
        }
        {
            const double pr = -1.9465923471345707e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9465923060124624e-06) * x1_5 - pr) + (-1.9465923060124624e-06) * x2_5) + (-4.1122108312524304e-14) * x1_5) + (-4.1122108312524304e-14) * x2_5) + ((2.0317648483325881e-22) * h[5] + (-1.9465923471345707e-06) * l[5]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = -3.0824171487332555e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.082417094901757e-06) * x1_0 - pr) + (-3.082417094901757e-06) * x2_0) + (-5.3831498449379706e-14) * x1_0) + (-5.3831498449379706e-14) * x2_0) + ((6.871946309300569e-23) * h[0] + (-3.0824171487332555e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -0.00013247493644276057 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0001324749355262611) * x1_1 - pr) + (-0.0001324749355262611) * x2_1) + (-9.16499460958814e-13) * x1_1) + (-9.16499460958814e-13) * x2_1) + ((1.620362671538022e-21) * h[1] + (-0.00013247493644276057) * l[1]));
            s = t;
        }
        {
            const double pr = 4.670063564861676e-07 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.670063518119605e-07) * x1_2 - pr) + (4.670063518119605e-07) * x2_2) + (4.674207112063586e-15) * x1_2) + (4.674207112063586e-15) * x2_2) + ((2.0009912106814995e-23) * h[2] + (4.670063564861676e-07) * l[2]));
            s = t;
        }
        {
            const double pr = 0.0009946473964776313 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0009946473874151707) * x1_3 - pr) + (0.0009946473874151707) * x2_3) + (9.06246063435423e-12) * x1_3) + (9.06246063435423e-12) * x2_3) + ((-7.296300416032635e-20) * h[3] + (0.0009946473964776313) * l[3]));
            s = t;
        }
        {
            const double pr = 6.2726392610508295e-06 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.272639211601927e-06) * x1_4 - pr) + (6.272639211601927e-06) * x2_4) + (4.944890254644091e-14) * x1_4) + (4.944890254644091e-14) * x2_4) + ((-4.2585245960756294e-23) * h[4] + (6.2726392610508295e-06) * l[4]));
            s = t;
        }
        {
            const double pr = 2.2495665583750435e-05 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2495665234600892e-05) * x1_5 - pr) + (2.2495665234600892e-05) * x2_5) + (3.491495422858551e-13) * x1_5) + (3.491495422858551e-13) * x2_5) + ((-2.293505904706246e-22) * h[5] + (2.2495665583750435e-05) * l[5]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 4.0906066139014734e-05 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.090606580575695e-05) * x1_0 - pr) + (4.090606580575695e-05) * x2_0) + (3.3325778118001304e-13) * x1_0) + (3.3325778118001304e-13) * x2_0) + ((1.6071504918644934e-21) * h[0] + (4.0906066139014734e-05) * l[0]));
            s = t;
        }
        {
            const double pr = -2.7360242589095586e-07 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.736024242722124e-07) * x1_1 - pr) + (-2.736024242722124e-07) * x2_1) + (-1.618743489674012e-15) * x1_1) + (-1.618743489674012e-15) * x2_1) + ((-1.9358151170060972e-23) * h[1] + (-2.7360242589095586e-07) * l[1]));
            s = t;
        }
        {
            const double pr = 4.453591920465397e-05 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.4535919187183026e-05) * x1_2 - pr) + (4.4535919187183026e-05) * x2_2) + (1.7470942227648667e-14) * x1_2) + (1.7470942227648667e-14) * x2_2) + ((1.3164226209132941e-21) * h[2] + (4.453591920465397e-05) * l[2]));
            s = t;
        }
        {
            const double pr = 6.2726392610508295e-06 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.272639211601927e-06) * x1_3 - pr) + (6.272639211601927e-06) * x2_3) + (4.944890254644091e-14) * x1_3) + (4.944890254644091e-14) * x2_3) + ((-4.2585245960756294e-23) * h[3] + (6.2726392610508295e-06) * l[3]));
            s = t;
        }
        {
            const double pr = 0.0006256089897342003 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0006256089836824685) * x1_4 - pr) + (0.0006256089836824685) * x2_4) + (6.051731815323591e-12) * x1_4) + (6.051731815323591e-12) * x2_4) + ((3.017099531643972e-20) * h[4] + (0.0006256089897342003) * l[4]));
            s = t;
        }
        {
            const double pr = -1.085732418421124e-06 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0857324070912e-06) * x1_5 - pr) + (-1.0857324070912e-06) * x2_5) + (-1.1329923925660072e-14) * x1_5) + (-1.1329923925660072e-14) * x2_5) + ((-1.0490099031219456e-22) * h[5] + (-1.085732418421124e-06) * l[5]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 2.9489135361595253e-06 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.948913504496886e-06) * x1_0 - pr) + (2.948913504496886e-06) * x2_0) + (3.1662639175166147e-14) * x1_0) + (3.1662639175166147e-14) * x2_0) + ((4.5518694009396837e-23) * h[0] + (2.9489135361595253e-06) * l[0]));
            s = t;
        }
        {
            const double pr = -2.520015294790868e-05 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.520015277696075e-05) * x1_1 - pr) + (-2.520015277696075e-05) * x2_1) + (-1.7094793191684693e-13) * x1_1) + (-1.7094793191684693e-13) * x2_1) + ((4.38547392040446e-22) * h[1] + (-2.520015294790868e-05) * l[1]));
            s = t;
        }
        {
            const double pr = -1.9465923471345707e-06 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9465923060124624e-06) * x1_2 - pr) + (-1.9465923060124624e-06) * x2_2) + (-4.1122108312524304e-14) * x1_2) + (-4.1122108312524304e-14) * x2_2) + ((2.0317648483325881e-22) * h[2] + (-1.9465923471345707e-06) * l[2]));
            s = t;
        }
        {
            const double pr = 2.2495665583750435e-05 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2495665234600892e-05) * x1_3 - pr) + (2.2495665234600892e-05) * x2_3) + (3.491495422858551e-13) * x1_3) + (3.491495422858551e-13) * x2_3) + ((-2.293505904706246e-22) * h[3] + (2.2495665583750435e-05) * l[3]));
            s = t;
        }
        {
            const double pr = -1.085732418421124e-06 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0857324070912e-06) * x1_4 - pr) + (-1.0857324070912e-06) * x2_4) + (-1.1329923925660072e-14) * x1_4) + (-1.1329923925660072e-14) * x2_4) + ((-1.0490099031219456e-22) * h[4] + (-1.085732418421124e-06) * l[4]));
            s = t;
        }
        {
            const double pr = 0.0010943204023942572 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.001094320381525904) * x1_5 - pr) + (0.001094320381525904) * x2_5) + (2.0868353269379303e-11) * x1_5) + (2.0868353269379303e-11) * x2_5) + ((-5.2840792237858776e-20) * h[5] + (0.0010943204023942572) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

int rexrov_J_inv(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t4;
        rexrov_analysis_sincos_(phi, &t5, &t4);
        const double psi = eta[5];
        double t1;
        double t0;
        rexrov_analysis_sincos_(psi, &t1, &t0);
        const double theta = eta[4];
        double t2;
        double cth;
        rexrov_analysis_sincos_(theta, &t2, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_potential(const double eta[6], double out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        rexrov_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        rexrov_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        const double z = eta[2];
        res[0] = 263.51*z - 5561.478*cos_phi*cos_theta;
        if (!rexrov_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 1u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_M_eta(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t4;
        rexrov_analysis_sincos_(phi, &t1, &t4);
        const double psi = eta[5];
        double t2;
        double t0;
        rexrov_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t6;
        double cth;
        rexrov_analysis_sincos_(theta, &t6, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const double t3 = t1*t2;
        const double t5 = t0*t1;
        const double t7 = 6.8773*t6;
        const double t8 = t0*t4;
        const double t9 = 103.32*t6;
        const double t10 = -103.32*t3 - t5*t7 - t8*t9 + 6.8773*t2*t4 + 2642.66*cth*t0;
        const double t11 = cth*t0;
        const double t12 = t6*t8;
        const double t13 = t12 + t3;
        const double t14 = t2*t4;
        const double t15 = 51.29*t14;
        const double t16 = t5*t6;
        const double t17 = -t15 - 103.32*t11 + 51.29*t16 + 5522.77*t12 + 5522.77*t3;
        const double t18 = t16 - t14;
        const double t19 = 51.29*t3;
        const double t20 = t19 - 3084.87*t14 - 6.8773*t11 + 51.29*t12 + 3084.87*t16;
        const double t21 = cth*t2;
        const double t22 = t3*t6;
        const double t23 = t22 + t8;
        const double t24 = -t5 + t2*t4*t6;
        const double t25 = cth*t4;
        const double t26 = cth*t1;
        const double t27 = 409.44*t6;
        const double t28 = 6.1112*t6;
        const double t29 = -409.44*t14 + 6.1112*t3 + 8.5426*t11 + t27*t5 + t28*t8;
        const double t30 = -386.42*t12 - 386.42*t3 - 165.54*t11 - 5.8488*t16 + 5.8488*t2*t4;
        const double t31 = -7.8033*t11 - 62.726*t14 + 10.7745*t12 + 10.7745*t3 + 62.726*t16;
        const double t32 = -6.8773*t8 - t14*t9 - t3*t7 + 103.32*t0*t1 + 2642.66*cth*t2;
        const double t33 = t14*t6;
        const double t34 = -5522.77*t5 - 103.32*t21 + 51.29*t8 + 5522.77*t33 + t19*t6;
        const double t35 = -6.8773*t21 - 51.29*t5 + 3084.87*t22 + 3084.87*t8 + t15*t6;
        const double t36 = -6.1112*t5 + 409.44*t8 + 8.5426*t21 + t14*t28 + t27*t3;
        const double t37 = -386.42*t33 - 165.54*t21 - 5.8488*t22 - 5.8488*t8 + 386.42*t0*t1;
        const double t38 = -7.8033*t21 - 10.7745*t5 + 10.7745*t33 + 62.726*t22 + 62.726*t8;
        const double t39 = -2642.66*t6 - 6.8773*t26 - 103.32*t25;
        const double t40 = t9 + 51.29*t26 + 5522.77*t25;
        const double t41 = t7 + 51.29*t25 + 3084.87*t26;
        const double t42 = 8.5426*t6;
        const double t43 = -t42 + 6.1112*t25 + 409.44*t26;
        const double t44 = 5.8488*t26;
        const double t45 = 386.42*t4;
        const double t46 = -t44 + 165.54*t6 - cth*t45;
        const double t47 = 62.726*t1;
        const double t48 = 10.7745*t25 + 7.8033*t6 + cth*t47;
        const double t49 = -11.467*t4 + 12.391*t1;
        const double t50 = -1060.29*t6 - 12.391*t25 - 11.467*t26;
        const double t51 = -165.54*t4 + 7.8033*t1;
        const double t52 = -t45 - 10.7745*t1;
        const double t53 = -t47 - 5.8488*t4;
        const double t54 = -915.55*t1 + 1.4838*t4;
        const double t55 = 1.4838*t1;
        const double t56 = -t55 + 1636.89*t4;
        const double t57 = -t42 - 7.8033*t25 - 165.54*t26;
        const double t58 = -t28 - 386.42*t26 + 10.7745*cth*t4;
        const double t59 = -t27 - t44 + 62.726*cth*t4;
        const double t60 = 12.391*t6 + 915.55*t25 + cth*t55;
        const double t61 = 11.467*t6 + 1636.89*t26 + 1.4838*cth*t4;
        double res[36];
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
        res[21] = 1060.29;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u) || !rexrov_analysis_finite_(eta_dot, 3u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t6;
        rexrov_analysis_sincos_(phi, &t5, &t6);
        const double psi = eta[5];
        double t3;
        double t1;
        rexrov_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        rexrov_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const double t16 = 206.64*q;
        const double t17 = 13.7546*r;
        const double t18 = t16 - t17;
        const double t19 = -51.29*q - 103.32*p + 442.21*r;
        const double t20 = -t11;
        const double t21 = -2880.11*q + 51.29*r + 6.8773*p;
        const double t22 = -t12;
        const double t23 = t19*t20 + t21*t22 - t18*t2;
        const double t24 = 102.58*p;
        const double t25 = -t16 - t24;
        const double t26 = -6.8773*q + 103.32*r + 2437.9*p;
        const double t27 = t20*t26 + t22*t25 - t2*t21;
        const double t28 = t17 + t24;
        const double t29 = t20*t28 + t22*t26 - t19*t2;
        const double t30 = cth*t5;
        const double t31 = cth*t6;
        const double t32 = 6.1112*q;
        const double t33 = t32 - 409.44*r;
        const double t34 = -t33;
        const double t35 = 8.5426*r;
        const double t36 = -t35 + 6.1112*p;
        const double t37 = -8.5426*q + 409.44*p;
        const double t38 = -t37;
        const double t39 = t20*t36 + t22*t38 - t2*t34;
        const double t40 = 5.8488*r;
        const double t41 = t5*t5;
        const double t42 = 7.8033*q;
        const double t43 = 1.0/cth;
        const double t44 = t0*t43;
        const double t45 = t44*t5;
        const double t46 = t42*t45;
        const double t47 = 7.8033*r;
        const double t48 = t44*t6;
        const double t49 = t5*t5*t5;
        const double t50 = t6*t6;
        const double t51 = 165.54*q;
        const double t52 = t41*t48;
        const double t53 = -t40 - t46 - 7.8033*p + 386.42*q - t35*t41 - t46*t50 - t47*t48 - t51*t52 + 8.5426*q*t5*t6 + 165.54*r*t0*t43*t49 + 7.8033*r*t0*t41*t43*t6;
        const double t54 = 323.694*p;
        const double t55 = 165.54*r;
        const double t56 = 409.44*r;
        const double t57 = t5*t6;
        const double t58 = q*t57;
        const double t59 = q*t45;
        const double t60 = 62.726*r;
        const double t61 = t48*t60;
        const double t62 = t44*t49;
        const double t63 = q*t50;
        const double t64 = t45*t63;
        const double t65 = q*t52;
        const double t66 = t55 + t61 - t54 - 5.8488*t65 + 409.44*t58 + 62.726*t59 + 62.726*t64 + t40*t62 - t41*t56 - t41*t61;
        const double t67 = 16.6233*p;
        const double t68 = r*t41;
        const double t69 = 10.7745*q;
        const double t70 = t45*t69;
        const double t71 = r*t48;
        const double t72 = 386.42*r;
        const double t73 = 386.42*q;
        const double t74 = t48*t68;
        const double t75 = t67 + t70 - t51 - 10.7745*t74 - 6.1112*t68 + 10.7745*t71 + t32*t57 + t50*t70 + t62*t72 - t52*t73;
        const double t76 = t20*t66 + t22*t75 - t2*t53;
        const double t77 = t45*t51;
        const double t78 = t48*t55;
        const double t79 = t6*t6*t6;
        const double t80 = t44*t79;
        const double t81 = t45*t50;
        const double t82 = t60 + t77 + t78 - t69 + 165.54*p + t41*t78 + t47*t81 - t35*t57 - t42*t80 - t50*t77 + 8.5426*q*t50;
        const double t83 = t40*t48;
        const double t84 = t47 + t67 + t83 - 5.8488*t64 + 5.8488*t59 + 409.44*t63 + t41*t83 - t56*t57 - t60*t81 + 62.726*q*t80;
        const double t85 = t45*t73;
        const double t86 = r*t81;
        const double t87 = t54 + t85 - t42 - 10.7745*t86 + 386.42*t74 + t32*t50 + t48*t72 + t69*t80 - t50*t85 - 6.1112*r*t57;
        const double t88 = t20*t84 + t22*t87 - t2*t82;
        const double t89 = -t9;
        const double t90 = t13*t21 + t19*t89 - t18*t4;
        const double t91 = t13*t25 + t26*t89 - t21*t4;
        const double t92 = t13*t26 + t28*t89 - t19*t4;
        const double t93 = t13*t38 + t36*t89 - t34*t4;
        const double t94 = t13*t75 + t66*t89 - t4*t53;
        const double t95 = t13*t87 + t84*t89 - t4*t82;
        const double t96 = t0*t18 - t19*t30 - t21*t31;
        const double t97 = t0*t21 - t25*t31 - t26*t30;
        const double t98 = t0*t19 - t26*t31 - t28*t30;
        const double t99 = -t0*t34;
        const double t100 = -t99 - t30*t36 - t31*t38;
        const double t101 = t30*t66;
        const double t102 = t6*t75;
        const double t103 = -t101 + t0*t53 - cth*t102;
        const double t104 = t31*t87;
        const double t105 = -t104 + t0*t82 - cth*t5*t84;
        const double t106 = -t36;
        const double t107 = 11.467*p + 11.467*t59 + 11.467*t71 + 11.467*t74 + 12.391*t86 + 1060.29*t63 - 1060.29*r*t5*t6 - 12.391*q*t0*t43*t79 - 11.467*q*t0*t43*t5*t50;
        const double t108 = -t107;
        const double t109 = r*t62;
        const double t110 = -1060.29*t58 - 11.467*t109 + 11.467*t65 + 12.391*p + 12.391*t59 + 12.391*t64 + 12.391*t71 + 1060.29*t68 - 12.391*t48*t68;
        const double t111 = t5*t82 - t53*t6;
        const double t112 = -t102 + t5*t87;
        const double t113 = t5*t84 - t6*t66;
        const double t114 = -t110;
        const double t115 = t107*t5 - t114*t6;
        const double t116 = 2.9676*t74;
        const double t117 = 2.9676*p + 2.9676*t59 + 2.9676*t71;
        const double t118 = -t116 - t117 - 1831.1*t86 - 24.782*t63 + 24.782*r*t5*t6 + 1831.1*q*t0*t43*t79 + 2.9676*q*t0*t43*t5*t50;
        const double t119 = -2552.44*t74 - 721.34*p - 721.34*t59 - 721.34*t71 - 12.391*t58 - 11.467*t63 - 1.4838*t109 - 1.4838*t86 + 12.391*r*t41 + 11.467*r*t5*t6 + 1.4838*q*t0*t43*t79 + 1.4838*q*t0*t41*t43*t6 + 2552.44*q*t0*t43*t5*t50;
        const double t120 = t119*t6;
        const double t121 = -t120 + t118*t5;
        const double t122 = t117 - t116 - 3273.78*t109 - 22.934*t58 + 2.9676*t64 + 22.934*t68 + 3273.78*t65;
        const double t123 = t119*t5 - t122*t6;
        const double t124 = -t99 - t30*t53 - t31*t82;
        const double t125 = -t104 + t0*t38 - t30*t75;
        const double t126 = -t101 + t0*t36 - t31*t84;
        const double t127 = -t107*t31 - t114*t30;
        const double t128 = t0*t107 - t118*t31 - cth*t119*t5;
        const double t129 = t0*t114 - cth*t120 - t122*t30;
        double res[36];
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
        res[21] = 0.0;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_C_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        rexrov_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        rexrov_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        rexrov_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const double t16 = 103.32*q;
        const double t17 = 6.8773*r;
        const double t18 = t17 - t16;
        const double t19 = -51.29*r + 5522.77*q;
        const double t20 = -3084.87*r + 51.29*q;
        const double t21 = t12*t20 + t13*t19 + t18*t2;
        const double t22 = -2642.66*q - 6.8773*p;
        const double t23 = 51.29*p;
        const double t24 = t16 + t23;
        const double t25 = 6.8773*q + 3084.87*p;
        const double t26 = t12*t25 + t13*t24 + t2*t22;
        const double t27 = 103.32*p + 2642.66*r;
        const double t28 = -5522.77*p - 103.32*r;
        const double t29 = -t17 - t23;
        const double t30 = t12*t29 + t13*t28 + t2*t27;
        const double t31 = cth*t7;
        const double t32 = cth*t5;
        const double t33 = 409.44*p;
        const double t34 = 5.8488*q;
        const double t35 = 62.726*r;
        const double t36 = -6.8773*u + 51.29*w + 3084.87*v;
        const double t37 = t35 + t36;
        const double t38 = t37 - t34;
        const double t39 = t33 + t38;
        const double t40 = 6.1112*p;
        const double t41 = 10.7745*r;
        const double t42 = 386.42*q;
        const double t43 = -103.32*u + 51.29*v + 5522.77*w;
        const double t44 = t43 - t42;
        const double t45 = t41 + t44;
        const double t46 = -t40 - t45;
        const double t47 = t12*t46 + t13*t39;
        const double t48 = 386.42*p;
        const double t49 = t7*t7;
        const double t50 = 6.1112*q;
        const double t51 = 1.0/cth;
        const double t52 = t0*t51;
        const double t53 = t5*t52;
        const double t54 = t52*t7;
        const double t55 = 386.42*r;
        const double t56 = t7*t7*t7;
        const double t57 = t52*t56;
        const double t58 = q*t57;
        const double t59 = t5*t5;
        const double t60 = r*t59;
        const double t61 = t54*t60;
        const double t62 = -t48 - 10.7745*t58 - 386.42*t61 - t42*t53 - t49*t50 - t54*t55 + 6.1112*r*t5*t7 + 386.42*q*t0*t49*t5*t51 + 10.7745*r*t0*t49*t5*t51;
        const double t63 = q*t49;
        const double t64 = 165.54*q;
        const double t65 = 165.54*r;
        const double t66 = t54*t65;
        const double t67 = 7.8033*r;
        const double t68 = t49*t53;
        const double t69 = -t38 - t66 - 8.5426*t63 - 574.98*p - t53*t64 - t59*t66 - t67*t68 + 8.5426*r*t5*t7 + 7.8033*q*t0*t51*t56 + 165.54*q*t0*t49*t5*t51;
        const double t70 = 5.8488*r;
        const double t71 = 2642.66*u;
        const double t72 = 103.32*w;
        const double t73 = 6.8773*v;
        const double t74 = t72 + t73 - t71;
        const double t75 = t64 + t74;
        const double t76 = t67 - 2.6938*p;
        const double t77 = -t75 - t76 - 62.726*t58 - 409.44*t63 - 5.8488*t61 - t34*t53 - t54*t70 + 409.44*r*t5*t7 + 5.8488*q*t0*t49*t5*t51 + 62.726*r*t0*t49*t5*t51;
        const double t78 = t12*t77 + t13*t62 + t2*t69;
        const double t79 = 62.726*p;
        const double t80 = t5*t7;
        const double t81 = q*t80;
        const double t82 = q*t53;
        const double t83 = t5*t5*t5;
        const double t84 = t52*t83;
        const double t85 = t53*t63;
        const double t86 = -t79 - 62.726*t82 - 62.726*t85 - 409.44*t81 - t35*t54 - t70*t84 + 409.44*r*t59 + 5.8488*q*t0*t51*t59*t7 + 62.726*r*t0*t51*t59*t7;
        const double t87 = 7.8033*q;
        const double t88 = t53*t87;
        const double t89 = t54*t67;
        const double t90 = t54*t59;
        const double t91 = t45 + t88 + t89 - 8.5426*t81 + 13.9145*p + 8.5426*t60 + t49*t88 + t64*t90 - t59*t89 - t65*t84;
        const double t92 = 19.3171*p;
        const double t93 = t64 + t67 + t72 + t73 - t71 - t92 - 10.7745*t82 - 10.7745*t85 - t41*t54 - t50*t80 - t55*t84 + 6.1112*r*t59 + 386.42*q*t0*t51*t59*t7 + 10.7745*r*t0*t51*t59*t7;
        const double t94 = t12*t86 + t13*t93 + t2*t91;
        const double t95 = t10*t20 + t14*t19 + t18*t4;
        const double t96 = t10*t25 + t14*t24 + t22*t4;
        const double t97 = t10*t29 + t14*t28 + t27*t4;
        const double t98 = t10*t46 + t14*t39;
        const double t99 = t10*t77 + t14*t62 + t4*t69;
        const double t100 = t10*t86 + t14*t93 + t4*t91;
        const double t101 = t19*t31 + t20*t32 - t0*t18;
        const double t102 = t24*t31 + t25*t32 - t0*t22;
        const double t103 = t28*t31 + t29*t32 - t0*t27;
        const double t104 = t31*t39 + t32*t46;
        const double t105 = t31*t62 + t32*t77 - t0*t69;
        const double t106 = t31*t93 + t32*t86 - t0*t91;
        const double t107 = t50 - 409.44*r;
        const double t108 = -t37 - 2.6938*q;
        const double t109 = t44 + 19.3171*r;
        const double t110 = -t0*t107;
        const double t111 = 1636.89*q;
        const double t112 = 1.4838*r;
        const double t113 = 165.54*u;
        const double t114 = 5.8488*v;
        const double t115 = 386.42*w;
        const double t116 = 11.467*q;
        const double t117 = 11.467*r;
        const double t118 = 12.391*r;
        const double t119 = 11.467*t60;
        const double t120 = t113 + t114 + t115 - t111 - t112 - 1060.29*t63 - t116*t53 - t117*t54 - t118*t68 - t119*t54 + 1060.29*r*t5*t7 + 12.391*q*t0*t51*t56 + 11.467*q*t0*t49*t5*t51;
        const double t121 = t118*t59;
        const double t122 = 12.391*t63;
        const double t123 = 1.4838*q;
        const double t124 = 915.55*r;
        const double t125 = t123 + t124 - 7.8033*u + 10.7745*w + 62.726*v;
        const double t126 = t125 - 1060.29*t81 + 12.391*t82 + 1060.29*t60 + t116*t90 + t118*t54 + t122*t53 - t117*t84 - t121*t54;
        const double t127 = -t40 - t43 - 4.9257*r;
        const double t128 = t33 + t36 + 4.9257*q;
        const double t129 = t127*t7 - t128*t5;
        const double t130 = t79 + t87;
        const double t131 = -t74 - t76;
        const double t132 = t131*t7 - t130*t5;
        const double t133 = t48 - t65;
        const double t134 = t75 - t92;
        const double t135 = t133*t7 - t134*t5;
        const double t136 = t111 + t112 - t113 - t114 - t115 - 11.467*p;
        const double t137 = -t125 + 12.391*p;
        const double t138 = t137*t7 - t136*t5;
        const double t139 = t123*t53;
        const double t140 = t139*t49;
        const double t141 = t112*t54;
        const double t142 = t139 + t141 + 1.4838*p;
        const double t143 = -t119 - t140 - t142 - t111*t90 + 11.467*q*t5*t7 + 1636.89*r*t0*t51*t83 + 1.4838*r*t0*t51*t59*t7;
        const double t144 = -t116 - t118 + 6.1112*w + 409.44*v + 8.5426*u;
        const double t145 = -t121 - t144 - 1975.84*p - 915.55*t82 - 915.55*t85 - t123*t90 - t124*t54 + 12.391*q*t5*t7 + 1.4838*r*t0*t51*t83 + 915.55*r*t0*t51*t59*t7;
        const double t146 = t143*t7 - t145*t5;
        const double t147 = t122 + t142 - t140 - 915.55*t58 + t124*t68 + t141*t59 - t118*t80;
        const double t148 = t111*t53;
        const double t149 = t144 + t148 + 2697.18*p + 1636.89*t61 + t112*t68 + t116*t49 - t123*t57 - t148*t49 - 11.467*r*t80 + 1636.89*r*t54;
        const double t150 = t149*t7 - t147*t5;
        const double t151 = t110 + t127*t32 + t128*t31;
        const double t152 = t130*t31 + t131*t32 - t0*t108;
        const double t153 = t133*t32 + t134*t31 - t0*t109;
        const double t154 = t136*t31 + t137*t32;
        const double t155 = t143*t32 + t145*t31 - t0*t126;
        const double t156 = t147*t31 + t149*t32 - t0*t120;
        double res[36];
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
        res[21] = 0.0;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_D_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        rexrov_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        rexrov_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        rexrov_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const double t16 = 748.22*fabs(u) + 74.82;
        const double t17 = cth*cth;
        const double t18 = t16*t17;
        const double t19 = 1821.01*fabs(w) + 728.4;
        const double t20 = 992.53*fabs(v) + 69.48;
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
        const double t34 = 672.0*fabs(p) + 268.8;
        const double t35 = -t0*t34;
        const double t36 = 774.44*fabs(q) + 309.77;
        const double t37 = 523.27*fabs(r) + 105.0;
        const double t38 = t26*t7;
        const double t39 = t36*t38 - t37*t38;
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
        res[21] = t34;
        res[22] = 0.0;
        res[23] = t35;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t30*t37 + t32*t36;
        res[29] = t39;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t35;
        res[34] = t39;
        res[35] = t29*t34 + t31*t36 + t33*t37;
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_g_eta(const double eta[6], double out[6])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_zero_(out, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t4;
        double t7;
        rexrov_analysis_sincos_(phi, &t4, &t7);
        const double psi = eta[5];
        double t5;
        double t0;
        rexrov_analysis_sincos_(psi, &t5, &t0);
        const double theta = eta[4];
        double t1;
        double cth;
        rexrov_analysis_sincos_(theta, &t1, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 6u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const double t2 = 263.51*cth;
        const double t3 = t1*t2;
        const double t6 = t4*t5;
        const double t8 = t0*t7;
        const double t9 = t2*t7;
        const double t10 = t0*t4;
        const double t11 = cth*t4;
        const double t12 = 263.51*t11;
        const double t13 = 263.51*cth*cth;
        double res[6];
        res[0] = t12*(t1*t10 - t5*t7) + t9*(t6 + t1*t8) - t0*t3;
        res[1] = t12*(t8 + t1*t6) + t9*(-t10 + t1*t5*t7) - t3*t5;
        res[2] = 263.51*t1*t1 + t13*t4*t4 + t13*t7*t7;
        res[3] = 5561.478*t11;
        res[4] = 5561.478*t1*t7;
        res[5] = 0.0;
        if (!rexrov_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 6u);
            return rexrov_analysis_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 6u);
    }
    return REXROV_OK;
}

int rexrov_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        rexrov_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        rexrov_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        rexrov_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const double t16 = -7.8033*q - 103.32*v + 165.54*r + 6.8773*w;
        const double t17 = 0.5*t2;
        const double t18 = -323.694*q - 103.32*u + 102.58*v + 6.1112*p + 2437.9*w + 16.6233*r;
        const double t19 = -0.5*t12;
        const double t20 = -409.44*p - 102.58*w + 2437.9*v + 6.8773*u + 323.694*r + 16.6233*q;
        const double t21 = -0.5*t13;
        const double t22 = t18*t19 + t20*t21 - t16*t17;
        const double t23 = 8.5426*p;
        const double t24 = 13.7546*t5;
        const double t25 = -442.21*t5 - 51.29*t7;
        const double t26 = -6.8773*t7 - 103.32*t5;
        const double t27 = 5.8488*t0;
        const double t28 = 1.0/cth;
        const double t29 = t28*t5*t5;
        const double t30 = 62.726*t5;
        const double t31 = t28*t7;
        const double t32 = t0*t31;
        const double t33 = 243.9*t5 + t30*t32 - t27*t29;
        const double t34 = 7.8033*t5;
        const double t35 = t7*t7;
        const double t36 = t31*t5;
        const double t37 = -t34 + 409.44*t7 - t27*t36 + 62.726*t0*t28*t35;
        const double t38 = q*t33 + r*t37 + t23*t5 + t25*u + t26*w - t24*v;
        const double t39 = 206.64*t7;
        const double t40 = 51.29*t5;
        const double t41 = -t40 - 2880.11*t7;
        const double t42 = 386.42*t7;
        const double t43 = t0*t28*t5;
        const double t44 = -1.6921*t7 - t42*t43 + 10.7745*t0*t28*t35;
        const double t45 = 6.1112*t5;
        const double t46 = 165.54*t7;
        const double t47 = 386.42*t0;
        const double t48 = 10.7745*t0;
        const double t49 = t45 - t46 + t36*t48 - t29*t47;
        const double t50 = q*t49 + r*t44 + t23*t7 + t26*v + t41*u - t39*w;
        const double t51 = -409.44*t5 - 6.1112*t7;
        const double t52 = t0*t29;
        const double t53 = t42 - 165.54*t52 + 14.3914*t5 - t32*t34;
        const double t54 = t0*t28*t35;
        const double t55 = -t30 - 7.8033*t54 - 2.2319*t7 - t43*t46;
        const double t56 = p*t51 + q*t53 + r*t55 + t25*v + t41*w + u*(t24 + t39);
        const double t57 = t19*t38 + t21*t50 - t17*t56;
        const double t58 = -cth*t45 + 409.44*cth*t7;
        const double t59 = cth*t5;
        const double t60 = cth*t7;
        const double t61 = -5.8488*t60 + 386.42*t59;
        const double t62 = -10.7745*t59 + 62.726*cth*t7;
        const double t63 = 206.64*t59;
        const double t64 = 13.7546*t60;
        const double t65 = 103.32*t0 + 442.21*t60 - cth*t40;
        const double t66 = -2880.11*t59 - 6.8773*t0 + 51.29*cth*t7;
        const double t67 = p*t58 + q*t61 + r*t62 + t65*v + t66*w + u*(t63 - t64);
        const double t68 = -8.5426*t60 - 6.1112*t0;
        const double t69 = t47 + cth*t46;
        const double t70 = -t48 + 7.8033*t60;
        const double t71 = -102.58*t0;
        const double t72 = -6.8773*t59 - 2437.9*t0 + 103.32*cth*t7;
        const double t73 = p*t68 + q*t69 + r*t70 + t65*u + t72*w + v*(t64 + t71);
        const double t74 = 409.44*t0 + 8.5426*t59;
        const double t75 = -t27 - 165.54*t59;
        const double t76 = 62.726*t0 - cth*t34;
        const double t77 = p*t74 + q*t75 + r*t76 + t66*u + t72*v + w*(-t63 - t71);
        const double t78 = t19*t73 + t21*t77 - t17*t67;
        const double t79 = 0.5*t4;
        const double t80 = 0.5*t14;
        const double t81 = -0.5*t10;
        const double t82 = t18*t81 + t20*t80 - t16*t79;
        const double t83 = t38*t81 + t50*t80 - t56*t79;
        const double t84 = t73*t81 + t77*t80 - t67*t79;
        const double t85 = 0.5*t60;
        const double t86 = 0.5*t59;
        const double t87 = t18*t86 + t20*t85 - 0.5*t0*t16;
        const double t88 = t38*t86 + t50*t85 - 0.5*t0*t56;
        const double t89 = t73*t86 + t77*t85 - 0.5*t0*t67;
        const double t90 = t5*v;
        const double t91 = t7*w;
        const double t92 = t51*u;
        const double t93 = -323.694*v - 7.8033*u - 721.34*r - 12.391*p + 2.9676*q + 16.6233*w;
        const double t94 = -721.34*q - 2.9676*r + 165.54*u + 11.467*p + 323.694*w + 16.6233*v;
        const double t95 = 0.5*t5;
        const double t96 = 12.391*t5;
        const double t97 = -11.467*t52 + 1060.29*t5 - t32*t96;
        const double t98 = q*t97;
        const double t99 = 11.467*t7;
        const double t100 = -12.391*t54 + 1060.29*t7 - t43*t99;
        const double t101 = r*t100;
        const double t102 = 0.5*t101 + 0.5*t92 + 0.5*t98 + 4.2713*t90 + 4.2713*t91 + t94*t95 - 0.5*t7*t93;
        const double t103 = 0.5*t0;
        const double t104 = t103*(-12.391*q - 409.44*w + 6.1112*v + 11.467*r) + 0.5*t58*u + 0.5*t68*v + 0.5*t74*w - 0.5*cth*t5*t93 - 0.5*cth*t7*t94;
        const double t105 = t32*t5;
        const double t106 = 2.9676*t105;
        const double t107 = -t96 - t99 + 1.4838*t52 + 1.4838*t54 + 2552.44*t105;
        const double t108 = t85*(p*t100 + q*t107 + r*(t106 - 24.782*t7 + 1831.1*t54) + t37*v + t44*w + t55*u) + t86*(p*t97 + q*(t106 - 22.934*t5 + 3273.78*t52) + r*t107 + t33*v + t49*w + t53*u) + t95*(t62*u + t70*v + t76*w) - t103*(t101 + t92 + t98 + 8.5426*t90 + 8.5426*t91) - 0.5*t7*(t61*u + t69*v + t75*w);
        double res[36];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = t22;
        res[4] = t57;
        res[5] = t78;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 0.0;
        res[9] = t82;
        res[10] = t83;
        res[11] = t84;
        res[12] = 0.0;
        res[13] = 0.0;
        res[14] = 0.0;
        res[15] = -t87;
        res[16] = -t88;
        res[17] = -t89;
        res[18] = -t22;
        res[19] = -t82;
        res[20] = t87;
        res[21] = 0.0;
        res[22] = -t102;
        res[23] = -t104;
        res[24] = -t57;
        res[25] = -t83;
        res[26] = t88;
        res[27] = t102;
        res[28] = 0.0;
        res[29] = t108;
        res[30] = -t78;
        res[31] = -t84;
        res[32] = t89;
        res[33] = t104;
        res[34] = -t108;
        res[35] = 0.0;
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_S_L_alt(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        rexrov_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        rexrov_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        rexrov_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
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
        const double t20 = q*t4;
        const double t21 = p*t11;
        const double t22 = t20 - t21;
        const double t23 = -51.29*t12 - 103.32*t2 + 51.29*t14 + 5522.77*t16 + 5522.77*t9;
        const double t24 = t0*t12;
        const double t25 = -6.8773*t4 - 51.29*t13 + 51.29*t24 + 3084.87*t10 + 3084.87*t8;
        const double t26 = r*t2;
        const double t27 = -0.5*t26 + 0.5*p*t17;
        const double t28 = -5522.77*t13 - 103.32*t4 + 51.29*t10 + 51.29*t8 + 5522.77*t24;
        const double t29 = q*t2;
        const double t30 = p*t15;
        const double t31 = 0.5*t29 - 0.5*t30;
        const double t32 = r*t4;
        const double t33 = -t32 + p*t18;
        const double t34 = -3084.87*t12 - 6.8773*t2 + 51.29*t16 + 51.29*t9 + 3084.87*t14;
        const double t35 = 6.8773*t0;
        const double t36 = 103.32*t0;
        const double t37 = -6.8773*t8 - t12*t36 - t35*t9 + 103.32*t1*t5 + 2642.66*cth*t3;
        const double t38 = q*t17;
        const double t39 = -0.5*t38 + 0.5*r*t15;
        const double t40 = q*t18;
        const double t41 = -t40 + r*t11;
        const double t42 = -103.32*t9 - t13*t35 - t36*t8 + 6.8773*t3*t7 + 2642.66*cth*t1;
        const double t43 = t25*t27 + t28*t31 + t37*t39 - 0.5*t22*t23 - 0.5*t33*t34 - 0.5*t41*t42;
        const double t44 = cth*t5;
        const double t45 = cth*t7;
        const double t46 = t35 + 51.29*t45 + 3084.87*t44;
        const double t47 = t36 + 51.29*t44 + 5522.77*t45;
        const double t48 = r*t0;
        const double t49 = cth*p;
        const double t50 = t49*t7;
        const double t51 = t48 + t50;
        const double t52 = q*t0;
        const double t53 = t49*t5;
        const double t54 = -t52 - t53;
        const double t55 = q*t7;
        const double t56 = cth*t55;
        const double t57 = -t56 + cth*r*t5;
        const double t58 = -2642.66*t0 - 6.8773*t44 - 103.32*t45;
        const double t59 = t27*t46 + t31*t47 + t39*t58 - 0.5*t23*t54 - 0.5*t34*t51 - 0.5*t42*t57;
        const double t60 = 4.2713*r*t15;
        const double t61 = 204.72*p*t17;
        const double t62 = 3.0556*t30;
        const double t63 = 4.2713*t38;
        const double t64 = 3.0556*t29;
        const double t65 = 204.72*t26;
        const double t66 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p + 62.726*r + 3084.87*v;
        const double t67 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p + 10.7745*r + 5522.77*w;
        const double t68 = -t67;
        const double t69 = t15*t68 + t17*t66;
        const double t70 = -t66;
        const double t71 = -2642.66*u - 8.5426*p + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r;
        const double t72 = -t71;
        const double t73 = t15*t72 + t2*t70;
        const double t74 = t17*t71 + t2*t67;
        const double t75 = 62.726*t5;
        const double t76 = -t75 - 5.8488*t7;
        const double t77 = 386.42*t7;
        const double t78 = -t77 - 10.7745*t5;
        const double t79 = -165.54*t7 + 7.8033*t5;
        const double t80 = t7*t7;
        const double t81 = r*t5;
        const double t82 = t55 - t81;
        const double t83 = t0/cth;
        const double t84 = t82*t83;
        const double t85 = t5*t80*t84;
        const double t86 = t5*t7;
        const double t87 = t84*t86;
        const double t88 = p + t83*(q*t5 + r*t7);
        const double t89 = -t87 - t88;
        const double t90 = t7*t89;
        const double t91 = t85 + t90;
        const double t92 = -3.90165*t2 - 31.363*t12 + 5.38725*t16 + 5.38725*t9 + 31.363*t14;
        const double t93 = t5*t5;
        const double t94 = t7*t84*t93;
        const double t95 = t88 - t87;
        const double t96 = t5*t95;
        const double t97 = -t94 - t96;
        const double t98 = -193.21*t16 - 193.21*t9 - 82.77*t2 - 2.9244*t14 + 2.9244*t3*t7;
        const double t99 = t27*t76 + t31*t78 + t39*t79 - t91*t92 - t97*t98;
        const double t100 = 409.44*t0;
        const double t101 = 5.8488*t44;
        const double t102 = -t100 - t101 + 62.726*cth*t7;
        const double t103 = t102*t27;
        const double t104 = 6.1112*t0;
        const double t105 = -t104 - 386.42*t44 + 10.7745*cth*t7;
        const double t106 = t105*t31;
        const double t107 = 8.5426*t0;
        const double t108 = -t107 - 7.8033*t45 - 165.54*t44;
        const double t109 = t108*t39;
        const double t110 = cth*t82;
        const double t111 = t110*t93;
        const double t112 = t110*t80;
        const double t113 = -0.5*t111 - 0.5*t112;
        const double t114 = t113*(-409.44*t12 + 6.1112*t9 + 8.5426*t2 + t100*t13 + t104*t8);
        const double t115 = t0*t82;
        const double t116 = t115*t5*t5*t5;
        const double t117 = t45*t95;
        const double t118 = t117 - t116;
        const double t119 = t118*t98;
        const double t120 = t115*t7*t7*t7;
        const double t121 = t44*t89;
        const double t122 = t121 - t120;
        const double t123 = t122*t92;
        const double t124 = 0.5*t22;
        const double t125 = 0.5*t33;
        const double t126 = 0.5*t41;
        const double t127 = t124*t47 + t125*t46 + t126*t58 - 0.5*t25*t51 - 0.5*t28*t54 - 0.5*t37*t57;
        const double t128 = 4.2713*r*t11;
        const double t129 = 204.72*p*t18;
        const double t130 = 3.0556*t21;
        const double t131 = 4.2713*t40;
        const double t132 = 3.0556*t20;
        const double t133 = 204.72*t32;
        const double t134 = t11*t68 + t18*t66;
        const double t135 = t11*t72 + t4*t70;
        const double t136 = t18*t71 + t4*t67;
        const double t137 = -3.90165*t4 - 5.38725*t13 + 5.38725*t24 + 31.363*t10 + 31.363*t8;
        const double t138 = -193.21*t24 - 82.77*t4 - 2.9244*t10 - 2.9244*t8 + 193.21*t1*t5;
        const double t139 = t124*t78 + t125*t76 + t126*t79 - t137*t91 - t138*t97;
        const double t140 = t105*t124;
        const double t141 = t102*t125;
        const double t142 = t108*t126;
        const double t143 = t113*(-6.1112*t13 + 409.44*t8 + 8.5426*t4 + t100*t9 + t104*t12);
        const double t144 = t118*t138;
        const double t145 = t122*t137;
        const double t146 = 204.72*t48;
        const double t147 = 3.0556*t52;
        const double t148 = 4.2713*cth*t81;
        const double t149 = 204.72*t50;
        const double t150 = 3.0556*t53;
        const double t151 = 4.2713*t56;
        const double t152 = t44*t68 + t45*t66;
        const double t153 = 0.5*t51;
        const double t154 = t153*t76;
        const double t155 = 0.5*t54;
        const double t156 = t155*t78;
        const double t157 = 0.5*t57;
        const double t158 = t157*t79;
        const double t159 = t44*t72 - t0*t70;
        const double t160 = t45*t71 - t0*t67;
        const double t161 = -0.5*t101 + 82.77*t0 - 0.5*cth*t77;
        const double t162 = t161*t97;
        const double t163 = 5.38725*t45 + 3.90165*t0 + 0.5*cth*t75;
        const double t164 = t163*t91;
        const double t165 = t118*t161;
        const double t166 = t122*t163;
        const double t167 = t113*(-t107 + 6.1112*t45 + 409.44*t44);
        const double t168 = t102*t153;
        const double t169 = t105*t155;
        const double t170 = t108*t157;
        const double t171 = t159*t45 + t160*t44 - t0*t152;
        const double t172 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p + 386.42*w;
        const double t173 = -7.8033*u - 12.391*p + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v;
        const double t174 = -5.7335*t94 - 5.7335*t96 + 6.1955*t85 + 6.1955*t90;
        const double t175 = -6.1955*t120 - 5.7335*t116 + 5.7335*t117 + 6.1955*t121 + 530.145*t111 + 530.145*t112;
        const double t176 = t68*t7 - t5*t66;
        const double t177 = t7*t72;
        const double t178 = t5*t71;
        const double t179 = cth*t93;
        const double t180 = -t173;
        const double t181 = -t172;
        const double t182 = t181*t5;
        const double t183 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p;
        const double t184 = -t183;
        const double t185 = t113*(-11.467*t7 + 12.391*t5);
        const double t186 = 1.4838*t5;
        const double t187 = 0.5*t118*(-t186 + 1636.89*t7);
        const double t188 = 0.5*t122*(-915.55*t5 + 1.4838*t7);
        const double t189 = 0.5*t97*(11.467*t0 + 1636.89*t44 + 1.4838*cth*t7);
        const double t190 = 0.5*t91*(12.391*t0 + 915.55*t45 + cth*t186);
        const double t191 = t180*t44 + t181*t45;
        const double t192 = t183*t44 - t0*t172;
        const double t193 = t184*t45 - t0*t173;
        double res[36];
        res[0] = 0.0;
        res[1] = -t43;
        res[2] = -t59;
        res[3] = t62 + t63 + t65 + t69 - t60 - t61 - t64;
        res[4] = -t99 + t7*t74 - t5*t73;
        res[5] = t114 + t119 + t123 - t103 - t106 - t109 + t44*t74 + t45*t73 - t0*t69;
        res[6] = t43;
        res[7] = 0.0;
        res[8] = -t127;
        res[9] = t130 + t131 + t133 + t134 - t128 - t129 - t132;
        res[10] = -t139 + t136*t7 - t135*t5;
        res[11] = t143 + t144 + t145 - t140 - t141 - t142 + t135*t45 + t136*t44 - t0*t134;
        res[12] = t59;
        res[13] = t127;
        res[14] = 0.0;
        res[15] = t147 + t150 + t151 + t152 - t146 - t148 - t149;
        res[16] = t162 + t164 - t154 - t156 - t158 + t160*t7 - t159*t5;
        res[17] = t165 + t166 + t167 + t171 - t168 - t169 - t170;
        res[18] = t60 + t61 + t64 - t62 - t63 - t65 + t15*t67 + t17*t70;
        res[19] = t128 + t129 + t132 - t130 - t131 - t133 + t11*t67 + t18*t70;
        res[20] = t146 + t148 + t149 - t147 - t150 - t151 + t44*t67 + t45*t70;
        res[21] = 0.0;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(eta_dot, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_L(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        rexrov_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        rexrov_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        rexrov_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p_ = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        const double t3 = t1*t2;
        const double t6 = t0*t5;
        const double t7 = t3 + t4*t6;
        const double t8 = t2*t5;
        const double t9 = t0*t1;
        const double t10 = -t8 + t4*t9;
        const double t11 = t6 + t3*t4;
        const double t12 = t9 - t2*t4*t5;
        const double t13 = -t12;
        const double t14 = cth*t1;
        const double t15 = cth*t5;
        const double t16 = 1.0/cth;
        const double t17 = t1*t16;
        const double t18 = t16*t5;
        const double t19 = 748.22*fabs(u) + 74.82;
        const double t20 = cth*cth;
        const double t21 = t19*t20;
        const double t22 = 1821.01*fabs(w) + 728.4;
        const double t23 = 992.53*fabs(v) + 69.48;
        const double t24 = t22*t7;
        const double t25 = t10*t23;
        const double t26 = t11*t25 + t13*t24 + t0*t2*t21;
        const double t27 = cth*t0;
        const double t28 = t19*t4;
        const double t29 = t14*t25 + t15*t24 - t27*t28;
        const double t30 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v;
        const double t31 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w;
        const double t32 = -t31;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double t33 = p_n1*t7 + p_n2*t13 + p_n3*t15;
        const double t34 = p_n1*t10 + p_n2*t11 + p_n3*t14;
        const double t35 = t34*t7 - t10*t33;
        const double t36 = -t30;
        const double t37 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r;
        const double t38 = -t37;
        const double t39 = t10*t38 + t27*t36;
        const double t40 = t27*t31 + t37*t7;
        const double t41 = cth*t2;
        const double t42 = p_n1*t27 + p_n2*t41 - p_n3*t4;
        const double t43 = t4*t42;
        const double t44 = cth*t33;
        const double t45 = cth*t34;
        const double t46 = t44*t6 + t45*t9 - t0*t43;
        const double t47 = cth*t42;
        const double t48 = t2*t47;
        const double t49 = t12*t33;
        const double t50 = -t11;
        const double t51 = t34*t50;
        const double t52 = -t28*t41 + t11*t14*t23 + t13*t15*t22;
        const double t53 = t13*t34 + t33*t50;
        const double t54 = t11*t38 + t36*t41;
        const double t55 = t13*t37 + t31*t41;
        const double t56 = t3*t45 + t44*t8 - t2*t43;
        const double t57 = t0*t47 + t10*t34 + t33*t7;
        const double t58 = t1*t1;
        const double t59 = t5*t5;
        const double t60 = t14*t33;
        const double t61 = t15*t34;
        const double t62 = t14*t32 + t15*t30;
        const double t63 = t15*t37 - t31*t4;
        const double t64 = t14*t38 - t36*t4;
        const double t65 = t47 + t1*t34*t4 + t33*t4*t5;
        const double t66 = t14*t63 + t15*t64 - t4*t62;
        const double t67 = 672.0*fabs(p_) + 268.8;
        const double t68 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w;
        const double t69 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v;
        const double p_n4 = p[3];
        const double t70 = p_n4*t4;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t71 = p_n5*t5 + p_n6*t17 + t17*t70;
        const double t72 = t1*t71;
        const double t73 = p_n6*t18 + t18*t70 - p_n5*t1;
        const double t74 = t5*t73;
        const double t75 = t72 + t74;
        const double t76 = -t4*t67;
        const double t77 = t15*t71;
        const double t78 = t14*t73;
        const double t79 = t32*t5 - t1*t30;
        const double t80 = t38*t5;
        const double t81 = t1*t37;
        const double t82 = -t69;
        const double t83 = -t68;
        const double t84 = t1*t83;
        const double t85 = 774.44*fabs(q) + 309.77;
        const double t86 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_;
        const double t87 = -t86;
        const double t88 = t5*t85 - t1*t87;
        const double t89 = 523.27*fabs(r) + 105.0;
        const double t90 = t5*t86 - t1*t89;
        const double t91 = cth*p_n4 + t4*t72 + t4*t74;
        const double t92 = t76 + t14*t82 + t15*t83;
        const double t93 = t14*t85 + t15*t87 - t4*t69;
        const double t94 = t14*t86 + t15*t89 - t4*t68;
        double res[36];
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_E(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        rexrov_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        rexrov_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        rexrov_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t18 = t14*t5;
        const double t19 = r*t18;
        const double t20 = t19*t4;
        const double t21 = q*t5;
        const double t22 = r*t1;
        const double t23 = 103.32*q;
        const double t24 = 6.8773*r;
        const double t25 = t23 - t24;
        const double t26 = cth*t0;
        const double t27 = 6.8773*p_ + 2642.66*q;
        const double t28 = -2642.66*r - 103.32*p_;
        const double t29 = t25*t26 + t27*t7 + t28*t9;
        const double t30 = -5522.77*q + 51.29*r;
        const double t31 = 51.29*p_;
        const double t32 = -t23 - t31;
        const double t33 = 103.32*r + 5522.77*p_;
        const double t34 = t26*t30 + t32*t7 + t33*t9;
        const double t35 = -51.29*q + 3084.87*r;
        const double t36 = -3084.87*p_ - 6.8773*q;
        const double t37 = t24 + t31;
        const double t38 = t26*t35 + t36*t7 + t37*t9;
        const double t39 = cth*t2;
        const double t40 = 6.1112*q;
        const double t41 = -t40 + 409.44*r;
        const double t42 = 8.5426*q;
        const double t43 = p_b2 + t42 - 409.44*p_;
        const double t44 = 8.5426*r;
        const double t45 = -p_b3 - t44 + 6.1112*p_;
        const double t46 = t26*t41 + t43*t7 + t45*t9;
        const double t47 = 10.7745*q;
        const double t48 = -p_b2 - t47 + 62.726*r;
        const double t49 = 62.726*p_;
        const double t50 = 7.8033*q;
        const double t51 = -t49 - t50;
        const double t52 = 7.8033*r;
        const double t53 = p_b1 + 10.7745*p_;
        const double t54 = t52 + t53;
        const double t55 = t26*t48 + t51*t7 + t54*t9;
        const double t56 = 386.42*q;
        const double t57 = 5.8488*r;
        const double t58 = p_b3 + t56 - t57;
        const double t59 = 386.42*p_;
        const double t60 = -t59 + 165.54*r;
        const double t61 = 165.54*q;
        const double t62 = -p_b1 - t61 + 5.8488*p_;
        const double t63 = t26*t58 + t60*t9 + t62*t7;
        const double t64 = t10*t28 + t11*t27 + t25*t39;
        const double t65 = t10*t33 + t11*t32 + t30*t39;
        const double t66 = t10*t37 + t11*t36 + t35*t39;
        const double t67 = t10*t45 + t11*t43 + t39*t41;
        const double t68 = t10*t54 + t11*t51 + t39*t48;
        const double t69 = t10*t60 + t11*t62 + t39*t58;
        const double t70 = t12*t28 + t13*t27 - t25*t4;
        const double t71 = t12*t33 + t13*t32 - t30*t4;
        const double t72 = t12*t37 + t13*t36 - t35*t4;
        const double t73 = t12*t45 + t13*t43 - t4*t41;
        const double t74 = t12*t60 + t13*t62 - t4*t58;
        const double t75 = t12*t54 + t13*t51 - t4*t48;
        const double t76 = t5*t5;
        const double t77 = t22*t5;
        const double t78 = t1*t4;
        const double t79 = t14*t78;
        const double t80 = t61*t79;
        const double t81 = t18*t4;
        const double t82 = 165.54*r*t81;
        const double t83 = t5*t5*t5;
        const double t84 = t4*t83;
        const double t85 = t14*t4;
        const double t86 = t22*t76*t85;
        const double t87 = t1*t1;
        const double t88 = p_b2 + t80 + t82 - 8.5426*t77 + 165.54*p_ + 7.8033*t86 + t42*t76 + t82*t87 - t76*t80 - t14*t50*t84;
        const double t89 = t50*t79;
        const double t90 = t1*t1*t1;
        const double t91 = t21*t85*t87;
        const double t92 = -p_b3 - t89 - 7.8033*p_ - 165.54*t91 - t44*t87 - t52*t81 - t76*t89 + 8.5426*q*t1*t5 + 165.54*r*t14*t4*t90 + 7.8033*r*t14*t4*t5*t87;
        const double t93 = t5*t92 - t1*t88;
        const double t94 = t56*t79;
        const double t95 = 386.42*t20;
        const double t96 = t14*t47;
        const double t97 = t59 + t94 + t95 - 10.7745*t86 - 6.1112*t77 + t40*t76 + t84*t96 + t87*t95 - t76*t94;
        const double t98 = r*t87;
        const double t99 = t1*t21;
        const double t100 = t14*t90;
        const double t101 = r*t100*t4;
        const double t102 = t78*t96;
        const double t103 = 10.7745*t20;
        const double t104 = t102 + t103 + t53 - 386.42*t91 - 6.1112*t98 + 6.1112*t99 + 386.42*t101 + t102*t76 - t103*t87;
        const double t105 = t104*t5 - t1*t97;
        const double t106 = 62.726*t17;
        const double t107 = 62.726*r*t81;
        const double t108 = t4*t57;
        const double t109 = t106 + t107 + t49 - 5.8488*t91 + 409.44*t99 + t100*t108 + t106*t76 - t107*t87 - 409.44*r*t87;
        const double t110 = q*t76;
        const double t111 = 5.8488*t17;
        const double t112 = t108*t18;
        const double t113 = t15*t84;
        const double t114 = t111 + t112 - p_b1 - 62.726*t86 - 409.44*t77 + 5.8488*p_ + 409.44*t110 + 62.726*t113 + t112*t87 - t111*t76;
        const double t115 = t109*t5 - t1*t114;
        const double t116 = 11.467*t17;
        const double t117 = 11.467*t20;
        const double t118 = p_b5 + t116 + t117 - 1060.29*t77 - 12.391*t113 + 11.467*p_ + 12.391*t86 + 1060.29*t110 + t117*t87 - t116*t76;
        const double t119 = 12.391*t17;
        const double t120 = -p_b6 - t119 - 1060.29*t98 - 12.391*p_ - 12.391*t20 - 11.467*t91 - t119*t76 + 1060.29*q*t1*t5 + 11.467*r*t14*t4*t90 + 12.391*r*t14*t4*t5*t87;
        const double t121 = t120*t5 - t1*t118;
        const double t122 = 1.4838*t20;
        const double t123 = t122*t87;
        const double t124 = 1.4838*t17;
        const double t125 = t122 + t124 + 1.4838*p_;
        const double t126 = -t123 - t125 - 915.55*t86 - 12.391*t110 + 12.391*r*t1*t5 + 915.55*q*t14*t4*t83 + 1.4838*q*t1*t14*t4*t76;
        const double t127 = 915.55*t17;
        const double t128 = 915.55*t20;
        const double t129 = p_b4 + t127 + t128 - 12.391*t99 - 1.4838*t101 + 1.4838*t91 + 12.391*t98 + 915.55*p_ + t127*t76 - t128*t87;
        const double t130 = t129*t5 - t1*t126;
        const double t131 = t125 - t123 - 1636.89*t101 - 11.467*t99 + 11.467*t98 + 1636.89*t91 + t124*t76;
        const double t132 = 1636.89*t20;
        const double t133 = -p_b4 - t132 - 1636.89*p_ - 1636.89*t17 - 11.467*t110 - 1.4838*t86 - t132*t87 + 11.467*r*t1*t5 + 1.4838*q*t14*t4*t83 + 1636.89*q*t1*t14*t4*t76;
        const double t134 = t131*t5 - t1*t133;
        const double t135 = t12*t92 + t13*t88;
        const double t136 = p_b2*t4 + t104*t12 + t13*t97;
        const double t137 = t109*t12 + t114*t13 - p_b3*t4;
        const double t138 = t118*t13 + t12*t120;
        const double t139 = p_b5*t4 + t12*t129 + t126*t13;
        const double t140 = t12*t131 + t13*t133 - p_b6*t4;
        double res[36];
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
        res[21] = 0.0;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_S_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        rexrov_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        rexrov_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        rexrov_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t15 = t1*t14;
        const double t16 = q*t15;
        const double t17 = t16*t4;
        const double t18 = r*t14;
        const double t19 = t18*t5;
        const double t20 = t19*t4;
        const double t21 = q*t5;
        const double t22 = r*t1;
        const double t23 = -25.645*r + 3.43865*p_ + 4082.715*q;
        const double t24 = -t23;
        const double t25 = cth*t0;
        const double t26 = 51.66*r + 3.43865*q + 4303.82*p_;
        const double t27 = t24*t25 + t26*t9;
        const double t28 = -25.645*q + 51.66*p_ + 2863.765*r;
        const double t29 = -t26;
        const double t30 = t25*t28 + t29*t7;
        const double t31 = -t28;
        const double t32 = t23*t7 + t31*t9;
        const double t33 = cth*t2;
        const double t34 = 3.0556*q;
        const double t35 = t34 - 204.72*r;
        const double t36 = -t35;
        const double t37 = 4.2713*q;
        const double t38 = p_b2 + t37 - 204.72*p_;
        const double t39 = 4.2713*r;
        const double t40 = p_b3 + t39 - 3.0556*p_;
        const double t41 = -t40;
        const double t42 = t25*t36 + t38*t7 + t41*t9;
        const double t43 = 5.38725*q;
        const double t44 = t5*t5;
        const double t45 = 82.77*q;
        const double t46 = t15*t4;
        const double t47 = 82.77*r;
        const double t48 = t14*t4;
        const double t49 = t48*t5;
        const double t50 = t47*t49;
        const double t51 = t5*t5*t5;
        const double t52 = t22*t44*t48;
        const double t53 = t1*t1;
        const double t54 = p_b2 + t43 + t50 - 31.363*r + 82.77*p_ + 3.90165*t52 + t37*t44 + t45*t46 + t50*t53 - 4.2713*r*t1*t5 - 3.90165*q*t14*t4*t51 - 82.77*q*t1*t14*t4*t44;
        const double t55 = -t54;
        const double t56 = 224.573*p_;
        const double t57 = 3.90165*q;
        const double t58 = 193.21*q;
        const double t59 = 193.21*t20;
        const double t60 = t48*t51;
        const double t61 = t56 + t57 + t59 + t34*t44 + t43*t60 + t46*t58 + t53*t59 - 3.0556*r*t1*t5 - 5.38725*r*t1*t14*t4*t44 - 193.21*q*t1*t14*t4*t44;
        const double t62 = -t61;
        const double t63 = 3.90165*r;
        const double t64 = q*t44;
        const double t65 = t22*t5;
        const double t66 = q*t60;
        const double t67 = 2.9244*t17;
        const double t68 = 2.9244*r;
        const double t69 = t49*t68;
        const double t70 = p_b1 + 2.46285*p_;
        const double t71 = t63 + t70 - t67 - t69 - 31.363*t66 - 204.72*t64 + 204.72*t65 + 31.363*t52 + t44*t67 - t53*t69;
        const double t72 = t25*t55 + t62*t7 + t71*t9;
        const double t73 = t1*t21;
        const double t74 = t46*t57;
        const double t75 = t49*t63;
        const double t76 = t4*t1*t1*t1;
        const double t77 = t14*t76;
        const double t78 = t21*t48*t53;
        const double t79 = p_b3 + t58 + t74 + t75 - t68 - 4.2713*t73 + 82.77*t78 + 3.90165*p_ + t39*t53 + t44*t74 - t47*t77 - t53*t75;
        const double t80 = 31.363*t17;
        const double t81 = t56 + t80 - 82.77*r + 204.72*t73 + t44*t80 + t68*t77 - 204.72*r*t53 + 31.363*r*t49 - 31.363*r*t14*t4*t5*t53 - 2.9244*q*t14*t4*t5*t53;
        const double t82 = -t81;
        const double t83 = t18*t76;
        const double t84 = t43*t46;
        const double t85 = t45 + t70 + t84 + 3.0556*t73 + 193.21*t83 + 5.38725*t20 + t44*t84 - 3.0556*r*t53 - 5.38725*r*t14*t4*t5*t53 - 193.21*q*t14*t4*t5*t53;
        const double t86 = -t85;
        const double t87 = t25*t79 + t7*t86 + t82*t9;
        const double t88 = t10*t26 + t24*t33;
        const double t89 = t10*t31 + t11*t23;
        const double t90 = t11*t29 + t28*t33;
        const double t91 = t10*t41 + t11*t38 + t33*t36;
        const double t92 = t10*t71 + t11*t62 + t33*t55;
        const double t93 = t10*t82 + t11*t86 + t33*t79;
        const double t94 = t12*t31 + t13*t23;
        const double t95 = t12*t26 - t24*t4;
        const double t96 = t13*t29 - t28*t4;
        const double t97 = t12*t41 + t13*t38 - t36*t4;
        const double t98 = t12*t71 + t13*t62 - t4*t55;
        const double t99 = t12*t82 + t13*t86 - t4*t79;
        const double t100 = -t38;
        const double t101 = -t35*t4;
        const double t102 = r*t53;
        const double t103 = 6.1955*t17;
        const double t104 = 6.1955*t20;
        const double t105 = p_b6 + t103 + t104 - 530.145*t73 - 5.7335*t83 + 5.7335*t78 + 6.1955*p_ + 530.145*t102 + t103*t44 - t104*t53;
        const double t106 = 5.7335*t20;
        const double t107 = p_b5 + t106 + 5.7335*p_ + 5.7335*t17 + 6.1955*t52 + 530.145*t64 + t106*t53 - 530.145*r*t1*t5 - 6.1955*q*t14*t4*t51 - 5.7335*q*t1*t14*t4*t44;
        const double t108 = -t107;
        const double t109 = -t79;
        const double t110 = t109*t5 - t1*t54;
        const double t111 = t5*t85 - t1*t61;
        const double t112 = -t71;
        const double t113 = t5*t81 - t1*t112;
        const double t114 = -t105;
        const double t115 = t114*t5 - t1*t107;
        const double t116 = p_b4 - 6.1955*t73 - 5.7335*t65 - 0.7419*t66 - 0.7419*t83 + 0.7419*t52 + 0.7419*t78 + 5.7335*t64 + 6.1955*t102 + 1276.22*p_ + 1276.22*t17 + 1276.22*t20 - 360.67*t17*t44 + 360.67*t20*t53;
        const double t117 = t1*t5;
        const double t118 = -t116;
        const double t119 = t101 + t109*t12 + t13*t54;
        const double t120 = t12*t85 + t13*t61 - t100*t4;
        const double t121 = t112*t13 + t12*t81 - t4*t40;
        const double t122 = t107*t13 + t114*t12;
        const double t123 = t118*t13 - t105*t4;
        const double t124 = t116*t12 - t108*t4;
        double res[36];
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
        res[21] = 0.0;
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
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_D_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        rexrov_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        rexrov_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        rexrov_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t14 = 748.22*fabs(u) + 74.82;
        const double t15 = cth*cth;
        const double t16 = t14*t15;
        const double t17 = 1821.01*fabs(w) + 728.4;
        const double t18 = 992.53*fabs(v) + 69.48;
        const double t19 = t17*t7;
        const double t20 = t18*t9;
        const double t21 = t10*t20 + t11*t19 + t0*t16*t2;
        const double t22 = cth*t14*t4;
        const double t23 = t12*t20 + t13*t19 - t0*t22;
        const double t24 = -t2*t22 + t10*t12*t18 + t11*t13*t17;
        const double t25 = t4*t4;
        const double t26 = t1*t1;
        const double t27 = t15*t26;
        const double t28 = t5*t5;
        const double t29 = t15*t28;
        const double t30 = 672.0*fabs(p_) + 268.8;
        const double t31 = -t30*t4;
        const double t32 = 774.44*fabs(q) + 309.77;
        const double t33 = 523.27*fabs(r) + 105.0;
        const double t34 = t12*t5;
        const double t35 = t32*t34 - t33*t34;
        double res[36];
        res[0] = t16*t0*t0 + t17*t7*t7 + t18*t9*t9;
        res[1] = t21;
        res[2] = t23;
        res[3] = 0.0;
        res[4] = 0.0;
        res[5] = 0.0;
        res[6] = t21;
        res[7] = t16*t2*t2 + t17*t11*t11 + t18*t10*t10;
        res[8] = t24;
        res[9] = 0.0;
        res[10] = 0.0;
        res[11] = 0.0;
        res[12] = t23;
        res[13] = t24;
        res[14] = t14*t25 + t17*t29 + t18*t27;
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
        res[28] = t26*t33 + t28*t32;
        res[29] = t35;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t31;
        res[34] = t35;
        res[35] = t25*t30 + t27*t32 + t29*t33;
        if (!rexrov_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 36u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_H_body(const double eta[6], const double p_b[6], double out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        rexrov_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        rexrov_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double nu_dw[6];
        rexrov_analysis_dw_minv_(p_b, nu_dw);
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
        res[0] = 263.51*z + 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*cos_phi*cos_theta;
        if (!rexrov_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 1u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p_b, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_H_inertial(const double eta[6], const double p[6], double out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        rexrov_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cth;
        rexrov_analysis_sincos_(theta, &sin_theta, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 1u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        res[0] = 263.51*z + 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 5561.478*cos_phi*cth;
        if (!rexrov_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 1u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 1u);
    }
    return REXROV_OK;
}

int rexrov_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        rexrov_analysis_zero_(out, 12u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_analysis_finite_(eta, 6u)) {
        rexrov_analysis_zero_(out, 12u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t2;
        double t6;
        rexrov_analysis_sincos_(phi, &t2, &t6);
        const double psi = eta[5];
        double t3;
        double t0;
        rexrov_analysis_sincos_(psi, &t3, &t0);
        const double theta = eta[4];
        double t5;
        double cth;
        rexrov_analysis_sincos_(theta, &t5, &cth);
        if (!(fabs(cth) >= REXROV_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_zero_(out, 12u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) && rexrov_analysis_finite_(tau, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        rexrov_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double theta_dot = q*t6 - r*t2;
        const double psi_dot = t19 + t21;
        const double t22 = 748.22*fabs(u) + 74.82;
        const double t23 = cth*cth;
        const double t24 = t22*t23;
        const double t25 = 1821.01*fabs(w) + 728.4;
        const double t26 = 992.53*fabs(v) + 69.48;
        const double t27 = cth*t0;
        const double t28 = t22*t5;
        const double t29 = t25*t8;
        const double t30 = t11*t26;
        const double t31 = t15*t30 + t16*t29 - t27*t28;
        const double t32 = t12*t30 + t14*t29 + t0*t24*t3;
        const double t33 = -6.8773*u - 5.8488*q + 51.29*w + 409.44*p_ + 62.726*r + 3084.87*v;
        const double t34 = -386.42*q - 103.32*u + 51.29*v + 6.1112*p_ + 10.7745*r + 5522.77*w;
        const double t35 = -t34;
        const double t36 = -t11;
        const double p_n3 = p[2];
        const double t37 = cth*p_n3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t38 = p_n1*t8 + p_n2*t14 + t37*t6;
        const double t39 = t2*t37;
        const double t40 = t39 + p_n1*t11 + p_n2*t12;
        const double t41 = t36*t38 + t40*t8;
        const double t42 = -t33;
        const double t43 = -2642.66*u - 8.5426*p_ + 103.32*w + 165.54*q + 6.8773*v + 7.8033*r;
        const double t44 = -t43;
        const double t45 = t11*t44 + t27*t42;
        const double t46 = t27*t34 + t43*t8;
        const double t47 = p_n3*t5;
        const double t48 = cth*t3;
        const double t49 = -t47 + p_n1*t27 + p_n2*t48;
        const double t50 = t49*t5;
        const double t51 = cth*t38;
        const double t52 = cth*t40;
        const double t53 = t10*t52 + t51*t7 - t0*t50;
        const double t54 = cth*t49;
        const double t55 = t3*t54;
        const double t56 = t13*t38;
        const double t57 = -t12;
        const double t58 = t40*t57;
        const double t59 = -t28*t48 + t12*t15*t26 + t14*t16*t25;
        const double t60 = t14*t40 + t38*t57;
        const double t61 = t12*t44 + t42*t48;
        const double t62 = t14*t43 + t34*t48;
        const double t63 = t4*t52 + t51*t9 - t3*t50;
        const double t64 = t0*t54 + t11*t40 + t38*t8;
        const double t65 = t5*t5;
        const double t66 = t2*t2;
        const double t67 = t6*t6;
        const double t68 = t15*t38;
        const double t69 = t16*t40;
        const double t70 = t15*t35 + t16*t33;
        const double t71 = t16*t43 - t34*t5;
        const double t72 = t15*t44 - t42*t5;
        const double t73 = t15*t71 + t16*t72 - t5*t70;
        const double t74 = t5*t6;
        const double t75 = t2*t5;
        const double t76 = t54 + t38*t74 + t40*t75;
        const double t77 = 672.0*fabs(p_) + 268.8;
        const double p_n4 = p[3];
        const double t78 = p_n4*t5;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t79 = p_n6*t20 + t20*t78 - p_n5*t2;
        const double t80 = p_n5*t6 + p_n6*t18 + t18*t78;
        const double t81 = -1636.89*q - 1.4838*r + 5.8488*v + 165.54*u + 11.467*p_ + 386.42*w;
        const double t82 = -7.8033*u - 12.391*p_ + 1.4838*q + 915.55*r + 10.7745*w + 62.726*v;
        const double t83 = t2*t80;
        const double t84 = t6*t79;
        const double t85 = t83 + t84;
        const double t86 = -t5*t77;
        const double t87 = t16*t80;
        const double t88 = t15*t79;
        const double t89 = cth*p_n1;
        const double t90 = cth*p_n2;
        const double t91 = 1.0/t23;
        const double t92 = p_n6*t91;
        const double t93 = p_n4*(t65*t91 + 1.0);
        const double t94 = 774.44*fabs(q) + 309.77;
        const double t95 = -12.391*r - 11.467*q + 6.1112*w + 409.44*v + 8.5426*u + 1060.29*p_;
        const double t96 = -t95;
        const double t97 = t6*t94 - t2*t96;
        const double t98 = 523.27*fabs(r) + 105.0;
        const double t99 = t6*t95 - t2*t98;
        const double t100 = -t82;
        const double t101 = -t81;
        const double t102 = t101*t2;
        const double t103 = cth*p_n4 + t5*t83 + t5*t84;
        const double t104 = t35*t6 - t2*t33;
        const double t105 = t44*t6;
        const double t106 = t2*t43;
        const double t107 = t86 + t100*t15 + t101*t16;
        const double t108 = t15*t94 + t16*t96 - t5*t82;
        const double t109 = t15*t95 + t16*t98 - t5*t81;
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
        res[6] = t11*tau2 + t8*tau3 - phi_dot*(-t41 + t11*t35 + t33*t8) - psi_dot*(t55 - t56 - t58 + t15*t46 + t16*t45 - t5*(t11*t35 + t33*t8)) - t31*z_dot - t32*y_dot - theta_dot*(-t53 + t46*t6 - t2*t45) - x_dot*(t24*t0*t0 + t25*t8*t8 + t26*t11*t11) + cth*t0*tau1;
        res[7] = t12*tau2 + t14*tau3 - phi_dot*(-t60 + t12*t35 + t14*t33) - psi_dot*(-t64 - t5*(t12*t35 + t14*t33) + cth*t2*t62 + cth*t6*t61) - t32*x_dot - t59*z_dot - theta_dot*(-t63 + t6*t62 - t2*t61) - y_dot*(t24*t3*t3 + t25*t14*t14 + t26*t12*t12) + cth*t3*tau1;
        res[8] = -phi_dot*(t68 + t70 - t69) - psi_dot*t73 - t31*x_dot - t5*tau1 - t59*y_dot - theta_dot*(t76 + t6*t71 - t2*t72) - z_dot*(t22*t65 + t23*t25*t67 + t23*t26*t66) + cth*t2*tau2 + cth*t6*tau3 - 263.51;
        const double tau4 = tau[3];
        res[9] = tau4 - 5561.478*t15 + r*t80 - phi_dot*t77 - psi_dot*(t86 + t87 - t88 + t15*t82 + t16*t81) - q*t79 - t38*v - theta_dot*(-t85 + t6*t82 - t2*t81) - w*(-t39 + p_n1*t36 + p_n2*t57) - x_dot*(t41 + t11*t34 + t42*t8) - y_dot*(t60 + t12*t34 + t14*t42) - z_dot*(t69 - t68 + t15*t34 + t16*t42);
        const double tau5 = tau[4];
        const double tau6 = tau[5];
        res[10] = -5561.478*t74 + t6*tau5 - phi_dot*(t85 - t102 + t100*t6) - psi_dot*(-t103 - t5*(-t102 + t100*t6) + cth*t2*t97 + cth*t6*t99) - q*(t2*t93 + t75*t92) - r*(t6*t93 + t74*t92) - t2*tau6 - theta_dot*(t6*t97 - t2*t99) - u*(-t37 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t89 + t4*t90 - t2*t47) - w*(t7*t89 + t9*t90 - t47*t6) - x_dot*(t53 + t104*t27 + t105*t8 - t106*t11) - y_dot*(t63 + t104*t48 + t105*t14 - t106*t12) - z_dot*(-t76 - t104*t5 + cth*t44*t67 - cth*t43*t66);
        res[11] = -phi_dot*(t107 + t88 - t87) - psi_dot*(t108*t15 + t109*t16 - t107*t5) - t5*tau4 - t73*z_dot - theta_dot*(t103 + t108*t6 - t109*t2) - u*(-p_n1*t48 + cth*p_n2*t0) - v*(p_n1*t57 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t56 + t58 - t55 + t11*t71 + t27*t70 + t72*t8) - y_dot*(t64 + t12*t71 + t14*t72 + t48*t70) + cth*t2*tau5 + cth*t6*tau6;
        if (!rexrov_analysis_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_analysis_zero_(out, 12u);
            return rexrov_analysis_finite_(eta, 6u) && rexrov_analysis_finite_(p, 6u) && rexrov_analysis_finite_(tau, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_analysis_copy_(out, res, 12u);
    }
    return REXROV_OK;
}
