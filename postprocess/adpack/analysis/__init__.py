"""Analyses of deposited packings, one module per observable (seed §3)."""

from .adhesion import adhesion_number, adhesion_summary, phi_reference, regime, z_reference
from .coordination import (
    coordination_statistics,
    fit_normal_distribution,
    geometric_contacts,
    geometric_coordination,
    network_coordination,
    slab_selection,
)
from .forces import ExponentFit, analyse_contact_forces, fit_exponents
from .packing import analyse_packing, packing_height, slab_volume_fraction
from .rdf import radial_distribution, seed_bin_width

__all__ = [
    "ExponentFit",
    "adhesion_number",
    "adhesion_summary",
    "analyse_contact_forces",
    "analyse_packing",
    "coordination_statistics",
    "fit_exponents",
    "fit_normal_distribution",
    "geometric_contacts",
    "geometric_coordination",
    "network_coordination",
    "packing_height",
    "phi_reference",
    "radial_distribution",
    "regime",
    "seed_bin_width",
    "slab_selection",
    "slab_volume_fraction",
    "z_reference",
]
