"""Pair time of jkr/marshall with several builds of the plugin, interleaved: before/after a kernel change
or a compiler flag, on the scene of bench/lattice_box.lmp.

Each --plugin LABEL=PATH is one build (the first is the reference); each repeat runs every build on every
effect set, starting at a different run (cyclic shift). Reported: median pair time per atom-step and the
median over repeats of the ratio to the reference build within the same repeat. Writes --json (default
bench/results_builds.json).

    .venv/bin/python bench/compare_builds.py --plugin base=build/adpackplugin.so --plugin new=OTHER.so
        [--effects full jkr-damping hertz] [--n 24] [--steps 400] [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from lammps_timing import (LATTICE_EFFECTS, LATTICE_OURS, LATTICE_SCENE, REPO, finish_metadata, load_summary,
                           metadata, rotated, run_lammps, sample_load, scrub_path, write_json)

SCENE = LATTICE_SCENE
OURS = LATTICE_OURS
EFFECTS = LATTICE_EFFECTS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", action="append", required=True, metavar="LABEL=PATH")
    parser.add_argument("--effects", nargs="+", default=["full", "jkr-damping", "hertz"], choices=list(EFFECTS))
    parser.add_argument("--n", type=int, default=24)
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_builds.json")
    args = parser.parse_args()
    builds = dict(item.split("=", 1) for item in args.plugin)
    labels = list(builds)
    meta = metadata(args.repeats, n=args.n, steps=args.steps, builds=labels)
    runs = [(b, e) for e in args.effects for b in labels]
    times: dict[tuple[str, str], list[float]] = {r: [] for r in runs}
    atoms, version = 0, None
    for k in range(args.repeats):
        sample_load(meta)
        for b, e in rotated(runs, k):
            t = run_lammps(SCENE, {"plugin": Path(builds[b]).resolve(), "pairfile": OURS, "effects": EFFECTS[e],
                                   "n": args.n, "steps": args.steps, "check": 0})
            atoms, version = t.atoms, t.lammps_version
            times[(b, e)].append(t.pair_seconds / (t.atoms * t.steps) * 1e6)
        print(f"repeat {k + 1}/{args.repeats} done (load {meta['load_during'][-1]:.2f})", flush=True)
    finish_metadata(meta, version)
    results = {}
    print(f"\n{atoms} spheres, {args.steps} steps, pair µs per atom-step, medians of {args.repeats} interleaved "
          f"repeats; ratio = median of per-repeat ratios to '{labels[0]}'\n")
    print("| effects | " + " | ".join(labels) + " | " + " | ".join(f"{b} / {labels[0]}" for b in labels[1:]) + " |")
    print("|---" * (2 * len(labels)) + "|")
    for e in args.effects:
        ref = times[(labels[0], e)]
        row = {b: {"us_per_atom_step": times[(b, e)], "median": statistics.median(times[(b, e)]),
                   "ratio": statistics.median(x / y for x, y in zip(times[(b, e)], ref))} for b in labels}
        results[e] = row
        print(f"| {e} | " + " | ".join(f"{row[b]['median']:.3f}" for b in labels) + " | "
              + " | ".join(f"{row[b]['ratio']:.2f}" for b in labels[1:]) + " |")
    print(f"\n{meta['date']}, git {meta['git']}, LAMMPS {meta['lammps']}; {load_summary(meta)}")
    meta["builds"] = {b: scrub_path(str(Path(p).resolve())) for b, p in builds.items()}
    write_json(args.json, meta, {"atoms": atoms, "steps": args.steps, "effects": results})


if __name__ == "__main__":
    main()
