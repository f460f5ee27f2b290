"""Redraw a study's φ(Ad), Z(Ad) figure from its ``study.csv`` (e.g. the committed ``docs/figures/*.csv``).

``adpack study`` (or ``adpack study --collect``) writes ``study.csv`` and ``study_phi_Z_vs_Ad.png`` together from
the run folders. The run folders of the figures in ``docs/figures/`` are not in the repository, their tables
are: this script draws the same figure from a table alone, with the plotting code of the checkout
(``adpack.plotting.adhesion_map.study_figure``), in a second or two.

    .venv/bin/python bench/replot_study.py docs/figures/reproduction_fig3_calibrated_N1000.csv \\
        docs/figures/reproduction_fig3_calibrated_N1000.png --title "24 collected runs"
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "postprocess"))

from adpack import study  # noqa: E402
from adpack.plotting import save_png_atomic  # noqa: E402
from adpack.plotting.adhesion_map import study_figure  # noqa: E402


def _number(text: str) -> float:
    """A csv cell as a float; an empty cell (no standard error for one run) is NaN."""
    return float(text) if text.strip() else math.nan


def read_cases(path: Path) -> list[study.CaseSummary]:
    """The case summaries of a ``study.csv`` (the columns of :meth:`adpack.study.CaseSummary.columns`).

    Raises
    ------
    SystemExit
        Naming the file and the first column it lacks.
    """
    with open(path, newline="") as stream:
        rows = list(csv.DictReader(stream))
    missing = [name for name in study.CaseSummary.columns() if rows and name not in rows[0]]
    if not rows or missing:
        raise SystemExit(f"{path}: not a study.csv ({'no rows' if not rows else 'no column ' + missing[0]})")
    cases = []
    for row in rows:
        Ad = _number(row["Ad"])
        case = study.CaseSummary(
            row["label"],
            float(row["rp"]),
            float(row["U0"]),
            float(row["w"]),
            Ad if math.isfinite(Ad) else None,
            int(row["N"]) if row["N"].strip() else None,
            int(row["n_runs"]),
            int(row["n_ok"]),
        )
        for quantity, stem in study.CASE_STEMS.items():
            case.means[quantity] = _number(row[f"{stem}_mean"])
            case.sems[quantity] = _number(row[f"{stem}_sem"])
        cases.append(case)
    return cases


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table", type=Path, help="a study.csv")
    parser.add_argument("figure", type=Path, help="the PNG to write")
    parser.add_argument("--title", default="", help="the figure's title (adpack study --collect: 'K collected runs')")
    args = parser.parse_args(argv)
    if not args.table.is_file():
        raise SystemExit(f"{args.table}: file not found")
    save_png_atomic(study_figure(read_cases(args.table), title=args.title), args.figure)
    print(f"{args.figure}: {args.figure.stat().st_size // 1024} kB from {args.table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
