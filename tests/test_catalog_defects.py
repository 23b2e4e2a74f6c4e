"""Every row of the identity catalog can fail: one planted defect per row, each a plausible bug, must make it fail.

A defect changes one thing the row looks at: the output of one generated model function (one entry
off by a part in a thousand, as a wrong coefficient would be), a symbolic matrix of the model, a
matrix of the actual trajectory that the certificates take as a parameter, or a claimed rate. The
row, run unchanged on the defective input, must report an error above its tolerance, on a 3-DOF
and a 6-DOF craft. A row that no plausible defect can fail adds no evidence and has no place in the
catalog's pass count: the test also requires a defect for every row.
"""

from __future__ import annotations

import copy
import dataclasses
from collections.abc import Callable

import numpy as np
import pytest
import sympy as sp
from marine_ph.derivations import bounds, identity_rows_control, identity_rows_integral, identity_rows_structure, integral
from marine_ph.derivations.identities import CATALOG, Samples
from marine_ph.derivations.identity_samples import control_samples

from .conftest import model, samples

CRAFT = ("open_frame_uuv", "rexrov")


def _off(out: np.ndarray) -> np.ndarray:
    """One entry per point off by a part in a thousand of the function's size."""
    out = np.array(out, dtype=float, copy=True)
    flat = out.reshape(out.shape[0], -1)
    flat[:, -1] += 1e-3 * (np.abs(flat).max(axis=1) + 1.0)
    return out


class _Wrong(Samples):
    """The samples of a craft, sharing its compiled functions, with one function's output made wrong."""

    def __init__(self, base: Samples, name: str, change: Callable[[np.ndarray, Samples], np.ndarray]):  # noqa: D107
        self.__dict__.update(base.__dict__)
        self._fns = base._fns  # noqa: SLF001 - the compiled functions are shared, not changed
        self._name, self._change = name, change
        self.__dict__.pop("_control", None)

    def eval(self, name: str, *args: np.ndarray) -> np.ndarray:
        out = super().eval(name, *args)
        return self._change(out, self) if name == self._name else out


def _indefinite(out: np.ndarray, s: Samples) -> np.ndarray:
    """A damping matrix whose first diagonal entry is pushed below zero by more than Kd can make up."""
    out = np.array(out, dtype=float, copy=True)
    out[:, 0, 0] -= 2 * (np.abs(out).max() + np.abs(s.model.vessel.gains.Kd).max() + 1.0)
    return out


Defect = Callable[[str], tuple[object, Samples]]


def function(name: str, change: Callable[[np.ndarray, Samples], np.ndarray] = lambda o, s: _off(o)) -> Defect:
    """A wrong generated function ``name``."""
    return lambda craft: (model(craft), _Wrong(samples(craft), name, change))


def sample_array(attr: str) -> Defect:
    """A wrong array of the samples (computed from the model's functions when the samples are drawn)."""

    def make(craft: str) -> tuple[object, Samples]:
        s = copy.copy(samples(craft))
        s.__dict__.pop("_control", None)
        if attr == "M":
            M = s.M.copy()
            M[0, 1] += 1e-3 * np.abs(M).max()
            s.M = M
        else:
            setattr(s, attr, _off(getattr(s, attr)))
        return model(craft), s

    return make


def structured(name: str) -> Defect:
    """A wrong generated function ``name``, both as the symbolic output the 3-DOF rows reduce and as the values the 6-DOF rows
    evaluate: its last entry off by a part in a thousand of |M|."""

    def make(craft: str) -> tuple[object, Samples]:
        m = model(craft)
        f = m.functions[name]
        out = sp.Matrix(f.output)
        out[-1] += sp.Rational(1, 1000) * sp.Matrix(m.M).norm(sp.oo)
        wrong = dataclasses.replace(m, functions={**m.functions, name: dataclasses.replace(f, output=out)})
        return wrong, _Wrong(samples(craft), name, lambda o, s: _off(o))

    return make


def omega() -> Defect:
    """A wrong closed-form Omega = J^-1 J_dot: one entry off by a part in a thousand of the heading rate."""

    def make(craft: str) -> tuple[object, Samples]:
        m = model(craft)
        k = m.kin
        wrong = sp.Matrix(k.Omega)
        wrong[0, 1] += k.nu[-1] / 1000
        return dataclasses.replace(m, kin=dataclasses.replace(k, Omega=wrong)), samples(craft)

    return make


def coriolis(kind: str) -> Defect:
    """A wrong symbolic C(nu): a symmetric part (not skew), a skew part (wrong forces), a diagonal term (does work)."""

    def make(craft: str) -> tuple[object, Samples]:
        m = model(craft)
        nu = m.kin.nu
        k = sp.Rational(1, 1000) * sp.Matrix(m.M).norm(sp.oo)
        E = sp.zeros(m.dof, m.dof)
        if kind == "symmetric":
            E[0, 1] = E[1, 0] = k * nu[0]
        elif kind == "skew":
            E[0, 1], E[1, 0] = k * nu[-1], -k * nu[-1]
        else:
            E[0, 0] = k * nu[0]
        return dataclasses.replace(m, C=m.C + E), samples(craft)

    return make


def parameter(frame: str, key: str, symmetric: bool = False) -> Defect:
    """A wrong matrix of the actual trajectory among the certificates' parameters (the virtual loop's inputs)."""

    def make(craft: str) -> tuple[object, Samples]:
        s = copy.copy(samples(craft))
        c = copy.copy(control_samples(samples(craft)))
        c.params = {f: dict(v) for f, v in c.params.items()}
        c.jacobians = {}
        A = np.array(c.params[frame][key], dtype=float, copy=True)
        size = np.abs(A).max() + 1.0
        if symmetric:
            A[:, 0, 1] += 1e-3 * size
            A[:, 1, 0] += 1e-3 * size
        else:
            A[:, 0, 0] += 1e-3 * size
        c.params[frame][key] = A
        s._control = c  # type: ignore[attr-defined]
        return model(craft), s

    return make


def patched(target: str, value: Callable[[object], object], module: object = identity_rows_control) -> Callable[[str, pytest.MonkeyPatch], tuple[object, Samples]]:
    """A wrong helper of identity_rows_control (a claimed rate, a metric rate) or of ``module``, replaced for the row's run."""

    def make(craft: str, monkeypatch: pytest.MonkeyPatch) -> tuple[object, Samples]:
        original = getattr(module, target)
        monkeypatch.setattr(module, target, value(original))
        return model(craft), samples(craft)

    return make


def _last_entry_off(helper: Callable) -> Callable:
    """A closed-form kinematic product whose last entry is off by a part in a thousand of the last entry of its vector argument
    (times the heading rate for (J^-1)_dot v), as a wrong coefficient would be."""

    def wrong(kin: object, vec: sp.Matrix, *rest: sp.Matrix) -> sp.Matrix:
        out = sp.Matrix(helper(kin, vec, *rest))
        scale = kin.nu[-1] if rest else 1  # type: ignore[attr-defined]
        out[-1] += scale * vec[-1] / 1000
        return out

    return wrong


def _rate_above_the_metric(rates: Callable) -> Callable:
    """Rates that claim beta a part in a thousand above the metric inequality's beta_eta."""

    def wrong(m: object) -> object:
        r = rates(m)
        beta = r.beta_eta * (1 + 1e-3)
        return dataclasses.replace(r, beta_eta=beta, beta_p_body=10 * beta, beta_p_inertial=10 * beta)

    return wrong


def _unproved(field: str) -> Callable[[Callable], Callable]:
    return lambda rates: lambda m: dataclasses.replace(rates(m), **{field: bounds.Proof(False, "interval branch and bound", "planted")})


def patched_integral(target: str, value: Callable[[object], object]) -> Callable[[str, pytest.MonkeyPatch], tuple[object, Samples]]:
    """A wrong helper of identity_rows_integral (the law, the extended loop, a claimed rate), on fresh control samples."""

    def make(craft: str, monkeypatch: pytest.MonkeyPatch) -> tuple[object, Samples]:
        original = getattr(identity_rows_integral, target)
        monkeypatch.setattr(identity_rows_integral, target, value(original))
        s = copy.copy(samples(craft))
        c = copy.copy(control_samples(samples(craft)))
        c.jacobians = {}
        s._control = c  # type: ignore[attr-defined]
        return model(craft), s

    return make


def _wrong_ki(laws: Callable) -> Callable:
    """The integral laws with Ki off by a part in a thousand (the generated law and the certificate disagree on Ki)."""

    def wrong(m: object) -> object:
        out = {}
        for frame, fn in laws(m).items():
            _, Ki = integral.integral_symbols(m.dof)  # type: ignore[attr-defined]
            scaled = fn.output.xreplace({k: sp.Rational(1001, 1000) * k for k in Ki})
            out[frame] = dataclasses.replace(fn, output=scaled)
        return out

    return wrong


def _flipped_integral_sign(loop: Callable) -> Callable:
    """The extended virtual system built with +J^T Ki z (the integral term's sign flipped)."""
    return lambda m, frame: integral.build_integral_loop(m, frame, -integral.exact_gain(integral.integral_gain(m.vessel.gains)))


def _claimed_rate(factor: float, of_eps: bool) -> Callable[[Callable], Callable]:
    """A claimed beta_I: ``factor`` times eps (beyond what the z~ block allows) or times the certified value."""

    def outer(rate: Callable) -> Callable:
        def wrong(m: object, frame: str) -> object:
            c = rate(m, frame)
            return dataclasses.replace(c, beta_I=factor * (c.eps if of_eps else c.beta_I))

        return wrong

    return outer


DEFECTS: dict[str, Defect | Callable[[str, pytest.MonkeyPatch], tuple[object, Samples]]] = {
    "eq:FossenmodelLagrange/M": sample_array("M"),
    "eq:FossenmodelLagrange/J-inv": sample_array("J_inv"),
    "eq:Coriolis-centripetal-Body/skew": coriolis("symmetric"),
    "eq:Coriolis-centripetal-Body": coriolis("skew"),
    "eq:Coriolis-centripetal-Body/workless": coriolis("diagonal"),
    "eq:FossenmodelLagrange/D": function("damping", _indefinite),
    "assumptionDonaire": function("restoring"),
    "eq:pH-body": function("f_body"),
    "eq:pH-body-Hamiltonian/power": function("damping"),
    "eq:Diffeo-body-inertial": function("M_eta"),
    "eq:pH-inertial-Hamiltonian/inverse": function("M_eta_inv"),
    "eq:FossenmodelLagrange-intertial": function("C_eta"),
    "eq:CoriolisInertial": function("C_eta"),
    "eq:CoriolisInertial/workless": function("M_eta_dot"),
    "eq:Cortiolis-Smatrix/Mdot-2C": function("E"),
    "eq:SlLagrangian/skew": function("S_L_christoffel"),
    "eq:SlLagrangian/alt-skew": function("S_L_alt"),
    "eq:Cortiolis-Smatrix/christoffel": function("S_L_christoffel"),
    "eq:Cortiolis-Smatrix/alt": function("S_L_alt"),
    "eq:pH-inertial": function("f_inertial"),
    "eq:pH-inertial-alternative": function("f_alternative"),
    "eq:pH-inertial-alternative/SH-SL": function("S_H"),
    "eq:FossenmodelLagrange/Omega": omega(),
    "eq:CoriolisInertial/structured": structured("M_eta_dot"),
    "eq:SlLagrangian/structured": structured("S_L_christoffel"),
    "eq:matricesequations-inertial/structured": structured("C_eta"),
    "eq:pH-inertial-alternative/structured": structured("E"),
    "eq:Coriolis-centripetal-Body/momentum": structured("f_body"),
    "eq:controlaw1-inertial/structured": function("tau_inertial"),
    "eq:FossenmodelLagrange/inverse-rate": patched("inverse_rate_times", _last_entry_off, identity_rows_structure),
    "eq:FossenmodelLagrange/products": patched("transpose_times", _last_entry_off, identity_rows_structure),
    "eq:controlaw1/structured": function("tau_body"),
    "eq:pH-inertial-Hamiltonian": function("H_inertial"),
    "eq:virtualcontrolsystemTheorem/body": function("tau_body"),
    "eq:virtualcontrolsystemTheorem/inertial": function("tau_inertial"),
    "eq:control-tracking/body": parameter("body", "J_inv"),
    "eq:control-tracking/inertial": parameter("inertial", "M_eta_inv"),
    "eq:feedbackinterconnectionsystemsvariational-flexible": parameter("body", "C", symmetric=True),
    "eq:virtualvariationalsystem-inertial": parameter("inertial", "C_eta", symmetric=True),
    "eq:dPBCinequality/body": patched("rates", _rate_above_the_metric),
    "eq:dPBCinequality/inertial": patched("rates", _rate_above_the_metric),
    "eq:controllaw-positionmetricinquality": patched("metric_rate", lambda f: lambda L, P: 0.999 * f(L, P)),
    "eq:trackingrate": patched("rates", _unproved("damping_proof")),
    "eq:trackingrate-inertial": patched("rates", _unproved("inertial_proof")),
    **{
        row: defect
        for frame in ("body", "inertial")
        for row, defect in (
            (f"integral:virtualcontrolsystemTheorem/{frame}", patched_integral("integral_controllers", _wrong_ki)),
            (f"integral:feedbackinterconnectionsystemsvariational/{frame}", patched_integral("integral_loop", _flipped_integral_sign)),
            (f"integral:dPBCinequality/{frame}", patched_integral("integral_rate", _claimed_rate(2.0, of_eps=True))),
            (f"integral:trackingrate/{frame}", patched_integral("integral_rate", _claimed_rate(10.0, of_eps=False))),
        )
    },
}

#: Further defects for the merged row: each generated function that carries C_eta + C_eta^T = M_eta_dot.
EXTRA = [
    ("eq:Cortiolis-Smatrix/Mdot-2C", function("S_H")),
    ("eq:Cortiolis-Smatrix/Mdot-2C", function("C_eta")),
    ("eq:matricesequations-inertial/structured", structured("S_L_alt")),
    ("eq:pH-inertial-alternative/structured", structured("S_H")),
    ("eq:FossenmodelLagrange/products", patched("jacobian_times", _last_entry_off, identity_rows_structure)),
]


def test_every_row_has_a_planted_defect() -> None:
    ids = [i.id for i in CATALOG]
    assert sorted(DEFECTS) == sorted(ids), set(ids) ^ set(DEFECTS)


def _run(row_id: str, defect: Callable, craft: str, monkeypatch: pytest.MonkeyPatch) -> float:
    row = next(i for i in CATALOG if i.id == row_id)
    m, s = defect(craft, monkeypatch) if getattr(defect, "__name__", "") == "make" and defect.__code__.co_argcount == 2 else defect(craft)
    err, _ = row.check(m, s)
    return err / row.tolerance


@pytest.mark.parametrize("craft", CRAFT)
@pytest.mark.parametrize(("row_id", "defect"), [*DEFECTS.items(), *EXTRA], ids=[*DEFECTS, *(f"{r}+" for r, _ in EXTRA)])
def test_the_row_fails_on_its_planted_defect(row_id: str, defect: Callable, craft: str, monkeypatch: pytest.MonkeyPatch) -> None:
    assert not _run(row_id, defect, craft, monkeypatch) <= 1.0, f"{row_id} passes on {craft} with its planted defect"


@pytest.mark.parametrize("craft", CRAFT)
def test_the_rows_pass_without_the_defects(craft: str) -> None:
    """The control: the same rows on the unchanged craft pass (so each failure above is the defect's)."""
    for row in CATALOG:
        err, detail = row.check(model(craft), samples(craft))
        assert err <= row.tolerance, (row.id, err, detail)
