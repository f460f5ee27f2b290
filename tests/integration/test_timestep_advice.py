"""At init the pair style reports the characteristic times of the smallest particles present (physics.md
(9.5), (9.6), 12.5) and warns when the timestep exceeds the advised min(t_c/50, T0/50, T_R/5) (12.5)."""

import re

import pytest
from hard_oracle import time_scales
from scene import DENSITY, POISSON, RADIUS, WORK_OF_ADHESION, YOUNG, header, material_words, sphere_mass

IMPACT_SPEED = 2.0
SMALL = 0.5 * RADIUS  # type 2


def advice_run(lammps, workdir, dt):
    script = (
        header((0.0, 10 * RADIUS, 0.0, 10 * RADIUS, 0.0, 10 * RADIUS), ntypes=2)
        + f"""
create_atoms 1 single {2 * RADIUS!r} {2 * RADIUS!r} {2 * RADIUS!r}
create_atoms 2 single {6 * RADIUS!r} {6 * RADIUS!r} {6 * RADIUS!r}
create_atoms 2 single {6 * RADIUS!r} {6 * RADIUS!r} {2 * RADIUS!r}
set type 1 diameter {2 * RADIUS!r}
set type 2 diameter {2 * SMALL!r}
set type * density {DENSITY!r}
pair_style jkr/marshall impact_speed {IMPACT_SPEED!r}
pair_coeff * * {material_words()}
neighbor {0.2 * RADIUS!r} bin
timestep {dt!r}
fix integrate all nve/sphere
run 0
"""
    )
    return lammps.run(script, workdir).log()


def reported(log: str, label: str) -> tuple[str, float]:
    match = re.search(re.escape(label) + r"[^\n]*?\((types? [0-9 ]+)\):\s+([0-9.e+-]+) s", log)
    assert match, f"'{label}' not reported in the log"
    return match.group(1), float(match.group(2))


def test_characteristic_times_are_reported_for_the_smallest_pair(lammps, tmp_path):
    log = advice_run(lammps, tmp_path, dt=1e-11)
    # (9.5), (9.6) and 12.5 of the smaller pair, type 2 - type 2
    times = time_scales(
        sphere_mass(SMALL) / 2, SMALL / 2, YOUNG, POISSON, WORK_OF_ADHESION, IMPACT_SPEED, SMALL, DENSITY
    )
    for label, expected, types in (
        (f"Hertz contact time at impact speed {IMPACT_SPEED:g} m/s", times.hertz, "types 2 2"),
        ("JKR oscillation period 6.313 t*", times.jkr, "types 2 2"),
        ("Rayleigh time", times.rayleigh, "type 2"),
    ):
        which, value = reported(log, label)
        print(f"{label}: {value:.6g} s ({which}), expected {expected:.6g} s")
        assert which == types
        assert value == pytest.approx(expected, rel=1e-4)
    assert not [line for line in log.splitlines() if line.startswith("WARNING") and "jkr/marshall" in line]


def test_too_large_timestep_is_warned(lammps, tmp_path):
    log = advice_run(lammps, tmp_path, dt=1e-9)  # > T_R / 5 = 8.65e-10 s for the small spheres
    warning = [line for line in log.splitlines() if line.startswith("WARNING") and "jkr/marshall" in line]
    assert warning, "no timestep warning"
    print(warning[0])
    assert "exceeds the advised min(t_c/50, T0/50, T_R/5)" in warning[0]
    assert "1e-09" in warning[0]
