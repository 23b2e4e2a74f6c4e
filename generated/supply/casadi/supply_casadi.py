"""supply: the generated functions as CasADi SX Functions (3 DOF).

GENERATED FILE, DO NOT EDIT. Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)

    import casadi as ca
    f = ca.Function.load("supply/casadi/tau_body.casadi")   # saved next to this script
    # or: from supply_casadi import build; f = build()["tau_body"]

reference_step is the reference filter's step (state and setpoint to the next state, see below).

Each Function is named supply_<name>; inputs are column vectors (3, 1) and the gains
Lambda, Pi, Kd (and Ki) are (3, 3) matrices; the outputs are dense (the laws with integral action
have two, tau and z_dot). Units, frames and the paper's
equations: see ../c/supply.h and ../c/supply_analysis.h. The singular-pitch and non-finite checks of the C and Python
code are not part of a CasADi graph: keep |theta| < 90 deg.

    python supply_casadi.py [DIR]    saves every function to DIR/<name>.casadi (default: this folder)
"""

import os
import sys

import casadi as ca


def J():
    """kinematic transformation J(eta), eta_dot = J nu (eq:FossenmodelLagrange)."""
    eta = ca.SX.sym("eta", 3)
    psi = eta[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t0
    out[0, 1] = -t1
    out[1, 0] = t1
    out[1, 1] = t0
    out[2, 2] = 1.0
    return ca.Function("supply_J", [eta], [out], ["eta"], ["out"])


def J_inv():
    """closed-form inverse J^-1(eta), nu = J^-1 eta_dot (eq:FossenmodelLagrange)."""
    eta = ca.SX.sym("eta", 3)
    psi = eta[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t0
    out[0, 1] = t1
    out[1, 0] = -t1
    out[1, 1] = t0
    out[2, 2] = 1.0
    return ca.Function("supply_J_inv", [eta], [out], ["eta"], ["out"])


def mass_matrix():
    """total inertia M = M_RB + M_A (a constant) (eq:FossenmodelLagrange)."""
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 6764400.0
    out[1, 1] = 11341200.0
    out[1, 2] = -34015680.0
    out[2, 1] = -34015680.0
    out[2, 2] = 4452378192.0
    return ca.Function("supply_mass_matrix", [], [out], [], ["out"])


def coriolis():
    """Coriolis-centripetal matrix C(nu), skew-symmetric (eq:Coriolis-centripetal-Body)."""
    nu = ca.SX.sym("nu", 3)
    u = nu[0]
    v = nu[1]
    r = nu[2]
    t0 = -11341200.0*v + 34015680.0*r
    t1 = 6764400.0*u
    out = ca.SX.zeros(3, 3)
    out[0, 2] = t0
    out[1, 2] = t1
    out[2, 0] = -t0
    out[2, 1] = -t1
    return ca.Function("supply_coriolis", [nu], [out], ["nu"], ["out"])


def damping():
    """hydrodynamic damping matrix D(nu) (eq:FossenmodelLagrange)."""
    nu = ca.SX.sym("nu", 3)
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 77071.05
    out[1, 1] = 254678.93
    out[1, 2] = -2034159.13
    out[2, 1] = -672584.87
    out[2, 2] = 385007267.62
    return ca.Function("supply_damping", [nu], [out], ["nu"], ["out"])


def restoring():
    """restoring forces and moments g(eta) (eq:FossenmodelLagrange)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(3, 1)
    return ca.Function("supply_restoring", [eta], [out], ["eta"], ["out"])


def potential():
    """potential energy P(eta) of gravity and buoyancy (assumptionDonaire)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(1, 1)
    return ca.Function("supply_potential", [eta], [out], ["eta"], ["out"])


def M_eta():
    """inertial-frame inertia M_eta = J^-T M J^-1 (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    psi = eta[2]
    t0 = ca.sin(psi)
    t1 = t0*t0
    t2 = ca.cos(psi)
    t3 = t2*t2
    t4 = -4576800.0*t0*t2
    t5 = 34015680.0*t0
    t6 = -34015680.0*t2
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 6764400.0*t3 + 11341200.0*t1
    out[0, 1] = t4
    out[0, 2] = t5
    out[1, 0] = t4
    out[1, 1] = 6764400.0*t1 + 11341200.0*t3
    out[1, 2] = t6
    out[2, 0] = t5
    out[2, 1] = t6
    out[2, 2] = 4452378192.0
    return ca.Function("supply_M_eta", [eta], [out], ["eta"], ["out"])


def M_eta_dot():
    """time derivative of M_eta along eta_dot (eq:CoriolisInertial)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    psi_dot = eta_dot[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 9153600.0*psi_dot*t0*t1
    t3 = 4576800.0*psi_dot
    t4 = t3*t1*t1 - t3*t0*t0
    t5 = 34015680.0*psi_dot
    t6 = t0*t5
    t7 = t1*t5
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2
    out[0, 1] = t4
    out[0, 2] = t6
    out[1, 0] = t4
    out[1, 1] = -t2
    out[1, 2] = t7
    out[2, 0] = t6
    out[2, 1] = t7
    return ca.Function("supply_M_eta_dot", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def C_eta():
    """Fossen's inertial Coriolis matrix C_eta(eta, eta_dot) (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    x_dot = eta_dot[0]
    y_dot = eta_dot[1]
    psi_dot = eta_dot[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 4576800.0*psi_dot*t0*t1
    t3 = psi_dot*t1*t1
    t4 = psi_dot*t0*t0
    t5 = 6764400.0*u
    t6 = t1*t5
    t7 = 11341200.0*v
    t8 = -t7 + 34015680.0*psi_dot
    t9 = t0*t5
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2
    out[0, 1] = 6764400.0*t4 + 11341200.0*t3
    out[0, 2] = -t6 + t0*t8
    out[1, 0] = -11341200.0*t4 - 6764400.0*t3
    out[1, 1] = -t2
    out[1, 2] = t9 + t1*t8
    out[2, 0] = t6 + t0*t7
    out[2, 1] = -t9 + 11341200.0*t1*v
    return ca.Function("supply_C_eta", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def D_eta():
    """inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1 (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*t1
    t3 = t0*t0
    t4 = -177607.88*t0*t1
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 77071.05*t3 + 254678.93*t2
    out[0, 1] = t4
    out[0, 2] = 2034159.13*t1
    out[1, 0] = t4
    out[1, 1] = 77071.05*t2 + 254678.93*t3
    out[1, 2] = -2034159.13*t0
    out[2, 0] = 672584.87*t1
    out[2, 1] = -672584.87*t0
    out[2, 2] = 385007267.62
    return ca.Function("supply_D_eta", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def g_eta():
    """inertial restoring vector J^-T g = dP/deta (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(3, 1)
    return ca.Function("supply_g_eta", [eta], [out], ["eta"], ["out"])


def S_L_christoffel():
    """skew matrix from the Christoffel symbols of M_eta (eq:SlLagrangian)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    x_dot = eta_dot[0]
    y_dot = eta_dot[1]
    psi_dot = eta_dot[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 2288400.0*u
    t3 = -17007840.0*psi_dot + 2288400.0*v
    t4 = t1*t2 - t0*t3
    t5 = t0*t2 + t1*t3
    out = ca.SX.zeros(3, 3)
    out[0, 2] = t4
    out[1, 2] = -t5
    out[2, 0] = -t4
    out[2, 1] = t5
    return ca.Function("supply_S_L_christoffel", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def S_L_alt():
    """alternative skew matrix printed after eq:SlLagrangian (eq:SlLagrangian)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    x_dot = eta_dot[0]
    y_dot = eta_dot[1]
    psi_dot = eta_dot[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = t0*x_dot + t1*y_dot
    v = t0*y_dot - t1*x_dot
    t2 = 9052800.0*psi_dot
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = -11341200.0*v + 34015680.0*psi_dot
    t5 = 6764400.0*u
    t6 = 17007840.0*psi_dot
    t7 = t0*t6 + t1*t5
    t8 = t1*t6
    t9 = t0*t5
    t10 = -t4
    out = ca.SX.zeros(3, 3)
    out[0, 1] = t3
    out[0, 2] = -t7 + t0*t4
    out[1, 0] = -t3
    out[1, 2] = t9 - t8 + t1*t4
    out[2, 0] = t7 + t0*t10
    out[2, 1] = t8 - t9 + t1*t10
    return ca.Function("supply_S_L_alt", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def L():
    """interconnection-dissipation block L(eta, p) of the inertial pH model (eq:pH-inertial)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    u = 1.4783277156880138e-07*p_n1*ca.cos(psi) + 1.4783277156880138e-07*p_n2*ca.sin(psi)
    v = 6.894383850705578e-10*p_n3 - 9.024192461875964e-08*p_n1*ca.sin(psi) + 9.024192461875964e-08*p_n2*ca.cos(psi)
    r = 2.2986630320964362e-10*p_n3 - 6.894383850705578e-10*p_n1*ca.sin(psi) + 6.894383850705578e-10*p_n2*ca.cos(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*t1
    t3 = t0*t0
    t4 = -177607.88*t0*t1
    t5 = -11341200.0*v + 34015680.0*r
    t6 = 6764400.0*u
    t7 = t6 - 2034159.13
    t8 = p_n1*t0 + p_n2*t1
    t9 = p_n2*t0 - p_n1*t1
    t10 = t0*t9 + t1*t8
    t11 = t1*t9
    t12 = t0*t8
    t13 = -t6 - 672584.87
    t14 = -t5
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 77071.05*t3 + 254678.93*t2
    out[0, 1] = t4
    out[0, 2] = t10 + t0*t5 - t1*t7
    out[1, 0] = t4
    out[1, 1] = 77071.05*t2 + 254678.93*t3
    out[1, 2] = t11 - t12 + t0*t7 + t1*t5
    out[2, 0] = -t10 + t0*t14 - t1*t13
    out[2, 1] = t12 - t11 + t0*t13 + t1*t14
    out[2, 2] = 385007267.62
    return ca.Function("supply_L", [eta, p], [out], ["eta", "p"], ["out"])


def E():
    """E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    p_b1 = p_n1*ca.cos(psi) + p_n2*ca.sin(psi)
    p_b2 = p_n2*ca.cos(psi) - p_n1*ca.sin(psi)
    r = 2.2986630320964362e-10*p_n3 - 6.894383850705578e-10*p_n1*ca.sin(psi) + 6.894383850705578e-10*p_n2*ca.cos(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 4576800.0*r*t0*t1
    t3 = r*t1*t1
    t4 = r*t0*t0
    t5 = p_b1*t1
    t6 = -p_b2 - 34015680.0*r
    t7 = p_b1*t0
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t2
    out[0, 1] = 6764400.0*t3 + 11341200.0*t4
    out[0, 2] = -t5 + t0*t6
    out[1, 0] = -11341200.0*t3 - 6764400.0*t4
    out[1, 1] = t2
    out[1, 2] = t7 + t1*t6
    out[2, 0] = t5 + p_b2*t0
    out[2, 1] = -t7 + p_b2*t1
    return ca.Function("supply_E", [eta, p], [out], ["eta", "p"], ["out"])


def S_H():
    """skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    p_b1 = p_n1*ca.cos(psi) + p_n2*ca.sin(psi)
    p_b2 = p_n2*ca.cos(psi) - p_n1*ca.sin(psi)
    r = 2.2986630320964362e-10*p_n3 - 6.894383850705578e-10*p_n1*ca.sin(psi) + 6.894383850705578e-10*p_n2*ca.cos(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 9052800.0*r
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = p_b1*t1
    t5 = p_b2 + 17007840.0*r
    t6 = -t5
    t7 = p_b1*t0
    out = ca.SX.zeros(3, 3)
    out[0, 1] = t3
    out[0, 2] = -t4 + t0*t6
    out[1, 0] = -t3
    out[1, 2] = t7 + t1*t6
    out[2, 0] = t4 + t0*t5
    out[2, 1] = -t7 + t1*t5
    return ca.Function("supply_S_H", [eta, p], [out], ["eta", "p"], ["out"])


def D_H():
    """D^H = D_eta(eta, M_eta^-1 p) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*t1
    t3 = t0*t0
    t4 = -177607.88*t0*t1
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 77071.05*t3 + 254678.93*t2
    out[0, 1] = t4
    out[0, 2] = 2034159.13*t1
    out[1, 0] = t4
    out[1, 1] = 77071.05*t2 + 254678.93*t3
    out[1, 2] = -2034159.13*t0
    out[2, 0] = 672584.87*t1
    out[2, 1] = -672584.87*t0
    out[2, 2] = 385007267.62
    return ca.Function("supply_D_H", [eta, p], [out], ["eta", "p"], ["out"])


def H_body():
    """Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta) (eq:pH-body-Hamiltonian)."""
    eta = ca.SX.sym("eta", 3)
    p_b = ca.SX.sym("p_b", 3)
    p_b1 = p_b[0]
    p_b2 = p_b[1]
    p_b3 = p_b[2]
    u = 1.4783277156880138e-07*p_b1
    v = 6.894383850705578e-10*p_b3 + 9.024192461875964e-08*p_b2
    r = 6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_b3
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    return ca.Function("supply_H_body", [eta, p_b], [out], ["eta", "p_b"], ["out"])


def H_inertial():
    """Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta) (eq:pH-inertial-Hamiltonian)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    p_b1 = p_n1*ca.cos(psi) + p_n2*ca.sin(psi)
    p_b2 = p_n2*ca.cos(psi) - p_n1*ca.sin(psi)
    p_b3 = p_n3
    u = 1.4783277156880138e-07*p_n1*ca.cos(psi) + 1.4783277156880138e-07*p_n2*ca.sin(psi)
    v = 6.894383850705578e-10*p_n3 - 9.024192461875964e-08*p_n1*ca.sin(psi) + 9.024192461875964e-08*p_n2*ca.cos(psi)
    r = 2.2986630320964362e-10*p_n3 - 6.894383850705578e-10*p_n1*ca.sin(psi) + 6.894383850705578e-10*p_n2*ca.cos(psi)
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    return ca.Function("supply_H_inertial", [eta, p], [out], ["eta", "p"], ["out"])


def f_body():
    """vector field [eta_dot; p_b_dot] of the body pH model (eq:pH-body)."""
    eta = ca.SX.sym("eta", 3)
    p_b = ca.SX.sym("p_b", 3)
    tau = ca.SX.sym("tau", 3)
    psi = eta[2]
    p_b1 = p_b[0]
    p_b2 = p_b[1]
    p_b3 = p_b[2]
    tau1 = tau[0]
    tau2 = tau[1]
    tau3 = tau[2]
    u = 1.4783277156880138e-07*p_b1
    v = 6.894383850705578e-10*p_b3 + 9.024192461875964e-08*p_b2
    r = 6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_b3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    out = ca.SX.zeros(6, 1)
    out[0, 0] = t0*u - t1*v
    out[1, 0] = t0*v + t1*u
    out[2, 0] = r
    out[3, 0] = tau1 - 77071.05*u + p_b2*r
    out[4, 0] = tau2 - 254678.93*v - r*(p_b1 - 2034159.13)
    out[5, 0] = tau3 - 385007267.62*r - p_b2*u - v*(-p_b1 - 672584.87)
    return ca.Function("supply_f_body", [eta, p_b, tau], [out], ["eta", "p_b", "tau"], ["out"])


def f_inertial():
    """vector field [eta_dot; p_dot] of the inertial pH model (eq:pH-inertial)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    tau = ca.SX.sym("tau", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    tau1 = tau[0]
    tau2 = tau[1]
    tau3 = tau[2]
    u = 1.4783277156880138e-07*p_n1*ca.cos(psi) + 1.4783277156880138e-07*p_n2*ca.sin(psi)
    v = 6.894383850705578e-10*p_n3 - 9.024192461875964e-08*p_n1*ca.sin(psi) + 9.024192461875964e-08*p_n2*ca.cos(psi)
    r = 2.2986630320964362e-10*p_n3 - 6.894383850705578e-10*p_n1*ca.sin(psi) + 6.894383850705578e-10*p_n2*ca.cos(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    x_dot = t0*u - t1*v
    y_dot = t0*v + t1*u
    t2 = t1*t1
    t3 = t0*t0
    t4 = -11341200.0*v + 34015680.0*r
    t5 = 6764400.0*u
    t6 = t5 - 2034159.13
    t7 = p_n1*t0 + p_n2*t1
    t8 = p_n2*t0 - p_n1*t1
    t9 = t0*t8 + t1*t7
    t10 = t1*t8
    t11 = t0*t7
    t12 = -t5 - 672584.87
    t13 = -t4
    out = ca.SX.zeros(6, 1)
    out[0, 0] = x_dot
    out[1, 0] = y_dot
    out[2, 0] = r
    out[3, 0] = t0*tau1 - r*(t9 + t0*t4 - t1*t6) - t1*tau2 - x_dot*(77071.05*t3 + 254678.93*t2) + 177607.88*t0*t1*y_dot
    out[4, 0] = t0*tau2 + t1*tau1 - r*(t10 - t11 + t0*t6 + t1*t4) - y_dot*(77071.05*t2 + 254678.93*t3) + 177607.88*t0*t1*x_dot
    out[5, 0] = tau3 - 385007267.62*r + t7*v - t8*u - x_dot*(-t9 + t0*t13 - t1*t12) - y_dot*(t11 - t10 + t0*t12 + t1*t13)
    return ca.Function("supply_f_inertial", [eta, p, tau], [out], ["eta", "p", "tau"], ["out"])


def tau_body():
    """body-frame tracking law (Proposition 3, corrected: docs/errata.md E2) (eq:controlaw1)."""
    eta = ca.SX.sym("eta", 3)
    nu = ca.SX.sym("nu", 3)
    eta_d = ca.SX.sym("eta_d", 3)
    eta_d_dot = ca.SX.sym("eta_d_dot", 3)
    eta_d_ddot = ca.SX.sym("eta_d_ddot", 3)
    Lambda = ca.SX.sym("Lambda", 3, 3)
    Pi = ca.SX.sym("Pi", 3, 3)
    Kd = ca.SX.sym("Kd", 3, 3)
    x = eta[0]
    y = eta[1]
    psi = eta[2]
    u = nu[0]
    v = nu[1]
    r = nu[2]
    eta_d1 = eta_d[0]
    eta_d2 = eta_d[1]
    eta_d3 = eta_d[2]
    eta_d_dot1 = eta_d_dot[0]
    eta_d_dot2 = eta_d_dot[1]
    eta_d_dot3 = eta_d_dot[2]
    eta_d_ddot1 = eta_d_ddot[0]
    eta_d_ddot2 = eta_d_ddot[1]
    eta_d_ddot3 = eta_d_ddot[2]
    Lambda_11 = Lambda[0, 0]
    Lambda_12 = Lambda[0, 1]
    Lambda_13 = Lambda[0, 2]
    Lambda_21 = Lambda[1, 0]
    Lambda_22 = Lambda[1, 1]
    Lambda_23 = Lambda[1, 2]
    Lambda_31 = Lambda[2, 0]
    Lambda_32 = Lambda[2, 1]
    Lambda_33 = Lambda[2, 2]
    Pi_11 = Pi[0, 0]
    Pi_12 = Pi[0, 1]
    Pi_13 = Pi[0, 2]
    Pi_21 = Pi[1, 0]
    Pi_22 = Pi[1, 1]
    Pi_23 = Pi[1, 2]
    Pi_31 = Pi[2, 0]
    Pi_32 = Pi[2, 1]
    Pi_33 = Pi[2, 2]
    Kd_11 = Kd[0, 0]
    Kd_12 = Kd[0, 1]
    Kd_13 = Kd[0, 2]
    Kd_21 = Kd[1, 0]
    Kd_22 = Kd[1, 1]
    Kd_23 = Kd[1, 2]
    Kd_31 = Kd[2, 0]
    Kd_32 = Kd[2, 1]
    Kd_33 = Kd[2, 2]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*ca.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    eta_dot_m1 = t0*u - t1*v
    eta_dot_m2 = t0*v + t1*u
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = eta_dot_m2 - eta_d_dot2
    e_dot3 = r - eta_d_dot3
    t2 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t3 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t2 + t1*t3
    nu_r_dot2 = t0*t3 - nu_r1*r - t1*t2
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    p_m1 = 6764400.0*u
    p_m2 = -34015680.0*r + 11341200.0*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    tau_fb1 = t0*w_fb1 + t1*w_fb2
    tau_fb2 = t0*w_fb2 - t1*w_fb1
    t4 = u - nu_r1
    t5 = v - nu_r2
    t6 = r - v_ref3
    out = ca.SX.zeros(3, 1)
    out[0, 0] = tau_fb1 + 6764400.0*nu_r_dot1 + 77071.05*nu_r1 - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3
    out[1, 0] = tau_fb2 - 34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + v_ref3*(p_m1 - 2034159.13) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6
    out[2, 0] = w_fb3 - 34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.87) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6
    return ca.Function("supply_tau_body", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


def tau_inertial():
    """inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta (eq:controlaw1-inertial)."""
    eta = ca.SX.sym("eta", 3)
    nu = ca.SX.sym("nu", 3)
    eta_d = ca.SX.sym("eta_d", 3)
    eta_d_dot = ca.SX.sym("eta_d_dot", 3)
    eta_d_ddot = ca.SX.sym("eta_d_ddot", 3)
    Lambda = ca.SX.sym("Lambda", 3, 3)
    Pi = ca.SX.sym("Pi", 3, 3)
    Kd = ca.SX.sym("Kd", 3, 3)
    x = eta[0]
    y = eta[1]
    psi = eta[2]
    u = nu[0]
    v = nu[1]
    r = nu[2]
    eta_d1 = eta_d[0]
    eta_d2 = eta_d[1]
    eta_d3 = eta_d[2]
    eta_d_dot1 = eta_d_dot[0]
    eta_d_dot2 = eta_d_dot[1]
    eta_d_dot3 = eta_d_dot[2]
    eta_d_ddot1 = eta_d_ddot[0]
    eta_d_ddot2 = eta_d_ddot[1]
    eta_d_ddot3 = eta_d_ddot[2]
    Lambda_11 = Lambda[0, 0]
    Lambda_12 = Lambda[0, 1]
    Lambda_13 = Lambda[0, 2]
    Lambda_21 = Lambda[1, 0]
    Lambda_22 = Lambda[1, 1]
    Lambda_23 = Lambda[1, 2]
    Lambda_31 = Lambda[2, 0]
    Lambda_32 = Lambda[2, 1]
    Lambda_33 = Lambda[2, 2]
    Pi_11 = Pi[0, 0]
    Pi_12 = Pi[0, 1]
    Pi_13 = Pi[0, 2]
    Pi_21 = Pi[1, 0]
    Pi_22 = Pi[1, 1]
    Pi_23 = Pi[1, 2]
    Pi_31 = Pi[2, 0]
    Pi_32 = Pi[2, 1]
    Pi_33 = Pi[2, 2]
    Kd_11 = Kd[0, 0]
    Kd_12 = Kd[0, 1]
    Kd_13 = Kd[0, 2]
    Kd_21 = Kd[1, 0]
    Kd_22 = Kd[1, 1]
    Kd_23 = Kd[1, 2]
    Kd_31 = Kd[2, 0]
    Kd_32 = Kd[2, 1]
    Kd_33 = Kd[2, 2]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*ca.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    x_dot = t0*u - t1*v
    y_dot = t0*v + t1*u
    t2 = -x_dot
    e_dot1 = -eta_d_dot1 - t2
    t3 = -y_dot
    e_dot2 = -eta_d_dot2 - t3
    e_dot3 = r - eta_d_dot3
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
    nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    t6 = -11341200.0*v + 34015680.0*r
    t7 = -t2 - v_ref1
    t8 = -t3 - v_ref2
    t9 = r - v_ref3
    t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t12 = 6764400.0*u
    out = ca.SX.zeros(3, 1)
    out[0, 0] = 6764400.0*nu_r_dot1 + 77071.05*nu_r1 + t0*t10 + t1*t11 + t6*v_ref3
    out[1, 0] = -34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t0*t11 + v_ref3*(t12 - 2034159.13) - t1*t10
    out[2, 0] = -34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r2*(-t12 - 672584.87) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t6
    return ca.Function("supply_tau_inertial", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


def tau_body_integral():
    """body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md) (eq:controlaw1)."""
    eta = ca.SX.sym("eta", 3)
    nu = ca.SX.sym("nu", 3)
    eta_d = ca.SX.sym("eta_d", 3)
    eta_d_dot = ca.SX.sym("eta_d_dot", 3)
    eta_d_ddot = ca.SX.sym("eta_d_ddot", 3)
    z = ca.SX.sym("z", 3)
    Lambda = ca.SX.sym("Lambda", 3, 3)
    Pi = ca.SX.sym("Pi", 3, 3)
    Kd = ca.SX.sym("Kd", 3, 3)
    Ki = ca.SX.sym("Ki", 3, 3)
    x = eta[0]
    y = eta[1]
    psi = eta[2]
    u = nu[0]
    v = nu[1]
    r = nu[2]
    eta_d1 = eta_d[0]
    eta_d2 = eta_d[1]
    eta_d3 = eta_d[2]
    eta_d_dot1 = eta_d_dot[0]
    eta_d_dot2 = eta_d_dot[1]
    eta_d_dot3 = eta_d_dot[2]
    eta_d_ddot1 = eta_d_ddot[0]
    eta_d_ddot2 = eta_d_ddot[1]
    eta_d_ddot3 = eta_d_ddot[2]
    z1 = z[0]
    z2 = z[1]
    z3 = z[2]
    Lambda_11 = Lambda[0, 0]
    Lambda_12 = Lambda[0, 1]
    Lambda_13 = Lambda[0, 2]
    Lambda_21 = Lambda[1, 0]
    Lambda_22 = Lambda[1, 1]
    Lambda_23 = Lambda[1, 2]
    Lambda_31 = Lambda[2, 0]
    Lambda_32 = Lambda[2, 1]
    Lambda_33 = Lambda[2, 2]
    Pi_11 = Pi[0, 0]
    Pi_12 = Pi[0, 1]
    Pi_13 = Pi[0, 2]
    Pi_21 = Pi[1, 0]
    Pi_22 = Pi[1, 1]
    Pi_23 = Pi[1, 2]
    Pi_31 = Pi[2, 0]
    Pi_32 = Pi[2, 1]
    Pi_33 = Pi[2, 2]
    Kd_11 = Kd[0, 0]
    Kd_12 = Kd[0, 1]
    Kd_13 = Kd[0, 2]
    Kd_21 = Kd[1, 0]
    Kd_22 = Kd[1, 1]
    Kd_23 = Kd[1, 2]
    Kd_31 = Kd[2, 0]
    Kd_32 = Kd[2, 1]
    Kd_33 = Kd[2, 2]
    Ki_11 = Ki[0, 0]
    Ki_12 = Ki[0, 1]
    Ki_13 = Ki[0, 2]
    Ki_21 = Ki[1, 0]
    Ki_22 = Ki[1, 1]
    Ki_23 = Ki[1, 2]
    Ki_31 = Ki[2, 0]
    Ki_32 = Ki[2, 1]
    Ki_33 = Ki[2, 2]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*ca.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t2 = t1*v
    eta_dot_m1 = -t2 + t0*u
    t3 = t0*v + t1*u
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = t3 - eta_d_dot2
    e_dot3 = r - eta_d_dot3
    t4 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t5 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t4 + t1*t5
    nu_r_dot2 = t0*t5 - nu_r1*r - t1*t4
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    p_m1 = 6764400.0*u
    p_m2 = -34015680.0*r + 11341200.0*v
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    tau_fb1 = t0*w_fb1 + t1*w_fb2
    tau_fb2 = t0*w_fb2 - t1*w_fb1
    t6 = u - nu_r1
    t7 = v - nu_r2
    t8 = r - v_ref3
    t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
    t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
    tau = ca.SX.zeros(3, 1)
    z_dot = ca.SX.zeros(3, 1)
    tau[0, 0] = tau_fb1 + 6764400.0*nu_r_dot1 + 77071.05*nu_r1 - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10
    tau[1, 0] = tau_fb2 - 34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t1*t9 + v_ref3*(p_m1 - 2034159.13) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10
    tau[2, 0] = w_fb3 - 34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 672584.87) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3
    z_dot[0, 0] = -t2 - v_ref1 + t0*u
    z_dot[1, 0] = t3 - v_ref2
    z_dot[2, 0] = r - v_ref3
    return ca.Function("supply_tau_body_integral", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki], [tau, z_dot], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "z", "Lambda", "Pi", "Kd", "Ki"], ["tau", "z_dot"])


def tau_inertial_integral():
    """inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md) (eq:controlaw1-inertial)."""
    eta = ca.SX.sym("eta", 3)
    nu = ca.SX.sym("nu", 3)
    eta_d = ca.SX.sym("eta_d", 3)
    eta_d_dot = ca.SX.sym("eta_d_dot", 3)
    eta_d_ddot = ca.SX.sym("eta_d_ddot", 3)
    z = ca.SX.sym("z", 3)
    Lambda = ca.SX.sym("Lambda", 3, 3)
    Pi = ca.SX.sym("Pi", 3, 3)
    Kd = ca.SX.sym("Kd", 3, 3)
    Ki = ca.SX.sym("Ki", 3, 3)
    x = eta[0]
    y = eta[1]
    psi = eta[2]
    u = nu[0]
    v = nu[1]
    r = nu[2]
    eta_d1 = eta_d[0]
    eta_d2 = eta_d[1]
    eta_d3 = eta_d[2]
    eta_d_dot1 = eta_d_dot[0]
    eta_d_dot2 = eta_d_dot[1]
    eta_d_dot3 = eta_d_dot[2]
    eta_d_ddot1 = eta_d_ddot[0]
    eta_d_ddot2 = eta_d_ddot[1]
    eta_d_ddot3 = eta_d_ddot[2]
    z1 = z[0]
    z2 = z[1]
    z3 = z[2]
    Lambda_11 = Lambda[0, 0]
    Lambda_12 = Lambda[0, 1]
    Lambda_13 = Lambda[0, 2]
    Lambda_21 = Lambda[1, 0]
    Lambda_22 = Lambda[1, 1]
    Lambda_23 = Lambda[1, 2]
    Lambda_31 = Lambda[2, 0]
    Lambda_32 = Lambda[2, 1]
    Lambda_33 = Lambda[2, 2]
    Pi_11 = Pi[0, 0]
    Pi_12 = Pi[0, 1]
    Pi_13 = Pi[0, 2]
    Pi_21 = Pi[1, 0]
    Pi_22 = Pi[1, 1]
    Pi_23 = Pi[1, 2]
    Pi_31 = Pi[2, 0]
    Pi_32 = Pi[2, 1]
    Pi_33 = Pi[2, 2]
    Kd_11 = Kd[0, 0]
    Kd_12 = Kd[0, 1]
    Kd_13 = Kd[0, 2]
    Kd_21 = Kd[1, 0]
    Kd_22 = Kd[1, 1]
    Kd_23 = Kd[1, 2]
    Kd_31 = Kd[2, 0]
    Kd_32 = Kd[2, 1]
    Kd_33 = Kd[2, 2]
    Ki_11 = Ki[0, 0]
    Ki_12 = Ki[0, 1]
    Ki_13 = Ki[0, 2]
    Ki_21 = Ki[1, 0]
    Ki_22 = Ki[1, 1]
    Ki_23 = Ki[1, 2]
    Ki_31 = Ki[2, 0]
    Ki_32 = Ki[2, 1]
    Ki_33 = Ki[2, 2]
    e1 = x - eta_d1
    e2 = y - eta_d2
    e3 = psi - eta_d3 - 6.283185307179586*ca.floor(0.15915494309189535*(psi - eta_d3 + 3.141592653589793))
    v_ref1 = eta_d_dot1 - Lambda_11*e1 - Lambda_12*e2 - Lambda_13*e3
    v_ref2 = eta_d_dot2 - Lambda_21*e1 - Lambda_22*e2 - Lambda_23*e3
    v_ref3 = eta_d_dot3 - Lambda_31*e1 - Lambda_32*e2 - Lambda_33*e3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*v
    x_dot = -t2 + t0*u
    t3 = t0*v + t1*u
    t4 = -x_dot
    e_dot1 = -eta_d_dot1 - t4
    t5 = -t3
    e_dot2 = -eta_d_dot2 - t5
    e_dot3 = r - eta_d_dot3
    nu_r1 = t0*v_ref1 + t1*v_ref2
    nu_r2 = t0*v_ref2 - t1*v_ref1
    t6 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t7 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = nu_r2*r + t0*t6 + t1*t7
    nu_r_dot2 = t0*t7 - nu_r1*r - t1*t6
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    t8 = -11341200.0*v + 34015680.0*r
    t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
    t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
    t11 = -t4 - v_ref1
    t12 = -t5 - v_ref2
    t13 = -v_ref3
    t14 = r + t13
    t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t17 = 6764400.0*u
    tau = ca.SX.zeros(3, 1)
    z_dot = ca.SX.zeros(3, 1)
    tau[0, 0] = 6764400.0*nu_r_dot1 + 77071.05*nu_r1 + t0*t15 + t1*t16 + t8*v_ref3 - t0*t9 - t1*t10
    tau[1, 0] = -34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + t0*t16 + t1*t9 + v_ref3*(t17 - 2034159.13) - t0*t10 - t1*t15
    tau[2, 0] = -34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r2*(-t17 - 672584.87) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t8
    z_dot[0, 0] = -t2 - v_ref1 + t0*u
    z_dot[1, 0] = t3 - v_ref2
    z_dot[2, 0] = r + t13
    return ca.Function("supply_tau_inertial_integral", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki], [tau, z_dot], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "z", "Lambda", "Pi", "Kd", "Ki"], ["tau", "z_dot"])


def reference_step():
    """One step of the reference filter (Fossen 2021, ch. 12; MSS refModel; docs/codegen.md, "Reference filter").

    Inputs eta_d, eta_d_dot, eta_d_ddot (the state, (3, 1) each, {n}: m, rad and their rates), setpoint
    (3, 1) and dt (s, 0 < dt <= 13.50435823863351); outputs the new eta_d (its angles wrapped to [-pi, pi)),
    eta_d_dot, eta_d_ddot. Same arithmetic as ../c/supply.h supply_reference_step; the checks of dt are
    not part of the graph.
    """
    x = ca.SX.sym("eta_d", 3)
    v = ca.SX.sym("eta_d_dot", 3)
    a = ca.SX.sym("eta_d_ddot", 3)
    r = ca.SX.sym("setpoint", 3)
    dt = ca.SX.sym("dt")
    omega = (0.025, 0.025, 0.025)
    zeta = (1.0, 1.0, 1.0)
    vmax = (5.0, 5.0, 2.0)
    amax = (0.125, 0.125, 0.05)
    angular = (False, False, True)
    xs, vs, as_ = [], [], []
    for i in range(3):
        w = omega[i]
        k = 2.0 * zeta[i] + 1.0
        e = r[i] - x[i]
        if angular[i]:
            e = (r[i] - 6.283185307179586 * ca.floor((e + 3.141592653589793) * 0.15915494309189535)) - x[i]
        jerk = w * w * w * e - k * w * w * v[i] - k * w * a[i]
        lo = ca.fmax(-amax[i], -(vmax[i] + v[i]) / dt - a[i] / 2.0)
        hi = ca.fmin(amax[i], (vmax[i] - v[i]) / dt - a[i] / 2.0)
        a1 = ca.fmin(ca.fmax(a[i] + jerk * dt, lo), hi)
        jerk = (a1 - a[i]) / dt
        x1 = x[i] + (v[i] + (a[i] / 2.0 + jerk * dt / 6.0) * dt) * dt
        if angular[i]:
            x1 = x1 - 6.283185307179586 * ca.floor((x1 + 3.141592653589793) * 0.15915494309189535)  # wrapped to [-pi, pi)
        xs.append(x1)
        vs.append(v[i] + (a[i] + jerk * dt / 2.0) * dt)
        as_.append(a1)
    return ca.Function(
        "supply_reference_step",
        [x, v, a, r, dt],
        [ca.vertcat(*xs), ca.vertcat(*vs), ca.vertcat(*as_)],
        ["eta_d", "eta_d_dot", "eta_d_ddot", "setpoint", "dt"],
        ["eta_d_next", "eta_d_dot_next", "eta_d_ddot_next"],
    )


FUNCTIONS = (J, J_inv, mass_matrix, coriolis, damping, restoring, potential, M_eta, M_eta_dot, C_eta, D_eta, g_eta, S_L_christoffel, S_L_alt, L, E, S_H, D_H, H_body, H_inertial, f_body, f_inertial, tau_body, tau_inertial, tau_body_integral, tau_inertial_integral, reference_step)


def build():
    """Every function, by name."""
    return {f.__name__: f() for f in FUNCTIONS}


def save(directory):
    for name, fn in build().items():
        fn.save(os.path.join(directory, name + ".casadi"))


if __name__ == "__main__":
    save(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
