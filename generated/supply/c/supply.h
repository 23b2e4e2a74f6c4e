/*
 * supply.h: port-Hamiltonian model and v-dPBC tracking controllers of supply (double).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:     supply (3 DOF) - Offshore supply vessel (L = 76.2 m, m = 6000 t), 3-DOF DP model, Fossen, Sagatun & Sorensen 1996, dimensional
 * Generator:  marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:     R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *             of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *             Approach"; deviations from the print in docs/errata.md. Equation labels below are the paper's.
 * Source of the vessel data:
 *   T. I. Fossen, S. I. Sagatun, A. J. Sorensen (1996), Identification of dynamically
 *   positioned ships, Control Engineering Practice 4(3):369-376; non-dimensional matrices Mbis,
 *   Dbis and L, m, g as transcribed in cybergalactic/MSS CRAFT/SHIP/models/supply.m (version of
 *   2026-06-11) and cybergalactic/PythonVehicleSimulator
 *   src/python_vehicle_simulator/vehicles/supply.py (version of 2024-03-28). The values have
 *   not been compared with the 1996 paper itself. BIS SCALING (Fossen's "bis" system: mass unit
 *   m, length unit L, time unit sqrt(L/g); hence linear velocity sqrt(gL), angular velocity
 *   sqrt(g/L), force m g, moment m g L). With L = 76.2 m, m = 6.0e6 kg, g = 9.81 m/s^2, Tinv =
 *   diag(1, 1, L): M = m Tinv Mbis Tinv, i.e. M_ij = m Mbis_ij l_i l_j with l = (1, 1, L), and
 *   D = m sqrt(g/L) Tinv Dbis Tinv, i.e. D_ij = m sqrt(g/L) Dbis_ij l_i l_j. MSS writes the
 *   same thing as M = mass Tinv^2 (T Mbis Tinv) with T = Tinv^-1, which is identical because
 *   Tinv^2 T = Tinv. sqrt(g/L) = 0.358804 1/s, m sqrt(g/L) = 2152822.72 kg/s. Mbis = [[1.1274,
 *   0, 0], [0, 1.8902, -0.0744], [0, -0.0744, 0.1278]], Dbis = [[0.0358, 0, 0], [0, 0.1183,
 *   -0.0124], [0, -0.0041, 0.0308]] (S1, S2). The dimensional numbers below were recomputed
 *   from these and round to the same values as S2's M3 and D3. M is the TOTAL inertia (rigid
 *   body plus added mass): the sources use it as the only inertia matrix in nu_dot = M^-1 (tau
 *   - D nu), so inertia.mass_matrix is used. D is the sources' linear damping matrix exactly
 *   (already in the positive convention, tau - D nu); it is NOT symmetric (D23 = -m sqrt(gL)
 *   0.0124, D32 = -m sqrt(gL) 0.0041) and is kept as a full matrix. The sources' model has no
 *   Coriolis term (a linear DP model); here C is derived from M by Kirchhoff's equations as for
 *   every craft, which adds the rigid-body/added-mass Coriolis forces that the linear DP model
 *   neglects (they are small at DP speeds). The model is stated to be valid only for station
 *   keeping and low speed (U < 3 m/s, S1). The controller gains and the simulation scenario are
 *   defaults of this library, not published values: Kd = diag(M) / 20 s, rounded.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, psi], nu = [u, v, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function):
 *   - the caller owns all memory; inputs first, in the documented order, the output last;
 *   - returns SUPPLY_OK (0), or a negative SUPPLY_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (SUPPLY_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h> and <stddef.h>; double arithmetic.
 */
#ifndef SUPPLY_H
#define SUPPLY_H

#ifdef __cplusplus
extern "C" {
#endif

#define SUPPLY_VESSEL "supply"
#define SUPPLY_DOF 3
#define SUPPLY_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef SUPPLY_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define SUPPLY_OK 0
/* A pointer argument is NULL. */
#define SUPPLY_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define SUPPLY_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < SUPPLY_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define SUPPLY_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define SUPPLY_ERR_RANGE (-4)
#endif

/* |cos(theta)| below which the chart functions fail with SUPPLY_ERR_SINGULAR (unused: 3 DOF has no singularity). */
#define SUPPLY_SINGULAR_COS_THRESHOLD 1.0e-06

/* Gains of the tracking controllers, each 3 x 3 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi (symmetric positive definite), damping injection Kd (SPD). */
typedef struct {
    double Lambda[9];
    double Pi[9];
    double Kd[9];
} supply_gains_t;

/* Initializer of the vessel file's default gains: supply_gains_t g = SUPPLY_DEFAULT_GAINS; */
#define SUPPLY_DEFAULT_GAINS \
    { \
        {0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.05}, \
        {0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.05}, \
        {340000.0, 0.0, 0.0, 0.0, 570000.0, 0.0, 0.0, 0.0, 220000000.0} \
    }

/*
 * supply_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 libm calls.
 */
int supply_J(const double eta[3], double out[9]);

/*
 * supply_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 libm calls.
 */
int supply_J_inv(const double eta[3], double out[9]);

/*
 * supply_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[9] (output): 3x3 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int supply_mass_matrix(double out[9]);

/*
 * supply_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 0 libm calls.
 */
int supply_coriolis(const double nu[3], double out[9]);

/*
 * supply_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int supply_damping(const double nu[3], double out[9]);

/*
 * supply_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[3] (output): vector of 3; {b}; N and N m
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int supply_restoring(const double eta[3], double out[3]);

/*
 * supply_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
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
 * Cost after CSE: 2 add/sub, 10 mul, 0 div, 2 libm calls.
 */
int supply_M_eta(const double eta[3], double out[9]);

/*
 * supply_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 11 mul, 0 div, 2 libm calls.
 */
int supply_M_eta_dot(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 15 add/sub, 31 mul, 0 div, 2 libm calls.
 */
int supply_C_eta(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 2 add/sub, 12 mul, 0 div, 2 libm calls.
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
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int supply_g_eta(const double eta[3], double out[3]);

/*
 * supply_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 8 add/sub, 18 mul, 0 div, 2 libm calls.
 */
int supply_S_L_christoffel(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 11 add/sub, 21 mul, 0 div, 2 libm calls.
 */
int supply_S_L_alt(const double eta[3], const double eta_dot[3], double out[9]);

/*
 * supply_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 23 add/sub, 36 mul, 0 div, 2 libm calls.
 */
int supply_L(const double eta[3], const double p[3], double out[9]);

/*
 * supply_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 26 add/sub, 48 mul, 0 div, 2 libm calls.
 */
int supply_E(const double eta[3], const double p[3], double out[9]);

/*
 * supply_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 26 add/sub, 49 mul, 0 div, 2 libm calls.
 */
int supply_S_H(const double eta[3], const double p[3], double out[9]);

/*
 * supply_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 2 add/sub, 12 mul, 0 div, 2 libm calls.
 */
int supply_D_H(const double eta[3], const double p[3], double out[9]);

/*
 * supply_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 10 mul, 0 div, 0 libm calls.
 */
int supply_H_body(const double eta[3], const double p_b[3], double out[1]);

/*
 * supply_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 6 add/sub, 14 mul, 0 div, 2 libm calls.
 */
int supply_H_inertial(const double eta[3], const double p[3], double out[1]);

/*
 * supply_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: body-frame force and moment tau [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 16 add/sub, 21 mul, 0 div, 2 libm calls.
 */
int supply_f_body(const double eta[3], const double p_b[3], const double tau[3], double out[6]);

/*
 * supply_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: body-frame force and moment tau [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot and p_dot in {n} coordinates
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 38 add/sub, 57 mul, 0 div, 2 libm calls.
 */
int supply_f_inertial(const double eta[3], const double p[3], const double tau[3], double out[6]);

/*
 * supply_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
 * Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 [m/s^2, rad/s^2]
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~ [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite), n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) [N s/m, N m s/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 76 add/sub, 82 mul, 0 div, 3 libm calls.
 */
int supply_tau_body(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3]);

/*
 * supply_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 [m/s^2, rad/s^2]
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~ [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite), n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) [N s/m, N m s/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 110 add/sub, 132 mul, 0 div, 3 libm calls.
 */
int supply_tau_inertial(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3]);

#ifdef __cplusplus
}
#endif

#endif /* SUPPLY_H */
