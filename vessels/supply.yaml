# Offshore supply vessel, L = 76.2 m, 3-DOF DP (low-speed) model of Fossen, Sagatun & Sorensen (1996).
# Sources (the two agree digit for digit):
#   [S1] cybergalactic/MSS, CRAFT/SHIP/models/supply.m (version of 2026-06-11, "New catalogue CRAFT").
#        L = 76.2 m, g = 9.81 m/s^2, mass = 6000e3 kg, Mbis, Dbis (3x3, non-dimensional "bis" system),
#        T = diag(1,1,1/L), Tinv = diag(1,1,L); M = mass*Tinv^2*(T*Mbis*Tinv), D = mass*Tinv^2*(sqrt(g/L)*T*Dbis*Tinv).
#   [S2] cybergalactic/PythonVehicleSimulator, src/python_vehicle_simulator/vehicles/supply.py (version of
#        2024-03-28).
#        m = 6000.0e3, L = 76.2, g = 9.81, same Mbis/Dbis; M3 = m*Tbis_inv@Mbis@Tbis_inv, D3 = m*sqrt(g/L)*Tbis_inv@Dbis@Tbis_inv
#        ("bis scaling (Fossen 2021, App. D)").
#   Both cite T. I. Fossen, S. I. Sagatun, A. J. Sorensen (1996), "Identification of dynamically positioned ships",
#   Control Engineering Practice 4(3):369-376.
dof: 3
description: "Offshore supply vessel (L = 76.2 m, m = 6000 t), 3-DOF DP model, Fossen, Sagatun & Sorensen 1996, dimensional"
source:
  reference: >-
    T. I. Fossen, S. I. Sagatun, A. J. Sorensen (1996), Identification of dynamically positioned ships,
    Control Engineering Practice 4(3):369-376; non-dimensional matrices Mbis, Dbis and L, m, g as transcribed in
    cybergalactic/MSS CRAFT/SHIP/models/supply.m (version of 2026-06-11) and
    cybergalactic/PythonVehicleSimulator src/python_vehicle_simulator/vehicles/supply.py
    (version of 2024-03-28). The values have not been compared with the 1996 paper itself.
  notes: >-
    BIS SCALING (Fossen's "bis" system: mass unit m, length unit L, time unit sqrt(L/g); hence linear velocity
    sqrt(gL), angular velocity sqrt(g/L), force m g, moment m g L). With L = 76.2 m, m = 6.0e6 kg, g = 9.81 m/s^2,
    Tinv = diag(1, 1, L): M = m Tinv Mbis Tinv, i.e. M_ij = m Mbis_ij l_i l_j with l = (1, 1, L), and
    D = m sqrt(g/L) Tinv Dbis Tinv, i.e. D_ij = m sqrt(g/L) Dbis_ij l_i l_j. MSS writes the same thing as
    M = mass Tinv^2 (T Mbis Tinv) with T = Tinv^-1, which is identical because Tinv^2 T = Tinv. sqrt(g/L) = 0.358804 1/s,
    m sqrt(g/L) = 2152822.72 kg/s. Mbis = [[1.1274, 0, 0], [0, 1.8902, -0.0744], [0, -0.0744, 0.1278]],
    Dbis = [[0.0358, 0, 0], [0, 0.1183, -0.0124], [0, -0.0041, 0.0308]] (S1, S2). The dimensional numbers below were
    recomputed from these and round to the same values as S2's M3 and D3. M is the TOTAL inertia (rigid body plus
    added mass): the sources use it as the only inertia matrix in nu_dot = M^-1 (tau - D nu), so inertia.mass_matrix
    is used. D is the sources' linear damping matrix exactly (already in the positive convention, tau - D nu); it is NOT
    symmetric (D23 = -m sqrt(gL) 0.0124, D32 = -m sqrt(gL) 0.0041) and is kept as a full matrix. The sources' model has no
    Coriolis term (a linear DP model); here C is derived from M by Kirchhoff's equations as for every craft, which adds
    the rigid-body/added-mass Coriolis forces that the linear DP model neglects (they are small at DP speeds).
    The model is stated to be valid only for station keeping and low speed (U < 3 m/s, S1). The controller gains and the
    simulation scenario are defaults of this library, not published values: Kd = diag(M) / 20 s, rounded.
inertia:
  # M = m * Tinv * Mbis * Tinv, Tinv = diag(1, 1, 76.2), m = 6.0e6 kg (S1, S2)
  mass_matrix:
    - [6764400.0, 0.0, 0.0]               # 6e6*1.1274 kg
    - [0.0, 11341200.0, -34015680.0]      # 6e6*1.8902 kg;  6e6*(-0.0744)*76.2 kg m
    - [0.0, -34015680.0, 4452378192.0]    # 6e6*(-0.0744)*76.2 kg m;  6e6*0.1278*76.2^2 kg m^2
damping:
  # D = m*sqrt(g/L) * Tinv * Dbis * Tinv, m*sqrt(g/L) = 6e6*sqrt(9.81/76.2) = 2152822.72 kg/s (S1, S2). Not symmetric.
  linear:
    - [77071.05, 0.0, 0.0]                # 2152822.72*0.0358 N s/m
    - [0.0, 254678.93, -2034159.13]       # 2152822.72*0.1183 N s/m;  2152822.72*(-0.0124)*76.2 N s/rad
    - [0.0, -672584.87, 385007267.62]     # 2152822.72*(-0.0041)*76.2 N s;  2152822.72*0.0308*76.2^2 N m s/rad
controller:          # defaults of this library, not published values: closed-loop time constants of tens of seconds
  Lambda: [0.05, 0.05, 0.05]              # 1/s (position error time constant 20 s)
  Pi: [0.05, 0.05, 0.05]                  # metric, diagonal
  # Kd ~ diag(M) / 20 s = [338220, 567060, 2.2262e8], rounded
  Kd: [340000.0, 570000.0, 220000000.0]         # N s/m, N s/m, N m s/rad
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.05 Kd, beta_eta = 0.05 1/s
  Ki: [17000.0, 28500.0, 11000000.0]   # N/m, N/m, N m/rad
simulation:          # a slow DP move: 0.2 m/s (0.4 kn) along North at constant heading, from a 5 m / 0.1 rad offset
  trajectory: line
  speed: 0.2         # m/s
  initial_error: [5.0, -5.0, 0.1]   # m, m, rad; starting at rest

# ACTUATORS: 4 tunnel thrusters and 2 main propellers of Fossen's offshore supply vessel (L = 76.2 m,
# m = 6000e3 kg, the same model as this file's M and D).
# Sources: cybergalactic/PythonVehicleSimulator, src/python_vehicle_simulator/vehicles/supply.py (version of
#   2025-01-15): K = diag(3.2, 3.2, 3.2, 3.2, 31.2, 31.2), n_max = [250, 250, 250, 250, 160, 160] RPM, T_n = 1.0 s,
#   T = [[0,0,0,0,1,1],[1,1,1,1,0,0],[30,22,-22,-30,-8,8]] ("Fossen 2021, Ch. 11.2"), tau = T K (n|n|);
#   cybergalactic/MSS, CRAFT/SHIP/SIMsupply.m (version of 2026-06-11): the same K_thr, n_max and T_n, and
#   T_thr = thrConfig({'T','T','T','T','M','M'}, [30, 22, -22, -30, -L/2, -L/2], [0, 0, 0, 0, 8, -8]);
#   LIBRARY/modeling/thrConfig.m: tunnel thruster 'T' column [0, 1, l_x], main propeller 'M' column [1, 0, -l_y].
# CONVERSIONS. Column [0, 1, l_x] is a unit sway force at (l_x, l_y) with moment x*dy - y*dx = l_x; column
#   [1, 0, -l_y] is a unit surge force with moment -l_y, so #5 ("Right main propeller", -8) sits at y = +8 m
#   (starboard in FRD) and #6 ("Left") at y = -8 m. Main-propeller x = -L/2 = -38.1 m and tunnel-thruster y = 0 come
#   from SIMsupply.m; they do not enter B (a surge force's moment does not depend on x, a sway force's not on y).
# LIMITS. Thrust = K n|n| with |n| <= n_max (saturation in both directions): tunnel 3.2*250^2 = 200000 N,
#   main 31.2*160^2 = 798720 N ("Tunnel thruster: 3.2 * 250^2 = 200 kN, Main propeller: 31.2 * 160^2 = 799 kN"),
#   symmetric, because the sources use the same K for both signs of n.
# TIME CONSTANT. T_n = 1.0 s is the first-order time constant of the propeller speed n (n_dot = (n_c - n)/T_n); the
#   thrust K n|n| follows it, so it is the shaft's, not exactly the thrust's, time constant.
actuators:
  # #1 bow tunnel thruster: l_x = 30 m (T row 3 = 30), sway force
  - name: bow_tunnel_1
    position: [30.0, 0.0]
    direction: [0.0, 1.0]
    thrust: {min: -200000.0, max: 200000.0}
    time_constant: 1.0
  # #2 bow tunnel thruster: l_x = 22 m
  - name: bow_tunnel_2
    position: [22.0, 0.0]
    direction: [0.0, 1.0]
    thrust: {min: -200000.0, max: 200000.0}
    time_constant: 1.0
  # #3 stern tunnel thruster: l_x = -22 m
  - name: stern_tunnel_3
    position: [-22.0, 0.0]
    direction: [0.0, 1.0]
    thrust: {min: -200000.0, max: 200000.0}
    time_constant: 1.0
  # #4 stern tunnel thruster: l_x = -30 m
  - name: stern_tunnel_4
    position: [-30.0, 0.0]
    direction: [0.0, 1.0]
    thrust: {min: -200000.0, max: 200000.0}
    time_constant: 1.0
  # #5 right (starboard) main propeller: l_x = -L/2 = -38.1 m, l_y = +8 m, surge force (moment -8)
  - name: main_starboard
    position: [-38.1, 8.0]
    direction: [1.0, 0.0]
    thrust: {min: -798720.0, max: 798720.0}
    time_constant: 1.0
  # #6 left (port) main propeller: l_x = -38.1 m, l_y = -8 m, surge force (moment +8)
  - name: main_port
    position: [-38.1, -8.0]
    direction: [1.0, 0.0]
    thrust: {min: -798720.0, max: 798720.0}
    time_constant: 1.0
