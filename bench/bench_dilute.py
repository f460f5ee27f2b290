"""Dilute-scene cost: pair time of jkr/marshall against pair granular in a pour onto a flat floor (the scene of
LAMMPS's examples/granular/in.pour.flatwall, bench/pour_flatwall.lmp, one modulus E = 1e5 for every
material), interleaved repeats, medians and the ratio per repeat. Also reports the Neigh and Modify shares
and the atom count at the end (fix pour inserts the same particles with either law). Writes --json.

    .venv/bin/python bench/bench_dilute.py [--steps 5000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from lammps_timing import REPO, finish_metadata, load_summary, metadata, rotated, run_lammps, sample_load, write_json

SCENE = REPO / "bench" / "pour_flatwall.lmp"
LAWS = ("granular", "jkr")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_dilute.json")
    args = parser.parse_args()

    meta = metadata(args.repeats, steps=args.steps, scene="bench/pour_flatwall.lmp")
    runs: dict[str, list] = {law: [] for law in LAWS}
    for repeat in range(args.repeats):
        for law in rotated(list(LAWS), repeat):
            runs[law].append(run_lammps(SCENE, {"law": law, "steps": args.steps}))
        sample_load(meta)
        print(f"repeat {repeat + 1}/{args.repeats} done (load {meta['load_during'][-1]})", flush=True)
    finish_metadata(meta, runs["jkr"][0].lammps_version)

    results = {}
    for law in LAWS:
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

    print(f"\npour onto a flat floor, {args.steps} steps, LJ units, medians of {args.repeats} interleaved repeats")
    print("| law | pair s | neigh s | modify s | atoms at end |\n|---|---|---|---|---|")
    for law in LAWS:
        r = results[law]
        print(
            f"| {law} | {r['median_pair_seconds']:.3f} | {statistics.median(r['neigh_seconds']):.3f} | "
            f"{statistics.median(r['modify_seconds']):.3f} | {r['atoms_at_end'][0]} |"
        )
    print(
        f"pair time jkr/marshall / pair granular: {results['ratio_jkr_to_granular']['median']:.2f} "
        f"(per repeat {', '.join(f'{x:.2f}' for x in ratios)})"
    )
    print(load_summary(meta))
    write_json(args.json, meta, results)


if __name__ == "__main__":
    main()
