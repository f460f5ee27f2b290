"""Reader for LAMMPS ``dump local`` contact files of ``pair jkr/marshall``.

The decks dump, for every pair in the neighbour list, the two atom ids
(``compute property/local patom1 patom2``) and the seven per-contact values
that the pair style's ``single()`` gives to ``compute pair/local p1 ... p7``:

====  ======================  ===================================================
p1    ``normal_force``        signed normal force, positive = repulsive,
                              negative = attractive (physics.md D10)
p2    ``tangential_force``    magnitude of the sliding (tangential) force
p3    ``rolling_torque``      magnitude of the rolling-resistance torque
p4    ``twisting_torque``     magnitude of the twisting torque
p5    ``contact_radius``      JKR contact radius a
p6    ``overlap``             δ = r_i + r_j − |x_j − x_i| (negative when necked)
p7    ``state``               0 not in contact, 1 compressed, 2 necked
====  ======================  ===================================================

Header names such as ``c_ids[1] c_ids[2] c_pf[1] ... c_pf[7]`` say nothing
about meaning, so the default mapping is by position: an optional leading
``index`` column is skipped, the next two are the ids, the following ones are
p1, p2, ... in the order above (if exactly eleven columns follow the ids, they
are taken as ``dist dx dy dz p1 ... p7``, the adpack deposition deck's
``compute pair/local``).  Descriptive names, such as the deck's
``dump_modify colname`` names ``id1 id2 ... fn ft m_roll m_twist a delta state``,
are recognised first; anything else is mapped explicitly with
:class:`ContactColumns`.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, fields
from typing import IO

import numpy as np

from .lammps_text import Box, DumpFormatError, RawFrame, iter_raw_frames

#: per-contact quantities in the order of compute pair/local p1..p7
CONTACT_QUANTITIES: tuple[str, ...] = (
    "normal_force",
    "tangential_force",
    "rolling_torque",
    "twisting_torque",
    "contact_radius",
    "overlap",
    "state",
)

#: descriptive header names recognised without an explicit mapping
_NAME_ALIASES: dict[str, tuple[str, ...]] = {
    "id_i": ("id1", "id_i", "patom1", "i", "atom1"),
    "id_j": ("id2", "id_j", "patom2", "j", "atom2"),
    "normal_force": ("fn", "normal_force", "f_n", "force_normal"),
    "tangential_force": ("ft", "tangential_force", "f_t", "force_tangential"),
    "rolling_torque": ("mroll", "rolling_torque", "m_roll", "torque_rolling"),
    "twisting_torque": ("mtwist", "twisting_torque", "m_twist", "torque_twisting"),
    "contact_radius": ("a", "contact_radius", "contact_a"),
    "overlap": ("delta", "overlap"),
    "state": ("state", "contact_state"),
}


@dataclass(frozen=True)
class ContactColumns:
    """Which dump column holds which contact quantity.

    Each field is a column name from the ``ITEM: ENTRIES`` header, a 0-based
    column position (int), or None (quantity not dumped; only the ids are
    required).  :meth:`resolve` fills unset fields from descriptive header
    names, then by position (ids first, then p1..p7 in order).
    """

    id_i: str | int | None = None
    id_j: str | int | None = None
    normal_force: str | int | None = None
    tangential_force: str | int | None = None
    rolling_torque: str | int | None = None
    twisting_torque: str | int | None = None
    contact_radius: str | int | None = None
    overlap: str | int | None = None
    state: str | int | None = None

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, str | int]) -> ContactColumns:
        """Build from ``{"normal_force": "c_pf[1]", ...}``; unknown keys raise ValueError."""
        known = {f.name for f in fields(cls)}
        for key in mapping:
            if key not in known:
                raise ValueError(f"unknown contact quantity {key!r}; known: {', '.join(sorted(known))}")
        return cls(**dict(mapping))

    def resolve(self, header: tuple[str, ...], source: str = "<dump>", line: int = 0) -> dict[str, int]:
        """Map each quantity to a column position for this header.

        Raises
        ------
        DumpFormatError
            If a named column is absent or the ids cannot be located.
        """
        positions: dict[str, int] = {}
        lowered = [name.lower() for name in header]
        for f in fields(self):
            chosen = getattr(self, f.name)
            if chosen is None:
                continue
            if isinstance(chosen, int):
                if not 0 <= chosen < len(header):
                    raise DumpFormatError(
                        source, line, f"column position {chosen} for {f.name} is outside the {len(header)} columns"
                    )
                positions[f.name] = chosen
            elif chosen in header:
                positions[f.name] = header.index(chosen)
            else:
                raise DumpFormatError(
                    source, line, f"column {chosen!r} for {f.name} not in the ENTRIES header: {' '.join(header)}"
                )
        explicit = bool(positions)
        for quantity, aliases in _NAME_ALIASES.items():
            if quantity in positions:
                continue
            for alias in aliases:
                if alias in lowered and lowered.index(alias) not in positions.values():
                    positions[quantity] = lowered.index(alias)
                    break
        if "id_i" not in positions and "id_j" not in positions and not explicit:
            # generic names: by position, after an optional leading "index" column: the two ids, then
            # p1..p7; with 11 columns after the ids they are "dist dx dy dz p1..p7" (the adpack deck's
            # compute pair/local), so the four geometric ones are skipped
            start = 1 if lowered and lowered[0] == "index" else 0
            positions["id_i"], positions["id_j"] = start, start + 1
            first_value = start + 2 + (4 if len(header) - start - 2 == 4 + len(CONTACT_QUANTITIES) else 0)
            for offset, quantity in enumerate(CONTACT_QUANTITIES):
                column = first_value + offset
                if column < len(header) and quantity not in positions:
                    positions[quantity] = column
        for required in ("id_i", "id_j"):
            if required not in positions:
                raise DumpFormatError(
                    source, line, f"cannot locate the atom-id column {required} in: {' '.join(header)}"
                )
        return positions


@dataclass
class ContactFrame:
    """One frame of a ``dump local`` contact file.

    Attributes
    ----------
    timestep : int
    box : Box or None
    id_i, id_j : ndarray of int64, shape (m,)
    quantities : dict of str to ndarray
        The per-contact quantities that were found (keys from
        :data:`CONTACT_QUANTITIES`), float64.
    columns : dict of str to ndarray
        Every column by its header name.
    source : str
    """

    timestep: int
    box: Box | None
    id_i: np.ndarray
    id_j: np.ndarray
    quantities: dict[str, np.ndarray]
    columns: dict[str, np.ndarray]
    source: str = "<frames>"

    @property
    def n_entries(self) -> int:
        """Number of rows (pairs) in the frame."""
        return int(self.id_i.shape[0])

    def alive(self) -> np.ndarray:
        """Boolean mask of pairs in contact.

        Uses the ``state`` column (1 compressed or 2 necked, so necks count); a
        file without it falls back to a non-zero normal force, then to a
        positive overlap, then to every row.
        """
        if "state" in self.quantities:
            return np.rint(self.quantities["state"]) >= 1
        if "normal_force" in self.quantities:
            return self.quantities["normal_force"] != 0.0
        if "overlap" in self.quantities:
            return self.quantities["overlap"] > 0.0
        return np.ones(self.n_entries, dtype=bool)


def _contact_frame(raw: RawFrame, columns: ContactColumns, source: str) -> ContactFrame:
    positions = columns.resolve(raw.columns, source, raw.first_line)
    data = raw.data
    quantities = {q: data[:, positions[q]] for q in CONTACT_QUANTITIES if q in positions}
    if "state" in quantities:
        state = quantities["state"]
        if np.any((state < -0.5) | (state > 2.5)):
            bad = int(np.argmax((state < -0.5) | (state > 2.5)))
            raise DumpFormatError(
                source,
                raw.first_line,
                f"contact state must be 0, 1 or 2; row {bad + 1} has {state[bad]} (is the column mapping right?)",
            )
    return ContactFrame(
        timestep=raw.timestep,
        box=raw.box,
        id_i=data[:, positions["id_i"]].astype(np.int64),
        id_j=data[:, positions["id_j"]].astype(np.int64),
        quantities=quantities,
        columns={name: data[:, k] for k, name in enumerate(raw.columns)},
        source=source,
    )


def iter_contact_frames(
    path_or_handle: str | os.PathLike | IO[str], columns: ContactColumns | None = None
) -> Iterator[ContactFrame]:
    """Yield the frames of a ``dump local`` contact file lazily.

    Parameters
    ----------
    path_or_handle : path or open text file
    columns : ContactColumns, optional
        Column mapping; default: descriptive names, else by position.
    """
    columns = columns or ContactColumns()
    source = (
        str(path_or_handle)
        if isinstance(path_or_handle, (str, os.PathLike))
        else getattr(path_or_handle, "name", "<dump>")
    )
    for raw in iter_raw_frames(path_or_handle, "ENTRIES"):
        yield _contact_frame(raw, columns, str(source))


def read_last_contact_frame(path: str | os.PathLike, columns: ContactColumns | None = None) -> ContactFrame:
    """Return the last frame of a ``dump local`` contact file."""
    last: ContactFrame | None = None
    for frame in iter_contact_frames(path, columns):
        last = frame
    assert last is not None
    return last
