r"""Neighbour search in a box periodic in x and y and open in z.

A deposited packing lives on a floor in a box that LAMMPS calls ``pp pp fm``:
periodic in the two horizontal directions, open (fixed or shrink-wrapped)
vertically.  Pairs are found with ``MDAnalysis.lib.distances``
(``capped_distance`` / ``self_capped_distance``, grid search with the minimum
image convention) or with scipy's periodic ``cKDTree``; both need a fully
periodic box, so an open direction is made safe by giving it a period larger
than the packing plus twice the cutoff, and no pair is ever connected through
it.  Measured on 10 700 spheres (2 cores): MDAnalysis finds the contact pairs
(cutoff d) in 0.02 s against 0.08 s for the tree, but the g(r) pairs of 4 300
references within 5 d (1.5 million pairs) take 10.7 s against 0.5 s; so the
default backend is MDAnalysis for self pairs (contacts) and the tree for
reference–configuration pairs (g(r)).  Coordinates are scaled to order one
before the search and every distance is recomputed in float64 afterwards:

.. math::

    \Delta\mathbf{x}_{ij} = \mathbf{x}_j - \mathbf{x}_i,\qquad
    \Delta x_{ij,k} \leftarrow \Delta x_{ij,k} - L_k\,\mathrm{round}(\Delta x_{ij,k}/L_k)
    \quad (k \text{ periodic}),

so the result does not depend on MDAnalysis' internal precision.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from MDAnalysis.lib.distances import capped_distance, self_capped_distance
from scipy.spatial import cKDTree

from ..readers.lammps_text import Box

Backend = Literal["mdanalysis", "scipy"]


def _search_frame(points: list[np.ndarray], box: Box, cutoff: float, periodic: np.ndarray):
    """Shift and scale coordinates into an MDAnalysis box of order one."""
    lengths = box.lengths.astype(float).copy()
    stacked = np.concatenate(points)
    scale = cutoff
    lower = np.where(periodic, box.lo, stacked.min(axis=0) if stacked.size else 0.0)
    search_lengths = np.where(periodic, lengths, (np.ptp(stacked, axis=0) if stacked.size else 0.0) + 2.0 * cutoff)
    scaled = []
    for p in points:
        shifted = p - lower
        shifted = np.where(periodic, np.mod(shifted, lengths), shifted)
        shifted = np.where(periodic & (shifted >= lengths), 0.0, shifted)  # mod can round up to L itself
        scaled.append(shifted / scale)
    # an open dimension gets a period longer than the packing plus two cutoffs: no pair wraps through it
    dimensions = np.r_[np.where(periodic, lengths / scale, search_lengths / scale + 1.0), 90.0, 90.0, 90.0]
    return scaled, dimensions


def _check(box: Box, periodic: np.ndarray, cutoff: float) -> None:
    if not cutoff > 0:
        raise ValueError(f"neighbour cutoff must be positive, got {cutoff}")
    too_long = periodic & (cutoff >= 0.5 * box.lengths)
    if np.any(too_long):
        k = int(np.argmax(too_long))
        raise ValueError(
            f"neighbour cutoff {cutoff:g} is not below half the periodic box length {box.lengths[k]:g} "
            f"in {'xyz'[k]}: the minimum image would be ambiguous"
        )


def minimum_image(displacements: np.ndarray, box: Box, periodic: np.ndarray) -> np.ndarray:
    """Apply the minimum image convention along the periodic dimensions."""
    lengths = box.lengths
    out = displacements.copy()
    for k in np.flatnonzero(periodic):
        out[:, k] -= lengths[k] * np.round(out[:, k] / lengths[k])
    return out


def periodic_flags(box: Box, periodic: tuple[bool, bool, bool] | None) -> np.ndarray:
    """Periodicity per dimension: given explicitly, or x, y periodic where the dump says ``pp``, z open."""
    if periodic is not None:
        return np.asarray(periodic, dtype=bool)
    return box.periodic


def self_pairs_within(
    positions: np.ndarray,
    cutoff: float,
    box: Box,
    periodic: tuple[bool, bool, bool] | None = None,
    backend: Backend = "mdanalysis",
) -> tuple[np.ndarray, np.ndarray]:
    """All pairs i < j of ``positions`` closer than ``cutoff``.

    Parameters
    ----------
    positions : ndarray, shape (n, 3)
    cutoff : float
        Same length unit as the positions.
    box : Box
    periodic : tuple of bool, optional
        Periodicity per dimension; default from the box's boundary flags.
    backend : {"mdanalysis", "scipy"}
        Search implementation (same pairs; see the module docstring for speed).

    Returns
    -------
    pairs : ndarray of int64, shape (m, 2)
    distances : ndarray, shape (m,), float64
    """
    flags = periodic_flags(box, periodic)
    _check(box, flags, cutoff)
    if positions.shape[0] < 2:
        return np.empty((0, 2), dtype=np.int64), np.empty(0)
    (scaled,), dimensions = _search_frame([positions], box, cutoff, flags)
    if backend == "mdanalysis":
        pairs = self_capped_distance(scaled, 1.0 + 1e-6, box=dimensions, return_distances=False)
    elif backend == "scipy":
        pairs = cKDTree(scaled, boxsize=dimensions[:3]).query_pairs(1.0 + 1e-6, output_type="ndarray")
    else:
        raise ValueError(f"neighbour search backend must be 'mdanalysis' or 'scipy', not {backend!r}")
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    separation = minimum_image(positions[pairs[:, 1]] - positions[pairs[:, 0]], box, flags)
    distances = np.sqrt(np.einsum("ij,ij->i", separation, separation))
    keep = distances < cutoff
    pairs = np.sort(pairs[keep], axis=1)
    return pairs, distances[keep]


def pairs_within(
    reference: np.ndarray,
    configuration: np.ndarray,
    cutoff: float,
    box: Box,
    periodic: tuple[bool, bool, bool] | None = None,
    backend: Backend = "scipy",
) -> tuple[np.ndarray, np.ndarray]:
    """Pairs (i in reference, j in configuration) closer than ``cutoff`` (self pairs included at distance 0).

    Same parameters as :func:`self_pairs_within`; the default backend is the tree.
    """
    flags = periodic_flags(box, periodic)
    _check(box, flags, cutoff)
    if reference.shape[0] == 0 or configuration.shape[0] == 0:
        return np.empty((0, 2), dtype=np.int64), np.empty(0)
    (ref_scaled, conf_scaled), dimensions = _search_frame([reference, configuration], box, cutoff, flags)
    if backend == "mdanalysis":
        pairs = capped_distance(ref_scaled, conf_scaled, 1.0 + 1e-6, box=dimensions, return_distances=False)
    elif backend == "scipy":
        reference_tree = cKDTree(ref_scaled, boxsize=dimensions[:3])
        configuration_tree = cKDTree(conf_scaled, boxsize=dimensions[:3])
        found = reference_tree.sparse_distance_matrix(configuration_tree, 1.0 + 1e-6, output_type="ndarray")
        pairs = np.column_stack([found["i"], found["j"]])
    else:
        raise ValueError(f"neighbour search backend must be 'mdanalysis' or 'scipy', not {backend!r}")
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    separation = minimum_image(configuration[pairs[:, 1]] - reference[pairs[:, 0]], box, flags)
    distances = np.sqrt(np.einsum("ij,ij->i", separation, separation))
    keep = distances < cutoff
    return pairs[keep], distances[keep]
