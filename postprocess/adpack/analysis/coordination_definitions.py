r"""The coordination number under each reading of the seed's definition, side by side (seed §3.2, Table III).

The seed defines Z as "the number of neighbours touching a given particle", counted by "judging whether the
distance of the centers of two particles is smaller than the sum of their radius" (§3.2). It does not say over
which spheres the mean of Table III is taken, whether the deposition plane is a neighbour, or whether a
numerical tolerance enters the test. Each choice is computed here on the same packing, so that what it does can
be measured rather than argued.

Definitions (the keys of ``Z_definitions`` in ``analysis.json``; ε is the relative geometric tolerance):

``geometric_slab``
    :math:`Z_i = \#\{j \ne i : |\mathbf{x}_j - \mathbf{x}_i| < (r_i + r_j)(1 + \epsilon)\}` (minimum image in
    x, y), averaged over the spheres whose centres lie in the φ slab :math:`z_0 + 0.3h \le z \le z_0 + 0.8h`.
    With the analysis' ε (default 0) this is ``Z_geometric_mean``, adpack's default.
``geometric_all``
    The same Z averaged over every sphere of the packing.
``geometric_all_but_floor_spheres``
    Averaged over every sphere except those touching the floor (below).
``geometric_all_floor_as_neighbour``
    Over every sphere, with the floor counted as one more neighbour of each sphere touching it. (Over the slab
    this changes nothing unless a slab centre touches the floor, i.e. unless the packing is under about 3 d
    high.)
``geometric_slab_tol1e-3``, ``geometric_slab_tol1e-2``
    ``geometric_slab`` with ε = 10⁻³ and 10⁻²: pairs whose gap is below 0.1 % or 1 % of r_i + r_j count too
    (a necked JKR contact has a small negative overlap, down to −δ_C).
``network_slab``, ``network_all`` (with a contact dump)
    The force-network Z (pairs with contact state 1 or 2, necks included) over the slab, and over all spheres.

A sphere touches the floor when its centre is closer to the floor plane than its radius,
:math:`z_i - z_w < r_i (1 + \epsilon)`. The floor plane :math:`z_w` is the lower z bound of the box when that
boundary is fixed (LAMMPS flag ``f``: the adpack deposition deck puts its wall at the box bottom, z = 0);
for a shrink-wrapped bottom no plane is known and the floor definitions are not computed.

Each definition gives the mean, the standard error of the mean over its n spheres (sample standard deviation,
ddof = 1, over √n; the spheres of one packing are correlated, so the error to quote for a packing observable
is the one over seeds), n, the sample variance, and the least-squares normal fit of P(Z) with its mean and
variance (:func:`adpack.analysis.coordination.fit_normal_distribution`, the seed's "Fit of Z" and "Variance";
``fit_sigma`` is √variance, in case the seed's column is the standard deviation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..readers.atoms import AtomFrame
from ..readers.lammps_text import Box
from .coordination import fit_normal_distribution, geometric_coordination

#: the extra relative geometric tolerances of the issue: 0.1 % and 1 % of r_i + r_j
EXTRA_TOLERANCES: tuple[float, ...] = (1e-3, 1e-2)


def floor_plane(box: Box) -> float | None:
    """z of the floor plane: the box's lower z bound when that boundary is fixed (``f``), else None."""
    return float(box.lo[2]) if box.boundary[2][:1] == "f" else None


def touching_floor(frame: AtomFrame, plane: float, tolerance: float = 0.0) -> np.ndarray:
    """Spheres whose centre is closer to the plane z = ``plane`` than r_i (1 + tolerance)."""
    return (frame.positions[:, 2] - plane) < frame.radii * (1.0 + tolerance)


def _tolerance_name(tolerance: float) -> str:
    exponent = math.log10(tolerance)
    return f"tol1e{int(round(exponent))}" if math.isclose(exponent, round(exponent)) else f"tol{tolerance:g}"


@dataclass(frozen=True)
class ZDefinition:
    """Z averaged over one selection of spheres under one contact rule, with its normal fit."""

    name: str
    definition: str
    n: int
    mean: float
    sem: float
    variance: float
    fit_mean: float
    fit_variance: float
    fit_method: str

    def as_dict(self) -> dict:
        """The entry of ``Z_definitions``; ``fit_sigma`` = √fit_variance."""
        return {
            "definition": self.definition,
            "n": self.n,
            "mean": self.mean,
            "sem": self.sem,
            "variance": self.variance,
            "fit_mean": self.fit_mean,
            "fit_variance": self.fit_variance,
            "fit_sigma": math.sqrt(self.fit_variance) if self.fit_variance >= 0 else math.nan,
            "fit_method": self.fit_method,
        }


def describe(name: str, definition: str, z: np.ndarray) -> ZDefinition:
    """Mean, standard error over the spheres, variance and normal fit of the per-sphere values ``z``.

    Raises
    ------
    ValueError
        If ``z`` is empty.
    """
    z = np.asarray(z, dtype=np.int64)
    if z.size == 0:
        raise ValueError(f"Z definition {name}: no spheres selected")
    fit_mean, fit_variance, _, _, method = fit_normal_distribution(z)
    sem = float(np.std(z, ddof=1) / math.sqrt(z.size)) if z.size > 1 else math.nan
    return ZDefinition(
        name, definition, int(z.size), float(z.mean()), sem, float(z.var()), fit_mean, fit_variance, method
    )


@dataclass
class ZDefinitions:
    """Every definition of :mod:`this module <adpack.analysis.coordination_definitions>` for one packing."""

    entries: dict[str, ZDefinition]
    floor_plane: float | None
    n_floor_spheres: int | None
    notes: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        """The ``Z_definitions`` section of ``analysis.json``."""
        return {
            "floor_plane": self.floor_plane,
            "n_floor_spheres": self.n_floor_spheres,
            "notes": list(self.notes),
            **{name: entry.as_dict() for name, entry in self.entries.items()},
        }


def z_definitions(
    frame: AtomFrame,
    in_slab: np.ndarray,
    z_geometric: np.ndarray,
    z_network: np.ndarray | None = None,
    tolerance: float = 0.0,
    extra_tolerances: tuple[float, ...] = EXTRA_TOLERANCES,
) -> ZDefinitions:
    """Z of one packing under every definition of the module docstring.

    Parameters
    ----------
    frame : AtomFrame
        The packing.
    in_slab : boolean ndarray
        Spheres whose centres lie in the φ slab.
    z_geometric : ndarray of int
        Geometric Z of every sphere with the relative tolerance ``tolerance``.
    z_network : ndarray of int, optional
        Force-network Z of every sphere (from a contact dump).
    tolerance : float
        The analysis' own relative geometric tolerance ε (that of ``z_geometric``).
    extra_tolerances : tuple of float
        The tolerances of the ``geometric_slab_tol...`` entries.
    """
    rule = f"centre distance < (r_i + r_j)(1 + {tolerance:g})"
    entries = {
        "geometric_slab": describe(
            "geometric_slab",
            f"geometric, {rule}; over the centres in the phi slab (Z_geometric_mean)",
            z_geometric[in_slab],
        ),
        "geometric_all": describe("geometric_all", f"geometric, {rule}; over every sphere", z_geometric),
    }
    plane = floor_plane(frame.box)
    notes = []
    n_floor = None
    if plane is None:
        notes.append(
            f"z boundary {frame.box.boundary[2]!r} is not fixed: no floor plane, "
            "so the floor definitions are not computed"
        )
    else:
        on_floor = touching_floor(frame, plane, tolerance)
        n_floor = int(on_floor.sum())
        floor_rule = f"a sphere touches the floor when z - z_floor < r (1 + {tolerance:g}), z_floor = {plane:g}"
        if (~on_floor).any():
            entries["geometric_all_but_floor_spheres"] = describe(
                "geometric_all_but_floor_spheres",
                f"geometric, {rule}; over every sphere not touching the floor ({floor_rule})",
                z_geometric[~on_floor],
            )
        entries["geometric_all_floor_as_neighbour"] = describe(
            "geometric_all_floor_as_neighbour",
            f"geometric, {rule}, plus 1 for a sphere touching the floor ({floor_rule}); over every sphere",
            z_geometric + on_floor.astype(np.int64),
        )
    for extra in extra_tolerances:
        name = f"geometric_slab_{_tolerance_name(extra)}"
        z_extra = geometric_coordination(frame, extra)
        entries[name] = describe(
            name,
            f"geometric, centre distance < (r_i + r_j)(1 + {extra:g}); over the centres in the phi slab",
            z_extra[in_slab],
        )
    if z_network is not None:
        network_rule = "force network, contacts with state 1 (compressed) or 2 (necked)"
        entries["network_slab"] = describe(
            "network_slab", f"{network_rule}; over the centres in the phi slab (Z_network_mean)", z_network[in_slab]
        )
        entries["network_all"] = describe("network_all", f"{network_rule}; over every sphere", z_network)
    return ZDefinitions(entries, plane, n_floor, notes)
