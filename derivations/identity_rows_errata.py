"""The errata rows: forms that the paper prints, evaluated to show that they fail.

Each row reproduces one printed statement (docs/errata.md E1 to E5) and measures how
far it misses; an erratum stands when the error exceeds ``ERRATA_MIN_ERROR``.
"""

from __future__ import annotations

from . import reproducible as rp
from .identity_registry import Erratum
from .identity_residuals import matvec, rel
from .identity_rows_control import blocks
from .identity_samples import Samples, control_samples
from .model import Model

#: The printed forms, in the order of docs/errata.md.
ROWS: list[Erratum] = [
    Erratum(
        "E1",
        "Proposition 2 as printed, E = S^H - M_eta_dot/2 with S^H = J^-T C J^-1 + [(dJ^-T/deta J^T p)^T - dJ^-T/deta J^T p]/2, "
        "reproduces the vector field of eq. pH-inertial",
        lambda m, s: (
            rel(s.eval("f_alternative_printed", s.eta, s.p, s.tau)[:, :, 0], s.eval("f_inertial", s.eta, s.p, s.tau)[:, :, 0]),
            "",
        ),
    ),
    Erratum(
        "E2",
        "Proposition 3 as printed, p_r^b = M (eta_d_dot - Lambda eta~), gives the error dynamics eta~_dot = -Lambda eta~ + J M^-1 sigma",
        lambda m, s: _printed_reference_error(m, s, "body"),
    ),
    Erratum(
        "E3",
        "Proposition 4 as printed, p_r = M (eta_d_dot - Lambda eta~), gives eta~_dot = -Lambda eta~ + M_eta^-1 sigma",
        lambda m, s: _printed_reference_error(m, s, "inertial"),
    ),
    Erratum(
        "E4",
        "Proposition 3 item 2 as printed, Xi^b = [[0, I], [-I, -S^b]], Upsilon^b = diag(Lambda Pi^-1, D + Kd): Jacobian = (Xi - Upsilon) Pi",
        lambda m, s: _printed_structure_error(m, s, "body"),
    ),
    Erratum(
        "E5",
        "Proposition 4 item 2 as printed, Upsilon = diag(Lambda Pi^-1, D^H + Kd): Jacobian = (Xi - Upsilon) Pi",
        lambda m, s: _printed_structure_error(m, s, "inertial"),
    ),
]


def _printed_reference_error(m: Model, s: Samples, frame: str) -> tuple[float, str]:
    """Residual of the claimed error dynamics when p_r uses the body M in place of M J^-1 (body) or M_eta (inertial)."""
    c = control_samples(s)
    Lam = m.vessel.gains.Lambda
    e = c.eta_v - c.eta_d  # any virtual configuration; here with the actual velocity
    v_ref = c.eta_d_dot - rp.matmul(e, Lam.T)
    eta_dot = s.eta_dot
    e_dot = eta_dot - c.eta_d_dot
    sigma = (s.p_b if frame == "body" else s.p) - rp.matmul(v_ref, s.M.T)
    if frame == "body":
        claimed = -rp.matmul(e, Lam.T) + matvec(s.J, rp.solve(s.M, sigma[..., None])[..., 0])
    else:
        claimed = -rp.matmul(e, Lam.T) + matvec(c.params["inertial"]["M_eta_inv"], sigma)
    return rel(e_dot, claimed), ""


def _printed_structure_error(m: Model, s: Samples, frame: str) -> tuple[float, str]:
    A, _, _, _ = blocks(m, s, frame)
    _, Xi, Ups, Pm = blocks(m, s, frame, printed=True)
    return rel(A, rp.matmul(Xi - Ups, Pm)), ""
