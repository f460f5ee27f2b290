"""Hard case 6 (issue 6): a freely spinning adhesive agglomerate keeps its angular momentum.

216 spheres (6 x 6 x 6 simple cubic cluster, spacing 2 um, radii 1 um + 0.05-0.3 delta_C: every bond
starts as a JKR contact with overlap 0.1-0.6 delta_C), no gravity, no wall, all effects on (adhesion,
damping e = 0.7, sliding, rolling, twisting), rigid rotation omega0 = 1e4 rad/s plus random velocities
(0.03 m/s) and spins: the contacts slide, roll and twist. Total angular momentum about the centre of mass,
L = sum m (x - x_cm) x v + sum (2/5) m r^2 omega, must stay within 1e-8 relative over 1e4 steps.
Why it can: every contact applies equal and opposite forces and torques whose moments cancel with the lever
arms r - delta/2 (D6), and velocity Verlet with nve/sphere conserves L of such forces exactly up to round-off.
(With the bare radii as lever arms the drift would be ~ delta n x F_S per step per contact.)
"""

import numpy as np
from hard_oracle import deck_timestep
from scene import DENSITY, POISSON, RADIUS, YOUNG, equal_spheres, header, material_words, run_table

CELLS = 6
STEPS = 10_000
OMEGA0 = np.array([0.0, 3e3, 1e4])  # rad/s


def test_spinning_agglomerate_keeps_angular_momentum(lammps, tmp_path):
    rng = np.random.default_rng(6)
    scales = equal_spheres()
    count = CELLS**3
    # lattice spacing 2 r_p; radii r_p + (0.05 ... 0.3) delta_C: neighbours overlap by 0.1 ... 0.6 delta_C
    spacing = 2 * RADIUS
    radii = RADIUS + scales.delta_C * rng.uniform(0.05, 0.3, count)
    grid = np.array([(i, j, k) for i in range(CELLS) for j in range(CELLS) for k in range(CELLS)], dtype=float)
    positions = (grid - (CELLS - 1) / 2) * spacing
    velocities = np.cross(OMEGA0, positions) + rng.normal(0.0, 0.03, (count, 3))
    spins = rng.normal(0.0, 2e4, (count, 3))
    dt = deck_timestep(scales.m_eff, scales.R, YOUNG, POISSON, 0.03, 0.1, float(radii.min()), DENSITY)
    half = 4 * CELLS * RADIUS
    lines = [header((-half, half, -half, half, -half, half))]
    for p in positions.tolist():
        lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {p[2]!r}")
    for k, (r, v, w) in enumerate(zip(radii.tolist(), velocities.tolist(), spins.tolist()), start=1):
        lines.append(
            f"set atom {k} diameter {2 * r!r} density {DENSITY!r} vx {v[0]!r} vy {v[1]!r} vz {v[2]!r} "
            f"omega {w[0]!r} {w[1]!r} {w[2]!r}"
        )
    lines += [
        "pair_style jkr/marshall",
        f"pair_coeff * * {material_words(e=0.7)}",
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "compute omega all property/atom omegax omegay omegaz",
        "variable sx atom 0.4*mass*radius^2*c_omega[1]",
        "variable sy atom 0.4*mass*radius^2*c_omega[2]",
        "variable sz atom 0.4*mass*radius^2*c_omega[3]",
        "compute spin all reduce sum v_sx v_sy v_sz",
        "compute contacts all pair/local p7",
        "compute states all reduce max c_contacts inputs local",
        "compute slip all pair/local p2 p3 p4",
        "compute tangential all reduce max c_slip[1] c_slip[2] c_slip[3] inputs local",
        "compute n_contacts all reduce sum c_contacts inputs local",
        'fix trace all print 100 "$(step) $(angmom(all,x):%.17g) $(angmom(all,y):%.17g) $(angmom(all,z):%.17g) '
        "$(c_spin[1]:%.17g) $(c_spin[2]:%.17g) $(c_spin[3]:%.17g) $(c_tangential[1]:%.6g) $(c_tangential[2]:%.6g) "
        '$(c_tangential[3]:%.6g)" file angmom.txt screen no',
        "thermo 1000",
        "thermo_style custom step ke c_n_contacts",
        f"run {STEPS}",
    ]
    table = run_table(lammps, lines, tmp_path, "angmom.txt")
    assert np.isfinite(table).all()
    L = table[:, 1:4] + table[:, 4:7]
    change = np.linalg.norm(L - L[0], axis=1).max() / np.linalg.norm(L[0])
    spin_share = np.linalg.norm(table[0, 4:7]) / np.linalg.norm(L[0])
    exchanged = np.linalg.norm(table[:, 4:7] - table[0, 4:7], axis=1).max() / np.linalg.norm(L[0])
    print(
        f"{count} spheres, dt = {dt:.4g} s, {STEPS} steps: |L - L0|/|L0| <= {change:.3g}; spin part "
        f"{spin_share:.3g} of |L0|, spin-orbit exchange up to {exchanged:.3g} of |L0|; largest |F_S| "
        f"{table[:, 7].max():.3g} N, |M_R| {table[:, 8].max():.3g} N m, |M_t| {table[:, 9].max():.3g} N m"
    )
    # the tangential effects did act, and moved angular momentum between spins and orbits
    assert table[:, 7].max() > 0 and table[:, 8].max() > 0 and table[:, 9].max() > 0
    assert exchanged > 1e-4
    assert change < 1e-8
