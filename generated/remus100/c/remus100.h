/*
 * remus100.h: port-Hamiltonian model and v-dPBC tracking controllers of remus100 (double).
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:     remus100 (6 DOF) - REMUS 100 AUV, Fossen's semi-empirical MSS model (spheroid M_RB, Imlay added mass, linear + drag damping)
 * Generator:  marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:     R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *             of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *             Approach"; deviations from the print in docs/errata.md. Equation labels below are the paper's.
 * Source of the vessel data:
 *   cybergalactic/MSS, CRAFT/AUV/models/remus100.m (version of 2026-07-24), with spheroid.m,
 *   imlay61.m, Dmtrx.m, forceLiftDrag.m, coeffLiftDrag.m, crossFlowDrag.m, cylinderDrag.m,
 *   gravity.m in the same version (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and
 *   Motion Control, Ch. 8; Allen, Vorus & Prestero, OCEANS 2000). Chosen over T. Prestero
 *   (2001), Verification of a Six-Degree of Freedom Simulation Model for the REMUS Autonomous
 *   Underwater Vehicle, MSc thesis, MIT/WHOI, because Prestero's tables have no linear damping
 *   (D(0) = 0) and over PythonVehicleSimulator remus100.py because that copy computes m = 31.03
 *   kg (a = L/2) while stating 31.9 kg. GEOMETRY [R1]: L = 1.6, D = 0.19, a = 1.0096 L/2 =
 *   0.80768 m, b = 1.0096 D/2 = 0.095912 m (prolate spheroid scaled to m = 31.9 kg), r_bG = [0,
 *   0, 0.02] m (CG below CO), r_bB = [0, 0, 0] (CB at CO), r44 = 0.3. RIGID BODY (spheroid.m,
 *   rho = 1025): m = 4/3 pi rho a b^2 = 31.9005 kg, Ix = 2/5 m b^2 = 0.117383, Iy = Iz = 1/5 m
 *   (a^2 + b^2) = 4.22073 kg m^2 about the CG; spheroid.m forms M_RB = H(r_bG)^T
 *   diag(m,m,m,Ix,Iy,Iz) H(r_bG), which is what this format builds from mass, inertia about the
 *   CG and r_g (checked: M_RB[1][5] = m z_g = 0.638010). ADDED MASS (imlay61.m, rho = 1026, so
 *   its m' = 31.9316 kg, Ix' = 0.117497, Iy' = 4.22485 differ slightly from spheroid.m's rho =
 *   1025; kept as in the source): e = sqrt(1 - (b/a)^2) = 0.992924, Lamb's k-factors k1 =
 *   0.0270359, k2 = 0.948702, k' = 0.850647; M_A = diag(m' k1, m' k2, m' k2, r44 Ix', k' Iy',
 *   k' Iy') (diagonal, positive, at CO). RESTORING: g = gravity(63.446827 deg) = 9.82178 m/s^2
 *   (WGS-84 formula in gravity.m); W = B = m g = 313.320 N ("B = W" in [R1]); r_g = [0, 0,
 *   0.02], r_b = [0, 0, 0]. LINEAR DAMPING (Dmtrx.m with T1 = T2 = 20 s, T3 = T2, T6 = 1 s,
 *   zeta4 = 0.3, zeta5 = 0.8, M = M_RB + M_A): D_L = diag(M11/T1, M22/T2, M33/T2, 2 zeta4 w4
 *   M44, 2 zeta5 w5 M55, M66/T6) with w4 = sqrt(W z_g / M44) = 6.15534 rad/s, w5 = sqrt(W z_g /
 *   M55) = 0.894750 rad/s. DROPPED: [R1] multiplies D_L[1][1] by exp(-3 U_g) so that the linear
 *   surge damping vanishes at speed; the expression language has no exp, so the zero-speed
 *   value is kept. At 1.5 m/s this overestimates surge drag by about 2.4 N (1.638*1.5*(1 -
 *   exp(-4.5))) against the hull drag of 14.0 N. (Note: [R1] writes U_g = sqrt(nu(1)^1 +
 *   nu(2)^2), apparently a typo for nu(1)^2; PythonVehicleSimulator fades both surge and sway
 *   with exp(-3 U_r).) HULL DRAG (forceLiftDrag.m, rho = 1026): S = 0.7 L D = 0.2128 m^2, CD_0
 *   = 0.42 pi b^2 / S = 0.0570392 (Cd = 0.42 from Allen et al. 2000); at zero angle of attack X
 *   = -0.5 rho S CD_0 |u| u, i.e. X_|u|u = -6.22676 kg/m, so D_q[1][1] = 6.22676. DROPPED: the
 *   lift force (CL_alpha = pi AR/(1 + sqrt(1 + (AR/2)^2)) = 0.265997, AR = D^2/S, so about 0.5
 *   rho S CL_alpha = 29.04 kg/m times u w) is perpendicular to the flow and does no work, so it
 *   is not damping; also the induced drag CL^2/(pi e AR) and the heave component of the drag at
 *   nonzero angle of attack. (The lift could be written as a skew-symmetric pair D13 = -29.04
 *   w, D31 = +29.04 w, valid for u > 0 and small alpha; not included in this file.) CROSS-FLOW
 *   DRAG (crossFlowDrag.m, 'cylinder' model, rho = 1025, 21 strips x = -L/2:L/20:L/2, dx =
 *   L/20): Y = -0.5 rho D Cd_2D sum |v + x r| (v + x r) dx, likewise Z, M, N. Cd_2D = Cd(Re)
 *   kappa(L/D) (cylinderDrag.m, DNV-RP-C205): for cross-flow speeds below about 0.13 m/s (Re =
 *   U_cf L 1e6 < 2.1e5, sub-critical) Cd = 1.21 and kappa(8.42) = 0.661053, Cd_2D = 0.799874
 *   (constant value used here). Diagonal terms: D_q[2][2] = D_q[3][3] = 0.5 rho D Cd_2D (21 dx)
 *   = 130.851 kg/m, D_q[5][5] = D_q[6][6] = 0.5 rho D Cd_2D sum |x|^3 dx = 19.3012 kg m^2 (sum
 *   |x|^3 dx = 0.247808 m^4). DROPPED: the Reynolds-number dependence (drag crisis: Cd_2D falls
 *   to 0.23-0.55 for cross-flow speeds of 0.2-3 m/s, so the constant overestimates cross-flow
 *   drag there) and the v-r and w-q mixing of the strip integral (the pure-v, pure-r, pure-w
 *   and pure-q values are exact; odd cross terms vanish by fore-aft symmetry of the strips).
 *   Roll has no quadratic damping in [R1]. NOT REPRESENTABLE: [R1] sets the added-mass Coriolis
 *   terms CA(5,3), CA(3,5), CA(5,1), CA(1,5), CA(6,1), CA(1,6), CA(6,2), CA(2,6) to zero ("can
 *   destabilize the model", the Munk moment); this toolchain always derives C from M by
 *   Kirchhoff's equations, so the Munk moment (about (M_A22 - M_A11) u v = 29.4 u v in yaw) is
 *   present here. Propeller, rudder and stern-plane forces are actuator models and not part of
 *   this file. YVV CHECK (public transcriptions of Prestero 2001 give Y_vv = -1.31e3 or -131
 *   kg/m): the cross-flow integral above, with this model's own numbers, gives 130.85 kg/m for
 *   sway; the transcriptions that print Y_vv = -1.31e3 give Z_ww = -1.31e2 in the same table,
 *   and the body is axisymmetric, so -131 kg/m is the physically consistent value and -1.31e3
 *   is most likely a typo (not compared with the printed thesis itself). The controller gains
 *   and the simulation scenario are defaults of this library, not published values: Kd = 1.0
 *   1/s * diag(M_RB + M_A), rounded.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, z, phi, theta, psi] (zyx Euler angles), nu = [u, v, w, p, q, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function):
 *   - the caller owns all memory; inputs first, in the documented order, the output last;
 *   - returns REMUS100_OK (0), or a negative REMUS100_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (REMUS100_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h> and <stddef.h>; double arithmetic.
 */
#ifndef REMUS100_H
#define REMUS100_H

#ifdef __cplusplus
extern "C" {
#endif

#define REMUS100_VESSEL "remus100"
#define REMUS100_DOF 6
#define REMUS100_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef REMUS100_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define REMUS100_OK 0
/* A pointer argument is NULL. */
#define REMUS100_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define REMUS100_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < REMUS100_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define REMUS100_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define REMUS100_ERR_RANGE (-4)
#endif

/* |cos(theta)| below which the chart functions fail with REMUS100_ERR_SINGULAR. */
#define REMUS100_SINGULAR_COS_THRESHOLD 1.0e-06

/* Gains of the tracking controllers, each 6 x 6 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi (symmetric positive definite), damping injection Kd (SPD). */
typedef struct {
    double Lambda[36];
    double Pi[36];
    double Kd[36];
} remus100_gains_t;

/* Initializer of the vessel file's default gains: remus100_gains_t g = REMUS100_DEFAULT_GAINS; */
#define REMUS100_DEFAULT_GAINS \
    { \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5}, \
        {33.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 62.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 62.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.17, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 7.8, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 7.8} \
    }

/*
 * remus100_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 17 mul, 1 div, 6 libm calls.
 */
int remus100_J(const double eta[6], double out[36]);

/*
 * remus100_J_inv: closed-form inverse J^-1(eta), nu = J^-1 eta_dot.
 * Paper: eq:FossenmodelLagrange. Closed-form inverse of J(eta).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {n} rates to {b} velocities; dimensionless
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 13 mul, 0 div, 6 libm calls.
 */
int remus100_J_inv(const double eta[6], double out[36]);

/*
 * remus100_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[36] (output): 6x6 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 libm calls.
 */
int remus100_mass_matrix(double out[36]);

/*
 * remus100_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 10 mul, 0 div, 0 libm calls.
 */
int remus100_coriolis(const double nu[6], double out[36]);

/*
 * remus100_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 5 add/sub, 5 mul, 0 div, 5 libm calls.
 */
int remus100_damping(const double nu[6], double out[36]);

/*
 * remus100_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {b}; N and N m
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 3 mul, 0 div, 3 libm calls.
 */
int remus100_restoring(const double eta[6], double out[6]);

/*
 * remus100_potential: potential energy P(eta) of gravity and buoyancy.
 * Paper: assumptionDonaire. Potential energy P(eta), J^T dP/deta = g.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 2 mul, 0 div, 2 libm calls.
 */
int remus100_potential(const double eta[6], double out[1]);

/*
 * remus100_M_eta: inertial-frame inertia M_eta = J^-T M J^-1.
 * Paper: eq:matricesequations-inertial. Inertial-frame inertia J^-T M J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 35 add/sub, 86 mul, 0 div, 6 libm calls.
 */
int remus100_M_eta(const double eta[6], double out[36]);

/*
 * remus100_M_eta_dot: time derivative of M_eta along eta_dot.
 * Paper: eq:CoriolisInertial. Time derivative of M_eta along eta_dot.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 62 add/sub, 150 mul, 0 div, 6 libm calls.
 */
int remus100_M_eta_dot(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * remus100_C_eta: Fossen's inertial Coriolis matrix C_eta(eta, eta_dot).
 * Paper: eq:matricesequations-inertial. Fossen's inertial Coriolis matrix.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 193 add/sub, 353 mul, 2 div, 6 libm calls.
 */
int remus100_C_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * remus100_D_eta: inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1.
 * Paper: eq:matricesequations-inertial. Inertial damping J^-T D J^-1.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 33 add/sub, 79 mul, 0 div, 11 libm calls.
 */
int remus100_D_eta(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * remus100_g_eta: inertial restoring vector J^-T g = dP/deta.
 * Paper: eq:matricesequations-inertial. Inertial restoring J^-T g = dP/deta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {n} coordinates eta; N and N m per rad
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 4 mul, 0 div, 4 libm calls.
 */
int remus100_g_eta(const double eta[6], double out[6]);

/*
 * remus100_S_L_christoffel: skew matrix from the Christoffel symbols of M_eta.
 * Paper: eq:SlLagrangian. Skew matrix from the Christoffel symbols of M_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 203 add/sub, 301 mul, 0 div, 6 libm calls.
 */
int remus100_S_L_christoffel(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * remus100_S_L_alt: alternative skew matrix printed after eq:SlLagrangian.
 * Paper: eq:SlLagrangian. Alternative skew matrix printed after eq:SlLagrangian.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   eta_dot[6]: inertial velocity eta_dot = d eta/dt [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 138 add/sub, 247 mul, 0 div, 6 libm calls.
 */
int remus100_S_L_alt(const double eta[6], const double eta_dot[6], double out[36]);

/*
 * remus100_L: interconnection-dissipation block L(eta, p) of the inertial pH model.
 * Paper: eq:pH-inertial. Interconnection-dissipation block L(eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 147 add/sub, 238 mul, 1 div, 11 libm calls.
 */
int remus100_L(const double eta[6], const double p[6], double out[36]);

/*
 * remus100_E: E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 299 add/sub, 498 mul, 2 div, 6 libm calls.
 */
int remus100_E(const double eta[6], const double p[6], double out[36]);

/*
 * remus100_S_H: skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1).
 * Paper: eq:pH-inertial-alternative. S^H = E + M_eta_dot/2, skew (errata E1).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 299 add/sub, 499 mul, 2 div, 6 libm calls.
 */
int remus100_S_H(const double eta[6], const double p[6], double out[36]);

/*
 * remus100_D_H: D^H = D_eta(eta, M_eta^-1 p).
 * Paper: eq:pH-inertial-alternative. D^H = D_eta(eta, M_eta^-1 p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {n} coordinates eta
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 42 add/sub, 107 mul, 1 div, 11 libm calls.
 */
int remus100_D_H(const double eta[6], const double p[6], double out[36]);

/*
 * remus100_H_body: Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta).
 * Paper: eq:pH-body-Hamiltonian. Hamiltonian in (eta, p_b).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_RANGE.
 * Cost after CSE: 10 add/sub, 22 mul, 0 div, 2 libm calls.
 */
int remus100_H_body(const double eta[6], const double p_b[6], double out[1]);

/*
 * remus100_H_inertial: Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta).
 * Paper: eq:pH-inertial-Hamiltonian. Hamiltonian in (eta, p).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   out[1] (output): scalar; J (joule)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 24 add/sub, 52 mul, 1 div, 6 libm calls.
 */
int remus100_H_inertial(const double eta[6], const double p[6], double out[1]);

/*
 * remus100_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 55 add/sub, 88 mul, 1 div, 11 libm calls.
 */
int remus100_f_body(const double eta[6], const double p_b[6], const double tau[6], double out[12]);

/*
 * remus100_f_inertial: vector field [eta_dot; p_dot] of the inertial pH model.
 * Paper: eq:pH-inertial. [eta_dot; p_dot] of the inertial pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p[6]: inertial momentum p = M_eta(eta) eta_dot (eq:Diffeo-body-inertial) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: body-frame force and moment tau [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot and p_dot in {n} coordinates
 *
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 230 add/sub, 352 mul, 2 div, 11 libm calls.
 */
int remus100_f_inertial(const double eta[6], const double p[6], const double tau[6], double out[12]);

/*
 * remus100_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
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
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 329 add/sub, 396 mul, 1 div, 14 libm calls.
 */
int remus100_tau_body(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const remus100_gains_t *gains, double tau[6]);

/*
 * remus100_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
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
 * Returns REMUS100_OK, REMUS100_ERR_NULL, REMUS100_ERR_NONFINITE, REMUS100_ERR_SINGULAR (|cos theta| < REMUS100_SINGULAR_COS_THRESHOLD), REMUS100_ERR_RANGE.
 * Cost after CSE: 636 add/sub, 810 mul, 2 div, 14 libm calls.
 */
int remus100_tau_inertial(const double eta[6], const double nu[6], const double eta_d[6], const double eta_d_dot[6], const double eta_d_ddot[6], const remus100_gains_t *gains, double tau[6]);

#ifdef __cplusplus
}
#endif

#endif /* REMUS100_H */
