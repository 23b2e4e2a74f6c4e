"""A model function: outputs as SymPy expressions of named inputs, through ordered steps.

Inertial-frame quantities are compositions: C_eta(eta, eta_dot) is a short
expression of eta, eta_dot and nu once nu = J^-1(eta) eta_dot is named.
Keeping that step, instead of substituting it, keeps every expression small
(so the 6-DOF derivation stays fast) and is also how the mathematics reads.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from .numeric import vectorize


@dataclass(frozen=True)
class Function:
    """``output`` in terms of ``inputs``, after the assignments in ``steps``.

    ``inputs`` are (name, column of symbols); ``steps`` are (column of symbols,
    column of expressions) evaluated in order, each over the inputs and earlier
    steps; ``output`` is a matrix (a column for vectors, 1x1 for scalars).
    ``equation`` is the paper's label of what it implements.
    """

    name: str
    inputs: tuple[tuple[str, sp.Matrix], ...]
    steps: tuple[tuple[sp.Matrix, sp.Matrix], ...]
    output: sp.Matrix
    equation: str
    doc: str

    def flat(self) -> sp.Matrix:
        """The output with every step substituted (large for 6 DOF: for reference evaluation only)."""
        out = self.output
        for syms, exprs in reversed(self.steps):
            out = out.xreplace(dict(zip(syms, exprs)))
        return out

    def numeric(self, flavour: str = "reproducible") -> Callable[..., np.ndarray]:
        """Vectorised NumPy evaluation: f(*arrays (N, len(input))) -> (N, rows, cols); ``flavour`` as for
        :func:`derivations.numeric.vectorize` ("reproducible", the default, or "numpy" for simulations)."""
        groups = [syms for _, syms in self.inputs]
        step_fns = []
        for syms, exprs in self.steps:
            step_fns.append(vectorize(exprs, groups, flavour))
            groups = groups + [syms]
        out_fn = vectorize(self.output, groups, flavour)

        def evaluate(*arrays: np.ndarray) -> np.ndarray:
            values = list(arrays)
            for fn in step_fns:
                values.append(fn(*values)[:, :, 0])
            return out_fn(*values)

        return evaluate


def function(
    name: str,
    inputs: Sequence[tuple[str, sp.Matrix]],
    output: sp.Matrix | sp.Expr,
    equation: str,
    doc: str,
    steps: Sequence[tuple[sp.Matrix, sp.Matrix]] = (),
) -> Function:
    """Build a :class:`Function`; scalars become 1x1 matrices."""
    out = output if isinstance(output, sp.MatrixBase) else sp.Matrix([[output]])
    return Function(name, tuple(inputs), tuple(steps), sp.Matrix(out), equation, doc)


class Deferred:
    """The :class:`Function` ``name``, built when it is first read from a :class:`FunctionTable`: ``build()`` returns it.

    For the forms that only some callers read (the paper's printed, wrong forms, which the errata
    rows and tests evaluate and the code generators never do), so that a run that does not read
    them does not derive them; the Function built is the one an eager derivation gives."""

    __slots__ = ("build", "name")

    def __init__(self, name: str, build: Callable[[], Function]):
        self.name = name
        self.build = build


class FunctionTable(Mapping[str, Function]):
    """A read-only mapping name -> :class:`Function`, in the order given, some of whose entries may be
    :class:`Deferred`: such an entry is built on its first read (``table[name]``, or iterating the values)
    and kept. Assigning or deleting an entry raises ``TypeError``, as for any read-only mapping.

    ``entries`` is a mapping (or another table, whose deferred entries stay deferred) of names to
    functions or :class:`Deferred` builders; the table keeps its own copy."""

    def __init__(self, entries: Mapping[str, Function | Deferred] | None = None):
        given = entries._entries if isinstance(entries, FunctionTable) else entries or {}
        self._entries: dict[str, Function | Deferred] = dict(given)

    def __getitem__(self, name: str) -> Function:
        value = self._entries[name]
        if isinstance(value, Deferred):
            value = value.build()
            if not isinstance(value, Function) or value.name != name:
                raise TypeError(f"the deferred entry {name!r} built {value!r}, not the Function {name!r}")
            self._entries[name] = value
        return value

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return f"FunctionTable({list(self._entries)})"

    def entries(self) -> dict[str, Function | Deferred]:
        """A copy of the entries, the deferred ones still deferred (to build a larger table without building them)."""
        return dict(self._entries)
