"""The provenance block of the generated files: the reference only, a line or two, and the vessel file by name.

The vessel text is rewritten independently of the generator, so :func:`citation` is checked on the
committed craft and on arbitrary text: it always gives one short line, never the notes.
"""

from __future__ import annotations

import random
import re

import pytest
from marine_ph.codegen.provenance import ELLIPSIS, MAX_CITATION, citation, vessel_file

from tests.test_codegen_support import GENERATED, VESSELS, model

#: Most lines a header comment may spend on the provenance block (Vessel, Reference, Vessel file).
MAX_BLOCK_LINES = 7


def _provenance_block(header: str) -> list[str]:
    """The header comment's lines from ``Vessel:`` up to (not including) ``Generator:``."""
    comment = header[: header.index("*/")]
    lines = comment.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith(" * Vessel:"))
    end = next(k for k, line in enumerate(lines) if line.startswith(" * Generator:"))
    return lines[start:end]


def _block_problems(header: str, name: str, source: str) -> list[str]:
    """What is wrong with a header's provenance block for craft ``name`` with vessel text ``source``."""
    problems = []
    block = _provenance_block(header)
    text = " ".join(line.lstrip(" *") for line in block)
    if len(block) > MAX_BLOCK_LINES:
        problems.append(f"{len(block)} lines")
    if f"Vessel file: {vessel_file(name)}" not in text:
        problems.append("no vessel file")
    words = " ".join(source.split())
    tail = words[len(citation(source).removesuffix(ELLIPSIS)) :].strip()
    if len(tail) > 40 and " ".join(tail.split()[:8]) in " ".join(header.split()):
        problems.append("copies the notes")
    if re.search(r"(/home/|/tmp/|/work/|[A-Z]:\\\\)", header):
        problems.append("an absolute path")
    return problems


@pytest.mark.parametrize("vessel", VESSELS)
def test_headers_carry_a_short_provenance_block(vessel):
    source = model(vessel).vessel.source
    for name in (f"{vessel}.h", f"{vessel}_f32.h", f"{vessel}_analysis.h", f"{vessel}_analysis_f32.h"):
        header = (GENERATED / vessel / "c" / name).read_text()
        assert not _block_problems(header, vessel, source), (name, _block_problems(header, vessel, source))
    module = (GENERATED / vessel / "python" / f"{vessel}.py").read_text()
    assert f"Vessel file: {vessel_file(vessel)}" in module
    docstring = module[: module.index('"""', 3)]
    assert citation(source).split()[0] in docstring and len(docstring.splitlines()) < 40


def test_the_block_check_catches_the_copied_notes():
    """Planted defect: a header whose comment carries the whole source text, as the generator used to write it."""
    vessel = "bluerov2_heavy"
    source = model(vessel).vessel.source
    header = (GENERATED / vessel / "c" / f"{vessel}.h").read_text()
    at = header.index(" * Generator:")
    copied = "".join(f" *   {line}\n" for line in source.splitlines())
    assert "copies the notes" in _block_problems(header[:at] + copied + header[at:], vessel, source)
    assert "an absolute path" in _block_problems(header.replace("vessels/", "/work/x/vessels/", 1), vessel, source)


def test_citation_of_structured_and_free_text():
    assert citation("A. Author (2020), A title, J. Mar. Sci. Eng. 8(1):1.\n\nNOTES. Converted from ...") == "A. Author (2020), A title, J. Mar. Sci. Eng. 8(1):1."
    assert citation("Free text first. Then the rest of the notes.") == "Free text first."
    assert citation("T. I. Fossen (2021), Handbook, Wiley; the numbers of Table 7.1.") == "T. I. Fossen (2021), Handbook, Wiley"
    long = citation("word " * 200)
    assert long.endswith(ELLIPSIS) and len(long) <= MAX_CITATION
    assert citation("(an open parenthesis " + "x " * 200 + ")").endswith(ELLIPSIS)


def test_citation_of_any_text_is_one_short_line():
    rng = random.Random(7)
    alphabet = "abcdefghij KLMNOP .;,()\"'\n\n\t/*-:0123"
    for _ in range(2000):
        text = "".join(rng.choice(alphabet) for _ in range(rng.randrange(1, 600)))
        if not text.strip():
            continue
        out = citation(text)
        assert out and "\n" not in out and len(out) <= MAX_CITATION, (text, out)
        assert out == citation(text)
