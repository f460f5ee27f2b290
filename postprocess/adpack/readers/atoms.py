"""Reader for LAMMPS ``dump custom`` files of spheres (``atom_style sphere``).

Expected columns (any order, extra columns are kept by name)::

    id type x y z radius [vx vy vz] [c_coord ...]

Positions may be given as ``x y z`` (wrapped), ``xu yu zu`` (unwrapped) or
``xs ys zs`` (scaled by the box, converted here); the radius column may be
``radius`` or ``diameter`` (halved).  The number of atoms may change from frame
to frame, as it does while particles are injected during a deposition.
Everything is float64; ids and types are int64.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import IO

import numpy as np

from .lammps_text import Box, DumpFormatError, RawFrame, iter_raw_frames

_POSITION_SETS = (("x", "y", "z"), ("xu", "yu", "zu"), ("xs", "ys", "zs"), ("xsu", "ysu", "zsu"))


@dataclass
class AtomFrame:
    """One frame of a ``dump custom`` file.

    Attributes
    ----------
    timestep : int
    box : Box
    ids, types : ndarray of int64, shape (n,)
    positions : ndarray, shape (n, 3), float64
    radii : ndarray, shape (n,), float64
    velocities : ndarray, shape (n, 3) or None
    columns : dict of str to ndarray
        Every column of the dump by its header name (float64 views), including
        the extra ones such as a per-atom contact count ``c_...``.
    source : str
        File the frame came from (for messages).
    """

    timestep: int
    box: Box
    ids: np.ndarray
    types: np.ndarray
    positions: np.ndarray
    radii: np.ndarray
    velocities: np.ndarray | None = None
    columns: dict[str, np.ndarray] = field(default_factory=dict)
    source: str = "<frames>"

    @property
    def n_atoms(self) -> int:
        """Number of atoms in the frame."""
        return int(self.ids.shape[0])

    def sorted_by_id(self) -> AtomFrame:
        """Return a copy with the atoms ordered by id."""
        order = np.argsort(self.ids, kind="stable")
        return AtomFrame(
            timestep=self.timestep,
            box=self.box,
            ids=self.ids[order],
            types=self.types[order],
            positions=self.positions[order],
            radii=self.radii[order],
            velocities=None if self.velocities is None else self.velocities[order],
            columns={name: values[order] for name, values in self.columns.items()},
            source=self.source,
        )


def _atom_frame(raw: RawFrame, source: str) -> AtomFrame:
    index = {name: k for k, name in enumerate(raw.columns)}

    def need(name: str) -> np.ndarray:
        if name not in index:
            raise DumpFormatError(
                source, raw.first_line, f"the ATOMS header lacks column {name!r} (columns: {' '.join(raw.columns)})"
            )
        return raw.data[:, index[name]]

    if raw.box is None:
        raise DumpFormatError(source, raw.first_line, "frame has no 'ITEM: BOX BOUNDS'")
    position_names = next((names for names in _POSITION_SETS if all(n in index for n in names)), None)
    if position_names is None:
        raise DumpFormatError(
            source, raw.first_line, f"no position columns x y z (or xu/xs) in the ATOMS header: {' '.join(raw.columns)}"
        )
    positions = np.column_stack([need(n) for n in position_names])
    if position_names[0].startswith("xs"):
        positions = raw.box.lo + positions * raw.box.lengths
    if "radius" in index:
        radii = need("radius").copy()
    elif "diameter" in index:
        radii = 0.5 * need("diameter")
    else:
        raise DumpFormatError(
            source, raw.first_line, f"the ATOMS header lacks column 'radius' (or 'diameter'): {' '.join(raw.columns)}"
        )
    if np.any(radii <= 0):
        bad = int(np.argmax(radii <= 0))
        raise DumpFormatError(source, raw.first_line, f"non-positive radius {radii[bad]} for atom row {bad + 1}")
    n = raw.data.shape[0]
    ids = need("id").astype(np.int64) if "id" in index else np.arange(1, n + 1, dtype=np.int64)
    types = need("type").astype(np.int64) if "type" in index else np.ones(n, dtype=np.int64)
    velocities = (
        np.column_stack([need(n_) for n_ in ("vx", "vy", "vz")])
        if all(v in index for v in ("vx", "vy", "vz"))
        else None
    )
    columns = {name: raw.data[:, k] for k, name in enumerate(raw.columns)}
    return AtomFrame(
        timestep=raw.timestep,
        box=raw.box,
        ids=ids,
        types=types,
        positions=positions,
        radii=radii,
        velocities=velocities,
        columns=columns,
        source=source,
    )


def iter_atom_frames(path_or_handle: str | os.PathLike | IO[str]) -> Iterator[AtomFrame]:
    """Yield the frames of a ``dump custom`` file lazily, one at a time.

    Parameters
    ----------
    path_or_handle : path or open text file

    Yields
    ------
    AtomFrame

    Raises
    ------
    DumpFormatError
        Truncated or malformed file; the message names the file and line.
    """
    source = (
        str(path_or_handle)
        if isinstance(path_or_handle, (str, os.PathLike))
        else getattr(path_or_handle, "name", "<dump>")
    )
    for raw in iter_raw_frames(path_or_handle, "ATOMS"):
        yield _atom_frame(raw, str(source))


def read_atom_frames(path: str | os.PathLike) -> list[AtomFrame]:
    """Read every frame of a ``dump custom`` file into a list."""
    return list(iter_atom_frames(path))


def read_last_atom_frame(path: str | os.PathLike) -> AtomFrame:
    """Return the last frame of a ``dump custom`` file (reads frames lazily, keeps one)."""
    last: AtomFrame | None = None
    for frame in iter_atom_frames(path):
        last = frame
    assert last is not None  # an empty file raises in the reader
    return last
