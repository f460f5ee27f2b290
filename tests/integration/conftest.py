"""Fixtures for the integration tests: the real LAMMPS (build/lmp) with the real plugin (build/adpackplugin.so).

Both are located relative to this checkout; if they are missing the tests fail (never skip) with a message
saying how to build them.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest
from engine_run import run_engine

REPO = Path(__file__).resolve().parents[2]
# ADPACK_BUILD_DIR: another build folder (scripts/test.sh: build-lammps<version>), relative to the checkout.
BUILD = REPO / os.environ.get("ADPACK_BUILD_DIR", "build")


@dataclass
class LammpsResult:
    returncode: int
    output: str  # screen output (stdout + stderr)
    workdir: Path

    def log(self) -> str:
        path = self.workdir / "log.lammps"
        return path.read_text() if path.exists() else ""


class Lammps:
    """Runs build/lmp on an input string in a directory, serially or under mpirun."""

    def __init__(self, lmp: Path, plugin: Path):
        self.lmp = lmp
        self.plugin = plugin

    def run(
        self,
        script: str,
        workdir: Path,
        np: int = 1,
        check: bool = True,
        variables: dict[str, object] | None = None,
        timeout: float = 600,
    ) -> LammpsResult:
        workdir.mkdir(parents=True, exist_ok=True)
        (workdir / "in.lmp").write_text(script)
        cmd = [str(self.lmp), "-in", "in.lmp", "-var", "plugin", str(self.plugin)]
        for name, value in (variables or {}).items():
            cmd += ["-var", name, str(value)]
        if np > 1:
            mpirun = shutil.which("mpirun")
            if mpirun is None:
                pytest.fail("mpirun not found: install openmpi-bin (scripts/setup.sh does)")
            cmd = [mpirun, "--oversubscribe", "-np", str(np)] + cmd
        returncode, output = run_engine(cmd, workdir, timeout)
        result = LammpsResult(returncode, output, workdir)
        if check and returncode != 0:
            tail = "\n".join(result.output.splitlines()[-40:])
            pytest.fail(f"lmp failed (exit {returncode}) in {workdir}:\n{tail}")
        return result


def pytest_report_header(config):
    """Name the LAMMPS these tests run (scripts/test.sh runs them against more than one version)."""
    lmp = BUILD / "lmp"
    version = "missing"
    if lmp.exists():
        proc = subprocess.run([str(lmp), "-h"], capture_output=True, text=True, timeout=60)
        version = next(
            (
                line.split(" - ", 1)[1].strip()
                for line in proc.stdout.splitlines()
                if line.startswith("Large-scale Atomic/Molecular") and " - " in line
            ),
            "unknown",
        )
    return f"LAMMPS: {version} ({lmp})"


@pytest.fixture(scope="session")
def lammps() -> Lammps:
    lmp = BUILD / "lmp"
    plugin = BUILD / "adpackplugin.so"
    missing = [str(p) for p in (lmp, plugin) if not p.exists()]
    if missing:
        pytest.fail("missing " + ", ".join(missing) + ": run `bash scripts/setup.sh` to build LAMMPS and the plugin")
    return Lammps(lmp.resolve(), plugin.resolve())
