"""The analysis pipeline on multi-frame dumps, and on dumps without contacts."""

from __future__ import annotations

import json

import numpy as np
import pytest
from adpack.cli import main
from adpack.pipeline import AnalysisOptions, analyse_run
from adpack.report import analysis_summary
from dump_text_writer import atoms_frame_text, local_frame_text, sphere_columns
from packings import simple_cubic

D = 2e-6


def _growing_stack(path, layer_counts=(2, 4, 8)):
    text = ""
    for layers in layer_counts:
        positions, lo, hi = simple_cubic(6, layers, D)
        radii = np.full(len(positions), 0.5 * D * (1 + 1e-6))
        text += atoms_frame_text(
            100 * layers, lo, hi, sphere_columns(positions, radii, {"c_contact": np.full(len(positions), 6)})
        )
    path.write_text(text)
    return lo, hi


def test_history_of_a_deposition_dump(tmp_path):
    _growing_stack(tmp_path / "atoms.dump")
    run = analyse_run(tmp_path / "atoms.dump", options=AnalysisOptions(n_bootstrap=0))
    history = analysis_summary(run)["history"]
    assert history["timestep"] == [200, 400, 800]
    assert history["n_atoms"] == [72, 144, 288]
    np.testing.assert_allclose(history["h"], [2 * D, 4 * D, 8 * D], rtol=1e-5)
    # the last frame is the packing: 8 layers, slab 2.4 d .. 6.4 d holds whole layers 3..6 -> Z = 6
    assert analysis_summary(run)["h"] == pytest.approx(8 * D, rel=1e-5)
    assert analysis_summary(run)["Z_geometric_mean"] == 6.0
    assert analysis_summary(run)["phi_slab"] == pytest.approx(np.pi / 6, abs=1e-5)
    assert analysis_summary(run)["dump_column_means"]["c_contact"] == 6.0


def test_contacts_without_live_pairs(tmp_path):
    lo, hi = _growing_stack(tmp_path / "atoms.dump", (6,))
    table = {
        "id1": np.array([1, 2]),
        "id2": np.array([2, 3]),
        **{name: np.zeros(2) for name in ("fn", "ft", "m_roll", "m_twist", "a", "delta")},
        "state": np.zeros(2),
    }
    (tmp_path / "contacts.dump").write_text(local_frame_text(600, lo, hi, table))
    run = analyse_run(tmp_path / "atoms.dump", tmp_path / "contacts.dump", options=AnalysisOptions(n_bootstrap=0))
    assert analysis_summary(run)["Z_network_mean"] == 0.0 and analysis_summary(run)["n_contacts"] == 0
    assert analysis_summary(run)["fn_theta"] is None and analysis_summary(run)["ft_theta"] is None
    assert run.network.rattler_fraction == 1.0


def test_run_folder_without_contact_dump(tmp_path):
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    _growing_stack(run_dir / "final_atoms.dump", (6,))
    (run_dir / "params.json").write_text(json.dumps({"rp": 1e-6, "rho": 2500, "w": 0.03, "U0": 5.0}))
    assert main(["analyze", str(run_dir), "--no-figures"]) == 0
    result = json.loads((run_dir / "analysis.json").read_text())
    assert "Z_network_mean" not in result and "no contact dump" in result["inputs"]["contacts_note"]
    assert result["Ad"] == pytest.approx(0.03 / (2 * 2500 * 25.0 * 0.5e-6))
    assert result["regime"] == "RLP"


def test_params_without_ad_keys_are_reported(tmp_path):
    _growing_stack(tmp_path / "atoms.dump", (6,))
    run = analyse_run(tmp_path / "atoms.dump", params={"rp": 1e-6, "N": 216}, options=AnalysisOptions(n_bootstrap=0))
    assert analysis_summary(run)["Ad"] is None and "rho, w, U0" in analysis_summary(run)["Ad_note"]


def test_non_periodic_box_is_flagged(tmp_path):
    positions, lo, hi = simple_cubic(4, 4, D)
    columns = sphere_columns(positions, np.full(len(positions), 0.5 * D * (1 + 1e-6)))
    (tmp_path / "atoms.dump").write_text(atoms_frame_text(0, lo, hi, columns, boundary="ff ff ff"))
    run = analyse_run(tmp_path / "atoms.dump", options=AnalysisOptions(n_bootstrap=0))
    assert any("not periodic in x and y" in warning for warning in analysis_summary(run)["warnings"])
    # without images: 4 layers of 2 * 4 * 3 in-plane bonds and 3 * 16 vertical ones, 144 bonds on 64 spheres
    # (5.5 with the periodic images)
    assert analysis_summary(run)["Z_geometric_mean_all"] == pytest.approx(2 * 144 / 64)


def test_height_as_the_highest_top_is_reported_beside_the_exposed_mean(tmp_path):
    """One sphere on top of a 6 x 6 x 8 cubic stack: h (mean exposed top) hardly moves, h_max is that
    sphere's top, and phi_slab_hmax is the volume fraction of the slab 0.3 h_max .. 0.8 h_max."""
    positions, lo, hi = simple_cubic(6, 8, D)
    radii = np.full(len(positions), 0.5 * D * (1 + 1e-6))
    top = positions[:, 2].max()
    extra = np.array([[positions[0, 0], positions[0, 1], top + 2.0 * D]])  # a gap of one diameter above the stack
    positions = np.vstack([positions, extra])
    radii = np.append(radii, 0.5 * D)
    hi = hi.copy()
    hi[2] = top + 3 * D
    (tmp_path / "atoms.dump").write_text(atoms_frame_text(100, lo, hi, sphere_columns(positions, radii)))
    run = analyse_run(tmp_path / "atoms.dump", options=AnalysisOptions(n_bootstrap=0))
    floor = analysis_summary(run)["floor"]
    assert analysis_summary(run)["h_max"] == pytest.approx(top + 2.5 * D - floor, rel=1e-9)  # = 10 d
    assert analysis_summary(run)["h"] < 8.1 * D < analysis_summary(run)["h_max"]
    # slab 0.3 * 10 d .. 0.8 * 10 d = 3 d .. 8 d holds layers 4..8 whole: phi = pi/6; with h (8 d) the
    # slab 2.4 d .. 6.4 d, also pi/6 to the caps' symmetry
    assert analysis_summary(run)["phi_slab_hmax"] == pytest.approx(np.pi / 6, rel=1e-3)
