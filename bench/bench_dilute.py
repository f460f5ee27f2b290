"""Dilute-scene cost: pair time of jkr/marshall against pair granular in a pour onto a flat floor (the scene of
LAMMPS's examples/granular/in.pour.flatwall, bench/pour_flatwall.lmp, one modulus E = 1e5 for every
material), interleaved repeats, medians and the ratio per repeat. Also reports the Neigh and Modify shares
and the atom count at the end (fix pour inserts the same particles with either law). Writes --json.

    .venv/bin/python bench/bench_dilute.py [--steps 5000] [--repeats 3] [--baseline OLD/adpackplugin.so]

--baseline adds a third law to the interleaved repeats: jkr/marshall from another build of the plugin
("jkr-baseline"), so that a change to the kernel is measured against the build before it in the same run.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from lammps_timing import (REPO, finish_metadata, load_summary, metadata, rotated, run_lammps, sample_load,
                           scrub_path, write_json)

SCENE = REPO / "bench" / "pour_flatwall.lmp"
LAWS = ("granular", "jkr")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_dilute.json")
    parser.add_argument("--baseline", type=Path, default=None, metavar="PLUGIN",
                        help="another adpackplugin.so, run as the law jkr-baseline in the same repeats")
    args = parser.parse_args()
    if args.baseline is not None and not args.baseline.is_file():
        parser.error(f"--baseline {args.baseline}: no such file")
    laws = LAWS + (("jkr-baseline",) if args.baseline else ())
    variables = {law: {"law": law, "steps": args.steps} for law in LAWS}
    if args.baseline:
        variables["jkr-baseline"] = {"law": "jkr", "steps": args.steps, "plugin": args.baseline.resolve()}

    meta = metadata(args.repeats, steps=args.steps, scene="bench/pour_flatwall.lmp")
    runs: dict[str, list] = {law: [] for law in laws}
    for repeat in range(args.repeats):
        for law in rotated(list(laws), repeat):
            runs[law].append(run_lammps(SCENE, variables[law]))
        sample_load(meta)
        print(f"repeat {repeat + 1}/{args.repeats} done (load {meta['load_during'][-1]})", flush=True)
    finish_metadata(meta, runs["jkr"][0].lammps_version)

    results = {}
    for law in laws:
        timings = runs[law]
        results[law] = {
            "pair_seconds": [t.pair_seconds for t in timings],
            "median_pair_seconds": statistics.median(t.pair_seconds for t in timings),
            "neigh_seconds": [t.sections.get("Neigh", 0.0) for t in timings],
            "modify_seconds": [t.sections.get("Modify", 0.0) for t in timings],
            "loop_seconds": [t.loop_seconds for t in timings],
            "atoms_at_end": [t.atoms for t in timings],
        }
    ratios = [j.pair_seconds / g.pair_seconds for j, g in zip(runs["jkr"], runs["granular"])]
    results["ratio_jkr_to_granular"] = {"per_repeat": ratios, "median": statistics.median(ratios)}
    if args.baseline:
        to_base = [j.pair_seconds / b.pair_seconds for j, b in zip(runs["jkr"], runs["jkr-baseline"])]
        results["ratio_jkr_to_baseline"] = {"per_repeat": to_base, "median": statistics.median(to_base),
                                            "baseline": scrub_path(str(args.baseline.resolve()))}

    print(f"\npour onto a flat floor, {args.steps} steps, LJ units, medians of {args.repeats} interleaved repeats")
    print("| law | pair s | neigh s | modify s | atoms at end |\n|---|---|---|---|---|")
    for law in laws:
        r = results[law]
        print(
            f"| {law} | {r['median_pair_seconds']:.3f} | {statistics.median(r['neigh_seconds']):.3f} | "
            f"{statistics.median(r['modify_seconds']):.3f} | {r['atoms_at_end'][0]} |"
        )
    print(
        f"pair time jkr/marshall / pair granular: {results['ratio_jkr_to_granular']['median']:.2f} "
        f"(per repeat {', '.join(f'{x:.2f}' for x in ratios)})"
    )
    if args.baseline:
        b = results["ratio_jkr_to_baseline"]
        print(f"pair time jkr/marshall / the baseline build: {b['median']:.3f} "
              f"(per repeat {', '.join(f'{x:.3f}' for x in b['per_repeat'])})")
    print(load_summary(meta))
    write_json(args.json, meta, results)


if __name__ == "__main__":
    main()
