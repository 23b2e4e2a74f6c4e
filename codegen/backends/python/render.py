"""Render the NumPy module of one craft and its package metadata."""

from __future__ import annotations

import mpmath
import sympy as sp
from marine_ph.derivations.actuation import dof_names
from marine_ph.derivations.reference_model import ANGLE_MASK

from ...allocation import constants
from ...context import GENERATOR_VERSION, REFERENCE_FIELDS, Context
from ...extended import routine_constants
from ...printing import Extended, exact_value, round_to_bits
from ...program import Program
from ...spec import ETA_DOC, SINGULAR_COS_THRESHOLD
from ...templating import render
from ..naming import index_text, python_names
from . import config
from .printer import NumPyPrinter, PointPrinter, PythonSyntaxPrinter, py_literal

#: the angles of eta (phi, theta, psi; psi for 3 DOF), as the double-word block takes them
ANGLES = {3: (2,), 6: (3, 4, 5)}


def _constant(prog: Program) -> list[str]:
    return [py_literal(round_to_bits(exact_value(e), config.MANTISSA_BITS)) for e in prog.outputs]


def reference_literals(ctx: Context) -> dict[str, str]:
    """The reference filter's parameters and constants as Python literals (tuple bodies "a, b, c")."""
    ref = ctx.reference
    pi = mpmath.mpf(mpmath.pi)

    def lit(x: object) -> str:
        return py_literal(round_to_bits(mpmath.mpf(x), config.MANTISSA_BITS))

    out = {k: ", ".join(lit(x) for x in getattr(ref, k)) for k in REFERENCE_FIELDS}
    out["dt_max"] = lit(ctx.reference_dt_max)
    out["pi"], out["two_pi"], out["inv_two_pi"] = lit(pi), lit(2 * pi), lit(1 / (2 * pi))
    out["angular"] = ", ".join("True" if m else "False" for m in ANGLE_MASK[ctx.dof])
    return out


def distribution_name(name: str) -> str:
    """The pip distribution of a craft's module: ``marine-ph-<name>`` with ``_`` as ``-``."""
    return "marine-ph-" + name.replace("_", "-")


def _statements(prog: Program, names: dict[sp.Symbol, str], printer: PythonSyntaxPrinter, block_fn: str) -> list[str]:
    """The body's assignments; the double-word block (codegen.extended) as one call of ``block_fn``."""
    out: list[str] = []
    ext = prog.extended
    assigned = {s for s, _ in prog.body}
    done = False
    for sym, e in prog.body:
        if not isinstance(e, Extended):
            out.append(f"{names[sym]} = {printer.doprint(e)}")
            continue
        if ext is None:
            raise ValueError(f"{prog.spec.name}: a double-word assignment without its block")
        if done:
            continue
        done = True
        angles = f"[{', '.join(names[ext.eta[i]] for i in ANGLES[ext.dof])}]" if ext.rotation else "None"
        pb = ", ".join(names[s] if s in assigned and ext.rotation else "_" for s in ext.p_b)
        nu = ", ".join(names[s] if s in assigned else "_" for s in ext.nu)
        out.append(f"({pb},), ({nu},) = {block_fn}({angles}, [{', '.join(names[s] for s in ext.p)}])")
    return out


def _function(prog: Program, ops: dict[str, int]) -> dict:
    spec = prog.spec
    gains = [i for i in spec.inputs if i.is_gain]
    if gains and any(not i.is_gain for i in spec.inputs[len(spec.inputs) - len(gains) :]):
        raise ValueError(f"{spec.name}: the gains must be the last arguments (they default to DEFAULT_GAINS)")
    names = python_names(prog, set())
    batch = NumPyPrinter(names)
    point = PointPrinter(names)
    # The batch path: columns of (rows, size) arrays, NumPy element-wise.
    loads = [f"{names[sym]} = {inp.name}[:, {k}]" for inp in spec.inputs for k, sym in enumerate(inp.symbols) if sym in prog.used_inputs]
    body = _statements(prog, names, batch, "_dw_block")
    if len(spec.outputs) == 1:
        stores = [f"out[:{index_text(spec.shape, k)}] = {batch.doprint(e)}" for k, e in enumerate(prog.outputs) if e != 0]
    else:  # out[j] is output j (every output a vector of the same length): the arrays returned are contiguous
        if len({o.shape for o in spec.outputs}) != 1 or len(spec.outputs[0].shape) != 1:
            raise ValueError(f"{spec.name}: several outputs must be vectors of one length")
        stores = [
            f"out[{j}, :{index_text(o.shape, k - o.offset)}] = {batch.doprint(e)}"
            for j, o in enumerate(spec.outputs)
            for k, e in enumerate(prog.outputs)
            if o.offset <= k < o.offset + o.size and e != 0
        ]
    # The single-point path: the same program on Python floats.
    targets = [names[sym] if sym in prog.used_inputs else "_" for inp in spec.inputs for sym in inp.symbols]
    point_body = _statements(prog, names, point, "_dw_block_point")
    point_outputs = [point.doprint(e) if e != 0 else py_literal(0.0) for e in prog.outputs]
    return {
        "spec": spec,
        "gains": gains,
        "loads": loads,
        "body": body,
        "check_after": names[prog.cth] if prog.cth is not None else None,
        "stores": stores,
        "point_targets": targets,
        "point_body": point_body,
        "point_outputs": point_outputs,
        "ops": ops,
        "constant": _constant(prog) if not spec.inputs else None,
    }


def _double_word_literals(ctx: Context) -> dict[str, object] | None:
    """The constants of templates/python/double_word.py.j2 (None: no function has the block)."""
    blocks = [p.extended for p in ctx.programs if p.extended is not None]
    if not blocks:
        return None
    out = routine_constants(blocks[0].M_inv, config.MANTISSA_BITS).literals(py_literal)
    rows, n = out.pop("minv"), ctx.dof
    return {**out, "minv_rows": [rows[i * n : (i + 1) * n] for i in range(n)]}


def files(ctx: Context) -> dict[str, str]:
    fns = [_function(prog, ctx.ops[prog.spec.name]) for prog in ctx.programs]
    text = render(
        "python",
        "module.py.j2",
        ctx=ctx,
        fns=fns,
        threshold=py_literal(SINGULAR_COS_THRESHOLD["double"]),
        ref=reference_literals(ctx),
        eta_doc=ETA_DOC[ctx.dof],
        alloc=constants(ctx.actuation, config.MANTISSA_BITS) if ctx.actuation is not None else None,
        dof_names=dof_names(ctx.dof),
        dw=_double_word_literals(ctx),
    )
    meta = render("python", "pyproject.toml.j2", ctx=ctx, distribution=distribution_name(ctx.name), version=GENERATOR_VERSION)
    return {f"python/{ctx.name}.py": text, "python/pyproject.toml": meta}
