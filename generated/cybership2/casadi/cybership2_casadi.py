"""cybership2: the generated functions as CasADi SX Functions (3 DOF).

GENERATED FILE, DO NOT EDIT. Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)

    import casadi as ca
    f = ca.Function.load("cybership2/casadi/tau_body.casadi")   # saved next to this script
    # or: from cybership2_casadi import build; f = build()["tau_body"]

reference_step is the reference filter's step (state and setpoint to the next state, see below).

Each Function is named cybership2_<name>; inputs are column vectors (3, 1) and the gains
Lambda, Pi, Kd (and Ki) are (3, 3) matrices; the outputs are dense (the laws with integral action
have two, tau and z_dot). Units, frames and the paper's
equations: see ../c/cybership2.h and ../c/cybership2_analysis.h. The singular-pitch and non-finite checks of the C and Python
code are not part of a CasADi graph: keep |theta| < 90 deg.

    python cybership2_casadi.py [DIR]    saves every function to DIR/<name>.casadi (default: this folder)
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
    return ca.Function("cybership2_J", [eta], [out], ["eta"], ["out"])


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
    return ca.Function("cybership2_J_inv", [eta], [out], ["eta"], ["out"])


def mass_matrix():
    """total inertia M = M_RB + M_A (a constant) (eq:FossenmodelLagrange)."""
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 25.8
    out[1, 1] = 33.8
    out[1, 2] = 1.0948
    out[2, 1] = 1.0948
    out[2, 2] = 2.7599998
    return ca.Function("cybership2_mass_matrix", [], [out], [], ["out"])


def coriolis():
    """Coriolis-centripetal matrix C(nu), skew-symmetric (eq:Coriolis-centripetal-Body)."""
    nu = ca.SX.sym("nu", 3)
    u = nu[0]
    v = nu[1]
    r = nu[2]
    t0 = 33.8*v + 1.0948*r
    t1 = 25.8*u
    out = ca.SX.zeros(3, 3)
    out[0, 2] = -t0
    out[1, 2] = t1
    out[2, 0] = t0
    out[2, 1] = -t1
    return ca.Function("cybership2_coriolis", [nu], [out], ["nu"], ["out"])


def damping():
    """hydrodynamic damping matrix D(nu) (eq:FossenmodelLagrange)."""
    nu = ca.SX.sym("nu", 3)
    u = nu[0]
    v = nu[1]
    r = nu[2]
    t0 = ca.fabs(r)
    t1 = ca.fabs(v)
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    out[1, 1] = 0.805*t0 + 36.47287*t1 + 0.88965
    out[1, 2] = 3.45*t0 + 0.845*t1 + 7.25
    out[2, 1] = -3.95645*t1 - 0.13*t0 - 0.0313
    out[2, 2] = 0.08*t1 + 0.75*t0 + 1.9
    return ca.Function("cybership2_damping", [nu], [out], ["nu"], ["out"])


def restoring():
    """restoring forces and moments g(eta) (eq:FossenmodelLagrange)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(3, 1)
    return ca.Function("cybership2_restoring", [eta], [out], ["eta"], ["out"])


def potential():
    """potential energy P(eta) of gravity and buoyancy (assumptionDonaire)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(1, 1)
    return ca.Function("cybership2_potential", [eta], [out], ["eta"], ["out"])


def M_eta():
    """inertial-frame inertia M_eta = J^-T M J^-1 (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    psi = eta[2]
    t0 = ca.sin(psi)
    t1 = t0*t0
    t2 = ca.cos(psi)
    t3 = t2*t2
    t4 = -8.0*t0*t2
    t5 = -1.0948*t0
    t6 = 1.0948*t2
    out = ca.SX.zeros(3, 3)
    out[0, 0] = 25.8*t3 + 33.8*t1
    out[0, 1] = t4
    out[0, 2] = t5
    out[1, 0] = t4
    out[1, 1] = 25.8*t1 + 33.8*t3
    out[1, 2] = t6
    out[2, 0] = t5
    out[2, 1] = t6
    out[2, 2] = 2.7599998
    return ca.Function("cybership2_M_eta", [eta], [out], ["eta"], ["out"])


def M_eta_dot():
    """time derivative of M_eta along eta_dot (eq:CoriolisInertial)."""
    eta = ca.SX.sym("eta", 3)
    eta_dot = ca.SX.sym("eta_dot", 3)
    psi = eta[2]
    psi_dot = eta_dot[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 16.0*psi_dot*t0*t1
    t3 = 8.0*psi_dot
    t4 = t3*t1*t1 - t3*t0*t0
    t5 = 1.0948*psi_dot
    t6 = -t0*t5
    t7 = -t1*t5
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2
    out[0, 1] = t4
    out[0, 2] = t6
    out[1, 0] = t4
    out[1, 1] = -t2
    out[1, 2] = t7
    out[2, 0] = t6
    out[2, 1] = t7
    return ca.Function("cybership2_M_eta_dot", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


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
    t2 = 8.0*psi_dot*t0*t1
    t3 = psi_dot*t1*t1
    t4 = psi_dot*t0*t0
    t5 = 25.8*u
    t6 = t1*t5
    t7 = 33.8*v
    t8 = -t7 - 1.0948*psi_dot
    t9 = t0*t5
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2
    out[0, 1] = 25.8*t4 + 33.8*t3
    out[0, 2] = -t6 + t0*t8
    out[1, 0] = -33.8*t4 - 25.8*t3
    out[1, 1] = -t2
    out[1, 2] = t9 + t1*t8
    out[2, 0] = t6 + t0*t7
    out[2, 1] = -t9 + 33.8*t1*v
    return ca.Function("cybership2_C_eta", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def D_eta():
    """inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1 (eq:matricesequations-inertial)."""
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
    t3 = ca.fabs(psi_dot)
    t4 = ca.fabs(v)
    t5 = 0.805*t3 + 36.47287*t4 + 0.88965
    t6 = t0*t0
    t7 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t8 = t0*t1
    t9 = t7*t8 - t5*t8
    t10 = 3.45*t3 + 0.845*t4 + 7.25
    t11 = -3.95645*t4 - 0.13*t3 - 0.0313
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2*t5 + t6*t7
    out[0, 1] = t9
    out[0, 2] = -t1*t10
    out[1, 0] = t9
    out[1, 1] = t2*t7 + t5*t6
    out[1, 2] = t0*t10
    out[2, 0] = -t1*t11
    out[2, 1] = t0*t11
    out[2, 2] = 0.08*t4 + 0.75*t3 + 1.9
    return ca.Function("cybership2_D_eta", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def g_eta():
    """inertial restoring vector J^-T g = dP/deta (eq:matricesequations-inertial)."""
    eta = ca.SX.sym("eta", 3)
    out = ca.SX.zeros(3, 1)
    return ca.Function("cybership2_g_eta", [eta], [out], ["eta"], ["out"])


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
    t2 = 4.0*u
    t3 = 4.0*v + 0.5474*psi_dot
    t4 = t1*t2 - t0*t3
    t5 = t0*t2 + t1*t3
    out = ca.SX.zeros(3, 3)
    out[0, 2] = t4
    out[1, 2] = -t5
    out[2, 0] = -t4
    out[2, 1] = t5
    return ca.Function("cybership2_S_L_christoffel", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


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
    t2 = 29.8*psi_dot
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = 0.5474*psi_dot
    t5 = t0*t4
    t6 = 25.8*u
    t7 = t1*t6
    t8 = 33.8*v + 1.0948*psi_dot
    t9 = -t8
    t10 = t0*t6 + t1*t4
    out = ca.SX.zeros(3, 3)
    out[0, 1] = t3
    out[0, 2] = t5 - t7 + t0*t9
    out[1, 0] = -t3
    out[1, 2] = t10 + t1*t9
    out[2, 0] = t7 - t5 + t0*t8
    out[2, 1] = -t10 + t1*t8
    return ca.Function("cybership2_S_L_alt", [eta, eta_dot], [out], ["eta", "eta_dot"], ["out"])


def L():
    """interconnection-dissipation block L(eta, p) of the inertial pH model (eq:pH-inertial)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    u = 0.03875968992248062*p_n1*ca.cos(psi) + 0.03875968992248062*p_n2*ca.sin(psi)
    v = -0.011888446729934502*p_n3 - 0.029970871937276104*p_n1*ca.sin(psi) + 0.029970871937276104*p_n2*ca.cos(psi)
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*t1
    t3 = ca.fabs(r)
    t4 = ca.fabs(v)
    t5 = 0.805*t3 + 36.47287*t4 + 0.88965
    t6 = t0*t0
    t7 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t8 = t0*t1
    t9 = t7*t8 - t5*t8
    t10 = 33.8*v + 1.0948*r
    t11 = -t10
    t12 = 25.8*u
    t13 = t12 + 3.45*t3 + 0.845*t4 + 7.25
    t14 = p_n1*t0 + p_n2*t1
    t15 = p_n2*t0 - p_n1*t1
    t16 = t0*t15 + t1*t14
    t17 = t1*t15
    t18 = t0*t14
    t19 = -t12 - 3.95645*t4 - 0.13*t3 - 0.0313
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2*t5 + t6*t7
    out[0, 1] = t9
    out[0, 2] = t16 + t0*t11 - t1*t13
    out[1, 0] = t9
    out[1, 1] = t2*t7 + t5*t6
    out[1, 2] = t17 - t18 + t0*t13 + t1*t11
    out[2, 0] = -t16 + t0*t10 - t1*t19
    out[2, 1] = t18 - t17 + t0*t19 + t1*t10
    out[2, 2] = 0.08*t4 + 0.75*t3 + 1.9
    return ca.Function("cybership2_L", [eta, p], [out], ["eta", "p"], ["out"])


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
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 8.0*r*t0*t1
    t3 = r*t1*t1
    t4 = r*t0*t0
    t5 = p_b1*t1
    t6 = -p_b2 + 1.0948*r
    t7 = p_b1*t0
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t2
    out[0, 1] = 25.8*t3 + 33.8*t4
    out[0, 2] = -t5 + t0*t6
    out[1, 0] = -33.8*t3 - 25.8*t4
    out[1, 1] = t2
    out[1, 2] = t7 + t1*t6
    out[2, 0] = t5 + p_b2*t0
    out[2, 1] = -t7 + p_b2*t1
    return ca.Function("cybership2_E", [eta, p], [out], ["eta", "p"], ["out"])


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
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = 29.8*r
    t3 = t2*t0*t0 + t2*t1*t1
    t4 = p_b1*t1
    t5 = p_b2 - 0.5474*r
    t6 = -t5
    t7 = p_b1*t0
    out = ca.SX.zeros(3, 3)
    out[0, 1] = t3
    out[0, 2] = -t4 + t0*t6
    out[1, 0] = -t3
    out[1, 2] = t7 + t1*t6
    out[2, 0] = t4 + t0*t5
    out[2, 1] = -t7 + t1*t5
    return ca.Function("cybership2_S_H", [eta, p], [out], ["eta", "p"], ["out"])


def D_H():
    """D^H = D_eta(eta, M_eta^-1 p) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    u = 0.03875968992248062*p_n1*ca.cos(psi) + 0.03875968992248062*p_n2*ca.sin(psi)
    v = -0.011888446729934502*p_n3 - 0.029970871937276104*p_n1*ca.sin(psi) + 0.029970871937276104*p_n2*ca.cos(psi)
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = t1*t1
    t3 = ca.fabs(r)
    t4 = ca.fabs(v)
    t5 = 0.805*t3 + 36.47287*t4 + 0.88965
    t6 = t0*t0
    t7 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t8 = t0*t1
    t9 = t7*t8 - t5*t8
    t10 = 3.45*t3 + 0.845*t4 + 7.25
    t11 = -3.95645*t4 - 0.13*t3 - 0.0313
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t2*t5 + t6*t7
    out[0, 1] = t9
    out[0, 2] = -t1*t10
    out[1, 0] = t9
    out[1, 1] = t2*t7 + t5*t6
    out[1, 2] = t0*t10
    out[2, 0] = -t1*t11
    out[2, 1] = t0*t11
    out[2, 2] = 0.08*t4 + 0.75*t3 + 1.9
    return ca.Function("cybership2_D_H", [eta, p], [out], ["eta", "p"], ["out"])


def H_body():
    """Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta) (eq:pH-body-Hamiltonian)."""
    eta = ca.SX.sym("eta", 3)
    p_b = ca.SX.sym("p_b", 3)
    p_b1 = p_b[0]
    p_b2 = p_b[1]
    p_b3 = p_b[2]
    u = 0.03875968992248062*p_b1
    v = -0.011888446729934502*p_b3 + 0.029970871937276104*p_b2
    r = -0.011888446729934502*p_b2 + 0.3670346177126289*p_b3
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    return ca.Function("cybership2_H_body", [eta, p_b], [out], ["eta", "p_b"], ["out"])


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
    u = 0.03875968992248062*p_n1*ca.cos(psi) + 0.03875968992248062*p_n2*ca.sin(psi)
    v = -0.011888446729934502*p_n3 - 0.029970871937276104*p_n1*ca.sin(psi) + 0.029970871937276104*p_n2*ca.cos(psi)
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 0.5*p_b1*u + 0.5*p_b2*v + 0.5*p_b3*r
    return ca.Function("cybership2_H_inertial", [eta, p], [out], ["eta", "p"], ["out"])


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
    u = 0.03875968992248062*p_b1
    v = -0.011888446729934502*p_b3 + 0.029970871937276104*p_b2
    r = -0.011888446729934502*p_b2 + 0.3670346177126289*p_b3
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    t2 = ca.fabs(r)
    t3 = ca.fabs(v)
    out = ca.SX.zeros(6, 1)
    out[0, 0] = t0*u - t1*v
    out[1, 0] = t0*v + t1*u
    out[2, 0] = r
    out[3, 0] = tau1 + p_b2*r - u*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253)
    out[4, 0] = tau2 - r*(p_b1 + 3.45*t2 + 0.845*t3 + 7.25) - v*(0.805*t2 + 36.47287*t3 + 0.88965)
    out[5, 0] = tau3 - p_b2*u - r*(0.08*t3 + 0.75*t2 + 1.9) - v*(-p_b1 - 3.95645*t3 - 0.13*t2 - 0.0313)
    return ca.Function("cybership2_f_body", [eta, p_b, tau], [out], ["eta", "p_b", "tau"], ["out"])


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
    u = 0.03875968992248062*p_n1*ca.cos(psi) + 0.03875968992248062*p_n2*ca.sin(psi)
    v = -0.011888446729934502*p_n3 - 0.029970871937276104*p_n1*ca.sin(psi) + 0.029970871937276104*p_n2*ca.cos(psi)
    r = 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*ca.cos(psi) + 0.011888446729934502*p_n1*ca.sin(psi)
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    x_dot = t0*u - t1*v
    y_dot = t0*v + t1*u
    t2 = t1*t1
    t3 = ca.fabs(r)
    t4 = ca.fabs(v)
    t5 = 0.805*t3 + 36.47287*t4 + 0.88965
    t6 = t0*t0
    t7 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t8 = t0*t1
    t9 = t7*t8 - t5*t8
    t10 = 33.8*v + 1.0948*r
    t11 = -t10
    t12 = 25.8*u
    t13 = t12 + 3.45*t3 + 0.845*t4 + 7.25
    t14 = p_n1*t0 + p_n2*t1
    t15 = p_n2*t0 - p_n1*t1
    t16 = t0*t15 + t1*t14
    t17 = t1*t15
    t18 = t0*t14
    t19 = -t12 - 3.95645*t4 - 0.13*t3 - 0.0313
    out = ca.SX.zeros(6, 1)
    out[0, 0] = x_dot
    out[1, 0] = y_dot
    out[2, 0] = r
    out[3, 0] = t0*tau1 - r*(t16 + t0*t11 - t1*t13) - t1*tau2 - t9*y_dot - x_dot*(t2*t5 + t6*t7)
    out[4, 0] = t0*tau2 + t1*tau1 - r*(t17 - t18 + t0*t13 + t1*t11) - t9*x_dot - y_dot*(t2*t7 + t5*t6)
    out[5, 0] = tau3 + t14*v - r*(0.08*t4 + 0.75*t3 + 1.9) - t15*u - x_dot*(-t16 + t0*t10 - t1*t19) - y_dot*(t18 - t17 + t0*t19 + t1*t10)
    return ca.Function("cybership2_f_inertial", [eta, p, tau], [out], ["eta", "p", "tau"], ["out"])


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
    p_m1 = 25.8*u
    p_m2 = 33.8*v + 1.0948*r
    w_fb1 = -Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    w_fb2 = -Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    w_fb3 = -Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    tau_fb1 = t0*w_fb1 + t1*w_fb2
    tau_fb2 = t0*w_fb2 - t1*w_fb1
    t4 = u - nu_r1
    t5 = v - nu_r2
    t6 = r - v_ref3
    t7 = ca.fabs(r)
    t8 = ca.fabs(v)
    out = ca.SX.zeros(3, 1)
    out[0, 0] = tau_fb1 + 25.8*nu_r_dot1 + nu_r1*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t4 - Kd_12*t5 - Kd_13*t6 - p_m2*v_ref3
    out[1, 0] = tau_fb2 + 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t7 + 36.47287*t8 + 0.88965) + v_ref3*(p_m1 + 3.45*t7 + 0.845*t8 + 7.25) - Kd_21*t4 - Kd_22*t5 - Kd_23*t6
    out[2, 0] = w_fb3 + 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645*t8 - 0.13*t7 - 0.0313) + v_ref3*(0.08*t8 + 0.75*t7 + 1.9) - Kd_31*t4 - Kd_32*t5 - Kd_33*t6
    return ca.Function("cybership2_tau_body", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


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
    t6 = 33.8*v + 1.0948*r
    t7 = -t2 - v_ref1
    t8 = -t3 - v_ref2
    t9 = r - v_ref3
    t10 = -Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t11 = -Kd_21*t7 - Kd_22*t8 - Kd_23*t9 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t12 = ca.fabs(r)
    t13 = ca.fabs(v)
    t14 = 25.8*u
    out = ca.SX.zeros(3, 1)
    out[0, 0] = 25.8*nu_r_dot1 + nu_r1*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253) + t0*t10 + t1*t11 - t6*v_ref3
    out[1, 0] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t12 + 36.47287*t13 + 0.88965) + t0*t11 + v_ref3*(t14 + 3.45*t12 + 0.845*t13 + 7.25) - t1*t10
    out[2, 0] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t6 + nu_r2*(-t14 - 3.95645*t13 - 0.13*t12 - 0.0313) + v_ref3*(0.08*t13 + 0.75*t12 + 1.9) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    return ca.Function("cybership2_tau_inertial", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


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
    p_m1 = 25.8*u
    p_m2 = 33.8*v + 1.0948*r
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
    t11 = ca.fabs(r)
    t12 = ca.fabs(v)
    tau = ca.SX.zeros(3, 1)
    z_dot = ca.SX.zeros(3, 1)
    tau[0, 0] = tau_fb1 + 25.8*nu_r_dot1 + nu_r1*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t6 - Kd_12*t7 - Kd_13*t8 - p_m2*v_ref3 - t0*t9 - t1*t10
    tau[1, 0] = tau_fb2 + 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t11 + 36.47287*t12 + 0.88965) + t1*t9 + v_ref3*(p_m1 + 3.45*t11 + 0.845*t12 + 7.25) - Kd_21*t6 - Kd_22*t7 - Kd_23*t8 - t0*t10
    tau[2, 0] = w_fb3 + 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*p_m2 + nu_r2*(-p_m1 - 3.95645*t12 - 0.13*t11 - 0.0313) + v_ref3*(0.08*t12 + 0.75*t11 + 1.9) - Kd_31*t6 - Kd_32*t7 - Kd_33*t8 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3
    z_dot[0, 0] = -t2 - v_ref1 + t0*u
    z_dot[1, 0] = t3 - v_ref2
    z_dot[2, 0] = r - v_ref3
    return ca.Function("cybership2_tau_body_integral", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki], [tau, z_dot], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "z", "Lambda", "Pi", "Kd", "Ki"], ["tau", "z_dot"])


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
    t8 = 33.8*v + 1.0948*r
    t9 = Ki_11*z1 + Ki_12*z2 + Ki_13*z3
    t10 = Ki_21*z1 + Ki_22*z2 + Ki_23*z3
    t11 = -t4 - v_ref1
    t12 = -t5 - v_ref2
    t13 = -v_ref3
    t14 = r + t13
    t15 = -Kd_11*t11 - Kd_12*t12 - Kd_13*t14 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3
    t16 = -Kd_21*t11 - Kd_22*t12 - Kd_23*t14 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3
    t17 = ca.fabs(r)
    t18 = ca.fabs(v)
    t19 = 25.8*u
    tau = ca.SX.zeros(3, 1)
    z_dot = ca.SX.zeros(3, 1)
    tau[0, 0] = 25.8*nu_r_dot1 + nu_r1*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253) + t0*t15 + t1*t16 - t0*t9 - t1*t10 - t8*v_ref3
    tau[1, 0] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + nu_r2*(0.805*t17 + 36.47287*t18 + 0.88965) + t0*t16 + t1*t9 + v_ref3*(t19 + 3.45*t17 + 0.845*t18 + 7.25) - t0*t10 - t1*t15
    tau[2, 0] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t8 + nu_r2*(-t19 - 3.95645*t18 - 0.13*t17 - 0.0313) + v_ref3*(0.08*t18 + 0.75*t17 + 1.9) - Kd_31*t11 - Kd_32*t12 - Kd_33*t14 - Ki_31*z1 - Ki_32*z2 - Ki_33*z3 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3
    z_dot[0, 0] = -t2 - v_ref1 + t0*u
    z_dot[1, 0] = t3 - v_ref2
    z_dot[2, 0] = r + t13
    return ca.Function("cybership2_tau_inertial_integral", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, z, Lambda, Pi, Kd, Ki], [tau, z_dot], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "z", "Lambda", "Pi", "Kd", "Ki"], ["tau", "z_dot"])


def reference_step():
    """One step of the reference filter (Fossen 2021, ch. 12; MSS refModel; docs/codegen.md, "Reference filter").

    Inputs eta_d, eta_d_dot, eta_d_ddot (the state, (3, 1) each, {n}: m, rad and their rates), setpoint
    (3, 1) and dt (s, 0 < dt <= 1.350435823863351); outputs the new eta_d (its angles wrapped to [-pi, pi)),
    eta_d_dot, eta_d_ddot. Same arithmetic as ../c/cybership2.h cybership2_reference_step; the checks of dt are
    not part of the graph.
    """
    x = ca.SX.sym("eta_d", 3)
    v = ca.SX.sym("eta_d_dot", 3)
    a = ca.SX.sym("eta_d_ddot", 3)
    r = ca.SX.sym("setpoint", 3)
    dt = ca.SX.sym("dt")
    omega = (0.25, 0.25, 0.25)
    zeta = (1.0, 1.0, 1.0)
    vmax = (1.0, 1.0, 1.0)
    amax = (0.25, 0.25, 0.25)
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
        "cybership2_reference_step",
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
