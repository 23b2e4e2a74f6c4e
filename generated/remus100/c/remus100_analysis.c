/*
 * remus100_analysis.c: remus100 (6 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: remus100_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "remus100_analysis.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void remus100_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void remus100_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int remus100_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of remus100_analysis_sincos_ */
static const double remus100_analysis_sincos_table_[64][2] = {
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
static inline void remus100_analysis_sincos_(double x, double *s, double *c)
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
        const double *t = remus100_analysis_sincos_table_[(unsigned int)k & 63u];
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
static const double remus100_analysis_DW_SIN_[14][2] = {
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

static const double remus100_analysis_DW_COS_[14][2] = {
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
static void remus100_analysis_dw_sincos_(const double x, double s[2], double c[2])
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
        acc_h = remus100_analysis_DW_SIN_[13][0];
        acc_l = remus100_analysis_DW_SIN_[13][1];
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
                const double s_ = acc_h + remus100_analysis_DW_SIN_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (remus100_analysis_DW_SIN_[j][0] - z_)) + (acc_l + remus100_analysis_DW_SIN_[j][1]);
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
        acc_h = remus100_analysis_DW_COS_[13][0];
        acc_l = remus100_analysis_DW_COS_[13][1];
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
                const double s_ = acc_h + remus100_analysis_DW_COS_[j][0];
                const double z_ = s_ - acc_h;
                const double e_ = ((acc_h - (s_ - z_)) + (remus100_analysis_DW_COS_[j][0] - z_)) + (acc_l + remus100_analysis_DW_COS_[j][1]);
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
static void remus100_analysis_dw_minv_(const double p[6], double nu[6])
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
            const double pr = 0.03057001063210009 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.03057001018896699) * x1_0 - pr) + (0.03057001018896699) * x2_0) + (4.4313309965904324e-10) * x1_0) + (4.4313309965904324e-10) * x2_0) + ((-7.143968278295271e-19) * h[0] + (0.03057001063210009) * l[0]));
            s = t;
        }
        {
            const double pr = -0.002491772053764271 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024917720002122223) * x1_4 - pr) + (-0.0024917720002122223) * x2_4) + (-5.355204864623819e-11) * x1_4) + (-5.355204864623819e-11) * x2_4) + ((-2.560114479883333e-20) * h[4] + (-0.002491772053764271) * l[4]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.016741181407049766 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016741181258112192) * x1_1 - pr) + (0.016741181258112192) * x2_1) + (1.4893757407929975e-10) * x1_1) + (1.4893757407929975e-10) * x2_1) + ((-7.303624872847946e-19) * h[1] + (0.016741181407049766) * l[1]));
            s = t;
        }
        {
            const double pr = 0.06458003878966445 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064580038189888) * x1_3 - pr) + (0.064580038189888) * x2_3) + (5.997764507270631e-10) * x1_3) + (5.997764507270631e-10) * x2_3) + ((6.4920868146989335e-18) * h[3] + (0.06458003878966445) * l[3]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.016078695567585993 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016078695189207792) * x1_2 - pr) + (0.016078695189207792) * x2_2) + (3.783782002997338e-10) * x1_2) + (3.783782002997338e-10) * x2_2) + ((3.017310583869194e-19) * h[2] + (0.016078695567585993) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.06458003878966445 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064580038189888) * x1_1 - pr) + (0.064580038189888) * x2_1) + (5.997764507270631e-10) * x1_1) + (5.997764507270631e-10) * x2_1) + ((6.4920868146989335e-18) * h[1] + (0.06458003878966445) * l[1]));
            s = t;
        }
        {
            const double pr = 6.295351782085344 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.29535174369812) * x1_3 - pr) + (6.29535174369812) * x2_3) + (3.83872240661276e-08) * x1_3) + (3.83872240661276e-08) * x2_3) + ((-3.029656641824528e-16) * h[3] + (6.295351782085344) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = -0.002491772053764271 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024917720002122223) * x1_0 - pr) + (-0.0024917720002122223) * x2_0) + (-5.355204864623819e-11) * x1_0) + (-5.355204864623819e-11) * x2_0) + ((-2.560114479883333e-20) * h[0] + (-0.002491772053764271) * l[0]));
            s = t;
        }
        {
            const double pr = 0.1279602611223428 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12796026095747948) * x1_4 - pr) + (0.12796026095747948) * x2_4) + (1.6486331744225424e-10) * x1_4) + (1.6486331744225424e-10) * x2_4) + ((5.948204227545046e-18) * h[4] + (0.1279602611223428) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.12796576659811967 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.1279657632112503) * x1_5 - pr) + (0.1279657632112503) * x2_5) + (3.386869368293688e-09) * x1_5) + (3.386869368293688e-09) * x2_5) + ((-2.4438619190316813e-18) * h[5] + (0.12796576659811967) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p: R^T = Rx(phi)^T Ry(theta)^T Rz(psi)^T, then T^T p_2 through w = (sin(theta) p4 + p6) / cos(theta)) and nu = M^-1 p_b, each rounded once; the pitch check comes first */
static void remus100_analysis_dw_jt_minv_(const double eta[6], const double p[6], double pb[6], double nu[6])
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
        remus100_analysis_dw_sincos_(eta[3 + i], sv, cv);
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
            const double pr = 0.03057001063210009 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.03057001018896699) * x1_0 - pr) + (0.03057001018896699) * x2_0) + (4.4313309965904324e-10) * x1_0) + (4.4313309965904324e-10) * x2_0) + ((-7.143968278295271e-19) * h[0] + (0.03057001063210009) * l[0]));
            s = t;
        }
        {
            const double pr = -0.002491772053764271 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024917720002122223) * x1_4 - pr) + (-0.0024917720002122223) * x2_4) + (-5.355204864623819e-11) * x1_4) + (-5.355204864623819e-11) * x2_4) + ((-2.560114479883333e-20) * h[4] + (-0.002491772053764271) * l[4]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.016741181407049766 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016741181258112192) * x1_1 - pr) + (0.016741181258112192) * x2_1) + (1.4893757407929975e-10) * x1_1) + (1.4893757407929975e-10) * x2_1) + ((-7.303624872847946e-19) * h[1] + (0.016741181407049766) * l[1]));
            s = t;
        }
        {
            const double pr = 0.06458003878966445 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064580038189888) * x1_3 - pr) + (0.064580038189888) * x2_3) + (5.997764507270631e-10) * x1_3) + (5.997764507270631e-10) * x2_3) + ((6.4920868146989335e-18) * h[3] + (0.06458003878966445) * l[3]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.016078695567585993 * h[2];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.016078695189207792) * x1_2 - pr) + (0.016078695189207792) * x2_2) + (3.783782002997338e-10) * x1_2) + (3.783782002997338e-10) * x2_2) + ((3.017310583869194e-19) * h[2] + (0.016078695567585993) * l[2]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.06458003878966445 * h[1];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.064580038189888) * x1_1 - pr) + (0.064580038189888) * x2_1) + (5.997764507270631e-10) * x1_1) + (5.997764507270631e-10) * x2_1) + ((6.4920868146989335e-18) * h[1] + (0.06458003878966445) * l[1]));
            s = t;
        }
        {
            const double pr = 6.295351782085344 * h[3];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.29535174369812) * x1_3 - pr) + (6.29535174369812) * x2_3) + (3.83872240661276e-08) * x1_3) + (3.83872240661276e-08) * x2_3) + ((-3.029656641824528e-16) * h[3] + (6.295351782085344) * l[3]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = -0.002491772053764271 * h[0];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.0024917720002122223) * x1_0 - pr) + (-0.0024917720002122223) * x2_0) + (-5.355204864623819e-11) * x1_0) + (-5.355204864623819e-11) * x2_0) + ((-2.560114479883333e-20) * h[0] + (-0.002491772053764271) * l[0]));
            s = t;
        }
        {
            const double pr = 0.1279602611223428 * h[4];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.12796026095747948) * x1_4 - pr) + (0.12796026095747948) * x2_4) + (1.6486331744225424e-10) * x1_4) + (1.6486331744225424e-10) * x2_4) + ((5.948204227545046e-18) * h[4] + (0.1279602611223428) * l[4]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        double s = 0.0;
        double err = 0.0;
        {
            const double pr = 0.12796576659811967 * h[5];
            const double t = s + pr;
            const double z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.1279657632112503) * x1_5 - pr) + (0.1279657632112503) * x2_5) + (3.386869368293688e-09) * x1_5) + (3.386869368293688e-09) * x2_5) + ((-2.4438619190316813e-18) * h[5] + (0.12796576659811967) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

int remus100_J_inv(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t4;
        remus100_analysis_sincos_(phi, &t5, &t4);
        const double psi = eta[5];
        double t1;
        double t0;
        remus100_analysis_sincos_(psi, &t1, &t0);
        const double theta = eta[4];
        double t2;
        double cth;
        remus100_analysis_sincos_(theta, &t2, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_potential(const double eta[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        remus100_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double res[1];
        res[0] = -6.2664*cos_phi*cos_theta;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_M_eta(const double eta[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t3;
        double t7;
        remus100_analysis_sincos_(phi, &t3, &t7);
        const double psi = eta[5];
        double t4;
        double t0;
        remus100_analysis_sincos_(psi, &t4, &t0);
        const double theta = eta[4];
        double t6;
        double cth;
        remus100_analysis_sincos_(theta, &t6, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        const double t1 = cth*cth;
        const double t2 = 32.763802*t1;
        const double t5 = t3*t4;
        const double t8 = t0*t7;
        const double t9 = t6*t8;
        const double t10 = t5 + t9;
        const double t11 = 62.1941*t5;
        const double t12 = t11 + 62.1941*t9;
        const double t13 = t4*t7;
        const double t14 = t0*t3;
        const double t15 = t14*t6;
        const double t16 = t15 - t13;
        const double t17 = -62.1941*t13 + 62.1941*t15;
        const double t18 = t0*t2*t4;
        const double t19 = t5*t6;
        const double t20 = t19 + t8;
        const double t21 = -t14 + t4*t6*t7;
        const double t22 = 32.763802*cth*t6;
        const double t23 = -t0*t22;
        const double t24 = cth*t7;
        const double t25 = cth*t3;
        const double t26 = -0.63801*t15 + 0.63801*t4*t7;
        const double t27 = 0.63801*t8;
        const double t28 = cth*t27;
        const double t29 = 0.63801*t1;
        const double t30 = t14*t29;
        const double t31 = -62.1941*t14 + 62.1941*t4*t6*t7;
        const double t32 = 62.1941*t8 + t11*t6;
        const double t33 = -t22*t4;
        const double t34 = -t27 - 0.63801*t19;
        const double t35 = 0.63801*cth*t13;
        const double t36 = t29*t5;
        const double t37 = 62.1941*t24;
        const double t38 = 62.1941*t25;
        const double t39 = t6*t6;
        const double t40 = t3*t3;
        const double t41 = 62.1941*t1;
        const double t42 = t7*t7;
        const double t43 = -0.63801*t25;
        const double t44 = 0.63801*t6;
        const double t45 = -t44*t7;
        const double t46 = -0.1653923*t6;
        const double t47 = 0.0127602*t25*t7;
        double res[36];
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
        res[14] = 32.763802*t39 + t40*t41 + t41*t42;
        res[15] = t43;
        res[16] = t45;
        res[17] = 0.0;
        res[18] = t26;
        res[19] = t34;
        res[20] = t43;
        res[21] = 0.1653923;
        res[22] = 0.0;
        res[23] = t46;
        res[24] = t28;
        res[25] = t35;
        res[26] = t45;
        res[27] = 0.0;
        res[28] = 7.81459*t40 + 7.8273502*t42;
        res[29] = t47;
        res[30] = t30 + t16*t44;
        res[31] = t36 + t20*t44;
        res[32] = 0.0;
        res[33] = t46;
        res[34] = t47;
        res[35] = 0.1653923*t39 + 7.81459*t1*t42 + 7.8273502*t1*t40;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u) || !remus100_analysis_finite_(eta_dot, 3u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t6;
        remus100_analysis_sincos_(phi, &t5, &t6);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 29.430298*q;
        const double t17 = t16*t2;
        const double t18 = 29.430298*r;
        const double t19 = t18*t2;
        const double t20 = -t11;
        const double t21 = -t12;
        const double t22 = q*t21;
        const double t23 = -29.430298*t22 + 29.430298*r*t20;
        const double t24 = cth*cth;
        const double t25 = t18*t24;
        const double t26 = 0.63801*r;
        const double t27 = t2*t26;
        const double t28 = 0.63801*p;
        const double t29 = t27 + t21*t28;
        const double t30 = t5*t5*t5;
        const double t31 = 1.0/cth;
        const double t32 = t0*t26;
        const double t33 = t31*t32;
        const double t34 = t5*t5;
        const double t35 = 0.63801*q;
        const double t36 = t35*t6;
        const double t37 = t0*t31;
        const double t38 = -t30*t33 + t34*t36*t37;
        const double t39 = t5*t6;
        const double t40 = -t26 - t35*t39 + 0.63801*r*t34;
        const double t41 = 0.63801*t22 + t20*t40 - t2*t38;
        const double t42 = t6*t6;
        const double t43 = t35*t42;
        const double t44 = -t43 + 0.63801*r*t5*t6;
        const double t45 = t37*t5;
        const double t46 = -t28 - t33*t6 - t35*t45 - t26*t34*t37*t6 + 0.63801*q*t0*t31*t42*t5;
        const double t47 = t20*t44 - t2*t46;
        const double t48 = cth*t5;
        const double t49 = cth*t6;
        const double t50 = t16*t4;
        const double t51 = t18*t4;
        const double t52 = -t9;
        const double t53 = -t13*t16 + 29.430298*r*t52;
        const double t54 = t26*t4;
        const double t55 = t54 + t13*t28;
        const double t56 = t13*t35 + t40*t52 - t38*t4;
        const double t57 = t44*t52 - t4*t46;
        const double t58 = t16*t49;
        const double t59 = t58 - t18*t48;
        const double t60 = t0*t16;
        const double t61 = t0*t18;
        const double t62 = -t32 - t28*t49;
        const double t63 = t40*t48;
        const double t64 = -t63 + t0*t38 - t35*t49;
        const double t65 = t44*t5;
        const double t66 = t0*t46 - cth*t65;
        const double t67 = 0.1653923*q;
        const double t68 = t42*t67 - 0.1653923*r*t5*t6;
        const double t69 = -t68;
        const double t70 = t39*t67 - 0.1653923*r*t34;
        const double t71 = -t70;
        const double t72 = t65 - t40*t6;
        const double t73 = t46*t5 - t38*t6;
        const double t74 = t5*t68 - t6*t70;
        const double t75 = q*t37;
        const double t76 = 15.62918*t75*t6*t6*t6 - 15.62918*r*t42*t45;
        const double t77 = r*t37;
        const double t78 = t6*t77;
        const double t79 = -0.0127602*p - 0.0127602*t78 - 15.6419402*t34*t78 - 0.0127602*q*t45 + 15.6419402*q*t0*t31*t42*t5;
        const double t80 = t6*t79;
        const double t81 = -t80 + t5*t76;
        const double t82 = -15.6547004*t30*t77 + 15.6547004*t34*t6*t75;
        const double t83 = t5*t79 - t6*t82;
        const double t84 = -t35*t48 + 0.63801*p*t0;
        const double t85 = -t63 - t44*t49;
        const double t86 = -t32 - t38*t48 - t46*t49;
        const double t87 = -t48*t70 - t49*t68;
        const double t88 = t0*t68 - t49*t76 - cth*t5*t79;
        const double t89 = t0*t70 - cth*t80 - t48*t82;
        double res[36];
        res[0] = t12*t17 + t2*t23 - t11*t19;
        res[1] = t14*t17 + t23*t4 - t19*t9;
        res[2] = -t0*t23 - t10*t25 + 29.430298*q*t1*t24*t6;
        res[3] = t29;
        res[4] = t41*t6 - t47*t5;
        res[5] = t41*t48 + t47*t49 - t0*t29;
        res[6] = t12*t50 + t2*t53 - t11*t51;
        res[7] = t14*t50 + t4*t53 - t51*t9;
        res[8] = -t0*t53 - t25*t8 + 29.430298*q*t24*t3*t6;
        res[9] = t55;
        res[10] = t56*t6 - t5*t57;
        res[11] = t48*t56 + t49*t57 - t0*t55;
        res[12] = t11*t61 + t2*t59 - t12*t60;
        res[13] = t4*t59 + t61*t9 - t14*t60;
        res[14] = -t0*t58 - t0*t59 + 29.430298*cth*r*t0*t5;
        res[15] = t62;
        res[16] = t6*t64 - t5*t66;
        res[17] = t48*t64 + t49*t66 - t0*t62;
        res[18] = t27 - t12*t28;
        res[19] = t54 - t14*t28;
        res[20] = t62;
        res[21] = 0.0;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_C_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 32.763802*t2;
        const double t17 = -q*t16 + 62.1941*p*t12;
        const double t18 = 62.1941*p;
        const double t19 = r*t16 - t13*t18;
        const double t20 = 62.1941*q;
        const double t21 = 62.1941*r;
        const double t22 = t13*t20 - t12*t21;
        const double t23 = cth*t5;
        const double t24 = cth*t7;
        const double t25 = 62.1941*w;
        const double t26 = t12*t25;
        const double t27 = 62.1941*v;
        const double t28 = -t27;
        const double t29 = -t28 - 0.63801*p;
        const double t30 = -t26 + t13*t29;
        const double t31 = 0.63801*q;
        const double t32 = 32.763802*u;
        const double t33 = t31 + t32;
        const double t34 = -t33;
        const double t35 = t5*t5;
        const double t36 = 0.63801*r;
        const double t37 = t35*t36;
        const double t38 = t5*t7;
        const double t39 = -t37 + t31*t38;
        const double t40 = t5*t5*t5;
        const double t41 = 1.0/cth;
        const double t42 = t0*t36;
        const double t43 = t41*t42;
        const double t44 = t0*t41;
        const double t45 = t44*t7;
        const double t46 = t35*t45;
        const double t47 = t25 + t40*t43 - t31*t46;
        const double t48 = t12*t39 + t13*t34 + t2*t47;
        const double t49 = t7*t7;
        const double t50 = t31*t49;
        const double t51 = t36*t7;
        const double t52 = t33 + t50 - t5*t51;
        const double t53 = t44*t5;
        const double t54 = t28 + 1.27602*p + t31*t53 + t37*t45 + t43*t7 - t50*t53;
        const double t55 = t12*t52 + t2*t54;
        const double t56 = 32.763802*t4;
        const double t57 = -q*t56 + 62.1941*p*t10;
        const double t58 = t14*t20 - t10*t21;
        const double t59 = r*t56 - t14*t18;
        const double t60 = t10*t25;
        const double t61 = -t60 + t14*t29;
        const double t62 = t10*t39 + t14*t34 + t4*t47;
        const double t63 = t10*t52 + t4*t54;
        const double t64 = t20*t24 - t21*t23;
        const double t65 = 32.763802*t0;
        const double t66 = q*t65 + t18*t23;
        const double t67 = -r*t65 - t18*t24;
        const double t68 = t23*t25;
        const double t69 = t68 - cth*t29*t7;
        const double t70 = -t69;
        const double t71 = t24*t34;
        const double t72 = t71 + t23*t39 - t0*t47;
        const double t73 = t23*t52 - t0*t54;
        const double t74 = 7.81459*r;
        const double t75 = 0.1653923*q;
        const double t76 = t74 - t38*t75 + 0.1653923*r*t35;
        const double t77 = 7.8273502*q;
        const double t78 = t77 + 0.63801*u;
        const double t79 = -t78 - t49*t75 + 0.1653923*r*t5*t7;
        const double t80 = t32*t7;
        const double t81 = -t25*t7 - t29*t5;
        const double t82 = t51 - t34*t5;
        const double t83 = t7*t74;
        const double t84 = -t83 - t5*t78;
        const double t85 = 7.81459*q;
        const double t86 = -t44*t85*t7*t7*t7 + 7.81459*r*t0*t41*t49*t5;
        const double t87 = -0.63801*v;
        const double t88 = t53*t77;
        const double t89 = 7.8273502*r*t44*t7;
        const double t90 = t87 + t88 + t89 + 7.9927425*p + t35*t89 - t49*t88;
        const double t91 = t7*t90 - t5*t86;
        const double t92 = -t46*t77 + 7.8273502*r*t0*t40*t41;
        const double t93 = t53*t85;
        const double t94 = -t87 - t93 - 7.9799823*p - t44*t83 - t49*t93 + 7.81459*r*t0*t35*t41*t7;
        const double t95 = t7*t92 - t5*t94;
        const double t96 = t0*t27 + t23*t32;
        const double t97 = -t42 - t69;
        const double t98 = t71 + t23*t36 - t0*t25;
        const double t99 = -t23*t74 + cth*t7*t78;
        const double t100 = t23*t92 + t24*t94 - t0*t76;
        const double t101 = t23*t90 + t24*t86 - t0*t79;
        double res[36];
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
        res[21] = 0.0;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_D_eta(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u) || !remus100_analysis_finite_(eta_dot + 3, 1u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double psi_dot = eta_dot[5];
        const double t15 = cth*psi_dot;
        const double theta_dot = eta_dot[4];
        const double q = t15*t5 + t7*theta_dot;
        const double r = t15*t7 - t5*theta_dot;
        const double t16 = 6.22676*fabs(u) + 1.63819;
        const double t17 = cth*cth;
        const double t18 = t16*t17;
        const double t19 = 130.851*fabs(w) + 3.10971;
        const double t20 = 130.851*fabs(v) + 3.10971;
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
        const double t34 = -0.610826*t0;
        const double t35 = 19.3012*fabs(q) + 11.2056;
        const double t36 = 19.3012*fabs(r) + 7.81459;
        const double t37 = t26*t7;
        const double t38 = t35*t37 - t36*t37;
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
        res[21] = 0.610826;
        res[22] = 0.0;
        res[23] = t34;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t30*t36 + t32*t35;
        res[29] = t38;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t34;
        res[34] = t38;
        res[35] = 0.610826*t29 + t31*t35 + t33*t36;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_g_eta(const double eta[6], double out[6])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_zero_(out, 6u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 6u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cth;
        remus100_analysis_sincos_(theta, &sin_theta, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 6u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double res[6];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = 6.2664*cth*sin_phi;
        res[4] = 6.2664*cos_phi*sin_theta;
        res[5] = 0.0;
        if (!remus100_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 6u);
            return remus100_analysis_finite_(eta, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 6u);
    }
    return REMUS100_OK;
}

int remus100_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t16 = 0.319005*r;
        const double t17 = -t13;
        const double t18 = 0.319005*p;
        const double t19 = t16*t2 + t17*t18;
        const double t20 = 0.63801*t7;
        const double t21 = r*t20;
        const double t22 = 29.430298*u;
        const double t23 = t22*t5;
        const double t24 = -t21 - t23;
        const double t25 = -0.5*t12;
        const double t26 = q*t20;
        const double t27 = t26 - t22*t7;
        const double t28 = 0.5*t17;
        const double t29 = 0.63801*p;
        const double t30 = 29.430298*t5;
        const double t31 = t0/cth;
        const double t32 = t31*t5*t5;
        const double t33 = q*t32;
        const double t34 = t31*t5;
        const double t35 = 0.63801*t33 + t21*t34 + t29*t5 - t30*v - 29.430298*t7*w;
        const double t36 = 0.5*t2;
        const double t37 = t24*t25 + t27*t28 - t35*t36;
        const double t38 = -cth*p*t20 - cth*t30*w + 29.430298*cth*t7*v;
        const double t39 = -cth*t26 + 29.430298*cth*t7*u;
        const double t40 = -cth*t23 - t0*t29 + 0.63801*cth*q*t5;
        const double t41 = t25*t39 + t28*t40 - t36*t38;
        const double t42 = t14*t18 + t16*t4;
        const double t43 = 0.5*t14;
        const double t44 = -0.5*t10;
        const double t45 = 0.5*t4;
        const double t46 = t24*t44 + t27*t43 - t35*t45;
        const double t47 = t39*t44 + t40*t43 - t38*t45;
        const double t48 = cth*t7;
        const double t49 = t0*t16 + t18*t48;
        const double t50 = 0.5*t7;
        const double t51 = cth*t50;
        const double t52 = 0.5*t5;
        const double t53 = cth*t52;
        const double t54 = t24*t53 + t27*t51 - 0.5*t0*t35;
        const double t55 = t39*t53 + t40*t51 - 0.5*t0*t38;
        const double t56 = q*t5;
        const double t57 = r*t7;
        const double t58 = 0.319005*u;
        const double t59 = 0.63801*u;
        const double t60 = -t59 - 0.0127602*q;
        const double t61 = 0.08907625*t57 + 0.08269615*t56 + t5*t58 + t52*t60;
        const double t62 = t48*t58 + t51*t60 - 0.0063801*cth*r*t5;
        const double t63 = t20*v;
        const double t64 = t5*t59;
        const double t65 = 0.1653923*p;
        const double t66 = t31*t7;
        const double t67 = t51*(-t63 + t64*t66 + t65*t7 + 15.6419402*t56*t66 + 15.62918*r*t31*t7*t7) + t53*(15.6547004*t33 + t20*w + t32*t59 + t5*t65 + 15.6419402*t34*t57) - t50*(-cth*t63 + 0.63801*cth*t5*w) - 0.5*t0*(t64 + 0.1653923*t56 + 0.1653923*t57);
        double res[36];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        res[3] = t19;
        res[4] = t37;
        res[5] = t41;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 0.0;
        res[9] = t42;
        res[10] = t46;
        res[11] = t47;
        res[12] = 0.0;
        res[13] = 0.0;
        res[14] = 0.0;
        res[15] = -t49;
        res[16] = -t54;
        res[17] = -t55;
        res[18] = -t19;
        res[19] = -t42;
        res[20] = t49;
        res[21] = 0.0;
        res[22] = -t61;
        res[23] = t62;
        res[24] = -t37;
        res[25] = -t46;
        res[26] = t54;
        res[27] = t61;
        res[28] = 0.0;
        res[29] = t67;
        res[30] = -t41;
        res[31] = -t47;
        res[32] = t55;
        res[33] = -t62;
        res[34] = -t67;
        res[35] = 0.0;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_S_L_alt(const double eta[6], const double eta_dot[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t5;
        double t7;
        remus100_analysis_sincos_(phi, &t5, &t7);
        const double psi = eta[5];
        double t3;
        double t1;
        remus100_analysis_sincos_(psi, &t3, &t1);
        const double theta = eta[4];
        double t0;
        double cth;
        remus100_analysis_sincos_(theta, &t0, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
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
        const double t21 = 16.381901*t4;
        const double t22 = r*t11 - q*t18;
        const double t23 = 62.1941*t16 + 62.1941*t9;
        const double t24 = q*t4 - p*t11;
        const double t25 = r*t2;
        const double t26 = -t25 + p*t17;
        const double t27 = 31.09705*t10 + 31.09705*t8;
        const double t28 = q*t2 - p*t15;
        const double t29 = -31.09705*t13 + 31.09705*t0*t3*t7;
        const double t30 = -62.1941*t12 + 62.1941*t14;
        const double t31 = r*t4;
        const double t32 = -t31 + p*t18;
        const double t33 = t20*t21 + t26*t27 + t28*t29 - 0.5*t23*t24 - 0.5*t30*t32 - 16.381901*cth*t1*t22;
        const double t34 = q*t7;
        const double t35 = -cth*t34 + cth*r*t5;
        const double t36 = r*t0;
        const double t37 = cth*p;
        const double t38 = t37*t7;
        const double t39 = t36 + t38;
        const double t40 = cth*t5;
        const double t41 = 31.09705*t40;
        const double t42 = cth*t7;
        const double t43 = 31.09705*t42;
        const double t44 = -q*t0 - t37*t5;
        const double t45 = 16.381901*t0;
        const double t46 = t20*t45 + 0.5*t23*t44 + 0.5*t30*t39 - t26*t41 - t28*t43 + 16.381901*t2*t35;
        const double t47 = 62.1941*w;
        const double t48 = t15*t47;
        const double t49 = -62.1941*v + 0.63801*p;
        const double t50 = -t49;
        const double t51 = t48 - t17*t50;
        const double t52 = 0.319005*t25 - 0.319005*p*t17;
        const double t53 = 0.63801*q + 32.763802*u;
        const double t54 = -t53;
        const double t55 = t17*t54 + t2*t47;
        const double t56 = 0.319005*t7;
        const double t57 = t20*t56;
        const double t58 = t15*t53 + t2*t49;
        const double t59 = t5*t5;
        const double t60 = r*t5;
        const double t61 = t34 - t60;
        const double t62 = t0/cth;
        const double t63 = t61*t62;
        const double t64 = t5*t7;
        const double t65 = t63*t64;
        const double t66 = r*t7;
        const double t67 = p + t62*(t66 + q*t5);
        const double t68 = t67 - t65;
        const double t69 = -t5*t68 - t59*t63*t7;
        const double t70 = 0.319005*t2;
        const double t71 = t69*t70;
        const double t72 = 0.319005*t0;
        const double t73 = t26*t72;
        const double t74 = 0.319005*t40;
        const double t75 = t20*t74;
        const double t76 = cth*t61;
        const double t77 = t59*t76;
        const double t78 = t7*t7;
        const double t79 = t76*t78;
        const double t80 = -t77 - t79;
        const double t81 = 0.5*t80;
        const double t82 = t81*(-0.63801*t14 + 0.63801*t3*t7);
        const double t83 = t0*t61;
        const double t84 = t42*t68 - t83*t5*t5*t5;
        const double t85 = t70*t84;
        const double t86 = t21*t35 + t22*t45 + t27*t39 + t29*t44 - t24*t43 - t32*t41;
        const double t87 = t11*t47;
        const double t88 = t87 - t18*t50;
        const double t89 = 0.319005*t31 - 0.319005*p*t18;
        const double t90 = t18*t54 + t4*t47;
        const double t91 = t22*t56;
        const double t92 = t11*t53 + t4*t49;
        const double t93 = 0.319005*t4;
        const double t94 = t69*t93;
        const double t95 = t32*t72;
        const double t96 = t22*t74;
        const double t97 = t81*(-0.63801*t10 - 0.63801*t8);
        const double t98 = t84*t93;
        const double t99 = t40*t47;
        const double t100 = -t99 + 0.319005*t36 + 0.319005*t38;
        const double t101 = t40*t53 - t0*t49;
        const double t102 = t42*t54 - t0*t47;
        const double t103 = t35*t56 + t69*t72;
        const double t104 = -t99 + cth*t50*t7;
        const double t105 = t0*t104;
        const double t106 = t35*t74 + t39*t72 + t72*t84 + t74*t80;
        const double t107 = 7.81459*t66;
        const double t108 = 0.63801*u + 7.8273502*q;
        const double t109 = -t108;
        const double t110 = 7.81459*cth*t60;
        const double t111 = 0.08269615*t77;
        const double t112 = 0.08269615*t79;
        const double t113 = -t47*t7 - t5*t50;
        const double t114 = t53*t7;
        const double t115 = t5*t54;
        const double t116 = cth*t59;
        const double t117 = -t107 - t108*t5;
        const double t118 = -0.63801*v + 0.1653923*p;
        const double t119 = -t118;
        const double t120 = -t65 - t67;
        const double t121 = -3.9136751*t7*t84 + 3.907295*t42*(t120*t7 + t5*t63*t78) + 3.907295*t5*(t120*t40 - t83*t7*t7*t7) + 3.9136751*t40*t69;
        const double t122 = -7.81459*t36 + t119*t42;
        const double t123 = t118*t40 - t0*t109;
        double res[36];
        res[0] = 0.0;
        res[1] = -t33;
        res[2] = t46;
        res[3] = -t51 - t52;
        res[4] = t71 - t57 + t55*t7 - t5*t58;
        res[5] = t82 + t85 - t73 - t75 + t0*t51 + t40*t55 + t42*t58;
        res[6] = t33;
        res[7] = 0.0;
        res[8] = t86;
        res[9] = -t88 - t89;
        res[10] = t94 - t91 + t7*t90 - t5*t92;
        res[11] = t97 + t98 - t95 - t96 + t0*t88 + t40*t90 + t42*t92;
        res[12] = -t46;
        res[13] = -t86;
        res[14] = 0.0;
        res[15] = t100 + t42*t50;
        res[16] = -t103 + t102*t7 - t101*t5;
        res[17] = -t105 - t106 + cth*t101*t7 + cth*t102*t5;
        res[18] = t48 + t52 + t17*t49;
        res[19] = t87 + t89 + t18*t49;
        res[20] = -t100 + cth*t49*t7;
        res[21] = 0.0;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(eta_dot, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_L(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        remus100_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        remus100_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        remus100_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t19 = r*t1;
        const double t20 = 6.22676*fabs(u) + 1.63819;
        const double t21 = cth*cth;
        const double t22 = t20*t21;
        const double t23 = 130.851*fabs(w) + 3.10971;
        const double t24 = 130.851*fabs(v) + 3.10971;
        const double t25 = t23*t7;
        const double t26 = t10*t24;
        const double t27 = t11*t26 + t13*t25 + t0*t2*t22;
        const double t28 = cth*t0;
        const double t29 = t20*t4;
        const double t30 = t14*t26 + t15*t25 - t28*t29;
        const double t31 = 62.1941*w;
        const double t32 = t10*t31;
        const double t33 = -62.1941*v + 0.63801*p_;
        const double t34 = -t33;
        const double t35 = t32 - t34*t7;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_n3 = p[2];
        const double t36 = p_n1*t7 + p_n2*t13 + p_n3*t15;
        const double t37 = p_n1*t10 + p_n2*t11 + p_n3*t14;
        const double t38 = t37*t7 - t10*t36;
        const double t39 = 0.63801*q + 32.763802*u;
        const double t40 = t10*t39 + t28*t33;
        const double t41 = -t39;
        const double t42 = t28*t31 + t41*t7;
        const double t43 = cth*t2;
        const double t44 = p_n1*t28 + p_n2*t43 - p_n3*t4;
        const double t45 = t4*t44;
        const double t46 = cth*t36;
        const double t47 = cth*t37;
        const double t48 = t46*t6 + t47*t9 - t0*t45;
        const double t49 = cth*t44;
        const double t50 = t2*t49;
        const double t51 = t12*t36;
        const double t52 = -t11;
        const double t53 = t37*t52;
        const double t54 = -t29*t43 + t11*t14*t24 + t13*t15*t23;
        const double t55 = t11*t31;
        const double t56 = t55 - t13*t34;
        const double t57 = t13*t37 + t36*t52;
        const double t58 = t11*t39 + t33*t43;
        const double t59 = t13*t41 + t31*t43;
        const double t60 = t3*t47 + t46*t8 - t2*t45;
        const double t61 = t0*t49 + t10*t37 + t36*t7;
        const double t62 = t1*t1;
        const double t63 = t5*t5;
        const double t64 = t14*t31;
        const double t65 = t64 - cth*t34*t5;
        const double t66 = t15*t37 - t14*t36;
        const double t67 = t15*t41 - t31*t4;
        const double t68 = t14*t39 - t33*t4;
        const double t69 = t49 + t1*t37*t4 + t36*t4*t5;
        const double t70 = -t65;
        const double t71 = t14*t67 + t15*t68 - t4*t70;
        const double t72 = 7.81459*r;
        const double t73 = t5*t72;
        const double t74 = 0.63801*u + 7.8273502*q;
        const double t75 = -t74;
        const double p_n4 = p[3];
        const double t76 = p_n4*t4;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t77 = p_n5*t5 + p_n6*t17 + t17*t76;
        const double t78 = t1*t77;
        const double t79 = p_n6*t18 + t18*t76 - p_n5*t1;
        const double t80 = t5*t79;
        const double t81 = 7.81459*cth*t19;
        const double t82 = 0.610826*t4;
        const double t83 = t15*t77 - t14*t79;
        const double t84 = -t1*t34 - t31*t5;
        const double t85 = t39*t5;
        const double t86 = t1*t41;
        const double t87 = t73 + t1*t74;
        const double t88 = -0.63801*v + 0.1653923*p_;
        const double t89 = -t88;
        const double t90 = 19.3012*fabs(q) + 11.2056;
        const double t91 = t5*t90 - t1*t89;
        const double t92 = 19.3012*fabs(r) + 7.81459;
        const double t93 = t5*t88 - t1*t92;
        const double t94 = cth*p_n4 + t4*t78 + t4*t80;
        const double t95 = t81 + t82 - cth*t5*t74;
        const double t96 = t14*t90 + t15*t89 - t4*t72;
        const double t97 = t14*t88 + t15*t92 - t4*t75;
        double res[36];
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
        res[21] = 0.610826;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_E(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        remus100_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        remus100_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        remus100_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t23 = cth*t0;
        const double t24 = 62.1941*t23;
        const double t25 = -q*t24 + 62.1941*p_*t9;
        const double t26 = 62.1941*p_;
        const double t27 = r*t24 - t26*t7;
        const double t28 = 32.763802*q;
        const double t29 = r*t9;
        const double t30 = -32.763802*t29 + t28*t7;
        const double t31 = cth*t30;
        const double t32 = 0.63801*r;
        const double t33 = p_b3*t9;
        const double t34 = 0.63801*p_;
        const double t35 = p_b2 + t34;
        const double t36 = -t33 + t35*t7 - t23*t32;
        const double t37 = p_b1*t9 - p_b2*t23;
        const double t38 = -p_b1 + 0.63801*q;
        const double t39 = -0.63801*t29 + p_b3*t23 + t38*t7;
        const double t40 = cth*t2;
        const double t41 = 62.1941*t40;
        const double t42 = -q*t41 + 62.1941*p_*t10;
        const double t43 = r*t10;
        const double t44 = -32.763802*t43 + t11*t28;
        const double t45 = r*t41 - t11*t26;
        const double t46 = p_b3*t10;
        const double t47 = -t46 + t11*t35 - t32*t40;
        const double t48 = p_b1*t10 - p_b2*t40;
        const double t49 = -0.63801*t43 + p_b3*t40 + t11*t38;
        const double t50 = 32.763802*cth;
        const double t51 = t21*t50 - t22*t50;
        const double t52 = 62.1941*t4;
        const double t53 = q*t52 + t12*t26;
        const double t54 = -r*t52 - t13*t26;
        const double t55 = -p_b3*t12;
        const double t56 = t55 + t13*t35 + t32*t4;
        const double t57 = p_b1*t12 + p_b2*t4;
        const double t58 = p_b3*t4;
        const double t59 = -t58 - 0.63801*cth*t22 + cth*t38*t5;
        const double t60 = t13*t57;
        const double t61 = p_b1*t5;
        const double t62 = t1*t1;
        const double t63 = -0.63801*t1*t21 + 0.63801*r*t62;
        const double t64 = t5*t5;
        const double t65 = 0.63801*q;
        const double t66 = -p_b1 - t64*t65 + 0.63801*r*t1*t5;
        const double t67 = t5*t63 - t1*t66;
        const double t68 = t18*t1*t1*t1;
        const double t69 = -p_b3 - 0.63801*t4*t68 + 0.63801*q*t14*t4*t5*t62;
        const double t70 = 0.63801*t20;
        const double t71 = p_b2 - t34 - t70 - t62*t70 - t15*t4*t65 + 0.63801*q*t1*t14*t4*t64;
        const double t72 = t5*t69 - t1*t71;
        const double t73 = p_b5 - 0.1653923*t22*t5 + 0.1653923*q*t64;
        const double t74 = -p_b6 - 0.1653923*r*t62 + 0.1653923*q*t1*t5;
        const double t75 = t5*t74 - t1*t73;
        const double t76 = 7.81459*t14*t4;
        const double t77 = q*t76*t5*t5*t5 - t22*t64*t76;
        const double t78 = 7.81459*t17;
        const double t79 = 7.81459*t20;
        const double t80 = p_b4 + t78 + t79 + 7.81459*p_ + t64*t78 - t62*t79;
        const double t81 = t5*t80 - t1*t77;
        const double t82 = 7.8273502*t4;
        const double t83 = -t68*t82 + t14*t21*t62*t82;
        const double t84 = 7.8273502*t20;
        const double t85 = -p_b4 - t84 - 7.8273502*p_ - 7.8273502*t17 - t62*t84 + 7.8273502*q*t1*t14*t4*t64;
        const double t86 = t5*t83 - t1*t85;
        const double t87 = -t58 + t12*t63 + t13*t66;
        const double t88 = t12*t69 + t13*t71;
        const double t89 = t12*t74 + t13*t73;
        const double t90 = p_b5*t4 + t12*t80 + t13*t77;
        const double t91 = t12*t83 + t13*t85 - p_b6*t4;
        double res[36];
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
        res[21] = 0.0;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_S_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        remus100_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        remus100_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        remus100_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t18 = t14*t5;
        const double t19 = r*t18;
        const double t20 = t19*t4;
        const double t21 = q*t5;
        const double t22 = r*t1;
        const double t23 = 47.478951*q;
        const double t24 = cth*t0;
        const double t25 = -t23*t24 + 62.1941*p_*t9;
        const double t26 = 47.478951*r;
        const double t27 = 62.1941*p_;
        const double t28 = t24*t26 - t27*t7;
        const double t29 = t23*t7 - t26*t9;
        const double t30 = cth*t29;
        const double t31 = 0.319005*p_;
        const double t32 = p_b2 + t31;
        const double t33 = 0.319005*r;
        const double t34 = p_b3*t9 + t24*t33;
        const double t35 = -t34 + t32*t7;
        const double t36 = p_b1 - 0.319005*q;
        const double t37 = -t36;
        const double t38 = t33*t4;
        const double t39 = t1*t1;
        const double t40 = p_b3 + t14*t38*t1*t1*t1 - 0.319005*t14*t21*t39*t4;
        const double t41 = t33*t39;
        const double t42 = t33 + t41 - 0.319005*q*t1*t5;
        const double t43 = -t42;
        const double t44 = t24*t40 + t37*t7 + t43*t9;
        const double t45 = t5*t5;
        const double t46 = 0.319005*q;
        const double t47 = t45*t46;
        const double t48 = p_b1 + t47 - 0.319005*t22*t5;
        const double t49 = t15*t4;
        const double t50 = t31 - p_b2 + t18*t38 + t46*t49 - t47*t49 + t18*t4*t41;
        const double t51 = t24*t50 + t48*t9;
        const double t52 = cth*t2;
        const double t53 = -t23*t52 + 62.1941*p_*t10;
        const double t54 = t11*t23 - t10*t26;
        const double t55 = t26*t52 - t11*t27;
        const double t56 = p_b3*t10 + t33*t52;
        const double t57 = -t56 + t11*t32;
        const double t58 = t10*t43 + t11*t37 + t40*t52;
        const double t59 = t10*t48 + t50*t52;
        const double t60 = 47.478951*cth;
        const double t61 = t21*t60 - t22*t60;
        const double t62 = t12*t27 + t23*t4;
        const double t63 = -t13*t27 - t26*t4;
        const double t64 = p_b3*t12;
        const double t65 = t38 - t64 + t13*t32;
        const double t66 = t12*t43 + t13*t37 - t4*t40;
        const double t67 = t12*t48 - t4*t50;
        const double t68 = -t32;
        const double t69 = -t38;
        const double t70 = p_b6 - 0.08269615*t1*t21 + 0.08269615*r*t39;
        const double t71 = p_b5 + 0.08269615*q*t45 - 0.08269615*r*t1*t5;
        const double t72 = -t71;
        const double t73 = t36*t5;
        const double t74 = -t48;
        const double t75 = t42*t5 - t1*t74;
        const double t76 = -t40;
        const double t77 = -t50;
        const double t78 = t5*t76 - t1*t77;
        const double t79 = -t70;
        const double t80 = t5*t79 - t1*t71;
        const double t81 = p_b4 + 7.8209701*p_ + 7.8209701*t17 + 7.8209701*t20 - 0.0063801*t17*t45 + 0.0063801*t20*t39;
        const double t82 = t1*t5;
        const double t83 = -t81;
        const double t84 = t12*t36 - t4*t68;
        const double t85 = t12*t42 + t13*t74 - p_b3*t4;
        const double t86 = t69 + t12*t76 + t13*t77;
        const double t87 = t12*t79 + t13*t71;
        const double t88 = t13*t83 - t4*t70;
        const double t89 = t12*t81 - t4*t72;
        double res[36];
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
        res[21] = 0.0;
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
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_D_H(const double eta[6], const double p[6], double out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t1;
        double t5;
        remus100_analysis_sincos_(phi, &t1, &t5);
        const double psi = eta[5];
        double t2;
        double t0;
        remus100_analysis_sincos_(psi, &t2, &t0);
        const double theta = eta[4];
        double t4;
        double cth;
        remus100_analysis_sincos_(theta, &t4, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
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
        const double t14 = 6.22676*fabs(u) + 1.63819;
        const double t15 = cth*cth;
        const double t16 = t14*t15;
        const double t17 = 130.851*fabs(w) + 3.10971;
        const double t18 = 130.851*fabs(v) + 3.10971;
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
        const double t30 = -0.610826*t4;
        const double t31 = 19.3012*fabs(q) + 11.2056;
        const double t32 = 19.3012*fabs(r) + 7.81459;
        const double t33 = t12*t5;
        const double t34 = t31*t33 - t32*t33;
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
        res[21] = 0.610826;
        res[22] = 0.0;
        res[23] = t30;
        res[24] = 0.0;
        res[25] = 0.0;
        res[26] = 0.0;
        res[27] = 0.0;
        res[28] = t26*t32 + t28*t31;
        res[29] = t34;
        res[30] = 0.0;
        res[31] = 0.0;
        res[32] = 0.0;
        res[33] = t30;
        res[34] = t34;
        res[35] = 0.610826*t25 + t27*t31 + t29*t32;
        if (!remus100_analysis_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 36u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 36u);
    }
    return REMUS100_OK;
}

int remus100_H_body(const double eta[6], const double p_b[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cos_theta;
        remus100_analysis_sincos_(theta, &sin_theta, &cos_theta);
        double nu_dw[6];
        remus100_analysis_dw_minv_(p_b, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double w = nu_dw[2];
        const double p = nu_dw[3];
        const double q = nu_dw[4];
        const double r = nu_dw[5];
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        const double p_b4 = p_b[3];
        const double p_b5 = p_b[4];
        const double p_b6 = p_b[5];
        res[0] = 0.5*p*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 6.2664*cos_phi*cos_theta;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p_b, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_H_inertial(const double eta[6], const double p[6], double out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double sin_phi;
        double cos_phi;
        remus100_analysis_sincos_(phi, &sin_phi, &cos_phi);
        const double theta = eta[4];
        double sin_theta;
        double cth;
        remus100_analysis_sincos_(theta, &sin_theta, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        res[0] = 0.5*p_*p_b4 + 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*w + 0.5*p_b5*q + 0.5*p_b6*r - 6.2664*cos_phi*cth;
        if (!remus100_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 1u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 1u);
    }
    return REMUS100_OK;
}

int remus100_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        remus100_analysis_zero_(out, 12u);
        return REMUS100_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!remus100_analysis_finite_(eta, 6u)) {
        remus100_analysis_zero_(out, 12u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const double phi = eta[3];
        double t2;
        double t6;
        remus100_analysis_sincos_(phi, &t2, &t6);
        const double psi = eta[5];
        double t3;
        double t0;
        remus100_analysis_sincos_(psi, &t3, &t0);
        const double theta = eta[4];
        double t5;
        double cth;
        remus100_analysis_sincos_(theta, &t5, &cth);
        if (!(fabs(cth) >= REMUS100_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_zero_(out, 12u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) && remus100_analysis_finite_(tau, 6u) ? REMUS100_ERR_SINGULAR : REMUS100_ERR_NONFINITE;
        }
        double pb_dw[6];
        double nu_dw[6];
        remus100_analysis_dw_jt_minv_(eta, p, pb_dw, nu_dw);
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
        const double t22 = r*t2;
        const double theta_dot = -t22 + q*t6;
        const double psi_dot = t19 + t21;
        const double t23 = 6.22676*fabs(u) + 1.63819;
        const double t24 = cth*cth;
        const double t25 = t23*t24;
        const double t26 = 130.851*fabs(w) + 3.10971;
        const double t27 = 130.851*fabs(v) + 3.10971;
        const double t28 = cth*t0;
        const double t29 = t23*t5;
        const double t30 = t26*t8;
        const double t31 = t11*t27;
        const double t32 = t15*t31 + t16*t30 - t28*t29;
        const double t33 = t12*t31 + t14*t30 + t0*t25*t3;
        const double t34 = 62.1941*w;
        const double t35 = t11*t34;
        const double t36 = -62.1941*v + 0.63801*p_;
        const double t37 = -t36;
        const double t38 = t35 - t37*t8;
        const double t39 = -t11;
        const double p_n3 = p[2];
        const double t40 = cth*p_n3;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t41 = p_n1*t8 + p_n2*t14 + t40*t6;
        const double t42 = t2*t40;
        const double t43 = t42 + p_n1*t11 + p_n2*t12;
        const double t44 = t39*t41 + t43*t8;
        const double t45 = 0.63801*q + 32.763802*u;
        const double t46 = t11*t45 + t28*t36;
        const double t47 = -t45;
        const double t48 = t28*t34 + t47*t8;
        const double t49 = p_n3*t5;
        const double t50 = cth*t3;
        const double t51 = -t49 + p_n1*t28 + p_n2*t50;
        const double t52 = t5*t51;
        const double t53 = cth*t41;
        const double t54 = cth*t43;
        const double t55 = t10*t54 + t53*t7 - t0*t52;
        const double t56 = cth*t51;
        const double t57 = t3*t56;
        const double t58 = t13*t41;
        const double t59 = -t12;
        const double t60 = t43*t59;
        const double t61 = -t29*t50 + t12*t15*t27 + t14*t16*t26;
        const double t62 = t12*t34;
        const double t63 = t62 - t14*t37;
        const double t64 = t14*t43 + t41*t59;
        const double t65 = t12*t45 + t36*t50;
        const double t66 = t14*t47 + t34*t50;
        const double t67 = t4*t54 + t53*t9 - t3*t52;
        const double t68 = t0*t56 + t11*t43 + t41*t8;
        const double t69 = t5*t5;
        const double t70 = t2*t2;
        const double t71 = t6*t6;
        const double t72 = t16*t47 - t34*t5;
        const double t73 = t15*t34;
        const double t74 = t73 - cth*t37*t6;
        const double t75 = -t74;
        const double t76 = t15*t45 - t36*t5;
        const double t77 = t15*t72 + t16*t76 - t5*t75;
        const double t78 = t16*t43 - t15*t41;
        const double t79 = t5*t6;
        const double t80 = t2*t5;
        const double t81 = t56 + t41*t79 + t43*t80;
        const double p_n4 = p[3];
        const double t82 = p_n4*t5;
        const double p_n5 = p[4];
        const double p_n6 = p[5];
        const double t83 = p_n6*t20 + t20*t82 - p_n5*t2;
        const double t84 = p_n5*t6 + p_n6*t18 + t18*t82;
        const double t85 = 7.81459*r;
        const double t86 = t6*t85;
        const double t87 = 0.63801*u + 7.8273502*q;
        const double t88 = -t87;
        const double t89 = t2*t84;
        const double t90 = t6*t83;
        const double t91 = 7.81459*cth*t22;
        const double t92 = 0.610826*t5;
        const double t93 = t16*t84 - t15*t83;
        const double t94 = cth*p_n1;
        const double t95 = cth*p_n2;
        const double t96 = 1.0/t24;
        const double t97 = p_n6*t96;
        const double t98 = p_n4*(t69*t96 + 1.0);
        const double t99 = -0.63801*v + 0.1653923*p_;
        const double t100 = -t99;
        const double t101 = 19.3012*fabs(q) + 11.2056;
        const double t102 = t101*t6 - t100*t2;
        const double t103 = 19.3012*fabs(r) + 7.81459;
        const double t104 = t6*t99 - t103*t2;
        const double t105 = t86 + t2*t87;
        const double t106 = cth*p_n4 + t5*t89 + t5*t90;
        const double t107 = -t2*t37 - t34*t6;
        const double t108 = t45*t6;
        const double t109 = t2*t47;
        const double t110 = t91 + t92 - cth*t6*t87;
        const double t111 = t100*t16 + t101*t15 - t5*t85;
        const double t112 = t103*t16 + t15*t99 - t5*t88;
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
        res[6] = t11*tau2 + t8*tau3 - phi_dot*(-t38 - t44) - psi_dot*(t57 - t58 - t60 + t15*t48 + t16*t46 + t38*t5) - t32*z_dot - t33*y_dot - theta_dot*(-t55 + t48*t6 - t2*t46) - x_dot*(t25*t0*t0 + t26*t8*t8 + t27*t11*t11) + cth*t0*tau1;
        res[7] = t12*tau2 + t14*tau3 - phi_dot*(-t63 - t64) - psi_dot*(-t68 + t5*t63 + cth*t2*t66 + cth*t6*t65) - t33*x_dot - t61*z_dot - theta_dot*(-t67 + t6*t66 - t2*t65) - y_dot*(t25*t3*t3 + t26*t14*t14 + t27*t12*t12) + cth*t3*tau1;
        res[8] = -phi_dot*(-t74 - t78) - psi_dot*t77 - t32*x_dot - t5*tau1 - t61*y_dot - theta_dot*(t81 + t6*t72 - t2*t76) - z_dot*(t23*t69 + t24*t26*t71 + t24*t27*t70) + cth*t2*tau2 + cth*t6*tau3;
        const double tau4 = tau[3];
        res[9] = tau4 - 0.610826*phi_dot - 6.2664*t15 + r*t84 - psi_dot*(t91 + t93 - t92 + t16*t88) - q*t83 - t41*v - theta_dot*(t86 - t89 - t90 - t2*t88) - w*(-t42 + p_n1*t39 + p_n2*t59) - x_dot*(t35 + t44 + t36*t8) - y_dot*(t62 + t64 + t14*t36) - z_dot*(t73 + t78 + t16*t36);
        const double tau5 = tau[4];
        const double tau6 = tau[5];
        res[10] = -6.2664*t79 + t6*tau5 - phi_dot*(t89 + t90 - t105) - psi_dot*(-t106 + t105*t5 + cth*t102*t2 + cth*t104*t6) - q*(t2*t98 + t80*t97) - r*(t6*t98 + t79*t97) - t2*tau6 - theta_dot*(t102*t6 - t104*t2) - u*(-t40 - p_n1*t0*t5 - p_n2*t3*t5) - v*(t10*t94 + t4*t95 - t2*t49) - w*(t7*t94 + t9*t95 - t49*t6) - x_dot*(t55 + t107*t28 + t108*t8 - t109*t11) - y_dot*(t67 + t107*t50 + t108*t14 - t109*t12) - z_dot*(-t81 - t107*t5 + cth*t45*t71 - cth*t47*t70);
        res[11] = -phi_dot*(-t110 - t93) - psi_dot*(t110*t5 + t111*t15 + t112*t16) - t5*tau4 - t77*z_dot - theta_dot*(t106 + t111*t6 - t112*t2) - u*(-p_n1*t50 + cth*p_n2*t0) - v*(p_n1*t59 + p_n2*t11) - w*(p_n1*t13 + p_n2*t8) - x_dot*(t58 + t60 - t57 + t11*t72 + t28*t75 + t76*t8) - y_dot*(t68 + t12*t72 + t14*t76 + t50*t75) + cth*t2*tau5 + cth*t6*tau6;
        if (!remus100_analysis_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            remus100_analysis_zero_(out, 12u);
            return remus100_analysis_finite_(eta, 6u) && remus100_analysis_finite_(p, 6u) && remus100_analysis_finite_(tau, 6u) ? REMUS100_ERR_RANGE : REMUS100_ERR_NONFINITE;
        }
        remus100_analysis_copy_(out, res, 12u);
    }
    return REMUS100_OK;
}
