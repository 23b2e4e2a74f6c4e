/*
 * cybership2_analysis.c: cybership2 (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2_analysis.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2_analysis.h"

#include <math.h>
#include <stddef.h>

static void cybership2_analysis_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static int cybership2_analysis_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int cybership2_J_inv(const double eta[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_potential(const double eta[3], double out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        out[0] = 0.0;
    }
    if (!cybership2_analysis_finite_(out, 1u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_M_eta(const double eta[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = sin(psi);
        const double t1 = t0*t0;
        const double t2 = cos(psi);
        const double t3 = t2*t2;
        const double t4 = -8.0*t0*t2;
        const double t5 = -1.0948*t0;
        const double t6 = 1.0948*t2;
        out[0] = 25.8*t3 + 33.8*t1;
        out[1] = t4;
        out[2] = t5;
        out[3] = t4;
        out[4] = 25.8*t1 + 33.8*t3;
        out[5] = t6;
        out[6] = t5;
        out[7] = t6;
        out[8] = 2.7599998;
    }
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(eta_dot, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = sin(psi);
        const double t1 = cos(psi);
        const double psi_dot = eta_dot[2];
        const double t2 = 16.0*psi_dot*t0*t1;
        const double t3 = 8.0*psi_dot;
        const double t4 = t3*t0*t0 - t3*t1*t1;
        const double t5 = 1.0948*psi_dot;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_C_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(eta_dot, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const double t3 = 33.8*psi_dot;
        const double t4 = t0*t0;
        const double t5 = -t2*t3 - t3*t4;
        const double t6 = t0*t1;
        const double t7 = 25.8*psi_dot;
        const double t8 = t2*t7 + t4*t7;
        const double t9 = t5*t6 + t6*t8;
        const double t10 = 25.8*u;
        const double t11 = t1*t10;
        const double t12 = 1.0948*psi_dot;
        const double t13 = 33.8*v;
        const double t14 = -t12 - t13;
        const double t15 = t0*t10;
        const double t16 = 1.0948*psi_dot;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_D_eta(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(eta_dot, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const double t3 = fabs(psi_dot);
        const double t4 = fabs(v);
        const double t5 = 0.805*t3 + 36.47287*t4 + 0.88965;
        const double t6 = t0*t0;
        const double t7 = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        const double t8 = t0*t1;
        const double t9 = t7*t8 - t5*t8;
        const double t10 = 3.45*t3 + 0.845*t4 + 7.25;
        const double t11 = -3.95645*t4 - 0.13*t3 - 0.0313;
        out[0] = t2*t5 + t6*t7;
        out[1] = t9;
        out[2] = -t1*t10;
        out[3] = t9;
        out[4] = t2*t7 + t5*t6;
        out[5] = t0*t10;
        out[6] = -t1*t11;
        out[7] = t0*t11;
        out[8] = 0.08*t4 + 0.75*t3 + 1.9;
    }
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_g_eta(const double eta[3], double out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_analysis_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u)) {
        cybership2_analysis_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = 0.0;
    }
    if (!cybership2_analysis_finite_(out, 3u)) {
        cybership2_analysis_zero_(out, 3u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(eta_dot, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double psi_dot = eta_dot[2];
        const double t1 = 0.5474*psi_dot;
        const double t2 = t0*t1;
        const double t3 = sin(psi);
        const double t4 = 8.0*t0*t3;
        const double x_dot = eta_dot[0];
        const double t5 = t4*x_dot;
        const double t6 = -8.0*t0*t0 + 8.0*t3*t3;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_S_L_alt(const double eta[3], const double eta_dot[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(eta_dot, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        const double t2 = 29.8*psi_dot;
        const double t3 = t2*t0*t0 + t2*t1*t1;
        const double t4 = 0.5474*psi_dot;
        const double t5 = t0*t4;
        const double t6 = 25.8*u;
        const double t7 = t1*t6;
        const double t8 = 33.8*v + 1.0948*psi_dot;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_L(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double p_n1 = p[0];
        const double t1 = p_n1*t0;
        const double t2 = sin(psi);
        const double p_n2 = p[1];
        const double t3 = p_n2*t2;
        const double u = 0.03875968992248062*t1 + 0.03875968992248062*t3;
        const double t4 = p_n1*t2;
        const double p_n3 = p[2];
        const double v = -0.029970871937276104*t4 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0;
        const double r = 0.011888446729934502*t4 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0;
        const double t5 = t2*t2;
        const double t6 = fabs(r);
        const double t7 = fabs(v);
        const double t8 = 0.805*t6 + 36.47287*t7 + 0.88965;
        const double t9 = t0*t0;
        const double t10 = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        const double t11 = t0*t2;
        const double t12 = t10*t11 - t11*t8;
        const double t13 = 33.8*v + 1.0948*r;
        const double t14 = -t13;
        const double t15 = 25.8*u;
        const double t16 = t15 + 3.45*t6 + 0.845*t7 + 7.25;
        const double t17 = t1 + t3;
        const double t18 = -t4 + p_n2*t0;
        const double t19 = t0*t18 + t17*t2;
        const double t20 = t18*t2;
        const double t21 = t0*t17;
        const double t22 = -t15 - 3.95645*t7 - 0.13*t6 - 0.0313;
        out[0] = t10*t9 + t5*t8;
        out[1] = t12;
        out[2] = t19 + t0*t14 - t16*t2;
        out[3] = t12;
        out[4] = t10*t5 + t8*t9;
        out[5] = t20 - t21 + t0*t16 + t14*t2;
        out[6] = -t19 + t0*t13 - t2*t22;
        out[7] = t21 - t20 + t0*t22 + t13*t2;
        out[8] = 0.08*t7 + 0.75*t6 + 1.9;
    }
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_E(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0;
        const double r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0;
        const double t3 = t0*u;
        const double t4 = t1*u;
        const double t5 = t0*t1;
        const double t6 = t1*t1;
        const double t7 = 33.8*r;
        const double t8 = t0*t0;
        const double t9 = -t6*t7 - t7*t8;
        const double t10 = 25.8*r;
        const double t11 = t10*t6 + t10*t8;
        const double t12 = t11*t5 + t5*t9 + 16.0*r*t5;
        const double t13 = -8.0*r*t8 + 8.0*r*t6;
        const double t14 = 1.0948*r;
        const double t15 = t0*t14;
        const double t16 = 25.8*t4;
        const double t17 = 1.0948*r;
        const double t18 = 33.8*v;
        const double t19 = -t17 - t18;
        const double t20 = t1*t14;
        const double t21 = 25.8*t3;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_S_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0;
        const double r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0;
        const double t3 = t0*u;
        const double t4 = t1*u;
        const double t5 = t0*t1;
        const double t6 = t1*t1;
        const double t7 = 33.8*r;
        const double t8 = t0*t0;
        const double t9 = -t6*t7 - t7*t8;
        const double t10 = 25.8*r;
        const double t11 = t10*t6 + t10*t8;
        const double t12 = t11*t5 + t5*t9 + 8.0*r*t5;
        const double t13 = -4.0*r*t8 + 4.0*r*t6;
        const double t14 = 0.5474*r;
        const double t15 = t0*t14;
        const double t16 = 25.8*t4;
        const double t17 = 1.0948*r;
        const double t18 = 33.8*v;
        const double t19 = -t17 - t18;
        const double t20 = t1*t14;
        const double t21 = 25.8*t3;
        const double t22 = 1.0948*r;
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
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_D_H(const double eta[3], const double p[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        const double p_n1 = p[0];
        const double p_n2 = p[1];
        const double u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1;
        const double t2 = p_n1*t1;
        const double p_n3 = p[2];
        const double v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0;
        const double r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0;
        const double t3 = t1*t1;
        const double t4 = fabs(r);
        const double t5 = fabs(v);
        const double t6 = 0.805*t4 + 36.47287*t5 + 0.88965;
        const double t7 = t0*t0;
        const double t8 = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        const double t9 = t0*t1;
        const double t10 = t8*t9 - t6*t9;
        const double t11 = 3.45*t4 + 0.845*t5 + 7.25;
        const double t12 = -3.95645*t5 - 0.13*t4 - 0.0313;
        out[0] = t3*t6 + t7*t8;
        out[1] = t10;
        out[2] = -t1*t11;
        out[3] = t10;
        out[4] = t3*t8 + t6*t7;
        out[5] = t0*t11;
        out[6] = -t1*t12;
        out[7] = t0*t12;
        out[8] = 0.08*t5 + 0.75*t4 + 1.9;
    }
    if (!cybership2_analysis_finite_(out, 9u)) {
        cybership2_analysis_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_H_body(const double eta[3], const double p_b[3], double out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p_b, 3u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double p_b1 = p_b[0];
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        out[0] = 0.01937984496124031*p_b1*p_b1 + 0.5*p_b2*(-0.011888446729934502*p_b3 + 0.029970871937276104*p_b2) + 0.5*p_b3*(-0.011888446729934502*p_b2 + 0.3670346177126289*p_b3);
    }
    if (!cybership2_analysis_finite_(out, 1u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_H_inertial(const double eta[3], const double p[3], double out[1])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_NONFINITE;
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
        out[0] = 0.01937984496124031*p_b1*p_b1 + 0.5*p_b2*(-0.011888446729934502*p_n3 + 0.029970871937276104*p_b2) + 0.5*p_n3*(-0.011888446729934502*p_b2 + 0.3670346177126289*p_n3);
    }
    if (!cybership2_analysis_finite_(out, 1u)) {
        cybership2_analysis_zero_(out, 1u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        cybership2_analysis_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_analysis_finite_(eta, 3u) || !cybership2_analysis_finite_(p, 3u) || !cybership2_analysis_finite_(tau, 3u)) {
        cybership2_analysis_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double p_n1 = p[0];
        const double t1 = p_n1*t0;
        const double t2 = sin(psi);
        const double p_n2 = p[1];
        const double t3 = p_n2*t2;
        const double u = 0.03875968992248062*t1 + 0.03875968992248062*t3;
        const double t4 = p_n1*t2;
        const double p_n3 = p[2];
        const double v = -0.029970871937276104*t4 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0;
        const double r = 0.011888446729934502*t4 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0;
        const double x_dot = t0*u - t2*v;
        const double y_dot = t0*v + t2*u;
        const double t5 = t2*t2;
        const double t6 = fabs(r);
        const double t7 = fabs(v);
        const double t8 = 0.805*t6 + 36.47287*t7 + 0.88965;
        const double t9 = t0*t0;
        const double t10 = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        const double t11 = t0*t2;
        const double t12 = t10*t11 - t11*t8;
        const double t13 = 33.8*v + 1.0948*r;
        const double t14 = -t13;
        const double t15 = 25.8*u;
        const double t16 = t15 + 3.45*t6 + 0.845*t7 + 7.25;
        const double t17 = t1 + t3;
        const double t18 = -t4 + p_n2*t0;
        const double t19 = t0*t18 + t17*t2;
        const double t20 = t18*t2;
        const double t21 = t0*t17;
        const double t22 = -t15 - 3.95645*t7 - 0.13*t6 - 0.0313;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        const double tau3 = tau[2];
        out[0] = x_dot;
        out[1] = y_dot;
        out[2] = r;
        out[3] = t0*tau1 - r*(t19 + t0*t14 - t16*t2) - t12*y_dot - t2*tau2 - x_dot*(t10*t9 + t5*t8);
        out[4] = t0*tau2 + t2*tau1 - r*(t20 - t21 + t0*t16 + t14*t2) - t12*x_dot - y_dot*(t10*t5 + t8*t9);
        out[5] = tau3 + t17*v - r*(0.08*t7 + 0.75*t6 + 1.9) - t18*u - x_dot*(-t19 + t0*t13 - t2*t22) - y_dot*(t21 - t20 + t0*t22 + t13*t2);
    }
    if (!cybership2_analysis_finite_(out, 6u)) {
        cybership2_analysis_zero_(out, 6u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}
