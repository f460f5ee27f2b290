"""Restitution of non-adhesive (w = 0, Hertz branch D7) collisions with the default damping (alpha_exact,
(4.4)): the rebound speed over the impact speed equals e, independently of the impact speed (9.7).
Sphere pairs for e = 0.5 and 0.9 at 0.1 and 1 m/s, and a sphere on the wall for e = 0.9.
"""

import pytest
from impacts import ImpactType, impact_script
from scene import DENSITY, RADIUS, material_words, read_last_dump

DT = 1e-11  # s; the Hertz contact time (9.5) is 3.2e-8 s at 1 m/s, 5.1e-8 s at 0.1 m/s
STEPS = 14000  # > 2 contact times at the slowest speed
SPEEDS = [0.1, 1.0]


@pytest.mark.parametrize(
    "style, w",
    [("pair_style jkr/marshall", 0.0), ("pair_style jkr/marshall adhesion off", 0.03)],
    ids=["w=0", "adhesion off"],
)
def test_restitution_equals_e_without_adhesion(lammps, tmp_path, style, w):
    """w = 0, or `adhesion off` with w = 0.03 J/m^2 (the Hertz branch D7 either way)."""
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY), ImpactType(3, RADIUS, DENSITY, wall=True)]
    expected = [0.5, 0.9, 0.9]
    coeffs = "\n".join(f"pair_coeff {k} {k} {material_words(w=w, e=e)}" for k, e in zip((1, 2, 3), expected))
    wall = material_words(w=w, e=0.9) + (" adhesion off" if "off" in style else "")
    script, impacts = impact_script(kinds, [SPEEDS] * 3, style, coeffs, wall, DT, STEPS)
    lammps.run(script, tmp_path)
    atoms = read_last_dump(tmp_path / "final.dump")
    velocity = {int(row[0]): row[5:8] for row in atoms}
    for kind_index, id1, id2, speed in impacts:
        if id2 == 0:
            rebound = velocity[id1][2]  # upward after the bounce
        else:
            rebound = velocity[id2][0] - velocity[id1][0]  # separating along x
        measured = rebound / speed
        print(
            f"type {kinds[kind_index].type} ({'wall' if id2 == 0 else 'pair'}), V = {speed} m/s: "
            f"e_measured = {measured:.6f}, e = {expected[kind_index]}"
        )
        assert measured == pytest.approx(expected[kind_index], rel=0.01)


def test_unlike_types_mix_or_take_explicit_coefficients(lammps, tmp_path):
    """D9: an unset pair 1-2 mixes e geometrically (sqrt(0.5 * 0.9) = 0.6708); an explicit pair_coeff 4 3
    uses its own e = 0.8 (core::same_material). Types 1 and 3 have e = 0.5, types 2 and 4 e = 0.9;
    1 hits 2, 3 hits 4."""
    kinds = [ImpactType(1, RADIUS, DENSITY, partner_type=2), ImpactType(3, RADIUS, DENSITY, partner_type=4)]
    coeffs = "\n".join(
        [
            f"pair_coeff 1 1 {material_words(w=0.0, e=0.5)}",
            f"pair_coeff 2 2 {material_words(w=0.0, e=0.9)}",
            f"pair_coeff 3 3 {material_words(w=0.0, e=0.5)}",
            f"pair_coeff 4 4 {material_words(w=0.0, e=0.9)}",
            f"pair_coeff 4 3 {material_words(w=0.0, e=0.8)}",  # written J I: the same pair
        ]
    )
    script, impacts = impact_script(kinds, [[0.5], [0.5]], "pair_style jkr/marshall", coeffs, "", DT, STEPS)
    lammps.run(script, tmp_path)
    velocity = {int(row[0]): row[5:8] for row in read_last_dump(tmp_path / "final.dump")}
    measured = [(velocity[id2][0] - velocity[id1][0]) / speed for _, id1, id2, speed in impacts]
    print(f"mixed e = {measured[0]:.5f} (sqrt(0.45) = {0.45**0.5:.5f}), explicit e = {measured[1]:.5f} (0.8)")
    assert measured[0] == pytest.approx(0.45**0.5, rel=0.01)
    assert measured[1] == pytest.approx(0.8, rel=0.01)


def test_marshall_damping_rule_gives_the_tsuji_polynomial_restitution(lammps, tmp_path):
    """`damping marshall` uses alpha = Tsuji's polynomial (4.3) with m* (D2): the restitution obtained is then
    not e but the value of the physics.md §4 table (0.616 for e = 0.5, 0.928 for e = 0.9)."""
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY)]
    coeffs = "\n".join(f"pair_coeff {k} {k} {material_words(w=0.0, e=e)}" for k, e in ((1, 0.5), (2, 0.9)))
    script, impacts = impact_script(
        kinds, [[0.5], [0.5]], "pair_style jkr/marshall damping marshall", coeffs, "", DT, STEPS
    )
    lammps.run(script, tmp_path)
    velocity = {int(row[0]): row[5:8] for row in read_last_dump(tmp_path / "final.dump")}
    measured = [(velocity[id2][0] - velocity[id1][0]) / speed for _, id1, id2, speed in impacts]
    print(f"marshall rule: e = 0.5 -> {measured[0]:.4f}, e = 0.9 -> {measured[1]:.4f}")
    assert measured[0] == pytest.approx(0.616, abs=0.002)
    assert measured[1] == pytest.approx(0.928, abs=0.002)
