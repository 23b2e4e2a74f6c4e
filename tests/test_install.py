"""The toolchain as an installed tool: a wheel, a fresh venv with the lock, and ``marine-ph`` run outside the repository.

The wheel is built from a copy of the project's sources in a temporary folder (so that nothing
is written into the checkout), installed into a new venv together with requirements.lock, and
run from a folder that holds nothing of the repository but one vessel file. What it writes must
be the committed generated/<name>/ and docs/identities/<name>.md, byte for byte.
"""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

from .conftest import ROOT

CRAFT = "open_frame_uuv"
#: What a wheel is built from: the build configuration and the three mapped folders.
SOURCES = ("pyproject.toml", "README.md", "derivations", "codegen", "templates")


def _run(cmd: list[str], cwd: Path, timeout: float = 900) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def _tree_differences(a: Path, b: Path) -> list[str]:
    """Relative paths that differ between two folders: missing on one side, or with other bytes."""
    cmp = filecmp.dircmp(a, b, ignore=["__pycache__"])
    out = [f"only in {a}: {n}" for n in cmp.left_only] + [f"only in {b}: {n}" for n in cmp.right_only]
    _, mismatch, errors = filecmp.cmpfiles(a, b, cmp.common_files, shallow=False)
    out += [f"differs: {n}" for n in mismatch + errors]
    for sub in cmp.common_dirs:
        out += _tree_differences(a / sub, b / sub)
    return out


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    src = tmp_path_factory.mktemp("src")
    for name in SOURCES:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(path, src / name)
    dist = tmp_path_factory.mktemp("dist")
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--disable-pip-version-check", "-w", str(dist), str(src)], cwd=src)
    (whl,) = dist.glob("marine_ph-*.whl")
    return whl


def test_wheel_holds_one_package_and_the_templates(wheel: Path) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")}
    assert tops == {"marine_ph"}, f"the wheel installs more than marine_ph: {sorted(tops)}"
    for needed in ("marine_ph/derivations/__init__.py", "marine_ph/codegen/cli.py", "marine_ph/templates/c/header.h.j2"):
        assert needed in names, f"{needed} is missing from the wheel"
    meta = next(n for n in names if n.endswith(".dist-info/METADATA"))
    text = zipfile.ZipFile(wheel).read(meta).decode()
    assert "Requires-Python: >=3.11\n" in text, "requires-python must not cap the version"
    entry = next(n for n in names if n.endswith(".dist-info/entry_points.txt"))
    assert "marine-ph = marine_ph.codegen.cli:main" in zipfile.ZipFile(wheel).read(entry).decode()


def test_installed_wheel_generates_the_committed_bytes_outside_the_repository(wheel: Path, tmp_path: Path) -> None:
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    py = env_dir / "bin" / "python"
    _run([str(py), "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "--no-deps", "-r", str(ROOT / "requirements.lock")], cwd=tmp_path)
    _run([str(py), "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "--no-deps", str(wheel)], cwd=tmp_path)

    work = tmp_path / "elsewhere"
    (work / "some" / "where").mkdir(parents=True)
    shutil.copy2(ROOT / "vessels" / f"{CRAFT}.yaml", work / "some" / "where" / f"{CRAFT}.yaml")
    where = _run([str(py), "-c", "import marine_ph.codegen as c; print(c.__file__)"], cwd=work).stdout.strip()
    assert Path(where).is_relative_to(env_dir), f"marine_ph was imported from {where}, not from the installed wheel"

    _run([str(env_dir / "bin" / "marine-ph"), "generate", f"some/where/{CRAFT}.yaml", "--out", "OUT"], cwd=work)
    differences = _tree_differences(work / "OUT" / CRAFT, ROOT / "generated" / CRAFT)
    assert not differences, "the installed tool writes other bytes than the repository's generator:\n" + "\n".join(differences)
    report = work / "docs" / "identities" / f"{CRAFT}.md"
    assert report.read_bytes() == (ROOT / "docs" / "identities" / f"{CRAFT}.md").read_bytes(), "the identity report (beside OUT) differs"


def test_the_comparison_sees_a_changed_byte(tmp_path: Path) -> None:
    """Planted defect: one byte changed in a copy of the committed tree is reported."""
    copy = tmp_path / CRAFT
    shutil.copytree(ROOT / "generated" / CRAFT, copy)
    target = copy / "c" / f"{CRAFT}.c"
    data = bytearray(target.read_bytes())
    data[len(data) // 2] ^= 0x01
    target.write_bytes(bytes(data))
    assert _tree_differences(copy, ROOT / "generated" / CRAFT) == [f"differs: {CRAFT}.c"]
    (copy / "extra.txt").write_text("x")
    assert f"only in {copy}: extra.txt" in _tree_differences(copy, ROOT / "generated" / CRAFT)
