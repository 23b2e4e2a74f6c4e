"""Property-based tests (hypothesis): the identities and the certificates hold for craft nobody wrote down.

A strategy draws a random but physically valid craft (3 or 6 DOF): a symmetric positive definite M with
off-diagonal terms (a total mass matrix, half of them badly conditioned with cond(M) drawn in [1e3, 1e4], or
a rigid body with a centre of gravity off the origin plus an added-mass matrix; a quarter or more nearly
isotropic, the translational block diagonal with entries within 0.2 % of each other), linear damping with off-diagonal terms (symmetric part positive definite, plus a
skew part), quadratic, cubic and expression terms, sometimes a DOF without linear damping
(``semidefinite_at_rest``), for 6 DOF weight, buoyancy and centres with the centre of buoyancy above
the centre of gravity (metacentrically stable), gains Lambda, Pi, Kd (Pi, Kd symmetric positive
definite, Pi Lambda + Lambda^T Pi > 0) and an operating envelope. Every number is rounded to 6
significant digits and written as a vessel file, so the file is the craft and the real validator
reads it. For each craft:

1. load (validated; the loaded M, D(0) and gains are exactly the file's numbers), derive, run the whole
   identity catalog (section III and the section-IV certificates; the certified rates are positive);
2. generate the code into a temporary folder (what ``make generate`` writes into generated/<name>/);
3. the generated C (double and float) compiled with the firmware warning flags and its generated test
   program run; the generated NumPy module and both C libraries (ctypes) against the 40-digit SymPy
   reference at the emitted test vectors and at points drawn for this example, with the accuracy
   criterion of docs/codegen.md, for any translational anisotropy and cond(M) up to ACCURACY_MAX_CONDITION (1e4);
4. identities checked on the generated code itself (Python and C double), not only against the
   reference: the power balance dH/dt = -nu^T D(nu) nu + nu^T tau of eq. pH-body (H_body differentiated
   along f_body), and for both controllers the closed-loop error dynamics of Propositions 3 and 4 and the
   certified contraction dW/dt <= -2 beta W of Corollaries 1 and 2 (W and p_r differentiated along the
   closed loop tau_body/f_body, tau_inertial/f_inertial).

test_corrupted_* show that these properties fail for a corrupted craft (and that the validator rejects
corrupted files), so they cannot pass vacuously; test_accuracy_finding_is_fixed keeps the two craft of the
former accuracy finding (nearly isotropic, strongly coupled) within the criterion.

Example counts: the environment variable HYPOTHESIS_PROFILE picks the profile. The default,
"random-craft", runs few examples, derandomized (the same craft on every run: CI is reproducible),
without shrinking, so ``make test`` stays within about a minute and a half; "deep" (``make deep-test``)
runs many random examples, shrinks a failure and keeps it in .hypothesis/ to replay it first next time.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import os
import re
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, Phase, assume, event, given, settings
from hypothesis import strategies as st
from hypothesis.database import DirectoryBasedExampleDatabase
from marine_ph.codegen.generate import generate_files
from marine_ph.codegen.output import replace_tree
from marine_ph.codegen.reference import reference, sample_points
from marine_ph.codegen.spec import API, FunctionSpec, function_specs
from marine_ph.codegen.verify import CLibrary, error_ratio
from marine_ph.derivations import Model, VesselError, derive, load_vessel
from marine_ph.derivations.certificates import rates
from marine_ph.derivations.identities import Samples, run_catalog, run_errata
from marine_ph.derivations.kinematics import ANGLE_MASK, NU_NAMES

from tests.conftest import ROOT, require_tool
from tests.test_codegen_support import C_FLAGS, run

# ---------------------------------------------------------------- hypothesis profiles

_COMMON: dict[str, Any] = {
    "deadline": None,  # one 6-DOF example takes ~30 s: derivation, catalog, code generation, compilation
    "suppress_health_check": [HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.filter_too_much],
    "print_blob": True,
}
settings.register_profile(
    "random-craft", derandomize=True, database=None, phases=(Phase.explicit, Phase.generate), max_examples=2, **_COMMON
)
settings.register_profile(
    "deep", derandomize=False, database=DirectoryBasedExampleDatabase(str(ROOT / ".hypothesis" / "examples")), max_examples=15, **_COMMON
)
PROFILE = os.environ.get("HYPOTHESIS_PROFILE", "random-craft")
#: Examples per test and profile; a profile not listed uses its own max_examples.
EXAMPLES = {"random-craft": {3: 3, 6: 1, "corrupted": 1}, "deep": {3: 60, 6: 15, "corrupted": 10}}


def _settings(kind: int | str) -> settings:
    parent = settings.get_profile(PROFILE)
    return settings(parent, max_examples=EXAMPLES.get(PROFILE, {}).get(kind, parent.max_examples))


# ---------------------------------------------------------------- the craft strategy

NAME = "random_craft"
DIGITS = 6
#: Fresh reference points per example (the 40-digit reference of a 6-DOF craft costs ~0.5 s a point).
FRESH_POINTS = {3: 3, 6: 2}
#: States per example at which the identities are checked on the generated code.
STATES = 4

#: A number in [0, 1] on a grid of 1e-6 (hypothesis shrinks it towards 0; no subnormal or huge values).
_unit = st.integers(0, 10**6).map(lambda k: k / 10**6)


def _round(x: float) -> float:
    """``x`` to DIGITS significant digits (a number the vessel file holds exactly)."""
    r = float(f"{float(x):.{DIGITS}g}")
    return 0.0 if r == 0 else r


def _rounded(A: np.ndarray) -> np.ndarray:
    return np.vectorize(_round, otypes=[float])(np.asarray(A, dtype=float))


def _rounded_symmetric(A: np.ndarray) -> np.ndarray:
    R = _rounded(np.triu(A))
    return np.triu(R) + np.triu(R, 1).T


def _between(draw: st.DrawFn, lo: float, hi: float, log: bool = False) -> float:
    u = draw(_unit)
    return lo * (hi / lo) ** u if log else lo + (hi - lo) * u


def _correlation(draw: st.DrawFn, n: int) -> np.ndarray:
    """A symmetric positive definite matrix with unit diagonal and non-zero off-diagonal terms.

    Either diagonally dominant (off-diagonal terms of random sign and size up to 0.9/(n-1): smallest
    eigenvalue >= 0.1; this is the branch of the simplest example, so that one is coupled too), or a
    normalised Gram matrix A A^T + c I with c from 1 down to 1e-3 (any SPD matrix, up to a condition number of
    several thousand: strong couplings, where nu = M^-1 p_b is ill-conditioned).
    """
    if draw(st.booleans()):
        A = np.array([[2 * draw(_unit) - 1 for _ in range(n)] for _ in range(n)])
        G = A @ A.T + _between(draw, 1.0, 1e-3, log=True) * np.eye(n)
        d = 1 / np.sqrt(np.diag(G))
        return G * d[:, None] * d[None, :]
    R = np.eye(n)
    hi = 0.9 / (n - 1)
    for i in range(n):
        for j in range(i + 1, n):
            sign = -1.0 if draw(st.booleans()) else 1.0
            R[i, j] = R[j, i] = sign * _between(draw, 0.02 * hi, hi)
    return R


def _spd(draw: st.DrawFn, diag: np.ndarray) -> np.ndarray:
    """SPD with the given diagonal: diag^1/2 R diag^1/2, R from :func:`_correlation`."""
    s = np.sqrt(np.asarray(diag, dtype=float))
    return s[:, None] * _correlation(draw, len(s)) * s[None, :]


def _skew(draw: st.DrawFn, diag: np.ndarray, size: float) -> np.ndarray:
    """A skew-symmetric matrix with entries up to ``size`` sqrt(d_i d_j)."""
    n = len(diag)
    K = np.zeros((n, n))
    for i in range(n):
        for j in range(i + 1, n):
            K[i, j] = (2 * draw(_unit) - 1) * size * np.sqrt(diag[i] * diag[j])
            K[j, i] = -K[i, j]
    return K


def _with_condition(M: np.ndarray, kappa: float) -> np.ndarray:
    """``M`` with its smallest eigenvalue lowered to lambda_max / kappa along its eigenvector, so cond(M) = kappa
    (``M`` itself when its condition number is kappa or more already)."""
    lam, V = np.linalg.eigh(M)
    low = lam[-1] / kappa
    if lam[0] <= low:
        return M
    out = M + (low - lam[0]) * np.outer(V[:, 0], V[:, 0])
    return (out + out.T) / 2


def _angular(n: int) -> np.ndarray:
    return np.array(ANGLE_MASK[n])


def _linear_ratios(draw: st.DrawFn, n: int, lo: float, hi: float) -> tuple[list[float], bool]:
    """Surge, sway (and heave) factors: surge in [lo, hi], each further DOF larger by a factor 1 + a; and whether
    they are nearly isotropic.

    Either a in [0, 1.5] (shrinking towards 1.5: the simplest example is anisotropic, as ships and most ROVs
    are), or nearly isotropic, a in [0, 1e-3] (down to a = 0: surge, sway and heave mass equal, where the
    inertial-frame time derivatives are differences of nearly equal masses).
    """
    out = [_between(draw, lo, hi)]
    near = draw(st.booleans()) and draw(st.booleans())
    for _ in range(n // 2 - 1 if n == 6 else 1):
        out.append(out[-1] * (1 + (_between(draw, 1e-3, 0.0) if near else _between(draw, 1.5, 0.0))))
    return out, near


def _isotropic_translation(M: np.ndarray, ratios: list[float]) -> np.ndarray:
    """``M`` with its translational block made diagonal, lambda_max(block) times ``ratios`` / ratios[0].

    A nearly isotropic craft has nearly equal translational eigenvalues, not only equal diagonal entries (with
    off-diagonal couplings, R M_t R^T still turns with the heading). Adding the positive semi-definite
    diag(lambda_max ratios / ratios[0]) - M_t to the block keeps M positive definite and its translational-rotational
    coupling as drawn.
    """
    k = len(ratios)
    block = M[:k, :k]
    target = np.linalg.eigvalsh(block)[-1] * np.asarray(ratios) / ratios[0]
    out = M.copy()
    out[:k, :k] = np.diag(target)
    return out


def _rigid_body_M(mass: float, inertia: np.ndarray, r_g: np.ndarray, n: int) -> np.ndarray:
    """Fossen's M_RB about CO (float; for the round-trip check and for scaling damping and gains)."""
    S = np.array([[0, -r_g[2], r_g[1]], [r_g[2], 0, -r_g[0]], [-r_g[1], r_g[0], 0]])
    M = np.block([[mass * np.eye(3), -mass * S], [mass * S, inertia - mass * S @ S]])
    return M if n == 6 else M[np.ix_([0, 1, 5], [0, 1, 5])]


@dataclass
class Craft:
    """A drawn craft: the sections of its vessel file (numbers already rounded) and what the loader must make of them."""

    dof: int
    data: dict[str, Any]
    M: np.ndarray  # the total inertia the file describes (float)
    D0: np.ndarray  # D(0) = the linear damping matrix
    seed: int  # for the points at which the generated code is checked
    notes: list[str] = field(default_factory=list)

    @property
    def text(self) -> str:
        return render_vessel(self.data)


def _num(x: Any) -> str:
    if isinstance(x, str):
        return json.dumps(x)
    return np.format_float_positional(float(x), trim="-")


def _yaml(value: Any, indent: int = 0) -> list[str]:
    pad = "  " * indent
    lines = []
    for key, v in value.items():
        if isinstance(v, dict):
            lines.append(f"{pad}{key}:")
            lines += _yaml(v, indent + 1)
        elif (isinstance(v, np.ndarray) and v.ndim == 2) or (isinstance(v, list) and v and isinstance(v[0], list)):
            lines.append(f"{pad}{key}:")
            lines += [f"{pad}  - [" + ", ".join(_num(x) for x in row) + "]" for row in (v.tolist() if isinstance(v, np.ndarray) else v)]
        elif isinstance(v, list | tuple | np.ndarray):
            lines.append(f"{pad}{key}: [" + ", ".join(_num(x) for x in (v.tolist() if isinstance(v, np.ndarray) else v)) + "]")
        elif isinstance(v, bool):
            lines.append(f"{pad}{key}: {'true' if v else 'false'}")
        else:
            lines.append(f"{pad}{key}: {_num(v)}")
    return lines


def render_vessel(data: dict[str, Any]) -> str:
    """The vessel file (YAML) of a craft's sections: block mappings, matrices as one flow row per line."""
    return "\n".join(_yaml(data)) + "\n"


@st.composite
def crafts(draw: st.DrawFn, dof: int) -> Craft:
    """A random, physically valid craft with ``dof`` degrees of freedom (see the module docstring)."""
    n = dof
    ang = _angular(n)
    mass = _between(draw, 5.0, 20000.0, log=True)  # kg
    length = _between(draw, 0.3, 8.0, log=True)  # m, a characteristic length
    scale = np.where(ang, mass * length**2, mass)  # kg (linear DOF), kg m^2 (angular DOF)
    notes = [f"mass {mass:.4g} kg, length {length:.3g} m"]
    inertia: dict[str, Any]
    rigid = draw(st.booleans())
    r_g = None
    if rigid:
        I_g = _rounded_symmetric(_spd(draw, mass * length**2 * np.array([_between(draw, 0.5, 0.05) for _ in range(3)])))
        r_g = _rounded(length * np.array([_between(draw, -0.05, 0.05), _between(draw, -0.05, 0.05), _between(draw, -0.02, 0.15)]))
        ratio = np.zeros(n)
        linear, near = _linear_ratios(draw, n, 0.05, 1.0)
        ratio[~ang] = linear
        ratio[ang] = [_between(draw, 1.0, 0.05) for _ in range(int(ang.sum()))]
        M_A = _spd(draw, ratio * scale)
        M_A = _rounded_symmetric(_isotropic_translation(M_A, linear) if near else M_A)
        m_r = _round(mass)
        inertia = {"rigid_body": {"mass": m_r, "inertia": I_g, "r_g": r_g}, "added_mass": M_A}
        M = _rigid_body_M(m_r, I_g, r_g, n) + M_A
        notes.append("rigid body + added mass")
    else:
        ratio = np.zeros(n)
        linear, near = _linear_ratios(draw, n, 1.0, 3.0)
        ratio[~ang] = linear
        ratio[ang] = [_between(draw, 0.6, 0.05) for _ in range(int(ang.sum()))]  # of mass length^2
        M = _spd(draw, ratio * scale)
        if near:
            M = _isotropic_translation(M, linear)
        notes.append("total mass matrix")
        if draw(st.booleans()):  # badly conditioned, as a large ship in SI units: cond(M) drawn up to the accuracy domain's edge
            M = _with_condition(M, _between(draw, 1e3, 0.98 * ACCURACY_MAX_CONDITION, log=True))
            notes.append("badly conditioned M (cond 1e3 to 1e4)")
        M = _rounded_symmetric(M)
        inertia = {"mass_matrix": M}
    Md = np.diag(M)

    # damping: D(nu) = D_L + diag(quadratic) |nu| + diag(cubic) nu^2 + expressions (diagonal, |nu_j| of another DOF)
    d = Md / np.array([_between(draw, 0.5, 30.0, log=True) for _ in range(n)])  # 1/time constants
    D_L = _spd(draw, d) + _skew(draw, d, 0.4)
    quadratic = np.array([_between(draw, 0.0, 2.0) for _ in range(n)]) * d
    damping: dict[str, Any] = {}
    semidefinite = draw(st.booleans()) and draw(st.booleans())
    if semidefinite:  # one DOF without linear damping (like BlueROV2 Heavy): D(0) only semi-definite
        k = draw(st.integers(0, n - 1))
        D_L[k, :] = 0.0
        D_L[:, k] = 0.0
        quadratic[k] = _between(draw, 0.2, 2.0) * d[k]
        notes.append(f"no linear damping in DOF {k}")
    D_L = _rounded(D_L)
    damping["linear"] = D_L
    damping["quadratic"] = _rounded(quadratic)
    if draw(st.booleans()):
        damping["cubic"] = _rounded(np.array([_between(draw, 0.0, 0.5) for _ in range(n)]) * d)
        notes.append("cubic damping")
    if draw(st.booleans()):
        names = NU_NAMES[n]
        expr: list[list[Any]] = [[0] * n for _ in range(n)]
        for i in range(n):
            j = (i + 1 + draw(st.integers(0, n - 2))) % n
            expr[i][i] = f"{_num(_round(_between(draw, 0.0, 1.0) * d[i]))}*abs({names[j]})"
        damping["expressions"] = [list(row) for row in expr]
        notes.append("damping expressions")
    if semidefinite:
        damping["semidefinite_at_rest"] = True

    # controller: Pi SPD, Lambda = Pi^-1 (S + K) with S SPD, K skew (so sym(Pi Lambda) = S > 0), Kd SPD
    p = np.array([_between(draw, 0.1, 3.0, log=True) for _ in range(n)])
    Pi = _rounded_symmetric(_spd(draw, p))
    s = p * np.array([_between(draw, 0.05, 1.5, log=True) for _ in range(n)])
    Lam = _rounded(np.linalg.solve(Pi, _spd(draw, s) + _skew(draw, s, 0.3)))
    Kd = _rounded_symmetric(_spd(draw, Md * np.array([_between(draw, 0.1, 3.0, log=True) for _ in range(n)])))
    margin = np.linalg.eigvalsh(Pi @ Lam + Lam.T @ Pi)[0] / np.abs(Pi @ Lam).max()
    assume(margin > 1e-4)  # holds by construction; the guard is against rounding only

    data: dict[str, Any] = {
        "dof": n,
        "description": f"random {n}-DOF craft drawn by tests/test_random_craft.py",
        "source": {"reference": "tests/test_random_craft.py (hypothesis strategy crafts); not a real vessel"},
        "inertia": inertia,
        "damping": damping,
    }
    if n == 6 and not draw(st.booleans()):  # restoring: the centre of buoyancy above the centre of gravity
        W = _round(9.81 * mass)
        B = _round(W * (1 + _between(draw, -0.05, 0.05)))
        cg = r_g if r_g is not None else _rounded(length * np.array([_between(draw, -0.05, 0.05), _between(draw, -0.05, 0.05), _between(draw, 0.0, 0.15)]))
        bg = length * np.array([_between(draw, -0.03, 0.03), _between(draw, -0.03, 0.03), -_between(draw, 0.01, 0.3)])
        restoring: dict[str, Any] = {"W": W, "B": B}
        if r_g is None or draw(st.booleans()):
            restoring["r_g"] = cg  # else it defaults to inertia.rigid_body.r_g
        restoring["r_b"] = _rounded(cg + bg)
        data["restoring"] = restoring
        notes.append(f"W {W:g} N, B {B:g} N, BG {float(-bg[2]):.3g} m")
    data["controller"] = {"Lambda": Lam, "Pi": Pi, "Kd": Kd}
    if draw(st.booleans()):
        data["operating_envelope"] = {"speed": _round(_between(draw, 0.5, 5.0)), "rate": _round(_between(draw, 0.2, 2.0))}
        notes.append("operating envelope")
    return Craft(dof=n, data=data, M=M, D0=D_L, seed=draw(st.integers(0, 2**32 - 1)), notes=notes)


# ---------------------------------------------------------------- checks


def write_craft(craft: Craft, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{NAME}.yaml"
    path.write_text(craft.text, encoding="utf-8")
    return path


def check_file_is_the_craft(model: Model, craft: Craft) -> None:
    """The loader read exactly the numbers of the file: M, D(0), the gains."""
    v = model.vessel
    M = np.array(v.M.tolist(), dtype=float)
    if "mass_matrix" in craft.data["inertia"]:
        np.testing.assert_array_equal(M, craft.M)
    else:
        np.testing.assert_allclose(M, craft.M, rtol=1e-13, atol=1e-13 * np.abs(craft.M).max())
    D0 = np.array(v.D.xreplace({s: 0 for s in v.nu}).tolist(), dtype=float)
    np.testing.assert_array_equal(D0, craft.D0)
    for key in ("Lambda", "Pi", "Kd"):
        np.testing.assert_array_equal(getattr(v.gains, key), craft.data["controller"][key])


def check_catalog(model: Model) -> None:
    """Every identity of the catalog passes (section III, section-IV certificates) and the certified rates are positive."""
    samples = Samples(model)
    failed = [f"{r.id}: error {r.error:.3g} > {r.tolerance:.0e} {r.detail}" for r in run_catalog(model, samples) if not r.passed]
    assert not failed, failed
    # the errata (printed forms that fail) are not a property of every craft: for a craft with a diagonal M and equal
    # surge and sway mass, M_eta = M and Proposition 4 as printed (E3, E5) is right; they must still evaluate
    assert all(np.isfinite(r.error) for r in run_errata(model, samples))
    r = rates(model)
    assert r.body > 0 and r.inertial > 0, r


def generate(model: Model, folder: Path) -> Path:
    """Write every generated file of ``model`` into ``folder`` (what ``make generate`` writes into generated/<name>/)."""
    replace_tree(folder, generate_files(model))
    return folder


def import_module(path: Path) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"random_craft_{abs(hash(str(path)))}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _args(spec: FunctionSpec, point: dict[str, list[float]]) -> list[np.ndarray]:
    return [np.array(point[i.name], dtype=np.float64).reshape(i.shape) for i in spec.inputs]


def fresh_references(model: Model, specs: list[FunctionSpec], seed: int) -> tuple[list[dict[str, list[float]]], dict[str, np.ndarray]]:
    """Points drawn for this example and the 40-digit reference of every generated function there."""
    points = sample_points(model, FRESH_POINTS[model.dof], seed)
    refs = {s.name: np.array([[float(x) for x in reference(s.function, p)] for p in points]) for s in specs}
    return points, refs


def check_python_reference(py: ModuleType, specs: list[FunctionSpec], out: Path, points: list[dict[str, list[float]]], refs: dict[str, np.ndarray]) -> None:
    """The generated NumPy module against the reference, point by point and as one batch: at the emitted test
    vectors and at the fresh points."""
    vectors = json.loads((out / "test_vectors.json").read_text())["functions"]
    bad = []
    for spec in specs:
        cases = vectors[spec.name]["cases"]
        sets = [
            ("vectors", [{k: v for k, v in c.items() if k != "output"} for c in cases], np.array([c["output"] for c in cases], dtype=float)),
            ("fresh", points, refs[spec.name]),
        ]
        for label, pts, ref in sets:
            f = getattr(py, spec.name)
            got = np.array([np.asarray(f(*_args(spec, p)), dtype=float).reshape(-1) for p in pts])  # one point each: the scalar path
            ratio = error_ratio(got, ref, "double")
            if not ratio <= 1.0:
                bad.append(f"{spec.name} at the {label} points: error {ratio:.3g} x tolerance")
            if spec.inputs:  # all points as one batch: the NumPy path
                per_point = [_args(spec, p) for p in pts]
                result = f(*[np.stack([a[k] for a in per_point]) for k in range(len(spec.inputs))])
                parts = result if isinstance(result, tuple) else (result,)  # the laws with integral action: (tau, z_dot)
                batch = np.concatenate([np.asarray(x, dtype=float).reshape(len(pts), -1) for x in parts], axis=1)
                ratio = error_ratio(batch, ref, "double")
                if not ratio <= 1.0:
                    bad.append(f"{spec.name} at the {label} points, as a batch: error {ratio:.3g} x tolerance")
    assert not bad, bad


#: The generated code is compared with the reference for craft of any translational anisotropy (down to surge, sway
#: and heave mass equal: the structured forms of derivations.inertial fold m11 - m22 exactly, so M_eta_dot and
#: S_L_christoffel carry no cancellation) and any cond(M) up to ACCURACY_MAX_CONDITION, with the criterion of
#: docs/codegen.md in both precisions: the functions of (eta, p) and (eta, p_b), ill-conditioned in p by cond(M),
#: evaluate p_b = J^T p and nu = M^-1 p_b in double-word arithmetic (docs/codegen.md, "Extended precision"). Beyond
#: it the code must still compile cleanly, its test program may report result failures only, and the identities on
#: the generated code hold with their own tolerances.
ACCURACY_MAX_CONDITION = 1e4


def translational_anisotropy(M: np.ndarray) -> float:
    """(lambda_max - lambda_min) / lambda_max of the translational block of M (surge-sway for 3 DOF)."""
    k = 3 if M.shape[0] == 6 else 2
    ev = np.linalg.eigvalsh(M[:k, :k])
    return float((ev[-1] - ev[0]) / ev[-1])


def accuracy_domain(model: Model) -> bool:
    """cond(M) <= ACCURACY_MAX_CONDITION (any translational anisotropy)."""
    M = np.array(model.M.tolist(), dtype=float)
    return float(np.linalg.cond(M)) <= ACCURACY_MAX_CONDITION


def program_failures(cdir: Path) -> list[str]:
    """Run the compiled generated test program; its ``FAIL <fn> case <k>: <what>`` lines (consistent with its summary)."""
    proc = subprocess.run([str(cdir / "test_prog")], cwd=cdir, capture_output=True, text=True, timeout=600)
    # the API's functions and the reference filter's two (init, step)
    summary = re.search(rf"{len(API) + 2} functions, \d+ cases, double and float: (\d+) failure\(s\)", proc.stdout)
    assert summary, proc.stdout[-3000:] + proc.stderr[-3000:]
    failures = [line for line in proc.stdout.splitlines() if line.startswith("FAIL ")]
    assert len(failures) == int(summary.group(1)) and (proc.returncode == 0) == (not failures), proc.stdout[-3000:]
    return failures


def build_c(cdir: Path, dof: int, allowed: tuple[str, ...] = ()) -> dict[str, CLibrary]:
    """Compile both precisions (lean and analysis libraries) with the firmware warning flags, run the generated test program, load both through ctypes.

    The test program must report 0 failures, except lines ``FAIL <fn> case <k>: <what>`` with ``what`` in
    ``allowed`` ("float result", "double result"; see ACCURACY_MAX_CONDITION); error paths must always pass.
    """
    require_tool("gcc")
    objs = []
    for stem, analysis in ((NAME, f"{NAME}_analysis"), (f"{NAME}_f32", f"{NAME}_analysis_f32")):
        for src in (stem, analysis):
            run(["gcc", *C_FLAGS, "-O1", "-fPIC", "-c", f"{src}.c", "-o", f"{src}.o"], cwd=cdir)
            objs.append(f"{src}.o")
        run(["gcc", "-shared", "-o", f"lib{stem}.so", f"{stem}.o", f"{analysis}.o", "-lm"], cwd=cdir)
    run(["gcc", *C_FLAGS, "-O1", "-o", "test_prog", f"test_{NAME}.c", *objs, "-lm"], cwd=cdir)
    other = [line for line in program_failures(cdir) if line.rpartition(": ")[2] not in allowed]
    assert not other, other
    return {
        "double": CLibrary(str(cdir / f"lib{NAME}.so"), NAME, dof, "double"),
        "float": CLibrary(str(cdir / f"lib{NAME}_f32.so"), f"{NAME}_f32", dof, "float"),
    }


def check_c_reference(
    libs: dict[str, CLibrary], specs: list[FunctionSpec], out: Path, points: list[dict[str, list[float]]], refs: dict[str, np.ndarray]
) -> None:
    """Both C libraries through ctypes against the reference, at the emitted vectors and the fresh points, with the criterion."""
    vectors = json.loads((out / "test_vectors.json").read_text())["functions"]
    bad = []
    for precision, lib in libs.items():
        for spec in specs:
            cases = vectors[spec.name]["cases"]
            sets = [("vectors", cases, np.array([c["output"] for c in cases], dtype=float)), ("fresh", points, refs[spec.name])]
            for label, pts, ref in sets:
                got = []
                for p in pts:
                    rc, value = lib.call(spec.name, [(i.name, np.array(p[i.name])) for i in spec.inputs], spec.output_sizes)
                    assert rc == 0, f"{precision} {spec.name} returned {rc}"
                    got.append(value)
                ratio = error_ratio(np.array(got), ref, precision)
                if not ratio <= 1.0:
                    bad.append(f"C {precision} {spec.name} at the {label} points: error {ratio:.3g} x tolerance")
    assert not bad, bad


class Api:
    """The generated functions of one backend, called one point at a time: api("f_body", eta, p_b, tau) -> array of the spec's shape."""

    def __init__(self, specs: list[FunctionSpec], py: ModuleType | None = None, lib: CLibrary | None = None):
        self.specs = {s.name: s for s in specs}
        self.py, self.lib = py, lib
        self.label = "Python" if py is not None else f"C {lib.precision if lib else '?'}"

    def __call__(self, name: str, *args: np.ndarray) -> np.ndarray:
        spec = self.specs[name]
        if self.py is not None:
            return np.asarray(getattr(self.py, name)(*args), dtype=float).reshape(spec.shape)
        assert self.lib is not None
        rc, out = self.lib.call(name, [(i.name, np.asarray(a, dtype=float).reshape(-1)) for i, a in zip(spec.inputs, args)], spec.output_sizes)
        assert rc == 0, f"{self.label} {name} returned {rc}"
        return out.reshape(spec.shape)


def derivative(f: Any, h: float) -> Any:
    """d/ds f(s) at s = 0: central differences at h and h/2, Richardson-extrapolated (error O(h^4))."""

    def central(step: float) -> Any:
        return (f(step) - f(-step)) / (2 * step)

    return (4 * central(h / 2) - central(h)) / 3


#: Step (s) of the finite differences along the motion, and the tolerances of the identities on the generated code.
STEP = 1e-3
#: Relative tolerance of an algebraic identity (as the catalog's TOL) and of one through a finite difference.
TOL_ALGEBRAIC = 1e-9
TOL_DIFFERENCE = 1e-9


@dataclass(frozen=True)
class State:
    eta: np.ndarray
    nu: np.ndarray
    tau: np.ndarray
    eta_d: np.ndarray
    eta_d_dot: np.ndarray
    eta_d_ddot: np.ndarray


def states(model: Model, seed: int, count: int = STATES) -> list[State]:
    """Seeded states: nu inside the operating envelope (where the certificates hold), pitch within 80 deg,
    the angular tracking errors within +-2.5 rad (so that ssa is the identity near the state)."""
    n = model.dof
    rng = np.random.default_rng(seed)
    ang = _angular(n)
    speed, rate = model.vessel.envelope
    vmax = np.where(ang, rate, speed)
    M = np.array(model.M.tolist(), dtype=float)
    out = []
    for _ in range(count):
        eta = rng.uniform(-50.0, 50.0, n)
        eta[ang] = rng.uniform(-np.pi, np.pi, int(ang.sum()))
        if n == 6:
            eta[4] = rng.uniform(-1.0, 1.0) * np.deg2rad(80.0)
        offset = np.where(ang, rng.uniform(-2.5, 2.5, n), rng.uniform(-5.0, 5.0, n))
        out.append(
            State(
                eta=eta,
                nu=0.95 * rng.uniform(-1.0, 1.0, n) * vmax,
                tau=rng.uniform(-0.5, 0.5, n) * np.diag(M),
                eta_d=eta - offset,
                eta_d_dot=rng.uniform(-1.0, 1.0, n) * np.minimum(vmax, 1.0),
                eta_d_ddot=rng.uniform(-0.3, 0.3, n) * np.minimum(vmax, 1.0),
            )
        )
    return out


def power_balance_error(api: Api, model: Model, seed: int) -> float:
    """Largest error, in units of its tolerance, of eq. pH-body/power on the generated code:
    d/dt H_body along f_body (finite differences of the generated H_body) = -nu^T D(nu) nu + nu^T tau."""
    n = model.dof
    M = api("mass_matrix")
    worst = 0.0
    for x in states(model, seed):
        p_b = M @ x.nu
        f = api("f_body", x.eta, p_b, x.tau)
        dH = derivative(lambda s, f=f, p_b=p_b, x=x: float(api("H_body", x.eta + s * f[:n], p_b + s * f[n:])), STEP)
        H = abs(float(api("H_body", x.eta, p_b)))
        nu = np.linalg.solve(M, p_b)
        dissipated = float(nu @ api("damping", nu) @ nu)
        supplied = float(nu @ x.tau)
        # the difference quotient loses about eps |H| / h to rounding: part of the tolerance
        tol = TOL_DIFFERENCE * (abs(dissipated) + abs(supplied)) + 100 * np.finfo(float).eps * H / STEP
        worst = max(worst, abs(dH - (supplied - dissipated)) / tol)
    return worst


def _ssa(x: np.ndarray, ang: np.ndarray) -> np.ndarray:
    return np.where(ang, (x + np.pi) % (2 * np.pi) - np.pi, x)


def tracking_errors(api: Api, model: Model, frame: str, seed: int) -> dict[str, float]:
    """Largest error, in units of its tolerance, of each claim about the closed loop with the generated controller.

    Body frame (Proposition 3, corrected; Corollary 1), state (eta, p_b), metric M:
        p_r = M J^-1 (eta_d_dot - Lambda eta~), sigma = p_b - p_r,
        eta~_dot = -Lambda eta~ + J M^-1 sigma,
        sigma_dot = -(C(nu) + D(nu) + Kd) M^-1 sigma - J^T Pi eta~.
    Inertial frame (Proposition 4, corrected; Corollary 2), state (eta, p), metric M_eta(eta):
        p_r = M_eta (eta_d_dot - Lambda eta~), sigma = p - p_r,
        eta~_dot = -Lambda eta~ + M_eta^-1 sigma,
        sigma_dot = -(C_eta - M_eta_dot + D_eta + Kd) M_eta^-1 sigma - Pi eta~.
    Both: W = eta~^T Pi eta~ / 2 + sigma^T metric^-1 sigma / 2 decreases with dW/dt <= -2 beta W, beta the
    certified rate (derivations.certificates.rates) for the default gains.
    The derivatives along the closed loop are finite differences of the generated functions
    (tau_<frame> and f_<frame> give the motion; mass_matrix, J_inv, M_eta give p_r).
    """
    n = model.dof
    ang = _angular(n)
    g = model.vessel.gains
    Lam, Pi, Kd = (np.asarray(getattr(g, k), dtype=float) for k in ("Lambda", "Pi", "Kd"))
    r = rates(model)
    beta = r.body if frame == "body" else r.inertial
    M = api("mass_matrix")
    worst = {"error dynamics eta": 0.0, "error dynamics sigma": 0.0, "contraction": 0.0}

    def metric(eta: np.ndarray) -> np.ndarray:
        return M if frame == "body" else api("M_eta", eta)

    for x in states(model, seed):
        p_b = M @ x.nu
        q = p_b if frame == "body" else np.linalg.solve(api("J", x.eta).T, p_b)  # p = J^-T p_b
        tau = api(f"tau_{frame}", x.eta, x.nu, x.eta_d, x.eta_d_dot, x.eta_d_ddot, Lam, Pi, Kd)
        f = api(f"f_{frame}", x.eta, q, tau)
        eta_dot, q_dot = f[:n], f[n:]

        def reference_at(s: float, x: State = x) -> tuple[np.ndarray, np.ndarray]:
            return x.eta_d + s * x.eta_d_dot + s * s / 2 * x.eta_d_ddot, x.eta_d_dot + s * x.eta_d_ddot

        def p_r(eta: np.ndarray, s: float) -> tuple[np.ndarray, np.ndarray]:
            eta_d, eta_d_dot = reference_at(s)
            e = _ssa(eta - eta_d, ang)
            v_ref = eta_d_dot - Lam @ e
            return (M @ (api("J_inv", eta) @ v_ref) if frame == "body" else api("M_eta", eta) @ v_ref), e

        pr, e = p_r(x.eta, 0.0)
        sigma = q - pr
        Mx = metric(x.eta)
        s_v = np.linalg.solve(Mx, sigma)
        # eta~_dot
        lhs = eta_dot - x.eta_d_dot
        rhs = -Lam @ e + (api("J", x.eta) @ s_v if frame == "body" else s_v)
        scale = max(np.abs(lhs).max(), np.abs(Lam @ e).max(), np.abs(rhs + Lam @ e).max())
        worst["error dynamics eta"] = max(worst["error dynamics eta"], np.abs(lhs - rhs).max() / (TOL_ALGEBRAIC * scale))
        # sigma_dot = q_dot - d/dt p_r along the closed loop
        dpr = derivative(lambda s, x=x, eta_dot=eta_dot: p_r(x.eta + s * eta_dot, s)[0], STEP)
        sigma_dot = q_dot - dpr
        if frame == "body":
            nu = x.nu
            A = api("coriolis", nu) + api("damping", nu) + Kd
            claimed = -A @ s_v - api("J", x.eta).T @ Pi @ e
        else:
            A = api("C_eta", x.eta, eta_dot) - api("M_eta_dot", x.eta, eta_dot) + api("D_eta", x.eta, eta_dot) + Kd
            claimed = -A @ s_v - Pi @ e
        scale = max(np.abs(q_dot).max(), np.abs(dpr).max(), np.abs(A @ s_v).max(), np.abs(Pi @ e).max())
        worst["error dynamics sigma"] = max(worst["error dynamics sigma"], np.abs(sigma_dot - claimed).max() / (TOL_DIFFERENCE * scale))

        # contraction: dW/dt <= -2 beta W
        def W(s: float, x: State = x, q: np.ndarray = q, eta_dot: np.ndarray = eta_dot, q_dot: np.ndarray = q_dot) -> float:
            eta = x.eta + s * eta_dot
            pr_s, e_s = p_r(eta, s)
            sig = q + s * q_dot - pr_s
            return float(e_s @ Pi @ e_s / 2 + sig @ np.linalg.solve(metric(eta), sig) / 2)

        W0, dW = W(0.0), derivative(W, STEP)
        excess = dW + 2 * beta * W0
        scale = abs(float(e @ Pi @ Lam @ e)) + abs(float(s_v @ A @ s_v)) + 2 * beta * W0
        worst["contraction"] = max(worst["contraction"], max(0.0, excess) / (TOL_DIFFERENCE * scale))
    return worst


def check_generated_identities(api: Api, model: Model, seed: int) -> None:
    bad = []
    err = power_balance_error(api, model, seed)
    if not err <= 1.0:
        bad.append(f"{api.label}: power balance of H_body along f_body: error {err:.3g} x tolerance")
    for frame in ("body", "inertial"):
        for claim, err in tracking_errors(api, model, frame, seed).items():
            if not err <= 1.0:
                bad.append(f"{api.label}: tau_{frame} closed loop, {claim}: error {err:.3g} x tolerance")
    assert not bad, bad


def exercise(craft: Craft, folder: Path) -> None:
    """The whole property for one craft: file -> model -> catalog -> generated code -> checks."""
    for note in craft.notes[1:]:
        event("restoring" if note.startswith("W ") else note)  # --hypothesis-show-statistics lists what was drawn
    model = derive(load_vessel(write_craft(craft, folder)))
    check_file_is_the_craft(model, craft)
    check_catalog(model)
    out = generate(model, folder / "generated")
    specs = function_specs(model)
    points, refs = fresh_references(model, specs, craft.seed)
    py = import_module(out / "python" / f"{NAME}.py")
    inside = accuracy_domain(model)
    M = np.array(model.M.tolist(), dtype=float)
    if translational_anisotropy(M) < 0.01:
        event("nearly isotropic translational inertia (anisotropy < 0.01)")
    if 1e3 <= np.linalg.cond(M) <= ACCURACY_MAX_CONDITION:
        event("cond(M) in [1e3, 1e4]")
    event("inside the accuracy domain" if inside else "outside the accuracy domain: no comparison with the reference")
    if inside:
        check_python_reference(py, specs, out, points, refs)
    libs = build_c(out / "c", model.dof, () if inside else ("float result", "double result"))
    if inside:
        check_c_reference(libs, specs, out, points, refs)
    for api in (Api(specs, py=py), Api(specs, lib=libs["double"])):
        check_generated_identities(api, model, craft.seed)


# ---------------------------------------------------------------- the properties


@_settings(3)
@given(craft=crafts(3))
def test_random_3dof_craft(craft: Craft, tmp_path_factory: pytest.TempPathFactory) -> None:
    folder = tmp_path_factory.mktemp("craft3")
    exercise(craft, folder)
    shutil.rmtree(folder)  # kept only when the example fails


@_settings(6)
@given(craft=crafts(6))
def test_random_6dof_craft(craft: Craft, tmp_path_factory: pytest.TempPathFactory) -> None:
    folder = tmp_path_factory.mktemp("craft6")
    exercise(craft, folder)
    shutil.rmtree(folder)


# ---------------------------------------------------------------- the properties can fail


def _replace_function(model: Model, name: str, output: sp.Matrix) -> Model:
    f = model.functions[name]
    return dataclasses.replace(model, functions={**model.functions, name: dataclasses.replace(f, output=output)})


def _failed(model: Model) -> set[str]:
    return {r.id for r in run_catalog(model, Samples(model)) if not r.passed}


@_settings("corrupted")
@given(craft=crafts(3))
def test_corrupted_craft_fails_the_properties(craft: Craft, tmp_path_factory: pytest.TempPathFactory) -> None:
    """Two corruptions of a drawn craft's model, each generated and compiled: the catalog and the checks on the
    generated code must catch them (and the same checks pass on the uncorrupted code of the same craft).

    1. tau_body replaced by Proposition 3 as printed (errata E2): the generated code still equals its own
       reference, so only identities can see it.
    2. f_body with 1 % less damping: pH-body and its power balance must fail.
    """
    folder = tmp_path_factory.mktemp("corrupted")
    model = derive(load_vessel(write_craft(craft, folder)))
    n = model.dof
    printed = dataclasses.replace(model.functions["tau_body_printed"], name="tau_body")
    wrong_controller = dataclasses.replace(model, functions={**model.functions, "tau_body": printed})
    f = model.functions["f_body"]
    less_damping = sp.Matrix.vstack(sp.zeros(n, 1), model.D * model.kin.nu / 100)
    wrong_field = _replace_function(model, "f_body", f.output + less_damping)

    assert "eq:virtualcontrolsystemTheorem/body" in _failed(wrong_controller)
    assert {"eq:pH-body", "eq:pH-body-Hamiltonian/power"} <= _failed(wrong_field)
    apis = {}
    for label, m in (("right", model), ("wrong controller", wrong_controller), ("wrong field", wrong_field)):
        out = generate(m, folder / label.replace(" ", "_"))
        libs = build_c(out / "c", n, ("float result", "double result"))  # consistent with its reference: passes when corrupted too
        specs = function_specs(m)
        apis[label] = (Api(specs, py=import_module(out / "python" / f"{NAME}.py")), Api(specs, lib=libs["double"]))
    for api in apis["right"]:
        check_generated_identities(api, model, craft.seed)
    for api in apis["wrong controller"]:
        errors = tracking_errors(api, model, "body", craft.seed)
        assert errors["error dynamics sigma"] > 1e3, errors
        assert errors["error dynamics eta"] <= 1.0, errors  # kinematics only: holds for any controller
        assert power_balance_error(api, model, craft.seed) <= 1.0  # the model itself is right
    for api in apis["wrong field"]:
        assert power_balance_error(api, model, craft.seed) > 10
    shutil.rmtree(folder)


@_settings("corrupted")
@given(craft=crafts(6))
def test_corrupted_vessel_files_are_rejected(craft: Craft, tmp_path_factory: pytest.TempPathFactory) -> None:
    """The strategy's craft are valid because they were built so, not because nothing is checked: the same
    file with one physical property broken is refused by the validator with the right key."""
    folder = tmp_path_factory.mktemp("rejected")
    load_vessel(write_craft(craft, folder))  # the drawn file is valid
    n = craft.dof

    def refused(change: Any, key: str) -> None:
        data = json.loads(json.dumps(craft.data, default=lambda a: a.tolist()))
        change(data)
        bad = dataclasses.replace(craft, data={k: _arrays(v) for k, v in data.items()})
        with pytest.raises(VesselError) as err:
            load_vessel(write_craft(bad, folder))
        assert err.value.key.startswith(key), str(err.value)

    def indefinite_inertia(d: dict) -> None:
        inertia = d["inertia"]
        target = inertia["mass_matrix"] if "mass_matrix" in inertia else inertia["added_mass"]
        # a coupling larger than the geometric mean of its diagonal entries: a 2x2 minor is negative
        big = 1.5 * np.sqrt(craft.M[0, 0] * craft.M[1, 1])
        target[0][1] = target[1][0] = _round(big + abs(target[0][1]))

    def anti_damped(d: dict) -> None:
        d["damping"]["linear"][n - 1][n - 1] = -abs(d["damping"]["linear"][n - 1][n - 1]) - 1.0

    def indefinite_damping(d: dict) -> None:
        lin = d["damping"]["linear"]
        k = next(i for i in range(n) if lin[i][i] > 0)
        j = next(i for i in range(n) if i != k)
        lin[k][j] = lin[j][k] = _round(3.0 * np.sqrt(abs(lin[k][k]) * max(abs(lin[j][j]), 1.0)) + 1.0)
        d["damping"].pop("semidefinite_at_rest", None)

    def unstable_gains(d: dict) -> None:
        d["controller"]["Lambda"] = [[-x for x in row] for row in d["controller"]["Lambda"]]

    def indefinite_metric(d: dict) -> None:
        d["controller"]["Pi"][0][0] = -d["controller"]["Pi"][0][0]

    refused(indefinite_inertia, "inertia.")
    refused(anti_damped, "damping.linear")
    refused(indefinite_damping, "damping")
    refused(unstable_gains, "controller.Lambda")
    refused(indefinite_metric, "controller.Pi")
    shutil.rmtree(folder)


def _arrays(value: Any) -> Any:
    """JSON-like sections back to the shapes render_vessel writes (matrices as numpy arrays, strings kept)."""
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list) and value and isinstance(value[0], list) and not any(isinstance(x, str) for row in value for x in row):
        return np.array(value, dtype=float)
    return value


# ---------------------------------------------------------------- the finding, pinned

#: Two valid 3-DOF craft drawn by the strategy for which the generated float C missed the accuracy criterion with
#: the chain-rule forms: "isotropic" (surge and sway mass equal: anisotropy 0.018; M_eta_dot 1.7x, S_L_christoffel
#: 2.5x the tolerance) and "coupled" (anisotropy 0.83, condition 340; E 1.1x the tolerance).
ACCURACY_FINDING_CRAFT = {
    "isotropic": """dof: 3
source: "tests/test_random_craft.py: a craft of the accuracy finding"
inertia:
  mass_matrix:
    - [5, 0.045, 0.00301869]
    - [0.045, 5, 0.00301869]
    - [0.00301869, 0.00301869, 0.0225]
damping:
  linear:
    - [10, -3.91, -0.262291]
    - [4.09, 10, -0.262291]
    - [0.274366, 0.274366, 0.045]
controller:
  Lambda:
    - [0.0497324, -0.0151362, -0.0148686]
    - [0.0148686, 0.05, -0.0148686]
    - [0.0148686, 0.0151362, 0.0502676]
  Pi:
    - [0.1, 0.0009, 0.0009]
    - [0.0009, 0.1, 0.0009]
    - [0.0009, 0.0009, 0.1]
  Kd:
    - [0.5, 0.0045, 0.000301869]
    - [0.0045, 0.5, 0.000301869]
    - [0.000301869, 0.000301869, 0.00225]
""",
    "coupled": """dof: 3
source: "tests/test_random_craft.py: a craft of the accuracy finding"
inertia:
  mass_matrix:
    - [5.15977, 3.66808, 0.505982]
    - [3.66808, 5.16921, 0.348307]
    - [0.505982, 0.348307, 0.0758611]
damping:
  linear:
    - [9.74645, -0.366145, 0.543846]
    - [7.38602, 9.69091, 0.341037]
    - [-0.0249702, 0.905249, 0.0518704]
  quadratic: [0, 10.1617, 0.00682469]
  cubic: [0.00984391, 0.169872, 0.00000256758]
  expressions:
    - ["0.00167639*abs(r)", 0, 0]
    - [0, "0.00271346*abs(u)", 0]
    - [0, 0, "0.00000824739*abs(v)"]
controller:
  Lambda:
    - [0.696857, 0.109793, 0.0669017]
    - [-0.0610731, 0.00520181, -0.0107524]
    - [0.185461, 0.0511527, 0.0530541]
  Pi:
    - [0.10188, 0.0383964, -0.000930411]
    - [0.0383964, 0.100323, 0.0116592]
    - [-0.000930411, 0.0116592, 0.102754]
  Kd:
    - [0.527255, -0.00602921, -0.00336263]
    - [-0.00602921, 0.517579, 0.000569643]
    - [-0.00336263, 0.000569643, 0.00759866]
""",
}


@pytest.mark.parametrize("case", sorted(ACCURACY_FINDING_CRAFT))
def test_accuracy_finding_is_fixed(case: str, tmp_path: Path) -> None:
    """The craft of the former finding, inside the accuracy domain: the catalog passes, the generated test program
    reports no failure in either precision, and both C libraries and the NumPy module meet the criterion at the
    vectors and at fresh points (M_eta_dot, S_L_christoffel, E, S_H and f_body among them)."""
    (tmp_path / f"{NAME}.yaml").write_text(ACCURACY_FINDING_CRAFT[case])
    model = derive(load_vessel(tmp_path / f"{NAME}.yaml"))
    assert accuracy_domain(model)
    check_catalog(model)
    out = generate(model, tmp_path / "generated")
    specs = function_specs(model)
    points, refs = fresh_references(model, specs, seed=sum(map(ord, case)))
    check_python_reference(import_module(out / "python" / f"{NAME}.py"), specs, out, points, refs)
    check_c_reference(build_c(out / "c", 3), specs, out, points, refs)


#: Craft with cond(M) about 1e4 from strong correlations of the inertia (not from scaling): 3 DOF (eigenvalues 0.011,
#: 42, 112 kg, kg m^2) and 6 DOF (eigenvalues 0.06 to 600, all six DOF mixed). Evaluated in the working precision,
#: nu = M^-1 J^T p loses cond(M) units of roundoff: L, E, S_H, D_H, the vector fields and the Hamiltonians missed
#: the criterion by up to 375x (float) and 112x (double); with the double-word block they are within 0.1 of it.
ILL_CONDITIONED_CRAFT = {
    3: """dof: 3
source:
  reference: "tests/test_random_craft.py: strongly correlated surge, sway and yaw inertia (cond(M) 9.9e3)"
inertia:
  mass_matrix:
    - [50, -21.4388, -9.92415]
    - [-21.4388, 70, 48.2032]
    - [-9.92415, 48.2032, 33.75]
damping:
  linear: [16.6667, 23.3333, 11.25]
  quadratic: [10, 14, 6.75]
controller:
  Lambda: [0.5, 0.5, 0.5]
  Pi: [1, 1, 1]
  Kd: [50, 70, 33.75]
""",
    6: """dof: 6
source:
  reference: "tests/test_random_craft.py: the inertia of every DOF correlated (cond(M) 1.0e4)"
inertia:
  mass_matrix:
    - [158.55, 37.801, 35.003, -166.487, 87.709, -31.668]
    - [37.801, 127.336, 12.895, -100.696, 75.751, -14.434]
    - [35.003, 12.895, 65.592, 6.527, -0.294, -79.277]
    - [-166.487, -100.696, 6.527, 387.415, -155.285, -96.526]
    - [87.709, 75.751, -0.294, -155.285, 143.246, 34.477]
    - [-31.668, -14.434, -79.277, -96.526, 34.477, 142.92]
damping:
  linear: [74.82, 69.48, 728.4, 268.8, 309.77, 105.0]
  quadratic: [748.22, 992.53, 1821.01, 672.0, 774.44, 523.27]
restoring:
  W: 18274.75
  B: 18538.26
  r_g: [0.0, 0.0, 0.0]
  r_b: [0.0, 0.0, -0.3]
controller:
  Lambda: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
  Pi: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
  Kd: [2640, 3080, 5520, 1060, 1640, 920]
""",
}


def _ill_conditioned(dof: int, folder: Path) -> tuple[Model, Path, list[FunctionSpec]]:
    (folder / f"{NAME}.yaml").write_text(ILL_CONDITIONED_CRAFT[dof])
    model = derive(load_vessel(folder / f"{NAME}.yaml"))
    assert 9e3 < np.linalg.cond(np.array(model.M.tolist(), dtype=float)) <= ACCURACY_MAX_CONDITION
    return model, generate(model, folder / "generated"), function_specs(model)


@pytest.mark.parametrize("dof", [3, 6])
def test_ill_conditioned_craft_within_criterion(dof: int, tmp_path: Path) -> None:
    """cond(M) ~ 1e4 from correlations: the generated test program reports no failure in either precision, and both C
    libraries and the NumPy module (point by point and batched) meet the criterion at the vectors and at fresh points,
    every function."""
    model, out, specs = _ill_conditioned(dof, tmp_path)
    points, refs = fresh_references(model, specs, seed=9923 + dof)
    check_python_reference(import_module(out / "python" / f"{NAME}.py"), specs, out, points, refs)
    check_c_reference(build_c(out / "c", dof), specs, out, points, refs)


def test_ill_conditioned_craft_needs_the_double_word_block(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The planted defect of the test above: the same 3-DOF craft generated without the double-word block (p_b and nu
    in the working precision) misses the criterion, in the C test program and through ctypes."""
    import marine_ph.codegen.program as program

    monkeypatch.setattr(program, "block", lambda spec: None)
    model, out, specs = _ill_conditioned(3, tmp_path)
    assert "_dw_" not in (out / "c" / f"{NAME}_analysis.c").read_text()
    with pytest.raises(AssertionError, match="FAIL L case"):
        build_c(out / "c", 3)
    libs = build_c(out / "c", 3, ("float result", "double result"))
    points, refs = fresh_references(model, specs, seed=9926)
    L = [s for s in specs if s.name == "L"]
    for precision, lib in libs.items():
        with pytest.raises(AssertionError, match=f"C {precision} L at the vectors points: error"):
            check_c_reference({precision: lib}, L, out, points, refs)


ISOTROPIC_CRAFT = """dof: 3
source: "tests/test_random_craft.py: equal surge and sway mass, no coupling (a symmetric ROV in the plane)"
inertia:
  mass_matrix: [5, 5, 0.3]
damping:
  linear: [10, 10, 0.5]
controller:
  Lambda: [0.5, 0.5, 0.5]
  Pi: [1, 1, 1]
  Kd: [5, 5, 0.3]
"""


def test_isotropic_craft_passes_the_catalog(tmp_path: Path) -> None:
    """Regression (found with this file): for M = diag(m, m, I_z), M_eta = M is constant and both sides of
    eq:CoriolisInertial and eq:Cortiolis-Smatrix/christoffel vanish identically; measured against max(|lhs|, |rhs|)
    the rounding noise failed them (error 1). They are now measured against the size of their terms."""
    (tmp_path / f"{NAME}.yaml").write_text(ISOTROPIC_CRAFT)
    model = derive(load_vessel(tmp_path / f"{NAME}.yaml"))
    samples = Samples(model)
    C_eta = samples.eval("C_eta", samples.eta, samples.eta_dot)
    vanishing = np.abs(np.einsum("nij,nj->ni", C_eta, samples.eta_dot)).max() / (np.abs(C_eta).max() * np.abs(samples.eta_dot).max())
    assert vanishing < 1e-14  # C_eta eta_dot = 0 for this craft, C_eta itself is not zero
    results = {r.id: r for r in run_catalog(model, samples)}
    for ident in ("eq:CoriolisInertial", "eq:Cortiolis-Smatrix/christoffel"):
        assert results[ident].passed and results[ident].error < 1e-12, results[ident]
    check_catalog(model)
