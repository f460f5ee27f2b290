"""Every observable of one packing, computed from its dumps (no files written).

:func:`analyse_run` reads the atoms dump (all frames lazily; the last one is the packing, the earlier ones
give the history of h and φ during deposition) and optionally the contact dump (the frame with the same
timestep, else the last), and runs the analyses of :mod:`adpack.analysis`.  It returns a
:class:`RunAnalysis`; :mod:`adpack.report` turns that into ``analysis.json``, figures and printed lines
(:func:`adpack.report.analysis_summary` is the ``analysis.json`` dictionary). This module imports nothing of
:mod:`adpack.report`: the imports run one way, report -> pipeline.
"""

from __future__ import annotations

import os
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from .analysis.adhesion import adhesion_summary
from .analysis.coordination import (
    CoordinationStatistics,
    coordination_statistics,
    geometric_coordination,
    network_coordination,
    slab_selection,
)
from .analysis.coordination_definitions import ZDefinitions, z_definitions
from .analysis.deposit import DepositCheck, check_deposit
from .analysis.forces import DEFAULT_LARGE_RANGE, DEFAULT_SMALL_RANGE, ForceAnalysis, analyse_contact_forces
from .analysis.logbin_counts import LogBinCountAnalysis, analyse_logbin_counts
from .analysis.packing import PackingResult, analyse_packing
from .analysis.rdf import RDFResult, radial_distribution
from .analysis.sizes import SizeStatistics, is_polydisperse, size_statistics
from .readers.atoms import AtomFrame, iter_atom_frames
from .readers.contacts import ContactColumns, ContactFrame, iter_contact_frames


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
class PackingHistory:
    """Packing height and slab volume fraction of each frame of a dump (e.g. during a deposition)."""

    timestep: list[int] = field(default_factory=list)
    n_atoms: list[int] = field(default_factory=list)
    h: list[float] = field(default_factory=list)
    phi_slab: list[float] = field(default_factory=list)

    def add(self, frame: AtomFrame, packing: PackingResult) -> None:
        self.timestep.append(frame.timestep)
        self.n_atoms.append(frame.n_atoms)
        self.h.append(packing.h)
        self.phi_slab.append(packing.phi_slab)

    def as_dict(self) -> dict[str, list]:
        return asdict(self)


@dataclass
class RunAnalysis:
    """Results of one packing: every number of ``analysis.json`` and the arrays the figures need.

    Attributes
    ----------
    atoms_path, contacts_path : str, str or None
        The dumps analysed.
    params : dict
        The run's parameters as given (SI).
    options : AnalysisOptions
    frame : AtomFrame
        The packing (the dump's last frame).
    history : PackingHistory
        h and φ of every non-empty frame, the packing last.
    packing, packing_max : PackingResult
        The slab analysis with h from the exposed spheres, and with h = the highest sphere top.
    z_geometric, in_slab : ndarray
        Geometric Z of every sphere; whether its centre lies in the slab.
    geometric : CoordinationStatistics
    rdf : RDFResult or None
        None where g(r) cannot be computed; ``rdf_note`` says why.
    adhesion : dict
        Ad, its regime and the seed's reference φ, Z (:func:`adpack.analysis.adhesion.adhesion_summary`),
        or ``Ad = None`` with ``Ad_note``; empty without params.
    contacts, contacts_same_step, z_network, network, forces
        From the contact dump (None without one): its frame, whether it has the packing's timestep,
        Z of the live contacts, their statistics and the force distributions.
    sizes : SizeStatistics or None
        The radius distribution and Z per size class, for spheres of unequal radii (None if all are equal).
    deposit : DepositCheck or None
        Whether the packing is a floor deposit the slab can measure (:mod:`adpack.analysis.deposit`).
    z_definitions : ZDefinitions or None
        Z under each reading of the seed's definition (:mod:`adpack.analysis.coordination_definitions`).
    forces_logbin_counts : LogBinCountAnalysis or None
        P(f) as counts per logarithmic bin and its exponents (:mod:`adpack.analysis.logbin_counts`), with a
        contact dump.
    """

    atoms_path: str
    contacts_path: str | None
    params: dict
    options: AnalysisOptions
    frame: AtomFrame
    history: PackingHistory
    packing: PackingResult
    packing_max: PackingResult
    z_geometric: np.ndarray
    in_slab: np.ndarray
    geometric: CoordinationStatistics
    rdf: RDFResult | None
    rdf_note: str = ""
    adhesion: dict = field(default_factory=dict)
    contacts: ContactFrame | None = None
    contacts_same_step: bool = True
    z_network: np.ndarray | None = None
    network: CoordinationStatistics | None = None
    forces: ForceAnalysis | None = None
    sizes: SizeStatistics | None = None
    deposit: DepositCheck | None = None
    z_definitions: ZDefinitions | None = None
    forces_logbin_counts: LogBinCountAnalysis | None = None

    @property
    def warnings(self) -> list[str]:
        """What makes the numbers doubtful (a thin deposit, no floor, a non-periodic box), one sentence each."""
        found = list(self.deposit.warnings) if self.deposit is not None else []
        if not (self.frame.box.periodic[0] and self.frame.box.periodic[1]):
            found.append(
                f"box boundary {' '.join(self.frame.box.boundary)} is not periodic in x and y: phi_slab uses the box "
                "area Lx Ly and the neighbour search has no images in the non-periodic directions"
            )
        return found


def _last_frame_and_history(atoms_path: str | os.PathLike) -> tuple[AtomFrame, PackingHistory]:
    """The dump's last frame, and the packing history of the non-empty frames before it that are followed by a
    non-empty one (one frame in memory at a time)."""
    history = PackingHistory()
    last: AtomFrame | None = None
    for frame in iter_atom_frames(atoms_path):
        if last is not None and last.n_atoms and frame.n_atoms:
            history.add(last, analyse_packing(last))
        last = frame
    assert last is not None
    return last, history


def _contact_frame_for(path: str | os.PathLike, timestep: int, columns: ContactColumns) -> tuple[ContactFrame, bool]:
    chosen: ContactFrame | None = None
    for frame in iter_contact_frames(path, columns):
        if frame.timestep == timestep:
            return frame, True
        chosen = frame
    assert chosen is not None
    return chosen, False


def _adhesion(params: dict) -> dict:
    if not params:
        return {}
    try:
        return adhesion_summary(params)
    except (KeyError, ValueError) as exc:
        return {"Ad": None, "regime": None, "Ad_note": str(exc).strip("'\"")}


def analyse_run(
    atoms_path: str | os.PathLike,
    contacts_path: str | os.PathLike | None = None,
    params: dict | None = None,
    options: AnalysisOptions | None = None,
) -> RunAnalysis:
    """Analyse one packing (writes nothing; :func:`adpack.report.write_analysis` does).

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
    frame, history = _last_frame_and_history(atoms_path)
    if frame.n_atoms < 2:
        raise ValueError(
            f"{atoms_path}: the last frame (timestep {frame.timestep}) has {frame.n_atoms} atoms; nothing to analyse"
        )
    packing = analyse_packing(frame)
    packing_max = analyse_packing(
        frame, floor=packing.floor, h=float(np.max(frame.positions[:, 2] + frame.radii) - packing.floor)
    )
    history.add(frame, packing)
    z_geometric = geometric_coordination(frame, options.contact_tolerance)
    in_slab = slab_selection(frame, packing.slab_lower, packing.slab_upper)
    if not in_slab.any():
        raise ValueError(
            f"{atoms_path}: no sphere centre lies in the slab {packing.slab_lower:g} .. {packing.slab_upper:g}"
        )
    try:
        rdf = radial_distribution(
            frame, r_max=options.rdf_r_max, floor=packing.floor, h=packing.h, phi=packing.phi_slab
        )
        rdf_note = ""
    except ValueError as exc:
        rdf, rdf_note = None, str(exc)
    run = RunAnalysis(
        atoms_path=str(atoms_path),
        contacts_path=None if contacts_path is None else str(contacts_path),
        params=dict(params or {}),
        options=options,
        frame=frame,
        history=history,
        packing=packing,
        packing_max=packing_max,
        geometric=coordination_statistics(z_geometric, in_slab),
        z_geometric=z_geometric,
        in_slab=in_slab,
        adhesion=_adhesion(dict(params or {})),
        rdf=rdf,
        rdf_note=rdf_note,
        deposit=check_deposit(frame, packing),
    )
    if contacts_path is not None:
        run.contacts, run.contacts_same_step = _contact_frame_for(
            contacts_path, frame.timestep, options.contact_columns
        )
        run.z_network = network_coordination(frame, run.contacts)
        run.network = coordination_statistics(run.z_network, in_slab)
        run.forces = analyse_contact_forces(
            run.contacts, options.small_force_range, options.large_force_range, options.n_bootstrap, options.seed
        )
        run.forces_logbin_counts = analyse_logbin_counts(
            run.contacts, options.small_force_range, options.large_force_range
        )
    run.z_definitions = z_definitions(frame, in_slab, z_geometric, run.z_network, options.contact_tolerance)
    if is_polydisperse(frame.radii):
        run.sizes = size_statistics(frame.radii, z_geometric, in_slab, run.z_network)
    return run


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
