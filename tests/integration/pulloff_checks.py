"""The checks of a displacement-controlled pull-off (physics.md §2, D1, (9.8)) shared by the LAMMPS test
(tests/integration/test_pulloff.py) and its LIGGGHTS twin (tests/liggghts/test_liggghts_pulloff.py)."""

from __future__ import annotations

import numpy as np
import pytest
from scene import EQUILIBRIUM_OVERLAP_RATIO, PULLOFF_OVERLAP_RATIO, contact_radius_ratio, equal_spheres

PULL_SPEED = 1.0  # m/s; irrelevant for the force without damping
STEP_OVERLAP_RATIO = 0.002  # overlap change per step in units of delta_C


def pulloff_schedule(break_rule: str):
    """(JkrScales of the pair, dt, start overlap, steps) of a pull at PULL_SPEED from the equilibrium overlap
    to 0.2 delta_C past the break of ``break_rule``, STEP_OVERLAP_RATIO delta_C per step."""
    s = equal_spheres()
    dt = STEP_OVERLAP_RATIO * s.delta_C / PULL_SPEED
    start_overlap = EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
    end_ratio = -1.0 if break_rule == "neck" else PULLOFF_OVERLAP_RATIO
    steps = int((EQUILIBRIUM_OVERLAP_RATIO - end_ratio + 0.2) / STEP_OVERLAP_RATIO)
    return s, dt, start_overlap, steps


def check_pulloff(s, d: dict, alive: np.ndarray, break_ratio: float, label: str, breaks: str):
    """The contact lives from the first sample to a break and stays broken; its most tensile force is -F_C
    (9.8); it breaks at break_ratio delta_C (D1); F(delta) is the JKR force (2.1)+(2.2) at every live sample.
    `d` holds "force" and "overlap" per sample, `label` and `breaks` word the printed lines. Returns
    (index of the first dead sample, overlap ratios of the live samples, their x = a/a0)."""
    assert alive[0] and not alive[-1], "the contact must exist at the start and break by the end"
    first_dead = int(np.argmin(alive))
    assert alive[:first_dead].all() and not alive[first_dead:].any(), "broken contacts must stay broken"

    # (9.8): the most tensile force is -F_C (load-controlled pull-off point)
    min_force = d["force"].min()
    print(f"{label}: min F / F_C = {min_force / s.F_C:.7f}")
    assert min_force / s.F_C == pytest.approx(-1.0, rel=1e-3)

    # D1: the break happens between the last live and the first dead sample
    last_live_ratio = d["overlap"][first_dead - 1] / s.delta_C
    first_dead_ratio = d["overlap"][first_dead] / s.delta_C
    print(f"{label}: {breaks} delta/delta_C = {last_live_ratio:.5f} and {first_dead_ratio:.5f}")
    assert first_dead_ratio <= break_ratio < last_live_ratio
    assert 0.5 * (last_live_ratio + first_dead_ratio) == pytest.approx(break_ratio, abs=0.01)

    # §2: F(delta) on the JKR curve (2.1)+(2.2) at every live sample, the neck included
    ratios = d["overlap"][alive] / s.delta_C
    x = np.array([contact_radius_ratio(ov) for ov in ratios])
    expected_force = s.F_C * (4 * x**3 - 4 * x**1.5)
    assert np.max(np.abs(d["force"][alive] - expected_force)) < 1e-7 * s.F_C
    return first_dead, ratios, x
