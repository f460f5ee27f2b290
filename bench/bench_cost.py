"""What each effect costs, and jkr/marshall against LAMMPS's own granular pair styles.

Scene: bench/lattice_box.lmp (an overcompressed periodic simple-cubic packing: every sphere keeps 6
contacts, so every style evaluates the same contacts). All variants run interleaved, repeat by
repeat, so machine noise hits them alike; the table gives medians and ratios to jkr/marshall with
everything on.

    .venv/bin/python bench/bench_cost.py [--n 10] [--steps 1000] [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics

from lammps_timing import REPO, run_lammps

SCENE = REPO / "bench" / "lattice_box.lmp"
OURS = str(REPO / "bench" / "pair_jkr_marshall.lmp")

#: label -> variables for lattice_box.lmp
VARIANTS: dict[str, dict[str, str]] = {
    "jkr/marshall: Hertz only (all effects off)": {
        "pairfile": OURS, "effects": "adhesion off damping off sliding off rolling off twisting off"},
    "jkr/marshall: adhesion": {
        "pairfile": OURS, "effects": "damping off sliding off rolling off twisting off"},
    "jkr/marshall: adhesion + damping": {
        "pairfile": OURS, "effects": "sliding off rolling off twisting off"},
    "jkr/marshall: + sliding": {"pairfile": OURS, "effects": "sliding on rolling off twisting off"},
    "jkr/marshall: + sliding + rolling": {"pairfile": OURS, "effects": "sliding on rolling on twisting off"},
    "jkr/marshall: all effects": {"pairfile": OURS, "effects": "sliding on rolling on twisting on"},
    "pair granular jkr+mindlin+sds+marshall": {"pairfile": str(REPO / "bench" / "pair_granular_jkr.lmp")},
    "gran/hooke/history (no adhesion)": {"pairfile": str(REPO / "bench" / "pair_gran_hooke_history.lmp")},
}
REFERENCE = "jkr/marshall: all effects"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10, help="lattice cells per side (n^3 spheres)")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    pair_times: dict[str, list[float]] = {k: [] for k in VARIANTS}
    loop_times: dict[str, list[float]] = {k: [] for k in VARIANTS}
    atoms = 0
    for _ in range(args.repeats):
        for label, variables in VARIANTS.items():
            t = run_lammps(SCENE, {**variables, "n": args.n, "steps": args.steps})
            pair_times[label].append(t.pair_seconds)
            loop_times[label].append(t.loop_seconds)
            atoms = t.atoms
    contacts = 3 * atoms  # simple cubic, periodic: 3 contacts per sphere
    ref = statistics.median(pair_times[REFERENCE])
    print(f"{atoms} spheres, {contacts} contacts, {args.steps} steps, medians of {args.repeats} repeats, 1 rank")
    print(f"{'variant':45s} {'pair s':>8s} {'loop s':>8s} {'ns/contact-step':>16s} {'pair / ours-all':>16s}")
    for label in VARIANTS:
        pair = statistics.median(pair_times[label])
        loop = statistics.median(loop_times[label])
        per_contact = pair / (contacts * args.steps) * 1e9
        print(f"{label:45s} {pair:8.3f} {loop:8.3f} {per_contact:16.1f} {pair / ref:16.2f}")


if __name__ == "__main__":
    main()
