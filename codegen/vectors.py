"""Test vectors: seeded inputs and high-precision outputs of every generated function, as text.

Inputs are doubles printed with ``repr`` (exact round trip); outputs are the
reference values (codegen.reference, 40 digits) printed with :data:`DIGITS`
significant digits. Everything is text, so the JSON file and the C header
carry the same numbers and the same bytes on every run.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mpmath
from marine_ph.derivations import Model
from marine_ph.derivations.reference_model import ANGLE_MASK, dt_max, reference_init, reference_step, velocity_bounds
from marine_ph.derivations.vessel_types import ReferenceParams

from .printing import round_to_bits
from .reference import DPS, MAX_PITCH_DEG, reference, sample_points, seed_for
from .spec import FunctionSpec

#: Points per function in test_vectors.json.
POINTS = 8
#: Significant digits of the printed outputs.
DIGITS = 25


@dataclass(frozen=True)
class Case:
    inputs: dict[str, list[str]]
    output: list[str]


def number_text(value: mpmath.mpf, digits: int = DIGITS) -> str:
    """A JSON (and C) number for ``value``: always with a decimal point or an exponent."""
    if value == 0:
        return "0.0"
    text = mpmath.nstr(value, digits, min_fixed=-4, max_fixed=8)
    mant, _, exp = text.partition("e")
    if "." not in mant:
        mant += ".0"
    return mant + (f"e{exp}" if exp else "")


def compute_vectors(model: Model, specs: Sequence[FunctionSpec]) -> dict[str, list[Case]]:
    points = sample_points(model, POINTS, seed_for(model.vessel.name, "test_vectors"))
    out: dict[str, list[Case]] = {}
    for spec in specs:
        cases = []
        for point in points:
            ref = reference(spec.function, point)
            with mpmath.workdps(DPS):
                cases.append(Case({i.name: [repr(v) for v in point[i.name]] for i in spec.inputs}, [number_text(v) for v in ref]))
        out[spec.name] = cases
    return out


def to_json(name: str, dof: int, generator: str, specs: Sequence[FunctionSpec], vectors: dict[str, list[Case]]) -> str:
    """The test-vector file: hand-written JSON so the numbers keep exactly their printed digits."""
    lines = ["{"]
    lines.append(f'  "vessel": "{name}",')
    lines.append(f'  "dof": {dof},')
    lines.append(f'  "generator": "{generator}",')
    lines.append(f'  "reference": "SymPy expressions evaluated step by step with mpmath at {DPS} digits; outputs to {DIGITS} significant digits",')
    lines.append(f'  "pitch_range_deg": {MAX_PITCH_DEG},')
    lines.append('  "layout": "inputs by name (gains n x n row-major); output flattened row-major (several outputs: concatenated in the order of outputs)",')
    lines.append('  "functions": {')
    for k, spec in enumerate(specs):
        lines.append(f'    "{spec.name}": {{')
        lines.append(f'      "inputs": [{", ".join(chr(34) + i.name + chr(34) for i in spec.inputs)}],')
        lines.append(f'      "shape": [{", ".join(str(d) for d in spec.shape)}],')
        if len(spec.outputs) > 1:  # the output is the outputs concatenated, in this order
            parts = ", ".join(f'"{o.name}": [{", ".join(str(d) for d in o.shape)}]' for o in spec.outputs)
            lines.append(f'      "outputs": {{{parts}}},')
        lines.append(f'      "equation": "{spec.equation}",')
        lines.append('      "cases": [')
        cases = vectors[spec.name]
        for j, case in enumerate(cases):
            parts = [f'"{iname}": [{", ".join(vals)}]' for iname, vals in case.inputs.items()]
            parts.append(f'"output": [{", ".join(case.output)}]')
            lines.append("        {" + ", ".join(parts) + "}" + ("," if j < len(cases) - 1 else ""))
        lines.append("      ]")
        lines.append("    }" + ("," if k < len(specs) - 1 else ""))
    lines.append("  }")
    lines.append("}")
    return "\n".join(lines) + "\n"


#: The reference-filter run of the test programs: steps of REFERENCE_DT seconds, checked every REFERENCE_EVERY.
REFERENCE_STEPS = 300
REFERENCE_EVERY = 25
REFERENCE_DT = 0.1


def reference_dt(params: ReferenceParams) -> float:
    """The step of the test run: REFERENCE_DT, or, for a fast filter whose largest accepted step
    (derivations.reference_model.dt_max) is below it, the largest power of two at most half that step."""
    limit = dt_max(params)
    return REFERENCE_DT if REFERENCE_DT <= limit else 2.0 ** math.floor(math.log2(limit / 2))


#: Significand bits of the two precisions the test programs run (double, float).
PRECISION_BITS = (53, 24)


@dataclass(frozen=True)
class ReferenceCall:
    """One call of the step, checked on its own against the accuracy criterion.

    ``state[bits]`` is the 40-digit state after step ``step - 1`` rounded to ``bits`` significand bits (printed
    exactly), and ``result[bits]`` the 40-digit step from that rounded state, with the setpoint, dt, pi and the
    filter parameters rounded to the same precision: the exact value of the function the library of that
    precision computes, at the arguments it is given.
    """

    step: int
    state: dict[int, list[str]]
    result: dict[int, list[str]]


@dataclass(frozen=True)
class ReferenceRun:
    """One run of the reference filter from rest at ``eta0`` towards ``setpoint``, evaluated in mpmath (40 digits).

    ``checkpoints`` are the states (eta_d, eta_d_dot, eta_d_ddot concatenated) after every REFERENCE_EVERY steps,
    printed with :data:`DIGITS` digits. The translations step by 10 v_max/omega (rounded to an integer number of
    metres, so the velocity limit binds), the angles by 0.5 rad, and the heading by 350 deg (the short way: -10 deg)
    from -3.140625 rad, 9.7e-4 rad above -pi, so that on every craft it crosses -pi within the run and the filter
    wraps it to near +pi (its state keeps its angles wrapped).
    ``calls`` (:class:`ReferenceCall`) are single steps at every checkpoint and at the first step on which each
    DOF's velocity limit binds, where eta_d_ddot depends on the previous eta_d_dot with the gain 1/dt.
    """

    eta0: list[str]
    setpoint: list[str]
    dt: str
    steps: int
    every: int
    checkpoints: list[list[str]]
    calls: list[ReferenceCall]


def _to_bits(x: float | mpmath.mpf, bits: int) -> mpmath.mpf:
    """``x`` rounded to nearest with ``bits`` significand bits, as an (exact) mpf."""
    return mpmath.mpf(round_to_bits(mpmath.mpf(x), bits))


def _rounded(params: ReferenceParams, bits: int) -> ReferenceParams:
    """The filter parameters as the library of ``bits`` significand bits holds them (its literals), as mpf."""

    def r(values: Sequence[float]) -> tuple[mpmath.mpf, ...]:
        return tuple(_to_bits(x, bits) for x in values)

    return ReferenceParams(r(params.omega), r(params.zeta), r(params.velocity_limit), r(params.acceleration_limit))


def _velocity_bound_binds(params: ReferenceParams, before: tuple, after: tuple, dt: mpmath.mpf) -> list[bool]:
    """Per DOF: whether the step from ``before`` to ``after`` ended on a velocity limit's end of the interval."""
    out = []
    for vmax, amax, v, a, a_new in zip(params.velocity_limit, params.acceleration_limit, before[1], before[2], after[2], strict=True):
        lo_v, hi_v = velocity_bounds(vmax, v, a, dt)
        out.append(bool((a_new == hi_v and hi_v < amax) or (a_new == lo_v and lo_v > -amax)))
    return out


def reference_run(dof: int, params: ReferenceParams) -> ReferenceRun:
    """The run of :class:`ReferenceRun` for a craft of ``dof`` DOF with the filter ``params``."""

    mask = ANGLE_MASK[dof]
    eta0 = [1.5, -2.0, 0.5, 0.125, -0.0625, -3.140625][:dof] if dof == 6 else [1.5, -2.0, -3.140625]
    setpoint = []
    for i in range(dof):
        if i == dof - 1:
            setpoint.append(eta0[i] + float(mpmath.radians(350)))
        elif mask[i]:
            setpoint.append(eta0[i] + 0.5)
        else:
            setpoint.append(eta0[i] + float(round(10 * params.velocity_limit[i] / params.omega[i])))
    step = reference_dt(params)
    with mpmath.workdps(DPS):
        exact = _rounded(params, 53)
        state = reference_init([mpmath.mpf(x) for x in eta0], floor=mpmath.floor, pi=mpmath.pi)
        r = [mpmath.mpf(x) for x in setpoint]
        dt = mpmath.mpf(step)
        states = [state]
        for _ in range(REFERENCE_STEPS):
            state = reference_step(exact, state, r, dt, floor=mpmath.floor, pi=mpmath.pi)
            states.append(state)
        every = range(REFERENCE_EVERY, REFERENCE_STEPS + 1, REFERENCE_EVERY)
        checkpoints = [[number_text(x) for part in states[k] for x in part] for k in every]
        steps = set(every)
        first: set[int] = set()
        for k in range(1, REFERENCE_STEPS + 1):
            for i, binds in enumerate(_velocity_bound_binds(exact, states[k - 1], states[k], dt)):
                if binds and i not in first:
                    first.add(i)
                    steps.add(k)
        # per precision: the parameters, setpoint, dt and pi as that library holds them
        held = {bits: (_rounded(params, bits), [_to_bits(x, bits) for x in r], _to_bits(dt, bits), _to_bits(+mpmath.pi, bits)) for bits in PRECISION_BITS}
        calls = []
        for k in sorted(steps):
            state_in: dict[int, list[str]] = {}
            result: dict[int, list[str]] = {}
            for bits, (p_b, r_b, dt_b, pi_b) in held.items():
                rounded = tuple([_to_bits(x, bits) for x in part] for part in states[k - 1])
                out = reference_step(p_b, rounded, r_b, dt_b, floor=mpmath.floor, pi=pi_b)
                state_in[bits] = [repr(float(x)) for part in rounded for x in part]
                result[bits] = [number_text(x) for part in out for x in part]
            calls.append(ReferenceCall(step=k, state=state_in, result=result))
    return ReferenceRun(
        eta0=[repr(x) for x in eta0],
        setpoint=[repr(x) for x in setpoint],
        dt=repr(step),
        steps=REFERENCE_STEPS,
        every=REFERENCE_EVERY,
        checkpoints=checkpoints,
        calls=calls,
    )
