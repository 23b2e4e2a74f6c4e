"""The two v-dPBC trajectory-tracking controllers of section IV, derived for any craft.

Both take what a craft measures and what guidance gives: eta, the body velocity
nu (so p_b = M nu), and eta_d, eta_d_dot, eta_d_ddot; the gains Lambda, Pi, Kd
(n x n, row-major) are runtime inputs. phi(eta~) = Lambda eta~ and the metric
Pi_eta = Pi is constant. Both return the body-frame force tau.

The error eta~ = eta - eta_d has its angular components wrapped to [-pi, pi)
(Fossen's ssa), so a heading that has gone round does not unwind. The
derivatives below treat eta~ as eta - eta_d: ssa is the identity plus a
locally constant multiple of 2 pi.

Body frame (Proposition 3, corrected: docs/errata.md E2):
    p_r^b = M J^-1(eta) (eta_d_dot - Lambda eta~),    sigma = p_b - p_r^b,
    tau   = p_r^b_dot + g(eta) + [C(nu) + D(nu)] M^-1 p_r^b - J^T Pi eta~ - Kd M^-1 sigma,
so that eta~_dot = -Lambda eta~ + J M^-1 sigma exactly.

Inertial frame (Proposition 4, corrected: docs/errata.md E3):
    p_r = M_eta(eta) (eta_d_dot - Lambda eta~),    sigma = p - p_r,  p = J^-T p_b,
    tau_eta = p_r_dot + dP/deta + (E + D^H) M_eta^-1 p_r - Pi eta~ - Kd M_eta^-1 sigma,
    tau = J^T tau_eta.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .function import Function, function
from .inertial import coriolis_from_momentum, coriolis_inertial, mass_matrix_inertial_dot
from .kinematics import ANGLE_MASK, inverse_rate_times, jacobian_times, transpose_times
from .kinetics import gradient
from .model import Model


@dataclass(frozen=True)
class ControllerSymbols:
    """Input symbols of a tracking controller."""

    eta_d: sp.Matrix
    eta_d_dot: sp.Matrix
    eta_d_ddot: sp.Matrix
    Lambda: sp.Matrix
    Pi: sp.Matrix
    Kd: sp.Matrix

    @property
    def gains_flat(self) -> list[tuple[str, sp.Matrix]]:
        return [(name, sp.Matrix(getattr(self, name).reshape(self.Lambda.rows**2, 1))) for name in ("Lambda", "Pi", "Kd")]


def controller_symbols(n: int) -> ControllerSymbols:
    def vec(name: str) -> sp.Matrix:
        return sp.Matrix(sp.symbols([f"{name}{i + 1}" for i in range(n)], real=True))

    def mat(name: str) -> sp.Matrix:
        return sp.Matrix(n, n, lambda i, j: sp.Symbol(f"{name}_{i + 1}{j + 1}", real=True))

    return ControllerSymbols(vec("eta_d"), vec("eta_d_dot"), vec("eta_d_ddot"), mat("Lambda"), mat("Pi"), mat("Kd"))


def ssa(x: sp.Expr) -> sp.Expr:
    """Smallest signed angle: x wrapped to [-pi, pi) (Fossen's ssa)."""
    return x - 2 * sp.pi * sp.floor((x + sp.pi) / (2 * sp.pi))


def wrapped_error(n: int, eta: sp.Matrix, eta_d: sp.Matrix) -> sp.Matrix:
    """eta~ = eta - eta_d with the angular components wrapped by :func:`ssa`."""
    return sp.Matrix([ssa(eta[i] - eta_d[i]) if ANGLE_MASK[n][i] else eta[i] - eta_d[i] for i in range(n)])


def _symbols(prefix: str, n: int) -> sp.Matrix:
    return sp.Matrix(sp.symbols([f"{prefix}{i + 1}" for i in range(n)], real=True))


def _inputs(m: Model, s: ControllerSymbols) -> list[tuple[str, sp.Matrix]]:
    return [
        ("eta", m.kin.eta),
        ("nu", m.kin.nu),
        ("eta_d", s.eta_d),
        ("eta_d_dot", s.eta_d_dot),
        ("eta_d_ddot", s.eta_d_ddot),
        *s.gains_flat,
    ]


def body_controller(m: Model, s: ControllerSymbols) -> Function:
    """tau_body: Proposition 3 (eq. controlaw, eq. controlaw1) with phi = Lambda eta~, Pi constant, corrected (errata E2).

    p_r^b = M J^-1 (eta_d_dot - Lambda eta~) (eq. auxiliarreference, corrected), its time derivative
    along the measured motion, tau_ff = p_r_dot + J^T dP/deta + [E^b + D] M^-1 p_r,
    tau_fb = -J^T Pi eta~ - Kd M^-1 sigma.

    Written with nu_r = M^-1 p_r^b = J^-1 v_ref and the two J^T terms applied to one vector:
        tau = M nu_r_dot + (C(nu) + D(nu)) nu_r + J^T (dP/deta - Pi eta~) - Kd (nu - nu_r),
        nu_r_dot = J^-1 (eta_d_ddot - Lambda eta~_dot) + (J^-1)_dot v_ref,
    with (J^-1)_dot v_ref in closed form (:func:`derivations.kinematics.inverse_rate_times`).
    :func:`body_controller_composed` is the law as Proposition 3 reads (the reference the catalog checks it against).
    """
    n, kin = m.dof, m.kin
    names = ("e", "v_ref", "nu_r", "eta_dot_m", "e_dot", "nu_r_dot", "p_m", "w_fb", "tau_fb")
    e, v_ref, nu_r, eta_dot, e_dot, nu_r_dot, p_m, w, tau_fb = (_symbols(p, n) for p in names)
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),
        (nu_r, kin.J_inv * v_ref),  # M^-1 p_r^b
        (eta_dot, jacobian_times(kin, kin.nu)),
        (e_dot, eta_dot - s.eta_d_dot),
        # M^-1 p_r^b_dot
        (nu_r_dot, kin.J_inv * (s.eta_d_ddot - s.Lambda * e_dot) + inverse_rate_times(kin, v_ref, nu_r, eta_dot)),
        (p_m, (m.M + m.M.T) / 2 * kin.nu),  # C(nu) = C over the momentum M nu (derivations.inertial.coriolis_from_momentum)
        (w, gradient(m.P, kin.eta) - s.Pi * e),
        (tau_fb, transpose_times(kin, w)),
    ]
    tau = m.M * nu_r_dot + (coriolis_from_momentum(p_m) + m.D) * nu_r + tau_fb - s.Kd * (kin.nu - nu_r)
    return function(
        "tau_body",
        _inputs(m, s),
        tau,
        "eq:controlaw1",
        "Body-frame v-dPBC tracking law (Proposition 3, Corollary 1), corrected: body-frame force tau.",
        steps,
    )


def body_controller_composed(m: Model, s: ControllerSymbols) -> Function:
    """tau_body composed as Proposition 3 reads (eq. controlaw, eq. controlaw1, corrected, errata E2): the reference the catalog
    checks :func:`body_controller` against.

    p_r^b = M J^-1 (eta_d_dot - Lambda eta~) (eq. auxiliarreference, corrected), its time derivative
    along the measured motion, tau_ff = p_r_dot + J^T dP/deta + [E^b + D] M^-1 p_r,
    tau_fb = -J^T Pi eta~ - Kd M^-1 sigma.
    """
    n, kin = m.dof, m.kin
    e, v_ref, nu_r, eta_dot, e_dot, nu_r_dot = (_symbols(p, n) for p in ("e", "v_ref", "nu_r", "eta_dot_m", "e_dot", "nu_r_dot"))
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),
        (nu_r, kin.J_inv * v_ref),  # M^-1 p_r^b
        (eta_dot, kin.J * kin.nu),
        (e_dot, eta_dot - s.eta_d_dot),
        # M^-1 p_r^b_dot, with (J^-1)_dot v_ref = -Omega(eta, nu) J^-1 v_ref (derivations.kinematics)
        (nu_r_dot, kin.J_inv * (s.eta_d_ddot - s.Lambda * e_dot) - kin.Omega * nu_r),
    ]
    p_r_dot = m.M * nu_r_dot
    g = kin.J.T * gradient(m.P, kin.eta)  # = g(eta) by Assumption 1
    tau_ff = p_r_dot + g + (m.C + m.D) * nu_r
    tau_fb = -kin.J.T * s.Pi * e - s.Kd * (kin.nu - nu_r)  # M^-1 sigma = nu - nu_r
    return function("tau_body_composed", _inputs(m, s), tau_ff + tau_fb, "eq:controlaw1", "Proposition 3 composed (reference).", steps)


def inertial_controller(m: Model, s: ControllerSymbols) -> Function:
    """tau_inertial: Proposition 4 (eq. controlaw-inertial, eq. controlaw1-inertial), corrected (errata E3); tau = J^T tau_eta.

    p_r = M_eta(eta) (eta_d_dot - Lambda eta~) (eq. auxiliarreference-inertial with M_eta),
    tau_eta = p_r_dot + dP/deta + (E + D^H) M_eta^-1 p_r - Pi eta~ - Kd M_eta^-1 sigma,
    E = C_eta - M_eta_dot and D^H = D_eta at the measured eta_dot = J nu.

    Written through the structured forms (derivations.inertial) with nu_r = J^-1 M_eta^-1 p_r:
    J^T M_eta_dot v_ref = -(M Omega + Omega^T M) nu_r, J^T E v_ref = (C + Omega^T M) nu_r and
    J^T D^H v_ref = D nu_r, so J^T J^-T = I drops out exactly and
        tau = M nu_r_dot + (C(nu) + D(nu)) nu_r + J^T (dP/deta - Pi eta~ - Kd (eta_dot - v_ref)),
        nu_r_dot = J^-1 (eta_d_ddot - Lambda eta~_dot) + (J^-1)_dot v_ref,
    with (J^-1)_dot v_ref = -Omega(eta, nu) nu_r in closed form (:func:`derivations.kinematics.inverse_rate_times`).
    :func:`inertial_controller_composed` is the same law composed of the inertial-frame matrices
    (the reference the catalog checks it against).
    """
    n, kin = m.dof, m.kin
    e, v_ref, e_dot, nu_r, nu_r_dot = (_symbols(p, n) for p in ("e", "v_ref", "e_dot", "nu_r", "nu_r_dot"))
    eta_dot = kin.eta_dot  # measured: eta_dot = J nu, named as a step
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),  # M_eta^-1 p_r
        (eta_dot, jacobian_times(kin, kin.nu)),  # M_eta^-1 p
        (e_dot, eta_dot - s.eta_d_dot),
        (nu_r, kin.J_inv * v_ref),
        (nu_r_dot, kin.J_inv * (s.eta_d_ddot - s.Lambda * e_dot) + inverse_rate_times(kin, v_ref, nu_r, eta_dot)),  # J^-1 d/dt v_ref + (J^-1)_dot v_ref
    ]
    tau_eta_fb = gradient(m.P, kin.eta) - s.Pi * e - s.Kd * (eta_dot - v_ref)  # M_eta^-1 sigma = eta_dot - v_ref
    tau = m.M * nu_r_dot + (m.C + m.D) * nu_r + transpose_times(kin, tau_eta_fb)
    return function(
        "tau_inertial",
        _inputs(m, s),
        tau,
        "eq:controlaw1-inertial",
        "Inertial-frame v-dPBC tracking law (Proposition 4, Corollary 2), corrected: body-frame force tau = J^T tau_eta.",
        steps,
    )


def inertial_controller_composed(m: Model, s: ControllerSymbols) -> Function:
    """tau_inertial composed as Proposition 4 reads (eq. controlaw1-inertial, corrected, errata E3), from the
    chain-rule M_eta_dot and C_eta: tau = J^T [p_r_dot + dP/deta + (C_eta - M_eta_dot + D_eta) v_ref - Pi eta~ - Kd (eta_dot - v_ref)]."""
    n, kin = m.dof, m.kin
    e, v_ref, e_dot = (_symbols(p, n) for p in ("e", "v_ref", "e_dot"))
    eta_dot = kin.eta_dot
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),
        (eta_dot, kin.J * kin.nu),
        (e_dot, eta_dot - s.eta_d_dot),
    ]
    M_eta_dot = mass_matrix_inertial_dot(kin, m.M)
    p_r_dot = M_eta_dot * v_ref + m.M_eta * (s.eta_d_ddot - s.Lambda * e_dot)
    E = coriolis_inertial(kin, m.M, m.C) - M_eta_dot
    tau_eta = p_r_dot + gradient(m.P, kin.eta) + (E + m.D_eta) * v_ref - s.Pi * e - s.Kd * (eta_dot - v_ref)
    return function("tau_inertial_composed", _inputs(m, s), kin.J.T * tau_eta, "eq:controlaw1-inertial", "Proposition 4 composed (reference).", steps)


def printed_body_controller(m: Model, s: ControllerSymbols) -> Function:
    """Proposition 3 exactly as printed (errata E2), for the tests that show it failing.

    p_r^b = M (eta_d_dot - Lambda eta~) mixes an inertial velocity into a body momentum,
    tau_fb = -Pi eta~ - Kd M^-1 sigma lacks J^T, and dP/deta stands where g = J^T dP/deta belongs.
    """
    n, kin = m.dof, m.kin
    e, v_ref, e_dot = (_symbols(p, n) for p in ("e", "v_ref", "e_dot"))
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),
        (e_dot, kin.J * kin.nu - s.eta_d_dot),
    ]
    p_r = m.M * v_ref
    p_r_dot = m.M * (s.eta_d_ddot - s.Lambda * e_dot)
    tau = p_r_dot + gradient(m.P, kin.eta) + (m.C + m.D) * v_ref - s.Pi * e - s.Kd * (kin.nu - m.M_inv * p_r)
    return function("tau_body_printed", _inputs(m, s), tau, "eq:controlaw1", "Proposition 3 as printed (wrong, errata E2).", steps)


def printed_inertial_controller(m: Model, s: ControllerSymbols) -> Function:
    """Proposition 4 with p_r = M (eta_d_dot - phi) as printed in eq. auxiliarreference-inertial (errata E3)."""
    n, kin = m.dof, m.kin
    e, v_ref, e_dot = (_symbols(p, n) for p in ("e", "v_ref", "e_dot"))
    eta_dot = kin.eta_dot
    steps = [
        (e, wrapped_error(n, kin.eta, s.eta_d)),
        (v_ref, s.eta_d_dot - s.Lambda * e),
        (eta_dot, kin.J * kin.nu),
        (e_dot, eta_dot - s.eta_d_dot),
    ]
    p_r = m.M * v_ref
    p_r_dot = m.M * (s.eta_d_ddot - s.Lambda * e_dot)
    p = kin.J_inv.T * m.M * kin.nu
    E = m.C_eta - m.M_eta_dot
    # matrix times vector first: the same law, without forming the 6 x 6 products of trigonometric entries
    tau_eta = p_r_dot + gradient(m.P, kin.eta) + (E + m.D_eta) * (m.M_eta_inv * p_r) - s.Pi * e - s.Kd * (m.M_eta_inv * (p - p_r))
    return function(
        "tau_inertial_printed", _inputs(m, s), kin.J.T * tau_eta, "eq:controlaw1-inertial", "Proposition 4 as printed (wrong, errata E3).", steps
    )


def derive_controllers(m: Model) -> list[Function]:
    """Both tracking laws (eq. controlaw1, eq. controlaw1-inertial), corrected, and their printed forms (errata E2, E3)."""
    s = controller_symbols(m.dof)
    return [build(m, s) for build in (body_controller, inertial_controller, printed_body_controller, printed_inertial_controller)]
