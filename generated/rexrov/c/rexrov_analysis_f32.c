/*
 * rexrov_analysis_f32.c: rexrov (6 DOF), float precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: rexrov_analysis_f32.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "rexrov_analysis_f32.h"

#include <math.h>
#include <stddef.h>

static void rexrov_analysis_f32_zero_(float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0f;
    }
}

static int rexrov_analysis_f32_finite_(const float *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int rexrov_f32_J_inv(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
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
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_potential(const float eta[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float z = eta[2];
        const float phi = eta[3];
        const float theta = eta[4];
        out[0] = 263.51f*z - 5561.478f*cosf(phi)*cosf(theta);
    }
    if (!rexrov_analysis_f32_finite_(out, 1u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_M_eta(const float eta[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = cosf(psi);
        const float phi = eta[3];
        const float t1 = sinf(phi);
        const float t2 = sinf(psi);
        const float t3 = t1*t2;
        const float t4 = cosf(phi);
        const float t5 = t0*t1;
        const float t6 = sinf(theta);
        const float t7 = 6.8773f*t6;
        const float t8 = t0*t4;
        const float t9 = 103.32f*t6;
        const float t10 = -103.32f*t3 - t5*t7 - t8*t9 + 6.8773f*t2*t4 + 2642.66f*cth*t0;
        const float t11 = cth*t0;
        const float t12 = t6*t8;
        const float t13 = t12 + t3;
        const float t14 = t2*t4;
        const float t15 = 51.29f*t14;
        const float t16 = t5*t6;
        const float t17 = -t15 - 103.32f*t11 + 51.29f*t16 + 5522.77f*t12 + 5522.77f*t3;
        const float t18 = t16 - t14;
        const float t19 = 51.29f*t3;
        const float t20 = t19 - 3084.87f*t14 - 6.8773f*t11 + 51.29f*t12 + 3084.87f*t16;
        const float t21 = cth*t2;
        const float t22 = t3*t6;
        const float t23 = t22 + t8;
        const float t24 = -t5 + t2*t4*t6;
        const float t25 = cth*t4;
        const float t26 = cth*t1;
        const float t27 = 409.44f*t6;
        const float t28 = 6.1112f*t6;
        const float t29 = -409.44f*t14 + 6.1112f*t3 + 8.5426f*t11 + t27*t5 + t28*t8;
        const float t30 = -386.42f*t12 - 386.42f*t3 - 165.54f*t11 - 5.8488f*t16 + 5.8488f*t2*t4;
        const float t31 = -7.8033f*t11 - 62.726f*t14 + 10.7745f*t12 + 10.7745f*t3 + 62.726f*t16;
        const float t32 = -6.8773f*t8 - t14*t9 - t3*t7 + 103.32f*t0*t1 + 2642.66f*cth*t2;
        const float t33 = t14*t6;
        const float t34 = -5522.77f*t5 - 103.32f*t21 + 51.29f*t8 + 5522.77f*t33 + t19*t6;
        const float t35 = -6.8773f*t21 - 51.29f*t5 + 3084.87f*t22 + 3084.87f*t8 + t15*t6;
        const float t36 = -6.1112f*t5 + 409.44f*t8 + 8.5426f*t21 + t14*t28 + t27*t3;
        const float t37 = -386.42f*t33 - 165.54f*t21 - 5.8488f*t22 - 5.8488f*t8 + 386.42f*t0*t1;
        const float t38 = -7.8033f*t21 - 10.7745f*t5 + 10.7745f*t33 + 62.726f*t22 + 62.726f*t8;
        const float t39 = -2642.66f*t6 - 6.8773f*t26 - 103.32f*t25;
        const float t40 = t9 + 51.29f*t26 + 5522.77f*t25;
        const float t41 = t7 + 51.29f*t25 + 3084.87f*t26;
        const float t42 = 8.5426f*t6;
        const float t43 = -t42 + 6.1112f*t25 + 409.44f*t26;
        const float t44 = 5.8488f*t26;
        const float t45 = 386.42f*t4;
        const float t46 = -t44 + 165.54f*t6 - cth*t45;
        const float t47 = 62.726f*t1;
        const float t48 = 10.7745f*t25 + 7.8033f*t6 + cth*t47;
        const float t49 = -11.467f*t4 + 12.391f*t1;
        const float t50 = -1060.29f*t6 - 12.391f*t25 - 11.467f*t26;
        const float t51 = -165.54f*t4 + 7.8033f*t1;
        const float t52 = -t45 - 10.7745f*t1;
        const float t53 = -t47 - 5.8488f*t4;
        const float t54 = -915.55f*t1 + 1.4838f*t4;
        const float t55 = 1.4838f*t1;
        const float t56 = -t55 + 1636.89f*t4;
        const float t57 = -t42 - 7.8033f*t25 - 165.54f*t26;
        const float t58 = -t28 - 386.42f*t26 + 10.7745f*cth*t4;
        const float t59 = -t27 - t44 + 62.726f*cth*t4;
        const float t60 = 12.391f*t6 + 915.55f*t25 + cth*t55;
        const float t61 = 11.467f*t6 + 1636.89f*t26 + 1.4838f*cth*t4;
        out[0] = t10*t11 + t13*t17 + t18*t20;
        out[1] = t10*t21 + t17*t24 + t20*t23;
        out[2] = t17*t25 + t20*t26 - t10*t6;
        out[3] = t29;
        out[4] = t30*t4 - t1*t31;
        out[5] = t25*t31 + t26*t30 - t29*t6;
        out[6] = t11*t32 + t13*t34 + t18*t35;
        out[7] = t21*t32 + t23*t35 + t24*t34;
        out[8] = t25*t34 + t26*t35 - t32*t6;
        out[9] = t36;
        out[10] = t37*t4 - t1*t38;
        out[11] = t25*t38 + t26*t37 - t36*t6;
        out[12] = t11*t39 + t13*t40 + t18*t41;
        out[13] = t21*t39 + t23*t41 + t24*t40;
        out[14] = t25*t40 + t26*t41 - t39*t6;
        out[15] = t43;
        out[16] = t4*t46 - t1*t48;
        out[17] = t25*t48 + t26*t46 - t43*t6;
        out[18] = t29;
        out[19] = t36;
        out[20] = t43;
        out[21] = 1060.29f;
        out[22] = t49;
        out[23] = t50;
        out[24] = t11*t51 + t13*t52 + t18*t53;
        out[25] = t21*t51 + t23*t53 + t24*t52;
        out[26] = t25*t52 + t26*t53 - t51*t6;
        out[27] = t49;
        out[28] = t4*t56 - t1*t54;
        out[29] = t25*t54 + t26*t56 - t49*t6;
        out[30] = t11*t57 + t13*t58 + t18*t59;
        out[31] = t21*t57 + t23*t59 + t24*t58;
        out[32] = t25*t58 + t26*t59 - t57*t6;
        out[33] = t50;
        out[34] = t4*t61 - t1*t60;
        out[35] = t25*t60 + t26*t61 - t50*t6;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = sinf(psi);
        const float psi_dot = eta_dot[5];
        const float t1 = cth*psi_dot;
        const float t2 = t0*t1;
        const float t3 = cosf(psi);
        const float t4 = sinf(theta);
        const float theta_dot = eta_dot[4];
        const float t5 = t4*theta_dot;
        const float t6 = -t2 - t3*t5;
        const float phi = eta[3];
        const float t7 = sinf(phi);
        const float t8 = t0*t7;
        const float t9 = cosf(phi);
        const float t10 = t3*t7;
        const float t11 = 6.8773f*t4;
        const float t12 = t3*t9;
        const float t13 = 103.32f*t4;
        const float t14 = -103.32f*t8 - t10*t11 - t12*t13 + 6.8773f*t0*t9 + 2642.66f*cth*t3;
        const float t15 = cth*t3;
        const float t16 = t0*t9;
        const float t17 = t10*t4;
        const float t18 = t12*t4;
        const float t19 = -3084.87f*t16 - 6.8773f*t15 + 51.29f*t18 + 51.29f*t8 + 3084.87f*t17;
        const float t20 = cth*theta_dot;
        const float t21 = t10*t20;
        const float t22 = t18 + t8;
        const float phi_dot = eta_dot[3];
        const float t23 = phi_dot*t22;
        const float t24 = t4*t8;
        const float t25 = -t12 - t24;
        const float t26 = psi_dot*t25;
        const float t27 = t21 + t23 + t26;
        const float t28 = -51.29f*t16 - 103.32f*t15 + 51.29f*t17 + 5522.77f*t18 + 5522.77f*t8;
        const float t29 = t12*t20;
        const float t30 = t17 - t0*t9;
        const float t31 = -phi_dot*t30;
        const float t32 = t16*t4;
        const float t33 = t10 - t32;
        const float t34 = psi_dot*t33;
        const float t35 = t29 + t31 + t34;
        const float t36 = t1*t3;
        const float t37 = t36 - t0*t5;
        const float t38 = -6.8773f*t12 - t11*t8 - t13*t16 + 103.32f*t3*t7 + 2642.66f*cth*t0;
        const float t39 = t20*t8;
        const float t40 = -phi_dot*t33;
        const float t41 = psi_dot*t30;
        const float t42 = t39 + t40 + t41;
        const float t43 = cth*t0;
        const float t44 = -6.8773f*t43 - 51.29f*t10 + 51.29f*t32 + 3084.87f*t12 + 3084.87f*t24;
        const float t45 = t16*t20;
        const float t46 = psi_dot*t22;
        const float t47 = phi_dot*t25;
        const float t48 = t45 + t46 + t47;
        const float t49 = -5522.77f*t10 - 103.32f*t43 + 51.29f*t12 + 51.29f*t24 + 5522.77f*t32;
        const float t50 = t14*t37 + t19*t42 + t27*t44 + t28*t48 + t35*t49 + t38*t6;
        const float t51 = cth*t7;
        const float t52 = cth*t9;
        const float t53 = -2642.66f*t4 - 6.8773f*t51 - 103.32f*t52;
        const float t54 = cth*phi_dot;
        const float t55 = t54*t9 - t5*t7;
        const float t56 = t54*t7;
        const float t57 = -t56 - t5*t9;
        const float t58 = t13 + 51.29f*t51 + 5522.77f*t52;
        const float t59 = t11 + 51.29f*t52 + 3084.87f*t51;
        const float t60 = t19*t55 + t27*t59 + t28*t57 + t35*t58 + t53*t6 - t14*t20;
        const float t61 = 8.5426f*t4;
        const float t62 = t61*theta_dot;
        const float t63 = -8.5426f*t2 + 6.1112f*t29 + 6.1112f*t31 + 6.1112f*t34 + 409.44f*t21 + 409.44f*t23 + 409.44f*t26 - t3*t62;
        const float t64 = -165.54f*t9 + 7.8033f*t7;
        const float t65 = -386.42f*t18 - 386.42f*t8 - 165.54f*t15 - 5.8488f*t17 + 5.8488f*t0*t9;
        const float t66 = phi_dot*t7;
        const float t67 = -7.8033f*t15 - 62.726f*t16 + 10.7745f*t18 + 10.7745f*t8 + 62.726f*t17;
        const float t68 = phi_dot*t9;
        const float t69 = 62.726f*t7;
        const float t70 = -t69 - 5.8488f*t9;
        const float t71 = 386.42f*t9;
        const float t72 = -t71 - 10.7745f*t7;
        const float t73 = t27*t70 + t35*t72 + t6*t64 - t65*t66 - t67*t68;
        const float t74 = -t61 - 7.8033f*t52 - 165.54f*t51;
        const float t75 = 409.44f*t4;
        const float t76 = 6.1112f*t4;
        const float t77 = -t76 - 386.42f*t51 + 10.7745f*cth*t9;
        const float t78 = 5.8488f*t51;
        const float t79 = -t75 - t78 + 62.726f*cth*t9;
        const float t80 = t27*t79 + t35*t77 + t55*t65 + t57*t67 + t6*t74 - t20*(-409.44f*t16 + 6.1112f*t8 + 8.5426f*t15 + t10*t75 + t12*t76);
        const float t81 = t37*t53 + t42*t59 + t44*t55 + t48*t58 + t49*t57 - t20*t38;
        const float t82 = 6.1112f*t45 + 6.1112f*t46 + 6.1112f*t47 + 409.44f*t39 + 409.44f*t40 + 409.44f*t41 + 8.5426f*t36 - t0*t62;
        const float t83 = -386.42f*t32 - 165.54f*t43 - 5.8488f*t12 - 5.8488f*t24 + 386.42f*t3*t7;
        const float t84 = -7.8033f*t43 - 10.7745f*t10 + 10.7745f*t32 + 62.726f*t12 + 62.726f*t24;
        const float t85 = t37*t64 + t42*t70 + t48*t72 - t66*t83 - t68*t84;
        const float t86 = t37*t74 + t42*t79 + t48*t77 + t55*t83 + t57*t84 - t20*(-6.1112f*t10 + 409.44f*t12 + 8.5426f*t43 + t16*t76 + t75*t8);
        const float t87 = 2.0f*t20;
        const float t88 = 2.0f*t55;
        const float t89 = 2.0f*t57;
        const float t90 = t7*theta_dot;
        const float t91 = t9*theta_dot;
        const float t92 = -8.5426f*t20 - 6.1112f*t56 - t75*t90 - t76*t91 + 409.44f*cth*phi_dot*t9;
        const float t93 = -t78 + 165.54f*t4 - cth*t71;
        const float t94 = 10.7745f*t52 + 7.8033f*t4 + cth*t69;
        const float t95 = t55*t70 + t57*t72 - t20*t64 - t66*t93 - t68*t94;
        const float t96 = t55*t79 + t55*t93 + t57*t77 + t57*t94 - t20*t74 - t20*(-t61 + 6.1112f*t52 + 409.44f*t51);
        const float t97 = 11.467f*t66 + 12.391f*t68;
        const float t98 = 12.391f*t7;
        const float t99 = 11.467f*t9;
        const float t100 = 11.467f*t4;
        const float t101 = 12.391f*t4;
        const float t102 = -1060.29f*t20 + t100*t90 + t101*t91 + t54*t98 - t54*t99;
        const float t103 = -915.55f*t7 + 1.4838f*t9;
        const float t104 = 1.4838f*t7;
        const float t105 = -t104 + 1636.89f*t9;
        const float t106 = t101 + 915.55f*t52 + cth*t104;
        const float t107 = t100 + 1636.89f*t51 + 1.4838f*cth*t9;
        const float t108 = t103*t57 + t105*t55 - t106*t68 - t107*t66 - t20*(t98 - t99);
        out[0] = 2.0f*t14*t6 + 2.0f*t19*t27 + 2.0f*t28*t35;
        out[1] = t50;
        out[2] = t60;
        out[3] = t63;
        out[4] = t73;
        out[5] = t80;
        out[6] = t50;
        out[7] = 2.0f*t37*t38 + 2.0f*t42*t44 + 2.0f*t48*t49;
        out[8] = t81;
        out[9] = t82;
        out[10] = t85;
        out[11] = t86;
        out[12] = t60;
        out[13] = t81;
        out[14] = t58*t89 + t59*t88 - t53*t87;
        out[15] = t92;
        out[16] = t95;
        out[17] = t96;
        out[18] = t63;
        out[19] = t82;
        out[20] = t92;
        out[21] = 0.0f;
        out[22] = t97;
        out[23] = t102;
        out[24] = t73;
        out[25] = t85;
        out[26] = t95;
        out[27] = t97;
        out[28] = -2.0f*t103*t68 - 2.0f*t105*t66;
        out[29] = t108;
        out[30] = t80;
        out[31] = t86;
        out[32] = t96;
        out[33] = t102;
        out[34] = t108;
        out[35] = t106*t89 + t107*t88 - t87*(-1060.29f*t4 - 12.391f*t52 - 11.467f*t51);
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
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
        const float t23 = cth*t5;
        const float t24 = cth*t7;
        const float t25 = -2642.66f*t0 - 6.8773f*t23 - 103.32f*t24;
        const float t26 = t0*theta_dot;
        const float t27 = psi_dot*t2 - t26*t3;
        const float t28 = 6.8773f*t0;
        const float t29 = 103.32f*t0;
        const float t30 = -6.8773f*t8 - t12*t29 - t28*t9 + 103.32f*t1*t5 + 2642.66f*cth*t3;
        const float t31 = -psi_dot*t4 - t1*t26;
        const float t32 = -103.32f*t9 - t13*t28 - t29*t8 + 6.8773f*t3*t7 + 2642.66f*cth*t1;
        const float t33 = -t27*t30 - t31*t32 + cth*t25*theta_dot;
        const float t34 = t29 + 51.29f*t23 + 5522.77f*t24;
        const float t35 = t0*t12;
        const float t36 = -5522.77f*t13 - 103.32f*t4 + 51.29f*t10 + 51.29f*t8 + 5522.77f*t35;
        const float t37 = -51.29f*t12 - 103.32f*t2 + 51.29f*t14 + 5522.77f*t16 + 5522.77f*t9;
        const float t38 = -t27*t36 - t31*t37 + cth*t34*theta_dot;
        const float t39 = t28 + 51.29f*t24 + 3084.87f*t23;
        const float t40 = -6.8773f*t4 - 51.29f*t13 + 51.29f*t35 + 3084.87f*t10 + 3084.87f*t8;
        const float t41 = -3084.87f*t12 - 6.8773f*t2 + 51.29f*t16 + 51.29f*t9 + 3084.87f*t14;
        const float t42 = -t27*t40 - t31*t41 + cth*t39*theta_dot;
        const float t43 = t15*t42 + t17*t38 + t2*t33;
        const float t44 = t0*t22;
        const float t45 = -t44 + phi_dot*t24;
        const float t46 = cth*theta_dot;
        const float t47 = phi_dot*t19 + psi_dot*t15 + t46*t9;
        const float t48 = -t11;
        const float t49 = phi_dot*t17 + psi_dot*t48 + t13*t46;
        const float t50 = -t25*t45 - t30*t47 - t32*t49;
        const float t51 = -t34*t45 - t36*t47 - t37*t49;
        const float t52 = -t39*t45 - t40*t47 - t41*t49;
        const float t53 = t15*t52 + t17*t51 + t2*t50;
        const float t54 = -phi_dot*t23 - t0*t20;
        const float t55 = phi_dot*t48 + psi_dot*t17 + t12*t46;
        const float t56 = psi_dot*t18 + t46*t8 - phi_dot*t15;
        const float t57 = -t25*t54 - t30*t55 - t32*t56;
        const float t58 = -t34*t54 - t36*t55 - t37*t56;
        const float t59 = -t39*t54 - t40*t55 - t41*t56;
        const float t60 = t15*t59 + t17*t58 + t2*t57;
        const float t61 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t62 = 6.1112f*p;
        const float t63 = 386.42f*q;
        const float t64 = 10.7745f*r;
        const float t65 = 103.32f*u;
        const float t66 = 51.29f*v;
        const float t67 = 5522.77f*w;
        const float t68 = t62 + t64 + t66 + t67 - t63 - t65;
        const float t69 = -t68;
        const float t70 = t15*t69 + t17*t61;
        const float t71 = 409.44f*t0;
        const float t72 = 1.0f/cth;
        const float t73 = phi_dot*t72;
        const float t74 = t7*t73;
        const float t75 = 62.726f*t5;
        const float t76 = -t75 - 5.8488f*t7;
        const float t77 = 1.0f/(cth*cth);
        const float t78 = t77*t0*t0 + 1.0f;
        const float t79 = t22*t78;
        const float t80 = 5.8488f*t23;
        const float t81 = -t71 - t80 + 62.726f*cth*t7;
        const float t82 = t74 + t44*t77;
        const float t83 = -409.44f*t79 - t71*t74 - t81*t82 + phi_dot*t5*t76;
        const float t84 = 8.5426f*t0;
        const float t85 = -t84 - 7.8033f*t24 - 165.54f*t23;
        const float t86 = -165.54f*t7 + 7.8033f*t5;
        const float t87 = phi_dot*t5;
        const float t88 = t68 - 8.5426f*t79 + t86*t87 - t74*t84 - t82*t85;
        const float t89 = 6.1112f*t0;
        const float t90 = -t89 - 386.42f*t23 + 10.7745f*cth*t7;
        const float t91 = 386.42f*t7;
        const float t92 = -t91 - 10.7745f*t5;
        const float t93 = 7.8033f*r;
        const float t94 = 6.8773f*v;
        const float t95 = 165.54f*q;
        const float t96 = 103.32f*w;
        const float t97 = 8.5426f*p;
        const float t98 = 2642.66f*u;
        const float t99 = t97 + t98 - t93 - t94 - t95 - t96;
        const float t100 = -t99 - 6.1112f*t79 - t74*t89 - t82*t90 + phi_dot*t5*t92;
        const float t101 = t100*t17 + t15*t83 + t2*t88;
        const float t102 = t5*t73;
        const float t103 = phi_dot*t7;
        const float t104 = t20*t78;
        const float t105 = -t102 + t0*t7*t77*theta_dot;
        const float t106 = -6.1112f*t104 + t102*t89 + t103*t92 - t105*t90;
        const float t107 = -t61 - 8.5426f*t104 - t105*t85 + phi_dot*t7*t86 + 8.5426f*phi_dot*t0*t5*t72;
        const float t108 = t93 + t94 + t95 + t96 - t97 - t98;
        const float t109 = -t108 - 409.44f*t104 - t105*t81 + phi_dot*t7*t76 + 409.44f*phi_dot*t0*t5*t72;
        const float t110 = t106*t17 + t107*t2 + t109*t15;
        const float t111 = t11*t42 + t19*t38 + t33*t4;
        const float t112 = t11*t52 + t19*t51 + t4*t50;
        const float t113 = t11*t59 + t19*t58 + t4*t57;
        const float t114 = t11*t69 + t19*t61;
        const float t115 = t100*t19 + t11*t83 + t4*t88;
        const float t116 = t106*t19 + t107*t4 + t109*t11;
        const float t117 = t23*t42 + t24*t38 - t0*t33;
        const float t118 = t23*t52 + t24*t51 - t0*t50;
        const float t119 = t23*t59 + t24*t58 - t0*t57;
        const float t120 = t23*t69 + t24*t61;
        const float t121 = t100*t24 + t23*t83 - t0*t88;
        const float t122 = t106*t24 + t109*t23 - t0*t107;
        const float t123 = -t84 + 6.1112f*t24 + 409.44f*t23;
        const float t124 = -6.1112f*t13 + 409.44f*t8 + 8.5426f*t4 + t12*t89 + t71*t9;
        const float t125 = -409.44f*t12 + 6.1112f*t9 + 8.5426f*t2 + t13*t71 + t8*t89;
        const float t126 = -t124*t27 - t125*t31 + cth*t123*theta_dot;
        const float t127 = -t61 - t123*t54 - t124*t55 - t125*t56;
        const float t128 = t62 + t64 + t66 + t67 - t63 - t65 - t123*t45 - t124*t47 - t125*t49;
        const float t129 = -t0*t126;
        const float t130 = 12.391f*p;
        const float t131 = 1.4838f*q;
        const float t132 = 915.55f*r;
        const float t133 = 7.8033f*u;
        const float t134 = 62.726f*v;
        const float t135 = 10.7745f*w;
        const float t136 = 1060.29f*t0;
        const float t137 = 12.391f*t5;
        const float t138 = 11.467f*t7;
        const float t139 = t137 - t138;
        const float t140 = -t136 - 12.391f*t24 - 11.467f*t23;
        const float t141 = t131 + t132 + t134 + t135 - t130 - t133 - 1060.29f*t79 - t136*t74 - t140*t82 + phi_dot*t139*t5;
        const float t142 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float t143 = t142 - 1060.29f*t104 + t102*t136 + t103*t139 - t105*t140;
        const float t144 = -386.42f*t35 - 165.54f*t4 - 5.8488f*t10 - 5.8488f*t8 + 386.42f*t1*t5;
        const float t145 = -386.42f*t16 - 386.42f*t9 - 165.54f*t2 - 5.8488f*t14 + 5.8488f*t3*t7;
        const float t146 = -t80 + 165.54f*t0 - cth*t91;
        const float t147 = -t68 - t144*t27 - t145*t31 + cth*t146*theta_dot;
        const float t148 = -7.8033f*t4 - 10.7745f*t13 + 10.7745f*t35 + 62.726f*t10 + 62.726f*t8;
        const float t149 = -7.8033f*t2 - 62.726f*t12 + 10.7745f*t16 + 10.7745f*t9 + 62.726f*t14;
        const float t150 = 10.7745f*t24 + 7.8033f*t0 + cth*t75;
        const float t151 = t61 + t150*t46 - t148*t27 - t149*t31;
        const float t152 = t147*t7 - t151*t5;
        const float t153 = -t144*t47 - t145*t49 - t146*t45;
        const float t154 = -t99 - t148*t47 - t149*t49 - t150*t45;
        const float t155 = t153*t7 - t154*t5;
        const float t156 = -t148*t55 - t149*t56 - t150*t54;
        const float t157 = -t108 - t144*t55 - t145*t56 - t146*t54;
        const float t158 = t157*t7 - t156*t5;
        const float t159 = -t142;
        const float t160 = t130 + t133 - t131 - t132 - t134 - t135;
        const float t161 = t160*t7 - t159*t5;
        const float t162 = t0*t73;
        const float t163 = 1.4838f*t5;
        const float t164 = -t163 + 1636.89f*t7;
        const float t165 = 11.467f*t0;
        const float t166 = t165 + 1636.89f*t23 + 1.4838f*cth*t7;
        const float t167 = 11.467f*t79 + t138*t162 + t164*t87 - t166*t82;
        const float t168 = 12.391f*t0 + 915.55f*t24 + cth*t163;
        const float t169 = -915.55f*t5 + 1.4838f*t7;
        const float t170 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float t171 = -t170 - t168*t82 + phi_dot*t169*t5 + 12.391f*t5*t78*theta_dot + 12.391f*phi_dot*t0*t7*t72;
        const float t172 = t167*t7 - t171*t5;
        const float t173 = 12.391f*t104 + t103*t169 - t105*t168 - t137*t162;
        const float t174 = t170 + 11.467f*t104 + t103*t164 - t102*t165 - t105*t166;
        const float t175 = t174*t7 - t173*t5;
        const float t176 = t129 + t147*t23 + t151*t24;
        const float t177 = t153*t23 + t154*t24 - t0*t128;
        const float t178 = t156*t24 + t157*t23 - t0*t127;
        const float t179 = t159*t24 + t160*t23;
        const float t180 = t167*t23 + t171*t24 - t0*t141;
        const float t181 = t173*t24 + t174*t23 - t0*t143;
        out[0] = t15*t53 + t17*t60 + t2*t43;
        out[1] = t11*t53 + t19*t60 + t4*t43;
        out[2] = t23*t53 + t24*t60 - t0*t43;
        out[3] = t70;
        out[4] = t101*t7 - t110*t5;
        out[5] = t101*t23 + t110*t24 - t0*t70;
        out[6] = t111*t2 + t112*t15 + t113*t17;
        out[7] = t11*t112 + t111*t4 + t113*t19;
        out[8] = t112*t23 + t113*t24 - t0*t111;
        out[9] = t114;
        out[10] = t115*t7 - t116*t5;
        out[11] = t115*t23 + t116*t24 - t0*t114;
        out[12] = t117*t2 + t118*t15 + t119*t17;
        out[13] = t11*t118 + t117*t4 + t119*t19;
        out[14] = t118*t23 + t119*t24 - t0*t117;
        out[15] = t120;
        out[16] = t121*t7 - t122*t5;
        out[17] = t121*t23 + t122*t24 - t0*t120;
        out[18] = t126*t2 + t127*t17 + t128*t15;
        out[19] = t11*t128 + t126*t4 + t127*t19;
        out[20] = t129 + t127*t24 + t128*t23;
        out[21] = 0.0f;
        out[22] = t141*t7 - t143*t5;
        out[23] = t141*t23 + t143*t24;
        out[24] = t15*t155 + t152*t2 + t158*t17;
        out[25] = t11*t155 + t152*t4 + t158*t19;
        out[26] = t155*t23 + t158*t24 - t0*t152;
        out[27] = t161;
        out[28] = t172*t7 - t175*t5;
        out[29] = t172*t23 + t175*t24 - t0*t161;
        out[30] = t15*t177 + t17*t178 + t176*t2;
        out[31] = t11*t177 + t176*t4 + t178*t19;
        out[32] = t177*t23 + t178*t24 - t0*t176;
        out[33] = t179;
        out[34] = t180*t7 - t181*t5;
        out[35] = t180*t23 + t181*t24 - t0*t179;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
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
        const float t16 = 748.22f*fabsf(u) + 74.82f;
        const float t17 = cth*cth;
        const float t18 = t16*t17;
        const float t19 = 1821.01f*fabsf(w) + 728.4f;
        const float t20 = 992.53f*fabsf(v) + 69.48f;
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
        const float t34 = 672.0f*fabsf(p) + 268.8f;
        const float t35 = -t0*t34;
        const float t36 = 774.44f*fabsf(q) + 309.77f;
        const float t37 = 523.27f*fabsf(r) + 105.0f;
        const float t38 = t26*t7;
        const float t39 = t36*t38 - t37*t38;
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
        out[21] = t34;
        out[22] = 0.0f;
        out[23] = t35;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t30*t37 + t32*t36;
        out[29] = t39;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t35;
        out[34] = t39;
        out[35] = t29*t34 + t31*t36 + t33*t37;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_g_eta(const float eta[6], float out[6])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL) {
        rexrov_analysis_f32_zero_(out, 6u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u)) {
        rexrov_analysis_f32_zero_(out, 6u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 6u);
            return REXROV_ERR_SINGULAR;
        }
        const float psi = eta[5];
        const float t0 = cosf(psi);
        const float t1 = sinf(theta);
        const float t2 = 263.51f*cth;
        const float t3 = t1*t2;
        const float phi = eta[3];
        const float t4 = sinf(phi);
        const float t5 = sinf(psi);
        const float t6 = t4*t5;
        const float t7 = cosf(phi);
        const float t8 = t0*t7;
        const float t9 = t2*t7;
        const float t10 = t0*t4;
        const float t11 = cth*t4;
        const float t12 = 263.51f*t11;
        const float t13 = 263.51f*cth*cth;
        out[0] = t12*(t1*t10 - t5*t7) + t9*(t6 + t1*t8) - t0*t3;
        out[1] = t12*(t8 + t1*t6) + t9*(-t10 + t1*t5*t7) - t3*t5;
        out[2] = 263.51f*t1*t1 + t13*t4*t4 + t13*t7*t7;
        out[3] = 5561.478f*t11;
        out[4] = 5561.478f*t1*t7;
        out[5] = 0.0f;
    }
    if (!rexrov_analysis_f32_finite_(out, 6u)) {
        rexrov_analysis_f32_zero_(out, 6u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float phi = eta[3];
        const float t0 = sinf(phi);
        const float psi = eta[5];
        const float t1 = sinf(psi);
        const float t2 = t0*t1;
        const float t3 = cosf(phi);
        const float t4 = t1*t3;
        const float t5 = cosf(psi);
        const float t6 = t0*t5;
        const float t7 = sinf(theta);
        const float t8 = 6.1112f*t7;
        const float t9 = t3*t5;
        const float t10 = 409.44f*t7;
        const float t11 = 6.1112f*t4 + 409.44f*t2 + t10*t9 - t6*t8;
        const float phi_dot = eta_dot[3];
        const float t12 = 0.5f*phi_dot;
        const float t13 = 62.726f*t2;
        const float t14 = 10.7745f*t4;
        const float t15 = t6*t7;
        const float t16 = t7*t9;
        const float t17 = t13 + t14 - 10.7745f*t15 + 62.726f*t16;
        const float t18 = 5.8488f*t2;
        const float t19 = 386.42f*t4;
        const float t20 = -t18 - t19 - 5.8488f*t16 + 386.42f*t0*t5*t7;
        const float t21 = 165.54f*cth;
        const float t22 = 386.42f*t2;
        const float t23 = -t22 - 386.42f*t16 - 5.8488f*t15 - t21*t5 + 5.8488f*t1*t3;
        const float t24 = t0*t23;
        const float t25 = 7.8033f*cth;
        const float t26 = 10.7745f*t2;
        const float t27 = t26 - 62.726f*t4 + 10.7745f*t16 + 62.726f*t15 - t25*t5;
        const float t28 = t27*t3;
        const float t29 = t24 + t28 + t0*t17 - t20*t3;
        const float theta_dot = eta_dot[4];
        const float t30 = 0.5f*theta_dot;
        const float t31 = cth*t0;
        const float t32 = cth*t3;
        const float t33 = t23*t3;
        const float t34 = t0*t27;
        const float t35 = cth*t33 + t17*t32 + t20*t31 - cth*t34 - t11*t7;
        const float psi_dot = eta_dot[5];
        const float t36 = 0.5f*psi_dot;
        const float t37 = 6.8773f*t7;
        const float t38 = -6.8773f*t2 - 103.32f*t4 - t37*t9 + 103.32f*t0*t5*t7;
        const float t39 = 5522.77f*t4;
        const float t40 = 51.29f*t2;
        const float t41 = t40 + 51.29f*t16;
        const float t42 = t39 + t41 - 5522.77f*t15;
        const float t43 = 3084.87f*t2;
        const float t44 = 51.29f*t4;
        const float t45 = 51.29f*t15;
        const float t46 = t43 + t44 - t45 + 3084.87f*t16;
        const float t47 = 6.8773f*cth;
        const float t48 = t41 - 3084.87f*t4 + 3084.87f*t15 - t47*t5;
        const float t49 = 103.32f*cth;
        const float t50 = 5522.77f*t2;
        const float t51 = t45 + t50 - t44 + 5522.77f*t16 - t49*t5;
        const float t52 = t31*t46 + t32*t42 + t32*t48 - t31*t51 - t38*t7;
        const float z_dot = eta_dot[2];
        const float t53 = 0.5f*z_dot;
        const float t54 = cth*t38;
        const float t55 = t16 + t2;
        const float t56 = t15 - t1*t3;
        const float t57 = -t56;
        const float t58 = t42*t55 + t46*t56 + t48*t55 + t5*t54 + t51*t57;
        const float x_dot = eta_dot[0];
        const float t59 = 0.5f*x_dot;
        const float t60 = t9 + t2*t7;
        const float t61 = t6 - t1*t3*t7;
        const float t62 = -t61;
        const float t63 = -t60;
        const float t64 = t1*t54 + t42*t62 + t46*t60 + t48*t62 + t51*t63;
        const float y_dot = eta_dot[1];
        const float t65 = 0.5f*y_dot;
        const float t66 = 8.5426f*t7;
        const float t67 = t5*t66;
        const float t68 = 409.44f*cth;
        const float t69 = t6*t68;
        const float t70 = 6.1112f*cth;
        const float t71 = t70*t9;
        const float t72 = t69 + t71 - t67;
        const float t73 = 5.8488f*t6;
        const float t74 = 386.42f*t9;
        const float t75 = -cth*t73 - cth*t74 + 165.54f*t5*t7;
        const float t76 = 7.8033f*t7;
        const float t77 = 62.726f*t6;
        const float t78 = 10.7745f*t9;
        const float t79 = cth*t77 + cth*t78 + t5*t76;
        const float t80 = 8.5426f*cth;
        const float t81 = t5*t80;
        const float t82 = 6.1112f*t2;
        const float t83 = 409.44f*t4;
        const float t84 = t10*t6;
        const float t85 = t8*t9;
        const float t86 = t81 + t82 + t84 + t85 - t83;
        const float t87 = cth*t86 + t24*t7 + t28*t7 + t7*t72 - t31*t75 - t32*t79;
        const float t88 = 2642.66f*t7;
        const float t89 = -t47*t6 - t49*t9 - t5*t88;
        const float t90 = 103.32f*t7;
        const float t91 = 51.29f*t6;
        const float t92 = 5522.77f*t9;
        const float t93 = cth*t91 + cth*t92 + t5*t90;
        const float t94 = 3084.87f*t6;
        const float t95 = 51.29f*t9;
        const float t96 = cth*t94 + cth*t95 + t37*t5;
        const float t97 = -103.32f*t2 - t37*t6 - t9*t90 + 6.8773f*t1*t3 + 2642.66f*cth*t5;
        const float t98 = cth*t97;
        const float t99 = t3*t7;
        const float t100 = t0*t7;
        const float t101 = t98 + t100*t48 + t51*t99 + t7*t89 - cth*t0*t96 - cth*t3*t93;
        const float t102 = cth*t89;
        const float t103 = t7*t97;
        const float t104 = cth*t51;
        const float t105 = cth*t48;
        const float t106 = t102*t5 + t104*t9 + t105*t6 + t55*t93 + t56*t96 - t103*t5;
        const float t107 = t1*t102 + t104*t4 + t105*t2 + t60*t96 + t62*t93 - t1*t103;
        const float t108 = -6.1112f*t6 + 409.44f*t9 + t1*t80 + t10*t2 + t4*t8;
        const float t109 = -t108;
        const float t110 = 62.726f*t9 + t13*t7 + t14*t7 - 7.8033f*cth*t1 - 10.7745f*t0*t5;
        const float t111 = -t110;
        const float t112 = -386.42f*t6 + 5.8488f*t9 + t1*t21 + t18*t7 + t19*t7;
        const float t113 = t0*t111 - t112*t3;
        const float t114 = 2642.66f*cth;
        const float t115 = -103.32f*t6 + 6.8773f*t9 + t2*t37 + t4*t90 - t1*t114;
        const float t116 = t44*t7;
        const float t117 = t116 - t91 + 3084.87f*t9 + t43*t7 - 6.8773f*cth*t1;
        const float t118 = -t117;
        const float t119 = t95 + t40*t7;
        const float t120 = t119 + t39*t7 - 5522.77f*t0*t5 - 103.32f*cth*t1;
        const float t121 = -t120;
        const float t122 = t118*t31 + t121*t32 - t115*t7;
        const float t123 = cth*t115;
        const float t124 = t48*t56 + t5*t98 + t51*t55;
        const float t125 = t124 + t1*t123 + t118*t60 + t121*t62;
        const float t126 = t1*t98;
        const float t127 = -t126 + t118*t56 + t121*t55 + t123*t5 + t48*t63 + t51*t61;
        const float t128 = 6.1112f*t9 + 409.44f*t6 + t2*t8 - 409.44f*t1*t3*t7;
        const float t129 = -t128;
        const float t130 = -t77 - t78 - t26*t7 + 62.726f*t1*t3*t7;
        const float t131 = t73 + t74 + t22*t7 - 5.8488f*t4*t7;
        const float t132 = -t112;
        const float t133 = t0*t132;
        const float t134 = t110*t3;
        const float t135 = t133 + t134 + t0*t130 - t131*t3;
        const float t136 = t129*t7;
        const float t137 = t130*t32;
        const float t138 = t131*t31;
        const float t139 = t132*t32;
        const float t140 = t110*t31;
        const float t141 = 103.32f*t9 + 6.8773f*t6 + t2*t90 - t37*t4;
        const float t142 = t116 - t91 - t92 - t50*t7;
        const float t143 = -t119 - t94 + 3084.87f*t1*t3*t7;
        const float t144 = t117*t32 + t142*t32 + t143*t31 - t120*t31 - t141*t7;
        const float t145 = cth*t141;
        const float t146 = t117*t55 + t120*t57 + t142*t55 + t143*t56 + t145*t5;
        const float t147 = t1*t145 + t117*t62 + t120*t63 + t142*t62 + t143*t60;
        const float t148 = t1*t66;
        const float t149 = t2*t68;
        const float t150 = t4*t70;
        const float t151 = t149 + t150 - t148;
        const float t152 = -cth*t18 - cth*t19 + 165.54f*t1*t7;
        const float t153 = cth*t13 + cth*t14 + t1*t76;
        const float t154 = cth*t108 + t133*t7 + t134*t7 + t151*t7 - t152*t31 - t153*t32;
        const float t155 = -t1*t88 - t2*t47 - t4*t49;
        const float t156 = cth*t39 + cth*t40 + t1*t90;
        const float t157 = cth*t43 + cth*t44 + t1*t37;
        const float t158 = -t115;
        const float t159 = cth*t158;
        const float t160 = t159 + t100*t117 + t120*t99 + t155*t7 - cth*t0*t157 - cth*t156*t3;
        const float t161 = cth*t155;
        const float t162 = t158*t7;
        const float t163 = cth*t120;
        const float t164 = cth*t117;
        const float t165 = t156*t55 + t157*t56 + t161*t5 + t163*t9 + t164*t6 - t162*t5;
        const float t166 = t1*t161 + t156*t62 + t157*t60 + t163*t4 + t164*t2 - t1*t162;
        const float t167 = -t103 + t31*t48 + t32*t51;
        const float t168 = t126 + t117*t56 + t120*t55 + t159*t5 + t48*t60 + t51*t62;
        const float t169 = t124 + t117*t63 + t120*t61 - t1*t159;
        const float t170 = t0*t70 - 409.44f*cth*t3;
        const float t171 = -t170;
        const float t172 = 10.7745f*t0;
        const float t173 = cth*t172;
        const float t174 = -62.726f*cth*t3;
        const float t175 = -t173 - t174;
        const float t176 = t0*t175;
        const float t177 = 386.42f*t0;
        const float t178 = cth*t177;
        const float t179 = 5.8488f*t3;
        const float t180 = cth*t179;
        const float t181 = t178 - t180;
        const float t182 = t181*t3;
        const float t183 = 5.8488f*t0;
        const float t184 = cth*t183;
        const float t185 = 386.42f*t3;
        const float t186 = cth*t185;
        const float t187 = -t184 - t186 + 165.54f*t7;
        const float t188 = t0*t187;
        const float t189 = 62.726f*t0;
        const float t190 = cth*t189;
        const float t191 = 10.7745f*t3;
        const float t192 = t190 + t76 + cth*t191;
        const float t193 = t192*t3;
        const float t194 = t175*t32 + t181*t31 + t187*t32 - t171*t7 - t192*t31;
        const float t195 = t0*t49 - t3*t47;
        const float t196 = -5522.77f*t31 + 51.29f*cth*t3;
        const float t197 = 51.29f*t31;
        const float t198 = -t197 + 3084.87f*cth*t3;
        const float t199 = t37 + 51.29f*t32 + 3084.87f*t31;
        const float t200 = t197 + t90 + 5522.77f*t32;
        const float t201 = t196*t32 + t198*t31 + t199*t32 - t195*t7 - t200*t31;
        const float t202 = cth*t195;
        const float t203 = t196*t55 + t198*t56 + t199*t55 + t200*t57 + t202*t5;
        const float t204 = t1*t202 + t196*t62 + t198*t60 + t199*t62 + t200*t63;
        const float t205 = t80 + t0*t10 + t3*t8;
        const float t206 = -t205;
        const float t207 = t191*t7;
        const float t208 = -t207 + 7.8033f*cth - t189*t7;
        const float t209 = t21 + t183*t7 + t185*t7;
        const float t210 = cth*(-t66 + t0*t68 + t3*t70) + t188*t7 + t193*t7 + t206*t7 - cth*t0*t209 - cth*t208*t3;
        const float t211 = -t88 - t0*t47 - t3*t49;
        const float t212 = cth*t211;
        const float t213 = -t114 + t0*t37 + t3*t90;
        const float t214 = -3084.87f*t100 - 51.29f*t99 + 6.8773f*cth;
        const float t215 = -5522.77f*t99 - 51.29f*t100 + 103.32f*cth;
        const float t216 = t212 + t100*t199 + t200*t99 + t213*t7 - cth*t0*t214 - cth*t215*t3;
        const float t217 = cth*t213;
        const float t218 = t211*t7;
        const float t219 = cth*t200;
        const float t220 = cth*t199;
        const float t221 = t214*t56 + t215*t55 + t217*t5 + t219*t9 + t220*t6 - t218*t5;
        const float t222 = t1*t217 + t2*t220 + t214*t60 + t215*t62 + t219*t4 - t1*t218;
        const float t223 = t199*t56 + t200*t55 + t212*t5;
        const float t224 = t199*t63 + t200*t61 - t1*t212;
        const float t225 = 165.54f*t0 + 7.8033f*t3;
        const float t226 = cth*t5;
        const float t227 = -t179 - t189;
        const float t228 = t177 - t191;
        const float t229 = -t172 - t185;
        const float t230 = 62.726f*t3;
        const float t231 = t183 - t230;
        const float t232 = t225*t226 + t227*t55 + t228*t55 + t229*t57 + t231*t56;
        const float t233 = t0*t25 - t21*t3;
        const float t234 = -t173 - t186;
        const float t235 = -t180 - t190;
        const float t236 = -t10 - t174 - t184;
        const float t237 = -t178 - t8 + 10.7745f*cth*t3;
        const float t238 = t226*t233 + t234*t55 + t235*t56 + t236*t55 + t237*t57;
        const float t239 = cth*t1;
        const float t240 = t225*t239 + t227*t62 + t228*t62 + t229*t63 + t231*t60;
        const float t241 = t233*t239 + t234*t62 + t235*t60 + t236*t62 + t237*t63;
        const float t242 = t227*t32 + t228*t32 + t231*t31 - t225*t7 - t229*t31;
        const float t243 = t234*t32 + t235*t31 + t236*t32 - t233*t7 - cth*t0*t237;
        const float t244 = 11.467f*t0;
        const float t245 = 12.391f*t3;
        const float t246 = t244 + t245;
        const float t247 = 915.55f*t0;
        const float t248 = 1.4838f*t3;
        const float t249 = t248 - t247;
        const float t250 = t249*t3;
        const float t251 = 1.4838f*t0;
        const float t252 = 915.55f*t3;
        const float t253 = -t251 - t252;
        const float t254 = -t251 + 1636.89f*t3;
        const float t255 = t0*t254;
        const float t256 = 1636.89f*t0;
        const float t257 = -t248 - t256;
        const float t258 = t250 + t255 + t0*t253 - t257*t3;
        const float t259 = 1060.29f*cth;
        const float t260 = t244*t7;
        const float t261 = t245*t7;
        const float t262 = t260 + t261 - t259;
        const float t263 = -cth*t247 + 1.4838f*cth*t3;
        const float t264 = cth*t251;
        const float t265 = -t264 + 1636.89f*cth*t3;
        const float t266 = t264 + 12.391f*t7 + cth*t252;
        const float t267 = t266*t3;
        const float t268 = 11.467f*t7 + cth*t248 + cth*t256;
        const float t269 = t0*t268;
        const float t270 = t267 + t269 + t0*t263 - t265*t3;
        const float t271 = -11.467f*cth*t3 + 12.391f*cth*t0;
        const float t272 = t253*t32 + t254*t32 + t257*t31 - t246*t7 - t249*t31;
        const float t273 = t263*t32 + t265*t31 + t268*t32 - t271*t7 - cth*t0*t266;
        const float t274 = -165.54f*t3 + 7.8033f*t0;
        const float t275 = cth*t6;
        const float t276 = cth*t9;
        const float t277 = -t80 + t3*t76 + 165.54f*t0*t7;
        const float t278 = -t66 - t0*t21 - t25*t3;
        const float t279 = -t207 - t70 + 386.42f*t0*t7;
        const float t280 = -t68 - t230*t7 + 5.8488f*t0*t7;
        const float t281 = t226*t277 + t236*t275 + t237*t276 + t279*t55 + t280*t56 - t278*t5*t7;
        const float t282 = cth*t2;
        const float t283 = cth*t4;
        const float t284 = t236*t282 + t237*t283 + t239*t277 + t279*t62 + t280*t60 - t1*t278*t7;
        const float t285 = cth*t274;
        const float t286 = cth*t278;
        const float t287 = t286 + t100*t236 + t237*t99 + t277*t7 - t279*t32 - t280*t31;
        const float t288 = 11.467f*cth - t248*t7 - t256*t7;
        const float t289 = 12.391f*cth - t251*t7 - t252*t7;
        const float t290 = cth*(-1060.29f*t7 - cth*t244 - cth*t245) + t262*t7 + t267*t7 + t269*t7 - t288*t31 - t289*t32;
        const float t291 = t227*t56 + t229*t55 + t285*t5;
        const float t292 = t227*t63 + t229*t61 - t1*t285;
        out[0] = 0.0f;
        out[1] = 0.0f;
        out[2] = 0.0f;
        out[3] = t11*t12 + t35*t36 + t52*t53 + t58*t59 + t64*t65 - t29*t30;
        out[4] = t106*t59 + t107*t65 + t12*t72 + t30*(t3*t75 - t0*t79) - t101*t53 - t36*t87;
        out[5] = t109*t12 + t122*t53 + t125*t65 + t127*t59 + t36*(t111*t32 + t112*t31 - t109*t7) - t113*t30;
        out[6] = 0.0f;
        out[7] = 0.0f;
        out[8] = 0.0f;
        out[9] = t12*t129 + t144*t53 + t146*t59 + t147*t65 + t36*(t137 + t138 + t139 - t136 - t140) - t135*t30;
        out[10] = t12*t151 + t165*t59 + t166*t65 + t30*(t152*t3 - t0*t153) - t154*t36 - t160*t53;
        out[11] = t12*t86 + t167*t53 + t168*t65 + t169*t59 + t30*(t33 - t34) + t36*(cth*t24 + cth*t28 - t7*t86);
        out[12] = 0.0f;
        out[13] = 0.0f;
        out[14] = 0.0f;
        out[15] = t12*t171 + t194*t36 + t201*t53 + t203*t59 + t204*t65 + t30*(t182 - t176 - t188 - t193);
        out[16] = t12*t206 + t221*t59 + t222*t65 + t30*(t209*t3 - t0*t208) - t210*t36 - t216*t53;
        out[17] = t223*t65 + t224*t59;
        out[18] = -t11*t12 - t146*t65 - t203*t53 - t232*t30 - t238*t36 - t58*t59;
        out[19] = t12*t128 - t147*t65 - t204*t53 - t240*t30 - t241*t36 - t59*t64;
        out[20] = t12*t170 - t144*t65 - t201*t53 - t242*t30 - t243*t36 - t52*t59;
        out[21] = 0.0f;
        out[22] = t258*t30 + t36*(t262 + t270) + t53*(t176 + t188 + t193 - t182 - t205) + t59*(t29 + t72) + t65*(t135 + t151) - t12*t246;
        out[23] = t59*(-t108 - t35) + t65*(t136 + t140 + t86 - t137 - t138 - t139) - t12*t271 - t194*t53 - t272*t30 - t273*t36;
        out[24] = t30*(-t227*t275 - t229*t276 + t274*t5*t7) - t106*t59 - t12*t72 - t165*t65 - t221*t53 - t281*t36;
        out[25] = t30*(-t227*t282 - t229*t283 + t1*t274*t7) - t107*t59 - t12*t151 - t166*t65 - t222*t53 - t284*t36;
        out[26] = t101*t59 + t12*t205 + t160*t65 + t216*t53 + t287*t36 + t30*(t285 + t100*t227 + t229*t99);
        out[27] = t12*t246 + t36*(t259 + t272 - t260 - t261) + t53*(t205 + t242) + t59*(t232 + t67 - t69 - t71) + t65*(t148 + t240 - t149 - t150) - t258*t30;
        out[28] = 0.0f;
        out[29] = t210*t53 + t290*t36 + t30*(cth*(-11.467f*t3 + 12.391f*t0) + t250*t7 + t255*t7) + t59*(t292 + t87) + t65*(t154 + t291) - t12*t262;
        out[30] = t108*t12 + t36*(-t236*t63 - t237*t61 + cth*t1*t278) - t127*t59 - t169*t65 - t224*t53 - t292*t30;
        out[31] = t36*(-t236*t56 - t237*t55 - t286*t5) - t12*t86 - t125*t59 - t168*t65 - t223*t53 - t291*t30;
        out[32] = -t122*t59 - t167*t65;
        out[33] = t12*t271 + t243*t53 + t273*t36 + t59*(t108 + t238) + t65*(t241 + t83 - t81 - t82 - t84 - t85) - t270*t30;
        out[34] = t12*t262 + t30*(t288*t3 - t0*t289) + t59*(t113 + t281) + t65*(t284 + t34 - t33) - t287*t53 - t290*t36;
        out[35] = 0.0f;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || eta_dot == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(eta_dot, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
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
        const float t23 = psi_dot*t2;
        const float t24 = t0*theta_dot;
        const float t25 = t24*t3;
        const float t26 = t23 - t25;
        const float t27 = 6.8773f*t0;
        const float t28 = 103.32f*t0;
        const float t29 = -103.32f*t9 - t13*t27 - t28*t8 + 6.8773f*t3*t7 + 2642.66f*cth*t1;
        const float t30 = -6.8773f*t8 - t12*t28 - t27*t9 + 103.32f*t1*t5 + 2642.66f*cth*t3;
        const float t31 = psi_dot*t4;
        const float t32 = t1*t24;
        const float t33 = -0.5f*t31 - 0.5f*t32;
        const float t34 = -3084.87f*t12 - 6.8773f*t2 + 51.29f*t16 + 51.29f*t9 + 3084.87f*t14;
        const float t35 = cth*theta_dot;
        const float t36 = t35*t9;
        const float t37 = phi_dot*t19;
        const float t38 = psi_dot*t15;
        const float t39 = t36 + t37 + t38;
        const float t40 = t0*t12;
        const float t41 = -6.8773f*t4 - 51.29f*t13 + 51.29f*t40 + 3084.87f*t10 + 3084.87f*t8;
        const float t42 = t13*t35;
        const float t43 = phi_dot*t17;
        const float t44 = -t11;
        const float t45 = psi_dot*t44;
        const float t46 = 0.5f*t42 + 0.5f*t43 + 0.5f*t45;
        const float t47 = -51.29f*t12 - 103.32f*t2 + 51.29f*t14 + 5522.77f*t16 + 5522.77f*t9;
        const float t48 = t12*t35;
        const float t49 = psi_dot*t17;
        const float t50 = phi_dot*t44;
        const float t51 = t48 + t49 + t50;
        const float t52 = -5522.77f*t13 - 103.32f*t4 + 51.29f*t10 + 51.29f*t8 + 5522.77f*t40;
        const float t53 = t35*t8;
        const float t54 = -phi_dot*t15;
        const float t55 = psi_dot*t18;
        const float t56 = 0.5f*t53 + 0.5f*t54 + 0.5f*t55;
        const float t57 = t30*t33 + t41*t46 + t52*t56 - 0.5f*t26*t29 - 0.5f*t34*t39 - 0.5f*t47*t51;
        const float t58 = cth*t5;
        const float t59 = cth*t7;
        const float t60 = -2642.66f*t0 - 6.8773f*t58 - 103.32f*t59;
        const float t61 = 0.5f*t35;
        const float t62 = cth*phi_dot;
        const float t63 = t62*t7;
        const float t64 = t0*t22;
        const float t65 = t63 - t64;
        const float t66 = t5*t62;
        const float t67 = t0*t20;
        const float t68 = -t66 - t67;
        const float t69 = t28 + 51.29f*t58 + 5522.77f*t59;
        const float t70 = t27 + 51.29f*t59 + 3084.87f*t58;
        const float t71 = t29*t61 + t33*t60 + t46*t70 + t56*t69 - 0.5f*t34*t65 - 0.5f*t47*t68;
        const float t72 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p + 62.726f*r + 3084.87f*v;
        const float t73 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p + 10.7745f*r + 5522.77f*w;
        const float t74 = -t73;
        const float t75 = -4.2713f*t31 - 4.2713f*t32 + 204.72f*t42 + 204.72f*t43 + 204.72f*t45 + 3.0556f*t53 + 3.0556f*t54 + 3.0556f*t55;
        const float t76 = -t72;
        const float t77 = -2642.66f*u - 8.5426f*p + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t78 = -t77;
        const float t79 = t15*t78 + t2*t76;
        const float t80 = t17*t77 + t2*t73;
        const float t81 = 62.726f*t5;
        const float t82 = -t81 - 5.8488f*t7;
        const float t83 = 386.42f*t7;
        const float t84 = -t83 - 10.7745f*t5;
        const float t85 = -165.54f*t7 + 7.8033f*t5;
        const float t86 = -7.8033f*t2 - 62.726f*t12 + 10.7745f*t16 + 10.7745f*t9 + 62.726f*t14;
        const float t87 = phi_dot*t7;
        const float t88 = 0.5f*t87;
        const float t89 = -386.42f*t16 - 386.42f*t9 - 165.54f*t2 - 5.8488f*t14 + 5.8488f*t3*t7;
        const float t90 = phi_dot*t5;
        const float t91 = 0.5f*t90;
        const float t92 = t33*t85 + t46*t82 + t56*t84 + t86*t88 + t89*t91;
        const float t93 = 8.5426f*t0;
        const float t94 = -t93 - 7.8033f*t59 - 165.54f*t58;
        const float t95 = 409.44f*t0;
        const float t96 = 5.8488f*t58;
        const float t97 = -t95 - t96 + 62.726f*cth*t7;
        const float t98 = 6.1112f*t0;
        const float t99 = -t98 - 386.42f*t58 + 10.7745f*cth*t7;
        const float t100 = 0.5f*t65;
        const float t101 = 0.5f*t68;
        const float t102 = t33*t94 + t46*t97 + t56*t99 + t61*(-409.44f*t12 + 6.1112f*t9 + 8.5426f*t2 + t13*t95 + t8*t98) - t100*t89 - t101*t86;
        const float t103 = 0.5f*t26;
        const float t104 = 0.5f*t51;
        const float t105 = 0.5f*t39;
        const float t106 = t103*t60 + t104*t69 + t105*t70 + t30*t61 - 0.5f*t41*t65 - 0.5f*t52*t68;
        const float t107 = -4.2713f*t25 + 204.72f*t36 + 204.72f*t37 + 204.72f*t38 + 3.0556f*t48 + 3.0556f*t49 + 3.0556f*t50 + 4.2713f*t23;
        const float t108 = t11*t78 + t4*t76;
        const float t109 = t19*t77 + t4*t73;
        const float t110 = -7.8033f*t4 - 10.7745f*t13 + 10.7745f*t40 + 62.726f*t10 + 62.726f*t8;
        const float t111 = -386.42f*t40 - 165.54f*t4 - 5.8488f*t10 - 5.8488f*t8 + 386.42f*t1*t5;
        const float t112 = t103*t85 + t104*t84 + t105*t82 + t110*t88 + t111*t91;
        const float t113 = t103*t94 + t104*t99 + t105*t97 + t61*(-6.1112f*t13 + 409.44f*t8 + 8.5426f*t4 + t12*t98 + t9*t95) - t100*t111 - t101*t110;
        const float t114 = t58*t74 + t59*t72;
        const float t115 = -204.72f*t63 + 204.72f*t64 + 3.0556f*t66 + 3.0556f*t67 + 4.2713f*t35;
        const float t116 = t58*t78 - t0*t76;
        const float t117 = t59*t77 - t0*t73;
        const float t118 = -t96 + 165.54f*t0 - cth*t83;
        const float t119 = 10.7745f*t59 + 7.8033f*t0 + cth*t81;
        const float t120 = t100*t82 + t101*t84 + t118*t91 + t119*t88 - t61*t85;
        const float t121 = t100*t118;
        const float t122 = t101*t119;
        const float t123 = t100*t97;
        const float t124 = t101*t99;
        const float t125 = t61*t94;
        const float t126 = t61*(-t93 + 6.1112f*t59 + 409.44f*t58);
        const float t127 = t116*t59 + t117*t58 - t0*t114;
        const float t128 = -7.8033f*u - 12.391f*p + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t129 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p + 386.42f*w;
        const float t130 = 5.7335f*t90 + 6.1955f*t87;
        const float t131 = 530.145f*t35;
        const float t132 = 6.1955f*t66;
        const float t133 = 5.7335f*t63;
        const float t134 = 5.7335f*t64;
        const float t135 = 6.1955f*t67;
        const float t136 = t7*t74 - t5*t72;
        const float t137 = t7*t78;
        const float t138 = t5*t77;
        const float t139 = cth*t7*t7;
        const float t140 = cth*t5*t5;
        const float t141 = -t129;
        const float t142 = -t128;
        const float t143 = t141*t5 - t142*t7;
        const float t144 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p;
        const float t145 = -t144;
        const float t146 = t5*t7;
        const float t147 = 1.4838f*t5;
        const float t148 = t100*(-t147 + 1636.89f*t7) + t101*(-915.55f*t5 + 1.4838f*t7) + t88*(12.391f*t0 + 915.55f*t59 + cth*t147) + t91*(11.467f*t0 + 1636.89f*t58 + 1.4838f*cth*t7) - t61*(-11.467f*t7 + 12.391f*t5);
        const float t149 = t141*t59 + t142*t58;
        const float t150 = t144*t58 - t0*t129;
        const float t151 = t145*t59 - t0*t128;
        out[0] = 0.0f;
        out[1] = -t57;
        out[2] = -t71;
        out[3] = -t75 + t15*t74 + t17*t72;
        out[4] = -t92 + t7*t80 - t5*t79;
        out[5] = -t102 - t0*(t15*t74 + t17*t72) + cth*t5*t80 + cth*t7*t79;
        out[6] = t57;
        out[7] = 0.0f;
        out[8] = -t106;
        out[9] = -t107 + t11*t74 + t19*t72;
        out[10] = -t112 + t109*t7 - t108*t5;
        out[11] = -t113 - t0*(t11*t74 + t19*t72) + cth*t108*t7 + cth*t109*t5;
        out[12] = t71;
        out[13] = t106;
        out[14] = 0.0f;
        out[15] = t114 + t115;
        out[16] = -t120 + t117*t7 - t116*t5;
        out[17] = t121 + t122 + t125 + t127 - t123 - t124 - t126;
        out[18] = t75 + t15*t73 + t17*t76;
        out[19] = t107 + t11*t73 + t19*t76;
        out[20] = -t115 + cth*t5*t73 + cth*t7*t76;
        out[21] = 0.0f;
        out[22] = t130 + t128*t7 - t129*t5;
        out[23] = t132 + t134 + t135 - t131 - t133 + t128*t58 + t129*t59;
        out[24] = t92 + t136*t2 + t137*t17 - t138*t15;
        out[25] = t112 + t136*t4 + t137*t19 - t11*t138;
        out[26] = t120 + t139*t78 - t0*t136 - t140*t77;
        out[27] = -t130 - t143;
        out[28] = -t144*t146 - t145*t146;
        out[29] = t148 + t0*t143 + t139*t144 - t140*t145;
        out[30] = t102 + t114*t2 + t116*t17 + t117*t15;
        out[31] = t113 + t11*t117 + t114*t4 + t116*t19;
        out[32] = t123 + t124 + t126 + t127 - t121 - t122 - t125;
        out[33] = t131 + t133 + t149 - t132 - t134 - t135;
        out[34] = -t148 + t151*t7 - t150*t5;
        out[35] = t150*t59 + t151*t58 - t0*t149;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_L(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float t4 = cosf(phi);
        const float t5 = p_n5*t4;
        const float psi = eta[5];
        const float t6 = cosf(psi);
        const float t7 = cth*t6;
        const float p_n1 = p[0];
        const float t8 = p_n1*t7;
        const float t9 = sinf(psi);
        const float t10 = cth*t9;
        const float p_n2 = p[1];
        const float t11 = p_n2*t10;
        const float t12 = cth*t2;
        const float t13 = p_n3*t12;
        const float t14 = cth*t4;
        const float t15 = p_n3*t14;
        const float t16 = 1.0f/cth;
        const float t17 = t16*t2;
        const float p_n6 = p[5];
        const float t18 = p_n6*t17;
        const float t19 = t16*t4;
        const float t20 = p_n6*t19;
        const float p_n4 = p[3];
        const float t21 = p_n4*t0;
        const float t22 = t17*t21;
        const float t23 = t19*t21;
        const float t24 = t2*t9;
        const float t25 = t4*t6;
        const float t26 = t24 + t0*t25;
        const float t27 = p_n1*t26;
        const float t28 = t25 + t0*t24;
        const float t29 = p_n2*t28;
        const float t30 = t4*t9;
        const float t31 = t2*t6;
        const float t32 = -t30 + t0*t31;
        const float t33 = p_n1*t32;
        const float t34 = t31 - t0*t4*t9;
        const float t35 = -t34;
        const float t36 = p_n2*t35;
        const float u = -0.00038138093f*t1 - 2.9489136e-06f*t3 - 3.0824172e-06f*p_n4 + 9.984353e-06f*t15 + 9.984353e-06f*t27 + 9.984353e-06f*t36 + 1.1109436e-06f*t13 + 1.1109436e-06f*t29 + 1.1109436e-06f*t33 + 2.9489136e-06f*t20 + 2.9489136e-06f*t23 + 4.0906067e-05f*t18 + 4.0906067e-05f*t22 + 4.0906067e-05f*t5 + 0.00038138093f*t11 + 0.00038138093f*t8;
        const float v = -2.5200154e-05f*t20 - 2.5200154e-05f*t23 - 0.00013247493f*p_n4 - 1.1109436e-06f*t1 - 2.981637e-06f*t15 - 2.981637e-06f*t27 - 2.981637e-06f*t36 - 2.7360244e-07f*t18 - 2.7360244e-07f*t22 - 2.7360244e-07f*t5 + 2.5200154e-05f*p_n5*t2 + 0.00034230947f*p_n1*t32 + 0.00034230947f*p_n2*t28 + 1.1109436e-06f*cth*p_n1*t6 + 1.1109436e-06f*cth*p_n2*t9 + 0.00034230947f*cth*p_n3*t2;
        const float w = -9.984353e-06f*t1 - 2.981637e-06f*t13 - 2.981637e-06f*t29 - 2.981637e-06f*t33 - 1.9465924e-06f*t20 - 1.9465924e-06f*t23 + 4.6700634e-07f*p_n4 + 1.9465924e-06f*t3 + 9.984353e-06f*t11 + 9.984353e-06f*t8 + 4.453592e-05f*t18 + 4.453592e-05f*t22 + 4.453592e-05f*t5 + 0.00018440242f*t15 + 0.00018440242f*t27 + 0.00018440242f*t36;
        const float t37 = 6.2726394e-06f*p_n4;
        const float p_ = -0.00013247493f*t13 - 0.00013247493f*t29 - 0.00013247493f*t33 - 2.2495666e-05f*t3 - 3.0824172e-06f*t11 - 3.0824172e-06f*t8 + 4.6700634e-07f*t15 + 4.6700634e-07f*t27 + 4.6700634e-07f*t36 + 3.0824172e-06f*t1 + 6.2726394e-06f*t18 + 6.2726394e-06f*t5 + 2.2495666e-05f*t20 + 0.0009946474f*p_n4 + t0*t17*t37 + 2.2495666e-05f*p_n4*t0*t19;
        const float q = t37 - 4.0906067e-05f*t1 - 1.0857324e-06f*t20 - 1.0857324e-06f*t23 - 2.7360244e-07f*t13 - 2.7360244e-07f*t29 - 2.7360244e-07f*t33 + 1.0857324e-06f*t3 + 4.453592e-05f*t15 + 4.453592e-05f*t27 + 4.453592e-05f*t36 + 4.0906067e-05f*t11 + 4.0906067e-05f*t8 + 0.000625609f*t18 + 0.000625609f*t22 + 0.000625609f*t5;
        const float r = -0.0010943204f*t3 - 2.5200154e-05f*t13 - 2.5200154e-05f*t29 - 2.5200154e-05f*t33 - 2.9489136e-06f*t1 - 1.0857324e-06f*t18 - 1.0857324e-06f*t22 - 1.0857324e-06f*t5 - 1.9465924e-06f*t15 - 1.9465924e-06f*t27 - 1.9465924e-06f*t36 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*cth*p_n1*t6 + 2.9489136e-06f*cth*p_n2*t9 + 0.0010943204f*p_n6*t16*t4 + 0.0010943204f*p_n4*t0*t16*t4;
        const float t38 = 748.22f*fabsf(u) + 74.82f;
        const float t39 = cth*cth;
        const float t40 = t38*t39;
        const float t41 = 1821.01f*fabsf(w) + 728.4f;
        const float t42 = 992.53f*fabsf(v) + 69.48f;
        const float t43 = t26*t41;
        const float t44 = t32*t42;
        const float t45 = t28*t44 + t35*t43 + t40*t6*t9;
        const float t46 = t0*t38;
        const float t47 = t12*t44 + t14*t43 - t46*t7;
        const float t48 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t49 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p_ + 10.7745f*r + 5522.77f*w;
        const float t50 = -t49;
        const float t51 = t15 + t27 + t36;
        const float t52 = t13 + t29 + t33;
        const float t53 = t26*t52 - t32*t51;
        const float t54 = -t48;
        const float t55 = -2642.66f*u - 8.5426f*p_ + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t56 = -t55;
        const float t57 = t32*t56 + t54*t7;
        const float t58 = t26*t55 + t49*t7;
        const float t59 = t11 + t8 - t1;
        const float t60 = t0*t59;
        const float t61 = cth*t51;
        const float t62 = cth*t52;
        const float t63 = t25*t61 + t31*t62 - t6*t60;
        const float t64 = cth*t59;
        const float t65 = t64*t9;
        const float t66 = t34*t51;
        const float t67 = -t28;
        const float t68 = t52*t67;
        const float t69 = -t10*t46 + t12*t28*t42 + t14*t35*t41;
        const float t70 = t35*t52 + t51*t67;
        const float t71 = t10*t54 + t28*t56;
        const float t72 = t10*t49 + t35*t55;
        const float t73 = t24*t62 + t30*t61 - t60*t9;
        const float t74 = t26*t51 + t32*t52 + t6*t64;
        const float t75 = t2*t2;
        const float t76 = t4*t4;
        const float t77 = t12*t51;
        const float t78 = t14*t52;
        const float t79 = t12*t50 + t14*t48;
        const float t80 = t14*t55 - t0*t49;
        const float t81 = t12*t56 - t0*t54;
        const float t82 = t64 + t0*t2*t52 + t0*t4*t51;
        const float t83 = t12*t80 + t14*t81 - t0*t79;
        const float t84 = 672.0f*fabsf(p_) + 268.8f;
        const float t85 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t86 = -7.8033f*u - 12.391f*p_ + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t87 = t18 + t22 + t5;
        const float t88 = t2*t87;
        const float t89 = t20 + t23 - t3;
        const float t90 = t4*t89;
        const float t91 = t88 + t90;
        const float t92 = -t0*t84;
        const float t93 = t14*t87;
        const float t94 = t12*t89;
        const float t95 = t4*t50 - t2*t48;
        const float t96 = t4*t56;
        const float t97 = t2*t55;
        const float t98 = -t86;
        const float t99 = -t85;
        const float t100 = t2*t99;
        const float t101 = 774.44f*fabsf(q) + 309.77f;
        const float t102 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t103 = -t102;
        const float t104 = t101*t4 - t103*t2;
        const float t105 = 523.27f*fabsf(r) + 105.0f;
        const float t106 = t102*t4 - t105*t2;
        const float t107 = cth*p_n4 + t0*t88 + t0*t90;
        const float t108 = t92 + t12*t98 + t14*t99;
        const float t109 = t101*t12 + t103*t14 - t0*t86;
        const float t110 = t102*t12 + t105*t14 - t0*t85;
        out[0] = t40*t6*t6 + t41*t26*t26 + t42*t32*t32;
        out[1] = t45;
        out[2] = t47;
        out[3] = -t53 + t26*t48 + t32*t50;
        out[4] = -t63 + t4*t58 - t2*t57;
        out[5] = t65 - t66 - t68 + t12*t58 + t14*t57 - t0*(t26*t48 + t32*t50);
        out[6] = t45;
        out[7] = t40*t9*t9 + t41*t35*t35 + t42*t28*t28;
        out[8] = t69;
        out[9] = -t70 + t28*t50 + t35*t48;
        out[10] = -t73 + t4*t72 - t2*t71;
        out[11] = -t74 - t0*(t28*t50 + t35*t48) + cth*t2*t72 + cth*t4*t71;
        out[12] = t47;
        out[13] = t69;
        out[14] = t38*t0*t0 + t39*t41*t76 + t39*t42*t75;
        out[15] = t77 + t79 - t78;
        out[16] = t82 + t4*t80 - t2*t81;
        out[17] = t83;
        out[18] = t53 + t26*t54 + t32*t49;
        out[19] = t70 + t28*t49 + t35*t54;
        out[20] = t78 - t77 + t12*t49 + t14*t54;
        out[21] = t84;
        out[22] = -t91 + t4*t86 - t2*t85;
        out[23] = t92 + t93 - t94 + t12*t86 + t14*t85;
        out[24] = t63 + t26*t96 + t7*t95 - t32*t97;
        out[25] = t73 + t10*t95 + t35*t96 - t28*t97;
        out[26] = -t82 - t0*t95 + cth*t56*t76 - cth*t55*t75;
        out[27] = t91 - t100 + t4*t98;
        out[28] = t104*t4 - t106*t2;
        out[29] = -t107 - t0*(-t100 + t4*t98) + cth*t104*t2 + cth*t106*t4;
        out[30] = t66 + t68 - t65 + t26*t81 + t32*t80 + t7*t79;
        out[31] = t74 + t10*t79 + t28*t80 + t35*t81;
        out[32] = t83;
        out[33] = t108 + t94 - t93;
        out[34] = t107 + t109*t4 - t110*t2;
        out[35] = t109*t12 + t110*t14 - t0*t108;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_E(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float t4 = cosf(phi);
        const float t5 = p_n5*t4;
        const float psi = eta[5];
        const float t6 = cosf(psi);
        const float t7 = cth*t6;
        const float p_n1 = p[0];
        const float t8 = p_n1*t7;
        const float t9 = sinf(psi);
        const float t10 = cth*t9;
        const float p_n2 = p[1];
        const float t11 = p_n2*t10;
        const float t12 = cth*t2;
        const float t13 = p_n3*t12;
        const float t14 = cth*t4;
        const float t15 = p_n3*t14;
        const float t16 = 1.0f/cth;
        const float t17 = t16*t2;
        const float p_n6 = p[5];
        const float t18 = p_n6*t17;
        const float t19 = t16*t4;
        const float t20 = p_n6*t19;
        const float p_n4 = p[3];
        const float t21 = p_n4*t0;
        const float t22 = t17*t21;
        const float t23 = t19*t21;
        const float t24 = t2*t9;
        const float t25 = t4*t6;
        const float t26 = t0*t25;
        const float t27 = t24 + t26;
        const float t28 = p_n1*t27;
        const float t29 = t0*t24;
        const float t30 = t25 + t29;
        const float t31 = p_n2*t30;
        const float t32 = t4*t9;
        const float t33 = t2*t6;
        const float t34 = t0*t33;
        const float t35 = t34 - t32;
        const float t36 = p_n1*t35;
        const float t37 = t33 - t0*t4*t9;
        const float t38 = -t37;
        const float t39 = p_n2*t38;
        const float u = -0.00038138093f*t1 - 2.9489136e-06f*t3 - 3.0824172e-06f*p_n4 + 9.984353e-06f*t15 + 9.984353e-06f*t28 + 9.984353e-06f*t39 + 1.1109436e-06f*t13 + 1.1109436e-06f*t31 + 1.1109436e-06f*t36 + 2.9489136e-06f*t20 + 2.9489136e-06f*t23 + 4.0906067e-05f*t18 + 4.0906067e-05f*t22 + 4.0906067e-05f*t5 + 0.00038138093f*t11 + 0.00038138093f*t8;
        const float v = -2.5200154e-05f*t20 - 2.5200154e-05f*t23 - 0.00013247493f*p_n4 - 1.1109436e-06f*t1 - 2.981637e-06f*t15 - 2.981637e-06f*t28 - 2.981637e-06f*t39 - 2.7360244e-07f*t18 - 2.7360244e-07f*t22 - 2.7360244e-07f*t5 + 2.5200154e-05f*p_n5*t2 + 0.00034230947f*p_n1*t35 + 0.00034230947f*p_n2*t30 + 1.1109436e-06f*cth*p_n1*t6 + 1.1109436e-06f*cth*p_n2*t9 + 0.00034230947f*cth*p_n3*t2;
        const float w = -9.984353e-06f*t1 - 2.981637e-06f*t13 - 2.981637e-06f*t31 - 2.981637e-06f*t36 - 1.9465924e-06f*t20 - 1.9465924e-06f*t23 + 4.6700634e-07f*p_n4 + 1.9465924e-06f*t3 + 9.984353e-06f*t11 + 9.984353e-06f*t8 + 4.453592e-05f*t18 + 4.453592e-05f*t22 + 4.453592e-05f*t5 + 0.00018440242f*t15 + 0.00018440242f*t28 + 0.00018440242f*t39;
        const float t40 = 6.2726394e-06f*p_n4;
        const float p_ = -0.00013247493f*t13 - 0.00013247493f*t31 - 0.00013247493f*t36 - 2.2495666e-05f*t3 - 3.0824172e-06f*t11 - 3.0824172e-06f*t8 + 4.6700634e-07f*t15 + 4.6700634e-07f*t28 + 4.6700634e-07f*t39 + 3.0824172e-06f*t1 + 6.2726394e-06f*t18 + 6.2726394e-06f*t5 + 2.2495666e-05f*t20 + 0.0009946474f*p_n4 + t0*t17*t40 + 2.2495666e-05f*p_n4*t0*t19;
        const float q = t40 - 4.0906067e-05f*t1 - 1.0857324e-06f*t20 - 1.0857324e-06f*t23 - 2.7360244e-07f*t13 - 2.7360244e-07f*t31 - 2.7360244e-07f*t36 + 1.0857324e-06f*t3 + 4.453592e-05f*t15 + 4.453592e-05f*t28 + 4.453592e-05f*t39 + 4.0906067e-05f*t11 + 4.0906067e-05f*t8 + 0.000625609f*t18 + 0.000625609f*t22 + 0.000625609f*t5;
        const float r = -0.0010943204f*t3 - 2.5200154e-05f*t13 - 2.5200154e-05f*t31 - 2.5200154e-05f*t36 - 2.9489136e-06f*t1 - 1.0857324e-06f*t18 - 1.0857324e-06f*t22 - 1.0857324e-06f*t5 - 1.9465924e-06f*t15 - 1.9465924e-06f*t28 - 1.9465924e-06f*t39 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*cth*p_n1*t6 + 2.9489136e-06f*cth*p_n2*t9 + 0.0010943204f*p_n6*t16*t4 + 0.0010943204f*p_n4*t0*t16*t4;
        const float t41 = q*t17;
        const float t42 = r*t19;
        const float phi_dot = p_ + t0*t41 + t0*t42;
        const float theta_dot = q*t4 - r*t2;
        const float psi_dot = t41 + t42;
        const float t43 = t0*theta_dot;
        const float t44 = -psi_dot*t10 - t43*t6;
        const float t45 = 6.8773f*t0;
        const float t46 = 103.32f*t0;
        const float t47 = -103.32f*t24 - t25*t46 - t33*t45 + 6.8773f*t4*t9 + 2642.66f*cth*t6;
        const float t48 = t44*t47;
        const float t49 = 6.8773f*cth;
        const float t50 = -3084.87f*t32 + 51.29f*t24 + 51.29f*t26 + 3084.87f*t34 - t49*t6;
        const float t51 = cth*theta_dot;
        const float t52 = t33*t51;
        const float t53 = phi_dot*t27;
        const float t54 = -t30;
        const float t55 = psi_dot*t54;
        const float t56 = t52 + t53 + t55;
        const float t57 = t50*t56;
        const float t58 = 103.32f*cth;
        const float t59 = -51.29f*t32 + 51.29f*t34 + 5522.77f*t24 + 5522.77f*t26 - t58*t6;
        const float t60 = t25*t51;
        const float t61 = -phi_dot*t35;
        const float t62 = psi_dot*t37;
        const float t63 = t60 + t61 + t62;
        const float t64 = t59*t63;
        const float t65 = -2642.66f*t0 - 6.8773f*t12 - 103.32f*t14;
        const float t66 = psi_dot*t7;
        const float t67 = t66 - t43*t9;
        const float t68 = -6.8773f*t25 - t24*t45 - t32*t46 + 103.32f*t2*t6 + 2642.66f*cth*t9;
        const float t69 = t67*t68;
        const float t70 = -t48 - t69 + cth*t65*theta_dot;
        const float t71 = t46 + 51.29f*t12 + 5522.77f*t14;
        const float t72 = t0*t32;
        const float t73 = -5522.77f*t33 + 51.29f*t25 + 51.29f*t29 + 5522.77f*t72 - t58*t9;
        const float t74 = -t44*t59 - t67*t73 + cth*t71*theta_dot;
        const float t75 = t45 + 51.29f*t14 + 3084.87f*t12;
        const float t76 = -51.29f*t33 + 51.29f*t72 + 3084.87f*t25 + 3084.87f*t29 - t49*t9;
        const float t77 = -t44*t50 - t67*t76 + cth*t75*theta_dot;
        const float t78 = t27*t74 + t35*t77 + t7*t70;
        const float t79 = phi_dot*t14;
        const float t80 = t2*t43;
        const float t81 = t79 - t80;
        const float t82 = t24*t51;
        const float t83 = phi_dot*t38;
        const float t84 = psi_dot*t35;
        const float t85 = t82 + t83 + t84;
        const float t86 = -t47*t56 - t65*t81 - t68*t85;
        const float t87 = -t56*t59 - t71*t81 - t73*t85;
        const float t88 = t75*t81;
        const float t89 = t76*t85;
        const float t90 = -t57 - t88 - t89;
        const float t91 = t27*t87 + t35*t90 + t7*t86;
        const float t92 = phi_dot*t12;
        const float t93 = -t92 - t4*t43;
        const float t94 = t32*t51;
        const float t95 = psi_dot*t27;
        const float t96 = phi_dot*t54;
        const float t97 = t94 + t95 + t96;
        const float t98 = -t47*t63 - t65*t93 - t68*t97;
        const float t99 = t71*t93;
        const float t100 = t73*t97;
        const float t101 = -t100 - t64 - t99;
        const float t102 = -t50*t63 - t75*t93 - t76*t97;
        const float t103 = t101*t27 + t102*t35 + t7*t98;
        const float t104 = t44*t68 + t47*t67 + t50*t85 + t56*t76 + t59*t97 + t63*t73;
        const float t105 = t44*t65 + t50*t81 + t56*t75 + t59*t93 + t63*t71 - cth*t47*theta_dot;
        const float t106 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t107 = 6.1112f*p_;
        const float t108 = 386.42f*q;
        const float t109 = 10.7745f*r;
        const float t110 = 103.32f*u;
        const float t111 = 51.29f*v;
        const float t112 = 5522.77f*w;
        const float t113 = t107 + t109 + t111 + t112 - t108 - t110;
        const float t114 = -t113;
        const float t115 = 6.1112f*t60 + 6.1112f*t61 + 6.1112f*t62 + 409.44f*t52 + 409.44f*t53 + 409.44f*t55 - 8.5426f*cth*psi_dot*t9 - 8.5426f*t0*t6*theta_dot;
        const float t116 = -165.54f*t4 + 7.8033f*t2;
        const float t117 = t116*t44;
        const float t118 = -386.42f*t24 - 386.42f*t26 - 165.54f*t7 - 5.8488f*t34 + 5.8488f*t4*t9;
        const float t119 = -7.8033f*t7 - 62.726f*t32 + 10.7745f*t24 + 10.7745f*t26 + 62.726f*t34;
        const float t120 = 62.726f*t2;
        const float t121 = -t120 - 5.8488f*t4;
        const float t122 = t121*t56;
        const float t123 = 386.42f*t4;
        const float t124 = -t123 - 10.7745f*t2;
        const float t125 = t124*t63;
        const float t126 = 409.44f*t0;
        const float t127 = phi_dot*t19;
        const float t128 = 1.0f/(cth*cth);
        const float t129 = t128*t0*t0 + 1.0f;
        const float t130 = t129*theta_dot;
        const float t131 = t130*t2;
        const float t132 = 5.8488f*t12;
        const float t133 = -t126 - t132 + 62.726f*cth*t4;
        const float t134 = t127 + t128*t80;
        const float t135 = -409.44f*t131 - t126*t127 - t133*t134 + phi_dot*t121*t2;
        const float t136 = 8.5426f*t0;
        const float t137 = -t136 - 7.8033f*t14 - 165.54f*t12;
        const float t138 = phi_dot*t2;
        const float t139 = t113 - 8.5426f*t131 + t116*t138 - t127*t136 - t134*t137;
        const float t140 = 6.1112f*t0;
        const float t141 = -t140 - 386.42f*t12 + 10.7745f*cth*t4;
        const float t142 = 7.8033f*r;
        const float t143 = 6.8773f*v;
        const float t144 = 165.54f*q;
        const float t145 = 103.32f*w;
        const float t146 = 8.5426f*p_;
        const float t147 = 2642.66f*u;
        const float t148 = t146 + t147 - t142 - t143 - t144 - t145;
        const float t149 = -t148 - 6.1112f*t131 - t127*t140 - t134*t141 + phi_dot*t124*t2;
        const float t150 = t135*t35 + t139*t7 + t149*t27;
        const float t151 = phi_dot*t17;
        const float t152 = phi_dot*t4;
        const float t153 = t130*t4;
        const float t154 = -t151 + t0*t128*t4*theta_dot;
        const float t155 = -6.1112f*t153 + t124*t152 + t140*t151 - t141*t154;
        const float t156 = -t106 - 8.5426f*t153 - t137*t154 + phi_dot*t116*t4 + 8.5426f*phi_dot*t0*t16*t2;
        const float t157 = t142 + t143 + t144 + t145 - t146 - t147;
        const float t158 = -t157 - 409.44f*t153 - t133*t154 + phi_dot*t121*t4 + 409.44f*phi_dot*t0*t16*t2;
        const float t159 = t155*t27 + t156*t7 + t158*t35;
        const float t160 = -409.44f*t32 + 6.1112f*t24 + 8.5426f*t7 + t126*t33 + t140*t25;
        const float t161 = t118*t81 + t119*t93 + t133*t56 + t137*t44 + t141*t63 - cth*t160*theta_dot;
        const float t162 = t10*t98 + t101*t38 + t102*t30;
        const float t163 = t10*t86 + t30*t90 + t38*t87;
        const float t164 = t10*t70 + t30*t77 + t38*t74;
        const float t165 = t65*t67 + t71*t97 + t73*t93 + t75*t85 + t76*t81 - cth*t68*theta_dot;
        const float t166 = 6.1112f*t94 + 6.1112f*t95 + 6.1112f*t96 + 409.44f*t82 + 409.44f*t83 + 409.44f*t84 + 8.5426f*t66 - 8.5426f*t0*t9*theta_dot;
        const float t167 = t116*t67;
        const float t168 = -386.42f*t72 - 165.54f*t10 - 5.8488f*t25 - 5.8488f*t29 + 386.42f*t2*t6;
        const float t169 = -7.8033f*t10 - 10.7745f*t33 + 10.7745f*t72 + 62.726f*t25 + 62.726f*t29;
        const float t170 = t121*t85;
        const float t171 = t124*t97;
        const float t172 = t10*t139 + t135*t30 + t149*t38;
        const float t173 = t10*t156 + t155*t38 + t158*t30;
        const float t174 = -6.1112f*t33 + 409.44f*t25 + 8.5426f*t10 + t126*t24 + t140*t32;
        const float t175 = t133*t85 + t137*t67 + t141*t97 + t168*t81 + t169*t93 - cth*t174*theta_dot;
        const float t176 = t101*t14 + t102*t12 - t0*t98;
        const float t177 = t12*t90 + t14*t87 - t0*t86;
        const float t178 = t12*t77 + t14*t74 - t0*t70;
        const float t179 = t106*t14 + t114*t12;
        const float t180 = t4*theta_dot;
        const float t181 = t2*theta_dot;
        const float t182 = -409.44f*t79 + 6.1112f*t92 + 8.5426f*t51 + t126*t181 + t140*t180;
        const float t183 = t12*t135 + t14*t149 - t0*t139;
        const float t184 = t12*t158 + t14*t155 - t0*t156;
        const float t185 = -t132 + 165.54f*t0 - cth*t123;
        const float t186 = 10.7745f*t14 + 7.8033f*t0 + cth*t120;
        const float t187 = t116*t51 + t138*t185 + t152*t186 - t121*t81 - t124*t93;
        const float t188 = -t136 + 6.1112f*t14 + 409.44f*t12;
        const float t189 = -cth*t188*theta_dot;
        const float t190 = t185*t81;
        const float t191 = t186*t93;
        const float t192 = t189 + t190 + t191 + t133*t81 + t141*t93 - cth*t137*theta_dot;
        const float t193 = -t106 - t160*t63 - t174*t97 - t188*t93;
        const float t194 = t107 + t109 + t111 + t112 - t108 - t110 - t160*t56 - t174*t85 - t188*t81;
        const float t195 = -t189 - t160*t44 - t174*t67;
        const float t196 = -t0*t195;
        const float t197 = 1060.29f*t0;
        const float t198 = -t197 - 12.391f*t14 - 11.467f*t12;
        const float t199 = 12.391f*t2;
        const float t200 = 11.467f*t4;
        const float t201 = t199 - t200;
        const float t202 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t203 = t202 - 1060.29f*t153 + t151*t197 + t152*t201 - t154*t198;
        const float t204 = 12.391f*p_;
        const float t205 = 1.4838f*q;
        const float t206 = 915.55f*r;
        const float t207 = 7.8033f*u;
        const float t208 = 62.726f*v;
        const float t209 = 10.7745f*w;
        const float t210 = t205 + t206 + t208 + t209 - t204 - t207 - 1060.29f*t131 - t127*t197 - t134*t198 + phi_dot*t2*t201;
        const float t211 = 11.467f*t138 + 12.391f*t152;
        const float t212 = cth*phi_dot;
        const float t213 = 12.391f*t0;
        const float t214 = 11.467f*t0;
        const float t215 = 1060.29f*t51 + t200*t212 - t180*t213 - t181*t214 - t199*t212;
        const float t216 = -t113 - t118*t44 - t168*t67 + cth*t185*theta_dot;
        const float t217 = t106 + t186*t51 - t119*t44 - t169*t67;
        const float t218 = t216*t4 - t2*t217;
        const float t219 = -t190 - t118*t56 - t168*t85;
        const float t220 = -t148 - t119*t56 - t169*t85 - t186*t81;
        const float t221 = t219*t4 - t2*t220;
        const float t222 = -t191 - t119*t63 - t169*t97;
        const float t223 = -t157 - t118*t63 - t168*t97 - t185*t93;
        const float t224 = t223*t4 - t2*t222;
        const float t225 = -t202;
        const float t226 = t204 + t207 - t205 - t206 - t208 - t209;
        const float t227 = t2*t225 - t226*t4;
        const float t228 = -915.55f*t2 + 1.4838f*t4;
        const float t229 = t152*t228;
        const float t230 = 1.4838f*t2;
        const float t231 = -t230 + 1636.89f*t4;
        const float t232 = t138*t231;
        const float t233 = phi_dot*t0*t16;
        const float t234 = t214 + 1636.89f*t12 + 1.4838f*cth*t4;
        const float t235 = t232 + 11.467f*t131 + t200*t233 - t134*t234;
        const float t236 = t213 + 915.55f*t14 + cth*t230;
        const float t237 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t238 = -t237 - t134*t236 + phi_dot*t2*t228 + 12.391f*t129*t2*theta_dot + 12.391f*phi_dot*t0*t16*t4;
        const float t239 = t235*t4 - t2*t238;
        const float t240 = t229 + 12.391f*t153 - t154*t236 - t199*t233;
        const float t241 = t237 + t130*t200 + t152*t231 - t151*t214 - t154*t234;
        const float t242 = t241*t4 - t2*t240;
        const float t243 = t138*t234 + t152*t236 + t201*t51 - t228*t93 - t231*t81;
        const float t244 = t12*t223 + t14*t222 - t0*t193;
        const float t245 = t12*t219 + t14*t220 - t0*t194;
        const float t246 = t196 + t12*t216 + t14*t217;
        const float t247 = t12*t226 + t14*t225;
        const float t248 = t12*t235 + t14*t238 - t0*t210;
        const float t249 = t12*t241 + t14*t240 - t0*t203;
        out[0] = -2.0f*t48 - 2.0f*t57 - 2.0f*t64 + t103*t27 + t35*t91 + t7*t78;
        out[1] = -t104 + t103*t38 + t30*t91 + cth*t78*t9;
        out[2] = -t105 - t0*t78 + cth*t103*t4 + cth*t2*t91;
        out[3] = -t115 + t106*t27 + t114*t35;
        out[4] = -t117 - t122 - t125 + t150*t4 - t159*t2 + phi_dot*t118*t2 + phi_dot*t119*t4;
        out[5] = -t161 - t0*(t106*t27 + t114*t35) + cth*t150*t2 + cth*t159*t4;
        out[6] = -t104 + t162*t27 + t163*t35 + cth*t164*t6;
        out[7] = -2.0f*t100 - 2.0f*t69 - 2.0f*t89 + t10*t164 + t162*t38 + t163*t30;
        out[8] = -t165 - t0*t164 + cth*t162*t4 + cth*t163*t2;
        out[9] = -t166 + t106*t38 + t114*t30;
        out[10] = -t167 - t170 - t171 + t172*t4 - t173*t2 + phi_dot*t168*t2 + phi_dot*t169*t4;
        out[11] = -t175 - t0*(t106*t38 + t114*t30) + cth*t172*t2 + cth*t173*t4;
        out[12] = -t105 + t176*t27 + t177*t35 + cth*t178*t6;
        out[13] = -t165 + t176*t38 + t177*t30 + cth*t178*t9;
        out[14] = -2.0f*t88 - 2.0f*t99 + t12*t177 + t14*t176 - t0*t178 + 2.0f*t51*t65;
        out[15] = t179 + t182;
        out[16] = t187 + t183*t4 - t184*t2;
        out[17] = -t192 - t0*t179 + cth*t183*t2 + cth*t184*t4;
        out[18] = -t115 + t193*t27 + t194*t35 + cth*t195*t6;
        out[19] = -t166 + t193*t38 + t194*t30 + cth*t195*t9;
        out[20] = t182 + t196 + t12*t194 + t14*t193;
        out[21] = 0.0f;
        out[22] = -t211 + t210*t4 - t2*t203;
        out[23] = t215 + t12*t210 + t14*t203;
        out[24] = -t117 - t122 - t125 + t118*t138 + t119*t152 + t218*t7 + t221*t35 + t224*t27;
        out[25] = -t167 - t170 - t171 + t10*t218 + t138*t168 + t152*t169 + t221*t30 + t224*t38;
        out[26] = t187 + t12*t221 + t14*t224 - t0*t218;
        out[27] = -t211 - t227;
        out[28] = 2.0f*t229 + 2.0f*t232 + t239*t4 - t2*t242;
        out[29] = t243 + t0*t227 + t12*t239 + t14*t242;
        out[30] = -t161 + t244*t27 + t245*t35 + cth*t246*t6;
        out[31] = -t175 + t244*t38 + t245*t30 + cth*t246*t9;
        out[32] = -t192 - t0*t246 + cth*t2*t245 + cth*t244*t4;
        out[33] = t215 + t247;
        out[34] = t243 + t248*t4 - t2*t249;
        out[35] = t12*t248 + t14*t249 - t0*t247 - 2.0f*t234*t81 - 2.0f*t236*t93 + 2.0f*t198*t51;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_S_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float t4 = cosf(phi);
        const float t5 = p_n5*t4;
        const float psi = eta[5];
        const float t6 = cosf(psi);
        const float t7 = cth*t6;
        const float p_n1 = p[0];
        const float t8 = p_n1*t7;
        const float t9 = sinf(psi);
        const float t10 = cth*t9;
        const float p_n2 = p[1];
        const float t11 = p_n2*t10;
        const float t12 = cth*t2;
        const float t13 = p_n3*t12;
        const float t14 = cth*t4;
        const float t15 = p_n3*t14;
        const float t16 = 1.0f/cth;
        const float t17 = t16*t2;
        const float p_n6 = p[5];
        const float t18 = p_n6*t17;
        const float t19 = t16*t4;
        const float t20 = p_n6*t19;
        const float p_n4 = p[3];
        const float t21 = p_n4*t0;
        const float t22 = t17*t21;
        const float t23 = t19*t21;
        const float t24 = t2*t9;
        const float t25 = t4*t6;
        const float t26 = t0*t25;
        const float t27 = t24 + t26;
        const float t28 = p_n1*t27;
        const float t29 = t0*t24;
        const float t30 = t25 + t29;
        const float t31 = p_n2*t30;
        const float t32 = t4*t9;
        const float t33 = t2*t6;
        const float t34 = t0*t33;
        const float t35 = t34 - t32;
        const float t36 = p_n1*t35;
        const float t37 = t33 - t0*t4*t9;
        const float t38 = -t37;
        const float t39 = p_n2*t38;
        const float u = -0.00038138093f*t1 - 2.9489136e-06f*t3 - 3.0824172e-06f*p_n4 + 9.984353e-06f*t15 + 9.984353e-06f*t28 + 9.984353e-06f*t39 + 1.1109436e-06f*t13 + 1.1109436e-06f*t31 + 1.1109436e-06f*t36 + 2.9489136e-06f*t20 + 2.9489136e-06f*t23 + 4.0906067e-05f*t18 + 4.0906067e-05f*t22 + 4.0906067e-05f*t5 + 0.00038138093f*t11 + 0.00038138093f*t8;
        const float v = -2.5200154e-05f*t20 - 2.5200154e-05f*t23 - 0.00013247493f*p_n4 - 1.1109436e-06f*t1 - 2.981637e-06f*t15 - 2.981637e-06f*t28 - 2.981637e-06f*t39 - 2.7360244e-07f*t18 - 2.7360244e-07f*t22 - 2.7360244e-07f*t5 + 2.5200154e-05f*p_n5*t2 + 0.00034230947f*p_n1*t35 + 0.00034230947f*p_n2*t30 + 1.1109436e-06f*cth*p_n1*t6 + 1.1109436e-06f*cth*p_n2*t9 + 0.00034230947f*cth*p_n3*t2;
        const float w = -9.984353e-06f*t1 - 2.981637e-06f*t13 - 2.981637e-06f*t31 - 2.981637e-06f*t36 - 1.9465924e-06f*t20 - 1.9465924e-06f*t23 + 4.6700634e-07f*p_n4 + 1.9465924e-06f*t3 + 9.984353e-06f*t11 + 9.984353e-06f*t8 + 4.453592e-05f*t18 + 4.453592e-05f*t22 + 4.453592e-05f*t5 + 0.00018440242f*t15 + 0.00018440242f*t28 + 0.00018440242f*t39;
        const float t40 = 6.2726394e-06f*p_n4;
        const float p_ = -0.00013247493f*t13 - 0.00013247493f*t31 - 0.00013247493f*t36 - 2.2495666e-05f*t3 - 3.0824172e-06f*t11 - 3.0824172e-06f*t8 + 4.6700634e-07f*t15 + 4.6700634e-07f*t28 + 4.6700634e-07f*t39 + 3.0824172e-06f*t1 + 6.2726394e-06f*t18 + 6.2726394e-06f*t5 + 2.2495666e-05f*t20 + 0.0009946474f*p_n4 + t0*t17*t40 + 2.2495666e-05f*p_n4*t0*t19;
        const float q = t40 - 4.0906067e-05f*t1 - 1.0857324e-06f*t20 - 1.0857324e-06f*t23 - 2.7360244e-07f*t13 - 2.7360244e-07f*t31 - 2.7360244e-07f*t36 + 1.0857324e-06f*t3 + 4.453592e-05f*t15 + 4.453592e-05f*t28 + 4.453592e-05f*t39 + 4.0906067e-05f*t11 + 4.0906067e-05f*t8 + 0.000625609f*t18 + 0.000625609f*t22 + 0.000625609f*t5;
        const float r = -0.0010943204f*t3 - 2.5200154e-05f*t13 - 2.5200154e-05f*t31 - 2.5200154e-05f*t36 - 2.9489136e-06f*t1 - 1.0857324e-06f*t18 - 1.0857324e-06f*t22 - 1.0857324e-06f*t5 - 1.9465924e-06f*t15 - 1.9465924e-06f*t28 - 1.9465924e-06f*t39 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*cth*p_n1*t6 + 2.9489136e-06f*cth*p_n2*t9 + 0.0010943204f*p_n6*t16*t4 + 0.0010943204f*p_n4*t0*t16*t4;
        const float t41 = q*t17;
        const float t42 = r*t19;
        const float phi_dot = p_ + t0*t41 + t0*t42;
        const float theta_dot = q*t4 - r*t2;
        const float psi_dot = t41 + t42;
        const float t43 = t0*theta_dot;
        const float t44 = -psi_dot*t10 - t43*t6;
        const float t45 = 6.8773f*t0;
        const float t46 = 103.32f*t0;
        const float t47 = -103.32f*t24 - t25*t46 - t33*t45 + 6.8773f*t4*t9 + 2642.66f*cth*t6;
        const float t48 = t44*t47;
        const float t49 = 6.8773f*cth;
        const float t50 = -3084.87f*t32 + 51.29f*t24 + 51.29f*t26 + 3084.87f*t34 - t49*t6;
        const float t51 = cth*theta_dot;
        const float t52 = t33*t51;
        const float t53 = phi_dot*t27;
        const float t54 = -t30;
        const float t55 = psi_dot*t54;
        const float t56 = t52 + t53 + t55;
        const float t57 = t50*t56;
        const float t58 = 103.32f*cth;
        const float t59 = -51.29f*t32 + 51.29f*t34 + 5522.77f*t24 + 5522.77f*t26 - t58*t6;
        const float t60 = t25*t51;
        const float t61 = -phi_dot*t35;
        const float t62 = psi_dot*t37;
        const float t63 = t60 + t61 + t62;
        const float t64 = t59*t63;
        const float t65 = -2642.66f*t0 - 6.8773f*t12 - 103.32f*t14;
        const float t66 = psi_dot*t7;
        const float t67 = t66 - t43*t9;
        const float t68 = -6.8773f*t25 - t24*t45 - t32*t46 + 103.32f*t2*t6 + 2642.66f*cth*t9;
        const float t69 = t67*t68;
        const float t70 = -t48 - t69 + cth*t65*theta_dot;
        const float t71 = t46 + 51.29f*t12 + 5522.77f*t14;
        const float t72 = t0*t32;
        const float t73 = -5522.77f*t33 + 51.29f*t25 + 51.29f*t29 + 5522.77f*t72 - t58*t9;
        const float t74 = -t44*t59 - t67*t73 + cth*t71*theta_dot;
        const float t75 = t45 + 51.29f*t14 + 3084.87f*t12;
        const float t76 = -51.29f*t33 + 51.29f*t72 + 3084.87f*t25 + 3084.87f*t29 - t49*t9;
        const float t77 = -t44*t50 - t67*t76 + cth*t75*theta_dot;
        const float t78 = t27*t74 + t35*t77 + t7*t70;
        const float t79 = phi_dot*t14;
        const float t80 = t2*t43;
        const float t81 = t79 - t80;
        const float t82 = t24*t51;
        const float t83 = phi_dot*t38;
        const float t84 = psi_dot*t35;
        const float t85 = t82 + t83 + t84;
        const float t86 = -t47*t56 - t65*t81 - t68*t85;
        const float t87 = -t56*t59 - t71*t81 - t73*t85;
        const float t88 = t75*t81;
        const float t89 = t76*t85;
        const float t90 = -t57 - t88 - t89;
        const float t91 = t27*t87 + t35*t90 + t7*t86;
        const float t92 = phi_dot*t12;
        const float t93 = t4*t43;
        const float t94 = -t92 - t93;
        const float t95 = t32*t51;
        const float t96 = psi_dot*t27;
        const float t97 = phi_dot*t54;
        const float t98 = t95 + t96 + t97;
        const float t99 = -t47*t63 - t65*t94 - t68*t98;
        const float t100 = t71*t94;
        const float t101 = t73*t98;
        const float t102 = -t100 - t101 - t64;
        const float t103 = -t50*t63 - t75*t94 - t76*t98;
        const float t104 = t102*t27 + t103*t35 + t7*t99;
        const float t105 = 0.5f*t67;
        const float t106 = 0.5f*t44;
        const float t107 = 0.5f*t63;
        const float t108 = 0.5f*t56;
        const float t109 = 0.5f*t59;
        const float t110 = 0.5f*t50;
        const float t111 = t105*t47 + t106*t68 + t107*t73 + t108*t76 + t109*t98 + t110*t85;
        const float t112 = t106*t65 + t107*t71 + t108*t75 + t109*t94 + t110*t81 - 0.5f*cth*t47*theta_dot;
        const float t113 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t114 = 6.1112f*p_;
        const float t115 = 386.42f*q;
        const float t116 = 10.7745f*r;
        const float t117 = 103.32f*u;
        const float t118 = 51.29f*v;
        const float t119 = 5522.77f*w;
        const float t120 = t114 + t116 + t118 + t119 - t115 - t117;
        const float t121 = -t120;
        const float t122 = 204.72f*t52 + 204.72f*t53 + 204.72f*t55 + 3.0556f*t60 + 3.0556f*t61 + 3.0556f*t62 - 4.2713f*cth*psi_dot*t9 - 4.2713f*t0*t6*theta_dot;
        const float t123 = -165.54f*t4 + 7.8033f*t2;
        const float t124 = t106*t123;
        const float t125 = -386.42f*t24 - 386.42f*t26 - 165.54f*t7 - 5.8488f*t34 + 5.8488f*t4*t9;
        const float t126 = -7.8033f*t7 - 62.726f*t32 + 10.7745f*t24 + 10.7745f*t26 + 62.726f*t34;
        const float t127 = 62.726f*t2;
        const float t128 = -t127 - 5.8488f*t4;
        const float t129 = t108*t128;
        const float t130 = 386.42f*t4;
        const float t131 = -t130 - 10.7745f*t2;
        const float t132 = t107*t131;
        const float t133 = 409.44f*t0;
        const float t134 = phi_dot*t19;
        const float t135 = 1.0f/(cth*cth);
        const float t136 = t135*t0*t0 + 1.0f;
        const float t137 = t136*theta_dot;
        const float t138 = t137*t2;
        const float t139 = 5.8488f*t12;
        const float t140 = -t133 - t139 + 62.726f*cth*t4;
        const float t141 = t134 + t135*t80;
        const float t142 = -409.44f*t138 - t133*t134 - t140*t141 + phi_dot*t128*t2;
        const float t143 = 8.5426f*t0;
        const float t144 = -t143 - 7.8033f*t14 - 165.54f*t12;
        const float t145 = phi_dot*t2;
        const float t146 = t120 - 8.5426f*t138 + t123*t145 - t134*t143 - t141*t144;
        const float t147 = 6.1112f*t0;
        const float t148 = -t147 - 386.42f*t12 + 10.7745f*cth*t4;
        const float t149 = 7.8033f*r;
        const float t150 = 6.8773f*v;
        const float t151 = 165.54f*q;
        const float t152 = 103.32f*w;
        const float t153 = 8.5426f*p_;
        const float t154 = 2642.66f*u;
        const float t155 = t153 + t154 - t149 - t150 - t151 - t152;
        const float t156 = -t155 - 6.1112f*t138 - t134*t147 - t141*t148 + phi_dot*t131*t2;
        const float t157 = t142*t35 + t146*t7 + t156*t27;
        const float t158 = phi_dot*t17;
        const float t159 = phi_dot*t4;
        const float t160 = t137*t4;
        const float t161 = -t158 + t0*t135*t4*theta_dot;
        const float t162 = -6.1112f*t160 + t131*t159 + t147*t158 - t148*t161;
        const float t163 = -t113 - 8.5426f*t160 - t144*t161 + phi_dot*t123*t4 + 8.5426f*phi_dot*t0*t16*t2;
        const float t164 = t149 + t150 + t151 + t152 - t153 - t154;
        const float t165 = -t164 - 409.44f*t160 - t140*t161 + phi_dot*t128*t4 + 409.44f*phi_dot*t0*t16*t2;
        const float t166 = t162*t27 + t163*t7 + t165*t35;
        const float t167 = 0.5f*t81;
        const float t168 = 0.5f*t94;
        const float t169 = -409.44f*t32 + 6.1112f*t24 + 8.5426f*t7 + t133*t33 + t147*t25;
        const float t170 = t106*t144 + t107*t148 + t108*t140 + t125*t167 + t126*t168 - 0.5f*cth*t169*theta_dot;
        const float t171 = t10*t99 + t102*t38 + t103*t30;
        const float t172 = t10*t86 + t30*t90 + t38*t87;
        const float t173 = t10*t70 + t30*t77 + t38*t74;
        const float t174 = 0.5f*t98;
        const float t175 = 0.5f*t85;
        const float t176 = t105*t65 + t167*t76 + t168*t73 + t174*t71 + t175*t75 - 0.5f*cth*t68*theta_dot;
        const float t177 = 204.72f*t82 + 204.72f*t83 + 204.72f*t84 + 3.0556f*t95 + 3.0556f*t96 + 3.0556f*t97 + 4.2713f*t66 - 4.2713f*t0*t9*theta_dot;
        const float t178 = t105*t123;
        const float t179 = -386.42f*t72 - 165.54f*t10 - 5.8488f*t25 - 5.8488f*t29 + 386.42f*t2*t6;
        const float t180 = -7.8033f*t10 - 10.7745f*t33 + 10.7745f*t72 + 62.726f*t25 + 62.726f*t29;
        const float t181 = t128*t175;
        const float t182 = t131*t174;
        const float t183 = t10*t146 + t142*t30 + t156*t38;
        const float t184 = t10*t163 + t162*t38 + t165*t30;
        const float t185 = -6.1112f*t33 + 409.44f*t25 + 8.5426f*t10 + t133*t24 + t147*t32;
        const float t186 = t105*t144 + t140*t175 + t148*t174 + t167*t179 + t168*t180 - 0.5f*cth*t185*theta_dot;
        const float t187 = t102*t14 + t103*t12 - t0*t99;
        const float t188 = t12*t90 + t14*t87 - t0*t86;
        const float t189 = t12*t77 + t14*t74 - t0*t70;
        const float t190 = t113*t14 + t12*t121;
        const float t191 = -204.72f*t79 + 204.72f*t80 + 3.0556f*t92 + 3.0556f*t93 + 4.2713f*t51;
        const float t192 = t12*t142 + t14*t156 - t0*t146;
        const float t193 = t12*t165 + t14*t162 - t0*t163;
        const float t194 = 0.5f*t51;
        const float t195 = -t139 + 165.54f*t0 - cth*t130;
        const float t196 = 0.5f*t145;
        const float t197 = 10.7745f*t14 + 7.8033f*t0 + cth*t127;
        const float t198 = 0.5f*t159;
        const float t199 = t123*t194 + t195*t196 + t197*t198 - t128*t167 - t131*t168;
        const float t200 = t195*t81;
        const float t201 = t197*t94;
        const float t202 = -t143 + 6.1112f*t14 + 409.44f*t12;
        const float t203 = 0.5f*t200 + 0.5f*t201 + t140*t167 + t148*t168 - 0.5f*cth*t144*theta_dot - 0.5f*cth*t202*theta_dot;
        const float t204 = -t113 - t169*t63 - t185*t98 - t202*t94;
        const float t205 = t114 + t116 + t118 + t119 - t115 - t117 - t169*t56 - t185*t85 - t202*t81;
        const float t206 = -t169*t44 - t185*t67 + cth*t202*theta_dot;
        const float t207 = -t0*t206;
        const float t208 = 1060.29f*t0;
        const float t209 = -t208 - 12.391f*t14 - 11.467f*t12;
        const float t210 = 12.391f*t2;
        const float t211 = 11.467f*t4;
        const float t212 = t210 - t211;
        const float t213 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t214 = t213 - 1060.29f*t160 + t158*t208 + t159*t212 - t161*t209;
        const float t215 = 12.391f*p_;
        const float t216 = 1.4838f*q;
        const float t217 = 915.55f*r;
        const float t218 = 7.8033f*u;
        const float t219 = 62.726f*v;
        const float t220 = 10.7745f*w;
        const float t221 = t216 + t217 + t219 + t220 - t215 - t218 - 1060.29f*t138 - t134*t208 - t141*t209 + phi_dot*t2*t212;
        const float t222 = 5.7335f*t145 + 6.1955f*t159;
        const float t223 = -6.1955f*t92 - 6.1955f*t93 - 5.7335f*t80 + 5.7335f*t79 + 530.145f*t51;
        const float t224 = -t120 - t125*t44 - t179*t67 + cth*t195*theta_dot;
        const float t225 = t113 + t197*t51 - t126*t44 - t180*t67;
        const float t226 = t224*t4 - t2*t225;
        const float t227 = -t200 - t125*t56 - t179*t85;
        const float t228 = -t155 - t126*t56 - t180*t85 - t197*t81;
        const float t229 = t227*t4 - t2*t228;
        const float t230 = -t201 - t126*t63 - t180*t98;
        const float t231 = -t164 - t125*t63 - t179*t98 - t195*t94;
        const float t232 = t231*t4 - t2*t230;
        const float t233 = -t213;
        const float t234 = t215 + t218 - t216 - t217 - t219 - t220;
        const float t235 = t2*t233 - t234*t4;
        const float t236 = -915.55f*t2 + 1.4838f*t4;
        const float t237 = t159*t236;
        const float t238 = 1.4838f*t2;
        const float t239 = -t238 + 1636.89f*t4;
        const float t240 = t145*t239;
        const float t241 = phi_dot*t0*t16;
        const float t242 = 11.467f*t0;
        const float t243 = t242 + 1636.89f*t12 + 1.4838f*cth*t4;
        const float t244 = t240 + 11.467f*t138 + t211*t241 - t141*t243;
        const float t245 = 12.391f*t0 + 915.55f*t14 + cth*t238;
        const float t246 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t247 = -t246 - t141*t245 + phi_dot*t2*t236 + 12.391f*t136*t2*theta_dot + 12.391f*phi_dot*t0*t16*t4;
        const float t248 = t244*t4 - t2*t247;
        const float t249 = t237 + 12.391f*t160 - t161*t245 - t210*t241;
        const float t250 = t246 + t137*t211 + t159*t239 - t158*t242 - t161*t243;
        const float t251 = t250*t4 - t2*t249;
        const float t252 = t194*t212 + t196*t243 + t198*t245 - t167*t239 - t168*t236;
        const float t253 = t12*t231 + t14*t230 - t0*t204;
        const float t254 = t12*t227 + t14*t228 - t0*t205;
        const float t255 = t207 + t12*t224 + t14*t225;
        const float t256 = t12*t234 + t14*t233;
        const float t257 = t12*t244 + t14*t247 - t0*t221;
        const float t258 = t12*t250 + t14*t249 - t0*t214;
        out[0] = -t48 - t57 - t64 + t104*t27 + t35*t91 + t7*t78;
        out[1] = -t111 + t104*t38 + t30*t91 + cth*t78*t9;
        out[2] = -t112 - t0*t78 + cth*t104*t4 + cth*t2*t91;
        out[3] = -t122 + t113*t27 + t121*t35;
        out[4] = -t124 - t129 - t132 + t157*t4 - t166*t2 + 0.5f*phi_dot*t125*t2 + 0.5f*phi_dot*t126*t4;
        out[5] = -t170 - t0*(t113*t27 + t121*t35) + cth*t157*t2 + cth*t166*t4;
        out[6] = -t111 + t171*t27 + t172*t35 + cth*t173*t6;
        out[7] = -t101 - t69 - t89 + t10*t173 + t171*t38 + t172*t30;
        out[8] = -t176 - t0*t173 + cth*t171*t4 + cth*t172*t2;
        out[9] = -t177 + t113*t38 + t121*t30;
        out[10] = -t178 - t181 - t182 + t183*t4 - t184*t2 + 0.5f*phi_dot*t179*t2 + 0.5f*phi_dot*t180*t4;
        out[11] = -t186 - t0*(t113*t38 + t121*t30) + cth*t183*t2 + cth*t184*t4;
        out[12] = -t112 + t187*t27 + t188*t35 + cth*t189*t6;
        out[13] = -t176 + t187*t38 + t188*t30 + cth*t189*t9;
        out[14] = -t100 - t88 + t12*t188 + t14*t187 + t51*t65 - t0*t189;
        out[15] = t190 + t191;
        out[16] = t199 + t192*t4 - t193*t2;
        out[17] = -t203 - t0*t190 + cth*t192*t2 + cth*t193*t4;
        out[18] = -t122 + t204*t27 + t205*t35 + cth*t206*t6;
        out[19] = -t177 + t204*t38 + t205*t30 + cth*t206*t9;
        out[20] = t191 + t207 + t12*t205 + t14*t204;
        out[21] = 0.0f;
        out[22] = -t222 + t221*t4 - t2*t214;
        out[23] = t223 + t12*t221 + t14*t214;
        out[24] = -t124 - t129 - t132 + t125*t196 + t126*t198 + t226*t7 + t229*t35 + t232*t27;
        out[25] = -t178 - t181 - t182 + t10*t226 + t179*t196 + t180*t198 + t229*t30 + t232*t38;
        out[26] = t199 + t12*t229 + t14*t232 - t0*t226;
        out[27] = -t222 - t235;
        out[28] = t237 + t240 + t248*t4 - t2*t251;
        out[29] = t252 + t0*t235 + t12*t248 + t14*t251;
        out[30] = -t170 + t253*t27 + t254*t35 + cth*t255*t6;
        out[31] = -t186 + t253*t38 + t254*t30 + cth*t255*t9;
        out[32] = -t203 - t0*t255 + cth*t2*t254 + cth*t253*t4;
        out[33] = t223 + t256;
        out[34] = t252 + t257*t4 - t2*t258;
        out[35] = t12*t257 + t14*t258 + t209*t51 - t0*t256 - t243*t81 - t245*t94;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_D_H(const float eta[6], const float p[6], float out[36])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 36u);
            return REXROV_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float t4 = cosf(phi);
        const float t5 = p_n5*t4;
        const float t6 = 0.00038138093f*cth;
        const float psi = eta[5];
        const float t7 = cosf(psi);
        const float p_n1 = p[0];
        const float t8 = p_n1*t7;
        const float t9 = sinf(psi);
        const float p_n2 = p[1];
        const float t10 = p_n2*t9;
        const float t11 = cth*t2;
        const float t12 = p_n3*t11;
        const float t13 = cth*t4;
        const float t14 = p_n3*t13;
        const float t15 = 1.0f/cth;
        const float t16 = t15*t2;
        const float p_n6 = p[5];
        const float t17 = p_n6*t16;
        const float t18 = t15*t4;
        const float t19 = p_n6*t18;
        const float p_n4 = p[3];
        const float t20 = p_n4*t0;
        const float t21 = t16*t20;
        const float t22 = t18*t20;
        const float t23 = t2*t9;
        const float t24 = t4*t7;
        const float t25 = t23 + t0*t24;
        const float t26 = p_n1*t25;
        const float t27 = t24 + t0*t23;
        const float t28 = p_n2*t27;
        const float t29 = t2*t7;
        const float t30 = t0*t29 - t4*t9;
        const float t31 = p_n1*t30;
        const float t32 = -t29 + t0*t4*t9;
        const float t33 = p_n2*t32;
        const float u = -0.00038138093f*t1 - 2.9489136e-06f*t3 - 3.0824172e-06f*p_n4 + 9.984353e-06f*t14 + 9.984353e-06f*t26 + 9.984353e-06f*t33 + 1.1109436e-06f*t12 + 1.1109436e-06f*t28 + 1.1109436e-06f*t31 + 2.9489136e-06f*t19 + 2.9489136e-06f*t22 + 4.0906067e-05f*t17 + 4.0906067e-05f*t21 + 4.0906067e-05f*t5 + t10*t6 + t6*t8;
        const float v = -2.5200154e-05f*t19 - 2.5200154e-05f*t22 - 0.00013247493f*p_n4 - 1.1109436e-06f*t1 - 2.981637e-06f*t14 - 2.981637e-06f*t26 - 2.981637e-06f*t33 - 2.7360244e-07f*t17 - 2.7360244e-07f*t21 - 2.7360244e-07f*t5 + 2.5200154e-05f*p_n5*t2 + 0.00034230947f*p_n1*t30 + 0.00034230947f*p_n2*t27 + 1.1109436e-06f*cth*p_n1*t7 + 1.1109436e-06f*cth*p_n2*t9 + 0.00034230947f*cth*p_n3*t2;
        const float t34 = 9.984353e-06f*cth;
        const float w = -9.984353e-06f*t1 - 2.981637e-06f*t12 - 2.981637e-06f*t28 - 2.981637e-06f*t31 - 1.9465924e-06f*t19 - 1.9465924e-06f*t22 + 4.6700634e-07f*p_n4 + 1.9465924e-06f*t3 + 4.453592e-05f*t17 + 4.453592e-05f*t21 + 4.453592e-05f*t5 + 0.00018440242f*t14 + 0.00018440242f*t26 + 0.00018440242f*t33 + t10*t34 + t34*t8;
        const float t35 = 3.0824172e-06f*cth;
        const float t36 = 6.2726394e-06f*p_n4;
        const float p_ = -0.00013247493f*t12 - 0.00013247493f*t28 - 0.00013247493f*t31 - 2.2495666e-05f*t3 + 4.6700634e-07f*t14 + 4.6700634e-07f*t26 + 4.6700634e-07f*t33 + 3.0824172e-06f*t1 + 6.2726394e-06f*t17 + 6.2726394e-06f*t5 + 2.2495666e-05f*t19 + 0.0009946474f*p_n4 - t10*t35 - t35*t8 + t0*t16*t36 + 2.2495666e-05f*p_n4*t0*t18;
        const float t37 = 4.0906067e-05f*cth;
        const float q = t36 - 4.0906067e-05f*t1 - 1.0857324e-06f*t19 - 1.0857324e-06f*t22 - 2.7360244e-07f*t12 - 2.7360244e-07f*t28 - 2.7360244e-07f*t31 + 1.0857324e-06f*t3 + 4.453592e-05f*t14 + 4.453592e-05f*t26 + 4.453592e-05f*t33 + 0.000625609f*t17 + 0.000625609f*t21 + 0.000625609f*t5 + t10*t37 + t37*t8;
        const float r = -0.0010943204f*t3 - 2.5200154e-05f*t12 - 2.5200154e-05f*t28 - 2.5200154e-05f*t31 - 2.9489136e-06f*t1 - 1.0857324e-06f*t17 - 1.0857324e-06f*t21 - 1.0857324e-06f*t5 - 1.9465924e-06f*t14 - 1.9465924e-06f*t26 - 1.9465924e-06f*t33 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*cth*p_n1*t7 + 2.9489136e-06f*cth*p_n2*t9 + 0.0010943204f*p_n6*t15*t4 + 0.0010943204f*p_n4*t0*t15*t4;
        const float t38 = 748.22f*fabsf(u) + 74.82f;
        const float t39 = cth*cth;
        const float t40 = t38*t39;
        const float t41 = 1821.01f*fabsf(w) + 728.4f;
        const float t42 = 992.53f*fabsf(v) + 69.48f;
        const float t43 = t25*t41;
        const float t44 = t30*t42;
        const float t45 = t27*t44 + t32*t43 + t40*t7*t9;
        const float t46 = cth*t0*t38;
        const float t47 = t11*t44 + t13*t43 - t46*t7;
        const float t48 = -t46*t9 + t11*t27*t42 + t13*t32*t41;
        const float t49 = t0*t0;
        const float t50 = t2*t2;
        const float t51 = t39*t50;
        const float t52 = t4*t4;
        const float t53 = t39*t52;
        const float t54 = 672.0f*fabsf(p_) + 268.8f;
        const float t55 = -t0*t54;
        const float t56 = 774.44f*fabsf(q) + 309.77f;
        const float t57 = 523.27f*fabsf(r) + 105.0f;
        const float t58 = t11*t4;
        const float t59 = t56*t58 - t57*t58;
        out[0] = t40*t7*t7 + t41*t25*t25 + t42*t30*t30;
        out[1] = t45;
        out[2] = t47;
        out[3] = 0.0f;
        out[4] = 0.0f;
        out[5] = 0.0f;
        out[6] = t45;
        out[7] = t40*t9*t9 + t41*t32*t32 + t42*t27*t27;
        out[8] = t48;
        out[9] = 0.0f;
        out[10] = 0.0f;
        out[11] = 0.0f;
        out[12] = t47;
        out[13] = t48;
        out[14] = t38*t49 + t41*t53 + t42*t51;
        out[15] = 0.0f;
        out[16] = 0.0f;
        out[17] = 0.0f;
        out[18] = 0.0f;
        out[19] = 0.0f;
        out[20] = 0.0f;
        out[21] = t54;
        out[22] = 0.0f;
        out[23] = t55;
        out[24] = 0.0f;
        out[25] = 0.0f;
        out[26] = 0.0f;
        out[27] = 0.0f;
        out[28] = t50*t57 + t52*t56;
        out[29] = t59;
        out[30] = 0.0f;
        out[31] = 0.0f;
        out[32] = 0.0f;
        out[33] = t55;
        out[34] = t59;
        out[35] = t49*t54 + t51*t56 + t53*t57;
    }
    if (!rexrov_analysis_f32_finite_(out, 36u)) {
        rexrov_analysis_f32_zero_(out, 36u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_H_body(const float eta[6], const float p_b[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p_b, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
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
        out[0] = 263.51f*z + 0.5f*p_b1*(-3.0824172e-06f*p_b4 + 9.984353e-06f*p_b3 + 1.1109436e-06f*p_b2 + 2.9489136e-06f*p_b6 + 4.0906067e-05f*p_b5 + 0.00038138093f*p_b1) + 0.5f*p_b2*(-2.5200154e-05f*p_b6 - 0.00013247493f*p_b4 - 2.981637e-06f*p_b3 - 2.7360244e-07f*p_b5 + 1.1109436e-06f*p_b1 + 0.00034230947f*p_b2) + 0.5f*p_b3*(-2.981637e-06f*p_b2 - 1.9465924e-06f*p_b6 + 4.6700634e-07f*p_b4 + 9.984353e-06f*p_b1 + 4.453592e-05f*p_b5 + 0.00018440242f*p_b3) + 0.5f*p_b4*(-0.00013247493f*p_b2 - 3.0824172e-06f*p_b1 + 4.6700634e-07f*p_b3 + 6.2726394e-06f*p_b5 + 2.2495666e-05f*p_b6 + 0.0009946474f*p_b4) + 0.5f*p_b5*(-1.0857324e-06f*p_b6 - 2.7360244e-07f*p_b2 + 6.2726394e-06f*p_b4 + 4.453592e-05f*p_b3 + 4.0906067e-05f*p_b1 + 0.000625609f*p_b5) + 0.5f*p_b6*(-2.5200154e-05f*p_b2 - 1.0857324e-06f*p_b5 - 1.9465924e-06f*p_b3 + 2.2495666e-05f*p_b4 + 2.9489136e-06f*p_b1 + 0.0010943204f*p_b6) - 5561.478f*cosf(phi)*cosf(theta);
    }
    if (!rexrov_analysis_f32_finite_(out, 1u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_H_inertial(const float eta[6], const float p[6], float out[1])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 1u);
            return REXROV_ERR_SINGULAR;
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
        out[0] = 263.51f*z + 0.5f*p_b1*(-3.0824172e-06f*p_n4 + 9.984353e-06f*p_b3 + 1.1109436e-06f*p_b2 + 2.9489136e-06f*p_b6 + 4.0906067e-05f*p_b5 + 0.00038138093f*p_b1) + 0.5f*p_b2*(-2.5200154e-05f*p_b6 - 0.00013247493f*p_n4 - 2.981637e-06f*p_b3 - 2.7360244e-07f*p_b5 + 1.1109436e-06f*p_b1 + 0.00034230947f*p_b2) + 0.5f*p_b3*(-2.981637e-06f*p_b2 - 1.9465924e-06f*p_b6 + 4.6700634e-07f*p_n4 + 9.984353e-06f*p_b1 + 4.453592e-05f*p_b5 + 0.00018440242f*p_b3) + 0.5f*p_b5*(-1.0857324e-06f*p_b6 - 2.7360244e-07f*p_b2 + 6.2726394e-06f*p_n4 + 4.453592e-05f*p_b3 + 4.0906067e-05f*p_b1 + 0.000625609f*p_b5) + 0.5f*p_b6*(-2.5200154e-05f*p_b2 - 1.0857324e-06f*p_b5 - 1.9465924e-06f*p_b3 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*p_b1 + 0.0010943204f*p_b6) + 0.5f*p_n4*(-0.00013247493f*p_b2 - 3.0824172e-06f*p_b1 + 4.6700634e-07f*p_b3 + 6.2726394e-06f*p_b5 + 2.2495666e-05f*p_b6 + 0.0009946474f*p_n4) - 5561.478f*cth*t5;
    }
    if (!rexrov_analysis_f32_finite_(out, 1u)) {
        rexrov_analysis_f32_zero_(out, 1u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}

int rexrov_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12])
{
    if (out == NULL) {
        return REXROV_ERR_NULL;
    }
    if (eta == NULL || p == NULL || tau == NULL) {
        rexrov_analysis_f32_zero_(out, 12u);
        return REXROV_ERR_NULL;
    }
    if (!rexrov_analysis_f32_finite_(eta, 6u) || !rexrov_analysis_f32_finite_(p, 6u) || !rexrov_analysis_f32_finite_(tau, 6u)) {
        rexrov_analysis_f32_zero_(out, 12u);
        return REXROV_ERR_NONFINITE;
    }
    {
        const float theta = eta[4];
        const float cth = cosf(theta);
        if (!(fabsf(cth) >= REXROV_F32_SINGULAR_COS_THRESHOLD)) {
            rexrov_analysis_f32_zero_(out, 12u);
            return REXROV_ERR_SINGULAR;
        }
        const float t0 = sinf(theta);
        const float p_n3 = p[2];
        const float t1 = p_n3*t0;
        const float phi = eta[3];
        const float t2 = sinf(phi);
        const float p_n5 = p[4];
        const float t3 = p_n5*t2;
        const float t4 = cosf(phi);
        const float t5 = p_n5*t4;
        const float psi = eta[5];
        const float t6 = cosf(psi);
        const float t7 = cth*t6;
        const float p_n1 = p[0];
        const float t8 = p_n1*t7;
        const float t9 = sinf(psi);
        const float t10 = cth*t9;
        const float p_n2 = p[1];
        const float t11 = p_n2*t10;
        const float t12 = cth*p_n3;
        const float t13 = t12*t2;
        const float t14 = t12*t4;
        const float t15 = 1.0f/cth;
        const float t16 = t15*t2;
        const float p_n6 = p[5];
        const float t17 = p_n6*t16;
        const float t18 = t15*t4;
        const float t19 = p_n6*t18;
        const float p_n4 = p[3];
        const float t20 = p_n4*t0;
        const float t21 = t16*t20;
        const float t22 = t18*t20;
        const float t23 = t2*t9;
        const float t24 = t4*t6;
        const float t25 = t23 + t0*t24;
        const float t26 = p_n1*t25;
        const float t27 = t24 + t0*t23;
        const float t28 = p_n2*t27;
        const float t29 = t4*t9;
        const float t30 = t2*t6;
        const float t31 = -t29 + t0*t30;
        const float t32 = p_n1*t31;
        const float t33 = t30 - t0*t4*t9;
        const float t34 = -t33;
        const float t35 = p_n2*t34;
        const float u = -0.00038138093f*t1 - 2.9489136e-06f*t3 - 3.0824172e-06f*p_n4 + 9.984353e-06f*t14 + 9.984353e-06f*t26 + 9.984353e-06f*t35 + 1.1109436e-06f*t13 + 1.1109436e-06f*t28 + 1.1109436e-06f*t32 + 2.9489136e-06f*t19 + 2.9489136e-06f*t22 + 4.0906067e-05f*t17 + 4.0906067e-05f*t21 + 4.0906067e-05f*t5 + 0.00038138093f*t11 + 0.00038138093f*t8;
        const float v = -2.5200154e-05f*t19 - 2.5200154e-05f*t22 - 0.00013247493f*p_n4 - 1.1109436e-06f*t1 - 2.981637e-06f*t14 - 2.981637e-06f*t26 - 2.981637e-06f*t35 - 2.7360244e-07f*t17 - 2.7360244e-07f*t21 - 2.7360244e-07f*t5 + 2.5200154e-05f*p_n5*t2 + 0.00034230947f*p_n1*t31 + 0.00034230947f*p_n2*t27 + 1.1109436e-06f*cth*p_n1*t6 + 1.1109436e-06f*cth*p_n2*t9 + 0.00034230947f*cth*p_n3*t2;
        const float w = -9.984353e-06f*t1 - 2.981637e-06f*t13 - 2.981637e-06f*t28 - 2.981637e-06f*t32 - 1.9465924e-06f*t19 - 1.9465924e-06f*t22 + 4.6700634e-07f*p_n4 + 1.9465924e-06f*t3 + 9.984353e-06f*t11 + 9.984353e-06f*t8 + 4.453592e-05f*t17 + 4.453592e-05f*t21 + 4.453592e-05f*t5 + 0.00018440242f*t14 + 0.00018440242f*t26 + 0.00018440242f*t35;
        const float t36 = 6.2726394e-06f*p_n4;
        const float p_ = -0.00013247493f*t13 - 0.00013247493f*t28 - 0.00013247493f*t32 - 2.2495666e-05f*t3 - 3.0824172e-06f*t11 - 3.0824172e-06f*t8 + 4.6700634e-07f*t14 + 4.6700634e-07f*t26 + 4.6700634e-07f*t35 + 3.0824172e-06f*t1 + 6.2726394e-06f*t17 + 6.2726394e-06f*t5 + 2.2495666e-05f*t19 + 0.0009946474f*p_n4 + t0*t16*t36 + 2.2495666e-05f*p_n4*t0*t18;
        const float q = t36 - 4.0906067e-05f*t1 - 1.0857324e-06f*t19 - 1.0857324e-06f*t22 - 2.7360244e-07f*t13 - 2.7360244e-07f*t28 - 2.7360244e-07f*t32 + 1.0857324e-06f*t3 + 4.453592e-05f*t14 + 4.453592e-05f*t26 + 4.453592e-05f*t35 + 4.0906067e-05f*t11 + 4.0906067e-05f*t8 + 0.000625609f*t17 + 0.000625609f*t21 + 0.000625609f*t5;
        const float r = -0.0010943204f*t3 - 2.5200154e-05f*t13 - 2.5200154e-05f*t28 - 2.5200154e-05f*t32 - 2.9489136e-06f*t1 - 1.0857324e-06f*t17 - 1.0857324e-06f*t21 - 1.0857324e-06f*t5 - 1.9465924e-06f*t14 - 1.9465924e-06f*t26 - 1.9465924e-06f*t35 + 2.2495666e-05f*p_n4 + 2.9489136e-06f*cth*p_n1*t6 + 2.9489136e-06f*cth*p_n2*t9 + 0.0010943204f*p_n6*t15*t4 + 0.0010943204f*p_n4*t0*t15*t4;
        const float t37 = cth*u;
        const float x_dot = t25*w + t31*v + t37*t6;
        const float y_dot = t27*v + t34*w + t37*t9;
        const float t38 = cth*t2;
        const float t39 = cth*t4;
        const float z_dot = t38*v + t39*w - t0*u;
        const float t40 = q*t16;
        const float t41 = r*t18;
        const float phi_dot = p_ + t0*t40 + t0*t41;
        const float theta_dot = q*t4 - r*t2;
        const float psi_dot = t40 + t41;
        const float t42 = 748.22f*fabsf(u) + 74.82f;
        const float t43 = cth*cth;
        const float t44 = t42*t43;
        const float t45 = 1821.01f*fabsf(w) + 728.4f;
        const float t46 = 992.53f*fabsf(v) + 69.48f;
        const float t47 = t0*t42;
        const float t48 = t25*t45;
        const float t49 = t31*t46;
        const float t50 = t38*t49 + t39*t48 - t47*t7;
        const float t51 = t27*t49 + t34*t48 + t44*t6*t9;
        const float t52 = -6.8773f*u - 5.8488f*q + 51.29f*w + 409.44f*p_ + 62.726f*r + 3084.87f*v;
        const float t53 = -386.42f*q - 103.32f*u + 51.29f*v + 6.1112f*p_ + 10.7745f*r + 5522.77f*w;
        const float t54 = -t53;
        const float t55 = -t31;
        const float t56 = t14 + t26 + t35;
        const float t57 = t13 + t28 + t32;
        const float t58 = t25*t57 + t55*t56;
        const float t59 = -t52;
        const float t60 = -2642.66f*u - 8.5426f*p_ + 103.32f*w + 165.54f*q + 6.8773f*v + 7.8033f*r;
        const float t61 = -t60;
        const float t62 = t31*t61 + t59*t7;
        const float t63 = t25*t60 + t53*t7;
        const float t64 = t11 + t8 - t1;
        const float t65 = t0*t64;
        const float t66 = cth*t56;
        const float t67 = cth*t57;
        const float t68 = t24*t66 + t30*t67 - t6*t65;
        const float t69 = cth*t64;
        const float t70 = t69*t9;
        const float t71 = t33*t56;
        const float t72 = -t27;
        const float t73 = t57*t72;
        const float t74 = -t10*t47 + t27*t38*t46 + t34*t39*t45;
        const float t75 = t34*t57 + t56*t72;
        const float t76 = t10*t59 + t27*t61;
        const float t77 = t10*t53 + t34*t60;
        const float t78 = t23*t67 + t29*t66 - t65*t9;
        const float t79 = t25*t56 + t31*t57 + t6*t69;
        const float t80 = t0*t0;
        const float t81 = t2*t2;
        const float t82 = t4*t4;
        const float t83 = t38*t56;
        const float t84 = t39*t57;
        const float t85 = t38*t54 + t39*t52;
        const float t86 = t39*t60 - t0*t53;
        const float t87 = t38*t61 - t0*t59;
        const float t88 = t38*t86 + t39*t87 - t0*t85;
        const float t89 = t0*t4;
        const float t90 = t0*t2;
        const float t91 = t69 + t56*t89 + t57*t90;
        const float t92 = 672.0f*fabsf(p_) + 268.8f;
        const float t93 = t19 + t22 - t3;
        const float t94 = t17 + t21 + t5;
        const float t95 = -1636.89f*q - 1.4838f*r + 5.8488f*v + 165.54f*u + 11.467f*p_ + 386.42f*w;
        const float t96 = -7.8033f*u - 12.391f*p_ + 1.4838f*q + 915.55f*r + 10.7745f*w + 62.726f*v;
        const float t97 = t2*t94;
        const float t98 = t4*t93;
        const float t99 = t97 + t98;
        const float t100 = -t0*t92;
        const float t101 = t39*t94;
        const float t102 = t38*t93;
        const float t103 = cth*p_n1;
        const float t104 = cth*p_n2;
        const float t105 = 1.0f/t43;
        const float t106 = p_n6*t105;
        const float t107 = p_n4*(t105*t80 + 1.0f);
        const float t108 = 774.44f*fabsf(q) + 309.77f;
        const float t109 = -12.391f*r - 11.467f*q + 6.1112f*w + 409.44f*v + 8.5426f*u + 1060.29f*p_;
        const float t110 = -t109;
        const float t111 = t108*t4 - t110*t2;
        const float t112 = 523.27f*fabsf(r) + 105.0f;
        const float t113 = t109*t4 - t112*t2;
        const float t114 = -t96;
        const float t115 = -t95;
        const float t116 = t115*t2;
        const float t117 = cth*p_n4 + t0*t97 + t0*t98;
        const float t118 = t4*t54 - t2*t52;
        const float t119 = t4*t61;
        const float t120 = t2*t60;
        const float t121 = t100 + t114*t38 + t115*t39;
        const float t122 = t108*t38 + t110*t39 - t0*t96;
        const float t123 = t109*t38 + t112*t39 - t0*t95;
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
        out[6] = t25*tau3 + t31*tau2 - phi_dot*(-t58 + t25*t52 + t31*t54) - psi_dot*(t70 - t71 - t73 + t38*t63 + t39*t62 - t0*(t25*t52 + t31*t54)) - t50*z_dot - t51*y_dot - theta_dot*(-t68 + t4*t63 - t2*t62) - x_dot*(t44*t6*t6 + t45*t25*t25 + t46*t31*t31) + cth*t6*tau1;
        out[7] = t27*tau2 + t34*tau3 - phi_dot*(-t75 + t27*t54 + t34*t52) - psi_dot*(-t79 - t0*(t27*t54 + t34*t52) + cth*t2*t77 + cth*t4*t76) - t51*x_dot - t74*z_dot - theta_dot*(-t78 + t4*t77 - t2*t76) - y_dot*(t44*t9*t9 + t45*t34*t34 + t46*t27*t27) + cth*t9*tau1;
        out[8] = -phi_dot*(t83 + t85 - t84) - psi_dot*t88 - t0*tau1 - t50*x_dot - t74*y_dot - theta_dot*(t91 + t4*t86 - t2*t87) - z_dot*(t42*t80 + t43*t45*t82 + t43*t46*t81) + cth*t2*tau2 + cth*t4*tau3 - 263.51f;
        out[9] = tau4 - 5561.478f*t38 + r*t94 - phi_dot*t92 - psi_dot*(t100 + t101 - t102 + t38*t96 + t39*t95) - q*t93 - t56*v - theta_dot*(-t99 + t4*t96 - t2*t95) - w*(-t13 + p_n1*t55 + p_n2*t72) - x_dot*(t58 + t25*t59 + t31*t53) - y_dot*(t75 + t27*t53 + t34*t59) - z_dot*(t84 - t83 + t38*t53 + t39*t59);
        out[10] = -5561.478f*t89 + t4*tau5 - phi_dot*(t99 - t116 + t114*t4) - psi_dot*(-t117 - t0*(-t116 + t114*t4) + cth*t111*t2 + cth*t113*t4) - q*(t106*t90 + t107*t2) - r*(t106*t89 + t107*t4) - t2*tau6 - theta_dot*(t111*t4 - t113*t2) - u*(-t12 - p_n1*t0*t6 - p_n2*t0*t9) - v*(t103*t30 + t104*t23 - t1*t2) - w*(t103*t24 + t104*t29 - t1*t4) - x_dot*(t68 + t118*t7 + t119*t25 - t120*t31) - y_dot*(t78 + t10*t118 + t119*t34 - t120*t27) - z_dot*(-t91 - t0*t118 + cth*t61*t82 - cth*t60*t81);
        out[11] = -phi_dot*(t102 + t121 - t101) - psi_dot*(t122*t38 + t123*t39 - t0*t121) - t0*tau4 - t88*z_dot - theta_dot*(t117 + t122*t4 - t123*t2) - u*(-p_n1*t10 + cth*p_n2*t6) - v*(p_n1*t72 + p_n2*t31) - w*(p_n1*t33 + p_n2*t25) - x_dot*(t71 + t73 - t70 + t25*t87 + t31*t86 + t7*t85) - y_dot*(t79 + t10*t85 + t27*t86 + t34*t87) + cth*t2*tau5 + cth*t4*tau6;
    }
    if (!rexrov_analysis_f32_finite_(out, 12u)) {
        rexrov_analysis_f32_zero_(out, 12u);
        return REXROV_ERR_RANGE;
    }
    return REXROV_OK;
}
