"""The proof behind the cheap argument checks (codegen.propagation): which inputs carry a NaN or an infinity into
an output, the IEEE 754 rule of every node checked against the arithmetic itself, the laws' fast path free of
input scans, and the test program catching a function whose explicit check is missing."""

from __future__ import annotations

import itertools
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.backends.c.config import stems
from marine_ph.codegen.propagation import carried, carried_inputs

from tests.conftest import require_tool
from tests.test_codegen_support import GENERATED, VESSELS, run

x, y = sp.symbols("x y", real=True)
KNOWN = {x: frozenset({x}), y: frozenset({y})}
BAD = (math.nan, math.inf, -math.inf)
#: finite values for the other operand: zero, signs, tiny and huge magnitudes
OTHER = (0.0, -0.0, 1.0, -2.5, 1e-300, 1e300)

CASES = [
    (x + y, {x, y}),
    (x - 3 * y, {x, y}),
    (x * y, {x, y}),
    (x / y, {x}),
    (1 / x, set()),
    (x**2, {x}),
    (x**-2, set()),
    (sp.sqrt(x), {x}),
    (1 / sp.sqrt(x), set()),
    (sp.Pow(x, sp.Rational(3, 2)), {x}),
    (sp.sin(x), {x}),
    (sp.cos(x) * y, {x, y}),
    (sp.tan(x), {x}),
    (sp.Abs(x), {x}),
    (sp.floor(x), {x}),
    (sp.exp(x), set()),
    (sp.Max(x, y), set()),
    (sp.Piecewise((x, y > 0), (1, True)), set()),
]


def _value(expr: sp.Expr, xv: float, yv: float) -> float:
    """``expr`` at (x, y) in IEEE double, node by node as the printers emit it (math module, no simplification)."""
    f = sp.lambdify((x, y), expr, modules=[{"Abs": abs, "floor": math.floor}, "math"])
    with np.errstate(all="ignore"):
        try:
            return float(f(np.float64(xv), np.float64(yv)))
        except (OverflowError, ValueError, ZeroDivisionError):
            return math.nan  # math raises where IEEE gives inf or NaN: non-finite either way


@pytest.mark.parametrize(("expr", "expected"), CASES, ids=[str(c[0]) for c in CASES])
def test_each_rule_is_the_ieee_arithmetic(expr: sp.Expr, expected: set) -> None:
    """carried() gives the stated set; every symbol it claims turns a non-finite value into a non-finite result for
    every finite or non-finite other operand, and every symbol it does not claim has a counterexample (so no rule
    is weaker than it need be either)."""
    got = carried(expr, KNOWN)
    assert got == frozenset(expected)
    for sym in (x, y):
        if sym not in expr.free_symbols:
            continue
        other = OTHER + BAD
        results = [
            _value(expr, bad if sym == x else o, o if sym == x else bad) for bad, o in itertools.product(BAD, other)
        ]
        if sym in got:
            assert all(not math.isfinite(r) for r in results), f"{expr}: {sym} claimed but a result is finite"
        else:
            assert any(math.isfinite(r) for r in results) or isinstance(expr, (sp.Max, sp.Piecewise)), (
                f"{expr}: {sym} never gives a finite result; the rule could claim it"
            )


def test_a_chain_through_the_program_is_followed() -> None:
    t0, t1 = sp.symbols("t0 t1", real=True)
    body = ((t0, sp.sin(x) * 2), (t1, 1 / y))
    assert carried_inputs([x, y], body, (t0 + t1,)) == frozenset({x})
    assert carried_inputs([x, y], body, (t0 * y,)) == frozenset({x, y})
    assert carried_inputs([x, y], body, (sp.Integer(0),)) == frozenset()


def _fast_path(source: str, vessel: str, fn: str) -> str:
    start = source.index(f"int {vessel}_{fn}(")
    return source[start : source.index("\n}\n", start)]


@pytest.mark.parametrize("vessel", VESSELS)
def test_the_laws_scan_only_the_pose_on_the_fast_path(vessel: str) -> None:
    """Every input element of tau_body and tau_inertial reaches an output, so their fast path tests the pose eta
    (n elements, before the arithmetic) and the n outputs: the 4n + 3n^2 other inputs only on the slow path."""
    for precision in ("double", "float"):
        stem = stems(vessel, precision)[0]
        src = (GENERATED / vessel / "c" / f"{stem}.c").read_text()
        n = 6 if "const double eta[6]" in src or "const float eta[6]" in src else 3
        for fn in ("tau_body", "tau_inertial"):
            body = _fast_path(src, stem, fn)
            scans = [line.strip() for line in body.splitlines() if "_finite_(" in line]
            fast = [line for line in scans if not line.startswith("return ")]
            assert fast == [f"if (!{stem}_finite_(eta, {n}u)) {{", f"if (!{stem}_finite_(res, {n}u)) {{"], f"{stem}_{fn}: {fast}"


def test_the_test_program_catches_a_missing_explicit_check(tmp_path: Path) -> None:
    """Planted defect: delete the explicit check before the arithmetic (J ignores x, y of eta, which no output carries):
    the test program must report the NaN input it then accepts."""
    require_tool("gcc")
    vessel = "open_frame_uuv"
    src_dir = GENERATED / vessel / "c"
    for path in src_dir.iterdir():
        if path.suffix in (".c", ".h"):
            shutil.copy(path, tmp_path / path.name)
    lean = tmp_path / f"{vessel}.c"
    text = lean.read_text()
    fn = _fast_path(text, vessel, "J")
    check = re.search(r"    /\* the pose and the input elements that no output carries.*?\n    if \(.*?\n    \}\n", fn, flags=re.S)
    assert check, "J has no explicit check to remove"
    lean.write_text(text.replace(fn, fn.replace(check.group(0), "")))
    sources = [f"{s}.c" for p in ("double", "float") for s in stems(vessel, p)]
    run(["gcc", "-std=c99", "-O1", "-o", "t", f"test_{vessel}.c", *sources, "-lm"], cwd=tmp_path)
    proc = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True)
    assert proc.returncode == 1 and "FAIL J" in proc.stdout and "NaN input" in proc.stdout, proc.stdout
