"""The CasADi peer: the benchmarked functions written as a CasADi user would write them.

Written from the vessel data only (the numeric M, the damping entries D(nu), the restoring data
W, B, r_g, r_b, and J(eta) in zyx Euler angles), and from the paper's control laws as corrected in
docs/errata.md (E2, E3): it does not use the SymPy derivation, the toolchain's printer or its generated
.casadi files. Derivatives are CasADi's: f_body by ``ca.gradient`` of the Hamiltonian, the time
derivatives of the laws (p_r_dot, J_dot, M_eta_dot) by ``ca.jtimes`` along the measured motion.
Every Function is built in SX with ``cse=True``.

Inputs in the order of generated/<v>/c/<v>.h: vectors are (n, 1) columns, gains (n, n) matrices
(CasADi's C code takes matrices column-major). Units and frames as there: eta in {n} (m, rad), nu in
{b} (m/s, rad/s), tau in {b} (N, N m).

    M_eta(eta)                                  J^-T M J^-1
    f_body(eta, p_b, tau)                       [eta_dot; p_b_dot] of eq. pH-body
    tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd)       Proposition 3, corrected (E2)
    tau_inertial(eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lambda, Pi, Kd)   Proposition 4, corrected (E3)
"""

from __future__ import annotations

import math
from collections.abc import Callable

import casadi as ca
import numpy as np
import sympy as sp
from marine_ph.derivations.vessel import Vessel

from bench.peer_expr import ANGLES, translate

#: The functions every peer implements, in this order.
FUNCTIONS = ("M_eta", "f_body", "tau_body", "tau_inertial")


def to_casadi(expr: sp.Expr, symbols: dict[sp.Symbol, ca.SX]) -> ca.SX:
    """A damping entry of the vessel file (numbers, velocities, + * ** and abs) as a CasADi SX expression."""
    return translate(expr, symbols.__getitem__, ca.SX, ca.fabs, "CasADi")


def _skew(a: ca.SX) -> ca.SX:
    return ca.vertcat(ca.horzcat(0, -a[2], a[1]), ca.horzcat(a[2], 0, -a[0]), ca.horzcat(-a[1], a[0], 0))


class CasadiModel:
    """M, M^-1 (numeric), J(eta), J^-1(eta), C(nu), D(nu), g(eta), P(eta) of one craft in CasADi SX."""

    def __init__(self, vessel: Vessel):
        self.n = n = vessel.dof
        self.M = np.array(vessel.M.tolist(), dtype=float)
        self.M_inv = np.linalg.inv(self.M)
        self._D_entries = vessel.D
        self._nu_symbols = list(vessel.nu)
        self.restoring = vessel.restoring
        if n not in ANGLES:
            raise ValueError(f"dof must be 3 or 6, not {n}")

    def J(self, eta: ca.SX) -> tuple[ca.SX, ca.SX]:
        """J(eta) and its closed-form inverse (Fossen: Rz for 3 DOF; blockdiag(Rzyx, Tzyx) for 6 DOF)."""
        if self.n == 3:
            c, s = ca.cos(eta[2]), ca.sin(eta[2])
            R = ca.vertcat(ca.horzcat(c, -s, 0), ca.horzcat(s, c, 0), ca.horzcat(0, 0, 1))
            return R, R.T
        phi, th, psi = eta[3], eta[4], eta[5]
        cf, sf, ct, st, cp, sp_ = ca.cos(phi), ca.sin(phi), ca.cos(th), ca.sin(th), ca.cos(psi), ca.sin(psi)
        R = ca.vertcat(
            ca.horzcat(cp * ct, -sp_ * cf + cp * st * sf, sp_ * sf + cp * cf * st),
            ca.horzcat(sp_ * ct, cp * cf + sf * st * sp_, -cp * sf + st * sp_ * cf),
            ca.horzcat(-st, ct * sf, ct * cf),
        )
        tt = ca.tan(th)
        T = ca.vertcat(ca.horzcat(1, sf * tt, cf * tt), ca.horzcat(0, cf, -sf), ca.horzcat(0, sf / ct, cf / ct))
        T_inv = ca.vertcat(ca.horzcat(1, 0, -st), ca.horzcat(0, cf, ct * sf), ca.horzcat(0, -sf, ct * cf))
        return ca.diagcat(R, T), ca.diagcat(R.T, T_inv)

    def C(self, nu: ca.SX) -> ca.SX:
        """Coriolis-centripetal C(nu) from M (Fossen's m2c, skew form; 3 DOF keeps M's off-diagonal terms)."""
        Ms = (self.M + self.M.T) / 2
        if self.n == 3:
            a1 = ca.mtimes(ca.DM(Ms[0:1, :]), nu)
            a2 = ca.mtimes(ca.DM(Ms[1:2, :]), nu)
            return ca.vertcat(ca.horzcat(0, 0, -a2), ca.horzcat(0, 0, a1), ca.horzcat(a2, -a1, 0))
        a = ca.mtimes(ca.DM(Ms[:3, :3]), nu[:3]) + ca.mtimes(ca.DM(Ms[:3, 3:]), nu[3:])
        b = ca.mtimes(ca.DM(Ms[3:, :3]), nu[:3]) + ca.mtimes(ca.DM(Ms[3:, 3:]), nu[3:])
        Z = ca.SX.zeros(3, 3)
        return ca.vertcat(ca.horzcat(Z, -_skew(a)), ca.horzcat(-_skew(a), -_skew(b)))

    def D(self, nu: ca.SX) -> ca.SX:
        """D(nu) from the damping entries of the vessel file."""
        symbols = {s: nu[i] for i, s in enumerate(self._nu_symbols)}
        rows = [ca.horzcat(*[to_casadi(self._D_entries[i, j], symbols) for j in range(self.n)]) for i in range(self.n)]
        return ca.vertcat(*rows)

    def g(self, eta: ca.SX) -> ca.SX:
        """Restoring forces g(eta) in {b} (Fossen's gvect; zero for 3 DOF or without restoring data)."""
        if self.n == 3 or self.restoring is None:
            return ca.SX.zeros(self.n, 1)
        r = self.restoring
        W, B = float(r.W), float(r.B)
        xg, yg, zg = (float(c) for c in r.r_g)
        xb, yb, zb = (float(c) for c in r.r_b)
        sth, cth, sphi, cphi = ca.sin(eta[4]), ca.cos(eta[4]), ca.sin(eta[3]), ca.cos(eta[3])
        return ca.vertcat(
            (W - B) * sth,
            -(W - B) * cth * sphi,
            -(W - B) * cth * cphi,
            -(yg * W - yb * B) * cth * cphi + (zg * W - zb * B) * cth * sphi,
            (zg * W - zb * B) * sth + (xg * W - xb * B) * cth * cphi,
            -(xg * W - xb * B) * cth * sphi - (yg * W - yb * B) * sth,
        )

    def P(self, eta: ca.SX) -> ca.SX:
        """Potential energy of gravity and buoyancy, z down: P = -W z_g + B z_b, z_X = z + (R r_X)_3."""
        if self.n == 3 or self.restoring is None:
            return ca.SX(0)
        r = self.restoring
        J, _ = self.J(eta)
        R3 = J[2, 0:3]
        z_g = eta[2] + ca.mtimes(R3, ca.DM([float(c) for c in r.r_g]))
        z_b = eta[2] + ca.mtimes(R3, ca.DM([float(c) for c in r.r_b]))
        return -float(r.W) * z_g + float(r.B) * z_b

    def error(self, eta: ca.SX, eta_d: ca.SX) -> ca.SX:
        """eta~ = eta - eta_d, angles wrapped to [-pi, pi) (Fossen's ssa; CasADi's floor has derivative 0)."""
        e = eta - eta_d
        parts = []
        for i in range(self.n):
            if i in ANGLES[self.n]:
                parts.append(e[i] - 2 * math.pi * ca.floor((e[i] + math.pi) / (2 * math.pi)))
            else:
                parts.append(e[i])
        return ca.vertcat(*parts)


def build(vessel: Vessel, prefix: str = "peer") -> dict[str, ca.Function]:
    """The four benchmarked functions as CasADi Functions named ``<prefix>_<fn>``, cse enabled."""
    m = CasadiModel(vessel)
    n = m.n
    opts = {"cse": True}
    sym = ca.SX.sym
    eta, nu, p_b, tau = sym("eta", n), sym("nu", n), sym("p_b", n), sym("tau", n)
    eta_d, eta_d_dot, eta_d_ddot = sym("eta_d", n), sym("eta_d_dot", n), sym("eta_d_ddot", n)
    Lam, Pi, Kd = sym("Lambda", n, n), sym("Pi", n, n), sym("Kd", n, n)
    J, J_inv = m.J(eta)
    M, M_inv = ca.DM(m.M), ca.DM(m.M_inv)
    out: dict[str, ca.Function] = {}

    M_eta = ca.mtimes([J_inv.T, M, J_inv])
    out["M_eta"] = ca.Function(f"{prefix}_M_eta", [eta], [M_eta], ["eta"], ["M_eta"], opts)

    # Body pH model: H = p_b^T M^-1 p_b / 2 + P, eta_dot = J dH/dp_b, p_b_dot = -J^T dH/deta - (C + D) dH/dp_b + tau
    H = 0.5 * ca.mtimes([p_b.T, M_inv, p_b]) + m.P(eta)
    dH_dp, dH_deta = ca.gradient(H, p_b), ca.gradient(H, eta)
    f_body = ca.vertcat(ca.mtimes(J, dH_dp), -ca.mtimes(J.T, dH_deta) - ca.mtimes(m.C(dH_dp) + m.D(dH_dp), dH_dp) + tau)
    out["f_body"] = ca.Function(f"{prefix}_f_body", [eta, p_b, tau], [f_body], ["eta", "p_b", "tau"], ["f"], opts)

    law_in = [eta, nu, eta_d, eta_d_dot, eta_d_ddot, Lam, Pi, Kd]
    law_names = ["eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"]
    e = m.error(eta, eta_d)
    v_ref = eta_d_dot - ca.mtimes(Lam, e)
    eta_dot = ca.mtimes(J, nu)  # measured
    wrt, along = ca.vertcat(eta, eta_d, eta_d_dot), ca.vertcat(eta_dot, eta_d_dot, eta_d_ddot)
    C, D, g = m.C(nu), m.D(nu), m.g(eta)

    # Proposition 3 (E2): p_r = M J^-1 (eta_d_dot - Lambda e); tau = p_r_dot + g + (C + D) M^-1 p_r - J^T Pi e - Kd M^-1 (p_b - p_r)
    nu_r = ca.mtimes(J_inv, v_ref)  # M^-1 p_r
    nu_r_dot = ca.jtimes(nu_r, wrt, along)
    tau_b = ca.mtimes(M, nu_r_dot) + g + ca.mtimes(C + D, nu_r) - ca.mtimes([J.T, Pi, e]) - ca.mtimes(Kd, nu - nu_r)
    out["tau_body"] = ca.Function(f"{prefix}_tau_body", law_in, [tau_b], law_names, ["tau"], opts)

    # Proposition 4 (E3): p_r = M_eta (eta_d_dot - Lambda e), E = C_eta - M_eta_dot, D^H = J^-T D J^-1; tau = J^T tau_eta
    p_r = ca.mtimes(M_eta, v_ref)
    p_r_dot = ca.jtimes(p_r, wrt, along)
    J_dot = ca.reshape(ca.jtimes(ca.vec(J), eta, eta_dot), n, n)
    M_eta_dot = ca.reshape(ca.jtimes(ca.vec(M_eta), eta, eta_dot), n, n)
    C_eta = ca.mtimes([J_inv.T, C - ca.mtimes([M, J_inv, J_dot]), J_inv])
    D_eta = ca.mtimes([J_inv.T, D, J_inv])
    dP = ca.mtimes(J_inv.T, g)  # dP/deta = J^-T g (Fossen's g_eta)
    tau_eta = p_r_dot + dP + ca.mtimes(C_eta - M_eta_dot + D_eta, v_ref) - ca.mtimes(Pi, e) - ca.mtimes(Kd, eta_dot - v_ref)
    out["tau_inertial"] = ca.Function(f"{prefix}_tau_inertial", law_in, [ca.mtimes(J.T, tau_eta)], law_names, ["tau"], opts)
    return out


def call(fn: ca.Function, args: list[np.ndarray]) -> np.ndarray:
    """One point: vectors (n,), gains (n, n) row-major as NumPy arrays -> the output, flattened row-major."""
    res = fn(*[np.asarray(a, dtype=float) for a in args])
    return np.asarray(res).reshape(fn.size1_out(0), fn.size2_out(0)).reshape(-1)


def batch_function(fn: ca.Function, batch: int) -> Callable[..., np.ndarray]:
    """Function.map over ``batch`` points (serial): args stacked as columns (n, N), gains as (n, n N)."""
    return fn.map(batch)
