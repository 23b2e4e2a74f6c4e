/*
 * supply_analysis.h: analysis functions of supply (double): the paper's inertial-frame
 * quantities, the Hamiltonians, the inertial vector field and the matrices behind its proofs.
 *
 * Not needed to run the model or the controllers on a target: those are in supply.h,
 * which this header includes (return codes, supply_gains_t and the calling convention are
 * documented there and shared). The function names carry the same prefix supply_.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:      supply (3 DOF) - Offshore supply vessel (L = 76.2 m, m = 6000 t), 3-DOF DP model,
 *              Fossen, Sagatun & Sorensen 1996, dimensional
 * Reference:   T. I. Fossen, S. I. Sagatun, A. J. Sorensen (1996), Identification of dynamically
 *              positioned ships, Control Engineering Practice 4(3):369-376
 * Vessel file: vessels/supply.yaml (the full source notes: conversions, cross-checks)
 * Generator:   marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:      R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *              of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *              Approach"; deviations from the print in docs/errata.md. Equation labels are the paper's.
 */
#ifndef SUPPLY_ANALYSIS_H
#define SUPPLY_ANALYSIS_H

#include "supply.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * supply_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_J_inv(const double eta[3], double out[9]);

/*
 * supply_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
 */
int supply_potential(const double eta[3], double out[1]);

/*
 * supply_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 2 add/sub, 10 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_M_eta(const double eta[3], double out[9]);

/*
 * supply_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 11 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 9 add/sub, 25 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_C_eta(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 2 add/sub, 12 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_D_eta(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[3] (output): vector of 3; {n} coordinates eta; N and N m per rad
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
 */
int supply_g_eta(const double eta[3], double out[3]);

/*
 * supply_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 5 add/sub, 11 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt in {n} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 11 add/sub, 21 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_S_L_alt(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 798 add/sub, 324 mul, 0 div, 8 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_L(const double eta[3], const double p[3], double out[9]);

/*
 * supply_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 787 add/sub, 315 mul, 0 div, 8 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_E(const double eta[3], const double p[3], double out[9]);

/*
 * supply_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 786 add/sub, 309 mul, 0 div, 8 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_S_H(const double eta[3], const double p[3], double out[9]);

/*
 * supply_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 782 add/sub, 309 mul, 0 div, 8 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_D_H(const double eta[3], const double p[3], double out[9]);

/*
 * supply_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 78 add/sub, 41 mul, 0 div, 0 elementary functions.
 */
int supply_H_body(const double eta[3], const double p_b[3], double out[1]);

/*
 * supply_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 782 add/sub, 303 mul, 0 div, 6 elementary functions.
 */
int supply_H_inertial(const double eta[3], const double p[3], double out[1]);

/*
 * supply_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot in {n} coordinates (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: force and moment tau in {b} [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot and p_dot in {n} coordinates
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 813 add/sub, 345 mul, 0 div, 8 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6]);

#ifdef __cplusplus
}
#endif

#endif /* SUPPLY_ANALYSIS_H */
