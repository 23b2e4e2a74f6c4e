"""Closed loop: a tracking run at 1 kHz of one craft, with the generated C (through ctypes) and with the generated Python.

The controller tau_body runs every step (dt = 1 ms, zero-order hold); the plant f_body (body pH
model, state eta, p_b) is integrated with classical RK4 over the step. The reference is a circle
of radius 10 m whose heading turns once a minute; the craft starts 2 m, -2 m, 1 rad off it, at rest.
Both loops run the same Python integrator; only the calls differ: the C ones go to the double
library compiled with gcc -O2 into a shared object in a temporary folder.
"""

from __future__ import annotations

import ctypes
import math
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
from marine_ph.codegen.verify import compile_shared

from bench.python_bench import generated_module

ROOT = Path(__file__).resolve().parent.parent
DT = 1e-3
RADIUS, PERIOD = 10.0, 60.0


def reference(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """eta_d, eta_d_dot, eta_d_ddot of the 3-DOF circle at time t (m, rad; NED)."""
    w = 2 * math.pi / PERIOD
    s, c = math.sin(w * t), math.cos(w * t)
    return (
        np.array([RADIUS * s, RADIUS * (1 - c), w * t]),
        np.array([RADIUS * w * c, RADIUS * w * s, w]),
        np.array([-RADIUS * w * w * s, RADIUS * w * w * c, 0.0]),
    )


class CLaws:
    """tau_body and f_body of the generated double C library, called through ctypes on fixed buffers."""

    def __init__(self, name: str, n: int, tmp: Path, generated: Path = ROOT / "generated"):
        so = compile_shared([str(generated / name / "c" / f"{name}.c")], str(tmp / f"lib{name}_loop.so"), flags=("-O2",))
        lib = ctypes.CDLL(so)
        self.n = n
        dp = ctypes.POINTER(ctypes.c_double)

        class Gains(ctypes.Structure):
            _fields_ = [("Lambda", ctypes.c_double * (n * n)), ("Pi", ctypes.c_double * (n * n)), ("Kd", ctypes.c_double * (n * n))]

        self.gains = Gains()
        self.buf = {k: np.zeros(n) for k in ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "p_b", "tau", "tau_out")}
        self.f_out = np.zeros(2 * n)
        self.ptr = {k: v.ctypes.data_as(dp) for k, v in self.buf.items()}
        self.f_ptr = self.f_out.ctypes.data_as(dp)
        self._tau, self._f = lib[f"{name}_tau_body"], lib[f"{name}_f_body"]
        self._tau.restype = self._f.restype = ctypes.c_int
        self._gp = ctypes.byref(self.gains)

    def set_gains(self, Lambda: np.ndarray, Pi: np.ndarray, Kd: np.ndarray) -> None:
        for field, value in (("Lambda", Lambda), ("Pi", Pi), ("Kd", Kd)):
            getattr(self.gains, field)[:] = [float(x) for x in np.asarray(value).reshape(-1)]

    def tau(self, eta: np.ndarray, nu: np.ndarray, eta_d: np.ndarray, eta_d_dot: np.ndarray, eta_d_ddot: np.ndarray) -> np.ndarray:
        b, p = self.buf, self.ptr
        b["eta"][:], b["nu"][:], b["eta_d"][:], b["eta_d_dot"][:], b["eta_d_ddot"][:] = eta, nu, eta_d, eta_d_dot, eta_d_ddot
        rc = self._tau(p["eta"], p["nu"], p["eta_d"], p["eta_d_dot"], p["eta_d_ddot"], self._gp, p["tau_out"])
        if rc != 0:
            raise RuntimeError(f"tau_body returned {rc}")
        return b["tau_out"].copy()

    def f(self, eta: np.ndarray, p_b: np.ndarray, tau: np.ndarray) -> np.ndarray:
        b, p = self.buf, self.ptr
        b["eta"][:], b["p_b"][:], b["tau"][:] = eta, p_b, tau
        rc = self._f(p["eta"], p["p_b"], p["tau"], self.f_ptr)
        if rc != 0:
            raise RuntimeError(f"f_body returned {rc}")
        return self.f_out.copy()


def simulate(
    tau_fn: Callable[..., np.ndarray], f_fn: Callable[..., np.ndarray], M_inv: np.ndarray, seconds: float, initial_error: np.ndarray
) -> tuple[np.ndarray, float]:
    """Run the loop; returns (final state [eta; p_b], wall seconds)."""
    n = M_inv.shape[0]
    eta_d, _, _ = reference(0.0)
    x = np.concatenate([eta_d + initial_error, np.zeros(n)])
    steps = int(round(seconds / DT))
    t0 = time.perf_counter()
    for k in range(steps):
        eta, p_b = x[:n], x[n:]
        tau = tau_fn(eta, M_inv @ p_b, *reference(k * DT))
        k1 = f_fn(eta, p_b, tau)
        y = x + 0.5 * DT * k1
        k2 = f_fn(y[:n], y[n:], tau)
        y = x + 0.5 * DT * k2
        k3 = f_fn(y[:n], y[n:], tau)
        y = x + DT * k3
        k4 = f_fn(y[:n], y[n:], tau)
        x = x + (DT / 6.0) * (k1 + 2 * k2 + 2 * k3 + k4)
    return x, time.perf_counter() - t0


def run(name: str, seconds: float, tmp: Path) -> dict[str, float]:
    """Both loops for ``seconds`` of simulated time: wall time, per-step time and their agreement."""
    mod = generated_module(name)
    n = mod.DEFAULT_GAINS["Lambda"].shape[0]
    M_inv = np.linalg.inv(np.asarray(mod.mass_matrix()))
    g = mod.DEFAULT_GAINS
    err0 = np.array([2.0, -2.0, 1.0] + [0.0] * (n - 3))
    c = CLaws(name, n, tmp)
    c.set_gains(g["Lambda"], g["Pi"], g["Kd"])
    x_c, wall_c = simulate(c.tau, c.f, M_inv, seconds, err0)

    def py_tau(eta: np.ndarray, nu: np.ndarray, eta_d: np.ndarray, eta_d_dot: np.ndarray, eta_d_ddot: np.ndarray) -> np.ndarray:
        return mod.tau_body(eta, nu, eta_d, eta_d_dot, eta_d_ddot, g["Lambda"], g["Pi"], g["Kd"])

    x_p, wall_p = simulate(py_tau, mod.f_body, M_inv, seconds, err0)
    steps = int(round(seconds / DT))
    eta_d, _, _ = reference(steps * DT)
    return {
        "seconds": seconds,
        "steps": steps,
        "wall_c": wall_c,
        "wall_python": wall_p,
        "step_us_c": 1e6 * wall_c / steps,
        "step_us_python": 1e6 * wall_p / steps,
        "state_difference": float(np.max(np.abs(x_c - x_p)) / max(1.0, float(np.max(np.abs(x_p))))),
        "final_position_error": float(np.linalg.norm(x_c[:2] - eta_d[:2])),
    }
