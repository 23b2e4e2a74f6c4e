"""The on-target count of bench/m4f_bench.py for one craft and one function: deterministic and calibrated.

Builds the generated float tau_body of open_frame_uuv (ours only, no peer) for the Cortex-M4F, runs it
twice under QEMU with -icount shift=0, and checks that both runs give the same SysTick ticks for every
loop, that the nop function counts NOP_BLOCK + 2 instructions per call, that the outputs match the
reference, and that the count is plausible. Planted defect: the same ELF without -icount (SysTick then
follows the host's clock, not the executed instructions) fails the calibration. Skipped without the ARM
tools, except under CI.
"""

from __future__ import annotations

from pathlib import Path

from bench import m4f_bench
from tests.conftest import require_installed, require_tool

VESSEL = "open_frame_uuv"


def _build(tmp_path: Path) -> m4f_bench.Build:
    for tool in ("arm-none-eabi-gcc", "arm-none-eabi-g++", "qemu-system-arm", "arm-none-eabi-objdump", "arm-none-eabi-nm"):
        require_tool(tool)
    missing = m4f_bench.missing_tools()
    require_installed(", ".join(missing), not missing)
    return m4f_bench.build(VESSEL, 3, tmp_path, fns=("tau_body",))


def test_count_is_deterministic_and_calibrated(tmp_path: Path) -> None:
    b = _build(tmp_path)
    first, second = m4f_bench.run(b), m4f_bench.run(b)
    assert first.ticks == second.ticks
    assert m4f_bench.calibrated(first), m4f_bench.calibration_error(first)
    assert m4f_bench.check(b, first)["ours", "tau_body"] <= m4f_bench.FLOAT_RTOL
    count = m4f_bench.per_call(first, "ours tau_body")
    assert 200 < count < 5000, count
    # the result of measure() carries the same figure
    assert m4f_bench.measure(b).instructions["ours tau_body"] == count


def test_calibration_fails_without_icount(tmp_path: Path) -> None:
    b = _build(tmp_path)
    assert not m4f_bench.calibrated(m4f_bench.run(b, icount=False))
