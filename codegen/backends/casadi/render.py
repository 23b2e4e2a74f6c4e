"""Render the CasADi build script of one craft and the functions it saves.

The script (text, reviewable) builds every function as a casadi SX Function; the
saved files are what ``casadi.Function.save`` writes for those functions. CasADi
3.8's serialisation is byte-deterministic for SX functions built the same way
(checked by tests/test_codegen_determinism.py), so both are committed.
"""

from __future__ import annotations

import tempfile
import types
from pathlib import Path

from ...context import Context
from ...templating import render
from ..naming import python_names
from ..python.render import reference_literals
from . import config
from .printer import CasadiPrinter


def script(ctx: Context) -> str:
    fns = []
    for prog in ctx.programs:
        spec = prog.spec
        names = python_names(prog, {"sym"} | ({o.name for o in spec.outputs} if len(spec.outputs) > 1 else set()))
        printer = CasadiPrinter(names)
        loads = []
        for inp in spec.inputs:
            for k, sym in enumerate(inp.symbols):
                if sym in prog.used_inputs:
                    index = f"{k // ctx.dof}, {k % ctx.dof}" if inp.is_gain else f"{k}"
                    loads.append(f"{names[sym]} = {inp.name}[{index}]")
        body = [f"{names[sym]} = {printer.doprint(e)}" for sym, e in prog.body]
        # one output: the local ``out`` (named as the C parameter); several: a local per output, named as it
        outs = []
        stores = []
        for o in spec.outputs:
            rows, cols = {0: (1, 1), 1: (o.size, 1)}.get(len(o.shape), o.shape)
            var = "out" if len(spec.outputs) == 1 else o.name
            outs.append({"var": var, "name": o.name, "rows": rows, "cols": cols})
            for k, e in enumerate(prog.outputs[o.offset : o.offset + o.size]):
                if e != 0:
                    stores.append(f"{var}[{k // cols}, {k % cols}] = {printer.doprint(e)}")
        fns.append({"spec": spec, "loads": loads, "body": body, "stores": stores, "outs": outs})
    return render("casadi", "build.py.j2", ctx=ctx, fns=fns, extension=config.EXTENSION, ref=reference_literals(ctx))


def files(ctx: Context) -> dict[str, str | bytes]:
    text = script(ctx)
    module = types.ModuleType(f"{ctx.name}_casadi")
    exec(compile(text, f"{ctx.name}_casadi.py", "exec"), module.__dict__)  # the script rendered above, not user input
    out: dict[str, str | bytes] = {f"casadi/{ctx.name}_casadi.py": text}
    with tempfile.TemporaryDirectory() as tmp:
        for name, fn in module.build().items():
            path = Path(tmp) / f"{name}{config.EXTENSION}"
            fn.save(str(path))
            out[f"casadi/{name}{config.EXTENSION}"] = path.read_bytes()
    return out
