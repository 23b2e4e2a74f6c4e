"""An independent construction of every shipped craft: the CasADi peer of bench/casadi_peer.py.

The peer is written from the vessel data and the corrected laws only (CasADi SX, its own
derivatives by ca.gradient and ca.jtimes), not from the SymPy derivation. For every shipped craft
it must agree with the generated NumPy module and the generated double C, for the model (M_eta,
f_body) and both laws, to 1e-12 relative at seeded states. A peer built from a craft whose mass
matrix differs by one part in 10^9 must not.
"""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.verify import CLibrary, compile_shared

from bench.casadi_peer import FUNCTIONS, build, call
from tests.conftest import VESSEL_NAMES, model, require_tool
from tests.test_codegen_support import GENERATED, python_module

TOLERANCE = 1e-12
POINTS = 12


def _points(name: str) -> list[dict[str, np.ndarray]]:
    m = model(name)
    n = m.dof
    rng = np.random.default_rng(sum(map(ord, name)))
    g = m.vessel.gains
    out = []
    for _ in range(POINTS):
        eta = rng.uniform(-1.5, 1.5, n)
        if n == 6:
            eta[4] = rng.uniform(-1.2, 1.2)
        out.append(
            {
                "eta": eta,
                "nu": rng.uniform(-1, 1, n),
                "p_b": rng.uniform(-1, 1, n) * np.diag(np.array(m.M.tolist(), dtype=float)),
                "tau": rng.uniform(-100, 100, n),
                "eta_d": eta + rng.uniform(-0.5, 0.5, n),
                "eta_d_dot": rng.uniform(-1, 1, n),
                "eta_d_ddot": rng.uniform(-0.5, 0.5, n),
                "Lambda": np.asarray(g.Lambda, dtype=float),
                "Pi": np.asarray(g.Pi, dtype=float),
                "Kd": np.asarray(g.Kd, dtype=float),
            }
        )
    return out


ARGS = {
    "M_eta": ("eta",),
    "f_body": ("eta", "p_b", "tau"),
    "tau_body": ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"),
    "tau_inertial": ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd"),
}


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(float(np.max(np.abs(b))), 1e-300))


@cache
def _peer(name: str) -> dict:
    return build(model(name).vessel)


@cache
def _c_library(name: str, folder: str) -> CLibrary:
    c = GENERATED / name / "c"
    sources = [str(p) for p in sorted(c.glob(f"{name}*.c")) if not p.name.startswith("test_") and "_f32" not in p.name]
    so = compile_shared(sources, str(Path(folder) / f"lib{name}_peer.so"), flags=("-O1",))
    return CLibrary(so, name, model(name).dof, "double")


@pytest.mark.parametrize("name", VESSEL_NAMES)
@pytest.mark.parametrize("fn", FUNCTIONS)
def test_generated_python_agrees_with_the_casadi_peer(name: str, fn: str) -> None:
    peer = _peer(name)[fn]
    py = getattr(python_module(name), fn)
    worst = 0.0
    for p in _points(name):
        args = [p[a] for a in ARGS[fn]]
        worst = max(worst, relative(np.asarray(py(*args), dtype=float).reshape(-1), call(peer, args)))
    assert worst <= TOLERANCE, f"{name} {fn}: generated Python and the CasADi peer differ by {worst:.3g} relative"


@pytest.mark.parametrize("name", VESSEL_NAMES)
@pytest.mark.parametrize("fn", FUNCTIONS)
def test_generated_c_agrees_with_the_casadi_peer(name: str, fn: str, tmp_path_factory: pytest.TempPathFactory) -> None:
    require_tool("gcc")
    lib = _c_library(name, str(tmp_path_factory.getbasetemp()))
    peer = _peer(name)[fn]
    n = model(name).dof
    size = {"M_eta": n * n, "f_body": 2 * n}.get(fn, n)
    worst = 0.0
    for p in _points(name):
        args = [p[a] for a in ARGS[fn]]
        rc, out = lib.call(fn, [(a, p[a]) for a in ARGS[fn]], size)
        assert rc == 0, f"{name}_{fn} returned {rc}"
        worst = max(worst, relative(np.asarray(out, dtype=float), call(peer, args)))
    assert worst <= TOLERANCE, f"{name} {fn}: generated C and the CasADi peer differ by {worst:.3g} relative"


@pytest.mark.parametrize("fn", FUNCTIONS)
def test_a_peer_of_a_slightly_different_craft_is_caught(fn: str) -> None:
    """Planted defect: M changed by one part in 10^9 gives a peer that the comparison rejects."""
    name = "rexrov"
    v = model(name).vessel
    changed = dataclasses.replace(v, M=v.M * sp.Rational(1_000_000_001, 1_000_000_000))
    peer = build(changed)[fn]
    py = getattr(python_module(name), fn)
    worst = max(relative(np.asarray(py(*[p[a] for a in ARGS[fn]]), dtype=float).reshape(-1), call(peer, [p[a] for a in ARGS[fn]])) for p in _points(name))
    assert worst > TOLERANCE, f"{fn}: a peer with M off by 1e-9 relative passed ({worst:.3g})"
