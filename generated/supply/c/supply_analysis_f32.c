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

static void supply_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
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

int supply_f32_J_inv(const float eta[3], float out[9])
{
    if (out == NULL) {
        return SUPPLY_ERR_NULL;
    }
    if (eta == NULL) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NULL;
    }
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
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
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        out[0] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 1u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_RANGE;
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
        out[0] = 6.7644e+06f*t3 + 1.13412e+07f*t1;
        out[1] = t4;
        out[2] = t5;
        out[3] = t4;
        out[4] = 6.7644e+06f*t1 + 1.13412e+07f*t3;
        out[5] = t6;
        out[6] = t5;
        out[7] = t6;
        out[8] = 4.452378e+09f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = cosf(psi);
        const float psi_dot = eta_dot[2];
        const float t2 = 9.1536e+06f*psi_dot*t0*t1;
        const float t3 = 4.5768e+06f*psi_dot;
        const float t4 = t3*t0*t0 - t3*t1*t1;
        const float t5 = 3.401568e+07f*psi_dot;
        const float t6 = t1*t5;
        const float t7 = t0*t5;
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
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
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
        const float t2 = t1*t1;
        const float psi_dot = eta_dot[2];
        const float t3 = 1.13412e+07f*psi_dot;
        const float t4 = t0*t0;
        const float t5 = -t2*t3 - t3*t4;
        const float t6 = t0*t1;
        const float t7 = 6.7644e+06f*psi_dot;
        const float t8 = t2*t7 + t4*t7;
        const float t9 = t5*t6 + t6*t8;
        const float t10 = 6.7644e+06f*u;
        const float t11 = t1*t10;
        const float t12 = 3.401568e+07f*psi_dot;
        const float t13 = 1.13412e+07f*v;
        const float t14 = t12 - t13;
        const float t15 = t0*t10;
        const float t16 = 3.401568e+07f*psi_dot;
        const float t17 = t13 - t12 + t16*t2 + t16*t4;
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
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
        out[0] = 77071.05f*t3 + 254678.94f*t2;
        out[1] = t4;
        out[2] = 2.0341591e+06f*t1;
        out[3] = t4;
        out[4] = 77071.05f*t2 + 254678.94f*t3;
        out[5] = -2.0341591e+06f*t0;
        out[6] = 672584.9f*t1;
        out[7] = -672584.9f*t0;
        out[8] = 3.8500726e+08f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u)) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 3u)) {
        supply_analysis_f32_zero_(out, 3u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = sinf(psi);
        const float t1 = cosf(psi);
        const float t2 = -4.5768e+06f*t1*t1 + 4.5768e+06f*t0*t0;
        const float t3 = 0.5f*t2;
        const float psi_dot = eta_dot[2];
        const float t4 = 1.700784e+07f*psi_dot;
        const float t5 = 4.5768e+06f*t0*t1;
        const float x_dot = eta_dot[0];
        const float t6 = t1*t4 + t5*x_dot;
        const float t7 = t0*t4;
        const float y_dot = eta_dot[1];
        const float t8 = t5*y_dot;
        const float t9 = -t2;
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = t6 + t3*y_dot;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = t7 - t8 + t3*x_dot;
        out[6] = -t6 + 0.5f*t9*y_dot;
        out[7] = t8 - t7 + 0.5f*t9*x_dot;
        out[8] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(eta_dot, 3u)) {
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
        out[0] = 0.0f;
        out[1] = t3;
        out[2] = -t7 + t0*t4;
        out[3] = -t3;
        out[4] = 0.0f;
        out[5] = t9 - t8 + t1*t4;
        out[6] = t7 + t0*t10;
        out[7] = t8 - t9 + t1*t10;
        out[8] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float p_n1 = p[0];
        const float t1 = p_n1*t0;
        const float t2 = sinf(psi);
        const float p_n2 = p[1];
        const float t3 = p_n2*t2;
        const float u = 1.4783276e-07f*t1 + 1.4783276e-07f*t3;
        const float t4 = p_n1*t2;
        const float t5 = p_n2*t0;
        const float p_n3 = p[2];
        const float v = -9.0241926e-08f*t4 + 6.894384e-10f*p_n3 + 9.0241926e-08f*t5;
        const float r = -6.894384e-10f*t4 + 6.894384e-10f*t5 + 2.298663e-10f*p_n3;
        const float t6 = t2*t2;
        const float t7 = t0*t0;
        const float t8 = -177607.88f*t0*t2;
        const float t9 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t10 = 6.7644e+06f*u;
        const float t11 = t10 - 2.0341591e+06f;
        const float t12 = t1 + t3;
        const float t13 = -t4 + p_n2*t0;
        const float t14 = t0*t13 + t12*t2;
        const float t15 = t13*t2;
        const float t16 = t0*t12;
        const float t17 = -t10 - 672584.9f;
        const float t18 = -t9;
        out[0] = 77071.05f*t7 + 254678.94f*t6;
        out[1] = t8;
        out[2] = t14 + t0*t9 - t11*t2;
        out[3] = t8;
        out[4] = 77071.05f*t6 + 254678.94f*t7;
        out[5] = t15 - t16 + t0*t11 + t2*t9;
        out[6] = -t14 + t0*t18 - t17*t2;
        out[7] = t16 - t15 + t0*t17 + t18*t2;
        out[8] = 3.8500726e+08f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = 1.4783276e-07f*p_n1*t0 + 1.4783276e-07f*p_n2*t1;
        const float t2 = p_n1*t1;
        const float t3 = p_n2*t0;
        const float p_n3 = p[2];
        const float v = -9.0241926e-08f*t2 + 6.894384e-10f*p_n3 + 9.0241926e-08f*t3;
        const float r = -6.894384e-10f*t2 + 6.894384e-10f*t3 + 2.298663e-10f*p_n3;
        const float t4 = t0*u;
        const float t5 = t1*u;
        const float t6 = t0*t1;
        const float t7 = t1*t1;
        const float t8 = 1.13412e+07f*r;
        const float t9 = t0*t0;
        const float t10 = -t7*t8 - t8*t9;
        const float t11 = 6.7644e+06f*r;
        const float t12 = t11*t7 + t11*t9;
        const float t13 = t10*t6 + t12*t6 + 9.1536e+06f*r*t6;
        const float t14 = -4.5768e+06f*r*t9 + 4.5768e+06f*r*t7;
        const float t15 = 3.401568e+07f*r;
        const float t16 = t0*t15;
        const float t17 = 6.7644e+06f*t5;
        const float t18 = 3.401568e+07f*r;
        const float t19 = 1.13412e+07f*v;
        const float t20 = t18 - t19;
        const float t21 = t1*t15;
        const float t22 = 6.7644e+06f*t4;
        const float t23 = t19 - t18 + t15*t7 + t15*t9;
        out[0] = -t13;
        out[1] = -t14 + t12*t9 - t10*t7;
        out[2] = -t16 - t17 + t0*t20;
        out[3] = -t14 + t10*t9 - t12*t7;
        out[4] = t13;
        out[5] = t22 - t21 + t1*t20;
        out[6] = t17 - t16 + t0*t23;
        out[7] = -t21 - t22 + t1*t23;
        out[8] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = 1.4783276e-07f*p_n1*t0 + 1.4783276e-07f*p_n2*t1;
        const float t2 = p_n1*t1;
        const float t3 = p_n2*t0;
        const float p_n3 = p[2];
        const float v = -9.0241926e-08f*t2 + 6.894384e-10f*p_n3 + 9.0241926e-08f*t3;
        const float r = -6.894384e-10f*t2 + 6.894384e-10f*t3 + 2.298663e-10f*p_n3;
        const float t4 = t0*u;
        const float t5 = t1*u;
        const float t6 = t0*t1;
        const float t7 = t1*t1;
        const float t8 = 1.13412e+07f*r;
        const float t9 = t0*t0;
        const float t10 = -t7*t8 - t8*t9;
        const float t11 = 6.7644e+06f*r;
        const float t12 = t11*t7 + t11*t9;
        const float t13 = t10*t6 + t12*t6 + 4.5768e+06f*r*t6;
        const float t14 = -2.2884e+06f*r*t9 + 2.2884e+06f*r*t7;
        const float t15 = 1.700784e+07f*r;
        const float t16 = t0*t15;
        const float t17 = 6.7644e+06f*t5;
        const float t18 = 3.401568e+07f*r;
        const float t19 = 1.13412e+07f*v;
        const float t20 = t18 - t19;
        const float t21 = t1*t15;
        const float t22 = 6.7644e+06f*t4;
        const float t23 = 3.401568e+07f*r;
        const float t24 = t19 - t18 + t23*t7 + t23*t9;
        out[0] = -t13;
        out[1] = -t14 + t12*t9 - t10*t7;
        out[2] = -t16 - t17 + t0*t20;
        out[3] = -t14 + t10*t9 - t12*t7;
        out[4] = t13;
        out[5] = t22 - t21 + t1*t20;
        out[6] = t17 - t16 + t0*t24;
        out[7] = -t21 - t22 + t1*t24;
        out[8] = 0.0f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
        out[0] = 77071.05f*t3 + 254678.94f*t2;
        out[1] = t4;
        out[2] = 2.0341591e+06f*t1;
        out[3] = t4;
        out[4] = 77071.05f*t2 + 254678.94f*t3;
        out[5] = -2.0341591e+06f*t0;
        out[6] = 672584.9f*t1;
        out[7] = -672584.9f*t0;
        out[8] = 3.8500726e+08f;
    }
    if (!supply_analysis_f32_finite_(out, 9u)) {
        supply_analysis_f32_zero_(out, 9u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p_b, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        out[0] = 7.391638e-08f*p_b1*p_b1 + 0.5f*p_b2*(6.894384e-10f*p_b3 + 9.0241926e-08f*p_b2) + 0.5f*p_b3*(6.894384e-10f*p_b2 + 2.298663e-10f*p_b3);
    }
    if (!supply_analysis_f32_finite_(out, 1u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_NONFINITE;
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
        out[0] = 7.391638e-08f*p_b1*p_b1 + 0.5f*p_b2*(6.894384e-10f*p_n3 + 9.0241926e-08f*p_b2) + 0.5f*p_n3*(6.894384e-10f*p_b2 + 2.298663e-10f*p_n3);
    }
    if (!supply_analysis_f32_finite_(out, 1u)) {
        supply_analysis_f32_zero_(out, 1u);
        return SUPPLY_ERR_RANGE;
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
    if (!supply_analysis_f32_finite_(eta, 3u) || !supply_analysis_f32_finite_(p, 3u) || !supply_analysis_f32_finite_(tau, 3u)) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_NONFINITE;
    }
    {
        const float psi = eta[2];
        const float t0 = cosf(psi);
        const float p_n1 = p[0];
        const float t1 = p_n1*t0;
        const float t2 = sinf(psi);
        const float p_n2 = p[1];
        const float t3 = p_n2*t2;
        const float u = 1.4783276e-07f*t1 + 1.4783276e-07f*t3;
        const float t4 = p_n1*t2;
        const float t5 = p_n2*t0;
        const float p_n3 = p[2];
        const float v = -9.0241926e-08f*t4 + 6.894384e-10f*p_n3 + 9.0241926e-08f*t5;
        const float r = -6.894384e-10f*t4 + 6.894384e-10f*t5 + 2.298663e-10f*p_n3;
        const float x_dot = t0*u - t2*v;
        const float y_dot = t0*v + t2*u;
        const float t6 = t2*t2;
        const float t7 = t0*t0;
        const float t8 = -1.13412e+07f*v + 3.401568e+07f*r;
        const float t9 = 6.7644e+06f*u;
        const float t10 = t9 - 2.0341591e+06f;
        const float t11 = t1 + t3;
        const float t12 = -t4 + p_n2*t0;
        const float t13 = t0*t12 + t11*t2;
        const float t14 = t12*t2;
        const float t15 = t0*t11;
        const float t16 = -t9 - 672584.9f;
        const float t17 = -t8;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        const float tau3 = tau[2];
        out[0] = x_dot;
        out[1] = y_dot;
        out[2] = r;
        out[3] = t0*tau1 - r*(t13 + t0*t8 - t10*t2) - t2*tau2 - x_dot*(77071.05f*t7 + 254678.94f*t6) + 177607.88f*t0*t2*y_dot;
        out[4] = t0*tau2 + t2*tau1 - r*(t14 - t15 + t0*t10 + t2*t8) - y_dot*(77071.05f*t6 + 254678.94f*t7) + 177607.88f*t0*t2*x_dot;
        out[5] = tau3 - 3.8500726e+08f*r + t11*v - t12*u - x_dot*(-t13 + t0*t17 - t16*t2) - y_dot*(t15 - t14 + t0*t16 + t17*t2);
    }
    if (!supply_analysis_f32_finite_(out, 6u)) {
        supply_analysis_f32_zero_(out, 6u);
        return SUPPLY_ERR_RANGE;
    }
    return SUPPLY_OK;
}
