"""Actuation of a craft with thrusters: the thrust configuration matrix B and the attainable set Z = {B u : u_min <= u <= u_max}.

A thruster i at position r_i in {b} pushing with thrust u_i (N) along the unit direction d_i gives the
generalized force tau = B u (Fossen 2021, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed.,
ch. 11, tau = T(alpha) K u with fixed directions and K = I, u in N). B is derived exactly from the vessel file;
everything numeric (its singular values, a basis of its range, the facets of Z) is computed in mpmath at
:data:`DIGITS` digits and is therefore the same on every machine.

Z is a zonotope: the Minkowski sum of the segments [u_min_i, u_max_i] b_i of the columns b_i of B. It lies in
range(B) (dimension k = rank B); in the coordinates beta = P^T b of an orthonormal basis P of range(B), it is
full-dimensional, and its facets are the hyperplanes spanned by k - 1 of the generators P^T b_i (the cofactor
vector of those k - 1 columns is the facet normal n, and the offset is the support function
h_Z(n) = sum_i max(u_min_i n.P^T b_i, u_max_i n.P^T b_i)). So Z = {P beta : N beta <= h}, which turns the first
stage of the allocation (the attainable force closest to tau, docs/allocation.md) into a strictly convex
problem over beta.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import mpmath
import numpy as np
import sympy as sp

from . import reproducible as rp
from .model import Model
from .simulation import scenario
from .vessel_types import Thruster, Vessel

#: Digits of the numeric geometry (singular values, range basis, facets).
DIGITS = 50
#: A set of k - 1 generators spans a facet when its cofactor vector is longer than this, relative to the product of
#: the generators' lengths (smaller: degenerate within rounding of the vessel file's numbers, no facet of its own).
FACET_TOLERANCE = mpmath.mpf("1e-12")
#: Two facet normals closer than this (unit vectors) are one facet; the larger offset is kept (Z stays inside).
MERGE_TOLERANCE = mpmath.mpf("1e-9")
#: A singular value below this, relative to the largest, counts as zero in the rank of B.
RANK_TOLERANCE = mpmath.mpf("1e-12")


def thrust_configuration(dof: int, thrusters: tuple[Thruster, ...]) -> sp.Matrix:
    """The thrust configuration matrix B (dof x r) of fixed thrusters, tau = B u (Fossen 2021, ch. 11).

    6 DOF: column i is [d_i; r_i x d_i] (force and moment about the origin of {b}); 3 DOF (surge, sway, yaw):
    [dx_i, dy_i, x_i dy_i - y_i dx_i].
    """
    cols = []
    for t in thrusters:
        if dof == 6:
            d, r = sp.Matrix(t.direction), sp.Matrix(t.position)
            cols.append(d.col_join(r.cross(d)))
        else:
            (x, y), (dx, dy) = t.position, t.direction
            cols.append(sp.Matrix([dx, dy, x * dy - y * dx]))
    return sp.Matrix.hstack(*cols)


@dataclass(frozen=True)
class Actuation:
    """B, the bounds and weights of one craft's thrusters, and the geometry of its attainable set (all in N, N m)."""

    dof: int
    names: tuple[str, ...]
    B: sp.Matrix  # exact, dof x r
    u_min: tuple[float, ...]
    u_max: tuple[float, ...]
    Q: tuple[float, ...]
    W: tuple[float, ...]
    time_constants: tuple[float | None, ...]
    rank: int
    singular_values: tuple[mpmath.mpf, ...]  # of B, largest first (dof of them)
    basis: tuple[tuple[mpmath.mpf, ...], ...]  # P: dof rows, rank columns, orthonormal, spanning range(B)
    normals: tuple[tuple[mpmath.mpf, ...], ...]  # facets of Z in beta = P^T b: unit normals (rank entries each)
    offsets: tuple[mpmath.mpf, ...]  # and their offsets h: Z = {P beta : normals beta <= offsets}

    @property
    def r(self) -> int:
        return len(self.names)

    @property
    def fully_actuated(self) -> bool:
        return self.rank == self.dof

    @property
    def condition(self) -> float:
        """sigma_max / sigma_min of B over its range (the nonzero singular values)."""
        return float(self.singular_values[0] / self.singular_values[self.rank - 1])

    def numeric(self) -> dict[str, np.ndarray]:
        """B, P, N and h as float64 arrays (rounded from the exact or DIGITS-digit values)."""
        return {
            "B": np.array(self.B.evalf(DIGITS).tolist(), dtype=float),
            "P": np.array([[float(x) for x in row] for row in self.basis]).reshape(self.dof, self.rank),
            "N": np.array([[float(x) for x in row] for row in self.normals]).reshape(len(self.normals), self.rank),
            "h": np.array([float(x) for x in self.offsets]),
        }

    def unreachable(self) -> tuple[int, ...]:
        """The DOFs i whose unit force e_i is outside range(B): no thrust pushes them alone."""
        P = mpmath.matrix([list(row) for row in self.basis]) if self.rank else mpmath.zeros(self.dof, 1)
        out = []
        for i in range(self.dof):
            resid = 1 - sum(P[i, j] ** 2 for j in range(self.rank))
            if resid > mpmath.mpf("1e-20"):
                out.append(i)
        return tuple(out)

    def authority(self) -> list[tuple[float, float]]:
        """Per DOF, the largest pure force or moment attainable along +e_i and -e_i (0 where e_i is not in range(B)):
        max t such that t e_i is in Z, min over the facets with n.P^T e_i > 0 of h / (n.P^T e_i)."""
        blocked = set(self.unreachable())
        out = []
        for i in range(self.dof):
            if i in blocked:
                out.append((0.0, 0.0))
                continue
            pe = [self.basis[i][j] for j in range(self.rank)]
            best = []
            for sign in (1, -1):
                t = mpmath.inf
                for nrm, h in zip(self.normals, self.offsets):
                    a = sign * mpmath.fsum(x * y for x, y in zip(nrm, pe))
                    if a > mpmath.mpf("1e-30"):
                        t = min(t, h / a)
                best.append(float(t))
            out.append((best[0], best[1]))
        return out

    def gauge(self, tau: np.ndarray) -> np.ndarray:
        """How much of the attainable set tau uses: the smallest s >= 0 with tau in s Z (s <= 1: attainable; inf: tau
        has a component outside range(B), beyond 1e-9 of |tau|). tau is (..., dof)."""
        a = self.numeric()
        tau = np.asarray(tau, dtype=float)
        beta = rp.matmul(tau, a["P"])
        resid = rp.norm(tau - rp.matmul(beta, a["P"].T), axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratios = rp.matmul(beta, a["N"].T) / a["h"]
            ratios = np.where(a["h"] > 0, ratios, np.where(rp.matmul(beta, a["N"].T) > 1e-12 * (1 + np.abs(beta).max()), np.inf, 0.0))
        s = np.maximum(ratios.max(axis=-1), 0.0)
        return np.where(resid > 1e-9 * (1.0 + rp.norm(tau, axis=-1)), np.inf, s)


def _range_basis(B: mpmath.matrix, rank: int, U: mpmath.matrix) -> list[list[mpmath.mpf]]:
    """The first ``rank`` left singular vectors, each signed so that its largest-magnitude entry is positive
    (identity when B has full row rank, so that beta = b)."""
    n = B.rows
    if rank == n:
        return [[mpmath.mpf(1) if i == j else mpmath.mpf(0) for j in range(n)] for i in range(n)]
    cols = []
    for j in range(rank):
        col = [U[i, j] for i in range(n)]
        big = max(range(n), key=lambda i: (abs(col[i]), -i))
        if col[big] < 0:
            col = [-x for x in col]
        cols.append(col)
    return [[cols[j][i] for j in range(rank)] for i in range(n)]


def _det(rows: list[list[mpmath.mpf]]) -> mpmath.mpf:
    """Determinant by Gaussian elimination with partial pivoting (0 for a singular matrix)."""
    a = [list(r) for r in rows]
    m = len(a)
    det = mpmath.mpf(1)
    for c in range(m):
        p = max(range(c, m), key=lambda i: abs(a[i][c]))
        if a[p][c] == 0:
            return mpmath.mpf(0)
        if p != c:
            a[c], a[p] = a[p], a[c]
            det = -det
        det *= a[c][c]
        for i in range(c + 1, m):
            f = a[i][c] / a[c][c]
            for j in range(c, m):
                a[i][j] -= f * a[c][j]
    return det


def _cofactor(vectors: list[list[mpmath.mpf]], k: int) -> list[mpmath.mpf]:
    """The vector orthogonal to k - 1 vectors of R^k (the generalized cross product, by cofactors)."""
    if k == 1:
        return [mpmath.mpf(1)]
    out = []
    for i in range(k):
        rows = [[v[r] for v in vectors] for r in range(k) if r != i]
        out.append((-1) ** i * _det(rows))
    return out


def _facets(gens: list[list[mpmath.mpf]], lo: list[mpmath.mpf], hi: list[mpmath.mpf], k: int) -> tuple[list, list]:
    nonzero = [g for g in gens if mpmath.norm(mpmath.matrix(g)) > 0]
    found: list[tuple[list[mpmath.mpf], mpmath.mpf]] = []
    for subset in itertools.combinations(range(len(nonzero)), k - 1):
        vecs = [nonzero[i] for i in subset]
        c = _cofactor(vecs, k)
        length = mpmath.norm(mpmath.matrix(c))
        scale = mpmath.fprod(mpmath.norm(mpmath.matrix(v)) for v in vecs) if vecs else mpmath.mpf(1)
        if length <= FACET_TOLERANCE * scale:
            continue
        unit = [x / length for x in c]
        for sign in (1, -1):
            nrm = [sign * x for x in unit]
            h = mpmath.fsum(max(lo[i] * d, hi[i] * d) for i, d in enumerate(mpmath.fsum(a * b for a, b in zip(nrm, g)) for g in gens))
            for idx, (other, h_other) in enumerate(found):
                if mpmath.norm(mpmath.matrix([a - b for a, b in zip(nrm, other)])) < MERGE_TOLERANCE:
                    found[idx] = (other, max(h, h_other))
                    break
            else:
                found.append((nrm, h))
    found.sort(key=lambda f: tuple(mpmath.nstr(x, 20) for x in f[0]))
    return [f[0] for f in found], [f[1] for f in found]


#: The actuation of each vessel object derived so far (a Vessel holds SymPy matrices, so it is not hashable).
_DERIVED: dict[int, tuple[Vessel, Actuation | None]] = {}


def derive_actuation(vessel: Vessel) -> Actuation | None:
    """B (Fossen 2021, ch. 11, tau = B u), its rank, singular values and range, and the facets of the attainable set
    of the vessel's thrusters; None for a vessel without an actuators section.

    Derived once per vessel object (the identity report, the allocator's code and the figures read the same one;
    the facets in 40-digit arithmetic take about 0.2 s for eight thrusters): the result is the same every time."""
    hit = _DERIVED.get(id(vessel))
    if hit is None or hit[0] is not vessel:
        if len(_DERIVED) >= 16:
            _DERIVED.clear()
        hit = _DERIVED[id(vessel)] = (vessel, _derive_actuation(vessel))
    return hit[1]


def _derive_actuation(vessel: Vessel) -> Actuation | None:
    act = vessel.actuators
    if act is None:
        return None
    B = thrust_configuration(vessel.dof, act.thrusters)
    with mpmath.workdps(DIGITS):
        Bm = mpmath.matrix([[mpmath.mpf(sp.N(x, DIGITS + 10)) for x in row] for row in B.tolist()])
        n, r = Bm.rows, Bm.cols
        U, S, _ = mpmath.svd_r(Bm, full_matrices=True)  # singular values largest first
        sv = [S[i] for i in range(min(n, r))] + [mpmath.mpf(0)] * max(0, n - r)
        rank = sum(1 for s in sv if s > RANK_TOLERANCE * sv[0])
        basis = _range_basis(Bm, rank, U)
        Pm = mpmath.matrix(basis)
        gens = [[mpmath.fsum(Pm[i, j] * Bm[i, c] for i in range(n)) for j in range(rank)] for c in range(r)]
        lo = [mpmath.mpf(repr(t.thrust_min)) for t in act.thrusters]
        hi = [mpmath.mpf(repr(t.thrust_max)) for t in act.thrusters]
        normals, offsets = _facets(gens, lo, hi, rank)
    return Actuation(
        dof=vessel.dof,
        names=tuple(t.name for t in act.thrusters),
        B=B,
        u_min=tuple(t.thrust_min for t in act.thrusters),
        u_max=tuple(t.thrust_max for t in act.thrusters),
        Q=act.Q,
        W=act.W,
        time_constants=tuple(t.time_constant for t in act.thrusters),
        rank=rank,
        singular_values=tuple(sv),
        basis=tuple(tuple(row) for row in basis),
        normals=tuple(tuple(row) for row in normals),
        offsets=tuple(offsets),
    )


def dof_names(dof: int) -> tuple[str, ...]:
    """Names of the generalized forces, in the order of tau: X, Y, Z, K, M, N (6 DOF) or X, Y, N (3 DOF)."""
    return ("X", "Y", "Z", "K", "M", "N") if dof == 6 else ("X", "Y", "N")




#: Points per period at which :func:`reference_demand` evaluates the laws.
DEMAND_SAMPLES = 720


def reference_demand(model: Model) -> dict[str, np.ndarray]:
    """tau of each tracking law (eq. controlaw1, eq. controlaw1-inertial) along the vessel's simulation scenario,
    on the reference itself (eta = eta_d, nu = J^-1(eta_d) eta_d_dot, so zero tracking error), at DEMAND_SAMPLES
    points of one period; the times under "t". With zero error both laws reduce to the force that keeps the craft on
    the trajectory: what the thrusters must supply in steady tracking."""
    spec = model.vessel.simulation
    n = model.dof
    t = np.arange(DEMAND_SAMPLES) * (spec.period / DEMAND_SAMPLES)
    eta_d, eta_d_dot, eta_d_ddot = scenario(spec, n).evaluator()(t)
    J = model.functions["J"].numeric()(eta_d)
    nu = rp.solve(J, eta_d_dot)
    g = model.vessel.gains
    gains = [np.broadcast_to(getattr(g, k).reshape(1, -1), (len(t), n * n)) for k in ("Lambda", "Pi", "Kd")]
    out = {"t": t}
    for law in ("tau_body", "tau_inertial"):
        out[law] = model.functions[law].numeric()(eta_d, nu, eta_d, eta_d_dot, eta_d_ddot, *gains)[:, :, 0]
    return out


__all__ = ["DIGITS", "Actuation", "derive_actuation", "dof_names", "reference_demand", "thrust_configuration"]
