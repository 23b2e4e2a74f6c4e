"""The saved CasADi Functions against the generated Python and the high-precision reference."""

from __future__ import annotations

import casadi
import numpy as np
import pytest
from marine_ph.codegen.verify import error_ratio

from tests.test_codegen_support import GENERATED, VESSELS, all_cases, args_for, flat, python_module, specs

FUNCTION_IDS = [(v, s.name) for v in VESSELS for s in specs(v)]


@pytest.mark.parametrize(("vessel", "fn"), FUNCTION_IDS)
def test_casadi_matches_python_and_reference(vessel, fn):
    f = casadi.Function.load(str(GENERATED / vessel / "casadi" / f"{fn}.casadi"))
    spec = next(s for s in specs(vessel) if s.name == fn)
    assert f.name() == f"{vessel}_{fn}"
    assert [f.name_in(k) for k in range(f.n_in())] == [i.name for i in spec.inputs]
    assert [f.name_out(k) for k in range(f.n_out())] == [o.name for o in spec.outputs]
    py = python_module(vessel)
    for label, points, ref in all_cases(vessel, fn):
        got, py_out = [], []
        for p in points:
            args = args_for(spec, p)
            got.append(np.concatenate([np.array(x).reshape(-1) for x in f.call(args)]))
            py_out.append(flat(getattr(py, fn)(*args)))
        got = np.array(got)
        assert error_ratio(got, ref, "double") <= 1.0, f"{vessel}.{fn} at the {label} points"
        np.testing.assert_allclose(got, np.array(py_out), rtol=1e-13, atol=1e-13 * float(np.max(np.abs(ref)) or 1.0))


@pytest.mark.parametrize("vessel", VESSELS)
def test_casadi_script_rebuilds_the_saved_functions(vessel, tmp_path):
    import runpy

    ns = runpy.run_path(str(GENERATED / vessel / "casadi" / f"{vessel}_casadi.py"))
    ns["save"](str(tmp_path))
    for spec in specs(vessel):
        saved = (GENERATED / vessel / "casadi" / f"{spec.name}.casadi").read_bytes()
        assert (tmp_path / f"{spec.name}.casadi").read_bytes() == saved, spec.name
