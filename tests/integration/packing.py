"""A small adhesive packing: 216 polydisperse spheres on a lattice, thrown at each other and at the wall
z = 0 with random velocities, in a box periodic in x and y (walls at both z ends). Used to check that
newton on/off, 1 or 2 MPI ranks and a restart in the middle give the same trajectory.
"""

from __future__ import annotations

import numpy as np
from scene import RADIUS, header, material_words

CELLS = 6  # per direction
SPACING = 2.01 * RADIUS  # initial gaps 0.01 .. 0.02 r: collisions start within a few hundred steps
BOX_XY = CELLS * SPACING
BOX_Z = (CELLS + 2) * SPACING
DT = 2e-10  # s: ~ Rayleigh time / 43, t_c(1 m/s) / 160
SEED = 20260704


def particles() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions, radii and velocities (fixed seed)."""
    rng = np.random.default_rng(SEED)
    grid = (np.arange(CELLS) + 0.5) * SPACING
    x, y, z = np.meshgrid(grid, grid, grid, indexing="ij")
    positions = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    radii = RADIUS * rng.uniform(0.995, 1.0, len(positions))
    # speeds around the sticking velocity (0.2 m/s undamped, 0.95 m/s for e = 0.5): most contacts hold
    velocities = rng.uniform(-0.15, 0.15, positions.shape)
    velocities[:, 2] -= 0.1  # towards the wall
    return positions, radii, velocities


def packing_script(
    newton: str,
    steps: int,
    restart_file: str | None = None,
    e: float = 0.5,
    skin: float = 0.02 * RADIUS,
    model_keywords: str = "",
) -> str:
    positions, radii, velocities = particles()
    lines = [
        header((0.0, BOX_XY, 0.0, BOX_XY, 0.0, BOX_Z), boundary="p p f", newton=newton, extra_atom_modify="sort 0 0")
    ]
    for p in positions.tolist():
        lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}")
    for k, (r, v) in enumerate(zip(radii.tolist(), velocities.tolist()), start=1):
        lines.append(f"set atom {k} diameter {2 * r!r} density 2500 vx {v[0]!r} vy {v[1]!r} vz {v[2]!r}")
    lines += [
        f"pair_style jkr/marshall {model_keywords}".rstrip(),
        f"pair_coeff * * {material_words(e=e)}",
        *wall_and_run_lines(steps, restart_file, e, skin, model_keywords),
    ]
    return "\n".join(lines) + "\n"


def wall_and_run_lines(
    steps: int, restart_file: str | None, e: float, skin: float = 0.02 * RADIUS, model_keywords: str = ""
) -> list[str]:
    lines = [
        f"fix walls all wall/jkr/marshall zplane 0.0 {BOX_Z!r} {material_words(e=e)} {model_keywords}".rstrip(),
        # by default a thin skin, so that lists are rebuilt (and histories handed over, atoms exchanged)
        # every few hundred steps
        f"neighbor {skin!r} bin",
        "neigh_modify every 1 delay 0 check yes",
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        "compute contacts all pair/local p7",
        "thermo 500",
        f"run {steps}",
        "write_dump all custom final.dump id xu yu zu vx vy vz modify format float %.17g",
        "dump states all local 1 contacts.dump c_contacts",
        "run 0",
    ]
    if restart_file:
        lines.insert(lines.index(f"run {steps}") + 1, f"write_restart {restart_file}")
    return lines


def continuation_script(newton: str, steps: int, restart_file: str, e: float = 0.5, wall_keywords: str = "") -> str:
    """Reads the restart file and runs on (the pair style and its coefficients come from the file; the
    wall fix is defined again, with ``wall_keywords``)."""
    return (
        "\n".join(
            [
                "plugin load ${plugin}",
                f"read_restart {restart_file}",
                "comm_modify vel yes",
                f"newton {newton}",
                *wall_and_run_lines(steps, None, e, model_keywords=wall_keywords),
            ]
        )
        + "\n"
    )
