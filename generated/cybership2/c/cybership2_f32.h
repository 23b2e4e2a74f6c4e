/*
 * cybership2_f32.h: port-Hamiltonian model and v-dPBC tracking controllers of cybership2 (float).
 *
 * The lean firmware API: the body-frame model (J, M, C(nu), D(nu), g(eta)), the vector field of the
 * body port-Hamiltonian model, the two tracking laws (plain and with integral action) and the reference filter that feeds them. The paper's inertial-frame quantities and the
 * quantities behind its proofs are in cybership2_analysis_f32.h, which includes this header.
 *
 * GENERATED FILE, DO NOT EDIT. Regenerate with `make generate` (marine-ph generate).
 *
 * Vessel:      cybership2 (3 DOF) - CyberShip II model ship (m = 23.8 kg, L = 1.255 m), Skjetne,
 *              Fossen & Kokotovic 2004, nonlinear damping
 * Reference:   R. Skjetne, T. I. Fossen, P. V. Kokotovic (2004), Adaptive maneuvering, with
 *              experiments, for a model ship in a marine control laboratory, Automatica
 *              40(3):373-383, parameter table
 * Vessel file: vessels/cybership2.yaml (the full source notes: conversions, cross-checks)
 * Generator:   marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)
 * Method:      R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control
 *              of Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity
 *              Approach"; deviations from the print in docs/errata.md. Equation labels are the paper's.
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, psi], nu = [u, v, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function, here and in cybership2_analysis_f32.h):
 *   - the caller owns all memory; inputs first, in the documented order, the output (or outputs) last;
 *   - returns CYBERSHIP2_OK (0), or a negative CYBERSHIP2_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (CYBERSHIP2_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h>, <stddef.h> and <stdint.h>; float arithmetic only (fabsf, floorf; sinf and cosf only beyond the range of the inline sine and cosine): no double
 *     is used anywhere, for single-precision FPUs (Cortex-M4F and the like).
 *   - not to be compiled with -ffast-math (refused below): it lets the compiler assume every value is
 *     finite and so delete the checks behind CYBERSHIP2_ERR_NONFINITE and CYBERSHIP2_ERR_RANGE.
 */
#ifndef CYBERSHIP2_F32_H
#define CYBERSHIP2_F32_H

#if defined(__FAST_MATH__)
#error "cybership2_f32.h: -ffast-math removes the finiteness checks behind the error codes; compile without it"
#endif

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
/* A finite argument is outside its domain (the reference filter's step dt <= 0 or above its maximum). */
#define CYBERSHIP2_ERR_DOMAIN (-5)
/* An iterative solver reached its step bound (the control allocator, if the craft has one); outputs zeroed. */
#define CYBERSHIP2_ERR_ITERATIONS (-6)
#endif

/* |cos(theta)| below which the chart functions fail with CYBERSHIP2_ERR_SINGULAR (unused: 3 DOF has no singularity). */
#define CYBERSHIP2_F32_SINGULAR_COS_THRESHOLD 0.001f

/* Gains of the tracking controllers, each 3 x 3 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi [N/m, N m/rad] (symmetric positive definite), damping injection
 * Kd [N s/m, N m s/rad] (SPD); units per diagonal entry, translation then rotation. */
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

/* Gains of the tracking laws with integral action (cybership2_f32_tau_body_integral, cybership2_f32_tau_inertial_integral),
 * each 3 x 3 row-major: Lambda, Pi, Kd as in cybership2_f32_gains_t, and the integral gain Ki
 * [N/m, N m/rad] (symmetric positive definite) on the integrator state z in {n} (docs/integral-action.md). */
typedef struct {
    float Lambda[9];
    float Pi[9];
    float Kd[9];
    float Ki[9];
} cybership2_f32_integral_gains_t;

/* Initializer of the vessel file's default gains with integral action (Ki: controller.Ki of the vessel file,
 * or its default beta_eta sym(Kd)):
 * cybership2_f32_integral_gains_t g = CYBERSHIP2_F32_DEFAULT_INTEGRAL_GAINS; */
#define CYBERSHIP2_F32_DEFAULT_INTEGRAL_GAINS \
    { \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {0.5f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.5f}, \
        {26.0f, 0.0f, 0.0f, 0.0f, 34.0f, 0.0f, 0.0f, 0.0f, 2.8f}, \
        {13.0f, 0.0f, 0.0f, 0.0f, 17.0f, 0.0f, 0.0f, 0.0f, 1.4f} \
    }

/*
 * cybership2_f32_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_J(const float eta[3], float out[9]);

/*
 * cybership2_f32_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[9] (output): 3x3 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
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
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 0 elementary functions.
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
 * Cost after CSE: 10 add/sub, 11 mul, 0 div, 3 elementary functions.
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
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
 */
int cybership2_f32_restoring(const float eta[3], float out[3]);

/*
 * cybership2_f32_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: force and moment tau in {b} [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 97 add/sub, 57 mul, 0 div, 5 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_f_body(const float eta[3], const float p_b[3], const float tau[3], float out[6]);

/*
 * cybership2_f32_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
 * Paper: eq:controlaw1. Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 80 add/sub, 82 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_tau_body(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3]);

/*
 * cybership2_f32_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 80 add/sub, 82 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_tau_inertial(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const cybership2_f32_gains_t *gains, float tau[3]);

/*
 * cybership2_f32_tau_body_integral: body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md).
 * Paper: eq:controlaw1. Body-frame v-dPBC law with integral action (extends eq. controlaw1): [tau; z_dot].
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   z[3]: integrator state z in {n} [m, m, rad], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md)
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   gains->Ki[9]: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *   z_dot[3] (output): vector of 3; integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 95 add/sub, 96 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_tau_body_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const cybership2_f32_integral_gains_t *gains, float tau[3], float z_dot[3]);

/*
 * cybership2_f32_tau_inertial_integral: inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md).
 * Paper: eq:controlaw1-inertial. Inertial-frame v-dPBC law with integral action (extends eq. controlaw1-inertial): [tau; z_dot].
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   nu[3]: body velocity nu in {b} [m/s, m/s, rad/s]
 *   eta_d[3]: desired pose, same units and frame as eta (angles need not be wrapped)
 *   eta_d_dot[3]: desired velocity d eta_d/dt in {n} [m/s, m/s, rad/s]
 *   eta_d_ddot[3]: desired acceleration d^2 eta_d/dt^2 in {n} [m/s^2, rad/s^2]
 *   z[3]: integrator state z in {n} [m, m, rad], owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md)
 *   gains->Lambda[9]: gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {n} [1/s], n x n row-major
 *   gains->Pi[9]: metric Pi (symmetric positive definite); Pi eta~ is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   gains->Kd[9]: damping injection Kd (symmetric positive definite) on the velocity error ({b} in tau_body, {n} in tau_inertial) [N s/m, N m s/rad], n x n row-major
 *   gains->Ki[9]: integral gain Ki (symmetric positive definite); Ki z is a force in {n} coordinates [N/m, N m/rad], n x n row-major
 *   tau[3] (output): vector of 3; body-frame force and moment tau in {b}; N and N m
 *   z_dot[3] (output): vector of 3; integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE, CYBERSHIP2_ERR_RANGE.
 * Cost after CSE: 95 add/sub, 96 mul, 0 div, 6 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int cybership2_f32_tau_inertial_integral(const float eta[3], const float nu[3], const float eta_d[3], const float eta_d_dot[3], const float eta_d_ddot[3], const float z[3], const cybership2_f32_integral_gains_t *gains, float tau[3], float z_dot[3]);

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
 * (r - eta_d on psi) is wrapped with Fossen's ssa, so a heading setpoint takes the short way round;
 * the stored angles of eta_d are wrapped too, to [-pi, pi) by ssa after every step and at init (the rounded
 * angle moved by whole turns; the tracking laws take eta - eta_d modulo 2 pi), so a craft turning one way for
 * hours keeps the resolution of its heading (docs/codegen.md, "Reference filter").
 *
 * Parameters from vessels/cybership2.yaml (section reference, or its defaults), per DOF in the order of eta:
 */
/* natural frequency omega [rad/s] */
#define CYBERSHIP2_F32_REFERENCE_OMEGA { 0.25f, 0.25f, 0.25f }
/* relative damping ratio zeta */
#define CYBERSHIP2_F32_REFERENCE_ZETA { 1.0f, 1.0f, 1.0f }
/* velocity limit on |eta_d_dot| [m/s, rad/s] */
#define CYBERSHIP2_F32_REFERENCE_VELOCITY_LIMIT { 1.0f, 1.0f, 1.0f }
/* acceleration limit on |eta_d_ddot| [m/s^2, rad/s^2] */
#define CYBERSHIP2_F32_REFERENCE_ACCELERATION_LIMIT { 0.25f, 0.25f, 0.25f }
/* Largest accepted step dt [s]: half the stability limit of the discrete model for the smallest omega/zeta pair. */
#define CYBERSHIP2_F32_REFERENCE_DT_MAX 1.3504359f

/* State of the reference filter; every field in {n}, in the order of eta. */
typedef struct {
    float eta_d[3];      /* desired pose [m, rad]; angles wrapped to [-pi, pi) */
    float eta_d_dot[3];  /* d eta_d/dt [m/s, rad/s] */
    float eta_d_ddot[3]; /* d^2 eta_d/dt^2 [m/s^2, rad/s^2] */
} cybership2_f32_reference_t;

/*
 * cybership2_f32_reference_init: the state of a craft at rest at eta (eta_d = eta with its angles wrapped to [-pi, pi),
 * eta_d_dot = eta_d_ddot = 0).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   state (output): the filter state
 *
 * Returns CYBERSHIP2_OK, CYBERSHIP2_ERR_NULL, CYBERSHIP2_ERR_NONFINITE; on failure *state is zeroed (unless state is NULL).
 */
int cybership2_f32_reference_init(cybership2_f32_reference_t *state, const float eta[3]);

/*
 * cybership2_f32_reference_step: advance the filter by dt towards setpoint; write the new eta_d, eta_d_dot and
 * eta_d_ddot (the new state) to the outputs, ready for cybership2_f32_tau_body / cybership2_f32_tau_inertial.
 *
 *   state (input and output): the filter state, from cybership2_f32_reference_init or the previous step (angles
 *   in any turn; the step stores them wrapped)
 *   setpoint[3]: the commanded pose r in {n} [m, rad] (an angle in any turn: the filter takes the short way)
 *   dt: the step [s], 0 < dt <= CYBERSHIP2_F32_REFERENCE_DT_MAX
 *   eta_d[3], eta_d_dot[3], eta_d_ddot[3] (outputs): the new state [m, rad], [m/s, rad/s], [m/s^2, rad/s^2]
 *
 * Returns CYBERSHIP2_OK; CYBERSHIP2_ERR_NULL (any pointer NULL); CYBERSHIP2_ERR_NONFINITE (a NaN or infinite
 * element of setpoint, of *state, or dt); CYBERSHIP2_ERR_DOMAIN (dt <= 0 or dt > CYBERSHIP2_F32_REFERENCE_DT_MAX);
 * CYBERSHIP2_ERR_RANGE (a new state element overflows). On failure the three outputs are zeroed (those not
 * NULL) and *state is unchanged. The outputs may alias the fields of *state or setpoint.
 */
int cybership2_f32_reference_step(cybership2_f32_reference_t *state, const float setpoint[3], float dt, float eta_d[3],
    float eta_d_dot[3], float eta_d_ddot[3]);

#ifdef __cplusplus
}
#endif

#endif /* CYBERSHIP2_F32_H */
