"""Many independent head-on impacts in one LIGGGHTS run (the twin of tests/integration/impacts.py): pairs
of spheres approaching along x at relative speed V, or one sphere falling onto the wall z = 0 at V. The
impacts sit far apart; after the run an impact whose partners are still within r_i + r_j + (break
distance) is stuck."""

from __future__ import annotations

import numpy as np
from decks import header, materials, model
from impacts import SPACING, START_GAP, ImpactType, impact_grid, impact_places
from scene import RADIUS, read_last_dump


def impact_script(
    kinds: list[ImpactType],
    speeds: list[list[float]],
    settings: str,
    material: dict,
    dt: float,
    steps: int,
    sliding: bool = True,
    rolling: bool = True,
    processors: str = "",
):
    """Input text and the impacts as (kind index, id 1, id 2 or 0 for the wall, speed). `material` holds the
    per-type / per-pair lists of decks.materials; each wall-hitting type meets a wall of its own type."""
    columns, rows = impact_grid(kinds, speeds)
    zbase = 4 * RADIUS
    ntypes = max(k.type for k in kinds)
    box = (-6 * RADIUS, 6 * RADIUS, -SPACING, columns * SPACING, -RADIUS, zbase + (rows + 1) * SPACING)
    lines = [
        header(box, ntypes, processors),
        materials(ntypes, **material),
        f"pair_style gran {model(sliding, rolling, settings)}",
        "pair_coeff * *",
    ]
    impacts, sets = [], []
    for kind_index, kind, v, atom_id, y, z in impact_places(kinds, speeds, columns, zbase):
        if kind.wall:
            lines.append(f"create_atoms {kind.type} single 0 {y!r} {kind.radius + START_GAP!r} units box")
            sets.append(f"set atom {atom_id} vz {-v!r}")
            impacts.append((kind_index, atom_id, 0, v))
        else:
            half = 0.5 * (2 * kind.radius + START_GAP)
            lines.append(f"create_atoms {kind.type} single {-half!r} {y!r} {z!r} units box")
            lines.append(f"create_atoms {kind.type} single {half!r} {y!r} {z!r} units box")
            sets.append(f"set atom {atom_id} vx {0.5 * v!r}")
            sets.append(f"set atom {atom_id + 1} vx {-0.5 * v!r}")
            impacts.append((kind_index, atom_id, atom_id + 1, v))
    for kind in kinds:
        lines.append(f"set type {kind.type} diameter {2 * kind.radius!r} density {kind.density!r}")
    lines += sets
    for kind in kinds:
        if kind.wall:
            lines.append(f"group hit{kind.type} type {kind.type}")
            lines.append(
                f"fix wall{kind.type} hit{kind.type} wall/gran {model(sliding, rolling)} "
                f"primitive type {kind.type} zplane 0.0 {settings}"
            )
    lines += [
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"run {steps}",
        "dump final all custom 1 final.dump id type x y z vx vy vz",
        'dump_modify final format "%d %d %.17g %.17g %.17g %.17g %.17g %.17g"',
        "run 0",
    ]
    return "\n".join(lines) + "\n", impacts


def final_state(workdir):
    atoms = read_last_dump(workdir / "final.dump")
    return {int(row[0]): row[2:8] for row in atoms}


def stuck_flags(workdir, impacts, kinds, break_distances) -> list[bool]:
    state = final_state(workdir)
    flags = []
    for kind_index, id1, id2, _ in impacts:
        kind = kinds[kind_index]
        if id2 == 0:
            separation = state[id1][2] - kind.radius
        else:
            separation = np.linalg.norm(state[id2][:3] - state[id1][:3]) - 2 * kind.radius
        flags.append(separation < break_distances[kind_index])
    return flags
