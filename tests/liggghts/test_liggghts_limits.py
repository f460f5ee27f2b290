"""Sliding, rolling and twisting reach their limits through LIGGGHTS (physics.md §5-7), the twin of
tests/integration/test_limits.py with the same oracles.

A pair held at the JKR equilibrium overlap (F_ne = 0, x = 1) with prescribed, constant kinematics and no
integrator (the geometry stays fixed while the springs load): sphere 2 on top of sphere 1 is dragged
(v along x), rolled (Omega along y) or twisted (Omega along the normal z). LIGGGHTS reports per-atom
totals only, so each effect runs alone (the others off in the model string and settings), and the force or
torque on sphere 2 is that effect's: |F_S| = 2 mu F_C (5.5), |M_R| = 4 F_C theta R (6.4)-(6.5),
|M_t| = (3 pi / 16) a0 2 mu F_C (7.4), reached (to 1e-6; measured 1e-9) and never exceeded.
"""

import math

import numpy as np
import pytest
from decks import header, materials, model
from scene import EQUILIBRIUM_OVERLAP_RATIO, MU, RADIUS, THETA, equal_spheres, read_dump_frames

DT, STEPS, EVERY = 1e-10, 5000, 50


def held_pair(liggghts, workdir, model_string, motion, column):
    s = equal_spheres()
    gap = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    text = (
        header((-4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 4 * RADIUS, -4 * RADIUS, 6 * RADIUS))
        + materials(1, e=0.5)
        + f"""
pair_style gran {model_string}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single 0 0 {gap!r} units box
set atom * diameter {2 * RADIUS!r} density 2500
set atom 2 {motion}
neighbor {0.2 * RADIUS!r} bin
timestep {DT!r}
dump d all custom {EVERY} held.dump id fx fy fz tqx tqy tqz
dump_modify d format "%d %.17g %.17g %.17g %.17g %.17g %.17g" sort id
run {STEPS}
"""
    )
    liggghts.run(text, workdir)
    frames = read_dump_frames(workdir / "held.dump")
    assert len(frames) == STEPS // EVERY + 1
    # sphere 2's force or torque component of the effect; the normal force stays 0 (equilibrium)
    assert np.max(np.abs(frames[:, 1, 3])) < 1e-3 * s.F_C
    return np.abs(frames[:, 1, column]), s


CASES = {
    "sliding": (model(True, False, "twisting off"), "vx 0.01", 1, lambda s: 2 * MU * s.F_C),
    "rolling": (model(False, True, "twisting off"), "omegay 1e5", 5, lambda s: 4 * s.F_C * THETA * s.R),
    "twisting": (
        model(False, True, "twisting on"),
        "omegaz 1e5",
        6,
        lambda s: 3 * math.pi / 16 * s.a0 * 2 * MU * s.F_C,
    ),
}


@pytest.mark.parametrize("name", list(CASES))
def test_limit_is_reached_and_never_exceeded(liggghts, tmp_path, name):
    model_string, motion, column, limit_of = CASES[name]
    value, s = held_pair(liggghts, tmp_path, model_string, motion, column)
    limit = limit_of(s)
    print(f"{name}: first sample {value[1] / limit:.4f} of the limit, last {value[-1] / limit:.9f}")
    assert value[1] < 0.7 * limit, f"{name} spring must start below its limit"
    late = slice(len(value) * 3 // 4, None)
    assert np.max(np.abs(value[late] / limit - 1.0)) < 1e-6, f"{name} must sit at its limit"
    assert np.all(value <= limit * (1 + 1e-6)), f"{name} must never exceed its limit"
