"""Benchmark: wall time of the derivation (load, validate, derive) and of the identity catalog, per vessel.

Run with `make bench` (bench/run.py runs it); `bench/derive.py [--repeats N] [VESSEL.yaml ...]`. Each figure is the minimum of REPEATS fresh runs, each in
its own subprocess so that SymPy's cache starts empty, as it does for `make generate`.
The machine is shared and noisy: read the minimum, and compare ratios from one run.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
REPEATS = 3

CHILD = """
import json, sys, time
t0 = time.perf_counter()
from marine_ph.derivations import derive, load_vessel
from marine_ph.derivations.identities import Samples, run_catalog
t1 = time.perf_counter()
v = load_vessel(sys.argv[1])
t2 = time.perf_counter()
m = derive(v)
t3 = time.perf_counter()
results = run_catalog(m, Samples(m))
t4 = time.perf_counter()
assert all(r.passed for r in results)
print(json.dumps({"import": t1 - t0, "load": t2 - t1, "derive": t3 - t2, "catalog": t4 - t3}))
"""


def main() -> None:
    args = sys.argv[1:]
    repeats = REPEATS
    if "--repeats" in args:
        k = args.index("--repeats")
        repeats = int(args[k + 1])
        del args[k : k + 2]
    files = args or sorted(str(p) for p in (ROOT / "vessels").glob("*.yaml"))
    print(f"{'vessel':<20} {'import':>7} {'load':>7} {'derive':>7} {'load+derive':>12} {'catalog':>8}   (s, min of {repeats})")
    for f in files:
        runs = []
        for _ in range(repeats):
            out = subprocess.run([sys.executable, "-c", CHILD, f], cwd=ROOT, capture_output=True, text=True, check=True)
            runs.append(json.loads(out.stdout))
        best = {k: min(r[k] for r in runs) for k in runs[0]}
        name = Path(f).stem
        print(
            f"{name:<20} {best['import']:7.2f} {best['load']:7.2f} {best['derive']:7.2f} "
            f"{best['load'] + best['derive']:12.2f} {best['catalog']:8.2f}"
        )


if __name__ == "__main__":
    main()
