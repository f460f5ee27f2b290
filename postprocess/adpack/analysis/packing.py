r"""Packing height and the volume fraction of the middle slab.

Floor and height
    The floor is the lowest point of any sphere, :math:`z_0 = \min_i (z_i - r_i)`
    (the deposited spheres rest on the wall), unless it is given.  A sphere is
    *exposed* when no sphere above it overlaps it in vertical projection, i.e.
    there is no :math:`j` with :math:`z_j > z_i` (strictly) and horizontal
    (periodic) centre distance :math:`\rho_{ij} < r_i + r_j`.  The exposed
    spheres are the summits of the top surface; the packing height is the mean
    height of their tops above the floor,

    .. math::  h = \langle z_i + r_i \rangle_{i\ \mathrm{exposed}} - z_0 .

    For a lattice of flat layers (simple cubic, FCC with (001) planes
    horizontal) it is exactly the top of the top layer; for a rough deposit it
    is the mean height of the surface's summits, insensitive to a single sphere
    sticking out (which adds one term to the mean and hides a few below it).

Slab volume fraction
    As in the seed (§3.1) the volume fraction is measured in the slab
    :math:`z_0 + 0.3h \le z \le z_0 + 0.8h`, away from the floor and the free
    surface.  Every sphere contributes exactly the part of its volume inside
    the slab (a sphere cut by a plane counts as its caps or zone):

    .. math::

        V_i = \pi\left[r_i^2 t - t^3/3\right]_{t_1}^{t_2},\quad
        t_{1,2} = \mathrm{clip}(z_{1,2} - z_i, -r_i, r_i),\qquad
        \phi = \frac{\sum_i V_i}{L_x L_y (z_2 - z_1)} .

    x and y are periodic, so the slab's area is :math:`L_x L_y` and a sphere
    crossing a side face is counted once, through its own centre's copy.
    Overlapping spheres (soft contacts) count their overlap twice, as in DEM.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..readers.atoms import AtomFrame
from .neighbours import self_pairs_within

#: slab bounds as fractions of the packing height (seed §3.1)
SLAB_LOWER_FRACTION = 0.3
SLAB_UPPER_FRACTION = 0.8


@dataclass
class PackingResult:
    """Height and slab volume fraction of one frame (lengths in the dump's units)."""

    floor: float
    h: float
    slab_lower: float
    slab_upper: float
    phi_slab: float
    n_exposed: int
    n_atoms: int
    area: float

    def as_dict(self) -> dict:
        return asdict(self)


def packing_floor(frame: AtomFrame) -> float:
    """Lowest sphere bottom, :math:`\\min_i (z_i - r_i)`."""
    return float(np.min(frame.positions[:, 2] - frame.radii))


def exposed_mask(frame: AtomFrame) -> np.ndarray:
    """Spheres with no other sphere above them within horizontal distance r_i + r_j."""
    n = frame.n_atoms
    exposed = np.ones(n, dtype=bool)
    if n < 2:
        return exposed
    flat = frame.positions.copy()
    flat[:, 2] = 0.0
    pairs, horizontal = self_pairs_within(
        flat, 2.0 * float(frame.radii.max()), frame.box, periodic=(*frame.box.periodic[:2], False)
    )
    covering = horizontal < frame.radii[pairs[:, 0]] + frame.radii[pairs[:, 1]]
    pairs = pairs[covering]
    z = frame.positions[:, 2]
    z_first, z_second = z[pairs[:, 0]], z[pairs[:, 1]]
    # spheres at the same height (one lattice layer) do not cover each other
    exposed[pairs[z_first < z_second, 0]] = False
    exposed[pairs[z_second < z_first, 1]] = False
    return exposed


def packing_height(frame: AtomFrame, floor: float | None = None) -> tuple[float, int]:
    """Packing height h above the floor and the number of exposed spheres (module docstring)."""
    if frame.n_atoms == 0:
        raise ValueError(f"{frame.source}: frame at timestep {frame.timestep} has no atoms")
    base = packing_floor(frame) if floor is None else float(floor)
    exposed = exposed_mask(frame)
    top = frame.positions[exposed, 2] + frame.radii[exposed]
    return float(np.mean(top) - base), int(exposed.sum())


def sphere_volume_between(z_centres: np.ndarray, radii: np.ndarray, z_lower: float, z_upper: float) -> np.ndarray:
    """Exact volume of each sphere between the planes z_lower and z_upper."""
    t1 = np.clip(z_lower - z_centres, -radii, radii)
    t2 = np.clip(z_upper - z_centres, -radii, radii)
    antiderivative = lambda t: radii**2 * t - t**3 / 3.0  # noqa: E731 - area pi(r^2 - t^2) integrated
    return np.pi * (antiderivative(t2) - antiderivative(t1))


def slab_volume_fraction(frame: AtomFrame, z_lower: float, z_upper: float) -> float:
    """Solid volume fraction between two horizontal planes, area Lx * Ly (periodic x, y)."""
    if not z_upper > z_lower:
        raise ValueError(f"slab upper bound {z_upper} must exceed its lower bound {z_lower}")
    area = float(frame.box.lengths[0] * frame.box.lengths[1])
    volume = sphere_volume_between(frame.positions[:, 2], frame.radii, z_lower, z_upper).sum()
    return float(volume / (area * (z_upper - z_lower)))


def analyse_packing(
    frame: AtomFrame,
    floor: float | None = None,
    h: float | None = None,
    lower_fraction: float = SLAB_LOWER_FRACTION,
    upper_fraction: float = SLAB_UPPER_FRACTION,
) -> PackingResult:
    """Packing height and slab volume fraction of one frame.

    Parameters
    ----------
    frame : AtomFrame
    floor : float, optional
        z of the floor; default the lowest sphere bottom.
    h : float, optional
        Packing height; default from the exposed spheres (module docstring).
    lower_fraction, upper_fraction : float
        Slab bounds as fractions of h (seed: 0.3 and 0.8).
    """
    base = packing_floor(frame) if floor is None else float(floor)
    n_exposed = -1
    if h is None:
        h, n_exposed = packing_height(frame, base)
    z_lower = base + lower_fraction * h
    z_upper = base + upper_fraction * h
    return PackingResult(
        floor=base,
        h=float(h),
        slab_lower=z_lower,
        slab_upper=z_upper,
        phi_slab=slab_volume_fraction(frame, z_lower, z_upper),
        n_exposed=n_exposed,
        n_atoms=frame.n_atoms,
        area=float(frame.box.lengths[0] * frame.box.lengths[1]),
    )
