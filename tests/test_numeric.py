"""derivations.numeric's lambdify printer, which memoises the order of each sum's terms across calls, prints the
code of SymPy's own lambdify printer (NumPy and mpmath), character for character, fresh and from its memo; and
derivations.numeric.lambdified, which puts that code together without lambdify, gives lambdify's function: the
same source and the same values, bit for bit."""

from __future__ import annotations

import inspect

import mpmath
import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations import numeric
from marine_ph.derivations.numeric import cse, lambdified, lambdify_printer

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


@pytest.mark.parametrize("modules", ["numpy", "mpmath"])
def test_lambdified_is_lambdifys_function(modules: str) -> None:
    lists = _lists("open_frame_uuv") + _lists("rexrov")[-12:]
    rng = np.random.default_rng(7)
    for args, exprs in lists:
        theirs = sp.lambdify(args, exprs, modules=modules, printer=lambdify_printer(modules), cse=cse, use_imps=False, docstring_limit=0)
        ours = lambdified(args, exprs, modules)
        assert inspect.getsource(ours) == inspect.getsource(theirs)
        assert ours.__globals__.keys() == theirs.__globals__.keys()
        point = [float(v) for v in rng.uniform(-1.0, 1.0, len(args))]
        if modules == "mpmath":
            with mpmath.workdps(40):
                assert [mpmath.mpf(v) for v in ours(*point)] == [mpmath.mpf(v) for v in theirs(*point)]
        else:
            columns = [np.full(3, v) for v in point]
            for a, b in zip(ours(*columns), theirs(*columns)):
                assert np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float))


def test_lambdified_leaves_arguments_to_rename_to_lambdify() -> None:
    # a Dummy argument, or a name that is not an identifier, is renamed by lambdify: lambdified gives lambdify's own function
    x, y = sp.symbols("x y", real=True)
    odd, dummy = sp.Symbol("not an identifier", real=True), sp.Dummy("d")
    for args in ([x, odd], [dummy, y]):
        exprs = [sp.sin(args[0]) * args[1] + args[0] ** 2]
        ours = lambdified(args, exprs, "numpy")
        assert "not an identifier" not in inspect.getsource(ours)
        assert float(ours(0.5, 2.0)[0]) == float(sp.lambdify(args, exprs, modules="numpy")(0.5, 2.0)[0])


def test_a_wrong_assembly_shows() -> None:
    # the comparison above catches code put together differently: here, the outputs in another order
    x, y = sp.symbols("x y", real=True)
    exprs = [x + y, x * y]
    theirs = inspect.getsource(sp.lambdify([x, y], exprs, modules="numpy", printer=lambdify_printer("numpy"), cse=cse, use_imps=False, docstring_limit=0))
    assert inspect.getsource(lambdified([x, y], exprs, "numpy")) == theirs
    assert inspect.getsource(lambdified([x, y], exprs[::-1], "numpy")) != theirs
