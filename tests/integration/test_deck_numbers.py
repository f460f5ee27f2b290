"""adpack.deck_numbers (the Python copy of the decks' arithmetic that adpack run's bounds use) against the numbers
the decks themselves write into params.json, at parameter points that take every branch of the rules: stiffness
auto reduced and physical, dt_factor auto and given, g auto and given, constant flux and a given interval, a
hold in JKR periods and (w = 0) in Hertz times, another restitution's V_cr. Each deposition runs 1 step
(max_steps 1: params.json is written before the first run; the deck then stops at its step limit, exit 3).
Also: a run forced beyond the time-step bound echoes the pair style's WARNING (issue 25 item 6)."""

from __future__ import annotations

import json

import pytest
from adpack import cli
from adpack.deck_numbers import scene_numbers

DEPOSITION_POINTS = [
    {},  # Ad = 48: stiffness auto 0.01, dt_factor auto 0.02, g auto
    {"U0": "3.5", "N": "7"},  # Ad = 1: the physical material, dt_factor 0.05
    {
        "stiffness_scale": "0.1",
        "dt_factor": "0.03",
        "g": "20",
        "L_rp": "30",
        "insert_interval": "2e-6",
        "settle_periods": "500",
        "thermo_every": "777",
    },  # fmt: skip
    {"w": "0", "U0": "1"},  # no adhesion: stiffness 1, the hold in Hertz times
    {"rp": "5e-6", "E": "1e9", "e": "0.93", "rho": "1000"},  # another V_cr interpolation segment
    {"adhesion": "off", "flux_side_rp": "10", "insert_clearance": "0.5"},
]

MODEL_KEYS = ("stiffness_scale", "dt_factor", "E_eff", "F_C", "delta_C", "v_star", "t_hertz", "T_jkr",
              "T_rayleigh", "dt")  # fmt: skip


def _run(capsys, lammps, scene, out, params):
    argv = ["run", scene, "--out", str(out), "--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]
    for name, value in params.items():
        argv += [f"--{name}", value]
    code = cli.main(argv)
    captured = capsys.readouterr()
    return code, captured, json.loads((out / "params.json").read_text())


def _compare_model(numbers, written):
    for key in MODEL_KEYS:
        mine = getattr(numbers.model, key)
        theirs = written[key]
        if key == "T_jkr" and theirs > 1e299:
            assert mine > 1e299
            continue
        assert mine == pytest.approx(theirs, rel=1e-9, abs=0), key


@pytest.mark.parametrize(
    "point", DEPOSITION_POINTS, ids=lambda p: ",".join(f"{k}={v}" for k, v in p.items()) or "defaults"
)
def test_deposition_numbers_equal_the_decks(lammps, tmp_path, capsys, point):
    params = {"N": "3", **point, "max_steps": "1"}
    code, captured, written = _run(capsys, lammps, "deposition", tmp_path / "run", params)
    assert code == 3, captured.err  # the step limit of 1 step, after params.json
    numbers = scene_numbers("deposition", params)
    _compare_model(numbers, written)
    for key in ("M_insert", "sample_steps", "check_steps", "window_steps", "max_steps_auto", "thermo_steps",
                "chunk", "step_limit"):  # fmt: skip
        value = numbers.commands[key] if key in numbers.commands else numbers.values[key]
        assert value == written[key], key
    for key in ("dt_insert", "t_fall", "t_settle", "g", "U", "L", "H"):
        assert numbers.values[key] == pytest.approx(written[key], rel=1e-9, abs=0), key


@pytest.mark.parametrize("point", [{}, {"r2": "3e-6", "b": "0.4", "omega1z": "1e5", "V": "2", "w": "0.1"}])
def test_collision_numbers_equal_the_decks(lammps, tmp_path, capsys, point):
    code, captured, written = _run(capsys, lammps, "collision", tmp_path / "run", point)
    assert code == 0, captured.err
    numbers = scene_numbers("collision", point)
    _compare_model(numbers, written)
    assert numbers.values["t_max"] == pytest.approx(written["t_max"], rel=1e-9, abs=0)


def test_pulloff_numbers_equal_the_decks(lammps, tmp_path, capsys):
    point = {"r2": "2e-6", "pull_ratio": "2e-3"}
    code, captured, written = _run(capsys, lammps, "pulloff", tmp_path / "run", point)
    assert code == 0, captured.err
    numbers = scene_numbers("pulloff", point)
    _compare_model(numbers, written)
    assert numbers.total_steps == written["n_steps"]


def test_a_forced_run_beyond_the_advice_echoes_the_pair_styles_warning(lammps, tmp_path, capsys):
    # before: only "Lost atoms: original 20 current 12"; the warning stayed in screen.txt
    params = {"N": "20", "dt_factor": "5"}
    argv = ["run", "deposition", "--out", str(tmp_path / "run"), "--lmp", str(lammps.lmp), "--plugin",
            str(lammps.plugin), "--N", "20", "--dt_factor", "5", "--force"]  # fmt: skip
    code = cli.main(argv)
    captured = capsys.readouterr()
    assert code != 0 and "Lost atoms" in captured.err
    dt = scene_numbers("deposition", params).model.dt
    assert f"WARNING: jkr/marshall: timestep {dt:g} s exceeds the advised min(t_c/50, T0/50, T_R/5)" in captured.out
    assert f"use timestep <= {dt / 250:g}" in captured.out
