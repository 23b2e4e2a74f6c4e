"""``marine-ph``: the toolchain's command line (also ``python -m marine_ph.codegen``).

    marine-ph generate [VESSEL.yaml ...] --out OUT [--docs DOCS] [--jobs N]
                                             load, validate, derive, check, write OUT/<name>/ and
                                             the identity reports DOCS/identities/<name>.md
    marine-ph identities [VESSEL.yaml ...] [--docs DOCS] [--jobs N]   the same without code, printing each table
    marine-ph check VESSEL.yaml              validate one file and print what was understood
    marine-ph simulate [VESSEL.yaml ...]     simulate both controllers, write DOCS/figures/<name>/
    marine-ph new-vessel NAME --dof 3|6      write a commented template to vessels/NAME.yaml
    marine-ph import-uuv PARAMS.yaml --name NAME           from uuv_simulator vehicle parameters
    marine-ph import-coefficients COEFS.yaml --name NAME   from a list of SNAME coefficients

Without vessel files, the commands take every vessels/*.yaml of the current folder. DOCS
defaults to the folder ``docs`` beside OUT (for ``--out generated``: ``docs``).

``--jobs N`` (default: the environment variable MARINE_PH_JOBS, else one per core, at most 2) runs
the work in N processes: several craft side by side, or, for one craft, the identity catalog beside
the code generation (codegen/workers.py). The log and the outputs are those of ``--jobs 1``, which
runs everything in one process; nothing is written before a craft's results are all in.

Exit status: 0 on success, 1 when an identity fails, 2 for bad input (one line
on stderr naming the file, the key and the problem; nothing is written).
"""

from __future__ import annotations

import argparse
import atexit
import contextlib
import dataclasses
import gc
import multiprocessing.connection
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Collection, Iterator
from pathlib import Path

import numpy as np
from marine_ph.derivations import Model, Vessel, VesselError, derive, identity_rows_integral, load_vessel
from marine_ph.derivations import reproducible as rp
from marine_ph.derivations.actuation import derive_actuation
from marine_ph.derivations.identities import CATALOG, Identity, Result, Samples, run_catalog, run_errata
from marine_ph.derivations.identity_samples import control_samples
from marine_ph.derivations.vessel import NAME_PATTERN

from . import report, workers
from .output import replace_tree, write_atomic

DEFAULT_VESSELS = "vessels"


#: Collector thresholds while deriving and generating (generation 0, 1, 2; Python's default is 700, 10, 10):
#: 0 for generation 0 turns automatic collection off.
GC_THRESHOLDS = (0, 20, 100)


@contextlib.contextmanager
def _sympy_workload() -> Iterator[None]:
    """No garbage collections while SymPy works: a 6-DOF craft allocates millions of short-lived
    objects beside a large graph of live expressions, which every collection traverses again (about
    a fifth of the CPU time at the default thresholds, still about 0.4 s for rexrov at 50 000, 20, 100),
    while reference cycles are rare in SymPy's trees: without collections rexrov's process peaks at
    about 235 MB instead of 200 MB."""
    before = gc.get_threshold()
    gc.set_threshold(*GC_THRESHOLDS)
    # At exit, the interpreter's last collection would traverse that graph and SymPy's caches once
    # more (about 1.5 s for a 6-DOF craft) to free memory the process returns anyway: freeze them first.
    atexit.unregister(gc.freeze)
    atexit.register(gc.freeze)
    try:
        yield
    finally:
        # No collection ran, so everything allocated meanwhile is still in the youngest generation: with the
        # thresholds restored, the next allocation would traverse all of it (about 0.2 s for a 6-DOF craft, after
        # the outputs are written and before the process ends). Freezing and unfreezing moves it to the oldest
        # generation without a traversal; the collector's usual full collections find it there.
        gc.freeze()
        gc.unfreeze()
        gc.set_threshold(*before)


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _progress(name: str, stage: str, message: str) -> None:
    print(f"[{name}] {stage:<10} {message}", flush=True)


def _load_all(paths: list[str]) -> list[Vessel]:
    """Validate every file before anything is derived or written."""
    if not paths:
        paths = [str(p) for p in sorted(Path(DEFAULT_VESSELS).glob("*.yaml"))]
        if not paths:
            raise VesselError(DEFAULT_VESSELS, "<file>", "no vessel files (*.yaml) found")
    vessels = []
    for path in paths:
        try:
            vessels.append(load_vessel(path))
        except VesselError:
            raise
        except (RecursionError, MemoryError, OverflowError, ValueError, TypeError, ArithmeticError) as err:
            raise VesselError(path, "<file>", f"cannot be read ({type(err).__name__}: {str(err)[:80]})") from None
    names = [v.name for v in vessels]
    for name in set(names):
        if names.count(name) > 1:
            raise VesselError(name, "<name>", "two vessel files have the same name")
    return vessels


@dataclasses.dataclass
class _Outcome:
    """What one craft's run gives the writer: its log lines (stream, text) and outputs, nothing written yet."""

    name: str
    log: list[tuple[str, str]]
    report: tuple[Path, str]
    failed: bool
    files: dict[str, str | bytes] | None = None


class _Log:
    """The log of one craft: printed as it comes when ``live``, else kept for the parent process to print."""

    def __init__(self, live: bool):
        self.live = live
        self.lines: list[tuple[str, str]] = []

    def __call__(self, text: str, stream: str = "out") -> None:
        if self.live:
            _emit(stream, text)
        else:
            self.lines.append((stream, text))

    def progress(self, name: str, stage: str, message: str) -> None:
        self(f"[{name}] {stage:<10} {message}")


def _emit(stream: str, text: str) -> None:
    print(text, file=sys.stderr if stream == "err" else sys.stdout, flush=True)


def _codegen(model: Model, vectors: Callable[[], dict] | None = None) -> tuple[dict[str, str | bytes], dict[str, dict[str, int]], float]:
    from .generate import generate_files, summary

    t0 = time.perf_counter()
    files = generate_files(model, vectors=vectors)
    return files, summary(model), time.perf_counter() - t0


class _CodeNotWantedError(Exception):
    """The parent sent no test vectors: its rows of the catalog failed, so the code is not wanted."""


def _received(conn: multiprocessing.connection.Connection, model: Model) -> Callable[[], dict]:
    """The test vectors (codegen.generate's ``vectors``) in the second process: those of :data:`SECOND_LANE_VECTORS`
    computed here, the others as the parent process sends them through ``conn``, in the order of the specs."""

    def receive() -> dict:
        own = _test_vectors(model, SECOND_LANE_VECTORS)
        try:
            vectors = conn.recv()
        finally:
            conn.close()
        if vectors is None:
            raise _CodeNotWantedError
        vectors = {**vectors, **own}
        return {spec.name: vectors[spec.name] for spec in _specs(model)}

    return receive


def _specs(model: Model) -> list:
    from .spec import function_specs

    return function_specs(model)


def _test_vectors(model: Model, names: Collection[str] | None = None, skip: Collection[str] = ()) -> dict:
    """The test vectors of ``model``'s generated functions (those named in ``names``, if given, but for those in
    ``skip``), as the code generation computes them."""
    from .vectors import compute_vectors

    return compute_vectors(model, [s for s in _specs(model) if (names is None or s.name in names) and s.name not in skip])


#: The rows of the catalog that the second process of one craft runs beside the code generation (with
#: ``--jobs`` 2 or more): the integral extension, which shares the least with the other rows, and the inertial
#: law against its composed chain-rule form, which shares nothing with them, so that the two processes take
#: about the same time (for a 6-DOF craft, these rows and the code generation but for its test vectors,
#: against the rest of the catalog, the errata and the test vectors).
SECOND_LANE_ROWS = [*identity_rows_integral.ROWS, *(r for r in CATALOG if r.id == "eq:controlaw1-inertial/structured")]
#: The generated functions whose test vectors the second process computes (the others come from the parent, whose
#: rows have reduced their expression lists): the laws with integral action, whose rows run in the second process.
SECOND_LANE_VECTORS = ("tau_body_integral", "tau_inertial_integral")


def _second_lane(
    model: Model, samples: Samples, rows: list[Identity], with_code: bool, vectors: Callable[[], dict] | None = None
) -> tuple[list[Result], tuple | None, str | None]:
    """Catalog ``rows``, then the code (the second process of one craft), its test vectors from ``vectors``. The
    code's failure is kept apart, for the parent to raise only when the catalog passed (a failed catalog skips
    the code generation)."""
    results = run_catalog(model, samples, rows)
    if not with_code:
        return results, None, None
    try:
        return results, _codegen(model, vectors), None
    except _CodeNotWantedError:
        return results, None, None
    except Exception as err:  # noqa: BLE001 - reported by the parent when the code is wanted
        return results, None, f"{type(err).__name__}: {err}\n\ntraceback of the worker process:\n{traceback.format_exc()}"


def _run_vessel(v: Vessel, docs: Path, print_tables: bool, generated: Path | None, log: _Log, lanes: bool) -> _Outcome:
    """Derive, check and, with ``generated``, generate one craft; with ``lanes``, a forked child runs
    :data:`SECOND_LANE_ROWS` and the code generation while this process runs the other rows and the errata,
    then computes the test vectors but those of :data:`SECOND_LANE_VECTORS` (sharing the reduced expressions
    of the model functions with the catalog) and sends them to the child, which needs them last, from a thread,
    while it puts the report's actuation section together."""
    t0 = time.perf_counter()
    model = derive(v)
    log.progress(v.name, "derive", f"{v.dof} DOF, {len(model.functions)} functions ({time.perf_counter() - t0:.1f} s)")
    t1 = time.perf_counter()
    samples = Samples(model)
    if lanes:
        control_samples(samples)  # drawn and evaluated once, for both processes
        derive_actuation(v)  # once, for the report here and the allocator's code in the child
        catalog = list(CATALOG)
        second_ids = {id(r) for r in SECOND_LANE_ROWS}
        mine = [r for r in catalog if id(r) not in second_ids]
        theirs = [r for r in catalog if id(r) in second_ids]
        with_code = generated is not None
        receiver, sender = workers.channel() if with_code else (None, None)

        def lane() -> tuple[list[Result], tuple | None, str | None]:
            if sender is not None:
                sender.close()  # the parent's end
            return _second_lane(model, samples, theirs, with_code, _received(receiver, model) if receiver is not None else None)

        second = workers.start(lane, f"{v.name}: identities and code generation")
        if receiver is not None:
            receiver.close()  # the child's end
        sending = None
        try:
            mine_results = run_catalog(model, samples, mine)
            errata = run_errata(model, samples)
            if sender is not None:
                # the code is skipped when a row fails; these rows are known to fail already
                vectors = _test_vectors(model, skip=SECOND_LANE_VECTORS) if all(r.passed for r in mine_results) else None
                sending, sender = workers.send_in_background(sender, vectors), None  # the thread closes it
            # the report's actuation section, while the child finishes (it depends on no result)
            actuation = report.actuation_section(model, derive_actuation(v))
            other, code, code_error = second.result()
        except BaseException:
            second.stop()
            raise
        finally:
            if sender is not None:
                sender.close()
            if sending is not None:
                sending.join()  # done: the child has ended
        own = iter(mine_results)
        other_iter = iter(other)
        results = [next(other_iter) if id(r) in second_ids else next(own) for r in catalog]
        t_catalog = time.perf_counter() - t1
    else:
        results = run_catalog(model, samples)
        errata = run_errata(model, samples)
        t_catalog = time.perf_counter() - t1
        code, code_error, actuation = None, None, None
    target = docs / "identities" / f"{v.name}.md"
    report_text = report.markdown(model, results, errata, actuation)
    passed = sum(r.passed for r in results)
    confirmed = sum(r.error > r.tolerance for r in errata)
    log.progress(
        v.name,
        "identities",
        f"{passed}/{len(results)} pass, {confirmed}/{len(errata)} errata confirmed -> {target} ({t_catalog:.1f} s)",
    )
    if print_tables:
        log(report.table(results))
    for r in results:
        if not r.passed:
            log(f"[{v.name}] FAIL {r.id}: {r.statement} (error {r.error:.3g} > {r.tolerance:.0e})", "err")
    for r in errata:
        if not r.error > r.tolerance:
            # the corrected form is what is generated; a printed form that happens to hold for this
            # craft (e.g. E3 for equal surge and sway mass) is worth a note, not a reason to refuse
            log(f"[{v.name}] note: erratum {r.id} does not show for this craft (printed form off by {r.error:.3g})")
    failed = passed < len(results)
    outcome = _Outcome(v.name, log.lines, (target, report_text), failed)
    if generated is None:
        return outcome
    if failed:
        log.progress(v.name, "codegen", "skipped: a wrong controller that compiles is worse than none")
        return outcome
    if code_error is not None:
        raise workers.WorkerError(f"{v.name}: code generation: {code_error}")
    files, ops, t_code = code if code is not None else _codegen(model)
    outcome.files = files
    log.progress(v.name, "codegen", f"{len(files)} files -> {generated / v.name} ({t_code:.1f} s)")
    log(f"[{v.name}] {'operations after CSE':<10} " + ", ".join(f"{k} {c['total']}" for k, c in ops.items()))
    return outcome


def _pipeline(vessels: list[Vessel], docs: Path, print_tables: bool, generated: Path | None, jobs: int = 1) -> int:
    """Derive, check and report every vessel; with ``generated``, also write generated/<name>/ for those that pass.

    With ``jobs`` > 1: one craft runs its catalog beside its code generation (two processes); several craft
    run side by side, at most ``jobs`` at a time, the largest first. Either way each craft's log is printed
    and its outputs are written in the order of ``vessels``, once its results are in: the same log lines
    (but for the times) and the same bytes as the serial run (``jobs`` 1).
    """
    failures = 0
    written = 0
    parallel = jobs > 1 and len(vessels) > 1

    def task(v: Vessel):  # noqa: ANN202 - returns the craft's runner
        return lambda: _run_vessel(v, docs, print_tables, generated, _Log(live=not parallel), lanes=jobs > 1 and not parallel)

    tasks = [(f"{v.name}: derivation, identities and code generation", task(v)) for v in vessels]
    largest_first = sorted(range(len(vessels)), key=lambda i: (-vessels[i].dof, i))
    for outcome in workers.ordered(tasks, jobs if parallel else 1, largest_first):
        if parallel:
            for stream, text in outcome.log:
                _emit(stream, text)
        target, text = outcome.report
        write_atomic(target, text)
        failures += outcome.failed
        if generated is not None and outcome.files is not None:
            replace_tree(generated / outcome.name, outcome.files)
            written += len(outcome.files)
    tail = f", {written} generated files written" if generated is not None else ""
    print(f"summary: {len(vessels)} vessel(s), {'all identities pass' if not failures else f'{failures} with failures'}{tail}")
    return 1 if failures else 0


def _target(name: str, folder: Path, force: bool) -> Path:
    if not NAME_PATTERN.match(name):
        raise VesselError(name, "<name>", f"a vessel name must match {NAME_PATTERN.pattern} (it becomes a file name and a C prefix)")
    target = folder / f"{name}.yaml"
    if target.exists() and not force:
        raise VesselError(str(target), "<file>", "already exists (choose another name, or --force for an import)")
    return target


def _new_vessel(name: str, dof: int, folder: Path) -> int:
    from .importers import template

    target = _target(name, folder, force=False)
    write_atomic(target, template(name, dof))
    print(f"wrote {target}: replace every REPLACE-ME, then run: marine-ph check {target}")
    return 0


def _import(command: str, source: str, name: str, folder: Path, force: bool) -> int:
    from .importers import from_coefficients, from_uuv_params

    target = _target(name, folder, force)
    text, notes = (from_uuv_params if command == "import-uuv" else from_coefficients)(source)
    with tempfile.TemporaryDirectory() as tmp:
        staged = Path(tmp) / f"{name}.yaml"
        staged.write_text(text, encoding="utf-8")
        try:
            load_vessel(staged)
        except VesselError as err:
            raise VesselError(source, err.key, f"the imported craft is invalid: {err.problem}") from None
    write_atomic(target, text)
    print(f"wrote {target} from {source}; assumptions:")
    for note in notes:
        print(f"  - {note}")
    return 0


def _check(vessel: Vessel) -> int:
    np.set_printoptions(precision=6, suppress=True, linewidth=120)
    zero = {s: 0 for s in vessel.nu}
    print(f"{vessel.path}: valid, {vessel.dof} DOF ({vessel.name})")
    print(f"M =\n{np.array(vessel.M.tolist(), dtype=float)}")
    print("D(nu) =")
    for row in vessel.D.evalf(6).tolist():
        print("  [" + ", ".join(str(e) for e in row) + "]")
    D0 = np.array(vessel.D.xreplace(zero).tolist(), dtype=float)
    print(f"D(0) =\n{D0}")
    if not vessel.dissipative:
        low = float(rp.eigvalsh((D0 + D0.T) / 2)[0])
        print(
            f"damping: NOT dissipative, as the file states (smallest eigenvalue of sym D(0) = {low:.4g}); "
            "the certificates rely on sym(D(nu)) + Kd > 0 over the operating envelope"
        )
    if vessel.restoring is None:
        print("restoring: none (g = 0)")
    else:
        r = vessel.restoring
        print(f"restoring: W = {float(r.W):g} N, B = {float(r.B):g} N, r_g = {[float(x) for x in r.r_g]}, r_b = {[float(x) for x in r.r_b]}")
    for key in ("Lambda", "Pi", "Kd"):
        print(f"{key} =\n{getattr(vessel.gains, key)}")
    from marine_ph.derivations.certificates import rates

    r = rates(derive(vessel))
    print(
        f"certified rate with the default gains: body frame beta = {r.body:.4g} 1/s, inertial frame beta = {r.inertial:.4g} 1/s "
        f"(beta_eta = {r.beta_eta:.4g}; D(nu) enters as {r.damping_bound})"
    )
    from marine_ph.derivations.actuation import derive_actuation

    act = derive_actuation(vessel)
    if act is None:
        print("actuators: none (no allocator is generated)")
    else:
        state = "fully actuated" if act.fully_actuated else "NOT fully actuated"
        print(f"actuators: {act.r} ({', '.join(act.names)}); rank B = {act.rank} of {vessel.dof}, {state}; B =")
        print(act.numeric()["B"])
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="marine-ph", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, help_text in (
        ("generate", "load, validate, derive and write the outputs of each vessel"),
        ("identities", "run the identity catalog, print it and write docs/identities/<name>.md"),
    ):
        cmd = sub.add_parser(name, help=help_text)
        cmd.add_argument("vessels", nargs="*", help=f"vessel files (default: {DEFAULT_VESSELS}/*.yaml)")
        if name == "generate":
            cmd.add_argument("--out", required=True, help="folder of the generated code; each craft is written to OUT/<name>/")
            cmd.add_argument("--docs", help="folder of the identity reports DOCS/identities/<name>.md (default: docs beside OUT)")
        else:
            cmd.add_argument("--docs", default="docs", help="folder of the identity reports DOCS/identities/<name>.md (default: docs)")
        cmd.add_argument(
            "--jobs",
            type=_positive,
            help=f"worker processes (default: ${workers.JOBS_ENV}, else one per core, at most {workers.MAX_DEFAULT_JOBS}; 1: all in one process)",
        )
    sim = sub.add_parser("simulate", help="simulate both tracking controllers and write docs/figures/<name>/")
    sim.add_argument("vessels", nargs="*", help=f"vessel files (default: {DEFAULT_VESSELS}/*.yaml)")
    sim.add_argument("--docs", default="docs", help="documentation folder for the figures (default: docs)")
    chk = sub.add_parser("check", help="validate one vessel file and print what was understood")
    chk.add_argument("vessel")
    new = sub.add_parser("new-vessel", help="write a commented template to vessels/NAME.yaml")
    new.add_argument("name")
    new.add_argument("--dof", type=int, choices=(3, 6), required=True)
    new.add_argument("--dir", default=DEFAULT_VESSELS, help=f"folder of vessel files (default: {DEFAULT_VESSELS})")
    for cmd_name, what in (("import-uuv", "uuv_simulator vehicle parameter YAML"), ("import-coefficients", "SNAME coefficient list (YAML)")):
        imp = sub.add_parser(cmd_name, help=f"write vessels/NAME.yaml from a {what}")
        imp.add_argument("source_file")
        imp.add_argument("--name", required=True)
        imp.add_argument("--dir", default=DEFAULT_VESSELS, help=f"folder of vessel files (default: {DEFAULT_VESSELS})")
        imp.add_argument("--force", action="store_true", help="overwrite an existing vessel file")
    args = parser.parse_args(argv)
    try:
        if args.command == "check":
            return _check(_load_all([args.vessel])[0])
        if args.command == "new-vessel":
            return _new_vessel(args.name, args.dof, Path(args.dir))
        if args.command in ("import-uuv", "import-coefficients"):
            return _import(args.command, args.source_file, args.name, Path(args.dir), args.force)
        vessels = _load_all(args.vessels)
        jobs = 1
        if args.command in ("generate", "identities"):
            jobs = args.jobs if args.jobs is not None else workers.default_jobs()
            jobs = jobs if workers.can_fork() else 1
    except VesselError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except ValueError as err:  # a malformed MARINE_PH_JOBS
        print(f"error: {err}", file=sys.stderr)
        return 2
    for v in vessels:
        _progress(v.name, "load", f"{v.path}: valid")
    with _sympy_workload():
        if args.command == "simulate":
            return _simulate(vessels, Path(args.docs))
        out = Path(args.out) if args.command == "generate" else None
        docs = Path(args.docs) if args.docs is not None else out.parent / "docs"
        return _pipeline(vessels, docs, print_tables=args.command == "identities", generated=out, jobs=jobs)


def _simulate(vessels: list[Vessel], docs: Path) -> int:
    from .figures import simulate_vessel

    for v in vessels:
        model = derive(v)
        files = simulate_vessel(model, docs, lambda msg, name=v.name: _progress(name, "simulate", msg))
        _progress(v.name, "figures", f"{len(files)} files -> {docs / 'figures' / v.name}")
    return 0
