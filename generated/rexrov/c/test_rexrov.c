/*
 * test_rexrov.c: checks the double and the float libraries of rexrov, lean (rexrov.h)
 * and analysis (rexrov_analysis.h), against the test vectors, and every error path; and the reference
 * filter against its 40-digit run.
 * GENERATED FILE, DO NOT EDIT.
 * Build: see CMakeLists.txt, or cc -std=c99 test_rexrov.c rexrov.c rexrov_f32.c
 *        rexrov_analysis.c rexrov_analysis_f32.c -lm
 * Exit status 0 when every check passes.
 *
 * Criterion (codegen/verify.py, docs/codegen.md): |got - ref| <= rtol * max(|ref|, floor * scale),
 * scale = largest |ref| of the function over all its cases (the function's output scale).
 */
#include "rexrov.h"
#include "rexrov_f32.h"
#include "rexrov_analysis.h"
#include "rexrov_analysis_f32.h"
#include "test_rexrov_vectors.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define RTOL_DOUBLE 1.0e-12
#define FLOOR_DOUBLE 1.0e-02
#define RTOL_FLOAT 1.0e-05
#define FLOOR_FLOAT 2.0e-01
#define MAX_IN 10
#define MAX_TOTAL 180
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

/* Functions with more than one output array: their wrappers below pass out + offset for each (NULL for the one
 * at index null_output, so that run_outputs can make each output pointer NULL in turn). */
static int null_output = -1;

static int call_double_J(const double *const *in, double *out)
{
    return rexrov_J(in[0], out);
}

static int call_float_J(const float *const *in, float *out)
{
    return rexrov_f32_J(in[0], out);
}

static int call_double_J_inv(const double *const *in, double *out)
{
    return rexrov_J_inv(in[0], out);
}

static int call_float_J_inv(const float *const *in, float *out)
{
    return rexrov_f32_J_inv(in[0], out);
}

static int call_double_mass_matrix(const double *const *in, double *out)
{
    (void)in;
    return rexrov_mass_matrix(out);
}

static int call_float_mass_matrix(const float *const *in, float *out)
{
    (void)in;
    return rexrov_f32_mass_matrix(out);
}

static int call_double_coriolis(const double *const *in, double *out)
{
    return rexrov_coriolis(in[0], out);
}

static int call_float_coriolis(const float *const *in, float *out)
{
    return rexrov_f32_coriolis(in[0], out);
}

static int call_double_damping(const double *const *in, double *out)
{
    return rexrov_damping(in[0], out);
}

static int call_float_damping(const float *const *in, float *out)
{
    return rexrov_f32_damping(in[0], out);
}

static int call_double_restoring(const double *const *in, double *out)
{
    return rexrov_restoring(in[0], out);
}

static int call_float_restoring(const float *const *in, float *out)
{
    return rexrov_f32_restoring(in[0], out);
}

static int call_double_potential(const double *const *in, double *out)
{
    return rexrov_potential(in[0], out);
}

static int call_float_potential(const float *const *in, float *out)
{
    return rexrov_f32_potential(in[0], out);
}

static int call_double_M_eta(const double *const *in, double *out)
{
    return rexrov_M_eta(in[0], out);
}

static int call_float_M_eta(const float *const *in, float *out)
{
    return rexrov_f32_M_eta(in[0], out);
}

static int call_double_M_eta_dot(const double *const *in, double *out)
{
    return rexrov_M_eta_dot(in[0], in[1], out);
}

static int call_float_M_eta_dot(const float *const *in, float *out)
{
    return rexrov_f32_M_eta_dot(in[0], in[1], out);
}

static int call_double_C_eta(const double *const *in, double *out)
{
    return rexrov_C_eta(in[0], in[1], out);
}

static int call_float_C_eta(const float *const *in, float *out)
{
    return rexrov_f32_C_eta(in[0], in[1], out);
}

static int call_double_D_eta(const double *const *in, double *out)
{
    return rexrov_D_eta(in[0], in[1], out);
}

static int call_float_D_eta(const float *const *in, float *out)
{
    return rexrov_f32_D_eta(in[0], in[1], out);
}

static int call_double_g_eta(const double *const *in, double *out)
{
    return rexrov_g_eta(in[0], out);
}

static int call_float_g_eta(const float *const *in, float *out)
{
    return rexrov_f32_g_eta(in[0], out);
}

static int call_double_S_L_christoffel(const double *const *in, double *out)
{
    return rexrov_S_L_christoffel(in[0], in[1], out);
}

static int call_float_S_L_christoffel(const float *const *in, float *out)
{
    return rexrov_f32_S_L_christoffel(in[0], in[1], out);
}

static int call_double_S_L_alt(const double *const *in, double *out)
{
    return rexrov_S_L_alt(in[0], in[1], out);
}

static int call_float_S_L_alt(const float *const *in, float *out)
{
    return rexrov_f32_S_L_alt(in[0], in[1], out);
}

static int call_double_L(const double *const *in, double *out)
{
    return rexrov_L(in[0], in[1], out);
}

static int call_float_L(const float *const *in, float *out)
{
    return rexrov_f32_L(in[0], in[1], out);
}

static int call_double_E(const double *const *in, double *out)
{
    return rexrov_E(in[0], in[1], out);
}

static int call_float_E(const float *const *in, float *out)
{
    return rexrov_f32_E(in[0], in[1], out);
}

static int call_double_S_H(const double *const *in, double *out)
{
    return rexrov_S_H(in[0], in[1], out);
}

static int call_float_S_H(const float *const *in, float *out)
{
    return rexrov_f32_S_H(in[0], in[1], out);
}

static int call_double_D_H(const double *const *in, double *out)
{
    return rexrov_D_H(in[0], in[1], out);
}

static int call_float_D_H(const float *const *in, float *out)
{
    return rexrov_f32_D_H(in[0], in[1], out);
}

static int call_double_H_body(const double *const *in, double *out)
{
    return rexrov_H_body(in[0], in[1], out);
}

static int call_float_H_body(const float *const *in, float *out)
{
    return rexrov_f32_H_body(in[0], in[1], out);
}

static int call_double_H_inertial(const double *const *in, double *out)
{
    return rexrov_H_inertial(in[0], in[1], out);
}

static int call_float_H_inertial(const float *const *in, float *out)
{
    return rexrov_f32_H_inertial(in[0], in[1], out);
}

static int call_double_f_body(const double *const *in, double *out)
{
    return rexrov_f_body(in[0], in[1], in[2], out);
}

static int call_float_f_body(const float *const *in, float *out)
{
    return rexrov_f32_f_body(in[0], in[1], in[2], out);
}

static int call_double_f_inertial(const double *const *in, double *out)
{
    return rexrov_f_inertial(in[0], in[1], in[2], out);
}

static int call_float_f_inertial(const float *const *in, float *out)
{
    return rexrov_f32_f_inertial(in[0], in[1], in[2], out);
}

static int call_double_tau_body(const double *const *in, double *out)
{
    rexrov_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return rexrov_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return rexrov_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_body(const float *const *in, float *out)
{
    rexrov_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return rexrov_f32_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return rexrov_f32_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_inertial(const double *const *in, double *out)
{
    rexrov_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return rexrov_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return rexrov_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_inertial(const float *const *in, float *out)
{
    rexrov_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return rexrov_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return rexrov_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_body_integral(const double *const *in, double *out)
{
    rexrov_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return rexrov_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return rexrov_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
}

static int call_float_tau_body_integral(const float *const *in, float *out)
{
    rexrov_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return rexrov_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return rexrov_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
}

static int call_double_tau_inertial_integral(const double *const *in, double *out)
{
    rexrov_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return rexrov_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return rexrov_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
}

static int call_float_tau_inertial_integral(const float *const *in, float *out)
{
    rexrov_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return rexrov_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return rexrov_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 6);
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
    {"tau_body_integral", 10u, {6u, 6u, 6u, 6u, 6u, 6u, 36u, 36u, 36u, 36u}, 12u, 4, 24, 6u, 8u,
     tv_tau_body_integral_in, tv_tau_body_integral_out, call_double_tau_body_integral, call_float_tau_body_integral},
    {"tau_inertial_integral", 10u, {6u, 6u, 6u, 6u, 6u, 6u, 36u, 36u, 36u, 36u}, 12u, 4, 24, 6u, 8u,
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
    if (!(rc == REXROV_ERR_RANGE ? all_zero_d(out_d, f->out_size) : !strict && rc == REXROV_OK && all_finite_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    rc = f->ff(pf, out_f);
    if (!(rc == REXROV_ERR_RANGE ? all_zero_f(out_f, f->out_size) : !strict && rc == REXROV_OK && all_finite_f(out_f, f->out_size))) {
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
    if (f->fd(pd, out_d) != rc || (rc != REXROV_OK && !all_zero_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    if (f->ff(pf, out_f) != rc || (rc != REXROV_OK && !all_zero_f(out_f, f->out_size))) {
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
        if (f->fd(pd, out_d) != REXROV_OK || !within(out_d, f->out + k * f->out_size, f->out_size, RTOL_DOUBLE, FLOOR_DOUBLE, scale)) {
            fail(f, "double result", k);
        }
        if (f->ff(pf, out_f) != REXROV_OK) {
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
    if (f->fd(pd, NULL) != REXROV_ERR_NULL || f->ff(pf, NULL) != REXROV_ERR_NULL) {
        fail(f, "NULL output", 0);
    }
    {
        size_t off = 0;
        for (j = 0; j < f->n_in; ++j) {
            size_t e;
            expect(f, in_d, (long)j, REXROV_ERR_NULL, "NULL input");
            /* every element, since the fast path tests most inputs only through the outputs */
            for (e = off; e < off + f->in_size[j]; ++e) {
                double saved = in_d[e];
                in_d[e] = (double)NAN;
                expect(f, in_d, -1, REXROV_ERR_NONFINITE, "NaN input");
                in_d[e] = (double)INFINITY;
                expect(f, in_d, -1, REXROV_ERR_NONFINITE, "+inf input");
                in_d[e] = -(double)INFINITY;
                expect(f, in_d, -1, REXROV_ERR_NONFINITE, "-inf input");
                in_d[e] = saved;
            }
            off += f->in_size[j];
        }
    }
    if (f->theta >= 0) {
        size_t t = (size_t)f->theta;
        in_d[t] = 1.5707963267948966;
        expect(f, in_d, -1, REXROV_ERR_SINGULAR, "theta = pi/2");
        in_d[t] = -1.5707963267948966;
        expect(f, in_d, -1, REXROV_ERR_SINGULAR, "theta = -pi/2");
        {
            /* a non-finite input outranks the singular pitch (the singular branch scans the inputs) */
            size_t last = total - 1u == t ? 0u : total - 1u;
            double saved = in_d[last];
            in_d[last] = (double)NAN;
            expect(f, in_d, -1, REXROV_ERR_NONFINITE, "NaN input at a singular pitch");
            in_d[last] = saved;
        }
        in_d[t] = acos(10.0 * (double)REXROV_F32_SINGULAR_COS_THRESHOLD);
        expect(f, in_d, -1, REXROV_OK, "|cos theta| just above the thresholds");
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
static const double ref_eta0[6] = { 1.5, -2.0, 0.5, 0.125, -0.0625, -3.140625 };
/* the angles of eta_d: their differences are taken modulo 2 pi, their values must lie in [-pi, pi) */
static const int ref_angular[6] = { 0, 0, 0, 1, 1, 1 };
static const double ref_setpoint[6] = { 201.5, 198.0, 200.5, 0.625, 0.4375, 2.9680273819801535 };
static const double ref_checkpoints[12][18] = {
    { 4.764834170736068556641471, 1.264834170736068556641471, 3.764834170736068556641471, 0.1381784598001586309260363, -0.04932154019984136907396373, 3.137960156902496834780585, 2.851869184844178200132494, 2.851869184844178200132494, 2.851869184844178200132494, 0.01337830889046890710104723, 0.01337830889046890710104723, -0.004669910769750238468101424, 1.25, 1.25, 1.25, 0.007292790183124602138608854, 0.007292790183124602138608854, -0.002545664007052890927929155 },
    { 15.41717845163783885500864, 11.91717845163783885500864, 14.41717845163783885500864, 0.1920249687212135964430136, 0.00452496872121359644301356, 3.119164179474958658885821, 5.0, 5.0, 5.0, 0.02832583927877383472181764, 0.02832583927877383472181764, -0.009887583176106789696613524, 0.0, 0.0, 0.0, 0.004137567946132608646542357, 0.004137567946132608646542357, -0.00144428367369986841345822 },
    { 27.91717845163783954889803, 24.41717845163783954889803, 26.91717845163783954889803, 0.2716386499582799150353246, 0.0841386499582799150353246, 3.091373762130557862547295, 5.0, 5.0, 5.0, 0.03382431003816275271521187, 0.03382431003816275271521187, -0.01180691154762618085737384, 0.0, 0.0, 0.0, 4.651372922885104891362173e-4, 4.651372922885104891362173e-4, -1.623635444849148089037642e-4 },
    { 40.41717845163784024278742, 36.91717845163784024278742, 39.41717845163784024278742, 0.3550124664730144847800342, 0.1675124664730144847800342, 3.062270809967843021996275, 5.0, 5.0, 5.0, 0.03199001308762396302860451, 0.03199001308762396302860451, -0.0111666211227023115956775, 0.0, 0.0, 0.0, -0.001663970091336377875168004, -0.001663970091336377875168004, 5.808351349706114681932527e-4 },
    { 52.91717845163784093667681, 49.41717845163784093667681, 51.91717845163784093667681, 0.4287030948588501775482423, 0.2412030948588501775482423, 3.036547928103914471987212, 5.0, 5.0, 5.0, 0.02664688785892463293868542, 0.02664688785892463293868542, -0.009301518570958744572554411, 0.0, 0.0, 0.0, -0.002431460677406043052630426, -0.002431460677406043052630426, 8.487398890701432002961765e-4 },
    { 65.4171784516378416305662, 61.9171784516378416305662, 64.4171784516378416305662, 0.4876079158046687806133039, 0.3001079158046687806133039, 3.015986266687869367234295, 5.0, 5.0, 5.0, 0.02049181127042208322438401, 0.02049181127042208322438401, -0.007152991527322951069955274, 0.0, 0.0, 0.0, -0.002403267243163916022963352, -0.002403267243163916022963352, 8.388985239707506206227166e-4 },
    { 77.91717845163784232445559, 74.41717845163784232445559, 76.91717845163784232445559, 0.531669359248496666934376, 0.344169359248496666934376, 3.000605921462348047278278, 5.0, 5.0, 5.0, 0.01491630889542296127001129, 0.01491630889542296127001129, -0.0052067740493929855027302, 0.0, 0.0, 0.0, -0.002025979936729020444131984, -0.002025979936729020444131984, 7.0720040950535624814149e-4 },
    { 90.41717845163784301834498, 86.91717845163784301834498, 89.41717845163784301834498, 0.5631101931385656732208929, 0.3756101931385656732208929, 2.989631000043261623487595, 5.0, 5.0, 5.0, 0.01043058591147053115002169, 0.01043058591147053115002169, -0.003640961341345891753562482, 0.0, 0.0, 0.0, -0.001561798802547828327462491, -0.001561798802547828327462491, 5.451706271632882971000997e-4 },
    { 102.9171784516378437122344, 99.41717845163784371223437, 101.9171784516378437122344, 0.5847677728221029258465875, 0.3972677728221029258465875, 2.982071078573446489282437, 5.0, 5.0, 5.0, 0.007073212648677012179962547, 0.007073212648677012179962547, -0.002469016988262456646390664, 0.0, 0.0, 0.0, -0.001135899254988287724052009, -0.001135899254988287724052009, 3.965036394099249831486403e-4 },
    { 115.4171784516378444061238, 111.9171784516378444061238, 114.4171784516378444061238, 0.5992818263399197460975158, 0.4117818263399197460975158, 2.977004718139515108351946, 5.0, 5.0, 5.0, 0.004681027943646024497066517, 0.004681027943646024497066517, -0.001633986999889654517403101, 0.0, 0.0, 0.0, -7.927305312973690424030714e-4, -7.927305312973690424030714e-4, 2.767151570444609811814218e-4 },
    { 127.9171784516378451000132, 124.4171784516378451000132, 126.9171784516378451000132, 0.6087956566862310601226175, 0.4212956566862310601226175, 2.97368376485912941173183, 5.0, 5.0, 5.0, 0.003036776836243067855162589, 0.003036776836243067855162589, -0.001060035088814764307591489, 0.0, 0.0, 0.0, -5.363249559956810714631806e-4, -5.363249559956810714631806e-4, 1.872127268547667977695731e-4 },
    { 140.4171784516378457939025, 136.9171784516378457939025, 139.4171784516378457939025, 0.6149186607722548831594733, 0.4274186607722548831594733, 2.971546433230845774694485, 5.0, 5.0, 5.0, 0.001937428242047345886962925, 0.001937428242047345886962925, -6.762900368970367794443666e-4, 0.0, 0.0, 0.0, -3.541127227646359272209316e-4, -3.541127227646359272209316e-4, 1.2360865870889551405297e-4 },
};
#define REF_CALLS 13u
static const int ref_call_step[13] = { 25, 42, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300 };
/* [precision: double, float][call][eta_d, eta_d_dot, eta_d_ddot] */
static const double ref_call_state[2][13][18] = {
    {
        { 4.485897252251651, 0.9858972522516507, 3.4858972522516507, 0.13687713144741015, -0.05062286855258985, 3.138414406190597, 2.7268691848441784, 2.7268691848441784, 2.7268691848441784, 0.012647872310672877, 0.012647872310672877, -0.004414940303861298, 1.25, 1.25, 1.25, 0.0073159414127959965, 0.0073159414127959965, -0.0025537453107259155 },
        { 10.927824866486754, 7.4278248664867546, 9.927824866486754, 0.16840668885542562, -0.01909331114457437, 3.127408514421268, 4.851869184844178, 4.851869184844178, 4.851869184844178, 0.02394077521365425, 0.02394077521365425, -0.008356907059162314, 1.25, 1.25, 1.25, 0.0055901289966962045, 0.0055901289966962045, -0.0019513231320711201 },
        { 14.917178451637838, 11.417178451637838, 13.917178451637838, 0.18921334758412664, 0.0017133475841266362, 3.1201456203981754, 5.0, 5.0, 5.0, 0.02790383395236776, 0.02790383395236776, -0.009740275527972003, 0.0, 0.0, 0.0, 0.004302538581988867, 0.004302538581988867, -0.0015018692889958748 },
        { 27.417178451637838, 23.917178451637838, 26.417178451637838, 0.26825874409780953, 0.08075874409780953, 3.092553571844011, 5.0, 5.0, 5.0, 0.03377181260240042, 0.03377181260240042, -0.01178858648556804, 0.0, 0.0, 0.0, 0.0005848114229582116, 0.0005848114229582116, -0.00020413769667787903 },
        { 39.91717845163784, 36.41717845163784, 38.91717845163784, 0.35180523759525106, 0.16430523759525106, 3.063390344043483, 5.0, 5.0, 5.0, 0.03215364165308799, 0.03215364165308799, -0.01122373826705556, 0.0, 0.0, 0.0, -0.0016086012179442144, -0.0016086012179442144, 0.0005615077520943488 },
        { 52.41717845163784, 48.91717845163784, 51.41717845163784, 0.4260262684471583, 0.2385262684471583, 3.037482316791682, 5.0, 5.0, 5.0, 0.02688944359903685, 0.02688944359903685, -0.009386186496650142, 0.0, 0.0, 0.0, -0.002419654124838289, -0.002419654124838289, 0.0008446186247578012 },
        { 64.91717845163784, 61.41717845163784, 63.91717845163784, 0.4855467013977997, 0.2980467013977997, 3.0167057662476573, 5.0, 5.0, 5.0, 0.020732646303069324, 0.020732646303069324, -0.007237058812799798, 0.0, 0.0, 0.0, -0.0024134334097808694, -0.0024134334097808694, 0.000842447185566194 },
        { 77.41717845163784, 73.91717845163784, 76.41717845163784, 0.5301675684992477, 0.3426675684992477, 3.001130145327356, 5.0, 5.0, 5.0, 0.015119805689787274, 0.015119805689787274, -0.0052778078309712075, 0.0, 0.0, 0.0, -0.0020439559505572268, -0.0020439559505572268, 0.0007134752220590807 },
        { 89.91717845163784, 86.41717845163784, 88.91717845163784, 0.5620592949935622, 0.37455929499356216, 2.98999783269793, 5.0, 5.0, 5.0, 0.010587682587036488, 0.010587682587036488, -0.003695798425997157, 0.0, 0.0, 0.0, -0.001580134708771301, -0.001580134708771301, 0.0005515710658620186 },
        { 102.41717845163784, 98.91717845163784, 101.41717845163784, 0.5840547461109455, 0.39655474611094554, 2.982319971848734, 5.0, 5.0, 5.0, 0.007187581074617824, 0.007187581074617824, -0.002508939100122266, 0.0, 0.0, 0.0, -0.0011514692638279471, -0.0011514692638279471, 0.00040193859778625855 },
        { 114.91717845163784, 111.41717845163784, 113.91717845163784, 0.5988097398745792, 0.4113097398745792, 2.977169507403001, 5.0, 5.0, 5.0, 0.004760901546359493, 0.004760901546359493, -0.0016618681469452526, 0.0, 0.0, 0.0, -0.0008047415229719985, -0.0008047415229719985, 0.0002809077840674992 },
        { 127.41717845163784, 123.91717845163784, 126.41717845163784, 0.6084892828390623, 0.4209892828390624, 2.9737907095066314, 5.0, 5.0, 5.0, 0.0030908454947743452, 0.0030908454947743452, -0.0010789086110849105, 0.0, 0.0, 0.0, -0.0005450482146298672, -0.0005450482146298672, 0.00019025771854815822 },
        { 139.91717845163785, 136.41717845163785, 138.91717845163785, 0.6147231372590025, 0.42722313725900246, 2.9716146838122723, 5.0, 5.0, 5.0, 0.0019731432773394874, 0.0019731432773394874, -0.0006887569360633137, 0.0, 0.0, 0.0, -0.0003601879830781937, -0.0003601879830781937, 0.00012572932461664204 },
    },
    {
        { 4.485897064208984, 0.9858972430229187, 3.4858973026275635, 0.1368771344423294, -0.05062286928296089, 3.1384143829345703, 2.7268691062927246, 2.7268691062927246, 2.7268691062927246, 0.012647871859371662, 0.012647871859371662, -0.004414940252900124, 1.25, 1.25, 1.25, 0.007315941620618105, 0.007315941620618105, -0.0025537454057484865 },
        { 10.927824974060059, 7.427824974060059, 9.927824974060059, 0.16840669512748718, -0.019093310460448265, 3.127408504486084, 4.851869106292725, 4.851869106292725, 4.851869106292725, 0.02394077554345131, 0.02394077554345131, -0.008356907404959202, 1.25, 1.25, 1.25, 0.005590129178017378, 0.005590129178017378, -0.0019513231236487627 },
        { 14.9171781539917, 11.4171781539917, 13.9171781539917, 0.1892133504152298, 0.0017133476212620735, 3.120145559310913, 5.0, 5.0, 5.0, 0.027903834357857704, 0.027903834357857704, -0.009740275330841541, 0.0, 0.0, 0.0, 0.004302538465708494, 0.004302538465708494, -0.0015018692938610911 },
        { 27.417179107666016, 23.917179107666016, 26.417179107666016, 0.2682587504386902, 0.08075874298810959, 3.0925536155700684, 5.0, 5.0, 5.0, 0.033771812915802, 0.033771812915802, -0.011788586154580116, 0.0, 0.0, 0.0, 0.0005848114378750324, 0.0005848114378750324, -0.0002041377010755241 },
        { 39.917179107666016, 36.417179107666016, 38.917179107666016, 0.3518052399158478, 0.16430523991584778, 3.0633902549743652, 5.0, 5.0, 5.0, 0.03215363994240761, 0.03215363994240761, -0.011223738081753254, 0.0, 0.0, 0.0, -0.0016086011892184615, -0.0016086011892184615, 0.0005615077679976821 },
        { 52.417179107666016, 48.917179107666016, 51.417179107666016, 0.42602625489234924, 0.23852626979351044, 3.037482261657715, 5.0, 5.0, 5.0, 0.026889443397521973, 0.026889443397521973, -0.009386186487972736, 0.0, 0.0, 0.0, -0.0024196540471166372, -0.0024196540471166372, 0.0008446185966022313 },
        { 64.91717529296875, 61.417179107666016, 63.917179107666016, 0.48554670810699463, 0.29804670810699463, 3.0167057514190674, 5.0, 5.0, 5.0, 0.02073264680802822, 0.02073264680802822, -0.007237058598548174, 0.0, 0.0, 0.0, -0.002413433510810137, -0.002413433510810137, 0.0008424471598118544 },
        { 77.41717529296875, 73.91717529296875, 76.41717529296875, 0.5301675796508789, 0.3426675796508789, 3.0011301040649414, 5.0, 5.0, 5.0, 0.015119805932044983, 0.015119805932044983, -0.005277807824313641, 0.0, 0.0, 0.0, -0.002043955959379673, -0.002043955959379673, 0.0007134752231650054 },
        { 89.91717529296875, 86.41717529296875, 88.91717529296875, 0.5620592832565308, 0.37455928325653076, 2.9899978637695312, 5.0, 5.0, 5.0, 0.010587682947516441, 0.010587682947516441, -0.0036957983393222094, 0.0, 0.0, 0.0, -0.0015801347326487303, -0.0015801347326487303, 0.0005515710799954832 },
        { 102.41717529296875, 98.91717529296875, 101.41717529296875, 0.5840547680854797, 0.39655473828315735, 2.9823200702667236, 5.0, 5.0, 5.0, 0.007187581155449152, 0.007187581155449152, -0.0025089390110224485, 0.0, 0.0, 0.0, -0.0011514693032950163, -0.0011514693032950163, 0.0004019385960418731 },
        { 114.91717529296875, 111.41717529296875, 113.91717529296875, 0.5988097190856934, 0.41130974888801575, 2.9771695137023926, 5.0, 5.0, 5.0, 0.004760901443660259, 0.004760901443660259, -0.0016618681838735938, 0.0, 0.0, 0.0, -0.0008047415176406503, -0.0008047415176406503, 0.00028090778505429626 },
        { 127.41717529296875, 123.91717529296875, 126.41717529296875, 0.6084892749786377, 0.4209892749786377, 2.9737906455993652, 5.0, 5.0, 5.0, 0.0030908454209566116, 0.0030908454209566116, -0.0010789085645228624, 0.0, 0.0, 0.0, -0.0005450482130981982, -0.0005450482130981982, 0.00019025772053282708 },
        { 139.91717529296875, 136.41717529296875, 138.91717529296875, 0.6147231459617615, 0.4272231459617615, 2.9716145992279053, 5.0, 5.0, 5.0, 0.0019731433130800724, 0.0019731433130800724, -0.0006887569325044751, 0.0, 0.0, 0.0, -0.00036018798709847033, -0.00036018798709847033, 0.0001257293188245967 },
    },
};
static const double ref_call_result[2][13][18] = {
    {
        { 4.764834170736069001449826, 1.264834170736068557360616, 3.764834170736068557360616, 0.1381784598001586318283287, -0.04932154019984136817167128, 3.137960156902496890149923, 2.851869184844178402304937, 2.851869184844178402304937, 2.851869184844178402304937, 0.0133783088904689072472612, 0.0133783088904689072472612, -0.004669910769750238446180882, 1.25, 1.25, 1.25, 0.007292790183124601910701, 0.007292790183124601910701, -0.002545664007052890844414944 },
        { 11.4186056318904351866098, 7.918605631890436074788218, 10.4186056318904351866098, 0.1708284591515056163050962, -0.01667154084849437328659006, 3.12656315711339633715609, 4.95718459242208897737314, 4.95718459242208897737314, 4.95718459242208897737314, 0.02449205200525663021145443, 0.02449205200525663021064128, -0.008549338961228156903405739, 0.8563081515582204050025444, 0.8563081515582204050025444, 0.8563081515582204050025444, 0.005435406835351369410085245, 0.005435406835351369393822212, -0.001897314909245734505224378 },
        { 15.41717845163783809359082, 11.91717845163783809359082, 14.41717845163783809359082, 0.1920249687212136000054438, 0.004524968721213596319165988, 3.119164179474958759246514, 5.0, 5.0, 5.0, 0.02832583927877383422778496, 0.02832583927877383422807295, -0.009887583176106789725122114, 0.0, 0.0, 0.0, 0.004137567946132608277151863, 0.004137567946132608282911687, -0.001444283673699868494207204 },
        { 27.91717845163783809359082, 24.41717845163783809359082, 26.91717845163783809359082, 0.2716386499582799153630339, 0.08413864995827991536303388, 3.091373762130557712586662, 5.0, 5.0, 5.0, 0.03382431003816275559654785, 0.03382431003816275559654785, -0.01180691154762618052188926, 0.0, 0.0, 0.0, 4.651372922885104722539245e-4, 4.651372922885104722539245e-4, -1.623635444849145827282985e-4 },
        { 40.41717845163783809359082, 36.91717845163783809359082, 39.41717845163783809359082, 0.3550124664730144880416193, 0.1675124664730144880416193, 3.062270809967842802783915, 5.0, 5.0, 5.0, 0.03199001308762396047811341, 0.03199001308762396047811341, -0.01116662112270231238913385, 0.0, 0.0, 0.0, -0.001663970091336377933247122, -0.001663970091336377933247122, 5.808351349706118357954445e-4 },
        { 52.91717845163783809359082, 49.41717845163783809359082, 51.91717845163783809359082, 0.4287030948588501769425332, 0.2412030948588501769425332, 3.036547928103914641865732, 5.0, 5.0, 5.0, 0.02664688785892463375530388, 0.02664688785892463375530388, -0.009301518570958745167159194, 0.0, 0.0, 0.0, -0.002431460677406042947663548, -0.002431460677406042947663548, 8.487398890701429012212867e-4 },
        { 65.41717845163783809359082, 61.91717845163783809359082, 64.41717845163783809359082, 0.487607915804668763430407, 0.300107915804668763430407, 3.015986266687869153052597, 5.0, 5.0, 5.0, 0.02049181127042208423401974, 0.02049181127042208423401974, -0.007152991527322950907058453, 0.0, 0.0, 0.0, -0.002403267243163916032149476, -0.002403267243163916032149476, 8.388985239707509489565145e-4 },
        { 77.91717845163783809359082, 74.41717845163783809359082, 76.91717845163783809359082, 0.5316693592484967205870612, 0.3441693592484966650760545, 3.000605921462348032193255, 5.0, 5.0, 5.0, 0.01491630889542296183950734, 0.01491630889542296184384414, -0.005206774049392985601063314, 0.0, 0.0, 0.0, -0.002025979936729020723781085, -0.002025979936729020637044912, 7.072004095053562274341315e-4 },
        { 90.41717845163783809359082, 86.91717845163783809359082, 89.41717845163783809359082, 0.5631101931385657177239203, 0.3756101931385656622129136, 2.989631000043261721260547, 5.0, 5.0, 5.0, 0.01043058591147053168507202, 0.01043058591147053168940883, -0.003640961341345891620894123, 0.0, 0.0, 0.0, -0.001561798802547828496509621, -0.001561798802547828409773447, 5.451706271632881288441187e-4 },
        { 102.9171784516378380935908, 99.41717845163783809359082, 101.9171784516378380935908, 0.5847677728221029195407768, 0.3972677728221029195407768, 2.982071078573446619095941, 5.0, 5.0, 5.0, 0.007073212648677012501506043, 0.007073212648677012501506043, -0.00246901698826245673923732, 0.0, 0.0, 0.0, -0.001135899254988287717221054, -0.001135899254988287717221054, 3.965036394099247742266549e-4 },
        { 115.4171784516378380935908, 111.9171784516378380935908, 114.4171784516378380935908, 0.5992818263399197414257736, 0.4117818263399197414257736, 2.977004718139515010334506, 5.0, 5.0, 5.0, 0.004681027943646024530166918, 0.004681027943646024530166918, -0.001633986999889654545589449, 0.0, 0.0, 0.0, -7.927305312973690789799118e-4, -7.927305312973690789799118e-4, 2.767151570444611306260062e-4 },
        { 127.9171784516378380935908, 124.4171784516378380935908, 126.9171784516378380935908, 0.6087956566862310153404817, 0.4212956566862310708514884, 2.97368376485912947414961, 5.0, 5.0, 5.0, 0.003036776836243067830710327, 0.003036776836243067826373518, -0.001060035088814764241060179, 0.0, 0.0, 0.0, -5.363249559956810136333439e-4, -5.363249559956811003695177e-4, 1.87212726854766704688285e-4 },
        { 140.4171784516378523044455, 136.9171784516378523044455, 139.4171784516378523044455, 0.6149186607722549304007267, 0.4274186607722548748897201, 2.971546433230845911741887, 5.0, 5.0, 5.0, 0.001937428242047345944994622, 0.00193742824204734594933143, -6.762900368970368028251378e-4, 0.0, 0.0, 0.0, -3.541127227646359990292432e-4, -3.541127227646359122930694e-4, 1.236086587088952981914094e-4 },
    },
    {
        { 4.764833979087872962987493, 1.264834157901807289159368, 3.764834217506452064549993, 0.1381784627709024370433786, -0.04932154095437816014128286, 3.137960133644128428925617, 2.851869108155369758605957, 2.851869108155369758605957, 2.851869108155369758605957, 0.01337830847022679132069632, 0.01337830847051782963393728, -0.004669910732200893170148123, 1.25, 1.25, 1.25, 0.007292790378797408320371565, 0.007292790384618174498454479, -0.002545664104279781857903542 },
        { 11.41860574027755497253378, 7.91860574027755497253378, 10.41860574027755497253378, 0.1708284654939001895821438, -0.01667154009402070619484845, 3.126563147130895924853132, 4.957184553612023591995239, 4.957184553612023591995239, 4.957184553612023591995239, 0.02449205235980604884913101, 0.02449205236024260631899244, -0.008549339310182914024410692, 0.8563089149995309859584125, 0.8563089149995309859584125, 0.8563089149995309859584125, 0.005435406984784123436693637, 0.005435406993515272703818009, -0.001897314923476305613403436 },
        { 15.41717816144227981567383, 11.91717816144227981567383, 14.41717816144227981567383, 0.192024971634487630936831, 0.004524968840527183048334925, 3.119164118392730279733974, 5.0, 5.0, 5.0, 0.02832583967863592181402087, 0.02832583967885420054895159, -0.009887582979250795961695834, 0.0, 0.0, 0.0, 0.004137567824088474524590886, 0.004137567828454049158153072, -0.001444283630422902664838802 },
        { 27.91717911511659622192383, 24.41717911511659622192383, 26.91717911511659622192383, 0.2716386563809492903737586, 0.08413864893038809600443569, 3.091373805871899903636698, 5.0, 5.0, 5.0, 0.0338243103529039953491256, 0.03382431035348607197560751, -0.01180691122327154210597714, 0.0, 0.0, 0.0, 4.651372885193802778069916e-4, 4.651373001609126339728206e-4, -1.623636672916966205634792e-4 },
        { 40.41717911511659622192383, 36.91717911511659622192383, 39.41717911511659622192383, 0.3550124686703994496487942, 0.1675124686703994496487942, 3.062270720900844579106728, 5.0, 5.0, 5.0, 0.0319900113786513897974368, 0.0319900113786513897974368, -0.01116662093046066687898663, 0.0, 0.0, 0.0, -0.001663970037140791819949004, -0.001663970037140791819949004, 5.808352408318217478117029e-4 },
        { 52.91717911511659622192383, 49.41717911511659622192383, 51.91717911511659622192383, 0.4287030813240170822754405, 0.2412030962251394710140863, 3.036547872956886196323035, 5.0, 5.0, 5.0, 0.02664688766251519608401703, 0.02664688766135104283105321, -0.009301518561669058309186078, 0.0, 0.0, 0.0, -0.002431460580731653175340368, -0.002431460604014717887672026, 8.487399042383217450183364e-4 },
        { 65.41717530041933059692383, 61.91717911511659622192383, 64.41717911511659622192383, 0.4876079225943689844452373, 0.3001079225943689844452373, 3.015986251869877262252754, 5.0, 5.0, 5.0, 0.02049181176107821262405613, 0.02049181176107821262405613, -0.007152991315584175699292798, 0.0, 0.0, 0.0, -0.002403267356415597286178887, -0.002403267356415597286178887, 8.388984744141074218620746e-4 },
        { 77.91717530041933059692383, 74.41717530041933059692383, 76.91717530041933059692383, 0.5316693704465010774148857, 0.3441693704465010774148857, 3.000605880192878631906768, 5.0, 5.0, 5.0, 0.01491630913271422689151375, 0.01491630913271422689151375, -0.005206774040599450759595893, 0.0, 0.0, 0.0, -0.00202597996658867608721355, -0.00202597996658867608721355, 7.072004299490743410225302e-4 },
        { 90.41717530041933059692383, 86.91717530041933059692383, 89.41717530041933059692383, 0.5631101814530279375896866, 0.3756101814530279375896866, 2.989631031118015606876232, 5.0, 5.0, 5.0, 0.01043058626790402634007078, 0.01043058626790402634007078, -0.003640961257248629934815959, 0.0, 0.0, 0.0, -0.001561798812781111604058859, -0.001561798812781111604058859, 5.451705451333815639208824e-4 },
        { 102.9171753004193305969238, 99.41717530041933059692383, 101.9171753004193305969238, 0.5847677948150079995613358, 0.3972677650127632220840441, 2.982071176996324929280382, 5.0, 5.0, 5.0, 0.007073212722224473093107166, 0.007073212724552779599034802, -0.002469016908753809519151317, 0.0, 0.0, 0.0, -0.001135899327114113033579401, -0.001135899280547983608916085, 3.965034374331938694761834e-4 },
        { 115.4171753004193305969238, 111.9171753004193305969238, 114.4171753004193305969238, 0.5992818055478225954635785, 0.4117818353500673729408702, 2.977004724432693858308644, 5.0, 5.0, 5.0, 0.004681027841999084887105021, 0.004681027839670778381177385, -0.001633987039009871272083873, 0.0, 0.0, 0.0, -7.927304917786490070369387e-4, -7.927305383447784317002549e-4, 2.767151039109258937702396e-4 },
        { 127.9171753004193305969238, 124.4171753004193305969238, 126.9171753004193305969238, 0.6087956488229799910019186, 0.4212956488229799910019186, 2.973683700955039880917336, 5.0, 5.0, 5.0, 0.003036776762456870725977573, 0.003036776762456870725977573, -0.001060035039075292458286121, 0.0, 0.0, 0.0, -5.363249407829042943521292e-4, -5.363249407829042943521292e-4, 1.872127827938236267323741e-4 },
        { 140.4171753004193305969238, 136.9171753004193305969238, 139.4171753004193305969238, 0.614918669481431560738892, 0.427418669481431560738892, 2.971546348645944180815694, 5.0, 5.0, 5.0, 0.001937428276159900347581022, 0.001937428276159900347581022, -6.762900293483466515714742e-4, 0.0, 0.0, 0.0, -3.541127406610604919957874e-4, -3.541127406610604919957874e-4, 1.236087405825459851257259e-4 },
    },
};

/* scale[part] widened to the largest |row[part n + i]|: the output scale of eta_d, eta_d_dot, eta_d_ddot */
static void ref_widen(double scale[3], const double *row)
{
    size_t i;
    for (i = 0; i < 18u; ++i) {
        if (fabs(row[i]) > scale[i / 6u]) {
            scale[i / 6u] = fabs(row[i]);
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
    for (i = 0; i < 6u; ++i) {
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
    static const double vmax[6] = REXROV_REFERENCE_VELOCITY_LIMIT;
    static const double amax[6] = REXROV_REFERENCE_ACCELERATION_LIMIT;
    const double dt = 0.1;
    const float dtf = (float)dt;
    double scale[3] = { 0.0, 0.0, 0.0 };
    rexrov_reference_t s, saved;
    rexrov_f32_reference_t sf;
    double x[6], v[6], a[6];
    float xf[6], vf[6], af[6], rf[6], ef[6];
    double xd_f[6];
    double bad[6];
    size_t i, c;
    int k;
    for (c = 0; c < 12u; ++c) {
        ref_widen(scale, ref_checkpoints[c]);
    }
    for (c = 0; c < REF_CALLS; ++c) {
        ref_widen(scale, ref_call_result[0][c]);
        ref_widen(scale, ref_call_result[1][c]);
    }
    for (i = 0; i < 6u; ++i) {
        rf[i] = (float)ref_setpoint[i];
        ef[i] = (float)ref_eta0[i];
    }
    if (rexrov_reference_init(&s, ref_eta0) != REXROV_OK || rexrov_f32_reference_init(&sf, ef) != REXROV_OK) {
        ref_fail("init", 0);
        return;
    }
    for (k = 1; k <= 300; ++k) {
        saved = s;
        if (rexrov_reference_step(&s, ref_setpoint, dt, x, v, a) != REXROV_OK) {
            ref_fail("double step", k);
            return;
        }
        if (rexrov_f32_reference_step(&sf, rf, dtf, xf, vf, af) != REXROV_OK) {
            ref_fail("float step", k);
            return;
        }
        for (i = 0; i < 6u; ++i) {
            xd_f[i] = (double)xf[i];
        }
        if (!ref_wrapped(x, 3.141592653589793, 4.440892098500626e-16) || !ref_wrapped(xd_f, 3.1415927410125732, 2.384185791015625e-07)) {
            ref_fail("an angle of eta_d is not wrapped to [-pi, pi)", k);
        }
        for (i = 0; i < 6u; ++i) {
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
            for (i = 0; i < 6u; ++i) {
                const double got[3] = { x[i], v[i], a[i] };
                const double gotf[3] = { (double)xf[i], (double)vf[i], (double)af[i] };
                size_t part;
                for (part = 0; part < 2u; ++part) {
                    const double ref = want[part * 6u + i];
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
        rexrov_reference_t cd;
        rexrov_f32_reference_t cf;
        const double *in_d = ref_call_state[0][c];
        const double *in_f = ref_call_state[1][c];
        size_t part;
        for (i = 0; i < 6u; ++i) {
            cd.eta_d[i] = in_d[i];
            cd.eta_d_dot[i] = in_d[6u + i];
            cd.eta_d_ddot[i] = in_d[12u + i];
            cf.eta_d[i] = (float)in_f[i];
            cf.eta_d_dot[i] = (float)in_f[6u + i];
            cf.eta_d_ddot[i] = (float)in_f[12u + i];
        }
        if (rexrov_reference_step(&cd, ref_setpoint, dt, x, v, a) != REXROV_OK
            || rexrov_f32_reference_step(&cf, rf, dtf, xf, vf, af) != REXROV_OK) {
            ref_fail("a step from a 40-digit state: not OK", ref_call_step[c]);
            continue;
        }
        for (i = 0; i < 6u; ++i) {
            xd_f[i] = (double)xf[i];
        }
        if (!ref_wrapped(x, 3.141592653589793, 4.440892098500626e-16) || !ref_wrapped(xd_f, 3.1415927410125732, 2.384185791015625e-07)) {
            ref_fail("an angle of eta_d is not wrapped to [-pi, pi) by a step from a 40-digit state", ref_call_step[c]);
        }
        for (part = 0; part < 3u; ++part) {
            const double *got = part == 0u ? x : part == 1u ? v : a;
            const float *gotf = part == 0u ? xf : part == 1u ? vf : af;
            const double *want_d = ref_call_result[0][c] + part * 6u;
            const double *want_f = ref_call_result[1][c] + part * 6u;
            double got_d[6], gotf_d[6];
            for (i = 0; i < 6u; ++i) {
                /* an angle compared modulo 2 pi: want + (got - want wrapped) */
                const int angular = part == 0u && ref_angular[i];
                got_d[i] = angular ? want_d[i] + ref_delta(got[i], want_d[i], 1) : got[i];
                gotf_d[i] = angular ? want_f[i] + ref_delta((double)gotf[i], want_f[i], 1) : (double)gotf[i];
            }
            if (!within(got_d, want_d, 6u, RTOL_DOUBLE, FLOOR_DOUBLE, scale[part])) {
                ref_fail("double step from a 40-digit state against its 40-digit step", ref_call_step[c]);
            }
            if (!within(gotf_d, want_f, 6u, RTOL_FLOAT, FLOOR_FLOAT, scale[part])) {
                ref_fail("float step from a 40-digit state against its 40-digit step", ref_call_step[c]);
            }
        }
    }
    /* error codes: outputs zeroed, state unchanged */
    saved = s;
    for (i = 0; i < 6u; ++i) {
        bad[i] = ref_setpoint[i];
    }
    bad[0] = (double)NAN;
    if (rexrov_reference_step(&s, bad, dt, x, v, a) != REXROV_ERR_NONFINITE || !all_zero_d(x, 6u) || !all_zero_d(a, 6u)) {
        ref_fail("NaN setpoint: not ERR_NONFINITE with zeroed outputs", 0);
    }
    if (rexrov_reference_step(&s, ref_setpoint, 0.0, x, v, a) != REXROV_ERR_DOMAIN || !all_zero_d(v, 6u)) {
        ref_fail("dt = 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (rexrov_reference_step(&s, ref_setpoint, 2.0 * REXROV_REFERENCE_DT_MAX, x, v, a) != REXROV_ERR_DOMAIN) {
        ref_fail("dt above the maximum: not ERR_DOMAIN", 0);
    }
    if (rexrov_reference_step(&s, NULL, dt, x, v, a) != REXROV_ERR_NULL || rexrov_reference_init(NULL, ref_eta0) != REXROV_ERR_NULL) {
        ref_fail("NULL: not ERR_NULL", 0);
    }
    if (rexrov_f32_reference_step(&sf, rf, -1.0f, xf, vf, af) != REXROV_ERR_DOMAIN || !all_zero_f(xf, 6u)) {
        ref_fail("float dt < 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (memcmp(&s, &saved, sizeof s) != 0) {
        ref_fail("a failed step changed the state", 0);
    }
}

/* Control allocation: 8 forces (gauges 0 to 40 of the attainable set along seeded directions) against
 * the two-stage allocation evaluated in mpmath (40 digits) with each precision's margin; u within
 * ALLOC_RTOL_* x the largest |thrust limit|, tau_achieved within ALLOC_RTOL_* x the largest |reference force|; the
 * bounds, tau_achieved = B u, tau met when not saturated, the return code, aliasing and the error codes. */
#define ALLOC_RTOL_DOUBLE 1e-9
#define ALLOC_RTOL_FLOAT 1e-4
#define ALLOC_CASES 8u
static const double alloc_tau[8][6] = {
    { -0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
    { 834.6220630198507, 340.4187048431966, 863.2904408940798, 418.93954839293616, 1257.6969714196587, -262.88554087879606 },
    { 1307.1592077240211, 1429.7760714727228, -1866.4402160089596, -469.8825062170923, -2933.274380814125, -2317.7571975495703 },
    { -3036.4206856345745, 1178.3098996127876, -2354.847662920444, 1963.3739281959606, 3303.8389153079393, -2041.7217467378373 },
    { -1712.4477013870492, -2400.0570635688537, 795.0675714770402, -3839.2020804658123, -648.2273644885563, 871.0405960456891 },
    { 5635.034205615922, 1235.2321031165914, 2791.7994811820563, -3310.200102220817, -2270.119313286658, 6313.290163609521 },
    { -12296.653136455143, -22273.05255384072, 4983.652584869969, -14502.234640241593, 2696.110343968888, 6885.979063949552 },
    { -53929.28219891371, 15093.656319653963, 11028.305599266698, -103219.33838534466, 64182.871642385995, -124458.47910331762 },
};
static const double alloc_u[2][8][8] = {
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { -343.5191323443900132534482, -844.3973112457678835839882, 355.6026887542320004348609, -63.42923345793138621170256, 230.8131366620412403855033, 526.5373995833269787384531, -332.5776221706194187003089, -424.7729140747488004236476 },
        { 1012.538923936117707980319, 1454.239883237672976090741, -846.7413904912719359916207, 316.565442985683450152379, -1188.859527516825161080804, 1774.639519098011404401106, -64.57334873878961428750929, -521.2066428423966290327928 },
        { 1443.266379510233898133874, -1799.999999999999373737011, 2000.0, 800.1039888406492599308604, -1655.233053597618317724548, -135.2598809977524518656651, 1493.159924527042319450953, 297.3330100683284501392602 },
        { -1999.999996274709701538086, 1999.999996274709701538086, -2000.0, 1249.833638220253719340686, -17.02301035273303192814395, -1262.704066243828983098958, 670.5702216539201262989834, 609.1568549426418887281183 },
        { -1999.999996274709701538086, 1999.999996274709701538086, -2000.0, -678.3662062291736136069087, 1999.999997060700152952623, 1265.204963290483373803489, -2000.0, 1856.001205659363428343328 },
        { -2000.0, 1852.279553878519159834289, -1999.999996274709701538086, 1999.999996274709701538086, 1999.999995488719250123549, -2000.0, 1999.999996274710643139975, -689.1898263954766429442415 },
        { -2000.0, -1999.999996274709701538086, -1255.967196677359421361293, 1999.999996274709701538086, -1999.999998530350076476311, 1999.999998530350076476311, 1999.999998530350076476312, -1999.999998530350076476312 },
    },
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { -343.5191557060149996189782, -844.3973287147264845148083, 355.6026949552077473984252, -63.42922519821206975152408, 230.8131476034213154251479, 526.537400044057374246311, -332.577631717004382633253, -424.772915930474307038206 },
        { 1012.538912122872456213188, 1454.239899228680370782928, -846.7414039992202745127357, 316.5654207086637531527552, -1188.859516022182321028242, 1774.639483264562502225995, -64.57339957703554816188267, -521.2065676653446330358707 },
        { 1443.266337305357294645928, -1799.999937364928633483173, 2000.0, 800.1039614892580811267426, -1655.233092292067701186361, -135.2598255413741833684136, 1493.159925417456177078776, 297.3329924159857074759992 },
        { -1999.755859374999999996843, 1999.755859374999999996843, -2000.0, 1249.875026324438035000252, -16.94909474112716568219091, -1262.769918506743651476094, 670.5802037504828245804724, 609.1388094973879925778124 },
        { -1999.755859374999999996843, 1999.755859374999999996843, -2000.0, -678.3602393553573128988891, 1999.80737004522390311263, 1265.00423069348329401025, -2000.0, 1855.828244500157619914844 },
        { -2000.0, 1852.346676511500100586386, -1999.755859375000000003157, 1999.755859375000000003157, 1999.704348704776096906738, -2000.0, 1999.755859375000941612663, -689.4647318908550429164226 },
        { -2000.0, -1999.755859375, -1255.774573571625436931459, 1999.755859375000000003157, -1999.903685022611951546631, 1999.903685022611951546631, 1999.903685022611951564667, -1999.903685022611951564667 },
    },
};
static const double alloc_achieved[2][8][6] = {
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { 834.622063019850656928611, 340.4187048431966218231537, 863.2904408940797793547972, 418.9395483929361603259167, 1257.696971419658666491159, -262.8855408787960641348036 },
        { 1307.159207724021143803839, 1429.776071472722833277658, -1866.440216008959623650298, -469.8825062170923274607048, -2933.274380814124924654607, -2317.757197549570264527574 },
        { -3036.420685634574510913808, 1178.309899612787603473407, -2354.847662920443781331414, 1963.373928195960615994409, 3303.838915307939259946579, -2041.721746737837293039775 },
        { -1689.973899223675232151237, -2472.892233187385412088484, 722.9880196307934045622583, -3274.588362492697961024211, -474.0118438422467503778267, 871.0405960456890852583456 },
        { 2838.520144863292473078707, 1070.271899509380376316693, 2581.329659588520562282063, -2031.438833947863546772013, -2836.92624922494422657496, 3345.140583191675478413013 },
        { -950.4800041231734759130027, -6407.296851556303606615733, 142.368570815367974912052, -4027.729472978476725935782, 258.882064504882944325143, 830.2307712554565444838702 },
        { -757.8239029282517210411459, -695.5071265848494174185106, 3138.004308702590857708333, -1417.101040460368948818893, 4474.066349152670362859884, -5636.094706456300682622504 },
    },
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { 834.6220703125, 340.418701171875, 863.29046630859375, 418.939544677734375, 1257.697021484375, -262.885528564453125 },
        { 1307.1591796875, 1429.776123046875, -1866.440185546875, -469.88250732421875, -2933.2744140625, -2317.757080078125 },
        { -3036.420654296875, 1178.3099365234375, -2354.84765625, 1963.3739013671875, 3303.8388671875, -2041.7218017578125 },
        { -1689.969107367959669244304, -2472.915423214379601320909, 722.9481310074092532073261, -3274.409169304712392861172, -473.9742820167961278628213, 871.04058837890625 },
        { 2838.363346458774323929759, 1070.24689156764574307229, 2581.323908893070023411446, -2031.245434875160799009996, -2836.900517869142091899159, 3344.965969203559821680527 },
        { -950.3113172309938150638489, -6407.019592295924915334223, 142.3038800188143121568033, -4027.522013189597559343155, 258.7983841609120267758386, 830.0950207814661955883414 },
        { -757.7766749321073682199748, -695.46598036478933596403, 3137.818664284438934198418, -1417.017204725220605489272, 4473.787522914185554443597, -5635.751547122945346340558 },
    },
};
static const int alloc_saturated[2][8] = {
    { 0, 0, 0, 0, 1, 1, 1, 1 },
    { 0, 0, 0, 0, 1, 1, 1, 1 },
};

static void alloc_fail(const char *what, size_t k)
{
    ++failures;
    printf("FAIL allocate case %lu: %s\n", (unsigned long)k, what);
}

/* got (as doubles) within rtol * scale of want, elementwise */
static int alloc_near(const double *got, const double *want, size_t n, double tol)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!(fabs(got[i] - want[i]) <= tol)) {
            return 0;
        }
    }
    return 1;
}

static void run_allocation(void)
{
    static const double umin[8] = REXROV_THRUST_MIN;
    static const double umax[8] = REXROV_THRUST_MAX;
    static const float uminf[8] = REXROV_F32_THRUST_MIN;
    static const float umaxf[8] = REXROV_F32_THRUST_MAX;
    static const double B[48] = REXROV_THRUST_CONFIGURATION;
    double scale_u = 0.0, scale_t = 1.0;
    double u[8], ta[6], buf[6], uf_d[8], taf_d[6], bu[6];
    float tf[6], uf[8], taf[6], buff[6];
    size_t i, j, k;
    int rc;
    for (i = 0; i < 8u; ++i) {
        scale_u = fmax(scale_u, fmax(fabs(umin[i]), fabs(umax[i])));
    }
    for (k = 0; k < ALLOC_CASES; ++k) {
        for (i = 0; i < 6u; ++i) {
            scale_t = fmax(scale_t, fabs(alloc_achieved[0][k][i]));
        }
    }
    for (k = 0; k < ALLOC_CASES; ++k) {
        const double *tau = alloc_tau[k];
        rc = rexrov_allocate(tau, u, ta);
        if (rc != (alloc_saturated[0][k] ? REXROV_SATURATED : REXROV_OK)) {
            alloc_fail("double return code", k);
        }
        if (!alloc_near(u, alloc_u[0][k], 8u, ALLOC_RTOL_DOUBLE * scale_u) || !alloc_near(ta, alloc_achieved[0][k], 6u, ALLOC_RTOL_DOUBLE * scale_t)) {
            alloc_fail("double result against the 40-digit reference", k);
        }
        for (i = 0; i < 6u; ++i) {
            bu[i] = 0.0;
            for (j = 0; j < 8u; ++j) {
                bu[i] += B[i * 8u + j] * u[j];
            }
        }
        if (!alloc_near(ta, bu, 6u, 1e-12 * scale_t)) {
            alloc_fail("double tau_achieved is not B u", k);
        }
        if (!alloc_saturated[0][k] && !alloc_near(ta, tau, 6u, ALLOC_RTOL_DOUBLE * scale_t)) {
            alloc_fail("double OK but tau not met", k);
        }
        for (j = 0; j < 8u; ++j) {
            if (!(u[j] >= umin[j] && u[j] <= umax[j])) {
                alloc_fail("double thrust outside its limits", k);
            }
        }
        for (i = 0; i < 6u; ++i) {
            buf[i] = tau[i];
            tf[i] = (float)tau[i];
            buff[i] = tf[i];
        }
        if (rexrov_allocate(buf, u, buf) != rc || memcmp(buf, ta, sizeof ta) != 0) {
            alloc_fail("double tau_achieved aliasing tau", k);
        }
        rc = rexrov_f32_allocate(tf, uf, taf);
        if (rc != (alloc_saturated[1][k] ? REXROV_SATURATED : REXROV_OK)) {
            alloc_fail("float return code", k);
        }
        for (j = 0; j < 8u; ++j) {
            uf_d[j] = (double)uf[j];
            if (!(uf[j] >= uminf[j] && uf[j] <= umaxf[j])) {
                alloc_fail("float thrust outside its limits", k);
            }
        }
        for (i = 0; i < 6u; ++i) {
            taf_d[i] = (double)taf[i];
        }
        if (!alloc_near(uf_d, alloc_u[1][k], 8u, ALLOC_RTOL_FLOAT * scale_u) || !alloc_near(taf_d, alloc_achieved[1][k], 6u, ALLOC_RTOL_FLOAT * scale_t)) {
            alloc_fail("float result against the 40-digit reference", k);
        }
        for (i = 0; i < 6u; ++i) {
            bu[i] = (double)tf[i];
        }
        if (!alloc_saturated[1][k] && !alloc_near(taf_d, bu, 6u, ALLOC_RTOL_FLOAT * scale_t)) {
            alloc_fail("float OK but tau not met", k);
        }
        if (rexrov_f32_allocate(buff, uf, buff) != rc || memcmp(buff, taf, sizeof taf) != 0) {
            alloc_fail("float tau_achieved aliasing tau", k);
        }
    }
    /* error codes: outputs zeroed */
    for (i = 0; i < 6u; ++i) {
        buf[i] = alloc_tau[7][i];
        buff[i] = (float)buf[i];
    }
    for (j = 0; j < 3u; ++j) {
        for (i = 0; i < 8u; ++i) {
            u[i] = 1.0;
            uf[i] = 1.0f;
        }
        for (i = 0; i < 6u; ++i) {
            ta[i] = 1.0;
            taf[i] = 1.0f;
        }
        if (j == 0u) {
            rc = rexrov_allocate(NULL, u, ta);
            if (rc != REXROV_ERR_NULL || !all_zero_d(u, 8u) || !all_zero_d(ta, 6u)
                || rexrov_f32_allocate(NULL, uf, taf) != REXROV_ERR_NULL || !all_zero_f(uf, 8u) || !all_zero_f(taf, 6u)) {
                alloc_fail("NULL tau: not ERR_NULL with zeroed outputs", 0);
            }
        } else if (j == 1u) {
            if (rexrov_allocate(buf, NULL, ta) != REXROV_ERR_NULL || !all_zero_d(ta, 6u)
                || rexrov_f32_allocate(buff, NULL, taf) != REXROV_ERR_NULL || !all_zero_f(taf, 6u)) {
                alloc_fail("NULL u: not ERR_NULL with zeroed tau_achieved", 0);
            }
        } else {
            if (rexrov_allocate(buf, u, NULL) != REXROV_ERR_NULL || !all_zero_d(u, 8u)
                || rexrov_f32_allocate(buff, uf, NULL) != REXROV_ERR_NULL || !all_zero_f(uf, 8u)) {
                alloc_fail("NULL tau_achieved: not ERR_NULL with zeroed u", 0);
            }
        }
    }
    for (j = 0; j < 3u; ++j) {
        const double bad = j == 0u ? (double)NAN : (j == 1u ? (double)INFINITY : -(double)INFINITY);
        buf[5] = bad;
        buff[5] = (float)bad;
        if (rexrov_allocate(buf, u, ta) != REXROV_ERR_NONFINITE || !all_zero_d(u, 8u) || !all_zero_d(ta, 6u)
            || rexrov_f32_allocate(buff, uf, taf) != REXROV_ERR_NONFINITE || !all_zero_f(uf, 8u) || !all_zero_f(taf, 6u)) {
            alloc_fail("NaN or infinite tau: not ERR_NONFINITE with zeroed outputs", j);
        }
    }
    /* huge finite tau: ERR_RANGE with zeroed outputs, or a saturated allocation within the limits */
    for (i = 0; i < 6u; ++i) {
        buf[i] = (i % 2u) ? -1.0e308 : 1.0e308;
        buff[i] = (i % 2u) ? -3.0e38f : 3.0e38f;
    }
    rc = rexrov_allocate(buf, u, ta);
    if (!(rc == REXROV_ERR_RANGE ? all_zero_d(u, 8u) && all_zero_d(ta, 6u) : rc == REXROV_SATURATED && all_finite_d(u, 8u))) {
        alloc_fail("huge double tau: neither ERR_RANGE with zeros nor SATURATED", 0);
    }
    rc = rexrov_f32_allocate(buff, uf, taf);
    if (!(rc == REXROV_ERR_RANGE ? all_zero_f(uf, 8u) && all_zero_f(taf, 6u) : rc == REXROV_SATURATED && all_finite_f(uf, 8u))) {
        alloc_fail("huge float tau: neither ERR_RANGE with zeros nor SATURATED", 0);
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
    {"tau_body_integral", 2u, {0u, 6u}, {6u, 6u}},
    {"tau_inertial_integral", 2u, {0u, 6u}, {6u, 6u}},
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
            ok_d = f->fd(pd, out_d) == REXROV_ERR_NULL;
            ok_f = f->ff(pf, out_f) == REXROV_ERR_NULL;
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
    run_allocation();
    printf("%s: allocate, %lu forces against the 40-digit two-stage allocation\n", REXROV_VESSEL, (unsigned long)ALLOC_CASES);
    /* the reference filter: two functions (init, step), one case per checked step; allocate: one, a case per force */
    printf("%s: reference filter, %d steps against the 40-digit run\n", REXROV_VESSEL, 300);
    printf("%s: %lu functions, %lu cases, double and float: %d failure(s)\n", REXROV_VESSEL, (unsigned long)(n + 3u),
        (unsigned long)(cases + 300u + ALLOC_CASES), failures);
    return failures == 0 ? 0 : 1;
}
