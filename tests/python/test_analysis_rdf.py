"""g(r) on lattices (peak positions and shell counts) and on a random packing (normalisation)."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.rdf import radial_distribution, seed_bin_width
from adpack.readers import read_last_atom_frame
from dump_text_writer import write_packing_dump
from packings import lattice_dump, random_sequential_addition

SC_SHELLS = {1.0: 6, np.sqrt(2.0): 12, np.sqrt(3.0): 8, 2.0: 6, np.sqrt(5.0): 24}
FCC_SHELLS = {1.0: 12, np.sqrt(2.0): 6, np.sqrt(3.0): 24, 2.0: 12, np.sqrt(5.0): 24}


def _shell_count(rdf, ratio, d):
    window = np.abs(rdf.r - ratio * d) < 0.05 * d
    return rdf.counts[window].sum(), rdf.r[window][np.argmax(rdf.g[window])]


def test_seed_bin_widths():
    assert seed_bin_width(0.30, 2.0) == pytest.approx(0.10)
    assert seed_bin_width(0.40, 2.0) == pytest.approx(0.04)


@pytest.mark.parametrize(
    "kind, shells, size",
    [("sc", SC_SHELLS, {"n_side": 8, "n_layers": 14}), ("fcc", FCC_SHELLS, {"n_cells": 5, "n_planes": 25})],
)
def test_lattice_shells(tmp_path, kind, shells, size):
    frame, _ = lattice_dump(tmp_path, kind, **size)
    d = 2e-6
    rdf = radial_distribution(frame)
    assert rdf.bin_width == pytest.approx(0.02 * d, rel=1e-5)  # phi >= 0.4: fine bins
    assert rdf.r_max >= 2.3 * d
    for ratio, count in shells.items():
        if ratio * d > rdf.r_max:
            continue
        found, peak = _shell_count(rdf, ratio, d)
        assert found == pytest.approx(count, abs=1e-9), f"shell {ratio:.3f} d"
        assert abs(peak - ratio * d) < 0.02 * d  # the peak bin holds the lattice distance
    # nothing between the first two shells of the lattice
    gap = (rdf.r > 1.05 * d) & (rdf.r < (np.sqrt(2.0) - 0.05) * d)
    assert rdf.counts[gap].sum() == 0
    # g is the observed over the ideal-gas count of spheres with the lattice's layer heights
    np.testing.assert_allclose(rdf.g[rdf.ideal > 0] * rdf.ideal[rdf.ideal > 0], rdf.counts[rdf.ideal > 0])


def test_random_packing_tends_to_one(tmp_path):
    positions = random_sequential_addition(0.30, 12.0, 30.0, 0.5, seed=3)
    path = write_packing_dump(tmp_path / "rsa.dump", positions, np.full(len(positions), 0.5), [0, 0, -1], [12, 12, 32])
    rdf = radial_distribution(read_last_atom_frame(path))
    assert rdf.bin_width == pytest.approx(0.05)  # phi < 0.4: coarse bins
    assert np.all(rdf.g[rdf.r < 1.0] == 0.0)  # hard spheres: no centre closer than d
    assert rdf.g[np.argmin(np.abs(rdf.r - 1.025))] > 1.5  # contact peak
    far = rdf.r > 2.5
    assert np.mean(rdf.g[far]) == pytest.approx(1.0, abs=0.03)


def test_ideal_counts_of_a_homogeneous_gas():
    from adpack.analysis.rdf import ideal_counts

    # centres spread uniformly in height: far from the ends the ideal count is rho 4 pi r^2 dr per reference
    rng = np.random.default_rng(0)
    z_all = rng.uniform(0.0, 100.0, 200_000)
    z_reference = z_all[(z_all > 40.0) & (z_all < 60.0)]
    edges = np.linspace(0.0, 5.0, 11)
    area = 400.0
    per_reference = ideal_counts(z_reference, z_all, edges, area) / z_reference.size
    bulk = z_all.size / (area * 100.0) * 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
    np.testing.assert_allclose(per_reference[1:], bulk[1:], rtol=0.01)


def test_thin_film_is_edge_corrected(tmp_path):
    # a film 6 d thick cut from a random packing: shells of radius 2.5-4 d leave the film; against the
    # ideal gas of the same height profile g -> 1 (against the bulk density it would fall to about 0.8)
    positions = random_sequential_addition(0.30, 14.0, 30.0, 0.5, seed=8)
    film = positions[positions[:, 2] < 6.0]
    path = write_packing_dump(tmp_path / "film.dump", film, np.full(len(film), 0.5), [0, 0, -1], [14, 14, 10])
    rdf = radial_distribution(read_last_atom_frame(path), r_max=4.0)
    far = (rdf.r > 2.5) & (rdf.r < 4.0)
    assert np.mean(rdf.shell_inside[far]) < 0.85
    uncorrected = rdf.g * rdf.shell_inside
    assert np.mean(uncorrected[far]) < 0.85
    assert np.mean(rdf.g[far]) == pytest.approx(1.0, abs=0.03)


def test_rdf_needs_spheres_in_the_slab(tmp_path):
    positions = np.array([[1e-6, 1e-6, 1e-6], [3e-6, 1e-6, 1e-6], [1e-6, 1e-6, 9e-6]])
    path = write_packing_dump(tmp_path / "sparse.dump", positions, np.full(3, 1e-6), [0, 0, 0], [1e-5, 1e-5, 2e-5])
    with pytest.raises(ValueError, match="no sphere centre lies in the slab"):
        radial_distribution(read_last_atom_frame(path), h=10e-6, floor=0.0, phi=0.1)
