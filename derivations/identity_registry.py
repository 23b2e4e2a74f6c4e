"""The row types of the identity catalog and the collector that registers rows.

A row (:class:`Identity`) has an id built from the paper's equation label, a
statement, a method and a check; a check returns (error, detail) for a model at
its :class:`~derivations.identity_samples.Samples`. An :class:`Erratum` is a form
that the paper prints and that fails. Each run gives a :class:`Result`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .identity_samples import SAMPLES, Samples
from .model import Model

TOL = 1e-9
#: An erratum stands when its printed form fails by more than this relative error.
ERRATA_MIN_ERROR = 1e-3

Check = Callable[[Model, Samples], tuple[float, str]]


@dataclass(frozen=True)
class Result:
    """The outcome of one row for one craft: its error against its tolerance."""

    id: str
    statement: str
    method: str
    error: float
    tolerance: float
    detail: str = ""

    @property
    def passed(self) -> bool:
        return bool(np.isfinite(self.error)) and self.error <= self.tolerance


@dataclass(frozen=True)
class Identity:
    """A row of the catalog: an identity of the paper and the check that measures it."""

    id: str
    statement: str
    method: str
    check: Callable[[Model, Samples], tuple[float, str]]
    tolerance: float = TOL


@dataclass(frozen=True)
class Erratum:
    """A form that the paper prints and that fails, with the check that measures by how much."""

    id: str
    statement: str
    check: Callable[[Model, Samples], tuple[float, str]]


def registrar(rows: list[Identity]) -> Callable[..., Callable[[Check], Check]]:
    """A decorator factory ``identity(id, statement, method, tolerance)`` that appends a check to ``rows``."""

    def identity(id: str, statement: str, method: str = f"numeric, {SAMPLES} points", tolerance: float = TOL) -> Callable[[Check], Check]:
        """Register a check under the paper's equation label ``id``."""

        def register(fn: Check) -> Check:
            rows.append(Identity(id, statement, method, fn, tolerance))
            return fn

        return register

    return identity
