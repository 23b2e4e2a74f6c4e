"""Code generation for one craft: ``generate_files(model)`` gives every file of generated/<name>/.

    files = generate_files(derive(load_vessel("vessels/rexrov.yaml")))
    replace_tree(Path("generated") / "rexrov", files)

The pipeline: :mod:`codegen.spec` (which functions, their inputs and docs) ->
:mod:`codegen.program` (CSE over steps and outputs, scheduling) -> one printer per
backend (codegen/backends/<backend>/printer.py, config.py) -> Jinja2 templates
(templates/<backend>/). The result is a pure function of the model: the same
bytes on every run and for every PYTHONHASHSEED.

Files, for vessel <name>:
    python/<name>.py                      NumPy, vectorised over batches, a scalar path for one point
    python/pyproject.toml                 makes python/ a pip-installable package (module <name>)
    c/<name>.h, c/<name>.c                C99, double: the lean API (model and tracking laws, spec.LEAN)
    c/<name>_f32.h, c/<name>_f32.c        C99, float only: the lean API
    c/<name>_analysis.h, .c               C99, double: every other function (includes <name>.h)
    c/<name>_analysis_f32.h, .c           C99, float only: every other function (includes <name>_f32.h)
    c/CMakeLists.txt                      static libraries <name>, <name>_f32, <name>_analysis,
                                          <name>_analysis_f32, test program
    c/test_<name>.c, c/test_<name>_vectors.h
    casadi/<name>_casadi.py               builds the CasADi Functions
    casadi/<fn>.casadi                    each saved with casadi.Function.save
    test_vectors.json                     inputs and 40-digit reference outputs
    API.md                                the API reference for the folder's users (no link leaves the folder)
    README.md                             what made the folder, and its files
"""

from __future__ import annotations

import casadi
from marine_ph.derivations import Model

from .backends.c import render as c_backend
from .backends.casadi import render as casadi_backend
from .backends.python import render as python_backend
from .backends.python.render import distribution_name
from .context import GENERATOR_VERSION, Context, VectorSource, build_context
from .spec import API, SINGULAR_COS_THRESHOLD
from .templating import render
from .vectors import to_json
from .verify import FLOOR, RTOL

__all__ = ["API", "GENERATOR_VERSION", "generate_files", "summary"]

_contexts: dict[int, tuple[Model, Context]] = {}


def _context(model: Model, with_vectors: bool, vectors: VectorSource | None = None) -> Context:
    cached = _contexts.get(id(model))
    if cached is not None and cached[0] is model and (not with_vectors or cached[1].vectors):
        return cached[1]
    ctx = build_context(model, with_vectors=with_vectors, vectors=vectors)
    if len(_contexts) >= 4:
        _contexts.clear()
    _contexts[id(model)] = (model, ctx)
    return ctx


def generate_files(model: Model, vectors: VectorSource | None = None) -> dict[str, str | bytes]:
    """Every generated file of ``model``'s craft: relative path -> content (text or bytes), sorted by path.

    ``vectors`` (optional): where the test vectors come from, called once when they are first needed
    (after the programs and every file but the C test program and the vector files are printed); it
    must return what codegen.vectors.compute_vectors gives for ``codegen.spec.function_specs(model)``.
    Without it they are computed here. The bytes are the same either way.
    """
    ctx = _context(model, with_vectors=True, vectors=vectors)
    files: dict[str, str | bytes] = {}
    files.update(python_backend.files(ctx))
    files.update(casadi_backend.files(ctx))
    files.update(c_backend.files(ctx))  # the last backend: it reads the test vectors
    files["test_vectors.json"] = to_json(ctx.name, ctx.dof, ctx.generator, [p.spec for p in ctx.programs], ctx.vectors)
    files["API.md"] = api_reference(ctx)
    files["README.md"] = render("common", "README.md.j2", ctx=ctx, files=sorted(files))
    return dict(sorted(files.items()))


def _short(x: float) -> str:
    """1e-06 as 1e-6, 0.001 as 1e-3: the thresholds as the documentation writes them."""
    mantissa, exponent = f"{x:.0e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def api_reference(ctx: Context) -> str:
    """API.md of the craft's folder: the reference its users need (templates/common/API.md.j2), with the craft's own
    names, no link out of the folder."""
    return render(
        "common",
        "API.md.j2",
        ctx=ctx,
        specs=[p.spec for p in ctx.programs],
        thresholds={k: _short(v) for k, v in SINGULAR_COS_THRESHOLD.items()},
        tolerances={"rtol": {k: _short(v) for k, v in RTOL.items()}, "floor": {k: f"{v:g}" for k, v in FLOOR.items()}},
        dt_max=f"{ctx.reference_dt_max:.6g}",
        distribution=distribution_name(ctx.name),
        casadi_version=casadi.__version__,
    )


def summary(model: Model) -> dict[str, dict[str, int]]:
    """Per generated function, the arithmetic after CSE: add, mul, div, call, total, temps (assignments)."""
    ctx = _context(model, with_vectors=False)
    return {name: dict(ops) for name, ops in ctx.ops.items()}
