"""Values ``adpack run`` accepts either run or are refused before anything runs (issue 25 item 6).

Each case of the issue failed inside LAMMPS with a message naming none of the values (or ran for ever); here each
must stop with exit 2, a message naming the parameter, its value and the bound, and nothing on disk. The bounds
follow from the scene's own numbers (adpack.deck_numbers; tests/integration/test_deck_numbers.py ties them to
the decks) and must not refuse a run the project makes: every preset case at N = 20, 300 and 1000 passes.
"""

from __future__ import annotations

import math

import pytest
from adpack import cli, scene_bounds, study
from adpack.deck_numbers import scene_numbers


def run_cli(*argv: str) -> int:
    return cli.main(["run", *argv])


@pytest.mark.parametrize(
    "argv, message",
    [
        # 250x the advice (the pair style's warning stayed in screen.txt; LAMMPS said only "Lost atoms")
        (
            ["deposition", "--N", "20", "--dt_factor", "5"],
            "--dt_factor 5: the time step 1.892e-06 s is 250 times the advised min(t_c/50, T0/50, T_R/5) of "
            "physics.md 12.5, more than the 10 times adpack run allows",
        ),
        # "Integer ... out of range (fix_deposit.cpp:65)"
        (
            ["deposition", "--E", "1e30"],
            "--E 1e30: fix deposit's insertion interval M_insert would be 2.9233e+13 steps (time step 1.368e-19 s), "
            "more than a LAMMPS command takes (2147483647, a 32-bit int)",
        ),
        # "Invalid run command N value"
        (
            ["deposition", "--N", "100000000"],
            "--N 100000000: 100000000 spheres of radius 1e-06 m over the 2e-05 m x 2e-05 m plane pile up to 1.414 m "
            "even at the densest packing (0.7405), more than the 7.9e-05 m below the injection plane",
        ),
        # "Lost atoms" after an ETA of 6 195 945 h
        (
            ["deposition", "--U0", "1e30"],
            "--U0 1e30: at the impact speed 1.01e+30 m/s two spheres would overlap by 1.792e+16 m",
        ),
        # "If command boolean is comparing string to number"
        (["collision", "--omega1z", "nan"], "--omega1z nan: must be a finite number"),
        (["collision", "--omega2x", "-inf"], "--omega2x -inf: must be a finite number"),
        (["deposition", "--seed", "3000000000"], "--seed 3000000000: more than LAMMPS takes for a command's integer"),
        (
            ["collision", "--V", "1e5"],
            "--V 1e5: at the impact speed 1e+05 m/s two spheres would overlap by",
        ),
        (
            ["collision", "--gap", "1e8"],
            "--gap 1e8: the approach (run N) would be 1.07746e+12 steps (time step 7.425e-10 s)",
        ),
        (["pulloff", "--v_pull", "1e-20"], "--v_pull 1e-20: a pull step (run N) would be"),
        (["deposition", "--Ad", "1e-30"], "--U0 3.46410161514e+15 (from --Ad 1e-30): at the impact speed"),
    ],
)
def test_values_that_fail_inside_lammps_are_refused_naming_them(argv, message, capsys, tmp_path):
    out = tmp_path / "run"
    assert run_cli(*argv, "--out", str(out), "--dry-run") == 2
    err = capsys.readouterr().err
    assert message in err
    assert not out.exists()


def test_the_refusal_factor_of_the_time_step_is_10_times_the_advice(capsys, tmp_path):
    # dt_factor 0.2 is 10x the rule's 0.02: allowed; 0.21 is 10.5x: refused, naming the largest allowed factor
    assert run_cli("deposition", "--dt_factor", "0.2", "--dry-run", "--out", str(tmp_path / "a")) == 0
    assert run_cli("deposition", "--dt_factor", "0.21", "--dry-run", "--out", str(tmp_path / "b")) == 2
    err = capsys.readouterr().err
    assert "is 10.5 times the advised" in err and "use dt_factor <= 0.2;" in err
    assert scene_bounds.ADVICE_LIMIT == 10.0


def test_force_runs_beyond_a_soft_bound_and_says_so(capsys, tmp_path):
    argv = ("deposition", "--N", "20", "--dt_factor", "5", "--force", "--dry-run", "--out", str(tmp_path / "run"))
    assert run_cli(*argv) == 0
    captured = capsys.readouterr()
    assert "--force: running beyond a bound: --dt_factor 5: the time step 1.892e-06 s is 250 times" in captured.err
    assert "-var dt_factor 5" in captured.out
    # a hard bound is never overridden
    assert run_cli("deposition", "--E", "1e30", "--force", "--dry-run", "--out", str(tmp_path / "run")) == 2
    assert "M_insert would be" in capsys.readouterr().err


@pytest.mark.parametrize("preset", sorted(study.PRESETS))
@pytest.mark.parametrize("N", ["20", "300", "1000"])
def test_every_preset_case_passes_the_bounds(preset, N):
    for case in study.PRESETS[preset].cases:
        assignments = {**dict(study.PRESETS[preset].params), **case.assignments(), "N": N}
        bounds = scene_bounds.check("deposition", assignments, assignments)
        assert bounds.overridden == ()
        numbers = bounds.numbers
        assert numbers.model.advice_ratio in (1.0, 2.5)  # dt_factor auto: 0.02 reduced, 0.05 physical
        # small strain: below 0.1 r, except in the seed's own grid, whose 10 m/s impacts of 1 um spheres reach
        # 0.113 r at the calibrated E = 0.3 GPa (the seed ran them; its E is not known)
        limit = 0.12 if preset == "grid" else 0.1
        assert numbers.model.hertz_overlap(numbers.R_eff, numbers.m_eff, numbers.impact_speed) < limit * numbers.r_min


@pytest.mark.parametrize("scene", ["deposition", "collision", "pulloff"])
def test_the_defaults_pass_the_bounds(scene):
    assert scene_bounds.check(scene, {}, {}).overridden == ()


def test_the_bound_on_the_spheres_in_the_box_is_the_densest_packing():
    # L = 20 rp, H = 80 rp: N (4/3) pi rp^3 <= 0.7405 (20 rp)^2 (79 rp) at N <= 5586.1
    limit = scene_bounds.DENSEST_PACKING * 20**2 * 79 / (4 / 3 * math.pi)
    assert 5586 < limit < 5587
    scene_bounds.check("deposition", {"N": "5586"}, {"N": "5586"})
    with pytest.raises(scene_bounds.BoundError, match="--N 5587: 5587 spheres of radius 1e-06 m"):
        scene_bounds.check("deposition", {"N": "5587"}, {"N": "5587"})


def test_the_deposition_numbers_follow_the_decks_rules():
    # the default deposition: Ad = 48, U = 0.505 m/s below V_cr: stiffness_scale auto 0.01, dt_factor auto 0.02;
    # one particle every insert_clearance 2 rp / U0 = 4 us at L = flux_side_rp = 20 rp
    numbers = scene_numbers("deposition", {})
    assert numbers.model.stiffness_scale == 0.01 and numbers.model.dt_factor == 0.02
    assert numbers.values["dt_insert"] == pytest.approx(4e-6, rel=numbers.model.dt / 4e-6)
    assert numbers.commands["M_insert"] == round(4e-6 / numbers.model.dt)
    assert (
        numbers.commands["window_steps"]
        == 10 * numbers.commands["check_steps"]
        == 200 * numbers.commands["sample_steps"]
    )
    # a plane 4 times larger takes 4 times as many particles per time (constant flux): a quarter of the interval
    wide = scene_numbers("deposition", {"L_rp": "40"})
    assert wide.commands["M_insert"] == round(1e-6 / numbers.model.dt)
