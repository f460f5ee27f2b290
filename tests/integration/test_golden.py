"""LAMMPS against the golden forces (tests/golden/golden_forces.txt, written by the core's harness
tests/core/golden.hpp): 40 cases (5 configurations of 2-3 spheres and a wall x 8 effect sets, one of them
events exact) run through pair_style jkr/marshall and fix wall/jkr/marshall must end in the recorded
positions, velocities, spins, forces and torques, and compute pair/local (single()) must report the recorded
contacts — with newton on and off, on 2 MPI ranks, and continued from a restart written half-way.

Tolerance: 1e-10 of each quantity's largest magnitude in the case. The plugin and the harness evaluate the
same core functions in the same order, and on one rank they agree to the last bit; the tolerance leaves room
for a host that sums the same contacts in another order (a rank boundary, a LIGGGHTS adapter) and is still
ten orders of magnitude below any change of the law (changing the damping rule moves forces by 10-30 %).
"""

from __future__ import annotations

import golden
import numpy as np
import pytest

TOLERANCE = golden.TOLERANCE
CASES = golden.read_golden()


def assert_matches(case: golden.GoldenCase, workdir) -> None:
    golden.assert_final_matches(case, golden.read_final(workdir))
    contacts = golden.read_contacts(workdir)
    assert set(contacts) == set(case.contacts), f"{case.name}: contacts {sorted(contacts)} != {sorted(case.contacts)}"
    for pair, expected in case.contacts.items():
        scale = np.maximum(np.abs(expected), 1e-300)
        deviation = (np.abs(contacts[pair] - expected) / scale).max()
        assert deviation <= TOLERANCE, f"{case.name}: contact {pair} outputs off by {deviation:.3g}"


def test_the_golden_file_exercises_the_law():
    """The cases must end with contacts (some necked) and with forces, or they test nothing."""
    assert len(CASES) == 40
    assert sum(bool(c.contacts) for c in CASES) >= 18
    assert sum(int(v[6]) == 2 for c in CASES for v in c.contacts.values()) >= 3
    assert all(np.abs(c.final[:, 4:7]).max() > 0 for c in CASES)


@pytest.mark.parametrize("newton", ["on", "off"])
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_lammps_reproduces_the_golden_run(lammps, tmp_path, case, newton):
    lammps.run(golden.script(case, newton), tmp_path)
    assert_matches(case, tmp_path)


TWO_RANK_CASES = [c for c in CASES if c.name.endswith(("/full", "/reduced", "/marshall_pulloff", "/events"))]


@pytest.mark.parametrize("case", TWO_RANK_CASES, ids=[c.name for c in TWO_RANK_CASES])
def test_two_ranks_reproduce_the_golden_run(lammps, tmp_path, case):
    text = golden.script(case).replace("comm_modify vel yes", "comm_modify vel yes\nprocessors 2 1 1")
    lammps.run(text, tmp_path, np=2)
    assert_matches(case, tmp_path)


@pytest.mark.parametrize("case", TWO_RANK_CASES, ids=[c.name for c in TWO_RANK_CASES])
def test_restart_half_way_reproduces_the_golden_run(lammps, tmp_path, case):
    lammps.run(golden.first_half_script(case, "half.restart"), tmp_path)
    lammps.run(golden.continuation_script(case, "half.restart"), tmp_path)
    assert_matches(case, tmp_path)
