r"""Is the packing a floor deposit that the slab of :mod:`adpack.analysis.packing` can measure?

The seed's volume fraction (§3.1) is the solid volume in the slab :math:`z_0 + [0.3h, 0.8h]` over the area
:math:`L_x L_y` of the periodic plane: a bulk value, away from the floor and the free surface, of a deposit
that rests on a floor and fills that plane. For other packings the same arithmetic still gives a number, and
it is wrong without a sign. This module measures three things and turns each one that fails into a warning
(``analysis.json`` ``warnings``, and the line ``adpack analyze`` prints):

Slab thickness
    :math:`0.5h / \bar d` in mean diameters. Below :data:`MIN_SLAB_DIAMETERS` the slab holds less than two
    layers of spheres and φ depends on where one layer's centres fall. Measured with the deposition deck
    (L = 20 r_p, Ad = 48, seed 58213): N = 60 gives h = 3.9 r_p (slab 1.0 d) and φ = 0.14, N = 150
    h = 8.1 r_p (2.0 d) and φ = 0.18, N = 300 h = 15 r_p and φ = 0.19, against 0.175 ± 0.004 at N = 1000
    (docs/accuracy_cost.md); the issue's N = 60 run of another seed gave 0.066.
Floor
    The spheres whose bottom lies within :data:`FLOOR_TOLERANCE` mean radii of the lowest bottom
    :math:`z_0` rest on the floor. On a floor their disks cover 20–26 % of the plane in the deck's deposits
    (Ad = 1 and 48); below :data:`MIN_FLOOR_AREA_FRACTION` the lowest point is not a floor (a cluster, a
    heap whose base is not a plane, a packing cut out of a larger one) and the slab is not measured from one.
Plane coverage
    The plane is cut into columns of :data:`COLUMN_DIAMETERS` mean diameters (at least one); a column is
    filled when a sphere centre in the slab lies in it. A floor deposit fills every column (a hole is rare:
    such a column holds about five centres at φ = 0.15 and a slab of two diameters); below
    :data:`MIN_COLUMN_COVERAGE` the packing fills only part of the area φ is divided by (a drum: 44 % of
    the columns of examples/pour.drum, φ_slab 0.13; a heap under a funnel).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from ..readers.atoms import AtomFrame
from .packing import PackingResult

#: the slab 0.3h - 0.8h must be at least this many mean diameters thick
MIN_SLAB_DIAMETERS = 2.0
#: a sphere rests on the floor when its bottom is within this many mean radii of the lowest bottom
FLOOR_TOLERANCE = 0.05
#: the disks of the spheres on the floor must cover at least this fraction of the plane
MIN_FLOOR_AREA_FRACTION = 0.05
#: side of the plane's columns in mean diameters
COLUMN_DIAMETERS = 3.0
#: at least this fraction of the columns must hold a sphere centre in the slab
MIN_COLUMN_COVERAGE = 0.75


@dataclass
class DepositCheck:
    """The three measures of the module docstring and the warnings they give.

    Attributes
    ----------
    slab_diameters : float
        Slab thickness 0.5 h over the mean diameter.
    n_on_floor : int
        Spheres whose bottom lies within :data:`FLOOR_TOLERANCE` mean radii of the floor.
    floor_area_fraction : float
        Their disks' total area over the plane's area Lx Ly.
    column_coverage : float
        Fraction of the plane's columns holding a sphere centre in the slab.
    columns : list of int
        The number of columns in x and y.
    warnings : list of str
        One sentence per failed measure, with its value and the bound.
    """

    slab_diameters: float
    n_on_floor: int
    floor_area_fraction: float
    column_coverage: float
    columns: list[int]
    warnings: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        """The measures (``analysis.json`` ``deposit_check``; the warnings go to ``warnings``)."""
        measures = asdict(self)
        del measures["warnings"]
        return measures


def check_deposit(frame: AtomFrame, packing: PackingResult) -> DepositCheck:
    """Measure whether ``frame`` is a floor deposit whose slab ``packing`` is a bulk measurement.

    Parameters
    ----------
    frame : AtomFrame
        The packing.
    packing : PackingResult
        Its floor, height and slab (:func:`adpack.analysis.packing.analyse_packing`).

    Returns
    -------
    DepositCheck
        The measures and their warnings (none for a deposit of the deposition deck at N >= 150).
    """
    radius = float(np.mean(frame.radii))
    diameter = 2.0 * radius
    area = float(frame.box.lengths[0] * frame.box.lengths[1])
    slab_diameters = (packing.slab_upper - packing.slab_lower) / diameter

    bottoms = frame.positions[:, 2] - frame.radii - packing.floor
    on_floor = bottoms <= FLOOR_TOLERANCE * radius
    floor_area_fraction = float(np.sum(np.pi * frame.radii[on_floor] ** 2) / area)

    # (+1e-9: a side of exactly k columns gives k, whatever the last bit of the division)
    columns = np.maximum(1, np.floor(frame.box.lengths[:2] / (COLUMN_DIAMETERS * diameter) + 1e-9).astype(int))
    z = frame.positions[:, 2]
    in_slab = (z >= packing.slab_lower) & (z <= packing.slab_upper)
    fractions = (frame.positions[in_slab, :2] - frame.box.lo[:2]) / frame.box.lengths[:2]
    cells = np.clip(np.floor(fractions * columns).astype(int), 0, columns - 1)
    filled = np.zeros(columns, dtype=bool)
    filled[cells[:, 0], cells[:, 1]] = True
    column_coverage = float(filled.mean())

    check = DepositCheck(
        slab_diameters=float(slab_diameters),
        n_on_floor=int(on_floor.sum()),
        floor_area_fraction=floor_area_fraction,
        column_coverage=column_coverage,
        columns=[int(n) for n in columns],
    )
    if slab_diameters < MIN_SLAB_DIAMETERS:
        check.warnings.append(
            f"deposit too thin for the slab: h = {packing.h / diameter:.3g} mean diameters, so the slab 0.3h-0.8h "
            f"is {slab_diameters:.3g} diameters thick (fewer than {MIN_SLAB_DIAMETERS:g}): phi_slab and the slab's "
            "Z describe one or two layers, not the bulk (deposit more spheres)"
        )
    if floor_area_fraction < MIN_FLOOR_AREA_FRACTION:
        check.warnings.append(
            f"no floor under the packing: {check.n_on_floor} spheres rest on its lowest plane z = {packing.floor:.6g}, "
            f"their disks cover {100 * floor_area_fraction:.3g} % of the plane (a floor deposit: 20-26 %; bound "
            f"{100 * MIN_FLOOR_AREA_FRACTION:g} %): h and the slab are not measured from a floor"
        )
    if column_coverage < MIN_COLUMN_COVERAGE:
        check.warnings.append(
            f"the packing does not fill the plane: {100 * column_coverage:.3g} % of its {columns[0]} x {columns[1]} "
            f"columns hold a sphere in the slab (bound {100 * MIN_COLUMN_COVERAGE:g} %), but phi_slab divides by the "
            "whole area Lx Ly: it is not a floor deposit's volume fraction"
        )
    return check
