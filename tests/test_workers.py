"""codegen.workers and `--jobs`: results in the order given, a child's failure reaches the parent with its
traceback, and a run in two processes writes the bytes and the verdicts of a run in one."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from marine_ph.codegen import cli, workers
from marine_ph.codegen.cli import main
from marine_ph.derivations import identities

from .conftest import ROOT

VESSEL = str(ROOT / "vessels" / "open_frame_uuv.yaml")

pytestmark = pytest.mark.skipif(not workers.can_fork(), reason="needs the fork start method")


def _slow(value: int, seconds: float):  # noqa: ANN202 - a task
    def run() -> tuple[int, int]:
        time.sleep(seconds)
        return value, os.getpid()

    return run


def test_results_come_in_the_order_given_from_other_processes() -> None:
    tasks = [(f"task {k}", _slow(k, s)) for k, s in enumerate((0.3, 0.0, 0.2, 0.0, 0.1))]
    out = list(workers.ordered(tasks, jobs=2, priority=[4, 2, 0, 1, 3]))
    assert [v for v, _ in out] == [0, 1, 2, 3, 4]
    assert all(pid != os.getpid() for _, pid in out)
    serial = list(workers.ordered(tasks, jobs=1))
    assert [v for v, _ in serial] == [0, 1, 2, 3, 4] and all(pid == os.getpid() for _, pid in serial)


def test_a_failing_child_raises_in_the_parent_with_its_traceback() -> None:
    def boom() -> None:
        raise ZeroDivisionError("planted failure")

    with pytest.raises(workers.WorkerError) as err:
        list(workers.ordered([("fine", _slow(1, 0.0)), ("broken task", boom)], jobs=2))
    text = str(err.value)
    assert "broken task: ZeroDivisionError: planted failure" in text and "in boom" in text

    def dies() -> None:
        os._exit(3)

    with pytest.raises(workers.WorkerError, match="ended without a result"):
        workers.start(dies, "dies").result()


def test_jobs_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(workers.JOBS_ENV, "1")
    assert workers.default_jobs() == 1
    monkeypatch.setenv(workers.JOBS_ENV, "3")
    assert workers.default_jobs() == 3
    monkeypatch.setenv(workers.JOBS_ENV, "none")
    with pytest.raises(ValueError, match="MARINE_PH_JOBS"):
        workers.default_jobs()
    assert main(["identities", VESSEL, "--docs", "unused"]) == 2


def test_two_processes_write_the_bytes_of_one(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    logs = {}
    for jobs in ("1", "2"):
        assert main(["generate", VESSEL, "--out", str(tmp_path / jobs / "gen"), "--docs", str(tmp_path / jobs / "docs"), "--jobs", jobs]) == 0
        logs[jobs] = [line.split(" (")[0] for line in capsys.readouterr().out.splitlines() if "->" not in line]
    assert logs["1"] == logs["2"]
    files = sorted(p.relative_to(tmp_path / "1").as_posix() for p in (tmp_path / "1").rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(tmp_path / "2").as_posix() for p in (tmp_path / "2").rglob("*") if p.is_file())
    assert len(files) == 45  # 44 generated files of a craft without thrusters (API.md among them) and its identity report
    for f in files:
        assert (tmp_path / "1" / f).read_bytes() == (tmp_path / "2" / f).read_bytes(), f


def test_a_failing_row_of_the_second_process_fails_the_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = identities.Identity("test/fails-in-the-child", "an identity that does not hold", "test", lambda m, s: (1.0, ""), 1e-9)
    identities.CATALOG.append(bad)
    cli.SECOND_LANE_ROWS.append(bad)
    try:
        assert main(["generate", VESSEL, "--out", str(tmp_path / "gen"), "--docs", str(tmp_path / "docs"), "--jobs", "2"]) == 1
    finally:
        identities.CATALOG.remove(bad)
        cli.SECOND_LANE_ROWS.remove(bad)
    captured = capsys.readouterr()
    assert "FAIL test/fails-in-the-child" in captured.err and "skipped" in captured.out
    assert not (tmp_path / "gen").exists()
    assert "**FAIL**" in (tmp_path / "docs" / "identities" / "open_frame_uuv.md").read_text()


def test_a_failing_row_of_the_first_process_stops_the_code_of_the_second(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # the parent then sends no test vectors: the child ends without code instead of waiting for them
    bad = identities.Identity("test/fails-in-the-parent", "an identity that does not hold", "test", lambda m, s: (1.0, ""), 1e-9)
    identities.CATALOG.append(bad)
    try:
        assert main(["generate", VESSEL, "--out", str(tmp_path / "gen"), "--docs", str(tmp_path / "docs"), "--jobs", "2"]) == 1
    finally:
        identities.CATALOG.remove(bad)
    captured = capsys.readouterr()
    assert "FAIL test/fails-in-the-parent" in captured.err and "skipped" in captured.out
    assert not (tmp_path / "gen").exists()


def test_a_code_generation_error_in_the_child_reaches_the_parent(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(model, vectors=None):  # noqa: ANN001, ANN202
        raise RuntimeError("planted code generation failure")

    monkeypatch.setattr(cli, "_codegen", broken)
    with pytest.raises(workers.WorkerError, match="planted code generation failure") as err:
        main(["generate", VESSEL, "--out", str(tmp_path / "gen"), "--docs", str(tmp_path / "docs"), "--jobs", "2"])
    assert "in broken" in str(err.value)
    assert not (tmp_path / "gen").exists() and not (tmp_path / "docs").exists()
