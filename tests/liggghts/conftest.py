"""Fixtures for the LIGGGHTS tests: LIGGGHTS 3.8.0 with adpack's jkr/marshall models (build/liggghts).

The session builds it first through scripts/setup_liggghts.sh (cached: a no-op when nothing changed, an
incremental rebuild when a model header changed), so these tests never skip for a missing binary: they
fail with the setup's message. The oracles and helpers of the LAMMPS tests (tests/integration) are reused.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "integration"))
from engine_run import run_engine  # noqa: E402 (found through the path above)

BUILD = REPO / os.environ.get("ADPACK_BUILD_DIR", "build")


@dataclass
class LiggghtsResult:
    returncode: int
    output: str
    workdir: Path


class Liggghts:
    """Runs build/liggghts on an input string in a directory, serially or under mpirun."""

    def __init__(self, binary: Path):
        self.binary = binary

    def run(self, script: str, workdir: Path, np: int = 1, check: bool = True, timeout: float = 900) -> LiggghtsResult:
        workdir.mkdir(parents=True, exist_ok=True)
        (workdir / "in.liggghts").write_text(script)
        cmd = [str(self.binary), "-in", "in.liggghts", "-echo", "none"]
        if np > 1:
            cmd = [shutil.which("mpirun") or "mpirun", "--oversubscribe", "-np", str(np)] + cmd
        returncode, output = run_engine(cmd, workdir, timeout)
        result = LiggghtsResult(returncode, output, workdir)
        if check and (returncode != 0 or "ERROR" in result.output):
            tail = "\n".join(result.output.splitlines()[-40:])
            pytest.fail(f"liggghts failed (exit {returncode}) in {workdir}:\n{tail}")
        return result


@pytest.fixture(scope="session")
def liggghts() -> Liggghts:
    args = ["bash", str(REPO / "scripts" / "setup_liggghts.sh")]
    if "ADPACK_BUILD_DIR" in os.environ:
        args += ["--build-dir", os.environ["ADPACK_BUILD_DIR"]]
    proc = subprocess.run(args, cwd=REPO, capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.fail("scripts/setup_liggghts.sh failed:\n" + proc.stdout[-3000:] + proc.stderr[-3000:])
    binary = BUILD / "liggghts"
    if not binary.exists():
        pytest.fail(f"{binary} is missing after scripts/setup_liggghts.sh")
    return Liggghts(binary.resolve())
