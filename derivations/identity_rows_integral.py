"""The rows of the identity catalog for the integral extension of both laws (derivations.integral).

For one craft and frame: the extended virtual system at the actual state is the closed loop with the
integral law; its Jacobian has the augmented structure (Xi - Upsilon) Pi_x; the stated metric satisfies
the differential dissipation inequality with the certified rate beta_I at sampled states; beta_I > 0 is
proved (docs/integral-action.md, Lemma 2).
"""

from __future__ import annotations

import numpy as np

from . import reproducible as rp
from .certificates import sym
from .identity_registry import TOL, Check, Identity, registrar
from .identity_residuals import rel
from .identity_samples import Samples, control_samples
from .integral import IntegralLoop, integral_controllers, integral_gain, integral_loop, integral_rate, integral_structure_blocks, metric, verify_rate
from .model import Model

ROWS: list[Identity] = []
identity = registrar(ROWS)


def _z_samples(s: Samples) -> np.ndarray:
    rng = np.random.default_rng(7)
    return rng.uniform(-1.0, 1.0, size=s.eta.shape)


def _numeric(loop: IntegralLoop, expr):  # noqa: ANN001, ANN202 - returns a closure
    from .numeric import vectorize

    names = list(loop.parameters)
    groups = [loop.symbols.eta_d, loop.symbols.eta_d_dot, loop.symbols.eta_d_ddot, loop.eta_v, loop.p_v, loop.z_v, loop.e_v, loop.s_v]
    groups += [loop.parameters[k].reshape(len(loop.parameters[k]), 1) for k in names]
    fn = vectorize(expr, groups)
    return lambda ref, eta_v, p_v, z_v, e_v, s_v, params: fn(*ref, eta_v, p_v, z_v, e_v, s_v, *[params[k].reshape(params[k].shape[0], -1) for k in names])


def _virtual_equals_actual(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = control_samples(s)
        n = m.dof
        loop = integral_loop(m, frame)
        z = _z_samples(s)
        zero = np.zeros_like(s.eta)
        x = s.p_b if frame == "body" else s.p
        phi = _numeric(loop, loop.phi_v)(c.ref, s.eta, x, z, zero, zero, c.params[frame])[:, :, 0]
        Ki = np.broadcast_to(integral_gain(m.vessel.gains).reshape(1, -1), (len(z), n * n))
        out = integral_controllers(m)[frame].numeric()(s.eta, s.nu, *c.ref, z, *c.gains, Ki)[:, :, 0]
        tau, z_dot = out[:, :n], out[:, n:]
        plant = s.eval("f_body", s.eta, s.p_b, tau)[:, :, 0] if frame == "body" else s.eval("f_inertial", s.eta, s.p, tau)[:, :, 0]
        actual = np.hstack([plant, z_dot])
        return rel(phi, actual), f"closed loop with tau_{frame}_integral and z_dot"

    return check


def _blocks(m: Model, s: Samples, frame: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    c = control_samples(s)
    key = f"integral_{frame}"
    if key not in c.jacobians:
        loop = integral_loop(m, frame)
        z = _z_samples(s)
        c.jacobians[key] = _numeric(loop, loop.jacobian)(c.ref, c.eta_v, c.p_v, z, c.e_v, c.s_v, c.params[frame])
    par = c.params[frame]
    if frame == "body":
        args = {"J": par["J"], "C": par["C"], "D": par["D"], "M_inv": np.broadcast_to(rp.inv(s.M), par["J"].shape)}
    else:
        args = {"S_H": par["C_eta"] - par["M_eta_dot"] / 2, "D_H": par["D_eta"], "M_eta_dot": par["M_eta_dot"], "M_eta_inv": par["M_eta_inv"]}
    Xi, Ups, Pm = integral_structure_blocks(frame, m.vessel.gains, integral_gain(m.vessel.gains), args)
    return c.jacobians[key], Xi, Ups, Pm


def _structure(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        A, Xi, Ups, Pm = _blocks(m, s, frame)
        n = m.dof
        err = max(rel(A, rp.matmul(Xi - Ups, Pm)), rel(Xi, -np.swapaxes(Xi, 1, 2)), rel(Ups, np.swapaxes(Ups, 1, 2)))
        lossless = float(np.abs(Ups[:, 2 * n :, :]).max())
        return max(err, lossless), "Xi skew with Xi_23 = -Xi_32^T (J in the body frame, I in the inertial), Upsilon symmetric, Upsilon_33 = 0"

    return check


def _metric_args(m: Model, s: Samples, frame: str) -> dict[str, np.ndarray]:
    par = control_samples(s).params[frame]
    if frame == "body":
        return {"J_inv": par["J_inv"], "J_inv_dot": np.swapaxes(par["J_inv_dot"], 1, 2), "M_inv": np.broadcast_to(rp.inv(s.M), par["J"].shape)}
    return {"M_eta_inv": par["M_eta_inv"], "M_eta_dot": par["M_eta_dot"]}


def _dissipation(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        A, _, _, _ = _blocks(m, s, frame)
        cert = integral_rate(m, frame)
        P, Pd = metric(frame, m.vessel.gains, integral_gain(m.vessel.gains), cert.eps, _metric_args(m, s, frame))
        Q = sym(Pd + rp.matmul(np.swapaxes(A, 1, 2), P) + rp.matmul(P, A)) + 2 * cert.beta_I * P
        worst = rp.eigvalsh(Q)[:, -1]
        scale = np.abs(rp.matmul(np.swapaxes(A, 1, 2), P)).reshape(len(Q), -1).max(axis=1)
        d = 1 / np.sqrt(rp.einsum("nii->ni", P))
        lam_P = float(rp.eigvalsh(sym(P) * d[:, :, None] * d[:, None, :])[:, 0].min())  # diagonally scaled: P spans many decades
        err = float(max(0.0, np.max(worst / scale)))
        if lam_P <= 0:
            return float("inf"), f"metric not positive definite (min eigenvalue {lam_P:.3g})"
        return err, f"P_dot + A^T P + P A <= -2 beta_I P with beta_I = {cert.beta_I:.3g} 1/s, eps = {cert.eps:.3g}; P > 0 (scaled min eigenvalue {lam_P:.3g})"

    return check


def _rate(frame: str) -> Check:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        c = integral_rate(m, frame)
        margin = verify_rate(c)
        ok = c.beta_I > 0 and margin >= 0 and c.eps * c.c3 < 1 and all(p.proved for p in c.proofs)
        detail = (
            f"beta_I = {c.beta_I:.3g} 1/s (beta_eta {c.beta_eta:.4g}, momentum part {c.beta_p:.4g}; eps = {c.eps:.3g}; "
            f"c1 {c.c1:.3g}, c3 {c.c3:.3g}, cQ {c.cQ:.3g}, cE {c.cE:.3g}), proved over {c.domain}; "
            f"ISS: V_dot <= -beta_I V + {c.gamma:.3g} |w_dot|, limsup |eta~| <= {c.error_gain:.3g} sup |w_dot|"
        )
        return (0.0 if ok else float("inf")), detail

    return check


for _frame in ("body", "inertial"):
    identity(
        f"integral:virtualcontrolsystemTheorem/{_frame}", f"{_frame} frame with integral action: the extended virtual system at x_v = x is the closed loop"
    )(_virtual_equals_actual(_frame))
    identity(
        f"integral:feedbackinterconnectionsystemsvariational/{_frame}",
        f"{_frame} frame with integral action: d(x~_dot)/d(eta~, sigma, z~) = (Xi - Upsilon) Pi_x, Pi_x = diag(Pi, M^-1 or M_eta^-1, Ki), lossless in z~",
    )(_structure(_frame))
    identity(
        f"integral:dPBCinequality/{_frame}",
        f"{_frame} frame with integral action: the differential dissipation inequality of the metric W (docs/integral-action.md) with the certified beta_I",
    )(_dissipation(_frame))
    identity(f"integral:trackingrate/{_frame}", f"{_frame} frame with integral action: certified rate beta_I > 0 (Lemma 2), proved", "proof")(_rate(_frame))

__all__ = ["ROWS", "TOL"]
