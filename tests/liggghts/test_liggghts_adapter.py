"""The LIGGGHTS adapter is glue over the core (issue 29 item 2): it reports and warns the timestep advice,
stops on non-finite values and on diverged overlaps with the core's messages, words bad materials as the core
does, refuses stock sub-models it would feed nothing, applies the curvature rule on cylinder walls as LAMMPS's
zcylinder wall does, reports the core's contact quantities to compute pair/gran/local as LAMMPS's single()
does, and its command jkr/marshall/scales gives the LAMMPS command's numbers. Every test here fails on the
adapter before these changes (no advice, no finite-value guard, snprintf messages, R = r_i on a cylinder, no
contact quantities, stock sub-models fed per-contact stiffnesses, no command).
"""

from __future__ import annotations

import os
import re
import subprocess

import numpy as np
import pytest
from conftest import BUILD
from decks import header, materials, model
from hard_oracle import time_scales
from scene import (
    DENSITY,
    EQUILIBRIUM_OVERLAP_RATIO,
    MU,
    POISSON,
    RADIUS,
    THETA,
    WORK_OF_ADHESION,
    YOUNG,
    equal_spheres,
    read_dump_frames,
    sphere_mass,
)
from scene import header as lammps_header

BOX = (-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 6 * RADIUS)


def two_spheres(gap: float, pair_style: str, tail: str, e: float = 0.7) -> str:
    """Sphere 1 at the origin, sphere 2 above it at centre distance `gap`, the typical material."""
    return (
        header(BOX)
        + materials(1, e=e)
        + f"""
pair_style gran {pair_style}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0 0 {gap!r} units box
set atom * diameter {2 * RADIUS!r} density {DENSITY!r}
neighbor {0.2 * RADIUS!r} bin
{tail}
"""
    )


def run_lammps(workdir, text: str):
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.lmp").write_text(text)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    proc = subprocess.run(
        [str((BUILD / "lmp").resolve()), "-in", "in.lmp", "-var", "plugin", str((BUILD / "adpackplugin.so").resolve())],
        cwd=workdir,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    return proc.stdout


# --- the timestep advice (physics.md 12.5), as the LAMMPS pair style reports it ---------------------------------


def advised(output: str) -> float:
    match = re.search(r"advised timestep min\(t_c/50, T0/50, T_R/5\) \(physics.md 12.5\): (\S+) s", output)
    assert match, output[-2000:]
    return float(match.group(1))


def test_the_advice_is_the_oracles_and_a_larger_timestep_is_warned(liggghts, tmp_path):
    speed = 2.0
    oracle = time_scales(sphere_mass() / 2, RADIUS / 2, YOUNG, POISSON, WORK_OF_ADHESION, speed, RADIUS, DENSITY)
    style = model(settings=f"impact_speed {speed!r}")
    quiet = liggghts.run(two_spheres(3 * RADIUS, style, "timestep 1e-11\nfix i all nve/sphere\nrun 0"), tmp_path / "a")
    assert advised(quiet.output) == pytest.approx(oracle.advised_timestep(), rel=1e-5)
    for label, expected in (("Hertz contact time", oracle.hertz), ("JKR oscillation period 6.313 t*", oracle.jkr),
                            ("Rayleigh time", oracle.rayleigh)):  # fmt: skip
        found = re.search(re.escape(label) + r"[^\n]*?:\s+(\S+) s", quiet.output)
        assert found and float(found.group(1)) == pytest.approx(expected, rel=1e-5), label
    assert "exceeds the advised" not in quiet.output
    too_large = 2 * oracle.advised_timestep()
    loud = liggghts.run(
        two_spheres(3 * RADIUS, style, f"timestep {too_large!r}\nfix i all nve/sphere\nrun 0"), tmp_path / "b"
    )
    warning = [line for line in loud.output.splitlines() if "exceeds the advised min(t_c/50, T0/50, T_R/5)" in line]
    assert warning and "jkr/marshall: timestep" in warning[0]


def test_the_advice_follows_the_particles_present(liggghts, tmp_path):
    # one sphere of radius 2 r, then a second of radius r/2 joins: the advice is made again from the smallest
    # particle present, its Rayleigh time (12.5) four times shorter
    text = (
        header(BOX)
        + materials(1)
        + f"""
pair_style gran {model()}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {4 * RADIUS!r} density {DENSITY!r}
neighbor {0.2 * RADIUS!r} bin
timestep 1e-11
fix i all nve/sphere
run 1
create_atoms 1 single 0 0 {4 * RADIUS!r} units box
set atom 2 diameter {RADIUS!r} density {DENSITY!r}
run 1
"""
    )
    output = liggghts.run(text, tmp_path).output
    rayleigh = [float(x) for x in re.findall(r"Rayleigh time \(type 1\):\s+(\S+) s", output)]
    assert len(rayleigh) == 2 and rayleigh[0] / rayleigh[1] == pytest.approx(4.0, rel=1e-5)  # 6 digits printed


# --- divergence guards (core/guards.hpp), the LAMMPS pair style's rules and messages ------------------------------


def test_an_infinite_velocity_upstream_is_named(liggghts, tmp_path):
    tail = """timestep 1e-10
variable infinite equal 1e308*10
group first id 1
fix kick first addforce v_infinite 0 0
fix i all nve/sphere
run 3"""
    result = liggghts.run(two_spheres(2.5 * RADIUS, model(), tail), tmp_path, check=False)
    match = re.search(r"jkr/marshall: atom (\d+) has a non-finite (position|velocity) \((\S+), ", result.output)
    assert match, result.output[-2000:]
    assert int(match.group(1)) == 1 and "the integration diverged before this step" in result.output


def test_coincident_spheres_stop_with_the_cause(liggghts, tmp_path):
    # centres 0.1 r apart: an overlap beyond the smaller radius at the first force computation
    result = liggghts.run(two_spheres(0.1 * RADIUS, model(), "timestep 1e-10\nrun 1"), tmp_path, check=False)
    assert re.search(r"jkr/marshall: atoms [12] and [12] overlap by 1\.9e-06 m, more than the smaller radius 1e-06 m",
                     result.output), result.output[-2000:]  # fmt: skip
    assert "the spheres were placed overlapping, or another command moved them" in result.output


def test_a_sphere_through_the_wall_is_named(liggghts, tmp_path):
    # LIGGGHTS's primitive planes are two-sided: a centre that passed the plane meets it from below with an
    # ordinary overlap, so the guard is the contact's normal turning over (the run would go on otherwise)
    text = (
        header(BOX)
        + materials(1)
        + f"""
pair_style gran {model()}
pair_coeff * *
create_atoms 1 single 0 0 {0.999 * RADIUS!r} units box
set atom * diameter {2 * RADIUS!r} density {DENSITY!r}
neighbor {0.2 * RADIUS!r} bin
fix wall all wall/gran {model()} primitive type 1 zplane 0.0
timestep 1e-10
run 2
set atom 1 z {-0.5 * RADIUS!r}
run 2
"""
    )
    result = liggghts.run(text, tmp_path, check=False)
    assert result.returncode != 0
    assert "jkr/marshall wall: atom 1 was in contact with the primitive wall and its centre is now outside it" in (
        result.output
    ), result.output[-2000:]


# --- materials and sub-models ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("property_line", "message"),
    [
        ("fix m3 all property/global coefficientRestitution peratomtypepair 1 1.5",
         "jkr/marshall: coefficientRestitution of types 1 1: e = 1.5 is out of range (needs 0 < e <= 1)"),
        ("fix m2 all property/global poissonsRatio peratomtype 0.5",
         "jkr/marshall: poissonsRatio of type 1: nu = 0.5 is out of range (needs -1 < nu < 0.5)"),
        ("fix m5 all property/global workOfAdhesion peratomtypepair 1 -0.01",
         "jkr/marshall: workOfAdhesion of types 1 1: w = -0.01 is out of range (needs w >= 0)"),
    ],
)  # fmt: skip
def test_a_bad_material_is_worded_by_the_core(liggghts, tmp_path, property_line, message):
    text = two_spheres(3 * RADIUS, model(), "timestep 1e-10\nrun 0")
    text = text.replace(f"pair_style gran {model()}", property_line + f"\npair_style gran {model()}")
    result = liggghts.run(text, tmp_path, check=False)
    assert message in result.output, result.output[-2000:]


@pytest.mark.parametrize(
    "model_string",
    [
        "model jkr/marshall tangential history rolling_friction jkr/marshall",
        "model jkr/marshall tangential jkr/marshall rolling_friction epsd2",
        "model jkr/marshall tangential jkr/marshall cohesion sjkr rolling_friction jkr/marshall",
    ],
)
def test_stock_sub_models_after_jkr_marshall_are_refused(liggghts, tmp_path, model_string):
    # they would read sidata.Fn, kn, kt, gamman, gammat, which the normal model does not set
    result = liggghts.run(two_spheres(3 * RADIUS, model_string, "timestep 1e-10\nrun 0"), tmp_path, check=False)
    assert "model jkr/marshall carries the whole law in one core call" in result.output, result.output[-2000:]


# --- the contact quantities, as LAMMPS's compute pair/local p1..p8 ------------------------------------------------


def test_contact_quantities_are_the_lammps_pair_locals(liggghts, tmp_path):
    """A compressed pair sliding and rolling, and a necked pair: compute pair/gran/local's history columns 1-8
    (fn ft m_roll m_twist a delta state mobilisation) equal LAMMPS's pair/local p1..p8 of the same pairs after
    the same steps."""
    s = equal_spheres()
    z2 = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    atoms = [(0.0, 0.0, 0.0), (0.0, 0.0, z2), (6 * RADIUS, 0.0, 0.0), (6 * RADIUS, 0.0, 2 * RADIUS - 0.1 * s.delta_C)]
    # pair 1-2 drags and rolls; pair 3-4, formed at delta = 0.1 delta_C, pulls apart to about -0.7 delta_C
    moves = ["vx 0.02 omegay 3e4", "vz 0.5"]
    steps, dt = 300, 1e-11
    words = f"E {YOUNG!r} nu {POISSON!r} w {WORK_OF_ADHESION!r} e 0.7 mu {MU!r} theta {THETA!r}"
    box = (-4 * RADIUS, 10 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 6 * RADIUS)
    create = [f"create_atoms 1 single {x!r} {y!r} {z!r} units box" for x, y, z in atoms]
    lmp_sets = [f"set atom * diameter {2 * RADIUS!r} density {DENSITY!r}", "set atom 2 vx 0.02 omega 0 3e4 0",
                "set atom 4 vz 0.5"]  # fmt: skip
    lammps_text = "\n".join(
        [
            lammps_header(box, newton="off").rstrip(),
            *create,
            *lmp_sets,
            "pair_style jkr/marshall",
            f"pair_coeff * * {words}",
            f"neighbor {0.2 * RADIUS!r} bin",
            f"timestep {dt!r}",
            "fix i all nve/sphere",
            f"run {steps}",
            "compute q all pair/local p1 p2 p3 p4 p5 p6 p7 p8",
            "compute ids all property/local patom1 patom2",
            "dump c all local 1 contacts.dump c_ids[1] c_ids[2] " + " ".join(f"c_q[{k}]" for k in range(1, 9)),
            "dump_modify c format float %.17g",
            "run 0",
        ]  # fmt: skip
    )
    run_lammps(tmp_path / "lammps", lammps_text + "\n")
    gr_sets = [
        f"set atom * diameter {2 * RADIUS!r} density {DENSITY!r}",
        "set atom 2 " + moves[0].replace("omegay", "omegax 0 omegay"),
        f"set atom 4 {moves[1]}",
    ]
    columns = " ".join(f"c_q[{k}]" for k in (1, 2, 4, 5, 6, 7, 8, 9, 10, 11))
    liggghts_text = "\n".join(
        [
            header(box).rstrip(),
            materials(1, e=0.7).rstrip(),
            f"pair_style gran {model()}",
            "pair_coeff * *",
            "compute q all pair/gran/local id history",
            *create,
            *gr_sets,
            f"neighbor {0.2 * RADIUS!r} bin",
            f"timestep {dt!r}",
            "fix i all nve/sphere",
            f"run {steps}",
            f"dump c all local 1 contacts.dump {columns}",
            'dump_modify c format "' + " ".join(["%.17g"] * 10) + '"',
            "run 0",
        ]  # fmt: skip
    )
    liggghts.run(liggghts_text + "\n", tmp_path / "liggghts")

    def rows(path):
        lines = path.read_text().splitlines()
        start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
        table = {}
        for line in lines[start:]:
            values = [float(v) for v in line.split()]
            table[frozenset((int(values[0]), int(values[1])))] = np.array(values[2:])
        return table

    a, b = rows(tmp_path / "lammps" / "contacts.dump"), rows(tmp_path / "liggghts" / "contacts.dump")
    assert set(a) == set(b) == {frozenset((1, 2)), frozenset((3, 4))}
    assert a[frozenset((3, 4))][6] == 2 and a[frozenset((1, 2))][6] == 1, "one necked, one compressed contact"
    assert a[frozenset((1, 2))][1] > 0 and a[frozenset((1, 2))][2] > 0, "the compressed one slides and rolls"
    for pair in a:
        scale = np.maximum(np.abs(a[pair]), 1e-300)
        assert np.all(np.abs(a[pair] - b[pair]) <= 1e-9 * scale + 1e-300), (pair, a[pair], b[pair])


# --- cylinder walls: the curvature rule of core/walls.hpp, as LAMMPS's zcylinder wall ------------------------------

CYLINDER = 3 * RADIUS


def cylinder_scene(engine: str, curvature: str = "") -> str:
    """A sphere pressed against the inside of a z cylinder of radius 3 r (R = r r_c/(r + r_c), r_c = -6 r: 1.2 r)
    and rolling along it, then pulled off: the pull-off force is -F_C of that R (D9 wall of the same material)."""
    x0 = CYLINDER - RADIUS + 0.5 * equal_spheres().delta_C
    box = (-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -2 * RADIUS, 2 * RADIUS)
    words = f"E {YOUNG!r} nu {POISSON!r} w {WORK_OF_ADHESION!r} e 0.7 mu {MU!r} theta {THETA!r}"
    if engine == "lammps":
        lines = [lammps_header(box, boundary="f f f", newton="off").rstrip(),
                 f"create_atoms 1 single {x0!r} 0 0 units box",
                 f"set atom 1 diameter {2 * RADIUS!r} density {DENSITY!r} vx -0.3 vy 0.2 omega 0 0 1e5",
                 "pair_style jkr/marshall", f"pair_coeff * * {words}",
                 f"fix wall all wall/jkr/marshall zcylinder {CYLINDER!r} {words} {curvature}".rstrip()]  # fmt: skip
        dump_format = "format float %.17g"
    else:
        lines = [header(box).rstrip(), materials(1, e=0.7).rstrip(), f"pair_style gran {model()}", "pair_coeff * *",
                 f"create_atoms 1 single {x0!r} 0 0 units box",
                 f"set atom 1 diameter {2 * RADIUS!r} density {DENSITY!r} vx -0.3 vy 0.2 omegaz 1e5",
                 f"fix wall all wall/gran {model()} primitive type 1 zcylinder {CYLINDER!r} 0 0".rstrip()]  # fmt: skip
        dump_format = 'format "%d' + " %.17g" * 9 + '"'
    lines += [f"neighbor {0.2 * RADIUS!r} bin", "neigh_modify every 1 delay 0 check yes", "timestep 1e-11",
              "fix i all nve/sphere", "dump d all custom 200 traj.dump id x y z vx vy vz fx fy fz",
              f"dump_modify d {dump_format}", "run 10000"]  # fmt: skip
    return "\n".join(lines) + "\n"


def test_a_cylinder_wall_applies_the_curvature_rule_as_lammps(liggghts, tmp_path):
    run_lammps(tmp_path / "lammps", cylinder_scene("lammps"))
    liggghts.run(cylinder_scene("liggghts"), tmp_path / "liggghts")
    run_lammps(tmp_path / "flat", cylinder_scene("lammps", "curvature off"))
    a = read_dump_frames(tmp_path / "lammps" / "traj.dump")
    b = read_dump_frames(tmp_path / "liggghts" / "traj.dump")
    flat = read_dump_frames(tmp_path / "flat" / "traj.dump")
    assert a.shape == b.shape
    assert np.abs(a[:, 0, 7:10]).max() > 0, "the wall acts"
    for cols, name in (((1, 2, 3), "position"), ((4, 5, 6), "velocity"), ((7, 8, 9), "force")):
        scale = np.abs(a[:, :, cols]).max()
        worst = np.abs(a[:, :, cols] - b[:, :, cols]).max() / scale
        print(f"cylinder wall, LAMMPS vs LIGGGHTS {name}: {worst:.2e}")
        assert worst < 1e-9, name
    # and the curvature matters: R = 1.2 r against r moves the forces by far more than that
    assert np.abs(a[:, :, 7:10] - flat[:, :, 7:10]).max() / np.abs(a[:, :, 7:10]).max() > 1e-3


# --- the command jkr/marshall/scales: the LAMMPS command's numbers --------------------------------------------------

SCALES = (
    "jkr/marshall/scales E 3e8 nu 0.3 w 0.03 e 0.7 mu 0.3 theta 0.1 rolling_damping 1 stiffness_scale auto "
    "dt_factor auto impact_speed 0.505 pair_radius 5e-7 pair_mass 5.2359877559829887e-15 smallest_radius 1e-6 "
    "density 2500"
)
EXPORTED = ("stiffness_scale", "dt_factor", "dt", "dt_advised", "F_C", "delta_C", "v_star", "t_hertz", "T_jkr",
            "T_rayleigh", "T_jkr_physical", "V_cr", "E_m", "w_m")  # fmt: skip


def exported(output: str) -> dict[str, float]:
    line = next(x for x in output.splitlines() if x.startswith("exported "))
    return {w.split("=")[0]: float(w.split("=")[1]) for w in line.split()[1:]}


def test_the_command_gives_the_lammps_commands_numbers_and_sets_the_timestep(liggghts, tmp_path):
    prints = " ".join(f"{name}=$(v_{name})" for name in EXPORTED)
    body = f'{SCALES}\nprint "exported {prints} timestep=$(dt)"\n'
    ours = exported(liggghts.run(header(BOX) + body, tmp_path / "liggghts").output)
    lammps_body = lammps_header(BOX).rstrip() + "\n" + body.replace("timestep=$(dt)", "timestep=$(dt:%.17g)")
    theirs = exported(run_lammps(tmp_path / "lammps", lammps_body))
    assert ours["stiffness_scale"] == theirs["stiffness_scale"] == 0.01 and ours["dt_factor"] == 0.02
    for name in EXPORTED:
        assert ours[name] == pytest.approx(theirs[name], rel=1e-14), name
    assert ours["timestep"] == pytest.approx(ours["dt"], rel=1e-15)


def test_the_commands_bad_input_is_named(liggghts, tmp_path):
    result = liggghts.run(header(BOX) + SCALES.replace("density 2500", "density -2500") + "\n", tmp_path, check=False)
    assert "jkr/marshall/scales: density = -2500 must be > 0 (the particle density)" in result.output
