r"""Coordination numbers: geometric and force-network, their distribution and a normal fit.

Geometric coordination number (seed §3.2)
    Two spheres touch when their centres are closer than the sum of their radii,

    .. math::  Z_i = \#\{\, j \ne i : |\mathbf{x}_j - \mathbf{x}_i| < (r_i + r_j)(1 + \epsilon) \,\},

    with the minimum image in the periodic x, y and :math:`\epsilon = 0` by
    default (the seed's definition; a necked contact, :math:`\delta < 0`, is not
    counted).  Sphere–wall contacts are not counted.

Force-network coordination number
    From the ``dump local`` of ``compute pair/local``: every pair whose contact
    state is 1 (compressed) or 2 (necked) is a bond of the network, so necks
    count; :math:`Z_i` is the number of bonds of atom i.

Distribution and normal fit (seed Table III)
    Z is averaged over the spheres whose centres lie in the slab
    :math:`z_0 + 0.3h \le z \le z_0 + 0.8h` (the bulk, as for φ; the all-sphere
    mean is reported too).  :math:`P(Z)` is the fraction of those spheres with
    :math:`Z` contacts; the seed fits a normal distribution to it, here by least
    squares of

    .. math::  P(Z) \approx \frac{1}{\sqrt{2\pi\sigma^2}} \exp\!\left[-\frac{(Z-\mu)^2}{2\sigma^2}\right]

    at the integers, which gives the seed's "fit of Z" (μ) and "variance"
    (σ²); a distribution with fewer than three occupied values (a lattice) falls
    back to the sample mean and variance.  Rattlers (Z = 0) and chain ends
    (Z = 1) are counted.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.optimize import curve_fit

from ..readers.atoms import AtomFrame
from ..readers.contacts import ContactFrame
from .neighbours import self_pairs_within


def geometric_contacts(frame: AtomFrame, tolerance: float = 0.0) -> np.ndarray:
    """Index pairs (i < j, rows of the frame) whose spheres overlap: distance < (r_i + r_j)(1 + tolerance)."""
    if frame.n_atoms < 2:
        return np.empty((0, 2), dtype=np.int64)
    cutoff = 2.0 * float(frame.radii.max()) * (1.0 + tolerance)
    pairs, distances = self_pairs_within(frame.positions, cutoff, frame.box)
    touching = distances < (frame.radii[pairs[:, 0]] + frame.radii[pairs[:, 1]]) * (1.0 + tolerance)
    return pairs[touching]


def geometric_coordination(frame: AtomFrame, tolerance: float = 0.0) -> np.ndarray:
    """Geometric coordination number of every atom of the frame (same order as the frame)."""
    pairs = geometric_contacts(frame, tolerance)
    return np.bincount(pairs.ravel(), minlength=frame.n_atoms).astype(np.int64)


def network_coordination(frame: AtomFrame, contacts: ContactFrame) -> np.ndarray:
    """Force-network coordination number of every atom (frame order) from a contact dump frame.

    Pairs with state 1 or 2 are bonds (:meth:`ContactFrame.alive`); a pair listed
    twice is counted once.

    Raises
    ------
    ValueError
        If a contact names an atom id that is not in the atoms frame.
    """
    alive = contacts.alive()
    first = np.minimum(contacts.id_i[alive], contacts.id_j[alive])
    second = np.maximum(contacts.id_i[alive], contacts.id_j[alive])
    bonds = np.unique(np.column_stack([first, second]), axis=0) if first.size else np.empty((0, 2), dtype=np.int64)
    order = np.argsort(frame.ids)
    sorted_ids = frame.ids[order]
    position = np.searchsorted(sorted_ids, bonds.ravel())
    position = np.clip(position, 0, max(sorted_ids.size - 1, 0))
    if bonds.size and (sorted_ids.size == 0 or np.any(sorted_ids[position] != bonds.ravel())):
        missing = bonds.ravel()[sorted_ids[position] != bonds.ravel()][0]
        raise ValueError(
            f"{contacts.source}: contact with atom id {missing} that is not in {frame.source} "
            f"(timestep {contacts.timestep} vs {frame.timestep}: do the dumps belong together?)"
        )
    return np.bincount(order[position], minlength=frame.n_atoms).astype(np.int64)


def _normal_pdf(z: np.ndarray, mean: float, variance: float) -> np.ndarray:
    return np.exp(-((z - mean) ** 2) / (2.0 * variance)) / np.sqrt(2.0 * np.pi * variance)


@dataclass
class CoordinationStatistics:
    """Distribution of Z over a set of spheres and its normal fit."""

    n_spheres: int
    mean: float
    variance: float
    values: list[int]
    counts: list[int]
    fractions: list[float]
    fit_mean: float
    fit_variance: float
    fit_mean_error: float | None
    fit_variance_error: float | None
    fit_method: str
    rattlers: int
    chain_ends: int
    rattler_fraction: float
    chain_end_fraction: float
    mean_all: float = float("nan")
    extra: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return asdict(self)


#: termination tolerance of the least-squares normal fit (scipy's trf: xtol, ftol and gtol). The fitted mean and
#: variance are determined to about ten times this, relative (tests/python/test_analysis_json_golden.py)
NORMAL_FIT_TOLERANCE = 1e-12


def fit_normal_distribution(z_values: np.ndarray) -> tuple[float, float, float | None, float | None, str]:
    """Least-squares normal fit of P(Z) at the integers: (mean, variance, their errors, method).

    With fewer than three occupied Z values the sample mean and variance are
    returned (method ``"moments"``), errors None.
    """
    z_values = np.asarray(z_values, dtype=np.int64)
    if z_values.size == 0:
        raise ValueError("no coordination numbers to fit")
    values, counts = np.unique(z_values, return_counts=True)
    mean, variance = float(z_values.mean()), float(z_values.var())
    if values.size < 3 or variance == 0.0:
        return mean, variance, None, None, "moments"
    support = np.arange(values.min() - 1, values.max() + 2)
    fractions = np.zeros(support.size)
    fractions[np.searchsorted(support, values)] = counts / z_values.size
    try:
        popt, pcov = curve_fit(
            _normal_pdf,
            support.astype(float),
            fractions,
            p0=(mean, variance),
            bounds=([support.min(), 1e-3], [support.max(), 100.0]),
            xtol=NORMAL_FIT_TOLERANCE,
            ftol=NORMAL_FIT_TOLERANCE,
            gtol=NORMAL_FIT_TOLERANCE,
        )
    except (RuntimeError, ValueError):
        return mean, variance, None, None, "moments"
    errors = np.sqrt(np.diag(pcov))
    return float(popt[0]), float(popt[1]), float(errors[0]), float(errors[1]), "least_squares_pdf"


def coordination_statistics(z_per_sphere: np.ndarray, selection: np.ndarray | None = None) -> CoordinationStatistics:
    """Histogram, mean, normal fit, rattlers and chain ends of Z over the selected spheres.

    Parameters
    ----------
    z_per_sphere : ndarray of int
    selection : boolean ndarray, optional
        Spheres to include (e.g. centres in the slab); default all.
    """
    z_all = np.asarray(z_per_sphere, dtype=np.int64)
    z = z_all if selection is None else z_all[selection]
    if z.size == 0:
        raise ValueError("no spheres selected for the coordination statistics")
    values = np.arange(0, int(z.max()) + 1)
    counts = np.bincount(z, minlength=values.size)
    fit_mean, fit_variance, fit_mean_error, fit_variance_error, method = fit_normal_distribution(z)
    return CoordinationStatistics(
        n_spheres=int(z.size),
        mean=float(z.mean()),
        variance=float(z.var()),
        values=values.tolist(),
        counts=counts.tolist(),
        fractions=(counts / z.size).tolist(),
        fit_mean=fit_mean,
        fit_variance=fit_variance,
        fit_mean_error=fit_mean_error,
        fit_variance_error=fit_variance_error,
        fit_method=method,
        rattlers=int(np.sum(z == 0)),
        chain_ends=int(np.sum(z == 1)),
        rattler_fraction=float(np.mean(z == 0)),
        chain_end_fraction=float(np.mean(z == 1)),
        mean_all=float(z_all.mean()),
    )


def slab_selection(frame: AtomFrame, z_lower: float, z_upper: float) -> np.ndarray:
    """Spheres whose centres lie in z_lower <= z <= z_upper."""
    z = frame.positions[:, 2]
    return (z >= z_lower) & (z <= z_upper)
