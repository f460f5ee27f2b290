"""The study folder: what a study is (:class:`StudySpec` of :class:`Case`), its runs (:class:`Job`) and where
they live, ``DIR/runs/<case label>/seed-<seed>/``, each an ordinary ``adpack run deposition`` folder; the files
of ``DIR`` (``study.json``, the tables, the figures); the state of a run folder and moving an unfinished one
aside into ``DIR/failed/``.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import asdict, dataclass, field
from pathlib import Path

from .. import __version__, formulas, scenes
from ..engine import LAMMPS, deck_variables
from ..report import ANALYSIS_FILE
from ..run_lock import RUN_LOCK, read_lock
from ..runner import timestamped_folder

SCENE = "deposition"
STUDY_FILE = "study.json"
RUNS_CSV = "study_runs.csv"
CASES_CSV = "study.csv"
FIGURE_FILE = "study_phi_Z_vs_Ad.png"
COLLAPSE_CSV = "study_collapse.csv"
COLLAPSE_FIGURE = "study_collapse.png"
SCATTER_CSV = "study_fit_scatter.csv"
GRID_FIGURE = "study_grid.png"
COLLECT_FILE = "collected.json"

#: per-run quantities taken from analysis.json (CSV columns, and averaged per case)
QUANTITIES = ("phi_slab", "Z_geometric_mean", "Z_network_mean", "fn_theta", "fn_beta", "ft_theta", "ft_beta")
#: per-case columns: quantity name -> column stem (``<stem>_mean``, ``<stem>_sem``)
CASE_STEMS = {
    "phi_slab": "phi",
    "Z_geometric_mean": "Z_geometric",
    "Z_network_mean": "Z_network",
    "fn_theta": "fn_theta",
    "fn_beta": "fn_beta",
    "ft_theta": "ft_theta",
    "ft_beta": "ft_beta",
}

#: deck variables a study sets itself for every run
STUDY_VARIABLES = ("seed", "rp", "U0", "w")


class StudyError(Exception):
    """Bad study input or a conflicting study folder; the message names the offending option or folder."""


# --- cases and the study specification -------------------------------------------------------------------------


@dataclass(frozen=True)
class Case:
    """One point of a study: the particle radius, injection speed and work of adhesion (SI).

    Attributes
    ----------
    label : str
        Folder-safe name, unique within the study (``runs/<label>/``).
    rp : float
        Particle radius [m].
    U0 : float
        Injection speed [m/s].
    w : float
        Work of adhesion [J/m²].
    """

    label: str
    rp: float
    U0: float
    w: float

    def adhesion_number(self, rho: float) -> float:
        """Ad = w / (2 rho U0² R), R = rp / 2, with particle density ``rho`` [kg/m³]."""
        return formulas.adhesion_number(self.w, rho, self.U0, self.rp)

    def assignments(self) -> dict[str, str]:
        """The deck variables this case sets (text as passed to LAMMPS)."""
        return {"rp": _number_text(self.rp), "U0": _number_text(self.U0), "w": _number_text(self.w)}


def _number_text(value: float) -> str:
    return f"{value:.12g}"


@dataclass(frozen=True)
class StudySpec:
    """Everything that defines a study (and is compared with an existing ``study.json``).

    Attributes
    ----------
    name : str
        Preset name, or ``custom``.
    cases : tuple of Case
    seeds : int
        Seeds per case.
    params : dict
        Pass-through deck variables (plus a preset's fixed ones), the same for every run.
    engine : str
        The DEM program of the runs (``adpack run --engine``): ``lammps`` or ``liggghts``.
    """

    name: str
    cases: tuple[Case, ...]
    seeds: int
    params: dict[str, str] = field(default_factory=dict)
    engine: str = LAMMPS.name

    def seed(self, case_index: int, k: int) -> int:
        """Seed of run ``k`` of case ``case_index`` (see :func:`seed_for`; LIGGGHTS: :func:`liggghts_seed` of it)."""
        seed = seed_for(case_index, k)
        return seed if self.engine == LAMMPS.name else liggghts_seed(seed)

    def rho(self) -> float:
        """Particle density of the runs (pass-through or the deck default)."""
        return float(self.params.get("rho", deck_variables(SCENE, self.engine)["rho"]))

    def N(self) -> int:
        """Number of particles of the runs (pass-through or the deck default)."""
        return int(self.params.get("N", deck_variables(SCENE, self.engine)["N"]))

    def identity(self) -> dict:
        """The comparable part of ``study.json`` (a LAMMPS study's is what it was before engines were chosen)."""
        engine = {} if self.engine == LAMMPS.name else {"engine": self.engine}
        return {
            "scene": SCENE,
            **engine,
            "cases": [asdict(c) for c in self.cases],
            "seeds": self.seeds,
            "params": dict(sorted(self.params.items())),
        }

    def description(self) -> dict:
        """The content of ``study.json``."""
        rho = self.rho()
        return {
            "adpack_version": __version__,
            "name": self.name,
            **self.identity(),
            "case_details": [
                {**asdict(c), "Ad": c.adhesion_number(rho), "seeds": [self.seed(i, k) for k in range(self.seeds)]}
                for i, c in enumerate(self.cases)
            ],
            "seed_rule": "seed = 1000 + 7919 k + 104729 i (case index i, run k, both from 0)",
            "layout": "runs/<label>/seed-<seed>/ (adpack run folders); failed/ holds unfinished folders moved aside",
        }


def seed_for(case_index: int, k: int) -> int:
    """Deterministic seed of run ``k`` (0-based) of case ``case_index`` (0-based): 1000 + 7919 k + 104729 i (≥ 1)."""
    if case_index < 0 or k < 0:
        raise ValueError(f"seed_for: indices must be >= 0, got case {case_index}, run {k}")
    return 1000 + 7919 * k + 104729 * case_index


def liggghts_seed(seed: int) -> int:
    """The LIGGGHTS deck's seed for a study seed: the first prime above 10000 + seed (LIGGGHTS's random seeds are
    primes > 10000; distinct study seeds give distinct primes)."""
    n = 10001 + seed
    while not scenes.is_prime(n):
        n += 1
    return n


# --- jobs and their run folders -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Job:
    """One run of a study: a case, its seed, its run folder and every deck variable passed to it."""

    case: Case
    case_index: int
    k: int
    seed: int
    folder: Path
    assignments: dict[str, str] = field(hash=False)
    engine: str = LAMMPS.name

    @property
    def name(self) -> str:
        """``<label>-seed-<seed>`` (progress lines, the failed/ folder)."""
        return f"{self.case.label}-seed-{self.seed}"

    def run_arguments(self) -> list[str]:
        """The ``adpack run`` arguments after the program name: ``run deposition --out FOLDER --NAME VALUE ...``."""
        argv = ["run", SCENE, "--out", str(self.folder)]
        if self.engine != LAMMPS.name:
            argv += ["--engine", self.engine]
        for name, value in self.assignments.items():
            argv += [f"--{name}", value]
        return argv


def make_jobs(spec: StudySpec, out: Path) -> list[Job]:
    """Every (case, seed) job of ``spec`` with its run folder under ``out/runs`` (absolute), case by case."""
    root = Path(out).absolute() / "runs"
    jobs = []
    for i, case in enumerate(spec.cases):
        for k in range(spec.seeds):
            seed = spec.seed(i, k)
            assignments = {**spec.params, **case.assignments(), "seed": str(seed)}
            jobs.append(Job(case, i, k, seed, root / case.label / f"seed-{seed}", assignments, spec.engine))
    return jobs


def read_json(path: Path) -> dict | None:
    """The JSON object in ``path``; None if it is missing, unreadable or not an object."""
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def folder_state(job: Job) -> str:
    """State of a job's run folder.

    Returns
    -------
    str
        ``"absent"`` (no folder), ``"running"`` (its run.lock names a live process: never touched),
        ``"done"`` (run.json returncode 0 and analysis.json), ``"finished"`` (returncode 0, not analysed),
        ``"unfinished"`` (anything else: no run.json, a non-zero returncode, or a run.json whose assignments are
        not this job's).
    """
    if not job.folder.exists():
        return "absent"
    lock = read_lock(job.folder, RUN_LOCK)
    if lock is not None and lock.live_pids():
        return "running"
    run = read_json(job.folder / "run.json")
    if run is None or run.get("returncode") != 0:
        return "unfinished"
    recorded = run.get("assignments")
    if isinstance(recorded, dict) and {k: str(v) for k, v in recorded.items()} != job.assignments:
        return "unfinished"
    return "done" if (job.folder / ANALYSIS_FILE).is_file() else "finished"


def move_aside(folder: Path, failed_dir: Path, name: str) -> Path:
    """Move ``folder`` to ``failed_dir/<name>-<n>`` (first free n ≥ 1) and return the new path."""
    failed_dir.mkdir(parents=True, exist_ok=True)
    n = 1
    while (failed_dir / f"{name}-{n}").exists():
        n += 1
    target = failed_dir / f"{name}-{n}"
    shutil.move(str(folder), str(target))
    return target


def check_study_folder(out: Path, spec: StudySpec, force: bool) -> None:
    """Refuse ``out`` if its study.json describes another study (unless ``force``)."""
    existing = read_json(out / STUDY_FILE) if (out / STUDY_FILE).exists() else None
    if (out / STUDY_FILE).exists() and existing is None:
        if not force:
            raise StudyError(f"{out / STUDY_FILE} is unreadable: not a study folder? (--force overwrites it)")
        return
    if existing is None or force:
        return
    theirs = {key: existing.get(key) for key in spec.identity()}
    mine = json.loads(json.dumps(spec.identity()))
    differences = [key for key in mine if theirs.get(key) != mine[key]]
    if existing.get("engine", LAMMPS.name) != spec.engine and "engine" not in differences:
        differences.append("engine")  # a LAMMPS study's identity has no engine key
    if differences:
        raise StudyError(
            f"--out {out} holds a different study (its {', '.join(differences)} differ from this "
            "command's): choose another --out, or --force to reuse the folder"
        )


def default_study_folder(name: str) -> Path:
    """``studies/<name>-<YYYYmmdd-HHMMSS>`` under the current directory, suffixed if taken."""
    return timestamped_folder("studies", name)
