"""The proofs behind the certified rates (derivations/bounds.py): enclosures that enclose, and proofs that fail when they should."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations import bounds, certificates
from marine_ph.derivations.kinematics import ANGLE_MASK

from .conftest import VESSEL_NAMES, model

x, y, z = sp.symbols("x y z", real=True)

EXPRESSIONS = [
    x * y - 3 * z**2 + sp.Rational(1, 3),
    sp.sin(x) * sp.cos(y) + sp.Abs(z) * x,
    sp.cos(x) ** 2 * sp.sin(y) ** 3 - sp.tan(z) / 7,
    (x - y) ** 4 * sp.cos(z) ** -1 + sp.Abs(x * y),
]


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=range(len(EXPRESSIONS)))
def test_interval_enclosure_contains_every_sampled_value(expr: sp.Expr) -> None:
    rng = np.random.default_rng(3)
    n = 400
    centers = rng.uniform(-3, 3, size=(n, 3))
    centers[:, 2] = rng.uniform(-1.2, 1.2, n)  # keep cos(z) away from 0 for the reciprocal
    widths = rng.uniform(0, 0.3, size=(n, 3))
    lo, hi = centers - widths, centers + widths
    box = {s: (lo[:, k], hi[:, k]) for k, s in enumerate((x, y, z))}
    e_lo, e_hi = bounds.interval_eval(expr, box, n)
    f = sp.lambdify((x, y, z), expr, "numpy")
    for t in np.linspace(0, 1, 7):
        for u in np.linspace(0, 1, 3):
            pts = lo + (hi - lo) * np.array([t, u, 1 - t])
            vals = f(pts[:, 0], pts[:, 1], pts[:, 2])
            assert np.all(vals >= e_lo) and np.all(vals <= e_hi)


def test_enclosures_from_the_memo_are_the_fresh_ones() -> None:
    # one memo over the entries of a matrix: each enclosure bit for bit what a fresh evaluation gives
    rng = np.random.default_rng(5)
    lo = rng.uniform(-2, 1, size=(50, 3))
    lo[:, 2] = rng.uniform(-1, 0.5, 50)  # cos(z) away from 0 for the reciprocal
    box = {s: (lo[:, k], lo[:, k] + 0.5) for k, s in enumerate((x, y, z))}
    memo: dict = {}
    for expr in EXPRESSIONS + [e * sp.sin(x) for e in EXPRESSIONS]:
        fresh = bounds.interval_eval(expr, box, 50)
        kept = bounds.interval_eval(expr, box, 50, memo)
        assert np.array_equal(fresh[0], kept[0]) and np.array_equal(fresh[1], kept[1])
    assert sp.sin(x) in memo and len(memo) > len(EXPRESSIONS)


def test_the_coupling_bound_is_enclosed_once_for_both_frames() -> None:
    from marine_ph.derivations import integral

    m = model("rexrov")
    variables, lower, upper, _ = integral._domain(m)
    F_b = m.C + (m.D - m.D.T) / 2 + integral.rotation_rate_matrix(m).T * m.M
    assert integral._coupling_bound(m) == integral._frobenius_upper(F_b, variables, lower, upper)
    assert integral.integral_rate(m, "body").cE == integral.integral_rate(m, "inertial").cE


def test_trig_enclosure_reaches_the_extrema_inside_the_box() -> None:
    lo, hi = bounds.interval_eval(sp.sin(x), {x: (np.array([1.0]), np.array([2.0]))}, 1)
    assert hi[0] == 1.0 and lo[0] <= np.sin(1.0)
    lo, hi = bounds.interval_eval(sp.cos(x), {x: (np.array([3.0]), np.array([3.5]))}, 1)
    assert lo[0] == -1.0


def test_psd_proof_and_its_failure_just_below_zero() -> None:
    """[[1 + x^2, x], [x, 1]] has lambda_min > 0 over |x| <= 1; subtracting more than its true minimum must fail."""
    A = sp.Matrix([[1 + x**2, x], [x, 1]])
    f = sp.lambdify(x, A)
    true_min = min(np.linalg.eigvalsh(np.array(f(t), dtype=float))[0] for t in np.linspace(-1, 1, 20001))
    ok = bounds.prove_psd(A - sp.Rational(true_min * 0.99) * sp.eye(2), [x], [-1.0], [1.0], "|x| <= 1")
    assert ok.proved and ok.method == "interval branch and bound"
    bad = bounds.prove_psd(A - sp.Rational(true_min * 1.001) * sp.eye(2), [x], [-1.0], [1.0], "|x| <= 1")
    assert not bad.proved and bad.counterexample is not None


def test_symbolic_damping_proof_needs_nonnegative_diagonal_terms() -> None:
    u, v, r = sp.symbols("u v r", real=True)
    D = sp.diag(2 + 3 * sp.Abs(u) + u**2, 1 + sp.Abs(v) ** 3, 1 + r**2)
    assert bounds.prove_damping_bound(D, [u, v, r], np.diag([2.0, 1.0, 1.0]), (1.0, 1.0)).method == "symbolic"
    assert not bounds.diagonal_nonnegative(sp.Matrix([[-sp.Abs(u), 0], [0, 0]]), [u, v])
    assert not bounds.diagonal_nonnegative(sp.Matrix([[u**3, 0], [0, 0]]), [u, v])
    assert not bounds.diagonal_nonnegative(sp.Matrix([[0, sp.Abs(u)], [sp.Abs(u), 0]]), [u, v])
    # coupled terms: the symbolic route is refused and the interval proof decides over the envelope
    # coupled: sym D(nu) - D(0) + c I = [[c + |u|, 0, 0], [0, c + |v|, |v|/4], [0, |v|/4, c + |r|]] is PSD over the unit
    # box for c = 0.2 (determinant of the lower block >= 1.2 * 0.2 - 1/16 > 0) and not for c = 0.05 (at |v| = 1, r = 0)
    coupled = sp.Matrix([[2 + sp.Abs(u), 0, 0], [0, 1 + sp.Abs(v), sp.Abs(v) / 4], [0, sp.Abs(v) / 4, 1 + sp.Abs(r)]])
    D0 = np.diag([2.0, 1.0, 1.0])
    p = bounds.prove_damping_bound(coupled, [u, v, r], D0 - 0.2 * np.eye(3), (1.0, 1.0))
    assert p.proved and p.method == "interval branch and bound"
    bad = bounds.prove_damping_bound(coupled, [u, v, r], D0 - 0.05 * np.eye(3), (1.0, 1.0))
    assert not bad.proved and bad.counterexample is not None and abs(abs(bad.counterexample[1]) - 1) < 0.1


@pytest.mark.parametrize("name", VESSEL_NAMES)
def test_every_certified_rate_of_a_shipped_craft_is_proved(name: str) -> None:
    m = model(name)
    r = certificates.rates(m)
    assert r.damping_proof.proved and r.inertial_proof.proved, r
    assert r.body > 0 and r.inertial > 0
    # the proved inertial rate lies below the sampled minimum (a sampled minimum overestimates)
    assert r.inertial <= r.sampled_inertial * (1 + 1e-12)


def test_damping_bound_just_above_the_true_deficit_fails() -> None:
    """CyberShip II: sym D(nu) >= sym D(0) - c I is proved for the certified c and fails below the true worst deficit."""
    m = model("cybership2")
    v = m.vessel
    r = certificates.rates(m)
    c = float(r.damping_bound.split(" - ")[1].split(" I")[0])
    D0 = np.array(v.D.xreplace({s: 0 for s in v.nu}).tolist(), dtype=float)
    D0 = (D0 + D0.T) / 2
    grid = np.stack(np.meshgrid(*[np.linspace(-e, e, 41) for e in (v.envelope[0], v.envelope[0], v.envelope[1])], indexing="ij"), -1).reshape(-1, 3)
    D = m.functions["damping"].numeric()(grid)
    worst = -float(np.min(np.linalg.eigvalsh((D + np.swapaxes(D, 1, 2)) / 2 - D0)[:, 0]))
    assert 0 < worst < c
    bad = bounds.prove_damping_bound(v.D, list(v.nu), D0 - 0.99 * worst * np.eye(3), v.envelope)
    assert not bad.proved


@pytest.mark.parametrize("name", ["open_frame_uuv", "supply", "rexrov"])
def test_inertial_rate_above_the_true_minimum_fails(name: str) -> None:
    """A claimed momentum rate above the attitude minimum (found by dense sampling) is not proved."""
    m = model(name)
    n = m.dof
    g = m.vessel.gains
    M = np.array(m.M.tolist(), dtype=float)
    D0 = np.array(m.vessel.D.xreplace({s: 0 for s in m.vessel.nu}).tolist(), dtype=float)
    D0 = (D0 + D0.T) / 2
    angles = [m.kin.eta[i] for i in range(n) if ANGLE_MASK[n][i]]
    rng = np.random.default_rng(5)
    eta = np.zeros((20000, n))
    eta[:, np.array(ANGLE_MASK[n])] = rng.uniform(-np.pi, np.pi, size=(20000, len(angles)))
    if n == 6:
        eta[:, 4] = rng.uniform(-certificates.RATE_THETA_MAX, certificates.RATE_THETA_MAX, 20000)
    J_inv = m.functions["J_inv"].numeric()(eta)
    M_eta = m.functions["M_eta"].numeric()(eta)
    A = np.swapaxes(J_inv, 1, 2) @ D0 @ J_inv + g.Kd
    L = np.linalg.cholesky(M_eta)
    Li = np.linalg.inv(L)
    true_min = float(np.min(np.linalg.eigvalsh(Li @ ((A + np.swapaxes(A, 1, 2)) / 2) @ np.swapaxes(Li, 1, 2))[:, 0]))
    claim = true_min * 1.001
    assert not bounds.prove_inertial_rate(m.kin.J, angles, M, D0, g.Kd, claim, certificates.RATE_THETA_MAX).proved
    if n == 3:
        assert bounds.prove_inertial_rate(m.kin.J, angles, M, D0, g.Kd, true_min * 0.99, certificates.RATE_THETA_MAX).proved


@pytest.mark.parametrize("row", ["eq:trackingrate", "eq:trackingrate-inertial"])
def test_rate_row_fails_when_a_proof_fails(row: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Planted defect: the catalog's rate rows pass only while the proofs behind them hold."""
    from dataclasses import replace

    from marine_ph.derivations import identities, identity_rows_control

    m = model("open_frame_uuv")
    check = next(i for i in identities.CATALOG if i.id == row).check
    assert check(m, None)[0] == 0.0
    good = certificates.rates(m)
    failed = bounds.Proof(False, "interval branch and bound", "planted")
    field = "damping_proof" if row == "eq:trackingrate" else "inertial_proof"
    monkeypatch.setattr(identity_rows_control, "rates", lambda _m: replace(good, **{field: failed}))
    assert check(m, None)[0] == float("inf")


def test_readme_rate_column_shows_the_proved_rates() -> None:
    from .conftest import ROOT

    text = (ROOT / "README.md").read_text()
    for name in VESSEL_NAMES:
        r = certificates.rates(model(name))
        row = next(line for line in text.splitlines() if f"(vessels/{name}.yaml)" in line)
        assert f"| {r.body:.2g} / {r.inertial:.2g} 1/s |" in row, (name, row, r.body, r.inertial)


def test_a_failure_says_whether_the_enclosure_or_a_centre_shows_it() -> None:
    """[[-1 - x^2]] fails over every sub-box (the enclosure shows it at once); [[x]] over [-1, 1] only at some points
    (its enclosures straddle 0, a centre shows it)."""
    whole = bounds.prove_psd(sp.Matrix([[-1 - x**2]]), [x], [-1.0], [1.0], "|x| <= 1")
    assert not whole.proved and whole.failure == "enclosure" and whole.counterexample == (0.0,)
    part = bounds.prove_psd(sp.Matrix([[x]]), [x], [-1.0], [1.0], "|x| <= 1")
    assert not part.proved and part.failure == "point" and part.counterexample[0] < 0 and not part.confirmed


def test_the_search_bounds_enclose_the_sampled_eigenvalues() -> None:
    """Gershgorin's bound from below, Weyl's from above: every member of a random interval matrix lies between them,
    scaled or not (the search's scaling S M S by a positive diagonal)."""
    rng = np.random.default_rng(9)
    n, count = 4, 300
    A = rng.normal(size=(count, n, n))
    A = A + np.swapaxes(A, 1, 2) + 3 * np.eye(n)
    R = np.abs(rng.normal(size=(count, n, n))) * 0.3
    R = R + np.swapaxes(R, 1, 2)
    lo, hi = A - R, A + R
    f = bounds._scaling(lo, hi)
    S_lo, S_hi = bounds._scaled(lo, hi, f)
    for a_lo, a_hi in ((lo, hi), (S_lo, S_hi)):
        below = np.maximum(bounds._gershgorin_lower(a_lo, a_hi), bounds._lambda_min_lower(a_lo, a_hi))
        above = bounds._lambda_min_upper(a_lo, a_hi)
        for t in rng.uniform(0, 1, size=(20, 1, n, n)):
            t = (t + np.swapaxes(t, -1, -2)) / 2
            lam = np.linalg.eigvalsh(a_lo + (a_hi - a_lo) * t)[:, 0]
            assert np.all(below <= lam) and np.all(lam <= above)
    # the planted defect: without the off-diagonal magnitudes, Gershgorin's "bound" is above some members
    wrong = np.diagonal(lo, axis1=1, axis2=2).min(axis=1)
    assert np.any(wrong > np.linalg.eigvalsh(A)[:, 0])


def test_a_search_counts_only_confirmed_points() -> None:
    """[[x, 1/2], [1/2, 1]] over [-1, 1] fails for x < 1/4: a confirm that rejects every point leaves no counterexample
    (the search ends undecided, not proved); one that accepts gives a confirmed counterexample where it fails."""
    A = sp.Matrix([[x, sp.Rational(1, 2)], [sp.Rational(1, 2), 1]])
    rejected = bounds.prove_psd(A, [x], [-1.0], [1.0], "|x| <= 1", 10_000, confirm=lambda p: False)
    assert not rejected.proved and rejected.counterexample is None
    exact = bounds.prove_psd(A, [x], [-1.0], [1.0], "|x| <= 1", 10_000, confirm=lambda p: bounds.negative_direction(bounds.exact_at(A, [x], p)) is not None)
    assert exact.confirmed and exact.counterexample[0] < 0.25
    ok = bounds.prove_psd(A + 2 * sp.eye(2), [x], [-1.0], [1.0], "|x| <= 1", 10_000, confirm=lambda p: True)
    assert ok.proved and ok.counterexample is None
