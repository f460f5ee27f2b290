"""Run a LAMMPS input several times and read its timings: shared by the benchmark scripts.

Times are taken from LAMMPS's own "Loop time" line and the "Pair" row of its timing
breakdown, of the last ``run`` in the input; medians over repeats, because the machine is shared.
"""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
LMP = Path(os.environ.get("ADPACK_LMP", REPO / "build" / "lmp"))
PLUGIN = Path(os.environ.get("ADPACK_PLUGIN", REPO / "build" / "adpackplugin.so"))

_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_PAIR = re.compile(r"^Pair\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)


@dataclass
class Timing:
    """Wall time of the last run of one LAMMPS invocation."""

    loop_seconds: float
    pair_seconds: float
    steps: int
    atoms: int
    log: str


def run_lammps(input_file: Path, variables: dict[str, object], np: int = 1) -> Timing:
    """Run ``lmp -in input_file -var k v ...`` in a scratch folder and return its last-run timing."""
    if not LMP.exists() or not PLUGIN.exists():
        raise SystemExit(f"benchmark: {LMP} or {PLUGIN} missing: run scripts/setup.sh first")
    cmd = [str(LMP), "-in", str(input_file), "-screen", "none", "-log", "log.lammps"]
    for key, value in {"plugin": PLUGIN, **variables}.items():
        cmd += ["-var", key, str(value)]
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np)] + cmd
    with tempfile.TemporaryDirectory() as work:
        done = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
        log_path = Path(work) / "log.lammps"
        log = log_path.read_text() if log_path.exists() else ""
    if done.returncode != 0:
        errors = [line for line in (log + done.stdout + done.stderr).splitlines() if "ERROR" in line]
        raise RuntimeError(f"{input_file.name} {variables}: {errors[-1] if errors else done.stderr[-500:]}")
    loop = _LOOP.findall(log)[-1]
    pair = _PAIR.findall(log)[-1]
    return Timing(float(loop[0]), float(pair), int(loop[2]), int(loop[3]), log)


def median_timing(input_file: Path, variables: dict[str, object], repeats: int, np: int = 1) -> Timing:
    """Median (by loop time) of ``repeats`` runs; pair time is the median of the pair column."""
    runs = [run_lammps(input_file, variables, np) for _ in range(repeats)]
    loop = statistics.median(r.loop_seconds for r in runs)
    pair = statistics.median(r.pair_seconds for r in runs)
    return Timing(loop, pair, runs[0].steps, runs[0].atoms, runs[0].log)
