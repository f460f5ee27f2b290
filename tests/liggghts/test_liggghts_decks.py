"""The LIGGGHTS decks of inputs/liggghts run as a user runs them (from any folder, -var inputs), on the
templated fast path, and give the law's numbers: the pull-off deck reaches -F_C and breaks at -delta_C;
the collision deck with w = 0 rebounds with e (9.7)."""
import re

import numpy as np
import pytest

from conftest import REPO
from scene import equal_spheres, read_table

INPUTS = REPO / "inputs" / "liggghts"
NOT_WHITELISTED = "not located in any whitelist"


def run_deck(liggghts, name, workdir, variables):
    """The deck included from a script that first sets its index variables (what -var NAME VALUE does)."""
    lines = [f"variable {k} index {v}" for k, v in dict(variables, inputs=str(INPUTS)).items()]
    return liggghts.run("\n".join(lines) + f"\ninclude {INPUTS / name}\n", workdir)


def test_pulloff_deck(liggghts, tmp_path):
    result = run_deck(liggghts, "pulloff.liggghts", tmp_path, {})
    assert NOT_WHITELISTED not in result.output
    s = equal_spheres()
    table = read_table(tmp_path / "pulloff.txt")
    force = table[:, 2]
    print(f"pulloff deck: min F / F_C = {force.min() / s.F_C:.6f}")
    assert force.min() / s.F_C == pytest.approx(-1.0, rel=1e-3)
    first_dead = int(np.argmax(force == 0.0))
    assert first_dead > 0 and np.all(force[first_dead:] == 0.0)
    # the printed distance has 9 digits: the break overlap to 1e-2 delta_C
    assert (2e-6 - table[first_dead, 1]) / s.delta_C == pytest.approx(-1.0, abs=0.01)


@pytest.mark.parametrize("e", [0.5, 0.9])
def test_collision_deck_without_adhesion_rebounds_with_e(liggghts, tmp_path, e):
    result = run_deck(liggghts, "collision.liggghts", tmp_path, {"w": 0.0, "e": e, "V": 0.5})
    assert NOT_WHITELISTED not in result.output
    e_n = float(re.search(r"adpack collision: e_n = (\S+)", result.output).group(1))
    print(f"collision deck, w = 0: e_n = {e_n:.6f} (e = {e})")
    assert e_n == pytest.approx(e, rel=1e-3)
