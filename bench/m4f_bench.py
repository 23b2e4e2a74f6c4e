"""Instructions per call on a Cortex-M4F: the generated float C, CasADi's float C and SymForce's float C++.

For one vessel, :func:`build` writes into a work folder CasADi's C (``casadi_real=float``, one file per
function, from bench/casadi_peer.py), takes SymForce's headers (if given) and writes a C++ harness that
links them with the generated float libraries (``<v>_f32.c``, ``<v>_analysis_f32.c``). Every file is
compiled by arm-none-eabi-gcc / arm-none-eabi-g++ 12 with the same flags: the core of firmware/m4f.py
(``-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16``) and :data:`OPT_FLAGS` (-O2), C as
``-std=c99``, C++ as ``-std=c++17 -fno-exceptions -fno-rtti`` (Eigen 3.4 headers, newlib's libstdc++).
The ELF runs on QEMU's mps2-an386 board with semihosting (firmware/m4f.py), with ``-icount shift=0``.

The count: with ``-icount shift=0`` QEMU advances its virtual clock by exactly 1 ns per executed
instruction, and the SysTick of the board counts its 25 MHz CPU clock from that virtual clock, so one
SysTick tick is 40 executed instructions. The harness reads SysTick's current value before and after a
loop of CALLS calls (cycling the 8 test vectors of test_<v>_vectors.h) and subtracts the same loop
around an empty function (the loop overhead): instructions per call = 40 x ticks / CALLS, to
40 / CALLS. QEMU counts instructions, not cycles (it models no pipeline, wait states or FPU latencies).

Two checks guard the method, and :func:`measure` refuses a run that fails either: the calibration (a
function of NOP_BLOCK nop instructions called NOP_CALLS times must count NOP_BLOCK + 2 instructions per
call, the bl and the bx lr included, to one tick) and determinism (a second run of the same ELF gives the same ticks for every loop). Before
counting, the ELF prints every implementation's outputs at the 8 test vectors; :func:`check` compares them
with the generator's double reference outputs (relative 1e-4 in float).

Besides the counts, per function: code bytes (``nm --size`` of the entry point and the file-local
functions it calls), stack bytes (``-fstack-usage``, the frames along that call chain), and the calls into
libm and libgcc's software floating point found in the disassembly (straight-line code: one call site is
one call per evaluation), each priced by the measured instructions per call of that helper.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np
from marine_ph.codegen.sincos import FLOAT_DESIGN

from bench.c_bench import GAINS, INPUTS, SF_FILES, SF_NAMES, out_shape
from bench.casadi_peer import FUNCTIONS
from firmware import m4f

ROOT = Path(__file__).resolve().parent.parent
OPT_FLAGS = ("-O2", "-ffunction-sections", "-fdata-sections", "-fstack-usage")
C_FLAGS = ("-std=c99",)
CXX_FLAGS = ("-std=c++17", "-fno-exceptions", "-fno-rtti", "-fno-threadsafe-statics", "-I/usr/include/eigen3")
CXX = "arm-none-eabi-g++"
#: QEMU's flag for deterministic instruction counting: 2^0 ns of virtual time per instruction.
ICOUNT = ("-icount", "shift=0")
#: mps2-an386 clocks SysTick (CLKSOURCE = processor clock) at 25 MHz: 40 ns, i.e. 40 instructions under ICOUNT.
INSTRUCTIONS_PER_TICK = 40
CALLS = 400
NOP_BLOCK = 1000
NOP_CALLS = 200
IMPLS = ("ours", "casadi", "symforce")
#: One control step, in order: the functions a 100 Hz loop calls once per period (each by its own entry of INPUTS).
CONTROL_STEP = ("tau_body", "tau_inertial")
#: The whole step of a vehicle's loop, ours only (the peers have no reference filter): the generated reference filter
#: (one 10 ms step towards a setpoint), then both laws. The loop of firmware/pil_loop.c calls the same functions.
FULL_STEP = ("reference_step", *CONTROL_STEP)
#: The reference filter's step in the harness (the 100 Hz period).
REFERENCE_DT = "0.01f"
#: For a craft with thrusters the whole step ends with the allocator, on the inertial law's force.
ALLOCATE = "allocate"
#: The double and float libm and libgcc helpers whose cost per call the harness measures.
HELPERS = {
    "sin": "s += sin(hd[k & 7])",
    "cos": "s += cos(hd[k & 7])",
    "tan": "s += tan(hd[k & 7])",
    "floor": "s += floor(hd[k & 7])",
    "sinf": "t += sinf(hf[k & 7])",
    "cosf": "t += cosf(hf[k & 7])",
    "tanf": "t += tanf(hf[k & 7])",
    "floorf": "t += floorf(hf[k & 7])",
    "__aeabi_dmul": "hd2[k & 7] = hd[k & 7] * hd[(k + 1) & 7]",
    "__aeabi_dadd": "hd2[k & 7] = hd[k & 7] + hd[(k + 1) & 7]",
    "__aeabi_ddiv": "hd2[k & 7] = hd[k & 7] / hd[(k + 1) & 7]",
    "__aeabi_f2d": "hd2[k & 7] = (double)hf[k & 7]",
    "__aeabi_d2f": "hf2[k & 7] = (float)hd[k & 7]",
}
FLOAT_RTOL = 1e-4


def missing_tools() -> list[str]:
    """What the on-target count needs and is not installed; empty when all is."""
    missing = m4f.missing_tools()
    if shutil.which(CXX) is None:
        missing.append(CXX)
    else:
        probe = subprocess.run([CXX, *m4f.CPU_FLAGS, "-print-file-name=libstdc++.a"], capture_output=True, text=True).stdout.strip()
        if not Path(probe).is_absolute():
            missing.append("libstdc++ for newlib (Debian libstdc++-arm-none-eabi-newlib)")
    if not Path("/usr/include/eigen3/Eigen/Core").exists():
        missing.append("Eigen 3 headers (Debian libeigen3-dev)")
    return missing


def entry(impl: str, vessel: str, fn: str) -> str:
    """The symbol of one implementation's entry point in the ELF."""
    return {"ours": f"{vessel}_f32_{fn}", "casadi": f"peerf_{fn}", "symforce": f"sf_{fn}_f"}[impl]


def casadi_sources(functions: dict[str, ca.Function], fns: tuple[str, ...], work: Path) -> list[str]:
    """CasADi's float C, one file per function (so that its code bytes are that file's)."""
    files = []
    for fn in fns:
        cg = ca.CodeGenerator(f"peerf_{fn}.c", {"casadi_real": "float"})
        cg.add(functions[fn])
        cg.generate(str(work) + "/")
        files.append(f"peerf_{fn}.c")
    return files


def _layout(fn: str, n: int) -> list[tuple[str, int, int]]:
    """(input, offset, size) in the packed row-major input record of fn (the order of the test vectors)."""
    out, off = [], 0
    for i in INPUTS[fn]:
        size = n * n if i in GAINS else n
        out.append((i, off, size))
        off += size
    return out


def harness(vessel: str, n: int, fns: tuple[str, ...], impls: tuple[str, ...], work_sizes: dict[str, tuple[int, int]]) -> str:
    """The C++ source of the on-target program: prints outputs, then the SysTick ticks of every loop."""
    stem = f"{vessel}_f32"
    gt = f"{stem}_gains_t"
    L: list[str] = []
    add = L.append
    add("#include <math.h>\n#include <stdint.h>\n#include <stdio.h>\n#include <string.h>")
    if "symforce" in impls:
        add("#include <Eigen/Core>")
        for fn in fns:
            add(f'#include "sf/{SF_FILES[fn]}"')
    add(f'extern "C" {{\n#include "{vessel}_analysis_f32.h"\n}}')
    add(f'#include "test_{vessel}_vectors.h"')
    add(f"static const int N = {n};\ntypedef long long int cint;")
    add("#define SYST_CSR (*(volatile uint32_t *)0xE000E010)\n#define SYST_RVR (*(volatile uint32_t *)0xE000E014)")
    add("#define SYST_CVR (*(volatile uint32_t *)0xE000E018)")
    add("static uint32_t t_start;")
    add("static inline void tick_start(void) { SYST_CSR = 0; SYST_RVR = 0xFFFFFF; SYST_CVR = 0; SYST_CSR = 5; t_start = SYST_CVR; }")
    add("static inline uint32_t tick_stop(void) { uint32_t b = SYST_CVR; SYST_CSR = 0; return (t_start - b) & 0xFFFFFF; }")
    add("static void report(const char *what, uint32_t ticks, int calls) { printf(\"ticks %s %lu %d\\n\", what, (unsigned long)ticks, calls); }")
    add("extern \"C\" __attribute__((noinline)) int empty_call(int k) { __asm__ volatile(\"\" ::: \"memory\"); return k & 0; }")
    add(f"extern \"C\" __attribute__((noinline)) void nop_block(void) {{ __asm__ volatile(\".rept {NOP_BLOCK}\\n nop\\n.endr\"); }}")
    if "symforce" in impls:
        add("struct SfCase { Eigen::Matrix<float, N, 1> v[5]; Eigen::Matrix<float, N, N> m[3]; };")
    for fn in fns:
        lay = _layout(fn, n)
        total = sum(s for _, _, s in lay)
        rows, cols = out_shape(fn, n)
        size = rows * cols
        add(f"static float in_{fn}[8][{total}]; static float cin_{fn}[8][{total}]; static {gt} g_{fn}[8];")
        add(f"static const float *cargs_{fn}[8][8]; static float out_{fn}[{size}]; static float *cres_{fn}[1] = {{out_{fn}}};")
        if "casadi" in impls:
            iw, w = work_sizes[fn]
            add(f'extern "C" int peerf_{fn}(const float **arg, float **res, cint *iw, float *w, int mem);')
            add(f"static cint iw_{fn}[{max(iw, 1)}]; static float w_{fn}[{max(w, 1)}];")
        args = [f"in[k & 7] + {off}" for i, off, _ in lay if i not in GAINS]
        call = f"{stem}_{fn}({', '.join(a.replace('in[', f'in_{fn}[') for a in args)}{f', &g_{fn}[k & 7]' if fn.startswith('tau') else ''}, out_{fn})"
        stmts = {"ours": f"s += {call}"}
        if "casadi" in impls:
            stmts["casadi"] = f"s += peerf_{fn}(cargs_{fn}[k & 7], cres_{fn}, iw_{fn}, w_{fn}, 0)"
        if "symforce" in impls:
            sfargs, vi, mi = [], 0, 0
            for i, _, _ in lay:
                if i in GAINS:
                    sfargs.append(f"c.m[{mi}]")
                    mi += 1
                else:
                    sfargs.append(f"c.v[{vi}]")
                    vi += 1
            add(f"typedef Eigen::Matrix<float, {rows}, {cols}> SfOut_{fn};")
            add(f"static SfCase sc_{fn}[8]; static SfOut_{fn} so_{fn};")
            add(
                f'extern "C" __attribute__((noipa)) void sf_{fn}_f(const SfCase &c, SfOut_{fn} *out) '
                f"{{ *out = sym::{SF_NAMES[fn]}<float>({', '.join(sfargs)}); }}"
            )
            stmts["symforce"] = f"sf_{fn}_f(sc_{fn}[k & 7], &so_{fn})"
        add(f"#define STMT_{fn}_ours {stmts['ours']}")
        for impl in impls[1:]:
            add(f"#define STMT_{fn}_{impl} {stmts[impl]}")
        add(f"static void setup_{fn}(void) {{")
        add("    for (int k = 0; k < 8; ++k) {")
        add(f"        for (int i = 0; i < {total}; ++i) in_{fn}[k][i] = (float)tv_{fn}_in[k * {total} + i];")
        for argi, (i, off, _) in enumerate(lay):
            if i in GAINS:
                add(f"        for (int i = 0; i < N; ++i) for (int j = 0; j < N; ++j) cin_{fn}[k][{off} + j * N + i] = in_{fn}[k][{off} + i * N + j];")
                add(f"        memcpy(g_{fn}[k].{i}, &in_{fn}[k][{off}], sizeof(g_{fn}[k].{i}));")
            else:
                add(f"        for (int i = 0; i < N; ++i) cin_{fn}[k][{off} + i] = in_{fn}[k][{off} + i];")
            add(f"        cargs_{fn}[k][{argi}] = &cin_{fn}[k][{off}];")
        if "symforce" in impls:
            vi = mi = 0
            for i, off, _ in lay:
                if i in GAINS:
                    add(f"        for (int i = 0; i < N; ++i) for (int j = 0; j < N; ++j) sc_{fn}[k].m[{mi}](i, j) = in_{fn}[k][{off} + i * N + j];")
                    mi += 1
                else:
                    add(f"        for (int i = 0; i < N; ++i) sc_{fn}[k].v[{vi}](i) = in_{fn}[k][{off} + i];")
                    vi += 1
        add("    }\n}")
        add(f"static void print_{fn}(void) {{ int s = 0;")
        add("    for (int k = 0; k < 8; ++k) {")
        add(f'        STMT_{fn}_ours; printf("out ours {fn} %d", k); for (int i = 0; i < {size}; ++i) printf(" %.9g", (double)out_{fn}[i]); printf("\\n");')
        if "casadi" in impls:
            add(f'        STMT_{fn}_casadi; printf("out casadi {fn} %d", k);')
            add(f'        for (int i = 0; i < {rows}; ++i) for (int j = 0; j < {cols}; ++j) printf(" %.9g", (double)out_{fn}[j * {rows} + i]); printf("\\n");')
        if "symforce" in impls:
            add(f'        STMT_{fn}_symforce; printf("out symforce {fn} %d", k);')
            add(f'        for (int i = 0; i < {rows}; ++i) for (int j = 0; j < {cols}; ++j) printf(" %.9g", (double)so_{fn}(i, j)); printf("\\n");')
        add('    }\n    if (s != 0) printf("nonzero return %d\\n", s);\n}')
    full = all(fn in fns for fn in CONTROL_STEP)
    allocator = full and m4f.has_allocator(vessel, ROOT / "generated")
    if full:
        # setpoints: the 8 test poses of tau_body (eta, its first input), visited in turn, so the filter always moves
        add(f"static {stem}_reference_t ref_state; static float ref_eta_d[{n}], ref_eta_d_dot[{n}], ref_eta_d_ddot[{n}];")
        add(
            f"#define STMT_reference_step_ours s += {stem}_reference_step(&ref_state, in_tau_body[k & 7], {REFERENCE_DT}, "
            "ref_eta_d, ref_eta_d_dot, ref_eta_d_ddot)"
        )
        if allocator:
            # SATURATED (positive) is a valid outcome: only an error counts against the run
            up = stem.upper()
            add(f"static float alloc_u[{up}_THRUSTERS], alloc_tau[{n}], alloc_att[{n}];")
            add(f"#define STMT_{ALLOCATE}_ours s += ({stem}_allocate(out_tau_inertial, alloc_u, alloc_tau) < 0)")
            # an attainable force: B u at half of every upper limit (inside the box, since min <= 0 <= max)
            add(f"static const float alloc_B[{n} * {up}_THRUSTERS] = {up}_THRUST_CONFIGURATION;")
            add(f"static const float alloc_max[{up}_THRUSTERS] = {up}_THRUST_MAX;")
            add("static void setup_attainable(void) {")
            add(f"    for (int i = 0; i < {n}; ++i) {{ float t = 0.0f; for (int j = 0; j < {up}_THRUSTERS; ++j) {{")
            add(f"        t += alloc_B[i * {up}_THRUSTERS + j] * 0.5f * alloc_max[j]; }} alloc_att[i] = t; }}")
            add("}")
            add(f"#define STMT_{ALLOCATE}_attainable_ours s += ({stem}_allocate(alloc_att, alloc_u, alloc_tau) != 0)")
    add("static volatile double hd[8] = {0.3, -1.2, 2.9, -0.05, 1.7, -2.4, 0.9, 3.1}; static volatile double hd2[8];")
    add("static volatile float hf[8] = {0.3f, -1.2f, 2.9f, -0.05f, 1.7f, -2.4f, 0.9f, 3.1f}; static volatile float hf2[8];")
    add("int main(void) {")
    add("    int s = 0; double sd = 0; float sf = 0; (void)sd; (void)sf;")
    for fn in fns:
        add(f"    setup_{fn}();")
    for fn in fns:
        add(f"    print_{fn}();")
    add(f"    const int calls = {CALLS};")
    add('    for (int rep = 0; rep < 2; ++rep) { tick_start(); for (int k = 0; k < calls; ++k) { s += empty_call(k); } report("empty", tick_stop(), calls); }')
    add(f'    tick_start(); for (int k = 0; k < {NOP_CALLS}; ++k) {{ nop_block(); s += empty_call(k); }} report("nop", tick_stop(), {NOP_CALLS});')
    for fn in fns:
        for impl in impls:
            add(f'    tick_start(); for (int k = 0; k < calls; ++k) {{ STMT_{fn}_{impl}; }} report("{impl} {fn}", tick_stop(), calls);')
    step = [fn for fn in CONTROL_STEP if fn in fns]
    if step == list(CONTROL_STEP):
        for impl in impls:
            body = " ".join(f"STMT_{fn}_{impl};" for fn in step)
            add(f'    tick_start(); for (int k = 0; k < calls; ++k) {{ {body} }} report("{impl} step", tick_stop(), calls);')
    if full:
        add(f"    s += {stem}_reference_init(&ref_state, in_tau_body[0]);")
        add('    tick_start(); for (int k = 0; k < calls; ++k) { STMT_reference_step_ours; } report("ours reference_step", tick_stop(), calls);')
        step = (*FULL_STEP, ALLOCATE) if allocator else FULL_STEP
        if allocator:
            add(f'    tick_start(); for (int k = 0; k < calls; ++k) {{ STMT_{ALLOCATE}_ours; }} report("ours {ALLOCATE}", tick_stop(), calls);')
            add("    setup_attainable();")
            add(
                f"    tick_start(); for (int k = 0; k < calls; ++k) {{ STMT_{ALLOCATE}_attainable_ours; }} "
                f'report("ours {ALLOCATE} attainable", tick_stop(), calls);'
            )
        body = " ".join(f"STMT_{fn}_ours;" for fn in step)
        add(f'    tick_start(); for (int k = 0; k < calls; ++k) {{ {body} }} report("ours full step", tick_stop(), calls);')
    add("    { double s2 = 0; float t = 0; (void)s2; (void)t;")
    for name, stmt in HELPERS.items():
        st = stmt.replace("s +=", "s2 +=")
        add(f'      tick_start(); for (int k = 0; k < calls; ++k) {{ {st}; s += empty_call(k); }} report("helper {name}", tick_stop(), calls);')
    add('      printf("sink %g %g\\n", s2, (double)t); }')
    add('    printf("done %d\\n", s);\n    return 0;\n}')
    return "\n".join(L) + "\n"


@dataclass
class Build:
    """A built on-target program for one vessel."""

    vessel: str
    n: int
    fns: tuple[str, ...]
    impls: tuple[str, ...]
    work: Path
    elf: Path
    objects: dict[str, Path] = field(default_factory=dict)


def _compile(cc: str, flags: tuple[str, ...], src: Path, obj: Path, include: list[Path]) -> Path:
    cmd = [cc, *m4f.CPU_FLAGS, *OPT_FLAGS, *flags, *(f"-I{d}" for d in include), "-c", str(src), "-o", str(obj)]
    proc = subprocess.run(cmd, cwd=obj.parent, capture_output=True, text=True)
    if proc.returncode != 0:
        raise m4f.BuildError(f"{' '.join(cmd)}\n{proc.stdout}{proc.stderr}")
    return obj


def build(
    vessel: str,
    n: int,
    work: Path,
    casadi_fns: dict[str, ca.Function] | None = None,
    sf_dir: Path | None = None,
    fns: tuple[str, ...] = FUNCTIONS,
    generated: Path = ROOT / "generated",
) -> Build:
    """Write and build the on-target program of ``vessel`` in ``work`` (CasADi peer Functions named peerf_<fn>)."""
    work.mkdir(parents=True, exist_ok=True)
    for f in (generated / vessel / "c").iterdir():
        shutil.copy(f, work / f.name)
    impls = ("ours",) + (("casadi",) if casadi_fns else ()) + (("symforce",) if sf_dir is not None else ())
    sources = [f"{vessel}_f32.c", f"{vessel}_analysis_f32.c"]
    sizes: dict[str, tuple[int, int]] = {}
    if casadi_fns:
        sources += casadi_sources(casadi_fns, fns, work)
        sizes = {fn: (int(casadi_fns[fn].sz_iw()), int(casadi_fns[fn].sz_w())) for fn in fns}
    if sf_dir is not None:
        shutil.copytree(sf_dir, work / "sf", dirs_exist_ok=True)
    (work / "harness.cpp").write_text(harness(vessel, n, fns, impls, sizes))
    b = Build(vessel, n, fns, impls, work, work / f"m4f_{vessel}.elf")
    for src in sources:
        b.objects[src] = _compile(m4f.CC, C_FLAGS, work / src, work / (src[:-2] + ".o"), [work])
    b.objects["harness.cpp"] = _compile(CXX, CXX_FLAGS, work / "harness.cpp", work / "harness.o", [work])
    startup = m4f.compile_c(m4f.STARTUP, work / "startup.o")
    cmd = [CXX, *m4f.CPU_FLAGS, *m4f.LINK_FLAGS, f"-Wl,-Map={b.elf.with_suffix('.map')}", str(startup), *map(str, b.objects.values()), "-lm", "-o", str(b.elf)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise m4f.BuildError(f"{' '.join(cmd)}\n{proc.stdout}{proc.stderr}")
    return b


@dataclass
class Run:
    """One run of the program: outputs per (impl, fn) and SysTick ticks per loop label."""

    outputs: dict[tuple[str, str], np.ndarray]
    ticks: dict[str, tuple[int, int]]
    stdout: str


def run(b: Build, icount: bool = True) -> Run:
    """Run the ELF under QEMU (with ICOUNT unless told otherwise) and parse its output."""
    proc = subprocess.run(
        [m4f.QEMU, *m4f.QEMU_FLAGS, *(ICOUNT if icount else ()), "-kernel", str(b.elf)],
        capture_output=True,
        text=True,
        timeout=m4f.RUN_TIMEOUT,
        stdin=subprocess.DEVNULL,
    )
    if proc.returncode != 0 or "done 0" not in proc.stdout:
        raise RuntimeError(f"{b.elf.name}: exit status {proc.returncode}\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    rows: dict[tuple[str, str], list[list[float]]] = {}
    ticks: dict[str, tuple[int, int]] = {}
    for line in proc.stdout.splitlines():
        parts = line.split()
        if parts[:1] == ["out"]:
            rows.setdefault((parts[1], parts[2]), []).append([float(x) for x in parts[4:]])
        elif parts[:1] == ["ticks"]:
            ticks[" ".join(parts[1:-2])] = (int(parts[-2]), int(parts[-1]))
    return Run({k: np.array(v) for k, v in rows.items()}, ticks, proc.stdout)


def per_call(r: Run, label: str) -> float:
    """Instructions per call of one loop, the empty loop's subtracted."""
    ticks, calls = r.ticks[label]
    empty, ecalls = r.ticks["empty"]
    if ticks >= 0xF00000:
        raise RuntimeError(f"{label}: {ticks} ticks, near SysTick's 24-bit range")
    return INSTRUCTIONS_PER_TICK * (ticks / calls - empty / ecalls)


def calibration_error(r: Run) -> float:
    """Counted minus expected instructions per call of nop_block: NOP_BLOCK nops, its bl and its bx lr
    (within 40 / NOP_CALLS when the method holds)."""
    return per_call(r, "nop") - (NOP_BLOCK + 2)


def calibrated(r: Run) -> bool:
    """The nop loop counts NOP_BLOCK instructions per call to one SysTick tick, and the empty loop counts something."""
    return r.ticks["empty"][0] > 0 and abs(calibration_error(r)) <= INSTRUCTIONS_PER_TICK / NOP_CALLS


def check(b: Build, r: Run, generated: Path = ROOT / "generated") -> dict[tuple[str, str], float]:
    """Relative difference (max abs / max abs reference) of every output printed on the target from the
    generator's double reference outputs; raises above FLOAT_RTOL."""
    header = (generated / b.vessel / "c" / f"test_{b.vessel}_vectors.h").read_text()
    errs = {}
    for fn in b.fns:
        m = re.search(rf"tv_{fn}_out\[\] = \{{(.*?)\}};", header, re.S)
        if m is None:
            raise ValueError(f"no tv_{fn}_out in the test vectors")
        ref = np.array([float(x) for x in m.group(1).replace("\n", " ").split(",") if x.strip()]).reshape(8, -1)
        for impl in b.impls:
            got = r.outputs[impl, fn]
            err = float(np.max(np.abs(got - ref)) / max(float(np.max(np.abs(ref))), 1e-30))
            errs[impl, fn] = err
            if not err <= FLOAT_RTOL:
                raise AssertionError(f"{b.vessel}: {impl} {fn} on the M4F differs from the reference by {err:.3g} > {FLOAT_RTOL:g}")
    return errs


def _disassembly(elf: Path) -> dict[str, list[str]]:
    """Symbol -> its instruction lines (objdump -d, no raw bytes)."""
    out = subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)], capture_output=True, text=True, check=True).stdout
    funcs: dict[str, list[str]] = {}
    cur = None
    for line in out.splitlines():
        m = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if m:
            cur = m.group(1)
            funcs[cur] = []
        elif cur and re.match(r"^\s+[0-9a-f]+:\t", line):
            funcs[cur].append(line.split("\t", 1)[1])
    return funcs


def _symbol_sizes(elf: Path) -> dict[str, int]:
    out = subprocess.run(["arm-none-eabi-nm", "--size-sort", "-S", str(elf)], capture_output=True, text=True, check=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "tTwW":
            sizes[parts[3]] = int(parts[1], 16)
    return sizes


def _stack_frames(b: Build) -> dict[str, int]:
    frames = {}
    for obj in b.objects.values():
        su = obj.with_suffix(".su")
        if su.exists():
            for line in su.read_text().splitlines():
                where, size, _kind = line.split("\t")
                frames[where.split(":", 3)[-1]] = int(size)
    return frames


@dataclass
class Static:
    """What the disassembly says about one entry point and the file-local code it calls."""

    functions: list[str]
    code_bytes: int
    stack_bytes: int
    calls: dict[str, int]
    vdiv: int
    vsqrt: int
    fallback: dict[str, int] = field(default_factory=dict)  # ours: call sites of OURS_FALLBACK, not priced


#: ours' calls to these are the inline sine and cosine's fallback for |x| above its bound (docs/codegen.md, "Sine and
#: cosine"), a branch the test vectors never take: listed apart from the helper calls and not priced.
OURS_FALLBACK = frozenset({"sinf", "cosf"})


def static_profile(b: Build) -> dict[tuple[str, str], Static]:
    """(impl, fn) -> code bytes, stack bytes and helper calls of the entry point and its own callees.

    Own callees: functions of the same implementation (ours: <v>_f32_*; CasADi: casadi_*; SymForce: sym::*),
    followed through ``bl``; everything else called (libm, libgcc) is a helper, counted per call site.
    """
    dis, sizes = _disassembly(b.elf), _symbol_sizes(b.elf)
    frames = _stack_frames(b)
    res = {}
    for fn in b.fns:
        for impl in b.impls:
            prefixes = {"ours": (f"{b.vessel}_f32_",), "casadi": ("casadi_", "peerf_"), "symforce": ("_ZN3sym", "sf_")}[impl]

            def own(sym: str, prefixes: tuple[str, ...] = prefixes) -> bool:
                return sym.startswith(prefixes)

            seen: list[str] = []
            calls: dict[str, int] = {}
            vdiv = vsqrt = 0
            todo = [entry(impl, b.vessel, fn)]
            while todo:
                f = todo.pop()
                if f in seen:
                    continue
                seen.append(f)
                for ins in dis.get(f, []):
                    mnem = ins.split()[0]
                    vdiv += mnem.startswith("vdiv")
                    vsqrt += mnem.startswith("vsqrt")
                    m = re.match(r"^(bl|b\.w|b)\s+[0-9a-f]+ <([^>+]+)>", ins)
                    if m and m.group(2) != f:  # a call or a tail call (a branch inside f reads <f+0x..>)
                        target = m.group(2)
                        if own(target):
                            todo.append(target)
                        else:
                            calls[target] = calls.get(target, 0) + 1
            stack = sum(v for k, v in frames.items() if any(_frame_of(k, s) for s in seen))
            fallback = {h: calls.pop(h) for h in sorted(OURS_FALLBACK & calls.keys())} if impl == "ours" else {}
            res[impl, fn] = Static(seen, sum(sizes.get(s, 0) for s in seen), stack, calls, vdiv, vsqrt, fallback)
    return res


def _frame_of(su_name: str, symbol: str) -> bool:
    """Whether a -fstack-usage entry (C: the name; C++: the demangled signature) is the frame of symbol."""
    if su_name == symbol or re.search(rf"(^|\s){re.escape(symbol)}\(", su_name):
        return True
    m = re.match(r"_ZN3sym(\d+)", symbol)  # sym::Peer*<float>, a template instance
    return bool(m) and f"sym::{symbol[m.end() : m.end() + int(m.group(1))]}(" in su_name


@dataclass
class Result:
    """The on-target measurement of one vessel."""

    vessel: str
    n: int
    impls: tuple[str, ...]
    fns: tuple[str, ...]
    instructions: dict[str, float]  # "impl fn" and "impl step" -> instructions per call
    helpers: dict[str, float]
    static: dict[tuple[str, str], Static]
    errors: dict[tuple[str, str], float]
    calibration_error: float
    ticks: dict[str, tuple[int, int]]


def measure(b: Build) -> Result:
    """Two runs of the ELF: equal outputs (against the reference), calibration, determinism; then the figures."""
    first, second = run(b), run(b)
    if first.ticks != second.ticks:
        diff = {k: (v, second.ticks.get(k)) for k, v in first.ticks.items() if second.ticks.get(k) != v}
        raise AssertionError(f"{b.vessel}: two runs differ: {diff}")
    if not calibrated(first):
        raise AssertionError(f"{b.vessel}: nop calibration off by {calibration_error(first):.2f} instructions per call")
    errors = check(b, first)
    instr = {label: per_call(first, label) for label in first.ticks if label.split()[0] in IMPLS}
    helpers = {label.split()[1]: per_call(first, label) for label in first.ticks if label.startswith("helper ")}
    return Result(b.vessel, b.n, b.impls, b.fns, instr, helpers, static_profile(b), errors, calibration_error(first), first.ticks)


def helper_share(res: Result, impl: str, fn: str) -> list[tuple[str, int, float]]:
    """(helper, calls per evaluation, estimated instructions in it) sorted by the latter, for the measured helpers."""
    st = res.static[impl, fn]
    rows = [(h, c, c * res.helpers[h]) for h, c in st.calls.items() if h in res.helpers]
    return sorted(rows, key=lambda r: -r[2])


def measure_vessel(name: str, work: Path, sf_dir: Path | None, fns: tuple[str, ...] = FUNCTIONS) -> Result:
    """Build the CasADi float peer of one craft, the on-target program (with SymForce's headers when given), measure it."""
    from marine_ph.derivations import load_vessel

    from bench import casadi_peer

    vessel = load_vessel(ROOT / "vessels" / f"{name}.yaml")
    peers = casadi_peer.build(vessel, "peerf")
    return measure(build(name, vessel.dof, work, peers, sf_dir, fns))


#: The target budget: a 100 Hz loop on a 168 MHz Cortex-M4F.
LOOP_HZ = 100
CPU_HZ = 168e6
BEGIN = "<!-- m4f:begin (written by bench/run.py; do not edit by hand) -->"
END = "<!-- m4f:end -->"
LABELS = {"ours": "ours", "casadi": "CasADi", "symforce": "SymForce"}


def budget(instructions: float) -> float:
    """Share of one period (1 / LOOP_HZ) at CPU_HZ, one cycle per instruction (a lower bound of the cycles)."""
    return instructions * LOOP_HZ / CPU_HZ


def _fmt_calls(calls: dict[str, int]) -> str:
    return ", ".join(f"{h} {c}" for h, c in sorted(calls.items(), key=lambda kv: (-kv[1], kv[0])) if not h.startswith("memset")) or "none"


def helper_instructions(res: Result, impl: str, fn: str) -> float:
    return sum(x for _, _, x in helper_share(res, impl, fn))


def section(results: list[Result], quick: bool = False) -> list[str]:
    """The report's section on the Cortex-M4F (markdown lines, between BEGIN and END)."""
    L = [BEGIN, "## Cortex-M4F: instructions per call on the target (bench/m4f_bench.py)\n"]
    add = L.append
    if not results:
        add("Not measured in this run.\n")
        add(END)
        return L
    impls = results[0].impls
    if quick:
        add("**QUICK RUN: one craft; the figures are measured the same way.**\n")
    qemu = subprocess.run([m4f.QEMU, "--version"], capture_output=True, text=True).stdout.split("\n")[0].split(" (")[0]
    gcc = subprocess.run([m4f.CC, "-dumpversion"], capture_output=True, text=True).stdout.strip()
    add(f"Measured {time.strftime('%Y-%m-%d')} ({qemu}, arm-none-eabi-gcc {gcc}); `bench/run.py --m4f-only` rewrites this section alone.\n")
    add(
        "The float code of each side, built with the same flags for the Cortex-M4F: arm-none-eabi-gcc/g++ 12 "
        f"`{' '.join(m4f.CPU_FLAGS)} {' '.join(OPT_FLAGS)}` (C: `{' '.join(C_FLAGS)}`; C++: `{' '.join(CXX_FLAGS[:-1])}`, Eigen 3.4, "
        "newlib's libstdc++ and libm). -O2 here, while the firmware build of docs/firmware.md is -Os. Ours: `<v>_f32.c` "
        "(M_eta from `<v>_analysis_f32.c`) through the public API, its argument checks included (NULL, finiteness of inputs "
        "and results), which the peers do not do; CasADi: its `CodeGenerator` with `casadi_real=float`; SymForce: the "
        "`sym::Peer*<float>` templates, Eigen arguments.\n"
    )
    add(
        f"Counted on QEMU's mps2-an386 board with `-icount shift=0`: one virtual nanosecond per executed instruction, and the "
        f"board's SysTick counts its 25 MHz clock from that virtual time, so a tick is {INSTRUCTIONS_PER_TICK} instructions. "
        f"The program reads SysTick before and after {CALLS} calls (cycling the 8 test vectors) and subtracts the same loop "
        f"around an empty function: instructions per call, the call and return included, to {INSTRUCTIONS_PER_TICK / CALLS:g}. "
        "QEMU counts instructions, not cycles: it models no pipeline, flash wait states or FPU latencies (VDIV.F32 and "
        "VSQRT.F32 take 14 cycles on the M4F, a load 2), so every cycle figure below is a lower bound at one cycle per "
        f"instruction. Checks of each run: a function of {NOP_BLOCK} nops counts {NOP_BLOCK + 2} per call (nops, bl, bx lr), "
        "calibration error in the last table; a second run of the same program gives the same ticks for every loop "
        "(otherwise the part stops); every side's outputs on the target at the 8 test vectors agree with the generator's "
        f"double reference to {FLOAT_RTOL:g} (relative) in float.\n"
    )
    add("| vessel | function | " + " | ".join(f"{LABELS[i]} instr." for i in impls)
        + " | " + " | ".join(f"ours/{LABELS[i]}" for i in impls[1:])
        + " | code bytes (" + ", ".join(LABELS[i] for i in impls) + ") | stack bytes (" + ", ".join(LABELS[i] for i in impls) + ") |")
    add("|---|---|" + "---|" * (len(impls) + len(impls) - 1 + 2))
    for r in results:
        for fn in r.fns:
            ins = [r.instructions[f"{i} {fn}"] for i in impls]
            add(
                f"| {r.vessel} | {fn} | " + " | ".join(f"{x:.0f}" for x in ins) + " | "
                + " | ".join(f"{ins[0] / x:.2f}" for x in ins[1:]) + " | "
                + ", ".join(str(r.static[i, fn].code_bytes) for i in impls) + " | "
                + ", ".join(str(r.static[i, fn].stack_bytes) for i in impls) + " |"
            )
    add("")
    add(
        "Code bytes: `nm --size` of the entry point and of the file-local functions it calls (CasADi's `casadi_f*`, "
        "SymForce's `sym::Peer*<float>`), libm and libgcc not included. Stack bytes: the `-fstack-usage` frames along that "
        "chain (CasADi's work vector is a static array of the caller, not stack).\n"
    )
    step = " + ".join(CONTROL_STEP)
    add(f"### One control step ({step}, float)\n")
    add(
        f"Both laws once, in one loop ({step} on the same test vectors): instructions per step, and the share of a "
        f"{LOOP_HZ} Hz period on a {CPU_HZ / 1e6:.0f} MHz Cortex-M4F at one cycle per instruction "
        f"({CPU_HZ / LOOP_HZ / 1e6:.2f} M cycles per period): a lower bound.\n"
    )
    add("| vessel | " + " | ".join(f"{LABELS[i]} instr. per step" for i in impls) + " | " + " | ".join(f"{LABELS[i]} share of 10 ms" for i in impls) + " |")
    add("|---|" + "---|" * (2 * len(impls)))
    for r in results:
        if "ours step" in r.instructions:
            vals = [r.instructions[f"{i} step"] for i in impls]
            add(f"| {r.vessel} | " + " | ".join(f"{x:.0f}" for x in vals) + " | " + " | ".join(f"{100 * budget(x):.3f} %" for x in vals) + " |")
    add("")
    full = " + ".join(FULL_STEP)
    add(f"### The whole step, ours ({full}, then {ALLOCATE} for a craft with thrusters, float)\n")
    add(
        f"The loop of a vehicle: the reference filter's {REFERENCE_DT.rstrip('f')} s step towards a setpoint (the 8 test poses in "
        f"turn), then both laws, then, for a craft whose vessel file lists thrusters, the allocator on the inertial law's "
        "force (docs/allocation.md). The test forces all lie outside the craft's attainable set, so the allocator saturates "
        "on each and stage 1 runs its active set: the whole step counts that case. The allocator alone is also counted on an "
        "attainable force (B u at half of every upper limit; returns OK). The peers generate neither the filter nor an "
        "allocator, so this table is ours alone.\n"
    )
    add(f"| vessel | reference_step | {ALLOCATE}, saturated | {ALLOCATE}, attainable | whole step | share of 10 ms |")
    add("|---|---|---|---|---|---|")
    for r in results:
        if "ours full step" in r.instructions:
            x = r.instructions["ours full step"]
            alloc = [r.instructions.get(f"ours {ALLOCATE}{tail}") for tail in ("", " attainable")]
            texts = ["no thrusters" if a is None else f"{a:.0f}" for a in alloc]
            add(f"| {r.vessel} | {r.instructions['ours reference_step']:.0f} | {texts[0]} | {texts[1]} | {x:.0f} | {100 * budget(x):.3f} % |")
    add("")
    add("### Where the instructions go\n")
    h = results[0].helpers
    add(
        "Instructions per call of the libm and libgcc helpers on the target (the same count, on 8 arguments in [-2.4, 3.1]; "
        "newlib 3.3's libm): " + ", ".join(f"`{k}` {v:.0f}" for k, v in h.items()) + ". The calls each function makes "
        "(call sites in its disassembly, `arm-none-eabi-objdump -d`, straight-line code: one site is one call per "
        "evaluation; ours' `sinf` and `cosf` sites are the fallback of its inline sine and cosine for angles beyond "
        f"{FLOAT_DESIGN.bound} rad, which the test vectors never take: listed in brackets, not priced), priced by those counts: the "
        "estimated instructions spent in helpers, and its share of the measured "
        "count. A rough estimate: a helper's cost depends on its argument (sin and cos of a small angle skip the range "
        "reduction), so the share exceeds 100 % where the actual arguments are cheaper than the sample ones; "
        "VDIV/VSQRT: the division and square root instructions in the function's own code.\n"
    )
    add("| vessel | function | side | helper calls per evaluation | in helpers (est.) | share | VDIV, VSQRT |")
    add("|---|---|---|---|---|---|---|")
    for r in results:
        for fn in r.fns:
            for i in impls:
                st = r.static[i, fn]
                est = helper_instructions(r, i, fn)
                add(
                    f"| {r.vessel} | {fn} | {LABELS[i]} | {_fmt_calls(st.calls)}{f' ({_fmt_calls(st.fallback)})' if st.fallback else ''} | "
                    f"{est:.0f} | {100 * est / r.instructions[f'{i} {fn}']:.0f} % | "
                    f"{st.vdiv}, {st.vsqrt} |"
                )
    add("")
    add("Checks of each vessel's run (calibration error in instructions per call of the nop function; largest relative output "
        "difference from the reference over the functions, per side):\n")
    add("| vessel | nop calibration error | two runs | " + " | ".join(f"{LABELS[i]} max rel. diff." for i in impls) + " |")
    add("|---|---|---|" + "---|" * len(impls))
    for r in results:
        add(f"| {r.vessel} | {r.calibration_error:+.2f} | equal | " + " | ".join(f"{max(r.errors[i, fn] for fn in r.fns):.1e}" for i in impls) + " |")
    add("")
    add(findings(results))
    add("![instructions per call on the Cortex-M4F](figures/bench_m4f.png)\n")
    add(END)
    return L


def findings(results: list[Result]) -> str:
    """The section's findings, computed from the figures."""
    impls = results[0].impls
    lines = []
    if "casadi" in impls:
        ratios = [r.instructions[f"casadi {fn}"] / r.instructions[f"ours {fn}"] for r in results for fn in r.fns]
        shares = [helper_instructions(r, "casadi", fn) / r.instructions[f"casadi {fn}"] for r in results for fn in r.fns]
        own = [helper_instructions(r, "ours", fn) / r.instructions[f"ours {fn}"] for r in results for fn in r.fns]
        lines.append(
            f"- CasADi's float code takes {min(ratios):.1f} to {max(ratios):.1f} x ours' instructions per call on the target. "
            "Its `casadi_real=float` code calls the double `sin`, `cos`, `floor` (and `tan`), with float-to-double conversions "
            f"around them, all in libgcc's software double precision on this FPU: those helpers dominate its count (estimated "
            f"{100 * min(shares):.0f} to {100 * max(shares):.0f} % from the call sites and the helper counts, see above). Ours spends "
            "its helper instructions in `floorf` (sine and cosine are inline), "
            f"{100 * min(own):.0f} to {100 * max(own):.0f} % by the same estimate, and the rest in VFP "
            "arithmetic and the argument checks."
        )
    if "symforce" in impls:
        ratios = [r.instructions[f"ours {fn}"] / r.instructions[f"symforce {fn}"] for r in results for fn in r.fns]
        lines.append(
            f"- SymForce's float C++ (float overloads `sinf`, `cosf`, `floorf` through `std::`) takes {1 / max(ratios):.2f} to "
            f"{1 / min(ratios):.2f} x ours' instructions: ours is {min(ratios):.2f} to {max(ratios):.2f} x SymForce's count, "
            "its argument checks (which the peers do not do) included."
        )
    steps = [(r.vessel, r.instructions["ours step"]) for r in results if "ours step" in r.instructions]
    if steps:
        lo, hi = min(steps, key=lambda s: s[1]), max(steps, key=lambda s: s[1])
        lines.append(
            f"- One control step ({' + '.join(CONTROL_STEP)}, ours, float) takes {lo[1]:.0f} ({lo[0]}) to {hi[1]:.0f} ({hi[0]}) "
            f"instructions: at least {100 * budget(lo[1]):.2f} to {100 * budget(hi[1]):.2f} % of a {LOOP_HZ} Hz period on a "
            f"{CPU_HZ / 1e6:.0f} MHz Cortex-M4F (one cycle per instruction; wait states and FPU latencies add to it)."
        )
    fulls = [(r.vessel, r.instructions["ours full step"]) for r in results if "ours full step" in r.instructions]
    if fulls:
        lo, hi = min(fulls, key=lambda s: s[1]), max(fulls, key=lambda s: s[1])
        lines.append(
            f"- The whole step ({' + '.join(FULL_STEP)}, and {ALLOCATE} for a craft with thrusters; ours, float) takes "
            f"{lo[1]:.0f} ({lo[0]}) to {hi[1]:.0f} ({hi[0]}) "
            f"instructions: at least {100 * budget(lo[1]):.2f} to {100 * budget(hi[1]):.2f} % of a {LOOP_HZ} Hz period."
        )
    return "\n".join(lines) + "\n"


def firmware_table(results: list[Result]) -> list[str]:
    """The summary table of docs/firmware.md (markdown lines, between BEGIN and END)."""
    impls = results[0].impls
    L = [BEGIN.replace("bench/run.py", "bench/run.py, make bench"), ""]
    L.append("| vessel | tau_body | tau_inertial | control step (both) | share of 10 ms at 168 MHz (lower bound) | "
             + " | ".join(f"step, {LABELS[i]}" for i in impls[1:]) + " | whole step (reference_step, both laws, allocate where there are thrusters)"
             + " | its share of 10 ms |")
    L.append("|---|---|---|---|---|" + "---|" * (len(impls) - 1) + "---|---|")
    for r in results:
        step = r.instructions.get("ours step", float("nan"))
        whole = r.instructions.get("ours full step", float("nan"))
        L.append(
            f"| {r.vessel} | {r.instructions['ours tau_body']:.0f} | {r.instructions['ours tau_inertial']:.0f} | {step:.0f} | "
            f"{100 * budget(step):.3f} % | "
            + " | ".join(f"{r.instructions[f'{i} step']:.0f} ({r.instructions[f'{i} step'] / step:.2f} x)" for i in impls[1:])
            + f" | {whole:.0f} | {100 * budget(whole):.3f} % |"
        )
    L += ["", END]
    return L


def replace_between(text: str, lines: list[str]) -> str:
    """text with the part from BEGIN to END (the first and last of lines) replaced by lines; appended when absent."""
    block = "\n".join(lines)
    start, end = lines[0].split(" (")[0], END
    i = text.find(start)
    if i < 0:
        return text.rstrip("\n") + "\n\n" + block + "\n"
    j = text.index(end, i) + len(end)
    return text[:i] + block + text[j:]


def figure(results: list[Result], path: Path) -> None:
    """Per craft, instructions per call of every function and the control step, each side; hatched: in helpers (est.)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    impls = results[0].impls
    colors = {"ours": "tab:blue", "casadi": "tab:orange", "symforce": "tab:green"}
    cols = min(3, len(results))
    rows = -(-len(results) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.8 * cols + 0.5, 3.9 * rows + 0.8), squeeze=False)
    for ax in axes.flat[len(results) :]:
        ax.set_visible(False)
    width = 0.8 / len(impls)
    for ax, r in zip(axes.flat, results):
        names = [*r.fns, "step"]
        x = np.arange(len(names))
        for k, i in enumerate(impls):
            vals = [r.instructions[f"{i} {fn}"] for fn in names]
            pos = x + (k - (len(impls) - 1) / 2) * width
            ax.bar(pos, vals, width, label=f"{LABELS[i]} (float)", color=colors[i])
            helpers = [helper_instructions(r, i, fn) for fn in r.fns] + [sum(helper_instructions(r, i, fn) for fn in CONTROL_STEP)]
            helpers = [min(h, v) for h, v in zip(helpers, vals)]  # the estimate, at most the measured count
            label = "of which in libm/libgcc helpers (estimate, at most the count)" if k == 0 else None
            ax.bar(pos, helpers, width, color="none", edgecolor="black", hatch="//", linewidth=0.5, label=label)
        ax.set_xticks(x, names, rotation=20)
        ax.set_title(f"{r.vessel} ({r.n} DOF)")
        ax.set_ylabel("instructions per call")
        ax.grid(axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9)
    fig.suptitle(f"Cortex-M4F, float, -O2: instructions per call (QEMU -icount; step = {' + '.join(CONTROL_STEP)}; lower is better)")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
