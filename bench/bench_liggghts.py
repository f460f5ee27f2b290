#!/usr/bin/env python3
"""Cost of jkr/marshall in LIGGGHTS (issue 11 item 6): pair time per contact-step on one packing, against
LIGGGHTS's own models and against adpack's LAMMPS plugin.

The packing: a periodic simple-cubic lattice of n^3 spheres (r = 1 um, spacing 2r - 2 nm: every sphere has
its 6 neighbours at about the JKR equilibrium overlap), so every engine and model sees exactly 3 n^3
contacts. The spheres get velocities (three shear ramps, up to 1 mm/s) and are not integrated, so the contacts stay put
and the tangential springs load and saturate: the run measures the contact loop alone. Explicit neighbour
skin and `units box` everywhere (LIGGGHTS's SI default skin is 1 mm, which for a periodic micrometre box
means millions of ghost images).

    python3 bench/bench_liggghts.py [--n 16] [--steps 1000] [--repeat 3]   (from the repository root,
                                                                             after scripts/setup.sh)
Prints one line per case: ns per contact-step (the fastest of --repeat runs) and the ratio to
jkr/marshall with every effect in LIGGGHTS.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RADIUS = 1e-6
SPACING = 2 * RADIUS - 2e-9
MATERIAL = {"E": 1e9, "nu": 0.3, "w": 0.03, "e": 0.7, "mu": 0.3, "theta": 0.01}

LIGGGHTS_CASES = {
    "LIGGGHTS jkr/marshall, all effects":
        "model jkr/marshall tangential jkr/marshall rolling_friction jkr/marshall",
    "LIGGGHTS jkr/marshall, Hertz only":
        "model jkr/marshall tangential off rolling_friction off adhesion off damping off twisting off",
    "LIGGGHTS hertz tangential history cohesion sjkr rolling_friction cdt":
        "model hertz tangential history cohesion sjkr rolling_friction cdt",
    "LIGGGHTS hertz tangential history":
        "model hertz tangential history",
}
LAMMPS_CASES = {
    "LAMMPS plugin jkr/marshall, all effects": "",
    "LAMMPS plugin jkr/marshall, Hertz only": "adhesion off damping off sliding off rolling off twisting off",
}


def run_tail(side: float, steps: int) -> str:
    """The end of both engines' inputs: neighbor list, the same initial velocity ramps, timestep and run."""
    return f"""neighbor {0.2 * RADIUS!r} bin
neigh_modify delay 0
velocity all ramp vx -1e-3 1e-3 z 0 {side!r} sum yes units box
velocity all ramp vy -1e-3 1e-3 x 0 {side!r} sum yes units box
velocity all ramp vz -1e-3 1e-3 y 0 {side!r} sum yes units box
timestep 1e-11
run {steps}
"""


def liggghts_input(n: int, steps: int, model: str) -> str:
    m = MATERIAL
    side = n * SPACING
    return f"""units si
atom_style granular
atom_modify map array
boundary p p p
newton off
communicate single vel yes
region box block 0 {side!r} 0 {side!r} 0 {side!r} units box
create_box 1 box
hard_particles yes
lattice sc {SPACING!r}
create_atoms 1 box
set atom * diameter {2 * RADIUS!r} density 2500
fix m1 all property/global youngsModulus peratomtype {m['E']!r}
fix m2 all property/global poissonsRatio peratomtype {m['nu']!r}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {m['e']!r}
fix m4 all property/global coefficientFriction peratomtypepair 1 {m['mu']!r}
fix m5 all property/global workOfAdhesion peratomtypepair 1 {m['w']!r}
fix m6 all property/global criticalRollingAngle peratomtypepair 1 {m['theta']!r}
fix m7 all property/global coefficientRollingFriction peratomtypepair 1 0.1
fix m8 all property/global cohesionEnergyDensity peratomtypepair 1 1e5
pair_style gran {model}
pair_coeff * *
{run_tail(side, steps)}"""


def lammps_input(n: int, steps: int, keywords: str) -> str:
    m = MATERIAL
    side = n * SPACING
    words = " ".join(f"{k} {v!r}" for k, v in m.items())
    return f"""units si
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
newton off
region box block 0 {side!r} 0 {side!r} 0 {side!r} units box
create_box 1 box
lattice sc {SPACING!r}
create_atoms 1 box
set type 1 diameter {2 * RADIUS!r}
set type 1 density 2500
plugin load {REPO / 'build' / 'adpackplugin.so'}
pair_style jkr/marshall {keywords}
pair_coeff * * {words}
{run_tail(side, steps)}"""


def run(binary: Path, text: str, workdir: Path) -> str:
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.bench").write_text(text)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run([str(binary), "-in", "in.bench", "-echo", "none"], cwd=workdir, env=env,
                          capture_output=True, text=True, timeout=3600)
    if proc.returncode != 0 or "ERROR" in proc.stdout:
        raise SystemExit(f"{binary} failed in {workdir}:\n" + (proc.stdout + proc.stderr)[-2000:])
    return proc.stdout


def pair_seconds(output: str) -> float:
    liggghts = re.search(r"^Pair\s+time \(%\) = (\S+)", output, re.M)
    if liggghts:
        return float(liggghts.group(1))
    lammps = re.search(r"^Pair\s*\|\s*\S+\s*\|\s*(\S+)", output, re.M)  # min | avg | max ...
    if lammps:
        return float(lammps.group(1))
    raise SystemExit("no pair time in the output:\n" + output[-2000:])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=16, help="lattice side: n^3 spheres, 3 n^3 contacts")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3, help="runs per case; the fastest counts")
    args = parser.parse_args()
    contacts = 3 * args.n**3
    liggghts, lmp = REPO / "build" / "liggghts", REPO / "build" / "lmp"
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, model in LIGGGHTS_CASES.items():
            results[name] = min(pair_seconds(run(liggghts, liggghts_input(args.n, args.steps, model), Path(tmp) / name.replace(" ", "_").replace("/", "_")))
                                for _ in range(args.repeat))
        for name, keywords in LAMMPS_CASES.items():
            results[name] = min(pair_seconds(run(lmp, lammps_input(args.n, args.steps, keywords), Path(tmp) / name.replace(" ", "_").replace("/", "_")))
                                for _ in range(args.repeat))
    reference = results["LIGGGHTS jkr/marshall, all effects"]
    print(f"{args.n ** 3} spheres, {contacts} contacts, {args.steps} steps, 1 rank, fastest of {args.repeat}:")
    for name, seconds in results.items():
        print(f"  {name:<72s} {seconds / (contacts * args.steps) * 1e9:8.1f} ns/contact-step  "
              f"({seconds / reference:.2f} x)")


if __name__ == "__main__":
    main()
