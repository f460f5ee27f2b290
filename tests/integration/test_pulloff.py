"""Displacement-controlled pull-off of two equal spheres (physics.md §2, §3, D1, (9.8)).

Sphere 1 is held, sphere 2 is pulled away at constant speed by fix move, from the equilibrium overlap
through the neck until the contact breaks. Damping is off, so the force is the quasi-static JKR force at
every step whatever the speed. Measured: the most tensile force (-F_C), the overlap at which the contact
breaks (-delta_C for `break neck`, -3^{-2/3} delta_C for `break pulloff`), the JKR curve F(delta) and a(delta)
along the way, and single() (compute pair/local) against the force the pair style applied.
"""

import numpy as np
import pytest
from pulloff_checks import PULL_SPEED, check_pulloff, pulloff_schedule
from scene import (
    PULLOFF_OVERLAP_RATIO,
    RADIUS,
    header,
    material_words,
    read_table,
)


def run_pulloff(lammps, tmp_path, break_rule):
    s, dt, start_overlap, steps = pulloff_schedule(break_rule)
    script = (
        header((-4 * RADIUS, 8 * RADIUS, -3 * RADIUS, 3 * RADIUS, -3 * RADIUS, 3 * RADIUS))
        + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single {2 * RADIUS - start_overlap!r} 0 0
set type 1 diameter {2 * RADIUS!r}
set type 1 density 2500
pair_style jkr/marshall damping off sliding off rolling off twisting off break {break_rule}
pair_coeff * * {material_words()}
neighbor {0.2 * RADIUS!r} bin
timestep {dt!r}
group held id 1
group pulled id 2
fix hold held move linear 0 0 0
fix pull pulled move linear {PULL_SPEED!r} 0 0
compute pl all pair/local p1 p5 p6 p7
compute sums all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] inputs local
variable force equal c_sums[1]
variable radius equal c_sums[2]
variable state equal c_sums[4]
variable gap equal x[2]-x[1]
variable fx2 equal fx[2]
variable s equal step
fix out all print 1 "${{s}} ${{force}} ${{radius}} ${{state}} ${{gap}} ${{fx2}}" file pull.txt screen no
thermo_modify format float %.17g
run {steps}
"""
    )
    lammps.run(script, tmp_path)
    table = read_table(tmp_path / "pull.txt")
    return s, {
        "force": table[:, 1],
        "radius": table[:, 2],
        "state": table[:, 3],
        "overlap": 2 * RADIUS - table[:, 4],
        "atom_force": table[:, 5],
    }


@pytest.mark.parametrize("break_rule, break_ratio", [("neck", -1.0), ("pulloff", PULLOFF_OVERLAP_RATIO)])
def test_pulloff_force_and_break_point(lammps, tmp_path, break_rule, break_ratio):
    s, d = run_pulloff(lammps, tmp_path, break_rule)
    alive = d["state"] > 0
    first_dead, ratios, x = check_pulloff(s, d, alive, break_ratio, break_rule, "contact breaks between")
    # a(delta) = x a0 at every live sample; state 1/2 by sign of delta
    assert np.max(np.abs(d["radius"][alive] / (x * s.a0) - 1.0)) < 1e-7
    expected_state = np.where(d["overlap"][alive] >= 0, 1, 2)
    assert np.array_equal(d["state"][alive], expected_state)
    assert (d["state"][alive] == 2).sum() > 100, "the neck (delta < 0) must appear in compute pair/local"

    # single() reports the force compute() applied: the pulled atom feels +F_N along x (repulsive > 0)
    assert np.max(np.abs(d["atom_force"] - d["force"])) < 1e-9 * s.F_C
    # a broken contact exerts no force
    assert np.all(d["atom_force"][first_dead:] == 0.0)
