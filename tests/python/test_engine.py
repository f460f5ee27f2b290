"""The Engine record: LAMMPS's program, plugin, decks and command line; ``--engine`` for the engines to come."""

from __future__ import annotations

from pathlib import Path

import pytest
from adpack import cli, scenes
from adpack.engine import LAMMPS, EngineError, engine_named


def test_lammps_is_the_default_engine_and_finds_its_tools_like_adpack_run(monkeypatch, tmp_path):
    assert engine_named("lammps") is LAMMPS
    monkeypatch.delenv("ADPACK_LMP", raising=False)
    assert LAMMPS.executable() == scenes.REPO_ROOT / "build" / "lmp"
    monkeypatch.setenv("ADPACK_LMP", str(tmp_path / "lmp"))
    assert LAMMPS.executable() == tmp_path / "lmp" and LAMMPS.executable(Path("x")) == Path("x")
    monkeypatch.setenv("ADPACK_PLUGIN", str(tmp_path / "p.so"))
    (tmp_path / "p.so").write_text("")
    assert LAMMPS.missing() == [("LAMMPS (lmp)", tmp_path / "lmp")]


def test_the_command_runs_the_scenes_deck_with_every_assignment():
    command = LAMMPS.command("pulloff", {"w": "0.05", "r1": "2e-6"}, Path("/x/lmp"), Path("/x/p.so"), 1)
    assert command[:3] == ["/x/lmp", "-in", str(scenes.inputs_dir() / "pulloff.lmp")]
    assert command[3:] == ["-var", "inputs", str(scenes.inputs_dir()), "-var", "plugin", "/x/p.so",
                           "-var", "w", "0.05", "-var", "r1", "2e-6"]  # fmt: skip


def test_unknown_scene_is_a_parameter_error():
    with pytest.raises(scenes.ParameterError, match="unknown scene 'heap'"):
        LAMMPS.deck("heap")


@pytest.mark.parametrize("name, message", [("liggghts", "not built yet"), ("yade", "unknown engine")])
def test_other_engines_stop_with_a_clear_message(capsys, tmp_path, name, message):
    with pytest.raises(EngineError, match=message):
        engine_named(name)
    assert cli.main(["run", "collision", "--engine", name, "--out", str(tmp_path / "r"), "--dry-run"]) == 2
    assert message in capsys.readouterr().err and not (tmp_path / "r").exists()
