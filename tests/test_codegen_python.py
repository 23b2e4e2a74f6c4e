"""The generated NumPy modules against the high-precision reference on both paths (one point, a batch),
batching, default gains, errors, and the pip-installable package."""

from __future__ import annotations

import inspect
import json
import shutil
import subprocess
import sys

import numpy as np
import pytest
from marine_ph.codegen.context import GENERATOR_VERSION
from marine_ph.codegen.verify import error_ratio

from tests.test_codegen_support import GENERATED, VESSELS, all_cases, args_for, flat, python_module, run, specs, vector_cases

FUNCTION_IDS = [(v, s.name) for v in VESSELS for s in specs(v)]


def _spec(vessel: str, fn: str):
    return next(s for s in specs(vessel) if s.name == fn)


def _batch(spec, points: list[dict[str, list[float]]]) -> list[np.ndarray]:
    """The points as one batch: every argument with a batch axis first (gains too)."""
    per_point = [args_for(spec, p) for p in points]
    return [np.stack([a[k] for a in per_point]) for k in range(len(spec.inputs))]


@pytest.mark.parametrize("path", ["point", "batch"])
@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
def test_python_matches_reference(vessel, fn, path):
    """Each point called alone (the scalar path) and all points as one batch (the NumPy path)."""
    py, spec = python_module(vessel), _spec(vessel, fn)
    f = getattr(py, fn)
    for label, points, ref in all_cases(vessel, fn):
        if path == "point" or not spec.inputs:
            got = np.array([flat(f(*args_for(spec, p))) for p in points])
        else:
            got = flat(f(*_batch(spec, points)), len(points))
        ratio = error_ratio(got, ref, "double")
        assert ratio <= 1.0, f"{vessel}.{fn} ({path}) at the {label} points: error {ratio:.3g} x tolerance"


@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
def test_python_batch_agrees_with_single_calls(vessel, fn):
    """A batch (NumPy path) and the same points called one by one (scalar path): the same shapes and types, values
    within the accuracy criterion of each other (both are printed from one program; libm and NumPy may differ in
    the last bit of sin and cos)."""
    py, spec = python_module(vessel), _spec(vessel, fn)
    if not spec.inputs:
        assert py.mass_matrix().shape == spec.shape
        return
    f = getattr(py, fn)
    points, _ = all_cases(vessel, fn)[0][1:]
    singles = [f(*args_for(spec, p)) for p in points]
    batch_args = _batch(spec, points)
    batch = f(*batch_args)
    if len(spec.outputs) == 1:
        assert all(type(x) is np.float64 if spec.shape == () else (type(x) is np.ndarray and x.dtype == np.float64 and x.shape == spec.shape) for x in singles)
        assert batch.shape == (len(points), *spec.shape)
    else:  # a tuple of arrays, one per output, each contiguous
        for result, lead in [(x, ()) for x in singles] + [(batch, (len(points),))]:
            assert type(result) is tuple and len(result) == len(spec.outputs)
            for x, o in zip(result, spec.outputs):
                assert type(x) is np.ndarray and x.dtype == np.float64 and x.shape == (*lead, *o.shape) and x.flags.c_contiguous
    singles = np.array([flat(x) for x in singles])
    assert error_ratio(flat(batch, len(points)), singles, "double") <= 1.0
    if spec.has_gains:  # one gain set shared by the batch
        nv = len(spec.vector_inputs)
        shared = batch_args[:nv] + [a[0] for a in batch_args[nv:]]
        expect = np.array([flat(f(*[a[i] for a in batch_args[:nv]], *[a[0] for a in batch_args[nv:]])) for i in range(len(points))])
        assert error_ratio(flat(f(*shared), len(points)), expect, "double") <= 1.0


@pytest.mark.parametrize("vessel", VESSELS)
def test_single_points_take_the_scalar_path(vessel, monkeypatch):
    """With the NumPy path's argument preparation disabled, one point still computes and a batch fails: the
    single-point call never builds the (1, n) arrays."""
    py = python_module(vessel)
    spec = _spec(vessel, "tau_inertial")
    point = vector_cases(vessel, "tau_inertial")[0][0]
    expect = py.tau_inertial(*args_for(spec, point))

    def disabled(*args):
        raise AssertionError("the batch path ran")

    monkeypatch.setattr(py, "_prepare", disabled)
    np.testing.assert_array_equal(py.tau_inertial(*args_for(spec, point)), expect)
    np.testing.assert_array_equal(py.tau_inertial(*[a.tolist() for a in args_for(spec, point)]), expect)  # lists are points too
    with pytest.raises(AssertionError, match="batch path ran"):
        py.tau_inertial(*_batch(spec, [point]))


@pytest.mark.parametrize("error", [OverflowError, ZeroDivisionError, ValueError])
@pytest.mark.parametrize("vessel", ["open_frame_uuv", "rexrov"])
def test_math_errors_on_one_point_fall_back_to_the_batch_path(vessel, error, monkeypatch):
    """math raises where NumPy returns inf or NaN (overflow in exp or pow, division by zero, a domain error): the
    scalar path then hands the point to the batch path. With a math module whose cos raises, one point still gives
    the batch path's result (the shipped craft never make math raise: no exp, sqrt or pow, the pitch checked first)."""
    import math

    py = python_module(vessel)
    spec = _spec(vessel, "tau_inertial")
    args = args_for(spec, vector_cases(vessel, "tau_inertial")[0][0])
    expect = py.tau_inertial(*[a[np.newaxis] for a in args])[0]

    class RaisingMath:
        def __getattr__(self, name):
            return getattr(math, name)

        @staticmethod
        def cos(x):
            raise error("math error")

    monkeypatch.setattr(py, "math", RaisingMath())
    np.testing.assert_array_equal(py.tau_inertial(*args), expect)


@pytest.mark.parametrize("vessel", VESSELS)
def test_gains_default_to_the_vessel_file(vessel):
    """Lambda, Pi, Kd (and Ki of the laws with integral action) are optional keyword arguments (None: DEFAULT_GAINS);
    positional gains work as before."""
    py = python_module(vessel)
    assert list(py.DEFAULT_GAINS) == ["Lambda", "Pi", "Kd", "Ki"]
    for fn in ("tau_body", "tau_inertial", "tau_body_integral", "tau_inertial_integral"):
        f, spec = getattr(py, fn), _spec(vessel, fn)
        names = [i.name for i in spec.gain_inputs]
        defaults = [py.DEFAULT_GAINS[k] for k in names]
        nv = len(spec.vector_inputs)
        params = inspect.signature(f).parameters
        assert list(params) == [i.name for i in spec.inputs]
        assert [params[k].default for k in names] == [None] * len(names)
        assert all(params[i.name].default is inspect.Parameter.empty for i in spec.vector_inputs)
        points = vector_cases(vessel, fn)[0]
        for point in points:
            args = args_for(spec, point)
            vec, gains = args[:nv], args[nv:]
            assert not any(np.array_equal(g, d) for g, d in zip(gains, defaults)), "a case's gain is the default: nothing is tested"
            with_defaults = flat(f(*vec, *defaults))
            np.testing.assert_array_equal(flat(f(*vec)), with_defaults)
            np.testing.assert_array_equal(flat(f(*vec, *[None] * len(names))), with_defaults)
            np.testing.assert_array_equal(flat(f(*vec, **dict(zip(names, gains)))), flat(f(*vec, *gains)))
            for k, name in enumerate(names):  # one gain given by keyword, the others default
                mixed = [gains[j] if j == k else defaults[j] for j in range(len(names))]
                np.testing.assert_array_equal(flat(f(*vec, **{name: gains[k]})), flat(f(*vec, *mixed)))
            np.testing.assert_array_equal(flat(f(*vec, gains[0])), flat(f(*vec, gains[0], *defaults[1:])))
        batch = _batch(spec, points)[:nv]
        np.testing.assert_array_equal(flat(f(*batch), len(points)), flat(f(*batch, *defaults), len(points)))


@pytest.mark.parametrize("vessel", VESSELS)
def test_single_point_and_batch_fail_alike(vessel):
    """Huge finite inputs (1e300 in every vector element, the gains as emitted) for every function: one point
    raises exactly the ValueError that the same point as a batch of one raises, or both return the same values.
    Where math raises (overflow, domain) and NumPy gives inf or NaN, the scalar path must not leak math's error."""
    py = python_module(vessel)
    for spec in specs(vessel):
        if not spec.inputs:
            continue
        f = getattr(py, spec.name)
        point = vector_cases(vessel, spec.name)[0][0]
        for scale in (1e300, -1e300, 1e154):
            args = [a if i.is_gain else np.full(i.shape, scale) for i, a in zip(spec.inputs, args_for(spec, point))]
            outcomes = []
            for call in (args, [a[np.newaxis] for a in args]):
                with np.errstate(all="ignore"):
                    try:
                        outcomes.append(("ok", np.asarray(f(*call)).reshape(-1)))
                    except ValueError as exc:
                        outcomes.append(("raised", str(exc)))
            (kind_point, point_out), (kind_batch, batch_out) = outcomes
            assert kind_point == kind_batch, f"{spec.name} at {scale:g}: one point {kind_point} ({point_out}), a batch {kind_batch} ({batch_out})"
            if kind_point == "raised":
                assert point_out == batch_out
            else:
                assert error_ratio(point_out, batch_out, "double") <= 1.0


@pytest.mark.parametrize("vessel", VESSELS)
def test_python_errors(vessel):
    py = python_module(vessel)
    for spec in specs(vessel):
        if not spec.inputs:
            continue
        fn = getattr(py, spec.name)
        base = [np.zeros(i.shape) + (np.eye(i.shape[0]) if i.is_gain else 0.0) for i in spec.inputs]
        fn(*base)  # finite, theta = 0: fine
        for k in range(len(spec.inputs)):
            for bad in (np.nan, np.inf, -np.inf):
                args = [a.copy() for a in base]
                args[k].flat[-1] = bad
                with pytest.raises(ValueError, match="NaN or infinite"):
                    fn(*args)
            args = [a.copy() for a in base]
            args[k] = np.zeros(spec.inputs[k].size + 1)
            with pytest.raises(ValueError, match="shape"):
                fn(*args)
        if spec.chart:
            for theta in (np.pi / 2, -np.pi / 2, np.arccos(1e-7)):
                args = [a.copy() for a in base]
                args[0][4] = theta
                with pytest.raises(ValueError, match="singular pitch"):
                    fn(*args)
            args = [a.copy() for a in base]
            args[0][4] = np.arccos(1e-5)  # above the threshold 1e-6: fine
            assert np.all(np.isfinite(fn(*args)))
            # one singular point in a batch fails the batch
            batch = [np.stack([a, a]) for a in base]
            batch[0][1, 4] = np.pi / 2
            with pytest.raises(ValueError, match="singular pitch"):
                fn(*batch)
    # mismatched batch lengths
    with pytest.raises(ValueError, match="different lengths"):
        py.M_eta_dot(np.zeros((3, py.DOF)), np.zeros((4, py.DOF)))


def test_python_module_depends_on_numpy_only():
    """Imports: numpy and the standard library's math and typing (the reference filter's NamedTuple state); no public
    function loops in Python over points (reference_step, one filter state, loops over the DOFs; allocate, an active-set
    solution per point, loops over the points)."""
    import ast

    for vessel in VESSELS:
        tree = ast.parse((python_module(vessel).__file__ and open(python_module(vessel).__file__).read()) or "")
        imported = {a.name.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names}
        imported |= {node.module.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
        assert imported == {"math", "numpy", "typing"}, imported
        loops = [node for node in ast.walk(tree) if isinstance(node, ast.For | ast.While) and _in_public_function(tree, node)]
        assert not loops, "a public function loops in Python"


INSTALLED = """
import importlib.metadata, json, sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import open_frame_uuv as m
args = [np.array(a) for a in json.loads(sys.argv[2])]
dist = importlib.metadata.distribution("marine-ph-open-frame-uuv")
print(json.dumps({"file": m.__file__, "version": dist.version, "requires": dist.requires, "tau": m.tau_body(*args).tolist(),
                  "tau_default_gains": m.tau_body(*args[:5]).tolist()}))
"""


def test_generated_package_installs_and_imports(tmp_path):
    """pip installs generated/open_frame_uuv/python (a copy: pip builds in place) into a target folder; a fresh
    interpreter imports ``open_frame_uuv`` from there, and its tau_body equals the module loaded by path."""
    vessel = "open_frame_uuv"
    source, target = tmp_path / "source", tmp_path / "target"
    shutil.copytree(GENERATED / vessel / "python", source)
    assert sorted(p.name for p in source.iterdir()) == ["open_frame_uuv.py", "pyproject.toml"]
    run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "--no-index", "--quiet", "--target", str(target), str(source)])
    spec = _spec(vessel, "tau_body")
    point = vector_cases(vessel, "tau_body")[0][0]
    args = args_for(spec, point)
    proc = subprocess.run(
        [sys.executable, "-I", "-c", INSTALLED, str(target), json.dumps([a.tolist() for a in args])], cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    got = json.loads(proc.stdout)
    assert got["file"] == str(target / "open_frame_uuv.py")
    assert got["version"] == GENERATOR_VERSION and got["requires"] == ["numpy"]
    by_path = python_module(vessel)
    np.testing.assert_array_equal(np.array(got["tau"]), by_path.tau_body(*args))
    np.testing.assert_array_equal(np.array(got["tau_default_gains"]), by_path.tau_body(*args[:5]))


def _in_public_function(tree, target) -> bool:
    import ast

    for fn in tree.body:
        # reference_step advances one filter state (not a batch) and runs over the n DOFs, a loop of at most 6;
        # allocate solves an active-set problem per point (each point has its own active set; docs/allocation.md)
        if not isinstance(fn, ast.FunctionDef) or fn.name in ("reference_step", "allocate"):
            continue
        if not fn.name.startswith("_") and any(n is target for n in ast.walk(fn)):
            return True
    return False
