"""The double-word block of the functions of (eta, p) and (eta, p_b) (codegen/extended.py; docs/codegen.md,
"Extended precision"): the named forms it relies on, its recognition in the derived functions, and the accuracy
of its routines as generated (C double and float, NumPy) against 60-digit mpmath.

The routines are static functions of the generated files: a small C driver includes the generated analysis
source of a craft and calls them directly. Each accuracy check has a planted defect (one Taylor coefficient off by
one unit in the last place, a rotation by the wrong sign) that makes it fail.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import math
import re
import subprocess
from pathlib import Path

import mpmath
import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.backends.c.config import stems
from marine_ph.codegen.extended import block, jt_p, reduction_bound
from marine_ph.codegen.spec import function_specs
from marine_ph.derivations import body
from marine_ph.derivations.function import Function

from .conftest import ROOT, model, require_tool
from .test_codegen_support import C_FLAGS

GENERATED = ROOT / "generated"
#: The functions whose first steps are p_b = J^T p, nu = M^-1 p_b (rotation) or nu = M^-1 p_b.
ROTATION = {"L", "E", "S_H", "D_H", "H_inertial", "f_inertial"}
SOLVE = {"H_body", "f_body"}


# ---------------------------------------------------------------- the derivation's named forms


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_named_body_forms_equal_the_gradient_forms(name: str) -> None:
    """H = p_b^T nu / 2 + P and f_body over nu equal eq. pH-body's p_b^T M^-1 p_b / 2 + P and its gradient form
    once nu = M^-1 p_b is substituted (exact rational arithmetic: the difference expands to 0)."""
    m = model(name)
    fn = m.functions
    nu_of = dict(zip(m.kin.nu, m.M.inv() * m.p_b))
    H_ref = body.hamiltonian_body(m.M.inv(), m.p_b, fn["potential"].output[0, 0])
    assert sp.expand(fn["H_body"].output[0, 0].xreplace(nu_of) - H_ref) == 0
    named = fn["f_body"].output.xreplace(nu_of)
    J2 = fn["f_body"].output  # the structure: J nu on top
    assert J2.shape == (2 * m.dof, 1)
    C = fn["coriolis"].output.xreplace(nu_of)
    D = fn["damping"].output.xreplace(nu_of)
    ref = body.vector_field_body(fn["J"].output, m.kin.eta, m.p_b, H_ref, C + D, sp.Matrix(m.tau))
    diff = (named - ref).applyfunc(sp.expand)
    assert all(d == 0 for d in diff)
    # the check can fail: one sign of the named form changed
    wrong = body.vector_field_body_named(fn["J"].output, sp.zeros(m.dof, 1), sp.Matrix(m.kin.nu), -(C + D), sp.Matrix(m.tau))
    assert any(sp.expand(d) != 0 for d in (wrong.xreplace(nu_of) - ref))


# ---------------------------------------------------------------- recognition


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_block_is_recognised_in_exactly_the_functions_of_p(name: str) -> None:
    found = {s.name: block(s) for s in function_specs(model(name))}
    assert {k for k, b in found.items() if b is not None and b.rotation} == ROTATION
    assert {k for k, b in found.items() if b is not None and not b.rotation} == SOLVE
    b = found["L"]
    assert b is not None and b.M_inv == model(name).M.inv()


def test_block_refuses_a_rotation_that_is_not_J_transpose() -> None:
    """A derivation whose step p_b = J^T p differs from codegen.extended.jt_p (here: R instead of R^T) is refused."""
    spec = next(s for s in function_specs(model("rexrov")) if s.name == "L")
    fn = spec.function
    (pb, exprs), *rest = fn.steps
    eta = dict(fn.inputs)["eta"]
    p = dict(fn.inputs)["p"]
    swapped = sp.Matrix(jt_p(6, tuple(eta.subs(eta[5], -eta[5])), tuple(p)))
    bad = Function(fn.name, fn.inputs, ((pb, swapped), *rest), fn.output, fn.equation, fn.doc)
    with pytest.raises(ValueError, match="is not the rotation"):
        block(dataclasses.replace(spec, function=bad))


# ---------------------------------------------------------------- accuracy of the routines

#: Angles: the test vectors' range, near multiples of pi/2 (where r is nearly 0 and the quadrant changes),
#: tiny, negative, up to the reduction bound (float and double), and above it.
ANGLES = sorted(
    {0.0, 1e-30, -1e-8, 0.3, -2.4, 3.1, 7.5, -100.25}
    | {float(k * np.pi / 2 + d) for k in (-7, -3, -1, 1, 2, 5, 12, 401) for d in (0.0, 1e-9, -3e-7, 0.785)}
    | {6400.5, -6431.75, 7000.25, -1.0e5, 2.5e6}
)

DRIVER = r"""
#include <stdio.h>
#include "{src}"
int main(void)
{{
    {T} eta[6];
    {T} p[6];
    {T} pb[6];
    {T} nu[6];
    int i;
    double xin;
    while (scanf("%lf", &xin) == 1) {{
        {T} s[2];
        {T} c[2];
        {H}_dw_sincos_(({T})xin, s, c);
        printf("%.17g %.17g %.17g %.17g\n", (double)s[0], (double)s[1], (double)c[0], (double)c[1]);
        if (xin == 99.0) {{
            break;
        }}
    }}
    for (i = 0; i < 6; ++i) {{
        eta[i] = ({T})(0.7 * i - 1.3);
        p[i] = ({T})(100.0 * (i + 1) * (i % 2 ? -1 : 1));
    }}
    {H}_dw_jt_minv_(eta, p, pb, nu);
    for (i = 0; i < 6; ++i) {{
        printf("%.17g 0 %.17g\n", (double)pb[i], (double)nu[i]);
    }}
    return 0;
}}
"""


def _driver(tmp: Path, vessel: str, precision: str, edit=None) -> list[list[float]]:
    """Compile the driver around the generated analysis source of ``vessel`` (optionally edited) and run it."""
    gcc = require_tool("gcc")
    stem = stems(vessel, precision)[1]
    src = (GENERATED / vessel / "c" / f"{stem}.c").read_text()
    if edit is not None:
        src = edit(src)
    for path in (GENERATED / vessel / "c").glob("*.h"):
        (tmp / path.name).write_text(path.read_text())
    (tmp / f"{stem}.c").write_text(src)
    T = "double" if precision == "double" else "float"
    text = DRIVER.format(src=f"{stem}.c", T=T, H=stem)
    (tmp / "driver.c").write_text(text)
    flags = [f for f in C_FLAGS if f not in ("-Wconversion", "-Wdouble-promotion", "-Werror")]
    subprocess.run([gcc, *flags, "-O2", "-o", str(tmp / "driver"), str(tmp / "driver.c"), "-lm"], check=True, capture_output=True, text=True)
    stdin = "\n".join(repr(a) for a in ANGLES) + "\n99.0\n"
    out = subprocess.run([str(tmp / "driver")], input=stdin, capture_output=True, text=True, check=True).stdout
    return [[float(v) for v in line.split()] for line in out.splitlines()]


def _sincos_errors(rows: list[list[float]], precision: str) -> tuple[float, float]:
    """Largest |(hi + lo) - exact| of sin and cos, over the angles within the reduction bound and over those above."""
    bound = reduction_bound(53 if precision == "double" else 24)
    inside = above = 0.0
    with mpmath.workdps(60):
        for x, (sh, sl, ch, cl) in zip([*ANGLES, 99.0], rows):
            xv = mpmath.mpf(float(np.float32(x))) if precision == "float" else mpmath.mpf(x)
            err = max(abs(mpmath.mpf(sh) + mpmath.mpf(sl) - mpmath.sin(xv)), abs(mpmath.mpf(ch) + mpmath.mpf(cl) - mpmath.cos(xv)))
            if abs(x) <= bound:
                inside = max(inside, float(err))
            else:
                above = max(above, float(err))
    return inside, above


#: Bounds on the absolute error of hi + lo: about 2^-100 (double) and 2^-44 (float), a few units of the
#: double-word precision; above the reduction bound the working-precision values (a few eps).
SINCOS_BOUND = {"double": 2.0**-98, "float": 2.0**-42}


@pytest.mark.parametrize("precision", ["double", "float"])
def test_c_double_word_sincos_and_rotation(precision: str, tmp_path: Path) -> None:
    rows = _driver(tmp_path, "rexrov", precision)
    n_angles = len(ANGLES) + 1
    inside, above = _sincos_errors(rows[:n_angles], precision)
    assert inside <= SINCOS_BOUND[precision], inside
    assert above <= (4e-16 if precision == "double" else 2.4e-7), above
    # p_b = J^T p and nu = M^-1 p_b at one point against 60 digits
    m = model("rexrov")
    with mpmath.workdps(60):
        eta = [mpmath.mpf(float(np.float32(0.7 * i - 1.3))) if precision == "float" else mpmath.mpf(0.7 * i - 1.3) for i in range(6)]
        p = [mpmath.mpf(100.0 * (i + 1) * (-1 if i % 2 else 1)) for i in range(6)]
        exact_pb = sp.lambdify([*m.kin.eta, *m.p], list(m.kin.J.T * sp.Matrix(m.p)), modules="mpmath")(*eta, *p)
        Minv = [[mpmath.mpf(sp.Rational(v).p) / sp.Rational(v).q for v in row] for row in m.M.inv().tolist()]
        exact_nu = [mpmath.fsum(Minv[i][j] * exact_pb[j] for j in range(6)) for i in range(6)]
        pb_err = max(abs(mpmath.mpf(r[0]) - e) / abs(e) for r, e in zip(rows[n_angles:], exact_pb))
        nu_err = max(abs(mpmath.mpf(r[2]) - e) / abs(e) for r, e in zip(rows[n_angles:], exact_nu))
    rounded_once = 1.2e-16 if precision == "double" else 6.5e-8  # just above half a unit in the last place
    assert float(pb_err) <= rounded_once, float(pb_err)
    assert float(nu_err) <= rounded_once, float(nu_err)


@pytest.mark.parametrize("precision", ["double", "float"])
def test_c_double_word_sincos_catches_a_wrong_coefficient(precision: str, tmp_path: Path) -> None:
    """The planted defect: the r^4 coefficient of the cosine series one unit in the last place off."""

    def edit(src: str) -> str:
        table = src.index("_DW_COS_[")
        m = re.compile(r"\{ ([-0-9.e]+f?), ").search(src, src.index("{", src.index("{", table) + 1) + 1)
        assert m is not None
        value = float(m.group(1).rstrip("f"))
        bumped = np.nextafter(np.float64(value), 1.0) if precision == "double" else np.nextafter(np.float32(value), np.float32(1.0))
        text = repr(float(bumped)) if precision == "double" else str(bumped) + "f"
        return src[: m.start(1)] + text + src[m.end(1) :]

    inside, _ = _sincos_errors(_driver(tmp_path, "rexrov", precision, edit)[: len(ANGLES) + 1], precision)
    assert inside > SINCOS_BOUND[precision], inside


def _python_module(vessel: str):
    spec = importlib.util.spec_from_file_location(f"{vessel}_dw", GENERATED / vessel / "python" / f"{vessel}.py")
    mod = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(mod)
    return mod


def test_numpy_double_word_sincos_and_block_agree_with_c(tmp_path: Path) -> None:
    """The NumPy routines (Veltkamp's split instead of the masking): the same accuracy bound on a batch and on one
    point, and p_b, nu within one unit in the last place of the C double ones."""
    py = _python_module("rexrov")
    x = np.array([*ANGLES, 99.0])
    (sh, sl), (ch, cl) = py._dw_sincos(x, np)
    rows = [list(r) for r in zip(sh, sl, ch, cl)]
    inside, above = _sincos_errors(rows, "double")
    assert inside <= SINCOS_BOUND["double"] and above <= 4e-16, (inside, above)
    point = [[v for pair in py._dw_sincos(float(a), math) for v in pair] for a in x]
    assert _sincos_errors(point, "double")[0] <= SINCOS_BOUND["double"]
    c_rows = _driver(tmp_path, "rexrov", "double")
    eta = [np.array([0.7 * i - 1.3]) for i in range(6)]
    p = [np.array([100.0 * (i + 1) * (-1 if i % 2 else 1)]) for i in range(6)]
    c_pb = np.array([r[0] for r in c_rows[len(x) :]])
    c_nu = np.array([r[2] for r in c_rows[len(x) :]])
    pb, nu = py._dw_block(eta[3:], p)
    pb1, nu1 = py._dw_block_point([float(e[0]) for e in eta[3:]], [float(q[0]) for q in p])
    for got in (np.array([v[0] for v in pb]), np.array(pb1)):
        assert np.all(np.abs(got - c_pb) <= 2.3e-16 * np.abs(c_pb)), (got, c_pb)
    for got in (np.array([v[0] for v in nu]), np.array(nu1)):
        assert np.all(np.abs(got - c_nu) <= 2.3e-16 * np.abs(c_nu)), (got, c_nu)
