"""Reporting an analysed run: the ``analysis.json`` dictionary, its files and figures, the printed line, and
the headline row of the multi-run table.

:func:`adpack.pipeline.analyse_run` computes a :class:`~adpack.pipeline.RunAnalysis`; :func:`analysis_summary`
is its ``analysis.json`` view, :func:`write_analysis` writes it with the figures (and returns it),
:func:`summary_line` is what ``adpack analyze`` prints and :class:`RunRow` is a row of ``runs_summary.csv``.
The imports run one way: this module builds on :mod:`adpack.pipeline` and :mod:`adpack.plotting`, which import
nothing of it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import __version__
from .analysis.coordination import CoordinationStatistics
from .analysis.forces import ForceAnalysis
from .analysis.sizes import sauter_adhesion_number
from .pipeline import RunAnalysis
from .plotting import FIGURE_NAMES, AdhesionPoint, run_figures, save_figures
from .results_io import write_json_atomic

ANALYSIS_FILE = "analysis.json"
#: the note of ``inputs.contacts_note`` for a run analysed without a contact dump
NO_CONTACTS_NOTE = "no contact dump: Z_network and the force distributions are not computed"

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


def _inputs(run: RunAnalysis) -> dict:
    inputs: dict = {
        "atoms": run.atoms_path,
        "contacts": run.contacts_path,
        "timestep": run.frame.timestep,
        "n_frames": len(run.history.timestep),
    }
    if run.contacts is None:
        inputs["contacts_note"] = NO_CONTACTS_NOTE
        return inputs
    inputs["contacts_timestep"] = run.contacts.timestep
    if not run.contacts_same_step:
        inputs["contacts_note"] = (
            f"no contact frame at timestep {run.frame.timestep}; used the last one ({run.contacts.timestep})"
        )
    return inputs


def analysis_summary(run: RunAnalysis) -> dict:
    """The ``analysis.json`` dictionary of ``run``: every number with its definition and unit."""
    frame, packing, options = run.frame, run.packing, run.options
    diameter = 2.0 * float(np.mean(frame.radii))
    summary: dict = {
        "adpack_version": __version__,
        "inputs": _inputs(run),
        "params": dict(run.params),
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
        "h_max": run.packing_max.h,
        "phi_slab_hmax": run.packing_max.phi_slab,
        **_z_keys("Z_geometric", run.geometric),
        "gr": run.rdf.as_dict() if run.rdf is not None else {"r": [], "g": [], "note": run.rdf_note},
        "dump_column_means": {
            name: float(np.mean(values))
            for name, values in frame.columns.items()
            if name.startswith(("c_", "v_", "f_", "d_", "i_"))
        },
    }
    if len(run.history.timestep) > 1:
        summary["history"] = run.history.as_dict()
    if run.deposit is not None:
        summary["deposit_check"] = run.deposit.as_dict()
    if run.warnings:
        summary["warnings"] = run.warnings
    summary.update(run.adhesion)
    if run.network is not None and run.forces is not None:
        summary.update(_z_keys("Z_network", run.network))
        summary.update(_force_keys(run.forces))
    _add_seed_conventions(summary, run)
    if run.sizes is not None:
        summary["definitions"]["sizes"] = (
            "unequal radii: phi_slab counts each sphere's own volume; Z per size class is the mean over the class's "
            "centres in the slab; Ad uses R = rp / 2 with the run's rp (the median of a lognormal, the mean of a "
            "uniform distribution), Ad_sauter R = r32 / 2 with the Sauter radius r32 = sum r^3 / sum r^2"
        )
        summary["sizes"] = run.sizes.as_dict()
        summary["Ad_sauter"] = sauter_adhesion_number(run.params, run.sizes.sauter_radius)
    return summary


#: the definitions text of the keys :func:`_add_seed_conventions` adds
CONVENTION_DEFINITIONS = {
    "Z_definitions": "Z under each reading of the seed's definition (adpack.analysis.coordination_definitions): "
    "each entry's 'definition' says which spheres and which contact rule; mean, sem (standard error over its n "
    "spheres, not over seeds), n, sample variance, and the least-squares normal fit of P(Z) (fit_mean, "
    "fit_variance, fit_sigma = sqrt(fit_variance))",
    "fn_theta_logbin_counts, fn_beta_logbin_counts, ft_theta_logbin_counts, ft_beta_logbin_counts": "exponents of "
    "a plot of COUNTS PER LOGARITHMIC BIN (10 bins a decade of f = |F| / mean |F|), not of the density: a power "
    "law c ~ f^theta on the bins centred in the theta range, an exponential c ~ exp(-beta f) on those centred in "
    "the beta range, each by Poisson maximum likelihood of the counts (least squares of ln c weighted by the "
    "expected count); a density that is a power law f^t over the theta range gives counts f^(t+1), and an "
    "exponential density exp(-b f) gives counts f exp(-b f), fitted with a rate below b "
    "(adpack.analysis.logbin_counts)",
}


def _add_seed_conventions(summary: dict, run: RunAnalysis) -> None:
    """Add ``Z_definitions`` and the log-bin count exponents of P(f) (issue 26 items 4 and 5) to ``summary``.

    The keys are new; none of the earlier keys or their values change.
    """
    if run.z_definitions is not None:
        summary["definitions"]["Z_definitions"] = CONVENTION_DEFINITIONS["Z_definitions"]
        summary["Z_definitions"] = run.z_definitions.as_dict()
    counts = run.forces_logbin_counts
    if counts is None:
        return
    key = "fn_theta_logbin_counts, fn_beta_logbin_counts, ft_theta_logbin_counts, ft_beta_logbin_counts"
    summary["definitions"][key] = CONVENTION_DEFINITIONS[key]
    # a copy: summary["units"] is the module's UNITS, shared by every summary
    summary["units"] = {
        **summary["units"],
        "theta_logbin_counts, beta_logbin_counts": "1 (exponents of counts per log bin in f)",
    }
    for prefix, fit in (("fn", counts.normal), ("ft", counts.tangential)):
        summary[f"{prefix}_theta_logbin_counts"] = fit.theta if fit else None
        summary[f"{prefix}_theta_logbin_counts_error"] = fit.theta_error if fit else None
        summary[f"{prefix}_beta_logbin_counts"] = fit.beta if fit else None
        summary[f"{prefix}_beta_logbin_counts_error"] = fit.beta_error if fit else None
    summary["force_fits_logbin_counts"] = {
        "normal": counts.normal.as_dict(),
        "tangential": counts.tangential.as_dict() if counts.tangential else None,
    }
    summary["force_distributions_logbin_counts"] = {key: h.as_dict() for key, h in counts.histograms.items()}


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
    histograms = {key: histogram.as_dict() for key, histogram in forces.histograms.items()}
    out["force_distributions"] = {**histograms, "signed_normal": forces.signed_normal}
    return out


def write_analysis(
    run: RunAnalysis, out: str | Path, *, run_dir: str | Path | None = None, figures: bool = True
) -> dict:
    """Write ``analysis.json`` (and with ``figures`` the PNG figures) of ``run`` into ``out``; return the summary
    written (:func:`analysis_summary`, with ``run_dir`` and ``figures``, the figure files by name in ``out``).

    ``run_dir`` is recorded in the summary as the run folder.  The figures are rendered in memory first, and
    ``analysis.json`` is written last, atomically: a failure leaves no partial output.
    """
    summary = analysis_summary(run)
    if run_dir is not None:
        summary["run_dir"] = str(run_dir)
    if figures:
        built = run_figures(run)
        save_figures(built, Path(out))
        summary["figures"] = {key: FIGURE_NAMES[key] for key in built}
    write_json_atomic(Path(out) / ANALYSIS_FILE, summary)
    return summary


def summary_line(label: str, summary: dict, out: str | Path) -> str:
    """The line ``adpack analyze`` prints for one run: its headline numbers and where they went."""
    parts = [f"phi_slab={summary['phi_slab']:.4f}", f"Z_geometric={summary['Z_geometric_mean']:.3f}"]
    if summary.get("Z_network_mean") is not None:
        parts.append(f"Z_network={summary['Z_network_mean']:.3f}")
    if summary.get("Ad") is not None:
        parts.append(f"Ad={summary['Ad']:.4g} ({summary['regime']})")
    return f"{label}: {', '.join(parts)} -> {Path(out) / ANALYSIS_FILE}"


@dataclass(frozen=True)
class RunRow:
    """The headline numbers of one run: a row of ``runs_summary.csv`` and a point of its figure."""

    run: str
    Ad: float | None
    regime: str | None
    phi_slab: float | None
    Z_geometric_mean: float | None
    Z_network_mean: float | None
    h: float | None
    n_atoms: int | None

    @classmethod
    def from_summary(cls, summary: dict) -> RunRow:
        """The row of an ``analysis.json`` dictionary."""
        return cls(
            run=summary.get("run_dir") or summary["inputs"]["atoms"],
            Ad=summary.get("Ad"),
            regime=summary.get("regime"),
            phi_slab=summary.get("phi_slab"),
            Z_geometric_mean=summary.get("Z_geometric_mean"),
            Z_network_mean=summary.get("Z_network_mean"),
            h=summary.get("h"),
            n_atoms=summary.get("n_atoms"),
        )

    def point(self, label: str = "") -> AdhesionPoint:
        """This run as a point of the φ(Ad), Z(Ad) figure (:func:`adpack.plotting.adhesion_figure`)."""
        return AdhesionPoint(self.Ad, self.phi_slab, self.Z_geometric_mean, self.Z_network_mean, label)
