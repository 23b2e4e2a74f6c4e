"""Every generated C file compiles cleanly under every compiler and optimisation level of docs/codegen.md: the warning
set (C_FLAGS, the firmware's WARN_FLAGS, with -Werror), gcc and clang at -O0, -O1, -O2, -O3 and -Os on the host, and
arm-none-eabi-gcc for the Cortex-M4F with hard float (firmware.m4f.CPU_FLAGS) at -O3 and -Os.

Several optimiser-driven warnings (-Warray-bounds, -Wstringop-overflow, -Wmaybe-uninitialized) appear only at some
levels: the control allocator's active-set loops once compiled clean at -O2 and failed at -O3 (gcc, arm-none-eabi-gcc)
for craft with few thrusters, remus100 among them, where the compiler could not rule out a path on which the active
set outgrows its arrays. So the matrix compiles each file at each level.

``make test``: the committed code of every shipped craft (libraries and the test program), the allocator of two craft
generated from the current templates (r = n = 3, the case that failed, and r = 1), and planted out-of-bounds defects
that the matrix must reject with -Warray-bounds. ``make deep-test``: random craft of tests/test_random_craft.py with 1, 2 and
3 thrusters, 3 and 6 DOF. Under CI (CI=true) a missing compiler fails these tests (tests.conftest.require_tool).
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import tempfile
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from marine_ph.codegen.generate import generate_files
from marine_ph.codegen.output import replace_tree
from marine_ph.derivations import derive, load_vessel

from firmware.m4f import CPU_FLAGS
from tests.allocation_fixtures import write_fixture
from tests.conftest import require_tool
from tests.test_bad_vessels import GOOD
from tests.test_codegen_support import C_FLAGS, GENERATED, VESSELS
from tests.test_random_craft import NAME, Craft, _between, _num, _round, crafts

#: Optimisation levels per compiler: the host compilers at every level, the Cortex-M4F cross compiler at the two a
#: firmware build uses (-Os, firmware/m4f.py) or may use (-O3).
MATRIX: dict[str, tuple[str, ...]] = {
    "gcc": ("-O0", "-O1", "-O2", "-O3", "-Os"),
    "clang": ("-O0", "-O1", "-O2", "-O3", "-Os"),
    "arm-none-eabi-gcc": ("-O3", "-Os"),
}
#: Target flags per compiler (the host compilers target the host).
TARGET: dict[str, tuple[str, ...]] = {"arm-none-eabi-gcc": CPU_FLAGS}
#: Compilations at a time: one under a pytest-xdist worker (make test runs two workers on the two cores), else two.
JOBS = 1 if os.environ.get("PYTEST_XDIST_WORKER") else min(2, os.cpu_count() or 1)


@dataclass(frozen=True)
class Failure:
    """One C file that did not compile cleanly with one compiler at one level, with the compiler's diagnostics."""

    compiler: str
    level: str
    file: str
    diagnostics: str

    def __str__(self) -> str:
        return f"{self.compiler} {self.level} {self.file}:\n{self.diagnostics[-3000:]}"


def _compile(compiler: str, level: str, sources: Sequence[Path]) -> subprocess.CompletedProcess[str]:
    """Compile ``sources`` (-c) in one invocation; the objects go to a temporary folder, the diagnostics name their file."""
    with tempfile.TemporaryDirectory(prefix="cmatrix-") as out:
        cmd = [compiler, *C_FLAGS, *TARGET.get(compiler, ()), level, "-c", *map(str, sources)]
        return subprocess.run(cmd, cwd=out, capture_output=True, text=True, timeout=600)


def _job(compiler: str, level: str, sources: Sequence[Path]) -> list[Failure]:
    proc = _compile(compiler, level, sources)
    if proc.returncode == 0 and not proc.stderr:
        return []
    # one file at a time, so that each failure is attributed to its file (a header's diagnostics name the header)
    failures = []
    for src in sources:
        alone = _compile(compiler, level, [src])
        if alone.returncode != 0 or alone.stderr:
            failures.append(Failure(compiler, level, src.name, alone.stdout + alone.stderr))
    if not failures:  # the files compile alone but not together: report the whole invocation
        failures.append(Failure(compiler, level, ", ".join(s.name for s in sources), proc.stdout + proc.stderr))
    return failures


def c_sources(folder: Path) -> list[Path]:
    """Every generated C file of a craft's c/ folder: the libraries and the test program."""
    return sorted(folder.glob("*.c"))


def compile_matrix(folders: Sequence[Path], matrix: Mapping[str, Sequence[str]] = MATRIX, jobs: int = JOBS) -> list[Failure]:
    """Compile every C file of each folder with each compiler at each of its levels, C_FLAGS (-Werror) and -c; the files
    that do not compile cleanly (an error, or any output on stderr). One compiler invocation per (compiler, level,
    folder), ``jobs`` at a time, the slowest first."""
    work = [(cc, level, c_sources(d)) for cc, levels in matrix.items() for level in levels for d in folders]
    assert all(sources for _, _, sources in work), f"a folder without C files: {folders}"
    # -O0 compiles several times faster than the optimising levels: start those late, so that they fill the gaps
    work.sort(key=lambda w: (w[1] == "-O0", -sum(s.stat().st_size for s in w[2])))
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        results = list(pool.map(lambda w: _job(*w), work))
    return [f for r in results for f in r]


def require_compilers(matrix: Mapping[str, Sequence[str]]) -> None:
    for cc in matrix:
        require_tool(cc)


# ---------------------------------------------------------------- the shipped craft (make test)


@pytest.mark.parametrize("compiler", list(MATRIX))
def test_shipped_c_compiles_clean_at_every_level(compiler):
    """The committed C of every shipped craft (libraries and test program) with ``compiler`` at each of its levels."""
    require_tool(compiler)
    folders = [GENERATED / v / "c" for v in VESSELS]
    failures = compile_matrix(folders, {compiler: MATRIX[compiler]})
    assert not failures, "\n".join(map(str, failures))


# ---------------------------------------------------------------- the current allocator template and planted defects

#: A 3-DOF craft with one thruster (r = 1: a workspace of one entry, where every rotation and shift loop is dead code).
SOLO = GOOD + """\
actuators:
  - {name: stern, position: [-1.0, 0.2], angle_deg: 10, thrust: {min: -5, max: 20}}
"""


@pytest.fixture(scope="module")
def fresh(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The generated C folders, from the current templates, of the fixture craft tri3 (3 DOF, 3 thrusters: r = n, the
    stage-2 equalities fill the workspace) and of SOLO (r = 1); their lean libraries (double, float) hold the allocator."""
    root = tmp_path_factory.mktemp("fresh")
    (root / "solo.yaml").write_text(SOLO)
    out = {}
    for name, path in (("tri3", write_fixture("tri3", root)), ("solo", root / "solo.yaml")):
        replace_tree(root / name, generate_files(derive(load_vessel(path))))
        out[name] = root / name / "c"
    return out


def _lean_copy(cdir: Path, name: str, dest: Path, precisions: Sequence[str] = ("",), edit: tuple[str, str] | None = None) -> Path:
    """A folder with the lean libraries of ``name`` (suffixes ``precisions``: "" double, "_f32" float) and their headers,
    ``edit`` (old, new) applied once to the double library."""
    dest.mkdir(parents=True, exist_ok=True)
    for suffix in precisions:
        for ext in (".c", ".h"):
            f = f"{name}{suffix}{ext}"
            text = (cdir / f).read_text()
            if edit is not None and f == f"{name}.c":
                assert text.count(edit[0]) == 1, f"the text to edit is not in {f} exactly once: {edit[0]!r}"
                text = text.replace(*edit)
            (dest / f).write_text(text)
    return dest


def test_fresh_allocator_compiles_clean_at_every_level(fresh, tmp_path):
    """The allocator as the current templates write it (not only the committed tree): the lean libraries of tri3 and
    of the one-thruster craft, double and float, at every level of MATRIX."""
    require_compilers(MATRIX)
    folders = [_lean_copy(cdir, name, tmp_path / name, ("", "_f32")) for name, cdir in fresh.items()]
    for name, folder in zip(fresh, folders):
        assert f"int {name}_allocate(" in (folder / f"{name}.h").read_text()
    failures = compile_matrix(folders)
    assert not failures, "\n".join(map(str, failures))


#: Out-of-bounds defects planted in a craft's lean double library: (craft, old text, new text, the compilers whose -O3
#: compile must then fail with -Warray-bounds). The first three each undo one part of the allocator's bounds, the
#: last is a plain off-by-one: the ratio test's loop over active positions without the workspace bound (tri3: its
#: stage-2 equalities fill the workspace, so any iteration would index past it, as in the allocator before the
#: bound), the add step without the test iq < r (r = 1), the rotation loop run from nv - 1 instead of over the
#: workspace (r = 1, on the Cortex-M4F), and the constraint row's zeroing loop one entry too long (it writes a[3]).
PLANTED: dict[str, tuple[str, str, str, tuple[str, ...]]] = {
    "ratio-test loop without the workspace bound": (
        "tri3",
        "            for (i = neq; i < iq && i < 3u; ++i) {\n",
        "            for (i = neq; i < iq; ++i) {\n",
        ("gcc", "arm-none-eabi-gcc"),
    ),
    "add step without the workspace bound": ("solo", "if (full && iq < 1u && (pos == iq || t2 <= t1)) {", "if (full && (pos == iq || t2 <= t1)) {", ("gcc",)),
    "rotation loop over the active range only": (
        "solo",
        "    for (j = 0u; j > iq; --j) { /* j = nv - 1, ..., iq + 1 */\n        double x, y, hyp;\n        if (j >= nv) {\n            continue;\n        }\n",
        "    for (j = nv - 1u; j > iq; --j) {\n        double x, y, hyp;\n",
        ("arm-none-eabi-gcc",),
    ),
    "loop bound off by one": (
        "tri3",
        "    for (j = 0u; j < 3u; ++j) {\n        a[j] = 0.0;\n",
        "    for (j = 0u; j <= 3u; ++j) {\n        a[j] = 0.0;\n",
        ("gcc",),
    ),
}


@pytest.mark.parametrize("defect", list(PLANTED))
def test_matrix_rejects_a_planted_out_of_bounds_index(fresh, tmp_path, defect):
    """A copy of the lean double library with the defect: its -O3 compile fails with -Warray-bounds, attributed to
    that file (the unedited library passes the whole matrix: test_fresh_allocator_compiles_clean_at_every_level)."""
    name, old, new, compilers = PLANTED[defect]
    at_o3 = {cc: ("-O3",) for cc in compilers}
    require_compilers(at_o3)
    failures = compile_matrix([_lean_copy(fresh[name], name, tmp_path, edit=(old, new))], at_o3)
    assert {(f.compiler, f.level, f.file) for f in failures} == {(cc, "-O3", f"{name}.c") for cc in compilers}, "\n".join(map(str, failures))
    for f in failures:
        assert "-Werror=array-bounds" in f.diagnostics, str(f)


def test_matrix_attributes_a_failure_to_its_file(tmp_path):
    """Several files per invocation: an out-of-bounds write that only the optimiser sees (after inlining) fails that
    file only, and only at the level that inlines."""
    require_tool("gcc")
    (tmp_path / "good.c").write_text("double good(const double *x);\ndouble good(const double *x) { return x[0]; }\n")
    (tmp_path / "bad.c").write_text(
        "#include <stddef.h>\nvoid bad(double out[3]);\n"
        "static void fill(double a[3]) { size_t i; for (i = 0u; i <= 3u; ++i) { a[i] = 1.0; } }\n"
        "void bad(double out[3]) { double a[3]; fill(a); out[0] = a[0]; }\n"
    )
    failures = compile_matrix([tmp_path], {"gcc": ("-O0", "-O2")})
    assert [(f.level, f.file) for f in failures] == [("-O2", "bad.c")], "\n".join(map(str, failures))
    assert "-Werror=array-bounds" in failures[0].diagnostics, str(failures[0])


# ---------------------------------------------------------------- random craft with thrusters (make deep-test)

#: Random craft per (DOF, thrusters) in make deep-test (an example takes 8 s at 3 DOF and 20 s at 6 DOF on two idle
#: cores: generation and 72 compilations).
DEEP_EXAMPLES = {3: 6, 6: 3}


@st.composite
def thruster_layouts(draw: st.DrawFn, dof: int, count: int) -> list[dict[str, Any]]:
    """``count`` fixed thrusters of a ``dof``-DOF craft: positions within 3 m of the origin, random directions (3 DOF:
    an angle; 6 DOF: a unit vector), thrust limits from 1 N to 2 kN, a quarter of them forward-only (min 0)."""
    out = []
    for i in range(count):
        position = [_round(_between(draw, -3.0, 3.0)) for _ in range(2 if dof == 3 else 3)]
        hi = _round(_between(draw, 1.0, 2000.0, log=True))
        lo = 0.0 if draw(st.integers(0, 3)) == 0 else -_round(hi * _between(draw, 0.2, 1.0))
        thruster: dict[str, Any] = {"name": f"t{i + 1}", "position": position}
        if dof == 3:
            thruster["angle_deg"] = _round(_between(draw, -180.0, 180.0))
        else:
            theta, phi = math.acos(2 * _between(draw, 0.0, 1.0) - 1), _between(draw, -math.pi, math.pi)
            thruster["direction"] = [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)]
        thruster["thrust"] = {"min": lo, "max": hi}
        out.append(thruster)
    return out


def _flow(value: Any) -> str:
    """A YAML flow value: mappings and lists in braces and brackets, numbers exact (tests.test_random_craft._num)."""
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list):
        return "[" + ", ".join(_flow(v) for v in value) + "]"
    return value if isinstance(value, str) and value.isidentifier() else _num(value)


def actuators_text(layout: Sequence[Mapping[str, Any]]) -> str:
    """The vessel file's actuators section of a layout, one thruster per line."""
    return "actuators:\n" + "".join(f"  - {_flow(dict(t))}\n" for t in layout)


@pytest.mark.deep
@pytest.mark.parametrize("thrusters", [1, 2, 3])
@pytest.mark.parametrize("dof", [3, 6])
def test_random_craft_c_compiles_clean_at_every_level(dof, thrusters, tmp_path_factory):
    """A random craft of tests/test_random_craft.py with ``thrusters`` random thrusters, generated: every C file at
    every level of MATRIX (the hypothesis profile "deep": random draws, a failure shrunk and kept in .hypothesis/)."""
    require_compilers(MATRIX)

    @settings(settings.get_profile("deep"), max_examples=DEEP_EXAMPLES[dof])
    @given(craft=crafts(dof), layout=thruster_layouts(dof, thrusters))
    def check(craft: Craft, layout: list[dict[str, Any]]) -> None:
        folder = tmp_path_factory.mktemp(f"craft{dof}_r{thrusters}")
        path = folder / f"{NAME}.yaml"
        path.write_text(craft.text + actuators_text(layout), encoding="utf-8")
        out = folder / "generated"
        replace_tree(out, generate_files(derive(load_vessel(path))))
        assert f"int {NAME}_allocate(" in (out / "c" / f"{NAME}.h").read_text()
        failures = compile_matrix([out / "c"])
        assert not failures, "\n".join(map(str, failures))
        shutil.rmtree(folder)  # kept only when the example fails

    check()
