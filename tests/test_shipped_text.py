"""Shipped text reads as a product: no paths of a build machine, no working notes, no task references,
no look-up ids and no commit hashes in the vessel files, the documentation, the generated code, the
templates and the toolchain's source.

The scanner is a list of regular expressions (RULES). Each rule has a planted defect below that it must
flag, and a clean text full of look-alikes (the identity matrix I, I_z, Ixx, temporary files in code,
"a known issue") must pass, so the scan can fail and does not fire on legitimate text.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

#: (rule name, pattern). Case-sensitive unless the pattern says otherwise.
RULES: tuple[tuple[str, re.Pattern[str]], ...] = tuple(
    (name, re.compile(pattern))
    for name, pattern in (
        # absolute paths of a build machine (a relative path such as docs/work/x or a URL does not match)
        ("machine path", r"(?<![\w.~-])/(?:work|root)/"),
        ("machine path", r"(?<![\w.~-])/(?:home|Users|mnt)/[A-Za-z_][\w.-]*"),
        ("machine path", r"(?<![\w.~-])/tmp/\w"),
        ("machine path", r"\b[A-Za-z]:\\+Users\\+"),
        # first-person working notes (prose only: "M + I", "I_z" or "Ixx" do not match)
        (
            "first person",
            r"\bI (?:could|couldn't|chose|did|used|use|think|believe|tried|found|have|had|am|was|will|would|"
            r"follow|kept|picked|decided|read|ran|checked|looked|wanted|need|needed|guess|assume|assumed|added|"
            r"removed|changed|noticed|went|got|made|wrote|saw|cannot)\b",
        ),
        ("first person", r"\bI'(?:m|ve|d|ll)\b"),
        ("first person", r"\b[Ww]e (?:tried|chose|could|couldn't|did|found|had|decided|noticed|were unable|use|used|follow|kept|picked)\b"),
        ("first person", r"\b[Oo]ur (?:own )?choice\b"),
        ("first person", r"\b(?:[Oo]ur|[Ww]e|[Mm]y)\b"),
        # markers of unfinished work
        ("work marker", r"\b(?:TODO|FIXME|XXX)\b"),
        # references to tasks, issues and the instructions the work was done under
        ("task reference", r"(?i:\b(?:issue|task|ticket)s? ?#?\d{1,3}\b)"),
        ("task reference", r"(?i:\b(?:this|that|the [\w-]+) (?:issue|task|ticket) (?:requires|asks|wants)\b)"),
        ("task reference", r"(?i:\bfor this (?:issue|task|ticket)\b)"),
        ("task reference", r"(?i:\bthe brief\b)"),
        ("task reference", r"(?i:\bcomes later\b)"),
        # look-up ids of a search tool, and accounts of how the look-up went
        ("look-up id", r"(?i:\blook-?up ids?\b)"),
        ("look-up id", r"(?i:\bids? \d{6,})"),
        ("look-up id", r"\bfind_string\b"),
        ("process account", r"(?i:\bcould ?not (?:be )?read\b)"),
        ("process account", r"(?i:\b(?:was|were) not read\b)"),
        ("process account", r"(?i:\b(?:first|second|third) helper\b)"),
        ("process account", r"\bhelper_out\b"),
        # commit hashes (a cited repository is named with its file, and dated where a version matters)
        ("commit hash", r"\b[0-9a-f]{40}\b"),
    )
)

#: Stricter rules for the vessel files, whose comments and source text are prose throughout: "ours" and "me"
#: (elsewhere "ours" labels a benchmark column), and a capital I followed by a word (a maths "I" is followed by an
#: operator, a comma or a connective).
VESSEL_RULES: tuple[tuple[str, re.Pattern[str]], ...] = (
    ("first person", re.compile(r"\b(?:[Oo]urs|[Mm]e)\b")),
    ("first person", re.compile(r"\bI (?!(?:and|or|is|in|with|where|to|for|of|as|at|on|the)\b)[a-z]{2,}")),
)

#: Every shipped text file, by (folder, glob); tests/ is left out because it holds the planted defects.
SHIPPED = (
    ("vessels", "*.yaml"),
    ("docs", "**/*.md"),
    ("generated", "**/*"),
    ("templates", "**/*"),
    ("derivations", "**/*.py"),
    ("codegen", "**/*.py"),
    ("examples", "**/*"),
    ("firmware", "**/*"),
    ("fuzz", "**/*"),
    ("bench", "**/*.py"),
    (".", "README.md"),
    (".", "Makefile"),
    (".ci", "run"),
)


def scan(text: str, vessel: bool = False) -> list[tuple[int, str, str]]:
    """(line number, rule name, offending line), once per line and kind of rule that matches it."""
    rules = RULES + (VESSEL_RULES if vessel else ())
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        for name in dict.fromkeys(name for name, pattern in rules if pattern.search(line)):
            out.append((number, name, line.strip()))
    return out


def _shipped_files() -> list[Path]:
    files = set()
    for folder, pattern in SHIPPED:
        for p in (ROOT / folder).glob(pattern):
            if p.is_file() and "__pycache__" not in p.parts:
                files.add(p)
    return sorted(files)


def _text(path: Path) -> str | None:
    data = path.read_bytes()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


FILES = _shipped_files()


def test_the_scan_covers_every_kind_of_shipped_file() -> None:
    rel = {p.relative_to(ROOT).as_posix() for p in FILES}
    assert len([r for r in rel if r.startswith("vessels/")]) >= 6
    for expected in ("README.md", "docs/vessel-format.md", "generated/open_frame_uuv/c/open_frame_uuv.h",
                     "generated/open_frame_uuv/python/open_frame_uuv.py", "templates/c/header.h.j2",
                     "derivations/vessel.py", "codegen/generate.py"):
        assert expected in rel, expected


@pytest.mark.parametrize("path", FILES, ids=[p.relative_to(ROOT).as_posix() for p in FILES])
def test_shipped_text_has_no_working_notes(path: Path) -> None:
    text = _text(path)
    if text is None:
        return  # binary (figures)
    found = scan(text, vessel=path.parent.name == "vessels" and path.suffix == ".yaml")
    assert not found, "\n".join(f"{path.relative_to(ROOT)}:{n}: [{rule}] {line}" for n, rule, line in found)


#: Planted defects: each line must be flagged, and by the rule named with it.
PLANTED = (
    ("machine path", "# revised from /work/helper/bluerov2.yaml"),
    ("machine path", "see /home/alice/notes.txt for the values"),
    ("machine path", "the table was copied to /tmp/table_a1.txt"),
    ("machine path", r"read from C:\Users\bob\Desktop\table.csv"),
    ("machine path", "exported to /Users/carol/Documents/model.m"),
    ("machine path", "built in /root/build"),
    ("first person", "I could NOT read the table."),
    ("first person", "I chose 0.189 because most copies show it."),
    ("first person", "I use 1.19 (same value after rounding)."),
    ("first person", "I follow what the Gazebo model simulates."),
    ("first person", "I'm not sure about the sign."),
    ("first person", "We tried a smaller step first."),
    ("first person", "controller gains: our own choice"),
    ("first person", "the values we keep are rounded"),
    ("first person", "my reading of the table"),
    ("work marker", "/* TODO: check the sign */"),
    ("work marker", "# FIXME wrong unit"),
    ("work marker", "value XXX to be filled"),
    ("task reference", "as required by issue 4"),
    ("task reference", "see Issue #12"),
    ("task reference", "done in task 3"),
    ("task reference", "The vessels the derivation-core issue requires"),
    ("task reference", "Generator change made for this issue"),
    ("task reference", "The sanitizer flags of the brief"),
    ("task reference", "the float variant comes later"),
    ("look-up id", "an indexed file (look-up id 16388424888)"),
    ("look-up id", "another variant (ids 49623822741 / 49005859850)"),
    ("look-up id", "found with find_string"),
    ("process account", "the papers themselves could not be read"),
    ("process account", "The 1996 paper itself was not read."),
    ("process account", "revised by the second helper"),
    ("process account", "copied from helper_out"),
    ("commit hash", "repo @ aafc093b891fe5c5ac703a04602147885b90cb27"),
)

#: Look-alikes that must pass: maths with I, inertia names, code paths, ordinary words.
CLEAN = """\
sym D(nu) >= sym D(0) - c I, c = 1.5 times the worst sampled deficit; Lambda = Pi = 5 I.
M + I is positive definite; I_z = 1.760 kg m^2; Ixx, Iyy and Izz about the CG; I = eye(3).
The added mass K_pdot = 0.189 follows the majority of transcriptions; one gives 0.1858, 0.7 % of M_44.
Table A1 lists magnitudes; SNAME derivatives are their negatives: X_u = -13.7.
uuv_simulator, uuv_descriptions/urdf/rexrov_base.xacro; docs/work/notes.md; https://example.org/home/x
path = tempfile.mkdtemp()  # a temporary folder; tmp_path / "craft.yaml"
A known issue of gcc 12 is tracked upstream; the task of the controller is tracking.
ids = [ident.id for ident in CATALOG]; the firmware flags; a 0x1.8p+3 literal; sha of 7 digits abc1234.
The controller gains are defaults of this library, not published values: Kd = 1.0 1/s * diag(M).
"""


@pytest.mark.parametrize(("rule", "line"), PLANTED, ids=[f"{r}: {t[:40]}" for r, t in PLANTED])
def test_planted_defect_is_flagged(rule: str, line: str) -> None:
    found = scan(f"clean first line\n{line}\nclean last line\n")
    assert [(n, r) for n, r, _ in found if r == rule] == [(2, rule)], found


def test_every_rule_has_a_planted_defect() -> None:
    for name, pattern in RULES:
        assert any(pattern.search(line) for rule, line in PLANTED if rule == name), (name, pattern.pattern)


def test_clean_text_passes() -> None:
    assert scan(CLEAN) == []
    assert scan(CLEAN, vessel=True) == []


#: Planted defects that only the vessel rules catch (prose the general rules leave alone).
PLANTED_VESSEL = (
    "# the choice of the gains is ours",
    "# as it was given to me",
    "# I prefer the table value",
)


def test_vessel_rules_flag_first_person_in_vessel_comments() -> None:
    for line in PLANTED_VESSEL:
        assert scan(line) == [], line
        assert [r for _, r, _ in scan(line, vessel=True)] == ["first person"], line
    for _, pattern in VESSEL_RULES:
        assert any(pattern.search(line) for line in PLANTED_VESSEL), pattern.pattern
    assert scan("r_b: [0.0, 0.0, -0.3]    # m, CB 0.3 m above CO (FLU, up); M + I in the format's maths", vessel=True) == []
