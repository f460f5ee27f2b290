r"""Sweeps of the deposition scene over cases × seeds: plan, run (resumably), analyse, summarise.

A *study* is a list of :class:`Case` (each a triple rp, U0, w, SI) times ``K`` seeds, with the same
pass-through deck parameters for every run.  Every (case, seed) pair is a :class:`Job` whose run folder,
``DIR/runs/<case label>/seed-<seed>/``, is an ordinary ``adpack run deposition`` folder.  The study

1. describes itself in ``DIR/study.json`` (cases, seeds, pass-through parameters) and refuses a folder that
   holds a different study (unless forced);
2. sorts the run folders: finished and analysed (``run.json`` with ``returncode == 0`` and
   ``analysis.json``) are skipped; finished but not analysed are analysed; unfinished ones (no ``run.json``,
   a non-zero ``returncode``, or parameters of another study) are moved aside into
   ``DIR/failed/<label>-seed-<seed>-<n>`` and run again;
3. runs the pending jobs, ``jobs`` at a time, each one LAMMPS rank (the launcher is injectable);
4. analyses each finished run (:func:`adpack.pipeline.analyse_run`, :func:`adpack.report.write_analysis`
   -> ``analysis.json``);
5. writes ``study_runs.csv`` (one row per run), ``study.csv`` (one row per case: mean and standard error over
   the seeds) and the figure ``study_phi_Z_vs_Ad.png``, all atomically; where one Ad is reached by several
   (rp, U0, w), also the collapse table and figure (:mod:`adpack.analysis.collapse`).

The adhesion number is Ad = w / (2 rho U0^2 R), R = rp / 2 (:func:`adpack.formulas.adhesion_number`).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import shlex
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import asdict, dataclass, field
from importlib import resources
from pathlib import Path
from typing import TextIO

import numpy as np

from . import __version__, formulas, scene_bounds, scenes
from .deck_numbers import HostUnavailable
from .engine import LAMMPS, EngineError, deck_variables, engine_named, validate
from .interrupts import Interrupted, SignalForwarder, signal_name
from .pipeline import AnalysisOptions, analyse_run, find_dump
from .report import ANALYSIS_FILE, write_analysis
from .results_io import write_csv_atomic, write_json_atomic
from .run_lock import RUN_LOCK, STUDY_LOCK, FolderLock, FolderLocked, read_lock

SCENE = "deposition"
STUDY_FILE = "study.json"
RUNS_CSV = "study_runs.csv"
CASES_CSV = "study.csv"
FIGURE_FILE = "study_phi_Z_vs_Ad.png"
COLLAPSE_CSV = "study_collapse.csv"
COLLAPSE_FIGURE = "study_collapse.png"
COLLECT_FILE = "collected.json"

#: the seed paper's density (Table II), used to turn the presets' Ad into (rp, U0, w)
SEED_RHO = 2500.0
#: lowest injection speed of the fig3 preset (the seed's own runs at Ad = 80 - 500 used 0.2 m/s)
FIG3_MIN_U0 = 0.2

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


# --- cases and presets ------------------------------------------------------------------------------------------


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


@dataclass(frozen=True)
class Preset:
    """A named list of cases with a one-line description and deck values it fixes.

    Attributes
    ----------
    name : str
    description : str
        One line: what the cases are and how they were chosen.
    cases : tuple of Case
    params : tuple of (str, str)
        Deck variables the preset fixes for every run (they cannot be passed through).
    """

    name: str
    description: str
    cases: tuple[Case, ...]
    params: tuple[tuple[str, str], ...] = ()


def _number_text(value: float) -> str:
    return f"{value:.12g}"


def _ad_label(Ad: float) -> str:
    return f"Ad{Ad:g}"


def triple_label(rp: float, U0: float, w: float) -> str:
    """The label of an explicit (rp, U0, w) case: ``rp<rp>_U0<U0>_w<w>``."""
    return f"rp{rp:g}_U0{U0:g}_w{w:g}"


def _case_from_ad(label: str, Ad: float, rp: float, w: float, rho: float) -> Case:
    return Case(label, rp, scenes.injection_speed_for(Ad, w, rho, rp), w)


#: the fig3 preset's highest injection speed is the base case's speed at this Ad: below it w is lowered instead
#: (at r_p = 1 um and w = 30 mJ/m^2 raising U0 would reach 110 m/s at Ad = 1e-3, where the Hertz estimate of the
#: largest overlap at E = 0.3 GPa is 0.75 r_p; at 3.46 m/s, the Ad = 1 speed, it is 0.05 r_p)
FIG3_MAX_U0_AD = 1.0


def fig3_case(
    Ad: float,
    rp: float = 1e-6,
    w: float = 0.03,
    rho: float = SEED_RHO,
    min_U0: float = FIG3_MIN_U0,
    max_U0_Ad: float = FIG3_MAX_U0_AD,
) -> Case:
    """The fig3 rule: rp and w fixed, U0 from Ad, within [min_U0, U0(max_U0_Ad)]; outside it w from Ad.

    Where Ad's U0 would be below ``min_U0`` (high Ad), U0 = ``min_U0``; where it would be above the base case's
    speed at ``max_U0_Ad`` (low Ad), U0 is that speed. In both cases w = 2 rho U0^2 R Ad.

    Parameters
    ----------
    Ad : float
        Adhesion number (> 0).
    rp, w, rho : float
        Radius [m], work of adhesion [J/m²] and density [kg/m³] of the base case.
    min_U0 : float
        Lowest admitted injection speed [m/s].
    max_U0_Ad : float
        The adhesion number whose base-case speed is the highest admitted injection speed.
    """
    U0 = scenes.injection_speed_for(Ad, w, rho, rp)
    clamped = min(max(U0, min_U0), scenes.injection_speed_for(max_U0_Ad, w, rho, rp))
    if clamped != U0:
        U0, w = clamped, formulas.work_of_adhesion(Ad, rho, clamped, rp)
    return Case(_ad_label(Ad), rp, U0, w)


_TABLE1 = (
    Case("a-Ad48", 1e-6, 0.5, 0.03),
    Case("b-Ad9.6", 5e-6, 0.5, 0.03),
    Case("c-Ad4.8", 10e-6, 0.5, 0.03),
)

FIG3_AD = (1e-3, 1e-2, 0.1, 0.5, 1.0, 2.4, 4.8, 9.6, 20.0, 48.0, 100.0, 500.0)

#: seed Table III on the likely triples (docs/reproduction.md, "Table III's cases"): a, b, c are Table I's rows
#: (U0 0.5 m/s, w 30 mJ/m^2, Ad = 48 / rp[um]); d = 2.4 is rp = 20 um at 0.5 m/s (a-e one size series) or
#: rp = 5 um at 1 m/s (Table II's grid, Fig. 1c): the seed does not say which, both are run; e = 0.96 is
#: rp = 50 um at 0.5 m/s; f = 2.5e-4 is (10 um, 4 m/s, 0.1 mJ/m^2) and g = 8.9e-5 (50 um, 3 m/s, 0.1 mJ/m^2),
#: the only round triples of Table II's values with those Ad
_TABLE3 = _TABLE1 + (
    Case("d1-Ad2.4", 20e-6, 0.5, 0.03),
    Case("d2-Ad2.4", 5e-6, 1.0, 0.03),
    Case("e-Ad0.96", 50e-6, 0.5, 0.03),
    Case("f-Ad2.5e-4", 10e-6, 4.0, 1e-4),
    Case("g-Ad8.9e-5", 50e-6, 3.0, 1e-4),
)

#: Table II's grid of the seed: rp x w x U0 (80 cases; the study figure is phi(Ad), Z(Ad) of all of them)
GRID_RP = (1e-6, 5e-6, 10e-6, 50e-6)
GRID_W = (0.03, 0.01, 1e-3, 1e-4)
GRID_U0 = (0.5, 1.0, 2.0, 5.0, 10.0)

PRESETS: dict[str, Preset] = {
    preset.name: preset
    for preset in (
        Preset(
            "table1",
            "seed Table I rows with L = 20 rp (N = 1000 in the seed): rp = 1, 5, 10 um, U0 = 0.5 m/s, "
            "w = 30 mJ/m^2 (Table III cases a, b, c: Ad = 48, 9.6, 4.8)",
            _TABLE1,
            (("L_rp", "20"),),
        ),
        Preset(
            "table3",
            "seed Table III cases a-g on the likely triples (rp um, U0 m/s, w mJ/m^2): a, b, c as table1; "
            "d (20, 0.5, 30) and (5, 1, 30); e (50, 0.5, 30); f (10, 4, 0.1); g (50, 3, 0.1)",
            _TABLE3,
            (("L_rp", "20"),),
        ),
        Preset(
            "table3-speed",
            "the collapse test of Table III d and e reached by the speed: rp = 1 um, w = 30 mJ/m^2, "
            "U0 = sqrt(w / (2 rho Ad R)) (2.236 and 3.536 m/s), with a as the reference",
            (
                _TABLE1[0],
                _case_from_ad("d-Ad2.4", 2.4, 1e-6, 0.03, SEED_RHO),
                _case_from_ad("e-Ad0.96", 0.96, 1e-6, 0.03, SEED_RHO),
            ),
            (("L_rp", "20"),),
        ),
        Preset(
            "grid",
            "seed Table II's grid: rp = 1, 5, 10, 50 um x w = 30, 10, 1, 0.1 mJ/m^2 x U0 = 0.5, 1, 2, 5, 10 m/s "
            "(80 cases, labels rp_U0_w)",
            tuple(Case(triple_label(rp, U0, w), rp, U0, w) for rp in GRID_RP for w in GRID_W for U0 in GRID_U0),
            (("L_rp", "20"),),
        ),
        Preset(
            "fig3",
            "phi(Ad) and Z(Ad) over Ad = 1e-3 ... 500 (12 values): rp = 1 um, w = 30 mJ/m^2, "
            "U0 = sqrt(w / (2 rho Ad R)); where that is below 0.2 m/s (Ad > 300), U0 = 0.2 m/s and "
            "w = 2 rho U0^2 R Ad (the seed: w = 50-250 mJ/m^2 at 0.2 m/s); where it is above the Ad = 1 "
            "speed 3.46 m/s (Ad < 1), U0 = 3.46 m/s and w from Ad (so that impacts stay small-strain)",
            tuple(fig3_case(Ad) for Ad in FIG3_AD),
        ),
    )
}


def preset_listing(rho: float = SEED_RHO) -> str:
    """Text of ``--list-presets``: each preset, its description and its cases."""
    lines = []
    for preset in PRESETS.values():
        lines.append(f"{preset.name}: {preset.description}")
        if preset.params:
            lines.append("  fixed: " + " ".join(f"--{k} {v}" for k, v in preset.params))
        for case in preset.cases:
            lines.append(
                f"  {case.label:<10} rp = {case.rp:.4g} m  U0 = {case.U0:.4g} m/s  w = {case.w:.4g} J/m^2  "
                f"Ad = {case.adhesion_number(rho):.4g}"
            )
    return "\n".join(lines)


def seed_table(number: int) -> list[dict[str, str]]:
    """Rows of the seed paper's Table I (``number = 1``) or III (``3``) shipped with the package.

    Returns
    -------
    list of dict
        Column name -> text, comment lines (``#``) skipped.
    """
    text = (resources.files("adpack") / "data" / f"seed_table{number}.csv").read_text(encoding="utf-8")
    body = "\n".join(line for line in text.splitlines() if line.strip() and not line.startswith("#"))
    return list(csv.DictReader(io.StringIO(body)))


# --- the study specification -------------------------------------------------------------------------------------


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
    from .runner import RunError, parse_scene_parameters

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
                cases.append(_case_from_ad(_ad_label(value), value, rp, w, rho))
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


# --- jobs and their run folders ------------------------------------------------------------------------------------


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


def _read_json(path: Path) -> dict | None:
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
    run = _read_json(job.folder / "run.json")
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


# --- launching -----------------------------------------------------------------------------------------------------

#: a launcher runs one job to completion (creating its run folder) and returns the exit code
Launcher = Callable[[Job], int]


def adpack_executable() -> str:
    """The ``adpack`` command for printed plans: the one next to this Python if installed there, else on PATH."""
    local = Path(sys.executable).parent / "adpack"
    if local.is_file():
        return str(local.absolute())
    found = shutil.which("adpack")
    return str(Path(found).absolute()) if found else "adpack"


@dataclass
class SubprocessLauncher:
    """Runs each job as ``python -m adpack.cli run deposition ... --out FOLDER`` (one LAMMPS rank).

    Attributes
    ----------
    lmp, plugin : Path or None
        Passed as ``--lmp`` / ``--plugin`` when given (else ``adpack run`` finds them).
    liggghts : Path or None
        Passed as ``--liggghts`` when given (the runs of a LIGGGHTS study).
    log_dir : Path
        The output of each ``adpack run`` goes to ``log_dir/<label>-seed-<seed>.log`` (LAMMPS's own screen
        output is in the run folder's screen.txt).
    """

    lmp: Path | None
    plugin: Path | None
    log_dir: Path
    liggghts: Path | None = None
    forwarder: SignalForwarder = field(default_factory=SignalForwarder)

    def command(self, job: Job) -> list[str]:
        """The argument vector that runs ``job``."""
        tools = _tool_arguments(self.lmp, self.plugin, self.liggghts)
        return [sys.executable, "-m", "adpack.cli", *job.run_arguments(), *tools]

    def __call__(self, job: Job) -> int:
        """Run ``job``; a signal to the study reaches it through ``forwarder`` (none is started after one)."""
        if self.forwarder.received is not None:
            return 128 + self.forwarder.received
        self.log_dir.mkdir(parents=True, exist_ok=True)
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        with open(self.log_dir / f"{job.name}.log", "a") as log:
            process = subprocess.Popen(
                self.command(job), stdout=log, stderr=subprocess.STDOUT, env=env, stdin=subprocess.DEVNULL
            )
            self.forwarder.add(process)
            try:
                return process.wait()
            finally:
                self.forwarder.discard(process)


def _tool_arguments(lmp: Path | None, plugin: Path | None, liggghts: Path | None = None) -> list[str]:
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
    return [[program, *job.run_arguments(), *_tool_arguments(lmp, plugin, liggghts)] for job in jobs]


def plan_commands(
    jobs: Iterable[Job], lmp: Path | None = None, plugin: Path | None = None, liggghts: Path | None = None
) -> list[str]:
    """One shell-quoted ``adpack run deposition ... --out FOLDER`` line per job."""
    return [shlex.join(argv) for argv in plan_argument_lists(jobs, lmp, plugin, liggghts)]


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


# --- records and statistics -------------------------------------------------------------------------------------------


@dataclass
class RunRecord:
    """The headline numbers of one run of a study (a row of ``study_runs.csv``).

    ``status`` is ``ok``, ``failed`` (LAMMPS or ``adpack run`` exited non-zero), ``missing`` (the launcher left
    no run.json), ``analysis_failed``, ``interrupted`` (a signal stopped the study while it ran) or ``running``
    (another live process holds its folder, which the study left alone).
    """

    label: str
    rp: float
    U0: float
    w: float
    Ad: float | None
    seed: int | None
    N: int | None
    phi_slab: float | None = None
    Z_geometric_mean: float | None = None
    Z_network_mean: float | None = None
    fn_theta: float | None = None
    fn_beta: float | None = None
    ft_theta: float | None = None
    ft_beta: float | None = None
    wall_time_s: float | None = None
    status: str = "ok"
    folder: str = ""

    COLUMNS = ("label", "rp", "U0", "w", "Ad", "seed", "N", *QUANTITIES, "wall_time_s", "status", "folder")

    def row(self) -> list:
        """Values in the order of :attr:`COLUMNS`."""
        return [getattr(self, name) for name in self.COLUMNS]


@dataclass
class CaseSummary:
    """Mean and standard error over a case's successful runs (a row of ``study.csv``).

    ``means[q]`` and ``sems[q]`` for each quantity ``q`` of :data:`QUANTITIES`; the standard error is the sample
    standard deviation (ddof = 1) over sqrt(n), NaN for n < 2; ``counts[q]`` is n (runs with a value).
    """

    label: str
    rp: float
    U0: float
    w: float
    Ad: float | None
    N: int | None
    n_runs: int
    n_ok: int
    means: dict[str, float] = field(default_factory=dict)
    sems: dict[str, float] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)

    @staticmethod
    def columns() -> list[str]:
        """Header of ``study.csv``."""
        head = ["label", "rp", "U0", "w", "Ad", "N", "n_runs", "n_ok"]
        for q in QUANTITIES:
            head += [f"{CASE_STEMS[q]}_mean", f"{CASE_STEMS[q]}_sem"]
        return head

    def row(self) -> list:
        """Values in the order of :meth:`columns`."""
        values: list = [self.label, self.rp, self.U0, self.w, self.Ad, self.N, self.n_runs, self.n_ok]
        for q in QUANTITIES:
            values += [self.means.get(q), self.sems.get(q)]
        return values


def mean_and_sem(values: Sequence[float]) -> tuple[float, float]:
    """Mean and standard error (sample std, ddof = 1, over sqrt(n)); (NaN, NaN) for none, sem NaN for one."""
    data = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if data.size == 0:
        return math.nan, math.nan
    if data.size == 1:
        return float(data[0]), math.nan
    return float(data.mean()), float(data.std(ddof=1) / math.sqrt(data.size))


def summarise_cases(records: Sequence[RunRecord]) -> list[CaseSummary]:
    """One :class:`CaseSummary` per case label, in order of first appearance; only ``ok`` runs enter."""
    order: list[str] = []
    groups: dict[str, list[RunRecord]] = {}
    for record in records:
        if record.label not in groups:
            order.append(record.label)
            groups[record.label] = []
        groups[record.label].append(record)
    summaries = []
    for label in order:
        runs = groups[label]
        ok = [r for r in runs if r.status == "ok"]
        first = runs[0]
        ads = [r.Ad for r in ok if r.Ad is not None] or [r.Ad for r in runs if r.Ad is not None]
        summary = CaseSummary(
            label, first.rp, first.U0, first.w, float(np.mean(ads)) if ads else None, first.N, len(runs), len(ok)
        )
        for q in QUANTITIES:
            values = [getattr(r, q) for r in ok if getattr(r, q) is not None]
            summary.means[q], summary.sems[q] = mean_and_sem(values)
            summary.counts[q] = sum(1 for v in values if math.isfinite(v))
        summaries.append(summary)
    return summaries


def _finite_or_none(value) -> float | None:
    if value is None:
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def record_from_folder(folder: Path, label: str, case: Case | None = None, status: str | None = None) -> RunRecord:
    """Build the :class:`RunRecord` of a run folder from its params.json, run.json and analysis.json.

    ``case`` gives rp, U0, w when params.json lacks them; ``status`` overrides the one derived from the files.
    """
    params = _read_json(folder / "params.json") or {}
    run = _read_json(folder / "run.json") or {}
    analysis = _read_json(folder / ANALYSIS_FILE)

    def param(name: str, fallback: float | None) -> float:
        value = _finite_or_none(params.get(name))
        return value if value is not None else (fallback if fallback is not None else math.nan)

    rp = param("rp", case.rp if case else None)
    U0 = param("U0", case.U0 if case else None)
    w = param("w", case.w if case else None)
    seed, N = _finite_or_none(params.get("seed")), _finite_or_none(params.get("N"))
    record = RunRecord(
        label,
        rp,
        U0,
        w,
        None,
        int(seed) if seed is not None else None,
        int(N) if N is not None else None,
        wall_time_s=_finite_or_none(run.get("wall_time_s")),
        folder=str(folder),
    )
    if analysis is not None:
        record.Ad = _finite_or_none(analysis.get("Ad"))
        for q in QUANTITIES:
            setattr(record, q, _finite_or_none(analysis.get(q)))
    if record.Ad is None and all(math.isfinite(x) for x in (rp, U0, w)):
        rho = _finite_or_none(params.get("rho")) or float(deck_variables(SCENE)["rho"])
        try:
            record.Ad = formulas.adhesion_number(w, rho, U0, rp)
        except ValueError:  # parameters of no adhesion number (e.g. U0 = 0): the row has none
            pass
    if status is not None:
        record.status = status
    elif run.get("returncode") != 0:
        record.status = "failed" if run else "missing"
    elif analysis is None:
        record.status = "analysis_failed"
    return record


def analyse_folder(folder: Path, options: AnalysisOptions | None = None) -> dict:
    """Analyse a finished run folder and write its ``analysis.json`` atomically; return the summary.

    Raises
    ------
    FileNotFoundError, ValueError, adpack.readers.DumpFormatError
        If the dumps are missing or unreadable.
    """
    params = _read_json(folder / "params.json")
    atoms = find_dump(folder, "final_atoms.dump", "*atoms*.dump")
    contacts = find_dump(folder, "final_contacts.dump", "*contacts*.dump")
    if atoms is None:
        raise FileNotFoundError(f"{folder}: no final_atoms.dump")
    run = analyse_run(atoms, contacts, params, options)
    return write_analysis(run, folder, run_dir=folder, figures=False)


def write_outputs(
    out: Path, records: Sequence[RunRecord], title: str, figure: bool = True, stream: TextIO | None = None
) -> list[CaseSummary]:
    """Write ``study_runs.csv``, ``study.csv`` and (``figure``) ``study_phi_Z_vs_Ad.png`` into ``out``.

    When some Ad is reached by two or more different (rp, U0, w), the study is also a test of the seed's Ad
    collapse (:mod:`adpack.analysis.collapse`): ``study_collapse.csv`` and (``figure``) ``study_collapse.png``
    are written too, and one line per such Ad goes to ``stream`` (default stdout).
    """
    from .analysis.collapse import collapse_groups, collapse_rows, describe

    cases = summarise_cases(records)
    groups = collapse_groups(cases)
    figures = {}
    if figure:
        from .plotting.adhesion_map import study_figure

        figures[FIGURE_FILE] = study_figure(cases, title=title)
        if groups:
            from .plotting.collapse import collapse_figure

            figures[COLLAPSE_FIGURE] = collapse_figure(groups, title=f"Ad collapse: {title}")
    write_csv_atomic(out / RUNS_CSV, RunRecord.COLUMNS, [r.row() for r in records])
    write_csv_atomic(out / CASES_CSV, CaseSummary.columns(), [c.row() for c in cases])
    if groups:
        write_csv_atomic(out / COLLAPSE_CSV, *collapse_rows(groups))
        for group in groups:
            print(describe(group), file=stream or sys.stdout, flush=True)
    if figures:
        from .plotting import save_png_atomic

        for name, figure_object in figures.items():
            save_png_atomic(figure_object, out / name)
    return cases


# --- running a study --------------------------------------------------------------------------------------------------


@dataclass
class StudyOutcome:
    """What one invocation did: counts of skipped, analysed-only, moved-aside, run and failed jobs."""

    records: list[RunRecord]
    cases: list[CaseSummary]
    skipped: int = 0
    analysed_only: int = 0
    moved_aside: list[Path] = field(default_factory=list)
    launched: int = 0
    failed: int = 0
    merged: int = 0  # --collect: runs of the earlier summary in --out kept beside the new ones
    replaced: int = 0  # --collect --force: runs of the earlier summary in --out that were dropped


def check_study_folder(out: Path, spec: StudySpec, force: bool) -> None:
    """Refuse ``out`` if its study.json describes another study (unless ``force``)."""
    existing = _read_json(out / STUDY_FILE) if (out / STUDY_FILE).exists() else None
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


class _Progress:
    """Plain-text progress lines (one per start and end of a job) with an overall ETA."""

    def __init__(self, total: int, jobs: int, stream: TextIO):
        self.total, self.jobs, self.stream = total, jobs, stream
        self.started = self.finished = 0
        self.walls: list[float] = []
        self.lock = threading.Lock()

    def _print(self, text: str) -> None:
        with self.lock:
            print(text, file=self.stream, flush=True)

    def start(self, job: Job) -> None:
        with self.lock:
            self.started += 1
            count = self.started
        self._print(f"start {job.case.label} seed {job.seed} ({count}/{self.total})")

    def end(self, job: Job, wall: float, record: RunRecord) -> None:
        self.finished += 1
        self.walls.append(wall)
        remaining = self.total - self.finished
        eta = float(np.mean(self.walls)) * remaining / max(1, min(self.jobs, remaining or 1))
        phi = f"{record.phi_slab:.4f}" if record.phi_slab is not None else "-"
        z = f"{record.Z_geometric_mean:.3f}" if record.Z_geometric_mean is not None else "-"
        self._print(
            f"end   {job.case.label} seed {job.seed}: {record.status}, {wall:.1f} s, phi = {phi}, Z = {z} "
            f"({self.finished}/{self.total} done, ETA {_duration(eta) if remaining else '0 s'})"
        )


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"


def run_study(
    spec: StudySpec,
    out: Path,
    jobs: int,
    launcher: Launcher | None = None,
    *,
    lmp: Path | None = None,
    plugin: Path | None = None,
    liggghts: Path | None = None,
    force: bool = False,
    options: AnalysisOptions | None = None,
    figure: bool = True,
    stream: TextIO | None = None,
    forwarder: SignalForwarder | None = None,
) -> StudyOutcome:
    """Run (or continue) a study in ``out`` and write its tables and figure.

    Parameters
    ----------
    spec : StudySpec
    out : Path
        Study folder.
    jobs : int
        Concurrent runs (≥ 1).
    launcher : callable, optional
        ``launcher(job) -> exit code``; default :class:`SubprocessLauncher` (``adpack run`` in a subprocess).
    lmp, plugin, liggghts : Path, optional
        LAMMPS and plugin, or LIGGGHTS (a study of ``spec.engine`` liggghts), for the default launcher.
    force : bool
        Reuse an ``out`` that holds another study's study.json.
    options : AnalysisOptions, optional
        Analysis of each run.
    figure : bool
        Write ``study_phi_Z_vs_Ad.png``.
    stream : text stream, optional
        Progress lines (default stdout).
    forwarder : SignalForwarder, optional
        Records SIGINT/SIGTERM and stops the default launcher's runs (default: one without handlers).

    Raises
    ------
    StudyError
        ``jobs < 1``, a conflicting study folder, values a run cannot take or missing LAMMPS, before anything is
        created; a study folder in use by another live ``adpack study``.
    Interrupted
        After a signal: the runs it stopped have ``run.json`` status interrupted; no table is written.
    """
    stream = stream or sys.stdout
    forwarder = forwarder if forwarder is not None else SignalForwarder()
    if jobs < 1:
        raise StudyError(f"--jobs {jobs}: must be >= 1")
    out = Path(out).absolute()
    check_study_folder(out, spec, force)
    all_jobs = make_jobs(spec, out)
    if spec.engine == LAMMPS.name:  # the bounds are of the LAMMPS deck (adpack.scene_bounds)
        check_bounds(all_jobs)
    states = {job: folder_state(job) for job in all_jobs}
    pending = [job for job in all_jobs if states[job] in ("absent", "unfinished")]
    if launcher is None:
        if pending:
            check_tools(lmp, plugin, spec.engine, liggghts)
        launcher = SubprocessLauncher(lmp, plugin, out / "logs", liggghts, forwarder)

    out.mkdir(parents=True, exist_ok=True)
    try:
        study_lock = FolderLock.acquire(out, STUDY_LOCK, stream)
    except FolderLocked as exc:
        raise StudyError(f"--out {exc}: another adpack study runs there") from None
    try:
        return _run_jobs(spec, out, all_jobs, states, pending, jobs, launcher, options, figure, stream, forwarder)
    finally:
        study_lock.release()


def _run_jobs(
    spec: StudySpec,
    out: Path,
    all_jobs: list[Job],
    states: dict[Job, str],
    pending: list[Job],
    jobs: int,
    launcher: Launcher,
    options: AnalysisOptions | None,
    figure: bool,
    stream: TextIO,
    forwarder: SignalForwarder,
) -> StudyOutcome:
    write_json_atomic(out / STUDY_FILE, spec.description())
    outcome = StudyOutcome([], [])
    records: dict[Job, RunRecord] = {}
    for job in all_jobs:
        state = states[job]
        if state == "done":
            outcome.skipped += 1
            records[job] = record_from_folder(job.folder, job.case.label, job.case)
        elif state == "finished":
            outcome.analysed_only += 1
            records[job] = _analyse_job(job, options, stream)
        elif state == "running":
            holder = read_lock(job.folder, RUN_LOCK)
            pids = ", ".join(str(pid) for pid in holder.live_pids()) if holder else "?"
            print(f"left alone: {job.folder} is still being run (PID {pids}, run.lock)", file=stream, flush=True)
            records[job] = record_from_folder(job.folder, job.case.label, job.case, status="running")
            outcome.failed += 1
        elif state == "unfinished":
            stale = read_lock(job.folder, RUN_LOCK)
            if stale is not None:
                pids = ", ".join(str(p["pid"]) for p in stale.processes) or "unknown"
                print(f"{job.folder / RUN_LOCK}: stale lock (PID {pids} no longer running)", file=stream, flush=True)
            target = move_aside(job.folder, out / "failed", job.name)
            outcome.moved_aside.append(target)
            print(f"moved unfinished {job.folder} aside to {target}", file=stream, flush=True)
    if outcome.skipped or outcome.analysed_only:
        print(
            f"{outcome.skipped + outcome.analysed_only} of {len(all_jobs)} runs already finished "
            f"({outcome.analysed_only} analysed now); {len(pending)} to run with {jobs} at a time",
            file=stream,
            flush=True,
        )

    progress = _Progress(len(pending), jobs, stream)

    def execute(job: Job) -> tuple[int, float]:
        progress.start(job)
        started = time.monotonic()
        code = launcher(job)
        return code, time.monotonic() - started

    interrupted: list[Job] = []
    if pending:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            futures: dict[Future, Job] = {pool.submit(execute, job): job for job in pending}
            try:
                remaining = set(futures)
                while remaining:
                    done, remaining = wait(remaining, timeout=0.5, return_when=FIRST_COMPLETED)
                    if forwarder.received is not None:
                        # no new run after a signal; the running ones were sent SIGTERM and end by themselves
                        remaining = {future for future in remaining if not future.cancel()}
                    for future in sorted(done, key=lambda f: pending.index(futures[f])):
                        job = futures[future]
                        code, wall = future.result()
                        outcome.launched += 1
                        run = _read_json(job.folder / "run.json") or {}
                        if run.get("status") == "interrupted" or (forwarder.received is not None and code != 0):
                            interrupted.append(job)
                            record = record_from_folder(job.folder, job.case.label, job.case, status="interrupted")
                        elif code == 0 and folder_state(job) in ("finished", "done"):
                            record = _analyse_job(job, options, stream)
                        else:
                            status = "failed" if (job.folder / "run.json").exists() or code != 0 else "missing"
                            record = record_from_folder(job.folder, job.case.label, job.case, status=status)
                        if record.status != "ok":
                            outcome.failed += 1
                        records[job] = record
                        progress.end(job, record.wall_time_s if record.wall_time_s is not None else wall, record)
            except BaseException:
                for future in futures:
                    future.cancel()
                raise
    if forwarder.received is not None:
        not_started = sum(1 for job in pending if job not in records)
        raise Interrupted(
            forwarder.received,
            f"adpack study {spec.name}: interrupted by {signal_name(forwarder.received)}: {len(interrupted)} runs "
            f"stopped (run.json status interrupted), {outcome.launched - len(interrupted)} ended, {not_started} not "
            f"started; the same command continues the study in {out}",
        )
    outcome.records = [records[job] for job in all_jobs]
    outcome.cases = write_outputs(
        out, outcome.records, f"study {spec.name}: {len(spec.cases)} cases × {spec.seeds} seeds", figure, stream
    )
    return outcome


def _analyse_job(job: Job, options: AnalysisOptions | None, stream: TextIO) -> RunRecord:
    try:
        summary = analyse_folder(job.folder, options)
    except Exception as exc:  # noqa: BLE001 - any analysis failure is recorded, the study goes on
        print(f"analysis of {job.folder} failed: {exc}", file=stream, flush=True)
        return record_from_folder(job.folder, job.case.label, job.case, status="analysis_failed")
    for warning in summary.get("warnings", []):
        print(f"warning: {job.name}: {warning}", file=stream, flush=True)
    return record_from_folder(job.folder, job.case.label, job.case)


# --- collecting run folders from anywhere -----------------------------------------------------------------------------


def check_run_folder(folder: Path) -> None:
    """Raise :class:`StudyError` naming ``folder`` unless it is a finished run folder.

    A finished run folder has params.json, run.json with ``returncode == 0``, final_atoms.dump and
    final_contacts.dump (or their single ``*atoms*``/``*contacts*`` dump).
    """
    if not folder.is_dir():
        raise StudyError(f"--collect {folder}: not a folder")
    if _read_json(folder / "params.json") is None:
        raise StudyError(f"--collect {folder}: not a run folder (no readable params.json)")
    run = _read_json(folder / "run.json")
    if run is None:
        raise StudyError(f"--collect {folder}: not a finished run (no readable run.json)")
    if run.get("returncode") != 0:
        raise StudyError(f"--collect {folder}: the run failed (run.json returncode {run.get('returncode')})")
    try:
        atoms = find_dump(folder, "final_atoms.dump", "*atoms*.dump")
        contacts = find_dump(folder, "final_contacts.dump", "*contacts*.dump")
    except FileNotFoundError as exc:
        raise StudyError(f"--collect {folder}: {exc}") from None
    if atoms is None or contacts is None:
        raise StudyError(f"--collect {folder}: not a finished run (no final_atoms.dump / final_contacts.dump)")


def collected_label(folder: Path) -> str:
    """Case label of a collected run folder.

    A folder laid out by a study (``.../runs/<label>/seed-<seed>``) keeps its study's case label; any other is
    labelled by its parameters, ``rp<rp>_U0<U0>_w<w>`` (:func:`triple_label`).
    """
    if folder.name.startswith("seed-") and folder.parent.parent.name == "runs":
        return folder.parent.name
    params = _read_json(folder / "params.json") or {}

    def value(name: str) -> float:
        number = _finite_or_none(params.get(name))
        return math.nan if number is None else number

    return triple_label(value("rp"), value("U0"), value("w"))


#: deck parameters that decide when a run stops, what it writes or how fast it runs, not the packing's physics:
#: collected runs that differ only in these (or in the seed) are the same experiment
NOT_PHYSICS = frozenset(
    {
        "seed",
        "max_steps",
        "thermo_every",
        "dump_every",
        "restart_every",
        "skin_factor",
        "settle_periods",
        "settle_speed",
        "settle_disp",
        "settle_network",
        "settle_mobilisation",
    }
)


def _parameter_text(value) -> str:
    if value is None:
        return "unset"
    number = _finite_or_none(value)
    return f"{number:.6g}" if number is not None else str(value)


def collected_labels(folders: Sequence[Path]) -> list[str]:
    """Case labels of collected run folders, never putting runs of different physics into one case.

    Each folder's base label is :func:`collected_label`'s. Among the folders of one base label, every deck
    parameter of the physics (any deposition variable but rp, U0, w, which the base label holds, and
    :data:`NOT_PHYSICS`) whose value in params.json differs between them is appended as ``_<name><value>``;
    e.g. runs of one (rp, U0, w) with E = 1.5e8 and 6e8 become ``..._E1.5e+08`` and ``..._E6e+08``. A
    parameter missing from a params.json reads ``unset``.
    """
    names = [n for n in deck_variables(SCENE) if n not in NOT_PHYSICS and n not in ("rp", "U0", "w")]
    bases = [collected_label(folder) for folder in folders]
    values = []
    for folder in folders:
        params = _read_json(folder / "params.json") or {}
        values.append({name: _parameter_text(params.get(name)) for name in names})
    seen: dict[str, dict[str, set[str]]] = {}
    for base, own in zip(bases, values):
        for name in names:
            seen.setdefault(base, {}).setdefault(name, set()).add(own[name])
    varying = {base: [name for name in names if len(found[name]) > 1] for base, found in seen.items()}
    return [base + "".join(f"_{name}{own[name]}" for name in varying[base]) for base, own in zip(bases, values)]


def earlier_collect(out: Path) -> list[Path] | None:
    """The run folders of the summary ``--collect`` wrote into ``out`` before (its collected.json), or None."""
    record = _read_json(Path(out) / COLLECT_FILE)
    if record is None or not isinstance(record.get("folders"), list):
        return None
    return [Path(folder) for folder in record["folders"]]


def collect(
    folders: Sequence[Path],
    out: Path,
    options: AnalysisOptions | None = None,
    figure: bool = True,
    stream: TextIO | None = None,
    force: bool = False,
) -> StudyOutcome:
    """Gather finished run folders into a study summary in ``out``.

    Every folder is checked first (:func:`check_run_folder`); a bad one stops everything before anything is
    written.  Folders without analysis.json are analysed (written into the run folder).  Runs are grouped into
    cases by :func:`collected_labels`, in order of first appearance.

    An ``out`` that holds an earlier collect's summary (collected.json) is merged with: its folders come first,
    the new ones after (a folder given again counts once), and ``merged`` says how many were kept; with
    ``force`` it is replaced instead (``replaced``). An ``out`` that holds a study (study.json) or another
    summary (study.csv without collected.json) is refused unless ``force``: its tables would be overwritten.
    """
    stream = stream or sys.stdout
    out = Path(out).absolute()
    folders = [Path(f).absolute() for f in folders]
    for folder in folders:
        check_run_folder(folder)
    earlier = earlier_collect(out)
    merged = replaced = 0
    if earlier is None and not force:
        for name, what in ((STUDY_FILE, "a study"), (CASES_CSV, "a summary")):
            if (out / name).exists():
                raise StudyError(
                    f"--out {out} holds {what} ({name}) that --collect would overwrite: choose another --out, or "
                    "--force to replace it"
                )
    if earlier is not None and force:
        replaced = len(earlier)
    elif earlier is not None:
        for folder in earlier:
            try:
                check_run_folder(folder)
            except StudyError as exc:
                raise StudyError(
                    f"cannot merge with the earlier summary in {out}: its {exc}; --force replaces that summary "
                    "with the folders given"
                ) from None
        merged = len(earlier)
        folders = list(dict.fromkeys([*earlier, *folders]))
    records = []
    analysed = 0
    for folder, label in zip(folders, collected_labels(folders)):
        status = None
        if not (folder / ANALYSIS_FILE).is_file():
            try:
                analyse_folder(folder, options)
                analysed += 1
            except Exception as exc:  # noqa: BLE001
                print(f"analysis of {folder} failed: {exc}", file=stream, flush=True)
                status = "analysis_failed"
        records.append(record_from_folder(folder, label, status=status))
    out.mkdir(parents=True, exist_ok=True)
    write_json_atomic(out / COLLECT_FILE, {"adpack_version": __version__, "folders": [str(f) for f in folders]})
    cases = write_outputs(out, records, f"{len(records)} collected runs", figure, stream)
    outcome = StudyOutcome(records, cases, skipped=len(folders) - analysed, analysed_only=analysed)
    outcome.failed = sum(1 for r in records if r.status != "ok")
    outcome.merged, outcome.replaced = merged, replaced
    return outcome


def default_study_folder(name: str) -> Path:
    """``studies/<name>-<YYYYmmdd-HHMMSS>`` under the current directory, suffixed if taken."""
    from .runner import timestamped_folder  # runner imports nothing from here; imported late like RunError

    return timestamped_folder("studies", name)
