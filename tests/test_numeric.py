"""derivations.numeric's lambdify printer, which memoises the order of each sum's terms across calls, prints the
code of SymPy's own lambdify printer (NumPy and mpmath), character for character, fresh and from its memo."""

from __future__ import annotations

import inspect

import pytest
import sympy as sp
from marine_ph.derivations import numeric
from marine_ph.derivations.numeric import cse, lambdify_printer

from .conftest import model


def _source(args: list[sp.Symbol], exprs: list[sp.Expr], modules: str, printer: object | None) -> str:
    extra = {} if printer is None else {"printer": printer}
    return inspect.getsource(sp.lambdify(args, exprs, modules=modules, cse=cse, use_imps=False, docstring_limit=0, **extra))


def _lists(craft: str) -> list[tuple[list[sp.Symbol], list[sp.Expr]]]:
    """The expression lists the catalog and the 40-digit reference lambdify: each step and output of every model function."""
    out = []
    for fn in model(craft).functions.values():
        groups = [s for _, syms in fn.inputs for s in syms]
        for syms, exprs in fn.steps:
            out.append((list(groups), list(exprs)))
            groups += list(syms)
        out.append((groups, list(fn.output)))
    return out


@pytest.mark.parametrize("modules", ["numpy", "mpmath"])
def test_the_memoised_printer_prints_lambdifys_code(modules: str) -> None:
    lists = _lists("open_frame_uuv") + _lists("rexrov")[-12:]
    numeric._TERMS.clear()
    for args, exprs in lists:
        theirs = _source(args, exprs, modules, None)
        assert _source(args, exprs, modules, lambdify_printer(modules)) == theirs  # fresh
        assert _source(args, exprs, modules, lambdify_printer(modules)) == theirs  # every sum from the memo
    assert len(numeric._TERMS) > 100


def test_a_wrong_memo_shows() -> None:
    # the comparison above catches a memo that returns the terms in another order
    x, y, z = sp.symbols("x y z", real=True)
    exprs = [sp.sin(x) * y + 3 * x**2 / y - z]
    theirs = _source([x, y, z], exprs, "numpy", None)
    numeric._TERMS.clear()
    _source([x, y, z], exprs, "numpy", lambdify_printer("numpy"))
    for key in list(numeric._TERMS):
        numeric._TERMS[key] = tuple(reversed(numeric._TERMS[key]))
    try:
        assert _source([x, y, z], exprs, "numpy", lambdify_printer("numpy")) != theirs
    finally:
        numeric._TERMS.clear()
