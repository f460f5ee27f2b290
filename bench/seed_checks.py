"""Every checkable number of the seed paper against adpack's runs: the current table of docs/reproduction.md.

Inputs are study folders (``adpack study``), collected folders (``adpack study --collect``), run folders, or
case tables (a ``study.csv``: φ and the geometric Z only). Each run's numbers come from its analysis.json if it
is current, else from an analysis in memory; nothing is written into the run folders. With no input every row
is TBD. The checks, bands and verdicts are those of postprocess/adpack/reproduction/checks.py.

    .venv/bin/python bench/seed_checks.py STUDY_DIR [STUDY_DIR ... | RUN_DIR ... | study.csv ...]
        [--json OUT.json] [--csv OUT.csv] [--docs docs/reproduction.md] [--reanalyse] [--bootstrap N]

``--docs PAGE`` replaces the page's generated blocks (between ``<!-- seed-checks:begin -->`` and
``<!-- seed-checks:end -->``, and the same for ``z-definitions``); everything else in the page is kept. All
outputs are built first and written atomically at the end: a bad input writes nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from adpack.reproduction import checks, pooled, tables
from adpack.reproduction.runs import AmbiguousCase, InputError, load_inputs
from adpack.results_io import write_csv_atomic, write_json_atomic, write_text_atomic


def _json_content(args: argparse.Namespace, index, rows: list) -> dict:
    """Every row, and the Table III runs pooled by case (P(f) under both conventions, Z under each definition)."""
    table3_runs = {}
    for letter, preset_case in checks.table3_cases():
        case = index.find(preset_case.rp, preset_case.U0, preset_case.w)
        if case is not None and case.runs:
            table3_runs[letter] = case.runs
    return {
        "inputs": [str(path) for path in args.inputs],
        "n_runs": len(index.runs()),
        "rows": [row.as_dict() for row in rows],
        "table3": pooled.pooled_report(table3_runs, args.bootstrap) if table3_runs else {},
        "studies": checks.STUDIES,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="*", type=Path, help="study folders, run folders or study.csv tables")
    parser.add_argument("--json", type=Path, help="write every row, the pooled fits and the Z definitions here")
    parser.add_argument("--csv", type=Path, help="write the rows of the table here")
    parser.add_argument("--docs", type=Path, help="replace the generated blocks of this page (docs/reproduction.md)")
    parser.add_argument("--reanalyse", action="store_true", help="analyse every run again, ignoring analysis.json")
    parser.add_argument("--bootstrap", type=int, default=200, help="bootstrap resamples of the pooled P(f) fit")
    args = parser.parse_args(argv)
    if args.bootstrap < 0:
        print(f"seed_checks: --bootstrap must be >= 0, got {args.bootstrap}", file=sys.stderr)
        return 2
    try:
        index = load_inputs(args.inputs, args.reanalyse)
        rows = checks.evaluate(index, args.bootstrap)
        page = tables.updated_page(args.docs, rows, index) if args.docs else None
        content = _json_content(args, index, rows) if args.json else None
    except (InputError, AmbiguousCase, ValueError, OSError) as exc:
        print(f"seed_checks: {exc}", file=sys.stderr)
        return 2
    print(tables.checks_table(rows))
    if content is not None:
        write_json_atomic(args.json, content)
    if args.csv:
        header = list(rows[0].as_dict()) if rows else []
        write_csv_atomic(args.csv, header, [list(row.as_dict().values()) for row in rows])
    if page is not None:
        write_text_atomic(args.docs, page)
        print(f"seed_checks: wrote the generated blocks of {args.docs}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
