/*
 * test_bluerov2_heavy.c: checks the double and the float libraries of bluerov2_heavy, lean (bluerov2_heavy.h)
 * and analysis (bluerov2_heavy_analysis.h), against the test vectors, and every error path.
 * GENERATED FILE, DO NOT EDIT.
 * Build: see CMakeLists.txt, or cc -std=c99 test_bluerov2_heavy.c bluerov2_heavy.c bluerov2_heavy_f32.c
 *        bluerov2_heavy_analysis.c bluerov2_heavy_analysis_f32.c -lm
 * Exit status 0 when every check passes.
 *
 * Criterion (codegen/verify.py, docs/codegen.md): |got - ref| <= rtol * max(|ref|, floor * scale),
 * scale = largest |ref| of the function over all its cases (the function's output scale).
 */
#include "bluerov2_heavy.h"
#include "bluerov2_heavy_f32.h"
#include "bluerov2_heavy_analysis.h"
#include "bluerov2_heavy_analysis_f32.h"
#include "test_bluerov2_heavy_vectors.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#define RTOL_DOUBLE 1.0e-12
#define FLOOR_DOUBLE 1.0e-02
#define RTOL_FLOAT 1.0e-05
#define FLOOR_FLOAT 2.0e-01
#define MAX_IN 8
#define MAX_TOTAL 138
#define MAX_OUT 36
#define N_GAIN 36u

typedef int (*call_double)(const double *const *in, double *out);
typedef int (*call_float)(const float *const *in, float *out);

typedef struct {
    const char *name;
    size_t n_in;
    size_t in_size[MAX_IN];
    size_t out_size;
    int theta; /* offset of theta in the concatenated inputs, or -1 when there is no pitch check */
    int range_at; /* inputs [range_at, range_at + range_n) made huge must give ERR_RANGE, or -1 */
    size_t range_n;
    size_t cases;
    const double *in;
    const double *out;
    call_double fd;
    call_float ff;
} function_t;

static int call_double_J(const double *const *in, double *out)
{
    return bluerov2_heavy_J(in[0], out);
}

static int call_float_J(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_J(in[0], out);
}

static int call_double_J_inv(const double *const *in, double *out)
{
    return bluerov2_heavy_J_inv(in[0], out);
}

static int call_float_J_inv(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_J_inv(in[0], out);
}

static int call_double_mass_matrix(const double *const *in, double *out)
{
    (void)in;
    return bluerov2_heavy_mass_matrix(out);
}

static int call_float_mass_matrix(const float *const *in, float *out)
{
    (void)in;
    return bluerov2_heavy_f32_mass_matrix(out);
}

static int call_double_coriolis(const double *const *in, double *out)
{
    return bluerov2_heavy_coriolis(in[0], out);
}

static int call_float_coriolis(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_coriolis(in[0], out);
}

static int call_double_damping(const double *const *in, double *out)
{
    return bluerov2_heavy_damping(in[0], out);
}

static int call_float_damping(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_damping(in[0], out);
}

static int call_double_restoring(const double *const *in, double *out)
{
    return bluerov2_heavy_restoring(in[0], out);
}

static int call_float_restoring(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_restoring(in[0], out);
}

static int call_double_potential(const double *const *in, double *out)
{
    return bluerov2_heavy_potential(in[0], out);
}

static int call_float_potential(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_potential(in[0], out);
}

static int call_double_M_eta(const double *const *in, double *out)
{
    return bluerov2_heavy_M_eta(in[0], out);
}

static int call_float_M_eta(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_M_eta(in[0], out);
}

static int call_double_M_eta_dot(const double *const *in, double *out)
{
    return bluerov2_heavy_M_eta_dot(in[0], in[1], out);
}

static int call_float_M_eta_dot(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_M_eta_dot(in[0], in[1], out);
}

static int call_double_C_eta(const double *const *in, double *out)
{
    return bluerov2_heavy_C_eta(in[0], in[1], out);
}

static int call_float_C_eta(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_C_eta(in[0], in[1], out);
}

static int call_double_D_eta(const double *const *in, double *out)
{
    return bluerov2_heavy_D_eta(in[0], in[1], out);
}

static int call_float_D_eta(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_D_eta(in[0], in[1], out);
}

static int call_double_g_eta(const double *const *in, double *out)
{
    return bluerov2_heavy_g_eta(in[0], out);
}

static int call_float_g_eta(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_g_eta(in[0], out);
}

static int call_double_S_L_christoffel(const double *const *in, double *out)
{
    return bluerov2_heavy_S_L_christoffel(in[0], in[1], out);
}

static int call_float_S_L_christoffel(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_S_L_christoffel(in[0], in[1], out);
}

static int call_double_S_L_alt(const double *const *in, double *out)
{
    return bluerov2_heavy_S_L_alt(in[0], in[1], out);
}

static int call_float_S_L_alt(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_S_L_alt(in[0], in[1], out);
}

static int call_double_L(const double *const *in, double *out)
{
    return bluerov2_heavy_L(in[0], in[1], out);
}

static int call_float_L(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_L(in[0], in[1], out);
}

static int call_double_E(const double *const *in, double *out)
{
    return bluerov2_heavy_E(in[0], in[1], out);
}

static int call_float_E(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_E(in[0], in[1], out);
}

static int call_double_S_H(const double *const *in, double *out)
{
    return bluerov2_heavy_S_H(in[0], in[1], out);
}

static int call_float_S_H(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_S_H(in[0], in[1], out);
}

static int call_double_D_H(const double *const *in, double *out)
{
    return bluerov2_heavy_D_H(in[0], in[1], out);
}

static int call_float_D_H(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_D_H(in[0], in[1], out);
}

static int call_double_H_body(const double *const *in, double *out)
{
    return bluerov2_heavy_H_body(in[0], in[1], out);
}

static int call_float_H_body(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_H_body(in[0], in[1], out);
}

static int call_double_H_inertial(const double *const *in, double *out)
{
    return bluerov2_heavy_H_inertial(in[0], in[1], out);
}

static int call_float_H_inertial(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_H_inertial(in[0], in[1], out);
}

static int call_double_f_body(const double *const *in, double *out)
{
    return bluerov2_heavy_f_body(in[0], in[1], in[2], out);
}

static int call_float_f_body(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_f_body(in[0], in[1], in[2], out);
}

static int call_double_f_inertial(const double *const *in, double *out)
{
    return bluerov2_heavy_f_inertial(in[0], in[1], in[2], out);
}

static int call_float_f_inertial(const float *const *in, float *out)
{
    return bluerov2_heavy_f32_f_inertial(in[0], in[1], in[2], out);
}

static int call_double_tau_body(const double *const *in, double *out)
{
    bluerov2_heavy_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return bluerov2_heavy_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return bluerov2_heavy_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_body(const float *const *in, float *out)
{
    bluerov2_heavy_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return bluerov2_heavy_f32_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return bluerov2_heavy_f32_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_inertial(const double *const *in, double *out)
{
    bluerov2_heavy_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return bluerov2_heavy_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return bluerov2_heavy_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_inertial(const float *const *in, float *out)
{
    bluerov2_heavy_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return bluerov2_heavy_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return bluerov2_heavy_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static const function_t FUNCTIONS[] = {
    {"J", 1u, {6u}, 36u, 4, -1, 0u, 8u,
     tv_J_in, tv_J_out, call_double_J, call_float_J},
    {"J_inv", 1u, {6u}, 36u, 4, -1, 0u, 8u,
     tv_J_inv_in, tv_J_inv_out, call_double_J_inv, call_float_J_inv},
    {"mass_matrix", 0u, {0u}, 36u, -1, -1, 0u, 8u,
     tv_mass_matrix_in, tv_mass_matrix_out, call_double_mass_matrix, call_float_mass_matrix},
    {"coriolis", 1u, {6u}, 36u, -1, -1, 0u, 8u,
     tv_coriolis_in, tv_coriolis_out, call_double_coriolis, call_float_coriolis},
    {"damping", 1u, {6u}, 36u, -1, -1, 0u, 8u,
     tv_damping_in, tv_damping_out, call_double_damping, call_float_damping},
    {"restoring", 1u, {6u}, 6u, -1, -1, 0u, 8u,
     tv_restoring_in, tv_restoring_out, call_double_restoring, call_float_restoring},
    {"potential", 1u, {6u}, 1u, -1, -1, 0u, 8u,
     tv_potential_in, tv_potential_out, call_double_potential, call_float_potential},
    {"M_eta", 1u, {6u}, 36u, 4, -1, 0u, 8u,
     tv_M_eta_in, tv_M_eta_out, call_double_M_eta, call_float_M_eta},
    {"M_eta_dot", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_M_eta_dot_in, tv_M_eta_dot_out, call_double_M_eta_dot, call_float_M_eta_dot},
    {"C_eta", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_C_eta_in, tv_C_eta_out, call_double_C_eta, call_float_C_eta},
    {"D_eta", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_D_eta_in, tv_D_eta_out, call_double_D_eta, call_float_D_eta},
    {"g_eta", 1u, {6u}, 6u, 4, -1, 0u, 8u,
     tv_g_eta_in, tv_g_eta_out, call_double_g_eta, call_float_g_eta},
    {"S_L_christoffel", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_S_L_christoffel_in, tv_S_L_christoffel_out, call_double_S_L_christoffel, call_float_S_L_christoffel},
    {"S_L_alt", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_S_L_alt_in, tv_S_L_alt_out, call_double_S_L_alt, call_float_S_L_alt},
    {"L", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_L_in, tv_L_out, call_double_L, call_float_L},
    {"E", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_E_in, tv_E_out, call_double_E, call_float_E},
    {"S_H", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_S_H_in, tv_S_H_out, call_double_S_H, call_float_S_H},
    {"D_H", 2u, {6u, 6u}, 36u, 4, -1, 0u, 8u,
     tv_D_H_in, tv_D_H_out, call_double_D_H, call_float_D_H},
    {"H_body", 2u, {6u, 6u}, 1u, -1, -1, 0u, 8u,
     tv_H_body_in, tv_H_body_out, call_double_H_body, call_float_H_body},
    {"H_inertial", 2u, {6u, 6u}, 1u, 4, -1, 0u, 8u,
     tv_H_inertial_in, tv_H_inertial_out, call_double_H_inertial, call_float_H_inertial},
    {"f_body", 3u, {6u, 6u, 6u}, 12u, 4, 6, 6u, 8u,
     tv_f_body_in, tv_f_body_out, call_double_f_body, call_float_f_body},
    {"f_inertial", 3u, {6u, 6u, 6u}, 12u, 4, 6, 6u, 8u,
     tv_f_inertial_in, tv_f_inertial_out, call_double_f_inertial, call_float_f_inertial},
    {"tau_body", 8u, {6u, 6u, 6u, 6u, 6u, 36u, 36u, 36u}, 6u, 4, 24, 6u, 8u,
     tv_tau_body_in, tv_tau_body_out, call_double_tau_body, call_float_tau_body},
    {"tau_inertial", 8u, {6u, 6u, 6u, 6u, 6u, 36u, 36u, 36u}, 6u, 4, 24, 6u, 8u,
     tv_tau_inertial_in, tv_tau_inertial_out, call_double_tau_inertial, call_float_tau_inertial},
};

static int failures = 0;

static void fail(const function_t *f, const char *what, size_t k)
{
    ++failures;
    /* %lu, not %zu: newlib as shipped for arm-none-eabi has no C99 length modifiers in printf */
    printf("FAIL %s case %lu: %s\n", f->name, (unsigned long)k, what);
}

static int within(const double *got, const double *ref, size_t n, double rtol, double floor_frac, double scale)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        double tol = rtol * fmax(fabs(ref[i]), floor_frac * scale);
        if (!(fabs(got[i] - ref[i]) <= tol)) {
            return 0;
        }
    }
    return 1;
}

static int all_zero_d(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!(fabs(x[i]) <= 0.0)) {
            return 0;
        }
    }
    return 1;
}

static int all_zero_f(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!(fabsf(x[i]) <= 0.0f)) {
            return 0;
        }
    }
    return 1;
}

static int all_finite_d(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

static int all_finite_f(const float *x, size_t n)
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
 * Both precisions at in_d with the elements [at, at + n) set to a huge finite value of each precision
 * (1e308, 3e38f; theta, if any, kept). strict: ERR_RANGE with zeroed outputs is required; otherwise
 * either OK with finite outputs or ERR_RANGE with zeroed outputs.
 */
static void expect_range(const function_t *f, const double *in_d, size_t at, size_t n, int strict, const char *what)
{
    double big_d[MAX_TOTAL];
    float big_f[MAX_TOTAL];
    const double *pd[MAX_IN];
    const float *pf[MAX_IN];
    double out_d[MAX_OUT];
    float out_f[MAX_OUT];
    size_t i, j, off = 0;
    int rc;
    for (i = 0; i < MAX_TOTAL; ++i) {
        big_d[i] = in_d[i];
        big_f[i] = (float)in_d[i];
    }
    for (i = at; i < at + n; ++i) {
        if ((int)i != f->theta) {
            big_d[i] = 1.0e308;
            big_f[i] = 3.0e38f;
        }
    }
    for (j = 0; j < f->n_in; ++j) {
        pd[j] = big_d + off;
        pf[j] = big_f + off;
        off += f->in_size[j];
    }
    for (i = 0; i < f->out_size; ++i) {
        out_d[i] = 1.0;
        out_f[i] = 1.0f;
    }
    rc = f->fd(pd, out_d);
    if (!(rc == BLUEROV2_HEAVY_ERR_RANGE ? all_zero_d(out_d, f->out_size) : !strict && rc == BLUEROV2_HEAVY_OK && all_finite_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    rc = f->ff(pf, out_f);
    if (!(rc == BLUEROV2_HEAVY_ERR_RANGE ? all_zero_f(out_f, f->out_size) : !strict && rc == BLUEROV2_HEAVY_OK && all_finite_f(out_f, f->out_size))) {
        fail(f, what, 0);
    }
}

/* Expect code rc from both precisions at inputs in_d (with pointer j set to NULL when j >= 0); outputs zeroed. */
static void expect(const function_t *f, const double *in_d, long null_arg, int rc, const char *what)
{
    float in_f[MAX_TOTAL];
    const double *pd[MAX_IN];
    const float *pf[MAX_IN];
    double out_d[MAX_OUT];
    float out_f[MAX_OUT];
    size_t i, j, off = 0;
    for (i = 0; i < MAX_TOTAL; ++i) {
        in_f[i] = (float)in_d[i];
    }
    for (j = 0; j < f->n_in; ++j) {
        pd[j] = ((long)j == null_arg) ? NULL : in_d + off;
        pf[j] = ((long)j == null_arg) ? NULL : in_f + off;
        off += f->in_size[j];
    }
    for (i = 0; i < f->out_size; ++i) {
        out_d[i] = 1.0;
        out_f[i] = 1.0f;
    }
    if (f->fd(pd, out_d) != rc || (rc != BLUEROV2_HEAVY_OK && !all_zero_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    if (f->ff(pf, out_f) != rc || (rc != BLUEROV2_HEAVY_OK && !all_zero_f(out_f, f->out_size))) {
        fail(f, what, 0);
    }
}

static void run(const function_t *f)
{
    double in_d[MAX_TOTAL];
    float in_f[MAX_TOTAL];
    double out_d[MAX_OUT];
    float out_f[MAX_OUT];
    double out_fd[MAX_OUT];
    const double *pd[MAX_IN];
    const float *pf[MAX_IN];
    size_t total = 0, i, j, k;
    double scale = 0.0;
    for (j = 0; j < f->n_in; ++j) {
        total += f->in_size[j];
    }
    for (i = 0; i < f->cases * f->out_size; ++i) {
        scale = fmax(scale, fabs(f->out[i]));
    }
    for (i = 0; i < MAX_TOTAL; ++i) {
        in_d[i] = 0.0;
        in_f[i] = 0.0f;
    }
    for (k = 0; k < f->cases; ++k) {
        size_t off = 0;
        for (i = 0; i < total; ++i) {
            in_d[i] = f->in[k * total + i];
            in_f[i] = (float)in_d[i];
        }
        for (j = 0; j < f->n_in; ++j) {
            pd[j] = in_d + off;
            pf[j] = in_f + off;
            off += f->in_size[j];
        }
        if (f->fd(pd, out_d) != BLUEROV2_HEAVY_OK || !within(out_d, f->out + k * f->out_size, f->out_size, RTOL_DOUBLE, FLOOR_DOUBLE, scale)) {
            fail(f, "double result", k);
        }
        if (f->ff(pf, out_f) != BLUEROV2_HEAVY_OK) {
            fail(f, "float return code", k);
        }
        for (i = 0; i < f->out_size; ++i) {
            out_fd[i] = (double)out_f[i];
        }
        if (!within(out_fd, f->out + k * f->out_size, f->out_size, RTOL_FLOAT, FLOOR_FLOAT, scale)) {
            fail(f, "float result", k);
        }
    }
    /* error paths, at the first case */
    for (i = 0; i < total; ++i) {
        in_d[i] = f->in[i];
    }
    for (j = 0; j < f->n_in; ++j) {
        pd[j] = in_d;
        pf[j] = in_f;
    }
    if (f->fd(pd, NULL) != BLUEROV2_HEAVY_ERR_NULL || f->ff(pf, NULL) != BLUEROV2_HEAVY_ERR_NULL) {
        fail(f, "NULL output", 0);
    }
    {
        size_t off = 0;
        for (j = 0; j < f->n_in; ++j) {
            double saved_first = in_d[off], saved_last = in_d[off + f->in_size[j] - 1];
            expect(f, in_d, (long)j, BLUEROV2_HEAVY_ERR_NULL, "NULL input");
            in_d[off] = (double)NAN;
            expect(f, in_d, -1, BLUEROV2_HEAVY_ERR_NONFINITE, "NaN input");
            in_d[off] = saved_first;
            in_d[off + f->in_size[j] - 1] = (double)INFINITY;
            expect(f, in_d, -1, BLUEROV2_HEAVY_ERR_NONFINITE, "+inf input");
            in_d[off + f->in_size[j] - 1] = -(double)INFINITY;
            expect(f, in_d, -1, BLUEROV2_HEAVY_ERR_NONFINITE, "-inf input");
            in_d[off + f->in_size[j] - 1] = saved_last;
            off += f->in_size[j];
        }
    }
    if (f->theta >= 0) {
        size_t t = (size_t)f->theta;
        in_d[t] = 1.5707963267948966;
        expect(f, in_d, -1, BLUEROV2_HEAVY_ERR_SINGULAR, "theta = pi/2");
        in_d[t] = -1.5707963267948966;
        expect(f, in_d, -1, BLUEROV2_HEAVY_ERR_SINGULAR, "theta = -pi/2");
        in_d[t] = acos(10.0 * (double)BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD);
        expect(f, in_d, -1, BLUEROV2_HEAVY_OK, "|cos theta| just above the thresholds");
        in_d[t] = f->in[t];
    }
    /* overflow: huge finite inputs never give OK with an infinite or NaN output */
    expect_range(f, in_d, 0u, total, 0, "every input huge: neither OK with finite outputs nor ERR_RANGE with zeros");
    if (f->range_at >= 0) {
        expect_range(f, in_d, (size_t)f->range_at, f->range_n, 1, "huge input: not ERR_RANGE with zeroed outputs");
    }
}

int main(void)
{
    size_t i, n = sizeof FUNCTIONS / sizeof FUNCTIONS[0], cases = 0;
    for (i = 0; i < n; ++i) {
        run(&FUNCTIONS[i]);
        cases += FUNCTIONS[i].cases;
    }
    printf("%s: %lu functions, %lu cases, double and float: %d failure(s)\n", BLUEROV2_HEAVY_VESSEL, (unsigned long)n, (unsigned long)cases, failures);
    return failures == 0 ? 0 : 1;
}
