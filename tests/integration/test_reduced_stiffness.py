"""Reduced-stiffness adhesive DEM through LAMMPS (docs/reduced_stiffness.md): ``stiffness_scale`` λ in the
decks lowers E by λ and rescales w, μ, θ and c_t so that the two-sphere quantities that shape a packing
keep their physical values. Each is measured scaled against unscaled, within 1 %:

- the deck arithmetic itself (params.json keeps the physical material and adds the model's);
- the head-on impact: restitution just above the critical sticking velocity (where e_n(V) is steepest, so a
  shifted V_cr would show at once) and sticking just below it, at e = 0.7;
- the energy of separating a contact from equilibrium (pull-off deck, 1.5426 F_C δ_C (9.2));
- the sliding, rolling and twisting limits of a pair at its equilibrium overlap, and the rolling and
  twisting springs (kept physical: they are slow modes and cost no time step);
- the deck's time scales equal the pair style's own report for the model material.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from adpack import cli
from scene import (
    EQUILIBRIUM_OVERLAP_RATIO,
    MU,
    RADIUS,
    THETA,
    WORK_OF_ADHESION,
    YOUNG,
    equal_spheres,
    held_pairs_script,
    material_words,
    read_dump_local_frames,
)

LAMBDAS = (0.01, 0.001)


def scaled(lam: float) -> dict[str, float]:
    """The model material of docs/reduced_stiffness.md."""
    s = lam**0.4
    return {"E": YOUNG * lam, "w": WORK_OF_ADHESION * s, "mu": MU / s, "twist_limit": 3 * math.pi / 16 * lam**0.2}


def run_deck(lammps, capsys, scene: str, out, *params: str) -> dict:
    code = cli.main(
        ["run", scene, "--out", str(out), "--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin), *params]
    )
    captured = capsys.readouterr()
    assert code == 0, captured.err
    return json.loads((out / "params.json").read_text())


def test_deck_keeps_the_physical_material_and_scales_the_model(lammps, tmp_path, capsys):
    physical = run_deck(lammps, capsys, "collision", tmp_path / "l1", "--V", "0.6")
    reduced = run_deck(lammps, capsys, "collision", tmp_path / "l001", "--V", "0.6", "--stiffness_scale", "0.01")
    want = scaled(0.01)
    assert (reduced["E"], reduced["w"], reduced["mu"], reduced["theta"]) == (1e9, 0.03, 0.3, 0.01)
    for key in ("E", "w", "mu", "twist_limit"):
        assert reduced[f"{key}_model"] == pytest.approx(want[key], rel=1e-9), key
    assert physical["E_model"] == physical["E"] and physical["w_model"] == physical["w"]
    # v* kept, t* and the time step stretched by lambda^(-2/5) (t_c decides at both)
    assert reduced["v_star"] == pytest.approx(physical["v_star"], rel=1e-9)
    assert reduced["t_star"] / physical["t_star"] == pytest.approx(0.01**-0.4, rel=1e-9)
    assert reduced["dt"] / physical["dt"] == pytest.approx(0.01**-0.4, rel=1e-9)
    assert reduced["F_C"] / physical["F_C"] == pytest.approx(0.01**0.4, rel=1e-9)
    # the deck's copy of the scaling rule agrees with the pair style's (core) one: the pair style reports
    # the characteristic times of the material it runs, and it does not warn about the deck's dt
    log = (tmp_path / "l001" / "log.lammps").read_text()
    reported = {
        key: float(re.search(pattern + r"\s*([0-9.eE+-]+) s", log).group(1))
        for key, pattern in (
            ("t_hertz", r"Hertz contact time at impact speed [0-9.]+ m/s \(types 1 1\):"),
            ("T_jkr", r"JKR oscillation period 6\.313 t\* \(types 1 1\):"),
            ("T_rayleigh", r"Rayleigh time \(type 1\):"),
        )
    }
    for key, value in reported.items():
        assert value == pytest.approx(reduced[key], rel=1e-5), key
    assert "WARNING" not in log


@pytest.mark.parametrize("lam", LAMBDAS)
def test_head_on_impact_outcome_is_kept(lammps, tmp_path, capsys, lam):
    """V_cr = 3.3628 v* = 0.530 m/s at e = 0.7 (physics.md §9.3): stick at 0.5, and at 0.6 m/s
    (V/v* = 3.81) the restitution e_n is steep in V, so it pins V_cr. dt_factor 0.002: at the decks' 0.02 a
    contact forms up to V dt = 0.2 delta_C past delta = 0, and that phase (which differs between the two
    materials) moves e_n by ~2 % this close to V_cr."""
    outcomes = {}
    for name, factor in (("physical", 1.0), ("reduced", lam)):
        for V in ("0.5", "0.6"):
            out = tmp_path / f"{name}-{V}"
            run_deck(
                lammps,
                capsys,
                "collision",
                out,
                "--V",
                V,
                "--e",
                "0.7",
                "--stiffness_scale",
                repr(factor),
                "--dt_factor",
                "0.002",
            )
            outcomes[name, V] = json.loads((out / "result.json").read_text())
    assert outcomes["physical", "0.5"]["stuck"] == 1 and outcomes["reduced", "0.5"]["stuck"] == 1
    e_phys, e_red = outcomes["physical", "0.6"]["e_n"], outcomes["reduced", "0.6"]["e_n"]
    assert 0.05 < e_phys < 0.5  # just above V_cr: a weak rebound
    assert e_red == pytest.approx(e_phys, rel=1e-2)


@pytest.mark.parametrize("lam", LAMBDAS)
def test_separation_energy_is_kept(lammps, tmp_path, capsys, lam):
    works = {}
    for name, factor in (("physical", 1.0), ("reduced", lam)):
        out = tmp_path / name
        params = run_deck(lammps, capsys, "pulloff", out, "--stiffness_scale", repr(factor))
        curve = np.loadtxt(out / "pulloff.txt")
        alive = curve[:, 4] > 0
        delta, force = curve[alive, 1], curve[alive, 2]
        works[name] = np.trapezoid(force, delta)  # work of the pulling agent: (-F_N) d(-delta)
        # (9.2): from equilibrium to the break at -delta_C, 1.542585 F_C delta_C (to the sampling)
        assert works[name] / (params["F_C"] * params["delta_C"]) == pytest.approx(1.542585, rel=1e-2)
    assert works["reduced"] == pytest.approx(works["physical"], rel=1e-2)


def test_sliding_rolling_and_twisting_limits_and_springs_are_kept(lammps, tmp_path):
    """Three pairs at their own equilibrium overlap (as in test_limits.py: prescribed kinematics, no
    integrator), dragged, rolled and twisted past their limits, with the physical material in pair_coeff
    and `stiffness_scale` in pair_style: the clamped |F_S|, |M_R|, |M_t| of lambda = 0.01 equal the
    physical ones, and so do the elastic rolling and twisting torques before the limit (the springs the
    reduced model keeps physical; e = 1, no damping, same dt, so equal times mean equal angles)."""
    series = {}
    for name, lam in (("physical", 1.0), ("reduced", 0.01)):
        m = scaled(lam)
        s = equal_spheres(w=m["w"], E=m["E"])  # the model material's delta_C sets the equilibrium gap
        gap = 2 * RADIUS - EQUILIBRIUM_OVERLAP_RATIO * s.delta_C
        dt, steps, every = 1e-10, 4000, 100
        pair_lines = f"pair_style jkr/marshall stiffness_scale {lam!r}\npair_coeff * * {material_words(e=1.0)}"
        script = held_pairs_script(gap, pair_lines, dt, steps, every, drag_speed=1.0)
        lammps.run(script, tmp_path / name)
        frames = read_dump_local_frames(tmp_path / name / "contacts.dump")

        def values(atom: int, column: int, frames=frames) -> np.ndarray:
            out = []
            for _, rows in frames:
                match = rows[(rows[:, 0] == atom) | (rows[:, 1] == atom)]
                assert len(match) == 1
                out.append(float(match[0, column]))
            return np.array(out)

        series[name] = {"sliding": values(1, 3), "rolling": values(3, 4), "twisting": values(5, 5)}
        # each ends at its equilibrium limit: 2 mu F_C, 4 F_C theta R (9.9), in the model's F_C and mu
        assert series[name]["sliding"][-1] == pytest.approx(2 * m["mu"] * s.F_C, rel=1e-3)
        assert series[name]["rolling"][-1] == pytest.approx(4 * s.F_C / lam**0.4 * THETA * s.R, rel=1e-3)
    phys, red = series["physical"], series["reduced"]
    for effect in ("sliding", "rolling", "twisting"):
        assert red[effect][-1] == pytest.approx(phys[effect][-1], rel=1e-2), f"{effect} limit"
    # elastic range: the first sample (1e-8 s) is below half the limit for rolling and twisting, and the
    # reduced model's torque equals the physical one there
    for effect in ("rolling", "twisting"):
        assert phys[effect][1] < 0.5 * phys[effect][-1], effect
        assert red[effect][1] == pytest.approx(phys[effect][1], rel=1e-2), f"{effect} spring"


@pytest.mark.parametrize("Ad, expected", [(48.0, 0.01), (1.0, 1.0)])
def test_deposition_auto_scale_follows_the_sticking_speed(lammps, tmp_path, capsys, Ad, expected):
    """stiffness_scale auto (the deposition default): 0.01 where the impact speed U is at most the physical
    critical sticking speed, V_cr = 3.3628 v* at e = 0.7 (physics.md 9.3; v* is the same in the model), else
    1. Ad = 48: U = 0.505 m/s < V_cr = 0.530 m/s; Ad = 1: U = 3.50 m/s. Only the set-up is run."""
    out = tmp_path / "run"
    tools = ["--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]
    code = cli.main(["run", "deposition", "--out", str(out), *tools, "--N", "3", "--Ad", repr(Ad), "--max_steps", "10"])
    capsys.readouterr()
    assert code == 3  # the step limit, by design: params.json is what is tested
    p = json.loads((out / "params.json").read_text())
    assert p["stiffness_rule"] == "auto" and p["stiffness_scale"] == expected
    assert (p["U"] <= 3.3628 * p["v_star"]) == (expected < 1)
    assert p["E_model"] == pytest.approx(expected * p["E"], rel=1e-12)


def test_impact_similarity_keeps_a_bouncing_oblique_impact(lammps, tmp_path, capsys):
    """An oblique, spinning impact that bounces (V = 2 m/s, about 4 V_cr, b = 0.5, omega1z = 2e5 rad/s) through
    the collision deck: with ``stiffness_similarity impact`` at lambda = 0.1 its tangential rebound and spins
    are the physical ones to a few % of V (the geometry of the 2.5 times longer contact), with the default
    ``quasistatic`` they are not (its limits act for the longer contact) (docs/reduced_stiffness.md,
    "Impacts that bounce"; the core's twin is ReducedStiffness.ImpactSimilarity... in tests/core)."""
    common = ["--V", "2.0", "--b", "0.5", "--omega1z", "2e5", "--e", "0.7", "--dt_factor", "0.005"]
    results = {}
    for name, extra in (
        ("physical", ["--stiffness_scale", "1"]),
        ("impact", ["--stiffness_scale", "0.1", "--stiffness_similarity", "impact"]),
        ("quasistatic", ["--stiffness_scale", "0.1", "--stiffness_similarity", "quasistatic"]),
    ):
        out = tmp_path / name
        params = run_deck(lammps, capsys, "collision", out, *common, *extra)
        results[name] = json.loads((out / "result.json").read_text())
        results[name]["mu_model"] = params["mu_model"]
    phys = results["physical"]
    assert phys["stuck"] == 0 and phys["e_n"] > 0.05
    assert results["impact"]["mu_model"] == pytest.approx(MU) and results["quasistatic"]["mu_model"] > MU

    def error(name: str) -> float:
        got = results[name]
        spin = max(abs(a - b) for a, b in zip(got["omega1_final"] + got["omega2_final"],
                                              phys["omega1_final"] + phys["omega2_final"]))  # fmt: skip
        return max(abs(got["vt_final"] - phys["vt_final"]) / 2.0, spin * RADIUS / 2.0)

    assert results["impact"]["e_n"] == pytest.approx(phys["e_n"], rel=0.06)
    assert error("impact") < 0.03
    assert error("quasistatic") > 2.0 * error("impact")
