"""The accuracy criterion of the generated code, shared by the tests, the C test program and the benchmarks.

An output entry ``got`` passes against the high-precision reference ``ref`` when

    |got - ref| <= RTOL * max(|ref|, FLOOR * scale),

where ``scale`` is the function's output scale: the largest |ref| over every entry
and every point of the set being checked. So an entry that is not small next to
the function's typical magnitude must have a relative error below RTOL, and the
others an absolute error below RTOL * FLOOR * scale (about 40 units of roundoff
of the scale in each precision: 1e-14 = 45 eps_double, 2e-6 = 34 eps_float).
docs/codegen.md explains the choice.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

#: The gain inputs, members of the gain structs (codegen.spec.GAIN_NAMES).
GAIN_NAMES = ("Lambda", "Pi", "Kd", "Ki")

RTOL: dict[str, float] = {"double": 1e-12, "float": 1e-5}
FLOOR: dict[str, float] = {"double": 1e-2, "float": 0.2}


def output_scale(ref: np.ndarray) -> float:
    """The function's output scale: max |ref| over all entries and points."""
    r = np.asarray(ref, dtype=np.float64)
    return float(np.max(np.abs(r))) if r.size else 0.0


def error_ratio(got: np.ndarray, ref: np.ndarray, precision: str, scale: float | None = None) -> float:
    """max |got - ref| / tolerance over a set of points (arrays (points, entries) or one point); pass: <= 1.

    ``scale`` defaults to :func:`output_scale` of ``ref``. Non-finite values of ``got`` give inf.
    """
    g = np.asarray(got, dtype=np.float64)
    r = np.asarray(ref, dtype=np.float64)
    if g.shape != r.shape:
        raise ValueError(f"shape {g.shape} != {r.shape}")
    if not np.all(np.isfinite(g)):
        return float("inf")
    s = output_scale(r) if scale is None else scale
    tol = RTOL[precision] * np.maximum(np.abs(r), FLOOR[precision] * s)
    err = np.abs(g - r)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(tol > 0, err / np.where(tol > 0, tol, 1.0), np.where(err > 0, np.inf, 0.0))
    return float(np.max(ratio)) if ratio.size else 0.0


# ---------------------------------------------------------------- calling the generated C from Python


class CLibrary:
    """The generated C of one craft and precision, compiled as a shared object and called through ctypes."""

    def __init__(self, path: str, prefix: str, dof: int, precision: str):
        import ctypes

        self._ct = ctypes
        self.lib = ctypes.CDLL(path)
        self.prefix = prefix
        self.dof = dof
        self.precision = precision
        self.scalar = ctypes.c_double if precision == "double" else ctypes.c_float
        self.dtype = np.float64 if precision == "double" else np.float32
        nn = dof * dof

        class Gains(ctypes.Structure):
            _fields_ = [("Lambda", self.scalar * nn), ("Pi", self.scalar * nn), ("Kd", self.scalar * nn)]

        class IntegralGains(ctypes.Structure):
            _fields_ = [("Lambda", self.scalar * nn), ("Pi", self.scalar * nn), ("Kd", self.scalar * nn), ("Ki", self.scalar * nn)]

        self.Gains = Gains
        self.IntegralGains = IntegralGains

    def gains_struct(self, names: Sequence[str]) -> type:
        """The ctypes struct of the gain inputs ``names``: <prefix>_gains_t or <prefix>_integral_gains_t."""
        return self.IntegralGains if "Ki" in names else self.Gains

    def call(
        self, name: str, inputs: Sequence[tuple[str, np.ndarray | None]], out_size: int | Sequence[int], out: bool | Sequence[bool] = True
    ) -> tuple[int, np.ndarray]:
        """Call <prefix>_<name> with the inputs in API order (None: a NULL pointer); returns (code, output).

        ``out_size`` is the size of the output, or of each output of a function with several (the output
        returned is then their concatenation); ``out`` False passes NULL for the output (per output: a sequence),
        whose part of the returned output is then left at the prefill 7.0.
        """
        ct = self._ct
        fn = getattr(self.lib, f"{self.prefix}_{name}")
        fn.restype = ct.c_int
        args: list[object] = []
        keep: list[object] = []
        gains: dict[str, np.ndarray | None] = {}
        at = None
        for arg, value in inputs:
            if arg in GAIN_NAMES:
                gains[arg] = value
                at = len(args) if at is None else at
                continue
            if value is None:
                args.append(None)
            else:
                a = np.ascontiguousarray(value, dtype=self.dtype)
                keep.append(a)
                args.append(a.ctypes.data_as(ct.POINTER(self.scalar)))
        if gains:
            if any(v is None for v in gains.values()):
                g_arg: object = None
            else:
                g = self.gains_struct(list(gains))()
                for key, value in gains.items():
                    getattr(g, key)[:] = [self.dtype(x) for x in np.asarray(value).reshape(-1)]
                keep.append(g)
                g_arg = ct.byref(g)
            args.insert(at, g_arg)
        sizes = [out_size] if isinstance(out_size, int) else list(out_size)
        present = [out] * len(sizes) if isinstance(out, bool) else list(out)
        results = [np.full(size, 7.0, dtype=self.dtype) for size in sizes]
        args.extend(r.ctypes.data_as(ct.POINTER(self.scalar)) if p else None for r, p in zip(results, present))
        rc = fn(*args)
        return int(rc), np.concatenate(results).astype(np.float64)


def compile_shared(sources: Sequence[str], target: str, compiler: str = "gcc", flags: Sequence[str] = ("-O2",)) -> str:
    """Compile C sources into a shared object (for :class:`CLibrary`)."""
    import subprocess

    cmd = [compiler, "-std=c99", "-shared", "-fPIC", *flags, "-o", target, *sources, "-lm"]
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    return target
