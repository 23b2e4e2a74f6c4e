"""The structure of derivations/: no import cycle, section III apart from section IV, a frozen model, one-way data flow.

Imports are read from the source with ``ast`` (every ``import`` and ``from ... import``
anywhere in a module, function-local ones included), so an import hidden inside a
function counts as much as one at the top. Each checker is also run on a small
synthetic package with the defect planted, where it must report it.
"""

from __future__ import annotations

import ast
import dataclasses
from collections.abc import Mapping
from pathlib import Path

import pytest

from .conftest import ROOT, model

DERIVATIONS = ROOT / "derivations"
PACKAGE = "marine_ph.derivations"
#: Top-level parts of the toolchain that derivations/ must not import (data flows one way).
DOWNSTREAM = ("codegen", "generated", "templates")


def _imports(path: Path, package: str) -> list[str]:
    """Absolute names of everything a module imports; ``from . import x`` gives ``package.x``."""
    parts = package.split(".")  # the package the module is in, for __init__.py as for any other module
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = parts[: len(parts) - node.level + 1] if node.level else []
            stem = ".".join([*base, *(node.module.split(".") if node.module else [])])
            out.append(stem)
            out += [f"{stem}.{alias.name}" for alias in node.names]  # a submodule imported by name
    return out


def import_graph(directory: Path, package: str) -> dict[str, set[str]]:
    """Module name -> the modules of the same package that it imports (``__init__`` for the package itself)."""
    modules = {p.stem for p in directory.glob("*.py")}
    graph: dict[str, set[str]] = {}
    for path in sorted(directory.glob("*.py")):
        targets = set()
        for name in _imports(path, package):
            if name.startswith(package + "."):
                head = name[len(package) + 1 :].split(".")[0]
                if head in modules and head != path.stem:
                    targets.add(head)
        graph[path.stem] = targets
    return graph


def find_cycle(graph: Mapping[str, set[str]]) -> list[str] | None:
    """A cycle of ``graph`` as [a, b, ..., a], or None if it is acyclic."""
    state: dict[str, int] = {}  # 1: on the current path, 2: finished
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                return path[path.index(nxt) :] + [nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        path.pop()
        state[node] = 2
        return None

    for start in sorted(graph):
        if start not in state and (cycle := visit(start)):
            return cycle
    return None


def reachable(graph: Mapping[str, set[str]], start: str) -> set[str]:
    """Every module that ``start`` imports, directly or through others."""
    seen: set[str] = set()
    todo = [start]
    while todo:
        for nxt in graph.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def downstream_imports(directory: Path, package: str) -> list[tuple[str, str]]:
    """(module, imported name) for every import of codegen, generated or templates, by any spelling."""
    root = package.split(".")[0]
    bad = []
    for path in sorted(directory.glob("*.py")):
        for name in _imports(path, package):
            first = name.split(".")
            if first[0] == root:
                first = first[1:]
            if first and first[0] in DOWNSTREAM:
                bad.append((path.stem, name))
    return bad


def _write(directory: Path, files: dict[str, str]) -> Path:
    directory.mkdir(parents=True)
    for name, text in files.items():
        (directory / name).write_text(text)
    return directory


# ------------------------------------------------------------------ the real package


def test_derivations_import_graph_is_acyclic() -> None:
    graph = import_graph(DERIVATIONS, PACKAGE)
    assert {"model", "controllers", "pipeline", "identities", "vessel", "kinetics"} <= set(graph)
    assert "model" in graph["controllers"]  # the graph does see the package's own imports
    assert find_cycle(graph) is None, f"import cycle: {' -> '.join(find_cycle(graph) or [])}"


def test_model_does_not_import_the_controllers() -> None:
    graph = import_graph(DERIVATIONS, PACKAGE)
    assert "controllers" not in graph["model"]
    assert "controllers" not in reachable(graph, "model"), "section III depends on section IV through another module"
    assert {"model", "controllers"} <= graph["pipeline"]


def test_derivations_import_nothing_downstream() -> None:
    assert downstream_imports(DERIVATIONS, PACKAGE) == []


def refuses_mutation(mapping: Mapping[str, object]) -> bool:
    """True if assigning a new key to ``mapping`` raises TypeError (the mapping is left as it was)."""
    try:
        mapping["__probe__"] = None  # type: ignore[index]
    except TypeError:
        return True
    del mapping["__probe__"]  # type: ignore[attr-defined]
    return False


def test_frozen_model_function_mapping_cannot_be_mutated() -> None:
    m = model("cybership2")
    J = m.functions["J"]
    assert refuses_mutation(m.functions)
    with pytest.raises(TypeError):
        del m.functions["J"]  # type: ignore[attr-defined]
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.functions = {}  # type: ignore[misc]
    assert "__probe__" not in m.functions and m.functions["J"] is J


def test_model_keeps_its_own_copy_of_the_mapping() -> None:
    m = model("cybership2")
    given = dict(m.functions)
    copy = dataclasses.replace(m, functions=given)
    given.pop("J")
    assert "J" in copy.functions and list(copy.functions) == list(m.functions)


PRINTED_FORMS = ("S_H_printed", "f_alternative_printed", "tau_body_printed", "tau_inertial_printed")


def test_printed_forms_are_derived_when_first_read() -> None:
    from marine_ph.derivations import derive, load_vessel
    from marine_ph.derivations.controllers import derive_controllers
    from marine_ph.derivations.function import Deferred, FunctionTable

    m = derive(load_vessel(ROOT / "vessels" / "open_frame_uuv.yaml"))
    assert isinstance(m.functions, FunctionTable)
    entries = m.functions.entries()
    assert {name for name, f in entries.items() if isinstance(f, Deferred)} == set(PRINTED_FORMS)
    copy = dataclasses.replace(m, functions=m.functions)  # another model over the same table: still deferred
    assert isinstance(copy.functions.entries()["tau_inertial_printed"], Deferred)
    # read, each is the function an eager derivation gives, built once
    eager = {f.name: f for f in derive_controllers(m)}
    for name in ("tau_body_printed", "tau_inertial_printed"):
        got = m.functions[name]
        assert got == eager[name] and m.functions[name] is got
    from marine_ph.derivations import inertial

    Q = inertial.momentum_jacobian(m.kin, m.p)
    assert m.functions["S_H_printed"].output == m.kin.J_inv.T * m.C * m.kin.J_inv + (Q.T - Q) / 2
    assert m.functions["f_alternative_printed"].output.shape == m.functions["f_alternative"].output.shape
    assert isinstance(copy.functions.entries()["tau_inertial_printed"], Deferred)  # the copy's entry is its own


def test_a_deferred_entry_that_builds_another_function_fails() -> None:
    from marine_ph.derivations.function import Deferred, FunctionTable

    J = model("cybership2").functions["J"]
    table = FunctionTable({"J": J, "J_inv": Deferred("J_inv", lambda: J)})
    assert table["J"] is J and list(table) == ["J", "J_inv"] and len(table) == 2
    with pytest.raises(TypeError, match="J_inv"):
        table["J_inv"]


def test_model_carries_both_sections() -> None:
    names = list(model("cybership2").functions)
    assert names[-6:] == ["tau_body", "tau_inertial", "tau_body_printed", "tau_inertial_printed", "tau_body_integral", "tau_inertial_integral"]
    assert {"J", "f_body", "f_inertial"} <= set(names)


# ------------------------------------------------------------------ the checkers, on planted defects


def test_cycle_checker_reports_a_planted_cycle(tmp_path: Path) -> None:
    pkg = _write(
        tmp_path / "pkg",
        {
            "__init__.py": "from .a import f\n",
            "a.py": "from . import b\n\ndef f():\n    return b\n",
            "b.py": "import math\n\ndef g():\n    from .a import f  # function-local: still an edge\n    return f\n",
            "c.py": "from pkg.a import f\n",
        },
    )
    graph = import_graph(pkg, "pkg")
    assert graph == {"__init__": {"a"}, "a": {"b"}, "b": {"a"}, "c": {"a"}}
    assert find_cycle(graph) == ["a", "b", "a"]
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]


def test_reachability_sees_an_indirect_dependency(tmp_path: Path) -> None:
    pkg = _write(
        tmp_path / "pkg",
        {
            "model.py": "def derive():\n    from .helper import x\n    return x\n",
            "helper.py": "import pkg.controllers as c\nx = c\n",
            "controllers.py": "",
        },
    )
    graph = import_graph(pkg, "pkg")
    assert "controllers" not in graph["model"]
    assert "controllers" in reachable(graph, "model")


def test_downstream_checker_reports_planted_imports(tmp_path: Path) -> None:
    pkg = _write(
        tmp_path / "derivations",
        {
            "clean.py": "import numpy\nfrom .other import y\n",
            "other.py": "y = 1\n",
            "lazy.py": "def f():\n    from marine_ph.codegen.backends import c\n    return c\n",
            "relative.py": "from ..templates import t\n",
            "plain.py": "import generated.cybership2\n",
        },
    )
    found = downstream_imports(pkg, "marine_ph.derivations")
    assert sorted(m for m, _ in found) == ["lazy", "lazy", "plain", "relative", "relative"]
    assert ("lazy", "marine_ph.codegen.backends") in found and ("relative", "marine_ph.templates") in found


def test_mutation_check_fails_on_a_plain_dict() -> None:
    functions = dict(model("cybership2").functions)  # the planted defect: a plain, mutable dict
    assert not refuses_mutation(functions)
    assert "__probe__" not in functions
