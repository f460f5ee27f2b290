"""``adpack analyze`` on synthetic run folders: analysis.json, figures, and bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from adpack.cli import main
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns, synthetic_contacts
from packings import random_sequential_addition

SCALE = 1e-6  # lengths in metres, as the SI decks write them
DESIGN_KEYS = (
    "h",
    "phi_slab",
    "Z_geometric_mean",
    "Z_geometric_hist",
    "Z_network_mean",
    "gr",
    "Ad",
    "regime",
    "fn_theta",
    "fn_beta",
    "ft_theta",
    "ft_beta",
)
FIGURES = (
    "packing_Z.png",
    "Z_distribution.png",
    "gr.png",
    "force_distribution.png",
    "force_distribution_logbin_counts.png",
    "phi_Z_vs_Ad.png",
)


def make_run(folder, U0=1.0, seed=4, with_contacts=True, names=("final_atoms.dump", "final_contacts.dump")):
    """A run folder as `adpack run` writes it: params.json and the final dumps."""
    folder.mkdir(parents=True)
    rng = np.random.default_rng(seed)
    positions = random_sequential_addition(0.3, 10.0, 16.0, 0.5, seed=seed)
    radii = np.full(len(positions), 0.5 * 1.03)
    columns, per_atom = synthetic_contacts(positions, radii, 10.0, rng, neck_gap=0.01)
    columns["c_pf[5]"] = columns["c_pf[5]"] * SCALE
    columns["c_pf[6]"] = columns["c_pf[6]"] * SCALE
    lo, hi = [0, 0, -SCALE], [10 * SCALE, 10 * SCALE, 20 * SCALE]
    (folder / names[0]).write_text(atoms_frame_text(4000, lo, hi, sphere_columns(positions * SCALE, radii * SCALE)))
    if with_contacts:
        (folder / names[1]).write_text(local_frame_text(4000, lo, hi, columns))
    params = {"rp": 0.5 * SCALE, "rho": 2500.0, "w": 0.03, "U0": U0, "N": len(positions), "L": 10 * SCALE}
    (folder / "params.json").write_text(json.dumps(params))
    return per_atom


def test_run_folder_gives_analysis_json_and_figures(tmp_path, capsys):
    per_atom = make_run(tmp_path / "run")
    assert main(["analyze", str(tmp_path / "run"), "--bootstrap", "10"]) == 0
    result = json.loads((tmp_path / "run" / "analysis.json").read_text())
    for key in DESIGN_KEYS:
        assert result[key] is not None, key
    # Ad = w / (2 rho U0^2 R) with R = rp / 2 = 0.25 um: 0.03 / (2 * 2500 * 1 * 2.5e-7) = 24
    assert result["Ad"] == pytest.approx(24.0) and result["regime"] == "asymptotic"
    assert result["phi_slab"] == pytest.approx(0.3 * 1.03**3, abs=0.02)  # RSA at 0.3, radii enlarged by 3 %
    assert sum(result["Z_geometric_hist"]["count"]) == result["Z_geometric_n_spheres"]
    assert len(result["gr"]["r"]) == len(result["gr"]["g"]) > 10
    assert result["gr"]["bin_width"] == pytest.approx(0.05 * 2 * 0.5 * 1.03 * SCALE)  # phi < 0.4
    assert result["Z_network_mean_all"] == pytest.approx(per_atom.mean())
    assert result["params"]["U0"] == 1.0 and "units" in result
    for name in FIGURES:
        image = tmp_path / "run" / name
        assert image.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and image.stat().st_size > 5000, name
    assert "Ad=24" in capsys.readouterr().out


def test_bare_dumps_with_out_folder(tmp_path):
    make_run(tmp_path / "run", names=("deposit_atoms.dump", "deposit_contacts.dump"))
    out = tmp_path / "results"
    code = main(
        [
            "analyze",
            "--atoms",
            str(tmp_path / "run" / "deposit_atoms.dump"),
            "--contacts",
            str(tmp_path / "run" / "deposit_contacts.dump"),
            "--out",
            str(out),
            "--no-figures",
            "--bootstrap",
            "0",
            "--contact-columns",
            "id_i=c_ids[1],id_j=c_ids[2],normal_force=c_pf[1],tangential_force=c_pf[2],state=c_pf[7]",
        ]
    )
    assert code == 0
    result = json.loads((out / "analysis.json").read_text())
    assert "Ad" not in result and "regime" not in result  # no parameters given
    assert result["fn_theta"] is not None and result["Z_network_mean"] > result["Z_geometric_mean"]  # necks count
    assert not list(out.glob("*.png"))


def test_glob_fallback_and_several_runs(tmp_path):
    make_run(tmp_path / "runs" / "slow", U0=0.5, names=("a_atoms.dump", "a_contacts.dump"))
    make_run(tmp_path / "runs" / "fast", U0=2.0, seed=5)
    assert main(["analyze", str(tmp_path / "runs" / "slow"), str(tmp_path / "runs" / "fast"), "--bootstrap", "0"]) == 0
    table = (tmp_path / "runs" / "runs_summary.csv").read_text().splitlines()
    assert table[0].startswith("run,Ad,regime,phi_slab")
    ads = sorted(float(line.split(",")[1]) for line in table[1:])
    assert ads == pytest.approx([6.0, 96.0])  # Ad scales as 1/U0^2
    assert (tmp_path / "runs" / "runs_phi_Z_vs_Ad.png").stat().st_size > 5000
    assert json.loads((tmp_path / "runs" / "slow" / "analysis.json").read_text())["inputs"]["atoms"].endswith(
        "a_atoms.dump"
    )


def test_missing_folder_and_files(tmp_path, capsys):
    assert main(["analyze", str(tmp_path / "nowhere")]) == 2
    assert f"run folder not found: {tmp_path / 'nowhere'}" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "params.json").write_text("{}")
    assert main(["analyze", str(tmp_path / "empty")]) == 2
    assert "no final_atoms.dump" in capsys.readouterr().err
    (tmp_path / "noparams").mkdir()
    assert main(["analyze", str(tmp_path / "noparams")]) == 2
    assert "params.json" in capsys.readouterr().err
    assert main(["analyze", "--atoms", str(tmp_path / "x.dump")]) == 2
    assert "--atoms: file not found" in capsys.readouterr().err
    assert main(["analyze"]) == 2
    assert "nothing to analyse" in capsys.readouterr().err
    assert main(["analyze", "--atoms", str(tmp_path / "x.dump"), "--large-force-range", "2"]) == 2
    assert "--large-force-range must be 'LO,HI'" in capsys.readouterr().err
    assert main(["analyze", "--atoms", str(tmp_path / "x.dump"), "--contact-columns", "fn"]) == 2
    assert "QUANTITY=COLUMN, got 'fn'" in capsys.readouterr().err


def test_truncated_dump_writes_nothing(tmp_path, capsys):
    make_run(tmp_path / "run")
    atoms = tmp_path / "run" / "final_atoms.dump"
    lines = atoms.read_text().splitlines(keepends=True)
    atoms.write_text("".join(lines[:-40]))
    before = sorted(p.name for p in (tmp_path / "run").iterdir())
    assert main(["analyze", str(tmp_path / "run")]) == 1
    error = capsys.readouterr().err
    assert str(atoms) in error and f"line {len(lines) - 39}" in error and "truncated" in error
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == before  # no analysis.json, no figures, no temp files


def test_nan_coordinates_stop_the_analysis_naming_file_line_and_column(tmp_path, capsys):
    # before: NaN reached scipy's periodic cKDTree, which either gave a plausible Z or aborted the process
    make_run(tmp_path / "run")
    atoms = tmp_path / "run" / "final_atoms.dump"
    lines = atoms.read_text().splitlines(keepends=True)
    row = 9 + 7  # the eighth atom row (the header is 9 lines)
    tokens = lines[row].split()
    tokens[4] = "nan"  # its z
    lines[row] = " ".join(tokens) + "\n"
    atoms.write_text("".join(lines))
    before = sorted(p.name for p in (tmp_path / "run").iterdir())
    assert main(["analyze", str(tmp_path / "run")]) == 1
    error = capsys.readouterr().err
    assert f"{atoms}: line {row + 1}: column 5 (z) is not finite: nan" in error
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == before  # nothing written


def test_bad_params_json_is_named(tmp_path, capsys):
    make_run(tmp_path / "run")
    (tmp_path / "run" / "params.json").write_text("{not json")
    assert main(["analyze", str(tmp_path / "run")]) == 2
    assert "cannot read parameters file" in capsys.readouterr().err


def test_force_errors_and_ranges_are_reported(tmp_path):
    make_run(tmp_path / "run")
    assert (
        main(
            [
                "analyze",
                str(tmp_path / "run"),
                "--no-figures",
                "--bootstrap",
                "30",
                "--small-force-range",
                "0,0.6",
                "--large-force-range",
                "1.2,inf",
            ]
        )
        == 0
    )
    result = json.loads((tmp_path / "run" / "analysis.json").read_text())
    normal = result["force_fits"]["normal"]
    assert result["fn_fit_ranges"] == {"theta": [0.0, 0.6], "beta": [1.2, None]}
    assert result["fn_theta_error"] == normal["theta_error_bootstrap"] > 0
    assert result["ft_beta_error"] == result["force_fits"]["tangential"]["beta_error_bootstrap"] > 0
    # the synthetic normal forces are gamma-distributed with theta = 0.879 (a few hundred contacts: loose)
    assert abs(result["fn_theta"] - 0.879) < 4 * result["fn_theta_error"]
    assert result["n_attractive"] + result["n_repulsive"] == result["n_contacts"]
