"""docs/errata.md E1: Proposition 2's printed S^H does not reproduce the dynamics; the derived one does."""

from __future__ import annotations

import numpy as np
import pytest

from .conftest import REQUIRED, model, samples


@pytest.mark.parametrize("name", REQUIRED)
def test_E1_printed_SH_fails_and_derived_SH_works(name: str) -> None:
    s = samples(name)
    reference = s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0]
    printed = s.eval("f_alternative_printed", s.eta, s.p, s.tau)[:, :, 0]
    derived = s.eval("f_alternative", s.eta, s.p, s.tau)[:, :, 0]
    scale = np.abs(reference).max()
    assert np.abs(derived - reference).max() < 1e-10 * scale
    assert np.abs(printed - reference).max() > 1e-2 * scale


@pytest.mark.parametrize("name", REQUIRED)
def test_E1_printed_SH_differs_from_the_skew_matrix_of_eq_SlLagrangian(name: str) -> None:
    s = samples(name)
    printed = s.eval("S_H_printed", s.eta, s.p)
    derived = s.eval("S_H", s.eta, s.p)
    alt = s.eval("S_L_alt", s.eta, s.eta_dot)
    assert np.abs(derived - alt).max() < 1e-10 * np.abs(alt).max()
    # the printed S^H is skew, so the defect is not a symmetric part: it is the wrong skew matrix
    assert np.abs(printed + np.transpose(printed, (0, 2, 1))).max() < 1e-10 * np.abs(printed).max()
    assert np.abs(printed - alt).max() > 1e-2 * np.abs(alt).max()


def test_E1_holds_at_zero_momentum_only() -> None:
    """At p = 0 both forms vanish: the printed form's error is proportional to the momentum."""
    m = model("open_frame_uuv")
    fn = m.functions["f_alternative_printed"].numeric()
    ref = m.functions["f_inertial"].numeric()
    eta = np.array([[1.0, 2.0, 0.7]])
    zero = np.zeros((1, 3))
    tau = np.array([[10.0, -5.0, 2.0]])
    assert np.allclose(fn(eta, zero, tau), ref(eta, zero, tau), rtol=0, atol=1e-12)


def _row(name: str, erratum: str):  # noqa: ANN202
    from marine_ph.derivations.identities import run_errata

    return next(r for r in run_errata(model(name), samples(name)) if r.id == erratum)


def _identity(name: str, ident: str):  # noqa: ANN202
    from marine_ph.derivations.identities import CATALOG

    entry = next(i for i in CATALOG if i.id == ident)
    err, _ = entry.check(model(name), samples(name))
    return err, entry.tolerance


@pytest.mark.parametrize("name", REQUIRED)
@pytest.mark.parametrize(
    ("erratum", "corrected"),
    [
        ("E2", "eq:control-tracking/body"),
        ("E3", "eq:control-tracking/inertial"),
        ("E4", "eq:feedbackinterconnectionsystemsvariational-flexible"),
        ("E5", "eq:virtualvariationalsystem-inertial"),
    ],
)
def test_printed_form_fails_and_corrected_form_holds(name: str, erratum: str, corrected: str) -> None:
    """E2-E5: the printed claim is off by more than 1e-2 (relative); the corrected identity holds to its tolerance."""
    row = _row(name, erratum)
    assert row.error > 1e-2, f"{erratum} printed form unexpectedly close: {row.error:.3g}"
    err, tol = _identity(name, corrected)
    assert err <= tol


def test_E5_metric_derivative_cancels_the_indefinite_term() -> None:
    """E5: Upsilon's momentum block has -M_eta_dot/2, yet Lemma 1's inequality holds (eq:dPBCinequality/inertial)."""
    from marine_ph.derivations.identity_rows_control import blocks as _blocks

    m, s = model("rexrov"), samples("rexrov")
    _, _, Ups, _ = _blocks(m, s, "inertial")
    n = m.dof
    par = s._control.params["inertial"]  # noqa: SLF001
    assert np.abs(par["M_eta_dot"]).max() > 1.0  # the term is really there at the samples
    k = m.vessel.gains.Kd
    D_H = par["D_eta"]
    expected = (D_H + np.swapaxes(D_H, 1, 2)) / 2 + k - par["M_eta_dot"] / 2
    assert np.allclose(Ups[:, n:, n:], expected)
    err, tol = _identity("rexrov", "eq:dPBCinequality/inertial")
    assert err <= tol


def test_E6_inertial_law_on_either_model_gives_the_same_motion() -> None:
    """E6: Corollary 2 cites eq. pH-body; the law closes the loop of eq. pH-inertial. Both give one motion."""
    m = model("rexrov")
    n = m.dof
    f_body = m.functions["f_body"].numeric()
    f_in = m.functions["f_inertial"].numeric()
    tau = m.functions["tau_inertial"].numeric()
    J_inv = m.functions["J_inv"].numeric()
    M = np.array(m.M.tolist(), dtype=float)
    g = m.vessel.gains
    gains = [getattr(g, k).reshape(1, -1) for k in ("Lambda", "Pi", "Kd")]
    ref = [np.array([[1.0, 2.0, 20.0, 0.0, 0.0, 0.5]]), np.full((1, n), 0.1), np.zeros((1, n))]
    eta0 = np.array([[2.0, 1.0, 19.0, 0.2, -0.1, 1.2]])
    M_inv = np.linalg.inv(M)

    def body(t: float, x: np.ndarray) -> np.ndarray:
        x = x.reshape(1, -1)
        nu = x[:, n:] @ M_inv.T
        return f_body(x[:, :n], x[:, n:], tau(x[:, :n], nu, *ref, *gains)[:, :, 0])[0, :, 0]

    def inertial(t: float, x: np.ndarray) -> np.ndarray:
        x = x.reshape(1, -1)
        p_b = np.einsum("nij,nj->ni", np.linalg.inv(np.swapaxes(J_inv(x[:, :n]), 1, 2)), x[:, n:])  # p_b = J^T p
        return f_in(x[:, :n], x[:, n:], tau(x[:, :n], p_b @ M_inv.T, *ref, *gains)[:, :, 0])[0, :, 0]

    from scipy.integrate import solve_ivp

    x0 = np.concatenate([eta0[0], np.zeros(n)])  # at rest: p_b = p = 0
    sb = solve_ivp(body, (0, 5), x0, method="DOP853", rtol=1e-11, atol=1e-11)
    sn = solve_ivp(inertial, (0, 5), x0, method="DOP853", rtol=1e-11, atol=1e-11)
    x_b, x_n = sb.y[:, -1][None], sn.y[:, -1][None]
    p_from_body = np.einsum("nji,nj->ni", J_inv(x_b[:, :n]), x_b[:, n:])
    assert np.abs(x_b[:, :n] - eta0).max() > 0.1  # the craft really moved
    assert np.allclose(x_b[:, :n], x_n[:, :n], rtol=0, atol=1e-7)
    assert np.allclose(p_from_body, x_n[:, n:], rtol=1e-7, atol=1e-6)
