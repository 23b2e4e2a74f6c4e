"""Closed loop with thrusters: the tracking law, a thrust allocator, first-order thrusters and the body-frame plant.

The plant state is x = (eta, p_b, u_lag): the pose, the body momentum and the actual thrusts u_i (N) of the
thrusters with a ``time_constant`` T_i. At every stage of the integrator the law gives the requested force
tau_req(eta, nu, reference); the allocator turns it into thrust commands, ``allocate(tau_req) -> (u_cmd,
tau_achieved, saturated)``; each lagged thruster follows its command as u_i_dot = (u_cmd_i - u_i) / T_i, a thruster
without a time constant gives u_i = u_cmd_i at once; the plant receives tau_applied = B u (Fossen 2021, ch. 11).

The certificates of Corollaries 1 and 2 are statements about the loop with tau_applied = tau_req. They hold while
the allocator reproduces the request (B u_cmd = tau_req, no saturation) and the thrusters follow without lag; the
recorded certified norm V shows what the loop does when they do not.

:func:`clipped_pseudo_inverse` is the naive allocator u = clip(B^+ tau, u_min, u_max) (per-thruster clipping of the
unconstrained pseudo-inverse), a baseline that turns the direction of the wrench once a thruster clips.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .actuation import Actuation
from .simulation import ClosedLoop, Run, Trajectory, gains_batch, simulate

#: ``allocate(tau) -> (u_cmd, tau_achieved, saturated)``, batch: tau (N, n) -> (N, r), (N, n), (N,) bool.
Allocator = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]


@dataclass
class ThrusterRun(Run):
    """A simulated batch with thrusters. ``tau`` (inherited) is the law's request tau_req; per output time also the
    allocator's tau_achieved, the tau_applied = B u that reached the plant (all (N, T, n)), the commands u_cmd and
    actual thrusts u ((N, T, r), N) and the allocator's saturated flag ((N, T), bool)."""

    tau_achieved: np.ndarray
    tau_applied: np.ndarray
    u_cmd: np.ndarray
    u: np.ndarray
    saturated: np.ndarray

    @property
    def tau_requested(self) -> np.ndarray:
        return self.tau


class ThrusterLoop:
    """A :class:`ClosedLoop` (plant and law) driven through an allocator and first-order thrusters."""

    def __init__(self, loop: ClosedLoop, actuation: Actuation, allocate: Allocator):
        if actuation.dof != loop.n:
            raise ValueError(f"the actuation has {actuation.dof} DOF, the loop {loop.n}")
        self.loop = loop
        self.actuation = actuation
        self.allocate = allocate
        self.n, self.r = loop.n, actuation.r
        self.B = actuation.numeric()["B"]
        self.lagged = np.array([tc is not None for tc in actuation.time_constants], dtype=bool)
        self.T = np.array([tc for tc in actuation.time_constants if tc is not None], dtype=float)
        self.u_min = np.array(actuation.u_min, dtype=float)
        self.u_max = np.array(actuation.u_max, dtype=float)

    @property
    def lag_count(self) -> int:
        return int(self.lagged.sum())

    def allocation(self, tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The allocator's answer for a batch tau (N, n), checked for shape."""
        count = tau.shape[0]
        u_cmd, achieved, saturated = self.allocate(tau)
        u_cmd, achieved = np.asarray(u_cmd, dtype=float), np.asarray(achieved, dtype=float)
        saturated = np.asarray(saturated, dtype=bool)
        if u_cmd.shape != (count, self.r) or achieved.shape != (count, self.n) or saturated.shape != (count,):
            raise ValueError(
                f"allocate(tau) with tau of shape {tau.shape} must return u ({count}, {self.r}), tau_achieved ({count}, {self.n}) "
                f"and saturated ({count},); got {u_cmd.shape}, {achieved.shape}, {saturated.shape}"
            )
        return u_cmd, achieved, saturated

    def thrusts(self, u_cmd: np.ndarray, u_lag: np.ndarray) -> np.ndarray:
        """Actual thrusts: the lag states for lagged thrusters, the command for the others."""
        u = u_cmd.copy()
        u[:, self.lagged] = u_lag
        return u

    def rhs(self, x: np.ndarray, ref: tuple[np.ndarray, ...], gains: list[np.ndarray]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        n = self.n
        eta, p_b, u_lag = x[:, :n], x[:, n : 2 * n], x[:, 2 * n :]
        nu = p_b @ self.loop.M_inv.T
        tau_req = self.loop.tau(eta, nu, ref, gains)
        u_cmd, achieved, saturated = self.allocation(tau_req)
        u = self.thrusts(u_cmd, u_lag)
        tau_applied = u @ self.B.T
        d_plant = self.loop.f_body(eta, p_b, tau_applied)[:, :, 0]
        d_lag = (u_cmd[:, self.lagged] - u_lag) / self.T
        record = {"tau": tau_req, "tau_achieved": achieved, "tau_applied": tau_applied, "u_cmd": u_cmd, "u": u, "saturated": saturated}
        return np.hstack([d_plant, d_lag]), record


def simulate_thrusters(
    tloop: ThrusterLoop,
    trajectory: Trajectory,
    eta0: np.ndarray,
    nu0: np.ndarray,
    t_end: float,
    dt: float = 0.01,
    every: int = 10,
    u0: np.ndarray | None = None,
    progress: Callable[[float], None] | None = None,
) -> ThrusterRun:
    """Integrate the loop with thrusters (classical RK4, step dt, output every ``every`` steps) to t_end.

    eta0, nu0: (N, n); u0: the actual thrusts at t = 0 (N, r), zero (idle thrusters) by default; only the entries of
    lagged thrusters are states, the others follow the command. The law and the allocator are evaluated at every stage.
    """
    loop = tloop.loop
    ref_at = trajectory.evaluator("numpy")
    count, n = eta0.shape
    gains = gains_batch(loop.gains, count)
    u_start = np.zeros((count, tloop.r)) if u0 is None else np.broadcast_to(np.asarray(u0, dtype=float), (count, tloop.r))
    x = np.hstack([eta0, nu0 @ loop.M.T, u_start[:, tloop.lagged]])
    steps = int(round(t_end / dt))
    t_out = np.arange(0, steps + 1, every) * dt

    def reference(t: float) -> tuple[np.ndarray, ...]:
        return tuple(np.broadcast_to(r, (count, n)) for r in ref_at(np.array([t])))

    states, records = [], []
    for k in range(steps + 1):
        t = k * dt
        r0 = reference(t)
        k1, rec = tloop.rhs(x, r0, gains)
        if k % every == 0:
            states.append(x.copy())
            records.append(rec)
            if progress is not None:
                progress(t)
        if k == steps:
            break
        rh, r1 = reference(t + dt / 2), reference(t + dt)
        k2, _ = tloop.rhs(x + dt / 2 * k1, rh, gains)
        k3, _ = tloop.rhs(x + dt / 2 * k2, rh, gains)
        k4, _ = tloop.rhs(x + dt * k3, r1, gains)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    X = np.stack(states, axis=1)  # (N, T, 2n + lagged)
    eta = X[:, :, :n]
    nu = X[:, :, n : 2 * n] @ loop.M_inv.T
    eta_d, eta_d_dot, eta_d_ddot = ref_at(t_out)
    V = np.empty((count, len(t_out)))
    for i in range(len(t_out)):
        ref = tuple(np.broadcast_to(r[i], (count, n)) for r in (eta_d, eta_d_dot, eta_d_ddot))
        V[:, i] = loop.certified_norm(eta[:, i], nu[:, i], ref)
    rec = {key: np.stack([r[key] for r in records], axis=1) for key in records[0]}
    return ThrusterRun(
        t=t_out,
        eta=eta,
        nu=nu,
        tau=rec["tau"],
        eta_d=np.broadcast_to(eta_d, eta.shape).copy(),
        error=loop.wrapped(eta - eta_d[None]),
        V=V,
        tau_achieved=rec["tau_achieved"],
        tau_applied=rec["tau_applied"],
        u_cmd=rec["u_cmd"],
        u=rec["u"],
        saturated=rec["saturated"],
    )


def clipped_pseudo_inverse(actuation: Actuation) -> Allocator:
    """The naive allocator u = clip(B^+ tau, u_min, u_max): the unconstrained least-norm thrusts, each clipped to its
    own bounds (as in uuv_simulator's thruster manager). Once a thruster clips, B u is no longer parallel to tau.
    saturated: some thruster was clipped, or B B^+ tau differs from tau (tau outside range(B))."""
    B = actuation.numeric()["B"]
    B_pinv = np.linalg.pinv(B)
    lo, hi = np.array(actuation.u_min), np.array(actuation.u_max)

    def allocate(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        tau = np.atleast_2d(np.asarray(tau, dtype=float))
        u_free = tau @ B_pinv.T
        u = np.clip(u_free, lo, hi)
        outside = np.linalg.norm(u_free @ B.T - tau, axis=1) > 1e-9 * (1.0 + np.linalg.norm(tau, axis=1))
        return u, u @ B.T, np.any(u != u_free, axis=1) | outside

    return allocate


def direction_error(tau_requested: np.ndarray, tau_other: np.ndarray, Q: np.ndarray | tuple[float, ...]) -> np.ndarray:
    """The angle (rad) between tau_requested and tau_other in the metric of the allocation weights Q (diagonal), as
    2 atan2(|a - b|, |a + b|) of the unit vectors a, b of sqrt(Q) tau (accurate near 0 and pi); 0 where either is
    zero. Shapes (..., n) -> (...)."""
    sq = np.sqrt(np.asarray(Q, dtype=float))
    a, b = sq * np.asarray(tau_requested, dtype=float), sq * np.asarray(tau_other, dtype=float)
    na, nb = np.linalg.norm(a, axis=-1, keepdims=True), np.linalg.norm(b, axis=-1, keepdims=True)
    zero = (na[..., 0] == 0) | (nb[..., 0] == 0)
    a, b = a / np.where(na > 0, na, 1.0), b / np.where(nb > 0, nb, 1.0)
    angle = 2.0 * np.arctan2(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))
    return np.where(zero, 0.0, angle)


#: Scale factors tried, in order, on the position part of the initial error for the saturating scenario.
SATURATION_SCALES = (1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 16.0, 20.0, 25.0, 32.0, 40.0, 50.0, 64.0, 80.0, 100.0)
#: The saturating scenario asks, at its peak in the loop without limits, for this many times what the thrusters can
#: give (the gauge of tau): enough for a visible stretch of saturation, little enough to leave the allocator a choice.
SATURATION_GAUGE = 2.0


def saturating_initial_error(
    loop: ClosedLoop,
    actuation: Actuation,
    trajectory: Trajectory,
    initial_error: np.ndarray,
    horizon: float,
    dt: float = 0.01,
    target: float = SATURATION_GAUGE,
) -> tuple[np.ndarray, float]:
    """The initial error of the saturating scenario and its scale: the horizontal position error (x, y) of ``initial_error`` (n,) scaled by
    the first of SATURATION_SCALES whose request, in the loop without thruster limits or lag over the first
    ``horizon`` seconds (the craft starting at rest), reaches gauge >= ``target`` (the request at its peak is
    ``target`` times what the thrusters can give in its direction); depth and angles are kept. All scales run as one batch.
    Raises ValueError when no scale in the list asks for that much."""
    position = np.zeros(loop.n, dtype=bool)
    position[:2] = True  # x and y: the horizontal thrusters, whose clipping turns the wrench in the horizontal plane
    scales = np.array(SATURATION_SCALES)
    errors = np.where(position[None], scales[:, None] * initial_error[None], initial_error[None])
    eta_d0 = trajectory.evaluator("numpy")(np.array([0.0]))[0]
    every = max(1, int(round(0.1 / dt)))
    with np.errstate(all="ignore"):  # a large scale may leave the integrator's stability region: it then counts as saturating
        run = simulate(loop, trajectory, eta_d0 + errors, np.zeros_like(errors), t_end=horizon, dt=dt, every=every)
        tau = np.nan_to_num(run.tau, nan=np.inf).reshape(-1, loop.n)
        peak = np.where(np.isfinite(tau).all(axis=1), actuation.gauge(np.where(np.isfinite(tau), tau, 0.0)), np.inf)
    peak = peak.reshape(len(scales), -1).max(axis=1)
    hits = np.flatnonzero(peak >= target)
    if hits.size == 0:
        raise ValueError(f"no scale up to {scales[-1]:g} of the initial position error asks for {target:g} times the attainable force")
    return errors[hits[0]], float(scales[hits[0]])


__all__ = [
    "Allocator",
    "SATURATION_GAUGE",
    "SATURATION_SCALES",
    "ThrusterLoop",
    "ThrusterRun",
    "clipped_pseudo_inverse",
    "direction_error",
    "saturating_initial_error",
    "simulate_thrusters",
]
