"""Hardening of the generated C: the test program under ASan and UBSan (clang and gcc), gcc -fanalyzer,
a smoke run of the libFuzzer harnesses of fuzz/ for every craft, and the checks that each of those
can fail (a sanitizer report, an analyzer warning, every clause of the fuzz oracle).

cppcheck is in tests/test_codegen_c.py::test_c_cppcheck_clean (with --inconclusive). The long fuzz
runs are `make fuzz` (fuzz/run.py); their figures are in docs/firmware.md. Under CI
(CI=true) a missing tool fails these tests (tests.conftest.require_tool).
"""

from __future__ import annotations

import os
import subprocess
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from marine_ph.codegen.backends.c.config import stems

from fuzz import run as fuzz_run
from tests.conftest import ROOT, require_tool
from tests.test_codegen_support import GENERATED, VESSELS, args_for, pass_line, python_module, run, specs, vector_cases

#: The sanitizer flags (ASan, UBSan with the float checks), for the test program and (with the fuzzer) for the harnesses.
SAN_FLAGS = ["-fsanitize=address,undefined,float-divide-by-zero,float-cast-overflow", "-fno-sanitize-recover=all", "-g", "-fno-omit-frame-pointer"]
#: Sanitizer runtimes: stop at the first report, and make a leak a report too.
SAN_ENV = {"ASAN_OPTIONS": "detect_leaks=1:abort_on_error=0:halt_on_error=1", "UBSAN_OPTIONS": "print_stacktrace=1:halt_on_error=1"}
JOBS = 2
FUZZ_DIR = ROOT / "fuzz"


def _sources(vessel: str) -> list[str]:
    d = GENERATED / vessel / "c"
    return [str(d / f"test_{vessel}.c"), *(str(d / f"{stem}.c") for stem in _library_stems(vessel))]


def _library_stems(vessel: str) -> list[str]:
    """The four libraries of a craft: lean and analysis, double and float."""
    return [stem for precision in ("double", "float") for stem in stems(vessel, precision)]


def _run_env(cmd: list[str], cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600, env={**os.environ, **SAN_ENV})


@pytest.fixture(scope="module")
def sanitized_programs(tmp_path_factory) -> dict[tuple[str, str], Path]:
    """The test program of every craft built with each compiler under the sanitizers (-O0: the 6-DOF sources
    compile 6 times faster than at -O1, and every check is still there), two builds at a time."""
    compilers = [c for c in ("clang", "gcc") if require_tool(c)]
    tmp = tmp_path_factory.mktemp("sanitized")
    jobs = [(v, c) for v in VESSELS for c in compilers]

    def build(job: tuple[str, str]) -> Path:
        vessel, cc = job
        exe = tmp / f"test_{vessel}_{cc}"
        run([cc, "-std=c99", "-O0", *SAN_FLAGS, "-o", str(exe), *_sources(vessel), "-lm"])
        return exe

    with ThreadPoolExecutor(max_workers=JOBS) as pool:
        return dict(zip(jobs, pool.map(build, jobs)))


@pytest.mark.parametrize("cc", ["clang", "gcc"])
@pytest.mark.parametrize("vessel", VESSELS)
def test_test_program_clean_under_sanitizers(sanitized_programs, vessel, cc):
    proc = _run_env([str(sanitized_programs[vessel, cc])])
    assert proc.returncode == 0, f"exit {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    assert pass_line(vessel).search(proc.stdout), proc.stdout[-2000:]
    assert proc.stderr == "", f"sanitizer output:\n{proc.stderr[-4000:]}"


SANITIZER_PROBES = {
    "float-divide-by-zero": ("volatile double z = 0.0; return (int)(1.0 / z > 0.0);", "division by zero"),
    "float-cast-overflow": ("volatile double big = 1e30; return (int)big;", "is outside the range of representable values"),
    "stack-buffer-overflow": ("double a[3] = {0.0, 1.0, 2.0}; double *volatile p = a; return (int)p[3];", "stack-buffer-overflow"),
    "signed-overflow": ("volatile int k = 2147483647; return k + 1;", "signed integer overflow"),
}


@pytest.mark.parametrize("cc", ["clang", "gcc"])
@pytest.mark.parametrize("probe", sorted(SANITIZER_PROBES))
def test_sanitizer_flags_catch_a_defect(probe, cc, tmp_path):
    """The same flags on a program with one defect: a report on stderr and a non-zero exit (no recovery)."""
    require_tool(cc)
    body, message = SANITIZER_PROBES[probe]
    (tmp_path / "p.c").write_text(f"int main(void)\n{{\n    {body}\n}}\n")
    run([cc, "-std=c99", "-O0", *SAN_FLAGS, "-o", str(tmp_path / "p"), str(tmp_path / "p.c")])
    proc = _run_env([str(tmp_path / "p")])
    assert proc.returncode != 0 and message in proc.stderr, (proc.returncode, proc.stderr[-2000:])


ANALYZER_FLAGS = ["-std=c99", "-O0", "-fanalyzer", "-Werror", "-fdiagnostics-plain-output"]


def _analyze(gcc: str, path: Path, extra: tuple[str, ...] = ()) -> subprocess.CompletedProcess:
    return subprocess.run([gcc, *ANALYZER_FLAGS, *extra, "-I", str(path.parent), "-c", str(path), "-o", os.devnull], capture_output=True, text=True, timeout=600)


#: The first line of the control allocator's part of a lean library source (templates/c/allocation.c.j2): it comes last.
ALLOCATOR_START = "/*\n * Allocator constants"


def analyzer_extra(source: Path) -> tuple[str, ...]:
    """-Wanalyzer-too-complex for a library, except one with the control allocator: its active-set solver's
    data-dependent loops exceed the analyzer's exploration budget (as the test programs' error-path loops do),
    which is not a defect; every other analyzer diagnostic still fails the test (docs/allocation.md). The part of
    such a library before the allocator is analysed with the warning as well (:func:`without_allocator`)."""
    return () if "_allocate(const " in source.read_text() else ("-Wanalyzer-too-complex",)


def without_allocator(source: Path, folder: Path) -> Path:
    """A copy of a library source cut where the allocator starts (everything else of the library, whole), beside a copy
    of its headers, so that the analyzer can be held to -Wanalyzer-too-complex on it."""
    text = source.read_text()
    cut = text.index(ALLOCATOR_START)
    folder.mkdir(parents=True, exist_ok=True)
    for h in source.parent.glob("*.h"):
        (folder / h.name).write_text(h.read_text())
    out = folder / source.name
    out.write_text(text[:cut])
    return out


def test_gcc_analyzer_clean(tmp_path):
    """gcc -fanalyzer on every generated .c: no diagnostic. On the libraries also -Wanalyzer-too-complex, so
    that the analyzer is known to have explored every path (on the test programs it stops exploring the
    error-path loops, which is not a defect, so that warning is not enabled there); on a library with the control
    allocator, on everything before the allocator (the allocator itself without that warning)."""
    gcc = require_tool("gcc")
    jobs = []
    cut = 0
    for vessel in VESSELS:
        d = GENERATED / vessel / "c"
        jobs += [(d / f"{stem}.c", analyzer_extra(d / f"{stem}.c")) for stem in _library_stems(vessel)] + [(d / f"test_{vessel}.c", ())]
        for stem in _library_stems(vessel):
            if not analyzer_extra(d / f"{stem}.c"):
                jobs.append((without_allocator(d / f"{stem}.c", tmp_path / f"{stem}"), ("-Wanalyzer-too-complex",)))
                cut += 1
    assert cut == 2 * sum(1 for v in VESSELS if (GENERATED / v / "c" / f"{v}.c").read_text().count("_allocate(const ")), cut
    with ThreadPoolExecutor(max_workers=JOBS) as pool:
        procs = list(pool.map(lambda j: _analyze(gcc, *j), jobs))
    bad = [f"{path.name}: {p.returncode}\n{p.stderr[-3000:]}" for (path, _), p in zip(jobs, procs) if p.returncode != 0 or p.stderr.strip()]
    assert not bad, "\n".join(bad)


def test_gcc_analyzer_reports_an_injected_defect(tmp_path):
    """A generated library with one function added that dereferences NULL on one path: the analyzer fails it."""
    gcc = require_tool("gcc")
    vessel = VESSELS[0]
    d = GENERATED / vessel / "c"
    for name in (f"{vessel}.h",):
        (tmp_path / name).write_text((d / name).read_text())
    probe = "\nint analyzer_probe(int k);\nint analyzer_probe(int k)\n{\n    const double *p = NULL;\n    double v[1] = {1.0};\n    if (k) {\n        p = v;\n    }\n    return (int)p[0];\n}\n"
    (tmp_path / f"{vessel}.c").write_text((d / f"{vessel}.c").read_text() + probe)
    proc = _analyze(gcc, tmp_path / f"{vessel}.c")
    assert proc.returncode != 0 and "analyzer-null-dereference" in proc.stderr, proc.stderr[-2000:]


@pytest.fixture(scope="module")
def clang_fuzzer() -> str:
    clang = require_tool("clang")
    return clang


def test_fuzz_smoke_every_target(clang_fuzzer, tmp_path):
    """Every harness (tau_body, tau_inertial, tau_body_integral, tau_inertial_integral, f_body, reference_step; double and
    float; every craft in generated/) builds and
    runs fuzz_run.SMOKE_RUNS inputs with a fixed seed from a fresh corpus: no oracle violation, no sanitizer report."""
    todo = fuzz_run.targets()
    assert set(VESSELS) <= {t.vessel for t in todo}
    assert len(todo) == len(fuzz_run.vessels()) * len(fuzz_run.FUNCTIONS) * 2
    results = fuzz_run.fuzz(todo, tmp_path, seconds=None, runs=fuzz_run.SMOKE_RUNS, opt="-O0", jobs=JOBS, clang=clang_fuzzer)
    print(fuzz_run.report(results))
    bad = [f"{r.target.name}:\n{r.detail}" for r in results if not r.ok]
    assert not bad, "\n".join(bad)
    for r in results:
        assert r.executions >= fuzz_run.SMOKE_RUNS, (r.target.name, r.executions)
        assert r.corpus > 5, (r.target.name, "the coverage feedback found no new input")


#: Fake tau_body modes of fuzz/selftest_fake.c and what must be reported.
FAKES = {
    1: "fuzz oracle violated (open_frame_uuv.h, tau_body): OK with a non-finite output",
    2: "error code with an output element that is not 0",
    3: "a NaN or infinite input was not reported as ERR_NONFINITE",
    4: "two calls on the same inputs differ",
    5: "undocumented return code",
    6: "runtime error: division by zero",
    7: "AddressSanitizer: stack-buffer-overflow",
}


@pytest.fixture(scope="module")
def renamed_library(clang_fuzzer, tmp_path_factory) -> Path:
    """open_frame_uuv's double library, its tau_body renamed fuzz_real_tau_body (the fakes wrap it)."""
    tmp = tmp_path_factory.mktemp("fake")
    return fuzz_run.compile_library(clang_fuzzer, "open_frame_uuv", "double", tmp / "lib.o", "-O0", ("-Dopen_frame_uuv_tau_body=fuzz_real_tau_body",))


@pytest.mark.parametrize("mode", [0, *sorted(FAKES)])
def test_fuzz_oracle_catches_a_broken_function(clang_fuzzer, renamed_library, mode, tmp_path):
    """The tau_body harness on a fake that breaks the contract in one way must crash with the matching
    report (mode 0, the unbroken wrapper, must run clean): the fuzz smoke cannot pass vacuously."""
    target = fuzz_run.Target("open_frame_uuv", "tau_body", "double")
    fake = tmp_path / "fake.o"
    run([clang_fuzzer, *fuzz_run.LIBRARY_FLAGS, "-O0", *fuzz_run.defines("open_frame_uuv", "double"), f"-DFUZZ_FAKE_MODE={mode}", "-c", str(FUZZ_DIR / "selftest_fake.c"), "-o", str(fake)])
    exe = fuzz_run.link_target(clang_fuzzer, target, [fake, renamed_library], tmp_path / "fuzz_fake", "-O0")
    result = fuzz_run.run_target(target, exe, tmp_path, seconds=None, runs=fuzz_run.SMOKE_RUNS)
    if mode == 0:
        assert result.ok and result.executions >= fuzz_run.SMOKE_RUNS, result.detail
    else:
        assert not result.ok and FAKES[mode] in result.detail, result.detail
        assert any(p.name.startswith(f"{target.name}-crash-") for p in (tmp_path / "artifacts").iterdir()), "no crash input saved"


#: Fake reference_step modes of fuzz/selftest_reference_fake.c and what must be reported.
REFERENCE_FAKES = {
    1: "error code with the state changed",
    2: "OK with a new state that differs from the outputs",
    3: "ERR_DOMAIN for a step within (0, DT_MAX]",
    4: "a step outside (0, DT_MAX] was not reported as ERR_DOMAIN",
}


@pytest.mark.parametrize("mode", [0, *sorted(REFERENCE_FAKES)])
def test_fuzz_reference_oracle_catches_a_broken_filter(clang_fuzzer, mode, tmp_path):
    """The reference_step harness on a fake that breaks its own oracle's contract in one way must crash with the
    matching report (mode 0 must run clean)."""
    target = fuzz_run.Target("rexrov", "reference_step", "double")
    lib = fuzz_run.compile_library(clang_fuzzer, "rexrov", "double", tmp_path / "lib.o", "-O0", ("-Drexrov_reference_step=fuzz_real_reference_step",))
    fake = tmp_path / "fake.o"
    run([clang_fuzzer, *fuzz_run.LIBRARY_FLAGS, "-O0", *fuzz_run.defines("rexrov", "double"), f"-DFUZZ_FAKE_MODE={mode}", "-c",
         str(FUZZ_DIR / "selftest_reference_fake.c"), "-o", str(fake)])
    exe = fuzz_run.link_target(clang_fuzzer, target, [fake, lib], tmp_path / "fuzz_fake", "-O0")
    result = fuzz_run.run_target(target, exe, tmp_path, seconds=None, runs=fuzz_run.SMOKE_RUNS)
    if mode == 0:
        assert result.ok and result.executions >= fuzz_run.SMOKE_RUNS, result.detail
    else:
        assert not result.ok and REFERENCE_FAKES[mode] in result.detail, result.detail


@pytest.mark.parametrize(
    ("vessel", "function", "precision"),
    [
        ("open_frame_uuv", "tau_body", "double"),
        ("rexrov", "tau_inertial", "float"),
        ("rexrov", "tau_body_integral", "float"),
        ("open_frame_uuv", "tau_inertial_integral", "double"),
        ("rexrov", "f_body", "double"),
    ],
)
def test_fuzz_decoder_makes_the_functions_compute(clang_fuzzer, vessel, function, precision, tmp_path):
    """Random bytes through the decoder: most calls pass the input checks and compute (OK), the rest are
    NaN/inf inputs (ERR_NONFINITE) and overflows (ERR_RANGE); no other code. Measured with fuzz/decode_stats.c."""
    target = fuzz_run.Target(vessel, function, precision)
    lib = fuzz_run.compile_library(clang_fuzzer, vessel, precision, tmp_path / "lib.o", "-O0")
    exe = tmp_path / "stats"
    run([clang_fuzzer, "-std=c99", "-O0", "-fsanitize=fuzzer-no-link", *SAN_FLAGS, *fuzz_run.defines(vessel, precision, function), "-DFUZZ_COUNT_CODES",
         str(target.harness), str(FUZZ_DIR / "decode_stats.c"), str(lib), "-lm", "-o", str(exe)])
    n = 20000
    out = run([str(exe), str(n), "7"]).stdout
    counts = dict(zip(out.split()[0::2], map(int, out.split()[1::2])))
    assert counts["calls"] == n and counts["null"] == 0 and counts["other"] == 0, out
    assert counts["ok"] + counts["nonfinite"] + counts["singular"] + counts["range"] == n, out
    assert counts["ok"] >= 0.45 * n, f"the decoder computes too rarely: {out}"
    assert counts["nonfinite"] >= 0.1 * n and counts["range"] >= 0.02 * n, out


def _spec(vessel: str, fn: str):
    return next(s for s in specs(vessel) if s.name == fn)


def _huge(vessel: str, fn: str, name: str, point: dict) -> list[np.ndarray]:
    """The arguments of fn at an emitted point with input `name` set to 1e308 (the C test program's ERR_RANGE case)."""
    spec = _spec(vessel, fn)
    args = args_for(spec, point)
    args[[i.name for i in spec.inputs].index(name)][...] = 1e308
    return args


@pytest.mark.parametrize("vessel", VESSELS)
def test_python_module_reports_overflow_like_the_c_range_code(vessel):
    """Where the C returns ERR_RANGE (the test program's case: a desired acceleration of 1e308 in the
    controllers, a momentum of 1e308 in the vector fields), the NumPy module raises ValueError instead of
    returning infinities; the same points at their emitted values compute, and a batch in which one point
    overflows fails as a whole."""
    py = python_module(vessel)
    laws = ("tau_body", "tau_inertial", "tau_body_integral", "tau_inertial_integral")
    for fn, name in (*((law, "eta_d_ddot") for law in laws), ("f_body", "p_b"), ("f_inertial", "p")):
        points, _ = vector_cases(vessel, fn)
        for point in points:
            assert np.all(np.isfinite(getattr(py, fn)(*args_for(_spec(vessel, fn), point))))
            with np.errstate(all="ignore"), pytest.raises(ValueError, match="not finite"):
                getattr(py, fn)(*_huge(vessel, fn, name, point))
        good, huge = args_for(_spec(vessel, fn), points[0]), _huge(vessel, fn, name, points[1])
        batch = [np.stack([g, h]) for g, h in zip(good, huge)]
        with np.errstate(all="ignore"), pytest.raises(ValueError, match="not finite"):
            getattr(py, fn)(*batch)
