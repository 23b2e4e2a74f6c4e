/*
 * rexrov.h: port-Hamiltonian model and v-dPBC tracking controllers of rexrov (double).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:     rexrov (6 DOF) - RexROV work-class ROV (SF 30k based) from uuv_simulator, Fossen 6-DOF model, NED/FRD body frame
 * Generator:  marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:     R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *             of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *             Approach"; deviations from the print in docs/errata.md. Equation labels below are the paper's.
 * Source of the vessel data:
 *   uuvsimulator/uuv_simulator (master branch of 2020-06-15), files
 *   uuv_descriptions/urdf/rexrov_base.xacro and uuv_descriptions/urdf/rexrov.gazebo.xacro (sign
 *   and frame conventions from uuv_gazebo_plugins/uuv_gazebo_plugins/src/HydrodynamicModel.cc,
 *   class HMFossen, and BuoyantObject.cc). Those files cite: Berg, V. (2012) Development and
 *   Commissioning of a DP system for ROV SF 30k, MSc thesis, NTNU; and Dukan, F. (2014) ROV
 *   Motion Control Systems, PhD thesis, NTNU. FRAMES. The URDF/Gazebo link frame is ROS
 *   base_link: x forward, y left (port), z up (FLU). In HMFossen::ApplyHydrodynamicForces [P1]
 *   the body velocity is passed through ToNED(), which flips the signs of y and z for both the
 *   linear and the angular part, giving nu_FRD = T*nu_FLU with T = diag(1,-1,-1,1,-1,-1).
 *   Damping, added-mass and added-Coriolis forces are computed from nu_FRD, and the result is
 *   mapped back with FromNED(). So the added_mass, linear_damping and quadratic_damping numbers
 *   in [X2] are ALREADY in Fossen's x-forward / y-starboard / z-down body frame, and they are
 *   used here unchanged. The inertia tensor and the center of buoyancy are Gazebo link-frame
 *   (FLU) quantities. They are converted with T3 = diag(1,-1,-1): I_FRD = T3 * I_FLU * T3 and
 *   r_FRD = T3 * r_FLU. ADDED MASS. In [P1], added = -Ma * nu_dot, and Ca is built from Ma*nu
 *   (Fossen 2011 eq. 6.43). So the 6x6 matrix in [X2] is M_A in the positive convention (M_A =
 *   -[X_udot X_vdot ...; ...]), used as is. It is slightly non-symmetric as published:
 *   M_A[2][5] = 10.774 but M_A[5][2] = 10.775. CONVERSION: both entries are set to the mean
 *   10.7745, because M must be symmetric (a change of 5e-4 kg m, far below the precision of the
 *   data). DAMPING. In [P1] ComputeDampingMatrix: D = -DLin - sum_i DNonLin(i,i)*|nu_i|
 *   (diagonal only), and the force is tau_damp = -D*nu. In [X2] linear_damping = [-74.82 ...]
 *   and quadratic_damping = [-748.22 ...] are negative SNAME derivatives (X_u, X_u|u|, ...).
 *   The positive convention of this format is D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r) =
 *   -linear_damping and D_q = -quadratic_damping, so D(nu)_ii = D_L_ii + D_q_ii*|nu_i|. This is
 *   identical to uuv_simulator. linear_damping_forward_speed is not set for RexROV, so it
 *   defaults to 0. RIGID BODY. mass 1862.87 kg [X1]. The <inertial><origin> in [X1] is xyz="0 0
 *   0", so CG = CO = base_link origin, r_g = 0, and the inertia is about CG (= CO). URDF
 *   ixx..izz are the entries of the inertia TENSOR (the off-diagonal entries are the matrix
 *   entries themselves, not products of inertia with a minus sign in front). In FLU: [[525.39,
 *   1.44, 33.41], [1.44, 794.20, 2.6], [33.41, 2.6, 691.23]]. Converted to FRD with T3 this
 *   gives ixy -> -1.44, ixz -> -33.41, iyz -> +2.6 (below). CAVEAT: if the uuv_simulator
 *   authors pasted Berg's (probably NED) values straight into the URDF, then Berg's own tensor
 *   would be the FLU matrix above, read as FRD. The eigenvalues of the 3x3 block are the same
 *   either way; only the sign of the small ixy/ixz coupling differs. This file follows what the
 *   Gazebo model simulates. RESTORING. [X2]: volume = 1.83826 m^3 (Berg p.31),
 *   center_of_buoyancy = "0.0 0.0 0.3" in the FLU link frame, which is 0.3 m ABOVE the CG, so
 *   r_b(FRD) = [0, 0, -0.3]. Comment in [X2]: Berg eq. (3.1) gives CB [0.0822, -0.00773,
 *   0.3872], "which seem to assume NWU"; uuv_simulator replaced it with [0,0,0.3]. The
 *   uuv_simulator value is used. neutrally_buoyant = 0, so buoyancy is NOT forced equal to
 *   weight. Density rho = 1028 kg/m^3 ([R1] <fluid_density>1028.0</fluid_density>; also the
 *   default in [P2]). g = 9.81 m/s^2 is the BuoyantObject default [P2]. NOTE: at runtime
 *   UnderwaterObjectPlugin overwrites g with |world gravity|. The uuv_gazebo_worlds .world
 *   files do not set <gravity>, so the SDF default 9.8 applies there. W = m*g = 1862.87*9.81 =
 *   18274.75 N; B = rho*g*V = 1028*9.81*1.83826 = 18538.26 N (B - W = +263.5 N, net upward).
 *   With g = 9.8: W = 18256.13 N, B = 18519.37 N. These are the real values: W != B, the
 *   vehicle is positively buoyant. NOT USED:
 *   uuv_control/uuv_trajectory_control/config/models/rexrov/params.yaml (same version) holds a
 *   rounded, diagonal "controller model" (Ma diag [700,1200,3500,500,800,200], linear
 *   [-70,-70,-700,-200,-300,-100], quad [-700,-900,-1800,-600,-700,-500], cob [0,0,0.3], volume
 *   1.83826, density 1028). It is not the simulated plant. The controller gains and the
 *   simulation scenario are defaults of this library, not published values: Kd = 1.0 1/s *
 *   diag(M_RB + M_A), rounded.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, z, phi, theta, psi] (zyx Euler angles), nu = [u, v, w, p, q, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function):
 *   - the caller owns all memory; inputs first, in the documented order, the output last;
 *   - returns REXROV_OK (0), or a negative REXROV_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (REXROV_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h> and <stddef.h>; double arithmetic.
 */
#ifndef REXROV_H
#define REXROV_H

#ifdef __cplusplus
extern "C" {
#endif

#define REXROV_VESSEL "rexrov"
#define REXROV_DOF 6
#define REXROV_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef REXROV_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define REXROV_OK 0
/* A pointer argument is NULL. */
#define REXROV_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define REXROV_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < REXROV_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define REXROV_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define REXROV_ERR_RANGE (-4)
#endif

/* |cos(theta)| below which the chart functions fail with REXROV_ERR_SINGULAR. */
#define REXROV_SINGULAR_COS_THRESHOLD 1.0e-06

/* Gains of the tracking controllers, each 6 x 6 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi (symmetric positive definite), damping injection Kd (SPD). */
typedef struct {
    double Lambda[36];
    double Pi[36];
    double Kd[36];
} rexrov_gains_t;

/* Initializer of the vessel file's default gains: rexrov_gains_t g = REXROV_DEFAULT_GAINS; */
#define REXROV_DEFAULT_GAINS \
    { \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {2640.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3080.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 5520.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1060.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1640.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 920.0} \
    }

/*
 * rexrov_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 17 mul, 1 div, 6 libm calls.
 */
int rexrov_J(const double eta[6], double out[36]);

/*
 * rexrov_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 13 mul, 0 div, 6 libm calls.
 */
int rexrov_J_inv(const double eta[6], double out[36]);

/*
 * rexrov_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[36] (output): 6x6 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns REXROV_OK, REXROV_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int rexrov_mass_matrix(double out[36]);

/*
 * rexrov_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 30 add/sub, 36 mul, 0 div, 0 libm calls.
 */
int rexrov_coriolis(const double nu[6], double out[36]);

/*
 * rexrov_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 6 add/sub, 6 mul, 0 div, 6 libm calls.
 */
int rexrov_damping(const double nu[6], double out[36]);

/*
 * rexrov_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 7 mul, 0 div, 4 libm calls.
 */
int rexrov_restoring(const double eta[6], double out[6]);

/*
 * rexrov_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 2 libm calls.
 */
int rexrov_potential(const double eta[6], double out[1]);

/*
 * rexrov_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 127 add/sub, 199 mul, 0 div, 6 libm calls.
 */
int rexrov_M_eta(const double eta[6], double out[36]);

/*
 * rexrov_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 172 add/sub, 268 mul, 0 div, 6 libm calls.
 */
int rexrov_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * rexrov_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 340 add/sub, 504 mul, 2 div, 6 libm calls.
 */
int rexrov_C_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * rexrov_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 35 add/sub, 81 mul, 0 div, 12 libm calls.
 */
int rexrov_D_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * rexrov_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {n} coordinates eta; N and N m per rad
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 10 add/sub, 31 mul, 0 div, 6 libm calls.
 */
int rexrov_g_eta(const double eta[6], double out[6]);

/*
 * rexrov_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 555 add/sub, 760 mul, 0 div, 6 libm calls.
 */
int rexrov_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * rexrov_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 279 add/sub, 405 mul, 0 div, 6 libm calls.
 */
int rexrov_S_L_alt(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * rexrov_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 248 add/sub, 358 mul, 1 div, 12 libm calls.
 */
int rexrov_L(const double eta[6], const double p[6], double out[36]);

/*
 * rexrov_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 548 add/sub, 777 mul, 2 div, 6 libm calls.
 */
int rexrov_E(const double eta[6], const double p[6], double out[36]);

/*
 * rexrov_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 548 add/sub, 787 mul, 2 div, 6 libm calls.
 */
int rexrov_S_H(const double eta[6], const double p[6], double out[36]);

/*
 * rexrov_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 116 add/sub, 203 mul, 1 div, 12 libm calls.
 */
int rexrov_D_H(const double eta[6], const double p[6], double out[36]);

/*
 * rexrov_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 37 add/sub, 51 mul, 0 div, 2 libm calls.
 */
int rexrov_H_body(const double eta[6], const double p_b[6], double out[1]);

/*
 * rexrov_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 51 add/sub, 81 mul, 1 div, 6 libm calls.
 */
int rexrov_H_inertial(const double eta[6], const double p[6], double out[1]);

/*
 * rexrov_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 110 add/sub, 140 mul, 1 div, 12 libm calls.
 */
int rexrov_f_body(const double eta[6], const double p_b[6], const double tau[6], double out[12]);

/*
 * rexrov_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot and p_dot in {n} coordinates
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 332 add/sub, 473 mul, 2 div, 12 libm calls.
 */
int rexrov_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12]);

/*
 * rexrov_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
 * Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 [m/s^2, rad/s^2]
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~ [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite), n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) [N s/m, N m s/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 385 add/sub, 450 mul, 1 div, 15 libm calls.
 */
int rexrov_tau_body(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const rexrov_gains_t *gains, double tau[6]);

/*
 * rexrov_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 [m/s^2, rad/s^2]
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~ [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite), n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) [N s/m, N m s/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 862 add/sub, 1051 mul, 2 div, 15 libm calls.
 */
int rexrov_tau_inertial(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const rexrov_gains_t *gains, double tau[6]);

#ifdef __cplusplus
}
#endif

#endif /* REXROV_H */
