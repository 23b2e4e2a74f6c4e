/*
 * rexrov_f32.c: rexrov (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: rexrov_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "rexrov_f32.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

static void rexrov_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static void rexrov_f32_copy_(float *out, const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = x[i];
    }
}

static int rexrov_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

/* sin(j h) and cos(j h), h = 2 pi / 64, j = 0 .. 63: the table of rexrov_f32_sincos_ */
static const float rexrov_f32_sincos_table_[64][2] = {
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
static inline void rexrov_f32_sincos_(float x, float *s, float *c)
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
        const float *t = rexrov_f32_sincos_table_[(unsigned int)k & 63u];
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


/* nu = M^-1 p_b, rounded once */
static void rexrov_f32_dw_minv_(const float p[6], float nu[6])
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
            const float pr = 0.00038138093f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00038135052f) * x1_0 - pr) + (0.00038135052f) * x2_0) + (3.0413503e-08f) * x1_0) + (3.0413503e-08f) * x2_0) + ((9.995352e-12f) * h[0] + (0.00038138093f) * l[0]));
            s = t;
        }
        {
            const float pr = 1.1109436e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_1 - pr) + (1.1106022e-06f) * x2_1) + (3.4140157e-10f) * x1_1) + (3.4140157e-10f) * x2_1) + ((-2.8255743e-14f) * h[1] + (1.1109436e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 9.984353e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_2 - pr) + (9.983778e-06f) * x2_2) + (5.7480065e-10f) * x1_2) + (5.7480065e-10f) * x2_2) + ((1.206218e-13f) * h[2] + (9.984353e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -3.0824172e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_3 - pr) + (-3.0817464e-06f) * x2_3) + (-6.7075234e-10f) * x1_3) + (-6.7075234e-10f) * x2_3) + ((3.0119204e-15f) * h[3] + (-3.0824172e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.0906067e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_4 - pr) + (4.0903687e-05f) * x2_4) + (2.3792381e-09f) * x1_4) + (2.3792381e-09f) * x2_4) + ((-5.762369e-13f) * h[4] + (4.0906067e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.9489136e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_5 - pr) + (2.9485673e-06f) * x2_5) + (3.462901e-10f) * x1_5) + (3.462901e-10f) * x2_5) + ((-2.518078e-14f) * h[5] + (2.9489136e-06f) * l[5]));
            s = t;
        }
        nu[0] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 1.1109436e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((1.1106022e-06f) * x1_0 - pr) + (1.1106022e-06f) * x2_0) + (3.4140157e-10f) * x1_0) + (3.4140157e-10f) * x2_0) + ((-2.8255743e-14f) * h[0] + (1.1109436e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = 0.00034230947f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00034224987f) * x1_1 - pr) + (0.00034224987f) * x2_1) + (5.9604645e-08f) * x1_1) + (5.9604645e-08f) * x2_1) + ((-6.1569708e-12f) * h[1] + (0.00034230947f) * l[1]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_2 - pr) + (-2.9811636e-06f) * x2_2) + (-4.73392e-10f) * x1_2) + (-4.73392e-10f) * x2_2) + ((-7.610873e-14f) * h[2] + (-2.981637e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_3 - pr) + (-0.00013244152f) * x2_3) + (-3.3411197e-08f) * x1_3) + (-3.3411197e-08f) * x2_3) + ((-4.5544783e-12f) * h[3] + (-0.00013247493f) * l[3]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_4 - pr) + (-2.73576e-07f) * x2_4) + (-2.643219e-11f) * x1_4) + (-2.643219e-11f) * x2_4) + ((1.2592111e-14f) * h[4] + (-2.7360244e-07f) * l[4]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_5 - pr) + (-2.5197864e-05f) * x2_5) + (-2.2901077e-09f) * x1_5) + (-2.2901077e-09f) * x2_5) + ((7.3854676e-13f) * h[5] + (-2.5200154e-05f) * l[5]));
            s = t;
        }
        nu[1] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 9.984353e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((9.983778e-06f) * x1_0 - pr) + (9.983778e-06f) * x2_0) + (5.7480065e-10f) * x1_0) + (5.7480065e-10f) * x2_0) + ((1.206218e-13f) * h[0] + (9.984353e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.981637e-06f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.9811636e-06f) * x1_1 - pr) + (-2.9811636e-06f) * x2_1) + (-4.73392e-10f) * x1_1) + (-4.73392e-10f) * x2_1) + ((-7.610873e-14f) * h[1] + (-2.981637e-06f) * l[1]));
            s = t;
        }
        {
            const float pr = 0.00018440242f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00018435717f) * x1_2 - pr) + (0.00018435717f) * x2_2) + (4.5256456e-08f) * x1_2) + (4.5256456e-08f) * x2_2) + ((5.9252213e-12f) * h[2] + (0.00018440242f) * l[2]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_3 - pr) + (4.6694186e-07f) * x2_3) + (6.448886e-11f) * x1_3) + (6.448886e-11f) * x2_3) + ((1.1779635e-14f) * h[3] + (4.6700634e-07f) * l[3]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_4 - pr) + (4.452467e-05f) * x2_4) + (1.12486305e-08f) * x1_4) + (1.12486305e-08f) * x2_4) + ((9.269656e-13f) * h[4] + (4.453592e-05f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_5 - pr) + (-1.9464642e-06f) * x2_5) + (-1.2823875e-10f) * x1_5) + (-1.2823875e-10f) * x2_5) + ((7.256473e-14f) * h[5] + (-1.9465924e-06f) * l[5]));
            s = t;
        }
        nu[2] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = -3.0824172e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-3.0817464e-06f) * x1_0 - pr) + (-3.0817464e-06f) * x2_0) + (-6.7075234e-10f) * x1_0) + (-6.7075234e-10f) * x2_0) + ((3.0119204e-15f) * h[0] + (-3.0824172e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -0.00013247493f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-0.00013244152f) * x1_1 - pr) + (-0.00013244152f) * x2_1) + (-3.3411197e-08f) * x1_1) + (-3.3411197e-08f) * x2_1) + ((-4.5544783e-12f) * h[1] + (-0.00013247493f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.6700634e-07f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.6694186e-07f) * x1_2 - pr) + (4.6694186e-07f) * x2_2) + (6.448886e-11f) * x1_2) + (6.448886e-11f) * x2_2) + ((1.1779635e-14f) * h[2] + (4.6700634e-07f) * l[2]));
            s = t;
        }
        {
            const float pr = 0.0009946474f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0009942055f) * x1_3 - pr) + (0.0009942055f) * x2_3) + (4.4191256e-07f) * x1_3) + (4.4191256e-07f) * x2_3) + ((9.062461e-12f) * h[3] + (0.0009946474f) * l[3]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_4 - pr) + (6.271526e-06f) * x2_4) + (1.1132215e-09f) * x1_4) + (1.1132215e-09f) * x2_4) + ((-1.7792477e-13f) * h[4] + (6.2726394e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_5 - pr) + (2.2493303e-05f) * x2_5) + (2.3628672e-09f) * x1_5) + (2.3628672e-09f) * x2_5) + ((-1.0559781e-13f) * h[5] + (2.2495666e-05f) * l[5]));
            s = t;
        }
        nu[3] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 4.0906067e-05f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.0903687e-05f) * x1_0 - pr) + (4.0903687e-05f) * x2_0) + (2.3792381e-09f) * x1_0) + (2.3792381e-09f) * x2_0) + ((-5.762369e-13f) * h[0] + (4.0906067e-05f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.7360244e-07f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.73576e-07f) * x1_1 - pr) + (-2.73576e-07f) * x2_1) + (-2.643219e-11f) * x1_1) + (-2.643219e-11f) * x2_1) + ((1.2592111e-14f) * h[1] + (-2.7360244e-07f) * l[1]));
            s = t;
        }
        {
            const float pr = 4.453592e-05f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((4.452467e-05f) * x1_2 - pr) + (4.452467e-05f) * x2_2) + (1.12486305e-08f) * x1_2) + (1.12486305e-08f) * x2_2) + ((9.269656e-13f) * h[2] + (4.453592e-05f) * l[2]));
            s = t;
        }
        {
            const float pr = 6.2726394e-06f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((6.271526e-06f) * x1_3 - pr) + (6.271526e-06f) * x2_3) + (1.1132215e-09f) * x1_3) + (1.1132215e-09f) * x2_3) + ((-1.7792477e-13f) * h[3] + (6.2726394e-06f) * l[3]));
            s = t;
        }
        {
            const float pr = 0.000625609f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.00062537193f) * x1_4 - pr) + (0.00062537193f) * x2_4) + (2.370798e-07f) * x1_4) + (2.370798e-07f) * x2_4) + ((-2.3052098e-11f) * h[4] + (0.000625609f) * l[4]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_5 - pr) + (-1.0854565e-06f) * x2_5) + (-2.7591796e-10f) * x1_5) + (-2.7591796e-10f) * x2_5) + ((-3.9751632e-14f) * h[5] + (-1.0857324e-06f) * l[5]));
            s = t;
        }
        nu[4] = s + err;
    }
    {
        float s = 0.0f;
        float err = 0.0f;
        {
            const float pr = 2.9489136e-06f * h[0];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.9485673e-06f) * x1_0 - pr) + (2.9485673e-06f) * x2_0) + (3.462901e-10f) * x1_0) + (3.462901e-10f) * x2_0) + ((-2.518078e-14f) * h[0] + (2.9489136e-06f) * l[0]));
            s = t;
        }
        {
            const float pr = -2.5200154e-05f * h[1];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-2.5197864e-05f) * x1_1 - pr) + (-2.5197864e-05f) * x2_1) + (-2.2901077e-09f) * x1_1) + (-2.2901077e-09f) * x2_1) + ((7.3854676e-13f) * h[1] + (-2.5200154e-05f) * l[1]));
            s = t;
        }
        {
            const float pr = -1.9465924e-06f * h[2];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.9464642e-06f) * x1_2 - pr) + (-1.9464642e-06f) * x2_2) + (-1.2823875e-10f) * x1_2) + (-1.2823875e-10f) * x2_2) + ((7.256473e-14f) * h[2] + (-1.9465924e-06f) * l[2]));
            s = t;
        }
        {
            const float pr = 2.2495666e-05f * h[3];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((2.2493303e-05f) * x1_3 - pr) + (2.2493303e-05f) * x2_3) + (2.3628672e-09f) * x1_3) + (2.3628672e-09f) * x2_3) + ((-1.0559781e-13f) * h[3] + (2.2495666e-05f) * l[3]));
            s = t;
        }
        {
            const float pr = -1.0857324e-06f * h[4];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((-1.0854565e-06f) * x1_4 - pr) + (-1.0854565e-06f) * x2_4) + (-2.7591796e-10f) * x1_4) + (-2.7591796e-10f) * x2_4) + ((-3.9751632e-14f) * h[4] + (-1.0857324e-06f) * l[4]));
            s = t;
        }
        {
            const float pr = 0.0010943204f * h[5];
            const float t = s + pr;
            const float z = t - s;
            err += ((s - (t - z)) + (pr - z)) + ((((((0.0010938644f) * x1_5 - pr) + (0.0010938644f) * x2_5) + (4.5599882e-07f) * x1_5) + (4.5599882e-07f) * x2_5) + ((-3.733931e-11f) * h[5] + (0.0010943204f) * l[5]));
            s = t;
        }
        nu[5] = s + err;
    }
}

int rexrov_f32_J(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t4;
        float t2;
        rexrov_f32_sincos_(phi, &t4, &t2);
        const float psi = eta[5];
        float t1;
        float t0;
        rexrov_f32_sincos_(psi, &t1, &t0);
        const float theta = eta[4];
        float t3;
        float cth;
        rexrov_f32_sincos_(theta, &t3, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(out, 36u);
            return rexrov_f32_finite_(eta, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float t5 = t0*t4;
        const float t6 = t1*t4;
        const float t7 = t0*t2;
        const float t8 = 1.0f/cth;
        const float t9 = t4*t8;
        const float t10 = t2*t8;
        float res[36];
        res[0] = cth*t0;
        res[1] = t3*t5 - t1*t2;
        res[2] = t6 + t3*t7;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = cth*t1;
        res[7] = t7 + t3*t6;
        res[8] = -t5 + t1*t2*t3;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = -t3;
        res[13] = cth*t4;
        res[14] = cth*t2;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        res[21] = 1.0f;
        res[22] = t3*t9;
        res[23] = t10*t3;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        res[28] = t2;
        res[29] = -t4;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = 0.0f;
        res[34] = t9;
        res[35] = t10;
        if (!rexrov_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(out, 36u);
            return rexrov_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_mass_matrix(float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    {
        out[0] = 2642.66f;
        out[1] = -6.8773f;
        out[2] = -103.32f;
        out[3] = 8.5426f;
        out[4] = -165.54f;
        out[5] = -7.8033f;
        out[6] = -6.8773f;
        out[7] = 3084.87f;
        out[8] = 51.29f;
        out[9] = 409.44f;
        out[10] = -5.8488f;
        out[11] = 62.726f;
        out[12] = -103.32f;
        out[13] = 51.29f;
        out[14] = 5522.77f;
        out[15] = 6.1112f;
        out[16] = -386.42f;
        out[17] = 10.7745f;
        out[18] = 8.5426f;
        out[19] = 409.44f;
        out[20] = 6.1112f;
        out[21] = 1060.29f;
        out[22] = -11.467f;
        out[23] = -12.391f;
        out[24] = -165.54f;
        out[25] = -5.8488f;
        out[26] = -386.42f;
        out[27] = -11.467f;
        out[28] = 1636.89f;
        out[29] = 1.4838f;
        out[30] = -7.8033f;
        out[31] = 62.726f;
        out[32] = 10.7745f;
        out[33] = -12.391f;
        out[34] = 1.4838f;
        out[35] = 915.55f;
    }
    return REXROV_OK;
}

int rexrov_f32_coriolis(const float nu[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (nu == NULL) {
        rexrov_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    {
        const float u = nu[0];
        const float v = nu[1];
        const float w = nu[2];
        const float p = nu[3];
        const float q = nu[4];
        const float r = nu[5];
        const float t0 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float t1 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t2 = -t1;
        const float t3 = -t0;
        const float t4 = -2642.66f*u - 8.5426f*p + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t5 = -t4;
        const float t6 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t7 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float t8 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        float res[36];
        res[0] = 0.0f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = 0.0f;
        res[4] = t0;
        res[5] = t2;
        res[6] = 0.0f;
        res[7] = 0.0f;
        res[8] = 0.0f;
        res[9] = t3;
        res[10] = 0.0f;
        res[11] = t5;
        res[12] = 0.0f;
        res[13] = 0.0f;
        res[14] = 0.0f;
        res[15] = t1;
        res[16] = t4;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = t0;
        res[20] = t2;
        res[21] = 0.0f;
        res[22] = t6;
        res[23] = t7;
        res[24] = t3;
        res[25] = 0.0f;
        res[26] = t5;
        res[27] = -t6;
        res[28] = 0.0f;
        res[29] = t8;
        res[30] = t1;
        res[31] = t4;
        res[32] = 0.0f;
        res[33] = -t7;
        res[34] = -t8;
        res[35] = 0.0f;
        if (!rexrov_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(out, 36u);
            return rexrov_f32_finite_(nu, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_damping(const float nu[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (nu == NULL) {
        rexrov_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    {
        float res[36];
        const float u = nu[0];
        res[0] = 748.22f*fabsf(u) + 74.82f;
        res[1] = 0.0f;
        res[2] = 0.0f;
        res[3] = 0.0f;
        res[4] = 0.0f;
        res[5] = 0.0f;
        res[6] = 0.0f;
        const float v = nu[1];
        res[7] = 992.53f*fabsf(v) + 69.48f;
        res[8] = 0.0f;
        res[9] = 0.0f;
        res[10] = 0.0f;
        res[11] = 0.0f;
        res[12] = 0.0f;
        res[13] = 0.0f;
        const float w = nu[2];
        res[14] = 1821.01f*fabsf(w) + 728.4f;
        res[15] = 0.0f;
        res[16] = 0.0f;
        res[17] = 0.0f;
        res[18] = 0.0f;
        res[19] = 0.0f;
        res[20] = 0.0f;
        const float p = nu[3];
        res[21] = 672.0f*fabsf(p) + 268.8f;
        res[22] = 0.0f;
        res[23] = 0.0f;
        res[24] = 0.0f;
        res[25] = 0.0f;
        res[26] = 0.0f;
        res[27] = 0.0f;
        const float q = nu[4];
        res[28] = 774.44f*fabsf(q) + 309.77f;
        res[29] = 0.0f;
        res[30] = 0.0f;
        res[31] = 0.0f;
        res[32] = 0.0f;
        res[33] = 0.0f;
        res[34] = 0.0f;
        const float r = nu[5];
        res[35] = 523.27f*fabsf(r) + 105.0f;
        if (!rexrov_f32_finite_(res, 36u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(out, 36u);
            return rexrov_f32_finite_(nu, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(out, res, 36u);
    }
    return REXROV_OK;
}

int rexrov_f32_restoring(const float eta[6], float out[6])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_f32_zero_(out, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(out, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t1;
        float cos_phi;
        rexrov_f32_sincos_(phi, &t1, &cos_phi);
        const float theta = eta[4];
        float t0;
        float t2;
        rexrov_f32_sincos_(theta, &t0, &t2);
        const float t3 = 263.51f*t2;
        float res[6];
        res[0] = -263.51f*t0;
        res[1] = t1*t3;
        res[2] = cos_phi*t3;
        res[3] = 5561.478f*t1*t2;
        res[4] = 5561.478f*t0;
        res[5] = 0.0f;
        if (!rexrov_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(out, 6u);
            return rexrov_f32_finite_(eta, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(out, res, 6u);
    }
    return REXROV_OK;
}

int rexrov_f32_f_body(const float eta[6], const float p_b[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        rexrov_f32_zero_(out, 12u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(out, 12u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t2;
        float t6;
        rexrov_f32_sincos_(phi, &t2, &t6);
        const float psi = eta[5];
        float t3;
        float t0;
        rexrov_f32_sincos_(psi, &t3, &t0);
        const float theta = eta[4];
        float t5;
        float cth;
        rexrov_f32_sincos_(theta, &t5, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(out, 12u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(p_b, 6u) && rexrov_f32_finite_(tau, 6u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        float nu_dw[6];
        rexrov_f32_dw_minv_(p_b, nu_dw);
        const float u = nu_dw[0];
        const float v = nu_dw[1];
        const float w = nu_dw[2];
        const float p = nu_dw[3];
        const float q = nu_dw[4];
        const float r = nu_dw[5];
        const float t1 = cth*u;
        const float t4 = t2*t3;
        const float t7 = t0*t6;
        const float t8 = t0*t2;
        const float t9 = cth*t2;
        const float t10 = cth*t6;
        const float t11 = 1.0f/cth;
        const float t12 = q*t11*t2;
        const float t13 = r*t11*t6;
        const float t14 = 5561.478f*t5;
        float res[12];
        res[0] = t0*t1 + v*(t5*t8 - t3*t6) + w*(t4 + t5*t7);
        res[1] = t1*t3 + v*(t7 + t4*t5) + w*(-t8 + t3*t5*t6);
        res[2] = t10*w + t9*v - t5*u;
        res[3] = p + t12*t5 + t13*t5;
        res[4] = q*t6 - r*t2;
        res[5] = t12 + t13;
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float tau1 = tau[0];
        res[6] = tau1 + 263.51f*t5 + p_b2*r - p_b3*q - u*(748.22f*fabsf(u) + 74.82f);
        const float p_b1 = p_b[0];
        const float tau2 = tau[1];
        res[7] = tau2 - 263.51f*t9 + p*p_b3 - p_b1*r - v*(992.53f*fabsf(v) + 69.48f);
        const float tau3 = tau[2];
        res[8] = tau3 - 263.51f*t10 + p_b1*q - p*p_b2 - w*(1821.01f*fabsf(w) + 728.4f);
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        const float tau4 = tau[3];
        res[9] = tau4 - 5561.478f*t9 + p_b2*w + p_b5*r - p*(672.0f*fabsf(p) + 268.8f) - p_b3*v - p_b6*q;
        const float p_b4 = p_b[3];
        const float tau5 = tau[4];
        res[10] = tau5 + p*p_b6 + p_b3*u - p_b1*w - p_b4*r - q*(774.44f*fabsf(q) + 309.77f) - t14*t2*t2 - t14*t6*t6;
        const float tau6 = tau[5];
        res[11] = tau6 + p_b1*v + p_b4*q - p*p_b5 - p_b2*u - r*(523.27f*fabsf(r) + 105.0f);
        if (!rexrov_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(out, 12u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(p_b, 6u) && rexrov_f32_finite_(tau, 6u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(out, res, 12u);
    }
    return REXROV_OK;
}

int rexrov_f32_tau_body(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const rexrov_f32_gains_t *gains, float tau[6])
{
    if (tau == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        rexrov_f32_zero_(tau, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(tau, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t7;
        float t9;
        rexrov_f32_sincos_(phi, &t7, &t9);
        const float psi = eta[5];
        float t5;
        float t3;
        rexrov_f32_sincos_(psi, &t5, &t3);
        const float theta = eta[4];
        float t2;
        float cth;
        rexrov_f32_sincos_(theta, &t2, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(tau, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float z = eta[2];
        const float eta_d3 = eta_d[2];
        const float e3 = z - eta_d3;
        const float t0 = 0.15915494f;
        const float t1 = 6.2831855f;
        const float eta_d4 = eta_d[3];
        const float e4 = phi - eta_d4 - t1*floorf(t0*(phi - eta_d4 + 3.1415927f));
        const float eta_d5 = eta_d[4];
        const float e5 = theta - eta_d5 - t1*floorf(t0*(theta - eta_d5 + 3.1415927f));
        const float eta_d6 = eta_d[5];
        const float e6 = psi - eta_d6 - t1*floorf(t0*(psi - eta_d6 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float Lambda_14 = gains->Lambda[3];
        const float Lambda_15 = gains->Lambda[4];
        const float Lambda_16 = gains->Lambda[5];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[6];
        const float Lambda_22 = gains->Lambda[7];
        const float Lambda_23 = gains->Lambda[8];
        const float Lambda_24 = gains->Lambda[9];
        const float Lambda_25 = gains->Lambda[10];
        const float Lambda_26 = gains->Lambda[11];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[12];
        const float Lambda_32 = gains->Lambda[13];
        const float Lambda_33 = gains->Lambda[14];
        const float Lambda_34 = gains->Lambda[15];
        const float Lambda_35 = gains->Lambda[16];
        const float Lambda_36 = gains->Lambda[17];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6;
        const float eta_d_dot4 = eta_d_dot[3];
        const float Lambda_41 = gains->Lambda[18];
        const float Lambda_42 = gains->Lambda[19];
        const float Lambda_43 = gains->Lambda[20];
        const float Lambda_44 = gains->Lambda[21];
        const float Lambda_45 = gains->Lambda[22];
        const float Lambda_46 = gains->Lambda[23];
        const float v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6;
        const float eta_d_dot5 = eta_d_dot[4];
        const float Lambda_51 = gains->Lambda[24];
        const float Lambda_52 = gains->Lambda[25];
        const float Lambda_53 = gains->Lambda[26];
        const float Lambda_54 = gains->Lambda[27];
        const float Lambda_55 = gains->Lambda[28];
        const float Lambda_56 = gains->Lambda[29];
        const float v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6;
        const float eta_d_dot6 = eta_d_dot[5];
        const float Lambda_61 = gains->Lambda[30];
        const float Lambda_62 = gains->Lambda[31];
        const float Lambda_63 = gains->Lambda[32];
        const float Lambda_64 = gains->Lambda[33];
        const float Lambda_65 = gains->Lambda[34];
        const float Lambda_66 = gains->Lambda[35];
        const float v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6;
        const float t4 = cth*t3;
        const float t6 = cth*t5;
        const float nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3;
        const float t8 = cth*v_ref3;
        const float t10 = t3*t9;
        const float t11 = t5*t7;
        const float t12 = t10 + t11*t2;
        const float t13 = t3*t7;
        const float t14 = t13*t2 - t5*t9;
        const float nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8;
        const float t15 = t11 + t10*t2;
        const float t16 = -t13 + t2*t5*t9;
        const float nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9;
        const float t17 = t2*v_ref6;
        const float nu_r4 = v_ref4 - t17;
        const float t18 = cth*v_ref6;
        const float nu_r5 = t18*t7 + t9*v_ref5;
        const float nu_r6 = t18*t9 - t7*v_ref5;
        const float u = nu[0];
        const float v = nu[1];
        const float w = nu[2];
        const float eta_dot_m1 = t14*v + t15*w + t4*u;
        const float eta_dot_m2 = t12*v + t16*w + t6*u;
        const float t19 = cth*t7;
        const float t20 = cth*t9;
        const float eta_dot_m3 = t19*v + t20*w - t2*u;
        const float t21 = 1.0f/cth;
        const float q = nu[4];
        const float r = nu[5];
        const float t22 = t21*(q*t7 + r*t9);
        const float p = nu[3];
        const float eta_dot_m4 = p + t2*t22;
        const float eta_dot_m5 = q*t9 - r*t7;
        const float e_dot1 = eta_dot_m1 - eta_d_dot1;
        const float e_dot2 = eta_dot_m2 - eta_d_dot2;
        const float e_dot3 = eta_dot_m3 - eta_d_dot3;
        const float e_dot4 = eta_dot_m4 - eta_d_dot4;
        const float e_dot5 = eta_dot_m5 - eta_d_dot5;
        const float e_dot6 = t22 - eta_d_dot6;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float t23 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t24 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t25 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6;
        const float nu_r_dot1 = nu_r2*r + t24*t4 + t25*t6 - nu_r3*q - t2*t23;
        const float nu_r_dot2 = nu_r3*p + t12*t25 + t14*t24 + t19*t23 - nu_r1*r;
        const float nu_r_dot3 = nu_r1*q + t15*t24 + t16*t25 + t20*t23 - nu_r2*p;
        const float eta_d_ddot6 = eta_d_ddot[5];
        const float t26 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6;
        const float eta_d_ddot4 = eta_d_ddot[3];
        const float nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t26;
        const float t27 = eta_dot_m5*t17;
        const float eta_d_ddot5 = eta_d_ddot[4];
        const float t28 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6;
        const float nu_r_dot5 = eta_dot_m4*nu_r6 + t19*t26 + t28*t9 - t27*t7;
        const float nu_r_dot6 = -eta_dot_m4*nu_r5 - t27*t9 - t28*t7 + cth*t26*t9;
        const float p_m1 = -7.8033f*r - 6.8773f*v - 165.54f*q - 103.32f*w + 8.5426f*p + 2642.66f*u;
        const float p_m2 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float p_m3 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float p_m4 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float p_m5 = -386.42f*w - 11.467f*p - 165.54f*u - 5.8488f*v + 1.4838f*r + 1636.89f*q;
        const float p_m6 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Pi_14 = gains->Pi[3];
        const float Pi_15 = gains->Pi[4];
        const float Pi_16 = gains->Pi[5];
        const float w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6;
        const float Pi_21 = gains->Pi[6];
        const float Pi_22 = gains->Pi[7];
        const float Pi_23 = gains->Pi[8];
        const float Pi_24 = gains->Pi[9];
        const float Pi_25 = gains->Pi[10];
        const float Pi_26 = gains->Pi[11];
        const float w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6;
        const float Pi_31 = gains->Pi[12];
        const float Pi_32 = gains->Pi[13];
        const float Pi_33 = gains->Pi[14];
        const float Pi_34 = gains->Pi[15];
        const float Pi_35 = gains->Pi[16];
        const float Pi_36 = gains->Pi[17];
        const float w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51f;
        const float Pi_41 = gains->Pi[18];
        const float Pi_42 = gains->Pi[19];
        const float Pi_43 = gains->Pi[20];
        const float Pi_44 = gains->Pi[21];
        const float Pi_45 = gains->Pi[22];
        const float Pi_46 = gains->Pi[23];
        const float w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478f*cth*t7;
        const float Pi_51 = gains->Pi[24];
        const float Pi_52 = gains->Pi[25];
        const float Pi_53 = gains->Pi[26];
        const float Pi_54 = gains->Pi[27];
        const float Pi_55 = gains->Pi[28];
        const float Pi_56 = gains->Pi[29];
        const float w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478f*t2*t9;
        const float Pi_61 = gains->Pi[30];
        const float Pi_62 = gains->Pi[31];
        const float Pi_63 = gains->Pi[32];
        const float Pi_64 = gains->Pi[33];
        const float Pi_65 = gains->Pi[34];
        const float Pi_66 = gains->Pi[35];
        const float w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6;
        const float tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3;
        const float tau_fb2 = t12*w_fb2 + t14*w_fb1 + t19*w_fb3;
        const float tau_fb3 = t15*w_fb1 + t16*w_fb2 + t20*w_fb3;
        const float t29 = w_fb6 + t2*w_fb4;
        const float tau_fb5 = t9*w_fb5 + t21*t29*t7;
        const float tau_fb6 = -t7*w_fb5 + t21*t29*t9;
        const float t30 = u - nu_r1;
        const float t31 = v - nu_r2;
        const float t32 = w - nu_r3;
        const float t33 = p - nu_r4;
        const float t34 = q - nu_r5;
        const float t35 = r - nu_r6;
        float res[6];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float Kd_14 = gains->Kd[3];
        const float Kd_15 = gains->Kd[4];
        const float Kd_16 = gains->Kd[5];
        res[0] = tau_fb1 - 7.8033f*nu_r_dot6 - 6.8773f*nu_r_dot2 - 165.54f*nu_r_dot5 - 103.32f*nu_r_dot3 + 8.5426f*nu_r_dot4 + 2642.66f*nu_r_dot1 + nu_r1*(748.22f*fabsf(u) + 74.82f) + nu_r5*p_m3 - Kd_11*t30 - Kd_12*t31 - Kd_13*t32 - Kd_14*t33 - Kd_15*t34 - Kd_16*t35 - nu_r6*p_m2;
        const float Kd_21 = gains->Kd[6];
        const float Kd_22 = gains->Kd[7];
        const float Kd_23 = gains->Kd[8];
        const float Kd_24 = gains->Kd[9];
        const float Kd_25 = gains->Kd[10];
        const float Kd_26 = gains->Kd[11];
        res[1] = tau_fb2 - 6.8773f*nu_r_dot1 - 5.8488f*nu_r_dot5 + 51.29f*nu_r_dot3 + 409.44f*nu_r_dot4 + 62.726f*nu_r_dot6 + 3084.87f*nu_r_dot2 + nu_r2*(992.53f*fabsf(v) + 69.48f) + nu_r6*p_m1 - Kd_21*t30 - Kd_22*t31 - Kd_23*t32 - Kd_24*t33 - Kd_25*t34 - Kd_26*t35 - nu_r4*p_m3;
        const float Kd_31 = gains->Kd[12];
        const float Kd_32 = gains->Kd[13];
        const float Kd_33 = gains->Kd[14];
        const float Kd_34 = gains->Kd[15];
        const float Kd_35 = gains->Kd[16];
        const float Kd_36 = gains->Kd[17];
        res[2] = tau_fb3 - 386.42f*nu_r_dot5 - 103.32f*nu_r_dot1 + 51.29f*nu_r_dot2 + 6.1112f*nu_r_dot4 + 10.7745f*nu_r_dot6 + 5522.77f*nu_r_dot3 + nu_r3*(1821.01f*fabsf(w) + 728.4f) + nu_r4*p_m2 - Kd_31*t30 - Kd_32*t31 - Kd_33*t32 - Kd_34*t33 - Kd_35*t34 - Kd_36*t35 - nu_r5*p_m1;
        const float Kd_41 = gains->Kd[18];
        const float Kd_42 = gains->Kd[19];
        const float Kd_43 = gains->Kd[20];
        const float Kd_44 = gains->Kd[21];
        const float Kd_45 = gains->Kd[22];
        const float Kd_46 = gains->Kd[23];
        res[3] = w_fb4 - 12.391f*nu_r_dot6 - 11.467f*nu_r_dot5 + 6.1112f*nu_r_dot3 + 409.44f*nu_r_dot2 + 8.5426f*nu_r_dot1 + 1060.29f*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0f*fabsf(p) + 268.8f) + nu_r5*p_m6 - Kd_41*t30 - Kd_42*t31 - Kd_43*t32 - Kd_44*t33 - Kd_45*t34 - Kd_46*t35 - nu_r3*p_m2 - nu_r6*p_m5;
        const float Kd_51 = gains->Kd[24];
        const float Kd_52 = gains->Kd[25];
        const float Kd_53 = gains->Kd[26];
        const float Kd_54 = gains->Kd[27];
        const float Kd_55 = gains->Kd[28];
        const float Kd_56 = gains->Kd[29];
        res[4] = tau_fb5 - 386.42f*nu_r_dot3 - 11.467f*nu_r_dot4 - 165.54f*nu_r_dot1 - 5.8488f*nu_r_dot2 + 1.4838f*nu_r_dot6 + 1636.89f*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44f*fabsf(q) + 309.77f) + nu_r6*p_m4 - Kd_51*t30 - Kd_52*t31 - Kd_53*t32 - Kd_54*t33 - Kd_55*t34 - Kd_56*t35 - nu_r1*p_m3 - nu_r4*p_m6;
        const float Kd_61 = gains->Kd[30];
        const float Kd_62 = gains->Kd[31];
        const float Kd_63 = gains->Kd[32];
        const float Kd_64 = gains->Kd[33];
        const float Kd_65 = gains->Kd[34];
        const float Kd_66 = gains->Kd[35];
        res[5] = tau_fb6 - 7.8033f*nu_r_dot1 - 12.391f*nu_r_dot4 + 1.4838f*nu_r_dot5 + 915.55f*nu_r_dot6 + 10.7745f*nu_r_dot3 + 62.726f*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27f*fabsf(r) + 105.0f) - Kd_61*t30 - Kd_62*t31 - Kd_63*t32 - Kd_64*t33 - Kd_65*t34 - Kd_66*t35 - nu_r2*p_m1 - nu_r5*p_m4;
        if (!rexrov_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(tau, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(tau, res, 6u);
    }
    return REXROV_OK;
}

int rexrov_f32_tau_inertial(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const rexrov_f32_gains_t *gains, float tau[6])
{
    if (tau == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        rexrov_f32_zero_(tau, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(tau, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t4;
        float t8;
        rexrov_f32_sincos_(phi, &t4, &t8);
        const float psi = eta[5];
        float t5;
        float t2;
        rexrov_f32_sincos_(psi, &t5, &t2);
        const float theta = eta[4];
        float t7;
        float cth;
        rexrov_f32_sincos_(theta, &t7, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(tau, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float z = eta[2];
        const float eta_d3 = eta_d[2];
        const float e3 = z - eta_d3;
        const float t0 = 0.15915494f;
        const float t1 = 6.2831855f;
        const float eta_d4 = eta_d[3];
        const float e4 = phi - eta_d4 - t1*floorf(t0*(phi - eta_d4 + 3.1415927f));
        const float eta_d5 = eta_d[4];
        const float e5 = theta - eta_d5 - t1*floorf(t0*(theta - eta_d5 + 3.1415927f));
        const float eta_d6 = eta_d[5];
        const float e6 = psi - eta_d6 - t1*floorf(t0*(psi - eta_d6 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float Lambda_14 = gains->Lambda[3];
        const float Lambda_15 = gains->Lambda[4];
        const float Lambda_16 = gains->Lambda[5];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[6];
        const float Lambda_22 = gains->Lambda[7];
        const float Lambda_23 = gains->Lambda[8];
        const float Lambda_24 = gains->Lambda[9];
        const float Lambda_25 = gains->Lambda[10];
        const float Lambda_26 = gains->Lambda[11];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[12];
        const float Lambda_32 = gains->Lambda[13];
        const float Lambda_33 = gains->Lambda[14];
        const float Lambda_34 = gains->Lambda[15];
        const float Lambda_35 = gains->Lambda[16];
        const float Lambda_36 = gains->Lambda[17];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6;
        const float eta_d_dot4 = eta_d_dot[3];
        const float Lambda_41 = gains->Lambda[18];
        const float Lambda_42 = gains->Lambda[19];
        const float Lambda_43 = gains->Lambda[20];
        const float Lambda_44 = gains->Lambda[21];
        const float Lambda_45 = gains->Lambda[22];
        const float Lambda_46 = gains->Lambda[23];
        const float v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6;
        const float eta_d_dot5 = eta_d_dot[4];
        const float Lambda_51 = gains->Lambda[24];
        const float Lambda_52 = gains->Lambda[25];
        const float Lambda_53 = gains->Lambda[26];
        const float Lambda_54 = gains->Lambda[27];
        const float Lambda_55 = gains->Lambda[28];
        const float Lambda_56 = gains->Lambda[29];
        const float v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6;
        const float eta_d_dot6 = eta_d_dot[5];
        const float Lambda_61 = gains->Lambda[30];
        const float Lambda_62 = gains->Lambda[31];
        const float Lambda_63 = gains->Lambda[32];
        const float Lambda_64 = gains->Lambda[33];
        const float Lambda_65 = gains->Lambda[34];
        const float Lambda_66 = gains->Lambda[35];
        const float v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6;
        const float u = nu[0];
        const float t3 = cth*u;
        const float t6 = t4*t5;
        const float t9 = t2*t8;
        const float t10 = t6 + t7*t9;
        const float t11 = t2*t4;
        const float t12 = t11*t7 - t5*t8;
        const float v = nu[1];
        const float w = nu[2];
        const float x_dot = t10*w + t12*v + t2*t3;
        const float t13 = t9 + t6*t7;
        const float t14 = -t11 + t5*t7*t8;
        const float y_dot = t13*v + t14*w + t3*t5;
        const float t15 = cth*t4;
        const float t16 = cth*t8;
        const float z_dot = t15*v + t16*w - t7*u;
        const float t17 = 1.0f/cth;
        const float q = nu[4];
        const float r = nu[5];
        const float t18 = t17*(q*t4 + r*t8);
        const float p = nu[3];
        const float phi_dot = p + t18*t7;
        const float theta_dot = q*t8 - r*t4;
        const float t19 = -x_dot;
        const float e_dot1 = -eta_d_dot1 - t19;
        const float t20 = -y_dot;
        const float e_dot2 = -eta_d_dot2 - t20;
        const float t21 = -z_dot;
        const float e_dot3 = -eta_d_dot3 - t21;
        const float e_dot4 = phi_dot - eta_d_dot4;
        const float e_dot5 = theta_dot - eta_d_dot5;
        const float e_dot6 = t18 - eta_d_dot6;
        const float t22 = cth*t2;
        const float t23 = cth*t5;
        const float nu_r1 = t22*v_ref1 + t23*v_ref2 - t7*v_ref3;
        const float nu_r2 = t12*v_ref1 + t13*v_ref2 + t15*v_ref3;
        const float nu_r3 = t10*v_ref1 + t14*v_ref2 + t16*v_ref3;
        const float t24 = t7*v_ref6;
        const float nu_r4 = v_ref4 - t24;
        const float nu_r5 = t15*v_ref6 + t8*v_ref5;
        const float nu_r6 = t16*v_ref6 - t4*v_ref5;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float t25 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t26 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t27 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6;
        const float nu_r_dot1 = nu_r2*r + t22*t26 + t23*t27 - nu_r3*q - t25*t7;
        const float nu_r_dot2 = nu_r3*p + t12*t26 + t13*t27 + t15*t25 - nu_r1*r;
        const float nu_r_dot3 = nu_r1*q + t10*t26 + t14*t27 + t16*t25 - nu_r2*p;
        const float eta_d_ddot6 = eta_d_ddot[5];
        const float t28 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6;
        const float eta_d_ddot4 = eta_d_ddot[3];
        const float nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t28*t7 - cth*theta_dot*v_ref6;
        const float t29 = t24*theta_dot;
        const float eta_d_ddot5 = eta_d_ddot[4];
        const float t30 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6;
        const float nu_r_dot5 = nu_r6*phi_dot + t15*t28 + t30*t8 - t29*t4;
        const float nu_r_dot6 = -nu_r5*phi_dot - t29*t8 - t30*t4 + cth*t28*t8;
        const float t31 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float t32 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t33 = -t32;
        const float t34 = -t19 - v_ref1;
        const float t35 = -t20 - v_ref2;
        const float t36 = -t21 - v_ref3;
        const float t37 = phi_dot - v_ref4;
        const float t38 = theta_dot - v_ref5;
        const float t39 = t18 - v_ref6;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Pi_14 = gains->Pi[3];
        const float Pi_15 = gains->Pi[4];
        const float Pi_16 = gains->Pi[5];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float Kd_14 = gains->Kd[3];
        const float Kd_15 = gains->Kd[4];
        const float Kd_16 = gains->Kd[5];
        const float t40 = -Kd_11*t34 - Kd_12*t35 - Kd_13*t36 - Kd_14*t37 - Kd_15*t38 - Kd_16*t39 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6;
        const float Pi_21 = gains->Pi[6];
        const float Pi_22 = gains->Pi[7];
        const float Pi_23 = gains->Pi[8];
        const float Pi_24 = gains->Pi[9];
        const float Pi_25 = gains->Pi[10];
        const float Pi_26 = gains->Pi[11];
        const float Kd_21 = gains->Kd[6];
        const float Kd_22 = gains->Kd[7];
        const float Kd_23 = gains->Kd[8];
        const float Kd_24 = gains->Kd[9];
        const float Kd_25 = gains->Kd[10];
        const float Kd_26 = gains->Kd[11];
        const float t41 = -Kd_21*t34 - Kd_22*t35 - Kd_23*t36 - Kd_24*t37 - Kd_25*t38 - Kd_26*t39 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6;
        const float Pi_31 = gains->Pi[12];
        const float Pi_32 = gains->Pi[13];
        const float Pi_33 = gains->Pi[14];
        const float Pi_34 = gains->Pi[15];
        const float Pi_35 = gains->Pi[16];
        const float Pi_36 = gains->Pi[17];
        const float Kd_31 = gains->Kd[12];
        const float Kd_32 = gains->Kd[13];
        const float Kd_33 = gains->Kd[14];
        const float Kd_34 = gains->Kd[15];
        const float Kd_35 = gains->Kd[16];
        const float Kd_36 = gains->Kd[17];
        const float t42 = -Kd_31*t34 - Kd_32*t35 - Kd_33*t36 - Kd_34*t37 - Kd_35*t38 - Kd_36*t39 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51f;
        const float t43 = -t31;
        const float t44 = -2642.66f*u - 8.5426f*p + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t45 = -t44;
        const float t46 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t47 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float Pi_41 = gains->Pi[18];
        const float Pi_42 = gains->Pi[19];
        const float Pi_43 = gains->Pi[20];
        const float Pi_44 = gains->Pi[21];
        const float Pi_45 = gains->Pi[22];
        const float Pi_46 = gains->Pi[23];
        const float Kd_41 = gains->Kd[18];
        const float Kd_42 = gains->Kd[19];
        const float Kd_43 = gains->Kd[20];
        const float Kd_44 = gains->Kd[21];
        const float Kd_45 = gains->Kd[22];
        const float Kd_46 = gains->Kd[23];
        const float t48 = Kd_41*t34 + Kd_42*t35 + Kd_43*t36 + Kd_44*t37 + Kd_45*t38 + Kd_46*t39 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478f*cth*t4;
        const float t49 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float Pi_51 = gains->Pi[24];
        const float Pi_52 = gains->Pi[25];
        const float Pi_53 = gains->Pi[26];
        const float Pi_54 = gains->Pi[27];
        const float Pi_55 = gains->Pi[28];
        const float Pi_56 = gains->Pi[29];
        const float Kd_51 = gains->Kd[24];
        const float Kd_52 = gains->Kd[25];
        const float Kd_53 = gains->Kd[26];
        const float Kd_54 = gains->Kd[27];
        const float Kd_55 = gains->Kd[28];
        const float Kd_56 = gains->Kd[29];
        const float t50 = -Kd_51*t34 - Kd_52*t35 - Kd_53*t36 - Kd_54*t37 - Kd_55*t38 - Kd_56*t39 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478f*t7*t8;
        const float Pi_61 = gains->Pi[30];
        const float Pi_62 = gains->Pi[31];
        const float Pi_63 = gains->Pi[32];
        const float Pi_64 = gains->Pi[33];
        const float Pi_65 = gains->Pi[34];
        const float Pi_66 = gains->Pi[35];
        const float Kd_61 = gains->Kd[30];
        const float Kd_62 = gains->Kd[31];
        const float Kd_63 = gains->Kd[32];
        const float Kd_64 = gains->Kd[33];
        const float Kd_65 = gains->Kd[34];
        const float Kd_66 = gains->Kd[35];
        const float t51 = t17*(-Kd_61*t34 - Kd_62*t35 - Kd_63*t36 - Kd_64*t37 - Kd_65*t38 - Kd_66*t39 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t48*t7);
        float res[6];
        res[0] = -7.8033f*nu_r_dot6 - 6.8773f*nu_r_dot2 - 165.54f*nu_r_dot5 - 103.32f*nu_r_dot3 + 8.5426f*nu_r_dot4 + 2642.66f*nu_r_dot1 + nu_r1*(748.22f*fabsf(u) + 74.82f) + nu_r5*t31 + nu_r6*t33 + t22*t40 + t23*t41 - t42*t7;
        res[1] = -6.8773f*nu_r_dot1 - 5.8488f*nu_r_dot5 + 51.29f*nu_r_dot3 + 409.44f*nu_r_dot4 + 62.726f*nu_r_dot6 + 3084.87f*nu_r_dot2 + nu_r2*(992.53f*fabsf(v) + 69.48f) + nu_r4*t43 + nu_r6*t45 + t12*t40 + t13*t41 + t15*t42;
        res[2] = -386.42f*nu_r_dot5 - 103.32f*nu_r_dot1 + 51.29f*nu_r_dot2 + 6.1112f*nu_r_dot4 + 10.7745f*nu_r_dot6 + 5522.77f*nu_r_dot3 + nu_r3*(1821.01f*fabsf(w) + 728.4f) + nu_r4*t32 + nu_r5*t44 + t10*t40 + t14*t41 + t16*t42;
        res[3] = -t48 - 12.391f*nu_r_dot6 - 11.467f*nu_r_dot5 + 6.1112f*nu_r_dot3 + 409.44f*nu_r_dot2 + 8.5426f*nu_r_dot1 + 1060.29f*nu_r_dot4 + nu_r2*t31 + nu_r3*t33 + nu_r4*(672.0f*fabsf(p) + 268.8f) + nu_r5*t46 + nu_r6*t47;
        res[4] = -386.42f*nu_r_dot3 - 11.467f*nu_r_dot4 - 165.54f*nu_r_dot1 - 5.8488f*nu_r_dot2 + 1.4838f*nu_r_dot6 + 1636.89f*nu_r_dot5 + nu_r1*t43 + nu_r3*t45 + nu_r5*(774.44f*fabsf(q) + 309.77f) + nu_r6*t49 + t4*t51 + t50*t8 - nu_r4*t46;
        res[5] = -7.8033f*nu_r_dot1 - 12.391f*nu_r_dot4 + 1.4838f*nu_r_dot5 + 915.55f*nu_r_dot6 + 10.7745f*nu_r_dot3 + 62.726f*nu_r_dot2 + nu_r1*t32 + nu_r2*t44 + nu_r6*(523.27f*fabsf(r) + 105.0f) + t51*t8 - nu_r4*t47 - nu_r5*t49 - t4*t50;
        if (!rexrov_f32_finite_(res, 6u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(tau, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(tau, res, 6u);
    }
    return REXROV_OK;
}

int rexrov_f32_tau_body_integral(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const float z[6], const rexrov_f32_integral_gains_t *gains, float tau[6], float z_dot[6])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            rexrov_f32_zero_(tau, 6u);
        }
        if (z_dot != NULL) {
            rexrov_f32_zero_(z_dot, 6u);
        }
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        rexrov_f32_zero_(tau, 6u);
        rexrov_f32_zero_(z_dot, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(tau, 6u);
        rexrov_f32_zero_(z_dot, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t7;
        float t9;
        rexrov_f32_sincos_(phi, &t7, &t9);
        const float psi = eta[5];
        float t5;
        float t3;
        rexrov_f32_sincos_(psi, &t5, &t3);
        const float theta = eta[4];
        float t2;
        float cth;
        rexrov_f32_sincos_(theta, &t2, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(tau, 6u);
            rexrov_f32_zero_(z_dot, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(z, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) && rexrov_f32_finite_(gains->Ki, 36u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float z_ = eta[2];
        const float eta_d3 = eta_d[2];
        const float e3 = z_ - eta_d3;
        const float t0 = 0.15915494f;
        const float t1 = 6.2831855f;
        const float eta_d4 = eta_d[3];
        const float e4 = phi - eta_d4 - t1*floorf(t0*(phi - eta_d4 + 3.1415927f));
        const float eta_d5 = eta_d[4];
        const float e5 = theta - eta_d5 - t1*floorf(t0*(theta - eta_d5 + 3.1415927f));
        const float eta_d6 = eta_d[5];
        const float e6 = psi - eta_d6 - t1*floorf(t0*(psi - eta_d6 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float Lambda_14 = gains->Lambda[3];
        const float Lambda_15 = gains->Lambda[4];
        const float Lambda_16 = gains->Lambda[5];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[6];
        const float Lambda_22 = gains->Lambda[7];
        const float Lambda_23 = gains->Lambda[8];
        const float Lambda_24 = gains->Lambda[9];
        const float Lambda_25 = gains->Lambda[10];
        const float Lambda_26 = gains->Lambda[11];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[12];
        const float Lambda_32 = gains->Lambda[13];
        const float Lambda_33 = gains->Lambda[14];
        const float Lambda_34 = gains->Lambda[15];
        const float Lambda_35 = gains->Lambda[16];
        const float Lambda_36 = gains->Lambda[17];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6;
        const float eta_d_dot4 = eta_d_dot[3];
        const float Lambda_41 = gains->Lambda[18];
        const float Lambda_42 = gains->Lambda[19];
        const float Lambda_43 = gains->Lambda[20];
        const float Lambda_44 = gains->Lambda[21];
        const float Lambda_45 = gains->Lambda[22];
        const float Lambda_46 = gains->Lambda[23];
        const float v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6;
        const float eta_d_dot5 = eta_d_dot[4];
        const float Lambda_51 = gains->Lambda[24];
        const float Lambda_52 = gains->Lambda[25];
        const float Lambda_53 = gains->Lambda[26];
        const float Lambda_54 = gains->Lambda[27];
        const float Lambda_55 = gains->Lambda[28];
        const float Lambda_56 = gains->Lambda[29];
        const float v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6;
        const float eta_d_dot6 = eta_d_dot[5];
        const float Lambda_61 = gains->Lambda[30];
        const float Lambda_62 = gains->Lambda[31];
        const float Lambda_63 = gains->Lambda[32];
        const float Lambda_64 = gains->Lambda[33];
        const float Lambda_65 = gains->Lambda[34];
        const float Lambda_66 = gains->Lambda[35];
        const float v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6;
        const float t4 = cth*t3;
        const float t6 = cth*t5;
        const float nu_r1 = t4*v_ref1 + t6*v_ref2 - t2*v_ref3;
        const float t8 = cth*v_ref3;
        const float t10 = t3*t9;
        const float t11 = t5*t7;
        const float t12 = t10 + t11*t2;
        const float t13 = t3*t7;
        const float t14 = t13*t2 - t5*t9;
        const float nu_r2 = t12*v_ref2 + t14*v_ref1 + t7*t8;
        const float t15 = t11 + t10*t2;
        const float t16 = -t13 + t2*t5*t9;
        const float nu_r3 = t15*v_ref1 + t16*v_ref2 + t8*t9;
        const float t17 = t2*v_ref6;
        const float nu_r4 = v_ref4 - t17;
        const float t18 = cth*v_ref6;
        const float nu_r5 = t18*t7 + t9*v_ref5;
        const float nu_r6 = t18*t9 - t7*v_ref5;
        const float u = nu[0];
        const float v = nu[1];
        const float w = nu[2];
        const float t19 = t14*v + t15*w + t4*u;
        const float t20 = t12*v + t16*w + t6*u;
        const float t21 = cth*t7;
        const float t22 = cth*t9;
        const float t23 = t21*v + t22*w - t2*u;
        const float t24 = 1.0f/cth;
        const float q = nu[4];
        const float t25 = q*t7;
        const float r = nu[5];
        const float t26 = r*t9;
        const float t27 = t24*(t25 + t26);
        const float p = nu[3];
        const float eta_dot_m4 = p + t2*t27;
        const float t28 = r*t7;
        const float eta_dot_m5 = -t28 + q*t9;
        const float e_dot1 = t19 - eta_d_dot1;
        const float e_dot2 = t20 - eta_d_dot2;
        const float e_dot3 = t23 - eta_d_dot3;
        const float e_dot4 = eta_dot_m4 - eta_d_dot4;
        const float e_dot5 = eta_dot_m5 - eta_d_dot5;
        const float e_dot6 = t27 - eta_d_dot6;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float t29 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t30 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t31 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6;
        const float nu_r_dot1 = nu_r2*r + t30*t4 + t31*t6 - nu_r3*q - t2*t29;
        const float nu_r_dot2 = nu_r3*p + t12*t31 + t14*t30 + t21*t29 - nu_r1*r;
        const float nu_r_dot3 = nu_r1*q + t15*t30 + t16*t31 + t22*t29 - nu_r2*p;
        const float eta_d_ddot6 = eta_d_ddot[5];
        const float t32 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6;
        const float eta_d_ddot4 = eta_d_ddot[3];
        const float nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - eta_dot_m5*t18 - t2*t32;
        const float t33 = eta_dot_m5*t17;
        const float eta_d_ddot5 = eta_d_ddot[4];
        const float t34 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6;
        const float nu_r_dot5 = eta_dot_m4*nu_r6 + t21*t32 + t34*t9 - t33*t7;
        const float nu_r_dot6 = -eta_dot_m4*nu_r5 - t33*t9 - t34*t7 + cth*t32*t9;
        const float p_m1 = -7.8033f*r - 6.8773f*v - 165.54f*q - 103.32f*w + 8.5426f*p + 2642.66f*u;
        const float p_m2 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float p_m3 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float p_m4 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float p_m5 = -386.42f*w - 11.467f*p - 165.54f*u - 5.8488f*v + 1.4838f*r + 1636.89f*q;
        const float p_m6 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Pi_14 = gains->Pi[3];
        const float Pi_15 = gains->Pi[4];
        const float Pi_16 = gains->Pi[5];
        const float w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6;
        const float Pi_21 = gains->Pi[6];
        const float Pi_22 = gains->Pi[7];
        const float Pi_23 = gains->Pi[8];
        const float Pi_24 = gains->Pi[9];
        const float Pi_25 = gains->Pi[10];
        const float Pi_26 = gains->Pi[11];
        const float w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6;
        const float Pi_31 = gains->Pi[12];
        const float Pi_32 = gains->Pi[13];
        const float Pi_33 = gains->Pi[14];
        const float Pi_34 = gains->Pi[15];
        const float Pi_35 = gains->Pi[16];
        const float Pi_36 = gains->Pi[17];
        const float w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51f;
        const float Pi_41 = gains->Pi[18];
        const float Pi_42 = gains->Pi[19];
        const float Pi_43 = gains->Pi[20];
        const float Pi_44 = gains->Pi[21];
        const float Pi_45 = gains->Pi[22];
        const float Pi_46 = gains->Pi[23];
        const float w_fb4 = -Pi_41*e1 - Pi_42*e2 - Pi_43*e3 - Pi_44*e4 - Pi_45*e5 - Pi_46*e6 + 5561.478f*cth*t7;
        const float Pi_51 = gains->Pi[24];
        const float Pi_52 = gains->Pi[25];
        const float Pi_53 = gains->Pi[26];
        const float Pi_54 = gains->Pi[27];
        const float Pi_55 = gains->Pi[28];
        const float Pi_56 = gains->Pi[29];
        const float w_fb5 = -Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478f*t2*t9;
        const float Pi_61 = gains->Pi[30];
        const float Pi_62 = gains->Pi[31];
        const float Pi_63 = gains->Pi[32];
        const float Pi_64 = gains->Pi[33];
        const float Pi_65 = gains->Pi[34];
        const float Pi_66 = gains->Pi[35];
        const float w_fb6 = -Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6;
        const float tau_fb1 = t4*w_fb1 + t6*w_fb2 - t2*w_fb3;
        const float tau_fb2 = t12*w_fb2 + t14*w_fb1 + t21*w_fb3;
        const float tau_fb3 = t15*w_fb1 + t16*w_fb2 + t22*w_fb3;
        const float t35 = w_fb6 + t2*w_fb4;
        const float tau_fb5 = t9*w_fb5 + t24*t35*t7;
        const float tau_fb6 = -t7*w_fb5 + t24*t35*t9;
        const float t36 = u - nu_r1;
        const float t37 = v - nu_r2;
        const float t38 = w - nu_r3;
        const float t39 = p - nu_r4;
        const float t40 = q - nu_r5;
        const float t41 = r - nu_r6;
        const float z1 = z[0];
        const float z2 = z[1];
        const float z3 = z[2];
        const float z4 = z[3];
        const float z5 = z[4];
        const float z6 = z[5];
        const float Ki_31 = gains->Ki[12];
        const float Ki_32 = gains->Ki[13];
        const float Ki_33 = gains->Ki[14];
        const float Ki_34 = gains->Ki[15];
        const float Ki_35 = gains->Ki[16];
        const float Ki_36 = gains->Ki[17];
        const float t42 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6;
        const float Ki_11 = gains->Ki[0];
        const float Ki_12 = gains->Ki[1];
        const float Ki_13 = gains->Ki[2];
        const float Ki_14 = gains->Ki[3];
        const float Ki_15 = gains->Ki[4];
        const float Ki_16 = gains->Ki[5];
        const float t43 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6;
        const float Ki_21 = gains->Ki[6];
        const float Ki_22 = gains->Ki[7];
        const float Ki_23 = gains->Ki[8];
        const float Ki_24 = gains->Ki[9];
        const float Ki_25 = gains->Ki[10];
        const float Ki_26 = gains->Ki[11];
        const float t44 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6;
        const float Ki_41 = gains->Ki[18];
        const float Ki_42 = gains->Ki[19];
        const float Ki_43 = gains->Ki[20];
        const float Ki_44 = gains->Ki[21];
        const float Ki_45 = gains->Ki[22];
        const float Ki_46 = gains->Ki[23];
        const float t45 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6;
        const float Ki_51 = gains->Ki[24];
        const float Ki_52 = gains->Ki[25];
        const float Ki_53 = gains->Ki[26];
        const float Ki_54 = gains->Ki[27];
        const float Ki_55 = gains->Ki[28];
        const float Ki_56 = gains->Ki[29];
        const float t46 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6;
        const float Ki_61 = gains->Ki[30];
        const float Ki_62 = gains->Ki[31];
        const float Ki_63 = gains->Ki[32];
        const float Ki_64 = gains->Ki[33];
        const float Ki_65 = gains->Ki[34];
        const float Ki_66 = gains->Ki[35];
        const float t47 = t24*(Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6);
        const float t48 = t24*t45;
        const float t49 = t24*t25;
        const float t50 = t24*t26;
        float res[12];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float Kd_14 = gains->Kd[3];
        const float Kd_15 = gains->Kd[4];
        const float Kd_16 = gains->Kd[5];
        res[0] = tau_fb1 - 7.8033f*nu_r_dot6 - 6.8773f*nu_r_dot2 - 165.54f*nu_r_dot5 - 103.32f*nu_r_dot3 + 8.5426f*nu_r_dot4 + 2642.66f*nu_r_dot1 + nu_r1*(748.22f*fabsf(u) + 74.82f) + nu_r5*p_m3 + t2*t42 - Kd_11*t36 - Kd_12*t37 - Kd_13*t38 - Kd_14*t39 - Kd_15*t40 - Kd_16*t41 - nu_r6*p_m2 - t4*t43 - t44*t6;
        const float Kd_21 = gains->Kd[6];
        const float Kd_22 = gains->Kd[7];
        const float Kd_23 = gains->Kd[8];
        const float Kd_24 = gains->Kd[9];
        const float Kd_25 = gains->Kd[10];
        const float Kd_26 = gains->Kd[11];
        res[1] = tau_fb2 - 6.8773f*nu_r_dot1 - 5.8488f*nu_r_dot5 + 51.29f*nu_r_dot3 + 409.44f*nu_r_dot4 + 62.726f*nu_r_dot6 + 3084.87f*nu_r_dot2 + nu_r2*(992.53f*fabsf(v) + 69.48f) + nu_r6*p_m1 - Kd_21*t36 - Kd_22*t37 - Kd_23*t38 - Kd_24*t39 - Kd_25*t40 - Kd_26*t41 - nu_r4*p_m3 - t12*t44 - t14*t43 - t21*t42;
        const float Kd_31 = gains->Kd[12];
        const float Kd_32 = gains->Kd[13];
        const float Kd_33 = gains->Kd[14];
        const float Kd_34 = gains->Kd[15];
        const float Kd_35 = gains->Kd[16];
        const float Kd_36 = gains->Kd[17];
        res[2] = tau_fb3 - 386.42f*nu_r_dot5 - 103.32f*nu_r_dot1 + 51.29f*nu_r_dot2 + 6.1112f*nu_r_dot4 + 10.7745f*nu_r_dot6 + 5522.77f*nu_r_dot3 + nu_r3*(1821.01f*fabsf(w) + 728.4f) + nu_r4*p_m2 - Kd_31*t36 - Kd_32*t37 - Kd_33*t38 - Kd_34*t39 - Kd_35*t40 - Kd_36*t41 - nu_r5*p_m1 - t15*t43 - t16*t44 - t22*t42;
        const float Kd_41 = gains->Kd[18];
        const float Kd_42 = gains->Kd[19];
        const float Kd_43 = gains->Kd[20];
        const float Kd_44 = gains->Kd[21];
        const float Kd_45 = gains->Kd[22];
        const float Kd_46 = gains->Kd[23];
        res[3] = w_fb4 - t45 - 12.391f*nu_r_dot6 - 11.467f*nu_r_dot5 + 6.1112f*nu_r_dot3 + 409.44f*nu_r_dot2 + 8.5426f*nu_r_dot1 + 1060.29f*nu_r_dot4 + nu_r2*p_m3 + nu_r4*(672.0f*fabsf(p) + 268.8f) + nu_r5*p_m6 - Kd_41*t36 - Kd_42*t37 - Kd_43*t38 - Kd_44*t39 - Kd_45*t40 - Kd_46*t41 - nu_r3*p_m2 - nu_r6*p_m5;
        const float Kd_51 = gains->Kd[24];
        const float Kd_52 = gains->Kd[25];
        const float Kd_53 = gains->Kd[26];
        const float Kd_54 = gains->Kd[27];
        const float Kd_55 = gains->Kd[28];
        const float Kd_56 = gains->Kd[29];
        res[4] = tau_fb5 - 386.42f*nu_r_dot3 - 11.467f*nu_r_dot4 - 165.54f*nu_r_dot1 - 5.8488f*nu_r_dot2 + 1.4838f*nu_r_dot6 + 1636.89f*nu_r_dot5 + nu_r3*p_m1 + nu_r5*(774.44f*fabsf(q) + 309.77f) + nu_r6*p_m4 - Kd_51*t36 - Kd_52*t37 - Kd_53*t38 - Kd_54*t39 - Kd_55*t40 - Kd_56*t41 - nu_r1*p_m3 - nu_r4*p_m6 - t46*t9 - t47*t7 - t2*t48*t7;
        const float Kd_61 = gains->Kd[30];
        const float Kd_62 = gains->Kd[31];
        const float Kd_63 = gains->Kd[32];
        const float Kd_64 = gains->Kd[33];
        const float Kd_65 = gains->Kd[34];
        const float Kd_66 = gains->Kd[35];
        res[5] = tau_fb6 - 7.8033f*nu_r_dot1 - 12.391f*nu_r_dot4 + 1.4838f*nu_r_dot5 + 915.55f*nu_r_dot6 + 10.7745f*nu_r_dot3 + 62.726f*nu_r_dot2 + nu_r1*p_m2 + nu_r4*p_m5 + nu_r6*(523.27f*fabsf(r) + 105.0f) + t46*t7 - Kd_61*t36 - Kd_62*t37 - Kd_63*t38 - Kd_64*t39 - Kd_65*t40 - Kd_66*t41 - nu_r2*p_m1 - nu_r5*p_m4 - t47*t9 - t2*t48*t9;
        res[6] = t19 - v_ref1;
        res[7] = t20 - v_ref2;
        res[8] = t23 - v_ref3;
        res[9] = p - v_ref4 + t2*t49 + t2*t50;
        res[10] = -t28 - v_ref5 + q*t9;
        res[11] = t49 + t50 - v_ref6;
        if (!rexrov_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(tau, 6u);
            rexrov_f32_zero_(z_dot, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(z, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) && rexrov_f32_finite_(gains->Ki, 36u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(tau, res, 6u);
        rexrov_f32_copy_(z_dot, res + 6, 6u);
    }
    return REXROV_OK;
}

int rexrov_f32_tau_inertial_integral(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const float z[6], const rexrov_f32_integral_gains_t *gains, float tau[6], float z_dot[6])
{
    if (tau == NULL || z_dot == NULL) {
        if (tau != NULL) {
            rexrov_f32_zero_(tau, 6u);
        }
        if (z_dot != NULL) {
            rexrov_f32_zero_(z_dot, 6u);
        }
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || z == NULL || gains == NULL) {
        rexrov_f32_zero_(tau, 6u);
        rexrov_f32_zero_(z_dot, 6u);
        return REXROV_ERR_NULL;
    }
    /* the pose and the input elements that no output carries (docs/codegen.md, "Argument checks"); every other input is tested through the outputs */
    if (!rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(tau, 6u);
        rexrov_f32_zero_(z_dot, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        float t4;
        float t8;
        rexrov_f32_sincos_(phi, &t4, &t8);
        const float psi = eta[5];
        float t5;
        float t2;
        rexrov_f32_sincos_(psi, &t5, &t2);
        const float theta = eta[4];
        float t7;
        float cth;
        rexrov_f32_sincos_(theta, &t7, &cth);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_f32_zero_(tau, 6u);
            rexrov_f32_zero_(z_dot, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(z, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) && rexrov_f32_finite_(gains->Ki, 36u) ? REXROV_ERR_SINGULAR : REXROV_ERR_NONFINITE;
        }
        const float x = eta[0];
        const float eta_d1 = eta_d[0];
        const float e1 = x - eta_d1;
        const float y = eta[1];
        const float eta_d2 = eta_d[1];
        const float e2 = y - eta_d2;
        const float z_ = eta[2];
        const float eta_d3 = eta_d[2];
        const float e3 = z_ - eta_d3;
        const float t0 = 0.15915494f;
        const float t1 = 6.2831855f;
        const float eta_d4 = eta_d[3];
        const float e4 = phi - eta_d4 - t1*floorf(t0*(phi - eta_d4 + 3.1415927f));
        const float eta_d5 = eta_d[4];
        const float e5 = theta - eta_d5 - t1*floorf(t0*(theta - eta_d5 + 3.1415927f));
        const float eta_d6 = eta_d[5];
        const float e6 = psi - eta_d6 - t1*floorf(t0*(psi - eta_d6 + 3.1415927f));
        const float eta_d_dot1 = eta_d_dot[0];
        const float Lambda_11 = gains->Lambda[0];
        const float Lambda_12 = gains->Lambda[1];
        const float Lambda_13 = gains->Lambda[2];
        const float Lambda_14 = gains->Lambda[3];
        const float Lambda_15 = gains->Lambda[4];
        const float Lambda_16 = gains->Lambda[5];
        const float v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3 - Lambda_14*e4 - Lambda_15*e5 - Lambda_16*e6;
        const float eta_d_dot2 = eta_d_dot[1];
        const float Lambda_21 = gains->Lambda[6];
        const float Lambda_22 = gains->Lambda[7];
        const float Lambda_23 = gains->Lambda[8];
        const float Lambda_24 = gains->Lambda[9];
        const float Lambda_25 = gains->Lambda[10];
        const float Lambda_26 = gains->Lambda[11];
        const float v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3 - Lambda_24*e4 - Lambda_25*e5 - Lambda_26*e6;
        const float eta_d_dot3 = eta_d_dot[2];
        const float Lambda_31 = gains->Lambda[12];
        const float Lambda_32 = gains->Lambda[13];
        const float Lambda_33 = gains->Lambda[14];
        const float Lambda_34 = gains->Lambda[15];
        const float Lambda_35 = gains->Lambda[16];
        const float Lambda_36 = gains->Lambda[17];
        const float v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3 - Lambda_34*e4 - Lambda_35*e5 - Lambda_36*e6;
        const float eta_d_dot4 = eta_d_dot[3];
        const float Lambda_41 = gains->Lambda[18];
        const float Lambda_42 = gains->Lambda[19];
        const float Lambda_43 = gains->Lambda[20];
        const float Lambda_44 = gains->Lambda[21];
        const float Lambda_45 = gains->Lambda[22];
        const float Lambda_46 = gains->Lambda[23];
        const float v_ref4 = eta_d_dot4 - Lambda_41*e1 - Lambda_42*e2 - Lambda_43*e3 - Lambda_44*e4 - Lambda_45*e5 - Lambda_46*e6;
        const float eta_d_dot5 = eta_d_dot[4];
        const float Lambda_51 = gains->Lambda[24];
        const float Lambda_52 = gains->Lambda[25];
        const float Lambda_53 = gains->Lambda[26];
        const float Lambda_54 = gains->Lambda[27];
        const float Lambda_55 = gains->Lambda[28];
        const float Lambda_56 = gains->Lambda[29];
        const float v_ref5 = eta_d_dot5 - Lambda_51*e1 - Lambda_52*e2 - Lambda_53*e3 - Lambda_54*e4 - Lambda_55*e5 - Lambda_56*e6;
        const float eta_d_dot6 = eta_d_dot[5];
        const float Lambda_61 = gains->Lambda[30];
        const float Lambda_62 = gains->Lambda[31];
        const float Lambda_63 = gains->Lambda[32];
        const float Lambda_64 = gains->Lambda[33];
        const float Lambda_65 = gains->Lambda[34];
        const float Lambda_66 = gains->Lambda[35];
        const float v_ref6 = eta_d_dot6 - Lambda_61*e1 - Lambda_62*e2 - Lambda_63*e3 - Lambda_64*e4 - Lambda_65*e5 - Lambda_66*e6;
        const float u = nu[0];
        const float t3 = cth*u;
        const float t6 = t4*t5;
        const float t9 = t2*t8;
        const float t10 = t6 + t7*t9;
        const float t11 = t2*t4;
        const float t12 = t11*t7 - t5*t8;
        const float v = nu[1];
        const float w = nu[2];
        const float t13 = t10*w + t12*v + t2*t3;
        const float t14 = t9 + t6*t7;
        const float t15 = -t11 + t5*t7*t8;
        const float t16 = t14*v + t15*w + t3*t5;
        const float t17 = cth*t4;
        const float t18 = cth*t8;
        const float t19 = t17*v + t18*w - t7*u;
        const float t20 = 1.0f/cth;
        const float q = nu[4];
        const float t21 = q*t4;
        const float r = nu[5];
        const float t22 = r*t8;
        const float t23 = t20*(t21 + t22);
        const float p = nu[3];
        const float phi_dot = p + t23*t7;
        const float t24 = r*t4;
        const float theta_dot = -t24 + q*t8;
        const float t25 = -t13;
        const float e_dot1 = -eta_d_dot1 - t25;
        const float t26 = -t16;
        const float e_dot2 = -eta_d_dot2 - t26;
        const float t27 = -t19;
        const float e_dot3 = -eta_d_dot3 - t27;
        const float e_dot4 = phi_dot - eta_d_dot4;
        const float e_dot5 = theta_dot - eta_d_dot5;
        const float e_dot6 = t23 - eta_d_dot6;
        const float t28 = cth*t2;
        const float t29 = cth*t5;
        const float nu_r1 = t28*v_ref1 + t29*v_ref2 - t7*v_ref3;
        const float nu_r2 = t12*v_ref1 + t14*v_ref2 + t17*v_ref3;
        const float nu_r3 = t10*v_ref1 + t15*v_ref2 + t18*v_ref3;
        const float t30 = t7*v_ref6;
        const float nu_r4 = v_ref4 - t30;
        const float nu_r5 = t17*v_ref6 + t8*v_ref5;
        const float nu_r6 = t18*v_ref6 - t4*v_ref5;
        const float eta_d_ddot3 = eta_d_ddot[2];
        const float t31 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3 - Lambda_34*e_dot4 - Lambda_35*e_dot5 - Lambda_36*e_dot6;
        const float eta_d_ddot1 = eta_d_ddot[0];
        const float t32 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3 - Lambda_14*e_dot4 - Lambda_15*e_dot5 - Lambda_16*e_dot6;
        const float eta_d_ddot2 = eta_d_ddot[1];
        const float t33 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3 - Lambda_24*e_dot4 - Lambda_25*e_dot5 - Lambda_26*e_dot6;
        const float nu_r_dot1 = nu_r2*r + t28*t32 + t29*t33 - nu_r3*q - t31*t7;
        const float nu_r_dot2 = nu_r3*p + t12*t32 + t14*t33 + t17*t31 - nu_r1*r;
        const float nu_r_dot3 = nu_r1*q + t10*t32 + t15*t33 + t18*t31 - nu_r2*p;
        const float eta_d_ddot6 = eta_d_ddot[5];
        const float t34 = eta_d_ddot6 - Lambda_61*e_dot1 - Lambda_62*e_dot2 - Lambda_63*e_dot3 - Lambda_64*e_dot4 - Lambda_65*e_dot5 - Lambda_66*e_dot6;
        const float eta_d_ddot4 = eta_d_ddot[3];
        const float nu_r_dot4 = eta_d_ddot4 - Lambda_41*e_dot1 - Lambda_42*e_dot2 - Lambda_43*e_dot3 - Lambda_44*e_dot4 - Lambda_45*e_dot5 - Lambda_46*e_dot6 - t34*t7 - cth*theta_dot*v_ref6;
        const float t35 = t30*theta_dot;
        const float eta_d_ddot5 = eta_d_ddot[4];
        const float t36 = eta_d_ddot5 - Lambda_51*e_dot1 - Lambda_52*e_dot2 - Lambda_53*e_dot3 - Lambda_54*e_dot4 - Lambda_55*e_dot5 - Lambda_56*e_dot6;
        const float nu_r_dot5 = nu_r6*phi_dot + t17*t34 + t36*t8 - t35*t4;
        const float nu_r_dot6 = -nu_r5*phi_dot - t35*t8 - t36*t4 + cth*t34*t8;
        const float t37 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float t38 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t39 = -t38;
        const float z1 = z[0];
        const float z2 = z[1];
        const float z3 = z[2];
        const float z4 = z[3];
        const float z5 = z[4];
        const float z6 = z[5];
        const float Ki_31 = gains->Ki[12];
        const float Ki_32 = gains->Ki[13];
        const float Ki_33 = gains->Ki[14];
        const float Ki_34 = gains->Ki[15];
        const float Ki_35 = gains->Ki[16];
        const float Ki_36 = gains->Ki[17];
        const float t40 = Ki_31*z1 + Ki_32*z2 + Ki_33*z3 + Ki_34*z4 + Ki_35*z5 + Ki_36*z6;
        const float Ki_11 = gains->Ki[0];
        const float Ki_12 = gains->Ki[1];
        const float Ki_13 = gains->Ki[2];
        const float Ki_14 = gains->Ki[3];
        const float Ki_15 = gains->Ki[4];
        const float Ki_16 = gains->Ki[5];
        const float t41 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3 + Ki_14*z4 + Ki_15*z5 + Ki_16*z6;
        const float Ki_21 = gains->Ki[6];
        const float Ki_22 = gains->Ki[7];
        const float Ki_23 = gains->Ki[8];
        const float Ki_24 = gains->Ki[9];
        const float Ki_25 = gains->Ki[10];
        const float Ki_26 = gains->Ki[11];
        const float t42 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3 + Ki_24*z4 + Ki_25*z5 + Ki_26*z6;
        const float t43 = -t25 - v_ref1;
        const float t44 = -t26 - v_ref2;
        const float t45 = -t27 - v_ref3;
        const float t46 = -v_ref4;
        const float t47 = phi_dot + t46;
        const float t48 = theta_dot - v_ref5;
        const float t49 = -v_ref6;
        const float t50 = t23 + t49;
        const float Pi_11 = gains->Pi[0];
        const float Pi_12 = gains->Pi[1];
        const float Pi_13 = gains->Pi[2];
        const float Pi_14 = gains->Pi[3];
        const float Pi_15 = gains->Pi[4];
        const float Pi_16 = gains->Pi[5];
        const float Kd_11 = gains->Kd[0];
        const float Kd_12 = gains->Kd[1];
        const float Kd_13 = gains->Kd[2];
        const float Kd_14 = gains->Kd[3];
        const float Kd_15 = gains->Kd[4];
        const float Kd_16 = gains->Kd[5];
        const float t51 = -Kd_11*t43 - Kd_12*t44 - Kd_13*t45 - Kd_14*t47 - Kd_15*t48 - Kd_16*t50 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - Pi_14*e4 - Pi_15*e5 - Pi_16*e6;
        const float Pi_21 = gains->Pi[6];
        const float Pi_22 = gains->Pi[7];
        const float Pi_23 = gains->Pi[8];
        const float Pi_24 = gains->Pi[9];
        const float Pi_25 = gains->Pi[10];
        const float Pi_26 = gains->Pi[11];
        const float Kd_21 = gains->Kd[6];
        const float Kd_22 = gains->Kd[7];
        const float Kd_23 = gains->Kd[8];
        const float Kd_24 = gains->Kd[9];
        const float Kd_25 = gains->Kd[10];
        const float Kd_26 = gains->Kd[11];
        const float t52 = -Kd_21*t43 - Kd_22*t44 - Kd_23*t45 - Kd_24*t47 - Kd_25*t48 - Kd_26*t50 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - Pi_24*e4 - Pi_25*e5 - Pi_26*e6;
        const float Pi_31 = gains->Pi[12];
        const float Pi_32 = gains->Pi[13];
        const float Pi_33 = gains->Pi[14];
        const float Pi_34 = gains->Pi[15];
        const float Pi_35 = gains->Pi[16];
        const float Pi_36 = gains->Pi[17];
        const float Kd_31 = gains->Kd[12];
        const float Kd_32 = gains->Kd[13];
        const float Kd_33 = gains->Kd[14];
        const float Kd_34 = gains->Kd[15];
        const float Kd_35 = gains->Kd[16];
        const float Kd_36 = gains->Kd[17];
        const float t53 = -Kd_31*t43 - Kd_32*t44 - Kd_33*t45 - Kd_34*t47 - Kd_35*t48 - Kd_36*t50 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - Pi_34*e4 - Pi_35*e5 - Pi_36*e6 + 263.51f;
        const float t54 = -t37;
        const float t55 = -2642.66f*u - 8.5426f*p + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t56 = -t55;
        const float t57 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t58 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float Ki_41 = gains->Ki[18];
        const float Ki_42 = gains->Ki[19];
        const float Ki_43 = gains->Ki[20];
        const float Ki_44 = gains->Ki[21];
        const float Ki_45 = gains->Ki[22];
        const float Ki_46 = gains->Ki[23];
        const float t59 = Ki_41*z1 + Ki_42*z2 + Ki_43*z3 + Ki_44*z4 + Ki_45*z5 + Ki_46*z6;
        const float Pi_41 = gains->Pi[18];
        const float Pi_42 = gains->Pi[19];
        const float Pi_43 = gains->Pi[20];
        const float Pi_44 = gains->Pi[21];
        const float Pi_45 = gains->Pi[22];
        const float Pi_46 = gains->Pi[23];
        const float Kd_41 = gains->Kd[18];
        const float Kd_42 = gains->Kd[19];
        const float Kd_43 = gains->Kd[20];
        const float Kd_44 = gains->Kd[21];
        const float Kd_45 = gains->Kd[22];
        const float Kd_46 = gains->Kd[23];
        const float t60 = Kd_41*t43 + Kd_42*t44 + Kd_43*t45 + Kd_44*t47 + Kd_45*t48 + Kd_46*t50 + Pi_41*e1 + Pi_42*e2 + Pi_43*e3 + Pi_44*e4 + Pi_45*e5 + Pi_46*e6 - 5561.478f*cth*t4;
        const float t61 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float Ki_51 = gains->Ki[24];
        const float Ki_52 = gains->Ki[25];
        const float Ki_53 = gains->Ki[26];
        const float Ki_54 = gains->Ki[27];
        const float Ki_55 = gains->Ki[28];
        const float Ki_56 = gains->Ki[29];
        const float t62 = Ki_51*z1 + Ki_52*z2 + Ki_53*z3 + Ki_54*z4 + Ki_55*z5 + Ki_56*z6;
        const float Ki_61 = gains->Ki[30];
        const float Ki_62 = gains->Ki[31];
        const float Ki_63 = gains->Ki[32];
        const float Ki_64 = gains->Ki[33];
        const float Ki_65 = gains->Ki[34];
        const float Ki_66 = gains->Ki[35];
        const float t63 = Ki_61*z1 + Ki_62*z2 + Ki_63*z3 + Ki_64*z4 + Ki_65*z5 + Ki_66*z6;
        const float t64 = t20*t4;
        const float Pi_51 = gains->Pi[24];
        const float Pi_52 = gains->Pi[25];
        const float Pi_53 = gains->Pi[26];
        const float Pi_54 = gains->Pi[27];
        const float Pi_55 = gains->Pi[28];
        const float Pi_56 = gains->Pi[29];
        const float Kd_51 = gains->Kd[24];
        const float Kd_52 = gains->Kd[25];
        const float Kd_53 = gains->Kd[26];
        const float Kd_54 = gains->Kd[27];
        const float Kd_55 = gains->Kd[28];
        const float Kd_56 = gains->Kd[29];
        const float t65 = -Kd_51*t43 - Kd_52*t44 - Kd_53*t45 - Kd_54*t47 - Kd_55*t48 - Kd_56*t50 - Pi_51*e1 - Pi_52*e2 - Pi_53*e3 - Pi_54*e4 - Pi_55*e5 - Pi_56*e6 + 5561.478f*t7*t8;
        const float Pi_61 = gains->Pi[30];
        const float Pi_62 = gains->Pi[31];
        const float Pi_63 = gains->Pi[32];
        const float Pi_64 = gains->Pi[33];
        const float Pi_65 = gains->Pi[34];
        const float Pi_66 = gains->Pi[35];
        const float Kd_61 = gains->Kd[30];
        const float Kd_62 = gains->Kd[31];
        const float Kd_63 = gains->Kd[32];
        const float Kd_64 = gains->Kd[33];
        const float Kd_65 = gains->Kd[34];
        const float Kd_66 = gains->Kd[35];
        const float t66 = -Kd_61*t43 - Kd_62*t44 - Kd_63*t45 - Kd_64*t47 - Kd_65*t48 - Kd_66*t50 - Pi_61*e1 - Pi_62*e2 - Pi_63*e3 - Pi_64*e4 - Pi_65*e5 - Pi_66*e6 - t60*t7;
        const float t67 = t20*t8;
        const float t68 = t20*t21;
        const float t69 = t20*t22;
        float res[12];
        res[0] = -7.8033f*nu_r_dot6 - 6.8773f*nu_r_dot2 - 165.54f*nu_r_dot5 - 103.32f*nu_r_dot3 + 8.5426f*nu_r_dot4 + 2642.66f*nu_r_dot1 + nu_r1*(748.22f*fabsf(u) + 74.82f) + nu_r5*t37 + nu_r6*t39 + t28*t51 + t29*t52 + t40*t7 - t28*t41 - t29*t42 - t53*t7;
        res[1] = -6.8773f*nu_r_dot1 - 5.8488f*nu_r_dot5 + 51.29f*nu_r_dot3 + 409.44f*nu_r_dot4 + 62.726f*nu_r_dot6 + 3084.87f*nu_r_dot2 + nu_r2*(992.53f*fabsf(v) + 69.48f) + nu_r4*t54 + nu_r6*t56 + t12*t51 + t14*t52 + t17*t53 - t12*t41 - t14*t42 - t17*t40;
        res[2] = -386.42f*nu_r_dot5 - 103.32f*nu_r_dot1 + 51.29f*nu_r_dot2 + 6.1112f*nu_r_dot4 + 10.7745f*nu_r_dot6 + 5522.77f*nu_r_dot3 + nu_r3*(1821.01f*fabsf(w) + 728.4f) + nu_r4*t38 + nu_r5*t55 + t10*t51 + t15*t52 + t18*t53 - t10*t41 - t15*t42 - t18*t40;
        res[3] = -t59 - t60 - 12.391f*nu_r_dot6 - 11.467f*nu_r_dot5 + 6.1112f*nu_r_dot3 + 409.44f*nu_r_dot2 + 8.5426f*nu_r_dot1 + 1060.29f*nu_r_dot4 + nu_r2*t37 + nu_r3*t39 + nu_r4*(672.0f*fabsf(p) + 268.8f) + nu_r5*t57 + nu_r6*t58;
        res[4] = -386.42f*nu_r_dot3 - 11.467f*nu_r_dot4 - 165.54f*nu_r_dot1 - 5.8488f*nu_r_dot2 + 1.4838f*nu_r_dot6 + 1636.89f*nu_r_dot5 + nu_r1*t54 + nu_r3*t56 + nu_r5*(774.44f*fabsf(q) + 309.77f) + nu_r6*t61 + t64*t66 + t65*t8 - nu_r4*t57 - t62*t8 - t63*t64 - t59*t64*t7;
        res[5] = -7.8033f*nu_r_dot1 - 12.391f*nu_r_dot4 + 1.4838f*nu_r_dot5 + 915.55f*nu_r_dot6 + 10.7745f*nu_r_dot3 + 62.726f*nu_r_dot2 + nu_r1*t38 + nu_r2*t55 + nu_r6*(523.27f*fabsf(r) + 105.0f) + t4*t62 + t66*t67 - nu_r4*t58 - nu_r5*t61 - t4*t65 - t63*t67 - t20*t59*t7*t8;
        res[6] = t13 - v_ref1;
        res[7] = t16 - v_ref2;
        res[8] = t19 - v_ref3;
        res[9] = p + t46 + t68*t7 + t69*t7;
        res[10] = -t24 - v_ref5 + q*t8;
        res[11] = t49 + t68 + t69;
        if (!rexrov_f32_finite_(res, 12u)) {
            /* a NaN or infinite input, or an overflow: the slow path tells them apart */
            rexrov_f32_zero_(tau, 6u);
            rexrov_f32_zero_(z_dot, 6u);
            return rexrov_f32_finite_(eta, 6u) && rexrov_f32_finite_(nu, 6u) && rexrov_f32_finite_(eta_d, 6u) && rexrov_f32_finite_(eta_d_dot, 6u) && rexrov_f32_finite_(eta_d_ddot, 6u) && rexrov_f32_finite_(z, 6u) && rexrov_f32_finite_(gains->Lambda, 36u) && rexrov_f32_finite_(gains->Pi, 36u) && rexrov_f32_finite_(gains->Kd, 36u) && rexrov_f32_finite_(gains->Ki, 36u) ? REXROV_ERR_RANGE : REXROV_ERR_NONFINITE;
        }
        rexrov_f32_copy_(tau, res, 6u);
        rexrov_f32_copy_(z_dot, res + 6, 6u);
    }
    return REXROV_OK;
}

/* ssa(x) = x - 2 pi k, k = floor((x + pi) / (2 pi)): the angle wrapped to [-pi, pi); from a wrapped state and a
 * step of less than a turn exact, the rounded x moved by whole turns of the rounded 2 pi (docs/codegen.md) */
static float rexrov_f32_wrap_(float x)
{
    return x - 6.2831855f * floorf((x + 3.1415927f) * 0.15915494f);
}

int rexrov_f32_reference_init(rexrov_f32_reference_t *state, const float eta[6])
{
    size_t i;
    if (state == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || !rexrov_f32_finite_(eta, 6u)) {
        rexrov_f32_zero_(state->eta_d, 6u);
        rexrov_f32_zero_(state->eta_d_dot, 6u);
        rexrov_f32_zero_(state->eta_d_ddot, 6u);
        return eta == NULL ? REXROV_ERR_NULL : REXROV_ERR_NONFINITE;
    }
    for (i = 0; i < 6u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0f;
        state->eta_d_ddot[i] = 0.0f;
    }
    state->eta_d[3] = rexrov_f32_wrap_(state->eta_d[3]);
    state->eta_d[4] = rexrov_f32_wrap_(state->eta_d[4]);
    state->eta_d[5] = rexrov_f32_wrap_(state->eta_d[5]);
    return REXROV_OK;
}

static void rexrov_f32_zero3_(float *a, float *b, float *c)
{
    if (a != NULL) {
        rexrov_f32_zero_(a, 6u);
    }
    if (b != NULL) {
        rexrov_f32_zero_(b, 6u);
    }
    if (c != NULL) {
        rexrov_f32_zero_(c, 6u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void rexrov_f32_reference_dof_(float x0, float v0, float a0, float r, float dt, float w, float zeta, float vmax,
    float amax, int angular, float *x, float *v, float *a)
{
    const float k = 2.0f * zeta + 1.0f;
    float e = r - x0;
    float jerk;
    float a1;
    float x1;
    float lo = -amax;
    float hi = amax;
    float bound;
    if (angular) {
        /* ssa(r - x0) = (r - 2 pi k) - x0, k = floor((r - x0 + pi) / (2 pi)): the turns come off r before x0 does, so
         * a setpoint whole turns from x0 gives the small difference without the rounding of r - x0 (docs/codegen.md) */
        e = (r - 6.2831855f * floorf((e + 3.1415927f) * 0.15915494f)) - x0;
    }
    jerk = w * w * w * e - k * w * w * v0 - k * w * a0;
    a1 = a0 + jerk * dt;
    /* |a1| <= amax, and v1 = v0 + (a0 + a1) dt / 2 can reach the velocity limit with zero acceleration
     * within the next step: |a1| <= 2 (vmax -+ v1) / dt, that is a1 within these bounds */
    bound = -(vmax + v0) / dt - a0 / 2.0f;
    if (bound > lo) {
        lo = bound;
    }
    bound = (vmax - v0) / dt - a0 / 2.0f;
    if (bound < hi) {
        hi = bound;
    }
    if (a1 < lo) {
        a1 = lo;
    }
    if (a1 > hi) {
        a1 = hi;
    }
    jerk = (a1 - a0) / dt;
    x1 = x0 + (v0 + (a0 / 2.0f + jerk * dt / 6.0f) * dt) * dt;
    if (angular) {
        x1 = rexrov_f32_wrap_(x1); /* the new angle wrapped: the state keeps its angles in [-pi, pi) */
    }
    *x = x1;
    *v = v0 + (a0 + jerk * dt / 2.0f) * dt;
    *a = a1;
}

int rexrov_f32_reference_step(rexrov_f32_reference_t *state, const float setpoint[6], float dt, float eta_d[6],
    float eta_d_dot[6], float eta_d_ddot[6])
{
    float x[6];
    float v[6];
    float a[6];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        rexrov_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return REXROV_ERR_NULL;
    }
    if (!isfinite(dt) || !rexrov_f32_finite_(setpoint, 6u) || !rexrov_f32_finite_(state->eta_d, 6u)
        || !rexrov_f32_finite_(state->eta_d_dot, 6u) || !rexrov_f32_finite_(state->eta_d_ddot, 6u)) {
        rexrov_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return REXROV_ERR_NONFINITE;
    }
    if (!(dt > 0.0f && dt <= REXROV_F32_REFERENCE_DT_MAX)) {
        rexrov_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return REXROV_ERR_DOMAIN;
    }
    rexrov_f32_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.25f, 1.0f,
        5.0f, 1.25f, 0, &x[0], &v[0], &a[0]);
    rexrov_f32_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.25f, 1.0f,
        5.0f, 1.25f, 0, &x[1], &v[1], &a[1]);
    rexrov_f32_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.25f, 1.0f,
        5.0f, 1.25f, 0, &x[2], &v[2], &a[2]);
    rexrov_f32_reference_dof_(state->eta_d[3], state->eta_d_dot[3], state->eta_d_ddot[3], setpoint[3], dt, 0.25f, 1.0f,
        2.0f, 0.5f, 1, &x[3], &v[3], &a[3]);
    rexrov_f32_reference_dof_(state->eta_d[4], state->eta_d_dot[4], state->eta_d_ddot[4], setpoint[4], dt, 0.25f, 1.0f,
        2.0f, 0.5f, 1, &x[4], &v[4], &a[4]);
    rexrov_f32_reference_dof_(state->eta_d[5], state->eta_d_dot[5], state->eta_d_ddot[5], setpoint[5], dt, 0.25f, 1.0f,
        2.0f, 0.5f, 1, &x[5], &v[5], &a[5]);
    if (!rexrov_f32_finite_(x, 6u) || !rexrov_f32_finite_(v, 6u) || !rexrov_f32_finite_(a, 6u)) {
        rexrov_f32_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return REXROV_ERR_RANGE;
    }
    for (i = 0; i < 6u; ++i) {
        state->eta_d[i] = x[i];
        state->eta_d_dot[i] = v[i];
        state->eta_d_ddot[i] = a[i];
        eta_d[i] = x[i];
        eta_d_dot[i] = v[i];
        eta_d_ddot[i] = a[i];
    }
    return REXROV_OK;
}

/*
 * Allocator constants (codegen.allocation, rounded from 50-digit values): facets of (1 - margin) Z in
 * beta = P^T b coordinates (-normal . beta >= -offset), the factor
 * J = L^-T of the stage-1 Hessian P^T Q P = L L^T, P^T B (stage-2 equalities), B, 1/sqrt(W_i), the limits.
 */
static const float rexrov_f32_alloc_normals_[48][6] = {
    { -0.01153164f, -0.6161924f, 0.085563384f, 0.4918947f, -0.08939256f, 0.602413f },
    { -0.01153164f, 0.6161924f, 0.085563384f, -0.4918947f, -0.08939256f, -0.602413f },
    { -0.01153164f, -0.6161924f, -0.085563384f, 0.4918947f, -0.08939256f, -0.602413f },
    { -0.01153164f, 0.6161924f, -0.085563384f, -0.4918947f, -0.08939256f, 0.602413f },
    { -0.013742986f, -0.6721605f, -0.10197131f, 0.10408998f, -0.10653478f, 0.7179337f },
    { -0.013742986f, 0.6721605f, -0.10197131f, -0.10408998f, -0.10653478f, -0.7179337f },
    { -0.013742986f, -0.6721605f, 0.10197131f, 0.10408998f, -0.10653478f, -0.7179337f },
    { -0.013742986f, 0.6721605f, 0.10197131f, -0.10408998f, -0.10653478f, 0.7179337f },
    { -0.051715665f, -0.11702179f, 1.93326e-17f, 0.9071457f, -0.4008966f, 0.0f },
    { -0.051715665f, 0.11702179f, 1.93326e-17f, -0.9071457f, -0.4008966f, 0.0f },
    { -0.09278883f, 0.0f, -0.688482f, 0.0f, -0.71929324f, 0.0f },
    { -0.09278883f, 0.0f, 0.688482f, 0.0f, -0.71929324f, 0.0f },
    { -0.647951f, -0.6766325f, 2.0374808e-17f, 0.33208835f, -0.10975089f, 2.4186242e-16f },
    { -0.647951f, 0.6766325f, 2.0374808e-17f, -0.33208835f, -0.10975089f, -2.4186242e-16f },
    { -0.6531494f, -0.030788505f, 0.10095802f, 0.23867059f, -0.007459936f, -0.71079963f },
    { -0.6531494f, 0.030788505f, 0.10095802f, -0.23867059f, -0.007459936f, 0.71079963f },
    { -0.6531494f, -0.030788505f, -0.10095802f, 0.23867059f, -0.007459936f, 0.71079963f },
    { -0.6531494f, 0.030788505f, -0.10095802f, -0.23867059f, -0.007459936f, -0.71079963f },
    { -0.6534889f, -0.029572401f, -0.09697032f, 0.22924343f, -0.20978524f, -0.682724f },
    { -0.6534889f, 0.029572401f, -0.09697032f, -0.22924343f, -0.20978524f, 0.682724f },
    { -0.6534889f, -0.029572401f, 0.09697032f, 0.22924343f, -0.20978524f, 0.682724f },
    { -0.6534889f, 0.029572401f, 0.09697032f, -0.22924343f, -0.20978524f, -0.682724f },
    { -3.3790274e-18f, -0.11797825f, 0.38686034f, 0.91456014f, -2.619401e-17f, 0.0f },
    { -3.3790274e-18f, 0.11797825f, 0.38686034f, -0.91456014f, -2.619401e-17f, 0.0f },
    { 0.01153164f, -0.6161924f, -0.085563384f, 0.4918947f, 0.08939256f, 0.602413f },
    { 0.01153164f, 0.6161924f, -0.085563384f, -0.4918947f, 0.08939256f, -0.602413f },
    { 0.01153164f, -0.6161924f, 0.085563384f, 0.4918947f, 0.08939256f, -0.602413f },
    { 0.01153164f, 0.6161924f, 0.085563384f, -0.4918947f, 0.08939256f, 0.602413f },
    { 0.013742986f, -0.6721605f, 0.10197131f, 0.10408998f, 0.10653478f, 0.7179337f },
    { 0.013742986f, 0.6721605f, 0.10197131f, -0.10408998f, 0.10653478f, -0.7179337f },
    { 0.013742986f, -0.6721605f, -0.10197131f, 0.10408998f, 0.10653478f, -0.7179337f },
    { 0.013742986f, 0.6721605f, -0.10197131f, -0.10408998f, 0.10653478f, 0.7179337f },
    { 0.051715665f, -0.11702179f, -1.93326e-17f, 0.9071457f, 0.4008966f, 0.0f },
    { 0.051715665f, 0.11702179f, -1.93326e-17f, -0.9071457f, 0.4008966f, 0.0f },
    { 0.09278883f, 0.0f, 0.688482f, 0.0f, 0.71929324f, 0.0f },
    { 0.09278883f, 0.0f, -0.688482f, 0.0f, 0.71929324f, 0.0f },
    { 0.647951f, -0.6766325f, -2.0374808e-17f, 0.33208835f, 0.10975089f, 2.4186242e-16f },
    { 0.647951f, 0.6766325f, -2.0374808e-17f, -0.33208835f, 0.10975089f, -2.4186242e-16f },
    { 0.6531494f, -0.030788505f, -0.10095802f, 0.23867059f, 0.007459936f, -0.71079963f },
    { 0.6531494f, 0.030788505f, -0.10095802f, -0.23867059f, 0.007459936f, 0.71079963f },
    { 0.6531494f, -0.030788505f, 0.10095802f, 0.23867059f, 0.007459936f, 0.71079963f },
    { 0.6531494f, 0.030788505f, 0.10095802f, -0.23867059f, 0.007459936f, -0.71079963f },
    { 0.6534889f, -0.029572401f, 0.09697032f, 0.22924343f, 0.20978524f, -0.682724f },
    { 0.6534889f, 0.029572401f, 0.09697032f, -0.22924343f, 0.20978524f, 0.682724f },
    { 0.6534889f, -0.029572401f, -0.09697032f, 0.22924343f, 0.20978524f, 0.682724f },
    { 0.6534889f, 0.029572401f, -0.09697032f, -0.22924343f, 0.20978524f, -0.682724f },
    { 3.3790274e-18f, -0.11797825f, -0.38686034f, 0.91456014f, 2.619401e-17f, 0.0f },
    { 3.3790274e-18f, 0.11797825f, -0.38686034f, -0.91456014f, 2.619401e-17f, 0.0f },
};
static const float rexrov_f32_alloc_offsets_[48] = { 3786.2349f, 3786.2349f, 3786.2349f, 3786.2349f, 4512.296f, 4512.296f, 4512.296f, 4512.296f, 2958.3938f, 2958.3938f, 5307.9834f, 5307.9834f, 3585.0566f, 3585.0566f, 4467.457f, 4467.457f, 4467.457f, 4467.457f, 4290.999f, 4290.999f, 4290.999f, 4290.999f, 2982.5737f, 2982.5737f, 3786.2349f, 3786.2349f, 3786.2349f, 3786.2349f, 4512.296f, 4512.296f, 4512.296f, 4512.296f, 2958.3938f, 2958.3938f, 5307.9834f, 5307.9834f, 3585.0566f, 3585.0566f, 4467.457f, 4467.457f, 4467.457f, 4467.457f, 4290.999f, 4290.999f, 4290.999f, 4290.999f, 2982.5737f, 2982.5737f };
static const float rexrov_f32_alloc_j1_[6][6] = {
    { 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f },
    { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f },
};
static const float rexrov_f32_alloc_a_[6][8] = {
    { 0.15974255f, 0.15974255f, -0.15974255f, -0.15974255f, 0.70710677f, 0.70710677f, -0.70710677f, -0.70710677f },
    { 0.21361f, -0.21361f, 0.21361f, -0.21361f, -0.70710677f, 0.70710677f, -0.70710677f, 0.70710677f },
    { -0.9637703f, -0.9637703f, -0.9637703f, -0.9637703f, 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.43523198f, -0.43523198f, 0.43523198f, -0.43523198f, -0.09121677f, 0.09121677f, -0.09121677f, 0.09121677f },
    { -0.9430935f, -0.9430935f, 0.9430935f, 0.9430935f, -0.09121677f, -0.09121677f, 0.09121677f, 0.09121677f },
    { -0.13688856f, 0.13688856f, 0.13688856f, -0.13688856f, 0.64879876f, -0.64879876f, -0.64879876f, 0.64879876f },
};
static const float rexrov_f32_alloc_b_[6][8] = {
    { 0.15974255f, 0.15974255f, -0.15974255f, -0.15974255f, 0.70710677f, 0.70710677f, -0.70710677f, -0.70710677f },
    { 0.21361f, -0.21361f, 0.21361f, -0.21361f, -0.70710677f, 0.70710677f, -0.70710677f, 0.70710677f },
    { -0.9637703f, -0.9637703f, -0.9637703f, -0.9637703f, 0.0f, 0.0f, 0.0f, 0.0f },
    { 0.43523198f, -0.43523198f, 0.43523198f, -0.43523198f, -0.09121677f, 0.09121677f, -0.09121677f, 0.09121677f },
    { -0.9430935f, -0.9430935f, 0.9430935f, 0.9430935f, -0.09121677f, -0.09121677f, 0.09121677f, 0.09121677f },
    { -0.13688856f, 0.13688856f, 0.13688856f, -0.13688856f, 0.64879876f, -0.64879876f, -0.64879876f, 0.64879876f },
};
static const float rexrov_f32_alloc_w_isqrt_[8] = { 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f };
static const float rexrov_f32_alloc_umin_[8] = { -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f };
static const float rexrov_f32_alloc_umax_[8] = { 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f };

/* Solver status besides the error codes: solved, or infeasible within rounding (stage 2 only). */
#define REXROV_F32_QP_SOLVED_ 0
#define REXROV_F32_QP_INFEASIBLE_ 1

/* Constraint i of a stage as a^T x >= b (a in a[0..nv), the rest zero; returns b). Stage 1: facet i,
 * -normal_i . beta >= -offset_i; stage 2: u_i >= u_min_i (i < 8), -u_j >= -u_max_j (j = i - 8). */
static float rexrov_f32_alloc_row_(int stage, size_t i, float a[8])
{
    size_t j;
    for (j = 0u; j < 8u; ++j) {
        a[j] = 0.0f;
    }
    if (stage == 1) {
        for (j = 0u; j < 6u; ++j) {
            a[j] = -rexrov_f32_alloc_normals_[i][j];
        }
        return -rexrov_f32_alloc_offsets_[i];
    }
    if (i < 8u) {
        a[i] = 1.0f;
        return rexrov_f32_alloc_umin_[i];
    }
    a[i - 8u] = -1.0f;
    return -rexrov_f32_alloc_umax_[i - 8u];
}

static float rexrov_f32_alloc_dot_(const float *a, const float *x, size_t nv)
{
    float acc = 0.0f;
    size_t j;
    for (j = 0u; j < nv; ++j) {
        acc += a[j] * x[j];
    }
    return acc;
}

/* dims = (nv, iq). d = dzr[0] = J^T a; z = dzr[1] = sum over j >= iq of d_j J[.][j] (the primal step);
 * r = dzr[2] = R^-1 d[0..iq) (the dual step); norms[0] = |d[iq..nv)|^2 = z . a, norms[1] = |d|^2.
 * (At most six arguments, each in a register of the x86-64 and AArch64 calling conventions: no stack-passed
 * arguments, so every frame is static.) */
static void rexrov_f32_alloc_directions_(const size_t dims[2], float J[8][8], float R[8][8], const float a[8],
    float dzr[3][8], float norms[2])
{
    const size_t nv = dims[0], iq = dims[1];
    float *const d = dzr[0];
    float *const z = dzr[1];
    float *const r = dzr[2];
    float *const zn = &norms[0];
    float *const dn = &norms[1];
    size_t i, j, k;
    *zn = 0.0f;
    *dn = 0.0f;
    for (j = 0u; j < nv; ++j) {
        float acc = 0.0f;
        for (k = 0u; k < nv; ++k) {
            acc += J[k][j] * a[k];
        }
        d[j] = acc;
        *dn += acc * acc;
        if (j >= iq) {
            *zn += acc * acc;
        }
    }
    for (k = 0u; k < nv; ++k) {
        float acc = 0.0f;
        for (j = iq; j < nv; ++j) {
            acc += J[k][j] * d[j];
        }
        z[k] = acc;
    }
    for (i = iq; i-- > 0u;) {
        float acc = d[i];
        for (j = i + 1u; j < iq; ++j) {
            acc -= R[i][j] * r[j];
        }
        r[i] = acc / R[i][i];
    }
}

/* Rotate columns c and c + 1 of J by (cc, ss). */
static void rexrov_f32_alloc_rotate_(size_t nv, float J[8][8], size_t c, float cc, float ss)
{
    size_t k;
    for (k = 0u; k < nv; ++k) {
        const float t1 = J[k][c];
        const float t2 = J[k][c + 1u];
        J[k][c] = cc * t1 + ss * t2;
        J[k][c + 1u] = cc * t2 - ss * t1;
    }
}

/* Add the constraint with d = J^T a as active position iq: Givens rotations zero d[iq+1..nv) (updating J),
 * and d[0..iq] becomes column iq of R. Here and in rexrov_f32_alloc_drop_ the loops over positions run over the workspace
 * (bounds fixed at compile time) and skip the positions outside the range they work on, so that no index can pass
 * the arrays on any path, r = 1 included (one position: nothing to rotate or shift). */
static void rexrov_f32_alloc_add_(size_t nv, size_t iq, float J[8][8], float R[8][8], float d[8])
{
    size_t i, j;
    for (j = 7u; j > iq; --j) { /* j = nv - 1, ..., iq + 1 */
        float x, y, hyp;
        if (j >= nv) {
            continue;
        }
        x = d[j - 1u];
        y = d[j];
        if (!(fabsf(y) > 0.0f)) {
            continue;
        }
        hyp = sqrtf(x * x + y * y);
        rexrov_f32_alloc_rotate_(nv, J, j - 1u, x / hyp, y / hyp);
        d[j - 1u] = hyp;
        d[j] = 0.0f;
    }
    for (i = 0u; i <= iq; ++i) {
        R[i][iq] = d[i];
    }
}

/* Drop active position pos of iq: shift the later ones down, then restore R to upper triangular form by Givens
 * rotations of its rows (and of the columns of J). */
static void rexrov_f32_alloc_drop_(const size_t dims[3], float J[8][8], float R[8][8], float u[8],
    size_t active[8])
{
    const size_t nv = dims[0], iq = dims[1], pos = dims[2];
    size_t i, j, c;
    for (i = 0u; i + 1u < 8u; ++i) { /* i = pos, ..., iq - 2 */
        if (i < pos || i + 1u >= iq) {
            continue;
        }
        active[i] = active[i + 1u];
        u[i] = u[i + 1u];
        for (j = 0u; j < nv; ++j) {
            R[j][i] = R[j][i + 1u];
        }
    }
    u[iq - 1u] = 0.0f;
    for (j = 0u; j < nv; ++j) {
        R[j][iq - 1u] = 0.0f;
    }
    for (j = 0u; j + 1u < 8u; ++j) { /* j = pos, ..., iq - 2 */
        float x, y, hyp, cc, ss;
        if (j < pos || j + 1u >= iq) {
            continue;
        }
        x = R[j][j];
        y = R[j + 1u][j];
        if (!(fabsf(y) > 0.0f)) {
            continue;
        }
        hyp = sqrtf(x * x + y * y);
        cc = x / hyp;
        ss = y / hyp;
        for (c = j; c + 1u < iq; ++c) {
            const float t1 = R[j][c];
            const float t2 = R[j + 1u][c];
            R[j][c] = cc * t1 + ss * t2;
            R[j + 1u][c] = cc * t2 - ss * t1;
        }
        R[j + 1u][j] = 0.0f;
        rexrov_f32_alloc_rotate_(nv, J, j, cc, ss);
    }
}

/*
 * Goldfarb-Idnani dual active-set method: minimise 1/2 x^T G x + g^T x subject to the stage's equalities
 * (stage 2: (P^T B) x = beq) and inequalities (rexrov_f32_alloc_row_), from J = L^-T (G = L L^T) and x = -G^-1 g,
 * both updated in place. A constraint is violated when a^T x - b < -tol; a normal whose squared distance from
 * the span of the active normals (relative to its length) is at most dep gives no primal step. *active is the
 * number of active inequalities at the end, *steps the steps taken (each adds or drops one constraint).
 */
typedef struct {
    int stage;        /* 1 or 2 */
    size_t nv;        /* variables */
    size_t neq;       /* equalities (stage 2: the rank of B) */
    size_t nin;       /* inequalities */
    size_t max_steps; /* the step bound: beyond it, ERR_ITERATIONS */
    float tol;          /* violation tolerance */
    float dep;          /* dependence threshold */
    const float *beq;   /* right-hand sides of the equalities */
} rexrov_f32_alloc_stage_t;

static int rexrov_f32_alloc_qp_(const rexrov_f32_alloc_stage_t *stg, float J[8][8], float x[8], size_t *active_count, size_t *steps)
{
    const int stage = stg->stage;
    const size_t nv = stg->nv, neq = stg->neq, nin = stg->nin, max_steps = stg->max_steps;
    const float tol = stg->tol, dep = stg->dep;
    const float *const beq = stg->beq;
    float R[8][8];
    float u[8];
    float dzr[3][8];
    float *const d = dzr[0];
    float *const z = dzr[1];
    float *const r = dzr[2];
    float norms[2];
    float np[8];
    float a[8];
    size_t active[8];
    size_t iq = 0u, i, j, e;
    *active_count = 0u;
    *steps = 0u;
    for (i = 0u; i < 8u; ++i) {
        u[i] = 0.0f;
        active[i] = 0u;
        for (j = 0u; j < 8u; ++j) {
            R[i][j] = 0.0f;
        }
    }
    for (e = 0u; e < neq && e < 6u; ++e) {
        float zn, dn, t;
        for (j = 0u; j < 8u; ++j) {
            a[j] = rexrov_f32_alloc_a_[e][j];
        }
        {
            const size_t dims[2] = {nv, iq};
            rexrov_f32_alloc_directions_(dims, J, R, a, dzr, norms);
        }
        zn = norms[0];
        dn = norms[1];
        if (!(zn > dep * dn)) {
            return REXROV_ERR_SINGULAR;
        }
        t = (beq[e] - rexrov_f32_alloc_dot_(a, x, nv)) / zn;
        for (j = 0u; j < nv; ++j) {
            x[j] += t * z[j];
        }
        for (i = 0u; i < iq; ++i) {
            u[i] -= t * r[i];
        }
        u[iq] = t;
        rexrov_f32_alloc_add_(nv, iq, J, R, d);
        active[iq] = nin + e;
        ++iq;
    }
    for (;;) {
        float worst = -tol, slack, b, up = 0.0f;
        size_t p = nin;
        for (i = 0u; i < nin; ++i) {
            int is_active = 0;
            for (j = neq; j < iq && j < 8u; ++j) {
                if (active[j] == i) {
                    is_active = 1;
                }
            }
            if (is_active) {
                continue;
            }
            b = rexrov_f32_alloc_row_(stage, i, a);
            slack = rexrov_f32_alloc_dot_(a, x, nv) - b;
            if (!isfinite(slack)) {
                return REXROV_ERR_RANGE;
            }
            if (slack < worst) {
                worst = slack;
                p = i;
            }
        }
        if (p == nin) {
            *active_count = iq - neq;
            return REXROV_F32_QP_SOLVED_;
        }
        b = rexrov_f32_alloc_row_(stage, p, np);
        slack = rexrov_f32_alloc_dot_(np, x, nv) - b;
        for (;;) {
            float zn, dn, t1 = 0.0f, t2 = 0.0f;
            size_t pos = iq;
            int full;
            if (*steps >= max_steps) {
                return REXROV_ERR_ITERATIONS;
            }
            ++*steps;
            {
                const size_t dims[2] = {nv, iq};
                rexrov_f32_alloc_directions_(dims, J, R, np, dzr, norms);
            }
            zn = norms[0];
            dn = norms[1];
            for (i = neq; i < iq && i < 8u; ++i) {
                if (r[i] > 0.0f) {
                    const float ratio = u[i] / r[i];
                    if (pos == iq || ratio < t1) {
                        t1 = ratio;
                        pos = i;
                    }
                }
            }
            full = zn > dep * dn;
            if (!full && pos == iq) {
                *active_count = iq - neq;
                return REXROV_F32_QP_INFEASIBLE_;
            }
            if (full) {
                t2 = -slack / zn;
            }
            /* A full step adds p at active position iq, which needs iq < nv <= 8: zn > dep * dn implies it (zn
             * sums d[iq..nv), 0 when iq = nv). The explicit test against the workspace size, a constant, puts that
             * bound where the compiler sees it; with the loops over active positions stopping at 8 as well, no
             * index into the workspace can pass it. */
            if (full && iq < 8u && (pos == iq || t2 <= t1)) {
                for (j = 0u; j < nv; ++j) {
                    x[j] += t2 * z[j];
                }
                for (i = 0u; i < iq; ++i) {
                    u[i] -= t2 * r[i];
                }
                u[iq] = up + t2;
                rexrov_f32_alloc_add_(nv, iq, J, R, d);
                active[iq] = p;
                ++iq;
                break;
            }
            if (full) {
                for (j = 0u; j < nv; ++j) {
                    x[j] += t1 * z[j];
                }
            }
            for (i = 0u; i < iq; ++i) {
                u[i] -= t1 * r[i];
            }
            up += t1;
            {
                const size_t dims[3] = {nv, iq, pos};
                rexrov_f32_alloc_drop_(dims, J, R, u, active);
            }
            --iq;
            slack = rexrov_f32_alloc_dot_(np, x, nv) - b;
            if (!isfinite(slack)) {
                return REXROV_ERR_RANGE;
            }
        }
    }
}

static void rexrov_f32_alloc_fail_(float *u, float *tau_achieved)
{
    if (u != NULL) {
        rexrov_f32_zero_(u, 8u);
    }
    if (tau_achieved != NULL) {
        rexrov_f32_zero_(tau_achieved, 6u);
    }
}

int rexrov_f32_allocate(const float tau[6], float u[8], float tau_achieved[6])
{
    float t[6];
    float beta[8];
    float x[8];
    float out[6];
    float J[8][8];
    size_t i, j, active1 = 0u, active2 = 0u, steps = 0u;
    int rc, rc2, out_of_range = 0;
    if (tau == NULL || u == NULL || tau_achieved == NULL) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_f32_finite_(tau, 6u)) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return REXROV_ERR_NONFINITE;
    }
    for (i = 0u; i < 6u; ++i) {
        t[i] = tau[i];
    }
    for (i = 0u; i < 8u; ++i) {
        beta[i] = 0.0f;
        x[i] = 0.0f;
        for (j = 0u; j < 8u; ++j) {
            J[i][j] = (i < 6u && j < 6u) ? rexrov_f32_alloc_j1_[i][j] : 0.0f;
        }
    }
    /* stage 1: the unconstrained minimum beta = tau (P = I, B has full row rank), then the facets */
    for (i = 0u; i < 6u; ++i) {
        beta[i] = t[i];
    }
    if (!rexrov_f32_finite_(beta, 6u)) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return REXROV_ERR_RANGE;
    }
    {
        const rexrov_f32_alloc_stage_t stage1 = {1, 6u, 0u, 48u, 216u, 0.080998346f, 5.820766e-11f, beta};
        rc = rexrov_f32_alloc_qp_(&stage1, J, beta, &active1, &steps);
    }
    if (rc < 0) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return rc;
    }
    /* stage 2: from u = 0 (the minimum of u^T W u), J = W^-1/2; the equalities (P^T B) u = beta, then the bounds */
    for (i = 0u; i < 8u; ++i) {
        for (j = 0u; j < 8u; ++j) {
            J[i][j] = i == j ? rexrov_f32_alloc_w_isqrt_[i] : 0.0f;
        }
    }
    {
        const rexrov_f32_alloc_stage_t stage2 = {2, 8u, 6u, 16u, 96u, 0.030517578f, 5.820766e-11f, beta};
        rc2 = rexrov_f32_alloc_qp_(&stage2, J, x, &active2, &steps);
    }
    if (rc2 < 0) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return rc2;
    }
    /* the bounds hold to the tolerance; clamp the rounding */
    for (j = 0u; j < 8u; ++j) {
        if (x[j] < rexrov_f32_alloc_umin_[j]) {
            x[j] = rexrov_f32_alloc_umin_[j];
        }
        if (x[j] > rexrov_f32_alloc_umax_[j]) {
            x[j] = rexrov_f32_alloc_umax_[j];
        }
    }
    for (i = 0u; i < 6u; ++i) {
        out[i] = rexrov_f32_alloc_dot_(rexrov_f32_alloc_b_[i], x, 8u);
    }
    if (!rexrov_f32_finite_(x, 8u) || !rexrov_f32_finite_(out, 6u)) {
        rexrov_f32_alloc_fail_(u, tau_achieved);
        return REXROV_ERR_RANGE;
    }
    for (j = 0u; j < 8u; ++j) {
        u[j] = x[j];
    }
    for (i = 0u; i < 6u; ++i) {
        tau_achieved[i] = out[i];
    }
    return (active1 > 0u || out_of_range || rc2 == REXROV_F32_QP_INFEASIBLE_) ? REXROV_SATURATED : REXROV_OK;
}
