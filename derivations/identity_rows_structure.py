"""The rows of the identity catalog for the structured forms: each generated form against the chain-rule form.

The model's time derivatives go through Omega = J^-1 J_dot (:mod:`derivations.kinematics`,
:mod:`derivations.inertial`), and C(nu) is written over p_b where a function is given p_b.
Each row checks one such form against the form it replaces, which stays in derivations as
the reference: d/dt by the chain rule on the entries of J^-1 (``kin.J_inv_dot``, ``kin.J_dot``),
the partials ``dM_eta`` and m2c(M, M^-1 p_b). For 3 DOF the check is symbolic and exact
(both sides are polynomials in cos(psi), sin(psi), reduced modulo cos^2 + sin^2 = 1); for
6 DOF it is numeric at the samples, with the size of the reference's terms,
|M| |nu| max(|J^-1|, 1)^2, as the scale (an exactly isotropic craft has M_eta_dot = 0).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp

from . import inertial
from .controllers import body_controller_composed, controller_symbols, inertial_controller_composed
from .identity_registry import Identity, registrar
from .identity_residuals import norm, rel
from .identity_samples import SAMPLES, Samples, control_samples
from .kinematics import ANGLE_MASK, inverse_rate_times, jacobian_times, transpose_times
from .kinetics import gradient, m2c
from .model import Model

#: The rows, in the order of the catalog.
ROWS: list[Identity] = []
identity = registrar(ROWS)

METHOD = f"symbolic (3 DOF), numeric, {SAMPLES} points (6 DOF)"


def trig_zero(residual: sp.Matrix, angle: sp.Symbol) -> tuple[float, str]:
    """Exact zero test of a matrix polynomial in cos(angle), sin(angle): the remainder modulo cos^2 + sin^2 - 1."""
    c, s = sp.symbols("_c _s", real=True)
    unit = s**2 + c**2 - 1
    for e in residual:
        poly = sp.expand(e.xreplace({sp.cos(angle): c, sp.sin(angle): s}))
        if poly != 0 and sp.expand(sp.rem(poly, unit, s)) != 0:
            return float("inf"), f"residual {e}"
    return 0.0, "exact"


def trig_zero_angles(residual: sp.Matrix, angles: list[sp.Symbol]) -> tuple[float, str]:
    """Exact zero test of a matrix of rational functions in cos, sin, tan of several angles.

    tan = sin/cos; each entry's numerator is reduced modulo cos^2 + sin^2 - 1 of every angle (the
    relations have coprime leading terms sin^2, so the successive remainders are a normal form).
    """
    cs = [sp.symbols(f"_c{k} _s{k}", real=True) for k in range(len(angles))]
    rep = {}
    for a, (c, s) in zip(angles, cs):
        rep.update({sp.cos(a): c, sp.sin(a): s, sp.tan(a): s / c})
    for e in residual:
        num = sp.expand(sp.numer(sp.together(e.xreplace(rep))))
        for c, s in cs:
            if num == 0:
                break
            num = sp.expand(sp.rem(num, s**2 + c**2 - 1, s))
        if num != 0:
            return float("inf"), f"residual {e}"
    return 0.0, "exact"


def _flat(m: Model, name: str) -> sp.Matrix:
    return m.functions[name].flat()


def _term_scale(m: Model, s: Samples) -> np.ndarray:
    """|M| |nu| max(|J^-1|, 1)^2 per point: the size of the terms both forms sum."""
    return float(np.abs(s.M).max()) * norm(s.nu) * np.maximum(norm(s.J_inv), 1.0) ** 2


def _compare(
    m: Model,
    s: Samples,
    name: str,
    reference: sp.Matrix | None,
    inputs: str,
) -> tuple[float, str]:
    """The model function ``name`` against ``reference`` (an expression over eta, eta_dot, nu).

    ``inputs`` is "eta_dot" (the function takes (eta, eta_dot)) or "p" (it takes (eta, p), at
    eta_dot = M_eta^-1 p = J nu).
    """
    kin = m.kin
    if m.dof == 3 and reference is not None:
        if inputs == "eta_dot":
            ref = reference.xreplace(dict(zip(kin.nu, kin.J_inv * kin.eta_dot)))
        else:
            nu = m.M_inv * (kin.J.T * m.p)
            ref = reference.xreplace({**dict(zip(kin.eta_dot, kin.J * nu)), **dict(zip(kin.nu, nu))})
        return trig_zero(_flat(m, name) - ref, kin.eta[2])
    got = s.eval(name, s.eta, s.eta_dot if inputs == "eta_dot" else s.p)
    want = _reference_values(m, s)[name]
    return rel(got, want, np.maximum(_term_scale(m, s), norm(want))), ""


def _reference(m: Model) -> dict[str, sp.Matrix]:
    """The chain-rule forms: M_eta_dot = A + A^T, A = J^-T M (J^-1)_dot; C_eta with J^-1 J_dot; E = C_eta - M_eta_dot."""
    kin = m.kin
    M_eta_dot = inertial.mass_matrix_inertial_dot(kin, m.M)
    C_eta = inertial.coriolis_inertial(kin, m.M, m.C)
    return {
        "M_eta_dot": M_eta_dot,
        "C_eta": C_eta,
        "S_L_christoffel": inertial.christoffel_skew(kin, m.dM_eta),
        "S_L_alt": inertial.alternative_skew(kin, m.M, m.C),
        "E": C_eta - M_eta_dot,
        "S_H": C_eta - M_eta_dot / 2,
    }


def _reference_values(m: Model, s: Samples) -> dict[str, np.ndarray]:
    """The chain-rule forms at the samples (eta, eta_dot = J nu, nu), evaluated once per craft and samples."""
    cache = s.__dict__.setdefault("_structure_reference", {})
    key = id(m.M), id(m.kin)
    if key not in cache:
        kin = m.kin
        cache[key] = {k: Samples.raw(v, [kin.eta, kin.eta_dot, kin.nu], s.eta, s.eta_dot, s.nu) for k, v in _reference(m).items()}
    return cache[key]


def _rows_of(names: tuple[str, ...], inputs: str) -> Callable[[Model, Samples], tuple[float, str]]:
    def check(m: Model, s: Samples) -> tuple[float, str]:
        ref = _reference(m) if m.dof == 3 else {}
        worst, detail = 0.0, ""
        for name in names:
            err, d = _compare(m, s, name, ref.get(name), inputs)
            if err > worst or not np.isfinite(err):
                worst, detail = err, f"{name}: {d}"
        return worst, detail or "exact"

    return check


@identity(
    "eq:FossenmodelLagrange/Omega",
    "Omega = J^-1 J_dot along eta_dot = J nu is blockdiag(S(nu_2), T^-1 T_dot) (3 DOF: r S(e_3)), "
    "and Omega_j = J^-1 dJ/deta_j in closed form",
    METHOD,
)
def _omega(m: Model, s: Samples) -> tuple[float, str]:
    kin = m.kin
    chain = (kin.J_inv * kin.J_dot).xreplace(dict(zip(kin.eta_dot, kin.J * kin.nu)))
    partials = [kin.J_inv * kin.J.diff(q) - Om for q, Om in zip(kin.eta, kin.dOmega)]
    if m.dof == 3:
        err, detail = trig_zero(chain - kin.Omega, kin.eta[2])
        for k, r in enumerate(partials):
            e, d = trig_zero(r, kin.eta[2])
            if e > err:
                err, detail = e, f"Omega_{k}: {d}"
        return err, detail
    Om = Samples.raw(kin.Omega, [kin.eta, kin.nu], s.eta, s.nu)
    ref = Samples.raw(chain, [kin.eta, kin.nu], s.eta, s.nu)
    scale = norm(s.nu) * np.maximum(norm(s.J_inv), 1.0) ** 2
    err = rel(Om, ref, np.maximum(scale, norm(ref)))
    for q, Omk in zip(kin.eta, kin.dOmega):
        a = Samples.raw(Omk, [kin.eta], s.eta)
        b = Samples.raw(kin.J_inv * kin.J.diff(q), [kin.eta], s.eta)
        err = max(err, rel(a, b, np.maximum(np.maximum(norm(s.J_inv), 1.0) ** 2, norm(b))))
    return err, ""


@identity(
    "eq:CoriolisInertial/structured",
    "M_eta_dot = -J^-T (M Omega + Omega^T M) J^-1 equals d/dt (J^-T M J^-1) by the chain rule",
    METHOD,
)
def _m_eta_dot(m: Model, s: Samples) -> tuple[float, str]:
    return _rows_of(("M_eta_dot",), "eta_dot")(m, s)


@identity(
    "eq:SlLagrangian/structured",
    "S^L_eta = (G - G^T)/2, G_:j = -J^-T (M Omega_j + Omega_j^T M) nu, equals the Christoffel form over the partials dM_eta/deta_j",
    METHOD,
)
def _s_l(m: Model, s: Samples) -> tuple[float, str]:
    return _rows_of(("S_L_christoffel",), "eta_dot")(m, s)


@identity(
    "eq:matricesequations-inertial/structured",
    "C_eta = J^-T (C - M Omega) J^-1 equals J^-T (C - M J^-1 J_dot) J^-1, and the alternative S^L with (J^-1)_dot = -Omega J^-1 "
    "the one with the chain-rule (J^-1)_dot",
    METHOD,
)
def _c_eta(m: Model, s: Samples) -> tuple[float, str]:
    return _rows_of(("C_eta", "S_L_alt"), "eta_dot")(m, s)


@identity(
    "eq:pH-inertial-alternative/structured",
    "E = J^-T (C + Omega^T M) J^-1 and S^H = J^-T (C + (Omega^T M - M Omega)/2) J^-1, C over p_b = J^T p, equal "
    "C_eta - M_eta_dot and C_eta - M_eta_dot/2 of the chain-rule forms at eta_dot = M_eta^-1 p",
    METHOD,
)
def _e(m: Model, s: Samples) -> tuple[float, str]:
    return _rows_of(("E", "S_H"), "p")(m, s)


@identity(
    "eq:Coriolis-centripetal-Body/momentum",
    "f_body with C over p_b, [[0, -S(p_b1)], [-S(p_b1), -S(p_b2)]], is eq. pH-body with C(M^-1 p_b) of m2c",
    "symbolic",
)
def _c_momentum(m: Model, s: Samples) -> tuple[float, str]:
    f = m.functions["f_body"]
    nu = m.M_inv * m.p_b
    J2 = m2c(m.M, nu) + m.D.xreplace(dict(zip(m.kin.nu, nu)))
    rhs = sp.Matrix.vstack(m.kin.J * nu, -m.kin.J.T * gradient(m.P, m.kin.eta) - J2 * nu + m.tau)
    residual = (f.flat() - rhs).applyfunc(sp.expand)
    nonzero = [e for e in residual if e != 0]
    return (0.0, "exact") if not nonzero else (float("inf"), f"residual {nonzero[0]}")


@identity(
    "eq:controlaw1-inertial/structured",
    "tau_inertial = M nu_r_dot + (C + D) nu_r + J^T (dP/deta - Pi eta~ - Kd (eta_dot - v_ref)), nu_r = J^-1 v_ref, equals "
    "J^T tau_eta composed of M_eta, the chain-rule M_eta_dot, C_eta and D_eta",
)
def _tau_inertial(m: Model, s: Samples) -> tuple[float, str]:
    c = control_samples(s)
    args = (s.eta, s.nu, *c.ref, *c.gains)
    got = s.eval("tau_inertial", *args)
    cache = s.__dict__.setdefault("_structure_reference", {})
    key = "tau_inertial", id(m.M), id(m.kin)
    if key not in cache:
        cache[key] = inertial_controller_composed(m, controller_symbols(m.dof)).numeric()(*args)
    want = cache[key]
    return rel(got, want), ""


@identity(
    "eq:FossenmodelLagrange/inverse-rate",
    "(J^-1)_dot v = [nu_r,1 x nu_2; phi_dot (0, nu_r6, -nu_r5) - theta_dot v_6 (cos theta, sin theta sin phi, sin theta cos phi)] "
    "(3 DOF: -r S(e_3) nu_r), nu_r = J^-1 v, equals the chain-rule (J^-1)_dot v along eta_dot = J nu",
    "symbolic",
)
def _inverse_rate(m: Model, s: Samples) -> tuple[float, str]:
    kin = m.kin
    v = sp.Matrix(sp.symbols([f"_v{i + 1}" for i in range(m.dof)], real=True))
    eta_dot = kin.J * kin.nu
    closed = inverse_rate_times(kin, v, kin.J_inv * v, eta_dot)
    chain = (kin.J_inv_dot * v).xreplace(dict(zip(kin.eta_dot, eta_dot)))
    return trig_zero_angles(closed - chain, [a for a, angle in zip(kin.eta, ANGLE_MASK[m.dof]) if angle])


@identity(
    "eq:FossenmodelLagrange/products",
    "J nu and J^T w with the Euler-rate block factored, T nu_2 = (p + sin(theta) k, q cos(phi) - r sin(phi), k), "
    "k = (q sin(phi) + r cos(phi))/cos(theta), and T^T w_2 over k = (sin(theta) w_4 + w_6)/cos(theta), equal J nu and J^T w",
    "symbolic",
)
def _products(m: Model, s: Samples) -> tuple[float, str]:
    kin = m.kin
    w = sp.Matrix(sp.symbols([f"_w{i + 1}" for i in range(m.dof)], real=True))
    residual = sp.Matrix.vstack(jacobian_times(kin, kin.nu) - kin.J * kin.nu, transpose_times(kin, w) - kin.J.T * w)
    return trig_zero_angles(residual, [a for a, angle in zip(kin.eta, ANGLE_MASK[m.dof]) if angle])


@identity(
    "eq:controlaw1/structured",
    "tau_body = M nu_r_dot + (C + D) nu_r + J^T (dP/deta - Pi eta~) - Kd (nu - nu_r), nu_r = J^-1 v_ref, "
    "nu_r_dot = J^-1 (eta_d_ddot - Lambda eta~_dot) + (J^-1)_dot v_ref, equals Proposition 3 composed: "
    "p_r^b_dot + J^T dP/deta + (C + D) M^-1 p_r^b - (J^T Pi) eta~ - Kd M^-1 sigma",
)
def _tau_body(m: Model, s: Samples) -> tuple[float, str]:
    c = control_samples(s)
    args = (s.eta, s.nu, *c.ref, *c.gains)
    got = s.eval("tau_body", *args)
    cache = s.__dict__.setdefault("_structure_reference", {})
    key = "tau_body", id(m.M), id(m.kin)
    if key not in cache:
        cache[key] = body_controller_composed(m, controller_symbols(m.dof)).numeric()(*args)
    want = cache[key]
    return rel(got, want), ""
