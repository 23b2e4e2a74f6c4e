"""C side by side: the generated C of this toolchain, CasADi's generated C and SymForce's generated C++, in one program.

For one vessel and the functions of bench.casadi_peer.FUNCTIONS, :func:`build` writes into a work
folder the CasADi C (double and ``casadi_real`` float), takes SymForce's headers (if given) and
writes a C++ harness that links all of them. Compilation: gcc 12 ``-std=c99 -O2`` for every C file
(ours and CasADi's), g++ 12 ``-std=c++17 -O2`` for the harness and SymForce's header-only C++
(Eigen 3.4). The harness has three modes:

    check   prints every implementation's output at the 8 test vectors (the equal-work check)
    arith   (mode 3) ours with every argument check removed (bench.c_bench.unchecked_source): the arithmetic alone;
            ours minus it is what the checks cost on the fast path
    count   calls each function CALLS times (cycling the 8 vectors): run under valgrind --tool=callgrind,
            the inclusive cost of each entry point / CALLS is the instructions per call (libm included)
    time    REPS rounds; in each round every (implementation, function) runs BATCH calls, timed with
            clock_gettime(CLOCK_MONOTONIC): ns per call, median over the rounds, all sides in one run

The generated functions are called through their public API, so their figures include the argument checks
(NULL, NaN/inf, pitch) that CasADi's and SymForce's code do not do. CasADi's inputs are prepared
column-major (its matrix layout) and SymForce's as Eigen objects, outside the measured calls.
"""

from __future__ import annotations

import re
import shutil
import statistics
import subprocess
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from bench.casadi_peer import FUNCTIONS

#: An if-block of the generated C that returns: the NULL tests, the tests before the arithmetic, the pitch test and
#: the test of the outputs (templates/c/source.c.j2), each with its slow path.
_RETURNING_BLOCK = re.compile(r"^( *)if \(.*\) \{\n(?:\1    .*\n)*?\1\}\n", re.M)
_CHECK_COMMENT = re.compile(r"^ */\* the pose and the input elements .*\*/\n", re.M)

ROOT = Path(__file__).resolve().parent.parent
C_FLAGS = ["-std=c99", "-O2"]
CXX_FLAGS = ["-std=c++17", "-O2", "-I/usr/include/eigen3"]
#: Implementations in the harness: label -> entry-point name pattern per precision.
IMPLS = ("ours", "casadi", "symforce")
LAW_INPUTS = ("eta", "nu", "eta_d", "eta_d_dot", "eta_d_ddot", "Lambda", "Pi", "Kd")
INPUTS = {"M_eta": ("eta",), "f_body": ("eta", "p_b", "tau"), "tau_body": LAW_INPUTS, "tau_inertial": LAW_INPUTS}
GAINS = ("Lambda", "Pi", "Kd")
SF_NAMES = {"M_eta": "PeerMEta", "f_body": "PeerFBody", "tau_body": "PeerTauBody", "tau_inertial": "PeerTauInertial"}
SF_FILES = {"M_eta": "peer_m_eta.h", "f_body": "peer_f_body.h", "tau_body": "peer_tau_body.h", "tau_inertial": "peer_tau_inertial.h"}


def out_shape(fn: str, n: int) -> tuple[int, int]:
    return {"M_eta": (n, n), "f_body": (2 * n, 1)}.get(fn, (n, 1))


def entry(impl: str, vessel: str, fn: str, precision: str) -> str:
    """The name of the function whose inclusive cost callgrind reports."""
    if impl == "ours":
        return f"{vessel}_{fn}" if precision == "double" else f"{vessel}_f32_{fn}"
    if impl == "arith":
        return f"arith_{vessel}_{fn}" if precision == "double" else f"arith_{vessel}_f32_{fn}"
    if impl == "casadi":
        return f"peer_{fn}" if precision == "double" else f"peerf_{fn}"
    return f"sf_{fn}_{'d' if precision == 'double' else 'f'}"


def casadi_sources(functions: dict[str, dict[str, ca.Function]], work: Path) -> list[str]:
    """CasADi's C code generation of the peer functions, double (prefix peer) and float (prefix peerf)."""
    files = []
    for real, prefix in (("double", "peer"), ("float", "peerf")):
        cg = ca.CodeGenerator(f"{prefix}.c", {"casadi_real": real})
        for fn in FUNCTIONS:
            cg.add(functions[prefix][fn])
        cg.generate(str(work) + "/")
        files.append(f"{prefix}.c")
    return files


def harness(vessel: str, n: int, symforce: bool) -> str:
    """The C++ source of the three-mode harness."""
    L = []
    add = L.append
    add("#include <algorithm>\n#include <cmath>\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n#include <ctime>\n#include <vector>")
    if symforce:
        add("#include <Eigen/Core>")
        for fn in FUNCTIONS:
            add(f'#include "sf/{SF_FILES[fn]}"')
    add(f'extern "C" {{\n#include "{vessel}_analysis.h"\n#include "{vessel}_analysis_f32.h"\n}}')  # each includes its lean header
    add(f'#include "test_{vessel}_vectors.h"')
    add(f"static const int N = {n};\ntypedef long long int cint;")
    for fn in FUNCTIONS:
        for T, p in (("double", "peer"), ("float", "peerf")):
            add(f'extern "C" int {p}_{fn}(const {T}** arg, {T}** res, cint* iw, {T}* w, int mem);')
            add(f'extern "C" int {p}_{fn}_work(cint* sz_arg, cint* sz_res, cint* sz_iw, cint* sz_w);')
    add("static double g_iw_pad; static cint g_iw[4096];\nstatic double g_wd[65536]; static float g_wf[65536];")
    add("template <typename T> T* casadi_w();\ntemplate <> double* casadi_w<double>() { return g_wd; }\ntemplate <> float* casadi_w<float>() { return g_wf; }")
    add("static double now_ns() { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return 1e9 * (double)t.tv_sec + (double)t.tv_nsec; }")
    if symforce:
        add("template <typename T> struct SfCase { Eigen::Matrix<T, N, 1> v[5]; Eigen::Matrix<T, N, N> m[3]; };")
    for T, suf in (("double", "d"), ("float", "f")):
        stem = vessel if T == "double" else f"{vessel}_f32"
        gt = f"{stem}_gains_t"
        for fn in FUNCTIONS:
            ins = INPUTS[fn]
            rows, cols = out_shape(fn, n)
            size = rows * cols
            total = sum(n * n if i in GAINS else n for i in ins)
            # ours
            args, off = [], 0
            for i in ins:
                if i in GAINS:
                    continue
                args.append(f"in + {off}")
                off += n
            call = f"{stem}_{fn}({', '.join(args)}{', g' if fn.startswith('tau') else ''}, out)"
            add(f"static int ours_{fn}_{suf}(const {T}* in, const {gt}* g, {T}* out) {{ return {call}; }}")
            params = [f"const {T}*" for i in ins if i not in GAINS] + ([f"const {gt}*"] if fn.startswith("tau") else []) + [f"{T}*"]
            add(f'extern "C" int arith_{stem}_{fn}({", ".join(params)});')
            add(f"static int arith_{fn}_{suf}(const {T}* in, const {gt}* g, {T}* out) {{ (void)g; return arith_{call}; }}")
            if symforce:
                sfargs = []
                vi = mi = 0
                for i in ins:
                    if i in GAINS:
                        sfargs.append(f"c.m[{mi}]")
                        mi += 1
                    else:
                        sfargs.append(f"c.v[{vi}]")
                        vi += 1
                add(f"typedef Eigen::Matrix<{T}, {rows}, {cols}> SfOut_{fn}_{suf};")
                add(
                    f'extern "C" __attribute__((noipa)) void sf_{fn}_{suf}(const SfCase<{T}>& c, SfOut_{fn}_{suf}* out) '
                    f"{{ *out = sym::{SF_NAMES[fn]}<{T}>({', '.join(sfargs)}); }}"
                )
            # the per-function driver: prepare 8 cases for each implementation, then run the mode
            add(f"static void run_{fn}_{suf}(int mode, int calls, int reps, std::vector<double>* times) {{")
            add(f"    static {T} in[8][{total}]; static {T} cin[8][{total}]; static {gt} g[8];")
            add(f"    static const {T}* cargs[8][8]; static {T} out[{size}]; {T}* cres[1] = {{out}};")
            add(f"    cint a, r, iw, w; {('peer' if T == 'double' else 'peerf')}_{fn}_work(&a, &r, &iw, &w);")
            add('    if (iw > 4096 || w > 65536) { std::fprintf(stderr, "work arrays too small\\n"); std::exit(2); }')
            add("    for (int k = 0; k < 8; ++k) {")
            add(f"        for (int i = 0; i < {total}; ++i) in[k][i] = ({T})tv_{fn}_in[k * {total} + i];")
            add("        int off = 0; int argi = 0;")
            for i in ins:
                if i in GAINS:
                    add("        for (int i = 0; i < N; ++i) for (int j = 0; j < N; ++j) cin[k][off + j * N + i] = in[k][off + i * N + j];")
                    add(f"        std::memcpy(g[k].{i}, &in[k][off], sizeof(g[k].{i}));")
                    add("        cargs[k][argi++] = &cin[k][off]; off += N * N;")
                else:
                    add("        for (int i = 0; i < N; ++i) cin[k][off + i] = in[k][off + i];")
                    add("        cargs[k][argi++] = &cin[k][off]; off += N;")
            add("    }")
            if symforce:
                add(f"    static SfCase<{T}> sc[8]; static SfOut_{fn}_{suf} so;")
                add("    for (int k = 0; k < 8; ++k) { int off = 0, vi = 0, mi = 0;")
                for i in ins:
                    if i in GAINS:
                        add("        for (int i = 0; i < N; ++i) for (int j = 0; j < N; ++j) sc[k].m[mi](i, j) = in[k][off + i * N + j]; off += N * N; ++mi;")
                    else:
                        add("        for (int i = 0; i < N; ++i) sc[k].v[vi](i) = in[k][off + i]; off += N; ++vi;")
                add("    }")
            # check: print outputs row-major
            add("    if (mode == 0) {")
            add("        for (int k = 0; k < 8; ++k) {")
            add(f'            ours_{fn}_{suf}(in[k], &g[k], out); std::printf("ours {fn} {suf} %d", k);')
            add(f'            for (int i = 0; i < {size}; ++i) std::printf(" %.17g", (double)out[i]); std::printf("\\n");')
            add(f'            arith_{fn}_{suf}(in[k], &g[k], out); std::printf("arith {fn} {suf} %d", k);')
            add(f'            for (int i = 0; i < {size}; ++i) std::printf(" %.17g", (double)out[i]); std::printf("\\n");')
            pre = "peer" if T == "double" else "peerf"
            add(f"            {pre}_{fn}(cargs[k], cres, g_iw, casadi_w<{T}>(), 0); std::printf(\"casadi {fn} {suf} %d\", k);")
            add(f'            for (int i = 0; i < {rows}; ++i) for (int j = 0; j < {cols}; ++j) std::printf(" %.17g", (double)out[j * {rows} + i]);')
            add('            std::printf("\\n");')
            if symforce:
                add(f'            sf_{fn}_{suf}(sc[k], &so); std::printf("symforce {fn} {suf} %d", k);')
                add(f'            for (int i = 0; i < {rows}; ++i) for (int j = 0; j < {cols}; ++j) std::printf(" %.17g", (double)so(i, j));')
                add('            std::printf("\\n");')
            add("        }\n        return;\n    }")
            add("    int s = 0;")
            # mode 3: ours without its argument checks (the arithmetic alone), at the same inputs
            add("    if (mode == 3) {")
            add(f"        for (int k = 0; k < calls; ++k) {{ s += arith_{fn}_{suf}(in[k & 7], &g[k & 7], out); }}")
            add("        (void)s; return;\n    }")
            impls = [("ours", f"s += ours_{fn}_{suf}(in[k & 7], &g[k & 7], out)"), ("casadi", f"s += {pre}_{fn}(cargs[k & 7], cres, g_iw, casadi_w<{T}>(), 0)")]
            if symforce:
                impls.append(("symforce", f"sf_{fn}_{suf}(sc[k & 7], &so)"))
            add("    if (mode == 1) {")
            for _, stmt in impls:
                add(f"        for (int k = 0; k < calls; ++k) {{ {stmt}; }}")
            add("    } else {")
            add("        for (int rep = 0; rep < reps; ++rep) {")
            for idx, (_, stmt) in enumerate(impls):
                add(f"            {{ double t0 = now_ns(); for (int k = 0; k < calls; ++k) {{ {stmt}; }} times[{idx}].push_back((now_ns() - t0) / calls); }}")
            add("        }")
            add("    }")
            add('    if (s != 0) std::fprintf(stderr, "nonzero return %d\\n", s);')
            add("}")
    add("int main(int argc, char** argv) {")
    add("    int mode = argc > 1 ? std::atoi(argv[1]) : 0; int calls = argc > 2 ? std::atoi(argv[2]) : 1000; int reps = argc > 3 ? std::atoi(argv[3]) : 1;")
    add(f"    const char* impls[3] = {{{', '.join(f'{chr(34)}{i}{chr(34)}' for i in IMPLS)}}};")
    add("    (void)g_iw_pad;")
    for suf in ("d", "f"):
        for fn in FUNCTIONS:
            add("    {")
            add("        std::vector<double> t[3];")
            add(f"        run_{fn}_{suf}(mode, calls, reps, t);")
            add(
                "        if (mode == 2) for (int i = 0; i < 3; ++i) if (!t[i].empty()) { std::sort(t[i].begin(), t[i].end()); "
                f'std::printf("time %s {fn} {suf} %.3f %.3f %.3f\\n", impls[i], t[i][t[i].size() / 2], t[i].front(), t[i].back()); }}'
            )
            add("    }")
    add("    return 0;\n}")
    return "\n".join(L) + "\n"


def unchecked_source(sources: dict[str, str], stem: str, functions: tuple[str, ...]) -> str:
    """The generated ``stem``_<fn> of ``functions``, every argument check removed, renamed arith_``stem``_<fn>.

    ``sources`` maps a file name to its text (the lean and the analysis library of one precision). Each
    function keeps its loads, its arithmetic and its stores in the generated order; what goes is every
    if-block that returns an error (the NULL tests, the tests before the arithmetic, the pitch test, the
    test of the outputs with its slow path); the file's sine-cosine helper and its table, and its double-word routines,
    are copied with them. Raises if a check
    is left or a function is missing."""
    out = [f'#include "{stem}.h"', "#include <math.h>", "#include <stddef.h>", "#include <stdint.h>"]
    helper_done: set[str] = set()
    for fn in functions:
        found = [(name, text) for name, text in sources.items() if f"\nint {stem}_{fn}(" in text]
        if not found:
            raise ValueError(f"{stem}_{fn} not found")
        name, text = found[0]
        start = text.index(f"\nint {stem}_{fn}(")
        helper = name[:-2]
        if helper not in helper_done:
            m = re.search(rf"static void {helper}_copy_\(.*?\n\}}\n", text, flags=re.S)
            if not m:
                raise ValueError(f"{name}: no copy helper")
            out.append(m.group(0))
            m = re.search(rf"static const \w+ {helper}_sincos_table_.*?\nstatic inline void {helper}_sincos_\(.*?\n\}}\n", text, flags=re.S)
            if m:  # the sine and cosine helper and its table are part of the arithmetic
                out.append(m.group(0))
            m = re.search(r"\n/\*\n \* Double-word arithmetic.*?(?=\nint )", text, flags=re.S)
            if m:  # and so are the double-word routines (docs/codegen.md, "Extended precision")
                out.append(m.group(0))
            helper_done.add(helper)
        body = text[start + 1 : text.index("\n}\n", start) + 3]
        body = _CHECK_COMMENT.sub("", _RETURNING_BLOCK.sub("", body))
        returns = re.findall(r"return [^;]*;", body)
        if returns != [f"return {stem.split('_f32')[0].upper()}_OK;"] or "_finite_(" in body or "_zero_(" in body:
            raise ValueError(f"{stem}_{fn}: a check is left: {returns}")
        out.append(body.replace(f"int {stem}_{fn}(", f"int arith_{stem}_{fn}(", 1))
    return "\n".join(out) + "\n"


@dataclass
class CBench:
    """A built harness for one vessel."""

    vessel: str
    n: int
    work: Path
    exe: Path
    symforce: bool


def build(
    vessel: str, n: int, functions: dict[str, dict[str, ca.Function]], sf_dir: Path | None, work: Path, generated: Path = ROOT / "generated"
) -> CBench:
    """Write and compile the harness of ``vessel`` in ``work`` (CasADi peer built with prefixes peer and peerf)."""
    work.mkdir(parents=True, exist_ok=True)
    for f in (generated / vessel / "c").iterdir():
        shutil.copy(f, work / f.name)
    libraries = [f"{vessel}.c", f"{vessel}_f32.c", f"{vessel}_analysis.c", f"{vessel}_analysis_f32.c"]
    for stem, files in ((vessel, libraries[0::2]), (f"{vessel}_f32", libraries[1::2])):
        texts = {f: (work / f).read_text() for f in files}
        (work / f"arith_{stem}.c").write_text(unchecked_source(texts, stem, FUNCTIONS))
    sources = [*libraries, f"arith_{vessel}.c", f"arith_{vessel}_f32.c", *casadi_sources(functions, work)]
    if sf_dir is not None:
        shutil.copytree(sf_dir, work / "sf", dirs_exist_ok=True)
    (work / "harness.cpp").write_text(harness(vessel, n, sf_dir is not None))
    objs = []
    for src in sources:
        obj = src[:-2] + ".o"
        subprocess.run(["gcc", *C_FLAGS, "-g", "-c", src, "-o", obj], cwd=work, check=True)
        objs.append(obj)
    subprocess.run(["g++", *CXX_FLAGS, "-g", "-c", "harness.cpp", "-o", "harness.o"], cwd=work, check=True)
    subprocess.run(["g++", "-o", "harness", "harness.o", *objs, "-lm"], cwd=work, check=True)
    return CBench(vessel, n, work, work / "harness", sf_dir is not None)


def check(b: CBench) -> dict[tuple[str, str, str], np.ndarray]:
    """(impl, fn, 'd'|'f') -> outputs at the 8 test vectors (8, entries), row-major."""
    out = subprocess.run([str(b.exe), "0"], capture_output=True, text=True, check=True).stdout
    rows: dict[tuple[str, str, str], list[list[float]]] = {}
    for line in out.splitlines():
        parts = line.split()
        rows.setdefault((parts[0], parts[1], parts[2]), []).append([float(x) for x in parts[4:]])
    res = {k: np.array(v) for k, v in rows.items() if k[0] != "arith"}
    for (impl, fn, suf), v in rows.items():
        if impl == "arith" and not np.array_equal(np.array(v), res["ours", fn, suf]):
            raise AssertionError(f"{b.vessel} {fn} {suf}: the unchecked copy computes other bits than the generated function")
    return res


def count(b: CBench, calls: int, arith: bool = False) -> dict[tuple[str, str, str], float]:
    """(impl, fn, precision) -> instructions per call, callgrind's inclusive cost / calls.

    With ``arith``, only ours without its argument checks (impl "arith"): the arithmetic alone.
    """
    cg = b.work / ("callgrind.arith.out" if arith else "callgrind.out")
    subprocess.run(
        ["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}", str(b.exe), "3" if arith else "1", str(calls)],
        cwd=b.work,
        check=True,
        capture_output=True,
    )
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(cg)], capture_output=True, text=True, check=True).stdout
    names = {}
    for impl in (*IMPLS, "arith"):
        for fn in FUNCTIONS:
            for prec in ("double", "float"):
                names[entry(impl, b.vessel, fn, prec)] = (impl, fn, prec)
    costs: dict[tuple[str, str, str], float] = {}
    for line in ann.splitlines():
        m = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*?:?([A-Za-z_]\w*)(?:\(|\s*(?:\[|$))", line)
        if m and m.group(2) in names:  # with -g an inlined callee is listed per file too: the entry point's own line is the largest
            key = names[m.group(2)]
            costs[key] = max(costs.get(key, 0.0), int(m.group(1).replace(",", "")) / calls)
    return costs


def timing(b: CBench, calls: int, reps: int) -> dict[tuple[str, str, str], float]:
    """(impl, fn, precision) -> median ns per call over ``reps`` rounds of ``calls`` calls."""
    out = subprocess.run([str(b.exe), "2", str(calls), str(reps)], capture_output=True, text=True, check=True).stdout
    res = {}
    for line in out.splitlines():
        _, impl, fn, suf, med, _lo, _hi = line.split()
        res[impl, fn, "double" if suf == "d" else "float"] = float(med)
    return res


def median(values: list[float]) -> float:
    return statistics.median(values)
