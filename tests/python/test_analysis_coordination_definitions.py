"""Z under each reading of the seed's definition, on lattices whose every count is known.

A simple cubic lattice of touching spheres, 10 layers on a wall at z = 0, periodic in x and y: a sphere has 4
neighbours in its layer and one above and one below, so Z = 6 inside, 5 in the bottom and the top layer.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from adpack.analysis.coordination import geometric_coordination, slab_selection
from adpack.analysis.coordination_definitions import floor_plane, touching_floor, z_definitions
from adpack.analysis.packing import analyse_packing
from adpack.cli import main
from adpack.readers import read_last_atom_frame
from dump_text_writer import atoms_frame_text, sphere_columns
from packings import simple_cubic
from test_analysis_cli import make_run

DIAMETER = 2e-6
LAYERS = 10


def lattice_frame(tmp_path, boundary="pp pp ff", layer_gap=0.0):
    """The lattice as a real dump; ``layer_gap`` opens the vertical contacts by that fraction of d."""
    positions, lo, hi = simple_cubic(6, LAYERS, DIAMETER)
    positions[:, 2] = (np.floor(positions[:, 2] / DIAMETER) * (1.0 + layer_gap) + 0.5) * DIAMETER
    radii = np.full(positions.shape[0], 0.5 * DIAMETER * (1.0 + 1e-6))  # touching neighbours overlap slightly
    path = tmp_path / "lattice.dump"
    path.write_text(atoms_frame_text(0, lo, hi, sphere_columns(positions, radii), boundary=boundary))
    return read_last_atom_frame(path)


def definitions_of(frame, tolerance=0.0):
    packing = analyse_packing(frame)
    in_slab = slab_selection(frame, packing.slab_lower, packing.slab_upper)
    z = geometric_coordination(frame, tolerance)
    return z_definitions(frame, in_slab, z, tolerance=tolerance)


def test_each_selection_averages_the_spheres_it_names(tmp_path):
    result = definitions_of(lattice_frame(tmp_path))
    entries = result.entries
    assert result.floor_plane == 0.0 and result.n_floor_spheres == 36  # the bottom layer
    # slab 0.3 h .. 0.8 h of h = 10 d holds layers 3..7, all inside: Z = 6
    assert entries["geometric_slab"].mean == 6.0 and entries["geometric_slab"].n == 5 * 36
    # all: 8 layers of 6 and two of 5
    assert entries["geometric_all"].mean == pytest.approx((8 * 6 + 2 * 5) / 10)
    # without the floor layer: 8 layers of 6 and the top one of 5
    assert entries["geometric_all_but_floor_spheres"].mean == pytest.approx((8 * 6 + 5) / 9)
    assert entries["geometric_all_but_floor_spheres"].n == 9 * 36
    # the floor as a neighbour: the bottom layer has 6 too
    assert entries["geometric_all_floor_as_neighbour"].mean == pytest.approx((9 * 6 + 5) / 10)
    # two values only (5 and 6): no normal fit, the moments
    assert entries["geometric_all"].fit_method == "moments"
    assert entries["geometric_all"].fit_variance == pytest.approx(0.16)  # p (1 - p) with p = 0.2
    assert entries["geometric_all"].sem == pytest.approx(np.std([6] * 288 + [5] * 72, ddof=1) / np.sqrt(360))


def test_the_tolerance_counts_contacts_opened_by_less_than_it(tmp_path):
    # layers 0.5 % of d apart: the vertical pairs are not in contact at tolerance 0 nor 1e-3, but are at 1e-2
    frame = lattice_frame(tmp_path, layer_gap=0.005)
    entries = definitions_of(frame).entries
    assert entries["geometric_slab"].mean == 4.0
    assert entries["geometric_slab_tol1e-3"].mean == 4.0
    assert entries["geometric_slab_tol1e-2"].mean == 6.0


def test_a_shrink_wrapped_bottom_has_no_floor_and_says_so(tmp_path):
    frame = lattice_frame(tmp_path, boundary="pp pp sm")
    assert floor_plane(frame.box) is None
    result = definitions_of(frame)
    assert result.floor_plane is None and result.n_floor_spheres is None
    assert "geometric_all_but_floor_spheres" not in result.entries
    assert "not fixed" in result.notes[0]


def test_a_sphere_lifted_off_the_floor_does_not_touch_it(tmp_path):
    frame = lattice_frame(tmp_path)
    assert touching_floor(frame, 0.0).sum() == 36
    assert touching_floor(frame, -1e-3 * DIAMETER).sum() == 0  # the floor a little lower: no sphere reaches it
    assert touching_floor(frame, -1e-3 * DIAMETER, tolerance=1e-2).sum() == 36


def test_analysis_json_has_every_definition_beside_the_old_keys(tmp_path):
    make_run(tmp_path / "run")
    assert main(["analyze", str(tmp_path / "run"), "--no-figures", "--bootstrap", "0"]) == 0
    result = json.loads((tmp_path / "run" / "analysis.json").read_text())
    definitions = result["Z_definitions"]
    assert definitions["geometric_slab"]["mean"] == result["Z_geometric_mean"]
    assert definitions["geometric_all"]["mean"] == result["Z_geometric_mean_all"]
    assert definitions["network_slab"]["mean"] == result["Z_network_mean"]
    assert definitions["network_all"]["mean"] == result["Z_network_mean_all"]
    assert definitions["geometric_slab"]["fit_mean"] == result["Z_geometric_fit"]["mean"]
    for name, entry in definitions.items():
        if isinstance(entry, dict):
            assert entry["definition"] and entry["n"] > 0, name
            assert entry["fit_sigma"] == pytest.approx(np.sqrt(entry["fit_variance"])), name
    assert "Z_definitions" in result["definitions"]
