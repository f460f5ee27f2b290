"""From the command line to the runs: the study a command describes (:func:`build_spec`), the checks before
anything runs (:func:`check_bounds`, :func:`check_tools`), and the pending runs as printed ``adpack run``
commands (``--plan``) or as a job array for a cluster scheduler (``--plan slurm``).

``--plan slurm``: each pending run becomes one line of ``plan/jobs.txt`` (its ``adpack run`` command with
``--np K``) and one task of the Slurm array script ``plan/study.slurm``, which runs line
``$SLURM_ARRAY_TASK_ID`` of that file on K MPI ranks. Afterwards the same ``adpack study`` command with
``--out`` analyses and summarises the runs.

How many ranks a run gets, K, follows from its size: a deposition splits its plane between the ranks
(``processors * * 1``), and the measured cost (docs/performance.md, "Deposition cost against N") shows the
split paying once each rank holds at least :data:`SPHERES_PER_RANK` spheres; below that, more ranks mostly
add communication and a cluster is better used by more runs side by side. ``--ranks K`` fixes K.
"""

from __future__ import annotations

import math
import shlex
import shutil
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path

from .. import scene_bounds, scenes
from ..deck_numbers import HostUnavailable
from ..engine import LAMMPS, EngineError, deck_variables, engine_named, validate
from ..runner import RunError, parse_scene_parameters
from .layout import SCENE, Case, Job, StudyError, StudySpec
from .presets import PRESETS, ad_label, case_from_ad, triple_label


def _parse_positive(option: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise StudyError(f"{option} {text}: must be a number") from None
    if not (math.isfinite(value) and value > 0):
        raise StudyError(f"{option} {text}: must be > 0")
    return value


def parse_ad_list(text: str) -> list[float]:
    """``"48,2.4"`` -> ``[48.0, 2.4]``; every value finite and > 0, none twice."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise StudyError(f"--Ad {text!r}: expected a comma-separated list of adhesion numbers, e.g. 48,9.6,4.8")
    values = [_parse_positive("--Ad", item) for item in items]
    for i, value in enumerate(values):
        if value in values[:i]:
            raise StudyError(f"--Ad {value:g} given twice")
    return values


def parse_case(text: str) -> tuple[float, float, float]:
    """``"1e-6,0.5,0.03"`` -> (rp, U0, w), SI, each > 0."""
    items = [item.strip() for item in text.split(",")]
    if len(items) != 3 or not all(items):
        raise StudyError(f"--case {text!r}: expected rp,U0,w (three numbers, SI), e.g. --case 1e-6,0.5,0.03")
    rp, U0, w = (_parse_positive(f"--case {text!r}:", item) for item in items)
    return rp, U0, w


def build_spec(
    *,
    preset: str | None = None,
    ad: str | None = None,
    case: Sequence[str] | None = None,
    seeds: int = 3,
    extra: Sequence[str] = (),
    engine: str = LAMMPS.name,
) -> StudySpec:
    """Check the command-line input and return the study it describes.

    Exactly one source of cases: ``preset``, ``ad`` (a comma-separated Ad list, U0 derived with the runs'
    rp, w, rho) or ``case`` (repeatable ``rp,U0,w``).  ``extra`` holds the pass-through ``--NAME VALUE`` deck
    parameters, validated against ``engine``'s deposition deck.

    Raises
    ------
    StudyError
        Naming the offending option or value.
    """
    given = [name for name, value in (("--preset", preset), ("--Ad", ad), ("--case", case)) if value]
    if not given:
        raise StudyError(
            f"no cases: give --preset NAME, --Ad A1,A2,... or --case rp,U0,w (presets: {', '.join(PRESETS)})"
        )
    if len(given) > 1:
        raise StudyError(
            f"give one source of cases, not {' and '.join(given)} (--preset, --Ad and --case exclude each other)"
        )
    if seeds < 1:
        raise StudyError(f"--seeds {seeds}: must be >= 1")
    try:
        engine = engine_named(engine).name
        params = parse_scene_parameters(list(extra))
        validate(SCENE, params, engine)
    except (RunError, scenes.ParameterError, EngineError) as exc:
        raise StudyError(str(exc)) from None
    if "seed" in params:
        raise StudyError("--seed is set by adpack study for every run (use --seeds K for the number of seeds)")
    if "U0" in params:
        raise StudyError(f"--U0 {params['U0']}: the injection speed is set by each case (--Ad, --case or --preset)")
    defaults = deck_variables(SCENE, engine)
    rho = float(params.get("rho", defaults["rho"]))
    if preset:
        if preset not in PRESETS:
            raise StudyError(f"unknown preset '{preset}' (known presets: {', '.join(PRESETS)})")
        chosen = PRESETS[preset]
        fixed = dict(chosen.params)
        for name in ("rp", "w", "rho", *fixed):
            if name in params:
                what = f"{name} = {fixed[name]}" if name in fixed else "rp, U0 and w of each case, for rho = 2500"
                raise StudyError(
                    f"--{name} {params[name]}: preset {preset} fixes {what}; use --case or --Ad for other values"
                )
        return StudySpec(preset, chosen.cases, seeds, {**params, **fixed}, engine)
    if ad:
        rp = float(params.pop("rp", defaults["rp"]))
        w = float(params.pop("w", defaults["w"]))
        cases = []
        for value in parse_ad_list(ad):
            try:
                cases.append(case_from_ad(ad_label(value), value, rp, w, rho))
            except scenes.ParameterError as exc:
                raise StudyError(str(exc)) from None
        return StudySpec("custom", tuple(cases), seeds, params, engine)
    for name in ("rp", "w"):
        if name in params:
            raise StudyError(f"--{name} {params[name]}: each --case sets rp, U0 and w")
    triples = [parse_case(text) for text in case or ()]
    cases = []
    for rp, U0, w in triples:
        label = triple_label(rp, U0, w)
        if any(c.label == label for c in cases):
            raise StudyError(f"--case {rp:g},{U0:g},{w:g} given twice")
        cases.append(Case(label, rp, U0, w))
    return StudySpec("custom", tuple(cases), seeds, params, engine)


# --- checks before running ----------------------------------------------------------------------------------------


def job_spheres(job: Job) -> int:
    """N of a job's deposition (its own value, else the deck's default)."""
    return int(job.assignments.get("N", deck_variables(SCENE)["N"]))


def check_bounds(jobs: Iterable[Job]) -> None:
    """Raise :class:`StudyError` for the first job whose values the scene cannot run (:mod:`adpack.scene_bounds`;
    a study overrides no bound: run such a case alone with ``adpack run --force``)."""
    for job in jobs:
        try:
            scene_bounds.check(SCENE, job.assignments, job.assignments)
        except scene_bounds.BoundError as exc:
            hint = " (a study overrides no bound: adpack run --force runs one case alone)" if exc.forceable else ""
            raise StudyError(f"case {job.case.label} (seed {job.seed}): {exc}{hint}") from None
        except HostUnavailable as exc:
            raise StudyError(str(exc)) from None


def check_tools(lmp: Path | None, plugin: Path | None, engine: str = LAMMPS.name, liggghts: Path | None = None) -> None:
    """Raise :class:`StudyError` unless the engine's program (and LAMMPS's plugin) exist (as ``adpack run`` would
    look them up)."""
    if engine == LAMMPS.name:
        missing, how = LAMMPS.missing(lmp, plugin), "run `bash scripts/setup.sh` (or pass --lmp/--plugin)"
    else:
        missing = engine_named(engine).missing(liggghts)
        how = "run `bash scripts/setup_liggghts.sh` (or pass --liggghts)"
    for what, path in missing:
        raise StudyError(f"{what} not found at {path}: {how}")


# --- printed plans and the Slurm job array ------------------------------------------------------------------------


def adpack_executable() -> str:
    """The ``adpack`` command for printed plans: the one next to this Python if installed there, else on PATH."""
    local = Path(sys.executable).parent / "adpack"
    if local.is_file():
        return str(local.absolute())
    found = shutil.which("adpack")
    return str(Path(found).absolute()) if found else "adpack"


def tool_arguments(lmp: Path | None, plugin: Path | None, liggghts: Path | None = None) -> list[str]:
    """``--lmp``, ``--plugin``, ``--liggghts`` with the absolute paths given (the ones that are not None)."""
    argv: list[str] = []
    for option, path in (("--lmp", lmp), ("--plugin", plugin), ("--liggghts", liggghts)):
        if path is not None:
            argv += [option, str(Path(path).absolute())]
    return argv


def plan_argument_lists(
    jobs: Iterable[Job], lmp: Path | None = None, plugin: Path | None = None, liggghts: Path | None = None
) -> list[list[str]]:
    """The ``adpack run deposition ... --out FOLDER`` command of each job, program first."""
    program = adpack_executable()
    return [[program, *job.run_arguments(), *tool_arguments(lmp, plugin, liggghts)] for job in jobs]


def plan_commands(
    jobs: Iterable[Job], lmp: Path | None = None, plugin: Path | None = None, liggghts: Path | None = None
) -> list[str]:
    """One shell-quoted ``adpack run deposition ... --out FOLDER`` line per job."""
    return [shlex.join(argv) for argv in plan_argument_lists(jobs, lmp, plugin, liggghts)]


#: spheres per MPI rank down to which splitting a deposition's plane pays: 2000 per rank ran at 0.94
#: parallel efficiency (N = 4000 on 2 ranks, 1.89x), 500 per rank at 0.59 (docs/performance.md, "Deposition
#: cost against N")
SPHERES_PER_RANK = 2000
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
