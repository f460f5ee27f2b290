"""Scenes as LAMMPS users have them: particles that arrive after init (fix deposit), any units, and an
overlap error that names its cause.

- At init with no particles the pair style says so; when the first particles arrive it reports the
  characteristic times and the advised timestep of the particles present (physics.md 12.5), equal to the
  rule computed here from physics.md, and never an advice of 0.
- Every number of those messages carries the run's unit words (LJ: tau, sigma; SI: s, m).
- Two spheres of a material far too soft for their impact (E = 1000 at a relative speed of 28, LJ units,
  the Hertz estimate of the largest overlap 0.87 sigma against a radius of 0.5 sigma) stop with an error
  that says the material is too soft and by how much to raise E.
"""

from __future__ import annotations

import math
import re

import pytest
from hard_oracle import deck_timestep, hertz_max_overlap

LJ_MATERIAL = "E 1e5 nu 0.3 w 0.5 e 0.7 mu 0.3 theta 0.01"


def lj_header() -> str:
    return """units lj
atom_style sphere
atom_modify map array
boundary f f f
comm_modify vel yes
region box block 0 10 0 10 0 10
create_box 1 box
plugin load ${plugin}
"""


def test_advice_follows_particles_that_arrive_later(lammps, tmp_path):
    script = (
        lj_header()
        + f"""pair_style jkr/marshall
pair_coeff * * {LJ_MATERIAL}
region inner block 2 8 2 8 2 8
fix add all deposit 3 1 40 12347 region inner near 1.5 attempt 50
neighbor 0.2 bin
timestep 0.0001
fix integrate all nve/sphere
run 150
"""
    )
    result = lammps.run(script, tmp_path)
    out = result.output
    assert "jkr/marshall: no particles yet, characteristic times not reported" in out
    match = re.search(r"jkr/marshall: at step (\d+), 1 particles:\n(.*?)timestep \S+ tau = ", out, re.S)
    assert match, out[-2000:]
    report = match.group(2)
    advised = float(
        re.search(r"advised timestep min\(t_c/50, T0/50, T_R/5\) \(physics.md 12.5\): (\S+) tau", report).group(1)
    )
    # fix deposit makes LJ spheres of diameter 1 and density 1
    r, density = 0.5, 1.0
    m = 4.0 / 3.0 * math.pi * r**3 * density
    expected = deck_timestep(m / 2, r / 2, 1e5, 0.3, 0.5, 1.0, r, density)
    print(f"first particle at step {match.group(1)}: advised {advised:.6g} tau, expected {expected:.6g}")
    assert advised == pytest.approx(expected, rel=1e-5)
    assert "sigma/tau" in report and " m/s" not in out and "advised timestep <= 0 " not in out
    # the later particles are of the same size: the advice is not printed again
    assert out.count("jkr/marshall: at step") == 1


def test_soft_material_overlap_names_the_cause_in_lj_units(lammps, tmp_path):
    E, nu, speed = 1000.0, 0.3, 28.0
    script = (
        lj_header()
        + f"""create_atoms 1 single 4.4 5 5
create_atoms 1 single 5.6 5 5
set type 1 diameter 1.0 density 1.0
velocity all set 0 0 0
set atom 1 vx {speed / 2}
set atom 2 vx {-speed / 2}
pair_style jkr/marshall
pair_coeff * * E {E} nu {nu} w 0 e 0.9 mu 0.3 theta 0.01
neighbor 0.2 bin
timestep 0.001
fix integrate all nve/sphere
run 200
"""
    )
    result = lammps.run(script, tmp_path, check=False)
    error = next((line for line in result.output.splitlines() if "ERROR" in line), "")
    print(error)
    r = 0.5
    m = 4.0 / 3.0 * math.pi * r**3
    assert hertz_max_overlap(m / 2, speed, E / (2 * (1 - nu * nu)), r / 2) > r  # the scene is what it claims
    assert result.returncode != 0
    assert re.search(r"atoms [12] and [12] overlap by \S+ sigma, more than the smaller radius 0.5 sigma", error), error
    assert "cause: the material is too soft for this impact" in error
    factor = float(re.search(r"raise Young's modulus about (\S+)-fold", error).group(1))
    assert factor > 10
    assert "epsilon/sigma^3" in error and " m," not in error
