"""Write real LAMMPS dump text for the analysis tests (dump custom and dump local)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np


def _box_lines(lo: Sequence[float], hi: Sequence[float], boundary: str) -> str:
    return f"ITEM: BOX BOUNDS {boundary}\n" + "".join(f"{lo[k]:.17g} {hi[k]:.17g}\n" for k in range(3))


def _rows(columns: Mapping[str, np.ndarray]) -> str:
    names = list(columns)
    n = len(next(iter(columns.values())))
    table = np.column_stack([np.asarray(columns[name], dtype=float) for name in names]).reshape(n, len(names))
    integer_like = [name in ("id", "type") or name.startswith("c_ids") for name in names]
    lines = []
    for row in table:
        lines.append(" ".join(f"{int(v)}" if is_int else f"{v:.17g}" for v, is_int in zip(row, integer_like)))
    return "\n".join(lines) + ("\n" if lines else "")


def atoms_frame_text(
    timestep: int, lo: Sequence[float], hi: Sequence[float], columns: Mapping[str, np.ndarray], boundary: str = "pp pp fm"
) -> str:
    """Text of one ``dump custom`` frame with the given columns (name -> values)."""
    n = len(next(iter(columns.values())))
    header = f"ITEM: TIMESTEP\n{timestep}\nITEM: NUMBER OF ATOMS\n{n}\n" + _box_lines(lo, hi, boundary)
    return header + "ITEM: ATOMS " + " ".join(columns) + "\n" + _rows(columns)


def local_frame_text(
    timestep: int, lo: Sequence[float], hi: Sequence[float], columns: Mapping[str, np.ndarray], boundary: str = "pp pp fm"
) -> str:
    """Text of one ``dump local`` frame with the given columns (name -> values)."""
    n = len(next(iter(columns.values())))
    header = f"ITEM: TIMESTEP\n{timestep}\nITEM: NUMBER OF ENTRIES\n{n}\n" + _box_lines(lo, hi, boundary)
    return header + "ITEM: ENTRIES " + " ".join(columns) + "\n" + _rows(columns)


def sphere_columns(positions: np.ndarray, radii: np.ndarray, extra: Mapping[str, np.ndarray] | None = None) -> dict:
    """The deck's atom columns ``id type x y z radius vx vy vz c_coord`` for spheres at rest."""
    n = positions.shape[0]
    columns = {
        "id": np.arange(1, n + 1),
        "type": np.ones(n),
        "x": positions[:, 0],
        "y": positions[:, 1],
        "z": positions[:, 2],
        "radius": radii,
        "vx": np.zeros(n),
        "vy": np.zeros(n),
        "vz": np.zeros(n),
        "c_coord": np.zeros(n),
    }
    columns.update(extra or {})
    return columns


def write_packing_dump(path: Path, positions: np.ndarray, radii: np.ndarray, lo, hi, timestep: int = 0) -> Path:
    """Write a one-frame ``dump custom`` of a packing and return its path."""
    path.write_text(atoms_frame_text(timestep, lo, hi, sphere_columns(positions, radii)))
    return path
