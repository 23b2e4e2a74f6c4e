"""Render the C99 files of one craft: per precision a lean header and source (the model and the laws) and an
analysis header and source (every other function), the CMake project and the test program."""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp
from marine_ph.derivations.actuation import dof_names
from marine_ph.derivations.reference_model import ANGLE_MASK

from ...allocation import AllocationConstants, constants
from ...context import REFERENCE_FIELDS, Context
from ...extended import Block, mask_bits, reduction_bits, routine_constants
from ...printing import Extended, round_to_bits
from ...program import Program
from ...propagation import carried_inputs
from ...sincos import constants as sincos_constants
from ...spec import ETA_DOC, FunctionSpec, OutputSpec
from ...templating import render
from ...vectors import reference_run
from .config import DOUBLE, FLOAT, CConfig, stems
from .double_word import block_function, sincos_function
from .printer import C99Printer, c_literal

C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if inline int long register "
    "restrict return short signed sizeof static struct switch typedef union unsigned void volatile while _Bool _Complex "
    "_Imaginary".split()
)
LIBM = frozenset("sin cos tan fabs floor sqrt pow exp sinf cosf tanf fabsf floorf sqrtf powf expf isfinite".split())


@dataclass(frozen=True)
class CParam:
    name: str  # C parameter name
    decl: str  # its declaration
    size: int  # number of scalars
    gain: bool  # member of the gain struct


@dataclass(frozen=True)
class CFunction:
    """Everything the templates print about one function in one precision."""

    spec: FunctionSpec
    cname: str
    params: tuple[CParam, ...]  # inputs, in API order; the gains become one struct parameter
    checked: tuple[tuple[str, int], ...]  # (array expression, size): every input, scanned on the slow path
    scan: str  # the C condition "every input element is finite" over ``checked`` (the slow path's test)
    explicit: tuple[tuple[str, int], ...]  # (array expression, size): runs tested before the arithmetic
    null_checked: tuple[str, ...]
    outputs: tuple[tuple[str, int], ...]  # (parameter, size) of each output array, in order
    body: tuple[str, ...]
    res: str  # the local array of every output, tested for finiteness before the caller's outputs are written ("" without inputs)
    copies: tuple[tuple[str, str, int], ...]  # (output parameter, offset expression into res, size)
    stores: tuple[str, ...]
    chart: bool
    ops: dict[str, int]
    scalar: str
    helper: str  # prefix of the static helpers (zero_, finite_) of the file that defines the function
    gains_type: str  # the gain struct's C type, "" without gains
    sincos: bool  # calls the file's static sine-cosine helper (templates/c/sincos.c.j2)
    extended: Block | None = None  # the double-word block (codegen.extended)

    @property
    def signature(self) -> str:
        return ", ".join([p.decl for p in self.params] + [f"{self.scalar} {o}[{size}]" for o, size in self.outputs])

    @property
    def out(self) -> str:
        """The first output's parameter."""
        return self.outputs[0][0]

    @property
    def out_size(self) -> int:
        """The number of output scalars, over every output array."""
        return sum(size for _, size in self.outputs)


def _runs(src: str, symbols: tuple[sp.Symbol, ...], keep: frozenset[sp.Symbol]) -> list[tuple[str, int]]:
    """Maximal runs of the elements of ``src`` that are not in ``keep``, as (pointer expression, length)."""
    runs: list[tuple[str, int]] = []
    start = None
    for k, sym in enumerate((*symbols, None)):
        if sym is not None and sym not in keep:
            start = k if start is None else start
        elif start is not None:
            runs.append((src if start == 0 else f"{src} + {start}", k - start))
            start = None
    return runs


def _identifier(name: str, reserved: set[str]) -> str:
    ident = name
    while ident in reserved or ident in C_KEYWORDS or ident in LIBM:
        ident += "_"
    return ident


def c_function(ctx: Context, prog: Program, cfg: CConfig) -> CFunction:
    spec = prog.spec
    prefix = ctx.name + cfg.file_suffix
    helper = prefix if spec.lean else analysis_stem(ctx.name, cfg)
    outputs = tuple((o.name, o.size) for o in spec.outputs)
    gains_type = f"{prefix}_{spec.gain_struct}_t" if spec.has_gains else ""
    params: list[CParam] = []
    checked: list[tuple[str, int]] = []
    nulls: list[str] = []
    gains_done = False
    for inp in spec.inputs:
        if inp.is_gain:
            if not gains_done:
                params.append(CParam("gains", f"const {gains_type} *gains", 0, True))
                nulls.append("gains")
                gains_done = True
            checked.append((f"gains->{inp.name}", inp.size))
        else:
            params.append(CParam(inp.name, f"const {cfg.scalar} {inp.name}[{inp.size}]", inp.size, False))
            nulls.append(inp.name)
            checked.append((inp.name, inp.size))
    # Tested before the arithmetic: the pose eta, whole (one early return on the data keeps cppcheck's
    # analysis of the straight-line code fast: docs/codegen.md, "Argument checks"), and every input element
    # that no output carries (codegen.propagation).
    input_syms = [sym for inp in spec.inputs for sym in inp.symbols]
    carrying = carried_inputs(input_syms, prog.body, prog.outputs)
    explicit: list[tuple[str, int]] = []
    for inp in spec.inputs:
        keep = frozenset() if inp.name == "eta" else carrying
        explicit.extend(_runs(f"gains->{inp.name}" if inp.is_gain else inp.name, inp.symbols, keep))
    reserved = {p.name for p in params} | {o for o, _ in outputs} | {"i", "gains"}
    names = {}
    seen: set[str] = set()
    for sym, name in prog.names.items():
        ident = _identifier(name, reserved)
        if ident in seen:
            raise ValueError(f"{spec.name}: two symbols map to the C identifier {ident}")
        seen.add(ident)
        names[sym] = ident
    printer = C99Printer(names, cfg)
    # Each input element is loaded just before the first statement that reads it, not all up front: a
    # 6-DOF law reads 3 n^2 gains, and loading them early only makes the compiler spill them to the
    # stack and read them back (x86-64 has 16 vector registers). Every load still precedes the first
    # store, so an output may alias an input.
    load_of: dict[sp.Symbol, str] = {}
    for inp in spec.inputs:
        src = f"gains->{inp.name}" if inp.is_gain else inp.name
        for k, sym in enumerate(inp.symbols):
            if sym in prog.used_inputs:
                load_of[sym] = f"const {cfg.scalar} {names[sym]} = {src}[{k}];"
    order = {sym: k for k, sym in enumerate(load_of)}
    body: list[str] = []
    block_started = False
    scan = " && ".join(f"{helper}_finite_({a}, {n}u)" for a, n in checked)

    def load(expr: sp.Expr) -> None:
        for sym in sorted((s for s in expr.free_symbols if s in load_of), key=order.__getitem__):
            body.append(load_of.pop(sym))

    # sin(a) and cos(a) of an angle a: one call of the file's helper (codegen/sincos.py) defines both, before
    # any other arithmetic (so that no intermediate is live across the helper's libm fallback and the compiler
    # need not keep any in memory); a statement that is only sin(a) or cos(a) names the result.
    trig: dict[sp.Expr, sp.Symbol] = {}  # sin(a) or cos(a) -> the symbol printed for it
    for sym, expr in prog.body:
        if isinstance(expr, (sp.sin, sp.cos)) and expr.args[0].is_Symbol and expr not in trig:
            trig[expr] = sym
    angles = sorted(
        {
            f.args[0]
            for e in (*(e for _, e in prog.body if not isinstance(e, Extended)), *prog.outputs)  # the double-word block has its own
            for f in e.atoms(sp.sin, sp.cos)
            if f.args[0].is_Symbol
        },
        key=lambda a: a.name,
    )
    for a in angles:
        for fn in (sp.sin, sp.cos):
            if fn(a) not in trig:
                ident = _identifier(f"{fn.__name__}_{names[a]}", reserved | seen)
                seen.add(ident)
                trig[fn(a)] = sp.Symbol(ident, real=True)
                names[trig[fn(a)]] = ident
    defined = set(trig.values())
    for a in angles:
        load(a)
        s_name, c_name = names[trig[sp.sin(a)]], names[trig[sp.cos(a)]]
        body.append(f"{cfg.scalar} {s_name};")
        body.append(f"{cfg.scalar} {c_name};")
        body.append(f"{helper}_sincos_({names[a]}, &{s_name}, &{c_name});")

    def sincos(expr: sp.Expr) -> sp.Expr:
        """``expr`` with every sin(a) and cos(a) of an angle replaced by the helper's result."""
        return expr.xreplace(trig) if trig else expr

    ext = prog.extended
    if ext is not None:
        pb_dw, nu_dw = _identifier("pb_dw", reserved | seen), _identifier("nu_dw", reserved | seen)
        seen |= {pb_dw, nu_dw}
    for sym, expr in prog.body:
        if isinstance(expr, Extended):
            # the double-word block (docs/codegen.md, "Extended precision"): it reads the input arrays
            if ext is None:
                raise ValueError(f"{spec.name}: a double-word assignment without its block")
            if not block_started:
                block_started = True
                n = ext.dof
                if ext.rotation:
                    body.append(f"{cfg.scalar} {pb_dw}[{n}];")
                    body.append(f"{cfg.scalar} {nu_dw}[{n}];")
                    body.append(f"{helper}_dw_jt_minv_(eta, p, {pb_dw}, {nu_dw});")
                else:
                    body.append(f"{cfg.scalar} {nu_dw}[{n}];")
                    body.append(f"{helper}_dw_minv_(p_b, {nu_dw});")
            body.append(
                f"const {cfg.scalar} {names[sym]} = "
                + (f"{pb_dw}[{ext.p_b.index(sym)}];" if sym in ext.p_b and ext.rotation else f"{nu_dw}[{ext.nu.index(sym)}];")
            )
            continue
        load(expr)
        expr = sincos(expr)
        if sym not in defined:
            body.append(f"const {cfg.scalar} {names[sym]} = {printer.doprint(expr)};")
        if prog.cth is not None and sym == prog.cth:
            body.append(f"if (!({cfg.fabs}({names[sym]}) >= {ctx.c_upper}{cfg.file_suffix.upper()}_SINGULAR_COS_THRESHOLD)) {{")
            body.extend(f"    {helper}_zero_({o}, {size}u);" for o, size in outputs)
            body.append(f"    return {scan} ? {ctx.c_upper}_ERR_SINGULAR : {ctx.c_upper}_ERR_NONFINITE;")
            body.append("}")
    # The outputs go to a local array first: it is tested for finiteness before the caller's outputs are
    # written, so that the slow path still reads the caller's inputs when an output aliases one.
    res = _identifier("res", reserved | seen) if spec.inputs else ""
    stores: list[str] = []
    copies: list[tuple[str, str, int]] = []
    if res:
        body.append(f"{cfg.scalar} {res}[{len(prog.outputs)}];")
    outs = []
    for k, e in enumerate(prog.outputs):
        load(e)
        e = sincos(e)
        outs.append(e)
        if res:
            body.append(f"{res}[{k}] = {printer.doprint(e)};")
    for o in spec.outputs:
        if res:
            copies.append((o.name, res if o.offset == 0 else f"{res} + {o.offset}", o.size))
        else:
            stores.extend(f"{o.name}[{k}] = {printer.doprint(e)};" for k, e in enumerate(outs[o.offset : o.offset + o.size]))
    return CFunction(
        spec=spec,
        cname=f"{prefix}_{spec.name}",
        params=tuple(params),
        checked=tuple(checked),
        scan=scan,
        explicit=tuple(explicit),
        null_checked=tuple(nulls),
        outputs=outputs,
        body=tuple(body),
        res=res,
        copies=tuple(copies),
        stores=tuple(stores),
        chart=prog.cth is not None,
        ops=ctx.ops[spec.name],
        scalar=cfg.scalar,
        helper=helper,
        gains_type=gains_type,
        sincos=bool(angles),
        extended=ext,
    )


def _horner(coeffs: tuple[float, ...], cfg: CConfig) -> str:
    """c0 + z*(c1 + z*(c2 + ...)) with the coefficients as C literals."""
    text = c_literal(coeffs[-1], cfg)
    for c in reversed(coeffs[:-1]):
        text = f"{c_literal(c, cfg)} + z*({text})"
    return text


def sincos_literals(cfg: CConfig) -> dict[str, object]:
    """What templates/c/sincos.c.j2 prints for one precision (codegen.sincos)."""
    k = sincos_constants(cfg.mantissa_bits)
    bias = 1 << k.design.kbits
    return {
        "bound": k.design.bound,
        "bound_literal": c_literal(float(k.design.bound), cfg),
        "kbits": k.design.kbits,
        "entries": k.design.entries,
        "inv_step": c_literal(k.inv_step, cfg),
        "bias": str(bias),
        "bias_half": c_literal(bias + 0.5, cfg),
        "pieces": [c_literal(p, cfg) for p in k.pieces],
        "table": [tuple(c_literal(v, cfg) for v in row) for row in k.table],
        "sin_poly": _horner(k.sin_coeffs, cfg),
        "cos_poly": _horner((-0.5, *k.cos_coeffs), cfg),
        "sin": cfg.functions["sin"],
        "cos": cfg.functions["cos"],
    }


def _double_word_literals(ctx: Context, cfg: CConfig, part: list[CFunction], helper: str) -> dict[str, object] | None:
    """The constants of templates/c/double_word.c.j2 for the functions ``part`` of one file (None: no block)."""
    blocks = [f.extended for f in part if f.extended is not None]
    if not blocks:
        return None
    bits = cfg.mantissa_bits
    k = routine_constants(blocks[0].M_inv, bits)
    masked = mask_bits(bits)
    width = 64 if bits == 53 else 32
    out: dict[str, object] = {
        "rotation": any(b.rotation for b in blocks),
        "bits": bits,
        "uint": f"uint{width}_t",
        "mask": f"UINT{width}_C(0x{(2**width - 1) ^ (2**masked - 1):0{width // 4}X})",
        "mask_bits": masked,
        "k_bits": reduction_bits(bits),
        **k.literals(lambda v: c_literal(v, cfg)),
        "fabs": cfg.fabs,
        "floor": cfg.functions["floor"],
        "sin_fn": cfg.functions["sin"],
        "cos_fn": cfg.functions["cos"],
        "sin_table": f"{helper}_DW_SIN_",
        "cos_table": f"{helper}_DW_COS_",
    }
    out["routines"] = [sincos_function(helper, cfg.scalar, cfg.suffix, out)] if out["rotation"] and ctx.dof == 6 else []
    out["routines"] += [
        block_function(helper, cfg.scalar, cfg.suffix, out, ctx.dof, rotation)
        for rotation in (False, True)
        if any(b.rotation == rotation for b in blocks)
    ]
    return out


def analysis_stem(name: str, cfg: CConfig) -> str:
    """File stem of the analysis library: <name>_analysis (double), <name>_analysis_f32 (float)."""
    return stems(name, cfg.key)[1]


def _reference_literals(ctx: Context, cfg: CConfig) -> dict[str, object]:
    """The reference filter's parameters and constants as C literals of one precision."""
    ref = ctx.reference
    pi = mpmath.mpf(mpmath.pi)
    out = {k: ", ".join(c_literal(round_to_bits(mpmath.mpf(x), cfg.mantissa_bits), cfg) for x in getattr(ref, k)) for k in REFERENCE_FIELDS}
    out["dt_max"] = c_literal(round_to_bits(mpmath.mpf(ctx.reference_dt_max), cfg.mantissa_bits), cfg)
    out["pi"] = c_literal(round_to_bits(pi, cfg.mantissa_bits), cfg)
    out["two_pi"] = c_literal(round_to_bits(2 * pi, cfg.mantissa_bits), cfg)
    out["inv_two_pi"] = c_literal(round_to_bits(1 / (2 * pi), cfg.mantissa_bits), cfg)
    out["angular"] = ", ".join("1" if m else "0" for m in ANGLE_MASK[ctx.dof])
    for key, field in (("omega_list", "omega"), ("zeta_list", "zeta"), ("vmax_list", "velocity_limit"), ("amax_list", "acceleration_limit")):
        out[key] = [c_literal(round_to_bits(mpmath.mpf(x), cfg.mantissa_bits), cfg) for x in getattr(ref, field)]
    out["angular_list"] = ["1" if m else "0" for m in ANGLE_MASK[ctx.dof]]
    return out


def _allocation_literals(a: AllocationConstants, cfg: CConfig) -> dict[str, object]:
    """The allocator's constants as C literals of one precision (already rounded to it by codegen.allocation)."""

    def row(values: list[float]) -> str:
        return ", ".join(c_literal(v, cfg) for v in values)

    n, r = a.n, a.r
    Q = [a.Q[i] if i == j else 0.0 for i in range(n) for j in range(n)]
    W = [a.W[i] if i == j else 0.0 for i in range(r) for j in range(r)]
    return {
        "B": row([x for rw in a.B for x in rw]),
        "B_rows": [row(rw) for rw in a.B],
        "normals": [row(rw) for rw in a.normals],
        "offsets": row(a.offsets),
        "PQ": [row(rw) for rw in a.PQ],
        "P": [row(rw) for rw in a.P],
        "J1": [row(rw) for rw in a.J1],
        "A": [row(rw) for rw in a.A],
        "w_isqrt": row(a.w_isqrt),
        "u_min": row(a.u_min),
        "u_max": row(a.u_max),
        "Q": row(Q),
        "W": row(W),
        "margin": c_literal(a.margin, cfg),
        "tol1": c_literal(a.tol1, cfg),
        "tol2": c_literal(a.tol2, cfg),
        "dependence": c_literal(a.dependence, cfg),
        "out_of_range": c_literal(a.out_of_range, cfg),
    }


def _shape_text(spec: FunctionSpec | OutputSpec) -> str:
    if spec.shape == ():
        return "scalar"
    if len(spec.shape) == 1:
        return f"vector of {spec.shape[0]}"
    return f"{spec.shape[0]}x{spec.shape[1]} matrix, row-major"


def files(ctx: Context) -> dict[str, str]:
    out: dict[str, str] = {}
    by_cfg: dict[str, list[CFunction]] = {}
    for cfg in (DOUBLE, FLOAT):
        fns = by_cfg[cfg.key] = [c_function(ctx, prog, cfg) for prog in ctx.programs]
        common = {
            "ctx": ctx,
            "cfg": cfg,
            "fns": fns,
            "prefix": ctx.name + cfg.file_suffix,
            "upper": (ctx.name + cfg.file_suffix).upper(),
            "threshold": c_literal(cfg.threshold, cfg),
            "shape_text": _shape_text,
            "gain_init": {k: ", ".join(c_literal(v, cfg) for v in vals) for k, vals in ctx.default_gains(cfg.mantissa_bits).items()},
        }
        common["ref"] = _reference_literals(ctx, cfg)
        common["sc"] = sincos_literals(cfg)
        common["alloc"] = constants(ctx.actuation, cfg.mantissa_bits) if ctx.actuation is not None else None
        common["lit"] = _allocation_literals(common["alloc"], cfg) if common["alloc"] is not None else None
        common["dof_names"] = dof_names(ctx.dof)
        common["eta_doc"] = ETA_DOC[ctx.dof]
        stem = ctx.name + cfg.file_suffix
        astem = analysis_stem(ctx.name, cfg)
        lean = [f for f in fns if f.spec.lean]
        analysis = [f for f in fns if not f.spec.lean]
        out[f"c/{stem}.h"] = render("c", "header.h.j2", lean=lean, analysis=analysis, astem=astem, **common)
        out[f"c/{stem}.c"] = render(
            "c", "source.c.j2", stem=stem, helper=stem, part=lean, reference=True, dw=_double_word_literals(ctx, cfg, lean, stem), **common
        )
        out[f"c/{astem}.h"] = render("c", "analysis.h.j2", stem=stem, astem=astem, analysis=analysis, **common)
        out[f"c/{astem}.c"] = render(
            "c", "source.c.j2", stem=astem, helper=astem, part=analysis, reference=False, dw=_double_word_literals(ctx, cfg, analysis, astem), **common
        )
    out["c/CMakeLists.txt"] = render("c", "CMakeLists.txt.j2", ctx=ctx, upper=ctx.c_upper)
    cases = []
    for k, prog in enumerate(ctx.programs):
        spec = prog.spec
        vec = ctx.vectors[spec.name]
        cases.append(
            {
                "spec": spec,
                "fn": by_cfg["double"][k],
                "fn32": by_cfg["float"][k],
                "count": len(vec),
                "inputs": [", ".join(c for inp in spec.inputs for c in case.inputs[inp.name]) or "0.0" for case in vec],
                "outputs": [", ".join(case.output) for case in vec],
                "in_total": sum(i.size for i in spec.inputs),
                "theta_offset": _theta_offset(spec) if prog.cth is not None else -1,
                "range": _range_input(spec),
            }
        )
    out[f"c/test_{ctx.name}_vectors.h"] = render("c", "vectors.h.j2", ctx=ctx, cases=cases, upper=ctx.c_upper)
    out[f"c/test_{ctx.name}.c"] = render(
        "c",
        "test.c.j2",
        ctx=ctx,
        cases=cases,
        multi=[c for c in cases if len(c["spec"].outputs) > 1],
        upper=ctx.c_upper,
        tol=ctx.tolerances,
        rr=reference_run(ctx.dof, ctx.reference),
        angular=", ".join("1" if m else "0" for m in ANGLE_MASK[ctx.dof]),
        alloc=constants(ctx.actuation, DOUBLE.mantissa_bits) if ctx.actuation is not None else None,
        acases=ctx.allocation_cases,
    )
    return out


#: The input that the test program makes huge (1e308, 3e38f) to require ERR_RANGE: the desired acceleration
#: enters the controllers' force through M, the momentum the vector fields' damping and Coriolis terms quadratically.
RANGE_INPUT = {
    "tau_body": "eta_d_ddot",
    "tau_inertial": "eta_d_ddot",
    "tau_body_integral": "eta_d_ddot",
    "tau_inertial_integral": "eta_d_ddot",
    "f_body": "p_b",
    "f_inertial": "p",
}


def _range_input(spec: FunctionSpec) -> tuple[int, int]:
    """Offset and size, in the concatenated inputs, of the input set huge in the ERR_RANGE case; (-1, 0) if none."""
    offset = 0
    for inp in spec.inputs:
        if inp.name == RANGE_INPUT.get(spec.name):
            return offset, inp.size
        offset += inp.size
    return -1, 0


def _theta_offset(spec: FunctionSpec) -> int:
    offset = 0
    for inp in spec.inputs:
        if inp.name == "eta":
            return offset + 4
        offset += inp.size
    return -1


def sincos_source(cfg: CConfig, helper: str) -> str:
    """The sine-cosine helper of one precision alone (its table and ``static inline void <helper>_sincos_``), as the
    generated sources include it: for tests that compile it with a driver."""
    return render("c", "sincos.c.j2", sc=sincos_literals(cfg), cfg=cfg, helper=helper)
