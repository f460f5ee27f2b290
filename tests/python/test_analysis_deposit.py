"""The deposit checks (adpack.analysis.deposit): a deposit too thin for the slab, a packing with no floor under
it and one that fills only part of the plane get a warning, in analysis.json and on the command line; a floor
deposit of several layers gets none."""

from __future__ import annotations

import json

import numpy as np
import pytest
from adpack.analysis.deposit import check_deposit
from adpack.analysis.packing import analyse_packing
from adpack.cli import main
from dump_text_writer import write_packing_dump
from packings import simple_cubic

D = 2e-6  # sphere diameter [m]


def _frame(tmp_path, positions, lo, hi):
    from adpack.readers import read_last_atom_frame

    radii = np.full(positions.shape[0], 0.5 * D)
    return read_last_atom_frame(write_packing_dump(tmp_path / "packing.dump", positions, radii, lo, hi))


def _check(frame):
    return check_deposit(frame, analyse_packing(frame))


@pytest.mark.parametrize("layers, thin", [(3, True), (4, False), (10, False)])
def test_a_deposit_thinner_than_two_diameters_of_slab_is_warned_about(tmp_path, layers, thin):
    # a simple cubic stack of n layers has h = n d: the slab 0.3h-0.8h is n/2 diameters thick
    positions, lo, hi = simple_cubic(9, layers, D)
    check = _check(_frame(tmp_path, positions, lo, hi))
    assert check.slab_diameters == pytest.approx(layers / 2, rel=1e-9)
    assert check.n_on_floor == 81 and check.floor_area_fraction == pytest.approx(np.pi / 4, rel=1e-9)
    assert check.column_coverage == 1.0 and check.columns == [3, 3]
    assert any("too thin for the slab" in w for w in check.warnings) == thin
    assert len(check.warnings) == (1 if thin else 0)


def test_a_packing_with_no_floor_under_it_is_warned_about(tmp_path):
    # the same lattice, every sphere lifted by a random amount up to six diameters: about one in 240 of the
    # bottom layer lies within 0.05 r of the lowest bottom
    positions, lo, hi = simple_cubic(9, 8, D)
    rng = np.random.default_rng(3)
    positions[:, 2] += rng.uniform(0.0, 6 * D, positions.shape[0])
    check = _check(_frame(tmp_path, positions, lo, hi))
    assert check.n_on_floor < 8  # of the 81 on the floor before
    assert check.floor_area_fraction == pytest.approx(check.n_on_floor * np.pi / 4 / 81, rel=1e-9)
    assert [w.split(":")[0] for w in check.warnings] == ["no floor under the packing"]


def test_a_packing_that_fills_a_third_of_the_plane_is_warned_about(tmp_path):
    # a 9 x 9 plane of which only the columns x < 3 d hold spheres (a heap, a drum): one of three columns in x
    positions, lo, hi = simple_cubic(9, 8, D)
    positions = positions[positions[:, 0] < 3 * D]
    check = _check(_frame(tmp_path, positions, lo, hi))
    assert check.column_coverage == pytest.approx(1 / 3)
    assert [w.split(":")[0] for w in check.warnings] == ["the packing does not fill the plane"]
    assert "33.3 % of its 3 x 3 columns" in check.warnings[0]


def test_warnings_reach_analysis_json_and_the_command_line(tmp_path, capsys):
    positions, lo, hi = simple_cubic(9, 3, D)
    radii = np.full(positions.shape[0], 0.5 * D * (1 + 1e-6))
    dump = write_packing_dump(tmp_path / "thin.dump", positions, radii, lo, hi)
    assert main(["analyze", "--atoms", str(dump), "--no-figures", "--out", str(tmp_path / "out")]) == 0
    result = json.loads((tmp_path / "out" / "analysis.json").read_text())
    assert result["deposit_check"]["slab_diameters"] == pytest.approx(1.5, rel=1e-5)
    assert len(result["warnings"]) == 1 and result["warnings"][0].startswith("deposit too thin for the slab")
    err = capsys.readouterr().err
    assert "adpack analyze: thin: warning: deposit too thin for the slab: h = 3 mean diameters" in err

    thick, lo, hi = simple_cubic(9, 10, D)
    dump = write_packing_dump(tmp_path / "thick.dump", thick, np.full(thick.shape[0], 0.5 * D * (1 + 1e-6)), lo, hi)
    assert main(["analyze", "--atoms", str(dump), "--no-figures", "--out", str(tmp_path / "out2")]) == 0
    assert "warnings" not in json.loads((tmp_path / "out2" / "analysis.json").read_text())
    assert "warning" not in capsys.readouterr().err
