"""The study's results: a record per run folder (:class:`RunRecord`), mean and standard error per case
(:class:`CaseSummary`), the analysis of a finished run, the tables and figures of ``DIR``
(:func:`write_outputs`), and ``--collect``: finished run folders from anywhere gathered into one summary.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

import numpy as np

from .. import __version__, formulas
from ..analysis.collapse import collapse_groups, collapse_rows, describe
from ..analysis.fit_scatter import describe_scatter, regime_scatter, scatter_rows
from ..engine import deck_variables
from ..pipeline import AnalysisOptions, analyse_run, find_dump
from ..plotting import save_png_atomic
from ..plotting.adhesion_map import grid_figure, study_figure
from ..plotting.collapse import collapse_figure
from ..report import ANALYSIS_FILE, write_analysis
from ..results_io import write_csv_atomic, write_json_atomic
from .layout import (
    CASE_STEMS,
    CASES_CSV,
    COLLAPSE_CSV,
    COLLAPSE_FIGURE,
    COLLECT_FILE,
    FIGURE_FILE,
    GRID_FIGURE,
    QUANTITIES,
    RUNS_CSV,
    SCATTER_CSV,
    SCENE,
    STUDY_FILE,
    Case,
    StudyError,
    read_json,
)
from .presets import triple_label

# --- records and statistics --------------------------------------------------------------------------------------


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
    params = read_json(folder / "params.json") or {}
    run = read_json(folder / "run.json") or {}
    analysis = read_json(folder / ANALYSIS_FILE)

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
    params = read_json(folder / "params.json")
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
    are written too, and one line per such Ad goes to ``stream`` (default stdout). When the cases hold two or
    more particle radii, the study is the seed's grid: ``study_fit_scatter.csv`` (the RMS about the seed's
    fits per regime, :mod:`adpack.analysis.fit_scatter`), ``study_grid.png`` (``figure``; φ and Z against Ad
    coloured by r_p) and one line per regime to ``stream``.
    """
    cases = summarise_cases(records)
    groups = collapse_groups(cases)
    # a study over several particle sizes is the seed's grid: its scatter about the seed's fits, per regime
    sizes = {c.rp for c in cases if c.n_ok > 0 and math.isfinite(c.rp)}
    scatter = regime_scatter(cases) if len(sizes) >= 2 else []
    scatter_lines = [describe_scatter(row) for row in scatter]
    figures = {}
    if figure:
        figures[FIGURE_FILE] = study_figure(cases, title=title)
        if groups:
            figures[COLLAPSE_FIGURE] = collapse_figure(groups, title=f"Ad collapse: {title}")
        if scatter:
            figures[GRID_FIGURE] = grid_figure(cases, scatter_lines, title=f"φ(Ad), Z(Ad) by particle size: {title}")
    write_csv_atomic(out / RUNS_CSV, RunRecord.COLUMNS, [r.row() for r in records])
    write_csv_atomic(out / CASES_CSV, CaseSummary.columns(), [c.row() for c in cases])
    if groups:
        write_csv_atomic(out / COLLAPSE_CSV, *collapse_rows(groups))
        for group in groups:
            print(describe(group), file=stream or sys.stdout, flush=True)
    if scatter:
        write_csv_atomic(out / SCATTER_CSV, *scatter_rows(scatter))
        for line in scatter_lines:
            print(line, file=stream or sys.stdout, flush=True)
    if figures:
        for name, figure_object in figures.items():
            save_png_atomic(figure_object, out / name)
    return cases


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


# --- collecting run folders from anywhere ------------------------------------------------------------------------


def check_run_folder(folder: Path) -> None:
    """Raise :class:`StudyError` naming ``folder`` unless it is a finished run folder.

    A finished run folder has params.json, run.json with ``returncode == 0``, final_atoms.dump and
    final_contacts.dump (or their single ``*atoms*``/``*contacts*`` dump).
    """
    if not folder.is_dir():
        raise StudyError(f"--collect {folder}: not a folder")
    if read_json(folder / "params.json") is None:
        raise StudyError(f"--collect {folder}: not a run folder (no readable params.json)")
    run = read_json(folder / "run.json")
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
    params = read_json(folder / "params.json") or {}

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
        params = read_json(folder / "params.json") or {}
        values.append({name: _parameter_text(params.get(name)) for name in names})
    seen: dict[str, dict[str, set[str]]] = {}
    for base, own in zip(bases, values):
        for name in names:
            seen.setdefault(base, {}).setdefault(name, set()).add(own[name])
    varying = {base: [name for name in names if len(found[name]) > 1] for base, found in seen.items()}
    return [base + "".join(f"_{name}{own[name]}" for name in varying[base]) for base, own in zip(bases, values)]


def earlier_collect(out: Path) -> list[Path] | None:
    """The run folders of the summary ``--collect`` wrote into ``out`` before (its collected.json), or None."""
    record = read_json(Path(out) / COLLECT_FILE)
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
