"""Ideal ballistic deposition (vertical hit-and-stick) of equal spheres, as a run folder `adpack analyze` reads.

The reference packing for the high-Ad limit (docs/notes/reproduction-findings.md, finding 6): each sphere falls
straight down at a uniform random (x, y) of a periodic L x L box and stops where it first touches a sphere or the floor; nothing
moves afterwards. The contacts are given the JKR equilibrium overlap of the default material (0.0022 r_p) so that
the seed's geometric contact rule (centre distance < r_i + r_j) counts them.

    .venv/bin/python bench/ballistic_deposition.py --N 1000 --seed 1 --out runs/bd-1
    .venv/bin/adpack analyze runs/bd-1 --no-figures
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

#: a contact's overlap, in r_p: about the JKR equilibrium overlap of the decks' default material (1.2 delta_C)
OVERLAP = 0.0022


def deposit(n: int, rp: float, box: float, rng: np.random.Generator) -> np.ndarray:
    """Centres (n, 3) of n spheres of radius rp dropped one by one onto the floor z = 0."""
    touch = 2.0 * rp * (1.0 - 0.5 * OVERLAP)
    centres = np.zeros((n, 3))
    for k in range(n):
        x, y = rng.uniform(0.0, box, 2)
        z = rp * (1.0 - 0.5 * OVERLAP)  # resting on the floor
        if k:
            dx = centres[:k, 0] - x
            dy = centres[:k, 1] - y
            dx -= box * np.round(dx / box)
            dy -= box * np.round(dy / box)
            h2 = dx * dx + dy * dy
            below = h2 < touch * touch
            if below.any():
                z = max(z, float(np.max(centres[:k][below, 2] + np.sqrt(touch * touch - h2[below]))))
        centres[k] = x, y, z
    return centres


def write_run(folder: Path, centres: np.ndarray, rp: float, box: float, params: dict) -> None:
    """final_atoms.dump (the deposition deck's columns) and params.json in `folder`."""
    folder.mkdir(parents=True, exist_ok=False)
    top = float(centres[:, 2].max() + 2.0 * rp)
    lines = [
        "ITEM: TIMESTEP",
        "0",
        "ITEM: NUMBER OF ATOMS",
        str(len(centres)),
        "ITEM: BOX BOUNDS pp pp ff",
        f"0 {box!r}",
        f"0 {box!r}",
        f"0 {top!r}",
        "ITEM: ATOMS id type x y z radius vx vy vz c_contact",
    ]
    lines += [f"{k + 1} 1 {float(x)!r} {float(y)!r} {float(z)!r} {rp!r} 0 0 0 0" for k, (x, y, z) in enumerate(centres)]
    (folder / "final_atoms.dump").write_text("\n".join(lines) + "\n")
    (folder / "params.json").write_text(json.dumps(params, indent=1) + "\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--N", type=int, default=1000)
    parser.add_argument("--rp", type=float, default=1e-6, help="sphere radius [m]")
    parser.add_argument("--L_rp", type=float, default=20.0, help="box side in radii (the deck's default)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=Path, required=True, help="run folder to create (must not exist)")
    args = parser.parse_args()
    if args.N < 1 or not args.rp > 0 or not args.L_rp > 2:
        raise SystemExit("ballistic_deposition: need --N >= 1, --rp > 0 and --L_rp > 2")
    if args.out.exists():
        raise SystemExit(f"ballistic_deposition: {args.out} exists; give a new folder")
    box = args.L_rp * args.rp
    centres = deposit(args.N, args.rp, box, np.random.default_rng(args.seed))
    # the parameters `adpack analyze` reads; U0 and w give the paper's Ad = 48 row (hit-and-stick is its limit)
    params = {"scene": "ballistic_deposition", "N": args.N, "rp": args.rp, "rho": 2500, "U0": 0.5, "w": 0.03,
              "L": box, "L_rp": args.L_rp, "seed": args.seed, "Ad": 0.03 / (2 * 2500 * 0.25 * 0.5 * args.rp)}
    write_run(args.out, centres, args.rp, box, params)
    print(f"ballistic_deposition: {args.N} spheres, top centre {centres[:, 2].max() / args.rp:.1f} rp -> {args.out}")


if __name__ == "__main__":
    main()
