"""Everything the backends render for one craft, computed once: programs, operation counts, test vectors."""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass

import casadi
import mpmath
import numpy as np
import sympy
from marine_ph.derivations import Model
from marine_ph.derivations.actuation import Actuation, derive_actuation
from marine_ph.derivations.integral import integral_gain
from marine_ph.derivations.reference_model import dt_max
from marine_ph.derivations.vessel_types import ReferenceParams

from .allocation import AllocationCase, allocation_cases
from .extended import block_ops
from .printing import Extended, count_ops, round_to_bits
from .program import Program, build_program, theta_symbol
from .provenance import citation, vessel_file
from .spec import GAIN_NAMES, function_specs
from .vectors import Case, compute_vectors
from .verify import FLOOR, RTOL

#: The per-DOF fields of the reference filter's parameters, in the order of the generated constants.
REFERENCE_FIELDS: tuple[str, ...] = ("omega", "zeta", "velocity_limit", "acceleration_limit")

GENERATOR = "marine-ph codegen"
GENERATOR_VERSION = "0.1.0"


@dataclass(frozen=True)
class Context:
    name: str
    dof: int
    description: str
    source: str
    programs: tuple[Program, ...]
    ops: dict[str, dict[str, int]]
    vectors: Mapping[str, list[Case]]
    gains: dict[str, tuple[float, ...]]
    reference: ReferenceParams
    actuation: Actuation | None = None  # thrusters (derivations.actuation); None: no allocator is generated
    allocation_cases: tuple[AllocationCase, ...] = ()  # the allocator's test forces (codegen.allocation)

    @property
    def reference_dt_max(self) -> float:
        """The largest step the reference filter accepts (derivations.reference_model.dt_max)."""
        return dt_max(self.reference)

    @property
    def c_upper(self) -> str:
        return self.name.upper()

    @property
    def citation(self) -> str:
        """The vessel's reference, one short line (codegen.provenance)."""
        return citation(self.source)

    @property
    def vessel_file(self) -> str:
        """``vessels/<name>.yaml``: the vessel file by its place in the repository, never the path it was read from."""
        return vessel_file(self.name)

    @property
    def generator(self) -> str:
        return f"{GENERATOR} {GENERATOR_VERSION} (sympy {sympy.__version__}, mpmath {mpmath.__version__}, casadi {casadi.__version__})"

    @property
    def tolerances(self) -> dict[str, dict[str, float]]:
        return {"rtol": dict(RTOL), "floor": dict(FLOOR)}

    def default_gains(self, bits: int = 53) -> dict[str, list[float]]:
        return {k: [round_to_bits(mpmath.mpf(v), bits) for v in vals] for k, vals in self.gains.items()}


def program_ops(prog: Program) -> dict[str, int]:
    """Arithmetic after CSE; the double-word block (codegen.extended) as its routines' operations in double."""
    ops = {"add": 0, "mul": 0, "div": 0, "call": 0}
    if prog.extended is not None:
        ops = block_ops(prog.extended, 53)
    for _, e in prog.body:
        if isinstance(e, Extended):
            continue
        for k, c in count_ops(e).items():
            ops[k] += c
    for e in prog.outputs:
        for k, c in count_ops(e).items():
            ops[k] += c
    ops["total"] = ops["add"] + ops["mul"] + ops["div"] + ops["call"]
    ops["temps"] = len(prog.body)
    return ops


def programs(model: Model) -> tuple[Program, ...]:
    return tuple(build_program(s, theta_symbol(s, model.dof)) for s in function_specs(model))


#: A source of the test vectors: called once, when a backend first needs them, it returns what
#: codegen.vectors.compute_vectors gives for the model's specs (codegen.spec.function_specs, in their order).
VectorSource = Callable[[], dict[str, list[Case]]]


class _LateVectors(Mapping):
    """The test vectors of a :class:`Context`, taken from a :data:`VectorSource` when first read, so that
    another process can compute them while the programs are built and printed (codegen.cli)."""

    def __init__(self, source: VectorSource):
        self._source: VectorSource | None = source
        self._vectors: dict[str, list[Case]] = {}

    def _load(self) -> dict[str, list[Case]]:
        if self._source is not None:
            source, self._source = self._source, None
            self._vectors = dict(source())
        return self._vectors

    def __getitem__(self, name: str) -> list[Case]:
        return self._load()[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._load())

    def __len__(self) -> int:
        return len(self._load())


def build_context(model: Model, with_vectors: bool = True, vectors: VectorSource | None = None) -> Context:
    """Programs, operation counts and, ``with_vectors``, the test vectors: computed here, or, with
    ``vectors``, taken from that source when a backend first reads them."""
    progs = programs(model)
    v = model.vessel
    n = model.dof
    act = derive_actuation(v)
    values = {"Lambda": v.gains.Lambda, "Pi": v.gains.Pi, "Kd": v.gains.Kd, "Ki": integral_gain(v.gains)}
    gains = {k: tuple(float(x) for x in np.asarray(values[k], dtype=float).reshape(n * n)) for k in GAIN_NAMES}
    return Context(
        name=v.name,
        dof=n,
        description=v.description,
        source=v.source,
        programs=progs,
        ops={p.spec.name: program_ops(p) for p in progs},
        vectors=(_LateVectors(vectors) if vectors is not None else compute_vectors(model, [p.spec for p in progs])) if with_vectors else {},
        gains=gains,
        reference=v.reference,
        actuation=act,
        allocation_cases=tuple(allocation_cases(act, v.name)) if act is not None and with_vectors else (),
    )
