"""derivations.differentiation.jacobian gives SymPy's Matrix.jacobian, entry for entry, on the virtual loops of the craft
(plain and with integral action)."""

from __future__ import annotations

import pytest
import sympy as sp
from marine_ph.derivations import certificates, integral
from marine_ph.derivations.differentiation import jacobian

from .conftest import model


@pytest.mark.parametrize("craft", ["open_frame_uuv", "rexrov"])
@pytest.mark.parametrize("frame", ["body", "inertial"])
def test_the_memoised_jacobian_is_sympys(craft: str, frame: str) -> None:
    loop = certificates.virtual_loop(model(craft), frame)
    x = sp.Matrix.vstack(loop.e_v, loop.s_v)
    ours, theirs = jacobian(loop.error_field, x), loop.error_field.jacobian(x)
    assert ours.shape == theirs.shape
    for a, b in zip(ours, theirs):
        assert a == b and sp.srepr(a) == sp.srepr(b)


@pytest.mark.parametrize("craft", ["open_frame_uuv", "rexrov"])
@pytest.mark.parametrize("frame", ["body", "inertial"])
def test_the_memoised_jacobian_is_sympys_with_integral_action(craft: str, frame: str) -> None:
    loop = integral.integral_loop(model(craft), frame)
    x = sp.Matrix.vstack(loop.e_v, loop.s_v, loop.z_v)
    theirs = loop.error_field.jacobian(x)
    assert loop.jacobian.shape == theirs.shape
    for a, b in zip(loop.jacobian, theirs):
        assert a == b and sp.srepr(a) == sp.srepr(b)


def test_other_nodes_are_left_to_sympy() -> None:
    x, y = sp.symbols("x y", real=True)
    f = sp.Function("f")
    field = sp.Matrix([sp.sin(x * y) ** 2 + f(x) * sp.exp(y) + sp.Abs(x) + sp.atan2(y, x), sp.sqrt(x**2 + 1) / (1 + y**3)])
    X = sp.Matrix([x, y])
    assert jacobian(field, X) == field.jacobian(X)
