"""The Engine records: LAMMPS's and LIGGGHTS's programs, plugin, decks, parameters and command lines."""

from __future__ import annotations

import math
import shlex
from pathlib import Path

import pytest
from adpack import cli, engine, scenes
from adpack.engine import LAMMPS, LIGGGHTS, EngineError, engine_named


def test_lammps_is_the_default_engine_and_finds_its_tools_like_adpack_run(monkeypatch, tmp_path):
    assert engine_named("lammps") is LAMMPS
    monkeypatch.delenv("ADPACK_LMP", raising=False)
    assert LAMMPS.executable() == engine.REPO_ROOT / "build" / "lmp"
    monkeypatch.setenv("ADPACK_LMP", str(tmp_path / "lmp"))
    assert LAMMPS.executable() == tmp_path / "lmp" and LAMMPS.executable(Path("x")) == Path("x")
    monkeypatch.setenv("ADPACK_PLUGIN", str(tmp_path / "p.so"))
    (tmp_path / "p.so").write_text("")
    assert LAMMPS.missing() == [("LAMMPS (lmp)", tmp_path / "lmp")]


def test_the_command_runs_the_scenes_deck_with_every_assignment():
    command = LAMMPS.command("pulloff", {"w": "0.05", "r1": "2e-6"}, Path("/x/lmp"), Path("/x/p.so"), 1)
    assert command[:3] == ["/x/lmp", "-in", str(engine.inputs_dir() / "pulloff.lmp")]
    assert command[3:] == ["-var", "inputs", str(engine.inputs_dir()), "-var", "plugin", "/x/p.so",
                           "-var", "w", "0.05", "-var", "r1", "2e-6"]  # fmt: skip


def test_unknown_scene_is_a_parameter_error():
    with pytest.raises(scenes.ParameterError, match="unknown scene 'heap'"):
        LAMMPS.deck("heap")


def test_an_unknown_engine_stops_with_a_clear_message(capsys, tmp_path):
    with pytest.raises(EngineError, match="unknown engine"):
        engine_named("yade")
    assert cli.main(["run", "collision", "--engine", "yade", "--out", str(tmp_path / "r"), "--dry-run"]) == 2
    assert "unknown engine" in capsys.readouterr().err and not (tmp_path / "r").exists()


# --- LIGGGHTS: the law compiled in, its own decks and parameters --------------------------------------------


def test_liggghts_finds_its_program_and_has_no_plugin(monkeypatch, tmp_path):
    assert engine_named("liggghts") is LIGGGHTS
    monkeypatch.delenv("ADPACK_LIGGGHTS", raising=False)
    assert LIGGGHTS.executable() == engine.REPO_ROOT / "build" / "liggghts"
    monkeypatch.setenv("ADPACK_LIGGGHTS", str(tmp_path / "liggghts"))
    assert LIGGGHTS.plugin() is None and not LIGGGHTS.has_plugin
    assert LIGGGHTS.missing() == [("LIGGGHTS (liggghts)", tmp_path / "liggghts")]  # no plugin looked for
    (tmp_path / "liggghts").write_text("")
    assert LIGGGHTS.missing() == []
    with pytest.raises(EngineError, match="compiled in"):
        LIGGGHTS.plugin(Path("p.so"))


def test_the_liggghts_command_runs_its_deck_without_a_plugin(monkeypatch):
    folder = engine.inputs_dir() / "liggghts"
    command = LIGGGHTS.command("collision", {"V": "0.3", "e": "0.5"}, Path("/x/liggghts"), None, 1)
    assert command == ["/x/liggghts", "-in", str(folder / "collision.liggghts"), "-var", "inputs", str(folder),
                       "-var", "V", "0.3", "-var", "e", "0.5"]  # fmt: skip
    monkeypatch.setattr("shutil.which", lambda name: "/usr/bin/mpirun")
    command = LIGGGHTS.command("deposition", {"N": "20"}, Path("/x/liggghts"), None, 2)
    assert command[:3] == ["/usr/bin/mpirun", "-np", "2"] and "plugin" not in command
    assert command[command.index("-in") + 1] == str(folder / "deposition.liggghts")


def test_both_engines_cover_the_same_scenes_and_name_themselves_for_another():
    assert set(LIGGGHTS.decks) == set(LAMMPS.decks) == {"deposition", "collision", "pulloff"}
    for scene in LIGGGHTS.decks:
        assert LIGGGHTS.deck(scene).is_file()
    with pytest.raises(scenes.ParameterError, match="unknown scene 'heap' for --engine liggghts") as error:
        LIGGGHTS.deck("heap")
    assert "deposition, collision, pulloff" in str(error.value)


def test_liggghts_parameters_are_its_decks_and_materials_variables():
    deposition = engine.deck_variables("deposition", LIGGGHTS)
    assert {"N", "rp", "rho", "U0", "g", "seed", "insertion", "E", "w", "theta"} <= set(deposition)
    # the LAMMPS deck's settings: auto reduced stiffness and time step, the calibrated material, the network rule
    assert deposition["stiffness_scale"] == deposition["dt_factor"] == "-1"
    assert (deposition["E"], deposition["theta"], deposition["rolling_damping"]) == ("3e8", "0.1", "1")
    assert deposition["settle_network"] == "3" and deposition["flux_side_rp"] == "20"
    lammps = engine.deck_variables("deposition", LAMMPS)
    shared = ("N", "rp", "rho", "U0", "g", "L_rp", "H_L", "insert_clearance", "flux_side_rp", "insert_interval",
              "settle_periods", "settle_speed", "settle_disp", "settle_quantile", "settle_network",
              "settle_mobilisation", "max_steps", "stiffness_scale", "dt_factor", "E", "nu", "e", "mu", "w", "theta",
              "rolling_damping", "adhesion", "damping", "sliding", "rolling", "twisting", "break", "twist_limit",
              "skin_factor")  # fmt: skip
    assert {name: deposition[name] for name in shared} == {name: lammps[name] for name in shared}
    collision = engine.deck_variables("collision", "liggghts")
    assert {"r", "V", "b", "dt", "steps", "E", "nu", "e", "mu", "w", "theta"} <= set(collision)
    assert "inputs" not in collision  # set by the runner
    assert engine.deck_variable_notes("collision", LIGGGHTS)["E"].startswith("Young")  # from materials.liggghts


@pytest.mark.parametrize(
    "argv, message",
    [
        (["collision", "--r1", "2e-6"], "unknown parameter --r1 for scene collision with --engine liggghts"),
        (["deposition", "--size_dist", "lognormal"], "unknown parameter --size_dist for scene deposition"),
        (["deposition", "--stiffness_scale", "2"], "--stiffness_scale 2: must be in (0, 1]"),
        (["deposition", "--seed", "12345"], "--seed 12345: must be a prime"),
        (["deposition", "--seed", "7"], "--seed 7: must be >= 10001"),
        (["deposition", "--insertion", "pour"], "--insertion pour: must be one of create, rate"),
        (["deposition", "--N", "0"], "--N 0: must be >= 1"),
        (["pulloff", "--v_pull", "0"], "--v_pull 0: must be > 0"),
        (["collision", "--e", "0"], "--e 0: must be in (0, 1]"),
        (["collision", "--plugin", "x.so"], "compiled in"),
        (["collision", "--lmp", "x/lmp"], "--lmp is LAMMPS (lmp)'s executable; with --engine liggghts use --liggghts"),
    ],
)
def test_liggghts_refuses_what_its_decks_do_not_have(capsys, tmp_path, argv, message):
    out = tmp_path / "r"
    assert cli.main(["run", *argv, "--engine", "liggghts", "--out", str(out), "--dry-run"]) == 2
    assert message in capsys.readouterr().err and not out.exists()


def test_liggghts_dry_run_maps_the_options_onto_its_deck(capsys, tmp_path, monkeypatch):
    (tmp_path / "liggghts").write_text("")
    monkeypatch.setenv("ADPACK_LIGGGHTS", str(tmp_path / "liggghts"))
    argv = ["run", "deposition", "--engine", "liggghts", "--N", "50", "--Ad", "10", "--seed", "10007",
            "--damping", "off", "--stiffness_scale", "auto", "--out", str(tmp_path / "r"), "--dry-run"]  # fmt: skip
    assert cli.main(argv) == 0
    command = shlex.split(capsys.readouterr().out.splitlines()[0])
    assigned = dict(zip(command[7::3], command[8::3]))
    assert command[0] == str(tmp_path / "liggghts") and command[4:6] == ["inputs", str(LIGGGHTS.deck_folder())]
    assert assigned["N"] == "50" and assigned["seed"] == "10007" and assigned["damping"] == "off"
    assert assigned["stiffness_scale"] == "-1"  # auto, as the LAMMPS deck spells it
    # U0 from Ad with the deck's w, rho, rp (0.03, 2500, 1e-6): U0 = sqrt(0.03 / (2 * 2500 * 10 * 5e-7))
    assert float(assigned["U0"]) == pytest.approx(math.sqrt(0.03 / (2 * 2500 * 10 * 5e-7)), rel=1e-10)
    assert "plugin" not in assigned and not (tmp_path / "r").exists()
    # --fidelity physical on a deck without stiffness_scale sets nothing
    argv = ["run", "collision", "--engine", "liggghts", "--fidelity", "physical", "--out", str(tmp_path / "c"),
            "--dry-run"]  # fmt: skip
    assert cli.main(argv) == 0 and "stiffness_scale" not in capsys.readouterr().out


def test_the_liggghts_parser_reads_its_thermo_rows_and_the_decks_count_and_step():
    progress = LIGGGHTS.output_parser()
    lines = [
        "adpack deposition (LIGGGHTS): N = 20, rp = 1e-6 m, L = 2e-05 m",
        "adpack deposition (LIGGGHTS): dt = 2e-09 s, one particle every 856 steps",
        "    Step    Atoms           vmax ",
        "       0        1            0.5 ",
        "     856        2     0.50012569 ",
        "ERROR: adpack deposition (LIGGGHTS): step limit 3000 reached before the packing settled",
    ]
    rows = [progress.feed(line) for line in lines]
    assert rows == [False, False, False, True, True, False]
    assert progress.step == 856 and progress.sim_time == pytest.approx(856 * 2e-9) and progress.inserted == 2
    assert progress.particle_steps == pytest.approx(1.5 * 856) and len(progress.errors) == 1
    assert "2/20 inserted" in progress.summary("deposition")
