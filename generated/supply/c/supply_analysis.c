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
#include <stdint.h>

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
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two doubles, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain double.
 * Sums by Knuth's TwoSum and Dekker's FastTwoSum; products by Dekker's TwoProduct, each factor split by
 * masking the low 27 bits of its significand (no multiplication, so a fused multiply-add cannot change
 * the split, and nothing overflows in it; the union reinterprets the bits, C99 6.5.2.3). Each operation is
 * printed in place: the routines call nothing but libm.
 */
static const double supply_analysis_DW_SIN_[14][2] = {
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

static const double supply_analysis_DW_COS_[14][2] = {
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


/* nu = M^-1 p_b, rounded once */
static void supply_analysis_dw_minv_(const double p[3], double nu[3])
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

/* sin x and cos x as hi + lo, for |x| <= 1647097.0: x = k pi/2 + r, pi/2 in three pieces (k P1 exact for
   |k| < 2^20), the Taylor series of sin r / r and cos r in r^2 to the first term below 2^-106 at
   |r| = 0.8, the quadrant of k selected by products with exact 0 and 1; above the bound the libm values */
/* p_b = J(eta)^T p (codegen/extended.py jt_p) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void supply_analysis_dw_jt_minv_(const double eta[3], const double p[3], double pb[3], double nu[3])
{
    double h[3];
    double l[3];
    int i;
    double s_h[1];
    double s_l[1];
    double c_h[1];
    double c_l[1];
    for (i = 0; i < 3; ++i) {
        h[i] = p[i];
        l[i] = 0.0;
    }
    {
        int j;
        const double big = (double)(fabs(eta[2]) > 1647097.0);
        const double xr = eta[2] * (1.0 - big);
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
        acc_h = supply_analysis_DW_SIN_[13][0];
        acc_l = supply_analysis_DW_SIN_[13][1];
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
                const double s_ = acc_h + supply_analysis_DW_SIN_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (supply_analysis_DW_SIN_[j][0] - z_)) + (acc_l + supply_analysis_DW_SIN_[j][1]);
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
        acc_h = supply_analysis_DW_COS_[13][0];
        acc_l = supply_analysis_DW_COS_[13][1];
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
                const double s_ = acc_h + supply_analysis_DW_COS_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (supply_analysis_DW_COS_[j][0] - z_)) + (acc_l + supply_analysis_DW_COS_[j][1]);
                acc_h = s_ + e_;
                acc_l = e_ - (acc_h - s_);
            }
        }
        cr_h = acc_h;
        cr_l = acc_l;
        s_h[0] = s_sign * ((1.0 - a) * sr_h + a * cr_h) + big * sin(eta[2]);
        s_l[0] = s_sign * ((1.0 - a) * sr_l + a * cr_l);
        c_h[0] = c_sign * ((1.0 - a) * cr_h + a * sr_h) + big * cos(eta[2]);
        c_l[0] = c_sign * ((1.0 - a) * cr_l + a * sr_l);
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
            union { double v; uint64_t u; } w11_m;
            w11_m.v = s_h[0];
            w11_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w11_1 = w11_m.v;
            const double w11_2 = s_h[0] - w11_1;
            union { double v; uint64_t u; } w12_m;
            w12_m.v = h[0];
            w12_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w12_1 = w12_m.v;
            const double w12_2 = h[0] - w12_1;
            const double p_ = s_h[0] * h[0];
            const double e_ = ((((w11_1 * w12_1 - p_) + w11_1 * w12_2) + w11_2 * w12_1) + w11_2 * w12_2) + (s_h[0] * l[0] + s_l[0] * h[0]);
            sa_h = p_ + e_;
            sa_l = e_ - (sa_h - p_);
        }
        {
            union { double v; uint64_t u; } w13_m;
            w13_m.v = s_h[0];
            w13_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w13_1 = w13_m.v;
            const double w13_2 = s_h[0] - w13_1;
            union { double v; uint64_t u; } w14_m;
            w14_m.v = h[1];
            w14_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w14_1 = w14_m.v;
            const double w14_2 = h[1] - w14_1;
            const double p_ = s_h[0] * h[1];
            const double e_ = ((((w13_1 * w14_1 - p_) + w13_1 * w14_2) + w13_2 * w14_1) + w13_2 * w14_2) + (s_h[0] * l[1] + s_l[0] * h[1]);
            sb_h = p_ + e_;
            sb_l = e_ - (sb_h - p_);
        }
        {
            union { double v; uint64_t u; } w15_m;
            w15_m.v = c_h[0];
            w15_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w15_1 = w15_m.v;
            const double w15_2 = c_h[0] - w15_1;
            union { double v; uint64_t u; } w16_m;
            w16_m.v = h[0];
            w16_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w16_1 = w16_m.v;
            const double w16_2 = h[0] - w16_1;
            const double p_ = c_h[0] * h[0];
            const double e_ = ((((w15_1 * w16_1 - p_) + w15_1 * w16_2) + w15_2 * w16_1) + w15_2 * w16_2) + (c_h[0] * l[0] + c_l[0] * h[0]);
            ca_h = p_ + e_;
            ca_l = e_ - (ca_h - p_);
        }
        {
            union { double v; uint64_t u; } w17_m;
            w17_m.v = c_h[0];
            w17_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w17_1 = w17_m.v;
            const double w17_2 = c_h[0] - w17_1;
            union { double v; uint64_t u; } w18_m;
            w18_m.v = h[1];
            w18_m.u &= UINT64_C(0xFFFFFFFFF8000000);
            const double w18_1 = w18_m.v;
            const double w18_2 = h[1] - w18_1;
            const double p_ = c_h[0] * h[1];
            const double e_ = ((((w17_1 * w18_1 - p_) + w17_1 * w18_2) + w17_2 * w18_1) + w17_2 * w18_2) + (c_h[0] * l[1] + c_l[0] * h[1]);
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
    for (i = 0; i < 3; ++i) {
        pb[i] = h[i];
    }
    union { double v; uint64_t u; } w19_m;
    w19_m.v = h[0];
    w19_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w19_1 = w19_m.v;
    const double w19_2 = h[0] - w19_1;
    const double x1_0 = w19_1;
    const double x2_0 = w19_2;
    union { double v; uint64_t u; } w20_m;
    w20_m.v = h[1];
    w20_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w20_1 = w20_m.v;
    const double w20_2 = h[1] - w20_1;
    const double x1_1 = w20_1;
    const double x2_1 = w20_2;
    union { double v; uint64_t u; } w21_m;
    w21_m.v = h[2];
    w21_m.u &= UINT64_C(0xFFFFFFFFF8000000);
    const double w21_1 = w21_m.v;
    const double w21_2 = h[2] - w21_1;
    const double x1_2 = w21_1;
    const double x2_2 = w21_2;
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
        double pb_dw[3];
        double nu_dw[3];
        supply_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        const double t2 = t1*t1;
        const double t3 = t0*t0;
        const double t4 = -177607.88*t0*t1;
        const double t5 = -11341200.0*v + 34015680.0*r;
        const double t6 = 6764400.0*u;
        const double t7 = t6 - 2034159.13;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t8 = p_n1*t0 + p_n2*t1;
        const double t9 = p_n2*t0 - p_n1*t1;
        const double t10 = t0*t9 + t1*t8;
        const double t11 = t1*t9;
        const double t12 = t0*t8;
        const double t13 = -t6 - 672584.87;
        const double t14 = -t5;
        double res[9];
        res[0] = 77071.05*t3 + 254678.93*t2;
        res[1] = t4;
        res[2] = t10 + t0*t5 - t1*t7;
        res[3] = t4;
        res[4] = 77071.05*t2 + 254678.93*t3;
        res[5] = t11 - t12 + t0*t7 + t1*t5;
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
        double pb_dw[3];
        double nu_dw[3];
        supply_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double r = nu_dw[2];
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
        double pb_dw[3];
        double nu_dw[3];
        supply_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double r = nu_dw[2];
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
        double nu_dw[3];
        supply_analysis_dw_minv_(p_b, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        res[0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r;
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
        double pb_dw[3];
        double nu_dw[3];
        supply_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double p_b1 = pb_dw[0];
        const double p_b2 = pb_dw[1];
        const double p_b3 = pb_dw[2];
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        double res[1];
        res[0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r;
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
        double pb_dw[3];
        double nu_dw[3];
        supply_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        const double x_dot = t0*u - t1*v;
        const double y_dot = t0*v + t1*u;
        const double t2 = t1*t1;
        const double t3 = t0*t0;
        const double t4 = -11341200.0*v + 34015680.0*r;
        const double t5 = 6764400.0*u;
        const double t6 = t5 - 2034159.13;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t7 = p_n1*t0 + p_n2*t1;
        const double t8 = p_n2*t0 - p_n1*t1;
        const double t9 = t0*t8 + t1*t7;
        const double t10 = t1*t8;
        const double t11 = t0*t7;
        const double t12 = -t5 - 672584.87;
        const double t13 = -t4;
        double res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        res[3] = t0*tau1 - r*(t9 + t0*t4 - t1*t6) - t1*tau2 - x_dot*(77071.05*t3 + 254678.93*t2) + 177607.88*t0*t1*y_dot;
        res[4] = t0*tau2 + t1*tau1 - r*(t10 - t11 + t0*t6 + t1*t4) - y_dot*(77071.05*t2 + 254678.93*t3) + 177607.88*t0*t1*x_dot;
        const double tau3 = tau[2];
        res[5] = tau3 - 385007267.62*r + t7*v - t8*u - x_dot*(-t9 + t0*t13 - t1*t12) - y_dot*(t11 - t10 + t0*t12 + t1*t13);
        if (!supply_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_zero_(out, 6u);
            return supply_analysis_finite_(eta, 3u) && supply_analysis_finite_(p, 3u) && supply_analysis_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}
