"""``adpack run --resume RUN_DIR`` without LAMMPS: which folder it continues from which checkpoint, and the folders
it refuses (each with a message naming the folder and why, exit 2, nothing started). The continued run's result
against an uninterrupted one is tests/integration/test_resume.py."""

from __future__ import annotations

import json
import os
import shlex
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from adpack import cli
from adpack.run_lock import RUN_LOCK, process_start_time
from adpack.runner import newest_checkpoint


def _state(step: int, phase: str) -> str:
    return f"# adpack deposition checkpoint\nvariable resume_step equal {step}\nvariable resume_phase string {phase}\n"


def interrupted_run(folder: Path, deck: str = "deposition.lmp", checkpoints=((4123, "insertion"), (8246, "settling"))):
    """A run folder as an interrupted ``adpack run deposition --restart_every N`` leaves it."""
    folder.mkdir(parents=True)
    command = ["/opt/lmp", "-in", f"/opt/inputs/{deck}", "-var", "inputs", "/opt/inputs", "-var", "plugin", "/opt/p.so",
               "-var", "N", "40", "-var", "restart_every", "2000"]  # fmt: skip
    (folder / "command.txt").write_text(f"# cd {folder}\n{shlex.join(command)}\n")
    for slot, (step, phase) in zip("ab", checkpoints):
        (folder / f"restart.{slot}").write_bytes(b"restart")
        (folder / f"restart.{slot}.state").write_text(_state(step, phase))
    record = {"scene": "deposition", "assignments": {"N": "40", "restart_every": "2000"}, "returncode": 143,
              "status": "interrupted", "np": 1}  # fmt: skip
    (folder / "run.json").write_text(json.dumps(record))
    return command


def resume_cli(*argv: str) -> int:
    return cli.main(["run", *argv])


def test_the_newest_complete_checkpoint_is_chosen(tmp_path):
    folder = tmp_path / "run"
    interrupted_run(folder, checkpoints=((12369, "insertion"), (8246, "insertion")))
    chosen = newest_checkpoint(folder)
    assert (chosen.name, chosen.step, chosen.phase) == ("restart.a", 12369, "insertion")
    # a .state without its restart file (the rename of the restart file is the first of the two) does not count
    (folder / "restart.a").unlink()
    assert newest_checkpoint(folder).name == "restart.b"


def test_resume_continues_with_the_recorded_command_the_checkpoint_and_its_own_log(tmp_path, capsys):
    folder = tmp_path / "run"
    command = interrupted_run(folder)
    assert resume_cli("--resume", str(folder), "--dry-run") == 0
    printed = shlex.split(capsys.readouterr().out.splitlines()[0])
    assert printed == [*command, "-var", "resume", "b", "-log", "log.resume-1.lammps"]
    (folder / "screen.resume-1.txt").write_text("an earlier continuation\n")
    assert resume_cli("--resume", str(folder), "--dry-run") == 0
    assert shlex.split(capsys.readouterr().out.splitlines()[0])[-1] == "log.resume-2.lammps"
    assert not (folder / RUN_LOCK).exists()


def _lock(folder: Path, pid: int) -> None:
    entry = {"pid": pid, "start_time": process_start_time(pid), "role": "lammps"}
    (folder / RUN_LOCK).write_text(json.dumps({"host": socket.gethostname(), "processes": [entry]}))


@pytest.mark.parametrize(
    "breakage, message",
    [
        ("finished", "the run has finished (run.json status ok): nothing to continue"),
        ("no checkpoint", "no checkpoint (restart.a/b with its .state): the run was started without --restart_every"),
        ("collision", "only a deposition continues from a checkpoint (this run's deck: /opt/inputs/collision.lmp)"),
        ("no command", "not an adpack run folder (no command.txt)"),
        ("alive", "is in use by a live run (PID {pid}"),
        ("parameters", "continues the run as it was started: not with --N 50"),
        ("missing", "no such run folder"),
    ],
)
def test_a_folder_that_cannot_be_continued_is_refused(tmp_path, capsys, breakage, message):
    folder = tmp_path / "run"
    interrupted_run(folder, deck="collision.lmp" if breakage == "collision" else "deposition.lmp")
    argv = ["--resume", str(folder)]
    if breakage == "finished":
        (folder / "run.json").write_text(json.dumps({"returncode": 0, "status": "ok"}))
    elif breakage == "no checkpoint":
        for path in folder.glob("restart.*"):
            path.unlink()
    elif breakage == "no command":
        (folder / "command.txt").unlink()
    elif breakage == "alive":
        _lock(folder, os.getpid())
    elif breakage == "parameters":
        argv += ["--N", "50"]
    elif breakage == "missing":
        argv = ["--resume", str(tmp_path / "elsewhere")]
    before = sorted(p.name for p in folder.iterdir())
    assert resume_cli(*argv) == 2
    assert message.format(pid=os.getpid()) in capsys.readouterr().err
    assert sorted(p.name for p in folder.iterdir()) == before


def test_a_stale_lock_is_taken_over_with_a_message(tmp_path, capsys):
    folder = tmp_path / "run"
    interrupted_run(folder)
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    _lock(folder, dead.pid)
    assert resume_cli("--resume", str(folder), "--dry-run") == 0
    assert f"{folder / RUN_LOCK}: stale lock (PID {dead.pid} no longer running): taking the folder over" in (
        capsys.readouterr().err
    )
    assert not (folder / RUN_LOCK).exists()
