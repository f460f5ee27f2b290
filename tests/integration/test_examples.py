"""Smoke tests of the converted LAMMPS examples in examples/ (pour.flatwall, pour.drum, funnel): each input runs
as committed, from a copy in a scratch folder, with fewer particles and shorter stages (its `index`
variables), and its end state must be sound: no atom lost, every atom where its walls keep it, contacts
with the walls and necked (delta < 0) contacts between particles, and what the stage does (the drum
drags its bed round, the funnel's particles run out once the plug is gone). Each run takes seconds.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from scene import read_dump_local_frames, read_last_dump

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
# appended to each input: the contact states of all pairs at the end, for the necked-contact check
CONTACT_STATES = """
compute         states all pair/local p7
dump            states all local 1 states.dump c_states
run             0
"""


def run_example(lammps, tmp_path: Path, name: str, variables: dict[str, object], columns: int):
    """Runs examples/<name>/in.<name> with `variables`; returns its end state (<name>.final.dump), its thermo
    rows of `columns` numbers and the number of necked pair contacts at the end."""
    workdir = tmp_path / name
    workdir.mkdir(parents=True)
    script = (EXAMPLES / name / f"in.{name}").read_text() + CONTACT_STATES
    result = lammps.run(script, workdir, variables=variables)
    assert "ERROR" not in result.output
    states = read_dump_local_frames(workdir / "states.dump")[-1][1]
    necked = int((states[:, 0] == 2).sum()) if states.size else 0
    atoms = read_last_dump(workdir / f"{name}.final.dump")
    return atoms, thermo_rows(result.log(), columns), necked


def thermo_rows(log: str, columns: int) -> list[list[float]]:
    """The rows of `columns` numbers (thermo output) in a log."""
    rows = []
    for line in log.splitlines():
        words = line.split()
        if len(words) != columns or not re.fullmatch(r"\d+", words[0]):
            continue
        try:
            rows.append([float(v) for v in words])
        except ValueError:
            pass
    return rows


def test_pour_flatwall(lammps, tmp_path):
    # atoms: id type radius x y z vx vy vz; rows: step atoms ke f_floor[1] c_neck
    atoms, rows, necked = run_example(
        lammps, tmp_path, "pour.flatwall", {"per_cylinder": 150, "pour_steps": 22000, "settle_steps": 12000}, 5
    )
    floor_contacts = rows[-1][3]
    deepest_neck = min(row[4] for row in rows)
    print(
        f"{len(atoms)} atoms, {floor_contacts:.0f} on the floor, {necked} necked pair contacts at the end, "
        f"deepest neck during the run {deepest_neck:.3g}, "
        f"lowest centre - radius {np.min(atoms[:, 5] - atoms[:, 2]):.4f}"
    )
    assert len(atoms) == 300, "every poured particle must still be there"
    # on or above the floor: no centre below its radius by more than a few percent (the overlap)
    assert np.all(atoms[:, 5] > 0.9 * atoms[:, 2])
    assert floor_contacts >= 30, "the particles must have landed"
    assert deepest_neck < 0, "cohesive (type 1) pairs must neck"


def test_pour_drum(lammps, tmp_path):
    # rows: step atoms ke f_side[1] f_bottom[1] f_bottom[2] v_theta c_neck
    atoms, rows, necked = run_example(
        lammps, tmp_path, "pour.drum", {"per_type": 100, "pour_steps": 24000, "turn_steps": 12000}, 8
    )
    side_contacts, theta = rows[-1][3], rows[-1][6]
    deepest_neck = min(row[7] for row in rows)
    centre, radius, depth = 7.0, 6.0, 4.0
    rho = np.hypot(atoms[:, 3] - centre, atoms[:, 4] - centre)
    mass = atoms[:, 2] ** 3
    dx, dy = atoms[:, 3] - centre, atoms[:, 4] - centre
    spin = np.sum(mass * (dx * atoms[:, 7] - dy * atoms[:, 6])) / np.sum(mass * rho**2)
    print(
        f"{len(atoms)} atoms, drum turned {theta:.4f} rad, {side_contacts:.0f} on its side, {necked} necked "
        f"pair contacts at the end, deepest neck {deepest_neck:.3g}; "
        f"largest rho + r - R = {np.max(rho + atoms[:, 2] - radius):.4f}; "
        f"bed angular velocity {spin:.4f} (drum {2 * np.pi / 20:.4f})"
    )
    assert 50 <= len(atoms) <= 200
    assert theta > 0.18
    # inside the drum: within its radius and between bottom and lid, up to the overlap
    assert np.all(rho + 0.9 * atoms[:, 2] < radius)
    assert np.all(atoms[:, 5] > 0.9 * atoms[:, 2]) and np.all(atoms[:, 5] + 0.9 * atoms[:, 2] < depth)
    assert side_contacts >= 5, "the bed must reach the drum's side"
    assert deepest_neck < 0, "cohesive (type 2) pairs must neck"
    # the turning walls drag the bed round in their own sense: 0.148 here, 0.024 with the drum held still
    assert spin > 0.08, "the turning drum must drag its bed round"


def test_funnel(lammps, tmp_path):
    # rows: step atoms ke f_hopper[1] f_hopper[2] f_floor[1] c_neck
    atoms, rows, necked = run_example(
        lammps,
        tmp_path,
        "funnel",
        {"particles": 150, "pour_steps": 36000, "settle_steps": 4000, "flow_steps": 10000},
        7,
    )
    plugged = [row for row in rows if row[0] == 40000][0]
    rho = np.hypot(atoms[:, 3] - 10.0, atoms[:, 4] - 10.0)
    z, r = atoms[:, 5], atoms[:, 2]
    inside = np.where(z > 4.0, 2.5 + (z - 4.0) * 0.55, 2.5)  # the funnel's radius at the centre's height
    in_funnel = z > 0.0
    out = int((z < 0.0).sum())
    print(
        f"{len(atoms)} atoms; when plugged {plugged[3]:.0f} funnel contacts; after the plug: {out} below the "
        f"outlet, {necked} necked pair contacts; largest rho + r - funnel radius "
        f"{np.max(rho[in_funnel] + r[in_funnel] - inside[in_funnel]):.4f}"
    )
    assert len(atoms) == 150
    assert plugged[3] >= 20, "the plugged funnel must hold the particles"
    # inside the funnel (its wall leans outwards, so the radius at the centre's height is an upper bound)
    assert np.all(rho[in_funnel] + 0.9 * r[in_funnel] < inside[in_funnel] + 0.05)
    assert np.all(z > -6.0 + 0.9 * r), "nothing below the floor"
    assert out >= 1, "with the plug removed particles must run out"
    assert necked >= 1, "necked contacts must hold particles together at the end"


def test_minimal_example(lammps, tmp_path):
    """examples/minimal/in.minimal, the input README.md shows, as committed: 20 spheres of 1 µm fall at 0.2 m/s onto
    the adhesive floor, below their sticking speed, and all stay: each on the floor or on another sphere."""
    workdir = tmp_path / "minimal"
    result = lammps.run((EXAMPLES / "minimal" / "in.minimal").read_text(), workdir)
    assert "WARNING" not in result.output, "the input's time step must be within the pair style's advice"
    # rows: step time ke f_floor[1] c_n_contacts c_n_free c_pull
    rows = thermo_rows(result.log(), 7)
    first, last = rows[0], rows[-1]
    mass = 4 / 3 * np.pi * 1e-6**3 * 2500
    print(f"KE {first[2]:.4g} -> {last[2]:.4g} J, {last[3]:.0f} on the floor, {last[4]:.0f} pair contact ends")
    assert first[2] == pytest.approx(20 * 0.5 * mass * 0.2**2, rel=1e-6)  # 20 spheres at 0.2 m/s
    assert last[5] == 0, "every sphere must touch the floor or another sphere (none bounced off)"
    assert last[3] >= 1 and last[3] + last[4] >= 20, "each sphere off the floor rests on another one"
    assert last[2] < 1e-2 * first[2], "the impacts are damped and the spheres stuck"
