"""The rows of the identity catalog for section III: the body-frame and inertial-frame models.

Each row checks one identity that the paper's port-Hamiltonian models rely on, for
one craft: symbolically where that is cheap (polynomial identities in nu),
otherwise numerically at the seeded samples of :mod:`derivations.identity_samples`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp

from . import reproducible as rp
from .identity_registry import Identity, registrar
from .identity_residuals import matvec, norm, quad, rel, symbolic_zero
from .identity_samples import SAMPLES, Samples
from .inertial import hamiltonian_inertial
from .kinetics import gradient, kirchhoff_force, kirchhoff_planar_residual
from .model import Model

#: The rows, in the order of the catalog.
ROWS: list[Identity] = []
identity = registrar(ROWS)


# ------------------------------------------------------------------ body frame


@identity("eq:FossenmodelLagrange/M", "M = M^T > 0", "exact symmetry, eigenvalues")
def _m_spd(m: Model, s: Samples) -> tuple[float, str]:
    asym = float(np.max(np.abs(s.M - s.M.T))) / float(np.max(np.abs(s.M)))
    eig = rp.eigvalsh(s.M)
    return (asym if eig[0] > 0 else float("inf")), f"lambda_min(M) = {eig[0]:.6g}"


@identity("eq:FossenmodelLagrange/J-inv", "J(eta) J^-1(eta) = I (closed-form J^-1)")
def _j_inv(m: Model, s: Samples) -> tuple[float, str]:
    eye = np.broadcast_to(np.eye(m.dof), s.J.shape)
    return rel(rp.einsum("nij,njk->nik", s.J, s.J_inv), eye, np.ones(len(s.J))), ""


@identity("eq:Coriolis-centripetal-Body/skew", "C(nu) = -C(nu)^T", "symbolic")
def _c_skew(m: Model, s: Samples) -> tuple[float, str]:
    return symbolic_zero(m.C + m.C.T)


@identity(
    "eq:Coriolis-centripetal-Body",
    "C(nu) nu = [S(nu2) dT/dnu1; S(nu2) dT/dnu2 + S(nu1) dT/dnu1], T = nu^T M nu / 2 (Kirchhoff)",
    "symbolic",
)
def _kirchhoff(m: Model, s: Samples) -> tuple[float, str]:
    err, detail = symbolic_zero(m.C * m.kin.nu - kirchhoff_force(m.M, m.kin.nu))
    if m.dof == 3 and err == 0.0:
        err, detail = symbolic_zero(kirchhoff_planar_residual(m.M, m.kin.nu))
        detail = "exact; heave/roll/pitch components of planar motion vanish" if err == 0.0 else detail
    return err, detail


@identity("eq:Coriolis-centripetal-Body/workless", "nu^T C(nu) nu = 0", "symbolic")
def _c_workless(m: Model, s: Samples) -> tuple[float, str]:
    return symbolic_zero(m.kin.nu.T * m.C * m.kin.nu)


@identity(
    "eq:FossenmodelLagrange/D",
    "sym(D(nu)) > 0 at nu = 0 and sampled nu (sym(D) + Kd > 0 for a file with dissipative: false)",
    f"eigenvalues, {SAMPLES + 1} points",
)
def _d_pd(m: Model, s: Samples) -> tuple[float, str]:
    nus = np.vstack([np.zeros((1, m.dof)), s.nu])
    D = s.eval("damping", nus)
    eig = rp.eigvalsh((D + np.transpose(D, (0, 2, 1))) / 2)[:, 0]
    if not m.vessel.dissipative:  # the file states that sym D is indefinite somewhere: Kd must dominate it
        Kd = m.vessel.gains.Kd
        eig_kd = rp.eigvalsh((D + np.transpose(D, (0, 2, 1))) / 2 + (Kd + Kd.T) / 2)[:, 0]
        ok = eig_kd.min() > 0  # that sym D is indefinite somewhere is the validator's check (at its own samples)
        return (0.0 if ok else float("inf")), (
            f"not dissipative, as stated: min lambda_min(sym D) = {eig.min():.4g}; min lambda_min(sym D + Kd) = {eig_kd.min():.6g}"
        )
    if m.vessel.semidefinite_at_rest:  # the file states that D(0) is only semi-definite
        ok = eig[0] >= -1e-12 * np.abs(D[0]).max() and eig[1:].min() > 0
        return (0.0 if ok else float("inf")), f"lambda_min(sym D(0)) = {eig[0]:.3g} (semi-definite at rest, as stated); min over nu != 0: {eig[1:].min():.6g}"
    return (0.0 if eig.min() > 0 else float("inf")), f"min lambda_min(sym D) = {eig.min():.6g}"


@identity("assumptionDonaire", "J^T(eta) dP/deta = g(eta) (Assumption 1)")
def _assumption1(m: Model, s: Samples) -> tuple[float, str]:
    dP = s.raw(gradient(m.P, m.kin.eta), [m.kin.eta], s.eta)[:, :, 0]
    g = s.eval("restoring", s.eta)[:, :, 0]
    lhs = rp.einsum("nji,nj->ni", s.J, dP)
    if not np.any(g) and not np.any(lhs):
        return 0.0, "g = 0, P = 0"
    return rel(lhs, g), ""


@identity("eq:pH-body", "eq. pH-body with p_b = M nu equals eq. FossenmodelLagrange: eta_dot = J nu, p_b_dot = tau - C nu - D nu - g")
def _ph_body(m: Model, s: Samples) -> tuple[float, str]:
    f = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    C = s.eval("coriolis", s.nu)
    D = s.eval("damping", s.nu)
    g = s.eval("restoring", s.eta)[:, :, 0]
    fossen = np.hstack([matvec(s.J, s.nu), s.tau - matvec(C + D, s.nu) - g])
    return rel(f, fossen), ""


@identity("eq:pH-body-Hamiltonian/power", "dH/dt = -nu^T D(nu) nu + nu^T tau along eq. pH-body")
def _power_body(m: Model, s: Samples) -> tuple[float, str]:
    H = m.functions["H_body"].flat()[0, 0]  # the steps (nu = M^-1 p_b) substituted
    grad = sp.Matrix.vstack(gradient(H, m.kin.eta), gradient(H, m.p_b))
    dH = s.raw(grad, [m.kin.eta, m.p_b], s.eta, s.p_b)[:, :, 0]
    f = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    lhs = np.sum(dH * f, axis=1)
    D = s.eval("damping", s.nu)
    rhs = -quad(s.nu, D, s.nu) + np.sum(s.nu * s.tau, axis=1)
    scale = np.abs(quad(s.nu, D, s.nu)) + np.abs(np.sum(s.nu * s.tau, axis=1))
    return rel(lhs[:, None], rhs[:, None], scale), ""


# ------------------------------------------------------------------ inertial frame


@identity("eq:Diffeo-body-inertial", "p = J^-T p_b = M_eta(eta) eta_dot")
def _diffeo(m: Model, s: Samples) -> tuple[float, str]:
    M_eta = s.eval("M_eta", s.eta)
    return rel(s.p, matvec(M_eta, s.eta_dot)), ""


@identity("eq:pH-inertial-Hamiltonian/inverse", "M_eta(eta) (J M^-1 J^T) = I (closed-form M_eta^-1)")
def _meta_inv(m: Model, s: Samples) -> tuple[float, str]:
    prod = rp.einsum("nij,njk->nik", s.eval("M_eta", s.eta), s.eval("M_eta_inv", s.eta))
    return rel(prod, np.broadcast_to(np.eye(m.dof), prod.shape), np.ones(len(prod))), ""


@identity("eq:FossenmodelLagrange-intertial", "frame consistency: eta_ddot of eq. FossenmodelLagrange-intertial = J_dot nu + J nu_dot of the body model")
def _frames(m: Model, s: Samples) -> tuple[float, str]:
    M_eta_inv = s.eval("M_eta_inv", s.eta)
    C_eta = s.eval("C_eta", s.eta, s.eta_dot)
    D_eta = s.eval("D_eta", s.eta, s.eta_dot)
    g_eta = s.eval("g_eta", s.eta)[:, :, 0]
    tau_eta = rp.einsum("nji,nj->ni", s.J_inv, s.tau)
    eta_ddot_n = matvec(M_eta_inv, tau_eta - matvec(C_eta + D_eta, s.eta_dot) - g_eta)
    C = s.eval("coriolis", s.nu)
    D = s.eval("damping", s.nu)
    g = s.eval("restoring", s.eta)[:, :, 0]
    nu_dot = rp.solve(s.M, (s.tau - matvec(C + D, s.nu) - g)[..., None])[..., 0]
    J_dot = s.raw(m.kin.J_dot, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)
    eta_ddot_b = matvec(J_dot, s.nu) + matvec(s.J, nu_dot)
    return rel(eta_ddot_n, eta_ddot_b), ""


def _kinetic_gradient(m: Model, s: Samples) -> np.ndarray:
    """d/deta (eta_dot^T M_eta(eta) eta_dot / 2) at fixed eta_dot, by symbolic differentiation of M_eta."""
    grad = sp.Matrix([(m.kin.eta_dot.T * dM * m.kin.eta_dot)[0, 0] / 2 for dM in m.dM_eta])
    return s.raw(grad, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)[:, :, 0]


@identity("eq:CoriolisInertial", "C_eta eta_dot = M_eta_dot eta_dot - d/deta (eta_dot^T M_eta eta_dot / 2)")
def _coriolis_inertial(m: Model, s: Samples) -> tuple[float, str]:
    C_eta = s.eval("C_eta", s.eta, s.eta_dot)
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    lhs = matvec(C_eta, s.eta_dot)
    grad = _kinetic_gradient(m, s)
    rhs = matvec(M_dot, s.eta_dot) - grad
    # the size of the terms, not of the result: for a craft with equal surge and sway mass both sides vanish
    # identically and max(|lhs|, |rhs|) would compare rounding noise with itself
    scale = (norm(C_eta) + norm(M_dot)) * norm(s.eta_dot) * m.dof + norm(grad)
    return rel(lhs, rhs, scale), ""


@identity("eq:CoriolisInertial/workless", "eta_dot^T F_gr = 0, F_gr = M_eta_dot eta_dot / 2 - d/deta (eta_dot^T M_eta eta_dot / 2)")
def _fgr_workless(m: Model, s: Samples) -> tuple[float, str]:
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    F_gr = matvec(M_dot, s.eta_dot) / 2 - _kinetic_gradient(m, s)
    work = np.sum(s.eta_dot * F_gr, axis=1)
    scale = norm(s.eta_dot) * (norm(matvec(M_dot, s.eta_dot)) + norm(F_gr)) * m.dof
    return rel(work[:, None], np.zeros_like(work)[:, None], scale), ""


@identity(
    "eq:Cortiolis-Smatrix/Mdot-2C",
    "C_eta + C_eta^T = M_eta_dot, in the three forms the paper uses: eta_dot^T (M_eta_dot - 2 C_eta) eta_dot = 0; "
    "E + E^T = -M_eta_dot with E = C_eta - M_eta_dot (at eta_dot = M_eta^-1 p); S^H_eta = E + M_eta_dot / 2 skew-symmetric",
)
def _mdot_2c(m: Model, s: Samples) -> tuple[float, str]:
    """One identity, checked on each generated function that carries it (C_eta, E, S_H): a restatement is one row."""
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    A = M_dot - 2 * s.eval("C_eta", s.eta, s.eta_dot)
    q = quad(s.eta_dot, A, s.eta_dot)
    scale = norm(s.eta_dot) ** 2 * norm(A) * m.dof**2
    quadratic = rel(q[:, None], np.zeros_like(q)[:, None], scale)
    E = s.eval("E", s.eta, s.p)
    e_sym = rel(E + np.transpose(E, (0, 2, 1)), -M_dot)
    S = s.eval("S_H", s.eta, s.p)
    s_skew = rel(S, -np.transpose(S, (0, 2, 1)))
    return max(quadratic, e_sym, s_skew), f"quadratic form {quadratic:.1e}, E {e_sym:.1e}, S^H {s_skew:.1e}"


def _skew_check(name: str, args: Callable[[Samples], tuple[np.ndarray, ...]]) -> Callable[[Model, Samples], tuple[float, str]]:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        S = s.eval(name, *args(s))
        return rel(S, -np.transpose(S, (0, 2, 1))), ""

    return check


identity("eq:SlLagrangian/skew", "S^L_eta (Christoffel, eq. SlLagrangian) is skew-symmetric")(
    _skew_check("S_L_christoffel", lambda s: (s.eta, s.eta_dot))
)
identity("eq:SlLagrangian/alt-skew", "the alternative S^L_eta printed after eq. SlLagrangian is skew-symmetric")(
    _skew_check("S_L_alt", lambda s: (s.eta, s.eta_dot))
)


@identity("eq:Cortiolis-Smatrix/christoffel", "C_eta eta_dot = (M_eta_dot / 2 + S^L_eta) eta_dot with the Christoffel S^L")
def _cs_christoffel(m: Model, s: Samples) -> tuple[float, str]:
    C_eta = s.eval("C_eta", s.eta, s.eta_dot)
    lhs = matvec(C_eta, s.eta_dot)
    A = s.eval("M_eta_dot", s.eta, s.eta_dot) / 2 + s.eval("S_L_christoffel", s.eta, s.eta_dot)
    scale = (norm(C_eta) + norm(A)) * norm(s.eta_dot) * m.dof  # the terms' size (both sides vanish for equal surge and sway mass)
    return rel(lhs, matvec(A, s.eta_dot), scale), ""


@identity("eq:Cortiolis-Smatrix/alt", "C_eta = M_eta_dot / 2 + S^L_eta with the alternative S^L (as matrices)")
def _cs_alt(m: Model, s: Samples) -> tuple[float, str]:
    lhs = s.eval("C_eta", s.eta, s.eta_dot)
    rhs = s.eval("M_eta_dot", s.eta, s.eta_dot) / 2 + s.eval("S_L_alt", s.eta, s.eta_dot)
    return rel(lhs, rhs), ""


def _body_field_in_inertial(m: Model, s: Samples) -> np.ndarray:
    """[eta_dot; p_dot] from the body model: p_dot = d/dt(J^-T) p_b + J^-T p_b_dot."""
    fb = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    n = m.dof
    J_inv_dot = s.raw(m.kin.J_inv_dot, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)
    p_dot = rp.einsum("nji,nj->ni", J_inv_dot, s.p_b) + rp.einsum("nji,nj->ni", s.J_inv, fb[:, n:])
    return np.hstack([fb[:, :n], p_dot])


@identity("eq:pH-inertial", "eq. pH-inertial gives the body model's vector field in (eta, p = J^-T p_b)")
def _ph_inertial(m: Model, s: Samples) -> tuple[float, str]:
    return rel(s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0], _body_field_in_inertial(m, s)), ""


@identity("eq:pH-inertial-alternative", "Proposition 2's form, with E = C_eta - M_eta_dot, gives the vector field of eq. pH-inertial")
def _ph_alt(m: Model, s: Samples) -> tuple[float, str]:
    f_alt = s.eval("f_alternative", s.eta, s.p, s.tau)[:, :, 0]
    return rel(f_alt, s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0]), ""


@identity("eq:pH-inertial-alternative/SH-SL", "S^H_eta(eta, p) = alternative S^L_eta(eta, M_eta^-1 p)")
def _sh_sl(m: Model, s: Samples) -> tuple[float, str]:
    return rel(s.eval("S_H", s.eta, s.p), s.eval("S_L_alt", s.eta, s.eta_dot)), ""


@identity("eq:pH-inertial-Hamiltonian", "H(eta, p_b) = H_eta(eta, J^-T p_b), H_eta = p^T M_eta^-1 p / 2 + P as printed")
def _h_equal(m: Model, s: Samples) -> tuple[float, str]:
    printed = s.raw(sp.Matrix([[hamiltonian_inertial(m.M_eta_inv, m.p, m.P)]]), [m.kin.eta, m.p], s.eta, s.p)
    H_b = s.eval("H_body", s.eta, s.p_b)
    return max(rel(H_b, printed), rel(s.eval("H_inertial", s.eta, s.p), printed)), ""
