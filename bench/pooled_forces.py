"""P(f) exponents and Z of several packings pooled, case by case (seed Table III, §3.4 and Fig. 8).

Each run's live contacts are normalised by that run's own mean force, f = |F| / <|F|>, normal and tangential
separately; the normalised forces of a case's runs (and of all runs, group ``all``) are pooled and fitted under
both conventions: as a density (adpack's maximum likelihood of f^θ e^{-βf}, θ on 0 < f <= 0.5, β on f >= 1.5,
bootstrap errors) and as counts per logarithmic bin (a power law on the small-force bins, an exponential on the
large-force bins, Poisson maximum likelihood; postprocess/adpack/analysis/logbin_counts.py). Beside them, every
Z definition of postprocess/adpack/analysis/coordination_definitions.py as mean ± s.e. over the runs, and the
share of attractive contacts. One packing of N = 1000 has a few hundred to two thousand contacts; the seed fits
thousands.

    .venv/bin/python bench/pooled_forces.py INPUT [INPUT ...] [--bootstrap 200] [--json OUT.json] [--csv PREFIX]

INPUT: study folders (grouped by their cases), collected folders or run folders (grouped by their physics).
``--csv PREFIX`` writes PREFIX_exponents.csv and PREFIX_Z.csv.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from adpack import study
from adpack.reproduction import pooled
from adpack.reproduction.runs import InputError, load_inputs
from adpack.results_io import write_csv_atomic, write_json_atomic


def _case_name(case) -> str:
    name = study.collected_label(case.runs[0].folder)
    return f"{name} [{case.variant}]" if case.variant else name


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+", type=Path, help="study folders, collected folders or run folders")
    parser.add_argument("--bootstrap", type=int, default=pooled.DEFAULT_BOOTSTRAP, help="bootstrap resamples")
    parser.add_argument("--json", type=Path, help="also write the numbers here")
    parser.add_argument("--csv", help="also write PREFIX_exponents.csv and PREFIX_Z.csv")
    args = parser.parse_args(argv)
    if args.bootstrap < 0:
        print(f"pooled_forces: --bootstrap must be >= 0, got {args.bootstrap}", file=sys.stderr)
        return 2
    if any(path.suffix == ".csv" for path in args.inputs):
        print("pooled_forces: a study.csv holds no forces; give study or run folders", file=sys.stderr)
        return 2
    try:
        index = load_inputs(args.inputs)
        groups = {_case_name(case): case.runs for case in index.cases}
        if len(groups) > 1:
            groups["all"] = index.runs()
        report = pooled.pooled_report(groups, args.bootstrap)
    except InputError as exc:
        print(f"pooled_forces: {exc}", file=sys.stderr)
        return 2
    for group, content in report.items():
        for line in pooled.describe_exponents(group, content["exponents"]):
            print(line)
        default = content["Z_definitions"].get("geometric_slab", {}).get("mean")
        if default:
            print(
                f"{group:>14s} Z geometric_slab {default['mean']:.3f} ± {default['sem'] or 0:.3f} ({default['n']} runs)"
            )
    if args.json:
        write_json_atomic(args.json, {"inputs": [str(p) for p in args.inputs], "groups": report})
    if args.csv:
        write_csv_atomic(f"{args.csv}_exponents.csv", *pooled.exponent_rows(report))
        write_csv_atomic(f"{args.csv}_Z.csv", *pooled.z_rows(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
