# Open-frame UUV: the example of section V of Reyes-Baez et al.
dof: 3
description: "Open-frame underwater vehicle, 140 kg dry mass, surge-sway-yaw (the paper's example)"
source:
  reference: >-
    R. Reyes-Baez, A. Donaire, A. van der Schaft, B. Jayawardhana, T. Perez, "Tracking Control of
    Marine Craft in the port-Hamiltonian Framework: A Virtual Differential Passivity Approach",
    section V (M, C, D as printed, and the controller gains of the simulation). The model goes back
    to A. Donaire, J. G. Romero, T. Perez, "Trajectory tracking passivity-based control for marine
    vehicles subject to disturbances", J. Franklin Institute 354(5):2167-2182, 2017.
  notes: >-
    M is the total inertia (rigid body plus added mass) exactly as printed. D is kept exactly as
    printed, diag(95 + 268|v|, 613 + 164|u|, 105): no public source confirms which velocity each
    |.| belongs to, so it is not "corrected". C is not entered: it is derived from M by Kirchhoff's
    equations and must equal the printed C. Controller defaults: Lambda = Pi = diag(0.6, 0.8, 0.2),
    Kd = diag(300, 100, 200) as in section V.
inertia:
  mass_matrix:
    - [290, 0, 0]
    - [0, 404, 50]
    - [0, 50, 132]
damping:
  expressions:
    - ["95 + 268*abs(v)", 0, 0]
    - [0, "613 + 164*abs(u)", 0]
    - [0, 0, 105]
controller:
  Lambda: [0.6, 0.8, 0.2]
  Pi: [0.6, 0.8, 0.2]
  Kd: [300, 100, 200]
  # integral gain (docs/integral-action.md): the default beta_eta sym(Kd) = 0.2 Kd, beta_eta = 0.2 1/s
  Ki: [60.0, 20.0, 40.0]   # N/m, N/m, N m/rad
simulation:          # the tracking scenario of `make simulate` (the paper does not give its reference)
  trajectory: circle
  size: 10.0         # m, radius
  period: 60.0       # s, one turn of the heading
  initial_error: [2.0, -2.0, 1.0]   # m, m, rad; starting at rest
# ACTUATORS: none. The paper and Donaire, Romero & Perez (2017), J. Franklin Inst. 354(5), describe four thrusters in
# an x configuration but publish neither their positions and directions nor their thrust limits, so this file has no
# actuators section and no allocator is generated for this craft (docs/allocation.md).
