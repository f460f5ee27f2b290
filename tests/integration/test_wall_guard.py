"""fix wall/jkr/marshall stops a diverged run as the pair style does (physics.md 12.5): a sphere whose centre
is past the wall plane (placed there, or carried there by a time step far too large) or whose position is
not finite stops the run with an error naming the atom, the wall and the quantity, instead of producing a
force from a meaningless overlap. (An infinite position itself is caught first by LAMMPS's own "Non-numeric
atom coords" check at the next neighbour check, so only the overlap cases are tested here.)"""

import re

import pytest
from scene import RADIUS, header, material_words


def wall_scene(z0: float, vz: float, dt: float, steps: int) -> str:
    pair_lines = f"pair_style jkr/marshall\npair_coeff * * {material_words(e=0.7)}"
    return (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -20 * RADIUS, 20 * RADIUS))
        + f"""
create_atoms 1 single 0 0 {z0!r}
set type 1 diameter {2 * RADIUS!r} density 2500
velocity all set 0 0 {vz!r} units box
{pair_lines}
fix wall all wall/jkr/marshall zplane 0.0 NULL {material_words(e=0.7)}
neighbor {0.2 * RADIUS!r} bin
timestep {dt!r}
fix integrate all nve/sphere
run {steps}
"""
    )


def error_line(output: str) -> str:
    lines = [line for line in output.splitlines() if "ERROR" in line]
    assert lines, output[-1500:]
    return lines[0]


def test_sphere_placed_beyond_the_wall_stops_at_step_0(lammps, tmp_path):
    result = lammps.run(wall_scene(z0=-0.1 * RADIUS, vz=0.0, dt=1e-10, steps=10), tmp_path, check=False)
    assert result.returncode != 0
    line = error_line(result.output)
    match = re.search(
        r"atom (\d+) overlaps the lower wall by (\S+) m, more than its radius (\S+) m.* at step (\d+)", line
    )
    assert match, line
    assert int(match.group(1)) == 1 and int(match.group(4)) == 0
    assert float(match.group(2)) == pytest.approx(1.1 * RADIUS, rel=1e-6)
    assert float(match.group(3)) == pytest.approx(RADIUS, rel=1e-12)


def test_time_step_far_too_large_stops_within_a_step(lammps, tmp_path):
    # 100 m/s towards the wall from 0.5 r above contact with dt = 1e-7 s: 10 r per step
    result = lammps.run(wall_scene(z0=1.5 * RADIUS, vz=-100.0, dt=1e-7, steps=20), tmp_path, check=False)
    assert result.returncode != 0
    match = re.search(r"atom 1 overlaps the lower wall by (\S+) m.* at step (\d+)", error_line(result.output))
    assert match, result.output[-1500:]
    assert int(match.group(2)) <= 2 and float(match.group(1)) > RADIUS


def test_sound_wall_contact_runs(lammps, tmp_path):
    """The same scene with a sound time step: the sphere lands and the guards stay silent."""
    result = lammps.run(wall_scene(z0=1.01 * RADIUS, vz=-0.1, dt=1e-10, steps=2000), tmp_path)
    assert "ERROR" not in result.output


def test_restart_with_another_history_width_stops(lammps, tmp_path):
    # The wall's per-atom record (touch flag, springs, JKR root) must have the width the fix needs: a restart
    # written with other effect keywords stops, naming the fix, instead of reading its values misaligned.
    written = wall_scene(z0=0.999 * RADIUS, vz=-0.05, dt=1e-10, steps=100) + "write_restart wall.restart\n"
    lammps.run(written, tmp_path)
    script = f"""plugin load ${{plugin}}
read_restart wall.restart
comm_modify vel yes
neighbor {0.2 * RADIUS!r} bin
fix wall all wall/jkr/marshall zplane 0.0 NULL {material_words(e=0.7)} rolling off twisting off
fix integrate all nve/sphere
run 10
"""
    result = lammps.run(script, tmp_path, check=False)
    assert result.returncode != 0
    line = error_line(result.output)
    assert re.search(r"fix wall/jkr/marshall wall: the restart file holds 9 values per atom, this fix needs 5", line), (
        line
    )
    # the keywords of the run that wrote it continue
    lammps.run(script.replace(" rolling off twisting off", ""), tmp_path)
