# CyberShip II (CS2), 1:70 model of a supply ship, NTNU Marine Cybernetics Laboratory. 3 DOF (surge, sway, yaw).
# Parameter table of R. Skjetne, T. I. Fossen, P. V. Kokotovic (2004), "Adaptive maneuvering, with experiments, for a
# model ship in a marine control laboratory", Automatica 40(3):373-383, which is the same identified set as
# R. Skjetne, O. N. Smogeli, T. I. Fossen (2004), "A nonlinear ship manoeuvering model: identification and adaptive
# control with experiments for a model ship", Modeling, Identification and Control 25(1):3-27 (Tables 1, 2 and 4).
# The values are those of the following public transcriptions, which agree with each other; they have not been
# compared with the printed tables themselves:
#   [T1] MarWaltz/TUD_RL, tud_rl/envs/FossenCS2.py
#        ("CS2 parameters (from Skjetne et al. (2004) in CAMS)"): all 23 numbers below, and its _D_of_nu() gives
#        d11 = -X_u - X_|u|u |u| - X_uuu u^2, d22 = -Y_v - Y_|v|v |v| - Y_|r|v |r|, d23 = -Y_r - Y_|v|r |v| - Y_|r|r |r|,
#        d32 = -N_v - N_|v|v |v| - N_|r|v |r|, d33 = -N_r - N_|v|r |v| - N_|r|r |r|.
#   [T2] a public MATLAB transcription headed "Mass-related parameters (Table 1) / Surge and sway damping (Table 2) /
#        Yaw-related damping (Table 4)": identical numbers, and Yrdot = Nvdot = -0.0.
#   [T3] a public Python transcription, and a second file of MarWaltz/TUD_RL citing "Skjetne et al. (2004) in
#        Modeling, Identification and Control": identical numbers.
#   Copies not used because they modify the table: a public MATLAB file with Nv = 0.1052, Yr = 0.1079,
#   Nvv = 5.0437 and X_uuu*u^3; the AirSim "Cybership2Params" C++ file with X_u = -2.0, Y_v = -7.0,
#   Y_r = -0.1, N_r = -0.5.
dof: 3
description: "CyberShip II model ship (m = 23.8 kg, L = 1.255 m), Skjetne, Fossen & Kokotovic 2004, nonlinear damping"
source:
  reference: >-
    R. Skjetne, T. I. Fossen, P. V. Kokotovic (2004), Adaptive maneuvering, with experiments, for a model ship in a marine
    control laboratory, Automatica 40(3):373-383, parameter table; same values as R. Skjetne, O. N. Smogeli, T. I. Fossen
    (2004), Modeling, Identification and Control 25(1):3-27, Tables 1, 2, 4. Values as transcribed in
    MarWaltz/TUD_RL, tud_rl/envs/FossenCS2.py, cross-checked with two other independent transcriptions; they have
    not been compared with the printed tables themselves.
  notes: >-
    SIGNS. The table gives SNAME derivatives (negative for damping and added mass): X_udot = -2.0, Y_vdot = -10.0,
    Y_rdot = 0.0, N_vdot = 0.0, N_rdot = -1.0; X_u = -0.72253, X_|u|u = -1.32742, X_uuu = -5.86643; Y_v = -0.88965,
    Y_|v|v = -36.47287, Y_|r|v = -0.805, Y_r = -7.250, Y_|v|r = -0.845, Y_|r|r = -3.450; N_v = 0.03130,
    N_|v|v = 3.95645, N_|r|v = 0.130, N_r = -1.900, N_|v|r = 0.080, N_|r|r = -0.750. M_A = -[X_udot 0 0; 0 Y_vdot Y_rdot;
    0 N_vdot N_rdot] = diag(2.0, 10.0, 1.0); Y_rdot = N_vdot = 0, so M_A and M are symmetric as published (no change).
    D(nu) is the paper's matrix form [[d11, 0, 0], [0, d22, d23], [0, d32, d33]] with the d_ij above (force -D(nu) nu),
    written out with the signs flipped; no cubic terms other than X_uuu appear in the table (the sway/yaw damping has
    no v^3 or r^3 terms). D is not symmetric (d23 = 7.25 + ..., d32 = -0.0313 - ...). RIGID BODY. The paper's M_RB is
    [[m, 0, 0], [0, m, m x_g], [0, m x_g, I_z]] with m = 23.8 kg, x_g = 0.046 m, I_z = 1.760 kg m^2, so I_z is the yaw
    inertia about the body origin CO. This format takes the inertia about the CG and adds m x_g^2, so
    I_zz(CG) = 1.760 - 23.8*0.046^2 = 1.709639 kg m^2 is entered; the resulting M_RB[3][3] is 1.760 exactly. I_xx, I_yy
    are not given (3-DOF model) and do not enter M; they are set equal to I_zz(CG) only so that the tensor is positive
    definite. r_g = [0.046, 0, 0]. Total M = [[25.8, 0, 0], [0, 33.8, 1.0948], [0, 1.0948, 2.76]]. VALIDATION: the
    symmetric part of D(0) = [[0.72253, 0, 0], [0, 0.88965, 7.25], [0, -0.0313, 1.9]] is INDEFINITE (det of the sway-yaw
    block of sym D(0) = 0.88965*1.9 - ((7.25 - 0.0313)/2)^2 = -11.34), because Y_r = -7.25 is large while N_v is almost
    zero; D(0) itself has eigenvalues with positive real parts. The open-loop model is therefore not dissipative at low
    sway speed (dH/dt = -nu^T D nu can be positive), which the paper's assumption D + D^T > 0 excludes. The published
    numbers are kept unchanged and the file says so with damping.dissipative: false: the toolchain then requires
    sym(D(nu)) + Kd > 0 over the operating envelope (checked at 200 seeded samples and a 5-level grid over the box) and
    certifies the closed loops with sym D(nu) >= sym D(0) - c I, c = 1.5 times the worst sampled deficit (docs/vessel-format.md).
    OPERATING ENVELOPE |u|, |v| <= 1 m/s, |r| <= 1 rad/s: a choice of this file, covering the published experiments
    (below 0.5 m/s) with margin; the fit says nothing about faster motion. The controller gains and the simulation
    scenario are defaults of this library, not published values: Kd = 1.0 1/s * diag(M), rounded.
inertia:
  rigid_body:
    mass: 23.8                     # kg, m (table; [T1] m = 23.8)
    # kg m^2 about the CG: I_zz = I_z - m x_g^2 = 1.760 - 23.8*0.046^2 (I_z = 1.760 about CO, table; [T1] I_z = 1.76).
    # I_xx, I_yy: not in the source, unused in 3 DOF, set equal to I_zz only to keep the tensor positive definite.
    inertia: [[1.709639, 0.0, 0.0],
              [0.0, 1.709639, 0.0],
              [0.0, 0.0, 1.709639]]
    r_g: [0.046, 0.0, 0.0]         # m, x_g = 0.046 (table; [T1] x_g = 0.046)
  # M_A = -[X_udot 0 0; 0 Y_vdot Y_rdot; 0 N_vdot N_rdot]; X_udot = -2.0, Y_vdot = -10.0, Y_rdot = 0, N_vdot = 0, N_rdot = -1.0
  added_mass: [[2.0, 0.0, 0.0],    # kg
               [0.0, 10.0, 0.0],   # kg, kg m
               [0.0, 0.0, 1.0]]    # kg m, kg m^2
damping:
  # D(nu) = [[d11, 0, 0], [0, d22, d23], [0, d32, d33]], force -D(nu) nu:
  #   d11 = -X_u - X_|u|u |u| - X_uuu u^2      (X_u = -0.72253, X_|u|u = -1.32742, X_uuu = -5.86643)
  #   d22 = -Y_v - Y_|v|v |v| - Y_|r|v |r|     (Y_v = -0.88965, Y_|v|v = -36.47287, Y_|r|v = -0.805)
  #   d23 = -Y_r - Y_|v|r |v| - Y_|r|r |r|     (Y_r = -7.250, Y_|v|r = -0.845, Y_|r|r = -3.450)
  #   d32 = -N_v - N_|v|v |v| - N_|r|v |r|     (N_v = 0.03130, N_|v|v = 3.95645, N_|r|v = 0.130)
  #   d33 = -N_r - N_|v|r |v| - N_|r|r |r|     (N_r = -1.900, N_|v|r = 0.080, N_|r|r = -0.750)
  # sym D(0) is indefinite (eigenvalues -2.25, 0.723, 5.04): not dissipative at low sway speed, as published.
  dissipative: false
  expressions:
    - ["0.72253 + 1.32742*abs(u) + 5.86643*u**2", 0, 0]
    - [0, "0.88965 + 36.47287*abs(v) + 0.805*abs(r)", "7.25 + 0.845*abs(v) + 3.45*abs(r)"]
    - [0, "-0.0313 - 3.95645*abs(v) - 0.13*abs(r)", "1.9 + 0.08*abs(v) + 0.75*abs(r)"]
operating_envelope:  # a choice of this file (see source.notes): the velocities over which D(nu) and sym(D) + Kd are checked
  speed: 1.0         # m/s
  rate: 1.0          # rad/s
controller:          # defaults of this library, not published values
  Lambda: [0.5, 0.5, 0.5]          # 1/s
  Pi: [0.5, 0.5, 0.5]              # metric, diagonal
  # ~1.0 s^-1 * diag(M) = [25.8, 33.8, 2.76], rounded; sym(D(nu)) + Kd >= 0.8 M over the envelope
  Kd: [26.0, 34.0, 2.8]            # N s/m, N s/m, N m s/rad
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.5 Kd, beta_eta = 0.5 1/s
  Ki: [13.0, 17.0, 1.4]   # N/m, N/m, N m/rad
simulation:          # model-basin circle: radius 2.5 m at 0.35 m/s, heading along the path
  trajectory: circle
  size: 2.5          # m, radius
  period: 45.0       # s, one lap (U = 2*pi*2.5/45 = 0.35 m/s, r = 0.14 rad/s)
  initial_error: [0.3, -0.3, 0.3]   # m, m, rad; starting at rest
# ACTUATORS: none. A transcription of Skjetne, Smogeli & Fossen (2004), MIC 25(1) (MarWaltz/TUD_RL,
# tud_rl/envs/FossenCS2.py) gives the positions of two main propellers (-0.499, -+0.078) m, a bow tunnel thruster
# (0.466, 0) m and two rudders (-0.549, -+0.078) m with their thrust models, but no published limits (no maximum shaft
# speed, no rudder limit), and the rudder lift depends on the propeller slipstream. A fixed-limit force model would need
# an operating point the sources do not give, so this file has no actuators section (docs/allocation.md).
