"""Head-on impacts through LIGGGHTS, with the analytic expectations of tests/integration:

- w = 0 (Hertz branch D7) with the default damping (alpha_exact, (4.4)): the rebound speed over the impact
  speed is e (9.7), for sphere pairs (e = 0.5, 0.9) and for a sphere on fix wall/gran (e = 0.9);
- the sticking velocity of physics.md §9.3 (universal in v* = sqrt(F_C delta_C / m*)): 1.3678 v* undamped,
  1.9040 v* for e = 0.9 and 6.0572 v* for e = 0.5, `break neck`, found by bisection on the impact speed
  (resolution 0.3 %, tolerance 0.5 %); with `break pulloff` 0.9613 v* for a pair and for a sphere on
  fix wall/gran (v* of the pair R = r, m* = m).
"""

import pytest
from impacts import ImpactType, bisect_critical_speeds, round_runner
from liggghts_impacts import final_state, impact_script, stuck_flags
from scene import DENSITY, RADIUS, equal_spheres

DT = 1e-11
RESTITUTION_STEPS = 14000
SPEEDS = [0.1, 1.0]


def test_restitution_equals_e_without_adhesion(liggghts, tmp_path):
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY), ImpactType(3, RADIUS, DENSITY, wall=True)]
    expected = [0.5, 0.9, 0.9]
    e = [[0.5, 0.5, 0.5], [0.5, 0.9, 0.9], [0.5, 0.9, 0.9]]  # the diagonal is what the impacts use
    script, impacts = impact_script(kinds, [SPEEDS] * 3, "", {"w": 0.0, "e": e}, DT, RESTITUTION_STEPS)
    liggghts.run(script, tmp_path)
    state = final_state(tmp_path)
    for kind_index, id1, id2, speed in impacts:
        rebound = state[id1][5] if id2 == 0 else state[id2][3] - state[id1][3]
        measured = rebound / speed
        print(
            f"type {kinds[kind_index].type} ({'wall' if id2 == 0 else 'pair'}), V = {speed} m/s: "
            f"e_measured = {measured:.6f}, e = {expected[kind_index]}"
        )
        assert measured == pytest.approx(expected[kind_index], rel=1e-3)


DURATION_T_STAR = 40
PER_ROUND = 12
ROUNDS = 3
INITIAL_BRACKET = (0.3, 12.0)


def test_sticking_velocities_of_the_table(liggghts, tmp_path):
    """§9.3 table, `break neck`: 1.3678 v* (e = 1), 1.9040 v* (e = 0.9), 6.0572 v* (e = 0.5)."""
    pair = equal_spheres()
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY), ImpactType(3, RADIUS, DENSITY)]
    e = [[1.0, 1.0, 1.0], [1.0, 0.5, 1.0], [1.0, 1.0, 0.9]]  # the diagonal is what the impacts use
    steps = int(DURATION_T_STAR * pair.t_star / DT)
    run_round = round_runner(
        tmp_path,
        liggghts,
        kinds,
        [pair.delta_C] * 3,
        lambda speed_lists: impact_script(kinds, speed_lists, "break neck", {"e": e}, DT, steps),
        stuck_flags,
    )

    brackets = [(INITIAL_BRACKET[0] * pair.v_star, INITIAL_BRACKET[1] * pair.v_star)] * 3
    final = bisect_critical_speeds(run_round, brackets, PER_ROUND, ROUNDS)
    ratios = [0.5 * (lo + hi) / pair.v_star for lo, hi in final]
    print(
        f"LIGGGHTS sticking velocity: undamped {ratios[0]:.4f} v* (1.3678), e = 0.5 {ratios[1]:.4f} v* "
        f"(6.0572), e = 0.9 {ratios[2]:.4f} v* (1.9040)"
    )
    assert ratios[0] == pytest.approx(1.3678, rel=5e-3)
    assert ratios[1] == pytest.approx(6.0572, rel=5e-3)
    assert ratios[2] == pytest.approx(1.9040, rel=5e-3)


def test_sticking_velocity_pulloff_rule_pair_and_wall(liggghts, tmp_path):
    """Undamped, `break pulloff`: 0.9613 v* (§9.3) for a sphere pair and for a sphere on fix wall/gran, whose
    v* is that of the pair R = r, m* = m (the wall: a sphere of infinite radius and mass); the wall's
    necked branch goes through LIGGGHTS's surfacesClose of the wall."""
    from scene import PULLOFF_OVERLAP_RATIO, WORK_OF_ADHESION, JkrScales, effective_modulus, sphere_mass

    pair = equal_spheres()
    wall = JkrScales(R=RADIUS, m_eff=sphere_mass(), E_eff=effective_modulus(), w=WORK_OF_ADHESION)
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY, wall=True)]
    scales = [pair, wall]
    steps = int(DURATION_T_STAR * max(s.t_star for s in scales) / DT)
    run_round = round_runner(
        tmp_path,
        liggghts,
        kinds,
        [-PULLOFF_OVERLAP_RATIO * s.delta_C for s in scales],
        lambda speed_lists: impact_script(kinds, speed_lists, "break pulloff", {}, DT, steps),
        stuck_flags,
    )

    brackets = [(INITIAL_BRACKET[0] * s.v_star, INITIAL_BRACKET[1] * s.v_star) for s in scales]
    final = bisect_critical_speeds(run_round, brackets, PER_ROUND, ROUNDS)
    ratios = [0.5 * (lo + hi) / s.v_star for (lo, hi), s in zip(final, scales)]
    print(f"LIGGGHTS sticking velocity, break pulloff: pair {ratios[0]:.4f} v*, wall {ratios[1]:.4f} v* (0.9613)")
    assert ratios[0] == pytest.approx(0.9613, rel=5e-3)
    assert ratios[1] == pytest.approx(0.9613, rel=5e-3)
