"""Identifiers for the symbols of a program in Python-syntax backends (NumPy, CasADi)."""

from __future__ import annotations

import keyword

import sympy as sp

from ..program import Program

#: Names the generated code uses itself: modules, locals and the builtins and helpers the single-point path calls.
RESERVED = frozenset(set(keyword.kwlist) | {"np", "ca", "out", "n", "batched", "math", "point", "values", "abs", "float", "_floor", "_"})


def python_names(prog: Program, extra: set[str]) -> dict[sp.Symbol, str]:
    """Symbol -> identifier, avoiding keywords, the argument names and ``extra``."""
    reserved = set(RESERVED) | {i.name for i in prog.spec.inputs} | extra
    names: dict[sp.Symbol, str] = {}
    seen: set[str] = set()
    for sym, name in prog.names.items():
        ident = name
        while ident in reserved:
            ident += "_"
        if ident in seen:
            raise ValueError(f"{prog.spec.name}: two symbols map to the identifier {ident}")
        seen.add(ident)
        names[sym] = ident
    return names


def index_text(shape: tuple[int, ...], k: int) -> str:
    """The index of flat (row-major) entry k of an output of ``shape``, after the batch index."""
    if shape == ():
        return ""
    if len(shape) == 1:
        return f", {k}"
    return f", {k // shape[1]}, {k % shape[1]}"
