"""The sine and cosine of one angle that the generated C computes inline (docs/codegen.md, "Sine and cosine").

Every generated function that needs sin(a) or cos(a) of an angle a calls one static helper of its file that
returns both. The algorithm, for each C precision (N = 2^m table entries per turn, h = 2 pi / N):

1. Range: for |x| <= :attr:`SinCosDesign.bound` (and only there: NaN fails the test) the fast path below;
   otherwise libm's sin and cos (huge angles keep libm's results; NaN and +-inf give NaN).
2. Argument reduction (Cody and Waite): k = the integer nearest to x / h, computed as
   (int)(x / h + 2^kbits + 1/2) - 2^kbits (a truncation of a positive number: no libm call), then
   r = x - k h with h split into pieces P1 + P2 + ... whose significands have :attr:`SinCosDesign.piece_bits`
   bits, so that k Pi is exact for |k| < 2^kbits and x - k P1 is exact (Sterbenz); the last piece is h minus
   the others, rounded to the precision. |r| <= h/2 plus the rounding of x / h.
3. Polynomials on |r| <= :attr:`SinCosDesign.radius`: sin r = r + r z S(z), cos r - 1 = z (-1/2 + z C(z)),
   z = r^2, with S and C minimax fits (weighted for the relative error of sin r and of cos r) computed here
   by the Remez exchange algorithm with mpmath at 40 digits, then rounded to the precision.
4. A table of sin(j h) and cos(j h), j = 0 .. N - 1, and j = k mod N: sin x = s_j + (s_j (cos r - 1) + c_j sin r),
   cos x = c_j + (c_j (cos r - 1) - s_j sin r). The entries at multiples of pi/2 are exact (0, +-1), so
   near a zero of sin or cos the result is +-sin r or +-cos r, as accurate as r.

No constant comes from another library: the coefficients are this module's own fit, the table and the
pieces of h are mpmath's values rounded or cut to the stated bits. The error in ulps is measured against
mpmath by tests/test_sincos.py (near multiples of pi/2 included) and stated in docs/codegen.md.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import mpmath
from mpmath import libmp

#: Working precision (decimal digits) of the fit, the table and the pieces of h.
DPS = 40


@dataclass(frozen=True)
class SinCosDesign:
    """The parameters of the fast path in one precision (significand ``bits``)."""

    bits: int  # significand bits of the C type (53 double, 24 float)
    m: int  # 2^m table entries per turn: h = 2 pi / 2^m
    kbits: int  # |k| < 2^kbits on the fast path
    pieces: int  # number of pieces of h
    bound: int  # the fast path takes |x| <= bound (an integer, exact in both types)
    sin_degree: int  # degree of S in z
    cos_degree: int  # degree of C in z
    slack: float  # radius = h/2 + slack: covers the rounding of x / h in k

    @property
    def piece_bits(self) -> int:
        """Significand bits of every piece but the last: k * piece is exact for |k| < 2^kbits."""
        return self.bits - self.kbits

    @property
    def entries(self) -> int:
        return 1 << self.m

    @property
    def step(self) -> mpmath.mpf:
        """h = 2 pi / 2^m."""
        with mpmath.workdps(DPS + 20):
            return 2 * mpmath.pi / self.entries

    @property
    def radius(self) -> mpmath.mpf:
        with mpmath.workdps(DPS):
            return self.step / 2 + mpmath.mpf(self.slack)


#: double: 64 entries (h = pi/32), |x| <= 1600 rad (about 250 turns; |k| <= 16297 < 2^14), h in three pieces
#: (39 + 39 + 53 bits), S of degree 2 (sin r to r^7) and C of degree 1 (cos r to r^6).
DOUBLE_DESIGN = SinCosDesign(bits=53, m=6, kbits=14, pieces=3, bound=1600, sin_degree=2, cos_degree=1, slack=2.0**-30)
#: float: 64 entries, |x| <= 100 rad (about 16 turns; |k| <= 1019 < 2^10), h in three pieces (14 + 14 + 24 bits),
#: S and C of degree 0 (sin r to r^3, cos r to r^4).
FLOAT_DESIGN = SinCosDesign(bits=24, m=6, kbits=10, pieces=3, bound=100, sin_degree=0, cos_degree=0, slack=2.0**-10)

DESIGNS = {53: DOUBLE_DESIGN, 24: FLOAT_DESIGN}


def _round(value: mpmath.mpf, bits: int, rnd: str = libmp.round_nearest) -> float:
    return libmp.to_float(libmp.mpf_pos(mpmath.mpf(value)._mpf_, bits, rnd), rnd=libmp.round_nearest)


@dataclass(frozen=True)
class SinCosConstants:
    """The numbers of the fast path, each exactly representable in the C type."""

    design: SinCosDesign
    inv_step: float  # 1/h rounded to nearest
    pieces: tuple[float, ...]  # P1, P2, ...: their sum approximates h
    table: tuple[tuple[float, float], ...]  # (sin j h, cos j h) rounded to nearest, j = 0 .. N - 1
    sin_coeffs: tuple[float, ...]  # S(z) = sin_coeffs[0] + sin_coeffs[1] z + ...
    cos_coeffs: tuple[float, ...]  # C(z) = cos_coeffs[0] + ...
    sin_fit_error: float  # max relative error of r + r z S(z) against sin r on |r| <= radius, exact coefficients
    cos_fit_error: float  # likewise for cos


def _sin_tail(z: mpmath.mpf) -> mpmath.mpf:
    """(sin r - r) / r^3 with r = sqrt(z), evaluated with 30 guard digits against the cancellation near 0."""
    with mpmath.workdps(DPS + 30):
        r = mpmath.sqrt(z)
        return (mpmath.sin(r) - r) / (r * z)


def _cos_tail(z: mpmath.mpf) -> mpmath.mpf:
    """(cos r - 1 + r^2/2) / r^4 with r = sqrt(z)."""
    with mpmath.workdps(DPS + 30):
        return (mpmath.cos(mpmath.sqrt(z)) - 1 + z / 2) / (z * z)


def _sin_weight(z: mpmath.mpf) -> mpmath.mpf:
    """r^3 / sin r, as z / (1 + z tail): the error of S scaled to the relative error of sin r."""
    return z / (1 + z * _sin_tail(z))


def _cos_weight(z: mpmath.mpf) -> mpmath.mpf:
    """r^4 / cos r."""
    return z * z / (1 - z / 2 + z * z * _cos_tail(z))


def remez(
    f: Callable[[mpmath.mpf], mpmath.mpf], w: Callable[[mpmath.mpf], mpmath.mpf], degree: int, zmax: mpmath.mpf, iterations: int = 20, grid: int = 200
) -> tuple[list[mpmath.mpf], mpmath.mpf]:
    """Polynomial p of ``degree`` minimising max |w(z) (p(z) - f(z))| on [0, zmax]; returns (coefficients, that max).

    The Remez exchange algorithm: solve for p and the levelled error E on degree + 2 reference points, move the
    references to the extrema of the error (located on a Chebyshev grid, refined by parabolic interpolation),
    repeat until the extrema are level.
    """
    n = degree + 2
    with mpmath.workdps(DPS):
        half = zmax / 2
        # the weights vanish at z = 0 (so does the weighted error): references and grid start after it
        ref = [half - half * mpmath.cos(mpmath.pi * (i + 1) / n) for i in range(n)]
        pts = [half - half * mpmath.cos(mpmath.pi * i / grid) for i in range(1, grid + 1)]
        fv = {z: (f(z), w(z)) for z in pts}
        for _ in range(iterations):
            A = mpmath.matrix(n, n)
            b = mpmath.matrix(n, 1)
            for i, z in enumerate(ref):
                fz, wz = f(z), w(z)
                for j in range(degree + 1):
                    A[i, j] = z**j
                A[i, degree + 1] = (-1) ** i / wz
                b[i] = fz
            sol = mpmath.lu_solve(A, b)
            coeffs = [sol[j] for j in range(degree + 1)]

            def err(z: mpmath.mpf, c: list[mpmath.mpf] = coeffs) -> mpmath.mpf:
                fz, wz = fv[z] if z in fv else (f(z), w(z))
                return wz * (mpmath.polyval(c[::-1], z) - fz)

            ev = [err(z) for z in pts]
            # one extremum per sign run of the error on the grid, refined within its neighbours
            ext: list[mpmath.mpf] = []
            runs: list[list[int]] = []
            for i, e in enumerate(ev):
                if runs and (ev[runs[-1][0]] >= 0) == (e >= 0):
                    runs[-1].append(i)
                else:
                    runs.append([i])
            for run in runs:
                i = max(run, key=lambda j: abs(ev[j]))
                if 0 < i < len(pts) - 1:
                    ext.append(_refine(err, pts[i - 1], pts[i], pts[i + 1]))
                else:
                    ext.append(pts[i])  # an end of the interval
            if len(ext) > n:  # keep the n largest that alternate: drop the smaller end
                while len(ext) > n:
                    if abs(err(ext[0])) < abs(err(ext[-1])):
                        ext.pop(0)
                    else:
                        ext.pop()
            if len(ext) < n:
                raise ArithmeticError(f"Remez: {len(ext)} alternating extrema for degree {degree}, need {n}")
            ref = ext
            values = [abs(err(z)) for z in ref]
            worst = max(values)
            if worst - min(values) < worst * mpmath.mpf("1e-6"):
                return coeffs, worst
        raise ArithmeticError(f"Remez: no level error after {iterations} iterations (degree {degree})")


def _refine(g: Callable[[mpmath.mpf], mpmath.mpf], a: mpmath.mpf, b: mpmath.mpf, c: mpmath.mpf, steps: int = 4) -> mpmath.mpf:
    """The extremum of g near b (a < b < c on the grid, |g(b)| largest): successive parabolic interpolation."""
    ga, gb, gc = g(a), g(b), g(c)
    for _ in range(steps):
        den = (b - a) * (gb - gc) - (b - c) * (gb - ga)
        if den == 0:
            break
        x = b - ((b - a) ** 2 * (gb - gc) - (b - c) ** 2 * (gb - ga)) / (2 * den)
        if not a < x < c or x == b:
            break
        gx = g(x)
        if abs(gx) <= abs(gb):
            break
        if x < b:
            c, gc = b, gb
        else:
            a, ga = b, gb
        b, gb = x, gx
    return b


def _pieces(design: SinCosDesign) -> tuple[float, ...]:
    """h as P1 + P2 + ...: each but the last truncated to ``piece_bits`` significant bits, the last rounded."""
    out: list[float] = []
    with mpmath.workdps(DPS + 20):
        rest = design.step
        for i in range(design.pieces):
            if i < design.pieces - 1:
                p = _round(rest, design.piece_bits, libmp.round_down)
            else:
                p = _round(rest, design.bits)
            out.append(p)
            rest -= mpmath.mpf(p)
    return tuple(out)


def _entry(j: int, design: SinCosDesign) -> tuple[float, float]:
    """sin(j h) and cos(j h) rounded to nearest; sinpi and cospi are exact at multiples of 1/2, so the entries at
    multiples of pi/2 are 0 and +-1."""
    with mpmath.workdps(DPS + 20):
        x = mpmath.mpf(2 * j) / design.entries
        return _round(mpmath.sinpi(x), design.bits), _round(mpmath.cospi(x), design.bits)


@cache
def constants(bits: int) -> SinCosConstants:
    """The fast path's constants for the C type with ``bits`` significand bits (53 or 24)."""
    design = DESIGNS[bits]
    with mpmath.workdps(DPS):
        # |x / h| + 1/2 < 2^kbits on the fast path, so |k| < 2^kbits; and x / h + 2^kbits + 1/2, a number below
        # 2^(kbits + 1), is rounded by at most half its ulp (plus half an ulp of x / h): within the fit's slack
        if design.bound / design.step + mpmath.mpf(1) / 2 >= 2**design.kbits:
            raise ValueError(f"bound {design.bound} needs |k| >= 2^{design.kbits}")
        if mpmath.ldexp(design.step, design.kbits + 1 - design.bits) > design.slack:
            raise ValueError(f"slack {design.slack} below the rounding of x / h in k")
        zmax = design.radius**2
        s, s_err = remez(_sin_tail, _sin_weight, design.sin_degree, zmax)
        c, c_err = remez(_cos_tail, _cos_weight, design.cos_degree, zmax)
        return SinCosConstants(
            design=design,
            inv_step=_round(1 / design.step, bits),
            pieces=_pieces(design),
            # sinpi and cospi are exact at multiples of 1/2: the entries at multiples of pi/2 are 0 and +-1
            table=tuple(_entry(j, design) for j in range(design.entries)),
            sin_coeffs=tuple(_round(x, bits) for x in s),
            cos_coeffs=tuple(_round(x, bits) for x in c),
            sin_fit_error=float(s_err),
            cos_fit_error=float(c_err),
        )
