"""Shared fixtures: the shipped vessels, derived once per test session."""

from __future__ import annotations

import contextlib
import io
import os
import shutil
from functools import cache
from pathlib import Path

import pytest
from marine_ph.derivations import Model, derive, load_vessel
from marine_ph.derivations.identities import Samples

ROOT = Path(__file__).resolve().parent.parent
VESSEL_FILES = sorted((ROOT / "vessels").glob("*.yaml"))
VESSEL_NAMES = [p.stem for p in VESSEL_FILES]
#: The vessels every test run needs: the paper's example and a 6-DOF craft.
REQUIRED = ["open_frame_uuv", "rexrov"]


@cache
def model(name: str) -> Model:
    return derive(load_vessel(ROOT / "vessels" / f"{name}.yaml"))


@cache
def samples(name: str) -> Samples:
    return Samples(model(name))


#: The craft that tests generate into a temporary folder: the fastest to generate (docs/benchmarks.md).
ELSEWHERE_CRAFT = "open_frame_uuv"


@pytest.fixture(scope="session")
def generated_elsewhere(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, str]:
    """``marine-ph generate`` of ELSEWHERE_CRAFT from a copy of its vessel file in another folder, into an empty
    folder (run once per session): (the output folder OUT, holding OUT/<craft>/; what the command printed)."""
    from marine_ph.codegen.cli import main

    tmp = tmp_path_factory.mktemp("generated_elsewhere")
    elsewhere = tmp / "some" / "other" / "place"
    elsewhere.mkdir(parents=True)
    vessel = elsewhere / f"{ELSEWHERE_CRAFT}.yaml"
    shutil.copy(ROOT / "vessels" / vessel.name, vessel)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        status = main(["generate", str(vessel), "--docs", str(tmp / "docs"), "--out", str(tmp / "gen")])
    assert status == 0, printed.getvalue()
    return tmp / "gen", printed.getvalue()


def require_installed(what: str, present: bool) -> None:
    """Skip the test when ``what`` is missing; under CI (CI=true) fail it instead (.ci/run installs everything)."""
    if not present:
        if os.environ.get("CI") == "true":
            pytest.fail(f"{what} is required under CI but is not installed (see .ci/run)")
        pytest.skip(f"{what} not installed")


def require_tool(name: str) -> str:
    """Path of an external tool; under CI (CI=true) a missing tool fails the test instead of skipping it."""
    path = shutil.which(name)
    require_installed(name, path is not None)
    return path  # type: ignore[return-value]


def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config, items: list[pytest.Item]) -> None:
    if not items:
        raise pytest.UsageError("no tests collected: an empty run must not pass")
