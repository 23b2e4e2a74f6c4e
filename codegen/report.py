"""The identity report of one craft, as Markdown (docs/identities/<name>.md) and as a terminal table."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from marine_ph.derivations.actuation import Actuation, derive_actuation, dof_names, reference_demand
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


def markdown(model: Model, results: list[Result], errata: list[Result], actuation: list[str] | None = None) -> str:
    """The report; ``actuation``: the lines of :func:`actuation_section` for the craft, when already computed
    (they depend on neither the results nor the errata)."""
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
    lines += actuation if actuation is not None else actuation_section(model, derive_actuation(v))
    return "\n".join(lines) + "\n"


def _num(x: float) -> str:
    return "0" if x == 0 else f"{x:.4g}"


def actuation_section(model: Model, act: Actuation | None) -> list[str]:
    """The report's actuation section: B, its rank and condition, the authority per DOF and the scenario's demand."""
    v = model.vessel
    lines = ["", "## Actuation", ""]
    if act is None:
        return lines + [
            f"`{v.name}.yaml` lists no thrusters (no `actuators` section), so no allocator is generated: the tracking "
            "laws' tau is the generalized force itself (docs/vessel-format.md, docs/allocation.md)."
        ]
    names = dof_names(v.dof)
    units = ["N" if i < (3 if v.dof == 6 else 2) else "N m" for i in range(v.dof)]
    B = act.numeric()["B"]
    lines += [
        f"{act.r} thrusters. Thrust configuration matrix B (tau = B u, u the thrusts in N; Fossen 2021, ch. 11), derived "
        f"from the geometry in the vessel file: column i is "
        + ("[d_i; r_i x d_i]" if v.dof == 6 else "[dx_i, dy_i, x_i dy_i - y_i dx_i]")
        + " for a thruster at r_i pushing along the unit vector d_i ({b}, FRD). Force rows are dimensionless, moment rows "
        "in m.",
        "",
        "| | " + " | ".join(f"`{n}`" for n in act.names) + " |",
        "|---|" + "---|" * act.r,
    ]
    for i in range(v.dof):
        lines.append(f"| {names[i]} | " + " | ".join(_num(round(float(x), 12)) for x in B[i]) + " |")
    lines.append("| u_min (N) | " + " | ".join(_num(x) for x in act.u_min) + " |")
    lines.append("| u_max (N) | " + " | ".join(_num(x) for x in act.u_max) + " |")
    lines.append("")
    if act.fully_actuated:
        lines.append(
            f"rank B = {act.rank} = n: **fully actuated**. Condition number sigma_max/sigma_min = {act.condition:.4g}. "
            f"The attainable set Z = {{B u : u_min <= u <= u_max}} has {len(act.normals)} facets."
        )
    else:
        blocked = ", ".join(names[i] for i in act.unreachable()) or "no single DOF"
        lines.append(
            f"rank B = {act.rank} < n = {v.dof}: **not fully actuated**. No thrust pushes {blocked} alone (the unit force "
            "along it is outside range(B)). The fully actuated tracking laws of this report are therefore **not "
            "realizable** by these actuators: they ask for forces outside range(B), the allocator returns the attainable "
            "force closest to them (docs/allocation.md), and the certified rates above do not hold for the craft as "
            f"actuated. Condition number over range(B): {act.condition:.4g}; Z has {len(act.normals)} facets in range(B)."
        )
    demand = reference_demand(model)
    t = demand["t"]
    peaks = {law: np.abs(demand[law]).max(axis=0) for law in ("tau_body", "tau_inertial")}
    authority = act.authority()
    lines += [
        "",
        "Largest pure force or moment along each DOF (max t with t e_i in Z), and the largest |tau_i| each law asks for "
        f"on the simulation scenario's reference ({model.vessel.simulation.trajectory}, one period of "
        f"{model.vessel.simulation.period:g} s, {len(t)} points, zero tracking error):",
        "",
        "| DOF | +e_i | -e_i | peak abs tau_i, body law | peak abs tau_i, inertial law |",
        "|---|---|---|---|---|",
    ]
    for i in range(v.dof):
        plus, minus = authority[i]
        lines.append(
            f"| {names[i]} ({units[i]}) | {_num(plus)} | {_num(minus)} | {_num(float(peaks['tau_body'][i]))} | "
            f"{_num(float(peaks['tau_inertial'][i]))} |"
        )
    gauges = {law: act.gauge(demand[law]) for law in ("tau_body", "tau_inertial")}
    worst = max(gauges, key=lambda law: float(np.max(gauges[law])))
    peak = float(np.max(gauges[worst]))
    at = float(t[int(np.argmax(gauges[worst]))])
    lines.append("")
    if not np.isfinite(peak):
        verdict = (
            f"**not realizable on the scenario**: at t = {at:g} s the {worst.removeprefix('tau_')} law asks for a force "
            "outside range(B)."
        )
    elif peak <= 1:
        verdict = f"**feasible**: the laws use at most {100 * peak:.1f} % of the attainable set (at t = {at:g} s, {worst.removeprefix('tau_')} law)."
    else:
        verdict = (
            f"**saturates**: the {worst.removeprefix('tau_')} law asks for {peak:.3g} times the attainable set at t = {at:g} s; "
            "the allocator then returns the closest attainable force."
        )
    lines.append(
        "Verdict on the scenario's reference (the use of Z is the smallest s with tau in s Z; s <= 1 is attainable): "
        + verdict
        + " The transient from the scenario's initial error is simulated with the thrusters by `make simulate`."
    )
    return lines


def table(results: list[Result]) -> str:
    width = max(len(r.id) for r in results)
    out = [f"{'id':<{width}}  {'max error':>9}  {'tol':>6}  result  statement"]
    for r in results:
        out.append(f"{r.id:<{width}}  {_fmt(r.error):>9}  {r.tolerance:>6.0e}  {'pass' if r.passed else 'FAIL':<6}  {r.statement}")
    return "\n".join(out)
