"""Packing height and slab volume fraction on packings with known answers."""

from __future__ import annotations

import numpy as np
import pytest
from adpack.analysis.packing import analyse_packing, exposed_mask, sphere_volume_between
from adpack.readers import read_last_atom_frame
from dump_text_writer import write_packing_dump
from packings import lattice_dump, random_sequential_addition

PHI_SC = np.pi / 6.0
PHI_FCC = np.pi / (3.0 * np.sqrt(2.0))  # 0.74048


def test_cap_volumes_are_exact():
    radius = np.array([1.0])
    # a hemisphere, a cap of height r/2: pi h^2 (3r - h) / 3, and the whole sphere
    assert sphere_volume_between(np.array([0.0]), radius, 0.0, 5.0)[0] == pytest.approx(2.0 * np.pi / 3.0, rel=1e-14)
    cap = np.pi * 0.5**2 * (3.0 - 0.5) / 3.0
    assert sphere_volume_between(np.array([0.0]), radius, 0.5, 5.0)[0] == pytest.approx(cap, rel=1e-14)
    assert sphere_volume_between(np.array([0.0]), radius, -3.0, 3.0)[0] == pytest.approx(4.0 * np.pi / 3.0, rel=1e-14)
    assert sphere_volume_between(np.array([0.0]), radius, 1.5, 3.0)[0] == 0.0


def test_simple_cubic_height_and_phi(tmp_path):
    frame, _ = lattice_dump(tmp_path, "sc", n_side=6, n_layers=10)
    result = analyse_packing(frame)
    diameter = 2e-6
    assert result.h == pytest.approx(10 * diameter, rel=1e-5)  # top of the 10th layer
    assert result.n_exposed == 36  # the top layer, 6 x 6
    assert result.floor == pytest.approx(0.0, abs=1e-11)
    # slab thickness 0.5 h = 5 d: a whole number of lattice periods, so exactly pi/6 (radii enlarged by 1e-6)
    assert result.phi_slab == pytest.approx(PHI_SC, abs=1e-5)


def test_fcc_height_and_phi(tmp_path):
    frame, _ = lattice_dump(tmp_path, "fcc", n_cells=4, n_planes=21)
    diameter = 2e-6
    spacing = np.sqrt(2.0) * diameter / 2.0  # between (002) planes
    result = analyse_packing(frame)
    assert result.h == pytest.approx(diameter + 20 * spacing, rel=1e-5)
    assert result.n_exposed == 32  # one (002) plane: 2 spheres per cell, 4 x 4 cells
    # 0.5 h is not a whole number of plane spacings: the residual is below 1e-3
    assert result.phi_slab == pytest.approx(PHI_FCC, abs=1e-3)
    # with h a whole number of cell edges the slab holds whole periods: exact
    exact = analyse_packing(frame, h=12 * 2 * spacing)
    assert exact.phi_slab == pytest.approx(PHI_FCC, abs=1e-5)


def test_random_sequential_addition_phi(tmp_path):
    radius = 0.5e-6
    positions = random_sequential_addition(0.30, 12.0, 30.0, 0.5, seed=3) * 1e-6
    path = write_packing_dump(
        tmp_path / "rsa.dump", positions, np.full(len(positions), radius), [0, 0, -1e-6], [12e-6, 12e-6, 32e-6]
    )
    result = analyse_packing(read_last_atom_frame(path))
    assert result.phi_slab == pytest.approx(0.30, abs=0.01)
    # the surface is the top of the box, within a couple of radii
    assert result.floor + result.h == pytest.approx(30e-6, abs=2 * radius)


def test_height_ignores_a_single_sphere_on_top(tmp_path):
    frame, positions = lattice_dump(tmp_path, "sc", n_side=6, n_layers=10)
    diameter = 2e-6
    # a small sphere (r = d/4) far above the centre of one column
    extra = np.vstack([positions, [[3e-6, 3e-6, 14 * diameter]]])
    radii = np.r_[np.full(len(positions), 1e-6), 0.5e-6]
    path = write_packing_dump(tmp_path / "outlier.dump", extra, radii, [0, 0, 0], [12e-6, 12e-6, 1e-4])
    frame = read_last_atom_frame(path)
    exposed = exposed_mask(frame)
    assert exposed.sum() == 36  # the outlier hides the one top sphere below it and is itself exposed
    assert exposed[-1]
    h = analyse_packing(frame).h
    expected = (35 * 10 * diameter + (14 * diameter + 0.5e-6)) / 36
    assert h == pytest.approx(expected, rel=1e-9)
