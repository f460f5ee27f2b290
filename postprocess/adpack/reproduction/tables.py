"""The seed checks as Markdown: the current table of ``docs/reproduction.md``, the Z definitions beside Table III,
and the replacement of those generated blocks in the page (between ``<!-- NAME:begin -->`` and
``<!-- NAME:end -->``; the text around them is the page's own).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

from .. import study
from .checks import STUDIES, CheckRow, table3_cases
from .pooled import Z_FIELDS, z_definitions_over_runs
from .runs import CaseIndex

#: the generated blocks of docs/reproduction.md
CHECKS_BLOCK = "seed-checks"
Z_BLOCK = "z-definitions"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _signed(value: float | None, digits: int = 3) -> str:
    return "—" if value is None or not math.isfinite(value) else f"{value:+.{digits}f}"


def checks_table(rows: Sequence[CheckRow]) -> str:
    """The table of every check, one row each, with the count of verdicts and the studies that make the runs."""
    counts = Counter(row.verdict for row in rows)
    lines = [
        f"{len(rows)} checks: {counts.get('pass', 0)} pass, {counts.get('miss', 0)} miss, "
        f"{counts.get('TBD', 0)} **TBD** (no runs yet).",
        "",
        "| # | check | where | paper | adpack (mean ± s.e.) | seeds | Δ | band | verdict | runs |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for number, row in enumerate(rows, start=1):
        adpack = row.adpack if not row.note else f"{row.adpack} ({row.note})"
        verdict = "**TBD**" if row.verdict == "TBD" else ("**miss**" if row.verdict == "miss" else row.verdict)
        lines.append(
            f"| {number} | {_cell(row.quantity)} | {row.source} | {_cell(row.paper)} | {_cell(adpack)} | "
            f"{row.seeds if row.seeds is not None else '—'} | {_signed(row.difference)} | {row.band} | {verdict} | "
            f"{row.runs} |"
        )
    used = []
    for row in rows:
        if row.runs not in used:
            used.append(row.runs)
    if "sweep" in used:
        used.insert(used.index("sweep") + 1, "sweep2")

    def study_text(key: str) -> str:
        text = STUDIES[key]
        return f"**{key}** `{text}`" if text.startswith("adpack") else f"**{key}** {text}"

    lines += ["", "Runs: " + "; ".join(study_text(key) for key in used if key in STUDIES) + "."]
    return "\n".join(lines)


def _z_cell(row: dict | None, name: str, digits: int = 2) -> str:
    found = (row or {}).get(name)
    if not found:
        return "TBD"
    sem = found["sem"]
    error = f" ± {sem:.{digits}f}" if sem is not None and math.isfinite(sem) else ""
    return f"{found['mean']:.{digits}f}{error}"


def z_definitions_tables(index: CaseIndex) -> str:
    """Z under each definition on Table III's cases (mean ± s.e. over seeds), and their normal fits, beside the
    seed's Table III."""
    paper = {row["case"]: row for row in study.seed_table(3)}
    columns = []
    for letter, preset_case in table3_cases():
        case = index.find(preset_case.rp, preset_case.U0, preset_case.w)
        runs = case.runs if case is not None else []
        columns.append((letter, z_definitions_over_runs(runs) if runs else {}, len(runs)))
    names: list[str] = []
    for _, definitions, _ in columns:
        names += [name for name in definitions if name not in names]
    if not names:
        names = [
            "geometric_slab",
            "geometric_all",
            "geometric_all_but_floor_spheres",
            "geometric_all_floor_as_neighbour",
            "geometric_slab_tol1e-3",
            "geometric_slab_tol1e-2",
            "network_slab",
            "network_all",
        ]
    header = "| definition | " + " | ".join(letter for letter, _, _ in columns) + " |"
    rule = "|---|" + "---|" * len(columns)
    out = []
    for title, name_field, paper_column in (
        ("Z (mean over the spheres, then over seeds)", "mean", "Z"),
        ("normal-fit mean of P(Z) (the seed's 'Fit of Z')", "fit_mean", "Z_fit_mean"),
        ("normal-fit variance of P(Z) (the seed's 'Variance')", "fit_variance", "Z_fit_variance"),
    ):
        assert name_field in Z_FIELDS
        out += [f"**{title}**", "", header, rule]
        out.append(
            "| seed, Table III | " + " | ".join(paper[letter[0]][paper_column] for letter, _, _ in columns) + " |"
        )
        for name in names:
            cells = [_z_cell(definitions.get(name), name_field) for _, definitions, _ in columns]
            out.append(f"| `{name}` | " + " | ".join(cells) + " |")
        out.append("")
    out.append("Seeds per case: " + ", ".join(f"{letter} {n}" for letter, _, n in columns) + ".")
    return "\n".join(out)


def replace_block(text: str, block: str, content: str, source: str = "<page>") -> str:
    """``text`` with the lines between ``<!-- block:begin -->`` and ``<!-- block:end -->`` replaced by ``content``.

    Raises
    ------
    ValueError
        If the markers are missing, repeated or out of order, naming the page and the marker.
    """
    begin, end = f"<!-- {block}:begin -->", f"<!-- {block}:end -->"
    if text.count(begin) != 1 or text.count(end) != 1:
        raise ValueError(f"{source}: needs exactly one '{begin}' and one '{end}' line")
    head, rest = text.split(begin)
    middle, tail = rest.split(end)
    if "\n" not in middle and middle.strip():
        raise ValueError(f"{source}: '{begin}' and '{end}' must be on lines of their own")
    return f"{head}{begin}\n{content.rstrip()}\n{end}{tail}"


def updated_page(path: Path, rows: Sequence[CheckRow], index: CaseIndex) -> str:
    """The text of the page at ``path`` with both generated blocks replaced (not written).

    Raises
    ------
    ValueError
        If a block's markers are missing (nothing is written then).
    OSError
        If the page cannot be read.
    """
    text = Path(path).read_text(encoding="utf-8")
    text = replace_block(text, CHECKS_BLOCK, checks_table(rows), str(path))
    return replace_block(text, Z_BLOCK, z_definitions_tables(index), str(path))
