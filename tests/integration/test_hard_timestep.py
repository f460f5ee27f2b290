"""Hard case 7 (issue 6): the time step.

- At init the pair style reports the characteristic times of the scene (physics.md 12.5: Hertz contact time
  (9.5) at its impact_speed, JKR period T0 = 6.313 t* (9.6), Rayleigh time); the numbers must equal those
  computed here from physics.md. With the deck's rule (inputs/model.lmp, dt_factor 0.02) there is no
  warning; beyond the advised time step (1/10 of the smallest time) it warns and gives the advice.
"""
import math
import re

import pytest

from hard_decks import read_json, run_deck
from scene import DENSITY, POISSON, RADIUS, YOUNG, equal_spheres

ADVICE_FRACTION = 0.1  # the pair style's advised dt / smallest characteristic time


def reported_times(log: str) -> dict[str, float]:
    times = {}
    for key, pattern in (("hertz", r"Hertz contact time at impact speed \S+ m/s \(types 1 1\): (\S+) s"),
                         ("jkr", r"JKR oscillation period 6.313 t\* \(types 1 1\):\s+(\S+) s"),
                         ("rayleigh", r"Rayleigh time \(type 1\):\s+(\S+) s")):
        match = re.search(pattern, log)
        assert match, f"no '{key}' line in the pair style's report"
        times[key] = float(match.group(1))
    return times


@pytest.mark.parametrize("dt_factor,warns", [(0.02, False), (0.05, True)])
def test_timestep_advice_and_warning(lammps, tmp_path, dt_factor, warns):
    speed = 0.5
    result = run_deck(lammps, "collision.lmp", tmp_path, {"V": speed, "dt_factor": dt_factor})
    params = read_json(tmp_path / "params.json")
    scales = equal_spheres()
    G = YOUNG / (2 * (1 + POISSON))
    expected = {
        "hertz": 2.86827 * (scales.m_eff**2 / (scales.R * scales.E_eff**2 * speed)) ** 0.2,
        "jkr": 6.31300 * scales.t_star,
        "rayleigh": math.pi * RADIUS * math.sqrt(DENSITY / G) / (0.1631 * POISSON + 0.8766),
    }
    times = reported_times(result.output)
    print(f"dt_factor {dt_factor}: dt = {params['dt']:.4g} s; reported {times}; expected "
          f"{ {k: float(f'{v:.6g}') for k, v in expected.items()} }")
    for key in expected:
        assert times[key] == pytest.approx(expected[key], rel=1e-4)
    smallest = min(expected.values())
    warning = re.search(r"WARNING: jkr/marshall: timestep (\S+) s exceeds 1/10 of the smallest characteristic "
                        r"time (\S+) s; use timestep <= (\S+)", result.output)
    assert (warning is not None) == warns
    assert (params["dt"] > ADVICE_FRACTION * smallest) == warns
    if warns:
        assert float(warning.group(1)) == pytest.approx(params["dt"], rel=1e-5)
        assert float(warning.group(3)) == pytest.approx(ADVICE_FRACTION * smallest, rel=1e-4)
