"""Vectorised numerical evaluation of SymPy matrices, for the identity checks.

This is evaluation of expressions the derivations built themselves (never of
text from a vessel file), with NumPy, over a batch of points at once.

Compiling is the expensive part (SymPy's ``cse`` over the expressions, then
printing and ``exec``), so both are memoised: :func:`cse` keeps the common
subexpressions of an expression list, for every ``lambdify(..., cse=...)`` of
the same expressions (the NumPy evaluation here and the mpmath reference of
the code generator), and :func:`vectorize` keeps the compiled function of an
expression over argument symbols. The printer (:func:`lambdify_printer`) keeps
the order of each sum's terms, which SymPy's printers sort on every call, for the
sums that many lists share. :func:`lambdified` puts lambdify's function together
from that printer's text without lambdify's checks for what these lists never hold
(arguments to rename, unevaluated substitutions). A memoised result is the one a
fresh call returns, and the code is lambdify's, so the evaluation, and every number
computed from it, is unchanged.
"""

from __future__ import annotations

import keyword
import linecache
import weakref
from collections import OrderedDict
from collections.abc import Callable, Hashable, Sequence
from typing import Any, TypeVar

import numpy as np
import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter

from . import reproducible

V = TypeVar("V")

#: Entries kept by each memo (least recently used dropped first): far above one craft's needs.
MEMO_SIZE = 512


class _Memo(OrderedDict):
    """A small least-recently-used memo."""

    def get_or(self, key: Hashable, make: Callable[[], V]) -> V:
        if key in self:
            self.move_to_end(key)
            return self[key]
        value = make()
        self[key] = value
        while len(self) > MEMO_SIZE:
            self.popitem(last=False)
        return value


_CSE = _Memo()
_COMPILED = _Memo()
#: The ordered terms of a sum, as SymPy's printers order them (Expr.as_ordered_terms), per sum.
_TERMS = _Memo()
#: Entries kept by :data:`_TERMS`: the sums of one craft's expression lists, printed again and again.
TERMS_MEMO_SIZE = 50_000


class _OrderedTerms:
    """The order of a sum's terms that the printer would compute (``Expr.as_ordered_terms``), memoised per
    sum: lambdify prints the same reduced sums in many expression lists, and sorting their terms is a
    good part of the printing. A memoised order is the one a fresh call returns, so the code is the same."""

    def _as_ordered_terms(self, expr: sp.Expr, order: str | None = None) -> list[sp.Expr]:
        if (order or self.order) is not None:
            return super()._as_ordered_terms(expr, order)  # type: ignore[misc]
        if expr in _TERMS:
            _TERMS.move_to_end(expr)
            return list(_TERMS[expr])
        terms = tuple(expr.as_ordered_terms())
        _TERMS[expr] = terms
        while len(_TERMS) > TERMS_MEMO_SIZE:
            _TERMS.popitem(last=False)
        return list(terms)


class _NumPyPrinter(_OrderedTerms, NumPyPrinter):
    pass


class _ReproduciblePrinter(_NumPyPrinter):
    """NumPy's printer, with integer powers as :func:`derivations.reproducible.ipow` (products in a fixed order)
    and other non-half powers as :func:`derivations.reproducible.power`: NumPy's ``**`` goes to a ``pow`` whose last
    bits follow the CPU's vector units."""

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        base, exp = expr.base, expr.exp
        if exp.is_Integer or (exp.is_Float and float(exp).is_integer()):
            k = int(exp)
            if k == 1:
                return self._print(base)
            return f"ipow({self._print(base)}, {k})"
        if exp.is_Rational and exp.q == 2:
            return f"ipow(sqrt({self._print(base)}), {int(exp.p)})"
        if exp.is_number:
            return f"rpower({self._print(base)}, {self._print(sp.Float(exp, 30))})"
        return super()._print_Pow(expr, rational=rational)


class _MpmathPrinter(_OrderedTerms, MpmathPrinter):
    pass


#: The flavours of evaluation: "reproducible" (NumPy arrays, the arithmetic of :mod:`derivations.reproducible`, for
#: every number that is printed), "numpy" (NumPy's own functions: faster, for simulations) and "mpmath".
FLAVOURS = ("reproducible", "numpy", "mpmath")


def lambdify_printer(modules: str) -> NumPyPrinter | MpmathPrinter:
    """The printer ``sympy.lambdify(..., modules=modules)`` makes for "numpy" or "mpmath" (the same class
    and settings, so the same code), with the order of each sum's terms memoised across calls; for
    "reproducible", NumPy's with the powers of :class:`_ReproduciblePrinter`."""
    kind = {"reproducible": _ReproduciblePrinter, "numpy": _NumPyPrinter, "mpmath": _MpmathPrinter}[modules]
    return kind({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True, "user_functions": {}})


def cse(exprs: Sequence[sp.Expr]) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """``sympy.cse(exprs, list=False)`` for a list of expressions, memoised on the expressions.

    It has the signature lambdify expects of its ``cse`` argument, and returns what
    ``lambdify(..., cse=True)`` computes itself, so ``lambdify(args, exprs, cse=cse)`` prints the same code.
    """
    key = tuple(exprs)
    replacements, reduced = _CSE.get_or(key, lambda: sp.cse(list(key), list=False))
    return list(replacements), list(reduced)


#: lambdify's namespace of each flavour ("numpy", "mpmath"), as it builds it for a function of no expression; for
#: "reproducible", NumPy's with the elementary functions of :mod:`derivations.reproducible` (the same bits everywhere).
_NAMESPACES: dict[str, dict[str, Any]] = {}
#: The names the NumPy printer's code calls that :mod:`derivations.reproducible` provides.
REPRODUCIBLE_NUMPY: dict[str, Any] = {
    "sin": reproducible.sin,
    "cos": reproducible.cos,
    "tan": reproducible.tan,
    "exp": reproducible.exp,
    "ipow": reproducible.ipow,
    "rpower": reproducible.power,
}
#: Functions put together by :func:`lambdified` (their source is kept for tracebacks and ``inspect``, as lambdify does).
_count = 0


def _plain_name(arg: object) -> bool:
    """A symbol that lambdify passes as it is: not a Dummy, with a name that is a Python identifier."""
    return isinstance(arg, sp.Symbol) and not isinstance(arg, sp.Dummy) and arg.name.isidentifier() and not keyword.iskeyword(arg.name)


def lambdified(args: Sequence[sp.Symbol], exprs: Sequence[sp.Expr], modules: str) -> Callable[..., list]:
    """``sympy.lambdify(args, exprs, modules=modules, printer=lambdify_printer(modules), cse=cse, use_imps=False,
    docstring_limit=0)`` for a list of expressions over plain symbols: the same code, character for character
    (tests/test_numeric.py), in the same namespace, put together here from the printer's text of each common
    subexpression and output. It skips the parts of lambdify that find nothing in such lists, which cost more than
    the printing for small lists: sorting the arguments to look for names to replace, and the search for
    unevaluated substitutions (``Subs``). Anything else (a Dummy or a name that is not an identifier among the
    arguments, a ``Subs`` among the outputs) goes to lambdify itself."""
    global _count
    exprs = list(exprs)
    replacements, reduced = cse(exprs)
    if not all(_plain_name(a) for a in args) or any(isinstance(e, sp.Basic) and e.has(sp.Subs) for e in reduced):
        mods = [REPRODUCIBLE_NUMPY, "numpy"] if modules == "reproducible" else modules
        return sp.lambdify(list(args), exprs, modules=mods, printer=lambdify_printer(modules), cse=cse, use_imps=False, docstring_limit=0)
    printer = lambdify_printer(modules)
    lines = [f"def _lambdifygenerated({', '.join(a.name for a in args)}):"]
    lines += [f"    {printer.doprint(sym)} = {printer.doprint(e)}" for sym, e in replacements]
    out = "[" + ", ".join(printer.doprint(e) for e in reduced) + "]"
    lines.append(f"    return {f'({out})' if chr(10) in out else out}")
    source = "\n".join(lines) + "\n"
    if modules not in _NAMESPACES:
        base = "numpy" if modules == "reproducible" else modules
        _NAMESPACES[modules] = dict(sp.lambdify([], [], modules=base, use_imps=False, docstring_limit=0).__globals__)
        if modules == "reproducible":
            _NAMESPACES[modules].update(REPRODUCIBLE_NUMPY)
    namespace = dict(_NAMESPACES[modules])
    for module, names in (printer.module_imports or {}).items():
        for name in names:
            if name not in namespace:
                exec(f"from {module} import {name}", {}, namespace)  # noqa: S102 - what lambdify runs for the printer's imports
    filename = f"<marine-ph lambdified {_count}>"
    _count += 1
    local: dict[str, Any] = {}
    exec(compile(source, filename, "exec"), namespace, local)  # noqa: S102 - code printed from the derivations' own expressions
    fn = local["_lambdifygenerated"]
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    weakref.finalize(fn, linecache.cache.pop, filename, None)
    return fn


def reproducible_lambdify(args: Any, exprs: Any) -> Callable[..., Any]:
    """``sympy.lambdify(args, exprs, modules="numpy")`` with this module's printer and namespace: integer powers and
    elementary functions from :mod:`derivations.reproducible`, so its values have the same bits on every machine."""
    return sp.lambdify(args, exprs, modules=[REPRODUCIBLE_NUMPY, "numpy"], printer=lambdify_printer("reproducible"))


def _compile(mat: sp.Matrix, flat_args: list[sp.Symbol], flavour: str) -> Callable[..., list]:
    key = (mat.shape, tuple(mat), tuple(flat_args), flavour)
    return _COMPILED.get_or(key, lambda: lambdified(flat_args, list(mat), flavour))


def vectorize(expr: sp.Matrix | sp.Expr, args: Sequence[sp.Matrix], flavour: str = "reproducible") -> Callable[..., np.ndarray]:
    """Return f(*arrays) -> (N, rows, cols) for ``expr`` over argument groups.

    Each argument group is a column of symbols; the caller passes one array of
    shape (N, len(group)) per group. Scalars give shape (N, 1, 1). ``flavour``: "reproducible" (the default: the
    same bits on every machine, for anything printed) or "numpy" (NumPy's own functions, for simulations).
    """
    if flavour not in ("reproducible", "numpy"):
        raise ValueError(f"vectorize: flavour {flavour!r} is not 'reproducible' or 'numpy'")
    mat = sp.Matrix([[expr]]) if not isinstance(expr, sp.MatrixBase) else sp.Matrix(expr)
    rows, cols = mat.shape
    flat_args = [s for group in args for s in group]
    fn = _compile(mat, flat_args, flavour)

    def evaluate(*arrays: np.ndarray) -> np.ndarray:
        columns = [a[:, i] for a in arrays for i in range(a.shape[1])]
        n = arrays[0].shape[0]
        values = fn(*columns)
        out = np.empty((n, rows * cols))
        for k, val in enumerate(values):
            out[:, k] = np.broadcast_to(np.asarray(val, dtype=float), (n,))
        return out.reshape(n, rows, cols)

    return evaluate
