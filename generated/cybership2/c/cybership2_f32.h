/*
 * cybership2_f32.h: port-Hamiltonian model and v-dPBC tracking controllers of cybership2 (float).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:     cybership2 (3 DOF) - CyberShip II model ship (m = 23.8 kg, L = 1.255 m), Skjetne, Fossen & Kokotovic 2004, nonlinear damping
 * Generator:  marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:     R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *             of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *             Approach"; deviations from the print in docs/errata.md. Equation labels below are the paper's.
 * Source of the vessel data:
 *   R. Skjetne, T. I. Fossen, P. V. Kokotovic (2004), Adaptive maneuvering, with experiments,
 *   for a model ship in a marine control laboratory, Automatica 40(3):373-383, parameter table;
 *   same values as R. Skjetne, O. N. Smogeli, T. I. Fossen (2004), Modeling, Identification and
 *   Control 25(1):3-27, Tables 1, 2, 4. Values as transcribed in MarWaltz/TUD_RL,
 *   tud_rl/envs/FossenCS2.py, cross-checked with two other independent transcriptions; they
 *   have not been compared with the printed tables themselves. SIGNS. The table gives SNAME
 *   derivatives (negative for damping and added mass): X_udot = -2.0, Y_vdot = -10.0, Y_rdot =
 *   0.0, N_vdot = 0.0, N_rdot = -1.0; X_u = -0.72253, X_|u|u = -1.32742, X_uuu = -5.86643; Y_v
 *   = -0.88965, Y_|v|v = -36.47287, Y_|r|v = -0.805, Y_r = -7.250, Y_|v|r = -0.845, Y_|r|r =
 *   -3.450; N_v = 0.03130, N_|v|v = 3.95645, N_|r|v = 0.130, N_r = -1.900, N_|v|r = 0.080,
 *   N_|r|r = -0.750. M_A = -[X_udot 0 0; 0 Y_vdot Y_rdot; 0 N_vdot N_rdot] = diag(2.0, 10.0,
 *   1.0); Y_rdot = N_vdot = 0, so M_A and M are symmetric as published (no change). D(nu) is
 *   the paper's matrix form [[d11, 0, 0], [0, d22, d23], [0, d32, d33]] with the d_ij above
 *   (force -D(nu) nu), written out with the signs flipped; no cubic terms other than X_uuu
 *   appear in the table (the sway/yaw damping has no v^3 or r^3 terms). D is not symmetric (d23
 *   = 7.25 + ..., d32 = -0.0313 - ...). RIGID BODY. The paper's M_RB is [[m, 0, 0], [0, m, m
 *   x_g], [0, m x_g, I_z]] with m = 23.8 kg, x_g = 0.046 m, I_z = 1.760 kg m^2, so I_z is the
 *   yaw inertia about the body origin CO. This format takes the inertia about the CG and adds m
 *   x_g^2, so I_zz(CG) = 1.760 - 23.8*0.046^2 = 1.709639 kg m^2 is entered; the resulting
 *   M_RB[3][3] is 1.760 exactly. I_xx, I_yy are not given (3-DOF model) and do not enter M;
 *   they are set equal to I_zz(CG) only so that the tensor is positive definite. r_g = [0.046,
 *   0, 0]. Total M = [[25.8, 0, 0], [0, 33.8, 1.0948], [0, 1.0948, 2.76]]. VALIDATION: the
 *   symmetric part of D(0) = [[0.72253, 0, 0], [0, 0.88965, 7.25], [0, -0.0313, 1.9]] is
 *   INDEFINITE (det of the sway-yaw block of sym D(0) = 0.88965*1.9 - ((7.25 - 0.0313)/2)^2 =
 *   -11.34), because Y_r = -7.25 is large while N_v is almost zero; D(0) itself has eigenvalues
 *   with positive real parts. The open-loop model is therefore not dissipative at low sway
 *   speed (dH/dt = -nu^T D nu can be positive), which the paper's assumption D + D^T > 0
 *   excludes. The published numbers are kept unchanged and the file says so with
 *   damping.dissipative: false: the toolchain then requires sym(D(nu)) + Kd > 0 over the
 *   operating envelope (checked at 200 seeded samples and a 5-level grid over the box) and
 *   certifies the closed loops with sym D(nu) >= sym D(0) - c I, c = 1.5 times the worst
 *   sampled deficit (docs/vessel-format.md). OPERATING ENVELOPE |u|, |v| <= 1 m/s, |r| <= 1
 *   rad/s: a choice of this file, covering the published experiments (below 0.5 m/s) with
 *   margin; the fit says nothing about faster motion. The controller gains and the simulation
 *   scenario are defaults of this library, not published values: Kd = 1.0 1/s * diag(M),
 *   rounded.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, psi], nu = [u, v, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function):
 *   - the caller owns all memory; inputs first, in the documented order, the output last;
 *   - returns CYBERSHIP2_OK (0), or a negative CYBERSHIP2_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (CYBERSHIP2_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h> and <stddef.h>; float arithmetic only (sinf, cosf, tanf, fabsf, floorf): no double
 *     is used anywhere, for single-precision FPUs (Cortex-M4F and the like).
 */
#ifndef CYBERSHIP2_F32_H
#define CYBERSHIP2_F32_H

#ifdef __cplusplus
extern "C" {
#endif

#define CYBERSHIP2_F32_VESSEL "cybership2"
#define CYBERSHIP2_F32_DOF 3
#define CYBERSHIP2_F32_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef CYBERSHIP2_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define CYBERSHIP2_OK 0
/* A pointer argument is NULL. */
#define CYBERSHIP2_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define CYBERSHIP2_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < CYBERSHIP2_F32_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define CYBERSHIP2_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define CYBERSHIP2_ERR_RANGE (-4)
#endif

/* |cos(theta)| below which the chart functions fail with CYBERSHIP2_ERR_SINGULAR (unused: 3 DOF has no singularity). */
#define CYBERSHIP2_F32_SINGULAR_COS_THRESHOLD 0.001f

/* Gains of the tracking controllers, each 3 x 3 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi (symmetric positive definite), damping injection Kd (SPD). */
typedef struct {
    float Lambda[9];
    float Pi[9];
    float Kd[9];
} cybership2_f32_gains_t;

/* Initializer of the vessel file's default gains: cybership2_f32_gains_t g = CYBERSHIP2_F32_DEFAULT_GAINS; */
#define CYBERSHIP2_F32_DEFAULT_GAINS \
    { \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {26.0f, 0.0f, 0.0f, 0.0f, 34.0f, 0.0f, 0.0f, 0.0f, 2.8f} \
    }

/*
 * cybership2_f32_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_J(const float eta[3], float out[9]);

/*
 * cybership2_f32_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_J_inv(const float eta[3], float out[9]);

/*
 * cybership2_f32_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[9] (output): 3x3 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_mass_matrix(float out[9]);

/*
 * cybership2_f32_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_coriolis(const float nu[3], float out[9]);

/*
 * cybership2_f32_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 10 add/sub, 11 mul, 0 div, 3 libm calls.
 */
int cybership2_f32_damping(const float nu[3], float out[9]);

/*
 * cybership2_f32_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[3] (output): vector of 3; {b}; N and N m
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_restoring(const float eta[3], float out[3]);

/*
 * cybership2_f32_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_potential(const float eta[3], float out[1]);

/*
 * cybership2_f32_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 2 add/sub, 10 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_M_eta(const float eta[3], float out[9]);

/*
 * cybership2_f32_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 1 add/sub, 11 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_M_eta_dot(const float eta[3], const float eta_dot[3], float out[9]);

/*
 * cybership2_f32_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 15 add/sub, 31 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_C_eta(const float eta[3], const float eta_dot[3], float out[9]);

/*
 * cybership2_f32_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 15 add/sub, 28 mul, 0 div, 5 libm calls.
 */
int cybership2_f32_D_eta(const float eta[3], const float eta_dot[3], float out[9]);

/*
 * cybership2_f32_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[3] (output): vector of 3; {n} coordinates eta; N and N m per rad
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_g_eta(const float eta[3], float out[3]);

/*
 * cybership2_f32_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 8 add/sub, 18 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_S_L_christoffel(const float eta[3], const float eta_dot[3], float out[9]);

/*
 * cybership2_f32_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   eta_dot[3]: inertial velocity eta_dot = d eta/dt [m/s, m/s, rad/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 11 add/sub, 21 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_S_L_alt(const float eta[3], const float eta_dot[3], float out[9]);

/*
 * cybership2_f32_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 34 add/sub, 49 mul, 0 div, 5 libm calls.
 */
int cybership2_f32_L(const float eta[3], const float p[3], float out[9]);

/*
 * cybership2_f32_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 26 add/sub, 49 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_E(const float eta[3], const float p[3], float out[9]);

/*
 * cybership2_f32_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 26 add/sub, 50 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_S_H(const float eta[3], const float p[3], float out[9]);

/*
 * cybership2_f32_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[9] (output): 3x3 matrix, row-major; {n} coordinates eta
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 18 add/sub, 37 mul, 0 div, 5 libm calls.
 */
int cybership2_f32_D_H(const float eta[3], const float p[3], float out[9]);

/*
 * cybership2_f32_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 10 mul, 0 div, 0 libm calls.
 */
int cybership2_f32_H_body(const float eta[3], const float p_b[3], float out[1]);

/*
 * cybership2_f32_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 6 add/sub, 14 mul, 0 div, 2 libm calls.
 */
int cybership2_f32_H_inertial(const float eta[3], const float p[3], float out[1]);

/*
 * cybership2_f32_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: body-frame force and moment tau [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 24 add/sub, 30 mul, 0 div, 5 libm calls.
 */
int cybership2_f32_f_body(const float eta[3], const float p_b[3], const float tau[3], float out[6]);

/*
 * cybership2_f32_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p[3]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: body-frame force and moment tau [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot and p_dot in {n} coordinates
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 49 add/sub, 68 mul, 0 div, 5 libm calls.
 */
int cybership2_f32_f_inertial(const float eta[3], const float p[3], const float tau[3], float out[6]);

/*
 * cybership2_f32_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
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
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 86 add/sub, 93 mul, 0 div, 6 libm calls.
 */
int cybership2_f32_tau_body(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3]);

/*
 * cybership2_f32_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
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
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 121 add/sub, 140 mul, 0 div, 6 libm calls.
 */
int cybership2_f32_tau_inertial(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3]);

#ifdef __cplusplus
}
#endif

#endif /* CYBERSHIP2_F32_H */
