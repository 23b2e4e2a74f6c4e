"""The generated NumPy modules against the high-precision reference, batching and errors."""

from __future__ import annotations

import numpy as np
import pytest
from marine_ph.codegen.verify import error_ratio

from tests.test_codegen_support import VESSELS, all_cases, args_for, python_module, specs

FUNCTION_IDS = [(v, s.name) for v in VESSELS for s in specs(v)]


def _spec(vessel: str, fn: str):
    return next(s for s in specs(vessel) if s.name == fn)


@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
def test_python_matches_reference(vessel, fn):
    py, spec = python_module(vessel), _spec(vessel, fn)
    for label, points, ref in all_cases(vessel, fn):
        got = np.array([np.asarray(getattr(py, fn)(*args_for(spec, p)), dtype=float).reshape(-1) for p in points])
        ratio = error_ratio(got, ref, "double")
        assert ratio <= 1.0, f"{vessel}.{fn} at the {label} points: error {ratio:.3g} x tolerance"


@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
def test_python_batch_equals_stacked_single_calls(vessel, fn):
    py, spec = python_module(vessel), _spec(vessel, fn)
    if not spec.inputs:
        assert py.mass_matrix().shape == spec.shape
        return
    points, _ = all_cases(vessel, fn)[0][1:]
    singles = np.array([getattr(py, fn)(*args_for(spec, p)) for p in points])
    batch_args = [np.stack([a[k] for a in [args_for(spec, p) for p in points]]) for k in range(len(spec.inputs))]
    batch = getattr(py, fn)(*batch_args)
    assert batch.shape == (len(points), *spec.shape)
    assert singles.shape == batch.shape
    np.testing.assert_array_equal(batch, singles)
    if spec.has_gains:  # one gain set shared by the batch
        shared = batch_args[:5] + [batch_args[k][0] for k in range(5, 8)]
        expect = np.array([getattr(py, fn)(*[a[i] for a in batch_args[:5]], *[batch_args[k][0] for k in range(5, 8)]) for i in range(len(points))])
        np.testing.assert_array_equal(getattr(py, fn)(*shared), expect)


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
    import ast

    for vessel in VESSELS:
        tree = ast.parse((python_module(vessel).__file__ and open(python_module(vessel).__file__).read()) or "")
        imported = {a.name.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.Import) for a in node.names}
        imported |= {node.module.split(".")[0] for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.module}
        assert imported == {"numpy"}, imported
        loops = [node for node in ast.walk(tree) if isinstance(node, ast.For | ast.While) and _in_public_function(tree, node)]
        assert not loops, "a public function loops in Python"


def _in_public_function(tree, target) -> bool:
    import ast

    for fn in tree.body:
        if isinstance(fn, ast.FunctionDef) and not fn.name.startswith("_") and any(n is target for n in ast.walk(fn)):
            return True
    return False
