"""The rows of the identity catalog for section IV: the certificates of both tracking controllers.

Each row checks, for one craft and frame, a step of the paper's argument that the
v-dPBC controller tracks: the closed-loop virtual system, its structure
(Xi - Upsilon) Pi, Lemma 1's inequality, differential passivity and the certified rates.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from . import reproducible as rp
from .certificates import (
    loop_numeric,
    metric_rate,
    printed_structure_blocks,
    rates,
    structure_blocks,
    sym,
    virtual_loop,
)
from .identity_registry import TOL, Check, Identity, registrar
from .identity_residuals import norm, quad, rel
from .identity_samples import Samples, control_samples
from .model import Model

#: The rows, in the order of the catalog.
ROWS: list[Identity] = []
identity = registrar(ROWS)


def _actual_state(frame: str, s: Samples) -> np.ndarray:
    return s.p_b if frame == "body" else s.p


def _virtual_equals_actual(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = control_samples(s)
        loop = virtual_loop(m, frame)
        zero = np.zeros_like(s.eta)
        phi = loop_numeric(loop, loop.phi_v)(c.ref, s.eta, _actual_state(frame, s), zero, zero, c.params[frame])[:, :, 0]
        tau = s.eval(f"tau_{frame}", s.eta, s.nu, *c.ref, *c.gains)[:, :, 0]
        if frame == "body":
            actual = s.eval("f_body", s.eta, s.p_b, tau)[:, :, 0]
        else:
            actual = s.eval("f_inertial", s.eta, s.p, tau)[:, :, 0]
        return rel(phi, actual), f"closed loop with tau_{frame}"

    return check


def _feedforward(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = control_samples(s)
        loop = virtual_loop(m, frame)
        f = loop_numeric(loop, loop.error_field)
        zero = np.zeros_like(s.eta)
        at_zero = f(c.ref, zero, zero, zero, zero, c.params[frame])[:, :, 0]
        scale = norm(f(c.ref, zero, zero, c.e_v, c.s_v, c.params[frame])[:, :, 0])
        return rel(at_zero, np.zeros_like(at_zero), scale), "x~_v = 0 solves the closed-loop virtual system"

    return check


def blocks(m: Model, s: Samples, frame: str, printed: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(jacobian, Xi, Upsilon, Pi_x) at the samples; the Jacobian is evaluated once per frame."""
    c = control_samples(s)
    if frame not in c.jacobians:
        loop = virtual_loop(m, frame)
        c.jacobians[frame] = loop_numeric(loop, loop.jacobian)(c.ref, c.eta_v, c.p_v, c.e_v, c.s_v, c.params[frame])
    A = c.jacobians[frame]
    g = m.vessel.gains
    par = c.params[frame]
    if frame == "body":
        args = {"J": par["J"], "C": par["C"], "D": par["D"], "M_inv": np.broadcast_to(rp.inv(s.M), par["J"].shape)}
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
        A, Xi, Ups, Pm = blocks(m, s, frame)
        err = rel(A, rp.matmul(Xi - Ups, Pm))
        err = max(err, rel(Xi, -np.swapaxes(Xi, 1, 2)), rel(Ups, np.swapaxes(Ups, 1, 2)))
        n = m.dof
        lam = rp.eigvalsh(Ups)[:, 0].min()
        lam22 = rp.eigvalsh(Ups[:, n:, n:])[:, 0].min()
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
        par = control_samples(s).params["inertial"]
        out[:, n:, n:] = -rp.matmul(rp.matmul(par["M_eta_inv"], par["M_eta_dot"]), par["M_eta_inv"])
    return out


def _frame_rate(m: Model, frame: str) -> float:
    r = rates(m)
    return r.body if frame == "body" else r.inertial


def _dpbc(frame: str) -> Check:
    """Lemma 1's inequality at the samples, and the differential passivity inequality it gives (one row: the two are the
    same inequality once delta_y = Psi^T Pi delta_x)."""

    def check(m: Model, s: Samples) -> tuple[float, str]:
        _, _, Ups, Pm = blocks(m, s, frame)
        beta = _frame_rate(m, frame)
        Q = _metric_dot(m, s, frame) - 2 * rp.matmul(rp.matmul(Pm, Ups), Pm) + 2 * beta * Pm
        worst = rp.eigvalsh(sym(Q))[:, -1]
        scale = np.abs(rp.matmul(rp.matmul(Pm, Ups), Pm)).reshape(len(Q), -1).max(axis=1)
        lemma = float(max(0.0, np.max(worst / scale)))
        passivity = _passivity(frame)(m, s)
        return max(lemma, passivity), (
            f"Pi_dot - 2 Pi Upsilon Pi <= -2 beta Pi with beta = {beta:.4g} 1/s; at sampled variations "
            f"dW/dt <= dy^T dw - 2 beta W (excess {passivity:.1e})"
        )

    return check


def _passivity(frame: str) -> Callable[[Model, Samples], float]:
    """The differential passivity inequality dW/dt <= delta_y^T delta_omega - 2 beta W at sampled states and variations."""

    def check(m: Model, s: Samples) -> float:
        n = m.dof
        c = control_samples(s)
        A, _, _, Pm = blocks(m, s, frame)
        beta = _frame_rate(m, frame)
        dx, dw = c.dx, c.dw
        Psi = np.vstack([np.zeros((n, n)), np.eye(n)])
        W = 0.5 * quad(dx, Pm, dx)
        dW = quad(dx, rp.matmul(Pm, A), dx) + rp.einsum("ni,nij,jk,nk->n", dx, Pm, Psi, dw) + 0.5 * quad(dx, _metric_dot(m, s, frame), dx)
        dy = rp.einsum("ij,njk,nk->ni", Psi.T, Pm, dx)
        supply = np.sum(dy * dw, axis=1)
        excess = dW - supply + 2 * beta * W
        scale = np.abs(quad(dx, rp.matmul(Pm, A), dx)) + np.abs(supply) + 2 * beta * W
        return float(max(0.0, np.max(excess / scale)))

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
identity(
    "eq:dPBCinequality/body",
    "body frame: Lemma 1's inequality Pi_dot - 2 Pi Upsilon Pi <= -2 beta^b Pi, and with it "
    "eq. differentialpassivityinequality, dW/dt <= delta_y^T delta_omega - 2 beta^b W",
)(_dpbc("body"))
identity(
    "eq:dPBCinequality/inertial",
    "inertial frame: Lemma 1's inequality Pi_dot - 2 Pi Upsilon Pi <= -2 beta Pi, and with it "
    "eq. differentialpassivityinequality, dW/dt <= delta_y^T delta_omega - 2 beta W",
)(_dpbc("inertial"))


@identity(
    "eq:controllaw-positionmetricinquality",
    "Pi_dot - Pi Lambda - Lambda^T Pi <= -2 beta_eta Pi with the largest beta_eta (Pi constant)",
    "eigenvalues",
)
def _metric_inequality(m: Model, s: Samples) -> tuple[float, str]:
    g = m.vessel.gains
    b = metric_rate(g.Lambda, g.Pi)
    slack = rp.eigvalsh(sym(rp.matmul(g.Pi, g.Lambda) + rp.matmul(g.Lambda.T, g.Pi) - 2 * b * g.Pi))[0]
    beyond = rp.eigvalsh(sym(rp.matmul(g.Pi, g.Lambda) + rp.matmul(g.Lambda.T, g.Pi) - 2 * b * (1 + 1e-6) * g.Pi))[0]
    scale = np.abs(rp.matmul(g.Pi, g.Lambda)).max()
    ok = b > 0 and slack >= -TOL * scale and beyond < 0
    return (abs(slack) / scale if ok else float("inf")), f"beta_eta = {b:.6g} 1/s"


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
