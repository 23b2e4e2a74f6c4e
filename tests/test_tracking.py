"""Corollaries 1 and 2 in simulation: both controllers track a turning trajectory at the certified rate.

The plant is the body-frame model; the reference is a circle whose heading turns through more
than 2 pi; the initial errors include a heading error near pi. V is the norm of the differential
storage function (eq. design-dLCF-sigma), the error in the metric Pi_x = diag(Pi, M^-1) (body) or
diag(Pi, M_eta^-1) (inertial), for which the certificates give V(t) <= V(0) e^(-beta t) with beta
from :func:`rates` (equivalently V^2 <= V(0)^2 e^(-2 beta t)). The envelope is checked at beta itself.
"""

from __future__ import annotations

import numpy as np
import pytest
from marine_ph.derivations.certificates import rates
from marine_ph.derivations.simulation import ClosedLoop, circle, duration_for, simulate

from .conftest import REQUIRED, VESSEL_NAMES, model

#: Initial errors eta(0) - eta_d(0), the craft at rest: positions in m, angles in rad.
OFFSETS = {
    3: [(2.0, -2.0, 1.0), (-4.0, 3.0, 3.0), (0.5, 0.5, -3.1)],
    6: [(2.0, -2.0, 1.0, 0.2, -0.1, 1.0), (-4.0, 3.0, -1.5, -0.3, 0.2, 3.0), (0.5, 0.5, 0.5, 0.0, 0.0, -3.1)],
}
PERIOD = 30.0  # s, one turn of the heading
DT = 0.02
#: Short runs with the adaptive integrator: the horizon in units of 1/beta, and the number of output intervals.
SHORT_HORIZON = 1.0
SHORT_SAMPLES = 20
#: Relative slack on the envelope for the integration error (DOP853 runs at rtol 1e-10), not a factor on the rate.
INTEGRATION_SLACK = 1e-8


def _run(name: str, frame: str, controller: str | None = None, short: bool = False):  # noqa: ANN202
    m = model(name)
    n = m.dof
    beta = rates(m).body if frame == "body" else rates(m).inertial
    traj = circle(n, 10.0, PERIOD, depth=5.0 if n == 6 else 0.0)
    eta_d0, _, _ = traj.evaluator()(np.array([0.0]))
    eta0 = eta_d0 + np.array(OFFSETS[n])
    loop = ClosedLoop(m, m.functions[controller or f"tau_{frame}"], frame, m.vessel.gains)
    if short:
        t_end = SHORT_HORIZON / beta
        return simulate(loop, traj, eta0, np.zeros_like(eta0), t_end=t_end, dt=t_end / SHORT_SAMPLES, every=1, method="dop853"), beta
    t_end = max(duration_for(beta), 2.2 * PERIOD)
    return simulate(loop, traj, eta0, np.zeros_like(eta0), t_end=t_end, dt=DT, every=5), beta


def _above_envelope(run, beta: float, floor: float = 0.0) -> np.ndarray:  # noqa: ANN001
    """Where V/V0 exceeds e^(-beta t) (beyond the integration slack), over the samples with V/V0 above ``floor``.

    Non-finite V counts as above the envelope.
    """
    with np.errstate(invalid="ignore", over="ignore"):
        ratio = run.V / run.V[:, :1]
        envelope = np.exp(-beta * run.t)[None, :] * (1 + INTEGRATION_SLACK)
        return ~np.isfinite(ratio) | ((ratio > floor) & (ratio > envelope))


@pytest.mark.parametrize("frame", ["body", "inertial"])
@pytest.mark.parametrize("name", REQUIRED)
def test_tracking_at_the_certified_rate(name: str, frame: str) -> None:
    run, beta = _run(name, frame)
    psi = 2 if model(name).dof == 3 else 5
    assert np.ptp(run.eta_d[0, :, psi]) > 2 * np.pi, "the reference heading must turn through more than 2 pi"
    assert np.all(np.isfinite(run.V))
    ratio = run.V / run.V[:, :1]
    # over the transient (until the error is at the fixed-step integration floor) the decay is at least beta
    assert not np.any(_above_envelope(run, beta, floor=1e-7)), f"slower than beta = {beta:.6g}"
    assert np.all(ratio[:, -1] < 1e-6), f"final V/V0 = {ratio[:, -1]}"
    # and the pose error itself has gone: below 1e-6 of where it started
    e0 = np.abs(run.error[:, 0]).max(axis=1)
    assert np.all(np.abs(run.error[:, -1]).max(axis=1) < 1e-6 * e0)


@pytest.mark.parametrize("frame", ["body", "inertial"])
@pytest.mark.parametrize("name", VESSEL_NAMES)
def test_every_craft_decays_at_the_certified_rate(name: str, frame: str) -> None:
    """Every shipped craft, both controllers: V(t) <= V(0) e^(-beta t) at every sample of a 1/beta transient (DOP853)."""
    run, beta = _run(name, frame, short=True)
    assert np.all(np.isfinite(run.V)) and np.all(run.V[:, 0] > 0)
    above = _above_envelope(run, beta)
    worst = np.max(np.log(run.V / run.V[:, :1]) + beta * run.t)
    assert not np.any(above), f"slower than beta = {beta:.6g}: max log(V/V0) + beta t = {worst:.3g}"


def test_printed_body_law_does_not_track() -> None:
    """Errata E2: Proposition 3 as printed loses the turning trajectory (diverges or stalls)."""
    with np.errstate(all="ignore"):
        run, beta = _run("open_frame_uuv", "body", "tau_body_printed")
    final = run.V[:, -1] / run.V[:, 0]
    assert np.all(~np.isfinite(final) | (final > 1e-2))
    # and the envelope check of the certified-rate tests flags it
    assert np.any(_above_envelope(run, beta))


def test_printed_inertial_law_does_not_track_a_6dof_craft() -> None:
    """Errata E3: p_r = M (eta_d_dot - phi) with the body M does not give the certified decay."""
    with np.errstate(all="ignore"):
        run, beta = _run("rexrov", "inertial", "tau_inertial_printed")
    assert np.any(_above_envelope(run, beta)), "the printed law must break the certified envelope"


@pytest.mark.parametrize("frame", ["body", "inertial"])
@pytest.mark.parametrize("name", REQUIRED)
def test_a_heading_that_went_round_does_not_unwind(name: str, frame: str) -> None:
    m = model(name)
    n = m.dof
    rng = np.random.default_rng(3)
    eta = rng.uniform(-1, 1, size=(20, n))
    nu = rng.uniform(-1, 1, size=(20, n))
    ref = [rng.uniform(-1, 1, size=(20, n)) for _ in range(3)]
    g = m.vessel.gains
    gains = [np.broadcast_to(getattr(g, k).reshape(1, -1), (20, n * n)) for k in ("Lambda", "Pi", "Kd")]
    f = m.functions[f"tau_{frame}"].numeric()
    turned = eta.copy()
    turned[:, -1] += 2 * np.pi * 7  # seven turns later
    a = f(eta, nu, *ref, *gains)
    b = f(turned, nu, *ref, *gains)
    assert np.allclose(a, b, rtol=1e-9, atol=1e-9 * np.abs(a).max())
    # and a reference that went round the other way
    ref_turned = [ref[0].copy(), ref[1], ref[2]]
    ref_turned[0][:, -1] -= 2 * np.pi * 3
    assert np.allclose(a, f(eta, nu, *ref_turned, *gains), rtol=1e-9, atol=1e-9 * np.abs(a).max())
