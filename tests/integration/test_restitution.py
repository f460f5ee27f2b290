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


def test_restitution_equals_e_without_adhesion(lammps, tmp_path):
    kinds = [ImpactType(1, RADIUS, DENSITY), ImpactType(2, RADIUS, DENSITY), ImpactType(3, RADIUS, DENSITY, wall=True)]
    expected = [0.5, 0.9, 0.9]
    coeffs = "\n".join(f"pair_coeff {k} {k} {material_words(w=0.0, e=e)}" for k, e in zip((1, 2, 3), expected))
    script, impacts = impact_script(kinds, [SPEEDS] * 3, "pair_style jkr/marshall", coeffs,
                                    material_words(w=0.0, e=0.9), DT, STEPS)
    lammps.run(script, tmp_path)
    atoms = read_last_dump(tmp_path / "final.dump")
    velocity = {int(row[0]): row[5:8] for row in atoms}
    for kind_index, id1, id2, speed in impacts:
        if id2 == 0:
            rebound = velocity[id1][2]  # upward after the bounce
        else:
            rebound = velocity[id2][0] - velocity[id1][0]  # separating along x
        measured = rebound / speed
        print(f"type {kinds[kind_index].type} ({'wall' if id2 == 0 else 'pair'}), V = {speed} m/s: "
              f"e_measured = {measured:.6f}, e = {expected[kind_index]}")
        assert measured == pytest.approx(expected[kind_index], rel=0.01)
