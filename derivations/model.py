"""Everything section III of the paper derives for one craft, in one object.

:func:`derive_model` goes from a validated :class:`~derivations.vessel.Vessel` to the
body-frame and inertial-frame port-Hamiltonian models; the controllers of section IV
build on the result (:mod:`derivations.pipeline`). The raw matrices are
kept over the symbols eta, eta_dot and nu; the public functions (``functions``)
name the step nu = J^-1 eta_dot, or p_b = J^T p, nu = M^-1 p_b and eta_dot = J nu, so no
expression is ever substituted into another. Nothing is simplified; the identity
catalog (:mod:`derivations.identities`) checks the results.

The time derivatives (M_eta_dot, C_eta, S^L_eta, E, S^H) are the structured forms of
:mod:`derivations.inertial`, through Omega = J^-1 J_dot over (eta, nu); the chain-rule
forms (``dM_eta`` here, and :mod:`derivations.inertial`'s reference functions) are what
the catalog's rows of :mod:`derivations.identity_rows_structure` check them against.
C(nu) is written over p_b wherever p_b is what the function is given (f_body, E, S^H).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass, field

import sympy as sp

from . import body, inertial
from .function import Deferred, Function, FunctionTable, function
from .kinematics import Kinematics, kinematics
from .kinetics import gradient, gvect, m2c, potential
from .vessel_types import Vessel


@dataclass(frozen=True)
class Model:
    """Symbols, matrices and public functions of one craft (paper section III).

    ``M_eta_dot``, ``C_eta``, ``S_L_christoffel``, ``S_L_alt`` and ``E`` are over
    ``kin.eta`` and ``kin.nu`` (nu = J^-1 eta_dot); ``dM_eta`` (the chain-rule
    partials, the reference) over ``kin.eta``.

    Symbol columns: ``kin.eta``, ``kin.nu``, ``kin.eta_dot``, ``p_b`` (body
    quasi-momentum, eq. momentum-body-frame), ``p`` (inertial momentum, eq.
    Diffeo-body-inertial), ``tau`` (body-frame force and moment).

    ``functions`` is read-only (a :class:`~derivations.function.FunctionTable`): the model is built
    with its complete mapping, and assigning to it raises ``TypeError``. The paper's printed, wrong
    forms in it (``S_H_printed``, ``f_alternative_printed``, ``tau_body_printed``,
    ``tau_inertial_printed``), which only the errata rows and tests read, are derived on first read.
    """

    vessel: Vessel
    kin: Kinematics
    p_b: sp.Matrix
    p: sp.Matrix
    tau: sp.Matrix
    M: sp.Matrix
    M_inv: sp.Matrix
    C: sp.Matrix
    D: sp.Matrix
    g: sp.Matrix
    P: sp.Expr
    M_eta: sp.Matrix
    M_eta_inv: sp.Matrix
    dM_eta: tuple[sp.Matrix, ...]
    M_eta_dot: sp.Matrix
    C_eta: sp.Matrix
    D_eta: sp.Matrix
    S_L_christoffel: sp.Matrix
    S_L_alt: sp.Matrix
    E: sp.Matrix
    functions: Mapping[str, Function] = field(default_factory=dict)

    def __post_init__(self) -> None:
        # a read-only table of a private copy: neither the caller's mapping nor the table can change the model
        object.__setattr__(self, "functions", FunctionTable(self.functions))

    @property
    def dof(self) -> int:
        return self.kin.dof


def derive_model(vessel: Vessel) -> Model:
    """Derive the body (eq. pH-body) and inertial (eq. pH-inertial, eq. pH-inertial-alternative) models.

    The result holds the functions of section III only; :func:`derivations.pipeline.derive`
    adds the tracking controllers of section IV."""
    n = vessel.dof
    kin = kinematics(n)
    eta, nu, eta_dot, J, J_inv = kin.eta, kin.nu, kin.eta_dot, kin.J, kin.J_inv
    p_b = sp.Matrix(sp.symbols([f"p_b{i + 1}" for i in range(n)], real=True))
    p = sp.Matrix(sp.symbols([f"p_n{i + 1}" for i in range(n)], real=True))
    tau = sp.Matrix(sp.symbols([f"tau{i + 1}" for i in range(n)], real=True))
    M = vessel.M
    M_inv = M.inv()  # M is a numeric matrix: this is exact arithmetic, not a symbolic inverse
    C = m2c(M, nu)
    D = vessel.D.xreplace(dict(zip(vessel.nu, nu)))
    g = gvect(vessel.restoring, eta)
    P = potential(vessel.restoring, eta)
    dP = gradient(P, eta)

    # --- body frame, eq. pH-body
    H_named = body.hamiltonian_named(p_b, nu, P)  # the same at nu = M^-1 p_b
    C_pb = inertial.coriolis_from_momentum(p_b)  # = C(M^-1 p_b), without M (M^-1 p_b)
    f_body = body.vector_field_body_named(J, dP, nu, C_pb + D, tau)  # nu = M^-1 p_b a named step

    # --- inertial frame in (eta, eta_dot), eq. matricesequations-inertial
    M_eta = inertial.mass_matrix_inertial(kin, M)
    M_eta_inv = inertial.mass_matrix_inertial_inv(kin, M_inv)
    dM_eta = inertial.mass_matrix_inertial_partials(kin, M)
    M_eta_dot = inertial.mass_matrix_inertial_dot_structured(kin, M)
    C_eta = inertial.coriolis_inertial_structured(kin, M, C)
    D_eta = inertial.damping_inertial(kin, D)
    g_eta = inertial.restoring_inertial(kin, g)
    S_chr = inertial.christoffel_skew_structured(kin, M)
    S_alt = inertial.alternative_skew(kin, M, C, kin.J_inv_dot_body)

    # --- inertial frame in (eta, p), eq. pH-inertial and Proposition 2
    L = inertial.interconnection_L(kin, p, C + D)
    dH_deta = inertial.kinetic_gradient_inertial(kin, p, nu) + dP
    f_in = inertial.vector_field_inertial(kin, dH_deta, eta_dot, L, tau)
    E_nu = inertial.skew_E_structured(kin, M, C)  # docs/errata.md E1: not the printed S^H - M_eta_dot/2
    E = inertial.skew_E_structured(kin, M, C_pb)  # the same at p_b = J^T p
    S_H = inertial.skew_SH_structured(kin, M, C_pb)
    f_alt = inertial.vector_field_alternative(kin, dP, eta_dot, E, D_eta, tau)

    i_eta, i_nu, i_eta_dot = ("eta", eta), ("nu", nu), ("eta_dot", eta_dot)
    i_p, i_pb, i_tau = ("p", p), ("p_b", p_b), ("tau", tau)
    from_eta_dot = ((nu, J_inv * eta_dot),)
    from_p = ((p_b, J.T * p), (nu, M_inv * p_b), (eta_dot, J * nu))
    from_pb = ((nu, M_inv * p_b),)

    @functools.cache
    def S_H_printed() -> sp.Matrix:
        Q = inertial.momentum_jacobian(kin, p)
        return J_inv.T * C * J_inv + (Q.T - Q) / 2

    def f_alt_printed() -> sp.Matrix:
        return inertial.vector_field_alternative(kin, dP, eta_dot, S_H_printed() - M_eta_dot / 2, D_eta, tau)

    fns = [
        function("J", [i_eta], J, "eq:FossenmodelLagrange", "Kinematic transformation, eta_dot = J(eta) nu."),
        function("J_inv", [i_eta], J_inv, "eq:FossenmodelLagrange", "Closed-form inverse of J(eta)."),
        function("mass_matrix", [], M, "eq:FossenmodelLagrange", "Total inertia M = M_RB + M_A, body frame."),
        function("coriolis", [i_nu], C, "eq:Coriolis-centripetal-Body", "Coriolis-centripetal matrix C(nu), skew."),
        function("damping", [i_nu], D, "eq:FossenmodelLagrange", "Hydrodynamic damping matrix D(nu)."),
        function("restoring", [i_eta], g, "eq:FossenmodelLagrange", "Restoring forces and moments g(eta), body frame."),
        function("potential", [i_eta], P, "assumptionDonaire", "Potential energy P(eta), J^T dP/deta = g."),
        function("M_eta", [i_eta], M_eta, "eq:matricesequations-inertial", "Inertial-frame inertia J^-T M J^-1."),
        function("M_eta_inv", [i_eta], M_eta_inv, "eq:pH-inertial-Hamiltonian", "M_eta^-1 = J M^-1 J^T."),
        function("M_eta_dot", [i_eta, i_eta_dot], M_eta_dot, "eq:CoriolisInertial", "Time derivative of M_eta along eta_dot.", from_eta_dot),
        function("C_eta", [i_eta, i_eta_dot], C_eta, "eq:matricesequations-inertial", "Fossen's inertial Coriolis matrix.", from_eta_dot),
        function("D_eta", [i_eta, i_eta_dot], D_eta, "eq:matricesequations-inertial", "Inertial damping J^-T D J^-1.", from_eta_dot),
        function("g_eta", [i_eta], g_eta, "eq:matricesequations-inertial", "Inertial restoring J^-T g = dP/deta."),
        function("S_L_christoffel", [i_eta, i_eta_dot], S_chr, "eq:SlLagrangian", "Skew matrix from the Christoffel symbols of M_eta.", from_eta_dot),
        function("S_L_alt", [i_eta, i_eta_dot], S_alt, "eq:SlLagrangian", "Alternative skew matrix printed after eq:SlLagrangian.", from_eta_dot),
        function("L", [i_eta, i_p], L, "eq:pH-inertial", "Interconnection-dissipation block L(eta, p).", from_p),
        function("E", [i_eta, i_p], E, "eq:pH-inertial-alternative", "E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (errata E1).", from_p),
        function("S_H", [i_eta, i_p], S_H, "eq:pH-inertial-alternative", "S^H = E + M_eta_dot/2, skew (errata E1).", from_p),
        function("D_H", [i_eta, i_p], D_eta, "eq:pH-inertial-alternative", "D^H = D_eta(eta, M_eta^-1 p).", from_p),
        function("H_body", [i_eta, i_pb], H_named, "eq:pH-body-Hamiltonian", "Hamiltonian in (eta, p_b).", from_pb),
        function(
            "H_inertial",
            [i_eta, i_p],
            H_named,  # = p^T M_eta^-1 p / 2 + P with p_b = J^T p and nu = M^-1 p_b named: no cancellation
            "eq:pH-inertial-Hamiltonian",
            "Hamiltonian in (eta, p).",
            from_p[:2],
        ),
        function("f_body", [i_eta, i_pb, i_tau], f_body, "eq:pH-body", "[eta_dot; p_b_dot] of the body pH model.", from_pb),
        function("f_inertial", [i_eta, i_p, i_tau], f_in, "eq:pH-inertial", "[eta_dot; p_dot] of the inertial pH model.", from_p),
        function("f_alternative", [i_eta, i_p, i_tau], f_alt, "eq:pH-inertial-alternative", "[eta_dot; p_dot] of Proposition 2, corrected E.", from_p),
        Deferred(
            "S_H_printed",
            lambda: function(
                "S_H_printed", [i_eta, i_p], S_H_printed(), "eq:pH-inertial-alternative", "S^H as printed in Proposition 2 (wrong, errata E1).", from_p
            )
        ),
        Deferred(
            "f_alternative_printed",
            lambda: function(
                "f_alternative_printed",
                [i_eta, i_p, i_tau],
                f_alt_printed(),
                "eq:pH-inertial-alternative",
                "Proposition 2 with the printed S^H (wrong, errata E1).",
                from_p,
            )
        ),
    ]
    return Model(
        vessel=vessel,
        kin=kin,
        p_b=p_b,
        p=p,
        tau=tau,
        M=M,
        M_inv=M_inv,
        C=C,
        D=D,
        g=g,
        P=P,
        M_eta=M_eta,
        M_eta_inv=M_eta_inv,
        dM_eta=dM_eta,
        M_eta_dot=M_eta_dot,
        C_eta=C_eta,
        D_eta=D_eta,
        S_L_christoffel=S_chr,
        S_L_alt=S_alt,
        E=E_nu,
        functions={f.name: f for f in fns},
    )
