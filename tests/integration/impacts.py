"""Many independent head-on impacts in one LAMMPS run, and a bisection on impact speed built on it.

Each impact is a pair of spheres approaching along x (relative speed V), or one sphere falling onto the
wall z = 0 (speed V). Impacts sit far apart, so they never interact; after the run, an impact whose
partners are still within r_i + r_j + (break distance) is stuck, otherwise it bounced.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scene import RADIUS, header, read_last_dump

SPACING = 12 * RADIUS  # between impacts (larger than any cutoff)
START_GAP = 1e-11  # m, gap before contact (a fraction of delta_C, so the contact forms during the run)


@dataclass
class ImpactType:
    """An atom type taking part in impacts: its radius, density and whether it hits the wall."""

    type: int
    radius: float
    density: float
    wall: bool = False
    partner_type: int = 0  # type of the second sphere of a pair (0: the same type)


def impact_grid(kinds: list[ImpactType], speeds: list[list[float]]) -> tuple[int, int]:
    """(columns, rows) of the grid the pair impacts fill; one row holds all the wall impacts."""
    count = sum(len(s) for s, k in zip(speeds, kinds) if not k.wall)
    wall_count = sum(len(s) for s, k in zip(speeds, kinds) if k.wall)
    columns = max(int(np.ceil(np.sqrt(max(count, 1)))), wall_count)
    return columns, int(np.ceil(count / columns))


def impact_places(kinds: list[ImpactType], speeds: list[list[float]], columns: int, zbase: float):
    """(kind index, kind, speed, first atom id, y, z) of each impact in creation order: wall impacts one
    atom each along y (z None), pair impacts two atoms each on the grid above zbase."""
    atom_id = slot = wall_slot = 0
    for kind_index, (kind, kind_speeds) in enumerate(zip(kinds, speeds)):
        for v in kind_speeds:
            if kind.wall:
                yield kind_index, kind, v, atom_id + 1, wall_slot * SPACING, None
                wall_slot += 1
                atom_id += 1
            else:
                yield kind_index, kind, v, atom_id + 1, (slot % columns) * SPACING, zbase + (slot // columns) * SPACING
                slot += 1
                atom_id += 2


def impact_script(
    kinds: list[ImpactType],
    speeds: list[list[float]],
    pair_style: str,
    coeffs: str,
    wall_fix: str,
    dt: float,
    steps: int,
    offset: float = 0.0,
    dump_every: int = 0,
) -> tuple[str, list[tuple[int, int, int, float]]]:
    """Input text and the impacts as (kind index, atom id 1, atom id 2 or 0 for the wall, speed).
    `offset` shifts the second sphere of each pair by offset * radius along z (oblique impact);
    `dump_every` > 0 writes the trajectory to traj.dump."""
    # pair impacts fill a grid in the y-z plane above z = zbase; wall impacts one row at z ~ r
    columns, rows = impact_grid(kinds, speeds)
    zbase = 4 * RADIUS  # lowest pair row; wall impacts start just above z = 0
    box = (-6 * RADIUS, 6 * RADIUS, -SPACING, columns * SPACING, 0.0, zbase + (rows + 1) * SPACING)
    lines = [header(box, ntypes=max(max(k.type, k.partner_type) for k in kinds))]
    impacts = []
    settings = []
    for kind_index, kind, v, atom_id, y, z in impact_places(kinds, speeds, columns, zbase):
        if kind.wall:
            lines.append(f"create_atoms {kind.type} single 0 {y!r} {kind.radius + START_GAP!r}")
            settings.append(f"set atom {atom_id} vz {-v!r}")
            impacts.append((kind_index, atom_id, 0, v))
        else:
            # centres 2r + START_GAP apart, the second one offset * r higher
            half = 0.5 * np.sqrt((2 * kind.radius + START_GAP) ** 2 - (offset * kind.radius) ** 2)
            lines.append(f"create_atoms {kind.type} single {-float(half)!r} {y!r} {z!r}")
            lines.append(
                f"create_atoms {kind.partner_type or kind.type} single {float(half)!r} {y!r} "
                f"{z + offset * kind.radius!r}"
            )
            settings.append(f"set atom {atom_id} vx {0.5 * v!r}")
            settings.append(f"set atom {atom_id + 1} vx {-0.5 * v!r}")
            impacts.append((kind_index, atom_id, atom_id + 1, v))
    for kind in kinds:
        for atom_type in {kind.type, kind.partner_type or kind.type}:
            lines.append(f"set type {atom_type} diameter {2 * kind.radius!r}")
            lines.append(f"set type {atom_type} density {kind.density!r}")
    lines += settings
    lines.append(pair_style)
    lines.append(coeffs)
    wall_types = " ".join(str(k.type) for k in kinds if k.wall)
    if wall_types:
        lines.append(f"group wallhitters type {wall_types}")
        lines.append(f"fix wall wallhitters wall/jkr/marshall zplane 0 NULL {wall_fix}")
    lines += [
        f"neighbor {0.2 * RADIUS!r} bin",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
    ]
    if dump_every:
        lines += [
            f"dump traj all custom {dump_every} traj.dump id type x y z vx vy vz",
            "dump_modify traj format float %.17g sort id",
        ]
    lines += [
        f"run {steps}",
        "write_dump all custom final.dump id type x y z vx vy vz modify format float %.17g",
    ]
    return "\n".join(lines) + "\n", impacts


def stuck_flags(workdir: Path, impacts, kinds: list[ImpactType], break_distances: list[float]) -> list[bool]:
    """True for each impact whose partners are still in contact range after the run."""
    atoms = read_last_dump(workdir / "final.dump")
    position = {int(row[0]): row[2:5] for row in atoms}
    flags = []
    for kind_index, id1, id2, _ in impacts:
        kind = kinds[kind_index]
        if id2 == 0:
            separation = position[id1][2] - kind.radius  # centre height minus radius
        else:
            separation = np.linalg.norm(position[id2] - position[id1]) - 2 * kind.radius
        flags.append(separation < break_distances[kind_index])
    return flags


def bracket_from(speeds: list[float], stuck: list[bool]) -> tuple[float, float]:
    """(highest stuck speed, lowest bouncing speed); requires sticking below and bouncing above."""
    order = np.argsort(speeds)
    v = np.asarray(speeds)[order]
    s = np.asarray(stuck)[order]
    if s.all() or not s.any():
        raise AssertionError(f"no transition between {v[0]:.4g} and {v[-1]:.4g} m/s (stuck: {s.tolist()})")
    first_bounce = int(np.argmin(s))
    if s[first_bounce:].any():
        raise AssertionError(f"sticking is not monotonic in speed: {list(zip(v.tolist(), s.tolist()))}")
    return float(v[first_bounce - 1]), float(v[first_bounce])


def bisect_critical_speeds(run_round, brackets: list[tuple[float, float]], per_round: int, rounds: int):
    """Shrinks each (low, high) speed bracket `rounds` times by evaluating `per_round` speeds in it
    (geometrically spaced); run_round(speed lists) -> stuck flag lists. Returns the final brackets."""
    for _ in range(rounds):
        speed_lists = [[float(v) for v in np.geomspace(lo, hi, per_round)] for lo, hi in brackets]
        stuck_lists = run_round(speed_lists)
        brackets = [bracket_from(s, f) for s, f in zip(speed_lists, stuck_lists)]
    return brackets


def round_runner(
    tmp_path: Path, engine, kinds: list[ImpactType], break_distances: list[float], make_script, flags_of=None
):
    """run_round for bisect_critical_speeds: each round in tmp_path/round<n>, make_script(speed lists) ->
    (input text, impacts) run by engine.run(text, workdir), flags_of(workdir, impacts, kinds, break distances)
    (default stuck_flags) grouped per kind."""
    flags_of = flags_of or stuck_flags
    counter = iter(range(100))

    def run_round(speed_lists):
        workdir = tmp_path / f"round{next(counter)}"
        script, impacts = make_script(speed_lists)
        engine.run(script, workdir)
        flags = flags_of(workdir, impacts, kinds, break_distances)
        per_kind = [[] for _ in kinds]
        for (kind_index, *_), flag in zip(impacts, flags):
            per_kind[kind_index].append(flag)
        return per_kind

    return run_round
