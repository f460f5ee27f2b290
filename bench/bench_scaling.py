"""Scaling of jkr/marshall (all effects on) with the number of spheres and of MPI ranks.

Scene: bench/lattice_box.lmp. Reports time per atom-step and the parallel speed-up of 2 ranks over 1
for each size, medians over repeats, runs interleaved.

    .venv/bin/python bench/bench_scaling.py [--sizes 8 12 16] [--ranks 1 2] [--steps 500] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics

from lammps_timing import REPO, run_lammps

SCENE = REPO / "bench" / "lattice_box.lmp"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[8, 12, 16])
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--steps", type=int, default=500)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    loop: dict[tuple[int, int], list[float]] = {(n, p): [] for n in args.sizes for p in args.ranks}
    atoms: dict[int, int] = {}
    for _ in range(args.repeats):
        for n in args.sizes:
            for p in args.ranks:
                t = run_lammps(SCENE, {"n": n, "steps": args.steps,
                                       "pairfile": REPO / "bench" / "pair_jkr_marshall.lmp"}, np=p)
                loop[(n, p)].append(t.loop_seconds)
                atoms[n] = t.atoms
    print(f"{args.steps} steps, medians of {args.repeats} repeats")
    print(f"{'spheres':>8s} {'ranks':>5s} {'loop s':>8s} {'µs/atom-step':>13s} {'speed-up vs 1 rank':>19s}")
    for n in args.sizes:
        base = statistics.median(loop[(n, args.ranks[0])])
        for p in args.ranks:
            t = statistics.median(loop[(n, p)])
            print(f"{atoms[n]:8d} {p:5d} {t:8.3f} {t / (atoms[n] * args.steps) * 1e6:13.3f} {base / t:19.2f}")


if __name__ == "__main__":
    main()
