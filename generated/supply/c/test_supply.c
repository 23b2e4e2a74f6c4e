/*
 * test_supply.c: checks the double and the float libraries of supply, lean (supply.h)
 * and analysis (supply_analysis.h), against the test vectors, and every error path; and the reference
 * filter against its 40-digit run.
 * GENERATED FILE, DO NOT EDIT.
 * Build: see CMakeLists.txt, or cc -std=c99 test_supply.c supply.c supply_f32.c
 *        supply_analysis.c supply_analysis_f32.c -lm
 * Exit status 0 when every check passes.
 *
 * Criterion (codegen/verify.py, docs/codegen.md): |got - ref| <= rtol * max(|ref|, floor * scale),
 * scale = largest |ref| of the function over all its cases (the function's output scale).
 */
#include "supply.h"
#include "supply_f32.h"
#include "supply_analysis.h"
#include "supply_analysis_f32.h"
#include "test_supply_vectors.h"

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
    return supply_J(in[0], out);
}

static int call_float_J(const float *const *in, float *out)
{
    return supply_f32_J(in[0], out);
}

static int call_double_J_inv(const double *const *in, double *out)
{
    return supply_J_inv(in[0], out);
}

static int call_float_J_inv(const float *const *in, float *out)
{
    return supply_f32_J_inv(in[0], out);
}

static int call_double_mass_matrix(const double *const *in, double *out)
{
    (void)in;
    return supply_mass_matrix(out);
}

static int call_float_mass_matrix(const float *const *in, float *out)
{
    (void)in;
    return supply_f32_mass_matrix(out);
}

static int call_double_coriolis(const double *const *in, double *out)
{
    return supply_coriolis(in[0], out);
}

static int call_float_coriolis(const float *const *in, float *out)
{
    return supply_f32_coriolis(in[0], out);
}

static int call_double_damping(const double *const *in, double *out)
{
    return supply_damping(in[0], out);
}

static int call_float_damping(const float *const *in, float *out)
{
    return supply_f32_damping(in[0], out);
}

static int call_double_restoring(const double *const *in, double *out)
{
    return supply_restoring(in[0], out);
}

static int call_float_restoring(const float *const *in, float *out)
{
    return supply_f32_restoring(in[0], out);
}

static int call_double_potential(const double *const *in, double *out)
{
    return supply_potential(in[0], out);
}

static int call_float_potential(const float *const *in, float *out)
{
    return supply_f32_potential(in[0], out);
}

static int call_double_M_eta(const double *const *in, double *out)
{
    return supply_M_eta(in[0], out);
}

static int call_float_M_eta(const float *const *in, float *out)
{
    return supply_f32_M_eta(in[0], out);
}

static int call_double_M_eta_dot(const double *const *in, double *out)
{
    return supply_M_eta_dot(in[0], in[1], out);
}

static int call_float_M_eta_dot(const float *const *in, float *out)
{
    return supply_f32_M_eta_dot(in[0], in[1], out);
}

static int call_double_C_eta(const double *const *in, double *out)
{
    return supply_C_eta(in[0], in[1], out);
}

static int call_float_C_eta(const float *const *in, float *out)
{
    return supply_f32_C_eta(in[0], in[1], out);
}

static int call_double_D_eta(const double *const *in, double *out)
{
    return supply_D_eta(in[0], in[1], out);
}

static int call_float_D_eta(const float *const *in, float *out)
{
    return supply_f32_D_eta(in[0], in[1], out);
}

static int call_double_g_eta(const double *const *in, double *out)
{
    return supply_g_eta(in[0], out);
}

static int call_float_g_eta(const float *const *in, float *out)
{
    return supply_f32_g_eta(in[0], out);
}

static int call_double_S_L_christoffel(const double *const *in, double *out)
{
    return supply_S_L_christoffel(in[0], in[1], out);
}

static int call_float_S_L_christoffel(const float *const *in, float *out)
{
    return supply_f32_S_L_christoffel(in[0], in[1], out);
}

static int call_double_S_L_alt(const double *const *in, double *out)
{
    return supply_S_L_alt(in[0], in[1], out);
}

static int call_float_S_L_alt(const float *const *in, float *out)
{
    return supply_f32_S_L_alt(in[0], in[1], out);
}

static int call_double_L(const double *const *in, double *out)
{
    return supply_L(in[0], in[1], out);
}

static int call_float_L(const float *const *in, float *out)
{
    return supply_f32_L(in[0], in[1], out);
}

static int call_double_E(const double *const *in, double *out)
{
    return supply_E(in[0], in[1], out);
}

static int call_float_E(const float *const *in, float *out)
{
    return supply_f32_E(in[0], in[1], out);
}

static int call_double_S_H(const double *const *in, double *out)
{
    return supply_S_H(in[0], in[1], out);
}

static int call_float_S_H(const float *const *in, float *out)
{
    return supply_f32_S_H(in[0], in[1], out);
}

static int call_double_D_H(const double *const *in, double *out)
{
    return supply_D_H(in[0], in[1], out);
}

static int call_float_D_H(const float *const *in, float *out)
{
    return supply_f32_D_H(in[0], in[1], out);
}

static int call_double_H_body(const double *const *in, double *out)
{
    return supply_H_body(in[0], in[1], out);
}

static int call_float_H_body(const float *const *in, float *out)
{
    return supply_f32_H_body(in[0], in[1], out);
}

static int call_double_H_inertial(const double *const *in, double *out)
{
    return supply_H_inertial(in[0], in[1], out);
}

static int call_float_H_inertial(const float *const *in, float *out)
{
    return supply_f32_H_inertial(in[0], in[1], out);
}

static int call_double_f_body(const double *const *in, double *out)
{
    return supply_f_body(in[0], in[1], in[2], out);
}

static int call_float_f_body(const float *const *in, float *out)
{
    return supply_f32_f_body(in[0], in[1], in[2], out);
}

static int call_double_f_inertial(const double *const *in, double *out)
{
    return supply_f_inertial(in[0], in[1], in[2], out);
}

static int call_float_f_inertial(const float *const *in, float *out)
{
    return supply_f32_f_inertial(in[0], in[1], in[2], out);
}

static int call_double_tau_body(const double *const *in, double *out)
{
    supply_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return supply_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return supply_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_body(const float *const *in, float *out)
{
    supply_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return supply_f32_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return supply_f32_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_inertial(const double *const *in, double *out)
{
    supply_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return supply_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return supply_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_inertial(const float *const *in, float *out)
{
    supply_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return supply_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return supply_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_body_integral(const double *const *in, double *out)
{
    supply_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return supply_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return supply_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_body_integral(const float *const *in, float *out)
{
    supply_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return supply_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return supply_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_double_tau_inertial_integral(const double *const *in, double *out)
{
    supply_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return supply_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return supply_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_inertial_integral(const float *const *in, float *out)
{
    supply_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return supply_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return supply_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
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
    if (!(rc == SUPPLY_ERR_RANGE ? all_zero_d(out_d, f->out_size) : !strict && rc == SUPPLY_OK && all_finite_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    rc = f->ff(pf, out_f);
    if (!(rc == SUPPLY_ERR_RANGE ? all_zero_f(out_f, f->out_size) : !strict && rc == SUPPLY_OK && all_finite_f(out_f, f->out_size))) {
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
    if (f->fd(pd, out_d) != rc || (rc != SUPPLY_OK && !all_zero_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    if (f->ff(pf, out_f) != rc || (rc != SUPPLY_OK && !all_zero_f(out_f, f->out_size))) {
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
        if (f->fd(pd, out_d) != SUPPLY_OK || !within(out_d, f->out + k * f->out_size, f->out_size, RTOL_DOUBLE, FLOOR_DOUBLE, scale)) {
            fail(f, "double result", k);
        }
        if (f->ff(pf, out_f) != SUPPLY_OK) {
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
    if (f->fd(pd, NULL) != SUPPLY_ERR_NULL || f->ff(pf, NULL) != SUPPLY_ERR_NULL) {
        fail(f, "NULL output", 0);
    }
    {
        size_t off = 0;
        for (j = 0; j < f->n_in; ++j) {
            size_t e;
            expect(f, in_d, (long)j, SUPPLY_ERR_NULL, "NULL input");
            /* every element, since the fast path tests most inputs only through the outputs */
            for (e = off; e < off + f->in_size[j]; ++e) {
                double saved = in_d[e];
                in_d[e] = (double)NAN;
                expect(f, in_d, -1, SUPPLY_ERR_NONFINITE, "NaN input");
                in_d[e] = (double)INFINITY;
                expect(f, in_d, -1, SUPPLY_ERR_NONFINITE, "+inf input");
                in_d[e] = -(double)INFINITY;
                expect(f, in_d, -1, SUPPLY_ERR_NONFINITE, "-inf input");
                in_d[e] = saved;
            }
            off += f->in_size[j];
        }
    }
    if (f->theta >= 0) {
        size_t t = (size_t)f->theta;
        in_d[t] = 1.5707963267948966;
        expect(f, in_d, -1, SUPPLY_ERR_SINGULAR, "theta = pi/2");
        in_d[t] = -1.5707963267948966;
        expect(f, in_d, -1, SUPPLY_ERR_SINGULAR, "theta = -pi/2");
        {
            /* a non-finite input outranks the singular pitch (the singular branch scans the inputs) */
            size_t last = total - 1u == t ? 0u : total - 1u;
            double saved = in_d[last];
            in_d[last] = (double)NAN;
            expect(f, in_d, -1, SUPPLY_ERR_NONFINITE, "NaN input at a singular pitch");
            in_d[last] = saved;
        }
        in_d[t] = acos(10.0 * (double)SUPPLY_F32_SINGULAR_COS_THRESHOLD);
        expect(f, in_d, -1, SUPPLY_OK, "|cos theta| just above the thresholds");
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
static const double ref_setpoint[3] = { 2001.5, 1998.0, 2.9680273819801535 };
static const double ref_checkpoints[12][9] = {
    { 1.577936851971765357634122, -1.922063148028234642365878, -3.14063180127337773370268, 0.092066256828349159800065, 0.092066256828349159800065, -8.034296558207025718048507e-6, 0.07134927004783552423250375, 0.07134927004783552423250375, -6.226398406146511412860037e-6 },
    { 2.094986283133518269837578, -1.405013716866481730162422, -3.140676926116212960870031, 0.3453677377731673165876148, 0.3453677377731673165876148, -3.018626123977642186241602e-5, 0.125, 0.125, -1.131831642799040427995921e-5 },
    { 3.349030627566436652604103, -0.1509693724335633473958966, -3.140792270919271814720504, 0.6578677377731673339348496, 0.6578677377731673339348496, -6.379512042016746932232958e-5, 0.125, 0.125, -1.541365714264894695629399e-5 },
    { 5.384324971999355122106803, 1.884324971999355122106803, -3.141003496174764375433066, 0.9703677377731673512820843, 0.9703677377731673512820843, -1.065271042386527282689418e-4, 0.125, 0.125, -1.86363425308696958514764e-5 },
    { 8.200869316432273678345676, 4.700869316432273678345676, -3.141330801654618840171999, 1.282867737773167368629319, 1.282867737773167368629319, -1.563421136883774409706468e-4, 0.125, 0.125, -2.109759043204105549091164e-5 },
    { 11.79866366086519232132072, 8.298663660865192321320723, 3.141395685048542466874128, 1.595367737773167385976554, 1.595367737773167385976554, -2.114634419565421815283255e-4, 0.125, 0.125, -2.289708252575219166390075e-5 },
    { 16.17770800529811105103194, 12.67770800529811105103194, 3.140794056235697290790128, 1.907867737773167403323789, 1.907867737773167403323789, -2.703502888161010304925958e-4, 0.125, 0.125, -2.412403220733028341723441e-5 },
    { 21.33800234973102986747934, 17.83800234973102986747934, 3.140041909086301885876524, 2.220367737773167420671023, 2.220367737773167420671023, -3.31672828156539886568048e-4, 0.125, 0.125, -2.485816052808144675169092e-5 },
    { 27.27954669416394877066291, 23.77954669416394877066291, 3.13913461821847218709749, 2.532867737773167438018258, 2.532867737773167438018258, -3.942896083531965596395733e-4, 0.125, 0.125, -2.517058772755315874538307e-5 },
    { 34.00234103859686776058265, 30.50234103859686776058265, 3.138070197942572588658695, 2.845367737773167455365493, 2.845367737773167455365493, -4.572270832403854390061719e-4, 0.125, 0.125, -2.512464729102868700525348e-5 },
    { 41.50638538302978683723857, 38.00638538302978683723857, 3.13684890603950453702475, 3.157867737773167472712728, 3.157867737773167472712728, -5.196610880918664730086074e-4, 0.125, 0.125, -2.477662891695996906721646e-5 },
    { 49.79167972746270600063066, 46.29167972746270600063066, 3.135472891596669419707836, 3.470367737773167490059962, 3.470367737773167490059962, -5.809000903326229498666813e-4, 0.125, 0.125, -2.417645627271935695634651e-5 },
};
#define REF_CALLS 12u
static const int ref_call_step[12] = { 25, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300 };
/* [precision: double, float][call][eta_d, eta_d_dot, eta_d_ddot] */
static const double ref_call_state[2][12][9] = {
    {
        { 1.5690826505172608, -1.9309173494827392, -3.1406310285985377, 0.08506099348083121, 0.08506099348083121, -7.4229720062896855e-06, 0.06875599690252354, 0.06875599690252354, -6.0000926322002935e-06 },
        { 2.0610745093562017, -1.4389254906437985, -3.1406739637755514, 0.3328677377731673, 0.3328677377731673, -2.9063613193402626e-05, 0.125, 0.125, -1.1134644499485494e-05 },
        { 3.28386885378912, -0.2161311462108801, -3.1407859682317207, 0.6453677377731674, 0.6453677377731674, -6.22610685499247e-05, 0.125, 0.125, -1.5267380262206558e-05 },
        { 5.287913198222038, 1.7879131982220384, -3.140992936456742, 0.9578677377731674, 0.9578677377731674, -0.00010466914931858499, 0.125, 0.125, -1.8522755870485113e-05 },
        { 8.073207542654957, 4.5732075426549565, -3.141315272789342, 1.2703677377731675, 1.2703677377731675, -0.0001542366104563416, 0.125, 0.125, -2.1012474208675923e-05 },
        { 11.639751887087876, 8.139751887087876, 3.1414167170080343, 1.5828677377731675, 1.5828677377731675, -0.00020917675496721542, 0.125, 0.125, -2.2836657260783355e-05 },
        { 15.987546231520794, 12.487546231520794, 3.1408209707096084, 1.8953677377731675, 1.8953677377731675, -0.0002679398413142893, 0.125, 0.125, -2.408491782890372e-05 },
        { 21.116590575953712, 17.616590575953712, 3.1400749521130176, 2.2078677377731672, 2.2078677377731672, -0.000329188053180024, 0.125, 0.125, -2.483733900223688e-05 },
        { 27.02688492038663, 23.52688492038663, 3.139173921335067, 2.5203677377731672, 2.5203677377731672, -0.0003917728105203814, 0.125, 0.125, -2.51653689287493e-05 },
        { 33.71842926481955, 30.21842926481955, 3.138115795014343, 2.8328677377731672, 2.8328677377731672, -0.0004547142189835558, 0.125, 0.125, -2.5132637845563913e-05 },
        { 41.19122360925247, 37.69122360925247, 3.1369007482333777, 3.1453677377731677, 3.1453677377731677, -0.0005171824714573238, 0.125, 0.125, -2.4795703773891742e-05 },
        { 49.44526795368539, 45.94526795368539, 3.135530860676294, 3.4578677377731677, 3.4578677377731677, -0.0005784810308801685, 0.125, 0.125, -2.420473277636944e-05 },
    },
    {
        { 1.5690826177597046, -1.9309173822402954, -3.1406309604644775, 0.08506099134683609, 0.08506099134683609, -7.422971975756809e-06, 0.06875599920749664, 0.06875599920749664, -6.000092525937362e-06 },
        { 2.0610744953155518, -1.4389255046844482, -3.140673875808716, 0.33286774158477783, 0.33286774158477783, -2.9063612601021305e-05, 0.125, 0.125, -1.1134644410049077e-05 },
        { 3.2838687896728516, -0.21613115072250366, -3.1407859325408936, 0.6453677415847778, 0.6453677415847778, -6.226106779649854e-05, 0.125, 0.125, -1.5267380149452947e-05 },
        { 5.2879133224487305, 1.787913203239441, -3.1409928798675537, 0.9578677415847778, 0.9578677415847778, -0.00010466914682183415, 0.125, 0.125, -1.852275636338163e-05 },
        { 8.07320785522461, 4.573207378387451, -3.141315221786499, 1.2703677415847778, 1.2703677415847778, -0.00015423660806845874, 0.125, 0.125, -2.1012474462622777e-05 },
        { 11.639751434326172, 8.139751434326172, 3.1414167881011963, 1.5828677415847778, 1.5828677415847778, -0.0002091767528327182, 0.125, 0.125, -2.2836657080915757e-05 },
        { 15.98754596710205, 12.48754596710205, 3.1408209800720215, 1.8953677415847778, 1.8953677415847778, -0.00026793984579853714, 0.125, 0.125, -2.408491855021566e-05 },
        { 21.11659049987793, 17.61659049987793, 3.1400749683380127, 2.2078676223754883, 2.2078676223754883, -0.0003291880420874804, 0.125, 0.125, -2.4837339879013598e-05 },
        { 27.026884078979492, 23.526884078979492, 3.139173984527588, 2.5203676223754883, 2.5203676223754883, -0.00039177280268631876, 0.125, 0.125, -2.5165369152091444e-05 },
        { 33.71842956542969, 30.218429565429688, 3.138115882873535, 2.8328676223754883, 2.8328676223754883, -0.00045471423072740436, 0.125, 0.125, -2.513263825676404e-05 },
        { 41.19122314453125, 37.69122314453125, 3.1369006633758545, 3.1453676223754883, 3.1453676223754883, -0.0005171824595890939, 0.125, 0.125, -2.4795703211566433e-05 },
        { 49.44526672363281, 45.94526672363281, 3.135530948638916, 3.4578676223754883, 3.4578676223754883, -0.0005784810055047274, 0.125, 0.125, -2.4204733563237824e-05 },
    },
};
static const double ref_call_result[2][12][9] = {
    {
        { 1.577936851971765405448356, -1.922063148028234594551644, -3.14063180127337779053033, 0.09206625682834916340793574, 0.09206625682834916340793574, -8.034296558207025727230275e-6, 0.07134927004783552679035471, 0.07134927004783552679035471, -6.226398406146510589960448e-6 },
        { 2.094986283133518466222743, -1.405013716866481755821862, -3.140676926116213132377927, 0.3453677377731673055205608, 0.3453677377731673055205608, -3.018626123977642081530789e-5, 0.125, 0.125, -1.131831642799040415074398e-5 },
        { 3.349030627566436596797382, -0.1509693724335633476914668, -3.140792270919271841504707, 0.657867737773167361031712, 0.657867737773167361031712, -6.3795120420167469610684e-5, 0.125, 0.125, -1.54136571426489477894826e-5 },
        { 5.384324971999355165910116, 1.884324971999355165910116, -3.141003496174764468813151, 0.970367737773167361031712, 0.970367737773167361031712, -1.065271042386527268056335e-4, 0.125, 0.125, -1.863634253086969391917545e-5 },
        { 8.20086931643227419021429, 4.70086931643227330203587, -3.1413308016546189112411, 1.282867737773167472054014, 1.282867737773167472054014, -1.56342113688377445191003e-4, 0.125, 0.125, -2.109759043204105616496565e-5 },
        { 11.79866366086519231523781, 8.298663660865192315237813, 3.141395685048542464627451, 1.595367737773167472054014, 1.595367737773167472054014, -2.114634419565421940464011e-4, 0.125, 0.125, -2.289708252575219104693718e-5 },
        { 16.17770800529811044026134, 12.67770800529811044026134, 3.140794056235697213175223, 1.907867737773167472054014, 1.907867737773167472054014, -2.703502888161010099128421e-4, 0.125, 0.125, -2.412403220733028462112844e-5 },
        { 21.3380023497310285430804, 17.8380023497310285430804, 3.140041909086302013440782, 2.22036773777316725000941, 2.22036773777316725000941, -3.316728281565398926589963e-4, 0.125, 0.125, -2.485816052808144779000334e-5 },
        { 27.27954669416394844446076, 23.77954669416394844446076, 3.13913461821847221699023, 2.53286773777316725000941, 2.53286773777316725000941, -3.942896083531965411764668e-4, 0.125, 0.125, -2.517058772755316031647649e-5 },
        { 34.00234103859686479312745, 30.50234103859686834584113, 3.138070197942572797872358, 2.84536773777316725000941, 2.84536773777316725000941, -4.572270832403854167587386e-4, 0.125, 0.125, -2.512464729102868748253022e-5 },
        { 41.50638538302978473891673, 38.00638538302978473891673, 3.136848906039504548958047, 3.157867737773167694098619, 3.157867737773167694098619, -5.196610880918664324089181e-4, 0.125, 0.125, -2.477662891695996899009069e-5 },
        { 49.7916797274627046402971, 46.2916797274627046402971, 3.135472891596669547899589, 3.470367737773167694098619, 3.470367737773167694098619, -5.809000903326229182751303e-4, 0.125, 0.125, -2.417645627271935728859836e-5 },
    },
    {
        { 1.577936819149715109603445, -1.922063180850284890396555, -3.140631733139326734325949, 0.09206625503690496342072655, 0.09206625503690496342072655, -8.034296548164430645162991e-6, 0.07134927250614958567744533, 0.07134927250614958567744533, -6.226398740026151763051678e-6 },
        { 2.094986269988667580005393, -1.405013730011332419994607, -3.140676838149363612964238, 0.3453677417710423469543457, 0.3453677417710423469543457, -3.018626067866908688360963e-5, 0.125, 0.125, -1.131831680833137162247901e-5 },
        { 3.349030564811628672000632, -0.1509693755837265526087432, -3.140792235228464456194545, 0.6578677417710423469543457, 0.6578677417710423469543457, -6.379511969767954376017715e-5, 0.125, 0.125, -1.541365741698410047946121e-5 },
        { 5.384325098053168865558371, 1.884324978843879314777121, -3.141003439585488237539579, 0.9703677417710423469543457, 0.9703677417710423469543457, -1.065271018395984551499489e-4, 0.125, 0.125, -1.863634343819079583567384e-5 },
        { 8.20086963129470905911611, 4.70086915445755085599111, -3.141330750651772197929322, 1.282867741771042346954346, 1.282867741771042346954346, -1.563421113775869961391705e-4, 0.125, 0.125, -2.109759109245355257937316e-5 },
        { 11.79866321086193284642385, 8.29866321086193284642385, 3.141395756141603455876296, 1.595367741771042346954346, 1.595367741771042346954346, -2.114634398464803124696623e-4, 0.125, 0.125, -2.289708251284079656489077e-5 },
        { 16.17770774410347303998159, 12.67770774410347303998159, 3.140794065597255293721914, 1.907867741771042346954346, 1.907867741771042346954346, -2.703502934114822476902063e-4, 0.125, 0.125, -2.412403299031723190239852e-5 },
        { 21.33800226542408410082552, 17.83800226542408410082552, 3.140041925311907656297826, 2.220367622561752796173096, 2.220367622561752796173096, -3.316728171923701187860101e-4, 0.125, 0.125, -2.485816147825958472804406e-5 },
        { 27.27954584499130788813326, 23.77954584499130788813326, 3.139134681411187712465667, 2.532867622561752796173096, 2.532867622561752796173096, -3.942896005864911112302232e-4, 0.125, 0.125, -2.517058810129146518968807e-5 },
        { 34.002341331907164487941, 30.502341331907164487941, 3.138070285799907095824502, 2.845367622561752796173096, 2.845367622561752796173096, -4.572270950719605570310018e-4, 0.125, 0.125, -2.512464788546805919591719e-5 },
        { 41.50638491147438827524874, 38.00638491147438827524874, 3.136848821182396723134941, 3.157867622561752796173096, 3.157867622561752796173096, -5.196610762005650740683731e-4, 0.125, 0.125, -2.477662827917127438410825e-5 },
        { 49.79167849104161206255648, 46.29167849104161206255648, 3.135472979560959312742593, 3.470367622561752796173096, 3.470367622561752796173096, -5.809000650812390614362808e-4, 0.125, 0.125, -2.417645724606021045151687e-5 },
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
    static const double vmax[3] = SUPPLY_REFERENCE_VELOCITY_LIMIT;
    static const double amax[3] = SUPPLY_REFERENCE_ACCELERATION_LIMIT;
    const double dt = 0.1;
    const float dtf = (float)dt;
    double scale[3] = { 0.0, 0.0, 0.0 };
    supply_reference_t s, saved;
    supply_f32_reference_t sf;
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
    if (supply_reference_init(&s, ref_eta0) != SUPPLY_OK || supply_f32_reference_init(&sf, ef) != SUPPLY_OK) {
        ref_fail("init", 0);
        return;
    }
    for (k = 1; k <= 300; ++k) {
        saved = s;
        if (supply_reference_step(&s, ref_setpoint, dt, x, v, a) != SUPPLY_OK) {
            ref_fail("double step", k);
            return;
        }
        if (supply_f32_reference_step(&sf, rf, dtf, xf, vf, af) != SUPPLY_OK) {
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
        supply_reference_t cd;
        supply_f32_reference_t cf;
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
        if (supply_reference_step(&cd, ref_setpoint, dt, x, v, a) != SUPPLY_OK
            || supply_f32_reference_step(&cf, rf, dtf, xf, vf, af) != SUPPLY_OK) {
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
    if (supply_reference_step(&s, bad, dt, x, v, a) != SUPPLY_ERR_NONFINITE || !all_zero_d(x, 3u) || !all_zero_d(a, 3u)) {
        ref_fail("NaN setpoint: not ERR_NONFINITE with zeroed outputs", 0);
    }
    if (supply_reference_step(&s, ref_setpoint, 0.0, x, v, a) != SUPPLY_ERR_DOMAIN || !all_zero_d(v, 3u)) {
        ref_fail("dt = 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (supply_reference_step(&s, ref_setpoint, 2.0 * SUPPLY_REFERENCE_DT_MAX, x, v, a) != SUPPLY_ERR_DOMAIN) {
        ref_fail("dt above the maximum: not ERR_DOMAIN", 0);
    }
    if (supply_reference_step(&s, NULL, dt, x, v, a) != SUPPLY_ERR_NULL || supply_reference_init(NULL, ref_eta0) != SUPPLY_ERR_NULL) {
        ref_fail("NULL: not ERR_NULL", 0);
    }
    if (supply_f32_reference_step(&sf, rf, -1.0f, xf, vf, af) != SUPPLY_ERR_DOMAIN || !all_zero_f(xf, 3u)) {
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
static const double alloc_tau[8][3] = {
    { -0.0, -0.0, 0.0 },
    { 164901.35013677424, 239999.99999999997, -105956.08633269138 },
    { -301218.1900269088, 560000.0, -112353.14401851114 },
    { 229561.6650258731, 759999.9999999999, 315283.3806985894 },
    { 564922.1998924855, 960000.0, -859004.6253882315 },
    { -3194880.0, -132293.90858278965, -1337560.5673740837 },
    { 2185094.8495753785, 3955266.0346447895, 47758860.16405323 },
    { -17358346.794610016, -32000000.0, 102054126.1684253 },
};
static const double alloc_u[2][8][6] = {
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { 58902.38860843205713425462, 59195.08497951683995819802, 60804.91502048314548988675, 61097.61139156792831383015, 82743.37143947190425174764, 82157.97869730233860386083 },
        { 138836.1207456645945198667, 139146.4885468207026479022, 140853.5114531792973520978, 141163.8792543354054801333, -150298.7272122983028179611, -150919.4628146105190740322 },
        { 193266.0571204964077944008, 192395.1085550306912882058, 187604.8914449692505041333, 186733.9428795035339979383, 113909.8839474708383429528, 115651.7810784022713553428 },
        { 199999.9992549419403076172, 200000.0, 200000.0, 200000.0, 336148.8876360233625746332, 228773.312256462151708547 },
        { -47570.15946656693759942266, -43704.37751433506415890411, -22442.57677705976023605212, -18576.79482482788679553357, -798719.99851226806640625, -798720.0 },
        { 200000.0, 200000.0, -200000.0, -200000.0, -798719.9980454146862030029, 798719.9980454146862030029 },
        { 200000.0, 200000.0, -200000.0, -200000.0, -798719.9980454146862030029, 798719.9980454146862030029 },
    },
    {
        { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 },
        { 58902.38861252589779005525, 59195.08498251899171270718, 60804.91501748100828729282, 61097.61138747410220994475, 82743.36824499309392265193, 82157.97550500690607734807 },
        { 138836.1207808183701657459, 139146.488572600138121547, 140853.511427399861878453, 141163.8792191816298342541, -150298.7259582182320441989, -150919.4615417817679558011 },
        { 193266.0570614640883977901, 192395.1085117403314917127, 187604.8914882596685082873, 186733.9429385359116022099, 113909.8873877762430939227, 115651.7844872237569060773 },
        { 199951.171875, 200000.0, 200000.0, 200000.0, 336057.330078125, 228864.857421875 },
        { -47561.70587969653179190751, -43698.17806177745664739884, -22448.77506322254335260116, -18585.24724530346820809249, -798622.5, -798720.0 },
        { 200000.0, 200000.0, -200000.0, -200000.0, -798591.904296875, 798591.904296875 },
        { 200000.0, 200000.0, -200000.0, -200000.0, -798591.904296875, 798591.904296875 },
    },
};
static const double alloc_achieved[2][8][3] = {
    {
        { 0.0, 0.0, 0.0 },
        { 164901.3501367742428556085, 239999.9999999999708961695, -105956.0863326913822675124 },
        { -301218.1900269088218919933, 560000.0, -112353.1440185111423488706 },
        { 229561.6650258731096982956, 759999.9999999998835846782, 315283.3806985893752425909 },
        { 564922.1998924855142831802, 799999.9992549419403076172, -859004.6253882314777001739 },
        { -1597439.99851226806640625, -132293.9085827896487899125, -1337560.567374083679169416 },
        { -7.222237291452134448959917e-35, -1.805559322863033612239979e-35, 33579519.96872663497924805 },
        { 0.0, 1.354169492147275209179984e-34, 33579519.96872663497924805 },
    },
    {
        { 0.0, 0.0, 0.0 },
        { 164901.34375, 240000.0, -105956.0859375 },
        { -301218.1875, 560000.0, -112353.140625 },
        { 229561.671875, 760000.0, 315283.375 },
        { 564922.1875, 799951.171875, -859004.625 },
        { -1597342.5, -132293.90625, -1337560.625 },
        { 1.203706215242022408159986e-34, 2.106485876673539214279976e-35, 33577470.46875 },
        { 4.814824860968089632639945e-35, 2.317134464340893135707973e-34, 33577470.46875 },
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
    static const double umin[6] = SUPPLY_THRUST_MIN;
    static const double umax[6] = SUPPLY_THRUST_MAX;
    static const float uminf[6] = SUPPLY_F32_THRUST_MIN;
    static const float umaxf[6] = SUPPLY_F32_THRUST_MAX;
    static const double B[18] = SUPPLY_THRUST_CONFIGURATION;
    double scale_u = 0.0, scale_t = 1.0;
    double u[6], ta[3], buf[3], uf_d[6], taf_d[3], bu[3];
    float tf[3], uf[6], taf[3], buff[3];
    size_t i, j, k;
    int rc;
    for (i = 0; i < 6u; ++i) {
        scale_u = fmax(scale_u, fmax(fabs(umin[i]), fabs(umax[i])));
    }
    for (k = 0; k < ALLOC_CASES; ++k) {
        for (i = 0; i < 3u; ++i) {
            scale_t = fmax(scale_t, fabs(alloc_achieved[0][k][i]));
        }
    }
    for (k = 0; k < ALLOC_CASES; ++k) {
        const double *tau = alloc_tau[k];
        rc = supply_allocate(tau, u, ta);
        if (rc != (alloc_saturated[0][k] ? SUPPLY_SATURATED : SUPPLY_OK)) {
            alloc_fail("double return code", k);
        }
        if (!alloc_near(u, alloc_u[0][k], 6u, ALLOC_RTOL_DOUBLE * scale_u) || !alloc_near(ta, alloc_achieved[0][k], 3u, ALLOC_RTOL_DOUBLE * scale_t)) {
            alloc_fail("double result against the 40-digit reference", k);
        }
        for (i = 0; i < 3u; ++i) {
            bu[i] = 0.0;
            for (j = 0; j < 6u; ++j) {
                bu[i] += B[i * 6u + j] * u[j];
            }
        }
        if (!alloc_near(ta, bu, 3u, 1e-12 * scale_t)) {
            alloc_fail("double tau_achieved is not B u", k);
        }
        if (!alloc_saturated[0][k] && !alloc_near(ta, tau, 3u, ALLOC_RTOL_DOUBLE * scale_t)) {
            alloc_fail("double OK but tau not met", k);
        }
        for (j = 0; j < 6u; ++j) {
            if (!(u[j] >= umin[j] && u[j] <= umax[j])) {
                alloc_fail("double thrust outside its limits", k);
            }
        }
        for (i = 0; i < 3u; ++i) {
            buf[i] = tau[i];
            tf[i] = (float)tau[i];
            buff[i] = tf[i];
        }
        if (supply_allocate(buf, u, buf) != rc || memcmp(buf, ta, sizeof ta) != 0) {
            alloc_fail("double tau_achieved aliasing tau", k);
        }
        rc = supply_f32_allocate(tf, uf, taf);
        if (rc != (alloc_saturated[1][k] ? SUPPLY_SATURATED : SUPPLY_OK)) {
            alloc_fail("float return code", k);
        }
        for (j = 0; j < 6u; ++j) {
            uf_d[j] = (double)uf[j];
            if (!(uf[j] >= uminf[j] && uf[j] <= umaxf[j])) {
                alloc_fail("float thrust outside its limits", k);
            }
        }
        for (i = 0; i < 3u; ++i) {
            taf_d[i] = (double)taf[i];
        }
        if (!alloc_near(uf_d, alloc_u[1][k], 6u, ALLOC_RTOL_FLOAT * scale_u) || !alloc_near(taf_d, alloc_achieved[1][k], 3u, ALLOC_RTOL_FLOAT * scale_t)) {
            alloc_fail("float result against the 40-digit reference", k);
        }
        for (i = 0; i < 3u; ++i) {
            bu[i] = (double)tf[i];
        }
        if (!alloc_saturated[1][k] && !alloc_near(taf_d, bu, 3u, ALLOC_RTOL_FLOAT * scale_t)) {
            alloc_fail("float OK but tau not met", k);
        }
        if (supply_f32_allocate(buff, uf, buff) != rc || memcmp(buff, taf, sizeof taf) != 0) {
            alloc_fail("float tau_achieved aliasing tau", k);
        }
    }
    /* error codes: outputs zeroed */
    for (i = 0; i < 3u; ++i) {
        buf[i] = alloc_tau[7][i];
        buff[i] = (float)buf[i];
    }
    for (j = 0; j < 3u; ++j) {
        for (i = 0; i < 6u; ++i) {
            u[i] = 1.0;
            uf[i] = 1.0f;
        }
        for (i = 0; i < 3u; ++i) {
            ta[i] = 1.0;
            taf[i] = 1.0f;
        }
        if (j == 0u) {
            rc = supply_allocate(NULL, u, ta);
            if (rc != SUPPLY_ERR_NULL || !all_zero_d(u, 6u) || !all_zero_d(ta, 3u)
                || supply_f32_allocate(NULL, uf, taf) != SUPPLY_ERR_NULL || !all_zero_f(uf, 6u) || !all_zero_f(taf, 3u)) {
                alloc_fail("NULL tau: not ERR_NULL with zeroed outputs", 0);
            }
        } else if (j == 1u) {
            if (supply_allocate(buf, NULL, ta) != SUPPLY_ERR_NULL || !all_zero_d(ta, 3u)
                || supply_f32_allocate(buff, NULL, taf) != SUPPLY_ERR_NULL || !all_zero_f(taf, 3u)) {
                alloc_fail("NULL u: not ERR_NULL with zeroed tau_achieved", 0);
            }
        } else {
            if (supply_allocate(buf, u, NULL) != SUPPLY_ERR_NULL || !all_zero_d(u, 6u)
                || supply_f32_allocate(buff, uf, NULL) != SUPPLY_ERR_NULL || !all_zero_f(uf, 6u)) {
                alloc_fail("NULL tau_achieved: not ERR_NULL with zeroed u", 0);
            }
        }
    }
    for (j = 0; j < 3u; ++j) {
        const double bad = j == 0u ? (double)NAN : (j == 1u ? (double)INFINITY : -(double)INFINITY);
        buf[2] = bad;
        buff[2] = (float)bad;
        if (supply_allocate(buf, u, ta) != SUPPLY_ERR_NONFINITE || !all_zero_d(u, 6u) || !all_zero_d(ta, 3u)
            || supply_f32_allocate(buff, uf, taf) != SUPPLY_ERR_NONFINITE || !all_zero_f(uf, 6u) || !all_zero_f(taf, 3u)) {
            alloc_fail("NaN or infinite tau: not ERR_NONFINITE with zeroed outputs", j);
        }
    }
    /* huge finite tau: ERR_RANGE with zeroed outputs, or a saturated allocation within the limits */
    for (i = 0; i < 3u; ++i) {
        buf[i] = (i % 2u) ? -1.0e308 : 1.0e308;
        buff[i] = (i % 2u) ? -3.0e38f : 3.0e38f;
    }
    rc = supply_allocate(buf, u, ta);
    if (!(rc == SUPPLY_ERR_RANGE ? all_zero_d(u, 6u) && all_zero_d(ta, 3u) : rc == SUPPLY_SATURATED && all_finite_d(u, 6u))) {
        alloc_fail("huge double tau: neither ERR_RANGE with zeros nor SATURATED", 0);
    }
    rc = supply_f32_allocate(buff, uf, taf);
    if (!(rc == SUPPLY_ERR_RANGE ? all_zero_f(uf, 6u) && all_zero_f(taf, 3u) : rc == SUPPLY_SATURATED && all_finite_f(uf, 6u))) {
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
            ok_d = f->fd(pd, out_d) == SUPPLY_ERR_NULL;
            ok_f = f->ff(pf, out_f) == SUPPLY_ERR_NULL;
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
    printf("%s: allocate, %lu forces against the 40-digit two-stage allocation\n", SUPPLY_VESSEL, (unsigned long)ALLOC_CASES);
    /* the reference filter: two functions (init, step), one case per checked step; allocate: one, a case per force */
    printf("%s: reference filter, %d steps against the 40-digit run\n", SUPPLY_VESSEL, 300);
    printf("%s: %lu functions, %lu cases, double and float: %d failure(s)\n", SUPPLY_VESSEL, (unsigned long)(n + 3u),
        (unsigned long)(cases + 300u + ALLOC_CASES), failures);
    return failures == 0 ? 0 : 1;
}
