"""``adpack run SCENE --engine liggghts`` end to end through the CLI: the decks of inputs/liggghts/ run in a
run folder laid out as LAMMPS's (command.txt, params.json, screen.txt, run.json), their outcome agrees with the
LAMMPS engine's run of the same scene, and ``adpack analyze`` reads a LIGGGHTS deposition folder.
"""

from __future__ import annotations

import json
import math
import re

import pytest
from adpack import cli
from conftest import BUILD

_E_N = re.compile(r"^adpack collision: e_n = (\S+) at the end", re.MULTILINE)


def _lammps_tools() -> list[str]:
    assert (BUILD / "lmp").exists() and (BUILD / "adpackplugin.so").exists(), "run scripts/setup.sh (LAMMPS)"
    return ["--lmp", str((BUILD / "lmp").resolve()), "--plugin", str((BUILD / "adpackplugin.so").resolve())]


def _run_deposition(liggghts, out, n: int, *options: str) -> int:
    """``adpack run deposition --engine liggghts`` of n spheres at stiffness_scale 0.01 into out; its exit code."""
    argv = ["run", "deposition", "--engine", "liggghts", "--N", str(n), "--stiffness_scale", "0.01", *options,
            "--out", str(out), "--liggghts", str(liggghts.binary)]  # fmt: skip
    return cli.main(argv)


def test_collision_restitution_equals_the_lammps_engines(liggghts, tmp_path, capsys):
    # An adhesive head-on bounce through necking and break (w = 0.03, V = 1 m/s = 6.3 v*), undamped (e = 1):
    # both engines call the same core with the same velocity Verlet, so with LAMMPS's dt and gap the
    # restitution must agree to rounding.
    scene = ["--V", "1", "--e", "1", "--gap", "0.01"]
    assert cli.main(["run", "collision", *scene, "--out", str(tmp_path / "lammps"), *_lammps_tools()]) == 0
    lammps_params = json.loads((tmp_path / "lammps" / "params.json").read_text())
    lammps_result = json.loads((tmp_path / "lammps" / "result.json").read_text())
    assert lammps_result["stuck"] == 0 and 0.9 < lammps_result["e_n"] < 1
    dt = lammps_params["dt"]
    steps = math.ceil(lammps_result["t_end"] / dt) + 200  # past the break: free flight, e_n constant

    out = tmp_path / "liggghts"
    argv = ["run", "collision", "--engine", "liggghts", *scene, "--dt", repr(dt), "--steps", str(steps),
            "--out", str(out), "--liggghts", str(liggghts.binary)]  # fmt: skip
    assert cli.main(argv) == 0
    printed = capsys.readouterr().out
    match = _E_N.search((out / "screen.txt").read_text())
    assert match, "the deck's e_n line is missing from screen.txt"
    assert "adpack collision: e_n" in printed  # repeated as the run's summary
    assert abs(float(match.group(1)) - lammps_result["e_n"]) < 1e-6
    run = json.loads((out / "run.json").read_text())
    assert run["engine"] == "liggghts" and run["returncode"] == 0 and run["final_step"] == steps
    assert "plugin" not in run["command"] and run["command"][0] == str(liggghts.binary)
    for name in ("command.txt", "params.json", "screen.txt", "collision.txt", "log.liggghts"):
        assert (out / name).is_file(), name


def test_tiny_deposition_then_analyze_gives_a_finite_phi(liggghts, tmp_path, capsys):
    # 20 spheres at the reduced stiffness of the LAMMPS deck's auto rule (0.01) and a loose speed criterion:
    # a few seconds. The deck writes params.json, final_atoms.dump and final_contacts.dump, as LAMMPS's.
    out = tmp_path / "deposition"
    assert _run_deposition(liggghts, out, 20, "--settle_speed", "0.5") == 0
    printed = capsys.readouterr().out
    assert "adpack deposition (LIGGGHTS): settled" in printed
    params = json.loads((out / "params.json").read_text())
    assert params["engine"] == "liggghts" and params["N"] == 20 and params["stiffness_scale"] == 0.01
    run = json.loads((out / "run.json").read_text())
    assert run["returncode"] == 0 and run["final_step"] > 0 and run["final_time_s"] > 0
    assert run["particle_steps"] > 0
    assert (out / "final_atoms.dump").is_file() and (out / "final_contacts.dump").is_file()

    assert cli.main(["analyze", str(out), "--bootstrap", "10"]) == 0
    result = json.loads((out / "analysis.json").read_text())
    assert math.isfinite(result["phi_slab"]) and 0 < result["phi_slab"] < 0.74
    assert result["Ad"] == pytest.approx(48.0, rel=1e-9)  # the deck's Ad, from its params.json
    assert result["Z_network_mean"] > 0  # the contact network, from final_contacts.dump


def test_a_deck_error_fails_the_run_though_liggghts_exits_0(liggghts, tmp_path, capsys):
    # The step limit: the deck prints an ERROR line and still writes final_atoms.dump (LIGGGHTS has no quit N).
    # With the worked-example material (E = 1 GPa, theta = 0.01, no rolling damping) the three spheres bounce
    # off the wall and are still moving when the first settling window ends, past the limit of 3000 steps, so
    # the run stops there. (At the calibrated defaults they stick at once and settle in the first window.)
    out = tmp_path / "limit"
    never = ("--E", "1e9", "--theta", "0.01", "--rolling_damping", "0")
    assert _run_deposition(liggghts, out, 3, "--max_steps", "3000", *never) == 1
    err = capsys.readouterr().err
    assert "step limit 3000 reached" in err and "an ERROR line, exit 0" in err
    assert json.loads((out / "run.json").read_text())["returncode"] == 1
