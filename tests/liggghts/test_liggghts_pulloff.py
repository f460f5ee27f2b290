"""Displacement-controlled pull-off of two equal spheres through LIGGGHTS (physics.md §2, §3, D1, (9.8)):
the LIGGGHTS twin of tests/integration/test_pulloff.py, with the same analytic expectations.

Sphere 1 is held and sphere 2 pulled along x at constant speed by fix move, from the equilibrium overlap
through the neck (delta < 0: LIGGGHTS's surfacesClose) until the contact breaks. Damping is off, so the
force on the pulled sphere is the quasi-static JKR force (2.1)+(2.2) at every step. Measured: its most
tensile value (-F_C), the overlap of the break (-delta_C with `break neck`, -3^(-2/3) delta_C with
`break pulloff`) and F(delta) along the whole curve.
"""

import numpy as np
import pytest
from decks import header, materials, model
from pulloff_checks import PULL_SPEED, check_pulloff, pulloff_schedule
from scene import (
    PULLOFF_OVERLAP_RATIO,
    RADIUS,
    read_dump_frames,
)


def pulloff_script(break_rule: str, processors: str = "") -> tuple[str, object]:
    s, dt, start_overlap, steps = pulloff_schedule(break_rule)
    # x from -3r to 5r: with processors 2 1 1 the ranks meet at x = r, between the two centres
    text = (
        header((-3 * RADIUS, 5 * RADIUS, -3 * RADIUS, 3 * RADIUS, -3 * RADIUS, 3 * RADIUS), processors=processors)
        + materials(1)
        + f"""
pair_style gran {model(sliding=False, rolling=False, settings=f"damping off twisting off break {break_rule}")}
pair_coeff * *
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {2 * RADIUS - start_overlap!r} 0 0 units box
set atom * diameter {2 * RADIUS!r} density 2500
neighbor {0.2 * RADIUS!r} bin
neigh_modify delay 0
timestep {dt!r}
group held id 1
group pulled id 2
fix hold held move linear 0 0 0
fix pull pulled move linear {PULL_SPEED!r} 0 0
dump pull all custom 1 pull.dump id x fx
dump_modify pull format "%d %.17g %.17g" sort id
run {steps}
"""
    )
    return text, s


def run_pulloff(liggghts, workdir, break_rule, np_ranks=1):
    processors = "processors 2 1 1" if np_ranks == 2 else ""
    text, s = pulloff_script(break_rule, processors)
    liggghts.run(text, workdir, np=np_ranks)
    frames = read_dump_frames(workdir / "pull.dump")[1:]  # the steps of the run (frame 0: the setup)
    return s, {
        "overlap": 2 * RADIUS - (frames[:, 1, 1] - frames[:, 0, 1]),
        "force": frames[:, 1, 2],
        "force_1": frames[:, 0, 2],
    }


@pytest.mark.parametrize("break_rule, break_ratio", [("neck", -1.0), ("pulloff", PULLOFF_OVERLAP_RATIO)])
def test_pulloff_force_and_break_point(liggghts, tmp_path, break_rule, break_ratio):
    s, d = run_pulloff(liggghts, tmp_path, break_rule)
    alive = d["force"] != 0.0
    _, ratios, _ = check_pulloff(s, d, alive, break_ratio, f"LIGGGHTS {break_rule}", "breaks between")
    assert (ratios < 0).sum() > 100, "the neck (delta < 0) must be crossed through surfacesClose"
    # Newton's third law on the pair
    assert np.max(np.abs(d["force"] + d["force_1"])) < 1e-12 * s.F_C


def test_pulloff_on_two_ranks_matches_one(liggghts, tmp_path):
    """The pair split across two MPI ranks (processors 2 1 1: one sphere per rank, the contact through a
    ghost) gives the serial curve: same break step, forces equal to 1e-12 of F_C."""
    s, one = run_pulloff(liggghts, tmp_path / "np1", "neck", 1)
    _, two = run_pulloff(liggghts, tmp_path / "np2", "neck", 2)
    log = (tmp_path / "np2" / "log.liggghts").read_text()
    assert "Nlocal:    1 ave 1 max 1 min" in log, "each rank must own one sphere"
    assert one["force"].shape == two["force"].shape
    assert np.array_equal(one["force"] != 0, two["force"] != 0)
    assert np.max(np.abs(one["force"] - two["force"])) <= 1e-12 * s.F_C
