"""Which inputs of a generated program provably carry a NaN or an infinity into an output.

The generated C tests its n outputs for finiteness on the fast path instead of every input (docs/codegen.md,
"Argument checks"). That is sound for an input element x only if every evaluation in which x is NaN or
infinite ends with a non-finite output, whatever the other inputs are. This module proves it per input
element, from the program as the printers print it (codegen.printing), with the IEEE 754 rules below; an
input element that it cannot prove is checked explicitly on the fast path.

An expression e *carries* x when x non-finite implies e non-finite, for all values (finite or not) of the
other symbols:

- a sum carries what any of its terms carries: inf + finite = inf, inf - inf = NaN, NaN + y = NaN;
- a product carries what any factor of its numerator carries: inf * 0 = NaN, inf * y = +-inf for y != 0,
  NaN * y = NaN; a denominator carries nothing (1/inf = 0);
- x**k for an integer k >= 1 (printed as a product), sqrt(x) (sqrt(inf) = inf, sqrt(-inf) = NaN) and
  pow(x, c) for a constant c > 0 (pow(+-inf, c) is +-inf or +inf, pow(NaN, c) = NaN) carry what x carries;
  negative exponents carry nothing (pow(inf, -1) = 0);
- sin, cos, tan (NaN at +-inf and NaN), fabs and floor (+-inf to inf, NaN to NaN) carry what their
  argument carries (the C backend's inline sine and cosine, codegen/sincos.py, hands NaN and +-inf to libm's
  sin and cos); every other function (exp: exp(-inf) = 0) carries nothing;
- a constant carries nothing; a symbol assigned earlier in the program carries what its expression carries;
- an assignment of the double-word block (codegen.extended) carries what its plain value carries: the
  routines evaluate every product and sum of that value, and a double-word product or sum with a NaN or an
  infinity in it is NaN or infinite (its error term is inf - inf or NaN).

The compiler may not break these rules: the generated headers refuse -ffast-math, and without it C99
(with FP_CONTRACT off or on: a fused multiply-add keeps the rules) preserves NaN and infinity semantics
(no x * 0 -> 0, no x - x -> 0).
"""

from __future__ import annotations

import sympy as sp

#: SymPy function classes (by name) whose printed libm call maps NaN and +-inf to a non-finite value.
CARRYING_FUNCTIONS: frozenset[str] = frozenset({"sin", "cos", "tan", "Abs", "floor"})


def carried(expr: sp.Expr, known: dict[sp.Symbol, frozenset[sp.Symbol]]) -> frozenset[sp.Symbol]:
    """The input symbols that ``expr`` carries; ``known`` gives what each symbol carries (an input: itself)."""
    if not expr.free_symbols:
        return frozenset()
    if expr.is_Symbol:
        return known.get(expr, frozenset())
    if expr.is_Add:
        return frozenset().union(*(carried(a, known) for a in expr.args))
    if expr.is_Mul:
        out: frozenset[sp.Symbol] = frozenset()
        for f in expr.args:
            if f.is_Pow and f.exp.is_Number and f.exp.is_negative:
                continue  # printed in the denominator
            out |= carried(f, known)
        return out
    if expr.is_Pow:
        exp = expr.exp
        if exp.is_Number and exp.is_positive:
            return carried(expr.base, known)
        return frozenset()
    if type(expr).__name__ == "Extended":  # the double-word block (codegen.extended): every term is evaluated
        return carried(expr.args[0], known)
    if isinstance(expr, sp.Function) and type(expr).__name__ in CARRYING_FUNCTIONS:
        return frozenset().union(*(carried(a, known) for a in expr.args))
    return frozenset()


def carried_inputs(
    inputs: list[sp.Symbol], body: tuple[tuple[sp.Symbol, sp.Expr], ...], outputs: tuple[sp.Expr, ...]
) -> frozenset[sp.Symbol]:
    """The input symbols that some output provably carries, through the straight-line ``body``."""
    known: dict[sp.Symbol, frozenset[sp.Symbol]] = {s: frozenset({s}) for s in inputs}
    for sym, expr in body:
        known[sym] = carried(expr, known)
    out: frozenset[sp.Symbol] = frozenset()
    for e in outputs:
        out |= carried(e, known)
    return out & frozenset(inputs)
