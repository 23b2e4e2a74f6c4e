/*
 * test_cybership2.c: checks the double and the float libraries of cybership2, lean (cybership2.h)
 * and analysis (cybership2_analysis.h), against the test vectors, and every error path; and the reference
 * filter against its 40-digit run.
 * GENERATED FILE, DO NOT EDIT.
 * Build: see CMakeLists.txt, or cc -std=c99 test_cybership2.c cybership2.c cybership2_f32.c
 *        cybership2_analysis.c cybership2_analysis_f32.c -lm
 * Exit status 0 when every check passes.
 *
 * Criterion (codegen/verify.py, docs/codegen.md): |got - ref| <= rtol * max(|ref|, floor * scale),
 * scale = largest |ref| of the function over all its cases (the function's output scale).
 */
#include "cybership2.h"
#include "cybership2_f32.h"
#include "cybership2_analysis.h"
#include "cybership2_analysis_f32.h"
#include "test_cybership2_vectors.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define RTOL_DOUBLE 1.0e-12
#define FLOOR_DOUBLE 1.0e-02
#define RTOL_FLOAT 1.0e-05
#define FLOOR_FLOAT 2.0e-01
#define MAX_IN 10
#define MAX_TOTAL 54
#define MAX_OUT 9
#define N_GAIN 9u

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

/* Functions with more than one output array: their wrappers below pass out + offset for each (NULL for the one
 * at index null_output, so that run_outputs can make each output pointer NULL in turn). */
static int null_output = -1;

static int call_double_J(const double *const *in, double *out)
{
    return cybership2_J(in[0], out);
}

static int call_float_J(const float *const *in, float *out)
{
    return cybership2_f32_J(in[0], out);
}

static int call_double_J_inv(const double *const *in, double *out)
{
    return cybership2_J_inv(in[0], out);
}

static int call_float_J_inv(const float *const *in, float *out)
{
    return cybership2_f32_J_inv(in[0], out);
}

static int call_double_mass_matrix(const double *const *in, double *out)
{
    (void)in;
    return cybership2_mass_matrix(out);
}

static int call_float_mass_matrix(const float *const *in, float *out)
{
    (void)in;
    return cybership2_f32_mass_matrix(out);
}

static int call_double_coriolis(const double *const *in, double *out)
{
    return cybership2_coriolis(in[0], out);
}

static int call_float_coriolis(const float *const *in, float *out)
{
    return cybership2_f32_coriolis(in[0], out);
}

static int call_double_damping(const double *const *in, double *out)
{
    return cybership2_damping(in[0], out);
}

static int call_float_damping(const float *const *in, float *out)
{
    return cybership2_f32_damping(in[0], out);
}

static int call_double_restoring(const double *const *in, double *out)
{
    return cybership2_restoring(in[0], out);
}

static int call_float_restoring(const float *const *in, float *out)
{
    return cybership2_f32_restoring(in[0], out);
}

static int call_double_potential(const double *const *in, double *out)
{
    return cybership2_potential(in[0], out);
}

static int call_float_potential(const float *const *in, float *out)
{
    return cybership2_f32_potential(in[0], out);
}

static int call_double_M_eta(const double *const *in, double *out)
{
    return cybership2_M_eta(in[0], out);
}

static int call_float_M_eta(const float *const *in, float *out)
{
    return cybership2_f32_M_eta(in[0], out);
}

static int call_double_M_eta_dot(const double *const *in, double *out)
{
    return cybership2_M_eta_dot(in[0], in[1], out);
}

static int call_float_M_eta_dot(const float *const *in, float *out)
{
    return cybership2_f32_M_eta_dot(in[0], in[1], out);
}

static int call_double_C_eta(const double *const *in, double *out)
{
    return cybership2_C_eta(in[0], in[1], out);
}

static int call_float_C_eta(const float *const *in, float *out)
{
    return cybership2_f32_C_eta(in[0], in[1], out);
}

static int call_double_D_eta(const double *const *in, double *out)
{
    return cybership2_D_eta(in[0], in[1], out);
}

static int call_float_D_eta(const float *const *in, float *out)
{
    return cybership2_f32_D_eta(in[0], in[1], out);
}

static int call_double_g_eta(const double *const *in, double *out)
{
    return cybership2_g_eta(in[0], out);
}

static int call_float_g_eta(const float *const *in, float *out)
{
    return cybership2_f32_g_eta(in[0], out);
}

static int call_double_S_L_christoffel(const double *const *in, double *out)
{
    return cybership2_S_L_christoffel(in[0], in[1], out);
}

static int call_float_S_L_christoffel(const float *const *in, float *out)
{
    return cybership2_f32_S_L_christoffel(in[0], in[1], out);
}

static int call_double_S_L_alt(const double *const *in, double *out)
{
    return cybership2_S_L_alt(in[0], in[1], out);
}

static int call_float_S_L_alt(const float *const *in, float *out)
{
    return cybership2_f32_S_L_alt(in[0], in[1], out);
}

static int call_double_L(const double *const *in, double *out)
{
    return cybership2_L(in[0], in[1], out);
}

static int call_float_L(const float *const *in, float *out)
{
    return cybership2_f32_L(in[0], in[1], out);
}

static int call_double_E(const double *const *in, double *out)
{
    return cybership2_E(in[0], in[1], out);
}

static int call_float_E(const float *const *in, float *out)
{
    return cybership2_f32_E(in[0], in[1], out);
}

static int call_double_S_H(const double *const *in, double *out)
{
    return cybership2_S_H(in[0], in[1], out);
}

static int call_float_S_H(const float *const *in, float *out)
{
    return cybership2_f32_S_H(in[0], in[1], out);
}

static int call_double_D_H(const double *const *in, double *out)
{
    return cybership2_D_H(in[0], in[1], out);
}

static int call_float_D_H(const float *const *in, float *out)
{
    return cybership2_f32_D_H(in[0], in[1], out);
}

static int call_double_H_body(const double *const *in, double *out)
{
    return cybership2_H_body(in[0], in[1], out);
}

static int call_float_H_body(const float *const *in, float *out)
{
    return cybership2_f32_H_body(in[0], in[1], out);
}

static int call_double_H_inertial(const double *const *in, double *out)
{
    return cybership2_H_inertial(in[0], in[1], out);
}

static int call_float_H_inertial(const float *const *in, float *out)
{
    return cybership2_f32_H_inertial(in[0], in[1], out);
}

static int call_double_f_body(const double *const *in, double *out)
{
    return cybership2_f_body(in[0], in[1], in[2], out);
}

static int call_float_f_body(const float *const *in, float *out)
{
    return cybership2_f32_f_body(in[0], in[1], in[2], out);
}

static int call_double_f_inertial(const double *const *in, double *out)
{
    return cybership2_f_inertial(in[0], in[1], in[2], out);
}

static int call_float_f_inertial(const float *const *in, float *out)
{
    return cybership2_f32_f_inertial(in[0], in[1], in[2], out);
}

static int call_double_tau_body(const double *const *in, double *out)
{
    cybership2_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return cybership2_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return cybership2_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_body(const float *const *in, float *out)
{
    cybership2_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return cybership2_f32_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return cybership2_f32_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_inertial(const double *const *in, double *out)
{
    cybership2_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return cybership2_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return cybership2_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_inertial(const float *const *in, float *out)
{
    cybership2_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return cybership2_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return cybership2_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_body_integral(const double *const *in, double *out)
{
    cybership2_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return cybership2_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return cybership2_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_body_integral(const float *const *in, float *out)
{
    cybership2_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return cybership2_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return cybership2_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_double_tau_inertial_integral(const double *const *in, double *out)
{
    cybership2_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return cybership2_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return cybership2_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_inertial_integral(const float *const *in, float *out)
{
    cybership2_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return cybership2_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return cybership2_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static const function_t FUNCTIONS[] = {
    {"J", 1u, {3u}, 9u, -1, -1, 0u, 8u,
     tv_J_in, tv_J_out, call_double_J, call_float_J},
    {"J_inv", 1u, {3u}, 9u, -1, -1, 0u, 8u,
     tv_J_inv_in, tv_J_inv_out, call_double_J_inv, call_float_J_inv},
    {"mass_matrix", 0u, {0u}, 9u, -1, -1, 0u, 8u,
     tv_mass_matrix_in, tv_mass_matrix_out, call_double_mass_matrix, call_float_mass_matrix},
    {"coriolis", 1u, {3u}, 9u, -1, -1, 0u, 8u,
     tv_coriolis_in, tv_coriolis_out, call_double_coriolis, call_float_coriolis},
    {"damping", 1u, {3u}, 9u, -1, -1, 0u, 8u,
     tv_damping_in, tv_damping_out, call_double_damping, call_float_damping},
    {"restoring", 1u, {3u}, 3u, -1, -1, 0u, 8u,
     tv_restoring_in, tv_restoring_out, call_double_restoring, call_float_restoring},
    {"potential", 1u, {3u}, 1u, -1, -1, 0u, 8u,
     tv_potential_in, tv_potential_out, call_double_potential, call_float_potential},
    {"M_eta", 1u, {3u}, 9u, -1, -1, 0u, 8u,
     tv_M_eta_in, tv_M_eta_out, call_double_M_eta, call_float_M_eta},
    {"M_eta_dot", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_M_eta_dot_in, tv_M_eta_dot_out, call_double_M_eta_dot, call_float_M_eta_dot},
    {"C_eta", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_C_eta_in, tv_C_eta_out, call_double_C_eta, call_float_C_eta},
    {"D_eta", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_D_eta_in, tv_D_eta_out, call_double_D_eta, call_float_D_eta},
    {"g_eta", 1u, {3u}, 3u, -1, -1, 0u, 8u,
     tv_g_eta_in, tv_g_eta_out, call_double_g_eta, call_float_g_eta},
    {"S_L_christoffel", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_S_L_christoffel_in, tv_S_L_christoffel_out, call_double_S_L_christoffel, call_float_S_L_christoffel},
    {"S_L_alt", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_S_L_alt_in, tv_S_L_alt_out, call_double_S_L_alt, call_float_S_L_alt},
    {"L", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_L_in, tv_L_out, call_double_L, call_float_L},
    {"E", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_E_in, tv_E_out, call_double_E, call_float_E},
    {"S_H", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_S_H_in, tv_S_H_out, call_double_S_H, call_float_S_H},
    {"D_H", 2u, {3u, 3u}, 9u, -1, -1, 0u, 8u,
     tv_D_H_in, tv_D_H_out, call_double_D_H, call_float_D_H},
    {"H_body", 2u, {3u, 3u}, 1u, -1, -1, 0u, 8u,
     tv_H_body_in, tv_H_body_out, call_double_H_body, call_float_H_body},
    {"H_inertial", 2u, {3u, 3u}, 1u, -1, -1, 0u, 8u,
     tv_H_inertial_in, tv_H_inertial_out, call_double_H_inertial, call_float_H_inertial},
    {"f_body", 3u, {3u, 3u, 3u}, 6u, -1, 3, 3u, 8u,
     tv_f_body_in, tv_f_body_out, call_double_f_body, call_float_f_body},
    {"f_inertial", 3u, {3u, 3u, 3u}, 6u, -1, 3, 3u, 8u,
     tv_f_inertial_in, tv_f_inertial_out, call_double_f_inertial, call_float_f_inertial},
    {"tau_body", 8u, {3u, 3u, 3u, 3u, 3u, 9u, 9u, 9u}, 3u, -1, 12, 3u, 8u,
     tv_tau_body_in, tv_tau_body_out, call_double_tau_body, call_float_tau_body},
    {"tau_inertial", 8u, {3u, 3u, 3u, 3u, 3u, 9u, 9u, 9u}, 3u, -1, 12, 3u, 8u,
     tv_tau_inertial_in, tv_tau_inertial_out, call_double_tau_inertial, call_float_tau_inertial},
    {"tau_body_integral", 10u, {3u, 3u, 3u, 3u, 3u, 3u, 9u, 9u, 9u, 9u}, 6u, -1, 12, 3u, 8u,
     tv_tau_body_integral_in, tv_tau_body_integral_out, call_double_tau_body_integral, call_float_tau_body_integral},
    {"tau_inertial_integral", 10u, {3u, 3u, 3u, 3u, 3u, 3u, 9u, 9u, 9u, 9u}, 6u, -1, 12, 3u, 8u,
     tv_tau_inertial_integral_in, tv_tau_inertial_integral_out, call_double_tau_inertial_integral, call_float_tau_inertial_integral},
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
    if (!(rc == CYBERSHIP2_ERR_RANGE ? all_zero_d(out_d, f->out_size) : !strict && rc == CYBERSHIP2_OK && all_finite_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    rc = f->ff(pf, out_f);
    if (!(rc == CYBERSHIP2_ERR_RANGE ? all_zero_f(out_f, f->out_size) : !strict && rc == CYBERSHIP2_OK && all_finite_f(out_f, f->out_size))) {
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
    if (f->fd(pd, out_d) != rc || (rc != CYBERSHIP2_OK && !all_zero_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    if (f->ff(pf, out_f) != rc || (rc != CYBERSHIP2_OK && !all_zero_f(out_f, f->out_size))) {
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
        if (f->fd(pd, out_d) != CYBERSHIP2_OK || !within(out_d, f->out + k * f->out_size, f->out_size, RTOL_DOUBLE, FLOOR_DOUBLE, scale)) {
            fail(f, "double result", k);
        }
        if (f->ff(pf, out_f) != CYBERSHIP2_OK) {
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
    if (f->fd(pd, NULL) != CYBERSHIP2_ERR_NULL || f->ff(pf, NULL) != CYBERSHIP2_ERR_NULL) {
        fail(f, "NULL output", 0);
    }
    {
        size_t off = 0;
        for (j = 0; j < f->n_in; ++j) {
            size_t e;
            expect(f, in_d, (long)j, CYBERSHIP2_ERR_NULL, "NULL input");
            /* every element, since the fast path tests most inputs only through the outputs */
            for (e = off; e < off + f->in_size[j]; ++e) {
                double saved = in_d[e];
                in_d[e] = (double)NAN;
                expect(f, in_d, -1, CYBERSHIP2_ERR_NONFINITE, "NaN input");
                in_d[e] = (double)INFINITY;
                expect(f, in_d, -1, CYBERSHIP2_ERR_NONFINITE, "+inf input");
                in_d[e] = -(double)INFINITY;
                expect(f, in_d, -1, CYBERSHIP2_ERR_NONFINITE, "-inf input");
                in_d[e] = saved;
            }
            off += f->in_size[j];
        }
    }
    if (f->theta >= 0) {
        size_t t = (size_t)f->theta;
        in_d[t] = 1.5707963267948966;
        expect(f, in_d, -1, CYBERSHIP2_ERR_SINGULAR, "theta = pi/2");
        in_d[t] = -1.5707963267948966;
        expect(f, in_d, -1, CYBERSHIP2_ERR_SINGULAR, "theta = -pi/2");
        {
            /* a non-finite input outranks the singular pitch (the singular branch scans the inputs) */
            size_t last = total - 1u == t ? 0u : total - 1u;
            double saved = in_d[last];
            in_d[last] = (double)NAN;
            expect(f, in_d, -1, CYBERSHIP2_ERR_NONFINITE, "NaN input at a singular pitch");
            in_d[last] = saved;
        }
        in_d[t] = acos(10.0 * (double)CYBERSHIP2_F32_SINGULAR_COS_THRESHOLD);
        expect(f, in_d, -1, CYBERSHIP2_OK, "|cos theta| just above the thresholds");
        in_d[t] = f->in[t];
    }
    /* overflow: huge finite inputs never give OK with an infinite or NaN output */
    expect_range(f, in_d, 0u, total, 0, "every input huge: neither OK with finite outputs nor ERR_RANGE with zeros");
    if (f->range_at >= 0) {
        expect_range(f, in_d, (size_t)f->range_at, f->range_n, 1, "huge input: not ERR_RANGE with zeroed outputs");
    }
}

/* Reference filter: a run from rest (translations step by 10 v_max/omega, the heading by 350 deg from -3.140625 rad,
 * so that it crosses -pi and is wrapped) against the derivation evaluated in mpmath (40 digits): eta_d and eta_d_dot
 * at checkpoints every 25 steps, the derivative identities of the piecewise-cubic update (the difference
 * of an angle modulo 2 pi), the limits and the wrapped angles at every step. Single calls from the
 * 40-digit states before each checkpoint and before the first step on each velocity limit, rounded to each
 * precision, against the 40-digit step of that rounded state: the accuracy criterion per call, all three outputs
 * (on the velocity limit eta_d_ddot follows the previous eta_d_dot with the gain 1/dt, so over a run it carries the
 * accumulated rounding of eta_d_dot amplified by 1/dt: docs/codegen.md, "Reference filter"); angles are compared
 * modulo 2 pi. The error codes. */
static const double ref_eta0[3] = { 1.5, -2.0, -3.140625 };
/* the angles of eta_d: their differences are taken modulo 2 pi, their values must lie in [-pi, pi) */
static const int ref_angular[3] = { 0, 0, 1 };
static const double ref_setpoint[3] = { 41.5, 38.0, 2.9680273819801535 };
static const double ref_checkpoints[12][9] = {
    { 2.152966834147213711328294, -1.347033165852786288671706, 3.137960156902496834780585, 0.5703738369688356400264989, 0.5703738369688356400264989, -0.004669910769750238468101424, 0.25, 0.25, -0.002545664007052890927929155 },
    { 4.283435690327567771001728, 0.7834356903275677710017283, 3.119164179474958658885821, 1.0, 1.0, -0.009887583176106789696613524, 1.121038771459853656738984e-44, 1.121038771459853656738984e-44, -0.00144428367369986841345822 },
    { 6.783435690327567909779606, 3.283435690327567909779606, 3.091373762130557862547295, 1.0, 1.0, -0.01180691154762618085737384, -3.340955887615244557675671e-52, -3.340955887615244557675671e-52, -1.623635444849148089037642e-4 },
    { 9.283435690327568048557484, 5.783435690327568048557484, 3.062270809967843021996275, 1.0, 1.0, -0.0111666211227023115956775, 9.956824444577826731430502e-60, 9.956824444577826731430502e-60, 5.808351349706114681932527e-4 },
    { 11.78343569032756818733536, 8.283435690327568187335363, 3.036547928103914471987212, 1.0, 1.0, -0.009301518570958744572554411, -2.967364920549937108585388e-67, -2.967364920549937108585388e-67, 8.487398890701432002961765e-4 },
    { 14.28343569032756832611324, 10.78343569032756832611324, 3.015986266687869367234295, 1.0, 1.0, -0.007152991527322951069955274, 8.843436600416711296395624e-75, 8.843436600416711296395624e-75, 8.388985239707506206227166e-4 },
    { 16.78343569032756846489112, 13.28343569032756846489112, 3.000605921462348047278278, 1.0, 1.0, -0.0052067740493929855027302, -2.635549485807630806087144e-82, -2.635549485807630806087144e-82, 7.0720040950535624814149e-4 },
    { 19.283435690327568603669, 15.783435690327568603669, 2.989631000043261623487595, 1.0, 1.0, -0.003640961341345891753562482, 7.854549544476362484953235e-90, 7.854549544476362484953235e-90, 5.451706271632882971000997e-4 },
    { 21.78343569032756874244687, 18.28343569032756874244687, 2.982071078573446489282437, 1.0, 1.0, -0.002469016988262456646390664, -2.340838177346099163577925e-97, -2.340838177346099163577925e-97, 3.965036394099249831486403e-4 },
    { 24.28343569032756888122475, 20.78343569032756888122475, 2.977004718139515108351946, 1.0, 1.0, -0.001633986999889654517403101, 6.976241401869354139500632e-105, 6.976241401869354139500632e-105, 2.767151570444609811814218e-4 },
    { 26.78343569032756902000263, 23.28343569032756902000263, 2.97368376485912941173183, 1.0, 1.0, -0.001060035088814764307591489, -2.079081953128979843706081e-112, -2.079081953128979843706081e-112, 1.872127268547667977695731e-4 },
    { 29.28343569032756915878051, 25.78343569032756915878051, 2.971546433230845774694485, 1.0, 1.0, -6.762900368970367794443666e-4, 6.196147063758909236508849e-120, 6.196147063758909236508849e-120, 1.2360865870889551405297e-4 },
};
#define REF_CALLS 13u
static const int ref_call_step[13] = { 25, 42, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300 };
/* [precision: double, float][call][eta_d, eta_d_dot, eta_d_ddot] */
static const double ref_call_state[2][13][9] = {
    {
        { 2.09717945045033, -1.40282054954967, 3.138414406190597, 0.5453738369688357, 0.5453738369688357, -0.004414940303861298, 0.25, 0.25, -0.0025537453107259155 },
        { 3.3855649732973507, -0.11443502670264918, 3.127408514421268, 0.9703738369688356, 0.9703738369688356, -0.008356907059162314, 0.25, 0.25, -0.0019513231320711201 },
        { 4.183435690327568, 0.6834356903275678, 3.1201456203981754, 1.0, 1.0, -0.009740275527972003, -2.2420775429197073e-44, -2.2420775429197073e-44, -0.0015018692889958748 },
        { 6.683435690327568, 3.183435690327568, 3.092553571844011, 1.0, 1.0, -0.01178858648556804, 6.681911775230489e-52, 6.681911775230489e-52, -0.00020413769667787903 },
        { 9.183435690327569, 5.683435690327568, 3.063390344043483, 1.0, 1.0, -0.01122373826705556, -1.9913648889155653e-59, -1.9913648889155653e-59, 0.0005615077520943488 },
        { 11.683435690327569, 8.183435690327569, 3.037482316791682, 1.0, 1.0, -0.009386186496650142, 5.934729841099874e-67, 5.934729841099874e-67, 0.0008446186247578012 },
        { 14.183435690327569, 10.683435690327569, 3.0167057662476573, 1.0, 1.0, -0.007237058812799798, -1.7686873200833423e-74, -1.7686873200833423e-74, 0.000842447185566194 },
        { 16.683435690327567, 13.183435690327569, 3.001130145327356, 1.0, 1.0, -0.0052778078309712075, 5.271098971615262e-82, 5.271098971615262e-82, 0.0007134752220590807 },
        { 19.183435690327567, 15.683435690327569, 2.98999783269793, 1.0, 1.0, -0.003695798425997157, -1.5709099088952725e-89, -1.5709099088952725e-89, 0.0005515710658620186 },
        { 21.68343569032757, 18.18343569032757, 2.982319971848734, 1.0, 1.0, -0.002508939100122266, 4.6816763546921983e-97, 4.6816763546921983e-97, 0.00040193859778625855 },
        { 24.18343569032757, 20.68343569032757, 2.977169507403001, 1.0, 1.0, -0.0016618681469452526, -1.3952482803738708e-104, -1.3952482803738708e-104, 0.0002809077840674992 },
        { 26.68343569032757, 23.18343569032757, 2.9737907095066314, 1.0, 1.0, -0.0010789086110849105, 4.15816390625796e-112, 4.15816390625796e-112, 0.00019025771854815822 },
        { 29.18343569032757, 25.68343569032757, 2.9716146838122723, 1.0, 1.0, -0.0006887569360633137, -1.2392294127517818e-119, -1.2392294127517818e-119, 0.00012572932461664204 },
    },
    {
        { 2.097179412841797, -1.4028205871582031, 3.1384143829345703, 0.5453738570213318, 0.5453738570213318, -0.004414940252900124, 0.25, 0.25, -0.0025537454057484865 },
        { 3.3855650424957275, -0.11443502455949783, 3.127408504486084, 0.970373809337616, 0.970373809337616, -0.008356907404959202, 0.25, 0.25, -0.0019513231236487627 },
        { 4.183435916900635, 0.6834356784820557, 3.120145559310913, 1.0, 1.0, -0.009740275330841541, -2.2420775429197073e-44, -2.2420775429197073e-44, -0.0015018692938610911 },
        { 6.683435916900635, 3.1834356784820557, 3.0925536155700684, 1.0, 1.0, -0.011788586154580116, 6.681911775230489e-52, 6.681911775230489e-52, -0.0002041377010755241 },
        { 9.183435440063477, 5.683435916900635, 3.0633902549743652, 1.0, 1.0, -0.011223738081753254, -1.9913648889155653e-59, -1.9913648889155653e-59, 0.0005615077679976821 },
        { 11.683435440063477, 8.183435440063477, 3.037482261657715, 1.0, 1.0, -0.009386186487972736, 5.934729841099874e-67, 5.934729841099874e-67, 0.0008446185966022313 },
        { 14.183435440063477, 10.683435440063477, 3.0167057514190674, 1.0, 1.0, -0.007237058598548174, -1.7686873200833423e-74, -1.7686873200833423e-74, 0.0008424471598118544 },
        { 16.683435440063477, 13.183435440063477, 3.0011301040649414, 1.0, 1.0, -0.005277807824313641, 5.271098971615262e-82, 5.271098971615262e-82, 0.0007134752231650054 },
        { 19.183435440063477, 15.683435440063477, 2.9899978637695312, 1.0, 1.0, -0.0036957983393222094, -1.5709099088952725e-89, -1.5709099088952725e-89, 0.0005515710799954832 },
        { 21.683435440063477, 18.183435440063477, 2.9823200702667236, 1.0, 1.0, -0.0025089390110224485, 4.6816763546921983e-97, 4.6816763546921983e-97, 0.0004019385960418731 },
        { 24.183435440063477, 20.683435440063477, 2.9771695137023926, 1.0, 1.0, -0.0016618681838735938, -1.3952482803738708e-104, -1.3952482803738708e-104, 0.00028090778505429626 },
        { 26.683435440063477, 23.183435440063477, 2.9737906455993652, 1.0, 1.0, -0.0010789085645228624, 4.15816390625796e-112, 4.15816390625796e-112, 0.00019025772053282708 },
        { 29.183435440063477, 25.683435440063477, 2.9716145992279053, 1.0, 1.0, -0.0006887569325044751, -1.2392294127517818e-119, -1.2392294127517818e-119, 0.0001257293188245967 },
    },
};
static const double ref_call_result[2][13][9] = {
    {
        { 2.152966834147213622654281, -1.347033165852786377345719, 3.137960156902496890149923, 0.5703738369688356804609874, 0.5703738369688356804609874, -0.004669910769750238446180882, 0.25, 0.25, -0.002545664007052890844414944 },
        { 3.483721126378087039172331, -0.0162788736219128775609418, 3.12656315711339633715609, 0.9914369184844178065768583, 0.9914369184844178065768583, -0.008549338961228156903405739, 0.1712616303116438589559039, 0.1712616303116438589559039, -0.001897314909245734505224378 },
        { 4.283435690327567796353847, 0.783435690327567796353847, 3.119164179474958759246514, 1.0, 1.0, -0.009887583176106789725122114, 1.121038771459853656738984e-44, 1.121038771459853656738984e-44, -0.001444283673699868494207204 },
        { 6.783435690327567796353847, 3.283435690327567796353847, 3.091373762130557712586662, 1.0, 1.0, -0.01180691154762618052188926, -3.340955887615244557675671e-52, -3.340955887615244557675671e-52, -1.623635444849145827282985e-4 },
        { 9.283435690327568684532267, 5.783435690327567796353847, 3.062270809967842802783915, 1.0, 1.0, -0.01116662112270231238913385, 9.956824444577826731430502e-60, 9.956824444577826731430502e-60, 5.808351349706118357954445e-4 },
        { 11.78343569032756868453227, 8.283435690327568684532267, 3.036547928103914641865732, 1.0, 1.0, -0.009301518570958745167159194, -2.967364920549937108585388e-67, -2.967364920549937108585388e-67, 8.487398890701429012212867e-4 },
        { 14.28343569032756868453227, 10.78343569032756868453227, 3.015986266687869153052597, 1.0, 1.0, -0.007152991527322950907058453, 8.843436600416711296395624e-75, 8.843436600416711296395624e-75, 8.388985239707509489565145e-4 },
        { 16.78343569032756690817543, 13.28343569032756868453227, 3.000605921462348032193255, 1.0, 1.0, -0.005206774049392985601063314, -2.635549485807630806087144e-82, -2.635549485807630806087144e-82, 7.072004095053562274341315e-4 },
        { 19.28343569032756690817543, 15.78343569032756868453227, 2.989631000043261721260547, 1.0, 1.0, -0.003640961341345891620894123, 7.854549544476362484953235e-90, 7.854549544476362484953235e-90, 5.451706271632881288441187e-4 },
        { 21.78343569032757046088911, 18.28343569032757046088911, 2.982071078573446619095941, 1.0, 1.0, -0.00246901698826245673923732, -2.340838177346099163577925e-97, -2.340838177346099163577925e-97, 3.965036394099247742266549e-4 },
        { 24.28343569032757046088911, 20.78343569032757046088911, 2.977004718139515010334506, 1.0, 1.0, -0.001633986999889654545589449, 6.976241401869354139500632e-105, 6.976241401869354139500632e-105, 2.767151570444611306260062e-4 },
        { 26.78343569032757046088911, 23.28343569032757046088911, 2.97368376485912947414961, 1.0, 1.0, -0.001060035088814764241060179, -2.079081953128979843706081e-112, -2.079081953128979843706081e-112, 1.87212726854766704688285e-4 },
        { 29.28343569032757046088911, 25.78343569032757046088911, 2.971546433230845911741887, 1.0, 1.0, -6.762900368970368028251378e-4, 6.196147063758909236508849e-120, 6.196147063758909236508849e-120, 1.236086587088952981914094e-4 },
    },
    {
        { 2.152966799393853332411641, -1.347033200606146667588359, 3.137960133644128428925617, 0.5703738573938608169555664, 0.5703738573938608169555664, -0.004669910732200893170148123, 0.25, 0.25, -0.002545664104279781857903542 },
        { 3.483721194745816053759772, -0.0162788723094093185546812, 3.126563147130895924853132, 0.9914369047619402408599854, 0.9914369047619402408599854, -0.008549339310182914024410692, 0.1712619022091939716161196, 0.1712619022091939716161196, -0.001897314923476305613403436 },
        { 4.283435918390750885009766, 0.7834356799721717834472656, 3.119164118392730279733974, 1.0, 1.0, -0.009887582979250795961695834, 1.121038771459853656738984e-44, 1.121038771459853656738984e-44, -0.001444283630422902664838802 },
        { 6.783435918390750885009766, 3.283435679972171783447266, 3.091373805871899903636698, 1.0, 1.0, -0.01180691122327154210597714, -3.340955887615244557675671e-52, -3.340955887615244557675671e-52, -1.623636672916966205634792e-4 },
        { 9.283435441553592681884766, 5.783435918390750885009766, 3.062270720900844579106728, 1.0, 1.0, -0.01116662093046066687898663, 9.956824444577826731430502e-60, 9.956824444577826731430502e-60, 5.808352408318217478117029e-4 },
        { 11.78343544155359268188477, 8.283435441553592681884766, 3.036547872956886196323035, 1.0, 1.0, -0.009301518561669058309186078, -2.967364920549937108585388e-67, -2.967364920549937108585388e-67, 8.487399042383217450183364e-4 },
        { 14.28343544155359268188477, 10.78343544155359268188477, 3.015986251869877262252754, 1.0, 1.0, -0.007152991315584175699292798, 8.843436600416711296395624e-75, 8.843436600416711296395624e-75, 8.388984744141074218620746e-4 },
        { 16.78343544155359268188477, 13.28343544155359268188477, 3.000605880192878631906768, 1.0, 1.0, -0.005206774040599450759595893, -2.635549485807630806087144e-82, -2.635549485807630806087144e-82, 7.072004299490743410225302e-4 },
        { 19.28343544155359268188477, 15.78343544155359268188477, 2.989631031118015606876232, 1.0, 1.0, -0.003640961257248629934815959, 7.854549544476362484953235e-90, 7.854549544476362484953235e-90, 5.451705451333815639208824e-4 },
        { 21.78343544155359268188477, 18.28343544155359268188477, 2.982071176996324929280382, 1.0, 1.0, -0.002469016908753809519151317, -2.340838177346099163577925e-97, -2.340838177346099163577925e-97, 3.965034374331938694761834e-4 },
        { 24.28343544155359268188477, 20.78343544155359268188477, 2.977004724432693858308644, 1.0, 1.0, -0.001633987039009871272083873, 6.976241401869354139500632e-105, 6.976241401869354139500632e-105, 2.767151039109258937702396e-4 },
        { 26.78343544155359268188477, 23.28343544155359268188477, 2.973683700955039880917336, 1.0, 1.0, -0.001060035039075292458286121, -2.079081953128979843706081e-112, -2.079081953128979843706081e-112, 1.872127827938236267323741e-4 },
        { 29.28343544155359268188477, 25.78343544155359268188477, 2.971546348645944180815694, 1.0, 1.0, -6.762900293483466515714742e-4, 6.196147063758909236508849e-120, 6.196147063758909236508849e-120, 1.236087405825459851257259e-4 },
    },
};

/* scale[part] widened to the largest |row[part n + i]|: the output scale of eta_d, eta_d_dot, eta_d_ddot */
static void ref_widen(double scale[3], const double *row)
{
    size_t i;
    for (i = 0; i < 9u; ++i) {
        if (fabs(row[i]) > scale[i / 3u]) {
            scale[i / 3u] = fabs(row[i]);
        }
    }
}

/* got - want, into [-pi, pi) modulo 2 pi for an angle (angular != 0): the filter stores its angles wrapped */
static double ref_delta(double got, double want, int angular)
{
    const double d = got - want;
    return angular ? d - 6.283185307179586 * floor((d + 3.141592653589793) * 0.15915494309189535) : d;
}

/* whether every angle of eta_d[n] lies in [-pi, pi) of its precision (pi_r), to the one ulp below -pi that the
 * rounded quotient of ssa can give (docs/codegen.md, "Reference filter") */
static int ref_wrapped(const double *eta_d, double pi_r, double ulp)
{
    size_t i;
    for (i = 0; i < 3u; ++i) {
        if (ref_angular[i] && !(eta_d[i] >= -pi_r - ulp && eta_d[i] < pi_r)) {
            return 0;
        }
    }
    return 1;
}

static void ref_fail(const char *what, int k)
{
    ++failures;
    printf("FAIL reference filter: %s (step %d)\n", what, k);
}

static void run_reference(void)
{
    static const double vmax[3] = CYBERSHIP2_REFERENCE_VELOCITY_LIMIT;
    static const double amax[3] = CYBERSHIP2_REFERENCE_ACCELERATION_LIMIT;
    const double dt = 0.1;
    const float dtf = (float)dt;
    double scale[3] = { 0.0, 0.0, 0.0 };
    cybership2_reference_t s, saved;
    cybership2_f32_reference_t sf;
    double x[3], v[3], a[3];
    float xf[3], vf[3], af[3], rf[3], ef[3];
    double xd_f[3];
    double bad[3];
    size_t i, c;
    int k;
    for (c = 0; c < 12u; ++c) {
        ref_widen(scale, ref_checkpoints[c]);
    }
    for (c = 0; c < REF_CALLS; ++c) {
        ref_widen(scale, ref_call_result[0][c]);
        ref_widen(scale, ref_call_result[1][c]);
    }
    for (i = 0; i < 3u; ++i) {
        rf[i] = (float)ref_setpoint[i];
        ef[i] = (float)ref_eta0[i];
    }
    if (cybership2_reference_init(&s, ref_eta0) != CYBERSHIP2_OK || cybership2_f32_reference_init(&sf, ef) != CYBERSHIP2_OK) {
        ref_fail("init", 0);
        return;
    }
    for (k = 1; k <= 300; ++k) {
        saved = s;
        if (cybership2_reference_step(&s, ref_setpoint, dt, x, v, a) != CYBERSHIP2_OK) {
            ref_fail("double step", k);
            return;
        }
        if (cybership2_f32_reference_step(&sf, rf, dtf, xf, vf, af) != CYBERSHIP2_OK) {
            ref_fail("float step", k);
            return;
        }
        for (i = 0; i < 3u; ++i) {
            xd_f[i] = (double)xf[i];
        }
        if (!ref_wrapped(x, 3.141592653589793, 4.440892098500626e-16) || !ref_wrapped(xd_f, 3.1415927410125732, 2.384185791015625e-07)) {
            ref_fail("an angle of eta_d is not wrapped to [-pi, pi)", k);
        }
        for (i = 0; i < 3u; ++i) {
            const double dx = ref_delta(x[i], saved.eta_d[i], ref_angular[i]) / dt
                - ((saved.eta_d_dot[i] + v[i]) / 2.0 - (a[i] - saved.eta_d_ddot[i]) * dt / 12.0);
            const double dv = (v[i] - saved.eta_d_dot[i]) / dt - (saved.eta_d_ddot[i] + a[i]) / 2.0;
            if (!(fabs(dx) <= 64.0 * 2.220446049250313e-16 * (scale[0] + scale[1] * dt) / dt)
                || !(fabs(dv) <= 64.0 * 2.220446049250313e-16 * (scale[1] + scale[2] * dt) / dt)) {
                ref_fail("eta_d_dot or eta_d_ddot is not the derivative of eta_d or eta_d_dot", k);
            }
            if (!(fabs(v[i]) <= vmax[i] * (1.0 + 1e-12)) || !(fabs(a[i]) <= amax[i] * (1.0 + 1e-12))) {
                ref_fail("a limit does not hold", k);
            }
        }
        if (k % 25 == 0) {
            const double *want = ref_checkpoints[k / 25 - 1];
            for (i = 0; i < 3u; ++i) {
                const double got[3] = { x[i], v[i], a[i] };
                const double gotf[3] = { (double)xf[i], (double)vf[i], (double)af[i] };
                size_t part;
                for (part = 0; part < 2u; ++part) {
                    const double ref = want[part * 3u + i];
                    const int angular = part == 0u && ref_angular[i];
                    if (!(fabs(ref_delta(got[part], ref, angular)) <= RTOL_DOUBLE * scale[part])) {
                        ref_fail("double against the 40-digit reference", k);
                    }
                    if (!(fabs(ref_delta(gotf[part], ref, angular)) <= 10.0 * RTOL_FLOAT * scale[part])) {
                        ref_fail("float against the 40-digit reference", k);
                    }
                }
            }
        }
    }
    for (c = 0; c < REF_CALLS; ++c) {
        cybership2_reference_t cd;
        cybership2_f32_reference_t cf;
        const double *in_d = ref_call_state[0][c];
        const double *in_f = ref_call_state[1][c];
        size_t part;
        for (i = 0; i < 3u; ++i) {
            cd.eta_d[i] = in_d[i];
            cd.eta_d_dot[i] = in_d[3u + i];
            cd.eta_d_ddot[i] = in_d[6u + i];
            cf.eta_d[i] = (float)in_f[i];
            cf.eta_d_dot[i] = (float)in_f[3u + i];
            cf.eta_d_ddot[i] = (float)in_f[6u + i];
        }
        if (cybership2_reference_step(&cd, ref_setpoint, dt, x, v, a) != CYBERSHIP2_OK
            || cybership2_f32_reference_step(&cf, rf, dtf, xf, vf, af) != CYBERSHIP2_OK) {
            ref_fail("a step from a 40-digit state: not OK", ref_call_step[c]);
            continue;
        }
        for (i = 0; i < 3u; ++i) {
            xd_f[i] = (double)xf[i];
        }
        if (!ref_wrapped(x, 3.141592653589793, 4.440892098500626e-16) || !ref_wrapped(xd_f, 3.1415927410125732, 2.384185791015625e-07)) {
            ref_fail("an angle of eta_d is not wrapped to [-pi, pi) by a step from a 40-digit state", ref_call_step[c]);
        }
        for (part = 0; part < 3u; ++part) {
            const double *got = part == 0u ? x : part == 1u ? v : a;
            const float *gotf = part == 0u ? xf : part == 1u ? vf : af;
            const double *want_d = ref_call_result[0][c] + part * 3u;
            const double *want_f = ref_call_result[1][c] + part * 3u;
            double got_d[3], gotf_d[3];
            for (i = 0; i < 3u; ++i) {
                /* an angle compared modulo 2 pi: want + (got - want wrapped) */
                const int angular = part == 0u && ref_angular[i];
                got_d[i] = angular ? want_d[i] + ref_delta(got[i], want_d[i], 1) : got[i];
                gotf_d[i] = angular ? want_f[i] + ref_delta((double)gotf[i], want_f[i], 1) : (double)gotf[i];
            }
            if (!within(got_d, want_d, 3u, RTOL_DOUBLE, FLOOR_DOUBLE, scale[part])) {
                ref_fail("double step from a 40-digit state against its 40-digit step", ref_call_step[c]);
            }
            if (!within(gotf_d, want_f, 3u, RTOL_FLOAT, FLOOR_FLOAT, scale[part])) {
                ref_fail("float step from a 40-digit state against its 40-digit step", ref_call_step[c]);
            }
        }
    }
    /* error codes: outputs zeroed, state unchanged */
    saved = s;
    for (i = 0; i < 3u; ++i) {
        bad[i] = ref_setpoint[i];
    }
    bad[0] = (double)NAN;
    if (cybership2_reference_step(&s, bad, dt, x, v, a) != CYBERSHIP2_ERR_NONFINITE || !all_zero_d(x, 3u) || !all_zero_d(a, 3u)) {
        ref_fail("NaN setpoint: not ERR_NONFINITE with zeroed outputs", 0);
    }
    if (cybership2_reference_step(&s, ref_setpoint, 0.0, x, v, a) != CYBERSHIP2_ERR_DOMAIN || !all_zero_d(v, 3u)) {
        ref_fail("dt = 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (cybership2_reference_step(&s, ref_setpoint, 2.0 * CYBERSHIP2_REFERENCE_DT_MAX, x, v, a) != CYBERSHIP2_ERR_DOMAIN) {
        ref_fail("dt above the maximum: not ERR_DOMAIN", 0);
    }
    if (cybership2_reference_step(&s, NULL, dt, x, v, a) != CYBERSHIP2_ERR_NULL || cybership2_reference_init(NULL, ref_eta0) != CYBERSHIP2_ERR_NULL) {
        ref_fail("NULL: not ERR_NULL", 0);
    }
    if (cybership2_f32_reference_step(&sf, rf, -1.0f, xf, vf, af) != CYBERSHIP2_ERR_DOMAIN || !all_zero_f(xf, 3u)) {
        ref_fail("float dt < 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (memcmp(&s, &saved, sizeof s) != 0) {
        ref_fail("a failed step changed the state", 0);
    }
}

/* The functions with more than one output array: each output pointer NULL in turn must give ERR_NULL with every
 * other output zeroed and the NULL one not written (both precisions, at the first case). */
typedef struct {
    const char *name;
    size_t n_out;
    size_t offset[2];
    size_t size[2];
} outputs_t;

static const outputs_t OUTPUTS[] = {
    {"tau_body_integral", 2u, {0u, 3u}, {3u, 3u}},
    {"tau_inertial_integral", 2u, {0u, 3u}, {3u, 3u}},
};

static void run_outputs(void)
{
    size_t m, i, j, k, total;
    for (m = 0; m < sizeof OUTPUTS / sizeof OUTPUTS[0]; ++m) {
        const outputs_t *o = &OUTPUTS[m];
        const function_t *f = NULL;
        double in_d[MAX_TOTAL];
        float in_f[MAX_TOTAL];
        double out_d[MAX_OUT];
        float out_f[MAX_OUT];
        const double *pd[MAX_IN];
        const float *pf[MAX_IN];
        for (i = 0; i < sizeof FUNCTIONS / sizeof FUNCTIONS[0]; ++i) {
            if (strcmp(FUNCTIONS[i].name, o->name) == 0) {
                f = &FUNCTIONS[i];
            }
        }
        if (f == NULL) {
            ++failures;
            printf("FAIL %s: not in the function table\n", o->name);
            continue;
        }
        total = 0;
        for (j = 0; j < f->n_in; ++j) {
            pd[j] = in_d + total;
            pf[j] = in_f + total;
            total += f->in_size[j];
        }
        for (i = 0; i < total; ++i) {
            in_d[i] = f->in[i];
            in_f[i] = (float)in_d[i];
        }
        for (k = 0; k < o->n_out; ++k) {
            int ok_d, ok_f;
            for (i = 0; i < f->out_size; ++i) {
                out_d[i] = 1.0;
                out_f[i] = 1.0f;
            }
            null_output = (int)k;
            ok_d = f->fd(pd, out_d) == CYBERSHIP2_ERR_NULL;
            ok_f = f->ff(pf, out_f) == CYBERSHIP2_ERR_NULL;
            null_output = -1;
            for (i = 0; i < f->out_size; ++i) {
                const int is_null = i >= o->offset[k] && i < o->offset[k] + o->size[k];
                ok_d = ok_d && (is_null ? out_d[i] >= 1.0 && out_d[i] <= 1.0 : fabs(out_d[i]) <= 0.0);
                ok_f = ok_f && (is_null ? out_f[i] >= 1.0f && out_f[i] <= 1.0f : fabsf(out_f[i]) <= 0.0f);
            }
            if (!ok_d || !ok_f) {
                fail(f, "one NULL output: not ERR_NULL with the others zeroed", k);
            }
        }
    }
}

int main(void)
{
    size_t i, n = sizeof FUNCTIONS / sizeof FUNCTIONS[0], cases = 0;
    for (i = 0; i < n; ++i) {
        run(&FUNCTIONS[i]);
        cases += FUNCTIONS[i].cases;
    }
    run_outputs();
    run_reference();
    /* the reference filter: two functions (init, step), one case per checked step */
    printf("%s: reference filter, %d steps against the 40-digit run\n", CYBERSHIP2_VESSEL, 300);
    printf("%s: %lu functions, %lu cases, double and float: %d failure(s)\n", CYBERSHIP2_VESSEL, (unsigned long)(n + 2u),
        (unsigned long)(cases + 300u), failures);
    return failures == 0 ? 0 : 1;
}
