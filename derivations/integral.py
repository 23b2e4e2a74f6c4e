"""Integral action for both v-dPBC tracking laws, in a differential-passivity preserving manner.

The paper's conclusion (section VI) names "integral actions in a differential passivity preserving manner" as
future work; this module is that extension, for the corrected laws of derivations.controllers. The derivation,
the lemma and its proof are in docs/integral-action.md.

Integrator. The state z (n entries) lives in {n} and integrates the passive output of the inertial virtual
system, y = M_eta^-1 sigma = eta_dot - v_r with v_r = eta_d_dot - Lambda eta~ (eq. auxiliarreference-inertial):

    z_dot = J(eta) nu - eta_d_dot + Lambda eta~,    so z(t) = eta~(t) + Lambda int_0^t eta~ + (z(0) - eta~(0)).

In the body frame the same signal is J M^-1 sigma_b (p_r^b = M J^-1 v_r, errata E2), so both laws share z.

Laws (Ki n x n symmetric positive definite, acting in {n}):

    body     (extends eq. controlaw1):          tau = tau_body - J^T(eta) Ki z,
    inertial (extends eq. controlaw1-inertial): tau_eta = tau_eta,plain - Ki z,  tau = J^T tau_eta.

Both add the body force -J^T Ki z: the inertial force -Ki z. A constant disturbance w in {n} enters the
body dynamics as J^T w (derivations.disturbance), so z~ = z - Ki^-1 w has the same equation as z with w = 0,
and the steady state Ki z = w cancels w exactly at every heading.

Extended closed-loop virtual system (eq. pH-body-virtual and eq. pH-inertial-alternative-virtual with the
integrator added as a state z_v, z_v_dot = y_v): in error coordinates x~ = (eta~, sigma, z~),

    eta~_dot = -Lambda eta~ + y,  sigma_dot = -(E + Q) y - Pi eta~ - Ki z~,  z~_dot = y,  y = M_eta^-1 sigma,

in the inertial frame, with Q = D^H + Kd (inertial law) or Q = J^-T (D + Kd) J^-1 (body law, written with
sigma = J^-T sigma_b); its Jacobian is (Xi - Upsilon) Pi_x with Pi_x = diag(Pi, M_eta^-1, Ki), Xi skew and
Upsilon = diag(sym(Lambda Pi^-1), sym Q - M_eta_dot/2, 0): Lemma 1's structure, lossless in z~.

Metric (the stated contraction metric, constant eps > 0):

    W = 1/2 eta~^T Pi eta~ + 1/2 sigma^T M_eta^-1 sigma + 1/2 z~^T Ki z~ + eps z~^T sigma          (inertial),
    W = 1/2 eta~^T Pi eta~ + 1/2 sigma_b^T M^-1 sigma_b + 1/2 z~^T Ki z~ + eps z~^T J^-T(eta) sigma_b (body),

the same function of the motion. The rate convention is that of certificates.Rates: beta_I is the rate of the
norm V = sqrt(2 W), i.e. dW/dt <= -2 beta_I W and V(t) <= V(0) exp(-beta_I t).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import reproducible as rp
from .bounds import (
    Interval,
    Proof,
    constant_psd_margin,
    exact_matrix,
    interval_eval,
    kd_attitude_floor,
    prove_inertial_rate,
)
from .certificates import RATE_THETA_MAX, _numeric_gains, _opaque, _per_model, _virtual_potential_gradient, rates
from .controllers import ControllerSymbols, body_controller, controller_symbols, inertial_controller
from .differentiation import jacobian
from .function import Function, function
from .kinematics import ANGLE_MASK
from .model import Model
from .vessel_physics import default_integral_gain
from .vessel_types import Gains

# ------------------------------------------------------------------ the laws


def integral_gain(gains: Gains) -> np.ndarray:
    """Ki of ``gains``, or the default beta_eta sym(Kd) when it is not set (vessel_physics.default_integral_gain)."""
    return gains.Ki if gains.Ki is not None else default_integral_gain(gains.Lambda, gains.Pi, gains.Kd)


def integral_symbols(n: int) -> tuple[sp.Matrix, sp.Matrix]:
    """The integrator state z (n) and the gain Ki (n x n) as symbols."""
    z = sp.Matrix(sp.symbols([f"z{i + 1}" for i in range(n)], real=True))
    Ki = sp.Matrix(n, n, lambda i, j: sp.Symbol(f"Ki_{i + 1}{j + 1}", real=True))
    return z, Ki


def _extend(base: Function, m: Model, s: ControllerSymbols, name: str, equation: str, doc: str) -> Function:
    n, kin = m.dof, m.kin
    z, Ki = integral_symbols(n)
    v_ref = base.steps[1][0]  # eta_d_dot - Lambda eta~ (a named step of both laws)
    tau = base.output - kin.J.T * (Ki * z)
    z_dot = kin.J * kin.nu - v_ref
    # the plain law's vectors (eta, nu, eta_d, eta_d_dot, eta_d_ddot), then z, then its gains and Ki
    vectors = [i for i in base.inputs if i[0] not in ("Lambda", "Pi", "Kd")]
    gains = [i for i in base.inputs if i[0] in ("Lambda", "Pi", "Kd")]
    inputs = [*vectors, ("z", z), *gains, ("Ki", sp.Matrix(Ki.reshape(n * n, 1)))]
    return function(name, inputs, sp.Matrix.vstack(tau, z_dot), equation, doc, base.steps)


def body_integral_controller(m: Model, s: ControllerSymbols | None = None) -> Function:
    """tau_body_integral: the body-frame law of Proposition 3 (eq. controlaw, eq. controlaw1, corrected: errata E2)
    with integral action; output [tau; z_dot] (2n rows).

    tau = tau_ff + tau_fb - J^T(eta) Ki z (eq. controlaw1 plus the integral term), z_dot = J nu - eta_d_dot + Lambda eta~:
    the integral of the inertial passive output J M^-1 sigma_b. Inputs: eta, nu, eta_d, eta_d_dot, eta_d_ddot, z,
    Lambda, Pi, Kd, Ki (gains row-major).
    """
    s = s or controller_symbols(m.dof)
    doc = "Body-frame v-dPBC law with integral action (extends eq. controlaw1): [tau; z_dot]."
    return _extend(body_controller(m, s), m, s, "tau_body_integral", "eq:controlaw1", doc)


def inertial_integral_controller(m: Model, s: ControllerSymbols | None = None) -> Function:
    """tau_inertial_integral: the inertial-frame law of Proposition 4 (eq. controlaw-inertial, eq. controlaw1-inertial,
    corrected: errata E3) with integral action; output [tau; z_dot] (2n rows).

    tau_eta = tau_eta,ff + tau_eta,fb - Ki z, tau = J^T tau_eta (errata E6), z_dot = eta_dot - v_r = M_eta^-1 sigma
    (the passive output y_eta of eq. pH-inertial-alternative-virtual along the error). Inputs as
    :func:`body_integral_controller`.
    """
    s = s or controller_symbols(m.dof)
    doc = "Inertial-frame v-dPBC law with integral action (extends eq. controlaw1-inertial): [tau; z_dot]."
    return _extend(inertial_controller(m, s), m, s, "tau_inertial_integral", "eq:controlaw1-inertial", doc)


def derive_integral_controllers(m: Model) -> list[Function]:
    """Both laws with integral action (tau_body_integral, tau_inertial_integral), as derivations.pipeline.derive adds them."""
    s = controller_symbols(m.dof)
    return [body_integral_controller(m, s), inertial_integral_controller(m, s)]


def integral_controllers(m: Model) -> dict[str, Function]:
    """Both laws with integral action, keyed by frame: the model's own functions (derivations.pipeline.derive), or
    built once per model for a model derived without them."""
    if "tau_body_integral" in m.functions and "tau_inertial_integral" in m.functions:
        return {"body": m.functions["tau_body_integral"], "inertial": m.functions["tau_inertial_integral"]}
    return _per_model("integral_laws", m, "", lambda: {"body": body_integral_controller(m), "inertial": inertial_integral_controller(m)})


# ------------------------------------------------------------------ the extended virtual system


@dataclass(frozen=True)
class IntegralLoop:
    """The closed-loop virtual system of one frame extended by the integrator (virtual state z_v).

    As certificates.VirtualLoop: the actual trajectory's matrices are opaque ``parameters``; ``phi_v`` is
    [eta_v_dot; p_v_dot; z_v_dot] over (eta_v, p_v, z_v); ``error_field`` is [eta~_dot; sigma_dot; z~_dot] over
    (e_v, s_v, z_v) (no disturbance, so z~_v = z_v); ``jacobian`` its Jacobian with respect to (e_v, s_v, z_v).
    """

    frame: str
    symbols: ControllerSymbols
    parameters: dict[str, sp.Matrix]
    eta_v: sp.Matrix
    p_v: sp.Matrix
    z_v: sp.Matrix
    e_v: sp.Matrix
    s_v: sp.Matrix
    phi_v: sp.Matrix
    error_field: sp.Matrix
    jacobian: sp.Matrix


def build_integral_loop(m: Model, frame: str, Ki: sp.Matrix) -> IntegralLoop:
    """The extended virtual system of ``frame`` with the vessel's Lambda, Pi, Kd and the integral gain ``Ki`` (numbers)."""
    n = m.dof
    s = controller_symbols(n)
    g = _numeric_gains(m)
    Lam, Pi, Kd = g["Lambda"], g["Pi"], g["Kd"]

    def col(name: str) -> sp.Matrix:
        return sp.Matrix(sp.symbols([f"{name}{i + 1}" for i in range(n)], real=True))

    eta_v, p_v, z_v, e_v, s_v = (col(k) for k in ("eta_v", "p_v", "z_v", "e_v", "s_v"))
    dPv = _virtual_potential_gradient(m, eta_v)
    err = eta_v - s.eta_d
    v_ref = s.eta_d_dot - Lam * err
    if frame == "body":
        par = {k: _opaque(k, n) for k in ("J", "J_inv", "J_inv_dot", "C", "D")}
        J, J_inv, J_inv_dot = par["J"], par["J_inv"], par["J_inv_dot"]
        J2 = par["C"] + par["D"]
        eta_v_dot = J * m.M_inv * p_v
        err_dot = eta_v_dot - s.eta_d_dot
        p_r = m.M * J_inv * v_ref
        p_r_dot = m.M * (J_inv_dot * v_ref + J_inv * (s.eta_d_ddot - Lam * err_dot))
        tau = p_r_dot + J.T * dPv + J2 * m.M_inv * p_r - J.T * Pi * err - Kd * m.M_inv * (p_v - p_r) - J.T * Ki * z_v
        p_v_dot = -J.T * dPv - J2 * m.M_inv * p_v + tau
    else:
        par = {k: _opaque(k, n) for k in ("M_eta", "M_eta_inv", "M_eta_dot", "C_eta", "D_eta")}
        M_eta, M_eta_inv, M_eta_dot = par["M_eta"], par["M_eta_inv"], par["M_eta_dot"]
        E = par["C_eta"] - M_eta_dot
        D_H = par["D_eta"]
        eta_v_dot = M_eta_inv * p_v
        err_dot = eta_v_dot - s.eta_d_dot
        p_r = M_eta * v_ref
        p_r_dot = M_eta_dot * v_ref + M_eta * (s.eta_d_ddot - Lam * err_dot)
        tau_eta = p_r_dot + dPv + (E + D_H) * M_eta_inv * p_r - Pi * err - Kd * M_eta_inv * (p_v - p_r) - Ki * z_v
        p_v_dot = -dPv - (E + D_H) * M_eta_inv * p_v + tau_eta
    z_v_dot = eta_v_dot - v_ref
    phi_v = sp.Matrix.vstack(eta_v_dot, p_v_dot, z_v_dot)
    to_error = dict(zip(eta_v, s.eta_d + e_v))
    to_error.update(dict(zip(p_v, s_v + p_r.xreplace(to_error))))
    field = sp.Matrix.vstack((eta_v_dot - s.eta_d_dot).xreplace(to_error), (p_v_dot - p_r_dot).xreplace(to_error), z_v_dot.xreplace(to_error))
    jac = jacobian(field, sp.Matrix.vstack(e_v, s_v, z_v))  # Matrix.jacobian's entries (derivations.differentiation)
    return IntegralLoop(frame, s, par, eta_v, p_v, z_v, e_v, s_v, phi_v, field, jac)


def exact_gain(Ki: np.ndarray) -> sp.Matrix:
    return sp.Matrix(Ki.tolist()).applyfunc(lambda x: sp.Rational(repr(float(x))))


def integral_loop(m: Model, frame: str) -> IntegralLoop:
    """The extended virtual system of ``frame`` for the vessel's gains (cached per model)."""
    return _per_model("integral_loop", m, frame, lambda: build_integral_loop(m, frame, exact_gain(integral_gain(m.vessel.gains))))


def integral_structure_blocks(frame: str, gains: Gains, Ki: np.ndarray, args: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Xi, Upsilon, Pi_x (batched, 3n x 3n) of the extended virtual system: the blocks of
    certificates.structure_blocks, and the integrator's row and column.

    Body:     Xi_23 = -J^T, Xi_32 = J;  inertial: Xi_23 = -I, Xi_32 = I;  Upsilon_33 = 0;  Pi_x = diag(Pi, M^-1 or M_eta^-1, Ki).
    """
    from .certificates import structure_blocks

    n = gains.Lambda.shape[0]
    Xi0, Ups0, Pm0 = structure_blocks(frame, gains.Lambda, gains.Pi, gains.Kd, args)
    N = Xi0.shape[0]
    Xi = np.zeros((N, 3 * n, 3 * n))
    Ups = np.zeros_like(Xi)
    Pm = np.zeros_like(Xi)
    Xi[:, : 2 * n, : 2 * n], Ups[:, : 2 * n, : 2 * n], Pm[:, : 2 * n, : 2 * n] = Xi0, Ups0, Pm0
    link = args["J"] if frame == "body" else np.broadcast_to(np.eye(n), (N, n, n))
    Xi[:, n : 2 * n, 2 * n :] = -np.swapaxes(link, 1, 2)
    Xi[:, 2 * n :, n : 2 * n] = link
    Pm[:, 2 * n :, 2 * n :] = Ki
    return Xi, Ups, Pm


# ------------------------------------------------------------------ the certified rate


#: Relative enlargement of a computed upper bound before it is proved (the proofs need a strict margin).
GROW = 1e-6
#: Sub-intervals per variable of the enclosure of F_b over the domain.
SPLITS = 3


@dataclass(frozen=True)
class IntegralRate:
    """The certified rate beta_I (1/s) of one frame's integral law (Lemma 2 of docs/integral-action.md), proved.

    ``beta_eta``, ``beta_p``: the proved rates of certificates.Rates (position part; momentum part of this
    frame). Proved upper bounds over the domain: ``c1`` = ||Ki^-1/2 Pi^1/2||, ``c3`` = sup ||Ki^-1/2 M_eta^1/2||,
    ``cQ`` = sup ||Ki^-1/2 sym(Q)^1/2||, ``cE`` = sup ||Ki^-1/2 (E + skew Q) M_eta^-1/2||. ``eps`` is the metric's
    cross-term weight, ``theta`` the share of the dissipation used for the Q coupling; ``margin`` a rigorous lower
    bound of lambda_min of the 4 x 4 comparison matrix scaled by :func:`comparison_scale` (>= 0 proves the
    rate); ``gamma`` the ISS gain of V_dot <= -beta_I V + gamma |w_dot|; ``proofs`` the proofs of the bounds.
    """

    frame: str
    beta_I: float
    eps: float
    theta: float
    beta_eta: float
    beta_p: float
    c1: float
    c3: float
    cQ: float
    cE: float
    k_min: float
    pi_min: float
    margin: float
    gamma: float
    domain: str
    proofs: tuple[Proof, ...]

    @property
    def proved(self) -> bool:
        return self.beta_I > 0 and self.margin >= 0 and self.eps * self.c3 < 1 and all(p.proved for p in self.proofs)

    @property
    def error_gain(self) -> float:
        """limsup |eta~|_2 <= error_gain * sup |w_dot|_2: gamma / (beta_I sqrt(lambda_min(Pi)))."""
        return self.gamma / (self.beta_I * np.sqrt(self.pi_min))


def comparison_matrix(beta_I: float, eps: float, theta: float, beta_eta: float, beta_p: float, c1: float, c3: float, cQ: float, cE: float) -> np.ndarray:
    """The 4 x 4 matrix of Lemma 2 in (|eta~|_Pi, |y|_M_eta, |z~|_Ki, |y|_Q): positive semi-definite => rate beta_I."""
    o = -(eps * cE / 2 + beta_I * eps * c3)
    return np.array(
        [
            [beta_eta - beta_I, 0.0, -eps * c1 / 2, 0.0],
            [0.0, (1 - theta) * beta_p - eps - beta_I, o, 0.0],
            [-eps * c1 / 2, o, eps - beta_I, -eps * cQ / 2],
            [0.0, 0.0, -eps * cQ / 2, theta],
        ]
    )


def comparison_scale(eps: float) -> np.ndarray:
    """D = diag(1, 1, 2^k, 1) with 2^k the power of two nearest eps^-1/2: the congruence D S D balances the comparison
    matrix S, whose |z~|_Ki row is of order eps, and preserves its inertia; a power of two keeps D S D exact."""
    k = round(-0.5 * np.log2(eps)) if eps > 0 else 0
    return np.diag([1.0, 1.0, 2.0**k, 1.0])


def scaled_comparison_matrix(beta_I: float, eps: float, theta: float, beta_eta: float, beta_p: float, c1: float, c3: float, cQ: float, cE: float) -> np.ndarray:
    """D S D of :func:`comparison_scale` and :func:`comparison_matrix`: positive semi-definite exactly when S is."""
    D = comparison_scale(eps)
    return D @ comparison_matrix(beta_I, eps, theta, beta_eta, beta_p, c1, c3, cQ, cE) @ D


#: The grid of eps / beta_p: 241 points from 1e-12 to 1, then, when none of them gives a positive rate, 360 more
#: down to 1e-30 (an ill-conditioned Ki or a large Coriolis bound cE shrinks the admissible eps like 1 / cE^2).
EPS_GRID = rp.decades(-12, 0, 20)
EPS_GRID_LOW = rp.decades(-30, -12, 20)[::-1][1:]


def _best(beta_eta: float, beta_p: float, c1: float, c3: float, cQ: float, cE: float) -> tuple[float, float, float]:
    """(beta_I, eps, theta) maximising beta_I over a grid of eps and theta, by bisection on beta_I."""

    def psd(beta_I: float, eps: float, theta: float) -> bool:
        return bool(rp.eigvalsh(scaled_comparison_matrix(beta_I, eps, theta, beta_eta, beta_p, c1, c3, cQ, cE))[0] >= 0)

    best = (0.0, 0.0, 0.0)
    for grid in (EPS_GRID, EPS_GRID_LOW):
        for theta in (0.05, 0.1, 0.25, 0.5, 0.75):
            for eps in grid * beta_p:  # EPS_GRID ascending, EPS_GRID_LOW descending: skip, not stop, where eps c3 >= 1/2
                if eps * c3 >= 0.5:
                    continue
                lo, hi = 0.0, min(beta_eta, eps, (1 - theta) * beta_p - eps)
                if hi <= best[0]:
                    continue
                if not psd(best[0], eps, theta):
                    continue
                lo = best[0]
                for _ in range(40):
                    mid = (lo + hi) / 2
                    if psd(mid, eps, theta):
                        lo = mid
                    else:
                        hi = mid
                if lo > best[0]:
                    best = (lo, float(eps), theta)
        if best[0] > 0:
            break
    return best


def _gen_max(A: np.ndarray, B: np.ndarray) -> float:
    return float(rp.gen_eigvalsh(A, B)[-1])


def _prove_constant_upper(A: np.ndarray, B: np.ndarray, what: str) -> tuple[float, Proof]:
    """c with A <= c B (constant matrices), proved by the rigorous eigenvalue bound of c B - A."""
    c = max(_gen_max(A, B), 0.0) * (1 + GROW) + 1e-300
    ok = constant_psd_margin(sp.Rational(c) * exact_matrix(B) - exact_matrix(A)) >= 0
    return c, Proof(ok, "rigorous eigenvalue bound", what, 1)


def _interval_upper_lambda_max(A: sp.Matrix, variables: list[sp.Symbol], lower: list[float], upper: list[float]) -> float:
    """A rigorous upper bound of lambda_max(sym A) over the box (one enclosure per sub-box, SPLITS per variable)."""
    from .bounds import _lambda_min_lower

    return -_interval_bound(-(A + A.T) / 2, variables, lower, upper, _lambda_min_lower)


def _boxes(variables: list[sp.Symbol], lower: list[float], upper: list[float]) -> dict[sp.Symbol, tuple[np.ndarray, np.ndarray]]:
    edges = [np.linspace(lo, hi, SPLITS + 1) for lo, hi in zip(lower, upper)]
    cells = list(itertools.product(range(SPLITS), repeat=len(variables)))
    box = {}
    for k, v in enumerate(variables):
        idx = np.array([c[k] for c in cells])
        box[v] = (edges[k][idx], edges[k][idx + 1])
    return box


def _enclose(A: sp.Matrix, variables: list[sp.Symbol], lower: list[float], upper: list[float]) -> tuple[np.ndarray, np.ndarray]:
    box = _boxes(variables, lower, upper) if variables else {}
    count = SPLITS ** len(variables) if variables else 1
    r, c = A.shape
    lo = np.zeros((count, r, c))
    hi = np.zeros((count, r, c))
    memo: dict[sp.Expr, Interval] = {}  # the entries' common subexpressions, over these boxes
    for i in range(r):
        for j in range(c):
            e_lo, e_hi = interval_eval(sp.expand(A[i, j]), box, count, memo)
            lo[:, i, j], hi[:, i, j] = e_lo, e_hi
    return lo, hi


def _interval_bound(A: sp.Matrix, variables: list[sp.Symbol], lower: list[float], upper: list[float], reducer) -> float:  # noqa: ANN001
    lo, hi = _enclose(A, variables, lower, upper)
    return float(np.min(reducer(lo, hi)))


def _frobenius_upper(A: sp.Matrix, variables: list[sp.Symbol], lower: list[float], upper: list[float]) -> float:
    """A rigorous upper bound of ||A||_F (so of ||A||_2) over the box."""
    lo, hi = _enclose(A, variables, lower, upper)
    mag = np.maximum(np.abs(lo), np.abs(hi))
    return float(np.sqrt(np.sum(mag**2, axis=(1, 2))).max() * (1 + 8 * np.finfo(float).eps * mag.shape[1] ** 2))


def rotation_rate_matrix(m: Model) -> sp.Matrix:
    """J^-1 J_dot along eta_dot = J nu, in closed form: diag(S(omega), T^-1 T_dot) (6 DOF), S(r) in the plane (3 DOF).

    R^T R_dot = S(omega) (Fossen 2021, ch. 2) has no attitude left; T^-1 T_dot depends on roll and pitch only.
    tests/test_integral.py compares it with kin.J_inv * kin.J_dot.
    """
    n, kin = m.dof, m.kin
    nu = kin.nu
    if n == 3:
        r = nu[2]
        return sp.Matrix([[0, -r, 0], [r, 0, 0], [0, 0, 0]])
    from .kinematics import Smtrx, Tzyx, Tzyx_inv, time_derivative

    phi, theta = kin.eta[3], kin.eta[4]
    T = Tzyx(phi, theta)
    ang = sp.Matrix([phi, theta])
    T_dot = time_derivative(T, ang, (T * sp.Matrix(nu[3:]))[:2, :])
    return sp.diag(Smtrx(sp.Matrix(nu[3:])), Tzyx_inv(phi, theta) * T_dot)


def _coupling_bound(m: Model) -> float:
    """The bound ||F_b||_F over the domain (:func:`_domain`), F_b = C + skew D + (J^-1 J_dot)^T M: the same matrix and
    domain for either frame, so enclosed once per model."""

    def bound() -> float:
        variables, lower, upper, _ = _domain(m)
        F_b = m.C + (m.D - m.D.T) / 2 + rotation_rate_matrix(m).T * m.M
        return _frobenius_upper(F_b, variables, lower, upper)

    return _per_model("coupling_bound", m, "", bound)


def _domain(m: Model) -> tuple[list[sp.Symbol], list[float], list[float], str]:
    """The velocity envelope box and (6 DOF) the roll and pitch ranges."""
    from .bounds import envelope_box

    n, kin = m.dof, m.kin
    v_lo, v_hi = envelope_box(n, m.vessel.envelope)
    variables, lower, upper = list(kin.nu), list(v_lo), list(v_hi)
    if n == 6:
        variables += [kin.eta[3], kin.eta[4]]
        lower += [-np.pi, -RATE_THETA_MAX]
        upper += [np.pi, RATE_THETA_MAX]
    speed, rate = m.vessel.envelope
    where = "every heading" if n == 3 else f"every roll and heading, |theta| <= {np.rad2deg(RATE_THETA_MAX):.0f} deg"
    return variables, lower, upper, f"{where}, |linear velocity| <= {speed:g} m/s, |angular rate| <= {rate:g} rad/s"


def _compute(m: Model, frame: str) -> IntegralRate:
    n, kin = m.dof, m.kin
    g = m.vessel.gains
    Ki = integral_gain(g)
    r = rates(m)
    beta_eta = r.beta_eta
    beta_p = r.beta_p_body if frame == "body" else r.beta_p_inertial
    M = np.array(m.M.tolist(), dtype=float)
    proofs: list[Proof] = [r.damping_proof] + ([r.inertial_proof] if frame == "inertial" else [])
    variables, lower, upper, domain = _domain(m)
    angles = [kin.eta[i] for i in range(n) if ANGLE_MASK[n][i]]
    # lambda_min(J^T Ki J) over the attitude box: lambda_min(Ki) (3 DOF, J orthogonal), the attitude floor (6 DOF)
    floor = (Ki + Ki.T) / 2 if n == 3 else kd_attitude_floor(Ki, RATE_THETA_MAX)
    k_J = constant_psd_margin(exact_matrix(floor))
    k_min = constant_psd_margin(exact_matrix((Ki + Ki.T) / 2))
    m_min = constant_psd_margin(exact_matrix(M))
    pi_min = constant_psd_margin(exact_matrix((g.Pi + g.Pi.T) / 2))
    c1sq, p1 = _prove_constant_upper(g.Pi, Ki, "constant matrices")
    proofs.append(p1)
    # c3^2: M_eta <= c3^2 Ki over the attitude box, i.e. c3^2 J^T Ki J - M >= 0
    c3sq = _gen_max(M, floor) * (1 + GROW)
    if n == 3:
        rng = np.random.default_rng(5)
        eta = np.zeros((2000, n))
        eta[:, 2] = rng.uniform(-np.pi, np.pi, 2000)
        M_eta = m.functions["M_eta"].numeric()(eta)
        c3sq = float(rp.gen_eigvalsh(M_eta, np.broadcast_to(Ki, M_eta.shape))[:, -1].max()) * 1.01
    p3 = Proof(False, "none", "")
    for factor in (1.0, 1.05, 1.25, 1.5, 2.0):
        p3 = prove_inertial_rate(kin.J, angles, M, np.zeros((n, n)), c3sq * factor * Ki, 1.0, RATE_THETA_MAX)
        if p3.proved:
            c3sq *= factor
            break
    if not p3.proved and k_J > 0:
        # An ill-conditioned Ki (lambda_min / lambda_max down to 1e-7) leaves the tight bound's margin below the
        # interval enclosure of c3^2 J^T Ki J over a heading box; the attitude-free bound holds for any Ki:
        # M <= lambda_max(M) I <= lambda_max(M) / k_J J^T Ki J, with k_J <= lambda_min(J^T Ki J) over the box.
        m_max, p_m = _prove_constant_upper(M, np.eye(n), "constant matrices")
        c3sq = m_max / k_J * (1 + GROW)
        p3 = Proof(p_m.proved, "rigorous eigenvalue bound", "M <= lambda_max(M) I <= lambda_max(M) / lambda_min(J^T Ki J) J^T Ki J", 1)
    proofs.append(p3)
    # cQ^2: Ki^-1/2 sym(Q) Ki^-1/2 <= cQ^2
    Ds = (m.D + m.D.T) / 2
    if frame == "body":
        up = _interval_upper_lambda_max(Ds + exact_matrix((g.Kd + g.Kd.T) / 2), list(kin.nu), lower[:n], upper[:n])
        cQsq = max(up, 0.0) / k_J
    else:
        up = _interval_upper_lambda_max(Ds, list(kin.nu), lower[:n], upper[:n])
        cKd, pK = _prove_constant_upper(g.Kd, Ki, "constant matrices")
        proofs.append(pK)
        cQsq = max(up, 0.0) / k_J + cKd
    cQsq *= 1 + GROW
    # cE: ||Ki^-1/2 J^-T F_b M^-1/2|| <= ||F_b||_F / sqrt(k_J m_min), F_b = C + skew D + (J^-1 J_dot)^T M
    fro = _coupling_bound(m)
    cE = fro / np.sqrt(k_J * m_min) * (1 + GROW)
    c1, c3, cQ = np.sqrt(c1sq) * (1 + GROW), np.sqrt(c3sq) * (1 + GROW), np.sqrt(cQsq) * (1 + GROW)
    ok_inputs = k_J > 0 and k_min > 0 and m_min > 0 and pi_min > 0 and beta_p > 0 and beta_eta > 0
    beta_I, eps, theta = _best(beta_eta, beta_p, c1, c3, cQ, cE) if ok_inputs else (0.0, 0.0, 0.0)
    margin, best = -1.0, beta_I
    for factor in (1 - 1e-6, 1 - 1e-3, 0.99, 0.9, 0.5):
        beta_I = best * factor
        margin = constant_psd_margin(exact_matrix(scaled_comparison_matrix(beta_I, eps, theta, beta_eta, beta_p, c1, c3, cQ, cE))) if beta_I > 0 else -1.0
        if margin >= 0:
            break
    gamma = np.sqrt(1 + (eps * c3) ** 2) / (np.sqrt(max(k_min, 1e-300)) * np.sqrt(max(1 - eps * c3, 1e-300)))
    return IntegralRate(frame, beta_I, eps, theta, beta_eta, beta_p, c1, c3, cQ, cE, k_min, pi_min, margin, float(gamma), domain, tuple(proofs))


def integral_rate(m: Model, frame: str) -> IntegralRate:
    """The certified rate beta_I of ``frame``'s integral law for the vessel's gains (cached per model)."""
    return _per_model("integral_rate", m, frame, lambda: _compute(m, frame))


def verify_rate(c: IntegralRate) -> float:
    """A rigorous lower bound of lambda_min of the scaled comparison matrix D S D at the claimed numbers (>= 0: S is
    positive semi-definite, the rate holds)."""
    S = scaled_comparison_matrix(c.beta_I, c.eps, c.theta, c.beta_eta, c.beta_p, c.c1, c.c3, c.cQ, c.cE)
    return constant_psd_margin(exact_matrix(S))


# ------------------------------------------------------------------ the metric


def metric(frame: str, gains: Gains, Ki: np.ndarray, eps: float, args: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """P(x) and P_dot (batched, 3n x 3n) of W = x~^T P x~ / 2 in the frame's coordinates (e, sigma, z~).

    Body: P = [[Pi, 0, 0], [0, M^-1, eps J^-1], [0, eps J^-T, Ki]], P_dot has eps d/dt J^-T in the cross blocks.
    Inertial: P = [[Pi, 0, 0], [0, M_eta^-1, eps I], [0, eps I, Ki]], P_dot = diag(0, -M_eta^-1 M_eta_dot M_eta^-1, 0).
    ``args``: body: J_inv, J_inv_dot, M_inv; inertial: M_eta_inv, M_eta_dot.
    """
    n = gains.Lambda.shape[0]
    key = "J_inv" if frame == "body" else "M_eta_inv"
    N = args[key].shape[0]
    P = np.zeros((N, 3 * n, 3 * n))
    Pd = np.zeros_like(P)
    P[:, :n, :n] = gains.Pi
    P[:, 2 * n :, 2 * n :] = Ki
    if frame == "body":
        P[:, n : 2 * n, n : 2 * n] = args["M_inv"]
        P[:, n : 2 * n, 2 * n :] = eps * args["J_inv"]
        P[:, 2 * n :, n : 2 * n] = eps * np.swapaxes(args["J_inv"], 1, 2)
        Pd[:, n : 2 * n, 2 * n :] = eps * args["J_inv_dot"]
        Pd[:, 2 * n :, n : 2 * n] = eps * np.swapaxes(args["J_inv_dot"], 1, 2)
    else:
        Mi = args["M_eta_inv"]
        P[:, n : 2 * n, n : 2 * n] = Mi
        P[:, n : 2 * n, 2 * n :] = eps * np.eye(n)
        P[:, 2 * n :, n : 2 * n] = eps * np.eye(n)
        Pd[:, n : 2 * n, n : 2 * n] = -Mi @ args["M_eta_dot"] @ Mi
    return P, Pd
