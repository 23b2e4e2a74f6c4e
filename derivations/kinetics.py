"""Kinetics in the body frame {b}: M, C(nu), D(nu), g(eta) and the potential P(eta).

eq. FossenmodelLagrange:  M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau.
"""

from __future__ import annotations

import sympy as sp

from .kinematics import PLANAR_INDEX, Rzyx, Smtrx
from .vessel_types import Restoring


def _embed6(mat: sp.Matrix) -> sp.Matrix:
    """Place a 3-DOF (surge, sway, yaw) matrix into the 6-DOF index set."""
    out = sp.zeros(6, 6)
    for a, i in enumerate(PLANAR_INDEX):
        for b, j in enumerate(PLANAR_INDEX):
            out[i, j] = mat[a, b]
    return out


def _embed6_vec(vec: sp.Matrix) -> sp.Matrix:
    out = sp.zeros(6, 1)
    for a, i in enumerate(PLANAR_INDEX):
        out[i] = vec[a]
    return out


def rigid_body_mass_matrix(mass: sp.Expr, inertia_cg: sp.Matrix, r_g: sp.Matrix) -> sp.Matrix:
    """Fossen's M_RB about the body origin CO, from the inertia tensor about the CG.

    M_RB = [[m I, -m S(r_g)], [m S(r_g), I_g - m S(r_g)^2]] (parallel-axis theorem),
    the rigid-body part of M in eq. FossenmodelLagrange.
    """
    S = Smtrx(r_g)
    top = sp.Matrix.hstack(mass * sp.eye(3), -mass * S)
    bottom = sp.Matrix.hstack(mass * S, inertia_cg - mass * S * S)
    return sp.Matrix.vstack(top, bottom)


def m2c(M: sp.Matrix, nu: sp.Matrix) -> sp.Matrix:
    """Coriolis-centripetal matrix C(nu) from M by Kirchhoff's equations (eq. Coriolis-centripetal-Body).

    The skew-symmetric form of Fossen's m2c: with M symmetrised and
    a = M11 nu1 + M12 nu2, b = M21 nu1 + M22 nu2,
    C(nu) = [[0, -S(a)], [-S(a), -S(b)]], so C = -C^T and C(nu) nu is Kirchhoff's
    [S(nu2) dT/dnu1; S(nu2) dT/dnu2 + S(nu1) dT/dnu1]. A 3-DOF craft is the 6-DOF
    formula restricted to surge, sway and yaw (this keeps M's off-diagonal terms).
    """
    n = M.shape[0]
    Ms = (M + M.T) / 2
    if n == 3:
        return m2c(_embed6(Ms), _embed6_vec(nu)).extract(list(PLANAR_INDEX), list(PLANAR_INDEX))
    nu1, nu2 = nu[:3, 0], nu[3:, 0]
    a = Ms[:3, :3] * nu1 + Ms[:3, 3:] * nu2
    b = Ms[3:, :3] * nu1 + Ms[3:, 3:] * nu2
    Sa, Sb = Smtrx(a), Smtrx(b)
    return sp.Matrix(sp.BlockMatrix([[sp.zeros(3, 3), -Sa], [-Sa, -Sb]]))


def kirchhoff_force(M: sp.Matrix, nu: sp.Matrix) -> sp.Matrix:
    """Right-hand side of eq. Coriolis-centripetal-Body, from T = nu^T M nu / 2 by differentiation.

    Computed independently of :func:`m2c` (gradient of the kinetic energy, not M nu),
    so that comparing the two is a real check. For 3 DOF the planar motion is
    embedded in 6 DOF; :func:`kirchhoff_planar_residual` gives the out-of-plane
    components, which must vanish.
    """
    n = M.shape[0]
    if n == 3:
        return _kirchhoff_embedded(M, nu).extract(list(PLANAR_INDEX), [0])
    T = (nu.T * M * nu)[0, 0] / 2
    dT = sp.Matrix([sp.diff(T, s) for s in nu])
    nu1, nu2 = nu[:3, 0], nu[3:, 0]
    dT1, dT2 = dT[:3, 0], dT[3:, 0]
    return sp.Matrix.vstack(Smtrx(nu2) * dT1, Smtrx(nu2) * dT2 + Smtrx(nu1) * dT1)


def _kirchhoff_embedded(M: sp.Matrix, nu: sp.Matrix) -> sp.Matrix:
    """Kirchhoff's 6-DOF force for the planar motion nu = [u, v, r] of a 3-DOF M."""
    nu6 = sp.Matrix(sp.symbols("k_u k_v k_w k_p k_q k_r", real=True))
    full = kirchhoff_force(_embed6(M), nu6)
    planar = {nu6[i]: nu[a] for a, i in enumerate(PLANAR_INDEX)}
    return full.xreplace({**{s: 0 for s in nu6}, **planar})


def kirchhoff_planar_residual(M: sp.Matrix, nu: sp.Matrix) -> sp.Matrix:
    """Heave, roll and pitch components of Kirchhoff's force for planar motion (zero if 3 DOF is consistent)."""
    return _kirchhoff_embedded(M, nu).extract([2, 3, 4], [0])


def potential(restoring: Restoring | None, eta: sp.Matrix) -> sp.Expr:
    """Potential energy P(eta) of gravity and buoyancy, satisfying Assumption 1 (assumptionDonaire).

    With z pointing down in {n}: P = -W z_CG + B z_CB, where z_X = z + (R_zyx r_X)_3,
    so J^T dP/deta equals Fossen's g(eta). Zero for a 3-DOF craft or without restoring data.
    """
    if restoring is None or eta.shape[0] == 3:
        return sp.Integer(0)
    z, phi, theta, psi = eta[2], eta[3], eta[4], eta[5]
    R3 = Rzyx(phi, theta, psi)[2, :]
    z_g = z + (R3 * sp.Matrix(restoring.r_g))[0, 0]
    z_b = z + (R3 * sp.Matrix(restoring.r_b))[0, 0]
    return -restoring.W * z_g + restoring.B * z_b


def gvect(restoring: Restoring | None, eta: sp.Matrix) -> sp.Matrix:
    """Fossen's restoring vector g(eta) (eq. FossenmodelLagrange), as in MSS gvect.

    g = [(W-B) s_th, -(W-B) c_th s_phi, -(W-B) c_th c_phi,
         -(y_g W - y_b B) c_th c_phi + (z_g W - z_b B) c_th s_phi,
          (z_g W - z_b B) s_th + (x_g W - x_b B) c_th c_phi,
         -(x_g W - x_b B) c_th s_phi - (y_g W - y_b B) s_th].
    Written from Fossen's formula, not from P, so Assumption 1 is a real check.
    """
    n = eta.shape[0]
    if restoring is None or n == 3:
        return sp.zeros(n, 1)
    W, B = restoring.W, restoring.B
    xg, yg, zg = restoring.r_g
    xb, yb, zb = restoring.r_b
    phi, theta = eta[3], eta[4]
    sth, cth = sp.sin(theta), sp.cos(theta)
    sphi, cphi = sp.sin(phi), sp.cos(phi)
    return sp.Matrix(
        [
            (W - B) * sth,
            -(W - B) * cth * sphi,
            -(W - B) * cth * cphi,
            -(yg * W - yb * B) * cth * cphi + (zg * W - zb * B) * cth * sphi,
            (zg * W - zb * B) * sth + (xg * W - xb * B) * cth * cphi,
            -(xg * W - xb * B) * cth * sphi - (yg * W - yb * B) * sth,
        ]
    )


def gradient(expr: sp.Expr, q: sp.Matrix) -> sp.Matrix:
    """Column vector d expr / d q."""
    return sp.Matrix([sp.diff(expr, s) for s in q])
