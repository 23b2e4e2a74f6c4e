"""`make bench-quick`: every benchmark part and every peer runs, with tiny counts, into a temp folder.

Not a timed test: it checks that the report is produced, that each peer has its rows, and (inside
bench/run.py, which stops otherwise) that every peer computes the same outputs as the generated code.
SymForce comes from its own venv (.venv-symforce, created by make from bench/requirements-symforce.lock)
and needs the Eigen headers; valgrind counts the instructions.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

from tests.conftest import ROOT, require_installed, require_tool

FUNCTIONS = ("M_eta", "f_body", "tau_body", "tau_inertial")


def test_bench_quick_writes_the_report_with_every_peer(tmp_path: Path) -> None:
    for tool in ("gcc", "g++", "valgrind", "callgrind_annotate", "make"):
        require_tool(tool)
    require_installed("Eigen 3 headers (Debian libeigen3-dev, for the SymForce peer)", Path("/usr/include/eigen3/Eigen/Core").exists())
    proc = subprocess.run(["make", "bench-quick", f"BENCH_OUT={tmp_path}"], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    report = (tmp_path / "benchmarks.md").read_text()
    png = tmp_path / "figures" / "bench.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert "QUICK RUN" in report and "not measured:" not in report
    # docs/ untouched by the quick run
    assert str(tmp_path) in proc.stdout
    for fn in FUNCTIONS:
        for precision in ("double", "float"):
            row = re.search(
                rf"^\| open_frame_uuv \| {fn} \| {precision} \| (\d+) \| (\d+) \| (\d+) \| (\d+) \| (\d+) \| ([\d.]+) \| ([\d.]+) \|", report, re.M
            )
            assert row, f"no instruction row with ours, arithmetic alone, checks, CasADi and SymForce for {fn} {precision}"
            ours, arith, checks, casadi, symforce = (int(row.group(k)) for k in range(1, 6))
            assert 0 < arith < ours and abs(ours - arith - checks) <= 1 and casadi > 0 and symforce > 0
            assert abs(float(row.group(6)) - ours / casadi) < 0.01
        row = re.search(rf"^\| open_frame_uuv \| {fn} \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) \| [\d.]+ [Mk] \| [\d.]+ [Mk] \| [\d.]+ [Mk] \|", report, re.M)
        assert row, f"no Python row (ours, lambdify, CasADi) for {fn}"
        for peer in ("casadi", "symforce"):
            m = re.search(rf"^\| open_frame_uuv \| C {peer} {fn} double \| ([\d.e+-]+) \|", report, re.M)
            assert m and float(m.group(1)) <= 1e-10, f"equal-work check of {peer} {fn} missing or too large"
        for peer in ("lambdify", "casadi"):
            m = re.search(rf"^\| open_frame_uuv \| Python {peer} {fn} \| ([\d.e+-]+) \|", report, re.M)
            assert m and float(m.group(1)) <= 1e-10, f"equal-work check of Python {peer} {fn} missing or too large"
    assert re.search(r"^\| generated C via ctypes \| [\d.]+ \| [\d.]+ \|", report, re.M)
    assert re.search(r"^\| generated Python \| [\d.]+ \| [\d.]+ \|", report, re.M)
    m4f_png = tmp_path / "figures" / "bench_m4f.png"
    assert m4f_png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for fn in FUNCTIONS:
        assert re.search(rf"^\| open_frame_uuv \| {fn} \| \d+ \| \d+ \| \d+ \| [\d.]+ \| [\d.]+ \|", report, re.M), f"no Cortex-M4F row for {fn}"
    for section in ("## Derivation time", "## Generated code, every function", "## Stack frames", "## Findings", "## Cortex-M4F"):
        assert section in report
