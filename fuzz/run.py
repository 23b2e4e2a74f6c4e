"""Build and run the libFuzzer harnesses of the generated C: tau_body, tau_inertial, the laws with integral
action tau_body_integral and tau_inertial_integral, f_body and the reference filter's reference_step of every
craft in generated/, double and float library.

    python fuzz/run.py                       # every target for FUZZ_SECONDS (default 60) s each (`make fuzz`)
    python fuzz/run.py --seconds 10 --vessel rexrov --function tau_body
    python fuzz/run.py --smoke               # a short fixed number of runs per target (tests/test_hardening.py)

Each target is one binary, clang -fsanitize=fuzzer,address,undefined,float-divide-by-zero,
float-cast-overflow -fno-sanitize-recover=all, built from fuzz/fuzz_controller.c, fuzz/fuzz_f_body.c or fuzz/fuzz_reference.c
and the library source compiled with the same sanitizers and the fuzzer's coverage instrumentation.
Everything goes under --out (default build/fuzz, which .gitignore excludes): objects, binaries,
corpus/<target>/ (kept between runs, seeded with a few decoded-physical inputs), artifacts/ (inputs
that crashed). Prints executions and executions per second per target; exit status 1 when a target
crashed (the oracle's abort, a sanitizer report, a timeout) or did not build.
"""

from __future__ import annotations

import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FUZZ = ROOT / "fuzz"
GENERATED = ROOT / "generated"
FUNCTIONS = ("tau_body", "tau_inertial", "tau_body_integral", "tau_inertial_integral", "f_body", "reference_step")
#: The harness of each function that is not a tracking law (fuzz_controller.c takes those, with -DFUZZ_FUNCTION=).
HARNESSES = {"f_body": "fuzz_f_body.c", "reference_step": "fuzz_reference.c"}
PRECISIONS = ("double", "float")
#: The sanitizers (ASan, UBSan with the float checks); the fuzzer itself is added for the link of each target.
SANITIZERS = "address,undefined,float-divide-by-zero,float-cast-overflow"
SAN_FLAGS = (f"-fsanitize={SANITIZERS}", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-g")
LIBRARY_FLAGS = ("-std=c99", "-fsanitize=fuzzer-no-link", *SAN_FLAGS)
TARGET_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Werror", f"-fsanitize=fuzzer,{SANITIZERS}", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-g")
#: Longest input the harnesses read (a 6-DOF law with integral action: 1 + 1 + 3 * 11 + 2 * 180 bytes), with room.
MAX_LEN = 512
SMOKE_RUNS = 2000


@dataclass(frozen=True)
class Target:
    vessel: str
    function: str
    precision: str

    @property
    def name(self) -> str:
        return f"{self.vessel}_{self.function}_{self.precision}"

    @property
    def prefix(self) -> str:
        """The C prefix of the library: rexrov or rexrov_f32."""
        return self.vessel if self.precision == "double" else f"{self.vessel}_f32"

    @property
    def harness(self) -> Path:
        return FUZZ / HARNESSES.get(self.function, "fuzz_controller.c")


@dataclass(frozen=True)
class Result:
    target: Target
    ok: bool
    executions: int
    exec_per_sec: int
    seconds: float
    corpus: int
    detail: str  # the oracle's or the sanitizer's message when it crashed


def vessels() -> list[str]:
    """Every craft with generated C, sorted (found on disk, never a fixed list)."""
    return sorted(p.parent.parent.name for p in GENERATED.glob("*/c/*.h") if p.name == f"{p.parent.parent.name}.h")


def targets(only_vessels: list[str] | None = None, functions: tuple[str, ...] = FUNCTIONS, precisions: tuple[str, ...] = PRECISIONS) -> list[Target]:
    names = vessels() if not only_vessels else only_vessels
    return [Target(v, f, p) for v in names for f in functions for p in precisions]


def defines(vessel: str, precision: str, function: str | None = None) -> list[str]:
    """The -D macros that make a harness (fuzz_common.h) use one vessel's library in one precision."""
    prefix = vessel if precision == "double" else f"{vessel}_f32"
    out = [
        f'-DFUZZ_HEADER="{prefix}.h"',
        f"-DFUZZ_PREFIX={prefix}",
        f"-DFUZZ_LIB_UPPER={prefix.upper()}",
        f"-DFUZZ_UPPER={vessel.upper()}",
        f"-DFUZZ_FLOAT={int(precision == 'float')}",
        f"-I{GENERATED / vessel / 'c'}",
        f"-I{FUZZ}",
    ]
    if function is not None and function not in HARNESSES:
        out.append(f"-DFUZZ_FUNCTION={function}")
        if function.endswith("_integral"):
            out.append("-DFUZZ_INTEGRAL=1")
    return out


def _run(cmd: list[str], timeout: float = 600) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout[-2000:]}{proc.stderr[-4000:]}")


def compile_library(clang: str, vessel: str, precision: str, obj: Path, opt: str, extra: tuple[str, ...] = ()) -> Path:
    """The library source of one vessel and precision, with the sanitizers and the coverage instrumentation."""
    prefix = vessel if precision == "double" else f"{vessel}_f32"
    obj.parent.mkdir(parents=True, exist_ok=True)
    _run([clang, *LIBRARY_FLAGS, opt, *extra, "-c", str(GENERATED / vessel / "c" / f"{prefix}.c"), "-o", str(obj)])
    return obj


def link_target(clang: str, target: Target, objects: list[Path], exe: Path, opt: str, extra: tuple[str, ...] = (), harness: Path | None = None) -> Path:
    exe.parent.mkdir(parents=True, exist_ok=True)
    src = harness or target.harness
    _run([clang, *TARGET_FLAGS, opt, *defines(target.vessel, target.precision, target.function), *extra, str(src), *map(str, objects), "-lm", "-o", str(exe)])
    return exe


def build(clang: str, todo: list[Target], out: Path, opt: str, jobs: int) -> dict[Target, Path]:
    """Every target's binary: each library object once, then one link per target; `jobs` in parallel."""
    libs = sorted({(t.vessel, t.precision) for t in todo})
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        objs = dict(zip(libs, pool.map(lambda vp: compile_library(clang, vp[0], vp[1], out / "obj" / f"{vp[0]}_{vp[1]}.o", opt), libs)))
        exes = list(pool.map(lambda t: link_target(clang, t, [objs[t.vessel, t.precision]], out / "bin" / t.name, opt), todo))
    return dict(zip(todo, exes))


def seed_corpus(target: Target, corpus: Path) -> None:
    """A few inputs from which mutation starts: physical values only, one and three special elements,
    everything scaled by 10^k (mode bytes 0, 1, 3, 12 of fuzz_common.h), from a seeded generator."""
    corpus.mkdir(parents=True, exist_ok=True)
    if any(corpus.iterdir()):
        return
    rng = random.Random(target.name)
    for k, mode in enumerate((0, 0, 1, 3, 12)):
        body = bytes(rng.randrange(256) for _ in range(MAX_LEN - 1))
        (corpus / f"seed{k}").write_bytes(bytes([mode]) + body)


_STAT = re.compile(r"stat::(\w+):\s+(\d+)")


def run_target(target: Target, exe: Path, out: Path, seconds: float | None, runs: int | None, corpus: Path | None = None) -> Result:
    """Fuzz one target for `seconds` (or `runs` executions) from its corpus; the result and its statistics."""
    corpus = corpus or out / "corpus" / target.name
    seed_corpus(target, corpus)
    artifacts = out / "artifacts"
    artifacts.mkdir(parents=True, exist_ok=True)
    cmd = [str(exe), f"-max_len={MAX_LEN}", "-timeout=10", "-rss_limit_mb=2048", "-print_final_stats=1", f"-artifact_prefix={artifacts}/{target.name}-"]
    if runs is not None:
        cmd += [f"-runs={runs}", "-seed=1"]
    if seconds is not None:
        cmd.append(f"-max_total_time={int(seconds)}")
    cmd.append(str(corpus))
    start = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=(seconds or 0) + 600)
    elapsed = time.monotonic() - start
    stats = {k: int(v) for k, v in _STAT.findall(proc.stderr)}
    detail = ""
    if proc.returncode != 0:
        keys = ("fuzz oracle violated", "runtime error", "ERROR:", "Test unit written")
        lines = [line for line in proc.stderr.splitlines() if any(k in line for k in keys)]
        detail = "\n".join(lines) or proc.stderr[-3000:]
    return Result(
        target=target,
        ok=proc.returncode == 0,
        executions=stats.get("number_of_executed_units", 0),
        exec_per_sec=stats.get("average_exec_per_sec", 0),
        seconds=elapsed,
        corpus=sum(1 for _ in corpus.iterdir()),
        detail=detail,
    )


def report(results: list[Result]) -> str:
    rows = [f"{'target':<40} {'executions':>12} {'exec/s':>8} {'seconds':>8} {'corpus':>7}  result"]
    for r in results:
        rows.append(f"{r.target.name:<40} {r.executions:>12} {r.exec_per_sec:>8} {r.seconds:>8.1f} {r.corpus:>7}  {'ok' if r.ok else 'CRASH'}")
        if not r.ok:
            rows.extend("    " + line for line in r.detail.splitlines())
    total = sum(r.executions for r in results)
    rows.append(f"{len(results)} targets, {total} executions in {sum(r.seconds for r in results):.1f} s, {sum(not r.ok for r in results)} crashed")
    return "\n".join(rows)


def fuzz(
    todo: list[Target], out: Path, seconds: float | None, runs: int | None, opt: str, jobs: int, clang: str = "clang", corpus_root: Path | None = None
) -> list[Result]:
    """Build every target, then run them `jobs` at a time."""
    exes = build(clang, todo, out, opt, jobs)

    def one(t: Target) -> Result:
        return run_target(t, exes[t], out, seconds, runs, corpus=(corpus_root / t.name) if corpus_root else None)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(one, todo))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=float(os.environ.get("FUZZ_SECONDS", "60")), help="per target (default FUZZ_SECONDS or 60)")
    ap.add_argument("--smoke", action="store_true", help=f"{SMOKE_RUNS} runs per target at -O0, a fresh corpus (the test suite's run)")
    ap.add_argument("--runs", type=int, default=None, help="executions per target instead of a time limit")
    ap.add_argument("--vessel", action="append", help="only this craft (repeatable)")
    ap.add_argument("--function", action="append", choices=FUNCTIONS)
    ap.add_argument("--precision", action="append", choices=PRECISIONS)
    ap.add_argument("--out", type=Path, default=ROOT / "build" / "fuzz")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("FUZZ_JOBS", "1")), help="targets built and run at once (default FUZZ_JOBS or 1)")
    ap.add_argument("--opt", default=None, help="optimisation flag (default -O1; -O0 with --smoke)")
    args = ap.parse_args(argv)
    clang = shutil.which("clang")
    if clang is None:
        print("clang not found (Debian: apt-get install clang libclang-rt-14-dev)", file=sys.stderr)
        return 2
    todo = targets(args.vessel, tuple(args.function or FUNCTIONS), tuple(args.precision or PRECISIONS))
    runs = SMOKE_RUNS if args.smoke and args.runs is None else args.runs
    seconds = None if runs is not None else args.seconds
    opt = args.opt or ("-O0" if args.smoke else "-O1")
    budget = f"{runs} runs" if runs is not None else f"{seconds:g} s"
    print(f"{len(todo)} targets, {budget} each, {opt}, out {args.out}", flush=True)
    results = fuzz(todo, args.out, seconds, runs, opt, args.jobs, clang)
    print(report(results))
    return 0 if all(r.ok for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
