"""The generated C on a Cortex-M4F under QEMU (mps2-an386), its sizes, the startup code, the integration example.

Under CI (CI=true) a missing tool fails these tests (tests.conftest.require_tool); the Debian
packages: gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm (see docs/firmware.md).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from firmware import m4f, sizes
from tests.conftest import ROOT, require_installed, require_tool
from tests.test_codegen_support import C_FLAGS, GENERATED, run

VESSELS = m4f.vessels(GENERATED)
EXAMPLE = ROOT / "examples" / "firmware_loop"
#: Size goals for open_frame_uuv's float library at -Os (bytes of .text).
TEXT_GOAL = {"tau_body": 2048, "tau_inertial": 3072}
#: Symbols of libgcc's software double precision (Arm RTABI names and the GCC ones).
SOFT_DOUBLE = re.compile(r"^(__aeabi_d\w+|__aeabi_[fil]2d|__aeabi_d2\w+|__\w+df[23]|__\w+dfsi|__\w+sfdf2|__\w+dfsf2)$")
HEAP_OR_STDIO = {"malloc", "_malloc_r", "free", "_free_r", "_sbrk", "_sbrk_r", "printf", "_vfprintf_r", "fflush"}


def _require_m4f() -> None:
    for tool in (m4f.CC, m4f.QEMU, "arm-none-eabi-size", "arm-none-eabi-nm", "arm-none-eabi-readelf"):
        require_tool(tool)
    missing = m4f.missing_tools()
    require_installed(", ".join(missing), not missing)


def _symbols(elf: Path) -> dict[str, str]:
    """Symbol name -> nm type letter of an object or ELF."""
    out = run(["arm-none-eabi-nm", str(elf)]).stdout
    return {parts[-1]: parts[-2] for parts in (line.split() for line in out.splitlines()) if len(parts) >= 2}


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict[str, m4f.Result]:
    """Every vessel's test program built for the M4F and run under QEMU (the firmware test of make firmware-test)."""
    _require_m4f()
    work = tmp_path_factory.mktemp("m4f")
    return {r.vessel: r for r in m4f.check_all(VESSELS, GENERATED, work, m4f.default_jobs())}


def test_firmware_targets_the_cortex_m4f_with_hard_float():
    assert set(m4f.CPU_FLAGS) == {"-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"}


def test_firmware_covers_every_generated_vessel():
    assert VESSELS == sorted(d.name for d in GENERATED.iterdir() if (d / "c").is_dir())
    assert {"open_frame_uuv", "rexrov"} <= set(VESSELS)


@pytest.mark.parametrize("vessel", VESSELS)
def test_firmware_test_program_passes_on_cortex_m4f(results, vessel):
    r = results[vessel]
    c = GENERATED / vessel / "c"
    functions = sizes.public_functions(c / f"{vessel}.h", vessel) + sizes.public_functions(c / f"{vessel}_analysis.h", vessel)
    assert r.passed, r.line() + "\n" + r.output
    assert r.returncode == 0 and r.failures == 0
    assert r.functions == len(functions) >= 24 and r.cases >= 8 * r.functions, r.output
    # the ELF really is Cortex-M4F, hard-float code
    attrs = run(["arm-none-eabi-readelf", "-A", str(r.elf)]).stdout
    for tag in ('Tag_CPU_name: "Cortex-M4"', "Tag_CPU_arch: v7E-M", "Tag_FP_arch: VFPv4-D16", "Tag_ABI_VFP_args: VFP registers", "Tag_ABI_HardFP_use: SP only"):
        assert tag in attrs, attrs


def _float_only_firmware(objs: list[Path], work: Path) -> Path:
    """A firmware ELF of library objects alone (no --gc-sections: every function stays in, with what it calls)."""
    main = work / "main.c"
    main.write_text("int main(void);\nint main(void)\n{\n    return 0;\n}\n")
    main_o = m4f.compile_c(main, work / "main.o")
    startup = m4f.compile_c(m4f.STARTUP, work / "startup.o")
    elf = work / f"{objs[0].stem}.elf"
    flags = [f for f in m4f.LINK_FLAGS if f != "-Wl,--gc-sections"]
    run([m4f.CC, *m4f.CPU_FLAGS, *flags, str(startup), str(main_o), *map(str, objs), "-lm", "-o", str(elf)])
    return elf


@pytest.mark.parametrize("vessel", VESSELS)
def test_firmware_float_elf_has_no_soft_double_helper(results, vessel, tmp_path):
    """The float libraries (lean and analysis) linked for the M4F at -Os, with newlib's libm: no double-precision helper anywhere."""
    objdir = results[vessel].elf.parent
    elf = _float_only_firmware([objdir / f"{vessel}_f32.o", objdir / f"{vessel}_analysis_f32.o"], tmp_path)
    syms = _symbols(elf)
    c = GENERATED / vessel / "c"
    functions = sizes.public_functions(c / f"{vessel}_f32.h", f"{vessel}_f32") + sizes.public_functions(c / f"{vessel}_analysis_f32.h", f"{vessel}_f32")
    assert len(functions) >= 24
    assert all(syms.get(f"{vessel}_f32_{fn}") == "T" for fn in functions), "a function is missing from the ELF"
    assert not [s for s in syms if SOFT_DOUBLE.match(s)], sorted(s for s in syms if SOFT_DOUBLE.match(s))
    # the same check finds the helpers in the double library (so it can fail)
    elf_d = _float_only_firmware([objdir / f"{vessel}.o"], tmp_path)
    assert {"__aeabi_dadd", "__aeabi_dmul"} <= set(_symbols(elf_d))


@pytest.mark.parametrize("vessel", VESSELS)
def test_firmware_library_objects_hold_code_only(results, vessel):
    """No .data or .bss in any library, and no .rodata except the sine-cosine helper's table (in every library whose
    functions take an angle), the series coefficients of the double-word sine and cosine (analysis libraries;
    docs/codegen.md, "Extended precision") and the control allocator's constant tables (facets, B, the stage-1
    factor, the limits) in the lean libraries of a craft with thrusters: the per-function .text of docs/firmware.md
    is the whole footprint, with those tables beside it (docs/firmware.md, "Code and stack size", "The control
    allocator")."""
    objdir = results[vessel].elf.parent
    allocator = m4f.has_allocator(vessel, GENERATED)
    lean = {vessel, f"{vessel}_f32"}
    for stem in m4f.library_stems(vessel):
        obj = objdir / f"{stem}.o"
        out = run(["arm-none-eabi-size", "-A", str(obj)]).stdout
        writable = [line for line in out.splitlines() if re.match(r"^\.(data|bss)\S*\s+[1-9]", line)]
        assert not writable, writable
        syms = run(["arm-none-eabi-nm", "--size-sort", str(obj)]).stdout.split("\n")
        tables = {line.split()[-1]: int(line.split()[0], 16) for line in syms if re.search(r" [rR] ", line)}
        sincos = f"{stem}_sincos_table_"
        scalar = 4 if stem.endswith("_f32") else 8
        source = (GENERATED / vessel / "c" / f"{stem}.c").read_text()
        expect_sincos = f"{stem}_sincos_(" in source
        assert (sincos in tables) == expect_sincos, (stem, sorted(tables))
        if expect_sincos:
            assert tables.pop(sincos) == 64 * 2 * scalar
        series = {t: tables.pop(t) for t in (f"{stem}_DW_SIN_", f"{stem}_DW_COS_") if t in tables}
        assert bool(series) == (f"{stem}_DW_SIN_[" in source) == (stem not in lean), (stem, sorted(series))
        assert bool(tables) == (allocator and stem in lean), (stem, sorted(tables))
        assert all("_alloc_" in t for t in tables), tables
        rodata = sum(int(line.split()[1]) for line in out.splitlines() if re.match(r"^\.rodata\S*\s+[1-9]", line))
        assert rodata == sum(tables.values()) + sum(series.values()) + (64 * 2 * scalar if expect_sincos else 0), (stem, out)
        assert sum(sizes.section_sizes(obj).values()) > 1000


def test_open_frame_uuv_controllers_meet_the_size_goals(results):
    """Per-function .text (the size of section .text.<fn>, -ffunction-sections, arm-none-eabi-size -A) at -Os."""
    obj = results["open_frame_uuv"].elf.parent / "open_frame_uuv_f32.o"
    text = sizes.section_sizes(obj)
    stack = sizes.stack_sizes(obj.with_suffix(".su"))  # raises unless every frame is static
    for fn, goal in TEXT_GOAL.items():
        size = text[f"open_frame_uuv_f32_{fn}"]
        assert 256 < size <= goal, f"{fn}: {size} B of .text (goal {goal} B)"
        assert stack[f"open_frame_uuv_f32_{fn}"] <= 512
    functions = sizes.public_functions(GENERATED / "open_frame_uuv" / "c" / "open_frame_uuv_f32.h", "open_frame_uuv_f32")
    assert {f"open_frame_uuv_f32_{fn}" for fn in functions} <= set(text)


def _corrupt(src: str, function: str, factor: float, suffix: str) -> tuple[str, str]:
    """src with the first long literal of function (or the first function after it that has one) scaled by factor."""
    start = src.index(f"int {function}(")
    m = re.compile(rf"(?<![\w.])(\d+\.\d{{5,}}(?:e[-+]?\d+)?){suffix}").search(src, start)
    assert m, "no long literal"
    hit = re.findall(r"^int (\w+)\(", src[: m.start()], flags=re.M)[-1]
    literal = repr(float(m.group(1)) * factor)
    return src[: m.start()] + literal + suffix + src[m.end() :], hit


def _python() -> str:
    venv = ROOT / ".venv" / "bin" / "python"
    return str(venv) if venv.exists() else sys.executable


def _firmware_cli(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([_python(), "-m", "firmware", *args], cwd=ROOT, capture_output=True, text=True, env=env, timeout=600)


@pytest.mark.parametrize(("precision", "factor"), [("double", 1 + 3e-11), ("float", 1 + 2e-4)])
def test_firmware_test_detects_a_wrong_constant(precision, factor, tmp_path):
    """One literal of one library changed slightly: make firmware-test must report the failure and exit 1."""
    _require_m4f()
    vessel = "open_frame_uuv"
    stem = vessel if precision == "double" else f"{vessel}_f32"
    src_dir = tmp_path / "generated" / vessel / "c"
    shutil.copytree(GENERATED / vessel / "c", src_dir)
    path = src_dir / f"{stem}.c"
    text, fn = _corrupt(path.read_text(), f"{stem}_tau_body", factor, "f" if precision == "float" else "")
    path.write_text(text)
    proc = _firmware_cli("--generated", str(tmp_path / "generated"), "-j", "1")
    fn = fn[len(stem) + 1 :]
    assert proc.returncode == 1, proc.stdout
    assert re.search(rf"^{vessel}\s+double\+float\s+-Os\s+FAIL\s+28 functions, 508 cases, [1-9]\d* failure\(s\), exit status 1", proc.stdout, re.M), proc.stdout
    assert f"FAIL {fn} case" in proc.stdout and f"{precision} result" in proc.stdout, proc.stdout
    assert proc.stdout.rstrip().endswith("0 passed, 1 failed"), proc.stdout


def test_firmware_cli_passes_and_prints_the_closing_line():
    _require_m4f()
    proc = _firmware_cli("--vessel", "open_frame_uuv", "-j", "1")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.strip().splitlines()
    assert re.match(r"open_frame_uuv\s+double\+float\s+-Os\s+PASS\s+28 functions, 508 cases, 0 failure\(s\), exit status 0", lines[0]), lines
    assert lines[-1] == "1 passed, 0 failed"


@pytest.mark.parametrize("ci", ["true", ""])
def test_firmware_cli_without_the_tools(ci, tmp_path):
    """No cross compiler or QEMU on PATH: one clear line; exit status 1 under CI=true, 0 (skipped) otherwise."""
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["PATH"] = str(tmp_path)  # an empty folder
    if ci:
        env["CI"] = ci
    proc = _firmware_cli(env=env)
    lines = proc.stdout.strip().splitlines()
    assert len(lines) == 1 and "arm-none-eabi-gcc, qemu-system-arm not installed" in lines[0], proc.stdout
    assert "apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm" in lines[0]
    if ci:
        assert proc.returncode == 1 and "FAILED" in lines[0]
    else:
        assert proc.returncode == 0 and "SKIPPED" in lines[0]


@pytest.mark.parametrize("case", ["missing folder", "empty folder", "unknown vessel", "one unknown among known"])
@pytest.mark.parametrize("ci", ["true", ""])
def test_firmware_cli_fails_when_it_would_check_nothing(case, ci, tmp_path):
    """A run that checks no vessel is a failure, with one line naming the folder or the vessel, whether or not
    the tools are installed (PATH is an empty folder here, so nothing can be built either)."""
    empty = tmp_path / "empty"
    empty.mkdir()
    args = {
        "missing folder": ["--generated", str(tmp_path / "absent")],
        "empty folder": ["--generated", str(empty)],
        "unknown vessel": ["--vessel", "no_such_craft"],
        "one unknown among known": ["--generated", str(GENERATED), "--vessel", "open_frame_uuv", "--vessel", "no_such_craft"],
    }[case]
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["PATH"] = str(empty)
    if ci:
        env["CI"] = ci
    proc = _firmware_cli(*args, env=env)
    lines = proc.stdout.strip().splitlines()
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert len(lines) == 1 and lines[0].startswith("firmware-test: FAILED: ") and proc.stderr == "", proc.stdout + proc.stderr
    named = "no_such_craft" if case in ("unknown vessel", "one unknown among known") else args[1]
    assert named in lines[0], lines[0]


STARTUP_PROGRAM = r"""
/* Checks what startup.S must do before main: .data initialised, .bss zeroed, FPU on. */
#include "semihost.h"
static int initialised[64] = {1, 2, 3};
static int zeroed[4096];
static volatile float f_in = 1.5f;
int main(void);
int main(void)
{
    int i, bad = 0;
    bad |= (initialised[0] != 1 || initialised[2] != 3 || initialised[63] != 0);
    for (i = 0; i < 4096; ++i) {
        bad |= (zeroed[i] != 0);
    }
    bad |= (f_in * 2.0f != 3.0f); /* a VFP instruction: faults (exit 131) if CPACR was not set */
#ifdef FAULT
    ((void (*)(void))0x30000001u)(); /* execute from unmapped memory: HardFault */
#endif
    semihost_write0("startup ok\n");
    return bad ? 1 : STATUS;
}
"""


@pytest.mark.parametrize(
    ("defines", "status", "output"),
    [(["-DSTATUS=0"], 0, "startup ok"), (["-DSTATUS=42"], 42, "startup ok"), (["-DSTATUS=0", "-DFAULT"], 131, "unexpected exception")],
)
def test_startup_code(defines, status, output, tmp_path):
    """main's return value is the exit status of QEMU; .data/.bss are set up; a fault ends the run with 128 + 3."""
    _require_m4f()
    src = tmp_path / "prog.c"
    src.write_text(STARTUP_PROGRAM)
    obj = m4f.compile_c(src, tmp_path / "prog.o", include=[m4f.FIRMWARE], extra=["-Wno-float-equal", *defines])
    elf = m4f.link([obj], tmp_path / "prog.elf")
    r = m4f.run_elf(elf, timeout=60)
    assert not r.timed_out and r.returncode == status, r
    assert output in r.stdout, r.stdout
    assert "startup ok" not in r.stdout or "-DFAULT" not in defines


def _summary(text: str) -> dict[str, int]:
    m = re.search(
        r"^firmware_loop: (\d+) ticks, (\d+) ok, (\d+) rejected \(last status (-?\d+)\), (\d+) saturated, \|e\| (\d+) -> (\d+) mm, peak thrust \[(\d+) (\d+) (\d+)\]$",
        text,
        re.M,
    )
    assert m, text
    keys = ("ticks", "ok", "rejected", "status", "saturated", "e_first", "e_last", "peak0", "peak1", "peak2")
    return dict(zip(keys, map(int, m.groups())))


def _check_loop_output(text: str) -> dict[str, int]:
    s = _summary(text)
    limits = [round(float(x)) for x in re.search(r"TAU_LIMIT\[DOF\] = \{([^}]*)\}", (EXAMPLE / "main.c").read_text()).group(1).replace("f", "").split(",")]
    header = (GENERATED / "open_frame_uuv" / "c" / "open_frame_uuv.h").read_text()
    nonfinite = int(re.search(r"#define OPEN_FRAME_UUV_ERR_NONFINITE \((-\d+)\)", header).group(1))
    assert s["ticks"] == 400 and s["ok"] == 399 and s["rejected"] == 1 and s["status"] == nonfinite, s
    assert re.search(rf"^tick 100: tau_body status {nonfinite}, zero thrust$", text, re.M), text
    # a large initial error: the first command saturates, and saturation releases as the craft closes in
    first = re.search(r"^tick 0: \|e\| (\d+) mm, tau \[(-?\d+) (-?\d+) (-?\d+)\], thrust \[(-?\d+) (-?\d+) (-?\d+)\] saturated$", text, re.M)
    assert first, text
    tau, thrust = list(map(int, first.groups()[1:4])), list(map(int, first.groups()[4:7]))
    for t, u, lim in zip(tau, thrust, limits):
        assert u == (max(-lim, min(lim, t))), (tau, thrust, limits)
    assert any(abs(t) > lim for t, lim in zip(tau, limits))
    assert 0 < s["saturated"] < 100, s
    assert [s["peak0"], s["peak1"], s["peak2"]] == limits  # every DOF saturated at some tick, never beyond
    # and it converges to the circle (certified rate 0.2 1/s, 20 s)
    assert s["e_first"] > 2000 and s["e_last"] <= 20, s
    return s


def test_example_loop_host_build(tmp_path):
    """The example with the host gcc and the firmware warning set: builds cleanly, runs, saturates, converges."""
    require_tool("gcc")
    c = GENERATED / "open_frame_uuv" / "c"
    exe = tmp_path / "loop"
    run(
        [
            "gcc",
            *C_FLAGS,
            "-O2",
            f"-I{c}",
            f"-I{EXAMPLE}",
            str(EXAMPLE / "main.c"),
            str(EXAMPLE / "board_stub.c"),
            str(c / "open_frame_uuv_f32.c"),
            "-lm",
            "-o",
            str(exe),
        ]
    )
    _check_loop_output(run([str(exe)]).stdout)


def test_example_loop_on_cortex_m4f_under_qemu(tmp_path):
    """The example for the M4F (-Os, semihosting console): same behaviour; no heap, no stdio, no soft double in the ELF."""
    _require_m4f()
    c = GENERATED / "open_frame_uuv" / "c"
    inc = [c, EXAMPLE, m4f.FIRMWARE]
    objs = [m4f.compile_c(EXAMPLE / f"{n}.c", tmp_path / f"{n}.o", include=inc, extra=["-DBOARD_SEMIHOSTING"]) for n in ("main", "board_stub")]
    objs.append(m4f.compile_c(c / "open_frame_uuv_f32.c", tmp_path / "open_frame_uuv_f32.o", include=[c]))
    elf = m4f.link(objs, tmp_path / "firmware_loop.elf")
    r = m4f.run_elf(elf, timeout=60)
    assert not r.timed_out and r.returncode == 0, r
    _check_loop_output(r.stdout)
    syms = _symbols(elf)
    assert not [s for s in syms if SOFT_DOUBLE.match(s)], sorted(s for s in syms if SOFT_DOUBLE.match(s))
    assert not HEAP_OR_STDIO & set(syms), sorted(HEAP_OR_STDIO & set(syms))
    assert syms.get("open_frame_uuv_f32_tau_body") == "T" and "sinf" in syms
    for su in ("main.su", "board_stub.su"):
        assert all(line.endswith("\tstatic") for line in (tmp_path / su).read_text().splitlines())
