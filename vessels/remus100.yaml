# REMUS 100 AUV (L = 1.6 m, D = 0.19 m, m = 31.9 kg), 6 DOF, Fossen's semi-empirical model.
# Source [R1]: cybergalactic/MSS, CRAFT/AUV/models/remus100.m (version of 2026-07-24), with the MSS library
#   functions it calls in the same version: LIBRARY/modeling/spheroid.m (M_RB), LIBRARY/modeling/imlay61.m (M_A), LIBRARY/modeling/Dmtrx.m
#   (linear damping), LIBRARY/modeling/forceLiftDrag.m + coeffLiftDrag.m (hull drag), LIBRARY/modeling/crossFlowDrag.m
#   + HYDRO/cylinderDrag.m (cross-flow drag), INS/functions/gravity.m (g at latitude 63.446827 deg), LIBRARY/modeling/gRvect.m.
#   [R1] cites Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control (Chapter 8) and Allen, Vorus & Prestero (2000),
#   "Propulsion system performance enhancements on REMUS AUVs", OCEANS 2000.
# Every number below is COMPUTED from the parameters and formulas of [R1] (the model has no coefficient table);
# the formulas are stated in source.notes. Rounded to 6 significant digits.
dof: 6
description: "REMUS 100 AUV, Fossen's semi-empirical MSS model (spheroid M_RB, Imlay added mass, linear + drag damping)"
source:
  reference: >-
    cybergalactic/MSS, CRAFT/AUV/models/remus100.m (version of 2026-07-24), with
    spheroid.m, imlay61.m, Dmtrx.m, forceLiftDrag.m, coeffLiftDrag.m, crossFlowDrag.m, cylinderDrag.m, gravity.m in the
    same version (T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, Ch. 8; Allen, Vorus & Prestero,
    OCEANS 2000). Chosen over T. Prestero (2001), Verification of a Six-Degree of Freedom Simulation Model for the
    REMUS Autonomous Underwater Vehicle, MSc thesis, MIT/WHOI, because Prestero's tables have no linear damping (D(0) = 0) and over
    PythonVehicleSimulator remus100.py because that copy computes m = 31.03 kg (a = L/2) while stating 31.9 kg.
  notes: |
    GEOMETRY [R1]: L = 1.6, D = 0.19, a = 1.0096 L/2 = 0.80768 m, b = 1.0096 D/2 = 0.095912 m (prolate spheroid scaled
    to m = 31.9 kg), r_bG = [0, 0, 0.02] m (CG below CO), r_bB = [0, 0, 0] (CB at CO), r44 = 0.3.
    RIGID BODY (spheroid.m, rho = 1025): m = 4/3 pi rho a b^2 = 31.9005 kg, Ix = 2/5 m b^2 = 0.117383,
    Iy = Iz = 1/5 m (a^2 + b^2) = 4.22073 kg m^2 about the CG; spheroid.m forms M_RB = H(r_bG)^T diag(m,m,m,Ix,Iy,Iz) H(r_bG),
    which is what this format builds from mass, inertia about the CG and r_g (checked: M_RB[1][5] = m z_g = 0.638010).
    ADDED MASS (imlay61.m, rho = 1026, so its m' = 31.9316 kg, Ix' = 0.117497, Iy' = 4.22485 differ slightly from
    spheroid.m's rho = 1025; kept as in the source): e = sqrt(1 - (b/a)^2) = 0.992924, Lamb's k-factors k1 = 0.0270359,
    k2 = 0.948702, k' = 0.850647; M_A = diag(m' k1, m' k2, m' k2, r44 Ix', k' Iy', k' Iy') (diagonal, positive, at CO).
    RESTORING: g = gravity(63.446827 deg) = 9.82178 m/s^2 (WGS-84 formula in gravity.m); W = B = m g = 313.320 N
    ("B = W" in [R1]); r_g = [0, 0, 0.02], r_b = [0, 0, 0].
    LINEAR DAMPING (Dmtrx.m with T1 = T2 = 20 s, T3 = T2, T6 = 1 s, zeta4 = 0.3, zeta5 = 0.8, M = M_RB + M_A):
    D_L = diag(M11/T1, M22/T2, M33/T2, 2 zeta4 w4 M44, 2 zeta5 w5 M55, M66/T6) with w4 = sqrt(W z_g / M44) = 6.15534 rad/s,
    w5 = sqrt(W z_g / M55) = 0.894750 rad/s. DROPPED: [R1] multiplies D_L[1][1] by exp(-3 U_g) so that the linear surge
    damping vanishes at speed; the expression language has no exp, so the zero-speed value is kept. At 1.5 m/s this
    overestimates surge drag by about 2.4 N (1.638*1.5*(1 - exp(-4.5))) against the hull drag of 14.0 N. (Note: [R1]
    writes U_g = sqrt(nu(1)^1 + nu(2)^2), apparently a typo for nu(1)^2; PythonVehicleSimulator fades both surge and sway
    with exp(-3 U_r).)
    HULL DRAG (forceLiftDrag.m, rho = 1026): S = 0.7 L D = 0.2128 m^2, CD_0 = 0.42 pi b^2 / S = 0.0570392 (Cd = 0.42 from
    Allen et al. 2000); at zero angle of attack X = -0.5 rho S CD_0 |u| u, i.e. X_|u|u = -6.22676 kg/m, so D_q[1][1] = 6.22676.
    DROPPED: the lift force (CL_alpha = pi AR/(1 + sqrt(1 + (AR/2)^2)) = 0.265997, AR = D^2/S, so about 0.5 rho S CL_alpha
    = 29.04 kg/m times u w) is perpendicular to the flow and does no work, so it is not damping; also the induced drag
    CL^2/(pi e AR) and the heave component of the drag at nonzero angle of attack. (The lift could be written as a
    skew-symmetric pair D13 = -29.04 w, D31 = +29.04 w, valid for u > 0 and small alpha; not included in this file.)
    CROSS-FLOW DRAG (crossFlowDrag.m, 'cylinder' model, rho = 1025, 21 strips x = -L/2:L/20:L/2, dx = L/20):
    Y = -0.5 rho D Cd_2D sum |v + x r| (v + x r) dx, likewise Z, M, N. Cd_2D = Cd(Re) kappa(L/D) (cylinderDrag.m, DNV-RP-C205):
    for cross-flow speeds below about 0.13 m/s (Re = U_cf L 1e6 < 2.1e5, sub-critical) Cd = 1.21 and kappa(8.42) = 0.661053,
    Cd_2D = 0.799874 (constant value used here). Diagonal terms: D_q[2][2] = D_q[3][3] = 0.5 rho D Cd_2D (21 dx) = 130.851 kg/m,
    D_q[5][5] = D_q[6][6] = 0.5 rho D Cd_2D sum |x|^3 dx = 19.3012 kg m^2 (sum |x|^3 dx = 0.247808 m^4). DROPPED: the
    Reynolds-number dependence (drag crisis: Cd_2D falls to 0.23-0.55 for cross-flow speeds of 0.2-3 m/s, so the constant
    overestimates cross-flow drag there) and the v-r and w-q mixing of the strip integral (the pure-v, pure-r, pure-w and pure-q
    values are exact; odd cross terms vanish by fore-aft symmetry of the strips). Roll has no quadratic damping in [R1].
    NOT REPRESENTABLE: [R1] sets the added-mass Coriolis terms CA(5,3), CA(3,5), CA(5,1), CA(1,5), CA(6,1), CA(1,6),
    CA(6,2), CA(2,6) to zero ("can destabilize the model", the Munk moment); this toolchain always derives C from M by
    Kirchhoff's equations, so the Munk moment (about (M_A22 - M_A11) u v = 29.4 u v in yaw) is present here. Propeller,
    rudder and stern-plane forces are actuator models and not part of this file.
    YVV CHECK (public transcriptions of Prestero 2001 give Y_vv = -1.31e3 or -131 kg/m): the cross-flow integral above,
    with this model's own numbers, gives 130.85 kg/m for sway; the transcriptions that print Y_vv = -1.31e3 give
    Z_ww = -1.31e2 in the same table, and the body is axisymmetric, so -131 kg/m is the physically consistent value and
    -1.31e3 is most likely a typo (not compared with the printed thesis itself).
    The controller gains and the simulation scenario are defaults of this library, not published values:
    Kd = 1.0 1/s * diag(M_RB + M_A), rounded.
inertia:
  rigid_body:
    mass: 31.9005              # kg, 4/3*pi*1025*0.80768*0.095912^2 (spheroid.m)
    # kg m^2 about the CG: Ix = 2/5 m b^2, Iy = Iz = 1/5 m (a^2 + b^2) (spheroid.m)
    inertia: [[0.117383, 0.0, 0.0],
              [0.0, 4.22073, 0.0],
              [0.0, 0.0, 4.22073]]
    r_g: [0.0, 0.0, 0.02]      # m, r_bG = [0 0 0.02] in remus100.m
  # M_A = diag(m' k1, m' k2, m' k2, 0.3 Ix', k' Iy', k' Iy'), imlay61.m (rho = 1026); kg (1-3), kg m^2 (4-6)
  added_mass: [0.863302, 30.2936, 30.2936, 0.0352491, 3.59386, 3.59386]
damping:
  # D_L = Dmtrx([20 20 1], [0.3 0.8], MRB, MA, [W r_bG r_bB]) at zero speed (the exp(-3 U_g) fade of D_L[1][1] is dropped)
  # = [32.7638/20, 62.1941/20, 62.1941/20, 2*0.3*6.15534*0.165392, 2*0.8*0.894750*7.82735, 7.81459/1]
  linear: [1.63819, 3.10971, 3.10971, 0.610826, 11.2056, 7.81459]   # N s/m (1-3), N m s/rad (4-6)
  # D_q: surge 0.5*1026*S*CD_0 (forceLiftDrag.m at alpha = 0); sway/heave 0.5*1025*0.19*0.799874*1.68; pitch/yaw
  # 0.5*1025*0.19*0.799874*0.247808 (crossFlowDrag.m, cylinder Cd_2D at sub-critical Re); roll: none in the source
  quadratic: [6.22676, 130.851, 130.851, 0.0, 19.3012, 19.3012]     # N s^2/m^2 (1-3), N m s^2/rad^2 (4-6)
restoring:
  W: 313.320       # N, m*g = 31.9005*9.82178 (g = gravity(63.446827 deg), remus100.m)
  B: 313.320       # N, B = W in remus100.m (neutrally buoyant)
  r_g: [0.0, 0.0, 0.02]   # m, r_bG
  r_b: [0.0, 0.0, 0.0]    # m, r_bB
controller:          # defaults of this library, not published values
  Lambda: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]   # 1/s
  Pi: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]       # metric, diagonal
  # ~1.0 s^-1 * diag(M_RB + M_A) = [32.76, 62.19, 62.19, 0.1654, 7.827, 7.815], rounded
  Kd: [33.0, 62.0, 62.0, 0.17, 7.8, 7.8]   # N s/m (1-3), N m s/rad (4-6)
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.5 Kd, beta_eta = 0.5 1/s
  Ki: [16.5, 31.0, 31.0, 0.085, 3.9, 3.9]   # N/m (1-3), N m/rad (4-6)
simulation:          # survey-type turn: radius 40 m at 1.5 m/s cruise, 8 m depth, heading along the path
  trajectory: circle
  size: 40.0         # m, radius
  period: 168.0      # s, one lap (U = 2*pi*40/168 = 1.50 m/s, r = 0.037 rad/s)
  depth: 8.0         # m
  initial_error: [2.0, -2.0, 1.0, 0.1, 0.1, 0.3]   # m, m, m, rad, rad, rad; starting at rest

# ACTUATORS: single-screw propeller, tail rudder and stern planes of the REMUS 100, cybergalactic/MSS,
# CRAFT/AUV/models/remus100.m (version of 2026-07-24), the same model as this file. Each control surface is
# modelled as one force actuator with symmetric limits evaluated at the cruise speed U = 1.5 m/s (the speed of
# this file's simulation scenario); the fin forces scale with U^2 and hold only near that speed.
# SOURCE NUMBERS: rho = 1026 kg/m^3; S_fin = 0.00665 m^2; rudder A_r = 2 S_fin = 0.0133 m^2, CL_delta_r = 0.5;
#   stern planes A_s = 2 S_fin = 0.0133 m^2, CL_delta_s = 0.7; x_r = x_s = -a = -1.0096*1.6/2 = -0.80768 m;
#   delta_max = 20 deg = 0.3490658504 rad; n_max = 1525 RPM; D_prop = 0.14 m, t_prop = 0.1, Va = 0.944 U,
#   KT_0 = 0.4566, KT_max = 0.1798, Ja_max = 0.6632.
# FORCES IN THE SOURCE: Y_r = -0.5 rho U_rh^2 A_r CL_delta_r delta_r, tau(6) = x_r Y_r;
#   Z_s = -0.5 rho U_rv^2 A_s CL_delta_s delta_s, tau(5) = -x_s Z_s; tau(1) = (1 - t_prop) X_prop (+ fin drag).
#   These are exactly the columns [d; r x d] of a sway force at [x_r, 0, 0] and a heave force at [x_s, 0, 0].
#   Sign: a positive rudder angle gives a NEGATIVE sway force (Y_r = -k delta_r); the actuator force F = Y_r is used.
# NOT REPRESENTED: the fin drag X_r, X_s (-0.5 rho U^2 A CL delta^2, second order in delta), the propeller roll
#   moment tau(4) = K_prop/10, and the speed dependence of all forces.
# PythonVehicleSimulator (cybergalactic) remus100.py differs (deltaMax 15 deg, a = L/2 = 0.8 m, T_delta = 0.1 s, T_n = 1.0 s);
#   MSS remus100.m gives no actuator time constants, so none is entered.
actuators:
  # Propeller: surge force on the body x-axis (the source applies it as tau(1) only, no moment). The source gives no
  #   x-coordinate; any point on the x-axis gives the same B, and x = 0 is entered.
  #   max: n = 1525 RPM = 25.4167 rps at U = 1.5 m/s (Va = 1.416 m/s, Ja = 0.398):
  #     X_prop = rho D^4 (KT_0 n^2 + (KT_max - KT_0)/Ja_max (Va/D) n) = 73.971 N; (1 - 0.1) * 73.971 = 66.57 N
  #     (at U = 0: 104.63 N; at U = 2.5 m/s: 41.20 N).
  #   min: reverse branch of the source (no advance-speed term), n = -1525 RPM:
  #     X_prop = -rho D^4 KT_0 n^2 = -116.26 N; (1 - 0.1) * (-116.26) = -104.63 N.
  - name: propeller
    position: [0.0, 0.0, 0.0]
    direction: [1.0, 0.0, 0.0]
    thrust: {min: -104.63, max: 66.57}
  # Tail rudder: sway force at x_r = -0.80768 m (yaw moment x_r * F).
  #   |F|max = 0.5 rho U^2 A_r CL_delta_r delta_max = 0.5*1026*1.5^2*0.0133*0.5*0.3490658504 = 2.6793 N at U = 1.5 m/s
  #   (1.1908 N at 1.0 m/s, 4.7633 N at 2.0 m/s, 7.4426 N at 2.5 m/s).
  - name: rudder
    position: [-0.80768, 0.0, 0.0]
    direction: [0.0, 1.0, 0.0]
    thrust: {min: -2.6793, max: 2.6793}
  # Stern planes (pair, one input delta_s): heave force at x_s = -0.80768 m (pitch moment -x_s * F).
  #   |F|max = 0.5 rho U^2 A_s CL_delta_s delta_max = 0.5*1026*1.5^2*0.0133*0.7*0.3490658504 = 3.7511 N at U = 1.5 m/s
  #   (1.6671 N at 1.0 m/s, 6.6686 N at 2.0 m/s, 10.4197 N at 2.5 m/s).
  - name: stern_plane
    position: [-0.80768, 0.0, 0.0]
    direction: [0.0, 0.0, 1.0]
    thrust: {min: -3.7511, max: 3.7511}
