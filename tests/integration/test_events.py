"""events exact through LAMMPS (physics.md (3.3)-(3.5), (4.5)): the pair style, fix wall/jkr/marshall and fix
wall/jkr/marshall/region resolve contact onset and break inside the step.

One run holds many independent adhesive impacts at 4 v* (e = 0.7): sphere pairs head-on, spheres falling onto a
zplane wall and onto a region's plane, each from a gap that puts its first touch at another point of a step (a
golden-ratio sequence of phases). Their restitution, averaged over the phases, is compared with the same impacts
at a tenth of the step with events exact. At dt_factor 0.05 the plain step is off by several per cent (first
order, one-signed); events exact must be at least four times closer and within the issue's target 4.3e-3.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scene import DENSITY, RADIUS, JkrScales, effective_modulus, equal_spheres, header, material_words, sphere_mass

PHASES = 8
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0
SPACING = 12 * RADIUS
E_RESTITUTION = 0.7


def hertz_contact_time(scales: JkrScales, speed: float) -> float:
    """(9.5): the undamped Hertz contact time at `speed`."""
    return 2.868265699195333 * (scales.m_eff**2 / (scales.R * scales.E_eff**2 * speed)) ** 0.2


PAIR = equal_spheres()
WALL = JkrScales(R=RADIUS, m_eff=sphere_mass(), E_eff=effective_modulus(), w=PAIR.w)  # a sphere on a wall (§1)
PAIR_SPEED = 4.0 * PAIR.v_star
WALL_SPEED = 4.0 * WALL.v_star


def impacts_script(events: str, dt: float) -> str:
    """PHASES pair impacts along x in one row, PHASES zplane-wall and PHASES region-wall impacts in two more."""
    rows = 3
    box = (-6 * RADIUS, 6 * RADIUS, -SPACING, PHASES * SPACING, 0.0, (rows + 1) * SPACING)
    lines = [header(box, ntypes=3)]
    pair_z = 2 * SPACING
    sets = []
    for k in range(PHASES):
        phase = (k * GOLDEN) % 1.0
        y = k * SPACING
        pair_gap = PAIR_SPEED * dt * (3.0 + phase)  # first touch `phase` of a step before the end of step 3
        half = RADIUS + 0.5 * pair_gap
        lines.append(f"create_atoms 1 single {-half!r} {y!r} {pair_z!r}")
        lines.append(f"create_atoms 1 single {half!r} {y!r} {pair_z!r}")
        wall_gap = WALL_SPEED * dt * (3.0 + phase)
        lines.append(f"create_atoms 2 single 0 {y!r} {RADIUS + wall_gap!r}")
        lines.append(f"create_atoms 3 single {3 * RADIUS!r} {y!r} {RADIUS + wall_gap!r}")
        first = 4 * k + 1
        sets += [
            f"set atom {first} vx {0.5 * PAIR_SPEED!r}",
            f"set atom {first + 1} vx {-0.5 * PAIR_SPEED!r}",
            f"set atom {first + 2} vz {-WALL_SPEED!r}",
            f"set atom {first + 3} vz {-WALL_SPEED!r}",
        ]
    lines += [f"set group all diameter {2 * RADIUS!r}", f"set group all density {DENSITY!r}", *sets]
    material = material_words(e=E_RESTITUTION)
    law = f"sliding off rolling off twisting off events {events}"
    lines += [
        f"pair_style jkr/marshall {law}",
        f"pair_coeff * * {material}",
        "group plane type 2",
        "group regionwall type 3",
        f"fix plane plane wall/jkr/marshall zplane 0 NULL {material} {law}",
        "region floor plane 0 0 0 0 0 1 side in",
        f"fix floor regionwall wall/jkr/marshall/region floor {material} {law}",
        f"neighbor {0.2 * RADIUS!r} bin",
        "neigh_modify exclude type 1 2 exclude type 1 3 exclude type 2 3 exclude type 2 2 exclude type 3 3",
        f"timestep {dt!r}",
        "fix integrate all nve/sphere",
        "thermo 0",
        f"run {int(30 * PAIR.t_star / dt)}",
        "write_dump all custom final.dump id type x y z vx vy vz modify format float %.17g sort id",
    ]
    return "\n".join(lines) + "\n"


def restitutions(lammps, workdir, events: str, dt: float) -> dict[str, np.ndarray]:
    """Per kind (pair, plane, region) the PHASES restitutions of one run."""
    lammps.run(impacts_script(events, dt), workdir)
    rows = np.loadtxt(workdir / "final.dump", skiprows=9)
    rows = rows[np.argsort(rows[:, 0])]
    v = rows[:, 5:8]
    pair = np.array([(v[4 * k + 1, 0] - v[4 * k, 0]) / PAIR_SPEED for k in range(PHASES)])
    plane = np.array([v[4 * k + 2, 2] / WALL_SPEED for k in range(PHASES)])
    region = np.array([v[4 * k + 3, 2] / WALL_SPEED for k in range(PHASES)])
    return {"pair": pair, "plane": plane, "region": region}


def test_events_exact_resolves_onset_and_break_in_the_pair_style_and_both_walls(lammps, tmp_path):
    dt = 0.05 * hertz_contact_time(PAIR, PAIR_SPEED)
    reference = restitutions(lammps, tmp_path / "reference", "exact", dt / 10)
    step = restitutions(lammps, tmp_path / "step", "step", dt)
    exact = restitutions(lammps, tmp_path / "exact", "exact", dt)
    for kind in ("pair", "plane", "region"):
        ref = reference[kind].mean()
        assert 0.2 < ref < 0.5, f"{kind}: the impacts must bounce (e_n = {ref})"
        step_error = np.abs(step[kind] / ref - 1).mean()
        exact_error = np.abs(exact[kind] / ref - 1).mean()
        print(f"{kind}: e_n = {ref:.6f}; mean error at dt_factor 0.05: step {step_error:.3e}, exact {exact_error:.3e}")
        assert step_error > 0.02, f"{kind}: the plain step should be first-order off here"
        assert exact_error < 0.25 * step_error, kind
        assert exact_error < 4.3e-3, kind
    # the plane and the region are the same wall: identical impacts, identical results
    np.testing.assert_allclose(exact["region"], exact["plane"], rtol=1e-12)


@pytest.mark.parametrize("where", ["pair_style jkr/marshall", "fix wall/jkr/marshall", "fix wall/jkr/marshall/region"])
def test_a_bad_events_value_is_named(lammps, tmp_path, where):
    box = (0.0, 8 * RADIUS, 0.0, 8 * RADIUS, 0.0, 8 * RADIUS)
    lines = [
        header(box),
        f"create_atoms 1 single {4 * RADIUS!r} {4 * RADIUS!r} {2 * RADIUS!r}",
        f"set type 1 diameter {2 * RADIUS!r}",
        "set type 1 density 2500",
    ]
    bad = "events exactly"
    style = "pair_style jkr/marshall" + (f" {bad}" if where.startswith("pair") else "")
    lines += [style, f"pair_coeff * * {material_words()}"]
    if where == "fix wall/jkr/marshall":
        lines.append(f"fix wall all wall/jkr/marshall zplane 0 NULL {material_words()} {bad}")
    elif where == "fix wall/jkr/marshall/region":
        lines += [
            "region floor plane 0 0 0 0 0 1 side in",
            f"fix wall all wall/jkr/marshall/region floor {material_words()} {bad}",
        ]
    lines += [f"neighbor {0.2 * RADIUS!r} bin", "timestep 1e-10", "run 1"]
    result = lammps.run("\n".join(lines) + "\n", tmp_path, check=False)
    assert result.returncode != 0
    text = result.output[result.output.index("ERROR") :]
    assert where in text and "keyword events expects step or exact, not 'exactly'" in text, text[:800]
