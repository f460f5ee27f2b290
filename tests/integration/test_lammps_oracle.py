"""jkr/marshall against LAMMPS's own `pair granular` jkr as the oracle (physics.md §11.1, D1).

With `break pulloff` and damping, sliding, rolling and twisting off, jkr/marshall is the JKR law LAMMPS
implements (cohesion gamma = w/2, closed-form a(delta) vs LAMMPS's quartic root, break at -3^{-2/3} delta_C):
two-sphere collisions, head-on and oblique, sticking and bouncing, must follow the same trajectory.
pair granular gets zero damping (viscoelastic eta_n0 = 0) and no tangential force (linear_nohistory 0 0).
"""

import numpy as np
import pytest
from impacts import ImpactType, impact_script
from scene import DENSITY, POISSON, RADIUS, WORK_OF_ADHESION, YOUNG, equal_spheres, material_words, read_dump_frames

DT = 1e-11
STEPS = 30000  # ~ 26 t*: several oscillations of the stuck pairs, full separation of the bouncing ones
SPEEDS_V_STAR = [0.5, 0.8, 1.2, 2.0, 5.0]  # stick below, bounce above 0.9613 v*

OURS = "pair_style jkr/marshall break pulloff damping off sliding off rolling off twisting off"
OURS_COEFF = f"pair_coeff * * {material_words()}"
ORACLE = "pair_style granular"
ORACLE_COEFF = (
    f"pair_coeff * * jkr {YOUNG!r} 0.0 {POISSON!r} {WORK_OF_ADHESION / 2!r} "
    "damping viscoelastic tangential linear_nohistory 0.0 0.0"
)


@pytest.mark.parametrize("offset", [0.0, 0.6], ids=["head-on", "oblique"])
def test_trajectories_match_pair_granular_jkr(lammps, tmp_path, offset):
    s = equal_spheres()
    speeds = [f * s.v_star for f in SPEEDS_V_STAR]
    kinds = [ImpactType(1, RADIUS, DENSITY)]
    frames = {}
    for name, style, coeff in (("ours", OURS, OURS_COEFF), ("oracle", ORACLE, ORACLE_COEFF)):
        script, impacts = impact_script(kinds, [speeds], style, coeff, "", DT, STEPS, offset=offset, dump_every=100)
        lammps.run(script, tmp_path / name)
        frames[name] = read_dump_frames(tmp_path / name / "traj.dump")
    ours, oracle = frames["ours"], frames["oracle"]
    assert ours.shape == oracle.shape and ours.shape[0] == STEPS // 100 + 1

    stuck = 0
    worst_gap = worst_velocity = 0.0
    for _, id1, id2, speed in impacts:
        k1, k2 = id1 - 1, id2 - 1  # rows are sorted by id, ids start at 1
        for traj in (ours, oracle):
            assert np.all(np.isfinite(traj))
        gap_ours = np.linalg.norm(ours[:, k2, 2:5] - ours[:, k1, 2:5], axis=1) - 2 * RADIUS
        gap_oracle = np.linalg.norm(oracle[:, k2, 2:5] - oracle[:, k1, 2:5], axis=1) - 2 * RADIUS
        rel_v_ours = ours[:, k2, 5:8] - ours[:, k1, 5:8]
        rel_v_oracle = oracle[:, k2, 5:8] - oracle[:, k1, 5:8]
        worst_gap = max(worst_gap, np.max(np.abs(gap_ours - gap_oracle)) / s.delta_C)
        worst_velocity = max(worst_velocity, np.max(np.linalg.norm(rel_v_ours - rel_v_oracle, axis=1)) / speed)
        stuck += gap_ours[-1] < 0.5 * s.delta_C
    print(
        f"offset {offset}: max |gap difference| = {worst_gap:.3e} delta_C, "
        f"max |relative velocity difference| = {worst_velocity:.3e} V; {stuck} of {len(impacts)} stuck"
    )
    assert 0 < stuck < len(impacts), "the scene must contain sticking and bouncing collisions"
    assert worst_gap < 1e-6
    assert worst_velocity < 1e-6
