/*
 * rexrov_f32.h: port-Hamiltonian model and v-dPBC tracking controllers of rexrov (float).
 *
 * The lean firmware API: the body-frame model (J, M, C(nu), D(nu), g(eta)), the vector field of the
 * body port-Hamiltonian model, the two tracking laws (plain and with integral action) and the reference filter that feeds them. The paper's inertial-frame quantities and the
 * quantities behind its proofs are in rexrov_analysis_f32.h, which includes this header.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:      rexrov (6 DOF) - RexROV work-class ROV (SF 30k based) from uuv_simulator, Fossen
 *              6-DOF model, NED/FRD body frame
 * Reference:   uuvsimulator/uuv_simulator (master branch of 2020-06-15), files
 *              uuv_descriptions/urdf/rexrov_base.xacro and
 *              uuv_descriptions/urdf/rexrov.gazebo.xacro [...]
 * Vessel file: vessels/rexrov.yaml (the full source notes: conversions, cross-checks)
 * Generator:   marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:      R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *              of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *              Approach"; deviations from the print in docs/errata.md. Equation labels are the paper's.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, z, phi, theta, psi] (zyx Euler angles), nu = [u, v, w, p, q, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function, here and in rexrov_analysis_f32.h):
 *   - the caller owns all memory; inputs first, in the documented order, the output (or outputs) last;
 *   - returns REXROV_OK (0) (or, from rexrov_f32_allocate, the non-error REXROV_SATURATED (1)), or a negative REXROV_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (REXROV_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h>, <stddef.h> and <stdint.h>; float arithmetic only (fabsf, floorf; sinf and cosf only beyond the range of the inline sine and cosine): no double
 *     is used anywhere, for single-precision FPUs (Cortex-M4F and the like).
 *   - not to be compiled with -ffast-math (refused below): it lets the compiler assume every value is
 *     finite and so delete the checks behind REXROV_ERR_NONFINITE and REXROV_ERR_RANGE.
 */
#ifndef REXROV_F32_H
#define REXROV_F32_H

#if defined(__FAST_MATH__)
#error "rexrov_f32.h: -ffast-math removes the finiteness checks behind the error codes; compile without it"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define REXROV_F32_VESSEL "rexrov"
#define REXROV_F32_DOF 6
#define REXROV_F32_GENERATOR_VERSION "marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)"

#ifndef REXROV_OK
/* Return codes (shared by the double and the float library of this vessel). */
#define REXROV_OK 0
/* A pointer argument is NULL. */
#define REXROV_ERR_NULL (-1)
/* An input element is NaN or infinite. */
#define REXROV_ERR_NONFINITE (-2)
/* Singular pitch: |cos(theta)| < REXROV_F32_SINGULAR_COS_THRESHOLD (6 DOF, functions that use J, J^-1 or T). */
#define REXROV_ERR_SINGULAR (-3)
/* Every input is finite but a result element is not (overflow of the working precision, e.g. for huge
 * inputs): the outputs are zeroed rather than returned as infinities or NaN. */
#define REXROV_ERR_RANGE (-4)
/* A finite argument is outside its domain (the reference filter's step dt <= 0 or above its maximum). */
#define REXROV_ERR_DOMAIN (-5)
/* An iterative solver reached its step bound (the control allocator, if the craft has one); outputs zeroed. */
#define REXROV_ERR_ITERATIONS (-6)
/* Not an error: the control allocator met the thrust limits (or the rank of B) before the commanded force;
 * its outputs are the constrained optimum. */
#define REXROV_SATURATED 1
#endif

/* |cos(theta)| below which the chart functions fail with REXROV_ERR_SINGULAR. */
#define REXROV_F32_SINGULAR_COS_THRESHOLD 0.001f

/* Gains of the tracking controllers, each 6 x 6 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi [N/m, N m/rad] (symmetric positive definite), damping injection
 * Kd [N s/m, N m s/rad] (SPD); units per diagonal entry, translation then rotation. */
typedef struct {
    float Lambda[36];
    float Pi[36];
    float Kd[36];
} rexrov_f32_gains_t;

/* Initializer of the vessel file's default gains: rexrov_f32_gains_t g = REXROV_F32_DEFAULT_GAINS; */
#define REXROV_F32_DEFAULT_GAINS \
    { \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {2640.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 3080.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 5520.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1060.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1640.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 920.0f} \
    }

/* Gains of the tracking laws with integral action (rexrov_f32_tau_body_integral, rexrov_f32_tau_inertial_integral),
 * each 6 x 6 row-major: Lambda, Pi, Kd as in rexrov_f32_gains_t, and the integral gain Ki
 * [N/m, N m/rad] (symmetric positive definite) on the integrator state z in {n} (docs/integral-action.md). */
typedef struct {
    float Lambda[36];
    float Pi[36];
    float Kd[36];
    float Ki[36];
} rexrov_f32_integral_gains_t;

/* Initializer of the vessel file's default gains with integral action (Ki: controller.Ki of the vessel file,
 * or its default beta_eta sym(Kd)):
 * rexrov_f32_integral_gains_t g = REXROV_F32_DEFAULT_INTEGRAL_GAINS; */
#define REXROV_F32_DEFAULT_INTEGRAL_GAINS \
    { \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {2640.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 3080.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 5520.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1060.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1640.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 920.0f}, \
        {1320.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1540.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 2760.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 530.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 820.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 460.0f} \
    }

/*
 * rexrov_f32_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[36] (output): 6x6 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 4 add/sub, 17 mul, 1 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_J(const float eta[6], float out[36]);

/*
 * rexrov_f32_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[36] (output): 6x6 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns REXROV_OK, REXROV_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
 */
int rexrov_f32_mass_matrix(float out[36]);

/*
 * rexrov_f32_coriolis: Coriolis-centripetal matrix C(nu), skew-symmetric.
 * Paper: eq:Coriolis-centripetal-Body. Coriolis-centripetal matrix C(nu), skew.
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; C nu is in N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 30 add/sub, 36 mul, 0 div, 0 elementary functions.
 */
int rexrov_f32_coriolis(const float nu[6], float out[36]);

/*
 * rexrov_f32_damping: hydrodynamic damping matrix D(nu).
 * Paper: eq:FossenmodelLagrange. Hydrodynamic damping matrix D(nu).
 *
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   out[36] (output): 6x6 matrix, row-major; {b}; D nu is in N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 6 add/sub, 6 mul, 0 div, 6 elementary functions.
 */
int rexrov_f32_damping(const float nu[6], float out[36]);

/*
 * rexrov_f32_restoring: restoring forces and moments g(eta).
 * Paper: eq:FossenmodelLagrange. Restoring forces and moments g(eta), body frame.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   out[6] (output): vector of 6; {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 7 mul, 0 div, 4 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_restoring(const float eta[6], float out[6]);

/*
 * rexrov_f32_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   p_b[6]: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s x3, kg m^2/s x3]
 *   tau[6]: force and moment tau in {b} [N x3, N m x3]
 *   out[12] (output): vector of 12; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 566 add/sub, 320 mul, 1 div, 12 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_f_body(const float eta[6], const float p_b[6], const float tau[6], float out[12]);

/*
 * rexrov_f32_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
 * Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 315 add/sub, 343 mul, 1 div, 15 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_tau_body(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const rexrov_f32_gains_t *gains, float tau[6]);

/*
 * rexrov_f32_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 315 add/sub, 342 mul, 1 div, 15 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_tau_inertial(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const rexrov_f32_gains_t *gains, float tau[6]);

/*
 * rexrov_f32_tau_body_integral: body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md).
 * Paper: eq:controlaw1. Body-frame v-dPBC law with integral action (extends eq. controlaw1): [tau; z_dot].
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   z[6]: integrator state z in {n} [m x3, rad x3], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md)
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   gains->Ki[36]: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *   z_dot[6] (output): vector of 6; integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 371 add/sub, 403 mul, 1 div, 15 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_tau_body_integral(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const float z[6], const rexrov_f32_integral_gains_t *gains, float tau[6], float z_dot[6]);

/*
 * rexrov_f32_tau_inertial_integral: inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md).
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC law with integral action (extends eq. controlaw1-inertial): [tau; z_dot].
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   nu[6]: body velocity nu in {b} [m/s x3, rad/s x3]
 *   eta_d[6]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[6]: desired velocity d eta_d/dt in {n} [m/s x3, rad/s x3]
 *   eta_d_ddot[6]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   z[6]: integrator state z in {n} [m x3, rad x3], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md)
 *   gains->Lambda[36]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[36]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[36]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   gains->Ki[36]: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   tau[6] (output): vector of 6; body-frame force and moment tau in {b}; N and N m
 *   z_dot[6] (output): vector of 6; integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE, REXROV_ERR_SINGULAR (|cos theta| < REXROV_F32_SINGULAR_COS_THRESHOLD), REXROV_ERR_RANGE.
 * Cost after CSE: 371 add/sub, 402 mul, 1 div, 15 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int rexrov_f32_tau_inertial_integral(const float eta[6], const float nu[6], const float eta_d[6], const float eta_d_dot[6], const float eta_d_ddot[6], const float z[6], const rexrov_f32_integral_gains_t *gains, float tau[6], float z_dot[6]);

/*
 * Reference filter (guidance): setpoints to a smooth desired trajectory for the tracking laws.
 * Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., ch. 12 (MSS refModel):
 * per DOF a first-order low-pass filter in cascade with a mass-damper-spring system,
 *   eta_d''' + (2 zeta + 1) omega eta_d'' + (2 zeta + 1) omega^2 eta_d' + omega^3 eta_d = omega^3 r,
 * with the velocity and acceleration limits acting inside the dynamics, on the jerk: over each step the
 * jerk is constant, clamped so that |eta_d_ddot| <= the acceleration limit and |eta_d_dot| <= the velocity
 * limit over the step, and the chain eta_d, eta_d_dot, eta_d_ddot is integrated exactly for that
 * jerk (and the acceleration is kept small enough that the velocity limit is approached without
 * chattering). The outputs are therefore one C^1 piecewise-cubic trajectory whose derivatives are eta_d_dot and
 * eta_d_ddot exactly, limits active or not (docs/codegen.md, "Reference filter"). The error of an angle
 * (r - eta_d on phi, theta, psi) is wrapped with Fossen's ssa, so a heading setpoint takes the short way round;
 * the stored angles of eta_d are wrapped too, to [-pi, pi) by ssa after every step and at init (the rounded
 * angle moved by whole turns; the tracking laws take eta - eta_d modulo 2 pi), so a craft turning one way for
 * hours keeps the resolution of its heading (docs/codegen.md, "Reference filter").
 *
 * Parameters from vessels/rexrov.yaml (section reference, or its defaults), per DOF in the order of eta:
 */
/* natural frequency omega [rad/s] */
#define REXROV_F32_REFERENCE_OMEGA { 0.25f, 0.25f, 0.25f, 0.25f, 0.25f, 0.25f }
/* relative damping ratio zeta */
#define REXROV_F32_REFERENCE_ZETA { 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f }
/* velocity limit on |eta_d_dot| [m/s, rad/s] */
#define REXROV_F32_REFERENCE_VELOCITY_LIMIT { 5.0f, 5.0f, 5.0f, 2.0f, 2.0f, 2.0f }
/* acceleration limit on |eta_d_ddot| [m/s^2, rad/s^2] */
#define REXROV_F32_REFERENCE_ACCELERATION_LIMIT { 1.25f, 1.25f, 1.25f, 0.5f, 0.5f, 0.5f }
/* Largest accepted step dt [s]: half the stability limit of the discrete model for the smallest omega/zeta pair. */
#define REXROV_F32_REFERENCE_DT_MAX 1.3504359f

/* State of the reference filter; every field in {n}, in the order of eta. */
typedef struct {
    float eta_d[6];      /* desired pose [m, rad]; angles wrapped to [-pi, pi) */
    float eta_d_dot[6];  /* d eta_d/dt [m/s, rad/s] */
    float eta_d_ddot[6]; /* d^2 eta_d/dt^2 [m/s^2, rad/s^2] */
} rexrov_f32_reference_t;

/*
 * rexrov_f32_reference_init: the state of a craft at rest at eta (eta_d = eta with its angles wrapped to [-pi, pi),
 * eta_d_dot = eta_d_ddot = 0).
 *
 *   eta[6]: pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)
 *   state (output): the filter state
 *
 * Returns REXROV_OK, REXROV_ERR_NULL, REXROV_ERR_NONFINITE; on failure *state is zeroed (unless state is NULL).
 */
int rexrov_f32_reference_init(rexrov_f32_reference_t *state, const float eta[6]);

/*
 * rexrov_f32_reference_step: advance the filter by dt towards setpoint; write the new eta_d, eta_d_dot and
 * eta_d_ddot (the new state) to the outputs, ready for rexrov_f32_tau_body / rexrov_f32_tau_inertial.
 *
 *   state (input and output): the filter state, from rexrov_f32_reference_init or the previous step (angles
 *   in any turn; the step stores them wrapped)
 *   setpoint[6]: the commanded pose r in {n} [m, rad] (an angle in any turn: the filter takes the short way)
 *   dt: the step [s], 0 < dt <= REXROV_F32_REFERENCE_DT_MAX
 *   eta_d[6], eta_d_dot[6], eta_d_ddot[6] (outputs): the new state [m, rad], [m/s, rad/s], [m/s^2, rad/s^2]
 *
 * Returns REXROV_OK; REXROV_ERR_NULL (any pointer NULL); REXROV_ERR_NONFINITE (a NaN or infinite
 * element of setpoint, of *state, or dt); REXROV_ERR_DOMAIN (dt <= 0 or dt > REXROV_F32_REFERENCE_DT_MAX);
 * REXROV_ERR_RANGE (a new state element overflows). On failure the three outputs are zeroed (those not
 * NULL) and *state is unchanged. The outputs may alias the fields of *state or setpoint.
 */
int rexrov_f32_reference_step(rexrov_f32_reference_t *state, const float setpoint[6], float dt, float eta_d[6],
    float eta_d_dot[6], float eta_d_ddot[6]);

/*
 * Control allocation: thrusts u that produce a generalized force tau = B u (Fossen 2021, Handbook of Marine Craft
 * Hydrodynamics and Motion Control, 2nd ed., ch. 11), for the 8 fixed thrusters of vessels/rexrov.yaml
 * (section actuators). tau [N, N m] is in {b} (FRD: x forward, y starboard, z down; moments about the origin of
 * {b}) in the order X, Y, Z, K, M, N; u [N] is the thrust of each thruster along its direction, in the order of
 * REXROV_F32_THRUSTER_NAMES, bounded by REXROV_F32_THRUST_MIN <= u <= REXROV_F32_THRUST_MAX.
 *
 * The allocation is lexicographic and exact (docs/allocation.md):
 *   stage 1: the force closest to tau in the Q-norm, b* = argmin (b - tau)^T Q (b - tau) over b in (1 - margin) Z,
 *            Z = {B u : u_min <= u <= u_max} the attainable set (48 facets, in the coordinates of range(B), rank 6);
 *   stage 2: the least effort producing it, u = argmin u^T W u subject to B u = b* and the bounds.
 * Both are strictly convex quadratic programs, solved by the dual active-set method of Goldfarb and Idnani
 * (1983, Math. Programming 27:1-33) with at most REXROV_F32_ALLOCATION_MAX_ITERATIONS steps each.
 * The margin (REXROV_F32_ALLOCATION_MARGIN) keeps b* inside Z after rounding, so that stage 2 is feasible.
 */
/* Number of thrusters r (columns of B, entries of u). */
#define REXROV_F32_THRUSTERS 8
/* Thruster names, in the order of u: static const char *const names[REXROV_F32_THRUSTERS] = REXROV_F32_THRUSTER_NAMES; */
#define REXROV_F32_THRUSTER_NAMES { "t0", "t1", "t2", "t3", "t4", "t5", "t6", "t7" }
/* Thrust configuration matrix B, 6 x 8 row-major [N per N of thrust; m for the moment rows K, M, N]: tau = B u. */
#define REXROV_F32_THRUST_CONFIGURATION { 0.15974255f, 0.15974255f, -0.15974255f, -0.15974255f, 0.70710677f, 0.70710677f, -0.70710677f, -0.70710677f, 0.21361f, -0.21361f, 0.21361f, -0.21361f, -0.70710677f, 0.70710677f, -0.70710677f, 0.70710677f, -0.9637703f, -0.9637703f, -0.9637703f, -0.9637703f, 0.0f, 0.0f, 0.0f, 0.0f, 0.43523198f, -0.43523198f, 0.43523198f, -0.43523198f, -0.09121677f, 0.09121677f, -0.09121677f, 0.09121677f, -0.9430935f, -0.9430935f, 0.9430935f, 0.9430935f, -0.09121677f, -0.09121677f, 0.09121677f, 0.09121677f, -0.13688856f, 0.13688856f, 0.13688856f, -0.13688856f, 0.64879876f, -0.64879876f, -0.64879876f, 0.64879876f }
/* Thrust limits [N], per thruster: REXROV_F32_THRUST_MIN <= u <= REXROV_F32_THRUST_MAX (min <= 0 <= max). */
#define REXROV_F32_THRUST_MIN { -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f, -2000.0f }
#define REXROV_F32_THRUST_MAX { 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f, 2000.0f }
/* Weights: Q (6 x 6, row-major, diagonal) of the force error in stage 1, W (8 x 8, row-major, diagonal) of the effort in stage 2. */
#define REXROV_F32_ALLOCATION_Q { 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f }
#define REXROV_F32_ALLOCATION_W { 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f }
/* Stage 1 works on (1 - margin) Z: a force that needs more than this fraction of the attainable set is saturated. */
#define REXROV_F32_ALLOCATION_MARGIN 6.1035156e-05f
/* Steps (each adds or drops a constraint) allowed to each stage; reaching the bound fails with REXROV_ERR_ITERATIONS. */
#define REXROV_F32_ALLOCATION_MAX_ITERATIONS 216

/*
 * rexrov_f32_allocate: the thrusts of the allocation above for the force tau.
 *
 *   tau[6]: the commanded generalized force in {b} [N, N m] (e.g. from rexrov_f32_tau_body)
 *   u[8] (output): thrusts [N], within the limits
 *   tau_achieved[6] (output): B u [N, N m], the force the thrusts produce
 *
 * Returns REXROV_OK (tau is met: tau_achieved = tau to rounding); REXROV_SATURATED (positive, not an error: the
 * limits keep tau from being met; u is the constrained
 * optimum above, within the limits, and tau_achieved = B u); REXROV_ERR_NULL; REXROV_ERR_NONFINITE (a NaN or
 * infinite element of tau); REXROV_ERR_RANGE (an intermediate value overflows, for huge finite tau);
 * REXROV_ERR_SINGULAR (the equality constraints of stage 2 are dependent within the precision: cannot occur
 * for the rank-6 B of this craft unless its rounding makes them so); REXROV_ERR_ITERATIONS (a stage reached
 * REXROV_F32_ALLOCATION_MAX_ITERATIONS steps). On failure both outputs are zeroed (those not NULL).
 * tau_achieved may alias tau. Stack: fixed-size local arrays only; time: at most the iteration bound times
 * O(48 x 6) operations per stage.
 */
int rexrov_f32_allocate(const float tau[6], float u[8], float tau_achieved[6]);

#ifdef __cplusplus
}
#endif

#endif /* REXROV_F32_H */
