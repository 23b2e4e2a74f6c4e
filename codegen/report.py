"""The identity report of one craft, as Markdown (docs/identities/<name>.md) and as a terminal table."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from marine_ph.derivations.identities import SAMPLES, SEED, THETA_MAX, Result
from marine_ph.derivations.model import Model


def _fmt(err: float) -> str:
    if not np.isfinite(err):
        return "inf"
    return "0" if err == 0 else f"{err:.1e}"


def evidence(method: str) -> str:
    """What a passing row shows, from its method: proved (symbolic or by a proof over a stated domain), or sampled."""
    if method.startswith("symbolic"):
        return "proved (symbolic, every state)"
    if method == "proof":
        return "proved over the domain stated"
    if method.startswith("numeric,") or "points" in method:
        return f"sampled ({method.split(',')[-1].strip()})"
    return "checked (constant matrices, floating point)"


def markdown(model: Model, results: list[Result], errata: list[Result]) -> str:
    v = model.vessel
    passed = sum(r.passed for r in results)
    lines = [
        f"# Identity report: {v.name}",
        "",
        # the file's name only: the report must not depend on where the vessel file lies
        f"Vessel file `{Path(v.path).name}`, {v.dof} DOF. {v.description}",
        "",
        "Written by `make identities` (and `make generate`) from derivations/identities.py. Numerical checks use "
        f"{SAMPLES} seeded random points (seed {SEED}), |theta| < {np.rad2deg(THETA_MAX):.0f} deg; the error is relative "
        "(max over points of |lhs - rhs|_inf / scale). Every row has a planted defect (tests/test_catalog_defects.py: a "
        "wrong function, matrix or claimed rate) that makes it fail.",
        "",
        f"**{passed} of {len(results)} identities pass.**",
        "",
        "| id | statement | method | max error | tolerance | result |",
        "|---|---|---|---|---|---|",
    ]
    for r in results:
        detail = f" ({r.detail})" if r.detail else ""
        result = f"pass, {evidence(r.method)}" if r.passed else "**FAIL**"
        lines.append(f"| `{r.id}` | {r.statement}{detail} | {r.method} | {_fmt(r.error)} | {r.tolerance:.0e} | {result} |")
    lines += [
        "",
        "## Printed forms that fail (see docs/errata.md)",
        "",
        "Each row evaluates a formula as printed in the paper against the identity it should satisfy. "
        "The erratum is confirmed when the error is larger than the threshold.",
        "",
        "| erratum | printed claim | error of the printed form | threshold | erratum confirmed |",
        "|---|---|---|---|---|",
    ]
    for r in errata:
        lines.append(f"| {r.id} | {r.statement} | {_fmt(r.error)} | {r.tolerance:.0e} | {'yes' if r.error > r.tolerance else '**no**'} |")
    return "\n".join(lines) + "\n"


def table(results: list[Result]) -> str:
    width = max(len(r.id) for r in results)
    out = [f"{'id':<{width}}  {'max error':>9}  {'tol':>6}  result  statement"]
    for r in results:
        out.append(f"{r.id:<{width}}  {_fmt(r.error):>9}  {r.tolerance:>6.0e}  {'pass' if r.passed else 'FAIL':<6}  {r.statement}")
    return "\n".join(out)
