"""The same physical scene in every LAMMPS unit style gives the same physics (issue 25 item 3).

One scene of the typical material (scene.py: r = 1 um, rho = 2500 kg/m^3, E = 1 GPa, nu = 0.3, w = 0.03 J/m^2,
e = 0.7) is written in each unit style, every value converted from SI into that style's units, and run in the
pair style and the plane wall fix at once:
- a head-on w = 0 impact (atom type 2, w = 0): the restitution is e (D2);
- a head-on adhesive impact at 4 v* and an oblique spinning one, between spheres and against the wall: their
  restitution and final spins are the SI run's (a conversion missed anywhere, e.g. the damping's
  mass-force factor ftm2v in metal and real, changes them at once: before the fix, metal units sent the
  spheres back at 93 times the impact speed);
- head-on adhesive impacts at 0.97 and 1.03 times the critical sticking speed V_cr = 3.3628 v* (physics.md
  9.3, e = 0.7), between spheres and against the wall: the first sticks, the second bounces;
- a pull-off: a formed contact moved to delta = -3^(-2/3) delta_C pulls with -F_C (9.8).

The style's units are defined from LAMMPS's own conversion factors (update.cpp: mvv2e, nktv2p), so that the
converted scene is the SI one to round-off. electron is refused by name (its velocity unit is not its length
per time unit).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from scene import POISSON, RADIUS, YOUNG, effective_modulus, read_last_dump, sphere_mass
from unit_styles import SI, STYLES, UnitStyle

W = 0.03
E_REST = 0.7
V_CR_RATIO = 3.3628  # V_cr / v* at e = 0.7 (alpha_exact, break at -delta_C; physics.md 9.3)
PULLOFF_RATIO = -(3.0 ** (-2.0 / 3.0))  # delta/delta_C at the tensile peak -F_C (9.8)


def _pair_scales(R: float, m_eff: float) -> tuple[float, float, float]:
    """(F_C, delta_C, v*) in SI, (2.3) and §9, independently of the plugin."""
    E = effective_modulus()
    F_C = 1.5 * math.pi * W * R
    delta_C = (27 * math.pi**2 / 64 * W**2 * R / E**2) ** (1 / 3)
    return F_C, delta_C, math.sqrt(F_C * delta_C / m_eff)


MASS = sphere_mass()
PAIR = _pair_scales(RADIUS / 2, MASS / 2)
WALL = _pair_scales(RADIUS, MASS)
SPACING = 8 * RADIUS
GAP = (
    0.0217371 * RADIUS
)  # start gap of every impact (not a whole number of steps at 0.5 m/s: the touch falls inside a step)
DT = 1e-10  # s (t_c at 0.5 m/s is 3.7e-8 s)
STEPS = 30000


@dataclass(frozen=True)
class Impact:
    """A sphere pair (wall False) or a sphere falling on the wall z = 0; speeds in SI."""

    label: str
    atom_type: int
    speed: float
    wall: bool = False
    offset: float = 0.0  # lateral offset of the partner, in radii (oblique impact)
    spin: float = 0.0  # initial omega_y of the first sphere [rad/s]


IMPACTS = [
    Impact("hertz", 2, 0.5),
    Impact("adhesive", 1, 4 * PAIR[2]),
    Impact("oblique", 1, 4 * PAIR[2], offset=0.4, spin=2e5),
    Impact("stick", 1, 0.97 * V_CR_RATIO * PAIR[2]),
    Impact("bounce", 1, 1.03 * V_CR_RATIO * PAIR[2]),
    Impact("wall adhesive", 1, 4 * WALL[2], wall=True),
    Impact("wall oblique", 1, 4 * WALL[2], wall=True, spin=2e5),
    Impact("wall stick", 1, 0.97 * V_CR_RATIO * WALL[2], wall=True),
    Impact("wall bounce", 1, 1.03 * V_CR_RATIO * WALL[2], wall=True),
]


def _script(style: UnitStyle) -> tuple[str, dict[str, tuple[int, int]]]:
    """The scene in `style`'s units, and impact label -> (atom id, partner id or 0 for the wall)."""
    L, T, M = style.length, style.time, style.mass
    n = len(IMPACTS) + 1  # the last column holds the pull-off pair
    pressure = style.pressure
    w = W * SI.energy / SI.length**2 / (style.energy / style.length**2)

    def material(w_value: float) -> str:
        return f"E {YOUNG / pressure!r} nu {POISSON!r} w {w_value!r} e {E_REST!r} mu 0.3 theta 0.01"

    lines = [
        f"units {style.name}",
        "atom_style sphere",
        "atom_modify map array",
        "boundary f f f",
        "comm_modify vel yes",
        f"region box block {-SPACING / L!r} {n * SPACING / L!r} {-SPACING / L!r} {SPACING / L!r} 0 {10 * RADIUS / L!r}",
        "create_box 2 box",
        "plugin load ${plugin}",
        f"neighbor {0.2 * RADIUS / L!r} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"pair_style jkr/marshall impact_speed {0.5 / style.speed!r}",
        f"pair_coeff 1 1 {material(w)}",
        f"pair_coeff 2 2 {material(0.0)}",
        f"fix floor all wall/jkr/marshall zplane 0.0 NULL {material(w)}",
        "fix integrate all nve/sphere",
    ]
    ids: dict[str, tuple[int, int]] = {}
    atom = 0
    z_pair = 4 * RADIUS
    settings = []
    for column, impact in enumerate(IMPACTS):
        x = column * SPACING
        if impact.wall:
            atom += 1
            lines.append(f"create_atoms {impact.atom_type} single {x / L!r} 0 {(RADIUS + GAP) / L!r}")
            settings.append(f"set atom {atom} vz {-impact.speed / style.speed!r}")
            ids[impact.label] = (atom, 0)
        else:
            atom += 2
            z2 = z_pair + 2 * RADIUS + GAP
            lines.append(f"create_atoms {impact.atom_type} single {x / L!r} 0 {z_pair / L!r}")
            lines.append(f"create_atoms {impact.atom_type} single {(x + impact.offset * RADIUS) / L!r} 0 {z2 / L!r}")
            settings.append(f"set atom {atom} vz {-impact.speed / style.speed!r}")
            ids[impact.label] = (atom - 1, atom)
        if impact.spin:
            settings.append(f"set atom {ids[impact.label][0]} omega 0 {impact.spin * T!r} 0")
    # the pull-off pair: formed at delta = 0.5 delta_C, at rest
    x = len(IMPACTS) * SPACING
    delta_C = PAIR[1]
    lines.append(f"create_atoms 1 single {x / L!r} 0 {z_pair / L!r}")
    lines.append(f"create_atoms 1 single {x / L!r} 0 {(z_pair + 2 * RADIUS - 0.5 * delta_C) / L!r}")
    pull = (atom + 1, atom + 2)
    ids["pulloff"] = pull
    lines += [
        f"set group all diameter {2 * RADIUS / L!r}",
        f"set group all mass {MASS / M!r}",
        *settings,
        f"timestep {DT / T!r}",
        "compute pairs all pair/local p1",
        "compute ids all property/local patom1 patom2",
        f"run {STEPS}",
        "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify format float %.17g",
        # the pull-off pair's contact has formed: move its upper sphere to delta = -3^(-2/3) delta_C, at rest
        f"set atom {pull[0]} x {x / L!r} y 0 z {z_pair / L!r} vx 0 vy 0 vz 0",
        f"set atom {pull[1]} x {x / L!r} y 0 z {(z_pair + 2 * RADIUS - PULLOFF_RATIO * delta_C) / L!r} vx 0 vy 0 vz 0",
        "dump contacts all local 1 contacts.dump c_ids[1] c_ids[2] c_pairs",
        "dump_modify contacts format float %.17g",
        "run 0",
    ]
    return "\n".join(lines) + "\n", ids


def _run(lammps, style: UnitStyle, workdir: Path) -> dict[str, object]:
    """Run the scene in `style`; return SI results per impact and the pull-off force."""
    script, ids = _script(style)
    lammps.run(script, workdir / style.name)
    atoms = read_last_dump(workdir / style.name / "final.dump")
    by_id = {int(row[0]): row[1:] for row in atoms}
    results: dict[str, object] = {}
    for impact in IMPACTS:
        i, j = ids[impact.label]
        vi = by_id[i][3:6] * style.speed
        if j:
            vj = by_id[j][3:6] * style.speed
            normal_out = vj[2] - vi[2]  # separating speed along z (the pair approached along z)
            distance = np.linalg.norm((by_id[j][0:3] - by_id[i][0:3]) * style.length)
            stuck = distance < 2 * RADIUS + PAIR[1]
        else:
            normal_out = vi[2]
            stuck = by_id[i][2] * style.length < RADIUS + WALL[1]
        results[impact.label] = {
            "restitution": normal_out / impact.speed,
            "omega": by_id[i][6:9] / style.time,
            "stuck": bool(stuck),
        }
    lines = (workdir / style.name / "contacts.dump").read_text().splitlines()
    rows = [line.split() for line in lines[lines.index(next(x for x in lines if x.startswith("ITEM: ENTRIES"))) + 1 :]]
    forces = [float(row[2]) for row in rows if {int(row[0]), int(row[1])} == set(ids["pulloff"])]
    assert len(forces) == 1, f"{style.name}: pull-off contact rows {forces}"
    results["pulloff_force"] = forces[0] * style.force
    return results


@pytest.fixture(scope="module")
def si_results(lammps, tmp_path_factory):
    return _run(lammps, SI, tmp_path_factory.mktemp("units"))


@pytest.mark.parametrize("style", STYLES, ids=[s.name for s in STYLES])
def test_the_same_collision_gives_the_same_physics_in_every_unit_style(lammps, tmp_path, si_results, style):
    results = si_results if style is SI else _run(lammps, style, tmp_path)
    # oracles, in SI: the w = 0 restitution is e; V_cr separates sticking from bouncing; the pull-off is -F_C
    assert results["hertz"]["restitution"] == pytest.approx(E_REST, abs=1e-3)  # dt = 0.0027 t_c: first order
    for prefix in ("", "wall "):
        assert results[prefix + "stick"]["stuck"] and not results[prefix + "bounce"]["stuck"], style.name
    assert results["pulloff_force"] / PAIR[0] == pytest.approx(-1.0, rel=1e-6)
    # the SI run's outcome, impact by impact
    for impact in IMPACTS:
        got, want = results[impact.label], si_results[impact.label]
        assert got["restitution"] == pytest.approx(want["restitution"], rel=1e-6, abs=1e-9), impact.label
        assert np.allclose(got["omega"], want["omega"], rtol=1e-6, atol=1e-6 * impact.speed / RADIUS), impact.label
    assert abs(si_results["oblique"]["omega"][1] - 2e5) > 1e3  # the oblique impacts do change the spin


def test_electron_units_are_refused_by_name(lammps, tmp_path):
    for command in ("pair_style jkr/marshall", f"fix floor all wall/jkr/marshall zplane 0.0 NULL E 1e9 nu 0.3 w {W} "
                    "e 0.7 mu 0.3 theta 0.01"):  # fmt: skip
        script = "\n".join(
            [
                "units electron",
                "atom_style sphere",
                "boundary f f f",
                "region box block 0 10 0 10 0 10",
                "create_box 1 box",
                "plugin load ${plugin}",
                command,
            ]  # fmt: skip
        )
        result = lammps.run(script + "\n", tmp_path / command.split()[0], check=False)
        assert result.returncode != 0
        assert "does not support units electron" in result.output and "Bohr per atomic time unit" in result.output
