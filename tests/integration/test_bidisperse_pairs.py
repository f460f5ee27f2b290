"""A size distribution needs nothing new from the pair style (issue 27 item 4): each pair of unequal spheres
already gets its own R = r_i r_j/(r_i + r_j), m* and delta_C (physics.md 1.3, 1.6, 2.5). Checked on a
bidisperse pair of types, r = 1 um and 2 um, in one run:
- head-on impacts of small-small, small-large and large-large pairs at 0.97 and 1.03 times V_cr = 3.3628 v*
  of that pair (e = 0.7, physics.md 9.3), with v* = sqrt(F_C delta_C / m*) of its own R and m*: each sticks
  below and bounces above (a pair style that used one type's radius or mass would move V_cr by far more than
  3 %: V_cr ~ R^(2/3) m*^(-1/2), and a small-large pair's R and m* differ from the small pair's by 4/3 and 1.78);
- a small-large contact moved to delta = -3^(-2/3) delta_C of its own R pulls with -F_C = -3/2 pi w R (9.8);
- the advised time step is that of the smallest pair (the deck's rule for a distribution).
"""

from __future__ import annotations

import math

import pytest
from scene import DENSITY, POISSON, YOUNG, effective_modulus, read_last_dump, sphere_mass

W, E_REST = 0.03, 0.7
V_CR_RATIO = 3.3628
SMALL, LARGE = 1e-6, 2e-6
GAP = 0.0217371 * SMALL
DT = 5e-11
STEPS = 80000
SPACING = 10 * LARGE


def _pair(r1: float, r2: float) -> dict[str, float]:
    R = r1 * r2 / (r1 + r2)
    m1, m2 = sphere_mass(r1), sphere_mass(r2)
    m_eff = m1 * m2 / (m1 + m2)
    E = effective_modulus()
    F_C = 1.5 * math.pi * W * R
    delta_C = (27 * math.pi**2 / 64 * W**2 * R / E**2) ** (1 / 3)
    return {"R": R, "m_eff": m_eff, "F_C": F_C, "delta_C": delta_C, "v_star": math.sqrt(F_C * delta_C / m_eff)}


PAIRS = {"small-small": (SMALL, SMALL, 1, 1), "small-large": (SMALL, LARGE, 1, 2), "large-large": (LARGE, LARGE, 2, 2)}


def _script() -> tuple[str, dict[tuple[str, float], tuple[int, int]], tuple[int, int]]:
    material = f"E {YOUNG!r} nu {POISSON!r} w {W!r} e {E_REST!r} mu 0.3 theta 0.01"
    lines = [
        "units si",
        "atom_style sphere",
        "atom_modify map array",
        "boundary f f f",
        "comm_modify vel yes",
        f"region box block {-SPACING!r} {8 * SPACING!r} {-SPACING!r} {SPACING!r} {-SPACING!r} {SPACING!r}",
        "create_box 2 box",
        "plugin load ${plugin}",
        f"neighbor {0.2 * SMALL!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        "pair_style jkr/marshall impact_speed 1.0",
        f"pair_coeff * * {material}",
        "fix integrate all nve/sphere",
    ]
    ids: dict[tuple[str, float], tuple[int, int]] = {}
    sets, atom, column = [], 0, 0
    for name, (r1, r2, t1, t2) in PAIRS.items():
        v_cr = V_CR_RATIO * _pair(r1, r2)["v_star"]
        for factor in (0.97, 1.03):
            x = column * SPACING
            lines.append(f"create_atoms {t1} single {x!r} 0 0")
            lines.append(f"create_atoms {t2} single {x!r} 0 {r1 + r2 + GAP!r}")
            sets += [f"set atom {atom + 1} diameter {2 * r1!r} mass {sphere_mass(r1)!r}",
                     f"set atom {atom + 2} diameter {2 * r2!r} mass {sphere_mass(r2)!r}",
                     f"set atom {atom + 2} vz {-factor * v_cr!r}"]  # fmt: skip
            ids[(name, factor)] = (atom + 1, atom + 2)
            atom += 2
            column += 1
    # the pull-off pair (small below, large above), formed at delta = +0.5 delta_C, at rest
    small_large = _pair(SMALL, LARGE)
    x = column * SPACING
    lines.append(f"create_atoms 1 single {x!r} 0 0")
    lines.append(f"create_atoms 2 single {x!r} 0 {SMALL + LARGE - 0.5 * small_large['delta_C']!r}")
    sets += [f"set atom {atom + 1} diameter {2 * SMALL!r} mass {sphere_mass(SMALL)!r}",
             f"set atom {atom + 2} diameter {2 * LARGE!r} mass {sphere_mass(LARGE)!r}"]  # fmt: skip
    pull = (atom + 1, atom + 2)
    pulloff_z = SMALL + LARGE + 3.0 ** (-2.0 / 3.0) * small_large["delta_C"]
    lines += [
        *sets,
        f"timestep {DT!r}",
        "compute pairs all pair/local p1",
        "compute ids all property/local patom1 patom2",
        f"run {STEPS}",
        "write_dump all custom final.dump id x y z vx vy vz modify format float %.17g",
        f"set atom {pull[0]} x {x!r} y 0 z 0 vx 0 vy 0 vz 0",
        f"set atom {pull[1]} x {x!r} y 0 z {pulloff_z!r} vx 0 vy 0 vz 0",
        "dump contacts all local 1 contacts.dump c_ids[1] c_ids[2] c_pairs",
        "dump_modify contacts format float %.17g",
        "run 0",
    ]
    return "\n".join(lines) + "\n", ids, pull


def test_unequal_pairs_stick_and_pull_off_by_their_own_radius_and_mass(lammps, tmp_path):
    script, ids, pull = _script()
    result = lammps.run(script, tmp_path)
    state = {int(row[0]): row[1:] for row in read_last_dump(tmp_path / "final.dump")}
    for (name, factor), (i, j) in ids.items():
        r1, r2, _, _ = PAIRS[name]
        gap = state[j][2] - state[i][2] - (r1 + r2)
        stuck = gap < _pair(r1, r2)["delta_C"]
        assert stuck == (factor < 1), f"{name} at {factor} V_cr: gap {gap:.3g} m"
    lines = (tmp_path / "contacts.dump").read_text().splitlines()
    rows = [line.split() for line in lines[lines.index(next(x for x in lines if x.startswith("ITEM: ENTRIES"))) + 1 :]]
    force = [float(row[2]) for row in rows if {int(row[0]), int(row[1])} == set(pull)]
    assert force and force[0] / _pair(SMALL, LARGE)["F_C"] == pytest.approx(-1.0, rel=1e-6)
    # the advice is the smallest pair's Hertz time at the impact speed (9.5), whatever else is present
    small = _pair(SMALL, SMALL)
    t_c = 2.868265699195333 * (small["m_eff"] ** 2 / (small["R"] * effective_modulus() ** 2 * 1.0)) ** 0.2
    assert f"(types 1 1): {t_c:.6g} s" in result.output
    assert sphere_mass(SMALL) == pytest.approx(4 / 3 * math.pi * SMALL**3 * DENSITY)
