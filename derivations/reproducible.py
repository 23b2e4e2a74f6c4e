"""Floating-point evaluation whose every bit is the same on every machine.

Every number that reaches a generated file or an identity report is computed with
operations whose results the IEEE 754 standard fixes (+, -, *, /, sqrt, comparisons,
floor, abs), applied elementwise in an order this module fixes, or by functions that
are computed in mpmath's integer arithmetic and rounded once to double. NumPy's
transcendental ufuncs (whose last bits follow the SIMD dispatch of the CPU), BLAS
(whose kernels and their summation order follow the CPU and the thread count) and
LAPACK (built on BLAS) are not used for such numbers. The functions here take and
return NumPy arrays, batched over leading axes, like their NumPy namesakes.

- :func:`sin`, :func:`cos`, :func:`tan`: Cody-Waite reduction and Taylor polynomials in
  elementwise IEEE operations (huge arguments through mpmath).
- :func:`exp`, :func:`power`: each element through mpmath at :data:`PREC` bits, then
  rounded to nearest double.
- :func:`ipow`: integer powers by repeated multiplication in a fixed order.
- :func:`matmul`, :func:`einsum`: sums of products accumulated in index order.
- :func:`solve`, :func:`inv`: Gaussian elimination with partial pivoting.
- :func:`eigvalsh`: cyclic Jacobi rotations (Golub and Van Loan, Matrix Computations,
  4th ed., sec. 8.5), eigenvalues in ascending order; :func:`gen_eigvalsh` for a pencil
  (sym A, B) through :func:`cholesky`.
- :func:`norm`: the Euclidean norm, squares summed in index order.
"""

from __future__ import annotations

import itertools
from collections import OrderedDict
from collections.abc import Callable

import mpmath
import numpy as np

#: Working precision of the elementary functions, in bits: 27 guard bits over double's 53.
PREC = 80
#: Values kept per elementary function (least recently used dropped first).
MEMO_SIZE = 1 << 16
#: Largest number of Jacobi sweeps; convergence is quadratic and takes about ten for n <= 12.
MAX_SWEEPS = 60


def _elementwise(fn: Callable[[mpmath.mpf], mpmath.mpf]) -> Callable[[np.ndarray], np.ndarray]:
    """``fn`` applied to every element in mpmath at :data:`PREC` bits and rounded to double (NaN where mpmath has no
    value), with a memo of the values already computed (0.0 and -0.0 share an entry)."""
    memo: OrderedDict[float, float] = OrderedDict()

    def one(x: float) -> float:
        if x in memo:
            memo.move_to_end(x)
            return memo[x]
        try:
            with mpmath.workprec(PREC):
                value = float(fn(mpmath.mpf(x)))
        except (ValueError, ZeroDivisionError, OverflowError):
            value = float("nan")
        memo[x] = value
        if len(memo) > MEMO_SIZE:
            memo.popitem(last=False)
        return value

    def apply(x: np.ndarray | float) -> np.ndarray | float:
        arr = np.asarray(x, dtype=float)
        if arr.ndim == 0:
            return one(float(arr))
        flat = arr.ravel()
        return np.array([one(float(v)) for v in flat], dtype=float).reshape(arr.shape)

    apply.__name__ = fn.__name__ if hasattr(fn, "__name__") else "elementwise"
    return apply


_mp_sin = _elementwise(mpmath.sin)
_mp_cos = _elementwise(mpmath.cos)


def _split_half_pi() -> tuple[float, float, float, float]:
    """pi/2 as p1 + p2 + p3 (p1 and p2 with 33 significant bits, so that k p1 and k p2 are exact for |k| < 2^20),
    and the double nearest 2/pi; computed in mpmath."""
    with mpmath.workprec(300):
        half = mpmath.pi / 2
        parts = []
        rest = half
        for _ in range(2):
            m, e = mpmath.frexp(rest)
            head = mpmath.ldexp(mpmath.floor(mpmath.ldexp(m, 33)), e - 33)
            parts.append(float(head))
            rest = rest - head
        parts.append(float(rest))
        return parts[0], parts[1], parts[2], float(2 / mpmath.pi)


_P1, _P2, _P3, _TWO_OVER_PI = _split_half_pi()
#: |x| up to which the Cody-Waite reduction with :data:`_P1`, :data:`_P2`, :data:`_P3` is used (k < 2^19).
REDUCTION_LIMIT = 2.0**19
with mpmath.workprec(200):
    #: Taylor coefficients (-1)^j / (2j+1)! for j = 1..8 and (-1)^j / (2j)! for j = 1..9, rounded to double.
    _SIN_COEFFS = tuple(float((-1) ** j / mpmath.factorial(2 * j + 1)) for j in range(1, 9))
    _COS_COEFFS = tuple(float((-1) ** j / mpmath.factorial(2 * j)) for j in range(1, 10))


def _horner(coeffs: tuple[float, ...], z: np.ndarray) -> np.ndarray:
    acc = np.full_like(z, coeffs[-1])
    for c in coeffs[-2::-1]:
        acc = acc * z + c
    return acc


def _sincos(x: np.ndarray | float, which: str) -> np.ndarray | float:
    """sin or cos of every element: x = k pi/2 + r with |r| <= pi/4 (Cody and Waite's three-part reduction), then the
    Taylor polynomials of sin r (to r^17) and cos r (to r^18) in Horner form; elements beyond
    :data:`REDUCTION_LIMIT` (and non-finite ones) through mpmath. Every operation is an elementwise IEEE one, so the
    result is the same on every machine; it is within two units in the last place of the true value over the sample of tests/test_reproducible.py."""
    scalar = np.ndim(x) == 0
    arr = np.atleast_1d(np.asarray(x, dtype=float))
    big = ~(np.abs(arr) <= REDUCTION_LIMIT)
    xs = np.where(big, 0.0, arr)
    k = np.rint(xs * _TWO_OVER_PI)
    r = ((xs - k * _P1) - k * _P2) - k * _P3
    z = r * r
    s = r + r * (z * _horner(_SIN_COEFFS, z))
    c = 1.0 + z * _horner(_COS_COEFFS, z)
    quadrant = np.mod(k, 4.0).astype(np.int64)
    if which == "cos":
        quadrant = (quadrant + 1) % 4
    out = np.choose(quadrant, [s, c, -s, -c])
    if big.any():
        slow = _mp_sin if which == "sin" else _mp_cos
        out[big] = slow(arr[big])
    return float(out[0]) if scalar else out.reshape(np.shape(x))


def sin(x: np.ndarray | float) -> np.ndarray | float:
    """sin(x) elementwise, the same bits on every machine (:func:`_sincos`)."""
    return _sincos(x, "sin")


def cos(x: np.ndarray | float) -> np.ndarray | float:
    """cos(x) elementwise, the same bits on every machine (:func:`_sincos`)."""
    return _sincos(x, "cos")


def tan(x: np.ndarray | float) -> np.ndarray | float:
    """tan(x) = sin(x) / cos(x) elementwise (one more rounding than each)."""
    return sin(x) / cos(x)


exp = _elementwise(mpmath.exp)


def power(x: np.ndarray | float, y: float) -> np.ndarray | float:
    """x ** y elementwise: :func:`ipow` for an integer y, else through mpmath (x >= 0)."""
    if float(y).is_integer():
        return ipow(x, int(y))
    return _elementwise(lambda t: t ** mpmath.mpf(y))(x)


def ipow(x: np.ndarray | float, k: int) -> np.ndarray | float:
    """x ** k for an integer k by binary powering (fixed order of products); 1 / x ** -k for k < 0."""
    if k < 0:
        return 1.0 / ipow(x, -k)
    x = np.asarray(x, dtype=float) if not isinstance(x, float) else x
    result = None
    base = x
    while k:
        if k & 1:
            result = base if result is None else result * base
        k >>= 1
        if k:
            base = base * base
    return np.ones_like(x) if result is None else result


def matmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b (NumPy's broadcasting of stacks; 1-D operands promoted as np.matmul does), each entry summed over the
    inner index in order."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    va, vb = a.ndim == 1, b.ndim == 1
    if va:
        a = a[None, :]
    if vb:
        b = b[:, None]
    if a.shape[-1] != b.shape[-2]:
        raise ValueError(f"matmul: inner dimensions {a.shape} and {b.shape} differ")
    acc = a[..., :, 0:1] * b[..., 0:1, :]
    for k in range(1, a.shape[-1]):
        acc = acc + a[..., :, k : k + 1] * b[..., k : k + 1, :]
    if va:
        acc = acc[..., 0, :]
    if vb:
        acc = acc[..., 0]
    return acc


def _diagonals(letters: str, op: np.ndarray) -> tuple[str, np.ndarray]:
    """Take the diagonal of every index repeated within one operand (no arithmetic)."""
    while True:
        seen = {}
        for pos, ch in enumerate(letters):
            if ch in seen:
                i, j = seen[ch], pos
                op = np.diagonal(op, axis1=i, axis2=j)
                letters = letters[:i] + letters[i + 1 : j] + letters[j + 1 :] + ch
                break
            seen[ch] = pos
        else:
            return letters, op


def einsum(subscripts: str, *operands: np.ndarray) -> np.ndarray:
    """np.einsum for an explicit ``->`` form: the product of the operands (left to right) summed over the contracted
    indices in lexicographic order of their values, the indices ordered by first appearance."""
    lhs, out = subscripts.replace(" ", "").split("->")
    specs = lhs.split(",")
    if len(specs) != len(operands):
        raise ValueError(f"einsum: {len(specs)} subscripts for {len(operands)} operands")
    ops = []
    for letters, op in zip(specs, operands):
        ops.append(_diagonals(letters, np.asarray(op, dtype=float)))
    size: dict[str, int] = {}
    for letters, op in ops:
        for ch, d in zip(letters, op.shape):
            if size.setdefault(ch, d) != d:
                raise ValueError(f"einsum: index {ch} has sizes {size[ch]} and {d}")
    contracted = [ch for ch in dict.fromkeys("".join(s for s, _ in ops)) if ch not in out]

    def term(values: dict[str, int]) -> np.ndarray:
        prod = None
        for letters, op in ops:
            index = tuple(values[ch] if ch in values else slice(None) for ch in letters)
            part = op[index]
            free = [ch for ch in letters if ch not in values]
            order = [free.index(ch) for ch in out if ch in free]
            part = np.transpose(part, order)
            shape = [size[ch] if ch in free else 1 for ch in out]
            part = part.reshape(shape)
            prod = part if prod is None else prod * part
        return np.broadcast_to(prod, [size[ch] for ch in out])

    acc = None
    for combo in itertools.product(*(range(size[ch]) for ch in contracted)):
        t = term(dict(zip(contracted, combo)))
        acc = t.copy() if acc is None else acc + t
    return acc


def solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """x with a x = b, as np.linalg.solve: a (..., n, n), b (..., n) or (..., n, k); Gaussian elimination with
    partial pivoting (the first largest |pivot|), elementwise over the stack."""
    a = np.array(a, dtype=float)
    b = np.array(b, dtype=float)
    vector = b.ndim == a.ndim - 1
    if vector:
        b = b[..., None]
    shape = np.broadcast_shapes(a.shape[:-2], b.shape[:-2])
    a = np.broadcast_to(a, (*shape, *a.shape[-2:])).copy()
    b = np.broadcast_to(b, (*shape, *b.shape[-2:])).copy()
    n = a.shape[-1]
    for col in range(n):
        piv = col + np.argmax(np.abs(a[..., col:, col]), axis=-1)
        idx = np.broadcast_to(np.arange(n), (*shape, n)).copy()
        sel = np.expand_dims(piv, -1)
        np.put_along_axis(idx, np.full((*shape, 1), col), sel, axis=-1)
        np.put_along_axis(idx, sel, np.full((*shape, 1), col), axis=-1)
        a = np.take_along_axis(a, idx[..., None], axis=-2)
        b = np.take_along_axis(b, idx[..., None], axis=-2)
        pivot = a[..., col : col + 1, col : col + 1]
        for r in range(col + 1, n):
            f = a[..., r : r + 1, col : col + 1] / pivot
            a[..., r : r + 1, :] = a[..., r : r + 1, :] - f * a[..., col : col + 1, :]
            b[..., r : r + 1, :] = b[..., r : r + 1, :] - f * b[..., col : col + 1, :]
    x = np.zeros_like(b)
    for r in range(n - 1, -1, -1):
        s = b[..., r, :]
        for c in range(r + 1, n):
            s = s - a[..., r, c : c + 1] * x[..., c, :]
        x[..., r, :] = s / a[..., r, r : r + 1]
    return x[..., 0] if vector else x


def inv(a: np.ndarray) -> np.ndarray:
    """a^-1 of a (..., n, n) stack, through :func:`solve`."""
    a = np.asarray(a, dtype=float)
    return solve(a, np.broadcast_to(np.eye(a.shape[-1]), a.shape))


def eigvalsh(a: np.ndarray) -> np.ndarray:
    """The eigenvalues of symmetric a (..., n, n), ascending, by cyclic
    Jacobi rotations (Golub and Van Loan, alg. 8.5.2 and 8.5.3), until every off-diagonal entry is below 1e-17 of the
    geometric mean of its diagonal entries' magnitudes or is zero (at most :data:`MAX_SWEEPS` sweeps). Like
    np.linalg.eigvalsh, only the lower triangle is read."""
    a = np.array(a, dtype=float)
    n = a.shape[-1]
    lower = np.tril(a)
    a = lower + np.swapaxes(np.tril(a, -1), -1, -2)
    for _ in range(MAX_SWEEPS):
        off = False
        for p in range(n - 1):
            for q in range(p + 1, n):
                apq = a[..., p, q]
                app = a[..., p, p]
                aqq = a[..., q, q]
                small = np.abs(apq) <= 1e-17 * np.sqrt(np.abs(app) * np.abs(aqq))
                active = (apq != 0) & ~small
                if not active.any():
                    a[..., p, q] = np.where(small, 0.0, apq)
                    a[..., q, p] = a[..., p, q]
                    continue
                off = True
                safe = np.where(active, apq, 1.0)
                theta = (aqq - app) / (2.0 * safe)
                big = np.abs(theta) > 1e150
                root = np.sqrt(1.0 + np.where(big, 0.0, theta * theta))
                t = np.where(big, 0.5 / np.where(theta == 0, 1.0, theta), np.where(theta >= 0, 1.0, -1.0) / (np.abs(theta) + root))
                t = np.where(active, t, 0.0)
                c = 1.0 / np.sqrt(1.0 + t * t)
                s = t * c
                cc = c[..., None]
                ss = s[..., None]
                rp = a[..., p, :].copy()
                rq = a[..., q, :].copy()
                a[..., p, :] = cc * rp - ss * rq
                a[..., q, :] = ss * rp + cc * rq
                cp = a[..., :, p].copy()
                cq = a[..., :, q].copy()
                a[..., :, p] = cc * cp - ss * cq
                a[..., :, q] = ss * cp + cc * cq
                a[..., p, q] = np.where(active, 0.0, np.where(small, 0.0, apq))
                a[..., q, p] = a[..., p, q]
        if not off:
            break
    return np.sort(np.diagonal(a, axis1=-2, axis2=-1), axis=-1)


def cholesky(a: np.ndarray) -> np.ndarray:
    """The lower-triangular L with L L^T = a of a positive definite (..., n, n) stack (the lower triangle is read);
    the column-by-column algorithm, sums in index order. A non-positive pivot raises ValueError."""
    a = np.asarray(a, dtype=float)
    n = a.shape[-1]
    L = np.zeros_like(a)
    for j in range(n):
        d = a[..., j, j]
        for k in range(j):
            d = d - L[..., j, k] * L[..., j, k]
        if not np.all(d > 0):
            raise ValueError("cholesky: the matrix is not positive definite")
        L[..., j, j] = np.sqrt(d)
        for i in range(j + 1, n):
            t = a[..., i, j]
            for k in range(j):
                t = t - L[..., i, k] * L[..., j, k]
            L[..., i, j] = t / L[..., j, j]
    return L


def gen_eigvalsh(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The generalised eigenvalues of (sym a, sym b), b positive definite, ascending: those of L^-1 sym(a) L^-T
    with L L^T = sym b (:func:`cholesky`, :func:`solve`, :func:`eigvalsh`); batched over leading axes."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    sa = (a + np.swapaxes(a, -1, -2)) / 2
    L = cholesky((b + np.swapaxes(b, -1, -2)) / 2)
    Li = inv(L)
    G = matmul(matmul(Li, sa), np.swapaxes(Li, -1, -2))
    return eigvalsh((G + np.swapaxes(G, -1, -2)) / 2)


def decades(low: int, high: int, per_decade: int) -> np.ndarray:
    """10^(low + k / per_decade) for k = 0 .. (high - low) per_decade, each the double nearest the exact power
    (np.geomspace's, through NumPy's pow, follow the CPU in their last bits)."""
    with mpmath.workprec(PREC):
        return np.array([float(mpmath.power(10, mpmath.mpf(low) + mpmath.mpf(k) / per_decade)) for k in range((high - low) * per_decade + 1)])


def norm(x: np.ndarray, axis: int = -1) -> np.ndarray:
    """Euclidean norm along ``axis``, the squares summed in index order."""
    x = np.moveaxis(np.asarray(x, dtype=float), axis, -1)
    acc = x[..., 0] * x[..., 0]
    for k in range(1, x.shape[-1]):
        acc = acc + x[..., k] * x[..., k]
    return np.sqrt(acc)


__all__ = ["PREC", "cholesky", "cos", "decades", "eigvalsh", "einsum", "exp", "gen_eigvalsh", "inv", "ipow", "matmul", "norm", "power", "sin", "solve", "tan"]
