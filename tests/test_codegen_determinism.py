"""generate_files is deterministic (the same bytes across runs and PYTHONHASHSEED values), and the
committed generated/ is exactly what the generator produces now."""

from __future__ import annotations

import hashlib
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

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


# ------------------------------------------------------------------ the same bytes on every machine

#: One 3-DOF and one 6-DOF craft for make test; make deep-test runs every shipped craft.
VARIANT_VESSELS = ["open_frame_uuv", "bluerov2_heavy"]


def _numpy_dispatch_present() -> list[str]:
    """NumPy's SIMD dispatch targets that this CPU has (the widest vector code NumPy would pick here)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return [t for t in __cpu_dispatch__ if __cpu_features__.get(t)]


def _old_openblas_core() -> str:
    """An old OpenBLAS core of this architecture, for OPENBLAS_CORETYPE (DYNAMIC_ARCH builds only)."""
    return {"x86_64": "Prescott", "AMD64": "Prescott", "aarch64": "ARMV8", "arm64": "ARMV8"}.get(platform.machine(), "")


def environment_variants() -> dict[str, dict[str, str]]:
    """The environments a different machine stands for: NumPy without its SIMD dispatch and OpenBLAS on an old core
    with one thread; OpenBLAS with two threads. (This machine's own environment is test_committed_generated_is_up_to_date's.)"""
    return {
        "numpy-baseline-openblas-old-core-1-thread": {
            "NPY_DISABLE_CPU_FEATURES": " ".join(_numpy_dispatch_present()),
            "OPENBLAS_CORETYPE": _old_openblas_core(),
            "OPENBLAS_NUM_THREADS": "1",
        },
        "openblas-2-threads": {"OPENBLAS_NUM_THREADS": "2"},
    }


def _generate_under(env_extra: dict[str, str], vessels: list[str], out: Path) -> subprocess.Popen:
    env = dict(os.environ, PYTHONPATH=str(ROOT), **env_extra)
    cmd = [sys.executable, "-m", "marine_ph.codegen", "generate", *(f"vessels/{v}.yaml" for v in vessels), "--out", str(out / "generated"), "--docs", str(out / "docs"), "--jobs", "1"]
    return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _differences(out: Path, vessels: list[str]) -> list[str]:
    """Files of ``out`` (a generate run) that differ from the committed generated/ and docs/identities/."""
    changed = []
    for v in vessels:
        fresh = {p.relative_to(out / "generated" / v).as_posix(): _digest(p.read_bytes()) for p in sorted((out / "generated" / v).rglob("*")) if p.is_file()}
        committed = _committed(v)
        changed += [f"generated/{v}/{p}" for p in sorted(set(fresh) | set(committed)) if fresh.get(p) != committed.get(p)]
        report = f"identities/{v}.md"
        if (out / "docs" / report).read_bytes() != (ROOT / "docs" / report).read_bytes():
            changed.append(f"docs/{report}")
    return changed


def _check_variants(vessels: list[str], tmp_path: Path) -> None:
    procs = {name: _generate_under(extra, vessels, tmp_path / name) for name, extra in environment_variants().items()}
    failures = []
    for name, p in procs.items():
        out, err = p.communicate(timeout=1200)
        assert p.returncode == 0, f"{name}: {err[-3000:]}"
        changed = _differences(tmp_path / name, vessels)
        if changed:
            failures.append(f"{name} ({environment_variants()[name]}): {changed}")
    assert not failures, "output depends on the CPU, the SIMD dispatch or the BLAS kernel: " + "; ".join(failures)


def test_same_bytes_under_other_simd_blas_and_thread_count(tmp_path: Path) -> None:
    """Regenerate a 3-DOF and a 6-DOF craft with NumPy's SIMD dispatch off, OpenBLAS on an old core with one thread,
    and with two threads: every generated file and identity report is byte-identical to the committed one."""
    _check_variants(VARIANT_VESSELS, tmp_path)


@pytest.mark.deep
def test_same_bytes_under_other_simd_blas_and_thread_count_every_craft(tmp_path: Path) -> None:
    _check_variants(VESSELS, tmp_path)


PLANTED_BLAS = """
import json, sys
import numpy as np
from marine_ph.derivations import derive, load_vessel, reproducible
from marine_ph.derivations.identities import run_catalog
if sys.argv[2] == "blas":
    reproducible.matmul = np.matmul
    reproducible.einsum = np.einsum
results = run_catalog(derive(load_vessel(f"vessels/{sys.argv[1]}.yaml")))
print(json.dumps({r.id: r.error.hex() for r in results}))
"""


@pytest.mark.skipif(_old_openblas_core() != "Prescott", reason="the planted defect shows through OpenBLAS's x86-64 kernels")
def test_planted_blas_products_in_the_catalog_make_the_variants_differ() -> None:
    """Planted defect: with NumPy's matmul and einsum (BLAS and SIMD sums) in place of the reproducible ones, the
    catalog's residuals of the paper's UUV differ between OpenBLAS's native and old core, which the variant test above
    would see as changed identity reports."""
    outs = {}
    for core in ("", "Prescott"):
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        if core:
            env["OPENBLAS_CORETYPE"] = core
        proc = subprocess.run([sys.executable, "-c", PLANTED_BLAS, "open_frame_uuv", "blas"], cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr[-3000:]
        outs[core] = json.loads(proc.stdout)
    assert outs[""] != outs["Prescott"]
