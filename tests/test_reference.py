"""The reference filter (Fossen 2021, ch. 12, limits inside the jerk) in every backend.

Each backend (the derivation itself, the generated NumPy module, C double, C float, CasADi) runs a large
setpoint step (the velocity limit binds on every translation) and a small one (no limit binds). On every
run: the outputs are one piecewise-cubic trajectory (finite differences of eta_d and eta_d_dot against the
exact averages of their derivatives, to rounding), the limits hold at every sample, the filter settles on the
setpoint, and a heading setpoint 350 deg away goes the short way (-10 deg). The backends agree (C double and
CasADi with the NumPy module to 1e-12 relative, C float to ten times the float RTOL of the pose scale). Planted defects: clipping
after the update, a missing ssa and a C filter without the upper clamp each fail these checks, and a velocity
bound with a/1.9 for a/2 fails the generated test program's single call at the first step on the limit.

The stored angles are wrapped: from 2e4 rad on every angle, turning more than ten times, every backend keeps them in
[-pi, pi) and ssa(eta_d+ - eta_d) within 8 ulps of pi of the displacement its derivatives give (the velocity limit
binding or not), init wraps, and the wrap's range and rounding are as documented; a wrap that returns its angle
unchanged fails in C, NumPy, the derivation and the generated test program.
"""

from __future__ import annotations

import ctypes as ct
import dataclasses
import math
import re
import subprocess
from collections.abc import Callable
from fractions import Fraction
from functools import cache
from pathlib import Path

import casadi
import mpmath
import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.vectors import reference_run
from marine_ph.codegen.verify import FLOOR, RTOL, compile_shared
from marine_ph.derivations import reference_model as rm
from marine_ph.derivations.vessel import load_vessel

from tests.conftest import require_tool
from tests.test_codegen_support import C_FLAGS, GENERATED, ROOT, VESSELS, load_module, python_module

EPS = {"double": float(np.finfo(np.float64).eps), "float": float(np.finfo(np.float32).eps)}
#: Units of roundoff allowed in the derivative-consistency and limit checks.
ROUNDOFF_UNITS = 64
BACKENDS = ("derivation", "python", "c_double", "c_float", "casadi")
ERR = {"OK": 0, "NULL": -1, "NONFINITE": -2, "RANGE": -4, "DOMAIN": -5}


@cache
def params(vessel: str) -> rm.ReferenceParams:
    ref = load_vessel(ROOT / "vessels" / f"{vessel}.yaml").reference
    assert ref is not None
    return ref


def scenario(vessel: str, kind: str) -> tuple[np.ndarray, np.ndarray, float, int]:
    """(eta0, setpoint, dt, steps): a step of 10 v_max/omega per translation (large) or 1 % of it (small)."""
    p = params(vessel)
    n = len(p.omega)
    mask = rm.ANGLE_MASK[n]
    eta0 = np.array([1.5, -2.0, 0.5, 0.1, -0.05, 0.3][:n] if n == 6 else [1.5, -2.0, 0.3])
    size = 10.0 if kind == "large" else 0.01
    delta = np.array([0.5 if mask[i] else size * p.velocity_limit[i] / p.omega[i] for i in range(n)])
    if kind == "small":
        delta = np.where(mask, 0.001, delta)
    dt = min(0.1, rm.dt_max(p) / 4)
    duration = 2 * size * 10 / min(p.omega) + 40 / min(p.omega)
    return eta0, eta0 + delta, dt, int(math.ceil(duration / dt))


@pytest.fixture(scope="module")
def clibs(tmp_path_factory):
    require_tool("gcc")
    tmp = tmp_path_factory.mktemp("reference_c")
    return {(v, prec): _compile(v, prec, tmp) for v in VESSELS for prec in ("double", "float")}


def _compile(vessel: str, precision: str, tmp: Path, source: Path | None = None) -> ct.CDLL:
    stem = vessel + ("" if precision == "double" else "_f32")
    src = source or GENERATED / vessel / "c" / f"{stem}.c"
    so = compile_shared([str(src)], str(tmp / f"lib{stem}_{src.stem}.so"), flags=("-O1", f"-I{GENERATED / vessel / 'c'}", *C_FLAGS))
    return ct.CDLL(so)


def _c_types(n: int, precision: str):
    scalar = ct.c_double if precision == "double" else ct.c_float
    arr = scalar * n

    class State(ct.Structure):
        _fields_ = [("eta_d", arr), ("eta_d_dot", arr), ("eta_d_ddot", arr)]

    return scalar, arr, State


def run_c(lib: ct.CDLL, vessel: str, precision: str, eta0, setpoint, dt, steps) -> np.ndarray:
    n = len(eta0)
    scalar, arr, State = _c_types(n, precision)
    stem = vessel + ("" if precision == "double" else "_f32")
    init, step = getattr(lib, f"{stem}_reference_init"), getattr(lib, f"{stem}_reference_step")
    st = State()
    assert init(ct.byref(st), arr(*eta0)) == 0
    r = arr(*setpoint)
    outs = [arr(), arr(), arr()]
    traj = [np.array([list(st.eta_d), list(st.eta_d_dot), list(st.eta_d_ddot)])]
    for _ in range(steps):
        assert step(ct.byref(st), r, scalar(dt), *outs) == 0
        traj.append(np.array([list(o) for o in outs]))
    return np.array(traj)


def run_backend(backend: str, vessel: str, eta0, setpoint, dt, steps, clibs=None, **kw) -> np.ndarray:
    """Samples (steps + 1, 3, n): eta_d, eta_d_dot, eta_d_ddot from the state at rest at eta0."""
    if backend == "derivation":
        state = rm.reference_init(list(map(float, eta0)))
        traj = [np.array(state)]
        for _ in range(steps):
            state = rm.reference_step(params(vessel), state, list(map(float, setpoint)), dt, **kw)
            traj.append(np.array(state))
        return np.array(traj)
    if backend == "python":
        py = python_module(vessel)
        state = py.reference_init(eta0)
        traj = [np.array(state)]
        for _ in range(steps):
            state, x, v, a = py.reference_step(state, setpoint, dt)
            traj.append(np.array([x, v, a]))
        return np.array(traj)
    if backend == "casadi":
        f = casadi.Function.load(str(GENERATED / vessel / "casadi" / "reference_step.casadi"))
        n = len(eta0)
        state = [np.array(eta0, dtype=float), np.zeros(n), np.zeros(n)]
        traj = [np.array(state)]
        for _ in range(steps):
            state = [np.array(o).reshape(-1) for o in f(*state, np.array(setpoint, dtype=float), dt)]
            traj.append(np.array(state))
        return np.array(traj)
    precision = backend.removeprefix("c_")
    cast = (lambda x: x) if precision == "double" else (lambda x: float(np.float32(x)))
    e0 = [cast(x) for x in eta0]
    r = [cast(x) for x in setpoint]
    return run_c(clibs[vessel, precision], vessel, precision, e0, r, cast(dt), steps)


def consistency_violation(traj: np.ndarray, dt: float, precision: str) -> float:
    """Largest mismatch, in units of the allowed roundoff, of the finite differences against the derivatives.

    Exact for the piecewise-cubic update: (x+ - x)/dt = (v + v+)/2 - (a+ - a) dt/12 and (v+ - v)/dt = (a + a+)/2,
    x+ - x modulo 2 pi on an angle (the filter stores its angles wrapped).
    """
    x, v, a = traj[:, 0], traj[:, 1], traj[:, 2]
    angular = np.array(rm.ANGLE_MASK[x.shape[1]])
    step = np.diff(x, axis=0)
    step = np.where(angular, np.remainder(step + math.pi, 2 * math.pi) - math.pi, step)
    dx = step / dt - ((v[1:] + v[:-1]) / 2 - np.diff(a, axis=0) * dt / 12)
    dv = np.diff(v, axis=0) / dt - (a[1:] + a[:-1]) / 2
    tol_x = ROUNDOFF_UNITS * EPS[precision] * (np.max(np.abs(x), axis=0) + np.max(np.abs(v), axis=0) * dt + 1e-300) / dt
    tol_v = ROUNDOFF_UNITS * EPS[precision] * (np.max(np.abs(v), axis=0) + np.max(np.abs(a), axis=0) * dt + 1e-300) / dt
    return float(max(np.max(np.abs(dx) / tol_x), np.max(np.abs(dv) / tol_v)))


def limit_violation(traj: np.ndarray, p: rm.ReferenceParams, precision: str) -> float:
    """Largest |v|/v_max and |a|/a_max over every step, minus 1 (positive: a limit is broken beyond rounding).

    a is linear within a step (its extremes are samples); v peaks inside a step where a changes sign, at
    v_k + a_k t* / 2 with t* = a_k dt / (a_k - a_k+1) (the peak is computed from the samples, in units of dt).
    """
    slack = 1 + ROUNDOFF_UNITS * EPS[precision]
    v0, a0, a1 = traj[:-1, 1], traj[:-1, 2], traj[1:, 2]
    turns = a0 * a1 < 0
    frac = np.where(turns, a0 / np.where(turns, a0 - a1, 1.0), 0.0)  # t*/dt in (0, 1)
    dt = float(np.median(np.abs(np.diff(traj[:, 1], axis=0)) / np.maximum(np.abs(a0 + a1) / 2, 1e-300)))
    peak = np.abs(v0 + a0 * frac * dt / 2)
    v = np.maximum(np.max(np.abs(traj[:, 1]), axis=0), np.max(peak, axis=0)) / np.array(p.velocity_limit)
    a = np.max(np.abs(traj[:, 2]), axis=0) / np.array(p.acceleration_limit)
    return float(max(v.max(), a.max()) - slack)


def sign_changes(traj: np.ndarray, p: rm.ReferenceParams) -> int:
    """Most sign changes of eta_d_ddot in one DOF, ignoring values below 1e-6 of the acceleration limit."""
    worst = 0
    for i, amax in enumerate(p.acceleration_limit):
        a = traj[:, 2, i]
        s = np.sign(a[np.abs(a) > 1e-6 * amax])
        worst = max(worst, int(np.sum(s[1:] != s[:-1])))
    return worst


#: Sign changes of the acceleration allowed in one run: a step response of the critically damped model has two
#: (accelerate, brake, settle), a limited one a few more where the velocity limit is entered and left.
SIGN_CHANGES_MAX = 8


def check_run(traj, vessel, setpoint, dt, precision, kind) -> None:
    p = params(vessel)
    n = len(p.omega)
    assert consistency_violation(traj, dt, precision) <= 1.0
    assert limit_violation(traj, p, precision) <= 0.0
    assert sign_changes(traj, p) <= SIGN_CHANGES_MAX
    vmax = np.array(p.velocity_limit)
    peak = np.max(np.abs(traj[:, 1]), axis=0) / vmax
    trans = [i for i in range(n) if not rm.ANGLE_MASK[n][i]]
    if kind == "large":
        assert np.all(peak[trans] >= 1 - 1e-6), "the large step must drive every translation to its velocity limit"
    else:
        assert np.all(peak < 0.5) and np.all(np.max(np.abs(traj[:, 2]), axis=0) < 0.5 * np.array(p.acceleration_limit))
    err = np.array([rm.ssa(setpoint[i] - traj[-1, 0, i]) if rm.ANGLE_MASK[n][i] else setpoint[i] - traj[-1, 0, i] for i in range(n)])
    scale = np.maximum(np.abs(np.asarray(setpoint) - traj[0, 0]), 1e-3)
    settle = 1e-4 * scale
    if precision == "float":
        # eta_d stops moving once v dt falls below half an ulp of eta_d: a dead band of about ulp / (omega dt)
        settle = 2e-3 * scale + 4 * EPS["float"] * np.abs(traj[-1, 0]) / (np.array(p.omega) * dt)
    assert np.all(np.abs(err) <= settle), f"not settled: {err}"


@pytest.mark.parametrize("kind", ["large", "small"])
@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("vessel", VESSELS)
def test_reference_is_consistent_limited_and_settles(clibs, vessel, backend, kind):
    eta0, setpoint, dt, steps = scenario(vessel, kind)
    traj = run_backend(backend, vessel, eta0, setpoint, dt, steps, clibs)
    check_run(traj, vessel, setpoint, dt, "float" if backend == "c_float" else "double", kind)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("vessel", VESSELS)
def test_heading_setpoint_350_deg_away_goes_the_short_way(clibs, vessel, backend):
    n = len(params(vessel).omega)
    eta0 = np.zeros(n)
    setpoint = np.zeros(n)
    setpoint[n - 1] = math.radians(350.0)
    dt = min(0.1, rm.dt_max(params(vessel)) / 4)
    steps = int(60 / min(params(vessel).omega) / dt)
    psi = run_backend(backend, vessel, eta0, setpoint, dt, steps, clibs)[:, 0, n - 1]
    assert np.all(psi <= 1e-6) and abs(psi[-1] - math.radians(-10.0)) <= 1e-3 * math.radians(10.0)


@pytest.mark.parametrize("vessel", VESSELS)
def test_backends_agree(clibs, vessel):
    eta0, setpoint, dt, steps = scenario(vessel, "large")
    ref = run_backend("python", vessel, eta0, setpoint, dt, steps)
    scale = np.max(np.abs(ref), axis=0)  # per output and DOF
    for backend, rtol in (("derivation", 0.0), ("c_double", RTOL["double"]), ("casadi", RTOL["double"]), ("c_float", RTOL["float"])):
        got = run_backend(backend, vessel, eta0, setpoint, dt, steps, clibs)
        if backend == "c_float":
            # float runs its own trajectory: compared over the first tenth of the run to ten times the float RTOL,
            # the pose scale X per DOF, and X omega, X omega^2 for the rates: the float error of eta_d (an ulp of X)
            # reaches the velocity and the acceleration through omega and omega^2
            k = steps // 10
            w = np.array(params(vessel).omega)
            x_scale = scale[0]
            rate_scale = np.array([x_scale, x_scale * w, x_scale * w * w])
            err = np.max(np.abs(got[:k] - ref[:k]), axis=0) / np.maximum(rate_scale, 1e-30)
            assert np.max(err) <= rtol * 10, (backend, float(np.max(err)))
        else:
            err = np.max(np.abs(got - ref), axis=0) / np.maximum(scale, 1e-30)
            assert np.max(err) <= rtol, (backend, float(np.max(err)))


# ---- planted defects ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("vessel", ["cybership2", "remus100"])
def test_clipping_after_the_update_breaks_the_derivative_consistency(vessel):
    eta0, setpoint, dt, steps = scenario(vessel, "large")
    traj = run_backend("derivation", vessel, eta0, setpoint, dt, steps, clip_after=True)
    assert consistency_violation(traj, dt, "double") > 1e3


@pytest.mark.parametrize("vessel", ["cybership2", "remus100"])
def test_clamping_only_the_end_velocity_chatters_on_the_limit(vessel):
    eta0, setpoint, dt, steps = scenario(vessel, "large")
    traj = run_backend("derivation", vessel, eta0, setpoint, dt, steps, endpoint_clamp=True)
    assert consistency_violation(traj, dt, "double") <= 1.0  # the derivatives stay consistent ...
    assert sign_changes(traj, params(vessel)) > 10 * SIGN_CHANGES_MAX  # ... but the acceleration chatters


def test_missing_ssa_goes_the_long_way(monkeypatch):
    monkeypatch.setattr(rm, "ssa_difference", lambda r, x, floor=None, pi=None: r - x)
    setpoint = [0.0, 0.0, math.radians(350.0)]
    traj = run_backend("derivation", "cybership2", [0.0, 0.0, 0.0], setpoint, 0.1, 2000)
    assert np.max(np.unwrap(traj[:, 0, 2])) > math.radians(300.0)  # the stored heading is wrapped: unwrap it


def test_c_filter_without_the_upper_clamp_breaks_the_limits(tmp_path):
    require_tool("gcc")
    src = (GENERATED / "cybership2" / "c" / "cybership2.c").read_text()
    clamp = "    if (a1 > hi) {\n        a1 = hi;\n    }\n"
    assert clamp in src
    bad = tmp_path / "cybership2_unclamped.c"
    bad.write_text(src.replace(clamp, ""))
    lib = _compile("cybership2", "double", tmp_path, bad)
    eta0, setpoint, dt, steps = scenario("cybership2", "large")
    traj = run_c(lib, "cybership2", "double", eta0, setpoint, dt, steps)
    assert limit_violation(traj, params("cybership2"), "double") > 0.1


# ---- the derivation ----------------------------------------------------------------------------------------------


def test_characteristic_polynomial_is_the_low_pass_cascade():
    s, w, z = sp.symbols("s omega zeta", positive=True)
    poly = sp.Poly(rm.characteristic_polynomial(s, w, z), s)
    assert poly.all_coeffs() == [1, sp.expand((2 * z + 1) * w), sp.expand((2 * z + 1) * w**2), w**3]


def test_zoh_error_is_first_order_and_matches_the_documented_figure():
    e1 = rm.zoh_error(1.0, 1.0, 0.01)
    e2 = rm.zoh_error(1.0, 1.0, 0.001)
    assert 1.5e-3 < e1 < 1.65e-3  # docs/codegen.md: 1.6e-3 of the step at omega dt = 0.01
    assert 9.0 < e1 / e2 < 11.0  # O(dt)
    assert "1.6e-3" in (ROOT / "docs" / "codegen.md").read_text()


def test_dt_max_is_inside_the_stability_limit():
    for z in (0.5, 1.0, 2.0):
        h = rm.stability_limit(z)
        assert max(abs(np.linalg.eigvals(rm.step_matrix(1.0, z, h * 0.999)))) < 1.0
        assert max(abs(np.linalg.eigvals(rm.step_matrix(1.0, z, h * 1.001)))) > 1.0


def test_derivation_in_mpmath_matches_float64():
    import mpmath

    mpmath.mp.dps = 40
    p = params("cybership2")
    eta0, setpoint, dt, steps = scenario("cybership2", "large")
    steps = 400
    hp = rm.reference_init([mpmath.mpf(float(x)) for x in eta0])
    lo = rm.reference_init(list(map(float, eta0)))
    worst = 0.0
    for _ in range(steps):
        hp = rm.reference_step(p, hp, [mpmath.mpf(float(x)) for x in setpoint], mpmath.mpf(dt), floor=mpmath.floor, pi=mpmath.pi)
        lo = rm.reference_step(p, lo, list(map(float, setpoint)), dt)
        for h_, l_ in zip(hp, lo):
            worst = max(worst, max(abs(float(h) - l) / max(1.0, abs(float(h))) for h, l in zip(h_, l_)))
    assert worst <= 1e-12


# ---- error handling ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("precision", ["double", "float"])
def test_c_error_codes_zero_the_outputs_and_keep_the_state(clibs, precision):
    vessel = "cybership2"
    lib = clibs[vessel, precision]
    stem = vessel + ("" if precision == "double" else "_f32")
    scalar, arr, State = _c_types(3, precision)
    init, step = getattr(lib, f"{stem}_reference_init"), getattr(lib, f"{stem}_reference_step")
    assert init(None, arr(0, 0, 0)) == ERR["NULL"]
    st = State()
    assert init(ct.byref(st), arr(1, math.nan, 0)) == ERR["NONFINITE"] and list(st.eta_d) == [0, 0, 0]
    assert init(ct.byref(st), None) == ERR["NULL"]
    assert init(ct.byref(st), arr(1, 2, 3)) == 0 and list(st.eta_d) == [1, 2, 3]
    r = arr(5, 5, 1)
    outs = [arr(7, 7, 7), arr(7, 7, 7), arr(7, 7, 7)]
    assert step(ct.byref(st), r, scalar(0.1), *outs) == 0
    saved = bytes(st)
    big = 1e308 if precision == "double" else 3e38
    huge = State()
    ct.memmove(ct.byref(huge), ct.byref(st), ct.sizeof(st))
    huge.eta_d_dot[0] = big
    cases = [
        (ct.byref(st), r, 0.1, (None, outs[1], outs[2]), ERR["NULL"]),
        (None, r, 0.1, tuple(outs), ERR["NULL"]),
        (ct.byref(st), None, 0.1, tuple(outs), ERR["NULL"]),
        (ct.byref(st), arr(math.inf, 0, 0), 0.1, tuple(outs), ERR["NONFINITE"]),
        (ct.byref(st), r, math.nan, tuple(outs), ERR["NONFINITE"]),
        (ct.byref(st), r, 0.0, tuple(outs), ERR["DOMAIN"]),
        (ct.byref(st), r, -0.1, tuple(outs), ERR["DOMAIN"]),
        (ct.byref(st), r, 2 * rm.dt_max(params(vessel)), tuple(outs), ERR["DOMAIN"]),
        (ct.byref(huge), r, 1e-3, tuple(outs), ERR["RANGE"]),
    ]
    for k, (sp_, rr, dt, os_, code) in enumerate(cases):
        for o in outs:
            o[:] = [7, 7, 7]
        assert step(sp_, rr, scalar(dt), *os_) == code, k
        for o in os_:
            if o is not None:
                assert list(o) == [0, 0, 0], k
        assert bytes(st) == saved, k
    # the state of a corrupt (non-finite) filter is refused
    st.eta_d_ddot[1] = math.nan
    assert step(ct.byref(st), r, scalar(0.1), *outs) == ERR["NONFINITE"]


def test_c_outputs_may_alias_the_state(clibs):
    lib = clibs["cybership2", "double"]
    scalar, arr, State = _c_types(3, "double")
    a, b = State(), State()
    lib.cybership2_reference_init(ct.byref(a), arr(0, 0, 0))
    lib.cybership2_reference_init(ct.byref(b), arr(0, 0, 0))
    r = arr(10, -3, 2)
    outs = [arr(), arr(), arr()]
    for _ in range(50):
        assert lib.cybership2_reference_step(ct.byref(a), r, scalar(0.1), *outs) == 0
        assert lib.cybership2_reference_step(ct.byref(b), r, scalar(0.1), b.eta_d, b.eta_d_dot, b.eta_d_ddot) == 0
    assert bytes(a) == bytes(b)


def test_python_errors():
    py = python_module("cybership2")
    st = py.reference_init([0.0, 0.0, 0.0])
    for args in (
        (st, [0.0, 0.0], 0.1),
        (st, [0.0, math.nan, 0.0], 0.1),
        (st, [0.0, 0.0, 0.0], 0.0),
        (st, [0.0, 0.0, 0.0], math.inf),
        (st, [0.0, 0.0, 0.0], 2 * py.REFERENCE_DT_MAX),
        (py.ReferenceState(st.eta_d, np.array([1e308, 0.0, 0.0]), st.eta_d_ddot), [0.0, 0.0, 0.0], 1e-3),
    ):
        with pytest.raises(ValueError):
            py.reference_step(*args)
    with pytest.raises(ValueError):
        py.reference_init([0.0, math.inf, 0.0])


def test_c_test_program_catches_an_unclamped_filter(tmp_path):
    """The generated test program's reference-filter check fails on a filter without the upper clamp."""

    require_tool("gcc")
    c = GENERATED / "remus100" / "c"
    src = (c / "remus100.c").read_text()
    clamp = "    if (a1 > hi) {\n        a1 = hi;\n    }\n"
    assert clamp in src
    (tmp_path / "remus100_bad.c").write_text(src.replace(clamp, ""))
    sources = [str(c / "test_remus100.c"), str(tmp_path / "remus100_bad.c")] + [
        str(c / f"{s}.c") for s in ("remus100_f32", "remus100_analysis", "remus100_analysis_f32")
    ]
    exe = tmp_path / "test_prog"
    subprocess.run(["gcc", "-O2", f"-I{c}", "-o", str(exe), *sources, "-lm"], check=True, capture_output=True, timeout=300)
    proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0 and "FAIL reference filter" in proc.stdout


def test_default_omega_of_a_coupled_lambda_with_a_non_positive_diagonal(tmp_path) -> None:
    """A valid coupled Lambda may have Lambda_ii <= 0 (Pi Lambda + Lambda^T Pi > 0 does not need a positive diagonal);
    the default omega_i is then half the metric rate beta_eta, and the file still loads."""
    from marine_ph.derivations import load_vessel
    from marine_ph.derivations.certificates import metric_rate

    Pi = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.9], [0.0, 0.9, 1.0]])
    Lam = np.array([[0.5, 0.0, 0.0], [0.0, 6.263158, 2.368421], [0.0, -4.736842, -1.631579]])  # Pi^-1 S, S > 0
    assert np.linalg.eigvalsh(Pi @ Lam + Lam.T @ Pi)[0] > 0 and Lam[2, 2] < 0
    text = (
        'dof: 3\nsource: "a test craft"\ninertia:\n  mass_matrix: [290, 290, 30]\ndamping:\n  linear: [95, 95, 10]\n'
        f"controller:\n  Lambda: {Lam.tolist()}\n  Pi: {Pi.tolist()}\n  Kd: [290, 290, 30]\n"
    )
    f = tmp_path / "coupled.yaml"
    f.write_text(text)
    v = load_vessel(f)
    beta = metric_rate(v.gains.Lambda, v.gains.Pi)
    assert beta > 0
    assert v.reference.omega[:2] == (0.25, 6.263158 / 2)
    assert v.reference.omega[2] == pytest.approx(beta / 2, rel=1e-12)


#: The surge DOF of a 3-DOF craft drawn by the property tests (docs/codegen.md, "Reference filter"): 274 steps at
#: a_max before the velocity limit binds.
DRAWN = rm.ReferenceParams(
    omega=(0.0384201, 0.02569815, 0.0321629),
    zeta=(1.0, 1.0, 1.0),
    velocity_limit=(5.0, 5.0, 2.0),
    acceleration_limit=(0.1921005, 0.12849075, 0.0643258),
)


def _params_as(p: rm.ReferenceParams, kind) -> rm.ReferenceParams:
    """``p`` with every parameter converted by ``kind`` (a number type)."""
    return rm.ReferenceParams(*(tuple(kind(x) for x in f) for f in (p.omega, p.zeta, p.velocity_limit, p.acceleration_limit)))


def _surge_run(kind, steps: int) -> list[tuple]:
    """The surge state (x, v, a) after each step of the derivation's filter in the number type ``kind``."""
    p = _params_as(DRAWN, kind)
    floor, pi = (mpmath.floor, mpmath.pi) if kind is mpmath.mpf else (np.floor, kind(math.pi))
    state = rm.reference_init([kind(1.5), kind(-2.0), kind(0.25)])
    setpoint, dt = [kind(1302.5), kind(1944.0), kind(0.25 + math.radians(350))], kind(0.1)
    out = []
    for _ in range(steps):
        state = rm.reference_step(p, state, setpoint, dt, floor=floor, pi=pi)
        out.append((state[0][0], state[1][0], state[2][0]))
    return out


def test_on_the_velocity_limit_the_acceleration_carries_the_velocity_error_over_dt():
    """The error analysis behind the test program's per-call check of eta_d_ddot (docs/codegen.md): along a run the
    acceleration of the first step on the velocity limit has the error -delta_v / dt of the velocity before it, which
    exceeds 10 RTOL of a_max in float; from the rounded exact state the same step meets the accuracy criterion."""
    with mpmath.workdps(40):
        exact = _surge_run(mpmath.mpf, 300)
    amax = DRAWN.acceleration_limit[0]
    k = next(i for i, (_, v, _) in enumerate(exact) if v > 4.99)  # the first step on the limit (index k: step k + 1)
    assert k + 1 == 275 and amax > exact[k][2] > 0.1 * amax and exact[k - 1][2] == amax
    for kind, bound in ((np.float32, 10 * RTOL["float"]), (np.float64, RTOL["double"])):
        run = _surge_run(kind, k + 1)
        dv = float(run[k - 1][1] - exact[k - 1][1])
        da = float(run[k][2] - exact[k][2])
        assert abs(da + dv / 0.1) <= 0.02 * abs(da)  # the velocity error over dt, to 2 %
        assert abs(da) > (1.0 if kind is np.float32 else 0.5) * bound * amax
    calls = {c.step: c for c in reference_run(3, DRAWN).calls}
    call = calls[k + 1]
    for bits, kind, rtol, floor in ((24, np.float32, RTOL["float"], FLOOR["float"]), (53, np.float64, RTOL["double"], FLOOR["double"])):
        state = [[kind(float(t)) for t in call.state[bits][3 * j : 3 * j + 3]] for j in range(3)]
        p = _params_as(DRAWN, kind)
        setpoint = [kind(1302.5), kind(1944.0), kind(0.25 + math.radians(350))]
        got = rm.reference_step(p, state, setpoint, kind(0.1), floor=np.floor, pi=kind(math.pi))
        ref = [float(t) for t in call.result[bits]]
        a_ref = ref[6]
        assert abs(float(got[2][0]) - a_ref) <= rtol * max(abs(a_ref), floor * amax)


@pytest.mark.parametrize("precision, old, new", [("double", "a0 / 2.0;", "a0 / 1.9;"), ("float", "a0 / 2.0f;", "a0 / 1.9f;")])
def test_c_test_program_catches_a_wrong_velocity_bound(precision, old, new, tmp_path):
    """A velocity bound with a/1.9 for a/2 fails the single call at remus100's first step on the limit (step 42, not a
    checkpoint); in float no check along the run sees it."""

    require_tool("gcc")
    c = GENERATED / "remus100" / "c"
    stem = "remus100" if precision == "double" else "remus100_f32"
    src = (c / f"{stem}.c").read_text()
    line = f"    bound = (vmax - v0) / dt - {old}\n"
    assert src.count(line) == 1
    (tmp_path / f"{stem}_bad.c").write_text(src.replace(line, f"    bound = (vmax - v0) / dt - {new}\n"))
    others = [s for s in ("remus100", "remus100_f32", "remus100_analysis", "remus100_analysis_f32") if s != stem]
    sources = [str(c / "test_remus100.c"), str(tmp_path / f"{stem}_bad.c")] + [str(c / f"{s}.c") for s in others]
    exe = tmp_path / "test_prog"
    subprocess.run(["gcc", "-O2", f"-I{c}", "-o", str(exe), *sources, "-lm"], check=True, capture_output=True, timeout=300)
    proc = subprocess.run([str(exe)], capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert f"FAIL reference filter: {precision} step from a 40-digit state against its 40-digit step (step 42)" in proc.stdout
    if precision == "float":
        assert all("float step from a 40-digit state" in ln for ln in proc.stdout.splitlines() if ln.startswith("FAIL")), proc.stdout


def test_a_heading_setpoint_whole_turns_away_keeps_its_small_difference(clibs, monkeypatch):
    """ssa(r - x) is evaluated as (r - 2 pi k) - x (derivations.reference_model.ssa_difference): with r one turn and
    1.5e-8 rad from eta_d, the float filter's heading acceleration matches the 40-digit step at its own inputs to
    RTOL_FLOAT relative; r - x first (the ssa of the difference) rounds the difference to the ulp of 2 pi, 4.8e-7 rad,
    here to 0."""
    f32 = np.float32
    vessel, n = "cybership2", 3
    x = f32(0.0755)
    r = f32(x + f32(2 * math.pi))  # one turn from x, off by the rounding of the sum: 1.5e-8 rad
    dt = f32(0.1)
    scalar, arr, State = _c_types(n, "float")
    st = State(arr(0.0, 0.0, x), arr(), arr())
    outs = [arr(), arr(), arr()]
    assert clibs[(vessel, "float")].cybership2_f32_reference_step(ct.byref(st), arr(0.0, 0.0, r), scalar(dt), *outs) == 0
    p = params(vessel)
    with mpmath.workdps(40):
        p32 = _params_as(p, lambda t: mpmath.mpf(float(f32(t))))
        zero = [mpmath.mpf(0)] * n
        exact = rm.reference_step(
            p32,
            ([mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(float(x))], zero, zero),
            [mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(float(r))],
            mpmath.mpf(float(dt)),
            floor=mpmath.floor,
            pi=mpmath.mpf(float(f32(math.pi))),
        )
    a_ref = float(exact[2][2])
    assert a_ref != 0.0 and abs(outs[2][2] - a_ref) <= RTOL["float"] * abs(a_ref)
    state32 = ([f32(0), f32(0), x], [f32(0)] * n, [f32(0)] * n)
    p_f = _params_as(p, f32)
    new = rm.reference_step(p_f, state32, [f32(0), f32(0), r], dt, floor=np.floor, pi=f32(math.pi))
    assert float(new[2][2]) == outs[2][2]  # the derivation in float is the C's arithmetic
    monkeypatch.setattr(rm, "ssa_difference", lambda r_, x_, floor=math.floor, pi=math.pi: rm.ssa(r_ - x_, floor, pi))
    old = rm.reference_step(p_f, state32, [f32(0), f32(0), r], dt, floor=np.floor, pi=f32(math.pi))
    assert abs(float(old[2][2]) - a_ref) > 0.5 * abs(a_ref)


# ---- the wrapped angles ------------------------------------------------------------------------------------------

#: The stored angle the turning runs start from [rad]: hours of turning one way (3183 turns), where the float ulp is
#: 2e-3 rad. Every angle starts there (the sign alternating from one angle to the next) and turns away from 0.
TURN_START = 2.0e4
#: How far the setpoint is kept ahead of eta_d on every angle [rad]: below pi, so that the short way is ahead. The
#: filter then turns at omega TURN_LEAD / (2 zeta + 1), its fastest sustained rate: the wrapped error is at most pi,
#: and omega pi / (2 zeta + 1) lies below the velocity limit of every shipped craft.
TURN_LEAD = 3.0
#: Turns of every angle in one run.
TURNS = 10
#: Allowed |ssa(x+ - x) - dt v_step| per step, in ulps of pi of the precision (docs/codegen.md, "Reference filter").
TURN_ULPS = 8
#: 2 pi as a double and the rest: the test's ssa takes whole turns of the exact 2 pi off x+ - x.
TWO_PI_HI = 2 * math.pi
with mpmath.workdps(40):
    TWO_PI_LO = float(2 * mpmath.pi - TWO_PI_HI)
#: ulp of pi and pi as each precision rounds it.
ULP_PI = {"double": float(np.spacing(np.float64(math.pi))), "float": float(np.spacing(np.float32(math.pi)))}
PI_AS = {"double": math.pi, "float": float(np.float32(math.pi))}


def _angles(n: int) -> list[int]:
    return [i for i in range(n) if rm.ANGLE_MASK[n][i]]


def turning_plan(p: rm.ReferenceParams) -> tuple[float, int]:
    """(dt, steps) of a turning run: a quarter of the largest accepted step, and enough steps for TURNS turns of the
    slowest angle at its sustained rate (omega TURN_LEAD / (2 zeta + 1), or the velocity limit where it binds) after a
    spin-up of 10 / omega."""
    idx = _angles(len(p.omega))
    dt = rm.dt_max(p) / 4
    rate = min(min(p.omega[i] * TURN_LEAD / (2 * p.zeta[i] + 1), p.velocity_limit[i]) for i in idx)
    spin = max(10 / p.omega[i] for i in idx)
    return dt, math.ceil((TURNS * 2 * math.pi / rate + spin) / dt)


def turning_run(step, n: int, steps: int, cast) -> np.ndarray:
    """Samples (steps + 1, 3, n) of ``step(state, setpoint) -> state`` from the state at rest at +-TURN_START on every
    angle (0 on the translations), the setpoint kept TURN_LEAD ahead of eta_d on every angle; ``cast`` rounds to the
    precision."""
    sign = {i: (-1.0) ** j for j, i in enumerate(_angles(n))}
    x = [cast(sign[i] * TURN_START) if i in sign else cast(0.0) for i in range(n)]
    state = (x, [cast(0.0)] * n, [cast(0.0)] * n)
    traj = [state]
    for _ in range(steps):
        r = [cast(state[0][i] + sign[i] * TURN_LEAD) if i in sign else cast(0.0) for i in range(n)]
        state = step(state, r)
        traj.append(state)
    return np.array([[[float(t) for t in part] for part in s] for s in traj])


def c_turning_step(lib: ct.CDLL, vessel: str, precision: str, dt: float):
    """The C library's step as a ``turning_run`` step."""
    n = len(params(vessel).omega)
    scalar, arr, State = _c_types(n, precision)
    stem = vessel + ("" if precision == "double" else "_f32")
    fn = getattr(lib, f"{stem}_reference_step")
    outs = [arr(), arr(), arr()]

    def step(state, r):
        st = State(arr(*state[0]), arr(*state[1]), arr(*state[2]))
        assert fn(ct.byref(st), arr(*r), scalar(dt), *outs) == 0
        return tuple(list(o) for o in outs)

    return step


def python_turning_step(py, dt: float):
    def step(state, r):
        new = py.reference_step(py.ReferenceState(*(np.array(part) for part in state)), r, dt)[0]
        return tuple(part.tolist() for part in new)

    return step


def derivation_turning_step(p: rm.ReferenceParams, dt: float, precision: str):
    if precision == "double":
        return lambda state, r: rm.reference_step(p, state, r, dt)
    f32 = np.float32
    p32, dt32, pi32 = _params_as(p, f32), f32(dt), f32(math.pi)
    return lambda state, r: rm.reference_step(p32, state, r, dt32, floor=np.floor, pi=pi32)


def turning_errors(traj: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Per step and angle: ssa(x+ - x) - dt v_step, with v_step = (v + v+)/2 - (a+ - a) dt/12 the displacement rate of
    the piecewise-cubic update (the identity of consistency_violation), and ssa modulo the exact 2 pi; and the total
    turn of each angle (the wrapped steps summed). The difference and its whole turns are summed exactly (math.fsum:
    x+ - x - m 2 pi within 1e-30 rad), dt v_step in double (within 3 eps of itself, 0.1 rad at most: below 0.2 ulp of
    pi in double)."""
    idx = _angles(traj.shape[2])
    x, v, a = traj[:, 0, idx], traj[:, 1, idx], traj[:, 2, idx]
    err = np.zeros((len(traj) - 1, len(idx)))
    turned = np.zeros(len(idx))
    for k in range(len(traj) - 1):
        for j in range(len(idx)):
            m = round((x[k + 1, j] - x[k, j]) / TWO_PI_HI)
            step = math.fsum([x[k + 1, j], -x[k, j], -m * TWO_PI_HI, -m * TWO_PI_LO])
            want = ((v[k, j] + v[k + 1, j]) / 2 - (a[k + 1, j] - a[k, j]) * dt / 12) * dt
            err[k, j] = step - want
            turned[j] += step
    return err, turned


def check_turning(traj: np.ndarray, dt: float, precision: str) -> None:
    """The turning run keeps its angles wrapped and its wrapped steps within TURN_ULPS ulps of pi of the displacement
    its derivatives give, from the second step on (the first rounds at the scale of the stored TURN_START, within two of
    its ulps); every angle turns TURNS times."""
    idx = _angles(traj.shape[2])
    x = traj[:, 0, idx]
    err, turned = turning_errors(traj, dt)
    start_ulp = float(np.spacing(np.float32(TURN_START) if precision == "float" else TURN_START))
    pi_r, ulp = PI_AS[precision], ULP_PI[precision]
    assert np.max(np.abs(err[0])) <= 2 * start_ulp, np.max(np.abs(err[0])) / start_ulp
    assert np.all(np.abs(x[1]) <= pi_r + 2 * start_ulp), f"an angle of eta_d is not wrapped by the first step: {x[1]}"
    assert np.all((x[2:] >= -pi_r - ulp) & (x[2:] < pi_r)), "an angle of eta_d is not wrapped to [-pi, pi)"
    worst = float(np.max(np.abs(err[1:]))) / ulp
    assert worst <= TURN_ULPS, f"ssa(x+ - x) misses dt v_step by {worst:.3g} ulps of pi"
    assert np.all(np.abs(turned) >= TURNS * 2 * math.pi), turned / (2 * math.pi)


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("vessel", VESSELS)
def test_c_filter_turning_from_2e4_rad_keeps_its_angles_wrapped(clibs, vessel, precision):
    """From a stored angle of 2e4 rad on every angle, the C filter wraps on the first step and then keeps
    ssa(eta_d+ - eta_d) / dt within 8 ulps of pi / dt of the rate its derivatives give, over ten turns."""
    p = params(vessel)
    dt, steps = turning_plan(p)
    cast = (lambda t: float(np.float32(t))) if precision == "float" else float
    dt = cast(dt)
    traj = turning_run(c_turning_step(clibs[vessel, precision], vessel, precision, dt), len(p.omega), steps, cast)
    check_turning(traj, dt, precision)
    # the derivation in the same precision is the C's arithmetic, step for step
    mine = turning_run(derivation_turning_step(p, dt, precision), len(p.omega), steps, np.float32 if precision == "float" else float)
    assert np.array_equal(traj, mine)


def casadi_turning_step(vessel: str, dt: float):
    f = casadi.Function.load(str(GENERATED / vessel / "casadi" / "reference_step.casadi"))

    def step(state, r):
        return tuple(np.array(o).reshape(-1).tolist() for o in f(*(np.array(part) for part in state), np.array(r), dt))

    return step


@pytest.mark.parametrize("vessel", VESSELS)
def test_python_casadi_and_derivation_turning_from_2e4_rad_keep_their_angles_wrapped(vessel):
    """The same property for the NumPy module (double only: it computes in float64), CasADi and the derivation in double
    and in float (NumPy float32 scalars); the NumPy module and CasADi are the derivation's arithmetic, step for step."""
    p = params(vessel)
    n = len(p.omega)
    dt, steps = turning_plan(p)
    traj = turning_run(python_turning_step(python_module(vessel), dt), n, steps, float)
    check_turning(traj, dt, "double")
    assert np.array_equal(traj, turning_run(derivation_turning_step(p, dt, "double"), n, steps, float))
    assert np.array_equal(traj, turning_run(casadi_turning_step(vessel, dt), n, steps, float))
    dt32 = float(np.float32(dt))
    check_turning(turning_run(derivation_turning_step(p, dt32, "float"), n, steps, np.float32), dt32, "float")


def lowered_limits(p: rm.ReferenceParams) -> rm.ReferenceParams:
    """``p`` with the velocity limit of every angle lowered to a power of two at most half its sustained turning rate
    omega TURN_LEAD / (2 zeta + 1), so that the limit binds in a turning run."""
    n = len(p.omega)
    vmax = list(p.velocity_limit)
    for i in _angles(n):
        vmax[i] = 2.0 ** math.floor(math.log2(0.5 * p.omega[i] * TURN_LEAD / (2 * p.zeta[i] + 1)))
    return dataclasses.replace(p, velocity_limit=tuple(vmax))


def without_the_wrap(src: str, stem: str) -> str:
    """``src``, the generated C library ``stem``, with a wrap that returns its angle unchanged: the unwrapped filter of
    init and step (a planted defect)."""
    wrap = re.compile(rf"(static (?:double|float) {stem}_wrap_\((?:double|float) x\)\n\{{\n    return )[^;]+;")
    assert len(wrap.findall(src)) == 1
    return wrap.sub(lambda m: m.group(1) + "x;", src)


def c_with_limits(vessel: str, precision: str, p: rm.ReferenceParams, tmp: Path, drop_wrap: bool = False) -> ct.CDLL:
    """The generated C library of ``vessel`` compiled from a copy with the angles' velocity limits of ``p`` (powers of
    two, so their literals are exact), and with a wrap that returns its angle unchanged (``drop_wrap``: the unwrapped
    filter of init and step, a planted defect)."""
    stem = vessel + ("" if precision == "double" else "_f32")
    src = (GENERATED / vessel / "c" / f"{stem}.c").read_text()
    suffix = "" if precision == "double" else "f"
    for i in _angles(len(p.omega)):
        call = re.compile(rf"(setpoint\[{i}\], dt, [^,]+, [^,]+,\n\s+)([^,]+)(, [^,]+, 1, &x\[{i}\])")
        assert len(call.findall(src)) == 1
        src = call.sub(lambda m: m.group(1) + repr(p.velocity_limit[i]) + suffix + m.group(3), src)
    if drop_wrap:
        src = without_the_wrap(src, stem)
    copy = tmp / f"{stem}_{'unwrapped' if drop_wrap else 'lowered'}.c"
    copy.write_text(src)
    return _compile(vessel, precision, tmp, copy)


@pytest.mark.parametrize("vessel", ["cybership2", "remus100"])
def test_turning_on_the_velocity_limit_keeps_the_angles_wrapped(vessel, tmp_path, monkeypatch):
    """With the velocity limit of every angle lowered below the sustained turning rate, the limit binds while the craft
    turns, and C (a copy with the lowered limits, float and double), the NumPy module (its limits patched) and the
    derivation keep the property of the turning run."""
    require_tool("gcc")
    p = lowered_limits(params(vessel))
    n = len(p.omega)
    idx = _angles(n)
    dt, steps = turning_plan(p)
    vlim = np.array(p.velocity_limit)[idx]
    py = python_module(vessel)
    monkeypatch.setattr(py, "REFERENCE_VELOCITY_LIMIT", p.velocity_limit)
    dt32 = float(np.float32(dt))
    f32 = lambda t: float(np.float32(t))  # noqa: E731
    runs = [
        ("double", dt, turning_run(c_turning_step(c_with_limits(vessel, "double", p, tmp_path), vessel, "double", dt), n, steps, float)),
        ("float", dt32, turning_run(c_turning_step(c_with_limits(vessel, "float", p, tmp_path), vessel, "float", dt32), n, steps, f32)),
        ("double", dt, turning_run(python_turning_step(py, dt), n, steps, float)),
        ("double", dt, turning_run(derivation_turning_step(p, dt, "double"), n, steps, float)),
        ("float", dt32, turning_run(derivation_turning_step(p, dt32, "float"), n, steps, np.float32)),
    ]
    for precision, step, traj in runs:
        peak = np.max(np.abs(traj[:, 1, idx]), axis=0)
        assert np.all(peak >= vlim * (1 - 1e-6)) and np.all(peak <= vlim * (1 + ROUNDOFF_UNITS * EPS[precision])), peak / vlim
        check_turning(traj, step, precision)


# ---- planted defects of the wrapped angles -----------------------------------------------------------------------


def _assert_unwrapped_fails(traj: np.ndarray, dt: float, precision: str) -> None:
    """The unwrapped filter fails the turning check on both counts: its angles leave [-pi, pi), and ssa(x+ - x) misses
    dt v_step by the rounding of an angle of 2e4 rad (hundreds of ulps of pi)."""
    err, _ = turning_errors(traj, dt)
    assert np.max(np.abs(err[1:])) / ULP_PI[precision] > 100 * TURN_ULPS
    with pytest.raises(AssertionError, match="not wrapped"):
        check_turning(traj, dt, precision)


@pytest.mark.parametrize("precision", ["float", "double"])
@pytest.mark.parametrize("vessel", ["cybership2", "remus100"])
def test_c_filter_without_the_wrap_fails_the_turning_check(vessel, precision, tmp_path):
    require_tool("gcc")
    p = params(vessel)
    dt, steps = turning_plan(p)
    cast = (lambda t: float(np.float32(t))) if precision == "float" else float
    dt = cast(dt)
    lib = c_with_limits(vessel, precision, p, tmp_path, drop_wrap=True)
    _assert_unwrapped_fails(turning_run(c_turning_step(lib, vessel, precision, dt), len(p.omega), steps, cast), dt, precision)
    assert init_mismatch(lib, vessel, precision) > 1.0


def test_python_module_without_the_wrap_fails_the_turning_check(tmp_path):
    vessel = "remus100"
    src = (GENERATED / vessel / "python" / f"{vessel}.py").read_text()
    wrap = "            xs.append(_wrap(x1) if _REFERENCE_ANGULAR[i] else x1)\n"
    assert src.count(wrap) == 1
    copy = tmp_path / f"{vessel}_unwrapped.py"
    copy.write_text(src.replace(wrap, "            xs.append(x1)\n"))
    py = load_module(copy, f"{vessel}_unwrapped")
    p = params(vessel)
    dt, steps = turning_plan(p)
    _assert_unwrapped_fails(turning_run(python_turning_step(py, dt), len(p.omega), steps, float), dt, "double")


@pytest.mark.parametrize("precision", ["float", "double"])
def test_derivation_without_the_wrap_fails_the_turning_check(monkeypatch, precision):
    monkeypatch.setattr(rm, "ssa", lambda x, floor=None, pi=None: x)
    p = params("cybership2")
    dt, steps = turning_plan(p)
    if precision == "float":
        dt = float(np.float32(dt))
    traj = turning_run(derivation_turning_step(p, dt, precision), 3, steps, np.float32 if precision == "float" else float)
    _assert_unwrapped_fails(traj, dt, precision)


# ---- init, and the wrap's range and rounding ---------------------------------------------------------------------

#: Poses at rest whose angles lie beyond [-pi, pi): a heading of 7 rad (3 DOF); roll 7, pitch -7 and yaw 20 rad (6 DOF).
INIT_POSE = {3: [1.0, -2.0, 7.0], 6: [1.0, -2.0, 3.0, 7.0, -7.0, 20.0]}


def init_mismatch(lib: ct.CDLL, vessel: str, precision: str) -> float:
    """Largest |eta_d - expected| of the C init at INIT_POSE, expected the derivation's reference_init in the same
    precision (the angles wrapped by ssa)."""
    n = len(params(vessel).omega)
    scalar, arr, State = _c_types(n, precision)
    stem = vessel + ("" if precision == "double" else "_f32")
    st = State()
    assert getattr(lib, f"{stem}_reference_init")(ct.byref(st), arr(*INIT_POSE[n])) == 0
    if precision == "double":
        want = rm.reference_init(INIT_POSE[n])[0]
    else:
        want = rm.reference_init([np.float32(t) for t in INIT_POSE[n]], floor=np.floor, pi=np.float32(math.pi))[0]
    return float(np.max(np.abs(np.array(list(st.eta_d)) - np.array(want, dtype=float))))


@pytest.mark.parametrize("vessel", ["cybership2", "remus100"])
def test_init_stores_the_angles_wrapped(clibs, vessel):
    """A craft at rest at a heading of 7 rad has eta_d = ssa(7) = 7 - 2 pi (6 DOF: every angle), in C (double, float),
    the NumPy module and the derivation; the translations are kept as given."""
    n = len(params(vessel).omega)
    eta = INIT_POSE[n]
    want = [rm.ssa(t) if m else t for t, m in zip(eta, rm.ANGLE_MASK[n])]
    assert want[n - 1] == eta[n - 1] - (2 * math.pi if n == 3 else 3 * 2 * math.pi)
    assert rm.reference_init(eta)[0] == want
    assert python_module(vessel).reference_init(eta).eta_d.tolist() == want
    for precision in ("double", "float"):
        assert init_mismatch(clibs[vessel, precision], vessel, precision) == 0.0
    with mpmath.workdps(40):
        exact = rm.reference_init([mpmath.mpf(t) for t in eta], floor=mpmath.floor, pi=mpmath.pi)[0]
        assert all(-mpmath.pi <= t < mpmath.pi for t, m in zip(exact, rm.ANGLE_MASK[n]) if m)


def _all_floats(lo: float, hi: float) -> np.ndarray:
    """Every float32 in [lo, hi] (0 < lo < hi)."""
    ends = np.array([lo, hi], dtype=np.float32).view(np.int32)
    return np.arange(ends[0], ends[1] + 1, dtype=np.int32).view(np.float32)


def _wrap_range(wrap) -> tuple[float, float, bool]:
    """(lowest, highest result, exact) of ``wrap`` (y -> (wrapped y, k), ssa's arithmetic in float) over every float32 y
    with 2 <= |y| < 4 (below 2, k = 0 and y is kept): exact when every result is y - 2 pi k for the k it took, in units
    of 2^-22 (the ulp of pi) integers below 2^24. In chunks, so that the passes stay in cache."""
    y = _all_floats(2.0, 4.0)[:-1]
    turn = np.int32(np.ldexp(np.float32(2 * math.pi), 22))
    lo, hi, exact = math.inf, -math.inf, True
    for chunk in (c for sign in (1, -1) for c in np.array_split(sign * y, 16)):
        w, k = wrap(chunk)
        exact &= bool(np.all(np.ldexp(w, 22).astype(np.int32) == np.ldexp(chunk, 22).astype(np.int32) - k.astype(np.int32) * turn))
        lo, hi = min(lo, float(w.min())), max(hi, float(w.max()))
    return lo, hi, exact


def test_the_wrap_range_and_rounding_are_as_documented():
    """derivations/reference_model.py and docs/codegen.md, "Reference filter": the wrap y - 2 pi k is exact while 2 pi k
    is (|k| <= 2 in float, |k| <= 10 in double; not for k = 3 and 11) and lies in [-pi - u, pi), u the ulp of y; for
    |y| < 4 in [-pi, pi) in float (every float32) and in [-pi - ulp(pi), pi) in double, whose one ulp below -pi is
    reached; sampled: every float and double within 2000 ulps of an odd multiple of pi up to 3 pi (float) and 9 pi
    (double). The wrap is finite at the largest finite angles."""
    f32 = np.float32
    pi32 = f32(math.pi)

    def ssa32(y):
        k = np.floor((y + pi32) * (f32(1) / (2 * pi32)))
        return rm.ssa(y, np.floor, pi32), k

    lo, hi, exact = _wrap_range(ssa32)
    assert exact and lo >= -float(pi32) and hi < float(pi32)
    below = math.inf  # the lowest result for |y| < 4 in double
    for kind, units, odd in ((np.float64, 51, 9), (f32, 22, 3)):
        pi_r = kind(math.pi)
        for m in range(-odd, odd + 1, 2):
            centre = kind(m * math.pi)
            y = centre + np.arange(-2000, 2001).astype(kind) * np.spacing(centre)
            w = rm.ssa(y, np.floor, pi_r)
            k = np.floor((y + pi_r) * (kind(1) / (2 * pi_r)))
            # exact: in units of the ulp of pi every operand is an integer
            w_u, y_u, turn_u = (np.ldexp(t.astype(np.float64), units).astype(np.int64) for t in (w, y, np.float64(2 * pi_r)))
            assert np.all(w_u == y_u - k.astype(np.int64) * turn_u)
            assert np.all(w >= -pi_r - np.spacing(np.abs(y))) and np.all(w < pi_r)
            if kind is np.float64 and abs(m) == 1:
                below = min(below, float(w[np.abs(y) < 4].min()))
    assert below == -math.pi - ULP_PI["double"]
    two_pi = {"float": Fraction(float(f32(2 * math.pi))), "double": Fraction(2 * math.pi)}
    for precision, exact_k, first_inexact in (("float", 2, 3), ("double", 10, 11)):
        cast = (lambda t: float(f32(t))) if precision == "float" else float
        assert all(Fraction(cast(float(two_pi[precision]) * k)) == two_pi[precision] * k for k in range(-exact_k, exact_k + 1))
        assert Fraction(cast(float(two_pi[precision] * first_inexact))) != two_pi[precision] * first_inexact
    for kind in (np.float64, f32):
        big = np.finfo(kind).max
        assert np.all(np.isfinite(rm.ssa(np.array([big, -big, big / 2], dtype=kind), np.floor, kind(math.pi))))


def test_the_wrap_range_check_sees_a_rounded_quotient():
    """Planted defect: k = round(y / (2 pi)) instead of floor((y + pi) / (2 pi)) keeps +pi itself, outside [-pi, pi)."""
    f32 = np.float32
    pi32 = f32(math.pi)

    def rounded(y):
        k = np.round(y * (f32(1) / (2 * pi32)))
        return y - 2 * pi32 * k, k

    lo, hi, exact = _wrap_range(rounded)
    assert not hi < float(pi32)


def _test_program(vessel: str, tmp: Path, edits: dict[str, Callable[[str], str]]) -> subprocess.CompletedProcess:
    """Build and run the generated test program of ``vessel`` with ``edits`` (file name: text -> edited text) applied to
    copies of its files."""
    require_tool("gcc")
    c = GENERATED / vessel / "c"
    names = [f"test_{vessel}.c"] + [f"{s}.c" for s in (vessel, f"{vessel}_f32", f"{vessel}_analysis", f"{vessel}_analysis_f32")]
    sources = []
    for name in names:
        if name in edits:
            (tmp / name).write_text(edits[name]((c / name).read_text()))
            sources.append(str(tmp / name))
        else:
            sources.append(str(c / name))
    exe = tmp / "test_prog"
    subprocess.run(["gcc", "-O1", f"-I{c}", "-o", str(exe), *sources, "-lm"], check=True, capture_output=True, timeout=300)
    return subprocess.run([str(exe)], capture_output=True, text=True, timeout=300)


def test_c_test_program_catches_a_filter_without_the_wrap(tmp_path):
    """The test program's run crosses -pi on the heading (from -3.140625 rad): a float filter whose wrap returns its
    angle unchanged fails its check of the wrapped angles (its 40-digit comparisons take angles modulo 2 pi)."""
    vessel = "cybership2"
    proc = _test_program(vessel, tmp_path, {f"{vessel}_f32.c": lambda src: without_the_wrap(src, f"{vessel}_f32")})
    fails = [ln for ln in proc.stdout.splitlines() if ln.startswith("FAIL")]
    assert proc.returncode != 0 and fails
    assert all("an angle of eta_d is not wrapped to [-pi, pi)" in ln for ln in fails), fails


def test_c_test_program_needs_the_wrapped_difference_in_its_identity(tmp_path):
    """With the plain difference x+ - x in the test program's derivative identity, the correct filter fails it at the
    step where the heading crosses -pi: the run exercises the wrap, and the identity takes the angle modulo 2 pi."""
    vessel = "cybership2"
    old = "ref_delta(x[i], saved.eta_d[i], ref_angular[i])"

    def plain(src: str) -> str:
        assert src.count(old) == 1
        return src.replace(old, "(x[i] - saved.eta_d[i])")

    proc = _test_program(vessel, tmp_path, {f"test_{vessel}.c": plain})
    fails = [ln for ln in proc.stdout.splitlines() if ln.startswith("FAIL")]
    assert proc.returncode != 0 and len(fails) == 1
    assert "not the derivative of eta_d" in fails[0]
