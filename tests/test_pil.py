"""Processor in the loop (firmware/pil_loop.c, firmware/pil.py, make pil-test): the control step in float on a
Cortex-M4F under QEMU, closed on the double plant f_body, against the same loop in double on the host.

Each check that counts as passing has a planted defect here that makes it fail: a perturbed gain and a
wrong sign in the plant on the target (trajectory comparison), a loop that stops before it converges
(convergence), a run with no craft. Under CI (CI=true) a missing tool fails these tests.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from firmware import m4f, pil
from tests.conftest import ROOT, require_installed, require_tool

GENERATED = ROOT / "generated"
ROW = r"^{craft}\s+{law}\s+{verdict}\s+target-host float: eta "


def _require_tools() -> None:
    for tool in (m4f.CC, m4f.QEMU, pil.HOST_CC):
        require_tool(tool)
    missing = m4f.missing_tools()
    require_installed(", ".join(missing), not missing)


def _cli(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "firmware.pil", *args], cwd=ROOT, capture_output=True, text=True, env=env, timeout=600)


def _deviations(detail: str) -> list[tuple[float, float]]:
    """The (m, rad) pairs of a row: target-host float eta, target-host double eta, target-host double eta_d."""
    return [(float(a), float(b)) for a, b in re.findall(r"eta(?:_d)? (\S+) m, (\S+) rad \(tolerance", detail)]


def _mutated(tmp_path: Path, old: str, new: str) -> Path:
    """A copy of pil_loop.c with one planted change (old must occur exactly once)."""
    text = pil.PROGRAM.read_text()
    assert text.count(old) == 1, old
    out = tmp_path / "pil_loop.c"
    out.write_text(text.replace(old, new))
    return out


def test_pil_cli_passes_for_a_3dof_and_a_6dof_craft():
    _require_tools()
    proc = _cli()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.strip().splitlines()
    assert lines[-1] == "4 passed, 0 failed", proc.stdout
    for craft in pil.DEFAULT_CRAFTS:
        for law in pil.LAWS:
            assert re.search(ROW.format(craft=craft, law=law, verdict="PASS"), proc.stdout, re.M), proc.stdout
    assert {pil.dof_of(c, GENERATED) for c in pil.DEFAULT_CRAFTS} == {3, 6}


def test_pil_scenario_turns_the_heading_by_more_than_90_degrees():
    for dof, setpoint in pil.SETPOINTS.items():
        assert abs(setpoint[pil.ANGLES[dof][-1]]) > 0.5 * 3.141592653589793
        assert max(abs(setpoint[i]) for i in range(dof) if i not in pil.ANGLES[dof]) > 1.0


def test_pil_target_really_runs_float_and_the_host_double(tmp_path):
    """The comparisons compare something: target and host double differ by more than ten times TOLERANCE (float
    against double), within the reference filter's bound, while target and host float agree within a tenth of it
    (they run the same C, sine and cosine included: docs/codegen.md, "Sine and cosine"); the planted defects below
    make the float comparison fail."""
    _require_tools()
    rows = pil.check_craft("open_frame_uuv", GENERATED, tmp_path)
    assert all(r.passed for r in rows), [r.line() for r in rows]
    tol = pil.TOLERANCE["position"], pil.TOLERANCE["angle"]
    for r in rows:
        same, state, ref = _deviations(r.detail)
        assert 0.0 <= same[0] < 0.1 * tol[0] and 0.0 <= same[1] < 0.1 * tol[1], r.detail
        assert state[0] > 10 * tol[0] and ref[0] > 10 * tol[0], r.detail
    nm = subprocess.run(["arm-none-eabi-nm", str(tmp_path / "open_frame_uuv" / "m4f" / "pil_open_frame_uuv.elf")], capture_output=True, text=True).stdout
    for fn in ("open_frame_uuv_f32_reference_step", "open_frame_uuv_f32_tau_body", "open_frame_uuv_f32_tau_inertial", "open_frame_uuv_f_body"):
        assert fn in nm.split(), fn
    assert "open_frame_uuv_tau_body" not in nm.split() and "open_frame_uuv_reference_step" not in nm.split()


def test_pil_reference_tolerance_is_where_the_float_filter_stops():
    """ulp(r) / (omega dt): open_frame_uuv x (4 m, omega 0.3 rad/s) and psi (2.09 rad, omega 0.1 rad/s)."""
    tol = pil.reference_tolerance(3, pil.reference_omega("open_frame_uuv", GENERATED))
    assert tol["position"] == pytest.approx(2.0**-21 / (0.3 * 0.02)) and tol["angle"] == pytest.approx(2.0**-22 / (0.1 * 0.02))
    assert pil.ulp32(4.0) == 2.0**-21 and pil.ulp32(3.9) == 2.0**-22


@pytest.mark.parametrize(
    "old, new",
    [
        # a gain 1 % off on the target
        ("    c.gains = DEFAULT;\n", "    c.gains = DEFAULT;\n    c.gains.Kd[0] = c.gains.Kd[0] * (ctrl_real)1.01;\n"),
        # the yaw thrust with the wrong sign in the plant on the target
        ("rc = PLANT(f_body)(y, y + N, tau, k[s]);", "rc = PLANT(f_body)(y, y + N, tau, k[s]);\n        k[s][2 * N - 1] = -k[s][2 * N - 1];"),
        # one RK4 weight wrong in the plant on the target
        ("2.0 * k[2][i]", "2.0 * k[1][i]"),
    ],
    ids=["perturbed gain", "wrong sign in the plant", "wrong RK4 weight"],
)
def test_pil_detects_a_defect_on_the_target(old, new, tmp_path):
    _require_tools()
    rows = pil.check_craft("open_frame_uuv", GENERATED, tmp_path, program=_mutated(tmp_path, old, new), host_program=pil.PROGRAM)
    assert rows and not any(r.passed for r in rows), [r.line() for r in rows]


def test_pil_detects_a_loop_that_has_not_converged(tmp_path):
    """Both runs stopped after 12 s (the same on host and target): the comparison holds, convergence does not."""
    _require_tools()
    short = _mutated(tmp_path, "#define PIL_STEPS 7500\n", "#define PIL_STEPS 600\n")
    rows = pil.check_craft("open_frame_uuv", GENERATED, tmp_path, program=short, host_program=short)
    assert rows and not any(r.passed for r in rows), [r.line() for r in rows]
    for r in rows:
        same = _deviations(r.detail)[0]
        assert same[0] <= pil.TOLERANCE["position"] and same[1] <= pil.TOLERANCE["angle"] and "final error host double" in r.detail, r.line()


@pytest.mark.parametrize("args", [["--craft", ""], ["--craft", "no_such_craft"], ["--generated", "absent_folder"]], ids=["no craft", "unknown craft", "no folder"])
def test_pil_cli_fails_when_it_would_check_nothing(args, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["PATH"] = str(tmp_path)  # no tools either: the check of the crafts comes first
    proc = _cli(*args, env=env)
    lines = proc.stdout.strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1 and lines[0].startswith("pil-test: FAILED: "), proc.stdout + proc.stderr


@pytest.mark.parametrize("ci", ["true", ""])
def test_pil_cli_without_the_tools(ci, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["PATH"] = str(tmp_path)
    if ci:
        env["CI"] = ci
    proc = _cli(env=env)
    lines = proc.stdout.strip().splitlines()
    assert len(lines) == 1 and "not installed" in lines[0], proc.stdout
    assert (proc.returncode, "FAILED" in lines[0]) == ((1, True) if ci else (0, False)), proc.stdout


def test_pil_step_of_a_craft_with_thrusters_ends_in_the_allocator(tmp_path):
    """rexrov lists thrusters: its control step on the target calls the float allocator after the law (the plant gets
    tau_achieved = B u); open_frame_uuv lists none and links no allocator."""
    _require_tools()
    assert m4f.has_allocator("rexrov", GENERATED) and not m4f.has_allocator("open_frame_uuv", GENERATED)
    elf = pil.build_target("rexrov", GENERATED, tmp_path / "rexrov")
    nm = subprocess.run(["arm-none-eabi-nm", str(elf)], capture_output=True, text=True).stdout.split()
    assert "rexrov_f32_allocate" in nm and "rexrov_allocate" not in nm
