"""Every observable of one packing, from its dumps to the ``analysis.json`` dictionary.

:func:`analyse_run` reads the atoms dump (all frames lazily; the last one is
the packing, the earlier ones give the history of h and φ during deposition)
and optionally the contact dump (the frame with the same timestep, else the
last), runs the analyses of :mod:`adpack.analysis` and collects the numbers
with their units.  Plotting and the command line build on the returned
:class:`RunAnalysis`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import __version__
from .analysis.adhesion import adhesion_summary
from .analysis.coordination import (
    CoordinationStatistics,
    coordination_statistics,
    geometric_coordination,
    network_coordination,
    slab_selection,
)
from .analysis.forces import DEFAULT_LARGE_RANGE, DEFAULT_SMALL_RANGE, ForceAnalysis, analyse_contact_forces
from .analysis.packing import PackingResult, analyse_packing
from .analysis.rdf import RDFResult, radial_distribution
from .readers.atoms import AtomFrame, iter_atom_frames
from .readers.contacts import ContactColumns, ContactFrame, iter_contact_frames

#: units of the reported quantities; the adpack decks run in LAMMPS "si" units
UNITS = {
    "length": "length unit of the dump (m for the adpack decks, LAMMPS units si)",
    "force": "force unit of the dump (N for the adpack decks)",
    "h": "length",
    "floor": "length",
    "slab": "length",
    "phi_slab": "1",
    "Z": "contacts per sphere",
    "gr.r": "length",
    "gr.g": "1",
    "fn, ft (normalised)": "1 (force / mean force)",
    "theta, beta": "1 (exponents of P(f) ~ f^theta exp(-beta f) in normalised force)",
    "Ad": "1",
    "params": "as written by the run (SI)",
}


@dataclass
class AnalysisOptions:
    """Choices of an analysis run (defaults follow the seed)."""

    contact_columns: ContactColumns = field(default_factory=ContactColumns)
    contact_tolerance: float = 0.0
    small_force_range: tuple[float, float] = DEFAULT_SMALL_RANGE
    large_force_range: tuple[float, float] = DEFAULT_LARGE_RANGE
    n_bootstrap: int = 100
    seed: int = 0
    rdf_r_max: float | None = None


@dataclass
class RunAnalysis:
    """Results of one packing: the JSON dictionary plus the arrays the figures need."""

    summary: dict
    frame: AtomFrame
    packing: PackingResult
    z_geometric: np.ndarray
    in_slab: np.ndarray
    geometric: CoordinationStatistics
    rdf: RDFResult | None
    z_network: np.ndarray | None = None
    network: CoordinationStatistics | None = None
    contacts: ContactFrame | None = None
    forces: ForceAnalysis | None = None


def _z_keys(prefix: str, stats: CoordinationStatistics) -> dict:
    return {
        f"{prefix}_mean": stats.mean,
        f"{prefix}_mean_all": stats.mean_all,
        f"{prefix}_variance": stats.variance,
        f"{prefix}_hist": {"Z": stats.values, "count": stats.counts, "fraction": stats.fractions},
        f"{prefix}_fit": {
            "mean": stats.fit_mean,
            "variance": stats.fit_variance,
            "mean_error": stats.fit_mean_error,
            "variance_error": stats.fit_variance_error,
            "method": stats.fit_method,
        },
        f"{prefix}_rattlers": {"count": stats.rattlers, "fraction": stats.rattler_fraction},
        f"{prefix}_chain_ends": {"count": stats.chain_ends, "fraction": stats.chain_end_fraction},
        f"{prefix}_n_spheres": stats.n_spheres,
    }


def _contact_frame_for(path: str | os.PathLike, timestep: int, columns: ContactColumns) -> tuple[ContactFrame, bool]:
    chosen: ContactFrame | None = None
    for frame in iter_contact_frames(path, columns):
        if frame.timestep == timestep:
            return frame, True
        chosen = frame
    assert chosen is not None
    return chosen, False


def analyse_run(
    atoms_path: str | os.PathLike,
    contacts_path: str | os.PathLike | None = None,
    params: dict | None = None,
    options: AnalysisOptions | None = None,
) -> RunAnalysis:
    """Analyse one packing.

    Parameters
    ----------
    atoms_path : path
        ``dump custom`` with ``id type x y z radius ...``; the last frame is analysed.
    contacts_path : path, optional
        ``dump local`` of ``compute pair/local`` (see :mod:`adpack.readers.contacts`).
    params : dict, optional
        The run's parameters (SI); with rp, rho, w, U0 the adhesion number is reported.
    options : AnalysisOptions, optional

    Raises
    ------
    FileNotFoundError, adpack.readers.DumpFormatError, ValueError
        Missing or malformed input, naming the file.
    """
    options = options or AnalysisOptions()
    history = {"timestep": [], "n_atoms": [], "h": [], "phi_slab": []}
    last: AtomFrame | None = None
    for frame in iter_atom_frames(atoms_path):
        if last is not None and frame.n_atoms:
            previous = analyse_packing(last) if last.n_atoms else None
            if previous is not None:
                history["timestep"].append(last.timestep)
                history["n_atoms"].append(last.n_atoms)
                history["h"].append(previous.h)
                history["phi_slab"].append(previous.phi_slab)
        last = frame
    assert last is not None
    frame = last
    if frame.n_atoms < 2:
        raise ValueError(
            f"{atoms_path}: the last frame (timestep {frame.timestep}) has {frame.n_atoms} atoms; nothing to analyse"
        )
    packing = analyse_packing(frame)
    packing_max = analyse_packing(
        frame, floor=packing.floor, h=float(np.max(frame.positions[:, 2] + frame.radii) - packing.floor)
    )
    history["timestep"].append(frame.timestep)
    history["n_atoms"].append(frame.n_atoms)
    history["h"].append(packing.h)
    history["phi_slab"].append(packing.phi_slab)
    diameter = 2.0 * float(np.mean(frame.radii))
    z_geometric = geometric_coordination(frame, options.contact_tolerance)
    in_slab = slab_selection(frame, packing.slab_lower, packing.slab_upper)
    if not in_slab.any():
        raise ValueError(
            f"{atoms_path}: no sphere centre lies in the slab {packing.slab_lower:g} .. {packing.slab_upper:g}"
        )
    geometric = coordination_statistics(z_geometric, in_slab)
    try:
        rdf = radial_distribution(
            frame, r_max=options.rdf_r_max, floor=packing.floor, h=packing.h, phi=packing.phi_slab
        )
        rdf_note = ""
    except ValueError as exc:
        rdf, rdf_note = None, str(exc)
    summary: dict = {
        "adpack_version": __version__,
        "inputs": {
            "atoms": str(atoms_path),
            "contacts": None if contacts_path is None else str(contacts_path),
            "timestep": frame.timestep,
            "n_frames": len(history["timestep"]),
        },
        "params": dict(params or {}),
        "units": UNITS,
        "definitions": {
            "h": "mean top (z + r) of the exposed spheres (no higher sphere within horizontal distance r_i + r_j) "
            "above the floor",
            "floor": "lowest sphere bottom min(z - r)",
            "h_max, phi_slab_hmax": "the same with h = the highest sphere top above the floor",
            "phi_slab": "exact sphere volume (caps) in floor + [0.3 h, 0.8 h] over Lx Ly times slab thickness",
            "Z_geometric": f"centre distance < (r_i + r_j)(1 + {options.contact_tolerance:g}); "
            "mean over centres in the slab",
            "Z_network": "contacts with state 1 (compressed) or 2 (necked) in the contact dump; "
            "mean over centres in the slab",
            "gr": "references: centres in the slab; neighbours: all spheres; normalised by the ideal gas with the same "
            "height profile (spheres keep their z, uniform in the periodic x, y)",
            "forces": "f = |F| / mean |F| of live contacts; theta from MLE in the small range, "
            "beta in the large range, of P(f) ~ f^theta exp(-beta f); signed normal force positive = repulsive",
            "Ad": "w / (2 rho U0^2 R), R = rp / 2",
        },
        "n_atoms": frame.n_atoms,
        "diameter_mean": diameter,
        "box": {"lo": frame.box.lo, "hi": frame.box.hi, "boundary": list(frame.box.boundary)},
        "floor": packing.floor,
        "h": packing.h,
        "h_over_d": packing.h / diameter,
        "slab": [packing.slab_lower, packing.slab_upper],
        "phi_slab": packing.phi_slab,
        "n_exposed": packing.n_exposed,
        # the seed's "h as packing height" read as the highest sphere top (an alternative reading)
        "h_max": packing_max.h,
        "phi_slab_hmax": packing_max.phi_slab,
        **_z_keys("Z_geometric", geometric),
        "gr": rdf.as_dict() if rdf is not None else {"r": [], "g": [], "note": rdf_note},
        "dump_column_means": {
            name: float(np.mean(values))
            for name, values in frame.columns.items()
            if name.startswith(("c_", "v_", "f_", "d_", "i_"))
        },
    }
    if len(history["timestep"]) > 1:
        summary["history"] = history
    if not (frame.box.periodic[0] and frame.box.periodic[1]):
        summary["warning"] = (
            f"box boundary {' '.join(frame.box.boundary)} is not periodic in x and y: phi_slab uses the box area "
            "Lx Ly and the neighbour search has no images in the non-periodic directions"
        )
    if params:
        try:
            summary.update(adhesion_summary(params))
        except (KeyError, ValueError) as exc:
            summary["Ad"] = None
            summary["regime"] = None
            summary["Ad_note"] = str(exc).strip("'\"")
    result = RunAnalysis(summary, frame, packing, z_geometric, in_slab, geometric, rdf)
    if contacts_path is not None:
        contacts, same_step = _contact_frame_for(contacts_path, frame.timestep, options.contact_columns)
        summary["inputs"]["contacts_timestep"] = contacts.timestep
        if not same_step:
            summary["inputs"]["contacts_note"] = (
                f"no contact frame at timestep {frame.timestep}; used the last one ({contacts.timestep})"
            )
        z_network = network_coordination(frame, contacts)
        network = coordination_statistics(z_network, in_slab)
        summary.update(_z_keys("Z_network", network))
        forces = analyse_contact_forces(
            contacts, options.small_force_range, options.large_force_range, options.n_bootstrap, options.seed
        )
        summary.update(_force_keys(forces))
        result.z_network, result.network, result.contacts, result.forces = z_network, network, contacts, forces
    return result


def _best_error(bootstrap: float | None, fisher: float | None) -> float | None:
    """The bootstrap error when there is one (it includes the theta-beta coupling), else the conditional Fisher one."""
    return bootstrap if bootstrap is not None else fisher


def _force_keys(forces: ForceAnalysis) -> dict:
    out = {
        "n_contacts": forces.n_contacts,
        "n_attractive": forces.n_attractive,
        "n_repulsive": forces.n_repulsive,
        "mean_normal_force": forces.mean_normal_force,
        "mean_tangential_force": forces.mean_tangential_force,
        "force_error_method": "bootstrap over contacts if computed, "
        "else inverse Fisher information with the other exponent fixed",
    }
    for prefix, fit in (("fn", forces.normal), ("ft", forces.tangential)):
        out[f"{prefix}_theta"] = fit.theta if fit else None
        out[f"{prefix}_theta_error"] = _best_error(fit.theta_error_bootstrap, fit.theta_error) if fit else None
        out[f"{prefix}_beta"] = fit.beta if fit else None
        out[f"{prefix}_beta_error"] = _best_error(fit.beta_error_bootstrap, fit.beta_error) if fit else None
        out[f"{prefix}_fit_ranges"] = (
            {"theta": fit.as_dict()["small_range"], "beta": fit.as_dict()["large_range"]} if fit else None
        )
    out["force_fits"] = {
        "normal": forces.normal.as_dict(),
        "tangential": forces.tangential.as_dict() if forces.tangential else None,
        "attractive": forces.attractive.as_dict(),
        "repulsive": forces.repulsive.as_dict(),
    }
    out["force_distributions"] = {**forces.histograms, "signed_normal": forces.signed_normal}
    return out


def run_summary_row(summary: dict) -> dict:
    """The headline numbers of one run (for the multi-run table and plots)."""
    return {
        "run": summary.get("run_dir") or summary["inputs"]["atoms"],
        "Ad": summary.get("Ad"),
        "regime": summary.get("regime"),
        "phi_slab": summary.get("phi_slab"),
        "Z_geometric_mean": summary.get("Z_geometric_mean"),
        "Z_network_mean": summary.get("Z_network_mean"),
        "h": summary.get("h"),
        "n_atoms": summary.get("n_atoms"),
    }


def find_dump(run_dir: Path, preferred: str, pattern: str) -> Path | None:
    """The run folder's dump: ``preferred`` if present, else the single match of ``pattern``.

    Raises
    ------
    FileNotFoundError
        If several files match the pattern (ambiguous), naming them.
    """
    candidate = run_dir / preferred
    if candidate.is_file():
        return candidate
    matches = sorted(p for p in run_dir.glob(pattern) if p.is_file())
    if len(matches) > 1:
        finals = [p for p in matches if "final" in p.name]
        if len(finals) == 1:
            return finals[0]
        raise FileNotFoundError(
            f"{run_dir}: no {preferred} and several {pattern} files ({', '.join(p.name for p in matches)}); "
            "use --atoms/--contacts"
        )
    return matches[0] if matches else None
