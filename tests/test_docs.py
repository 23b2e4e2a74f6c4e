"""The documentation agrees with what the repository does: the Debian packages of docs/codegen.md are .ci/run's."""

from __future__ import annotations

import re
import shlex

import pytest

from tests.conftest import ROOT

CI_RUN = ROOT / ".ci" / "run"
CODEGEN_DOC = ROOT / "docs" / "codegen.md"


def apt_packages(text: str) -> list[str]:
    """The package names of the one `apt-get install` command in a shell script or a Markdown code block.

    Backslash-newline continuations are joined; options, environment assignments and redirections are dropped.
    """
    joined = re.sub(r"\\\n", " ", text)
    commands = [line for line in joined.splitlines() if re.search(r"\bapt-get install\b", line)]
    assert len(commands) == 1, f"expected one apt-get install command, found {len(commands)}"
    words = shlex.split(commands[0].split("apt-get install", 1)[1], comments=True)
    return [w for w in words if not w.startswith("-") and not re.match(r"^\d*>", w) and "=" not in w]


def test_the_documented_packages_are_the_ci_packages():
    ci = apt_packages(CI_RUN.read_text())
    doc = apt_packages(CODEGEN_DOC.read_text())
    assert len(ci) == len(set(ci)) and len(doc) == len(set(doc)), "a package listed twice"
    assert {"gcc", "clang", "cppcheck", "qemu-system-arm"} <= set(ci)
    assert set(doc) == set(ci), f"only in docs/codegen.md: {sorted(set(doc) - set(ci))}; only in .ci/run: {sorted(set(ci) - set(doc))}"


@pytest.mark.parametrize("which", ["doc", "ci"])
def test_a_package_missing_from_either_list_is_found(which):
    ci, doc = CI_RUN.read_text(), CODEGEN_DOC.read_text()
    if which == "doc":
        doc = doc.replace("clang cppcheck cmake", "clang cmake", 1)
    else:
        ci = ci.replace("libeigen3-dev", "", 1)
    assert set(apt_packages(doc)) != set(apt_packages(ci))
    assert set(apt_packages(doc)) ^ set(apt_packages(ci)) == {"cppcheck" if which == "doc" else "libeigen3-dev"}
