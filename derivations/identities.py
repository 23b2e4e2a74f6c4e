"""The identity catalog: every identity section III of the paper relies on, checked for one craft.

Each identity has an id built from the paper's equation label, a statement, and
a check: symbolic where that is cheap (polynomial identities in nu), otherwise
numerical at ``SAMPLES`` seeded random points with |theta| < 80 degrees. A
numerical error is relative, max over points of |lhs - rhs|_inf / scale, with
the scale stated by each check (usually max(|lhs|_inf, |rhs|_inf)).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .certificates import (
    loop_numeric,
    metric_rate,
    parameter_values,
    printed_structure_blocks,
    rates,
    structure_blocks,
    sym,
    virtual_loop,
)
from .kinematics import ANGLE_MASK
from .kinetics import kirchhoff_force, kirchhoff_planar_residual
from .model import Model
from .numeric import vectorize

SAMPLES = 200
SEED = 20260613
THETA_MAX = np.deg2rad(80.0)
POSITION_RANGE = 100.0
TOL = 1e-9


@dataclass(frozen=True)
class Result:
    id: str
    statement: str
    method: str
    error: float
    tolerance: float
    detail: str = ""

    @property
    def passed(self) -> bool:
        return bool(np.isfinite(self.error)) and self.error <= self.tolerance


@dataclass(frozen=True)
class Identity:
    id: str
    statement: str
    method: str
    check: Callable[[Model, Samples], tuple[float, str]]
    tolerance: float = TOL


class Samples:
    """Seeded random states of one craft, and cached numeric evaluation of its functions."""

    def __init__(self, model: Model, count: int = SAMPLES, seed: int = SEED):
        self.model = model
        self._fns: dict[str, Callable[..., np.ndarray]] = {}
        n = model.dof
        rng = np.random.default_rng(seed)
        eta = rng.uniform(-POSITION_RANGE, POSITION_RANGE, size=(count, n))
        angles = np.array(ANGLE_MASK[n])
        eta[:, angles] = rng.uniform(-np.pi, np.pi, size=(count, int(angles.sum())))
        if n == 6:
            eta[:, 4] = rng.uniform(-THETA_MAX, THETA_MAX, size=count)
        half = 3 if n == 6 else 2
        speed, rate = model.vessel.envelope
        scale = np.array([min(2.0, speed)] * half + [min(1.0, rate)] * (n - half))
        self.eta = eta
        self.nu = rng.uniform(-1.0, 1.0, size=(count, n)) * scale
        M = np.array(model.M.tolist(), dtype=float)
        self.M = M
        self.tau = rng.uniform(-1.0, 1.0, size=(count, n)) * np.diag(M)
        J = self.eval("J", self.eta)
        J_inv = self.eval("J_inv", self.eta)
        self.J, self.J_inv = J, J_inv
        self.eta_dot = np.einsum("nij,nj->ni", J, self.nu)
        self.p_b = self.nu @ M.T
        self.p = np.einsum("nji,nj->ni", J_inv, self.p_b)  # J^-T p_b

    def eval(self, name: str, *args: np.ndarray) -> np.ndarray:
        """Evaluate the model function ``name`` at the given batch of arguments (cached compile)."""
        if name not in self._fns:
            self._fns[name] = self.model.functions[name].numeric()
        return self._fns[name](*args)

    @staticmethod
    def raw(expr: sp.Matrix, groups: list[sp.Matrix], *arrays: np.ndarray) -> np.ndarray:
        """Evaluate an expression over symbol groups at a batch of arguments."""
        return vectorize(expr, groups)(*arrays)


def _rel(lhs: np.ndarray, rhs: np.ndarray, scale: np.ndarray | None = None) -> float:
    """max over points of |lhs - rhs|_inf / scale, scale = max(|lhs|, |rhs|) per point by default."""
    n = lhs.shape[0]
    diff = np.abs(lhs - rhs).reshape(n, -1).max(axis=1)
    if scale is None:
        scale = np.maximum(np.abs(lhs).reshape(n, -1).max(axis=1), np.abs(rhs).reshape(n, -1).max(axis=1))
    scale = np.maximum(scale, 1e-300)
    return float(np.max(diff / scale))


def _matvec(A: np.ndarray, x: np.ndarray) -> np.ndarray:
    return np.einsum("nij,nj->ni", A, x)


def _quad(x: np.ndarray, A: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.einsum("ni,nij,nj->n", x, A, y)


def _norm(x: np.ndarray) -> np.ndarray:
    return np.abs(x).reshape(x.shape[0], -1).max(axis=1)


def _symbolic_zero(mat: sp.Matrix) -> tuple[float, str]:
    residual = mat.applyfunc(sp.expand)
    nonzero = [e for e in residual if e != 0]
    return (0.0, "exact") if not nonzero else (float("inf"), f"residual {nonzero[0]}")


CATALOG: list[Identity] = []


Check = Callable[[Model, "Samples"], tuple[float, str]]


def identity(id: str, statement: str, method: str = f"numeric, {SAMPLES} points", tolerance: float = TOL) -> Callable[[Check], Check]:
    """Register a check in :data:`CATALOG` under the paper's equation label ``id``."""

    def register(fn: Check) -> Check:
        CATALOG.append(Identity(id, statement, method, fn, tolerance))
        return fn

    return register


# ------------------------------------------------------------------ body frame


@identity("eq:FossenmodelLagrange/M", "M = M^T > 0", "exact symmetry, eigenvalues")
def _m_spd(m: Model, s: Samples) -> tuple[float, str]:
    asym = float(np.max(np.abs(s.M - s.M.T))) / float(np.max(np.abs(s.M)))
    eig = np.linalg.eigvalsh(s.M)
    return (asym if eig[0] > 0 else float("inf")), f"lambda_min(M) = {eig[0]:.6g}"


@identity("eq:FossenmodelLagrange/J-inv", "J(eta) J^-1(eta) = I (closed-form J^-1)")
def _j_inv(m: Model, s: Samples) -> tuple[float, str]:
    eye = np.broadcast_to(np.eye(m.dof), s.J.shape)
    return _rel(np.einsum("nij,njk->nik", s.J, s.J_inv), eye, np.ones(len(s.J))), ""


@identity("eq:Coriolis-centripetal-Body/skew", "C(nu) = -C(nu)^T", "symbolic")
def _c_skew(m: Model, s: Samples) -> tuple[float, str]:
    return _symbolic_zero(m.C + m.C.T)


@identity(
    "eq:Coriolis-centripetal-Body",
    "C(nu) nu = [S(nu2) dT/dnu1; S(nu2) dT/dnu2 + S(nu1) dT/dnu1], T = nu^T M nu / 2 (Kirchhoff)",
    "symbolic",
)
def _kirchhoff(m: Model, s: Samples) -> tuple[float, str]:
    err, detail = _symbolic_zero(m.C * m.kin.nu - kirchhoff_force(m.M, m.kin.nu))
    if m.dof == 3 and err == 0.0:
        err, detail = _symbolic_zero(kirchhoff_planar_residual(m.M, m.kin.nu))
        detail = "exact; heave/roll/pitch components of planar motion vanish" if err == 0.0 else detail
    return err, detail


@identity("eq:Coriolis-centripetal-Body/workless", "nu^T C(nu) nu = 0", "symbolic")
def _c_workless(m: Model, s: Samples) -> tuple[float, str]:
    return _symbolic_zero(m.kin.nu.T * m.C * m.kin.nu)


@identity(
    "eq:FossenmodelLagrange/D",
    "sym(D(nu)) > 0 at nu = 0 and sampled nu (sym(D) + Kd > 0 for a file with dissipative: false)",
    f"eigenvalues, {SAMPLES + 1} points",
)
def _d_pd(m: Model, s: Samples) -> tuple[float, str]:
    nus = np.vstack([np.zeros((1, m.dof)), s.nu])
    D = s.eval("damping", nus)
    eig = np.linalg.eigvalsh((D + np.transpose(D, (0, 2, 1))) / 2)[:, 0]
    if not m.vessel.dissipative:  # the file states that sym D is indefinite somewhere: Kd must dominate it
        Kd = m.vessel.gains.Kd
        eig_kd = np.linalg.eigvalsh((D + np.transpose(D, (0, 2, 1))) / 2 + (Kd + Kd.T) / 2)[:, 0]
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
    from .kinetics import gradient

    dP = s.raw(gradient(m.P, m.kin.eta), [m.kin.eta], s.eta)[:, :, 0]
    g = s.eval("restoring", s.eta)[:, :, 0]
    lhs = np.einsum("nji,nj->ni", s.J, dP)
    if not np.any(g) and not np.any(lhs):
        return 0.0, "g = 0, P = 0"
    return _rel(lhs, g), ""


@identity("eq:pH-body", "eq. pH-body with p_b = M nu equals eq. FossenmodelLagrange: eta_dot = J nu, p_b_dot = tau - C nu - D nu - g")
def _ph_body(m: Model, s: Samples) -> tuple[float, str]:
    f = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    C = s.eval("coriolis", s.nu)
    D = s.eval("damping", s.nu)
    g = s.eval("restoring", s.eta)[:, :, 0]
    fossen = np.hstack([_matvec(s.J, s.nu), s.tau - _matvec(C + D, s.nu) - g])
    return _rel(f, fossen), ""


@identity("eq:pH-body-Hamiltonian/power", "dH/dt = -nu^T D(nu) nu + nu^T tau along eq. pH-body")
def _power_body(m: Model, s: Samples) -> tuple[float, str]:
    from .kinetics import gradient

    H = m.functions["H_body"].output[0, 0]
    grad = sp.Matrix.vstack(gradient(H, m.kin.eta), gradient(H, m.p_b))
    dH = s.raw(grad, [m.kin.eta, m.p_b], s.eta, s.p_b)[:, :, 0]
    f = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    lhs = np.sum(dH * f, axis=1)
    D = s.eval("damping", s.nu)
    rhs = -_quad(s.nu, D, s.nu) + np.sum(s.nu * s.tau, axis=1)
    scale = np.abs(_quad(s.nu, D, s.nu)) + np.abs(np.sum(s.nu * s.tau, axis=1))
    return _rel(lhs[:, None], rhs[:, None], scale), ""


# ------------------------------------------------------------------ inertial frame


@identity("eq:Diffeo-body-inertial", "p = J^-T p_b = M_eta(eta) eta_dot")
def _diffeo(m: Model, s: Samples) -> tuple[float, str]:
    M_eta = s.eval("M_eta", s.eta)
    return _rel(s.p, _matvec(M_eta, s.eta_dot)), ""


@identity("eq:pH-inertial-Hamiltonian/inverse", "M_eta(eta) (J M^-1 J^T) = I (closed-form M_eta^-1)")
def _meta_inv(m: Model, s: Samples) -> tuple[float, str]:
    prod = np.einsum("nij,njk->nik", s.eval("M_eta", s.eta), s.eval("M_eta_inv", s.eta))
    return _rel(prod, np.broadcast_to(np.eye(m.dof), prod.shape), np.ones(len(prod))), ""


@identity("eq:FossenmodelLagrange-intertial", "frame consistency: eta_ddot of eq. FossenmodelLagrange-intertial = J_dot nu + J nu_dot of the body model")
def _frames(m: Model, s: Samples) -> tuple[float, str]:
    M_eta_inv = s.eval("M_eta_inv", s.eta)
    C_eta = s.eval("C_eta", s.eta, s.eta_dot)
    D_eta = s.eval("D_eta", s.eta, s.eta_dot)
    g_eta = s.eval("g_eta", s.eta)[:, :, 0]
    tau_eta = np.einsum("nji,nj->ni", s.J_inv, s.tau)
    eta_ddot_n = _matvec(M_eta_inv, tau_eta - _matvec(C_eta + D_eta, s.eta_dot) - g_eta)
    C = s.eval("coriolis", s.nu)
    D = s.eval("damping", s.nu)
    g = s.eval("restoring", s.eta)[:, :, 0]
    nu_dot = np.linalg.solve(s.M, (s.tau - _matvec(C + D, s.nu) - g).T).T
    J_dot = s.raw(m.kin.J_dot, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)
    eta_ddot_b = _matvec(J_dot, s.nu) + _matvec(s.J, nu_dot)
    return _rel(eta_ddot_n, eta_ddot_b), ""


def _kinetic_gradient(m: Model, s: Samples) -> np.ndarray:
    """d/deta (eta_dot^T M_eta(eta) eta_dot / 2) at fixed eta_dot, by symbolic differentiation of M_eta."""
    grad = sp.Matrix([(m.kin.eta_dot.T * dM * m.kin.eta_dot)[0, 0] / 2 for dM in m.dM_eta])
    return s.raw(grad, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)[:, :, 0]


@identity("eq:CoriolisInertial", "C_eta eta_dot = M_eta_dot eta_dot - d/deta (eta_dot^T M_eta eta_dot / 2)")
def _coriolis_inertial(m: Model, s: Samples) -> tuple[float, str]:
    C_eta = s.eval("C_eta", s.eta, s.eta_dot)
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    lhs = _matvec(C_eta, s.eta_dot)
    grad = _kinetic_gradient(m, s)
    rhs = _matvec(M_dot, s.eta_dot) - grad
    # the size of the terms, not of the result: for a craft with equal surge and sway mass both sides vanish
    # identically and max(|lhs|, |rhs|) would compare rounding noise with itself
    scale = (_norm(C_eta) + _norm(M_dot)) * _norm(s.eta_dot) * m.dof + _norm(grad)
    return _rel(lhs, rhs, scale), ""


@identity("eq:CoriolisInertial/workless", "eta_dot^T F_gr = 0, F_gr = M_eta_dot eta_dot / 2 - d/deta (eta_dot^T M_eta eta_dot / 2)")
def _fgr_workless(m: Model, s: Samples) -> tuple[float, str]:
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    F_gr = _matvec(M_dot, s.eta_dot) / 2 - _kinetic_gradient(m, s)
    work = np.sum(s.eta_dot * F_gr, axis=1)
    scale = _norm(s.eta_dot) * (_norm(_matvec(M_dot, s.eta_dot)) + _norm(F_gr)) * m.dof
    return _rel(work[:, None], np.zeros_like(work)[:, None], scale), ""


@identity("eq:Cortiolis-Smatrix/Mdot-2C", "eta_dot^T (M_eta_dot - 2 C_eta) eta_dot = 0")
def _mdot_2c(m: Model, s: Samples) -> tuple[float, str]:
    A = s.eval("M_eta_dot", s.eta, s.eta_dot) - 2 * s.eval("C_eta", s.eta, s.eta_dot)
    q = _quad(s.eta_dot, A, s.eta_dot)
    scale = _norm(s.eta_dot) ** 2 * _norm(A) * m.dof**2
    return _rel(q[:, None], np.zeros_like(q)[:, None], scale), ""


def _skew_check(name: str, args: Callable[[Samples], tuple[np.ndarray, ...]]) -> Callable[[Model, Samples], tuple[float, str]]:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        S = s.eval(name, *args(s))
        return _rel(S, -np.transpose(S, (0, 2, 1))), ""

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
    lhs = _matvec(C_eta, s.eta_dot)
    A = s.eval("M_eta_dot", s.eta, s.eta_dot) / 2 + s.eval("S_L_christoffel", s.eta, s.eta_dot)
    scale = (_norm(C_eta) + _norm(A)) * _norm(s.eta_dot) * m.dof  # the terms' size (both sides vanish for equal surge and sway mass)
    return _rel(lhs, _matvec(A, s.eta_dot), scale), ""


@identity("eq:Cortiolis-Smatrix/alt", "C_eta = M_eta_dot / 2 + S^L_eta with the alternative S^L (as matrices)")
def _cs_alt(m: Model, s: Samples) -> tuple[float, str]:
    lhs = s.eval("C_eta", s.eta, s.eta_dot)
    rhs = s.eval("M_eta_dot", s.eta, s.eta_dot) / 2 + s.eval("S_L_alt", s.eta, s.eta_dot)
    return _rel(lhs, rhs), ""


def _body_field_in_inertial(m: Model, s: Samples) -> np.ndarray:
    """[eta_dot; p_dot] from the body model: p_dot = d/dt(J^-T) p_b + J^-T p_b_dot."""
    fb = s.eval("f_body", s.eta, s.p_b, s.tau)[:, :, 0]
    n = m.dof
    J_inv_dot = s.raw(m.kin.J_inv_dot, [m.kin.eta, m.kin.eta_dot], s.eta, s.eta_dot)
    p_dot = np.einsum("nji,nj->ni", J_inv_dot, s.p_b) + np.einsum("nji,nj->ni", s.J_inv, fb[:, n:])
    return np.hstack([fb[:, :n], p_dot])


@identity("eq:pH-inertial", "eq. pH-inertial gives the body model's vector field in (eta, p = J^-T p_b)")
def _ph_inertial(m: Model, s: Samples) -> tuple[float, str]:
    return _rel(s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0], _body_field_in_inertial(m, s)), ""


@identity("eq:pH-inertial-alternative", "Proposition 2's form, with E = C_eta - M_eta_dot, gives the vector field of eq. pH-inertial")
def _ph_alt(m: Model, s: Samples) -> tuple[float, str]:
    f_alt = s.eval("f_alternative", s.eta, s.p, s.tau)[:, :, 0]
    return _rel(f_alt, s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0]), ""


@identity("eq:pH-inertial-alternative/E", "E + E^T = -M_eta_dot at eta_dot = M_eta^-1 p")
def _e_sym(m: Model, s: Samples) -> tuple[float, str]:
    E = s.eval("E", s.eta, s.p)
    M_dot = s.eval("M_eta_dot", s.eta, s.eta_dot)
    return _rel(E + np.transpose(E, (0, 2, 1)), -M_dot), ""


identity("eq:pH-inertial-alternative/SH-skew", "S^H_eta = E + M_eta_dot / 2 is skew-symmetric")(
    _skew_check("S_H", lambda s: (s.eta, s.p))
)


@identity("eq:pH-inertial-alternative/SH-SL", "S^H_eta(eta, p) = alternative S^L_eta(eta, M_eta^-1 p)")
def _sh_sl(m: Model, s: Samples) -> tuple[float, str]:
    return _rel(s.eval("S_H", s.eta, s.p), s.eval("S_L_alt", s.eta, s.eta_dot)), ""


@identity("eq:pH-inertial-Hamiltonian", "H(eta, p_b) = H_eta(eta, J^-T p_b), H_eta = p^T M_eta^-1 p / 2 + P as printed")
def _h_equal(m: Model, s: Samples) -> tuple[float, str]:
    from .inertial import hamiltonian_inertial

    printed = s.raw(sp.Matrix([[hamiltonian_inertial(m.M_eta_inv, m.p, m.P)]]), [m.kin.eta, m.p], s.eta, s.p)
    H_b = s.eval("H_body", s.eta, s.p_b)
    return max(_rel(H_b, printed), _rel(s.eval("H_inertial", s.eta, s.p), printed)), ""


# ------------------------------------------------------------------ section IV: certificates of the controllers


class ControlSamples:
    """Seeded references, virtual states and variations for the certificates (default gains)."""

    def __init__(self, s: Samples, seed: int = SEED + 1):
        m = s.model
        n = m.dof
        rng = np.random.default_rng(seed)
        N = len(s.eta)
        offset = rng.uniform(-5.0, 5.0, size=(N, n))
        angles = np.array(ANGLE_MASK[n])
        offset[:, angles] = rng.uniform(-3.0, 3.0, size=(N, int(angles.sum())))  # |raw error| < pi: ssa is the identity
        self.eta_d = s.eta - offset
        self.eta_d_dot = rng.uniform(-1.0, 1.0, size=(N, n))
        self.eta_d_ddot = rng.uniform(-0.5, 0.5, size=(N, n))
        self.ref = (self.eta_d, self.eta_d_dot, self.eta_d_ddot)
        g = m.vessel.gains
        self.gains = [np.broadcast_to(getattr(g, k).reshape(1, -1), (N, n * n)).copy() for k in ("Lambda", "Pi", "Kd")]
        self.e_v = rng.uniform(-1.0, 1.0, size=(N, n))
        self.s_v = rng.uniform(-1.0, 1.0, size=(N, n)) * np.diag(s.M)
        self.eta_v = self.eta_d + self.e_v
        self.p_v = rng.uniform(-1.0, 1.0, size=(N, n)) * np.diag(s.M)
        self.dx = rng.normal(size=(N, 2 * n))
        self.dw = rng.normal(size=(N, n))
        self.params = {f: parameter_values(m, f, s.eta, s.nu) for f in ("body", "inertial")}
        self.jacobians: dict[str, np.ndarray] = {}


def _control(s: Samples) -> ControlSamples:
    if not hasattr(s, "_control"):
        s._control = ControlSamples(s)  # type: ignore[attr-defined]
    return s._control  # type: ignore[attr-defined]


def _actual_state(frame: str, s: Samples) -> np.ndarray:
    return s.p_b if frame == "body" else s.p


def _virtual_equals_actual(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = _control(s)
        loop = virtual_loop(m, frame)
        zero = np.zeros_like(s.eta)
        phi = loop_numeric(loop, loop.phi_v)(c.ref, s.eta, _actual_state(frame, s), zero, zero, c.params[frame])[:, :, 0]
        tau = s.eval(f"tau_{frame}", s.eta, s.nu, *c.ref, *c.gains)[:, :, 0]
        if frame == "body":
            actual = s.eval("f_body", s.eta, s.p_b, tau)[:, :, 0]
        else:
            actual = s.eval("f_inertial", s.eta, s.p, tau)[:, :, 0]
        return _rel(phi, actual), f"closed loop with tau_{frame}"

    return check


def _feedforward(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = _control(s)
        loop = virtual_loop(m, frame)
        f = loop_numeric(loop, loop.error_field)
        zero = np.zeros_like(s.eta)
        at_zero = f(c.ref, zero, zero, zero, zero, c.params[frame])[:, :, 0]
        scale = _norm(f(c.ref, zero, zero, c.e_v, c.s_v, c.params[frame])[:, :, 0])
        return _rel(at_zero, np.zeros_like(at_zero), scale), "x~_v = 0 solves the closed-loop virtual system"

    return check


def _blocks(m: Model, s: Samples, frame: str, printed: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(jacobian, Xi, Upsilon, Pi_x) at the samples; the Jacobian is evaluated once per frame."""
    c = _control(s)
    if frame not in c.jacobians:
        loop = virtual_loop(m, frame)
        c.jacobians[frame] = loop_numeric(loop, loop.jacobian)(c.ref, c.eta_v, c.p_v, c.e_v, c.s_v, c.params[frame])
    A = c.jacobians[frame]
    g = m.vessel.gains
    par = c.params[frame]
    if frame == "body":
        args = {"J": par["J"], "C": par["C"], "D": par["D"], "M_inv": np.broadcast_to(np.linalg.inv(s.M), par["J"].shape)}
    else:
        args = {
            "S_H": par["C_eta"] - par["M_eta_dot"] / 2,
            "D_H": par["D_eta"],
            "M_eta_dot": par["M_eta_dot"],
            "M_eta_inv": par["M_eta_inv"],
        }
    build = printed_structure_blocks if printed else structure_blocks
    Xi, Ups, Pm = build(frame, g.Lambda, g.Pi, g.Kd, args)
    return A, Xi, Ups, Pm


def _structure(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        A, Xi, Ups, Pm = _blocks(m, s, frame)
        err = _rel(A, (Xi - Ups) @ Pm)
        err = max(err, _rel(Xi, -np.swapaxes(Xi, 1, 2)), _rel(Ups, np.swapaxes(Ups, 1, 2)))
        n = m.dof
        lam = np.linalg.eigvalsh(Ups)[:, 0].min()
        lam22 = np.linalg.eigvalsh(Ups[:, n:, n:])[:, 0].min()
        if frame == "body":
            if lam < -TOL * np.abs(Ups).max():
                return float("inf"), f"Upsilon not positive semi-definite: min eigenvalue {lam:.3g}"
            return err, f"Xi skew, Upsilon symmetric PSD (min eigenvalue {lam:.3g})"
        return err, f"Xi skew, Upsilon symmetric; min eigenvalue of its momentum block {lam22:.4g} (PSD not required: errata E5)"

    return check


def _metric_dot(m: Model, s: Samples, frame: str) -> np.ndarray:
    """Time derivative of the metric Pi_x along the actual motion: 0 (body), diag(0, d/dt M_eta^-1) (inertial)."""
    n = m.dof
    out = np.zeros((len(s.eta), 2 * n, 2 * n))
    if frame == "inertial":
        par = _control(s).params["inertial"]
        out[:, n:, n:] = -par["M_eta_inv"] @ par["M_eta_dot"] @ par["M_eta_inv"]
    return out


def _frame_rate(m: Model, frame: str) -> float:
    r = rates(m)
    return r.body if frame == "body" else r.inertial


def _dpbc(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        _, _, Ups, Pm = _blocks(m, s, frame)
        beta = _frame_rate(m, frame)
        Q = _metric_dot(m, s, frame) - 2 * Pm @ Ups @ Pm + 2 * beta * Pm
        worst = np.linalg.eigvalsh(sym(Q))[:, -1]
        scale = np.abs(Pm @ Ups @ Pm).reshape(len(Q), -1).max(axis=1)
        return float(max(0.0, np.max(worst / scale))), f"Pi_dot - 2 Pi Upsilon Pi <= -2 beta Pi with beta = {beta:.4g} 1/s"

    return check


def _passivity(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        n = m.dof
        c = _control(s)
        A, _, _, Pm = _blocks(m, s, frame)
        beta = _frame_rate(m, frame)
        dx, dw = c.dx, c.dw
        Psi = np.vstack([np.zeros((n, n)), np.eye(n)])
        W = 0.5 * _quad(dx, Pm, dx)
        dW = _quad(dx, Pm @ A, dx) + np.einsum("ni,nij,jk,nk->n", dx, Pm, Psi, dw) + 0.5 * _quad(dx, _metric_dot(m, s, frame), dx)
        dy = np.einsum("ij,njk,nk->ni", Psi.T, Pm, dx)
        supply = np.sum(dy * dw, axis=1)
        excess = dW - supply + 2 * beta * W
        scale = np.abs(_quad(dx, Pm @ A, dx)) + np.abs(supply) + 2 * beta * W
        return float(max(0.0, np.max(excess / scale))), f"dW/dt <= dy^T dw - 2 beta W, beta = {beta:.4g} 1/s"

    return check


identity("eq:virtualcontrolsystemTheorem/body", "body frame: the closed-loop virtual system at x_v = x is the actual closed loop")(
    _virtual_equals_actual("body")
)
identity("eq:virtualcontrolsystemTheorem/inertial", "inertial frame: the closed-loop virtual system at x_v = x is the actual closed loop")(
    _virtual_equals_actual("inertial")
)
identity("eq:control-tracking/body", "body frame: the desired trajectory x~_v = 0 is a solution of the closed-loop virtual system")(_feedforward("body"))
identity("eq:control-tracking/inertial", "inertial frame: the desired trajectory x~_v = 0 is a solution of the closed-loop virtual system")(
    _feedforward("inertial")
)
identity(
    "eq:feedbackinterconnectionsystemsvariational-flexible",
    "body frame: d(x~_v_dot)/d(x~_v) = (Xi - Upsilon) Pi, corrected blocks (errata E4)",
)(_structure("body"))
identity(
    "eq:virtualvariationalsystem-inertial",
    "inertial frame: d(x~_v_dot)/d(x~_v) = (Xi - Upsilon) Pi, corrected blocks (errata E5)",
)(_structure("inertial"))
identity("eq:dPBCinequality/body", "body frame: Lemma 1's inequality Pi_dot - 2 Pi Upsilon Pi <= -2 beta^b Pi")(_dpbc("body"))
identity("eq:dPBCinequality/inertial", "inertial frame: Lemma 1's inequality Pi_dot - 2 Pi Upsilon Pi <= -2 beta Pi")(_dpbc("inertial"))


@identity(
    "eq:controllaw-positionmetricinquality",
    "Pi_dot - Pi Lambda - Lambda^T Pi <= -2 beta_eta Pi with the largest beta_eta (Pi constant)",
    "eigenvalues",
)
def _metric_inequality(m: Model, s: Samples) -> tuple[float, str]:
    g = m.vessel.gains
    b = metric_rate(g.Lambda, g.Pi)
    slack = np.linalg.eigvalsh(sym(g.Pi @ g.Lambda + g.Lambda.T @ g.Pi - 2 * b * g.Pi))[0]
    beyond = np.linalg.eigvalsh(sym(g.Pi @ g.Lambda + g.Lambda.T @ g.Pi - 2 * b * (1 + 1e-6) * g.Pi))[0]
    scale = np.abs(g.Pi @ g.Lambda).max()
    ok = b > 0 and slack >= -TOL * scale and beyond < 0
    return (abs(slack) / scale if ok else float("inf")), f"beta_eta = {b:.6g} 1/s"


identity(
    "eq:differentialpassivityinequality/body",
    "body frame: dW/dt <= delta_y^T delta_omega (with margin -2 beta^b W) at sampled states and variations",
)(_passivity("body"))
identity(
    "eq:differentialpassivityinequality/inertial",
    "inertial frame: dW/dt <= delta_y^T delta_omega (with margin -2 beta W) at sampled states and variations",
)(_passivity("inertial"))


def _rate(frame: str) -> Check:
    """The rate is proved: the damping lower bound and (inertial frame) the attitude bound (derivations/bounds.py) hold."""

    def check(m: Model, s: Samples) -> tuple[float, str]:
        r = rates(m)
        beta = r.body if frame == "body" else r.inertial
        printed = r.printed_body if frame == "body" else r.printed_inertial
        proofs = [r.damping_proof] + ([r.inertial_proof] if frame == "inertial" else [])
        ok = beta > 0 and all(p.proved for p in proofs)
        how = "; ".join(f"{p.method} over {p.domain}" for p in proofs)
        detail = (
            f"beta = {beta:.4g} 1/s = min(beta_eta {r.beta_eta:.4g}, momentum part "
            f"{(r.beta_p_body if frame == 'body' else r.beta_p_inertial):.4g}), proved ({how}); "
            + (f"sampled attitudes give {r.sampled_inertial:.4g}; " if frame == "inertial" else "")
            + f"printed formula gives {printed:.4g} (report only); D(nu) enters as {r.damping_bound}"
        )
        return (0.0 if ok else float("inf")), detail

    return check


identity("eq:trackingrate", "Corollary 1: certified rate beta^b > 0, proved", "proof")(_rate("body"))
identity(
    "eq:trackingrate-inertial",
    "Corollary 2: certified rate beta > 0 over |theta| <= 80 deg, proved",
    "proof",
)(_rate("inertial"))


# ------------------------------------------------------------------ errata (printed forms that fail)

ERRATA_MIN_ERROR = 1e-3


@dataclass(frozen=True)
class Erratum:
    id: str
    statement: str
    check: Callable[[Model, Samples], tuple[float, str]]


ERRATA: list[Erratum] = [
    Erratum(
        "E1",
        "Proposition 2 as printed, E = S^H - M_eta_dot/2 with S^H = J^-T C J^-1 + [(dJ^-T/deta J^T p)^T - dJ^-T/deta J^T p]/2, "
        "reproduces the vector field of eq. pH-inertial",
        lambda m, s: (
            _rel(s.eval("f_alternative_printed", s.eta, s.p, s.tau)[:, :, 0], s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0]),
            "",
        ),
    ),
    Erratum(
        "E2",
        "Proposition 3 as printed, p_r^b = M (eta_d_dot - Lambda eta~), gives the error dynamics eta~_dot = -Lambda eta~ + J M^-1 sigma",
        lambda m, s: _printed_reference_error(m, s, "body"),
    ),
    Erratum(
        "E3",
        "Proposition 4 as printed, p_r = M (eta_d_dot - Lambda eta~), gives eta~_dot = -Lambda eta~ + M_eta^-1 sigma",
        lambda m, s: _printed_reference_error(m, s, "inertial"),
    ),
    Erratum(
        "E4",
        "Proposition 3 item 2 as printed, Xi^b = [[0, I], [-I, -S^b]], Upsilon^b = diag(Lambda Pi^-1, D + Kd): Jacobian = (Xi - Upsilon) Pi",
        lambda m, s: _printed_structure_error(m, s, "body"),
    ),
    Erratum(
        "E5",
        "Proposition 4 item 2 as printed, Upsilon = diag(Lambda Pi^-1, D^H + Kd): Jacobian = (Xi - Upsilon) Pi",
        lambda m, s: _printed_structure_error(m, s, "inertial"),
    ),
]


def _printed_reference_error(m: Model, s: Samples, frame: str) -> tuple[float, str]:
    """Residual of the claimed error dynamics when p_r uses the body M in place of M J^-1 (body) or M_eta (inertial)."""
    c = _control(s)
    Lam = m.vessel.gains.Lambda
    e = c.eta_v - c.eta_d  # any virtual configuration; here with the actual velocity
    v_ref = c.eta_d_dot - e @ Lam.T
    eta_dot = s.eta_dot
    e_dot = eta_dot - c.eta_d_dot
    sigma = (s.p_b if frame == "body" else s.p) - v_ref @ s.M.T
    if frame == "body":
        claimed = -e @ Lam.T + _matvec(s.J, np.linalg.solve(s.M, sigma.T).T)
    else:
        claimed = -e @ Lam.T + _matvec(c.params["inertial"]["M_eta_inv"], sigma)
    return _rel(e_dot, claimed), ""


def _printed_structure_error(m: Model, s: Samples, frame: str) -> tuple[float, str]:
    A, _, _, _ = _blocks(m, s, frame)
    _, Xi, Ups, Pm = _blocks(m, s, frame, printed=True)
    return _rel(A, (Xi - Ups) @ Pm), ""


def run_catalog(model: Model, samples: Samples | None = None) -> list[Result]:
    """Run every identity of the catalog on ``model``."""
    s = samples or Samples(model)
    out = []
    for ident in CATALOG:
        err, detail = ident.check(model, s)
        out.append(Result(ident.id, ident.statement, ident.method, err, ident.tolerance, detail))
    return out


def run_errata(model: Model, samples: Samples | None = None) -> list[Result]:
    """Evaluate each printed form that the paper gets wrong: it 'passes' when it fails by more than ERRATA_MIN_ERROR."""
    s = samples or Samples(model)
    out = []
    for e in ERRATA:
        err, detail = e.check(model, s)
        out.append(Result(e.id, e.statement, f"numeric, {SAMPLES} points", err, ERRATA_MIN_ERROR, detail))
    return out
