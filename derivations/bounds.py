"""Proofs of the matrix inequalities behind the certified rates of Corollaries 1 and 2.

The rates of :mod:`derivations.certificates` rest on two inequalities between symmetric
matrices that depend on the state:

- the damping lower bound, sym D(nu) >= D_lb for every nu of the operating envelope
  (eq. controlaw, through Upsilon of eq. feedbackinterconnectionsystemsvariational-flexible);
- the inertial-frame momentum rate, J^-T(eta) D_lb J^-1(eta) + Kd >= beta M_eta(eta) over the
  attitude box, which by the congruence with J (M_eta = J^-T M J^-1, eq. matricesequations-inertial)
  is D_lb - beta M + J^T(eta) Kd J(eta) >= 0.

Lemma 1's inequality (eq. dPBCinequality) reduces to these and to the constant metric inequality
(eq. controllaw-positionmetricinquality): in the body frame Pi_x = diag(Pi, M^-1) is constant,
and in the inertial frame d/dt M_eta^-1 cancels the -M_eta_dot/2 of Upsilon's momentum block.

A matrix inequality A(x) >= 0 over a box is proved in one of two ways.

- Symbolically, where the structure allows it: sym D(nu) - sym D(0) is diagonal and every entry
  is a sum of non-negative multiples of |nu_i|^k and nu_i^(2k) (quadratic and cubic diagonal
  damping). That holds for every nu, not only in the envelope.
- By interval arithmetic with branch and bound: each entry is enclosed over a sub-box by
  interval evaluation of its expression, with every floating-point result widened outward by
  four units in the last place (a bound on the rounding of one IEEE operation and of glibc's
  sin and cos); the enclosure [A_c - R, A_c + R] of the matrix has smallest eigenvalue at least
  lambda_min(A_c) - ||R||_inf - 8 n eps ||A_c||_F (Weyl's inequality, with a bound on the error
  of the symmetric eigensolver). A sub-box whose bound is negative is halved along its widest
  side, until every sub-box is proved, a point is found where the inequality fails, or a budget
  of sub-boxes is spent. A point fails where the enclosure shows it for the whole sub-box
  (lambda_min(A_c) + ||R||_inf + 8 n eps ||A_c||_F < 0, the same bound from above; the point is the
  sub-box centre) or where the evaluation at a sub-box centre is negative.

The same branch and bound also searches for a failing point (``confirm`` given to :func:`prove_psd`):
the damping of a vessel file must have sym D(nu) >= 0 over the whole envelope, and a negative patch
between the sampled velocities is found this way (derivations/vessel_physics.py). The search uses
that A >= 0 holds if and only if S A S >= 0 for a positive diagonal S: each sub-box's enclosure is
scaled by S = diag(1 / sqrt(A_c,ii)), so that a DOF with large damping does not hide a small one,
and its bound is the larger of Weyl's and Gershgorin's (min_i a_ii - sum_{j != i} |a_ij|, which
keeps a decoupled DOF from hiding a coupled one). A sub-box is halved along the variable whose
interval, replaced by its centre, raises the bound most; the centre of every undecided sub-box is
evaluated; a sub-box 2^-40 of the box wide along that variable is not halved further (it stays
undecided). A failing point counts only when ``confirm`` (an exact check in rational arithmetic:
:func:`exact_at` and :func:`negative_direction`) accepts it; one it rejects leaves its sub-box to
be halved further. Without ``confirm`` the proof is as described above.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import reproducible as rp
from .numeric import reproducible_lambdify

EPS = np.finfo(float).eps
#: Outward widening of every interval operation, in units of the result's magnitude.
WIDEN = 4 * EPS
#: Sub-boxes evaluated at most per proof.
BOX_BUDGET = 400_000

Interval = tuple[np.ndarray, np.ndarray]


def _widen(lo: np.ndarray, hi: np.ndarray) -> Interval:
    tiny = np.finfo(float).tiny
    return lo - WIDEN * np.abs(lo) - tiny, hi + WIDEN * np.abs(hi) + tiny


def _const(x: sp.Expr, n: int) -> Interval:
    f = float(x)
    if sp.Rational(f) == x:
        lo = hi = f
    else:
        lo, hi = np.nextafter(f, -np.inf), np.nextafter(f, np.inf)
    return np.full(n, lo), np.full(n, hi)


def _mul(a: Interval, b: Interval) -> Interval:
    p = np.stack([a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]])
    return _widen(p.min(axis=0), p.max(axis=0))


def _abs(a: Interval) -> Interval:
    lo, hi = a
    mag_lo = np.where((lo <= 0) & (hi >= 0), 0.0, np.minimum(np.abs(lo), np.abs(hi)))
    return mag_lo, np.maximum(np.abs(lo), np.abs(hi))


def _ipow(a: Interval, k: int) -> Interval:
    if k == 0:
        return np.ones_like(a[0]), np.ones_like(a[0])
    if k < 0:
        lo, hi = _ipow(a, -k)
        if np.any((lo <= 0) & (hi >= 0)):
            raise ZeroDivisionError("interval division by an interval that contains 0")
        return _widen(1 / hi, 1 / lo)
    if k % 2 == 0:
        m_lo, m_hi = _abs(a)
        lo, hi = m_lo**k, m_hi**k
    else:
        lo, hi = a[0] ** k, a[1] ** k
    # k - 1 multiplications, each within half an ulp
    rel = k * EPS
    return lo - rel * np.abs(lo), hi + rel * np.abs(hi) + np.finfo(float).tiny


def _trig(a: Interval, phase: float) -> Interval:
    """Enclosure of sin(x + phase) over [lo, hi]."""
    lo, hi = a
    s_lo, s_hi = np.sin(lo + phase), np.sin(hi + phase)
    out_lo, out_hi = np.minimum(s_lo, s_hi), np.maximum(s_lo, s_hi)
    # sin(x + phase) reaches +1 at x = pi/2 - phase + 2 k pi and -1 at x = -pi/2 - phase + 2 k pi
    k_max = np.ceil((lo + phase - np.pi / 2) / (2 * np.pi))
    has_max = np.pi / 2 - phase + 2 * np.pi * k_max <= hi
    k_min = np.ceil((lo + phase + np.pi / 2) / (2 * np.pi))
    has_min = -np.pi / 2 - phase + 2 * np.pi * k_min <= hi
    out_hi = np.where(has_max | (hi - lo >= 2 * np.pi), 1.0, out_hi)
    out_lo = np.where(has_min | (hi - lo >= 2 * np.pi), -1.0, out_lo)
    lo_w, hi_w = _widen(out_lo, out_hi)
    return np.maximum(lo_w, -1.0), np.minimum(hi_w, 1.0)


def interval_eval(expr: sp.Expr, box: dict[sp.Symbol, Interval], n: int, memo: dict[sp.Expr, Interval] | None = None) -> Interval:
    """An enclosure of ``expr`` over each of ``n`` boxes (Add, Mul, integer Pow, Abs, sin, cos, tan, numbers).

    ``memo`` (optional) keeps the enclosure of each subexpression over this ``box``, for the entries of one matrix
    over the same boxes: a subexpression met again (sin(phi) in many terms) is not enclosed again, and its
    enclosure is the one computed the first time, so the result is the same with or without it."""
    if memo is None:
        memo = {}
    hit = memo.get(expr)
    if hit is None:
        hit = memo[expr] = _interval_eval(expr, box, n, memo)
    return hit


def _interval_eval(expr: sp.Expr, box: dict[sp.Symbol, Interval], n: int, memo: dict[sp.Expr, Interval]) -> Interval:
    if expr.is_Number:
        return _const(expr, n)
    if expr.is_Symbol:
        return box[expr]
    if expr.is_Add:
        terms = [interval_eval(t, box, n, memo) for t in expr.args]
        return _widen(np.sum([t[0] for t in terms], axis=0), np.sum([t[1] for t in terms], axis=0))
    if expr.is_Mul:
        acc = interval_eval(expr.args[0], box, n, memo)
        for t in expr.args[1:]:
            acc = _mul(acc, interval_eval(t, box, n, memo))
        return acc
    if expr.is_Pow and expr.exp.is_Integer:
        return _ipow(interval_eval(expr.base, box, n, memo), int(expr.exp))
    if isinstance(expr, sp.Abs):
        return _abs(interval_eval(expr.args[0], box, n, memo))
    if isinstance(expr, sp.sin):
        return _trig(interval_eval(expr.args[0], box, n, memo), 0.0)
    if isinstance(expr, sp.cos):
        return _trig(interval_eval(expr.args[0], box, n, memo), np.pi / 2)
    if isinstance(expr, sp.tan):
        return interval_eval(sp.sin(expr.args[0]) * sp.cos(expr.args[0]) ** -1, box, n, memo)
    raise ValueError(f"no interval enclosure for {type(expr).__name__}: {expr}")


@dataclass(frozen=True)
class Proof:
    """The outcome of a proof of A(x) >= 0 over a box.

    ``proved``: True when every point of the box satisfies it. ``method``: "symbolic" or
    "interval branch and bound". ``boxes``: sub-boxes evaluated. ``margin``: the smallest
    proved lower bound of lambda_min over the final sub-boxes (interval method; in a search,
    of the diagonally scaled matrices). ``counterexample``: a point where lambda_min(A) < 0, if
    one was met, with ``failure`` saying how: "enclosure" (the enclosure of a sub-box shows
    lambda_min < 0 over all of it; the point is the sub-box centre) or "point" (the evaluation at
    the sub-box centre is negative). ``confirmed``: the ``confirm`` check of the search accepted it.
    """

    proved: bool
    method: str
    domain: str
    boxes: int = 0
    margin: float = float("nan")
    counterexample: tuple[float, ...] | None = None
    failure: str = ""
    confirmed: bool = False


def _weyl(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """lambda_min of the centre of the symmetric interval matrices [lo, hi] (batched) and the allowance around it
    that holds every matrix of the enclosure: the radius's largest row sum (Weyl's inequality) and a bound on the
    error of the symmetric eigensolver."""
    n = lo.shape[-1]
    center = (lo + hi) / 2
    center = (center + np.swapaxes(center, -1, -2)) / 2
    radius = np.maximum(hi - center, center - lo)
    radius = np.maximum(radius, np.swapaxes(radius, -1, -2)) * (1 + WIDEN)
    lam = np.linalg.eigvalsh(center)[..., 0]
    frob = np.sqrt(np.sum(center**2, axis=(-1, -2)))
    return lam, radius.sum(axis=-1).max(axis=-1) * (1 + WIDEN) + 8 * n * EPS * frob


def _lambda_min_lower(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rigorous lower bound of lambda_min over the symmetric interval matrices [lo, hi] (batched)."""
    lam, allowance = _weyl(lo, hi)
    return lam - allowance


def _lambda_min_upper(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rigorous upper bound of lambda_min over the symmetric interval matrices [lo, hi] (batched): below 0, every
    matrix of the enclosure fails (Weyl's inequality from above, with the allowance of :func:`_lambda_min_lower`)."""
    lam, allowance = _weyl(lo, hi)
    return lam + allowance


def _gershgorin_lower(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rigorous lower bound of lambda_min over the symmetric interval matrices [lo, hi] (batched) by Gershgorin's
    theorem: min_i (a_ii - sum_{j != i} |a_ij|). The row sum of the n magnitudes is within (n - 1) eps/2 of its value
    times that sum, the subtraction of the diagonal one within eps/2 of the result; each is added, doubled."""
    n = lo.shape[-1]
    mag = np.maximum(np.abs(lo), np.abs(hi))
    mag = np.maximum(mag, np.swapaxes(mag, -1, -2))
    diag = np.diagonal(lo, axis1=-2, axis2=-1)
    total = mag.sum(axis=-1)
    off = total - np.diagonal(mag, axis1=-2, axis2=-1)
    off = off * (1 + 2 * EPS) + total * (n * EPS)
    g = diag - off
    return (g - np.abs(g) * EPS - np.finfo(float).tiny).min(axis=-1)


def _enclose(entries: list[tuple[int, int, sp.Expr]], variables: Sequence[sp.Symbol], lo: np.ndarray, hi: np.ndarray, n: int) -> Interval:
    """Enclosures [M_lo, M_hi] (batched) of the symmetric matrix with upper-triangle ``entries`` over the boxes [lo, hi]."""
    box = {v: (lo[:, k], hi[:, k]) for k, v in enumerate(variables)}
    M_lo = np.zeros((len(lo), n, n))
    M_hi = np.zeros((len(lo), n, n))
    memo: dict[sp.Expr, Interval] = {}  # the entries' common subexpressions, over these boxes
    for i, j, e in entries:
        e_lo, e_hi = interval_eval(e, box, len(lo), memo)
        M_lo[:, i, j] = M_lo[:, j, i] = e_lo
        M_hi[:, i, j] = M_hi[:, j, i] = e_hi
    return M_lo, M_hi


def prove_psd(
    A: sp.Matrix,
    variables: Sequence[sp.Symbol],
    lower: Sequence[float],
    upper: Sequence[float],
    domain: str,
    budget: int = BOX_BUDGET,
    confirm: Callable[[tuple[float, ...]], bool] | None = None,
) -> Proof:
    """Prove that the symmetric part of ``A`` (entries in ``variables``) is positive semidefinite over the box.

    With ``confirm``, search for a failing point instead (see the module's docstring): a point counts as a
    counterexample only when ``confirm(point)`` is True, and the proof then carries ``confirmed``."""
    A = (A + A.T) / 2
    n = A.shape[0]
    entries = [(i, j, sp.expand(A[i, j])) for i in range(n) for j in range(i, n)]
    if confirm is not None:
        return _search(entries, variables, lower, upper, domain, budget, confirm, n)
    point = reproducible_lambdify(list(variables), A)
    lo = np.array([lower], dtype=float)
    hi = np.array([upper], dtype=float)
    scale = np.maximum(hi[0] - lo[0], 1e-300)
    count = 0
    margin = np.inf
    while len(lo):
        count += len(lo)
        if count > budget:
            return Proof(False, "interval branch and bound", domain, count, margin)
        M_lo, M_hi = _enclose(entries, variables, lo, hi, n)
        bound = _lambda_min_lower(M_lo, M_hi)
        done = bound >= 0
        if np.any(done):
            margin = min(margin, float(bound[done].min()))
        lo, hi = lo[~done], hi[~done]
        if not len(lo):
            break
        mid = (lo + hi) / 2
        failing = _lambda_min_upper(M_lo[~done], M_hi[~done]) < 0
        if np.any(failing):
            k = int(np.argmax(failing))
            return Proof(False, "interval branch and bound", domain, count, margin, tuple(float(x) for x in mid[k]), "enclosure")
        at_mid = np.array([np.linalg.eigvalsh(np.array(point(*c), dtype=float))[0] for c in mid[:64]])
        if np.any(at_mid < 0):
            k = int(np.argmax(at_mid < 0))
            return Proof(False, "interval branch and bound", domain, count, margin, tuple(float(x) for x in mid[k]), "point")
        axis = np.argmax((hi - lo) / scale, axis=1)
        lo, hi = _halve(lo, hi, mid, axis)
    return Proof(True, "interval branch and bound", domain, count, margin)


def _halve(lo: np.ndarray, hi: np.ndarray, mid: np.ndarray, axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each box [lo, hi] halved at ``mid`` along its ``axis``: the left halves, then the right halves."""
    rows = np.arange(len(lo))
    left_hi = hi.copy()
    left_hi[rows, axis] = mid[rows, axis]
    right_lo = lo.copy()
    right_lo[rows, axis] = mid[rows, axis]
    return np.concatenate([lo, right_lo]), np.concatenate([left_hi, hi])


#: Smallest centre diagonal entry, relative to the largest, that :func:`_scaling` scales by its own size.
SCALING_FLOOR = 1e-12


def _scaling(M_lo: np.ndarray, M_hi: np.ndarray) -> np.ndarray:
    """The factors s_i s_j of S = diag(s), s_i = 1 / sqrt(centre_ii); a centre diagonal entry at or below
    SCALING_FLOOR times the largest one (zero, negative) is scaled as the largest (1 when none is positive)."""
    diag = (np.diagonal(M_lo, axis1=1, axis2=2) + np.diagonal(M_hi, axis1=1, axis2=2)) / 2
    top = diag.max(axis=1, keepdims=True)
    top = np.where(top > 0, top, 1.0)
    s = 1 / np.sqrt(np.where(diag > SCALING_FLOOR * top, diag, top))
    return s[:, :, None] * s[:, None, :]


def _scaled(M_lo: np.ndarray, M_hi: np.ndarray, f: np.ndarray) -> Interval:
    """An enclosure of S M S for S = diag(s) (positive, ``f`` = s_i s_j): two roundings per entry, widened outward."""
    return _widen(M_lo * f, M_hi * f)


#: Failing points that the search checks with ``confirm`` per round of halving, the most negative first.
CONFIRM_PER_ROUND = 4
#: Width, relative to the box, below which the search halves a sub-box no further (it stays undecided): where
#: lambda_min(A) touches 0 without going below it, no sub-box around the point is ever proved.
SEARCH_RESOLUTION = 2.0**-40


def _search(
    entries: list[tuple[int, int, sp.Expr]],
    variables: Sequence[sp.Symbol],
    lower: Sequence[float],
    upper: Sequence[float],
    domain: str,
    budget: int,
    confirm: Callable[[tuple[float, ...]], bool],
    n: int,
) -> Proof:
    """The branch and bound of :func:`prove_psd` as a search for a failing point that ``confirm`` accepts."""
    lo = np.array([lower], dtype=float)
    hi = np.array([upper], dtype=float)
    scale = np.maximum(hi[0] - lo[0], 1e-300)
    count = 0
    undecided = 0
    margin = np.inf
    method = "interval branch and bound"
    while len(lo):
        count += len(lo)
        if count > budget:
            return Proof(False, method, domain, count, margin)
        M_lo, M_hi = _enclose(entries, variables, lo, hi, n)
        f = _scaling(M_lo, M_hi)
        S_lo, S_hi = _scaled(M_lo, M_hi, f)
        bound = np.maximum(_lambda_min_lower(S_lo, S_hi), _gershgorin_lower(S_lo, S_hi))
        done = bound >= 0
        if np.any(done):
            margin = min(margin, float(bound[done].min()))
        keep = ~done
        lo, hi, f = lo[keep], hi[keep], f[keep]
        if not len(lo):
            break
        S_lo, S_hi = S_lo[keep], S_hi[keep]
        mid = (lo + hi) / 2
        P_lo, P_hi = _scaled(*_enclose(entries, variables, mid, mid, n), f)
        at_mid = _lambda_min_upper(P_lo, P_hi)
        for k in [int(k) for k in np.argsort(at_mid, kind="stable")[:CONFIRM_PER_ROUND] if at_mid[k] < 0]:
            c = tuple(float(x) for x in mid[k])
            if confirm(c):
                whole = _lambda_min_upper(S_lo[k : k + 1], S_hi[k : k + 1])[0] < 0
                return Proof(False, method, domain, count, margin, c, "enclosure" if whole else "point", True)
        # the variable whose interval, replaced by its centre, raises the bound most (a choice, not a proof:
        # the products with s_i s_j are not widened here)
        raised = np.zeros(lo.shape)
        for k in range(len(variables)):
            lo_k, hi_k = lo.copy(), hi.copy()
            lo_k[:, k] = hi_k[:, k] = mid[:, k]
            R_lo, R_hi = _enclose(entries, variables, lo_k, hi_k, n)
            R_lo, R_hi = R_lo * f, R_hi * f
            raised[:, k] = np.maximum(_lambda_min_lower(R_lo, R_hi), _gershgorin_lower(R_lo, R_hi))
        raised -= raised.min(axis=1, keepdims=True)
        widest = np.argmax((hi - lo) / scale, axis=1)
        axis = np.where(raised.max(axis=1) > 0, np.argmax(raised, axis=1), widest)
        # a sub-box already SEARCH_RESOLUTION of the box wide along its axis is left undecided
        fine = (hi - lo)[np.arange(len(lo)), axis] < SEARCH_RESOLUTION * scale[axis]
        undecided += int(fine.sum())
        lo, hi = _halve(lo[~fine], hi[~fine], mid[~fine], axis[~fine])
    return Proof(undecided == 0, method, domain, count, margin)


def _nonnegative_even(term: sp.Expr, variables: Sequence[sp.Symbol]) -> bool:
    """True when ``term`` is c * prod(|v|^k or v^(2k)) with a number c >= 0."""
    coeff, factors = term.as_coeff_mul()
    if not (coeff.is_Number and coeff >= 0):
        return False
    for f in factors:
        base, exp = f.as_base_exp()
        if not (exp.is_Integer and exp > 0):
            return False
        if isinstance(base, sp.Abs) and base.args[0] in variables:
            continue
        if base in variables and int(exp) % 2 == 0:
            continue
        return False
    return True


def diagonal_nonnegative(excess: sp.Matrix, variables: Sequence[sp.Symbol]) -> bool:
    """Symbolic proof that ``excess`` >= 0 for every value of ``variables``: diagonal, each entry a sum of even non-negative terms."""
    n = excess.shape[0]
    for i in range(n):
        for j in range(n):
            e = sp.expand(excess[i, j])
            if i != j:
                if e != 0:
                    return False
                continue
            if e != 0 and not all(_nonnegative_even(t, variables) for t in sp.Add.make_args(e)):
                return False
    return True


def envelope_box(dof: int, envelope: tuple[float, float]) -> tuple[list[float], list[float]]:
    """The operating-envelope box of nu: |linear| <= envelope[0] m/s, |angular| <= envelope[1] rad/s (3 DOF: u, v linear, r angular)."""
    half = 2 if dof == 3 else 3
    scale = [envelope[0]] * half + [envelope[1]] * (dof - half)
    return [-s for s in scale], list(scale)


def prove_damping_bound(D: sp.Matrix, nu: Sequence[sp.Symbol], D_lb: np.ndarray, envelope: tuple[float, float]) -> Proof:
    """Prove sym D(nu) >= D_lb (eq. controlaw's damping term): symbolically for all nu when the structure allows, else over the envelope box."""
    n = D.shape[0]
    D0 = np.array(D.xreplace({s: 0 for s in nu}).tolist(), dtype=float)
    if np.array_equal(D_lb, (D0 + D0.T) / 2):
        excess = (D + D.T) / 2 - (D + D.T).xreplace({s: 0 for s in nu}) / 2
        if diagonal_nonnegative(excess, nu):
            return Proof(True, "symbolic", "every nu (diagonal non-negative quadratic and cubic terms)")
    lb = sp.Matrix(n, n, lambda i, j: sp.Rational(float(D_lb[i, j])))
    lower, upper = envelope_box(n, envelope)
    domain = f"|linear velocity| <= {envelope[0]:g} m/s, |angular rate| <= {envelope[1]:g} rad/s"
    # D_lb enters as the exact rational of each double; a bound proved for it holds for the double itself
    return prove_psd((D + D.T) / 2 - lb, nu, lower, upper, domain)


def attitude_box(dof: int, theta_max: float) -> tuple[list[float], list[float]]:
    """psi in [-pi, pi] (3 DOF); phi, psi in [-pi, pi] and |theta| <= theta_max (6 DOF)."""
    if dof == 3:
        return [-np.pi], [np.pi]
    return [-np.pi, -theta_max, -np.pi], [np.pi, theta_max, np.pi]


def constant_psd_margin(A: sp.Matrix) -> float:
    """A rigorous lower bound of lambda_min(sym A) for a matrix of numbers."""
    n = A.shape[0]
    lo = np.zeros((1, n, n))
    hi = np.zeros((1, n, n))
    for i in range(n):
        for j in range(n):
            e_lo, e_hi = _const((A[i, j] + A[j, i]) / 2, 1)
            lo[0, i, j], hi[0, i, j] = e_lo[0], e_hi[0]
    return float(_lambda_min_lower(lo, hi)[0])


def exact_matrix(A: np.ndarray) -> sp.Matrix:
    """The exact rational value of each double of ``A``."""
    return sp.Matrix(A.shape[0], A.shape[1], lambda i, j: sp.Rational(float(A[i, j])))


def exact_at(A: sp.Matrix, variables: Sequence[sp.Symbol], point: Sequence[float]) -> sp.Matrix | None:
    """``A`` at ``point`` in exact rational arithmetic: each coordinate is the exact rational of its double, and so is
    each floating-point number of ``A``. None when an entry is not a rational number there (a non-integer power)."""
    exact = {f: sp.Rational(f) for f in A.atoms(sp.Float)}
    B = (A.xreplace(exact) if exact else A).xreplace({v: sp.Rational(float(x)) for v, x in zip(variables, point)})
    return B if all(e.is_Rational for e in B) else None


def negative_direction(A: sp.Matrix) -> sp.Matrix | None:
    """An exact vector x with x^T A x < 0 for a symmetric matrix of rational numbers, or None when A is positive
    semidefinite: symmetric elimination in rational arithmetic, which decides it exactly.

    A negative diagonal entry a_ii gives x = e_i. A zero diagonal entry a_ii with a_ij != 0 gives
    x = e_j - (a_jj + 1) / (2 a_ij) e_i, with x^T A x = -1. Otherwise the largest diagonal entry a_kk > 0 is the
    pivot: A is positive semidefinite if and only if the Schur complement S = A_rr - a_rk a_kr / a_kk is, and a
    vector y with y^T S y < 0 extends to x = (y, -a_kr y / a_kk) with x^T A x = y^T S y.
    """
    n = A.rows
    x = sp.zeros(n, 1)
    for i in range(n):
        if A[i, i] < 0:
            x[i] = 1
            return x
    for i in range(n):
        if A[i, i] == 0:
            for j in range(n):
                if j != i and A[i, j] != 0:
                    x[j] = 1
                    x[i] = -(A[j, j] + 1) / (2 * A[i, j])
                    return x
    if n == 0 or max(A[i, i] for i in range(n)) == 0:
        return None  # every row is zero
    k = max(range(n), key=lambda i: A[i, i])
    rest = [i for i in range(n) if i != k]
    if not rest:
        return None
    a = A.extract(rest, [k])
    y = negative_direction(A.extract(rest, rest) - a * a.T / A[k, k])
    if y is None:
        return None
    for r, i in enumerate(rest):
        x[i] = y[r]
    x[k] = -(a.T * y)[0] / A[k, k]
    return x


def kd_attitude_floor(Kd: np.ndarray, theta_max: float) -> np.ndarray:
    """A constant lower bound B of J^T(eta) Kd J(eta) over every roll and heading and |theta| <= theta_max (6 DOF).

    J = diag(R, T) with R orthogonal, so R^T K11 R >= lambda_min(K11) I; the columns of T^-1 are unit
    vectors with T^-T T^-1 = [[1, 0, -s], [0, 1, 0], [-s, 0, 1]] (s = sin theta), so
    T^T K22 T >= lambda_min(K22) / (1 + |sin theta|) I. When Kd couples the two blocks,
    J^T Kd J >= lambda_min(Kd) sigma_min(J)^2 I with sigma_min(J)^2 = 1 / (1 + sin theta_max).
    Each lambda_min is the rigorous lower bound of :func:`constant_psd_margin` (which stays a bound for an
    ill-conditioned Kd, where the floating-point eigenvalue's error exceeds any relative rounding allowance), and
    the product with the shrink factor is rounded down, so that B is a lower bound of the exact one.
    """
    Ks = (Kd + Kd.T) / 2
    shrink = 1 / (1 + np.sin(theta_max))
    down = 1 - 1e-12
    if np.any(Ks[:3, 3:] != 0):
        return np.eye(6) * constant_psd_margin(exact_matrix(Ks)) * shrink * down
    k1 = constant_psd_margin(exact_matrix(Ks[:3, :3])) * down
    k2 = constant_psd_margin(exact_matrix(Ks[3:, 3:])) * shrink * down
    return np.diag([k1] * 3 + [k2] * 3)


def prove_inertial_rate(
    J: sp.Matrix, angles: Sequence[sp.Symbol], M: np.ndarray, D_lb: np.ndarray, Kd: np.ndarray, beta: float, theta_max: float
) -> Proof:
    """Prove J^-T D_lb J^-1 + Kd >= beta M_eta(eta) over the attitude box, as D_lb - beta M + J^T Kd J >= 0 (eq. trackingrate-inertial).

    3 DOF: interval branch and bound over the heading. 6 DOF: J^T Kd J >= :func:`kd_attitude_floor`,
    and the constant matrix D_lb - beta M + floor >= 0 by the rigorous eigenvalue bound.
    """
    n = J.shape[0]
    Dl = (D_lb + D_lb.T) / 2
    if n == 3:
        A = exact_matrix(Dl) - sp.Rational(float(beta)) * exact_matrix(M) + J.T * exact_matrix((Kd + Kd.T) / 2) * J
        lower, upper = attitude_box(n, theta_max)
        return prove_psd(A, angles, lower, upper, "every heading")
    floor = kd_attitude_floor(Kd, theta_max)
    A = exact_matrix(Dl) - sp.Rational(float(beta)) * exact_matrix(M) + exact_matrix(floor)
    margin = constant_psd_margin(A)
    domain = f"every roll and heading, |theta| <= {np.rad2deg(theta_max):.0f} deg"
    return Proof(margin >= 0, "attitude-free bound of J^T Kd J", domain, 1, margin)


def inertial_rate_candidate(M: np.ndarray, D_lb: np.ndarray, Kd: np.ndarray, theta_max: float) -> float:
    """The largest beta with D_lb + floor >= beta M (6 DOF): the smallest generalised eigenvalue, slightly reduced for the proof."""
    A = (D_lb + D_lb.T) / 2 + kd_attitude_floor(Kd, theta_max)
    return float(rp.gen_eigvalsh(A, M)[0]) * (1 - 1e-9)


def largest_proved(prove: Callable[[float], Proof], target: float, floor: float = 0.0) -> tuple[float, Proof]:
    """The largest rate in a decreasing ladder from ``target`` for which ``prove(rate)`` succeeds, with its proof."""
    last = None
    for factor in (1.0, 1 - 1e-3, 1 - 1e-2, 0.95, 0.9, 0.8, 0.5, 0.25):
        rate = target * factor
        if rate <= floor:
            break
        last = prove(rate)
        if last.proved:
            return rate, last
    return 0.0, last if last is not None else Proof(False, "none", "")
