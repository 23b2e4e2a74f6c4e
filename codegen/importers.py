"""Vessel files from the formats users already have, and a commented template for a new craft.

- :func:`from_uuv_params`: the vehicle parameter YAML of uuv_simulator's controllers
  (mass, inertial, cog, cob, volume, density, Ma, linear_damping, quad_damping).
- :func:`from_coefficients`: a flat list of SNAME coefficients in the style of Fossen's MSS
  scripts (m, Iz, xg, X_udot, Y_v, X_uu for X_|u|u, X_uuu, Y_rv for Y_|r|v, ...).
- :func:`template`: the commented file of ``marine-ph new-vessel``.

Each importer returns the text of a vessel file and the list of assumptions it made; the
command line validates the text with :func:`derivations.vessel.load_vessel` before anything
is written, so a failed import leaves nothing behind.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from marine_ph.derivations.kinematics import NU_NAMES
from marine_ph.derivations.vessel import Vessel, VesselError, read_yaml

GRAVITY = 9.81
#: uuv_simulator's base_link is x forward, y left, z up (FLU); Fossen's {b} is FRD.
FLU_TO_FRD = np.diag([1.0, -1.0, -1.0])


def _fmt(x: float) -> str:
    if x == 0:
        return "0"
    return repr(float(x)) if abs(x) >= 1e-4 else f"{x:.6e}"


def _matrix_yaml(m: np.ndarray, indent: str) -> str:
    n = m.shape[0]
    if np.allclose(m, np.diag(np.diag(m)), rtol=0, atol=0):
        return " [" + ", ".join(_fmt(x) for x in np.diag(m)) + "]"
    rows = [indent + "  - [" + ", ".join(_fmt(x) for x in m[i]) + "]" for i in range(n)]
    return "\n" + "\n".join(rows)


def _vector_yaml(v: Any) -> str:
    return "[" + ", ".join(_fmt(float(x)) for x in v) + "]"


def _gains_yaml(M: np.ndarray, rate: float = 0.5, time_constant: float = 1.0) -> str:
    n = M.shape[0]
    kd = np.round(np.diag(M) / time_constant, 3)
    return (
        "controller:        # default gains (assumed: Lambda = Pi = 0.5 I, Kd = diag(M) / 1 s)\n"
        f"  Lambda: {_vector_yaml([rate] * n)}\n"
        f"  Pi: {_vector_yaml([rate] * n)}\n"
        f"  Kd: {_vector_yaml(kd)}\n"
    )


def _require(data: dict[str, Any], path: str, key: str) -> Any:
    if key not in data:
        raise VesselError(path, key, "missing required key of the uuv_simulator parameter file")
    return data[key]


def _array(path: str, key: str, value: Any, shape: tuple[int, ...]) -> np.ndarray:
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise VesselError(path, key, f"must be numbers of shape {shape}") from None
    if arr.shape != shape or not np.all(np.isfinite(arr)):
        raise VesselError(path, key, f"must be finite numbers of shape {shape}, got shape {arr.shape}")
    return arr


def _read_foreign_yaml(path: str) -> dict[str, Any]:
    data = read_yaml(Path(path))
    if not isinstance(data, dict):
        raise VesselError(path, "<top>", "must be a mapping")
    return data


def from_uuv_params(path: str) -> tuple[str, list[str]]:
    """A 6-DOF vessel file from uuv_simulator's vehicle params YAML."""
    data = _read_foreign_yaml(path)
    notes: list[str] = []
    mass = float(_array(path, "mass", _require(data, path, "mass"), ()))
    inertial = _require(data, path, "inertial")
    if not isinstance(inertial, dict):
        raise VesselError(path, "inertial", "must be a mapping ixx, iyy, izz, ixy, ixz, iyz")
    comp = {k: float(_array(path, f"inertial.{k}", inertial.get(k, 0.0), ())) for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
    I_flu = np.array(
        [[comp["ixx"], comp["ixy"], comp["ixz"]], [comp["ixy"], comp["iyy"], comp["iyz"]], [comp["ixz"], comp["iyz"], comp["izz"]]]
    )
    I_frd = FLU_TO_FRD @ I_flu @ FLU_TO_FRD
    notes.append("inertial: URDF tensor in base_link (FLU) about the CG, rotated to Fossen's FRD body frame (ixy, ixz change sign)")
    cog = FLU_TO_FRD @ _array(path, "cog", data.get("cog", [0, 0, 0]), (3,))
    cob = FLU_TO_FRD @ _array(path, "cob", _require(data, path, "cob"), (3,))
    notes.append("cog, cob: FLU -> FRD (y and z change sign)")
    Ma = _array(path, "Ma", _require(data, path, "Ma"), (6, 6))
    if not np.allclose(Ma, Ma.T, rtol=1e-6, atol=0):
        notes.append(f"Ma: not symmetric (max asymmetry {np.abs(Ma - Ma.T).max():.3g}); replaced by its symmetric part")
    Ma = (Ma + Ma.T) / 2
    notes.append("Ma: used as M_A (positive convention); uuv_simulator's plugin applies it in FRD already")

    def damping(key: str) -> np.ndarray:
        raw = _require(data, path, key)
        arr = np.array(raw, dtype=float) if isinstance(raw, list) else None
        if arr is None or arr.shape not in ((6,), (6, 6)) or not np.all(np.isfinite(arr)):
            raise VesselError(path, key, "must be 6 numbers (diagonal) or a 6x6 matrix")
        return -(np.diag(arr) if arr.shape == (6,) else arr)

    D_L = damping("linear_damping")
    D_q = damping("quad_damping")
    notes.append("linear_damping, quad_damping: SNAME derivatives (negative), negated to D_L, D_q (positive); D = D_L + D_q diag(|nu|)")
    volume = float(_array(path, "volume", _require(data, path, "volume"), ()))
    density = float(_array(path, "density", data.get("density", 1028.0), ()))
    if "density" not in data:
        notes.append("density: not given, assumed 1028 kg/m^3 (uuv_simulator's default)")
    W, B = mass * GRAVITY, density * GRAVITY * volume
    notes.append(f"W = m g and B = rho g V with g = {GRAVITY} m/s^2")
    M_rb_diag = np.concatenate([np.full(3, mass), np.diag(I_frd)])
    M_guess = np.diag(M_rb_diag) + np.diag(np.diag(Ma))
    notes.append("controller gains: not in the source; Lambda = Pi = 0.5 I, Kd = diag(M) / 1 s")
    name = data.get("model", Path(path).stem)
    text = (
        f"# Imported from {Path(path).name} by `marine-ph import-uuv`.\n"
        "dof: 6\n"
        f'description: "{name} (imported from uuv_simulator vehicle parameters)"\n'
        "source:\n"
        f'  reference: "uuv_simulator vehicle parameter file {Path(path).name} (model: {name})"\n'
        "  notes: >-\n    " + " ".join(n + "." for n in notes) + "\n"
        "inertia:\n"
        "  rigid_body:\n"
        f"    mass: {_fmt(mass)}\n"
        f"    inertia:{_matrix_yaml(I_frd, '    ')}\n"
        f"    r_g: {_vector_yaml(cog)}\n"
        f"  added_mass:{_matrix_yaml(Ma, '  ')}\n"
        "damping:\n"
        f"  linear:{_matrix_yaml(D_L, '  ')}\n"
        f"  quadratic:{_matrix_yaml(D_q, '  ')}\n"
        "restoring:\n"
        f"  W: {_fmt(W)}\n"
        f"  B: {_fmt(B)}\n"
        f"  r_g: {_vector_yaml(cog)}\n"
        f"  r_b: {_vector_yaml(cob)}\n" + _gains_yaml(M_guess)
    )
    return text, notes


def to_uuv_params(vessel: Vessel) -> str:
    """The inverse of :func:`from_uuv_params` for a 6-DOF vessel built from rigid_body, linear and quadratic damping."""
    if vessel.dof != 6 or vessel.restoring is None:
        raise ValueError("to_uuv_params needs a 6-DOF vessel with restoring data")
    data = yaml.safe_load(Path(vessel.path).read_text())
    rb = data["inertia"]["rigid_body"]
    mass = float(rb["mass"])
    I = np.array(rb["inertia"], dtype=float)
    I = np.diag(I) if I.ndim == 1 else I
    I_flu = FLU_TO_FRD @ I @ FLU_TO_FRD
    r = vessel.restoring
    density = 1028.0
    volume = float(r.B) / (density * GRAVITY)
    diag = lambda key: -np.diag(np.array(data["damping"][key], dtype=float))  # noqa: E731
    ma = np.array(data["inertia"]["added_mass"], dtype=float)
    out = {
        "mass": mass,
        "model": vessel.name,
        "inertial": {k: float(I_flu[i, j]) for k, (i, j) in {"ixx": (0, 0), "iyy": (1, 1), "izz": (2, 2), "ixy": (0, 1), "ixz": (0, 2), "iyz": (1, 2)}.items()},
        "cog": (FLU_TO_FRD @ np.array([float(x) for x in r.r_g])).tolist(),
        "cob": (FLU_TO_FRD @ np.array([float(x) for x in r.r_b])).tolist(),
        "volume": volume,
        "Ma": (np.diag(ma) if ma.ndim == 1 else ma).tolist(),
        "linear_damping": np.diag(diag("linear")).tolist(),
        "quad_damping": np.diag(diag("quadratic")).tolist(),
        "density": density,
    }
    return yaml.safe_dump(out, sort_keys=False)


# ------------------------------------------------------------------ SNAME coefficient lists

_COEF = re.compile(r"^(?P<force>[XYZKMN])_(?P<body>[uvwpqr]+?)(?P<dot>dot)?$")
RIGID_KEYS = {"m", "Ix", "Iy", "Iz", "Ixy", "Ixz", "Iyz", "xg", "yg", "zg", "xb", "yb", "zb", "W", "B", "dof", "name", "source", "operating_envelope"}
FORCES = "XYZKMN"


def from_coefficients(path: str) -> tuple[str, list[str]]:
    """A vessel file from a flat mapping of SNAME coefficients (MSS style).

    Keys: ``dof`` (3 or 6), ``source`` (citation), ``m``, ``Ix`` ``Iy`` ``Iz`` (about the CG),
    ``xg`` ``yg`` ``zg``, for 6 DOF ``W`` ``B`` ``xb`` ``yb`` ``zb``; and hydrodynamic derivatives
    ``F_adot`` (added mass), ``F_a`` (linear), ``F_aa`` (= F_|a|a), ``F_aaa`` (cubic), ``F_ba``
    (= F_|b|a, force proportional to |b| a), where F is X Y Z K M N and a, b are velocity names.
    """
    data = _read_foreign_yaml(path)
    notes: list[str] = []
    dof = data.get("dof")
    if dof not in (3, 6):
        raise VesselError(path, "dof", f"must be 3 or 6, got {dof!r}")
    names = NU_NAMES[dof]
    forces = "XYN" if dof == 3 else FORCES
    src = data.get("source")
    if not isinstance(src, str) or not src.strip():
        raise VesselError(path, "source", "missing: cite where the coefficients come from")
    n = dof
    M_A = np.zeros((n, n))
    lin = np.zeros((n, n))
    terms: list[list[list[str]]] = [[[] for _ in range(n)] for _ in range(n)]
    for key, value in data.items():
        if key in RIGID_KEYS:
            continue
        m = _COEF.match(str(key))
        if m is None or m["force"] not in forces or any(c not in names for c in m["body"]):
            raise VesselError(path, str(key), f"not a coefficient name of a {dof}-DOF craft (e.g. X_udot, Y_v, X_uu, N_rv)")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise VesselError(path, str(key), "must be a finite number")
        i = forces.index(m["force"])
        body = m["body"]
        if m["dot"]:
            if len(body) != 1:
                raise VesselError(path, str(key), "added-mass derivatives have one velocity, e.g. Y_vdot")
            M_A[i, names.index(body)] = -value
        elif len(body) == 1:
            lin[i, names.index(body)] = -value
        elif len(body) == 2:
            a, b = body[1], body[0]  # F_|b|a: acts on a, scaled by |b|
            terms[i][names.index(a)].append(f"{_fmt(-value)}*abs({b})")
        elif len(body) == 3 and len(set(body)) == 1:
            terms[i][names.index(body[0])].append(f"{_fmt(-value)}*{body[0]}**2")
        else:
            raise VesselError(path, str(key), "only F_a, F_adot, F_aa (|a|a), F_ba (|b|a) and F_aaa are understood")
    notes.append("added mass M_A = -F_adot; damping D = -(derivatives): linear, |b| a and a^3 terms as D(nu) entries")
    if not np.allclose(M_A, M_A.T):
        notes.append("M_A not symmetric as given: replaced by its symmetric part")
        M_A = (M_A + M_A.T) / 2

    def num(key: str, default: float | None = None) -> float:
        if key not in data:
            if default is None:
                raise VesselError(path, key, "missing required key")
            return default
        v = data[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise VesselError(path, key, "must be a finite number")
        return float(v)

    mass = num("m")
    I = np.array(
        [
            [num("Ix", 1.0 if dof == 3 else None), -num("Ixy", 0.0), -num("Ixz", 0.0)],
            [-num("Ixy", 0.0), num("Iy", 1.0 if dof == 3 else None), -num("Iyz", 0.0)],
            [-num("Ixz", 0.0), -num("Iyz", 0.0), num("Iz")],
        ]
    )
    if dof == 3:
        notes.append("3 DOF: only Iz of the inertia tensor matters; Ix = Iy = 1 placeholders keep the tensor valid")
    r_g = [num("xg", 0.0), num("yg", 0.0), num("zg", 0.0)]
    expressions = [[" + ".join(t) if t else "0" for t in row] for row in terms]
    has_expr = any(e != "0" for row in expressions for e in row)
    reference = yaml.safe_dump(src.strip(), default_style='"', width=1000).strip()
    lines = [
        f"# Imported from {Path(path).name} by `marine-ph import-coefficients`.",
        f"dof: {dof}",
        "source:",
        f"  reference: {reference}",
        "  notes: >-",
        "    " + " ".join(s + "." for s in notes),
        "inertia:",
        "  rigid_body:",
        f"    mass: {_fmt(mass)}",
        f"    inertia:{_matrix_yaml(I, '    ')}",
        f"    r_g: {_vector_yaml(r_g)}",
        f"  added_mass:{_matrix_yaml(M_A, '  ')}",
        "damping:",
        f"  linear:{_matrix_yaml(lin, '  ')}",
    ]
    if has_expr:
        lines.append("  expressions:")
        lines += ["    - [" + ", ".join(f'"{e}"' for e in row) + "]" for row in expressions]
    if dof == 6:
        lines += [
            "restoring:",
            f"  W: {_fmt(num('W'))}",
            f"  B: {_fmt(num('B'))}",
            f"  r_g: {_vector_yaml(r_g)}",
            f"  r_b: {_vector_yaml([num('xb', 0.0), num('yb', 0.0), num('zb', 0.0)])}",
        ]
    if "operating_envelope" in data:
        env = data["operating_envelope"]
        lines.append("operating_envelope: " + yaml.safe_dump(env, default_flow_style=True, width=1000).strip())
    M_guess = np.diag(np.concatenate([np.full(3 if dof == 6 else 2, mass), np.diag(I) if dof == 6 else [I[2, 2]]])) + np.diag(np.diag(M_A))
    notes.append("controller gains: not in the source; Lambda = Pi = 0.5 I, Kd = diag(M) / 1 s")
    return "\n".join(lines) + "\n" + _gains_yaml(M_guess), notes


# ------------------------------------------------------------------ template


def template(name: str, dof: int) -> str:
    """The commented vessel file written by ``marine-ph new-vessel NAME --dof 3|6``."""
    n = dof
    eta = ", ".join(("x", "y", "psi") if dof == 3 else ("x", "y", "z", "phi", "theta", "psi"))
    nu = ", ".join(NU_NAMES[dof])
    zeros = "[" + ", ".join(["0"] * n) + "]"
    six = dof == 6
    return f"""# {name}: a {dof}-DOF craft. Replace every REPLACE-ME number with a published value and cite it.
# Format: docs/vessel-format.md. SNAME notation, SI units, Fossen's conventions:
#   eta = [{eta}] in North-East-Down, nu = [{nu}] in the body frame (x forward, y starboard, z down).
# Check it with: marine-ph check vessels/{name}.yaml
dof: {dof}
description: "REPLACE-ME one line about the craft"
source:
  reference: "REPLACE-ME publication and table, or repository, path and commit"
  notes: >-
    REPLACE-ME what you converted: signs of hydrodynamic derivatives (M_A = -X_udot ..., D = -X_u ...),
    non-dimensional (bis) scaling, units, frames.
inertia:
  # either the total mass_matrix (M = M_RB + M_A, {n}x{n}) ...
  # mass_matrix: [[...], ...]
  # ... or the rigid body plus added mass:
  rigid_body:
    mass: REPLACE-ME              # kg
    inertia: [REPLACE-ME, REPLACE-ME, REPLACE-ME]   # kg m^2 about the CG: Ix, Iy, Iz (or a 3x3 tensor)
    r_g: [0, 0, 0]                # m, centre of gravity in the body frame
  added_mass: {zeros}   # M_A = -[X_udot, ...] (positive); a list is the diagonal, or give {n}x{n}
damping:                # D(nu) = linear + quadratic |nu_j| + cubic nu_j^2 + expressions; all positive (D = -X_u ...)
  linear: [REPLACE-ME{", REPLACE-ME" * (n - 1)}]
  quadratic: {zeros}
  # expressions: [["95 + 268*abs(v)", 0, ...], ...]   # strings in {nu}, + - * / ** abs
""" + (
        """restoring:            # weight and buoyancy, N; centres in m (z down: r_b above the CG has z < 0)
  W: REPLACE-ME
  B: REPLACE-ME
  r_b: [0, 0, REPLACE-ME]
"""
        if six
        else ""
    ) + f"""controller:           # default gains of the tracking controllers
  Lambda: [{", ".join(["0.5"] * n)}]   # 1/s
  Pi: [{", ".join(["0.5"] * n)}]       # metric
  Kd: [REPLACE-ME{", REPLACE-ME" * (n - 1)}]   # about diag(M) / (1 s)
simulation:           # the scenario of `make simulate`
  trajectory: circle  # line | circle | lemniscate
  size: 10.0          # m
  period: 60.0        # s{chr(10) + "  depth: 10.0        # m" if six else ""}
"""
