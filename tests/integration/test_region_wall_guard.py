"""fix wall/jkr/marshall/region stops where its contacts cannot be computed, naming the atom and the cause:
an atom that was touching a face and whose centre is then outside the region (it went through the wall
within one step), a concave face tighter than the law describes, a restart file whose per-atom wall
history has another layout, and a region that does not exist. (An atom outside the region that never
touched it feels no wall, as with fix wall/gran/region.)"""

import re

import pytest
from scene import RADIUS, header, material_words

MATERIAL = material_words(e=0.7)


def error_line(output: str) -> str:
    lines = [line for line in output.splitlines() if "ERROR" in line]
    assert lines, output[-1500:]
    return lines[0]


def block_scene(vz: float, dt: float, steps: int, extra: str = "") -> str:
    return (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -20 * RADIUS, 20 * RADIUS))
        + f"""
region vessel block {-3 * RADIUS!r} {3 * RADIUS!r} {-3 * RADIUS!r} {3 * RADIUS!r} 0 {10 * RADIUS!r}
create_atoms 1 single 0 0 {0.999 * RADIUS!r}
set type 1 diameter {2 * RADIUS!r} density 2500
neighbor {0.2 * RADIUS!r} bin
fix wall all wall/jkr/marshall/region vessel {MATERIAL} {extra}
fix integrate all nve/sphere
timestep 1e-10
run 10
velocity all set 0 0 {vz!r} units box
timestep {dt!r}
run {steps}
"""
    )


def test_atom_driven_through_a_face_stops(lammps, tmp_path):
    # touching the floor, then 100 m/s downwards with dt = 1e-7 s: 10 r in one step (undamped, or the
    # damping force of the first step would throw the atom out of the box instead)
    result = lammps.run(block_scene(vz=-100.0, dt=1e-7, steps=5, extra="damping off"), tmp_path, check=False)
    assert result.returncode != 0
    line = error_line(result.output)
    match = re.search(
        r"atom 1 was in contact with region vessel and its centre is now outside it .* at step (\d+)", line
    )
    assert match, line
    assert int(match.group(1)) <= 12


def test_sound_contact_with_a_block_runs(lammps, tmp_path):
    result = lammps.run(block_scene(vz=-0.05, dt=1e-10, steps=2000), tmp_path)
    assert "ERROR" not in result.output


def test_tight_spherical_cavity_stops(lammps, tmp_path):
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS))
        + f"""
region cavity sphere 0 0 0 {1.2 * RADIUS!r} side in
create_atoms 1 single 0 0 {0.2005 * RADIUS!r}
set type 1 diameter {2 * RADIUS!r} density 2500
neighbor {0.2 * RADIUS!r} bin
fix wall all wall/jkr/marshall/region cavity {MATERIAL}
fix integrate all nve/sphere
timestep 1e-10
run 10
"""
    )
    result = lammps.run(script, tmp_path, check=False)
    assert result.returncode != 0
    line = error_line(result.output)
    assert "touches face 0 of region cavity where its surface is concave" in line, line
    assert "curvature off" in line
    # with curvature off the same contact is the flat-wall one and runs
    result = lammps.run(script.replace(MATERIAL, MATERIAL + " curvature off"), tmp_path / "flat")
    assert "ERROR" not in result.output


def test_restart_with_another_history_layout_stops(lammps, tmp_path):
    lammps.run(block_scene(vz=-0.05, dt=1e-10, steps=100) + "write_restart wall.restart\n", tmp_path)
    script = f"""plugin load ${{plugin}}
read_restart wall.restart
comm_modify vel yes
region vessel block {-3 * RADIUS!r} {3 * RADIUS!r} {-3 * RADIUS!r} {3 * RADIUS!r} 0 {10 * RADIUS!r}
fix wall all wall/jkr/marshall/region vessel {MATERIAL} rolling off twisting off
fix integrate all nve/sphere
run 10
"""
    result = lammps.run(script, tmp_path, check=False)
    assert result.returncode != 0
    line = error_line(result.output)
    assert re.search(r"the restart file holds \d+ values per atom, this fix needs \d+: region vessel or", line), line
    # the same keywords as the run that wrote it continue
    result = lammps.run(script.replace(" rolling off twisting off", ""), tmp_path)
    assert "ERROR" not in result.output


def test_unknown_region_stops(lammps, tmp_path):
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS))
        + f"""
fix wall all wall/jkr/marshall/region nowhere {MATERIAL}
"""
    )
    result = lammps.run(script, tmp_path, check=False)
    assert result.returncode != 0
    assert "region nowhere does not exist" in error_line(result.output)


BAD_WALLS = {
    "unknown wall style": (
        "f f f",
        f"fix wall all wall/jkr/marshall wplane 0 NULL {MATERIAL}",
        ["xplane|yplane|zplane", "zcylinder", "'wplane'"],
    ),
    "xplane in periodic x": ("p f f", f"fix wall all wall/jkr/marshall xplane 0 NULL {MATERIAL}", ["periodic in x"]),
    "yplane lo above hi": (
        "f f f",
        f"fix wall all wall/jkr/marshall yplane 1e-6 0 {MATERIAL}",
        ["yplane lo = 1e-06 must be below hi = 0"],
    ),
    "zcylinder radius": (
        "f f f",
        f"fix wall all wall/jkr/marshall zcylinder -1e-6 {MATERIAL}",
        ["zcylinder radius = -1e-6 must be > 0"],
    ),
    "zcylinder in periodic y": (
        "f p f",
        f"fix wall all wall/jkr/marshall zcylinder 3e-6 {MATERIAL}",
        ["periodic in x or y"],
    ),
    "curvature value": (
        "f f f",
        f"fix wall all wall/jkr/marshall zcylinder 3e-6 {MATERIAL} curvature sideways",
        ["curvature expects on or off, not 'sideways'"],
    ),
    "region wall keyword": (
        "f f f",
        f"region r block -3e-6 3e-6 -3e-6 3e-6 -3e-6 3e-6\nfix wall all wall/jkr/marshall/region r {MATERIAL} wiggle 1",
        ["fix wall/jkr/marshall/region", "unknown keyword 'wiggle'"],
    ),
}


@pytest.mark.parametrize("case", list(BAD_WALLS))
def test_bad_wall_input_is_reported(lammps, tmp_path, case):
    boundary, line, expected = BAD_WALLS[case]
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS), boundary=boundary)
        + line
        + "\n"
    )
    result = lammps.run(script, tmp_path, check=False)
    assert result.returncode != 0
    text = error_line(result.output)
    for fragment in expected:
        assert fragment in text, f"{case}: {fragment!r} not in {text!r}"


def test_zcylinder_contact_runs(lammps, tmp_path):
    """A sphere thrown against the inside of a zcylinder wall sticks to it (its centre stays within r of
    the wall) without any guard stopping the run."""
    script = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS))
        + f"""
create_atoms 1 single {1.99 * RADIUS!r} 0 0
set type 1 diameter {2 * RADIUS!r} density 2500
velocity all set 0.1 0.05 0 units box
neighbor {0.2 * RADIUS!r} bin
fix wall all wall/jkr/marshall zcylinder {3 * RADIUS!r} {MATERIAL}
fix integrate all nve/sphere
timestep 1e-10
variable rho equal sqrt(x[1]^2+y[1]^2)
thermo_style custom step v_rho f_wall[1]
thermo 1000
run 5000
"""
    )
    result = lammps.run(script, tmp_path)
    rows = [line.split() for line in result.log().splitlines() if re.match(r"^\s+5000\s", line)]
    assert rows, result.log()[-1000:]
    rho, contacts = float(rows[-1][1]), float(rows[-1][2])
    assert contacts == 1 and 1.99 * RADIUS < rho < 2.01 * RADIUS
