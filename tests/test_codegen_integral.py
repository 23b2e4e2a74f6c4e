"""The generated laws with integral action, tau_body_integral and tau_inertial_integral (docs/integral-action.md):
C double, C float and Python (one point and a batch) against the derivation (derivations.integral, its NumPy
evaluation) and the 40-digit vectors; with Ki = 0 the plain laws; z_dot the passive output J nu - eta_d_dot +
Lambda eta~; the error codes with two outputs. Each check also runs on code generated from a planted wrong law,
where it must fail.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import math
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.generate import generate_files
from marine_ph.codegen.reference import sample_points, seed_for
from marine_ph.codegen.spec import FunctionSpec, function_specs
from marine_ph.codegen.verify import CLibrary, compile_shared, error_ratio
from marine_ph.derivations import Model
from marine_ph.derivations.controllers import controller_symbols
from marine_ph.derivations.integral import integral_controllers, integral_symbols
from marine_ph.derivations.kinematics import ANGLE_MASK

from tests.conftest import require_tool
from tests.test_codegen_support import GENERATED, flat, model, python_module, specs, vector_cases

CRAFT = ("open_frame_uuv", "rexrov")
FRAMES = ("body", "inertial")
PRECISIONS = ("double", "float")
#: Seeded points of these tests (not those of test_vectors.json).
POINTS = 6
ERR_NULL, ERR_NONFINITE, ERR_SINGULAR, ERR_RANGE = -1, -2, -3, -4
#: Units of roundoff of the output scale by which the generated law at Ki = 0 may differ from the generated plain law
#: (the derivation is the plain law exactly at Ki = 0; CSE groups the sums of the two programs differently).
KI_ZERO_ULPS = 16
EPS = {"double": float(np.finfo(np.float64).eps), "float": float(np.finfo(np.float32).eps)}


def _name(frame: str) -> str:
    return f"tau_{frame}_integral"


def _spec(specs_: tuple[FunctionSpec, ...] | list[FunctionSpec], name: str) -> FunctionSpec:
    return next(s for s in specs_ if s.name == name)


def _points(vessel: str) -> list[dict[str, list[float]]]:
    return sample_points(model(vessel), POINTS, seed_for(vessel, "integral-laws-tests"))


def _args(spec: FunctionSpec, point: dict[str, list[float]]) -> list[np.ndarray]:
    return [np.array(point[i.name], dtype=np.float64).reshape(i.shape) for i in spec.inputs]


def _derivation(m: Model, frame: str, spec: FunctionSpec, points: list[dict[str, list[float]]]) -> np.ndarray:
    """derivations.integral's law evaluated with NumPy (double): [tau, z_dot] per point."""
    law = integral_controllers(m)[frame].numeric()
    return law(*[np.array([p[i.name] for p in points]) for i in spec.inputs])[:, :, 0]


class Backend:
    """One implementation of the laws: the generated Python (point or batch path) or a C library (ctypes)."""

    def __init__(self, label: str, precision: str, py: ModuleType | None = None, lib: CLibrary | None = None, batch: bool = False):
        self.label, self.precision, self.py, self.lib, self.batch = label, precision, py, lib, batch

    def __call__(self, spec: FunctionSpec, points: list[dict[str, list[float]]]) -> np.ndarray:
        """The outputs concatenated, one row per point."""
        if self.py is not None:
            f = getattr(self.py, spec.name)
            if self.batch:
                return flat(f(*[np.stack(a) for a in zip(*[_args(spec, p) for p in points])]), len(points))
            return np.array([flat(f(*_args(spec, p))) for p in points])
        assert self.lib is not None
        rows = []
        for p in points:
            rc, out = self.lib.call(spec.name, [(i.name, np.array(p[i.name])) for i in spec.inputs], spec.output_sizes)
            assert rc == 0, f"{self.label} {spec.name}: {rc}"
            rows.append(out)
        return np.array(rows)


def _c_library(folder: Path, vessel: str, precision: str, target: Path) -> CLibrary:
    stem = vessel if precision == "double" else f"{vessel}_f32"
    so = compile_shared([str(folder / f"{stem}.c")], str(target / f"lib{stem}_integral.so"), flags=("-O1",))
    return CLibrary(so, stem, model(vessel).dof, precision)


def _module(path: Path, label: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(label, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _backends(py: ModuleType, libs: dict[str, CLibrary]) -> list[Backend]:
    return [
        Backend("Python, one point", "double", py=py),
        Backend("Python, batch", "double", py=py, batch=True),
        *(Backend(f"C {p}", p, lib=libs[p]) for p in PRECISIONS),
    ]


@pytest.fixture(scope="module")
def shipped(tmp_path_factory) -> dict[str, list[Backend]]:
    """The committed generated code of CRAFT: every backend of the laws."""
    require_tool("gcc")
    tmp = tmp_path_factory.mktemp("integral_c")
    return {v: _backends(python_module(v), {p: _c_library(GENERATED / v / "c", v, p, tmp) for p in PRECISIONS}) for v in CRAFT}


# ------------------------------------------------------------------ the checks (each returns what failed)


def check_against_derivation(vessel: str, backends: list[Backend]) -> list[str]:
    """Fresh points: every backend within the accuracy criterion of the derivation's NumPy evaluation (double;
    its own roundoff is far below the criterion), per law."""
    m, bad = model(vessel), []
    points = _points(vessel)
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        ref = _derivation(m, frame, spec, points)
        for b in backends:
            ratio = error_ratio(b(spec, points), ref, b.precision)
            if not ratio <= 1.0:
                bad.append(f"{b.label} {spec.name}: {ratio:.3g} x the tolerance against the derivation")
    return bad


def check_against_vectors(vessel: str, backends: list[Backend]) -> list[str]:
    """The emitted cases of test_vectors.json (40-digit reference): every backend within the criterion."""
    bad = []
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        points, ref = vector_cases(vessel, spec.name)
        for b in backends:
            ratio = error_ratio(b(spec, points), ref, b.precision)
            if not ratio <= 1.0:
                bad.append(f"{b.label} {spec.name}: {ratio:.3g} x the tolerance against the 40-digit vectors")
    return bad


def check_ki_zero(vessel: str, backends: list[Backend], plain: list[Backend]) -> list[str]:
    """With Ki = 0, tau of the law equals the generated plain law (tau_body, tau_inertial) to KI_ZERO_ULPS units of
    roundoff of the output scale, in every backend (``plain``: the same backends of the shipped code)."""
    bad = []
    n = model(vessel).dof
    points = [{**p, "Ki": [0.0] * (n * n)} for p in _points(vessel)]
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        plain_spec = _spec(specs(vessel), f"tau_{frame}")
        for b, p in zip(backends, plain):
            tau = b(spec, points)[:, :n]
            ref = p(plain_spec, points)
            err = float(np.max(np.abs(tau - ref)))
            if not err <= KI_ZERO_ULPS * EPS[b.precision] * float(np.max(np.abs(ref))):
                bad.append(f"{b.label} {spec.name} at Ki = 0: differs from tau_{frame} by {err:.3g}")
    return bad


def _ssa(x: np.ndarray) -> np.ndarray:
    return x - 2 * np.pi * np.floor((x + np.pi) / (2 * np.pi))


def check_z_dot(vessel: str, backends: list[Backend]) -> list[str]:
    """z_dot = J(eta) nu - eta_d_dot + Lambda eta~ (angles of eta~ wrapped), J from the shipped generated Python,
    within the criterion of the largest term."""
    n, bad = model(vessel).dof, []
    py = python_module(vessel)
    points = _points(vessel)
    angle = np.array(ANGLE_MASK[n])
    expect = []
    for p in points:
        eta, nu = np.array(p["eta"]), np.array(p["nu"])
        e = np.array(p["eta"]) - np.array(p["eta_d"])
        e[angle] = _ssa(e[angle])
        Lam = np.array(p["Lambda"]).reshape(n, n)
        expect.append(py.J(eta) @ nu - np.array(p["eta_d_dot"]) + Lam @ e)
    expect = np.array(expect)
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        for b in backends:
            ratio = error_ratio(b(spec, points)[:, n:], expect, b.precision)
            if not ratio <= 1.0:
                bad.append(f"{b.label} {spec.name}: z_dot {ratio:.3g} x the tolerance from J nu - eta_d_dot + Lambda eta~")
    return bad


# ------------------------------------------------------------------ the shipped code


@pytest.mark.parametrize("vessel", CRAFT)
def test_integral_laws_match_the_derivation_and_the_vectors(shipped, vessel):
    bad = check_against_derivation(vessel, shipped[vessel]) + check_against_vectors(vessel, shipped[vessel])
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("vessel", CRAFT)
def test_integral_laws_with_ki_zero_are_the_plain_laws(shipped, vessel):
    m = model(vessel)
    n = m.dof
    _, Ki = integral_symbols(n)
    for frame in FRAMES:  # the derivation: exactly, as expressions
        law = integral_controllers(m)[frame]
        assert sp.Matrix(law.output[:n, :]).xreplace({k: 0 for k in Ki}) == m.functions[f"tau_{frame}"].output
        assert law.output.has(*Ki)
    bad = check_ki_zero(vessel, shipped[vessel], shipped[vessel])
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("vessel", CRAFT)
def test_integral_z_dot_is_the_passive_output(shipped, vessel):
    bad = check_z_dot(vessel, shipped[vessel])
    assert not bad, "\n".join(bad)


def _call(lib: CLibrary, spec: FunctionSpec, args: list[tuple[str, np.ndarray | None]], out: list[bool] | None = None) -> tuple[int, np.ndarray]:
    return lib.call(spec.name, args, spec.output_sizes, out=True if out is None else out)


@pytest.mark.parametrize("vessel", CRAFT)
@pytest.mark.parametrize("precision", PRECISIONS)
def test_integral_error_codes(shipped, vessel, precision):
    """NaN or inf in z or Ki: ERR_NONFINITE, both outputs zeroed; a NULL z_dot or tau: ERR_NULL, the other zeroed; a
    NULL z: ERR_NULL; pitch at 90 deg (6 DOF): ERR_SINGULAR, both zeroed; a huge eta_d_ddot: ERR_RANGE, both zeroed."""
    lib = next(b.lib for b in shipped[vessel] if b.lib is not None and b.precision == precision)
    n = model(vessel).dof
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        point = _points(vessel)[0]
        good = [(i.name, np.array(point[i.name])) for i in spec.inputs]
        at = {name: k for k, (name, _) in enumerate(good)}
        rc, out = _call(lib, spec, good)
        assert rc == 0 and np.all(np.isfinite(out)) and np.any(out[n:])
        for name, bad in (("z", math.nan), ("z", math.inf), ("Ki", -math.inf), ("Ki", math.nan)):
            args = list(good)
            value = args[at[name]][1].copy()
            value[-1] = bad
            args[at[name]] = (name, value)
            rc, out = _call(lib, spec, args)
            assert rc == ERR_NONFINITE and not out.any(), f"{spec.name}: {bad} in {name}: {rc}"
        for k, o in enumerate(spec.outputs):  # one output NULL: the other is zeroed
            rc, out = _call(lib, spec, good, [j != k for j in range(2)])
            other = np.delete(out, np.arange(o.offset, o.offset + o.size))
            assert rc == ERR_NULL and not other.any(), f"{spec.name}: NULL {o.name}: {rc}"
        args = list(good)
        args[at["z"]] = ("z", None)
        rc, out = _call(lib, spec, args)
        assert rc == ERR_NULL and not out.any()
        if n == 6:
            eta = good[0][1].copy()
            eta[4] = math.pi / 2
            rc, out = _call(lib, spec, [("eta", eta), *good[1:]])
            assert rc == ERR_SINGULAR and not out.any(), rc
        big = 1e308 if precision == "double" else 3e38
        args = list(good)
        args[at["eta_d_ddot"]] = ("eta_d_ddot", np.full(n, big))
        rc, out = _call(lib, spec, args)
        assert rc == ERR_RANGE and not out.any(), rc


@pytest.mark.parametrize("vessel", CRAFT)
def test_integral_python_raises_like_the_other_functions(vessel):
    py = python_module(vessel)
    n = model(vessel).dof
    for frame in FRAMES:
        spec = _spec(specs(vessel), _name(frame))
        f = getattr(py, spec.name)
        args = _args(spec, _points(vessel)[0])
        at = {i.name: k for k, i in enumerate(spec.inputs)}
        for path in ("point", "batch"):
            bad = [a.copy() for a in args]
            bad[at["z"]][0] = math.nan
            call = bad if path == "point" else [a[np.newaxis] for a in bad]
            with pytest.raises(ValueError, match="z has NaN or infinite"):
                f(*call)
            if n == 6:
                bad = [a.copy() for a in args]
                bad[0][4] = math.pi / 2
                with pytest.raises(ValueError, match="singular pitch"):
                    f(*(bad if path == "point" else [a[np.newaxis] for a in bad]))
        with pytest.raises(ValueError, match="shape"):
            f(*args[: at["z"]], np.zeros(n + 1), *args[at["z"] + 1 :])


# ------------------------------------------------------------------ planted defects


def _planted(m: Model, frame: str, defect: str) -> Model:
    """``m`` with one wrong integral law: the sign of Ki flipped, the sign of Lambda eta~ in z_dot flipped, or a force
    J^T Pi eta~ / 50 added that does not depend on Ki (so the law at Ki = 0 is not the plain law)."""
    n = m.dof
    fn = m.functions[_name(frame)]
    s = controller_symbols(n)
    e = fn.steps[0][0]  # eta~ (the first step of both laws)
    J = m.functions["J"].output
    out = fn.output
    if defect == "Ki sign":
        _, Ki = integral_symbols(n)
        out = out.xreplace({k: -k for k in Ki})
    elif defect == "z_dot sign":
        out = sp.Matrix.vstack(out[:n, :], out[n:, :] - 2 * s.Lambda * e)
    else:
        out = sp.Matrix.vstack(out[:n, :] + sp.Rational(1, 50) * J.T * s.Pi * e, out[n:, :])
    return dataclasses.replace(m, functions={**m.functions, fn.name: dataclasses.replace(fn, output=out)})


CHECKS: dict[str, Callable[[str, list[Backend], list[Backend]], list[str]]] = {
    "Ki sign": lambda v, b, _: check_against_derivation(v, b),
    "z_dot sign": lambda v, b, _: check_z_dot(v, b),
    "Ki-free term": lambda v, b, plain: check_ki_zero(v, b, plain),
}


@pytest.mark.parametrize("defect", sorted(CHECKS))
def test_integral_checks_catch_a_planted_defect(shipped, defect, tmp_path):
    """Code generated (every backend) from a wrong law of one frame: the check of that defect reports each backend."""
    require_tool("gcc")
    vessel, frame = "open_frame_uuv", "body"
    wrong = _planted(model(vessel), frame, defect)
    files = generate_files(wrong)
    for path, content in files.items():
        if path.startswith(("c/", "python/")):
            target = tmp_path / path
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(content if isinstance(content, bytes) else content.encode())
    py = _module(tmp_path / "python" / f"{vessel}.py", f"planted_{vessel}")
    backends = _backends(py, {p: _c_library(tmp_path / "c", vessel, p, tmp_path) for p in PRECISIONS})
    assert [s.name for s in function_specs(wrong)] == [s.name for s in specs(vessel)]
    bad = CHECKS[defect](vessel, backends, shipped[vessel])
    assert {line.split(" tau_")[0] for line in bad} == {b.label for b in backends}, bad
    assert all(f"tau_{frame}_integral" in line for line in bad), bad
