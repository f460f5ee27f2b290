"""Hard case 9 (issue 6): necked contacts that straddle a processor boundary and the periodic boundary while
their pairs migrate between ranks keep their history: 2 MPI ranks reproduce the serial run.

Box periodic in x (L = 8 r_p), 2 ranks split x (boundaries at x = 0 = L and x = L/2). Four adhesive pairs
(w = 30 mJ/m^2, e = 0.9, all effects on), axes along x, x, the xy diagonal and y; each starts in contact
(overlap 0.2 delta_C) and is pulled apart at 0.2 m/s (below sticking), so it swings into the neck (down to
about -0.6 delta_C) and back, with sliding, rolling and twisting springs loaded by a relative tangential
velocity and spins. Every pair drifts at 2 m/s along x: in 2e4 steps it crosses both boundaries ~5 times.

Asserted: the necks really formed (overlap < -0.3 delta_C at some time) and held (no break: overlap
> -delta_C), every pair crossed the box at least 3 times, and final positions, velocities and spins, and the
rolling torque |M_R| (a pure function of the rolling spring history) every 2000 steps agree between 1 and 2
ranks to 1e-10 relative (newton on: 2 ranks against serial; newton off: 2 ranks against serial newton off,
and serial newton off against newton on). A lost or mis-transferred history would change the trajectory at
the first crossing (the sliding force reaches 2e-9 N = 0.03 F_C, the rolling torque 5e-16 N m).
"""

import math

import numpy as np
from hard_oracle import deck_timestep
from scene import (
    DENSITY,
    POISSON,
    RADIUS,
    YOUNG,
    equal_spheres,
    header,
    material_words,
    read_dump_local_frames,
    read_last_dump,
    read_table,
)

STEPS = 20_000
BOX_X = 8 * RADIUS
DRIFT = np.array([2.0, 0.0, 0.0])  # m/s, common velocity of every pair
PULL = 0.2  # m/s, relative separation speed
AXES = [(1.0, 0.0, 0.0), (1.0, 0.0, 0.0), (math.sqrt(0.5), math.sqrt(0.5), 0.0), (0.0, 1.0, 0.0)]


def edge_script(newton: str, dt: float) -> str:
    scales = equal_spheres()
    spacing_y = 6 * RADIUS
    box = (0.0, BOX_X, -4 * RADIUS, spacing_y * len(AXES) + 4 * RADIUS, -4 * RADIUS, 4 * RADIUS)
    # split x only (one rank: the whole box)
    start = header(box, boundary="p f f", newton=newton, extra_atom_modify="sort 0 0")
    lines = [start.replace("region box", "processors * 1 1\nregion box", 1)]
    rng = np.random.default_rng(9)
    settings = []
    for k, axis in enumerate(AXES):
        n = np.array(axis)
        # pair 0 starts straddling the periodic boundary, pair 1 the processor boundary, the others between
        centre = np.array([[0.0, 0.5 * BOX_X, 0.25 * BOX_X, 0.75 * BOX_X][k], k * spacing_y, 0.0])
        half = 0.5 * (2 * RADIUS - 0.2 * scales.delta_C)
        tangent = np.cross(n, [0.0, 0.0, 1.0])
        for sign, atom in ((-1, 2 * k + 1), (1, 2 * k + 2)):
            p = centre + sign * half * n
            p[0] %= BOX_X
            v = DRIFT + sign * 0.5 * PULL * n + sign * 0.5 * 0.05 * tangent
            w = rng.normal(0.0, 1e4, 3).tolist()
            p, v = p.tolist(), v.tolist()
            lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}")
            settings.append(
                f"set atom {atom} diameter {2 * RADIUS!r} density {DENSITY!r} "
                f"vx {v[0]!r} vy {v[1]!r} vz {v[2]!r} omega {w[0]!r} {w[1]!r} {w[2]!r}"
            )
    lines += settings
    lines += [
        "pair_style jkr/marshall",
        f"pair_coeff * * {material_words(e=0.9)}",
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "compute pairs all pair/local p6 p7",
        "compute extremes all reduce min c_pairs[1] inputs local",
        "compute n_alive all reduce sum c_pairs[2] inputs local",
        'fix trace all print 20 "$(step) $(c_extremes:%.10g)" file necks.txt screen no',
        "compute ids all property/local patom1 patom2",
        "compute history all pair/local p2 p3 p4 p6",
        f"dump contacts all local {STEPS // 10} contacts.dump c_ids[1] c_ids[2] c_history[1] c_history[2] "
        "c_history[3] c_history[4]",
        "dump_modify contacts format float %.17g",
        "thermo 2000",
        f"run {STEPS}",
        "write_dump all custom final.dump id xu yu zu vx vy vz omegax omegay omegaz modify format float %.17g sort id",
    ]
    return "\n".join(lines) + "\n"


def contact_table(workdir) -> np.ndarray:
    """Contacts of every dumped frame (every STEPS/10 steps), each frame sorted by (smaller id, larger id):
    rows id1 id2 |F_S| |M_R| |M_t| delta, frames stacked."""
    frames = []
    for _, rows in read_dump_local_frames(workdir / "contacts.dump"):
        rows = rows[rows[:, 5] != 0.0]  # pairs within the cutoff but not in contact report zeros
        ids = np.sort(rows[:, :2], axis=1)
        rows = np.column_stack([ids, rows[:, 2:]])
        frames.append(rows[np.lexsort((rows[:, 1], rows[:, 0]))])
    return np.vstack(frames)


def test_necks_across_rank_and_periodic_boundaries(lammps, tmp_path):
    scales = equal_spheres()
    dt = deck_timestep(scales.m_eff, scales.R, YOUNG, POISSON, 0.03, 2.0 * PULL, RADIUS, DENSITY)
    runs = {}
    for label, np_, newton in (
        ("serial", 1, "on"),
        ("2 ranks", 2, "on"),
        ("serial newton off", 1, "off"),
        ("2 ranks newton off", 2, "off"),
    ):
        workdir = tmp_path / label.replace(" ", "_")
        lammps.run(edge_script(newton, dt), workdir, np=np_)
        runs[label] = (
            read_last_dump(workdir / "final.dump"),
            contact_table(workdir),
            read_table(workdir / "necks.txt"),
        )

    atoms, contacts, necks = runs["serial"]
    assert np.isfinite(atoms).all()
    min_overlap = necks[:, 1].min() / scales.delta_C
    crossings = DRIFT[0] * STEPS * dt / BOX_X
    print(
        f"dt = {dt:.4g} s: deepest neck {min_overlap:.3f} delta_C, each pair crossed the box {crossings:.2f} "
        f"times; {len(contacts)} contacts alive at the end"
    )
    assert -1.0 < min_overlap < -0.3
    assert crossings > 3
    assert len(contacts) == len(AXES) * 11, "a neck broke"
    assert atoms[:, 1].min() > 3 * BOX_X, "the pairs did not migrate"

    for label, reference in (
        ("2 ranks", "serial"),
        ("2 ranks newton off", "serial newton off"),
        ("serial newton off", "serial"),
    ):
        atoms, contacts, _ = runs[reference]
        other_atoms, other_contacts, _ = runs[label]
        assert other_atoms.shape == atoms.shape and other_contacts.shape == contacts.shape
        position = np.abs(other_atoms[:, 1:4] - atoms[:, 1:4]).max() / RADIUS
        velocity = np.abs(other_atoms[:, 4:7] - atoms[:, 4:7]).max() / np.abs(atoms[:, 4:7]).max()
        spin = np.abs(other_atoms[:, 7:10] - atoms[:, 7:10]).max() / np.abs(atoms[:, 7:10]).max()
        # |M_R| is the rolling spring alone (no damping term, D4); |F_S| and |M_t| also hold damping terms that
        # compute pair/local evaluates with ghost velocities a half step old (see docs/hard_cases.md), so they
        # differ between decompositions even when the trajectories are identical: reported, not asserted.
        history = np.abs(other_contacts[:, 3] - contacts[:, 3]).max() / np.abs(contacts[:, 3]).max()
        damped = max(np.abs(other_contacts[:, c] - contacts[:, c]).max() / np.abs(contacts[:, c]).max() for c in (2, 4))
        print(
            f"{label} vs {reference}: positions {position:.2g} r_p, velocities {velocity:.2g}, spins {spin:.2g}, "
            f"|M_R| {history:.2g} (relative); |F_S|, |M_t| from compute pair/local {damped:.2g}"
        )
        assert np.array_equal(other_contacts[:, :2], contacts[:, :2])
        assert max(position, velocity, spin, history) < 1e-10
