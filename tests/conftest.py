"""Shared fixtures: the shipped vessels, derived once per test session."""

from __future__ import annotations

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
