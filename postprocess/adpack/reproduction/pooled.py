"""P(f) and Z of several runs taken together: the seed's Fig. 8 exponents from the pooled forces under both
conventions, and every Z definition as a mean over runs (seed §3.2, §3.4, Table III).

Pooled forces
    Each run's live contacts are normalised by that run's own mean magnitude, f = |F| / <|F|> (seed §3.4),
    normal and tangential separately; the normalised forces of all the runs are pooled, then fitted twice:

    - as a density (adpack's convention, :func:`adpack.analysis.forces.fit_exponents`: maximum likelihood of
      P(f) ∝ f^θ e^{−βf}, θ on 0 < f ≤ 0.5, β on f ≥ 1.5, errors from a bootstrap over the pooled forces);
    - as counts per logarithmic bin (:func:`adpack.analysis.logbin_counts.fit_logbin_count_exponents`: a power
      law on the small-force bins, an exponential on the large-force bins, Poisson maximum likelihood).

    One packing of N = 1000 holds a few hundred to two thousand contacts; pooling is what gives the tail bins
    enough forces.

Z over runs
    For each definition of :mod:`adpack.analysis.coordination_definitions`: the mean over runs of each run's
    mean, normal-fit mean, fit variance and fit σ, each ± its standard error over the runs (ddof = 1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np

from ..analysis.forces import fit_exponents
from ..analysis.logbin_counts import fit_logbin_count_exponents
from .runs import InputError, RunData, statistic

#: the seed's exponents (§3.4): kind -> (θ, β)
SEED_EXPONENTS: dict[str, tuple[float, float]] = {"normal": (0.879, 0.839), "tangential": (0.848, 0.888)}
#: bootstrap resamples of the pooled density fit
DEFAULT_BOOTSTRAP = 200


@dataclass
class PooledExponents:
    """θ and β of one kind of force pooled over runs, under both conventions."""

    kind: str
    n_runs: int
    n_forces: int
    theta_density: float | None
    theta_density_error: float | None
    beta_density: float | None
    beta_density_error: float | None
    theta_logbin_counts: float | None
    theta_logbin_counts_error: float | None
    beta_logbin_counts: float | None
    beta_logbin_counts_error: float | None
    seed_theta: float
    seed_beta: float
    reason: str = ""

    def as_dict(self) -> dict:
        return asdict(self)


def pool_exponents(runs: Sequence[RunData], n_bootstrap: int = DEFAULT_BOOTSTRAP, seed: int = 1) -> dict:
    """kind -> :class:`PooledExponents` of the runs' pooled normalised forces (module docstring).

    Raises
    ------
    InputError
        If a run has no contact dump.
    """
    out = {}
    for kind, (seed_theta, seed_beta) in SEED_EXPONENTS.items():
        parts = [run.normalised_forces().get(kind, np.empty(0)) for run in runs]
        forces = np.concatenate(parts) if parts else np.empty(0)
        density = fit_exponents(forces, normalise=False, n_bootstrap=n_bootstrap, seed=seed)
        counts = fit_logbin_count_exponents(forces)
        out[kind] = PooledExponents(
            kind,
            sum(1 for part in parts if part.size),
            int(forces.size),
            density.theta,
            density.theta_error_bootstrap if density.theta_error_bootstrap is not None else density.theta_error,
            density.beta,
            density.beta_error_bootstrap if density.beta_error_bootstrap is not None else density.beta_error,
            counts.theta,
            counts.theta_error,
            counts.beta,
            counts.beta_error,
            seed_theta,
            seed_beta,
            reason="; ".join(r for r in (density.reason, counts.reason) if r),
        )
    return out


#: the per-run fields of a Z definition that are averaged over runs
Z_FIELDS = ("mean", "fit_mean", "fit_variance", "fit_sigma")


def z_definitions_over_runs(runs: Sequence[RunData]) -> dict[str, dict]:
    """definition -> {field: {mean, sem, n}} over the runs, with the definition's text (module docstring)."""
    names: list[str] = []
    for run in runs:
        for name, entry in run.summary.get("Z_definitions", {}).items():
            if isinstance(entry, dict) and name not in names:
                names.append(name)
    out = {}
    for name in names:
        entries = [run.summary["Z_definitions"].get(name) for run in runs if "Z_definitions" in run.summary]
        entries = [entry for entry in entries if isinstance(entry, dict)]
        row: dict = {"definition": entries[0]["definition"] if entries else ""}
        for name_field in Z_FIELDS:
            found = statistic(entry.get(name_field) for entry in entries)
            row[name_field] = asdict(found) if found else None
        out[name] = row
    return out


def attractive_share(run: RunData) -> float | None:
    """Fraction of the live contacts whose normal force is attractive (seed Fig. 7)."""
    contacts = run.summary.get("n_contacts")
    if not contacts:
        return None
    return run.summary["n_attractive"] / contacts


def pooled_report(groups: dict[str, Sequence[RunData]], n_bootstrap: int = DEFAULT_BOOTSTRAP) -> dict:
    """For each named group of runs: the pooled exponents (of the runs with a contact dump), Z over runs and the
    attractive share.

    Raises
    ------
    InputError
        If a group is empty.
    """
    report = {}
    for name, runs in groups.items():
        if not runs:
            raise InputError(f"group {name}: no runs")
        share = statistic(attractive_share(run) for run in runs)
        with_contacts = [run for run in runs if run.has_contacts()]
        report[name] = {
            "n_runs": len(runs),
            "n_runs_without_contacts": len(runs) - len(with_contacts),
            "folders": [str(run.folder) for run in runs],
            "exponents": {kind: fit.as_dict() for kind, fit in pool_exponents(with_contacts, n_bootstrap).items()},
            "Z_definitions": z_definitions_over_runs(runs),
            "attractive_share": asdict(share) if share else None,
        }
    return report


def _number(value: float | None, digits: int = 3) -> str:
    return "—" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


def exponent_rows(report: dict) -> tuple[list[str], list[list]]:
    """The CSV table of :func:`pooled_report`'s exponents: one row per group and kind of force."""
    header = [
        "group",
        "kind",
        "n_runs",
        "n_forces",
        "theta_density",
        "theta_density_error",
        "beta_density",
        "beta_density_error",
        "theta_logbin_counts",
        "theta_logbin_counts_error",
        "beta_logbin_counts",
        "beta_logbin_counts_error",
        "seed_theta",
        "seed_beta",
    ]
    rows = []
    for group, content in report.items():
        for kind, fit in content["exponents"].items():
            rows.append([group, kind, *(fit[name] for name in header[2:])])
    return header, rows


def z_rows(report: dict) -> tuple[list[str], list[list]]:
    """The CSV table of :func:`pooled_report`'s Z definitions: one row per group and definition."""
    header = ["group", "definition", "n_runs"]
    for name_field in Z_FIELDS:
        header += [f"{name_field}", f"{name_field}_sem"]
    rows = []
    for group, content in report.items():
        for name, row in content["Z_definitions"].items():
            values: list = [group, name, (row["mean"] or {}).get("n")]
            for name_field in Z_FIELDS:
                found = row[name_field] or {}
                values += [found.get("mean"), found.get("sem")]
            rows.append(values)
    return header, rows


def describe_exponents(group: str, fits: dict) -> list[str]:
    """Printed lines of one group's exponents, each convention named."""
    lines = []
    for kind, fit in fits.items():
        lines.append(
            f"{group:>14s} {kind:10s} {fit['n_forces']:6d} forces from {fit['n_runs']} runs: "
            f"density θ {_number(fit['theta_density'])} ± {_number(fit['theta_density_error'])}, "
            f"β {_number(fit['beta_density'])} ± {_number(fit['beta_density_error'])}; "
            f"log-bin counts θ {_number(fit['theta_logbin_counts'])} ± {_number(fit['theta_logbin_counts_error'])}, "
            f"β {_number(fit['beta_logbin_counts'])} ± {_number(fit['beta_logbin_counts_error'])} "
            f"(seed θ {fit['seed_theta']}, β {fit['seed_beta']})"
        )
    return lines
