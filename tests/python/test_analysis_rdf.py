"""g(r) on lattices (peak positions and shell counts) and on a random packing (normalisation)."""

from __future__ import annotations

import numpy as np
import pytest

from adpack.analysis.rdf import RadialDistribution, radial_distribution, seed_bin_width
from adpack.readers import iter_atom_frames, read_last_atom_frame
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


@pytest.mark.parametrize("kind, shells, size", [("sc", SC_SHELLS, {"n_side": 8, "n_layers": 14}),
                                                ("fcc", FCC_SHELLS, {"n_cells": 5, "n_planes": 25})])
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
    # the first peak integrates to the coordination number through the density: rho * sum(g * shell) = Z
    first = np.abs(rdf.r - d) < 0.05 * d
    shell_volume = 4.0 / 3.0 * np.pi * (rdf.edges[1:] ** 3 - rdf.edges[:-1] ** 3)
    assert rdf.density * np.sum(rdf.g[first] * shell_volume[first]) == pytest.approx(shells[1.0], rel=1e-3)


def test_random_packing_tends_to_one(tmp_path):
    positions = random_sequential_addition(0.30, 12.0, 30.0, 0.5, seed=3)
    path = write_packing_dump(tmp_path / "rsa.dump", positions, np.full(len(positions), 0.5), [0, 0, -1], [12, 12, 32])
    rdf = radial_distribution(read_last_atom_frame(path))
    assert rdf.bin_width == pytest.approx(0.05)  # phi < 0.4: coarse bins
    assert np.all(rdf.g[rdf.r < 1.0] == 0.0)  # hard spheres: no centre closer than d
    assert rdf.g[np.argmin(np.abs(rdf.r - 1.025))] > 1.5  # contact peak
    far = rdf.r > 2.5
    assert np.mean(rdf.g[far]) == pytest.approx(1.0, abs=0.03)


def test_rdf_over_frames(tmp_path):
    frame, _ = lattice_dump(tmp_path, "sc", n_side=8, n_layers=14)
    text = (tmp_path / "sc.dump").read_text()
    (tmp_path / "two.dump").write_text(text + text)
    d = 2e-6
    analysis = RadialDistribution(iter_atom_frames(tmp_path / "two.dump"), bin_width=0.02 * d, r_max=2.5 * d).run()
    window = np.abs(analysis.results.r - d) < 0.05 * d
    assert analysis.results.counts[window].sum() == pytest.approx(6.0)
    assert analysis.n_frames == 2


def test_shell_fraction_hat_box():
    from adpack.analysis.rdf import shell_fraction_inside

    fraction = shell_fraction_inside(np.array([0.0, 5.0, 5.0]), np.array([1.0, 4.0, 10.0]), 0.0, 10.0)
    np.testing.assert_allclose(fraction[0], [0.5, 0.5, 0.5])  # on the band's edge: half of any shell
    np.testing.assert_allclose(fraction[1], [1.0, 1.0, 0.5])  # in the middle: whole shells, until r > 5


def test_thin_film_is_edge_corrected(tmp_path):
    # a film 6 d thick cut from a random packing: shells of radius 2.5-4 d leave the film, the
    # hat-box correction restores g -> 1 (uncorrected, g would fall to about 0.8 there)
    positions = random_sequential_addition(0.30, 14.0, 30.0, 0.5, seed=8)
    film = positions[positions[:, 2] < 6.0]
    path = write_packing_dump(tmp_path / "film.dump", film, np.full(len(film), 0.5), [0, 0, -1], [14, 14, 10])
    rdf = radial_distribution(read_last_atom_frame(path), r_max=4.0)
    far = (rdf.r > 2.5) & (rdf.r < 4.0)
    assert np.mean(rdf.shell_inside[far]) < 0.8
    uncorrected = rdf.g * rdf.shell_inside
    assert np.mean(uncorrected[far]) < 0.85
    # the band of centres ends at the mean summit centre, a little below the film's top: g is ~6 % high
    assert np.mean(rdf.g[far]) == pytest.approx(1.0, abs=0.1)


def test_rdf_needs_spheres_in_the_slab(tmp_path):
    positions = np.array([[1e-6, 1e-6, 1e-6], [3e-6, 1e-6, 1e-6], [1e-6, 1e-6, 9e-6]])
    path = write_packing_dump(tmp_path / "sparse.dump", positions, np.full(3, 1e-6), [0, 0, 0], [1e-5, 1e-5, 2e-5])
    with pytest.raises(ValueError, match="no sphere centre lies in the slab"):
        radial_distribution(read_last_atom_frame(path), h=10e-6, floor=0.0, phi=0.1)
