"""Closed-loop simulation: the body-frame plant (eq. pH-body) under either tracking controller.

The plant state is x = (eta, p_b). The controller is evaluated at every stage of
the integrator, so the simulated system is the continuous-time closed loop of
Corollaries 1 and 2. Integrators: fixed-step classical RK4, and SciPy's adaptive
DOP853. Everything is vectorised over a batch of initial conditions.

Reference trajectories are SymPy expressions in t, so eta_d_dot and eta_d_ddot are
exact derivatives, not finite differences.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .function import Function
from .kinematics import ANGLE_MASK
from .model import Model
from .numeric import reproducible_lambdify
from .vessel_types import Gains, SimulationSpec

t_sym = sp.Symbol("t", real=True)


@dataclass(frozen=True)
class Trajectory:
    """A reference eta_d(t) with exact first and second derivatives."""

    name: str
    title: str
    eta_d: sp.Matrix

    def evaluator(self, flavour: str = "reproducible") -> Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """(eta_d, eta_d_dot, eta_d_ddot) at an array of times; ``flavour`` "reproducible" (the default: the same
        bits on every machine) or "numpy" (NumPy's sine and cosine, for simulations)."""
        d1 = self.eta_d.diff(t_sym)
        d2 = d1.diff(t_sym)
        if flavour == "numpy":
            fns = [sp.lambdify(t_sym, list(e), modules="numpy") for e in (self.eta_d, d1, d2)]
        else:
            fns = [reproducible_lambdify(t_sym, list(e)) for e in (self.eta_d, d1, d2)]

        def evaluate(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            t = np.atleast_1d(np.asarray(t, dtype=float))
            out = []
            for fn in fns:
                cols = [np.broadcast_to(np.asarray(c, dtype=float), t.shape) for c in fn(t)]
                out.append(np.stack(cols, axis=-1))
            return out[0], out[1], out[2]

        return evaluate


def _pose(n: int, x: sp.Expr, y: sp.Expr, psi: sp.Expr, z: sp.Expr = sp.S.Zero) -> sp.Matrix:
    if n == 3:
        return sp.Matrix([x, y, psi])
    return sp.Matrix([x, y, z, 0, 0, psi])


def straight_line(n: int, speed: float, heading: float, depth: float = 0.0) -> Trajectory:
    """Constant course and heading: x = U t cos(psi0), y = U t sin(psi0)."""
    U, h = sp.nsimplify(speed), sp.nsimplify(heading)
    return Trajectory("line", f"straight line, {speed:g} m/s", _pose(n, U * t_sym * sp.cos(h), U * t_sym * sp.sin(h), h, sp.nsimplify(depth)))


def circle(n: int, radius: float, period: float, depth: float = 0.0, depth_amplitude: float = 0.0) -> Trajectory:
    """A circle with the heading along the tangent, turning through 2 pi every period."""
    R, w = sp.nsimplify(radius), 2 * sp.pi / sp.nsimplify(period)
    z = sp.nsimplify(depth) + sp.nsimplify(depth_amplitude) * sp.sin(w * t_sym)
    return Trajectory("circle", f"circle, R = {radius:g} m, period {period:g} s", _pose(n, R * sp.sin(w * t_sym), R * (1 - sp.cos(w * t_sym)), w * t_sym, z))


def lemniscate(n: int, size: float, period: float, depth: float = 0.0) -> Trajectory:
    """Lemniscate of Gerono, x = a sin(w t), y = (a/2) sin(2 w t), heading along the tangent.

    The heading atan2(y_dot, x_dot) is reported in (-pi, pi]; the controllers wrap the error.
    """
    a, w = sp.nsimplify(size), 2 * sp.pi / sp.nsimplify(period)
    x, y = a * sp.sin(w * t_sym), a / 2 * sp.sin(2 * w * t_sym)
    psi = sp.atan2(y.diff(t_sym), x.diff(t_sym))
    return Trajectory("lemniscate", f"lemniscate, {size:g} m, period {period:g} s", _pose(n, x, y, psi, sp.nsimplify(depth)))


def scenario(spec: SimulationSpec, n: int) -> Trajectory:
    """The reference trajectory a vessel file's ``simulation`` entry asks for."""
    if spec.trajectory == "line":
        return straight_line(n, spec.speed, 0.0, spec.depth)
    if spec.trajectory == "lemniscate":
        return lemniscate(n, spec.size, spec.period, spec.depth)
    return circle(n, spec.size, spec.period, spec.depth)


def duration_for(rate: float, decades: float = 6.0, margin: float = 1.25) -> float:
    """Time for the certified envelope e^(-rate t) to fall by ``decades`` decades, with a margin."""
    return float(np.ceil(margin * decades * np.log(10.0) / rate / 10.0) * 10.0)


@dataclass
class Run:
    """One simulated batch: times (T,), and arrays (N, T, n) per quantity; V is the certified error norm (N, T)."""

    t: np.ndarray
    eta: np.ndarray
    nu: np.ndarray
    tau: np.ndarray
    eta_d: np.ndarray
    error: np.ndarray
    V: np.ndarray


def gains_batch(gains: Gains, count: int) -> list[np.ndarray]:
    return [np.broadcast_to(getattr(gains, k).reshape(1, -1), (count, gains.Lambda.size)).copy() for k in ("Lambda", "Pi", "Kd")]


class ClosedLoop:
    """Plant f_body with a controller Function (tau_body or tau_inertial, or a printed variant)."""

    def __init__(self, model: Model, controller: Function, frame: str, gains: Gains):
        self.model = model
        self.n = model.dof
        self.M = np.array(model.M.tolist(), dtype=float)
        self.M_inv = np.linalg.inv(self.M)
        self.f_body = model.functions["f_body"].numeric("numpy")
        self.J = model.functions["J"].numeric("numpy")
        self.M_eta = model.functions["M_eta"].numeric("numpy")
        self.tau_fn = controller.numeric("numpy")
        self.frame = frame
        self.gains = gains
        self.angles = np.array(ANGLE_MASK[self.n])

    def tau(self, eta: np.ndarray, nu: np.ndarray, ref: tuple[np.ndarray, ...], gains: list[np.ndarray]) -> np.ndarray:
        return self.tau_fn(eta, nu, *ref, *gains)[:, :, 0]

    def rhs(self, x: np.ndarray, ref: tuple[np.ndarray, ...], gains: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        n = self.n
        eta, p_b = x[:, :n], x[:, n:]
        nu = p_b @ self.M_inv.T
        tau = self.tau(eta, nu, ref, gains)
        return self.f_body(eta, p_b, tau)[:, :, 0], tau

    def wrapped(self, d: np.ndarray) -> np.ndarray:
        out = d.copy()
        out[..., self.angles] = (out[..., self.angles] + np.pi) % (2 * np.pi) - np.pi
        return out

    def certified_norm(self, eta: np.ndarray, nu: np.ndarray, ref: tuple[np.ndarray, ...]) -> np.ndarray:
        """V = sqrt(eta~^T Pi eta~ + sigma^T Pi_p sigma): the norm of the differential storage function (eq. design-dLCF-sigma).

        Body frame: sigma^T M^-1 sigma = (nu - nu_r)^T M (nu - nu_r), nu_r = J^-1 (eta_d_dot - Lambda eta~).
        Inertial frame: sigma^T M_eta^-1 sigma = (eta_dot - v_r)^T M_eta (eta_dot - v_r), v_r = eta_d_dot - Lambda eta~.
        """
        eta_d, eta_d_dot, _ = ref
        e = self.wrapped(eta - eta_d)
        Lam, Pi = self.gains.Lambda, self.gains.Pi
        v_ref = eta_d_dot - e @ Lam.T
        J = self.J(eta)
        if self.frame == "body":
            nu_r = np.linalg.solve(J, v_ref[:, :, None])[:, :, 0]
            s = nu - nu_r
            kinetic = np.einsum("ni,ij,nj->n", s, self.M, s)
        else:
            s = np.einsum("nij,nj->ni", J, nu) - v_ref
            kinetic = np.einsum("ni,nij,nj->n", s, self.M_eta(eta), s)
        return np.sqrt(np.einsum("ni,ij,nj->n", e, Pi, e) + kinetic)


def simulate(
    loop: ClosedLoop,
    trajectory: Trajectory,
    eta0: np.ndarray,
    nu0: np.ndarray,
    t_end: float,
    dt: float = 0.01,
    method: str = "rk4",
    every: int = 10,
    progress: Callable[[float], None] | None = None,
) -> Run:
    """Integrate the closed loop from a batch of initial states (N, n) to t_end.

    ``method`` is "rk4" (fixed step dt) or "dop853" (adaptive, rtol 1e-10, output every dt*every).
    """
    ref_at = trajectory.evaluator("numpy")
    count, n = eta0.shape
    gains = gains_batch(loop.gains, count)
    x = np.hstack([eta0, nu0 @ loop.M.T])
    steps = int(round(t_end / dt))
    t_out = np.arange(0, steps + 1, every) * dt

    def reference(t: float) -> tuple[np.ndarray, ...]:
        return tuple(np.broadcast_to(r, (count, n)) for r in ref_at(np.array([t])))

    states = []
    if method == "rk4":
        for k in range(steps + 1):
            t = k * dt
            if k % every == 0:
                states.append(x.copy())
                if progress is not None:
                    progress(t)
            if k == steps:
                break
            r0, rh, r1 = reference(t), reference(t + dt / 2), reference(t + dt)
            k1, _ = loop.rhs(x, r0, gains)
            k2, _ = loop.rhs(x + dt / 2 * k1, rh, gains)
            k3, _ = loop.rhs(x + dt / 2 * k2, rh, gains)
            k4, _ = loop.rhs(x + dt * k3, r1, gains)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    elif method == "dop853":

        def f(t: float, y: np.ndarray) -> np.ndarray:
            if progress is not None:
                progress(t)
            return loop.rhs(y.reshape(count, 2 * n), reference(t), gains)[0].ravel()

        from scipy.integrate import solve_ivp  # here, not at import: the code generator never integrates

        sol = solve_ivp(f, (0.0, t_out[-1]), x.ravel(), method="DOP853", t_eval=t_out, rtol=1e-10, atol=1e-12)
        if not sol.success:
            raise RuntimeError(f"integration failed: {sol.message}")
        states = [sol.y[:, i].reshape(count, 2 * n) for i in range(sol.y.shape[1])]
    else:
        raise ValueError(f"unknown method {method!r}: use 'rk4' or 'dop853'")

    X = np.stack(states, axis=1)  # (N, T, 2n)
    eta = X[:, :, :n]
    nu = X[:, :, n:] @ loop.M_inv.T
    eta_d, eta_d_dot, eta_d_ddot = ref_at(t_out)
    T = len(t_out)
    tau = np.empty_like(eta)
    V = np.empty((count, T))
    for i in range(T):
        ref = tuple(np.broadcast_to(r[i], (count, n)) for r in (eta_d, eta_d_dot, eta_d_ddot))
        tau[:, i] = loop.tau(eta[:, i], nu[:, i], ref, gains)
        V[:, i] = loop.certified_norm(eta[:, i], nu[:, i], ref)
    error = loop.wrapped(eta - eta_d[None])
    return Run(t=t_out, eta=eta, nu=nu, tau=tau, eta_d=np.broadcast_to(eta_d, eta.shape).copy(), error=error, V=V)
