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
3. runs the pending jobs, ``jobs`` at a time, each one rank of the engine (the launcher is injectable);
4. analyses each finished run (:func:`adpack.pipeline.analyse_run`, :func:`adpack.report.write_analysis`
   -> ``analysis.json``);
5. writes ``study_runs.csv`` (one row per run), ``study.csv`` (one row per case: mean and standard error over
   the seeds) and the figure ``study_phi_Z_vs_Ad.png``, all atomically; where one Ad is reached by several
   (rp, U0, w), also the collapse table and figure (:mod:`adpack.analysis.collapse`); where the cases hold
   two or more particle radii, the scatter about the seed's fits per regime and φ, Z against Ad coloured by
   r_p (:mod:`adpack.analysis.fit_scatter`).

The adhesion number is Ad = w / (2 rho U0^2 R), R = rp / 2 (:func:`adpack.formulas.adhesion_number`).

One job per module, each importing only the ones before it:

- :mod:`adpack.study.layout`: the study (:class:`StudySpec` of :class:`Case`), its jobs and run folders, the
  files of ``DIR``, the state of a run folder;
- :mod:`adpack.study.presets`: the named case lists (``--preset``) and the seed's tables;
- :mod:`adpack.study.plan`: the command line's study (:func:`build_spec`), the checks before a run, the
  printed plan and the Slurm job array (``--plan``);
- :mod:`adpack.study.collect`: records, statistics, the tables and figures, ``--collect``;
- :mod:`adpack.study.launch`: running the jobs (:func:`run_study`);
- :mod:`adpack.study.command`: the ``adpack study`` command line (not imported here).

This package re-exports their public names: ``adpack.study.run_study`` is ``adpack.study.launch.run_study``.
"""

from __future__ import annotations

from .collect import (
    NOT_PHYSICS,
    CaseSummary,
    RunRecord,
    StudyOutcome,
    analyse_folder,
    check_run_folder,
    collect,
    collected_label,
    collected_labels,
    earlier_collect,
    mean_and_sem,
    record_from_folder,
    summarise_cases,
    write_outputs,
)
from .launch import (
    Launcher,
    SubprocessLauncher,
    run_study,
)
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
    STUDY_VARIABLES,
    Case,
    Job,
    StudyError,
    StudySpec,
    check_study_folder,
    default_study_folder,
    folder_state,
    liggghts_seed,
    make_jobs,
    move_aside,
    read_json,
    seed_for,
)
from .plan import (
    DEFAULT_HOURS,
    SPHERES_PER_RANK,
    adpack_executable,
    array_script,
    build_spec,
    check_bounds,
    check_tools,
    job_spheres,
    parse_ad_list,
    parse_case,
    plan_argument_lists,
    plan_commands,
    ranks_for,
    tool_arguments,
    write_slurm_plan,
)
from .presets import (
    FIG3_AD,
    FIG3_MAX_U0_AD,
    FIG3_MIN_U0,
    GRID_RP,
    GRID_U0,
    GRID_W,
    PRESETS,
    SEED_RHO,
    Preset,
    ad_label,
    case_from_ad,
    fig3_case,
    preset_listing,
    seed_table,
    triple_label,
)

__all__ = [
    "CASES_CSV",
    "CASE_STEMS",
    "COLLAPSE_CSV",
    "COLLAPSE_FIGURE",
    "GRID_FIGURE",
    "SCATTER_CSV",
    "COLLECT_FILE",
    "Case",
    "CaseSummary",
    "DEFAULT_HOURS",
    "FIG3_AD",
    "FIG3_MAX_U0_AD",
    "FIG3_MIN_U0",
    "FIGURE_FILE",
    "GRID_RP",
    "GRID_U0",
    "GRID_W",
    "Job",
    "Launcher",
    "NOT_PHYSICS",
    "PRESETS",
    "Preset",
    "QUANTITIES",
    "RUNS_CSV",
    "RunRecord",
    "SCENE",
    "SEED_RHO",
    "SPHERES_PER_RANK",
    "STUDY_FILE",
    "STUDY_VARIABLES",
    "StudyError",
    "StudyOutcome",
    "StudySpec",
    "SubprocessLauncher",
    "ad_label",
    "adpack_executable",
    "analyse_folder",
    "array_script",
    "build_spec",
    "case_from_ad",
    "check_bounds",
    "check_run_folder",
    "check_study_folder",
    "check_tools",
    "collect",
    "collected_label",
    "collected_labels",
    "default_study_folder",
    "earlier_collect",
    "fig3_case",
    "folder_state",
    "job_spheres",
    "liggghts_seed",
    "make_jobs",
    "mean_and_sem",
    "move_aside",
    "parse_ad_list",
    "parse_case",
    "plan_argument_lists",
    "plan_commands",
    "preset_listing",
    "ranks_for",
    "read_json",
    "record_from_folder",
    "run_study",
    "seed_for",
    "seed_table",
    "summarise_cases",
    "tool_arguments",
    "triple_label",
    "write_outputs",
    "write_slurm_plan",
]
