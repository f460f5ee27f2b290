"""Hard case 8 (issue 6): 10:1 radius ratio (large r = 5 um, small r = 0.5 um) with the neighbour list
LAMMPS needs for it, `neighbor ... multi` with `comm_modify mode multi` (binning per type collection).

1. Necked small-large contacts survive neighbour-list rebuilds: four small spheres, each first pressed onto a
   large one (overlap +0.1 delta_C, the contact forms) and then pulled out step by step (displace_atoms, each
   followed by a run: a forced rebuild) to -0.9 delta_C, then 20 more steps with a rebuild every step: all
   four stay alive and necked, with the overlap that was imposed; pulled to -1.05 delta_C they break (the
   count can fail). Same with `neighbor ... bin` as a control.
2. A 10:1 mixture deposits and settles: 8 large spheres just above the adhesive wall (0.1 m/s) and 150 small
   ones raining on them (0.5 m/s, gravity), multi lists, all effects on. It settles (over a hold of 2e-5 s
   no centre moves more than r_small; kinetic energy down by > 100), everything stays finite and above
   the wall, small-large contacts form, and a forced rebuild every step for 50 steps at the end loses no
   alive contact (the same id pairs are alive before and after).
"""

import math

import numpy as np
import pytest
from hard_oracle import deck_timestep
from scene import (
    DENSITY,
    POISSON,
    YOUNG,
    JkrScales,
    effective_modulus,
    header,
    material_words,
    read_dump_local_frames,
    sphere_mass,
)

LARGE, SMALL = 5e-6, 0.5e-6
SMALL_COUNT = 150
SMALL_SPEED = 0.5  # m/s, below sticking for small-small (V/v* = 1.8) and small-large (1.7) impacts
FALL_TIME = 9e-5  # s: the highest small sphere lands after ~ 6e-5 s, a few fall through gaps later
HOLD_TIME = 2e-5  # s
DIRECTIONS = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, math.sqrt(0.5), math.sqrt(0.5))]


def xyz(p) -> str:
    """Three numbers as LAMMPS reads them (plain floats, full precision)."""
    return " ".join(repr(float(v)) for v in p)


def small_large_scales() -> JkrScales:
    R = LARGE * SMALL / (LARGE + SMALL)
    m = sphere_mass(LARGE) * sphere_mass(SMALL) / (sphere_mass(LARGE) + sphere_mass(SMALL))
    return JkrScales(R=R, m_eff=m, E_eff=effective_modulus(YOUNG, POISSON), w=0.03)


def lists(style: str) -> list[str]:
    lines = [f"neighbor {0.2 * SMALL!r} {style}", "neigh_modify delay 0 every 1 check yes"]
    if style == "multi":
        lines.append("comm_modify mode multi vel yes")
    return lines


def neck_script(style: str, overlaps: list[float], delta_C: float) -> str:
    """Pairs formed at overlaps[0], then moved to each further overlap (in delta_C) with a run 1 after each."""
    box = (0.0, 60e-6, 0.0, 60e-6, 0.0, 60e-6)
    lines = [header(box, ntypes=2, boundary="p p p")]
    for k, n in enumerate(DIRECTIONS):
        centre = np.array([15e-6 + 30e-6 * (k % 2), 15e-6 + 30e-6 * (k // 2), 30e-6])
        small = centre + np.array(n) * (LARGE + SMALL - overlaps[0] * delta_C)
        lines.append(f"create_atoms 1 single {xyz(centre)}")
        lines.append(f"create_atoms 2 single {xyz(small)}")
        lines.append(f"group pulled{k} id {2 * k + 2}")
    lines += [
        f"set type 1 diameter {2 * LARGE!r} density {DENSITY!r}",
        f"set type 2 diameter {2 * SMALL!r} density {DENSITY!r}",
        "pair_style jkr/marshall",
        f"pair_coeff * * {material_words(e=0.7)}",
        *lists(style),
        "timestep 1e-10",
        "compute ids all property/local patom1 patom2",
        "compute contacts all pair/local p6 p7",
        "dump contacts all local 1 contacts.dump c_ids[1] c_ids[2] c_contacts[1] c_contacts[2]",
        "dump_modify contacts format float %.17g",
        "thermo 0",
        "run 1",  # no integrator: the atoms stay where they are put; this step forms the contacts
    ]
    for previous, target in zip(overlaps, overlaps[1:]):
        step = (previous - target) * delta_C  # outward
        for k, n in enumerate(DIRECTIONS):
            lines.append(f"displace_atoms pulled{k} move {xyz(np.array(n) * step)} units box")
        lines.append("run 1")
        if target == overlaps[-2]:
            lines += ["neigh_modify delay 0 every 1 check no", "run 20", "neigh_modify delay 0 every 1 check yes"]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("style", ["multi", "bin"])
def test_necked_small_large_contacts_survive_rebuilds(lammps, tmp_path, style):
    scales = small_large_scales()
    overlaps = [0.1, -0.1, -0.3, -0.5, -0.7, -0.9, -1.05]
    result = lammps.run(neck_script(style, overlaps, scales.delta_C), tmp_path)
    if style == "multi":
        assert "half/multi" in result.log(), "the pair style's list was not built by the multi code"
    frames = read_dump_local_frames(tmp_path / "contacts.dump")
    alive = [rows[rows[:, 3] > 0] if rows.size else rows for _, rows in frames]
    counts = [len(a) for a in alive]
    print(f"{style}: alive contacts per dumped step: {counts}")
    broken_at = len(frames) - 1  # the last run pulls beyond -delta_C
    for rows in alive[:broken_at]:
        assert len(rows) == len(DIRECTIONS), "a contact was lost"
    # the deepest neck, held through 20 rebuilds: all necked (state 2) at the imposed overlap
    deepest = alive[broken_at - 1]
    assert (deepest[:, 3] == 2).all()
    assert deepest[:, 2] / scales.delta_C == pytest.approx(np.full(len(DIRECTIONS), -0.9), abs=1e-6)
    assert counts[-1] == 0, "pulled beyond -delta_C, the necks must break"


def deposition_script(dt: float, fall_steps: int, hold_steps: int, rng) -> str:
    L, height = 30e-6, 38e-6
    lines = [header((0.0, L, 0.0, L, 0.0, height), ntypes=2, boundary="p p f")]
    placed: list[tuple[np.ndarray, float]] = []

    def place(radius, z_range, count):
        for _ in range(count):
            for _attempt in range(10000):
                p = np.array([rng.uniform(0, L), rng.uniform(0, L), rng.uniform(*z_range)])

                def gap(q, p=p):  # minimum image in x and y
                    d = p - q
                    d[:2] -= L * np.round(d[:2] / L)
                    return np.linalg.norm(d)

                if all(gap(q) > radius + r + 0.05e-6 for q, r in placed):
                    placed.append((p, radius))
                    break
            else:
                raise RuntimeError("could not place a sphere")

    place(LARGE, (LARGE * 1.02, 3 * LARGE), 8)
    place(SMALL, (3 * LARGE + 2 * SMALL, height - 2 * SMALL), SMALL_COUNT)
    for p, r in placed:
        t = 1 if r == LARGE else 2
        lines.append(f"create_atoms {t} single {xyz(p)}")
    lines += [
        f"set type 1 diameter {2 * LARGE!r} density {DENSITY!r}",
        f"set type 2 diameter {2 * SMALL!r} density {DENSITY!r}",
        f"velocity all set 0 0 {-SMALL_SPEED!r} units box",
        "set type 1 vz -0.1",
        f"pair_style jkr/marshall impact_speed {SMALL_SPEED!r}",
        f"pair_coeff * * {material_words(e=0.7)}",
        f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words(e=0.7)}",
        "fix top all wall/reflect zhi EDGE",
        "fix gravity all gravity 9.81 vector 0 0 -1",
        *lists("multi"),
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "compute rot all erotate/sphere",
        "thermo_style custom step ke c_rot",
        "thermo_modify norm no lost error",
        f"thermo {fall_steps // 10}",
        "compute ids all property/local patom1 patom2",
        "compute contacts all pair/local p6 p7",
        f"run {fall_steps}",
        "write_dump all custom landed.dump id type xu yu zu radius vx vy vz modify format float %.17g sort id",
        f"run {hold_steps}",
        "write_dump all custom final.dump id type xu yu zu radius vx vy vz modify format float %.17g sort id",
        "dump contacts all local 10 contacts.dump c_ids[1] c_ids[2] c_contacts[1] c_contacts[2]",
        "neigh_modify delay 0 every 1 check no",
        "run 50",
    ]
    return "\n".join(lines) + "\n"


def test_polydisperse_mixture_deposits_and_settles(lammps, tmp_path):
    rng = np.random.default_rng(8)
    small = JkrScales(R=SMALL / 2, m_eff=sphere_mass(SMALL) / 2, E_eff=effective_modulus(YOUNG, POISSON), w=0.03)
    dt = deck_timestep(small.m_eff, small.R, YOUNG, POISSON, 0.03, SMALL_SPEED, SMALL, DENSITY)
    fall_steps, hold_steps = int(FALL_TIME / dt), int(HOLD_TIME / dt)
    result = lammps.run(deposition_script(dt, fall_steps, hold_steps, rng), tmp_path)
    assert "half/multi" in result.log()
    thermo = [line.split() for line in result.log().splitlines()]
    rows = [list(map(float, r)) for r in thermo if len(r) == 3 and r[0].isdigit()]
    ke = np.array([r[1] + r[2] for r in rows])
    final = np.loadtxt(tmp_path / "final.dump", skiprows=9)
    landed = np.loadtxt(tmp_path / "landed.dump", skiprows=9)
    assert np.isfinite(final).all() and len(final) == 8 + SMALL_COUNT
    moved = np.linalg.norm(final[:, 2:5] - landed[:, 2:5], axis=1).max()
    speed = np.linalg.norm(final[:, 6:9], axis=1).max()
    assert (final[:, 4] - final[:, 5] > -0.1 * final[:, 5]).all(), "a sphere sank into the wall"
    frames = read_dump_local_frames(tmp_path / "contacts.dump")

    def alive_pairs(rows):
        rows = rows[rows[:, 3] > 0]
        return {tuple(sorted((int(a), int(b)))) for a, b in rows[:, :2]}

    before, after = alive_pairs(frames[0][1]), alive_pairs(frames[-1][1])
    types = {int(r[0]): int(r[1]) for r in final}
    small_large = sum(1 for a, b in before if types[a] != types[b])
    necked = int((frames[0][1][:, 3] == 2).sum())
    print(
        f"dt = {dt:.4g} s, {fall_steps} + {hold_steps} steps: KE {ke[0]:.3g} -> {ke[-1]:.3g} J, largest move "
        f"over the hold {moved / SMALL:.3g} r_small, largest speed {speed:.3g} m/s; {len(before)} alive contacts "
        f"({small_large} small-large, {necked} necked) before 50 forced rebuilds, {len(after)} after; "
        f"lost {len(before - after)}, new {len(after - before)}"
    )
    # settled: over the hold no centre moves more than r_small (a sphere still falling would cover
    # SMALL_SPEED * HOLD_TIME = 20 r_small; measured: up to 0.4 r_small, small spheres riding on large ones
    # that rock in the undamped rolling mode, D4), and the kinetic energy fell by > 100
    assert moved < SMALL
    assert ke[-1] < 1e-2 * ke.max()
    assert small_large > 20
    assert not (before - after), "alive contacts lost across forced rebuilds"
