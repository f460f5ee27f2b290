"""Shared machinery for LAMMPS text dumps (``dump custom`` and ``dump local``).

A LAMMPS text dump is a sequence of frames; each frame is a header of ``ITEM:``
lines followed by one block of whitespace-separated numbers, one row per atom
(``dump custom``) or per entry (``dump local``)::

    ITEM: TIMESTEP
    1000
    ITEM: NUMBER OF ATOMS          (or: NUMBER OF ENTRIES)
    300
    ITEM: BOX BOUNDS pp pp fm
    0.0 2.0e-05
    0.0 2.0e-05
    0.0 8.0e-05
    ITEM: ATOMS id type x y z ...  (or: ENTRIES c_1[1] c_1[2] ...)
    <rows>

Frames are read one at a time: the header is parsed line by line and the block
of rows is handed to numpy's C text parser as an iterator over exactly that
many lines, so a frame of a million atoms is parsed once, into one float64
array, without holding the file or the frame's text in memory.  Every error
names the file and the line number; a value that is not finite (``nan``, ``inf``: a diverged run) is an
error too, naming its line and column.
"""

from __future__ import annotations

import itertools
import os
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import numpy as np


class DumpFormatError(ValueError):
    """A dump file is truncated or malformed; the message names file and line."""

    def __init__(self, path: str, line: int, message: str) -> None:
        self.path = path
        self.line = line
        super().__init__(f"{path}: line {line}: {message}")


@dataclass(frozen=True)
class Box:
    """Orthogonal simulation box as written in a dump header.

    Attributes
    ----------
    lo, hi : ndarray, shape (3,)
        Lower and upper bounds in x, y, z (length units of the run).
    boundary : tuple of str
        LAMMPS boundary flags per dimension, e.g. ``("pp", "pp", "fm")``.
    """

    lo: np.ndarray
    hi: np.ndarray
    boundary: tuple[str, str, str]

    @property
    def lengths(self) -> np.ndarray:
        """Edge lengths ``hi - lo``."""
        return self.hi - self.lo

    @property
    def periodic(self) -> np.ndarray:
        """Boolean per dimension: True where the boundary flag is ``pp``."""
        return np.array([flag == "pp" for flag in self.boundary])


@dataclass
class RawFrame:
    """One parsed frame before it is given atom or contact meaning."""

    timestep: int
    box: Box | None
    columns: tuple[str, ...]
    data: np.ndarray  # shape (n_rows, n_columns), float64
    first_line: int  # 1-based line number of the frame's "ITEM: TIMESTEP"


class _LineSource:
    """A text file read line by line that knows the number of the last line read."""

    def __init__(self, handle: IO[str], name: str) -> None:
        self.handle = handle
        self.name = name
        self.line_number = 0

    def next_line(self) -> str | None:
        line = self.handle.readline()
        if line == "":
            return None
        self.line_number += 1
        return line

    def expect_line(self, what: str) -> str:
        line = self.next_line()
        if line is None:
            raise DumpFormatError(
                self.name, self.line_number + 1, f"file ends where {what} was expected (truncated dump)"
            )
        return line

    def error(self, message: str, line: int | None = None) -> DumpFormatError:
        return DumpFormatError(self.name, self.line_number if line is None else line, message)


def _parse_int(source: _LineSource, line: str, what: str) -> int:
    try:
        return int(line.split()[0])
    except (ValueError, IndexError):
        raise source.error(f"expected an integer {what}, found {line.strip()!r}") from None


def _parse_box(source: _LineSource, item_line: str) -> Box:
    flags = item_line.split()[3:]
    if len(flags) >= 3 and flags[0] in ("xy", "xz", "yz"):
        raise source.error("triclinic boxes are not supported (orthogonal box expected)")
    if len(flags) != 3:
        flags = ["pp", "pp", "pp"] if not flags else (flags + ["pp"] * 3)[:3]
    lo = np.empty(3)
    hi = np.empty(3)
    for dim in range(3):
        line = source.expect_line("a box bounds line")
        parts = line.split()
        try:
            lo[dim], hi[dim] = float(parts[0]), float(parts[1])
        except (ValueError, IndexError):
            raise source.error(f"expected two box bounds 'lo hi', found {line.strip()!r}") from None
        if not hi[dim] > lo[dim]:
            raise source.error(f"box bounds must satisfy lo < hi, found {lo[dim]} {hi[dim]}")
    return Box(lo=lo, hi=hi, boundary=(flags[0], flags[1], flags[2]))


def _locate_bad_row(path: str | None, first_row_line: int, n_rows: int, n_columns: int) -> tuple[int, str] | None:
    """Re-read a block that numpy refused, to name the first malformed line (error path only)."""
    if path is None or not os.path.exists(path):
        return None
    with open(path, encoding="ascii", errors="replace") as handle:
        for line_number, line in enumerate(handle, start=1):
            if line_number < first_row_line:
                continue
            if line_number >= first_row_line + n_rows:
                break
            tokens = line.split()
            if len(tokens) != n_columns:
                return line_number, f"expected {n_columns} columns, found {len(tokens)}: {line.strip()[:80]!r}"
            for token in tokens:
                try:
                    float(token)
                except ValueError:
                    return line_number, f"not a number: {token!r}"
    return None


def _line_token(path: str | None, line_number: int, column: int) -> str | None:
    """The text of one field of one line of the file (error path only); None if it cannot be re-read."""
    if path is None or not os.path.exists(path):
        return None
    with open(path, encoding="ascii", errors="replace") as handle:
        line = next(itertools.islice(handle, line_number - 1, None), None)
    tokens = line.split() if line is not None else []
    return tokens[column] if column < len(tokens) else None


def _check_finite(
    source: _LineSource, path: str | None, data: np.ndarray, first_row_line: int, columns: tuple[str, ...]
):
    """Stop at the first NaN or infinity of a block, naming its line and column: a diverged run writes them
    (LAMMPS prints ``nan``, ``-nan``, ``inf``), and no analysis can give a meaningful number from one (scipy's
    periodic k-d tree even aborts the process)."""
    finite = np.isfinite(data)
    if finite.all():
        return
    row, column = (int(k) for k in np.argwhere(~finite)[0])
    line = first_row_line + row
    token = _line_token(path, line, column) or str(data[row, column])
    raise DumpFormatError(source.name, line, f"column {column + 1} ({columns[column]}) is not finite: {token}")


def _read_block(source: _LineSource, path: str | None, n_rows: int, columns: tuple[str, ...], what: str) -> np.ndarray:
    n_columns = len(columns)
    first_row_line = source.line_number + 1
    if n_rows == 0:
        return np.empty((0, n_columns))
    rows = itertools.islice(iter(source.next_line, None), n_rows)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # empty input is reported below, with the line
            data = np.loadtxt(rows, dtype=np.float64, ndmin=2, comments=None)
    except ValueError as exc:
        located = _locate_bad_row(path, first_row_line, n_rows, n_columns)
        if located is not None:
            raise DumpFormatError(source.name, located[0], located[1]) from None
        raise source.error(f"malformed {what} block: {exc}") from None
    if data.shape[0] < n_rows:
        raise DumpFormatError(
            source.name,
            source.line_number + 1,
            f"file ends after {data.shape[0]} of the {n_rows} {what} rows declared "
            f"(rows from line {first_row_line}; truncated dump)",
        )
    if data.shape[1] != n_columns:
        raise DumpFormatError(
            source.name, first_row_line, f"the {what} rows have {data.shape[1]} columns, the header names {n_columns}"
        )
    _check_finite(source, path, data, first_row_line, columns)
    return data


def iter_raw_frames(path_or_handle: str | os.PathLike | IO[str], kind: str) -> Iterator[RawFrame]:
    """Yield the frames of a LAMMPS text dump one at a time.

    Parameters
    ----------
    path_or_handle : path or open text file
        The dump.  Gzipped files are not supported.
    kind : {"ATOMS", "ENTRIES"}
        ``"ATOMS"`` for ``dump custom``/``atom``, ``"ENTRIES"`` for ``dump local``.

    Raises
    ------
    DumpFormatError
        On a truncated or malformed frame, naming file and line.
    FileNotFoundError
        If the path does not exist.
    """
    if kind not in ("ATOMS", "ENTRIES"):
        raise ValueError(f"kind must be 'ATOMS' or 'ENTRIES', not {kind!r}")
    count_item = "NUMBER OF ATOMS" if kind == "ATOMS" else "NUMBER OF ENTRIES"
    if isinstance(path_or_handle, (str, os.PathLike)):
        path = str(path_or_handle)
        if not Path(path).is_file():
            raise FileNotFoundError(f"dump file not found: {path}")
        handle: IO[str] = open(path, encoding="ascii", errors="replace")
        owns_handle = True
    else:
        handle = path_or_handle
        path = getattr(handle, "name", None)
        path = path if isinstance(path, str) else None
        owns_handle = False
    source = _LineSource(handle, path or "<dump>")
    try:
        yield from _frames(source, path, kind, count_item)
    finally:
        if owns_handle:
            handle.close()


def _frames(source: _LineSource, path: str | None, kind: str, count_item: str) -> Iterator[RawFrame]:
    n_frames = 0
    while True:
        line = source.next_line()
        while line is not None and not line.strip():
            line = source.next_line()
        if line is None:
            if n_frames == 0:
                raise source.error("empty dump: no frame found", line=max(source.line_number, 1))
            return
        if not line.startswith("ITEM: TIMESTEP"):
            raise source.error(f"expected 'ITEM: TIMESTEP', found {line.strip()[:80]!r}")
        first_line = source.line_number
        timestep = _parse_int(source, source.expect_line("the timestep"), "timestep")
        n_rows: int | None = None
        box: Box | None = None
        while True:
            item = source.expect_line(f"'ITEM: {kind} ...'")
            if not item.startswith("ITEM:"):
                raise source.error(f"expected an 'ITEM:' header line, found {item.strip()[:80]!r}")
            if item.startswith(f"ITEM: {count_item}"):
                n_rows = _parse_int(source, source.expect_line(count_item.lower()), count_item.lower())
                if n_rows < 0:
                    raise source.error(f"negative {count_item.lower()}: {n_rows}")
            elif item.startswith("ITEM: BOX BOUNDS"):
                box = _parse_box(source, item)
            elif item.startswith(f"ITEM: {kind}"):
                columns = tuple(item.split()[2:])
                if not columns:
                    raise source.error(f"'ITEM: {kind}' names no columns")
                break
            elif item.startswith("ITEM: TIMESTEP"):
                raise source.error(f"new frame starts before the '{kind}' block of the frame at line {first_line}")
            else:
                # ITEM: TIME, ITEM: UNITS and similar optional headers: value on the next line
                source.expect_line(item.strip())
        if n_rows is None:
            raise source.error(f"frame at line {first_line} has no 'ITEM: {count_item}'")
        data = _read_block(source, path, n_rows, columns, "atom" if kind == "ATOMS" else "entry")
        n_frames += 1
        yield RawFrame(timestep=timestep, box=box, columns=columns, data=data, first_line=first_line)
