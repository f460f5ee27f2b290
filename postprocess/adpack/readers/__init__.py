"""Readers for LAMMPS text dumps: atoms (``dump custom``) and contacts (``dump local``)."""

from .atoms import AtomFrame, iter_atom_frames, read_atom_frames, read_last_atom_frame
from .contacts import CONTACT_QUANTITIES, ContactColumns, ContactFrame, iter_contact_frames, read_last_contact_frame
from .lammps_text import Box, DumpFormatError
from .universe import atoms_universe, dump_universe

__all__ = [
    "AtomFrame",
    "Box",
    "CONTACT_QUANTITIES",
    "ContactColumns",
    "ContactFrame",
    "DumpFormatError",
    "atoms_universe",
    "dump_universe",
    "iter_atom_frames",
    "iter_contact_frames",
    "read_atom_frames",
    "read_last_atom_frame",
    "read_last_contact_frame",
]
