/*
 * remus100_analysis_f32.h: analysis functions of remus100 (float): the paper's inertial-frame
 * quantities, the Hamiltonians, the inertial vector field and the matrices behind its proofs.
 *
 * Not needed to run the model or the controllers on a target: those are in remus100_f32.h,
 * which this header includes (return codes, remus100_f32_gains_t and the calling convention are
 * documented there and shared). The function names carry the same prefix remus100_f32_.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:      remus100 (6 DOF) - REMUS 100 AUV, Fossen's semi-empirical MSS model (spheroid M_RB,
 *              Imlay added mass, linear + drag damping)
 * Reference:   cybergalactic/MSS, CRAFT/AUV/models/remus100.m (version of 2026-07-24), with
 *              spheroid.m, imlay61.m, Dmtrx.m, forceLiftDrag.m, coeffLiftDrag.m, crossFlowDrag.m,
 *              cylinderDrag.m, gravity.m in the same version [...]
 * Vessel file: vessels/remus100.yaml (the full source notes: conversions, cross-checks)
 * Generator:   marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:      R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *              of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *              Approach"; deviations from the print in docs/errata.md. Equation labels are the paper's.
 */
#ifndef REMUS100_ANALYSIS_F32_H
#define REMUS100_ANALYSIS_F32_H

#include "remus100_f32.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * remus100_f32_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 13 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_J_inv(const float eta[6], float out[36]);

/*
 * remus100_f32_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 2 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_potential(const float eta[6], float out[1]);

/*
 * remus100_f32_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 35 add/sub, 86 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_M_eta(const float eta[6], float out[36]);

/*
 * remus100_f32_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 101 add/sub, 236 mul, 1 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_M_eta_dot(const float eta[6], const float eta_dot[6], float out[36]);

/*
 * remus100_f32_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 130 add/sub, 252 mul, 1 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_C_eta(const float eta[6], const float eta_dot[6], float out[36]);

/*
 * remus100_f32_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 33 add/sub, 79 mul, 0 div, 11 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_D_eta(const float eta[6], const float eta_dot[6], float out[36]);

/*
 * remus100_f32_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {n} coordinates eta; N and N m per rad
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 4 mul, 0 div, 4 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_g_eta(const float eta[6], float out[6]);

/*
 * remus100_f32_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 59 add/sub, 143 mul, 1 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_S_L_christoffel(const float eta[6], const float eta_dot[6], float out[36]);

/*
 * remus100_f32_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt in {n} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 154 add/sub, 260 mul, 1 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_S_L_alt(const float eta[6], const float eta_dot[6], float out[36]);

/*
 * remus100_f32_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2504 add/sub, 1110 mul, 3 div, 29 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_L(const float eta[6], const float p[6], float out[36]);

/*
 * remus100_f32_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2496 add/sub, 1148 mul, 3 div, 24 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_E(const float eta[6], const float p[6], float out[36]);

/*
 * remus100_f32_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2489 add/sub, 1116 mul, 3 div, 24 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_S_H(const float eta[6], const float p[6], float out[36]);

/*
 * remus100_f32_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2402 add/sub, 965 mul, 2 div, 29 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_D_H(const float eta[6], const float p[6], float out[36]);

/*
 * remus100_f32_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 158 add/sub, 84 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_H_body(const float eta[6], const float p_b[6], float out[1]);

/*
 * remus100_f32_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2383 add/sub, 916 mul, 2 div, 20 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_H_inertial(const float eta[6], const float p[6], float out[1]);

/*
 * remus100_f32_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: force and moment tau in {b} [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot and p_dot in {n} coordinates
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_F32_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 2587 add/sub, 1224 mul, 4 div, 29 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int remus100_f32_f_inertial(const float eta[6], const float p[6], const float tau[6], float out[12]);

#ifdef __cplusplus
}
#endif

#endif /* REMUS100_ANALYSIS_F32_H */
