"""Seeded sample states at which the identity catalog evaluates a craft's functions.

:class:`Samples` draws ``SAMPLES`` random states (eta, nu, tau and the momenta they
give) with |theta| < 80 degrees and caches the compiled numeric form of each model
function; :class:`ControlSamples` adds the references, virtual states and variations
that the certificates of section IV need.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import sympy as sp

from . import reproducible as rp
from .certificates import parameter_values
from .kinematics import ANGLE_MASK
from .model import Model
from .numeric import vectorize

SAMPLES = 200
SEED = 20260613
THETA_MAX = np.deg2rad(80.0)
POSITION_RANGE = 100.0


class Samples:
    """Seeded random states of one craft, and cached numeric evaluation of its functions."""

    def __init__(self, model: Model, count: int = SAMPLES, seed: int = SEED):
        self.model = model
        self._fns: dict[str, Callable[..., np.ndarray]] = {}
        n = model.dof
        rng = np.random.default_rng(seed)
        eta = rng.uniform(-POSITION_RANGE, POSITION_RANGE, size=(count, n))
        angles = np.array(ANGLE_MASK[n])
        eta[:, angles] = rng.uniform(-np.pi, np.pi, size=(count, int(angles.sum())))
        if n == 6:
            eta[:, 4] = rng.uniform(-THETA_MAX, THETA_MAX, size=count)
        half = 3 if n == 6 else 2
        speed, rate = model.vessel.envelope
        scale = np.array([min(2.0, speed)] * half + [min(1.0, rate)] * (n - half))
        self.eta = eta
        self.nu = rng.uniform(-1.0, 1.0, size=(count, n)) * scale
        M = np.array(model.M.tolist(), dtype=float)
        self.M = M
        self.tau = rng.uniform(-1.0, 1.0, size=(count, n)) * np.diag(M)
        J = self.eval("J", self.eta)
        J_inv = self.eval("J_inv", self.eta)
        self.J, self.J_inv = J, J_inv
        self.eta_dot = rp.einsum("nij,nj->ni", J, self.nu)
        self.p_b = rp.matmul(self.nu, M.T)
        self.p = rp.einsum("nji,nj->ni", J_inv, self.p_b)  # J^-T p_b

    def eval(self, name: str, *args: np.ndarray) -> np.ndarray:
        """Evaluate the model function ``name`` at the given batch of arguments (cached compile)."""
        if name not in self._fns:
            self._fns[name] = self.model.functions[name].numeric()
        return self._fns[name](*args)

    @staticmethod
    def raw(expr: sp.Matrix, groups: list[sp.Matrix], *arrays: np.ndarray) -> np.ndarray:
        """Evaluate an expression over symbol groups at a batch of arguments."""
        return vectorize(expr, groups)(*arrays)


class ControlSamples:
    """Seeded references, virtual states and variations for the certificates (default gains)."""

    def __init__(self, s: Samples, seed: int = SEED + 1):
        m = s.model
        n = m.dof
        rng = np.random.default_rng(seed)
        N = len(s.eta)
        offset = rng.uniform(-5.0, 5.0, size=(N, n))
        angles = np.array(ANGLE_MASK[n])
        offset[:, angles] = rng.uniform(-3.0, 3.0, size=(N, int(angles.sum())))  # |raw error| < pi: ssa is the identity
        self.eta_d = s.eta - offset
        self.eta_d_dot = rng.uniform(-1.0, 1.0, size=(N, n))
        self.eta_d_ddot = rng.uniform(-0.5, 0.5, size=(N, n))
        self.ref = (self.eta_d, self.eta_d_dot, self.eta_d_ddot)
        g = m.vessel.gains
        self.gains = [np.broadcast_to(getattr(g, k).reshape(1, -1), (N, n * n)).copy() for k in ("Lambda", "Pi", "Kd")]
        self.e_v = rng.uniform(-1.0, 1.0, size=(N, n))
        self.s_v = rng.uniform(-1.0, 1.0, size=(N, n)) * np.diag(s.M)
        self.eta_v = self.eta_d + self.e_v
        self.p_v = rng.uniform(-1.0, 1.0, size=(N, n)) * np.diag(s.M)
        self.dx = rng.normal(size=(N, 2 * n))
        self.dw = rng.normal(size=(N, n))
        self.params = {f: parameter_values(m, f, s.eta, s.nu) for f in ("body", "inertial")}
        self.jacobians: dict[str, np.ndarray] = {}


def control_samples(s: Samples) -> ControlSamples:
    """The :class:`ControlSamples` of ``s``, drawn once and kept with it."""
    if not hasattr(s, "_control"):
        s._control = ControlSamples(s)  # type: ignore[attr-defined]
    return s._control  # type: ignore[attr-defined]
