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
sums that many lists share. A memoised result is the one a fresh call returns,
so the evaluation, and every number computed from it, is unchanged.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable, Sequence
from typing import TypeVar

import numpy as np
import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import MpmathPrinter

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


class _MpmathPrinter(_OrderedTerms, MpmathPrinter):
    pass


def lambdify_printer(modules: str) -> NumPyPrinter | MpmathPrinter:
    """The printer ``sympy.lambdify(..., modules=modules)`` makes for "numpy" or "mpmath" (the same class
    and settings, so the same code), with the order of each sum's terms memoised across calls."""
    kind = {"numpy": _NumPyPrinter, "mpmath": _MpmathPrinter}[modules]
    return kind({"fully_qualified_modules": False, "inline": True, "allow_unknown_functions": True, "user_functions": {}})


def cse(exprs: Sequence[sp.Expr]) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """``sympy.cse(exprs, list=False)`` for a list of expressions, memoised on the expressions.

    It has the signature lambdify expects of its ``cse`` argument, and returns what
    ``lambdify(..., cse=True)`` computes itself, so ``lambdify(args, exprs, cse=cse)`` prints the same code.
    """
    key = tuple(exprs)
    replacements, reduced = _CSE.get_or(key, lambda: sp.cse(list(key), list=False))
    return list(replacements), list(reduced)


def _compile(mat: sp.Matrix, flat_args: list[sp.Symbol]) -> Callable[..., list]:
    key = (mat.shape, tuple(mat), tuple(flat_args))
    # no implemented functions to look up; no docstring (it would print every small expression once more)
    return _COMPILED.get_or(
        key,
        lambda: sp.lambdify(flat_args, list(mat), modules="numpy", printer=lambdify_printer("numpy"), cse=cse, use_imps=False, docstring_limit=0),
    )


def vectorize(expr: sp.Matrix | sp.Expr, args: Sequence[sp.Matrix]) -> Callable[..., np.ndarray]:
    """Return f(*arrays) -> (N, rows, cols) for ``expr`` over argument groups.

    Each argument group is a column of symbols; the caller passes one array of
    shape (N, len(group)) per group. Scalars give shape (N, 1, 1).
    """
    mat = sp.Matrix([[expr]]) if not isinstance(expr, sp.MatrixBase) else sp.Matrix(expr)
    rows, cols = mat.shape
    flat_args = [s for group in args for s in group]
    fn = _compile(mat, flat_args)

    def evaluate(*arrays: np.ndarray) -> np.ndarray:
        columns = [a[:, i] for a in arrays for i in range(a.shape[1])]
        n = arrays[0].shape[0]
        values = fn(*columns)
        out = np.empty((n, rows * cols))
        for k, val in enumerate(values):
            out[:, k] = np.broadcast_to(np.asarray(val, dtype=float), (n,))
        return out.reshape(n, rows, cols)

    return evaluate
