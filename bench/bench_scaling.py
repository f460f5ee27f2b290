"""Parallel scaling of jkr/marshall (all effects on): strong and weak, with LAMMPS's timing breakdown.

Scene: bench/lattice_box.lmp (periodic simple-cubic packing, 6 contacts per sphere, all persistent).
- strong scaling: the same box of --strong cells per side (40 -> 64 000 spheres) on each rank count of
  --ranks; speed-up = loop time on the first rank count / loop time on this one, the median of the
  ratios within each repeat;
- weak scaling: --weak-cells nx ny nz per rank, the box stacked p times along z for p ranks (40 40 20 ->
  32 000 spheres per rank; for 2 ranks the box is the 64 000-sphere cube of the strong series, whose run
  is reused); efficiency = loop time on 1 rank / loop time on p ranks.
For each run the Pair, Neigh, Comm, Modify, Output and Other shares of the loop time (the avg column of the
"MPI task timing breakdown"). The scene's spheres barely move, so with the default neighbour policy
(--neigh-every 0: rebuild when an atom moved half the skin) the list is never rebuilt; --neigh-every k
forces a rebuild every k steps, the cost a dynamic scene pays. Each value of --neigh-every is its own
series. All runs of a repeat are interleaved, each repeat starting at a different run. With 2 ranks on a
2-core machine the runs use every core: the load average is recorded (--json, default
bench/results_scaling.json), and --wait-idle makes each repeat wait for idle CPUs first.

    .venv/bin/python bench/bench_scaling.py [--strong 40] [--ranks 1 2] [--weak-cells 40 40 20]
        [--neigh-every 0 20] [--steps 300] [--repeats 3] [--wait-idle 0] [--json bench/results_scaling.json]
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from lammps_timing import (REPO, Timing, finish_metadata, load_summary, metadata, rotated, run_lammps,
                           sample_load, wait_for_idle, write_json)

SCENE = REPO / "bench" / "lattice_box.lmp"
OURS = REPO / "bench" / "pair_jkr_marshall.lmp"
FULL = "adhesion on damping on sliding on rolling on twisting on"
SECTIONS = ("Pair", "Neigh", "Comm", "Modify", "Output", "Other")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--strong", type=int, default=40, help="cells per side of the strong-scaling cube")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--weak-cells", type=int, nargs=3, default=[40, 40, 20], metavar=("NX", "NY", "NZ"),
                        help="cells per rank (the box is NX x NY x p NZ on p ranks); NX NY NZ = 0 0 0: no weak series")
    parser.add_argument("--neigh-every", type=int, nargs="+", default=[0],
                        help="0: rebuild on displacement (none happen here); k > 0: rebuild every k steps")
    parser.add_argument("--effects", default=FULL, help="jkr/marshall effect keywords (default: all on)")
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                        help="before each repeat wait up to SECONDS for the CPUs to be >= 90 %% idle (shared machine)")
    parser.add_argument("--json", type=Path, default=REPO / "bench" / "results_scaling.json")
    args = parser.parse_args()

    nx, ny, nz = args.weak_cells
    # run key (neigh_every, nx, ny, nz, ranks) -> timings
    configs: list[tuple[int, int, int, int, int]] = []
    for k in args.neigh_every:
        for p in args.ranks:
            configs.append((k, args.strong, args.strong, args.strong, p))
        if nx > 0:
            for p in args.ranks:
                config = (k, nx, ny, nz * p, p)
                if config not in configs:
                    configs.append(config)
    meta = metadata(args.repeats, steps=args.steps, effects=args.effects, configs=len(configs))
    runs: dict[tuple, list[Timing]] = {c: [] for c in configs}
    for r in range(args.repeats):
        wait_for_idle(meta, args.wait_idle)
        sample_load(meta)
        for c in rotated(configs, r):
            k, cx, cy, cz, p = c
            runs[c].append(run_lammps(SCENE, {"nx": cx, "ny": cy, "nz": cz, "steps": args.steps, "check": 0,
                                              "neigh_every": k, "pairfile": OURS, "effects": args.effects}, np=p))
        print(f"repeat {r + 1}/{args.repeats} done (load {meta['load_during'][-1]:.2f})", flush=True)

    def entry(c: tuple) -> dict:
        ts = runs[c]
        atoms, steps = ts[0].atoms, ts[0].steps
        loop = [t.loop_seconds for t in ts]
        return {"neigh_every": c[0], "cells": list(c[1:4]), "ranks": c[4], "atoms": atoms, "steps": steps,
                "loop_seconds": loop, "median_loop_seconds": statistics.median(loop),
                "us_per_atom_step": statistics.median(loop) / (atoms * steps) * 1e6,
                "pair_us_per_atom_step": statistics.median(t.pair_seconds for t in ts) / (atoms * steps) * 1e6,
                "neighbor_builds": ts[0].neighbor_builds,
                "share_percent": {s: statistics.median(100 * t.sections.get(s, 0.0) / t.loop_seconds for t in ts)
                                  for s in SECTIONS}}

    def paired(a: tuple, b: tuple, of: str = "loop") -> float:
        """median over repeats of time(a) / time(b) (loop or pair time)"""
        get = (lambda t: t.loop_seconds) if of == "loop" else (lambda t: t.pair_seconds)
        return statistics.median(get(x) / get(y) for x, y in zip(runs[a], runs[b]))

    results = {"strong": [], "weak": []}
    lines = []
    for k in args.neigh_every:
        base = (k, args.strong, args.strong, args.strong, args.ranks[0])
        rebuild = "rebuild on displacement" if k == 0 else f"rebuild every {k} steps"
        lines += [f"\nstrong scaling, {args.strong}^3 = {runs[base][0].atoms} spheres, {args.steps} steps, {rebuild}; "
                  f"medians of {args.repeats} interleaved repeats", "",
                  "| ranks | loop µs/atom-step | speed-up (loop) | speed-up (pair) | Pair % | Neigh % | Comm % | "
                  "Modify % | Other+Output % | neighbour builds |", "|---|---|---|---|---|---|---|---|---|---|"]
        for p in args.ranks:
            c = (k, args.strong, args.strong, args.strong, p)
            e = entry(c)
            e["speedup"] = paired(base, c)
            e["pair_speedup"] = paired(base, c, "pair")
            results["strong"].append(e)
            sh = e["share_percent"]
            lines.append(f"| {p} | {e['us_per_atom_step']:.3f} | {e['speedup']:.2f} | {e['pair_speedup']:.2f} | "
                         f"{sh['Pair']:.1f} | {sh['Neigh']:.1f} | {sh['Comm']:.1f} | {sh['Modify']:.1f} | "
                         f"{sh['Other'] + sh['Output']:.1f} | {e['neighbor_builds']} |")
        if nx > 0:
            base = (k, nx, ny, nz * args.ranks[0], args.ranks[0])
            lines += [f"\nweak scaling, {nx} x {ny} x {nz} cells = {nx * ny * nz} spheres per rank, {rebuild}", "",
                      "| ranks | spheres | loop µs/atom-step | efficiency | Pair % | Neigh % | Comm % | Modify % |",
                      "|---|---|---|---|---|---|---|---|"]
            for p in args.ranks:
                c = (k, nx, ny, nz * p, p)
                e = entry(c)
                e["efficiency"] = paired(base, c)
                results["weak"].append(e)
                sh = e["share_percent"]
                lines.append(f"| {p} | {e['atoms']} | {e['us_per_atom_step']:.3f} | {e['efficiency']:.2f} | "
                             f"{sh['Pair']:.1f} | {sh['Neigh']:.1f} | {sh['Comm']:.1f} | {sh['Modify']:.1f} |")
    finish_metadata(meta, runs[configs[0]][0].lammps_version)
    lines.append(f"\n{meta['date']}, git {meta['git']}, LAMMPS {meta['lammps']}, host {meta['host']}; "
                 f"{load_summary(meta)}")
    print("\n".join(lines))
    write_json(args.json, meta, results)


if __name__ == "__main__":
    main()
