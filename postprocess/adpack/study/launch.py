"""Running a study: each pending run launched as ``adpack run`` (one rank, ``jobs`` at a time; the launcher is
injectable), progress with an ETA, each finished run analysed, and the study's tables written at the end.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

import numpy as np

from ..engine import LAMMPS
from ..interrupts import Interrupted, SignalForwarder, signal_name
from ..pipeline import AnalysisOptions
from ..results_io import write_json_atomic
from ..run_lock import RUN_LOCK, STUDY_LOCK, FolderLock, FolderLocked, read_lock
from .collect import RunRecord, StudyOutcome, analyse_folder, record_from_folder, write_outputs
from .layout import (
    STUDY_FILE,
    Job,
    StudyError,
    StudySpec,
    check_study_folder,
    folder_state,
    make_jobs,
    move_aside,
    read_json,
)
from .plan import check_bounds, check_tools, tool_arguments

#: a launcher runs one job to completion (creating its run folder) and returns the exit code
Launcher = Callable[[Job], int]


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
        tools = tool_arguments(self.lmp, self.plugin, self.liggghts)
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
                        run = read_json(job.folder / "run.json") or {}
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
