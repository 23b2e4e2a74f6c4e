"""Vessel files: load, validate and turn into the numbers and expressions of a craft.

A vessel file (``vessels/<name>.yaml``) is untrusted input. It is read with a
safe YAML loader that also refuses anchors, aliases, tags and duplicate keys
(:mod:`derivations.vessel_schema`); expressions go through the whitelist parser of
:mod:`derivations.expr`; the physics checks (positive definiteness, damping over the
operating envelope) are :mod:`derivations.vessel_physics`; the rigid-body mass matrix
comes from :func:`derivations.kinetics.rigid_body_mass_matrix`. Every problem raises
:class:`VesselError`, whose message is one line naming the file, the key and what is
wrong. The schema is documented in docs/vessel-format.md.

Conventions (SNAME, Fossen): SI units; ``added_mass`` is M_A = -[X_udot ...]
(positive diagonal), ``damping.linear`` is D_L = -[X_u ...], and the damping
matrix is D(nu)_ij = linear_ij + quadratic_ij |nu_j| + cubic_ij nu_j^2 + expressions_ij(nu).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import sympy as sp

from .expr import ExpressionError, parse_expression
from .kinematics import NU_NAMES, PLANAR_INDEX
from .kinetics import rigid_body_mass_matrix
from .vessel_physics import (
    ANGULAR_RATE_RANGE,
    LINEAR_SPEED_RANGE,
    REFERENCE_VALUE_MAX,
    check_damping,
    check_damping_envelope,
    check_damping_injection,
    check_gains,
    check_non_dissipative,
    default_integral_gain,
    default_reference,
    metric_rate_of,
    require_spd,
    require_symmetric,
    to_numpy,
)
from .vessel_schema import (
    ALLOCATION_KEYS,
    CONTROLLER_KEYS,
    DAMPING_KEYS,
    DEFAULT_INITIAL_ERROR,
    ENVELOPE_KEYS,
    INERTIA_KEYS,
    MAX_THRUSTERS,
    NAME_PATTERN,
    POSITION_MAX,
    REFERENCE_KEYS,
    RESTORING_KEYS,
    RIGID_BODY_KEYS,
    SIMULATION_KEYS,
    SOURCE_KEYS,
    THRUST_KEYS,
    THRUST_MAX,
    THRUSTER_KEYS,
    THRUSTER_NAME,
    TIME_CONSTANT_MAX,
    TOP_KEYS,
    TRAJECTORIES,
    UNIT_TOLERANCE,
    WEIGHT_MAX,
    WEIGHT_MIN,
    Checker,
    VesselError,
    kind_of,
    read_yaml,
    vessel_name,
)
from .vessel_types import Actuators, Gains, ReferenceParams, Restoring, SimulationSpec, Thruster, Vessel

__all__ = ["NAME_PATTERN", "Gains", "Restoring", "SimulationSpec", "Vessel", "VesselError", "load_vessel", "read_yaml", "vessel_name"]


def _planar(m6: sp.Matrix) -> sp.Matrix:
    return m6.extract(list(PLANAR_INDEX), list(PLANAR_INDEX))


def _load_inertia(chk: Checker, data: Any, dof: int) -> sp.Matrix:
    inertia = chk.mapping(data, "inertia", INERTIA_KEYS)
    has_total = "mass_matrix" in inertia
    has_rb = "rigid_body" in inertia
    if has_total == has_rb:
        raise chk.fail("inertia", "give exactly one of mass_matrix (M = M_RB + M_A) or rigid_body (+ added_mass)")
    if has_total:
        if "added_mass" in inertia:
            raise chk.fail("inertia.added_mass", "only allowed with rigid_body; mass_matrix is already the total M")
        M = chk.matrix(inertia["mass_matrix"], "inertia.mass_matrix", dof)
        require_spd(chk, to_numpy(M), "inertia.mass_matrix")
        return M
    rb = chk.mapping(inertia["rigid_body"], "inertia.rigid_body", RIGID_BODY_KEYS)
    mass = chk.number(rb["mass"], "inertia.rigid_body.mass")
    if mass <= 0:
        raise chk.fail("inertia.rigid_body.mass", f"must be positive, got {float(mass):g}")
    I_g = chk.matrix(rb["inertia"], "inertia.rigid_body.inertia", 3)
    require_spd(chk, to_numpy(I_g), "inertia.rigid_body.inertia")
    r_g = sp.Matrix(chk.vector(rb["r_g"], "inertia.rigid_body.r_g", 3))
    M_rb6 = rigid_body_mass_matrix(mass, I_g, r_g)
    M = M_rb6 if dof == 6 else _planar(M_rb6)
    if "added_mass" in inertia:
        M_A = chk.matrix(inertia["added_mass"], "inertia.added_mass", dof)
        ma = to_numpy(M_A)
        require_symmetric(chk, ma, "inertia.added_mass")
        neg = [i for i in range(dof) if ma[i, i] < 0]
        if neg:
            i = neg[0]
            raise chk.fail(
                f"inertia.added_mass[{i}][{i}]",
                f"is {ma[i, i]:g} < 0: added mass is M_A = -X_udot etc. (positive); "
                "the sign of the hydrodynamic derivative looks flipped",
            )
        M = M + M_A
        require_spd(chk, to_numpy(M), "inertia.added_mass", "M = M_RB + M_A is ")
    return M


def _load_envelope(chk: Checker, data: Any) -> tuple[float, float]:
    if data is None:
        return (LINEAR_SPEED_RANGE, ANGULAR_RATE_RANGE)
    env = chk.mapping(data, "operating_envelope", ENVELOPE_KEYS)
    out = []
    for key, default in (("speed", LINEAR_SPEED_RANGE), ("rate", ANGULAR_RATE_RANGE)):
        value = float(chk.number(env[key], f"operating_envelope.{key}")) if key in env else default
        if value <= 0:
            raise chk.fail(f"operating_envelope.{key}", f"must be positive, got {value:g}")
        out.append(value)
    return (out[0], out[1])


def _load_damping(chk: Checker, data: Any, dof: int, nu: sp.Matrix, envelope: tuple[float, float]) -> sp.Matrix:
    damping = chk.mapping(data, "damping", DAMPING_KEYS)
    if not damping:
        raise chk.fail("damping", "give at least one of linear, quadratic, cubic, expressions")
    names = {str(s): s for s in nu}
    parts: dict[str, sp.Matrix] = {}  # the terms of D by key, for naming the one at fault
    for key in ("linear", "quadratic", "cubic"):
        if key not in damping:
            continue
        mat = chk.matrix(damping[key], f"damping.{key}", dof)
        for i in range(dof):
            if mat[i, i] < 0:
                raise chk.fail(
                    f"damping.{key}[{i}][{i}]",
                    f"is {float(mat[i, i]):g} < 0: damping is D = -X_u etc. (positive); a negative "
                    "diagonal makes the craft anti-damped (sign of the hydrodynamic derivative flipped?)",
                )
        power = {"linear": None, "quadratic": 1, "cubic": 2}[key]
        part = sp.zeros(dof, dof)
        for j in range(dof):
            factor = 1 if power is None else (sp.Abs(nu[j]) if power == 1 else nu[j] ** 2)
            for i in range(dof):
                if mat[i, j] != 0:
                    part[i, j] = mat[i, j] * factor
        parts[f"damping.{key}"] = part
    if "expressions" in damping:

        def entry(value: Any, key: str) -> sp.Expr:
            if isinstance(value, str):
                try:
                    return parse_expression(value, names)
                except ExpressionError as err:
                    raise chk.fail(key, f"cannot parse {value[:40]!r}: {err}") from None
            return chk.number(value, key)

        parts["damping.expressions"] = chk.matrix(damping["expressions"], "damping.expressions", dof, entry)
    D = sp.zeros(dof, dof)
    for part in parts.values():
        D += part
    flags = {}
    for key in ("semidefinite_at_rest", "dissipative"):
        flags[key] = damping.get(key, key == "dissipative")
        if not isinstance(flags[key], bool):
            raise chk.fail(f"damping.{key}", f"must be true or false, got {kind_of(flags[key])}")
    if flags["semidefinite_at_rest"] and not flags["dissipative"]:
        raise chk.fail("damping.semidefinite_at_rest", "cannot be combined with dissipative: false, which already covers it")
    if flags["dissipative"]:
        check_damping(chk, D, nu, envelope, flags["semidefinite_at_rest"])
        check_damping_envelope(chk, parts, nu, envelope)
    else:
        check_non_dissipative(chk, D, nu, envelope)
    return D


def _load_restoring(chk: Checker, data: Any, dof: int, rigid_r_g: Any) -> Restoring | None:
    if data is None:
        return None
    if dof != 6:
        raise chk.fail("restoring", "only for dof: 6 (a 3-DOF craft in the horizontal plane has g = 0)")
    rest = chk.mapping(data, "restoring", RESTORING_KEYS)
    W = chk.number(rest["W"], "restoring.W")
    B = chk.number(rest["B"], "restoring.B")
    for key, val in (("W", W), ("B", B)):
        if val < 0:
            raise chk.fail(f"restoring.{key}", f"must be non-negative, got {float(val):g}")
    if "r_g" in rest:
        r_g = chk.vector(rest["r_g"], "restoring.r_g", 3)
    elif rigid_r_g is not None:
        r_g = chk.vector(rigid_r_g, "inertia.rigid_body.r_g", 3)
    else:
        raise chk.fail("restoring.r_g", "missing required key (no inertia.rigid_body.r_g to default to)")
    r_b = chk.vector(rest["r_b"], "restoring.r_b", 3)
    return Restoring(W=W, B=B, r_g=tuple(r_g), r_b=tuple(r_b))  # type: ignore[arg-type]


def _load_gains(chk: Checker, data: Any, dof: int) -> Gains:
    ctl = chk.mapping(data, "controller", CONTROLLER_KEYS)
    mats = {k: to_numpy(chk.matrix(ctl[k], f"controller.{k}", dof)) for k in CONTROLLER_KEYS if k in ctl}
    check_gains(chk, mats["Lambda"], mats["Pi"], mats["Kd"])
    if "Ki" in mats:
        require_spd(chk, mats["Ki"], "controller.Ki")
        Ki = mats["Ki"]
    else:
        Ki = default_integral_gain(mats["Lambda"], mats["Pi"], mats["Kd"])
    return Gains(Lambda=mats["Lambda"], Pi=mats["Pi"], Kd=mats["Kd"], Ki=Ki)


def _load_simulation(chk: Checker, data: Any, dof: int) -> SimulationSpec:
    if data is None:
        return SimulationSpec(initial_error=DEFAULT_INITIAL_ERROR[dof])
    sim = chk.mapping(data, "simulation", SIMULATION_KEYS)
    out: dict[str, Any] = {}
    if "trajectory" in sim:
        if sim["trajectory"] not in TRAJECTORIES:
            raise chk.fail("simulation.trajectory", f"must be one of {', '.join(TRAJECTORIES)}, got {sim['trajectory']!r}")
        out["trajectory"] = sim["trajectory"]
    for key in ("size", "period", "speed"):
        if key in sim:
            value = float(chk.number(sim[key], f"simulation.{key}"))
            if value <= 0:
                raise chk.fail(f"simulation.{key}", f"must be positive, got {value:g}")
            out[key] = value
    if "depth" in sim:
        out["depth"] = float(chk.number(sim["depth"], "simulation.depth"))
    if "initial_error" in sim:
        out["initial_error"] = tuple(float(x) for x in chk.vector(sim["initial_error"], "simulation.initial_error", dof))
    else:
        out["initial_error"] = DEFAULT_INITIAL_ERROR[dof]
    return SimulationSpec(**out)


def _load_reference(chk: Checker, data: Any, dof: int, gains: Gains, envelope: tuple[float, float]) -> ReferenceParams:
    lambda_diag = [float(gains.Lambda[i, i]) for i in range(dof)]
    defaults = default_reference(lambda_diag, envelope, dof, metric_rate_of(gains.Lambda, gains.Pi))
    sec = {} if data is None else chk.mapping(data, "reference", REFERENCE_KEYS)
    out: dict[str, tuple[float, ...]] = {}
    for key in REFERENCE_KEYS:
        where = f"reference.{key}"
        if key not in sec:
            values = defaults[key]
        elif isinstance(sec[key], list):
            values = tuple(float(x) for x in chk.vector(sec[key], where, dof))
        else:
            values = (float(chk.number(sec[key], where)),) * dof
        for i, value in enumerate(values):
            if not 0 < value <= REFERENCE_VALUE_MAX:
                name = f"{where}[{i}]" if key in sec and isinstance(sec[key], list) else where
                raise chk.fail(name, f"must be positive and at most {REFERENCE_VALUE_MAX:g}, got {value:g}")
        out[key] = values
    if "acceleration_limit" not in sec:
        out["acceleration_limit"] = tuple(w * v for w, v in zip(out["omega"], out["velocity_limit"]))
    return ReferenceParams(**out)


def _load_thruster(chk: Checker, data: Any, key: str, dof: int) -> Thruster:
    th = chk.mapping(data, key, THRUSTER_KEYS)
    name = th["name"]
    if not isinstance(name, str) or not THRUSTER_NAME.match(name):
        raise chk.fail(f"{key}.name", f"must match {THRUSTER_NAME.pattern} (a C identifier in lower case), got {kind_of(name)}")
    if th.get("azimuth", False) is not False:
        raise chk.fail(
            f"{key}.azimuth",
            "azimuth (rotatable) thrusters are not supported: the allocator is for fixed directions; a rotatable thruster "
            "can be entered as two fixed thrusters along x and y (the extended-thrust formulation, Fossen 2021, ch. 11) "
            "with box limits",
        )
    dim = 3 if dof == 6 else 2
    position = chk.vector(th["position"], f"{key}.position", dim)
    for i, x in enumerate(position):
        if abs(float(x)) > POSITION_MAX:
            raise chk.fail(f"{key}.position[{i}]", f"is {float(x):g} m, beyond the limit of {POSITION_MAX:g} m")
    if ("direction" in th) == ("angle_deg" in th):
        raise chk.fail(f"{key}.direction", "give exactly one of direction (a unit vector) or angle_deg (3 DOF)")
    if "angle_deg" in th:
        if dof != 3:
            raise chk.fail(f"{key}.angle_deg", "only for dof: 3 (a 6-DOF direction is a unit vector [dx, dy, dz])")
        angle = chk.number(th["angle_deg"], f"{key}.angle_deg")
        if abs(float(angle)) > 360:
            raise chk.fail(f"{key}.angle_deg", f"must be within [-360, 360] degrees, got {float(angle):g}")
        direction = [sp.cos(angle * sp.pi / 180), sp.sin(angle * sp.pi / 180)]
    else:
        direction = chk.vector(th["direction"], f"{key}.direction", dim)
        norm = float(sp.sqrt(sum(d * d for d in direction)))
        if abs(norm - 1) > UNIT_TOLERANCE:
            raise chk.fail(f"{key}.direction", f"must be a unit vector (norm 1 within {UNIT_TOLERANCE:g}), got norm {norm:.9g}")
    thrust = chk.mapping(th["thrust"], f"{key}.thrust", THRUST_KEYS)
    lo, hi = (float(chk.number(thrust[k], f"{key}.thrust.{k}")) for k in ("min", "max"))
    for k, v in (("min", lo), ("max", hi)):
        if abs(v) > THRUST_MAX:
            raise chk.fail(f"{key}.thrust.{k}", f"is {v:g} N, beyond the limit of {THRUST_MAX:g} N")
    if not lo < hi:
        raise chk.fail(f"{key}.thrust", f"min must be less than max, got min {lo:g} >= max {hi:g}")
    if lo > 0 or hi < 0:
        raise chk.fail(f"{key}.thrust", f"zero thrust must lie within [min, max] (min <= 0 <= max), got [{lo:g}, {hi:g}]")
    tc = None
    if "time_constant" in th:
        tc = float(chk.number(th["time_constant"], f"{key}.time_constant"))
        if not 0 < tc <= TIME_CONSTANT_MAX:
            raise chk.fail(f"{key}.time_constant", f"must be positive and at most {TIME_CONSTANT_MAX:g} s, got {tc:g}")
    return Thruster(name=name, position=tuple(position), direction=tuple(direction), thrust_min=lo, thrust_max=hi, time_constant=tc)


def _weights(chk: Checker, value: Any, key: str, count: int) -> tuple[float, ...]:
    values = tuple(float(x) for x in chk.vector(value, key, count))
    for i, w in enumerate(values):
        if not WEIGHT_MIN <= w <= WEIGHT_MAX:
            raise chk.fail(f"{key}[{i}]", f"must be positive, within [{WEIGHT_MIN:g}, {WEIGHT_MAX:g}], got {w:g}")
    return values


def _load_actuators(chk: Checker, data: Any, allocation: Any, dof: int) -> Actuators | None:
    if data is None:
        if allocation is not None:
            raise chk.fail("allocation", "needs an actuators section (the weights are per thruster)")
        return None
    if not isinstance(data, list) or not data:
        raise chk.fail("actuators", f"must be a non-empty list of thrusters, got {kind_of(data)}")
    if len(data) > MAX_THRUSTERS:
        raise chk.fail("actuators", f"has {len(data)} thrusters, more than the limit of {MAX_THRUSTERS}")
    thrusters = [_load_thruster(chk, item, f"actuators[{i}]", dof) for i, item in enumerate(data)]
    seen: set[str] = set()
    for i, t in enumerate(thrusters):
        if t.name in seen:
            raise chk.fail(f"actuators[{i}].name", f"duplicate thruster name {t.name!r}")
        seen.add(t.name)
    weights = {} if allocation is None else chk.mapping(allocation, "allocation", ALLOCATION_KEYS)
    Q = _weights(chk, weights["Q"], "allocation.Q", dof) if "Q" in weights else (1.0,) * dof
    W = _weights(chk, weights["W"], "allocation.W", len(thrusters)) if "W" in weights else (1.0,) * len(thrusters)
    return Actuators(thrusters=tuple(thrusters), Q=Q, W=W)


def _load_source(chk: Checker, data: Any) -> str:
    if isinstance(data, str):
        if not data.strip():
            raise chk.fail("source", "must cite where the numbers come from, got an empty string")
        return data.strip()
    src = chk.mapping(data, "source", SOURCE_KEYS)
    parts = []
    for key in SOURCE_KEYS:
        if key in src:
            if not isinstance(src[key], str) or not src[key].strip():
                raise chk.fail(f"source.{key}", f"must be non-empty text, got {kind_of(src[key])}")
            parts.append(src[key].strip())
    return "\n\n".join(parts)


def load_vessel(path: str | Path) -> Vessel:
    """Load and validate a vessel file; raise :class:`VesselError` on any problem."""
    path = Path(path)
    shown = str(path)
    name = vessel_name(path)
    data = read_yaml(path)
    chk = Checker(shown)
    top = chk.mapping(data, "", TOP_KEYS)
    dof = top["dof"]
    if isinstance(dof, bool) or dof not in (3, 6):
        raise chk.fail("dof", f"must be 3 or 6, got {dof!r}")
    description = top.get("description", "")
    if not isinstance(description, str):
        raise chk.fail("description", f"must be text, got {kind_of(description)}")
    source = _load_source(chk, top["source"])
    nu = sp.Matrix(sp.symbols(NU_NAMES[dof], real=True))
    M = _load_inertia(chk, top["inertia"], dof)
    rigid = top["inertia"].get("rigid_body") if isinstance(top["inertia"], dict) else None
    envelope = _load_envelope(chk, top.get("operating_envelope"))
    D = _load_damping(chk, top["damping"], dof, nu, envelope)
    restoring = _load_restoring(chk, top.get("restoring"), dof, rigid.get("r_g") if isinstance(rigid, dict) else None)
    gains = _load_gains(chk, top["controller"], dof)
    dissipative = bool(top["damping"].get("dissipative", True))
    if not dissipative:
        check_damping_injection(chk, D, nu, envelope, gains.Kd)
    simulation = _load_simulation(chk, top.get("simulation"), dof)
    reference = _load_reference(chk, top.get("reference"), dof, gains, envelope)
    actuators = _load_actuators(chk, top.get("actuators"), top.get("allocation"), dof)
    return Vessel(
        name=name,
        path=shown,
        dof=dof,
        description=description.strip(),
        source=source,
        nu=nu,
        M=M,
        D=D,
        restoring=restoring,
        gains=gains,
        simulation=simulation,
        envelope=envelope,
        semidefinite_at_rest=bool(top["damping"].get("semidefinite_at_rest", False)),
        dissipative=dissipative,
        reference=reference,
        actuators=actuators,
    )
