"""From a model function to a straight-line program: common subexpressions, steps, outputs.

:func:`build_program` runs ``sympy.cse`` once over every step and every output of
a function, so a subexpression shared between a step and an output (or between
two outputs) is computed once. The replacements are then scheduled lazily: a
temporary is emitted just before the first step or output that needs it, so a
temporary over a step's symbols always comes after that step. Dead assignments
are dropped, copies propagated, and the base of every small integer power is
made a variable (so printers can write ``t*t`` instead of ``pow``). Temporaries
are renumbered ``t0, t1, ...`` in emission order: the program, and so every
printed file, depends only on the expressions, not on hash order.

For a 6-DOF function defined through the Euler-angle chart, cos(theta) is the
named variable ``cth`` computed first (the singular-pitch check tests it), and
tan(theta) is written sin(theta)/cth.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .extended import Block, block
from .spec import FunctionSpec

#: The name of the cos(theta) variable of chart functions.
CTH = "cth"


@dataclass(frozen=True)
class Program:
    """Straight-line code for one function.

    ``body`` assigns each symbol once, in order, from inputs and earlier symbols;
    ``outputs`` (row-major) are expressions over the same. ``names`` maps every
    input and assigned symbol to its identifier; ``cth`` is the cos(theta)
    symbol when the function checks for a singular pitch, else None.
    """

    spec: FunctionSpec
    body: tuple[tuple[sp.Symbol, sp.Expr], ...]
    outputs: tuple[sp.Expr, ...]
    names: dict[sp.Symbol, str]
    cth: sp.Symbol | None
    used_inputs: frozenset[sp.Symbol]
    extended: Block | None = None  # the double-word block (codegen.extended), assigned right after cth


def _ordered_free(expr: sp.Expr, pool: set[sp.Symbol]) -> list[sp.Symbol]:
    return sorted((s for s in expr.free_symbols if s in pool), key=lambda s: s.name)


def build_program(spec: FunctionSpec, theta: sp.Symbol | None) -> Program:
    """CSE, schedule and clean up the steps and outputs of ``spec.function``."""
    fn = spec.function
    input_syms = [s for i in spec.inputs for s in i.symbols]
    taken = {s.name for s in input_syms} | {s.name for syms, _ in fn.steps for s in syms}
    if CTH in taken or any(name.startswith("t") and name[1:].isdigit() for name in taken):
        raise ValueError(f"{spec.name}: a symbol name clashes with a generated temporary")

    cth = sp.Symbol(CTH, real=True) if spec.chart and theta is not None else None
    pre: list[tuple[sp.Symbol, sp.Expr]] = []
    subs: dict[sp.Expr, sp.Expr] = {}
    if cth is not None:
        subs = {sp.tan(theta): sp.sin(theta) / cth, sp.cos(theta): cth}
        pre.append((cth, sp.cos(theta)))

    def prep(e: sp.Expr) -> sp.Expr:
        return e.xreplace(subs) if subs else e

    # p_b = J^T p and nu = M^-1 p_b: evaluated in double-word arithmetic by the backends, outside the CSE
    # (the rest of the function reads them as it reads the inputs)
    ext = block(spec)
    if ext is not None:
        pre.extend(ext.assignments())
    step_syms: list[sp.Symbol] = []
    exprs: list[sp.Expr] = []
    for syms, ex in fn.steps[(2 if ext.rotation else 1) if ext is not None else 0 :]:
        step_syms.extend(syms)
        exprs.extend(prep(e) for e in ex)
    n_steps = len(exprs)
    exprs.extend(prep(e) for e in fn.output)  # Matrix iteration is row-major

    gen = sp.numbered_symbols("_cse_", cls=sp.Symbol, real=True)
    replacements, reduced = sp.cse(exprs, symbols=gen, order="canonical")
    repl_index = {s: k for k, (s, _) in enumerate(replacements)}
    repl_expr = dict(replacements)
    temps = set(repl_index)

    body: list[tuple[sp.Symbol, sp.Expr]] = list(pre)
    emitted: set[sp.Symbol] = set()

    def need(expr: sp.Expr) -> None:
        todo = _ordered_free(expr, temps - emitted)
        closure: set[sp.Symbol] = set()
        while todo:
            s = todo.pop()
            if s in closure or s in emitted:
                continue
            closure.add(s)
            todo.extend(_ordered_free(repl_expr[s], temps - emitted))
        for s in sorted(closure, key=repl_index.__getitem__):
            body.append((s, repl_expr[s]))
            emitted.add(s)

    for sym, e in zip(step_syms, reduced[:n_steps]):
        need(e)
        body.append((sym, e))
    outputs = list(reduced[n_steps:])
    for e in outputs:
        need(e)

    body, outputs = _propagate_copies(body, outputs, keep={cth} if cth is not None else set())
    body = _dead_code(body, outputs, keep={cth} if cth is not None else set())
    body = _hoist_power_bases(body, outputs)
    body, outputs = _renumber(body, outputs, temps | {s for s, _ in body if s.name.startswith("_pow_")})

    names: dict[sp.Symbol, str] = {s: s.name for s in input_syms}
    for s, _ in body:
        names[s] = s.name
    used: set[sp.Symbol] = set()
    for _, e in body:
        used |= e.free_symbols
    for e in outputs:
        used |= e.free_symbols
    return Program(spec, tuple(body), tuple(outputs), names, cth, frozenset(used & set(input_syms)), ext)


def _propagate_copies(
    body: list[tuple[sp.Symbol, sp.Expr]], outputs: list[sp.Expr], keep: set[sp.Symbol]
) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    """Replace symbols assigned a symbol or a number by that symbol or number."""
    mapping: dict[sp.Symbol, sp.Expr] = {}
    out_body = []
    for s, e in body:
        e = e.xreplace(mapping) if mapping else e
        if s not in keep and (e.is_Symbol or e.is_Number):
            mapping[s] = e
            continue
        out_body.append((s, e))
    return out_body, [e.xreplace(mapping) if mapping else e for e in outputs]


def _dead_code(body: list[tuple[sp.Symbol, sp.Expr]], outputs: list[sp.Expr], keep: set[sp.Symbol]) -> list[tuple[sp.Symbol, sp.Expr]]:
    live: set[sp.Symbol] = set(keep)
    for e in outputs:
        live |= e.free_symbols
    kept = []
    for s, e in reversed(body):
        if s in live:
            kept.append((s, e))
            live |= e.free_symbols
    kept.reverse()
    return kept


def _is_small_power(e: sp.Expr) -> bool:
    return e.is_Pow and e.exp.is_Integer and abs(int(e.exp)) >= 2


def _hoist_power_bases(body: list[tuple[sp.Symbol, sp.Expr]], outputs: list[sp.Expr]) -> list[tuple[sp.Symbol, sp.Expr]]:
    """Give the non-symbol base of every small integer power its own variable (outputs must not need this)."""
    counter = 0
    memo: dict[sp.Expr, sp.Symbol] = {}
    new_body: list[tuple[sp.Symbol, sp.Expr]] = []

    def rewrite(e: sp.Expr) -> sp.Expr:
        nonlocal counter
        if e.is_Atom:
            return e
        args = [rewrite(a) for a in e.args]
        if _is_small_power(e) and not args[0].is_Symbol:
            base = args[0]
            if base not in memo:
                sym = sp.Symbol(f"_pow_{counter}", real=True)
                counter += 1
                memo[base] = sym
                new_body.append((sym, base))
            return sp.Pow(memo[base], args[1], evaluate=False)
        return e.func(*args) if any(a is not b for a, b in zip(args, e.args)) else e

    for s, e in body:
        new_body.append((s, rewrite(e)))
    for k, e in enumerate(outputs):
        outputs[k] = rewrite(e)
    # bases hoisted for outputs were appended after the body: they depend on body symbols only.
    return new_body


def _renumber(
    body: list[tuple[sp.Symbol, sp.Expr]], outputs: list[sp.Expr], temps: set[sp.Symbol]
) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[sp.Expr]]:
    mapping: dict[sp.Symbol, sp.Symbol] = {}
    k = 0
    new_body = []
    for s, e in body:
        e = e.xreplace(mapping)
        if s in temps:
            mapping[s] = sp.Symbol(f"t{k}", real=True)
            k += 1
            s = mapping[s]
        new_body.append((s, e))
    return new_body, [e.xreplace(mapping) for e in outputs]


def theta_symbol(spec: FunctionSpec, dof: int) -> sp.Symbol | None:
    """The pitch symbol of the eta input (6 DOF), or None."""
    if dof != 6:
        return None
    for i in spec.inputs:
        if i.name == "eta":
            return i.symbols[4]
    return None
