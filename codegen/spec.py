"""What the code generators emit: the public functions of a craft, their inputs, shapes and documentation.

A :class:`FunctionSpec` is the backend-independent description of one generated
function: its name, inputs (each a group of SymPy symbols with a shape, unit and
frame), its output shape, and the documentation every backend repeats (the
paper's equation, units, frames, ranges). The list and the order of the
functions, and of their inputs, is :data:`API`; anything else in
``Model.functions`` (the printed, wrong forms kept for the errata tests) is not
generated.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from marine_ph.derivations import Model
from marine_ph.derivations.function import Function

#: The generated functions, in the order of the API (and of every generated file).
API: tuple[str, ...] = (
    "J",
    "J_inv",
    "mass_matrix",
    "coriolis",
    "damping",
    "restoring",
    "potential",
    "M_eta",
    "M_eta_dot",
    "C_eta",
    "D_eta",
    "g_eta",
    "S_L_christoffel",
    "S_L_alt",
    "L",
    "E",
    "S_H",
    "D_H",
    "H_body",
    "H_inertial",
    "f_body",
    "f_inertial",
    "tau_body",
    "tau_inertial",
    "tau_body_integral",
    "tau_inertial_integral",
)

#: The functions of the lean firmware header <name>.h (<name>_f32.h): the body-frame model (Fossen's J, M, C(nu),
#: D(nu), g(eta)), the body vector field and the two tracking laws, plain and with integral action. Every other function of :data:`API` is an
#: analysis function (the inertial-frame quantities of the paper and the identities behind its proofs), emitted
#: into <name>_analysis.h (<name>_analysis_f32.h).
LEAN: frozenset[str] = frozenset(
    {"J", "mass_matrix", "coriolis", "damping", "restoring", "f_body", "tau_body", "tau_inertial", "tau_body_integral", "tau_inertial_integral"}
)

#: Input groups that form a gain struct of the controllers (n x n each, row-major).
GAIN_NAMES: tuple[str, ...] = ("Lambda", "Pi", "Kd", "Ki")

#: The gain structs, by their members in order: the plain laws' <prefix>_gains_t and the integral laws'
#: <prefix>_integral_gains_t (the stem between the prefix and _t).
GAIN_STRUCTS: dict[tuple[str, ...], str] = {("Lambda", "Pi", "Kd"): "gains", ("Lambda", "Pi", "Kd", "Ki"): "integral_gains"}

#: Functions that are defined through the Euler-angle chart (J, J^-1 or T(Theta)): for 6 DOF
#: they fail with the singular-pitch error when |cos theta| is below the threshold.
#: The body-frame quantities that never involve J are exempt.
CHART_FREE: frozenset[str] = frozenset({"mass_matrix", "coriolis", "damping", "restoring", "potential", "H_body"})

#: |cos theta| below which a 6-DOF chart function reports a singular pitch, per precision.
SINGULAR_COS_THRESHOLD: dict[str, float] = {"double": 1e-6, "float": 1e-3}

_ETA = {
    3: "pose in {n}: x, y [m] (North, East), psi [rad] (heading)",
    6: "pose in {n}: x, y, z [m] (North-East-Down), phi, theta, psi [rad] (zyx Euler angles, |theta| < 90 deg)",
}
#: The documentation of a pose eta, per number of DOF.
ETA_DOC = _ETA
_VEL = {3: "[m/s, m/s, rad/s]", 6: "[m/s x3, rad/s x3]"}
_MOM = {3: "[kg m/s, kg m/s, kg m^2/s]", 6: "[kg m/s x3, kg m^2/s x3]"}
_FORCE = {3: "[N, N, N m]", 6: "[N x3, N m x3]"}
_POSE = {3: "[m, m, rad]", 6: "[m x3, rad x3]"}

_INPUT_DOCS: dict[str, str] = {
    "eta": "{eta}",
    "nu": "body velocity nu in {{b}} {vel}",
    "eta_dot": "inertial velocity eta_dot = d eta/dt in {{n}} {vel}",
    "p": "inertial momentum p = M_eta(eta) eta_dot in {{n}} coordinates (eq:Diffeo-body-inertial) {mom}",
    "p_b": "body quasi-momentum p_b = M nu in {{b}} (eq:momentum-body-frame) {mom}",
    "tau": "force and moment tau in {{b}} {force}",
    "eta_d": "desired pose, same units and frame as eta (angles need not be wrapped)",
    "eta_d_dot": "desired velocity d eta_d/dt in {{n}} {vel}",
    "eta_d_ddot": "desired acceleration d^2 eta_d/dt^2 in {{n}} [m/s^2, rad/s^2]",
    "Lambda": "gain Lambda of phi(eta~) = Lambda eta~, eta~ = eta - eta_d in {{n}} [1/s], n x n row-major",
    "Pi": "metric Pi (symmetric positive definite); Pi eta~ is a force in {{n}} coordinates [N/m, N m/rad], n x n row-major",
    "Kd": (
        "damping injection Kd (symmetric positive definite) on the velocity error ({{b}} in tau_body, {{n}} in tau_inertial) "
        "[N s/m, N m s/rad], n x n row-major"
    ),
    "z": (
        "integrator state z in {{n}} {pose}, owned by the caller: z_(k+1) = z_k + dt z_dot_k from z_0 = 0 (docs/integral-action.md)"
    ),
    "Ki": "integral gain Ki (symmetric positive definite); Ki z is a force in {{n}} coordinates [N/m, N m/rad], n x n row-major",
}

#: The units and frame of a tracking law's force.
_TAU_UNITS = "body-frame force and moment tau in {b}; N and N m"

_OUTPUT_DOCS: dict[str, tuple[str, str]] = {
    # name: (what, units and frame)
    "J": ("kinematic transformation J(eta), eta_dot = J nu", "maps {b} velocities to {n} rates; dimensionless"),
    "J_inv": ("closed-form inverse J^-1(eta), nu = J^-1 eta_dot", "maps {n} rates to {b} velocities; dimensionless"),
    "mass_matrix": ("total inertia M = M_RB + M_A (a constant)", "{b}; kg, kg m, kg m^2"),
    "coriolis": ("Coriolis-centripetal matrix C(nu), skew-symmetric", "{b}; C nu is in N and N m"),
    "damping": ("hydrodynamic damping matrix D(nu)", "{b}; D nu is in N and N m"),
    "restoring": ("restoring forces and moments g(eta)", "{b}; N and N m"),
    "potential": ("potential energy P(eta) of gravity and buoyancy", "J (joule)"),
    "M_eta": ("inertial-frame inertia M_eta = J^-T M J^-1", "{n} coordinates eta"),
    "M_eta_dot": ("time derivative of M_eta along eta_dot", "{n} coordinates eta"),
    "C_eta": ("Fossen's inertial Coriolis matrix C_eta(eta, eta_dot)", "{n} coordinates eta"),
    "D_eta": ("inertial damping D_eta = J^-T D(J^-1 eta_dot) J^-1", "{n} coordinates eta"),
    "g_eta": ("inertial restoring vector J^-T g = dP/deta", "{n} coordinates eta; N and N m per rad"),
    "S_L_christoffel": ("skew matrix from the Christoffel symbols of M_eta", "{n} coordinates eta"),
    "S_L_alt": ("alternative skew matrix printed after eq:SlLagrangian", "{n} coordinates eta"),
    "L": ("interconnection-dissipation block L(eta, p) of the inertial pH model", "{n} coordinates eta"),
    "E": ("E = C_eta - M_eta_dot at eta_dot = M_eta^-1 p (docs/errata.md E1)", "{n} coordinates eta"),
    "S_H": ("skew matrix S^H = E + M_eta_dot/2 (docs/errata.md E1)", "{n} coordinates eta"),
    "D_H": ("D^H = D_eta(eta, M_eta^-1 p)", "{n} coordinates eta"),
    "H_body": ("Hamiltonian H = p_b^T M^-1 p_b / 2 + P(eta)", "J (joule)"),
    "H_inertial": ("Hamiltonian H = p^T M_eta^-1 p / 2 + P(eta)", "J (joule)"),
    "f_body": ("vector field [eta_dot; p_b_dot] of the body pH model", "eta_dot in {n} (m/s, rad/s), p_b_dot in {b} (N, N m)"),
    "f_inertial": ("vector field [eta_dot; p_dot] of the inertial pH model", "eta_dot and p_dot in {n} coordinates"),
    "tau_body": ("body-frame tracking law (Proposition 3, corrected: docs/errata.md E2)", _TAU_UNITS),
    "tau_inertial": (
        "inertial-frame tracking law (Proposition 4, corrected: docs/errata.md E3), returned as tau = J^T tau_eta",
        _TAU_UNITS,
    ),
    "tau_body_integral": (
        "body-frame tracking law with integral action, tau = tau_body - J^T Ki z, and the integrator rate (docs/integral-action.md)",
        "tau in {b} (N, N m); z_dot in {n} (m/s, rad/s)",
    ),
    "tau_inertial_integral": (
        "inertial-frame tracking law with integral action, tau = J^T (tau_eta - Ki z), and the integrator rate (docs/integral-action.md)",
        "tau in {b} (N, N m); z_dot in {n} (m/s, rad/s)",
    ),
}

_Z_DOT_UNITS = "integrator rate z_dot = J(eta) nu - eta_d_dot + Lambda eta~ in {n}; m/s and rad/s"
#: Functions with more than one output: (name, rows, units) each, in the order of the stacked model output.
_MULTI_OUTPUTS: dict[str, tuple[tuple[str, str], ...]] = {
    "tau_body_integral": (("tau", _TAU_UNITS), ("z_dot", _Z_DOT_UNITS)),
    "tau_inertial_integral": (("tau", _TAU_UNITS), ("z_dot", _Z_DOT_UNITS)),
}


@dataclass(frozen=True)
class InputSpec:
    """One argument: ``symbols`` in row-major order, ``shape`` (n,) or (n, n)."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    shape: tuple[int, ...]
    doc: str

    @property
    def size(self) -> int:
        return len(self.symbols)

    @property
    def is_gain(self) -> bool:
        return self.name in GAIN_NAMES


@dataclass(frozen=True)
class OutputSpec:
    """One output array: its parameter name, ``shape`` (() scalar, (k,) vector, (k, k) matrix), the flat
    ``offset`` of its first entry in the function's stacked output, and its units and frame."""

    name: str
    shape: tuple[int, ...]
    offset: int
    units: str

    @property
    def size(self) -> int:
        out = 1
        for d in self.shape:
            out *= d
        return out


@dataclass(frozen=True)
class FunctionSpec:
    """A generated function: the model function plus everything the backends print about it.

    ``shape`` is that of the model function's output; ``outputs`` splits it, row-major, into the arrays the
    generated function returns (one for most functions, named ``out``, or ``tau`` for a tracking law).
    """

    name: str
    function: Function
    inputs: tuple[InputSpec, ...]
    shape: tuple[int, ...]  # () scalar, (k,) vector, (k, k) matrix
    equation: str
    doc: str
    what: str
    units: str
    chart: bool  # uses the Euler-angle chart: singular-pitch check (6 DOF only)
    lean: bool  # part of the lean firmware API (:data:`LEAN`), else an analysis function
    outputs: tuple[OutputSpec, ...] = ()

    @property
    def size(self) -> int:
        out = 1
        for d in self.shape:
            out *= d
        return out

    @property
    def output_sizes(self) -> tuple[int, ...]:
        """The size of each output array, in order (their sum is :attr:`size`)."""
        return tuple(o.size for o in self.outputs)

    @property
    def has_gains(self) -> bool:
        return any(i.is_gain for i in self.inputs)

    @property
    def vector_inputs(self) -> tuple[InputSpec, ...]:
        return tuple(i for i in self.inputs if not i.is_gain)

    @property
    def gain_inputs(self) -> tuple[InputSpec, ...]:
        return tuple(i for i in self.inputs if i.is_gain)

    @property
    def gain_struct(self) -> str:
        """The stem of the gain struct (:data:`GAIN_STRUCTS`): "gains" or "integral_gains"; "" without gains."""
        if not self.has_gains:
            return ""
        members = tuple(i.name for i in self.gain_inputs)
        if members not in GAIN_STRUCTS:
            raise ValueError(f"{self.name}: no gain struct holds {members}")
        return GAIN_STRUCTS[members]


def _shape(out: sp.Matrix) -> tuple[int, ...]:
    rows, cols = out.shape
    if rows == 1 and cols == 1:
        return ()
    if cols == 1:
        return (rows,)
    return (rows, cols)


def _uses_chart_singularity(fn: Function) -> bool:
    """True when an expression of ``fn`` is singular at cos(theta) = 0 (tan, or a negative power of cos)."""
    exprs = [e for _, ex in fn.steps for e in ex] + list(fn.output)
    for e in exprs:
        if e.has(sp.tan):
            return True
        for pw in e.atoms(sp.Pow):
            if pw.exp.is_negative and pw.base.has(sp.cos):
                return True
    return False


def _outputs(name: str, shape: tuple[int, ...], units: str) -> tuple[OutputSpec, ...]:
    """The output arrays of ``name``: the stacked output split into equal columns (:data:`_MULTI_OUTPUTS`), or one."""
    if name not in _MULTI_OUTPUTS:
        return (OutputSpec("tau" if name.startswith("tau_") else "out", shape, 0, units),)
    parts = _MULTI_OUTPUTS[name]
    if len(shape) != 1 or shape[0] % len(parts):
        raise ValueError(f"{name}: output of shape {shape} does not split into {len(parts)} vectors")
    rows = shape[0] // len(parts)
    return tuple(OutputSpec(out, (rows,), k * rows, doc) for k, (out, doc) in enumerate(parts))


def function_specs(model: Model) -> list[FunctionSpec]:
    """The specs of :data:`API` for ``model``, in API order."""
    n = model.dof
    fmt = {"eta": _ETA[n], "vel": _VEL[n], "mom": _MOM[n], "force": _FORCE[n], "pose": _POSE[n]}
    if not LEAN <= set(API):
        raise ValueError(f"LEAN names functions outside the API: {sorted(LEAN - set(API))}")
    specs = []
    for name in API:
        fn = model.functions[name]
        inputs = []
        for arg, syms in fn.inputs:
            size = len(syms)
            shape = (n, n) if arg in GAIN_NAMES else (size,)
            if arg in GAIN_NAMES and size != n * n:
                raise ValueError(f"{name}: gain {arg} has {size} symbols, expected {n * n}")
            inputs.append(InputSpec(arg, tuple(syms), shape, _INPUT_DOCS[arg].format(**fmt)))
        chart = n == 6 and name not in CHART_FREE
        if n == 6 and not chart and _uses_chart_singularity(fn):
            raise ValueError(f"{name} is singular at cos(theta) = 0 but is listed as chart-free")
        what, units = _OUTPUT_DOCS[name]
        shape = _shape(fn.output)
        specs.append(FunctionSpec(name, fn, tuple(inputs), shape, fn.equation, fn.doc, what, units, chart, name in LEAN, _outputs(name, shape, units)))
    return specs
