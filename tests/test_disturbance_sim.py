"""The disturbance runs of make simulate (derivations.disturbance_sim): offsets, certified bound, conditional integration.

- The law is called by input name: the same numbers for any order of the Function's inputs.
- Constant force in {n}: the plain law keeps an offset (> 1e-3), the integral law removes it (< 1e-6 at the end),
  and its error stays under the certified bound V(0) exp(-beta_I t) / sqrt(lambda_min(Pi)).
- Current: on the supply vessel's straight line at constant heading the current is a constant force at the steady
  state, so the integral law removes it too; on the open-frame UUV's circle it turns in {b}, and the integral law
  only lowers the error.
- Conditional integration: the freeze follows J (a saturated surge freezes north at heading 0, east at heading pi/2,
  both in between), and through the allocator, in a scenario that saturates, the free integrator winds up: its force
  error |Ki z - w| peaks at several times the frozen one's (for BlueROV2 Heavy the frozen one never exceeds |w|).
"""

from __future__ import annotations

import dataclasses
from functools import cache

import numpy as np
import pytest
from marine_ph.derivations.actuation import derive_actuation
from marine_ph.derivations.disturbance_sim import (
    Law,
    frozen_components,
    run_anti_windup,
    run_disturbance,
    saturated_components,
    windup_initial_error,
)
from marine_ph.derivations.integral import integral_controllers

from .conftest import VESSEL_NAMES, model

RNG = np.random.default_rng(11)
FAST = ("open_frame_uuv",)
THRUSTER_CRAFT = ("bluerov2_heavy", "rexrov", "supply", "remus100")


def test_the_law_is_called_by_input_name() -> None:
    m = model("open_frame_uuv")
    fn = integral_controllers(m)["body"]
    n = m.dof
    values = {name: RNG.uniform(-1, 1, (4, len(syms))) for name, syms in fn.inputs}
    for k in ("Pi", "Kd", "Ki"):
        values[k] = np.broadcast_to(np.eye(n).ravel() * (1 + RNG.uniform(0, 1)), (4, n * n))
    direct = fn.numeric("numpy")(*(values[name] for name, _ in fn.inputs))[:, :, 0]
    np.testing.assert_array_equal(Law(fn)(**values), direct)
    # the inputs in another order (z after the reference, say): the adapter gives the same numbers
    inputs = list(fn.inputs)
    moved = dataclasses.replace(fn, inputs=tuple([inputs[0], inputs[1], *inputs[3:6], inputs[2], *inputs[6:]]))
    np.testing.assert_allclose(Law(moved)(**values), direct, rtol=1e-13, atol=1e-12)
    # called positionally in the old order, the reordered function gives other numbers (what the adapter avoids)
    assert np.abs(moved.numeric()(*(values[name] for name, _ in fn.inputs))[:, :, 0] - direct).max() > 1e-3
    with pytest.raises(TypeError, match="missing inputs \\['Ki'\\]"):
        Law(fn)(**{k: v for k, v in values.items() if k != "Ki"})


@pytest.mark.parametrize("frame", ["body", "inertial"])
@pytest.mark.parametrize("name", [n if n in FAST else pytest.param(n, marks=pytest.mark.deep) for n in VESSEL_NAMES])
def test_the_plain_law_keeps_an_offset_that_the_integral_law_removes(name: str, frame: str) -> None:
    m = model(name)
    run = run_disturbance(m, frame, "force")
    assert run.offset["plain"] > 1e-3, f"plain law: offset {run.offset['plain']:.3g}"
    assert run.final["integral"] < 1e-6, f"integral law: final |eta~| = {run.final['integral']:.3g}"
    assert run.offset["plain"] > 1e3 * run.offset["integral"]
    # the certified bound holds at every output time (and is not vacuous at the start: V(0) includes z~(0) = -Ki^-1 w)
    assert run.bound is not None and run.V is not None and run.in_domain
    assert np.all(run.V <= run.V[0] * np.exp(-run.beta_I * run.t) * (1 + 1e-12) + 1e-12)
    assert np.all(run.norm["integral"] <= run.bound)
    assert run.norm["integral"][0] <= run.bound[0] < 1e3 * run.norm["integral"][0] + 1e3 * np.linalg.norm(run.disturbance)


def test_the_integral_law_removes_a_current_at_constant_heading() -> None:
    """supply: straight line, constant heading, so nu_c is constant in {b} and the current's force is constant."""
    run = run_disturbance(model("supply"), "body", "current")
    assert run.bound is None  # Lemma 2 does not cover the current
    assert run.offset["plain"] > 1e-2
    assert run.offset["integral"] < 1e-6


def test_the_integral_law_lowers_the_error_in_a_current_on_a_turning_circle() -> None:
    run = run_disturbance(model("open_frame_uuv"), "body", "current")
    assert run.bound is None
    assert run.offset["plain"] > 0.1
    # measured: 0.92 against 1.12 (max of |eta~|_2 over the last period); a periodic force is not removed
    assert run.offset["integral"] < 0.9 * run.offset["plain"]
    assert run.offset["integral"] > 1e-2


def test_the_freeze_follows_J() -> None:
    m = model("open_frame_uuv")
    eta = np.zeros((3, 3))
    eta[:, 2] = (0.0, np.pi / 2, np.pi / 4)
    J = m.functions["J"].numeric()(eta)
    surge = np.array([[True, False, False]] * 3)
    frozen = frozen_components(J, surge)
    assert frozen.tolist() == [[True, False, False], [False, True, False], [True, True, False]]
    yaw = np.array([[False, False, True]] * 3)
    assert frozen_components(J, yaw).tolist() == [[False, False, True]] * 3
    assert not frozen_components(J, np.zeros((3, 3), dtype=bool)).any()


def test_a_component_counts_as_saturated_only_when_the_allocator_says_so_and_it_differs() -> None:
    m = model("bluerov2_heavy")
    act = derive_actuation(m.vessel)
    n = m.dof
    tau = np.zeros((3, n))
    achieved = tau.copy()
    achieved[:, 0] = (1.0, 1.0, 1e-12)
    flags = saturated_components(act, tau, achieved, np.array([True, False, True]))
    assert flags[:, 0].tolist() == [True, False, False]
    assert not flags[:, 1:].any()


@cache
def _allocator(name: str):  # noqa: ANN202
    from marine_ph.codegen.figures import generated_allocator

    return generated_allocator(model(name))


@pytest.mark.parametrize(
    "name, t_end", [("bluerov2_heavy", 30.0)] + [pytest.param(n, None, marks=pytest.mark.deep) for n in THRUSTER_CRAFT if n != "bluerov2_heavy"]
)
def test_conditional_integration_keeps_the_integrator_from_winding_up(name: str, t_end: float | None) -> None:
    m = model(name)
    act = derive_actuation(m.vessel)
    error, _ = windup_initial_error(m, act)
    run = run_anti_windup(m, act, _allocator(name), error, t_end=t_end)
    w = np.linalg.norm(run.disturbance)
    assert run.saturated["conditional"].any() and run.frozen["conditional"].any()
    assert not run.frozen["free"].any()
    # z(0) = 0: |Ki z - w| starts at |w|; free, the integrator winds up to several times the frozen one's peak
    np.testing.assert_allclose(run.z_error["conditional"][0], w, rtol=1e-12)
    ratio = run.peak_z_error["free"] / run.peak_z_error["conditional"]
    assert ratio > 3, f"peak |Ki z - w|: free {run.peak_z_error['free']:.3g}, conditional {run.peak_z_error['conditional']:.3g}"
    if name == "bluerov2_heavy":
        # saturated only at the start, while the error is largest: frozen there, the force error never exceeds |w|
        # (measured: 1.82 = |w| against 49.2 free over the whole run)
        assert run.peak_z_error["conditional"] <= 1.05 * w, f"conditional: {run.peak_z_error['conditional']:.3g} against |w| = {w:.3g}"
        assert run.norm["conditional"][-1] < run.norm["free"][-1]
