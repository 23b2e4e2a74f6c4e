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
#include <string.h>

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
} open_frame_uuv_analysis_f32_dw_t;

static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_(const float hi, const float lo)
{
    open_frame_uuv_analysis_f32_dw_t r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

/* a + b exactly, as s + e (Knuth's TwoSum) */
static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_two_sum_(const float a, const float b)
{
    const float s = a + b;
    const float z = s - a;
    return open_frame_uuv_analysis_f32_dw_(s, (a - (s - z)) + (b - z));
}

/* a with the low 12 bits of its significand cleared: at most 12 significant bits */
static float open_frame_uuv_analysis_f32_dw_high_(float a)
{
    uint32_t bits;
    memcpy(&bits, &a, sizeof bits);
    bits &= UINT32_C(0xFFFFF000);
    memcpy(&a, &bits, sizeof bits);
    return a;
}


/* a + b as s + e, for |a| >= |b| or a = 0 (Dekker's FastTwoSum): the renormalisation */
static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_fast_(const float a, const float b)
{
    const float s = a + b;
    return open_frame_uuv_analysis_f32_dw_(s, b - (s - a));
}

/* a b as p + e, e within 2^-46 |a b| of the exact error (Dekker's TwoProduct) */
static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_two_prod_(const float a, const float b)
{
    const float a1 = open_frame_uuv_analysis_f32_dw_high_(a);
    const float a2 = a - a1;
    const float b1 = open_frame_uuv_analysis_f32_dw_high_(b);
    const float b2 = b - b1;
    const float p = a * b;
    return open_frame_uuv_analysis_f32_dw_(p, (((a1 * b1 - p) + a1 * b2) + a2 * b1) + a2 * b2);
}

static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_add_(const open_frame_uuv_analysis_f32_dw_t a, const open_frame_uuv_analysis_f32_dw_t b)
{
    const open_frame_uuv_analysis_f32_dw_t s = open_frame_uuv_analysis_f32_dw_two_sum_(a.hi, b.hi);
    return open_frame_uuv_analysis_f32_dw_fast_(s.hi, s.lo + (a.lo + b.lo));
}

static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_mul_(const open_frame_uuv_analysis_f32_dw_t a, const open_frame_uuv_analysis_f32_dw_t b)
{
    const open_frame_uuv_analysis_f32_dw_t p = open_frame_uuv_analysis_f32_dw_two_prod_(a.hi, b.hi);
    return open_frame_uuv_analysis_f32_dw_fast_(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_neg_(const open_frame_uuv_analysis_f32_dw_t a)
{
    return open_frame_uuv_analysis_f32_dw_(-a.hi, -a.lo);
}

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

/* z^k c_k summed by Horner's rule, k = 0 .. n-1 */
static open_frame_uuv_analysis_f32_dw_t open_frame_uuv_analysis_f32_dw_series_(const float (*c)[2], const int n, const open_frame_uuv_analysis_f32_dw_t z)
{
    open_frame_uuv_analysis_f32_dw_t acc = open_frame_uuv_analysis_f32_dw_(c[n - 1][0], c[n - 1][1]);
    int k;
    for (k = n - 2; k >= 0; --k) {
        acc = open_frame_uuv_analysis_f32_dw_add_(open_frame_uuv_analysis_f32_dw_mul_(acc, z), open_frame_uuv_analysis_f32_dw_(c[k][0], c[k][1]));
    }
    return acc;
}

/*
 * sin x and cos x in double-word arithmetic, for |x| <= 6432.0f: x = k pi/2 + r with pi/2 in three
 * pieces (k P1 exact for |k| < 2^12), the Taylor series of sin r / r and cos r in r^2 to the first
 * term below 2^-48 at |r| = 0.8, and the quadrant of k. Above the bound: the libm values.
 */
static void open_frame_uuv_analysis_f32_dw_sincos_(const float x, open_frame_uuv_analysis_f32_dw_t *s, open_frame_uuv_analysis_f32_dw_t *c)
{
    float k;
    int q;
    open_frame_uuv_analysis_f32_dw_t r;
    open_frame_uuv_analysis_f32_dw_t z;
    open_frame_uuv_analysis_f32_dw_t sr;
    open_frame_uuv_analysis_f32_dw_t cr;
    if (!(fabsf(x) <= 6432.0f)) {
        *s = open_frame_uuv_analysis_f32_dw_(sinf(x), 0.0f);
        *c = open_frame_uuv_analysis_f32_dw_(cosf(x), 0.0f);
        return;
    }
    k = floorf(x * 0.63661975f + 0.5f);
    r = open_frame_uuv_analysis_f32_dw_add_(open_frame_uuv_analysis_f32_dw_(x - k * 1.5708008f, 0.0f), open_frame_uuv_analysis_f32_dw_neg_(open_frame_uuv_analysis_f32_dw_two_prod_(k, -4.454455e-06f)));
    r = open_frame_uuv_analysis_f32_dw_add_(r, open_frame_uuv_analysis_f32_dw_(-k * -1.6513996e-13f, 0.0f));
    z = open_frame_uuv_analysis_f32_dw_mul_(r, r);
    sr = open_frame_uuv_analysis_f32_dw_mul_(r, open_frame_uuv_analysis_f32_dw_series_(open_frame_uuv_analysis_f32_DW_SIN_, 8, z));
    cr = open_frame_uuv_analysis_f32_dw_series_(open_frame_uuv_analysis_f32_DW_COS_, 8, z);
    q = (int)(k - 4.0f * floorf(0.25f * k));
    switch (q) {
    case 1:
        *s = cr;
        *c = open_frame_uuv_analysis_f32_dw_neg_(sr);
        break;
    case 2:
        *s = open_frame_uuv_analysis_f32_dw_neg_(sr);
        *c = open_frame_uuv_analysis_f32_dw_neg_(cr);
        break;
    case 3:
        *s = open_frame_uuv_analysis_f32_dw_neg_(cr);
        *c = sr;
        break;
    default:
        *s = sr;
        *c = cr;
        break;
    }
}

/* (c a + s b, c b - s a): a plane rotation by -angle */
static void open_frame_uuv_analysis_f32_dw_rotate_(const open_frame_uuv_analysis_f32_dw_t c, const open_frame_uuv_analysis_f32_dw_t s, open_frame_uuv_analysis_f32_dw_t *a, open_frame_uuv_analysis_f32_dw_t *b)
{
    const open_frame_uuv_analysis_f32_dw_t x = open_frame_uuv_analysis_f32_dw_add_(open_frame_uuv_analysis_f32_dw_mul_(c, *a), open_frame_uuv_analysis_f32_dw_mul_(s, *b));
    *b = open_frame_uuv_analysis_f32_dw_add_(open_frame_uuv_analysis_f32_dw_mul_(c, *b), open_frame_uuv_analysis_f32_dw_neg_(open_frame_uuv_analysis_f32_dw_mul_(s, *a)));
    *a = x;
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p) */
static void open_frame_uuv_analysis_f32_dw_jt_(const float eta[3], const float p[3], open_frame_uuv_analysis_f32_dw_t pb[3])
{
    open_frame_uuv_analysis_f32_dw_t s;
    open_frame_uuv_analysis_f32_dw_t c;
    int i;
    for (i = 0; i < 3; ++i) {
        pb[i] = open_frame_uuv_analysis_f32_dw_(p[i], 0.0f);
    }
    open_frame_uuv_analysis_f32_dw_sincos_(eta[2], &s, &c);
    open_frame_uuv_analysis_f32_dw_rotate_(c, s, &pb[0], &pb[1]);
}

/* M^-1 row-major: hi, lo, and hi split into halves m1 + m2 of at most 12 and 12 bits */
static const float open_frame_uuv_analysis_f32_DW_MINV_[9][4] = {
    { 0.0034482758f, 1.2845829e-11f, 0.0034475327f, 7.431954e-07f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0025969937f, 8.5147084e-11f, 0.0025968552f, 1.3853423e-07f },
    { -0.0009837098f, 5.2413004e-11f, -0.0009832382f, -4.7159847e-07f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { -0.0009837098f, 5.2413004e-11f, -0.0009832382f, -4.7159847e-07f },
    { 0.007948375f, -3.955574e-10f, 0.007946014f, 2.3609027e-06f }
};

/* nu = M^-1 p_b, rounded once: Ogita, Rump and Oishi's Dot2 (the products split, each column once, the
   entries at generation time; the sums by TwoSum, their errors added in the working precision) */
static void open_frame_uuv_analysis_f32_dw_minv_(const open_frame_uuv_analysis_f32_dw_t pb[3], float nu[3])
{
    float x1[3];
    float x2[3];
    int i;
    int j;
    for (j = 0; j < 3; ++j) {
        x1[j] = open_frame_uuv_analysis_f32_dw_high_(pb[j].hi);
        x2[j] = pb[j].hi - x1[j];
    }
    for (i = 0; i < 3; ++i) {
        float s = 0.0f;
        float e = 0.0f;
        for (j = 0; j < 3; ++j) {
            const float *m = open_frame_uuv_analysis_f32_DW_MINV_[i * 3 + j];
            const float p = m[0] * pb[j].hi;
            const open_frame_uuv_analysis_f32_dw_t t = open_frame_uuv_analysis_f32_dw_two_sum_(s, p);
            s = t.hi;
            e += t.lo + (((((m[2] * x1[j] - p) + m[2] * x2[j]) + m[3] * x1[j]) + m[3] * x2[j]) + (m[1] * pb[j].hi + m[0] * pb[j].lo));
        }
        nu[i] = s + e;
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
        const float t0 = sinf(psi);
        const float t1 = t0*t0;
        const float t2 = cosf(psi);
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
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = t0*u;
        const float t2 = sinf(psi);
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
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
        const open_frame_uuv_analysis_f32_dw_t pb_dw[3] = { { p_b[0], 0.0f }, { p_b[1], 0.0f }, { p_b[2], 0.0f } };
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float p_b3 = pb_dw[2].hi;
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
        open_frame_uuv_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        open_frame_uuv_analysis_f32_dw_jt_(eta, p, pb_dw);
        open_frame_uuv_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = t0*u;
        const float t2 = sinf(psi);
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
