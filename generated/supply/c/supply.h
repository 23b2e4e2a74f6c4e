/*
 * supply.h: port-Hamiltonian model and v-dPBC tracking controllers of supply (double).
 *
 * The lean firmware API: the body-frame model (J, M, C(nu), D(nu), g(eta)), the vector field of the
 * body port-Hamiltonian model, the two tracking laws (plain and with integral action) and the reference filter that feeds them. The paper's inertial-frame quantities and the
 * quantities behind its proofs are in supply_analysis.h, which includes this header.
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
 *
 * Conventions: SNAME notation, SI units, Fossen's frames: {n} North-East-Down, {b} x forward,
 * y starboard, z down. eta = [x, y, psi], nu = [u, v, r].
 * Matrices are row-major arrays: element (i, j) of an n x n matrix is at index i*n + j.
 *
 * Calling convention (every function, here and in supply_analysis.h):
 *   - the caller owns all memory; inputs first, in the documented order, the output (or outputs) last;
 *   - returns SUPPLY_OK (0) (or, from supply_allocate, the non-error SUPPLY_SATURATED (1)), or a negative SUPPLY_ERR_* code; on failure every output
 *     element is set to 0 (unless the output pointer itself is NULL); on success every output element
 *     is finite (SUPPLY_ERR_RANGE otherwise);
 *   - all inputs are read before the first output element is written, so an output may alias an input;
 *   - reentrant and thread-safe: no global or static mutable state, no allocation, no recursion,
 *     fixed stack use (every frame static; sizes in docs/benchmarks.md);
 *   - C99; includes only <math.h>, <stddef.h> and <stdint.h>; double arithmetic.
 *   - not to be compiled with -ffast-math (refused below): it lets the compiler assume every value is
 *     finite and so delete the checks behind SUPPLY_ERR_NONFINITE and SUPPLY_ERR_RANGE.
 */
#ifndef SUPPLY_H
#define SUPPLY_H

#if defined(__FAST_MATH__)
#error "supply.h: -ffast-math removes the finiteness checks behind the error codes; compile without it"
#endif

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
/* A finite argument is outside its domain (the reference filter's step dt <= 0 or above its maximum). */
#define SUPPLY_ERR_DOMAIN (-5)
/* An iterative solver reached its step bound (the control allocator, if the craft has one); outputs zeroed. */
#define SUPPLY_ERR_ITERATIONS (-6)
/* Not an error: the control allocator met the thrust limits (or the rank of B) before the commanded force;
 * its outputs are the constrained optimum. */
#define SUPPLY_SATURATED 1
#endif

/* |cos(theta)| below which the chart functions fail with SUPPLY_ERR_SINGULAR (unused: 3 DOF has no singularity). */
#define SUPPLY_SINGULAR_COS_THRESHOLD 1.0e-06

/* Gains of the tracking controllers, each 3 x 3 row-major:
 * phi(eta~) = Lambda eta~ [1/s], metric Pi [N/m, N m/rad] (symmetric positive definite), damping injection
 * Kd [N s/m, N m s/rad] (SPD); units per diagonal entry, translation then rotation. */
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

/* Gains of the tracking laws with integral action (supply_tau_body_integral, supply_tau_inertial_integral),
 * each 3 x 3 row-major: Lambda, Pi, Kd as in supply_gains_t, and the integral gain Ki
 * [N/m, N m/rad] (symmetric positive definite) on the integrator state z in {n} (docs/integral-action.md). */
typedef struct {
    double Lambda[9];
    double Pi[9];
    double Kd[9];
    double Ki[9];
} supply_integral_gains_t;

/* Initializer of the vessel file's default gains with integral action (Ki: controller.Ki of the vessel file,
 * or its default beta_eta sym(Kd)):
 * supply_integral_gains_t g = SUPPLY_DEFAULT_INTEGRAL_GAINS; */
#define SUPPLY_DEFAULT_INTEGRAL_GAINS \
    { \
        {0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.05}, \
        {0.05, 0.0, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.05}, \
        {340000.0, 0.0, 0.0, 0.0, 570000.0, 0.0, 0.0, 0.0, 220000000.0}, \
        {17000.0, 0.0, 0.0, 0.0, 28500.0, 0.0, 0.0, 0.0, 11000000.0} \
    }

/*
 * supply_J: kinematic transformation J(eta), eta_dot = J nu.
 * Paper: eq:FossenmodelLagrange. Kinematic transformation, eta_dot = J(eta) nu.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   out[9] (output): 3x3 matrix, row-major; maps {b} velocities to {n} rates; dimensionless
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_J(const double eta[3], double out[9]);

/*
 * supply_mass_matrix: total inertia M = M_RB + M_A (a constant).
 * Paper: eq:FossenmodelLagrange. Total inertia M = M_RB + M_A, body frame.
 *
 *   out[9] (output): 3x3 matrix, row-major; {b}; kg, kg m, kg m^2
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL.
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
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
 * Cost after CSE: 1 add/sub, 3 mul, 0 div, 0 elementary functions.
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
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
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
 * Cost after CSE: 0 add/sub, 0 mul, 0 div, 0 elementary functions.
 */
int supply_restoring(const double eta[3], double out[3]);

/*
 * supply_f_body: vector field [eta_dot; p_b_dot] of the body pH model.
 * Paper: eq:pH-body. [eta_dot; p_b_dot] of the body pH model.
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   p_b[3]: body quasi-momentum p_b = M nu in {b} (eq:momentum-body-frame) [kg m/s, kg m/s, kg m^2/s]
 *   tau[3]: force and moment tau in {b} [N, N, N m]
 *   out[6] (output): vector of 6; eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 87 add/sub, 46 mul, 0 div, 2 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_f_body(const double eta[3], const double p_b[3], const double tau[3], double out[6]);

/*
 * supply_tau_body: body-frame tracking law (Proposition 3, corrected: docs/errata.md E2).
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
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 70 add/sub, 71 mul, 0 div, 3 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_tau_body(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3]);

/*
 * supply_tau_inertial: inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta.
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
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 70 add/sub, 71 mul, 0 div, 3 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_tau_inertial(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const supply_gains_t *gains, double tau[3]);

/*
 * supply_tau_body_integral: body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md).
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
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 85 add/sub, 85 mul, 0 div, 3 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_tau_body_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const supply_integral_gains_t *gains, double tau[3], double z_dot[3]);

/*
 * supply_tau_inertial_integral: inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md).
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
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE, SUPPLY_ERR_RANGE.
 * Cost after CSE: 85 add/sub, 85 mul, 0 div, 3 elementary functions (sin and cos of each angle from one inline sincos helper).
 */
int supply_tau_inertial_integral(const double eta[3], const double nu[3], const double eta_d[3], const double eta_d_dot[3], const double eta_d_ddot[3], const double z[3], const supply_integral_gains_t *gains, double tau[3], double z_dot[3]);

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
 * Parameters from vessels/supply.yaml (section reference, or its defaults), per DOF in the order of eta:
 */
/* natural frequency omega [rad/s] */
#define SUPPLY_REFERENCE_OMEGA { 0.025, 0.025, 0.025 }
/* relative damping ratio zeta */
#define SUPPLY_REFERENCE_ZETA { 1.0, 1.0, 1.0 }
/* velocity limit on |eta_d_dot| [m/s, rad/s] */
#define SUPPLY_REFERENCE_VELOCITY_LIMIT { 5.0, 5.0, 2.0 }
/* acceleration limit on |eta_d_ddot| [m/s^2, rad/s^2] */
#define SUPPLY_REFERENCE_ACCELERATION_LIMIT { 0.125, 0.125, 0.05 }
/* Largest accepted step dt [s]: half the stability limit of the discrete model for the smallest omega/zeta pair. */
#define SUPPLY_REFERENCE_DT_MAX 13.50435823863351

/* State of the reference filter; every field in {n}, in the order of eta. */
typedef struct {
    double eta_d[3];      /* desired pose [m, rad]; angles wrapped to [-pi, pi) */
    double eta_d_dot[3];  /* d eta_d/dt [m/s, rad/s] */
    double eta_d_ddot[3]; /* d^2 eta_d/dt^2 [m/s^2, rad/s^2] */
} supply_reference_t;

/*
 * supply_reference_init: the state of a craft at rest at eta (eta_d = eta with its angles wrapped to [-pi, pi),
 * eta_d_dot = eta_d_ddot = 0).
 *
 *   eta[3]: pose in {n}: x, y [m] (North, East), psi [rad] (heading)
 *   state (output): the filter state
 *
 * Returns SUPPLY_OK, SUPPLY_ERR_NULL, SUPPLY_ERR_NONFINITE; on failure *state is zeroed (unless state is NULL).
 */
int supply_reference_init(supply_reference_t *state, const double eta[3]);

/*
 * supply_reference_step: advance the filter by dt towards setpoint; write the new eta_d, eta_d_dot and
 * eta_d_ddot (the new state) to the outputs, ready for supply_tau_body / supply_tau_inertial.
 *
 *   state (input and output): the filter state, from supply_reference_init or the previous step (angles
 *   in any turn; the step stores them wrapped)
 *   setpoint[3]: the commanded pose r in {n} [m, rad] (an angle in any turn: the filter takes the short way)
 *   dt: the step [s], 0 < dt <= SUPPLY_REFERENCE_DT_MAX
 *   eta_d[3], eta_d_dot[3], eta_d_ddot[3] (outputs): the new state [m, rad], [m/s, rad/s], [m/s^2, rad/s^2]
 *
 * Returns SUPPLY_OK; SUPPLY_ERR_NULL (any pointer NULL); SUPPLY_ERR_NONFINITE (a NaN or infinite
 * element of setpoint, of *state, or dt); SUPPLY_ERR_DOMAIN (dt <= 0 or dt > SUPPLY_REFERENCE_DT_MAX);
 * SUPPLY_ERR_RANGE (a new state element overflows). On failure the three outputs are zeroed (those not
 * NULL) and *state is unchanged. The outputs may alias the fields of *state or setpoint.
 */
int supply_reference_step(supply_reference_t *state, const double setpoint[3], double dt, double eta_d[3],
    double eta_d_dot[3], double eta_d_ddot[3]);

/*
 * Control allocation: thrusts u that produce a generalized force tau = B u (Fossen 2021, Handbook of Marine Craft
 * Hydrodynamics and Motion Control, 2nd ed., ch. 11), for the 6 fixed thrusters of vessels/supply.yaml
 * (section actuators). tau [N, N m] is in {b} (FRD: x forward, y starboard, z down; moments about the origin of
 * {b}) in the order X, Y, N; u [N] is the thrust of each thruster along its direction, in the order of
 * SUPPLY_THRUSTER_NAMES, bounded by SUPPLY_THRUST_MIN <= u <= SUPPLY_THRUST_MAX.
 *
 * The allocation is lexicographic and exact (docs/allocation.md):
 *   stage 1: the force closest to tau in the Q-norm, b* = argmin (b - tau)^T Q (b - tau) over b in (1 - margin) Z,
 *            Z = {B u : u_min <= u <= u_max} the attainable set (20 facets, in the coordinates of range(B), rank 3);
 *   stage 2: the least effort producing it, u = argmin u^T W u subject to B u = b* and the bounds.
 * Both are strictly convex quadratic programs, solved by the dual active-set method of Goldfarb and Idnani
 * (1983, Math. Programming 27:1-33) with at most SUPPLY_ALLOCATION_MAX_ITERATIONS steps each.
 * The margin (SUPPLY_ALLOCATION_MARGIN) keeps b* inside Z after rounding, so that stage 2 is feasible.
 */
/* Number of thrusters r (columns of B, entries of u). */
#define SUPPLY_THRUSTERS 6
/* Thruster names, in the order of u: static const char *const names[SUPPLY_THRUSTERS] = SUPPLY_THRUSTER_NAMES; */
#define SUPPLY_THRUSTER_NAMES { "bow_tunnel_1", "bow_tunnel_2", "stern_tunnel_3", "stern_tunnel_4", "main_starboard", "main_port" }
/* Thrust configuration matrix B, 3 x 6 row-major [N per N of thrust; m for the moment rows N]: tau = B u. */
#define SUPPLY_THRUST_CONFIGURATION { 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 30.0, 22.0, -22.0, -30.0, -8.0, 8.0 }
/* Thrust limits [N], per thruster: SUPPLY_THRUST_MIN <= u <= SUPPLY_THRUST_MAX (min <= 0 <= max). */
#define SUPPLY_THRUST_MIN { -200000.0, -200000.0, -200000.0, -200000.0, -798720.0, -798720.0 }
#define SUPPLY_THRUST_MAX { 200000.0, 200000.0, 200000.0, 200000.0, 798720.0, 798720.0 }
/* Weights: Q (3 x 3, row-major, diagonal) of the force error in stage 1, W (6 x 6, row-major, diagonal) of the effort in stage 2. */
#define SUPPLY_ALLOCATION_Q { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 }
#define SUPPLY_ALLOCATION_W { 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0 }
/* Stage 1 works on (1 - margin) Z: a force that needs more than this fraction of the attainable set is saturated. */
#define SUPPLY_ALLOCATION_MARGIN 9.313225746154785e-10
/* Steps (each adds or drops a constraint) allowed to each stage; reaching the bound fails with SUPPLY_ERR_ITERATIONS. */
#define SUPPLY_ALLOCATION_MAX_ITERATIONS 92

/*
 * supply_allocate: the thrusts of the allocation above for the force tau.
 *
 *   tau[3]: the commanded generalized force in {b} [N, N m] (e.g. from supply_tau_body)
 *   u[6] (output): thrusts [N], within the limits
 *   tau_achieved[3] (output): B u [N, N m], the force the thrusts produce
 *
 * Returns SUPPLY_OK (tau is met: tau_achieved = tau to rounding); SUPPLY_SATURATED (positive, not an error: the
 * limits keep tau from being met; u is the constrained
 * optimum above, within the limits, and tau_achieved = B u); SUPPLY_ERR_NULL; SUPPLY_ERR_NONFINITE (a NaN or
 * infinite element of tau); SUPPLY_ERR_RANGE (an intermediate value overflows, for huge finite tau);
 * SUPPLY_ERR_SINGULAR (the equality constraints of stage 2 are dependent within the precision: cannot occur
 * for the rank-3 B of this craft unless its rounding makes them so); SUPPLY_ERR_ITERATIONS (a stage reached
 * SUPPLY_ALLOCATION_MAX_ITERATIONS steps). On failure both outputs are zeroed (those not NULL).
 * tau_achieved may alias tau. Stack: fixed-size local arrays only; time: at most the iteration bound times
 * O(20 x 3) operations per stage.
 */
int supply_allocate(const double tau[3], double u[6], double tau_achieved[3]);

#ifdef __cplusplus
}
#endif

#endif /* SUPPLY_H */
