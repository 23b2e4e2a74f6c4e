"""The SymForce peer: the four benchmarked functions written with symforce.symbolic, generated as C++.

Runs in the bench-only venv (.venv-symforce, from bench/requirements-symforce.lock; `make bench`
creates it on demand), never in the main one; it imports nothing of this project. The vessel data
come as JSON from bench/run.py (numeric M, the damping entries D(nu) as SymPy strings, the restoring
data), and the laws are the paper's as corrected in docs/errata.md (E2, E3), the same as the CasADi
peer's: derivatives by ``jacobian`` (the time derivatives of the laws along the measured motion, the
gradients of the Hamiltonian). Output: <out>/<name>.h (``sym::PeerMEta`` etc., templated on Scalar,
Eigen column vectors and matrices) for ``codegen.CppConfig()`` with its default CSE.

    <sfvenv>/bin/python bench/symforce_peer.py VESSEL.json OUT_DIR
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import symforce
import sympy

symforce.set_log_level("error")
import symforce.symbolic as sf  # noqa: E402
from peer_expr import ANGLES, translate  # noqa: E402 (bench/, this script's folder, is first on sys.path)
from symforce import codegen  # noqa: E402
from symforce.values import Values  # noqa: E402

NAMES = {"M_eta": "peer_m_eta", "f_body": "peer_f_body", "tau_body": "peer_tau_body", "tau_inertial": "peer_tau_inertial"}


def to_sf(expr: sympy.Expr, symbols: dict[str, sf.Scalar]) -> sf.Scalar:
    """A damping entry (numbers, velocities, + * ** abs) as a SymForce expression."""
    return translate(expr, lambda s: symbols[str(s)], sf.S, sf.Abs, "SymForce")


def vec(name: str, n: int) -> sf.Matrix:
    return sf.Matrix(n, 1, sf.symbols(f"{name}0:{n}"))


def mat(name: str, n: int) -> sf.Matrix:
    return sf.Matrix(n, n, sf.symbols(f"{name}0:{n * n}"))


def kinematics(eta: sf.Matrix, n: int) -> tuple[sf.Matrix, sf.Matrix]:
    """J(eta) and its closed-form inverse (Rz for 3 DOF; blockdiag(Rzyx, Tzyx) for 6 DOF)."""
    if n == 3:
        c, s = sf.cos(eta[2]), sf.sin(eta[2])
        R = sf.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        return R, R.T
    phi, th, psi = eta[3], eta[4], eta[5]
    cf, sf_, ct, st, cp, sp_ = sf.cos(phi), sf.sin(phi), sf.cos(th), sf.sin(th), sf.cos(psi), sf.sin(psi)
    R = sf.Matrix(
        [
            [cp * ct, -sp_ * cf + cp * st * sf_, sp_ * sf_ + cp * cf * st],
            [sp_ * ct, cp * cf + sf_ * st * sp_, -cp * sf_ + st * sp_ * cf],
            [-st, ct * sf_, ct * cf],
        ]
    )
    tt = sf.tan(th)
    T = sf.Matrix([[1, sf_ * tt, cf * tt], [0, cf, -sf_], [0, sf_ / ct, cf / ct]])
    T_inv = sf.Matrix([[1, 0, -st], [0, cf, ct * sf_], [0, -sf_, ct * cf]])
    return sf.Matrix.block_matrix([[R, sf.Matrix.zeros(3, 3)], [sf.Matrix.zeros(3, 3), T]]), sf.Matrix.block_matrix(
        [[R.T, sf.Matrix.zeros(3, 3)], [sf.Matrix.zeros(3, 3), T_inv]]
    )


def skew(a: sf.Matrix) -> sf.Matrix:
    return sf.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def coriolis(Ms: np.ndarray, nu: sf.Matrix, n: int) -> sf.Matrix:
    """Fossen's m2c in skew form, from the symmetrised M."""
    Mm = sf.Matrix(Ms.tolist())
    if n == 3:
        a1 = (Mm[0, :] * nu)[0]
        a2 = (Mm[1, :] * nu)[0]
        return sf.Matrix([[0, 0, -a2], [0, 0, a1], [a2, -a1, 0]])
    a = Mm[:3, :3] * nu[:3, 0] + Mm[:3, 3:] * nu[3:, 0]
    b = Mm[3:, :3] * nu[:3, 0] + Mm[3:, 3:] * nu[3:, 0]
    return sf.Matrix.block_matrix([[sf.Matrix.zeros(3, 3), -skew(a)], [-skew(a), -skew(b)]])


def jacobian(f: sf.Matrix, x: sf.Matrix) -> sf.Matrix:
    return f.jacobian(x)


def build(data: dict) -> dict[str, tuple[Values, Values]]:
    n = int(data["n"])
    M = np.array(data["M"], dtype=float)
    M_inv = np.linalg.inv(M)
    Ms = (M + M.T) / 2
    Msf, Minv = sf.Matrix(M.tolist()), sf.Matrix(M_inv.tolist())
    D_entries = [[sympy.sympify(s) for s in row] for row in data["D"]]
    nu_names = data["nu_names"]
    rest = data["restoring"]

    def damping(nu: sf.Matrix) -> sf.Matrix:
        symbols = {name: nu[i] for i, name in enumerate(nu_names)}
        return sf.Matrix([[to_sf(D_entries[i][j], symbols) for j in range(n)] for i in range(n)])

    def restoring(eta: sf.Matrix) -> sf.Matrix:
        if n == 3 or rest is None:
            return sf.Matrix.zeros(n, 1)
        W, B = rest["W"], rest["B"]
        xg, yg, zg = rest["r_g"]
        xb, yb, zb = rest["r_b"]
        sth, cth, sphi, cphi = sf.sin(eta[4]), sf.cos(eta[4]), sf.sin(eta[3]), sf.cos(eta[3])
        return sf.Matrix(
            [
                (W - B) * sth,
                -(W - B) * cth * sphi,
                -(W - B) * cth * cphi,
                -(yg * W - yb * B) * cth * cphi + (zg * W - zb * B) * cth * sphi,
                (zg * W - zb * B) * sth + (xg * W - xb * B) * cth * cphi,
                -(xg * W - xb * B) * cth * sphi - (yg * W - yb * B) * sth,
            ]
        )

    def potential(eta: sf.Matrix, J: sf.Matrix) -> sf.Scalar:
        if n == 3 or rest is None:
            return sf.S(0)
        R3 = J[2, 0:3]
        z_g = eta[2] + (R3 * sf.Matrix(rest["r_g"]))[0]
        z_b = eta[2] + (R3 * sf.Matrix(rest["r_b"]))[0]
        return -rest["W"] * z_g + rest["B"] * z_b

    eta, nu, p_b, tau = vec("eta", n), vec("nu", n), vec("p_b", n), vec("tau", n)
    eta_d, eta_d_dot, eta_d_ddot = vec("eta_d", n), vec("eta_d_dot", n), vec("eta_d_ddot", n)
    Lam, Pi, Kd = mat("Lambda", n), mat("Pi", n), mat("Kd", n)
    J, J_inv = kinematics(eta, n)
    out: dict[str, tuple[Values, Values]] = {}

    M_eta = J_inv.T * Msf * J_inv
    out["M_eta"] = (Values(eta=eta), Values(M_eta=M_eta))

    H = sf.Matrix([(p_b.T * Minv * p_b)[0] / 2 + potential(eta, J)])
    dH_dp, dH_deta = jacobian(H, p_b).T, jacobian(H, eta).T
    p_dot = -J.T * dH_deta - (coriolis(Ms, dH_dp, n) + damping(dH_dp)) * dH_dp + tau
    out["f_body"] = (Values(eta=eta, p_b=p_b, tau=tau), Values(f=sf.Matrix.block_matrix([[J * dH_dp], [p_dot]])))

    law_in = Values(eta=eta, nu=nu, eta_d=eta_d, eta_d_dot=eta_d_dot, eta_d_ddot=eta_d_ddot, Lambda=Lam, Pi=Pi, Kd=Kd)
    e = sf.Matrix(
        [
            eta[i] - eta_d[i] - 2 * math.pi * sf.floor((eta[i] - eta_d[i] + math.pi) / (2 * math.pi)) if i in ANGLES[n] else eta[i] - eta_d[i]
            for i in range(n)
        ]
    )
    v_ref = eta_d_dot - Lam * e
    eta_dot = J * nu
    wrt = sf.Matrix.block_matrix([[eta], [eta_d], [eta_d_dot]])
    along = sf.Matrix.block_matrix([[eta_dot], [eta_d_dot], [eta_d_ddot]])
    C, D, g = coriolis(Ms, nu, n), damping(nu), restoring(eta)

    # Proposition 3, corrected (E2)
    nu_r = J_inv * v_ref
    nu_r_dot = jacobian(nu_r, wrt) * along
    tau_b = Msf * nu_r_dot + g + (C + D) * nu_r - J.T * Pi * e - Kd * (nu - nu_r)
    out["tau_body"] = (law_in, Values(tau=tau_b))

    # Proposition 4, corrected (E3)
    p_r = M_eta * v_ref
    p_r_dot = jacobian(p_r, wrt) * along

    def time_derivative(A: sf.Matrix) -> sf.Matrix:
        return sf.Matrix(n, n, [sum(A[i, j].diff(eta[k]) * eta_dot[k] for k in range(n)) for i in range(n) for j in range(n)])

    J_dot, M_eta_dot = time_derivative(J), time_derivative(M_eta)
    C_eta = J_inv.T * (C - Msf * J_inv * J_dot) * J_inv
    D_eta = J_inv.T * D * J_inv
    tau_eta = p_r_dot + J_inv.T * g + (C_eta - M_eta_dot + D_eta) * v_ref - Pi * e - Kd * (eta_dot - v_ref)
    out["tau_inertial"] = (law_in, Values(tau=J.T * tau_eta))
    return out


def main(argv: list[str]) -> int:
    data = json.loads(Path(argv[0]).read_text())
    out_dir = Path(argv[1])
    out_dir.mkdir(parents=True, exist_ok=True)
    for fn, (inputs, outputs) in build(data).items():
        key = next(iter(outputs.keys()))
        cg = codegen.Codegen(inputs=inputs, outputs=outputs, config=codegen.CppConfig(), name=NAMES[fn], return_key=key)
        cg.generate_function(output_dir=out_dir, skip_directory_nesting=True)
    print(json.dumps({"symforce": symforce.__version__, "files": sorted(p.name for p in out_dir.glob("*.h"))}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
