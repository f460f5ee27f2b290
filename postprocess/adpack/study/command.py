"""``adpack study``: a sweep of the deposition scene over cases × seeds, resumable, with a summary table and figure.

Usage::

    adpack study --preset table1 [--seeds 3] [--jobs J] [--out DIR] [--NAME VALUE ...]
    adpack study --Ad 48,9.6,4.8 [--rp 1e-6 --w 0.03] ...      # U0 from Ad with the runs' rp, w, rho
    adpack study --case 1e-6,0.5,0.03 --case 5e-6,0.5,0.03 ...  # explicit rp,U0,w (SI)
    adpack study ... --plan                                     # print the pending `adpack run` commands
    adpack study ... --engine liggghts                          # the runs in LIGGGHTS (inputs/liggghts/)
    adpack study --collect RUN_DIR [RUN_DIR ...] --out DIR      # summarise run folders made elsewhere
                                                                # (merged with an earlier --collect in DIR;
                                                                # --force replaces it)
    adpack study --list-presets

Exactly one of ``--preset``, ``--Ad`` and ``--case`` gives the cases.  Any other ``--NAME VALUE`` is a deck
variable passed to every run (``adpack run deposition --list-params``).  Running the same command again with
the same ``--out`` continues the study: finished runs are skipped, unfinished ones are moved to
``DIR/failed/`` and run again.  See :mod:`adpack.study` for the layout and the outputs; this module is the
command line only, a thin layer over that package.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from ..interrupts import Interrupted, SignalForwarder
from ..pipeline import AnalysisOptions
from .collect import check_run_folder, collect
from .launch import run_study
from .layout import CASES_CSV, StudyError, check_study_folder, default_study_folder, folder_state, make_jobs
from .plan import build_spec, job_spheres, plan_argument_lists, plan_commands, write_slurm_plan
from .presets import PRESETS, preset_listing

#: cli.py hands the unparsed ``--NAME VALUE`` pairs (deck variables) to this module in ``args.extra``
ACCEPTS_EXTRA = True


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``adpack study``; deck parameters (``--NAME VALUE``) are taken from the leftovers."""
    parser.allow_abbrev = False  # --N must never be read as an abbreviation of a study option
    cases = parser.add_argument_group("cases (give exactly one)")
    cases.add_argument("--preset", metavar="NAME", help=f"a named case list: {', '.join(PRESETS)}")
    cases.add_argument("--Ad", metavar="A1,A2,...", help="adhesion numbers; U0 from Ad with the runs' rp, w, rho")
    cases.add_argument("--case", action="append", metavar="rp,U0,w", help="an explicit case (SI); repeatable")
    parser.add_argument("--seeds", type=int, default=3, metavar="K", help="seeds per case (default 3)")
    parser.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        metavar="J",
        help="concurrent single-rank LAMMPS runs (default: the number of CPUs)",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=None,
        metavar="DIR",
        help="study folder (default studies/<preset-or-custom>-<timestamp>); reuse it to resume",
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="reuse an --out that holds a different study; with --collect, replace the summary in --out instead of "
        "merging with it",
    )
    parser.add_argument(
        "--plan",
        nargs="?",
        const="commands",
        choices=("commands", "slurm"),
        default=None,
        help="commands (the default): print one `adpack run` command per pending run and exit (nothing is "
        "created); slurm: write them with --np K as a Slurm job array, OUT/plan/jobs.txt and OUT/plan/study.slurm",
    )
    parser.add_argument(
        "--ranks",
        type=int,
        default=None,
        metavar="K",
        help="--plan slurm: MPI ranks per run (default: one per 2000 spheres, at least 1; docs/performance.md)",
    )
    parser.add_argument(
        "--collect",
        nargs="+",
        type=Path,
        default=None,
        metavar="RUN_DIR",
        help="summarise finished run folders from anywhere into --out",
    )
    parser.add_argument("--list-presets", action="store_true", help="print the presets and their cases")
    parser.add_argument(
        "--engine", default="lammps", metavar="NAME", help="the runs' DEM program: lammps (default) or liggghts"
    )
    parser.add_argument(
        "--liggghts", type=Path, default=None, metavar="PATH", help="LIGGGHTS executable (--engine liggghts)"
    )
    parser.add_argument("--lmp", type=Path, default=None, metavar="PATH", help="LAMMPS executable for the runs")
    parser.add_argument("--plugin", type=Path, default=None, metavar="PATH", help="adpackplugin.so for the runs")
    parser.add_argument(
        "--bootstrap",
        type=int,
        default=100,
        metavar="N",
        help="bootstrap resamples of the P(f) fits in each run's analysis (default 100)",
    )
    parser.add_argument("--no-figure", action="store_true", help="skip study_phi_Z_vs_Ad.png (and study_collapse.png)")
    parser.epilog = "Deck parameters: --NAME VALUE for any deposition variable (adpack run deposition --list-params)."


def _run(args: argparse.Namespace, forwarder: SignalForwarder) -> int:
    if args.list_presets:
        print(preset_listing())
        return 0
    if args.bootstrap < 0:
        raise StudyError(f"--bootstrap {args.bootstrap}: must be >= 0")
    if args.jobs < 1:
        raise StudyError(f"--jobs {args.jobs}: must be >= 1")
    options = AnalysisOptions(n_bootstrap=args.bootstrap)
    extra = list(getattr(args, "extra", []) or [])
    if args.collect is not None:
        given = [
            name
            for name, value in (
                ("--preset", args.preset),
                ("--Ad", args.Ad),
                ("--case", args.case),
                ("--plan", args.plan),
            )
            if value
        ]
        if given or extra:
            raise StudyError(f"--collect takes run folders and --out only, not {' '.join(given + extra)}")
        for folder in args.collect:
            check_run_folder(folder)
        out = args.out if args.out is not None else default_study_folder("collect")
        outcome = collect(args.collect, out, options, figure=not args.no_figure, force=args.force)
        if outcome.merged:
            how = f"merged with the {outcome.merged} runs collected there before"
        elif outcome.replaced:
            how = f"replaced the earlier summary of {outcome.replaced} runs (--force)"
        else:
            how = "a new summary"
        print(
            f"{len(outcome.records)} runs in {len(outcome.cases)} cases ({outcome.analysed_only} analysed now; "
            f"{how}): {Path(out).absolute() / CASES_CSV}"
        )
        return 1 if outcome.failed else 0

    spec = build_spec(preset=args.preset, ad=args.Ad, case=args.case, seeds=args.seeds, extra=extra, engine=args.engine)
    out = args.out if args.out is not None else default_study_folder(spec.name)
    if args.plan:
        check_study_folder(Path(out).absolute(), spec, args.force)
        states = {job: folder_state(job) for job in make_jobs(spec, out)}
        jobs = [job for job, state in states.items() if state in ("absent", "unfinished")]
        for job in jobs:
            if states[job] == "unfinished":
                print(
                    f"# {job.folder} exists unfinished: move it aside before running its command "
                    "(adpack study does that itself)",
                    file=sys.stderr,
                )
        print(
            f"# {len(jobs)} of {len(states)} runs pending in study folder {Path(out).absolute()}; afterwards "
            f"run the same adpack study command with --out {Path(out).absolute()} to analyse and summarise them",
            file=sys.stderr,
        )
        if args.plan == "slurm":
            if not jobs:
                print("adpack study --plan slurm: no pending runs", file=sys.stderr)
                return 0
            if args.ranks is not None and args.ranks < 1:
                raise StudyError(f"--ranks {args.ranks}: must be >= 1")
            script, ranks = write_slurm_plan(
                plan_argument_lists(jobs, args.lmp, args.plugin, args.liggghts),
                [job_spheres(job) for job in jobs],
                Path(out).absolute() / "plan",
                args.ranks,
            )
            print(f"adpack study --plan slurm: {len(jobs)} runs on {ranks} rank(s) each; submit with: sbatch {script}")
            return 0
        for line in plan_commands(jobs, args.lmp, args.plugin, args.liggghts):
            print(line)
        return 0
    outcome = run_study(
        spec,
        out,
        args.jobs,
        lmp=args.lmp,
        plugin=args.plugin,
        liggghts=args.liggghts,
        force=args.force,
        options=options,
        figure=not args.no_figure,
        forwarder=forwarder,
    )
    print(
        f"study {spec.name}: {len(outcome.records)} runs ({outcome.skipped} skipped, {outcome.analysed_only} "
        f"analysed only, {len(outcome.moved_aside)} moved aside, {outcome.launched} run, {outcome.failed} not ok): "
        f"{Path(out).absolute() / CASES_CSV}"
    )
    return 1 if outcome.failed else 0


def main(args: argparse.Namespace) -> int:
    """Entry point of ``adpack study``: 0 when every run is ok, 1 if some failed, 2 on bad input, 128 + the signal
    number after SIGINT or SIGTERM (the runs it stopped have run.json status interrupted)."""
    with SignalForwarder() as forwarder:
        try:
            return _run(args, forwarder)
        except StudyError as exc:
            print(f"adpack study: {exc}", file=sys.stderr)
            return 2
        except Interrupted as exc:
            print(str(exc), file=sys.stderr, flush=True)
            return exc.exit_code
