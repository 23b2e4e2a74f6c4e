"""Damping that is not dissipative in a narrow patch of the envelope: found by branch and bound, checked exactly, refused.

Each craft below has sym D(nu) positive definite at nu = 0, at the 200 seeded samples and at the 5-level envelope grid
(the sampled checks of derivations/vessel_physics.py pass), and negative in a patch of the envelope a few thousandths
wide. The interval branch and bound of derivations/bounds.py finds a point of the patch, the point is checked in
rational arithmetic, and the file is refused as bad input (exit status 2, one line, nothing written).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from marine_ph.codegen.cli import main
from marine_ph.derivations import VesselError, bounds, load_vessel, vessel, vessel_physics
from marine_ph.derivations.vessel_schema import Checker

from .conftest import VESSEL_FILES
from .test_bad_vessels import GOOD, GOOD6, run_cli

InPatch = Callable[[Sequence[float]], bool]
Q6 = "  quadratic: [50, 60, 70, 2, 2, 2]\n"


def _expressions6(entries: dict[tuple[int, int], str]) -> str:
    rows = [["0"] * 6 for _ in range(6)]
    for (i, j), text in entries.items():
        rows[i][j] = f'"{text}"'
    return "  expressions: [" + ", ".join("[" + ", ".join(r) + "]" for r in rows) + "]\n"


# (case id, file text, key named, the patch: a predicate on nu)
PATCHES = [
    (
        # surge, reversing only: D_uu = 100 (u + 3.1)^2 - 1e-4 < 0 for |u + 3.1| < 1e-3
        "surge_reversing",
        GOOD.replace('"95 + 268*abs(v)"', '"960.9999 + 620*u + 100*u**2"'),
        "damping.expressions[0][0]",
        lambda nu: abs(nu[0] + 3.1) < 1e-3,
    ),
    (
        # sway-yaw coupling: sym D_vr = (1449.86 |r| - 1035.61 r^2) / 2 outweighs (613 + 164 |u|) 105 for
        # |r| within about 7e-3 of 0.7 rad/s and |u| < 8e-4 m/s
        "sway_yaw_coupling",
        GOOD.replace("damping:\n", "damping:\n  quadratic: [[0, 0, 0], [0, 0, 1449.86], [0, 0, 0]]\n  cubic: [[0, 0, 0], [0, 0, -1035.61], [0, 0, 0]]\n")
        + "operating_envelope: {speed: 5, rate: 1}\n",
        "damping.quadratic[1][2]",
        lambda nu: abs(abs(nu[2]) - 0.7) < 1e-2 and abs(nu[0]) < 1e-3,
    ),
    (
        # heave, with roll: D_ww = 100 (|w| - 0.8)^2 + 30 (|p| - 0.9)^2 - 1e-3 (with linear 12 and quadratic 70 |w|)
        "heave_with_roll",
        GOOD6.replace(Q6, Q6 + _expressions6({(2, 2): "76.299 - 230*abs(w) + 100*w**2 - 54*abs(p) + 30*p**2"})),
        "damping.expressions[2][2]",
        lambda nu: abs(abs(nu[2]) - 0.8) < 4e-3 and abs(abs(nu[3]) - 0.9) < 6e-3,
    ),
    (
        # roll-sway coupling: D_pv = 25.0794 |p| - 14.8555 p^2 outweighs (11 + 60 |v|)(1 + 2 |p|) near |p| = 0.7, v = 0
        "roll_sway_coupling",
        GOOD6.replace(Q6, Q6 + _expressions6({(3, 1): "25.0794*abs(p) - 14.8555*p**2"})) + "operating_envelope: {speed: 5, rate: 1}\n",
        "damping.expressions[3][1]",
        lambda nu: abs(abs(nu[3]) - 0.7) < 4e-3 and abs(nu[1]) < 1e-5,
    ),
    (
        # pitch, nose-up only: D_qq = 10 (q - 1.3)^2 - 1e-4 (with linear 1 and quadratic 2 |q|)
        "pitch_nose_up",
        GOOD6.replace(Q6, Q6 + _expressions6({(4, 4): "15.8999 - 26*q + 10*q**2 - 2*abs(q)"})),
        "damping.expressions[4][4]",
        lambda nu: abs(nu[4] - 1.3) < 4e-3,
    ),
]
IDS = [p[0] for p in PATCHES]
POINT = re.compile(r"not positive semi-definite at nu = \(([^)]*)\)")


def _write(tmp_path: Path, text: str) -> Path:
    f = tmp_path / "craft.yaml"
    f.write_text(text)
    return f


def _damping_of(path: Path, monkeypatch: pytest.MonkeyPatch) -> vessel.Vessel:
    """The craft as loaded with every check but the search between the samples."""
    with monkeypatch.context() as mp:
        mp.setattr(vessel, "check_damping_envelope", lambda *args: None)
        return load_vessel(path)


def _named_point(line: str, dof: int) -> tuple[float, ...]:
    """The velocity of the message, its components by name and with units."""
    match = POINT.search(line)
    assert match, line
    names = ("u", "v", "r") if dof == 3 else ("u", "v", "w", "p", "q", "r")
    parts = match.group(1).split(", ")
    assert [p.split(" = ")[0] for p in parts] == list(names), line
    for name, part in zip(names, parts):
        assert part.endswith(" rad/s" if name in "pqr" else " m/s"), part
    return tuple(float(p.split(" = ")[1].split(" ")[0]) for p in parts)


@pytest.mark.parametrize(("case", "text", "key", "in_patch"), PATCHES, ids=IDS)
def test_a_narrow_patch_is_refused_by_generate_and_check(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch, case: str, text: str, key: str, in_patch: InPatch
) -> None:
    f = _write(tmp_path, text)
    for argv in (["generate", str(f), "--out", str(tmp_path / "generated"), "--docs", str(tmp_path / "docs"), "--jobs", "1"], ["check", str(f)]):
        assert main(argv) == 2, argv
        out, err = capsys.readouterr()
        lines = err.strip().splitlines()
        assert len(lines) == 1 and out == "", (out, err)
        line = lines[0]
        assert line.startswith(f"error: {f}: {key}: symmetric part of D(nu) is not positive semi-definite at nu = ("), line
        assert "dissipative: false" in line
        assert sorted(p.name for p in tmp_path.iterdir()) == ["craft.yaml"], "output written"
    # the point named is in the envelope, in the patch, and there sym D is not positive semi-definite in exact arithmetic
    v = _damping_of(f, monkeypatch)
    point = _named_point(line, v.dof)
    lower, upper = bounds.envelope_box(v.dof, v.envelope)
    assert all(lo <= x <= hi for lo, x, hi in zip(lower, point, upper)) and in_patch(point), point
    assert vessel_physics.witness_at(v.D, v.nu, point) is not None


@pytest.mark.parametrize(("case", "text", "key", "in_patch"), PATCHES, ids=IDS)
def test_the_sampled_checks_miss_the_patch(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, case: str, text: str, key: str, in_patch: InPatch) -> None:
    """Without the search the file loads: sym D is positive definite at nu = 0, every seeded sample and every grid point."""
    v = _damping_of(_write(tmp_path, text), monkeypatch)
    chk = Checker("craft.yaml")
    worst = min(np.linalg.eigvalsh((D + D.T) / 2)[0] for _, D in vessel_physics.damping_samples(chk, v.D, v.nu, v.envelope, grid=True))
    assert worst > 0, worst
    points = np.vstack([vessel_physics.velocity_samples(v.dof, vessel_physics.DAMPING_SAMPLES, v.envelope), vessel_physics.envelope_grid(v.dof, v.envelope)])
    assert not any(in_patch(p) for p in points)


@pytest.mark.parametrize(("wide", "words"), [(("960.9999", "960.5"), "not positive definite at nu = ["), (("76.299", "70.3"), "not positive definite at nu = [")])
def test_a_wide_patch_is_what_the_samples_catch(tmp_path: Path, wide: tuple[str, str], words: str) -> None:
    """The planted defect of the test above: the same dips made wide (surge: |u + 3.1| < 0.07; heave) are refused by
    the sampled check itself, before any search."""
    text = next(t for c, t, _, _ in PATCHES if wide[0] in t).replace(*wide)
    with pytest.raises(VesselError, match=re.escape(words)) as err:
        load_vessel(_write(tmp_path, text))
    assert err.value.key == "damping"


@pytest.mark.parametrize(("case", "text", "key", "in_patch"), PATCHES, ids=IDS)
def test_without_the_exact_check_nothing_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, case: str, text: str, key: str, in_patch: InPatch) -> None:
    """The planted defect: an exact check that always says "positive semi-definite" refuses nothing; the refusal
    rests on the exact check, not on the floating-point evaluation of the search."""
    monkeypatch.setattr(vessel_physics, "negative_direction", lambda A: None)
    load_vessel(_write(tmp_path, text))


def test_a_witness_moved_out_of_the_patch_is_not_accepted(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The refusal checks the point it names: a search that claims a confirmed witness at a point where sym D is
    positive definite (the surge dip's witness moved by 0.01 m/s) refuses nothing; at the true witness it refuses."""
    f = _write(tmp_path, PATCHES[0][1])
    v = _damping_of(f, monkeypatch)
    found = vessel_physics.find_negative_damping(v.D, v.nu, v.envelope)
    assert found is not None and PATCHES[0][3](found.point)
    for shift, refused in ((0.01, False), (0.0, True)):
        moved = (found.point[0] + shift, *found.point[1:])
        claim = bounds.Proof(False, "interval branch and bound", "planted", 1, 0.0, moved, "point", True)
        monkeypatch.setattr(vessel_physics, "prove_psd", lambda *args, claim=claim, **kw: claim)
        if refused:
            with pytest.raises(VesselError, match="damping.expressions"):
                load_vessel(f)
        else:
            assert vessel_physics.witness_at(v.D, v.nu, moved) is None
            load_vessel(f)


def test_the_flag_accepts_a_patch_the_samples_miss(tmp_path: Path) -> None:
    """The refusal's advice works: with damping.dissipative: false the file loads, and the flag is not refused as
    unneeded (the samples alone find sym D positive definite everywhere; the search finds the patch)."""
    text = PATCHES[0][1].replace("damping:\n", "damping:\n  dissipative: false\n")
    v = load_vessel(_write(tmp_path, text))
    assert not v.dissipative


def test_a_file_without_a_patch_is_searched_and_accepted(tmp_path: Path) -> None:
    """Coupled damping (no symbolic shortcut) that is positive definite over the envelope: the search proves it."""
    text = GOOD.replace("damping:\n", "damping:\n  quadratic: [[0, 0, 0], [0, 0, 100], [0, 0, 0]]\n")
    v = load_vessel(_write(tmp_path, text))
    S = (v.D + v.D.T) / 2
    lower, upper = bounds.envelope_box(3, v.envelope)
    proof = bounds.prove_psd(S, list(v.nu), lower, upper, "envelope", vessel_physics.SEARCH_BUDGET, confirm=lambda p: True)
    assert proof.proved and proof.counterexample is None


INCONCLUSIVE = GOOD.replace('"613 + 164*abs(u)"', '"164*abs(u) + 10*abs(v)"').replace(
    "damping:\n", "damping:\n  semidefinite_at_rest: true\n  quadratic: [[0, 0, 0], [3, 0, 0], [0, 0, 0]]\n"
)


def test_an_inconclusive_search_refuses_nothing_and_the_rate_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """sym D(nu) >= 0 holds but is singular on the line u = v = 0, where no sub-box is ever proved: the search ends
    undecided (sub-boxes at its resolution) without a failing point, the file is accepted, and `check` says plainly
    that the certificate's damping bound is not proved either."""
    f = _write(tmp_path, INCONCLUSIVE)
    v = load_vessel(f)
    S = (v.D + v.D.T) / 2
    lower, upper = bounds.envelope_box(3, v.envelope)
    confirm = lambda p: vessel_physics.witness_at(v.D, v.nu, p) is not None  # noqa: E731
    proof = bounds.prove_psd(S, list(v.nu), lower, upper, "envelope", vessel_physics.SEARCH_BUDGET, confirm=confirm)
    assert not proof.proved and proof.counterexample is None and proof.boxes < vessel_physics.SEARCH_BUDGET
    assert main(["check", str(f)]) == 0
    out = capsys.readouterr().out
    assert "NOT proved over the envelope" in out and "beta = 0 1/s" in out


def test_the_shipped_craft_need_no_search(monkeypatch: pytest.MonkeyPatch) -> None:
    """Diagonal non-negative damping terms over a positive semi-definite sym D(0): no point can fail, and the load
    does not search (the search would raise here)."""

    def no_search(*args: object, **kw: object) -> bounds.Proof:
        raise AssertionError("searched")

    monkeypatch.setattr(vessel_physics, "prove_psd", no_search)
    loaded = [load_vessel(f) for f in VESSEL_FILES]
    assert sum(v.dissipative for v in loaded) >= 5


def test_a_refusal_beyond_2x2_names_the_coupling_and_the_direction() -> None:
    """All 1x1 and 2x2 minors positive, the 3x3 one negative: the message gives x with x^T sym D x < 0."""
    nu = sp.Matrix(sp.symbols("u v r", real=True))
    third = sp.Rational(-3, 5)
    linear = sp.Matrix([[1, third, third], [third, 1, third], [third, third, 1]])
    with pytest.raises(VesselError) as err:
        vessel_physics.check_damping_envelope(Checker("craft.yaml"), {"damping.linear": linear}, nu, (5.0, 2.0))
    assert err.value.key.startswith("damping.linear[") and err.value.key != "damping.linear[0][0]"
    assert re.search(r"x\^T sym D\(nu\) x = -[0-9.e-]+ < 0 for x = \[", err.value.problem), err.value.problem


def _psd_by_minors(A: sp.Matrix) -> bool:
    from itertools import combinations

    n = A.rows
    return all(A.extract(list(c), list(c)).det() >= 0 for k in range(1, n + 1) for c in combinations(range(n), k))


def test_negative_direction_decides_exactly() -> None:
    """Against the principal-minor test, on random rational matrices near the boundary of the cone."""
    rng = np.random.default_rng(4)
    for _ in range(300):
        n = int(rng.integers(1, 5))
        B = sp.Matrix(n, int(rng.integers(1, n + 1)), lambda i, j: sp.Integer(int(rng.integers(-3, 4))))
        A = B * B.T
        i, j = (int(k) for k in rng.integers(0, n, 2))
        bump = sp.Rational(int(rng.integers(-2, 3)), int(rng.integers(1, 6)))
        A[i, j] += bump
        if i != j:
            A[j, i] += bump
        x = bounds.negative_direction(A)
        assert (x is None) == _psd_by_minors(A), A
        if x is not None:
            assert (x.T * A * x)[0] < 0


def test_negative_direction_sees_below_double_resolution() -> None:
    """[[1, 1], [1, 1 + 2^-60]] is positive definite and 1 - 2^-60 in its corner makes it indefinite: both entries
    round to 1 in double precision, the exact test tells them apart."""
    tiny = sp.Rational(1, 2**60)
    assert bounds.negative_direction(sp.Matrix([[1, 1], [1, 1 + tiny]])) is None
    x = bounds.negative_direction(sp.Matrix([[1, 1], [1, 1 - tiny]]))
    assert x is not None and (x.T * sp.Matrix([[1, 1], [1, 1 - tiny]]) * x)[0] < 0
    assert bounds.negative_direction(sp.Matrix([[0, 1], [1, 0]])) is not None
    assert bounds.negative_direction(sp.zeros(3, 3)) is None


def test_exact_at_uses_the_exact_values_of_the_doubles() -> None:
    u = sp.Symbol("u", real=True)
    A = sp.Matrix([[sp.Float(0.1) * u - sp.Rational(1, 100)]])
    B = bounds.exact_at(A, [u], [0.1])
    assert B[0, 0] == sp.Rational(0.1) ** 2 - sp.Rational(1, 100) and B[0, 0] != 0
    assert bounds.exact_at(sp.Matrix([[sp.sqrt(sp.Abs(u))]]), [u], [2.0]) is None


def test_the_first_patch_also_refuses_through_the_command_line(tmp_path: Path) -> None:
    """The same refusal from a separate process (python -m marine_ph.codegen), as the bad-file catalog runs it."""
    f = _write(tmp_path, PATCHES[1][1])
    proc = run_cli("generate", str(f), "--out", str(tmp_path / "generated"), "--docs", str(tmp_path / "docs"), cwd=tmp_path)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert f"{f}: damping.quadratic[1][2]: symmetric part of D(nu) is not positive semi-definite at nu = (" in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["craft.yaml"]
