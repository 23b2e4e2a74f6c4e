# RexROV work-class ROV, 6 DOF, with full 6x6 added mass and restoring forces.
# Every number below is taken from uuvsimulator/uuv_simulator, master branch of 2020-06-15 (the two parameter
# files unchanged since 2018-12-09):
#   [X1] uuv_descriptions/urdf/rexrov_base.xacro     (mass, inertia tensor, inertial origin)
#   [X2] uuv_descriptions/urdf/rexrov.gazebo.xacro   (volume, center_of_buoyancy, added_mass,
#                                                     linear_damping, quadratic_damping)
#   [P1] uuv_gazebo_plugins/uuv_gazebo_plugins/src/HydrodynamicModel.cc (HMFossen: how the signs and frames are used)
#   [P2] uuv_gazebo_plugins/uuv_gazebo_plugins/src/BuoyantObject.cc     (default density 1028, g = 9.81)
#   [R1] uuv_descriptions/robots/rexrov_default.xacro (<fluid_density>1028.0</fluid_density>)
# According to [X1] and [X2], the values come from Berg, V. (2012), MSc thesis, NTNU, "Development and Commissioning of a DP
# system for ROV SF 30k" (mass p.28, added mass p.28, quadratic damping p.30, linear damping and volume p.31).
# The numbers are those of the uuv_simulator transcription; they have not been compared with the thesis itself.
dof: 6
description: "RexROV work-class ROV (SF 30k based) from uuv_simulator, Fossen 6-DOF model, NED/FRD body frame"
source:
  reference: >
    uuvsimulator/uuv_simulator (master branch of 2020-06-15),
    files uuv_descriptions/urdf/rexrov_base.xacro and uuv_descriptions/urdf/rexrov.gazebo.xacro
    (sign and frame conventions from uuv_gazebo_plugins/uuv_gazebo_plugins/src/HydrodynamicModel.cc, class HMFossen,
    and BuoyantObject.cc). Those files cite: Berg, V. (2012) Development and Commissioning of a DP system
    for ROV SF 30k, MSc thesis, NTNU; and Dukan, F. (2014) ROV Motion Control Systems, PhD thesis, NTNU.
  notes: |
    FRAMES. The URDF/Gazebo link frame is ROS base_link: x forward, y left (port), z up (FLU).
    In HMFossen::ApplyHydrodynamicForces [P1] the body velocity is passed through ToNED(), which flips the signs of
    y and z for both the linear and the angular part, giving nu_FRD = T*nu_FLU with T = diag(1,-1,-1,1,-1,-1).
    Damping, added-mass and added-Coriolis forces are computed from nu_FRD, and the result is mapped back with
    FromNED(). So the added_mass, linear_damping and quadratic_damping numbers in [X2] are ALREADY in Fossen's
    x-forward / y-starboard / z-down body frame, and they are used here unchanged.
    The inertia tensor and the center of buoyancy are Gazebo link-frame (FLU) quantities. They are converted with
    T3 = diag(1,-1,-1): I_FRD = T3 * I_FLU * T3 and r_FRD = T3 * r_FLU.
    ADDED MASS. In [P1], added = -Ma * nu_dot, and Ca is built from Ma*nu (Fossen 2011 eq. 6.43). So the 6x6 matrix in [X2]
    is M_A in the positive convention (M_A = -[X_udot X_vdot ...; ...]), used as is. It is slightly
    non-symmetric as published: M_A[2][5] = 10.774 but M_A[5][2] = 10.775. CONVERSION: both entries are set to the
    mean 10.7745, because M must be symmetric (a change of 5e-4 kg m, far below the precision of the data).
    DAMPING. In [P1] ComputeDampingMatrix: D = -DLin - sum_i DNonLin(i,i)*|nu_i| (diagonal only), and the
    force is tau_damp = -D*nu. In [X2] linear_damping = [-74.82 ...] and quadratic_damping = [-748.22 ...] are negative
    SNAME derivatives (X_u, X_u|u|, ...). The positive convention of this format is D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r)
    = -linear_damping and D_q = -quadratic_damping, so D(nu)_ii = D_L_ii + D_q_ii*|nu_i|. This is identical to uuv_simulator.
    linear_damping_forward_speed is not set for RexROV, so it defaults to 0.
    RIGID BODY. mass 1862.87 kg [X1]. The <inertial><origin> in [X1] is xyz="0 0 0", so CG = CO = base_link origin, r_g = 0,
    and the inertia is about CG (= CO). URDF ixx..izz are the entries of the inertia TENSOR (the off-diagonal entries
    are the matrix entries themselves, not products of inertia with a minus sign in front). In FLU:
    [[525.39, 1.44, 33.41], [1.44, 794.20, 2.6], [33.41, 2.6, 691.23]]. Converted to FRD with T3 this gives
    ixy -> -1.44, ixz -> -33.41, iyz -> +2.6 (below). CAVEAT: if the uuv_simulator authors pasted Berg's (probably
    NED) values straight into the URDF, then Berg's own tensor would be the FLU matrix above, read as FRD. The eigenvalues
    of the 3x3 block are the same either way; only the sign of the small ixy/ixz coupling differs. This file follows what the
    Gazebo model simulates.
    RESTORING. [X2]: volume = 1.83826 m^3 (Berg p.31), center_of_buoyancy = "0.0 0.0 0.3" in the FLU link frame,
    which is 0.3 m ABOVE the CG, so r_b(FRD) = [0, 0, -0.3]. Comment in [X2]: Berg eq. (3.1) gives CB [0.0822, -0.00773, 0.3872],
    "which seem to assume NWU"; uuv_simulator replaced it with [0,0,0.3]. The uuv_simulator value is used.
    neutrally_buoyant = 0, so buoyancy is NOT forced equal to weight.
    Density rho = 1028 kg/m^3 ([R1] <fluid_density>1028.0</fluid_density>; also the default in [P2]).
    g = 9.81 m/s^2 is the BuoyantObject default [P2]. NOTE: at runtime UnderwaterObjectPlugin overwrites g with
    |world gravity|. The uuv_gazebo_worlds .world files do not set <gravity>, so the SDF default 9.8 applies there.
    W = m*g = 1862.87*9.81 = 18274.75 N; B = rho*g*V = 1028*9.81*1.83826 = 18538.26 N (B - W = +263.5 N, net upward).
    With g = 9.8: W = 18256.13 N, B = 18519.37 N. These are the real values: W != B, the vehicle is positively buoyant.
    NOT USED: uuv_control/uuv_trajectory_control/config/models/rexrov/params.yaml (same version) holds a rounded,
    diagonal "controller model" (Ma diag [700,1200,3500,500,800,200], linear [-70,-70,-700,-200,-300,-100],
    quad [-700,-900,-1800,-600,-700,-500], cob [0,0,0.3], volume 1.83826, density 1028). It is not the simulated plant.
    The controller gains and the simulation scenario are defaults of this library, not published values:
    Kd = 1.0 1/s * diag(M_RB + M_A), rounded.
inertia:
  rigid_body:
    mass: 1862.87            # kg  [X1] <xacro:property name="mass" value="1862.87"/> (Berg 2012 p.28)
    # kg m^2, inertia tensor about CG (= CO, since the inertial origin is 0 0 0 [X1]), in the FRD body frame.
    # [X1] gives ixx=525.39 ixy=1.44 ixz=33.41 iyy=794.20 iyz=2.6 izz=691.23 in FLU, converted to FRD by diag(1,-1,-1)
    inertia: [[525.39, -1.44, -33.41],
              [-1.44, 794.20, 2.6],
              [-33.41, 2.6, 691.23]]
    r_g: [0.0, 0.0, 0.0]     # m, [X1] <inertial><origin xyz="0 0 0"/>: CG at the body origin CO
  # M_A, positive convention, FRD frame (HMFossen applies it to ToNED(nu)). Verbatim from [X2] <added_mass>
  # (Berg 2012 p.28), except [2][5] = [5][2] = 10.7745, the mean of the published 10.774 and 10.775 (see notes).
  # Rows/cols [u v w p q r]; units kg, kg m, kg m^2.
  added_mass: [[  779.79,  -6.8773, -103.32,   8.5426, -165.54,  -7.8033],
               [ -6.8773,   1222.0,   51.29,   409.44, -5.8488,   62.726],
               [ -103.32,    51.29,  3659.9,   6.1112, -386.42,  10.7745],
               [  8.5426,   409.44,  6.1112,    534.9, -10.027,   21.019],
               [ -165.54,  -5.8488, -386.42,  -10.027,  842.69,  -1.1162],
               [ -7.8033,   62.726, 10.7745,   21.019, -1.1162,   224.32]]
damping:
  # D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r); [X2] <linear_damping> -74.82 -69.48 -728.4 -268.8 -309.77 -105 (Berg 2012 p.31)
  linear: [74.82, 69.48, 728.4, 268.8, 309.77, 105.0]        # N s/m (1-3), N m s/rad (4-6)
  # D_q = -diag(X_u|u|, ...); [X2] <quadratic_damping> -748.22 -992.53 -1821.01 -672 -774.44 -523.27 (Berg 2012 p.30)
  quadratic: [748.22, 992.53, 1821.01, 672.0, 774.44, 523.27]  # N s^2/m^2 (1-3), N m s^2/rad^2 (4-6)
restoring:
  W: 18274.75    # N, m*g = 1862.87 * 9.81 (g = 9.81: BuoyantObject.cc default)
  B: 18538.26    # N, rho*g*V = 1028 * 9.81 * 1.83826 (rho: rexrov_default.xacro; V: [X2] volume, Berg p.31)
  r_g: [0.0, 0.0, 0.0]     # m, [X1] inertial origin
  r_b: [0.0, 0.0, -0.3]    # m, [X2] center_of_buoyancy "0.0 0.0 0.3" (FLU, up) -> FRD z = -0.3 (0.3 m above CO)
controller:          # defaults of this library, not published values
  Lambda: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]   # 1/s
  Pi: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]       # metric, diagonal
  # ~1.0 s^-1 * diag(M_RB + M_A) = [2642.66, 3084.87, 5522.77, 1060.29, 1636.89, 915.55], rounded
  Kd: [2640.0, 3080.0, 5520.0, 1060.0, 1640.0, 920.0]   # N s/m (1-3), N m s/rad (4-6)
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.5 Kd, beta_eta = 0.5 1/s
  Ki: [1320.0, 1540.0, 2760.0, 530.0, 820.0, 460.0]   # N/m (1-3), N m/rad (4-6)
simulation:          # the tracking scenario of `make simulate`: a turning circle at 20 m depth
  trajectory: circle
  size: 10.0         # m, radius
  period: 60.0       # s, one turn of the heading
  depth: 20.0        # m
  initial_error: [2.0, -2.0, 1.0, 0.2, -0.1, 1.0]   # m, m, m, rad, rad, rad; starting at rest

# ACTUATORS: 8 thrusters of the uuv_simulator RexROV, uuvsimulator/uuv_simulator (master of 2020-06-15),
# uuv_descriptions/urdf/rexrov_actuators.xacro (thruster_id 0..7; last changed 2018-12-09).
# FRAME CONVERSION. The xacro gives each thruster joint an origin xyz and rpy in base_link, which is FLU (x forward,
#   y left, z up). The thrust acts along the joint axis "1 0 0" of the thruster link (ThrusterPlugin.cc:
#   thrusterAxis, AddRelativeForce), so the FLU direction is R(rpy) [1,0,0] = [cos(yaw) cos(pitch),
#   sin(yaw) cos(pitch), -sin(pitch)] (roll = 0 for all). FLU -> FRD: position (x, y, z) -> (x, -y, -z) and
#   direction (dx, dy, dz) -> (dx, -dy, -dz).
# CROSS-CHECK. uuv_control/uuv_thruster_manager/config/rexrov/TAM.yaml (FLU) equals the B matrix of the FLU
#   numbers within 2.5e-7 in every column, and diag(1,-1,-1,1,-1,-1) TAM equals the FRD B of the numbers below.
# LIMITS. uuv_control/uuv_thruster_manager/config/rexrov/thruster_manager.yaml: max_thrust 2000.0 N, applied by the
#   thruster manager as a symmetric clamp |thrust_i| <= 2000 N (thruster_manager.py). The Gazebo thruster plugin
#   sets no thrustMin/thrustMax for RexROV (unbounded defaults), so this is the allocator's limit, not a plant limit.
#   Conversion: thrust = rotor_constant * w |w| with rotor_constant 0.00031 (xacro; thruster manager gain 0.00031),
#   so 2000 N corresponds to |w| = sqrt(2000/0.00031) = 2540 rad/s.
# TIME CONSTANT. dyn_time_constant 0.05 s in the xacro: first-order dynamics of the rotor velocity w (the thrust
#   k w|w| follows it, so it is the rotor's, not exactly the thrust's, time constant).
actuators:
  # thruster_id 0: FLU xyz (-0.890895, 0.334385, 0.528822), rpy (0, -74.53, -53.21) deg; FLU dir (0.159743, -0.213610, 0.963770)
  - name: t0
    position: [-0.890895, -0.334385, -0.528822]
    direction: [0.15974255144012903, 0.21360999192332106, -0.9637702467963599]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 1: FLU xyz (-0.890895, -0.334385, 0.528822), rpy (0, -74.53, 53.21) deg; FLU dir (0.159743, 0.213610, 0.963770)
  - name: t1
    position: [-0.890895, 0.334385, -0.528822]
    direction: [0.15974255144012903, -0.21360999192332106, -0.9637702467963599]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 2: FLU xyz (0.890895, 0.334385, 0.528822), rpy (0, -105.47, 53.21) deg; FLU dir (-0.159743, -0.213610, 0.963770)
  - name: t2
    position: [0.890895, -0.334385, -0.528822]
    direction: [-0.15974255144012908, 0.21360999192332117, -0.9637702467963598]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 3: FLU xyz (0.890895, -0.334385, 0.528822), rpy (0, -105.47, -53.21) deg; FLU dir (-0.159743, 0.213610, 0.963770)
  - name: t3
    position: [0.890895, 0.334385, -0.528822]
    direction: [-0.15974255144012908, -0.21360999192332117, -0.9637702467963598]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 4: FLU xyz (-0.412125, 0.505415, 0.129), yaw 45 deg; FLU dir (cos 45 deg, sin 45 deg, 0)
  - name: t4
    position: [-0.412125, -0.505415, -0.129]
    direction: [0.7071067811865476, -0.7071067811865476, 0.0]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 5: FLU xyz (-0.412125, -0.505415, 0.129), yaw -45 deg; FLU dir (cos 45 deg, -sin 45 deg, 0)
  - name: t5
    position: [-0.412125, 0.505415, -0.129]
    direction: [0.7071067811865476, 0.7071067811865476, 0.0]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 6: FLU xyz (0.412125, 0.505415, 0.129), yaw 135 deg; FLU dir (-cos 45 deg, sin 45 deg, 0)
  - name: t6
    position: [0.412125, -0.505415, -0.129]
    direction: [-0.7071067811865476, -0.7071067811865476, 0.0]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
  # thruster_id 7: FLU xyz (0.412125, -0.505415, 0.129), yaw -135 deg; FLU dir (-cos 45 deg, -sin 45 deg, 0)
  - name: t7
    position: [0.412125, 0.505415, -0.129]
    direction: [-0.7071067811865476, 0.7071067811865476, 0.0]
    thrust: {min: -2000.0, max: 2000.0}
    time_constant: 0.05
