"""Head-on sticking velocity (physics.md §9.3) by bisection on impact speed, and the wall against the
equivalent sphere pair.

Oracles (universal in units of v* = sqrt(F_C delta_C / m*)): 1.3678 v* undamped with `break neck` (9.4),
0.9613 v* undamped with `break pulloff`, and with the default damping (alpha_exact, D2) 1.9040 v* for
e = 0.9 and 6.0572 v* for e = 0.5 (§9.3 table). A sphere (r, m) hitting the wall is the pair R = r,
m* = m: here two spheres of radius 2r and density rho/4, which must stick below and bounce above the
same speed as the wall impact.
"""

import pytest
from impacts import ImpactType, bisect_critical_speeds, impact_script, round_runner
from scene import (
    DENSITY,
    PULLOFF_OVERLAP_RATIO,
    RADIUS,
    WORK_OF_ADHESION,
    JkrScales,
    effective_modulus,
    equal_spheres,
    material_words,
    sphere_mass,
)

DT = 1e-11  # s: t*/1000 and delta_C / V ~ 1e-3 .. 5e-3 at the critical speeds
DURATION_T_STAR = 40  # run length in units of t*: every bouncing impact has broken by then
PER_ROUND = 16
ROUNDS = 3
INITIAL_BRACKET = (0.3, 12.0)  # in units of v*, wide enough for all cases (e = 1 .. 0.5)


def _critical_speeds(lammps, tmp_path, kinds, scales, break_rule, coeffs, wall_fix=""):
    steps = int(DURATION_T_STAR * max(s.t_star for s in scales) / DT)
    pair_style = f"pair_style jkr/marshall break {break_rule}"
    ratio = 1.0 if break_rule == "neck" else -PULLOFF_OVERLAP_RATIO
    break_distances = [ratio * s.delta_C for s in scales]
    run_round = round_runner(
        tmp_path,
        lammps,
        kinds,
        break_distances,
        lambda speed_lists: impact_script(kinds, speed_lists, pair_style, coeffs, wall_fix, DT, steps),
    )

    brackets = [(INITIAL_BRACKET[0] * s.v_star, INITIAL_BRACKET[1] * s.v_star) for s in scales]
    final = bisect_critical_speeds(run_round, brackets, PER_ROUND, ROUNDS)
    return [0.5 * (lo + hi) / s.v_star for (lo, hi), s in zip(final, scales)], final


def test_sticking_velocity_neck_rule_and_wall(lammps, tmp_path):
    """Undamped, e = 0.9 and e = 0.5 sphere pairs (break neck) and the wall against its equivalent pair."""
    m = sphere_mass()
    wall_equivalent = JkrScales(R=RADIUS, m_eff=m, E_eff=effective_modulus(), w=WORK_OF_ADHESION)
    kinds = [
        ImpactType(1, RADIUS, DENSITY),
        ImpactType(2, RADIUS, DENSITY),
        ImpactType(3, RADIUS, DENSITY),
        ImpactType(4, RADIUS, DENSITY, wall=True),
        ImpactType(5, 2 * RADIUS, DENSITY / 4),
    ]
    pair = equal_spheres()
    scales = [pair, pair, pair, wall_equivalent, wall_equivalent]
    coeffs = "\n".join(
        [
            f"pair_coeff 1 1 {material_words(e=1.0)}",
            f"pair_coeff 2 2 {material_words(e=0.9)}",
            f"pair_coeff 3 3 {material_words(e=0.5)}",
            f"pair_coeff 4 4 {material_words(e=1.0)}",
            f"pair_coeff 5 5 {material_words(e=1.0)}",
        ]
    )
    ratios, brackets = _critical_speeds(lammps, tmp_path, kinds, scales, "neck", coeffs, wall_fix=material_words(e=1.0))
    names = ["undamped", "e=0.9", "e=0.5", "wall", "wall-equivalent pair"]
    for name, ratio, (lo, hi), s in zip(names, ratios, brackets, scales):
        print(f"{name}: V_cr = {ratio:.5f} v*  (bracket {lo / s.v_star:.5f} .. {hi / s.v_star:.5f})")
    assert ratios[0] == pytest.approx(1.3678, rel=0.01)
    assert ratios[1] == pytest.approx(1.9040, rel=0.01)
    assert ratios[2] == pytest.approx(6.0572, rel=0.01)
    assert ratios[3] == pytest.approx(1.3678, rel=0.01)
    # the wall sticks below and bounces above the speed of the equivalent pair
    assert ratios[3] == pytest.approx(ratios[4], rel=0.01)
    wall_lo, wall_hi = brackets[3]
    pair_lo, pair_hi = brackets[4]
    assert max(wall_lo, pair_lo) < min(wall_hi, pair_hi), "wall and equivalent pair brackets must overlap"


def test_sticking_velocity_pulloff_rule(lammps, tmp_path):
    """Undamped pair with `break pulloff` (LAMMPS's break point): 0.9613 v*."""
    kinds = [ImpactType(1, RADIUS, DENSITY)]
    scales = [equal_spheres()]
    ratios, _ = _critical_speeds(lammps, tmp_path, kinds, scales, "pulloff", f"pair_coeff 1 1 {material_words(e=1.0)}")
    print(f"pulloff: V_cr = {ratios[0]:.5f} v*")
    assert ratios[0] == pytest.approx(0.9613, rel=0.01)
