/*
 * fuzz_common.h: input decoder and oracle shared by the libFuzzer harnesses of the generated C
 * (fuzz_controller.c: tau_body, tau_inertial and the laws with integral action; fuzz_f_body.c: f_body; fuzz_reference.c: reference_step, which
 * has an oracle of its own).
 *
 * Generic over the vessel and the precision through macros given on the command line (fuzz/run.py):
 *   FUZZ_HEADER     the library header as a string, e.g. "rexrov_f32.h"
 *   FUZZ_PREFIX     the C prefix of the library, e.g. rexrov_f32 (functions FUZZ_PREFIX_tau_body, ...)
 *   FUZZ_LIB_UPPER  the upper-case prefix, e.g. REXROV_F32 (REXROV_F32_DOF, ..._SINGULAR_COS_THRESHOLD)
 *   FUZZ_UPPER      the upper-case vessel name, e.g. REXROV (return codes REXROV_OK, REXROV_ERR_*)
 *   FUZZ_FLOAT      1 for the float library, 0 for the double one
 *
 * The decoder turns arbitrary bytes into the scalar inputs of one call: ordinary values in a physical
 * range most of the time (so that the code that computes is exercised), with up to three elements
 * overridden by a special value (NaN with any payload, +-inf, huge finite, the largest finite, tiny
 * normal, denormal, +-0, 10^k over the whole exponent range, +-pi/2 within a few singular thresholds,
 * raw bit patterns), and, in one mode in
 * four, every element scaled by 10^k (so that several inputs are huge, or tiny, at once).
 *
 * The oracle (fuzz_check), for one call that returned rc with the output prefilled with a sentinel:
 *   - rc is one of the documented codes, never ERR_NULL (no pointer is NULL here);
 *   - rc == ERR_NONFINITE exactly when an input element is NaN or infinite;
 *   - rc == ERR_SINGULAR exactly when the inputs are finite and |cos theta| < the threshold (6 DOF;
 *     never for 3 DOF);
 *   - rc == OK: every output element is finite;  rc != OK: every output element is exactly 0;
 *   - a second call on the same inputs returns the same code and the same output bits.
 * A violation prints what was violated and calls abort(), which libFuzzer reports as a crash and
 * saves the input under the artifact prefix.
 */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H

#include FUZZ_HEADER

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_CAT2(a, b) a##b
#define FUZZ_CAT(a, b) FUZZ_CAT2(a, b)
#define FUZZ_FN(name) FUZZ_CAT(FUZZ_PREFIX, FUZZ_CAT(_, name))
#define FUZZ_LIB(name) FUZZ_CAT(FUZZ_LIB_UPPER, FUZZ_CAT(_, name))
#define FUZZ_CODE(name) FUZZ_CAT(FUZZ_UPPER, FUZZ_CAT(_, name))

#define FUZZ_DOF FUZZ_LIB(DOF)
#define FUZZ_GAINS_T FUZZ_FN(gains_t)

#if FUZZ_FLOAT
typedef float fuzz_real;
typedef uint32_t fuzz_bits_t;
#define FUZZ_REAL_BYTES 4u
#define FUZZ_MAX FLT_MAX
#define FUZZ_MIN FLT_MIN
#define FUZZ_MAX_EXP10 38
#define FUZZ_EXP_MASK 0x7f800000u
#define FUZZ_MANT_MASK 0x007fffffu
#define FUZZ_SIGN_MASK 0x80000000u
#define FUZZ_COS(x) cosf(x)
#define FUZZ_FABS(x) fabsf(x)
#define FUZZ_NEAR_VERTICAL 4.0e-3f
#else
typedef double fuzz_real;
typedef uint64_t fuzz_bits_t;
#define FUZZ_REAL_BYTES 8u
#define FUZZ_MAX DBL_MAX
#define FUZZ_MIN DBL_MIN
#define FUZZ_MAX_EXP10 308
#define FUZZ_EXP_MASK 0x7ff0000000000000u
#define FUZZ_MANT_MASK 0x000fffffffffffffu
#define FUZZ_SIGN_MASK 0x8000000000000000u
#define FUZZ_COS(x) cos(x)
#define FUZZ_FABS(x) fabs(x)
#define FUZZ_NEAR_VERTICAL 4.0e-6
#endif

/* The largest number of scalars of any call: the laws with integral action of a 6-DOF craft, 6 * 6 + 4 * 36. */
#define FUZZ_MAX_SCALARS 180
#define FUZZ_MAX_OUT 12
#define FUZZ_MAX_SPECIALS 3
#define FUZZ_SENTINEL ((fuzz_real)7.25)

typedef struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} fuzz_stream_t;

/* Next byte, 0 once the input is exhausted (a short input decodes to zeros: still a valid call). */
static unsigned fuzz_u8(fuzz_stream_t *s)
{
    return s->pos < s->size ? (unsigned)s->data[s->pos++] : 0u;
}

static uint64_t fuzz_uint(fuzz_stream_t *s, unsigned nbytes)
{
    uint64_t v = 0u;
    unsigned k;
    for (k = 0; k < nbytes; ++k) {
        v |= (uint64_t)fuzz_u8(s) << (8u * k);
    }
    return v;
}

static fuzz_real fuzz_from_bits(fuzz_bits_t b)
{
    fuzz_real x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static fuzz_real fuzz_pow10(int k)
{
    /* 10^k for |k| <= FUZZ_MAX_EXP10, in the working precision (strtod/strtof round correctly) */
    char text[16];
    snprintf(text, sizeof text, "1e%d", k);
#if FUZZ_FLOAT
    return strtof(text, NULL);
#else
    return strtod(text, NULL);
#endif
}

/* A special value of class c (0..11) from the payload bits. */
static fuzz_real fuzz_special(unsigned c, fuzz_bits_t payload)
{
    const fuzz_bits_t sign = payload & FUZZ_SIGN_MASK;
    const fuzz_real frac = (fuzz_real)(payload & 0xffffu) / (fuzz_real)65535.0; /* in [0, 1] */
    switch (c % 12u) {
    case 0: /* NaN, any sign and payload (quiet or signalling) */
        return fuzz_from_bits(sign | FUZZ_EXP_MASK | ((payload & FUZZ_MANT_MASK) | 1u));
    case 1:
        return (fuzz_real)INFINITY;
    case 2:
        return -(fuzz_real)INFINITY;
    case 3: /* huge finite: within a factor of 2 of the largest finite */
        return (sign ? -1 : 1) * FUZZ_MAX * ((fuzz_real)0.5 + (fuzz_real)0.5 * frac);
    case 4:
        return sign ? -FUZZ_MAX : FUZZ_MAX;
    case 5: /* tiny normal */
        return (sign ? -1 : 1) * FUZZ_MIN * ((fuzz_real)1.0 + (fuzz_real)15.0 * frac);
    case 6: /* denormal (subnormal), never 0 */
        return fuzz_from_bits(sign | ((payload & FUZZ_MANT_MASK) | 1u));
    case 7:
        return sign ? -(fuzz_real)0.0 : (fuzz_real)0.0;
    case 8: /* +-10^k, k over the whole exponent range */
        return (sign ? -1 : 1) * fuzz_pow10((int)((payload >> 16) % (2u * FUZZ_MAX_EXP10 + 1u)) - FUZZ_MAX_EXP10);
    case 9: /* large but far from overflow in one product: 1e6 .. 1e12 */
        return (sign ? -1 : 1) * fuzz_pow10(6 + (int)((payload >> 16) % 7u)) * ((fuzz_real)1.0 + frac);
    case 10: /* +-pi/2 within a few singular thresholds: the pitch check of 6-DOF crafts, both sides */
        return (sign ? -1 : 1) * ((fuzz_real)1.5707963267948966 + FUZZ_NEAR_VERTICAL * (frac - (fuzz_real)0.5));
    default: /* raw bit pattern: anything, NaN and infinities included */
        return fuzz_from_bits(payload);
    }
}

/* A physical value in [lo, hi] from 16 bits. */
static fuzz_real fuzz_physical(fuzz_stream_t *s, fuzz_real lo, fuzz_real hi)
{
    const fuzz_real frac = (fuzz_real)fuzz_uint(s, 2u) / (fuzz_real)65535.0;
    return lo + (hi - lo) * frac;
}

/*
 * Decode n scalars into x; lo[i], hi[i] is the physical range of element i.
 * Layout: one mode byte (bits 0-1: number of special elements, bits 2-3: 3 = scale everything by 10^k),
 * [one exponent byte when scaled], the specials (2 position bytes, 1 class byte, the payload), then
 * 2 bytes per element for its physical value.
 */
static void fuzz_decode(fuzz_stream_t *s, fuzz_real *x, size_t n, const fuzz_real *lo, const fuzz_real *hi)
{
    const unsigned mode = fuzz_u8(s);
    const unsigned n_special = mode & 3u;
    size_t pos[FUZZ_MAX_SPECIALS];
    unsigned cls[FUZZ_MAX_SPECIALS];
    fuzz_bits_t payload[FUZZ_MAX_SPECIALS];
    fuzz_real scale = (fuzz_real)1.0;
    size_t i;
    unsigned k;
    if (((mode >> 2) & 3u) == 3u) {
        scale = fuzz_pow10((int)(fuzz_u8(s) % (2u * FUZZ_MAX_EXP10 + 1u)) - FUZZ_MAX_EXP10);
    }
    for (k = 0; k < n_special; ++k) {
        pos[k] = (size_t)(fuzz_uint(s, 2u) % n);
        cls[k] = fuzz_u8(s);
        payload[k] = (fuzz_bits_t)fuzz_uint(s, FUZZ_REAL_BYTES);
    }
    for (i = 0; i < n; ++i) {
        x[i] = fuzz_physical(s, lo[i], hi[i]) * scale;
    }
    for (k = 0; k < n_special; ++k) {
        x[pos[k]] = fuzz_special(cls[k], payload[k]);
    }
}

static void fuzz_range(fuzz_real *lo, fuzz_real *hi, size_t at, size_t n, fuzz_real a, fuzz_real b)
{
    size_t i;
    for (i = at; i < at + n; ++i) {
        lo[i] = a;
        hi[i] = b;
    }
}

/* Physical range of a pose (m; rad for the angles) or of a velocity-like vector (m/s; rad/s) at x + at. */
static void fuzz_range_pose(fuzz_real *lo, fuzz_real *hi, size_t at, fuzz_real lin, fuzz_real ang)
{
    size_t i;
    for (i = 0; i < (size_t)FUZZ_DOF; ++i) {
        const int angle = FUZZ_DOF == 3 ? i == 2 : i >= 3;
        fuzz_range(lo, hi, at + i, 1u, angle ? -ang : -lin, angle ? ang : lin);
    }
}

static void fuzz_fail(const char *what, int rc, size_t i, fuzz_real value)
{
    fprintf(stderr, "fuzz oracle violated (%s, %s): %s; rc=%d, output element %zu = %.17g\n", FUZZ_HEADER, FUZZ_FUNCTION_NAME, what, rc, i,
            (double)value);
    abort();
}

/* True when every element of x[0..n) is finite. */
static int fuzz_all_finite(const fuzz_real *x, size_t n)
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
 * The oracle. x: the n inputs of the call, theta: the pitch input (ignored for 3 DOF), rc and out[0..m):
 * the first call's code and output, rc2 and out2: the second call's.
 */
#ifdef FUZZ_COUNT_CODES
/* Return codes seen, by -rc (fuzz/decode_stats.c prints them): how often the decoded inputs compute. */
long fuzz_code_count[8];
#endif

#ifndef FUZZ_OWN_ORACLE /* a harness with an oracle of its own (fuzz_reference.c) defines FUZZ_OWN_ORACLE */
static void fuzz_check(const fuzz_real *x, size_t n, fuzz_real theta, int rc, const fuzz_real *out, int rc2, const fuzz_real *out2, size_t m)
{
    const int finite_inputs = fuzz_all_finite(x, n);
    size_t i;
#ifdef FUZZ_COUNT_CODES
    if (rc <= 0 && rc > -8) {
        ++fuzz_code_count[-rc];
    }
#endif
    if (rc != FUZZ_CODE(OK) && rc != FUZZ_CODE(ERR_NONFINITE) && rc != FUZZ_CODE(ERR_SINGULAR) && rc != FUZZ_CODE(ERR_RANGE)) {
        fuzz_fail("undocumented return code (or ERR_NULL with no NULL pointer)", rc, 0u, (fuzz_real)0.0);
    }
    if ((rc == FUZZ_CODE(ERR_NONFINITE)) != !finite_inputs) {
        fuzz_fail(finite_inputs ? "ERR_NONFINITE for finite inputs" : "a NaN or infinite input was not reported as ERR_NONFINITE", rc, 0u,
                  (fuzz_real)0.0);
    }
    if (finite_inputs) {
        const int singular = FUZZ_DOF == 6 && !(FUZZ_FABS(FUZZ_COS(theta)) >= FUZZ_LIB(SINGULAR_COS_THRESHOLD));
        if ((rc == FUZZ_CODE(ERR_SINGULAR)) != singular) {
            fuzz_fail(singular ? "|cos theta| below the threshold was not reported as ERR_SINGULAR" : "ERR_SINGULAR away from the singular pitch", rc,
                      0u, theta);
        }
    }
    for (i = 0; i < m; ++i) {
        if (rc == FUZZ_CODE(OK) && !isfinite(out[i])) {
            fuzz_fail("OK with a non-finite output", rc, i, out[i]);
        }
        if (rc != FUZZ_CODE(OK) && !(out[i] == (fuzz_real)0.0)) {
            fuzz_fail("error code with an output element that is not 0", rc, i, out[i]);
        }
    }
    if (rc2 != rc || memcmp(out, out2, m * sizeof out[0]) != 0) {
        fuzz_fail("two calls on the same inputs differ", rc2, 0u, (fuzz_real)0.0);
    }
}
#endif

static void fuzz_prefill(fuzz_real *out, size_t m)
{
    size_t i;
    for (i = 0; i < m; ++i) {
        out[i] = FUZZ_SENTINEL;
    }
}

#endif /* FUZZ_COMMON_H */
