# BlueROV2 Heavy (8 thrusters), 6 DOF, Fossen's model in the NED/FRD body frame.
# Primary reference: von Benzon, M.; Sorensen, F.F.; Uth, E.; Jouffroy, J.; Liniger, J.; Pedersen, S. (2022)
#   "An Open-Source Benchmark Simulator: Control of a BlueROV2 Underwater Robot", J. Mar. Sci. Eng. 10(12):1898,
#   https://doi.org/10.3390/jmse10121898, Appendix Table A1 (BlueROV2 Heavy parameters).
# The values are those of the following public transcriptions of Table A1, which agree with each other; they have
# not been compared with the printed table itself:
#   [V1] ViktorNfa/bluerov2_dynamics, fossen/BlueROV2.py (and fossen/BlueROV2_wrench.py, same numbers), which cites
#        "the paper's Table A1 (heavy config)". Its code notes that the "paper forgets to add a minus sign" for the
#        added-mass and damping terms; it stores the SNAME derivatives as negative numbers and uses
#        M_A = -diag(X_udot..), D = -diag(X_u..) - diag(X_u|u|..)*|nu|. Values: m 13.5, V 0.0134, rho 1000, g 9.82,
#        zb -0.01, Ix/Iy/Iz 0.26/0.23/0.37, added mass -6.36/-7.12/-18.68/-0.189/-0.135/-0.222, linear
#        -13.7/-0/-33/-0/-0.8/-0, quadratic -141/-217/-190/-1.19/-0.47/-1.5, identical to the values below.
#   [A1] AndreasKing-Goks/0_THESIS, RESULTS/Util/BlueROV2_param.m (cites the paper; gives more digits for the added
#        mass and K_p|p|): identical to [V1] except K_pdot 0.1858 and K_p|p| 1.192 (see source.notes).
#   [M1] a public MATLAB "AUV Parameters" script: negative SNAME values, more digits for the added mass, identical
#        to [A1].
#   [M2] a public MATLAB "BlueROV2 Heavy Configuration Specifications" script: g = 9.82, rho = 1000, positive
#        magnitudes.
#   [W1] a public Python class BlueRov2: the same magnitudes, used with the wrong sign (see source.notes).
dof: 6
description: "BlueROV2 Heavy (8 thrusters), von Benzon et al. 2022 benchmark model, Fossen 6-DOF, NED/FRD body frame"
source:
  reference: >
    von Benzon M., Sorensen F.F., Uth E., Jouffroy J., Liniger J., Pedersen S. (2022), An Open-Source Benchmark
    Simulator: Control of a BlueROV2 Underwater Robot, J. Mar. Sci. Eng. 10(12):1898, doi:10.3390/jmse10121898,
    Appendix Table A1. Values as transcribed in ViktorNfa/bluerov2_dynamics, fossen/BlueROV2.py, and in
    AndreasKing-Goks/0_THESIS, RESULTS/Util/BlueROV2_param.m, which agree with each other; they have not been
    compared with the printed table itself.
  notes: |
    FRAME: Fossen body frame (x fwd, y stbd, z down), origin CO = CG (r_g = 0 in all transcriptions).
    SIGNS. Table A1 lists the hydrodynamic coefficients as positive magnitudes ([V1] comments "paper forgets
    to add a minus sign"; [M2] and [A1] also list positive values). The SNAME derivatives are their negatives:
    X_udot = -6.36, ..., X_u = -13.7, ..., X_u|u| = -141, ... ([V1] and [M1] store them like this).
    The positive convention of this format is M_A = -diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) = diag(table
    magnitudes), D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r) = diag(table magnitudes), D_q = -diag(X_u|u|, ...) = diag(table
    magnitudes), and D(nu) = D_L + D_q*diag(|nu|). This matches [V1] _damping(): D_ii = -X_u - X_u|u|*|u|.
    WRONG-SIGN TRANSCRIPTIONS (not used): [W1] stores the positive magnitudes as the SNAME derivatives
    (Xu = 13.7, Mq = 0.8, Xabs_u = 141, ...) and then forms D = -diag(Xu..) - diag(Xabs_u*|u|..). This gives
    NEGATIVE damping (an anti-damped model, e.g. effective M_q term +0.8 instead of -0.8). It also sets
    MA = -diag(6.36, ...) and M = MRB + MA, which LOWERS the inertia (M_11 = 7.14 kg instead of 19.86 kg).
    It has a typo M_q|q| = 0.4 (all other transcriptions have 0.47). A further public variant changes
    K_p to -0.9 (and in one copy Y_v to -6.0), sets B = W and r_b = [0,0,-0.02]. Those are user tuning, not Table A1.
    VALIDATION: without a flag the toolchain rejects this file ("symmetric part of D(nu) is not positive definite at
    nu = 0 (smallest eigenvalue 0)"), because D(0) = D_L is singular in sway, roll and yaw. No linear damping is
    added; damping.semidefinite_at_rest: true (the format's rule for a source with no linear damping in some DOF) is set.
    LINEAR DAMPING HAS ZERO ENTRIES: Y_v = 0, K_p = 0, N_r = 0 in every transcription ([V1], [A1], [M1], [M2]).
    Sway, roll and yaw are damped only quadratically, so D_L is positive SEMI-definite (three zero eigenvalues), not
    positive definite. None of the table linear coefficients has the "wrong" sign once the table magnitudes are read as
    -(SNAME derivative). M_q = -0.8 (SNAME) -> D_L[4][4] = +0.8. If the table's +0.8 is used directly as the
    SNAME M_q, the pitch linear damping becomes -0.8 (anti-damped). That is the [W1] error.
    DISAGREEMENTS. Added mass: [V1]/[M2]/[W1] (and two public Unity C# copies, "Added from OSBS") give 6.36, 7.12, 18.68,
    0.189, 0.135, 0.222. [A1]/[M1] give 6.3567, 7.1206, 18.6863 (M1: 18.69), 0.1858, 0.1348, 0.2215. All agree after
    rounding EXCEPT K_pdot: 0.1858 rounds to 0.186, not 0.189. The added mass K_pdot = 0.189 follows the majority of the
    independent transcriptions; [A1] and [M1] give 0.1858, a difference of 0.003 kg m^2 (about 0.7 % of M_44).
    K_p|p|: 1.19 ([V1],[M2]) vs 1.192 ([A1],[M1]); 1.19 is used (the same value after rounding).
    DENSITY/GRAVITY. rho = 1000 kg/m^3 (fresh water) and g = 9.82 m/s^2 as in [V1] (rho=1000.0, g=9.82) and [M2].
    [A1] uses g = 9.81 and rho = 999.7. W = m*g = 13.5*9.82 = 132.57 N. B = rho*g*V = 1000*9.82*0.0134 = 131.588 N.
    W - B = +0.98 N, so the vehicle is slightly heavy. The real values are kept (W != B).
    With g = 9.81: W = 132.435 N, B = 131.454 N.
    r_b = [0, 0, -0.01] m: CB 1 cm above CG ([V1] zb=-0.01, [A1] rb=[0;0;-0.01], [M1] zB=-0.01, [M2] b_center).
    Inertia: diagonal Ix=0.26, Iy=0.23, Iz=0.37 kg m^2 about CG (= CO), with no products of inertia (all sources).
    The controller gains and the simulation scenario are defaults of this library, not published values:
    Kd = 1.0 1/s * diag(M_RB + M_A), rounded.
inertia:
  rigid_body:
    mass: 13.5               # kg, Table A1 via [V1] self.m=13.5, [A1] Param.m=13.5, [M1], [M2]
    # kg m^2, about CG (= CO); Ix, Iy, Iz from Table A1 via [V1], [A1] MOI=[0.26 0.23 0.37], [M1], [M2]
    inertia: [[0.26, 0.0, 0.0],
              [0.0, 0.23, 0.0],
              [0.0, 0.0, 0.37]]
    r_g: [0.0, 0.0, 0.0]     # m, [V1] xg=yg=zg=0, [A1] CG.rg=[0;0;0]
  # M_A = -diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot), table magnitudes 6.36, 7.12, 18.68, 0.189, 0.135, 0.222
  # ([V1], [M2]; [A1]/[M1]: 6.3567, 7.1206, 18.6863, 0.1858 (see source.notes), 0.1348, 0.2215). Units kg (1-3), kg m^2 (4-6)
  added_mass: [6.36, 7.12, 18.68, 0.189, 0.135, 0.222]
damping:
  # D_L = -diag(X_u, Y_v, Z_w, K_p, M_q, N_r) = [13.7, 0, 33.0, 0, 0.8, 0] (all of [V1],[A1],[M1],[M2]).
  # ZERO entries in sway, roll and yaw: D_L is only positive semi-definite.
  linear: [13.7, 0.0, 33.0, 0.0, 0.8, 0.0]          # N s/m (1-3), N m s/rad (4-6)
  # D_q = -diag(X_u|u|, Y_v|v|, Z_w|w|, K_p|p|, M_q|q|, N_r|r|) = [141, 217, 190, 1.19, 0.47, 1.5] ([V1],[M2]; [A1]/[M1] K_p|p|=1.192)
  quadratic: [141.0, 217.0, 190.0, 1.19, 0.47, 1.5]  # N s^2/m^2 (1-3), N m s^2/rad^2 (4-6)
  # Table A1 has no linear damping in sway, roll and yaw (Y_v = K_p = N_r = 0): D(0) is only positive semi-definite.
  semidefinite_at_rest: true
restoring:
  W: 132.57     # N, m*g = 13.5*9.82 (g = 9.82 as in [V1]/[M2])
  B: 131.588    # N, rho*g*V = 1000*9.82*0.0134 (V = 0.0134 m^3 Table A1 via [V1], [A1] V_disp, [M1] vfd, [M2]; rho = 1000 [V1]/[M2])
  r_g: [0.0, 0.0, 0.0]     # m
  r_b: [0.0, 0.0, -0.01]   # m, CB 0.01 m above CO ([V1] zb=-0.01; [A1], [M1], [M2] agree)
controller:          # defaults of this library, not published values
  Lambda: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]   # 1/s
  Pi: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]       # metric, diagonal
  # ~1.0 s^-1 * diag(M_RB + M_A) = [19.86, 20.62, 32.18, 0.449, 0.365, 0.592], rounded
  Kd: [20.0, 21.0, 32.0, 0.45, 0.37, 0.6]  # N s/m (1-3), N m s/rad (4-6)
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.5 Kd, beta_eta = 0.5 1/s
  Ki: [10.0, 10.5, 16.0, 0.225, 0.185, 0.3]   # N/m (1-3), N m/rad (4-6)
simulation:          # scenario of this library: slow inspection circle, radius 2 m at 0.21 m/s, 5 m depth, heading along the path
  trajectory: circle
  size: 2.0          # m, radius
  period: 60.0       # s, one lap (U = 2*pi*2/60 = 0.21 m/s)
  depth: 5.0         # m
  initial_error: [0.5, -0.5, 0.3, 0.1, -0.1, 0.5]   # m, m, m, rad, rad, rad; starting at rest

# ACTUATORS: 8 Blue Robotics T200 thrusters, BlueROV2 Heavy ("vectored 6DOF" frame), body frame FRD, origin CO = CG.
# POSITIONS. von Benzon et al. (2022), J. Mar. Sci. Eng. 10(12):1898, thruster geometry r_i = J(alpha_i) r_0 with
#   r_0 = [0.156, 0.111, 0.085] m for the horizontal thrusters 1-4 and r_0 = [0.120, 0.218, 0.0] m for the vertical
#   thrusters 5-8, as transcribed in ViktorNfa/bluerov2_dynamics, fossen/BlueROV2.py (_define_thruster_placements).
#   The paper's rotation angles (0, 5.05, 1.91, pi; 0, 4.15, 1.01, pi rad) are rounded to 0.01 rad: they place the
#   thrusters within 0.8 mm of the mirror-symmetric points [+-0.156, +-0.111, 0.085] and [+-0.120, +-0.218, 0.0],
#   which are used here. Public transcriptions of C.-J. Wu (2018), MEng thesis, Flinders University, Table 4.2,
#   give these symmetric values directly (not compared with the thesis itself).
# NUMBERING AND DIRECTIONS. Motor i of ArduSub's SUB_FRAME_VECTORED_6DOF frame (ArduPilot/ardupilot,
#   libraries/AP_Motors/AP_Motors6DOF.cpp, setup_motors): 1 front-right, 2 front-left, 3 rear-right, 4 rear-left
#   (horizontal), 5 front-right, 6 front-left, 7 rear-right, 8 rear-left (vertical); the same order as von Benzon's
#   T1..T8. Each direction is the force of a POSITIVE ArduSub motor command, derived from ArduSub's factors
#   (roll, pitch, yaw, throttle, forward, lateral): e.g. motor 1 = (0, 0, +1, 0, -1, +1) requires a force along
#   (-x, +y), motor 5 = (+1, -1, 0, -1, 0, 0) a force along +z (down). According to Blue Robotics (forum threads
#   "BlueROV2 Vectored Configuration Throttle Factor" and "BlueROV2 Heavy 6-DOF model", discuss.bluerobotics.com),
#   ArduSub's factors follow the direction the front of each thruster points, so a positive command is the T200's
#   FORWARD (stronger) thrust. All 48 nonzero ArduSub factors agree in sign with the B matrix of these directions.
#   von Benzon's directions (as transcribed) are the exact negatives of these (the paper models symmetric thrust).
# LIMITS. Blue Robotics, "T200 Public Performance Data 10-20V, September 2019", sheet "16 V": 5.245035 kgf at
#   1900 us (forward) and -4.069476 kgf at 1100 us (reverse), times g0 = 9.80665 N/kgf: +51.44 N and -39.91 N
#   (spreadsheet copy in ViktorNfa/bluerov2_dynamics, rosbags/T200/). At 12 V the same data give +36.42 / -28.60 N,
#   at 14 V +44.39 / -34.49 N, at 18 V +59.00 / -45.02 N. No time constant: the paper's thruster dynamics are a
#   third-order lag, not a single time constant.
actuators:
  # Motor 1, front-right horizontal: position [+0.156, +0.111, +0.085]; direction (-cos 45 deg, +sin 45 deg, 0)
  - name: t1
    position: [0.156, 0.111, 0.085]
    direction: [-0.7071067811865476, 0.7071067811865476, 0.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 2, front-left horizontal: position [+0.156, -0.111, +0.085]; direction (-cos 45 deg, -sin 45 deg, 0)
  - name: t2
    position: [0.156, -0.111, 0.085]
    direction: [-0.7071067811865476, -0.7071067811865476, 0.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 3, rear-right horizontal: position [-0.156, +0.111, +0.085]; direction (+cos 45 deg, +sin 45 deg, 0)
  - name: t3
    position: [-0.156, 0.111, 0.085]
    direction: [0.7071067811865476, 0.7071067811865476, 0.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 4, rear-left horizontal: position [-0.156, -0.111, +0.085]; direction (+cos 45 deg, -sin 45 deg, 0)
  - name: t4
    position: [-0.156, -0.111, 0.085]
    direction: [0.7071067811865476, -0.7071067811865476, 0.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 5, front-right vertical: position [+0.120, +0.218, 0.0]; positive command pushes down (+z)
  - name: t5
    position: [0.120, 0.218, 0.0]
    direction: [0.0, 0.0, 1.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 6, front-left vertical: position [+0.120, -0.218, 0.0]; positive command pushes down (+z)
  - name: t6
    position: [0.120, -0.218, 0.0]
    direction: [0.0, 0.0, 1.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 7, rear-right vertical: position [-0.120, +0.218, 0.0]; positive command pushes down (+z)
  - name: t7
    position: [-0.120, 0.218, 0.0]
    direction: [0.0, 0.0, 1.0]
    thrust: {min: -39.91, max: 51.44}
  # Motor 8, rear-left vertical: position [-0.120, -0.218, 0.0]; positive command pushes down (+z)
  - name: t8
    position: [-0.120, -0.218, 0.0]
    direction: [0.0, 0.0, 1.0]
    thrust: {min: -39.91, max: 51.44}
