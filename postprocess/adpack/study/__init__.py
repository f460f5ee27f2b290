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
   (rp, U0, w), also the collapse table and figure (:mod:`adpack.analysis.collapse`).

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

from .collect import NOT_PHYSICS as NOT_PHYSICS
from .collect import CaseSummary as CaseSummary
from .collect import RunRecord as RunRecord
from .collect import StudyOutcome as StudyOutcome
from .collect import analyse_folder as analyse_folder
from .collect import check_run_folder as check_run_folder
from .collect import collect as collect
from .collect import collected_label as collected_label
from .collect import collected_labels as collected_labels
from .collect import earlier_collect as earlier_collect
from .collect import mean_and_sem as mean_and_sem
from .collect import record_from_folder as record_from_folder
from .collect import summarise_cases as summarise_cases
from .collect import write_outputs as write_outputs
from .launch import Launcher as Launcher
from .launch import SubprocessLauncher as SubprocessLauncher
from .launch import run_study as run_study
from .layout import CASE_STEMS as CASE_STEMS
from .layout import CASES_CSV as CASES_CSV
from .layout import COLLAPSE_CSV as COLLAPSE_CSV
from .layout import COLLAPSE_FIGURE as COLLAPSE_FIGURE
from .layout import COLLECT_FILE as COLLECT_FILE
from .layout import FIGURE_FILE as FIGURE_FILE
from .layout import QUANTITIES as QUANTITIES
from .layout import RUNS_CSV as RUNS_CSV
from .layout import SCENE as SCENE
from .layout import STUDY_FILE as STUDY_FILE
from .layout import STUDY_VARIABLES as STUDY_VARIABLES
from .layout import Case as Case
from .layout import Job as Job
from .layout import StudyError as StudyError
from .layout import StudySpec as StudySpec
from .layout import check_study_folder as check_study_folder
from .layout import default_study_folder as default_study_folder
from .layout import folder_state as folder_state
from .layout import liggghts_seed as liggghts_seed
from .layout import make_jobs as make_jobs
from .layout import move_aside as move_aside
from .layout import read_json as read_json
from .layout import seed_for as seed_for
from .plan import DEFAULT_HOURS as DEFAULT_HOURS
from .plan import SPHERES_PER_RANK as SPHERES_PER_RANK
from .plan import adpack_executable as adpack_executable
from .plan import array_script as array_script
from .plan import build_spec as build_spec
from .plan import check_bounds as check_bounds
from .plan import check_tools as check_tools
from .plan import job_spheres as job_spheres
from .plan import parse_ad_list as parse_ad_list
from .plan import parse_case as parse_case
from .plan import plan_argument_lists as plan_argument_lists
from .plan import plan_commands as plan_commands
from .plan import ranks_for as ranks_for
from .plan import tool_arguments as tool_arguments
from .plan import write_slurm_plan as write_slurm_plan
from .presets import FIG3_AD as FIG3_AD
from .presets import FIG3_MAX_U0_AD as FIG3_MAX_U0_AD
from .presets import FIG3_MIN_U0 as FIG3_MIN_U0
from .presets import GRID_RP as GRID_RP
from .presets import GRID_U0 as GRID_U0
from .presets import GRID_W as GRID_W
from .presets import PRESETS as PRESETS
from .presets import SEED_RHO as SEED_RHO
from .presets import Preset as Preset
from .presets import ad_label as ad_label
from .presets import case_from_ad as case_from_ad
from .presets import fig3_case as fig3_case
from .presets import preset_listing as preset_listing
from .presets import seed_table as seed_table
from .presets import triple_label as triple_label
