"""``analysis.json`` and ``runs_summary.csv`` stay as they were: keys (in order) and values of a small synthetic
run, compared with the files the analysis wrote before its pipeline was split into computing and reporting
(issue 13 item 6).

Three ways in: ``adpack analyze RUN_DIR`` (a two-frame atoms dump, a contact dump and params.json),
``adpack analyze --atoms DUMP --params JSON`` (no contact dump; params without U0), and a study's
:func:`adpack.study.analyse_folder`; two run folders also give ``runs_summary.csv``.  Folder names are
replaced by ``<tmp>``.  Each number is compared to the precision the code determines it to (``_tolerance``):
counts exactly, fits to their optimiser's tolerance, arithmetic to round-off.

If the output is changed on purpose, regenerate the golden file:
``ADPACK_REGENERATE_GOLDEN=1 .venv/bin/python -m pytest tests/python/test_analysis_json_golden.py``.
"""

from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from adpack import study
from adpack.analysis import coordination, forces, logbin_counts
from adpack.cli import main
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns, synthetic_contacts
from packings import random_sequential_addition

GOLDEN = Path(__file__).parent / "data" / "analysis_golden.json"
SCALE = 1e-6


def _make_run(folder: Path, U0: float, seed: int) -> None:
    positions = random_sequential_addition(0.35, 6.0, 8.0, 0.5, seed=seed)
    radii = np.full(len(positions), 0.5 * 1.03)
    columns, _ = synthetic_contacts(positions, radii, 6.0, np.random.default_rng(seed), neck_gap=0.01)
    for length in ("c_pf[5]", "c_pf[6]"):  # the contact radius and the overlap, in metres
        columns[length] = columns[length] * SCALE
    folder.mkdir(parents=True)
    lo, hi = [0, 0, -SCALE], [6 * SCALE, 6 * SCALE, 12 * SCALE]
    lower = positions[:, 2] < 4.0  # an earlier frame: the lower half had landed
    text = atoms_frame_text(2000, lo, hi, sphere_columns(positions[lower] * SCALE, radii[lower] * SCALE))
    text += atoms_frame_text(4000, lo, hi, sphere_columns(positions * SCALE, radii * SCALE))
    (folder / "final_atoms.dump").write_text(text)
    (folder / "final_contacts.dump").write_text(local_frame_text(4000, lo, hi, columns))
    params = {"rp": 0.5 * SCALE, "rho": 2500.0, "w": 0.03, "U0": U0, "N": len(positions), "Ad": 0.03 / U0**2}
    (folder / "params.json").write_text(json.dumps(params))


def _normalised(value, tmp: str):
    if isinstance(value, dict):
        return {key: _normalised(item, tmp) for key, item in value.items()}
    if isinstance(value, list):
        return [_normalised(item, tmp) for item in value]
    if isinstance(value, str):
        return value.replace(tmp, "<tmp>")
    return value


def _cell(text: str):
    try:
        return float(text)
    except ValueError:
        return text


def _outputs(tmp_path: Path) -> dict:
    tmp = str(tmp_path)
    _make_run(tmp_path / "runs" / "a", 1.0, 4)
    _make_run(tmp_path / "runs" / "b", 0.5, 5)
    assert main(["analyze", str(tmp_path / "runs" / "a"), str(tmp_path / "runs" / "b"), "--no-figures"]) == 0
    bare = tmp_path / "bare"
    bare.mkdir()
    shutil.copy(tmp_path / "runs" / "a" / "final_atoms.dump", bare / "atoms.dump")
    (bare / "params.json").write_text(json.dumps({"rp": 0.5 * SCALE, "rho": 2500.0, "w": 0.03}))
    code = main(["analyze", "--atoms", str(bare / "atoms.dump"), "--params", str(bare / "params.json"),
                 "--no-figures", "--bootstrap", "10"])  # fmt: skip
    assert code == 0
    folder = tmp_path / "study" / "runs" / "a" / "seed-1"
    shutil.copytree(tmp_path / "runs" / "a", folder)
    (folder / "analysis.json").unlink()
    study.analyse_folder(folder)
    read = lambda path: _normalised(json.loads(path.read_text()), tmp)  # noqa: E731
    return {
        "run_folder": read(tmp_path / "runs" / "a" / "analysis.json"),
        "bare_dump": read(bare / "analysis.json"),
        "study_folder": read(folder / "analysis.json"),
        "runs_summary_csv": _summary_rows(_normalised((tmp_path / "runs" / "runs_summary.csv").read_text(), tmp)),
    }


#: How closely each kind of number is determined: what the code guarantees, so that a supported version of
#: numpy/scipy/MDAnalysis passes and a real change does not. Counts and labels: exactly.
#: - the least-squares normal fit of P(Z) (its mean, variance and their errors): trf stops once a step is below
#:   NORMAL_FIT_TOLERANCE of the parameters, so they are known to about ten times that, relative;
#: - the exponents theta and beta of P(f) and everything computed from them (their errors, bootstrap spreads):
#:   the theta-beta alternation stops at changes below EXPONENT_CONVERGENCE, so they are known to about ten
#:   times that, absolute; the number of alternations it took may differ by one; the log-bin count exponents
#:   are known better than that, their amplitudes to LOGBIN_RELATIVE;
#: - everything else is arithmetic on the dumps (sums, means, histograms, g(r)): summation order only.
FIT_RELATIVE = 10 * coordination.NORMAL_FIT_TOLERANCE
EXPONENT_ABSOLUTE = 10 * forces.EXPONENT_CONVERGENCE
#: the Poisson fits of the log-bin counts (their exponents fall under EXPONENT_ABSOLUTE): Newton's method stops
#: at steps below POISSON_FIT_TOLERANCE (1 + the largest parameter), so the amplitudes are known to ten times that
LOGBIN_RELATIVE = 10 * logbin_counts.POISSON_FIT_TOLERANCE
ARITHMETIC_RELATIVE = 1e-12


def _tolerance(where: str) -> tuple[float, float]:
    """(relative, absolute) tolerance of the float at path ``where`` (e.g. ``.run_folder.Z_network_fit.mean``)."""
    name = where.rsplit(".", 1)[-1]
    if "theta" in where or "beta" in where:
        return 0.0, EXPONENT_ABSOLUTE
    if "_fit." in where and name in ("mean", "variance", "mean_error", "variance_error"):
        return FIT_RELATIVE, 0.0
    if ".Z_definitions." in where and name in ("fit_mean", "fit_variance", "fit_sigma"):
        return FIT_RELATIVE, 0.0
    if "logbin_counts" in where and name.startswith("log_amplitude"):
        return LOGBIN_RELATIVE, 0.0
    return ARITHMETIC_RELATIVE, 0.0


def _compare(actual, expected, where: str = "") -> None:
    if isinstance(expected, dict):
        assert isinstance(actual, dict), where
        assert list(actual) == list(expected), f"{where}: keys differ"
        for key in expected:
            _compare(actual[key], expected[key], f"{where}.{key}")
    elif isinstance(expected, list):
        assert isinstance(actual, list) and len(actual) == len(expected), where
        for i, (a, e) in enumerate(zip(actual, expected)):
            _compare(a, e, f"{where}[{i}]")
    elif isinstance(expected, float) and not isinstance(actual, bool):
        assert isinstance(actual, (int, float)), where
        rel, abs_ = _tolerance(where)
        assert math.isclose(actual, expected, rel_tol=rel, abs_tol=abs_), f"{where}: {actual!r} != {expected!r}"
    elif where.endswith(".iterations"):
        assert abs(actual - expected) <= 1, f"{where}: {actual!r} != {expected!r}"
    else:
        assert actual == expected, where


def _summary_rows(text: str) -> list[dict]:
    """runs_summary.csv as one dict per run (column name -> cell), so each cell is compared by its name."""
    lines = text.splitlines()
    header = lines[0].split(",")
    return [{name: _cell(cell) for name, cell in zip(header, line.split(","))} for line in lines[1:]]


def test_analysis_outputs_are_the_golden_ones(tmp_path):
    outputs = _outputs(tmp_path)
    if os.environ.get("ADPACK_REGENERATE_GOLDEN") == "1":
        GOLDEN.parent.mkdir(exist_ok=True)
        GOLDEN.write_text(json.dumps(outputs, indent=1) + "\n")
        pytest.skip(f"regenerated {GOLDEN.name}")
    golden = json.loads(GOLDEN.read_text())
    _compare(outputs, golden)
