r"""Radial distribution function g(r) of a deposited slab (periodic x, y, open z).

Bin width (seed §3.3): :math:`\Delta r = 0.05\,d` for :math:`\phi < 0.4` and
:math:`0.02\,d` for :math:`\phi \ge 0.4`, with :math:`d` the mean diameter.

Normalisation for a finite slab
    The packing is open at the floor and at the free surface and its density
    falls off towards the rough top, so g(r) is measured against the ideal gas
    with the *same vertical profile*: the spheres keep their heights and are
    scattered uniformly in the periodic x, y.  Reference spheres are those
    with centres in the φ slab :math:`z_0 + 0.3h \le z_i \le z_0 + 0.8h` (the
    bulk); neighbours are all spheres (minimum image in x, y).  A sphere k at
    height difference :math:`u = |z_k - z_i|` lies at distance
    :math:`[r_m, r_{m+1})` from i when its horizontal offset falls in an
    annulus, so its ideal-gas probability is exactly

    .. math::

        p_{ik}(m) = \frac{\pi}{L_x L_y}\left[(r_{m+1}^2 - u^2)^+ - (r_m^2 - u^2)^+\right],
        \qquad
        g(r_m) = \frac{\sum_{i \in ref} n_i(m)}{\sum_{i \in ref} \sum_{k \ne i} p_{ik}(m)} ,

    with :math:`n_i(m)` the observed number of centres in the shell.  The
    double sum only needs the distribution of height differences between
    references and all spheres, computed as a cross-correlation of the two
    height histograms (bins of Δr/50).  In a homogeneous bulk the denominator
    is :math:`N_{ref}\,\rho\,\tfrac{4}{3}\pi(r_{m+1}^3 - r_m^3)`; for a thin or
    rough packing the shells that leave the packing are accounted for, so
    :math:`g \to 1` at large r.  The mean number of neighbours per reference in
    each bin (``counts``) is returned too; its sum over a shell is the shell's
    coordination number.  ``shell_inside`` is the ratio of the ideal count to
    the bulk one :math:`\rho\,4\pi r^2\Delta r` with :math:`\rho = \phi_{slab}/\langle
    \tfrac{4}{3}\pi r_k^3\rangle`, a measure of how much of the shells the
    packing fills.  :math:`r_{max}` defaults to the smaller of 5 d and just
    under half the shorter horizontal period.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import fftconvolve

from ..readers.atoms import AtomFrame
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
    ideal: np.ndarray  # ideal-gas neighbours per reference sphere in each bin (same height profile)
    shell_inside: np.ndarray  # ideal count over the bulk count rho 4 pi r^2 dr (1 inside a homogeneous bulk)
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
            "ideal_counts_per_sphere": self.ideal.tolist(),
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


def ideal_counts(z_reference: np.ndarray, z_all: np.ndarray, edges: np.ndarray, area: float) -> np.ndarray:
    """Ideal-gas neighbour counts per bin, summed over references, for spheres at the given heights.

    Every sphere keeps its height and is placed uniformly over the periodic
    area; self pairs are excluded (module docstring).
    """
    resolution = (edges[1] - edges[0]) / 50.0
    r_max = float(edges[-1])
    low = min(z_reference.min(), z_all.min()) - r_max - resolution
    n_bins = int(np.ceil((max(z_reference.max(), z_all.max()) + r_max + resolution - low) / resolution)) + 1
    grid = low + resolution * np.arange(n_bins + 1)
    reference_hist, _ = np.histogram(z_reference, bins=grid)
    all_hist, _ = np.histogram(z_all, bins=grid)
    lag_max = int(np.ceil(r_max / resolution)) + 1
    # pairs(j) = number of (reference, sphere) pairs whose heights differ by j bins
    correlation = fftconvolve(all_hist.astype(float), reference_hist[::-1].astype(float))
    centre = reference_hist.size - 1
    pairs = np.clip(np.rint(correlation[centre - lag_max : centre + lag_max + 1]), 0, None)
    pairs[lag_max] -= z_reference.size  # a reference is not its own neighbour
    height_difference = np.abs(np.arange(-lag_max, lag_max + 1)) * resolution
    u2 = height_difference[:, None] ** 2
    annulus = np.clip(edges[None, 1:] ** 2 - u2, 0, None) - np.clip(edges[None, :-1] ** 2 - u2, 0, None)
    return np.pi / area * (pairs @ annulus)


def neighbour_counts(frame: AtomFrame, reference: np.ndarray, edges: np.ndarray) -> np.ndarray:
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
        raise ValueError(
            f"{frame.source}: no sphere centre lies in the slab {floor + 0.3 * h:g} .. {floor + 0.8 * h:g}"
        )
    observed = neighbour_counts(frame, reference, edges)
    area = float(frame.box.lengths[0] * frame.box.lengths[1])
    ideal = ideal_counts(z[reference], z, edges, area)
    density = phi / float(np.mean(4.0 / 3.0 * np.pi * frame.radii**3))
    shell = 4.0 / 3.0 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
    middle = 0.5 * (edges[1:] + edges[:-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(ideal > 0, observed / ideal, np.nan)
    counts = observed / reference.size
    inside = ideal / (reference.size * density * shell)
    return RDFResult(
        r=middle,
        edges=edges,
        g=g,
        counts=counts,
        ideal=ideal / reference.size,
        shell_inside=inside,
        n_reference=int(reference.size),
        density=float(density),
        bin_width=bin_width,
        r_max=float(edges[-1]),
        diameter=diameter,
    )
