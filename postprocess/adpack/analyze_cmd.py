"""``adpack analyze``: run folders or dumps -> ``analysis.json`` and PNG figures.

Usage::

    adpack analyze RUN_DIR [RUN_DIR ...] [--out DIR]
    adpack analyze --atoms DUMP [--contacts DUMP_LOCAL] [--params PARAMS_JSON] [--out DIR]

A run folder (written by ``adpack run``) holds ``params.json`` (the deck's
variables, SI) and the dumps ``final_atoms.dump`` and ``final_contacts.dump``
(else the single ``*atoms*.dump`` / ``*contacts*.dump``).  Each run's results
go into its own folder (or ``--out`` for a single run or bare dumps); with
several run folders a table and the φ, Z against Ad figure of all of them go
into ``--out`` (default: the folders' common parent).  Files are written
atomically and only after the analysis succeeded.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from dataclasses import astuple, dataclass, fields
from pathlib import Path

from .pipeline import AnalysisOptions, analyse_run, find_dump
from .plotting import adhesion_figure, save_png_atomic
from .readers.contacts import ContactColumns
from .readers.lammps_text import DumpFormatError
from .report import RunRow, summary_line, write_analysis
from .results_io import write_csv_atomic

SUMMARY_FILE = "runs_summary.csv"
SUMMARY_FIGURE = "runs_phi_Z_vs_Ad.png"


class InputError(Exception):
    """Bad command-line input; the message names the file or option."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("run_dirs", nargs="*", metavar="RUN_DIR", help="run folders (params.json + dumps)")
    parser.add_argument(
        "--atoms", metavar="DUMP", help="a dump custom file (id type x y z radius ...) instead of run folders"
    )
    parser.add_argument("--contacts", metavar="DUMP_LOCAL", help="dump local of compute pair/local (with --atoms)")
    parser.add_argument("--params", metavar="JSON", help="run parameters (rp, rho, w, U0) for Ad (with --atoms)")
    parser.add_argument(
        "--out", metavar="DIR", help="output folder (default: the run folder, or the atoms dump's folder)"
    )
    parser.add_argument(
        "--contact-columns",
        metavar="MAP",
        default="",
        help="map contact quantities to dump columns, e.g. "
        "'id_i=c_ids[1],id_j=c_ids[2],normal_force=c_pf[1],state=c_pf[7]' "
        "(names or 0-based positions; default: by position after the two ids)",
    )
    parser.add_argument(
        "--contact-tolerance",
        type=float,
        default=0.0,
        help="geometric contact if distance < (r_i + r_j)(1 + TOL) (default 0, the seed's definition)",
    )
    parser.add_argument(
        "--small-force-range", default="0,0.5", metavar="LO,HI", help="range of f for θ (default 0,0.5)"
    )
    parser.add_argument(
        "--large-force-range", default="1.5,inf", metavar="LO,HI", help="range of f for β (default 1.5,inf)"
    )
    parser.add_argument(
        "--bootstrap", type=int, default=100, metavar="N", help="bootstrap resamples for the P(f) fits (default 100)"
    )
    parser.add_argument("--no-figures", action="store_true", help="write analysis.json only")


def _parse_range(option: str, text: str) -> tuple[float, float]:
    try:
        lo, hi = (float(part) for part in text.split(","))
    except ValueError:
        raise InputError(f"{option} must be 'LO,HI' (numbers), got {text!r}") from None
    if not (lo >= 0 and hi > lo):
        raise InputError(f"{option} needs 0 <= LO < HI, got {text!r}")
    return lo, hi


def _parse_columns(text: str) -> ContactColumns:
    if not text.strip():
        return ContactColumns()
    mapping: dict[str, str | int] = {}
    for item in text.split(","):
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise InputError(f"--contact-columns: expected QUANTITY=COLUMN, got {item!r}")
        value = value.strip()
        mapping[key.strip()] = int(value) if value.isdigit() else value
    try:
        return ContactColumns.from_mapping(mapping)
    except ValueError as exc:
        raise InputError(f"--contact-columns: {exc}") from None


def _read_params(path: Path) -> dict:
    if not path.is_file():
        raise InputError(f"parameters file not found: {path}")
    try:
        params = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise InputError(f"cannot read parameters file {path}: {exc}") from None
    if not isinstance(params, dict):
        raise InputError(f"parameters file {path} must hold a JSON object, found {type(params).__name__}")
    return params


def _options(args: argparse.Namespace) -> AnalysisOptions:
    if args.bootstrap < 0:
        raise InputError(f"--bootstrap must be >= 0, got {args.bootstrap}")
    if not (math.isfinite(args.contact_tolerance) and args.contact_tolerance >= 0):
        raise InputError(f"--contact-tolerance must be >= 0, got {args.contact_tolerance}")
    return AnalysisOptions(
        contact_columns=_parse_columns(args.contact_columns),
        contact_tolerance=args.contact_tolerance,
        small_force_range=_parse_range("--small-force-range", args.small_force_range),
        large_force_range=_parse_range("--large-force-range", args.large_force_range),
        n_bootstrap=args.bootstrap,
    )


@dataclass(frozen=True)
class AnalysisJob:
    """One analysis: its dumps and parameters, where its results go, and its label in the printed lines."""

    atoms: Path
    contacts: Path | None
    params: dict | None
    out: Path
    label: str
    run_dir: Path | None = None  # the run folder, when the job is one

    @property
    def source(self) -> Path:
        """What error messages name: the run folder, else the atoms dump."""
        return self.run_dir or self.atoms


def _jobs(args: argparse.Namespace) -> list[AnalysisJob]:
    """Resolve the inputs of every analysis, checking that they exist, before anything runs."""
    if args.atoms and args.run_dirs:
        raise InputError("give either RUN_DIR ... or --atoms DUMP, not both")
    if not args.atoms and not args.run_dirs:
        raise InputError("nothing to analyse: give RUN_DIR ... or --atoms DUMP")
    if args.atoms:
        atoms = Path(args.atoms)
        if not atoms.is_file():
            raise InputError(f"--atoms: file not found: {atoms}")
        contacts = Path(args.contacts) if args.contacts else None
        if contacts is not None and not contacts.is_file():
            raise InputError(f"--contacts: file not found: {contacts}")
        params = _read_params(Path(args.params)) if args.params else None
        out = Path(args.out) if args.out else atoms.parent
        return [AnalysisJob(atoms, contacts, params, out, atoms.stem)]
    if args.contacts or args.params:
        raise InputError("--contacts and --params go with --atoms; a run folder provides its own")
    jobs = []
    for name in args.run_dirs:
        run_dir = Path(name)
        if not run_dir.is_dir():
            raise InputError(f"run folder not found: {run_dir}")
        params = _read_params(run_dir / "params.json")
        try:
            atoms = find_dump(run_dir, "final_atoms.dump", "*atoms*.dump")
            contacts = find_dump(run_dir, "final_contacts.dump", "*contacts*.dump")
        except FileNotFoundError as exc:
            raise InputError(str(exc)) from None
        if atoms is None:
            raise InputError(f"{run_dir}: no final_atoms.dump (nor any *atoms*.dump) in the run folder")
        out = Path(args.out) if (args.out and len(args.run_dirs) == 1) else run_dir
        jobs.append(AnalysisJob(atoms, contacts, params, out, run_dir.name, run_dir))
    return jobs


def _write_collection(summaries: list[dict], labels: list[str], out_dir: Path, figures: bool) -> None:
    rows = [RunRow.from_summary(summary) for summary in summaries]
    header = [f.name for f in fields(RunRow)]
    write_csv_atomic(out_dir / SUMMARY_FILE, header, [astuple(row) for row in rows])
    if figures:
        points = [row.point(label) for row, label in zip(rows, labels)]
        save_png_atomic(adhesion_figure(points, title=f"{len(points)} runs"), out_dir / SUMMARY_FIGURE)


def _collection_folder(args: argparse.Namespace, jobs: list[AnalysisJob]) -> Path:
    """``--out``, else the run folders' common parent; the parent of a run folder rather than that folder."""
    folders = {Path(job.run_dir).resolve() for job in jobs}
    out_dir = Path(args.out) if args.out else Path(os.path.commonpath([str(folder) for folder in folders]))
    if out_dir in folders and len({job.run_dir for job in jobs}) > 1:
        out_dir = out_dir.parent
    return out_dir


def main(args: argparse.Namespace) -> int:
    try:
        options = _options(args)
        jobs = _jobs(args)
    except InputError as exc:
        print(f"adpack analyze: {exc}", file=sys.stderr)
        return 2
    summaries, labels, failures = [], [], 0
    for job in jobs:
        try:
            run = analyse_run(job.atoms, job.contacts, job.params, options)
            summary = write_analysis(run, job.out, run_dir=job.run_dir, figures=not args.no_figures)
        except (DumpFormatError, FileNotFoundError, ValueError, KeyError, OSError) as exc:
            message = str(exc).strip("'\"")
            print(f"adpack analyze: {job.source}: {message}", file=sys.stderr)
            failures += 1
            continue
        summaries.append(summary)
        labels.append(job.label)
        print(summary_line(job.label, summary, job.out))
        for warning in run.warnings:
            print(f"adpack analyze: {job.label}: warning: {warning}", file=sys.stderr)
    if len(jobs) > 1 and summaries:
        out_dir = _collection_folder(args, jobs)
        try:
            _write_collection(summaries, labels, out_dir, not args.no_figures)
            print(f"{len(summaries)} runs: {out_dir / SUMMARY_FILE}")
        except OSError as exc:
            print(f"adpack analyze: cannot write the summary into {out_dir}: {exc}", file=sys.stderr)
            failures += 1
    return 1 if failures else 0
