"""Running an engine binary (LAMMPS or LIGGGHTS) under the test fixtures: the MPI environment and the
subprocess call, shared by tests/integration/conftest.py and tests/liggghts/conftest.py."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path


def run_engine(cmd: list[str], workdir: Path, timeout: float) -> tuple[int, str]:
    """Runs cmd in workdir with Open MPI allowed as root and oversubscribed; (exit code, stdout + stderr)."""
    env = dict(
        os.environ,
        OMPI_ALLOW_RUN_AS_ROOT="1",
        OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
        OMPI_MCA_rmaps_base_oversubscribe="1",
    )
    # errors="replace": LIGGGHTS 3.8.0 adds a "tip of the day" to an error message one time in ten from a string
    # it has already freed (error_special.h), i.e. arbitrary bytes after the message itself
    proc = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True, errors="replace", timeout=timeout)
    return proc.returncode, proc.stdout + proc.stderr
