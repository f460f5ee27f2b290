"""Bridges to MDAnalysis for frames with a fixed set of atoms.

MDAnalysis keeps coordinates in float32 and needs the same atoms in every
frame, so it is used where that serves (fixed-N trajectories, its analysis and
visualisation tools); adpack's own analyses work on the float64
:class:`~adpack.readers.atoms.AtomFrame` directly.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np

from .atoms import AtomFrame


def atoms_universe(frames: Sequence[AtomFrame]):
    """Build an ``MDAnalysis.Universe`` backed by a MemoryReader from fixed-N frames.

    Parameters
    ----------
    frames : sequence of AtomFrame
        All with the same atom ids (any order: each frame is sorted by id).

    Returns
    -------
    MDAnalysis.Universe
        With ``ids``, ``types`` (as strings), ``radii`` topology attributes,
        positions and box dimensions per frame (length units of the dump).

    Raises
    ------
    ValueError
        If ``frames`` is empty or the atom set changes between frames.
    """
    import MDAnalysis as mda
    from MDAnalysis.coordinates.memory import MemoryReader

    if not frames:
        raise ValueError("atoms_universe: no frames given")
    ordered = [frame.sorted_by_id() for frame in frames]
    reference = ordered[0].ids
    for frame in ordered[1:]:
        if frame.n_atoms != reference.shape[0] or not np.array_equal(frame.ids, reference):
            raise ValueError(
                f"atoms_universe: the atom set changes at timestep {frame.timestep} of {frame.source} "
                f"({frame.n_atoms} atoms, first frame {reference.shape[0]}); an MDAnalysis Universe needs fixed N"
            )
    universe = mda.Universe.empty(reference.shape[0], trajectory=False)
    universe.add_TopologyAttr("ids", reference)
    universe.add_TopologyAttr("types", [str(t) for t in ordered[0].types])
    universe.add_TopologyAttr("radii", ordered[0].radii)
    coordinates = np.stack([frame.positions - frame.box.lo for frame in ordered])
    dimensions = np.array([np.r_[frame.box.lengths, 90.0, 90.0, 90.0] for frame in ordered])
    universe.load_new(coordinates, format=MemoryReader, dimensions=dimensions, order="fac")
    return universe


def dump_universe(path: str | os.PathLike):
    """Open a fixed-N ``dump custom`` file with MDAnalysis' own LAMMPS DUMP reader.

    Positions are float32 there; the radius column is not read by that reader,
    so use :func:`atoms_universe` when radii are needed.
    """
    import MDAnalysis as mda

    return mda.Universe(str(path), format="LAMMPSDUMP", lammps_coordinate_convention="unscaled")
