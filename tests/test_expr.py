"""The whitelist expression parser: what it accepts, and what it refuses."""

from __future__ import annotations

import pytest
import sympy as sp
from marine_ph.derivations.expr import ExpressionError, parse_expression

u, v, r = sp.symbols("u v r", real=True)
NAMES = {"u": u, "v": v, "r": r}


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("95 + 268*abs(v)", 95 + 268 * sp.Abs(v)),
        ("-1.5e2*u**2", sp.Rational(-150) * u**2),
        ("(u + v) / 2", (u + v) / 2),
        ("2**-1 * r", r / 2),
        ("abs(u)*abs(v) - -r", sp.Abs(u) * sp.Abs(v) + r),
        (".5", sp.Rational(1, 2)),
        ("u**2**2", u**4),
    ],
)
def test_accepts(text: str, expected: sp.Expr) -> None:
    assert sp.simplify(parse_expression(text, NAMES) - expected) == 0


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("__import__('os')", "unexpected character"),
        ("os.system", "attribute"),
        ("u.__class__", "attribute"),
        ("exp(u)", "only function allowed is abs"),
        ("w + 1", "unknown symbol"),
        ("u ** 10000", "exponent"),
        ("u ** v", "exponents must be numbers"),
        ("u[0]", "unexpected character"),
        ("lambda: 1", "unexpected character"),
        ("(" * 100 + "u" + ")" * 100, "nested deeper"),
        ("1" * 3000, "longer than"),
        ("u +", "unexpected end"),
        ("u v", "after a complete expression"),
        ("1/0", "division by zero"),
        ("", "empty"),
    ],
)
def test_refuses(text: str, reason: str) -> None:
    with pytest.raises(ExpressionError, match=reason):
        parse_expression(text, NAMES)
