/*
 * open_frame_uuv_analysis.c: open_frame_uuv (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: open_frame_uuv_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "open_frame_uuv_analysis.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

static void open_frame_uuv_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static void open_frame_uuv_analysis_copy_(double *out, const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int open_frame_uuv_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}
/*
 * Double-word arithmetic (docs/codegen.md, "Extended precision"): a value is the unevaluated sum hi + lo
 * of two doubles, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain double.
 * Products are split by masking the low bits of the significand (no multiplication, so a fused
 * multiply-add cannot change the split, and nothing overflows in it).
 */
typedef struct {
    double hi;
    double lo;
} open_frame_uuv_analysis_dw_t;

static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_(const double hi, const double lo)
{
    open_frame_uuv_analysis_dw_t r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

/* a + b exactly, as s + e (Knuth's TwoSum) */
static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_two_sum_(const double a, const double b)
{
    const double s = a + b;
    const double z = s - a;
    return open_frame_uuv_analysis_dw_(s, (a - (s - z)) + (b - z));
}

/* a with the low 27 bits of its significand cleared: at most 26 significant bits */
static double open_frame_uuv_analysis_dw_high_(double a)
{
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    bits &= UINT64_C(0xFFFFFFFFF8000000);
    memcpy(&a, &bits, sizeof bits);
    return a;
}


/* a + b as s + e, for |a| >= |b| or a = 0 (Dekker's FastTwoSum): the renormalisation */
static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_fast_(const double a, const double b)
{
    const double s = a + b;
    return open_frame_uuv_analysis_dw_(s, b - (s - a));
}

/* a b as p + e, e within 2^-104 |a b| of the exact error (Dekker's TwoProduct) */
static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_two_prod_(const double a, const double b)
{
    const double a1 = open_frame_uuv_analysis_dw_high_(a);
    const double a2 = a - a1;
    const double b1 = open_frame_uuv_analysis_dw_high_(b);
    const double b2 = b - b1;
    const double p = a * b;
    return open_frame_uuv_analysis_dw_(p, (((a1 * b1 - p) + a1 * b2) + a2 * b1) + a2 * b2);
}

static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_add_(const open_frame_uuv_analysis_dw_t a, const open_frame_uuv_analysis_dw_t b)
{
    const open_frame_uuv_analysis_dw_t s = open_frame_uuv_analysis_dw_two_sum_(a.hi, b.hi);
    return open_frame_uuv_analysis_dw_fast_(s.hi, s.lo + (a.lo + b.lo));
}

static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_mul_(const open_frame_uuv_analysis_dw_t a, const open_frame_uuv_analysis_dw_t b)
{
    const open_frame_uuv_analysis_dw_t p = open_frame_uuv_analysis_dw_two_prod_(a.hi, b.hi);
    return open_frame_uuv_analysis_dw_fast_(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_neg_(const open_frame_uuv_analysis_dw_t a)
{
    return open_frame_uuv_analysis_dw_(-a.hi, -a.lo);
}

static const double open_frame_uuv_analysis_DW_SIN_[14][2] = {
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

static const double open_frame_uuv_analysis_DW_COS_[14][2] = {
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

/* z^k c_k summed by Horner's rule, k = 0 .. n-1 */
static open_frame_uuv_analysis_dw_t open_frame_uuv_analysis_dw_series_(const double (*c)[2], const int n, const open_frame_uuv_analysis_dw_t z)
{
    open_frame_uuv_analysis_dw_t acc = open_frame_uuv_analysis_dw_(c[n - 1][0], c[n - 1][1]);
    int k;
    for (k = n - 2; k >= 0; --k) {
        acc = open_frame_uuv_analysis_dw_add_(open_frame_uuv_analysis_dw_mul_(acc, z), open_frame_uuv_analysis_dw_(c[k][0], c[k][1]));
    }
    return acc;
}

/*
 * sin x and cos x in double-word arithmetic, for |x| <= 1647097.0: x = k pi/2 + r with pi/2 in three
 * pieces (k P1 exact for |k| < 2^20), the Taylor series of sin r / r and cos r in r^2 to the first
 * term below 2^-106 at |r| = 0.8, and the quadrant of k. Above the bound: the libm values.
 */
static void open_frame_uuv_analysis_dw_sincos_(const double x, open_frame_uuv_analysis_dw_t *s, open_frame_uuv_analysis_dw_t *c)
{
    double k;
    int q;
    open_frame_uuv_analysis_dw_t r;
    open_frame_uuv_analysis_dw_t z;
    open_frame_uuv_analysis_dw_t sr;
    open_frame_uuv_analysis_dw_t cr;
    if (!(fabs(x) <= 1647097.0)) {
        *s = open_frame_uuv_analysis_dw_(sin(x), 0.0);
        *c = open_frame_uuv_analysis_dw_(cos(x), 0.0);
        return;
    }
    k = floor(x * 0.6366197723675814 + 0.5);
    r = open_frame_uuv_analysis_dw_add_(open_frame_uuv_analysis_dw_(x - k * 1.5707963267341256, 0.0), open_frame_uuv_analysis_dw_neg_(open_frame_uuv_analysis_dw_two_prod_(k, 6.077100506506192e-11)));
    r = open_frame_uuv_analysis_dw_add_(r, open_frame_uuv_analysis_dw_(-k * 3.5215598651832e-27, 0.0));
    z = open_frame_uuv_analysis_dw_mul_(r, r);
    sr = open_frame_uuv_analysis_dw_mul_(r, open_frame_uuv_analysis_dw_series_(open_frame_uuv_analysis_DW_SIN_, 14, z));
    cr = open_frame_uuv_analysis_dw_series_(open_frame_uuv_analysis_DW_COS_, 14, z);
    q = (int)(k - 4.0 * floor(0.25 * k));
    switch (q) {
    case 1:
        *s = cr;
        *c = open_frame_uuv_analysis_dw_neg_(sr);
        break;
    case 2:
        *s = open_frame_uuv_analysis_dw_neg_(sr);
        *c = open_frame_uuv_analysis_dw_neg_(cr);
        break;
    case 3:
        *s = open_frame_uuv_analysis_dw_neg_(cr);
        *c = sr;
        break;
    default:
        *s = sr;
        *c = cr;
        break;
    }
}

/* (c a + s b, c b - s a): a plane rotation by -angle */
static void open_frame_uuv_analysis_dw_rotate_(const open_frame_uuv_analysis_dw_t c, const open_frame_uuv_analysis_dw_t s, open_frame_uuv_analysis_dw_t *a, open_frame_uuv_analysis_dw_t *b)
{
    const open_frame_uuv_analysis_dw_t x = open_frame_uuv_analysis_dw_add_(open_frame_uuv_analysis_dw_mul_(c, *a), open_frame_uuv_analysis_dw_mul_(s, *b));
    *b = open_frame_uuv_analysis_dw_add_(open_frame_uuv_analysis_dw_mul_(c, *b), open_frame_uuv_analysis_dw_neg_(open_frame_uuv_analysis_dw_mul_(s, *a)));
    *a = x;
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p) */
static void open_frame_uuv_analysis_dw_jt_(const double eta[3], const double p[3], open_frame_uuv_analysis_dw_t pb[3])
{
    open_frame_uuv_analysis_dw_t s;
    open_frame_uuv_analysis_dw_t c;
    int i;
    for (i = 0; i < 3; ++i) {
        pb[i] = open_frame_uuv_analysis_dw_(p[i], 0.0);
    }
    open_frame_uuv_analysis_dw_sincos_(eta[2], &s, &c);
    open_frame_uuv_analysis_dw_rotate_(c, s, &pb[0], &pb[1]);
}

/* M^-1 row-major: hi, lo, and hi split into halves m1 + m2 of at most 26 and 27 bits */
static const double open_frame_uuv_analysis_DW_MINV_[9][4] = {
    { 0.0034482758620689655, 4.7854440716601574e-20, 0.003448275849223137, 1.284582856753147e-11 },
    { 0.0, 0.0, 0.0, 0.0 },
    { 0.0, 0.0, 0.0, 0.0 },
    { 0.0, 0.0, 0.0, 0.0 },
    { 0.002596993782954277, 1.0583492364452819e-19, 0.0025969937560148537, 2.6939423348332214e-11 },
    { -0.0009837097662705595, -1.380529719903633e-20, -0.0009837097604759037, -5.794655770843815e-12 },
    { 0.0, 0.0, 0.0, 0.0 },
    { -0.0009837097662705595, -1.380529719903633e-20, -0.0009837097604759037, -5.794655770843815e-12 },
    { 0.00794837491146612, 3.3706085324519846e-19, 0.007948374841362238, 7.010388276829094e-11 }
};

/* nu = M^-1 p_b, rounded once: Ogita, Rump and Oishi's Dot2 (the products split, each column once, the
   entries at generation time; the sums by TwoSum, their errors added in the working precision) */
static void open_frame_uuv_analysis_dw_minv_(const open_frame_uuv_analysis_dw_t pb[3], double nu[3])
{
    double x1[3];
    double x2[3];
    int i;
    int j;
    for (j = 0; j < 3; ++j) {
        x1[j] = open_frame_uuv_analysis_dw_high_(pb[j].hi);
        x2[j] = pb[j].hi - x1[j];
    }
    for (i = 0; i < 3; ++i) {
        double s = 0.0;
        double e = 0.0;
        for (j = 0; j < 3; ++j) {
            const double *m = open_frame_uuv_analysis_DW_MINV_[i * 3 + j];
            const double p = m[0] * pb[j].hi;
            const open_frame_uuv_analysis_dw_t t = open_frame_uuv_analysis_dw_two_sum_(s, p);
            s = t.hi;
            e += t.lo + (((((m[2] * x1[j] - p) + m[2] * x2[j]) + m[3] * x1[j]) + m[3] * x2[j]) + (m[1] * pb[j].hi + m[0] * pb[j].lo));
        }
        nu[i] = s + e;
    }
}

int open_frame_uuv_J_inv(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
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
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_potential(const double eta[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        double res[1];
        res[0] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = sin(psi);
        const double t1 = t0*t0;
        const double t2 = cos(psi);
        const double t3 = t2*t2;
        const double t4 = -114.0*t0*t2;
        const double t5 = -50.0*t0;
        const double t6 = 50.0*t2;
        double res[9];
        res[0] = 290.0*t3 + 404.0*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 290.0*t1 + 404.0*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 132.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 2u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double psi_dot = eta_dot[2];
        const double t2 = 228.0*psi_dot*t0*t1;
        const double t3 = 114.0*psi_dot;
        const double t4 = t3*t1*t1 - t3*t0*t0;
        const double t5 = 50.0*psi_dot;
        const double t6 = -t0*t5;
        const double t7 = -t1*t5;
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
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_C_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 114.0*psi_dot*t0*t1;
        const double t3 = psi_dot*t1*t1;
        const double t4 = psi_dot*t0*t0;
        const double t5 = 290.0*u;
        const double t6 = t1*t5;
        const double t7 = 404.0*v;
        const double t8 = -t7 - 50.0*psi_dot;
        const double t9 = t0*t5;
        double res[9];
        res[0] = t2;
        res[1] = 290.0*t4 + 404.0*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -404.0*t4 - 290.0*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 404.0*t1*v;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot + 2, 1u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = t1*t1;
        const double t3 = 164.0*fabs(u) + 613.0;
        const double t4 = t0*t0;
        const double t5 = 268.0*fabs(v) + 95.0;
        const double t6 = t0*t1*t5 - t0*t1*t3;
        double res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_g_eta(const double eta[3], double out[3])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        double res[3];
        res[0] = 0.0;
        res[1] = 0.0;
        res[2] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 3u);
            return open_frame_uuv_analysis_finite_(eta, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 3u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = 57.0*u;
        const double psi_dot = eta_dot[2];
        const double t3 = 25.0*psi_dot + 57.0*v;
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
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_alt(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 347.0*psi_dot;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = 25.0*psi_dot;
        const double t5 = t0*t4;
        const double t6 = 290.0*u;
        const double t7 = t1*t6;
        const double t8 = 50.0*psi_dot + 404.0*v;
        const double t9 = -t8;
        const double t10 = t0*t6 + t1*t4;
        double res[9];
        res[0] = 0.0;
        res[1] = t3;
        res[2] = t5 - t7 + t0*t9;
        res[3] = -t3;
        res[4] = 0.0;
        res[5] = t10 + t1*t9;
        res[6] = t7 - t5 + t0*t8;
        res[7] = -t10 + t1*t8;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(eta_dot, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_L(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = t0*u;
        const double t2 = sin(psi);
        const double t3 = t2*u;
        const double t4 = t2*t2;
        const double t5 = 164.0*fabs(u) + 613.0;
        const double t6 = t0*t0;
        const double t7 = 268.0*fabs(v) + 95.0;
        const double t8 = t0*t2*t7 - t0*t2*t5;
        const double t9 = 290.0*t3;
        const double t10 = 50.0*r + 404.0*v;
        const double t11 = -t10;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t12 = p_n1*t0 + p_n2*t2;
        const double t13 = t12*t2;
        const double t14 = p_n2*t0 - p_n1*t2;
        const double t15 = t0*t14;
        const double t16 = 290.0*t1 + t14*t2 - t0*t12;
        double res[9];
        res[0] = t4*t5 + t6*t7;
        res[1] = t8;
        res[2] = t13 + t15 - t9 + t0*t11;
        res[3] = t8;
        res[4] = t4*t7 + t5*t6;
        res[5] = t16 + t11*t2;
        res[6] = t9 - t13 - t15 + t0*t10;
        res[7] = -t16 + t10*t2;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_E(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double p_b1 = pb_dw[0].hi;
        const double p_b2 = pb_dw[1].hi;
        const double r = nu_dw[2];
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double t2 = 114.0*r*t0*t1;
        const double t3 = r*t1*t1;
        const double t4 = r*t0*t0;
        const double t5 = p_b1*t1;
        const double t6 = -p_b2 + 50.0*r;
        const double t7 = p_b1*t0;
        double res[9];
        res[0] = -t2;
        res[1] = 290.0*t3 + 404.0*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -404.0*t3 - 290.0*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double p_b1 = pb_dw[0].hi;
        const double p_b2 = pb_dw[1].hi;
        const double r = nu_dw[2];
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double t2 = 347.0*r;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = p_b1*t1;
        const double t5 = p_b2 - 25.0*r;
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
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double t2 = t1*t1;
        const double t3 = 164.0*fabs(u) + 613.0;
        const double t4 = t0*t0;
        const double t5 = 268.0*fabs(v) + 95.0;
        const double t6 = t0*t1*t5 - t0*t1*t3;
        double res[9];
        res[0] = t2*t3 + t4*t5;
        res[1] = t6;
        res[2] = 0.0;
        res[3] = t6;
        res[4] = t2*t5 + t3*t4;
        res[5] = 0.0;
        res[6] = 0.0;
        res[7] = 0.0;
        res[8] = 105.0;
        if (!open_frame_uuv_analysis_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 9u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 9u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_body(const double eta[3], const double p_b[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const open_frame_uuv_analysis_dw_t pb_dw[3] = { { p_b[0], 0.0 }, { p_b[1], 0.0 }, { p_b[2], 0.0 } };
        double nu_dw[3];
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        double res[1];
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        res[0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r;
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p_b, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_inertial(const double eta[3], const double p[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double p_b1 = pb_dw[0].hi;
        const double p_b2 = pb_dw[1].hi;
        const double p_b3 = pb_dw[2].hi;
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        double res[1];
        res[0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r;
        if (!open_frame_uuv_analysis_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 1u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 1u);
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        open_frame_uuv_analysis_dw_t pb_dw[3];
        double nu_dw[3];
        open_frame_uuv_analysis_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_dw_minv_(pb_dw, nu_dw);
        const double u = nu_dw[0];
        const double v = nu_dw[1];
        const double r = nu_dw[2];
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = t0*u;
        const double t2 = sin(psi);
        const double x_dot = t1 - t2*v;
        const double t3 = t2*u;
        const double y_dot = t3 + t0*v;
        const double t4 = t2*t2;
        const double t5 = 164.0*fabs(u) + 613.0;
        const double t6 = t0*t0;
        const double t7 = 268.0*fabs(v) + 95.0;
        const double t8 = t0*t2*t7 - t0*t2*t5;
        const double t9 = 290.0*t3;
        const double t10 = 50.0*r + 404.0*v;
        const double t11 = -t10;
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double t12 = p_n1*t0 + p_n2*t2;
        const double t13 = t12*t2;
        const double t14 = p_n2*t0 - p_n1*t2;
        const double t15 = t0*t14;
        const double t16 = 290.0*t1 + t14*t2 - t0*t12;
        double res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        res[3] = t0*tau1 - r*(t13 + t15 - t9 + t0*t11) - t2*tau2 - t8*y_dot - x_dot*(t4*t5 + t6*t7);
        res[4] = t0*tau2 + t2*tau1 - r*(t16 + t11*t2) - t8*x_dot - y_dot*(t4*t7 + t5*t6);
        const double tau3 = tau[2];
        res[5] = tau3 - 105.0*r + t12*v - t14*u - x_dot*(t9 - t13 - t15 + t0*t10) - y_dot*(-t16 + t10*t2);
        if (!open_frame_uuv_analysis_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            open_frame_uuv_analysis_zero_(out, 6u);
            return open_frame_uuv_analysis_finite_(eta, 3u) && open_frame_uuv_analysis_finite_(p, 3u) && open_frame_uuv_analysis_finite_(tau, 3u) ? OPEN_FRAME_UUV_ERR_RANGE : OPEN_FRAME_UUV_ERR_NONFINITE;
        }
        open_frame_uuv_analysis_copy_(out, res, 6u);
    }
    return OPEN_FRAME_UUV_OK;
}
