"""SIGINT and SIGTERM to a real ``adpack run`` / ``adpack study`` and the locks of their folders (issue 25 item 5).

Each command starts as a subprocess in its own session (its process group is its own), runs a small deposition
with the real LAMMPS, and gets the signal once LAMMPS runs (its PID is in run.lock and it printed a thermo row).
Asserted: nothing of the process group is left, run.json says status interrupted with the last step, stderr
ends with one line saying so and holds no traceback, the exit code is 128 + the signal. Before: SIGTERM to
``adpack study`` left its runs and their LAMMPS running, and Ctrl-C on ``adpack run`` printed a
KeyboardInterrupt traceback and wrote no run.json. A second command never touches a folder whose run lives
(a lock with the PIDs), and takes over a stale one with a message. About 40 s on 2 cores.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from adpack import cli, study
from adpack.run_lock import RUN_LOCK, STUDY_LOCK, process_alive, read_lock

#: a deposition that runs for tens of seconds (it is stopped after a few)
LONG = ["--N", "300", "--settle_periods", "3000"]


def _adpack(lammps, *argv: str) -> subprocess.Popen:
    command = [sys.executable, "-m", "adpack.cli", *argv, "--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def _wait_for(condition, what: str, process: subprocess.Popen | None = None, timeout: float = 60.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if process is not None and process.poll() is not None:
            raise AssertionError(
                f"the command ended (exit {process.returncode}) before {what}: {process.stderr.read()}"
            )
        if time.monotonic() > deadline:
            raise AssertionError(f"timeout waiting for {what}")
        time.sleep(0.1)


def _lammps_running(folder: Path) -> bool:
    """run.lock names the LAMMPS process and the screen shows a thermo row of the insertion."""
    lock = read_lock(folder, RUN_LOCK)
    screen = folder / "screen.txt"
    return (
        lock is not None
        and any(p["role"] == "lammps" for p in lock.processes)
        and screen.exists()
        and "Step" in screen.read_text()
    )


def _lammps_pids(folder: Path) -> list[int]:
    lock = read_lock(folder, RUN_LOCK)
    assert lock is not None
    return [p["pid"] for p in lock.processes if p["role"] == "lammps"]


def _group_gone(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return True
    return False


def _assert_one_line_and_no_traceback(stderr: str, expected: str) -> str:
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr, stderr
    lines = stderr.strip().splitlines()
    assert sum("interrupted" in line for line in lines) == 1, stderr
    # the other lines are the progress display's
    assert all(line.startswith("adpack run deposition: |") or "elapsed" in line for line in lines[:-1]), stderr
    assert expected in lines[-1], lines[-1]
    return lines[-1]


@pytest.mark.parametrize("signum, np", [(signal.SIGTERM, 1), (signal.SIGINT, 1), (signal.SIGTERM, 2)])
def test_a_signal_stops_adpack_run_and_its_lammps_and_leaves_run_json(lammps, tmp_path, signum, np):
    out = tmp_path / "run"
    process = _adpack(lammps, "run", "deposition", *LONG, "--np", str(np), "--out", str(out))
    _wait_for(lambda: _lammps_running(out), "LAMMPS runs", process)
    children = _lammps_pids(out)
    os.kill(process.pid, signum)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 128 + signum
    _wait_for(lambda: _group_gone(process.pid), "the process group to end", timeout=10)
    assert not any(process_alive(pid) for pid in children)
    record = json.loads((out / "run.json").read_text())
    assert record["status"] == "interrupted" and record["signal"] == signal.Signals(signum).name
    assert record["returncode"] == 128 + signum and record["final_step"] > 0 and record["inserted"] >= 1
    line = _assert_one_line_and_no_traceback(stderr, f"interrupted by {signal.Signals(signum).name}")
    assert f"at step {record['final_step']}" in line and "run.json" in line
    assert not (out / RUN_LOCK).exists()


def test_a_signal_stops_adpack_study_and_every_run_it_started(lammps, tmp_path):
    out = tmp_path / "study"
    process = _adpack(lammps, "study", "--Ad", "48,2.4", "--seeds", "1", "--jobs", "2", "--out", str(out), *LONG)
    folders = [job.folder for job in study.make_jobs(study.build_spec(ad="48,2.4", seeds=1, extra=LONG), out)]
    _wait_for(lambda: all(_lammps_running(folder) for folder in folders), "both runs' LAMMPS", process)
    children = [pid for folder in folders for pid in _lammps_pids(folder)]
    os.kill(process.pid, signal.SIGTERM)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 128 + signal.SIGTERM
    _wait_for(lambda: _group_gone(process.pid), "the process group to end", timeout=10)
    assert not any(process_alive(pid) for pid in children)
    for folder in folders:
        record = json.loads((folder / "run.json").read_text())
        assert record["status"] == "interrupted" and record["final_step"] > 0
        assert not (folder / RUN_LOCK).exists()
    assert "Traceback" not in stderr
    assert stderr.strip().splitlines() == [
        f"adpack study custom: interrupted by SIGTERM: 2 runs stopped (run.json status interrupted), 0 ended, "
        f"0 not started; the same command continues the study in {out}"
    ]
    assert not (out / STUDY_LOCK).exists() and not (out / "study.csv").exists()


def test_a_folder_whose_run_lives_is_left_alone_and_a_stale_one_taken_over(lammps, tmp_path, capsys):
    out = tmp_path / "study"
    argv = ["study", "--Ad", "48", "--seeds", "1", "--out", str(out), "--lmp", str(lammps.lmp), "--plugin",
            str(lammps.plugin), "--N", "30", "--no-figure", "--bootstrap", "0"]  # fmt: skip
    job = study.make_jobs(study.build_spec(ad="48", seeds=1, extra=["--N", "30"]), out)[0]
    # the study's run started by hand (as --plan prints it), a long one
    run_argv = list(job.run_arguments())
    run_argv[run_argv.index("--N") + 1] = "300"
    process = _adpack(lammps, *run_argv, "--settle_periods", "3000")
    _wait_for(lambda: _lammps_running(job.folder), "LAMMPS runs", process)
    [child] = _lammps_pids(job.folder)

    # a rerun of the study while it runs: before, it moved the live folder to failed/ and ran the job beside it
    assert cli.main(argv) == 1
    assert f"left alone: {job.folder} is still being run (PID {process.pid}, {child}, run.lock)" in (
        capsys.readouterr().out
    )
    assert not (out / "failed").exists()

    # adpack run killed outright (no chance to clean up): its LAMMPS ends at its next line of output (SIGPIPE);
    # until then the lock names a live process. Then the lock is stale: the rerun takes the folder over, says so,
    # and runs the job
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    _wait_for(lambda: not process_alive(child), "LAMMPS to end", timeout=30)
    assert (job.folder / RUN_LOCK).exists()
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert f"{job.folder / RUN_LOCK}: stale lock (PID {process.pid}, {child} no longer running)" in text
    assert f"moved unfinished {job.folder} aside" in text
    assert json.loads((job.folder / "run.json").read_text())["status"] == "ok"
