"""bench/seed_checks.py and bench/pooled_forces.py on synthetic study folders: every row's number is the mean over
the runs of what the analysis gives, the verdict follows the band, missing cases are TBD, and bad input writes
nothing."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest
from adpack.analysis.forces import fit_exponents
from adpack.analysis.rdf_features import features_of_gr
from adpack.pipeline import AnalysisOptions, analyse_run
from adpack.report import analysis_summary
from adpack.reproduction.runs import CaseKey
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns, synthetic_contacts
from packings import random_sequential_addition

REPO = Path(__file__).resolve().parents[2]
SCALE = 1e-6
PAGE = "# Reproducing\n\nintro\n\n<!-- seed-checks:begin -->\nold\n<!-- seed-checks:end -->\n\nmiddle\n\n" + (
    "<!-- z-definitions:begin -->\n<!-- z-definitions:end -->\n\nend\n"
)


def _bench(name: str):
    spec = importlib.util.spec_from_file_location(name, REPO / "bench" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def write_run(folder: Path, rp: float, U0: float, w: float, seed: int, **params) -> None:
    """A finished run folder of a study: params.json, run.json, and the dumps of a synthetic packing."""
    positions = random_sequential_addition(0.35, 6.0, 8.0, 0.5, seed=seed)
    radii = np.full(len(positions), 0.5 * 1.03)
    columns, _ = synthetic_contacts(positions, radii, 6.0, np.random.default_rng(seed), neck_gap=0.01)
    for length in ("c_pf[5]", "c_pf[6]"):
        columns[length] = columns[length] * SCALE
    folder.mkdir(parents=True)
    lo, hi = [0, 0, -SCALE], [6 * SCALE, 6 * SCALE, 12 * SCALE]
    (folder / "final_atoms.dump").write_text(
        atoms_frame_text(4000, lo, hi, sphere_columns(positions * SCALE, radii * SCALE))
    )
    (folder / "final_contacts.dump").write_text(local_frame_text(4000, lo, hi, columns))
    deck = {"rp": rp, "U0": U0, "w": w, "N": 1000, "L_rp": 20, "rho": 2500.0, "seed": seed, "dU": 0.01 * seed}
    (folder / "params.json").write_text(json.dumps({**deck, **params}))
    (folder / "run.json").write_text(json.dumps({"returncode": 0}))


def write_study(root: Path, cases: dict, seeds=(1, 2), **params) -> Path:
    for label, (rp, U0, w) in cases.items():
        for seed in seeds:
            write_run(root / "runs" / label / f"seed-{seed}", rp, U0, w, seed, **params)
    (root / "study.json").write_text(json.dumps({"name": "synthetic"}))
    return root


@pytest.fixture(scope="module")
def table3_study(tmp_path_factory):
    root = tmp_path_factory.mktemp("seedchecks") / "study"
    return write_study(root, {"a-Ad48": (1e-6, 0.5, 0.03), "g-Ad8.9e-5": (50e-6, 3.0, 1e-4)})


def _expected(folders):
    return [
        analysis_summary(analyse_run(f / "final_atoms.dump", f / "final_contacts.dump",
                                     json.loads((f / "params.json").read_text()), AnalysisOptions(n_bootstrap=0)))
        for f in folders
    ]  # fmt: skip


def _mean_sem(values):
    values = np.asarray(values, dtype=float)
    return float(values.mean()), float(values.std(ddof=1) / math.sqrt(values.size))


def test_each_row_is_the_mean_over_the_runs_of_its_case(table3_study, tmp_path):
    page = tmp_path / "reproduction.md"
    page.write_text(PAGE)
    out_json, out_csv = tmp_path / "checks.json", tmp_path / "checks.csv"
    code = _bench("seed_checks").main(
        [str(table3_study), "--json", str(out_json), "--csv", str(out_csv), "--docs", str(page), "--bootstrap", "5"]
    )
    assert code == 0
    rows = {row["id"]: row for row in json.loads(out_json.read_text())["rows"]}
    a_runs = sorted((table3_study / "runs" / "a-Ad48").glob("seed-*"))
    g_runs = sorted((table3_study / "runs" / "g-Ad8.9e-5").glob("seed-*"))
    a, g = _expected(a_runs), _expected(g_runs)
    mean, sem = _mean_sem([s["phi_slab"] for s in a])
    assert rows["III.a.phi"]["value"] == pytest.approx(mean, rel=1e-12)
    assert rows["III.a.phi"]["sem"] == pytest.approx(sem, rel=1e-9) and rows["III.a.phi"]["seeds"] == 2
    assert rows["III.a.phi"]["difference"] == pytest.approx(mean - 0.155)
    assert rows["III.a.phi"]["verdict"] == ("pass" if abs(mean - 0.155) <= 0.02 else "miss")
    # the same runs are Table I's row a
    assert rows["I.a.phi"]["value"] == rows["III.a.phi"]["value"]
    fit_mean, _ = _mean_sem([s["Z_definitions"]["geometric_slab"]["fit_mean"] for s in a])
    assert rows["III.a.fit_mean"]["value"] == pytest.approx(fit_mean, rel=1e-9)
    z_g, _ = _mean_sem([s["Z_geometric_mean"] for s in g])
    assert rows["III.g.Z"]["value"] == pytest.approx(z_g) and rows["III.g.Z"]["verdict"] == "miss"  # Z 0.6 vs 5.69
    # cases without runs are TBD and say what they need
    assert rows["III.b.phi"]["verdict"] == "TBD" and "5 µm" in rows["III.b.phi"]["note"]
    assert rows["I.a′.phi"]["verdict"] == "TBD"
    # Fig. 7: the attractive share of case a, from the contact dumps
    share, _ = _mean_sem([s["n_attractive"] / s["n_contacts"] for s in a])
    assert rows["fig7.a"]["value"] == pytest.approx(share)
    # Fig. 8: the normalised forces of a and g pooled; the density fit is fit_exponents' on them
    pooled = []
    for folder in a_runs + g_runs:
        text = (folder / "final_contacts.dump").read_text().splitlines()[9:]
        table = np.array([line.split() for line in text], dtype=float)
        normal = np.abs(table[table[:, 8] > 0, 2])
        pooled.append(normal / normal.mean())
    forces = np.concatenate(pooled)
    assert rows["fig8.theta_n.density"]["value"] == pytest.approx(fit_exponents(forces, normalise=False).theta)
    assert f"pooled {forces.size} forces" in rows["fig8.theta_n.density"]["note"]
    # the synthetic normal forces are gamma distributed with theta = 0.879: as counts per log bin, about one more
    assert rows["fig8.theta_n.logbin_counts"]["value"] > rows["fig8.theta_n.density"]["value"] + 0.5
    # g(r): the detector on each run of g, counted
    dips = sum(bool(features_of_gr(s["gr"]).dips_below_one) for s in g)
    assert rows["3.3.dense.dip"]["adpack"] == f"{dips} of 2 runs"
    assert rows["3.3.dense.dip"]["verdict"] == ("pass" if dips == 2 else "miss")
    assert rows["3.3.middle.no_dip"]["verdict"] == "TBD"  # no run of c, d or e
    # §2.2: the largest dU of the four runs (0.01 seed)
    assert rows["2.2.dU"]["value"] == pytest.approx(0.02) and rows["2.2.dU"]["verdict"] == "pass"
    # the page keeps its own text and gets both tables
    text = page.read_text()
    assert text.startswith("# Reproducing\n\nintro\n\n<!-- seed-checks:begin -->\n") and "\nmiddle\n" in text
    assert "| 13 | φ of case a (Ad 48) |" in text and "\nold\n" not in text
    assert "| `geometric_all_floor_as_neighbour` |" in text and text.endswith("end\n")
    assert out_csv.read_text().splitlines()[0].startswith("id,source,quantity,paper")


def test_a_case_table_gives_phi_and_z_only(tmp_path):
    out = tmp_path / "checks.json"
    table = REPO / "docs" / "figures" / "reproduction_table1_defaults_N1000.csv"
    assert _bench("seed_checks").main([str(table), "--json", str(out)]) == 0
    rows = {row["id"]: row for row in json.loads(out.read_text())["rows"]}
    assert rows["I.b.phi"]["value"] == pytest.approx(0.25657166678051485)
    assert rows["I.b.phi"]["seeds"] == 3 and rows["I.b.phi"]["verdict"] == "pass"
    assert rows["III.b.fit_mean"]["verdict"] == "TBD"  # a study.csv has no normal fit


def test_two_physics_of_one_case_stop_with_what_differs(tmp_path, capsys):
    first = write_study(tmp_path / "one", {"a": (1e-6, 0.5, 0.03)}, seeds=(1,), E=3e8)
    second = write_study(tmp_path / "two", {"a": (1e-6, 0.5, 0.03)}, seeds=(2,), E=6e8)
    out = tmp_path / "checks.json"
    assert _bench("seed_checks").main([str(first), str(second), "--json", str(out)]) == 2
    message = capsys.readouterr().err
    assert "E 3e+08" in message and "E 6e+08" in message and not out.exists()


def test_bad_input_writes_nothing(tmp_path, capsys, table3_study):
    page = tmp_path / "reproduction.md"
    page.write_text(PAGE)
    out = tmp_path / "checks.json"
    missing = tmp_path / "no-such-study"
    assert _bench("seed_checks").main([str(table3_study), str(missing), "--json", str(out), "--docs", str(page)]) == 2
    assert f"{missing}: not a folder" in capsys.readouterr().err
    assert not out.exists() and page.read_text() == PAGE
    page.write_text("# no markers\n")
    assert _bench("seed_checks").main([str(table3_study), "--json", str(out), "--docs", str(page)]) == 2
    assert "<!-- seed-checks:begin -->" in capsys.readouterr().err
    assert not out.exists() and page.read_text() == "# no markers\n"


def test_pooled_forces_groups_by_case_and_fits_both_conventions(table3_study, tmp_path):
    out = tmp_path / "pooled.json"
    assert _bench("pooled_forces").main([str(table3_study), "--bootstrap", "5", "--json", str(out),
                                         "--csv", str(tmp_path / "pooled")]) == 0  # fmt: skip
    groups = json.loads(out.read_text())["groups"]
    assert set(groups) == {"a-Ad48", "g-Ad8.9e-5", "all"}
    normal = groups["all"]["exponents"]["normal"]
    assert normal["n_runs"] == 4
    assert normal["n_forces"] == sum(
        groups[name]["exponents"]["normal"]["n_forces"] for name in ("a-Ad48", "g-Ad8.9e-5")
    )
    z = groups["a-Ad48"]["Z_definitions"]["geometric_slab"]["mean"]
    summaries = _expected(sorted((table3_study / "runs" / "a-Ad48").glob("seed-*")))
    assert z["mean"] == pytest.approx(np.mean([s["Z_geometric_mean"] for s in summaries])) and z["n"] == 2
    header = (tmp_path / "pooled_exponents.csv").read_text().splitlines()[0]
    assert "theta_density" in header and "theta_logbin_counts" in header


def test_a_case_key_needs_numbers():
    with pytest.raises(Exception, match="params rp = 'x' is not a number"):
        CaseKey.from_params({"rp": "x", "U0": 1, "w": 0.03})


def test_runs_without_a_contact_dump_give_no_forces_but_every_other_row(tmp_path):
    root = write_study(tmp_path / "study", {"a-Ad48": (1e-6, 0.5, 0.03)})
    for folder in (root / "runs" / "a-Ad48").glob("seed-*"):
        (folder / "final_contacts.dump").unlink()
    out = tmp_path / "checks.json"
    assert _bench("seed_checks").main([str(root), "--json", str(out), "--bootstrap", "0"]) == 0
    content = json.loads(out.read_text())
    rows = {row["id"]: row for row in content["rows"]}
    assert rows["III.a.phi"]["seeds"] == 2 and rows["fig8.theta_n.density"]["verdict"] == "TBD"
    assert rows["fig7.a"]["verdict"] == "TBD"  # no contacts, no attractive share
    assert content["table3"]["a"]["n_runs_without_contacts"] == 2
