"""High-precision reference values of the model functions, and the seeded points they are taken at.

The reference is the SymPy expression itself, evaluated step by step (each step
lambdified with ``modules="mpmath"``; SymPy's CSE, the one lambdify runs with
``cse=True``, keeps the 6-DOF evaluation fast and is exact; it is memoised in
:func:`derivations.numeric.cse`, so the identity catalog's NumPy evaluation of the
same expressions computes it once) under ``mpmath.workdps(DPS)``, at inputs that are
exactly representable. It shares nothing with the code generators (their
scheduling, constant folding, power hoisting, printers, templates), so comparing
a backend with it checks the whole pipeline.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Mapping, Sequence

import mpmath
import numpy as np
import sympy as sp
from marine_ph.derivations import Model
from marine_ph.derivations import reproducible as rp
from marine_ph.derivations.function import Function
from marine_ph.derivations.integral import integral_gain
from marine_ph.derivations.numeric import _Memo, lambdified

#: Working precision of the reference, in decimal digits.
DPS = 40
#: Pitch range of the seeded points (deg): |theta| < 80 deg.
MAX_PITCH_DEG = 80.0

_cache: dict[int, tuple[Function, Callable[..., list[mpmath.mpf]]]] = {}
#: The mpmath function of each expression list over its arguments: the steps that many functions share
#: (p_b = J^T p, nu = M^-1 p_b, ...) are compiled once.
_compiled = _Memo()


def _mp_lambdify(args: list[sp.Symbol], exprs: list[sp.Expr]) -> Callable[..., list]:
    """The mpmath function of ``exprs``: lambdify's code with its CSE (both memoised; derivations.numeric.lambdified)."""
    return _compiled.get_or((tuple(args), tuple(exprs)), lambda: lambdified(args, exprs, "mpmath"))


def mp_evaluator(fn: Function) -> Callable[[Mapping[str, Sequence[float]]], list[mpmath.mpf]]:
    """f(inputs by name) -> output entries (row-major) as mpmath numbers at :data:`DPS` digits."""
    key = id(fn)
    if key in _cache and _cache[key][0] is fn:
        return _cache[key][1]
    groups = [syms for _, syms in fn.inputs]
    step_fns = []
    for syms, exprs in fn.steps:
        step_fns.append(_mp_lambdify([s for g in groups for s in g], list(exprs)))
        groups = groups + [syms]
    out_fn = _mp_lambdify([s for g in groups for s in g], list(fn.output))
    names = [name for name, _ in fn.inputs]

    def evaluate(inputs: Mapping[str, Sequence[float]]) -> list[mpmath.mpf]:
        with mpmath.workdps(DPS):
            values = [mpmath.mpf(float(v)) for name in names for v in inputs[name]]
            for f in step_fns:
                values.extend(mpmath.mpf(v) for v in f(*values))
            return [mpmath.mpf(v) for v in out_fn(*values)]

    _cache[key] = (fn, evaluate)
    return evaluate


def seed_for(vessel: str, purpose: str) -> int:
    """A seed that depends only on the vessel name and a purpose string (not on hash randomisation)."""
    return zlib.crc32(f"{vessel}/{purpose}".encode())


def sample_points(model: Model, count: int, seed: int) -> list[dict[str, list[float]]]:
    """``count`` seeded points: every input the API uses, physically scaled, as lists of doubles.

    Angles are drawn wide (the heading beyond +-pi, so the controllers' ssa wraps), pitch
    within +-80 deg; momenta are M nu and J^-T M nu for a sampled nu, forces M a; gains are
    the vessel's defaults plus a full (non-diagonal) perturbation (Ki too: its default when the vessel file
    has none); the integrator state z within +-3 m and +-1.5 rad. Every value is a float32
    number (exactly a double too), so one reference serves both precisions.
    """
    n = model.dof
    rng = np.random.default_rng(seed)
    integral_rng = np.random.default_rng([seed, 1])
    M = np.array(model.M.tolist(), dtype=float)
    J_inv = model.functions["J_inv"].numeric()
    angle = [i for i in range(n) if (n == 3 and i == 2) or (n == 6 and i >= 3)]
    vel_scale = np.array([1.5 if i not in angle else 0.6 for i in range(n)])
    points = []
    for _ in range(count):
        eta = rng.uniform(-20.0, 20.0, n)
        for i in angle:
            eta[i] = rng.uniform(-2 * np.pi, 2 * np.pi)
        if n == 6:
            eta[3] = rng.uniform(-np.pi, np.pi)
            eta[4] = np.radians(rng.uniform(-MAX_PITCH_DEG, MAX_PITCH_DEG))
        nu = rng.uniform(-1.0, 1.0, n) * vel_scale
        eta_dot = rng.uniform(-1.0, 1.0, n) * vel_scale
        nu_p = rng.uniform(-1.0, 1.0, n) * vel_scale
        p_b = rp.matmul(M, nu_p)
        p = rp.matmul(J_inv(eta[None, :])[0].T, p_b)
        tau = rp.matmul(M, rng.uniform(-0.5, 0.5, n))
        eta_d = eta + rng.uniform(-3.0, 3.0, n)
        for i in angle:
            eta_d[i] = eta[i] + rng.uniform(-4.0, 4.0)
        point = {
            "eta": eta,
            "nu": nu,
            "eta_dot": eta_dot,
            "p": p,
            "p_b": p_b,
            "tau": tau,
            "eta_d": eta_d,
            "eta_d_dot": rng.uniform(-1.0, 1.0, n) * vel_scale,
            "eta_d_ddot": rng.uniform(-0.3, 0.3, n) * vel_scale,
        }
        for key in ("Lambda", "Pi", "Kd"):
            base = np.asarray(getattr(model.vessel.gains, key), dtype=float).reshape(n, n)
            scale = float(np.mean(np.abs(np.diag(base))))
            point[key] = (base + 0.1 * scale * rng.uniform(-1.0, 1.0, (n, n))).reshape(-1)
        # the integral laws' z and Ki from a stream of their own, so the other inputs are those drawn without them
        point["z"] = integral_rng.uniform(-3.0, 3.0, n) * np.where(np.isin(np.arange(n), angle), 0.5, 1.0)
        base = integral_gain(model.vessel.gains).reshape(n, n)
        scale = float(np.mean(np.abs(np.diag(base))))
        point["Ki"] = (base + 0.1 * scale * integral_rng.uniform(-1.0, 1.0, (n, n))).reshape(-1)
        # float32-representable, so the double and the float code see the same inputs as the reference
        points.append({k: [float(np.float32(x)) for x in v] for k, v in point.items()})
    return points


def reference(fn: Function, point: Mapping[str, Sequence[float]]) -> list[mpmath.mpf]:
    """The output of ``fn`` at ``point`` (only the inputs ``fn`` takes are read)."""
    return mp_evaluator(fn)(point)
