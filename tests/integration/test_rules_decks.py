"""The rules the decks take from their one source (issues 13 and 29), at several parameter points.

- the adhesion number Ad = w / (2 rho U0^2 R), R = rp / 2: ``variable Ad`` of inputs/deposition.lmp (a deck
  cannot import Python) against :func:`adpack.formulas.adhesion_number`;
- the time step dt = dt_factor * min(t_c(V), T0, 10 T_R) that the command jkr/marshall/scales computes from
  plugin/core for every deck (model material) against the oracle of the hard-case tests,
  :func:`hard_oracle.deck_timestep`, which picks their time steps, and against the pair style's advice;
- ``dt_factor auto`` (the deposition deck's default): 0.02 with the reduced model, 0.05 with the physical
  material (docs/accuracy_cost.md), as the command resolves it;
- ``--fidelity physical``'s dt_factor (:data:`adpack.formulas.RESOLVED_DT_FACTOR`) gives the advice itself.

Each point runs the deck only as far as its params.json (deposition: one step of two particles).
The comparisons are relative only (abs=0): pytest.approx's default abs of 1e-12 would swallow any time step.
The oracle's T0 carries the six digits of physics.md (9.6), 6.31300 t* (the core's 2 pi sqrt(6^(1/3)/1.8) t* is
6.9e-7 lower), so where T0 binds the time step agrees to 1e-6; t_c and T_R agree to 1e-8.
"""

from __future__ import annotations

import re

import pytest
from adpack.formulas import RESOLVED_DT_FACTOR, adhesion_number
from hard_decks import read_json, run_deck
from hard_oracle import deck_timestep, time_scales

# deposition points, each with the time scale that decides dt: the defaults (Ad = 48, stiffness_scale auto;
# the Hertz time t_c), a larger, lighter, stickier sphere at the physical stiffness (Ad = 278; t_c), a slow
# injection under weak gravity (Ad = 1.2e5; the JKR period T0) and one without adhesion (Ad = 0; the Rayleigh time)
DEPOSITION_POINTS = {
    "defaults": {},
    "rp5um-rho1200-U0.3-w0.15": {"rp": 5e-6, "rho": 1200, "U0": 0.3, "w": 0.15, "stiffness_scale": 1},
    "U0.01-g0.001": {"U0": 0.01, "g": 0.001, "stiffness_scale": 1},
    "w0-U0.002-g0.001-dt_factor0.05": {"w": 0, "U0": 0.002, "g": 0.001, "dt_factor": 0.05},
}


@pytest.fixture(scope="module", params=list(DEPOSITION_POINTS))
def deposition_params(request, lammps, tmp_path_factory) -> dict:
    workdir = tmp_path_factory.mktemp(f"deposition-{request.param}")
    values = {"N": 2, "max_steps": 1, **DEPOSITION_POINTS[request.param]}
    result = run_deck(lammps, "deposition.lmp", workdir, values, check=False)
    assert (workdir / "params.json").is_file(), result.output[-2000:]
    return {"point": request.param, **read_json(workdir / "params.json")}


def test_deposition_deck_adhesion_number_is_the_python_one(deposition_params):
    p = deposition_params
    assert p["Ad"] == pytest.approx(adhesion_number(p["w"], p["rho"], p["U0"], p["rp"]), rel=1e-9, abs=0)


def test_deposition_deck_time_step_factor_is_the_auto_rule(deposition_params):
    p = deposition_params
    given = DEPOSITION_POINTS[p["point"]]
    if "dt_factor" in given:
        assert p["dt_rule"] == "given" and p["dt_factor"] == given["dt_factor"]
    else:
        # the defaults stick (Ad = 48: stiffness_scale auto = 0.01), the others run the physical material
        assert p["stiffness_scale"] == (0.01 if p["point"] == "defaults" else 1)
        assert p["dt_rule"] == "auto" and p["dt_factor"] == (0.02 if p["stiffness_scale"] < 1 else 0.05)


def _binding_tolerance(p: dict) -> float:
    oracle = time_scales(p["m_p"] / 2, p["R"], p["E_model"], p["nu"], p["w_model"], p["U"], p["rp"], p["rho"])
    return 1e-6 if oracle.jkr < min(oracle.hertz, 10 * oracle.rayleigh) else 1e-8


def test_deposition_deck_time_step_is_the_oracles(deposition_params):
    # the stiffest pair: two particles (R = rp / 2, m* = m / 2) at the impact speed U, of the model material
    p = deposition_params
    expected = deck_timestep(
        p["m_p"] / 2, p["R"], p["E_model"], p["nu"], p["w_model"], p["U"], p["rp"], p["rho"], p["dt_factor"]
    )
    assert p["dt"] == pytest.approx(expected, rel=_binding_tolerance(p), abs=0)


@pytest.mark.parametrize(
    "values",
    [{"r1": 1e-6, "r2": 3e-6, "V": 0.8}, {"r1": 4e-6, "r2": 2e-6, "V": 3.0, "w": 0.01, "rho": 4000}],
    ids=["r1um-r3um", "r4um-r2um-w0.01"],
)
def test_collision_deck_time_step_is_the_oracles(lammps, tmp_path, values):
    # unlike spheres: R = r1 r2 / (r1 + r2), the reduced mass, the Rayleigh time of the smaller one
    run_deck(lammps, "collision.lmp", tmp_path, values)
    p = read_json(tmp_path / "params.json")
    expected = deck_timestep(
        p["m_eff"], p["R"], p["E_model"], p["nu"], p["w_model"], p["V_n"], min(p["r1"], p["r2"]), p["rho"]
    )
    assert p["dt"] == pytest.approx(expected, rel=1e-8, abs=0)


def test_physical_fidelity_factor_gives_the_pair_styles_advice(lammps, tmp_path):
    # --fidelity physical passes dt_factor RESOLVED_DT_FACTOR: the command's dt is then the advice of 12.5, and
    # the pair style, which advises from the particles present, reports the same number and does not warn
    run_deck(lammps, "collision.lmp", tmp_path, {"dt_factor": RESOLVED_DT_FACTOR, "V": 3.0})
    p = read_json(tmp_path / "params.json")
    log = (tmp_path / "log.lammps").read_text()
    advice = re.search(r"advised timestep min\(t_c/50, T0/50, T_R/5\) \(physics.md 12.5\): (\S+) s", log)
    assert p["dt"] == p["dt_advised"] == pytest.approx(float(advice.group(1)), rel=1e-5, abs=0)
    assert "exceeds the advised" not in log
