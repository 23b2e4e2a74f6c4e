"""The expression printer the backends share: infix arithmetic over a small, closed set of nodes.

Written for this toolchain (not SymPy's code printers) so that every backend
prints exactly the same arithmetic: constants folded to one literal per product
or sum (evaluated with mpmath at 40 digits, then correctly rounded to the target
precision), small integer powers as products (``x*x``, ``1.0/(x*x*x)``), square
roots as calls, subtraction instead of adding a negated term. An expression node
outside the supported set raises, so nothing is printed wrongly by accident.

A backend subclasses :class:`ExprPrinter` and supplies :meth:`literal` and the
function names.
"""

from __future__ import annotations

import abc
from collections.abc import Mapping
from functools import lru_cache

import mpmath
import sympy as sp
from mpmath import libmp

#: Largest |n| printed as a product for x**n; beyond that the pow function is called.
MAX_PRODUCT_POWER = 8

_PREC_ADD, _PREC_MUL, _PREC_UNARY, _PREC_ATOM = 1, 2, 3, 4


@lru_cache(maxsize=1 << 16)
def exact_value(c: sp.Expr) -> mpmath.mpf:
    """A constant SymPy expression (no free symbols) as a 40-digit mpmath number.

    Memoised: the printers of every backend and precision meet the same constants (tens of
    thousands of calls per 6-DOF craft), and ``sp.N`` at 40 digits is the costly part.
    """
    with mpmath.workdps(40):
        v = sp.N(c, 40)
        if not v.is_real or not v.is_finite:
            raise ValueError(f"constant {c} is not a finite real number")
        return mpmath.mpf(sp.Float(v, 40)._mpf_)


def round_to_bits(value: mpmath.mpf, bits: int) -> float:
    """``value`` rounded to nearest with a ``bits``-bit significand, as a Python float (exact)."""
    rounded = libmp.mpf_pos(value._mpf_, bits, libmp.round_nearest)
    return libmp.to_float(rounded, rnd=libmp.round_nearest)


class ExprPrinter(abc.ABC):
    """Print SymPy expressions over named symbols as infix code."""

    #: function name per SymPy class name
    functions: Mapping[str, str] = {}
    sqrt_name = "sqrt"
    pow_name = "pow"

    def __init__(self, names: Mapping[sp.Symbol, str]):
        self.names = names

    # -- to be provided by a backend
    @abc.abstractmethod
    def literal(self, value: mpmath.mpf) -> str:
        """The backend's literal for a constant (already folded and evaluated at 40 digits)."""

    def call(self, name: str, args: list[str]) -> str:
        return f"{name}({', '.join(args)})"

    # -- the printer
    def doprint(self, expr: sp.Expr) -> str:
        return self._print(sp.sympify(expr))[0]

    def _const(self, c: sp.Expr) -> tuple[str, int]:
        text = self.literal(exact_value(c))
        return (text, _PREC_UNARY) if text.startswith("-") else (text, _PREC_ATOM)

    def _wrap(self, item: tuple[str, int], prec: int) -> str:
        text, p = item
        return f"({text})" if p < prec else text

    def _print(self, e: sp.Expr) -> tuple[str, int]:
        if isinstance(e, Extended):  # a backend without double-word routines prints the plain value
            return self._print(e.args[0])
        if not e.free_symbols:
            return self._const(e)
        if e.is_Symbol:
            if e not in self.names:
                raise KeyError(f"symbol {e} has no name in this program")
            return self.names[e], _PREC_ATOM
        if e.is_Add:
            return self._print_add(e)
        if e.is_Mul:
            return self._print_mul(e)
        if e.is_Pow:
            return self._print_pow(e)
        if isinstance(e, sp.Function) and type(e).__name__ in self.functions:
            args = [self._print(a)[0] for a in e.args]
            return self.call(self.functions[type(e).__name__], args), _PREC_ATOM
        raise TypeError(f"cannot print {type(e).__name__}: {e}")

    def _print_add(self, e: sp.Add) -> tuple[str, int]:
        const = [a for a in e.args if not a.free_symbols]
        terms = [a for a in e.args if a.free_symbols]
        parts: list[str] = []
        for k, t in enumerate(terms):
            coeff, rest = t.as_coeff_Mul()
            negative = coeff.is_negative
            body = self._print(-t if negative else t)
            if k == 0:
                parts.append("-" + self._wrap(body, _PREC_MUL) if negative else body[0])
            else:
                parts.append((" - " + self._wrap(body, _PREC_MUL)) if negative else (" + " + body[0]))
        if const:
            c = sp.Add(*const)
            value = exact_value(c)
            if value < 0:
                parts.append(" - " + self._const(-c)[0])
            elif value > 0:
                parts.append(" + " + self._const(c)[0])
        return "".join(parts), _PREC_ADD

    def _print_mul(self, e: sp.Mul) -> tuple[str, int]:
        const = [a for a in e.args if not a.free_symbols]
        factors = [a for a in e.args if a.free_symbols]
        num: list[sp.Expr] = []
        den: list[sp.Expr] = []
        for f in factors:
            if f.is_Pow and f.exp.is_Number and f.exp.is_negative:
                den.append(sp.Pow(f.base, -f.exp, evaluate=False) if f.exp != -1 else f.base)
            else:
                num.append(f)
        c = sp.Mul(*const) if const else sp.Integer(1)
        sign = ""
        if c.is_number and exact_value(c) < 0:
            sign, c = "-", -c
        if not num and not den:
            raise AssertionError("constant product reached _print_mul")
        parts: list[str] = []
        if c != 1:
            parts.append(self._const(c)[0])
        parts.extend(self._wrap(self._print(f), _PREC_MUL) for f in num)
        text = "*".join(parts)
        if den:
            dtext = "*".join(self._wrap(self._print(f), _PREC_MUL) for f in den)
            if not text:
                text = self.literal(mpmath.mpf(1))
            text = f"{text}/{dtext}" if len(den) == 1 and self._print(den[0])[1] == _PREC_ATOM else f"{text}/({dtext})"
        if sign:
            return sign + text, _PREC_UNARY
        return text, _PREC_MUL

    def _print_pow(self, e: sp.Pow) -> tuple[str, int]:
        base, exp = e.base, e.exp
        if exp.is_Integer:
            n = int(exp)
            if 2 <= abs(n) <= MAX_PRODUCT_POWER:
                b = self._wrap(self._print(base), _PREC_ATOM)
                prod = "*".join([b] * abs(n))
                if n > 0:
                    return prod, _PREC_MUL
                return f"{self.literal(mpmath.mpf(1))}/({prod})", _PREC_MUL
            if n == -1:
                return f"{self.literal(mpmath.mpf(1))}/{self._wrap(self._print(base), _PREC_ATOM)}", _PREC_MUL
        if exp == sp.Rational(1, 2):
            return self.call(self.sqrt_name, [self._print(base)[0]]), _PREC_ATOM
        if exp == sp.Rational(-1, 2):
            return f"{self.literal(mpmath.mpf(1))}/{self.call(self.sqrt_name, [self._print(base)[0]])}", _PREC_MUL
        return self.call(self.pow_name, [self._print(base)[0], self._print(exp)[0]]), _PREC_ATOM


class Extended(sp.Function):
    """Marks a body assignment of the double-word block (codegen.extended): its value is its argument.

    The C and NumPy backends evaluate the block in double-word arithmetic and round it once; a printer
    that meets it elsewhere prints the argument (the CasADi backend). codegen.propagation treats it as its
    argument: a double-word sum or product of a NaN or an infinity is NaN or infinite.
    """


def count_ops(expr: sp.Expr) -> dict[str, int]:
    """Arithmetic of ``expr`` as :class:`ExprPrinter` prints it: add (and subtract), mul, div, call."""
    ops = {"add": 0, "mul": 0, "div": 0, "call": 0}

    def walk(e: sp.Expr) -> None:
        if not e.free_symbols or e.is_Symbol:
            return
        if e.is_Add:
            terms = [a for a in e.args if a.free_symbols]
            ops["add"] += len(terms) - 1 + (len(terms) < len(e.args))
            for a in terms:
                walk(-a if a.as_coeff_Mul()[0].is_negative else a)
            return
        if e.is_Mul:
            const = [a for a in e.args if not a.free_symbols]
            factors = [a for a in e.args if a.free_symbols]
            c = sp.Mul(*const) if const else sp.Integer(1)
            num = [f for f in factors if not (f.is_Pow and f.exp.is_Number and f.exp.is_negative)]
            den = [f for f in factors if f.is_Pow and f.exp.is_Number and f.exp.is_negative]
            ops["mul"] += max(len(num) + (abs(c) != 1) - 1, 0) + max(len(den) - 1, 0)
            ops["div"] += 1 if den else 0
            for f in num:
                walk(f)
            for f in den:
                walk(f.base if f.exp == -1 else sp.Pow(f.base, -f.exp, evaluate=False))
            return
        if e.is_Pow:
            if e.exp.is_Integer and 2 <= abs(int(e.exp)) <= MAX_PRODUCT_POWER:
                ops["mul"] += abs(int(e.exp)) - 1
                ops["div"] += int(e.exp) < 0
            elif e.exp == -1:
                ops["div"] += 1
            else:
                ops["call"] += 1
            walk(e.base)
            return
        ops["call"] += 1
        for a in e.args:
            walk(a)

    walk(expr)
    return ops
