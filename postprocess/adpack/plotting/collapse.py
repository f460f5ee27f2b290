"""The Ad collapse of a study: φ and Z of each (r_p, U0, w) triple, grouped by adhesion number."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..analysis.adhesion import SEED_TABLE_III, phi_reference, z_reference
from ..analysis.collapse import CollapseGroup
from .style import new_figure

#: a group is drawn against a seed Table III row whose Ad is within this fraction of its own
TABLE_MATCH_RELATIVE = 0.02


def triple_text(rp: float, U0: float, w: float) -> str:
    """A tick label: r_p in µm, U0 in m/s, w in mJ/m², one per line."""
    return f"{rp * 1e6:.3g} µm\n{U0:.3g} m/s\n{w * 1e3:.3g} mJ/m²"


def seed_values(Ad: float) -> tuple[float, float, str] | None:
    """The seed's φ and Z at ``Ad``: its Table III row if one has this Ad, else its fits where they hold.

    Returns (φ, Z, what) or None where the seed gives neither (the φ fit holds for Ad ≤ 20 and the Z fit
    for 1 ≤ Ad ≤ 20, seed §3.2).
    """
    for row in SEED_TABLE_III:
        if abs(row[0] - Ad) <= TABLE_MATCH_RELATIVE * row[0]:
            return row[1], row[2], "seed Table III"
    if 1.0 <= Ad <= 20.0:
        return float(phi_reference(Ad)), float(z_reference(Ad)), "seed's fits"
    return None


def collapse_figure(groups: Sequence[CollapseGroup], title: str = "") -> Figure:
    """Two panels, φ and Z, one cluster of points per Ad with the seed's value as a dashed line.

    Parameters
    ----------
    groups : sequence of adpack.analysis.collapse.CollapseGroup
        Each group's cases need ``rp``, ``U0``, ``w``, ``means`` and ``sems`` (mean ± standard error over
        seeds, keys ``phi_slab`` and ``Z_geometric_mean``).
    title : str
    """
    figure = new_figure(11.0, 5.0)
    figure.subplots_adjust(bottom=0.22)
    axes_by_quantity = {"phi_slab": figure.add_subplot(1, 2, 1), "Z_geometric_mean": figure.add_subplot(1, 2, 2)}
    ticks: list[float] = []
    tick_labels: list[str] = []
    start = 0.0
    seed_labelled = False
    for index, group in enumerate(groups):
        xs = start + np.arange(len(group.cases), dtype=float)
        reference = seed_values(group.Ad)
        for k, (quantity, axes) in enumerate(axes_by_quantity.items()):
            means = [case.means.get(quantity, math.nan) for case in group.cases]
            sems = [case.sems.get(quantity, math.nan) for case in group.cases]
            errors = [s if s is not None and math.isfinite(s) else 0.0 for s in sems]
            sigma = group.max_sigma[quantity]
            sigma_text = f"{sigma:.1f} s.e." if math.isfinite(sigma) else "no s.e."
            axes.errorbar(
                xs,
                means,
                errors,
                fmt="o",
                ms=6,
                capsize=4,
                color=f"C{index % 10}",
                label=f"Ad = {group.Ad:.3g} (largest pair {sigma_text})",
            )
            if reference is not None:
                axes.hlines(
                    reference[k],
                    xs[0] - 0.4,
                    xs[-1] + 0.4,
                    colors="r",
                    linestyles="--",
                    lw=1.0,
                    label=None if seed_labelled else "seed (Table III, or its fits)",
                )
        seed_labelled = seed_labelled or reference is not None
        ticks += list(xs)
        tick_labels += [triple_text(case.rp, case.U0, case.w) for case in group.cases]
        start = float(xs[-1]) + 1.8
    for axes in axes_by_quantity.values():
        axes.set_xticks(ticks)
        axes.set_xticklabels(tick_labels, fontsize=7)
        axes.set_xlim(-0.8, max(start - 1.0, 0.8))
        axes.set_xlabel("r_p, U0, w (mean ± s.e. over seeds)")
        axes.legend(fontsize=7)
    axes_by_quantity["phi_slab"].set_ylabel("φ (slab 0.3h–0.8h)")
    axes_by_quantity["Z_geometric_mean"].set_ylabel("mean Z")
    if not groups:
        axes_by_quantity["phi_slab"].set_title("no Ad reached by two different triples")
    figure.suptitle(title or "Ad collapse: the same Ad from different (r_p, U0, w)")
    return figure
