"""The generated C's sine and cosine (templates/c/sincos.c.j2, codegen/sincos.py) against mpmath, in ulps.

The helper is rendered exactly as the generated sources include it, compiled with a small driver (gcc -O2 as
C99, so without contraction; gcc with fused multiply-adds; clang, which contracts within an expression) and
evaluated at: every double or float nearest to a multiple of pi/2 within the fast path's bound and its
neighbours (the worst cases of the argument reduction are among them), the roundings of (j + 1/2) h where
k changes, the bound and its neighbours, tiny, subnormal, zero and negative arguments, uniform and
log-uniform samples, and huge ones (the libm fallback). The error of an output y against the exact value v
is |y - v| / ulp(v), ulp(v) the spacing of the precision's numbers at |v| (subnormal spacing below the normal
range), v correctly rounded to 200 bits. MAX_ULPS is the bound that docs/codegen.md states; the planted defects must break it.
"""

from __future__ import annotations

import ctypes
import re
import shutil
import subprocess
from functools import cache
from pathlib import Path

import mpmath
import numpy as np
import pytest
from marine_ph.codegen.backends.c.config import DOUBLE, FLOAT, CConfig
from marine_ph.codegen.backends.c.printer import c_literal
from marine_ph.codegen.backends.c.render import sincos_source
from marine_ph.codegen.sincos import constants
from mpmath import libmp

from tests.conftest import require_tool

#: The error bound of the fast path stated in docs/codegen.md ("Sine and cosine"), in ulps of each precision.
MAX_ULPS = {"double": 2.0, "float": 2.5}
#: The libm fallback (|x| above the bound) is held to glibc's accuracy.
FALLBACK_ULPS = 1.0
CONFIGS = {"double": DOUBLE, "float": FLOAT}
DTYPES = {"double": np.float64, "float": np.float32}
CTYPES = {"double": ctypes.c_double, "float": ctypes.c_float}

DRIVER = """
void drive(const {T} *x, {T} *s, {T} *c, int n);
void drive(const {T} *x, {T} *s, {T} *c, int n)
{{
    int i;
    for (i = 0; i < n; ++i) {{
        t_sincos_(x[i], &s[i], &c[i]);
    }}
}}
"""


def _compilers() -> list[tuple[str, list[str]]]:
    """(compiler, flags): gcc as C99 (no contraction), and with fused multiply-adds where the CPU has them; clang."""
    out = [(require_tool("gcc"), ["-O2"])]
    fma = "fma" in Path("/proc/cpuinfo").read_text().split() if Path("/proc/cpuinfo").exists() else False
    if fma:
        out.append((out[0][0], ["-O2", "-mfma", "-ffp-contract=fast"]))
    clang = shutil.which("clang")
    if clang:
        out.append((clang, ["-O2", *(["-mfma"] if fma else [])]))
    return out


def build(cfg: CConfig, where: Path, compiler: str, flags: list[str], source: str | None = None):
    """The helper (or ``source``, a modified copy) with the driver, compiled into a shared object: drive(x) -> (s, c)."""
    text = "#include <math.h>\n" + (source if source is not None else sincos_source(cfg, "t")) + DRIVER.format(T=cfg.scalar)
    tag = re.sub(r"\W", "_", f"{Path(compiler).name}{''.join(flags)}{cfg.key}{abs(hash(text))}")
    src, so = where / f"{tag}.c", where / f"lib{tag}.so"
    src.write_text(text)
    warn = ["-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wdouble-promotion", "-Wshadow", "-Wfloat-equal", "-Werror"]
    subprocess.run([compiler, "-std=c99", *warn, "-shared", "-fPIC", *flags, "-o", str(so), str(src), "-lm"], check=True)
    lib = ctypes.CDLL(str(so))
    ptr = ctypes.POINTER(CTYPES[cfg.key])
    lib.drive.argtypes = [ptr, ptr, ptr, ctypes.c_int]
    dtype = DTYPES[cfg.key]

    def drive(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x = np.ascontiguousarray(x, dtype=dtype)
        s, c = np.empty_like(x), np.empty_like(x)
        lib.drive(x.ctypes.data_as(ptr), s.ctypes.data_as(ptr), c.ctypes.data_as(ptr), len(x))
        return s, c

    return drive


@cache
def fast_points(precision: str) -> np.ndarray:
    """Arguments of the fast path (|x| <= bound), the hard ones included."""
    cfg = CONFIGS[precision]
    dtype = DTYPES[precision]
    k = constants(cfg.mantissa_bits)
    bound = k.design.bound
    pts: list[float] = []
    with mpmath.workdps(60):
        half_pi = mpmath.pi / 2
        # the nearest number to every multiple of pi/2 in range, and two neighbours on each side
        for n in range(1, int(bound / float(half_pi)) + 1):
            pts.extend(_around(dtype, float(n * half_pi), 2))
        # where k changes: (j + 1/2) h, every j for float, a stride through them for double
        step = k.design.step
        jmax = int(bound / float(step))
        for j in range(0, jmax, 1 if precision == "float" else 5):
            pts.extend(_around(dtype, float((j + mpmath.mpf(1) / 2) * step), 1))
    pts.extend(_around(dtype, float(bound), 2)[:3])  # bound and below: still the fast path
    tiny = np.finfo(dtype).smallest_subnormal
    pts.extend([0.0, float(tiny), float(tiny) * 3, float(np.finfo(dtype).tiny), 1e-30, 2.0**-60, 2.0**-27, 2.0**-12, 1e-3])
    rng = np.random.default_rng(20261216)
    pts.extend(rng.uniform(0, bound, 10000))
    pts.extend(np.exp2(rng.uniform(-40, np.log2(bound), 4000)))
    x = np.array(pts, dtype=dtype)
    x = np.unique(x[(x >= 0) & (x <= bound)])
    return np.concatenate([x, -x])


def _around(dtype, value: float, n: int) -> list[float]:
    """The number of type dtype nearest to value and n neighbours on each side."""
    x = dtype(value)
    out = [x]
    lo = hi = x
    for _ in range(n):
        lo, hi = np.nextafter(lo, dtype(-np.inf)), np.nextafter(hi, dtype(np.inf))
        out.extend([lo, hi])
    return [float(v) for v in out]


def huge_points(precision: str) -> np.ndarray:
    """Arguments of the libm fallback: just above the bound, and far beyond."""
    dtype = DTYPES[precision]
    bound = constants(CONFIGS[precision].mantissa_bits).design.bound
    above = np.nextafter(dtype(bound), dtype(np.inf))
    top = float(np.finfo(dtype).max)
    x = np.array([v for v in (above, 2.0 * bound, 1e4, 12345.678, 1e6, 3e7, 1e15, 1e22, 1e300, 3e38) if v < top], dtype=dtype)
    return np.concatenate([x, -x])


@cache
def reference(precision: str, which: str) -> tuple[np.ndarray, ...]:
    """(x, sin x, cos x) with each value at 200 bits as two doubles (hi, lo): x, s_hi, s_lo, c_hi, c_lo.

    The points come in pairs x, -x (fast_points, huge_points): the values are computed for the first half."""
    x = fast_points(precision) if which == "fast" else huge_points(precision)
    half = x[: len(x) // 2]
    assert np.array_equal(x[len(half) :], -half)
    out = np.empty((4, len(half)))
    for i, v in enumerate(half):
        c, s = libmp.mpf_cos_sin(libmp.from_float(float(v)), 200)
        for row, value in ((0, s), (2, c)):
            hi = libmp.to_float(value)
            out[row, i] = hi
            out[row + 1, i] = libmp.to_float(libmp.mpf_sub(value, libmp.from_float(hi), 200))
    s_hi, s_lo, c_hi, c_lo = out
    return x, np.concatenate([s_hi, -s_hi]), np.concatenate([s_lo, -s_lo]), np.concatenate([c_hi, c_hi]), np.concatenate([c_lo, c_lo])


def ulps(got: np.ndarray, hi: np.ndarray, lo: np.ndarray, precision: str) -> np.ndarray:
    """|got - (hi + lo)| in units of the last place of hi + lo in the precision (subnormal spacing below the normal
    range); got - hi is exact (they are close), the rest is rounded at 53 bits: far below the ulps of the bounds."""
    bits = CONFIGS[precision].mantissa_bits
    emin = -1021 if precision == "double" else -125  # frexp's exponent of the smallest normal number
    g = np.asarray(got, dtype=np.float64)
    err = np.abs((g - hi) - lo)
    _, e = np.frexp(hi)
    e = np.where(hi == 0, emin, np.maximum(e, emin))
    return np.where(np.isfinite(g), err / np.ldexp(1.0, e - bits), np.inf)


def worst(drive, precision: str, which: str = "fast") -> tuple[float, float, float]:
    """(max ulps of sin, max ulps of cos, the argument of the larger)."""
    x, s_hi, s_lo, c_hi, c_lo = reference(precision, which)
    s, c = drive(x)
    es, ec = ulps(s, s_hi, s_lo, precision), ulps(c, c_hi, c_lo, precision)
    i = int(np.argmax(np.maximum(es, ec)))
    return float(es.max()), float(ec.max()), float(x[i])


@pytest.mark.parametrize("precision", ["double", "float"])
def test_sincos_within_its_stated_bound(precision, tmp_path):
    """Every compiler variant: the fast path within MAX_ULPS at every point, the fallback within FALLBACK_ULPS."""
    cfg = CONFIGS[precision]
    for compiler, flags in _compilers():
        drive = build(cfg, tmp_path, compiler, flags)
        es, ec, at = worst(drive, precision)
        assert es <= MAX_ULPS[precision] and ec <= MAX_ULPS[precision], f"{compiler} {flags}: {es:.3f}, {ec:.3f} ulps at {at!r}"
        hs, hc, hat = worst(drive, precision, "huge")
        assert hs <= FALLBACK_ULPS and hc <= FALLBACK_ULPS, f"fallback {compiler} {flags}: {hs:.3f}, {hc:.3f} ulps at {hat!r}"


@pytest.mark.parametrize("precision", ["double", "float"])
def test_sincos_non_finite_gives_nan(precision, tmp_path):
    """NaN and +-inf take the libm fallback: NaN for both, as codegen.propagation assumes (sin and cos carry)."""
    compiler, flags = _compilers()[0]
    drive = build(CONFIGS[precision], tmp_path, compiler, flags)
    s, c = drive(np.array([np.nan, np.inf, -np.inf]))
    assert np.all(np.isnan(s)) and np.all(np.isnan(c))


def _planted(cfg: CConfig, defect: str) -> str:
    """The helper's source with one defect (the first occurrence of the constant replaced)."""
    k = constants(cfg.mantissa_bits)
    dtype = DTYPES[cfg.key]
    src = sincos_source(cfg, "t")
    half = cfg.mantissa_bits // 2
    if defect == "sin coefficient":  # the first coefficient of S off by 2^-(bits/2 - 2) relative
        good, bad = k.sin_coeffs[0], float(dtype(k.sin_coeffs[0] * (1 + 2.0 ** (2 - half))))
    elif defect == "cos term":  # the fit's first coefficient of C missing (0)
        good, bad = k.cos_coeffs[0], 0.0
    elif defect == "table":  # one table entry rounded to half the precision
        good = k.table[3][0]
        bad = float(dtype(libmp.to_float(libmp.mpf_pos(libmp.from_float(good), half, libmp.round_down))))
    elif defect == "last piece":  # h short of its last piece: only the arguments near multiples of pi/2 see it
        good_text = f" - kf*{c_literal(k.pieces[-1], cfg)}"
        assert good_text in src
        return src.replace(good_text, "", 1)
    else:
        raise ValueError(defect)
    assert bad != good and c_literal(good, cfg) in src, (defect, good)
    return src.replace(c_literal(good, cfg), c_literal(bad, cfg), 1)


@pytest.mark.parametrize("precision", ["double", "float"])
@pytest.mark.parametrize("defect", ["sin coefficient", "cos term", "table", "last piece"])
def test_sincos_check_fails_on_a_planted_defect(precision, defect, tmp_path):
    """The accuracy check of test_sincos_within_its_stated_bound rejects a helper with one wrong constant."""
    cfg = CONFIGS[precision]
    compiler, flags = _compilers()[0]
    drive = build(cfg, tmp_path, compiler, flags, _planted(cfg, defect))
    es, ec, at = worst(drive, precision)
    assert max(es, ec) > MAX_ULPS[precision], f"{defect}: {es:.3f}, {ec:.3f} ulps at {at!r}: the check would pass"
