/*
 * cybership2_analysis_f32.c: cybership2 (3 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void cybership2_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static int cybership2_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int cybership2_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        out[0] = t0;
        out[1] = t1;
        out[2] = 0.0f;
        out[3] = -t1;
        out[4] = t0;
        out[5] = 0.0f;
        out[6] = 0.0f;
        out[7] = 0.0f;
        out[8] = 1.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_potential(const float eta[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        out[0] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 1u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_M_eta(const float eta[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = t0*t0;
        const float t2 = cosf(psi);
        const float t3 = t2*t2;
        const float t4 = -8.0f*t0*t2;
        const float t5 = -1.0948f*t0;
        const float t6 = 1.0948f*t2;
        out[0] = 25.8f*t3 + 33.8f*t1;
        out[1] = t4;
        out[2] = t5;
        out[3] = t4;
        out[4] = 25.8f*t1 + 33.8f*t3;
        out[5] = t6;
        out[6] = t5;
        out[7] = t6;
        out[8] = 2.7599998f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = cosf(psi);
        const float psi_dot = eta_dot[2];
        const float t2 = 16.0f*psi_dot*t0*t1;
        const float t3 = 8.0f*psi_dot;
        const float t4 = t3*t0*t0 - t3*t1*t1;
        const float t5 = 1.0948f*psi_dot;
        const float t6 = -t1*t5;
        const float t7 = -t0*t5;
        out[0] = t2;
        out[1] = t4;
        out[2] = t6;
        out[3] = t4;
        out[4] = -t2;
        out[5] = t7;
        out[6] = t6;
        out[7] = t7;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const float psi_dot = eta_dot[2];
        const float t3 = 33.8f*psi_dot;
        const float t4 = t0*t0;
        const float t5 = -t2*t3 - t3*t4;
        const float t6 = t0*t1;
        const float t7 = 25.8f*psi_dot;
        const float t8 = t2*t7 + t4*t7;
        const float t9 = t5*t6 + t6*t8;
        const float t10 = 25.8f*u;
        const float t11 = t1*t10;
        const float t12 = 1.0948f*psi_dot;
        const float t13 = 33.8f*v;
        const float t14 = -t12 - t13;
        const float t15 = t0*t10;
        const float t16 = 1.0948f*psi_dot;
        const float t17 = t12 + t13 - t16*t2 - t16*t4;
        out[0] = -t9;
        out[1] = t4*t8 - t2*t5;
        out[2] = -t11 + t0*t14;
        out[3] = t4*t5 - t2*t8;
        out[4] = t9;
        out[5] = t15 + t1*t14;
        out[6] = t11 + t0*t17;
        out[7] = -t15 + t1*t17;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const float psi_dot = eta_dot[2];
        const float t3 = fabsf(psi_dot);
        const float t4 = fabsf(v);
        const float t5 = 0.805f*t3 + 36.47287f*t4 + 0.88965f;
        const float t6 = t0*t0;
        const float t7 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t8 = t0*t1;
        const float t9 = t7*t8 - t5*t8;
        const float t10 = 3.45f*t3 + 0.845f*t4 + 7.25f;
        const float t11 = -3.95645f*t4 - 0.13f*t3 - 0.0313f;
        out[0] = t2*t5 + t6*t7;
        out[1] = t9;
        out[2] = -t1*t10;
        out[3] = t9;
        out[4] = t2*t7 + t5*t6;
        out[5] = t0*t10;
        out[6] = -t1*t11;
        out[7] = t0*t11;
        out[8] = 0.08f*t4 + 0.75f*t3 + 1.9f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_g_eta(const float eta[3], float out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u)) {
        cybership2_analysis_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 3u)) {
        cybership2_analysis_f32_zero_(out, 3u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float psi_dot = eta_dot[2];
        const float t1 = 0.5474f*psi_dot;
        const float t2 = t0*t1;
        const float t3 = sinf(psi);
        const float t4 = 8.0f*t0*t3;
        const float x_dot = eta_dot[0];
        const float t5 = t4*x_dot;
        const float t6 = -8.0f*t0*t0 + 8.0f*t3*t3;
        const float y_dot = eta_dot[1];
        const float t7 = t1*t3 + t4*y_dot;
        const float t8 = -0.5f*t6;
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = t5 - t2 + 0.5f*t6*y_dot;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = -t7 + 0.5f*t6*x_dot;
        out[6] = t2 - t5 + t8*y_dot;
        out[7] = t7 + t8*x_dot;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(eta_dot, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const float t2 = 29.8f*psi_dot;
        const float t3 = t2*t0*t0 + t2*t1*t1;
        const float t4 = 0.5474f*psi_dot;
        const float t5 = t0*t4;
        const float t6 = 25.8f*u;
        const float t7 = t1*t6;
        const float t8 = 33.8f*v + 1.0948f*psi_dot;
        const float t9 = -t8;
        const float t10 = t0*t6 + t1*t4;
        out[0] = 0.0f;
        out[1] = t3;
        out[2] = t5 - t7 + t0*t9;
        out[3] = -t3;
        out[4] = 0.0f;
        out[5] = t10 + t1*t9;
        out[6] = t7 - t5 + t0*t8;
        out[7] = -t10 + t1*t8;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_L(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float p_n1 = p[0];
        const float t1 = p_n1*t0;
        const float t2 = sinf(psi);
        const float p_n2 = p[1];
        const float t3 = p_n2*t2;
        const float u = 0.03875969f*t1 + 0.03875969f*t3;
        const float t4 = p_n1*t2;
        const float p_n3 = p[2];
        const float v = -0.029970871f*t4 - 0.011888446f*p_n3 + 0.029970871f*p_n2*t0;
        const float r = 0.011888446f*t4 + 0.3670346f*p_n3 - 0.011888446f*p_n2*t0;
        const float t5 = t2*t2;
        const float t6 = fabsf(r);
        const float t7 = fabsf(v);
        const float t8 = 0.805f*t6 + 36.47287f*t7 + 0.88965f;
        const float t9 = t0*t0;
        const float t10 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t11 = t0*t2;
        const float t12 = t10*t11 - t11*t8;
        const float t13 = 33.8f*v + 1.0948f*r;
        const float t14 = -t13;
        const float t15 = 25.8f*u;
        const float t16 = t15 + 3.45f*t6 + 0.845f*t7 + 7.25f;
        const float t17 = t1 + t3;
        const float t18 = -t4 + p_n2*t0;
        const float t19 = t0*t18 + t17*t2;
        const float t20 = t18*t2;
        const float t21 = t0*t17;
        const float t22 = -t15 - 3.95645f*t7 - 0.13f*t6 - 0.0313f;
        out[0] = t10*t9 + t5*t8;
        out[1] = t12;
        out[2] = t19 + t0*t14 - t16*t2;
        out[3] = t12;
        out[4] = t10*t5 + t8*t9;
        out[5] = t20 - t21 + t0*t16 + t14*t2;
        out[6] = -t19 + t0*t13 - t2*t22;
        out[7] = t21 - t20 + t0*t22 + t13*t2;
        out[8] = 0.08f*t7 + 0.75f*t6 + 1.9f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_E(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = 0.03875969f*p_n1*t0 + 0.03875969f*p_n2*t1;
        const float t2 = p_n1*t1;
        const float p_n3 = p[2];
        const float v = -0.029970871f*t2 - 0.011888446f*p_n3 + 0.029970871f*p_n2*t0;
        const float r = 0.011888446f*t2 + 0.3670346f*p_n3 - 0.011888446f*p_n2*t0;
        const float t3 = t0*u;
        const float t4 = t1*u;
        const float t5 = t0*t1;
        const float t6 = t1*t1;
        const float t7 = 33.8f*r;
        const float t8 = t0*t0;
        const float t9 = -t6*t7 - t7*t8;
        const float t10 = 25.8f*r;
        const float t11 = t10*t6 + t10*t8;
        const float t12 = t11*t5 + t5*t9 + 16.0f*r*t5;
        const float t13 = -8.0f*r*t8 + 8.0f*r*t6;
        const float t14 = 1.0948f*r;
        const float t15 = t0*t14;
        const float t16 = 25.8f*t4;
        const float t17 = 1.0948f*r;
        const float t18 = 33.8f*v;
        const float t19 = -t17 - t18;
        const float t20 = t1*t14;
        const float t21 = 25.8f*t3;
        const float t22 = t17 + t18 - t14*t6 - t14*t8;
        out[0] = -t12;
        out[1] = -t13 + t11*t8 - t6*t9;
        out[2] = t15 - t16 + t0*t19;
        out[3] = -t13 + t8*t9 - t11*t6;
        out[4] = t12;
        out[5] = t20 + t21 + t1*t19;
        out[6] = t15 + t16 + t0*t22;
        out[7] = t20 - t21 + t1*t22;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_S_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = 0.03875969f*p_n1*t0 + 0.03875969f*p_n2*t1;
        const float t2 = p_n1*t1;
        const float p_n3 = p[2];
        const float v = -0.029970871f*t2 - 0.011888446f*p_n3 + 0.029970871f*p_n2*t0;
        const float r = 0.011888446f*t2 + 0.3670346f*p_n3 - 0.011888446f*p_n2*t0;
        const float t3 = t0*u;
        const float t4 = t1*u;
        const float t5 = t0*t1;
        const float t6 = t1*t1;
        const float t7 = 33.8f*r;
        const float t8 = t0*t0;
        const float t9 = -t6*t7 - t7*t8;
        const float t10 = 25.8f*r;
        const float t11 = t10*t6 + t10*t8;
        const float t12 = t11*t5 + t5*t9 + 8.0f*r*t5;
        const float t13 = -4.0f*r*t8 + 4.0f*r*t6;
        const float t14 = 0.5474f*r;
        const float t15 = t0*t14;
        const float t16 = 25.8f*t4;
        const float t17 = 1.0948f*r;
        const float t18 = 33.8f*v;
        const float t19 = -t17 - t18;
        const float t20 = t1*t14;
        const float t21 = 25.8f*t3;
        const float t22 = 1.0948f*r;
        const float t23 = t17 + t18 - t22*t6 - t22*t8;
        out[0] = -t12;
        out[1] = -t13 + t11*t8 - t6*t9;
        out[2] = t15 - t16 + t0*t19;
        out[3] = -t13 + t8*t9 - t11*t6;
        out[4] = t12;
        out[5] = t20 + t21 + t1*t19;
        out[6] = t15 + t16 + t0*t23;
        out[7] = t20 - t21 + t1*t23;
        out[8] = 0.0f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_D_H(const float eta[3], const float p[3], float out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = 0.03875969f*p_n1*t0 + 0.03875969f*p_n2*t1;
        const float t2 = p_n1*t1;
        const float p_n3 = p[2];
        const float v = -0.029970871f*t2 - 0.011888446f*p_n3 + 0.029970871f*p_n2*t0;
        const float r = 0.011888446f*t2 + 0.3670346f*p_n3 - 0.011888446f*p_n2*t0;
        const float t3 = t1*t1;
        const float t4 = fabsf(r);
        const float t5 = fabsf(v);
        const float t6 = 0.805f*t4 + 36.47287f*t5 + 0.88965f;
        const float t7 = t0*t0;
        const float t8 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t9 = t0*t1;
        const float t10 = t8*t9 - t6*t9;
        const float t11 = 3.45f*t4 + 0.845f*t5 + 7.25f;
        const float t12 = -3.95645f*t5 - 0.13f*t4 - 0.0313f;
        out[0] = t3*t6 + t7*t8;
        out[1] = t10;
        out[2] = -t1*t11;
        out[3] = t10;
        out[4] = t3*t8 + t6*t7;
        out[5] = t0*t11;
        out[6] = -t1*t12;
        out[7] = t0*t12;
        out[8] = 0.08f*t5 + 0.75f*t4 + 1.9f;
    }
    if (!cybership2_analysis_f32_finite_(out, 9u)) {
        cybership2_analysis_f32_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_H_body(const float eta[3], const float p_b[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p_b, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        out[0] = 0.019379845f*p_b1*p_b1 + 0.5f*p_b2*(-0.011888446f*p_b3 + 0.029970871f*p_b2) + 0.5f*p_b3*(-0.011888446f*p_b2 + 0.3670346f*p_b3);
    }
    if (!cybership2_analysis_f32_finite_(out, 1u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_H_inertial(const float eta[3], const float p[3], float out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_b1 = p_n1*t0 + p_n2*t1;
        const float p_b2 = p_n2*t0 - p_n1*t1;
        const float p_n3 = p[2];
        out[0] = 0.019379845f*p_b1*p_b1 + 0.5f*p_b2*(-0.011888446f*p_n3 + 0.029970871f*p_b2) + 0.5f*p_n3*(-0.011888446f*p_b2 + 0.3670346f*p_n3);
    }
    if (!cybership2_analysis_f32_finite_(out, 1u)) {
        cybership2_analysis_f32_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        cybership2_analysis_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_f32_finite_(eta, 3u) || !cybership2_analysis_f32_finite_(p, 3u) || !cybership2_analysis_f32_finite_(tau, 3u)) {
        cybership2_analysis_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float p_n1 = p[0];
        const float t1 = p_n1*t0;
        const float t2 = sinf(psi);
        const float p_n2 = p[1];
        const float t3 = p_n2*t2;
        const float u = 0.03875969f*t1 + 0.03875969f*t3;
        const float t4 = p_n1*t2;
        const float p_n3 = p[2];
        const float v = -0.029970871f*t4 - 0.011888446f*p_n3 + 0.029970871f*p_n2*t0;
        const float r = 0.011888446f*t4 + 0.3670346f*p_n3 - 0.011888446f*p_n2*t0;
        const float x_dot = t0*u - t2*v;
        const float y_dot = t0*v + t2*u;
        const float t5 = t2*t2;
        const float t6 = fabsf(r);
        const float t7 = fabsf(v);
        const float t8 = 0.805f*t6 + 36.47287f*t7 + 0.88965f;
        const float t9 = t0*t0;
        const float t10 = 1.32742f*fabsf(u) + 5.86643f*u*u + 0.72253f;
        const float t11 = t0*t2;
        const float t12 = t10*t11 - t11*t8;
        const float t13 = 33.8f*v + 1.0948f*r;
        const float t14 = -t13;
        const float t15 = 25.8f*u;
        const float t16 = t15 + 3.45f*t6 + 0.845f*t7 + 7.25f;
        const float t17 = t1 + t3;
        const float t18 = -t4 + p_n2*t0;
        const float t19 = t0*t18 + t17*t2;
        const float t20 = t18*t2;
        const float t21 = t0*t17;
        const float t22 = -t15 - 3.95645f*t7 - 0.13f*t6 - 0.0313f;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        const float tau3 = tau[2];
        out[0] = x_dot;
        out[1] = y_dot;
        out[2] = r;
        out[3] = t0*tau1 - r*(t19 + t0*t14 - t16*t2) - t12*y_dot - t2*tau2 - x_dot*(t10*t9 + t5*t8);
        out[4] = t0*tau2 + t2*tau1 - r*(t20 - t21 + t0*t16 + t14*t2) - t12*x_dot - y_dot*(t10*t5 + t8*t9);
        out[5] = tau3 + t17*v - r*(0.08f*t7 + 0.75f*t6 + 1.9f) - t18*u - x_dot*(-t19 + t0*t13 - t2*t22) - y_dot*(t21 - t20 + t0*t22 + t13*t2);
    }
    if (!cybership2_analysis_f32_finite_(out, 6u)) {
        cybership2_analysis_f32_zero_(out, 6u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}
