"""`make simulate`: closed-loop runs of both controllers, written as PNG figures and CSV.

For vessel <name> it writes docs/figures/<name>/:
- tracking_body.png, tracking_inertial.png: eta against eta_d per component (for open_frame_uuv
  with the body-frame controller, the paper's Figure 1);
- path.png: the horizontal path, North up, East right, both controllers;
- error_norm.png: V(t)/V(0) on a log axis with the certified envelope e^(-beta t);
- tau_body.png, tau_inertial.png: the body-frame forces and moments;
- run_body.csv, run_inertial.csv: the runs sampled at 10 Hz (or every RK4 step when it is longer).
"""

from __future__ import annotations

import io
import time
from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from marine_ph.derivations.certificates import rates  # noqa: E402
from marine_ph.derivations.kinematics import ANGLE_MASK, ETA_NAMES, NU_NAMES  # noqa: E402
from marine_ph.derivations.model import Model  # noqa: E402
from marine_ph.derivations.simulation import ClosedLoop, Run, duration_for, scenario, simulate  # noqa: E402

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


def simulate_vessel(m: Model, docs: Path, progress: Callable[[str], None]) -> list[str]:
    """Run both controllers on the vessel's scenario and write docs/figures/<name>/; returns the file names."""
    v = m.vessel
    n = m.dof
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
    replace_tree(docs / "figures" / v.name, files)
    return sorted(files)
