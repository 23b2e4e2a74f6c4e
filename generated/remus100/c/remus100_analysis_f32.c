/*
 * remus100_analysis_f32.c: remus100 (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: remus100_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "remus100_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void remus100_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static int remus100_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int remus100_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = cosf(psi);
        const float t1 = sinf(psi);
        const float t2 = sinf(theta);
        const float t3 = -t2;
        const float phi = eta[3];
        const float t4 = cosf(phi);
        const float t5 = sinf(phi);
        const float t6 = t0*t5;
        const float t7 = t0*t4;
        const float t8 = t1*t5;
        const float t9 = cth*t5;
        const float t10 = cth*t4;
        out[0] = cth*t0;
        out[1] = cth*t1;
        out[2] = t3;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t2*t6 - t1*t4;
        out[7] = t7 + t2*t8;
        out[8] = t9;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t8 + t2*t7;
        out[13] = -t6 + t1*t2*t4;
        out[14] = t10;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = 1.0f;
        out[22] = 0.0f;
        out[23] = t3;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t4;
        out[29] = t9;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = 0.0f;
        out[34] = -t5;
        out[35] = t10;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        const float theta = eta[4];
        out[0] = -6.2664f*cosf(phi)*cosf(theta);
    }
    if (!remus100_analysis_f32_finite_(out, 1u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = cosf(psi);
        const float t1 = cth*cth;
        const float t2 = 32.7638f*t1;
        const float phi = eta[3];
        const float t3 = sinf(phi);
        const float t4 = sinf(psi);
        const float t5 = t3*t4;
        const float t6 = sinf(theta);
        const float t7 = cosf(phi);
        const float t8 = t0*t7;
        const float t9 = t6*t8;
        const float t10 = t5 + t9;
        const float t11 = 62.1941f*t5;
        const float t12 = t11 + 62.1941f*t9;
        const float t13 = t4*t7;
        const float t14 = t0*t3;
        const float t15 = t14*t6;
        const float t16 = t15 - t13;
        const float t17 = -62.1941f*t13 + 62.1941f*t15;
        const float t18 = t0*t2*t4;
        const float t19 = t5*t6;
        const float t20 = t19 + t8;
        const float t21 = -t14 + t4*t6*t7;
        const float t22 = 32.7638f*cth*t6;
        const float t23 = -t0*t22;
        const float t24 = cth*t7;
        const float t25 = cth*t3;
        const float t26 = -0.63801f*t15 + 0.63801f*t4*t7;
        const float t27 = 0.63801f*t8;
        const float t28 = cth*t27;
        const float t29 = 0.63801f*t1;
        const float t30 = t14*t29;
        const float t31 = -62.1941f*t14 + 62.1941f*t4*t6*t7;
        const float t32 = 62.1941f*t8 + t11*t6;
        const float t33 = -t22*t4;
        const float t34 = -t27 - 0.63801f*t19;
        const float t35 = 0.63801f*cth*t13;
        const float t36 = t29*t5;
        const float t37 = 62.1941f*t24;
        const float t38 = 62.1941f*t25;
        const float t39 = t6*t6;
        const float t40 = t3*t3;
        const float t41 = 62.1941f*t1;
        const float t42 = t7*t7;
        const float t43 = -0.63801f*t25;
        const float t44 = 0.63801f*t6;
        const float t45 = -t44*t7;
        const float t46 = -0.1653923f*t6;
        const float t47 = 0.0127602f*t25*t7;
        out[0] = t10*t12 + t16*t17 + t2*t0*t0;
        out[1] = t18 + t12*t21 + t17*t20;
        out[2] = t23 + t12*t24 + t17*t25;
        out[3] = t26;
        out[4] = t28;
        out[5] = t30 - t26*t6;
        out[6] = t18 + t10*t31 + t16*t32;
        out[7] = t2*t4*t4 + t20*t32 + t21*t31;
        out[8] = t33 + t24*t31 + t25*t32;
        out[9] = t34;
        out[10] = t35;
        out[11] = t36 - t34*t6;
        out[12] = t23 + t10*t37 + t16*t38;
        out[13] = t33 + t20*t38 + t21*t37;
        out[14] = 32.7638f*t39 + t40*t41 + t41*t42;
        out[15] = t43;
        out[16] = t45;
        out[17] = 0.0f;
        out[18] = t26;
        out[19] = t34;
        out[20] = t43;
        out[21] = 0.1653923f;
        out[22] = 0.0f;
        out[23] = t46;
        out[24] = t28;
        out[25] = t35;
        out[26] = t45;
        out[27] = 0.0f;
        out[28] = 7.81459f*t40 + 7.82735f*t42;
        out[29] = t47;
        out[30] = t30 + t16*t44;
        out[31] = t36 + t20*t44;
        out[32] = 0.0f;
        out[33] = t46;
        out[34] = t47;
        out[35] = 0.1653923f*t39 + 7.81459f*t1*t42 + 7.82735f*t1*t40;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = sinf(psi);
        const float psi_dot = eta_dot[5];
        const float t1 = cth*psi_dot;
        const float t2 = cosf(psi);
        const float t3 = sinf(theta);
        const float theta_dot = eta_dot[4];
        const float t4 = t3*theta_dot;
        const float t5 = -t0*t1 - t2*t4;
        const float t6 = cth*t2;
        const float phi = eta[3];
        const float t7 = sinf(phi);
        const float t8 = t0*t7;
        const float t9 = cosf(phi);
        const float t10 = t2*t9;
        const float t11 = t10*t3;
        const float t12 = 62.1941f*t11 + 62.1941f*t8;
        const float t13 = cth*theta_dot;
        const float t14 = t2*t7;
        const float t15 = t14*t3;
        const float t16 = t15 - t0*t9;
        const float t17 = t0*t9;
        const float t18 = t14 - t17*t3;
        const float phi_dot = eta_dot[3];
        const float t19 = psi_dot*t18 + t10*t13 - phi_dot*t16;
        const float t20 = -62.1941f*t17 + 62.1941f*t15;
        const float t21 = t13*t14;
        const float t22 = t11 + t8;
        const float t23 = phi_dot*t22;
        const float t24 = t3*t8;
        const float t25 = -t10 - t24;
        const float t26 = psi_dot*t25;
        const float t27 = t21 + t23 + t26;
        const float t28 = t1*t2 - t0*t4;
        const float t29 = cth*t5;
        const float t30 = 32.7638f*t0;
        const float t31 = phi_dot*t25 + psi_dot*t22 + t13*t17;
        const float t32 = -62.1941f*t14 + 62.1941f*t0*t3*t9;
        const float t33 = 62.1941f*t10 + 62.1941f*t24;
        const float t34 = t13*t8;
        const float t35 = -phi_dot*t18;
        const float t36 = psi_dot*t16;
        const float t37 = t34 + t35 + t36;
        const float t38 = t12*t31 + t19*t32 + t20*t37 + t27*t33 + t29*t30 + 32.7638f*t28*t6;
        const float t39 = theta_dot*cth*cth;
        const float t40 = 32.7638f*t3;
        const float t41 = cth*phi_dot;
        const float t42 = t41*t9;
        const float t43 = t42 - t4*t7;
        const float t44 = -t4*t9 - t41*t7;
        const float t45 = 62.1941f*cth;
        const float t46 = t45*t7;
        const float t47 = t45*t9;
        const float t48 = t12*t44 + t19*t47 + t20*t43 + t27*t46 - t40*t5 - 32.7638f*t2*t39;
        const float t49 = -0.63801f*t21 - 0.63801f*t23 - 0.63801f*t26;
        const float t50 = 0.63801f*t41;
        const float t51 = -t14*t50 + 0.63801f*t5*t9;
        const float t52 = 0.63801f*t43;
        const float t53 = 0.63801f*t7;
        const float t54 = 0.63801f*t3;
        const float t55 = t27*t54 + t29*t53 + t52*t6 - t13*(-0.63801f*t15 + 0.63801f*t0*t9);
        const float t56 = cth*t0;
        const float t57 = t31*t47 + t32*t44 + t33*t43 + t37*t46 - t28*t40 - t30*t39;
        const float t58 = -0.63801f*t34 - 0.63801f*t35 - 0.63801f*t36;
        const float t59 = -t50*t8 + 0.63801f*t28*t9;
        const float t60 = t37*t54 + t52*t56 - t13*(-0.63801f*t10 - 0.63801f*t24) + cth*t28*t53;
        const float t61 = cth*t4;
        const float t62 = 124.3882f*cth;
        const float t63 = t43*t7;
        const float t64 = t44*t9;
        const float t65 = -0.63801f*t42 + 0.63801f*t3*t7*theta_dot;
        const float t66 = -0.63801f*t13*t9 + 0.63801f*phi_dot*t3*t7;
        const float t67 = -0.1653923f*t13;
        const float t68 = -7.82735f*t41*t7*t7 - 7.81459f*t41*t9*t9 - 7.81459f*t44*t7 + 7.82735f*t43*t9;
        out[0] = 2.0f*t12*t19 + 2.0f*t20*t27 + 65.5276f*t5*t6;
        out[1] = t38;
        out[2] = t48;
        out[3] = t49;
        out[4] = t51;
        out[5] = t55;
        out[6] = t38;
        out[7] = 2.0f*t31*t32 + 2.0f*t33*t37 + 65.5276f*t28*t56;
        out[8] = t57;
        out[9] = t58;
        out[10] = t59;
        out[11] = t60;
        out[12] = t48;
        out[13] = t57;
        out[14] = 65.5276f*t61 + t62*t63 + t62*t64;
        out[15] = t65;
        out[16] = t66;
        out[17] = 0.0f;
        out[18] = t49;
        out[19] = t58;
        out[20] = t65;
        out[21] = 0.0f;
        out[22] = 0.0f;
        out[23] = t67;
        out[24] = t51;
        out[25] = t59;
        out[26] = t66;
        out[27] = 0.0f;
        out[28] = -0.0255204f*phi_dot*t7*t9;
        out[29] = t68;
        out[30] = t55;
        out[31] = t60;
        out[32] = 0.0f;
        out[33] = t67;
        out[34] = t68;
        out[35] = 0.3307846f*t61 + 15.62918f*cth*t64 + 15.6547f*cth*t63;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = cth*t1;
        const float t3 = sinf(psi);
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float phi = eta[3];
        const float t5 = sinf(phi);
        const float t6 = cth*z_dot;
        const float t7 = cosf(phi);
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t0*t9;
        const float t11 = t10 + t8;
        const float t12 = t3*t7;
        const float t13 = t1*t5;
        const float t14 = t0*t13;
        const float t15 = t14 - t12;
        const float v = t11*y_dot + t15*x_dot + t5*t6;
        const float t16 = t0*t8;
        const float t17 = t16 + t9;
        const float t18 = t13 - t0*t3*t7;
        const float t19 = -t18;
        const float w = t17*x_dot + t19*y_dot + t6*t7;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float theta_dot = eta_dot[4];
        const float t20 = t7*theta_dot;
        const float t21 = cth*psi_dot;
        const float q = t20 + t21*t5;
        const float t22 = t5*theta_dot;
        const float r = -t22 + t21*t7;
        const float t23 = cth*theta_dot;
        const float t24 = t0*theta_dot;
        const float t25 = psi_dot*t2 - t24*t3;
        const float t26 = 32.7638f*t4;
        const float t27 = -psi_dot*t4 - t1*t24;
        const float t28 = 32.7638f*t2;
        const float t29 = -t25*t26 - t27*t28 - 32.7638f*t0*t23;
        const float t30 = cth*cth;
        const float t31 = -62.1941f*t13 + 62.1941f*t0*t3*t7;
        const float t32 = 62.1941f*t16 + 62.1941f*t9;
        const float t33 = -t25*t31 - t27*t32 + 62.1941f*t30*t7*theta_dot;
        const float t34 = 62.1941f*t10 + 62.1941f*t8;
        const float t35 = -62.1941f*t12 + 62.1941f*t14;
        const float t36 = -t25*t34 - t27*t35 + 62.1941f*t30*t5*theta_dot;
        const float t37 = t15*t36 + t17*t33 + t2*t29;
        const float t38 = cth*phi_dot;
        const float t39 = t0*t22;
        const float t40 = -t39 + t38*t7;
        const float t41 = phi_dot*t19 + psi_dot*t15 + t23*t9;
        const float t42 = -t11;
        const float t43 = phi_dot*t17 + psi_dot*t42 + t13*t23;
        const float t44 = -t26*t41 - t28*t43 + 32.7638f*t0*t40;
        const float t45 = cth*t7;
        const float t46 = 62.1941f*t40;
        const float t47 = -t31*t41 - t32*t43 - t45*t46;
        const float t48 = cth*t5;
        const float t49 = -t34*t41 - t35*t43 - t46*t48;
        const float t50 = t15*t49 + t17*t47 + t2*t44;
        const float t51 = -t0*t20 - t38*t5;
        const float t52 = phi_dot*t42 + psi_dot*t17 + t12*t23;
        const float t53 = psi_dot*t18 + t23*t8 - phi_dot*t15;
        const float t54 = -t26*t52 - t28*t53 + 32.7638f*t0*t51;
        const float t55 = 62.1941f*t51;
        const float t56 = -t31*t52 - t32*t53 - t45*t55;
        const float t57 = -t34*t52 - t35*t53 - t48*t55;
        const float t58 = t15*t57 + t17*t56 + t2*t54;
        const float t59 = 62.1941f*w;
        const float t60 = 0.63801f*p;
        const float t61 = 62.1941f*v;
        const float t62 = t61 - t60;
        const float t63 = t17*t62 - t15*t59;
        const float t64 = t7*t7;
        const float t65 = 1.0f/cth;
        const float t66 = phi_dot*t65;
        const float t67 = t5*t66;
        const float t68 = 1.0f/t30;
        const float t69 = -t67 + t0*t68*t7*theta_dot;
        const float t70 = 0.63801f*t48;
        const float t71 = t61 - t60;
        const float t72 = -t71 - t69*t70 + 0.63801f*phi_dot*t64;
        const float t73 = 0.63801f*t0;
        const float t74 = t68*t0*t0 + 1.0f;
        const float t75 = 0.63801f*t74;
        const float t76 = 0.63801f*q + 32.7638f*u;
        const float t77 = t76 + t20*t75 - t67*t73 - t69*t73;
        const float t78 = t15*t77 + t2*t72;
        const float t79 = -t76;
        const float t80 = t5*t7;
        const float t81 = t66*t7;
        const float t82 = t81 + t39*t68;
        const float t83 = t59 - t70*t82 + 0.63801f*phi_dot*t80;
        const float t84 = t22*t75 + t73*t81 - t73*t82;
        const float t85 = t15*t84 + t17*t79 + t2*t83;
        const float t86 = t11*t36 + t19*t33 + t29*t4;
        const float t87 = t11*t49 + t19*t47 + t4*t44;
        const float t88 = t11*t57 + t19*t56 + t4*t54;
        const float t89 = t19*t62 - t11*t59;
        const float t90 = t11*t77 + t4*t72;
        const float t91 = t11*t84 + t19*t79 + t4*t83;
        const float t92 = t33*t45 + t36*t48 - t0*t29;
        const float t93 = t45*t47 + t48*t49 - t0*t44;
        const float t94 = t45*t56 + t48*t57 - t0*t54;
        const float t95 = -t48*t59 + cth*t62*t7;
        const float t96 = t48*t77 - t0*t72;
        const float t97 = t45*t79;
        const float t98 = t97 + t48*t84 - t0*t83;
        const float t99 = -0.63801f*t10 - 0.63801f*t8;
        const float t100 = -0.63801f*t14 + 0.63801f*t3*t7;
        const float t101 = -t100*t27 - t25*t99 - 0.63801f*t22*t30;
        const float t102 = t59 + t40*t70 - t100*t43 - t41*t99;
        const float t103 = -t71 - t100*t53 - t52*t99 + 0.63801f*cth*t5*t51;
        const float t104 = -t0*t101;
        const float t105 = 7.81459f*r;
        const float t106 = 0.1653923f*t0;
        const float t107 = 0.1653923f*t74;
        const float t108 = t105 + t106*t82 - t106*t81 - t107*t22;
        const float t109 = 0.63801f*u + 7.82735f*q;
        const float t110 = -t109 - t107*t20 + 0.1653923f*t0*t69 + 0.1653923f*phi_dot*t0*t5*t65;
        const float t111 = 0.63801f*t4;
        const float t112 = 0.63801f*t2;
        const float t113 = -t59 - t111*t25 - t112*t27 - 0.63801f*cth*t24;
        const float t114 = t113*t7 - t5*t62;
        const float t115 = t76 + t51*t73 - t111*t52 - t112*t53;
        const float t116 = t115*t7;
        const float t117 = -t111*t41 - t112*t43 + 0.63801f*t0*t40;
        const float t118 = t117*t7 - t5*t79;
        const float t119 = -t105*t7 - t109*t5;
        const float t120 = 7.82735f*t48;
        const float t121 = -t120*t82 + 7.82735f*phi_dot*t5*t7;
        const float t122 = 0.1653923f*p;
        const float t123 = 0.63801f*v;
        const float t124 = 7.81459f*phi_dot;
        const float t125 = 7.81459f*t45;
        const float t126 = t123 - t122 - t124*t5*t5 - t125*t82;
        const float t127 = t121*t7 - t126*t5;
        const float t128 = -t124*t80 - t125*t69;
        const float t129 = t122 - t123 - t120*t69 + 7.82735f*phi_dot*t64;
        const float t130 = t129*t7 - t128*t5;
        const float t131 = t104 + t113*t48 + t45*t62;
        const float t132 = t115*t48 - t0*t103;
        const float t133 = t97 + t117*t48 - t0*t102;
        const float t134 = -t105*t48 + cth*t109*t7;
        const float t135 = t121*t48 + t126*t45 - t0*t108;
        const float t136 = t128*t45 + t129*t48 - t0*t110;
        out[0] = t15*t50 + t17*t58 + t2*t37;
        out[1] = t11*t50 + t19*t58 + t37*t4;
        out[2] = t45*t58 + t48*t50 - t0*t37;
        out[3] = t63;
        out[4] = t7*t85 - t5*t78;
        out[5] = t45*t78 + t48*t85 - t0*t63;
        out[6] = t15*t87 + t17*t88 + t2*t86;
        out[7] = t11*t87 + t19*t88 + t4*t86;
        out[8] = t45*t88 + t48*t87 - t0*t86;
        out[9] = t89;
        out[10] = t7*t91 - t5*t90;
        out[11] = t45*t90 + t48*t91 - t0*t89;
        out[12] = t15*t93 + t17*t94 + t2*t92;
        out[13] = t11*t93 + t19*t94 + t4*t92;
        out[14] = t45*t94 + t48*t93 - t0*t92;
        out[15] = t95;
        out[16] = t7*t98 - t5*t96;
        out[17] = t45*t96 + t48*t98 - t0*t95;
        out[18] = t101*t2 + t102*t15 + t103*t17;
        out[19] = t101*t4 + t102*t11 + t103*t19;
        out[20] = t104 + t102*t48 + t103*t45;
        out[21] = 0.0f;
        out[22] = t108*t7 - t110*t5;
        out[23] = t108*t48 + t110*t45;
        out[24] = t114*t2 + t116*t17 + t118*t15;
        out[25] = t11*t118 + t114*t4 + t116*t19;
        out[26] = t118*t48 - t0*t114 + cth*t115*t64;
        out[27] = t119;
        out[28] = t127*t7 - t130*t5;
        out[29] = t127*t48 + t130*t45 - t0*t119;
        out[30] = t131*t2 + t132*t17 + t133*t15;
        out[31] = t11*t133 + t131*t4 + t132*t19;
        out[32] = t132*t45 + t133*t48 - t0*t131;
        out[33] = t134;
        out[34] = t135*t7 - t136*t5;
        out[35] = t135*t48 + t136*t45 - t0*t134;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = cth*t1;
        const float t3 = sinf(psi);
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float phi = eta[3];
        const float t5 = sinf(phi);
        const float t6 = cth*z_dot;
        const float t7 = cosf(phi);
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t8 + t0*t9;
        const float t11 = t1*t5;
        const float t12 = t0*t11 - t3*t7;
        const float v = t10*y_dot + t12*x_dot + t5*t6;
        const float t13 = t9 + t0*t8;
        const float t14 = -t11 + t0*t3*t7;
        const float w = t13*x_dot + t14*y_dot + t6*t7;
        const float psi_dot = eta_dot[5];
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = 6.22676f*fabsf(u) + 1.63819f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 130.851f*fabsf(w) + 3.10971f;
        const float t20 = 130.851f*fabsf(v) + 3.10971f;
        const float t21 = t13*t19;
        const float t22 = t12*t20;
        const float t23 = t10*t22 + t14*t21 + t1*t18*t3;
        const float t24 = t0*t16;
        const float t25 = cth*t7;
        const float t26 = cth*t5;
        const float t27 = t21*t25 + t22*t26 - t2*t24;
        const float t28 = -t24*t4 + t10*t20*t26 + t14*t19*t25;
        const float t29 = t0*t0;
        const float t30 = t5*t5;
        const float t31 = t17*t30;
        const float t32 = t7*t7;
        const float t33 = t17*t32;
        const float t34 = -0.610826f*t0;
        const float t35 = 19.3012f*fabsf(q) + 11.2056f;
        const float t36 = 19.3012f*fabsf(r) + 7.81459f;
        const float t37 = t26*t7;
        const float t38 = t35*t37 - t36*t37;
        out[0] = t18*t1*t1 + t19*t13*t13 + t20*t12*t12;
        out[1] = t23;
        out[2] = t27;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t23;
        out[7] = t18*t3*t3 + t19*t14*t14 + t20*t10*t10;
        out[8] = t28;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t27;
        out[13] = t28;
        out[14] = t16*t29 + t19*t33 + t20*t31;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = 0.610826f;
        out[22] = 0.0f;
        out[23] = t34;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t30*t36 + t32*t35;
        out[29] = t38;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t34;
        out[34] = t38;
        out[35] = 0.610826f*t29 + t31*t35 + t33*t36;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL) {
        remus100_analysis_f32_zero_(out, 6u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u)) {
        remus100_analysis_f32_zero_(out, 6u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 6u);
            return REMUS100_ERR_SINGULAR;
        }
        const float phi = eta[3];
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = 6.2664f*cth*sinf(phi);
        out[4] = 6.2664f*cosf(phi)*sinf(theta);
        out[5] = 0.0f;
    }
    if (!remus100_analysis_f32_finite_(out, 6u)) {
        remus100_analysis_f32_zero_(out, 6u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float phi = eta[3];
        const float t0 = sinf(phi);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = t0*t1;
        const float t3 = 0.319005f*t2;
        const float theta_dot = eta_dot[4];
        const float t4 = cth*theta_dot;
        const float t5 = t3*t4;
        const float t6 = sinf(psi);
        const float t7 = t0*t6;
        const float t8 = 0.63801f*t7;
        const float t9 = sinf(theta);
        const float t10 = cosf(phi);
        const float t11 = t1*t10;
        const float t12 = t11*t9;
        const float t13 = t8 + 0.63801f*t12;
        const float t14 = -t13;
        const float phi_dot = eta_dot[3];
        const float t15 = 0.5f*phi_dot;
        const float t16 = cth*cth;
        const float t17 = 0.63801f*t11;
        const float t18 = t16*t17;
        const float t19 = t14*t9;
        const float psi_dot = eta_dot[5];
        const float t20 = 0.5f*psi_dot;
        const float t21 = t10*t6;
        const float t22 = 62.1941f*t21;
        const float t23 = t2*t9;
        const float t24 = -t22 + 62.1941f*t23;
        const float t25 = -t24;
        const float t26 = cth*t10;
        const float t27 = t24*t26 + t25*t26;
        const float z_dot = eta_dot[2];
        const float t28 = 0.5f*z_dot;
        const float t29 = t12 + t7;
        const float t30 = t23 - t10*t6;
        const float t31 = -t30;
        const float t32 = 62.1941f*t7;
        const float t33 = t32 + 62.1941f*t12;
        const float t34 = t24*t29 + t25*t29 + t30*t33 + t31*t33;
        const float x_dot = eta_dot[0];
        const float t35 = 0.5f*x_dot;
        const float t36 = t11 + t7*t9;
        const float t37 = t2 - t10*t6*t9;
        const float t38 = -t37;
        const float t39 = -t36;
        const float t40 = t24*t38 + t25*t38 + t33*t36 + t33*t39;
        const float y_dot = eta_dot[1];
        const float t41 = 0.5f*y_dot;
        const float t42 = cth*phi_dot;
        const float t43 = t3*t42;
        const float t44 = 0.319005f*theta_dot;
        const float t45 = t12*t44;
        const float t46 = 0.63801f*cth;
        const float t47 = t23*t46;
        const float t48 = 0.63801f*t21;
        const float t49 = -t48 + 0.63801f*t23;
        const float t50 = -t49;
        const float t51 = t47 + cth*t50;
        const float t52 = t0*t9;
        const float t53 = t10*t9;
        const float t54 = 32.7638f*t1;
        const float t55 = t9*t9;
        const float t56 = t10*t10;
        const float t57 = t1*t16;
        const float t58 = 62.1941f*t57;
        const float t59 = t0*t0;
        const float t60 = t54*t55 + t56*t58 + t58*t59 - t16*t54;
        const float t61 = t60 - t24*t52 - t33*t53;
        const float t62 = t1*t1;
        const float t63 = cth*t9;
        const float t64 = 65.5276f*t63;
        const float t65 = 62.1941f*t11;
        const float t66 = cth*t65;
        const float t67 = cth*t33;
        const float t68 = 62.1941f*t2;
        const float t69 = cth*t68;
        const float t70 = cth*t24;
        const float t71 = t11*t67 + t2*t70 + t29*t66 + t30*t69 - t62*t64;
        const float t72 = -t1*t6*t64;
        const float t73 = t72 + t21*t67 + t36*t69 + t38*t66 + t7*t70;
        const float t74 = 0.319005f*t4;
        const float t75 = t21*t74;
        const float t76 = t8*t9;
        const float t77 = t17 + t76;
        const float t78 = t16*t8;
        const float t79 = 32.7638f*t6;
        const float t80 = t63*t79;
        const float t81 = t68 - t22*t9;
        const float t82 = t65 + t32*t9;
        const float t83 = -t82;
        const float t84 = cth*t0;
        const float t85 = t80 + t26*t81 + t83*t84;
        const float t86 = 65.5276f*t57*t6;
        const float t87 = -t86 + t24*t39 + t29*t81 + t30*t83 + t33*t37;
        const float t88 = t6*t6;
        const float t89 = 32.7638f*t16;
        const float t90 = t24*t30 + t29*t33 + t62*t89 - t88*t89;
        const float t91 = t90 + t36*t83 + t38*t81;
        const float t92 = t7*t74;
        const float t93 = 0.63801f*t2;
        const float t94 = t21*t9;
        const float t95 = t93 - 0.63801f*t94;
        const float t96 = t16*t48;
        const float t97 = t96 - t9*t95;
        const float t98 = t26*t82 + t26*t83;
        const float t99 = -t81;
        const float t100 = t29*t82 + t29*t83 + t30*t99 + t31*t99;
        const float t101 = t36*t99 + t38*t82 + t38*t83 + t39*t99;
        const float t102 = 0.319005f*t42*t7;
        const float t103 = t44*t94;
        const float t104 = t63*t8;
        const float t105 = -t77;
        const float t106 = t104 + cth*t105;
        const float t107 = 62.1941f*t16*t6;
        const float t108 = t107*t56 + t107*t59 + t55*t79 - t6*t89;
        const float t109 = t108 - t52*t82 - t53*t99;
        const float t110 = cth*t22;
        const float t111 = cth*t99;
        const float t112 = cth*t82;
        const float t113 = cth*t32;
        const float t114 = t72 + t11*t111 + t110*t29 + t112*t2 + t113*t30;
        const float t115 = t110*t38 + t111*t21 + t112*t7 + t113*t36 - t64*t88;
        const float t116 = t11*t74;
        const float t117 = t16*t93;
        const float t118 = -t54*t63;
        const float t119 = t118 + t24*t84 + t26*t33;
        const float t120 = t86 + t24*t36 + t29*t99 + t30*t82 + t33*t38;
        const float t121 = t90 + t37*t99 + t39*t82;
        const float t122 = 0.319005f*t26;
        const float t123 = phi_dot*t122;
        const float t124 = 0.319005f*t52;
        const float t125 = t124*theta_dot;
        const float t126 = 62.1941f*t26;
        const float t127 = t126*t30 + t126*t31;
        const float t128 = t126*t36 + t126*t39;
        const float t129 = t122*theta_dot;
        const float t130 = phi_dot*t124;
        const float t131 = 124.3882f*t63;
        const float t132 = t131*t56 + t131*t59 - 65.5276f*cth*t9;
        const float t133 = 62.1941f*t53;
        const float t134 = 62.1941f*t52;
        const float t135 = t60 - t133*t29 - t134*t30;
        const float t136 = t108 - t133*t38 - t134*t36;
        const float t137 = 62.1941f*t84;
        const float t138 = t118 + t126*t29 + t137*t30;
        const float t139 = t80 + t126*t37 + t137*t39;
        const float t140 = 0.63801f*t9;
        const float t141 = t18 + t140*t29;
        const float t142 = t96 + t140*t38;
        const float t143 = t10*theta_dot;
        const float t144 = 0.0127602f*t0;
        const float t145 = t143*t144;
        const float t146 = 0.0127602f*cth;
        const float t147 = t146*t59;
        const float t148 = t146*t56;
        const float t149 = t148 - t147 + 0.1653923f*cth;
        const float t150 = psi_dot*t10*t144*t16;
        const float t151 = t147 - t148;
        const float t152 = 0.5f*theta_dot;
        const float t153 = -t47 + t30*t46;
        const float t154 = t36*t46;
        const float t155 = 0.08269615f*t42;
        const float t156 = 0.0063801f*t143*t52;
        const float t157 = -0.3307846f*t63 + 15.62918f*t56*t63 + 15.6547f*t59*t63;
        const float t158 = cth*t48;
        const float t159 = cth*t17;
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = -t5 + t14*t15 + t20*(t18 - t19) + t27*t28 + t34*t35 + t40*t41;
        out[4] = -t43 - t45 + t28*t61 + t35*t71 + t41*t73 - t20*t51;
        out[5] = -t75 + t15*t77 + t20*(-t78 - t77*t9) + t28*t85 + t35*t87 + t41*t91;
        out[6] = 0.0f;
        out[7] = 0.0f;
        out[8] = 0.0f;
        out[9] = -t92 + t100*t35 + t101*t41 + t15*t95 + t20*t97 + t28*t98;
        out[10] = -t102 - t103 + t109*t28 + t114*t35 + t115*t41 - t106*t20;
        out[11] = t116 + t119*t28 + t120*t41 + t121*t35 + t15*t50 + t20*(t117 - t50*t9);
        out[12] = 0.0f;
        out[13] = 0.0f;
        out[14] = 0.0f;
        out[15] = t125 - t123 + t127*t35 + t128*t41;
        out[16] = t130 - t129 + t135*t35 + t136*t41 - t132*t28;
        out[17] = t138*t41 + t139*t35;
        out[18] = t5 + t13*t15 - t100*t41 - t127*t28 - t141*t20 - t34*t35;
        out[19] = t92 - t101*t41 - t128*t28 - t142*t20 - t15*t95 - t35*t40;
        out[20] = t123 - t125 - t27*t35 - t41*t98;
        out[21] = 0.0f;
        out[22] = t145 - t149*t20;
        out[23] = -t150 + t151*t152 + t35*(t19 + t77 - t18) + t41*(-t49 - t97);
        out[24] = t43 + t45 - t114*t41 - t135*t28 - t153*t20 - t35*t71;
        out[25] = t102 + t103 + t20*(t104 - t154) - t115*t41 - t136*t28 - t35*t73;
        out[26] = t129 - t130 + t132*t28 - t109*t41 - t35*t61;
        out[27] = -t145 + t149*t20;
        out[28] = 0.0f;
        out[29] = t155 + t156 + t157*t20 + t35*(t51 - t158) + t41*(t106 + t159);
        out[30] = t75 + t105*t15 + t20*(t78 - t140*t39) - t121*t41 - t139*t28 - t35*t87;
        out[31] = -t116 + t15*t49 + t20*(-t117 - t140*t30) - t120*t41 - t138*t28 - t35*t91;
        out[32] = -t119*t41 - t35*t85;
        out[33] = t150 + t35*(t141 - t17 - t76) + t41*(t142 + t49) - t151*t152;
        out[34] = -t155 - t156 + t35*(t153 + t158) + t41*(t154 - t104 - t159) - t157*t20;
        out[35] = 0.0f;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(eta_dot, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = cth*t1;
        const float t3 = sinf(psi);
        const float t4 = cth*t3;
        const float x_dot = eta_dot[0];
        const float y_dot = eta_dot[1];
        const float z_dot = eta_dot[2];
        const float u = t2*x_dot + t4*y_dot - t0*z_dot;
        const float phi = eta[3];
        const float t5 = sinf(phi);
        const float t6 = cth*z_dot;
        const float t7 = cosf(phi);
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t0*t9;
        const float t11 = t10 + t8;
        const float t12 = t3*t7;
        const float t13 = t1*t5;
        const float t14 = t0*t13;
        const float t15 = t14 - t12;
        const float v = t11*y_dot + t15*x_dot + t5*t6;
        const float t16 = t0*t8;
        const float t17 = t16 + t9;
        const float t18 = t13 - t0*t3*t7;
        const float t19 = -t18;
        const float w = t17*x_dot + t19*y_dot + t6*t7;
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float theta_dot = eta_dot[4];
        const float t20 = t7*theta_dot;
        const float t21 = cth*psi_dot;
        const float q = t20 + t21*t5;
        const float t22 = t5*theta_dot;
        const float r = -t22 + t21*t7;
        const float t23 = t0*theta_dot;
        const float t24 = psi_dot*t2 - t23*t3;
        const float t25 = -psi_dot*t4 - t1*t23;
        const float t26 = 62.1941f*t16 + 62.1941f*t9;
        const float t27 = cth*theta_dot;
        const float t28 = -t11;
        const float t29 = phi_dot*t28 + psi_dot*t17 + t12*t27;
        const float t30 = psi_dot*t18 + t27*t8 - phi_dot*t15;
        const float t31 = -62.1941f*t13 + 62.1941f*t0*t3*t7;
        const float t32 = t13*t27;
        const float t33 = phi_dot*t17;
        const float t34 = psi_dot*t28;
        const float t35 = t32 + t33 + t34;
        const float t36 = 62.1941f*t10 + 62.1941f*t8;
        const float t37 = -62.1941f*t12 + 62.1941f*t14;
        const float t38 = t27*t9;
        const float t39 = phi_dot*t19;
        const float t40 = psi_dot*t15;
        const float t41 = t38 + t39 + t40;
        const float t42 = 0.5f*t30*t31 + 0.5f*t35*t36 - 0.5f*t26*t29 - 0.5f*t37*t41 + 16.3819f*t25*t4 - 16.3819f*cth*t1*t24;
        const float t43 = cth*cth;
        const float t44 = 16.3819f*t43*theta_dot;
        const float t45 = cth*phi_dot;
        const float t46 = t45*t7;
        const float t47 = t0*t22;
        const float t48 = t46 - t47;
        const float t49 = -t0*t20 - t45*t5;
        const float t50 = cth*t5;
        const float t51 = 31.09705f*t50;
        const float t52 = cth*t7;
        const float t53 = 31.09705f*t52;
        const float t54 = t1*t44 + t30*t53 + t35*t51 - 16.3819f*t0*t25 - 0.5f*t26*t49 - 0.5f*t37*t48;
        const float t55 = -62.1941f*v + 0.63801f*p;
        const float t56 = -t55;
        const float t57 = 62.1941f*w;
        const float t58 = t15*t57;
        const float t59 = -t58 + 0.319005f*t32 + 0.319005f*t33 + 0.319005f*t34;
        const float t60 = 0.63801f*q + 32.7638f*u;
        const float t61 = t15*t60 + t2*t55;
        const float t62 = -t60;
        const float t63 = t17*t62 + t2*t57;
        const float t64 = 0.319005f*t7;
        const float t65 = 0.319005f*t45;
        const float t66 = t13*t65 + t25*t64;
        const float t67 = 0.319005f*t0;
        const float t68 = 0.5f*t27;
        const float t69 = 0.319005f*t48;
        const float t70 = 0.319005f*t50;
        const float t71 = t25*t70 + t35*t67 + t68*(-0.63801f*t14 + 0.63801f*t3*t7) - t2*t69;
        const float t72 = t29*t53 + t3*t44 + t41*t51 - 16.3819f*t0*t24 - 0.5f*t31*t49 - 0.5f*t36*t48;
        const float t73 = t11*t57;
        const float t74 = -t73 + 0.319005f*t38 + 0.319005f*t39 + 0.319005f*t40;
        const float t75 = t11*t60 + t4*t55;
        const float t76 = t19*t62 + t4*t57;
        const float t77 = t24*t64 + t65*t9;
        const float t78 = t24*t70 + t41*t67 + t68*(-0.63801f*t10 - 0.63801f*t8) - t4*t69;
        const float t79 = 0.319005f*t46;
        const float t80 = t50*t57;
        const float t81 = 0.319005f*t47;
        const float t82 = t52*t62 - t0*t57;
        const float t83 = t50*t60 - t0*t55;
        const float t84 = 0.319005f*cth*t20 + phi_dot*t5*t67;
        const float t85 = 0.63801f*t0*t48;
        const float t86 = 0.63801f*t22*t43;
        const float t87 = -t80 + cth*t56*t7;
        const float t88 = t50*t82 + t52*t83 - t0*t87;
        const float t89 = 7.81459f*r;
        const float t90 = t7*t89;
        const float t91 = 0.63801f*u + 7.82735f*q;
        const float t92 = -t91;
        const float t93 = 0.08269615f*t27;
        const float t94 = t50*t89;
        const float t95 = -t5*t56 - t57*t7;
        const float t96 = t60*t7;
        const float t97 = t5*t62;
        const float t98 = t5*t5;
        const float t99 = cth*t98;
        const float t100 = t7*t7;
        const float t101 = -t90 - t5*t91;
        const float t102 = -0.63801f*v + 0.1653923f*p;
        const float t103 = -t102;
        const float t104 = t5*t7;
        const float t105 = -3.907295f*t49*t5 + 3.907295f*t100*t45 + 3.913675f*t45*t98 + 3.913675f*t48*t7;
        const float t106 = t102*t50 - t0*t92;
        const float t107 = t103*t52 - t0*t89;
        out[0] = 0.0f;
        out[1] = -t42;
        out[2] = -t54;
        out[3] = t59 + t17*t56;
        out[4] = -t66 + t63*t7 - t5*t61;
        out[5] = -t71 - t0*(-t58 + t17*t56) + cth*t5*t63 + cth*t61*t7;
        out[6] = t42;
        out[7] = 0.0f;
        out[8] = -t72;
        out[9] = t74 + t19*t56;
        out[10] = -t77 + t7*t76 - t5*t75;
        out[11] = -t78 - t0*(-t73 + t19*t56) + cth*t5*t76 + cth*t7*t75;
        out[12] = t54;
        out[13] = t72;
        out[14] = 0.0f;
        out[15] = t79 - t80 - t81 + t52*t56;
        out[16] = t84 + t7*t82 - t5*t83;
        out[17] = t86 + t88 - t85;
        out[18] = -t59 + t17*t55;
        out[19] = -t74 + t19*t55;
        out[20] = t80 + t81 - t79 + t52*t55;
        out[21] = 0.0f;
        out[22] = t90 - t5*t92;
        out[23] = t94 - t93 + t52*t92;
        out[24] = t66 + t17*t96 + t2*t95 - t15*t97;
        out[25] = t77 + t19*t96 + t4*t95 - t11*t97;
        out[26] = -t84 - t0*t95 - t62*t99 + cth*t100*t60;
        out[27] = t101;
        out[28] = -t102*t104 - t103*t104;
        out[29] = t105 - t0*t101 - t103*t99 + cth*t100*t102;
        out[30] = t71 + t15*t82 + t17*t83 + t2*t87;
        out[31] = t78 + t11*t82 + t19*t83 + t4*t87;
        out[32] = t85 + t88 - t86;
        out[33] = t93 - t94 + t52*t91;
        out[34] = -t105 + t107*t7 - t106*t5;
        out[35] = t106*t52 + t107*t50 - t0*(-t94 + cth*t7*t91);
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = cosf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float psi = eta[5];
        const float t4 = cosf(psi);
        const float t5 = sinf(psi);
        const float t6 = sinf(phi);
        const float t7 = 1.0f/cth;
        const float t8 = t6*t7;
        const float p_n6 = p[5];
        const float t9 = p_n6*t8;
        const float p_n4 = p[3];
        const float t10 = p_n4*t0;
        const float t11 = t10*t8;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = -0.03057001f*t1 - 0.002491772f*t11 - 0.002491772f*t3 - 0.002491772f*t9 + 0.03057001f*cth*p_n1*t4 + 0.03057001f*cth*p_n2*t5;
        const float t12 = cth*t6;
        const float t13 = p_n3*t12;
        const float t14 = t2*t4;
        const float t15 = t5*t6;
        const float t16 = t14 + t0*t15;
        const float t17 = p_n2*t16;
        const float t18 = t2*t5;
        const float t19 = t4*t6;
        const float t20 = -t18 + t0*t19;
        const float t21 = p_n1*t20;
        const float v = 0.01674118f*t13 + 0.01674118f*t17 + 0.01674118f*t21 + 0.06458004f*p_n4;
        const float t22 = cth*t2;
        const float t23 = p_n3*t22;
        const float t24 = t15 + t0*t14;
        const float t25 = p_n1*t24;
        const float t26 = t19 - t0*t2*t5;
        const float t27 = -t26;
        const float t28 = p_n2*t27;
        const float w = 0.016078696f*t23 + 0.016078696f*t25 + 0.016078696f*t28;
        const float p_ = 0.06458004f*t13 + 0.06458004f*t17 + 0.06458004f*t21 + 6.295352f*p_n4;
        const float t29 = cth*t4;
        const float t30 = p_n1*t29;
        const float t31 = cth*t5;
        const float t32 = p_n2*t31;
        const float q = -0.002491772f*t30 - 0.002491772f*t32 + 0.002491772f*t1 + 0.12796026f*t11 + 0.12796026f*t3 + 0.12796026f*t9;
        const float t33 = p_n5*t6;
        const float t34 = t2*t7;
        const float t35 = p_n6*t34;
        const float t36 = t10*t34;
        const float r = -0.12796576f*t33 + 0.12796576f*t35 + 0.12796576f*t36;
        const float t37 = r*t6;
        const float t38 = 6.22676f*fabsf(u) + 1.63819f;
        const float t39 = cth*cth;
        const float t40 = t38*t39;
        const float t41 = 130.851f*fabsf(w) + 3.10971f;
        const float t42 = 130.851f*fabsf(v) + 3.10971f;
        const float t43 = t24*t41;
        const float t44 = t20*t42;
        const float t45 = t16*t44 + t27*t43 + t4*t40*t5;
        const float t46 = t0*t38;
        const float t47 = t12*t44 + t22*t43 - t29*t46;
        const float t48 = 62.1941f*w;
        const float t49 = t20*t48;
        const float t50 = -62.1941f*v + 0.63801f*p_;
        const float t51 = -t50;
        const float t52 = t49 - t24*t51;
        const float t53 = t23 + t25 + t28;
        const float t54 = t13 + t17 + t21;
        const float t55 = t24*t54 - t20*t53;
        const float t56 = 0.63801f*q + 32.7638f*u;
        const float t57 = t20*t56 + t29*t50;
        const float t58 = -t56;
        const float t59 = t24*t58 + t29*t48;
        const float t60 = t30 + t32 - t1;
        const float t61 = t0*t60;
        const float t62 = cth*t53;
        const float t63 = cth*t54;
        const float t64 = t14*t62 + t19*t63 - t4*t61;
        const float t65 = cth*t60;
        const float t66 = t5*t65;
        const float t67 = t26*t53;
        const float t68 = -t16;
        const float t69 = t54*t68;
        const float t70 = -t31*t46 + t12*t16*t42 + t22*t27*t41;
        const float t71 = t16*t48;
        const float t72 = t71 - t27*t51;
        const float t73 = t27*t54 + t53*t68;
        const float t74 = t16*t56 + t31*t50;
        const float t75 = t27*t58 + t31*t48;
        const float t76 = t15*t63 + t18*t62 - t5*t61;
        const float t77 = t20*t54 + t24*t53 + t4*t65;
        const float t78 = t6*t6;
        const float t79 = t2*t2;
        const float t80 = t12*t48;
        const float t81 = t80 - cth*t2*t51;
        const float t82 = t22*t54 - t12*t53;
        const float t83 = t22*t58 - t0*t48;
        const float t84 = t12*t56 - t0*t50;
        const float t85 = t65 + t0*t2*t53 + t0*t54*t6;
        const float t86 = -t81;
        const float t87 = t12*t83 + t22*t84 - t0*t86;
        const float t88 = 7.81459f*r;
        const float t89 = t2*t88;
        const float t90 = 0.63801f*u + 7.82735f*q;
        const float t91 = -t90;
        const float t92 = t11 + t3 + t9;
        const float t93 = t6*t92;
        const float t94 = t35 + t36 - t33;
        const float t95 = t2*t94;
        const float t96 = 7.81459f*cth*t37;
        const float t97 = 0.610826f*t0;
        const float t98 = t22*t92 - t12*t94;
        const float t99 = -t2*t48 - t51*t6;
        const float t100 = t2*t56;
        const float t101 = t58*t6;
        const float t102 = t89 + t6*t90;
        const float t103 = -0.63801f*v + 0.1653923f*p_;
        const float t104 = -t103;
        const float t105 = 19.3012f*fabsf(q) + 11.2056f;
        const float t106 = t105*t2 - t104*t6;
        const float t107 = 19.3012f*fabsf(r) + 7.81459f;
        const float t108 = t103*t2 - t107*t6;
        const float t109 = cth*p_n4 + t0*t93 + t0*t95;
        const float t110 = t96 + t97 - cth*t2*t90;
        const float t111 = t104*t22 + t105*t12 - t0*t88;
        const float t112 = t103*t12 + t107*t22 - t0*t91;
        out[0] = t40*t4*t4 + t41*t24*t24 + t42*t20*t20;
        out[1] = t45;
        out[2] = t47;
        out[3] = -t52 - t55;
        out[4] = -t64 + t2*t59 - t57*t6;
        out[5] = t66 - t67 - t69 + t0*t52 + t12*t59 + t22*t57;
        out[6] = t45;
        out[7] = t40*t5*t5 + t41*t27*t27 + t42*t16*t16;
        out[8] = t70;
        out[9] = -t72 - t73;
        out[10] = -t76 + t2*t75 - t6*t74;
        out[11] = -t77 + t0*t72 + cth*t2*t74 + cth*t6*t75;
        out[12] = t47;
        out[13] = t70;
        out[14] = t38*t0*t0 + t39*t41*t79 + t39*t42*t78;
        out[15] = -t81 - t82;
        out[16] = t85 + t2*t83 - t6*t84;
        out[17] = t87;
        out[18] = t49 + t55 + t24*t50;
        out[19] = t71 + t73 + t27*t50;
        out[20] = t80 + t82 + t22*t50;
        out[21] = 0.610826f;
        out[22] = t89 - t93 - t95 - t6*t91;
        out[23] = t96 + t98 - t97 + t22*t91;
        out[24] = t64 + t100*t24 + t29*t99 - t101*t20;
        out[25] = t76 + t100*t27 + t31*t99 - t101*t16;
        out[26] = -t85 - t0*t99 + cth*t56*t79 - cth*t58*t78;
        out[27] = t93 + t95 - t102;
        out[28] = t106*t2 - t108*t6;
        out[29] = -t109 + t0*t102 + cth*t106*t6 + cth*t108*t2;
        out[30] = t67 + t69 - t66 + t20*t83 + t24*t84 + t29*t86;
        out[31] = t77 + t16*t83 + t27*t84 + t31*t86;
        out[32] = t87;
        out[33] = -t110 - t98;
        out[34] = t109 + t111*t2 - t112*t6;
        out[35] = t0*t110 + t111*t12 + t112*t22;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = cosf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float psi = eta[5];
        const float t4 = cosf(psi);
        const float t5 = sinf(psi);
        const float t6 = sinf(phi);
        const float t7 = 1.0f/cth;
        const float t8 = t6*t7;
        const float p_n6 = p[5];
        const float t9 = p_n6*t8;
        const float p_n4 = p[3];
        const float t10 = p_n4*t0;
        const float t11 = t10*t8;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = -0.03057001f*t1 - 0.002491772f*t11 - 0.002491772f*t3 - 0.002491772f*t9 + 0.03057001f*cth*p_n1*t4 + 0.03057001f*cth*p_n2*t5;
        const float t12 = cth*t6;
        const float t13 = p_n3*t12;
        const float t14 = t2*t4;
        const float t15 = t5*t6;
        const float t16 = t0*t15;
        const float t17 = t14 + t16;
        const float t18 = p_n2*t17;
        const float t19 = t2*t5;
        const float t20 = t4*t6;
        const float t21 = t0*t20;
        const float t22 = t21 - t19;
        const float t23 = p_n1*t22;
        const float v = 0.01674118f*t13 + 0.01674118f*t18 + 0.01674118f*t23 + 0.06458004f*p_n4;
        const float t24 = cth*t2;
        const float t25 = t0*t14;
        const float t26 = t15 + t25;
        const float t27 = t20 - t0*t2*t5;
        const float t28 = -t27;
        const float w = 0.016078696f*p_n1*t26 + 0.016078696f*p_n2*t28 + 0.016078696f*p_n3*t24;
        const float p_ = 0.06458004f*t13 + 0.06458004f*t18 + 0.06458004f*t23 + 6.295352f*p_n4;
        const float t29 = cth*t4;
        const float t30 = cth*t5;
        const float q = 0.002491772f*t1 + 0.12796026f*t11 + 0.12796026f*t3 + 0.12796026f*t9 - 0.002491772f*p_n1*t29 - 0.002491772f*p_n2*t30;
        const float t31 = t2*t7;
        const float t32 = 0.12796576f*t31;
        const float r = p_n6*t32 + t10*t32 - 0.12796576f*p_n5*t6;
        const float t33 = q*t8;
        const float t34 = r*t31;
        const float phi_dot = p_ + t0*t33 + t0*t34;
        const float t35 = r*t6;
        const float theta_dot = -t35 + q*t2;
        const float psi_dot = t33 + t34;
        const float t36 = t0*theta_dot;
        const float t37 = -psi_dot*t30 - t36*t4;
        const float t38 = t29*t37;
        const float t39 = 62.1941f*t15 + 62.1941f*t25;
        const float t40 = cth*theta_dot;
        const float t41 = psi_dot*t27 + t14*t40 - phi_dot*t22;
        const float t42 = t39*t41;
        const float t43 = -62.1941f*t19 + 62.1941f*t21;
        const float t44 = t20*t40;
        const float t45 = phi_dot*t26;
        const float t46 = -t17;
        const float t47 = psi_dot*t46;
        const float t48 = t44 + t45 + t47;
        const float t49 = t43*t48;
        const float t50 = cth*t36;
        const float t51 = psi_dot*t29 - t36*t5;
        const float t52 = 32.7638f*t30;
        const float t53 = 32.7638f*t29;
        const float t54 = -32.7638f*t50 - t37*t53 - t51*t52;
        const float t55 = cth*cth;
        const float t56 = -62.1941f*t20 + 62.1941f*t0*t2*t5;
        const float t57 = -t37*t39 - t51*t56 + 62.1941f*t2*t55*theta_dot;
        const float t58 = 62.1941f*t14 + 62.1941f*t16;
        const float t59 = -t37*t43 - t51*t58 + 62.1941f*t55*t6*theta_dot;
        const float t60 = t22*t59 + t26*t57 + t29*t54;
        const float t61 = phi_dot*t24;
        const float t62 = t36*t6;
        const float t63 = t61 - t62;
        const float t64 = t15*t40;
        const float t65 = phi_dot*t28;
        const float t66 = psi_dot*t22;
        const float t67 = t64 + t65 + t66;
        const float t68 = -t48*t53 - t52*t67 + 32.7638f*t0*t63;
        const float t69 = 62.1941f*t63;
        const float t70 = -t24*t69 - t39*t48 - t56*t67;
        const float t71 = t58*t67;
        const float t72 = -t49 - t71 - t12*t69;
        const float t73 = t22*t72 + t26*t70 + t29*t68;
        const float t74 = -phi_dot*t12 - t2*t36;
        const float t75 = phi_dot*t46 + psi_dot*t26 + t19*t40;
        const float t76 = -t41*t53 - t52*t75 + 32.7638f*t0*t74;
        const float t77 = 62.1941f*t74;
        const float t78 = t56*t75;
        const float t79 = -t42 - t78 - t24*t77;
        const float t80 = -t12*t77 - t41*t43 - t58*t75;
        const float t81 = t22*t80 + t26*t79 + t29*t76;
        const float t82 = t37*t52 + t39*t75 + t41*t56 + t43*t67 + t48*t58 + t51*t53;
        const float t83 = t43*t63;
        const float t84 = t39*t74;
        const float t85 = 62.1941f*t12;
        const float t86 = t48*t85;
        const float t87 = 62.1941f*t24;
        const float t88 = t41*t87;
        const float t89 = 0.63801f*p_;
        const float t90 = 62.1941f*v;
        const float t91 = t90 - t89;
        const float t92 = 62.1941f*w;
        const float t93 = t22*t92;
        const float t94 = 0.63801f*t44 + 0.63801f*t45 + 0.63801f*t47;
        const float t95 = 0.63801f*q + 32.7638f*u;
        const float t96 = -t95;
        const float t97 = 0.63801f*t2;
        const float t98 = phi_dot*t6;
        const float t99 = phi_dot*t31;
        const float t100 = 1.0f/t55;
        const float t101 = t99 + t100*t62;
        const float t102 = 0.63801f*t12;
        const float t103 = t92 + t97*t98 - t101*t102;
        const float t104 = 0.63801f*t0;
        const float t105 = theta_dot*(t100*t0*t0 + 1.0f);
        const float t106 = 0.63801f*t6;
        const float t107 = t104*t99 + t105*t106 - t101*t104;
        const float t108 = t103*t29 + t107*t22 + t26*t96;
        const float t109 = t2*t2;
        const float t110 = phi_dot*t8;
        const float t111 = -t110 + t0*t100*t2*theta_dot;
        const float t112 = t90 - t89;
        const float t113 = -t112 - t102*t111 + 0.63801f*phi_dot*t109;
        const float t114 = t95 + t105*t97 - t104*t110 - t104*t111;
        const float t115 = t113*t29 + t114*t22;
        const float t116 = cth*phi_dot;
        const float t117 = 0.63801f*t116;
        const float t118 = t117*t20 - t37*t97;
        const float t119 = 0.63801f*t63;
        const float t120 = t119*t29;
        const float t121 = -0.63801f*t21 + 0.63801f*t2*t5;
        const float t122 = t102*t37;
        const float t123 = t104*t48;
        const float t124 = t17*t80 + t28*t79 + t30*t76;
        const float t125 = t17*t72 + t28*t70 + t30*t68;
        const float t126 = t17*t59 + t28*t57 + t30*t54;
        const float t127 = t30*t51;
        const float t128 = t58*t63;
        const float t129 = t56*t74;
        const float t130 = t67*t85;
        const float t131 = t75*t87;
        const float t132 = t17*t92;
        const float t133 = 0.63801f*t64 + 0.63801f*t65 + 0.63801f*t66;
        const float t134 = t103*t30 + t107*t17 + t28*t96;
        const float t135 = t113*t30 + t114*t17;
        const float t136 = t117*t15 - t51*t97;
        const float t137 = t119*t30;
        const float t138 = t102*t51;
        const float t139 = -0.63801f*t14 - 0.63801f*t16;
        const float t140 = t104*t67;
        const float t141 = t55*theta_dot;
        const float t142 = 32.7638f*t141;
        const float t143 = 32.7638f*t0;
        const float t144 = t12*t59 + t24*t57 - t0*t54;
        const float t145 = t12*t72 + t24*t70 - t0*t68;
        const float t146 = t12*t80 + t24*t79 - t0*t76;
        const float t147 = t12*t63;
        const float t148 = t24*t74;
        const float t149 = t24*t91;
        const float t150 = t12*t92;
        const float t151 = -0.63801f*t62 + 0.63801f*t61;
        const float t152 = t24*t96;
        const float t153 = t152 + t107*t12 - t0*t103;
        const float t154 = t114*t12 - t0*t113;
        const float t155 = -t104*t98 + 0.63801f*t24*theta_dot;
        const float t156 = -t112 - t121*t41 - t139*t75 + 0.63801f*cth*t6*t74;
        const float t157 = t92 + t102*t63 - t121*t48 - t139*t67;
        const float t158 = -t106*t141 - t121*t37 - t139*t51;
        const float t159 = -t0*t158;
        const float t160 = 7.81459f*r;
        const float t161 = 0.1653923f*t0;
        const float t162 = 0.1653923f*t105;
        const float t163 = t160 + t101*t161 - t161*t99 - t162*t6;
        const float t164 = 0.63801f*u + 7.82735f*q;
        const float t165 = -t164 - t162*t2 + 0.1653923f*t0*t111 + 0.1653923f*phi_dot*t0*t6*t7;
        const float t166 = 0.1653923f*t40;
        const float t167 = 0.63801f*t30;
        const float t168 = 0.63801f*t29;
        const float t169 = -t167*t67 - t168*t48 + 0.63801f*t0*t63;
        const float t170 = t169*t2 - t6*t96;
        const float t171 = -t92 - 0.63801f*t127 - 0.63801f*t38 - 0.63801f*t50;
        const float t172 = t171*t2 - t6*t91;
        const float t173 = t95 + t104*t74 - t167*t75 - t168*t41;
        const float t174 = t173*t2;
        const float t175 = -t160*t2 - t164*t6;
        const float t176 = 7.82735f*t12;
        const float t177 = -t101*t176 + 7.82735f*phi_dot*t2*t6;
        const float t178 = 0.1653923f*p_;
        const float t179 = 0.63801f*v;
        const float t180 = t6*t6;
        const float t181 = 7.81459f*phi_dot;
        const float t182 = 7.81459f*t24;
        const float t183 = t179 - t178 - t101*t182 - t180*t181;
        const float t184 = t177*t2 - t183*t6;
        const float t185 = -t111*t182 - t181*t2*t6;
        const float t186 = t178 - t179 - t111*t176 + 7.82735f*phi_dot*t109;
        const float t187 = t186*t2 - t185*t6;
        const float t188 = 7.81459f*cth;
        const float t189 = -7.82735f*t2*t63 + 7.81459f*t6*t74 + 7.82735f*t116*t180 + phi_dot*t109*t188;
        const float t190 = t149 + t159 + t12*t171;
        const float t191 = t12*t173 - t0*t156;
        const float t192 = t152 + t12*t169 - t0*t157;
        const float t193 = t188*t35;
        const float t194 = t12*t177 + t183*t24 - t0*t163;
        const float t195 = t12*t186 + t185*t24 - t0*t165;
        out[0] = -2.0f*t42 - 2.0f*t49 - 65.5276f*t38 + t22*t73 + t26*t81 + cth*t4*t60;
        out[1] = -t82 + t17*t73 + t28*t81 + cth*t5*t60;
        out[2] = -t83 - t84 - t86 - t88 - t0*t60 + 32.7638f*t0*t37 + cth*t2*t81 + cth*t6*t73 + 32.7638f*t4*t55*theta_dot;
        out[3] = t94 - t93 + t26*t91;
        out[4] = t118 + t108*t2 - t115*t6;
        out[5] = -t120 - t122 - t123 - t0*(-t93 + t26*t91) + cth*t108*t6 + cth*t115*t2 + cth*t121*theta_dot;
        out[6] = -t82 + t124*t26 + t125*t22 + cth*t126*t4;
        out[7] = -2.0f*t71 - 2.0f*t78 - 65.5276f*t127 + t124*t28 + t125*t17 + cth*t126*t5;
        out[8] = -t128 - t129 - t130 - t131 - t0*t126 + 32.7638f*t0*t51 + cth*t124*t2 + cth*t125*t6 + 32.7638f*t5*t55*theta_dot;
        out[9] = t133 - t132 + t28*t91;
        out[10] = t136 + t134*t2 - t135*t6;
        out[11] = -t137 - t138 - t140 - t0*(-t132 + t28*t91) + cth*t134*t6 + cth*t135*t2 + cth*t139*theta_dot;
        out[12] = -t83 - t84 - t86 - t88 + t142*t4 + t143*t37 + t144*t29 + t145*t22 + t146*t26;
        out[13] = -t128 - t129 - t130 - t131 + t142*t5 + t143*t51 + t144*t30 + t145*t17 + t146*t28;
        out[14] = -65.5276f*t50 - 124.3882f*t147 - 124.3882f*t148 - t0*t144 + cth*t145*t6 + cth*t146*t2;
        out[15] = t149 + t151 - t150;
        out[16] = t155 + t153*t2 - t154*t6;
        out[17] = t12*t153 + t154*t24 - t0*(-t150 + cth*t2*t91);
        out[18] = t94 + t156*t26 + t157*t22 + t158*t29;
        out[19] = t133 + t156*t28 + t157*t17 + t158*t30;
        out[20] = t151 + t159 + t12*t157 + t156*t24;
        out[21] = 0.0f;
        out[22] = t163*t2 - t165*t6;
        out[23] = t166 + t12*t163 + t165*t24;
        out[24] = t118 + t170*t22 + t172*t29 + t174*t26;
        out[25] = t136 + t17*t170 + t172*t30 + t174*t28;
        out[26] = t155 + t12*t170 - t0*t172 + cth*t109*t173;
        out[27] = t175;
        out[28] = t184*t2 - t187*t6 + 0.0255204f*t2*t98;
        out[29] = t189 + t12*t184 + t187*t24 - t0*t175;
        out[30] = -t120 - t122 - t123 + t121*t40 + t190*t29 + t191*t26 + t192*t22;
        out[31] = -t137 - t138 - t140 + t139*t40 + t17*t192 + t190*t30 + t191*t28;
        out[32] = t12*t192 + t191*t24 - t0*t190;
        out[33] = t166 - t193 + t164*t24;
        out[34] = t189 + t194*t2 - t195*t6;
        out[35] = -15.6547f*t147 - 0.3307846f*t50 - 15.62918f*t148 - t0*(-t193 + cth*t164*t2) + cth*t194*t6 + cth*t195*t2;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = cosf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float psi = eta[5];
        const float t4 = cosf(psi);
        const float t5 = sinf(psi);
        const float t6 = sinf(phi);
        const float t7 = 1.0f/cth;
        const float t8 = t6*t7;
        const float p_n6 = p[5];
        const float t9 = p_n6*t8;
        const float p_n4 = p[3];
        const float t10 = p_n4*t0;
        const float t11 = t10*t8;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = -0.03057001f*t1 - 0.002491772f*t11 - 0.002491772f*t3 - 0.002491772f*t9 + 0.03057001f*cth*p_n1*t4 + 0.03057001f*cth*p_n2*t5;
        const float t12 = cth*t6;
        const float t13 = p_n3*t12;
        const float t14 = t2*t4;
        const float t15 = t5*t6;
        const float t16 = t0*t15;
        const float t17 = t14 + t16;
        const float t18 = p_n2*t17;
        const float t19 = t2*t5;
        const float t20 = t4*t6;
        const float t21 = t0*t20;
        const float t22 = t21 - t19;
        const float t23 = p_n1*t22;
        const float v = 0.01674118f*t13 + 0.01674118f*t18 + 0.01674118f*t23 + 0.06458004f*p_n4;
        const float t24 = cth*t2;
        const float t25 = t0*t14;
        const float t26 = t15 + t25;
        const float t27 = t20 - t0*t2*t5;
        const float t28 = -t27;
        const float w = 0.016078696f*p_n1*t26 + 0.016078696f*p_n2*t28 + 0.016078696f*p_n3*t24;
        const float p_ = 0.06458004f*t13 + 0.06458004f*t18 + 0.06458004f*t23 + 6.295352f*p_n4;
        const float t29 = cth*t4;
        const float t30 = cth*t5;
        const float q = 0.002491772f*t1 + 0.12796026f*t11 + 0.12796026f*t3 + 0.12796026f*t9 - 0.002491772f*p_n1*t29 - 0.002491772f*p_n2*t30;
        const float t31 = t2*t7;
        const float t32 = 0.12796576f*t31;
        const float r = p_n6*t32 + t10*t32 - 0.12796576f*p_n5*t6;
        const float t33 = q*t8;
        const float t34 = r*t31;
        const float phi_dot = p_ + t0*t33 + t0*t34;
        const float t35 = r*t6;
        const float theta_dot = -t35 + q*t2;
        const float psi_dot = t33 + t34;
        const float t36 = t0*theta_dot;
        const float t37 = -psi_dot*t30 - t36*t4;
        const float t38 = 32.7638f*t29;
        const float t39 = t37*t38;
        const float t40 = 62.1941f*t15 + 62.1941f*t25;
        const float t41 = cth*theta_dot;
        const float t42 = psi_dot*t27 + t14*t41 - phi_dot*t22;
        const float t43 = t40*t42;
        const float t44 = -62.1941f*t19 + 62.1941f*t21;
        const float t45 = t20*t41;
        const float t46 = phi_dot*t26;
        const float t47 = -t17;
        const float t48 = psi_dot*t47;
        const float t49 = t45 + t46 + t48;
        const float t50 = t44*t49;
        const float t51 = cth*t36;
        const float t52 = 32.7638f*t51;
        const float t53 = psi_dot*t29 - t36*t5;
        const float t54 = 32.7638f*t30;
        const float t55 = t53*t54;
        const float t56 = -t39 - t52 - t55;
        const float t57 = cth*cth;
        const float t58 = -62.1941f*t20 + 62.1941f*t0*t2*t5;
        const float t59 = -t37*t40 - t53*t58 + 62.1941f*t2*t57*theta_dot;
        const float t60 = 62.1941f*t14 + 62.1941f*t16;
        const float t61 = -t37*t44 - t53*t60 + 62.1941f*t57*t6*theta_dot;
        const float t62 = t22*t61 + t26*t59 + t29*t56;
        const float t63 = phi_dot*t24;
        const float t64 = t36*t6;
        const float t65 = t63 - t64;
        const float t66 = t15*t41;
        const float t67 = phi_dot*t28;
        const float t68 = psi_dot*t22;
        const float t69 = t66 + t67 + t68;
        const float t70 = -t38*t49 - t54*t69 + 32.7638f*t0*t65;
        const float t71 = 62.1941f*t65;
        const float t72 = -t24*t71 - t40*t49 - t58*t69;
        const float t73 = t12*t71;
        const float t74 = t60*t69;
        const float t75 = -t50 - t73 - t74;
        const float t76 = t22*t75 + t26*t72 + t29*t70;
        const float t77 = -phi_dot*t12 - t2*t36;
        const float t78 = phi_dot*t47 + psi_dot*t26 + t19*t41;
        const float t79 = -t38*t42 - t54*t78 + 32.7638f*t0*t77;
        const float t80 = 62.1941f*t77;
        const float t81 = t24*t80;
        const float t82 = t58*t78;
        const float t83 = -t43 - t81 - t82;
        const float t84 = -t12*t80 - t42*t44 - t60*t78;
        const float t85 = t22*t84 + t26*t83 + t29*t79;
        const float t86 = 0.5f*t44;
        const float t87 = 0.5f*t58;
        const float t88 = 0.5f*t60;
        const float t89 = 0.5f*t40;
        const float t90 = t42*t87 + t49*t88 + t69*t86 + t78*t89 + 16.3819f*t29*t53 + 16.3819f*t30*t37;
        const float t91 = t65*t86;
        const float t92 = t77*t89;
        const float t93 = 31.09705f*t12;
        const float t94 = t49*t93;
        const float t95 = 31.09705f*t24;
        const float t96 = t42*t95;
        const float t97 = 0.63801f*p_;
        const float t98 = 62.1941f*v;
        const float t99 = t98 - t97;
        const float t100 = 62.1941f*w;
        const float t101 = t100*t22;
        const float t102 = 0.319005f*t45 + 0.319005f*t46 + 0.319005f*t48;
        const float t103 = 0.63801f*q + 32.7638f*u;
        const float t104 = -t103;
        const float t105 = 0.63801f*t6;
        const float t106 = phi_dot*t2;
        const float t107 = phi_dot*t31;
        const float t108 = 1.0f/t57;
        const float t109 = t107 + t108*t64;
        const float t110 = 0.63801f*t12;
        const float t111 = t100 + t105*t106 - t109*t110;
        const float t112 = 0.63801f*t0;
        const float t113 = theta_dot*(t108*t0*t0 + 1.0f);
        const float t114 = t105*t113 + t107*t112 - t109*t112;
        const float t115 = t104*t26 + t111*t29 + t114*t22;
        const float t116 = t2*t2;
        const float t117 = phi_dot*t8;
        const float t118 = -t117 + t0*t108*t2*theta_dot;
        const float t119 = t98 - t97;
        const float t120 = -t119 - t110*t118 + 0.63801f*phi_dot*t116;
        const float t121 = t113*t2;
        const float t122 = t103 + 0.63801f*t121 - t112*t117 - t112*t118;
        const float t123 = t120*t29 + t122*t22;
        const float t124 = 0.319005f*t2;
        const float t125 = cth*phi_dot;
        const float t126 = 0.319005f*t125;
        const float t127 = t126*t20 - t124*t37;
        const float t128 = 0.319005f*t65;
        const float t129 = t128*t29;
        const float t130 = -0.63801f*t21 + 0.63801f*t2*t5;
        const float t131 = 0.319005f*t12;
        const float t132 = t131*t37;
        const float t133 = 0.319005f*t0;
        const float t134 = t133*t49;
        const float t135 = t17*t84 + t28*t83 + t30*t79;
        const float t136 = t17*t75 + t28*t72 + t30*t70;
        const float t137 = t17*t61 + t28*t59 + t30*t56;
        const float t138 = t65*t88;
        const float t139 = t77*t87;
        const float t140 = t69*t93;
        const float t141 = t78*t95;
        const float t142 = t100*t17;
        const float t143 = 0.319005f*t66 + 0.319005f*t67 + 0.319005f*t68;
        const float t144 = t104*t28 + t111*t30 + t114*t17;
        const float t145 = t120*t30 + t122*t17;
        const float t146 = t126*t15 - t124*t53;
        const float t147 = t128*t30;
        const float t148 = t131*t53;
        const float t149 = -0.63801f*t14 - 0.63801f*t16;
        const float t150 = t133*t69;
        const float t151 = t57*theta_dot;
        const float t152 = 16.3819f*t151;
        const float t153 = 16.3819f*t0;
        const float t154 = t12*t61 + t24*t59 - t0*t56;
        const float t155 = t12*t75 + t24*t72 - t0*t70;
        const float t156 = t12*t84 + t24*t83 - t0*t79;
        const float t157 = t24*t99;
        const float t158 = t100*t12;
        const float t159 = -0.319005f*t64 + 0.319005f*t63;
        const float t160 = t104*t24;
        const float t161 = t160 + t114*t12 - t0*t111;
        const float t162 = t12*t122 - t0*t120;
        const float t163 = 0.319005f*t24*theta_dot - phi_dot*t133*t6;
        const float t164 = -t119 - t130*t42 - t149*t78 + 0.63801f*cth*t6*t77;
        const float t165 = t100 + t110*t65 - t130*t49 - t149*t69;
        const float t166 = -t105*t151 - t130*t37 - t149*t53;
        const float t167 = -t0*t166;
        const float t168 = 7.81459f*r;
        const float t169 = 0.1653923f*t0;
        const float t170 = t168 + t109*t169 - t107*t169 - 0.1653923f*t113*t6;
        const float t171 = 0.63801f*u + 7.82735f*q;
        const float t172 = -t171 - 0.1653923f*t121 + 0.1653923f*t0*t118 + 0.1653923f*phi_dot*t0*t6*t7;
        const float t173 = 0.08269615f*t41;
        const float t174 = 0.63801f*t30;
        const float t175 = 0.63801f*t29;
        const float t176 = -t174*t69 - t175*t49 + 0.63801f*t0*t65;
        const float t177 = t176*t2 - t104*t6;
        const float t178 = -t100 - 0.63801f*t51 - t174*t53 - t175*t37;
        const float t179 = t178*t2 - t6*t99;
        const float t180 = t103 + t112*t77 - t174*t78 - t175*t42;
        const float t181 = t180*t2;
        const float t182 = -t168*t2 - t171*t6;
        const float t183 = 7.82735f*t12;
        const float t184 = -t109*t183 + 7.82735f*phi_dot*t2*t6;
        const float t185 = 0.1653923f*p_;
        const float t186 = 0.63801f*v;
        const float t187 = t6*t6;
        const float t188 = 7.81459f*phi_dot;
        const float t189 = 7.81459f*t24;
        const float t190 = t186 - t185 - t109*t189 - t187*t188;
        const float t191 = t184*t2 - t190*t6;
        const float t192 = -t118*t189 - t188*t2*t6;
        const float t193 = t185 - t186 - t118*t183 + 7.82735f*phi_dot*t116;
        const float t194 = t193*t2 - t192*t6;
        const float t195 = -3.913675f*t2*t65 + 3.907295f*t6*t77 + 3.913675f*t125*t187 + 3.907295f*cth*phi_dot*t116;
        const float t196 = 0.5f*t41;
        const float t197 = t157 + t167 + t12*t178;
        const float t198 = t12*t180 - t0*t164;
        const float t199 = t160 + t12*t176 - t0*t165;
        const float t200 = 7.81459f*cth*t35;
        const float t201 = t12*t184 + t190*t24 - t0*t170;
        const float t202 = t12*t193 + t192*t24 - t0*t172;
        out[0] = -t39 - t43 - t50 + t22*t76 + t26*t85 + cth*t4*t62;
        out[1] = -t90 + t17*t76 + t28*t85 + cth*t5*t62;
        out[2] = -t91 - t92 - t94 - t96 - t0*t62 + 16.3819f*t0*t37 + cth*t2*t85 + cth*t6*t76 + 16.3819f*t4*t57*theta_dot;
        out[3] = t102 - t101 + t26*t99;
        out[4] = t127 + t115*t2 - t123*t6;
        out[5] = -t129 - t132 - t134 - t0*(-t101 + t26*t99) + cth*t115*t6 + cth*t123*t2 + 0.5f*cth*t130*theta_dot;
        out[6] = -t90 + t135*t26 + t136*t22 + cth*t137*t4;
        out[7] = -t55 - t74 - t82 + t135*t28 + t136*t17 + cth*t137*t5;
        out[8] = -t138 - t139 - t140 - t141 - t0*t137 + 16.3819f*t0*t53 + cth*t135*t2 + cth*t136*t6 + 16.3819f*t5*t57*theta_dot;
        out[9] = t143 - t142 + t28*t99;
        out[10] = t146 + t144*t2 - t145*t6;
        out[11] = -t147 - t148 - t150 - t0*(-t142 + t28*t99) + cth*t144*t6 + cth*t145*t2 + 0.5f*cth*t149*theta_dot;
        out[12] = -t91 - t92 - t94 - t96 + t152*t4 + t153*t37 + t154*t29 + t155*t22 + t156*t26;
        out[13] = -t138 - t139 - t140 - t141 + t152*t5 + t153*t53 + t154*t30 + t155*t17 + t156*t28;
        out[14] = -t52 - t73 - t81 - t0*t154 + cth*t155*t6 + cth*t156*t2;
        out[15] = t157 + t159 - t158;
        out[16] = t163 + t161*t2 - t162*t6;
        out[17] = t12*t161 + t162*t24 - t0*(-t158 + cth*t2*t99);
        out[18] = t102 + t164*t26 + t165*t22 + t166*t29;
        out[19] = t143 + t164*t28 + t165*t17 + t166*t30;
        out[20] = t159 + t167 + t12*t165 + t164*t24;
        out[21] = 0.0f;
        out[22] = t170*t2 - t172*t6;
        out[23] = t173 + t12*t170 + t172*t24;
        out[24] = t127 + t177*t22 + t179*t29 + t181*t26;
        out[25] = t146 + t17*t177 + t179*t30 + t181*t28;
        out[26] = t163 + t12*t177 - t0*t179 + cth*t116*t180;
        out[27] = t182;
        out[28] = t191*t2 - t194*t6 + 0.0127602f*t106*t6;
        out[29] = t195 + t12*t191 + t194*t24 - t0*t182;
        out[30] = -t129 - t132 - t134 + t130*t196 + t197*t29 + t198*t26 + t199*t22;
        out[31] = -t147 - t148 - t150 + t149*t196 + t17*t199 + t197*t30 + t198*t28;
        out[32] = t12*t199 + t198*t24 - t0*t197;
        out[33] = t173 - t200 + t171*t24;
        out[34] = t195 + t2*t201 - t202*t6;
        out[35] = -0.1653923f*t51 - t0*(-t200 + cth*t171*t2) - t183*t65 - t189*t77 + cth*t2*t202 + cth*t201*t6;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 36u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = cosf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float psi = eta[5];
        const float t4 = cosf(psi);
        const float t5 = sinf(psi);
        const float t6 = sinf(phi);
        const float t7 = 1.0f/cth;
        const float t8 = t6*t7;
        const float p_n6 = p[5];
        const float t9 = p_n6*t8;
        const float p_n4 = p[3];
        const float t10 = p_n4*t0;
        const float t11 = t10*t8;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = -0.03057001f*t1 - 0.002491772f*t11 - 0.002491772f*t3 - 0.002491772f*t9 + 0.03057001f*cth*p_n1*t4 + 0.03057001f*cth*p_n2*t5;
        const float t12 = cth*t6;
        const float t13 = p_n3*t12;
        const float t14 = t2*t4;
        const float t15 = t5*t6;
        const float t16 = t14 + t0*t15;
        const float t17 = p_n2*t16;
        const float t18 = t4*t6;
        const float t19 = t0*t18 - t2*t5;
        const float t20 = p_n1*t19;
        const float v = 0.01674118f*t13 + 0.01674118f*t17 + 0.01674118f*t20 + 0.06458004f*p_n4;
        const float t21 = cth*t2;
        const float t22 = t15 + t0*t14;
        const float t23 = -t18 + t0*t2*t5;
        const float w = 0.016078696f*p_n1*t22 + 0.016078696f*p_n2*t23 + 0.016078696f*p_n3*t21;
        const float t24 = 0.002491772f*cth;
        const float q = 0.002491772f*t1 + 0.12796026f*t11 + 0.12796026f*t3 + 0.12796026f*t9 - p_n1*t24*t4 - p_n2*t24*t5;
        const float t25 = t2*t7;
        const float t26 = 0.12796576f*t25;
        const float r = p_n6*t26 + t10*t26 - 0.12796576f*p_n5*t6;
        const float t27 = 6.22676f*fabsf(u) + 1.63819f;
        const float t28 = cth*cth;
        const float t29 = t27*t28;
        const float t30 = 130.851f*fabsf(w) + 3.10971f;
        const float t31 = 130.851f*fabsf(v) + 3.10971f;
        const float t32 = t22*t30;
        const float t33 = t19*t31;
        const float t34 = t16*t33 + t23*t32 + t29*t4*t5;
        const float t35 = cth*t0*t27;
        const float t36 = t12*t33 + t21*t32 - t35*t4;
        const float t37 = -t35*t5 + t12*t16*t31 + t21*t23*t30;
        const float t38 = t0*t0;
        const float t39 = t6*t6;
        const float t40 = t28*t39;
        const float t41 = t2*t2;
        const float t42 = t28*t41;
        const float t43 = -0.610826f*t0;
        const float t44 = 19.3012f*fabsf(q) + 11.2056f;
        const float t45 = 19.3012f*fabsf(r) + 7.81459f;
        const float t46 = t12*t2;
        const float t47 = t44*t46 - t45*t46;
        out[0] = t29*t4*t4 + t30*t22*t22 + t31*t19*t19;
        out[1] = t34;
        out[2] = t36;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t34;
        out[7] = t29*t5*t5 + t30*t23*t23 + t31*t16*t16;
        out[8] = t37;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t36;
        out[13] = t37;
        out[14] = t27*t38 + t30*t42 + t31*t40;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = 0.610826f;
        out[22] = 0.0f;
        out[23] = t43;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t39*t45 + t41*t44;
        out[29] = t47;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t43;
        out[34] = t47;
        out[35] = 0.610826f*t38 + t40*t44 + t42*t45;
    }
    if (!remus100_analysis_f32_finite_(out, 36u)) {
        remus100_analysis_f32_zero_(out, 36u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p_b, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float phi = eta[3];
        const float theta = eta[4];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float p_b4 = p_b[3];
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        out[0] = 0.008039348f*p_b3*p_b3 + 0.06398288f*p_b6*p_b6 + 0.5f*p_b1*(-0.002491772f*p_b5 + 0.03057001f*p_b1) + 0.5f*p_b2*(0.01674118f*p_b2 + 0.06458004f*p_b4) + 0.5f*p_b4*(0.06458004f*p_b2 + 6.295352f*p_b4) + 0.5f*p_b5*(-0.002491772f*p_b1 + 0.12796026f*p_b5) - 6.2664f*cosf(phi)*cosf(theta);
    }
    if (!remus100_analysis_f32_finite_(out, 1u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 1u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float p_b1 = -p_n3*t0 + cth*p_n1*t1 + cth*p_n2*t2;
        const float phi = eta[3];
        const float t3 = sinf(phi);
        const float t4 = cth*p_n3;
        const float t5 = cosf(phi);
        const float t6 = t1*t5;
        const float t7 = t2*t3;
        const float t8 = t1*t3;
        const float p_b2 = p_n1*(t0*t8 - t2*t5) + p_n2*(t6 + t0*t7) + t3*t4;
        const float p_b3 = p_n1*(t7 + t0*t6) + p_n2*(-t8 + t0*t2*t5) + t4*t5;
        const float t9 = 1.0f/cth;
        const float p_n6 = p[5];
        const float t10 = p_n6*t9;
        const float p_n4 = p[3];
        const float t11 = p_n4*t0*t9;
        const float p_n5 = p[4];
        const float p_b5 = p_n5*t5 + t10*t3 + t11*t3;
        const float p_b6 = t10*t5 + t11*t5 - p_n5*t3;
        out[0] = 0.008039348f*p_b3*p_b3 + 0.06398288f*p_b6*p_b6 + 0.5f*p_b1*(-0.002491772f*p_b5 + 0.03057001f*p_b1) + 0.5f*p_b2*(0.01674118f*p_b2 + 0.06458004f*p_n4) + 0.5f*p_b5*(-0.002491772f*p_b1 + 0.12796026f*p_b5) + 0.5f*p_n4*(0.06458004f*p_b2 + 6.295352f*p_n4) - 6.2664f*cth*t5;
    }
    if (!remus100_analysis_f32_finite_(out, 1u)) {
        remus100_analysis_f32_zero_(out, 1u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}

int remus100_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return REMUS100_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        remus100_analysis_f32_zero_(out, 12u);
        return REMUS100_ERR_NULL;
    }
    if (!remus100_analysis_f32_finite_(eta, 6u) || !remus100_analysis_f32_finite_(p, 6u) || !remus100_analysis_f32_finite_(tau, 6u)) {
        remus100_analysis_f32_zero_(out, 12u);
        return REMUS100_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REMUS100_F32_SINGULAR_COS_THRESHOLD)) {
            remus100_analysis_f32_zero_(out, 12u);
            return REMUS100_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = cosf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float psi = eta[5];
        const float t4 = cosf(psi);
        const float t5 = sinf(psi);
        const float t6 = sinf(phi);
        const float t7 = 1.0f/cth;
        const float t8 = t6*t7;
        const float p_n6 = p[5];
        const float t9 = p_n6*t8;
        const float p_n4 = p[3];
        const float t10 = p_n4*t0;
        const float t11 = t10*t8;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float u = -0.03057001f*t1 - 0.002491772f*t11 - 0.002491772f*t3 - 0.002491772f*t9 + 0.03057001f*cth*p_n1*t4 + 0.03057001f*cth*p_n2*t5;
        const float t12 = cth*p_n3;
        const float t13 = t12*t6;
        const float t14 = t2*t4;
        const float t15 = t5*t6;
        const float t16 = t14 + t0*t15;
        const float t17 = p_n2*t16;
        const float t18 = t2*t5;
        const float t19 = t4*t6;
        const float t20 = -t18 + t0*t19;
        const float t21 = p_n1*t20;
        const float v = 0.01674118f*t13 + 0.01674118f*t17 + 0.01674118f*t21 + 0.06458004f*p_n4;
        const float t22 = t12*t2;
        const float t23 = t15 + t0*t14;
        const float t24 = p_n1*t23;
        const float t25 = t19 - t0*t2*t5;
        const float t26 = -t25;
        const float t27 = p_n2*t26;
        const float w = 0.016078696f*t22 + 0.016078696f*t24 + 0.016078696f*t27;
        const float p_ = 0.06458004f*t13 + 0.06458004f*t17 + 0.06458004f*t21 + 6.295352f*p_n4;
        const float t28 = cth*t4;
        const float t29 = p_n1*t28;
        const float t30 = cth*t5;
        const float t31 = p_n2*t30;
        const float q = -0.002491772f*t29 - 0.002491772f*t31 + 0.002491772f*t1 + 0.12796026f*t11 + 0.12796026f*t3 + 0.12796026f*t9;
        const float t32 = p_n5*t6;
        const float t33 = t2*t7;
        const float t34 = p_n6*t33;
        const float t35 = t10*t33;
        const float r = -0.12796576f*t32 + 0.12796576f*t34 + 0.12796576f*t35;
        const float t36 = cth*u;
        const float x_dot = t20*v + t23*w + t36*t4;
        const float y_dot = t16*v + t26*w + t36*t5;
        const float t37 = cth*t6;
        const float t38 = cth*t2;
        const float z_dot = t37*v + t38*w - t0*u;
        const float t39 = q*t8;
        const float t40 = r*t33;
        const float phi_dot = p_ + t0*t39 + t0*t40;
        const float t41 = r*t6;
        const float theta_dot = -t41 + q*t2;
        const float psi_dot = t39 + t40;
        const float t42 = 6.22676f*fabsf(u) + 1.63819f;
        const float t43 = cth*cth;
        const float t44 = t42*t43;
        const float t45 = 130.851f*fabsf(w) + 3.10971f;
        const float t46 = 130.851f*fabsf(v) + 3.10971f;
        const float t47 = t0*t42;
        const float t48 = t23*t45;
        const float t49 = t20*t46;
        const float t50 = t37*t49 + t38*t48 - t28*t47;
        const float t51 = t16*t49 + t26*t48 + t4*t44*t5;
        const float t52 = 62.1941f*w;
        const float t53 = t20*t52;
        const float t54 = -62.1941f*v + 0.63801f*p_;
        const float t55 = -t54;
        const float t56 = t53 - t23*t55;
        const float t57 = -t20;
        const float t58 = t22 + t24 + t27;
        const float t59 = t13 + t17 + t21;
        const float t60 = t23*t59 + t57*t58;
        const float t61 = 0.63801f*q + 32.7638f*u;
        const float t62 = t20*t61 + t28*t54;
        const float t63 = -t61;
        const float t64 = t23*t63 + t28*t52;
        const float t65 = t29 + t31 - t1;
        const float t66 = t0*t65;
        const float t67 = cth*t58;
        const float t68 = cth*t59;
        const float t69 = t14*t67 + t19*t68 - t4*t66;
        const float t70 = cth*t65;
        const float t71 = t5*t70;
        const float t72 = t25*t58;
        const float t73 = -t16;
        const float t74 = t59*t73;
        const float t75 = -t30*t47 + t16*t37*t46 + t26*t38*t45;
        const float t76 = t16*t52;
        const float t77 = t76 - t26*t55;
        const float t78 = t26*t59 + t58*t73;
        const float t79 = t16*t61 + t30*t54;
        const float t80 = t26*t63 + t30*t52;
        const float t81 = t15*t68 + t18*t67 - t5*t66;
        const float t82 = t20*t59 + t23*t58 + t4*t70;
        const float t83 = t0*t0;
        const float t84 = t6*t6;
        const float t85 = t2*t2;
        const float t86 = t38*t63 - t0*t52;
        const float t87 = t37*t52;
        const float t88 = t87 - cth*t2*t55;
        const float t89 = -t88;
        const float t90 = t37*t61 - t0*t54;
        const float t91 = t37*t86 + t38*t90 - t0*t89;
        const float t92 = t38*t59 - t37*t58;
        const float t93 = t0*t2;
        const float t94 = t0*t6;
        const float t95 = t70 + t58*t93 + t59*t94;
        const float t96 = t34 + t35 - t32;
        const float t97 = t11 + t3 + t9;
        const float t98 = 7.81459f*r;
        const float t99 = t2*t98;
        const float t100 = 0.63801f*u + 7.82735f*q;
        const float t101 = -t100;
        const float t102 = t6*t97;
        const float t103 = t2*t96;
        const float t104 = 7.81459f*cth*t41;
        const float t105 = 0.610826f*t0;
        const float t106 = t38*t97 - t37*t96;
        const float t107 = cth*p_n1;
        const float t108 = cth*p_n2;
        const float t109 = 1.0f/t43;
        const float t110 = p_n6*t109;
        const float t111 = p_n4*(t109*t83 + 1.0f);
        const float t112 = -0.63801f*v + 0.1653923f*p_;
        const float t113 = -t112;
        const float t114 = 19.3012f*fabsf(q) + 11.2056f;
        const float t115 = t114*t2 - t113*t6;
        const float t116 = 19.3012f*fabsf(r) + 7.81459f;
        const float t117 = t112*t2 - t116*t6;
        const float t118 = t99 + t100*t6;
        const float t119 = cth*p_n4 + t0*t102 + t0*t103;
        const float t120 = -t2*t52 - t55*t6;
        const float t121 = t2*t61;
        const float t122 = t6*t63;
        const float t123 = t104 + t105 - cth*t100*t2;
        const float t124 = t113*t38 + t114*t37 - t0*t98;
        const float t125 = t112*t37 + t116*t38 - t0*t101;
        const float tau1 = tau[0];
        const float tau2 = tau[1];
        const float tau3 = tau[2];
        const float tau4 = tau[3];
        const float tau5 = tau[4];
        const float tau6 = tau[5];
        out[0] = x_dot;
        out[1] = y_dot;
        out[2] = z_dot;
        out[3] = phi_dot;
        out[4] = theta_dot;
        out[5] = psi_dot;
        out[6] = t20*tau2 + t23*tau3 - phi_dot*(-t56 - t60) - psi_dot*(t71 - t72 - t74 + t0*t56 + t37*t64 + t38*t62) - t50*z_dot - t51*y_dot - theta_dot*(-t69 + t2*t64 - t6*t62) - x_dot*(t44*t4*t4 + t45*t23*t23 + t46*t20*t20) + cth*t4*tau1;
        out[7] = t16*tau2 + t26*tau3 - phi_dot*(-t77 - t78) - psi_dot*(-t82 + t0*t77 + cth*t2*t79 + cth*t6*t80) - t51*x_dot - t75*z_dot - theta_dot*(-t81 + t2*t80 - t6*t79) - y_dot*(t44*t5*t5 + t45*t26*t26 + t46*t16*t16) + cth*t5*tau1;
        out[8] = -phi_dot*(-t88 - t92) - psi_dot*t91 - t0*tau1 - t50*x_dot - t75*y_dot - theta_dot*(t95 + t2*t86 - t6*t90) - z_dot*(t42*t83 + t43*t45*t85 + t43*t46*t84) + cth*t2*tau3 + cth*t6*tau2;
        out[9] = tau4 - 0.610826f*phi_dot - 6.2664f*t37 + r*t97 - psi_dot*(t104 + t106 - t105 + t101*t38) - q*t96 - t58*v - theta_dot*(t99 - t102 - t103 - t101*t6) - w*(-t13 + p_n1*t57 + p_n2*t73) - x_dot*(t53 + t60 + t23*t54) - y_dot*(t76 + t78 + t26*t54) - z_dot*(t87 + t92 + t38*t54);
        out[10] = -6.2664f*t93 + t2*tau5 - phi_dot*(t102 + t103 - t118) - psi_dot*(-t119 + t0*t118 + cth*t115*t6 + cth*t117*t2) - q*(t110*t94 + t111*t6) - r*(t110*t93 + t111*t2) - t6*tau6 - theta_dot*(t115*t2 - t117*t6) - u*(-t12 - p_n1*t0*t4 - p_n2*t0*t5) - v*(t107*t19 + t108*t15 - t1*t6) - w*(t107*t14 + t108*t18 - t1*t2) - x_dot*(t69 + t120*t28 + t121*t23 - t122*t20) - y_dot*(t81 + t120*t30 + t121*t26 - t122*t16) - z_dot*(-t95 - t0*t120 + cth*t61*t85 - cth*t63*t84);
        out[11] = -phi_dot*(-t106 - t123) - psi_dot*(t0*t123 + t124*t37 + t125*t38) - t0*tau4 - t91*z_dot - theta_dot*(t119 + t124*t2 - t125*t6) - u*(-p_n1*t30 + cth*p_n2*t4) - v*(p_n1*t73 + p_n2*t20) - w*(p_n1*t25 + p_n2*t23) - x_dot*(t72 + t74 - t71 + t20*t86 + t23*t90 + t28*t89) - y_dot*(t82 + t16*t86 + t26*t90 + t30*t89) + cth*t2*tau6 + cth*t6*tau5;
    }
    if (!remus100_analysis_f32_finite_(out, 12u)) {
        remus100_analysis_f32_zero_(out, 12u);
        return REMUS100_ERR_RANGE;
    }
    return REMUS100_OK;
}
