/*
 * bluerov2_heavy.h: port-Hamiltonian model and v-dPBC tracking controllers of bluerov2_heavy (double).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:     bluerov2_heavy (6 DOF) - BlueROV2 Heavy (8 thrusters), von Benzon et al. 2022 benchmark model, Fossen 6-DOF, NED/FRD body frame
 * Generator:  marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:     R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *             of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *             Approach"; deviations from the print in docs/errata.md. Equation labels below are the paper's.
 * Source of the vessel data:
 *   von Benzon M., Sorensen F.F., Uth E., Jouffroy J., Liniger J., Pedersen S. (2022), An
 *   Open-Source Benchmark Simulator: Control of a BlueROV2 Underwater Robot, J. Mar. Sci. Eng.
 *   10(12):1898, doi:10.3390/jmse10121898, Appendix Table A1. Values as transcribed in
 *   ViktorNfa/bluerov2_dynamics, fossen/BlueROV2.py, and in AndreasKing-Goks/0_THESIS,
 *   RESULTS/Util/BlueROV2_param.m, which agree with each other; they have not been compared
 *   with the printed table itself. FRAME: Fossen body frame (x fwd, y stbd, z down), origin CO
 *   = CG (r_g = 0 in all transcriptions). SIGNS. Table A1 lists the hydrodynamic coefficients
 *   as positive magnitudes ([V1] comments "paper forgets to add a minus sign"; [M2] and [A1]
 *   also list positive values). The SNAME derivatives are their negatives: X_udot = -6.36, ...,
 *   X_u = -13.7, ..., X_u|u| = -141, ... ([V1] and [M1] store them like this). The positive
 *   convention of this format is M_A = -diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) =
 *   diag(table magnitudes), D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r) = diag(table magnitudes),
 *   D_q = -diag(X_u|u|, ...) = diag(table magnitudes), and D(nu) = D_L + D_q*diag(|nu|). This
 *   matches [V1] _damping(): D_ii = -X_u - X_u|u|*|u|. WRONG-SIGN TRANSCRIPTIONS (not used):
 *   [W1] stores the positive magnitudes as the SNAME derivatives (Xu = 13.7, Mq = 0.8, Xabs_u =
 *   141, ...) and then forms D = -diag(Xu..) - diag(Xabs_u*|u|..). This gives NEGATIVE damping
 *   (an anti-damped model, e.g. effective M_q term +0.8 instead of -0.8). It also sets MA =
 *   -diag(6.36, ...) and M = MRB + MA, which LOWERS the inertia (M_11 = 7.14 kg instead of
 *   19.86 kg). It has a typo M_q|q| = 0.4 (all other transcriptions have 0.47). A further
 *   public variant changes K_p to -0.9 (and in one copy Y_v to -6.0), sets B = W and r_b =
 *   [0,0,-0.02]. Those are user tuning, not Table A1. VALIDATION: without a flag the toolchain
 *   rejects this file ("symmetric part of D(nu) is not positive definite at nu = 0 (smallest
 *   eigenvalue 0)"), because D(0) = D_L is singular in sway, roll and yaw. No linear damping is
 *   added; damping.semidefinite_at_rest: true (the format's rule for a source with no linear
 *   damping in some DOF) is set. LINEAR DAMPING HAS ZERO ENTRIES: Y_v = 0, K_p = 0, N_r = 0 in
 *   every transcription ([V1], [A1], [M1], [M2]). Sway, roll and yaw are damped only
 *   quadratically, so D_L is positive SEMI-definite (three zero eigenvalues), not positive
 *   definite. None of the table linear coefficients has the "wrong" sign once the table
 *   magnitudes are read as -(SNAME derivative). M_q = -0.8 (SNAME) -> D_L[4][4] = +0.8. If the
 *   table's +0.8 is used directly as the SNAME M_q, the pitch linear damping becomes -0.8
 *   (anti-damped). That is the [W1] error. DISAGREEMENTS. Added mass: [V1]/[M2]/[W1] (and two
 *   public Unity C# copies, "Added from OSBS") give 6.36, 7.12, 18.68, 0.189, 0.135, 0.222.
 *   [A1]/[M1] give 6.3567, 7.1206, 18.6863 (M1: 18.69), 0.1858, 0.1348, 0.2215. All agree after
 *   rounding EXCEPT K_pdot: 0.1858 rounds to 0.186, not 0.189. The added mass K_pdot = 0.189
 *   follows the majority of the independent transcriptions; [A1] and [M1] give 0.1858, a
 *   difference of 0.003 kg m^2 (about 0.7 % of M_44). K_p|p|: 1.19 ([V1],[M2]) vs 1.192
 *   ([A1],[M1]); 1.19 is used (the same value after rounding). DENSITY/GRAVITY. rho = 1000
 *   kg/m^3 (fresh water) and g = 9.82 m/s^2 as in [V1] (rho=1000.0, g=9.82) and [M2]. [A1] uses
 *   g = 9.81 and rho = 999.7. W = m*g = 13.5*9.82 = 132.57 N. B = rho*g*V = 1000*9.82*0.0134 =
 *   131.588 N. W - B = +0.98 N, so the vehicle is slightly heavy. The real values are kept (W
 *   != B). With g = 9.81: W = 132.435 N, B = 131.454 N. r_b = [0, 0, -0.01] m: CB 1 cm above CG
 *   ([V1] zb=-0.01, [A1] rb=[0;0;-0.01], [M1] zB=-0.01, [M2] b_center). Inertia: diagonal
 *   Ix=0.26, Iy=0.23, Iz=0.37 kg m^2 about CG (= CO), with no products of inertia (all
 *   sources). The controller gains and the simulation scenario are defaults of this library,
 *   not published values: Kd = 1.0 1/s * diag(M_RB + M_A), rounded.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, z, phi, theta, psi] (zyx Euler angles), nu = [u, v, w, p, q, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function):
 *   - the caller owns all memory; inputs first, in the documented order, the output last;
 *   - returns BLUEROV2_HEAVY_OK (0), or a negative BLUEROV2_HEAVY_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (BLUEROV2_HEAVY_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h> and <stddef.h>; double arithmetic.
 */
#ifndef BLUEROV2_HEAVY_H
#define BLUEROV2_HEAVY_H

#ifdef __cplusplus
extern "C" {
#endif

#define BLUEROV2_HEAVY_VESSEL "bluerov2_heavy"
#define BLUEROV2_HEAVY_DOF 6
#define BLUEROV2_HEAVY_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef BLUEROV2_HEAVY_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define BLUEROV2_HEAVY_OK 0
/* A pointer argument is NULL. */
#define BLUEROV2_HEAVY_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define BLUEROV2_HEAVY_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define BLUEROV2_HEAVY_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define BLUEROV2_HEAVY_ERR_RANGE (-4)
#endif

/* |cos(theta)| below which the chart functions fail with BLUEROV2_HEAVY_ERR_SINGULAR. */
#define BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD 1.0e-06

/* Gains of the tracking controllers, each 6 x 6 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi (symmetric positive definite), damping injection Kd (SPD). */
typedef struct {
    double Lambda[36];
    double Pi[36];
    double Kd[36];
} bluerov2_heavy_gains_t;

/* Initializer of the vessel file's default gains: bluerov2_heavy_gains_t g = BLUEROV2_HEAVY_DEFAULT_GAINS; */
#define BLUEROV2_HEAVY_DEFAULT_GAINS \
    { \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {20.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 21.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 32.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.45, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.37, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.6} \
    }

/*
 * bluerov2_heavy_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 17 mul, 1 div, 6 libm calls.
 */
int bluerov2_heavy_J(const double eta[6], double out[36]);

/*
 * bluerov2_heavy_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 13 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_J_inv(const double eta[6], double out[36]);

/*
 * bluerov2_heavy_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[36] (output): 6x6 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int bluerov2_heavy_mass_matrix(double out[36]);

/*
 * bluerov2_heavy_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 6 mul, 0 div, 0 libm calls.
 */
int bluerov2_heavy_coriolis(const double nu[6], double out[36]);

/*
 * bluerov2_heavy_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 3 add/sub, 6 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_damping(const double nu[6], double out[36]);

/*
 * bluerov2_heavy_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {b}; N and N m
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 7 mul, 0 div, 4 libm calls.
 */
int bluerov2_heavy_restoring(const double eta[6], double out[6]);

/*
 * bluerov2_heavy_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 2 libm calls.
 */
int bluerov2_heavy_potential(const double eta[6], double out[1]);

/*
 * bluerov2_heavy_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 29 add/sub, 67 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_M_eta(const double eta[6], double out[36]);

/*
 * bluerov2_heavy_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 46 add/sub, 108 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * bluerov2_heavy_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 143 add/sub, 282 mul, 2 div, 6 libm calls.
 */
int bluerov2_heavy_C_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * bluerov2_heavy_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 32 add/sub, 81 mul, 0 div, 12 libm calls.
 */
int bluerov2_heavy_D_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * bluerov2_heavy_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {n} coordinates eta; N and N m per rad
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 10 add/sub, 34 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_g_eta(const double eta[6], double out[6]);

/*
 * bluerov2_heavy_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 135 add/sub, 246 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * bluerov2_heavy_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 88 add/sub, 187 mul, 0 div, 6 libm calls.
 */
int bluerov2_heavy_S_L_alt(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * bluerov2_heavy_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 125 add/sub, 227 mul, 1 div, 12 libm calls.
 */
int bluerov2_heavy_L(const double eta[6], const double p[6], double out[36]);

/*
 * bluerov2_heavy_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 199 add/sub, 376 mul, 2 div, 6 libm calls.
 */
int bluerov2_heavy_E(const double eta[6], const double p[6], double out[36]);

/*
 * bluerov2_heavy_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 199 add/sub, 372 mul, 2 div, 6 libm calls.
 */
int bluerov2_heavy_S_H(const double eta[6], const double p[6], double out[36]);

/*
 * bluerov2_heavy_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 33 add/sub, 97 mul, 1 div, 12 libm calls.
 */
int bluerov2_heavy_D_H(const double eta[6], const double p[6], double out[36]);

/*
 * bluerov2_heavy_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 7 add/sub, 15 mul, 0 div, 2 libm calls.
 */
int bluerov2_heavy_H_body(const double eta[6], const double p_b[6], double out[1]);

/*
 * bluerov2_heavy_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 21 add/sub, 45 mul, 1 div, 6 libm calls.
 */
int bluerov2_heavy_H_inertial(const double eta[6], const double p[6], double out[1]);

/*
 * bluerov2_heavy_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 47 add/sub, 93 mul, 1 div, 12 libm calls.
 */
int bluerov2_heavy_f_body(const double eta[6], const double p_b[6], const double tau[6], double out[12]);

/*
 * bluerov2_heavy_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot and p_dot in {n} coordinates
 *
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 209 add/sub, 339 mul, 2 div, 12 libm calls.
 */
int bluerov2_heavy_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12]);

/*
 * bluerov2_heavy_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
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
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 322 add/sub, 392 mul, 1 div, 15 libm calls.
 */
int bluerov2_heavy_tau_body(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const bluerov2_heavy_gains_t *gains, double tau[6]);

/*
 * bluerov2_heavy_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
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
 * Returns BLUEROV2_HEAVY_OK, BLUEROV2_HEAVY_ERR_NULL, BLUEROV2_HEAVY_ERR_NONFINITE, BLUEROV2_HEAVY_ERR_SINGULAR (|cos theta| < BLUEROV2_HEAVY_SINGULAR_COS_THRESHOLD), BLUEROV2_HEAVY_ERR_RANGE.
 * Cost after CSE: 509 add/sub, 662 mul, 2 div, 15 libm calls.
 */
int bluerov2_heavy_tau_inertial(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const bluerov2_heavy_gains_t *gains, double tau[6]);

#ifdef __cplusplus
}
#endif

#endif /* BLUEROV2_HEAVY_H */
