"""generate_files is deterministic (the same bytes across runs and PYTHONHASHSEED values), and the
committed generated/ is exactly what the generator produces now."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys

import pytest
from marine_ph.codegen.generate import generate_files, summary
from marine_ph.codegen.spec import API

from tests.conftest import ROOT, model
from tests.test_codegen_support import GENERATED, VESSELS

SCRIPT = """
import hashlib, json, sys
from marine_ph.derivations import derive, load_vessel
from marine_ph.codegen.generate import generate_files
out = {}
for name in sys.argv[1:]:
    files = generate_files(derive(load_vessel(f"vessels/{name}.yaml")))
    out[name] = {path: hashlib.sha256(c if isinstance(c, bytes) else c.encode()).hexdigest() for path, c in files.items()}
print(json.dumps(out, sort_keys=True))
"""


def _digest(content: str | bytes) -> str:
    return hashlib.sha256(content if isinstance(content, bytes) else content.encode()).hexdigest()


def _committed(name: str) -> dict[str, str]:
    root = GENERATED / name
    return {p.relative_to(root).as_posix(): _digest(p.read_bytes()) for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("vessel", VESSELS)
def test_committed_generated_is_up_to_date(vessel):
    """Regenerate in-process and compare with generated/<vessel>/, byte for byte (no missing or extra file)."""
    fresh = {path: _digest(c) for path, c in generate_files(model(vessel)).items()}
    committed = _committed(vessel)
    assert sorted(fresh) == sorted(committed), "file lists differ: run make generate"
    changed = [p for p in fresh if fresh[p] != committed[p]]
    assert not changed, f"generated/{vessel} is stale (run make generate): {changed}"


def test_same_bytes_across_pythonhashseed():
    procs = []
    for seed in ("0", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT))
        procs.append(subprocess.Popen([sys.executable, "-c", SCRIPT, *VESSELS], cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    results = []
    for p in procs:
        out, err = p.communicate(timeout=900)
        assert p.returncode == 0, err[-3000:]
        results.append(json.loads(out))
    assert results[0] == results[1]
    for vessel in VESSELS:
        assert results[0][vessel] == _committed(vessel)


def test_generate_files_layout_and_summary():
    for vessel in VESSELS:
        files = generate_files(model(vessel))
        expected = {
            f"python/{vessel}.py",
            "python/pyproject.toml",
            f"c/{vessel}.h",
            f"c/{vessel}.c",
            f"c/{vessel}_f32.h",
            f"c/{vessel}_f32.c",
            f"c/{vessel}_analysis.h",
            f"c/{vessel}_analysis.c",
            f"c/{vessel}_analysis_f32.h",
            f"c/{vessel}_analysis_f32.c",
            "c/CMakeLists.txt",
            f"c/test_{vessel}.c",
            f"c/test_{vessel}_vectors.h",
            f"casadi/{vessel}_casadi.py",
            "test_vectors.json",
            "API.md",
            "README.md",
        } | {f"casadi/{name}.casadi" for name in (*API, "reference_step")}
        assert set(files) == expected
        assert all(isinstance(files[p], bytes) == p.endswith(".casadi") for p in files)
        ops = summary(model(vessel))
        assert list(ops) == list(API)
        assert all(o["total"] == o["add"] + o["mul"] + o["div"] + o["call"] for o in ops.values())
        assert ops["mass_matrix"]["total"] == 0 and ops["tau_inertial"]["total"] > ops["J"]["total"] > 0


def test_test_vectors_file():
    import math

    for vessel in VESSELS:
        data = json.loads((GENERATED / vessel / "test_vectors.json").read_text())
        assert data["vessel"] == vessel and list(data["functions"]) == list(API)
        for entry in data["functions"].values():
            assert len(entry["cases"]) >= 8
            size = math.prod(entry["shape"]) if entry["shape"] else 1
            for case in entry["cases"]:
                assert len(case["output"]) == size
                if "eta" in case and data["dof"] == 6:
                    assert abs(case["eta"][4]) < math.radians(80)
        # outputs carry more digits than a double: printed from the 40-digit reference
        text = (GENERATED / vessel / "test_vectors.json").read_text()
        assert any(len(tok.split("e")[0].lstrip("-").replace(".", "")) > 20 for tok in text.replace(",", " ").split())
