"""Certificates of the two tracking controllers (section IV), for one craft and its default gains.

For each frame this module builds, symbolically and independently of the
controller Functions, the paper's virtual control system in closed loop with
the virtual form of the controller (eq. pH-body-virtual with eq. controlaw;
eq. pH-inertial-alternative-virtual with eq. controlaw-inertial), in the virtual
state x_v and parametrised by the actual state x and the reference at time t.
From it:

- the virtual system at x_v = x is the actual closed loop (eq. virtualcontrolsystemTheorem);
- in error coordinates x~_v = (eta~_v, sigma_v) the desired trajectory is the
  solution x~_v = 0 (the feedforward's job, eq. control-tracking);
- the Jacobian (symbolic) of the closed-loop virtual vector field with respect to x~_v equals
  (Xi - Upsilon) Pi (eq. feedbackinterconnectionsystemsvariational), with the
  corrected blocks of eq. feedbackinterconnectionsystemsvariational-flexible and
  eq. virtualvariationalsystem-inertial (errata E4, E5);
- the metric inequality (eq. controllaw-positionmetricinquality) and its largest beta_eta;
- the contraction rate beta of Corollaries 1 and 2.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
import sympy as sp

from . import reproducible as rp
from .bounds import Proof, constant_psd_margin, exact_matrix, inertial_rate_candidate, largest_proved, prove_damping_bound, prove_inertial_rate
from .controllers import ControllerSymbols, controller_symbols
from .differentiation import jacobian
from .kinematics import ANGLE_MASK
from .kinetics import gradient
from .model import Model
from .vessel_physics import DAMPING_SAMPLES, envelope_grid, metric_rate_of, velocity_samples

T = TypeVar("T")

#: Attitudes sampled for the inertial-frame rate, which depends on eta through J.
RATE_ATTITUDE_SAMPLES = 4000
#: Factor on the worst sampled deficit of sym D(nu) of a craft with ``dissipative: false``: the candidate c that is then proved.
DAMPING_MARGIN = 1.5
#: Pitch range over which the 6-DOF inertial-frame rate is certified.
RATE_THETA_MAX = np.deg2rad(80.0)


def _numeric_gains(m: Model) -> dict[str, sp.Matrix]:
    g = m.vessel.gains
    return {k: sp.Matrix(getattr(g, k).tolist()).applyfunc(lambda x: sp.Rational(repr(float(x)))) for k in ("Lambda", "Pi", "Kd")}


def sym(A: np.ndarray) -> np.ndarray:
    return (A + np.swapaxes(A, -1, -2)) / 2


def skew(A: np.ndarray) -> np.ndarray:
    return (A - np.swapaxes(A, -1, -2)) / 2


def _opaque(name: str, n: int) -> sp.Matrix:
    return sp.Matrix(n, n, lambda i, j: sp.Symbol(f"{name}_{i}{j}", real=True))


@dataclass(frozen=True)
class VirtualLoop:
    """The closed-loop virtual system of one frame.

    The model's matrices along the actual trajectory enter as opaque symbol matrices
    (``parameters``: name -> matrix of symbols, filled at evaluation time from the model's
    functions, which section III certifies), so that the controller and virtual-system
    algebra is exact and small. The potential P_v = P is kept as a function of eta_v.
    ``phi_v`` is [eta_v_dot; p_v_dot] over (eta_v, p_v); ``error_field`` is
    [eta~_v_dot; sigma_v_dot] over (e_v, s_v); ``jacobian`` is its Jacobian with respect to (e_v, s_v).
    """

    frame: str
    symbols: ControllerSymbols
    parameters: dict[str, sp.Matrix]
    eta_v: sp.Matrix
    p_v: sp.Matrix
    e_v: sp.Matrix
    s_v: sp.Matrix
    phi_v: sp.Matrix
    error_field: sp.Matrix
    jacobian: sp.Matrix


def _virtual_potential_gradient(m: Model, eta_v: sp.Matrix) -> sp.Matrix:
    """dP_v/deta_v with P_v = P (eq. pH-body-virtual-Hamiltonian: P_v(eta) = P(eta))."""
    return gradient(m.P, m.kin.eta).xreplace(dict(zip(m.kin.eta, eta_v)))


def _reference_args(s: ControllerSymbols) -> list[sp.Matrix]:
    return [s.eta_d, s.eta_d_dot, s.eta_d_ddot]


def _build(m: Model, frame: str) -> VirtualLoop:
    n = m.dof
    s = controller_symbols(n)
    gains = _numeric_gains(m)
    Lam, Pi, Kd = gains["Lambda"], gains["Pi"], gains["Kd"]
    eta_v = sp.Matrix(sp.symbols([f"eta_v{i + 1}" for i in range(n)], real=True))
    p_v = sp.Matrix(sp.symbols([f"p_v{i + 1}" for i in range(n)], real=True))
    e_v = sp.Matrix(sp.symbols([f"e_v{i + 1}" for i in range(n)], real=True))
    s_v = sp.Matrix(sp.symbols([f"s_v{i + 1}" for i in range(n)], real=True))
    dPv = _virtual_potential_gradient(m, eta_v)
    err = eta_v - s.eta_d
    v_ref = s.eta_d_dot - Lam * err
    if frame == "body":
        # eq. pH-body-virtual: J(eta) and J_2(p_b) = C + D of the actual trajectory
        par = {k: _opaque(k, n) for k in ("J", "J_inv", "J_inv_dot", "C", "D")}
        J, J_inv, J_inv_dot = par["J"], par["J_inv"], par["J_inv_dot"]
        J2 = par["C"] + par["D"]
        eta_v_dot = J * m.M_inv * p_v
        err_dot = eta_v_dot - s.eta_d_dot
        p_r = m.M * J_inv * v_ref
        p_r_dot = m.M * (J_inv_dot * v_ref + J_inv * (s.eta_d_ddot - Lam * err_dot))
        tau = p_r_dot + J.T * dPv + J2 * m.M_inv * p_r - J.T * Pi * err - Kd * m.M_inv * (p_v - p_r)
        p_v_dot = -J.T * dPv - J2 * m.M_inv * p_v + tau
    else:
        # eq. pH-inertial-alternative-virtual: E, D^H and M_eta^-1 of the actual trajectory
        par = {k: _opaque(k, n) for k in ("M_eta", "M_eta_inv", "M_eta_dot", "C_eta", "D_eta")}
        M_eta, M_eta_inv, M_eta_dot = par["M_eta"], par["M_eta_inv"], par["M_eta_dot"]
        E = par["C_eta"] - M_eta_dot  # errata E1
        D_H = par["D_eta"]
        eta_v_dot = M_eta_inv * p_v
        err_dot = eta_v_dot - s.eta_d_dot
        p_r = M_eta * v_ref
        p_r_dot = M_eta_dot * v_ref + M_eta * (s.eta_d_ddot - Lam * err_dot)
        tau_eta = p_r_dot + dPv + (E + D_H) * M_eta_inv * p_r - Pi * err - Kd * M_eta_inv * (p_v - p_r)
        p_v_dot = -dPv - (E + D_H) * M_eta_inv * p_v + tau_eta
    phi_v = sp.Matrix.vstack(eta_v_dot, p_v_dot)
    # error coordinates: eta_v = eta_d + e_v, p_v = s_v + p_r(e_v); sigma_v_dot = p_v_dot - d/dt p_r
    to_error = dict(zip(eta_v, s.eta_d + e_v))
    to_error.update(dict(zip(p_v, s_v + p_r.xreplace(to_error))))
    field = sp.Matrix.vstack((eta_v_dot - s.eta_d_dot).xreplace(to_error), (p_v_dot - p_r_dot).xreplace(to_error))
    jac = jacobian(field, sp.Matrix.vstack(e_v, s_v))
    return VirtualLoop(frame, s, par, eta_v, p_v, e_v, s_v, phi_v, field, jac)


_CACHE: dict[tuple[str, int, str], tuple[Model, object]] = {}


def _per_model(kind: str, m: Model, frame: str, build: Callable[[], T]) -> T:
    """``build()``, computed once per (kind, model object, frame); a Model holds mutable SymPy matrices, so it is not hashable."""
    key = (kind, id(m), frame)
    hit = _CACHE.get(key)
    if hit is None or hit[0] is not m:
        hit = (m, build())
        _CACHE[key] = hit
    return hit[1]  # type: ignore[return-value]


def virtual_loop(m: Model, frame: str) -> VirtualLoop:
    """The closed-loop virtual system of ``frame`` ("body" or "inertial") for model ``m`` (cached per model)."""
    return _per_model("loop", m, frame, lambda: _build(m, frame))


# ------------------------------------------------------------------ rates


def metric_rate(Lambda: np.ndarray, Pi: np.ndarray) -> float:
    """Largest beta_eta with Pi Lambda + Lambda^T Pi >= 2 beta_eta Pi (eq. controllaw-positionmetricinquality, Pi constant):
    the smallest generalised eigenvalue of ((Pi Lambda + Lambda^T Pi)/2, Pi), as the vessel loader computes it
    (vessel_physics.metric_rate_of)."""
    return metric_rate_of(Lambda, Pi)


def _gen_min(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Smallest generalised eigenvalue of (sym A, B), B > 0, batched."""
    return rp.gen_eigvalsh(A, B)[..., 0]


#: Relative reduction of a computed rate before it is proved: the proof needs a strict margin.
PROOF_SHRINK = 1e-9


@dataclass(frozen=True)
class Rates:
    """Certified exponential rates (1/s) of Corollaries 1 (body) and 2 (inertial), proved (:mod:`derivations.bounds`).

    ``beta_eta``: eq. controllaw-positionmetricinquality. ``beta_p_*``: the momentum part, the
    smallest generalised eigenvalue of (sym(D_lb) + Kd, M) in the body frame and a proved lower
    bound of that of (J^-T sym(D_lb) J^-1 + Kd, M_eta(eta)) over the attitude box in the inertial
    frame. Each is reduced by PROOF_SHRINK and then proved by a rigorous eigenvalue bound, so
    ``body`` and ``inertial`` are proved rates. ``sampled_p_inertial``: the minimum of the
    inertial-frame eigenvalue over sampled attitudes (an upper estimate of the true minimum,
    reported, not certified). ``printed_*``: the conservative bound as printed,
    lambda_min(D_lb + Kd) lambda_min(M^-1). ``damping_bound``: how D(nu) enters (sym D(nu) >= D_lb),
    with ``damping_proof`` its proof; ``inertial_proof`` proves the inertial momentum part.
    """

    beta_eta: float
    beta_p_body: float
    beta_p_inertial: float
    printed_body: float
    printed_inertial: float
    damping_bound: str
    sampled_p_inertial: float
    damping_proof: Proof
    inertial_proof: Proof

    @property
    def body(self) -> float:
        return min(self.beta_eta, self.beta_p_body)

    @property
    def inertial(self) -> float:
        return min(self.beta_eta, self.beta_p_inertial)

    @property
    def sampled_inertial(self) -> float:
        return min(self.beta_eta, self.sampled_p_inertial)


def _proved_gen_min(A: np.ndarray, M: np.ndarray) -> float:
    """The smallest generalised eigenvalue of (sym A, M), reduced by PROOF_SHRINK, proved by A - beta M >= 0 (0 when it fails)."""
    beta = float(_gen_min(A, M)) * (1 - PROOF_SHRINK)
    return beta if constant_psd_margin(exact_matrix(sym(A)) - sp.Rational(beta) * exact_matrix(M)) >= 0 else 0.0


def _damping_lower_bound(m: Model, D: np.ndarray) -> tuple[np.ndarray, str, Proof]:
    """D_lb with sym D(nu) >= D_lb over the envelope, its description and its proof (bounds.prove_damping_bound).

    The candidate comes from the validation samples (sym D(0) when no sample lies below it, else
    0; for a craft with ``dissipative: false`` sym D(0) - c I with c = DAMPING_MARGIN times the worst
    deficit over the samples and the envelope grid). When the proof of the candidate fails,
    sym D(0) - c I is tried with growing c. When none is proved (the budget of sub-boxes spent, or a
    counterexample to each candidate), the description says so and the rates that rest on it are 0.
    """
    n = m.dof
    v = m.vessel
    D0 = sym(D[0])
    excess = rp.eigvalsh(sym(D[1:]) - D0)[:, 0]
    floor = -1e-9 * np.abs(D0).max()
    if np.all(excess >= floor):
        candidates = [(D0, "D(0)")]
    elif v.dissipative:
        candidates = [(np.zeros((n, n)), "0")]
    else:
        grid = envelope_grid(n, v.envelope)
        worst = min(float(excess.min()), float(rp.eigvalsh(sym(m.functions["damping"].numeric()(grid)) - D0)[:, 0].min()))
        c = -worst * DAMPING_MARGIN
        candidates = [(D0 - c * np.eye(n), f"sym D(0) - {c:.4g} I (not dissipative)")]
    scale = float(np.abs(D0).max()) or 1.0
    candidates += [(D0 - c * np.eye(n), f"sym D(0) - {c:.4g} I") for c in (1e-3 * scale, 1e-2 * scale, 0.1 * scale)]
    proof = Proof(False, "none", "")
    for D_lb, how in candidates:
        proof = prove_damping_bound(v.D, list(v.nu), D_lb, v.envelope)
        if proof.proved:
            return D_lb, how, proof
    if proof.counterexample is not None:
        why = f"the last candidate has a counterexample at nu = [{', '.join(f'{x:.6g}' for x in proof.counterexample)}]"
    else:
        why = f"{proof.boxes} sub-boxes evaluated for the last candidate without a proof"
    return candidates[0][0], f"{candidates[0][1]}, NOT proved over the envelope ({why}): the certified rates are 0", proof


def _compute_rates(m: Model) -> Rates:
    n = m.dof
    g = m.vessel.gains
    M = np.array(m.M.tolist(), dtype=float)
    f_D = m.functions["damping"].numeric()
    D_lb, how, damping_proof = _damping_lower_bound(m, f_D(velocity_samples(n, DAMPING_SAMPLES, m.vessel.envelope)))
    beta_eta = metric_rate(g.Lambda, g.Pi) * (1 - PROOF_SHRINK)
    if constant_psd_margin(exact_matrix(sym(g.Pi @ g.Lambda)) - sp.Rational(beta_eta) * exact_matrix(g.Pi)) < 0:
        beta_eta = 0.0
    beta_p_body = _proved_gen_min(D_lb + g.Kd, M) if damping_proof.proved else 0.0
    # inertial frame: J depends on the attitude; the sampled minimum is reported beside the proved bound
    rng = np.random.default_rng(11)
    count = RATE_ATTITUDE_SAMPLES
    eta = np.zeros((count, n))
    ang = np.array(ANGLE_MASK[n])
    eta[:, ang] = rng.uniform(-np.pi, np.pi, size=(count, int(ang.sum())))
    if n == 6:
        eta[:, 4] = np.concatenate([rng.uniform(-RATE_THETA_MAX, RATE_THETA_MAX, count - 2), [RATE_THETA_MAX, -RATE_THETA_MAX]])
    J_inv = m.functions["J_inv"].numeric()(eta)
    M_eta = m.functions["M_eta"].numeric()(eta)
    D_eta = rp.matmul(rp.matmul(np.swapaxes(J_inv, 1, 2), D_lb), J_inv)
    sampled_p_inertial = float(np.min(_gen_min(D_eta + g.Kd, M_eta)))
    angles = [m.kin.eta[i] for i in range(n) if ANGLE_MASK[n][i]]
    if n == 6:
        candidate = inertial_rate_candidate(M, D_lb, g.Kd, RATE_THETA_MAX)
    else:
        candidate = sampled_p_inertial
    # only what the certified rate needs: the momentum part need not be proved beyond beta_eta
    target = min(candidate * (1 - PROOF_SHRINK), beta_eta) if beta_eta > 0 else candidate * (1 - PROOF_SHRINK)
    beta_p_inertial, inertial_proof = largest_proved(lambda b: prove_inertial_rate(m.kin.J, angles, M, D_lb, g.Kd, b, RATE_THETA_MAX), target)
    if not damping_proof.proved:
        beta_p_inertial = 0.0
    lam_min_M_inv = 1 / rp.eigvalsh(M)[-1]
    printed_body = min(beta_eta, float(rp.eigvalsh(sym(D_lb + g.Kd))[0]) * lam_min_M_inv)
    M_eta_inv_min = 1 / rp.eigvalsh(M_eta)[:, -1]
    printed_inertial = min(beta_eta, float(np.min(rp.eigvalsh(sym(D_eta + g.Kd))[:, 0] * M_eta_inv_min)))
    return Rates(beta_eta, beta_p_body, beta_p_inertial, printed_body, printed_inertial, how, sampled_p_inertial, damping_proof, inertial_proof)


def rates(m: Model) -> Rates:
    """The certified rates of Corollaries 1 and 2 for the vessel's default gains (cached per model)."""
    return _per_model("rates", m, "", lambda: _compute_rates(m))


# ------------------------------------------------------------------ the structure of eq. feedbackinterconnectionsystemsvariational


def structure_blocks(frame: str, Lambda: np.ndarray, Pi: np.ndarray, Kd: np.ndarray, args: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Xi, Upsilon and the metric Pi_x (batched) of the corrected eq. feedbackinterconnectionsystemsvariational-flexible (body)
    or eq. virtualvariationalsystem-inertial (inertial).

    Body:     Xi = [[-skew(L P^-1), J], [-J^T, -(C + skew D)]],  Upsilon = diag(sym(L P^-1), sym D + Kd),  Pi_x = diag(Pi, M^-1).
    Inertial: Xi = [[-skew(L P^-1), I], [-I, -(S^H + skew D^H)]], Upsilon = diag(sym(L P^-1), sym D^H + Kd - M_eta_dot/2),
              Pi_x = diag(Pi, M_eta^-1).
    ``args`` holds the batched matrices: body: J, C, D, M_inv; inertial: S_H, D_H, M_eta_dot, M_eta_inv.
    """
    n = Lambda.shape[0]
    X = rp.matmul(Lambda, rp.inv(Pi))
    N = next(iter(args.values())).shape[0]
    Xi = np.zeros((N, 2 * n, 2 * n))
    Ups = np.zeros((N, 2 * n, 2 * n))
    Pm = np.zeros((N, 2 * n, 2 * n))
    Xi[:, :n, :n] = -skew(X)
    Ups[:, :n, :n] = sym(X)
    Pm[:, :n, :n] = Pi
    if frame == "body":
        Xi[:, :n, n:] = args["J"]
        Xi[:, n:, :n] = -np.swapaxes(args["J"], 1, 2)
        Xi[:, n:, n:] = -(args["C"] + skew(args["D"]))
        Ups[:, n:, n:] = sym(args["D"]) + Kd
        Pm[:, n:, n:] = args["M_inv"]
    else:
        Xi[:, :n, n:] = np.eye(n)
        Xi[:, n:, :n] = -np.eye(n)
        Xi[:, n:, n:] = -(args["S_H"] + skew(args["D_H"]))
        Ups[:, n:, n:] = sym(args["D_H"]) + Kd - args["M_eta_dot"] / 2
        Pm[:, n:, n:] = args["M_eta_inv"]
    return Xi, Ups, Pm


def printed_structure_blocks(
    frame: str, Lambda: np.ndarray, Pi: np.ndarray, Kd: np.ndarray, args: dict[str, np.ndarray]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The blocks as printed: Xi = [[0, I], [-I, -S^H]], Upsilon = diag(dphi/deta~ Pi^-1, D + Kd) (errata E4, E5)."""
    n = Lambda.shape[0]
    N = next(iter(args.values())).shape[0]
    Xi = np.zeros((N, 2 * n, 2 * n))
    Ups = np.zeros((N, 2 * n, 2 * n))
    Pm = np.zeros((N, 2 * n, 2 * n))
    Xi[:, :n, n:] = np.eye(n)
    Xi[:, n:, :n] = -np.eye(n)
    Ups[:, :n, :n] = rp.matmul(Lambda, rp.inv(Pi))
    Pm[:, :n, :n] = Pi
    if frame == "body":
        Xi[:, n:, n:] = -args["C"]
        Ups[:, n:, n:] = args["D"] + Kd
        Pm[:, n:, n:] = args["M_inv"]
    else:
        Xi[:, n:, n:] = -args["S_H"]
        Ups[:, n:, n:] = args["D_H"] + Kd
        Pm[:, n:, n:] = args["M_eta_inv"]
    return Xi, Ups, Pm


# ------------------------------------------------------------------ numerical evaluation


def parameter_values(m: Model, frame: str, eta: np.ndarray, nu: np.ndarray) -> dict[str, np.ndarray]:
    """The model's matrices along the actual state (eta, nu), for the opaque parameters of :class:`VirtualLoop`."""
    f = m.functions
    J = f["J"].numeric()(eta)
    eta_dot = rp.einsum("nij,nj->ni", J, nu)
    if frame == "body":
        from .numeric import vectorize

        J_inv_dot = vectorize(m.kin.J_inv_dot, [m.kin.eta, m.kin.eta_dot])(eta, eta_dot)
        return {"J": J, "J_inv": f["J_inv"].numeric()(eta), "J_inv_dot": J_inv_dot, "C": f["coriolis"].numeric()(nu), "D": f["damping"].numeric()(nu)}
    return {
        "M_eta": f["M_eta"].numeric()(eta),
        "M_eta_inv": f["M_eta_inv"].numeric()(eta),
        "M_eta_dot": f["M_eta_dot"].numeric()(eta, eta_dot),
        "C_eta": f["C_eta"].numeric()(eta, eta_dot),
        "D_eta": f["D_eta"].numeric()(eta, eta_dot),
    }


def loop_numeric(loop: VirtualLoop, expr: sp.Matrix):  # noqa: ANN201 - returns a closure
    """f(ref: 3 arrays, eta_v, p_v, e_v, s_v, params) -> (N, rows, cols) for an expression of ``loop``."""
    from .numeric import vectorize

    names = list(loop.parameters)
    groups = _reference_args(loop.symbols) + [loop.eta_v, loop.p_v, loop.e_v, loop.s_v]
    groups += [sp.Matrix(loop.parameters[k].reshape(len(loop.parameters[k]), 1)) for k in names]
    fn = vectorize(expr, groups)

    def evaluate(
        ref: tuple[np.ndarray, ...], eta_v: np.ndarray, p_v: np.ndarray, e_v: np.ndarray, s_v: np.ndarray, params: dict[str, np.ndarray]
    ) -> np.ndarray:
        flat = [params[k].reshape(params[k].shape[0], -1) for k in names]
        return fn(*ref, eta_v, p_v, e_v, s_v, *flat)

    return evaluate
