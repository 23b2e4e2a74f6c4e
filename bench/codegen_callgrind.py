"""Cost of the generated code, per function: operations after CSE, instructions per call of the C
(valgrind --tool=callgrind, exact and repeatable), and NumPy batch throughput (N = 10000).

    .venv/bin/python bench/codegen_callgrind.py [--quick] [VESSEL ...]   (default: every vessel with generated/ output)

Prints one Markdown table per vessel (the figures of docs/benchmarks.md). The C is compiled with
gcc -O2 from generated/<vessel>/c; each function is called CALLS times on its test vectors, and the
instruction count is callgrind's inclusive cost of the function (libm calls included) / CALLS.
"""

from __future__ import annotations

import importlib.util
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from marine_ph.codegen.generate import summary  # noqa: E402
from marine_ph.codegen.spec import function_specs  # noqa: E402
from marine_ph.derivations import derive, load_vessel  # noqa: E402

CALLS = 1000
BATCH = 10000
REPEATS = 5


def harness(name: str, specs: list, precision: str) -> str:
    stem = name if precision == "double" else f"{name}_f32"
    scalar = "double" if precision == "double" else "float"
    analysis = f"{name}_analysis" if precision == "double" else f"{name}_analysis_f32"
    lines = [f'#include "{analysis}.h"', f'#include "test_{name}_vectors.h"', "#include <stddef.h>", "", "int main(void)", "{"]
    lines += [f"    {scalar} out[64];", f"    {scalar} in[256];", f"    {stem}_gains_t g;", f"    {stem}_integral_gains_t gi;"]
    lines += ["    size_t k, i;", "    int s = 0;"]
    for spec in specs:
        total = sum(i.size for i in spec.inputs)
        args, off = [], 0
        for inp in spec.inputs:
            if inp.is_gain:
                continue
            args.append(f"in + {off}")
            off += inp.size
        gains = "gi" if spec.gain_struct == "integral_gains" else "g"
        if spec.has_gains:
            args.append(f"&{gains}")
        args += [f"out + {o.offset}" if o.offset else "out" for o in spec.outputs]
        lines.append(f"    for (k = 0; k < {CALLS}u; ++k) {{")
        if total:
            lines.append(f"        for (i = 0; i < {total}u; ++i) in[i] = ({scalar})tv_{spec.name}_in[(k % 8u) * {total}u + i];")
        if spec.has_gains:
            nn = spec.inputs[-1].size
            copy = " ".join(f"{gains}.{inp.name}[i] = in[{off + k * nn} + i];" for k, inp in enumerate(spec.gain_inputs))
            lines.append(f"        for (i = 0; i < {nn}u; ++i) {{ {copy} }}")
        lines.append(f"        s += {stem}_{spec.name}({', '.join(args)});")
        lines.append("    }")
    lines += ["    return s != 0;", "}", ""]
    return "\n".join(lines)


def callgrind(name: str, specs: list, precision: str, tmp: Path) -> dict[str, float]:
    stem = name if precision == "double" else f"{name}_f32"
    for f in (ROOT / "generated" / name / "c").iterdir():
        shutil.copy(f, tmp / f.name)
    (tmp / f"bench_{stem}.c").write_text(harness(name, specs, precision))
    exe = tmp / f"bench_{stem}"
    analysis = f"{name}_analysis" if precision == "double" else f"{name}_analysis_f32"
    subprocess.run(["gcc", "-std=c99", "-O2", "-g", "-o", str(exe), f"bench_{stem}.c", f"{stem}.c", f"{analysis}.c", "-lm"], cwd=tmp, check=True)
    out = tmp / f"callgrind.{stem}.out"
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(exe)], cwd=tmp, check=True, capture_output=True)
    ann = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", str(out)], capture_output=True, text=True, check=True).stdout
    costs = {}
    for line in ann.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+\S*:?" + re.escape(stem) + r"_(\w+)\b", line) or re.match(
            r"\s*([\d,]+)\s+\S*:" + re.escape(stem) + r"_(\w+)\b", line
        )
        if m and m.group(2) in {s.name for s in specs}:
            costs[m.group(2)] = int(m.group(1).replace(",", "")) / CALLS
    return costs


def python_throughput(name: str, specs: list, model) -> dict[str, float]:
    path = ROOT / "generated" / name / "python" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"bench_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    from marine_ph.codegen.reference import sample_points

    rng = np.random.default_rng(1)
    base = sample_points(model, 16, 7)
    rates = {}
    for s in specs:
        if not s.inputs:
            continue
        args = []
        for inp in s.inputs:
            rows = np.array([p[inp.name] for p in base])[rng.integers(0, len(base), BATCH)]
            args.append(rows.reshape(BATCH, *inp.shape))
        fn = getattr(mod, s.name)
        best = float("inf")
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            fn(*args)
            best = min(best, time.perf_counter() - t0)
        rates[s.name] = BATCH / best
    return rates


def main(argv: list[str]) -> int:
    global CALLS, BATCH, REPEATS
    if "--quick" in argv:  # tiny counts, for tests/test_bench.py
        argv = [a for a in argv if a != "--quick"]
        CALLS, BATCH, REPEATS = 16, 100, 1
    names = argv or sorted(p.name for p in (ROOT / "generated").iterdir() if p.is_dir())
    for name in names:
        model = derive(load_vessel(ROOT / "vessels" / f"{name}.yaml"))
        specs = function_specs(model)
        ops = summary(model)
        with tempfile.TemporaryDirectory() as tmp:
            ir_d = callgrind(name, specs, "double", Path(tmp))
            ir_f = callgrind(name, specs, "float", Path(tmp))
        rates = python_throughput(name, specs, model)
        print(f"\n### {name} ({model.dof} DOF)\n")
        print(f"| function | ops after CSE (add/mul/div/call) | C double instr/call | C float instr/call | NumPy calls/s (N={BATCH}) |")
        print("|---|---|---|---|---|")
        for s in specs:
            o = ops[s.name]
            rate = f"{rates[s.name] / 1e6:.2f} M" if s.name in rates else "-"
            print(
                f"| {s.name} | {o['total']} ({o['add']}/{o['mul']}/{o['div']}/{o['call']}) | {ir_d.get(s.name, float('nan')):.0f} | "
                f"{ir_f.get(s.name, float('nan')):.0f} | {rate} |"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
