"""The new-vessel workflow: template, importers (round trip of a shipped craft), check."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp
from marine_ph.codegen.importers import from_coefficients, from_uuv_params, template, to_uuv_params
from marine_ph.derivations import load_vessel

from .conftest import ROOT
from .test_bad_vessels import run_cli

# uuv_simulator, uuv_control/uuv_trajectory_control/config/models/rexrov/params.yaml (master branch of 2020-06-15):
# the controllers' rounded diagonal RexROV model, in the importer's input format.
UUV_PARAMS = """\
mass: 1862.87
model: rexrov
inertial: {ixx: 525.39, iyy: 794.2, izz: 691.23, ixy: 1.44, ixz: 33.41, iyz: 2.6}
cog: [0, 0, 0]
cob: [0, 0, 0.3]
volume: 1.83826
Ma:
- [700, 0, 0, 0, 0, 0]
- [0, 1200, 0, 0, 0, 0]
- [0, 0, 3500, 0, 0, 0]
- [0, 0, 0, 500, 0, 0]
- [0, 0, 0, 0, 800, 0]
- [0, 0, 0, 0, 0, 200]
linear_damping: [-70, -70, -700, -200, -300, -100]
quad_damping: [-700, -900, -1800, -600, -700, -500]
density: 1028.0
"""


def _num(m: sp.Matrix) -> np.ndarray:
    return np.array(m.tolist(), dtype=float)


def _damping_at(v, nu: np.ndarray) -> np.ndarray:  # noqa: ANN001
    return np.array(v.D.xreplace(dict(zip(v.nu, nu))).tolist(), dtype=float)


def test_uuv_round_trip_of_a_shipped_craft(tmp_path: Path) -> None:
    shipped = load_vessel(ROOT / "vessels" / "rexrov.yaml")
    params = tmp_path / "params.yaml"
    params.write_text(to_uuv_params(shipped))
    text, notes = from_uuv_params(str(params))
    out = tmp_path / "rexrov_again.yaml"
    out.write_text(text)
    again = load_vessel(out)
    assert np.allclose(_num(again.M), _num(shipped.M), rtol=1e-12, atol=1e-9)
    for nu in np.random.default_rng(1).uniform(-2, 2, size=(5, 6)):
        assert np.allclose(_damping_at(again, nu), _damping_at(shipped, nu), rtol=1e-12, atol=1e-9)
    assert abs(float(again.restoring.B - shipped.restoring.B)) < 1e-6
    assert abs(float(again.restoring.W - shipped.restoring.W)) < 0.01  # the shipped W = m g is rounded to 0.01 N
    assert again.restoring.r_b == shipped.restoring.r_b
    assert any("FLU" in n for n in notes)


def test_uuv_import_of_uuv_simulator_params(tmp_path: Path) -> None:
    src = tmp_path / "params.yaml"
    src.write_text(UUV_PARAMS)
    proc = run_cli("import-uuv", str(src), "--name", "rexrov_ctrl", "--dir", str(tmp_path), cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "assumptions" in proc.stdout and "FLU" in proc.stdout
    v = load_vessel(tmp_path / "rexrov_ctrl.yaml")
    M = _num(v.M)
    assert np.isclose(M[0, 0], 1862.87 + 700) and np.isclose(M[5, 5], 691.23 + 200)
    I_frd = np.array([[525.39, -1.44, -33.41], [-1.44, 794.2, 2.6], [-33.41, 2.6, 691.23]])  # ixy, ixz change sign FLU -> FRD
    assert np.allclose(M[3:, 3:], I_frd + np.diag([500, 800, 200]))
    assert np.allclose(_damping_at(v, np.zeros(6)), np.diag([70, 70, 700, 200, 300, 100]))
    assert v.restoring.r_b[2] == sp.Rational("-0.3")


def test_import_refuses_an_invalid_craft_and_writes_nothing(tmp_path: Path) -> None:
    src = tmp_path / "params.yaml"
    src.write_text(UUV_PARAMS.replace("linear_damping: [-70,", "linear_damping: [70,"))
    proc = run_cli("import-uuv", str(src), "--name", "bad", "--dir", str(tmp_path), cwd=tmp_path)
    assert proc.returncode == 2 and "the imported craft is invalid" in proc.stderr and "anti-damped" in proc.stderr
    assert not (tmp_path / "bad.yaml").exists()


def test_coefficient_list_import(tmp_path: Path) -> None:
    src = tmp_path / "coefs.yaml"
    src.write_text(
        "dof: 3\nsource: 'test fixture'\nm: 23.8\nIz: 1.76\nxg: 0.046\nX_udot: -2.0\nY_vdot: -10.0\nN_rdot: -1.0\n"
        "X_u: -0.7225\nX_uu: -1.3274\nX_uuu: -5.8664\nY_v: -0.8612\nY_vv: -36.2823\nY_rv: -0.805\nN_r: -1.9\n"
        "operating_envelope: {speed: 1.0, rate: 1.0}\n"
    )
    text, _ = from_coefficients(str(src))
    out = tmp_path / "ship.yaml"
    out.write_text(text)
    v = load_vessel(out)
    u, vv, r = v.nu
    D = v.D
    assert sp.simplify(D[0, 0] - (sp.Rational("0.7225") + sp.Rational("1.3274") * sp.Abs(u) + sp.Rational("5.8664") * u**2)) == 0
    assert sp.simplify(D[1, 1] - (sp.Rational("0.8612") + sp.Rational("36.2823") * sp.Abs(vv) + sp.Rational("0.805") * sp.Abs(r))) == 0
    M = _num(v.M)
    assert np.allclose(M, [[25.8, 0, 0], [0, 33.8, 23.8 * 0.046], [0, 23.8 * 0.046, 1.76 + 23.8 * 0.046**2 + 1.0]])


def test_new_vessel_template(tmp_path: Path) -> None:
    for dof in (3, 6):
        proc = run_cli("new-vessel", f"craft{dof}", "--dof", str(dof), "--dir", str(tmp_path), cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        text = (tmp_path / f"craft{dof}.yaml").read_text()
        assert text == template(f"craft{dof}", dof)
        # the template is valid once its placeholders are filled
        filled = text.replace("REPLACE-ME one line about the craft", "a test craft").replace("REPLACE-ME publication", "fixture")
        filled = filled.replace("REPLACE-ME what you converted", "nothing").replace("REPLACE-ME", "1.5")
        (tmp_path / f"filled{dof}.yaml").write_text(filled)
        proc = run_cli("check", str(tmp_path / f"filled{dof}.yaml"), cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        assert "certified rate" in proc.stdout
    again = run_cli("new-vessel", "craft3", "--dof", "3", "--dir", str(tmp_path), cwd=tmp_path)
    assert again.returncode == 2 and "already exists" in again.stderr
    escape = run_cli("new-vessel", "../x", "--dof", "3", "--dir", str(tmp_path), cwd=tmp_path)
    assert escape.returncode == 2 and len(escape.stderr.strip().splitlines()) == 1
    assert not (tmp_path.parent / "x.yaml").exists()


def test_unfilled_template_names_the_placeholder(tmp_path: Path) -> None:
    run_cli("new-vessel", "craft", "--dof", "6", "--dir", str(tmp_path), cwd=tmp_path)
    proc = run_cli("check", str(tmp_path / "craft.yaml"), cwd=tmp_path)
    assert proc.returncode == 2 and "REPLACE-ME" in proc.stderr and "inertia.rigid_body.mass" in proc.stderr
