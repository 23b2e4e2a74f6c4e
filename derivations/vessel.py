"""Vessel files: load, validate and turn into the numbers and expressions of a craft.

A vessel file (``vessels/<name>.yaml``) is untrusted input. It is read with a
safe YAML loader that also refuses anchors, aliases, tags and duplicate keys;
expressions go through the whitelist parser of :mod:`derivations.expr`; every
problem raises :class:`VesselError`, whose message is one line naming the file,
the key and what is wrong. The schema is documented in docs/vessel-format.md.

Conventions (SNAME, Fossen): SI units; ``added_mass`` is M_A = -[X_udot ...]
(positive diagonal), ``damping.linear`` is D_L = -[X_u ...], and the damping
matrix is D(nu)_ij = linear_ij + quadratic_ij |nu_j| + cubic_ij nu_j^2 + expressions_ij(nu).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
import yaml

from .expr import ExpressionError, parse_expression
from .kinematics import NU_NAMES, PLANAR_INDEX, Smtrx

MAX_FILE_BYTES = 256 * 1024
NAME_PATTERN = re.compile(r"^[a-z][a-z0-9_]{0,47}$")
#: Velocity ranges (m/s, rad/s) over which sym(D(nu)) is required to be positive definite.
#: (defaults; a vessel file may narrow them with operating_envelope: {speed, rate}).
LINEAR_SPEED_RANGE = 5.0
ANGULAR_RATE_RANGE = 2.0
DAMPING_SAMPLES = 200
SYMMETRY_RTOL = 1e-9

TOP_KEYS = {
    "dof": True,
    "description": False,
    "source": True,
    "inertia": True,
    "damping": True,
    "restoring": False,
    "controller": True,
    "simulation": False,
    "operating_envelope": False,
}
ENVELOPE_KEYS = {"speed": False, "rate": False}
SIMULATION_KEYS = {"trajectory": False, "size": False, "period": False, "speed": False, "depth": False, "initial_error": False}
TRAJECTORIES = ("line", "circle", "lemniscate")
#: eta(0) - eta_d(0) of the default scenario (m, rad): 2 m off in surge and sway, 1 rad in heading.
DEFAULT_INITIAL_ERROR = {3: (2.0, -2.0, 1.0), 6: (2.0, -2.0, 1.0, 0.2, -0.1, 1.0)}
SOURCE_KEYS = {"reference": True, "notes": False}
INERTIA_KEYS = {"mass_matrix": False, "rigid_body": False, "added_mass": False}
RIGID_BODY_KEYS = {"mass": True, "inertia": True, "r_g": True}
DAMPING_KEYS = {
    "linear": False,
    "quadratic": False,
    "cubic": False,
    "expressions": False,
    "semidefinite_at_rest": False,
    "dissipative": False,
}
RESTORING_KEYS = {"W": True, "B": True, "r_g": False, "r_b": True}
CONTROLLER_KEYS = {"Lambda": True, "Pi": True, "Kd": True}


_YAML12_FLOAT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")


class VesselError(Exception):
    """A vessel file is invalid. ``str(err)`` is the one-line message for the user."""

    def __init__(self, path: str | Path, key: str, problem: str):
        self.path = str(path)
        self.key = key
        self.problem = problem
        super().__init__(f"{self.path}: {key}: {problem}")


@dataclass(frozen=True)
class Gains:
    """Controller gains phi(eta~) = Lambda eta~, metric Pi, damping injection Kd (n x n)."""

    Lambda: np.ndarray
    Pi: np.ndarray
    Kd: np.ndarray


@dataclass(frozen=True)
class Restoring:
    """Weight W and buoyancy B (N), centres of gravity and buoyancy r_g, r_b (m, {b})."""

    W: sp.Rational
    B: sp.Rational
    r_g: tuple[sp.Rational, sp.Rational, sp.Rational]
    r_b: tuple[sp.Rational, sp.Rational, sp.Rational]


@dataclass(frozen=True)
class SimulationSpec:
    """The tracking scenario of ``make simulate`` and of the tracking tests for this craft.

    ``trajectory``: line (constant heading, ``speed`` m/s), circle (radius ``size`` m, heading along
    the tangent, one turn per ``period`` s) or lemniscate (Gerono, half-width ``size`` m);
    ``depth`` (m, 6 DOF); ``initial_error``: eta(0) - eta_d(0) (m, rad), the craft starting at rest.
    """

    trajectory: str = "circle"
    size: float = 10.0
    period: float = 60.0
    speed: float = 0.5
    depth: float = 0.0
    initial_error: tuple[float, ...] = ()


@dataclass(frozen=True)
class Vessel:
    """A validated craft: numeric M, symbolic D(nu) and restoring data."""

    name: str
    path: str
    dof: int
    description: str
    source: str
    nu: sp.Matrix
    M: sp.Matrix
    D: sp.Matrix
    restoring: Restoring | None
    gains: Gains
    simulation: SimulationSpec
    envelope: tuple[float, float]  # (m/s, rad/s): the velocities over which D(nu) is validated
    semidefinite_at_rest: bool = False  # sym D(0) only positive semi-definite (no linear damping in some DOF)
    dissipative: bool = True  # False: sym D(nu) is indefinite somewhere in the envelope; Kd must dominate it


# ---------------------------------------------------------------- YAML loading


#: Deepest nesting of YAML nodes a vessel file may have (the shipped files need six levels).
MAX_NESTING = 32


class _TooDeep(yaml.YAMLError):
    def __init__(self, key: str, mark: Any):
        super().__init__(key)
        self.key, self.mark = key, mark


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader without anchors/aliases (no alias bombs), without duplicate keys, at most MAX_NESTING levels deep."""

    def __init__(self, stream: Any):
        super().__init__(stream)
        self._keys: list[str | None] = []

    def compose_node(self, parent: Any, index: Any) -> Any:
        if len(self._keys) >= MAX_NESTING:
            keys = [k for k in self._keys if k is not None]
            raise _TooDeep(".".join(keys) if keys else "<top>", self.peek_event().start_mark)
        self._keys.append(str(index.value) if isinstance(index, yaml.ScalarNode) else None)
        try:
            return self._compose_checked(parent, index)
        finally:
            self._keys.pop()

    def _compose_checked(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.constructor.ConstructorError(
                None, None, "YAML aliases (*name) are not allowed", event.start_mark
            )
        event = self.peek_event()
        anchor = getattr(event, "anchor", None)
        if anchor is not None:
            raise yaml.constructor.ConstructorError(
                None, None, "YAML anchors (&name) are not allowed", event.start_mark
            )
        return super().compose_node(parent, index)

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def read_yaml(path: Path) -> Any:
    """Read an untrusted YAML file (size-limited, UTF-8, no tags, anchors, aliases or duplicate keys); VesselError on any problem."""
    shown = str(path)
    if not path.exists():
        raise VesselError(shown, "<file>", "no such file")
    if not path.is_file():
        raise VesselError(shown, "<file>", "not a regular file")
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise VesselError(shown, "<file>", f"file is {size} bytes, larger than the limit of {MAX_FILE_BYTES}")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as err:
        raise VesselError(shown, "<file>", f"not UTF-8 text ({err.reason} at byte {err.start})") from None
    if not text.strip():
        raise VesselError(shown, "<file>", "file is empty")
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - _StrictLoader derives from SafeLoader
    except _TooDeep as err:
        where = f"line {err.mark.line + 1}, column {err.mark.column + 1}"
        raise VesselError(shown, err.key, f"nested more than {MAX_NESTING} levels deep (at {where})") from None
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "?"
        reason = (err.problem or err.context or "invalid YAML").strip()
        if "could not determine a constructor" in reason:
            reason = "YAML tags that construct objects are not allowed (" + reason + ")"
        raise VesselError(shown, f"<yaml {where}>", reason) from None
    except yaml.YAMLError as err:
        raise VesselError(shown, "<yaml>", " ".join(str(err).split())) from None
    except RecursionError:
        raise VesselError(shown, "<yaml>", "nested too deeply") from None


# ---------------------------------------------------------------- field checks


class _Checker:
    def __init__(self, path: str):
        self.path = path

    def fail(self, key: str, problem: str) -> VesselError:
        return VesselError(self.path, key, problem)

    def mapping(self, value: Any, key: str, spec: dict[str, bool]) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(key or "<top>", f"must be a mapping, got {_kind(value)}")
        prefix = f"{key}." if key else ""
        for k in value:
            if not isinstance(k, str) or k not in spec:
                hint = difflib.get_close_matches(str(k), list(spec), n=1)
                suggestion = f" (did you mean {hint[0]!r}?)" if hint else f" (valid keys: {', '.join(spec)})"
                raise self.fail(f"{prefix}{k}", f"unknown key{suggestion}")
        for k, required in spec.items():
            if required and k not in value:
                raise self.fail(f"{prefix}{k}", "missing required key")
        return value

    def number(self, value: Any, key: str) -> sp.Rational:
        if isinstance(value, str) and _YAML12_FLOAT.match(value.strip()):
            value = float(value)  # 1e3: a float in YAML 1.2, a string to PyYAML's YAML 1.1
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(key, f"must be a number, got {_kind(value)}")
        if not math.isfinite(value):
            raise self.fail(key, f"must be finite, got {value}")
        return sp.Integer(value) if isinstance(value, int) else sp.Rational(repr(value))

    def vector(self, value: Any, key: str, n: int) -> list[sp.Rational]:
        if not isinstance(value, list) or len(value) != n:
            raise self.fail(key, f"must be a list of {n} numbers, got {_shape(value)}")
        return [self.number(v, f"{key}[{i}]") for i, v in enumerate(value)]

    def matrix(self, value: Any, key: str, n: int, entry: Callable[[Any, str], sp.Expr] | None = None) -> sp.Matrix:
        """An n x n matrix, or a list of n numbers meaning its diagonal."""
        entry = entry or self.number
        if isinstance(value, list) and len(value) == n and all(not isinstance(v, list) for v in value):
            diag = [entry(v, f"{key}[{i}]") for i, v in enumerate(value)]
            return sp.diag(*diag)
        if (
            not isinstance(value, list)
            or len(value) != n
            or not all(isinstance(row, list) and len(row) == n for row in value)
        ):
            raise self.fail(key, f"must be a {n}x{n} matrix or a list of {n} diagonal entries, got {_shape(value)}")
        return sp.Matrix(n, n, lambda i, j: entry(value[i][j], f"{key}[{i}][{j}]"))


def _kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    if isinstance(value, str):
        shown = value if len(value) <= 30 else value[:27] + "..."
        return f"a string ({shown!r})"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


def _shape(value: Any) -> str:
    if isinstance(value, list):
        if value and all(isinstance(r, list) for r in value):
            lengths = sorted({len(r) for r in value})
            inner = "x".join(str(x) for x in lengths) if len(lengths) == 1 else "ragged"
            return f"{len(value)}x{inner}"
        return f"a list of {len(value)}"
    return _kind(value)


def _to_numpy(m: sp.Matrix) -> np.ndarray:
    return np.array(m.tolist(), dtype=float)


def _require_symmetric(chk: _Checker, m: np.ndarray, key: str) -> None:
    scale = max(float(np.max(np.abs(m))), 1e-300)
    asym = np.abs(m - m.T)
    if np.max(asym) > SYMMETRY_RTOL * scale:
        i, j = np.unravel_index(int(np.argmax(asym)), m.shape)
        raise chk.fail(key, f"not symmetric: [{i}][{j}] = {m[i, j]:g} but [{j}][{i}] = {m[j, i]:g}")


def _require_spd(chk: _Checker, m: np.ndarray, key: str, what: str = "") -> None:
    _require_symmetric(chk, m, key)
    eig = np.linalg.eigvalsh((m + m.T) / 2)
    scale = max(float(np.max(np.abs(eig))), 1e-300)
    if eig[0] <= 1e-12 * scale:
        kind = "singular" if abs(eig[0]) <= 1e-12 * scale else "indefinite"
        raise chk.fail(key, f"{what}not positive definite ({kind}: smallest eigenvalue {eig[0]:.6g})")


# ---------------------------------------------------------------- assembly


def rigid_body_mass_matrix(mass: sp.Expr, inertia_cg: sp.Matrix, r_g: sp.Matrix) -> sp.Matrix:
    """Fossen's M_RB about the body origin CO, from the inertia tensor about the CG.

    M_RB = [[m I, -m S(r_g)], [m S(r_g), I_g - m S(r_g)^2]] (parallel-axis theorem),
    the rigid-body part of M in eq. FossenmodelLagrange.
    """
    S = Smtrx(r_g)
    top = sp.Matrix.hstack(mass * sp.eye(3), -mass * S)
    bottom = sp.Matrix.hstack(mass * S, inertia_cg - mass * S * S)
    return sp.Matrix.vstack(top, bottom)


def _planar(m6: sp.Matrix) -> sp.Matrix:
    return m6.extract(list(PLANAR_INDEX), list(PLANAR_INDEX))


def _load_inertia(chk: _Checker, data: Any, dof: int) -> sp.Matrix:
    inertia = chk.mapping(data, "inertia", INERTIA_KEYS)
    has_total = "mass_matrix" in inertia
    has_rb = "rigid_body" in inertia
    if has_total == has_rb:
        raise chk.fail("inertia", "give exactly one of mass_matrix (M = M_RB + M_A) or rigid_body (+ added_mass)")
    if has_total:
        if "added_mass" in inertia:
            raise chk.fail("inertia.added_mass", "only allowed with rigid_body; mass_matrix is already the total M")
        M = chk.matrix(inertia["mass_matrix"], "inertia.mass_matrix", dof)
        _require_spd(chk, _to_numpy(M), "inertia.mass_matrix")
        return M
    rb = chk.mapping(inertia["rigid_body"], "inertia.rigid_body", RIGID_BODY_KEYS)
    mass = chk.number(rb["mass"], "inertia.rigid_body.mass")
    if mass <= 0:
        raise chk.fail("inertia.rigid_body.mass", f"must be positive, got {float(mass):g}")
    I_g = chk.matrix(rb["inertia"], "inertia.rigid_body.inertia", 3)
    _require_spd(chk, _to_numpy(I_g), "inertia.rigid_body.inertia")
    r_g = sp.Matrix(chk.vector(rb["r_g"], "inertia.rigid_body.r_g", 3))
    M_rb6 = rigid_body_mass_matrix(mass, I_g, r_g)
    M = M_rb6 if dof == 6 else _planar(M_rb6)
    if "added_mass" in inertia:
        M_A = chk.matrix(inertia["added_mass"], "inertia.added_mass", dof)
        ma = _to_numpy(M_A)
        _require_symmetric(chk, ma, "inertia.added_mass")
        neg = [i for i in range(dof) if ma[i, i] < 0]
        if neg:
            i = neg[0]
            raise chk.fail(
                f"inertia.added_mass[{i}][{i}]",
                f"is {ma[i, i]:g} < 0: added mass is M_A = -X_udot etc. (positive); "
                "the sign of the hydrodynamic derivative looks flipped",
            )
        M = M + M_A
        _require_spd(chk, _to_numpy(M), "inertia.added_mass", "M = M_RB + M_A is ")
    return M


def _load_envelope(chk: _Checker, data: Any) -> tuple[float, float]:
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


def _load_damping(chk: _Checker, data: Any, dof: int, nu: sp.Matrix, envelope: tuple[float, float]) -> sp.Matrix:
    damping = chk.mapping(data, "damping", DAMPING_KEYS)
    if not damping:
        raise chk.fail("damping", "give at least one of linear, quadratic, cubic, expressions")
    names = {str(s): s for s in nu}
    D = sp.zeros(dof, dof)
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
        for j in range(dof):
            factor = 1 if power is None else (sp.Abs(nu[j]) if power == 1 else nu[j] ** 2)
            for i in range(dof):
                if mat[i, j] != 0:
                    D[i, j] += mat[i, j] * factor
    if "expressions" in damping:

        def entry(value: Any, key: str) -> sp.Expr:
            if isinstance(value, str):
                try:
                    return parse_expression(value, names)
                except ExpressionError as err:
                    raise chk.fail(key, f"cannot parse {value[:40]!r}: {err}") from None
            return chk.number(value, key)

        D += chk.matrix(damping["expressions"], "damping.expressions", dof, entry)
    flags = {}
    for key in ("semidefinite_at_rest", "dissipative"):
        flags[key] = damping.get(key, key == "dissipative")
        if not isinstance(flags[key], bool):
            raise chk.fail(f"damping.{key}", f"must be true or false, got {_kind(flags[key])}")
    if flags["semidefinite_at_rest"] and not flags["dissipative"]:
        raise chk.fail("damping.semidefinite_at_rest", "cannot be combined with dissipative: false, which already covers it")
    if flags["dissipative"]:
        _check_damping(chk, D, nu, envelope, flags["semidefinite_at_rest"])
    else:
        _check_non_dissipative(chk, D, nu, envelope)
    return D


def velocity_samples(dof: int, count: int, envelope: tuple[float, float]) -> np.ndarray:
    """nu = 0 followed by ``count`` seeded velocities with |linear| <= envelope[0] m/s, |angular| <= envelope[1] rad/s."""
    rng = np.random.default_rng(20240611)
    half = dof // 2 if dof == 6 else 2
    scale = np.array([envelope[0]] * half + [envelope[1]] * (dof - half))
    return np.vstack([np.zeros(dof), rng.uniform(-1.0, 1.0, size=(count, dof)) * scale])


#: Levels per axis of the grid over the operating envelope (fractions of its half-widths).
ENVELOPE_GRID_LEVELS = (-1.0, -0.5, 0.0, 0.5, 1.0)


def envelope_grid(dof: int, envelope: tuple[float, float]) -> np.ndarray:
    """The 5^dof points of a grid over the operating-envelope box of nu: corners, edges and faces included.

    Damping entries grow with |nu_j|, so the worst deficit of sym D(nu) tends to sit where some
    velocities are zero and others extreme (CyberShip II: v = 0, |r| = max), which random samples miss.
    """
    half = dof // 2 if dof == 6 else 2
    scale = np.array([envelope[0]] * half + [envelope[1]] * (dof - half))
    levels = np.array(np.meshgrid(*[ENVELOPE_GRID_LEVELS] * dof, indexing="ij")).reshape(dof, -1).T
    return levels * scale


def _check_damping(chk: _Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], semidefinite_at_rest: bool) -> None:
    """sym(D(nu)) > 0 at nu = 0 and at seeded samples of nu within the operating envelope.

    With ``semidefinite_at_rest`` (a source that gives no linear damping in some DOF), sym(D(0)) need
    only be positive semi-definite; it must still be positive definite at every sampled nu != 0.
    """
    for where, Dn in _damping_samples(chk, D, nu, envelope):
        eig = np.linalg.eigvalsh((Dn + Dn.T) / 2)
        floor = 1e-12 * max(1.0, float(np.max(np.abs(eig))))
        at_rest = where == "nu = 0"
        if semidefinite_at_rest and at_rest:
            if eig[0] < -floor:
                raise chk.fail("damping", f"symmetric part of D(0) is not positive semi-definite (smallest eigenvalue {eig[0]:.6g})")
            continue
        if eig[0] <= floor:
            if at_rest and eig[0] >= -floor:
                hint = "; if the source gives no linear damping in some DOF, set damping.semidefinite_at_rest: true"
            else:
                hint = (
                    "; check the signs of the off-diagonal derivatives; if the published model really is not dissipative"
                    " here, set damping.dissipative: false (Kd must then outweigh it)"
                    if np.all(np.diag(Dn) > 0)
                    else ""
                )
            raise chk.fail(
                "damping",
                f"symmetric part of D(nu) is not positive definite at {where} (smallest eigenvalue {eig[0]:.6g}){hint}",
            )


def _damping_samples(
    chk: _Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], grid: bool = False
) -> Iterator[tuple[str, np.ndarray]]:
    """(where, D(nu)) at nu = 0 and the seeded envelope samples (and the envelope grid); fails on a non-finite D."""
    f = sp.lambdify([list(nu)], D, modules="numpy")
    points = velocity_samples(len(nu), DAMPING_SAMPLES, envelope)
    if grid:
        points = np.vstack([points, envelope_grid(len(nu), envelope)])
    for sample in points:
        with np.errstate(all="ignore"):
            Dn = np.asarray(f(sample), dtype=float)
        where = "nu = 0" if not sample.any() else "nu = [" + ", ".join(f"{x:.3g}" for x in sample) + "]"
        if not np.all(np.isfinite(Dn)):
            raise chk.fail("damping", f"D(nu) is not finite at {where}")
        yield where, Dn


def _check_non_dissipative(chk: _Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float]) -> None:
    """``dissipative: false``: a fitted model whose sym(D(nu)) is indefinite somewhere in the envelope.

    The diagonal of D(nu) must still be positive (a flipped sign is an error, not a model), and the flag must
    be needed: if sym(D(nu)) is positive definite at every sample, the file is asked to drop it. That Kd
    dominates the indefinite part is checked with the gains (:func:`_check_damping_injection`).
    """
    indefinite = False
    for where, Dn in _damping_samples(chk, D, nu, envelope):
        diag = np.diag(Dn)
        if np.any(diag <= 0):
            i = int(np.argmax(diag <= 0))
            raise chk.fail(
                "damping",
                f"D(nu)[{i}][{i}] = {diag[i]:.6g} is not positive at {where}: the diagonal must damp even with "
                "dissipative: false (sign of the hydrodynamic derivative flipped?)",
            )
        indefinite = indefinite or np.linalg.eigvalsh((Dn + Dn.T) / 2)[0] <= 0
    if not indefinite:
        raise chk.fail("damping.dissipative", "is false, but sym(D(nu)) is positive definite at every sample: remove the key")


def _check_damping_injection(chk: _Checker, D: sp.Matrix, nu: sp.Matrix, envelope: tuple[float, float], Kd: np.ndarray) -> None:
    """With ``dissipative: false``: sym(D(nu)) + sym(Kd) > 0 at nu = 0, every envelope sample and grid point."""
    for where, Dn in _damping_samples(chk, D, nu, envelope, grid=True):
        eig = np.linalg.eigvalsh((Dn + Dn.T) / 2 + (Kd + Kd.T) / 2)
        if eig[0] <= 1e-9 * max(1.0, float(np.max(np.abs(eig)))):
            raise chk.fail(
                "controller.Kd",
                f"sym(D(nu)) + Kd is not positive definite at {where} (smallest eigenvalue {eig[0]:.6g}); "
                "with damping.dissipative: false, Kd must outweigh the non-dissipative part of D",
            )


def _load_restoring(chk: _Checker, data: Any, dof: int, rigid_r_g: Any) -> Restoring | None:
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


def _load_gains(chk: _Checker, data: Any, dof: int) -> Gains:
    ctl = chk.mapping(data, "controller", CONTROLLER_KEYS)
    mats = {k: _to_numpy(chk.matrix(ctl[k], f"controller.{k}", dof)) for k in CONTROLLER_KEYS}
    _require_spd(chk, mats["Pi"], "controller.Pi")
    _require_spd(chk, mats["Kd"], "controller.Kd")
    P, L = mats["Pi"], mats["Lambda"]
    eig = np.linalg.eigvalsh(P @ L + L.T @ P)
    if eig[0] <= 0:
        raise chk.fail("controller.Lambda", f"Pi Lambda + Lambda^T Pi must be positive definite (smallest eigenvalue {eig[0]:.6g})")
    return Gains(Lambda=L, Pi=P, Kd=mats["Kd"])


def _load_simulation(chk: _Checker, data: Any, dof: int) -> SimulationSpec:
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


def _load_source(chk: _Checker, data: Any) -> str:
    if isinstance(data, str):
        if not data.strip():
            raise chk.fail("source", "must cite where the numbers come from, got an empty string")
        return data.strip()
    src = chk.mapping(data, "source", SOURCE_KEYS)
    parts = []
    for key in SOURCE_KEYS:
        if key in src:
            if not isinstance(src[key], str) or not src[key].strip():
                raise chk.fail(f"source.{key}", f"must be non-empty text, got {_kind(src[key])}")
            parts.append(src[key].strip())
    return "\n\n".join(parts)


def vessel_name(path: str | Path) -> str:
    """The vessel's name: the file stem, which must be a C identifier in lower case."""
    p = Path(path)
    name = p.stem
    if p.suffix not in (".yaml", ".yml") or not NAME_PATTERN.match(name):
        raise VesselError(
            str(path), "<name>", f"file name must be <name>.yaml with <name> matching {NAME_PATTERN.pattern}, got {p.name!r}"
        )
    return name


def load_vessel(path: str | Path) -> Vessel:
    """Load and validate a vessel file; raise :class:`VesselError` on any problem."""
    path = Path(path)
    shown = str(path)
    name = vessel_name(path)
    data = read_yaml(path)
    chk = _Checker(shown)
    top = chk.mapping(data, "", TOP_KEYS)
    dof = top["dof"]
    if isinstance(dof, bool) or dof not in (3, 6):
        raise chk.fail("dof", f"must be 3 or 6, got {dof!r}")
    description = top.get("description", "")
    if not isinstance(description, str):
        raise chk.fail("description", f"must be text, got {_kind(description)}")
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
        _check_damping_injection(chk, D, nu, envelope, gains.Kd)
    simulation = _load_simulation(chk, top.get("simulation"), dof)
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
    )
