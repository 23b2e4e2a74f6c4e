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
from marine_ph.derivations.reference_model import ANGLE_MASK, dt_max, reference_init, reference_step
from marine_ph.derivations.vessel_types import ReferenceParams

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


@dataclass(frozen=True)
class ReferenceRun:
    """One run of the reference filter from rest at ``eta0`` towards ``setpoint``, evaluated in mpmath (40 digits).

    ``checkpoints`` are the states (eta_d, eta_d_dot, eta_d_ddot concatenated) after every REFERENCE_EVERY steps,
    printed with :data:`DIGITS` digits. The translations step by 10 v_max/omega (rounded to an integer number of
    metres, so the velocity limit binds), the angles by 0.5 rad, and the heading by 350 deg (the short way: -10 deg).
    """

    eta0: list[str]
    setpoint: list[str]
    dt: str
    steps: int
    every: int
    checkpoints: list[list[str]]


def reference_run(dof: int, params: ReferenceParams) -> ReferenceRun:
    """The run of :class:`ReferenceRun` for a craft of ``dof`` DOF with the filter ``params``."""

    mask = ANGLE_MASK[dof]
    eta0 = [1.5, -2.0, 0.5, 0.125, -0.0625, 0.25][:dof] if dof == 6 else [1.5, -2.0, 0.25]
    setpoint = []
    for i in range(dof):
        if i == dof - 1:
            setpoint.append(eta0[i] + float(mpmath.radians(350)))
        elif mask[i]:
            setpoint.append(eta0[i] + 0.5)
        else:
            setpoint.append(eta0[i] + float(round(10 * params.velocity_limit[i] / params.omega[i])))
    with mpmath.workdps(DPS):
        state = reference_init([mpmath.mpf(x) for x in eta0])
        r = [mpmath.mpf(x) for x in setpoint]
        step = reference_dt(params)
        dt = mpmath.mpf(step)
        checkpoints = []
        for k in range(1, REFERENCE_STEPS + 1):
            state = reference_step(params, state, r, dt, floor=mpmath.floor, pi=mpmath.pi)
            if k % REFERENCE_EVERY == 0:
                checkpoints.append([number_text(x) for part in state for x in part])
    return ReferenceRun(
        eta0=[repr(x) for x in eta0],
        setpoint=[repr(x) for x in setpoint],
        dt=repr(step),
        steps=REFERENCE_STEPS,
        every=REFERENCE_EVERY,
        checkpoints=checkpoints,
    )
