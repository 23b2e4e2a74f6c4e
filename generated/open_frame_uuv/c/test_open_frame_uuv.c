/*
 * test_open_frame_uuv.c: checks the double and the float libraries of open_frame_uuv, lean (open_frame_uuv.h)
 * and analysis (open_frame_uuv_analysis.h), against the test vectors, and every error path; and the reference
 * filter against its 40-digit run.
 * GENERATED FILE, DO NOT EDIT.
 * Build: see CMakeLists.txt, or cc -std=c99 test_open_frame_uuv.c open_frame_uuv.c open_frame_uuv_f32.c
 *        open_frame_uuv_analysis.c open_frame_uuv_analysis_f32.c -lm
 * Exit status 0 when every check passes.
 *
 * Criterion (codegen/verify.py, docs/codegen.md): |got - ref| <= rtol * max(|ref|, floor * scale),
 * scale = largest |ref| of the function over all its cases (the function's output scale).
 */
#include "open_frame_uuv.h"
#include "open_frame_uuv_f32.h"
#include "open_frame_uuv_analysis.h"
#include "open_frame_uuv_analysis_f32.h"
#include "test_open_frame_uuv_vectors.h"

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
    return open_frame_uuv_J(in[0], out);
}

static int call_float_J(const float *const *in, float *out)
{
    return open_frame_uuv_f32_J(in[0], out);
}

static int call_double_J_inv(const double *const *in, double *out)
{
    return open_frame_uuv_J_inv(in[0], out);
}

static int call_float_J_inv(const float *const *in, float *out)
{
    return open_frame_uuv_f32_J_inv(in[0], out);
}

static int call_double_mass_matrix(const double *const *in, double *out)
{
    (void)in;
    return open_frame_uuv_mass_matrix(out);
}

static int call_float_mass_matrix(const float *const *in, float *out)
{
    (void)in;
    return open_frame_uuv_f32_mass_matrix(out);
}

static int call_double_coriolis(const double *const *in, double *out)
{
    return open_frame_uuv_coriolis(in[0], out);
}

static int call_float_coriolis(const float *const *in, float *out)
{
    return open_frame_uuv_f32_coriolis(in[0], out);
}

static int call_double_damping(const double *const *in, double *out)
{
    return open_frame_uuv_damping(in[0], out);
}

static int call_float_damping(const float *const *in, float *out)
{
    return open_frame_uuv_f32_damping(in[0], out);
}

static int call_double_restoring(const double *const *in, double *out)
{
    return open_frame_uuv_restoring(in[0], out);
}

static int call_float_restoring(const float *const *in, float *out)
{
    return open_frame_uuv_f32_restoring(in[0], out);
}

static int call_double_potential(const double *const *in, double *out)
{
    return open_frame_uuv_potential(in[0], out);
}

static int call_float_potential(const float *const *in, float *out)
{
    return open_frame_uuv_f32_potential(in[0], out);
}

static int call_double_M_eta(const double *const *in, double *out)
{
    return open_frame_uuv_M_eta(in[0], out);
}

static int call_float_M_eta(const float *const *in, float *out)
{
    return open_frame_uuv_f32_M_eta(in[0], out);
}

static int call_double_M_eta_dot(const double *const *in, double *out)
{
    return open_frame_uuv_M_eta_dot(in[0], in[1], out);
}

static int call_float_M_eta_dot(const float *const *in, float *out)
{
    return open_frame_uuv_f32_M_eta_dot(in[0], in[1], out);
}

static int call_double_C_eta(const double *const *in, double *out)
{
    return open_frame_uuv_C_eta(in[0], in[1], out);
}

static int call_float_C_eta(const float *const *in, float *out)
{
    return open_frame_uuv_f32_C_eta(in[0], in[1], out);
}

static int call_double_D_eta(const double *const *in, double *out)
{
    return open_frame_uuv_D_eta(in[0], in[1], out);
}

static int call_float_D_eta(const float *const *in, float *out)
{
    return open_frame_uuv_f32_D_eta(in[0], in[1], out);
}

static int call_double_g_eta(const double *const *in, double *out)
{
    return open_frame_uuv_g_eta(in[0], out);
}

static int call_float_g_eta(const float *const *in, float *out)
{
    return open_frame_uuv_f32_g_eta(in[0], out);
}

static int call_double_S_L_christoffel(const double *const *in, double *out)
{
    return open_frame_uuv_S_L_christoffel(in[0], in[1], out);
}

static int call_float_S_L_christoffel(const float *const *in, float *out)
{
    return open_frame_uuv_f32_S_L_christoffel(in[0], in[1], out);
}

static int call_double_S_L_alt(const double *const *in, double *out)
{
    return open_frame_uuv_S_L_alt(in[0], in[1], out);
}

static int call_float_S_L_alt(const float *const *in, float *out)
{
    return open_frame_uuv_f32_S_L_alt(in[0], in[1], out);
}

static int call_double_L(const double *const *in, double *out)
{
    return open_frame_uuv_L(in[0], in[1], out);
}

static int call_float_L(const float *const *in, float *out)
{
    return open_frame_uuv_f32_L(in[0], in[1], out);
}

static int call_double_E(const double *const *in, double *out)
{
    return open_frame_uuv_E(in[0], in[1], out);
}

static int call_float_E(const float *const *in, float *out)
{
    return open_frame_uuv_f32_E(in[0], in[1], out);
}

static int call_double_S_H(const double *const *in, double *out)
{
    return open_frame_uuv_S_H(in[0], in[1], out);
}

static int call_float_S_H(const float *const *in, float *out)
{
    return open_frame_uuv_f32_S_H(in[0], in[1], out);
}

static int call_double_D_H(const double *const *in, double *out)
{
    return open_frame_uuv_D_H(in[0], in[1], out);
}

static int call_float_D_H(const float *const *in, float *out)
{
    return open_frame_uuv_f32_D_H(in[0], in[1], out);
}

static int call_double_H_body(const double *const *in, double *out)
{
    return open_frame_uuv_H_body(in[0], in[1], out);
}

static int call_float_H_body(const float *const *in, float *out)
{
    return open_frame_uuv_f32_H_body(in[0], in[1], out);
}

static int call_double_H_inertial(const double *const *in, double *out)
{
    return open_frame_uuv_H_inertial(in[0], in[1], out);
}

static int call_float_H_inertial(const float *const *in, float *out)
{
    return open_frame_uuv_f32_H_inertial(in[0], in[1], out);
}

static int call_double_f_body(const double *const *in, double *out)
{
    return open_frame_uuv_f_body(in[0], in[1], in[2], out);
}

static int call_float_f_body(const float *const *in, float *out)
{
    return open_frame_uuv_f32_f_body(in[0], in[1], in[2], out);
}

static int call_double_f_inertial(const double *const *in, double *out)
{
    return open_frame_uuv_f_inertial(in[0], in[1], in[2], out);
}

static int call_float_f_inertial(const float *const *in, float *out)
{
    return open_frame_uuv_f32_f_inertial(in[0], in[1], in[2], out);
}

static int call_double_tau_body(const double *const *in, double *out)
{
    open_frame_uuv_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return open_frame_uuv_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return open_frame_uuv_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_body(const float *const *in, float *out)
{
    open_frame_uuv_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return open_frame_uuv_f32_tau_body(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return open_frame_uuv_f32_tau_body(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_inertial(const double *const *in, double *out)
{
    open_frame_uuv_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return open_frame_uuv_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return open_frame_uuv_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_float_tau_inertial(const float *const *in, float *out)
{
    open_frame_uuv_f32_gains_t g;
    size_t i;
    if (in[5] == NULL || in[6] == NULL || in[7] == NULL) {
        return open_frame_uuv_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], NULL, out);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[5][i];
        g.Pi[i] = in[6][i];
        g.Kd[i] = in[7][i];
    }
    return open_frame_uuv_f32_tau_inertial(in[0], in[1], in[2], in[3], in[4], &g, out);
}

static int call_double_tau_body_integral(const double *const *in, double *out)
{
    open_frame_uuv_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return open_frame_uuv_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return open_frame_uuv_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_body_integral(const float *const *in, float *out)
{
    open_frame_uuv_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return open_frame_uuv_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return open_frame_uuv_f32_tau_body_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_double_tau_inertial_integral(const double *const *in, double *out)
{
    open_frame_uuv_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return open_frame_uuv_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return open_frame_uuv_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
}

static int call_float_tau_inertial_integral(const float *const *in, float *out)
{
    open_frame_uuv_f32_integral_gains_t g;
    size_t i;
    if (in[6] == NULL || in[7] == NULL || in[8] == NULL || in[9] == NULL) {
        return open_frame_uuv_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], NULL, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
    }
    for (i = 0; i < N_GAIN; ++i) {
        g.Lambda[i] = in[6][i];
        g.Pi[i] = in[7][i];
        g.Kd[i] = in[8][i];
        g.Ki[i] = in[9][i];
    }
    return open_frame_uuv_f32_tau_inertial_integral(in[0], in[1], in[2], in[3], in[4], in[5], &g, out == NULL || null_output == 0 ? NULL : out + 0, out == NULL || null_output == 1 ? NULL : out + 3);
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
    if (!(rc == OPEN_FRAME_UUV_ERR_RANGE ? all_zero_d(out_d, f->out_size) : !strict && rc == OPEN_FRAME_UUV_OK && all_finite_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    rc = f->ff(pf, out_f);
    if (!(rc == OPEN_FRAME_UUV_ERR_RANGE ? all_zero_f(out_f, f->out_size) : !strict && rc == OPEN_FRAME_UUV_OK && all_finite_f(out_f, f->out_size))) {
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
    if (f->fd(pd, out_d) != rc || (rc != OPEN_FRAME_UUV_OK && !all_zero_d(out_d, f->out_size))) {
        fail(f, what, 0);
    }
    if (f->ff(pf, out_f) != rc || (rc != OPEN_FRAME_UUV_OK && !all_zero_f(out_f, f->out_size))) {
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
        if (f->fd(pd, out_d) != OPEN_FRAME_UUV_OK || !within(out_d, f->out + k * f->out_size, f->out_size, RTOL_DOUBLE, FLOOR_DOUBLE, scale)) {
            fail(f, "double result", k);
        }
        if (f->ff(pf, out_f) != OPEN_FRAME_UUV_OK) {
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
    if (f->fd(pd, NULL) != OPEN_FRAME_UUV_ERR_NULL || f->ff(pf, NULL) != OPEN_FRAME_UUV_ERR_NULL) {
        fail(f, "NULL output", 0);
    }
    {
        size_t off = 0;
        for (j = 0; j < f->n_in; ++j) {
            size_t e;
            expect(f, in_d, (long)j, OPEN_FRAME_UUV_ERR_NULL, "NULL input");
            /* every element, since the fast path tests most inputs only through the outputs */
            for (e = off; e < off + f->in_size[j]; ++e) {
                double saved = in_d[e];
                in_d[e] = (double)NAN;
                expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_NONFINITE, "NaN input");
                in_d[e] = (double)INFINITY;
                expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_NONFINITE, "+inf input");
                in_d[e] = -(double)INFINITY;
                expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_NONFINITE, "-inf input");
                in_d[e] = saved;
            }
            off += f->in_size[j];
        }
    }
    if (f->theta >= 0) {
        size_t t = (size_t)f->theta;
        in_d[t] = 1.5707963267948966;
        expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_SINGULAR, "theta = pi/2");
        in_d[t] = -1.5707963267948966;
        expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_SINGULAR, "theta = -pi/2");
        {
            /* a non-finite input outranks the singular pitch (the singular branch scans the inputs) */
            size_t last = total - 1u == t ? 0u : total - 1u;
            double saved = in_d[last];
            in_d[last] = (double)NAN;
            expect(f, in_d, -1, OPEN_FRAME_UUV_ERR_NONFINITE, "NaN input at a singular pitch");
            in_d[last] = saved;
        }
        in_d[t] = acos(10.0 * (double)OPEN_FRAME_UUV_F32_SINGULAR_COS_THRESHOLD);
        expect(f, in_d, -1, OPEN_FRAME_UUV_OK, "|cos theta| just above the thresholds");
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
static const double ref_setpoint[3] = { 168.5, 123.0, 2.9680273819801535 };
static const double ref_checkpoints[12][9] = {
    { 5.544620706109499875839052, 3.600809770666667405275125, -3.141007202899430966496001, 3.479316647068181751223607, 4.730207146666666979253435, -4.301254386118295149047988e-4, 1.5, 2.0, -3.007481527456588541106628e-4 },
    { 17.27143735317768231952634, 16.08049715200000146299902, 3.140020042624020114671202, 5.0, 5.0, -0.001337081944546402035688738, 0.0, -5.610667679425537100378214e-47, -4.000284849082240006491194e-4 },
    { 29.77143735317768301341573, 28.58049715200000215688841, 3.135419041787232908906676, 5.0, 5.0, -0.002338299827652903767198885, 0.0, 1.672109269924621909969513e-54, -3.879366225160403476546079e-4 },
    { 42.27143735317768370730512, 41.0804971520000028507778, 3.128421521798761855352022, 5.0, 5.0, -0.003231561433894368580271724, 0.0, -4.983273952974742382673958e-62, -3.209161717899630541813664e-4 },
    { 54.77143735317768440119451, 53.58049715200000354466719, 3.119428751730080139066942, 5.0, 5.0, -0.00392593462261191553575524, 0.0, 1.485131368927580828271496e-69, -2.331029608069373614773472e-4 },
    { 67.2714373531776850950839, 66.08049715200000423855658, 3.108979478477579307429561, 5.0, 5.0, -0.004396326209636976678226624, 0.0, -4.426036384485902870510505e-77, -1.440886699641862552033908e-4 },
    { 79.77143735317768578897329, 78.58049715200000493244598, 3.097624752792941829183823, 5.0, 5.0, -0.004654130997497494242170849, 0.0, 1.319061632301182410273106e-84, -6.418396089837029716112741e-5 },
    { 92.27143735317768648286268, 91.06641148120130879092902, 3.085861661377020122081712, 5.0, 4.95058007556893269767012, -0.004728736195452943721046502, 0.0, -0.1240210680601618892664807, 2.054156266972090283031189e-6 },
    { 104.7714373531776871767521, 102.5927995004169616432319, 3.074103639345792946664367, 5.0, 4.111446866920016755347094, -0.004656255250394311092218348, 0.0, -0.4962809651290542517833855, 5.349146514277008292060952e-5 },
    { 117.2714373531776878706415, 111.2202844821144582396611, 3.062672598955065555579347, 5.0, 2.783087216483980946671809, -0.004473000946586338391866618, 0.0, -0.5187042430396121773818286, 9.090370078256522167486328e-5 },
    { 129.6780822068409884482596, 116.6882091091619877450943, 3.051803282324425243542779, 4.84714476984097012387217, 1.651409100562588147203822, -0.004212002922610365073367298, -0.1739849328593163157106053, -0.3769286792194433397573585, 1.160174695696825804412383e-4 },
    { 141.0093876975808056649455, 119.7995647326983225250259, 3.041653748867373894486163, 4.136131388060869318776584, 0.898862783043883912244011, -0.003901428445031432924993993, -0.368568190475778177204877, -0.2307343403083491916648978, 1.309215668851521851898905e-4 },
};
#define REF_CALLS 14u
static const int ref_call_step[14] = { 25, 26, 35, 50, 75, 100, 125, 150, 175, 200, 225, 250, 275, 300 };
/* [precision: double, float][call][eta_d, eta_d_dot, eta_d_ddot] */
static const double ref_call_state[2][14][9] = {
    {
        { 5.204189041402682, 3.137789056000001, -3.1409656817329052, 3.3293166470681816, 4.530207146666667, -0.00040042152618188927, 1.5, 2.0, -0.0002933300958531461 },
        { 5.5446207061095, 3.6008097706666673, -3.141007202899431, 3.4793166470681816, 4.730207146666667, -0.00043012543861182953, 1.5, 2.0, -0.00030074815274565883 },
        { 9.283505688470864, 8.080497152000001, -3.141524099003791, 4.829316647068182, 5.0, -0.0007265262169775342, 1.5, -3.67700717038832e-42, -0.00035411345780319366 },
        { 16.77143735317768, 15.580497152000001, 3.140151752944334, 5.0, 5.0, -0.0012971471445666863, 0.0, 1.1221335358851074e-46, -0.0003986675146860887 },
        { 29.27143735317768, 28.080497152000003, 3.135650929038796, 5.0, 5.0, -0.0022994147227137864, 0.0, -3.344218539849244e-54, -0.00038976547626630665 },
        { 41.77143735317768, 40.580497152, 3.128743067942326, 5.0, 5.0, -0.0031993072477308013, 0.0, 9.966547905949485e-62, -0.0003241675514813796 },
        { 54.27143735317768, 53.08049715200001, 3.1198201736274718, 5.0, 5.0, -0.0039024428245655945, 0.0, -2.9702627378551617e-69, -0.00023673300011948692 },
        { 66.77143735317769, 65.580497152, 3.1094183849356107, 5.0, 5.0, -0.0043817457551627815, 0.0, 8.852072768971806e-77, -0.0001475204195197205 },
        { 79.27143735317769, 78.080497152, 3.0980898400554158, 5.0, 5.0, -0.004647565077270995, 0.0, -2.638123264602365e-84, -6.71344436316052e-05 },
        { 91.77143735317769, 90.57076319888182, 3.0863345413255434, 5.0, 4.962087265043828, -0.004728823356984362, 0.0, -0.10612272143774376, -3.109256385999863e-07 },
        { 104.27143735317769, 102.17918648814522, 3.074569529363231, 5.0, 4.160682586055688, -0.004661515449091337, 0.0, -0.488433417584377, 5.1712508797735886e-05 },
        { 116.77143735317769, 110.93937590324182, 3.063120351489742, 5.0, 2.835147721059145, -0.0044820289620815116, 0.0, -0.5225058484636654, 8.965660912090675e-05 },
        { 129.19251527710313, 116.5211729425331, 3.0522250613803177, 4.864019105811092, 1.6894203637807057, -0.004223564958080368, -0.16350178654311912, -0.38329658514290643, 0.00011522323983036899 },
        { 140.59393931311246, 119.7085162818647, 3.04204454560814, 4.172760348404628, 0.9221912419054918, -0.003914499254586216, -0.3640110163993951, -0.23583483692380852, 0.00013049462421050743 },
    },
    {
        { 5.204188823699951, 3.137789011001587, -3.140965700149536, 3.3293166160583496, 4.53020715713501, -0.0004004215297754854, 1.5, 2.0, -0.00029333008569665253 },
        { 5.544620513916016, 3.6008098125457764, -3.1410071849823, 3.4793167114257812, 4.7302069664001465, -0.0004301254521124065, 1.5, 2.0, -0.0003007481573149562 },
        { 9.2835054397583, 8.080496788024902, -3.141524076461792, 4.82931661605835, 5.0, -0.0007265261956490576, 1.5, -3.67700717038832e-42, -0.00035411346470937133 },
        { 16.77143669128418, 15.580496788024902, 3.1401517391204834, 5.0, 5.0, -0.001297147129662335, 0.0, 1.1221335358851074e-46, -0.0003986675292253494 },
        { 29.27143669128418, 28.08049774169922, 3.135650873184204, 5.0, 5.0, -0.0022994147147983313, 0.0, -3.344218539849244e-54, -0.0003897654823958874 },
        { 41.77143859863281, 40.58049774169922, 3.1287431716918945, 5.0, 5.0, -0.0031993072479963303, 0.0, 9.966547905949485e-62, -0.0003241675440222025 },
        { 54.27143859863281, 53.08049774169922, 3.1198201179504395, 5.0, 5.0, -0.003902442753314972, 0.0, -2.9702627378551617e-69, -0.0002367330016568303 },
        { 66.77143859863281, 65.58049774169922, 3.1094183921813965, 5.0, 5.0, -0.004381745588034391, 0.0, 8.852072768971806e-77, -0.0001475204189773649 },
        { 79.27143859863281, 78.08049774169922, 3.0980899333953857, 5.0, 5.0, -0.004647565074265003, 0.0, -2.638123264602365e-84, -6.713444599881768e-05 },
        { 91.77143859863281, 90.57076263427734, 3.086334466934204, 5.0, 4.962087154388428, -0.004728823434561491, 0.0, -0.10612272471189499, -3.109256283551076e-07 },
        { 104.27143859863281, 102.17918395996094, 3.0745694637298584, 5.0, 4.160682678222656, -0.0046615153551101685, 0.0, -0.4884334206581116, 5.171250813873485e-05 },
        { 116.77143859863281, 110.93937683105469, 3.0631203651428223, 5.0, 2.8351476192474365, -0.004482029005885124, 0.0, -0.5225058197975159, 8.965661254478619e-05 },
        { 129.19252014160156, 116.52117156982422, 3.052225112915039, 4.86401891708374, 1.6894203424453735, -0.0042235651053488255, -0.1635017842054367, -0.38329657912254333, 0.00011522323620738462 },
        { 140.59393310546875, 119.7085189819336, 3.0420446395874023, 4.172760486602783, 0.9221912622451782, -0.003914499189704657, -0.3640110194683075, -0.23583483695983887, 0.00013049461995251477 },
    },
};
static const double ref_call_result[2][14][9] = {
    {
        { 5.54462070610949986515135, 3.600809770666667537110146, -3.141007202899430854685734, 3.479316647068181653223995, 4.730207146666667139545126, -4.301254386118295218118358e-4, 1.5, 2.0, -3.007481527456588267183556e-4 },
        { 5.900052370816318039355534, 4.083327032888889600258593, -3.141051731021141603073279, 3.629316647068181564406153, 4.915103573333333655814847, -4.605553664529851638052031e-4, 1.5, 1.697928533333326789449084, -3.078504040774537386942975e-4 },
        { 9.773032075726546045547056, 8.580497152000001320759637, 3.141586777386141478716119, 4.952158323534090824530329, 5.0, -7.62165582769580311528962e-4, 0.9568335293181834562784832, 1.838503585194159997051933e-42, -3.586738580377294314880797e-4 },
        { 17.27143735317768150072659, 16.08049715200000132075964, 3.140020042624020104538054, 5.0, 5.0, -0.00133708194454640196306466, 0.0, -5.610667679425537100378214e-47, -4.000284849082240057237466e-4 },
        { 29.77143735317768150072659, 28.58049715200000309711648, 3.135419041787233037736479, 5.0, 5.0, -0.002338299827652903796580509, 0.0, 1.672109269924621909969513e-54, -3.879366225160403563272317e-4 },
        { 42.27143735317768150072659, 41.0804971519999995444028, 3.128421521798761704654161, 5.0, 5.0, -0.003231561433894368477350677, 0.0, -4.983273952974742382673958e-62, -3.209161717899630588393307e-4 },
        { 54.77143735317768150072659, 53.58049715200000664983015, 3.119428751730080135035522, 5.0, 5.0, -0.003925934622611915728964653, 0.0, 1.485131368927580828271496e-69, -2.33102960806937363158678e-4 },
        { 67.27143735317768860615395, 66.08049715200000664983015, 3.108979478477579450975798, 5.0, 5.0, -0.004396326209636976862663861, 0.0, -4.426036384485902870510505e-77, -1.4408866996418626697817e-4 },
        { 79.77143735317768860615395, 78.58049715200000664983015, 3.097624752792941731254347, 5.0, 5.0, -0.004654130997497494136063103, 0.0, 1.319061632301182410273106e-84, -6.418396089837029121557344e-5 },
        { 92.27143735317768860615395, 91.06641148120131079086935, 3.085861661377019959127585, 5.0, 4.950580075568932848672425, -0.004728736195452943657889539, 0.0, -0.124021068060161904771524, 2.054156266972106412838067e-6 },
        { 104.7714373531776886061539, 102.592799500416959008201, 3.07410363934579300977529, 5.0, 4.111446866920016405699779, -0.004656255250394311492361246, 0.0, -0.496280965129054211187967, 5.349146514277007585659402e-5 },
        { 117.2714373531776886061539, 111.2202844821144607860047, 3.062672598955065377754927, 5.0, 2.783087216483981035428325, -0.004473000946586337959715025, 0.0, -0.5187042430396122138895827, 9.090370078256524386254203e-5 },
        { 129.6780822068409930927503, 116.6882091091619938011088, 3.051803282324425030551618, 4.847144769840970429734162, 1.651409100562588210871904, -0.004212002922610365029408498, -0.1739849328593163289707326, -0.3769286792194433643469964, 1.160174695696826010462042e-4 },
        { 141.009387697580796060599, 119.7995647326983260798872, 3.041653748867373748923961, 4.136131388060869398153734, 0.8988627830438839551893616, -0.00390142844503143294563059, -0.3685681904757781291821045, -0.2307343403083492096213411, 1.309215668851521879727004e-4 },
    },
    {
        { 5.544620490490371908509637, 3.600809733763645825721511, -3.141007221317043618857008, 3.479316618293523788452148, 4.730207160115242004394531, -4.301254426088219484035789e-4, 1.5, 2.0, -3.007481621176227763047899e-4 },
        { 5.900052190466697085713399, 4.08332706701036166063723, -3.14105171310610707684712, 3.629316713660955429077148, 4.915103483945131301879883, -4.605553819979069374506303e-4, 1.5, 1.697930295796240928825126, -3.078504313262270444547227e-4 },
        { 9.773031831780220837306109, 8.580496795475482940673828, 3.141586974774624903743011, 4.952158308587968349456787, 5.0, -7.621655638170795003347043e-4, 0.9568338139826981129840298, 1.838503585194159997051933e-42, -3.586738880297069037543884e-4 },
        { 17.27143669873476028442383, 16.08049679547548294067383, 3.140020028799592309375699, 5.0, 5.0, -0.001337081931770603291588736, 0.0, -5.610667679425537100378214e-47, -4.000285010385197341404378e-4 },
        { 29.77143669873476028442383, 28.58049774914979934692383, 3.135418985929921712432437, 5.0, 5.0, -0.002338299820803139996607313, 0.0, 1.672109269924621909969513e-54, -3.879366261116228639796812e-4 },
        { 42.27143860608339309692383, 41.08049774914979934692383, 3.128421625543502613158605, 5.0, 5.0, -0.003231561434579920941897493, 0.0, -4.983273952974742382673958e-62, -3.20916178037114595647128e-4 },
        { 54.77143860608339309692383, 53.58049774914979934692383, 3.119428696054318939167317, 5.0, 5.0, -0.003925934551747033076997327, 0.0, 1.485131368927580828271496e-69, -2.331029599832913534966227e-4 },
        { 67.27143860608339309692383, 66.08049774914979934692383, 3.108979485733522571436004, 5.0, 5.0, -0.004396326042883356901534986, 0.0, -4.426036384485902870510505e-77, -1.440886736566309740760874e-4 },
        { 79.77143860608339309692383, 78.58049774914979934692383, 3.097624846126244812171311, 5.0, 5.0, -0.004654130995437726230637996, 0.0, 1.319061632301182410273106e-84, -6.41839754988458771213077e-5 },
        { 92.27143860608339309692383, 91.06641091291134093274623, 3.085861586970884447614251, 5.0, 4.950579964985678794782079, -0.004728736272791173396297786, 0.0, -0.1240210599136741703769848, 2.05416100873120172674332e-6 },
        { 104.7714386060833930969238, 102.5927969875822107913077, 3.074103573714882538120441, 5.0, 4.111446958690273935946765, -0.004656255156231874911726929, 0.0, -0.4962809553161470625075489, 5.349146785947465419622155e-5 },
        { 117.2714386060833930969238, 111.2202854040296702958607, 3.062672612597110171674385, 5.0, 2.783087116557867866889036, -0.004473000990125626020678831, 0.0, -0.5187042184786186448236803, 9.09036999546192104914311e-5 },
        { 129.6780870596921080883749, 116.6882077368258225307777, 3.051803333838112537722938, 4.847144580815653068433665, 1.651409079728087347179496, -0.004212003070444372039415076, -0.1739849361273625918217152, -0.3769286638949415347385867, 1.160174584359288243428882e-4 },
        { 141.0093815099292682552361, 119.7995674361100677250064, 3.041653842847268561406798, 4.136131526134699459113783, 0.8988628021257352367486187, -0.003901428380999254941189714, -0.3685681789770866618126338, -0.2307343584765980616829694, 1.309215502601139365852006e-4 },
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
    static const double vmax[3] = OPEN_FRAME_UUV_REFERENCE_VELOCITY_LIMIT;
    static const double amax[3] = OPEN_FRAME_UUV_REFERENCE_ACCELERATION_LIMIT;
    const double dt = 0.1;
    const float dtf = (float)dt;
    double scale[3] = { 0.0, 0.0, 0.0 };
    open_frame_uuv_reference_t s, saved;
    open_frame_uuv_f32_reference_t sf;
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
    if (open_frame_uuv_reference_init(&s, ref_eta0) != OPEN_FRAME_UUV_OK || open_frame_uuv_f32_reference_init(&sf, ef) != OPEN_FRAME_UUV_OK) {
        ref_fail("init", 0);
        return;
    }
    for (k = 1; k <= 300; ++k) {
        saved = s;
        if (open_frame_uuv_reference_step(&s, ref_setpoint, dt, x, v, a) != OPEN_FRAME_UUV_OK) {
            ref_fail("double step", k);
            return;
        }
        if (open_frame_uuv_f32_reference_step(&sf, rf, dtf, xf, vf, af) != OPEN_FRAME_UUV_OK) {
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
        open_frame_uuv_reference_t cd;
        open_frame_uuv_f32_reference_t cf;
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
        if (open_frame_uuv_reference_step(&cd, ref_setpoint, dt, x, v, a) != OPEN_FRAME_UUV_OK
            || open_frame_uuv_f32_reference_step(&cf, rf, dtf, xf, vf, af) != OPEN_FRAME_UUV_OK) {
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
    if (open_frame_uuv_reference_step(&s, bad, dt, x, v, a) != OPEN_FRAME_UUV_ERR_NONFINITE || !all_zero_d(x, 3u) || !all_zero_d(a, 3u)) {
        ref_fail("NaN setpoint: not ERR_NONFINITE with zeroed outputs", 0);
    }
    if (open_frame_uuv_reference_step(&s, ref_setpoint, 0.0, x, v, a) != OPEN_FRAME_UUV_ERR_DOMAIN || !all_zero_d(v, 3u)) {
        ref_fail("dt = 0: not ERR_DOMAIN with zeroed outputs", 0);
    }
    if (open_frame_uuv_reference_step(&s, ref_setpoint, 2.0 * OPEN_FRAME_UUV_REFERENCE_DT_MAX, x, v, a) != OPEN_FRAME_UUV_ERR_DOMAIN) {
        ref_fail("dt above the maximum: not ERR_DOMAIN", 0);
    }
    if (open_frame_uuv_reference_step(&s, NULL, dt, x, v, a) != OPEN_FRAME_UUV_ERR_NULL || open_frame_uuv_reference_init(NULL, ref_eta0) != OPEN_FRAME_UUV_ERR_NULL) {
        ref_fail("NULL: not ERR_NULL", 0);
    }
    if (open_frame_uuv_f32_reference_step(&sf, rf, -1.0f, xf, vf, af) != OPEN_FRAME_UUV_ERR_DOMAIN || !all_zero_f(xf, 3u)) {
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
            ok_d = f->fd(pd, out_d) == OPEN_FRAME_UUV_ERR_NULL;
            ok_f = f->ff(pf, out_f) == OPEN_FRAME_UUV_ERR_NULL;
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
    printf("%s: reference filter, %d steps against the 40-digit run\n", OPEN_FRAME_UUV_VESSEL, 300);
    printf("%s: %lu functions, %lu cases, double and float: %d failure(s)\n", OPEN_FRAME_UUV_VESSEL, (unsigned long)(n + 2u),
        (unsigned long)(cases + 300u), failures);
    return failures == 0 ? 0 : 1;
}
