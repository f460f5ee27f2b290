"""Region walls (fix wall/jkr/marshall/region) and the primitive walls xplane, yplane, zcylinder.

Oracles:
- cylinder: a sphere (r, m) inside a cylinder of radius R_c meets a surface of curvature radius
  r_c = -2 R_c (LAMMPS's convention for the inside of a cylinder: the mean of its two principal
  curvatures), so the contact is the pair R = r r_c / (r + r_c) = r 2R_c / (2R_c - r), m* = m. Its sticking
  velocity is 1.3678 v*(R) (physics.md 9.4, undamped, break neck), its pull-off force -F_C(R) = -3/2 pi w R
  at the break overlap -delta_C(R): with R_c = 5 r, R = 10/9 r, F_C is 11 % and v* ~ R^(2/3) 7.3 % above
  the flat wall's (which `curvature off` restores). The region cylinder and the primitive zcylinder must
  agree.
- moving plane (Galilean invariance): a plane moving at V onto a resting sphere sticks below the same
  speed as a sphere at V on a resting plane, an oblique, spinning, damped impact traces the same
  relative motion in both frames, and a plane receding from a held sphere pulls it off at -F_C, breaking
  at -delta_C.
- rotating drum: a sphere stuck to the wall of a drum turning at Omega and co-rotating with it (centre
  and spin at Omega) stays so — no spring loads in a rigid co-rotation, which fails if either the wall's
  surface velocity or its angular velocity were left out of the relative motion; a sphere at rest is spun
  up by the drum into rolling without slip on the moving wall.
- restart continuity and 2 ranks in a drum with many spheres.
- xplane/yplane: the zplane impact turned by a cyclic permutation of the axes gives the same trajectory.
- every region style (block, cylinder, cone, sphere, prism, union, intersect, outside a sphere) holds
  spheres thrown at its faces.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from impacts import bisect_critical_speeds
from scene import (
    EQUILIBRIUM_OVERLAP_RATIO,
    RADIUS,
    WORK_OF_ADHESION,
    JkrScales,
    contact_radius_ratio,
    effective_modulus,
    header,
    material_words,
    read_dump_frames,
    read_last_dump,
    read_table,
    run_table,
    sphere_mass,
)

CYLINDER = 5 * RADIUS  # R_c
R_CYLINDER = RADIUS * 2 * CYLINDER / (2 * CYLINDER - RADIUS)  # R = r r_c / (r + r_c), r_c = -2 R_c
START_GAP = 1e-11  # m, gap before contact
DT = 1e-11  # s, as test_sticking.py: t*/1000


def wall_scales(R: float) -> JkrScales:
    """The wall contact of the typical sphere with effective radius R (m* = m)."""
    return JkrScales(R=R, m_eff=sphere_mass(), E_eff=effective_modulus(), w=WORK_OF_ADHESION)


def scene_header(box) -> str:
    """scene.header (SI, spheres, the plugin) with a skin on the particles' scale (no pair style here)."""
    return header(box) + f"neighbor {0.2 * RADIUS!r} bin\n"


def sphere_lines(positions, velocities=None, spins=None) -> list[str]:
    lines = [f"create_atoms 1 single {float(p[0])!r} {float(p[1])!r} {float(p[2])!r}" for p in positions]
    lines.append(f"set type 1 diameter {2 * RADIUS!r} density 2500")
    for k, v in enumerate(velocities if velocities is not None else [], start=1):
        lines.append(f"set atom {k} vx {float(v[0])!r} vy {float(v[1])!r} vz {float(v[2])!r}")
    for k, w in enumerate(spins if spins is not None else [], start=1):
        lines.append(f"set atom {k} omega {float(w[0])!r} {float(w[1])!r} {float(w[2])!r}")
    return lines


def impact_script(lines: list[str], steps: int) -> str:
    """The script of `lines` run for `steps` steps of DT (nve/sphere), the end positions in final.dump."""
    run = [
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"run {steps}",
        "write_dump all custom final.dump id type x y z modify format float %.17g",
    ]
    return "\n".join(lines + run) + "\n"


# --- cylinder: sticking velocity and pull-off ---------------------------------------------------------

CYLINDER_KINDS = [  # (name, wall fix, effective radius)
    ("region cylinder", f"wall/jkr/marshall/region cyl {material_words(e=1.0)}", R_CYLINDER),
    ("zcylinder", f"wall/jkr/marshall zcylinder {CYLINDER!r} {material_words(e=1.0)}", R_CYLINDER),
    ("region cylinder, curvature off", f"wall/jkr/marshall/region cyl {material_words(e=1.0)} curvature off", RADIUS),
]
Z_SPACING = 3 * RADIUS


def cylinder_impacts_script(speed_lists, steps: int) -> str:
    """Spheres near the axis of a long cylinder flying radially outwards at the given speeds, one group
    (and wall fix) per kind; no pair style, so they never meet each other."""
    count = sum(len(s) for s in speed_lists)
    height = (count + 2) * Z_SPACING
    half = CYLINDER + 2 * RADIUS
    lines = [
        scene_header((-half, half, -half, half, 0.0, height)),
        f"region cyl cylinder z 0 0 {CYLINDER!r} 0 {height!r}",
    ]
    positions, velocities, groups = [], [], []
    start = CYLINDER - RADIUS - START_GAP
    atom = 0
    for speeds in speed_lists:
        first = atom + 1
        for v in speeds:
            atom += 1
            phi = 2.399963 * atom  # golden angle: every direction of the cross-section
            direction = np.array([math.cos(phi), math.sin(phi), 0.0])
            positions.append([start * direction[0], start * direction[1], (atom + 0.5) * Z_SPACING])
            velocities.append((v * direction).tolist())
        groups.append((first, atom))
    lines += sphere_lines(positions, velocities)
    for k, ((first, last), (_, fix, _)) in enumerate(zip(groups, CYLINDER_KINDS)):
        lines += [f"group kind{k} id {first}:{last}", f"fix wall{k} kind{k} {fix}"]
    return impact_script(lines, steps)


def test_sticking_velocity_on_a_cylinder(lammps, tmp_path):
    scales = [wall_scales(R) for _, _, R in CYLINDER_KINDS]
    steps = int(40 * max(s.t_star for s in scales) / DT)
    counter = iter(range(100))

    def run_round(speed_lists):
        workdir = tmp_path / f"round{next(counter)}"
        lammps.run(cylinder_impacts_script(speed_lists, steps), workdir)
        atoms = read_last_dump(workdir / "final.dump")
        gaps = CYLINDER - np.hypot(atoms[:, 2], atoms[:, 3]) - RADIUS
        flags, k = [], 0
        for speeds, s in zip(speed_lists, scales):
            flags.append([bool(g < s.delta_C) for g in gaps[k : k + len(speeds)]])
            k += len(speeds)
        return flags

    brackets = bisect_critical_speeds(run_round, [(0.3 * s.v_star, 12 * s.v_star) for s in scales], 16, 3)
    ratios = []
    for (name, _, R), (lo, hi), s in zip(CYLINDER_KINDS, brackets, scales):
        ratios.append(0.5 * (lo + hi) / s.v_star)
        print(
            f"{name}: R = {R / RADIUS:.4f} r, V_cr = {ratios[-1]:.5f} v*(R) = {0.5 * (lo + hi):.6g} m/s "
            f"(bracket {lo:.6g} .. {hi:.6g})"
        )
    for ratio in ratios:
        assert ratio == pytest.approx(1.3678, rel=0.01)
    # curvature enters as v* ~ R^(2/3): the cylinder holds 7.3 % faster impacts than the flat wall
    curved = 0.5 * sum(brackets[0])
    flat = 0.5 * sum(brackets[2])
    print(f"V_cr(cylinder) / V_cr(flat) = {curved / flat:.5f}, (R/r)^(2/3) = {(R_CYLINDER / RADIUS) ** (2 / 3):.5f}")
    assert curved / flat == pytest.approx((R_CYLINDER / RADIUS) ** (2 / 3), rel=0.01)
    (lo0, hi0), (lo1, hi1) = brackets[0], brackets[1]
    assert max(lo0, lo1) < min(hi0, hi1), "region cylinder and zcylinder brackets must overlap"


PULL_SPEED = 1.0  # m/s, no damping: the force is the quasi-static JKR force
STEP_OVERLAP_RATIO = 0.002


def cylinder_pulloff(lammps, workdir):
    """Three spheres at one place against the cylinder's wall (one per kind, no pair style), pulled
    towards the axis at constant speed through the neck until each contact breaks."""
    s = wall_scales(R_CYLINDER)
    dt = STEP_OVERLAP_RATIO * wall_scales(RADIUS).delta_C / PULL_SPEED
    start_overlap = EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    steps = int((EQUILIBRIUM_OVERLAP_RATIO + 1.3) * s.delta_C / (PULL_SPEED * dt))
    half = CYLINDER + 2 * RADIUS
    y0 = -(CYLINDER - RADIUS + start_overlap)
    lines = [
        scene_header((-half, half, -half, half, -3 * RADIUS, 3 * RADIUS)),
        f"region cyl cylinder z 0 0 {CYLINDER!r} {-3 * RADIUS!r} {3 * RADIUS!r}",
    ]
    lines += sphere_lines([[0.0, y0, 0.0]] * 3)
    keywords = "damping off sliding off rolling off twisting off"
    prints = []
    for k, (_, fix, _) in enumerate(CYLINDER_KINDS):
        lines += [f"group kind{k} id {k + 1}", f"fix wall{k} kind{k} {fix} {keywords}"]
        prints += [f"${{f{k}}}", f"${{n{k}}}"]
        lines += [f"variable f{k} equal f_wall{k}[4]", f"variable n{k} equal f_wall{k}[2]"]
    lines += [
        f"timestep {dt!r}",
        f"fix pull all move linear 0 {PULL_SPEED!r} 0",
        "variable y equal y[1]",
        f'fix out all print 1 "${{y}} {" ".join(prints)}" file pull.txt screen no',
        f"run {steps}",
    ]
    return run_table(lammps, lines, workdir, "pull.txt")


def test_pulloff_on_a_cylinder(lammps, tmp_path):
    table = cylinder_pulloff(lammps, tmp_path)
    y = table[:, 0]
    overlap = RADIUS - (CYLINDER + y)  # the sphere sits at the bottom, y < 0: gap = R_c - |y|
    for k, (name, _, R) in enumerate(CYLINDER_KINDS):
        s = wall_scales(R)
        force, necked = table[:, 1 + 2 * k], table[:, 2 + 2 * k]
        alive = force != 0.0
        first_dead = int(np.argmin(alive))
        assert alive[0] and not alive[-1] and alive[:first_dead].all() and not alive[first_dead:].any()
        print(
            f"{name}: min F / F_C(R) = {force.min() / s.F_C:.7f}, breaks between delta/delta_C(R) = "
            f"{overlap[first_dead - 1] / s.delta_C:.4f} and {overlap[first_dead] / s.delta_C:.4f}"
        )
        # the force along +y is F_N (positive repulsive): its most tensile value is -F_C(R)
        assert force.min() / s.F_C == pytest.approx(-1.0, rel=1e-3)
        assert overlap[first_dead] / s.delta_C <= -1.0 < overlap[first_dead - 1] / s.delta_C
        # on the JKR curve of R along the way, and necked exactly where delta < 0
        ratios = overlap[alive] / s.delta_C
        x = np.array([contact_radius_ratio(ov) for ov in ratios])
        assert np.max(np.abs(force[alive] - s.F_C * (4 * x**3 - 4 * x**1.5))) < 1e-6 * s.F_C
        assert np.array_equal(necked[alive] == 1, overlap[alive] < 0)
    # the concave wall pulls harder than the flat one, by R / r
    ratio = table[:, 1].min() / table[:, 5].min()
    print(f"pull-off force cylinder / flat = {ratio:.6f}, R / r = {R_CYLINDER / RADIUS:.6f}")
    assert ratio == pytest.approx(R_CYLINDER / RADIUS, rel=1e-3)


# --- moving plane: Galilean invariance ------------------------------------------------------------------


def moving_plane_impacts_script(moving_speeds, resting_speeds, steps: int) -> str:
    """Spheres at rest, each hit by its own plane z = V t moving up at V (one region and fix per sphere),
    and spheres falling at V onto one resting plane z = 0; no pair style."""
    count = len(moving_speeds) + len(resting_speeds)
    lines = [
        scene_header((-2 * RADIUS, count * 4 * RADIUS, -2 * RADIUS, 2 * RADIUS, -RADIUS, 8 * RADIUS)),
        "region rest plane 0 0 0 0 0 1 side in",
    ]
    positions = [[k * 4 * RADIUS, 0.0, RADIUS + START_GAP] for k in range(count)]
    velocities = [[0.0, 0.0, 0.0]] * len(moving_speeds) + [[0.0, 0.0, -v] for v in resting_speeds]
    lines += sphere_lines(positions, velocities)
    for k, v in enumerate(moving_speeds, start=1):
        lines += [
            f"variable lift{k} equal {v!r}*step*dt",
            f"region plane{k} plane 0 0 0 0 0 1 side in move NULL NULL v_lift{k}",
            f"group moved{k} id {k}",
            f"fix wall{k} moved{k} wall/jkr/marshall/region plane{k} {material_words(e=1.0)}",
        ]
    lines += [
        f"group falling id {len(moving_speeds) + 1}:{count}",
        f"fix rest falling wall/jkr/marshall/region rest {material_words(e=1.0)}",
    ]
    return impact_script(lines, steps)


def test_sticking_velocity_on_a_moving_plane(lammps, tmp_path):
    s = wall_scales(RADIUS)
    steps = int(40 * s.t_star / DT)
    counter = iter(range(100))

    def run_round(speed_lists):
        workdir = tmp_path / f"round{next(counter)}"
        moving, resting = speed_lists
        lammps.run(moving_plane_impacts_script(moving, resting, steps), workdir)
        z = read_last_dump(workdir / "final.dump")[:, 4]
        gaps = z - RADIUS - np.array(list(moving) + [0.0] * len(resting)) * steps * DT
        return [[bool(g < s.delta_C) for g in gaps[: len(moving)]], [bool(g < s.delta_C) for g in gaps[len(moving) :]]]

    brackets = bisect_critical_speeds(run_round, [(0.3 * s.v_star, 12 * s.v_star)] * 2, 16, 3)
    for name, (lo, hi) in zip(("plane moving onto a resting sphere", "sphere onto a resting plane"), brackets):
        print(f"{name}: V_cr = {0.5 * (lo + hi) / s.v_star:.5f} v* (bracket {lo:.6g} .. {hi:.6g} m/s)")
        assert 0.5 * (lo + hi) / s.v_star == pytest.approx(1.3678, rel=0.01)
    assert max(brackets[0][0], brackets[1][0]) < min(brackets[0][1], brackets[1][1])


def test_moving_plane_gives_the_relative_motion_of_a_resting_one(lammps, tmp_path):
    """Two frames of one oblique, spinning, damped impact (sliding, rolling and twisting on): in the wall's
    frame the sphere flies at -V onto the resting plane; in the lab frame the plane moves at V = (V_x, 0,
    V_z) onto the resting sphere (sphere 1). Each sphere has its own plane region and fix. Relative
    position, velocity and spin must agree at every dump; with the wall's velocity left out of the
    contact the moving plane would only push the sphere normally."""
    s = wall_scales(RADIUS)
    wall_velocity = np.array([1.5 * s.v_star, 0.0, 0.8 * s.v_star]).astype(float)  # sticks, then slides and rolls
    spin = [2e4, -3e4, 1e4]
    steps, every = 20000, 200
    lines = [
        scene_header((-20 * RADIUS, 20 * RADIUS, -4 * RADIUS, 4 * RADIUS, -RADIUS, 8 * RADIUS)),
        f"variable shift equal {float(wall_velocity[0])!r}*step*dt",
        f"variable lift equal {float(wall_velocity[2])!r}*step*dt",
        "region moving plane 0 0 0 0 0 1 side in move v_shift NULL v_lift",
        "region resting plane 0 0 0 0 0 1 side in",
    ]
    lines += sphere_lines(
        [[0.0, 0.0, RADIUS + START_GAP]] * 2, [[0.0, 0.0, 0.0], (-wall_velocity).tolist()], [spin, spin]
    )
    material = material_words(e=0.5)
    lines += [
        "group lab id 1",
        "group wallframe id 2",
        f"fix wall1 lab wall/jkr/marshall/region moving {material}",
        f"fix wall2 wallframe wall/jkr/marshall/region resting {material}",
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"dump traj all custom {every} traj.dump id x y z vx vy vz omegax omegay omegaz",
        "dump_modify traj format float %.17g sort id",
        f"run {steps}",
    ]
    lammps.run("\n".join(lines) + "\n", tmp_path)
    frames = read_dump_frames(tmp_path / "traj.dump")
    t = np.arange(len(frames))[:, None] * every * DT
    lab, wallframe = frames[:, 0, :], frames[:, 1, :]
    relative_position = lab[:, 1:4] - wall_velocity[None, :] * t
    relative_velocity = lab[:, 4:7] - wall_velocity[None, :]
    position_error = np.abs(relative_position - wallframe[:, 1:4]).max() / s.delta_C
    velocity_error = np.abs(relative_velocity - wallframe[:, 4:7]).max() / np.linalg.norm(wall_velocity)
    spin_error = np.abs(lab[:, 7:10] - wallframe[:, 7:10]).max() / np.abs(wallframe[:, 7:10]).max()
    travelled = (wallframe[-1, 1] - wallframe[0, 1]) / RADIUS
    print(
        f"wall frame: x travelled {travelled:.3f} r, final height - r = "
        f"{(wallframe[-1, 3] - RADIUS) / s.delta_C:.3f} delta_C, spin changed by "
        f"{np.abs(wallframe[-1, 7:10] - spin).max():.4g} rad/s"
    )
    print(
        f"lab vs wall frame: position {position_error:.3e} delta_C, velocity {velocity_error:.3e} V, "
        f"spin {spin_error:.3e}"
    )
    assert abs(travelled) > 0.01, "the impact must slide along the plane"
    assert np.abs(wallframe[-1, 7:10] - spin).max() > 1e3, "the contact must change the spin"
    assert position_error < 1e-6
    assert velocity_error < 1e-6
    assert spin_error < 1e-6


def test_pulloff_from_a_receding_plane(lammps, tmp_path):
    """The pull-off with the wall doing the moving: a sphere held in place (fix move) at the equilibrium
    overlap on a plane that recedes at PULL_SPEED (and slides sideways at twice that, which an undamped
    normal force must not feel). The force on the sphere follows the JKR curve of R = r down to -F_C and
    the contact breaks at -delta_C, as when the sphere is pulled off a resting wall."""
    s = wall_scales(RADIUS)
    dt = STEP_OVERLAP_RATIO * s.delta_C / PULL_SPEED
    steps = int((EQUILIBRIUM_OVERLAP_RATIO + 1.3) / STEP_OVERLAP_RATIO)
    z0 = RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    lines = [
        scene_header((-3 * RADIUS, 3 * RADIUS, -3 * RADIUS, 3 * RADIUS, -2 * RADIUS, 3 * RADIUS)),
        f"variable sink equal {-PULL_SPEED!r}*step*dt",
        f"variable slide equal {2 * PULL_SPEED!r}*step*dt",
        "region floor plane 0 0 0 0 0 1 side in move v_slide NULL v_sink",
    ]
    lines += sphere_lines([[0.0, 0.0, z0]])
    lines += [
        f"fix wall all wall/jkr/marshall/region floor {material_words(e=1.0)} damping off sliding off "
        "rolling off twisting off",
        f"timestep {dt!r}",
        "fix hold all move linear 0 0 0",
        "variable f equal f_wall[5]",
        "variable n equal f_wall[2]",
        "variable fx equal f_wall[3]",
        "variable s equal step",
        'fix out all print 1 "${s} ${f} ${n} ${fx}" file pull.txt screen no',
        f"run {steps}",
    ]
    table = run_table(lammps, lines, tmp_path, "pull.txt")
    step, force, necked, sideways = table[:, 0], table[:, 1], table[:, 2], table[:, 3]
    overlap = RADIUS - (z0 + PULL_SPEED * dt * step)  # the plane is at -PULL_SPEED * step * dt
    alive = force != 0.0
    first_dead = int(np.argmin(alive))
    print(
        f"receding plane: min F / F_C = {force.min() / s.F_C:.7f}, breaks between delta/delta_C = "
        f"{overlap[first_dead - 1] / s.delta_C:.4f} and {overlap[first_dead] / s.delta_C:.4f}"
    )
    assert alive[0] and not alive[-1] and alive[:first_dead].all() and not alive[first_dead:].any()
    assert force.min() / s.F_C == pytest.approx(-1.0, rel=1e-3)
    assert overlap[first_dead] / s.delta_C <= -1.0 < overlap[first_dead - 1] / s.delta_C
    x = np.array([contact_radius_ratio(ov) for ov in overlap[alive] / s.delta_C])
    assert np.max(np.abs(force[alive] - s.F_C * (4 * x**3 - 4 * x**1.5))) < 1e-6 * s.F_C
    assert np.array_equal(necked[alive] == 1, overlap[alive] < 0)
    assert np.all(sideways == 0.0)


# --- rotating drum ---------------------------------------------------------------------------------------

DRUM = 5 * RADIUS
OMEGA = 1e5  # rad/s: wall speed 0.5 m/s
R_DRUM = RADIUS * 2 * DRUM / (2 * DRUM - RADIUS)


def drum_single_script(position, velocity, spin, steps: int, every: int, extra: str = "") -> str:
    """One sphere in a drum (cylinder about z) that turns at OMEGA from step 1 on. The run starts at step
    1: LAMMPS differences a region's motion from the previous step, and at step 0 there is none (its
    velocity is 0 there); from step 1 on theta = OMEGA t gives exactly OMEGA."""
    half = DRUM + 2 * RADIUS
    lines = [
        scene_header((-half, half, -half, half, -3 * RADIUS, 3 * RADIUS)),
        f"variable theta equal {OMEGA!r}*step*dt",
        f"region drum cylinder z 0 0 {DRUM!r} {-2 * RADIUS!r} {2 * RADIUS!r} side in rotate v_theta 0 0 0 0 0 1",
    ]
    lines += sphere_lines([position], [velocity], [spin])
    lines += [
        "reset_timestep 1",
        f"fix wall all wall/jkr/marshall/region drum {material_words(e=0.5)} {extra}",
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"dump traj all custom {every} traj.dump id x y z vx vy vz omegax omegay omegaz",
        "dump_modify traj format float %.17g sort id",
        "variable n equal f_wall[1]",
        f'fix out all print {every} "${{n}}" file contacts.txt screen no',
        f"run {steps}",
    ]
    return "\n".join(lines) + "\n"


def test_sphere_co_rotating_with_a_drum_stays_co_rotating(lammps, tmp_path):
    s = wall_scales(R_DRUM)
    rho = DRUM - RADIUS + EQUILIBRIUM_OVERLAP_RATIO * s.delta_C  # at rest on the wall: F_ne = 0
    position = [0.0, -rho, 0.0]
    steps, every = 20000, 1000
    lammps.run(drum_single_script(position, [OMEGA * rho, 0.0, 0.0], [0.0, 0.0, OMEGA], steps, every), tmp_path)
    frames = read_dump_frames(tmp_path / "traj.dump")[:, 0, :]
    x, y, vx, vy, wz = frames[:, 1], frames[:, 2], frames[:, 4], frames[:, 5], frames[:, 9]
    orbit = (x * vy - y * vx) / (x**2 + y**2)
    turned = np.unwrap(np.arctan2(y, x)) - math.atan2(-rho, 0.0)
    t = ((np.arange(len(frames)) + 1) * every - 1) * DT  # dumps at steps every, 2 every, ...; start at step 1
    print(
        f"drum turned {OMEGA * t[-1]:.4f} rad, sphere {turned[-1]:.6f} rad; orbit / Omega - 1 = "
        f"{np.abs(orbit / OMEGA - 1).max():.3e}, spin / Omega - 1 = {np.abs(wz / OMEGA - 1).max():.3e}"
    )
    assert read_table(tmp_path / "contacts.txt").min() == 1, "the contact must hold"
    assert np.abs(orbit / OMEGA - 1).max() < 1e-4
    assert np.abs(wz / OMEGA - 1).max() < 1e-4
    assert np.abs(turned - OMEGA * t).max() < 1e-4 * OMEGA * t[-1]


def test_drum_spins_up_a_resting_sphere_into_rolling_without_slip(lammps, tmp_path):
    s = wall_scales(R_DRUM)
    overlap = EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    rho = DRUM - RADIUS + overlap
    steps, every = 20000, 1000
    lammps.run(drum_single_script([0.0, -rho, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], steps, every), tmp_path)
    frames = read_dump_frames(tmp_path / "traj.dump")[:, 0, :]
    x, v, w = frames[:, 1:4], frames[:, 4:7], frames[:, 7:10]
    radial = x / np.linalg.norm(x[:, :2], axis=1)[:, None] * np.array([1, 1, 0])
    lever = RADIUS - 0.5 * overlap  # D6
    contact_point = x + lever * radial
    sphere_point_velocity = v + np.cross(w, lever * radial)
    wall_point_velocity = np.cross(np.array([0.0, 0.0, OMEGA]), contact_point)
    slip = np.linalg.norm(sphere_point_velocity - wall_point_velocity, axis=1) / (OMEGA * DRUM)
    orbit = (x[:, 0] * v[:, 1] - x[:, 1] * v[:, 0]) / np.sum(x[:, :2] ** 2, axis=1)
    late = slice(7, None)  # from step 8000 (8e-8 s) on: the initial slip and its spring oscillation have ended
    print("slip / (Omega R_c) at steps 1000, 2000, ...:", np.array2string(slip, precision=4))
    print(
        f"slip / (Omega R_c) from step 8000 on: max {slip[late].max():.3e}; orbit / Omega "
        f"{orbit[7] / OMEGA:.4f} -> {orbit[-1] / OMEGA:.4f}, "
        f"spin / Omega {w[7, 2] / OMEGA:.4f} -> {w[-1, 2] / OMEGA:.4f}"
    )
    assert read_table(tmp_path / "contacts.txt").min() == 1, "the contact must hold"
    assert slip[late].max() < 0.01, "the sphere must roll without slip on the moving wall"
    assert slip[-1] < 1e-3
    # carried along (an ignored wall velocity leaves it at rest), rolling forward and slowed towards
    # co-rotation by the rolling resistance
    assert orbit[-1] > 0.2 * OMEGA
    assert w[-1, 2] > OMEGA
    assert orbit[-1] > orbit[7]


# --- a drum with many spheres: restart and 2 ranks ---------------------------------------------------

MANY_DRUM = 8 * RADIUS
MANY_DT = 2e-10
MANY_OMEGA = 5e4
MANY_GRAVITY = 1e7  # m/s^2


def many_drum_positions():
    rng = np.random.default_rng(14)
    ring = MANY_DRUM - 1.01 * RADIUS
    angles = np.arange(20) * 2 * math.pi / 20
    positions = [[ring * math.cos(a), ring * math.sin(a)] for a in angles]
    positions += [[i * 2.2 * RADIUS, j * 2.2 * RADIUS] for i in (-1, 0, 1) for j in (-1, 0, 1)]
    z = RADIUS + 1e-9  # stuck to the drum's upper cap z = 2 r, pressed 1 nm into it
    positions = np.array([[p[0], p[1], z] for p in positions])
    velocities = rng.uniform(-0.1, 0.1, positions.shape)
    velocities[:20, :2] += 0.2 * positions[:20, :2] / ring  # the ring flies outwards
    velocities[:, 2] = 0.0
    return positions, velocities


def many_drum_lines(steps: int, restart_file: str | None) -> list[str]:
    return [
        f"variable theta equal {MANY_OMEGA!r}*step*dt",
        f"region drum cylinder z 0 0 {MANY_DRUM!r} {-2 * RADIUS!r} {2 * RADIUS!r} side in rotate v_theta 0 0 0 0 0 1",
        f"fix wall all wall/jkr/marshall/region drum {material_words(e=0.5)}",
        f"neighbor {0.05 * RADIUS!r} bin",
        "neigh_modify every 1 delay 0 check yes",
        # weight 0.73 F_C: the spheres hang from the cap by necked contacts
        f"fix weight all gravity {MANY_GRAVITY!r} vector 0 0 -1",
        f"timestep {MANY_DT!r}",
        "fix integrate all nve/sphere",
        "thermo_style custom step f_wall[1] f_wall[2]",
        "thermo 500",
        f"run {steps}",
        *([f"write_restart {restart_file}"] if restart_file else []),
        "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify format float %.17g",
    ]


def many_drum_script(steps: int, restart_file: str | None = None) -> str:
    positions, velocities = many_drum_positions()
    half = MANY_DRUM + 2 * RADIUS
    lines = [header((-half, half, -half, half, -3 * RADIUS, 3 * RADIUS), extra_atom_modify="sort 0 0")]
    lines += sphere_lines(positions.tolist(), velocities.tolist())
    lines += ["pair_style jkr/marshall", f"pair_coeff * * {material_words(e=0.5)}"]
    lines += many_drum_lines(steps, restart_file)
    return "\n".join(lines) + "\n"


def many_drum_continuation(steps: int, restart_file: str) -> str:
    return (
        "\n".join(
            [
                "plugin load ${plugin}",
                f"read_restart {restart_file}",
                "comm_modify vel yes",
                *many_drum_lines(steps, None),
            ]
        )
        + "\n"
    )


def wall_counts(log: str) -> tuple[int, int]:
    rows = [line.split() for line in log.splitlines() if re.match(r"^\s+\d+\s+\S+\s+\S+\s*$", line)]
    return int(float(rows[-1][1])), int(float(rows[-1][2]))


def test_region_wall_restart_and_two_ranks_give_one_trajectory(lammps, tmp_path):
    steps = 2000
    whole = lammps.run(many_drum_script(steps), tmp_path / "whole")
    contacts, necked = wall_counts(whole.log())
    reference = read_last_dump(tmp_path / "whole" / "final.dump")
    print(f"{contacts} live wall contacts ({necked} necked) after {steps} steps")
    assert contacts >= 40 and necked >= 5, "cap, curved wall and necked contacts must all occur"
    lammps.run(many_drum_script(steps), tmp_path / "np2", np=2)
    two_ranks = read_last_dump(tmp_path / "np2" / "final.dump")
    lammps.run(many_drum_script(steps // 2, "half.restart"), tmp_path / "split")
    deviations = {"2 ranks": np.abs(two_ranks[:, 1:4] - reference[:, 1:4]).max() / (2 * RADIUS)}
    for ranks in (1, 2):
        lammps.run(many_drum_continuation(steps // 2, "half.restart"), tmp_path / "split", np=ranks)
        restarted = read_last_dump(tmp_path / "split" / "final.dump")
        deviations[f"restart read by {ranks} rank(s)"] = np.abs(restarted[:, 1:4] - reference[:, 1:4]).max() / (
            2 * RADIUS
        )
    for name, deviation in deviations.items():
        print(f"{name}: max |dx| / d = {deviation:.3e}")
        assert deviation < 1e-10


def test_region_wall_history_migrates_with_atoms(lammps, tmp_path):
    """Spheres stuck to a plane that slides along x at 1 m/s are carried over 3 r, across the boundary between the
    2 ranks (the box splits at x = 0): their contact slots (touch flag, face, springs) go with them, and the
    2-rank run retraces the serial one."""
    s = wall_scales(RADIUS)
    z0 = RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    positions = [[-2.5 * RADIUS, y * 3 * RADIUS, z0] for y in (-1, 0, 1)]
    spins = [[0.0, 0.0, 0.0], [1e5, 0.0, 0.0], [0.0, 0.0, 1e5]]
    lines = [
        scene_header((-8 * RADIUS, 8 * RADIUS, -5 * RADIUS, 5 * RADIUS, -2 * RADIUS, 3 * RADIUS)),
        "variable slide equal 1.0*step*dt",
        "region floor plane 0 0 0 0 0 1 side in move v_slide NULL NULL",
    ]
    lines += sphere_lines(positions, None, spins)
    lines += [
        f"fix wall all wall/jkr/marshall/region floor {material_words(e=0.5)}",
        "timestep 1e-10",
        "fix integrate all nve/sphere",
        "variable n equal f_wall[1]",
        "thermo_style custom step v_n",
        "thermo 10000",
        "run 40000",
        "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify format float %.17g",
    ]
    script = "\n".join(lines) + "\n"
    for ranks in (1, 2):
        lammps.run(script, tmp_path / f"np{ranks}", np=ranks)
    a = read_last_dump(tmp_path / "np1" / "final.dump")
    b = read_last_dump(tmp_path / "np2" / "final.dump")
    travelled = a[:, 1] + 2.5 * RADIUS
    deviation = np.abs(a[:, 1:] - b[:, 1:]).max(axis=0)
    print(
        f"carried {travelled.min() / RADIUS:.3f} .. {travelled.max() / RADIUS:.3f} r; 2 ranks vs 1: max |dx| "
        f"{deviation[:3].max() / RADIUS:.3e} r, |dv| {deviation[3:6].max():.3e} m/s, |d omega| "
        f"{deviation[6:].max():.3e} rad/s"
    )
    assert travelled.min() > 3.0 * RADIUS and np.all(a[:, 1] > 0.5 * RADIUS), "every sphere must cross x = 0"
    assert np.all(np.abs(a[:, 3] - z0) < 0.01 * RADIUS), "and stay on the plane"
    assert deviation[:3].max() < 1e-10 * RADIUS
    assert deviation[3:6].max() < 1e-8 and deviation[6:].max() < 1e-8 * 1e5


# --- primitive walls: xplane, yplane (against zplane), zcylinder (against the region) -----------------


def test_x_and_y_planes_are_the_z_plane_turned(lammps, tmp_path):
    """One oblique, spinning, damped impact on the lower and on the upper z wall, and the same two impacts
    turned by the cyclic permutations (X, Y, Z) -> (Z, X, Y) onto the x walls and -> (Y, Z, X) onto the
    y walls (proper rotations, so spins turn like positions): the same trajectories, turned."""
    s = wall_scales(RADIUS)
    top = 10 * RADIUS
    lower = np.array([0.5 * top, 0.5 * top, RADIUS + START_GAP])
    upper = np.array([0.5 * top, 0.5 * top, top - RADIUS - START_GAP])
    velocity = np.array([1.5 * s.v_star, -0.5 * s.v_star, -0.8 * s.v_star])
    spin = np.array([2e4, -3e4, 1e4])
    positions, velocities, spins = [], [], []
    for shift in (0, 1, 2):  # atoms 1, 2: z walls; 3, 4: x walls; 5, 6: y walls
        for p, v in ((lower, velocity), (upper, velocity * np.array([1.0, 1.0, -1.0]))):
            positions.append(np.roll(p, shift).tolist())
            velocities.append(np.roll(v, shift).tolist())
            spins.append(np.roll(spin, shift).tolist())
    lines = [scene_header((0.0, top, 0.0, top, 0.0, top))]
    lines += sphere_lines(positions, velocities, spins)
    material = material_words(e=0.5)
    lines += [
        "group onz id 1 2",
        "group onx id 3 4",
        "group ony id 5 6",
        f"fix wz onz wall/jkr/marshall zplane 0 {top!r} {material}",
        f"fix wx onx wall/jkr/marshall xplane 0 {top!r} {material}",
        f"fix wy ony wall/jkr/marshall yplane 0 {top!r} {material}",
        f"timestep {DT!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        "dump traj all custom 500 traj.dump id x y z vx vy vz omegax omegay omegaz",
        "dump_modify traj format float %.17g sort id",
        "run 10000",
    ]
    lammps.run("\n".join(lines) + "\n", tmp_path)
    frames = read_dump_frames(tmp_path / "traj.dump")
    worst = 0.0
    for atom in range(2, 6):
        shift = atom // 2
        reference = frames[:, atom % 2, :]
        for columns in (slice(1, 4), slice(4, 7), slice(7, 10)):
            turned_back = np.roll(frames[:, atom, columns], -shift, axis=1)
            scale = np.abs(reference[:, columns]).max()
            worst = max(worst, np.abs(turned_back - reference[:, columns]).max() / scale)
    slid = [abs(frames[-1, k, 1] - frames[0, k, 1]) / RADIUS for k in (0, 1)]
    spun = [np.abs(frames[-1, k, 7:10] - spin).max() for k in (0, 1)]
    print(
        f"z walls: slid {slid[0]:.3f} r and {slid[1]:.3f} r, spin changed by {spun[0]:.4g} and {spun[1]:.4g} "
        f"rad/s; x and y walls: largest relative difference {worst:.3e}"
    )
    assert min(slid) > 0.01 and min(spun) > 1e3, "both impacts must slide and change the spin"
    assert worst < 1e-10


# --- every region style -------------------------------------------------------------------------------

REGION_STYLES = {  # name: region command(s) (the last defined region is the wall), six spheres start inside
    "block": ["block -3 3 -3 3 -3 3"],
    "cylinder": ["cylinder y 0 0 3 -3 3"],
    "cone": ["cone z 0 0 2 4 -3 3"],
    "sphere": ["sphere 0 0 0 3.5"],
    "prism": ["prism -3 3 -3 3 -3 3 1 0.5 0"],
    "union": ["block -3 3 -3 3 -3 0", "sphere 0 0 0 3", "union 2 {0} {1}"],  # a dome
    "intersect": ["block -3 3 -3 3 -3 3", "sphere 0 0 0 3.6", "intersect 2 {0} {1}"],  # a rounded cube
    "outside a sphere": ["sphere 0 0 0 1.5 side out"],  # the spheres start outside, flying inwards
}


def test_every_region_style_holds_spheres(lammps, tmp_path):
    """Six spheres thrown at the walls of each region style (one group and fix per style, no pair style):
    at the end every sphere is stuck to a face and still in its region (LAMMPS's count(group, region))."""
    speed = 0.5  # m/s: sticks with e = 0.5 (V_cr = 6.06 v* = 1.1 m/s on a flat wall)
    directions = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
    tangential = np.roll(directions, 1, axis=1) * 0.2
    box = 6 * RADIUS
    lines = [scene_header((-box, box, -box, box, -box, box))]
    positions, velocities, wall_lines = [], [], []
    for k, (name, commands) in enumerate(REGION_STYLES.items()):
        ids = []
        for m, command in enumerate(commands):
            words = command.format(*[f"w{k}_{j}" for j in range(m)]).split()
            numeric = [
                f"{float(w) * RADIUS!r}"
                if re.fullmatch(r"-?[0-9.]+", w) and words[0] not in ("union", "intersect")
                else w
                for w in words[1:]
            ]
            if words[0] in ("cylinder", "cone"):
                numeric[0] = words[1]  # the axis
            ids.append(f"w{k}_{m}")
            wall_lines.append(f"region {ids[-1]} {words[0]} {' '.join(numeric)}")
        outside = name == "outside a sphere"
        start = 3.5 if outside else 1.0  # every face at least 0.2 r away
        for d, t in zip(directions, tangential):
            positions.append((start * RADIUS * d).tolist())
            velocities.append(((-1 if outside else 1) * speed * d + speed * t).tolist())
        first = len(positions) - 5
        wall_lines += [
            f"group g{k} id {first}:{first + 5}",
            f"fix wall{k} g{k} wall/jkr/marshall/region {ids[-1]} {material_words(e=0.5)}",
            f"variable in{k} equal count(g{k},{ids[-1]})",
        ]
    lines += sphere_lines(positions, velocities)
    lines += wall_lines
    report = " ".join(f"f_wall{k}[1] v_in{k}" for k in range(len(REGION_STYLES)))
    lines += [
        "timestep 2e-10",
        "fix integrate all nve/sphere",
        f"thermo_style custom step atoms {report}",
        "thermo 20000",
        "run 20000",
    ]
    result = lammps.run("\n".join(lines) + "\n", tmp_path)
    rows = [line.split() for line in result.log().splitlines() if re.match(r"^\s+20000\s", line)]
    values = [float(v) for v in rows[-1][1:]]
    assert values[0] == 6 * len(REGION_STYLES), "no atom may be lost"
    for k, name in enumerate(REGION_STYLES):
        contacts, inside = values[1 + 2 * k], values[2 + 2 * k]
        print(f"{name}: {contacts:.0f} live wall contacts, {inside:.0f} of 6 spheres in the region")
        assert inside == 6
        assert contacts >= 6
