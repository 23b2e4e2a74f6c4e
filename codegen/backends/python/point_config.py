"""Configuration of the NumPy module's single-point path: Python floats and the ``math`` module."""

from __future__ import annotations

#: Python function per SymPy function class. ``math.floor`` returns an int; ``float`` keeps every
#: intermediate a float, so the arithmetic is the batch path's, operation for operation.
FUNCTIONS = {
    "sin": "math.sin",
    "cos": "math.cos",
    "tan": "math.tan",
    "Abs": "abs",
    "floor": "_floor",
    "exp": "math.exp",
}
SQRT = "math.sqrt"
POW = "math.pow"
#: Significand bits of the arithmetic (float64, a Python float).
MANTISSA_BITS = 53
