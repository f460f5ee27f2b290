r"""Packings of unequal spheres: the radius distribution and the coordination number per size class.

For a packing whose radii differ (``adpack run deposition --size_dist lognormal|uniform``) the packing fraction
already counts each sphere's own volume (:mod:`adpack.analysis.packing`) and the geometric contact rule is
r_ij < r_i + r_j; what one number per packing hides is how Z depends on the size. The spheres are grouped by
radius: by the deck's discrete classes when there are at most :data:`MAX_CLASSES` distinct radii, else into
:data:`QUANTILE_CLASSES` classes of equal count. The mean radii reported are

.. math::  \bar r = \frac{1}{N}\sum r_i, \qquad r_{32} = \frac{\sum r_i^3}{\sum r_i^2}\ \text{(Sauter)},
           \qquad \sigma_g = \exp\,\mathrm{sd}(\ln r_i),

and the adhesion number, whose seed definition Ad = w/(2 ρ U0² R) has one R = r_p/2, is given both for the
run's r_p (the median of a lognormal, the mean of a uniform distribution: what ``adpack run --Ad`` sets) and
for the Sauter radius, which weighs the spheres by their surface as adhesion does.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from ..formulas import adhesion_number

#: at most this many distinct radii are taken as the deck's size classes
MAX_CLASSES = 64
#: otherwise the spheres are grouped into this many classes of equal count
QUANTILE_CLASSES = 5
#: radii within this relative distance of each other are one radius (dump round-off)
SAME_RADIUS = 1e-9


@dataclass
class SizeClass:
    """The spheres of one radius class: their radius range and mean, how many there are, their mean Z (over
    the centres in the slab, with its standard error; None where the slab holds none, or one)."""

    radius_mean: float
    radius_low: float
    radius_high: float
    n_spheres: int
    n_in_slab: int
    number_fraction: float
    Z_geometric_mean: float | None
    Z_geometric_error: float | None
    Z_network_mean: float | None = None
    Z_network_error: float | None = None


@dataclass
class SizeStatistics:
    """The radius distribution of a packing and Z per size class (None-valued Z for an empty slab class)."""

    polydisperse: bool
    n_spheres: int
    radius_mean: float
    radius_median: float
    radius_min: float
    radius_max: float
    sauter_radius: float
    geometric_sigma: float
    grouping: str
    classes: list[SizeClass]

    def as_dict(self) -> dict:
        return asdict(self)


def is_polydisperse(radii: np.ndarray) -> bool:
    """True if the radii differ by more than dump round-off."""
    radii = np.asarray(radii, dtype=float)
    return bool(radii.size and radii.max() > radii.min() * (1.0 + SAME_RADIUS))


def _classes(radii: np.ndarray) -> tuple[str, list[np.ndarray]]:
    """How the spheres are grouped, and a membership mask per class in increasing radius."""
    merged: list[float] = []
    for r in np.unique(radii):
        if not merged or r > merged[-1] * (1.0 + SAME_RADIUS):
            merged.append(float(r))
    if len(merged) <= MAX_CLASSES:
        return "discrete radii", [np.abs(radii - r) <= SAME_RADIUS * r for r in merged]
    edges = np.quantile(radii, np.linspace(0.0, 1.0, QUANTILE_CLASSES + 1))
    masks = [(radii >= lo) & (radii < hi) for lo, hi in zip(edges[:-2], edges[1:-1])]
    masks.append(radii >= edges[-2])
    return f"{QUANTILE_CLASSES} classes of equal count", masks


def _mean_and_error(values: np.ndarray) -> tuple[float | None, float | None]:
    if values.size == 0:
        return None, None
    error = float(np.std(values, ddof=1) / np.sqrt(values.size)) if values.size > 1 else None
    return float(np.mean(values)), error


def size_statistics(
    radii: np.ndarray, z_geometric: np.ndarray, in_slab: np.ndarray, z_network: np.ndarray | None = None
) -> SizeStatistics:
    """The radius distribution and the mean Z (over the slab's centres) of each size class.

    Parameters
    ----------
    radii, z_geometric, in_slab : ndarray
        Per sphere: its radius, its geometric coordination number and whether its centre is in the slab.
    z_network : ndarray, optional
        Per sphere: its number of live contacts (the contact dump's), if there is one.
    """
    radii = np.asarray(radii, dtype=float)
    if radii.size == 0:
        raise ValueError("size statistics: no spheres")
    grouping, masks = _classes(radii)
    classes = []
    for members in masks:
        chosen = members & in_slab
        z_geo, z_geo_error = _mean_and_error(z_geometric[chosen])
        size_class = SizeClass(
            radius_mean=float(np.mean(radii[members])),
            radius_low=float(radii[members].min()),
            radius_high=float(radii[members].max()),
            n_spheres=int(members.sum()),
            n_in_slab=int(chosen.sum()),
            number_fraction=float(members.mean()),
            Z_geometric_mean=z_geo,
            Z_geometric_error=z_geo_error,
        )
        if z_network is not None:
            size_class.Z_network_mean, size_class.Z_network_error = _mean_and_error(z_network[chosen])
        classes.append(size_class)
    log_r = np.log(radii)
    return SizeStatistics(
        polydisperse=is_polydisperse(radii),
        n_spheres=int(radii.size),
        radius_mean=float(np.mean(radii)),
        radius_median=float(np.median(radii)),
        radius_min=float(radii.min()),
        radius_max=float(radii.max()),
        sauter_radius=float(np.sum(radii**3) / np.sum(radii**2)),
        geometric_sigma=float(np.exp(np.std(log_r))),
        grouping=grouping,
        classes=classes,
    )


def sauter_adhesion_number(params: dict, sauter_radius: float) -> float | None:
    """Ad = w/(2 ρ U0² R) with R = r32/2 (the Sauter radius of the packing); None without w, rho, U0."""
    try:
        return adhesion_number(float(params["w"]), float(params["rho"]), float(params["U0"]), sauter_radius)
    except (KeyError, ValueError):
        return None
