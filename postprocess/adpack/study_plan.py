"""A study's pending runs as a job array for a cluster scheduler (``adpack study --plan slurm``).

Each pending run becomes one line of ``plan/jobs.txt`` (its ``adpack run`` command with ``--np K``) and one
task of the Slurm array script ``plan/study.slurm``, which runs line ``$SLURM_ARRAY_TASK_ID`` of that file on
K MPI ranks. Afterwards the same ``adpack study`` command with ``--out`` analyses and summarises the runs.

How many ranks a run gets, K, follows from its size: a deposition splits its plane between the ranks
(``processors * * 1``), and the measured cost (docs/performance.md, "Deposition cost against N") shows the
split paying once each rank holds at least :data:`SPHERES_PER_RANK` spheres; below that, more ranks mostly
add communication and a cluster is better used by more runs side by side. ``--ranks K`` fixes K.
"""

from __future__ import annotations

import math
import shlex
from collections.abc import Iterable
from pathlib import Path

#: spheres per MPI rank from which splitting a deposition's plane pays (docs/performance.md)
SPHERES_PER_RANK = 16000
#: the array script's default wall-time limit per run [hours]
DEFAULT_HOURS = 24


def ranks_for(n_spheres: int, most: int = 64) -> int:
    """K for a deposition of ``n_spheres``: one rank per :data:`SPHERES_PER_RANK` spheres, 1 to ``most``."""
    return max(1, min(most, math.floor(n_spheres / SPHERES_PER_RANK)))


def array_script(n_tasks: int, ranks: int, folder: Path, hours: int = DEFAULT_HOURS) -> str:
    """The text of a Slurm job-array script that runs line $SLURM_ARRAY_TASK_ID of ``folder/jobs.txt``."""
    jobs = shlex.quote(str(folder / "jobs.txt"))
    return f"""#!/bin/bash
# adpack study: {n_tasks} deposition runs as a Slurm job array, {ranks} MPI rank(s) each (adpack study --plan slurm).
# Submit from the checkout:  sbatch {shlex.quote(str(folder / "study.slurm"))}
# Each task runs one line of jobs.txt; rerunning the study command with --out afterwards summarises the runs.
#SBATCH --job-name=adpack-study
#SBATCH --array=1-{n_tasks}
#SBATCH --ntasks={ranks}
#SBATCH --cpus-per-task=1
#SBATCH --time={hours}:00:00
#SBATCH --output={shlex.quote(str(folder / "slurm-%A_%a.out"))}
set -euo pipefail
line=$(sed -n "${{SLURM_ARRAY_TASK_ID}}p" {jobs})
[ -n "$line" ] || {{ echo "no line ${{SLURM_ARRAY_TASK_ID}} in {jobs}" >&2; exit 2; }}
eval "$line"
"""


def write_slurm_plan(commands: Iterable[list[str]], n_spheres: Iterable[int], folder: Path,
                     ranks: int | None = None, hours: int = DEFAULT_HOURS) -> tuple[Path, int]:  # fmt: skip
    """Write ``folder/jobs.txt`` (each command with ``--np K`` added) and ``folder/study.slurm``.

    Parameters
    ----------
    commands : iterable of list of str
        The ``adpack run ...`` argument lists of the pending runs (program first).
    n_spheres : iterable of int
        N of each run, for K (:func:`ranks_for`) unless ``ranks`` is given.
    folder : Path
        Where the two files go (created).
    ranks : int, optional
        K for every run.
    hours : int
        Wall-time limit of each task.

    Returns
    -------
    (Path, int)
        The script and the K of the array (the largest any run asks for: one array has one task size).
    """
    commands, sizes = list(commands), list(n_spheres)
    if not commands:
        raise ValueError("no pending runs: nothing to plan")
    k = ranks if ranks is not None else max(ranks_for(n) for n in sizes)
    if k < 1:
        raise ValueError(f"--ranks {k}: must be >= 1")
    folder.mkdir(parents=True, exist_ok=True)
    lines = [shlex.join([*command, "--np", str(k)]) for command in commands]
    (folder / "jobs.txt").write_text("\n".join(lines) + "\n")
    script = folder / "study.slurm"
    script.write_text(array_script(len(lines), k, folder, hours))
    script.chmod(0o755)
    return script, k
