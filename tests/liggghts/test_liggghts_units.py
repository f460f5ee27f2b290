"""LIGGGHTS gives the same physics in every unit style it runs granular models in (issue 25 item 3; the twin of
tests/integration/test_unit_styles.py): a damped adhesive head-on impact at 4 v* between two spheres and of a
sphere on fix wall/gran, converted from SI into si, cgs, micro and nano (consistent unit sets), rebounds with the
SI run's restitution to 1e-6; a w = 0 impact returns e. LIGGGHTS's pair gran stops in metal and real itself
("non-consistent unit system"), and jkr/marshall refuses electron by name, as in LAMMPS."""

from __future__ import annotations

import math

import pytest
from scene import POISSON, RADIUS, YOUNG, effective_modulus, read_last_dump, sphere_mass
from unit_styles import SI, STYLES, UnitStyle

W = 0.03
E_REST = 0.7
MASS = sphere_mass()
GAP = 0.0217371 * RADIUS  # the touch falls inside a step
DT = 1e-10
STEPS = 30000
LIGGGHTS_STYLES = [s for s in STYLES if s.name in ("si", "cgs", "micro", "nano")]
REFUSED = [s for s in STYLES if s.name in ("metal", "real")]


def _v_star(R: float, m_eff: float) -> float:
    E = effective_modulus()
    F_C = 1.5 * math.pi * W * R
    delta_C = (27 * math.pi**2 / 64 * W**2 * R / E**2) ** (1 / 3)
    return math.sqrt(F_C * delta_C / m_eff)


SPEEDS = {"pair": 4 * _v_star(RADIUS / 2, MASS / 2), "wall": 4 * _v_star(RADIUS, MASS), "hertz": 0.5}


def _script(style: UnitStyle) -> str:
    L, T, M = style.length, style.time, style.mass
    w = W / (style.energy / style.length**2)
    E = YOUNG / style.pressure
    z0 = 4 * RADIUS
    z1 = z0 + 2 * RADIUS + GAP
    lines = [
        f"units {style.name}",
        "atom_style granular",
        "atom_modify map array",
        "boundary f f f",
        "newton off",
        "communicate single vel yes",
        f"region box block {-8 * RADIUS / L!r} {24 * RADIUS / L!r} {-8 * RADIUS / L!r} {8 * RADIUS / L!r} 0 "
        f"{10 * RADIUS / L!r} units box",
        "create_box 2 box",
        "hard_particles yes",
        f"fix m1 all property/global youngsModulus peratomtype {E!r} {E!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {POISSON!r} {POISSON!r}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair 2 {E_REST!r} {E_REST!r} {E_REST!r} "
        f"{E_REST!r}",
        "fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3",
        f"fix m5 all property/global workOfAdhesion peratomtypepair 2 {w!r} 0.0 0.0 0.0",
        "fix m6 all property/global criticalRollingAngle peratomtypepair 2 0.01 0.01 0.01 0.01",
        "pair_style gran model jkr/marshall tangential jkr/marshall rolling_friction jkr/marshall",
        "pair_coeff * *",
        # 1-2: the adhesive pair; 3: the sphere on the wall; 4-5: the w = 0 pair
        f"create_atoms 1 single 0 0 {z0 / L!r} units box",
        f"create_atoms 1 single 0 0 {z1 / L!r} units box",
        f"create_atoms 1 single {8 * RADIUS / L!r} 0 {(RADIUS + GAP) / L!r} units box",
        f"create_atoms 2 single {16 * RADIUS / L!r} 0 {z0 / L!r} units box",
        f"create_atoms 2 single {16 * RADIUS / L!r} 0 {z1 / L!r} units box",
        f"set group all diameter {2 * RADIUS / L!r}",
        f"set group all mass {MASS / M!r}",
        f"set atom 2 vz {-SPEEDS['pair'] / style.speed!r}",
        f"set atom 3 vz {-SPEEDS['wall'] / style.speed!r}",
        f"set atom 5 vz {-SPEEDS['hertz'] / style.speed!r}",
        "group floor id 3",
        "fix floor floor wall/gran model jkr/marshall tangential jkr/marshall rolling_friction jkr/marshall "
        "primitive type 1 zplane 0.0",
        f"neighbor {0.2 * RADIUS / L!r} bin",
        "neigh_modify delay 0",
        f"timestep {DT / T!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"run {STEPS}",
        "dump final all custom 1 final.dump id type x y z vx vy vz",
        'dump_modify final format "%d %d %.17g %.17g %.17g %.17g %.17g %.17g"',
        "run 0",
    ]
    return "\n".join(lines) + "\n"


def _restitutions(liggghts, style: UnitStyle, workdir) -> dict[str, float]:
    folder = workdir / style.name
    liggghts.run(_script(style), folder)
    state = {int(row[0]): row[2:8] * style.speed for row in read_last_dump(folder / "final.dump")}
    return {
        "pair": (state[2][5] - state[1][5]) / SPEEDS["pair"],
        "wall": state[3][5] / SPEEDS["wall"],
        "hertz": (state[5][5] - state[4][5]) / SPEEDS["hertz"],
    }


@pytest.fixture(scope="module")
def si_restitutions(liggghts, tmp_path_factory):
    return _restitutions(liggghts, SI, tmp_path_factory.mktemp("units"))


@pytest.mark.parametrize("style", LIGGGHTS_STYLES, ids=[s.name for s in LIGGGHTS_STYLES])
def test_the_same_impacts_rebound_alike_in_every_unit_style(liggghts, tmp_path, si_restitutions, style):
    got = si_restitutions if style is SI else _restitutions(liggghts, style, tmp_path)
    assert got["hertz"] == pytest.approx(E_REST, abs=1e-3)
    assert 0.05 < got["pair"] < E_REST and 0.05 < got["wall"] < E_REST  # adhesive: they bounce, below e
    for name in ("pair", "wall", "hertz"):
        assert got[name] == pytest.approx(si_restitutions[name], rel=1e-6), name


def test_electron_units_are_refused_by_name(liggghts, tmp_path):
    script = _script(SI).replace("units si", "units electron")
    result = liggghts.run(script, tmp_path, check=False)
    assert "does not support units electron" in result.output


@pytest.mark.parametrize("style", REFUSED, ids=[s.name for s in REFUSED])
def test_metal_and_real_are_refused_by_liggghts_with_the_reason(liggghts, tmp_path, style):
    result = liggghts.run(_script(style), tmp_path, check=False)
    assert result.returncode != 0 and "non-consistent unit system" in result.output
