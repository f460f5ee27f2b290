"""Figures of an analysed packing (PNG, matplotlib Agg, no pyplot state)."""

from __future__ import annotations

from pathlib import Path

from ..pipeline import RunAnalysis
from .adhesion_map import AdhesionPoint, adhesion_figure
from .distributions import coordination_figure, force_figure, force_logbin_counts_figure, rdf_figure
from .packing_view import packing_figure
from .style import save_png_atomic, save_pngs_atomic

#: file names of the per-run figures
FIGURE_NAMES = {
    "packing": "packing_Z.png",
    "coordination": "Z_distribution.png",
    "rdf": "gr.png",
    "forces": "force_distribution.png",
    "forces_logbin_counts": "force_distribution_logbin_counts.png",
    "adhesion": "phi_Z_vs_Ad.png",
}


def run_figures(run: RunAnalysis) -> dict:
    """Build (not save) the figures of one :class:`adpack.pipeline.RunAnalysis`: name -> Figure."""
    network = run.network.mean if run.network is not None and run.forces is not None else None
    point = AdhesionPoint(run.adhesion.get("Ad"), run.packing.phi_slab, run.geometric.mean, network, "this run")
    figures = {
        "packing": packing_figure(
            run.frame,
            run.z_geometric,
            (run.packing.slab_lower, run.packing.slab_upper),
            title=f"φ_slab = {run.packing.phi_slab:.3f}, <Z> = {run.geometric.mean:.2f}",
        ),
        "coordination": coordination_figure(run.geometric, run.network),
        "adhesion": adhesion_figure([point]),
    }
    if run.rdf is not None:
        figures["rdf"] = rdf_figure(run.rdf)
    if run.forces is not None and run.forces.n_contacts:
        figures["forces"] = force_figure(run.forces)
    if run.forces_logbin_counts is not None and run.forces is not None and run.forces.n_contacts:
        figures["forces_logbin_counts"] = force_logbin_counts_figure(run.forces_logbin_counts)
    return figures


def save_figures(figures: dict, out_dir: Path, names: dict | None = None) -> list[Path]:
    """Save each figure atomically as PNG into ``out_dir``; return the paths."""
    names = names or FIGURE_NAMES
    return save_pngs_atomic({Path(out_dir) / names[key]: figure for key, figure in figures.items()})


__all__ = [
    "FIGURE_NAMES",
    "AdhesionPoint",
    "adhesion_figure",
    "coordination_figure",
    "force_figure",
    "force_logbin_counts_figure",
    "packing_figure",
    "rdf_figure",
    "run_figures",
    "save_figures",
    "save_png_atomic",
    "save_pngs_atomic",
]
