"""NumPy module printers: element-wise over batches (NumPy), or on one point (Python floats, ``math``); float64 literals."""

from __future__ import annotations

from collections.abc import Mapping
from types import ModuleType

import mpmath
import sympy as sp

from ...printing import ExprPrinter, round_to_bits
from . import config, point_config


def py_literal(value: float) -> str:
    text = repr(float(value))
    if text in ("inf", "-inf", "nan"):
        raise ValueError(f"non-finite constant {text}")
    return text


class PythonSyntaxPrinter(ExprPrinter):
    """Python-syntax printer whose function names and literal precision come from a backend's config module."""

    config: ModuleType = config

    def __init__(self, names: Mapping[sp.Symbol, str]):
        super().__init__(names)
        self.functions = self.config.FUNCTIONS
        self.sqrt_name = self.config.SQRT
        self.pow_name = self.config.POW

    def literal(self, value: mpmath.mpf) -> str:
        return py_literal(round_to_bits(value, self.config.MANTISSA_BITS))


class NumPyPrinter(PythonSyntaxPrinter):
    config = config


class PointPrinter(PythonSyntaxPrinter):
    """The single-point path: the same expressions on Python floats with ``math`` functions."""

    config = point_config
