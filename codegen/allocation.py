"""The generated control allocator's constants and test cases (docs/allocation.md).

The solver and the problem are :mod:`derivations.allocation`; this module fixes what depends on the target
precision (the stage-1 margin and the tolerances, per significand width) and rounds every constant for a
backend. Test cases are seeded forces tau, inside and outside the attainable set, with the allocation computed
by :func:`derivations.allocation.allocate` in mpmath at :data:`codegen.reference.DPS` digits, once per precision
(the margin differs).
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
import numpy as np
from marine_ph.derivations import reproducible as rp
from marine_ph.derivations.actuation import Actuation
from marine_ph.derivations.allocation import allocate, allocation_data, iteration_bound

from .printing import round_to_bits
from .reference import DPS, seed_for
from .vectors import number_text


@dataclass(frozen=True)
class Precision:
    """The allocator's numerical parameters for one significand width (53: double, 24: float).

    margin: stage 1 works on (1 - margin) Z, so that its result lies inside Z by a relative margin that covers the
    rounding of stage 1, and stage 2 is feasible; violation: a constraint counts as violated when it is off by more
    than this times the scale of its stage (the largest facet offset, the largest |thrust limit|); dependence:
    a constraint whose normal makes a squared sine below this with the span of the active ones gives no primal step;
    out_of_range: tau is outside range(B) (saturated) when |tau - P P^T tau|_inf exceeds this times |tau|_inf.
    """

    bits: int
    margin: float
    violation: float
    dependence: float
    out_of_range: float


PRECISIONS = {
    53: Precision(53, margin=2.0**-30, violation=2.0**-36, dependence=2.0**-80, out_of_range=2.0**-40),
    24: Precision(24, margin=2.0**-14, violation=2.0**-16, dependence=2.0**-34, out_of_range=2.0**-18),
}


@dataclass(frozen=True)
class AllocationConstants:
    """Every number the templates print for one precision (rounded to it, as floats), with the dimensions."""

    n: int
    k: int
    r: int
    m: int
    names: tuple[str, ...]
    B: list[list[float]]
    P: list[list[float]]
    PQ: list[list[float]]
    J1: list[list[float]]
    A: list[list[float]]
    normals: list[list[float]]
    offsets: list[float]
    w_isqrt: list[float]
    u_min: list[float]
    u_max: list[float]
    Q: list[float]
    W: list[float]
    margin: float
    tol1: float  # violation tolerance of stage 1 (N, N m)
    tol2: float  # of stage 2 (N)
    dependence: float
    out_of_range: float
    iterations: tuple[int, int]

    @property
    def full_rank(self) -> bool:
        return self.k == self.n


def _scales(act: Actuation) -> tuple[mpmath.mpf, mpmath.mpf]:
    hmax = max(act.offsets)
    umax = max(max(abs(x) for x in act.u_min), max(abs(x) for x in act.u_max))
    return mpmath.mpf(hmax), mpmath.mpf(repr(float(umax)))


def constants(act: Actuation, bits: int) -> AllocationConstants:
    """The allocator's constants of ``act`` rounded to ``bits`` significand bits."""
    prec = PRECISIONS[bits]
    data = allocation_data(act, prec.margin)
    hmax, umax = _scales(act)

    def rnd(x: object) -> float:
        return round_to_bits(mpmath.mpf(x), bits)

    def mat(rows: list) -> list[list[float]]:
        return [[rnd(x) for x in row] for row in rows]

    return AllocationConstants(
        n=data.n,
        k=data.k,
        r=data.r,
        m=data.m,
        names=act.names,
        B=mat(data.B),
        P=mat(data.P),
        PQ=mat(data.PQ),
        J1=mat(data.J1),
        A=mat(data.A),
        normals=mat(data.normals),
        offsets=[rnd(x) for x in data.offsets],
        w_isqrt=[rnd(x) for x in data.w_isqrt],
        u_min=[rnd(x) for x in data.u_min],
        u_max=[rnd(x) for x in data.u_max],
        Q=[rnd(x) for x in data.Q],
        W=[rnd(x) for x in data.W],
        margin=prec.margin,
        tol1=rnd(prec.violation * hmax),
        tol2=rnd(prec.violation * umax),
        dependence=prec.dependence,
        out_of_range=prec.out_of_range,
        iterations=(iteration_bound(data.k, data.m), iteration_bound(data.r, 2 * data.r)),
    )


def reference_allocation(act: Actuation, tau: list[float], bits: int) -> tuple[list[mpmath.mpf], list[mpmath.mpf], bool]:
    """(u, tau_achieved, saturated) of the allocator of precision ``bits`` at ``tau``, in mpmath at DPS digits."""
    prec = PRECISIONS[bits]
    with mpmath.workdps(DPS):
        data = allocation_data(act, prec.margin)
        hmax, umax = _scales(act)
        tol = (mpmath.mpf(prec.violation) * hmax, mpmath.mpf(prec.violation) * umax, mpmath.mpf(prec.dependence), mpmath.mpf(prec.out_of_range))
        res = allocate(data, [mpmath.mpf(t) for t in tau], tol)
        if res.status != "solved":
            raise ValueError(f"reference allocation did not solve at tau = {tau}: {res.status}")
        return res.u, res.tau_achieved, res.saturated


#: Forces per craft in the generated test program: gauges (fraction of the attainable set along a seeded direction).
GAUGES = (0.0, 0.3, 0.7, 0.95, 1.2, 2.0, 5.0, 40.0)


@dataclass(frozen=True)
class AllocationCase:
    """One test force: tau (doubles, as text) and the reference of each precision (float: at tau rounded to float)."""

    tau: list[str]
    u: dict[int, list[str]]  # bits -> u
    tau_achieved: dict[int, list[str]]
    saturated: dict[int, bool]


def allocation_cases(act: Actuation, name: str) -> list[AllocationCase]:
    """Seeded test forces of ``act``: for each of :data:`GAUGES`, a random direction (within range(B) for every
    other case of a rank-deficient craft, so that attainable forces are tested too) scaled to that gauge."""
    rng = np.random.default_rng(seed_for(name, "allocation_cases"))
    P = np.array([[float(x) for x in row] for row in act.basis]).reshape(act.dof, act.rank)
    out = []
    for j, g in enumerate(GAUGES):
        direction = rng.normal(size=act.dof)
        if act.rank < act.dof and j % 2 == 0:
            direction = rp.matmul(P, rp.matmul(P.T, direction))
        direction /= rp.norm(direction)
        along = float(act.gauge(direction)) if np.isfinite(act.gauge(direction)) else float(act.gauge(rp.matmul(P, rp.matmul(P.T, direction))))
        tau = [float(x) for x in direction * (g / along if along > 0 else g)]
        u, ta, sat = {}, {}, {}
        for bits in PRECISIONS:
            # the float library sees tau rounded to float (a force in range(B) stays there within its rounding)
            uu, tt, ss = reference_allocation(act, tau if bits == 53 else [float(np.float32(x)) for x in tau], bits)
            with mpmath.workdps(DPS):
                u[bits] = [number_text(x) for x in uu]
                ta[bits] = [number_text(x) for x in tt]
            sat[bits] = ss
        out.append(AllocationCase([repr(x) for x in tau], u, ta, sat))
    return out


__all__ = ["PRECISIONS", "AllocationCase", "AllocationConstants", "Precision", "allocation_cases", "constants", "reference_allocation"]
