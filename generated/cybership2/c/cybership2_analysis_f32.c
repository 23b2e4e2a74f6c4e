/*
 * cybership2_analysis_f32.c: cybership2 (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2_analysis_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

static void cybership2_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void cybership2_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int cybership2_analysis_f32_finite_(const float *x, size_t n)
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
 * of two floats, about twice the working precision. The functions of (eta, p) and (eta, p_b) evaluate
 * p_b = J^T p and nu = M^-1 p_b with it and round both once; the rest of each function is plain float.
 * Products are split by masking the low bits of the significand (no multiplication, so a fused
 * multiply-add cannot change the split, and nothing overflows in it).
 */
typedef struct {
    float hi;
    float lo;
} cybership2_analysis_f32_dw_t;

static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_(const float hi, const float lo)
{
    cybership2_analysis_f32_dw_t r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

/* a + b exactly, as s + e (Knuth's TwoSum) */
static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_two_sum_(const float a, const float b)
{
    const float s = a + b;
    const float z = s - a;
    return cybership2_analysis_f32_dw_(s, (a - (s - z)) + (b - z));
}

/* a with the low 12 bits of its significand cleared: at most 12 significant bits */
static float cybership2_analysis_f32_dw_high_(float a)
{
    uint32_t bits;
    memcpy(&bits, &a, sizeof bits);
    bits &= UINT32_C(0xFFFFF000);
    memcpy(&a, &bits, sizeof bits);
    return a;
}


/* a + b as s + e, for |a| >= |b| or a = 0 (Dekker's FastTwoSum): the renormalisation */
static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_fast_(const float a, const float b)
{
    const float s = a + b;
    return cybership2_analysis_f32_dw_(s, b - (s - a));
}

/* a b as p + e, e within 2^-46 |a b| of the exact error (Dekker's TwoProduct) */
static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_two_prod_(const float a, const float b)
{
    const float a1 = cybership2_analysis_f32_dw_high_(a);
    const float a2 = a - a1;
    const float b1 = cybership2_analysis_f32_dw_high_(b);
    const float b2 = b - b1;
    const float p = a * b;
    return cybership2_analysis_f32_dw_(p, (((a1 * b1 - p) + a1 * b2) + a2 * b1) + a2 * b2);
}

static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_add_(const cybership2_analysis_f32_dw_t a, const cybership2_analysis_f32_dw_t b)
{
    const cybership2_analysis_f32_dw_t s = cybership2_analysis_f32_dw_two_sum_(a.hi, b.hi);
    return cybership2_analysis_f32_dw_fast_(s.hi, s.lo + (a.lo + b.lo));
}

static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_mul_(const cybership2_analysis_f32_dw_t a, const cybership2_analysis_f32_dw_t b)
{
    const cybership2_analysis_f32_dw_t p = cybership2_analysis_f32_dw_two_prod_(a.hi, b.hi);
    return cybership2_analysis_f32_dw_fast_(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_neg_(const cybership2_analysis_f32_dw_t a)
{
    return cybership2_analysis_f32_dw_(-a.hi, -a.lo);
}

static const float cybership2_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float cybership2_analysis_f32_DW_COS_[8][2] = {
    { 1.0f, 0.0f },
    { -0.5f, 0.0f },
    { 0.041666668f, -1.2417635e-09f },
    { -0.0013888889f, 3.3631094e-11f },
    { 2.4801588e-05f, -3.406996e-13f },
    { -2.755732e-07f, 7.575112e-15f },
    { 2.0876756e-09f, 1.1082839e-16f },
    { -1.1470745e-11f, -2.3722077e-19f }
};

/* z^k c_k summed by Horner's rule, k = 0 .. n-1 */
static cybership2_analysis_f32_dw_t cybership2_analysis_f32_dw_series_(const float (*c)[2], const int n, const cybership2_analysis_f32_dw_t z)
{
    cybership2_analysis_f32_dw_t acc = cybership2_analysis_f32_dw_(c[n - 1][0], c[n - 1][1]);
    int k;
    for (k = n - 2; k >= 0; --k) {
        acc = cybership2_analysis_f32_dw_add_(cybership2_analysis_f32_dw_mul_(acc, z), cybership2_analysis_f32_dw_(c[k][0], c[k][1]));
    }
    return acc;
}

/*
 * sin x and cos x in double-word arithmetic, for |x| <= 6432.0f: x = k pi/2 + r with pi/2 in three
 * pieces (k P1 exact for |k| < 2^12), the Taylor series of sin r / r and cos r in r^2 to the first
 * term below 2^-48 at |r| = 0.8, and the quadrant of k. Above the bound: the libm values.
 */
static void cybership2_analysis_f32_dw_sincos_(const float x, cybership2_analysis_f32_dw_t *s, cybership2_analysis_f32_dw_t *c)
{
    float k;
    int q;
    cybership2_analysis_f32_dw_t r;
    cybership2_analysis_f32_dw_t z;
    cybership2_analysis_f32_dw_t sr;
    cybership2_analysis_f32_dw_t cr;
    if (!(fabsf(x) <= 6432.0f)) {
        *s = cybership2_analysis_f32_dw_(sinf(x), 0.0f);
        *c = cybership2_analysis_f32_dw_(cosf(x), 0.0f);
        return;
    }
    k = floorf(x * 0.63661975f + 0.5f);
    r = cybership2_analysis_f32_dw_add_(cybership2_analysis_f32_dw_(x - k * 1.5708008f, 0.0f), cybership2_analysis_f32_dw_neg_(cybership2_analysis_f32_dw_two_prod_(k, -4.454455e-06f)));
    r = cybership2_analysis_f32_dw_add_(r, cybership2_analysis_f32_dw_(-k * -1.6513996e-13f, 0.0f));
    z = cybership2_analysis_f32_dw_mul_(r, r);
    sr = cybership2_analysis_f32_dw_mul_(r, cybership2_analysis_f32_dw_series_(cybership2_analysis_f32_DW_SIN_, 8, z));
    cr = cybership2_analysis_f32_dw_series_(cybership2_analysis_f32_DW_COS_, 8, z);
    q = (int)(k - 4.0f * floorf(0.25f * k));
    switch (q) {
    case 1:
        *s = cr;
        *c = cybership2_analysis_f32_dw_neg_(sr);
        break;
    case 2:
        *s = cybership2_analysis_f32_dw_neg_(sr);
        *c = cybership2_analysis_f32_dw_neg_(cr);
        break;
    case 3:
        *s = cybership2_analysis_f32_dw_neg_(cr);
        *c = sr;
        break;
    default:
        *s = sr;
        *c = cr;
        break;
    }
}

/* (c a + s b, c b - s a): a plane rotation by -angle */
static void cybership2_analysis_f32_dw_rotate_(const cybership2_analysis_f32_dw_t c, const cybership2_analysis_f32_dw_t s, cybership2_analysis_f32_dw_t *a, cybership2_analysis_f32_dw_t *b)
{
    const cybership2_analysis_f32_dw_t x = cybership2_analysis_f32_dw_add_(cybership2_analysis_f32_dw_mul_(c, *a), cybership2_analysis_f32_dw_mul_(s, *b));
    *b = cybership2_analysis_f32_dw_add_(cybership2_analysis_f32_dw_mul_(c, *b), cybership2_analysis_f32_dw_neg_(cybership2_analysis_f32_dw_mul_(s, *a)));
    *a = x;
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p) */
static void cybership2_analysis_f32_dw_jt_(const float eta[3], const float p[3], cybership2_analysis_f32_dw_t pb[3])
{
    cybership2_analysis_f32_dw_t s;
    cybership2_analysis_f32_dw_t c;
    int i;
    for (i = 0; i < 3; ++i) {
        pb[i] = cybership2_analysis_f32_dw_(p[i], 0.0f);
    }
    cybership2_analysis_f32_dw_sincos_(eta[2], &s, &c);
    cybership2_analysis_f32_dw_rotate_(c, s, &pb[0], &pb[1]);
}

/* M^-1 row-major: hi, lo, and hi split into halves m1 + m2 of at most 12 and 12 bits */
static const float cybership2_analysis_f32_DW_MINV_[9][4] = {
    { 0.03875969f, 1.443911e-10f, 0.038757324f, 2.3655593e-06f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.029970871f, 6.52672e-10f, 0.029968262f, 2.6095659e-06f },
    { -0.011888446f, -4.436138e-10f, -0.011886597f, -1.8496066e-06f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { -0.011888446f, -4.436138e-10f, -0.011886597f, -1.8496066e-06f },
    { 0.3670346f, 3.6264778e-09f, 0.36694336f, 9.125471e-05f }
};

/* nu = M^-1 p_b, rounded once: Ogita, Rump and Oishi's Dot2 (the products split, each column once, the
   entries at generation time; the sums by TwoSum, their errors added in the working precision) */
static void cybership2_analysis_f32_dw_minv_(const cybership2_analysis_f32_dw_t pb[3], float nu[3])
{
    float x1[3];
    float x2[3];
    int i;
    int j;
    for (j = 0; j < 3; ++j) {
        x1[j] = cybership2_analysis_f32_dw_high_(pb[j].hi);
        x2[j] = pb[j].hi - x1[j];
    }
    for (i = 0; i < 3; ++i) {
        float s = 0.0f;
        float e = 0.0f;
        for (j = 0; j < 3; ++j) {
            const float *m = cybership2_analysis_f32_DW_MINV_[i * 3 + j];
            const float p = m[0] * pb[j].hi;
            const cybership2_analysis_f32_dw_t t = cybership2_analysis_f32_dw_two_sum_(s, p);
            s = t.hi;
            e += t.lo + (((((m[2] * x1[j] - p) + m[2] * x2[j]) + m[3] * x1[j]) + m[3] * x2[j]) + (m[1] * pb[j].hi + m[0] * pb[j].lo));
        }
        nu[i] = s + e;
    }
}

int cybership2_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        float res[1];
        res[0] = 0.0f;
        if (!cybership2_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 1u);
            return cybership2_analysis_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 1u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = t0*t0;
        const float t2 = cosf(psi);
        const float t3 = t2*t2;
        const float t4 = -8.0f*t0*t2;
        const float t5 = -1.0948f*t0;
        const float t6 = 1.0948f*t2;
        float res[9];
        res[0] = 25.8f*t3 + 33.8f*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 25.8f*t1 + 33.8f*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 2.7599998f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 2u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float psi_dot = eta_dot[2];
        const float t2 = 16.0f*psi_dot*t0*t1;
        const float t3 = 8.0f*psi_dot;
        const float t4 = t3*t1*t1 - t3*t0*t0;
        const float t5 = 1.0948f*psi_dot;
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
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(eta_dot, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 8.0f*psi_dot*t0*t1;
        const float t3 = psi_dot*t1*t1;
        const float t4 = psi_dot*t0*t0;
        const float t5 = 25.8f*u;
        const float t6 = t1*t5;
        const float t7 = 33.8f*v;
        const float t8 = -t7 - 1.0948f*psi_dot;
        const float t9 = t0*t5;
        float res[9];
        res[0] = t2;
        res[1] = 25.8f*t4 + 33.8f*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -33.8f*t4 - 25.8f*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 33.8f*t1*v;
        res[8] = 0.0f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(eta_dot, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = t1*t1;
        const float psi_dot = eta_dot[2];
        const float t3 = fabsf(psi_dot);
        const float t4 = fabsf(v);
        const float t5 = 0.805f*t3 + 36.47287f*t4 + 0.88965f;
        const float t6 = t0*t0;
        const float t7 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t8 = t0*t1;
        const float t9 = t7*t8 - t5*t8;
        const float t10 = 3.45f*t3 + 0.845f*t4 + 7.25f;
        const float t11 = -3.95645f*t4 - 0.13f*t3 - 0.0313f;
        float res[9];
        res[0] = t2*t5 + t6*t7;
        res[1] = t9;
        res[2] = -t1*t10;
        res[3] = t9;
        res[4] = t2*t7 + t5*t6;
        res[5] = t0*t10;
        res[6] = -t1*t11;
        res[7] = t0*t11;
        res[8] = 0.08f*t4 + 0.75f*t3 + 1.9f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(eta_dot, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!cybership2_analysis_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 3u);
            return cybership2_analysis_f32_finite_(eta, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 3u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = 4.0f*u;
        const float psi_dot = eta_dot[2];
        const float t3 = 4.0f*v + 0.5474f*psi_dot;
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
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(eta_dot, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float psi_dot = eta_dot[2];
        const float t2 = 29.8f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = 0.5474f*psi_dot;
        const float t5 = t0*t4;
        const float t6 = 25.8f*u;
        const float t7 = t1*t6;
        const float t8 = 33.8f*v + 1.0948f*psi_dot;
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
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(eta_dot, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = t1*t1;
        const float t3 = fabsf(r);
        const float t4 = fabsf(v);
        const float t5 = 0.805f*t3 + 36.47287f*t4 + 0.88965f;
        const float t6 = t0*t0;
        const float t7 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t8 = t0*t1;
        const float t9 = t7*t8 - t5*t8;
        const float t10 = 33.8f*v + 1.0948f*r;
        const float t11 = -t10;
        const float t12 = 25.8f*u;
        const float t13 = t12 + 3.45f*t3 + 0.845f*t4 + 7.25f;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t14 = p_n1*t0 + p_n2*t1;
        const float t15 = p_n2*t0 - p_n1*t1;
        const float t16 = t0*t15 + t1*t14;
        const float t17 = t1*t15;
        const float t18 = t0*t14;
        const float t19 = -t12 - 3.95645f*t4 - 0.13f*t3 - 0.0313f;
        float res[9];
        res[0] = t2*t5 + t6*t7;
        res[1] = t9;
        res[2] = t16 + t0*t11 - t1*t13;
        res[3] = t9;
        res[4] = t2*t7 + t5*t6;
        res[5] = t17 - t18 + t0*t13 + t1*t11;
        res[6] = -t16 + t0*t10 - t1*t19;
        res[7] = t18 - t17 + t0*t19 + t1*t10;
        res[8] = 0.08f*t4 + 0.75f*t3 + 1.9f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = 8.0f*r*t0*t1;
        const float t3 = r*t1*t1;
        const float t4 = r*t0*t0;
        const float t5 = p_b1*t1;
        const float t6 = -p_b2 + 1.0948f*r;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = -t2;
        res[1] = 25.8f*t3 + 33.8f*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -33.8f*t3 - 25.8f*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = 29.8f*r;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = p_b1*t1;
        const float t5 = p_b2 - 0.5474f*r;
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
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = t1*t1;
        const float t3 = fabsf(r);
        const float t4 = fabsf(v);
        const float t5 = 0.805f*t3 + 36.47287f*t4 + 0.88965f;
        const float t6 = t0*t0;
        const float t7 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t8 = t0*t1;
        const float t9 = t7*t8 - t5*t8;
        const float t10 = 3.45f*t3 + 0.845f*t4 + 7.25f;
        const float t11 = -3.95645f*t4 - 0.13f*t3 - 0.0313f;
        float res[9];
        res[0] = t2*t5 + t6*t7;
        res[1] = t9;
        res[2] = -t1*t10;
        res[3] = t9;
        res[4] = t2*t7 + t5*t6;
        res[5] = t0*t10;
        res[6] = -t1*t11;
        res[7] = t0*t11;
        res[8] = 0.08f*t4 + 0.75f*t3 + 1.9f;
        if (!cybership2_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 9u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 9u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const cybership2_analysis_f32_dw_t pb_dw[3] = { { p_b[0], 0.0f }, { p_b[1], 0.0f }, { p_b[2], 0.0f } };
        float nu_dw[3];
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!cybership2_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 1u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p_b, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 1u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float p_b3 = pb_dw[2].hi;
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!cybership2_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 1u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 1u);
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        cybership2_analysis_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        cybership2_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        cybership2_analysis_f32_dw_jt_(eta, p, pb_dw);
        cybership2_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = t0*u - t1*v;
        const float y_dot = t0*v + t1*u;
        const float t2 = t1*t1;
        const float t3 = fabsf(r);
        const float t4 = fabsf(v);
        const float t5 = 0.805f*t3 + 36.47287f*t4 + 0.88965f;
        const float t6 = t0*t0;
        const float t7 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t8 = t0*t1;
        const float t9 = t7*t8 - t5*t8;
        const float t10 = 33.8f*v + 1.0948f*r;
        const float t11 = -t10;
        const float t12 = 25.8f*u;
        const float t13 = t12 + 3.45f*t3 + 0.845f*t4 + 7.25f;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t14 = p_n1*t0 + p_n2*t1;
        const float t15 = p_n2*t0 - p_n1*t1;
        const float t16 = t0*t15 + t1*t14;
        const float t17 = t1*t15;
        const float t18 = t0*t14;
        const float t19 = -t12 - 3.95645f*t4 - 0.13f*t3 - 0.0313f;
        float res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        res[3] = t0*tau1 - r*(t16 + t0*t11 - t1*t13) - t1*tau2 - t9*y_dot - x_dot*(t2*t5 + t6*t7);
        res[4] = t0*tau2 + t1*tau1 - r*(t17 - t18 + t0*t13 + t1*t11) - t9*x_dot - y_dot*(t2*t7 + t5*t6);
        const float tau3 = tau[2];
        res[5] = tau3 + t14*v - r*(0.08f*t4 + 0.75f*t3 + 1.9f) - t15*u - x_dot*(-t16 + t0*t10 - t1*t19) - y_dot*(t18 - t17 + t0*t19 + t1*t10);
        if (!cybership2_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            cybership2_analysis_f32_zero_(out, 6u);
            return cybership2_analysis_f32_finite_(eta, 3u) && cybership2_analysis_f32_finite_(p, 3u) && cybership2_analysis_f32_finite_(tau, 3u) ? CYBERSHIP2_ERR_RANGE : CYBERSHIP2_ERR_NONFINITE;
        }
        cybership2_analysis_f32_copy_(out, res, 6u);
    }
    return CYBERSHIP2_OK;
}
