"""A small multi-frame analysis base with the shape of MDAnalysis ``AnalysisBase``.

MDAnalysis' own base class iterates a Universe trajectory, which needs the same
atoms in every frame; a deposition dump gains atoms as particles are injected,
so adpack's analyses iterate :class:`~adpack.readers.atoms.AtomFrame` objects
(lazily, one at a time) with the same prepare / single-frame / conclude
protocol and a ``results`` object (MDAnalysis' ``Results``).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

from MDAnalysis.analysis.results import Results

from ..readers.atoms import AtomFrame


class FrameAnalysis:
    """Base class: subclasses implement ``_prepare``, ``_single_frame`` and ``_conclude``.

    Parameters
    ----------
    frames : iterable of AtomFrame
        For example ``adpack.readers.iter_atom_frames(path)``; consumed once by :meth:`run`.
    """

    def __init__(self, frames: Iterable[AtomFrame]) -> None:
        self._frames = frames
        self.results = Results()
        self.n_frames = 0
        self.timesteps: list[int] = []

    def run(self, start: int | None = None, stop: int | None = None, step: int | None = None) -> FrameAnalysis:
        """Analyse frames ``start:stop:step`` and return ``self``."""
        self._prepare()
        for frame in itertools.islice(self._frames, start, stop, step):
            self._frame_index = self.n_frames
            self._single_frame(frame)
            self.timesteps.append(frame.timestep)
            self.n_frames += 1
        if self.n_frames == 0:
            raise ValueError(f"{type(self).__name__}: no frames to analyse")
        self._conclude()
        return self

    def _prepare(self) -> None:
        """Set up per-run accumulators (override)."""

    def _single_frame(self, frame: AtomFrame) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def _conclude(self) -> None:
        """Turn accumulators into ``results`` (override)."""
