"""``adpack run --resume``: a deposition stopped mid-run and continued from its newest checkpoint ends where the
uninterrupted run of the same command ends (issue 25 item 6).

The deposition is small (40 spheres, 10 rp box, H = 2 L, short settle windows; the study test's scene) with a
checkpoint at the deck's run boundaries every 2000 steps. One copy runs through; another is stopped once it has
a checkpoint of the insertion phase (SIGKILL to its whole process group: no run.json, a stale lock) or of the
settling phase (SIGTERM: run.json 'interrupted'), and ``adpack run --resume`` continues it. Asserted: the same
end step, the same particles, positions and velocities equal to 1e-12 r_p and 1e-12 m/s (measured: equal to the
bit, on 1 rank: the checkpoints sit where the next run starts with a setup anyway, written without init), and the
continued run's params.resumed.json equals the first part's params.json. About 15 s.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from adpack import cli
from adpack.readers import read_last_atom_frame
from adpack.runner import newest_checkpoint

SMALL = ["--N", "40", "--L_rp", "10", "--H_L", "2", "--settle_periods", "100", "--e", "0.3", "--settle_speed", "0.2",
         "--restart_every", "2000"]  # fmt: skip


def _tools(lammps) -> list[str]:
    return ["--lmp", str(lammps.lmp), "--plugin", str(lammps.plugin)]


@pytest.fixture(scope="module")
def uninterrupted(lammps, tmp_path_factory):
    out = tmp_path_factory.mktemp("resume") / "uninterrupted"
    assert cli.main(["run", "deposition", *SMALL, "--out", str(out), *_tools(lammps)]) == 0
    return out


@pytest.mark.parametrize("phase, signum", [("insertion", signal.SIGKILL), ("settling", signal.SIGTERM)])
def test_a_continued_deposition_ends_where_the_uninterrupted_one_ends(lammps, uninterrupted, tmp_path, capsys,
                                                                       phase, signum):  # fmt: skip
    out = tmp_path / "stopped"
    command = [sys.executable, "-m", "adpack.cli", "run", "deposition", *SMALL, "--out", str(out), *_tools(lammps)]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    deadline = time.monotonic() + 60
    while (checkpoint := newest_checkpoint(out)) is None or checkpoint.phase != phase:
        assert process.poll() is None, f"the run ended before a {phase} checkpoint"
        assert time.monotonic() < deadline, f"no {phase} checkpoint within 60 s"
        time.sleep(0.02)
    if signum == signal.SIGKILL:
        os.killpg(process.pid, signal.SIGKILL)  # adpack run and LAMMPS, nothing cleans up
    else:
        os.kill(process.pid, signum)
    process.communicate(timeout=60)
    assert not (out / "final_atoms.dump").exists(), "stopped too late: the run had finished"
    first_screen = (out / "screen.txt").read_text()

    assert cli.main(["run", "--resume", str(out)]) == 0
    captured = capsys.readouterr()
    print(captured.out.splitlines()[0])

    reference = read_last_atom_frame(uninterrupted / "final_atoms.dump").sorted_by_id()
    continued = read_last_atom_frame(out / "final_atoms.dump").sorted_by_id()
    assert continued.timestep == reference.timestep
    assert np.array_equal(continued.ids, reference.ids)
    moved = np.abs(continued.positions - reference.positions).max() / reference.radii.min()
    sped = np.abs(continued.velocities - reference.velocities).max()
    record = json.loads((out / "run.json").read_text())
    print(f"{phase}: continued from step {record['resumed_from']['step']}; positions differ by {moved:.3g} r_p, "
          f"velocities by {sped:.3g} m/s")  # fmt: skip
    assert moved <= 1e-12 and sped <= 1e-12

    assert record["status"] == "ok" and record["resumed_from"]["phase"] == phase
    assert [earlier["status"] for earlier in record["earlier"]] == ([] if signum == signal.SIGKILL else ["interrupted"])
    assert (out / "screen.txt").read_text() == first_screen  # the first part's output is kept
    assert (out / "screen.resume-1.txt").is_file() and (out / "log.resume-1.lammps").is_file()
    assert json.loads((out / "params.resumed.json").read_text()) == json.loads((out / "params.json").read_text())
