"""Write real LAMMPS dump text for the analysis tests (dump custom and dump local)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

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
    timestep: int,
    lo: Sequence[float],
    hi: Sequence[float],
    columns: Mapping[str, np.ndarray],
    boundary: str = "pp pp fm",
) -> str:
    """Text of one ``dump custom`` frame with the given columns (name -> values)."""
    n = len(next(iter(columns.values())))
    header = f"ITEM: TIMESTEP\n{timestep}\nITEM: NUMBER OF ATOMS\n{n}\n" + _box_lines(lo, hi, boundary)
    return header + "ITEM: ATOMS " + " ".join(columns) + "\n" + _rows(columns)


def local_frame_text(
    timestep: int,
    lo: Sequence[float],
    hi: Sequence[float],
    columns: Mapping[str, np.ndarray],
    boundary: str = "pp pp fm",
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


def synthetic_contacts(
    positions: np.ndarray, radii: np.ndarray, box_side: float, rng: np.random.Generator, neck_gap: float = 0.0
):
    """A ``dump local`` table for the pairs of a packing, as the decks write it.

    Every pair closer than r_i + r_j + neck_gap is listed with id columns
    ``c_ids[1] c_ids[2]`` and p1..p7 ``c_pf[1..7]``: state 1 when overlapping,
    2 (necked) when separated by less than neck_gap; the normal force is drawn
    from a gamma distribution with a random sign (positive = repulsive), the
    tangential force from another.  Pairs a little farther apart are listed
    with state 0 and zero forces, as compute pair/local does for neighbours out
    of contact.  Returns (columns dict, number of live contacts per atom).
    """
    n = positions.shape[0]
    delta = positions[None, :, :] - positions[:, None, :]
    delta[..., :2] -= box_side * np.round(delta[..., :2] / box_side)
    distance = np.sqrt((delta**2).sum(axis=-1))
    gap = distance - (radii[:, None] + radii[None, :])
    i, j = np.nonzero(np.triu(gap < neck_gap + 0.2 * radii.mean(), k=1))
    overlap = -gap[i, j]
    state = np.where(overlap > 0, 1, np.where(overlap > -neck_gap, 2, 0))
    alive = state > 0
    m = i.size
    normal = rng.gamma(1.879, 1.0 / 0.839, m) * np.where(rng.random(m) < 0.5, -1.0, 1.0) * 1e-7
    tangential = rng.gamma(1.848, 1.0 / 0.888, m) * 1e-8
    columns = {
        "c_ids[1]": i + 1,
        "c_ids[2]": j + 1,
        "c_pf[1]": np.where(alive, normal, 0.0),
        "c_pf[2]": np.where(alive, tangential, 0.0),
        "c_pf[3]": np.where(alive, 1e-13, 0.0),
        "c_pf[4]": np.where(alive, 1e-14, 0.0),
        "c_pf[5]": np.where(alive, 0.1 * radii.mean(), 0.0),
        "c_pf[6]": overlap,
        "c_pf[7]": state,
    }
    per_atom = np.bincount(np.r_[i[alive], j[alive]], minlength=n)
    return columns, per_atom
