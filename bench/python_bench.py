"""Python side by side: the generated NumPy module, sympy.lambdify (cse=True) and CasADi Function calls.

Per-point call time: one call on one point (vectors (n,), gains (n, n)), cycling over 16 seeded
points, median over rounds; ours also on the same points as batches of one (the vectorised path).
Batch throughput: one call on N points at once (ours and lambdify on (N, n) arrays, gains shared;
CasADi through ``Function.map(N)``, serial, on (n, N) columns, its DM result converted to NumPy).
The lambdify peer is SymPy's own route from the same expressions: each function with its steps
substituted (``Function.flat``), ``lambdify(modules="numpy", cse=True)``.
"""

from __future__ import annotations

import importlib.util
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

import casadi as ca
import numpy as np
import sympy as sp
from marine_ph.codegen.reference import sample_points
from marine_ph.derivations import Model

from bench.casadi_peer import FUNCTIONS

ROOT = Path(__file__).resolve().parent.parent
LAW_INPUTS = ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd")
INPUTS = {"M_eta": ("eta",), "f_body": ("eta", "p_b", "tau"), "tau_body": LAW_INPUTS, "tau_inertial": LAW_INPUTS}
GAINS = ("Lambda", "Pi", "Kd")
PEERS = ("ours", "lambdify", "casadi")


def generated_module(name: str, generated: Path = ROOT / "generated") -> ModuleType:
    path = generated / name / "python" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"bench_gen_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def point_args(fn: str, point: dict[str, list[float]], n: int) -> list[np.ndarray]:
    return [np.array(point[k]).reshape(n, n) if k in GAINS else np.array(point[k]) for k in INPUTS[fn]]


def lambdified(model: Model, fn: str) -> Callable[..., list]:
    """SymPy's lambdify of the function with its steps substituted; arguments are the scalar input symbols."""
    f = model.functions[fn]
    args = [s for _, syms in f.inputs for s in syms]
    return sp.lambdify(args, list(f.flat()), modules="numpy", cse=True)


def _median_time(call: Callable[[int], object], count: int, rounds: int) -> float:
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        for k in range(count):
            call(k)
        times.append((time.perf_counter() - t0) / count)
    return statistics.median(times)


class PythonPeers:
    """The three Python implementations of one vessel's benchmarked functions."""

    def __init__(self, model: Model, module: ModuleType, casadi_fns: dict[str, ca.Function], points: int = 16):
        self.model, self.mod, self.cas = model, module, casadi_fns
        self.n = model.dof
        self.lam = {fn: lambdified(model, fn) for fn in FUNCTIONS}
        self.points = sample_points(model, points, 20261213)

    def outputs(self, fn: str, point: dict[str, list[float]]) -> dict[str, np.ndarray]:
        """Each peer's output at one point, flattened row-major."""
        args = point_args(fn, point, self.n)
        flat = [x for a in args for x in np.asarray(a).reshape(-1)]
        return {
            "ours": np.asarray(getattr(self.mod, fn)(*args), dtype=float).reshape(-1),
            "lambdify": np.array(self.lam[fn](*flat), dtype=float).reshape(-1),
            "casadi": np.asarray(self.cas[fn](*args), dtype=float).reshape(-1),  # DM -> its (rows, cols) matrix
        }

    def per_point(self, fn: str, count: int, rounds: int) -> dict[str, float]:
        """Seconds per single-point call, median over ``rounds`` of ``count`` calls; ``ours_batch1``: the generated module on the
        same points given as batches of one (every argument with a batch axis of length 1: the vectorised path)."""
        args = [point_args(fn, p, self.n) for p in self.points]
        flats = [[float(x) for a in a_ for x in np.asarray(a).reshape(-1)] for a_ in args]
        batch1 = [[a[np.newaxis] for a in a_] for a_ in args]
        ours, lam, cas, m = getattr(self.mod, fn), self.lam[fn], self.cas[fn], len(args)
        return {
            "ours": _median_time(lambda k: ours(*args[k % m]), count, rounds),
            "lambdify": _median_time(lambda k: lam(*flats[k % m]), count, rounds),
            "casadi": _median_time(lambda k: cas(*args[k % m]), count, rounds),
            "ours_batch1": _median_time(lambda k: ours(*batch1[k % m]), count, rounds),
        }

    def batch(self, fn: str, size: int, rounds: int) -> dict[str, float]:
        """Points per second for one call on ``size`` points, best of ``rounds``; checks the peers agree on the batch."""
        rng = np.random.default_rng(7)
        pick = rng.integers(0, len(self.points), size)
        n = self.n
        vecs = {k: np.array([p[k] for p in self.points])[pick] for k in INPUTS[fn] if k not in GAINS}
        gains = {k: np.array(self.points[0][k]).reshape(n, n) for k in INPUTS[fn] if k in GAINS}
        ours_args = [vecs[k] if k in vecs else gains[k] for k in INPUTS[fn]]
        lam_args = self._lambdify_order(fn, vecs, gains)
        cas_args = [vecs[k].T.copy() if k in vecs else gains[k] for k in INPUTS[fn]]
        mapped = self.cas[fn].map(size)
        rows, cols = self.cas[fn].size1_out(0), self.cas[fn].size2_out(0)
        ours_fn, lam = getattr(self.mod, fn), self.lam[fn]

        def run_ours() -> np.ndarray:
            return np.asarray(ours_fn(*ours_args)).reshape(size, -1)

        def run_lambdify() -> np.ndarray:
            return np.stack(np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in lam(*lam_args)], np.empty(size)), axis=-1)[:, :-1]

        def run_casadi() -> np.ndarray:
            out = np.asarray(mapped(*cas_args))  # (rows, cols * size): point k's block is columns k*cols ... (k+1)*cols-1
            return out.reshape(rows, size, cols).transpose(1, 0, 2).reshape(size, -1)

        results, rates = {}, {}
        for name, run in (("ours", run_ours), ("lambdify", run_lambdify), ("casadi", run_casadi)):
            best = float("inf")
            for _ in range(rounds):
                t0 = time.perf_counter()
                results[name] = run()
                best = min(best, time.perf_counter() - t0)
            rates[name] = size / best
        scale = np.max(np.abs(results["ours"]))
        for name in ("lambdify", "casadi"):
            err = np.max(np.abs(results[name] - results["ours"])) / scale
            if not err <= 1e-10:
                raise AssertionError(f"{fn}: the {name} batch differs from ours by {err:.3g} (relative)")
        return rates

    def _lambdify_order(self, fn: str, vecs: dict[str, np.ndarray], gains: dict[str, np.ndarray]) -> list:
        n, out = self.n, []
        for k in INPUTS[fn]:
            if k in vecs:
                out += [vecs[k][:, i] for i in range(n)]
            else:
                out += [float(gains[k][i, j]) for i in range(n) for j in range(n)]
        return out
