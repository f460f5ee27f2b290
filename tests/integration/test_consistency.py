"""One trajectory whatever the parallel layout: newton on/off, 1 or 2 MPI ranks, and a restart in the middle
(contact history through fix NEIGH_HISTORY, wall history through restart_peratom).

Scene: packing.py, 216 adhesive spheres colliding with each other and with the wall for 2000 steps.
"""

from pathlib import Path

import numpy as np
import pytest
from packing import continuation_script, packing_script
from scene import (
    EQUILIBRIUM_OVERLAP_RATIO,
    RADIUS,
    WORK_OF_ADHESION,
    JkrScales,
    effective_modulus,
    equal_spheres,
    header,
    material_words,
    read_dump_frames,
    read_dump_local_frames,
    read_last_dump,
    sphere_mass,
)

STEPS = 2000
DIAMETER = 2 * RADIUS


def final_positions(workdir: Path) -> np.ndarray:
    return read_last_dump(workdir / "final.dump")[:, 1:4]


def alive_contacts(workdir: Path) -> int:
    step, rows = read_dump_local_frames(workdir / "contacts.dump")[-1]
    return int((rows[:, 0] > 0).sum()) if rows.size else 0


def uninterrupted(lammps, workdir, newton="on", np_=1, e=0.5, model_keywords=""):
    lammps.run(packing_script(newton, STEPS, e=e, model_keywords=model_keywords), workdir, np=np_)
    return final_positions(workdir)


def test_newton_and_mpi_ranks_give_one_trajectory(lammps, tmp_path):
    reference = uninterrupted(lammps, tmp_path / "on-1")
    contacts = alive_contacts(tmp_path / "on-1")
    wall_contacts = int((reference[:, 2] < RADIUS).sum())
    print(f"{contacts} sphere contacts and {wall_contacts} wall contacts alive after {STEPS} steps")
    assert contacts >= 100
    assert wall_contacts >= 10
    for newton, ranks in (("off", 1), ("on", 2), ("off", 2)):
        other = uninterrupted(lammps, tmp_path / f"{newton}-{ranks}", newton, ranks)
        deviation = np.abs(other - reference).max() / DIAMETER
        print(f"newton {newton}, {ranks} rank(s): max |dx| / d = {deviation:.3e}")
        assert deviation < 1e-8


@pytest.mark.parametrize("newton, ranks", [("on", 2), ("off", 1)])
def test_list_rebuilds_keep_contact_history(lammps, tmp_path, newton, ranks):
    """A skin of 0.2 r never rebuilds the neighbour list in this run, 0.02 r rebuilds it about ten times
    (pairs change owner and orientation, atoms change rank): the contact histories handed over by fix
    NEIGH_HISTORY (transfer_history: sliding spring changes sign, rolling/twisting springs and touch do
    not) must give the same trajectory."""
    runs = {}
    for skin in (0.2, 0.02):
        workdir = tmp_path / f"skin{skin}"
        lammps.run(packing_script(newton, STEPS, skin=skin * RADIUS), workdir, np=ranks)
        builds = [
            int(line.split("=")[1])
            for line in (workdir / "log.lammps").read_text().splitlines()
            if line.startswith("Neighbor list builds")
        ]
        runs[skin] = (final_positions(workdir), builds[0])
    print(f"newton {newton}, {ranks} rank(s): list builds {runs[0.2][1]} vs {runs[0.02][1]}")
    assert runs[0.2][1] == 0 and runs[0.02][1] >= 5
    deviation = np.abs(runs[0.2][0] - runs[0.02][0]).max() / DIAMETER
    print(f"  max |dx| / d = {deviation:.3e}")
    assert deviation < 1e-8


@pytest.mark.parametrize("ranks", [1, 2])
def test_restart_continues_the_trajectory(lammps, tmp_path, ranks):
    """Without viscous damping (e = 1) the forces depend on positions, spins and history only, so a run
    continued from a restart file must retrace the uninterrupted one (here: written serially, read by
    `ranks` ranks)."""
    reference = uninterrupted(lammps, tmp_path / "whole", e=1.0)
    assert alive_contacts(tmp_path / "whole") >= 100
    lammps.run(packing_script("on", STEPS // 2, restart_file="half.restart", e=1.0), tmp_path / "first")
    second = tmp_path / "first"
    lammps.run(continuation_script("on", STEPS // 2, "half.restart", e=1.0), second, np=ranks)
    deviation = np.abs(final_positions(second) - reference).max() / DIAMETER
    print(f"restart read by {ranks} rank(s): max |dx| / d = {deviation:.3e}")
    assert deviation < 1e-10


@pytest.mark.parametrize("keywords", ["stiffness_scale 0.01", "rolling_damping 1", "events exact"])
def test_restart_keeps_the_model_setting(lammps, tmp_path, keywords):
    """stiffness_scale, rolling_damping and events are pair style settings written to the restart file (events
    with the history slot of physics.md (4.5)): the continued run retraces its uninterrupted self, which differs
    from the default one (so a lost setting would show)."""
    reduced = tmp_path / "reduced"
    lammps.run(packing_script("on", STEPS, e=1.0, model_keywords=keywords), reduced)
    physical = uninterrupted(lammps, tmp_path / "physical", e=1.0)
    lammps.run(
        packing_script("on", STEPS // 2, restart_file="half.restart", e=1.0, model_keywords=keywords),
        tmp_path / "first",
    )
    lammps.run(continuation_script("on", STEPS // 2, "half.restart", e=1.0, wall_keywords=keywords), tmp_path / "first")
    difference = np.abs(final_positions(reduced) - physical).max() / DIAMETER
    deviation = np.abs(final_positions(tmp_path / "first") - final_positions(reduced)).max() / DIAMETER
    print(f"{keywords} vs default: {difference:.3e} d; restarted vs uninterrupted: {deviation:.3e} d")
    assert difference > 1e-6
    assert deviation < 1e-10


@pytest.mark.parametrize("ranks, keywords", [(1, ""), (2, ""), (1, "events exact"), (2, "events exact")])
def test_restart_with_damping_continues_the_trajectory(lammps, tmp_path, ranks, keywords):
    """With damping (e = 0.5) the forces depend on the velocity. A run that starts recomputes them with
    the full-step velocity v(n), where the uninterrupted run used Verlet's half-step v(n - 1/2) (and, with
    events exact, the rate of physics.md (4.5) and the shares of the step's events); the plugin's
    restart-forces fix writes the last step's forces into the restart file and puts them back at the first
    setup, so the continued run retraces the uninterrupted one."""
    reference = uninterrupted(lammps, tmp_path / "whole", e=0.5, model_keywords=keywords)
    lammps.run(
        packing_script("on", STEPS // 2, restart_file="half.restart", e=0.5, model_keywords=keywords),
        tmp_path / "first",
    )
    lammps.run(
        continuation_script("on", STEPS // 2, "half.restart", e=0.5, wall_keywords=keywords),
        tmp_path / "first",
        np=ranks,
    )
    log = (tmp_path / "first" / "log.lammps").read_text()
    assert "forces and torques of the last step restored" in log
    deviation = np.abs(final_positions(tmp_path / "first") - reference).max() / DIAMETER
    print(f"damped restart read by {ranks} rank(s): max |dx| / d = {deviation:.3e}")
    assert deviation < 1e-10


def test_restart_after_changed_velocities_recomputes_the_forces(lammps, tmp_path):
    """If the state was changed after read_restart (here one velocity), the saved forces no longer belong
    to it: they are not restored, the run recomputes them (and so departs from the reference)."""
    reference = uninterrupted(lammps, tmp_path / "whole", e=0.5)
    lammps.run(packing_script("on", STEPS // 2, restart_file="half.restart", e=0.5), tmp_path / "first")
    script = continuation_script("on", STEPS // 2, "half.restart", e=0.5)
    script = script.replace("comm_modify vel yes", "comm_modify vel yes\nset atom 1 vx 1e-3")
    lammps.run(script, tmp_path / "first")
    log = (tmp_path / "first" / "log.lammps").read_text()
    assert "atoms changed since the restart file was written: forces recomputed" in log
    deviation = np.abs(final_positions(tmp_path / "first") - reference).max() / DIAMETER
    assert deviation > 1e-6


def rotating_pair_script(neigh_modify: str, newton: str) -> str:
    """Two stuck spheres turning about y like a rigid dumbbell (Omega = 5e5 rad/s, both spinning with it),
    plus a small extra slip, roll and twist of sphere 2 that loads the sliding, rolling and twisting
    springs elastically. In 14000 steps the pair turns by ~200 degrees, so the neighbour list swaps i and j."""
    s = equal_spheres()
    gap = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    turn_rate = 5e5
    return (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS), newton=newton)
        + f"""
create_atoms 1 single 0 0 {-gap / 2!r}
create_atoms 1 single 0 0 {gap / 2!r}
set type 1 diameter {2 * RADIUS!r}
set type 1 density 2500
set atom 1 vx {-turn_rate * gap / 2!r} omega 0 {turn_rate!r} 0
set atom 2 vx {turn_rate * gap / 2 + 0.08!r} omega 2e4 {turn_rate + 2e4!r} 5e4
pair_style jkr/marshall damping off
pair_coeff * * {material_words(e=1.0)}
neighbor {0.2 * RADIUS!r} bin
neigh_modify {neigh_modify}
timestep 5e-10
fix integrate all nve/sphere
compute pl all pair/local p2 p3 p4 p7
dump contacts all local 14000 contacts.dump c_pl[4] c_pl[1] c_pl[2] c_pl[3]
run 14000
write_dump all custom final.dump id x y z vx vy vz modify format float %.17g
"""
    )


@pytest.mark.parametrize("newton, ranks", [("on", 1), ("on", 2), ("off", 1), ("off", 2)])
def test_rotating_pair_keeps_spring_history_through_list_rebuilds(lammps, tmp_path, newton, ranks):
    """Rebuilding the list every step (the pair changes orientation in the list and, with 2 ranks, its
    owner) must give the trajectory of a run that never rebuilds: the handed-over history must be the
    partner's view of the same springs (transfer_history)."""
    lammps.run(rotating_pair_script("once yes", "on"), tmp_path / "never")
    lammps.run(rotating_pair_script("every 1 delay 0 check no", newton), tmp_path / "every", np=ranks)
    reference = final_positions(tmp_path / "never")
    rebuilt = final_positions(tmp_path / "every")
    assert reference[0, 2] > reference[1, 2], "the pair must have turned over (z order of 1 and 2 swapped)"
    _, rows = read_dump_local_frames(tmp_path / "every" / "contacts.dump")[-1]
    assert len(rows) == 1 and rows[0, 0] > 0, "the contact must still be alive"
    assert rows[0, 1] > 0 and rows[0, 2] > 0 and rows[0, 3] > 0, "all three springs must be loaded"
    deviation = np.abs(rebuilt - reference).max() / DIAMETER
    print(f"newton {newton}, {ranks} rank(s), list rebuilt every step: max |dx| / d = {deviation:.3e}")
    assert deviation < 1e-10


def wall_drift_script() -> str:
    """Three spheres stuck to the wall z = 0, drifting at 2 m/s along periodic x across the rank boundary
    (processors 2 1 1) while they swing into the neck and back (pushed off the wall at 0.20-0.22 m/s, below the
    wall's sticking speed 0.24 m/s) and rock on loaded rolling and twisting springs (sliding off, so that
    the drift is not braked)."""
    wall = JkrScales(R=RADIUS, m_eff=sphere_mass(), E_eff=effective_modulus(), w=WORK_OF_ADHESION)
    z0 = RADIUS - 0.2 * wall.delta_C
    box = (0.0, 8 * RADIUS, -4 * RADIUS, 16 * RADIUS, 0.0, 6 * RADIUS)
    start = header(box, boundary="p f f", extra_atom_modify="sort 0 0")
    lines = [start.replace("region box", "processors * 1 1\nregion box", 1)]
    for k in range(3):
        lines.append(f"create_atoms 1 single {(1.0 + 2.5 * k) * RADIUS!r} {4.0 * k * RADIUS!r} {z0!r}")
    lines += [
        f"set type 1 diameter {2 * RADIUS!r}",
        "set type 1 density 2500",
        "set atom 1 vx 2.0 vz 0.2 omega 3e4 -2e4 5e4",
        "set atom 2 vx 2.0 vz 0.21 omega -1e4 4e4 -3e4",
        "set atom 3 vx 2.0 vz 0.22 omega 2e4 1e4 8e4",
        "pair_style jkr/marshall sliding off",
        f"pair_coeff * * {material_words(e=0.9)}",
        f"fix wall all wall/jkr/marshall zplane 0.0 NULL {material_words(e=0.9)} sliding off",
        f"neighbor {0.2 * RADIUS!r} bin",
        "timestep 1e-10",
        "fix integrate all nve/sphere",
        "dump traj all custom 20 traj.dump id xu y z omegax omegay omegaz",
        "dump_modify traj format float %.17g sort id",
        "run 20000",
        "write_dump all custom final.dump id xu y z vx vy vz omegax omegay omegaz modify format float %.17g",
    ]
    return "\n".join(lines) + "\n"


def test_wall_history_migrates_with_atoms(lammps, tmp_path):
    """The per-atom wall history (touch flag of the neck, rolling and twisting springs) must travel with the
    atom to the other rank: 2 ranks reproduce the serial run."""
    wall = JkrScales(R=RADIUS, m_eff=sphere_mass(), E_eff=effective_modulus(), w=WORK_OF_ADHESION)
    for ranks in (1, 2):
        lammps.run(wall_drift_script(), tmp_path / f"np{ranks}", np=ranks)
    serial = read_dump_frames(tmp_path / "np1" / "traj.dump")
    overlap = RADIUS - serial[:, :, 3]
    print(
        f"overlap range {overlap.min() / wall.delta_C:.3f} .. {overlap.max() / wall.delta_C:.3f} delta_C, "
        f"x travelled {(serial[-1, :, 1] - serial[0, :, 1]).min() / RADIUS:.2f} r"
    )
    assert overlap.min() < -0.3 * wall.delta_C, "the spheres must swing into the neck"
    assert overlap.min() > -wall.delta_C, "the necks must hold"
    # the 2 ranks split x at 0 (= 8 r) and 4 r: 4 r of travel crosses one of them
    assert (serial[-1, :, 1] - serial[0, :, 1]).min() > 3.9 * RADIUS, "every sphere must cross a rank boundary"
    a = read_last_dump(tmp_path / "np1" / "final.dump")
    b = read_last_dump(tmp_path / "np2" / "final.dump")
    position_deviation = np.abs(a[:, 1:4] - b[:, 1:4]).max() / DIAMETER
    spin_deviation = np.abs(a[:, 7:10] - b[:, 7:10]).max() / np.abs(a[:, 7:10]).max()
    print(f"2 ranks vs 1: max |dx| / d = {position_deviation:.3e}, max |d omega| / |omega| = {spin_deviation:.3e}")
    assert position_deviation < 1e-10
    assert spin_deviation < 1e-10
