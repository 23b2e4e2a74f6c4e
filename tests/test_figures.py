"""The figures of `make simulate` (codegen/figures.py) read at every thruster count: every legend, title and note
inside the canvas, no scenario drawn twice.

The figure functions are called on synthetic runs (smooth curves of the right shapes, no simulation) of fixture craft
with 2 to 8 thrusters, 3 and 6 DOF, and titles as long as the shipped craft's; ``_png`` is replaced by a capture that
draws each figure and keeps it, so the checks read the extents of the drawn artists. Each check has a planted defect
it must report: the bottom legend of thrusters.png in the three columns it had before (cut at both edges for three
thrusters), a legend moved below the canvas, a title line wider than the canvas, and the saturating scenario drawn
again when it is the vessel scenario.
"""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from marine_ph.codegen import figures  # noqa: E402
from marine_ph.derivations import load_vessel  # noqa: E402
from marine_ph.derivations.actuation import Actuation, derive_actuation  # noqa: E402
from marine_ph.derivations.disturbance_sim import AntiWindupRun, DisturbanceRun  # noqa: E402
from marine_ph.derivations.simulation import Run  # noqa: E402
from marine_ph.derivations.thruster_sim import ThrusterRun  # noqa: E402
from matplotlib.legend import Legend  # noqa: E402

from .test_bad_vessels import GOOD, GOOD6  # noqa: E402

THRUSTER_COUNTS = range(2, 9)
#: Thruster names as long as the shipped craft's (the panel titles and axis labels carry them).
NAMES = ("stern_port", "stern_starboard", "bow_tunnel_1", "bow_tunnel_2", "stern_tunnel_3", "main_port", "main_starboard", "aft_azimuth")
SAMPLES = 241


def _actuators(dof: int, r: int) -> str:
    lines = ["actuators:"]
    for k in range(r):
        angle = 90.0 * (k % 2) + 15.0 * (k // 2)
        if dof == 3:
            pos, direction = f"[{0.8 - 0.3 * k:.2f}, {0.2 * (-1) ** k:.2f}]", f"angle_deg: {angle:g}"
        else:
            vertical = k % 3 == 2
            d = "[0, 0, 1]" if vertical else f"[{np.cos(np.radians(angle)):.17f}, {np.sin(np.radians(angle)):.17f}, 0]"
            pos, direction = f"[{0.3 - 0.1 * k:.2f}, {0.15 * (-1) ** k:.2f}, {0.05 * (k % 2):.2f}]", f"direction: {d}"
        lo, hi = (-40.0, 51.5) if k % 2 else (-30.0, 30.0)
        tc = f", time_constant: {0.1 + 0.05 * k:g}" if k % 3 else ""
        lines.append(f"  - {{name: {NAMES[k]}, position: {pos}, {direction}, thrust: {{min: {lo}, max: {hi}}}{tc}}}")
    return "\n".join(lines) + "\n"


@pytest.fixture(scope="module")
def craft(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[int, int], tuple[SimpleNamespace, Actuation]]:
    """(dof, r) -> a stand-in model (the figures read its vessel and dof) and the thrusters' Actuation."""
    root = tmp_path_factory.mktemp("figure_craft")
    out = {}
    for dof in (3, 6):
        for r in THRUSTER_COUNTS if dof == 3 else (THRUSTER_COUNTS[0], THRUSTER_COUNTS[-1]):
            path = root / f"craft{dof}_{r}.yaml"
            path.write_text((GOOD if dof == 3 else GOOD6) + _actuators(dof, r))
            vessel = load_vessel(path)
            act = derive_actuation(vessel)
            assert act is not None and act.r == r
            out[(dof, r)] = (SimpleNamespace(vessel=vessel, dof=dof), act)
    return out


def _curves(n: int, phase: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 60.0, SAMPLES)
    k = np.arange(1, n + 1)[None]
    return t, np.sin(0.1 * k * t[:, None] + phase) * np.exp(-0.05 * t[:, None])


def _run(n: int, phase: float = 0.0) -> Run:
    t, wave = _curves(n, phase)
    eta_d = np.cumsum(np.ones((SAMPLES, n)), axis=0) * 0.05
    eta = eta_d + wave
    V = np.exp(-0.3 * t) * (1.0 + 0.1 * np.sin(t + phase))
    return Run(t=t, eta=eta[None], nu=wave[None], tau=50.0 * wave[None], eta_d=eta_d[None], error=wave[None], V=V[None])


def _thruster_run(act: Actuation, phase: float = 0.0, saturated_until: float = 8.0) -> ThrusterRun:
    base = _run(act.dof, phase)
    t, wave = _curves(act.r, phase)
    mid = (np.array(act.u_max) + np.array(act.u_min)) / 2
    half = (np.array(act.u_max) - np.array(act.u_min)) / 2
    u = (mid + half * wave)[None]
    return ThrusterRun(
        **vars(base),
        tau_achieved=0.9 * base.tau,
        tau_applied=0.85 * base.tau,
        u_cmd=u,
        u=0.98 * u,
        saturated=(t < saturated_until)[None],
    )


def _disturbance_run(n: int, kind: str, frame: str) -> DisturbanceRun:
    t, wave = _curves(n, 0.3)
    norm = {"plain": 0.5 + np.abs(wave).sum(axis=1), "integral": np.abs(wave).sum(axis=1) + 1e-6}
    bound = 3.0 * np.exp(-0.2 * t) if kind == "force" else None
    return DisturbanceRun(
        kind=kind, frame=frame, t=t, error={k: wave for k in norm}, norm=norm, z={k: wave for k in norm}, nu={k: wave for k in norm},
        offset={"plain": 0.512, "integral": 1.2e-7}, final={"plain": 0.5, "integral": 1e-6}, window=60.0,
        disturbance=np.linspace(10.0, 20.0, n), bound=bound, V=None, beta_I=0.2, in_domain=True,
    )  # fmt: skip


def _anti_windup_run(n: int, fully_actuated: bool) -> AntiWindupRun:
    t, wave = _curves(n, 0.6)
    keys = ("free", "conditional")
    norm = {k: np.abs(wave).sum(axis=1) + 1e-4 for k in keys}
    return AntiWindupRun(
        frame="body", t=t, norm=norm, z_error={k: 10.0 * v for k, v in norm.items()}, saturated={k: t < 12.0 for k in keys},
        frozen={k: np.zeros((SAMPLES, n), dtype=bool) for k in keys}, peak_z_error={"free": 122.0, "conditional": 22.7},
        settling={"free": 176.0, "conditional": np.inf}, final={"free": 1e-4, "conditional": 2e-3},
        disturbance=np.linspace(10.0, 20.0, n), initial_error=np.linspace(1.0, 2.0, n), fully_actuated=fully_actuated,
    )  # fmt: skip


@pytest.fixture
def captured(monkeypatch: pytest.MonkeyPatch) -> list[plt.Figure]:
    """The figures the functions of codegen/figures.py make, drawn and kept instead of written as PNG."""
    kept: list[plt.Figure] = []

    def capture(fig: plt.Figure) -> bytes:
        fig.canvas.draw()
        kept.append(fig)
        return b""

    monkeypatch.setattr(figures, "_png", capture)
    yield kept
    for fig in kept:
        plt.close(fig)


def _legends(fig: plt.Figure) -> list[Legend]:
    return list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]


def legends_outside(fig: plt.Figure) -> list[str]:
    """Every legend of ``fig`` (of the figure and of its axes) whose drawn extent is not inside the canvas, described."""
    renderer = fig.canvas.get_renderer()
    canvas = fig.bbox
    out = []
    for legend in _legends(fig):
        box = legend.get_window_extent(renderer)
        if box.x0 < canvas.x0 - 0.5 or box.y0 < canvas.y0 - 0.5 or box.x1 > canvas.x1 + 0.5 or box.y1 > canvas.y1 + 0.5:
            first = legend.get_texts()[0].get_text() if legend.get_texts() else ""
            out.append(
                f"legend ({first[:40]!r}, ...) spans x {box.x0:.0f}..{box.x1:.0f}, y {box.y0:.0f}..{box.y1:.0f} px; "
                f"canvas {canvas.width:.0f} x {canvas.height:.0f} px"
            )
    return out


def texts_outside(fig: plt.Figure) -> list[str]:
    """The title of ``fig`` and the notes in its panels whose drawn extent is not inside the canvas, described."""
    renderer = fig.canvas.get_renderer()
    canvas = fig.bbox
    texts = ([fig._suptitle] if fig._suptitle is not None else []) + [text for ax in fig.axes for text in ax.texts]
    out = []
    for text in texts:
        box = text.get_window_extent(renderer)
        if box.x0 < canvas.x0 - 0.5 or box.y0 < canvas.y0 - 0.5 or box.x1 > canvas.x1 + 0.5 or box.y1 > canvas.y1 + 0.5:
            out.append(f"text {text.get_text()[:40]!r}... spans x {box.x0:.0f}..{box.x1:.0f} px; canvas {canvas.width:.0f} px wide")
    return out


def lines_drawn_twice(fig: plt.Figure) -> list[str]:
    """Curves drawn twice in one panel: two lines of the same axes with the same data (more than two points)."""
    out = []
    for k, ax in enumerate(fig.axes):
        seen: dict[bytes, str] = {}
        for line in ax.get_lines():
            x, y = np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)
            if x.size <= 2:
                continue  # limits and legend handles
            key = x.tobytes() + y.tobytes()
            if key in seen:
                out.append(f"axes {k}: {line.get_label()!r} repeats {seen[key]!r}")
            seen.setdefault(key, line.get_label())
    return out


def _title(fig: plt.Figure) -> str:
    return (fig._suptitle.get_text() if fig._suptitle is not None else fig.axes[0].get_title()).split("\n")[0]


def _scenarios(act: Actuation) -> tuple[dict[str, ThrusterRun], dict[str, ThrusterRun]]:
    nominal = {"body": _thruster_run(act, 0.0, 3.0), "inertial": _thruster_run(act, 0.4, 2.0)}
    saturating = {"allocator": _thruster_run(act, 0.8, 12.0), "clipped": _thruster_run(act, 1.2, 30.0)}
    return nominal, saturating


#: The longest trajectory title of the shipped craft, and initial errors as long as theirs.
TRAJECTORY = "circle, R = 40 m, period 168 s"
ERRORS = {3: [5.0, -5.0, 0.1], 6: [2.0, -2.0, 1.0, 0.1, 0.1, 0.3]}


def _subtitle(n: int) -> str:
    return f"{TRAJECTORY}; initial error {ERRORS[n]} (m, rad), starting at rest"


def _saturating_subtitles(n: int) -> list[str]:
    """The subtitles of the saturating scenario: of its own (scale 16), and the vessel scenario itself (scale 1)."""
    error = np.array(ERRORS[n])
    scaled = np.where(np.arange(n) < 2, 16.0, 1.0) * error
    return [figures.saturating_subtitle(TRAJECTORY, scaled, 16.0, False), figures.saturating_subtitle(TRAJECTORY, error, 1.0, True)]


def _below_the_panels(m: SimpleNamespace, act: Actuation) -> None:
    """The two figures whose legends lie below their panels (thrusters.png, error_norm_thrusters.png), whose layout
    depends on the number of thrusters."""
    nominal, saturating = _scenarios(act)
    figures.thrust_figure(m, act, nominal, saturating["allocator"], _subtitle(m.dof), "horizontal position error x16")
    label = "horizontal position error x16, saturated 20 % of the time"
    figures.thruster_error_figure(m, nominal, saturating["allocator"], {"body": 0.5, "inertial": 0.45}, label)


def _in_the_panels(m: SimpleNamespace, act: Actuation) -> None:
    """The other figures of a craft with thrusters: their legends lie inside a panel; the rank of B enters their notes."""
    _, saturating = _scenarios(act)
    for subtitle in _saturating_subtitles(m.dof):
        figures.allocated_tau_figure(m, saturating["allocator"], subtitle)
        figures.saturation_figure(m, act, saturating, 0.5, subtitle)
    figures.anti_windup_figure(m, _anti_windup_run(m.dof, act.fully_actuated), "circle; constant force w = [10, 20, 5] in {n} (N, N m)\nx1.5")


def _plain_figures(m: SimpleNamespace) -> None:
    """The figures of every craft (with thrusters or not)."""
    runs = {"body": _run(m.dof, 0.0), "inertial": _run(m.dof, 0.5)}
    for frame in runs:
        figures.tracking_figure(m, runs[frame], frame, _subtitle(m.dof))
        figures.tau_figure(m, runs[frame], frame)
    figures.path_figure(m, runs, _subtitle(m.dof))
    figures.error_figure(m, runs, {"body": 0.5, "inertial": 0.45})
    disturbance = {(kind, frame): _disturbance_run(m.dof, kind, frame) for kind in ("force", "current") for frame in ("body", "inertial")}
    figures.integral_disturbance_figure(m, disturbance, _subtitle(m.dof))


def _problems(captured: list[plt.Figure], what: str) -> list[str]:
    return [f"{what}, {_title(fig)}: {p}" for fig in captured for p in legends_outside(fig) + texts_outside(fig)]


# --- every legend inside the canvas -------------------------------------------------------------------------------------


def test_every_legend_is_inside_the_canvas_for_2_to_8_thrusters(craft, captured) -> None:  # noqa: ANN001
    """thrusters.png and error_norm_thrusters.png (legends below the panels, one panel per thruster) for 2 to 8
    thrusters; the figures with legends inside a panel for 3 and 6 DOF, under- (2 thrusters) and fully actuated (8)."""
    problems = []
    for dof in (3, 6):
        for r in THRUSTER_COUNTS:
            if dof == 6 and r not in (THRUSTER_COUNTS[0], THRUSTER_COUNTS[-1]):
                continue  # thrusters.png does not depend on the DOF: the 3-DOF craft cover every count
            m, act = craft[(dof, r)]
            captured.clear()
            _below_the_panels(m, act)
            if r in (THRUSTER_COUNTS[0], THRUSTER_COUNTS[-1]):
                _in_the_panels(m, act)
            if r == THRUSTER_COUNTS[0]:
                _plain_figures(m)
            # every figure has a legend but the two of the forces and moments
            assert [_title(fig) for fig in captured if not _legends(fig)] == [f"{m.vessel.name}: control forces and moments in {{b}}, {figures.FRAME_TITLE[f]}" for f in ("body", "inertial")] * (r == THRUSTER_COUNTS[0])
            problems += _problems(captured, f"{dof} DOF, {r} thrusters")
            for fig in captured:
                plt.close(fig)
    assert not problems, "\n".join(problems)


def test_the_canvas_check_sees_the_bottom_legend_of_before_a_legend_off_the_canvas_and_a_long_title(craft, captured, monkeypatch) -> None:  # noqa: ANN001
    """Planted defects: thrusters.png with its legend in the three columns it had before (cut at both edges for three
    thrusters), the legend of error_norm.png anchored below the canvas, and a title line wider than the canvas."""

    def three_columns(fig: plt.Figure, handles: list, labels: list[str], top: float = 1.0, **_: object) -> Legend:
        legend = fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
        fig.tight_layout(rect=(0, 0.06, 1, top))
        return legend

    m, act = craft[(3, 3)]
    with monkeypatch.context() as patch:
        patch.setattr(figures, "_legend_below", three_columns)
        _below_the_panels(m, act)
    thrusters = captured[0]
    assert _title(thrusters).endswith("thrust per thruster against its limits (dashed)")
    assert len(legends_outside(thrusters)) == 1, "the check must see the legend cut at both edges"
    assert all(not legends_outside(fig) for fig in captured[1:])

    captured.clear()
    _plain_figures(m)
    (error,) = [fig for fig in captured if "certified metric" in _title(fig)]
    assert not legends_outside(error)
    error.axes[0].get_legend().set_bbox_to_anchor((0.5, -0.4), transform=error.axes[0].transAxes)
    error.canvas.draw()
    assert len(legends_outside(error)) == 1, "the check must see a legend below the canvas"

    # and a title line wider than the canvas: the saturating scenario's subtitle on one line
    captured.clear()
    m6, act6 = craft[(6, 8)]
    one_line = _saturating_subtitles(6)[1].replace("\n", "; ")
    figures.saturation_figure(m6, act6, _scenarios(act6)[1], 0.5, one_line)
    assert len(texts_outside(captured[0])) == 1, "the check must see a title cut at the edges"


# --- no scenario drawn twice ---------------------------------------------------------------------------------------------


def test_a_saturating_scenario_that_is_the_vessel_scenario_is_drawn_once(craft, captured) -> None:  # noqa: ANN001
    m, act = craft[(6, 2)]  # the narrow layout (up to four thrusters) with the long 6-DOF title
    nominal, saturating = _scenarios(act)
    why = figures._same_scenario(1.0)
    figures.thrust_figure(m, act, nominal, None, _subtitle(6), why)
    figures.thruster_error_figure(m, nominal, None, {"body": 0.5, "inertial": 0.45}, why)
    for fig in captured:
        assert not lines_drawn_twice(fig), _title(fig)
        assert not legends_outside(fig) and not texts_outside(fig), _title(fig)
        labels = [t.get_text() for legend in _legends(fig) for t in legend.get_texts()]
        assert not any(label.startswith("saturating scenario") for label in labels), labels
        assert any("also the saturating scenario" in label for label in labels), labels
    assert why in captured[0]._suptitle.get_text()
    assert any(why in label for legend in _legends(captured[1]) for label in (t.get_text() for t in legend.get_texts()))

    # planted defect: the vessel scenario's run passed again as the saturating one (the figures of before at scale 1)
    captured.clear()
    figures.thrust_figure(m, act, nominal, nominal["body"], _subtitle(6), "horizontal position error x1")
    figures.thruster_error_figure(m, nominal, nominal["body"], {"body": 0.5, "inertial": 0.45}, "horizontal position error x1")
    assert [len(lines_drawn_twice(fig)) for fig in captured] == [act.r, 1]
    # and a saturating scenario of its own is drawn beside the vessel scenario
    captured.clear()
    figures.thrust_figure(m, act, nominal, saturating["allocator"], _subtitle(6), "horizontal position error x4")
    assert not lines_drawn_twice(captured[0])
    assert sum(line.get_label().startswith("saturating scenario") for line in captured[0].axes[0].get_lines()) == 1


@pytest.mark.parametrize("scale", (1.0, 2.0))
def test_the_saturating_scenario_of_scale_1_reuses_the_vessel_scenario_run(scale: float, craft, monkeypatch) -> None:  # noqa: ANN001
    """At scale 1 the saturating scenario starts where the vessel scenario does: its allocator run is the vessel
    scenario's body-frame run (not simulated again); at any other scale it is a run of its own."""
    vessel_model, act = craft[(3, 3)]
    m = SimpleNamespace(vessel=vessel_model.vessel, dof=3, functions={"tau_body": None, "tau_inertial": None})
    starts: list[np.ndarray] = []

    def simulate(tloop: object, traj: object, eta0: np.ndarray, nu0: np.ndarray, **_: object) -> ThrusterRun:
        starts.append(eta0.copy())
        return _thruster_run(act, 0.1 * len(starts))

    initial = np.array(m.vessel.simulation.initial_error, dtype=float)
    monkeypatch.setattr(figures, "simulate_thrusters", simulate)
    monkeypatch.setattr(figures, "ClosedLoop", lambda *a, **k: None)
    monkeypatch.setattr(figures, "ThrusterLoop", lambda *a, **k: None)
    monkeypatch.setattr(figures, "rates", lambda m: SimpleNamespace(body=0.5))
    monkeypatch.setattr(figures, "saturating_initial_error", lambda *a, **k: (np.where(np.arange(3) < 2, scale, 1.0) * initial, scale))
    eta_d0 = np.array([[1.0, 2.0, 0.3]])
    traj = SimpleNamespace(evaluator=lambda: (lambda t: (eta_d0, np.zeros((1, 3)), np.zeros((1, 3)))))
    nominal, saturating, _, got = figures._thruster_runs(m, act, None, traj, eta_d0 + initial[None], 60.0, 0.01, 10, lambda msg: None)
    assert got == scale
    if scale == 1.0:
        assert saturating["allocator"] is nominal["body"] and len(starts) == 3
    else:
        assert saturating["allocator"] is not nominal["body"] and len(starts) == 4
        assert not np.array_equal(starts[2], starts[0])
