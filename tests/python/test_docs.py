"""The documentation stays honest: every relative link and picture in the README and the docs resolves (file and
heading), the README shows the minimal input exactly as committed (test_examples.py runs that file), it stays short,
and it links every page of docs/.
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PAGES = sorted(
    [REPO / "README.md", *(REPO / "docs").rglob("*.md"), *(REPO / "examples").rglob("README.md")]
    + [REPO / "plugin" / part / "README.md" for part in ("core", "lammps", "liggghts")]
)
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*```")


def prose_lines(text: str) -> list[str]:
    """The lines outside fenced code blocks."""
    lines, fenced = [], False
    for line in text.splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            lines.append(line)
    return lines


def slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped (letters of any script kept), spaces to '-'."""
    text = heading.strip().lower()
    kept = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LN")
    return kept.replace(" ", "-")


def anchors(page: Path) -> set[str]:
    found: set[str] = set()
    for line in prose_lines(page.read_text()):
        match = re.match(r"^#{1,6}\s+(.*)$", line)
        if match:
            base = slug(match.group(1))
            name, k = base, 0
            while name in found:  # GitHub numbers repeated headings
                k += 1
                name = f"{base}-{k}"
            found.add(name)
    return found


def links(page: Path) -> list[str]:
    return [target for line in prose_lines(page.read_text()) for target in LINK.findall(line)]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(REPO)))
def test_every_relative_link_resolves(page):
    broken = []
    for target in links(page):
        if re.match(r"^[a-z]+:", target):  # an absolute URL: not checked here
            continue
        path_part, _, anchor = target.partition("#")
        resolved = (page.parent / path_part).resolve() if path_part else page
        if not resolved.exists():
            broken.append(f"{target}: no {resolved.relative_to(REPO) if REPO in resolved.parents else resolved}")
        elif anchor and resolved.suffix == ".md" and anchor not in anchors(resolved):
            broken.append(f"{target}: no heading '{anchor}' in {resolved.relative_to(REPO)}")
    assert not broken, "\n".join(broken)


def test_the_slugs_follow_github():
    assert slug("Fig. 3: φ(Ad) and Z(Ad)") == "fig-3-φad-and-zad"
    assert slug("Deposition: `inputs/deposition.lmp`") == "deposition-inputsdepositionlmp"
    assert slug("Mixing, shift, table, tail correction, restart, rRESPA info") == (
        "mixing-shift-table-tail-correction-restart-rrespa-info"
    )


def test_the_readme_shows_the_minimal_input_as_committed():
    readme = (REPO / "README.md").read_text()
    minimal = (REPO / "examples" / "minimal" / "in.minimal").read_text()
    blocks = re.findall(r"^```[^\n]*\n(.*?)^```", readme, flags=re.S | re.M)
    assert minimal in blocks, "README.md must show examples/minimal/in.minimal verbatim in a code block"


def test_the_readme_is_short_and_links_every_docs_page():
    readme = REPO / "README.md"
    assert len(readme.read_text().splitlines()) <= 200
    linked = {(readme.parent / target.partition("#")[0]).resolve() for target in links(readme)}
    pages = sorted((REPO / "docs").rglob("*.md"))
    unlinked = [str(p.relative_to(REPO)) for p in pages if p.resolve() not in linked]
    assert not unlinked, f"pages the README does not link: {unlinked}"
