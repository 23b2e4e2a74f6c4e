/*
 * supply_analysis_f32.c: supply (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: supply_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "supply_analysis_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

static void supply_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void supply_analysis_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int supply_analysis_f32_finite_(const float *x, size_t n)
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
} supply_analysis_f32_dw_t;

static supply_analysis_f32_dw_t supply_analysis_f32_dw_(const float hi, const float lo)
{
    supply_analysis_f32_dw_t r;
    r.hi = hi;
    r.lo = lo;
    return r;
}

/* a + b exactly, as s + e (Knuth's TwoSum) */
static supply_analysis_f32_dw_t supply_analysis_f32_dw_two_sum_(const float a, const float b)
{
    const float s = a + b;
    const float z = s - a;
    return supply_analysis_f32_dw_(s, (a - (s - z)) + (b - z));
}

/* a with the low 12 bits of its significand cleared: at most 12 significant bits */
static float supply_analysis_f32_dw_high_(float a)
{
    uint32_t bits;
    memcpy(&bits, &a, sizeof bits);
    bits &= UINT32_C(0xFFFFF000);
    memcpy(&a, &bits, sizeof bits);
    return a;
}


/* a + b as s + e, for |a| >= |b| or a = 0 (Dekker's FastTwoSum): the renormalisation */
static supply_analysis_f32_dw_t supply_analysis_f32_dw_fast_(const float a, const float b)
{
    const float s = a + b;
    return supply_analysis_f32_dw_(s, b - (s - a));
}

/* a b as p + e, e within 2^-46 |a b| of the exact error (Dekker's TwoProduct) */
static supply_analysis_f32_dw_t supply_analysis_f32_dw_two_prod_(const float a, const float b)
{
    const float a1 = supply_analysis_f32_dw_high_(a);
    const float a2 = a - a1;
    const float b1 = supply_analysis_f32_dw_high_(b);
    const float b2 = b - b1;
    const float p = a * b;
    return supply_analysis_f32_dw_(p, (((a1 * b1 - p) + a1 * b2) + a2 * b1) + a2 * b2);
}

static supply_analysis_f32_dw_t supply_analysis_f32_dw_add_(const supply_analysis_f32_dw_t a, const supply_analysis_f32_dw_t b)
{
    const supply_analysis_f32_dw_t s = supply_analysis_f32_dw_two_sum_(a.hi, b.hi);
    return supply_analysis_f32_dw_fast_(s.hi, s.lo + (a.lo + b.lo));
}

static supply_analysis_f32_dw_t supply_analysis_f32_dw_mul_(const supply_analysis_f32_dw_t a, const supply_analysis_f32_dw_t b)
{
    const supply_analysis_f32_dw_t p = supply_analysis_f32_dw_two_prod_(a.hi, b.hi);
    return supply_analysis_f32_dw_fast_(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

static supply_analysis_f32_dw_t supply_analysis_f32_dw_neg_(const supply_analysis_f32_dw_t a)
{
    return supply_analysis_f32_dw_(-a.hi, -a.lo);
}

static const float supply_analysis_f32_DW_SIN_[8][2] = {
    { 1.0f, 0.0f },
    { -0.16666667f, 4.967054e-09f },
    { 0.008333334f, -4.346172e-10f },
    { -0.0001984127f, 2.7255969e-12f },
    { 2.7557319e-06f, 3.7935712e-14f },
    { -2.5052108e-08f, -4.417623e-16f },
    { 1.6059044e-10f, -5.3525265e-18f },
    { -7.6471636e-13f, -1.22007105e-20f }
};

static const float supply_analysis_f32_DW_COS_[8][2] = {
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
static supply_analysis_f32_dw_t supply_analysis_f32_dw_series_(const float (*c)[2], const int n, const supply_analysis_f32_dw_t z)
{
    supply_analysis_f32_dw_t acc = supply_analysis_f32_dw_(c[n - 1][0], c[n - 1][1]);
    int k;
    for (k = n - 2; k >= 0; --k) {
        acc = supply_analysis_f32_dw_add_(supply_analysis_f32_dw_mul_(acc, z), supply_analysis_f32_dw_(c[k][0], c[k][1]));
    }
    return acc;
}

/*
 * sin x and cos x in double-word arithmetic, for |x| <= 6432.0f: x = k pi/2 + r with pi/2 in three
 * pieces (k P1 exact for |k| < 2^12), the Taylor series of sin r / r and cos r in r^2 to the first
 * term below 2^-48 at |r| = 0.8, and the quadrant of k. Above the bound: the libm values.
 */
static void supply_analysis_f32_dw_sincos_(const float x, supply_analysis_f32_dw_t *s, supply_analysis_f32_dw_t *c)
{
    float k;
    int q;
    supply_analysis_f32_dw_t r;
    supply_analysis_f32_dw_t z;
    supply_analysis_f32_dw_t sr;
    supply_analysis_f32_dw_t cr;
    if (!(fabsf(x) <= 6432.0f)) {
        *s = supply_analysis_f32_dw_(sinf(x), 0.0f);
        *c = supply_analysis_f32_dw_(cosf(x), 0.0f);
        return;
    }
    k = floorf(x * 0.63661975f + 0.5f);
    r = supply_analysis_f32_dw_add_(supply_analysis_f32_dw_(x - k * 1.5708008f, 0.0f), supply_analysis_f32_dw_neg_(supply_analysis_f32_dw_two_prod_(k, -4.454455e-06f)));
    r = supply_analysis_f32_dw_add_(r, supply_analysis_f32_dw_(-k * -1.6513996e-13f, 0.0f));
    z = supply_analysis_f32_dw_mul_(r, r);
    sr = supply_analysis_f32_dw_mul_(r, supply_analysis_f32_dw_series_(supply_analysis_f32_DW_SIN_, 8, z));
    cr = supply_analysis_f32_dw_series_(supply_analysis_f32_DW_COS_, 8, z);
    q = (int)(k - 4.0f * floorf(0.25f * k));
    switch (q) {
    case 1:
        *s = cr;
        *c = supply_analysis_f32_dw_neg_(sr);
        break;
    case 2:
        *s = supply_analysis_f32_dw_neg_(sr);
        *c = supply_analysis_f32_dw_neg_(cr);
        break;
    case 3:
        *s = supply_analysis_f32_dw_neg_(cr);
        *c = sr;
        break;
    default:
        *s = sr;
        *c = cr;
        break;
    }
}

/* (c a + s b, c b - s a): a plane rotation by -angle */
static void supply_analysis_f32_dw_rotate_(const supply_analysis_f32_dw_t c, const supply_analysis_f32_dw_t s, supply_analysis_f32_dw_t *a, supply_analysis_f32_dw_t *b)
{
    const supply_analysis_f32_dw_t x = supply_analysis_f32_dw_add_(supply_analysis_f32_dw_mul_(c, *a), supply_analysis_f32_dw_mul_(s, *b));
    *b = supply_analysis_f32_dw_add_(supply_analysis_f32_dw_mul_(c, *b), supply_analysis_f32_dw_neg_(supply_analysis_f32_dw_mul_(s, *a)));
    *a = x;
}

/* p_b = J(eta)^T p (codegen/extended.py jt_p) */
static void supply_analysis_f32_dw_jt_(const float eta[3], const float p[3], supply_analysis_f32_dw_t pb[3])
{
    supply_analysis_f32_dw_t s;
    supply_analysis_f32_dw_t c;
    int i;
    for (i = 0; i < 3; ++i) {
        pb[i] = supply_analysis_f32_dw_(p[i], 0.0f);
    }
    supply_analysis_f32_dw_sincos_(eta[2], &s, &c);
    supply_analysis_f32_dw_rotate_(c, s, &pb[0], &pb[1]);
}

/* M^-1 row-major: hi, lo, and hi split into halves m1 + m2 of at most 12 and 12 bits */
static const float supply_analysis_f32_DW_MINV_[9][4] = {
    { 1.4783276e-07f, 6.8723696e-15f, 1.4778925e-07f, 4.3513637e-11f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 9.0241926e-08f, -1.313118e-15f, 9.0221874e-08f, 2.0051516e-11f },
    { 6.894384e-10f, -1.0192141e-17f, 6.89397e-10f, 4.141132e-14f },
    { 0.0f, 0.0f, 0.0f, 0.0f },
    { 6.894384e-10f, -1.0192141e-17f, 6.89397e-10f, 4.141132e-14f },
    { 2.298663e-10f, -3.3351134e-18f, 2.2981794e-10f, 4.836409e-14f }
};

/* nu = M^-1 p_b, rounded once: Ogita, Rump and Oishi's Dot2 (the products split, each column once, the
   entries at generation time; the sums by TwoSum, their errors added in the working precision) */
static void supply_analysis_f32_dw_minv_(const supply_analysis_f32_dw_t pb[3], float nu[3])
{
    float x1[3];
    float x2[3];
    int i;
    int j;
    for (j = 0; j < 3; ++j) {
        x1[j] = supply_analysis_f32_dw_high_(pb[j].hi);
        x2[j] = pb[j].hi - x1[j];
    }
    for (i = 0; i < 3; ++i) {
        float s = 0.0f;
        float e = 0.0f;
        for (j = 0; j < 3; ++j) {
            const float *m = supply_analysis_f32_DW_MINV_[i * 3 + j];
            const float p = m[0] * pb[j].hi;
            const supply_analysis_f32_dw_t t = supply_analysis_f32_dw_two_sum_(s, p);
            s = t.hi;
            e += t.lo + (((((m[2] * x1[j] - p) + m[2] * x2[j]) + m[3] * x1[j]) + m[3] * x2[j]) + (m[1] * pb[j].hi + m[0] * pb[j].lo));
        }
        nu[i] = s + e;
    }
}

int supply_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[1];
        res[0] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = t0*t0;
        const float t2 = cosf(psi);
        const float t3 = t2*t2;
        const float t4 = -4.5768e+06f*t0*t2;
        const float t5 = 3.401568e+07f*t0;
        const float t6 = -3.401568e+07f*t2;
        float res[9];
        res[0] = 6.7644e+06f*t3 + 1.13412e+07f*t1;
        res[1] = t4;
        res[2] = t5;
        res[3] = t4;
        res[4] = 6.7644e+06f*t1 + 1.13412e+07f*t3;
        res[5] = t6;
        res[6] = t5;
        res[7] = t6;
        res[8] = 4.452378e+09f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 2u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float psi_dot = eta_dot[2];
        const float t2 = 9.1536e+06f*psi_dot*t0*t1;
        const float t3 = 4.5768e+06f*psi_dot;
        const float t4 = t3*t1*t1 - t3*t0*t0;
        const float t5 = 3.401568e+07f*psi_dot;
        const float t6 = t0*t5;
        const float t7 = t1*t5;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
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
        const float t2 = 4.5768e+06f*psi_dot*t0*t1;
        const float t3 = psi_dot*t1*t1;
        const float t4 = psi_dot*t0*t0;
        const float t5 = 6.7644e+06f*u;
        const float t6 = t1*t5;
        const float t7 = 1.13412e+07f*v;
        const float t8 = -t7 + 3.401568e+07f*psi_dot;
        const float t9 = t0*t5;
        float res[9];
        res[0] = t2;
        res[1] = 6.7644e+06f*t4 + 1.13412e+07f*t3;
        res[2] = -t6 + t0*t8;
        res[3] = -1.13412e+07f*t4 - 6.7644e+06f*t3;
        res[4] = -t2;
        res[5] = t9 + t1*t8;
        res[6] = t6 + t0*t7;
        res[7] = -t9 + 1.13412e+07f*t1*v;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -177607.88f*t0*t1;
        float res[9];
        res[0] = 77071.05f*t3 + 254678.94f*t2;
        res[1] = t4;
        res[2] = 2.0341591e+06f*t1;
        res[3] = t4;
        res[4] = 77071.05f*t2 + 254678.94f*t3;
        res[5] = -2.0341591e+06f*t0;
        res[6] = 672584.9f*t1;
        res[7] = -672584.9f*t0;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        float res[3];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 3u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 3u);
            return supply_analysis_f32_finite_(eta, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 3u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float u = t0*x_dot + t1*y_dot;
        const float v = t0*y_dot - t1*x_dot;
        const float t2 = 2.2884e+06f*u;
        const float psi_dot = eta_dot[2];
        const float t3 = -1.700784e+07f*psi_dot + 2.2884e+06f*v;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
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
        const float t2 = 9.0528e+06f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = -1.13412e+07f*v + 3.401568e+07f*psi_dot;
        const float t5 = 6.7644e+06f*u;
        const float t6 = 1.700784e+07f*psi_dot;
        const float t7 = t0*t6 + t1*t5;
        const float t8 = t1*t6;
        const float t9 = t0*t5;
        const float t10 = -t4;
        float res[9];
        res[0] = 0.0f;
        res[1] = t3;
        res[2] = -t7 + t0*t4;
        res[3] = -t3;
        res[4] = 0.0f;
        res[5] = t9 - t8 + t1*t4;
        res[6] = t7 + t0*t10;
        res[7] = t8 - t9 + t1*t10;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(eta_dot, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        supply_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        supply_analysis_f32_dw_jt_(eta, p, pb_dw);
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -177607.88f*t0*t1;
        const float t5 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t6 = 6.7644e+06f*u;
        const float t7 = t6 - 2.0341591e+06f;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t8 = p_n1*t0 + p_n2*t1;
        const float t9 = p_n2*t0 - p_n1*t1;
        const float t10 = t0*t9 + t1*t8;
        const float t11 = t1*t9;
        const float t12 = t0*t8;
        const float t13 = -t6 - 672584.9f;
        const float t14 = -t5;
        float res[9];
        res[0] = 77071.05f*t3 + 254678.94f*t2;
        res[1] = t4;
        res[2] = t10 + t0*t5 - t1*t7;
        res[3] = t4;
        res[4] = 77071.05f*t2 + 254678.94f*t3;
        res[5] = t11 - t12 + t0*t7 + t1*t5;
        res[6] = -t10 + t0*t14 - t1*t13;
        res[7] = t12 - t11 + t0*t13 + t1*t14;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        supply_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        supply_analysis_f32_dw_jt_(eta, p, pb_dw);
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = 4.5768e+06f*r*t0*t1;
        const float t3 = r*t1*t1;
        const float t4 = r*t0*t0;
        const float t5 = p_b1*t1;
        const float t6 = -p_b2 - 3.401568e+07f*r;
        const float t7 = p_b1*t0;
        float res[9];
        res[0] = -t2;
        res[1] = 6.7644e+06f*t3 + 1.13412e+07f*t4;
        res[2] = -t5 + t0*t6;
        res[3] = -1.13412e+07f*t3 - 6.7644e+06f*t4;
        res[4] = t2;
        res[5] = t7 + t1*t6;
        res[6] = t5 + p_b2*t0;
        res[7] = -t7 + p_b2*t1;
        res[8] = 0.0f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        supply_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        supply_analysis_f32_dw_jt_(eta, p, pb_dw);
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = 9.0528e+06f*r;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = p_b1*t1;
        const float t5 = p_b2 + 1.700784e+07f*r;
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
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -177607.88f*t0*t1;
        float res[9];
        res[0] = 77071.05f*t3 + 254678.94f*t2;
        res[1] = t4;
        res[2] = 2.0341591e+06f*t1;
        res[3] = t4;
        res[4] = 77071.05f*t2 + 254678.94f*t3;
        res[5] = -2.0341591e+06f*t0;
        res[6] = 672584.9f*t1;
        res[7] = -672584.9f*t0;
        res[8] = 3.8500726e+08f;
        if (!supply_analysis_f32_finite_(res, 9u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 9u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 9u);
    }
    return SUPPLY_OK;
}

int supply_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const supply_analysis_f32_dw_t pb_dw[3] = { { p_b[0], 0.0f }, { p_b[1], 0.0f }, { p_b[2], 0.0f } };
        float nu_dw[3];
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p_b, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        supply_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        supply_analysis_f32_dw_jt_(eta, p, pb_dw);
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float p_b1 = pb_dw[0].hi;
        const float p_b2 = pb_dw[1].hi;
        const float p_b3 = pb_dw[2].hi;
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        float res[1];
        res[0] = 0.5f*p_b1*u + 0.5f*p_b2*v + 0.5f*p_b3*r;
        if (!supply_analysis_f32_finite_(res, 1u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 1u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 1u);
    }
    return SUPPLY_OK;
}

int supply_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        supply_analysis_f32_dw_t pb_dw[3];
        float nu_dw[3];
        supply_analysis_f32_dw_jt_(eta, p, pb_dw);
        supply_analysis_f32_dw_minv_(pb_dw, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float r = nu_dw[2];
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float x_dot = t0*u - t1*v;
        const float y_dot = t0*v + t1*u;
        const float t2 = t1*t1;
        const float t3 = t0*t0;
        const float t4 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t5 = 6.7644e+06f*u;
        const float t6 = t5 - 2.0341591e+06f;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float t7 = p_n1*t0 + p_n2*t1;
        const float t8 = p_n2*t0 - p_n1*t1;
        const float t9 = t0*t8 + t1*t7;
        const float t10 = t1*t8;
        const float t11 = t0*t7;
        const float t12 = -t5 - 672584.9f;
        const float t13 = -t4;
        float res[6];
        res[0] = x_dot;
        res[1] = y_dot;
        res[2] = r;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        res[3] = t0*tau1 - r*(t9 + t0*t4 - t1*t6) - t1*tau2 - x_dot*(77071.05f*t3 + 254678.94f*t2) + 177607.88f*t0*t1*y_dot;
        res[4] = t0*tau2 + t1*tau1 - r*(t10 - t11 + t0*t6 + t1*t4) - y_dot*(77071.05f*t2 + 254678.94f*t3) + 177607.88f*t0*t1*x_dot;
        const float tau3 = tau[2];
        res[5] = tau3 - 3.8500726e+08f*r + t7*v - t8*u - x_dot*(-t9 + t0*t13 - t1*t12) - y_dot*(t11 - t10 + t0*t12 + t1*t13);
        if (!supply_analysis_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            supply_analysis_f32_zero_(out, 6u);
            return supply_analysis_f32_finite_(eta, 3u) && supply_analysis_f32_finite_(p, 3u) && supply_analysis_f32_finite_(tau, 3u) ? SUPPLY_ERR_RANGE : SUPPLY_ERR_NONFINITE;
        }
        supply_analysis_f32_copy_(out, res, 6u);
    }
    return SUPPLY_OK;
}
