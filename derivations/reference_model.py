"""Reference filter (guidance): setpoints to a smooth desired trajectory eta_d, eta_d_dot, eta_d_ddot in {n}.

Source: Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed. 2021, ch. 12 (reference
models for guidance: a first-order low-pass filter in cascade with a mass-damper-spring system per DOF), and
the MSS toolbox function refModel. Per DOF i, with natural frequency omega and relative damping ratio zeta,
the continuous model is

    eta_d''' + (2 zeta + 1) omega eta_d'' + (2 zeta + 1) omega^2 eta_d' + omega^3 eta_d = omega^3 r,

whose characteristic polynomial (s + omega)(s^2 + 2 zeta omega s + omega^2) is expanded by
:func:`characteristic_polynomial`. With the state (x, v, a) = (eta_d, eta_d', eta_d'') the model's jerk is

    j = omega^3 e - (2 zeta + 1) omega^2 v - (2 zeta + 1) omega a,   e = r - x (ssa(r - x) on an angle).

Limits inside the dynamics. Fossen's saturating element and MSS/PythonVehicleSimulator clip v (and a) after
the update; the clipped values are then no longer the derivatives of the stored eta_d. Here the limits act on
the jerk instead, so the three outputs stay one consistent trajectory. Over a step of length dt the jerk is
held constant (zero-order hold), so the acceleration at the end of the step is a+ = a + j dt and the velocity
v+ = v + (a + a+) dt / 2. The commanded end-of-step acceleration a + j dt is clamped to the interval

    [max(-a_max, -(v_max + v) / dt - a / 2), min(a_max, (v_max - v) / dt - a / 2)].

Its upper end is the largest a+ with a+ <= 2 (v_max - v+) / dt: from (v+, a+) the next step can bring the
acceleration to zero with v at most v_max (and the lower end likewise for -v_max). Clamping only
|v+| <= v_max instead (a+ <= 2 (v_max - v) / dt - a) lets the acceleration chatter: once v sits on the limit
with a != 0, that rule answers a+ = -a at every step. With the rule above the invariant
-2 (v_max + v) / dt <= a <= 2 (v_max - v) / dt holds at every sample (from :func:`reference_init` on, by
induction), which makes the interval non-empty and gives |v+| <= v_max; on the limit the acceleration
settles to zero in two steps (the map of (v_max - v, a) under the upper clamp is nilpotent). The jerk
actually applied is j = (a+ - a) / dt, and the chain is integrated exactly for that constant jerk:

    x+ = x + v dt + a dt^2 / 2 + j dt^3 / 6,   v+ = v + a dt + j dt^2 / 2,   a+ = a + j dt.

What is exact: the samples lie on one C^1 piecewise-cubic trajectory (C^2 in x: a is continuous and
piecewise linear) whose first and second derivatives are v and a exactly; so (x+ - x) / dt equals
(v + v+) / 2 - (a+ - a) dt / 12, and (v+ - v) / dt equals (a + a+) / 2, both up to rounding. |a| <= a_max
holds over the whole step (a is linear in time), and so does |v| <= v_max: v peaks inside a step only where
a changes sign, at most a dt / 2 above its start, which the invariant bounds by v_max.

What is approximate: the zero-order hold of the jerk relative to the continuous model, a first-order (O(dt))
error; :func:`zoh_error` measures it (docs/codegen.md quotes the figure). The discrete model is stable only
for omega dt below a limit that depends on zeta; :func:`stability_limit` computes it, and the generated step
functions refuse a dt above :func:`dt_max`.

Angles: the error of an angular DOF (3 DOF: psi; 6 DOF: phi, theta, psi) is wrapped with ssa (Fossen's
smallest signed angle), so a heading setpoint takes the short way round. eta_d keeps its angles wrapped too:
after the update above, x+ = ssa(x + v dt + a dt^2 / 2 + j dt^3 / 6) on an angle, and :func:`reference_init`
stores ssa(eta). An unwrapped heading grows without bound while the craft turns one way, and its rounding with
it (at 2e4 rad, hours of turning, the float ulp is 2e-3 rad: (x+ - x) / dt no longer matches v); the laws take
eta - eta_d modulo 2 pi, so the wrap changes nothing they compute. The finite differences of the wrapped eta_d
are its derivatives modulo 2 pi: ssa(x+ - x) / dt satisfies the identity above.

The wrap is ssa of the updated angle y = x + dx (rounded once, as any update): y - 2 pi k with
k = floor((y + pi) / (2 pi)), pi and 2 pi rounded to the precision. The product 2 pi k is exact for |k| <= 2
in float and |k| <= 10 in double (the rounded 2 pi has 24 and 50 significant bits), and then so is the
subtraction: for k != 0 both operands are multiples of the ulp of pi and their difference is below 4 in
magnitude (Sterbenz's argument). So from a wrapped state and a step of less than a turn (|k| <= 1) the wrap
adds no rounding: x+ is the rounded x + dx moved by whole turns of the rounded 2 pi. Three consequences. The
stored angle drifts from the exact one by 2 pi - fl(2 pi) per turn (1.7e-7 rad in float, 2.4e-16 rad in
double), the turn the laws' ssa takes as well. k comes from a rounded quotient, which can round up to the next
integer just below an odd multiple of pi: while 2 pi k is exact the result lies in [-pi - u, pi), u the ulp of
y; for |y| < 4 (a wrapped state and |dx| < 0.85 rad) it lies in [-pi, pi) in float and in [-pi - ulp(pi), pi)
in double. From an angle of many turns (a state set at 2e4 rad, 3183 turns) 2 pi k rounds to half an ulp of
that angle, so the first step leaves the angle within two of its ulps of the range (4e-3 rad in float), and
the next step brings it inside. The wrap is finite for every finite angle (2 pi k is monotone in the angle and
finite at the largest one).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from .vessel_types import ReferenceParams

__all__ = [
    "ANGLE_MASK",
    "ReferenceParams",
    "characteristic_polynomial",
    "dt_max",
    "reference_init",
    "reference_step",
    "ssa",
    "ssa_difference",
    "velocity_bounds",
]

#: Angular DOFs per number of DOF (the same mask as the controllers' eta~).
ANGLE_MASK: dict[int, tuple[bool, ...]] = {3: (False, False, True), 6: (False, False, False, True, True, True)}

#: Fraction of the stability limit of omega dt that dt_max allows (a margin for the limits and for rounding).
DT_MARGIN = 0.5


def characteristic_polynomial(s: sp.Symbol, omega: sp.Symbol, zeta: sp.Symbol) -> sp.Expr:
    """(s + omega)(s^2 + 2 zeta omega s + omega^2), expanded: Fossen (2021), ch. 12, low-pass cascade."""
    return sp.expand((s + omega) * (s**2 + 2 * zeta * omega * s + omega**2))


def ssa(x: Any, floor: Callable[[Any], Any] = math.floor, pi: Any = math.pi) -> Any:
    """Smallest signed angle, x wrapped to [-pi, pi) (Fossen 2021, ch. 12; MSS ssa)."""
    return x - 2 * pi * floor((x + pi) * (1 / (2 * pi)))


def ssa_difference(r: Any, x: Any, floor: Callable[[Any], Any] = math.floor, pi: Any = math.pi) -> Any:
    """ssa(r - x), evaluated as (r - 2 pi k) - x with k = floor((r - x + pi) / (2 pi)).

    Equal to :func:`ssa` of r - x. In floating point the whole turns come off r before x does: for a setpoint one
    turn from x (k = +-1, r within a factor of two of 2 pi k, and x of r - 2 pi k) both subtractions are exact
    (Sterbenz), so e is the exact difference of the operands and of the rounded pi, where r - x first rounds the
    small difference to the ulp of 2 pi.
    """
    return (r - 2 * pi * floor((r - x + pi) * (1 / (2 * pi)))) - x


def reference_init(eta: Sequence[Any], floor: Callable[[Any], Any] = math.floor, pi: Any = math.pi) -> tuple[list[Any], list[Any], list[Any]]:
    """The state (eta_d, eta_d_dot, eta_d_ddot) of a craft at rest at eta: eta_d = eta with its angles wrapped by
    :func:`ssa` (a heading of 7 rad is stored as ssa(7) = 7 - 2 pi), eta_d_dot = eta_d_ddot = 0."""
    zero = eta[0] * 0
    mask = ANGLE_MASK[len(eta)]
    return [ssa(x, floor, pi) if m else x for x, m in zip(eta, mask, strict=True)], [zero for _ in eta], [zero for _ in eta]


def velocity_bounds(vmax: Any, v: Any, a: Any, dt: Any) -> tuple[Any, Any]:
    """The velocity limit's ends of the acceleration interval of :func:`reference_step`: a+ within
    [-(v_max + v) / dt - a / 2, (v_max - v) / dt - a / 2], from a+ <= 2 (v_max - v+) / dt (module docstring)."""
    return -(vmax + v) / dt - a / 2, (vmax - v) / dt - a / 2


def reference_step(
    params: ReferenceParams,
    state: tuple[Sequence[Any], Sequence[Any], Sequence[Any]],
    setpoint: Sequence[Any],
    dt: Any,
    floor: Callable[[Any], Any] = math.floor,
    pi: Any = math.pi,
    clip_after: bool = False,
    endpoint_clamp: bool = False,
) -> tuple[list[Any], list[Any], list[Any]]:
    """One step of the limited third-order reference model; works on float, mpmath.mpf and NumPy float32.

    ``state`` is (eta_d, eta_d_dot, eta_d_ddot), its angles in any turn; returns the new state (which is also the
    output), its angles wrapped by :func:`ssa`. The rule is
    that of the module docstring (Fossen 2021, ch. 12; MSS refModel with the limits moved inside the jerk).
    ``clip_after`` (the MSS-style saturation after the update) and ``endpoint_clamp`` (the clamp of |v+| alone,
    which chatters on the velocity limit) are the rejected rules, kept only as planted defects of the tests.
    """
    x, v, a = state
    n = len(x)
    mask = ANGLE_MASK[n]
    xs, vs, as_ = [], [], []
    for i in range(n):
        w = params.omega[i]
        k = 2 * params.zeta[i] + 1
        vmax = params.velocity_limit[i]
        amax = params.acceleration_limit[i]
        e = ssa_difference(setpoint[i], x[i], floor, pi) if mask[i] else setpoint[i] - x[i]
        j = w * w * w * e - k * w * w * v[i] - k * w * a[i]
        a_new = a[i] + j * dt
        if not clip_after:
            if endpoint_clamp:
                lo = max(-amax, -2 * (vmax + v[i]) / dt - a[i])
                hi = min(amax, 2 * (vmax - v[i]) / dt - a[i])
            else:
                lo_v, hi_v = velocity_bounds(vmax, v[i], a[i], dt)
                lo = max(-amax, lo_v)
                hi = min(amax, hi_v)
            a_new = min(max(a_new, lo), hi)
            j = (a_new - a[i]) / dt
        x_new = x[i] + (v[i] + (a[i] / 2 + j * dt / 6) * dt) * dt
        if mask[i]:
            x_new = ssa(x_new, floor, pi)  # the new angle wrapped (module docstring: exact from a wrapped state)
        v_new = v[i] + (a[i] + j * dt / 2) * dt
        if clip_after:
            v_new = min(max(v_new, -vmax), vmax)
            a_new = min(max(a_new, -amax), amax)
        xs.append(x_new)
        vs.append(v_new)
        as_.append(a_new)
    return xs, vs, as_


def step_matrix(omega: float, zeta: float, dt: float) -> np.ndarray:
    """The linear (limits inactive) one-step map of (x - r, v, a) for one DOF."""
    k = 2 * zeta + 1
    jrow = np.array([-(omega**3), -k * omega**2, -k * omega])
    chain = np.array([[1.0, dt, dt * dt / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    gain = np.array([dt**3 / 6, dt * dt / 2, dt])
    return chain + np.outer(gain, jrow)


def schur_stable(omega: float, zeta: float, dt: float) -> bool:
    """Whether :func:`step_matrix` has spectral radius below 1, decided exactly: its characteristic polynomial
    z^3 + a2 z^2 + a1 z + a0, computed in rational arithmetic from the floats given, against Jury's criterion for a
    cubic (P(1) > 0, -P(-1) > 0, |a0| < 1, |a0^2 - 1| > |a0 a2 - a1|). No eigensolver, so the answer is the same on
    every machine."""
    w, z, h = Fraction(omega), Fraction(zeta), Fraction(dt)
    k = 2 * z + 1
    jrow = (-(w**3), -k * w**2, -k * w)
    chain = ((1, h, h * h / 2), (0, 1, h), (0, 0, 1))
    gain = (h**3 / 6, h * h / 2, h)
    phi = [[chain[i][j] + gain[i] * jrow[j] for j in range(3)] for i in range(3)]
    trace = phi[0][0] + phi[1][1] + phi[2][2]
    minors = sum(phi[i][i] * phi[j][j] - phi[i][j] * phi[j][i] for i, j in ((0, 1), (0, 2), (1, 2)))
    det = (
        phi[0][0] * (phi[1][1] * phi[2][2] - phi[1][2] * phi[2][1])
        - phi[0][1] * (phi[1][0] * phi[2][2] - phi[1][2] * phi[2][0])
        + phi[0][2] * (phi[1][0] * phi[2][1] - phi[1][1] * phi[2][0])
    )
    a2, a1, a0 = -trace, minors, -det
    p_one = 1 + a2 + a1 + a0
    p_minus = -1 + a2 - a1 + a0
    return p_one > 0 and -p_minus > 0 and abs(a0) < 1 and abs(a0 * a0 - 1) > abs(a0 * a2 - a1)


def stability_limit(zeta: float) -> float:
    """The largest omega dt for which :func:`step_matrix` has spectral radius below 1 (bisection on
    :func:`schur_stable`; every midpoint is an IEEE sum and halving, so the limit has the same bits everywhere)."""

    def stable(h: float) -> bool:
        return schur_stable(1.0, zeta, h)

    lo, hi = 1e-6, 1.0
    while stable(hi):
        lo, hi = hi, 2 * hi
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo


def dt_max(params: ReferenceParams) -> float:
    """The largest dt the generated step functions accept: DT_MARGIN times the smallest per-DOF limit."""
    return DT_MARGIN * min(stability_limit(z) / w for w, z in zip(params.omega, params.zeta))


def zoh_error(omega: float, zeta: float, dt: float, duration_periods: float = 10.0) -> float:
    """Largest |x_k - x(t_k)| over a unit step response (limits inactive), relative to the step: the ZOH error."""
    k = 2 * zeta + 1
    a_c = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-(omega**3), -k * omega**2, -k * omega]])
    steps = int(math.ceil(duration_periods * 2 * math.pi / omega / dt))
    # exact continuous transition over dt (matrix exponential by scaling and squaring of a Taylor series)
    h = a_c * dt
    s = max(0, int(math.ceil(math.log2(max(np.abs(h).sum(axis=1).max(), 1e-300)))) + 4)
    h = h / 2**s
    phi = np.eye(3)
    term = np.eye(3)
    for m in range(1, 20):
        term = term @ h / m
        phi = phi + term
    for _ in range(s):
        phi = phi @ phi
    disc = step_matrix(omega, zeta, dt)
    xc = np.array([-1.0, 0.0, 0.0])
    xd = xc.copy()
    worst = 0.0
    for _ in range(steps):
        xc = phi @ xc
        xd = disc @ xd
        worst = max(worst, abs(xd[0] - xc[0]))
    return worst
