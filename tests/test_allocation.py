"""The generated control allocator (docs/allocation.md) on the fixture craft (tests/allocation_fixtures.py) and on the
committed code of every shipped craft whose vessel file lists thrusters (SHIPPED).

The Python module and the C libraries (double and float, through ctypes) are compared with an independent solution
of both stages: stage 1 by scipy.optimize.lsq_linear(method="bvls") on Q^(1/2) B over the box shrunk by the margin
((1 - margin) Z is the attainable set of the shrunk box, since 0 is in the box), stage 2 by quadprog (Turlach's
Fortran implementation of Goldfarb-Idnani, not the generated code). u must agree within RTOL[precision] times the
largest |thrust limit|. The KKT conditions of both stages are checked on the returned u, and the flag against the
gauge of tau. Planted defects (a wrong sign in B, swapped stage-2 weights, an ignored bound, a clipped
pseudo-inverse instead of the allocator) must fail these checks.
"""

from __future__ import annotations

import ctypes
import importlib.util
import re
import subprocess
from functools import cache
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from marine_ph.codegen.allocation import PRECISIONS
from marine_ph.codegen.generate import generate_files
from marine_ph.codegen.verify import compile_shared
from marine_ph.derivations import derive, load_vessel
from marine_ph.derivations.actuation import Actuation, derive_actuation
from scipy.optimize import lsq_linear, nnls

from tests.allocation_fixtures import FIXTURES, write_fixture
from tests.conftest import ROOT, require_installed, require_tool
from tests.test_codegen_support import C_FLAGS, GENERATED, run

try:
    import quadprog
except ImportError:  # pragma: no cover - requirements.lock pins it; under CI a missing package fails the tests
    quadprog = None

#: Random forces per craft, half within the attainable set.
POINTS = 1000
#: Agreement of u with the independent solution, relative to the largest |thrust limit|.
RTOL = {"double": 1e-9, "float": 1e-4}
#: Gauges within this band of 1 (1 - margin) are not checked for the flag (either answer is right to rounding).
BAND = {"double": 1e-6, "float": 1e-3}
OK, SATURATED, ERR_NULL, ERR_NONFINITE, ERR_RANGE, ERR_ITERATIONS = 0, 1, -1, -2, -4, -6
#: The shipped craft with an actuators section: their committed generated code is compared too.
SHIPPED = tuple(sorted(p.stem for p in (ROOT / "vessels").glob("*.yaml") if derive_actuation(load_vessel(p)) is not None))


class Craft:
    """One fixture craft: its actuation, generated files (in a folder), module and C libraries."""

    def __init__(self, name: str, root: Path):
        self.name = name
        self.build = root / name
        self.build.mkdir(parents=True, exist_ok=True)
        if name in SHIPPED:  # the committed code, as users vendor it
            self.vessel = load_vessel(ROOT / "vessels" / f"{name}.yaml")
            self.dir = GENERATED / name
        else:
            self.vessel = load_vessel(write_fixture(name, root))
            self.files = generate_files(derive(self.vessel))
            self.dir = self.build
            for rel, text in self.files.items():
                target = self.dir / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_text(text) if isinstance(text, str) else target.write_bytes(text)
        self.act: Actuation = derive_actuation(self.vessel)
        self.module = load_module(self.dir / "python" / f"{name}.py", f"alloc_{name}")
        self.libs: dict[str, ctypes.CDLL] = {}

    def lib(self, precision: str) -> ctypes.CDLL:
        if precision not in self.libs:
            stem = self.name + ("" if precision == "double" else "_f32")
            so = compile_shared([str(self.dir / "c" / f"{stem}.c")], str(self.build / f"lib{stem}.so"), flags=("-O1",))
            self.libs[precision] = ctypes.CDLL(so)
        return self.libs[precision]

    def c_allocate(self, tau: np.ndarray, precision: str, fn: str = "allocate") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(codes, u, tau_achieved) of the C allocate at every row of tau."""
        lib = self.lib(precision)
        scalar, dtype = (ctypes.c_double, np.float64) if precision == "double" else (ctypes.c_float, np.float32)
        f = getattr(lib, f"{self.name}{'' if precision == 'double' else '_f32'}_{fn}")
        f.restype = ctypes.c_int
        ptr = ctypes.POINTER(scalar)
        n, r = self.act.dof, self.act.r
        codes, us, ts = [], [], []
        for row in np.atleast_2d(tau):
            t = np.ascontiguousarray(row, dtype=dtype)
            u = np.full(r, 7.0, dtype=dtype)
            ta = np.full(n, 7.0, dtype=dtype)
            codes.append(f(t.ctypes.data_as(ptr), u.ctypes.data_as(ptr), ta.ctypes.data_as(ptr)))
            us.append(u.astype(np.float64))
            ts.append(ta.astype(np.float64))
        return np.array(codes), np.array(us), np.array(ts)


def load_module(path: Path, name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def crafts(tmp_path_factory) -> dict[str, Craft]:
    require_installed("quadprog", quadprog is not None)
    root = tmp_path_factory.mktemp("allocation")
    return {name: Craft(name, root) for name in (*FIXTURES, *SHIPPED)}


def numbers(act: Actuation) -> dict[str, np.ndarray]:
    a = act.numeric()
    return {
        "B": a["B"],
        "P": a["P"],
        "N": a["N"],
        "h": a["h"],
        "lo": np.array(act.u_min),
        "hi": np.array(act.u_max),
        "Q": np.array(act.Q),
        "W": np.array(act.W),
    }


def forces(act: Actuation, count: int, seed: int) -> np.ndarray:
    """count forces tau = s * direction, gauge s uniform in [0, 3) (half the directions within range(B))."""
    rng = np.random.default_rng(seed)
    P = act.numeric()["P"]
    out = []
    for i in range(count):
        d = rng.normal(size=act.dof)
        if i % 2 == 0:
            d = P @ (P.T @ d)
        d /= np.linalg.norm(d)
        g = act.gauge(d)
        g = g if np.isfinite(g) else act.gauge(P @ (P.T @ d))
        out.append(d / g * rng.uniform(0.0, 3.0))
    return np.array(out)


def independent(act: Actuation, tau: np.ndarray, margin: float) -> np.ndarray:
    """u of both stages: bvls on the box shrunk by margin (stage 1), quadprog (stage 2)."""
    a = numbers(act)
    sq = np.sqrt(a["Q"])
    ls = lsq_linear(sq[:, None] * a["B"], sq * tau, bounds=((1 - margin) * a["lo"], (1 - margin) * a["hi"]), method="bvls", tol=1e-15, lsmr_tol=None)
    beta = a["P"].T @ (a["B"] @ ls.x)
    r = act.r
    C = np.vstack([a["P"].T @ a["B"], np.eye(r), -np.eye(r)]).T
    return quadprog.solve_qp(np.diag(2 * a["W"]), np.zeros(r), C, np.concatenate([beta, a["lo"], -a["hi"]]), meq=act.rank)[0]


@cache
def references(name: str, precision: str) -> tuple[np.ndarray, np.ndarray]:
    """(tau, u) of the campaign of craft ``name``: the forces, and the independent u for the precision's margin at tau
    as that precision sees it."""
    path = ROOT / "vessels" / f"{name}.yaml" if name in SHIPPED else write_fixture(name, _fixture_dir())
    act = derive_actuation(load_vessel(path))
    tau = forces(act, POINTS, seed=sum(map(ord, name)))
    if precision == "float":
        tau = tau.astype(np.float32).astype(np.float64)
    margin = PRECISIONS[53 if precision == "double" else 24].margin
    return tau, np.array([independent(act, t, margin) for t in tau])


@cache
def _fixture_dir() -> Path:
    import tempfile

    return Path(tempfile.mkdtemp(prefix="allocation-fixtures-"))


def kkt_violations(act: Actuation, tau: np.ndarray, u: np.ndarray, margin: float, rtol: float) -> list[str]:
    """The KKT conditions of both stages at the returned u (empty when they hold within rtol of the scales)."""
    a = numbers(act)
    B, P, N, Q, W = a["B"], a["P"], a["N"], a["Q"], a["W"]
    h = (1 - margin) * a["h"]
    scale_u = max(np.abs(a["lo"]).max(), np.abs(a["hi"]).max())
    scale_f = np.abs(B).sum(axis=1).max() * scale_u
    bad = []
    if not (np.all(u >= a["lo"]) and np.all(u <= a["hi"])):
        bad.append("u outside its limits")
    beta = P.T @ (B @ u)
    slack = h - N @ beta
    if slack.min() < -rtol * scale_f:
        bad.append(f"stage 1: B u outside (1 - margin) Z by {-slack.min():.3g}")
    # stage 1 stationarity: -grad = sum over active facets of lambda_i n_i, lambda >= 0
    grad = P.T @ (Q * (P @ beta - tau))
    act_facets = slack <= rtol * scale_f * 10
    if act_facets.any():
        _, res = nnls(N[act_facets].T, -grad)
    else:
        res = np.linalg.norm(grad)
    if res > rtol * 10 * (np.linalg.norm(Q * tau) + np.linalg.norm(Q) * scale_f):
        bad.append(f"stage 1: not stationary (residual {res:.3g})")
    # stage 2: 2 W u = A^T mu + lambda_lo - lambda_hi, the lambdas >= 0 and zero off their bounds
    A = P.T @ B
    at_lo = u <= a["lo"] + rtol * scale_u
    at_hi = u >= a["hi"] - rtol * scale_u
    cols = [A.T, np.eye(act.r)[:, at_lo], -np.eye(act.r)[:, at_hi]]
    M = np.hstack(cols)
    lb = np.concatenate([np.full(act.rank, -np.inf), np.zeros(at_lo.sum() + at_hi.sum())])
    sol = lsq_linear(M, 2 * W * u, bounds=(lb, np.full(M.shape[1], np.inf)), method="bvls", tol=1e-15, lsmr_tol=None)
    if np.abs(M @ sol.x - 2 * W * u).max() > rtol * 10 * (W.max() * scale_u):
        bad.append("stage 2: not stationary")
    return bad


def campaign_failures(act: Actuation, tau: np.ndarray, u_ref: np.ndarray, u: np.ndarray, ta: np.ndarray, saturated: np.ndarray, precision: str) -> list[str]:
    """Everything the comparison checks, as messages (empty: the allocator passed)."""
    a = numbers(act)
    B = a["B"]
    scale_u = max(np.abs(a["lo"]).max(), np.abs(a["hi"]).max())
    scale_f = np.abs(B).sum(axis=1).max() * scale_u
    rtol = RTOL[precision]
    margin = PRECISIONS[53 if precision == "double" else 24].margin
    out = []
    err = np.abs(u - u_ref).max(axis=1) / scale_u
    print(f"{act.names} {precision}: largest |u - u_independent| / max |limit| = {err.max():.3g}")
    if err.max() > rtol:
        out.append(f"u differs from the independent solution by {err.max():.3g} x the largest limit (point {err.argmax()})")
    if np.abs(ta - u @ B.T).max() > rtol * scale_f:
        out.append("tau_achieved is not B u")
    # the gauge of tau's part within range(B) (rank-deficient craft: a component outside it beyond the precision's
    # threshold saturates; within a factor 10 of that threshold either answer is right)
    P = a["P"]
    thr = PRECISIONS[53 if precision == "double" else 24].out_of_range
    resid = np.abs(tau - tau @ P @ P.T).max(axis=1) / np.maximum(np.abs(tau).max(axis=1), 1e-300)
    gauge = np.array([act.gauge(t @ P @ P.T) for t in tau]) / (1 - margin)
    inside = (gauge <= 1 - BAND[precision]) & (resid < thr / 10)
    outside = (gauge >= 1 + BAND[precision]) | (resid > 10 * thr)
    if np.any(saturated[inside]) or np.any(~saturated[outside]):
        out.append(f"saturated flag wrong at {int(np.sum(saturated[inside]) + np.sum(~saturated[outside]))} points")
    if inside.any() and np.abs(ta[inside] - tau[inside]).max() > rtol * scale_f:
        out.append("attainable tau not met")
    for k in np.flatnonzero(err <= rtol)[:: max(1, len(tau) // 100)]:
        bad = kkt_violations(act, tau[k], u[k], margin, rtol)
        if bad:
            out.append(f"KKT at point {k}: {bad}")
            break
    return out


@pytest.mark.parametrize("name", sorted(FIXTURES) + list(SHIPPED))
def test_python_allocator_matches_an_independent_solution(crafts, name):
    c = crafts[name]
    tau, u_ref = references(name, "double")
    u, ta, sat = c.module.allocate(tau)
    assert u.shape == (POINTS, c.act.r) and ta.shape == (POINTS, c.act.dof) and sat.dtype == bool
    assert not campaign_failures(c.act, tau, u_ref, u, ta, sat, "double")
    # one point gives the same as its row of the batch, as plain types
    u0, ta0, s0 = c.module.allocate(tau[1])
    assert isinstance(s0, bool) and np.array_equal(u0, u[1]) and np.array_equal(ta0, ta[1]) and s0 == sat[1]
    # both kinds of force occur in the campaign
    assert 0.2 < sat.mean() < 0.9


@pytest.mark.parametrize("name", sorted(FIXTURES) + list(SHIPPED))
@pytest.mark.parametrize("precision", ["double", "float"])
def test_c_allocator_matches_an_independent_solution(crafts, name, precision):
    require_tool("gcc")
    c = crafts[name]
    tau, u_ref = references(name, precision)
    codes, u, ta = c.c_allocate(tau, precision)
    assert set(codes) <= {OK, SATURATED}
    assert not campaign_failures(c.act, tau, u_ref, u, ta, codes == SATURATED, precision)
    if precision == "double":
        pu, pta, psat = c.module.allocate(tau)
        assert np.array_equal(psat, codes == SATURATED)
        assert np.abs(pu - u).max() <= 1e-12 * np.abs(c.module.ALLOCATION["u_max"]).max()


def test_iterations_stay_far_below_the_bound(crafts):
    """The largest number of steps per stage over the campaigns (docs/allocation.md reports them)."""
    for name, c in crafts.items():
        tau, _ = references(name, "double")
        used = np.array([c.module._allocate_point(t)[3] for t in tau]).max(axis=0)
        bound = np.array(c.module.ALLOCATION["max_iterations"])
        print(f"{name}: steps used (stage 1, stage 2) {tuple(used)} of {tuple(bound)}")
        assert np.all(used <= bound // 4), (name, used, bound)
        assert used[0] >= 1  # saturated forces take steps


def test_rank_deficient_craft_never_produces_the_unreachable_component(crafts):
    c = crafts["torpedo5"]
    act = c.act
    assert act.rank < act.dof and act.unreachable()
    P = act.numeric()["P"]
    tau, _ = references("torpedo5", "double")
    u, ta, sat = c.module.allocate(tau)
    assert np.abs(ta - ta @ P @ P.T).max() <= 1e-12 * np.abs(ta).max()
    for i in act.unreachable():
        e = np.zeros(act.dof)
        e[i] = 5.0
        ui, tai, si = c.module.allocate(e)
        codes, _, _ = c.c_allocate(e, "double")
        assert si and codes[0] == SATURATED, i
        assert np.abs(tai - P @ (P.T @ tai)).max() <= 1e-12
    # a force within range(B) and well inside Z is met exactly
    inside = tau[np.flatnonzero(~sat)[0]]
    assert np.allclose(c.module.allocate(inside)[1], inside, rtol=0, atol=1e-9)


def _defective(c: Craft, kind: str) -> ModuleType:
    m = load_module(c.dir / "python" / f"{c.name}.py", f"defect_{c.name}_{kind}")
    if kind == "sign of a column of B":
        m._THRUST_CONFIGURATION = tuple((-row[0], *row[1:]) for row in m._THRUST_CONFIGURATION)
        m._A_EQ = tuple((-row[0], *row[1:]) for row in m._A_EQ)
    elif kind == "stage-2 weights swapped":
        w = list(m._A_W_ISQRT)
        w[0], w[-1] = w[-1], w[0]
        m._A_W_ISQRT = tuple(w)
    elif kind == "a bound ignored":
        hi = list(m._A_UMAX)
        hi[0] = 1e6
        m._A_UMAX = tuple(hi)
    elif kind == "clipped pseudo-inverse":
        B = np.array(m._THRUST_CONFIGURATION)
        lo, hi = m.ALLOCATION["u_min"], m.ALLOCATION["u_max"]

        def allocate(tau):
            tau = np.atleast_2d(tau)
            u = np.clip(tau @ np.linalg.pinv(B).T, lo, hi)
            ta = u @ B.T
            return u, ta, np.abs(ta - tau).max(axis=1) > 1e-9

        m.allocate = allocate
    return m


@pytest.mark.parametrize("kind", ["sign of a column of B", "stage-2 weights swapped", "a bound ignored", "clipped pseudo-inverse"])
def test_planted_defects_are_caught(crafts, kind):
    c = crafts["bluerov_like"]
    tau, u_ref = references("bluerov_like", "double")
    tau, u_ref = tau[:200], u_ref[:200]
    m = _defective(c, kind)
    u, ta, sat = m.allocate(tau)
    assert campaign_failures(c.act, tau, u_ref, u, ta, sat, "double"), kind


def test_kkt_check_alone_catches_a_wrong_optimum(crafts):
    """The KKT check does not lean on the comparison: a feasible but suboptimal stage 2 (the thrusts of the
    allocator plus a null-space move of B) fails it."""
    c = crafts["bluerov_like"]
    a = numbers(c.act)
    tau = np.array([10.0, 5.0, 8.0, 0.5, -0.3, 0.4])
    u, _, sat = c.module.allocate(tau)
    assert not sat and not kkt_violations(c.act, tau, u, PRECISIONS[53].margin, 1e-9)
    null = np.linalg.svd(a["B"])[2][-1]
    assert kkt_violations(c.act, tau, u + 0.5 * null, PRECISIONS[53].margin, 1e-9)


def test_error_codes_and_the_iteration_bound(crafts, tmp_path):
    require_tool("gcc")
    c = crafts["tug4"]
    n, r = c.act.dof, c.act.r
    for precision in ("double", "float"):
        for bad in (np.nan, np.inf, -np.inf):
            t = np.full(n, 3.0)
            t[-1] = bad
            codes, u, ta = c.c_allocate(t, precision)
            assert codes[0] == ERR_NONFINITE and not u.any() and not ta.any()
        huge = 1e308 if precision == "double" else 3e38
        codes, u, ta = c.c_allocate(np.array([huge, -huge, huge]), precision)
        assert (codes[0] == ERR_RANGE and not u.any() and not ta.any()) or (codes[0] == SATURATED and np.isfinite(u).all())
        lib = c.lib(precision)
        f = getattr(lib, f"tug4{'' if precision == 'double' else '_f32'}_allocate")
        scalar = ctypes.c_double if precision == "double" else ctypes.c_float
        buf = (scalar * (r + n))(*([1.0] * (r + n)))
        assert f(None, buf, ctypes.byref(buf, ctypes.sizeof(scalar) * r)) == ERR_NULL and not any(buf)
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError):
            c.module.allocate(np.array([1.0, bad, 0.0]))
    with pytest.raises(ValueError):
        c.module.allocate(np.zeros(4))
    # the iteration bound: a stage that would need more steps fails with ERR_ITERATIONS (C) / RuntimeError (Python)
    far = np.array([500.0, 300.0, -200.0])
    assert c.module.allocate(far)[2]
    m = load_module(c.dir / "python" / "tug4.py", "tug4_bound")
    m.ALLOCATION["max_iterations"] = (1, 1)
    with pytest.raises(RuntimeError, match="step bound"):
        m.allocate(far)
    src = (c.dir / "c" / "tug4.c").read_text()
    bounded, count = re.subn(r"(tug4_alloc_stage_t stage1 = \{1, \d+u, 0u, \d+u, )\d+u", r"\g<1>1u", src)
    assert count == 1
    (tmp_path / "tug4.h").write_text((c.dir / "c" / "tug4.h").read_text())
    (tmp_path / "tug4.c").write_text(bounded)
    lib = ctypes.CDLL(compile_shared([str(tmp_path / "tug4.c")], str(tmp_path / "libb.so")))
    t = np.ascontiguousarray(far)
    u = np.ones(r)
    ta = np.ones(n)
    p = ctypes.POINTER(ctypes.c_double)
    assert lib.tug4_allocate(t.ctypes.data_as(p), u.ctypes.data_as(p), ta.ctypes.data_as(p)) == ERR_ITERATIONS
    assert not u.any() and not ta.any()


def test_generated_c_is_warning_free_and_analyzer_and_cppcheck_clean(crafts):
    """The firmware warning set on the 3-DOF fixtures' lean libraries; gcc -fanalyzer (tests/test_hardening.py: no
    diagnostic; the solver's data-dependent loops exceed the analyzer's exploration budget, so -Wanalyzer-too-complex
    is not enabled, as for the test programs) and cppcheck on the 3-DOF craft: r > n, r = n, and rank-deficient
    (the projection branch)."""
    from concurrent.futures import ThreadPoolExecutor

    from tests.test_codegen_c import CPPCHECK_ARGS
    from tests.test_hardening import ANALYZER_FLAGS

    gcc = require_tool("gcc")
    cppcheck = require_tool("cppcheck")
    jobs = []
    for name in ("tug4", "tri3", "twin2"):  # the 6-DOF craft compile with the same flags in the test-program test
        d = crafts[name].dir / "c"
        for stem in (name, f"{name}_f32"):
            jobs.append([gcc, *C_FLAGS, "-O2", "-c", str(d / f"{stem}.c"), "-o", str(d / f"{stem}.o")])
            jobs.append([gcc, *ANALYZER_FLAGS, "-I", str(d), "-c", str(d / f"{stem}.c"), "-o", "/dev/null"])
        if name in ("tug4", "twin2"):
            jobs.append([cppcheck, *CPPCHECK_ARGS, str(d / f"{name}.c"), str(d / f"{name}_f32.c")])
    with ThreadPoolExecutor(max_workers=2) as pool:
        procs = list(pool.map(lambda cmd: subprocess.run(cmd, capture_output=True, text=True, timeout=600), jobs))
    bad = [f"{' '.join(cmd[:2])} {cmd[-3]}: {p.returncode}\n{p.stderr[-2000:]}" for cmd, p in zip(jobs, procs) if p.returncode != 0 or p.stderr.strip()]
    assert not bad, "\n".join(bad)
    for name, c in crafts.items():
        code = re.sub(r"/\*.*?\*/", "", (c.dir / "c" / f"{name}_f32.c").read_text(), flags=re.S)
        assert "double" not in code and not re.search(r"\b(fabs|sqrt|floor)\(", code)


@pytest.mark.parametrize("name", ["tug4", "torpedo5"])
def test_generated_test_program_passes(crafts, name):
    """The generated test program (all libraries) on the host, including the allocator's vectors and error codes."""
    gcc = require_tool("gcc")
    d = crafts[name].dir / "c"
    sources = [f"{s}.c" for s in (name, f"{name}_f32", f"{name}_analysis", f"{name}_analysis_f32")]
    run([gcc, *C_FLAGS, "-O1", "-o", "t", f"test_{name}.c", *sources, "-lm"], cwd=d)
    out = run([str(d / "t")]).stdout
    assert "allocate, 8 forces" in out and re.search(r"29 functions, \d+ cases, double and float: 0 failure\(s\)", out), out


def test_generated_test_program_passes_on_the_m4f(crafts):
    """The same program on a Cortex-M4F under QEMU (firmware/m4f.py), float library on a single-precision FPU."""
    from firmware import m4f

    missing = m4f.missing_tools()
    if missing:
        require_tool(missing[0])
    c = crafts["tug4"]
    result = m4f.check_vessel("tug4", c.dir.parent, c.dir.parent / "m4f")
    assert result.passed and "allocate, 8 forces" in result.output, result.output[-2000:] + result.error


def test_a_craft_without_actuators_has_no_allocator():
    from tests.conftest import ROOT

    text = (ROOT / "generated" / "open_frame_uuv" / "python" / "open_frame_uuv.py").read_text()
    assert "def allocate(" not in text and "ALLOCATION" not in text
    header = (ROOT / "generated" / "open_frame_uuv" / "c" / "open_frame_uuv.h").read_text()
    assert "_allocate(" not in header and "#define OPEN_FRAME_UUV_ERR_ITERATIONS (-6)" in header


def test_shipped_craft_with_thrusters_are_compared():
    """At least three shipped craft carry published thrusters (issue: >= 3), and REMUS 100 is the rank-deficient one."""
    assert len(SHIPPED) >= 3 and "remus100" in SHIPPED
