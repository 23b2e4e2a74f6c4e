"""Configurations of the C99 backend: one per floating-point type."""

from __future__ import annotations

from dataclasses import dataclass

from ...spec import SINGULAR_COS_THRESHOLD


@dataclass(frozen=True)
class CConfig:
    """How one C flavour spells its scalars: type, literal suffix, libm names, significand bits."""

    key: str  # "double" or "float"
    scalar: str
    suffix: str  # literal suffix
    mantissa_bits: int
    file_suffix: str  # appended to the vessel name in file names and the C prefix
    functions: dict[str, str]
    sqrt: str
    pow: str
    fabs: str
    cos: str

    @property
    def threshold(self) -> float:
        return SINGULAR_COS_THRESHOLD[self.key]


DOUBLE = CConfig(
    key="double",
    scalar="double",
    suffix="",
    mantissa_bits=53,
    file_suffix="",
    functions={"sin": "sin", "cos": "cos", "tan": "tan", "Abs": "fabs", "floor": "floor", "exp": "exp"},
    sqrt="sqrt",
    pow="pow",
    fabs="fabs",
    cos="cos",
)

FLOAT = CConfig(
    key="float",
    scalar="float",
    suffix="f",
    mantissa_bits=24,
    file_suffix="_f32",
    functions={"sin": "sinf", "cos": "cosf", "tan": "tanf", "Abs": "fabsf", "floor": "floorf", "exp": "expf"},
    sqrt="sqrtf",
    pow="powf",
    fabs="fabsf",
    cos="cosf",
)

#: The libm functions a float object may call (anything else is a double-precision leak).
FLOAT_LIBM = frozenset({"sinf", "cosf", "tanf", "fabsf", "floorf", "expf", "sqrtf", "powf"})


def stems(name: str, precision: str) -> tuple[str, str]:
    """File stems of craft ``name``'s C in one precision ("double" or "float"): (lean, analysis).

    ``<name>`` and ``<name>_analysis`` (double), ``<name>_f32`` and ``<name>_analysis_f32`` (float); each stem
    has a ``.h`` and a ``.c``. The analysis header includes the lean one.
    """
    suffix = {DOUBLE.key: DOUBLE.file_suffix, FLOAT.key: FLOAT.file_suffix}[precision]
    return f"{name}{suffix}", f"{name}_analysis{suffix}"
