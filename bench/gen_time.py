"""Generation time: wall and CPU time of `marine-ph generate <vessel>` per shipped craft.

    .venv/bin/python bench/gen_time.py [--repeats N] [--out DIR] [--json FILE | --from-json FILE] [VESSEL.yaml ...]

Each craft is generated N times (default 3), each run a fresh process writing into a temporary folder
(`marine-ph generate vessels/<v>.yaml --out TMP --docs TMP`, what `make generate VESSEL=...` runs, with
the same checks); the wall time and the CPU time (user + system of the child, from wait4) are the
medians of the runs. Writes DIR/figures/gen_time.png (default DIR: docs) and replaces the section
"Generation time" of DIR/benchmarks.md (between BEGIN and END; appended when absent), and prints the
table. `make bench` (bench/run.py) runs the same measurement as part of the whole report.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The goal of every 6-DOF craft, wall seconds of `make generate VESSEL=...`.
GOAL_S = 10.0
BEGIN = "<!-- gen-time:begin (written by bench/gen_time.py and bench/run.py; do not edit by hand) -->"
END = "<!-- gen-time:end -->"


def catalog_rows() -> int:
    """The number of rows of the identity catalog (each craft runs every row)."""
    from marine_ph.derivations.identities import CATALOG

    return len(CATALOG)


def command(vessel: Path, out: Path) -> list[str]:
    """The `marine-ph generate` command line of the installed console script (the module when the script is absent)."""
    script = Path(sys.executable).parent / "marine-ph"
    head = [str(script)] if script.exists() else [sys.executable, "-m", "marine_ph.codegen"]
    return [*head, "generate", str(vessel), "--out", str(out / "gen"), "--docs", str(out / "docs")]


def run_once(vessel: Path) -> tuple[float, float]:
    """(wall s, CPU s = user + system) of one `marine-ph generate` of ``vessel`` into a temporary folder."""
    with tempfile.TemporaryDirectory(prefix="gen-time-") as tmp:
        t0 = time.perf_counter()
        proc = subprocess.Popen(command(vessel, Path(tmp)), cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
        err = proc.stderr.read().decode() if proc.stderr else ""
        if proc.stderr:
            proc.stderr.close()
        if proc.returncode != 0:
            raise RuntimeError(f"marine-ph generate {vessel} failed ({proc.returncode}): {err[-2000:]}")
    return wall, usage.ru_utime + usage.ru_stime


def measure(vessel: Path, repeats: int = 3) -> dict:
    """Median wall and CPU time of ``repeats`` runs of `marine-ph generate vessel`, with every run's figures."""
    walls, cpus = [], []
    for _ in range(repeats):
        wall, cpu = run_once(vessel)
        walls.append(wall)
        cpus.append(cpu)
    from marine_ph.derivations import load_vessel

    dof = load_vessel(vessel).dof
    return {"name": vessel.stem, "dof": dof, "wall_s": statistics.median(walls), "cpu_s": statistics.median(cpus), "walls": walls, "cpus": cpus}


#: The same measurement (3 runs per craft, median) of the toolchain before the generation-time changes (commit 5452aa5),
#: per craft: (wall s, CPU s); its runs were interleaved with runs of the changed toolchain on the same shared machine.
BEFORE: dict[str, tuple[float, float]] = {
    "bluerov2_heavy": (14.1, 13.8),
    "cybership2": (5.2, 4.7),
    "open_frame_uuv": (3.5, 3.3),
    "remus100": (20.4, 19.5),
    "rexrov": (25.3, 24.3),
    "supply": (3.4, 3.2),
}
BEFORE_DATE = "commit 5452aa5, measured 2026-12-16, its runs interleaved with runs of the changed toolchain, load average 2.4 to 3.1"

#: What the profile showed and what was changed (the section's findings; product text, third person).
FINDINGS = """\
### Where the time goes

Profile (cProfile, and process CPU time per stage and per catalog row) of `marine-ph generate vessels/rexrov.yaml`, the
largest craft, with the 49-row catalog, before the changes of this section's last list (about 17.8 s of CPU on the loaded
machine): start-up 1.2 s, derivation 1.8 s, identity catalog 11.9 s, code generation and test vectors about 4 s, one stage
after the other on one core.

- **The integral extension's rows** took 5.4 s of the catalog, 3 s of it SymPy's `Matrix.jacobian` of the extended virtual
  system (18 x 18 entries per frame), which the structured Jacobian of the plain virtual loop did not yet cover.
- **Compiling expressions for numerical evaluation** is most of the rest: about 66 distinct expression lists, each reduced
  once by SymPy's `cse` (about 3.7 s) and printed by lambdify (about 3 s); no list is compiled twice, and no single list
  dominates (the largest, the closed-loop virtual system, about 0.7 s).
- **Start-up** imported `scipy.integrate` (0.5 s) for the simulation, which `generate` never runs.
- The catalog, the errata and the code generation ran in sequence, although they only share the derived model (and the
  reduced expressions of the model functions, which both the catalog and the 40-digit reference evaluate).
- Not significant: drawing the samples (200 points), evaluating the 40-digit reference at the test points, the numerical
  checks themselves and the proofs of the rates.

Profile of the two processes of rexrov before the last list of changes below (commit 5d0fd2d; medians of 3 runs from 9.3
s to 10.6 s wall and 15.2 s to 16.9 s of CPU in three sessions on the quiet machine): before the fork 2.45 s of CPU
(start-up and loading 0.65 s, derivation 1.4 s, of which 0.36 s for the paper's printed inertial law, which only tests
read, and the control samples 0.4 s); after it the parent 5.9 s (its rows 4.9 s, the errata 0.2 s, the test vectors 0.8
s, then blocked in sending them until the child read them) and the child 6.5 s (its rows 3.9 s, the code generation 2.6
s); after the child had ended, about 0.35 s more in the parent, in the wall time: the report's actuation section (the
actuation derived again, about 0.2 s: the child had derived it for the allocator's code), and one collection of the
whole heap when the collector's thresholds were restored (about 0.2 s).

- **lambdify** spent about 40 % of its time after the CSE outside the printing of the expressions, most of it sorting the
  arguments to look for names to replace and searching the outputs for unevaluated substitutions (`Subs`); the catalog's
  and the reference's lists have neither. The reference compiled a step that several functions share (p_b = J^T p, nu = M^-1 p_b) once per function.
- **The integral rates** (child) enclosed the same matrix F_b over the same domain once per frame (about 0.45 s each), and sin and
  cos of roll and pitch again in every term of every entry.
- Of the test vectors, those of the two laws with integral action cost the parent the CSE of their outputs, which the
  child's rows had reduced already.

### What changed

The outputs are unchanged byte for byte (`make generate` leaves generated/ and docs/identities/ as they were, with
`--jobs 1` and `--jobs 2` alike), and every row of the catalog runs the same check, at the same samples, with the same
tolerance and report text.

Earlier (the "before" column against commit 5452aa5):

- derivations/numeric.py memoises SymPy's `cse` per expression list and the compiled NumPy function per expression and
  arguments; the mpmath reference (codegen/reference.py) takes the same memoised `cse`. lambdify skips the
  implemented-function scan (there are none) and the docstring.
- derivations/differentiation.py computes the virtual loop's Jacobian with SymPy's own derivative rules, memoised per
  subexpression: the entries are SymPy's (tests/test_differentiation.py compares them with `Matrix.jacobian`).
- codegen/printing.py memoises the 40-digit value of a constant; SymPy's cache holds 100 000 entries per function; the
  command line raises the collector's thresholds while it works and freezes the heap at exit.

Then:

- The integral extension's Jacobian (derivations/integral.py) goes through derivations/differentiation.py as well
  (tests/test_differentiation.py compares it with `Matrix.jacobian` on open_frame_uuv and rexrov, both frames): rexrov's
  catalog from about 11.9 s to 8.9 s of CPU.
- `scipy.integrate` is imported where the simulation integrates.
- `marine-ph generate` and `identities` work in two processes by default (`--jobs`, codegen/workers.py): for one craft,
  a child forked after the derivation runs the integral extension's rows and the code generation while the parent runs the
  other rows and the errata (the control samples are drawn before the fork, for both); several craft run side by side, the
  largest first. The parent prints the logs and writes the outputs in the order given, once a craft's results are all in.
  The two processes recompute some reduced expressions that one process shares, so the CPU time of one craft grows by
  about a tenth while its wall time shrinks to the longer of the two processes.

Then, for the balance of the two processes (profiles of each process of rexrov, and each row run alone in a process of
its own after the derivation): the child was the longer, integral extension's rows 4.2 to 4.7 s of CPU and code generation
3.7 to 5.2 s, of which the test vectors 1.6 to 1.9 s, against 6 to 7.5 s for the parent's rows and 0.3 s for the errata.
Alone, the integral extension's rows take about 2 s more than after the other rows, with which they share SymPy's cache
(the products of the virtual loop, and the finiteness of each entry that SymPy's matrix product checks); the test vectors
take about 0.6 s more alone than after the catalog, which has already reduced most of their expression lists.

- The parent computes the test vectors after its rows and sends them to the child (codegen/workers.py `channel`), which
  reads them last, for the C test program and the vector files; the child also runs the row of the inertial law against
  its composed chain-rule form (`eq:controlaw1-inertial/structured`, about 1 s, which shares nothing with the other rows).
  The two processes of rexrov then take about the same CPU time (about 7 s each after the fork, on the loaded machine).
- lambdify's printers (NumPy for the catalog, mpmath for the 40-digit reference; derivations/numeric.py) keep the order of
  each sum's terms once sorted: sorting took about 2 s of rexrov's 17 s of CPU in one process, half of it on sums already
  sorted. The printed code is lambdify's own, character for character (tests/test_numeric.py).
- The command line turns automatic garbage collection off while it works (the collections still cost about 0.4 s at the
  raised thresholds and freed little: rexrov's process peaks at about 235 MB instead of 200 MB).

Then (these figures: medians of 6 runs per craft, in two sessions, each craft's runs interleaved with runs of the
toolchain before these changes, commit 5d0fd2d, load average 0 to 1.6: rexrov 10.5 s to 8.9 s wall and 16.8 s to 15.0 s of
CPU, bluerov2_heavy 5.8 s to 5.2 s and 9.4 s to 8.2 s, remus100 6.9 s to 6.1 s and 11.2 s to 10.0 s):

- `Model.functions` derives the paper's printed forms (`S_H_printed`, `f_alternative_printed`, `tau_body_printed`,
  `tau_inertial_printed`, errata E1 to E3) when first read (derivations/function.py `FunctionTable`): `generate` reads only
  `f_alternative_printed`, in the parent's errata, after the fork. A form built late is the one an eager derivation gives
  (tests/test_structure.py).
- derivations/numeric.py `lambdified` puts lambdify's function together from the memoised printer's text, without the
  argument sort and the `Subs` search (anything these would act on goes to lambdify itself): the same source character for
  character, the same namespace and the same values bit for bit (tests/test_numeric.py). The reference compiles each step
  list once.
- Interval enclosures keep each subexpression's enclosure over the boxes of one matrix, and the integral rate encloses
  ||F_b||_F once per model: the two integral rates from about 1.2 s to 0.5 s (every enclosure bit for bit the fresh one,
  tests/test_bounds.py).
- The parent sends the test vectors from a thread and puts the report's actuation section together meanwhile; the child
  computes the vectors of the two laws with integral action itself. The actuation is derived once per vessel object,
  before the fork.
- The command line moves what it allocated to the collector's oldest generation (`gc.freeze`, `gc.unfreeze`: no
  traversal) before it restores the thresholds, so no collection of the whole heap follows the run.

Tried and not kept: skipping the check for infinite entries in SymPy's matrix products halved the derivation (1.7 s to 0.9 s)
but the same assumption queries then ran later, in both processes, for more CPU time in all; keeping the printed text of
every sum, product and power saved about 1 % of the function calls; SymPy and mpmath on gmpy2 showed no clear gain.
Drawing the control samples in the parent after the fork and sending them to the child, which built its programs first:
0.4 s less before the fork, but the programs then took about 0.2 s more (before the rows they no longer find the rows'
products in SymPy's cache) and the wall time did not change. Asking SymPy's assumptions in a fixed order instead of its
shuffled one: about a sixth more CPU time.

What remains is SymPy's `cse` (about a third of the CPU time) and printing of the catalog's expression lists and of the 26
programs of the code generators, the symbolic products of the structured and chain-rule forms, and the symbolic derivation
with the control samples (about 2 s of CPU with the start-up, before the fork, so in the wall time of both processes; most
of the derivation is SymPy's assumption queries of the products). The two processes of rexrov take about the same CPU time
after the fork (6 to 6.5 s each); which one ends last changes from run to run by a few tenths of a second. Both compile the
numerical forms of f_body, f_inertial, tau_body and tau_inertial, which rows of both evaluate (about 0.25 s of CPU in each);
compiled before the fork, they would lengthen the part that both wait for. The common
subexpressions and the printed order of the operations fix the floating-point evaluation, and with it the reported errors
(two significant digits of rounding error), so they are kept as they are; rexrov, with a full added-mass matrix and
quadratic damping, has the largest expressions.
"""


def table(rows: list[dict], casadi_build: dict[str, float] | None = None) -> list[str]:
    """The markdown table: per craft, median wall and CPU time now and before, and the 6-DOF goal."""
    head = "| vessel | DOF | wall (s) | CPU (s) | before: wall (s) | before: CPU (s) | goal: <= 10 s wall (6 DOF) |"
    sep = "|---|---|---|---|---|---|---|"
    if casadi_build is not None:
        head += " CasADi peer build (s) |"
        sep += "---|"
    lines = [head, sep]
    for r in rows:
        before = BEFORE.get(r["name"])
        b_wall, b_cpu = (f"{before[0]:.1f}", f"{before[1]:.1f}") if before else ("-", "-")
        goal = ("met" if r["wall_s"] <= GOAL_S else "missed") if r["dof"] == 6 else "-"
        line = f"| {r['name']} | {r['dof']} | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | {b_wall} | {b_cpu} | {goal} |"
        if casadi_build is not None:
            line += f" {casadi_build.get(r['name'], float('nan')):.2f} |"
        lines.append(line)
    return lines


def section(rows: list[dict], meta: dict, casadi_build: dict[str, float] | None = None) -> list[str]:
    """The report's section "Generation time" (markdown lines, from BEGIN to END); ``rows`` empty: not measured."""
    L = [BEGIN, "## Generation time (bench/gen_time.py)\n"]
    L.append(
        "Time of `marine-ph generate vessels/<v>.yaml --out TMP --docs TMP`, what `make generate VESSEL=...` runs: load and "
        "validate the file, derive both models and both controllers, run the identity catalog (every row, 200 points per "
        "numerical identity, the proofs of the rates), write every backend and the 40-digit test vectors. Each run is a fresh "
        "process writing into a temporary folder; the figures are medians over the runs: wall time, and CPU time (user + system "
        "of the process and of the worker processes it forks and reaps, from `wait4`). The goal is at most 10 s wall for every "
        "6-DOF craft. The machine is shared (2 cores): "
        "under load the wall time includes waiting for a core, so the CPU time is the steadier figure."
    )
    if not rows:
        L += ["\nNot measured in this run (quick run).\n", END]
        return L
    load = f"load average {meta.get('load', '?')} at the start" + (f" and {meta['load_end']} at the end" if "load_end" in meta else "")
    busy = max(float(meta.get("load", 0) or 0), float(meta.get("load_end", 0) or 0)) > 2.0
    L.append(
        f"Measured {meta.get('date', '')}, {meta.get('repeats', '?')} runs per craft, {load}"
        + (
            " (other jobs kept both cores busy, so each process waited for a core: the wall times are pessimistic, "
            "the CPU times inflated by the contention less)"
            if busy
            else ""
        )
        + (f"; `marine-ph generate` with its default `--jobs {meta['jobs']}`" if "jobs" in meta else "")
        + ". "
        f"\"before\": the same measurement of the toolchain before the changes below ({BEFORE_DATE}). The catalog has grown "
        f"since: 34 rows per craft then, {catalog_rows()} now (the structured time derivatives and the integral extension, each row "
        "with its proof or samples), so the columns compare a smaller set of checks with the present one.\n"
    )
    L += table(rows, casadi_build)
    L += ["", "![generation time per craft](figures/gen_time.png)\n", FINDINGS, END]
    return L


def figure(rows: list[dict], path: Path) -> None:
    """Horizontal bars per craft: wall and CPU time now, wall time before, and the 10 s goal line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    rows = sorted(rows, key=lambda r: (r["dof"], r["name"]))
    y = np.arange(len(rows))
    h = 0.27
    fig, ax = plt.subplots(figsize=(8.6, 1.0 + 0.75 * len(rows)))
    before = [BEFORE.get(r["name"], (np.nan, np.nan))[0] for r in rows]
    wall = [r["wall_s"] for r in rows]
    cpu = [r["cpu_s"] for r in rows]
    ax.barh(y - h, before, h, color="0.75", label="before: wall")
    ax.barh(y, wall, h, color="tab:blue", label="now: wall")
    ax.barh(y + h, cpu, h, color="tab:cyan", label="now: CPU (user + system)")
    for k in range(len(rows)):
        for off, val in ((-h, before[k]), (0, wall[k]), (h, cpu[k])):
            if np.isfinite(val):
                ax.text(val + 0.2, y[k] + off, f"{val:.1f}", va="center", fontsize=7)
    ax.axvline(GOAL_S, color="tab:red", linestyle="--", linewidth=1.2, label=f"goal: {GOAL_S:g} s wall (6-DOF craft)")
    ax.set_yticks(y, [f"{r['name']} ({r['dof']} DOF)" for r in rows])
    ax.invert_yaxis()
    ax.set_xlabel("time per run of marine-ph generate (s), median")
    ax.set_title("Generation time per craft (lower is better)")
    ax.grid(axis="x", alpha=0.3)
    ax.set_xlim(0, max([*wall, *cpu, *[b for b in before if np.isfinite(b)], GOAL_S]) * 1.12)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def replace_between(text: str, lines: list[str]) -> str:
    """``text`` with its part from BEGIN to END replaced by ``lines``; appended when absent."""
    block = "\n".join(lines)
    i = text.find(BEGIN)
    if i < 0:
        return text.rstrip("\n") + "\n\n" + block + "\n"
    j = text.index(END, i) + len(END)
    return text[:i] + block + text[j:]


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("vessels", nargs="*", help="vessel files (default: every vessels/*.yaml)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "docs"), help="folder of benchmarks.md and figures/gen_time.png (default: docs)")
    ap.add_argument("--json", default=None, help="also write the measurements to this file")
    ap.add_argument("--from-json", default=None, help="do not measure: write the figure and the section from a file of --json")
    args = ap.parse_args(argv)
    if args.from_json:
        saved = json.loads(Path(args.from_json).read_text())
        meta, rows = saved["meta"], saved["rows"]
    else:
        paths = [Path(p) for p in args.vessels] or sorted((ROOT / "vessels").glob("*.yaml"))
        from marine_ph.codegen.workers import default_jobs

        meta = {"date": time.strftime("%Y-%m-%d"), "load": f"{os.getloadavg()[0]:.2f}", "repeats": args.repeats, "jobs": default_jobs()}
        rows = []
        for p in paths:
            print(f"[gen-time] {p.stem}", flush=True)
            rows.append(measure(p.resolve(), args.repeats))
        meta["load_end"] = f"{os.getloadavg()[0]:.2f}"
    if args.json:
        Path(args.json).write_text(json.dumps({"meta": meta, "rows": rows}, indent=1) + "\n")
    out = Path(args.out)
    figure(rows, out / "figures" / "gen_time.png")
    doc = out / "benchmarks.md"
    doc.write_text(replace_between(doc.read_text() if doc.exists() else "# Benchmarks\n", section(rows, meta)))
    print("\n".join(table(rows)))
    print(f"[gen-time] wrote {doc} and {out / 'figures' / 'gen_time.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
