/*
 * bluerov2_heavy_analysis_f32.c: bluerov2_heavy (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: bluerov2_heavy_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "bluerov2_heavy_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void bluerov2_heavy_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static int bluerov2_heavy_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int bluerov2_heavy_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float z = eta[2];
        const float phi = eta[3];
        const float theta = eta[4];
        out[0] = -0.982f*z - 1.31588f*cosf(phi)*cosf(theta);
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 1u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = cosf(psi);
        const float t1 = cth*cth;
        const float t2 = 19.86f*t1;
        const float phi = eta[3];
        const float t3 = sinf(phi);
        const float t4 = sinf(psi);
        const float t5 = t3*t4;
        const float t6 = sinf(theta);
        const float t7 = cosf(phi);
        const float t8 = t0*t7;
        const float t9 = t6*t8;
        const float t10 = t5 + t9;
        const float t11 = 32.18f*t5 + 32.18f*t9;
        const float t12 = t4*t7;
        const float t13 = t0*t3;
        const float t14 = t13*t6;
        const float t15 = t14 - t12;
        const float t16 = -20.62f*t12 + 20.62f*t14;
        const float t17 = t0*t2*t4;
        const float t18 = t5*t6;
        const float t19 = t18 + t8;
        const float t20 = -t13 + t4*t6*t7;
        const float t21 = 19.86f*cth*t6;
        const float t22 = -t0*t21;
        const float t23 = cth*t7;
        const float t24 = cth*t3;
        const float t25 = -32.18f*t13 + 32.18f*t4*t6*t7;
        const float t26 = 20.62f*t18 + 20.62f*t8;
        const float t27 = -t21*t4;
        const float t28 = 32.18f*t23;
        const float t29 = 20.62f*t24;
        const float t30 = t6*t6;
        const float t31 = t3*t3;
        const float t32 = t1*t31;
        const float t33 = t7*t7;
        const float t34 = t1*t33;
        const float t35 = -0.449f*t6;
        const float t36 = -0.227f*t24*t7;
        out[0] = t10*t11 + t15*t16 + t2*t0*t0;
        out[1] = t17 + t11*t20 + t16*t19;
        out[2] = t22 + t11*t23 + t16*t24;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t17 + t10*t25 + t15*t26;
        out[7] = t19*t26 + t2*t4*t4 + t20*t25;
        out[8] = t27 + t23*t25 + t24*t26;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t22 + t10*t28 + t15*t29;
        out[13] = t27 + t19*t29 + t20*t28;
        out[14] = 19.86f*t30 + 20.62f*t32 + 32.18f*t34;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = 0.449f;
        out[22] = 0.0f;
        out[23] = t35;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = 0.365f*t33 + 0.592f*t31;
        out[29] = t36;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t35;
        out[34] = t36;
        out[35] = 0.365f*t32 + 0.592f*t34 + 0.449f*t30;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
        const float t12 = 32.18f*t11 + 32.18f*t8;
        const float t13 = cth*theta_dot;
        const float t14 = t2*t7;
        const float t15 = t14*t3;
        const float t16 = t15 - t0*t9;
        const float t17 = t0*t9;
        const float t18 = t14 - t17*t3;
        const float phi_dot = eta_dot[3];
        const float t19 = psi_dot*t18 + t10*t13 - phi_dot*t16;
        const float t20 = -20.62f*t17 + 20.62f*t15;
        const float t21 = t11 + t8;
        const float t22 = t3*t8;
        const float t23 = -t10 - t22;
        const float t24 = phi_dot*t21 + psi_dot*t23 + t13*t14;
        const float t25 = t1*t2 - t0*t4;
        const float t26 = cth*t0;
        const float t27 = phi_dot*t23 + psi_dot*t21 + t13*t17;
        const float t28 = -32.18f*t14 + 32.18f*t0*t3*t9;
        const float t29 = 20.62f*t10 + 20.62f*t22;
        const float t30 = psi_dot*t16 + t13*t8 - phi_dot*t18;
        const float t31 = t12*t27 + t19*t28 + t20*t30 + t24*t29 + 19.86f*t25*t6 + 19.86f*t26*t5;
        const float t32 = 19.86f*theta_dot*cth*cth;
        const float t33 = 19.86f*t3;
        const float t34 = cth*phi_dot;
        const float t35 = t34*t9 - t4*t7;
        const float t36 = -t34*t7 - t4*t9;
        const float t37 = cth*t7;
        const float t38 = 20.62f*t37;
        const float t39 = cth*t9;
        const float t40 = 32.18f*t39;
        const float t41 = t12*t36 + t19*t40 + t20*t35 + t24*t38 - t2*t32 - t33*t5;
        const float t42 = t27*t40 + t28*t36 + t29*t35 + t30*t38 - t0*t32 - t25*t33;
        const float t43 = cth*t4;
        const float t44 = t35*t37;
        const float t45 = t36*t39;
        const float t46 = -0.449f*t13;
        const float t47 = -0.592f*t34*t9*t9 - 0.592f*t36*t7 - 0.365f*t34*t7*t7 + 0.365f*t35*t9;
        out[0] = 2.0f*t12*t19 + 2.0f*t20*t24 + 39.72f*t5*t6;
        out[1] = t31;
        out[2] = t41;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t31;
        out[7] = 2.0f*t27*t28 + 2.0f*t29*t30 + 39.72f*t25*t26;
        out[8] = t42;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t41;
        out[13] = t42;
        out[14] = 39.72f*t43 + 41.24f*t44 + 64.36f*t45;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = 0.0f;
        out[22] = 0.0f;
        out[23] = t46;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = 0.454f*phi_dot*t7*t9;
        out[29] = t47;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t46;
        out[34] = t47;
        out[35] = 0.73f*t44 + 1.184f*t45 + 0.898f*t43;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
        const float t26 = 19.86f*t4;
        const float t27 = -psi_dot*t4 - t1*t24;
        const float t28 = 19.86f*t2;
        const float t29 = -t25*t26 - t27*t28 - 19.86f*t0*t23;
        const float t30 = cth*cth;
        const float t31 = -32.18f*t13 + 32.18f*t0*t3*t7;
        const float t32 = 32.18f*t16 + 32.18f*t9;
        const float t33 = -t25*t31 - t27*t32 + 32.18f*t30*t7*theta_dot;
        const float t34 = 20.62f*t10 + 20.62f*t8;
        const float t35 = -20.62f*t12 + 20.62f*t14;
        const float t36 = -t25*t34 - t27*t35 + 20.62f*t30*t5*theta_dot;
        const float t37 = t15*t36 + t17*t33 + t2*t29;
        const float t38 = cth*phi_dot;
        const float t39 = t0*t22;
        const float t40 = -t39 + t38*t7;
        const float t41 = phi_dot*t19 + psi_dot*t15 + t23*t9;
        const float t42 = -t11;
        const float t43 = phi_dot*t17 + psi_dot*t42 + t13*t23;
        const float t44 = -t26*t41 - t28*t43 + 19.86f*t0*t40;
        const float t45 = cth*t7;
        const float t46 = 32.18f*t45;
        const float t47 = -t31*t41 - t32*t43 - t40*t46;
        const float t48 = cth*t5;
        const float t49 = 20.62f*t48;
        const float t50 = -t34*t41 - t35*t43 - t40*t49;
        const float t51 = t15*t50 + t17*t47 + t2*t44;
        const float t52 = -t0*t20 - t38*t5;
        const float t53 = phi_dot*t42 + psi_dot*t17 + t12*t23;
        const float t54 = psi_dot*t18 + t23*t8 - phi_dot*t15;
        const float t55 = -t26*t53 - t28*t54 + 19.86f*t0*t52;
        const float t56 = -t31*t53 - t32*t54 - t46*t52;
        const float t57 = -t34*t53 - t35*t54 - t49*t52;
        const float t58 = t15*t57 + t17*t56 + t2*t55;
        const float t59 = 20.62f*v;
        const float t60 = 32.18f*w;
        const float t61 = t17*t59 - t15*t60;
        const float t62 = -t2*t59 + 19.86f*t15*u;
        const float t63 = 19.86f*u;
        const float t64 = t17*t63;
        const float t65 = -t64 + t2*t60;
        const float t66 = t11*t36 + t19*t33 + t29*t4;
        const float t67 = t11*t50 + t19*t47 + t4*t44;
        const float t68 = t11*t57 + t19*t56 + t4*t55;
        const float t69 = t19*t59 - t11*t60;
        const float t70 = -t4*t59 + 19.86f*t11*u;
        const float t71 = t19*t63;
        const float t72 = -t71 + t4*t60;
        const float t73 = t33*t45 + t36*t48 - t0*t29;
        const float t74 = t45*t47 + t48*t50 - t0*t44;
        const float t75 = t45*t56 + t48*t57 - t0*t55;
        const float t76 = t45*t59 - t48*t60;
        const float t77 = t0*t59 + t48*t63;
        const float t78 = -t0*t60 - t45*t63;
        const float t79 = t45*t77 + t48*t78 - t0*t76;
        const float t80 = 0.365f*q;
        const float t81 = 1.0f/cth;
        const float t82 = 1.0f/t30;
        const float t83 = 0.449f*t82*t0*t0 + 0.449f;
        const float t84 = phi_dot*t81;
        const float t85 = -t5*t84 + t0*t7*t82*theta_dot;
        const float t86 = -t80 - t20*t83 + 0.449f*t0*t85 + 0.449f*phi_dot*t0*t5*t81;
        const float t87 = 0.592f*r;
        const float t88 = t7*t84;
        const float t89 = 0.449f*t0;
        const float t90 = t88 + t39*t82;
        const float t91 = t87 + t89*t90 - t22*t83 - t88*t89;
        const float t92 = -t5*t59 - t60*t7;
        const float t93 = t5*t5;
        const float t94 = cth*t63;
        const float t95 = t7*t7;
        const float t96 = -t5*t80 - t7*t87;
        const float t97 = 0.365f*t48;
        const float t98 = -t90*t97 + 0.365f*phi_dot*t5*t7;
        const float t99 = 0.449f*p;
        const float t100 = 0.592f*phi_dot;
        const float t101 = 0.592f*t45;
        const float t102 = -t99 - t100*t93 - t101*t90;
        const float t103 = t7*t98 - t102*t5;
        const float t104 = -t101*t85 - t100*t5*t7;
        const float t105 = t99 - t85*t97 + 0.365f*phi_dot*t95;
        const float t106 = t105*t7 - t104*t5;
        const float t107 = t45*t80 - t48*t87;
        const float t108 = t102*t45 + t48*t98 - t0*t91;
        const float t109 = t104*t45 + t105*t48 - t0*t86;
        out[0] = t15*t51 + t17*t58 + t2*t37;
        out[1] = t11*t51 + t19*t58 + t37*t4;
        out[2] = t45*t58 + t48*t51 - t0*t37;
        out[3] = t61;
        out[4] = t65*t7 - t5*t62;
        out[5] = t45*t62 + t48*t65 - t0*t61;
        out[6] = t15*t67 + t17*t68 + t2*t66;
        out[7] = t11*t67 + t19*t68 + t4*t66;
        out[8] = t45*t68 + t48*t67 - t0*t66;
        out[9] = t69;
        out[10] = t7*t72 - t5*t70;
        out[11] = t45*t70 + t48*t72 - t0*t69;
        out[12] = t15*t74 + t17*t75 + t2*t73;
        out[13] = t11*t74 + t19*t75 + t4*t73;
        out[14] = t45*t75 + t48*t74 - t0*t73;
        out[15] = t76;
        out[16] = t7*t78 - t5*t77;
        out[17] = t79;
        out[18] = -t61;
        out[19] = -t69;
        out[20] = -t76;
        out[21] = 0.0f;
        out[22] = t7*t91 - t5*t86;
        out[23] = t45*t86 + t48*t91;
        out[24] = t2*t92 + t64*t7 + t15*t5*t63;
        out[25] = t4*t92 + t7*t71 + t11*t5*t63;
        out[26] = t93*t94 + t94*t95 - t0*t92;
        out[27] = t96;
        out[28] = t103*t7 - t106*t5;
        out[29] = t103*t48 + t106*t45 - t0*t96;
        out[30] = t15*t78 + t17*t77 + t2*t76;
        out[31] = t11*t78 + t19*t77 + t4*t76;
        out[32] = t79;
        out[33] = t107;
        out[34] = t108*t7 - t109*t5;
        out[35] = t108*t48 + t109*t45 - t0*t107;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
        const float phi_dot = eta_dot[3];
        const float psi_dot = eta_dot[5];
        const float p = phi_dot - psi_dot*t0;
        const float t15 = cth*psi_dot;
        const float theta_dot = eta_dot[4];
        const float q = t15*t5 + t7*theta_dot;
        const float r = t15*t7 - t5*theta_dot;
        const float t16 = 141.0f*fabsf(u) + 13.7f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 217.0f*fabsf(v);
        const float t20 = 190.0f*fabsf(w) + 33.0f;
        const float t21 = t12*t19;
        const float t22 = t13*t20;
        const float t23 = t10*t21 + t14*t22 + t1*t18*t3;
        const float t24 = t0*t16;
        const float t25 = cth*t5;
        const float t26 = cth*t7;
        const float t27 = t21*t25 + t22*t26 - t2*t24;
        const float t28 = -t24*t4 + t10*t19*t25 + t14*t20*t26;
        const float t29 = t0*t0;
        const float t30 = t5*t5;
        const float t31 = t17*t30;
        const float t32 = t7*t7;
        const float t33 = t17*t32;
        const float t34 = 1.19f*fabsf(p);
        const float t35 = -t0*t34;
        const float t36 = 1.5f*fabsf(r);
        const float t37 = 0.47f*fabsf(q) + 0.8f;
        const float t38 = t26*t5;
        const float t39 = t37*t38 - t36*t38;
        out[0] = t18*t1*t1 + t19*t12*t12 + t20*t13*t13;
        out[1] = t23;
        out[2] = t27;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t23;
        out[7] = t18*t3*t3 + t19*t10*t10 + t20*t14*t14;
        out[8] = t28;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t27;
        out[13] = t28;
        out[14] = t16*t29 + t19*t31 + t20*t33;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = t34;
        out[22] = 0.0f;
        out[23] = t35;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t30*t36 + t32*t37;
        out[29] = t39;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t35;
        out[34] = t39;
        out[35] = t29*t34 + t31*t37 + t33*t36;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 6u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float t3 = sinf(psi);
        const float t4 = t2*t3;
        const float t5 = cosf(phi);
        const float t6 = t1*t5;
        const float t7 = 0.982f*cth*t5;
        const float t8 = t1*t2;
        const float t9 = cth*t2;
        const float t10 = 0.982f*t9;
        const float t11 = 0.982f*cth*cth;
        out[0] = -t10*(t0*t8 - t3*t5) - t7*(t4 + t0*t6) + 0.982f*cth*t0*t1;
        out[1] = -t10*(t6 + t0*t4) - t7*(-t8 + t0*t3*t5) + 0.982f*cth*t0*t3;
        out[2] = -0.982f*t0*t0 - t11*t2*t2 - t11*t5*t5;
        out[3] = 1.31588f*t9;
        out[4] = 1.31588f*t0*t5;
        out[5] = 0.0f;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 6u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float phi = eta[3];
        const float t0 = sinf(phi);
        const float psi = eta[5];
        const float t1 = sinf(psi);
        const float t2 = t0*t1;
        const float t3 = 20.62f*t2;
        const float t4 = sinf(theta);
        const float t5 = cosf(phi);
        const float t6 = cosf(psi);
        const float t7 = t5*t6;
        const float t8 = t4*t7;
        const float t9 = t3 + 20.62f*t8;
        const float t10 = cth*t0;
        const float t11 = t0*t6;
        const float t12 = t11*t4;
        const float t13 = -32.18f*t12 + 32.18f*t1*t5;
        const float t14 = cth*t5;
        const float t15 = t1*t5;
        const float t16 = -20.62f*t15 + 20.62f*t12;
        const float t17 = 32.18f*t2;
        const float t18 = t17 + 32.18f*t8;
        const float t19 = t10*t9 + t13*t14 + t14*t16 - t10*t18;
        const float z_dot = eta_dot[2];
        const float t20 = 0.5f*z_dot;
        const float t21 = t2 + t8;
        const float t22 = t12 - t1*t5;
        const float t23 = -t22;
        const float t24 = t13*t21 + t16*t21 + t18*t23 + t22*t9;
        const float x_dot = eta_dot[0];
        const float t25 = 0.5f*x_dot;
        const float t26 = t7 + t2*t4;
        const float t27 = t11 - t1*t4*t5;
        const float t28 = -t27;
        const float t29 = -t26;
        const float t30 = t13*t28 + t16*t28 + t18*t29 + t26*t9;
        const float y_dot = eta_dot[1];
        const float t31 = 0.5f*y_dot;
        const float t32 = t0*t4;
        const float t33 = t4*t5;
        const float t34 = cth*cth;
        const float t35 = 19.86f*t6;
        const float t36 = t4*t4;
        const float t37 = t34*t6;
        const float t38 = t0*t0;
        const float t39 = 20.62f*t38;
        const float t40 = t5*t5;
        const float t41 = 32.18f*t40;
        const float t42 = t35*t36 + t37*t39 + t37*t41 - t34*t35;
        const float t43 = t42 - t16*t32 - t18*t33;
        const float t44 = t6*t6;
        const float t45 = cth*t4;
        const float t46 = 39.72f*t45;
        const float t47 = 32.18f*t7;
        const float t48 = cth*t47;
        const float t49 = cth*t18;
        const float t50 = 20.62f*t11;
        const float t51 = cth*t50;
        const float t52 = cth*t16;
        const float t53 = t11*t52 + t21*t48 + t22*t51 + t49*t7 - t44*t46;
        const float t54 = -t1*t46*t6;
        const float t55 = t54 + t15*t49 + t2*t52 + t26*t51 + t28*t48;
        const float t56 = 19.86f*t1;
        const float t57 = t45*t56;
        const float t58 = 32.18f*t15;
        const float t59 = 32.18f*t11 - t4*t58;
        const float t60 = 20.62f*t7 + t3*t4;
        const float t61 = -t60;
        const float t62 = t57 + t10*t61 + t14*t59;
        const float t63 = 39.72f*t1*t37;
        const float t64 = -t63 + t16*t29 + t18*t27 + t21*t59 + t22*t61;
        const float t65 = t1*t1;
        const float t66 = 19.86f*t34;
        const float t67 = t16*t22 + t18*t21 + t44*t66 - t65*t66;
        const float t68 = t67 + t26*t61 + t28*t59;
        const float t69 = -t50 + 20.62f*t1*t4*t5;
        const float t70 = -t47 - t17*t4;
        const float t71 = -t59;
        const float t72 = t10*t69 + t14*t60 + t14*t70 - t10*t71;
        const float t73 = t21*t60 + t21*t70 + t22*t69 + t23*t71;
        const float t74 = t26*t69 + t28*t60 + t28*t70 + t29*t71;
        const float t75 = t1*t34;
        const float t76 = t36*t56 + t39*t75 + t41*t75 - t1*t66;
        const float t77 = t76 - t32*t60 - t33*t71;
        const float t78 = cth*t58;
        const float t79 = cth*t71;
        const float t80 = cth*t60;
        const float t81 = cth*t3;
        const float t82 = t54 + t11*t80 + t21*t78 + t22*t81 + t7*t79;
        const float t83 = t15*t79 + t2*t80 + t26*t81 + t28*t78 - t46*t65;
        const float t84 = -t35*t45;
        const float t85 = t84 + t10*t16 + t14*t18;
        const float t86 = t63 + t16*t26 + t18*t28 + t21*t71 + t22*t60;
        const float t87 = t67 + t27*t71 + t29*t60;
        const float t88 = t0*t5;
        const float t89 = 11.56f*t34*t88*z_dot;
        const float t90 = 11.56f*t10;
        const float t91 = 32.18f*t14;
        const float t92 = 20.62f*t14;
        const float t93 = t22*t92 + t23*t91 - t21*t90;
        const float t94 = t26*t92 + t29*t91 - t28*t90;
        const float t95 = t38*t45;
        const float t96 = t40*t45;
        const float t97 = 41.24f*t95 + 64.36f*t96 - 39.72f*cth*t4;
        const float t98 = 32.18f*t33;
        const float t99 = 20.62f*t32;
        const float t100 = t42 - t21*t98 - t22*t99;
        const float t101 = t76 - t26*t99 - t28*t98;
        const float t102 = 20.62f*t10;
        const float t103 = t84 + t102*t22 + t21*t91;
        const float t104 = t57 + t102*t29 + t27*t91;
        const float t105 = 0.227f*t88;
        const float theta_dot = eta_dot[4];
        const float t106 = t105*theta_dot;
        const float t107 = -0.227f*cth*t40 + 0.227f*cth*t38;
        const float t108 = t107 + 0.449f*cth;
        const float psi_dot = eta_dot[5];
        const float t109 = 0.5f*psi_dot;
        const float t110 = psi_dot*t105*t34;
        const float phi_dot = eta_dot[3];
        const float t111 = 0.2245f*cth*phi_dot;
        const float t112 = 0.1135f*t32*t5*theta_dot;
        const float t113 = -0.898f*t45 + 0.73f*t95 + 1.184f*t96;
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = t19*t20 + t24*t25 + t30*t31;
        out[4] = t20*t43 + t25*t53 + t31*t55;
        out[5] = t20*t62 + t25*t64 + t31*t68;
        out[6] = 0.0f;
        out[7] = 0.0f;
        out[8] = 0.0f;
        out[9] = t20*t72 + t25*t73 + t31*t74;
        out[10] = t20*t77 + t25*t82 + t31*t83;
        out[11] = t20*t85 + t25*t87 + t31*t86;
        out[12] = 0.0f;
        out[13] = 0.0f;
        out[14] = 0.0f;
        out[15] = -t89 + t25*t93 + t31*t94;
        out[16] = t100*t25 + t101*t31 - t20*t97;
        out[17] = t103*t31 + t104*t25;
        out[18] = -t20*t93 - t24*t25 - t31*t73;
        out[19] = -t20*t94 - t25*t30 - t31*t74;
        out[20] = t89 - t19*t25 - t31*t72;
        out[21] = 0.0f;
        out[22] = -t106 - t108*t109;
        out[23] = t110 - 0.5f*t107*theta_dot;
        out[24] = -t100*t20 - t25*t53 - t31*t82;
        out[25] = -t101*t20 - t25*t55 - t31*t83;
        out[26] = t20*t97 - t25*t43 - t31*t77;
        out[27] = t106 + t108*t109;
        out[28] = 0.0f;
        out[29] = t111 - t112 + t109*t113;
        out[30] = -t104*t20 - t25*t64 - t31*t87;
        out[31] = -t103*t20 - t25*t68 - t31*t86;
        out[32] = -t25*t62 - t31*t85;
        out[33] = -t110 + 0.5f*t107*theta_dot;
        out[34] = t112 - t111 - t109*t113;
        out[35] = 0.0f;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(eta_dot, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
        const float t26 = 32.18f*t16 + 32.18f*t9;
        const float t27 = cth*theta_dot;
        const float t28 = -t11;
        const float t29 = phi_dot*t28 + psi_dot*t17 + t12*t27;
        const float t30 = psi_dot*t18 + t27*t8 - phi_dot*t15;
        const float t31 = -32.18f*t13 + 32.18f*t0*t3*t7;
        const float t32 = phi_dot*t17 + psi_dot*t28 + t13*t27;
        const float t33 = 20.62f*t10 + 20.62f*t8;
        const float t34 = -20.62f*t12 + 20.62f*t14;
        const float t35 = phi_dot*t19 + psi_dot*t15 + t27*t9;
        const float t36 = 0.5f*t30*t31 + 0.5f*t32*t33 - 0.5f*t26*t29 - 0.5f*t34*t35 + 9.93f*t25*t4 - 9.93f*cth*t1*t24;
        const float t37 = 9.93f*theta_dot*cth*cth;
        const float t38 = cth*phi_dot;
        const float t39 = t38*t7 - t0*t22;
        const float t40 = -t0*t20 - t38*t5;
        const float t41 = cth*t5;
        const float t42 = 10.31f*t41;
        const float t43 = cth*t7;
        const float t44 = 16.09f*t43;
        const float t45 = t1*t37 + t30*t44 + t32*t42 - 9.93f*t0*t25 - 0.5f*t26*t40 - 0.5f*t34*t39;
        const float t46 = 20.62f*v;
        const float t47 = 32.18f*w;
        const float t48 = t17*t46 - t15*t47;
        const float t49 = -t2*t46 + 19.86f*t15*u;
        const float t50 = 19.86f*u;
        const float t51 = t17*t50;
        const float t52 = -t51 + t2*t47;
        const float t53 = t29*t44 + t3*t37 + t35*t42 - 9.93f*t0*t24 - 0.5f*t31*t40 - 0.5f*t33*t39;
        const float t54 = t19*t46 - t11*t47;
        const float t55 = -t4*t46 + 19.86f*t11*u;
        const float t56 = t19*t50;
        const float t57 = -t56 + t4*t47;
        const float t58 = t43*t46 - t41*t47;
        const float t59 = t0*t46 + t41*t50;
        const float t60 = -t0*t47 - t43*t50;
        const float t61 = t41*t60 + t43*t59 - t0*t58;
        const float t62 = 0.365f*q;
        const float t63 = 0.592f*r;
        const float t64 = t5*t62 + t63*t7;
        const float t65 = t43*t62 - t41*t63;
        const float t66 = t65 + 0.2245f*t27;
        const float t67 = -t46*t5 - t47*t7;
        const float t68 = t5*t5;
        const float t69 = cth*t50;
        const float t70 = t7*t7;
        const float t71 = -t64;
        const float t72 = 0.449f*p;
        const float t73 = cth*t72;
        const float t74 = -0.296f*t40*t5 + 0.296f*t38*t70 + 0.1825f*t38*t68 + 0.1825f*t39*t7;
        const float t75 = t0*t62 + t41*t72;
        const float t76 = -t0*t63 - t43*t72;
        out[0] = 0.0f;
        out[1] = -t36;
        out[2] = -t45;
        out[3] = t48;
        out[4] = t52*t7 - t49*t5;
        out[5] = t41*t52 + t43*t49 - t0*t48;
        out[6] = t36;
        out[7] = 0.0f;
        out[8] = -t53;
        out[9] = t54;
        out[10] = t57*t7 - t5*t55;
        out[11] = t41*t57 + t43*t55 - t0*t54;
        out[12] = t45;
        out[13] = t53;
        out[14] = 0.0f;
        out[15] = t58;
        out[16] = t60*t7 - t5*t59;
        out[17] = t61;
        out[18] = -t48;
        out[19] = -t54;
        out[20] = -t58;
        out[21] = 0.0f;
        out[22] = t64;
        out[23] = -t66;
        out[24] = t2*t67 + t51*t7 + t15*t5*t50;
        out[25] = t4*t67 + t56*t7 + t11*t5*t50;
        out[26] = t68*t69 + t69*t70 - t0*t67;
        out[27] = t71;
        out[28] = 0.0f;
        out[29] = t74 + t68*t73 + t70*t73 - t0*t71;
        out[30] = t15*t60 + t17*t59 + t2*t58;
        out[31] = t11*t60 + t19*t59 + t4*t58;
        out[32] = t61;
        out[33] = t66;
        out[34] = -t74 + t7*t76 - t5*t75;
        out[35] = t41*t76 + t43*t75 - t0*t65;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float psi = eta[5];
        const float t2 = cosf(psi);
        const float t3 = cth*t2;
        const float p_n1 = p[0];
        const float t4 = p_n1*t3;
        const float t5 = sinf(psi);
        const float t6 = cth*t5;
        const float p_n2 = p[1];
        const float t7 = p_n2*t6;
        const float u = -0.05035247f*t1 + 0.05035247f*t4 + 0.05035247f*t7;
        const float phi = eta[3];
        const float t8 = sinf(phi);
        const float t9 = cth*t8;
        const float t10 = p_n3*t9;
        const float t11 = cosf(phi);
        const float t12 = t11*t2;
        const float t13 = t5*t8;
        const float t14 = t12 + t0*t13;
        const float t15 = p_n2*t14;
        const float t16 = t11*t5;
        const float t17 = t2*t8;
        const float t18 = -t16 + t0*t17;
        const float t19 = p_n1*t18;
        const float v = 0.048496604f*t10 + 0.048496604f*t15 + 0.048496604f*t19;
        const float t20 = cth*t11;
        const float t21 = p_n3*t20;
        const float t22 = t13 + t0*t12;
        const float t23 = p_n1*t22;
        const float t24 = t17 - t0*t11*t5;
        const float t25 = -t24;
        const float t26 = p_n2*t25;
        const float w = 0.031075202f*t21 + 0.031075202f*t23 + 0.031075202f*t26;
        const float p_n4 = p[3];
        const float p_ = 2.2271714f*p_n4;
        const float p_n5 = p[4];
        const float t27 = p_n5*t11;
        const float t28 = 1.0f/cth;
        const float t29 = t28*t8;
        const float p_n6 = p[5];
        const float t30 = p_n6*t29;
        const float t31 = p_n4*t0;
        const float t32 = t29*t31;
        const float q = 2.739726f*t27 + 2.739726f*t30 + 2.739726f*t32;
        const float t33 = p_n5*t8;
        const float t34 = t11*t28;
        const float t35 = p_n6*t34;
        const float t36 = t31*t34;
        const float r = -1.6891892f*t33 + 1.6891892f*t35 + 1.6891892f*t36;
        const float t37 = cth*u;
        const float t38 = q*t11;
        const float t39 = r*t8;
        const float t40 = 141.0f*fabsf(u) + 13.7f;
        const float t41 = cth*cth;
        const float t42 = t40*t41;
        const float t43 = 217.0f*fabsf(v);
        const float t44 = 190.0f*fabsf(w) + 33.0f;
        const float t45 = t18*t43;
        const float t46 = t22*t44;
        const float t47 = t14*t45 + t25*t46 + t2*t42*t5;
        const float t48 = t0*t40;
        const float t49 = t20*t46 + t45*t9 - t3*t48;
        const float t50 = 32.18f*w;
        const float t51 = t18*t50;
        const float t52 = t10 + t15 + t19;
        const float t53 = t21 + t23 + t26;
        const float t54 = t51 + t22*t52 - t18*t53 - 20.62f*t22*v;
        const float t55 = 20.62f*v;
        const float t56 = -t3*t55 + 19.86f*t18*u;
        const float t57 = 19.86f*u;
        const float t58 = t22*t57;
        const float t59 = -t58 + t3*t50;
        const float t60 = t4 + t7 - t1;
        const float t61 = t0*t60;
        const float t62 = cth*t53;
        const float t63 = cth*t52;
        const float t64 = t12*t62 + t17*t63 - t2*t61;
        const float t65 = cth*t60;
        const float t66 = t5*t65;
        const float t67 = t24*t53;
        const float t68 = -t14;
        const float t69 = t52*t68;
        const float t70 = -t48*t6 + t14*t43*t9 + t20*t25*t44;
        const float t71 = t14*t50;
        const float t72 = t71 + t25*t52 + t53*t68 - 20.62f*t25*v;
        const float t73 = -t55*t6 + 19.86f*t14*u;
        const float t74 = t25*t57;
        const float t75 = -t74 + t50*t6;
        const float t76 = t13*t63 + t16*t62 - t5*t61;
        const float t77 = t18*t52 + t2*t65 + t22*t53;
        const float t78 = t8*t8;
        const float t79 = t11*t11;
        const float t80 = t20*t55 - t50*t9;
        const float t81 = t80 + t53*t9 - t20*t52;
        const float t82 = 19.86f*t37;
        const float t83 = -t0*t50 - t11*t82;
        const float t84 = t0*t55 + t8*t82;
        const float t85 = t65 + t0*t11*t53 + t0*t52*t8;
        const float t86 = t20*t84 + t83*t9 - t0*t80;
        const float t87 = 1.19f*fabsf(p_);
        const float t88 = t27 + t30 + t32;
        const float t89 = t8*t88;
        const float t90 = t35 + t36 - t33;
        const float t91 = t11*t90;
        const float t92 = 0.365f*q;
        const float t93 = 0.592f*r;
        const float t94 = t11*t93 + t8*t92;
        const float t95 = t94 - t89 - t91;
        const float t96 = t0*t87;
        const float t97 = 0.365f*cth*t38;
        const float t98 = 0.592f*cth*t39;
        const float t99 = t9*t90;
        const float t100 = t20*t88;
        const float t101 = -t11*t50 - t55*t8;
        const float t102 = 0.449f*p_;
        const float t103 = 1.5f*fabsf(r);
        const float t104 = t102*t11 - t103*t8;
        const float t105 = 0.47f*fabsf(q) + 0.8f;
        const float t106 = t102*t8 + t105*t11;
        const float t107 = cth*p_n4 + t0*t89 + t0*t91;
        const float t108 = t96 + t98 - t97;
        const float t109 = -t0*t93 - t102*t20 + cth*t105*t8;
        const float t110 = t0*t92 + t102*t9 + t103*t20;
        out[0] = t42*t2*t2 + t43*t18*t18 + t44*t22*t22;
        out[1] = t47;
        out[2] = t49;
        out[3] = -t54;
        out[4] = -t64 + t11*t59 - t56*t8;
        out[5] = t66 - t67 - t69 + t20*t56 + t59*t9 - t0*(-t51 + t22*t55);
        out[6] = t47;
        out[7] = t42*t5*t5 + t43*t14*t14 + t44*t25*t25;
        out[8] = t70;
        out[9] = -t72;
        out[10] = -t76 + t11*t75 - t73*t8;
        out[11] = -t77 - t0*(-t71 + t25*t55) + cth*t11*t73 + cth*t75*t8;
        out[12] = t49;
        out[13] = t70;
        out[14] = t40*t0*t0 + t41*t43*t78 + t41*t44*t79;
        out[15] = t81;
        out[16] = t85 + t11*t83 - t8*t84;
        out[17] = t86;
        out[18] = t54;
        out[19] = t72;
        out[20] = -t81;
        out[21] = t87;
        out[22] = t95;
        out[23] = t100 + t98 - t96 - t97 - t99;
        out[24] = t64 + t101*t3 + t11*t58 + t18*t57*t8;
        out[25] = t76 + t101*t6 + t11*t74 + t14*t57*t8;
        out[26] = -t85 - t0*t101 + 19.86f*cth*t78*u + 19.86f*cth*t79*u;
        out[27] = -t95;
        out[28] = t106*t11 - t104*t8;
        out[29] = -t107 + t0*t94 + cth*t104*t11 + cth*t106*t8;
        out[30] = t67 + t69 - t66 + t18*t83 + t22*t84 + t3*t80;
        out[31] = t77 + t14*t83 + t25*t84 + t6*t80;
        out[32] = t86;
        out[33] = t99 - t100 - t108;
        out[34] = t107 + t109*t11 - t110*t8;
        out[35] = t0*t108 + t109*t9 + t110*t20;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = cth*t1;
        const float t3 = sinf(psi);
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float u = -0.05035247f*p_n3*t0 + 0.05035247f*p_n1*t2 + 0.05035247f*p_n2*t4;
        const float phi = eta[3];
        const float t5 = sinf(phi);
        const float t6 = cth*t5;
        const float t7 = cosf(phi);
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t0*t9;
        const float t11 = t10 + t8;
        const float t12 = t3*t7;
        const float t13 = t1*t5;
        const float t14 = t0*t13;
        const float t15 = t14 - t12;
        const float v = 0.048496604f*p_n1*t15 + 0.048496604f*p_n2*t11 + 0.048496604f*p_n3*t6;
        const float t16 = cth*t7;
        const float t17 = t0*t8;
        const float t18 = t17 + t9;
        const float t19 = t13 - t0*t3*t7;
        const float t20 = -t19;
        const float w = 0.031075202f*p_n1*t18 + 0.031075202f*p_n2*t20 + 0.031075202f*p_n3*t16;
        const float p_n4 = p[3];
        const float p_ = 2.2271714f*p_n4;
        const float t21 = 1.0f/cth;
        const float t22 = t21*t5;
        const float t23 = 2.739726f*t22;
        const float t24 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float q = p_n6*t23 + t23*t24 + 2.739726f*p_n5*t7;
        const float t25 = t21*t7;
        const float t26 = 1.6891892f*t25;
        const float r = p_n6*t26 + t24*t26 - 1.6891892f*p_n5*t5;
        const float t27 = cth*u;
        const float t28 = q*t22;
        const float t29 = r*t25;
        const float phi_dot = p_ + t0*t28 + t0*t29;
        const float t30 = q*t7;
        const float t31 = r*t5;
        const float theta_dot = t30 - t31;
        const float psi_dot = t28 + t29;
        const float t32 = t0*theta_dot;
        const float t33 = -psi_dot*t4 - t1*t32;
        const float t34 = 32.18f*t17 + 32.18f*t9;
        const float t35 = cth*theta_dot;
        const float t36 = psi_dot*t19 + t35*t8 - phi_dot*t15;
        const float t37 = t34*t36;
        const float t38 = -20.62f*t12 + 20.62f*t14;
        const float t39 = -t11;
        const float t40 = phi_dot*t18 + psi_dot*t39 + t13*t35;
        const float t41 = t38*t40;
        const float t42 = cth*t32;
        const float t43 = psi_dot*t2 - t3*t32;
        const float t44 = 19.86f*t4;
        const float t45 = 19.86f*t2;
        const float t46 = -19.86f*t42 - t33*t45 - t43*t44;
        const float t47 = cth*cth;
        const float t48 = -32.18f*t13 + 32.18f*t0*t3*t7;
        const float t49 = -t33*t34 - t43*t48 + 32.18f*t47*t7*theta_dot;
        const float t50 = 20.62f*t10 + 20.62f*t8;
        const float t51 = -t33*t38 - t43*t50 + 20.62f*t47*t5*theta_dot;
        const float t52 = t15*t51 + t18*t49 + t2*t46;
        const float t53 = t32*t5;
        const float t54 = -t53 + phi_dot*t16;
        const float t55 = phi_dot*t20 + psi_dot*t15 + t35*t9;
        const float t56 = -t40*t45 - t44*t55 + 19.86f*t0*t54;
        const float t57 = 32.18f*t16;
        const float t58 = -t34*t40 - t48*t55 - t54*t57;
        const float t59 = 20.62f*t6;
        const float t60 = t50*t55;
        const float t61 = -t41 - t60 - t54*t59;
        const float t62 = t15*t61 + t18*t58 + t2*t56;
        const float t63 = -phi_dot*t6 - t32*t7;
        const float t64 = phi_dot*t39 + psi_dot*t18 + t12*t35;
        const float t65 = -t36*t45 - t44*t64 + 19.86f*t0*t63;
        const float t66 = t48*t64;
        const float t67 = -t37 - t66 - t57*t63;
        const float t68 = -t36*t38 - t50*t64 - t59*t63;
        const float t69 = t15*t68 + t18*t67 + t2*t65;
        const float t70 = t33*t44 + t34*t64 + t36*t48 + t38*t55 + t40*t50 + t43*t45;
        const float t71 = t38*t54;
        const float t72 = t34*t63;
        const float t73 = t40*t59;
        const float t74 = t36*t57;
        const float t75 = 20.62f*v;
        const float t76 = 32.18f*w;
        const float t77 = t18*t75 - t15*t76;
        const float t78 = -t2*t75 + 19.86f*t15*u;
        const float t79 = 19.86f*u;
        const float t80 = t18*t79;
        const float t81 = -t80 + t2*t76;
        const float t82 = t11*t68 + t20*t67 + t4*t65;
        const float t83 = t11*t61 + t20*t58 + t4*t56;
        const float t84 = t11*t51 + t20*t49 + t4*t46;
        const float t85 = t50*t54;
        const float t86 = t48*t63;
        const float t87 = t55*t59;
        const float t88 = t57*t64;
        const float t89 = t20*t75 - t11*t76;
        const float t90 = -t4*t75 + 19.86f*t11*u;
        const float t91 = t20*t79;
        const float t92 = -t91 + t4*t76;
        const float t93 = 19.86f*t47*theta_dot;
        const float t94 = 19.86f*t0;
        const float t95 = t16*t49 + t51*t6 - t0*t46;
        const float t96 = t16*t58 + t6*t61 - t0*t56;
        const float t97 = t16*t67 + t6*t68 - t0*t65;
        const float t98 = t54*t6;
        const float t99 = t16*t63;
        const float t100 = t16*t75 - t6*t76;
        const float t101 = 19.86f*t27;
        const float t102 = t0*t75 + t101*t5;
        const float t103 = -t0*t76 - t101*t7;
        const float t104 = t102*t16 + t103*t6 - t0*t100;
        const float t105 = 0.365f*q;
        const float t106 = 1.0f/t47;
        const float t107 = 0.449f*theta_dot*(t106*t0*t0 + 1.0f);
        const float t108 = -phi_dot*t22 + t0*t106*t7*theta_dot;
        const float t109 = -t105 - t107*t7 + 0.449f*t0*t108 + 0.449f*phi_dot*t0*t21*t5;
        const float t110 = 0.592f*r;
        const float t111 = phi_dot*t25;
        const float t112 = 0.449f*t0;
        const float t113 = t111 + t106*t53;
        const float t114 = t110 + t112*t113 - t107*t5 - t111*t112;
        const float t115 = 0.449f*t35;
        const float t116 = -t5*t75 - t7*t76;
        const float t117 = t5*t5;
        const float t118 = t7*t7;
        const float t119 = -t105*t5 - t110*t7;
        const float t120 = t5*t7;
        const float t121 = 0.365f*t6;
        const float t122 = -t113*t121 + 0.365f*phi_dot*t5*t7;
        const float t123 = 0.449f*p_;
        const float t124 = 0.592f*phi_dot;
        const float t125 = 0.592f*t16;
        const float t126 = -t123 - t113*t125 - t117*t124;
        const float t127 = t122*t7 - t126*t5;
        const float t128 = -t108*t125 - t120*t124;
        const float t129 = 0.365f*phi_dot;
        const float t130 = t123 + t118*t129 - t108*t121;
        const float t131 = t130*t7 - t128*t5;
        const float t132 = -0.365f*t54*t7 + 0.592f*t5*t63 + cth*t117*t129 + cth*t118*t124;
        const float t133 = -0.592f*cth*t31 + 0.365f*cth*t30;
        const float t134 = t122*t6 + t126*t16 - t0*t114;
        const float t135 = t128*t16 + t130*t6 - t0*t109;
        out[0] = -2.0f*t37 - 2.0f*t41 + t15*t62 + t18*t69 - 39.72f*t2*t33 + cth*t1*t52;
        out[1] = -t70 + t11*t62 + t20*t69 + cth*t3*t52;
        out[2] = -t71 - t72 - t73 - t74 - t0*t52 + 19.86f*t0*t33 + cth*t5*t62 + cth*t69*t7 + 19.86f*t1*t47*theta_dot;
        out[3] = t77;
        out[4] = t7*t81 - t5*t78;
        out[5] = t16*t78 + t6*t81 - t0*t77;
        out[6] = -t70 + t15*t83 + t18*t82 + cth*t1*t84;
        out[7] = -2.0f*t60 - 2.0f*t66 + t11*t83 + t20*t82 - 39.72f*t4*t43 + cth*t3*t84;
        out[8] = -t85 - t86 - t87 - t88 - t0*t84 + 19.86f*t0*t43 + cth*t5*t83 + cth*t7*t82 + 19.86f*t3*t47*theta_dot;
        out[9] = t89;
        out[10] = t7*t92 - t5*t90;
        out[11] = t16*t90 + t6*t92 - t0*t89;
        out[12] = -t71 - t72 - t73 - t74 + t1*t93 + t15*t96 + t18*t97 + t2*t95 + t33*t94;
        out[13] = -t85 - t86 - t87 - t88 + t11*t96 + t20*t97 + t3*t93 + t4*t95 + t43*t94;
        out[14] = -64.36f*t99 - 41.24f*t98 - 39.72f*t42 - t0*t95 + cth*t5*t96 + cth*t7*t97;
        out[15] = t100;
        out[16] = t103*t7 - t102*t5;
        out[17] = t104;
        out[18] = -t77;
        out[19] = -t89;
        out[20] = -t100;
        out[21] = 0.0f;
        out[22] = t114*t7 - t109*t5;
        out[23] = t115 + t109*t16 + t114*t6;
        out[24] = t116*t2 + t7*t80 + t15*t5*t79;
        out[25] = t116*t4 + t7*t91 + t11*t5*t79;
        out[26] = t101*t117 + t101*t118 - t0*t116;
        out[27] = t119;
        out[28] = t127*t7 - t131*t5 - 0.454f*phi_dot*t120;
        out[29] = t132 + t127*t6 + t131*t16 - t0*t119;
        out[30] = t100*t2 + t102*t18 + t103*t15;
        out[31] = t100*t4 + t102*t20 + t103*t11;
        out[32] = t104;
        out[33] = t115 + t133;
        out[34] = t132 + t134*t7 - t135*t5;
        out[35] = -0.898f*t42 - 1.184f*t99 - 0.73f*t98 - t0*t133 + cth*t134*t5 + cth*t135*t7;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = cth*t1;
        const float t3 = sinf(psi);
        const float t4 = cth*t3;
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float u = -0.05035247f*p_n3*t0 + 0.05035247f*p_n1*t2 + 0.05035247f*p_n2*t4;
        const float phi = eta[3];
        const float t5 = sinf(phi);
        const float t6 = cth*t5;
        const float t7 = cosf(phi);
        const float t8 = t1*t7;
        const float t9 = t3*t5;
        const float t10 = t0*t9;
        const float t11 = t10 + t8;
        const float t12 = t3*t7;
        const float t13 = t1*t5;
        const float t14 = t0*t13;
        const float t15 = t14 - t12;
        const float v = 0.048496604f*p_n1*t15 + 0.048496604f*p_n2*t11 + 0.048496604f*p_n3*t6;
        const float t16 = cth*t7;
        const float t17 = t0*t8;
        const float t18 = t17 + t9;
        const float t19 = t13 - t0*t3*t7;
        const float t20 = -t19;
        const float w = 0.031075202f*p_n1*t18 + 0.031075202f*p_n2*t20 + 0.031075202f*p_n3*t16;
        const float p_n4 = p[3];
        const float p_ = 2.2271714f*p_n4;
        const float t21 = 1.0f/cth;
        const float t22 = t21*t5;
        const float t23 = 2.739726f*t22;
        const float t24 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float q = p_n6*t23 + t23*t24 + 2.739726f*p_n5*t7;
        const float t25 = t21*t7;
        const float t26 = 1.6891892f*t25;
        const float r = p_n6*t26 + t24*t26 - 1.6891892f*p_n5*t5;
        const float t27 = cth*u;
        const float t28 = q*t22;
        const float t29 = r*t25;
        const float phi_dot = p_ + t0*t28 + t0*t29;
        const float t30 = q*t7;
        const float t31 = r*t5;
        const float theta_dot = t30 - t31;
        const float psi_dot = t28 + t29;
        const float t32 = t0*theta_dot;
        const float t33 = -psi_dot*t4 - t1*t32;
        const float t34 = 19.86f*t2;
        const float t35 = t33*t34;
        const float t36 = 32.18f*t17 + 32.18f*t9;
        const float t37 = cth*theta_dot;
        const float t38 = psi_dot*t19 + t37*t8 - phi_dot*t15;
        const float t39 = t36*t38;
        const float t40 = -20.62f*t12 + 20.62f*t14;
        const float t41 = -t11;
        const float t42 = phi_dot*t18 + psi_dot*t41 + t13*t37;
        const float t43 = t40*t42;
        const float t44 = cth*t32;
        const float t45 = 19.86f*t44;
        const float t46 = psi_dot*t2 - t3*t32;
        const float t47 = 19.86f*t4;
        const float t48 = t46*t47;
        const float t49 = -t35 - t45 - t48;
        const float t50 = cth*cth;
        const float t51 = -32.18f*t13 + 32.18f*t0*t3*t7;
        const float t52 = -t33*t36 - t46*t51 + 32.18f*t50*t7*theta_dot;
        const float t53 = 20.62f*t10 + 20.62f*t8;
        const float t54 = -t33*t40 - t46*t53 + 20.62f*t5*t50*theta_dot;
        const float t55 = t15*t54 + t18*t52 + t2*t49;
        const float t56 = t32*t5;
        const float t57 = -t56 + phi_dot*t16;
        const float t58 = phi_dot*t20 + psi_dot*t15 + t37*t9;
        const float t59 = -t34*t42 - t47*t58 + 19.86f*t0*t57;
        const float t60 = 32.18f*t16;
        const float t61 = -t36*t42 - t51*t58 - t57*t60;
        const float t62 = 20.62f*t6;
        const float t63 = t57*t62;
        const float t64 = t53*t58;
        const float t65 = -t43 - t63 - t64;
        const float t66 = t15*t65 + t18*t61 + t2*t59;
        const float t67 = -phi_dot*t6 - t32*t7;
        const float t68 = phi_dot*t41 + psi_dot*t18 + t12*t37;
        const float t69 = -t34*t38 - t47*t68 + 19.86f*t0*t67;
        const float t70 = t60*t67;
        const float t71 = t51*t68;
        const float t72 = -t39 - t70 - t71;
        const float t73 = -t38*t40 - t53*t68 - t62*t67;
        const float t74 = t15*t73 + t18*t72 + t2*t69;
        const float t75 = 0.5f*t51;
        const float t76 = 0.5f*t40;
        const float t77 = 0.5f*t53;
        const float t78 = 0.5f*t36;
        const float t79 = t38*t75 + t42*t77 + t58*t76 + t68*t78 + 9.93f*t2*t46 + 9.93f*t33*t4;
        const float t80 = t57*t76;
        const float t81 = t67*t78;
        const float t82 = 10.31f*t6;
        const float t83 = t42*t82;
        const float t84 = 16.09f*t16;
        const float t85 = t38*t84;
        const float t86 = 20.62f*v;
        const float t87 = 32.18f*w;
        const float t88 = t18*t86 - t15*t87;
        const float t89 = -t2*t86 + 19.86f*t15*u;
        const float t90 = 19.86f*u;
        const float t91 = t18*t90;
        const float t92 = -t91 + t2*t87;
        const float t93 = t11*t73 + t20*t72 + t4*t69;
        const float t94 = t11*t65 + t20*t61 + t4*t59;
        const float t95 = t11*t54 + t20*t52 + t4*t49;
        const float t96 = t57*t77;
        const float t97 = t67*t75;
        const float t98 = t58*t82;
        const float t99 = t68*t84;
        const float t100 = t20*t86 - t11*t87;
        const float t101 = -t4*t86 + 19.86f*t11*u;
        const float t102 = t20*t90;
        const float t103 = -t102 + t4*t87;
        const float t104 = 9.93f*t50*theta_dot;
        const float t105 = 9.93f*t0;
        const float t106 = t16*t52 + t54*t6 - t0*t49;
        const float t107 = t16*t61 + t6*t65 - t0*t59;
        const float t108 = t16*t72 + t6*t73 - t0*t69;
        const float t109 = t16*t86 - t6*t87;
        const float t110 = 19.86f*t27;
        const float t111 = t0*t86 + t110*t5;
        const float t112 = -t0*t87 - t110*t7;
        const float t113 = t111*t16 + t112*t6 - t0*t109;
        const float t114 = 0.365f*q;
        const float t115 = 1.0f/t50;
        const float t116 = 0.449f*theta_dot*(t115*t0*t0 + 1.0f);
        const float t117 = -phi_dot*t22 + t0*t115*t7*theta_dot;
        const float t118 = -t114 - t116*t7 + 0.449f*t0*t117 + 0.449f*phi_dot*t0*t21*t5;
        const float t119 = 0.592f*r;
        const float t120 = phi_dot*t25;
        const float t121 = 0.449f*t0;
        const float t122 = t120 + t115*t56;
        const float t123 = t119 + t121*t122 - t116*t5 - t120*t121;
        const float t124 = 0.2245f*t37;
        const float t125 = -t5*t86 - t7*t87;
        const float t126 = t5*t5;
        const float t127 = t7*t7;
        const float t128 = -t114*t5 - t119*t7;
        const float t129 = t5*t7;
        const float t130 = 0.365f*t6;
        const float t131 = -t122*t130 + 0.365f*phi_dot*t5*t7;
        const float t132 = 0.449f*p_;
        const float t133 = 0.592f*phi_dot;
        const float t134 = 0.592f*t16;
        const float t135 = -t132 - t122*t134 - t126*t133;
        const float t136 = t131*t7 - t135*t5;
        const float t137 = -t117*t134 - t129*t133;
        const float t138 = t132 - t117*t130 + 0.365f*phi_dot*t127;
        const float t139 = t138*t7 - t137*t5;
        const float t140 = cth*phi_dot;
        const float t141 = -0.1825f*t57*t7 + 0.296f*t127*t140 + 0.296f*t5*t67 + 0.1825f*t126*t140;
        const float t142 = -0.592f*cth*t31 + 0.365f*cth*t30;
        const float t143 = t131*t6 + t135*t16 - t0*t123;
        const float t144 = t137*t16 + t138*t6 - t0*t118;
        out[0] = -t35 - t39 - t43 + t15*t66 + t18*t74 + cth*t1*t55;
        out[1] = -t79 + t11*t66 + t20*t74 + cth*t3*t55;
        out[2] = -t80 - t81 - t83 - t85 - t0*t55 + 9.93f*t0*t33 + cth*t5*t66 + cth*t7*t74 + 9.93f*t1*t50*theta_dot;
        out[3] = t88;
        out[4] = t7*t92 - t5*t89;
        out[5] = t16*t89 + t6*t92 - t0*t88;
        out[6] = -t79 + t15*t94 + t18*t93 + cth*t1*t95;
        out[7] = -t48 - t64 - t71 + t11*t94 + t20*t93 + cth*t3*t95;
        out[8] = -t96 - t97 - t98 - t99 - t0*t95 + 9.93f*t0*t46 + cth*t5*t94 + cth*t7*t93 + 9.93f*t3*t50*theta_dot;
        out[9] = t100;
        out[10] = t103*t7 - t101*t5;
        out[11] = t101*t16 + t103*t6 - t0*t100;
        out[12] = -t80 - t81 - t83 - t85 + t1*t104 + t105*t33 + t106*t2 + t107*t15 + t108*t18;
        out[13] = -t96 - t97 - t98 - t99 + t104*t3 + t105*t46 + t106*t4 + t107*t11 + t108*t20;
        out[14] = -t45 - t63 - t70 - t0*t106 + cth*t107*t5 + cth*t108*t7;
        out[15] = t109;
        out[16] = t112*t7 - t111*t5;
        out[17] = t113;
        out[18] = -t88;
        out[19] = -t100;
        out[20] = -t109;
        out[21] = 0.0f;
        out[22] = t123*t7 - t118*t5;
        out[23] = t124 + t118*t16 + t123*t6;
        out[24] = t125*t2 + t7*t91 + t15*t5*t90;
        out[25] = t102*t7 + t125*t4 + t11*t5*t90;
        out[26] = t110*t126 + t110*t127 - t0*t125;
        out[27] = t128;
        out[28] = t136*t7 - t139*t5 - 0.227f*phi_dot*t129;
        out[29] = t141 + t136*t6 + t139*t16 - t0*t128;
        out[30] = t109*t2 + t111*t18 + t112*t15;
        out[31] = t109*t4 + t11*t112 + t111*t20;
        out[32] = t113;
        out[33] = t124 + t142;
        out[34] = t141 + t143*t7 - t144*t5;
        out[35] = -0.449f*t44 - t0*t142 - t130*t57 - t134*t67 + cth*t143*t5 + cth*t144*t7;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 36u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float psi = eta[5];
        const float t1 = cosf(psi);
        const float t2 = 0.05035247f*cth;
        const float t3 = sinf(psi);
        const float p_n1 = p[0];
        const float p_n2 = p[1];
        const float p_n3 = p[2];
        const float u = -0.05035247f*p_n3*t0 + p_n1*t1*t2 + p_n2*t2*t3;
        const float phi = eta[3];
        const float t4 = sinf(phi);
        const float t5 = cth*t4;
        const float t6 = cosf(phi);
        const float t7 = t1*t6;
        const float t8 = t3*t4;
        const float t9 = t7 + t0*t8;
        const float t10 = t1*t4;
        const float t11 = t0*t10 - t3*t6;
        const float v = 0.048496604f*p_n1*t11 + 0.048496604f*p_n2*t9 + 0.048496604f*p_n3*t5;
        const float t12 = cth*t6;
        const float t13 = t8 + t0*t7;
        const float t14 = -t10 + t0*t3*t6;
        const float w = 0.031075202f*p_n1*t13 + 0.031075202f*p_n2*t14 + 0.031075202f*p_n3*t12;
        const float p_n4 = p[3];
        const float p_ = 2.2271714f*p_n4;
        const float t15 = 1.0f/cth;
        const float t16 = t15*t4;
        const float t17 = 2.739726f*t16;
        const float t18 = p_n4*t0;
        const float p_n5 = p[4];
        const float p_n6 = p[5];
        const float q = p_n6*t17 + t17*t18 + 2.739726f*p_n5*t6;
        const float t19 = t15*t6;
        const float t20 = 1.6891892f*t19;
        const float r = p_n6*t20 + t18*t20 - 1.6891892f*p_n5*t4;
        const float t21 = 141.0f*fabsf(u) + 13.7f;
        const float t22 = cth*cth;
        const float t23 = t21*t22;
        const float t24 = 217.0f*fabsf(v);
        const float t25 = 190.0f*fabsf(w) + 33.0f;
        const float t26 = t11*t24;
        const float t27 = t13*t25;
        const float t28 = t14*t27 + t26*t9 + t1*t23*t3;
        const float t29 = cth*t0*t21;
        const float t30 = t12*t27 + t26*t5 - t1*t29;
        const float t31 = -t29*t3 + t12*t14*t25 + t24*t5*t9;
        const float t32 = t0*t0;
        const float t33 = t4*t4;
        const float t34 = t22*t33;
        const float t35 = t6*t6;
        const float t36 = t22*t35;
        const float t37 = 1.19f*fabsf(p_);
        const float t38 = -t0*t37;
        const float t39 = 1.5f*fabsf(r);
        const float t40 = 0.47f*fabsf(q) + 0.8f;
        const float t41 = t5*t6;
        const float t42 = t40*t41 - t39*t41;
        out[0] = t23*t1*t1 + t24*t11*t11 + t25*t13*t13;
        out[1] = t28;
        out[2] = t30;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t28;
        out[7] = t23*t3*t3 + t24*t9*t9 + t25*t14*t14;
        out[8] = t31;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t30;
        out[13] = t31;
        out[14] = t21*t32 + t24*t34 + t25*t36;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = t37;
        out[22] = 0.0f;
        out[23] = t38;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t33*t39 + t35*t40;
        out[29] = t42;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t38;
        out[34] = t42;
        out[35] = t32*t37 + t34*t40 + t36*t39;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 36u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 36u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p_b, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float z = eta[2];
        const float phi = eta[3];
        const float theta = eta[4];
        const float p_b1 = p_b[0];
        const float p_b2 = p_b[1];
        const float p_b3 = p_b[2];
        const float p_b4 = p_b[3];
        const float p_b5 = p_b[4];
        const float p_b6 = p_b[5];
        out[0] = -0.982f*z + 0.025176235f*p_b1*p_b1 + 0.024248302f*p_b2*p_b2 + 0.015537601f*p_b3*p_b3 + 1.369863f*p_b5*p_b5 + 0.8445946f*p_b6*p_b6 + 1.1135857f*p_b4*p_b4 - 1.31588f*cosf(phi)*cosf(theta);
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 1u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 1u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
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
        const float z = eta[2];
        out[0] = -0.982f*z + 0.025176235f*p_b1*p_b1 + 0.024248302f*p_b2*p_b2 + 0.015537601f*p_b3*p_b3 + 1.369863f*p_b5*p_b5 + 0.8445946f*p_b6*p_b6 + 1.1135857f*p_n4*p_n4 - 1.31588f*cth*t5;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 1u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 1u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}

int bluerov2_heavy_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        bluerov2_heavy_analysis_f32_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NULL;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(eta, 6u) || !bluerov2_heavy_analysis_f32_finite_(p, 6u) || !bluerov2_heavy_analysis_f32_finite_(tau, 6u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= BLUEROV2_HEAVY_F32_SINGULAR_COS_THRESHOLD)) {
            bluerov2_heavy_analysis_f32_zero_(out, 12u);
            return BLUEROV2_HEAVY_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float psi = eta[5];
        const float t2 = cosf(psi);
        const float t3 = cth*t2;
        const float p_n1 = p[0];
        const float t4 = p_n1*t3;
        const float t5 = sinf(psi);
        const float t6 = cth*t5;
        const float p_n2 = p[1];
        const float t7 = p_n2*t6;
        const float u = -0.05035247f*t1 + 0.05035247f*t4 + 0.05035247f*t7;
        const float phi = eta[3];
        const float t8 = sinf(phi);
        const float t9 = cth*p_n3;
        const float t10 = t8*t9;
        const float t11 = cosf(phi);
        const float t12 = t11*t2;
        const float t13 = t5*t8;
        const float t14 = t12 + t0*t13;
        const float t15 = p_n2*t14;
        const float t16 = t11*t5;
        const float t17 = t2*t8;
        const float t18 = -t16 + t0*t17;
        const float t19 = p_n1*t18;
        const float v = 0.048496604f*t10 + 0.048496604f*t15 + 0.048496604f*t19;
        const float t20 = t11*t9;
        const float t21 = t13 + t0*t12;
        const float t22 = p_n1*t21;
        const float t23 = t17 - t0*t11*t5;
        const float t24 = -t23;
        const float t25 = p_n2*t24;
        const float w = 0.031075202f*t20 + 0.031075202f*t22 + 0.031075202f*t25;
        const float p_n4 = p[3];
        const float p_ = 2.2271714f*p_n4;
        const float p_n5 = p[4];
        const float t26 = p_n5*t11;
        const float t27 = 1.0f/cth;
        const float t28 = t27*t8;
        const float p_n6 = p[5];
        const float t29 = p_n6*t28;
        const float t30 = p_n4*t0;
        const float t31 = t28*t30;
        const float q = 2.739726f*t26 + 2.739726f*t29 + 2.739726f*t31;
        const float t32 = p_n5*t8;
        const float t33 = t11*t27;
        const float t34 = p_n6*t33;
        const float t35 = t30*t33;
        const float r = -1.6891892f*t32 + 1.6891892f*t34 + 1.6891892f*t35;
        const float t36 = cth*u;
        const float x_dot = t18*v + t2*t36 + t21*w;
        const float y_dot = t14*v + t24*w + t36*t5;
        const float t37 = cth*t8;
        const float t38 = cth*t11;
        const float z_dot = t37*v + t38*w - t0*u;
        const float t39 = q*t28;
        const float t40 = r*t33;
        const float phi_dot = p_ + t0*t39 + t0*t40;
        const float t41 = q*t11;
        const float t42 = r*t8;
        const float theta_dot = t41 - t42;
        const float psi_dot = t39 + t40;
        const float t43 = 141.0f*fabsf(u) + 13.7f;
        const float t44 = cth*cth;
        const float t45 = t43*t44;
        const float t46 = 217.0f*fabsf(v);
        const float t47 = 190.0f*fabsf(w) + 33.0f;
        const float t48 = t0*t43;
        const float t49 = t18*t46;
        const float t50 = t21*t47;
        const float t51 = t37*t49 + t38*t50 - t3*t48;
        const float t52 = t14*t49 + t24*t50 + t2*t45*t5;
        const float t53 = 32.18f*w;
        const float t54 = t18*t53;
        const float t55 = t10 + t15 + t19;
        const float t56 = -t18;
        const float t57 = t20 + t22 + t25;
        const float t58 = t54 + t21*t55 + t56*t57 - 20.62f*t21*v;
        const float t59 = 20.62f*v;
        const float t60 = -t3*t59 + 19.86f*t18*u;
        const float t61 = 19.86f*u;
        const float t62 = t21*t61;
        const float t63 = -t62 + t3*t53;
        const float t64 = t4 + t7 - t1;
        const float t65 = t0*t64;
        const float t66 = cth*t57;
        const float t67 = cth*t55;
        const float t68 = t12*t66 + t17*t67 - t2*t65;
        const float t69 = cth*t64;
        const float t70 = t5*t69;
        const float t71 = t23*t57;
        const float t72 = -t14;
        const float t73 = t55*t72;
        const float t74 = -t48*t6 + t14*t37*t46 + t24*t38*t47;
        const float t75 = t14*t53;
        const float t76 = t75 + t24*t55 + t57*t72 - 20.62f*t24*v;
        const float t77 = -t59*t6 + 19.86f*t14*u;
        const float t78 = t24*t61;
        const float t79 = -t78 + t53*t6;
        const float t80 = t13*t67 + t16*t66 - t5*t65;
        const float t81 = t18*t55 + t2*t69 + t21*t57;
        const float t82 = t0*t0;
        const float t83 = t8*t8;
        const float t84 = t11*t11;
        const float t85 = 19.86f*t36;
        const float t86 = t0*t59 + t8*t85;
        const float t87 = -t0*t53 - t11*t85;
        const float t88 = t38*t59 - t37*t53;
        const float t89 = t37*t87 + t38*t86 - t0*t88;
        const float t90 = t88 + t37*t57 - t38*t55;
        const float t91 = t0*t11;
        const float t92 = t0*t8;
        const float t93 = t69 + t55*t92 + t57*t91;
        const float t94 = 1.19f*fabsf(p_);
        const float t95 = t34 + t35 - t32;
        const float t96 = t26 + t29 + t31;
        const float t97 = t8*t96;
        const float t98 = t11*t95;
        const float t99 = 0.365f*q;
        const float t100 = 0.592f*r;
        const float t101 = t100*t11 + t8*t99;
        const float t102 = t101 - t97 - t98;
        const float t103 = t0*t94;
        const float t104 = 0.365f*cth*t41;
        const float t105 = 0.592f*cth*t42;
        const float t106 = t37*t95;
        const float t107 = t38*t96;
        const float t108 = cth*p_n1;
        const float t109 = cth*p_n2;
        const float t110 = 1.0f/t44;
        const float t111 = p_n6*t110;
        const float t112 = p_n4*(t110*t82 + 1.0f);
        const float t113 = 0.449f*p_;
        const float t114 = 1.5f*fabsf(r);
        const float t115 = t11*t113 - t114*t8;
        const float t116 = 0.47f*fabsf(q) + 0.8f;
        const float t117 = t11*t116 + t113*t8;
        const float t118 = cth*p_n4 + t0*t97 + t0*t98;
        const float t119 = -t11*t53 - t59*t8;
        const float t120 = t103 + t105 - t104;
        const float t121 = t0*t99 + t113*t37 + t114*t38;
        const float t122 = -t0*t100 - t113*t38 + cth*t116*t8;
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
        out[6] = phi_dot*t58 + t18*tau2 + t21*tau3 - psi_dot*(t70 - t71 - t73 + t37*t63 + t38*t60 - t0*(-t54 + t21*t59)) - t51*z_dot - t52*y_dot - theta_dot*(-t68 + t11*t63 - t60*t8) - x_dot*(t45*t2*t2 + t46*t18*t18 + t47*t21*t21) + cth*t2*tau1;
        out[7] = phi_dot*t76 + t14*tau2 + t24*tau3 - psi_dot*(-t81 - t0*(-t75 + t24*t59) + cth*t11*t77 + cth*t79*t8) - t52*x_dot - t74*z_dot - theta_dot*(-t80 + t11*t79 - t77*t8) - y_dot*(t45*t5*t5 + t46*t14*t14 + t47*t24*t24) + cth*t5*tau1;
        out[8] = -phi_dot*t90 - psi_dot*t89 - t0*tau1 - t51*x_dot - t74*y_dot - theta_dot*(t93 + t11*t87 - t8*t86) - z_dot*(t43*t82 + t44*t46*t83 + t44*t47*t84) + cth*t11*tau3 + cth*t8*tau2 + 0.982f;
        out[9] = tau4 - 1.31588f*t37 + r*t96 + t90*z_dot - phi_dot*t94 - psi_dot*(t105 + t107 - t103 - t104 - t106) - q*t95 - t102*theta_dot - t57*v - t58*x_dot - t76*y_dot - w*(-t10 + p_n1*t56 + p_n2*t72);
        out[10] = -1.31588f*t91 + phi_dot*t102 + t11*tau5 - psi_dot*(-t118 + t0*t101 + cth*t11*t115 + cth*t117*t8) - q*(t111*t92 + t112*t8) - r*(t11*t112 + t111*t91) - t8*tau6 - theta_dot*(t11*t117 - t115*t8) - u*(-t9 - p_n1*t0*t2 - p_n2*t0*t5) - v*(t108*t17 + t109*t13 - t1*t8) - w*(t108*t12 + t109*t16 - t1*t11) - x_dot*(t68 + t11*t62 + t119*t3 + t18*t61*t8) - y_dot*(t80 + t11*t78 + t119*t6 + t14*t61*t8) - z_dot*(-t93 - t0*t119 + 19.86f*cth*t83*u + 19.86f*cth*t84*u);
        out[11] = -phi_dot*(t106 - t107 - t120) - psi_dot*(t0*t120 + t121*t38 + t122*t37) - t0*tau4 - t89*z_dot - theta_dot*(t118 + t11*t122 - t121*t8) - u*(-p_n1*t6 + cth*p_n2*t2) - v*(p_n1*t72 + p_n2*t18) - w*(p_n1*t23 + p_n2*t21) - x_dot*(t71 + t73 - t70 + t18*t87 + t21*t86 + t3*t88) - y_dot*(t81 + t14*t87 + t24*t86 + t6*t88) + cth*t11*tau6 + cth*t8*tau5;
    }
    if (!bluerov2_heavy_analysis_f32_finite_(out, 12u)) {
        bluerov2_heavy_analysis_f32_zero_(out, 12u);
        return BLUEROV2_HEAVY_ERR_RANGE;
    }
    return BLUEROV2_HEAVY_OK;
}
