r"""Radial distribution function g(r) of a deposited slab (periodic x, y, open z).

Bin width (seed §3.3): :math:`\Delta r = 0.05\,d` for :math:`\phi < 0.4` and
:math:`0.02\,d` for :math:`\phi \ge 0.4`, with :math:`d` the mean diameter.

Normalisation for a finite slab
    The packing is open at the floor and at the free surface, so only
    *central* spheres serve as references: those with centres in
    :math:`z_0 + r_{max} \le z_i \le z_0 + h - r_{max}`, whose shells up to
    :math:`r_{max}` stay inside the packing.  Neighbours are all spheres (minimum
    image in x, y).  With :math:`n_i(r)` the number of centres at distance
    :math:`[r, r+\Delta r)` from reference :math:`i` and :math:`N_{ref}` references,

    .. math::

        g(r) = \frac{1}{N_{ref}} \sum_{i \in ref} \frac{n_i(r)}{\rho\, \tfrac{4}{3}\pi\left[(r+\Delta r)^3 - r^3\right]},
        \qquad \rho = \frac{\phi_{slab}}{\langle \tfrac{4}{3}\pi r_k^3 \rangle},

    i.e. the ideal-gas count of the bulk number density, taken from the slab
    volume fraction (exact cap counting) so that it does not depend on where
    lattice planes fall relative to bin or slab edges.  The mean number of
    neighbours per reference in each bin (``counts``) is returned too; its sum
    over a shell is the shell's coordination number, independent of ρ.
    :math:`r_{max}` defaults to the smallest of 5 d, just under half the
    shorter horizontal period, and h/4.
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
            "n_reference": self.n_reference,
            "number_density": self.density,
            "bin_width": self.bin_width,
            "r_max": self.r_max,
            "diameter": self.diameter,
        }


def _default_r_max(frame: AtomFrame, diameter: float, h: float) -> float:
    horizontal = float(np.min(frame.box.lengths[:2]))
    return float(min(5.0 * diameter, 0.5 * horizontal * (1.0 - 1e-9), 0.25 * h))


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
        If no sphere is central enough to be a reference for this r_max.
    """
    if floor is None or h is None or phi is None:
        packing = analyse_packing(frame, floor=floor, h=h)
        floor, h, phi = packing.floor, packing.h, packing.phi_slab
    diameter = 2.0 * float(np.mean(frame.radii))
    bin_width = seed_bin_width(phi, diameter) if bin_width is None else float(bin_width)
    r_max = _default_r_max(frame, diameter, h) if r_max is None else float(r_max)
    n_bins = max(int(np.floor(r_max / bin_width + 1e-9)), 1)
    edges = np.arange(n_bins + 1) * bin_width
    z = frame.positions[:, 2]
    reference = np.flatnonzero((z >= floor + edges[-1]) & (z <= floor + h - edges[-1]))
    if reference.size == 0:
        raise ValueError(
            f"{frame.source}: no sphere lies at least r_max = {edges[-1]:g} from floor and top "
            f"(h = {h:g}); choose a smaller r_max"
        )
    counts = neighbour_counts(frame, reference, edges) / reference.size
    density = phi / float(np.mean(4.0 / 3.0 * np.pi * frame.radii**3))
    shell = 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
    g = counts / (density * shell)
    return RDFResult(
        r=0.5 * (edges[1:] + edges[:-1]),
        edges=edges,
        g=g,
        counts=counts,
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
