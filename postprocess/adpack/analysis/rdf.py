r"""Radial distribution function g(r) of a deposited slab (periodic x, y, open z).

Bin width (seed §3.3): :math:`\Delta r = 0.05\,d` for :math:`\phi < 0.4` and
:math:`0.02\,d` for :math:`\phi \ge 0.4`, with :math:`d` the mean diameter.

Normalisation for a finite slab
    The packing is open at the floor and at the free surface.  Reference
    spheres are those with centres in the φ slab
    :math:`z_0 + 0.3h \le z_i \le z_0 + 0.8h` (the bulk); neighbours are all
    spheres (minimum image in x, y).  Centres can only lie in
    :math:`c_{lo} = z_0 + \bar r \le z \le c_{hi} = z_0 + h - \bar r`, so the
    ideal-gas count of a shell is reduced by the fraction of the shell inside
    that band.  By Archimedes' hat-box theorem the area of a sphere of radius
    r between two planes is proportional to their distance, so the fraction is

    .. math::  s_i(r) = \frac{\left[\min(c_{hi}, z_i + r) - \max(c_{lo}, z_i - r)\right]^+}{2r} ,

    exactly 1 for a shell that stays inside the packing.  With :math:`n_i(r)`
    the number of centres at distance :math:`[r, r+\Delta r)` from reference
    :math:`i` (bin centre :math:`r_m`),

    .. math::

        g(r) = \frac{\sum_{i \in ref} n_i(r)}{\rho\, \tfrac{4}{3}\pi\left[(r+\Delta r)^3 - r^3\right] \sum_{i \in ref} s_i(r_m)},
        \qquad \rho = \frac{\phi_{slab}}{\langle \tfrac{4}{3}\pi r_k^3 \rangle},

    i.e. the ideal-gas count of the bulk number density, taken from the slab
    volume fraction (exact cap counting) so that it does not depend on where
    lattice planes fall relative to bin or slab edges.  The mean number of
    neighbours per reference in each bin (``counts``) is returned too; its sum
    over a shell is the shell's coordination number, independent of ρ.
    :math:`r_{max}` defaults to the smaller of 5 d and just under half the
    shorter horizontal period.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

import numpy as np

from ..readers.atoms import AtomFrame
from .base import FrameAnalysis
from .neighbours import pairs_within
from .packing import analyse_packing

#: volume fraction at which the seed switches from the coarse to the fine bin width
FINE_BINS_FROM_PHI = 0.4


def seed_bin_width(phi: float, diameter: float) -> float:
    """Bin width of seed §3.3: 0.05 d below φ = 0.4, 0.02 d from φ = 0.4 on."""
    return (0.05 if phi < FINE_BINS_FROM_PHI else 0.02) * diameter


@dataclass
class RDFResult:
    """g(r) on bins [edges[k], edges[k+1]); lengths in the dump's units."""

    r: np.ndarray  # bin centres
    edges: np.ndarray
    g: np.ndarray
    counts: np.ndarray  # mean neighbours per reference sphere in each bin
    shell_inside: np.ndarray  # mean fraction of the reference shells inside the centre band
    n_reference: int
    density: float
    bin_width: float
    r_max: float
    diameter: float

    def as_dict(self) -> dict:
        return {
            "r": self.r.tolist(),
            "g": self.g.tolist(),
            "r_over_d": (self.r / self.diameter).tolist(),
            "counts_per_sphere": self.counts.tolist(),
            "shell_fraction_inside": self.shell_inside.tolist(),
            "n_reference": self.n_reference,
            "number_density": self.density,
            "bin_width": self.bin_width,
            "r_max": self.r_max,
            "diameter": self.diameter,
        }


def _default_r_max(frame: AtomFrame, diameter: float) -> float:
    horizontal = float(np.min(frame.box.lengths[:2]))
    return float(min(5.0 * diameter, 0.5 * horizontal * (1.0 - 1e-9)))


def shell_fraction_inside(z_reference: np.ndarray, radius: np.ndarray, band_lower: float, band_upper: float) -> np.ndarray:
    """Fraction of each sphere surface (centre z_reference, one row per reference; radius per column) in the band.

    Archimedes' hat-box theorem: the area of a spherical zone is 2 pi r times its height.
    """
    top = np.minimum(band_upper, z_reference[:, None] + radius[None, :])
    bottom = np.maximum(band_lower, z_reference[:, None] - radius[None, :])
    return np.clip(top - bottom, 0.0, None) / (2.0 * radius[None, :])


def neighbour_counts(
    frame: AtomFrame, reference: np.ndarray, edges: np.ndarray
) -> np.ndarray:
    """Histogram (summed over references) of centre distances from each reference sphere."""
    r_max = float(edges[-1])
    pairs, distances = pairs_within(frame.positions[reference], frame.positions, r_max, frame.box)
    not_self = distances > 0.0
    counts, _ = np.histogram(distances[not_self], bins=edges)
    return counts.astype(float)


def radial_distribution(
    frame: AtomFrame,
    bin_width: float | None = None,
    r_max: float | None = None,
    floor: float | None = None,
    h: float | None = None,
    phi: float | None = None,
) -> RDFResult:
    """g(r) of one frame with the slab normalisation of the module docstring.

    Parameters
    ----------
    frame : AtomFrame
    bin_width : float, optional
        Default :func:`seed_bin_width` of the slab volume fraction.
    r_max : float, optional
        Largest distance; default as in the module docstring.
    floor, h, phi : float, optional
        Floor, packing height and slab volume fraction if already known.

    Raises
    ------
    ValueError
        If no sphere centre lies in the slab.
    """
    if floor is None or h is None or phi is None:
        packing = analyse_packing(frame, floor=floor, h=h)
        floor, h, phi = packing.floor, packing.h, packing.phi_slab
    diameter = 2.0 * float(np.mean(frame.radii))
    bin_width = seed_bin_width(phi, diameter) if bin_width is None else float(bin_width)
    r_max = _default_r_max(frame, diameter) if r_max is None else float(r_max)
    n_bins = max(int(np.floor(r_max / bin_width + 1e-9)), 1)
    edges = np.arange(n_bins + 1) * bin_width
    z = frame.positions[:, 2]
    reference = np.flatnonzero((z >= floor + 0.3 * h) & (z <= floor + 0.8 * h))
    if reference.size == 0:
        raise ValueError(f"{frame.source}: no sphere centre lies in the slab {floor + 0.3 * h:g} .. {floor + 0.8 * h:g}")
    counts = neighbour_counts(frame, reference, edges) / reference.size
    density = phi / float(np.mean(4.0 / 3.0 * np.pi * frame.radii**3))
    shell = 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
    mean_radius = 0.5 * diameter
    middle = 0.5 * (edges[1:] + edges[:-1])
    inside = shell_fraction_inside(z[reference], middle, floor + mean_radius, floor + h - mean_radius).mean(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(inside > 0, counts / (density * shell * inside), np.nan)
    return RDFResult(
        r=middle,
        edges=edges,
        g=g,
        counts=counts,
        shell_inside=inside,
        n_reference=int(reference.size),
        density=float(density),
        bin_width=bin_width,
        r_max=float(edges[-1]),
        diameter=diameter,
    )


class RadialDistribution(FrameAnalysis):
    """g(r) averaged over frames on fixed bins (e.g. the last frames of a settled packing).

    Parameters
    ----------
    frames : iterable of AtomFrame
    bin_width, r_max : float
        Fixed for all frames (required, so that the bins agree).

    Results
    -------
    results.r, results.g, results.counts : ndarray
    """

    def __init__(self, frames: Iterable[AtomFrame], bin_width: float, r_max: float) -> None:
        super().__init__(frames)
        self._bin_width = bin_width
        self._r_max = r_max

    def _prepare(self) -> None:
        self._g: list[np.ndarray] = []
        self._counts: list[np.ndarray] = []
        self._r: np.ndarray | None = None

    def _single_frame(self, frame: AtomFrame) -> None:
        result = radial_distribution(frame, bin_width=self._bin_width, r_max=self._r_max)
        self._r = result.r
        self._g.append(result.g)
        self._counts.append(result.counts)

    def _conclude(self) -> None:
        self.results.r = self._r
        self.results.g = np.mean(self._g, axis=0)
        self.results.counts = np.mean(self._counts, axis=0)
