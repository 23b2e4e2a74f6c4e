"""Kinematics: closed-form J^-1, time derivatives, and the 6-DOF blocks against independent constructions."""

from __future__ import annotations

import re

import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations.kinematics import Rzyx, Tzyx, Tzyx_inv, kinematics
from marine_ph.derivations.numeric import vectorize

RNG = np.random.default_rng(7)


@pytest.mark.parametrize("dof", [3, 6])
def test_closed_form_inverse(dof: int) -> None:
    k = kinematics(dof)
    eta = RNG.uniform(-1.3, 1.3, size=(50, dof))
    J = vectorize(k.J, [k.eta])(eta)
    J_inv = vectorize(k.J_inv, [k.eta])(eta)
    assert np.allclose(J_inv, np.linalg.inv(J), rtol=0, atol=1e-12)


@pytest.mark.parametrize("dof", [3, 6])
def test_time_derivatives_against_finite_differences(dof: int) -> None:
    k = kinematics(dof)
    J = vectorize(k.J, [k.eta])
    J_inv = vectorize(k.J_inv, [k.eta])
    J_dot = vectorize(k.J_dot, [k.eta, k.eta_dot])
    J_inv_dot = vectorize(k.J_inv_dot, [k.eta, k.eta_dot])
    eta = RNG.uniform(-1.2, 1.2, size=(20, dof))
    eta_dot = RNG.uniform(-1, 1, size=(20, dof))
    h = 1e-6
    fd = (J(eta + h * eta_dot) - J(eta - h * eta_dot)) / (2 * h)
    fd_inv = (J_inv(eta + h * eta_dot) - J_inv(eta - h * eta_dot)) / (2 * h)
    assert np.allclose(J_dot(eta, eta_dot), fd, atol=1e-7)
    assert np.allclose(J_inv_dot(eta, eta_dot), fd_inv, atol=1e-7)


def test_rzyx_is_the_product_of_elementary_rotations() -> None:
    phi, theta, psi = sp.symbols("phi theta psi", real=True)
    Rx = sp.Matrix([[1, 0, 0], [0, sp.cos(phi), -sp.sin(phi)], [0, sp.sin(phi), sp.cos(phi)]])
    Ry = sp.Matrix([[sp.cos(theta), 0, sp.sin(theta)], [0, 1, 0], [-sp.sin(theta), 0, sp.cos(theta)]])
    Rz = sp.Matrix([[sp.cos(psi), -sp.sin(psi), 0], [sp.sin(psi), sp.cos(psi), 0], [0, 0, 1]])
    assert (Rzyx(phi, theta, psi) - Rz * Ry * Rx).applyfunc(sp.expand) == sp.zeros(3, 3)


def test_tzyx_maps_body_rates_to_euler_rates() -> None:
    """Omega_b = e_x phi_dot + Rx^T e_y theta_dot + Rx^T Ry^T e_z psi_dot inverts T(Theta)."""
    phi, theta = sp.symbols("phi theta", real=True)
    Rx = sp.Matrix([[1, 0, 0], [0, sp.cos(phi), -sp.sin(phi)], [0, sp.sin(phi), sp.cos(phi)]])
    Ry = sp.Matrix([[sp.cos(theta), 0, sp.sin(theta)], [0, 1, 0], [-sp.sin(theta), 0, sp.cos(theta)]])
    e = sp.eye(3)
    T_inv = sp.Matrix.hstack(e[:, 0], Rx.T * e[:, 1], Rx.T * Ry.T * e[:, 2])
    assert (T_inv - Tzyx_inv(phi, theta)).applyfunc(sp.simplify) == sp.zeros(3, 3)
    assert (Tzyx(phi, theta) * T_inv).applyfunc(sp.simplify) == sp.eye(3)


def test_no_symbolic_inverse_in_derivations() -> None:
    from pathlib import Path

    src = "".join(p.read_text() for p in (Path(__file__).parent.parent / "derivations").glob("*.py"))
    # numeric inverses are allowed: the clipped pseudo-inverse baseline of derivations.thruster_sim is one, and
    # derivations.reproducible's (rp.inv) of the catalog's matrices
    symbolic = src.replace("M.inv()", "").replace("np.linalg.inv(", "").replace("np.linalg.pinv(", "").replace("rp.inv(", "")
    assert ".inv(" not in symbolic and "inv_quick" not in symbolic, "only the numeric M may be inverted symbolically-exactly"
    # SymPy's Matrix.inverse_ADJ / inverse_LU / inverse_GE / inverse_CH ... (not names such as inverse_rate_times)
    assert re.search(r"\.inverse_[A-Z]", symbolic) is None and ".pinv(" not in symbolic
