/*
 * open_frame_uuv_analysis.c: open_frame_uuv (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: open_frame_uuv_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "open_frame_uuv_analysis.h"

#include <math.h>
#include <stddef.h>

static void open_frame_uuv_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static int open_frame_uuv_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int open_frame_uuv_J_inv(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        out[0] = t0;
        out[1] = t1;
        out[2] = 0.0;
        out[3] = -t1;
        out[4] = t0;
        out[5] = 0.0;
        out[6] = 0.0;
        out[7] = 0.0;
        out[8] = 1.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_potential(const double eta[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        out[0] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 1u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta(const double eta[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = sin(psi);
        const double t1 = t0*t0;
        const double t2 = cos(psi);
        const double t3 = t2*t2;
        const double t4 = -114.0*t0*t2;
        const double t5 = -50.0*t0;
        const double t6 = 50.0*t2;
        out[0] = 290.0*t3 + 404.0*t1;
        out[1] = t4;
        out[2] = t5;
        out[3] = t4;
        out[4] = 290.0*t1 + 404.0*t3;
        out[5] = t6;
        out[6] = t5;
        out[7] = t6;
        out[8] = 132.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = sin(psi);
        const double t1 = cos(psi);
        const double psi_dot = eta_dot[2];
        const double t2 = 228.0*psi_dot*t0*t1;
        const double t3 = 114.0*psi_dot;
        const double t4 = t3*t0*t0 - t3*t1*t1;
        const double t5 = 50.0*psi_dot;
        const double t6 = -t1*t5;
        const double t7 = -t0*t5;
        out[0] = t2;
        out[1] = t4;
        out[2] = t6;
        out[3] = t4;
        out[4] = -t2;
        out[5] = t7;
        out[6] = t6;
        out[7] = t7;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_C_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = t1*t1;
        const double psi_dot = eta_dot[2];
        const double t3 = 404.0*psi_dot;
        const double t4 = t0*t0;
        const double t5 = -t2*t3 - t3*t4;
        const double t6 = t0*t1;
        const double t7 = 290.0*psi_dot;
        const double t8 = t2*t7 + t4*t7;
        const double t9 = t5*t6 + t6*t8;
        const double t10 = 290.0*u;
        const double t11 = t1*t10;
        const double t12 = 50.0*psi_dot;
        const double t13 = 404.0*v;
        const double t14 = -t12 - t13;
        const double t15 = t0*t10;
        const double t16 = 50.0*psi_dot;
        const double t17 = t12 + t13 - t16*t2 - t16*t4;
        out[0] = -t9;
        out[1] = t4*t8 - t2*t5;
        out[2] = -t11 + t0*t14;
        out[3] = t4*t5 - t2*t8;
        out[4] = t9;
        out[5] = t15 + t1*t14;
        out[6] = t11 + t0*t17;
        out[7] = -t15 + t1*t17;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double t2 = t1*t1;
        const double t3 = 164.0*fabs(u) + 613.0;
        const double t4 = t0*t0;
        const double t5 = 268.0*fabs(v) + 95.0;
        const double t6 = t0*t1*t5 - t0*t1*t3;
        out[0] = t2*t3 + t4*t5;
        out[1] = t6;
        out[2] = 0.0;
        out[3] = t6;
        out[4] = t2*t5 + t3*t4;
        out[5] = 0.0;
        out[6] = 0.0;
        out[7] = 0.0;
        out[8] = 105.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_g_eta(const double eta[3], double out[3])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u)) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 3u)) {
        open_frame_uuv_analysis_zero_(out, 3u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double psi_dot = eta_dot[2];
        const double t1 = 25.0*psi_dot;
        const double t2 = t0*t1;
        const double t3 = sin(psi);
        const double t4 = 114.0*t0*t3;
        const double x_dot = eta_dot[0];
        const double t5 = t4*x_dot;
        const double t6 = -114.0*t0*t0 + 114.0*t3*t3;
        const double y_dot = eta_dot[1];
        const double t7 = t1*t3 + t4*y_dot;
        const double t8 = -0.5*t6;
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = t5 - t2 + 0.5*t6*y_dot;
        out[3] = 0.0;
        out[4] = 0.0;
        out[5] = -t7 + 0.5*t6*x_dot;
        out[6] = t2 - t5 + t8*y_dot;
        out[7] = t7 + t8*x_dot;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_L_alt(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(eta_dot, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double x_dot = eta_dot[0];
        const double y_dot = eta_dot[1];
        const double u = t0*x_dot + t1*y_dot;
        const double v = t0*y_dot - t1*x_dot;
        const double psi_dot = eta_dot[2];
        const double t2 = 347.0*psi_dot;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = 25.0*psi_dot;
        const double t5 = t0*t4;
        const double t6 = 290.0*u;
        const double t7 = t1*t6;
        const double t8 = 50.0*psi_dot + 404.0*v;
        const double t9 = -t8;
        const double t10 = t0*t6 + t1*t4;
        out[0] = 0.0;
        out[1] = t3;
        out[2] = t5 - t7 + t0*t9;
        out[3] = -t3;
        out[4] = 0.0;
        out[5] = t10 + t1*t9;
        out[6] = t7 - t5 + t0*t8;
        out[7] = -t10 + t1*t8;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_L(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double p_n1 = p[0];
        const double t1 = p_n1*t0;
        const double t2 = sin(psi);
        const double p_n2 = p[1];
        const double t3 = p_n2*t2;
        const double u = 0.0034482758620689655*t1 + 0.0034482758620689655*t3;
        const double t4 = p_n1*t2;
        const double p_n3 = p[2];
        const double v = -0.002596993782954277*t4 - 0.0009837097662705595*p_n3 + 0.002596993782954277*p_n2*t0;
        const double r = 0.0009837097662705595*t4 + 0.00794837491146612*p_n3 - 0.0009837097662705595*p_n2*t0;
        const double t5 = t0*u;
        const double t6 = t2*u;
        const double t7 = t2*t2;
        const double t8 = 164.0*fabs(u) + 613.0;
        const double t9 = t0*t0;
        const double t10 = 268.0*fabs(v) + 95.0;
        const double t11 = t0*t10*t2 - t0*t2*t8;
        const double t12 = 290.0*t6;
        const double t13 = 50.0*r + 404.0*v;
        const double t14 = -t13;
        const double t15 = t1 + t3;
        const double t16 = t15*t2;
        const double t17 = -t4 + p_n2*t0;
        const double t18 = t0*t17;
        const double t19 = 290.0*t5 + t17*t2 - t0*t15;
        out[0] = t10*t9 + t7*t8;
        out[1] = t11;
        out[2] = t16 + t18 - t12 + t0*t14;
        out[3] = t11;
        out[4] = t10*t7 + t8*t9;
        out[5] = t19 + t14*t2;
        out[6] = t12 - t16 - t18 + t0*t13;
        out[7] = -t19 + t13*t2;
        out[8] = 105.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_E(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.0034482758620689655*p_n1*t0 + 0.0034482758620689655*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.002596993782954277*t2 - 0.0009837097662705595*p_n3 + 0.002596993782954277*p_n2*t0;
        const double r = 0.0009837097662705595*t2 + 0.00794837491146612*p_n3 - 0.0009837097662705595*p_n2*t0;
        const double t3 = t0*u;
        const double t4 = t1*u;
        const double t5 = t0*t1;
        const double t6 = t1*t1;
        const double t7 = 404.0*r;
        const double t8 = t0*t0;
        const double t9 = -t6*t7 - t7*t8;
        const double t10 = 290.0*r;
        const double t11 = t10*t6 + t10*t8;
        const double t12 = t11*t5 + t5*t9 + 228.0*r*t5;
        const double t13 = -114.0*r*t8 + 114.0*r*t6;
        const double t14 = 50.0*r;
        const double t15 = t0*t14;
        const double t16 = 290.0*t4;
        const double t17 = 50.0*r;
        const double t18 = 404.0*v;
        const double t19 = -t17 - t18;
        const double t20 = t1*t14;
        const double t21 = 290.0*t3;
        const double t22 = t17 + t18 - t14*t6 - t14*t8;
        out[0] = -t12;
        out[1] = -t13 + t11*t8 - t6*t9;
        out[2] = t15 - t16 + t0*t19;
        out[3] = -t13 + t8*t9 - t11*t6;
        out[4] = t12;
        out[5] = t20 + t21 + t1*t19;
        out[6] = t15 + t16 + t0*t22;
        out[7] = t20 - t21 + t1*t22;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_S_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.0034482758620689655*p_n1*t0 + 0.0034482758620689655*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.002596993782954277*t2 - 0.0009837097662705595*p_n3 + 0.002596993782954277*p_n2*t0;
        const double r = 0.0009837097662705595*t2 + 0.00794837491146612*p_n3 - 0.0009837097662705595*p_n2*t0;
        const double t3 = t0*u;
        const double t4 = t1*u;
        const double t5 = t0*t1;
        const double t6 = t1*t1;
        const double t7 = 404.0*r;
        const double t8 = t0*t0;
        const double t9 = -t6*t7 - t7*t8;
        const double t10 = 290.0*r;
        const double t11 = t10*t6 + t10*t8;
        const double t12 = t11*t5 + t5*t9 + 114.0*r*t5;
        const double t13 = -57.0*r*t8 + 57.0*r*t6;
        const double t14 = 25.0*r;
        const double t15 = t0*t14;
        const double t16 = 290.0*t4;
        const double t17 = 50.0*r;
        const double t18 = 404.0*v;
        const double t19 = -t17 - t18;
        const double t20 = t1*t14;
        const double t21 = 290.0*t3;
        const double t22 = 50.0*r;
        const double t23 = t17 + t18 - t22*t6 - t22*t8;
        out[0] = -t12;
        out[1] = -t13 + t11*t8 - t6*t9;
        out[2] = t15 - t16 + t0*t19;
        out[3] = -t13 + t8*t9 - t11*t6;
        out[4] = t12;
        out[5] = t20 + t21 + t1*t19;
        out[6] = t15 + t16 + t0*t23;
        out[7] = t20 - t21 + t1*t23;
        out[8] = 0.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_D_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.0034482758620689655*p_n1*t0 + 0.0034482758620689655*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.002596993782954277*t2 - 0.0009837097662705595*p_n3 + 0.002596993782954277*p_n2*t0;
        const double t3 = t1*t1;
        const double t4 = 164.0*fabs(u) + 613.0;
        const double t5 = t0*t0;
        const double t6 = 268.0*fabs(v) + 95.0;
        const double t7 = t0*t1*t6 - t0*t1*t4;
        out[0] = t3*t4 + t5*t6;
        out[1] = t7;
        out[2] = 0.0;
        out[3] = t7;
        out[4] = t3*t6 + t4*t5;
        out[5] = 0.0;
        out[6] = 0.0;
        out[7] = 0.0;
        out[8] = 105.0;
    }
    if (!open_frame_uuv_analysis_finite_(out, 9u)) {
        open_frame_uuv_analysis_zero_(out, 9u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_body(const double eta[3], const double p_b[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p_b, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        out[0] = 0.0017241379310344827*p_b1*p_b1 + 0.5*p_b2*(-0.0009837097662705595*p_b3 + 0.002596993782954277*p_b2) + 0.5*p_b3*(-0.0009837097662705595*p_b2 + 0.00794837491146612*p_b3);
    }
    if (!open_frame_uuv_analysis_finite_(out, 1u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_H_inertial(const double eta[3], const double p[3], double out[1])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double p_b1 = p_n1*t0 + p_n2*t1;
        const double p_b2 = p_n2*t0 - p_n1*t1;
        const double p_n3 = p[2];
        out[0] = 0.0017241379310344827*p_b1*p_b1 + 0.5*p_b2*(-0.0009837097662705595*p_n3 + 0.002596993782954277*p_b2) + 0.5*p_n3*(-0.0009837097662705595*p_b2 + 0.00794837491146612*p_n3);
    }
    if (!open_frame_uuv_analysis_finite_(out, 1u)) {
        open_frame_uuv_analysis_zero_(out, 1u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}

int open_frame_uuv_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NULL;
    }
    if (!open_frame_uuv_analysis_finite_(eta, 3u) || !open_frame_uuv_analysis_finite_(p, 3u) || !open_frame_uuv_analysis_finite_(tau, 3u)) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double p_n1 = p[0];
        const double t1 = p_n1*t0;
        const double t2 = sin(psi);
        const double p_n2 = p[1];
        const double t3 = p_n2*t2;
        const double u = 0.0034482758620689655*t1 + 0.0034482758620689655*t3;
        const double t4 = p_n1*t2;
        const double p_n3 = p[2];
        const double v = -0.002596993782954277*t4 - 0.0009837097662705595*p_n3 + 0.002596993782954277*p_n2*t0;
        const double r = 0.0009837097662705595*t4 + 0.00794837491146612*p_n3 - 0.0009837097662705595*p_n2*t0;
        const double t5 = t0*u;
        const double x_dot = t5 - t2*v;
        const double t6 = t2*u;
        const double y_dot = t6 + t0*v;
        const double t7 = t2*t2;
        const double t8 = 164.0*fabs(u) + 613.0;
        const double t9 = t0*t0;
        const double t10 = 268.0*fabs(v) + 95.0;
        const double t11 = t0*t10*t2 - t0*t2*t8;
        const double t12 = 290.0*t6;
        const double t13 = 50.0*r + 404.0*v;
        const double t14 = -t13;
        const double t15 = t1 + t3;
        const double t16 = t15*t2;
        const double t17 = -t4 + p_n2*t0;
        const double t18 = t0*t17;
        const double t19 = 290.0*t5 + t17*t2 - t0*t15;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        const double tau3 = tau[2];
        out[0] = x_dot;
        out[1] = y_dot;
        out[2] = r;
        out[3] = t0*tau1 - r*(t16 + t18 - t12 + t0*t14) - t11*y_dot - t2*tau2 - x_dot*(t10*t9 + t7*t8);
        out[4] = t0*tau2 + t2*tau1 - r*(t19 + t14*t2) - t11*x_dot - y_dot*(t10*t7 + t8*t9);
        out[5] = tau3 - 105.0*r + t15*v - t17*u - x_dot*(t12 - t16 - t18 + t0*t13) - y_dot*(-t19 + t13*t2);
    }
    if (!open_frame_uuv_analysis_finite_(out, 6u)) {
        open_frame_uuv_analysis_zero_(out, 6u);
        return OPEN_FRAME_UUV_ERR_RANGE;
    }
    return OPEN_FRAME_UUV_OK;
}
