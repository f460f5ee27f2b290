"""The rules the decks must compute as their Python sources do (issue 13 item 5): a deck cannot import Python,
so its copy of a rule is tied here to the source, at several parameter points.

- the adhesion number Ad = w / (2 rho U0^2 R), R = rp / 2: ``variable Ad`` of inputs/deposition.lmp against
  :func:`adpack.formulas.adhesion_number`;
- the time step dt = dt_factor * min(t_c(V), T0, 10 T_R) of inputs/model.lmp (model material, every deck)
  against the oracle of the hard-case tests, :func:`hard_oracle.deck_timestep`, which picks their time steps;
- ``dt_factor auto`` (the deposition deck's default) against :func:`adpack.formulas.auto_dt_factor`.

Each point runs the deck only as far as its params.json (deposition: one step of two particles).
The comparisons are relative only (abs=0): pytest.approx's default abs of 1e-12 would swallow any time step.
"""

from __future__ import annotations

import pytest
from adpack.formulas import adhesion_number, auto_dt_factor
from hard_decks import read_json, run_deck
from hard_oracle import deck_timestep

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


def test_deposition_deck_time_step_factor_is_the_python_rule(deposition_params):
    p = deposition_params
    given = DEPOSITION_POINTS[p["point"]]
    if "dt_factor" in given:
        assert p["dt_rule"] == "given" and p["dt_factor"] == given["dt_factor"]
    else:
        assert p["dt_rule"] == "auto" and p["dt_factor"] == auto_dt_factor(p["stiffness_scale"])


def test_deposition_deck_time_step_is_the_oracles(deposition_params):
    # the stiffest pair: two particles (R = rp / 2, m* = m / 2) at the impact speed U, of the model material
    p = deposition_params
    expected = deck_timestep(
        p["m_p"] / 2, p["R"], p["E_model"], p["nu"], p["w_model"], p["U"], p["rp"], p["rho"], p["dt_factor"]
    )
    assert p["dt"] == pytest.approx(expected, rel=1e-8, abs=0)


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
