"""Closed-loop runs of the integral laws under disturbances, and conditional integration through the allocator.

The plant is the body-frame model of eq. FossenmodelLagrange under one of the disturbances of
derivations.disturbance; the laws are those of derivations.integral (eq. controlaw1 and eq. controlaw1-inertial
with integral action, docs/integral-action.md), the plain law being the same law with Ki = 0. Two scenarios per
craft, on the reference of the vessel file's ``simulation`` entry, starting at rest with its initial error:

- a constant force and moment w fixed in {n} (derivations.disturbance.inertial_force), 20 % of the largest steady
  control force and moment on the reference (:func:`reference_force`): the integral law removes the offset, the
  plain law keeps one, and Lemma 2 certifies V(t) <= V(0) exp(-beta_I t) for the integral law, so, since
  V >= |eta~|_Pi >= sqrt(lambda_min(Pi)) |eta~|_2, the error bound |eta~(t)|_2 <= V(0) exp(-beta_I t) / sqrt(lambda_min(Pi));
- an irrotational current constant in {n} (derivations.disturbance.current_model), horizontal, of half the
  reference's speed (:data:`CURRENT_SHARE`, a choice of this library): not a constant force in {n}, so Lemma 2 gives
  no envelope; on a turning reference its effect is a slowly varying force and the integral law reduces the error
  without removing it.

With thrusters (:func:`run_anti_windup`), the integral law's request goes through an allocator and first-order
thrusters (as in derivations.thruster_sim) and the integrator follows the rule of docs/integral-action.md,
conditional integration: while the allocator reports saturation, every component of z in {n} fed (through J) by a
saturated body component, one whose achieved force differs from the request, is frozen (z_dot_j = 0).

The laws are called by input name (:class:`Law`), so the runs do not depend on the order of their inputs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .actuation import Actuation
from .disturbance import current_model, inertial_force
from .function import Function
from .integral import integral_controllers, integral_gain, integral_rate
from .kinematics import ANGLE_MASK
from .model import Model
from .simulation import Trajectory, scenario
from .thruster_sim import Allocator, saturating_initial_error

#: Share of the largest steady control force (and, separately, moment) on the reference used as the constant force w.
FORCE_SHARE = 0.2
#: Speed of the current as a share of the reference's speed (the line's speed, or 2 pi R / period on a circle).
CURRENT_SHARE = 0.5
#: Direction of w's force part in {n}: north, east, down (3 DOF: north, east); the moment acts about every angle.
FORCE_DIRECTION = (1.0, -1.0, 0.5)
#: Direction of the current in {n}: horizontal, toward north-west.
CURRENT_DIRECTION = (1.0, -1.0, 0.0)
#: Simulated time per shipped craft (s): enough for the integral law's error under the constant force to fall below
#: 1e-6 (its slow mode, about Ki / (D + Kd)) and, on a circle, for the heading to turn more than 2 pi.
DURATION = {"open_frame_uuv": 420.0, "cybership2": 200.0, "supply": 900.0, "rexrov": 300.0, "bluerov2_heavy": 150.0, "remus100": 260.0}
#: The anti-windup scenario's request at its peak, in the plain body-frame loop without limits, in multiples of what the
#: thrusters can give (derivations.thruster_sim.saturating_initial_error): several seconds of saturation.
WINDUP_GAUGE = 5.0
#: The tracking error |eta~|_2 (m and rad) below which the anti-windup runs count as settled.
SETTLED = 1e-3
#: Relative size (of the largest attainable force or moment per DOF) of a difference between the achieved and the
#: requested force that counts as saturation of that generalized component.
SATURATION_TOL = 1e-6


class Law:
    """A law's numeric function called by input name: ``law(eta=..., nu=..., z=..., ...)`` -> (N, rows)."""

    def __init__(self, fn: Function):
        self.name = fn.name
        self.names = tuple(name for name, _ in fn.inputs)
        self._fn = fn.numeric("numpy")

    def __call__(self, **values: np.ndarray) -> np.ndarray:
        missing = [k for k in self.names if k not in values]
        extra = [k for k in values if k not in self.names]
        if missing or extra:
            raise TypeError(f"{self.name}: missing inputs {missing}, unknown inputs {extra}")
        return self._fn(*(values[k] for k in self.names))[:, :, 0]


def _wrap(n: int, e: np.ndarray) -> np.ndarray:
    out = np.array(e, dtype=float)
    ang = np.array(ANGLE_MASK[n])
    out[..., ang] = (out[..., ang] + np.pi) % (2 * np.pi) - np.pi
    return out


def reference_window(m: Model, t_end: float) -> float:
    """The time window over which an offset is measured at the end of a run of ``t_end`` seconds: the reference's period
    (circle, lemniscate), or a tenth of the run (straight line); at most half the run."""
    spec = m.vessel.simulation
    return float(min(spec.period if spec.trajectory != "line" else t_end / 10.0, t_end / 2.0))


def duration(m: Model) -> float:
    """The simulated time (s): :data:`DURATION` for a shipped craft, else three slow time constants of the
    linearized integral loop at rest (at least 1.05 periods of a periodic reference)."""
    name = m.vessel.name
    if name in DURATION:
        return DURATION[name]
    n, g = m.dof, m.vessel.gains
    M = np.array(m.M.tolist(), dtype=float)
    Mi = np.linalg.inv(M)
    D0 = np.array(m.D.xreplace({s: 0 for s in m.kin.nu}).tolist(), dtype=float)
    O, I = np.zeros((n, n)), np.eye(n)
    A = np.block([[-g.Lambda, I, O], [-Mi @ g.Pi, -Mi @ (D0 + g.Kd), -Mi @ integral_gain(g)], [O, I, O]])
    slow = float(-np.linalg.eigvals(A).real.max())
    spec = m.vessel.simulation
    return float(np.ceil(max(16.0 * np.log(10.0) / slow, 1.05 * spec.period if spec.trajectory != "line" else 0.0) / 10.0) * 10.0)


def step_size(m: Model) -> float:
    """The RK4 step (s): a quarter of the fastest damping time constant at rest, 1/600 of a period, at most 0.5 s."""
    g = m.vessel.gains
    M = np.array(m.M.tolist(), dtype=float)
    D0 = np.array(m.D.xreplace({s: 0 for s in m.kin.nu}).tolist(), dtype=float)
    lam = float(np.max(np.linalg.eigvals(np.linalg.solve(M, D0 + g.Kd)).real))
    spec = m.vessel.simulation
    return float(min(0.5, 0.25 / lam, spec.period / 600 if spec.trajectory != "line" else 0.5))


def reference_force(m: Model, trajectory: Trajectory, period: float, share: float = FORCE_SHARE) -> np.ndarray:
    """w in {n}: ``share`` of the largest steady force |tau_1..lin| (along FORCE_DIRECTION) and yaw moment |tau_n| that
    the plain body-frame law asks for over [0, ``period``] with the craft on the reference (the set-up of
    tests/test_integral.py; the force's norm is the same in {b} and {n}). Roll and pitch moments are zero."""
    n, g = m.dof, m.vessel.gains
    law = Law(integral_controllers(m)["body"])
    ref_at = trajectory.evaluator("numpy")
    t = np.linspace(0, period, 120)
    ed, edd, eddd = ref_at(t)
    J_fn = m.functions["J"].numeric("numpy")
    J = J_fn(ed)
    nu_d = np.linalg.solve(J, edd[:, :, None])[:, :, 0]
    N = len(t)
    gains = {k: np.broadcast_to(getattr(g, k).reshape(1, -1), (N, n * n)) for k in ("Lambda", "Pi", "Kd")}
    tau = law(eta=ed, nu=nu_d, z=np.zeros_like(ed), eta_d=ed, eta_d_dot=edd, eta_d_ddot=eddd, Ki=np.zeros((N, n * n)), **gains)[:, :n]
    lin = 2 if n == 3 else 3
    w = np.zeros(n)
    d = np.array(FORCE_DIRECTION[:lin])
    w[:lin] = share * np.linalg.norm(tau[:, :lin], axis=1).max() * d / np.linalg.norm(d)
    w[-1] = share * np.abs(tau[:, -1]).max()
    return w


def reference_speed(m: Model) -> float:
    """The speed of the vessel file's reference (m/s): the line's speed, 2 pi R / period on a circle."""
    spec = m.vessel.simulation
    if spec.trajectory == "line":
        return float(spec.speed)
    return float(2 * np.pi * spec.size / spec.period) if spec.trajectory == "circle" else float(spec.size * 2 * np.pi / spec.period)


def current_vector(m: Model, share: float = CURRENT_SHARE) -> np.ndarray:
    """V_c in {n} (north, east, down): ``share`` of the reference speed along CURRENT_DIRECTION."""
    d = np.array(CURRENT_DIRECTION)
    return share * reference_speed(m) * d / np.linalg.norm(d)


@dataclass
class DisturbanceRun:
    """Both laws of one frame under one disturbance. ``t`` (T,); per law ("plain", "integral"): ``error`` (T, n) wrapped
    eta~, ``norm`` (T,) |eta~|_2 (m and rad together), ``z`` (T, n) the integrator, ``nu`` (T, n); ``offset``: max of
    |eta~|_2 over the last ``window`` seconds; ``final``: |eta~(T)|_2. ``bound``: the certified error bound
    V(0) exp(-beta_I t) / sqrt(lambda_min(Pi)) of the integral law (None where Lemma 2 does not apply), ``beta_I``
    its rate; ``in_domain``: the integral law's velocities stayed in the certificate's envelope."""

    kind: str
    frame: str
    t: np.ndarray
    error: dict[str, np.ndarray]
    norm: dict[str, np.ndarray]
    z: dict[str, np.ndarray]
    nu: dict[str, np.ndarray]
    offset: dict[str, float]
    final: dict[str, float]
    window: float
    disturbance: np.ndarray
    bound: np.ndarray | None
    V: np.ndarray | None
    beta_I: float
    in_domain: bool


def _rk4(rhs: Callable[[float, np.ndarray], np.ndarray], x: np.ndarray, t_end: float, dt: float, every: int) -> tuple[np.ndarray, np.ndarray]:
    """Classical RK4 to t_end with the largest step <= dt that divides it; states every ``every`` steps and at t_end."""
    steps = int(np.ceil(t_end / dt - 1e-9))
    dt = t_end / steps
    times, states = [0.0], [x.copy()]
    for k in range(steps):
        t = k * dt
        k1 = rhs(t, x)
        k2 = rhs(t + dt / 2, x + dt / 2 * k1)
        k3 = rhs(t + dt / 2, x + dt / 2 * k2)
        k4 = rhs(t + dt, x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (k + 1) % every == 0 or k + 1 == steps:
            times.append((k + 1) * dt)
            states.append(x.copy())
    return np.array(times), np.stack(states, axis=1)


def _start(m: Model, trajectory: Trajectory, count: int) -> np.ndarray:
    """The initial state (eta, nu, z) of ``count`` runs: the reference's start plus the file's initial error, at rest, z = 0."""
    n = m.dof
    eta0 = trajectory.evaluator("numpy")(np.array([0.0]))[0][0] + np.array(m.vessel.simulation.initial_error)
    x = np.zeros((count, 3 * n))
    x[:, :n] = eta0
    return x


def certified_norm(m: Model, frame: str, t: np.ndarray, eta: np.ndarray, nu: np.ndarray, z: np.ndarray, w: np.ndarray, trajectory: Trajectory) -> np.ndarray:
    """V = sqrt(2 W) of Lemma 2 (docs/integral-action.md) along a run of the integral law under the constant force w:
    inertial coordinates sigma = M_eta y, y = J nu - v_r, z~ = z - Ki^-1 w (the same function of the motion for the
    body law, sigma = J^-T sigma_b)."""
    g = m.vessel.gains
    Ki = integral_gain(g)
    cert = integral_rate(m, frame)
    eta_d, eta_d_dot, _ = trajectory.evaluator("numpy")(t)
    e = _wrap(m.dof, eta - eta_d)
    J = m.functions["J"].numeric("numpy")(eta)
    y = np.einsum("nij,nj->ni", J, nu) - (eta_d_dot - e @ g.Lambda.T)
    sigma = np.einsum("nij,nj->ni", m.functions["M_eta"].numeric("numpy")(eta), y)
    zt = z - np.linalg.solve(Ki, w)
    W = 0.5 * (np.einsum("ni,ij,nj->n", e, g.Pi, e) + np.einsum("ni,ni->n", sigma, y) + np.einsum("ni,ij,nj->n", zt, Ki, zt))
    W = W + cert.eps * np.einsum("ni,ni->n", zt, sigma)
    return np.sqrt(2 * np.maximum(W, 0.0))


def run_disturbance(m: Model, frame: str, kind: str, t_end: float | None = None, dt: float | None = None) -> DisturbanceRun:
    """The plain and the integral law of ``frame`` on the vessel's reference under ``kind``: "force" (constant in {n},
    :func:`reference_force`) or "current" (:func:`current_vector`), from the file's initial error at rest, z(0) = 0."""
    if kind not in ("force", "current"):
        raise ValueError(f"unknown disturbance {kind!r}: use 'force' or 'current'")
    n, g = m.dof, m.vessel.gains
    traj = scenario(m.vessel.simulation, n)
    t_end = duration(m) if t_end is None else t_end
    dt = step_size(m) if dt is None else dt
    window = reference_window(m, t_end)
    ref_at = traj.evaluator("numpy")
    w = reference_force(m, traj, float(m.vessel.simulation.period))
    if kind == "force":
        plant, disturbance = inertial_force(m, w), w
    else:
        V_c = current_vector(m)
        plant, disturbance = current_model(m, V_c), V_c
    law = Law(integral_controllers(m)[frame])
    Ki = integral_gain(g)
    gains = {k: np.broadcast_to(getattr(g, k).reshape(1, -1), (2, n * n)) for k in ("Lambda", "Pi", "Kd")}
    gains["Ki"] = np.stack([Ki.ravel(), np.zeros(n * n)])  # the integral law and the plain law (Ki = 0)

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        eta, nu, z = x[:, :n], x[:, n : 2 * n], x[:, 2 * n :]
        r = [np.broadcast_to(a, (2, n)) for a in ref_at(np.array([t]))]
        out = law(eta=eta, nu=nu, z=z, eta_d=r[0], eta_d_dot=r[1], eta_d_ddot=r[2], **gains)
        eta_dot, nu_dot = plant(t, eta, nu, out[:, :n])
        return np.hstack([eta_dot, nu_dot, out[:, n:]])

    every = max(1, int(round(1.0 / dt)))
    tv, X = _rk4(rhs, _start(m, traj, 2), t_end, dt, every)
    err = _wrap(n, X[:, :, :n] - ref_at(tv)[0][None])
    keys = ("integral", "plain")
    norm = {k: np.linalg.norm(err[i], axis=1) for i, k in enumerate(keys)}
    last = tv >= tv[-1] - window
    bound = V = None
    beta_I = integral_rate(m, frame).beta_I
    if kind == "force":
        V = certified_norm(m, frame, tv, X[0, :, :n], X[0, :, n : 2 * n], X[0, :, 2 * n :], w, traj)
        pi_min = float(np.linalg.eigvalsh((g.Pi + g.Pi.T) / 2)[0])
        bound = V[0] * np.exp(-beta_I * tv) / np.sqrt(pi_min)
    speed, rate = m.vessel.envelope
    lin = 2 if n == 3 else 3
    nu_i = X[0, :, n : 2 * n]
    return DisturbanceRun(
        kind=kind,
        frame=frame,
        t=tv,
        error={k: err[i] for i, k in enumerate(keys)},
        norm=norm,
        z={k: X[i, :, 2 * n :] for i, k in enumerate(keys)},
        nu={k: X[i, :, n : 2 * n] for i, k in enumerate(keys)},
        offset={k: float(norm[k][last].max()) for k in keys},
        final={k: float(norm[k][-1]) for k in keys},
        window=window,
        disturbance=np.asarray(disturbance, dtype=float),
        bound=bound,
        V=V,
        beta_I=beta_I,
        in_domain=bool(np.abs(nu_i[:, :lin]).max() <= speed and np.abs(nu_i[:, lin:]).max() <= rate),
    )


# ------------------------------------------------------------------ conditional integration through the allocator


def saturated_components(actuation: Actuation, tau_req: np.ndarray, tau_achieved: np.ndarray, saturated: np.ndarray) -> np.ndarray:
    """Per body component (N, n) bool: the allocator reports saturation and the achieved force differs from the request
    in that component by more than SATURATION_TOL of the largest attainable force or moment of the DOF (1 where none is)."""
    scale = np.array([max(abs(a), abs(b)) or 1.0 for a, b in actuation.authority()])
    return saturated[:, None] & (np.abs(tau_achieved - tau_req) > SATURATION_TOL * scale)


def frozen_components(J: np.ndarray, body_saturated: np.ndarray) -> np.ndarray:
    """The components of z in {n} (N, n) bool that a saturated body component feeds: j with J_ji != 0 for a saturated i
    (z_dot = J nu - v_r, and the integral's force -J^T Ki z reaches body component i through the same entries)."""
    feeds = np.abs(J) > 1e-12  # (N, j in {n}, i in {b})
    return np.any(feeds & body_saturated[:, None, :], axis=2)


def windup_initial_error(m: Model, actuation: Actuation, target: float = WINDUP_GAUGE) -> tuple[np.ndarray, float]:
    """The anti-windup scenario's initial error and its scale: the file's horizontal initial position error scaled up
    until the plain body-frame law, without thruster limits, asks at its peak for ``target`` times what the thrusters
    can give (derivations.thruster_sim.saturating_initial_error, over four time constants 1 / beta of that law)."""
    from .certificates import rates
    from .simulation import ClosedLoop

    body = ClosedLoop(m, m.functions["tau_body"], "body", m.vessel.gains)
    traj = scenario(m.vessel.simulation, m.dof)
    horizon = min(duration(m), 4.0 / rates(m).body)
    return saturating_initial_error(body, actuation, traj, np.array(m.vessel.simulation.initial_error), horizon=horizon, dt=step_size(m), target=target)


@dataclass
class AntiWindupRun:
    """The integral law of one frame through the allocator and the thrusters, under the constant force w, without and
    with conditional integration (keys "free", "conditional"). ``t`` (T,); per key: ``norm`` |eta~|_2, ``z_error``
    |Ki (z - Ki^-1 w)|_2 = |Ki z - w|_2 (N and N m together: the integral's force error), ``saturated`` (T,) the
    allocator's flag, ``frozen`` (T, n) the frozen components of z; ``peak_z_error`` the largest |Ki z - w|_2,
    ``settling`` the time after which |eta~|_2 stays below SETTLED (inf if it does not), ``final`` |eta~(T)|_2."""

    frame: str
    t: np.ndarray
    norm: dict[str, np.ndarray]
    z_error: dict[str, np.ndarray]
    saturated: dict[str, np.ndarray]
    frozen: dict[str, np.ndarray]
    peak_z_error: dict[str, float]
    settling: dict[str, float]
    final: dict[str, float]
    disturbance: np.ndarray
    initial_error: np.ndarray
    fully_actuated: bool


def run_anti_windup(
    m: Model,
    actuation: Actuation,
    allocate: Allocator,
    initial_error: np.ndarray,
    frame: str = "body",
    force_share: float = FORCE_SHARE,
    t_end: float | None = None,
    dt: float | None = None,
) -> AntiWindupRun:
    """The integral law of ``frame`` through ``allocate`` (``allocate(tau) -> (u_cmd, tau_achieved, saturated)``, batch)
    and first-order thrusters (u_i_dot = (u_cmd_i - u_i) / T_i, none for a thruster without a time constant), under the
    constant force w in {n} (``force_share`` of the largest steady force, :func:`reference_force`), from the reference's
    start plus ``initial_error`` at rest with idle thrusters and z = 0; once with z_dot as the law gives it, once with
    conditional integration (:func:`frozen_components` of :func:`saturated_components` set to zero)."""
    n, g = m.dof, m.vessel.gains
    if actuation.dof != n:
        raise ValueError(f"the actuation has {actuation.dof} DOF, the model {n}")
    traj = scenario(m.vessel.simulation, n)
    t_end = duration(m) if t_end is None else t_end
    dt = step_size(m) if dt is None else dt
    ref_at = traj.evaluator("numpy")
    w = reference_force(m, traj, float(m.vessel.simulation.period), force_share)
    plant = inertial_force(m, w)
    law = Law(integral_controllers(m)[frame])
    J_fn = m.functions["J"].numeric("numpy")
    Ki = integral_gain(g)
    gains = {k: np.broadcast_to(np.asarray(v).reshape(1, -1), (2, n * n)) for k, v in (("Lambda", g.Lambda), ("Pi", g.Pi), ("Kd", g.Kd), ("Ki", Ki))}
    B = actuation.numeric()["B"]
    lagged = np.array([tc is not None for tc in actuation.time_constants], dtype=bool)
    T_lag = np.array([tc for tc in actuation.time_constants if tc is not None], dtype=float)
    condition = np.array([False, True])  # run 0 without, run 1 with conditional integration

    def evaluate(t: float, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        eta, nu, z, u_lag = x[:, :n], x[:, n : 2 * n], x[:, 2 * n : 3 * n], x[:, 3 * n :]
        r = [np.broadcast_to(a, (2, n)) for a in ref_at(np.array([t]))]
        out = law(eta=eta, nu=nu, z=z, eta_d=r[0], eta_d_dot=r[1], eta_d_ddot=r[2], **gains)
        tau_req, z_dot = out[:, :n], out[:, n:].copy()
        u_cmd, achieved, saturated = allocate(tau_req)
        u_cmd, achieved, saturated = np.asarray(u_cmd, dtype=float), np.asarray(achieved, dtype=float), np.asarray(saturated, dtype=bool)
        frozen = frozen_components(J_fn(eta), saturated_components(actuation, tau_req, achieved, saturated))
        z_dot[condition[:, None] & frozen] = 0.0
        u = u_cmd.copy()
        u[:, lagged] = u_lag
        eta_dot, nu_dot = plant(t, eta, nu, u @ B.T)
        d_lag = (u_cmd[:, lagged] - u_lag) / T_lag
        return np.hstack([eta_dot, nu_dot, z_dot, d_lag]), saturated, frozen & condition[:, None]

    x = np.hstack([_start(m, traj, 2), np.zeros((2, int(lagged.sum())))])
    x[:, :n] += np.asarray(initial_error, dtype=float) - np.array(m.vessel.simulation.initial_error)
    every = max(1, int(round(0.5 / dt)))
    tv, X = _rk4(lambda t, s: evaluate(t, s)[0], x, t_end, dt, every)
    sat = np.zeros((2, len(tv)), dtype=bool)
    frz = np.zeros((2, len(tv), n), dtype=bool)
    for k, t in enumerate(tv):
        _, sat[:, k], frz[:, k] = evaluate(float(t), X[:, k])
    err = _wrap(n, X[:, :, :n] - ref_at(tv)[0][None])
    keys = ("free", "conditional")
    norm = {key: np.linalg.norm(err[i], axis=1) for i, key in enumerate(keys)}
    z_err = {key: np.linalg.norm(X[i, :, 2 * n : 3 * n] @ Ki.T - w, axis=1) for i, key in enumerate(keys)}
    def settling(e: np.ndarray) -> float:
        above = np.flatnonzero(e >= SETTLED)
        return 0.0 if above.size == 0 else (float(tv[above[-1] + 1]) if above[-1] + 1 < len(tv) else float("inf"))

    return AntiWindupRun(
        frame=frame,
        t=tv,
        norm=norm,
        z_error=z_err,
        saturated={key: sat[i] for i, key in enumerate(keys)},
        frozen={key: frz[i] for i, key in enumerate(keys)},
        peak_z_error={key: float(z_err[key].max()) for key in keys},
        settling={key: settling(norm[key]) for key in keys},
        final={key: float(norm[key][-1]) for key in keys},
        disturbance=w,
        initial_error=np.asarray(initial_error, dtype=float),
        fully_actuated=actuation.fully_actuated,
    )


__all__ = [
    "AntiWindupRun",
    "CURRENT_SHARE",
    "DURATION",
    "DisturbanceRun",
    "FORCE_SHARE",
    "SETTLED",
    "WINDUP_GAUGE",
    "Law",
    "certified_norm",
    "current_vector",
    "duration",
    "frozen_components",
    "reference_force",
    "reference_speed",
    "run_anti_windup",
    "run_disturbance",
    "saturated_components",
    "step_size",
    "windup_initial_error",
]
