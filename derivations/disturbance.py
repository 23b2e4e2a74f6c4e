"""Disturbance models for simulation and checks (not used by the controllers): forces in {n} and ocean current.

All three act on the body-frame plant of eq. FossenmodelLagrange, M nu_dot + C(nu) nu + D(nu) nu + g(eta) = tau,
eta_dot = J(eta) nu, and return the state derivative (eta_dot, nu_dot) for a batch of states.

(a) A constant force and moment w in {n} (NED axes; for 6 DOF the moment components act on the Euler-angle
    coordinates, as the inertial model eq. FossenmodelLagrange-intertial defines its forces): it enters the
    body-frame dynamics as J^T(eta) w, the body force whose inertial-frame counterpart tau_eta = J^-T tau is w
    (eq. matricesequations-inertial). A force fixed in {n} turns in {b} as the heading turns.
(b) A slowly varying w(t) in {n}: the same with w evaluated at time t.
(c) An irrotational ocean current, constant in {n} (Fossen, Handbook of Marine Craft Hydrodynamics and Motion
    Control, 2nd ed. 2021, ch. 10): current velocity V_c (m/s) in {n}, nu_c = J^-1(eta) [V_c; 0] (its linear part
    is R^T V_c, its angular part zero), nu_r = nu - nu_c, and

        M_RB nu_dot + C_RB(nu) nu + M_A nu_r_dot + C_A(nu_r) nu_r + D(nu_r) nu_r + g(eta) = tau,

    with nu_c_dot = (d/dt J^-1) [V_c; 0] along eta_dot = J nu. The split M = M_RB + M_A is an argument
    (``added_mass``). For an irrotational current constant in {n}, Fossen's Property 10.1 gives
    M_RB nu_dot + C_RB(nu) nu = M_RB nu_r_dot + C_RB(nu_r) nu_r for a rigid-body M_RB (mass times I in its
    translational block), so the model equals M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r + g = tau for every
    split whose M_RB has rigid-body form. The default treats the whole M as added mass, which is that form;
    it is also the only choice for a vessel file that gives only the total M (no rigid_body/added_mass split),
    and for a file with the split it gives the same motion as the file's M_RB and M_A
    (tests/test_integral.py checks the invariance, and that a split without rigid-body form differs). C_RB and
    C_A are the Kirchhoff matrices of M_RB and M_A (derivations.kinetics.m2c), linear in the mass matrix.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp

from .kinetics import m2c
from .model import Model
from .numeric import vectorize

Field = Callable[..., tuple[np.ndarray, np.ndarray]]


def _plant(model: Model) -> tuple[Callable[..., np.ndarray], Callable[..., np.ndarray], np.ndarray]:
    f = model.functions
    return f["J"].numeric("numpy"), f["f_body"].numeric("numpy"), np.array(model.M.tolist(), dtype=float)


def inertial_force(model: Model, w: Callable[[float], np.ndarray] | np.ndarray) -> Field:
    """Models (a) and (b): f(t, eta, nu, tau) -> (eta_dot, nu_dot) under tau + J^T(eta) w(t), w in {n}.

    ``w`` is a constant vector (n,) or (N, n), or a function of time returning one.
    """
    J_fn, f_body, M = _plant(model)
    n = model.dof
    M_inv = np.linalg.inv(M)

    def field(t: float, eta: np.ndarray, nu: np.ndarray, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        wt = np.broadcast_to(np.asarray(w(t) if callable(w) else w, dtype=float), eta.shape)
        J = J_fn(eta)
        out = f_body(eta, nu @ M.T, tau + np.einsum("nji,nj->ni", J, wt))[:, :, 0]
        return out[:, :n], out[:, n:] @ M_inv.T

    return field


def current_model(model: Model, V_c: np.ndarray, added_mass: np.ndarray | None = None) -> Field:
    """Model (c): f(t, eta, nu, tau) -> (eta_dot, nu_dot) in an irrotational current V_c constant in {n}.

    ``V_c``: (3,) current velocity in {n} (6 DOF: north, east, down; 3 DOF: (3,) or (2,), north and east; the
    yaw entry is ignored). ``added_mass``: M_A (n x n), default the whole M (see the module docstring: the
    result does not depend on the split for this current).
    """
    n, kin = model.dof, model.kin
    M = model.M
    M_A = sp.Matrix(M) if added_mass is None else sp.Matrix(added_mass.tolist()).applyfunc(lambda x: sp.Rational(repr(float(x))))
    M_RB = M - M_A
    lin = 2 if n == 3 else 3
    vc_sym = sp.Matrix(sp.symbols([f"Vc{i + 1}" for i in range(lin)], real=True))
    cur = sp.Matrix.vstack(vc_sym, sp.zeros(n - lin, 1))
    nu = kin.nu
    nu_c = kin.J_inv * cur
    nu_c_dot = kin.J_inv_dot.xreplace(dict(zip(kin.eta_dot, kin.J * nu))) * cur
    nu_r = nu - nu_c
    D_r = model.D.xreplace(dict(zip(nu, nu_r)))
    tau = model.tau
    rhs = tau - m2c(M_RB, nu) * nu - m2c(M_A, nu_r) * nu_r - D_r * nu_r - model.g + M_A * nu_c_dot
    nu_dot = M.inv() * rhs
    fn = vectorize(sp.Matrix.vstack(kin.J * nu, nu_dot), [kin.eta, nu, tau, vc_sym], "numpy")
    vc = np.asarray(V_c, dtype=float).ravel()[:lin]

    def field(t: float, eta: np.ndarray, nu_: np.ndarray, tau_: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        out = fn(eta, nu_, tau_, np.broadcast_to(vc, (len(eta), lin)))[:, :, 0]
        return out[:, :n], out[:, n:]

    return field


def current_velocity(model: Model, eta: np.ndarray, V_c: np.ndarray) -> np.ndarray:
    """nu_c = J^-1(eta) [V_c; 0]: the body velocity of a craft that drifts with the current (batched)."""
    n = model.dof
    lin = 2 if n == 3 else 3
    cur = np.zeros((len(eta), n))
    cur[:, :lin] = np.asarray(V_c, dtype=float).ravel()[:lin]
    J_inv = model.functions["J_inv"].numeric("numpy")(eta)
    return np.einsum("nij,nj->ni", J_inv, cur)
