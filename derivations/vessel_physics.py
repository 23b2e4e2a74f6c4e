"""Physics validation of a vessel file: positive definiteness, damping and the operating envelope.

The checks raise :class:`~derivations.vessel_schema.VesselError` through the file's
:class:`~derivations.vessel_schema.Checker`, naming the key at fault. sym(D(nu)) is
checked at nu = 0 and at seeded velocities within the operating envelope (and, for a
file with ``dissipative: false``, on a grid over it as well). Between the samples, the
interval branch and bound of :mod:`derivations.bounds` searches the envelope box for a
point where sym(D(nu)) is not positive semi-definite; a point it finds is checked in exact
rational arithmetic before the file is refused (:func:`check_damping_envelope`).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import reproducible as rp
from .bounds import diagonal_nonnegative, envelope_box, exact_at, negative_direction, prove_psd
from .kinematics import NU_NAMES
from .numeric import reproducible_lambdify
from .vessel_schema import Checker

#: Velocity ranges (m/s, rad/s) over which sym(D(nu)) is required to be positive definite.
#: (defaults; a vessel file may narrow them with operating_envelope: {speed, rate}).
LINEAR_SPEED_RANGE = 5.0
ANGULAR_RATE_RANGE = 2.0
DAMPING_SAMPLES = 200
SYMMETRY_RTOL = 1e-9


def to_numpy(m: sp.Matrix) -> np.ndarray:
    """A numeric SymPy matrix as a float array."""
    return np.array(m.tolist(), dtype=float)


def require_symmetric(chk: Checker, m: np.ndarray, key: str) -> None:
    """``m`` equals its transpose to within a relative ``SYMMETRY_RTOL``."""
    scale = max(float(np.max(np.abs(m))), 1e-300)
    asym = np.abs(m - m.T)
    if np.max(asym) > SYMMETRY_RTOL * scale:
        i, j = np.unravel_index(int(np.argmax(asym)), m.shape)
        raise chk.fail(key, f"not symmetric: [{i}][{j}] = {m[i, j]:g} but [{j}][{i}] = {m[j, i]:g}")


def require_spd(chk: Checker, m: np.ndarray, key: str, what: str = "") -> None:
    """``m`` is symmetric and positive definite (its smallest eigenvalue clear of zero)."""
    require_symmetric(chk, m, key)
    eig = np.linalg.eigvalsh((m + m.T) / 2)
    scale = max(float(np.max(np.abs(eig))), 1e-300)
    if eig[0] <= 1e-12 * scale:
        kind = "singular" if abs(eig[0]) <= 1e-12 * scale else "indefinite"
        raise chk.fail(key, f"{what}not positive definite ({kind}: smallest eigenvalue {eig[0]:.6g})")


def velocity_samples(dof: int, count: int, envelope: tuple[float, float]) -> np.ndarray:
    """nu = 0 followed by ``count`` seeded velocities with |linear| <= envelope[0] m/s, |angular| <= envelope[1] rad/s."""
    rng = np.random.default_rng(20240611)
    half = dof // 2 if dof == 6 else 2
    scale = np.array([envelope[0]] * half + [envelope[1]] * (dof - half))
    return np.vstack([np.zeros(dof), rng.uniform(-1.0, 1.0, size=(count, dof)) * scale])


#: Levels per axis of the grid over the operating envelope (fractions of its half-widths).
ENVELOPE_GRID_LEVELS = (-1.0, -0.5, 0.0, 0.5, 1.0)


def envelope_grid(dof: int, envelope: tuple[float, float]) -> np.ndarray:
    """The 5^dof points of a grid over the operating-envelope box of nu: corners, edges and faces included.

    Damping entries grow with |nu_j|, so the worst deficit of sym D(nu) tends to sit where some
    velocities are zero and others extreme (CyberShip II: v = 0, |r| = max), which random samples miss.
    """
    half = dof // 2 if dof == 6 else 2
    scale = np.array([envelope[0]] * half + [envelope[1]] * (dof - half))
    levels = np.array(np.meshgrid(*[ENVELOPE_GRID_LEVELS] * dof, indexing="ij")).reshape(dof, -1).T
    return levels * scale


def check_damping(chk: Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], semidefinite_at_rest: bool) -> None:
    """sym(D(nu)) > 0 at nu = 0 and at seeded samples of nu within the operating envelope.

    With ``semidefinite_at_rest`` (a source that gives no linear damping in some DOF), sym(D(0)) need
    only be positive semi-definite; it must still be positive definite at every sampled nu != 0.
    """
    for where, Dn in damping_samples(chk, D, nu, envelope):
        eig = np.linalg.eigvalsh((Dn + Dn.T) / 2)
        floor = 1e-12 * max(1.0, float(np.max(np.abs(eig))))
        at_rest = where == "nu = 0"
        if semidefinite_at_rest and at_rest:
            if eig[0] < -floor:
                raise chk.fail("damping", f"symmetric part of D(0) is not positive semi-definite (smallest eigenvalue {eig[0]:.6g})")
            continue
        if eig[0] <= floor:
            if at_rest and eig[0] >= -floor:
                hint = "; if the source gives no linear damping in some DOF, set damping.semidefinite_at_rest: true"
            else:
                hint = (
                    "; check the signs of the off-diagonal derivatives; if the published model really is not dissipative"
                    " here, set damping.dissipative: false (Kd must then outweigh it)"
                    if np.all(np.diag(Dn) > 0)
                    else ""
                )
            raise chk.fail(
                "damping",
                f"symmetric part of D(nu) is not positive definite at {where} (smallest eigenvalue {eig[0]:.6g}){hint}",
            )


def damping_samples(
    chk: Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], grid: bool = False
) -> Iterator[tuple[str, np.ndarray]]:
    """(where, D(nu)) at nu = 0 and the seeded envelope samples (and the envelope grid); fails on a non-finite D."""
    f = reproducible_lambdify([list(nu)], D)
    points = velocity_samples(len(nu), DAMPING_SAMPLES, envelope)
    if grid:
        points = np.vstack([points, envelope_grid(len(nu), envelope)])
    for sample in points:
        with np.errstate(all="ignore"):
            Dn = np.asarray(f(sample), dtype=float)
        where = "nu = 0" if not sample.any() else "nu = [" + ", ".join(f"{x:.3g}" for x in sample) + "]"
        if not np.all(np.isfinite(Dn)):
            raise chk.fail("damping", f"D(nu) is not finite at {where}")
        yield where, Dn


def check_non_dissipative(chk: Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float]) -> None:
    """``dissipative: false``: a fitted model whose sym(D(nu)) is indefinite somewhere in the envelope.

    The diagonal of D(nu) must still be positive (a flipped sign is an error, not a model), and the flag must
    be needed: if sym(D(nu)) is positive definite at every sample and the search of :func:`find_negative_damping`
    finds no point where it is not positive semi-definite, the file is asked to drop it. That Kd dominates the
    indefinite part is checked with the gains (:func:`check_damping_injection`).
    """
    indefinite = False
    for where, Dn in damping_samples(chk, D, nu, envelope):
        diag = np.diag(Dn)
        if np.any(diag <= 0):
            i = int(np.argmax(diag <= 0))
            raise chk.fail(
                "damping",
                f"D(nu)[{i}][{i}] = {diag[i]:.6g} is not positive at {where}: the diagonal must damp even with "
                "dissipative: false (sign of the hydrodynamic derivative flipped?)",
            )
        indefinite = indefinite or np.linalg.eigvalsh((Dn + Dn.T) / 2)[0] <= 0
    if not indefinite and find_negative_damping(D, nu, envelope) is None:
        raise chk.fail(
            "damping.dissipative",
            "is false, but sym(D(nu)) is positive definite at every sample and the branch and bound over the "
            "operating envelope finds no point where it is not: remove the key",
        )


def check_damping_injection(chk: Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], Kd: np.ndarray) -> None:
    """With ``dissipative: false``: sym(D(nu)) + sym(Kd) > 0 at nu = 0, every envelope sample and grid point."""
    for where, Dn in damping_samples(chk, D, nu, envelope, grid=True):
        eig = np.linalg.eigvalsh((Dn + Dn.T) / 2 + (Kd + Kd.T) / 2)
        if eig[0] <= 1e-9 * max(1.0, float(np.max(np.abs(eig)))):
            raise chk.fail(
                "controller.Kd",
                f"sym(D(nu)) + Kd is not positive definite at {where} (smallest eigenvalue {eig[0]:.6g}); "
                "with damping.dissipative: false, Kd must outweigh the non-dissipative part of D",
            )


#: Sub-boxes of the operating envelope that the search for a point of negative damping evaluates at most.
SEARCH_BUDGET = 100_000


@dataclass(frozen=True)
class DampingWitness:
    """A velocity of the operating envelope where sym(D(nu)) is not positive semi-definite, checked exactly.

    ``point``: nu (doubles; the check uses their exact rational values). ``matrix``: sym(D(nu)) there, in
    rational arithmetic. ``rows``: the smallest principal submatrix that is already indefinite, and
    ``direction`` an exact vector, zero outside ``rows``, with direction^T matrix direction < 0.
    """

    point: tuple[float, ...]
    matrix: sp.Matrix
    rows: tuple[int, ...]
    direction: sp.Matrix

    @property
    def value(self) -> sp.Rational:
        """direction^T sym(D(nu)) direction, exact and negative."""
        return (self.direction.T * self.matrix * self.direction)[0]


def witness_at(D: sp.Matrix, nu: sp.Matrix, point: tuple[float, ...]) -> DampingWitness | None:
    """The exact check of a candidate point: a :class:`DampingWitness` if sym(D(point)) is not positive
    semi-definite in rational arithmetic (bounds.negative_direction), else None."""
    A = exact_at((D + D.T) / 2, list(nu), point)
    if A is None or negative_direction(A) is None:
        return None
    n = A.rows
    for size in range(1, n + 1):
        for rows in itertools.combinations(range(n), size):
            y = negative_direction(A.extract(list(rows), list(rows)))
            if y is not None:
                x = sp.zeros(n, 1)
                for r, i in enumerate(rows):
                    x[i] = y[r]
                return DampingWitness(tuple(point), A, rows, x)
    raise AssertionError("an indefinite matrix has an indefinite principal submatrix: itself")


def find_negative_damping(D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], budget: int = SEARCH_BUDGET) -> DampingWitness | None:
    """A point of the operating-envelope box where sym(D(nu)) is not positive semi-definite, or None when none is found.

    None without a search when sym(D(0)) is positive semi-definite in rational arithmetic and sym(D(nu)) - sym(D(0))
    is diagonal with non-negative even terms (bounds.diagonal_nonnegative: then there is no such point at all).
    Otherwise the interval branch and bound of bounds.prove_psd searches the box, each failing point it meets checked
    exactly (:func:`witness_at`); the point it returns is checked again here. A search that spends ``budget``, or
    damping without an interval enclosure (a non-integer power), gives None: nothing is found, nothing is refused.
    """
    S = (D + D.T) / 2
    variables = list(nu)
    S0 = exact_at(S, variables, [0.0] * len(variables))
    if S0 is not None and negative_direction(S0) is None and diagonal_nonnegative(S - S.xreplace({s: 0 for s in variables}), variables):
        return None
    lower, upper = envelope_box(len(variables), envelope)
    try:
        proof = prove_psd(S, variables, lower, upper, "the operating envelope", budget, confirm=lambda p: witness_at(D, nu, p) is not None)
    except (ValueError, ZeroDivisionError):
        return None
    return None if proof.counterexample is None else witness_at(D, nu, proof.counterexample)


def describe_velocity(point: tuple[float, ...]) -> str:
    """nu as a message shows it: each component by name, with its unit (m/s or rad/s)."""
    dof = len(point)
    half = 2 if dof == 3 else 3
    return ", ".join(f"{name} = {x!r} {'m/s' if k < half else 'rad/s'}" for k, (name, x) in enumerate(zip(NU_NAMES[dof], point)))


def check_damping_envelope(chk: Checker, parts: dict[str, sp.Matrix], nu: sp.Matrix, envelope: tuple[float, float]) -> None:
    """sym(D(nu)) >= 0 at every nu of the envelope box, as far as the search of :func:`find_negative_damping` finds.

    ``parts``: the damping terms by vessel-file key ("damping.linear", ...), D their sum. A witness is refused
    naming the entry whose term contributes most negatively to x^T sym(D) x at the witness (x the exact vector of
    :class:`DampingWitness`): for a negative diagonal entry, the term of that entry that is negative; for a
    negative 2x2 minor, the coupling term that outweighs the diagonal.
    """
    n = len(nu)
    D = sp.zeros(n, n)
    for part in parts.values():
        D += part
    w = find_negative_damping(D, nu, envelope)
    if w is None:
        return
    x = w.direction
    worst: tuple[sp.Rational, str] | None = None
    for key, part in parts.items():
        P = exact_at(part, list(nu), w.point)
        if P is None:  # a term that is not rational there on its own
            continue
        for i in range(n):
            for j in range(n):
                c = x[i] * P[i, j] * x[j]
                if c < 0 and (worst is None or c < worst[0]):
                    worst = (c, f"{key}[{i}][{j}]")
    A = w.matrix
    if len(w.rows) == 1:
        i = w.rows[0]
        what = f"sym D(nu)[{i}][{i}] = {float(A[i, i]):.6g} < 0"
    elif len(w.rows) == 2:
        i, j = w.rows
        what = f"the 2x2 minor of sym D(nu) in rows {i}, {j} is {float(A[i, i] * A[j, j] - A[i, j] ** 2):.6g} < 0"
    else:
        what = f"x^T sym D(nu) x = {float(w.value):.6g} < 0 for x = [{', '.join(f'{float(e):.4g}' for e in x)}]"
    raise chk.fail(
        worst[1] if worst is not None else "damping",
        f"symmetric part of D(nu) is not positive semi-definite at nu = ({describe_velocity(w.point)}): {what}, "
        "in exact rational arithmetic (a point between the sampled velocities, found by interval branch and bound over "
        "the operating envelope); if the published model really is not dissipative there, set damping.dissipative: false "
        "(Kd must then outweigh it)",
    )


def check_gains(chk: Checker, Lambda: np.ndarray, Pi: np.ndarray, Kd: np.ndarray) -> None:
    """Pi > 0, Kd > 0 and Pi Lambda + Lambda^T Pi > 0: the metric and gains of eq. controllaw-positionmetricinquality."""
    require_spd(chk, Pi, "controller.Pi")
    require_spd(chk, Kd, "controller.Kd")
    eig = np.linalg.eigvalsh(Pi @ Lambda + Lambda.T @ Pi)
    if eig[0] <= 0:
        raise chk.fail("controller.Lambda", f"Pi Lambda + Lambda^T Pi must be positive definite (smallest eigenvalue {eig[0]:.6g})")


def default_integral_gain(Lambda: np.ndarray, Pi: np.ndarray, Kd: np.ndarray) -> np.ndarray:
    """The default integral gain Ki = beta_eta sym(Kd) (controller.Ki absent; docs/integral-action.md).

    beta_eta is the rate of eq. controllaw-positionmetricinquality (:func:`metric_rate_of`). With the
    integrator state z of derivations.integral, the integral loop is M z_ddot + (D + Kd) z_dot + Ki z = ... ;
    its slow root is about Ki / (D + Kd) <= beta_eta, so the integral acts no faster than the position
    loop it extends. Symmetric positive definite whenever Kd is (validated before).
    """
    return metric_rate_of(Lambda, Pi) * (Kd + Kd.T) / 2


#: Largest value accepted for a reference-filter parameter (omega, zeta, limits): keeps every product of the
#: filter far from the float range of the single-precision library.
REFERENCE_VALUE_MAX = 1.0e6
#: Default damping ratio of the reference filter: critical damping (Fossen 2021, ch. 12).
REFERENCE_ZETA_DEFAULT = 1.0


def metric_rate_of(Lambda: np.ndarray, Pi: np.ndarray) -> float:
    """The smallest generalised eigenvalue of (sym(Pi Lambda), Pi): the rate of eq. controllaw-positionmetricinquality,
    positive for gains that pass validation (Pi > 0, Pi Lambda + Lambda^T Pi > 0)."""
    return float(rp.gen_eigvalsh((rp.matmul(Pi, Lambda) + rp.matmul(Lambda.T, Pi)) / 2, Pi)[0])


def default_reference(lambda_diag: list[float], envelope: tuple[float, float], dof: int, metric_rate: float) -> dict[str, tuple[float, ...]]:
    """The defaults of the reference section, derived from the craft.

    omega_i = Lambda_ii / 2: half the convergence rate of phi(eta~) = Lambda eta~, so the desired trajectory is
    slower than the error dynamics of the controllers; where a coupled Lambda has Lambda_ii <= 0, half the rate
    ``metric_rate`` of eq. controllaw-positionmetricinquality instead; zeta_i = 1 (critical damping); the velocity limit is the
    operating envelope (speed for translations, rate for rotations), the velocities over which D(nu) is
    validated; the acceleration limit is omega_i times the velocity limit (the limit speed is reached in 1/omega_i).
    """
    rotation = (False, False, True) if dof == 3 else (False, False, False, True, True, True)
    omega = tuple(float(x) / 2 if x > 0 else metric_rate / 2 for x in lambda_diag)
    vel = tuple(envelope[1] if r else envelope[0] for r in rotation)
    return {
        "omega": omega,
        "zeta": tuple(REFERENCE_ZETA_DEFAULT for _ in range(dof)),
        "velocity_limit": vel,
        "acceleration_limit": tuple(w * v for w, v in zip(omega, vel)),
    }
