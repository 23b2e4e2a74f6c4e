"""The kinematic block of the functions of (eta, p) and (eta, p_b), evaluated in double-word arithmetic.

Those functions (L, E, S^H, D^H, the Hamiltonians and the vector fields) start with the steps
p_b = J^T p and nu = M^-1 p_b (derivations/model.py). Evaluated in the working precision, the product
with M^-1 loses cond(M) units of roundoff relative to nu, and so does the rotation before it: the sines
and cosines of J round p_b by eps |p| in an arbitrary direction, which M^-1 magnifies. Everything after
those two steps is well conditioned. So the backends evaluate the block in double-word arithmetic (an
unevaluated sum hi + lo of two working-precision numbers, about twice the precision), round p_b and nu
once to the working precision and evaluate the rest of the function as before (docs/codegen.md,
"Extended precision").

This module recognises the block in a function's steps and computes, at 40 digits, every constant the
backends' double-word routines print: pi/2 in three pieces for the argument reduction, the Taylor
coefficients of sin and cos, and M^-1 as pairs hi + lo with hi split into halves; and the operation counts
of the routines.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import mpmath
import sympy as sp
from mpmath import libmp

from .printing import Extended, exact_value, round_to_bits
from .spec import FunctionSpec


@dataclass(frozen=True)
class Block:
    """p_b = J^T p (when ``rotation``) and nu = M^-1 p_b of one function, in double-word arithmetic.

    ``eta`` are the pose symbols, ``p`` the momentum input (p, or p_b itself without the rotation),
    ``p_b`` and ``nu`` the step symbols, ``M_inv`` the exact inverse of M.
    """

    dof: int
    rotation: bool
    eta: tuple[sp.Symbol, ...]
    p: tuple[sp.Symbol, ...]
    p_b: tuple[sp.Symbol, ...]
    nu: tuple[sp.Symbol, ...]
    M_inv: sp.Matrix

    def assignments(self) -> list[tuple[sp.Symbol, sp.Expr]]:
        """The block as body assignments (p_b first, then nu), each marked :class:`Extended`."""
        out: list[tuple[sp.Symbol, sp.Expr]] = []
        p_b = sp.Matrix(self.p_b)
        if self.rotation:
            p_b = sp.Matrix(jt_p(self.dof, self.eta, self.p))
            out += [(s, Extended(e)) for s, e in zip(self.p_b, p_b)]
        # nu over the inputs themselves: an assignment of p_b that nothing else reads is dead code
        out += [(s, Extended(e)) for s, e in zip(self.nu, self.M_inv * p_b)]
        return out


def jt_p(dof: int, eta: tuple[sp.Symbol, ...], p: tuple[sp.Symbol, ...]) -> list[sp.Expr]:
    """J(eta)^T p as the double-word routines evaluate it: 3 DOF R(psi)^T; 6 DOF R^T = Rx(phi)^T Ry(theta)^T
    Rz(psi)^T on the translational block (Fossen's zyx convention, R = Rz Ry Rx) and T^T on the rotational
    one, T^T p_2 = (p4, sin(phi) w + cos(phi) p5, cos(phi) w - sin(phi) p5) with w = (sin(theta) p4 + p6) / cos(theta)."""
    if dof == 3:
        c, s = sp.cos(eta[2]), sp.sin(eta[2])
        return [c * p[0] + s * p[1], c * p[1] - s * p[0], p[2]]
    phi, theta, psi = eta[3], eta[4], eta[5]
    x, y, z = p[0], p[1], p[2]
    x, y = sp.cos(psi) * x + sp.sin(psi) * y, sp.cos(psi) * y - sp.sin(psi) * x
    x, z = sp.cos(theta) * x - sp.sin(theta) * z, sp.sin(theta) * x + sp.cos(theta) * z
    y, z = sp.cos(phi) * y + sp.sin(phi) * z, sp.cos(phi) * z - sp.sin(phi) * y
    w = (sp.sin(theta) * p[3] + p[5]) / sp.cos(theta)
    return [x, y, z, p[3], sp.sin(phi) * w + sp.cos(phi) * p[4], sp.cos(phi) * w - sp.sin(phi) * p[4]]


def _linear(exprs: sp.Matrix, pool: tuple[sp.Symbol, ...]) -> sp.Matrix | None:
    """The constant matrix A with exprs = A pool, or None."""
    A = sp.zeros(len(exprs), len(pool))
    for i, e in enumerate(exprs):
        poly = sp.Poly(e, *pool) if e.free_symbols <= set(pool) else None
        if poly is None or poly.total_degree() > 1 or poly.coeff_monomial(1) != 0:
            return None
        for j, s in enumerate(pool):
            A[i, j] = poly.coeff_monomial(s)
    return A


@functools.lru_cache(maxsize=64)
def _same(a: tuple[sp.Expr, ...], b: tuple[sp.Expr, ...], syms: tuple[sp.Symbol, ...]) -> bool:
    """a == b at three fixed points, to 30 digits (a check of the recognised rotation, not a proof); memoised: the
    functions of one craft share the step."""
    with mpmath.workdps(40):
        vals = [[mpmath.mpf(k + 1) / 7 + mpmath.mpf(j) / 3 - 1 for j, _ in enumerate(syms)] for k in range(3)]
        fa = sp.lambdify(syms, a, modules="mpmath")
        fb = sp.lambdify(syms, b, modules="mpmath")
        for v in vals:
            for x, y in zip(fa(*v), fb(*v)):
                if abs(x - y) > mpmath.mpf(10) ** -30 * (1 + abs(y)):
                    return False
    return True


def block(spec: FunctionSpec) -> Block | None:
    """The double-word block of ``spec``, or None: steps (p_b, J^T p), (nu, M^-1 p_b) after inputs (eta, p),
    or (nu, M^-1 p_b) first after inputs (eta, p_b). The rotation must be :func:`jt_p` (checked)."""
    fn = spec.function
    inputs = dict(fn.inputs)
    if "eta" not in inputs or not fn.steps:
        return None
    eta = tuple(inputs["eta"])
    dof = len(eta)
    steps = list(fn.steps)
    if "p" in inputs and len(steps) >= 2:
        (pb_syms, pb_exprs), (nu_syms, nu_exprs) = steps[0], steps[1]
        p, p_b = tuple(inputs["p"]), tuple(pb_syms)
        if not all(s.name.startswith("p_b") for s in p_b):
            return None
        if not _same(tuple(pb_exprs), tuple(jt_p(dof, eta, p)), (*eta, *p)):
            raise ValueError(f"{spec.name}: the step p_b = J^T p is not the rotation of codegen.extended.jt_p")
        rotation = True
    elif "p_b" in inputs:
        (nu_syms, nu_exprs) = steps[0]
        p = p_b = tuple(inputs["p_b"])
        rotation = False
    else:
        return None
    M_inv = _linear(nu_exprs, p_b)
    if M_inv is None:
        return None
    return Block(dof, rotation, eta, p, p_b, tuple(nu_syms), M_inv)


# ---------------------------------------------------------------- constants of the double-word routines


def reduction_bits(bits: int) -> int:
    """|k| < 2^K for the argument reduction x = k pi/2 + r: K = 20 (double), 12 (float); k P1 is then exact."""
    return 20 if bits == 53 else 12


def half_pi_pieces(bits: int) -> tuple[float, float, float]:
    """pi/2 = P1 + P2 + P3 (to 3 bits - K bits): P1 with bits - K significant bits, so that k P1 is exact for
    |k| < 2^K, then P2 and P3 of the working precision."""
    with mpmath.workdps(60):
        h = mpmath.pi / 2
        p1 = round_to_bits(h, bits - reduction_bits(bits))
        p2 = round_to_bits(h - mpmath.mpf(p1), bits)
        p3 = round_to_bits(h - mpmath.mpf(p1) - mpmath.mpf(p2), bits)
    return p1, p2, p3


def reduction_bound(bits: int) -> float:
    """|x| at or below which the reduction is exact (2^K - 1) pi/2, rounded down to a short literal:
    above it the routines fall back to the working-precision sine and cosine."""
    k = 2 ** reduction_bits(bits) - 1
    return float(mpmath.floor(k * mpmath.pi / 2))


#: the largest |r| after the reduction (pi/4, plus the rounding of k)
R_MAX = mpmath.mpf("0.8")


def taylor_terms(bits: int) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """The Taylor coefficients of sin(r)/r and cos(r) in z = r^2 as pairs hi + lo, up to the first term below
    2^(-2 bits) at |r| = R_MAX (the truncation error is smaller than the next term)."""
    u2 = mpmath.mpf(2) ** (-2 * bits)
    sin_c: list[tuple[float, float]] = []
    cos_c: list[tuple[float, float]] = []
    with mpmath.workdps(60):
        for out, first in ((sin_c, 1), (cos_c, 0)):
            n = first
            while True:
                c = (-1) ** ((n - first) // 2) / mpmath.factorial(n)
                hi = round_to_bits(c, bits)
                out.append((hi, round_to_bits(c - mpmath.mpf(hi), bits)))
                if R_MAX ** (n + 2) / mpmath.factorial(n + 2) < u2:
                    break
                n += 2
    return sin_c, cos_c


def split_pairs(values: sp.Matrix, bits: int) -> list[tuple[float, float]]:
    """Each exact value as hi + lo of the working precision (row-major)."""
    out = []
    for v in values:
        x = exact_value(v)
        hi = round_to_bits(x, bits)
        out.append((hi, round_to_bits(x - mpmath.mpf(hi), bits)))
    return out


def mask_bits(bits: int) -> int:
    """The low significand bits the routines clear to split a factor (27 double, 12 float): the high part keeps
    26 (12) bits, the rest at most 27 (12), so that the partial products of TwoProduct are exact (the last one in
    double to within 2^-104 of the product)."""
    return 27 if bits == 53 else 12


def halves(value: float, bits: int) -> tuple[float, float]:
    """``value`` = m1 + m2 exactly, m1 its significand truncated to bits - mask_bits(bits) bits (the masking of the
    routines, done at generation time for the constants)."""
    v = mpmath.mpf(value)
    if v == 0:
        return 0.0, 0.0
    m1 = libmp.to_float(libmp.mpf_pos(v._mpf_, bits - mask_bits(bits), libmp.round_down))
    return m1, float(v - mpmath.mpf(m1))


@dataclass(frozen=True)
class Constants:
    """Every constant the double-word routines of one precision print, as numbers of that precision."""

    two_over_pi: float
    pieces: tuple[float, float, float]  # pi/2 = P1 + P2 + P3
    bound: float  # the reduction's bound on |x|
    sin: list[tuple[float, float]]  # the series of sin(r)/r in r^2, hi + lo
    cos: list[tuple[float, float]]  # the series of cos(r) in r^2, hi + lo
    minv: list[tuple[float, float, float, float]]  # M^-1 row-major: hi, lo and the halves of hi

    def literals(self, lit: Callable[[float], str]) -> dict[str, object]:
        """The constants as a backend prints them (``lit``: its literal of a number), under the templates' keys."""
        return {
            "bound": lit(self.bound),
            "two_over_pi": lit(self.two_over_pi),
            "p1": lit(self.pieces[0]),
            "p2": lit(self.pieces[1]),
            "p3": lit(self.pieces[2]),
            "sin": [(lit(h), lit(lo)) for h, lo in self.sin],
            "cos": [(lit(h), lit(lo)) for h, lo in self.cos],
            "minv": [tuple(lit(x) for x in row) for row in self.minv],
        }


def routine_constants(M_inv: sp.Matrix, bits: int) -> Constants:
    """The :class:`Constants` of M^-1 in a ``bits``-bit precision."""
    with mpmath.workdps(40):
        two_over_pi = round_to_bits(2 / mpmath.pi, bits)
    sin_c, cos_c = taylor_terms(bits)
    minv = [(hi, lo, *halves(hi, bits)) for hi, lo in split_pairs(M_inv, bits)]
    return Constants(two_over_pi, half_pi_pieces(bits), reduction_bound(bits), sin_c, cos_c, minv)


# ---------------------------------------------------------------- operation counts of the routines


def _ops(add: int = 0, mul: int = 0, div: int = 0, call: int = 0) -> dict[str, int]:
    return {"add": add, "mul": mul, "div": div, "call": call}


def _sum(*parts: dict[str, int], times: int = 1) -> dict[str, int]:
    out = _ops()
    for p in parts:
        for k in out:
            out[k] += p[k] * times
    return out


_ADD = _ops(add=11)  # TwoSum, the low parts, FastTwoSum
_MUL = _ops(add=11, mul=7)  # the splits, TwoProduct, the cross terms, FastTwoSum
_DIV = _sum(_MUL, _ADD, _ops(add=3, div=2))


def block_ops(b: Block, bits: int) -> dict[str, int]:
    """Arithmetic of the double-word routines for ``b`` (add, mul, div, call as in codegen.printing.count_ops;
    the masking of the significand is not arithmetic)."""
    nnz = sum(1 for v in b.M_inv if v != 0)
    ops = _sum(_ops(add=14, mul=7), times=nnz)  # the product with M^-1 (Dot2, its nonzero entries)
    ops = _sum(ops, _ops(add=2 * b.dof))  # the splits of p_b and the roundings of nu
    if not b.rotation:
        return ops
    sin_c, cos_c = taylor_terms(bits)
    sincos = _sum(
        _ops(add=22, mul=27, call=6),  # the reduction's k and r, the selections by 0 and 1, the libm fallback
        _MUL,  # k (P2 + P3)
        _ADD,
        _MUL,  # z = r^2
        _MUL,  # r (sin r / r)
        _sum(_MUL, _ADD, times=len(sin_c) - 1 + len(cos_c) - 1),
    )
    rotate = _sum(_sum(_MUL, times=4), _sum(_ADD, times=2), _ops(mul=4))
    if b.dof == 3:
        return _sum(ops, sincos, rotate)
    return _sum(ops, _sum(sincos, times=3), _sum(rotate, times=4), _MUL, _ADD, _DIV)
