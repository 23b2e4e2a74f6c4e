"""Integral action (derivations.integral) and the disturbance models (derivations.disturbance).

The disturbance models against hand-derived special cases; the integral laws in closed loop with a constant force
fixed in {n} on a circle whose heading turns more than 2 pi: the integral law removes the offset (|eta~| < 1e-6 at
the end), the plain law (the same law with Ki = 0) keeps one (> 1e-3), and the certified beta_I holds on the
transient in the stated metric, V(t) <= V(0) exp(-beta_I t) with V = sqrt(2 W) at every output time.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations import VesselError, load_vessel
from marine_ph.derivations.disturbance import current_model, current_velocity, inertial_force
from marine_ph.derivations.integral import integral_controllers, integral_gain, integral_rate, rotation_rate_matrix
from marine_ph.derivations.numeric import vectorize
from marine_ph.derivations.simulation import circle, scenario
from marine_ph.derivations.vessel_physics import default_integral_gain

from .conftest import ROOT, VESSEL_NAMES, model

RNG = np.random.default_rng(3)


def _states(name: str, count: int = 5) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = model(name)
    n = m.dof
    eta = RNG.uniform(-1, 1, (count, n))
    nu = RNG.uniform(-0.5, 0.5, (count, n))
    tau = RNG.uniform(-1, 1, (count, n)) * np.diag(np.array(m.M.tolist(), dtype=float))
    return eta, nu, tau


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_a_force_fixed_in_n_turns_in_b(name: str) -> None:
    """Heading 0: the body force is w itself; heading pi/2: north becomes -sway, east becomes surge (J^T w)."""
    m = model(name)
    n = m.dof
    M = np.array(m.M.tolist(), dtype=float)
    w = np.zeros(n)
    w[0], w[1] = 3.0, 5.0
    field = inertial_force(m, w)
    plain = inertial_force(m, np.zeros(n))
    eta = np.zeros((2, n))
    eta[1, -1] = np.pi / 2
    nu, tau = np.zeros((2, n)), np.zeros((2, n))
    extra = (field(0.0, eta, nu, tau)[1] - plain(0.0, eta, nu, tau)[1]) @ M.T  # M nu_dot difference = body force
    expected0 = np.zeros(n)
    expected0[:2] = (3.0, 5.0)
    expected90 = np.zeros(n)
    expected90[:2] = (5.0, -3.0)
    np.testing.assert_allclose(extra[0], expected0, atol=1e-12)
    np.testing.assert_allclose(extra[1], expected90, atol=1e-12)


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_zero_current_is_the_plain_plant(name: str) -> None:
    m = model(name)
    eta, nu, tau = _states(name)
    M = np.array(m.M.tolist(), dtype=float)
    ref = m.functions["f_body"].numeric()(eta, nu @ M.T, tau)[:, :, 0]
    eta_dot, nu_dot = current_model(m, np.zeros(3))(0.0, eta, nu, tau)
    np.testing.assert_allclose(eta_dot, ref[:, : m.dof], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(nu_dot @ M.T, ref[:, m.dof :], rtol=1e-10, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_a_craft_drifting_with_the_current_feels_no_damping(name: str) -> None:
    """nu = nu_c (nu_r = 0), no rotation, tau = g: no force at all, so the craft keeps drifting (nu_r_dot = 0)."""
    m = model(name)
    n = m.dof
    V_c = np.array([0.4, -0.3, 0.1])
    eta = np.zeros((3, n))
    eta[:, -1] = (0.0, 1.0, 2.5)
    nu = current_velocity(m, eta, V_c)
    tau = m.functions["restoring"].numeric()(eta)[:, :, 0]
    eta_dot, nu_dot = current_model(m, V_c)(0.0, eta, nu, tau)
    lin = 2 if n == 3 else 3
    np.testing.assert_allclose(eta_dot[:, :lin], np.broadcast_to(V_c[:lin], (3, lin)), atol=1e-12)
    np.testing.assert_allclose(nu_dot, 0.0, atol=1e-12)
    # the damping force of the plain plant at the same nu is not zero: the current model removes it
    D = m.functions["damping"].numeric()(nu)
    assert np.abs(np.einsum("nij,nj->ni", D, nu)).max() > 1e-3


@pytest.mark.parametrize("name", ["cybership2", "rexrov"])
def test_the_current_model_does_not_depend_on_the_mass_split(name: str) -> None:
    """Fossen's Property 10.1: the same motion for M_A = M (default) and for M_A = M - M_RB with any rigid-body M_RB
    (mass times I in the translational block, any inertia and centre of gravity); a split that is not of rigid-body
    form changes the Munk moment and the motion."""
    from marine_ph.derivations.kinematics import PLANAR_INDEX
    from marine_ph.derivations.kinetics import rigid_body_mass_matrix

    m = model(name)
    eta, nu, tau = _states(name)
    M = np.array(m.M.tolist(), dtype=float)
    V_c = np.array([0.5, 0.2, -0.1])
    ref = current_model(m, V_c)(0.0, eta, nu, tau)[1]
    mass = float(0.5 * M[0, 0])
    rb6 = rigid_body_mass_matrix(
        sp.Rational(repr(mass)), sp.diag(1, 2, 3) * sp.Rational(repr(0.2 * mass)), sp.Matrix([sp.Rational(1, 10), 0, sp.Rational(1, 20)])
    )
    rb = rb6 if m.dof == 6 else rb6.extract(list(PLANAR_INDEX), list(PLANAR_INDEX))
    M_RB = np.array(rb.tolist(), dtype=float)
    wrong = current_model(m, V_c, 0.7 * M)(0.0, eta, nu, tau)[1]
    assert np.abs(wrong - ref).max() > 1e-6 * np.abs(ref).max()
    for M_A in (M - M_RB,):
        np.testing.assert_allclose(current_model(m, V_c, M_A)(0.0, eta, nu, tau)[1], ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("name", ["open_frame_uuv", "rexrov"])
def test_rotation_rate_matrix_is_J_inverse_J_dot(name: str) -> None:
    m = model(name)
    kin = m.kin
    eta, nu, _ = _states(name)
    J_dot = kin.J_dot.xreplace(dict(zip(kin.eta_dot, kin.J * kin.nu)))
    a = vectorize(kin.J_inv * J_dot, [kin.eta, kin.nu])(eta, nu)
    b = vectorize(rotation_rate_matrix(m), [kin.eta, kin.nu])(eta, nu)
    np.testing.assert_allclose(a, b, atol=1e-12)


def test_default_Ki_is_beta_eta_Kd_and_an_explicit_Ki_is_validated(tmp_path: Path) -> None:
    shipped = (ROOT / "vessels" / "open_frame_uuv.yaml").read_text()
    text = re.sub(r"  # integral gain[^\n]*\n  Ki: [^\n]*\n", "", shipped)
    assert text != shipped and "Ki:" not in text
    (tmp_path / "no_ki.yaml").write_text(text)
    v = load_vessel(tmp_path / "no_ki.yaml")
    np.testing.assert_allclose(v.gains.Ki, 0.2 * v.gains.Kd, rtol=1e-9)
    good = tmp_path / "good_ki.yaml"
    good.write_text(text.replace("  Kd: [300, 100, 200]\n", "  Kd: [300, 100, 200]\n  Ki: [10, 20, 30]\n"))
    np.testing.assert_allclose(load_vessel(good).gains.Ki, np.diag([10.0, 20.0, 30.0]))
    for bad, what in (("[10, -20, 30]", "not positive definite"), ("[[1, 2, 0], [0, 1, 0], [0, 0, 1]]", "not symmetric")):
        path = tmp_path / "bad_ki.yaml"
        path.write_text(text.replace("  Kd: [300, 100, 200]\n", f"  Kd: [300, 100, 200]\n  Ki: {bad}\n"))
        with pytest.raises(VesselError) as err:
            load_vessel(path)
        assert "controller.Ki" in str(err.value) and what in str(err.value) and "\n" not in str(err.value)


@pytest.mark.parametrize("name", VESSEL_NAMES)
def test_every_shipped_vessel_file_sets_the_default_Ki(name: str, tmp_path: Path) -> None:
    """The shipped files write controller.Ki out; it is the default beta_eta sym(Kd) (to roundoff), so the certified
    rates and the tests are those of the default. The same file without Ki gives the default."""
    shipped = (ROOT / "vessels" / f"{name}.yaml").read_text()
    assert re.search(r"^  Ki: \[", shipped, re.M), "no controller.Ki"
    (tmp_path / f"{name}.yaml").write_text(re.sub(r"  # integral gain[^\n]*\n  Ki: [^\n]*\n", "", shipped))
    g, default = load_vessel(ROOT / "vessels" / f"{name}.yaml").gains, load_vessel(tmp_path / f"{name}.yaml").gains
    assert not re.search(r"^\s*Ki:", (tmp_path / f"{name}.yaml").read_text(), re.M)
    np.testing.assert_allclose(g.Ki, default.Ki, rtol=1e-14, atol=0)
    np.testing.assert_allclose(g.Ki, default_integral_gain(g.Lambda, g.Pi, g.Kd), rtol=1e-14, atol=0)


# ------------------------------------------------------------------ rejection in closed loop


def _circle(m):  # noqa: ANN001, ANN202
    spec = m.vessel.simulation
    if spec.trajectory == "circle":
        return scenario(spec, m.dof), spec.period
    return circle(m.dof, 50.0, 600.0), 600.0


def _wrap(m, e: np.ndarray) -> np.ndarray:  # noqa: ANN001
    from marine_ph.derivations.kinematics import ANGLE_MASK

    out = e.copy()
    ang = np.array(ANGLE_MASK[m.dof])
    out[..., ang] = (out[..., ang] + np.pi) % (2 * np.pi) - np.pi
    return out


#: Simulated time per craft (s): enough for the integral's slow mode (about Ki / (D + Kd)) to fall below 1e-6 and
#: for the heading to turn more than 2 pi.
DURATION = {"open_frame_uuv": 420.0, "cybership2": 200.0, "supply": 1800.0, "rexrov": 300.0, "bluerov2_heavy": 150.0, "remus100": 260.0}


#: The craft whose closed-loop runs make test keeps (the paper's craft, seconds each); the others are long
#: campaigns (minutes each: small steps for REMUS 100, long slow modes for the supply vessel), run by make deep-test.
FAST = ("open_frame_uuv",)


@pytest.mark.parametrize("frame", ["body", "inertial"])
@pytest.mark.parametrize("name", [n if n in FAST else pytest.param(n, marks=pytest.mark.deep) for n in VESSEL_NAMES])
def test_integral_action_rejects_a_constant_force_in_n(name: str, frame: str) -> None:
    m = model(name)
    n, g = m.dof, m.vessel.gains
    traj, period = _circle(m)
    T = DURATION[name]
    assert T > period
    ref_at = traj.evaluator()
    M = np.array(m.M.tolist(), dtype=float)
    M_inv = np.linalg.inv(M)
    law = integral_controllers(m)[frame].numeric()
    J_fn = m.functions["J"].numeric()
    # w: 20 % of the largest steady force and yaw moment on the reference
    t = np.linspace(0, period, 120)
    ed, edd, eddd = ref_at(t)
    nu_d = np.linalg.solve(J_fn(ed), edd[:, :, None])[:, :, 0]
    G = [np.broadcast_to(getattr(g, k).reshape(1, -1), (len(t), n * n)) for k in ("Lambda", "Pi", "Kd")]
    tau_d = law(ed, nu_d, ed, edd, eddd, np.zeros_like(ed), *G, np.zeros((len(t), n * n)))[:, :n, 0]
    lin = 2 if n == 3 else 3
    w = np.zeros(n)
    d = np.array([1.0, -1.0, 0.5][:lin])
    w[:lin] = 0.2 * np.linalg.norm(tau_d[:, :lin], axis=1).max() * d / np.linalg.norm(d)
    w[-1] = 0.2 * np.abs(tau_d[:, -1]).max()
    plant = inertial_force(m, w)
    Ki = integral_gain(g)
    K2 = np.stack([Ki.ravel(), np.zeros(n * n)])  # the integral law and the plain law (Ki = 0)
    Gb = [np.broadcast_to(getattr(g, k).reshape(1, -1), (2, n * n)) for k in ("Lambda", "Pi", "Kd")]

    def rhs(tt: float, x: np.ndarray) -> np.ndarray:
        eta, nu, z = x[:, :n], x[:, n : 2 * n], x[:, 2 * n :]
        r = [np.broadcast_to(a, (2, n)) for a in ref_at(np.array([tt]))]
        out = law(eta, nu, *r, z, *Gb, K2)[:, :, 0]
        eta_dot, nu_dot = plant(tt, eta, nu, out[:, :n])
        return np.hstack([eta_dot, nu_dot, out[:, n:]])

    D0 = np.array(m.D.xreplace({s: 0 for s in m.kin.nu}).tolist(), dtype=float)
    lam = float(np.max(np.linalg.eigvals(M_inv @ (D0 + g.Kd)).real))
    dt = min(0.5, 0.25 / lam, period / 600)
    steps = int(np.ceil(T / dt))
    every = max(1, int(round(2.0 / dt)))
    e0 = ref_at(np.array([0.0]))
    x = np.zeros((2, 3 * n))
    x[:, :n] = e0[0]
    x[:, n : 2 * n] = np.linalg.solve(J_fn(e0[0]), e0[1][:, :, None])[:, :, 0]
    times, states = [0.0], [x.copy()]
    for k in range(steps):
        tt = k * dt
        k1 = rhs(tt, x)
        k2 = rhs(tt + dt / 2, x + dt / 2 * k1)
        k3 = rhs(tt + dt / 2, x + dt / 2 * k2)
        k4 = rhs(tt + dt, x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if (k + 1) % every == 0 or k + 1 == steps:
            times.append((k + 1) * dt)
            states.append(x.copy())
    X = np.stack(states, axis=1)  # (2, T, 3n)
    tv = np.array(times)
    eta_d, eta_d_dot, _ = ref_at(tv)
    err = _wrap(m, X[:, :, :n] - eta_d[None])
    # the integral law removes the offset; the plain law keeps one over the last period
    assert np.abs(err[0, -1]).max() < 1e-6, f"integral law: final |eta~| = {np.abs(err[0, -1]).max():.3g}"
    last = tv > tv[-1] - period
    assert np.abs(err[1, last]).max(axis=1).min() > 1e-3, "plain law: no offset"
    # the certificate's velocity domain holds along the run
    speed, rate = m.vessel.envelope
    nu = X[0, :, n : 2 * n]
    assert np.abs(nu[:, :lin]).max() <= speed and np.abs(nu[:, lin:]).max() <= rate
    # V(t) <= V(0) exp(-beta_I t) in the stated metric (inertial coordinates: sigma = M_eta y, z~ = z - Ki^-1 w)
    cert = integral_rate(m, frame)
    eta = X[0, :, :n]
    J = J_fn(eta)
    v_r = eta_d_dot - err[0] @ g.Lambda.T
    y = np.einsum("nij,nj->ni", J, nu) - v_r
    M_eta = m.functions["M_eta"].numeric()(eta)
    sigma = np.einsum("nij,nj->ni", M_eta, y)
    z_t = X[0, :, 2 * n :] - np.linalg.solve(Ki, w)
    W = 0.5 * (
        np.einsum("ni,ij,nj->n", err[0], g.Pi, err[0]) + np.einsum("ni,ni->n", sigma, y) + np.einsum("ni,ij,nj->n", z_t, Ki, z_t)
    ) + cert.eps * np.einsum("ni,ni->n", z_t, sigma)
    V = np.sqrt(2 * W)
    assert np.all(V <= V[0] * np.exp(-cert.beta_I * tv) * (1 + 1e-12) + 1e-12), "V exceeds the certified envelope"


def test_the_plain_law_is_the_integral_law_with_Ki_zero() -> None:
    """The integral law with Ki = 0 gives tau_body / tau_inertial exactly (so the plain runs above are the paper's laws)."""
    m = model("rexrov")
    n = m.dof
    eta, nu, _ = _states("rexrov")
    ref = [RNG.uniform(-1, 1, eta.shape) for _ in range(3)]
    g = m.vessel.gains
    G = [np.broadcast_to(getattr(g, k).reshape(1, -1), (len(eta), n * n)) for k in ("Lambda", "Pi", "Kd")]
    z = RNG.uniform(-1, 1, eta.shape)
    for frame in ("body", "inertial"):
        out = integral_controllers(m)[frame].numeric()(eta, nu, *ref, z, *G, np.zeros((len(eta), n * n)))[:, :n, 0]
        plain = m.functions[f"tau_{frame}"].numeric()(eta, nu, *ref, *G)[:, :, 0]
        np.testing.assert_allclose(out, plain, rtol=1e-12, atol=1e-9)
    assert sp.Symbol("Ki_11", real=True) in integral_controllers(m)["body"].output.free_symbols


# ------------------------------------------------------------------ an ill-conditioned integral gain


def _ill_conditioned_Kd(name: str, ratio: float, folder: Path) -> Path:
    """``name``'s file with Kd = diag(Kd)^1/2 Q diag(2, ..., 1, ratio) Q^T diag(Kd)^1/2 (Q a fixed random rotation:
    every DOF couples) and no controller.Ki, so the default Ki = beta_eta Kd has lambda_min / lambda_max ~ ratio / 2."""
    text = re.sub(r"  # integral gain[^\n]*\n  Ki: [^\n]*\n", "", (ROOT / "vessels" / f"{name}.yaml").read_text())
    found = re.search(r"^  Kd: \[([^\]]*)\]", text, re.M)
    assert found, "no diagonal controller.Kd"
    kd = np.array([float(x) for x in found.group(1).split(",")])
    n = len(kd)
    Q = np.linalg.qr(np.random.default_rng(1).normal(size=(n, n)))[0]
    ev = np.linspace(2.0, 1.0, n)
    ev[-1] = ratio
    s = np.sqrt(kd)
    Kd = s[:, None] * (Q @ np.diag(ev) @ Q.T) * s[None, :]
    Kd = (Kd + Kd.T) / 2
    rows = ", ".join("[" + ", ".join(repr(float(x)) for x in row) + "]" for row in Kd)
    path = folder / f"{name}.yaml"
    path.write_text(text[: found.start()] + f"  Kd: [{rows}]" + text[found.end() :])
    return path


@pytest.mark.parametrize("frame", ["body", "inertial"])
def test_an_ill_conditioned_Ki_keeps_the_rate_proved(frame: str, tmp_path: Path) -> None:
    """Ki with lambda_min / lambda_max ~ 5e-7 (the default beta_eta Kd of a nearly singular Kd, as random craft draw):
    the heading branch and bound of c3 cannot resolve its margin, and the attitude-free bound
    c3^2 = lambda_max(M) / lambda_min(Ki) proves it; beta_I stays proved. The bound holds at sampled headings,
    where a c3 taken with lambda_max(Ki) in place of lambda_min(Ki) fails (the check has teeth)."""
    from marine_ph.derivations import derive

    m = derive(load_vessel(_ill_conditioned_Kd("supply", 1e-6, tmp_path)))
    Ki = integral_gain(m.vessel.gains)
    k = np.linalg.eigvalsh(Ki)
    assert k[0] / k[-1] < 1e-6
    cert = integral_rate(m, frame)
    assert cert.proved and cert.beta_I > 0 and cert.eps * cert.c3 < 1
    assert any(p.method == "rigorous eigenvalue bound" and "lambda_max(M) I" in p.domain for p in cert.proofs)
    # c3 = sup ||Ki^-1/2 M_eta^1/2|| over the headings: lambda_max(L M_eta L^T) <= c3^2 with L L^T = Ki^-1
    eta = np.zeros((720, 3))
    eta[:, 2] = np.linspace(-np.pi, np.pi, 720)
    L = np.linalg.inv(np.linalg.cholesky(Ki))
    sup = float(np.linalg.eigvalsh(L @ m.functions["M_eta"].numeric()(eta) @ L.T)[:, -1].max())
    assert sup <= cert.c3**2
    M = np.array(m.M.tolist(), dtype=float)
    assert sup > np.linalg.eigvalsh(M)[-1] / k[-1] * (1 + 1e-6)


def test_a_well_conditioned_Ki_keeps_the_heading_proof() -> None:
    """The shipped craft's c3 is the tight bound of the heading branch and bound, not the attitude-free one."""
    for frame in ("body", "inertial"):
        cert = integral_rate(model("open_frame_uuv"), frame)
        assert cert.proved
        assert not any("lambda_max(M) I" in p.domain for p in cert.proofs)


def test_the_rate_search_reaches_a_tiny_eps_and_proves_it_scaled() -> None:
    """Lemma 2's constants of a random 6-DOF craft with a nearly singular Kd (lambda_min(Ki) 5e-6, cE 2.2e6): the
    admissible eps is about 1 / cE^2, below the grid's first decade, so the low grid finds the rate; at that eps the
    unscaled comparison matrix spans 13 decades and its rigorous eigenvalue bound cannot show it positive
    semi-definite, the scaled one D S D can. At twice the rate D S D is indefinite (the check has teeth)."""
    from marine_ph.derivations.bounds import constant_psd_margin, exact_matrix
    from marine_ph.derivations.integral import EPS_GRID, _best, comparison_matrix, scaled_comparison_matrix

    k = {"beta_eta": 0.006911, "beta_p": 0.3417, "c1": 193.0, "c3": 4.01e3, "cQ": 6.76e3, "cE": 2.21e6}
    beta_I, eps, theta = _best(**k)
    assert 0 < beta_I <= eps < EPS_GRID[0] * k["beta_p"]
    at = (eps, theta, *k.values())
    assert constant_psd_margin(exact_matrix(scaled_comparison_matrix(beta_I * (1 - 1e-6), *at))) >= 0
    assert constant_psd_margin(exact_matrix(comparison_matrix(beta_I * (1 - 1e-6), *at))) < 0
    assert np.linalg.eigvalsh(scaled_comparison_matrix(2 * beta_I, *at))[0] < 0
    # a c3 so large that eps c3 >= 1/2 at the low grid's first points: the search goes on below them
    beta_I, eps, _ = _best(**{**k, "c3": 1e13})
    assert beta_I > 0 and eps * 1e13 < 0.5
