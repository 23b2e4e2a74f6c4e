"""The command line: a failing identity makes `identities` and `generate` exit 1, and no code is generated."""

from __future__ import annotations

from pathlib import Path

import pytest
from marine_ph.codegen.cli import main
from marine_ph.derivations import identities

from .conftest import ROOT

VESSEL = str(ROOT / "vessels" / "open_frame_uuv.yaml")


@pytest.fixture
def failing_identity():  # noqa: ANN201
    bad = identities.Identity("test/always-fails", "an identity that does not hold", "test", lambda m, s: (1.0, ""), 1e-9)
    identities.CATALOG.append(bad)
    yield bad
    identities.CATALOG.remove(bad)


def test_identities_exit_status(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["identities", VESSEL, "--docs", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "eq:pH-inertial-alternative" in out and "all identities pass" in out
    report = (tmp_path / "identities" / "open_frame_uuv.md").read_text()
    assert report.count("| pass, ") == len(identities.CATALOG) and "| pass |" not in report
    # every passing row says what it shows: proved (and how) or sampled
    for label in ("pass, proved (symbolic, every state)", "pass, sampled (200 points)", "pass, proved over the domain stated"):
        assert label in report, label


def test_a_failing_identity_fails_the_run_and_generates_no_code(tmp_path: Path, failing_identity, capsys: pytest.CaptureFixture[str]) -> None:  # noqa: ANN001
    assert main(["identities", VESSEL, "--docs", str(tmp_path / "docs")]) == 1
    assert "FAIL test/always-fails" in capsys.readouterr().err
    assert main(["generate", VESSEL, "--docs", str(tmp_path / "docs"), "--out", str(tmp_path / "gen")]) == 1
    assert "skipped" in capsys.readouterr().out
    assert not (tmp_path / "gen").exists()
    report = (tmp_path / "docs" / "identities" / "open_frame_uuv.md").read_text()
    assert "**FAIL**" in report


def test_generate_writes_code_when_everything_passes(generated_elsewhere: tuple[Path, str]) -> None:
    """From a copy of the vessel file in another folder: the same bytes as the committed generated/, every file."""
    out_dir, out = generated_elsewhere
    assert "operations after CSE" in out and "44 generated files written" in out
    committed = ROOT / "generated" / "open_frame_uuv"
    fresh = out_dir / "open_frame_uuv"
    files = sorted(p.relative_to(committed).as_posix() for p in committed.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(fresh).as_posix() for p in fresh.rglob("*") if p.is_file())
    for f in files:
        assert (fresh / f).read_bytes() == (committed / f).read_bytes(), f
        if not f.endswith(".casadi"):
            assert str(out_dir.parent) not in (fresh / f).read_text(), f


def test_an_erratum_that_does_not_show_is_a_note_not_a_refusal(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """For some craft a printed form happens to hold (E3 with equal surge and sway mass); the corrected code is still right."""
    agrees = identities.Erratum("E-test", "a printed form that holds for this craft", lambda m, s: (0.0, ""))
    identities.ERRATA.append(agrees)
    try:
        assert main(["generate", VESSEL, "--docs", str(tmp_path / "docs"), "--out", str(tmp_path / "gen")]) == 0
    finally:
        identities.ERRATA.remove(agrees)
    assert "note: erratum E-test does not show for this craft" in capsys.readouterr().out
    assert (tmp_path / "gen" / "open_frame_uuv" / "c" / "open_frame_uuv.c").exists()
