"""Shared figure conventions: Agg rendering without pyplot, a discrete colour map for Z, atomic PNG saving."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display (must precede any pyplot import elsewhere)

import matplotlib.cm as cm  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..results_io import default_file_mode  # noqa: E402

#: figures are written at this resolution
DPI = 130


def z_colours(z_max: int) -> tuple[ListedColormap, BoundaryNorm]:
    """A discrete colour map with one colour per integer Z in 0..z_max."""
    n = max(int(z_max), 1) + 1
    base = (
        matplotlib.colormaps["viridis"].resampled(n) if hasattr(matplotlib, "colormaps") else cm.get_cmap("viridis", n)
    )
    colours = base(range(n))
    return ListedColormap(colours), BoundaryNorm([k - 0.5 for k in range(n + 1)], n)


def new_figure(width: float = 6.4, height: float = 4.6) -> Figure:
    """A figure that is not registered with pyplot (no global state).

    Fixed margins instead of a layout engine: constrained layout measured most of
    the rendering time (several text-extent passes per tick label).
    """
    figure = Figure(figsize=(width, height), dpi=DPI)
    figure.subplots_adjust(left=0.11, right=0.97, bottom=0.12, top=0.9, wspace=0.28)
    return figure


def render_png(figure: Figure, target: Path) -> Path:
    """Render to a temporary PNG next to ``target`` and return its path (the caller renames it)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{target.stem}.", suffix=".png", dir=target.parent)
    os.close(handle)
    try:
        figure.savefig(temporary, format="png", dpi=DPI)
        os.chmod(temporary, default_file_mode())
    except BaseException:
        os.unlink(temporary)
        raise
    return Path(temporary)


def save_pngs_atomic(figures: dict[Path, Figure]) -> list[Path]:
    """Render every figure first, then rename them all into place: a failure leaves no new file."""
    rendered: list[tuple[Path, Path]] = []
    try:
        for target, figure in figures.items():
            rendered.append((render_png(figure, Path(target)), Path(target)))
    except BaseException:
        for temporary, _ in rendered:
            temporary.unlink(missing_ok=True)
        raise
    for temporary, target in rendered:
        os.replace(temporary, target)
    return [target for _, target in rendered]


def save_png_atomic(figure: Figure, path: str | os.PathLike) -> Path:
    """Render to a temporary PNG in the target folder, then rename over the target."""
    return save_pngs_atomic({Path(path): figure})[0]
