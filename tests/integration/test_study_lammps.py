"""``adpack study`` with the real LAMMPS: a tiny two-case, two-seed study, its rerun, and a resumed kill.

The runs are made small (40 particles in a 10 rp box, H = 2 L, a short settle window; a lower restitution and a
looser settle speed so that every one of the four deterministic runs settles within the automatic step limit):
the test checks the study machinery, not the physics of the packings. About 20 s on 2 cores.
"""

from __future__ import annotations

import json

import pytest
from adpack import cli, study

SMALL = ["--N", "40", "--L_rp", "10", "--H_L", "2", "--settle_periods", "100", "--e", "0.3", "--settle_speed", "0.2"]


@pytest.fixture
def count_launches(monkeypatch):
    """Count the ``adpack run`` subprocesses the study starts (each one LAMMPS run)."""
    calls: list[study.Job] = []
    original = study.SubprocessLauncher.__call__

    def counting(self, job):
        calls.append(job)
        return original(self, job)

    monkeypatch.setattr(study.SubprocessLauncher, "__call__", counting)
    return calls


def test_tiny_study_runs_resumes_and_redoes_a_killed_run(lammps, tmp_path, capsys, count_launches):
    out = tmp_path / "study"
    argv = [
        "study",
        "--Ad",
        "48,2.4",
        "--seeds",
        "2",
        "--jobs",
        "2",
        "--out",
        str(out),
        "--bootstrap",
        "10",
        "--lmp",
        str(lammps.lmp),
        "--plugin",
        str(lammps.plugin),
        *SMALL,
    ]
    assert cli.main(argv) == 0, capsys.readouterr()
    text = capsys.readouterr().out
    assert len(count_launches) == 4 and text.count("start ") == 4 and text.count("end   ") == 4

    runs = sorted((out / "runs").glob("*/seed-*"))
    assert len(runs) == 4
    for folder in runs:
        record = json.loads((folder / "run.json").read_text())
        assert record["returncode"] == 0 and record["np"] == 1
        params = json.loads((folder / "params.json").read_text())
        assert params["N"] == 40 and str(params["seed"]) == folder.name.removeprefix("seed-")
        assert (folder / "analysis.json").is_file()
    assert len({json.loads((f / "params.json").read_text())["seed"] for f in runs}) == 4

    lines = (out / "study.csv").read_text().splitlines()
    header = lines[0].split(",")
    rows = [dict(zip(header, line.split(","))) for line in lines[1:]]
    assert [r["label"] for r in rows] == ["Ad48", "Ad2.4"]
    for row, ad in zip(rows, (48.0, 2.4)):
        assert float(row["Ad"]) == pytest.approx(ad, rel=1e-9)
        assert row["n_runs"] == row["n_ok"] == "2"
        assert 0 < float(row["phi_mean"]) < 0.74 and float(row["phi_sem"]) >= 0
        assert float(row["Z_geometric_mean"]) > 0
    run_lines = (out / "study_runs.csv").read_text().splitlines()
    assert len(run_lines) == 1 + 4
    status = run_lines[0].split(",").index("status")
    assert [line.split(",")[status] for line in run_lines[1:]] == ["ok"] * 4
    assert (out / "study_phi_Z_vs_Ad.png").stat().st_size > 5000
    cases_csv, runs_csv = (out / "study.csv").read_text(), (out / "study_runs.csv").read_text()
    run_records = {f: (f / "run.json").read_text() for f in runs}

    # the same command again: everything is finished, no LAMMPS, the same tables
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert len(count_launches) == 4 and "start " not in text and "4 skipped" in text
    assert (out / "study.csv").read_text() == cases_csv and (out / "study_runs.csv").read_text() == runs_csv
    assert all((f / "run.json").read_text() == before for f, before in run_records.items())

    # a kill: one run folder without run.json -> moved aside, exactly that run redone
    killed = runs[1]
    (killed / "run.json").unlink()
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert [job.folder for job in count_launches[4:]] == [killed]
    assert text.count("start ") == 1 and "3 skipped" in text
    assert json.loads((killed / "run.json").read_text())["returncode"] == 0
    moved = list((out / "failed").iterdir())
    assert len(moved) == 1 and moved[0].name == f"{killed.parent.name}-{killed.name}-1"
    assert (moved[0] / "final_atoms.dump").is_file() and not (moved[0] / "run.json").exists()
    assert (out / "study.csv").read_text().splitlines()[0] == cases_csv.splitlines()[0]
    assert all((f / "run.json").read_text() == before for f, before in run_records.items() if f != killed)
