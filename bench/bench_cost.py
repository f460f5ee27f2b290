"""What each effect costs, and jkr/marshall against LAMMPS's own granular styles (pair and wall).

Pair scene: bench/lattice_box.lmp, an overcompressed periodic simple-cubic packing (overlap delta0 =
2 nm per contact, about 1.1 delta_C): every sphere keeps its 6 contacts, 3 per sphere, and the neighbour
lists hold exactly these pairs (cutoff + skin < sqrt(2) x spacing), so every style evaluates the same
contacts. Each run verifies it: at every thermo output (5 per run) the scene prints the number of
geometric contacts (centre distance <= r_i + r_j) and the smallest overlap of any pair; a run counts only
if all 3 n^3 contacts are compressed at every sample (then each style treats them as touching: JKR styles
because delta > 0, gran/hooke/history because r < r_i + r_j).

Wall scene: bench/wall_layer.lmp, one layer of spheres pressed into the plane z = 0 by delta0 and held
there (fix setforce on z after the wall fix), one wall contact per sphere; the wall's time is the Modify
time minus that of the same scene without a wall, in the same repeat.

The peers: pair granular jkr + mindlin + sds + marshall (bench/pair_granular_jkr.lmp), pair granular
hertz/material + mindlin (bench/pair_granular_hertz.lmp), gran/hooke/history, and the same models as
fix wall/gran. Same moduli (E = 1 GPa, nu = 0.3, E_eff = E / (2 (1 - nu^2)) in all Hertz/JKR styles),
w = 2 gamma = 0.03 J/m^2, mu = 0.3.

All variants of one size run interleaved, repeat by repeat, each repeat starting at a different variant
(cyclic shift), so machine noise and drift hit them alike. Reported: median time per atom-step [us] of
the Pair section (wall: of the wall fix) and, for each peer, the median over repeats of the ratio
variant / peer within the same repeat. Writes --json (default bench/results_cost.json).

    .venv/bin/python bench/bench_cost.py [--sizes 10 24] [--wall-sizes 32 118] [--effects named|all]
        [--events step [exact]] [--repeats 3] [--steps auto] [--scenes pair wall] [--json bench/results_cost.json]

--events step exact runs every jkr/marshall variant with both integrators (pair style keyword events,
physics.md §3.1): the scenes' contacts never form or break, so `exact` costs here what it costs between
events, the damping rate of (4.5) and its history slot.
"""

from __future__ import annotations

import argparse
import itertools
import math
import statistics
from dataclasses import dataclass
from pathlib import Path

from lammps_timing import (REPO, Timing, finish_metadata, load_summary, metadata, rotated, run_lammps,
                           sample_load, write_json)

BENCH = REPO / "bench"
DELTA0 = 2e-9  # the scenes' overlap per contact [m]
EFFECTS = ("adhesion", "damping", "sliding", "rolling", "twisting")
SHORT = {"damping": "damp", "sliding": "slide", "rolling": "roll", "twisting": "twist"}

#: the effect combinations of --effects named; Hertz + damping + sliding is the twin of granular hertz+mindlin
NAMED = [(0, 0, 0, 0, 0), (0, 1, 1, 0, 0), (1, 1, 0, 0, 0), (1, 1, 1, 0, 0), (1, 1, 1, 1, 0), (1, 1, 1, 1, 1)]
FULL = (1, 1, 1, 1, 1)
HERTZ_ONLY = (0, 0, 0, 0, 0)
ADHESION_DAMPING = (1, 1, 0, 0, 0)

#: peer key -> (label, pair snippet, wall snippet)
PEERS = {
    "granular-jkr": ("LAMMPS granular jkr+mindlin+sds+marshall", "pair_granular_jkr.lmp", "wall_granular_jkr.lmp"),
    "granular-hertz": ("LAMMPS granular hertz/material+mindlin", "pair_granular_hertz.lmp",
                       "wall_granular_hertz.lmp"),
    "hooke-history": ("LAMMPS gran/hooke/history", "pair_gran_hooke_history.lmp", "wall_gran_hooke_history.lmp"),
}
#: the targets of issue 12: (variant, peer, largest ratio)
TARGETS = [(FULL, "granular-jkr", 0.5), (HERTZ_ONLY, "hooke-history", 0.8), (ADHESION_DAMPING, "hooke-history", 1.5)]


def effect_key(flags: tuple[int, ...], events: str = "step") -> str:
    base = "JKR" if flags[0] else "Hertz"
    key = "+".join([base] + [SHORT[name] for name, on in zip(EFFECTS[1:], flags[1:]) if on])
    return key if events == "step" else f"{key} [events {events}]"


def effect_keywords(flags: tuple[int, ...], events: str = "step") -> str:
    words = " ".join(f"{name} {'on' if on else 'off'}" for name, on in zip(EFFECTS, flags))
    return words if events == "step" else f"{words} events {events}"


@dataclass
class Variant:
    key: str
    label: str
    kind: str  # "ours" or "peer"
    variables: dict[str, str]
    flags: tuple[int, ...] | None = None
    events: str = "step"


def variants_for(scene: str, combos: list[tuple[int, ...]], events: list[str]) -> list[Variant]:
    snippet = "pairfile" if scene == "pair" else "wallfile"
    ours = "pair_jkr_marshall.lmp" if scene == "pair" else "wall_jkr_marshall.lmp"
    name = "jkr/marshall" if scene == "pair" else "wall/jkr/marshall"
    out = [Variant(effect_key(c, ev), f"{name}: {effect_key(c, ev)}", "ours",
                   {snippet: str(BENCH / ours), "effects": effect_keywords(c, ev)}, c, ev)
           for c in combos for ev in events]
    for key, (label, pair_file, wall_file) in PEERS.items():
        out.append(Variant(key, label if scene == "pair" else label.replace("granular", "wall/gran granular")
                           .replace("gran/hooke", "wall/gran hooke"), "peer",
                           {snippet: str(BENCH / (pair_file if scene == "pair" else wall_file))}))
    if scene == "wall":
        out.append(Variant("no-wall", "baseline: no wall (subtracted)", "baseline",
                           {snippet: str(BENCH / "wall_none.lmp")}))
    return out


def contact_check(scene: str, t: Timing) -> dict:
    """Whether every contact of the scene stayed compressed at every thermo sample of the run."""
    rows = t.thermo
    if scene == "pair":
        expected = 3 * t.atoms
        ok = bool(rows) and all(r["v_contacts"] == expected and r["v_fewest"] == 6 and r["v_min_overlap"] > 0
                                for r in rows)
        smallest = min((r["v_min_overlap"] for r in rows), default=math.nan)
    else:
        expected = t.atoms
        ok = bool(rows) and all(r["v_min_overlap"] > 0 for r in rows)
        smallest = min((r["v_min_overlap"] for r in rows), default=math.nan)
    return {"ok": ok, "contacts": expected, "samples": len(rows), "min_overlap_over_delta0": smallest / DELTA0}


def auto_steps(atoms: int, atom_steps: float) -> int:
    return max(200, int(round(atom_steps / atoms / 100.0)) * 100)


def measure(scene: str, n: int, variants: list[Variant], args: argparse.Namespace, meta: dict) -> dict:
    """Run all variants of one size interleaved; return the per-size results."""
    atoms = n ** 3 if scene == "pair" else n * n
    steps = args.steps or auto_steps(atoms, args.atom_steps)
    input_file = BENCH / ("lattice_box.lmp" if scene == "pair" else "wall_layer.lmp")
    runs: dict[str, list[Timing]] = {v.key: [] for v in variants}
    order: list[list[str]] = []
    for r in range(args.repeats):
        sample_load(meta)
        this_order = rotated(variants, r)
        order.append([v.key for v in this_order])
        for v in this_order:
            runs[v.key].append(run_lammps(input_file, {**v.variables, "n": n, "steps": steps}))
        print(f"  {scene} n={n}: repeat {r + 1}/{args.repeats} done (load {meta['load_during'][-1]:.2f})", flush=True)

    def seconds(key: str, k: int) -> float:
        t = runs[key][k]
        if scene == "pair":
            return t.pair_seconds
        if key == "no-wall":
            return t.sections["Modify"]
        return t.sections["Modify"] - runs["no-wall"][k].sections["Modify"]

    per_atom_step = {v.key: [seconds(v.key, k) / (atoms * steps) * 1e6 for k in range(args.repeats)]
                     for v in variants}
    results = {"atoms": atoms, "steps": steps, "contacts_per_atom": 3 if scene == "pair" else 1,
               "first_of_each_repeat": [o[0] for o in order], "variants": {}}
    lammps = runs[variants[0].key][0].lammps_version
    for v in variants:
        times = per_atom_step[v.key]
        checks = [contact_check(scene, t) for t in runs[v.key]]
        entry = {"label": v.label, "kind": v.kind, "us_per_atom_step": times,
                 "median_us_per_atom_step": statistics.median(times),
                 "median_loop_us_per_atom_step": statistics.median(t.loop_seconds / (atoms * steps) * 1e6
                                                                   for t in runs[v.key]),
                 "contacts_ok": all(c["ok"] for c in checks),
                 "min_overlap_over_delta0": min(c["min_overlap_over_delta0"] for c in checks)}
        if v.flags is not None:
            entry["effects"] = effect_keywords(v.flags, v.events)
        if v.kind != "baseline":
            entry["ratio_to"] = {p: statistics.median(a / b for a, b in zip(times, per_atom_step[p])) for p in PEERS}
        twin = effect_key(v.flags) if v.flags is not None and v.events != "step" else None
        if twin in per_atom_step:  # the same effects with events step, within the same repeats
            entry["ratio_to_step"] = statistics.median(a / b for a, b in zip(times, per_atom_step[twin]))
        results["variants"][v.key] = entry
    results["lammps"] = lammps
    return results


def report(scene: str, n: int, res: dict, repeats: int) -> list[str]:
    what = "pair time" if scene == "pair" else "wall-fix time (Modify minus the no-wall baseline)"
    lines = [f"\n{scene} scene, n = {n}: {res['atoms']} spheres, {res['contacts_per_atom'] * res['atoms']} contacts, "
             f"{res['steps']} steps, 1 rank; {what}; medians of {repeats} interleaved repeats", "",
             "| variant | µs per atom-step (min–max) | × granular jkr full | × granular hertz+mindlin | "
             "× hooke/history | contacts kept |", "|---|---|---|---|---|---|"]
    for key, e in res["variants"].items():
        if e["kind"] == "baseline":
            lines.append(f"| {e['label']} | {e['median_us_per_atom_step']:.4f} | | | | |")
            continue
        times = e["us_per_atom_step"]
        ratios = " | ".join(f"{e['ratio_to'][p]:.2f}" for p in PEERS)
        kept = f"yes (≥ {e['min_overlap_over_delta0']:.2f} δ0)" if e["contacts_ok"] else "**NO**"
        label = e["label"] + (f" (× events step {e['ratio_to_step']:.3f})" if "ratio_to_step" in e else "")
        lines.append(f"| {label} | {e['median_us_per_atom_step']:.3f} ({min(times):.3f}–{max(times):.3f}) | "
                     f"{ratios} | {kept} |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 24],
                        help="pair scene: lattice cells per side (n^3 spheres; 10 -> 1000, 24 -> 13 824)")
    parser.add_argument("--wall-sizes", type=int, nargs="+", default=[32, 118],
                        help="wall scene: spheres per side (n^2 spheres; 32 -> 1024, 118 -> 13 924)")
    parser.add_argument("--effects", choices=["named", "all"], default="named",
                        help="named: Hertz, Hertz+damp+slide, JKR+damp, +slide, +roll, full; all: the 32 combinations")
    parser.add_argument("--scenes", nargs="+", choices=["pair", "wall"], default=["pair", "wall"])
    parser.add_argument("--events", nargs="+", choices=["step", "exact"], default=["step"],
                        help="the integrators of the jkr/marshall variants (default: step)")
    parser.add_argument("--steps", type=int, default=0, help="steps per run (default: about --atom-steps / spheres)")
    parser.add_argument("--atom-steps", type=float, default=5e6, help="atom-steps per run when --steps is not given")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", type=Path, default=BENCH / "results_cost.json")
    args = parser.parse_args()

    combos = NAMED if args.effects == "named" else sorted(itertools.product((0, 1), repeat=5), key=lambda c: (sum(c), c))
    meta = metadata(args.repeats, ranks=1, effects=args.effects, events=args.events, delta0=DELTA0)
    results: dict[str, dict] = {}
    version = None
    for scene in args.scenes:
        variants = variants_for(scene, combos, args.events)
        for n in (args.sizes if scene == "pair" else args.wall_sizes):
            res = measure(scene, n, variants, args, meta)
            version = res.pop("lammps")
            results.setdefault(scene, {})[str(n)] = res
            print("\n".join(report(scene, n, res, args.repeats)), flush=True)

    targets = []
    for scene, by_size in results.items():
        for n, res in by_size.items():
            for (flags, peer, limit), events in itertools.product(TARGETS, args.events):
                entry = res["variants"].get(effect_key(flags, events))
                if entry is None:
                    continue
                ratio = entry["ratio_to"][peer]
                targets.append({"scene": scene, "atoms": res["atoms"], "variant": effect_key(flags, events),
                                "peer": peer, "ratio": ratio, "target": limit, "met": ratio <= limit})
    finish_metadata(meta, version)
    summary = ["\ntargets (issue 12; set for the pair style, shown for the wall fix too):"]
    for t in targets:
        summary.append(f"  {t['scene']:4s} {t['atoms']:6d} spheres: {t['variant']:43s} / {t['peer']:14s} = "
                     f"{t['ratio']:.2f} (target <= {t['target']}) {'met' if t['met'] else 'NOT met'}")
    summary.append(f"\n{meta['date']}, git {meta['git']}, LAMMPS {meta['lammps']}, host {meta['host']}; "
                 f"{load_summary(meta)}")
    print("\n".join(summary))
    if not all(e["contacts_ok"] for by_size in results.values() for res in by_size.values()
               for e in res["variants"].values() if e["kind"] != "baseline"):
        print("WARNING: some run lost contacts: its style did not evaluate the same contacts")
    write_json(args.json, meta, {**results, "targets": targets})


if __name__ == "__main__":
    main()
