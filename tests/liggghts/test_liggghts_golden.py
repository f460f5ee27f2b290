"""LIGGGHTS against the golden forces (tests/golden/golden_forces.txt, format tests/core/golden.hpp): the
cases a LIGGGHTS input can state are run through pair_style gran model jkr/marshall (and fix wall/gran
for the wall cases) with fix nve/sphere, and must end in the recorded positions, velocities, spins, forces
and torques.

Which cases: every one but the `triplet/*` ones (their unlike pair has an explicit E and nu of its own,
which LIGGGHTS's per-type youngsModulus/poissonsRatio cannot state), any with twisting but no rolling
(twisting rides on rolling_friction jkr/marshall) and any with `events exact` (the LIGGGHTS adapter runs the
step integrator only, plugin/liggghts/adpack_jkr_marshall.h). Unlike pairs without an explicit coefficient mix by D9:
the per-pair values given to LIGGGHTS are the geometric means, which D9 then leaves as they are. The wall
of the golden file has the particle's own material, so the primitive wall takes the particle's type.

Integrator: LIGGGHTS's fix nve/sphere is the same velocity Verlet as the golden harness (half kick, drift,
forces, half kick; dtirotate = (dt/2 / 0.4) / (r^2 m) in the same order), and the contact is the same core
function, so the runs agree to rounding: measured, the pair cases end identical to the last bit, the wall
cases within 6e-14 of scale (LIGGGHTS builds the wall normal from its own distance vector). Tolerance:
1e-10 of each quantity's largest magnitude in the case, as for LAMMPS (tests/integration/test_golden.py):
ten orders of magnitude below any change of the law, room for a different summation order of contacts.
"""

from __future__ import annotations

import math

import golden
import pytest
from decks import header, materials, model


def words_to_dict(text: str) -> dict[str, str]:
    words = text.split()
    return {words[k]: words[k + 1] for k in range(0, len(words) - 1, 2)}


def translate(case: golden.GoldenCase):
    """(model string, materials, wall type) for LIGGGHTS, or None if LIGGGHTS cannot state the case."""
    words = case.settings.split()
    settings = {}
    for k in range(0, len(words) - 1, 2):  # later words win, as in the pair style
        settings[words[k]] = words[k + 1]
    if settings.pop("events", "step") != "step":
        return None
    sliding = settings.pop("sliding", "on") == "on"
    rolling = settings.pop("rolling", "on") == "on"
    if settings.get("twisting", "on") == "on" and not rolling:
        return None
    per_type = {}
    for coeff in case.coeffs:
        i, j, *rest = coeff.split()
        if i != j:
            return None
        per_type[int(i)] = {k: float(v) for k, v in words_to_dict(" ".join(rest)).items()}
    n = case.ntypes
    mat = {"E": [per_type[t]["E"] for t in range(1, n + 1)], "nu": [per_type[t]["nu"] for t in range(1, n + 1)]}
    for key in ("w", "e", "mu", "theta"):
        mat[key] = [[math.sqrt(per_type[i][key] * per_type[j][key]) for j in range(1, n + 1)] for i in range(1, n + 1)]
    extra = " ".join(f"{k} {v}" for k, v in settings.items())
    wall = None
    if case.wall:
        wall_words = case.wall.split()
        wall_material = {k: float(v) for k, v in words_to_dict(" ".join(wall_words[2:])).items()}
        if n != 1 or wall_material != per_type[1]:
            return None
        wall = float(wall_words[1])
    return model(sliding, rolling, extra), mat, wall


CASES = [c for c in golden.read_golden() if translate(c) is not None]


def script(case: golden.GoldenCase, processors: str = "") -> str:
    model_string, mat, wall = translate(case)
    box = golden.BOX
    lines = [
        header((0.0, box, 0.0, box, 0.0, box), case.ntypes, processors),
        materials(case.ntypes, **mat),
        f"pair_style gran {model_string}",
        "pair_coeff * *",
    ]
    lines += golden.atom_lines(case, units_box=True, omega_components=True)
    if wall is not None:
        mstring, _, extra = model_string.partition(" rolling_friction ")
        rolling_word, _, settings = extra.partition(" ")
        lines.append(
            f"fix wall all wall/gran {mstring} rolling_friction {rolling_word} primitive type 1 "
            f"zplane {wall!r} {settings}"
        )
    lines += [
        f"neighbor {0.1 * box / 20!r} bin",
        "neigh_modify every 1 delay 0 check yes",
        f"timestep {case.dt!r}",
        "fix integrate all nve/sphere",
        f"dump final all custom {case.steps} final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz tqx tqy tqz",
        'dump_modify final format "%d' + " %.17g" * 15 + '"',
        f"run {case.steps}",
    ]
    return "\n".join(lines) + "\n"


def assert_matches(case: golden.GoldenCase, workdir) -> float:
    from scene import read_last_dump

    return golden.assert_final_matches(case, read_last_dump(workdir / "final.dump"))


def test_the_cases_run_here_exercise_the_law():
    """Pairs and the wall, adhesive necks among the final contacts, every effect set."""
    names = {c.name for c in CASES}
    assert len(CASES) >= 20
    assert {"oblique/full", "separating/full", "wall/full", "oblique/marshall_pulloff", "wall/reduced"} <= names
    assert sum(int(v[6]) == 2 for c in CASES for v in c.contacts.values()) >= 2


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_liggghts_reproduces_the_golden_run(liggghts, tmp_path, case):
    liggghts.run(script(case), tmp_path)
    worst = assert_matches(case, tmp_path)
    print(f"{case.name}: largest deviation {worst:.3g} of scale")


# processors 1 1 2 splits the box at z = 10 um, between the two spheres of the oblique cases (z = 10 um + 1 ulp
# and 9.98 um): their contact goes through a ghost atom
TWO_RANK_CASES = [c for c in CASES if c.name in ("oblique/full", "oblique/marshall_pulloff", "wall/full")]


@pytest.mark.parametrize("case", TWO_RANK_CASES, ids=[c.name for c in TWO_RANK_CASES])
def test_two_ranks_reproduce_the_golden_run(liggghts, tmp_path, case):
    liggghts.run(script(case, "processors 1 1 2"), tmp_path, np=2)
    if case.name.startswith("oblique/"):
        assert "Nlocal:    1 ave 1 max 1 min" in (tmp_path / "log.liggghts").read_text(), "one sphere per rank"
    assert_matches(case, tmp_path)
