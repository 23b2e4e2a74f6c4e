"""What the CasADi and SymForce peers share: the angles of eta, and the translation of a vessel file's
damping entries (SymPy expressions of numbers, velocities, + * ** and abs) into the peer's own symbols.
SymPy only, so that the SymForce peer can import it from its own venv."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy

#: Which entries of eta are angles (wrapped to [-pi, pi) in the tracking error).
ANGLES = {3: (2,), 6: (3, 4, 5)}


def translate(expr: sympy.Expr, symbol: Callable[[sympy.Symbol], Any], number: Callable[[float], Any], absolute: Callable[[Any], Any], peer: str) -> Any:
    """``expr`` rebuilt with the peer's symbols (``symbol``), constants (``number``) and absolute value."""
    if expr.is_Number:
        return number(float(expr))
    if expr.is_Symbol:
        return symbol(expr)
    args = [translate(a, symbol, number, absolute, peer) for a in expr.args]
    if expr.is_Add or expr.is_Mul:
        out = args[0]
        for a in args[1:]:
            out = out + a if expr.is_Add else out * a
        return out
    if expr.is_Pow:
        return args[0] ** args[1]
    if isinstance(expr, sympy.Abs):
        return absolute(args[0])
    raise ValueError(f"damping entry not supported by the {peer} peer: {expr}")
