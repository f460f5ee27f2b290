"""φ and Z against the adhesion number with the seed's fits, the regimes and the runs' points."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from matplotlib.figure import Figure

from ..analysis.adhesion import PHI_RCP, REGIME_BOUNDS, SEED_TABLE_III, phi_reference, z_reference
from .style import new_figure

#: up to this many runs get a legend entry each (more are drawn in one colour under one entry)
MAX_LABELLED_RUNS = 8


@dataclass(frozen=True)
class AdhesionPoint:
    """One run in the φ(Ad), Z(Ad) figure (:meth:`adpack.report.RunRow.point` makes one from a run's row).

    Attributes
    ----------
    Ad : float or None
        Adhesion number; a point without a positive one is not drawn.
    phi_slab, Z_geometric_mean : float or None
        Slab packing fraction and mean geometric Z.
    Z_network_mean : float or None
        Mean force-network Z (None without a contact dump).
    label : str
        Legend text (empty: ``run <k>``).
    """

    Ad: float | None
    phi_slab: float | None
    Z_geometric_mean: float | None
    Z_network_mean: float | None = None
    label: str = ""


class CaseStatistics(Protocol):
    """What :func:`study_figure` reads of a study's case (:class:`adpack.study.CaseSummary` is one)."""

    Ad: float | None
    means: Mapping[str, float]
    sems: Mapping[str, float]


def adhesion_figure(points: Sequence[AdhesionPoint], title: str = "") -> Figure:
    """Two panels, φ(Ad) and Z(Ad), with seed eq. 10 and the Z fit as reference curves.

    Parameters
    ----------
    points : sequence of AdhesionPoint
        The runs; points without a positive Ad are skipped.
    """
    figure = new_figure(11.0, 4.6)
    phi_axes = figure.add_subplot(1, 2, 1)
    z_axes = figure.add_subplot(1, 2, 2)
    known = [p for p in points if p.Ad is not None and p.Ad > 0]
    _draw_references(phi_axes, z_axes, [p.Ad for p in known], SEED_TABLE_III)
    # up to MAX_LABELLED_RUNS runs get a legend entry each; more are one colour and one entry ("N runs")
    each = len(known) <= MAX_LABELLED_RUNS
    for k, p in enumerate(known):
        label = p.label or f"run {k + 1}"
        colour = f"C{k % 10}" if each else "C0"
        first = each or k == 0
        name = label if each else f"{len(known)} runs"
        phi_axes.plot(p.Ad, p.phi_slab, "o", ms=6, color=colour, label=name if first else None)
        z_axes.plot(p.Ad, p.Z_geometric_mean, "o", ms=6, color=colour, label=f"{name}, geometric" if first else None)
        if p.Z_network_mean is not None:
            z_axes.plot(
                p.Ad,
                p.Z_network_mean,
                "s",
                ms=5,
                mfc="none",
                color=colour,
                label=f"{name}, force network" if first else None,
            )
    _finish_axes(phi_axes, z_axes)
    if not known:
        phi_axes.set_title("no run parameters: Ad unknown")
    if title:
        figure.suptitle(title)
    return figure


def _draw_references(phi_axes, z_axes, ads: Sequence[float], table: Sequence[Sequence[float]]) -> None:
    """Seed eq. 10 and the Z fit (solid where they describe the seed's data, dashed elsewhere), Table III
    (rows of Ad, φ, Z), the regime bounds and the reference levels, over a log-Ad range covering ``ads``."""
    lo = min([1e-4] + [a / 3 for a in ads])
    hi = max([1e3] + [a * 3 for a in ads])
    ad = np.geomspace(lo, hi, 400)
    # the fits describe Ad < 20 (phi) and 1 < Ad < 20 (Z); dashed where the seed's data leave them
    phi_valid = ad <= 20.0
    z_valid = (ad >= 1.0) & (ad <= 20.0)
    outside = "seed's fit beyond its data"
    phi_curve = np.clip(phi_reference(ad), 0, None)
    phi_axes.plot(ad[phi_valid], phi_curve[phi_valid], "r-", lw=1.2, label="seed's fit: 0.64 − 0.134 Ad^0.513")
    phi_axes.plot(ad[~phi_valid], phi_curve[~phi_valid], "r--", lw=0.8, label=outside)
    phi_axes.axhline(PHI_RCP, color="tab:green", ls=":", lw=1.0, label=f"φ_RCP = {PHI_RCP:g}")
    phi_axes.axhline(1 / 8, color="grey", ls="--", lw=0.6, label="seed's asymptote φ = 1/2³")
    z_curve = z_reference(ad)
    z_axes.plot(ad[z_valid], z_curve[z_valid], "r-", lw=1.2, label="seed's fit: 3.915 − 1.113 log10 Ad")
    for k, part in enumerate((ad < 1.0, ad > 20.0)):
        z_axes.plot(ad[part], z_curve[part], "r--", lw=0.8, label=outside if k == 0 else None)
    rows = np.array([[float(v) for v in row[:3]] for row in table])
    phi_axes.plot(rows[:, 0], rows[:, 1], "x", color="grey", label="seed Table III")
    z_axes.plot(rows[:, 0], rows[:, 2], "x", color="grey", label="seed Table III")
    z_axes.axhline(6, color="grey", ls="--", lw=0.6, label="Z = 6: isostatic, frictionless")
    z_axes.axhline(4, color="grey", ls="-.", lw=0.6, label="Z = 4: isostatic, frictional")
    for axes in (phi_axes, z_axes):
        for k, (_, bound) in enumerate(REGIME_BOUNDS[:-1]):
            label = "regime bounds (seed §3.1)" if k == 0 else None
            axes.axvline(bound, color="grey", lw=0.5, ls=":", label=label)
        for name, x in (("RCP", 1e-3), ("RLP", 0.1), ("adhesion", 4.5), ("asymptotic", 100.0)):
            axes.text(x, 0.02, name, ha="center", fontsize=7, color="grey", transform=axes.get_xaxis_transform())


def error_bar(case: CaseStatistics, key: str) -> float:
    """The error bar of ``key``: the case's standard error, 0 where it has none (one seed)."""
    value = case.sems.get(key)
    return 0.0 if value is None or not np.isfinite(value) else float(value)


def _finish_axes(phi_axes, z_axes) -> None:
    """Log Ad axes, the fixed φ and Z ranges, labels and legends."""
    phi_axes.set_xscale("log")
    z_axes.set_xscale("log")
    phi_axes.set_ylim(0.0, 0.7)
    z_axes.set_ylim(0.0, 8.0)
    phi_axes.set_xlabel("Ad = w / (2 ρ U0² R)")
    z_axes.set_xlabel("Ad = w / (2 ρ U0² R)")
    phi_axes.set_ylabel("φ (slab 0.3h–0.8h)")
    z_axes.set_ylabel("mean Z (slab 0.3h–0.8h)")
    phi_axes.legend(fontsize=7)
    z_axes.legend(fontsize=7)


def study_figure(
    cases: Sequence[CaseStatistics], table: Sequence[Sequence[float]] | None = None, title: str = ""
) -> Figure:
    """φ(Ad) and Z(Ad) of a study's cases, mean ± standard error over the seeds, with the seed's fits and Table III.

    Parameters
    ----------
    cases : sequence of adpack.study.CaseSummary (or any :class:`CaseStatistics`)
        ``Ad``, ``means`` and ``sems`` (keys ``phi_slab``, ``Z_geometric_mean``, ``Z_network_mean``); cases
        without a positive Ad or without a mean φ are skipped.
    table : sequence of (Ad, phi, Z, ...), optional
        Rows of seed Table III; default :data:`adpack.analysis.adhesion.SEED_TABLE_III`.
    title : str
    """
    figure = new_figure(11.0, 4.6)
    phi_axes = figure.add_subplot(1, 2, 1)
    z_axes = figure.add_subplot(1, 2, 2)
    known = [c for c in cases if c.Ad is not None and c.Ad > 0 and np.isfinite(c.means.get("phi_slab", np.nan))]
    rows = SEED_TABLE_III if table is None else table
    _draw_references(phi_axes, z_axes, [c.Ad for c in known], rows)

    if known:
        ad = np.array([c.Ad for c in known])
        order = np.argsort(ad)
        ad = ad[order]
        ordered = [known[i] for i in order]
        style = {"fmt": "o-", "ms": 5, "lw": 0.8, "capsize": 3, "color": "C0"}
        phi = [c.means["phi_slab"] for c in ordered]
        phi_axes.errorbar(
            ad, phi, [error_bar(c, "phi_slab") for c in ordered], label="this study (mean ± s.e.)", **style
        )
        z = [c.means.get("Z_geometric_mean", np.nan) for c in ordered]
        z_errors = [error_bar(c, "Z_geometric_mean") for c in ordered]
        z_axes.errorbar(ad, z, z_errors, label="this study, geometric (mean ± s.e.)", **style)
        network = [c.means.get("Z_network_mean", np.nan) for c in ordered]
        if np.isfinite(network).any():
            z_axes.errorbar(
                ad,
                network,
                yerr=[error_bar(c, "Z_network_mean") for c in ordered],
                fmt="s--",
                ms=5,
                mfc="none",
                lw=0.8,
                capsize=3,
                color="C1",
                label="this study, force network (mean ± s.e.)",
            )
    else:
        phi_axes.set_title("no analysed case with a known Ad")
    _finish_axes(phi_axes, z_axes)
    if title:
        figure.suptitle(title)
    return figure


class SizedCaseStatistics(CaseStatistics, Protocol):
    """A case of :func:`grid_figure`: a :class:`CaseStatistics` with its particle radius."""

    rp: float


def grid_figure(cases: Sequence[SizedCaseStatistics], scatter_lines: Sequence[str] = (), title: str = "") -> Figure:
    """φ(Ad) and Z(Ad) of every case, one colour per particle radius, against the seed's fits and Table III.

    This is the seed's collapse figure (its Figs. 3 and 4 over the Table II grid): if φ and Z depend on the
    particles and the injection only through Ad, the colours lie on one curve.

    Parameters
    ----------
    cases : sequence of adpack.study.CaseSummary
        ``rp``, ``Ad``, ``means`` and ``sems`` (keys ``phi_slab``, ``Z_geometric_mean``); cases without a
        positive Ad or a mean φ are skipped. Error bars are standard errors over seeds (none for one seed).
    scatter_lines : sequence of str
        Text under the panels, e.g. :func:`adpack.analysis.fit_scatter.describe_scatter` per regime.
    title : str
    """
    figure = new_figure(11.0, 5.2 if scatter_lines else 4.6)
    phi_axes = figure.add_subplot(1, 2, 1)
    z_axes = figure.add_subplot(1, 2, 2)
    known = [c for c in cases if c.Ad is not None and c.Ad > 0 and np.isfinite(c.means.get("phi_slab", np.nan))]
    _draw_references(phi_axes, z_axes, [c.Ad for c in known], SEED_TABLE_III)

    for k, rp in enumerate(sorted({float(c.rp) for c in known})):
        members = sorted((c for c in known if float(c.rp) == rp), key=lambda c: c.Ad)
        ad = [c.Ad for c in members]
        style = {"fmt": "o", "ms": 6, "capsize": 3, "color": f"C{k % 10}", "label": f"r_p = {rp * 1e6:.3g} µm"}
        phi_axes.errorbar(
            ad, [c.means["phi_slab"] for c in members], [error_bar(c, "phi_slab") for c in members], **style
        )
        z_axes.errorbar(
            ad,
            [c.means.get("Z_geometric_mean", np.nan) for c in members],
            [error_bar(c, "Z_geometric_mean") for c in members],
            **style,
        )
    if not known:
        phi_axes.set_title("no analysed case with a known Ad")
    _finish_axes(phi_axes, z_axes)
    if scatter_lines:
        figure.subplots_adjust(bottom=0.26)
        figure.text(0.01, 0.01, "\n".join(scatter_lines), fontsize=6.5, va="bottom", ha="left")
    if title:
        figure.suptitle(title)
    return figure
