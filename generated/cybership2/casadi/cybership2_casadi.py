"""cybership2: the generated functions as CasADi SX Functions (3 DOF).

GENERATED FILE, DO NOT EDIT. Generator: marine-ph codegen 0.1.0 (sympy 1.14.0, mpmath 1.3.0, casadi 3.8.2)

    import casadi as ca
    f = ca.Function.load("cybership2/casadi/tau_body.casadi")   # saved next to this script
    # or: from cybership2_casadi import build; f = build()["tau_body"]

reference_step is the reference filter's step (state and setpoint to the next state, see below).

Each Function is named cybership2_<name>; inputs are column vectors (3, 1) and the gains
Lambda, Pi, Kd are (3, 3) matrices; the output is dense. Units, frames and the paper's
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
    t0 = ca.sin(psi)
    t1 = ca.cos(psi)
    t2 = 16.0*psi_dot*t0*t1
    t3 = 8.0*psi_dot
    t4 = t3*t0*t0 - t3*t1*t1
    t5 = 1.0948*psi_dot
    t6 = -t1*t5
    t7 = -t0*t5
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
    t2 = t1*t1
    t3 = 33.8*psi_dot
    t4 = t0*t0
    t5 = -t2*t3 - t3*t4
    t6 = t0*t1
    t7 = 25.8*psi_dot
    t8 = t2*t7 + t4*t7
    t9 = t5*t6 + t6*t8
    t10 = 25.8*u
    t11 = t1*t10
    t12 = 1.0948*psi_dot
    t13 = 33.8*v
    t14 = -t12 - t13
    t15 = t0*t10
    t16 = 1.0948*psi_dot
    t17 = t12 + t13 - t16*t2 - t16*t4
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t9
    out[0, 1] = t4*t8 - t2*t5
    out[0, 2] = -t11 + t0*t14
    out[1, 0] = t4*t5 - t2*t8
    out[1, 1] = t9
    out[1, 2] = t15 + t1*t14
    out[2, 0] = t11 + t0*t17
    out[2, 1] = -t15 + t1*t17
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
    t1 = 0.5474*psi_dot
    t2 = t0*t1
    t3 = ca.sin(psi)
    t4 = 8.0*t0*t3
    t5 = t4*x_dot
    t6 = -8.0*t0*t0 + 8.0*t3*t3
    t7 = t1*t3 + t4*y_dot
    t8 = -0.5*t6
    out = ca.SX.zeros(3, 3)
    out[0, 2] = t5 - t2 + 0.5*t6*y_dot
    out[1, 2] = -t7 + 0.5*t6*x_dot
    out[2, 0] = t2 - t5 + t8*y_dot
    out[2, 1] = t7 + t8*x_dot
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
    t0 = ca.cos(psi)
    t1 = p_n1*t0
    t2 = ca.sin(psi)
    t3 = p_n2*t2
    u = 0.03875968992248062*t1 + 0.03875968992248062*t3
    t4 = p_n1*t2
    v = -0.029970871937276104*t4 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0
    r = 0.011888446729934502*t4 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0
    t5 = t2*t2
    t6 = ca.fabs(r)
    t7 = ca.fabs(v)
    t8 = 0.805*t6 + 36.47287*t7 + 0.88965
    t9 = t0*t0
    t10 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t11 = t0*t2
    t12 = t10*t11 - t11*t8
    t13 = 33.8*v + 1.0948*r
    t14 = -t13
    t15 = 25.8*u
    t16 = t15 + 3.45*t6 + 0.845*t7 + 7.25
    t17 = t1 + t3
    t18 = -t4 + p_n2*t0
    t19 = t0*t18 + t17*t2
    t20 = t18*t2
    t21 = t0*t17
    t22 = -t15 - 3.95645*t7 - 0.13*t6 - 0.0313
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t10*t9 + t5*t8
    out[0, 1] = t12
    out[0, 2] = t19 + t0*t14 - t16*t2
    out[1, 0] = t12
    out[1, 1] = t10*t5 + t8*t9
    out[1, 2] = t20 - t21 + t0*t16 + t14*t2
    out[2, 0] = -t19 + t0*t13 - t2*t22
    out[2, 1] = t21 - t20 + t0*t22 + t13*t2
    out[2, 2] = 0.08*t7 + 0.75*t6 + 1.9
    return ca.Function("cybership2_L", [eta, p], [out], ["eta", "p"], ["out"])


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
    u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1
    t2 = p_n1*t1
    v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0
    r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0
    t3 = t0*u
    t4 = t1*u
    t5 = t0*t1
    t6 = t1*t1
    t7 = 33.8*r
    t8 = t0*t0
    t9 = -t6*t7 - t7*t8
    t10 = 25.8*r
    t11 = t10*t6 + t10*t8
    t12 = t11*t5 + t5*t9 + 16.0*r*t5
    t13 = -8.0*r*t8 + 8.0*r*t6
    t14 = 1.0948*r
    t15 = t0*t14
    t16 = 25.8*t4
    t17 = 1.0948*r
    t18 = 33.8*v
    t19 = -t17 - t18
    t20 = t1*t14
    t21 = 25.8*t3
    t22 = t17 + t18 - t14*t6 - t14*t8
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t12
    out[0, 1] = -t13 + t11*t8 - t6*t9
    out[0, 2] = t15 - t16 + t0*t19
    out[1, 0] = -t13 + t8*t9 - t11*t6
    out[1, 1] = t12
    out[1, 2] = t20 + t21 + t1*t19
    out[2, 0] = t15 + t16 + t0*t22
    out[2, 1] = t20 - t21 + t1*t22
    return ca.Function("cybership2_E", [eta, p], [out], ["eta", "p"], ["out"])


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
    u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1
    t2 = p_n1*t1
    v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0
    r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0
    t3 = t0*u
    t4 = t1*u
    t5 = t0*t1
    t6 = t1*t1
    t7 = 33.8*r
    t8 = t0*t0
    t9 = -t6*t7 - t7*t8
    t10 = 25.8*r
    t11 = t10*t6 + t10*t8
    t12 = t11*t5 + t5*t9 + 8.0*r*t5
    t13 = -4.0*r*t8 + 4.0*r*t6
    t14 = 0.5474*r
    t15 = t0*t14
    t16 = 25.8*t4
    t17 = 1.0948*r
    t18 = 33.8*v
    t19 = -t17 - t18
    t20 = t1*t14
    t21 = 25.8*t3
    t22 = 1.0948*r
    t23 = t17 + t18 - t22*t6 - t22*t8
    out = ca.SX.zeros(3, 3)
    out[0, 0] = -t12
    out[0, 1] = -t13 + t11*t8 - t6*t9
    out[0, 2] = t15 - t16 + t0*t19
    out[1, 0] = -t13 + t8*t9 - t11*t6
    out[1, 1] = t12
    out[1, 2] = t20 + t21 + t1*t19
    out[2, 0] = t15 + t16 + t0*t23
    out[2, 1] = t20 - t21 + t1*t23
    return ca.Function("cybership2_S_H", [eta, p], [out], ["eta", "p"], ["out"])


def D_H():
    """D^H = D_eta(eta, M_eta^-1 p) (eq:pH-inertial-alternative)."""
    eta = ca.SX.sym("eta", 3)
    p = ca.SX.sym("p", 3)
    psi = eta[2]
    p_n1 = p[0]
    p_n2 = p[1]
    p_n3 = p[2]
    t0 = ca.cos(psi)
    t1 = ca.sin(psi)
    u = 0.03875968992248062*p_n1*t0 + 0.03875968992248062*p_n2*t1
    t2 = p_n1*t1
    v = -0.029970871937276104*t2 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0
    r = 0.011888446729934502*t2 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0
    t3 = t1*t1
    t4 = ca.fabs(r)
    t5 = ca.fabs(v)
    t6 = 0.805*t4 + 36.47287*t5 + 0.88965
    t7 = t0*t0
    t8 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t9 = t0*t1
    t10 = t8*t9 - t6*t9
    t11 = 3.45*t4 + 0.845*t5 + 7.25
    t12 = -3.95645*t5 - 0.13*t4 - 0.0313
    out = ca.SX.zeros(3, 3)
    out[0, 0] = t3*t6 + t7*t8
    out[0, 1] = t10
    out[0, 2] = -t1*t11
    out[1, 0] = t10
    out[1, 1] = t3*t8 + t6*t7
    out[1, 2] = t0*t11
    out[2, 0] = -t1*t12
    out[2, 1] = t0*t12
    out[2, 2] = 0.08*t5 + 0.75*t4 + 1.9
    return ca.Function("cybership2_D_H", [eta, p], [out], ["eta", "p"], ["out"])


def H_body():
    """Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta) (eq:pH-body-Hamiltonian)."""
    eta = ca.SX.sym("eta", 3)
    p_b = ca.SX.sym("p_b", 3)
    p_b1 = p_b[0]
    p_b2 = p_b[1]
    p_b3 = p_b[2]
    out = ca.SX.zeros(1, 1)
    out[0, 0] = 0.01937984496124031*p_b1*p_b1 + 0.5*p_b2*(-0.011888446729934502*p_b3 + 0.029970871937276104*p_b2) + 0.5*p_b3*(-0.011888446729934502*p_b2 + 0.3670346177126289*p_b3)
    return ca.Function("cybership2_H_body", [eta, p_b], [out], ["eta", "p_b"], ["out"])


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
    out[0, 0] = 0.01937984496124031*p_b1*p_b1 + 0.5*p_b2*(-0.011888446729934502*p_n3 + 0.029970871937276104*p_b2) + 0.5*p_n3*(-0.011888446729934502*p_b2 + 0.3670346177126289*p_n3)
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
    t0 = 0.03875968992248062*p_b1
    t1 = -0.011888446729934502*p_b3 + 0.029970871937276104*p_b2
    t2 = -0.011888446729934502*p_b2 + 0.3670346177126289*p_b3
    t3 = ca.cos(psi)
    t4 = ca.sin(psi)
    t5 = 33.8*t1 + 1.0948*t2
    t6 = ca.fabs(t2)
    t7 = ca.fabs(t1)
    t8 = 25.8*t0
    out = ca.SX.zeros(6, 1)
    out[0, 0] = t0*t3 - t1*t4
    out[1, 0] = t0*t4 + t1*t3
    out[2, 0] = t2
    out[3, 0] = tau1 + t2*t5 - t0*(1.32742*ca.fabs(t0) + 5.86643*t0*t0 + 0.72253)
    out[4, 0] = tau2 - t1*(0.805*t6 + 36.47287*t7 + 0.88965) - t2*(t8 + 3.45*t6 + 0.845*t7 + 7.25)
    out[5, 0] = tau3 - t0*t5 - t1*(-t8 - 3.95645*t7 - 0.13*t6 - 0.0313) - t2*(0.08*t7 + 0.75*t6 + 1.9)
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
    t0 = ca.cos(psi)
    t1 = p_n1*t0
    t2 = ca.sin(psi)
    t3 = p_n2*t2
    u = 0.03875968992248062*t1 + 0.03875968992248062*t3
    t4 = p_n1*t2
    v = -0.029970871937276104*t4 - 0.011888446729934502*p_n3 + 0.029970871937276104*p_n2*t0
    r = 0.011888446729934502*t4 + 0.3670346177126289*p_n3 - 0.011888446729934502*p_n2*t0
    x_dot = t0*u - t2*v
    y_dot = t0*v + t2*u
    t5 = t2*t2
    t6 = ca.fabs(r)
    t7 = ca.fabs(v)
    t8 = 0.805*t6 + 36.47287*t7 + 0.88965
    t9 = t0*t0
    t10 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t11 = t0*t2
    t12 = t10*t11 - t11*t8
    t13 = 33.8*v + 1.0948*r
    t14 = -t13
    t15 = 25.8*u
    t16 = t15 + 3.45*t6 + 0.845*t7 + 7.25
    t17 = t1 + t3
    t18 = -t4 + p_n2*t0
    t19 = t0*t18 + t17*t2
    t20 = t18*t2
    t21 = t0*t17
    t22 = -t15 - 3.95645*t7 - 0.13*t6 - 0.0313
    out = ca.SX.zeros(6, 1)
    out[0, 0] = x_dot
    out[1, 0] = y_dot
    out[2, 0] = r
    out[3, 0] = t0*tau1 - r*(t19 + t0*t14 - t16*t2) - t12*y_dot - t2*tau2 - x_dot*(t10*t9 + t5*t8)
    out[4, 0] = t0*tau2 + t2*tau1 - r*(t20 - t21 + t0*t16 + t14*t2) - t12*x_dot - y_dot*(t10*t5 + t8*t9)
    out[5, 0] = tau3 + t17*v - r*(0.08*t7 + 0.75*t6 + 1.9) - t18*u - x_dot*(-t19 + t0*t13 - t2*t22) - y_dot*(t21 - t20 + t0*t22 + t13*t2)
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
    t10 = 33.8*v + 1.0948*r
    t11 = ca.fabs(r)
    t12 = ca.fabs(v)
    t13 = 25.8*u
    out = ca.SX.zeros(3, 1)
    out[0, 0] = 25.8*nu_r_dot1 + e1*(-Pi_11*t0 - Pi_21*t2) + e2*(-Pi_12*t0 - Pi_22*t2) + e3*(-Pi_13*t0 - Pi_23*t2) + nu_r1*(1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253) - Kd_11*t7 - Kd_12*t8 - Kd_13*t9 - t10*v_ref3
    out[1, 0] = 33.8*nu_r_dot2 + 1.0948*nu_r_dot3 + e1*(Pi_11*t2 - Pi_21*t0) + e2*(Pi_12*t2 - Pi_22*t0) + e3*(Pi_13*t2 - Pi_23*t0) + nu_r2*(0.805*t11 + 36.47287*t12 + 0.88965) + v_ref3*(t13 + 3.45*t11 + 0.845*t12 + 7.25) - Kd_21*t7 - Kd_22*t8 - Kd_23*t9
    out[2, 0] = 1.0948*nu_r_dot2 + 2.7599998*nu_r_dot3 + nu_r1*t10 + nu_r2*(-t13 - 3.95645*t12 - 0.13*t11 - 0.0313) + v_ref3*(0.08*t12 + 0.75*t11 + 1.9) - Kd_31*t7 - Kd_32*t8 - Kd_33*t9 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3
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
    t6 = 1.0948*r
    t7 = t2*t6
    t8 = -t4 - v_ref1
    t9 = -t5 - v_ref2
    t10 = r - v_ref3
    t11 = t0*t2
    t12 = 16.0*r*t11
    t13 = t2*t2
    t14 = 8.0*r
    t15 = t0*t0
    t16 = t13*t14 - t14*t15
    t17 = Lambda_31*e_dot1
    t18 = Lambda_32*e_dot2
    t19 = Lambda_33*e_dot3
    t20 = eta_d_ddot3 - t17 - t18 - t19
    t21 = eta_d_ddot1 - Lambda_11*e_dot1 - Lambda_12*e_dot2 - Lambda_13*e_dot3
    t22 = 8.0*t11
    t23 = 25.8*t13
    t24 = 33.8*t15
    t25 = eta_d_ddot2 - Lambda_21*e_dot1 - Lambda_22*e_dot2 - Lambda_23*e_dot3
    t26 = 25.8*t1
    t27 = 1.0948*r
    t28 = 33.8*v
    t29 = -t27 - t28
    t30 = ca.fabs(r)
    t31 = ca.fabs(v)
    t32 = 3.45*t30 + 0.845*t31 + 7.25
    t33 = 0.805*t30 + 36.47287*t31 + 0.88965
    t34 = 1.32742*ca.fabs(u) + 5.86643*u*u + 0.72253
    t35 = 33.8*t13
    t36 = -r*t24 - r*t35
    t37 = 25.8*t15
    t38 = r*t23 + r*t37
    t39 = t12 + t11*t36 + t11*t38
    t40 = t16 + t11*t33 - t0*t2*t34
    t41 = t16*v_ref1 + t25*(t23 + t24) + v_ref1*(-t40 + t15*t36 - t13*t38) + v_ref2*(t39 + t13*t34 + t15*t33) + v_ref3*(t26 + t7 + t0*t32 + t2*t29) - Kd_21*t8 - Kd_22*t9 - Kd_23*t10 - Pi_21*e1 - Pi_22*e2 - Pi_23*e3 - t12*v_ref2 - t21*t22 - t7*v_ref3 + 1.0948*t0*t20
    t42 = t0*t6
    t43 = 25.8*t3
    t44 = t16*v_ref2 + t21*(t35 + t37) + v_ref1*(-t39 + t13*t33 + t15*t34) + v_ref2*(-t40 + t15*t38 - t13*t36) + v_ref3*(t42 - t43 + t0*t29 - t2*t32) - Kd_11*t8 - Kd_12*t9 - Kd_13*t10 - Pi_11*e1 - Pi_12*e2 - Pi_13*e3 - t22*t25 - t42*v_ref3 - 1.0948*t2*t20 + 16.0*r*t0*t2*v_ref1
    t45 = -3.95645*t31 - 0.13*t30 - 0.0313
    t46 = t27 + t28 - t13*t6 - t15*t6
    out = ca.SX.zeros(3, 1)
    out[0, 0] = t0*t44 + t2*t41
    out[1, 0] = t0*t41 - t2*t44
    out[2, 0] = -2.7599998*t17 - 2.7599998*t18 - 2.7599998*t19 + 2.7599998*eta_d_ddot3 + v_ref1*(t42 + t43 + t0*t46 - t2*t45) + v_ref2*(t7 - t26 + t0*t45 + t2*t46) + v_ref3*(0.08*t31 + 0.75*t30 + 1.9) - Kd_31*t8 - Kd_32*t9 - Kd_33*t10 - Pi_31*e1 - Pi_32*e2 - Pi_33*e3 - t42*v_ref1 - t7*v_ref2 - 1.0948*t2*t21 + 1.0948*t0*t25
    return ca.Function("cybership2_tau_inertial", [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd], [out], ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"], ["tau"])


def reference_step():
    """One step of the reference filter (Fossen 2021, ch. 12; MSS refModel; docs/codegen.md, "Reference filter").

    Inputs eta_d, eta_d_dot, eta_d_ddot (the state, (3, 1) each, {n}: m, rad and their rates), setpoint
    (3, 1) and dt (s, 0 < dt <= 1.3504358238633507); outputs the new eta_d, eta_d_dot, eta_d_ddot. Same
    arithmetic as ../c/cybership2.h cybership2_reference_step; the checks of dt are not part of the graph.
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
        "cybership2_reference_step",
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
