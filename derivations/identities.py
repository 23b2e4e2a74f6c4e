"""The identity catalog: every identity sections III and IV of the paper rely on, checked for one craft.

Each identity has an id built from the paper's equation label, a statement, and
a check: symbolic where that is cheap (polynomial identities in nu), otherwise
numerical at ``SAMPLES`` seeded random points with |theta| < 80 degrees. A
numerical error is relative, max over points of |lhs - rhs|_inf / scale, with
the scale stated by each check (usually max(|lhs|_inf, |rhs|_inf)).

The rows live with their subject: section III in :mod:`derivations.identity_rows_model`,
section III's structured forms against the chain-rule forms in :mod:`derivations.identity_rows_structure`,
section IV in :mod:`derivations.identity_rows_control`, the integral extension in
:mod:`derivations.identity_rows_integral`, the printed forms that fail in
:mod:`derivations.identity_rows_errata`; this module puts them in order and runs them.
"""

from __future__ import annotations

from . import identity_rows_control, identity_rows_errata, identity_rows_integral, identity_rows_model, identity_rows_structure
from .identity_registry import ERRATA_MIN_ERROR, TOL, Erratum, Identity, Result
from .identity_samples import POSITION_RANGE, SAMPLES, SEED, THETA_MAX, ControlSamples, Samples
from .model import Model

__all__ = [
    "CATALOG",
    "ERRATA",
    "ERRATA_MIN_ERROR",
    "POSITION_RANGE",
    "SAMPLES",
    "SEED",
    "TOL",
    "THETA_MAX",
    "ControlSamples",
    "Erratum",
    "Identity",
    "Result",
    "Samples",
    "run_catalog",
    "run_errata",
]

#: Every identity, section III first (then its structured forms), then the certificates of section IV, then the
#: integral extension.
CATALOG: list[Identity] = [*identity_rows_model.ROWS, *identity_rows_structure.ROWS, *identity_rows_control.ROWS, *identity_rows_integral.ROWS]
#: Every printed form that the paper gets wrong.
ERRATA: list[Erratum] = list(identity_rows_errata.ROWS)


def run_catalog(model: Model, samples: Samples | None = None, rows: list[Identity] | None = None) -> list[Result]:
    """Run every identity of the catalog (or the ``rows`` given, in their order) on ``model``.

    A row's result does not depend on the rows run before it (each draws from the same seeded
    samples, and what is cached is what a fresh computation gives), so the catalog may be run in parts.
    """
    s = samples or Samples(model)
    out = []
    for ident in CATALOG if rows is None else rows:
        err, detail = ident.check(model, s)
        out.append(Result(ident.id, ident.statement, ident.method, err, ident.tolerance, detail))
    return out


def run_errata(model: Model, samples: Samples | None = None) -> list[Result]:
    """Evaluate each printed form that the paper gets wrong: it 'passes' when it fails by more than ERRATA_MIN_ERROR."""
    s = samples or Samples(model)
    out = []
    for e in ERRATA:
        err, detail = e.check(model, s)
        out.append(Result(e.id, e.statement, f"numeric, {SAMPLES} points", err, ERRATA_MIN_ERROR, detail))
    return out
