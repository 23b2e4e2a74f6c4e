"""The identity catalog passes for every shipped vessel, and it can fail."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations.function import function
from marine_ph.derivations.identities import CATALOG, SAMPLES, Samples, run_catalog, run_errata

from .conftest import REQUIRED, VESSEL_NAMES, model, samples

IDS = [i.id for i in CATALOG]


def test_required_vessels_are_shipped() -> None:
    for name in REQUIRED:
        assert name in VESSEL_NAMES
    assert any(model(n).dof == 6 and model(n).vessel.restoring is not None for n in VESSEL_NAMES)


def test_catalog_covers_section_iii() -> None:
    required = {
        "eq:FossenmodelLagrange/M",
        "eq:Coriolis-centripetal-Body/skew",
        "eq:Coriolis-centripetal-Body",
        "eq:Coriolis-centripetal-Body/workless",
        "eq:FossenmodelLagrange/D",
        "assumptionDonaire",
        "eq:pH-body",
        "eq:pH-body-Hamiltonian/power",
        "eq:FossenmodelLagrange-intertial",
        "eq:CoriolisInertial",
        "eq:CoriolisInertial/workless",
        "eq:Cortiolis-Smatrix/Mdot-2C",
        "eq:SlLagrangian/skew",
        "eq:SlLagrangian/alt-skew",
        "eq:Cortiolis-Smatrix/christoffel",
        "eq:Cortiolis-Smatrix/alt",
        "eq:pH-inertial",
        "eq:pH-inertial-alternative",
        "eq:pH-inertial-Hamiltonian",
    }
    assert required <= set(IDS)
    assert len(IDS) == len(set(IDS))
    assert SAMPLES >= 200


@pytest.mark.parametrize("name", VESSEL_NAMES)
def test_catalog_passes(name: str) -> None:
    results = run_catalog(model(name), samples(name))
    failed = [f"{r.id}: error {r.error:.3g} > {r.tolerance:.0e} {r.detail}" for r in results if not r.passed]
    assert not failed, failed
    assert len(results) == len(CATALOG)


def test_samples_respect_pitch_bound() -> None:
    s = samples("rexrov")
    assert np.max(np.abs(s.eta[:, 4])) < np.deg2rad(80)
    assert len(s.eta) >= 200


def _check(name: str, ident: str, m):  # noqa: ANN202
    s = Samples(m)
    entry = next(i for i in CATALOG if i.id == ident)
    err, _ = entry.check(m, s)
    return err, entry.tolerance


@pytest.mark.parametrize("name", REQUIRED)
def test_catalog_catches_a_wrong_coriolis(name: str) -> None:
    """Replacing C_eta by its transpose (a plausible slip) must fail eq:CoriolisInertial."""
    m = model(name)
    wrong = dataclasses.replace(m.functions["C_eta"], output=m.functions["C_eta"].output.T)
    m_bad = dataclasses.replace(m, functions={**m.functions, "C_eta": wrong})
    err, tol = _check(name, "eq:CoriolisInertial", m_bad)
    assert err > 1e3 * tol


@pytest.mark.parametrize("name", REQUIRED)
def test_catalog_catches_a_wrong_sign_in_L(name: str) -> None:
    """Flipping the sign of the Q^T - Q part of L must fail eq:pH-inertial."""
    from marine_ph.derivations.inertial import momentum_jacobian

    m = model(name)
    Q = momentum_jacobian(m.kin, m.p)
    f = m.functions["f_inertial"]
    n = m.dof
    eta_dot = m.kin.eta_dot
    bad_out = f.output + sp.Matrix.vstack(sp.zeros(n, 1), 2 * (Q.T - Q) * eta_dot)
    bad = function(f.name, f.inputs, bad_out, f.equation, f.doc, f.steps)
    m_bad = dataclasses.replace(m, functions={**m.functions, "f_inertial": bad})
    err, tol = _check(name, "eq:pH-inertial", m_bad)
    assert err > 1e3 * tol


def test_catalog_catches_a_wrong_restoring_sign() -> None:
    """A potential with the buoyancy sign flipped must fail Assumption 1."""
    from marine_ph.derivations.kinetics import potential

    m = model("rexrov")
    flipped = dataclasses.replace(m.vessel.restoring, B=-m.vessel.restoring.B)
    m_bad = dataclasses.replace(m, P=potential(flipped, m.kin.eta))
    err, tol = _check("rexrov", "assumptionDonaire", m_bad)
    assert err > 1e3 * tol


@pytest.mark.parametrize("name", VESSEL_NAMES)
def test_errata_printed_forms_fail(name: str) -> None:
    for r in run_errata(model(name), samples(name)):
        assert r.error > r.tolerance, f"{r.id}: the printed form unexpectedly holds (error {r.error:.3g})"
