"""Shared helpers of the code-generation tests (no tests here): the committed output, its vectors,
fresh reference points, compiler flags."""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
from functools import cache
from pathlib import Path
from types import ModuleType

import numpy as np
from marine_ph.codegen.reference import reference, sample_points, seed_for
from marine_ph.codegen.spec import FunctionSpec, function_specs

from firmware.m4f import WARN_FLAGS, has_allocator
from tests.conftest import REQUIRED, ROOT, VESSEL_NAMES, model

GENERATED = ROOT / "generated"
VESSELS = VESSEL_NAMES
assert set(REQUIRED) <= set(VESSELS)

#: The firmware warning set (one definition, in firmware/m4f.py); every generated C file must compile cleanly with it.
C_FLAGS = list(WARN_FLAGS)
#: Fresh seeded points per vessel (not the ones in test_vectors.json).
FRESH_POINTS = 6


@cache
def specs(name: str) -> tuple[FunctionSpec, ...]:
    return tuple(function_specs(model(name)))


@cache
def vectors(name: str) -> dict:
    return json.loads((GENERATED / name / "test_vectors.json").read_text())


def vector_cases(name: str, fn: str) -> tuple[list[dict[str, list[float]]], np.ndarray]:
    """The emitted cases of ``fn``: inputs by name, reference outputs (cases, entries)."""
    cases = vectors(name)["functions"][fn]["cases"]
    inputs = [{k: v for k, v in c.items() if k != "output"} for c in cases]
    return inputs, np.array([c["output"] for c in cases], dtype=np.float64)


@cache
def _fresh_points(name: str) -> tuple[dict[str, list[float]], ...]:
    return tuple(sample_points(model(name), FRESH_POINTS, seed_for(name, "fresh-points-for-tests")))


@cache
def fresh_cases(name: str, fn: str) -> tuple[list[dict[str, list[float]]], np.ndarray]:
    """Fresh seeded points and the high-precision reference of ``fn`` there."""
    points = list(_fresh_points(name))
    f = model(name).functions[fn]
    return points, np.array([[float(x) for x in reference(f, p)] for p in points], dtype=np.float64)


def all_cases(name: str, fn: str) -> list[tuple[str, list[dict[str, list[float]]], np.ndarray]]:
    return [("vectors", *vector_cases(name, fn)), ("fresh", *fresh_cases(name, fn))]


def load_module(path: Path, label: str) -> ModuleType:
    """The Python module at ``path`` (a generated module or an edited copy of one), imported as ``label``."""
    spec = importlib.util.spec_from_file_location(label, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@cache
def python_module(name: str) -> ModuleType:
    return load_module(GENERATED / name / "python" / f"{name}.py", f"generated_{name}")


def args_for(spec: FunctionSpec, point: dict[str, list[float]]) -> list[np.ndarray]:
    return [np.array(point[i.name], dtype=np.float64).reshape(i.shape) for i in spec.inputs]


def flat(result: object, points: int | None = None) -> np.ndarray:
    """A generated Python function's result as one row per point: its outputs concatenated (a tuple, as the laws with
    integral action return, is (tau, z_dot)). ``points``: the batch size, None for one point (a flat vector)."""
    parts = result if isinstance(result, tuple) else (result,)
    if points is None:
        return np.concatenate([np.asarray(p, dtype=float).reshape(-1) for p in parts])
    return np.concatenate([np.asarray(p, dtype=float).reshape(points, -1) for p in parts], axis=1)


def run(cmd: list[str], cwd: Path | None = None, timeout: float = 600) -> subprocess.CompletedProcess:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


def pass_line(vessel: str) -> re.Pattern[str]:
    """The closing line of a passing generated test program: the 26 functions of the API, the reference filter's two,
    and allocate for a craft with thrusters."""
    count = 28 + has_allocator(vessel, GENERATED)
    return re.compile(rf"{count} functions, \d+ cases, double and float: 0 failure\(s\)")


#: A markdown link or image, [text](target) or ![alt](target "title"): the target.
MARKDOWN_LINK = re.compile(r"!?\[[^\]\n]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"\n]*\")?\s*\)")
#: A reference definition of markdown, [label]: target.
MARKDOWN_DEFINITION = re.compile(r"^ {0,3}\[[^\]\n]+\]:\s*<?([^\s>]+)>?", re.M)
#: An HTML link or image source.
HTML_LINK = re.compile(r"""\b(?:href|src)\s*=\s*["']([^"']+)["']""")
#: A URL (a scheme before a colon: https:, mailto:), which leaves no folder.
URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:")


def relative_links(folder: Path) -> list[tuple[str, str, Path | None]]:
    """Every relative link of the text files under ``folder``: (file relative to folder, target as written, the file or
    folder it names, or None when that is outside ``folder`` or does not exist). Markdown links and images in every text
    file, reference definitions in markdown, HTML href and src; URLs and in-page anchors (#...) are not relative links."""
    from urllib.parse import unquote

    root = folder.resolve()
    out: list[tuple[str, str, Path | None]] = []
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        data = path.read_bytes()
        if b"\0" in data:
            continue  # binary
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            continue
        targets = MARKDOWN_LINK.findall(text) + HTML_LINK.findall(text)
        if path.suffix == ".md":
            targets += MARKDOWN_DEFINITION.findall(text)
        for target in targets:
            local = unquote(target.split("#", 1)[0].split("?", 1)[0])
            if URL.match(target) or not local:
                continue
            resolved = (path.parent / local).resolve()
            inside = not local.startswith("/") and resolved.is_relative_to(root) and resolved.exists()
            out.append((path.relative_to(root).as_posix(), target, resolved if inside else None))
    return out


def links_leaving(folder: Path) -> list[str]:
    """The relative links under ``folder`` that do not name a file or folder inside it, as "file: target"."""
    return [f"{where}: {target}" for where, target, resolved in relative_links(folder) if resolved is None]
