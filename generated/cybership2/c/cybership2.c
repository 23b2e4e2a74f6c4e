/*
 * cybership2.c: cybership2 (3 DOF), double precision. GENERATED FILE, DO NOT EDIT.
 * Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Documentation of every function: cybership2.h.
 *
 * Straight-line code after common-subexpression elimination over all steps and outputs of each
 * function; constants (M^-1 and the like) are folded into literals.
 */
#include "cybership2.h"

#include <math.h>
#include <stddef.h>

static void cybership2_zero_(double *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        out[i] = 0.0;
    }
}

static int cybership2_finite_(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        if (!isfinite(x[i])) {
            return 0;
        }
    }
    return 1;
}

int cybership2_J(const double eta[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double psi = eta[2];
        const double t0 = cos(psi);
        const double t1 = sin(psi);
        out[0] = t0;
        out[1] = -t1;
        out[2] = 0.0;
        out[3] = t1;
        out[4] = t0;
        out[5] = 0.0;
        out[6] = 0.0;
        out[7] = 0.0;
        out[8] = 1.0;
    }
    if (!cybership2_finite_(out, 9u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_mass_matrix(double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    {
        out[0] = 25.8;
        out[1] = 0.0;
        out[2] = 0.0;
        out[3] = 0.0;
        out[4] = 33.8;
        out[5] = 1.0948;
        out[6] = 0.0;
        out[7] = 1.0948;
        out[8] = 2.7599998;
    }
    return CYBERSHIP2_OK;
}

int cybership2_coriolis(const double nu[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(nu, 3u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double v = nu[1];
        const double r = nu[2];
        const double t0 = 33.8*v + 1.0948*r;
        const double u = nu[0];
        const double t1 = 25.8*u;
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = -t0;
        out[3] = 0.0;
        out[4] = 0.0;
        out[5] = t1;
        out[6] = t0;
        out[7] = -t1;
        out[8] = 0.0;
    }
    if (!cybership2_finite_(out, 9u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_damping(const double nu[3], double out[9])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (nu == NULL) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(nu, 3u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double r = nu[2];
        const double t0 = fabs(r);
        const double v = nu[1];
        const double t1 = fabs(v);
        const double u = nu[0];
        out[0] = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        out[1] = 0.0;
        out[2] = 0.0;
        out[3] = 0.0;
        out[4] = 0.805*t0 + 36.47287*t1 + 0.88965;
        out[5] = 3.45*t0 + 0.845*t1 + 7.25;
        out[6] = 0.0;
        out[7] = -3.95645*t1 - 0.13*t0 - 0.0313;
        out[8] = 0.08*t1 + 0.75*t0 + 1.9;
    }
    if (!cybership2_finite_(out, 9u)) {
        cybership2_zero_(out, 9u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_restoring(const double eta[3], double out[3])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL) {
        cybership2_zero_(out, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(eta, 3u)) {
        cybership2_zero_(out, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = 0.0;
    }
    if (!cybership2_finite_(out, 3u)) {
        cybership2_zero_(out, 3u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_f_body(const double eta[3], const double p_b[3], const double tau[3], double out[6])
{
    if (out == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || p_b == NULL || tau == NULL) {
        cybership2_zero_(out, 6u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(eta, 3u) || !cybership2_finite_(p_b, 3u) || !cybership2_finite_(tau, 3u)) {
        cybership2_zero_(out, 6u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double p_b1 = p_b[0];
        const double t0 = 0.03875968992248062*p_b1;
        const double p_b2 = p_b[1];
        const double p_b3 = p_b[2];
        const double t1 = -0.011888446729934502*p_b3 + 0.029970871937276104*p_b2;
        const double t2 = -0.011888446729934502*p_b2 + 0.3670346177126289*p_b3;
        const double psi = eta[2];
        const double t3 = cos(psi);
        const double t4 = sin(psi);
        const double t5 = 33.8*t1 + 1.0948*t2;
        const double t6 = fabs(t2);
        const double t7 = fabs(t1);
        const double t8 = 25.8*t0;
        const double tau1 = tau[0];
        const double tau2 = tau[1];
        const double tau3 = tau[2];
        out[0] = t0*t3 - t1*t4;
        out[1] = t0*t4 + t1*t3;
        out[2] = t2;
        out[3] = tau1 + t2*t5 - t0*(1.32742*fabs(t0) + 5.86643*t0*t0 + 0.72253);
        out[4] = tau2 - t1*(0.805*t6 + 36.47287*t7 + 0.88965) - t2*(t8 + 3.45*t6 + 0.845*t7 + 7.25);
        out[5] = tau3 - t0*t5 - t1*(-t8 - 3.95645*t7 - 0.13*t6 - 0.0313) - t2*(0.08*t7 + 0.75*t6 + 1.9);
    }
    if (!cybership2_finite_(out, 6u)) {
        cybership2_zero_(out, 6u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_body(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const cybership2_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(eta, 3u) || !cybership2_finite_(nu, 3u) || !cybership2_finite_(eta_d, 3u) || !cybership2_finite_(eta_d_dot, 3u) || !cybership2_finite_(eta_d_ddot, 3u) || !cybership2_finite_(gains->Lambda, 9u) || !cybership2_finite_(gains->Pi, 9u) || !cybership2_finite_(gains->Kd, 9u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double psi = eta[2];
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double t0 = cos(psi);
        const double t1 = t0*v_ref1;
        const double t2 = sin(psi);
        const double t3 = t2*v_ref2;
        const double nu_r1 = t1 + t3;
        const double t4 = t2*v_ref1;
        const double nu_r2 = -t4 + t0*v_ref2;
        const double u = nu[0];
        const double v = nu[1];
        const double eta_dot_m1 = t0*u - t2*v;
        const double eta_dot_m2 = t0*v + t2*u;
        const double e_dot1 = eta_dot_m1 - eta_d_dot1;
        const double e_dot2 = eta_dot_m2 - eta_d_dot2;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t5 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t6 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double nu_r_dot1 = t0*t5 + t2*t6 - r*t4 + r*t0*v_ref2;
        const double nu_r_dot2 = t0*t6 - r*t1 - r*t3 - t2*t5;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3;
        const double t7 = u - nu_r1;
        const double t8 = v - nu_r2;
        const double t9 = r - v_ref3;
        const double t10 = 33.8*v + 1.0948*r;
        const double t11 = fabs(r);
        const double t12 = fabs(v);
        const double t13 = 25.8*u;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        tau[0] = 25.8*nu_r_dot1 + e1*(-Pi_11*t0 - Pi_21*t2) + e2*(-Pi_12*t0 - Pi_22*t2) + e3*(-Pi_13*t0 - Pi_23*t2) + nu_r1*(1.32742*fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - t10*v_ref3;
        tau[1] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + e1*(Pi_11*t2 - Pi_21*t0) + e2*(Pi_12*t2 - Pi_22*t0) + e3*(Pi_13*t2 - Pi_23*t0) + nu_r2*(0.805*t11 + 36.47287*t12 + 0.88965) + v_ref3*(t13 + 3.45*t11 + 0.845*t12 + 7.25) - Kd_21*t7 - Kd_22*t8 - Kd_23*t9;
        tau[2] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t10 + nu_r2*(-t13 - 3.95645*t12 - 0.13*t11 - 0.0313) + v_ref3*(0.08*t12 + 0.75*t11 + 1.9) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3;
    }
    if (!cybership2_finite_(tau, 3u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_tau_inertial(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const cybership2_gains_t *gains, double tau[3])
{
    if (tau == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || nu == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL || gains == NULL) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!cybership2_finite_(eta, 3u) || !cybership2_finite_(nu, 3u) || !cybership2_finite_(eta_d, 3u) || !cybership2_finite_(eta_d_dot, 3u) || !cybership2_finite_(eta_d_ddot, 3u) || !cybership2_finite_(gains->Lambda, 9u) || !cybership2_finite_(gains->Pi, 9u) || !cybership2_finite_(gains->Kd, 9u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    {
        const double x = eta[0];
        const double eta_d1 = eta_d[0];
        const double e1 = x - eta_d1;
        const double y = eta[1];
        const double eta_d2 = eta_d[1];
        const double e2 = y - eta_d2;
        const double psi = eta[2];
        const double eta_d3 = eta_d[2];
        const double e3 = psi - eta_d3 - 6.283185307179586*floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793));
        const double eta_d_dot1 = eta_d_dot[0];
        const double Lambda_11 = gains->Lambda[0];
        const double Lambda_12 = gains->Lambda[1];
        const double Lambda_13 = gains->Lambda[2];
        const double v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3;
        const double eta_d_dot2 = eta_d_dot[1];
        const double Lambda_21 = gains->Lambda[3];
        const double Lambda_22 = gains->Lambda[4];
        const double Lambda_23 = gains->Lambda[5];
        const double v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3;
        const double eta_d_dot3 = eta_d_dot[2];
        const double Lambda_31 = gains->Lambda[6];
        const double Lambda_32 = gains->Lambda[7];
        const double Lambda_33 = gains->Lambda[8];
        const double v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3;
        const double t0 = cos(psi);
        const double u = nu[0];
        const double t1 = t0*u;
        const double t2 = sin(psi);
        const double v = nu[1];
        const double x_dot = t1 - t2*v;
        const double t3 = t2*u;
        const double y_dot = t3 + t0*v;
        const double t4 = -x_dot;
        const double e_dot1 = -eta_d_dot1 - t4;
        const double t5 = -y_dot;
        const double e_dot2 = -eta_d_dot2 - t5;
        const double r = nu[2];
        const double e_dot3 = r - eta_d_dot3;
        const double t6 = 1.0948*r;
        const double t7 = t2*t6;
        const double t8 = -t4 - v_ref1;
        const double t9 = -t5 - v_ref2;
        const double t10 = r - v_ref3;
        const double t11 = t0*t2;
        const double t12 = 16.0*r*t11;
        const double t13 = t2*t2;
        const double t14 = 8.0*r;
        const double t15 = t0*t0;
        const double t16 = t13*t14 - t14*t15;
        const double t17 = Lambda_31*e_dot1;
        const double t18 = Lambda_32*e_dot2;
        const double t19 = Lambda_33*e_dot3;
        const double eta_d_ddot3 = eta_d_ddot[2];
        const double t20 = eta_d_ddot3 - t17 - t18 - t19;
        const double eta_d_ddot1 = eta_d_ddot[0];
        const double t21 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3;
        const double t22 = 8.0*t11;
        const double t23 = 25.8*t13;
        const double t24 = 33.8*t15;
        const double eta_d_ddot2 = eta_d_ddot[1];
        const double t25 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3;
        const double t26 = 25.8*t1;
        const double t27 = 1.0948*r;
        const double t28 = 33.8*v;
        const double t29 = -t27 - t28;
        const double t30 = fabs(r);
        const double t31 = fabs(v);
        const double t32 = 3.45*t30 + 0.845*t31 + 7.25;
        const double t33 = 0.805*t30 + 36.47287*t31 + 0.88965;
        const double t34 = 1.32742*fabs(u) + 5.86643*u*u + 0.72253;
        const double t35 = 33.8*t13;
        const double t36 = -r*t24 - r*t35;
        const double t37 = 25.8*t15;
        const double t38 = r*t23 + r*t37;
        const double t39 = t12 + t11*t36 + t11*t38;
        const double t40 = t16 + t11*t33 - t0*t2*t34;
        const double Pi_21 = gains->Pi[3];
        const double Pi_22 = gains->Pi[4];
        const double Pi_23 = gains->Pi[5];
        const double Kd_21 = gains->Kd[3];
        const double Kd_22 = gains->Kd[4];
        const double Kd_23 = gains->Kd[5];
        const double t41 = t16*v_ref1 + t25*(t23 + t24) + v_ref1*(-t40 + t15*t36 - t13*t38) + v_ref2*(t39 + t13*t34 + t15*t33) + v_ref3*(t26 + t7 + t0*t32 + t2*t29) - Kd_21*t8 - Kd_22*t9 - Kd_23*t10 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - t12*v_ref2 - t21*t22 - t7*v_ref3 + 1.0948*t0*t20;
        const double t42 = t0*t6;
        const double t43 = 25.8*t3;
        const double Pi_11 = gains->Pi[0];
        const double Pi_12 = gains->Pi[1];
        const double Pi_13 = gains->Pi[2];
        const double Kd_11 = gains->Kd[0];
        const double Kd_12 = gains->Kd[1];
        const double Kd_13 = gains->Kd[2];
        const double t44 = t16*v_ref2 + t21*(t35 + t37) + v_ref1*(-t39 + t13*t33 + t15*t34) + v_ref2*(-t40 + t15*t38 - t13*t36) + v_ref3*(t42 - t43 + t0*t29 - t2*t32) - Kd_11*t8 - Kd_12*t9 - Kd_13*t10 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - t22*t25 - t42*v_ref3 - 1.0948*t2*t20 + 16.0*r*t0*t2*v_ref1;
        const double t45 = -3.95645*t31 - 0.13*t30 - 0.0313;
        const double t46 = t27 + t28 - t13*t6 - t15*t6;
        const double Pi_31 = gains->Pi[6];
        const double Pi_32 = gains->Pi[7];
        const double Pi_33 = gains->Pi[8];
        const double Kd_31 = gains->Kd[6];
        const double Kd_32 = gains->Kd[7];
        const double Kd_33 = gains->Kd[8];
        tau[0] = t0*t44 + t2*t41;
        tau[1] = t0*t41 - t2*t44;
        tau[2] = -2.7599998*t17 - 2.7599998*t18 - 2.7599998*t19 + 2.7599998*eta_d_ddot3 + v_ref1*(t42 + t43 + t0*t46 - t2*t45) + v_ref2*(t7 - t26 + t0*t45 + t2*t46) + v_ref3*(0.08*t31 + 0.75*t30 + 1.9) - Kd_31*t8 - Kd_32*t9 - Kd_33*t10 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - t42*v_ref1 - t7*v_ref2 - 1.0948*t2*t21 + 1.0948*t0*t25;
    }
    if (!cybership2_finite_(tau, 3u)) {
        cybership2_zero_(tau, 3u);
        return CYBERSHIP2_ERR_RANGE;
    }
    return CYBERSHIP2_OK;
}

int cybership2_reference_init(cybership2_reference_t *state, const double eta[3])
{
    size_t i;
    if (state == NULL) {
        return CYBERSHIP2_ERR_NULL;
    }
    if (eta == NULL || !cybership2_finite_(eta, 3u)) {
        cybership2_zero_(state->eta_d, 3u);
        cybership2_zero_(state->eta_d_dot, 3u);
        cybership2_zero_(state->eta_d_ddot, 3u);
        return eta == NULL ? CYBERSHIP2_ERR_NULL : CYBERSHIP2_ERR_NONFINITE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = eta[i];
        state->eta_d_dot[i] = 0.0;
        state->eta_d_ddot[i] = 0.0;
    }
    return CYBERSHIP2_OK;
}

static void cybership2_zero3_(double *a, double *b, double *c)
{
    if (a != NULL) {
        cybership2_zero_(a, 3u);
    }
    if (b != NULL) {
        cybership2_zero_(b, 3u);
    }
    if (c != NULL) {
        cybership2_zero_(c, 3u);
    }
}

/* One DOF of the step (literal parameters at each call, so the library holds no data tables). */
static void cybership2_reference_dof_(double x0, double v0, double a0, double r, double dt, double w, double zeta, double vmax,
    double amax, int angular, double *x, double *v, double *a)
{
    const double k = 2.0 * zeta + 1.0;
    double e = r - x0;
    double jerk;
    double a1;
    double lo = -amax;
    double hi = amax;
    double bound;
    if (angular) {
        /* ssa(e): e wrapped to [-pi, pi) */
        e = e - 6.283185307179586 * floor((e + 3.141592653589793) * 0.15915494309189535);
    }
    jerk = w * w * w * e - k * w * w * v0 - k * w * a0;
    a1 = a0 + jerk * dt;
    /* |a1| <= amax, and v1 = v0 + (a0 + a1) dt / 2 can reach the velocity limit with zero acceleration
     * within the next step: |a1| <= 2 (vmax -+ v1) / dt, that is a1 within these bounds */
    bound = -(vmax + v0) / dt - a0 / 2.0;
    if (bound > lo) {
        lo = bound;
    }
    bound = (vmax - v0) / dt - a0 / 2.0;
    if (bound < hi) {
        hi = bound;
    }
    if (a1 < lo) {
        a1 = lo;
    }
    if (a1 > hi) {
        a1 = hi;
    }
    jerk = (a1 - a0) / dt;
    *x = x0 + (v0 + (a0 / 2.0 + jerk * dt / 6.0) * dt) * dt;
    *v = v0 + (a0 + jerk * dt / 2.0) * dt;
    *a = a1;
}

int cybership2_reference_step(cybership2_reference_t *state, const double setpoint[3], double dt, double eta_d[3],
    double eta_d_dot[3], double eta_d_ddot[3])
{
    double x[3];
    double v[3];
    double a[3];
    size_t i;
    if (state == NULL || setpoint == NULL || eta_d == NULL || eta_d_dot == NULL || eta_d_ddot == NULL) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NULL;
    }
    if (!isfinite(dt) || !cybership2_finite_(setpoint, 3u) || !cybership2_finite_(state->eta_d, 3u)
        || !cybership2_finite_(state->eta_d_dot, 3u) || !cybership2_finite_(state->eta_d_ddot, 3u)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_NONFINITE;
    }
    if (!(dt > 0.0 && dt <= CYBERSHIP2_REFERENCE_DT_MAX)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_DOMAIN;
    }
    cybership2_reference_dof_(state->eta_d[0], state->eta_d_dot[0], state->eta_d_ddot[0], setpoint[0], dt, 0.25, 1.0,
        1.0, 0.25, 0, &x[0], &v[0], &a[0]);
    cybership2_reference_dof_(state->eta_d[1], state->eta_d_dot[1], state->eta_d_ddot[1], setpoint[1], dt, 0.25, 1.0,
        1.0, 0.25, 0, &x[1], &v[1], &a[1]);
    cybership2_reference_dof_(state->eta_d[2], state->eta_d_dot[2], state->eta_d_ddot[2], setpoint[2], dt, 0.25, 1.0,
        1.0, 0.25, 1, &x[2], &v[2], &a[2]);
    if (!cybership2_finite_(x, 3u) || !cybership2_finite_(v, 3u) || !cybership2_finite_(a, 3u)) {
        cybership2_zero3_(eta_d, eta_d_dot, eta_d_ddot);
        return CYBERSHIP2_ERR_RANGE;
    }
    for (i = 0; i < 3u; ++i) {
        state->eta_d[i] = x[i];
        state->eta_d_dot[i] = v[i];
        state->eta_d_ddot[i] = a[i];
        eta_d[i] = x[i];
        eta_d_dot[i] = v[i];
        eta_d_ddot[i] = a[i];
    }
    return CYBERSHIP2_OK;
}
