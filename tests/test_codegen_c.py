"""The generated C: accuracy through ctypes, error codes, the firmware properties, the test program.

Under CI (CI=true) a missing tool fails these tests (tests.conftest.require_tool); the Debian
packages are listed in docs/codegen.md.
"""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from marine_ph.codegen.backends.c.config import FLOAT_LIBM, stems
from marine_ph.codegen.verify import CLibrary, compile_shared, error_ratio

from tests.conftest import require_tool
from tests.test_codegen_support import C_FLAGS, GENERATED, VESSELS, all_cases, model, pass_line, run, specs, vector_cases

FUNCTION_IDS = [(v, s.name) for v in VESSELS for s in specs(v)]
PRECISIONS = ("double", "float")
#: Largest stack frame allowed (bytes, gcc -O2 on x86-64; documented in docs/benchmarks.md).
STACK_LIMIT = {"double": 4096, "float": 2048}
#: The C library functions a compiler may call for loops and copies of its own making: GCC requires a freestanding
#: environment to provide memcpy, memmove, memset and memcmp (the allocator's active-set updates shift arrays,
#: which -O2 turns into memmove).
ALLOWED_LIBC = frozenset({"memset", "memcpy", "memmove"})


def _stem(vessel: str, precision: str) -> str:
    return stems(vessel, precision)[0]


def _analysis(vessel: str, precision: str) -> str:
    return stems(vessel, precision)[1]


def _all_sources(vessel: str) -> list[str]:
    """The four library sources of a craft: lean and analysis, double and float."""
    return [f"{stem}.c" for precision in PRECISIONS for stem in stems(vessel, precision)]


@pytest.fixture(scope="module")
def libraries(tmp_path_factory):
    require_tool("gcc")
    tmp = tmp_path_factory.mktemp("c_shared")
    libs = {}
    for vessel in VESSELS:
        for precision in PRECISIONS:
            stem = _stem(vessel, precision)
            sources = [str(GENERATED / vessel / "c" / f"{s}.c") for s in stems(vessel, precision)]
            so = compile_shared(sources, str(tmp / f"lib{stem}.so"), flags=("-O1",))
            libs[vessel, precision] = CLibrary(so, stem, model(vessel).dof, precision)
    return libs


def _inputs(spec, point):
    return [(i.name, np.array(point[i.name])) for i in spec.inputs]


@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_c_matches_reference(libraries, vessel, fn, precision):
    lib = libraries[vessel, precision]
    spec = next(s for s in specs(vessel) if s.name == fn)
    for label, points, ref in all_cases(vessel, fn):
        got = []
        for p in points:
            rc, out = lib.call(fn, _inputs(spec, p), spec.output_sizes)
            assert rc == 0, f"{fn} returned {rc} at a {label} point"
            got.append(out)
        ratio = error_ratio(np.array(got), ref, precision)
        assert ratio <= 1.0, f"{vessel} {precision} {fn} at the {label} points: error {ratio:.3g} x tolerance"


@pytest.mark.parametrize("vessel", VESSELS)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_c_error_codes(libraries, vessel, precision):
    lib = libraries[vessel, precision]
    ERR_NULL, ERR_NONFINITE, ERR_SINGULAR, ERR_RANGE = -1, -2, -3, -4
    header = (GENERATED / vessel / "c" / f"{_stem(vessel, precision)}.h").read_text()
    up = vessel.upper()
    if precision == "double":
        for name, value in (("OK", 0), ("ERR_NULL", ERR_NULL), ("ERR_NONFINITE", ERR_NONFINITE), ("ERR_SINGULAR", ERR_SINGULAR), ("ERR_RANGE", ERR_RANGE)):
            assert re.search(rf"#define {up}_{name} \(?{value}\)?\n", header), name
    for spec in specs(vessel):
        points, _ = all_cases(vessel, spec.name)[0][1:]
        good = _inputs(spec, points[0])
        rc, out = lib.call(spec.name, good, spec.output_sizes, out=False)
        assert rc == ERR_NULL
        if len(spec.outputs) > 1:  # each output NULL in turn: ERR_NULL, the others zeroed
            for j, o in enumerate(spec.outputs):
                rc, out = lib.call(spec.name, good, spec.output_sizes, out=[k != j for k in range(len(spec.outputs))])
                rest = np.delete(out, np.arange(o.offset, o.offset + o.size))
                assert rc == ERR_NULL and not rest.any(), f"{spec.name}: NULL {o.name}"
        for k in range(len(good)):
            args = list(good)
            args[k] = (args[k][0], None)
            rc, out = lib.call(spec.name, args, spec.output_sizes)
            assert rc == ERR_NULL and not out.any(), f"{spec.name}: NULL {good[k][0]}"
            for bad in (math.nan, math.inf, -math.inf):
                for pos in (0, -1):
                    value = good[k][1].copy()
                    value[pos] = bad
                    args[k] = (good[k][0], value)
                    rc, out = lib.call(spec.name, args, spec.output_sizes)
                    assert rc == ERR_NONFINITE and not out.any(), f"{spec.name}: {bad} in {good[k][0]}"
            args[k] = good[k]
        if spec.chart:
            threshold = 1e-6 if precision == "double" else 1e-3
            for theta, expect in ((math.pi / 2, ERR_SINGULAR), (-math.pi / 2, ERR_SINGULAR), (math.acos(threshold / 2), ERR_SINGULAR), (math.acos(threshold * 4), 0)):
                eta = good[0][1].copy()
                eta[4] = theta
                rc, out = lib.call(spec.name, [("eta", eta), *good[1:]], spec.output_sizes)
                assert rc == expect, f"{spec.name} theta={theta}: {rc}"
                assert (not out.any()) if expect else np.all(np.isfinite(out))
        elif model(vessel).dof == 6 and spec.inputs and spec.inputs[0].name == "eta":
            eta = good[0][1].copy()
            eta[4] = math.pi / 2  # chart-free functions are defined at any pitch
            rc, out = lib.call(spec.name, [("eta", eta), *good[1:]], spec.output_sizes)
            assert rc == 0 and np.all(np.isfinite(out))


GAIN_NAMES = ("Lambda", "Pi", "Kd", "Ki")


def _call_aliased(lib: CLibrary, spec, point: dict, alias: str | None, output: int = 0) -> tuple[int, np.ndarray]:
    """Call lib's ``spec.name`` at ``point``; with ``alias``, the pointer of output number ``output`` is that input's
    own buffer (a gain: its array inside the gains struct), the other outputs separate buffers. Returns (code, the
    outputs concatenated)."""
    import ctypes as ct

    fn = getattr(lib.lib, f"{lib.prefix}_{spec.name}")
    fn.restype = ct.c_int
    ptr = ct.POINTER(lib.scalar)
    buffers: dict[str, tuple[object, np.ndarray]] = {}
    args: list[object] = []
    gains = None
    for inp in spec.inputs:
        if inp.name in GAIN_NAMES:
            if gains is None:
                gains = lib.gains_struct([i.name for i in spec.gain_inputs])()
                args.append(ct.byref(gains))
            field = getattr(gains, inp.name)
            field[:] = [lib.dtype(x) for x in np.asarray(point[inp.name]).reshape(-1)]
            buffers[inp.name] = (ct.cast(field, ptr), np.ctypeslib.as_array(field))
        else:
            a = np.ascontiguousarray(np.asarray(point[inp.name]).reshape(-1), dtype=lib.dtype)
            buffers[inp.name] = (a.ctypes.data_as(ptr), a)
            args.append(buffers[inp.name][0])
    outs = [np.full(o.size, 7.0, dtype=lib.dtype) for o in spec.outputs]
    pointers = [o.ctypes.data_as(ptr) for o in outs]
    if alias is not None:
        pointer, view = buffers[alias]
        assert view.size >= spec.outputs[output].size
        pointers[output] = pointer
    rc = fn(*args, *pointers)
    if alias is not None:
        outs[output] = view[: spec.outputs[output].size]
    return int(rc), np.concatenate(outs).copy()


def _aliasing_mismatches(lib: CLibrary, fn_specs, points_of) -> tuple[int, list[str]]:
    """Every (function, output, input) whose input is at least as large as the output, at every point:
    the aliased call must return the same code and the same bits as the separate-buffer call."""
    checked, bad = 0, []
    for spec in fn_specs:
        for point in points_of(spec):
            rc0, out0 = _call_aliased(lib, spec, point, None)
            assert rc0 == 0, f"{spec.name}: {rc0}"
            for k, o in enumerate(spec.outputs):
                for inp in spec.inputs:
                    if inp.size < o.size:
                        continue
                    checked += 1
                    rc, out = _call_aliased(lib, spec, point, inp.name, k)
                    if rc != rc0 or not np.array_equal(out, out0):
                        bad.append(f"{spec.name} with the output {o.name} on {inp.name}: code {rc}, max difference {np.max(np.abs(out - out0)):.3g}")
    return checked, bad


@pytest.mark.parametrize("vessel", ["open_frame_uuv", "rexrov"])
@pytest.mark.parametrize("precision", PRECISIONS)
def test_c_output_may_alias_an_input(libraries, vessel, precision):
    """The header's promise: with the output buffer on any input at least as large, every function gives the
    result of the separate-buffer call (same code, same bits) at the emitted points."""
    fn_specs = specs(vessel)
    checked, bad = _aliasing_mismatches(libraries[vessel, precision], fn_specs, lambda spec: vector_cases(vessel, spec.name)[0][:3])
    assert not bad, "\n".join(bad)
    # the controllers (output n, 8 inputs of n or n^2 entries), the laws with integral action (tau and z_dot, each
    # on any of 10 inputs), the restoring force, potential and energies at least
    assert checked >= 3 * (2 * 8 + 2 * 2 * 10 + 5), checked


FAKE_ALIAS_UNSAFE = """
int fake_restoring(const double *eta, double *out);
int fake_restoring(const double *eta, double *out)
{
    out[0] = eta[1];
    out[1] = eta[0];
    out[2] = eta[2];
    return 0;
}
"""


def test_c_aliasing_check_catches_a_function_that_writes_before_it_reads(tmp_path):
    """A function that stores out[0] before it loads eta[0] (a swap): the aliasing check reports it."""
    require_tool("gcc")
    (tmp_path / "fake.c").write_text(FAKE_ALIAS_UNSAFE)
    so = compile_shared([str(tmp_path / "fake.c")], str(tmp_path / "libfake.so"), flags=("-O1",))
    lib = CLibrary(so, "fake", 3, "double")
    spec = next(s for s in specs("open_frame_uuv") if s.name == "restoring")
    assert [(i.name, i.size) for i in spec.inputs] == [("eta", 3)] and spec.size == 3
    checked, bad = _aliasing_mismatches(lib, [spec], lambda _: [{"eta": [1.0, 2.0, 3.0]}])
    assert checked == 1 and len(bad) == 1 and "restoring with the output out on eta" in bad[0], bad


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Each vessel's C compiled with the firmware flags (-O2, -fstack-usage) into a temporary folder."""
    require_tool("gcc")
    tmp = tmp_path_factory.mktemp("c_build")
    out = {}
    for vessel in VESSELS:
        d = tmp / vessel
        shutil.copytree(GENERATED / vessel / "c", d)
        for precision in PRECISIONS:
            for stem in stems(vessel, precision):
                run(["gcc", *C_FLAGS, "-O2", "-fstack-usage", "-c", f"{stem}.c", "-o", f"{stem}.o"], cwd=d)
        out[vessel] = d
    return out


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_test_program_passes(built, vessel):
    d = built[vessel]
    objs = [f"{stem}.o" for precision in PRECISIONS for stem in stems(vessel, precision)]
    run(["gcc", *C_FLAGS, "-O2", "-o", "test_prog", f"test_{vessel}.c", *objs, "-lm"], cwd=d)
    proc = run([str(d / "test_prog")], cwd=d)
    assert pass_line(vessel).search(proc.stdout), proc.stdout


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_test_program_catches_a_wrong_constant(built, vessel, tmp_path):
    """Change one literal (from M_eta on, else the high half of an entry of M^-1 in the double-word block) of the
    double analysis library by 3e-11, relatively: the test program must fail. (The entry itself is no target: the
    error term of Dot2, computed from the halves, puts a changed product back.)"""
    target = f"{_analysis(vessel, 'double')}.c"
    src = (built[vessel] / target).read_text()
    long_literal = re.compile(r"(\d+\.\d{6,})")
    m = long_literal.search(src, src.index(f"int {vessel}_M_eta("))
    if m:
        fn = re.findall(rf"^int {vessel}_(\w+)\(", src[: m.start()], flags=re.M)[-1]
    else:  # M^-1 is printed once, as pairs hi + lo, in the double-word block (docs/codegen.md, "Extended precision")
        m = re.compile(r"\(\(\(\(\((-?\d+\.\d+(?:e-?\d+)?)\) \* x1_").search(src, src.index(f"{_analysis(vessel, 'double')}_dw_jt_minv_(const"))
        fn = "L"
    assert m, "no long literal"
    value = float(m.group(1))
    wrong = src[: m.start(1)] + repr(value * (1 + 3e-11)) + src[m.end(1) :]
    for path in built[vessel].iterdir():
        if path.suffix in (".c", ".h"):
            shutil.copy(path, tmp_path / path.name)
    (tmp_path / target).write_text(wrong)
    run(["gcc", "-std=c99", "-O1", "-o", "t", f"test_{vessel}.c", *_all_sources(vessel), "-lm"], cwd=tmp_path)

    proc = subprocess.run([str(tmp_path / "t")], capture_output=True, text=True)
    assert proc.returncode == 1 and f"FAIL {fn} case" in proc.stdout and "double result" in proc.stdout, proc.stdout


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_stack_usage_static_and_small(built, vessel):
    for precision in PRECISIONS:
        su = []
        for stem in stems(vessel, precision):
            su += (built[vessel] / f"{stem}.su").read_text().strip().splitlines()
        assert len(su) >= 24
        for line in su:
            fn, size, kind = line.split("\t")
            assert kind == "static", line
            assert int(size) <= STACK_LIMIT[precision], line


def _undefined(nm: str, obj: Path) -> set[str]:
    out = run([nm, "-u", str(obj)]).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_float_object_calls_no_double_function(built, vessel):
    nm = require_tool("nm")
    allowed = FLOAT_LIBM | {"sincosf"} | ALLOWED_LIBC
    for stem in stems(vessel, "float"):
        undefined = _undefined(nm, built[vessel] / f"{stem}.o")
        assert undefined, "expected calls to sinf/cosf"
        assert undefined <= allowed, f"{stem}: double-precision or unexpected symbols: {sorted(undefined - allowed)}"
    # and the double objects do use the double functions (so the check above can fail)
    for stem in stems(vessel, "double"):
        assert {"cos", "sincos"} & _undefined(nm, built[vessel] / f"{stem}.o"), stem


def test_c_sources_include_only_the_allowed_headers_and_no_forbidden_constructs():
    for vessel in VESSELS:
        for precision in PRECISIONS:
            lean = _stem(vessel, precision)
            for stem in stems(vessel, precision):
                _check_file_pair(GENERATED / vessel / "c", stem, {"math.h", "stddef.h", "stdint.h", f"{stem}.h", f"{lean}.h"}, precision)


def _check_file_pair(d: Path, stem: str, allowed_includes: set[str], precision: str) -> None:
    for path in (d / f"{stem}.c", d / f"{stem}.h"):
        text = path.read_text()
        includes = set(re.findall(r"#include\s+[<\"]([^>\"]+)[>\"]", text))
        assert includes <= allowed_includes, includes
        code = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        for word in ("malloc", "calloc", "realloc", "free", "alloca"):
            assert not re.search(rf"\b{word}\b", code), f"{path.name}: {word}"
    if precision == "float":
        code = re.sub(r"/\*.*?\*/", "", (d / f"{stem}.c").read_text(), flags=re.S)
        assert "double" not in code
        assert not re.search(r"\b(sin|cos|tan|fabs|floor|sqrt|pow)\(", code)
        literals = re.findall(r"(?<![\w.])(\d+\.\d*(?:e[-+]?\d+)?)(f?)", code)
        assert literals and all(suffix == "f" for _, suffix in literals), "float literal without the f suffix"


#: nm symbol types a library object may define: code (global or static) and read-only data with internal
#: linkage (static const tables). Anything else is state (.data, .bss, common) or a global constant.
ALLOWED_SYMBOL_TYPES = frozenset("Ttr")


def _state_symbols(nm: str, obj: Path) -> dict[str, str]:
    """Defined symbols of obj whose nm type is not in ALLOWED_SYMBOL_TYPES: name -> type."""
    out = {}
    for line in run([nm, str(obj)]).stdout.splitlines():
        parts = line.split()
        if len(parts) >= 2 and parts[-2] != "U" and parts[-2] not in ALLOWED_SYMBOL_TYPES:
            out[parts[-1]] = parts[-2]
    return out


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_library_objects_hold_no_state_and_no_global_constant(built, vessel):
    """nm of each library object (gcc -O2, the firmware flags): functions and static const tables only."""
    nm = require_tool("nm")
    for obj in (built[vessel] / f"{stem}.o" for precision in PRECISIONS for stem in stems(vessel, precision)):
        state = _state_symbols(nm, obj)
        assert not state, f"{obj.name}: symbols in .data, .bss, common or global .rodata: {state}"
        assert {line.split()[-2] for line in run([nm, str(obj)]).stdout.splitlines()} >= {"T"}


#: File-scope and function-scope forms of state, each with a digit in its name, and one allowed table.
STATE_PROBE = """
const double probe_gain1 = 1.0;
double probe_state2[3];
int probe_n3 = 4;
double probe_tentative4;
static double probe_s5;
static int probe_k6 = 1;
static const double probe_table7[2] = {1.0, 2.0};
double probe_use(double x, int i);
double probe_use(double x, int i)
{
    static double acc8;
    acc8 += x;
    probe_s5 += x;
    probe_k6 += 1;
    probe_state2[0] = x;
    probe_tentative4 = acc8;
    return probe_s5 + (double)probe_k6 + probe_gain1 + (double)probe_n3 + probe_table7[i & 1];
}
"""


def test_c_state_scan_catches_every_form(built, tmp_path):
    """The same scan on a generated library with STATE_PROBE appended: every global or static variable is reported
    (const without static, names with digits, with and without an initializer, at file and function scope)."""
    nm = require_tool("nm")
    vessel = "open_frame_uuv"
    for path in built[vessel].glob("*.h"):
        shutil.copy(path, tmp_path / path.name)
    src = tmp_path / f"{vessel}.c"
    src.write_text((GENERATED / vessel / "c" / f"{vessel}.c").read_text() + STATE_PROBE)
    run(["gcc", *C_FLAGS, "-O2", "-c", src.name, "-o", "probe.o"], cwd=tmp_path)
    state = _state_symbols(nm, tmp_path / "probe.o")
    names = {re.sub(r"\.\d+$", "", k) for k in state}
    assert names == {"probe_gain1", "probe_state2", "probe_n3", "probe_tentative4", "probe_s5", "probe_k6", "acc8"}, state


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_clang_clean_and_test_program_passes(vessel, tmp_path):
    clang = require_tool("clang")
    d = GENERATED / vessel / "c"
    exe = tmp_path / "t"
    run([clang, *C_FLAGS, "-O2", "-o", str(exe), f"test_{vessel}.c", *_all_sources(vessel), "-lm"], cwd=d)
    assert "0 failure(s)" in run([str(exe)]).stdout


CPPCHECK_ARGS = ("--enable=warning,style,performance,portability", "--inconclusive", "--std=c99", "--error-exitcode=1", "-q", "-j", "2")


def test_c_cppcheck_clean():
    cppcheck = require_tool("cppcheck")
    sources = [str(GENERATED / v / "c" / f) for v in VESSELS for f in (*_all_sources(v), f"test_{v}.c")]
    run([cppcheck, *CPPCHECK_ARGS, *sources])


def _probe_source(vessel: str, body: str) -> str:
    """A C file that includes every library header generated for ``vessel`` and then holds ``body``."""
    headers = sorted(p.name for p in (GENERATED / vessel / "c").glob("*.h") if not p.name.startswith("test_"))
    assert headers, "no generated header"
    return "".join(f'#include "{h}"\n' for h in headers) + "\n" + body


#: One function per defect, each with its own prototype; "clean" is the control that every check passes.
CPPCHECK_PROBES = {
    "clean": ("int probe(int k);\nint probe(int k)\n{\n    const int a[3] = {0, 1, 2};\n    return a[k > 0 ? 2 : 0];\n}\n", None),
    "arrayIndexOutOfBounds": ("int probe(int k);\nint probe(int k)\n{\n    int a[3] = {0, 1, 2};\n    return a[3] + k;\n}\n", "arrayIndexOutOfBounds"),
    "uninitvar": ("int probe(int k);\nint probe(int k)\n{\n    int v;\n    return v + k;\n}\n", "uninitvar"),
}


@pytest.mark.parametrize("probe", sorted(CPPCHECK_PROBES))
def test_c_cppcheck_reports_a_planted_defect(probe, tmp_path):
    """The cppcheck invocation of test_c_cppcheck_clean on a file with the generated headers and one defect fails."""
    import subprocess

    cppcheck = require_tool("cppcheck")
    vessel = "open_frame_uuv"
    body, report = CPPCHECK_PROBES[probe]
    src = tmp_path / "probe.c"
    src.write_text(_probe_source(vessel, body))
    proc = subprocess.run([cppcheck, *CPPCHECK_ARGS, f"-I{GENERATED / vessel / 'c'}", str(src)], capture_output=True, text=True, timeout=600)
    if report is None:
        assert proc.returncode == 0 and proc.stderr.strip() == "", proc.stderr
    else:
        assert proc.returncode == 1 and report in proc.stderr, (proc.returncode, proc.stderr)


#: Defects that the warning flags (C_FLAGS, the firmware's WARN_FLAGS with -Werror) must turn into errors.
WERROR_PROBES = {
    "clean": ("float probe(float x, int k);\nfloat probe(float x, int k)\n{\n    return x * (float)k;\n}\n", None),
    "conversion": ("float probe(double x);\nfloat probe(double x)\n{\n    return x;\n}\n", "conversion"),
    "unused-variable": ("int probe(int k);\nint probe(int k)\n{\n    int unused = k;\n    return k;\n}\n", "unused-variable"),
    "missing-prototypes": ("int probe(int k)\n{\n    return k;\n}\n", "missing-prototypes"),
    "double-promotion": ("double probe(float x);\ndouble probe(float x)\n{\n    return 3.14159 * x;\n}\n", "double-promotion"),
    "shadow": ("int probe(int k);\nint probe(int k)\n{\n    int s = k;\n    {\n        int s = 2;\n        k += s;\n    }\n    return k + s;\n}\n", "shadow"),
    "float-equal": ("int probe(float x, float y);\nint probe(float x, float y)\n{\n    return x == y;\n}\n", "float-equal"),
}


@pytest.mark.parametrize("probe", sorted(WERROR_PROBES))
@pytest.mark.parametrize("cc", ["gcc", "clang", "arm-none-eabi-gcc"])
def test_c_warning_flags_fail_a_planted_defect(cc, probe, tmp_path):
    """The flags that build the generated C (gcc and clang above; the firmware build, firmware.m4f.compile_c) reject
    a file with the generated headers and one defect, naming the warning; the control compiles."""
    import subprocess

    from firmware import m4f

    require_tool(cc)
    vessel = "open_frame_uuv"
    body, warning = WERROR_PROBES[probe]
    src = tmp_path / "probe.c"
    src.write_text(_probe_source(vessel, body))
    include = GENERATED / vessel / "c"
    if cc == "arm-none-eabi-gcc":
        try:
            m4f.compile_c(src, tmp_path / "probe.o", include=[include])
            proc = subprocess.CompletedProcess([], 0, "", "")
        except m4f.BuildError as exc:
            proc = subprocess.CompletedProcess([], 1, "", str(exc))
    else:
        proc = subprocess.run([cc, *C_FLAGS, "-O2", f"-I{include}", "-c", str(src), "-o", str(tmp_path / "probe.o")], capture_output=True, text=True, timeout=600)
    if warning is None:
        assert proc.returncode == 0, proc.stderr
    else:
        assert proc.returncode != 0 and "error" in proc.stderr and warning in proc.stderr, proc.stderr


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_cortex_m4_float_object_uses_no_double_helpers(vessel, tmp_path):
    cc = require_tool("arm-none-eabi-gcc")
    nm = require_tool("arm-none-eabi-nm")
    d = GENERATED / vessel / "c"
    flags = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-O2"]
    for stem in stems(vessel, "float"):
        obj = tmp_path / f"{stem}.o"
        run([cc, *C_FLAGS, *flags, "-c", str(d / f"{stem}.c"), "-o", str(obj)])
        undefined = _undefined(nm, obj)
        assert not {s for s in undefined if s.startswith("__aeabi_d")}, (stem, undefined)
        assert undefined <= FLOAT_LIBM | ALLOWED_LIBC, (stem, undefined)
    # the double library on the same core needs the soft-double helpers: the check can fail
    obj_d = tmp_path / "d.o"
    run([cc, *C_FLAGS, *flags, "-c", str(d / f"{vessel}.c"), "-o", str(obj_d)])
    assert any(s.startswith("__aeabi_d") for s in _undefined(nm, obj_d))


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_test_program_passes_on_arm_under_qemu(vessel, tmp_path):
    cc = require_tool("arm-linux-gnueabihf-gcc")
    qemu = require_tool("qemu-arm")
    d = GENERATED / vessel / "c"
    exe = tmp_path / "t_arm"
    run([cc, *C_FLAGS, "-O1", "-static", "-o", str(exe), f"test_{vessel}.c", *_all_sources(vessel), "-lm"], cwd=d)
    assert "0 failure(s)" in run([qemu, str(exe)]).stdout


def test_c_cmake_project_builds_and_its_test_passes(tmp_path):
    cmake = require_tool("cmake")
    require_tool("ctest")
    vessel = "open_frame_uuv"
    build = tmp_path / "build"
    run([cmake, "-S", str(GENERATED / vessel / "c"), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release"])
    run([cmake, "--build", str(build)])
    for precision in PRECISIONS:
        for stem in stems(vessel, precision):
            assert (build / f"lib{stem}.a").exists(), stem
    run(["ctest", "--test-dir", str(build), "--output-on-failure"])


FAST_MATH_MESSAGE = "-ffast-math removes the finiteness checks behind the error codes"


def _compile_units(cc: str, d: Path, vessel: str, flags: list[str]) -> list[tuple[str, int, str]]:
    """Compile every library source of ``vessel`` in ``d`` with ``flags``: (file, return code, stderr)."""
    out = []
    for src in _all_sources(vessel):
        proc = subprocess.run([cc, "-std=c99", "-c", *flags, src, "-o", "/dev/null"], cwd=d, capture_output=True, text=True)
        out.append((src, proc.returncode, proc.stderr))
    return out


def _refuses_fast_math(cc: str, d: Path, vessel: str) -> bool:
    """True when every library source of ``vessel`` builds without -ffast-math and fails with the header's message under it."""
    if any(rc for _, rc, _ in _compile_units(cc, d, vessel, ["-Wall", "-Wextra", "-Werror"])):
        return False
    return all(rc != 0 and FAST_MATH_MESSAGE in err for _, rc, err in _compile_units(cc, d, vessel, ["-ffast-math"]))


@pytest.mark.parametrize("vessel", VESSELS)
def test_c_headers_refuse_fast_math(vessel):
    cc = require_tool("gcc")
    assert _refuses_fast_math(cc, GENERATED / vessel / "c", vessel)


def test_c_fast_math_check_fails_without_the_guard(tmp_path):
    """Planted defect: the lean headers without the #error line; the check above must then report a build that accepts -ffast-math."""
    cc = require_tool("gcc")
    vessel = "open_frame_uuv"
    shutil.copytree(GENERATED / vessel / "c", tmp_path / "c")
    for precision in PRECISIONS:
        header = tmp_path / "c" / f"{_stem(vessel, precision)}.h"
        text = header.read_text()
        stripped = re.sub(r"#if defined\(__FAST_MATH__\)\n#error [^\n]*\n#endif\n", "", text)
        assert stripped != text
        header.write_text(stripped)
    assert not _refuses_fast_math(cc, tmp_path / "c", vessel)
