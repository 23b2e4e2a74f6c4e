"""`make bench`: every benchmark in one run, written to docs/benchmarks.md and docs/figures/bench.png.

    .venv/bin/python bench/run.py [--quick] [--m4f-only] [--out DIR] [--symforce-python PATH] [VESSEL ...]

Peers, for M_eta, f_body, tau_body and tau_inertial: CasADi (bench/casadi_peer.py: SX, cse, its C code
generation), SymForce (bench/symforce_peer.py, run in its own venv, C++), and sympy.lambdify (Python).
Before anything is timed, every peer's output is compared with ours (relative 1e-10 in double): a
difference stops the run. --quick runs every part with tiny counts on open_frame_uuv only and is what
tests/test_bench.py runs; its figures mean nothing. Default vessels: every vessels/<v>.yaml with
generated/<v>/ (full run); the closed loop is open_frame_uuv's. The Cortex-M4F part (bench/m4f_bench.py: float
instructions per call under QEMU, docs/figures/bench_m4f.png, the summary table of docs/firmware.md) runs in
both; --m4f-only runs only it and replaces its section of the existing benchmarks.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marine_ph.derivations import derive, load_vessel  # noqa: E402

from bench import c_bench, casadi_peer, closed_loop, gen_time, m4f_bench, python_bench  # noqa: E402

GOAL = 0.8
RTOL = 1e-10
FLOAT_RTOL = 1e-4  # float peers against the generated double output: a sanity bound (the float accuracy of the generated code is tested in tests/)
LOOP_VESSEL = "open_frame_uuv"
GEN_TIME_REPEATS = 3


def vessel_json(vessel) -> dict:
    r = vessel.restoring
    return {
        "n": vessel.dof,
        "M": [[float(x) for x in row] for row in vessel.M.tolist()],
        "D": [[str(vessel.D[i, j]) for j in range(vessel.dof)] for i in range(vessel.dof)],
        "nu_names": [str(s) for s in vessel.nu],
        "restoring": None if r is None else {"W": float(r.W), "B": float(r.B), "r_g": [float(c) for c in r.r_g], "r_b": [float(c) for c in r.r_b]},
    }


def symforce_headers(vessel, sf_python: str | None, work: Path) -> tuple[Path | None, str]:
    """Run the SymForce peer in its venv; (header folder, version) or (None, why not)."""
    if not sf_python or not Path(sf_python).exists():
        return None, f"SymForce venv not found ({sf_python}); `make bench` creates it from bench/requirements-symforce.lock"
    if not Path("/usr/include/eigen3/Eigen/Core").exists():
        return None, "Eigen 3 headers missing (/usr/include/eigen3; Debian package libeigen3-dev)"
    spec = work / "vessel.json"
    spec.write_text(json.dumps(vessel_json(vessel)))
    out = subprocess.run([sf_python, str(ROOT / "bench" / "symforce_peer.py"), str(spec), str(work / "sf")], capture_output=True, text=True)
    if out.returncode != 0:
        return None, "the SymForce peer failed: " + out.stderr.strip().splitlines()[-1]
    return work / "sf", json.loads(out.stdout.strip().splitlines()[-1])["symforce"]


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def stack_frames(name: str, tmp: Path) -> dict[str, str]:
    """Largest stack frame (bytes, gcc -O2 -fstack-usage) of the double and float libraries (lean and analysis), and on Cortex-M4F."""
    src = ROOT / "generated" / name / "c"
    out = {}
    for label, cc, stem, extra in (
        ("x86-64 double", "gcc", name, []),
        ("x86-64 float", "gcc", f"{name}_f32", []),
        ("Cortex-M4F float", "arm-none-eabi-gcc", f"{name}_f32", ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]),
    ):
        frames = []
        for lib in (stem, stem.replace(name, f"{name}_analysis", 1)):
            obj = tmp / f"{label.replace(' ', '_')}_{lib}.o"
            proc = subprocess.run([cc, "-std=c99", "-O2", "-fstack-usage", *extra, "-c", str(src / f"{lib}.c"), "-o", str(obj)], capture_output=True)
            su = obj.with_suffix(".su")
            if proc.returncode != 0 or not su.exists():
                frames = []
                break
            frames += [(int(line.split("\t")[1]), line.split("\t")[0].split(":")[-1], line.split("\t")[2]) for line in su.read_text().splitlines()]
        if not frames:
            out[label] = "n/a"
            continue
        size, fn, kind = max(frames)
        out[label] = f"{size} ({fn.replace(stem + '_', '')}, {kind})"
    return out


def generation_time(name: str) -> dict:
    """Median wall and CPU time of `marine-ph generate vessels/<name>.yaml` (what `make generate VESSEL=...` runs; bench/gen_time.py)."""
    return gen_time.measure(ROOT / "vessels" / f"{name}.yaml", GEN_TIME_REPEATS)


def bench_vessel(name: str, quick: bool, sf_python: str | None, tmp: Path) -> dict:
    vessel = load_vessel(ROOT / "vessels" / f"{name}.yaml")
    model = derive(vessel)
    n = vessel.dof
    res: dict = {"name": name, "dof": n, "check": {}}
    tmp.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    peers = {p: casadi_peer.build(vessel, p) for p in ("peer", "peerf")}
    res["casadi_build_s"] = time.perf_counter() - t0
    sf_dir, sf_info = symforce_headers(vessel, sf_python, tmp)
    res["symforce"] = sf_info if sf_dir is not None else None
    res["symforce_missing"] = None if sf_dir is not None else sf_info
    b = c_bench.build(name, n, peers, sf_dir, tmp / "c")

    # equal work: C outputs at the 8 test vectors
    outs = c_bench.check(b)
    impls = [i for i in c_bench.IMPLS if i != "symforce" or sf_dir is not None]
    for fn in casadi_peer.FUNCTIONS:
        for suf, tol in (("d", RTOL), ("f", FLOAT_RTOL)):
            ref = outs["ours", fn, "d"]
            for impl in impls:
                if impl == "ours" and suf == "d":
                    continue
                err = relative(outs[impl, fn, suf], ref)
                res["check"][f"C {impl} {fn} {'double' if suf == 'd' else 'float'}"] = err
                if not err <= tol:
                    raise AssertionError(f"{name}: C {impl} {fn} ({suf}) differs from ours by {err:.3g} > {tol:g}")
    calls = 16 if quick else 1000
    res["instr"] = {"|".join(k): v for k, v in c_bench.count(b, calls).items()}
    res["arith_instr"] = {"|".join(("ours", *k[1:])): v for k, v in c_bench.count(b, calls, arith=True).items() if k[0] == "arith"}
    res["ns"] = {"|".join(k): v for k, v in c_bench.timing(b, 20 if quick else 2000, 3 if quick else 21).items()}

    py = bench_python(name, model, peers["peer"], quick)
    res["check"].update(py.pop("check"))
    res.update(py)
    res["generate"] = None if quick else generation_time(name)  # several runs of seconds each: skipped by the quick run
    res["stack"] = stack_frames(name, tmp)
    return res


def bench_python(name: str, model, casadi_fns: dict, quick: bool) -> dict:
    """The Python part of one vessel's run: the peers agree at 4 seeded points, then per-point call times and batch rates."""
    mod = python_bench.generated_module(name)
    py = python_bench.PythonPeers(model, mod, casadi_fns)
    res: dict = {"check": {}}
    for fn in casadi_peer.FUNCTIONS:
        for p in py.points[:4]:
            o = py.outputs(fn, p)
            for peer in ("lambdify", "casadi"):
                err = relative(o[peer], o["ours"])
                key = f"Python {peer} {fn}"
                res["check"][key] = max(res["check"].get(key, 0.0), err)
                if not err <= RTOL:
                    raise AssertionError(f"{name}: Python {peer} {fn} differs from ours by {err:.3g}")
    size = 1000 if quick else 100_000
    res["batch_size"] = size
    res["per_point"] = {fn: py.per_point(fn, 20 if quick else 2000, 3 if quick else 7) for fn in casadi_peer.FUNCTIONS}
    res["batch"] = {fn: py.batch(fn, size, 1 if quick else 5) for fn in casadi_peer.FUNCTIONS}
    return res


def python_section(results: list[dict]) -> list[str]:
    """The report's section "Python: per-point call time and batch throughput" (markdown lines)."""
    size = results[0]["batch_size"]
    lines = [
        "## Python: per-point call time and batch throughput\n",
        "Per point: microseconds per call on one point (median), which runs the generated module's scalar path (Python floats, "
        "`math`); the last column is the same call with every argument given as a batch of one (the vectorised path). "
        f"Batch: points per second for one call on N = {size} points (best of the rounds); the generated batch is the generated NumPy module "
        "on (N, n) arrays (the vectorised path), CasADi's is `Function.map(N)`.\n",
        "| vessel | function | ours us/point | lambdify us/point | CasADi us/point | ours batch | lambdify batch | CasADi map batch "
        "| ours/CasADi map | ours/CasADi per point | ours as a batch of one us/point |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        for fn in casadi_peer.FUNCTIONS:
            pp, bt = r["per_point"][fn], r["batch"][fn]
            lines.append(
                f"| {r['name']} | {fn} | {pp['ours'] * 1e6:.1f} | {pp['lambdify'] * 1e6:.1f} | {pp['casadi'] * 1e6:.1f} | "
                f"{fmt_rate(bt['ours'])} | {fmt_rate(bt['lambdify'])} | {fmt_rate(bt['casadi'])} | {bt['ours'] / bt['casadi']:.1f} x | "
                f"{pp['ours'] / pp['casadi']:.2f} | {pp['ours_batch1'] * 1e6:.1f} |"
            )
    lines.append("")
    return lines


def python_finding(results: list[dict]) -> str:
    """The report's finding on the Python module: batch against Function.map, one point against a Function call."""
    fns = casadi_peer.FUNCTIONS
    batch = [r["batch"][fn]["ours"] / r["batch"][fn]["casadi"] for r in results for fn in fns]
    point = {(r["name"], fn): r["per_point"][fn]["ours"] / r["per_point"][fn]["casadi"] for r in results for fn in fns}
    laws = [v for (_, fn), v in point.items() if fn.startswith("tau")]
    scalar = [r["per_point"][fn]["ours_batch1"] / r["per_point"][fn]["ours"] for r in results for fn in fns]
    return (
        f"- Python: the generated batch path beats CasADi's `Function.map` by {min(batch):.1f} to {max(batch):.1f} x "
        f"(goal: at least as fast: {'met' if min(batch) >= 1 else 'missed'}). One point runs the scalar path (the same "
        "program printed for Python floats and `math`, the inputs read by one `tolist` each, the result built by one `np.array` "
        f"call), {min(scalar):.0f} to {max(scalar):.0f} x faster than the vectorised path on a batch of one (its argument "
        "preparation and NumPy calls on arrays of one row): tau_body and tau_inertial take "
        f"{min(laws):.2f} to {max(laws):.2f} x CasADi's call time per point "
        f"(goal: at most 1: {'met' if max(laws) <= 1 else 'missed'}), all four functions {min(point.values()):.2f} to "
        f"{max(point.values()):.2f} x. Both paths check inputs and results alike; the C library is still the fastest "
        "route for a control loop (see the closed loop).\n"
    )


def closed_loop_section(loop: dict) -> list[str]:
    """The report's section "Closed loop" (markdown lines); empty text without a loop run."""
    lines = ["## Closed loop\n"]
    if loop:
        lines.append(
            f"{LOOP_VESSEL}, {loop['seconds']:g} s at 1 kHz ({loop['steps']} steps): tau_body every step, f_body integrated by RK4 "
            "(bench/closed_loop.py; the same Python integrator for both, only the calls differ). The C library is the generated "
            "double one, compiled with gcc -O2 into a shared object, called through ctypes.\n"
        )
        lines.append("| loop | wall time (s) | per step (us) |\n|---|---|---|")
        lines.append(f"| generated C via ctypes | {loop['wall_c']:.2f} | {loop['step_us_c']:.1f} |")
        lines.append(f"| generated Python | {loop['wall_python']:.2f} | {loop['step_us_python']:.1f} |")
        lines.append(
            f"\nThe C loop is {loop['wall_python'] / loop['wall_c']:.1f} x faster; the two runs end in the same state to "
            f"{loop['state_difference']:.1e} (relative); position error at the end {loop['final_position_error']:.3g} m.\n"
        )
    return lines


def run_script(script: str, args: list[str]) -> str:
    return subprocess.run([sys.executable, str(ROOT / "bench" / script), *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout


def fmt_rate(x: float) -> str:
    return f"{x / 1e6:.2f} M" if x >= 1e6 else f"{x / 1e3:.0f} k"


def m4f_part(names: list[str], sf_python: str | None, tmp: Path) -> list:
    """The on-target counts of every vessel (bench/m4f_bench.py), with SymForce's headers when its venv works."""
    missing = m4f_bench.missing_tools()
    if missing:
        raise RuntimeError("the Cortex-M4F part needs " + ", ".join(missing))
    out = []
    for name in names:
        print(f"[bench] {name} on the Cortex-M4F", flush=True)
        work = tmp / f"m4f-{name}"
        work.mkdir(parents=True, exist_ok=True)
        sf_dir, _ = symforce_headers(load_vessel(ROOT / "vessels" / f"{name}.yaml"), sf_python, work)
        out.append(m4f_bench.measure_vessel(name, work / "build", sf_dir))
    return out


def write_m4f(m4f: list, out: Path, firmware_doc: Path | None) -> None:
    """The figure of the on-target part, and the summary table of docs/firmware.md (when firmware_doc is given)."""
    m4f_bench.figure(m4f, out / "figures" / "bench_m4f.png")
    if firmware_doc is not None:
        firmware_doc.write_text(m4f_bench.replace_between(firmware_doc.read_text(), m4f_bench.firmware_table(m4f)))


def report(results: list[dict], loop: dict, derive_txt: str, per_fn_txt: str, quick: bool, meta: dict, m4f: list | None = None) -> str:
    L: list[str] = []
    add = L.append
    add("# Benchmarks\n")
    add(
        "Written by `make bench` (bench/run.py) as a whole; do not edit by hand. "
        + ("**QUICK RUN: tiny counts, the figures mean nothing.** " if quick else "")
        + f"Measured {meta['date']} on {meta['machine']} (load average at start {meta['load']}), "
        f"gcc/g++ {meta['gcc']}, CasADi {ca.__version__}, SymPy {meta['sympy']}, NumPy {np.__version__}, "
        f"SymForce {meta['symforce'] or 'not measured'}. The machine is shared (2 cores): instruction counts are the primary, "
        "repeatable figure; times are medians of repeated runs, all sides interleaved in one run.\n"
    )
    add("## The peers\n")
    add(
        "For M_eta, f_body, tau_body and tau_inertial of each craft, with the inputs of generated/<v>/c/<v>.h:\n\n"
        "- **ours**: the generated C (`<v>.c`, `<v>_f32.c`; `M_eta` from `<v>_analysis.c`, `<v>_analysis_f32.c`) through its public API, "
        "and the generated NumPy module.\n"
        "- **CasADi** (bench/casadi_peer.py): written as a CasADi user would, from the vessel data (numeric M, the damping "
        "entries D(nu), the restoring data, J in zyx Euler angles) and the laws as corrected in docs/errata.md (E2, E3); "
        "SX with `cse=True`; derivatives by `ca.gradient` (f_body) and `ca.jtimes` (p_r_dot, J_dot, M_eta_dot along the measured "
        "motion); CasADi's `CodeGenerator`, double and `casadi_real=float`. It does not use the toolchain's derivation or its .casadi files. "
        "Python: `Function` calls per point, `Function.map(N)` (serial) for batches.\n"
        "- **SymForce** (bench/symforce_peer.py): the same model and laws in `symforce.symbolic`, derivatives by `jacobian`, "
        "C++ by `codegen.CppConfig()` (its CSE), templated on the scalar, Eigen arguments; installed from PyPI into a "
        "bench-only venv (`.venv-symforce`, bench/requirements-symforce.lock), never into the main lock.\n"
        "- **sympy.lambdify**: the toolchain's SymPy expressions, steps substituted, `lambdify(modules=\"numpy\", cse=True)` (Python only).\n\n"
        f"C: every C file (ours, CasADi's) `gcc {' '.join(c_bench.C_FLAGS)}`, the harness and SymForce's header-only C++ "
        f"`g++ {' '.join(c_bench.CXX_FLAGS[:2])}` (Eigen 3.4), x86-64. The generated functions check their arguments (NULL, NaN/inf, "
        "pitch; see docs/codegen.md); CasADi's and SymForce's code checks nothing, so the comparison charges the generated code for the checks.\n"
    )
    for r in results:
        if r["symforce_missing"]:
            add(f"SymForce for {r['name']}: not measured: {r['symforce_missing']}.\n")
    add("## Equal work: the peers compute the same outputs\n")
    add(
        "Checked in this run before any timing (and in `make bench --quick`, tests/test_bench.py): the largest difference "
        "relative to the largest entry of the generated output, C at the 8 test vectors of generated/<v>/c/test_<v>_vectors.h, Python at "
        f"4 seeded points. Double must agree within {RTOL:g} or the run stops; the float builds are compared with the generated double "
        f"output within {FLOAT_RTOL:g}.\n"
    )
    add("| vessel | check | largest relative difference |\n|---|---|---|")
    for r in results:
        for k, v in r["check"].items():
            add(f"| {r['name']} | {k} | {v:.1e} |")
    add("")
    add("## C: instructions per call (valgrind --tool=callgrind)\n")
    add(
        "Inclusive cost of each entry point (libm included) / calls, cycling the 8 test vectors. Ratio = ours / peer; "
        f"the goal is ours <= {GOAL} x CasADi. \"arithmetic alone\" is the same generated function with every argument check "
        "removed (bench/c_bench.py `unchecked_source`: the same loads, arithmetic and stores; its outputs are checked bit for bit "
        "against the generated function's), at the same inputs; \"checks\" is the difference, what the public API's validation "
        "costs on the fast path (NULL tests, the pose, the pitch, the outputs; docs/codegen.md, \"Argument checks\").\n"
    )
    add(f"| vessel | function | precision | ours | arithmetic alone | checks | CasADi | SymForce | ours/CasADi | ours/SymForce | goal <= {GOAL} |")
    add("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        for fn in casadi_peer.FUNCTIONS:
            for p in ("double", "float"):
                o, c = r["instr"][f"ours|{fn}|{p}"], r["instr"][f"casadi|{fn}|{p}"]
                s = r["instr"].get(f"symforce|{fn}|{p}")
                ar = r["arith_instr"].get(f"ours|{fn}|{p}", float("nan"))
                sf_txt, sf_ratio = (f"{s:.0f}", f"{o / s:.2f}") if s else ("-", "-")
                goal = "met" if o <= GOAL * c else "missed"
                add(f"| {r['name']} | {fn} | {p} | {o:.0f} | {ar:.0f} | {o - ar:.0f} | {c:.0f} | {sf_txt} | {o / c:.2f} | {sf_ratio} | {goal} |")
    add("")
    add("## C: nanoseconds per call\n")
    add("Median over rounds of the same calls as above, all implementations interleaved in each round.\n")
    add("| vessel | function | precision | ours | CasADi | SymForce | ours/CasADi |\n|---|---|---|---|---|---|---|")
    for r in results:
        for fn in casadi_peer.FUNCTIONS:
            for p in ("double", "float"):
                o, c = r["ns"][f"ours|{fn}|{p}"], r["ns"][f"casadi|{fn}|{p}"]
                s = r["ns"].get(f"symforce|{fn}|{p}")
                add(f"| {r['name']} | {fn} | {p} | {o:.1f} | {c:.1f} | {f'{s:.1f}' if s else '-'} | {o / c:.2f} |")
    add("")
    L.extend(python_section(results))
    gen = [r["generate"] for r in results if r["generate"] is not None]
    L.extend(gen_time.section(gen, {**meta, "repeats": GEN_TIME_REPEATS}, {r["name"]: r["casadi_build_s"] for r in results}))
    add("")
    L.extend(closed_loop_section(loop))
    add("## Findings\n")
    ratios = [
        (r["name"], fn, p, r["instr"][f"ours|{fn}|{p}"] / r["instr"][f"casadi|{fn}|{p}"])
        for r in results
        for fn in casadi_peer.FUNCTIONS
        for p in ("double", "float")
    ]
    laws = [x for x in ratios if x[1].startswith("tau")]
    missed = [x for x in laws if x[3] > GOAL]
    checks = [
        r["instr"][key] - r["arith_instr"][key]
        for r in results
        for key in (f"ours|{fn}|{p}" for fn in ("tau_body", "tau_inertial") for p in ("double", "float"))
        if key in r["arith_instr"]
    ]
    miss_txt = "; ".join(f"{v} {fn} {p} {x:.2f}" for v, fn, p, x in missed) or "none"
    add(
        f"- **Goal: both laws <= {GOAL} x CasADi's instructions, double and float: {'met' if not missed else 'missed'}** "
        f"({len(laws) - len(missed)} of {len(laws)} law cases; missed: {miss_txt}). For the laws, ours/CasADi is "
        f"{min(x[3] for x in laws):.2f} to {max(x[3] for x in laws):.2f}. "
        f"The argument checks of a law cost {min(checks):.0f} to {max(checks):.0f} instructions per call (the column \"checks\"): "
        "the NULL tests, the pose, the pitch and the n outputs on the fast path, every other input only on the slow path "
        "(docs/codegen.md, \"Argument checks\"); a scan of every input had cost about 300 (3 DOF) and 1030 (6 DOF). "
        "The generated code computes sin and cos of each angle with its own inline helper, once per angle (docs/codegen.md, "
        "\"Sine and cosine\"; 50 to 60 instructions per angle); CasADi's calls libm's sin and cos, which gcc fuses into one "
        "glibc sincos call of about 120 to 136 instructions per angle. The helper's libm fallback for huge angles still makes "
        "gcc keep the law's seven pointer arguments in callee-saved registers (six pushes and pops); CasADi's entry point "
        "takes two pointer arrays. A 3-DOF law has one angle, so those fixed costs weigh most there.\n"
        "- Input loading in the C generator: each input element is loaded just before the first statement that reads it "
        "(codegen/backends/c/render.py), not all at the top: loading the 3n^2 gains first made gcc spill them to the stack "
        "and read them back. Measured on 2026-12-13 (same harness, "
        "same templates, before and after the change): about 5 % fewer instructions for the 6-DOF laws (rexrov tau_body 3316 -> 3167, "
        "tau_inertial 5553 -> 5250 in double). CSE across the whole law, constant folding, one sine-cosine evaluation per angle and "
        "the zeros of M and J were already exploited (SymPy's cse over all steps and outputs; M^-1 folded; the inline sine-cosine helper; "
        "structural zeros never printed).\n"
        "- Evaluated and not adopted: the finiteness checks of the inputs and of the results as one NaN probe, "
        "isnan(0 * x_1 + 0 * x_2 + ...), instead of a call to a loop that tests isfinite() per element and branches (0 * x is "
        "+-0 for a finite x and NaN otherwise, so the sum is NaN iff an element is not finite, and it cannot overflow). "
        "Measured on 2026-12-13 (callgrind, the same inputs, generated code before and after): open_frame_uuv tau_body "
        "750 -> 653 and tau_inertial 903 -> 813 instructions per call, rexrov tau_body 3124 -> 2589 and tau_inertial "
        "5206 -> 4720 (double, gcc -O2), still 1.1 to 1.3 x CasADi. But cppcheck 2.10's value flow then took 2 min 15 s on "
        "rexrov.c instead of 24 s (also with one short statement per term), which would add minutes to make test's "
        "analysis. The present checks test n outputs instead of every input, after one early test of the pose that keeps "
        "cppcheck's time as it was (docs/codegen.md).\n"
        "- In float, CasADi's `casadi_real=float` code still calls the double libm (sin, cos, floor) and converts, so the generated "
        "float code (float arithmetic, its inline float sine and cosine) wins there; SymForce's float C++ uses the float overloads.\n"
    )
    add(python_finding(results))
    add("![instructions per call](figures/bench.png)\n")
    add("## Derivation time (bench/derive.py)\n")
    add("Wall time in seconds, minimum of 3 runs, each a fresh Python process (empty SymPy cache): import, load (validate the file), "
        "derive (both port-Hamiltonian models and both controllers), catalog (the identity catalog, 200 points per numerical identity).\n")
    add("```\n" + derive_txt.strip() + "\n```\n")
    add("## Generated code, every function (bench/codegen_callgrind.py)\n")
    add("Per function: arithmetic after CSE as printed (`summary(model)`), instructions per call of the generated C (gcc 12 -O2, callgrind, "
        "inclusive of libm, mean over the calls on the 8 test vectors), and NumPy throughput of one batch.\n")
    add(per_fn_txt.strip() + "\n")
    add("## Stack frames\n")
    add("Largest frame (bytes, `-fstack-usage`, -O2; every one `static`) of each library: register spills of the long straight-line "
        "functions. The generated headers refer to this table.\n")
    add("| vessel | x86-64 double | x86-64 float | Cortex-M4F float (arm-none-eabi-gcc, -mfpu=fpv4-sp-d16) |\n|---|---|---|---|")
    for r in results:
        s = r["stack"]
        add(f"| {r['name']} | {s['x86-64 double']} | {s['x86-64 float']} | {s['Cortex-M4F float']} |")
    add("")
    L.extend(m4f_bench.section(m4f or []))
    add("")
    return "\n".join(L) + "\n"


def figure(results: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cols = min(3, len(results))
    rows = -(-len(results) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.8 * cols + 0.5, 3.9 * rows + 0.6), squeeze=False)
    for ax in axes.flat[len(results) :]:
        ax.set_visible(False)
    labels = [("ours", "ours (generated C)", "tab:blue"), ("casadi", "CasADi codegen", "tab:orange"), ("symforce", "SymForce C++", "tab:green")]
    for ax, r in zip(axes.flat, results):
        x = np.arange(len(casadi_peer.FUNCTIONS))
        for k, (key, label, color) in enumerate(labels):
            vals = [r["instr"].get(f"{key}|{fn}|double", 0.0) for fn in casadi_peer.FUNCTIONS]
            ax.bar(x + (k - 1) * 0.27, vals, 0.27, label=label, color=color)
        checks = [r["instr"][f"ours|{fn}|double"] - r["arith_instr"].get(f"ours|{fn}|double", 0.0) for fn in casadi_peer.FUNCTIONS]
        ax.bar(x - 0.27, checks, 0.27, color="none", edgecolor="black", hatch="//", label="of which the argument checks")
        ax.set_xticks(x, casadi_peer.FUNCTIONS, rotation=20)
        ax.set_title(f"{r['name']} ({r['dof']} DOF), double")
        ax.set_ylabel("instructions per call (callgrind)")
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=8, loc="upper left")
    fig.suptitle("Instructions per call, gcc -O2 x86-64 (lower is better)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vessels", nargs="*")
    ap.add_argument("--quick", action="store_true", default=os.environ.get("BENCH_QUICK") == "1")
    ap.add_argument("--out", default=None, help="folder for benchmarks.md and figures/bench.png (default: docs; --quick: a temp folder)")
    ap.add_argument("--m4f-only", action="store_true", help="only the Cortex-M4F part: its section of OUT/benchmarks.md, its figure, docs/firmware.md's table")
    ap.add_argument("--symforce-python", default=str(ROOT / ".venv-symforce" / "bin" / "python"))
    args = ap.parse_args(argv)
    if args.out is None:
        args.out = str(ROOT / "docs") if not args.quick else tempfile.mkdtemp(prefix="bench-quick-")
    out = Path(args.out)
    names = args.vessels or (
        [LOOP_VESSEL] if args.quick else sorted(p.name for p in (ROOT / "generated").iterdir() if (ROOT / "vessels" / f"{p.name}.yaml").exists())
    )
    meta = {
        "date": time.strftime("%Y-%m-%d"),
        "machine": f"{platform.machine()} ({os.cpu_count()} cores)",
        "load": f"{os.getloadavg()[0]:.2f}",
        "gcc": subprocess.run(["gcc", "-dumpfullversion"], capture_output=True, text=True).stdout.strip(),
        "sympy": __import__("sympy").__version__,
        "symforce": None,
    }
    firmware_doc = None if args.quick else ROOT / "docs" / "firmware.md"
    if args.m4f_only:
        with tempfile.TemporaryDirectory() as tmp:
            m4f = m4f_part(names, args.symforce_python, Path(tmp))
        doc = out / "benchmarks.md"
        doc.write_text(m4f_bench.replace_between(doc.read_text() if doc.exists() else "# Benchmarks\n", m4f_bench.section(m4f, args.quick)))
        write_m4f(m4f, out, firmware_doc)
        print(f"[bench] wrote the Cortex-M4F section of {doc} and {out / 'figures' / 'bench_m4f.png'}")
        return 0
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            print(f"[bench] {name}", flush=True)
            r = bench_vessel(name, args.quick, args.symforce_python, Path(tmp) / name)
            meta["symforce"] = meta["symforce"] or r["symforce"]
            results.append(r)
        print("[bench] closed loop", flush=True)
        loop = closed_loop.run(LOOP_VESSEL, 0.2 if args.quick else 100.0, Path(tmp))
        m4f = m4f_part(names, args.symforce_python, Path(tmp))
    print("[bench] derive.py, codegen_callgrind.py", flush=True)
    derive_txt = run_script("derive.py", [str(ROOT / "vessels" / f"{n}.yaml") for n in names] + (["--repeats", "1"] if args.quick else []))
    per_fn_txt = run_script("codegen_callgrind.py", (["--quick"] if args.quick else []) + names)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    (out / "benchmarks.md").write_text(report(results, loop, derive_txt, per_fn_txt, args.quick, meta, m4f))
    figure(results, out / "figures" / "bench.png")
    gen = [r["generate"] for r in results if r["generate"] is not None]
    if gen:
        gen_time.figure(gen, out / "figures" / "gen_time.png")
    write_m4f(m4f, out, firmware_doc)
    print(f"[bench] wrote {out / 'benchmarks.md'} and {out / 'figures' / 'bench.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
