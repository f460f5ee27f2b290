"""Known packings for the analysis tests: simple cubic and FCC lattices, random sequential addition."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def simple_cubic(n_side: int, n_layers: int, diameter: float):
    """Simple cubic lattice of touching spheres on a floor at z = 0, periodic in x, y.

    Returns positions (n, 3), box lo (3,), box hi (3,).  Layer k has its centres
    at z = (k + 1/2) d, so the top of the packing is at n_layers * d.
    """
    k = np.arange(n_side)
    layers = np.arange(n_layers)
    gx, gy, gz = np.meshgrid(k, k, layers, indexing="ij")
    positions = np.column_stack([gx.ravel() + 0.5, gy.ravel() + 0.5, gz.ravel() + 0.5]) * diameter
    lo = np.zeros(3)
    hi = np.array([n_side * diameter, n_side * diameter, (n_layers + 40) * diameter])
    return positions, lo, hi


def fcc(n_cells: int, n_planes: int, diameter: float):
    """FCC lattice of touching spheres with (001) planes parallel to the floor.

    Cubic cell edge a = sqrt(2) d; plane p (p = 0 .. n_planes-1) at z = d/2 + p a/2,
    alternating the two in-plane sublattices.  Returns positions, box lo, box hi.
    """
    a = np.sqrt(2.0) * diameter
    points = []
    for p in range(n_planes):
        shift = 0.0 if p % 2 == 0 else 0.5
        for i in range(n_cells):
            for j in range(n_cells):
                for base in ((0.0, 0.0), (0.5, 0.5)):
                    points.append(
                        ((i + base[0] + shift) % n_cells * a, (j + base[1]) % n_cells * a, 0.5 * diameter + p * 0.5 * a)
                    )
    positions = np.array(points)
    lo = np.zeros(3)
    hi = np.array([n_cells * a, n_cells * a, 0.5 * diameter + n_planes * a + 20 * diameter])
    return positions, lo, hi


def random_sequential_addition(phi: float, box_side: float, height: float, radius: float, seed: int = 1):
    """Hard spheres placed one by one at uniform random positions, rejecting overlaps.

    The box is periodic in all three directions (x, y with period box_side, z
    with period height), so the centre density is uniform and the volume
    fraction is ``phi`` everywhere on average; the spheres are returned with
    centres in 0 <= z < height (a few stick out through z = 0 and z = height,
    which the slab analysis never sees).  Returns positions (n, 3).
    """
    rng = np.random.default_rng(seed)
    target = int(round(phi * box_side**2 * height / (4.0 / 3.0 * np.pi * radius**3)))
    period = np.array([box_side, box_side, height])
    contact = 2.0 * radius
    positions = np.empty((target, 3))
    placed = 0
    for _batch in range(100000):
        # candidates in random order; each is tested against every sphere placed before it
        candidates = rng.uniform(0.0, 1.0, (4000, 3)) * period
        if placed:
            nearest, _ = cKDTree(positions[:placed], boxsize=period).query(candidates, k=1)
            candidates = candidates[nearest >= contact]
        batch_start = placed
        for trial in candidates:
            separation = positions[batch_start:placed] - trial
            separation -= period * np.round(separation / period)
            if placed > batch_start and np.min(np.einsum("ij,ij->i", separation, separation)) < contact**2:
                continue
            positions[placed] = trial
            placed += 1
            if placed == target:
                return positions
    raise RuntimeError(f"RSA jammed at {placed} of {target} spheres")


def lattice_dump(tmp_path, kind: str, diameter: float = 2e-6, overlap: float = 1e-6, **size):
    """Write a lattice packing as a real dump, read it back; return (frame, diameter, lattice info).

    The radii are enlarged by the relative ``overlap`` so that touching
    neighbours overlap slightly, as in a DEM packing (the geometric contact
    criterion is a strict inequality).
    """
    from adpack.readers import read_last_atom_frame
    from dump_text_writer import write_packing_dump

    if kind == "sc":
        positions, lo, hi = simple_cubic(size.get("n_side", 6), size.get("n_layers", 10), diameter)
    elif kind == "fcc":
        positions, lo, hi = fcc(size.get("n_cells", 4), size.get("n_planes", 21), diameter)
    else:
        raise ValueError(kind)
    radii = np.full(positions.shape[0], 0.5 * diameter * (1.0 + overlap))
    path = write_packing_dump(tmp_path / f"{kind}.dump", positions, radii, lo, hi)
    return read_last_atom_frame(path), positions
