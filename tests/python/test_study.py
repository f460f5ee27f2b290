"""``adpack study`` without LAMMPS: presets, seeds, bad input, --plan, statistics, resume, --collect.

The runs are faked: an injected launcher writes what ``adpack run`` would (params.json, synthetic final dumps,
run.json) and counts its calls, so the tests see exactly which runs the study launches.  The real LAMMPS study
is in tests/integration/test_study_lammps.py (a separate basename: pytest imports both
folders' tests as top-level modules, so two test_study.py would clash).
"""

from __future__ import annotations

import json
import math
import shlex
from pathlib import Path

import numpy as np
import pytest
from adpack import cli, study
from adpack.analysis.adhesion import SEED_TABLE_III
from adpack.pipeline import AnalysisOptions
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns, synthetic_contacts
from packings import random_sequential_addition

SCALE = 1e-6
FAST = AnalysisOptions(n_bootstrap=0)


def run_cli(*argv: str) -> int:
    return cli.main(["study", *argv])


def write_fake_run(
    folder: Path, assignments: dict[str, str], returncode: int = 0, wall: float = 2.0, dumps: bool = True, seed: int = 4
) -> None:
    """A run folder as ``adpack run deposition`` leaves it: params.json, the final dumps, run.json."""
    folder.mkdir(parents=True)
    params = {"scene": "deposition", "rho": 2500.0, "N": 0, **{k: float(v) for k, v in assignments.items()}}
    if dumps:
        rng = np.random.default_rng(seed)
        positions = random_sequential_addition(0.3, 10.0, 16.0, 0.5, seed=seed)
        radii = np.full(len(positions), 0.5 * 1.03)
        columns, _ = synthetic_contacts(positions, radii, 10.0, rng, neck_gap=0.01)
        columns["c_pf[5]"] = columns["c_pf[5]"] * SCALE
        columns["c_pf[6]"] = columns["c_pf[6]"] * SCALE
        lo, hi = [0, 0, -SCALE], [10 * SCALE, 10 * SCALE, 20 * SCALE]
        (folder / "final_atoms.dump").write_text(
            atoms_frame_text(4000, lo, hi, sphere_columns(positions * SCALE, radii * SCALE))
        )
        (folder / "final_contacts.dump").write_text(local_frame_text(4000, lo, hi, columns))
        params["N"] = len(positions)
    params["seed"] = int(assignments["seed"])
    (folder / "params.json").write_text(json.dumps(params))
    (folder / "run.json").write_text(
        json.dumps({"scene": "deposition", "assignments": assignments, "returncode": returncode, "wall_time_s": wall})
    )


class FakeLauncher:
    """Counts the jobs it is given and makes a finished (or failed) run folder for each."""

    def __init__(self, fail: set[int] | None = None):
        self.calls: list[study.Job] = []
        self.fail = fail or set()

    def __call__(self, job: study.Job) -> int:
        self.calls.append(job)
        code = 1 if job.seed in self.fail else 0
        write_fake_run(job.folder, job.assignments, returncode=code, seed=job.seed % 97 + 1)
        return code


def small_spec(seeds: int = 2) -> study.StudySpec:
    return study.build_spec(ad="48,2.4", seeds=seeds, extra=["--N", "12"])


def statuses(out: Path) -> list[str]:
    lines = (out / "study_runs.csv").read_text().splitlines()
    column = lines[0].split(",").index("status")
    return [line.split(",")[column] for line in lines[1:]]


# --- presets ----------------------------------------------------------------------------------------------------


def test_table1_preset_is_table_iii_cases_a_b_c():
    preset = study.PRESETS["table1"]
    ads = [case.adhesion_number(2500.0) for case in preset.cases]
    assert ads == [pytest.approx(a, rel=1e-9) for a in (48.0, 9.6, 4.8)]
    assert dict(preset.params)["L_rp"] == "20"
    # the rows of the shipped Table I with L = 20 rp are the preset's (rp, U0, w)
    rows = [r for r in study.seed_table(1) if float(r["L_um"]) == 20 * float(r["rp_um"])]
    assert [(c.rp, c.U0, c.w) for c in preset.cases] == [
        pytest.approx((float(r["rp_um"]) * 1e-6, float(r["U0_m_s"]), float(r["w_mJ_m2"]) * 1e-3), rel=1e-12)
        for r in rows
    ]


def test_table3_preset_has_cases_a_to_g_on_the_likely_triples_with_the_tables_ad():
    preset = study.PRESETS["table3"]
    table = {r["case"]: float(r["Ad"]) for r in study.seed_table(3)}
    # d twice (the seed does not say which triple); the others once, in Table III's order
    assert [c.label.split("-")[0] for c in preset.cases] == ["a", "b", "c", "d1", "d2", "e", "f", "g"]
    for case in preset.cases:
        # Table III prints Ad to 2-3 digits: 8.9e-5 for (50 um, 3 m/s, 0.1 mJ/m^2) = 8.889e-5
        assert case.adhesion_number(2500.0) == pytest.approx(table[case.label[0]], rel=2e-3), case.label
    triples = {c.label.split("-")[0]: (c.rp * 1e6, c.U0, c.w * 1e3) for c in preset.cases}
    assert triples["d1"] == pytest.approx((20, 0.5, 30)) and triples["d2"] == pytest.approx((5, 1, 30))
    assert triples["e"] == pytest.approx((50, 0.5, 30)) and triples["f"] == pytest.approx((10, 4, 0.1))
    assert triples["g"] == pytest.approx((50, 3, 0.1))


def test_table3_speed_preset_keeps_the_speed_route_as_a_collapse_test():
    preset = study.PRESETS["table3-speed"]
    a, d, e = preset.cases
    assert (a.rp, d.rp, e.rp) == (1e-6, 1e-6, 1e-6) and d.w == e.w == 0.03
    assert d.U0 == pytest.approx(math.sqrt(5.0), rel=1e-12) and e.U0 == pytest.approx(math.sqrt(12.5), rel=1e-12)


def test_grid_preset_is_table_ii_s_grid():
    cases = study.PRESETS["grid"].cases
    assert len(cases) == 4 * 4 * 5 == len({(c.rp, c.U0, c.w) for c in cases})
    assert {c.rp for c in cases} == {1e-6, 5e-6, 10e-6, 50e-6} and {c.U0 for c in cases} == {0.5, 1, 2, 5, 10}
    assert {c.w for c in cases} == {0.03, 0.01, 1e-3, 1e-4}


def test_fig3_preset_spans_the_adhesion_numbers_with_U0_between_0p2_and_the_ad1_speed():
    cases = study.PRESETS["fig3"].cases
    ads = sorted(c.adhesion_number(2500.0) for c in cases)
    assert len(ads) >= 8 and ads[0] <= 1e-3 * (1 + 1e-9) and ads[-1] >= 500 * (1 - 1e-9)
    assert ads == [pytest.approx(a, rel=1e-9) for a in sorted(study.FIG3_AD)]
    speed_at_ad1 = math.sqrt(0.03 / (2500.0 * 1e-6))  # Ad = w / (rho U0^2 rp): 3.4641 m/s
    assert all(0.2 * (1 - 1e-12) <= c.U0 <= speed_at_ad1 * (1 + 1e-12) for c in cases)
    assert all(c.rp == 1e-6 for c in cases)
    changed = [c for c in cases if c.w != 0.03]
    # w = 30 mJ/m^2 where its U0 lies in [0.2, 3.46] m/s; above Ad = 300 U0 = 0.2 and w raised, below Ad = 1
    # U0 = 3.46 m/s and w lowered
    raised = [c for c in changed if c.w > 0.03]
    lowered = [c for c in changed if c.w < 0.03]
    assert raised and all(c.adhesion_number(2500.0) > 300 and c.U0 == 0.2 for c in raised)
    assert lowered and all(c.adhesion_number(2500.0) < 1 and c.U0 == pytest.approx(speed_at_ad1) for c in lowered)
    assert len(raised) + len(lowered) == len(changed)
    assert study.fig3_case(500.0).w == pytest.approx(0.05, rel=1e-12)
    assert study.fig3_case(1e-3).w == pytest.approx(3e-5, rel=1e-9)  # w = Ad * 30 mJ/m^2 at the Ad = 1 speed
    assert study.fig3_case(1.0).w == 0.03


def test_shipped_table_iii_is_the_analysis_reference():
    rows = study.seed_table(3)
    assert [(float(r["Ad"]), float(r["phi"]), float(r["Z"])) for r in rows] == [t[:3] for t in SEED_TABLE_III]
    source = (Path(study.__file__).parents[1] / "data" / "seed_table3.csv").read_text().splitlines()[0]
    assert source.startswith("#") and "Liu, Li & Chen" in source and "Table III" in source


def test_list_presets_prints_every_preset_and_its_cases(capsys):
    assert run_cli("--list-presets") == 0
    out = capsys.readouterr().out
    for preset in study.PRESETS.values():
        assert f"{preset.name}: {preset.description}" in out
        for case in preset.cases:
            assert case.label in out


# --- seeds ------------------------------------------------------------------------------------------------------


def test_seeds_are_deterministic_distinct_and_reach_the_deck(tmp_path):
    spec = study.build_spec(preset="table3", seeds=4)
    jobs = study.make_jobs(spec, tmp_path)
    again = study.make_jobs(study.build_spec(preset="table3", seeds=4), tmp_path)
    assert [j.seed for j in jobs] == [j.seed for j in again]
    seeds = [j.seed for j in jobs]
    assert len(set(seeds)) == len(seeds) == 8 * 4 and min(seeds) >= 1
    assert all(j.assignments["seed"] == str(j.seed) for j in jobs)
    assert all(j.folder == tmp_path / "runs" / j.case.label / f"seed-{j.seed}" for j in jobs)
    # a case keeps its seeds when more seeds are asked for
    fewer = study.make_jobs(study.build_spec(preset="table3", seeds=2), tmp_path)
    assert {(j.case.label, j.seed) for j in fewer} <= {(j.case.label, j.seed) for j in jobs}


# --- bad input ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv, word",
    [
        (["--preset", "nonesuch"], "nonesuch"),
        (["--preset", "nonesuch"], "table1, table3, table3-speed, grid, fig3"),
        ([], "no cases"),
        (["--N", "12"], "no cases"),
        (["--Ad", "48", "--seeds", "0"], "--seeds 0"),
        (["--Ad", "48", "--jobs", "0"], "--jobs 0"),
        (["--Ad", "48", "--bogus", "1"], "--bogus"),
        (["--Ad", "48", "--N", "0"], "--N 0"),
        (["--Ad", "-1"], "--Ad -1"),
        (["--Ad", "0"], "--Ad 0"),
        (["--Ad", "48,x"], "--Ad x"),
        (["--Ad", "48,,2"], "--Ad"),
        (["--Ad", "48,48"], "given twice"),
        (["--case", "1e-6,0.5"], "--case '1e-6,0.5'"),
        (["--case", "1e-6,0.5,-0.03"], "-0.03"),
        (["--case", "1e-6,fast,0.03"], "fast"),
        (["--Ad", "48", "--case", "1e-6,0.5,0.03"], "--Ad and --case"),
        (["--preset", "table1", "--Ad", "48"], "--preset and --Ad"),
        (["--preset", "table1", "--case", "1e-6,0.5,0.03"], "--preset and --case"),
        (["--preset", "table1", "--rp", "2e-6"], "--rp"),
        (["--preset", "table1", "--L_rp", "40"], "--L_rp"),
        (["--Ad", "48", "--U0", "1"], "--U0"),
        (["--Ad", "48", "--seed", "5"], "--seed"),
        (["--case", "1e-6,0.5,0.03", "--w", "0.1"], "--w"),
        (["--Ad", "48", "--w", "0"], "w > 0"),
    ],
)
def test_bad_input_stops_with_exit_2_naming_it_and_creates_nothing(argv, word, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "study"
    assert run_cli(*argv, "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert word in err and err.startswith("adpack study:")
    assert list(tmp_path.iterdir()) == []


def test_bad_input_with_the_default_out_creates_no_studies_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert run_cli("--Ad", "48", "--seeds", "0") == 2
    assert "--seeds 0" in capsys.readouterr().err
    assert not (tmp_path / "studies").exists()


def test_a_different_study_in_out_is_refused_unless_forced(tmp_path, capsys):
    out = tmp_path / "study"
    launcher = FakeLauncher()
    study.run_study(small_spec(), out, 2, launcher, options=FAST, figure=False)
    before = (out / "study.json").read_text()
    assert run_cli("--Ad", "48,2.4", "--seeds", "3", "--N", "12", "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert "different study" in err and "seeds" in err and str(out) in err
    assert (out / "study.json").read_text() == before
    # forced: the runs of the other study (other N) are moved aside and redone, none is reused
    other = study.build_spec(ad="48,2.4", seeds=2, extra=["--N", "20"])
    with pytest.raises(study.StudyError, match="different study"):
        study.run_study(other, out, 2, FakeLauncher(), options=FAST, figure=False)
    forced = FakeLauncher()
    outcome = study.run_study(other, out, 2, forced, force=True, options=FAST, figure=False)
    assert len(forced.calls) == 4 and len(outcome.moved_aside) == 4 and outcome.skipped == 0
    assert json.loads((out / "study.json").read_text())["params"] == {"N": "20"}


# --- --plan ------------------------------------------------------------------------------------------------------


def test_plan_prints_one_adpack_run_command_per_pending_run(tmp_path, capsys):
    out = tmp_path / "study"
    assert run_cli("--Ad", "48,2.4", "--N", "12", "--seeds", "2", "--plan", "--out", str(out)) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 * 2
    expected_U0 = {48.0: 0.5, 2.4: math.sqrt(5.0)}  # rp = 1 um, w = 30 mJ/m^2, rho = 2500
    folders = set()
    for line in lines:
        argv = shlex.split(line)
        assert argv[1:3] == ["run", "deposition"]
        folder = Path(argv[argv.index("--out") + 1])
        assert folder.is_absolute() and folder.parent.parent == (out / "runs").absolute()
        folders.add(folder)
        ad = 48.0 if folder.parent.name == "Ad48" else 2.4
        assert float(argv[argv.index("--U0") + 1]) == pytest.approx(expected_U0[ad], rel=1e-10)
        assert argv[argv.index("--N") + 1] == "12"
        assert folder.name == f"seed-{argv[argv.index('--seed') + 1]}"
    assert len(folders) == 4
    assert not out.exists()


def test_a_liggghts_study_runs_its_deck_with_prime_seeds_and_is_another_study(tmp_path, capsys, monkeypatch):
    # --engine liggghts: the runs take the LIGGGHTS deck's parameters and seeds (primes > 10000, LIGGGHTS's
    # rule), the plan names the engine and its program, and the study folder records it
    out = tmp_path / "study"
    binary = tmp_path / "liggghts"
    binary.write_text("")
    argv = ["--Ad", "48", "--N", "12", "--seeds", "2", "--engine", "liggghts", "--liggghts", str(binary)]
    assert run_cli(*argv, "--plan", "--out", str(out)) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    seeds = []
    for line in lines:
        words = shlex.split(line)
        assert words[words.index("--engine") + 1] == "liggghts"
        assert words[words.index("--liggghts") + 1] == str(binary) and "--lmp" not in words
        seeds.append(int(words[words.index("--seed") + 1]))
    assert seeds == [study.liggghts_seed(study.seed_for(0, k)) for k in range(2)]
    assert all(seed > 10000 and all(seed % p for p in range(2, int(seed**0.5) + 1)) for seed in seeds)
    assert len(set(seeds)) == 2
    # a parameter only the LAMMPS deck has is refused for the LIGGGHTS study
    assert run_cli("--Ad", "48", "--engine", "liggghts", "--size_dist", "lognormal", "--plan") == 2
    assert "unknown parameter --size_dist" in capsys.readouterr().err
    assert run_cli("--Ad", "48", "--engine", "abaqus", "--plan") == 2
    assert "unknown engine" in capsys.readouterr().err
    # the same cases in LAMMPS are another study: a LIGGGHTS study's folder refuses them
    spec = study.build_spec(ad="48", seeds=1, extra=["--N", "12"], engine="liggghts")
    lammps = study.build_spec(ad="48", seeds=1, extra=["--N", "12"])
    assert spec.identity()["engine"] == "liggghts" and "engine" not in lammps.identity()
    study.run_study(spec, out, 1, FakeLauncher(), options=FAST, figure=False)
    with pytest.raises(study.StudyError, match="different study"):
        study.run_study(lammps, out, 1, FakeLauncher(), options=FAST, figure=False)
    job = study.make_jobs(spec, out)[0]
    command = study.SubprocessLauncher(None, None, tmp_path / "logs", binary).command(job)
    assert command[command.index("--engine") + 1] == "liggghts" and "--liggghts" in command


def test_plan_leaves_out_finished_runs(tmp_path, capsys):
    out = tmp_path / "study"
    spec = small_spec()
    jobs = study.make_jobs(spec, out)
    done, finished = jobs[1], jobs[2]
    write_fake_run(done.folder, done.assignments)
    (done.folder / "analysis.json").write_text("{}")
    write_fake_run(finished.folder, finished.assignments)  # finished, not analysed: the study analyses it
    assert run_cli("--Ad", "48,2.4", "--N", "12", "--seeds", "2", "--plan", "--out", str(out)) == 0
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert len(lines) == 2
    assert not any(str(done.folder) in line or str(finished.folder) in line for line in lines)
    assert f"2 of 4 runs pending in study folder {out.absolute()}" in captured.err


# --- statistics ------------------------------------------------------------------------------------------------


def test_case_mean_and_standard_error_over_seeds(tmp_path):
    values = {"A": [0.20, 0.25, 0.30], "B": [0.5]}
    z_values = {"A": [2.0, 2.5, 4.0], "B": [4.2]}
    records = []
    for label, phis in values.items():
        for k, phi in enumerate(phis):
            folder = tmp_path / label / f"seed-{k + 1}"
            folder.mkdir(parents=True)
            (folder / "params.json").write_text(
                json.dumps({"rp": 1e-6, "U0": 0.5, "w": 0.03, "rho": 2500, "N": 30, "seed": k + 1})
            )
            (folder / "run.json").write_text(json.dumps({"returncode": 0, "wall_time_s": 10.0 + k}))
            (folder / "analysis.json").write_text(
                json.dumps(
                    {
                        "Ad": 48.0,
                        "phi_slab": phi,
                        "Z_geometric_mean": z_values[label][k],
                        "Z_network_mean": None,
                        "fn_theta": 0.1 * (k + 1),
                        "fn_beta": 1.0,
                        "ft_theta": 0.2,
                        "ft_beta": 2.0 + k,
                    }
                )
            )
            records.append(study.record_from_folder(folder, label))
    # a failed run does not enter the means
    failed = tmp_path / "A" / "seed-9"
    failed.mkdir()
    (failed / "params.json").write_text(json.dumps({"rp": 1e-6, "U0": 0.5, "w": 0.03, "seed": 9}))
    (failed / "run.json").write_text(json.dumps({"returncode": 1}))
    records.append(study.record_from_folder(failed, "A"))
    assert records[-1].status == "failed" and records[0].status == "ok"

    cases = study.summarise_cases(records)
    a, b = cases
    assert (a.label, a.n_runs, a.n_ok, b.n_ok) == ("A", 4, 3, 1)
    assert a.means["phi_slab"] == pytest.approx(0.25)
    assert a.sems["phi_slab"] == pytest.approx(0.05 / math.sqrt(3))  # sample std 0.05
    assert a.means["Z_geometric_mean"] == pytest.approx(2.8333333333)
    assert a.sems["Z_geometric_mean"] == pytest.approx(np.std([2.0, 2.5, 4.0], ddof=1) / math.sqrt(3))
    assert a.means["ft_beta"] == pytest.approx(3.0) and a.sems["ft_beta"] == pytest.approx(1 / math.sqrt(3))
    assert math.isnan(a.means["Z_network_mean"])
    assert b.means["phi_slab"] == 0.5 and math.isnan(b.sems["phi_slab"])
    assert a.Ad == pytest.approx(48.0)

    study.write_outputs(tmp_path / "out", records, "test", figure=False)
    header, row_a, row_b = (tmp_path / "out" / "study.csv").read_text().splitlines()
    columns = header.split(",")
    assert columns[:8] == ["label", "rp", "U0", "w", "Ad", "N", "n_runs", "n_ok"]
    fields_a, fields_b = dict(zip(columns, row_a.split(","))), dict(zip(columns, row_b.split(",")))
    assert float(fields_a["phi_sem"]) == pytest.approx(0.05 / math.sqrt(3))
    assert fields_b["phi_sem"] == "" and float(fields_b["phi_mean"]) == 0.5  # n = 1: no standard error
    runs = (tmp_path / "out" / "study_runs.csv").read_text().splitlines()
    assert len(runs) == 1 + 5 and runs[0].split(",")[:7] == ["label", "rp", "U0", "w", "Ad", "seed", "N"]
    assert runs[-1].split(",")[list(study.RunRecord.COLUMNS).index("status")] == "failed"


def test_mean_and_sem_edge_cases():
    assert all(math.isnan(x) for x in study.mean_and_sem([]))
    mean, sem = study.mean_and_sem([1.0, None, float("nan"), 3.0])
    assert mean == 2.0 and sem == pytest.approx(1.0)


# --- running and resuming -------------------------------------------------------------------------------------


def test_study_runs_every_job_then_skips_them_all(tmp_path, capsys):
    out = tmp_path / "study"
    launcher = FakeLauncher()
    outcome = study.run_study(small_spec(), out, 2, launcher, options=FAST)
    assert len(launcher.calls) == 4 and outcome.launched == 4 and outcome.failed == 0
    assert len({job.seed for job in launcher.calls}) == 4
    for job in launcher.calls:
        assert (job.folder / "analysis.json").is_file()
    text = capsys.readouterr().out
    assert text.count("start ") == 4 and text.count("end   ") == 4 and "ETA" in text and "phi = 0." in text
    cases_csv = (out / "study.csv").read_text()
    runs_csv = (out / "study_runs.csv").read_text()
    assert len(cases_csv.splitlines()) == 1 + 2 and len(runs_csv.splitlines()) == 1 + 4
    assert (out / "study_phi_Z_vs_Ad.png").read_bytes()[:4] == b"\x89PNG"
    description = json.loads((out / "study.json").read_text())
    assert description["seeds"] == 2 and description["params"] == {"N": "12"}
    assert [c["label"] for c in description["cases"]] == ["Ad48", "Ad2.4"]

    again = FakeLauncher()
    outcome = study.run_study(small_spec(), out, 2, again, options=FAST)
    assert again.calls == [] and outcome.skipped == 4 and outcome.launched == 0
    assert (out / "study.csv").read_text() == cases_csv and (out / "study_runs.csv").read_text() == runs_csv


def test_finished_run_folders_made_elsewhere_are_not_rerun(tmp_path):
    out = tmp_path / "study"
    spec = small_spec()
    jobs = study.make_jobs(spec, out)
    for job in jobs[:3]:
        write_fake_run(job.folder, job.assignments)
    (jobs[0].folder / "analysis.json").write_text(json.dumps({"Ad": 48.0, "phi_slab": 0.123}))
    launcher = FakeLauncher()
    outcome = study.run_study(spec, out, 1, launcher, options=FAST, figure=False)
    assert [job.folder for job in launcher.calls] == [jobs[3].folder]
    assert (outcome.skipped, outcome.analysed_only, outcome.launched) == (1, 2, 1)
    assert outcome.records[0].phi_slab == 0.123  # the existing analysis.json is kept, not redone
    assert all((job.folder / "analysis.json").is_file() for job in jobs)


def test_killed_and_failed_runs_are_moved_aside_and_rerun(tmp_path):
    out = tmp_path / "study"
    spec = small_spec()
    jobs = study.make_jobs(spec, out)
    first = FakeLauncher(fail={jobs[2].seed})
    outcome = study.run_study(spec, out, 2, first, options=FAST, figure=False)
    assert outcome.failed == 1 and outcome.records[2].status == "failed"
    assert statuses(out) == ["ok", "ok", "failed", "ok"]
    # simulate a kill: a run folder without run.json
    (jobs[1].folder / "run.json").unlink()
    marker = jobs[1].folder / "screen.txt"
    marker.write_text("killed half-way")

    second = FakeLauncher()
    outcome = study.run_study(spec, out, 2, second, options=FAST, figure=False)
    assert sorted(job.seed for job in second.calls) == sorted([jobs[1].seed, jobs[2].seed])
    assert outcome.skipped == 2 and outcome.failed == 0
    moved = sorted(p.name for p in (out / "failed").iterdir())
    assert moved == sorted([f"{jobs[1].name}-1", f"{jobs[2].name}-1"])
    assert (out / "failed" / f"{jobs[1].name}-1" / "screen.txt").read_text() == "killed half-way"
    assert json.loads((out / "failed" / f"{jobs[2].name}-1" / "run.json").read_text())["returncode"] == 1
    assert statuses(out) == ["ok"] * 4

    # killed again: the next one goes to -2, nothing is overwritten
    (jobs[1].folder / "run.json").unlink()
    third = FakeLauncher()
    study.run_study(spec, out, 2, third, options=FAST, figure=False)
    assert [job.seed for job in third.calls] == [jobs[1].seed]
    assert (out / "failed" / f"{jobs[1].name}-2").is_dir() and (out / "failed" / f"{jobs[1].name}-1").is_dir()


def test_a_launcher_that_leaves_no_run_json_is_reported_missing(tmp_path):
    out = tmp_path / "study"
    spec = study.build_spec(ad="48", seeds=1)
    outcome = study.run_study(spec, out, 1, lambda job: 0, options=FAST, figure=False)
    assert outcome.records[0].status == "missing" and outcome.failed == 1


def test_the_default_launcher_runs_adpack_run_with_one_rank(tmp_path):
    job = study.make_jobs(small_spec(), tmp_path)[0]
    launcher = study.SubprocessLauncher(Path("lmp"), None, tmp_path / "logs")
    argv = launcher.command(job)
    assert argv[1:3] == ["-m", "adpack.cli"] and argv[3:5] == ["run", "deposition"]
    assert "--np" not in argv and argv[argv.index("--out") + 1] == str(job.folder)
    assert Path(argv[argv.index("--lmp") + 1]).is_absolute() and "--plugin" not in argv


# --- --collect ---------------------------------------------------------------------------------------------------


def test_collect_gathers_run_folders_from_anywhere(tmp_path, capsys):
    spec = small_spec()
    folders = []
    for i, job in enumerate(study.make_jobs(spec, tmp_path / "elsewhere")):
        folder = tmp_path / "scattered" / f"run{i}"
        write_fake_run(folder, job.assignments, seed=i + 1)
        folders.append(folder)
    out = tmp_path / "summary"
    assert run_cli("--collect", *map(str, folders), "--out", str(out), "--bootstrap", "0") == 0
    assert all((f / "analysis.json").is_file() for f in folders)
    cases = (out / "study.csv").read_text().splitlines()
    assert len(cases) == 1 + 2
    header = cases[0].split(",")
    n_ok = [line.split(",")[header.index("n_ok")] for line in cases[1:]]
    assert n_ok == ["2", "2"]
    ads = sorted(float(line.split(",")[header.index("Ad")]) for line in cases[1:])
    assert ads == pytest.approx([2.4, 48.0], rel=1e-9)
    assert len((out / "study_runs.csv").read_text().splitlines()) == 1 + 4
    assert (out / "study_phi_Z_vs_Ad.png").is_file()
    assert "4 runs in 2 cases" in capsys.readouterr().out


def test_collect_of_a_studys_run_folders_gives_the_studys_case_table(tmp_path, capsys):
    out = tmp_path / "study"
    study.run_study(small_spec(), out, 2, FakeLauncher(), options=FAST, figure=False)
    folders = sorted((out / "runs").glob("*/seed-*"), reverse=True)  # another order: cases by first appearance
    assert run_cli("--collect", *map(str, folders), "--out", str(tmp_path / "again"), "--no-figure") == 0
    collected = (tmp_path / "again" / "study.csv").read_text().splitlines()
    original = (out / "study.csv").read_text().splitlines()
    assert collected[0] == original[0] and sorted(collected[1:]) == sorted(original[1:])
    assert [line.split(",")[0] for line in collected[1:]] == ["Ad48", "Ad2.4"]


def test_collect_never_averages_runs_of_different_physics(tmp_path, capsys):
    """One (rp, U0, w) run with two moduli is two cases; a stopping rule or output interval splits nothing."""
    base = {"rp": "1e-06", "U0": "0.5", "w": "0.03", "N": "12"}
    folders = []
    for k, extra in enumerate(
        [
            {"E": "1.5e8", "settle_speed": "1e-3"},
            {"E": "1.5e8", "settle_speed": "1e-4", "thermo_every": "50"},
            {"E": "6e8", "settle_speed": "1e-3"},
            {"E": "6e8", "settle_speed": "1e-3"},
        ]
    ):
        folder = tmp_path / "runs" / f"run{k}"
        write_fake_run(folder, {**base, **extra, "seed": str(k + 1)}, seed=k + 1)
        folders.append(folder)
    other = tmp_path / "runs" / "other-triple"  # another triple, another E: its label alone tells it apart
    write_fake_run(other, {**base, "rp": "2e-06", "E": "1e9", "seed": "9"}, seed=9)
    assert study.collected_labels(folders + [other]) == [
        "rp1e-06_U00.5_w0.03_E1.5e+08",
        "rp1e-06_U00.5_w0.03_E1.5e+08",
        "rp1e-06_U00.5_w0.03_E6e+08",
        "rp1e-06_U00.5_w0.03_E6e+08",
        "rp2e-06_U00.5_w0.03",
    ]
    out = tmp_path / "summary"
    assert run_cli("--collect", *map(str, folders), "--out", str(out), "--bootstrap", "0", "--no-figure") == 0
    cases = (out / "study.csv").read_text().splitlines()
    header = cases[0].split(",")
    assert [(line.split(",")[0], line.split(",")[header.index("n_ok")]) for line in cases[1:]] == [
        ("rp1e-06_U00.5_w0.03_E1.5e+08", "2"),
        ("rp1e-06_U00.5_w0.03_E6e+08", "2"),
    ]
    # a run whose params.json predates a parameter reads it as unset, and is kept apart
    old = json.loads((folders[3] / "params.json").read_text())
    del old["E"]
    (folders[3] / "params.json").write_text(json.dumps(old))
    assert study.collected_labels(folders[2:]) == ["rp1e-06_U00.5_w0.03_E6e+08", "rp1e-06_U00.5_w0.03_Eunset"]


@pytest.mark.parametrize("breakage", ["no_params", "no_run_json", "failed", "no_dumps", "not_a_folder"])
def test_collect_stops_at_a_folder_that_is_not_a_run(tmp_path, capsys, breakage):
    job = study.make_jobs(small_spec(), tmp_path / "x")[0]
    good = tmp_path / "good"
    write_fake_run(good, job.assignments)
    bad = tmp_path / "bad"
    if breakage == "not_a_folder":
        bad.write_text("hello")
    elif breakage == "no_params":
        bad.mkdir()
        (bad / "notes.txt").write_text("not a run")
    else:
        write_fake_run(bad, job.assignments, returncode=1 if breakage == "failed" else 0, dumps=breakage != "no_dumps")
        if breakage == "no_run_json":
            (bad / "run.json").unlink()
    out = tmp_path / "summary"
    assert run_cli("--collect", str(good), str(bad), "--out", str(out)) == 2
    assert str(bad) in capsys.readouterr().err
    assert not out.exists() and not (good / "analysis.json").exists()


def test_collect_with_cases_is_refused(tmp_path, capsys):
    assert run_cli("--collect", str(tmp_path), "--Ad", "48", "--out", str(tmp_path / "o")) == 2
    assert "--collect" in capsys.readouterr().err and not (tmp_path / "o").exists()


# --- --collect into an existing summary; locks; bounds (issue 25 items 5 and 6) -------------------------------------


def _scattered(tmp_path, n, first=0):
    spec = small_spec(seeds=3)
    folders = []
    for i, job in enumerate(study.make_jobs(spec, tmp_path / "elsewhere")[first : first + n]):
        folder = tmp_path / "scattered" / f"run{first + i}"
        write_fake_run(folder, job.assignments, seed=first + i + 1)
        folders.append(folder)
    return folders


def test_collect_into_an_earlier_summary_merges_and_says_so(tmp_path, capsys):
    # before: the second --collect silently replaced the first summary (6 runs -> 2)
    out = tmp_path / "summary"
    earlier, later = _scattered(tmp_path, 4), _scattered(tmp_path, 2, first=4)
    assert run_cli("--collect", *map(str, earlier), "--out", str(out), "--bootstrap", "0", "--no-figure") == 0
    capsys.readouterr()
    # one folder given again counts once
    assert run_cli("--collect", *map(str, later + earlier[:1]), "--out", str(out), "--bootstrap", "0",
                   "--no-figure") == 0  # fmt: skip
    assert "6 runs in 2 cases (2 analysed now; merged with the 4 runs collected there before)" in (
        capsys.readouterr().out
    )
    assert len((out / "study_runs.csv").read_text().splitlines()) == 1 + 6
    assert json.loads((out / study.COLLECT_FILE).read_text())["folders"] == [str(f) for f in earlier + later]


def test_collect_force_replaces_the_earlier_summary_and_says_so(tmp_path, capsys):
    out = tmp_path / "summary"
    earlier, later = _scattered(tmp_path, 4), _scattered(tmp_path, 2, first=4)
    assert run_cli("--collect", *map(str, earlier), "--out", str(out), "--bootstrap", "0", "--no-figure") == 0
    capsys.readouterr()
    assert run_cli("--collect", *map(str, later), "--out", str(out), "--force", "--no-figure") == 0
    assert "2 runs in 1 cases (2 analysed now; replaced the earlier summary of 4 runs (--force))" in (
        capsys.readouterr().out
    )
    assert len((out / "study_runs.csv").read_text().splitlines()) == 1 + 2


def test_collect_into_a_study_folder_is_refused_unless_forced(tmp_path, capsys):
    out = tmp_path / "study"
    study.run_study(small_spec(), out, 2, FakeLauncher(), options=FAST, figure=False)
    before = (out / "study.csv").read_text()
    folders = _scattered(tmp_path, 2)
    assert run_cli("--collect", *map(str, folders), "--out", str(out), "--no-figure") == 2
    assert f"--out {out} holds a study (study.json) that --collect would overwrite" in capsys.readouterr().err
    assert (out / "study.csv").read_text() == before


def _write_lock(folder: Path, pid: int) -> None:
    from adpack.run_lock import RUN_LOCK, process_start_time

    host = __import__("socket").gethostname()
    entry = {"pid": pid, "start_time": process_start_time(pid), "role": "adpack"}
    (folder / RUN_LOCK).write_text(json.dumps({"host": host, "processes": [entry]}))


def _dead_pid() -> int:
    import subprocess
    import sys

    process = subprocess.Popen([sys.executable, "-c", "pass"])
    process.wait()
    return process.pid


def test_a_rerun_never_touches_a_run_folder_whose_run_is_alive(tmp_path, capsys):
    # before: a rerun moved the live folder to failed/ and started the same run beside it
    out = tmp_path / "study"
    spec = small_spec()
    jobs = study.make_jobs(spec, out)
    jobs[1].folder.mkdir(parents=True)
    (jobs[1].folder / "screen.txt").write_text("running")
    _write_lock(jobs[1].folder, __import__("os").getpid())  # this test's own process: alive
    launcher = FakeLauncher()
    outcome = study.run_study(spec, out, 2, launcher, options=FAST, figure=False)
    assert jobs[1] not in launcher.calls and len(launcher.calls) == 3
    assert (jobs[1].folder / "screen.txt").read_text() == "running" and not (out / "failed").exists()
    assert outcome.records[1].status == "running" and outcome.failed == 1
    text = capsys.readouterr().out
    assert f"left alone: {jobs[1].folder} is still being run (PID {__import__('os').getpid()}, run.lock)" in text


def test_a_stale_run_lock_is_taken_over_with_a_message(tmp_path, capsys):
    out = tmp_path / "study"
    spec = small_spec()
    jobs = study.make_jobs(spec, out)
    jobs[1].folder.mkdir(parents=True)
    pid = _dead_pid()
    _write_lock(jobs[1].folder, pid)
    launcher = FakeLauncher()
    study.run_study(spec, out, 2, launcher, options=FAST, figure=False)
    assert jobs[1] in launcher.calls and (out / "failed" / f"{jobs[1].name}-1" / "run.lock").is_file()
    assert f"run.lock: stale lock (PID {pid} no longer running)" in capsys.readouterr().out


def test_a_study_folder_in_use_by_a_live_study_is_refused(tmp_path, capsys):
    from adpack.run_lock import STUDY_LOCK

    out = tmp_path / "study"
    out.mkdir()
    _write_lock(out, __import__("os").getpid())
    (out / "run.lock").rename(out / STUDY_LOCK)
    launcher = FakeLauncher()
    with pytest.raises(study.StudyError, match="another adpack study runs there"):
        study.run_study(small_spec(), out, 2, launcher, options=FAST, figure=False)
    assert launcher.calls == [] and not (out / "runs").exists()


def test_a_case_the_scene_cannot_run_stops_the_study_before_anything(tmp_path, capsys):
    out = tmp_path / "study"
    assert run_cli("--Ad", "48,1e-30", "--out", str(out)) == 2
    err = capsys.readouterr().err
    assert "case Ad1e-30 (seed 105729): --U0 3.46410161514e+15, --rp 1e-06: at the impact speed 3.499e+15" in err
    assert err.rstrip().endswith("(a study overrides no bound: adpack run --force runs one case alone)")
    assert not out.exists()


def test_a_signal_stops_the_study_after_its_running_runs_and_starts_no_new_one(tmp_path, capsys):
    import os
    import signal
    import threading

    from adpack.interrupts import Interrupted, SignalForwarder

    out = tmp_path / "study"
    started = threading.Event()

    class SlowLauncher(FakeLauncher):
        def __call__(self, job):
            if not self.calls:
                started.set()
                threading.Event().wait(1.0)  # the first run is running when the signal comes
            return super().__call__(job)

    launcher = SlowLauncher()
    threading.Thread(target=lambda: started.wait(10) and os.kill(os.getpid(), signal.SIGTERM), daemon=True).start()
    with SignalForwarder() as forwarder, pytest.raises(Interrupted) as stopped:
        study.run_study(small_spec(), out, 1, launcher, options=FAST, figure=False, forwarder=forwarder)
    assert stopped.value.exit_code == 128 + signal.SIGTERM
    assert len(launcher.calls) == 1  # the running one ended; the three queued ones never started
    assert "interrupted by SIGTERM: 0 runs stopped (run.json status interrupted), 1 ended, 3 not started" in str(
        stopped.value
    )
    assert not (out / "study.csv").exists()


# --- --plan slurm (issue 27 item 5) -----------------------------------------------------------------------------


def test_ranks_follow_the_size_of_the_deposition():
    assert study.ranks_for(1000) == 1 and study.ranks_for(3999) == 1 and study.ranks_for(4000) == 2
    assert study.ranks_for(64000) == 32 and study.ranks_for(100000) == 50
    assert study.ranks_for(10**9, most=8) == 8


def test_plan_slurm_writes_a_job_array_of_the_pending_runs(tmp_path, capsys):
    out = tmp_path / "study"
    assert run_cli("--case", "1e-6,0.5,0.03", "--case", "5e-6,0.5,0.03", "--seeds", "2", "--N", "64000",
                   "--L_rp", "160", "--plan", "slurm", "--out", str(out)) == 0  # fmt: skip
    script = (out / "plan" / "study.slurm").read_text()
    jobs = (out / "plan" / "jobs.txt").read_text().splitlines()
    assert len(jobs) == 4 and all(line.endswith("--np 32") for line in jobs)  # 64 000 spheres: 32 ranks
    assert "#SBATCH --array=1-4" in script and "#SBATCH --ntasks=32" in script
    assert all("--N 64000" in line and "run deposition --out" in line for line in jobs)
    assert "sbatch" in capsys.readouterr().out
    assert not (out / "runs").exists()  # nothing run
    # --ranks fixes K
    assert run_cli("--case", "1e-6,0.5,0.03", "--seeds", "1", "--plan", "slurm", "--ranks", "3",
                   "--out", str(tmp_path / "other")) == 0  # fmt: skip
    assert (tmp_path / "other" / "plan" / "jobs.txt").read_text().strip().endswith("--np 3")
    assert "#SBATCH --ntasks=3" in (tmp_path / "other" / "plan" / "study.slurm").read_text()
