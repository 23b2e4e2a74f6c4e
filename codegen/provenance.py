"""The short provenance block of the generated files: craft, DOF, the reference (citation only), the vessel file.

The vessel loader joins ``source.reference`` and ``source.notes`` into one text,
the reference first and separated by a blank line; a free-text ``source`` is kept
as written. :func:`citation` keeps only what the generated headers and docstrings
need: the first paragraph (the reference), cut to its first sentence or clause,
then capped at :data:`MAX_CITATION` characters on a word boundary. It is a pure
function of the text: whatever the vessel file says, the result is a line or
two of plain text, the same on every machine. The full notes (conversions,
cross-checks) stay in the vessel file, which the generated files name as
``vessels/<name>.yaml``, never by the path it was read from.
"""

from __future__ import annotations

import re

#: Longest citation copied into a generated file, in characters (two to three lines of a header comment).
MAX_CITATION = 240

#: Marks the end of a citation cut at :data:`MAX_CITATION`.
ELLIPSIS = " [...]"

# A period after one of these (case-insensitive) or after an initial ("M.", "F.F.") does not end a sentence.
_ABBREVIATIONS = frozenset("al e.g i.e cf vs pp p no vol ch sec eq fig ed eds jr st dr prof".split())

_PARAGRAPH = re.compile(r"\n[ \t]*\n")


def _is_abbreviation(word: str) -> bool:
    word = word.lstrip("([{\"'")
    if not word:
        return True
    if re.fullmatch(r"(?:[A-Za-z]\.)*[A-Za-z]", word):  # an initial: M, F.F, e.g
        return True
    if word.lower() in _ABBREVIATIONS:
        return True
    # a capitalised short word (journal abbreviations: J. Mar. Sci. Eng., Proc., Conf., Trans.)
    return word[0].isupper() and word.isalpha() and len(word) <= 4


def _first_clause(text: str) -> str:
    """``text`` up to its first sentence end (. ! ?) or top-level semicolon, outside brackets and quotes."""
    depth = 0
    quoted = False
    for k, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth = max(0, depth - 1)
        elif ch == '"':
            quoted = not quoted
        if depth or quoted:
            continue
        if ch == ";":
            return text[:k].rstrip(" ,")
        if ch in ".!?":
            rest = text[k + 1 :]
            if rest and not rest[0].isspace():
                continue  # 10.3390, file.yaml, e.g.
            nxt = rest.lstrip()
            if nxt and not (nxt[0].isupper() or nxt[0] in "\"'(["):
                continue
            if ch == "." and _is_abbreviation(text[:k].split()[-1] if text[:k].split() else ""):
                continue
            return text[: k + 1]
    return text


def _unclosed_bracket(text: str) -> int:
    """Index of the outermost bracket of ``text`` left open, or -1."""
    stack: list[int] = []
    for k, ch in enumerate(text):
        if ch in "([{":
            stack.append(k)
        elif ch in ")]}" and stack:
            stack.pop()
    return stack[0] if stack else -1


def citation(source: str) -> str:
    """The reference of a vessel's ``source`` text as one line of plain text, at most :data:`MAX_CITATION` long."""
    paragraphs = [p for p in _PARAGRAPH.split(source.strip()) if p.strip()]
    first = " ".join((paragraphs[0] if paragraphs else source).split())
    text = _first_clause(first) or first  # a text that opens with a semicolon keeps its first paragraph
    if len(text) <= MAX_CITATION:
        return text
    cut = text[: MAX_CITATION - len(ELLIPSIS) + 1]
    if " " in cut:
        cut = cut[: cut.rindex(" ")]
    opened = _unclosed_bracket(cut)
    if opened > 0:  # never end inside a parenthesis
        cut = cut[:opened]
    return cut.rstrip(" ,;:") + ELLIPSIS


def vessel_file(name: str) -> str:
    """The vessel file of craft ``name``, relative to the repository: ``vessels/<name>.yaml``."""
    return f"vessels/{name}.yaml"
