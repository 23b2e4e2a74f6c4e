"""The reference filter (Fossen 2021, ch. 12, limits inside the jerk) in every backend.

Each backend (the derivation itself, the generated NumPy module, C double, C float, CasADi) runs a large
setpoint step (the velocity limit binds on every translation) and a small one (no limit binds). On every
run: the outputs are one piecewise-cubic trajectory (finite differences of eta_d and eta_d_dot against the
exact averages of their derivatives, to rounding), the limits hold at every sample, the filter settles on the
setpoint, and a heading setpoint 350 deg away goes the short way (-10 deg). The backends agree (C double and
CasADi with the NumPy module to 1e-12 relative, C float to ten times the float RTOL of the pose scale). Planted defects: clipping
after the update, a missing ssa and a C filter without the upper clamp each fail these checks, and a velocity
bound with a/1.9 for a/2 fails the generated test program's single call at the first step on the limit.
"""

from __future__ import annotations

import ctypes as ct
import math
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
from tests.test_codegen_support import C_FLAGS, GENERATED, ROOT, VESSELS, python_module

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

    Exact for the piecewise-cubic update: (x+ - x)/dt = (v + v+)/2 - (a+ - a) dt/12 and (v+ - v)/dt = (a + a+)/2.
    """
    x, v, a = traj[:, 0], traj[:, 1], traj[:, 2]
    dx = np.diff(x, axis=0) / dt - ((v[1:] + v[:-1]) / 2 - np.diff(a, axis=0) * dt / 12)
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
    assert traj[-1, 0, 2] > math.radians(300.0)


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
    import subprocess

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
    import subprocess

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
