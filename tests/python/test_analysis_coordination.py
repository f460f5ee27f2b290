"""Geometric and force-network coordination numbers, the Z distribution and its normal fit."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.coordination import (
    coordination_statistics,
    fit_normal_distribution,
    geometric_coordination,
    network_coordination,
    slab_selection,
)
from adpack.analysis.packing import analyse_packing
from adpack.readers import iter_contact_frames, read_last_atom_frame
from dump_text_writer import local_frame_text, synthetic_contacts, write_packing_dump
from packings import lattice_dump, random_sequential_addition


@pytest.mark.parametrize("kind, expected", [("sc", 6), ("fcc", 12)])
def test_lattice_coordination(tmp_path, kind, expected):
    frame, _ = lattice_dump(tmp_path, kind)
    z = geometric_coordination(frame)
    packing = analyse_packing(frame)
    inside = slab_selection(frame, packing.slab_lower, packing.slab_upper)
    stats = coordination_statistics(z, inside)
    assert stats.mean == expected and stats.variance == 0.0
    assert stats.counts[expected] == inside.sum()
    assert stats.fit_method == "moments" and stats.fit_mean == expected
    # across the periodic x, y faces every sphere keeps its full shell; only floor and top lose neighbours
    assert np.all(z[inside] == expected)
    assert stats.mean_all < expected


def test_exactly_touching_lattice_needs_a_tolerance(tmp_path):
    # spheres at exactly r_i + r_j do not touch by the strict criterion; a relative tolerance counts them
    frame, _ = lattice_dump(tmp_path, "sc", overlap=-1e-9)
    assert geometric_coordination(frame).max() == 0
    assert geometric_coordination(frame, tolerance=1e-6).max() == 6


def test_rattlers_and_chain_ends(tmp_path):
    # a chain of 4 touching spheres along x and one isolated sphere: Z = 1, 2, 2, 1, 0
    positions = (
        np.array([[1.0, 5.0, 5.0], [2.99, 5.0, 5.0], [4.98, 5.0, 5.0], [6.97, 5.0, 5.0], [5.0, 5.0, 12.0]]) * 1e-6
    )
    path = write_packing_dump(tmp_path / "chain.dump", positions, np.full(5, 1e-6), [0, 0, 0], [20e-6, 20e-6, 40e-6])
    frame = read_last_atom_frame(path)
    z = geometric_coordination(frame)
    np.testing.assert_array_equal(z, [1, 2, 2, 1, 0])
    stats = coordination_statistics(z)
    assert (stats.rattlers, stats.chain_ends) == (1, 2)
    assert stats.rattler_fraction == pytest.approx(0.2) and stats.chain_end_fraction == pytest.approx(0.4)
    assert stats.counts == [1, 2, 2]


def test_periodic_neighbour_across_the_side_face(tmp_path):
    # two spheres at x = 0.5 and x = L - 0.5 (in units of r) overlap through the periodic face
    positions = np.array([[0.45e-6, 5e-6, 5e-6], [9.5e-6, 5e-6, 5e-6]])
    path = write_packing_dump(tmp_path / "pbc.dump", positions, np.full(2, 0.5e-6), [0, 0, 0], [10e-6, 10e-6, 20e-6])
    np.testing.assert_array_equal(geometric_coordination(read_last_atom_frame(path)), [1, 1])


def test_normal_fit_of_a_discretised_gaussian():
    rng = np.random.default_rng(11)
    z = np.clip(np.rint(rng.normal(3.2, np.sqrt(1.1), 50000)), 0, None).astype(int)
    mean, variance, mean_error, variance_error, method = fit_normal_distribution(z)
    assert method == "least_squares_pdf"
    # rounding to integers adds 1/12 to the variance (Sheppard) and the fit sees the discretised pdf
    assert mean == pytest.approx(3.2, abs=0.03)
    assert variance == pytest.approx(1.1 + 1 / 12, abs=0.06)
    assert mean_error is not None and 0 < mean_error < 0.05


def test_network_coordination_counts_necks(tmp_path):
    rng = np.random.default_rng(5)
    positions = random_sequential_addition(0.3, 10.0, 16.0, 0.5, seed=4)
    radii = np.full(len(positions), 0.5 * 1.03)
    columns, per_atom = synthetic_contacts(positions, radii, 10.0, rng, neck_gap=0.01)
    atoms_path = write_packing_dump(tmp_path / "atoms.dump", positions, radii, [0, 0, -1], [10, 10, 20], timestep=9)
    contacts_path = tmp_path / "contacts.dump"
    contacts_path.write_text(local_frame_text(9, [0, 0, -1], [10, 10, 20], columns))
    frame = read_last_atom_frame(atoms_path)
    (contacts,) = list(iter_contact_frames(contacts_path))
    z_network = network_coordination(frame, contacts)
    np.testing.assert_array_equal(z_network, per_atom)
    z_geometric = geometric_coordination(frame)
    state = columns["c_pf[7]"]
    # necked pairs (state 2) are in the network but not geometric contacts; state-1 pairs are both
    assert z_network.sum() - z_geometric.sum() == 2 * np.sum(state == 2)
    assert np.sum(state == 2) > 10 and np.sum(state == 0) > 10


def test_network_coordination_rejects_unknown_atoms(tmp_path):
    positions = np.array([[1e-6, 1e-6, 1e-6], [3e-6, 1e-6, 1e-6]])
    atoms_path = write_packing_dump(tmp_path / "atoms.dump", positions, np.full(2, 1e-6), [0, 0, 0], [1e-5, 1e-5, 1e-5])
    table = {"c_ids[1]": np.array([1]), "c_ids[2]": np.array([5])}
    table.update({f"c_pf[{k}]": np.array([1.0]) for k in range(1, 8)})
    contacts_path = tmp_path / "contacts.dump"
    contacts_path.write_text(local_frame_text(0, [0, 0, 0], [1e-5, 1e-5, 1e-5], table))
    with pytest.raises(ValueError, match="atom id 5"):
        network_coordination(read_last_atom_frame(atoms_path), next(iter_contact_frames(contacts_path)))


def test_neighbour_backends_agree(tmp_path):
    from adpack.analysis.neighbours import pairs_within, self_pairs_within

    positions = random_sequential_addition(0.3, 8.0, 12.0, 0.5, seed=6)
    path = write_packing_dump(tmp_path / "rsa.dump", positions, np.full(len(positions), 0.5), [0, 0, -1], [8, 8, 14])
    frame = read_last_atom_frame(path)
    by_mda, d_mda = self_pairs_within(frame.positions, 1.6, frame.box, backend="mdanalysis")
    by_tree, d_tree = self_pairs_within(frame.positions, 1.6, frame.box, backend="scipy")
    assert len(by_mda) > 1000
    assert set(map(tuple, by_mda)) == set(map(tuple, by_tree))
    # brute force with the minimum image in x, y only
    delta = frame.positions[None] - frame.positions[:, None]
    delta[..., :2] -= 8.0 * np.round(delta[..., :2] / 8.0)
    distance = np.sqrt((delta**2).sum(-1))
    assert len(by_mda) == np.sum(np.triu(distance < 1.6, k=1))
    reference = frame.positions[:50]
    cross_mda, _ = pairs_within(reference, frame.positions, 3.0, frame.box, backend="mdanalysis")
    cross_tree, _ = pairs_within(reference, frame.positions, 3.0, frame.box, backend="scipy")
    assert set(map(tuple, cross_mda)) == set(map(tuple, cross_tree))
    assert len(cross_tree) == np.sum(distance[:50] < 3.0)
    with pytest.raises(ValueError, match="backend"):
        self_pairs_within(frame.positions, 1.0, frame.box, backend="kd")
    with pytest.raises(ValueError, match="half the periodic box"):
        self_pairs_within(frame.positions, 4.5, frame.box)
