"""A craft whose published damping is not dissipative (CyberShip II): the certificates rest on Kd, and on a sound bound."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from marine_ph.derivations import bounds, certificates, derive, load_vessel
from marine_ph.derivations.identities import CATALOG, Samples

from .conftest import ROOT

DPBC = ["eq:dPBCinequality/body"]


def _fast_metric_cybership2(tmp_path: Path) -> Path:
    """CyberShip II with Lambda = Pi = 5 I: beta_eta = 5 1/s, so the momentum part (sym D + Kd vs M) sets the rate."""
    text = (ROOT / "vessels" / "cybership2.yaml").read_text()
    text = text.replace("Lambda: [0.5, 0.5, 0.5]", "Lambda: [5, 5, 5]").replace("Pi: [0.5, 0.5, 0.5]", "Pi: [5, 5, 5]")
    f = tmp_path / "cybership2.yaml"
    f.write_text(text)
    return f


def _run(path: Path, ids: list[str]) -> dict[str, float]:
    m = derive(load_vessel(path))
    s = Samples(m)
    out = {}
    for ident in CATALOG:
        if ident.id in ids:
            out[ident.id] = ident.check(m, s)[0]
    return out


def test_the_published_model_is_not_dissipative_and_kd_outweighs_it() -> None:
    m = derive(load_vessel(ROOT / "vessels" / "cybership2.yaml"))
    assert not m.vessel.dissipative
    D0 = np.array(m.D.subs({x: 0 for x in m.kin.nu}).tolist(), dtype=float)
    assert np.linalg.eigvalsh((D0 + D0.T) / 2)[0] == pytest.approx(-2.2497, abs=1e-3)
    r = certificates.rates(m)
    assert "not dissipative" in r.damping_bound
    assert r.body == pytest.approx(0.5) and r.inertial == pytest.approx(0.5)


def test_momentum_limited_rate_holds_with_the_sampled_bound(tmp_path: Path) -> None:
    f = _fast_metric_cybership2(tmp_path)
    m = derive(load_vessel(f))
    r = certificates.rates(m)
    assert r.beta_eta == pytest.approx(5.0)
    assert 0.3 < r.body < 1.0, r  # the momentum part sets it
    errors = _run(f, DPBC)
    assert all(e <= 1e-9 for e in errors.values()), errors


def test_without_the_deficit_the_bound_is_not_sound_the_proof_refuses_it_and_lemma_1_fails(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Taking sym D(0) itself as the lower bound (no deficit c): the interval proof finds a counterexample, and a rate
    that trusted it anyway is refuted by the sampled Lemma 1 inequality."""
    m = derive(load_vessel(ROOT / "vessels" / "cybership2.yaml"))
    D0 = np.array(m.D.subs({x: 0 for x in m.kin.nu}).tolist(), dtype=float)
    refused = bounds.prove_damping_bound(m.vessel.D, list(m.vessel.nu), (D0 + D0.T) / 2, m.vessel.envelope)
    assert not refused.proved and refused.counterexample is not None
    monkeypatch.setattr(certificates, "DAMPING_MARGIN", 0.0)
    monkeypatch.setattr(certificates, "prove_damping_bound", lambda *a: bounds.Proof(True, "trusted", "planted"))
    f = _fast_metric_cybership2(tmp_path)
    errors = _run(f, ["eq:dPBCinequality/body"])
    assert errors["eq:dPBCinequality/body"] > 1e-6, errors


def test_the_lower_bound_holds_over_the_envelope_not_only_at_the_samples() -> None:
    """sym D(nu) >= D_lb at 20000 fresh points of the envelope. The worst deficit of CyberShip II sits at v = 0 with
    |r| at its limit, which 200 random samples miss (they gave c = 0.73 < 0.88); the envelope grid contains it."""
    m = derive(load_vessel(ROOT / "vessels" / "cybership2.yaml"))
    r = certificates.rates(m)
    c = float(r.damping_bound.split(" - ")[1].split(" I")[0])
    speed, rate = m.vessel.envelope
    rng = np.random.default_rng(7)
    nus = rng.uniform(-1.0, 1.0, size=(20000, 3)) * np.array([speed, speed, rate])
    nus[:200, 1] = 0.0  # on the face v = 0, where the deficit is worst
    D = m.functions["damping"].numeric()(nus)
    D0 = np.array(m.D.subs({x: 0 for x in m.kin.nu}).tolist(), dtype=float)
    deficit = -np.linalg.eigvalsh(certificates.sym(D) - (D0 + D0.T) / 2)[:, 0].min()
    assert 0.8 < deficit <= c / certificates.DAMPING_MARGIN * (1 + 1e-9), (deficit, c)
    assert r.damping_proof.proved and r.damping_proof.method == "interval branch and bound"
