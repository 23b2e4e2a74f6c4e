"""The simulation module: exact reference derivatives, and the two integrators agree."""

from __future__ import annotations

import numpy as np
import pytest
from marine_ph.derivations.simulation import ClosedLoop, circle, lemniscate, simulate, straight_line

from .conftest import model

TRAJECTORIES = [
    ("line", lambda n: straight_line(n, 0.5, 0.3, depth=4.0)),
    ("circle", lambda n: circle(n, 10.0, 60.0, depth=5.0, depth_amplitude=1.0)),
    ("lemniscate", lambda n: lemniscate(n, 20.0, 120.0, depth=3.0)),
]


@pytest.mark.parametrize("n", [3, 6])
@pytest.mark.parametrize(("kind", "build"), TRAJECTORIES, ids=[t[0] for t in TRAJECTORIES])
def test_reference_derivatives_are_exact(n: int, kind: str, build) -> None:  # noqa: ANN001
    traj = build(n).evaluator()
    t = np.linspace(1.0, 50.0, 40)
    h = 1e-5
    eta, d1, d2 = traj(t)
    ep, d1p, _ = traj(t + h)
    em, d1m, _ = traj(t - h)
    diff = ep - em
    angles = [2] if n == 3 else [3, 4, 5]
    diff[:, angles] = (diff[:, angles] + np.pi) % (2 * np.pi) - np.pi  # the lemniscate's heading is reported wrapped
    assert np.allclose(diff / (2 * h), d1, atol=1e-6)
    assert np.allclose((d1p - d1m) / (2 * h), d2, atol=1e-5)


def test_headings_follow_the_path_tangent() -> None:
    for traj in (circle(3, 10.0, 60.0), lemniscate(3, 20.0, 120.0)):
        eta, d1, _ = traj.evaluator()(np.linspace(0.5, 100.0, 50))
        course = np.arctan2(d1[:, 1], d1[:, 0])
        err = (eta[:, 2] - course + np.pi) % (2 * np.pi) - np.pi
        assert np.abs(err).max() < 1e-12
    eta, _, _ = straight_line(3, 0.5, 0.3).evaluator()(np.linspace(0, 100, 5))
    assert np.allclose(eta[:, 2], 0.3)


@pytest.mark.parametrize("frame", ["body", "inertial"])
def test_rk4_and_adaptive_integrator_agree(frame: str) -> None:
    m = model("rexrov")
    traj = circle(6, 10.0, 30.0, depth=5.0)
    loop = ClosedLoop(m, m.functions[f"tau_{frame}"], frame, m.vessel.gains)
    eta_d0, _, _ = traj.evaluator()(np.array([0.0]))
    eta0 = eta_d0 + np.array([[1.0, -1.0, 0.5, 0.1, -0.1, 0.8]])
    a = simulate(loop, traj, eta0, np.zeros_like(eta0), t_end=6.0, dt=0.01, method="rk4", every=50)
    b = simulate(loop, traj, eta0, np.zeros_like(eta0), t_end=6.0, dt=0.01, method="dop853", every=50)
    assert np.allclose(a.eta, b.eta, rtol=0, atol=1e-8)
    assert np.allclose(a.V, b.V, rtol=1e-6)
    assert np.abs(a.eta[0, -1] - a.eta[0, 0]).max() > 1.0  # it moved
