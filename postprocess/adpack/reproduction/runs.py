"""Run folders found in study folders, their analyses, and their grouping into cases (one physics, many seeds).

Inputs, each named on the command line:

- a *study folder* (``adpack study``: ``study.json`` and ``runs/<label>/seed-<seed>/``): every finished run
  folder under ``runs/`` (``run.json`` with return code 0 and ``final_atoms.dump``);
- a *collected folder* (``adpack study --collect``: ``collected.json``): the run folders it lists;
- a *run folder* (``params.json`` and ``final_atoms.dump``);
- a *case table* (a ``study.csv`` as ``adpack study`` writes it, e.g. the ones committed in ``docs/figures/``):
  the case means and standard errors of φ and the geometric Z only; every other number of such a case is
  unknown.

A run's numbers come from its ``analysis.json`` when that holds the keys of the current analysis
(``Z_definitions``), else from an analysis in memory (nothing is written into the run folder).

Runs are grouped into cases by their physics: every deck variable of the deposition scene except the ones that
only decide when a run stops or what it writes (:data:`adpack.study.NOT_PHYSICS`, the seed among them). A case
is found again by its :class:`CaseKey` (rp, U0, w, N, L_rp); two cases of one key (e.g. two values of E) are
told apart by ``variant`` and never averaged together.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import formulas, study
from ..analysis.logbin_counts import normalised_magnitudes
from ..analysis.rdf_features import RDFFeatures, features_of_gr
from ..engine import deck_variables
from ..pipeline import AnalysisOptions, analyse_run, find_dump
from ..readers.contacts import read_last_contact_frame
from ..report import analysis_summary

SCENE = "deposition"
#: the keys an analysis.json must hold to be used as it is (written by this version of the analysis)
CURRENT_ANALYSIS_KEYS = ("Z_definitions",)
#: relative tolerance when a run's (rp, U0, w, L_rp) is matched to a case of the seed
MATCH_TOLERANCE = 1e-6


class InputError(Exception):
    """A named input that is not a study folder, a run folder or a case table; the message names it."""


class AmbiguousCase(Exception):
    """Two cases of different physics share one (rp, U0, w, N, L_rp); the message names what differs."""


def _read_json(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def _finished(folder: Path) -> bool:
    run = _read_json(folder / "run.json")
    return run is not None and run.get("returncode") == 0 and (folder / "final_atoms.dump").is_file()


def run_folders(path: Path) -> list[Path]:
    """The run folders a study, collected or run folder names (see the module docstring).

    Raises
    ------
    InputError
        If ``path`` is none of them, or a study folder holds no finished run.
    """
    path = Path(path)
    if not path.is_dir():
        raise InputError(f"{path}: not a folder (a study folder, a run folder or a study.csv)")
    if (path / study.COLLECT_FILE).is_file():
        listed = (_read_json(path / study.COLLECT_FILE) or {}).get("folders")
        if not isinstance(listed, list):
            raise InputError(f"{path / study.COLLECT_FILE}: no list of 'folders'")
        return [Path(folder) for folder in listed]
    if (path / study.STUDY_FILE).is_file() or (path / "runs").is_dir():
        found = sorted(folder for folder in (path / "runs").glob("*/seed-*") if _finished(folder))
        if not found:
            raise InputError(f"{path}: a study folder without a finished run under runs/")
        return found
    if (path / "params.json").is_file() and (path / "final_atoms.dump").is_file():
        return [path]
    raise InputError(f"{path}: no study.json, collected.json or params.json + final_atoms.dump")


@dataclass(frozen=True)
class CaseKey:
    """What the seed's checks name a case by: radius [m], speed [m/s], work of adhesion [J/m²], N, L / rp."""

    rp: float
    U0: float
    w: float
    N: int
    L_rp: float

    @classmethod
    def from_params(cls, params: dict) -> CaseKey:
        """The key of a run's params.json (N and L_rp default to the deck's values).

        Raises
        ------
        InputError
            If rp, U0 or w is missing or not a number.
        """
        defaults = deck_variables(SCENE)
        values = {}
        for name in ("rp", "U0", "w", "N", "L_rp"):
            raw = params.get(name, defaults.get(name) if name in ("N", "L_rp") else None)
            try:
                values[name] = float(raw)
            except (TypeError, ValueError):
                raise InputError(f"params {name} = {raw!r} is not a number") from None
        return cls(values["rp"], values["U0"], values["w"], int(values["N"]), values["L_rp"])

    def matches(self, rp: float, U0: float, w: float, N: int = 1000, L_rp: float = 20.0) -> bool:
        """Whether this is the case (rp, U0, w, N, L_rp), to :data:`MATCH_TOLERANCE` relative."""
        close = lambda a, b: math.isclose(a, b, rel_tol=MATCH_TOLERANCE)  # noqa: E731
        return close(self.rp, rp) and close(self.U0, U0) and close(self.w, w) and self.N == N and close(self.L_rp, L_rp)

    def adhesion_number(self, rho: float = study.SEED_RHO) -> float:
        """Ad = w / (2 rho U0² R), R = rp / 2."""
        return formulas.adhesion_number(self.w, rho, self.U0, self.rp)

    def text(self) -> str:
        """``(r_p, U0, w) = (1 µm, 0.5 m/s, 30 mJ/m²), N 1000, L 20 r_p``."""
        return (
            f"(r_p, U0, w) = ({self.rp * 1e6:g} µm, {self.U0:g} m/s, {self.w * 1e3:g} mJ/m²), "
            f"N {self.N}, L {self.L_rp:g} r_p"
        )


@dataclass
class RunData:
    """One run: its folder, parameters and analysis summary (``analysis.json``'s dictionary)."""

    folder: Path
    params: dict
    summary: dict
    analysed_now: bool = False
    _forces: dict | None = field(default=None, repr=False)
    _gr_features: RDFFeatures | None = field(default=None, repr=False)

    def gr_features(self) -> RDFFeatures:
        """The g(r) detectors (:mod:`adpack.analysis.rdf_features`) on the run's ``gr``, computed once."""
        if self._gr_features is None:
            self._gr_features = features_of_gr(self.summary.get("gr", {}))
        return self._gr_features

    def has_contacts(self) -> bool:
        """Whether the run folder holds a contact dump (the forces and the network Z need one)."""
        return find_dump(self.folder, "final_contacts.dump", "*contacts*.dump") is not None

    def normalised_forces(self) -> dict[str, np.ndarray]:
        """f = |F| / <|F|> of the live contacts, normal and tangential (each by its own mean), from the dump.

        Raises
        ------
        InputError
            If the run folder has no contact dump.
        """
        if self._forces is None:
            path = find_dump(self.folder, "final_contacts.dump", "*contacts*.dump")
            if path is None:
                raise InputError(f"{self.folder}: no final_contacts.dump, so no forces to pool")
            frame = read_last_contact_frame(path)
            alive = frame.alive()
            self._forces = {
                kind: normalised_magnitudes(frame.quantities[column][alive])
                for kind, column in (("normal", "normal_force"), ("tangential", "tangential_force"))
                if column in frame.quantities
            }
        return self._forces


def load_run(folder: Path, reanalyse: bool = False, options: AnalysisOptions | None = None) -> RunData:
    """A run folder's parameters and analysis (from analysis.json when current, else analysed in memory).

    Raises
    ------
    InputError
        If the folder has no params.json or no atoms dump, or its analysis fails.
    """
    folder = Path(folder)
    params = _read_json(folder / "params.json")
    if params is None:
        raise InputError(f"{folder}: no readable params.json")
    summary = None if reanalyse else _read_json(folder / "analysis.json")
    if summary is not None and all(key in summary for key in CURRENT_ANALYSIS_KEYS):
        return RunData(folder, params, summary)
    try:
        atoms = find_dump(folder, "final_atoms.dump", "*atoms*.dump")
        contacts = find_dump(folder, "final_contacts.dump", "*contacts*.dump")
        if atoms is None:
            raise FileNotFoundError(f"{folder}: no final_atoms.dump")
        run = analyse_run(atoms, contacts, params, options or AnalysisOptions(n_bootstrap=0))
    except (FileNotFoundError, ValueError, KeyError, OSError) as exc:
        raise InputError(f"{folder}: analysis failed: {exc}") from None
    return RunData(folder, params, analysis_summary(run), analysed_now=True)


def _parameter_text(value) -> str:
    if value is None:
        return "unset"
    try:
        number = float(value)
    except (TypeError, ValueError):
        return str(value)
    return f"{number:.6g}" if math.isfinite(number) else str(value)


def physics_signature(params: dict) -> tuple[tuple[str, str], ...]:
    """(name, value) of every deck variable that is physics (not in :data:`adpack.study.NOT_PHYSICS`)."""
    names = [name for name in deck_variables(SCENE) if name not in study.NOT_PHYSICS]
    return tuple((name, _parameter_text(params.get(name))) for name in names)


@dataclass(frozen=True)
class Statistic:
    """A mean over runs (or over cases) with its standard error (ddof = 1; NaN for one value) and its count."""

    mean: float
    sem: float
    n: int


def statistic(values: Iterable[float | None]) -> Statistic | None:
    """Mean and standard error of the finite values; None if there is none."""
    data = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not data:
        return None
    mean, sem = study.mean_and_sem(data)
    return Statistic(mean, sem, len(data))


#: quantities a case table (study.csv) carries: quantity -> (mean column, sem column)
TABLE_COLUMNS = {"phi_slab": ("phi_mean", "phi_sem"), "Z_geometric_mean": ("Z_geometric_mean", "Z_geometric_sem")}


@dataclass
class Case:
    """The runs of one physics (or one row of a case table)."""

    key: CaseKey
    runs: list[RunData] = field(default_factory=list)
    variant: str = ""
    table_row: dict | None = None
    source: str = ""

    @property
    def Ad(self) -> float:
        """The adhesion number of the case (ρ from the runs' params, else the seed's 2500 kg/m³)."""
        rho = study.SEED_RHO
        if self.runs:
            rho = float(self.runs[0].params.get("rho", rho))
        return self.key.adhesion_number(rho)

    @property
    def n_seeds(self) -> int:
        """Number of runs (of a case table: its ``n_ok``)."""
        if self.table_row is not None:
            return int(float(self.table_row.get("n_ok") or 0))
        return len(self.runs)

    def values(self, getter: Callable[[RunData], float | None]) -> list[float | None]:
        """``getter`` of every run (a getter that raises KeyError or TypeError gives None)."""
        out = []
        for run in self.runs:
            try:
                out.append(getter(run))
            except (KeyError, TypeError, IndexError):
                out.append(None)
        return out

    def statistic(self, getter: Callable[[RunData], float | None], quantity: str | None = None) -> Statistic | None:
        """Mean ± s.e. over the runs of ``getter``; a case table gives its own mean and sem of ``quantity``."""
        if self.table_row is not None:
            if quantity not in TABLE_COLUMNS:
                return None
            mean_column, sem_column = TABLE_COLUMNS[quantity]
            mean = _float(self.table_row.get(mean_column))
            if mean is None:
                return None
            sem = _float(self.table_row.get(sem_column))
            return Statistic(mean, math.nan if sem is None else sem, self.n_seeds)
        return statistic(self.values(getter))


def _float(text) -> float | None:
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def read_case_table(path: Path) -> list[Case]:
    """The cases of a ``study.csv`` (L_rp is the deck's default: a study.csv does not record it).

    Raises
    ------
    InputError
        If the file is unreadable or lacks the columns rp, U0, w, N, n_ok, phi_mean.
    """
    path = Path(path)
    try:
        rows = list(csv.DictReader(path.read_text().splitlines()))
    except OSError as exc:
        raise InputError(f"{path}: cannot read the case table: {exc}") from None
    needed = {"rp", "U0", "w", "N", "n_ok", "phi_mean", "phi_sem"}
    if not rows or not needed <= set(rows[0]):
        raise InputError(f"{path}: not a study.csv (needs the columns {', '.join(sorted(needed))})")
    cases = []
    for row in rows:
        params = {name: row[name] for name in ("rp", "U0", "w", "N")}
        cases.append(Case(CaseKey.from_params(params), table_row=row, source=str(path)))
    return cases


def group_cases(runs: Sequence[RunData]) -> list[Case]:
    """Group runs by their physics (:func:`physics_signature`), in order of first appearance.

    Cases that share a :class:`CaseKey` get a ``variant``: the physics parameters in which they differ.
    """
    groups: dict[tuple, Case] = {}
    signatures: dict[tuple, dict[str, str]] = {}
    for run in runs:
        signature = physics_signature(run.params)
        if signature not in groups:
            groups[signature] = Case(CaseKey.from_params(run.params))
            signatures[signature] = dict(signature)
        groups[signature].runs.append(run)
    cases = list(groups.values())
    by_key: dict[CaseKey, list[tuple]] = {}
    for signature, case in groups.items():
        by_key.setdefault(case.key, []).append(signature)
    for members in by_key.values():
        if len(members) < 2:
            continue
        differing = [name for name in signatures[members[0]] if len({signatures[m][name] for m in members}) > 1]
        for signature in members:
            groups[signature].variant = ", ".join(f"{name} {signatures[signature][name]}" for name in differing)
    for case in cases:
        case.source = ", ".join(sorted({str(_study_of(run.folder)) for run in case.runs}))
    return cases


def _study_of(folder: Path) -> Path:
    """The study folder of a run folder laid out by a study (``STUDY/runs/<label>/seed-<seed>``), else itself."""
    return folder.parents[2] if folder.parent.parent.name == "runs" else folder


@dataclass
class CaseIndex:
    """Every case given, found by the seed's (rp, U0, w, N, L_rp).

    Run folders take precedence over case tables; of two tables holding a case, the first given is used.
    """

    cases: list[Case]

    def find(self, rp: float, U0: float, w: float, N: int = 1000, L_rp: float = 20.0) -> Case | None:
        """The case of (rp, U0, w, N, L_rp), or None.

        Raises
        ------
        AmbiguousCase
            If run folders of two physics match (``variant`` says how they differ).
        """
        matching = [case for case in self.cases if case.key.matches(rp, U0, w, N, L_rp)]
        with_runs = [case for case in matching if case.runs]
        if len(with_runs) > 1:
            raise AmbiguousCase(
                f"{matching[0].key.text()}: runs of {len(with_runs)} different physics "
                f"({'; '.join(case.variant for case in with_runs)}); give the folders of one"
            )
        if with_runs:
            return with_runs[0]
        return matching[0] if matching else None

    def sweep(self, N: int = 1000, L_rp: float = 20.0) -> list[Case]:
        """Every case of N spheres in a box of L_rp radii (one per key; the seed's Table II setting by default)."""
        keys = []
        for case in self.cases:
            if case.key.N == N and math.isclose(case.key.L_rp, L_rp) and case.key not in keys:
                keys.append(case.key)
        found = [self.find(k.rp, k.U0, k.w, k.N, k.L_rp) for k in keys]
        return sorted((case for case in found if case is not None), key=lambda case: case.Ad)

    def runs(self) -> list[RunData]:
        """Every run of every case."""
        return [run for case in self.cases for run in case.runs]


def load_inputs(paths: Sequence[Path], reanalyse: bool = False) -> CaseIndex:
    """Read every input (module docstring) into a :class:`CaseIndex`; any bad input stops before any work.

    Raises
    ------
    InputError
        Naming the first input that is not usable.
    """
    folders: list[Path] = []
    tables: list[Path] = []
    for path in map(Path, paths):
        if path.suffix == ".csv":
            if not path.is_file():
                raise InputError(f"{path}: case table not found")
            tables.append(path)
        else:
            folders.extend(run_folders(path))
    for folder in folders:
        if not (folder / "params.json").is_file():
            raise InputError(f"{folder}: no params.json (not a run folder)")
    runs = [load_run(folder, reanalyse) for folder in folders]
    cases = group_cases(runs)
    for table in tables:
        cases.extend(read_case_table(table))
    return CaseIndex(cases)
