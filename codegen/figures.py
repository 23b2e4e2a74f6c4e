"""`make simulate`: closed-loop runs of both controllers, written as PNG figures and CSV.

For vessel <name> it writes docs/figures/<name>/:
- tracking_body.png, tracking_inertial.png: eta against eta_d per component (for open_frame_uuv
  with the body-frame controller, the paper's Figure 1);
- path.png: the horizontal path, North up, East right, both controllers;
- error_norm.png: V(t)/V(0) on a log axis with the certified envelope e^(-beta t);
- tau_body.png, tau_inertial.png: the body-frame forces and moments;
- run_body.csv, run_inertial.csv: the runs sampled at 10 Hz (or every RK4 step when it is longer).

For a vessel with an ``actuators`` section, the same scenario is also flown through the generated thrust allocator
and first-order thrusters (derivations.thruster_sim), and a saturating scenario (the initial position error scaled up
until the request exceeds what the thrusters can give) with the allocator and with the naive clipped pseudo-inverse.
At scale 1 the saturating scenario is the vessel scenario itself: its body-frame run is not flown again, and the
figures that show both draw it once and say so. Legends below the panels take as many columns as fit the canvas.
- thrusters.png: thrust per thruster against its limits, both controllers;
- tau_allocated.png: requested, allocated and applied force per DOF in the saturating scenario;
- error_norm_thrusters.png: V(t)/V(0) with thrusters against the certified envelope, saturation shaded;
- saturation.png: allocator against clipped pseudo-inverse in the saturating scenario (force error, direction
  error, tracking error).

Integral action (derivations.disturbance_sim, docs/integral-action.md), for every vessel:
- integral_disturbance.png: |eta~|_2 of the plain and the integral law (both frames) on the scenario under a constant
  force in {n} (with the certified error bound of Lemma 2) and under a constant current; the plain law's offset in
  the legend.
For a vessel with an ``actuators`` section, also:
- anti_windup.png: the body-frame integral law through the allocator and the thrusters in a saturating scenario
  under the constant force, without and with conditional integration.
"""

from __future__ import annotations

import io
import sys
import time
import types
from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from marine_ph.derivations.actuation import Actuation, derive_actuation  # noqa: E402
from marine_ph.derivations.certificates import rates  # noqa: E402
from marine_ph.derivations.disturbance_sim import SETTLED, AntiWindupRun, DisturbanceRun, run_anti_windup, run_disturbance, windup_initial_error  # noqa: E402
from marine_ph.derivations.kinematics import ANGLE_MASK, ETA_NAMES, NU_NAMES  # noqa: E402
from marine_ph.derivations.model import Model  # noqa: E402
from marine_ph.derivations.simulation import ClosedLoop, Run, duration_for, scenario, simulate  # noqa: E402
from marine_ph.derivations.thruster_sim import (  # noqa: E402
    SATURATION_GAUGE,
    Allocator,
    ThrusterLoop,
    ThrusterRun,
    clipped_pseudo_inverse,
    direction_error,
    saturating_initial_error,
    simulate_thrusters,
)
from matplotlib.legend import Legend  # noqa: E402

from .output import replace_tree  # noqa: E402

LABELS = {
    "x": "x (North) [m]",
    "y": "y (East) [m]",
    "z": "z (Down) [m]",
    "phi": r"$\phi$ (roll) [deg]",
    "theta": r"$\theta$ (pitch) [deg]",
    "psi": r"$\psi$ (yaw) [deg]",
}
TAU_LABELS = {
    3: ["X (surge) [N]", "Y (sway) [N]", "N (yaw) [N m]"],
    6: ["X (surge) [N]", "Y (sway) [N]", "Z (heave) [N]", "K (roll) [N m]", "M (pitch) [N m]", "N (yaw) [N m]"],
}
FRAME_TITLE = {"body": "body-frame controller (Prop. 3, corrected)", "inertial": "inertial-frame controller (Prop. 4, corrected)"}
COLORS = {"body": "tab:blue", "inertial": "tab:orange"}
DT = 0.01


def _png(fig: plt.Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def _display(run: Run, n: int) -> tuple[np.ndarray, np.ndarray]:
    """eta and eta_d for plotting: angles unwrapped and in degrees."""
    eta, eta_d = run.eta[0].copy(), run.eta_d[0].copy()
    for i, is_angle in enumerate(ANGLE_MASK[n]):
        if is_angle:
            eta_d[:, i] = np.rad2deg(np.unwrap(eta_d[:, i]))
            # the craft's angle is shown on the branch nearest the reference
            eta[:, i] = eta_d[:, i] + np.rad2deg(run.error[0, :, i])
    return eta, eta_d


def _component_grid(n: int, height: float) -> tuple[plt.Figure, list[plt.Axes]]:
    """One panel per DOF, sharing the time axis: a column for 3 DOF, positions | angles for 6 DOF."""
    rows, cols = (n, 1) if n == 3 else (3, 2)
    fig, grid = plt.subplots(rows, cols, figsize=(8 if n == 3 else 11, height), sharex=True, squeeze=False)
    for c in range(cols):
        grid[-1, c].set_xlabel("time [s]")
    return fig, [grid[i % rows, i // rows] for i in range(n)]


def tracking_figure(m: Model, run: Run, frame: str, subtitle: str) -> bytes:
    n = m.dof
    eta, eta_d = _display(run, n)
    fig, axes = _component_grid(n, 7)
    for i, name in enumerate(ETA_NAMES[n]):
        ax = axes[i]
        ax.plot(run.t, eta_d[:, i], "k--", lw=1.2, label=r"$\eta_d$ (reference)")
        ax.plot(run.t, eta[:, i], color=COLORS[frame], lw=1.6, label=r"$\eta$ (craft)")
        ax.set_ylabel(LABELS[name])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=9)
    fig.suptitle(f"{m.vessel.name}: position and attitude, {FRAME_TITLE[frame]}\n{subtitle}", fontsize=11)
    fig.tight_layout()
    return _png(fig)


def path_figure(m: Model, runs: dict[str, Run], subtitle: str) -> bytes:
    fig, ax = plt.subplots(figsize=(6.5, 7))
    first = next(iter(runs.values()))
    ax.plot(first.eta_d[0, :, 1], first.eta_d[0, :, 0], "k--", lw=1.2, label="reference")
    for frame, run in runs.items():
        ax.plot(run.eta[0, :, 1], run.eta[0, :, 0], color=COLORS[frame], lw=1.4, label=FRAME_TITLE[frame])
        ax.plot(run.eta[0, 0, 1], run.eta[0, 0, 0], "o", color=COLORS[frame], ms=6)
    ax.plot([], [], "o", color="gray", label="start")
    ax.set_xlabel("y (East) [m]")
    ax.set_ylabel("x (North) [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), fontsize=8, ncol=2)
    ax.set_title(f"{m.vessel.name}: horizontal path (North up, East right)\n{subtitle.replace('; ', chr(10))}", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def error_figure(m: Model, runs: dict[str, Run], betas: dict[str, float]) -> bytes:
    fig, ax = plt.subplots(figsize=(8, 4.5))
    same = len({round(b, 12) for b in betas.values()}) == 1
    for frame, run in runs.items():
        ratio = run.V[0] / run.V[0, 0]
        ax.semilogy(run.t, ratio, color=COLORS[frame], lw=1.6, label=f"{FRAME_TITLE[frame]}")
        if same and frame != next(iter(runs)):
            continue
        who = "both controllers" if same else frame
        ax.semilogy(
            run.t,
            np.exp(-betas[frame] * run.t),
            color="k" if same else COLORS[frame],
            ls=":",
            lw=1.4,
            label=rf"certified envelope $e^{{-\beta t}}$ ({who}), $\beta$ = {betas[frame]:.3g} 1/s",
        )
    ax.set_xlabel("time [s]")
    ax.set_ylabel(r"$V(t)/V(0)$")
    ax.set_ylim(1e-10, 2)
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(
        f"{m.vessel.name}: tracking error in the certified metric\n"
        r"$V^2 = \tilde\eta^\top \Pi \tilde\eta + \sigma^\top \Pi_p \sigma$ (eq. design-dLCF-sigma)",
        fontsize=11,
    )
    fig.tight_layout()
    return _png(fig)


def tau_figure(m: Model, run: Run, frame: str) -> bytes:
    n = m.dof
    fig, axes = _component_grid(n, 6.5)
    for i in range(n):
        ax = axes[i]
        ax.plot(run.t, run.tau[0, :, i], color=COLORS[frame], lw=1.3)
        ax.set_ylabel(TAU_LABELS[n][i])
        ax.grid(alpha=0.3)
    fig.suptitle(f"{m.vessel.name}: control forces and moments in {{b}}, {FRAME_TITLE[frame]}", fontsize=11)
    fig.tight_layout()
    return _png(fig)


def run_csv(m: Model, run: Run) -> str:
    n = m.dof
    eta, nu = ETA_NAMES[n], NU_NAMES[n]
    head = ["t"] + list(eta) + [f"{e}_d" for e in eta] + list(nu) + [f"tau_{i + 1}" for i in range(n)] + ["V"]
    lines = [",".join(head)]
    for k, t in enumerate(run.t):
        row = [t, *run.eta[0, k], *run.eta_d[0, k], *run.nu[0, k], *run.tau[0, k], run.V[0, k]]
        lines.append(",".join(f"{x:.9g}" for x in row))
    return "\n".join(lines) + "\n"


def generated_allocator(m: Model) -> Allocator | None:
    """``allocate`` of the craft's generated NumPy module, rendered in memory (not written); None when it has none."""
    from .backends.python import render
    from .context import build_context

    name = m.vessel.name
    text = render.files(build_context(m, with_vectors=False))[f"python/{name}.py"]
    module = types.ModuleType(f"_marine_ph_generated_{name}")
    sys.modules[module.__name__] = module  # dataclasses and typing look the module up while it executes
    try:
        exec(compile(text, f"<generated python/{name}.py>", "exec"), module.__dict__)  # noqa: S102 - the generator's own output
    finally:
        sys.modules.pop(module.__name__, None)
    return getattr(module, "allocate", None)


#: Shading of the intervals where the allocator saturated.
SATURATION_ALPHA = 0.15
ALLOCATOR_COLORS = {"allocator": "tab:green", "clipped": "tab:red"}
SATURATING_COLOR = "tab:purple"


def _intervals(t: np.ndarray, flag: np.ndarray) -> list[tuple[float, float]]:
    """The time intervals where ``flag`` holds: each run of True samples, widened by half a sample each side."""
    out: list[tuple[float, float]] = []
    half = 0.5 * (t[1] - t[0]) if len(t) > 1 else 0.0
    start = None
    for k, f in enumerate(flag):
        if f and start is None:
            start = k
        if start is not None and (not f or k == len(flag) - 1):
            end = k if f else k - 1
            out.append((max(t[0], t[start] - half), min(t[-1], t[end] + half)))
            start = None
    return out


def _shade(ax: plt.Axes, run: ThrusterRun, color: str) -> None:
    for a, b in _intervals(run.t, run.saturated[0]):
        ax.axvspan(a, b, color=color, alpha=SATURATION_ALPHA, lw=0)


def _zoom(run: ThrusterRun) -> float:
    """The end of the time axis that shows the saturated stretch and the recovery: three times the last saturated
    time, at least 10 s, at most the whole run."""
    hit = np.flatnonzero(run.saturated[0])
    last = float(run.t[hit[-1]]) if hit.size else 0.0
    return float(min(run.t[-1], max(10.0, 3.0 * last)))


def _saturated_text(run: ThrusterRun) -> str:
    share = float(run.saturated[0].mean())
    return "never saturated" if share == 0 else f"saturated {100 * share:.0f} % of the time"


#: Least distance from a legend below the panels to the left and right edges of the canvas [px at the figure's dpi].
LEGEND_MARGIN = 6.0


def _legend_below(fig: plt.Figure, handles: list, labels: list[str], top: float = 1.0, max_columns: int = 3, fontsize: float = 8) -> Legend:
    """A legend centred at the bottom of the canvas in the most columns (at most ``max_columns``) whose width fits the
    canvas, and the panels laid out above it (tight_layout up to ``top``). A single column wider than the canvas widens
    the figure to it. The legend's extent is measured, so it fits whatever the number and length of the labels."""
    renderer = fig.canvas.get_renderer()
    room = fig.bbox.width - 2 * LEGEND_MARGIN
    legend = None
    for ncol in range(min(max_columns, len(labels)), 0, -1):
        if legend is not None:
            legend.remove()
        legend = fig.legend(handles, labels, loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=ncol, fontsize=fontsize, frameon=False)
        width = legend.get_window_extent(renderer).width
        if width <= room:
            break
    assert legend is not None
    if width > room:
        fig.set_figwidth((width + 2 * LEGEND_MARGIN) / fig.dpi)
    height = legend.get_window_extent(renderer).y1 / fig.bbox.height
    fig.tight_layout(rect=(0, min(0.5, height + 0.01), 1, top))
    return legend


def thrust_figure(
    m: Model, act: Actuation, runs: dict[str, ThrusterRun], saturating: ThrusterRun | None, subtitle: str, saturating_label: str
) -> bytes:
    """Thrust per thruster against its limits: the vessel scenario (both laws) and the saturating scenario (body frame,
    described by ``saturating_label``). ``saturating`` None: the saturating scenario is the vessel scenario itself (scale
    1), whose body-frame run is drawn once; the title says so, with ``saturating_label``."""
    r = act.r
    cols = 1 if r <= 4 else 2
    rows = -(-r // cols)
    shaded = saturating if saturating is not None else runs["body"]
    fig, grid = plt.subplots(rows, cols, figsize=(8 if cols == 1 else 11, 1.9 + 1.6 * rows), sharex=True, squeeze=False)
    for c in range(cols):
        grid[-1, c].set_xlabel("time [s]")
    for k in range(rows * cols):
        ax = grid[k % rows, k // rows]
        if k >= r:
            ax.set_visible(False)
            continue
        _shade(ax, shaded, SATURATING_COLOR)
        if saturating is not None:
            ax.plot(saturating.t, saturating.u[0, :, k], color=SATURATING_COLOR, lw=1.0, label=f"saturating scenario, body frame ({saturating_label})")
        for frame, run in runs.items():
            label = f"vessel scenario, {frame}-frame controller"
            if saturating is None and frame == "body":
                label += " (also the saturating scenario)"
            ax.plot(run.t, run.u[0, :, k], color=COLORS[frame], lw=2.4 if frame == "body" else 1.2, label=label)
        ax.axhline(act.u_min[k], color="k", ls="--", lw=1.0, label=r"limits $u_{min}$, $u_{max}$")
        ax.axhline(act.u_max[k], color="k", ls="--", lw=1.0)
        tc = act.time_constants[k]
        ax.set_ylabel(f"{act.names[k]} [N]")
        ax.set_title(f"{act.names[k]}: " + ("no lag" if tc is None else f"lag T = {tc:g} s"), fontsize=8, loc="left", pad=2)
        span = act.u_max[k] - act.u_min[k]
        ax.set_ylim(act.u_min[k] - 0.12 * span, act.u_max[k] + 0.12 * span)
        ax.grid(alpha=0.3)
    handles, labels = grid[0, 0].get_legend_handles_labels()
    handles.append(plt.Rectangle((0, 0), 1, 1, color=SATURATING_COLOR, alpha=0.4, lw=0))
    labels.append("saturating scenario: allocator saturated" if saturating is not None else "body frame: allocator saturated")
    parts = ", ".join(f"{frame}: {_saturated_text(run)}" for frame, run in runs.items())
    title = f"{m.vessel.name}: thrust per thruster against its limits (dashed)\nvessel scenario: {subtitle}\n({parts})"
    if saturating is None:
        title += f"\nsaturating scenario = vessel scenario ({saturating_label})"
    fig.suptitle(title, fontsize=10)
    _legend_below(fig, handles, labels)
    return _png(fig)


def allocated_tau_figure(m: Model, run: ThrusterRun, subtitle: str) -> bytes:
    n = m.dof
    fig, axes = _component_grid(n, 7)
    for i in range(n):
        ax = axes[i]
        _shade(ax, run, SATURATING_COLOR)
        ax.plot(run.t, run.tau[0, :, i], color="k", lw=1.0, ls="--", label="requested (law)")
        ax.plot(run.t, run.tau_achieved[0, :, i], color="tab:green", lw=1.5, label=r"allocated $B u_{cmd}$")
        ax.plot(run.t, run.tau_applied[0, :, i], color="tab:blue", lw=1.0, alpha=0.8, label=r"applied $B u$ (after the lag)")
        ax.set_ylabel(TAU_LABELS[n][i])
        ax.grid(alpha=0.3)
    axes[0].plot([], [], color=SATURATING_COLOR, alpha=0.4, lw=6, label="allocator saturated")
    axes[0].legend(loc="best", fontsize=8)
    axes[0].set_xlim(0, _zoom(run))
    fig.suptitle(f"{m.vessel.name}: requested and allocated forces, saturating scenario, {FRAME_TITLE['body']}\n{subtitle}", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def thruster_error_figure(
    m: Model, runs: dict[str, ThrusterRun], saturating: ThrusterRun | None, betas: dict[str, float], saturating_label: str
) -> bytes:
    """V(t)/V(0) with thrusters (both laws, and the saturating scenario described by ``saturating_label``) against the
    certified envelopes. ``saturating`` None: the saturating scenario is the vessel scenario itself, drawn once, its
    body-frame curve labelled so."""
    fig, ax = plt.subplots(figsize=(8, 6.5))
    for frame, run in runs.items():
        _shade(ax, run, COLORS[frame])
        label = f"{FRAME_TITLE[frame]}, with thrusters ({_saturated_text(run)})"
        if saturating is None and frame == "body":
            label += f"\nalso the saturating scenario ({saturating_label})"
        ax.semilogy(run.t, run.V[0] / run.V[0, 0], color=COLORS[frame], lw=2.6 if frame == "body" else 1.3, label=label)
        envelope = rf"certified envelope, {frame}, $\beta$ = {betas[frame]:.3g} 1/s"
        ax.semilogy(run.t, np.exp(-betas[frame] * run.t), color=COLORS[frame], ls=":", lw=1.4, label=envelope)
    if saturating is not None:
        _shade(ax, saturating, SATURATING_COLOR)
        label = f"saturating scenario, body frame ({saturating_label})"
        ax.semilogy(saturating.t, saturating.V[0] / saturating.V[0, 0], color=SATURATING_COLOR, lw=1.6, label=label)
    ax.plot([], [], color="0.5", alpha=0.4, lw=6, label="shaded: allocator saturated (colour of the run)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(r"$V(t)/V(0)$")
    peak = max(float(np.max(r.V[0] / r.V[0, 0])) for r in (*runs.values(), *([saturating] if saturating is not None else [])))
    ax.set_ylim(1e-10, max(5.0, 3.0 * peak))
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8, ncol=1)
    act = derive_actuation(m.vessel)
    note = r"the certificate $V(t) \leq V(0)\, e^{-\beta t}$ holds only while nothing saturates" "\n" "(and the thrusters follow their commands without lag)"
    if act is not None and not act.fully_actuated:
        note += f"\nrank B = {act.rank} < {act.dof}: the fully actuated laws are not realizable with these actuators"
    ax.text(
        0.99,
        0.97,
        note,
        transform=ax.transAxes,
        ha="right",
        va="top",
        fontsize=8.5,
        bbox={"boxstyle": "round", "fc": "white", "ec": "0.6"},
    )
    ax.set_title(f"{m.vessel.name}: tracking error with thrust allocation and thruster lag, against the certified envelope", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def saturation_figure(m: Model, act: Actuation, runs: dict[str, ThrusterRun], beta: float, subtitle: str) -> bytes:
    """Allocator against clipped pseudo-inverse: on the same requests (those of the allocator's run) the Q-weighted
    force error and the direction error; below, the tracking error of each closed loop."""
    ref = runs["allocator"]
    tau = ref.tau[0]
    q = np.array(act.Q)
    clip_tau = clipped_pseudo_inverse(act)(tau)[1]
    achieved = {"allocator": ref.tau_achieved[0], "clipped": clip_tau}
    labels = {"allocator": "allocator (closest attainable force)", "clipped": r"clipped pseudo-inverse, clip($B^+ \tau$)"}
    norm = np.sqrt(np.einsum("ti,i,ti->t", tau, q, tau))
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for ax in axes:
        _shade(ax, ref, SATURATING_COLOR)
    for key, b in achieved.items():
        d = b - tau
        rel = np.sqrt(np.einsum("ti,i,ti->t", d, q, d)) / np.where(norm > 0, norm, 1.0)
        axes[0].plot(ref.t, 100 * rel, color=ALLOCATOR_COLORS[key], lw=1.4, label=labels[key])
        axes[1].plot(ref.t, np.rad2deg(direction_error(tau, b, q)), color=ALLOCATOR_COLORS[key], lw=1.4, label=labels[key])
    for key, run in runs.items():
        who = "allocator" if key == "allocator" else "clipped pseudo-inverse"
        axes[2].semilogy(run.t, run.V[0] / run.V[0, 0], color=ALLOCATOR_COLORS[key], lw=1.4, label=f"closed loop with the {who}")
    axes[2].semilogy(ref.t, np.exp(-beta * ref.t), color="k", ls=":", lw=1.3, label=rf"certified envelope, $\beta$ = {beta:.3g} 1/s")
    axes[0].set_ylabel(r"$|B u - \tau|_Q \,/\, |\tau|_Q$ [%]")
    axes[1].set_ylabel(r"angle($\tau$, $B u$) in $Q$ [deg]")
    axes[2].set_ylabel(r"$V(t)/V(0)$")
    zoom = _zoom(ref)
    shown = ref.t <= zoom
    axes[2].set_xlim(0, zoom)
    axes[2].set_ylim(max(1e-10, 0.3 * min(float(r.V[0, shown].min() / r.V[0, 0]) for r in runs.values())), 5)
    axes[2].set_xlabel("time [s]")
    axes[0].set_title("force error of the allocation, on the same requests", fontsize=9)
    axes[1].set_title("direction error of the allocation, on the same requests", fontsize=9)
    axes[2].set_title("tracking error of each closed loop", fontsize=9)
    axes[0].plot([], [], color=SATURATING_COLOR, alpha=0.4, lw=6, label="allocator saturated")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"{m.vessel.name}: allocator against clipped pseudo-inverse, {FRAME_TITLE['body']}\n{subtitle}", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def _same_scenario(scale: float) -> str:
    """Why the saturating scenario is the vessel scenario itself (``scale`` 1)."""
    return f"x{scale:g}: its request reaches {SATURATION_GAUGE:g} times the attainable force"


def saturating_subtitle(title: str, error: np.ndarray, scale: float, same: bool) -> str:
    """The second and third title lines of the figures of the saturating scenario: the trajectory ``title``, the scale
    and the initial ``error``; ``same``: the saturating scenario is the vessel scenario itself."""
    errors = [round(float(e), 6) for e in error]
    if same:
        return f"{title}; initial error {errors} (m, rad), starting at rest\nthe vessel scenario ({_same_scenario(scale)})"
    return f"{title}; horizontal position error x{scale:g}\ninitial error {errors} (m, rad), starting at rest"


def _thruster_runs(
    m: Model,
    act: Actuation,
    allocate: Allocator,
    traj: object,
    eta0: np.ndarray,
    t_end: float,
    dt: float,
    every: int,
    progress: Callable[[str], None],
) -> tuple[dict[str, ThrusterRun], dict[str, ThrusterRun], np.ndarray, float]:
    """The scenario with thrusters (both laws), and the saturating scenario (body frame) with the allocator and with
    the clipped pseudo-inverse; returns them, the saturating initial error and its scale."""
    v = m.vessel
    betas_body = rates(m).body

    def run(frame: str, start: np.ndarray, alloc: Allocator, label: str) -> ThrusterRun:
        loop = ClosedLoop(m, m.functions[f"tau_{frame}"], frame, v.gains)
        started = time.perf_counter()
        out = simulate_thrusters(ThrusterLoop(loop, act, alloc), traj, start, np.zeros_like(start), t_end=t_end, dt=dt, every=every)
        progress(f"{label}: {_saturated_text(out)}, V(T)/V(0) = {out.V[0, -1] / out.V[0, 0]:.1e} ({time.perf_counter() - started:.0f} s)")
        return out

    nominal = {frame: run(frame, eta0, allocate, f"{frame} with thrusters") for frame in ("body", "inertial")}
    body = ClosedLoop(m, m.functions["tau_body"], "body", v.gains)
    eta_d0 = traj.evaluator()(np.array([0.0]))[0]
    error, scale = saturating_initial_error(body, act, traj, np.array(v.simulation.initial_error), horizon=min(t_end, 4.0 / betas_body), dt=dt)
    start = eta_d0 + error[None]
    if np.array_equal(start, eta0):
        # scale 1: the vessel scenario already asks for that much; its body-frame run is the saturating run
        progress(f"saturating scenario (x{scale:g}) = the vessel scenario: its body-frame run with thrusters, not run again")
        allocated = nominal["body"]
    else:
        allocated = run("body", start, allocate, f"saturating scenario (x{scale:g}), allocator")
    saturating = {
        "allocator": allocated,
        "clipped": run("body", start, clipped_pseudo_inverse(act), f"saturating scenario (x{scale:g}), clipped pseudo-inverse"),
    }
    return nominal, saturating, error, scale

LAW_STYLE = {"plain": "--", "integral": "-"}
WINDUP_COLORS = {"free": "tab:red", "conditional": "tab:green"}
WINDUP_LABELS = {"free": "integrator free (no anti-windup)", "conditional": "conditional integration"}


def _vector(v: np.ndarray) -> str:
    return "[" + ", ".join(f"{x:.3g}" for x in v) + "]"


def integral_disturbance_figure(m: Model, runs: dict[tuple[str, str], DisturbanceRun], subtitle: str) -> bytes:
    """|eta~|_2 of the plain and the integral law, both frames, under the constant force (top, with the certified
    bound) and under the current (bottom)."""
    fig, axes = plt.subplots(2, 1, figsize=(13, 9), sharex=True)
    for ax, kind in zip(axes, ("force", "current")):
        floor, top = np.inf, 0.0
        for frame in ("body", "inertial"):
            run = runs[(kind, frame)]
            for law in ("plain", "integral"):
                y = run.norm[law]
                label = f"{law} law, {frame} frame: offset {run.offset[law]:.3g}"
                lw = 2.4 if frame == "body" else 1.3
                ax.semilogy(run.t, y, color=COLORS[frame], ls=LAW_STYLE[law], lw=lw, label=label)
                floor, top = min(floor, float(y[y > 0].min())), max(top, float(y.max()))
            if run.bound is not None:
                label = rf"certified bound $V(0)\,e^{{-\beta_I t}}/\sqrt{{\lambda_{{min}}(\Pi)}}$, {frame}, $\beta_I$ = {run.beta_I:.2g} 1/s"
                ax.semilogy(run.t, run.bound, color=COLORS[frame], ls=":", lw=1.5, label=label)
                top = max(top, float(run.bound.max()))
        ax.set_ylim(max(1e-11, 0.3 * floor), 3 * top)
        ax.set_ylabel(r"$|\tilde\eta|_2$ [m, rad]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    force, current = runs[("force", "body")], runs[("current", "body")]
    axes[0].set_title(
        f"constant force in {{n}}, w = {_vector(force.disturbance)} (N, N m; 20 % of the largest steady force and yaw moment)\n"
        f"offset: max $|\\tilde\\eta|_2$ over the last {force.window:g} s; the bound is Lemma 2's, for the integral law",
        fontsize=9,
    )
    axes[1].set_title(
        f"irrotational current constant in {{n}}, $V_c$ = {_vector(current.disturbance)} m/s (half the reference speed)\n"
        "not a constant force in {n}: no certified bound; offset over the same window",
        fontsize=9,
    )
    axes[1].set_xlabel("time [s]")
    fig.suptitle(f"{m.vessel.name}: tracking error of the plain and the integral law under disturbances\n{subtitle}", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def _settled(t: float) -> str:
    """When |eta~|_2 stays below SETTLED: from a time, or never within the run."""
    return f"< {SETTLED:g} from t = {t:.0f} s" if np.isfinite(t) else f"never below {SETTLED:g} within the run"


def anti_windup_figure(m: Model, run: AntiWindupRun, subtitle: str) -> bytes:
    """The integral law through the allocator and the thrusters, without and with conditional integration: |eta~|_2
    (top) and the integral's force error |Ki z - w|_2 (bottom), saturation of the run with conditional integration shaded."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 8.5), sharex=True)
    sat = run.saturated["conditional"]
    for ax in axes:
        for a, b in _intervals(run.t, sat):
            ax.axvspan(a, b, color=SATURATING_COLOR, alpha=SATURATION_ALPHA, lw=0)
    for key in ("free", "conditional"):
        lw = 2.4 if key == "free" else 1.5
        label = rf"{WINDUP_LABELS[key]}: $|\tilde\eta|_2$ {_settled(run.settling[key])}, end {run.final[key]:.2g}"
        axes[0].semilogy(run.t, run.norm[key], color=WINDUP_COLORS[key], lw=lw, label=label)
        axes[1].semilogy(run.t, run.z_error[key], color=WINDUP_COLORS[key], lw=lw, label=f"{WINDUP_LABELS[key]}: peak {run.peak_z_error[key]:.3g}")
    axes[0].axhline(SETTLED, color="0.4", ls=":", lw=1.0)
    axes[0].plot([], [], color=SATURATING_COLOR, alpha=0.4, lw=6, label="allocator saturated (conditional integration)")
    axes[0].set_ylabel(r"$|\tilde\eta|_2$ [m, rad]")
    axes[1].set_ylabel(r"$|K_i z - w|_2$ [N, N m]")
    axes[1].set_xlabel("time [s]")
    axes[0].set_title("tracking error", fontsize=9)
    axes[1].set_title(r"integral's force error ($K_i z = w$ at the steady state)", fontsize=9)
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper right", fontsize=8)
    share = 100 * float(sat.mean())
    note = f"saturated {share:.0f} % of the time; while saturated, the components of z in {{n}}\nfed by a saturated body component are frozen ($\\dot z_j$ = 0)"
    if not run.fully_actuated:
        act = derive_actuation(m.vessel)
        assert act is not None
        note += f"\nrank B = {act.rank} < {act.dof}: the fully actuated laws are not realizable with these actuators"
    axes[1].text(0.01, 0.03, note, transform=axes[1].transAxes, ha="left", va="bottom", fontsize=8, bbox={"boxstyle": "round", "fc": "white", "ec": "0.6"})
    fig.suptitle(f"{m.vessel.name}: anti-windup of the body-frame integral law through the allocator and the thrusters\n{subtitle}", fontsize=10)
    fig.tight_layout()
    return _png(fig)


def _integral_runs(m: Model, act: Actuation | None, allocate: Allocator | None, progress: Callable[[str], None]) -> dict[str, bytes]:
    """The disturbance runs of both laws and frames, and (with thrusters) the anti-windup runs; their figures."""
    traj = scenario(m.vessel.simulation, m.dof)
    runs: dict[tuple[str, str], DisturbanceRun] = {}
    for kind in ("force", "current"):
        for frame in ("body", "inertial"):
            started = time.perf_counter()
            run = runs[(kind, frame)] = run_disturbance(m, frame, kind)
            progress(
                f"{kind}, {frame} frame: plain-law offset {run.offset['plain']:.3g}, integral law {run.offset['integral']:.2g} "
                f"(max |eta~|_2 over the last {run.window:g} s of {run.t[-1]:.0f} s; {time.perf_counter() - started:.0f} s)"
            )
    subtitle = f"{traj.title}; initial error {list(m.vessel.simulation.initial_error)} (m, rad), starting at rest, z(0) = 0"
    out = {"integral_disturbance.png": integral_disturbance_figure(m, runs, subtitle)}
    if act is not None:
        assert allocate is not None
        error, scale = windup_initial_error(m, act)
        started = time.perf_counter()
        aw = run_anti_windup(m, act, allocate, error)
        free, cond = "free", "conditional"
        progress(
            f"anti-windup (x{scale:g}): peak |Ki z - w| {aw.peak_z_error[free]:.3g} free, {aw.peak_z_error[cond]:.3g} conditional; "
            f"|eta~|_2 {_settled(aw.settling[free])} free, {_settled(aw.settling[cond])} conditional "
            f"({time.perf_counter() - started:.0f} s)"
        )
        sub = (
            f"{traj.title}; constant force w = {_vector(aw.disturbance)} in {{n}} (N, N m)\n"
            f"horizontal initial position error x{scale:g}: {_vector(error)} (m, rad), at rest, z(0) = 0"
        )
        out["anti_windup.png"] = anti_windup_figure(m, aw, sub)
    return out


def simulate_vessel(m: Model, docs: Path, progress: Callable[[str], None], allocate: Allocator | None = None) -> list[str]:
    """Run both controllers on the vessel's scenario and write docs/figures/<name>/; returns the file names.

    For a vessel with thrusters the runs through the allocator use ``allocate`` (``allocate(tau) -> (u, tau_achieved,
    saturated)``, batch), by default the one of the craft's generated NumPy module; RuntimeError when that has none.
    """
    v = m.vessel
    n = m.dof
    act = derive_actuation(v)
    if act is not None and allocate is None:
        allocate = generated_allocator(m)
        if allocate is None:
            raise RuntimeError(f"{v.name}: the generated module has no allocate; the thruster simulation of a craft with actuators needs it")
    spec = v.simulation
    traj = scenario(spec, n)
    r = rates(m)
    betas = {"body": r.body, "inertial": r.inertial}
    t_end = max(duration_for(min(betas.values())), 1.05 * spec.period if spec.trajectory != "line" else 0.0)
    # RK4 step: 0.01 s, longer for slow closed loops (a DP vessel's time constants are tens of seconds)
    dt = float(min(0.1, max(DT, 0.005 / min(betas.values()))))
    every = max(1, int(round(0.1 / dt)))
    eta_d0, _, _ = traj.evaluator()(np.array([0.0]))
    eta0 = eta_d0 + np.array(spec.initial_error)[None]
    subtitle = f"{traj.title}; initial error {list(spec.initial_error)} (m, rad), starting at rest"
    runs: dict[str, Run] = {}
    for frame in ("body", "inertial"):
        loop = ClosedLoop(m, m.functions[f"tau_{frame}"], frame, v.gains)
        started = time.perf_counter()
        marks = {"next": 0.0}

        def report(t: float, frame: str = frame) -> None:
            if t >= marks["next"]:
                progress(f"{frame}: t = {t:5.1f} / {t_end:.0f} s ({time.perf_counter() - started:.0f} s)")
                marks["next"] += t_end / 5

        runs[frame] = simulate(loop, traj, eta0, np.zeros_like(eta0), t_end=t_end, dt=dt, every=every, progress=report)
        final = runs[frame].V[0, -1] / runs[frame].V[0, 0]
        progress(f"{frame}: done, V(T)/V(0) = {final:.1e} at T = {t_end:.0f} s, certified beta = {betas[frame]:.3g} 1/s")
    files: dict[str, str | bytes] = {
        "tracking_body.png": tracking_figure(m, runs["body"], "body", subtitle),
        "tracking_inertial.png": tracking_figure(m, runs["inertial"], "inertial", subtitle),
        "path.png": path_figure(m, runs, subtitle),
        "error_norm.png": error_figure(m, runs, betas),
        "tau_body.png": tau_figure(m, runs["body"], "body"),
        "tau_inertial.png": tau_figure(m, runs["inertial"], "inertial"),
        "run_body.csv": run_csv(m, runs["body"]),
        "run_inertial.csv": run_csv(m, runs["inertial"]),
    }
    if act is not None:
        assert allocate is not None
        nominal, saturating, error, scale = _thruster_runs(m, act, allocate, traj, eta0, t_end, dt, every, progress)
        # drawn beside the vessel scenario only when it is another run (a scale above 1)
        separate = saturating["allocator"] if saturating["allocator"] is not nominal["body"] else None
        sat_subtitle = saturating_subtitle(traj.title, error, scale, separate is None)
        if separate is None:
            thrust_label = error_label = _same_scenario(scale)
        else:
            thrust_label = f"horizontal position error x{scale:g}"
            error_label = f"horizontal position error x{scale:g}, {_saturated_text(separate)}"
        files["thrusters.png"] = thrust_figure(m, act, nominal, separate, subtitle, thrust_label)
        files["tau_allocated.png"] = allocated_tau_figure(m, saturating["allocator"], sat_subtitle)
        files["error_norm_thrusters.png"] = thruster_error_figure(m, nominal, separate, betas, error_label)
        files["saturation.png"] = saturation_figure(m, act, saturating, betas["body"], sat_subtitle)
    files.update(_integral_runs(m, act, allocate, progress))
    replace_tree(docs / "figures" / v.name, files)
    return sorted(files)
