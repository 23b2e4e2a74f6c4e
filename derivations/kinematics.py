"""Kinematics of a marine craft: eta_dot = J(eta) nu (eq. FossenmodelLagrange).

Names follow Fossen's MSS toolbox (Smtrx, Rzyx, Tzyx). For 3 DOF the craft
moves in the horizontal plane, eta = [x, y, psi], nu = [u, v, r], and J is the
rotation about the z axis. For 6 DOF, eta = [x, y, z, phi, theta, psi] with
zyx Euler angles, nu = [u, v, w, p, q, r], and J = blockdiag(R_zyx, T_Theta),
which is defined for |theta| < pi/2.

J^-1 is always the closed form, never a symbolic matrix inverse.

Time derivatives are taken through the structure of the rotation group, not
entry by entry: R_dot = R S(omega) with omega = nu_2 the body angular rate, so
Omega = J^-1 J_dot = blockdiag(S(nu_2), T^-1 T_dot) is a short closed form in
(eta, nu), and J_dot = J Omega, (J^-1)_dot = -Omega J^-1. The chain-rule forms
``J_dot`` and ``J_inv_dot`` (along eta_dot) are kept as the references that the
identity catalog checks the structured forms against.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

ETA_NAMES = {3: ("x", "y", "psi"), 6: ("x", "y", "z", "phi", "theta", "psi")}
NU_NAMES = {3: ("u", "v", "r"), 6: ("u", "v", "w", "p", "q", "r")}
#: Indices of the 3-DOF coordinates inside the 6-DOF ones (surge, sway, yaw).
PLANAR_INDEX = (0, 1, 5)
#: Which entries of eta are angles (wrapped with ssa).
ANGLE_MASK = {3: (False, False, True), 6: (False, False, False, True, True, True)}


def Smtrx(a: sp.Matrix) -> sp.Matrix:
    """Skew-symmetric cross-product matrix S(a), S(a) b = a x b (paper's S_x)."""
    return sp.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def Rzyx(phi: sp.Expr, theta: sp.Expr, psi: sp.Expr) -> sp.Matrix:
    """Rotation matrix from {b} to {n} for zyx Euler angles (eq. FossenmodelLagrange)."""
    cphi, sphi = sp.cos(phi), sp.sin(phi)
    cth, sth = sp.cos(theta), sp.sin(theta)
    cpsi, spsi = sp.cos(psi), sp.sin(psi)
    return sp.Matrix(
        [
            [cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth],
            [spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi],
            [-sth, cth * sphi, cth * cphi],
        ]
    )


def Tzyx(phi: sp.Expr, theta: sp.Expr) -> sp.Matrix:
    """Euler-angle rate transformation Theta_dot = T(Theta) nu_2, |theta| < pi/2."""
    cphi, sphi = sp.cos(phi), sp.sin(phi)
    cth, tth = sp.cos(theta), sp.tan(theta)
    return sp.Matrix([[1, sphi * tth, cphi * tth], [0, cphi, -sphi], [0, sphi / cth, cphi / cth]])


def Tzyx_inv(phi: sp.Expr, theta: sp.Expr) -> sp.Matrix:
    """Closed-form inverse of :func:`Tzyx`: nu_2 = T^-1(Theta) Theta_dot."""
    cphi, sphi = sp.cos(phi), sp.sin(phi)
    cth, sth = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[1, 0, -sth], [0, cphi, cth * sphi], [0, -sphi, cth * cphi]])


def Rz(psi: sp.Expr) -> sp.Matrix:
    """Planar rotation about z, the 3-DOF J(eta)."""
    return sp.Matrix([[sp.cos(psi), -sp.sin(psi), 0], [sp.sin(psi), sp.cos(psi), 0], [0, 0, 1]])


def blockdiag(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    return sp.diag(a, b)


#: S(e_3) restricted to (surge, sway, yaw): the 3-DOF J^-1 dJ/dpsi.
PLANAR_GENERATOR = sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 0]])


def euler_rate_generators(phi: sp.Expr, theta: sp.Expr) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """T^-1 dT/dphi, T^-1 dT/dtheta, T^-1 dT/dpsi of :func:`Tzyx` in closed form (eq. FossenmodelLagrange).

    T^-1 dT/dphi = S(e_1); T^-1 dT/dtheta = t c^T with t = (1, sin(phi) tan(theta), cos(phi) tan(theta))
    (the first row of T) and c = (0, sin(phi), cos(phi)); T does not depend on psi.
    """
    sphi, cphi, tth = sp.sin(phi), sp.cos(phi), sp.tan(theta)
    t = sp.Matrix([1, sphi * tth, cphi * tth])
    c = sp.Matrix([0, sphi, cphi])
    return Smtrx(sp.Matrix([1, 0, 0])), t * c.T, sp.zeros(3, 3)


def rotation_generators(phi: sp.Expr, theta: sp.Expr) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """R^T dR/dTheta_j = S(b_j) of :func:`Rzyx`, b_j the j-th column of T^-1 (eq. FossenmodelLagrange).

    From R_dot = R S(omega) and omega = T^-1(Theta) Theta_dot.
    """
    Ti = Tzyx_inv(phi, theta)
    return tuple(Smtrx(Ti[:, j]) for j in range(3))  # type: ignore[return-value]


def body_rate_generator(eta: sp.Matrix, nu: sp.Matrix) -> sp.Matrix:
    """Omega(eta, nu) = J^-1 J_dot along eta_dot = J(eta) nu (eq. FossenmodelLagrange), in closed form.

    3 DOF: Omega = r S(e_3) in (surge, sway, yaw). 6 DOF: Omega = blockdiag(S(nu_2), T^-1 T_dot) with
    R_dot = R S(nu_2) and T^-1 T_dot = phi_dot S(e_1) + theta_dot t c^T (:func:`euler_rate_generators`),
    phi_dot = p + (q sin(phi) + r cos(phi)) tan(theta), theta_dot = q cos(phi) - r sin(phi).
    """
    if len(eta) == 3:
        return nu[2] * PLANAR_GENERATOR
    phi, theta = eta[3], eta[4]
    p, q, r = nu[3], nu[4], nu[5]
    g_phi, g_theta, _ = euler_rate_generators(phi, theta)
    phi_dot = p + (q * sp.sin(phi) + r * sp.cos(phi)) * sp.tan(theta)
    theta_dot = q * sp.cos(phi) - r * sp.sin(phi)
    return blockdiag(Smtrx(nu[3:, 0]), phi_dot * g_phi + theta_dot * g_theta)


def coordinate_generators(eta: sp.Matrix) -> tuple[sp.Matrix, ...]:
    """Omega_j(eta) = J^-1 dJ/deta_j for every coordinate j, in closed form (eq. FossenmodelLagrange).

    Zero for the positions; for the angles blockdiag(S(b_j), T^-1 dT/dTheta_j) (6 DOF,
    :func:`rotation_generators`, :func:`euler_rate_generators`), S(e_3) for the 3-DOF heading.
    """
    n = len(eta)
    if n == 3:
        return (sp.zeros(3, 3), sp.zeros(3, 3), PLANAR_GENERATOR)
    rot = rotation_generators(eta[3], eta[4])
    eul = euler_rate_generators(eta[3], eta[4])
    return (sp.zeros(6, 6),) * 3 + tuple(blockdiag(a, b) for a, b in zip(rot, eul))


@dataclass(frozen=True)
class Kinematics:
    """Symbols and the kinematic matrices of one craft.

    ``eta``, ``nu``, ``eta_dot`` are column vectors of symbols; ``J``, ``J_inv``
    are the transformation and its closed-form inverse; ``J_dot`` and
    ``J_inv_dot`` are their time derivatives along ``eta_dot`` by the chain rule
    (the references). ``Omega`` = J^-1 J_dot along eta_dot = J nu, over ``eta``
    and ``nu`` (:func:`body_rate_generator`), and ``dOmega`` = (J^-1 dJ/deta_j)_j
    over ``eta`` (:func:`coordinate_generators`) are the structured forms:
    J_dot = J Omega, (J^-1)_dot = -Omega J^-1, dJ^-1/deta_j = -Omega_j J^-1.
    """

    dof: int
    eta: sp.Matrix
    nu: sp.Matrix
    eta_dot: sp.Matrix
    J: sp.Matrix
    J_inv: sp.Matrix
    dJ_inv: tuple[sp.Matrix, ...]
    J_dot: sp.Matrix
    J_inv_dot: sp.Matrix
    Omega: sp.Matrix
    dOmega: tuple[sp.Matrix, ...]

    @property
    def J_inv_dot_body(self) -> sp.Matrix:
        """(J^-1)_dot = -Omega J^-1 along eta_dot = J nu, over eta and nu (eq. FossenmodelLagrange)."""
        return -self.Omega * self.J_inv


def jacobian_times(kin: Kinematics, nu: sp.Matrix) -> sp.Matrix:
    """J(eta) nu with the Euler-rate block factored (eq. FossenmodelLagrange).

    T(Theta) nu_2 = (p + sin(theta) k, q cos(phi) - r sin(phi), k), k = (q sin(phi) + r cos(phi)) / cos(theta):
    the entries tan(theta) sin(phi), tan(theta) cos(phi), sin(phi)/cos(theta), cos(phi)/cos(theta) of T share k.
    """
    if kin.dof == 3:
        return kin.J * nu
    phi, theta = kin.eta[3], kin.eta[4]
    p, q, r = nu[3], nu[4], nu[5]
    k = (q * sp.sin(phi) + r * sp.cos(phi)) / sp.cos(theta)
    return sp.Matrix.vstack(kin.J[:3, :3] * nu[:3, 0], sp.Matrix([p + sp.sin(theta) * k, q * sp.cos(phi) - r * sp.sin(phi), k]))


def transpose_times(kin: Kinematics, w: sp.Matrix) -> sp.Matrix:
    """J(eta)^T w with the Euler-rate block factored (eq. FossenmodelLagrange).

    T(Theta)^T w_2 = (w_4, sin(phi) k + cos(phi) w_5, cos(phi) k - sin(phi) w_5), k = (sin(theta) w_4 + w_6) / cos(theta).
    """
    if kin.dof == 3:
        return kin.J.T * w
    phi, theta = kin.eta[3], kin.eta[4]
    k = (sp.sin(theta) * w[3] + w[5]) / sp.cos(theta)
    rot = kin.J[:3, :3].T * w[:3, 0]
    return sp.Matrix.vstack(rot, sp.Matrix([w[3], sp.sin(phi) * k + sp.cos(phi) * w[4], sp.cos(phi) * k - sp.sin(phi) * w[4]]))


def inverse_rate_times(kin: Kinematics, v: sp.Matrix, nu_r: sp.Matrix, eta_dot: sp.Matrix) -> sp.Matrix:
    """(J^-1)_dot v along eta_dot = J(eta) nu, in closed form, given nu_r = J^-1 v and eta_dot (eq. FossenmodelLagrange).

    ``nu_r`` and ``eta_dot`` stand for J^-1(eta) v and J(eta) nu (the symbols of earlier steps, or those expressions).
    3 DOF: (R^T)_dot v = -r S(e_3) R^T v = -Omega nu_r. 6 DOF, J^-1 = blockdiag(R^T, T^-1):
    (R^T)_dot v_1 = -S(omega) R^T v_1 = nu_r,1 x omega (R_dot = R S(omega), omega = nu_2), and
    (T^-1)_dot v_2 = phi_dot dT^-1/dphi v_2 + theta_dot dT^-1/dtheta v_2
                   = phi_dot (0, nu_r6, -nu_r5) - theta_dot v_6 (cos(theta), sin(theta) sin(phi), sin(theta) cos(phi)),
    with dT^-1/dphi v_2 = -S(e_1) T^-1 v_2 and T^-1 independent of psi. Products with v and nu_r are taken vector-first:
    no matrix is formed.
    """
    if kin.dof == 3:
        return -kin.Omega * nu_r
    phi, theta = kin.eta[3], kin.eta[4]
    omega = kin.nu[3:, 0]
    rot = nu_r[:3, 0].cross(omega)
    a = eta_dot[4] * v[5]
    b = sp.sin(theta) * a
    eul = sp.Matrix([-sp.cos(theta) * a, eta_dot[3] * nu_r[5] - sp.sin(phi) * b, -eta_dot[3] * nu_r[4] - sp.cos(phi) * b])
    return sp.Matrix.vstack(rot, eul)


def time_derivative(mat: sp.Matrix, q: sp.Matrix, q_dot: sp.Matrix) -> sp.Matrix:
    """d/dt of a matrix function of q along q_dot: sum_i dmat/dq_i q_dot_i."""
    out = sp.zeros(*mat.shape)
    for qi, qdi in zip(q, q_dot):
        out += mat.diff(qi) * qdi
    return out


def kinematics(dof: int) -> Kinematics:
    """J(eta) and J^-1(eta) of eq. FossenmodelLagrange for a 3- or 6-DOF craft.

    3 DOF: J = Rz(psi). 6 DOF: J = blockdiag(Rzyx, Tzyx), J^-1 = blockdiag(Rzyx^T, Tzyx^-1).
    """
    if dof not in ETA_NAMES:
        raise ValueError(f"dof must be 3 or 6, not {dof}")
    eta = sp.Matrix(sp.symbols(ETA_NAMES[dof], real=True))
    nu = sp.Matrix(sp.symbols(NU_NAMES[dof], real=True))
    eta_dot = sp.Matrix(sp.symbols([f"{n}_dot" for n in ETA_NAMES[dof]], real=True))
    if dof == 3:
        J = Rz(eta[2])
        J_inv = J.T
    else:
        phi, theta, psi = eta[3], eta[4], eta[5]
        R = Rzyx(phi, theta, psi)
        J = blockdiag(R, Tzyx(phi, theta))
        J_inv = blockdiag(R.T, Tzyx_inv(phi, theta))
    dJ_inv = tuple(J_inv.diff(qi) for qi in eta)
    J_inv_dot = sp.zeros(dof, dof)
    for d, qd in zip(dJ_inv, eta_dot):
        J_inv_dot += d * qd
    return Kinematics(
        dof=dof,
        eta=eta,
        nu=nu,
        eta_dot=eta_dot,
        J=J,
        J_inv=J_inv,
        dJ_inv=dJ_inv,
        J_dot=time_derivative(J, eta, eta_dot),
        J_inv_dot=J_inv_dot,
        Omega=body_rate_generator(eta, nu),
        dOmega=coordinate_generators(eta),
    )
