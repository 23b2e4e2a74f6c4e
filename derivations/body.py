"""Port-Hamiltonian model in the body frame (eq. pH-body).

State x = (eta, p_b) with the quasi-momentum p_b = M nu (eq. momentum-body-frame),
Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta) (eq. pH-body-Hamiltonian) and
J_2(p_b) = C(M^-1 p_b) + D(M^-1 p_b):

    eta_dot = J(eta) dH/dp_b
    p_b_dot = -J^T(eta) dH/deta - J_2(p_b) dH/dp_b + tau
"""

from __future__ import annotations

import sympy as sp

from .kinetics import gradient


def hamiltonian_body(M_inv: sp.Matrix, p_b: sp.Matrix, P: sp.Expr) -> sp.Expr:
    """H(eta, p_b) = p_b^T M^-1 p_b / 2 + P(eta) (eq. pH-body-Hamiltonian)."""
    return (p_b.T * M_inv * p_b)[0, 0] / 2 + P


def hamiltonian_named(p_b: sp.Matrix, nu: sp.Matrix, P: sp.Expr) -> sp.Expr:
    """H = p_b^T nu / 2 + P(eta) over the named velocity nu = M^-1 p_b (eq. pH-body-Hamiltonian).

    The same function as :func:`hamiltonian_body` once nu is substituted; a backend that evaluates nu in
    extended precision then never forms M^-1 p_b in the working precision (docs/codegen.md, "Extended precision").
    """
    return (p_b.T * nu)[0, 0] / 2 + P


def vector_field_body_named(J: sp.Matrix, dP: sp.Matrix, nu: sp.Matrix, J2: sp.Matrix, tau: sp.Matrix) -> sp.Matrix:
    """[eta_dot; p_b_dot] of eq. pH-body over the named velocity nu = M^-1 p_b = dH/dp_b, with dH/deta = dP/deta
    (the kinetic energy p_b^T M^-1 p_b / 2 does not depend on eta) and J2 = C + D at nu:

        eta_dot = J(eta) nu,    p_b_dot = -J^T(eta) dP/deta - J2 nu + tau.

    The same function as :func:`vector_field_body` once nu is substituted (tests/test_extended.py checks it).
    """
    return sp.Matrix.vstack(J * nu, -J.T * dP - J2 * nu + tau)


def vector_field_body(
    J: sp.Matrix,
    eta: sp.Matrix,
    p_b: sp.Matrix,
    H: sp.Expr,
    J2: sp.Matrix,
    tau: sp.Matrix,
) -> sp.Matrix:
    """[eta_dot; p_b_dot] of eq. pH-body, with J2 = C + D evaluated at nu = M^-1 p_b."""
    dH_deta = gradient(H, eta)
    dH_dp = gradient(H, p_b)
    eta_dot = J * dH_dp
    p_dot = -J.T * dH_deta - J2 * dH_dp + tau
    return sp.Matrix.vstack(eta_dot, p_dot)
