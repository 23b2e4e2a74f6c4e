"""supply: the generated functions as CasADi SX Functions (3 DOF).

GENERATED FILE, DO NOT EDIT. Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)

    import casadi as ca
    f = ca.Function.load("supply/casadi/tau_body.casadi")   # saved next to this script
    # or: from supply_casadi import build; f = build()["tau_body"]

reference_step is the reference filter's step (state and setpoint to the next state, see below).

Each Function is named supply_<name>; inputs are column vectors (3, 1) and the gains
Lambda, Pi, Kd are (3, 3) matrices; the output is dense. Units, frames and the paper's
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
    t0 = ca.sin(psi)
    t1 = ca.cos(psi)
    t2 = 9153600.0*psi_dot*t0*t1
    t3 = 4576800.0*psi_dot
    t4 = t3*t0*t0 - t3*t1*t1
    t5 = 34015680.0*psi_dot
    t6 = t1*t5
    t7 = t0*t5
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
    t2 = t1*t1
    t3 = 11341200.0*psi_dot
    t4 = t0*t0
    t5 = -t2*t3 - t3*t4
    t6 = t0*t1
    t7 = 6764400.0*psi_dot
    t8 = t2*t7 + t4*t7
    t9 = t5*t6 + t6*t8
    t10 = 6764400.0*u
    t11 = t1*t10
    t12 = 34015680.0*psi_dot
    t13 = 11341200.0*v
    t14 = t12 - t13
    t15 = t0*t10
    t16 = 34015680.0*psi_dot
    t17 = t13 - t12 + t16*t2 + t16*t4
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t9
    out[0, 1] = t4*t8 - t2*t5
    out[0, 2] = -t11 + t0*t14
    out[1, 0] = t4*t5 - t2*t8
    out[1, 1] = t9
    out[1, 2] = t15 + t1*t14
    out[2, 0] = t11 + t0*t17
    out[2, 1] = -t15 + t1*t17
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
    t0 = ca.sin(psi)
    t1 = ca.cos(psi)
    t2 = -4576800.0*t1*t1 + 4576800.0*t0*t0
    t3 = 0.5*t2
    t4 = 17007840.0*psi_dot
    t5 = 4576800.0*t0*t1
    t6 = t1*t4 + t5*x_dot
    t7 = t0*t4
    t8 = t5*y_dot
    t9 = -t2
    out = ca.SX.zeros(3, 3)
    out[0, 2] = t6 + t3*y_dot
    out[1, 2] = t7 - t8 + t3*x_dot
    out[2, 0] = -t6 + 0.5*t9*y_dot
    out[2, 1] = t8 - t7 + 0.5*t9*x_dot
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
    t0 = ca.cos(psi)
    t1 = p_n1*t0
    t2 = ca.sin(psi)
    t3 = p_n2*t2
    u = 1.4783277156880138e-07*t1 + 1.4783277156880138e-07*t3
    t4 = p_n1*t2
    t5 = p_n2*t0
    v = -9.024192461875964e-08*t4 + 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t5
    r = -6.894383850705578e-10*t4 + 6.894383850705578e-10*t5 + 2.2986630320964362e-10*p_n3
    t6 = t2*t2
    t7 = t0*t0
    t8 = -177607.88*t0*t2
    t9 = -11341200.0*v + 34015680.0*r
    t10 = 6764400.0*u
    t11 = t10 - 2034159.13
    t12 = t1 + t3
    t13 = -t4 + p_n2*t0
    t14 = t0*t13 + t12*t2
    t15 = t13*t2
    t16 = t0*t12
    t17 = -t10 - 672584.87
    t18 = -t9
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 77071.05*t7 + 254678.93*t6
    out[0, 1] = t8
    out[0, 2] = t14 + t0*t9 - t11*t2
    out[1, 0] = t8
    out[1, 1] = 77071.05*t6 + 254678.93*t7
    out[1, 2] = t15 - t16 + t0*t11 + t2*t9
    out[2, 0] = -t14 + t0*t18 - t17*t2
    out[2, 1] = t16 - t15 + t0*t17 + t18*t2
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
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = 1.4783277156880138e-07*p_n1*t0 + 1.4783277156880138e-07*p_n2*t1
    t2 = p_n1*t1
    t3 = p_n2*t0
    v = -9.024192461875964e-08*t2 + 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t3
    r = -6.894383850705578e-10*t2 + 6.894383850705578e-10*t3 + 2.2986630320964362e-10*p_n3
    t4 = t0*u
    t5 = t1*u
    t6 = t0*t1
    t7 = t1*t1
    t8 = 11341200.0*r
    t9 = t0*t0
    t10 = -t7*t8 - t8*t9
    t11 = 6764400.0*r
    t12 = t11*t7 + t11*t9
    t13 = t10*t6 + t12*t6 + 9153600.0*r*t6
    t14 = -4576800.0*r*t9 + 4576800.0*r*t7
    t15 = 34015680.0*r
    t16 = t0*t15
    t17 = 6764400.0*t5
    t18 = 34015680.0*r
    t19 = 11341200.0*v
    t20 = t18 - t19
    t21 = t1*t15
    t22 = 6764400.0*t4
    t23 = t19 - t18 + t15*t7 + t15*t9
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t13
    out[0, 1] = -t14 + t12*t9 - t10*t7
    out[0, 2] = -t16 - t17 + t0*t20
    out[1, 0] = -t14 + t10*t9 - t12*t7
    out[1, 1] = t13
    out[1, 2] = t22 - t21 + t1*t20
    out[2, 0] = t17 - t16 + t0*t23
    out[2, 1] = -t21 - t22 + t1*t23
    return ca.Function("supply_E", [eta, p], [out], ["eta", "p"], ["out"])


def S_H():
    """skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = 1.4783277156880138e-07*p_n1*t0 + 1.4783277156880138e-07*p_n2*t1
    t2 = p_n1*t1
    t3 = p_n2*t0
    v = -9.024192461875964e-08*t2 + 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t3
    r = -6.894383850705578e-10*t2 + 6.894383850705578e-10*t3 + 2.2986630320964362e-10*p_n3
    t4 = t0*u
    t5 = t1*u
    t6 = t0*t1
    t7 = t1*t1
    t8 = 11341200.0*r
    t9 = t0*t0
    t10 = -t7*t8 - t8*t9
    t11 = 6764400.0*r
    t12 = t11*t7 + t11*t9
    t13 = t10*t6 + t12*t6 + 4576800.0*r*t6
    t14 = -2288400.0*r*t9 + 2288400.0*r*t7
    t15 = 17007840.0*r
    t16 = t0*t15
    t17 = 6764400.0*t5
    t18 = 34015680.0*r
    t19 = 11341200.0*v
    t20 = t18 - t19
    t21 = t1*t15
    t22 = 6764400.0*t4
    t23 = 34015680.0*r
    t24 = t19 - t18 + t23*t7 + t23*t9
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t13
    out[0, 1] = -t14 + t12*t9 - t10*t7
    out[0, 2] = -t16 - t17 + t0*t20
    out[1, 0] = -t14 + t10*t9 - t12*t7
    out[1, 1] = t13
    out[1, 2] = t22 - t21 + t1*t20
    out[2, 0] = t17 - t16 + t0*t24
    out[2, 1] = -t21 - t22 + t1*t24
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
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 7.391638578440069e-08*p_b1*p_b1 + 0.5*p_b2*(6.894383850705578e-10*p_b3 + 9.024192461875964e-08*p_b2) + 0.5*p_b3*(6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_b3)
    return ca.Function("supply_H_body", [eta, p_b], [out], ["eta", "p_b"], ["out"])


def H_inertial():
    """Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta) (eq:pH-inertial-Hamiltonian)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    p_b1 = p_n1*t0 + p_n2*t1
    p_b2 = p_n2*t0 - p_n1*t1
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 7.391638578440069e-08*p_b1*p_b1 + 0.5*p_b2*(6.894383850705578e-10*p_n3 + 9.024192461875964e-08*p_b2) + 0.5*p_n3*(6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_n3)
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
    t0 = 1.4783277156880138e-07*p_b1
    t1 = 6.894383850705578e-10*p_b3 + 9.024192461875964e-08*p_b2
    t2 = 6.894383850705578e-10*p_b2 + 2.2986630320964362e-10*p_b3
    t3 = ca.cos(psi)
    t4 = ca.sin(psi)
    t5 = -11341200.0*t1 + 34015680.0*t2
    t6 = 6764400.0*t0
    out = ca.SX.zeros(6, 1)
    out[0, 0] = t0*t3 - t1*t4
    out[1, 0] = t0*t4 + t1*t3
    out[2, 0] = t2
    out[3, 0] = tau1 - 0.011393626929217669*p_b1 - t2*t5
    out[4, 0] = tau2 - 0.022982716803046362*p_b2 - 0.00017558543021069765*p_b3 - t2*(t6 - 2034159.13)
    out[5, 0] = tau3 - 0.08850019731665533*p_b3 - 0.26543878882836086*p_b2 + t0*t5 - t1*(-t6 - 672584.87)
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
    t0 = ca.cos(psi)
    t1 = p_n1*t0
    t2 = ca.sin(psi)
    t3 = p_n2*t2
    u = 1.4783277156880138e-07*t1 + 1.4783277156880138e-07*t3
    t4 = p_n1*t2
    t5 = p_n2*t0
    v = -9.024192461875964e-08*t4 + 6.894383850705578e-10*p_n3 + 9.024192461875964e-08*t5
    r = -6.894383850705578e-10*t4 + 6.894383850705578e-10*t5 + 2.2986630320964362e-10*p_n3
    x_dot = t0*u - t2*v
    y_dot = t0*v + t2*u
    t6 = t2*t2
    t7 = t0*t0
    t8 = -11341200.0*v + 34015680.0*r
    t9 = 6764400.0*u
    t10 = t9 - 2034159.13
    t11 = t1 + t3
    t12 = -t4 + p_n2*t0
    t13 = t0*t12 + t11*t2
    t14 = t12*t2
    t15 = t0*t11
    t16 = -t9 - 672584.87
    t17 = -t8
    out = ca.SX.zeros(6, 1)
    out[0, 0] = x_dot
    out[1, 0] = y_dot
    out[2, 0] = r
    out[3, 0] = t0*tau1 - r*(t13 + t0*t8 - t10*t2) - t2*tau2 - x_dot*(77071.05*t7 + 254678.93*t6) + 177607.88*t0*t2*y_dot
    out[4, 0] = t0*tau2 + t2*tau1 - r*(t14 - t15 + t0*t10 + t2*t8) - y_dot*(77071.05*t6 + 254678.93*t7) + 177607.88*t0*t2*x_dot
    out[5, 0] = tau3 - 385007267.62*r + t11*v - t12*u - x_dot*(-t13 + t0*t17 - t16*t2) - y_dot*(t15 - t14 + t0*t16 + t17*t2)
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
    t1 = t0*v_ref1
    t2 = ca.sin(psi)
    t3 = t2*v_ref2
    nu_r1 = t1 + t3
    t4 = t2*v_ref1
    nu_r2 = -t4 + t0*v_ref2
    eta_dot_m1 = t0*u - t2*v
    eta_dot_m2 = t0*v + t2*u
    e_dot1 = eta_dot_m1 - eta_d_dot1
    e_dot2 = eta_dot_m2 - eta_d_dot2
    e_dot3 = r - eta_d_dot3
    t5 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t6 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    nu_r_dot1 = t0*t5 + t2*t6 - r*t4 + r*t0*v_ref2
    nu_r_dot2 = t0*t6 - r*t1 - r*t3 - t2*t5
    nu_r_dot3 = eta_d_ddot3 - Lambda_31*e_dot1 - Lambda_32*e_dot2 - Lambda_33*e_dot3
    t7 = u - nu_r1
    t8 = v - nu_r2
    t9 = r - v_ref3
    t10 = -11341200.0*v + 34015680.0*r
    t11 = 6764400.0*u
    out = ca.SX.zeros(3, 1)
    out[0, 0] = 6764400.0*nu_r_dot1 + 77071.05*nu_r1 + e1*(-Pi_11*t0 - Pi_21*t2) + e2*(-Pi_12*t0 - Pi_22*t2) + e3*(-Pi_13*t0 - Pi_23*t2) + t10*v_ref3 - Kd_11*t7 - Kd_12*t8 - Kd_13*t9
    out[1, 0] = -34015680.0*nu_r_dot3 + 11341200.0*nu_r_dot2 + 254678.93*nu_r2 + e1*(Pi_11*t2 - Pi_21*t0) + e2*(Pi_12*t2 - Pi_22*t0) + e3*(Pi_13*t2 - Pi_23*t0) + v_ref3*(t11 - 2034159.13) - Kd_21*t7 - Kd_22*t8 - Kd_23*t9
    out[2, 0] = -34015680.0*nu_r_dot2 + 4452378192.0*nu_r_dot3 + 385007267.62*v_ref3 + nu_r2*(-t11 - 672584.87) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - nu_r1*t10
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
    t1 = t0*u
    t2 = ca.sin(psi)
    x_dot = t1 - t2*v
    t3 = t2*u
    y_dot = t3 + t0*v
    t4 = -x_dot
    e_dot1 = -eta_d_dot1 - t4
    t5 = -y_dot
    e_dot2 = -eta_d_dot2 - t5
    e_dot3 = r - eta_d_dot3
    t6 = -t4 - v_ref1
    t7 = -t5 - v_ref2
    t8 = r - v_ref3
    t9 = t0*t2
    t10 = 9153600.0*r*t9
    t11 = t2*t2
    t12 = 4576800.0*r
    t13 = t0*t0
    t14 = t11*t12 - t12*t13
    t15 = Lambda_31*e_dot1
    t16 = Lambda_32*e_dot2
    t17 = Lambda_33*e_dot3
    t18 = -34015680.0*t15 - 34015680.0*t16 - 34015680.0*t17 + 34015680.0*eta_d_ddot3
    t19 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t20 = 4576800.0*t9
    t21 = 34015680.0*r
    t22 = t2*t21
    t23 = 6764400.0*t1
    t24 = 34015680.0*r
    t25 = 11341200.0*v
    t26 = t24 - t25
    t27 = 6764400.0*t11
    t28 = 11341200.0*t13
    t29 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    t30 = 11341200.0*t11
    t31 = -r*t28 - r*t30
    t32 = 6764400.0*t13
    t33 = r*t27 + r*t32
    t34 = t10 + t31*t9 + t33*t9
    t35 = t14 + 177607.88*t9
    t36 = t14*v_ref1 + t29*(t27 + t28) + v_ref1*(-t35 + t13*t31 - t11*t33) + v_ref2*(t34 + 77071.05*t11 + 254678.93*t13) + v_ref3*(t23 - t22 - 2034159.13*t0 + t2*t26) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - t0*t18 - t10*v_ref2 - t19*t20 + 34015680.0*r*t2*v_ref3
    t37 = t0*t21
    t38 = 6764400.0*t3
    t39 = t10*v_ref1 + t14*v_ref2 + t18*t2 + t19*(t30 + t32) + t37*v_ref3 + v_ref1*(-t34 + 77071.05*t13 + 254678.93*t11) + v_ref2*(-t35 + t13*t33 - t11*t31) + v_ref3*(-t37 - t38 + 2034159.13*t2 + t0*t26) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - t20*t29
    t40 = t25 - t24 + t11*t21 + t13*t21
    out = ca.SX.zeros(3, 1)
    out[0, 0] = t0*t39 + t2*t36
    out[1, 0] = t0*t36 - t2*t39
    out[2, 0] = -4452378192.0*t15 - 4452378192.0*t16 - 4452378192.0*t17 + 4452378192.0*eta_d_ddot3 + 385007267.62*v_ref3 + v_ref1*(t38 - t37 + 672584.87*t2 + t0*t40) + v_ref2*(-t22 - t23 - 672584.87*t0 + t2*t40) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - 34015680.0*t0*t29 + 34015680.0*t19*t2 + 34015680.0*r*t0*v_ref1 + 34015680.0*r*t2*v_ref2
    return ca.Function("supply_tau_inertial", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


def reference_step():
    """One step of the reference filter (Fossen 2021, ch. 12; MSS refModel; docs/codegen.md, "Reference filter").

    Inputs eta_d, eta_d_dot, eta_d_ddot (the state, (3, 1) each, {n}: m, rad and their rates), setpoint
    (3, 1) and dt (s, 0 < dt <= 13.504358238633506); outputs the new eta_d, eta_d_dot, eta_d_ddot. Same
    arithmetic as ../c/supply.h supply_reference_step; the checks of dt are not part of the graph.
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
            e = e - 6.283185307179586 * ca.floor((e + 3.141592653589793) * 0.15915494309189535)
        jerk = w * w * w * e - k * w * w * v[i] - k * w * a[i]
        lo = ca.fmax(-amax[i], -(vmax[i] + v[i]) / dt - a[i] / 2.0)
        hi = ca.fmin(amax[i], (vmax[i] - v[i]) / dt - a[i] / 2.0)
        a1 = ca.fmin(ca.fmax(a[i] + jerk * dt, lo), hi)
        jerk = (a1 - a[i]) / dt
        xs.append(x[i] + (v[i] + (a[i] / 2.0 + jerk * dt / 6.0) * dt) * dt)
        vs.append(v[i] + (a[i] + jerk * dt / 2.0) * dt)
        as_.append(a1)
    return ca.Function(
        "supply_reference_step",
        [x, v, a, r, dt],
        [ca.vertcat(*xs), ca.vertcat(*vs), ca.vertcat(*as_)],
        ["eta_d", "eta_d_dot", "eta_d_ddot", "setpoint", "dt"],
        ["eta_d_next", "eta_d_dot_next", "eta_d_ddot_next"],
    )


FUNCTIONS = (J, J_inv, mass_matrix, coriolis, damping, restoring, potential, M_eta, M_eta_dot, C_eta, D_eta, g_eta, S_L_christoffel, S_L_alt, L, E, S_H, D_H, H_body, H_inertial, f_body, f_inertial, tau_body, tau_inertial, reference_step)


def build():
    """Every function, by name."""
    return {f.__name__: f() for f in FUNCTIONS}


def save(directory):
    for name, fn in build().items():
        fn.save(os.path.join(directory, name + ".casadi"))


if __name__ == "__main__":
    save(sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__)))
